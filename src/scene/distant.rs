//! Lights at infinity, exactly: the projective frame in which a distant light is a finite one.
//!
//! A light at infinity in direction `d` (or a polygon of such directions) is sent to a finite
//! point by the projective map
//!
//! ```text
//! T(x) = x / (h·x + c),        T⁻¹(y) = c·y / (1 − h·y),
//! ```
//!
//! with a *pole* `h` such that `h·d > 0` for every direction `d` of the light and a *shift*
//! `c > 0` with `h·x + c ≥ 1` at every vertex of the scene. `T` is a bijection from the
//! half-space `h·x + c > 0` (which holds the scene, and every ray `x + t·d`, `t ≥ 0`, from it
//! towards the light) onto the half-space `h·y < 1`; it sends lines to lines and planes to
//! planes, keeps the orientation (its Jacobian determinant is `c / (h·x + c)⁴ > 0`), and sends
//! the point at infinity of direction `d` to the finite point `d / (h·d)` of the plane
//! `h·y = 1`. So the ray from a scene point `x` towards the light is sent to the segment from
//! `T(x)` to the light's image: `x` sees the distant light in the scene iff `T(x)` sees its
//! image in the frame's scene, and every shadow edge, critical point and visible region there
//! is the image of the one in the scene. Nothing is approximated: `T` has rational
//! coefficients.
//!
//! The pole starts from a distant point light's direction, or for a polygon of directions
//! from the sum of the extreme rays of the closed cone of vectors with `h·dᵢ ≥ 0` (every
//! `±dᵢ × dⱼ` in that cone): positive on every `dᵢ` exactly when the directions lie in one
//! open hemisphere and not on one great circle. Of the valid poles, the first one found with
//! small integer coordinates near that vector is taken (rounded to 2, 4, …, 32 bits, each
//! checked exactly), and the shift is a power of two: small numbers in the frame make every
//! later computation cheaper, and every valid pole gives the same shadows. The light's plane in the frame, `h·y = 1`, is the
//! gnomonic chart of the directions about `h`: a distant area light's visible region and its
//! visible fraction are measured there (areas in that plane).

use super::model::{Light, Scene};
use crate::kernel::{newell_normal, vec3, Point3};
use crate::num::{primitive_multiple, ExactRing, RationalBackend, Ring, Sign, Q};
use std::sync::{Arc, OnceLock};

/// The frames of a scene's lights at infinity, made once, on first use. A clone starts empty
/// (a cloned scene may get other lights: `Scene::with_light`), so a frame never outlives the
/// scene it was made for.
#[derive(Debug, Default)]
pub(crate) struct FrameCache(OnceLock<Vec<Option<Arc<DistantFrame>>>>);

impl Clone for FrameCache {
    fn clone(&self) -> Self {
        FrameCache::default()
    }
}

impl Scene {
    /// The exact frame of light `light` if it is at infinity ([`DistantFrame`]), made once
    /// for all the scene's lights at infinity on first use and shared.
    pub fn distant_frame(&self, light: usize) -> Option<Arc<DistantFrame>> {
        let all = self.frames.0.get_or_init(|| {
            (0..self.lights.len())
                .map(|i| DistantFrame::new(self, i).map(Arc::new))
                .collect()
        });
        all.get(light).cloned().flatten()
    }
}

/// The exact projective frame of a light at infinity ([module docs](self)).
///
/// ```
/// use penumbra::kernel::{vec3, Point3};
/// use penumbra::num::{Q, RationalBackend};
/// use penumbra::scene::{DistantFrame, Light, Scene};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let q = |x: i64| Q::from_i64_exact(x);
/// let scene = Scene::builder()
///     .add_box(p(0, 0, 0), p(1, 1, 1))
///     .add_light(Light::Distant([q(1), q(2), q(3)]))
///     .build()
///     .unwrap();
/// let f = DistantFrame::new(&scene, 0).unwrap();
/// // the light is a finite point of the frame: on the chart plane h·y = 1, along d
/// let Light::Point(l) = &f.scene.lights[0] else { panic!("a point light") };
/// assert_eq!(vec3::dot(&f.pole, l.coords()), q(1));
/// assert!(vec3::cross(l.coords(), &[q(1), q(2), q(3)]).iter().all(|c| *c == q(0)));
/// // the map and its inverse
/// let x = [q(1), q(0), q(1)];
/// assert_eq!(f.from_frame(&f.to_frame(&x)), x);
/// ```
#[derive(Clone, Debug)]
pub struct DistantFrame {
    /// The light's index in the scene.
    pub light: usize,
    /// The pole `h`: `h·d > 0` for every direction `d` of the light.
    pub pole: [Q; 3],
    /// The shift `c > 0`: `h·x + c ≥ 1` at every vertex of the scene.
    pub shift: Q,
    /// The scene in the frame: every vertex `x` sent to `T(x)`, the same solids, polygons and
    /// edges with the same indices (normals and planes recomputed, orientations kept), and
    /// one light, the image of this one: a point light, or an area light in the plane
    /// `h·y = 1` oriented towards the scene.
    pub scene: Scene,
}

