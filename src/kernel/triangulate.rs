//! Exact triangulation of a polygon with holes by ear clipping: every decision an exact
//! [`orient2d`] sign, every triangle's corners vertices of the input (no point is added).
//!
//! The holes are joined to the outer ring one at a time (the hole whose lexicographically
//! greatest vertex is greatest first) by a bridge from that vertex to the nearest vertex of
//! the ring built so far that it sees: a segment touching no edge nor vertex of any ring but
//! at its two ends, leaving both ends into the polygon's interior. The one ring left (outer
//! counter-clockwise, holes clockwise, the bridges traversed twice) is clipped ear by ear: a
//! strictly convex corner whose triangle holds no other vertex of the ring (a vertex at one
//! of its corners, met again along a bridge, must not run into the triangle). Spikes and
//! repeated vertices (an arrangement face's dangling edges, a bridge closed up) are dropped as
//! they appear; they have no area. So the triangles are counter-clockwise, have positive
//! area, and tile the polygon: their areas add up to its area exactly.

use super::polygon::signed_area2;
use super::predicates::{orient2d, Point2};
use crate::num::{RationalBackend, Sign, Q};

/// Why a polygon was not triangulated (degenerate or self-crossing input).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TriangulateError {
    /// No vertex of the ring built so far sees hole `0` (holes crossing the outer ring or
    /// each other).
    NoBridge(usize),
    /// The ring has no ear left (a self-crossing ring).
    NoEar,
}

impl std::fmt::Display for TriangulateError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TriangulateError::NoBridge(h) => write!(f, "no bridge joins hole {h}"),
            TriangulateError::NoEar => write!(f, "the polygon has no ear (a self-crossing ring)"),
        }
    }
}

impl std::error::Error for TriangulateError {}

/// The triangles of the polygon with outer ring `outer` and holes `holes` (rings of either
/// orientation, holes inside the outer ring and apart from each other, touching nothing but
/// at shared vertices), as triples of indices into the concatenation of `outer` and the
/// holes in order, each counter-clockwise.
///
/// ```
/// use penumbra::kernel::{triangulate, Point2};
/// use penumbra::num::Q;
/// let p = |x, y| Point2::<Q>::from_i64(x, y);
/// let outer = [p(0, 0), p(4, 0), p(4, 4), p(0, 4)];
/// let hole = vec![p(1, 1), p(1, 3), p(3, 3), p(3, 1)];
/// let t = triangulate(&outer, &[hole]).unwrap();
/// // a square with a square hole: 8 vertices, 8 triangles
/// assert_eq!(t.len(), 8);
/// ```
pub fn triangulate(
    outer: &[Point2<Q>],
    holes: &[Vec<Point2<Q>>],
) -> Result<Vec<[usize; 3]>, TriangulateError> {
    let mut pts: Vec<Point2<Q>> = outer.to_vec();
    let mut ring: Vec<usize> = (0..outer.len()).collect();
    orient(&pts, &mut ring, true);
    let mut hole_rings: Vec<Vec<usize>> = Vec::new();
    for h in holes {
        let start = pts.len();
        pts.extend(h.iter().cloned());
        let mut r: Vec<usize> = (start..pts.len()).collect();
        orient(&pts, &mut r, false);
        hole_rings.push(r);
    }
    clean(&pts, &mut ring);
    for r in &mut hole_rings {
        clean(&pts, r);
    }
    // holes by their greatest vertex, greatest first (ties by input order)
    let greatest = |r: &[usize]| -> Option<usize> {
        (0..r.len()).max_by(|&a, &b| lex(&pts[r[a]], &pts[r[b]]).then(b.cmp(&a)))
    };
    let mut order: Vec<(usize, usize)> = hole_rings
        .iter()
        .enumerate()
        .filter(|(_, r)| r.len() >= 3)
        .filter_map(|(h, r)| Some((h, greatest(r)?)))
        .collect();
    order.sort_by(|a, b| {
        let (pa, pb) = (&pts[hole_rings[a.0][a.1]], &pts[hole_rings[b.0][b.1]]);
        lex(pb, pa).then(a.0.cmp(&b.0))
    });
    for (k, &(h, m)) in order.iter().enumerate() {
        let others: Vec<&Vec<usize>> = order[k + 1..]
            .iter()
            .map(|&(g, _)| &hole_rings[g])
            .collect();
        let hole = &hole_rings[h];
        let p = bridge(&pts, &ring, hole, m, &others).ok_or(TriangulateError::NoBridge(h))?;
        let mut joined: Vec<usize> = ring[..=p].to_vec();
        joined.extend(hole[m..].iter().chain(&hole[..=m]));
        joined.extend(&ring[p..]);
        ring = joined;
    }
    clip(&pts, ring)
}

