//! An area light's visible region moved to another point of the same face, through its
//! delimiters: no visibility computed again. Each ring corner is where the lines of its two
//! edges' delimiters meet in the light's plane `Π`, seen from the new point `x`: a light
//! edge's line stays; occluder edges give the trace on `Π` of the plane through `x` and the
//! first of them whose plane is defined; a polygon's plane gives its trace on `Π`, which
//! stays. The corners are solved exactly (Cramer's rule in the chart of `Π` that drops its
//! dominant normal axis), the fraction is the rings' signed chart area over the light's.
//! On a face of a complete mesh every point sees the same combinatorial view, so this is the
//! view [`super::visible_region`] would compute there.

use super::{AreaDelimiter, AreaView, VisiblePolygon, VisibleRing};
use crate::kernel::{dominant_axis, newell_normal, signed_area2, vec3, Point2, Point3};
use crate::num::{primitive_multiple, ExactRing, RationalBackend, Sign, Q};
use crate::scene::Scene;

/// A line `a u + b v = c` of the chart.
type Line2 = [Q; 3];

/// The light's plane `n · y = c` in the chart dropping axis `k`.
struct Plane {
    n: [Q; 3],
    c: Q,
    k: usize,
}

impl Plane {
    /// The trace of the plane `a · y = b` in the chart: with `y_k = (c − n_i u − n_j v) / n_k`.
    fn trace(&self, a: &[Q; 3], b: &Q) -> Option<Line2> {
        let (k, i, j) = (self.k, (self.k + 1) % 3, (self.k + 2) % 3);
        let s = a[k].clone() / self.n[k].clone();
        let line = [
            a[i].clone() - s.clone() * self.n[i].clone(),
            a[j].clone() - s.clone() * self.n[j].clone(),
            b.clone() - s * self.c.clone(),
        ];
        (!(line[0].is_zero() && line[1].is_zero())).then_some(line)
    }

    fn lift(&self, u: Q, v: Q) -> [Q; 3] {
        let (k, i, j) = (self.k, (self.k + 1) % 3, (self.k + 2) % 3);
        let mut y = [u.clone(), v.clone(), u.clone()];
        y[k] = (self.c.clone() - self.n[i].clone() * u.clone() - self.n[j].clone() * v.clone())
            / self.n[k].clone();
        y[i] = u;
        y[j] = v;
        y
    }
}

/// The line of delimiter `d` in the chart of the light's plane, seen from `x`.
fn line_of(
    scene: &Scene,
    light: &[Point3<Q>],
    plane: &Plane,
    d: &AreaDelimiter,
    x: &[Q; 3],
) -> Option<Line2> {
    match d {
        AreaDelimiter::LightEdge(k) => {
            let (p, q) = (
                light.get(*k)?.coords(),
                light[(*k + 1) % light.len()].coords(),
            );
            // the plane through the edge and the light's normal direction
            let m = vec3::cross(&vec3::sub(q, p), &plane.n);
            plane.trace(&m, &vec3::dot(&m, p))
        }
        AreaDelimiter::Plane(pid) => {
            let poly = scene.polygons.get(*pid)?;
            plane.trace(&poly.normal, &poly.offset)
        }
        AreaDelimiter::Edges(es) => es.iter().find_map(|&e| {
            let ed = scene.edges.get(e)?;
            let (p, q) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
            let m = vec3::cross(&vec3::sub(p, x), &vec3::sub(q, x));
            plane.trace(&m, &vec3::dot(&m, x))
        }),
    }
}

/// Where two chart lines meet (Cramer's rule); `None` when parallel.
fn meet(l: &Line2, m: &Line2) -> Option<(Q, Q)> {
    let det = l[0].clone() * m[1].clone() - m[0].clone() * l[1].clone();
    if det.is_zero() {
        return None;
    }
    let u = (l[2].clone() * m[1].clone() - m[2].clone() * l[1].clone()) / det.clone();
    let v = (l[0].clone() * m[2].clone() - m[0].clone() * l[2].clone()) / det;
    Some((u, v))
}

