//! What part of a linear light a point sees — its *backprojection*: the exact parameter
//! intervals of the light visible from the point, each with what delimits it.
//!
//! Computed polygon by polygon, clipping first and projecting after: the plane `Π` through the
//! point `x` and the light cuts each polygon `P` (not containing `x`) in section segments along
//! the line `ℓ = Π ∩ plane(P)`; the light points hidden by `P` are those whose segment to `x`
//! crosses such a section strictly between its ends. Central projection from `x` maps the
//! light points beyond `P`'s plane monotonically onto a segment of `ℓ`, so each section,
//! clipped to that segment, maps back to one hidden interval, whose ends are where the line
//! from `x` grazes an edge of `P` (a section end), where the light crosses `P`'s plane, or an
//! end of the light. Polygons whose plane contains `x` hide nothing, except that a point on
//! the surface of a closed solid does not see through the solid (the light points in the
//! solid's interior cone at `x`), and a receiver sees nothing strictly behind its own plane.
//! The visible parts are `[0, 1]` minus the union of the hidden intervals.
//!
//! Occluders are open: a line of sight that only grazes a polygon's boundary, or runs along a
//! solid's face, is not blocked. That decides only points on a critical surface — `x` in the
//! plane of the light and a scene edge, where the edge grazes every line of sight it meets —
//! which then see the larger of the two one-sided backprojections (`tests/backprojection.rs`
//! checks this against a ray-casting oracle with closed occluders).
//!
//! The receivers' arrangements give this per face ([`super::ReceiverArrangement::face_lights`]):
//! on the faces of a complete linear-light arrangement it is constant, which the tests check
//! against an independent ray-casting oracle.

use super::linear::lerp_q;
use crate::kernel::{point_in_polygon_3d, vec3, Containment, Point3};
use crate::num::{ExactRing, Q};
use crate::num::{Interval, RationalBackend, Sign};
use crate::scene::{EdgeId, PolygonId, Scene};
use std::cmp::Ordering;

/// What ends a visible part of a linear light, seen from a point.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum LightDelimiter {
    /// An end of the light: 0 for `a` (`t = 0`), 1 for `b` (`t = 1`).
    End(u8),
    /// Occluder edges the line from the point to the light grazes there (one edge, or the
    /// edges of a polygon at a vertex; several when occluders end at the same parameter).
    Edges(Vec<EdgeId>),
    /// The light crosses this polygon's plane there (the polygon is seen edge-on from that
    /// light point; for the receiver itself or a solid the point lies on, the light goes
    /// behind it).
    Plane(PolygonId),
}

impl LightDelimiter {
    /// Merges two delimiters at one parameter: edges are united; an end wins, then edges.
    fn merge(self, other: LightDelimiter) -> LightDelimiter {
        use LightDelimiter::*;
        match (self, other) {
            (End(k), _) | (_, End(k)) => End(k),
            (Edges(mut a), Edges(b)) => {
                a.extend(b);
                a.sort_unstable();
                a.dedup();
                Edges(a)
            }
            (Edges(a), Plane(_)) | (Plane(_), Edges(a)) => Edges(a),
            (Plane(p), Plane(q)) => Plane(p.min(q)),
        }
    }
}

/// One visible part `[from, to]` of a linear light `a + t (b − a)`, `0 <= from < to <= 1`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VisiblePart {
    /// Where it starts.
    pub from: Q,
    /// Where it ends.
    pub to: Q,
    /// What delimits it at `from` and at `to`.
    pub delimiters: [LightDelimiter; 2],
}

/// A hidden interval `[lo, hi]` of the light with its delimiters.
struct Hidden {
    lo: Q,
    hi: Q,
    d_lo: LightDelimiter,
    d_hi: LightDelimiter,
}

