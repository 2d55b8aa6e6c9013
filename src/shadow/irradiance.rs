//! Irradiance from a face's combinatorial label: what a radiosity or rendering user lights
//! the mesh with. A point light has intensity 1 (`E = cos θ / r²`); a linear light is
//! isotropic with intensity 1 per unit length (`E = ∫ cos θ / r² dℓ` over its visible parts,
//! in closed form). Everything exact is kept exact — the visible parts' parameters, the
//! squared distances, the numerators of the closed form — and the few square roots and
//! divisions are taken in outward-rounded interval arithmetic ([`Interval`]), so each value
//! comes with a proven error bound.
//!
//! [`FaceLight::irradiance_at`] evaluates a face's label at any point of the face: a point
//! light's `seen`, and a linear light's visible parts moved to that point through their
//! delimiters (an end of the light stays, a plane the light crosses stays, the plane through
//! the point and a grazed edge meets the light where the part now ends) — no visibility is
//! computed again. An area light's visible region is moved the same way
//! ([`super::AreaView::moved_to`]: each ring corner the meet of its two delimiters' lines).
//!
//! ```
//! use penumbra::num::{RationalBackend, Q};
//! use penumbra::shadow::irradiance::point_irradiance;
//! let q = |v| Q::from_i64_exact(v);
//! // a floor point 3 below a light straight above it, then 4 to the side: cos θ / r² =
//! // 1/9 and (3/5) / 25 = 3/125
//! let up = [q(0), q(0), q(1)];
//! let e = point_irradiance(&up, &[q(0), q(0), q(3)], &[q(0), q(0), q(0)]);
//! assert!((e.value - 1.0 / 9.0).abs() <= e.error + 1e-17);
//! let e = point_irradiance(&up, &[q(4), q(0), q(3)], &[q(0), q(0), q(0)]);
//! assert!((e.value - 3.0 / 125.0).abs() <= e.error + 1e-17 && e.error < 1e-15);
//! ```

use super::{FaceLight, LightDelimiter, VisiblePart};
use crate::kernel::vec3;
use crate::num::{ExactRing, Interval, RationalBackend, Ring, Q};
use crate::scene::{Light, PolygonId, Scene};

/// The origin: where a distant area light's chart of directions is seen from.
fn origin() -> [Q; 3] {
    [Q::zero(), Q::zero(), Q::zero()]
}

/// An irradiance and a proven bound on its error: the exact value lies in
/// `[value − error, value + error]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Irradiance {
    /// The nearest double to the enclosure's middle.
    pub value: f64,
    /// The enclosure's half width, rounded up (0 when exact).
    pub error: f64,
}

impl Irradiance {
    /// Exactly zero.
    pub const ZERO: Irradiance = Irradiance {
        value: 0.0,
        error: 0.0,
    };

    fn of(iv: Interval) -> Irradiance {
        if !iv.is_finite() {
            return Irradiance {
                value: f64::INFINITY,
                error: f64::INFINITY,
            };
        }
        let value = iv.mid();
        let error = (iv.hi() - value).max(value - iv.lo());
        Irradiance {
            value,
            error: if error > 0.0 { error.next_up() } else { 0.0 },
        }
    }
}

fn div(a: Interval, b: Interval) -> Interval {
    match b.inv() {
        Some(i) => a * i,
        None => Interval::new(f64::NEG_INFINITY, f64::INFINITY),
    }
}

/// The irradiance at `x` of a point light of intensity 1 at `light`, on a surface of outward
/// normal `normal` (any length): `max(0, cos θ) / r²`. Visibility is the caller's.
pub fn point_irradiance(normal: &[Q; 3], light: &[Q; 3], x: &[Q; 3]) -> Irradiance {
    let v = vec3::sub(light, x);
    let nv = vec3::dot(normal, &v);
    if nv <= Q::zero() {
        return Irradiance::ZERO;
    }
    let (nn, vv) = (vec3::dot(normal, normal), vec3::dot(&v, &v));
    // (n·v) / (|n| |v|³)
    let den = Interval::enclosing(&nn).sqrt()
        * Interval::enclosing(&vv)
        * Interval::enclosing(&vv).sqrt();
    Irradiance::of(div(Interval::enclosing(&nv), den))
}

