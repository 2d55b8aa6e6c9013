//! Where a point moving along a line sees three lines aligned: the four-line problem with one
//! line distinguished, solved as a quadratic in the moving point's parameter.
//!
//! With `L(t) = a + t (b − a)` and lines `ℓi` through `pi`, `qi`, the plane through `L(t)`
//! and `ℓi` has normal `ni(t) = (pi − L(t)) × (qi − L(t)) = (pi − a) × (qi − a) + t u × (pi − qi)`
//! (`u = b − a`), linear in `t`. Some line through `L(t)` lies in all three planes — meets
//! the three lines, possibly at infinity — exactly when `det(n1, n2, n3) = 0`. The `t³`
//! coefficient is `det` of three vectors orthogonal to `u`, zero: the condition is a
//! polynomial of degree at most two (the homogeneous cubic is the swath quadric of the three
//! lines times the plane at infinity). Its roots are exact in `Q(√D)`.
//!
//! This is what a critical-point search needs: the same parameters as the four-line stabber
//! ([`super::stab_flats`] on the moving line and the three lines, restricted to transversals
//! meeting the moving line at an affine point), from a few exact products instead of a null
//! space.

use crate::num::{RationalBackend, Sign, Surd};

/// The parameters where `L(t)` sees three lines aligned.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Aligned<R> {
    /// The roots of the quadratic, sorted, without repetition (none, one or two).
    Finite(Vec<Surd<R>>),
    /// The polynomial vanishes identically: from every point of the moving line some line
    /// meets all three (the moving line lies on their swath, or the three lines are not in
    /// general position: two meet, or all are parallel to a plane through the moving line...).
    Everywhere,
}

fn sub<R: RationalBackend>(x: &[R; 3], y: &[R; 3]) -> [R; 3] {
    [0, 1, 2].map(|k| x[k].clone() - y[k].clone())
}

fn cross<R: RationalBackend>(x: &[R; 3], y: &[R; 3]) -> [R; 3] {
    [
        x[1].clone() * y[2].clone() - x[2].clone() * y[1].clone(),
        x[2].clone() * y[0].clone() - x[0].clone() * y[2].clone(),
        x[0].clone() * y[1].clone() - x[1].clone() * y[0].clone(),
    ]
}

fn det<R: RationalBackend>(x: &[R; 3], y: &[R; 3], z: &[R; 3]) -> R {
    let c = cross(y, z);
    x[0].clone() * c[0].clone() + x[1].clone() * c[1].clone() + x[2].clone() * c[2].clone()
}

/// The exact parameters `t` at which `a + t (b − a)` sees the lines through `lines[i][0]`,
/// `lines[i][1]` along one line (see the module docs); `t` is not restricted to `[0, 1]`.
///
/// # Example
/// ```
/// use penumbra::kernel::{aligned_parameters, Aligned};
/// use penumbra::num::{Q, RationalBackend, Surd};
/// let p = |x: i64, y: i64, z: i64| [Q::from_i64_exact(x), Q::from_i64_exact(y), Q::from_i64_exact(z)];
/// // three lines of the saddle z = xy ((c, 0, 0) + s (0, 1, c), c = 0, 1, 2); a point moving
/// // on the vertical line x = 1, y = 1 sees them aligned where it crosses the saddle, z = 1
/// let ls = [0, 1, 2].map(|c| [p(c, 0, 0), p(c, 1, c)]);
/// let lines = [[&ls[0][0], &ls[0][1]], [&ls[1][0], &ls[1][1]], [&ls[2][0], &ls[2][1]]];
/// let got = aligned_parameters(&p(1, 1, 0), &p(1, 1, 2), lines);
/// assert_eq!(got, Aligned::Finite(vec![Surd::rational(Q::from_ratio(1, 2))]));
/// ```
pub fn aligned_parameters<R: RationalBackend>(
    a: &[R; 3],
    b: &[R; 3],
    lines: [[&[R; 3]; 2]; 3],
) -> Aligned<R> {
    let u = sub(b, a);
    // n_i(t) = A_i + t B_i
    let ab: Vec<([R; 3], [R; 3])> = lines
        .iter()
        .map(|[p, q]| {
            let (pa, qa) = (sub(p, a), sub(q, a));
            (cross(&pa, &qa), cross(&u, &sub(p, q)))
        })
        .collect();
    let (a1, b1) = (&ab[0].0, &ab[0].1);
    let (a2, b2) = (&ab[1].0, &ab[1].1);
    let (a3, b3) = (&ab[2].0, &ab[2].1);
    let c0 = det(a1, a2, a3);
    let c1 = det(b1, a2, a3) + det(a1, b2, a3) + det(a1, a2, b3);
    let c2 = det(b1, b2, a3) + det(b1, a2, b3) + det(a1, b2, b3);
    debug_assert!(det(b1, b2, b3).exact_sign() == Sign::Zero);
    let zero = |x: &R| x.exact_sign() == Sign::Zero;
    if zero(&c2) {
        if zero(&c1) {
            return if zero(&c0) {
                Aligned::Everywhere
            } else {
                Aligned::Finite(Vec::new())
            };
        }
        return Aligned::Finite(vec![Surd::rational(-c0 / c1)]);
    }
    let disc = c1.clone() * c1.clone() - R::from_i64_exact(4) * c2.clone() * c0;
    let two_c2 = R::from_i64_exact(2) * c2;
    let mid = -c1 / two_c2.clone();
    match disc.exact_sign() {
        Sign::Negative => Aligned::Finite(Vec::new()),
        Sign::Zero => Aligned::Finite(vec![Surd::rational(mid)]),
        Sign::Positive => {
            let h = R::one() / two_c2.clone();
            let (lo, hi) = if two_c2.exact_sign() == Sign::Positive {
                (-h.clone(), h)
            } else {
                (h.clone(), -h)
            };
            let r1 = Surd::new(mid.clone(), lo, disc.clone());
            let r2 = Surd::new(mid, hi, disc);
            if r1 == r2 {
                Aligned::Finite(vec![r1])
            } else {
                Aligned::Finite(vec![r1, r2])
            }
        }
    }
}