/// The parameter interval where the affine function `h(t) = h0 + t (h1 − h0)` is negative
/// (`strict`) or non-positive, within `[0, 1]`, with what ends it: the root (`at_root`) or an
/// end of the light.
fn negative_part(
    h0: &Q,
    h1: &Q,
    strict: bool,
    at_root: &LightDelimiter,
) -> Option<(Q, LightDelimiter, Q, LightDelimiter)> {
    let (zero, one) = (Q::from_i64_exact(0), Q::from_i64_exact(1));
    let neg = |h: &Q| match h.exact_sign() {
        Sign::Negative => true,
        Sign::Zero => !strict,
        Sign::Positive => false,
    };
    match (neg(h0), neg(h1)) {
        (true, true) => Some((zero, LightDelimiter::End(0), one, LightDelimiter::End(1))),
        (false, false) => None,
        (n0, _) => {
            // the root strictly inside (0, 1) when the signs differ strictly; it may sit at an
            // end when one value is zero
            let r = h0.clone() / (h0.clone() - h1.clone());
            if n0 {
                (r > zero).then(|| (zero, LightDelimiter::End(0), r, at_root.clone()))
            } else {
                (r < one).then(|| (r, at_root.clone(), one, LightDelimiter::End(1)))
            }
        }
    }
}