fn lex(a: &Point2<Q>, b: &Point2<Q>) -> std::cmp::Ordering {
    let (a, b) = (a.coords(), b.coords());
    a[0].cmp(&b[0]).then_with(|| a[1].cmp(&b[1]))
}

/// Reverses `ring` unless its orientation is counter-clockwise (`ccw`) or clockwise.
fn orient(pts: &[Point2<Q>], ring: &mut [usize], ccw: bool) {
    let poly: Vec<Point2<Q>> = ring.iter().map(|&i| pts[i].clone()).collect();
    let area = signed_area2(&poly);
    let zero = Q::from_i64_exact(0);
    if (ccw && area < zero) || (!ccw && area > zero) {
        ring.reverse();
    }
}

/// Drops repeated consecutive vertices and spikes (`a b a`) until there are none.
fn clean(pts: &[Point2<Q>], ring: &mut Vec<usize>) {
    loop {
        let n = ring.len();
        if n < 3 {
            ring.clear();
            return;
        }
        let same = |a: usize, b: usize| pts[ring[a]] == pts[ring[b]];
        if let Some(i) = (0..n).find(|&i| same(i, (i + 1) % n)) {
            ring.remove(i);
            continue;
        }
        if let Some(i) = (0..n).find(|&i| same((i + n - 1) % n, (i + 1) % n)) {
            // a b a: drop b and one a
            let next = (i + 1) % n;
            let (hi, lo) = if i > next { (i, next) } else { (next, i) };
            ring.remove(hi);
            ring.remove(lo);
            continue;
        }
        return;
    }
}

/// Whether `t` lies strictly inside the interior angle of the ring at `v` (previous vertex
/// `a`, next `b`; the interior on the left).
fn in_cone(a: &Point2<Q>, v: &Point2<Q>, b: &Point2<Q>, t: &Point2<Q>) -> bool {
    let (s1, s2) = (orient2d(a, v, t), orient2d(v, b, t));
    if orient2d(a, v, b) == Sign::Positive {
        s1 == Sign::Positive && s2 == Sign::Positive
    } else {
        !(s1 != Sign::Positive && s2 != Sign::Positive)
    }
}

/// Whether the closed segments `p q` and `r s` meet.
fn segments_meet(p: &Point2<Q>, q: &Point2<Q>, r: &Point2<Q>, s: &Point2<Q>) -> bool {
    let (d1, d2) = (orient2d(p, q, r), orient2d(p, q, s));
    let (d3, d4) = (orient2d(r, s, p), orient2d(r, s, q));
    if d1 == Sign::Zero && d2 == Sign::Zero {
        // collinear: overlap of the projections on both axes
        return (0..2).all(|k| {
            let (a0, a1) = minmax(&p.coords()[k], &q.coords()[k]);
            let (b0, b1) = minmax(&r.coords()[k], &s.coords()[k]);
            a0 <= b1 && b0 <= a1
        });
    }
    let opposite = |s: Sign, t: Sign| s != Sign::Zero && t != Sign::Zero && s != t;
    (opposite(d1, d2) && opposite(d3, d4))
        || on_segment(p, q, r, d1)
        || on_segment(p, q, s, d2)
        || on_segment(r, s, p, d3)
        || on_segment(r, s, q, d4)
}

fn minmax<'a>(a: &'a Q, b: &'a Q) -> (&'a Q, &'a Q) {
    if a <= b {
        (a, b)
    } else {
        (b, a)
    }
}

/// `x` (with `orient2d(a, b, x) = o`) on the closed segment `a b`.
fn on_segment(a: &Point2<Q>, b: &Point2<Q>, x: &Point2<Q>, o: Sign) -> bool {
    o == Sign::Zero
        && (0..2).all(|k| {
            let (lo, hi) = minmax(&a.coords()[k], &b.coords()[k]);
            lo <= &x.coords()[k] && &x.coords()[k] <= hi
        })
}

