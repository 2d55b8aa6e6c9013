//! Tone mapping and PNG encoding (f64, for display only): a pixel's irradiance `E` becomes
//! the grey level `round(255 · min(1, E · exposure)^(1 / 2.2))`; the exposure is given, or
//! `1 / max E` over the image (the brightest pixel white). Background pixels are
//! [`BACKGROUND`]. 8-bit RGB PNG through the `png` crate (the same bytes for the same
//! pixels).

/// The colour of pixels that show no polygon.
pub const BACKGROUND: [u8; 3] = [40, 48, 72];

/// The display gamma.
pub const GAMMA: f64 = 2.2;

/// `1 / max` of the finite positive values, or 1 when there is none.
///
/// ```
/// use penumbra::render::auto_exposure;
/// assert_eq!(auto_exposure(&[Some(0.5), None, Some(2.0)]), 0.5);
/// assert_eq!(auto_exposure(&[None]), 1.0);
/// ```
pub fn auto_exposure(values: &[Option<f64>]) -> f64 {
    let max = values
        .iter()
        .flatten()
        .copied()
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold(0.0f64, f64::max);
    if max > 0.0 {
        1.0 / max
    } else {
        1.0
    }
}

/// The grey level of irradiance `e` at `exposure` (NaN and negative values black, infinite
/// ones white).
///
/// ```
/// use penumbra::render::grey;
/// assert_eq!(grey(1.0, 1.0), 255);
/// assert_eq!(grey(0.0, 1.0), 0);
/// assert_eq!(grey(0.25, 2.0), 186); // 0.5^(1/2.2) · 255
/// ```
pub fn grey(e: f64, exposure: f64) -> u8 {
    let v = e * exposure;
    if v.is_nan() || v <= 0.0 {
        return 0;
    }
    (255.0 * v.min(1.0).powf(1.0 / GAMMA)).round() as u8
}

/// RGB bytes of an image of `values` (row-major; `None`: background) at `exposure`.
pub fn to_rgb(values: &[Option<f64>], exposure: f64) -> Vec<u8> {
    values
        .iter()
        .flat_map(|v| match v {
            Some(e) => [grey(*e, exposure); 3],
            None => BACKGROUND,
        })
        .collect()
}

/// An 8-bit RGB PNG of `width × height` pixels from `rgb` (3 bytes a pixel, row-major).
///
/// ```
/// use penumbra::render::encode_png;
/// let png = encode_png(2, 1, &[0, 0, 0, 255, 255, 255]).unwrap();
/// assert_eq!(&png[1..4], b"PNG");
/// ```
pub fn encode_png(width: u32, height: u32, rgb: &[u8]) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, width, height);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header().map_err(|e| e.to_string())?;
        w.write_image_data(rgb).map_err(|e| e.to_string())?;
        w.finish().map_err(|e| e.to_string())?;
    }
    Ok(out)
}
