//! A filtered transversal *count* for four lines in general position.
//!
//! [`stab_count_in`] is written once over [`Ring`], so it runs as plain `f64` (no guarantee,
//! for measuring), over [`Interval`] (the filter) or over an exact rational type. It decides
//! only the *generic* case and abstains (`None`) on anything else; [`stab_count`] is the
//! filtered entry point that falls back to the full exact solver [`stab_flats`].
//!
//! # Method
//! Let the inputs be `L1..L4`, each given by two points. When `L1, L2, L3` are pairwise skew,
//! the points `P` whose line meeting `L1` and `L2` also meets `L3` form the quadric through
//! `L1, L2, L3`: with `π_i(P)` the plane through `L_i` and `P` and `X(P) = π_1(P) ∧ π_2(P)`,
//! its equation is `⟨X(P), L3⟩ = 0`, quadratic in `P`. Restricted to `L4`, `P(t) = p4 + t·d4`,
//! it is `q(t) = a t² + b t + c` (coefficients computed by polynomial arithmetic in `F`). Its
//! real roots are the points where real transversals meet `L4`; the root `t = ∞` (`a = 0`)
//! is a transversal through the point at infinity of `L4`, i.e. parallel to it.
//!
//! The generic case, in which the count is decided, requires (every sign proven in `F`):
//! 1. the six pairs of inputs are skew (`⟨L_i, L_j⟩ ≠ 0`): then the quadric is
//!    nondegenerate, `L4` is not a ruling of it unless `q ≡ 0`, and every root gives exactly
//!    one transversal, distinct roots distinct transversals;
//! 2. `disc = b² − 4ac ≠ 0` (not tangent). `disc < 0`: no real transversal (count 0; then
//!    `a ≠ 0` automatically);
//! 3. for `disc > 0`, no transversal is parallel to an input (which [`stab_flats`] would
//!    exclude as meeting it only at infinity): for each `i`, the unique line `R_i` through the
//!    point at infinity `D_i` of `L_i` that meets two other inputs must miss the fourth,
//!    `⟨R_i, L_l⟩ ≠ 0`. (`R_4`'s condition is `a ≠ 0`.) This also rules out a transversal at
//!    infinity, which would pass through every `D_i`. Then the count is 2.
//!
//! Under these conditions the count equals the number of lines of
//! `stab_flats(..) == Transversals::Finite(..)`.

use super::line::{HPoint, Line};
use super::point::{vec3, Point3};
use super::stab::{stab_flats, Flat, Transversals};
use crate::num::filter::{self, Construction, Pred};
use crate::num::{Interval, RationalBackend, Ring, Sign};

/// What [`stab_count`] returns for an infinite set of transversals (a family).
pub const INFINITE_TRANSVERSALS: usize = usize::MAX;

/// `c0 + c1 t`.
#[derive(Clone)]
struct Lin<F>(F, F);
/// `c0 + c1 t + c2 t²`.
#[derive(Clone)]
struct Quad<F>(F, F, F);

impl<F: Ring> Lin<F> {
    fn mul(&self, o: &Lin<F>) -> Quad<F> {
        Quad(
            self.0.clone() * o.0.clone(),
            self.0.clone() * o.1.clone() + self.1.clone() * o.0.clone(),
            self.1.clone() * o.1.clone(),
        )
    }
}

impl<F: Ring> Quad<F> {
    fn add(self, o: Quad<F>) -> Quad<F> {
        Quad(self.0 + o.0, self.1 + o.1, self.2 + o.2)
    }
    fn sub(self, o: Quad<F>) -> Quad<F> {
        Quad(self.0 - o.0, self.1 - o.1, self.2 - o.2)
    }
    fn scale(&self, s: &F) -> Quad<F> {
        Quad(
            self.0.clone() * s.clone(),
            self.1.clone() * s.clone(),
            self.2.clone() * s.clone(),
        )
    }
}

