//! Layer 7 — pictures: SVG drawings of receivers and of the visibility map (the paper's
//! PostScript driver), and images of the lit scene: the exact one (every pixel's polygon and
//! face decided exactly, its irradiance from the face's label) and its Monte Carlo
//! counterpart, tone-mapped to PNG. Drawing and tone mapping use f64 only; they decide
//! nothing.

mod camera;
mod chart;
mod monte_carlo;
mod raster;
mod receiver_png;
mod svg;
mod tone;

pub use camera::Camera;
pub use chart::{bar_chart, Panel};
pub use monte_carlo::{render_monte_carlo, McImage, McPixel, SEED};
pub use raster::{add_irradiance, first_hit, render_exact, ExactImage, Hit, PixelHit, RenderError};
pub use receiver_png::{receiver_image, ReceiverImage};
pub use svg::{overview_svg, receiver_svg, receiver_svg_with};
pub use tone::{auto_exposure, encode_png, grey, to_rgb, BACKGROUND, GAMMA};
