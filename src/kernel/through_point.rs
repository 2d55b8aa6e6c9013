//! The line through a point meeting two lines.

use super::line::{HPoint, Line, Plane};
use super::point::Point3;
use crate::num::RationalBackend;

/// The lines through a point `p` that meet two lines `a` and `b` (in affine space).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ThroughPoint<R> {
    /// Exactly one line.
    One(Line<R>),
    /// All lines through `apex` in `plane`: `p` lies on one of the lines (and not on the
    /// other), or `a` and `b` are coplanar and `p` lies in their plane. Lines of the pencil
    /// parallel to `a` or `b` (meeting it only at infinity) are listed in `excluded`.
    Pencil {
        /// The point `p`.
        apex: Point3<R>,
        /// The plane of the pencil.
        plane: Plane<R>,
        /// Members that meet an input only at infinity.
        excluded: Vec<Line<R>>,
    },
    /// `p` lies on both lines: every line through `p`.
    Star(Point3<R>),
    /// No line: the only candidate is parallel to `a` or `b` (meets it only at infinity).
    None,
}

/// The line through `p` meeting `a` and `b`, as an exact outcome.
///
/// # Example
/// ```
/// use penumbra::kernel::{line_through_point, Line, Point3, ThroughPoint};
/// use penumbra::num::Q;
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let a = Line::through(&p(0, 0, 0), &p(1, 0, 0)).unwrap(); // x axis
/// let b = Line::through(&p(0, 1, 1), &p(0, 2, 1)).unwrap(); // parallel to y at z = 1
/// match line_through_point(&p(5, 5, 5), &a, &b) {
///     ThroughPoint::One(l) => assert!(l.contains(&p(5, 5, 5))),
///     other => panic!("{other:?}"),
/// }
/// ```
pub fn line_through_point<R: RationalBackend>(
    p: &Point3<R>,
    a: &Line<R>,
    b: &Line<R>,
) -> ThroughPoint<R> {
    let hp = HPoint::affine(p);
    let on_a = a.contains(p);
    let on_b = b.contains(p);
    if on_a && on_b {
        return ThroughPoint::Star(p.clone());
    }
    let pencil = |plane: Plane<R>| {
        let excluded = [a, b]
            .into_iter()
            .filter(|l| !l.contains(p) && plane.contains_line(l))
            .map(|l| parallel_through(p, l))
            .fold(Vec::new(), |mut v: Vec<Line<R>>, l| {
                if !v.iter().any(|x| x.same_line(&l)) {
                    v.push(l);
                }
                v
            });
        ThroughPoint::Pencil {
            apex: p.clone(),
            plane,
            excluded,
        }
    };
    if on_a {
        return pencil(b.join_point(&hp));
    }
    if on_b {
        return pencil(a.join_point(&hp));
    }
    let pa = a.join_point(&hp);
    let pb = b.join_point(&hp);
    let x = pa.meet(&pb);
    if x.is_at_infinity() {
        // two distinct planes through p meet in an affine line; d = 0 means they coincide:
        // a, b coplanar with p
        return pencil(pa);
    }
    if (x.is_parallel(a) && !x.same_line(a)) || (x.is_parallel(b) && !x.same_line(b)) {
        return ThroughPoint::None;
    }
    ThroughPoint::One(x)
}

/// The line through `p` parallel to `l`.
pub(crate) fn parallel_through<R: RationalBackend>(p: &Point3<R>, l: &Line<R>) -> Line<R> {
    Line {
        d: l.d.clone(),
        m: super::point::vec3::cross(p.coords(), &l.d),
    }
}
