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
use crate::num::{ExactRing, Ring, Sign, Q};

/// A face's geometry prepared for exact queries.
#[derive(Clone, Debug)]
pub(crate) struct FaceGeom {
    pub(crate) normal: [Q; 3],
    pub(crate) offset: Q,
    pub(crate) axis: usize,
    pub(crate) pts3: Vec<Point3<Q>>,
    pub(crate) pts2: Vec<P2>,
    pub(crate) bbox: BBox,
}

impl FaceGeom {
    /// From the points of a valid polygon and its plane.
    pub(crate) fn new(pts3: Vec<Point3<Q>>, normal: [Q; 3], offset: Q) -> FaceGeom {
        let axis = super::geom::drop_axis(&normal);
        let pts2 = pts3.iter().map(|p| project(p, axis)).collect();
        let bbox = BBox::of(pts3.iter());
        FaceGeom {
            normal,
            offset,
            axis,
            pts3,
            pts2,
            bbox,
        }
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
    let values: Vec<Q> = faces.iter().map(|f| f.value(p)).collect();
    for (f, v) in faces.iter().zip(&values) {
        if v.is_zero() && f.locate_in_plane(p) != Loc::Outside {
            return Loc::Boundary;
        }
    }
    if !scene.solids[solid].kind.is_closed_volume() {
        return Loc::Outside;
    }
    let mut k: i64 = 2;
    loop {
        let d = [Q::from_i64(1), Q::from_i64(k), Q::from_i64(k * k)];
        if let Some(inside) = ray_parity(faces, &values, p, &d) {
            return if inside { Loc::Inside } else { Loc::Outside };
        }
        k += 1;
    }
}

/// Crossing parity of the ray `p + t d`, `t > 0`, with the faces; `None` when the ray is
/// degenerate (lies in a face plane, or meets a face's boundary).
fn ray_parity(faces: &[FaceGeom], values: &[Q], p: &Point3<Q>, d: &[Q; 3]) -> Option<bool> {
    let mut inside = false;
    for (f, v) in faces.iter().zip(values) {
        let nd = vec3::dot(&f.normal, d);
        let snd = sgn(&nd);
        let sv = sgn(v);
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
        let t = -(v.clone()) / nd;
        let h = p.add_scaled(&t, d);
        match f.locate_in_plane(&h) {
            Loc::Inside => inside = !inside,
            Loc::Boundary => return None,
            Loc::Outside => {}
        }
    }
    Some(inside)
}
