//! Exact point location in a solid: inside, on the boundary, or outside.
//!
//! A point on a face (in its plane and in the closed polygon) is on the boundary. Otherwise the
//! point is not on the surface and the parity of the crossings of a ray decides: the ray has the
//! direction `(1, k, k²)` for `k = 2, 3, 4, ...`; a direction is abandoned, exactly, when the ray
//! lies in a face's plane or meets a face on its boundary (an edge or a vertex). This
//! terminates: the directions lie on the moment curve, so a plane through the point contains at
//! most two of them, and the directions that hit an edge or a vertex, or lie in a face plane,
//! all lie in one of finitely many such planes.

use super::geom::{point_in_polygon, project, sgn, BBox, Loc, P2};
use super::model::Scene;
use crate::kernel::{vec3, Point3};
use crate::num::filter::{self, Pred};
use crate::num::{Interval, Ring, Sign, Q};

/// A face's geometry prepared for exact queries.
#[derive(Clone, Debug)]
pub(crate) struct FaceGeom {
    pub(crate) normal: [Q; 3],
    pub(crate) offset: Q,
    pub(crate) axis: usize,
    pub(crate) pts3: Vec<Point3<Q>>,
    pub(crate) pts2: Vec<P2>,
    pub(crate) bbox: BBox,
    /// Enclosures of `normal` and `offset`: the input of [`FaceGeom::side`]'s filter.
    enc: ([Interval; 3], Interval),
}

impl FaceGeom {
    /// From the points of a valid polygon and its plane.
    pub(crate) fn new(pts3: Vec<Point3<Q>>, normal: [Q; 3], offset: Q) -> FaceGeom {
        let axis = super::geom::drop_axis(&normal);
        let pts2 = pts3.iter().map(|p| project(p, axis)).collect();
        let bbox = BBox::of(pts3.iter());
        let enc = (
            normal.each_ref().map(Interval::enclosing),
            Interval::enclosing(&offset),
        );
        FaceGeom {
            normal,
            offset,
            axis,
            pts3,
            pts2,
            bbox,
            enc,
        }
    }
    /// The side of this face's plane `p` lies on: the sign of [`FaceGeom::value`], decided in
    /// interval arithmetic on the enclosures when they prove it, else exactly (counted as
    /// [`Pred::Facing`], filtered or exact; never approximate, as `geom::orient2`).
    pub(crate) fn side(&self, p: &Point3<Q>) -> Sign {
        let (n, o) = &self.enc;
        filter::proven_or_exact(
            Pred::Facing,
            || (vec3::dot(n, &p.enclose()) - *o).sign(),
            || sgn(&self.value(p)),
        )
    }
    /// `normal · p - offset`.
    pub(crate) fn value(&self, p: &Point3<Q>) -> Q {
        super::geom::plane_value(&self.normal, &self.offset, p)
    }
    /// Where a point of this face's plane lies relative to the polygon.
    pub(crate) fn locate_in_plane(&self, p: &Point3<Q>) -> Loc {
        if !self.bbox.contains(p) {
            return Loc::Outside;
        }
        point_in_polygon(&project(p, self.axis), &self.pts2)
    }
}

/// The scene's faces and solid boxes, prepared once for the validation passes.
#[derive(Clone, Debug)]
pub(crate) struct Geometry {
    pub(crate) faces: Vec<FaceGeom>,
    pub(crate) solid_boxes: Vec<BBox>,
}

impl Geometry {
    pub(crate) fn new(scene: &Scene) -> Geometry {
        let faces: Vec<FaceGeom> = scene
            .polygons
            .iter()
            .map(|p| {
                FaceGeom::new(
                    p.vertices
                        .iter()
                        .map(|&v| scene.vertices[v].clone())
                        .collect(),
                    p.normal.clone(),
                    p.offset.clone(),
                )
            })
            .collect();
        let solid_boxes = scene
            .solids
            .iter()
            .map(|s| {
                let mut r = s.polygons.clone();
                let first = faces[r.next().expect("a solid has faces")].bbox.clone();
                r.fold(first, |b, f| b.union(&faces[f].bbox))
            })
            .collect();
        Geometry { faces, solid_boxes }
    }
}

