//! Exact point-in-polygon tests, in the plane and for planar polygons of space.

use super::point::Point3;
use super::predicates::{orient2d, Point2};
use crate::num::{RationalBackend, Sign};

/// Where a point lies relative to a closed polygon.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Containment {
    /// Strictly inside.
    Inside,
    /// On the boundary (an edge or a vertex).
    Boundary,
    /// Strictly outside.
    Outside,
}

/// Where `p` lies relative to the simple polygon `poly` (either orientation), exactly: the
/// winding number from filtered [`orient2d`] signs and exact comparisons.
///
/// ```
/// use penumbra::kernel::{point_in_polygon, Containment, Point2};
/// use penumbra::num::Q;
/// let p = |x, y| Point2::<Q>::from_i64(x, y);
/// let square = [p(0, 0), p(2, 0), p(2, 2), p(0, 2)];
/// assert_eq!(point_in_polygon(&p(1, 1), &square), Containment::Inside);
/// assert_eq!(point_in_polygon(&p(2, 1), &square), Containment::Boundary);
/// assert_eq!(point_in_polygon(&p(3, 1), &square), Containment::Outside);
/// ```
pub fn point_in_polygon<R: RationalBackend>(p: &Point2<R>, poly: &[Point2<R>]) -> Containment {
    let n = poly.len();
    let mut winding = 0i64;
    let y = &p.coords()[1];
    for k in 0..n {
        let a = &poly[k];
        let b = &poly[(k + 1) % n];
        let o = orient2d(a, b, p);
        if o == Sign::Zero && between(a, b, p) {
            return Containment::Boundary;
        }
        let (ay, by) = (&a.coords()[1], &b.coords()[1]);
        if ay <= y && by > y && o == Sign::Positive {
            winding += 1;
        } else if by <= y && ay > y && o == Sign::Negative {
            winding -= 1;
        }
    }
    if winding != 0 {
        Containment::Inside
    } else {
        Containment::Outside
    }
}

/// For `p` collinear with `a b`: whether it lies on the closed segment.
fn between<R: RationalBackend>(a: &Point2<R>, b: &Point2<R>, p: &Point2<R>) -> bool {
    (0..2).all(|i| {
        let (lo, hi) = if a.coords()[i] <= b.coords()[i] {
            (&a.coords()[i], &b.coords()[i])
        } else {
            (&b.coords()[i], &a.coords()[i])
        };
        lo <= &p.coords()[i] && &p.coords()[i] <= hi
    })
}

/// The axis to drop when projecting a polygon with normal `n` to the plane: the one with the
/// largest `|n_k|` (the projection is then a bijection of the polygon's plane).
pub fn dominant_axis<R: RationalBackend>(n: &[R; 3]) -> usize {
    let a = n.clone().map(|v| v.abs());
    let mut k = 0;
    for i in 1..3 {
        if a[i] > a[k] {
            k = i;
        }
    }
    k
}

/// Newell's normal of a closed polygon of space: twice its area vector, exact (zero for a
/// degenerate polygon; for a planar polygon, counter-clockwise seen from its tip).
///
/// ```
/// use penumbra::kernel::{newell_normal, Point3};
/// use penumbra::num::{RationalBackend, Q};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let n = newell_normal(&[&p(0, 0, 5), &p(2, 0, 5), &p(2, 3, 5), &p(0, 3, 5)]);
/// assert_eq!(n, [0, 0, 12].map(Q::from_i64_exact));
/// ```
pub fn newell_normal<R: RationalBackend>(pts: &[&Point3<R>]) -> [R; 3] {
    let mut n = [R::zero(), R::zero(), R::zero()];
    let o = pts[0];
    for i in 1..pts.len().saturating_sub(1) {
        let c = super::point::vec3::cross(&pts[i].sub(o), &pts[i + 1].sub(o));
        n = [0, 1, 2].map(|k| n[k].clone() + c[k].clone());
    }
    n
}

