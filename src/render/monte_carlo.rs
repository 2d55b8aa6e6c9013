//! The Monte Carlo image of `penumbra render --samples N`: the noisy comparison for the exact
//! image. Each pixel shows the same exact hit point ([`super::first_hit`]); each light is
//! sampled at `N` points — a point light at its one point (no noise), a linear light
//! uniformly along the segment, an area light uniformly over its polygon (triangulated
//! exactly, triangles picked by area) — from a ChaCha8 stream of a fixed key whose stream
//! number is the pixel's index, so the image does not depend on the thread count. The
//! estimator is the mean of the integrand times the light's measure (1, its length, its
//! area): `V cos θ / r²` (point, linear) and `V cos θ cos θ' / r²` (area; emitting on the side
//! of its counter-clockwise normal). The occlusion `V` is an f64 ray cast (the hit point
//! rounded to doubles, every polygon but the receiver's plane-crossing tested with a relative
//! tolerance of 1e-9 on the plane distances): this image is the approximation, not the product.

use super::camera::Camera;
use super::raster::{hits, on_pool, RenderError};
use crate::kernel::{dominant_axis, newell_normal, triangulate, Point2};
use crate::num::{RationalBackend, Q};
use crate::scene::{Light, PolygonId, Scene};
use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// The key of every pixel's random stream.
pub const SEED: u64 = 0x7065_6e75_6d62_7261;

/// A pixel of the Monte Carlo image.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct McPixel {
    /// The polygon shown.
    pub polygon: PolygonId,
    /// The estimated irradiance.
    pub value: f64,
    /// The estimator's standard error from the samples' variance (0 with one sample).
    pub std_error: f64,
}

/// A Monte Carlo image: per pixel, row by row from the top (`None`: background).
#[derive(Clone, Debug, PartialEq)]
pub struct McImage {
    /// Pixels per row.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// Light samples per light and pixel.
    pub samples: usize,
    /// `width × height` pixels, row-major.
    pub pixels: Vec<Option<McPixel>>,
}

impl McImage {
    /// The estimated irradiance per pixel (`None`: background), for tone mapping.
    pub fn values(&self) -> Vec<Option<f64>> {
        self.pixels
            .iter()
            .map(|p| p.as_ref().map(|h| h.value))
            .collect()
    }
}

type V3 = [f64; 3];

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn unit(v: V3) -> V3 {
    let n = dot(v, v).sqrt();
    v.map(|c| c / n)
}
fn lerp(a: V3, b: V3, t: f64) -> V3 {
    [0, 1, 2].map(|k| a[k] + t * (b[k] - a[k]))
}
fn approx(v: &[Q; 3]) -> V3 {
    [0, 1, 2].map(|k| RationalBackend::to_f64(&v[k]))
}

/// A polygon as the f64 ray cast needs it.
struct Occluder {
    normal: V3,
    offset: f64,
    axis: usize,
    ring: Vec<[f64; 2]>,
}

impl Occluder {
    fn new(scene: &Scene, p: PolygonId) -> Occluder {
        let poly = &scene.polygons[p];
        let axis = dominant_axis(&poly.normal);
        let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
        Occluder {
            normal: approx(&poly.normal),
            offset: RationalBackend::to_f64(&poly.offset),
            axis,
            ring: scene
                .polygon_points(p)
                .map(|v| {
                    let c = v.approx();
                    [c[i], c[j]]
                })
                .collect(),
        }
    }

    /// Whether the open segment `x y` crosses the polygon (f64, with a tolerance).
    fn blocks(&self, x: V3, y: V3) -> bool {
        let (sx, sy) = (
            dot(self.normal, x) - self.offset,
            dot(self.normal, y) - self.offset,
        );
        let scale = dot(self.normal, self.normal).sqrt()
            * (dot(x, x).sqrt() + dot(y, y).sqrt() + 1.0)
            * 1e-9;
        if !((sx > scale && sy < -scale) || (sx < -scale && sy > scale)) {
            return false;
        }
        let p = lerp(x, y, sx / (sx - sy));
        let (i, j) = ((self.axis + 1) % 3, (self.axis + 2) % 3);
        let (u, v) = (p[i], p[j]);
        let n = self.ring.len();
        let mut inside = false;
        for k in 0..n {
            let (a, b) = (self.ring[k], self.ring[(k + 1) % n]);
            if (a[1] > v) != (b[1] > v) && u < a[0] + (v - a[1]) * (b[0] - a[0]) / (b[1] - a[1]) {
                inside = !inside;
            }
        }
        inside
    }
}