/// The irradiance of a point light at infinity in direction `d` (intensity 1: irradiance 1
/// on a surface facing it), on a surface of outward normal `normal`: `max(0, cos θ)`.
/// Visibility is the caller's.
///
/// ```
/// use penumbra::num::{RationalBackend, Q};
/// use penumbra::shadow::irradiance::distant_irradiance;
/// let q = |v| Q::from_i64_exact(v);
/// // the sun 3-4-5 above the horizon: cos θ = 4/5
/// let e = distant_irradiance(&[q(0), q(0), q(7)], &[q(3), q(0), q(4)]);
/// assert!((e.value - 0.8).abs() <= e.error + 1e-17);
/// ```
pub fn distant_irradiance(normal: &[Q; 3], d: &[Q; 3]) -> Irradiance {
    let nd = vec3::dot(normal, d);
    if nd <= Q::zero() {
        return Irradiance::ZERO;
    }
    let den = Interval::enclosing(&vec3::dot(normal, normal)).sqrt()
        * Interval::enclosing(&vec3::dot(d, d)).sqrt();
    Irradiance::of(div(Interval::enclosing(&nd), den))
}

/// The irradiance at `x` of the parts `[t0, t1]` of the linear light `a b` (isotropic,
/// intensity 1 per unit length), on a surface of outward normal `normal`: with `w = a − x`,
/// `d = b − a`, `u(t) = |w + t d|² = A t² + B t + C` and `Δ = 4AC − B²`,
/// `E = 2|d| / (|n| Δ) · [F(t) / √u(t)]` from `t0` to `t1`, `F(t) = (n·w)(2At + B) −
/// (n·d)(Bt + 2C)` (exact rationals but for the roots). Infinite when `x` lies on the light's
/// line (`Δ = 0`) with a part to see. Visibility (which parts) is the caller's; the parts
/// must see the front of the surface, as visible parts do.
pub fn linear_irradiance(
    normal: &[Q; 3],
    [a, b]: [&[Q; 3]; 2],
    parts: &[(Q, Q)],
    x: &[Q; 3],
) -> Irradiance {
    if parts.is_empty() {
        return Irradiance::ZERO;
    }
    let w = vec3::sub(a, x);
    let d = vec3::sub(b, a);
    let big_a = vec3::dot(&d, &d);
    let big_b = Q::from_i64_exact(2) * vec3::dot(&w, &d);
    let big_c = vec3::dot(&w, &w);
    let delta =
        Q::from_i64_exact(4) * big_a.clone() * big_c.clone() - big_b.clone() * big_b.clone();
    if delta.is_zero() {
        return Irradiance::of(Interval::new(f64::NEG_INFINITY, f64::INFINITY));
    }
    let (nw, nd) = (vec3::dot(normal, &w), vec3::dot(normal, &d));
    let two = Q::from_i64_exact(2);
    let term = |t: &Q| -> Interval {
        let f = nw.clone() * (two.clone() * big_a.clone() * t.clone() + big_b.clone())
            - nd.clone() * (big_b.clone() * t.clone() + two.clone() * big_c.clone());
        let u = big_a.clone() * t.clone() * t.clone() + big_b.clone() * t.clone() + big_c.clone();
        div(Interval::enclosing(&f), Interval::enclosing(&u).sqrt())
    };
    let mut sum = Interval::ZERO;
    for (t0, t1) in parts {
        sum = sum + term(t1) - term(t0);
    }
    let nn = vec3::dot(normal, normal);
    let scale = div(
        Interval::point(2.0) * Interval::enclosing(&big_a).sqrt(),
        Interval::enclosing(&nn).sqrt() * Interval::enclosing(&delta),
    );
    let e = scale * sum;
    // the integrand is nonnegative on visible parts: clamp the enclosure's lower end
    let e = Interval::new(e.lo().max(0.0), e.hi().max(0.0));
    Irradiance::of(e)
}