impl DistantFrame {
    /// The frame of light `light` of `scene`; `None` when it is not a light at infinity.
    pub fn new(scene: &Scene, light: usize) -> Option<DistantFrame> {
        let dirs: Vec<[Q; 3]> = match scene.lights.get(light)? {
            Light::Distant(d) => vec![d.clone()],
            Light::DistantArea(ds) => ds.clone(),
            _ => return None,
        };
        let mut scene = scene.clone(); // with an empty frame cache
        scene.lights.clear();
        let scene = &scene;
        let pole = pole(&dirs)?;
        let min = scene
            .vertices
            .iter()
            .map(|v| vec3::dot(&pole, v.coords()))
            .min_by(|a, b| a.partial_cmp(b).expect("rationals are ordered"))
            .unwrap_or_else(Q::zero);
        // the least integer c ≥ 1 with h·x + c ≥ 1 everywhere: c ≥ 1 − min
        let mut shift = Q::one();
        while shift.clone() + min.clone() < Q::one() {
            shift = shift.clone() + shift.clone();
        }
        let mut f = DistantFrame {
            light,
            pole,
            shift,
            scene: scene.clone(),
        };
        let moved: Vec<Point3<Q>> = scene
            .vertices
            .iter()
            .map(|v| Point3::new(f.to_frame(v.coords())))
            .collect();
        f.scene.vertices = moved;
        f.scene.geometry = None; // the solids' geometry was the unmoved scene's
        for pi in 0..f.scene.polygons.len() {
            let pts: Vec<&Point3<Q>> = f.scene.polygon_points(pi).collect();
            let n = primitive_multiple(&newell_normal(&pts));
            let o = vec3::dot(&n, pts[0].coords());
            let poly = &mut f.scene.polygons[pi];
            poly.normal = n;
            poly.offset = o;
        }
        let image = if dirs.len() == 1 {
            Light::Point(Point3::new(f.direction_to_frame(&dirs[0])))
        } else {
            let mut pts: Vec<Point3<Q>> = dirs
                .iter()
                .map(|d| Point3::new(f.direction_to_frame(d)))
                .collect();
            // lit side towards the scene: the normal opposite to the pole
            let refs: Vec<&Point3<Q>> = pts.iter().collect();
            if vec3::dot(&newell_normal(&refs), &f.pole).exact_sign() == Sign::Positive {
                pts.reverse();
            }
            Light::Area(pts)
        };
        f.scene.lights = vec![image];
        Some(f)
    }

    /// `T(x) = x / (h·x + c)`, for a point `x` with `h·x + c > 0`.
    pub fn to_frame(&self, x: &[Q; 3]) -> [Q; 3] {
        let w = vec3::dot(&self.pole, x) + self.shift.clone();
        x.clone().map(|c| c / w.clone())
    }

    /// `T⁻¹(y) = c·y / (1 − h·y)`, for a point `y` with `h·y < 1`.
    pub fn from_frame(&self, y: &[Q; 3]) -> [Q; 3] {
        let s = self.shift.clone() / (Q::one() - vec3::dot(&self.pole, y));
        y.clone().map(|c| c * s.clone())
    }

    /// The image `d / (h·d)` of the point at infinity of direction `d` (`h·d > 0`).
    pub fn direction_to_frame(&self, d: &[Q; 3]) -> [Q; 3] {
        let w = vec3::dot(&self.pole, d);
        d.clone().map(|c| c / w.clone())
    }

    /// The plane `n·y = o` of the frame as a plane `n'·x = o'` of the scene, with the same
    /// sides: `n·T(x) − o` and `n'·x − o'` have one sign.
    pub fn plane_from_frame(&self, n: &[Q; 3], o: &Q) -> ([Q; 3], Q) {
        // n·x/w − o = ((n − o h)·x − o c) / w, w > 0
        let n2 = [0, 1, 2].map(|k| n[k].clone() - o.clone() * self.pole[k].clone());
        (n2, o.clone() * self.shift.clone())
    }
}

/// The pole of a set of directions ([module docs](self)), `None` unless they lie in one open
/// hemisphere and not on one great circle (one direction: itself, if nonzero). Of the valid
/// poles, a short one: the exact pole's direction rounded to `k` bits per coordinate for
/// `k = 2, 4, 8, …, 32`, the first that is valid (exactly checked), else the exact pole —
/// small numbers in the frame make every later computation cheaper, and any valid pole gives
/// the same shadows.
pub(crate) fn pole(dirs: &[[Q; 3]]) -> Option<[Q; 3]> {
    let exact = exact_pole(dirs)?;
    let valid = |h: &[Q; 3]| positive_on(dirs, h);
    let f = exact.clone().map(|c| c.to_f64());
    let len = f.iter().map(|c| c.abs()).fold(0.0, f64::max);
    if len.is_finite() && len > 0.0 {
        for bits in [2, 4, 8, 16, 32] {
            let scale = f64::from(1u32 << (bits - 1).min(31));
            let h = f.map(|c| Q::from_i64_exact((c / len * scale).round() as i64));
            if valid(&h) {
                return Some(h);
            }
        }
    }
    Some(exact)
}

/// Whether `h·d > 0` for every direction `d`.
fn positive_on(dirs: &[[Q; 3]], h: &[Q; 3]) -> bool {
    dirs.iter()
        .all(|d| vec3::dot(h, d).exact_sign() == Sign::Positive)
}

/// The sum of the extreme rays of the directions' dual cone ([module docs](self)).
fn exact_pole(dirs: &[[Q; 3]]) -> Option<[Q; 3]> {
    let positive = |h: &[Q; 3]| positive_on(dirs, h);
    if dirs.len() == 1 {
        return positive(&dirs[0]).then(|| dirs[0].clone());
    }
    let mut h = [Q::zero(), Q::zero(), Q::zero()];
    for (i, a) in dirs.iter().enumerate() {
        for b in &dirs[i + 1..] {
            let r = vec3::cross(a, b);
            for r in [r.clone(), r.map(|c| -c)] {
                if dirs
                    .iter()
                    .all(|d| vec3::dot(&r, d).exact_sign() != Sign::Negative)
                {
                    h = [0, 1, 2].map(|k| h[k].clone() + r[k].clone());
                }
            }
        }
    }
    positive(&h).then_some(h)
}
