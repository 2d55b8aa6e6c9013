//! Where a linear light runs onto the scene's surface: *touch points*, and the shadow edges
//! cast there.
//!
//! A light lying in a polygon's plane may run onto the polygon at an interior parameter `t0`:
//! along a box's edge from its corner on, or across a face's edge into the face. From then on
//! the light points lie on the surface, and the solid hides them from every receiver point
//! behind that surface, while the light points before `t0` may still be seen. For such points
//! `L(t0)` acts as an end of the light: the part they see ends there, and the shadow edges it
//! casts as an end are discontinuities as well — the point-light edges of `L(t0)` as seen from
//! inside the part of the light before `t0`, which no trace or end edge draws.
//!
//! At a touch point `t0` both one-sided limits are computed, as for the light's own ends
//! ([`super::limit::end_edges`]): the limits of the point-light shadow edges cast from the
//! interval before `t0`, and of those cast from the interval after it. Where the light's
//! visibility is continuous at `t0` the two are the same point set. Where they differ, one side
//! of the light appears or vanishes at `t0` for the receiver points beside the edge: the parts
//! of each side's edges that the other side's edges do not cover are the touch edges
//! ([`TouchEdge`]). The light's own ends are the case where the other side is empty.
//!
//! A light **crossing** a receiver's plane at `t0` (a face critical point) is the same for that
//! receiver: its points see only the light points in front of its plane, so `L(t0)` is an end
//! of every part they see, and the shadow edges `L(t0)` casts on the receiver as an end are the
//! one-sided limits from the front side — the point-light edges from `L(t0)` itself degenerate
//! there (the receiver is seen edge-on) — such as the line in the receiver's plane through
//! `L(t0)` and the point where an occluder's edge pierces that plane. The same rule gives them:
//! the limits on the crossed receivers from the side behind their plane are empty, so every
//! front-side limit edge on them is uncovered ([`crossed_polygons`]).
//!
//! Effects on demand: only polygons whose plane holds the light, or whose plane the light
//! crosses at a critical point, are examined, and only touch and crossing points that are
//! critical points (bounds of the sweep's intervals) get limits computed.

use super::linear::lerp_q;
use super::point::ShadowEdge;
use crate::kernel::{is_zero_vec, point_in_polygon_3d, vec3, Containment, Point3};
use crate::num::{ExactRing, Ring, Q};
use crate::scene::Scene;

/// A shadow edge cast where the light runs onto a polygon (a touch point) or crosses its
/// receiver's plane (see the module documentation): the part of a one-sided limit edge there
/// that the other side's limit edges do not cover.
#[derive(Clone, Debug)]
pub struct TouchEdge {
    /// The touch parameter (rational: where the light's line, lying in a polygon's plane,
    /// crosses one of its edges, or where the light crosses the receiver's plane).
    pub t: Q,
    /// The side of the light whose limit it is: 0 for the part before `t` (the eye moving to
    /// `L(t)` from `a`), 1 for the part after it.
    pub side: usize,
    /// The limit edge, its endpoints cut to the uncovered part (its delimiters and
    /// `map_edge` — into the map of that side's interval — are those of the whole limit edge).
    pub edge: ShadowEdge,
}

/// The parameters `t0` in `(0, 1)`, sorted and distinct, where the light `a b` starts or stops
/// lying on some polygon (its closure) whose plane holds the whole light.
pub(super) fn touch_points(scene: &Scene, a: &[Q; 3], b: &[Q; 3]) -> Vec<Q> {
    let d = vec3::sub(b, a);
    let (zero, one) = (Q::zero(), Q::one());
    let mut out: Vec<Q> = Vec::new();
    for p in &scene.polygons {
        if !p.signed_offset(a).is_zero() || !p.signed_offset(b).is_zero() {
            continue;
        }
        let pts: Vec<&Point3<Q>> = p.vertices.iter().map(|&v| &scene.vertices[v]).collect();
        // Membership of L(t) in the closed polygon changes only where the light's line meets
        // the boundary: at a proper crossing of an edge, or at a vertex on the line.
        let mut cand = vec![zero.clone(), one.clone()];
        for i in 0..pts.len() {
            let (e0, e1) = (pts[i].coords(), pts[(i + 1) % pts.len()].coords());
            for t in line_meets_segment(a, &d, e0, e1, &p.normal) {
                if t > zero && t < one {
                    cand.push(t);
                }
            }
        }
        cand.sort();
        cand.dedup();
        let on =
            |t: &Q| point_in_polygon_3d(&lerp_q(a, b, t), &pts, &p.normal) != Containment::Outside;
        let inside: Vec<bool> = cand
            .windows(2)
            .map(|w| on(&((w[0].clone() + w[1].clone()) / Q::from_i64(2))))
            .collect();
        for (k, w) in inside.windows(2).enumerate() {
            if w[0] != w[1] {
                out.push(cand[k + 1].clone());
            }
        }
    }
    out.sort();
    out.dedup();
    out
}