/// The irradiance at `x` of the visible region `view` of an area light (Lambertian, radiance
/// 1: `E = ∫ cos θ cos θ' / r² dA`), on a surface of outward normal `normal` (any length), by
/// Lambert's closed formula: with `r_i = p_i − x` along each ring, `c_i = r_i × r_{i+1}` and
/// `Θ_i` the angle between `r_i` and `r_{i+1}`, `E = −½ Σ Θ_i (n · c_i) / (|n| |c_i|)` over
/// every edge of every ring — outer rings counter-clockwise about the light's normal and holes
/// clockwise, `x` on the light's emitting side, as [`super::visible_region`] gives them (the
/// minus: such rings turn clockwise about the direction from the light to `x`). Exact but
/// for the roots, divisions and arctangents ([`Interval::angle`]).
///
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::{RationalBackend, Q};
/// use penumbra::scene::Scene;
/// use penumbra::shadow::{irradiance::area_irradiance, visible_region};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let mut b = Scene::builder();
/// b.add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)]);
/// let scene = b.build().unwrap();
/// // a unit square light at height 1 over the origin, facing down
/// let light = vec![p(0, 0, 1), p(0, 1, 1), p(1, 1, 1), p(1, 0, 1)];
/// let x = [0, 0, 0].map(Q::from_i64_exact);
/// let e = area_irradiance(&[0, 0, 1].map(Q::from_i64_exact), &visible_region(&scene, 0, &x, &light), &x);
/// // under a corner of a 1 × 1 rectangle at distance 1: 2 · (1/√2) atan(1/√2) / 2
/// let truth = (0.5f64).sqrt() * (0.5f64).sqrt().atan();
/// assert!((e.value - truth).abs() <= e.error + 1e-15 && e.error < 1e-13);
/// ```
pub fn area_irradiance(normal: &[Q; 3], view: &super::AreaView, x: &[Q; 3]) -> Irradiance {
    if view.polygons.is_empty() {
        return Irradiance::ZERO;
    }
    let mut sum = Interval::ZERO;
    let rings = view
        .polygons
        .iter()
        .flat_map(|p| std::iter::once(&p.outer).chain(&p.holes));
    for ring in rings {
        let m = ring.points.len();
        for i in 0..m {
            let (ri, rj) = (
                vec3::sub(&ring.points[i], x),
                vec3::sub(&ring.points[(i + 1) % m], x),
            );
            let c = vec3::cross(&ri, &rj);
            let sin = Interval::enclosing(&vec3::dot(&c, &c)).sqrt(); // |r_i| |r_j| sin Θ
            let cos = Interval::enclosing(&vec3::dot(&ri, &rj)); // |r_i| |r_j| cos Θ
            let theta = Interval::angle(sin, cos);
            sum = sum + theta * div(Interval::enclosing(&vec3::dot(normal, &c)), sin);
        }
    }
    let e = sum
        * div(
            Interval::point(-0.5),
            Interval::enclosing(&vec3::dot(normal, normal)).sqrt(),
        );
    Irradiance::of(Interval::new(e.lo().max(0.0), e.hi().max(0.0)))
}

/// Where the light parameter a delimiter names lies, seen from `x`: an end (0 or 1), the
/// crossing of a polygon's plane (the same from every point), or the meeting of the light's
/// line with the plane through `x` and a grazed edge (the first edge listed whose plane meets
/// the line at one point; on a face they agree). `None` if no edge's plane meets the line at
/// one point.
pub fn delimiter_at(
    scene: &Scene,
    [a, b]: [&[Q; 3]; 2],
    d: &LightDelimiter,
    x: &[Q; 3],
) -> Option<Q> {
    let d_ab = vec3::sub(b, a);
    match d {
        LightDelimiter::End(k) => Some(Q::from_i64_exact(i64::from(*k))),
        LightDelimiter::Plane(p) => {
            // n·(a + t d) = n·v0
            let poly = &scene.polygons[*p];
            let n = &poly.normal;
            let v0 = scene.polygon_points(*p).next()?.coords().clone();
            let den = vec3::dot(n, &d_ab);
            if den.is_zero() {
                return None;
            }
            Some((vec3::dot(n, &v0) - vec3::dot(n, a)) / den)
        }
        LightDelimiter::Edges(es) => es.iter().find_map(|&e| {
            let ed = &scene.edges[e];
            let (p, q) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
            // det[p − x, q − x, a + t d − x] = 0, linear in t
            let m = vec3::cross(&vec3::sub(p, x), &vec3::sub(q, x));
            let den = vec3::dot(&m, &d_ab);
            if den.is_zero() {
                return None;
            }
            Some(-vec3::dot(&m, &vec3::sub(a, x)) / den)
        }),
    }
}

