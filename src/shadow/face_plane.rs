//! The plane event of a polygon seen edge-on: where on a receiver a point can see the light
//! along a line of sight lying in the polygon's plane and meeting the polygon.
//!
//! Let `P` be the plane of polygon `F`, `ℓ` its line on the receiver `R`, `λ` the part of the
//! light in `P` (a segment of the light's plane, taken in front of the receiver) and `K` the
//! part of `F` in front of both the light and the receiver (`F` clipped by the two
//! half-spaces). A point `x ∈ ℓ` sees the light along such a line when some segment `x l`,
//! `l ∈ λ`, meets `K`. The set of those points is covered by
//!
//! * the double wedges, on `ℓ`, of each corner `u` of `K` over `λ` (the line `x u` meets `λ`)
//!   and of each end of `λ` over each edge of `K`: for `x ∉ K`, the `l` with `x l` meeting
//!   `K` form a closed part of `λ`; if it holds an end of `λ`, the segment from `x` to that
//!   end crosses an edge of `K`; otherwise, at an end `l*` of it, `x l*` touches `K` only on
//!   its boundary and stops touching on one side — it passes through a corner of `K`;
//! * the part of `ℓ` inside `K`, when `F` crosses the receiver's plane (when it only touches
//!   it, that part is a scene edge on the receiver, a contact edge, or a point);
//! * all of `ℓ` when `K` meets `λ` (the polygon reaches the light itself: the argument above
//!   needs `l* ∉ K`).
//!
//! Every piece lies on `ℓ`; the union is returned, merged. A superset: `area_mesh` keeps an
//! edge of it only where the views on its two sides differ.

use super::area_mesh::{clip_to_ring, line_pieces, plane_line, wedge_on_receiver, Chart};
use super::linear::lerp_q;
use crate::arrangement::cmp_points;
use crate::kernel::{clip_closed, drop_axis, vec3, Point2};
use crate::num::{ExactRing, Sign, Q};
use crate::scene::{Polygon, PolygonId, Scene};
use std::cmp::Ordering;

/// The pieces of the receiver (chart `chart`) where polygon `pid` is seen edge-on against the
/// light `light` ([module docs](self)); `g_l` is positive in front of the light, `h_r` in
/// front of the receiver.
pub(super) fn face_plane_on_receiver(
    scene: &Scene,
    chart: &Chart,
    pid: PolygonId,
    light: &[[Q; 3]],
    g_l: &dyn Fn(&[Q; 3]) -> Q,
    h_r: &dyn Fn(&[Q; 3]) -> Q,
) -> Vec<[Point2<Q>; 2]> {
    let poly = &scene.polygons[pid];
    let Some((p0, p1)) = plane_line(chart, &poly.normal, &poly.offset) else {
        return Vec::new(); // parallel to the receiver: no line on it
    };
    let Some([la, lb]) = light_section(light, poly, h_r) else {
        return Vec::new(); // no line of sight in the plane reaches the light
    };
    let ring: Vec<[Q; 3]> = scene
        .polygon_points(pid)
        .map(|v| v.coords().clone())
        .collect();
    let k = clip_closed(&clip_closed(&ring, g_l), h_r);
    if k.is_empty() {
        return Vec::new();
    }
    // K meets λ: its points on the light's plane (on λ's line) reach into [la, lb]
    let dir = vec3::sub(&lb, &la);
    let along = |p: &[Q; 3]| vec3::dot(&dir, &vec3::sub(p, &la));
    let reach = vec3::dot(&dir, &dir);
    if k.iter().filter(|p| g_l(p).is_zero()).any(|p| {
        let s = along(p);
        s.exact_sign() != Sign::Negative && s <= reach
    }) {
        return line_pieces(chart, &p0, &p1, Vec::new(), |_| true);
    }
    let mut pieces: Vec<[Point2<Q>; 2]> = Vec::new();
    if ring.iter().any(|p| h_r(p).exact_sign() == Sign::Negative) {
        let on: Vec<Point2<Q>> = k
            .iter()
            .filter(|p| h_r(p).is_zero())
            .map(|p| drop_axis(p, chart.k))
            .collect();
        if let (Some(a), Some(b)) = (
            on.iter().min_by(|a, b| cmp_points(a, b)),
            on.iter().max_by(|a, b| cmp_points(a, b)),
        ) {
            if a != b {
                pieces.extend(clip_to_ring(chart, a, b));
            }
        }
    }
    if la != lb {
        for u in &k {
            pieces.extend(wedge_on_receiver(chart, u, &la, &lb));
        }
    }
    let ends: Vec<&[Q; 3]> = if la == lb { vec![&la] } else { vec![&la, &lb] };
    for i in 0..k.len() {
        let (a, b) = (&k[i], &k[(i + 1) % k.len()]);
        if a != b {
            for end in &ends {
                pieces.extend(wedge_on_receiver(chart, end, a, b));
            }
        }
    }
    union_on_line(pieces)
}

