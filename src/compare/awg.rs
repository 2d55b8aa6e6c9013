//! The Atherton–Weiler–Greenberg baseline's exact geometry: the projections of all other
//! polygons from a point light onto a receiver's plane, as convex polygons in the receiver's
//! 2D coordinates (the same frame as [`crate::shadow::ReceiverArrangement`]).
//!
//! For receiver `R` with plane function `s(x) = n·x − offset` and a light `L` with
//! `s(L) > 0`: every polygon `P ≠ R` not lying in `R`'s plane (but see below) is triangulated exactly (ear
//! clipping in its dominant-axis projection; `P` may be non-convex), each triangle whose plane
//! misses `L` is clipped (exact Sutherland–Hodgman) to `s ≥ 0` and to the cone from `L` over
//! the bounding box of `R` (lifted into `R`'s plane), and projected by
//! `x ↦ L + (x − L)·s(L)/(s(L) − s(x))`, then to `R`'s coordinates. Back faces are included
//! (the union of all faces' projections is the projection of the solids). A triangle whose
//! plane contains `L` projects to a segment and contributes no area — so for a light on a
//! solid's boundary, faces in `R`'s plane with the opposite normal (another solid resting on
//! `R`'s front side: its footprint) are kept too and project to themselves; other polygons in
//! `R`'s plane (`R`'s own solid, e.g. a lamina's other face, or faces facing the same way) are
//! skipped.

use crate::kernel::vec3::{cross, dot, sub};
use crate::kernel::{clip_closed, dominant_axis, drop_axis, orient2d, Point2};
use crate::num::{ExactRing, Sign, Q};
use crate::scene::{PolygonId, Scene};

type V3 = [Q; 3];

/// `a + t·(b − a)`.
fn lerp(a: &V3, b: &V3, t: &Q) -> V3 {
    [0, 1, 2].map(|i| a[i].clone() + t.clone() * (b[i].clone() - a[i].clone()))
}

/// Twice the signed area of a ring (shoelace, exact).
pub fn area2(ring: &[Point2<Q>]) -> Q {
    crate::kernel::signed_area2(ring)
}

/// Removes repeated consecutive points and collinear (straight-through or backtracking)
/// vertices; the result has at least 3 vertices or is empty.
pub fn clean_ring(ring: Vec<Point2<Q>>) -> Vec<Point2<Q>> {
    let mut v = ring;
    loop {
        let n = v.len();
        if n < 3 {
            return Vec::new();
        }
        let bad = (0..n).find(|&i| {
            let (p, c, q) = (&v[(i + n - 1) % n], &v[i], &v[(i + 1) % n]);
            c == q || orient2d(p, c, q) == Sign::Zero
        });
        match bad {
            Some(i) => {
                v.remove(i);
            }
            None => return v,
        }
    }
}

/// Exact ear clipping of a simple polygon given in 2D (either orientation); triangles as
/// index triples, counter-clockwise. Collinear vertices are allowed.
pub fn ear_clip(pts: &[Point2<Q>]) -> Vec<[usize; 3]> {
    let mut idx: Vec<usize> = (0..pts.len()).collect();
    if area2(pts).exact_sign() == Sign::Negative {
        idx.reverse();
    }
    let mut out = Vec::new();
    let inside = |a: &Point2<Q>, b: &Point2<Q>, c: &Point2<Q>, p: &Point2<Q>| {
        orient2d(a, b, p) != Sign::Negative
            && orient2d(b, c, p) != Sign::Negative
            && orient2d(c, a, p) != Sign::Negative
    };
    while idx.len() > 3 {
        let n = idx.len();
        let ear = (0..n).find(|&i| {
            let (a, b, c) = (idx[(i + n - 1) % n], idx[i], idx[(i + 1) % n]);
            orient2d(&pts[a], &pts[b], &pts[c]) == Sign::Positive
                && idx
                    .iter()
                    .filter(|&&q| q != a && q != b && q != c)
                    .all(|&q| !inside(&pts[a], &pts[b], &pts[c], &pts[q]))
        });
        match ear {
            Some(i) => {
                out.push([idx[(i + n - 1) % n], idx[i], idx[(i + 1) % n]]);
                idx.remove(i);
            }
            None => {
                // Only collinear vertices left (no positive ear): nothing of area remains.
                if let Some(i) = (0..n).find(|&i| {
                    let (a, b, c) = (idx[(i + n - 1) % n], idx[i], idx[(i + 1) % n]);
                    orient2d(&pts[a], &pts[b], &pts[c]) == Sign::Zero
                }) {
                    idx.remove(i);
                } else {
                    break;
                }
            }
        }
    }
    if idx.len() == 3 && orient2d(&pts[idx[0]], &pts[idx[1]], &pts[idx[2]]) == Sign::Positive {
        out.push([idx[0], idx[1], idx[2]]);
    }
    out
}

