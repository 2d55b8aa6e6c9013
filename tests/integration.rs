//! The integration tests, in one test binary: each file of `tests/` is one module of this
//! crate (one idea per file, as before), and `tests/common/` the helpers they share. One binary
//! links once and compiles the helpers once, instead of once per file: the test build of each
//! backend is the largest part of the CI's time (see `Cargo.toml`, `autotests = false`).
//!
//! Run one file's tests with a filter on its module path, e.g.
//! `cargo test --test integration linear_light::`.

mod common;

mod accuracy;
mod algebraic;
mod aligned;
mod area_irradiance;
mod area_mesh;
mod area_moved;
mod area_view;
mod arrangement_cgal;
mod arrangement_props;
mod backprojection;
mod bad_input;
mod cgal_bridge;
mod cgal_lines_through_segments;
mod cli;
mod cli_accuracy;
mod cli_shadows;
mod critical_points;
mod curve_arrangement;
mod curve_faces;
mod distant;
mod export;
mod face_lights;
mod fuzz_regressions;
mod generators;
mod generic;
mod incremental;
mod irradiance;
mod kernel_inputs;
mod linear_arrangement;
mod linear_ends;
mod linear_light;
mod numbers;
mod point_light;
mod point_light_props;
mod point_set;
mod predicates;
mod progress;
mod render;
mod report_schema;
mod scene_build;
mod scene_grid;
mod scene_io;
mod scene_proptest;
mod stab_cases;
mod stab_filter;
mod sympy_oracle;
mod touch;
