//! The exact image of `penumbra render`: through each pixel's centre an exact rational ray
//! ([`Camera::ray`]); the polygon it meets first, decided exactly ([`first_hit`]); the face of
//! that receiver's arrangement holding the hit point, by exact point location
//! ([`UnifiedArrangement::face_at`](crate::arrangement::UnifiedArrangement::face_at)); and
//! the irradiance there from that face's label, summed over the lights
//! ([`FaceLight::irradiance_at`]: no visibility computed again for point and linear lights).
//! Rows are computed in parallel and collected in order: the same image on any number of
//! threads.

use super::camera::Camera;
use crate::kernel::{drop_axis, point_in_polygon_3d, vec3, Containment};
use crate::num::{ExactRing, Sign, Q};
use crate::scene::{PolygonId, Scene};
use crate::shadow::irradiance::Irradiance;
use crate::shadow::{FaceLight, Shadows};
use rayon::prelude::*;
use std::collections::BTreeMap;

/// Why an image was not rendered.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RenderError {
    /// The worker threads could not be started.
    Threads(String),
    /// A width or height of 0.
    EmptyImage,
    /// The shadows given are not the scene's (another number of receivers).
    ShadowsMismatch,
}

impl std::fmt::Display for RenderError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RenderError::Threads(m) => write!(f, "cannot start the worker threads: {m}"),
            RenderError::EmptyImage => write!(f, "the image has no pixel (a width or height of 0)"),
            RenderError::ShadowsMismatch => write!(f, "the shadows are not the scene's"),
        }
    }
}

impl std::error::Error for RenderError {}

/// Where a ray first meets the scene.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Hit {
    /// The polygon.
    pub polygon: PolygonId,
    /// The exact point.
    pub x: [Q; 3],
}

/// The first polygon the ray from `eye` along `dir` meets, exactly: among the polygons facing
/// the ray (`normal · dir < 0`; a lamina is two polygons, one facing either way) whose
/// closed polygon it crosses at a parameter `t > 0`, the least `t`; ties (a hit on an edge
/// two polygons share, coplanar overlapping polygons) go to the least polygon index.
///
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::{RationalBackend, Q};
/// use penumbra::render::first_hit;
/// use penumbra::scene::Scene;
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let scene = Scene::builder().add_box(p(0, 0, 0), p(2, 2, 2)).build().unwrap();
/// let q = |v: [i64; 3]| v.map(Q::from_i64_exact);
/// let hit = first_hit(&scene, &q([1, 1, 5]), &q([0, 0, -1])).unwrap();
/// assert_eq!(hit.x, q([1, 1, 2]));
/// assert_eq!(scene.polygons[hit.polygon].face, 5); // +z
/// ```
pub fn first_hit(scene: &Scene, eye: &[Q; 3], dir: &[Q; 3]) -> Option<Hit> {
    let mut best: Option<(Q, PolygonId)> = None;
    for (id, poly) in scene.polygons.iter().enumerate() {
        let nd = vec3::dot(&poly.normal, dir);
        if nd.exact_sign() != Sign::Negative {
            continue;
        }
        // n · (eye + t dir) = offset
        let t = (poly.offset.clone() - vec3::dot(&poly.normal, eye)) / nd;
        if t.exact_sign() != Sign::Positive || best.as_ref().is_some_and(|(b, _)| *b <= t) {
            continue;
        }
        let x = at(eye, dir, &t);
        let pts: Vec<_> = scene.polygon_points(id).collect();
        if point_in_polygon_3d(&x, &pts, &poly.normal) != Containment::Outside {
            best = Some((t, id));
        }
    }
    best.map(|(t, polygon)| Hit {
        polygon,
        x: at(eye, dir, &t),
    })
}

fn at(eye: &[Q; 3], dir: &[Q; 3], t: &Q) -> [Q; 3] {
    let s = vec3::scale(t, dir);
    [0, 1, 2].map(|k| eye[k].clone() + s[k].clone())
}

/// A pixel showing a polygon.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelHit {
    /// The polygon shown.
    pub polygon: PolygonId,
    /// The exact hit point.
    pub x: [Q; 3],
    /// The face of the polygon's arrangement holding it (an index into
    /// [`crate::shadow::ReceiverArrangement::faces`]); `None` if none does (not met on valid
    /// input).
    pub face: Option<usize>,
    /// The irradiance at `x`, summed over the lights, with a proven error bound.
    pub irradiance: Irradiance,
}

/// An exact image: per pixel, row by row from the top, what it shows (`None`: background).
#[derive(Clone, Debug, PartialEq)]
pub struct ExactImage {
    /// Pixels per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// `width × height` pixels, row-major.
    pub pixels: Vec<Option<PixelHit>>,
}

impl ExactImage {
    /// The irradiance per pixel (`None`: background), for tone mapping.
    pub fn values(&self) -> Vec<Option<f64>> {
        self.pixels
            .iter()
            .map(|p| p.as_ref().map(|h| h.irradiance.value))
            .collect()
    }
}