/// The parts of the light `a b` that the point `x` of polygon `receiver` sees; empty when it
/// sees none (or when `x` lies on the light's line).
///
/// # Example
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::{RationalBackend, Q};
/// use penumbra::scene::Scene;
/// use penumbra::shadow::{visible_parts, LightDelimiter};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let mut b = Scene::builder();
/// b.add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)]);
/// // a square at height 1 over x in [-1, 1]
/// b.add_lamina(vec![p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1)]);
/// let scene = b.build().unwrap();
/// let (a, l) = ([-4, 0, 2].map(Q::from_i64_exact), [4, 0, 2].map(Q::from_i64_exact));
/// // from the origin, the light x = -4 + 8t at height 2 is hidden where |x / 2| <= 1
/// let parts = visible_parts(&scene, 0, &[0, 0, 0].map(Q::from_i64_exact), &a, &l);
/// assert_eq!(parts.len(), 2);
/// assert_eq!((parts[0].from.clone(), parts[0].to.clone()), (Q::from_i64_exact(0), Q::from_ratio(1, 4)));
/// assert_eq!((parts[1].from.clone(), parts[1].to.clone()), (Q::from_ratio(3, 4), Q::from_i64_exact(1)));
/// assert_eq!(parts[0].delimiters[0], LightDelimiter::End(0));
/// assert!(matches!(&parts[0].delimiters[1], LightDelimiter::Edges(e) if e.len() == 1));
/// ```
pub fn visible_parts(
    scene: &Scene,
    receiver: PolygonId,
    x: &[Q; 3],
    a: &[Q; 3],
    b: &[Q; 3],
) -> Vec<VisiblePart> {
    let n_pi = vec3::cross(&vec3::sub(a, x), &vec3::sub(b, x));
    if n_pi.iter().all(|c| c.is_zero()) {
        return Vec::new(); // x on the light's line
    }
    let mut hidden: Vec<Hidden> = Vec::new();
    let mut push = |h: Option<(Q, LightDelimiter, Q, LightDelimiter)>| {
        if let Some((lo, d_lo, hi, d_hi)) = h {
            if lo < hi {
                hidden.push(Hidden { lo, hi, d_lo, d_hi });
            }
        }
    };
    // strictly behind the receiver's own plane (light points in the plane are seen edge-on:
    // visible, as geometry goes, though they send the receiver no light)
    let r = &scene.polygons[receiver];
    let behind = negative_part(
        &r.signed_offset(a),
        &r.signed_offset(b),
        true,
        &LightDelimiter::Plane(receiver),
    );
    if matches!(&behind, Some((lo, _, hi, _)) if lo.is_zero() && hi == &Q::from_i64_exact(1)) {
        return Vec::new(); // the whole light behind the receiver's plane: nothing to test
    }
    push(behind);
    // closed solids whose surface x lies on: their faces through x
    let mut touching: Vec<(usize, Vec<PolygonId>)> = Vec::new();
    let (n_iv, x_iv) = (
        n_pi.each_ref().map(Interval::enclosing),
        x.each_ref().map(Interval::enclosing),
    );
    for (pid, p) in scene.polygons.iter().enumerate() {
        // A polygon whose vertices are all proven strictly on one side of the plane Π of x
        // and the light neither holds x nor meets a line from x to the light: skipped (an
        // interval filter of the exact test below, which would find no crossing).
        if strictly_one_side(scene, p, &n_iv, &x_iv) {
            continue;
        }
        let hx = p.signed_offset(x);
        if hx.is_zero() {
            note_touching(scene, pid, x, &mut touching);
            continue;
        }
        for part in section_hidden(scene, pid, x, a, b, &n_pi, &hx) {
            push(Some(part));
        }
    }
    // into a solid's interior from x: every face through x has the light point behind it
    for (_, faces) in &touching {
        let mut lo = (Q::from_i64_exact(0), LightDelimiter::End(0));
        let mut hi = (Q::from_i64_exact(1), LightDelimiter::End(1));
        let mut empty = false;
        for &f in faces {
            let p = &scene.polygons[f];
            // n · (L(t) − x) < 0, with n · x = offset
            match negative_part(
                &p.signed_offset(a),
                &p.signed_offset(b),
                true,
                &LightDelimiter::Plane(f),
            ) {
                None => empty = true,
                Some((l, dl, u, du)) => {
                    if l > lo.0 {
                        lo = (l, dl);
                    }
                    if u < hi.0 {
                        hi = (u, du);
                    }
                }
            }
        }
        if !empty {
            push(Some((lo.0, lo.1, hi.0, hi.1)));
        }
    }
    let mut parts = complement(hidden);
    // Where the light crosses the plane of a polygon holding x (the receiver, a face of a solid
    // x lies on), the line from x lies in that plane: the edges in that plane it "grazes"
    // there are grazed because of that, and the plane is the delimiter (which edge the line
    // passes changes from point to point, the plane does not).
    let holding: Vec<PolygonId> = std::iter::once(receiver)
        .chain(touching.iter().flat_map(|(_, fs)| fs.iter().copied()))
        .collect();
    for part in &mut parts {
        let [d0, d1] = &mut part.delimiters;
        for (t, d) in [(&part.from, d0), (&part.to, d1)] {
            let LightDelimiter::Edges(es) = d else {
                continue;
            };
            for &q in &holding {
                let pq = &scene.polygons[q];
                let (ha, hb) = (pq.signed_offset(a), pq.signed_offset(b));
                if ha == hb || ha.clone() / (ha.clone() - hb) != *t {
                    continue; // the light does not cross q's plane at t
                }
                let in_plane = |e: &EdgeId| {
                    let ed = &scene.edges[*e];
                    pq.signed_offset(scene.vertices[ed.a].coords()).is_zero()
                        && pq.signed_offset(scene.vertices[ed.b].coords()).is_zero()
                };
                es.retain(|e| !in_plane(e));
                if es.is_empty() {
                    *d = LightDelimiter::Plane(q);
                    break;
                }
            }
        }
    }
    parts
}

/// Whether interval arithmetic proves every vertex of `p` strictly on one side of the plane
/// through `x` with normal `n` (enclosed by `x_iv`, `n_iv`).
fn strictly_one_side(
    scene: &Scene,
    p: &crate::scene::Polygon,
    n_iv: &[Interval; 3],
    x_iv: &[Interval; 3],
) -> bool {
    let mut side = None;
    for &v in &p.vertices {
        let d = vec3::dot(n_iv, &vec3::sub(&scene.vertices[v].enclose(), x_iv));
        let s = if d.lo() > 0.0 {
            true
        } else if d.hi() < 0.0 {
            false
        } else {
            return false;
        };
        match side {
            None => side = Some(s),
            Some(t) if t != s => return false,
            _ => {}
        }
    }
    true
}