/// The receiver polygon in its 2D coordinates, counter-clockwise, and the dropped axis.
pub fn receiver_2d(scene: &Scene, r: PolygonId) -> (usize, Vec<Point2<Q>>) {
    let k = dominant_axis(&scene.polygons[r].normal);
    let mut pts: Vec<Point2<Q>> = scene.polygon_points(r).map(|p| p.drop_axis(k)).collect();
    if area2(&pts).exact_sign() == Sign::Negative {
        pts.reverse();
    }
    (k, pts)
}

/// The projections of every other polygon from `light` onto receiver `r` (convex,
/// counter-clockwise, no collinear vertices, in `r`'s 2D coordinates), or `None` when `light`
/// is not strictly in front of `r` (then `r` is all dark).
pub fn occluder_projections(
    scene: &Scene,
    light: &[Q; 3],
    r: PolygonId,
) -> Option<Vec<Vec<Point2<Q>>>> {
    let rp = &scene.polygons[r];
    let (n, off) = (&rp.normal, &rp.offset);
    let s = |x: &V3| dot(n, x) - off.clone();
    let sl = s(light);
    if sl.exact_sign() != Sign::Positive {
        return None;
    }
    let (k, pts) = receiver_2d(scene, r);
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    // Bounding box of R in 2D, lifted into R's plane.
    let mut lo = pts[0].coords().clone();
    let mut hi = lo.clone();
    for p in &pts {
        for c in 0..2 {
            if p.coords()[c] < lo[c] {
                lo[c] = p.coords()[c].clone();
            }
            if p.coords()[c] > hi[c] {
                hi[c] = p.coords()[c].clone();
            }
        }
    }
    let lift = |a: &Q, b: &Q| -> V3 {
        let mut x: V3 = [a.clone(), a.clone(), a.clone()];
        x[i] = a.clone();
        x[j] = b.clone();
        x[k] = (off.clone() - n[i].clone() * a.clone() - n[j].clone() * b.clone()) / n[k].clone();
        x
    };
    let corners = [
        lift(&lo[0], &lo[1]),
        lift(&hi[0], &lo[1]),
        lift(&hi[0], &hi[1]),
        lift(&lo[0], &hi[1]),
    ];
    // Half-spaces h·x ≥ d: s ≥ 0 and the four sides of the cone from the light.
    let mut halves: Vec<(V3, Q)> = vec![(n.clone(), off.clone())];
    for c in 0..4 {
        let a = sub(&corners[c], light);
        let b = sub(&corners[(c + 1) % 4], light);
        let mut h = cross(&a, &b);
        let probe = sub(&corners[(c + 2) % 4], light);
        if dot(&h, &probe).exact_sign() == Sign::Negative {
            h = h.map(|v| -v);
        }
        let d = dot(&h, light);
        halves.push((h, d));
    }
    let mut out = Vec::new();
    for p in 0..scene.polygons.len() {
        if p == r {
            continue;
        }
        let verts: Vec<V3> = scene
            .polygon_points(p)
            .map(|x| x.coords().clone())
            .collect();
        if verts.iter().all(|x| s(x).is_zero())
            && (scene.polygons[p].solid == rp.solid
                || dot(&scene.polygons[p].normal, n).exact_sign() != Sign::Negative)
        {
            // In R's plane and not the face of another solid resting on R's front side.
            continue;
        }
        let pk = dominant_axis(&scene.polygons[p].normal);
        let flat: Vec<Point2<Q>> = verts.iter().map(|x| drop_axis(x, pk)).collect();
        for t in ear_clip(&flat) {
            let tri: Vec<V3> = t.iter().map(|&v| verts[v].clone()).collect();
            let normal = cross(&sub(&tri[1], &tri[0]), &sub(&tri[2], &tri[0]));
            if dot(&normal, &sub(light, &tri[0])).is_zero() {
                continue; // its plane contains the light: projects to a segment
            }
            let mut poly = tri;
            for (h, d) in &halves {
                poly = clip_closed(&poly, |x| dot(h, x) - d.clone());
                if poly.len() < 3 {
                    break;
                }
            }
            if poly.len() < 3 {
                continue;
            }
            let proj: Vec<Point2<Q>> = poly
                .iter()
                .map(|x| {
                    let t = sl.clone() / (sl.clone() - s(x));
                    drop_axis(&lerp(light, x, &t), k)
                })
                .collect();
            let mut ring = clean_ring(proj);
            if ring.is_empty() {
                continue;
            }
            if area2(&ring).exact_sign() == Sign::Negative {
                ring.reverse();
            }
            out.push(ring);
        }
    }
    Some(out)
}
