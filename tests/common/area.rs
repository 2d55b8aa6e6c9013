//! Helpers for the area-light tests (shared with the `area` fuzz target): membership in a
//! visible region, and random exact points of an arrangement's face.

use penumbra::arrangement::{CurveLocation, UnifiedArrangement};
use penumbra::kernel::{point_in_polygon_3d, Containment, Point3};
use penumbra::num::{RationalBackend, Q};
use penumbra::shadow::AreaView;

/// Whether `l` (a point of the light's plane, `normal` the light's normal) lies in the visible
/// region `view`: `None` on one of its rings.
pub fn in_region(view: &AreaView, l: &[Q; 3], normal: &[Q; 3]) -> Option<bool> {
    let mut inside = false;
    for poly in &view.polygons {
        let test = |pts: &[[Q; 3]]| {
            let ps: Vec<Point3<Q>> = pts.iter().map(|c| Point3::new(c.clone())).collect();
            let refs: Vec<&Point3<Q>> = ps.iter().collect();
            point_in_polygon_3d(l, &refs, normal)
        };
        let mut here = match test(&poly.outer.points) {
            Containment::Boundary => return None,
            c => c == Containment::Inside,
        };
        for h in &poly.holes {
            match test(&h.points) {
                Containment::Boundary => return None,
                Containment::Inside => here = false,
                Containment::Outside => {}
            }
        }
        inside |= here;
    }
    Some(inside)
}

/// Up to `want` exact points strictly inside face `f` of `arr`: rational points drawn from
/// `draw` (each call a number in `[0, 1]`) in the box of the face's outer ring, kept when the
/// arrangement locates them in `f`; at most `20 · want` tries.
pub fn face_points(
    arr: &UnifiedArrangement,
    f: usize,
    want: usize,
    mut draw: impl FnMut() -> Q,
) -> Vec<[Q; 2]> {
    let Some(rings) = arr.face_rings(f, &Q::from_ratio(1, 1 << 20)) else {
        return Vec::new();
    };
    let (mut lo, mut hi) = (rings.outer[0].clone(), rings.outer[0].clone());
    for p in &rings.outer {
        for k in 0..2 {
            if p[k] < lo[k] {
                lo[k] = p[k].clone();
            }
            if p[k] > hi[k] {
                hi[k] = p[k].clone();
            }
        }
    }
    let mut out = Vec::new();
    for _ in 0..20 * want {
        if out.len() == want {
            break;
        }
        let s = [0, 1].map(|k| lo[k].clone() + (hi[k].clone() - lo[k].clone()) * draw());
        if arr.locate(&s) == CurveLocation::Face(f) {
            out.push(s);
        }
    }
    out
}