/// A light as the sampler needs it.
enum Sampler {
    Point(V3),
    Linear {
        a: V3,
        b: V3,
        length: f64,
    },
    Area {
        /// Triangles and their cumulative areas.
        triangles: Vec<[V3; 3]>,
        cumulative: Vec<f64>,
        area: f64,
        normal: V3,
    },
    /// A point light at infinity: the unit direction, and a distance beyond the scene.
    Distant {
        dir: V3,
        far: f64,
    },
    /// A polygon of directions, sampled uniformly in its chart `h·y = 1` (the frame's light
    /// plane, `scene::DistantFrame`): `dω = dA / (|h| |y|³)`.
    DistantArea {
        /// The chart polygon's triangles and their cumulative areas.
        triangles: Vec<[V3; 3]>,
        cumulative: Vec<f64>,
        area: f64,
        /// `|h|`.
        pole: f64,
        far: f64,
    },
}

impl Sampler {
    fn new(scene: &Scene, index: usize) -> Sampler {
        // beyond the scene from any point of it: its bounding box's diagonal, and more
        let far = {
            let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
            for v in &scene.vertices {
                let c = v.approx();
                for k in 0..3 {
                    lo[k] = lo[k].min(c[k]);
                    hi[k] = hi[k].max(c[k]);
                }
            }
            let d = sub(hi, lo);
            4.0 * dot(d, d).sqrt() + 1.0
        };
        match &scene.lights[index] {
            Light::Distant(d) => Sampler::Distant {
                dir: unit(approx(d)),
                far,
            },
            Light::DistantArea(_) => {
                let f = scene
                    .distant_frame(index)
                    .expect("a light at infinity has a frame");
                let Light::Area(pts) = &f.scene.lights[0] else {
                    unreachable!("the frame holds an area light")
                };
                let (triangles, cumulative, area, _) = triangles_of(pts);
                let h = approx(&f.pole);
                Sampler::DistantArea {
                    triangles,
                    cumulative,
                    area,
                    pole: dot(h, h).sqrt(),
                    far,
                }
            }
            light => Sampler::finite(light),
        }
    }

    fn finite(light: &Light) -> Sampler {
        match light {
            Light::Point(p) => Sampler::Point(p.approx()),
            Light::Linear([a, b]) => {
                let (a, b) = (a.approx(), b.approx());
                let d = sub(b, a);
                Sampler::Linear {
                    a,
                    b,
                    length: dot(d, d).sqrt(),
                }
            }
            Light::Area(pts) => {
                let (triangles, cumulative, area, n) = triangles_of(pts);
                Sampler::Area {
                    triangles,
                    cumulative,
                    area,
                    normal: unit(approx(&n)),
                }
            }
            Light::Distant(_) | Light::DistantArea(_) => unreachable!("handled by Sampler::new"),
        }
    }

    /// Where the segment from `x` towards sample `y` ends: `y`, or far along a direction.
    fn target(&self, x: V3, y: V3) -> V3 {
        match self {
            Sampler::Distant { far, .. } | Sampler::DistantArea { far, .. } => {
                let u = unit(y);
                [0, 1, 2].map(|k| x[k] + far * u[k])
            }
            _ => y,
        }
    }

    /// The integrand's value at light point `y` seen from `x` (unit normal `n`), visibility
    /// aside, times the light's measure.
    fn integrand(&self, x: V3, n: V3, y: V3) -> f64 {
        let v = sub(y, x);
        let r2 = dot(v, v);
        let r = r2.sqrt();
        let cos = dot(n, v) / r;
        if cos <= 0.0 || r2 == 0.0 {
            return 0.0;
        }
        match self {
            Sampler::Distant { .. } => return dot(n, unit(y)).max(0.0),
            Sampler::DistantArea { area, pole, .. } => {
                let r = dot(y, y).sqrt();
                let cos = dot(n, y) / r;
                return if cos > 0.0 {
                    area * cos / (pole * r * r * r)
                } else {
                    0.0
                };
            }
            _ => {}
        }
        match self {
            Sampler::Point(_) => cos / r2,
            Sampler::Linear { length, .. } => length * cos / r2,
            Sampler::Area { area, normal, .. } => {
                let cos_l = -dot(*normal, v) / r;
                if cos_l <= 0.0 {
                    0.0
                } else {
                    area * cos * cos_l / r2
                }
            }
            Sampler::Distant { .. } | Sampler::DistantArea { .. } => unreachable!("above"),
        }
    }

    fn sample(&self, rng: &mut ChaCha8Rng) -> V3 {
        match self {
            Sampler::Point(p) => *p,
            Sampler::Distant { dir, .. } => *dir,
            Sampler::DistantArea {
                triangles,
                cumulative,
                area,
                ..
            } => pick_in(triangles, cumulative, *area, rng),
            Sampler::Linear { a, b, .. } => lerp(*a, *b, uniform(rng)),
            Sampler::Area {
                triangles,
                cumulative,
                area,
                ..
            } => pick_in(triangles, cumulative, *area, rng),
        }
    }
}

