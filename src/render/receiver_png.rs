//! Receiver pictures as raster images: a receiver's faces, drawn in its own plane seen from
//! outside, each filled with the grey of its irradiance ([`super::grey`]); f64 scanline
//! filling of the faces' rounded rings (even-odd), for display only.

use super::tone::{grey, BACKGROUND};

/// An image of one receiver: `width × height` RGB pixels, row-major.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReceiverImage {
    /// Pixels per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// 3 bytes a pixel.
    pub rgb: Vec<u8>,
}

/// The image of faces `faces` — each its rings (outer and holes, points of the receiver's
/// chart) and its irradiance — fitted into `long_side` pixels on the longer side, tone-mapped
/// at `exposure`; pixels outside every face are the background colour.
///
/// ```
/// use penumbra::render::receiver_image;
/// let square = vec![vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]];
/// let img = receiver_image(&[(square, 1.0)], 8, 1.0);
/// assert_eq!((img.width, img.height), (8, 8));
/// assert!(img.rgb.iter().all(|&b| b == 255));
/// ```
pub fn receiver_image(
    faces: &[(Vec<Vec<[f64; 2]>>, f64)],
    long_side: u32,
    exposure: f64,
) -> ReceiverImage {
    let pts = faces.iter().flat_map(|(rings, _)| rings.iter().flatten());
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in pts {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let long_side = long_side.max(1);
    if !(lo[0] <= hi[0] && lo[1] <= hi[1]) {
        return ReceiverImage {
            width: long_side,
            height: long_side,
            rgb: BACKGROUND.repeat((long_side * long_side) as usize),
        };
    }
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(f64::MIN_POSITIVE);
    let scale = f64::from(long_side) / span;
    let size = |k: usize| (((hi[k] - lo[k]) * scale).ceil() as u32).clamp(1, long_side);
    let (width, height) = (size(0), size(1));
    let mut rgb = BACKGROUND.repeat((width * height) as usize);
    for (rings, e) in faces {
        let g = grey(*e, exposure);
        for row in 0..height {
            // pixel centres, row 0 at the top
            let y = hi[1] - (f64::from(row) + 0.5) / scale;
            let mut xs: Vec<f64> = Vec::new();
            for ring in rings {
                let n = ring.len();
                for i in 0..n {
                    let (a, b) = (ring[i], ring[(i + 1) % n]);
                    if (a[1] > y) != (b[1] > y) {
                        xs.push(a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]));
                    }
                }
            }
            xs.sort_by(f64::total_cmp);
            for span in xs.chunks_exact(2) {
                let from = ((span[0] - lo[0]) * scale - 0.5).ceil().max(0.0) as u32;
                let to = ((span[1] - lo[0]) * scale - 0.5).floor();
                if to < 0.0 {
                    continue;
                }
                for col in from..=(to as u32).min(width - 1) {
                    let at = 3 * (row * width + col) as usize;
                    rgb[at..at + 3].copy_from_slice(&[g; 3]);
                }
            }
        }
    }
    ReceiverImage { width, height, rgb }
}
