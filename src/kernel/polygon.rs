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
