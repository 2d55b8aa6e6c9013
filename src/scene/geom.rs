//! Exact planar helpers shared by validation, point location and interpenetration: the
//! projection of a face's plane to 2D, point-in-polygon, segment intersection, bounding boxes.
//!
//! A plane with normal `n` is projected by dropping the coordinate `axis` where `|n_axis|` is
//! largest and keeping `(axis + 1, axis + 2) mod 3`: an affine bijection of the plane onto the
//! coordinate plane, so incidences, orders along lines and cells are preserved exactly.

use crate::kernel::{orient2d_in, vec3, Point3};
use crate::num::filter::{self, Pred};
use crate::num::{ExactRing, Interval, RationalBackend, Ring, Sign, Q};

/// A point of the projection plane.
pub(crate) type P2 = [Q; 2];

/// The exact sign of a rational.
pub(crate) fn sgn(q: &Q) -> Sign {
    q.exact_sign()
}

/// Exact `orient2d`: the sign of the determinant in interval arithmetic on the coordinates'
/// enclosures when it proves one, else in exact rationals (counted as
/// [`Pred::Orient2d`](crate::num::filter::Pred::Orient2d), filtered or exact). Input checks
/// are never approximate: [`Arithmetic::F64`](crate::num::filter::Arithmetic::F64) filters
/// like the default mode, and [`Arithmetic::Exact`](crate::num::filter::Arithmetic::Exact)
/// skips the filter.
pub(crate) fn orient2(a: &P2, b: &P2, c: &P2) -> Sign {
    let e = |p: &P2| [Interval::enclosing(&p[0]), Interval::enclosing(&p[1])];
    filter::proven_or_exact(
        Pred::Orient2d,
        || orient2d_in(&e(a), &e(b), &e(c)),
        || orient2d_in(a, b, c).unwrap_or(Sign::Zero),
    )
}

/// The index of the largest `|n_i|` (first on ties).
pub(crate) fn drop_axis(n: &[Q; 3]) -> usize {
    let a = [0, 1, 2].map(|i| RationalBackend::abs(&n[i]));
    let mut best = 0;
    for i in 1..3 {
        if a[i] > a[best] {
            best = i;
        }
    }
    best
}

/// The projection of `p` dropping coordinate `axis`.
pub(crate) fn project(p: &Point3<Q>, axis: usize) -> P2 {
    let c = p.coords();
    [c[(axis + 1) % 3].clone(), c[(axis + 2) % 3].clone()]
}

/// The point of the plane `n · x = offset` that projects to `s` (requires `n[axis] != 0`).
pub(crate) fn lift(s: &P2, axis: usize, n: &[Q; 3], offset: &Q) -> Point3<Q> {
    let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
    let rest = offset.clone() - n[i].clone() * s[0].clone() - n[j].clone() * s[1].clone();
    let mut c = [Q::zero(), Q::zero(), Q::zero()];
    c[axis] = rest / n[axis].clone();
    c[i] = s[0].clone();
    c[j] = s[1].clone();
    Point3::new(c)
}

/// Newell's normal of a closed polygon: twice its area vector (exact).
pub(crate) fn newell(pts: &[&Point3<Q>]) -> [Q; 3] {
    crate::kernel::newell_normal(pts)
}

/// `n · p - offset`.
pub(crate) fn plane_value(n: &[Q; 3], offset: &Q, p: &Point3<Q>) -> Q {
    vec3::dot(n, p.coords()) - offset.clone()
}

/// The midpoint of two points.
pub(crate) fn midpoint(a: &Point3<Q>, b: &Point3<Q>) -> Point3<Q> {
    let half = Q::from_ratio(1, 2);
    Point3::new([0, 1, 2].map(|i| (a.coord(i).clone() + b.coord(i).clone()) * half.clone()))
}

/// The point where segment `u v` meets the plane, given the plane values `su`, `sv` of its
/// ends (which must differ).
pub(crate) fn plane_crossing(u: &Point3<Q>, v: &Point3<Q>, su: &Q, sv: &Q) -> Point3<Q> {
    let t = su.clone() / (su.clone() - sv.clone());
    u.add_scaled(&t, &v.sub(u))
}