/// A uniform point of the triangles (cumulative areas `cumulative`, total `area`).
fn pick_in(triangles: &[[V3; 3]], cumulative: &[f64], area: f64, rng: &mut ChaCha8Rng) -> V3 {
    let pick = uniform(rng) * area;
    let k = cumulative
        .iter()
        .position(|&c| pick < c)
        .unwrap_or(triangles.len().saturating_sub(1));
    let [a, b, c] = triangles[k];
    let (s, t) = (uniform(rng).sqrt(), uniform(rng));
    [0, 1, 2].map(|i| (1.0 - s) * a[i] + s * (1.0 - t) * b[i] + s * t * c[i])
}

/// A planar polygon's exact triangulation in f64: triangles, cumulative areas, area, and its
/// Newell normal.
fn triangles_of(pts: &[crate::kernel::Point3<Q>]) -> (Vec<[V3; 3]>, Vec<f64>, f64, [Q; 3]) {
    let refs: Vec<_> = pts.iter().collect();
    let n = newell_normal(&refs);
    let axis = dominant_axis(&n);
    let ring: Vec<Point2<Q>> = pts.iter().map(|p| p.drop_axis(axis)).collect();
    let tris = triangulate(&ring, &[]).unwrap_or_default();
    let mut triangles = Vec::with_capacity(tris.len());
    let mut cumulative = Vec::with_capacity(tris.len());
    let mut area = 0.0;
    for t in tris {
        let [a, b, c] = t.map(|i| pts[i].approx());
        let c2 = cross(sub(b, a), sub(c, a));
        area += dot(c2, c2).sqrt() / 2.0;
        triangles.push([a, b, c]);
        cumulative.push(area);
    }
    (triangles, cumulative, area, n)
}

/// A uniform double in `[0, 1)` (53 random bits).
fn uniform(rng: &mut ChaCha8Rng) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// The Monte Carlo image of `scene` through `camera`, `width × height` pixels, `samples`
/// light points per light and pixel, on `threads` workers (the image does not depend on it).
/// Module docs.
///
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::{RationalBackend, Q};
/// use penumbra::render::{render_monte_carlo, Camera};
/// use penumbra::scene::{CameraSpec, Light, Scene};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let scene = Scene::builder()
///     .add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)])
///     .add_light(Light::Point(p(0, 0, 3)))
///     .build()
///     .unwrap();
/// let q = |v: [i64; 3]| v.map(Q::from_i64_exact);
/// let spec = CameraSpec::new(q([0, 0, 10]), q([0, 0, 0]), q([0, 1, 0]), Q::from_i64_exact(30)).unwrap();
/// let img = render_monte_carlo(&scene, &Camera::new(&spec), 3, 3, 4, Some(1)).unwrap();
/// // a point light: no noise
/// assert!((img.pixels[4].unwrap().value - 1.0 / 9.0).abs() < 1e-15);
/// ```
pub fn render_monte_carlo(
    scene: &Scene,
    camera: &Camera,
    width: u32,
    height: u32,
    samples: usize,
    threads: Option<usize>,
) -> Result<McImage, RenderError> {
    if width == 0 || height == 0 {
        return Err(RenderError::EmptyImage);
    }
    let samples = samples.max(1);
    let occluders: Vec<Occluder> = (0..scene.polygons.len())
        .map(|p| Occluder::new(scene, p))
        .collect();
    let lights: Vec<Sampler> = (0..scene.lights.len())
        .map(|i| Sampler::new(scene, i))
        .collect();
    on_pool(threads, || {
        let hits = hits(camera, scene, width, height);
        let pixels = hits
            .into_par_iter()
            .enumerate()
            .map(|(index, h)| {
                let h = h?;
                let x = approx(&h.x);
                let n = unit(occluders[h.polygon].normal);
                let mut rng = ChaCha8Rng::seed_from_u64(SEED);
                rng.set_stream(index as u64);
                let (mut value, mut variance) = (0.0, 0.0);
                for light in &lights {
                    let count = if matches!(light, Sampler::Point(_) | Sampler::Distant { .. }) {
                        1
                    } else {
                        samples
                    };
                    let (mut sum, mut sum2) = (0.0, 0.0);
                    for _ in 0..count {
                        let y = light.sample(&mut rng);
                        let f = light.integrand(x, n, y);
                        let seen = f > 0.0
                            && occluders
                                .iter()
                                .enumerate()
                                .all(|(p, o)| p == h.polygon || !o.blocks(x, light.target(x, y)));
                        let f = if seen { f } else { 0.0 };
                        sum += f;
                        sum2 += f * f;
                    }
                    let m = count as f64;
                    let mean = sum / m;
                    value += mean;
                    if count > 1 {
                        let var = ((sum2 - m * mean * mean) / (m - 1.0)).max(0.0);
                        variance += var / m;
                    }
                }
                Some(McPixel {
                    polygon: h.polygon,
                    value,
                    std_error: variance.sqrt(),
                })
            })
            .collect();
        McImage {
            width,
            height,
            samples,
            pixels,
        }
    })
}
