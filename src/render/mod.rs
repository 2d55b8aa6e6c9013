//! Layer 7 — pictures: SVG drawings of receivers and of the visibility map (the paper's
//! PostScript driver). Drawing uses f64 approximations only; it decides nothing.

mod chart;
mod svg;

pub use chart::{bar_chart, Panel};
pub use svg::{overview_svg, receiver_svg};