/// Whether `p` lies on the closed segment `a b` (all in one plane).
pub(crate) fn on_segment(p: &P2, a: &P2, b: &P2) -> bool {
    orient2(a, b, p) == Sign::Zero && in_box(p, a, b)
}

/// Whether `p` lies in the closed bounding box of `a` and `b`.
fn in_box(p: &P2, a: &P2, b: &P2) -> bool {
    (0..2).all(|i| {
        let (lo, hi) = if a[i] <= b[i] {
            (&a[i], &b[i])
        } else {
            (&b[i], &a[i])
        };
        *lo <= p[i] && p[i] <= *hi
    })
}

/// Whether the closed segments `a b` and `c d` intersect.
pub(crate) fn segments_intersect(a: &P2, b: &P2, c: &P2, d: &P2) -> bool {
    let o1 = orient2(a, b, c);
    let o2 = orient2(a, b, d);
    let o3 = orient2(c, d, a);
    let o4 = orient2(c, d, b);
    if o1.times(o2) == Sign::Negative && o3.times(o4) == Sign::Negative {
        return true;
    }
    (o1 == Sign::Zero && in_box(c, a, b))
        || (o2 == Sign::Zero && in_box(d, a, b))
        || (o3 == Sign::Zero && in_box(a, c, d))
        || (o4 == Sign::Zero && in_box(b, c, d))
}

/// The parameter `t` on `a b` where the lines `a b` and `c d` meet, when not parallel.
pub(crate) fn line_crossing_param(a: &P2, b: &P2, c: &P2, d: &P2) -> Option<Q> {
    let cross = |u: [Q; 2], v: [Q; 2]| u[0].clone() * v[1].clone() - u[1].clone() * v[0].clone();
    let ab = [b[0].clone() - a[0].clone(), b[1].clone() - a[1].clone()];
    let cd = [d[0].clone() - c[0].clone(), d[1].clone() - c[1].clone()];
    let ac = [c[0].clone() - a[0].clone(), c[1].clone() - a[1].clone()];
    let den = cross(ab, cd.clone());
    if den.is_zero() {
        return None;
    }
    Some(cross(ac, cd) / den)
}

/// Where a point lies relative to a polygon or solid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Loc {
    /// In the (relative) interior.
    Inside,
    /// On the boundary.
    Boundary,
    /// Outside the closure.
    Outside,
}

/// Exact point-in-polygon for a simple polygon (crossing number with the half-open rule,
/// after an exact on-boundary test).
pub(crate) fn point_in_polygon(p: &P2, poly: &[P2]) -> Loc {
    let n = poly.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (&poly[i], &poly[(i + 1) % n]);
        if on_segment(p, a, b) {
            return Loc::Boundary;
        }
        let ay = a[1] > p[1];
        let by = b[1] > p[1];
        if ay != by {
            let o = orient2(a, b, p);
            if (by && o == Sign::Positive) || (!by && o == Sign::Negative) {
                inside = !inside;
            }
        }
    }
    if inside {
        Loc::Inside
    } else {
        Loc::Outside
    }
}

/// A closed axis-aligned bounding box.
#[derive(Clone, Debug)]
pub(crate) struct BBox {
    pub(crate) lo: [Q; 3],
    pub(crate) hi: [Q; 3],
}

