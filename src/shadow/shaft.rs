//! Which scene features can generate an area light's events on a receiver: the two necessary
//! conditions that restrict the candidates of `area_mesh` (both exact, neither drops an
//! event).
//!
//! * **The shaft.** An event on receiver `R` changes what some point `x ∈ R` sees of the
//!   light `L`: the features involved lie on segments from `x` to points of `L`, so inside the
//!   convex hull of `R ∪ L` (the shaft, after Haines and Wallace). A vertex outside the closed
//!   hull, or an edge missing it, generates nothing on `R`.
//! * **Contours.** What `x` sees of the light is bounded by the projections of contour edges
//!   (the two polygons of the edge face `x` differently) and the light's own edges. Along an
//!   event line through `x`, a point `l` of the light and a point of the edge, `x` and `l` lie
//!   on opposite sides of both polygons' planes, so the edge is a contour from `x` iff it is
//!   one from `l`; facing is affine in `l`, so an edge whose two polygons both face every
//!   vertex of the light strictly (or both strictly face away from every vertex) is a contour
//!   from no point of the light and generates no event. A vertex generates events only as an
//!   end of a contour edge.

use crate::kernel::vec3;
use crate::num::{ExactRing, Ring, Sign, Q};
use crate::scene::{EdgeId, Scene};

/// The convex hull of a receiver and a light, as closed half-spaces `n·x ≤ o`, with its
/// bounding box.
pub(super) struct Shaft {
    planes: Vec<([Q; 3], Q)>,
    lo: [Q; 3],
    hi: [Q; 3],
}

impl Shaft {
    /// The hull of `points` (not all in one plane): every plane through three of them with
    /// all on one side.
    pub(super) fn new(points: &[[Q; 3]]) -> Shaft {
        let mut planes: Vec<([Q; 3], Q)> = Vec::new();
        let n = points.len();
        for i in 0..n {
            for j in i + 1..n {
                let u = vec3::sub(&points[j], &points[i]);
                for k in j + 1..n {
                    let w = vec3::cross(&u, &vec3::sub(&points[k], &points[i]));
                    if w.iter().all(|c| c.is_zero()) {
                        continue;
                    }
                    let o = vec3::dot(&w, &points[i]);
                    let signs: Vec<Sign> = points
                        .iter()
                        .map(|p| (vec3::dot(&w, p) - o.clone()).exact_sign())
                        .collect();
                    let plane = if signs.iter().all(|s| *s != Sign::Positive) {
                        (w, o)
                    } else if signs.iter().all(|s| *s != Sign::Negative) {
                        (w.map(|c| -c), -o)
                    } else {
                        continue;
                    };
                    if !planes.contains(&plane) {
                        planes.push(plane);
                    }
                }
            }
        }
        let (mut lo, mut hi) = (points[0].clone(), points[0].clone());
        for p in points {
            for k in 0..3 {
                if p[k] < lo[k] {
                    lo[k] = p[k].clone();
                }
                if p[k] > hi[k] {
                    hi[k] = p[k].clone();
                }
            }
        }
        Shaft { planes, lo, hi }
    }

    /// Whether the closed hull holds `x`.
    pub(super) fn contains(&self, x: &[Q; 3]) -> bool {
        (0..3).all(|k| self.lo[k] <= x[k] && x[k] <= self.hi[k])
            && self.planes.iter().all(|(n, o)| vec3::dot(n, x) <= *o)
    }

    /// Whether the closed segment `a b` meets the closed hull.
    pub(super) fn meets(&self, a: &[Q; 3], b: &[Q; 3]) -> bool {
        if (0..3).any(|k| {
            (a[k] < self.lo[k] && b[k] < self.lo[k]) || (a[k] > self.hi[k] && b[k] > self.hi[k])
        }) {
            return false;
        }
        let (mut t0, mut t1) = (Q::zero(), Q::one());
        for (n, o) in &self.planes {
            let fa = vec3::dot(n, a) - o.clone();
            let fb = vec3::dot(n, b) - o.clone();
            let (pa, pb) = (
                fa.exact_sign() == Sign::Positive,
                fb.exact_sign() == Sign::Positive,
            );
            match (pa, pb) {
                (true, true) => return false,
                (false, false) => continue,
                (true, false) => {
                    let t = fa.clone() / (fa - fb);
                    if t > t0 {
                        t0 = t;
                    }
                }
                (false, true) => {
                    let t = fa.clone() / (fa - fb);
                    if t < t1 {
                        t1 = t;
                    }
                }
            }
            if t0 > t1 {
                return false;
            }
        }
        true
    }
}

/// Whether scene edge `e` is a contour edge from some point of the light with vertices
/// `light` ([module docs](self)): not both its polygons strictly facing, or both strictly
/// facing away from, every vertex.
pub(super) fn may_be_contour(scene: &Scene, e: EdgeId, light: &[[Q; 3]]) -> bool {
    let side = |p: usize| -> Option<Sign> {
        let poly = &scene.polygons[p];
        let first = poly.signed_offset(&light[0]).exact_sign();
        (first != Sign::Zero
            && light[1..]
                .iter()
                .all(|l| poly.signed_offset(l).exact_sign() == first))
        .then_some(first)
    };
    let [p0, p1] = scene.edges[e].polygons;
    match (side(p0), side(p1)) {
        (Some(a), Some(b)) => a != b,
        _ => true,
    }
}