/// Twice the signed area of a polygon of the plane (positive when counter-clockwise), exact.
///
/// ```
/// use penumbra::kernel::{signed_area2, Point2};
/// use penumbra::num::{RationalBackend, Q};
/// let p = |x, y| Point2::<Q>::from_i64(x, y);
/// assert_eq!(signed_area2(&[p(0, 0), p(2, 0), p(0, 3)]), Q::from_i64_exact(6));
/// assert_eq!(signed_area2(&[p(0, 0), p(0, 3), p(2, 0)]), Q::from_i64_exact(-6));
/// ```
pub fn signed_area2<R: RationalBackend>(ring: &[Point2<R>]) -> R {
    let n = ring.len();
    let mut s = R::zero();
    for i in 0..n {
        let (a, b) = (ring[i].coords(), ring[(i + 1) % n].coords());
        s = s + a[0].clone() * b[1].clone() - a[1].clone() * b[0].clone();
    }
    s
}

/// The point of the plane `n · x = offset` whose coordinates other than `k` are `p` (as
/// [`drop_axis`] orders them); requires `n[k] != 0`.
///
/// ```
/// use penumbra::kernel::{drop_axis, lift_to_plane, Point2};
/// use penumbra::num::{RationalBackend, Q};
/// let n = [1, 1, 2].map(Q::from_i64_exact);
/// let x = lift_to_plane(&Point2::from_i64(1, 1), 2, &n, &Q::from_i64_exact(4));
/// assert_eq!(x, [1, 1, 1].map(Q::from_i64_exact));
/// assert_eq!(drop_axis(&x, 2), Point2::from_i64(1, 1));
/// ```
pub fn lift_to_plane<R: RationalBackend>(
    p: &Point2<R>,
    k: usize,
    n: &[R; 3],
    offset: &R,
) -> [R; 3] {
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let c = p.coords();
    let rest = offset.clone() - n[i].clone() * c[0].clone() - n[j].clone() * c[1].clone();
    let mut out = [R::zero(), R::zero(), R::zero()];
    out[k] = rest / n[k].clone();
    out[i] = c[0].clone();
    out[j] = c[1].clone();
    out
}

/// Drops coordinate `k` of a point of space.
pub fn drop_axis<R: RationalBackend>(p: &[R; 3], k: usize) -> Point2<R> {
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    Point2::new([p[i].clone(), p[j].clone()])
}

/// Where the point `x` of the plane of a planar polygon lies relative to it (`n` its normal,
/// nonzero; `x` must lie in the plane).
pub fn point_in_polygon_3d<R: RationalBackend>(
    x: &[R; 3],
    poly: &[&Point3<R>],
    n: &[R; 3],
) -> Containment {
    debug_assert!(!n.iter().all(|v| v.is_zero()));
    let k = dominant_axis(n);
    let q: Vec<Point2<R>> = poly.iter().map(|v| v.drop_axis(k)).collect();
    point_in_polygon(&drop_axis(x, k), &q)
}

/// The part of the ring `poly` (points of space) where `f ≥ 0`, closed (exact
/// Sutherland–Hodgman: corners with `f ≥ 0` kept, a crossing point added on every edge whose
/// ends have strictly opposite signs). For a non-convex ring the result's corners include
/// every corner of the clipped region.
///
/// ```
/// use penumbra::kernel::clip_closed;
/// use penumbra::num::{RationalBackend, Q};
/// let p = |x, y| [x, y, 0].map(Q::from_i64_exact);
/// let square = [p(0, 0), p(2, 0), p(2, 2), p(0, 2)];
/// // x ≤ 1: the left half, the corner on the cut kept
/// let half = clip_closed(&square, |v| Q::from_i64_exact(1) - v[0].clone());
/// assert_eq!(half, vec![p(0, 0), p(1, 0), p(1, 2), p(0, 2)]);
/// ```
pub fn clip_closed<R: RationalBackend>(poly: &[[R; 3]], f: impl Fn(&[R; 3]) -> R) -> Vec<[R; 3]> {
    let fs: Vec<R> = poly.iter().map(&f).collect();
    let n = poly.len();
    let mut out = Vec::new();
    for i in 0..n {
        let j = (i + 1) % n;
        let (si, sj) = (fs[i].exact_sign(), fs[j].exact_sign());
        if si != Sign::Negative {
            out.push(poly[i].clone());
        }
        if si != Sign::Zero && sj == si.flip() {
            let t = fs[i].clone() / (fs[i].clone() - fs[j].clone());
            out.push(std::array::from_fn(|k| {
                poly[i][k].clone() + t.clone() * (poly[j][k].clone() - poly[i][k].clone())
            }));
        }
    }
    out
}