/// The position in `ring` of the vertex nearest to `hole[m]` that it sees (module docs).
fn bridge(
    pts: &[Point2<Q>],
    ring: &[usize],
    hole: &[usize],
    m: usize,
    others: &[&Vec<usize>],
) -> Option<usize> {
    let nh = hole.len();
    let mp = &pts[hole[m]];
    let (ma, mb) = (&pts[hole[(m + nh - 1) % nh]], &pts[hole[(m + 1) % nh]]);
    let n = ring.len();
    let mut best: Option<(Q, usize)> = None;
    for p in 0..n {
        let v = &pts[ring[p]];
        if v == mp {
            continue;
        }
        let (va, vb) = (&pts[ring[(p + n - 1) % n]], &pts[ring[(p + 1) % n]]);
        if !in_cone(va, v, vb, mp) || !in_cone(ma, mp, mb, v) {
            continue;
        }
        let d = [
            v.coords()[0].clone() - mp.coords()[0].clone(),
            v.coords()[1].clone() - mp.coords()[1].clone(),
        ];
        let dist = d[0].clone() * d[0].clone() + d[1].clone() * d[1].clone();
        if best.as_ref().is_some_and(|(b, _)| *b <= dist) {
            continue;
        }
        let rings = std::iter::once(ring)
            .chain(std::iter::once(hole))
            .chain(others.iter().map(|r| r.as_slice()));
        if rings.into_iter().all(|r| clear(pts, r, mp, v)) {
            best = Some((dist, p));
        }
    }
    best.map(|(_, p)| p)
}

/// Whether the segment `a b` meets no edge of `ring` but at `a` or `b` themselves (edges
/// ending there may touch it only there).
fn clear(pts: &[Point2<Q>], ring: &[usize], a: &Point2<Q>, b: &Point2<Q>) -> bool {
    let n = ring.len();
    (0..n).all(|i| {
        let (p, q) = (&pts[ring[i]], &pts[ring[(i + 1) % n]]);
        let ends = [p == a || p == b, q == a || q == b];
        match ends {
            [false, false] => !segments_meet(a, b, p, q),
            // an edge from an end: only collinear overlap counts
            [true, false] => !on_segment(a, b, q, orient2d(a, b, q)),
            [false, true] => !on_segment(a, b, p, orient2d(a, b, p)),
            [true, true] => true,
        }
    })
}

/// Ear clipping of the one (weakly simple, counter-clockwise) ring.
fn clip(pts: &[Point2<Q>], mut ring: Vec<usize>) -> Result<Vec<[usize; 3]>, TriangulateError> {
    let mut out = Vec::new();
    loop {
        clean(pts, &mut ring);
        let n = ring.len();
        if n < 3 {
            return Ok(out);
        }
        if let Some(i) = (0..n).find(|&i| is_ear(pts, &ring, i)) {
            let (a, b, c) = (ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]);
            out.push([a, b, c]);
            ring.remove(i);
            continue;
        }
        // no ear: a flat corner has no area to lose
        let flat = (0..n).find(|&i| {
            orient2d(
                &pts[ring[(i + n - 1) % n]],
                &pts[ring[i]],
                &pts[ring[(i + 1) % n]],
            ) == Sign::Zero
        });
        match flat {
            Some(i) => {
                ring.remove(i);
            }
            None => return Err(TriangulateError::NoEar),
        }
    }
}

fn is_ear(pts: &[Point2<Q>], ring: &[usize], i: usize) -> bool {
    let n = ring.len();
    let (ia, ic) = ((i + n - 1) % n, (i + 1) % n);
    let (a, b, c) = (&pts[ring[ia]], &pts[ring[i]], &pts[ring[ic]]);
    if orient2d(a, b, c) != Sign::Positive {
        return false;
    }
    let corners = [(a, b, c), (b, c, a), (c, a, b)];
    (0..n).filter(|&s| s != ia && s != i && s != ic).all(|s| {
        let q = &pts[ring[s]];
        if let Some(&(x, y, z)) = corners.iter().find(|(x, _, _)| *x == q) {
            // the same point met again: its edges must not run into the triangle
            let (prev, next) = (&pts[ring[(s + n - 1) % n]], &pts[ring[(s + 1) % n]]);
            let into = |t: &Point2<Q>| {
                orient2d(x, y, t) == Sign::Positive && orient2d(z, x, t) == Sign::Positive
            };
            return !into(prev) && !into(next);
        }
        !(orient2d(a, b, q) != Sign::Negative
            && orient2d(b, c, q) != Sign::Negative
            && orient2d(c, a, q) != Sign::Negative)
    })
}