impl FaceLight {
    /// A linear light's visible parts at `x`, a point of the same face, from this label's
    /// delimiters ([`delimiter_at`]): no visibility computed again. `None` for a point light.
    /// Parts whose delimiters no longer bound a part at `x` (`x` outside the face) are
    /// dropped.
    pub fn parts_at(&self, scene: &Scene, x: &[Q; 3]) -> Option<Vec<(Q, Q)>> {
        let (FaceLight::Linear { parts, .. }, Light::Linear([a, b])) =
            (self, &scene.lights[self.light()])
        else {
            return None;
        };
        let ends = [a.coords(), b.coords()];
        Some(
            parts
                .iter()
                .filter_map(|p: &VisiblePart| {
                    let t0 = delimiter_at(scene, ends, &p.delimiters[0], x)?;
                    let t1 = delimiter_at(scene, ends, &p.delimiters[1], x)?;
                    (t0 < t1).then_some((t0, t1))
                })
                .collect(),
        )
    }

    /// The irradiance this label gives at `x`, a point of the face on receiver `receiver`
    /// (module docs; [`FaceLight::parts_at`]): no visibility computed again for point and
    /// linear lights. For an area light the visible region is moved to `x` through its
    /// delimiters ([`super::AreaView::moved_to`]), computed again at `x`
    /// ([`super::visible_region`]) only when that fails.
    /// A label of another kind than the scene's light of that index gives NaN with an infinite
    /// error.
    pub fn irradiance_at(&self, scene: &Scene, receiver: PolygonId, x: &[Q; 3]) -> Irradiance {
        let normal = &scene.polygons[receiver].normal;
        match (self, &scene.lights[self.light()]) {
            (FaceLight::Area { view, .. }, Light::Area(pts)) => {
                return match view.moved_to(scene, pts, x) {
                    Some(moved) => area_irradiance(normal, &moved, x),
                    None => {
                        area_irradiance(normal, &super::visible_region(scene, receiver, x, pts), x)
                    }
                };
            }
            // in the light's frame, where it is a finite polygon; the rings are directions
            (FaceLight::Area { view, light }, Light::DistantArea(_)) => {
                let f = scene
                    .distant_frame(*light)
                    .expect("a light at infinity has a frame");
                let (y, pts) = (f.to_frame(x), super::distant::frame_polygon(&f));
                let moved = view
                    .moved_to(&f.scene, pts, &y)
                    .unwrap_or_else(|| super::visible_region(&f.scene, receiver, &y, pts));
                return area_irradiance(normal, &moved, &origin());
            }
            _ => {}
        }
        self.irradiance_with(scene, receiver, x, || {
            self.parts_at(scene, x).unwrap_or_default()
        })
    }

    /// The irradiance at the point the label was read at (its parts' own parameters, its
    /// own visible region).
    pub fn irradiance_here(&self, scene: &Scene, receiver: PolygonId, x: &[Q; 3]) -> Irradiance {
        self.irradiance_with(scene, receiver, x, || match self {
            FaceLight::Linear { parts, .. } => parts
                .iter()
                .map(|p| (p.from.clone(), p.to.clone()))
                .collect(),
            FaceLight::Point { .. } | FaceLight::Area { .. } => Vec::new(),
        })
    }

    /// The irradiance at `x` with a linear light's parts from `parts`.
    fn irradiance_with(
        &self,
        scene: &Scene,
        receiver: PolygonId,
        x: &[Q; 3],
        parts: impl FnOnce() -> Vec<(Q, Q)>,
    ) -> Irradiance {
        let normal = &scene.polygons[receiver].normal;
        match (self, &scene.lights[self.light()]) {
            (FaceLight::Point { seen: false, .. }, _) => Irradiance::ZERO,
            (FaceLight::Point { .. }, Light::Point(l)) => point_irradiance(normal, l.coords(), x),
            (FaceLight::Point { .. }, Light::Distant(d)) => distant_irradiance(normal, d),
            (FaceLight::Linear { .. }, Light::Linear([a, b])) => {
                linear_irradiance(normal, [a.coords(), b.coords()], &parts(), x)
            }
            (FaceLight::Area { view, .. }, Light::Area(_)) => area_irradiance(normal, view, x),
            // the view's rings are directions (points of the chart `h·d = 1`): seen from 0
            (FaceLight::Area { view, .. }, Light::DistantArea(_)) => {
                area_irradiance(normal, view, &origin())
            }
            _ => Irradiance {
                value: f64::NAN,
                error: f64::INFINITY,
            },
        }
    }
}