/// The polygons whose plane the light `a b` crosses at `L(t)` (the point lies in the plane, the
/// light does not), in index order: for each, `L(t)` is an end of every part of the light its
/// points see.
pub(super) fn crossed_polygons(scene: &Scene, a: &[Q; 3], b: &[Q; 3], t: &Q) -> Vec<usize> {
    let x = lerp_q(a, b, t);
    scene
        .polygons
        .iter()
        .enumerate()
        .filter(|(_, p)| {
            p.signed_offset(&x).is_zero()
                && !(p.signed_offset(a).is_zero() && p.signed_offset(b).is_zero())
        })
        .map(|(i, _)| i)
        .collect()
}

/// The parameters `t` at which the line `a + t·d` meets the closed segment `e0 e1`, both in
/// the plane with normal `n`: the crossing of a proper intersection, or the segment's ends
/// when the two are collinear.
fn line_meets_segment(a: &[Q; 3], d: &[Q; 3], e0: &[Q; 3], e1: &[Q; 3], n: &[Q; 3]) -> Vec<Q> {
    let f = vec3::sub(e1, e0);
    let w = vec3::sub(e0, a);
    // In the plane, with `n` its normal: d × f = den·n and w × f = tn·n, w × d = sn·n.
    let den = vec3::dot(&vec3::cross(d, &f), n);
    if den.is_zero() {
        // parallel: on the line when w is parallel to d
        if vec3::dot(&vec3::cross(&w, d), n).is_zero() {
            let dd = vec3::dot(d, d);
            return [e0, e1]
                .iter()
                .map(|e| vec3::dot(&vec3::sub(e, a), d) / dd.clone())
                .collect();
        }
        return Vec::new();
    }
    let t = vec3::dot(&vec3::cross(&w, &f), n) / den.clone();
    let s = vec3::dot(&vec3::cross(&w, d), n) / den;
    if s >= Q::zero() && s <= Q::one() {
        vec![t]
    } else {
        Vec::new()
    }
}

/// The parts of the edges `side` that no edge of `other` covers (same receiver, collinear,
/// overlapping), each a [`TouchEdge`] of parameter `t` on side `s`; parts of zero length are
/// dropped.
pub(super) fn uncovered(
    t: &Q,
    s: usize,
    side: &[ShadowEdge],
    other: &[ShadowEdge],
) -> Vec<TouchEdge> {
    let mut out = Vec::new();
    for e in side {
        let (p0, p1) = (e.endpoints[0].coords(), e.endpoints[1].coords());
        let d = vec3::sub(p1, p0);
        let dd = vec3::dot(&d, &d);
        let param = |x: &[Q; 3]| vec3::dot(&vec3::sub(x, p0), &d) / dd.clone();
        let collinear = |x: &[Q; 3]| is_zero_vec(&vec3::cross(&d, &vec3::sub(x, p0))) == Some(true);
        // covered parameter intervals of [0, 1], from the other side's collinear edges
        let mut covered: Vec<(Q, Q)> = other
            .iter()
            .filter(|o| o.receiver == e.receiver)
            .filter(|o| collinear(o.endpoints[0].coords()) && collinear(o.endpoints[1].coords()))
            .map(|o| {
                let (u, v) = (
                    param(o.endpoints[0].coords()),
                    param(o.endpoints[1].coords()),
                );
                if u <= v {
                    (u, v)
                } else {
                    (v, u)
                }
            })
            .collect();
        covered.sort();
        let mut from = Q::zero();
        let one = Q::one();
        let mut pieces: Vec<(Q, Q)> = Vec::new();
        for (u, v) in covered {
            if u > from {
                pieces.push((from.clone(), if u < one { u.clone() } else { one.clone() }));
            }
            if v > from {
                from = v;
            }
            if from >= one {
                break;
            }
        }
        if from < one {
            pieces.push((from, one));
        }
        for (u, v) in pieces {
            if u >= v {
                continue;
            }
            let mut edge = e.clone();
            edge.endpoints = [
                Point3::new(lerp_q(p0, p1, &u)),
                Point3::new(lerp_q(p0, p1, &v)),
            ];
            out.push(TouchEdge {
                t: t.clone(),
                side: s,
                edge,
            });
        }
    }
    out
}