/// The hidden intervals of the light cast by polygon `pid` (whose plane does not contain `x`;
/// `hx` is `x`'s signed offset from it), by clipping its section by the plane `Π` (normal
/// `n_pi`) and projecting back to the light.
fn section_hidden(
    scene: &Scene,
    pid: PolygonId,
    x: &[Q; 3],
    a: &[Q; 3],
    b: &[Q; 3],
    n_pi: &[Q; 3],
    hx: &Q,
) -> Vec<(Q, LightDelimiter, Q, LightDelimiter)> {
    let p = &scene.polygons[pid];
    // light points strictly beyond P's plane, seen from x: h(t) · sign(hx) < 0
    let (ha, hb) = (p.signed_offset(a), p.signed_offset(b));
    let beyond = if hx.exact_sign() == Sign::Positive {
        negative_part(&ha, &hb, true, &LightDelimiter::Plane(pid))
    } else {
        let neg = |v: &Q| Q::from_i64_exact(0) - v.clone();
        negative_part(&neg(&ha), &neg(&hb), true, &LightDelimiter::Plane(pid))
    };
    let Some((t1, d1, t2, d2)) = beyond else {
        return Vec::new();
    };
    // the section of P by Π: crossings of P's boundary, half-open at vertices on Π
    let verts: Vec<&[Q; 3]> = p
        .vertices
        .iter()
        .map(|&v| scene.vertices[v].coords())
        .collect();
    let sigma: Vec<Q> = verts
        .iter()
        .map(|v| vec3::dot(n_pi, &vec3::sub(v, x)))
        .collect();
    let above = |i: usize| sigma[i].exact_sign() == Sign::Positive;
    let n = verts.len();
    let mut cross: Vec<([Q; 3], LightDelimiter)> = Vec::new();
    for i in 0..n {
        let j = (i + 1) % n;
        if above(i) == above(j) {
            continue;
        }
        let at_vertex = |k: usize| {
            let mut es = vec![p.edges[k], p.edges[(k + n - 1) % n]];
            es.sort_unstable();
            (verts[k].clone(), LightDelimiter::Edges(es))
        };
        cross.push(if sigma[i].is_zero() {
            at_vertex(i)
        } else if sigma[j].is_zero() {
            at_vertex(j)
        } else {
            let s = sigma[i].clone() / (sigma[i].clone() - sigma[j].clone());
            (
                lerp_q(verts[i], verts[j], &s),
                LightDelimiter::Edges(vec![p.edges[i]]),
            )
        });
    }
    // order along ℓ = Π ∩ plane(P)
    let dir = vec3::cross(&p.normal, n_pi);
    let key = |c: &[Q; 3]| vec3::dot(&dir, c);
    cross.sort_by_cached_key(|u| key(&u.0));
    // the image of the light points beyond P: from C(t1) to C(t2), C(t) the point of the line
    // x L(t) on P's plane (at t = t_P it is L(t_P) itself)
    let image = |t: &Q| {
        let l = lerp_q(a, b, t);
        let s = hx.clone() / (hx.clone() - p.signed_offset(&l));
        key(&lerp_q(x, &l, &s))
    };
    let (k1, k2) = (image(&t1), image(&t2));
    let increasing = k1 <= k2;
    let (klo, khi) = if increasing { (k1, k2) } else { (k2, k1) };
    // a section point back to the light: L(t) on the line x c
    let k = crate::kernel::dominant_axis(n_pi);
    let back = |c: &[Q; 3]| {
        let u = vec3::sub(c, x);
        let num = vec3::cross(&vec3::sub(a, x), &u)[k].clone();
        let den = vec3::cross(&vec3::sub(b, a), &u)[k].clone();
        Q::from_i64_exact(0) - num / den
    };
    let mut out = Vec::new();
    for pair in cross.chunks(2) {
        let [(c0, e0), (c1, e1)] = pair else { break };
        let (s0, s1) = (key(c0), key(c1));
        // clip [s0, s1] to [klo, khi], in ℓ's order (a section point strictly inside the image
        // is the image of a finite light parameter, so `back` divides by a nonzero number)
        if s0.clone().max(klo.clone()) >= s1.clone().min(khi.clone()) {
            continue;
        }
        let lo_end = (s0 > klo).then(|| (back(c0), e0.clone()));
        let hi_end = (s1 < khi).then(|| (back(c1), e1.clone()));
        // ℓ's order against the light's: the image end of t1 is klo when increasing
        let (end_lo, end_hi) = if increasing {
            ((t1.clone(), d1.clone()), (t2.clone(), d2.clone()))
        } else {
            ((t2.clone(), d2.clone()), (t1.clone(), d1.clone()))
        };
        let from_lo = lo_end.unwrap_or(end_lo);
        let from_hi = hi_end.unwrap_or(end_hi);
        let (u, v) = if from_lo.0 <= from_hi.0 {
            (from_lo, from_hi)
        } else {
            (from_hi, from_lo)
        };
        out.push((u.0, u.1, v.0, v.1));
    }
    out
}

