//! Exact, complete interpenetration test between solids.
//!
//! The interior of a closed solid is its open volume; the "interior" of a lamina is its
//! polygon's relative interior. Two solids interpenetrate when their interiors intersect;
//! touching along faces, edges or vertices is allowed, and so are coplanar overlapping laminae.
//!
//! # Method
//! Solid pairs are prefiltered by bounding boxes (a sweep over x), then face pairs likewise.
//! For a face `f` (of solid `A`) and a solid `B`, in `f`'s plane `π` (projected to 2D, see
//! `geom`) we collect the segments: `f`'s edges; for each face `g` of `B` crossing `π`, the chord
//! from the first to the last point of `g ∩ π` along the line `π ∩ plane(g)` (a superset of
//! `g ∩ π`, which only refines what follows); for each face of `B` lying in `π`, its edges; and
//! the x-coordinates of all isolated touching points. The plane is cut into vertical slabs at
//! every endpoint, touching point and pairwise crossing x-coordinate; inside a slab no two
//! segments cross, so one sample between every two consecutive segments at the slab's middle
//! x-coordinate hits every 2D cell of the arrangement. Every cell avoids `∂B` or lies in the
//! relative interior of one coplanar face of `B`, so its classification is constant and its
//! sample decides it exactly. Samples strictly inside `f` are classified:
//! * in `int(B)` (exact point location, module `inside`) → interpenetrating;
//! * in a coplanar face of `B` with the same outward orientation (both solids closed) →
//!   interpenetrating (both interiors lie on the same side there); opposite orientation, or a
//!   lamina involved → touching.
//!
//! **Completeness.** Let `U = int(A) ∩ int(B) ≠ ∅` for closed solids, and `C` the component
//! of `int(A)` meeting `U`. If `U ∩ C ≠ C`, a boundary point of `U ∩ C` inside `C` lies on
//! `∂B ∩ int(A)`, so a face of `B` has a relatively open 2D piece inside `int(A)`, which
//! contains a whole cell: found by the pass over `B`'s faces. If `C ⊆ int(B)`, either some point
//! of `∂C ⊆ ∂A` lies in `int(B)` (a 2D piece of a face of `A` inside `int(B)`: found by the pass
//! over `A`'s faces — this includes a solid entirely inside the other) or `∂C ⊆ ∂B`, and then
//! the faces of `A` bounding `C` lie on faces of `B` with the same outward orientation (found).
//! Conversely each reported sample is a witness. For a lamina `L` and a closed solid `B`,
//! `relint(L) ∩ int(B)` is relatively open in `L`'s plane, so it contains a cell of `L`'s pass.
//! Two non-coplanar laminae can only meet along the line `ℓ` of their planes: the points where
//! either polygon's boundary meets `ℓ` cut `ℓ` into open intervals, each inside or outside each
//! relative interior, and a midpoint of each is tested exactly.

use super::error::SceneError;
use super::geom::{
    lift, line_crossing_param, point_in_polygon, project, segments_intersect, sgn, Loc, P2,
};
use super::inside::{locate, FaceGeom, Geometry};
use super::model::Scene;
use crate::kernel::{vec3, Point3};
use crate::num::{ExactRing, RationalBackend, Sign, Q};

/// Checks every pair of solids; the first interpenetrating pair (in index order) is the error.
pub(crate) fn check_solids(scene: &Scene, geo: &Geometry) -> Result<(), SceneError> {
    let boxes = &geo.solid_boxes;
    let mut order: Vec<usize> = (0..scene.solids.len()).collect();
    order.sort_by(|&a, &b| boxes[a].lo[0].cmp(&boxes[b].lo[0]));
    let mut pairs = Vec::new();
    for (i, &a) in order.iter().enumerate() {
        for &b in &order[i + 1..] {
            if boxes[b].lo[0] > boxes[a].hi[0] {
                break;
            }
            if boxes[a].overlaps(&boxes[b]) {
                pairs.push((a.min(b), a.max(b)));
            }
        }
    }
    pairs.sort_unstable();
    for (a, b) in pairs {
        if interpenetrate(scene, geo, a, b) {
            return Err(SceneError::Interpenetrating { a, b });
        }
    }
    Ok(())
}