impl BBox {
    /// The box of some points (at least one).
    pub(crate) fn of<'a>(mut pts: impl Iterator<Item = &'a Point3<Q>>) -> BBox {
        let first = pts.next().expect("a bounding box of no points");
        let mut b = BBox {
            lo: first.coords().clone(),
            hi: first.coords().clone(),
        };
        for p in pts {
            b.add(p);
        }
        b
    }
    fn add(&mut self, p: &Point3<Q>) {
        for i in 0..3 {
            if *p.coord(i) < self.lo[i] {
                self.lo[i] = p.coord(i).clone();
            }
            if *p.coord(i) > self.hi[i] {
                self.hi[i] = p.coord(i).clone();
            }
        }
    }
    /// The union of two boxes.
    pub(crate) fn union(&self, o: &BBox) -> BBox {
        BBox {
            lo: [0, 1, 2].map(|i| self.lo[i].clone().min(o.lo[i].clone())),
            hi: [0, 1, 2].map(|i| self.hi[i].clone().max(o.hi[i].clone())),
        }
    }
    /// Whether the closed boxes meet.
    pub(crate) fn overlaps(&self, o: &BBox) -> bool {
        (0..3).all(|i| self.lo[i] <= o.hi[i] && o.lo[i] <= self.hi[i])
    }
    /// Whether the closed box contains `p`.
    pub(crate) fn contains(&self, p: &Point3<Q>) -> bool {
        (0..3).all(|i| self.lo[i] <= *p.coord(i) && *p.coord(i) <= self.hi[i])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::filter::Arithmetic;

    fn q(n: i64, d: i64) -> Q {
        Q::from_ratio(n, d)
    }

    /// `2^-k` exactly.
    fn tiny(k: u32) -> Q {
        (0..k).fold(Q::one(), |x, _| x * q(1, 2))
    }

    /// The filtered `orient2` is the exact sign of the determinant, in either mode, on generic
    /// rationals, exactly collinear triples, and triples `2^-60` off a line, where the
    /// interval filter cannot decide and must hand over to exact arithmetic (counted).
    #[test]
    fn orient2_filtered_is_the_exact_sign() {
        let exact = |a: &P2, b: &P2, c: &P2| orient2d_in(a, b, c).expect("exact");
        let mut cases: Vec<[P2; 3]> = Vec::new();
        // generic rationals: denominators of many bits
        for k in 1..12i64 {
            let (a, b, c) = (
                [q(3 * k + 1, 7), q(-5, 11 * k)],
                [q(1_000_003, 999_983 * k), q(22, 7)],
                [q(-k, 13), q(17 * k, 1_000_037)],
            );
            // both orientations
            cases.push([a.clone(), b.clone(), c.clone()]);
            cases.push([a, c, b]);
        }
        // collinear: on the line through (1/3, 2/7) with direction (5/11, -3/13)
        let on = |s: Q| -> P2 { [q(1, 3) + s.clone() * q(5, 11), q(2, 7) - s * q(3, 13)] };
        for k in 1..6i64 {
            cases.push([on(q(0, 1)), on(q(k, 3)), on(q(-7, k))]);
            // and 2^-60 off it, on both sides
            let mut c = on(q(k, 5));
            c[1] = c[1].clone() + tiny(60);
            cases.push([on(q(0, 1)), on(q(1, k)), c.clone()]);
            c[1] = c[1].clone() - tiny(60) - tiny(60);
            cases.push([on(q(0, 1)), on(q(1, k)), c]);
        }
        // repeated points
        cases.push([[q(1, 3), q(1, 7)], [q(1, 3), q(1, 7)], [q(2, 9), q(5, 3)]]);
        let mut signs = [0usize; 3];
        for [a, b, c] in &cases {
            let want = exact(a, b, c);
            signs[(want as i8 + 1) as usize] += 1;
            for mode in [Arithmetic::Filtered, Arithmetic::Exact, Arithmetic::F64] {
                let got = filter::with_arithmetic(mode, || orient2(a, b, c));
                assert_eq!(got, want, "{mode:?}: {a:?} {b:?} {c:?}");
            }
        }
        assert!(signs.iter().all(|&n| n >= 5), "every sign drawn: {signs:?}");
        // the near-degenerate triples fall back to exact arithmetic, and are counted
        filter::take();
        let mut c = on(q(2, 5));
        c[1] = c[1].clone() + tiny(60);
        assert_eq!(orient2(&on(q(0, 1)), &on(q(1, 2)), &c), Sign::Positive);
        let st = filter::take();
        assert_eq!(
            (st.filtered(Pred::Orient2d), st.exact(Pred::Orient2d)),
            (0, 1)
        );
        // an easy one is decided by the filter
        assert_eq!(
            orient2(
                &[q(0, 1), q(0, 1)],
                &[q(1, 1), q(0, 1)],
                &[q(0, 1), q(1, 3)]
            ),
            Sign::Positive
        );
        let st = filter::take();
        assert_eq!(
            (st.filtered(Pred::Orient2d), st.exact(Pred::Orient2d)),
            (1, 0)
        );
    }
}