/// Where `p` lies relative to solid `solid` (a closed solid; for a lamina, `Inside` is never
/// returned, only `Boundary` or `Outside`).
pub(crate) fn locate(scene: &Scene, geo: &Geometry, solid: usize, p: &Point3<Q>) -> Loc {
    if !geo.solid_boxes[solid].contains(p) {
        return Loc::Outside;
    }
    let faces = &geo.faces[scene.solids[solid].polygons.clone()];
    let sides: Vec<Sign> = faces.iter().map(|f| f.side(p)).collect();
    for (f, v) in faces.iter().zip(&sides) {
        if *v == Sign::Zero && f.locate_in_plane(p) != Loc::Outside {
            return Loc::Boundary;
        }
    }
    if !scene.solids[solid].kind.is_closed_volume() {
        return Loc::Outside;
    }
    let mut k: i64 = 2;
    loop {
        let d = [Q::from_i64(1), Q::from_i64(k), Q::from_i64(k * k)];
        if let Some(inside) = ray_parity(faces, &sides, p, &d) {
            return if inside { Loc::Inside } else { Loc::Outside };
        }
        k += 1;
    }
}

/// Crossing parity of the ray `p + t d`, `t > 0`, with the faces (`sides`: the side of each
/// face's plane `p` lies on); `None` when the ray is
/// degenerate (lies in a face plane, or meets a face's boundary).
fn ray_parity(faces: &[FaceGeom], sides: &[Sign], p: &Point3<Q>, d: &[Q; 3]) -> Option<bool> {
    let mut inside = false;
    for (f, &sv) in faces.iter().zip(sides) {
        let nd = vec3::dot(&f.normal, d);
        let snd = sgn(&nd);
        if snd == Sign::Zero {
            if sv == Sign::Zero {
                return None;
            }
            continue;
        }
        // p + t d on the plane: v + t nd = 0, t = -v / nd > 0 iff signs differ.
        if sv == Sign::Zero || sv == snd {
            continue;
        }
        let t = -f.value(p) / nd;
        let h = p.add_scaled(&t, d);
        match f.locate_in_plane(&h) {
            Loc::Inside => inside = !inside,
            Loc::Boundary => return None,
            Loc::Outside => {}
        }
    }
    Some(inside)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::filter::Arithmetic;
    use crate::num::RationalBackend;

    fn q(n: i64, d: i64) -> Q {
        Q::from_ratio(n, d)
    }

    /// `FaceGeom::side` is the exact sign of the plane value, in every mode: on generic points,
    /// points of the plane (exact zeros), and points `2^-60` off it, where the interval filter
    /// must hand over to exact arithmetic (counted).
    #[test]
    fn side_is_the_exact_sign_of_the_plane_value() {
        // the triangle (1/3, 0, 2/7), (5/3, 1/11, 1/7), (2/9, 4/3, 3/5) and its plane
        let pts = [
            [q(1, 3), q(0, 1), q(2, 7)],
            [q(5, 3), q(1, 11), q(1, 7)],
            [q(2, 9), q(4, 3), q(3, 5)],
        ]
        .map(Point3::new);
        let u = vec3::sub(pts[1].coords(), pts[0].coords());
        let v = vec3::sub(pts[2].coords(), pts[0].coords());
        let n = vec3::cross(&u, &v);
        let offset = vec3::dot(&n, pts[0].coords());
        let f = FaceGeom::new(pts.to_vec(), n.clone(), offset);
        let tiny = (0..60).fold(Q::one(), |x, _| x * q(1, 2));
        let mut points: Vec<Point3<Q>> = Vec::new();
        for k in 1..8i64 {
            // in the plane: p0 + (k/5) u - (3/k) v
            let (a, b) = (q(k, 5), q(-3, k));
            let c = |i: usize| {
                pts[0].coords()[i].clone() + a.clone() * u[i].clone() + b.clone() * v[i].clone()
            };
            let on = [c(0), c(1), c(2)];
            points.push(Point3::new(on.clone()));
            // 2^-60 off it along the normal, on both sides, and far off it
            for s in [tiny.clone(), -tiny.clone(), q(k, 3), q(-k, 2)] {
                points.push(Point3::new(
                    [0, 1, 2].map(|i| on[i].clone() + s.clone() * n[i].clone()),
                ));
            }
        }
        let mut signs = [0usize; 3];
        for p in &points {
            let want = sgn(&f.value(p));
            signs[(want as i8 + 1) as usize] += 1;
            for mode in [Arithmetic::Filtered, Arithmetic::Exact, Arithmetic::F64] {
                assert_eq!(
                    filter::with_arithmetic(mode, || f.side(p)),
                    want,
                    "{mode:?} {p:?}"
                );
            }
        }
        assert_eq!(signs, [14, 7, 14]);
        // a point 2^-60 off the plane is decided exactly, a far one by the filter
        filter::take();
        f.side(&points[1]);
        let st = filter::take();
        assert_eq!((st.filtered(Pred::Facing), st.exact(Pred::Facing)), (0, 1));
        f.side(&points[3]);
        let st = filter::take();
        assert_eq!((st.filtered(Pred::Facing), st.exact(Pred::Facing)), (1, 0));
    }
}