/// Whether the interiors of solids `a` and `b` intersect (see the module documentation).
pub(crate) fn interpenetrate(scene: &Scene, geo: &Geometry, a: usize, b: usize) -> bool {
    let closed = |s: usize| scene.solids[s].kind.is_closed_volume();
    let faces = |s: usize| &geo.faces[scene.solids[s].polygons.clone()];
    match (closed(a), closed(b)) {
        (true, true) => {
            faces(a).iter().any(|f| face_enters(scene, geo, f, b, true))
                || faces(b).iter().any(|f| face_enters(scene, geo, f, a, true))
        }
        (false, true) => face_enters(scene, geo, &faces(a)[0], b, false),
        (true, false) => face_enters(scene, geo, &faces(b)[0], a, false),
        (false, false) => laminae_cross(&faces(a)[0], &faces(b)[0]),
    }
}

/// Whether some point of the relative interior of `f` lies in `int(B)` (closed solid `b`), or,
/// with `same_side_counts`, in the relative interior of a coplanar face of `B` whose outward
/// normal points the same way as `f`'s.
pub(crate) fn face_enters(
    scene: &Scene,
    geo: &Geometry,
    f: &FaceGeom,
    b: usize,
    same_side_counts: bool,
) -> bool {
    if !f.bbox.overlaps(&geo.solid_boxes[b]) {
        return false;
    }
    let n = f.pts2.len();
    let mut segs: Vec<(P2, P2)> = (0..n)
        .map(|i| (f.pts2[i].clone(), f.pts2[(i + 1) % n].clone()))
        .collect();
    let mut xs: Vec<Q> = Vec::new();
    let mut coplanar: Vec<&FaceGeom> = Vec::new();
    let mut touched = false;
    for g in &geo.faces[scene.solids[b].polygons.clone()] {
        if !g.bbox.overlaps(&f.bbox) {
            continue;
        }
        let signs: Vec<Sign> = g.pts3.iter().map(|p| f.side(p)).collect();
        let pos = signs.contains(&Sign::Positive);
        let neg = signs.contains(&Sign::Negative);
        let zero = signs.contains(&Sign::Zero);
        if !pos && !neg {
            debug_assert_eq!(g.axis, f.axis);
            let m = g.pts2.len();
            segs.extend((0..m).map(|i| (g.pts2[i].clone(), g.pts2[(i + 1) % m].clone())));
            coplanar.push(g);
            touched = true;
            continue;
        }
        if !(zero || pos && neg) {
            continue;
        }
        touched = true;
        let m = g.pts3.len();
        let mut pts: Vec<P2> = Vec::new();
        for i in 0..m {
            let j = (i + 1) % m;
            if signs[i] == Sign::Zero {
                pts.push(project(&g.pts3[i], f.axis));
            } else if signs[i].times(signs[j]) == Sign::Negative {
                let (vi, vj) = (f.value(&g.pts3[i]), f.value(&g.pts3[j]));
                let c = super::geom::plane_crossing(&g.pts3[i], &g.pts3[j], &vi, &vj);
                pts.push(project(&c, f.axis));
            }
        }
        let lo = pts
            .iter()
            .min()
            .expect("a crossing face meets the plane")
            .clone();
        let hi = pts
            .iter()
            .max()
            .expect("a crossing face meets the plane")
            .clone();
        xs.extend(pts.into_iter().map(|p| p[0].clone()));
        if lo != hi {
            segs.push((lo, hi));
        }
    }
    let xlo = f.pts2.iter().map(|p| &p[0]).min().expect("a face").clone();
    let xhi = f.pts2.iter().map(|p| &p[0]).max().expect("a face").clone();
    for s in cell_samples(&segs, xs, &xlo, &xhi) {
        if point_in_polygon(&s, &f.pts2) != Loc::Inside {
            continue;
        }
        let mut on_face = false;
        for g in &coplanar {
            if point_in_polygon(&s, &g.pts2) == Loc::Inside {
                if same_side_counts && sgn(&vec3::dot(&f.normal, &g.normal)) == Sign::Positive {
                    return true;
                }
                on_face = true;
                break;
            }
        }
        if !on_face {
            let p = lift(&s, f.axis, &f.normal, &f.offset);
            if locate(scene, geo, b, &p) == Loc::Inside {
                return true;
            }
        }
        if !touched {
            // f does not meet ∂B: f's relative interior lies wholly inside or outside.
            break;
        }
    }
    false
}

