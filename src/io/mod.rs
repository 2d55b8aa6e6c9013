//! Layer 7 — input/output of the command-line tool.
#[cfg(feature = "proptest")]
pub mod accuracy;
pub mod arrange_json;
pub mod box_stack;
pub mod demo;
pub mod export;
pub mod mode;
pub mod render_cli;
pub mod report;
mod report_area;
pub mod report_linear;
pub mod schema;
pub mod shadows_cli;
pub mod stab_json;
