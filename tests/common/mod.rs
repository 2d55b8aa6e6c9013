//! Helpers shared by integration tests.
pub mod area;
pub mod backproj;
pub mod cli;
pub mod curve_oracle;
pub mod kernel_inputs;
pub mod mirror;
pub mod raycast;
pub mod scenes;
pub mod sweep;
pub mod triangle_light;

use penumbra::kernel::Point3;
use penumbra::num::{to_ratio_string, Q};

/// A point's exact coordinates as text (`"1/2 0 3"`), for comparing point sets across runs.
pub fn point_text(p: &Point3<Q>) -> String {
    p.coords()
        .iter()
        .map(to_ratio_string)
        .collect::<Vec<_>>()
        .join(" ")
}
