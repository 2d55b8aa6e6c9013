//! # penumbra — exact object-space shadow geometry
//!
//! Shadow boundaries (the discontinuity mesh) of polyhedral scenes under point, linear and area
//! lights, computed exactly from object-space visibility maps, after Ghali, Fiume and Seidel,
//! *Shadow Computation: A Unified Perspective*. Every decision is an exact sign: floating point
//! decides only where a proven error bound allows, exact rationals otherwise.
//!
//! Layers (dependencies point down only; see `docs/ARCHITECTURE.md`):
//! * [`num`] — exact rationals (GMP or pure Rust), f64 interval filters, quadratic surds;
//! * [`kernel`] — points, planes, Plücker lines, orientation predicates, stabbers, swaths;
//! * [`io`] — JSON input/output of the command-line tool.
//!
//! ```
//! use penumbra::kernel::{Point3, orient3d};
//! use penumbra::num::{Sign, Q};
//! let p = |x: i64, y: i64, z: i64| Point3::<Q>::from_i64(x, y, z);
//! assert_eq!(orient3d(&p(0,0,0), &p(1,0,0), &p(0,1,0), &p(0,0,1)), Sign::Positive);
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]
// Exact matrix code (null spaces, Gram matrices) reads best with explicit indices.
#![allow(clippy::needless_range_loop)]

pub mod arrangement;
pub mod compare;
#[cfg(feature = "proptest")]
pub mod generators;
pub mod io;
pub mod kernel;
pub mod num;
pub mod render;
pub mod scene;
pub mod shadow;
pub mod topology;
pub mod visibility;

/// The README's examples, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