fn cross_lin<F: Ring>(a: &[Lin<F>; 3], b: &[Lin<F>; 3]) -> [Quad<F>; 3] {
    [
        a[1].mul(&b[2]).sub(a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(a[1].mul(&b[0])),
    ]
}

fn dot_quad<F: Ring>(a: &[Quad<F>; 3], v: &[F; 3]) -> Quad<F> {
    a[0].scale(&v[0])
        .add(a[1].scale(&v[1]))
        .add(a[2].scale(&v[2]))
}

/// The plane through `l` and the affine point `p(t) = p + t·d`: `(n(t), n0(t))`.
fn join_moving<F: Ring>(l: &Line<F>, p: &[F; 3], d: &[F; 3]) -> ([Lin<F>; 3], Lin<F>) {
    // n = d_l × P + m_l, n0 = −P·m_l
    let c = vec3::cross(&l.d, p);
    let e = vec3::cross(&l.d, d);
    let n = [0, 1, 2].map(|i| Lin(c[i].clone() + l.m[i].clone(), e[i].clone()));
    let n0 = Lin(-vec3::dot(p, &l.m), -vec3::dot(d, &l.m));
    (n, n0)
}

/// `⟨R, l⟩` for `R` the line through the point at infinity of direction `dir` meeting `u`
/// and `v` (zero when that line is not unique or does not exist).
fn through_infinity_side<F: Ring>(dir: &[F; 3], u: &Line<F>, v: &Line<F>, l: &Line<F>) -> F {
    let at_infinity = HPoint {
        x: dir.clone(),
        w: F::zero(),
    };
    let r = u.join_point(&at_infinity).meet(&v.join_point(&at_infinity));
    r.side_value(l)
}

fn nonzero<F: Ring>(x: &F) -> Option<Sign> {
    match x.sign()? {
        Sign::Zero => None,
        s => Some(s),
    }
}

/// The number of real affine transversals of four lines (each given by two distinct points)
/// in general position, computed in the ring `F`: `Some(0)` or `Some(2)`.
///
/// `None` when a needed sign is uncertain in `F` (an [`Interval`] straddling 0) or when the
/// configuration is not generic (two inputs coplanar, `L4` tangent to or on the quadric
/// through `L1, L2, L3`, a transversal parallel to an input or at infinity): the caller must
/// then use [`stab_flats`]. In an exact ring a `Some` answer always equals the number of
/// lines of [`stab_flats`]'s `Transversals::Finite`; over plain `f64` it is a guess.
///
/// # Example
/// ```
/// use penumbra::kernel::stab_count_in;
/// let l = |a: [i64; 3], b: [i64; 3]| [a.map(|x| x as f64), b.map(|x| x as f64)];
/// let lines = [l([0, 0, 0], [1, 0, 0]), l([0, 1, 0], [0, 1, 1]), l([1, 0, 2], [1, 1, 2]), l([5, 3, 1], [2, 7, 9])];
/// assert!(matches!(stab_count_in::<f64>(&lines), Some(0) | Some(2)));
/// ```
pub fn stab_count_in<F: Ring>(lines: &[[[F; 3]; 2]; 4]) -> Option<usize> {
    let l: [Line<F>; 4] = [0, 1, 2, 3].map(|i| Line::through_coords(&lines[i][0], &lines[i][1]));
    // 1. pairwise skew
    for i in 0..4 {
        for j in i + 1..4 {
            nonzero(&l[i].side_value(&l[j]))?;
        }
    }
    // 2. q(t) = ⟨π1(P(t)) ∧ π2(P(t)), L3⟩ on P(t) = p4 + t d4
    let (p4, d4) = (&lines[3][0], &l[3].d);
    let (n1, n01) = join_moving(&l[0], p4, d4);
    let (n2, n02) = join_moving(&l[1], p4, d4);
    let xd = cross_lin(&n1, &n2);
    // x_m = n01 n2 − n02 n1
    let xm: [Quad<F>; 3] = [0, 1, 2].map(|i| n01.mul(&n2[i]).sub(n02.mul(&n1[i])));
    let q = dot_quad(&xd, &l[2].m).add(dot_quad(&xm, &l[2].d));
    let Quad(c, b, a) = q;
    let disc = b.clone() * b - F::from_i64(4) * a.clone() * c;
    if nonzero(&disc)? == Sign::Negative {
        return Some(0);
    }
    // 3. no transversal through the point at infinity of an input
    nonzero(&a)?; // R_4
    nonzero(&through_infinity_side(&l[0].d, &l[1], &l[2], &l[3]))?;
    nonzero(&through_infinity_side(&l[1].d, &l[0], &l[2], &l[3]))?;
    nonzero(&through_infinity_side(&l[2].d, &l[0], &l[1], &l[3]))?;
    Some(2)
}

/// The number of transversals of `stab_flats`' answer: the length of `Finite`, or
/// [`INFINITE_TRANSVERSALS`] for `Infinite`.
pub fn count_of<R: RationalBackend>(t: &Transversals<R>) -> usize {
    match t {
        Transversals::Finite(v) => v.len(),
        Transversals::Infinite(_) => INFINITE_TRANSVERSALS,
    }
}

/// The exact number of affine transversals of four lines given by point pairs, by the full
/// solver [`stab_flats`] (no filter): `0`, `1`, `2`, or [`INFINITE_TRANSVERSALS`].
///
/// # Panics
/// When two points of an input coincide (not a line), or on an internal inconsistency of the
/// solver (a bug).
pub fn stab_count_exact<R: RationalBackend>(lines: &[[Point3<R>; 2]; 4]) -> usize {
    let flats: Vec<Flat<R>> = lines
        .iter()
        .map(|pq| Flat::Line(Line::through(&pq[0], &pq[1]).expect("stab_count: coincident points")))
        .collect();
    count_of(&stab_flats(&flats).expect("stab_count: internal inconsistency of stab_flats"))
}

/// Filtered number of affine transversals of four lines given by point pairs.
///
/// Returns the same value as [`stab_count_exact`]: `0`, `1` or `2` for finitely many
/// transversals (the length of [`Transversals::Finite`]), [`INFINITE_TRANSVERSALS`]
/// (`usize::MAX`) for a family. First tries [`stab_count_in`] over [`Interval`]s enclosing the
/// coordinates; on success records a filtered `stab` decision (and one `stabbers`
/// construction), else falls back to [`stab_flats`], which records the exact decision itself.
///
/// # Example
/// ```
/// use penumbra::kernel::{stab_count, Point3, INFINITE_TRANSVERSALS};
/// use penumbra::num::Q;
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// // four rulings x = c, z = c·y of the paraboloid z = xy: a regulus
/// let reg = [0, 1, 2, 3].map(|c| [p(c, 0, 0), p(c, 1, c)]);
/// assert_eq!(stab_count(&reg), INFINITE_TRANSVERSALS);
/// // three rulings and a generic line: 0 or 2
/// let gen = [[p(0, 0, 0), p(0, 1, 0)], [p(1, 0, 0), p(1, 1, 1)], [p(2, 0, 0), p(2, 1, 2)], [p(0, 0, 5), p(1, 3, 1)]];
/// assert!(matches!(stab_count(&gen), 0 | 2));
/// ```
pub fn stab_count<R: RationalBackend>(lines: &[[Point3<R>; 2]; 4]) -> usize {
    match filter::arithmetic() {
        filter::Arithmetic::Filtered => {}
        filter::Arithmetic::Exact => return stab_count_exact(lines),
        filter::Arithmetic::F64 => {
            let approx: [[[f64; 3]; 2]; 4] =
                [0, 1, 2, 3].map(|i| [lines[i][0].approx(), lines[i][1].approx()]);
            if let Some(n) = stab_count_in::<f64>(&approx) {
                filter::record_unchecked(Pred::Stab);
                filter::built(Construction::Stabber);
                return n;
            }
        }
    }
    let enc: [[[Interval; 3]; 2]; 4] =
        [0, 1, 2, 3].map(|i| [lines[i][0].enclose(), lines[i][1].enclose()]);
    if let Some(n) = stab_count_in::<Interval>(&enc) {
        filter::record(Pred::Stab, true);
        filter::built(Construction::Stabber);
        return n;
    }
    stab_count_exact(lines)
}