impl AreaView {
    /// This view of the area light `light` (the scene's polygon, as given to
    /// [`super::visible_region`]) moved to the point `x` of the same face (module docs):
    /// every ring corner recomputed from its two delimiters. `None` when two delimiters' lines
    /// are parallel there or a delimiter has no line (`x` on an occluder edge's line), or when
    /// a ring's orientation flips or the fraction leaves `(0, 1]` (`x` not on the face).
    ///
    /// ```
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::{RationalBackend, Q};
    /// use penumbra::scene::Scene;
    /// use penumbra::shadow::visible_region;
    /// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    /// let mut b = Scene::builder();
    /// b.add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)]);
    /// b.add_lamina(vec![p(0, -4, 1), p(2, -4, 1), p(2, 4, 1), p(0, 4, 1)]);
    /// let scene = b.build().unwrap();
    /// let light = vec![p(-2, -2, 2), p(-2, 2, 2), p(2, 2, 2), p(2, -2, 2)];
    /// let q = |v: [i64; 3]| v.map(Q::from_i64_exact);
    /// let view = visible_region(&scene, 0, &q([0, 0, 0]), &light);
    /// // a little to the left the blocker's shadow edge moves: x ≥ 1/4 hidden at height 2
    /// let x = [Q::from_ratio(-1, 4), Q::from_i64_exact(0), Q::from_i64_exact(0)];
    /// let moved = view.moved_to(&scene, &light, &x).unwrap();
    /// assert_eq!(moved.fraction, Q::from_ratio(9, 16));
    /// assert_eq!(moved.fraction, visible_region(&scene, 0, &x, &light).fraction);
    /// ```
    pub fn moved_to(&self, scene: &Scene, light: &[Point3<Q>], x: &[Q; 3]) -> Option<AreaView> {
        if self.polygons.is_empty() {
            return Some(self.clone());
        }
        let refs: Vec<&Point3<Q>> = light.iter().collect();
        let n = primitive_multiple(&newell_normal(&refs));
        let plane = Plane {
            k: dominant_axis(&n),
            c: vec3::dot(&n, light.first()?.coords()),
            n,
        };
        let down =
            |y: &[Q; 3]| Point2::new([y[(plane.k + 1) % 3].clone(), y[(plane.k + 2) % 3].clone()]);
        let lring: Vec<Point2<Q>> = light.iter().map(|l| down(l.coords())).collect();
        let light_area2 = signed_area2(&lring);
        let mut area2 = Q::from_i64_exact(0);
        let mut ring_moved = |r: &VisibleRing| -> Option<VisibleRing> {
            let m = r.points.len();
            let lines: Vec<Line2> = r
                .delimiters
                .iter()
                .map(|d| line_of(scene, light, &plane, d, x))
                .collect::<Option<_>>()?;
            let mut points = Vec::with_capacity(m);
            for i in 0..m {
                let (u, v) = meet(&lines[(i + m - 1) % m], &lines[i])?;
                points.push(plane.lift(u, v));
            }
            let before = signed_area2(&r.points.iter().map(down).collect::<Vec<_>>());
            let after = signed_area2(&points.iter().map(down).collect::<Vec<_>>());
            if before.exact_sign() != after.exact_sign() {
                return None;
            }
            area2 += after;
            Some(VisibleRing {
                points,
                delimiters: r.delimiters.clone(),
            })
        };
        let mut polygons = Vec::with_capacity(self.polygons.len());
        for p in &self.polygons {
            polygons.push(VisiblePolygon {
                outer: ring_moved(&p.outer)?,
                holes: p.holes.iter().map(&mut ring_moved).collect::<Option<_>>()?,
            });
        }
        let fraction = area2 / light_area2;
        if fraction.exact_sign() != Sign::Positive || fraction > Q::from_i64_exact(1) {
            return None;
        }
        Some(AreaView { polygons, fraction })
    }
}