/// The sum of two irradiances, the bound widened by the sum's rounding.
pub fn add_irradiance(a: Irradiance, b: Irradiance) -> Irradiance {
    let value = a.value + b.value;
    let rounding = (value.abs() * f64::EPSILON).next_up();
    Irradiance {
        value,
        error: ((a.error + b.error).next_up() + rounding).next_up(),
    }
}

/// Runs `f` on a rayon pool of `threads` workers (`None`: rayon's default).
pub(super) fn on_pool<T: Send>(
    threads: Option<usize>,
    f: impl FnOnce() -> T + Send,
) -> Result<T, RenderError> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        b = b.num_threads(n);
    }
    let pool = b.build().map_err(|e| RenderError::Threads(e.to_string()))?;
    Ok(pool.install(f))
}

/// The first hit of every pixel's ray, row by row, computed on the current pool.
pub(super) fn hits(camera: &Camera, scene: &Scene, width: u32, height: u32) -> Vec<Option<Hit>> {
    (0..height)
        .into_par_iter()
        .map(|row| {
            (0..width)
                .map(|col| first_hit(scene, camera.eye(), &camera.ray(col, row, width, height)))
                .collect::<Vec<_>>()
        })
        .collect::<Vec<_>>()
        .into_iter()
        .flatten()
        .collect()
}

/// The exact image of `scene` under its shadows `shadows` (from
/// [`crate::shadow::scene_shadows`]) through `camera`, `width × height` pixels, on
/// `threads` workers (`None`: all cores; the image does not depend on it). Module docs.
///
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::{RationalBackend, Q};
/// use penumbra::render::{render_exact, Camera};
/// use penumbra::scene::{CameraSpec, Light, Scene};
/// use penumbra::shadow::{scene_shadows, Options};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let scene = Scene::builder()
///     .add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)])
///     .add_light(Light::Point(p(0, 0, 3)))
///     .build()
///     .unwrap();
/// let shadows = scene_shadows(&scene, &Options::default()).unwrap();
/// let q = |v: [i64; 3]| v.map(Q::from_i64_exact);
/// let spec = CameraSpec::new(q([0, 0, 10]), q([0, 0, 0]), q([0, 1, 0]), Q::from_i64_exact(30)).unwrap();
/// let img = render_exact(&scene, &shadows, &Camera::new(&spec), 3, 3, Some(1)).unwrap();
/// // the middle pixel sees the floor straight below the light: 1 / 3²
/// let e = img.pixels[4].as_ref().unwrap().irradiance;
/// assert!((e.value - 1.0 / 9.0).abs() <= e.error + 1e-15);
/// ```
pub fn render_exact(
    scene: &Scene,
    shadows: &Shadows,
    camera: &Camera,
    width: u32,
    height: u32,
    threads: Option<usize>,
) -> Result<ExactImage, RenderError> {
    if width == 0 || height == 0 {
        return Err(RenderError::EmptyImage);
    }
    if shadows.receivers.len() != scene.polygons.len() {
        return Err(RenderError::ShadowsMismatch);
    }
    on_pool(threads, || {
        let hits = hits(camera, scene, width, height);
        // the face of each hit, then every face's labels once
        let faces: Vec<Option<usize>> = hits
            .par_iter()
            .map(|h| h.as_ref().and_then(|h| face_of(shadows, h)))
            .collect();
        let mut wanted: Vec<(PolygonId, usize)> = hits
            .iter()
            .zip(&faces)
            .filter_map(|(h, f)| Some((h.as_ref()?.polygon, (*f)?)))
            .collect();
        wanted.sort_unstable();
        wanted.dedup();
        let labels: BTreeMap<(PolygonId, usize), Vec<FaceLight>> = wanted
            .par_iter()
            .map(|&(p, k)| ((p, k), shadows.receivers[p].face_lights(scene, k)))
            .collect::<Vec<_>>()
            .into_iter()
            .collect();
        let pixels = hits
            .into_par_iter()
            .zip(faces)
            .map(|(h, face)| {
                let h = h?;
                let irradiance = match face {
                    Some(k) => labels[&(h.polygon, k)]
                        .iter()
                        .map(|l| l.irradiance_at(scene, h.polygon, &h.x))
                        .fold(Irradiance::ZERO, add_irradiance),
                    None => Irradiance::ZERO,
                };
                Some(PixelHit {
                    polygon: h.polygon,
                    x: h.x,
                    face,
                    irradiance,
                })
            })
            .collect();
        ExactImage {
            width,
            height,
            pixels,
        }
    })
}

/// The face (index into the receiver's faces) of the receiver's arrangement holding the hit.
fn face_of(shadows: &Shadows, h: &Hit) -> Option<usize> {
    let ra = &shadows.receivers[h.polygon];
    let f = ra
        .arrangement
        .face_at(&drop_axis(&h.x, ra.axis).coords().clone());
    ra.faces.binary_search_by_key(&f, |rf| rf.face).ok()
}