/// The light's part in the plane of `poly`, in front of the receiver (`h_r ≥ 0`), as the
/// segment spanning it (a superset for a non-convex light); `None` when empty or when the
/// light lies in the plane (seen edge-on from it: nothing to see).
fn light_section(
    light: &[[Q; 3]],
    poly: &Polygon,
    h_r: &dyn Fn(&[Q; 3]) -> Q,
) -> Option<[[Q; 3]; 2]> {
    let m = light.len();
    let s: Vec<Q> = light.iter().map(|l| poly.signed_offset(l)).collect();
    if s.iter().all(|x| x.is_zero()) {
        return None;
    }
    let mut pts: Vec<[Q; 3]> = Vec::new();
    for i in 0..m {
        let j = (i + 1) % m;
        if s[i].is_zero() {
            pts.push(light[i].clone());
        } else if s[i].exact_sign() == s[j].exact_sign().flip() {
            let t = s[i].clone() / (s[i].clone() - s[j].clone());
            pts.push(lerp_q(&light[i], &light[j], &t));
        }
    }
    let first = pts.first()?.clone();
    // the points are collinear: order them along the line through them
    let far = pts
        .iter()
        .max_by(|a, b| {
            let (da, db) = (vec3::sub(a, &first), vec3::sub(b, &first));
            vec3::dot(&da, &da).cmp(&vec3::dot(&db, &db))
        })?
        .clone();
    let dir = vec3::sub(&far, &first);
    let key = |p: &[Q; 3]| vec3::dot(&dir, p);
    let lo = pts.iter().min_by(|a, b| key(a).cmp(&key(b)))?.clone();
    let hi = pts.iter().max_by(|a, b| key(a).cmp(&key(b)))?.clone();
    // cut to the receiver's front
    let (hl, hh) = (h_r(&lo), h_r(&hi));
    let neg = |h: &Q| h.exact_sign() == Sign::Negative;
    match (neg(&hl), neg(&hh)) {
        (true, true) => None,
        (false, false) => Some([lo, hi]),
        (true, false) => {
            let c = lerp_q(&lo, &hi, &(hl.clone() / (hl - hh)));
            Some([c, hi])
        }
        (false, true) => {
            let c = lerp_q(&lo, &hi, &(hl.clone() / (hl - hh)));
            Some([lo, c])
        }
    }
}

/// The union of collinear pieces, as disjoint pieces in order.
fn union_on_line(mut pieces: Vec<[Point2<Q>; 2]>) -> Vec<[Point2<Q>; 2]> {
    for p in &mut pieces {
        if cmp_points(&p[0], &p[1]) == Ordering::Greater {
            p.swap(0, 1);
        }
    }
    pieces.sort_by(|x, y| cmp_points(&x[0], &y[0]));
    let mut out: Vec<[Point2<Q>; 2]> = Vec::new();
    for [a, b] in pieces {
        match out.last_mut() {
            Some(last) if cmp_points(&a, &last[1]) != Ordering::Greater => {
                if cmp_points(&b, &last[1]) == Ordering::Greater {
                    last[1] = b;
                }
            }
            _ => out.push([a, b]),
        }
    }
    out
}