/// `[0, 1]` minus the union of the hidden intervals, each visible part with its delimiters.
fn complement(mut hidden: Vec<Hidden>) -> Vec<VisiblePart> {
    hidden.sort_by(|u, v| u.lo.cmp(&v.lo).then_with(|| v.hi.cmp(&u.hi)));
    let mut out = Vec::new();
    let mut cur = Q::from_i64_exact(0);
    let mut cur_d = LightDelimiter::End(0);
    let mut i = 0;
    while i < hidden.len() {
        let lo = hidden[i].lo.clone();
        if lo > cur {
            // a visible part up to lo: delimited by every hidden interval starting there
            let mut d = hidden[i].d_lo.clone();
            for h in hidden[i + 1..].iter().take_while(|h| h.lo == lo) {
                d = d.merge(h.d_lo.clone());
            }
            out.push(VisiblePart {
                from: cur.clone(),
                to: lo.clone(),
                delimiters: [cur_d.clone(), d],
            });
        }
        let h = &hidden[i];
        match h.hi.cmp(&cur) {
            Ordering::Greater => {
                cur = h.hi.clone();
                cur_d = h.d_hi.clone();
            }
            Ordering::Equal => cur_d = cur_d.merge(h.d_hi.clone()),
            Ordering::Less => {}
        }
        i += 1;
    }
    if cur < Q::from_i64_exact(1) {
        out.push(VisiblePart {
            from: cur,
            to: Q::from_i64_exact(1),
            delimiters: [cur_d, LightDelimiter::End(1)],
        });
    }
    out
}

/// Whether the point `x`, in the plane of polygon `pid`, lies on it (inside or on its
/// boundary) with `pid` a face of a closed solid; if so, records `pid` among that solid's faces
/// through `x` in `touching` (a light point behind all of them is inside the solid).
pub(super) fn note_touching(
    scene: &Scene,
    pid: PolygonId,
    x: &[Q; 3],
    touching: &mut Vec<(usize, Vec<PolygonId>)>,
) -> bool {
    let p = &scene.polygons[pid];
    if !scene.solids[p.solid].kind.is_closed_volume() {
        return false;
    }
    let pts: Vec<&Point3<Q>> = scene.polygon_points(pid).collect();
    if point_in_polygon_3d(x, &pts, &p.normal) == Containment::Outside {
        return false;
    }
    match touching.iter_mut().find(|(s, _)| *s == p.solid) {
        Some((_, v)) => v.push(pid),
        None => touching.push((p.solid, vec![pid])),
    }
    true
}