/// One sample point in every bounded 2D cell of the arrangement of `segs` within the vertical
/// strip `xlo <= x <= xhi` (slabs cut at endpoints, crossings and the extra `xs`).
pub(crate) fn cell_samples(segs: &[(P2, P2)], mut xs: Vec<Q>, xlo: &Q, xhi: &Q) -> Vec<P2> {
    let segs: Vec<&(P2, P2)> = segs
        .iter()
        .filter(|(a, b)| !(a[0] < *xlo && b[0] < *xlo || a[0] > *xhi && b[0] > *xhi))
        .collect();
    for (a, b) in &segs {
        xs.push(a[0].clone());
        xs.push(b[0].clone());
    }
    for i in 0..segs.len() {
        for j in i + 1..segs.len() {
            let ((a, b), (c, d)) = (segs[i], segs[j]);
            if segments_intersect(a, b, c, d) {
                if let Some(t) = line_crossing_param(a, b, c, d) {
                    xs.push(a[0].clone() + t * (b[0].clone() - a[0].clone()));
                }
            }
        }
    }
    xs.push(xlo.clone());
    xs.push(xhi.clone());
    xs.retain(|x| x >= xlo && x <= xhi);
    xs.sort();
    xs.dedup();
    let half = Q::from_ratio(1, 2);
    let mut out = Vec::new();
    for w in xs.windows(2) {
        let xm = (w[0].clone() + w[1].clone()) * half.clone();
        let mut ys: Vec<Q> = segs
            .iter()
            .filter(|(a, b)| {
                let (l, r) = if a[0] <= b[0] { (a, b) } else { (b, a) };
                l[0] <= w[0] && r[0] >= w[1] && l[0] != r[0]
            })
            .map(|(a, b)| {
                a[1].clone()
                    + (xm.clone() - a[0].clone()) * (b[1].clone() - a[1].clone())
                        / (b[0].clone() - a[0].clone())
            })
            .collect();
        ys.sort();
        ys.dedup();
        for y in ys.windows(2) {
            out.push([xm.clone(), (y[0].clone() + y[1].clone()) * half.clone()]);
        }
    }
    out
}

/// Whether the relative interiors of two laminae (given by a face each) cross: only possible
/// along the line of their planes when these are not parallel.
fn laminae_cross(f: &FaceGeom, g: &FaceGeom) -> bool {
    if !f.bbox.overlaps(&g.bbox) {
        return false;
    }
    let d = vec3::cross(&f.normal, &g.normal);
    if d.iter().all(|c| c.is_zero()) {
        return false; // parallel or coplanar (coplanar overlapping laminae are allowed)
    }
    let mut pts: Vec<Point3<Q>> = Vec::new();
    boundary_on_plane(f, g, &mut pts);
    boundary_on_plane(g, f, &mut pts);
    let mut keyed: Vec<(Q, Point3<Q>)> = pts
        .into_iter()
        .map(|p| (vec3::dot(&d, p.coords()), p))
        .collect();
    keyed.sort_by(|a, b| a.0.cmp(&b.0));
    keyed.dedup_by(|a, b| a.0 == b.0);
    keyed.windows(2).any(|w| {
        let m = super::geom::midpoint(&w[0].1, &w[1].1);
        f.locate_in_plane(&m) == Loc::Inside && g.locate_in_plane(&m) == Loc::Inside
    })
}

/// The points where `f`'s boundary meets `g`'s plane (vertices in it, proper edge crossings).
fn boundary_on_plane(f: &FaceGeom, g: &FaceGeom, out: &mut Vec<Point3<Q>>) {
    let vals: Vec<Q> = f.pts3.iter().map(|p| g.value(p)).collect();
    let m = vals.len();
    for i in 0..m {
        let j = (i + 1) % m;
        let (si, sj) = (sgn(&vals[i]), sgn(&vals[j]));
        if si == Sign::Zero {
            out.push(f.pts3[i].clone());
        } else if si.times(sj) == Sign::Negative {
            out.push(super::geom::plane_crossing(
                &f.pts3[i], &f.pts3[j], &vals[i], &vals[j],
            ));
        }
    }
}
