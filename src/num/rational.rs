//! The exact rational backend concept and its two implementations.
//!
//! * `rug::Rational` (GMP) — feature `rug`, the default;
//! * `num_rational::BigRational` (pure Rust) — always compiled; the default backend when the
//!   feature `num` is on or `rug` is off.
//!
//! [`Q`] is the default backend chosen by features; generic code names [`RationalBackend`].

use super::ring::{ExactRing, Ring, Sign};
use num_bigint::BigInt;
use num_traits::{Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::fmt::Display;
use std::hash::Hash;
use std::ops::Div;

/// An exact rational number type: a field with total order.
///
/// # Example
/// ```
/// use penumbra::num::{RationalBackend, Q, Sign, ExactRing};
/// let third = Q::from_ratio(1, 3);
/// let x = third.clone() + third.clone() + third;
/// assert_eq!(x, Q::from_i64_exact(1));
/// assert_eq!((Q::from_ratio(-1, 7)).exact_sign(), Sign::Negative);
/// ```
pub trait RationalBackend:
    ExactRing + Ord + Eq + Hash + Display + Div<Output = Self> + Send + Sync + 'static
{
    /// A short name of the backend (`"rug"` or `"num"`).
    const NAME: &'static str;
    /// The integer `v`.
    fn from_i64_exact(v: i64) -> Self {
        <Self as Ring>::from_i64(v)
    }
    /// `n / d`; `d` must be nonzero.
    fn from_ratio(n: i64, d: i64) -> Self {
        Self::from_i64_exact(n) / Self::from_i64_exact(d)
    }
    /// The exact value of a finite `f64` (every finite double is a dyadic rational).
    fn from_f64_exact(v: f64) -> Option<Self>;
    /// From a big integer numerator and denominator given as `num_bigint` values (den != 0).
    fn from_bigints(n: &BigInt, d: &BigInt) -> Self;
    /// Numerator and denominator (denominator > 0, lowest terms) as `num_bigint` values.
    fn to_bigints(&self) -> (BigInt, BigInt);
    /// [`primitive_multiple`].
    fn primitive_multiple3(v: &[Self; 3]) -> [Self; 3] {
        Self::primitive_multiple_of(v)
            .try_into()
            .unwrap_or_else(|_| unreachable!("three coordinates"))
    }
    /// The positive multiple of `v` with coprime integer entries (`v` itself when all are
    /// zero): [`primitive_multiple`] of any length (a backend may do it in its own integers).
    fn primitive_multiple_of(v: &[Self]) -> Vec<Self> {
        use num_integer::Integer;
        let parts: Vec<(BigInt, BigInt)> = v.iter().map(|c| c.to_bigints()).collect();
        let lcm = parts.iter().fold(BigInt::from(1), |l, (_, d)| l.lcm(d));
        let ints: Vec<BigInt> = parts.into_iter().map(|(n, d)| n * (&lcm / d)).collect();
        let g = ints.iter().fold(BigInt::zero(), |g, n| g.gcd(n));
        if g.is_zero() {
            return v.to_vec();
        }
        let one = BigInt::from(1);
        ints.into_iter()
            .map(|n| Self::from_bigints(&(n / &g), &one))
            .collect()
    }
    /// `Σ c[k] · x[k]`, exactly: an integer combination of three rationals (a frame's
    /// rotation applied to a direction). A backend may form it over the common denominator
    /// and reduce once, instead of reducing after every product and sum.
    ///
    /// ```
    /// use penumbra::num::{RationalBackend, Q};
    /// let q = |n, d| Q::from_ratio(n, d);
    /// let x = [q(1, 6), q(-3, 4), q(5, 6)];
    /// assert_eq!(Q::int_combination3(&[2, 0, -1], &x), q(-1, 2));
    /// assert_eq!(Q::int_combination3(&[0, 4, 0], &x), q(-3, 1));
    /// assert_eq!(Q::int_combination3(&[0, 0, 0], &x), q(0, 1));
    /// ```
    fn int_combination3(c: &[i64; 3], x: &[Self; 3]) -> Self {
        let mut acc = Self::zero();
        for k in 0..3 {
            if c[k] != 0 {
                acc = acc + Self::from_i64_exact(c[k]) * x[k].clone();
            }
        }
        acc
    }
    /// The point where the line through `p` and `q` meets the line through `r` and `s`, which
    /// must not be parallel (panics otherwise: the callers' sign decisions say they cross).
    /// A backend may form it in integer homogeneous coordinates and reduce once per
    /// coordinate, instead of reducing after every operation.
    ///
    /// ```
    /// use penumbra::num::{RationalBackend, Q};
    /// let q = |n, d| Q::from_ratio(n, d);
    /// // y = x/3 meets x = 1/2 at (1/2, 1/6)
    /// let x = Q::line_crossing(
    ///     &[q(0, 1), q(0, 1)], &[q(3, 1), q(1, 1)],
    ///     &[q(1, 2), q(-7, 5)], &[q(1, 2), q(2, 3)],
    /// );
    /// assert_eq!(x, [q(1, 2), q(1, 6)]);
    /// ```
    fn line_crossing(p: &[Self; 2], q: &[Self; 2], r: &[Self; 2], s: &[Self; 2]) -> [Self; 2] {
        let [px, py] = p.clone();
        let d1x = q[0].clone() - px.clone();
        let d1y = q[1].clone() - py.clone();
        let d2x = s[0].clone() - r[0].clone();
        let d2y = s[1].clone() - r[1].clone();
        let rpx = r[0].clone() - px.clone();
        let rpy = r[1].clone() - py.clone();
        let den = d1x.clone() * d2y.clone() - d1y.clone() * d2x.clone();
        let num = rpx * d2y - rpy * d2x;
        let t = div_decided(num, den);
        [px + t.clone() * d1x, py + t * d1y]
    }
    /// The denominator (positive, of the lowest terms), as a rational.
    ///
    /// ```
    /// use penumbra::num::{RationalBackend, Q};
    /// assert_eq!(Q::from_ratio(-4, 6).denominator(), Q::from_i64_exact(3));
    /// assert_eq!(Q::from_i64_exact(-5).denominator(), Q::from_i64_exact(1));
    /// ```
    fn denominator(&self) -> Self {
        let (_, d) = self.to_bigints();
        Self::from_bigints(&d, &BigInt::from(1))
    }
    /// The exact order of two rationals, for comparisons that are often between equal values
    /// (a point's coordinates met again): a backend may test the canonical representations for
    /// equality first, which needs no products.
    ///
    /// ```
    /// use penumbra::num::{RationalBackend, Q};
    /// use std::cmp::Ordering;
    /// let (a, b) = (Q::from_ratio(2, 6), Q::from_ratio(1, 3));
    /// assert_eq!(a.cmp_exact(&b), Ordering::Equal);
    /// assert_eq!(a.cmp_exact(&Q::from_ratio(1, 2)), Ordering::Less);
    /// ```
    fn cmp_exact(&self, other: &Self) -> Ordering {
        self.cmp(other)
    }
    /// The nearest `f64` (ties to even), or ±inf/0 on overflow/underflow. On `rug::Rational`
    /// call it as `RationalBackend::to_f64(&x)` outside generic code: the inherent
    /// `Rational::to_f64` takes precedence and truncates (GMP's `mpq_get_d`).
    fn to_f64(&self) -> f64;
    /// The absolute value.
    fn abs(&self) -> Self {
        if self.exact_sign() == Sign::Negative {
            -self.clone()
        } else {
            self.clone()
        }
    }
    /// The exact square root when `self` is the square of a rational.
    fn sqrt_exact(&self) -> Option<Self> {
        let (n, d) = self.to_bigints();
        if n.is_negative() {
            return None;
        }
        let rn = n.sqrt();
        let rd = d.sqrt();
        if &rn * &rn == n && &rd * &rd == d {
            Some(Self::from_bigints(&rn, &rd))
        } else {
            None
        }
    }
    /// An f64 interval `[lo, hi]` guaranteed to contain the value: `[f, f]` when the nearest
    /// double `f` is the value, else `f` and its neighbour on the value's side.
    fn enclose(&self) -> (f64, f64) {
        enclose_around(self, self.to_f64())
    }
}

/// The enclosure of `x` around its nearest double `f` (exact comparison).
fn enclose_around<R: RationalBackend>(x: &R, f: f64) -> (f64, f64) {
    {
        if !f.is_finite() {
            return if f > 0.0 {
                (f64::MAX, f64::INFINITY)
            } else {
                (f64::NEG_INFINITY, -f64::MAX)
            };
        }
        match R::from_f64_exact(f) {
            Some(e) => match e.cmp(x) {
                Ordering::Equal => (f, f),
                Ordering::Less => (f, f.next_up()),
                Ordering::Greater => (f.next_down(), f),
            },
            None => (f.next_down(), f.next_up()),
        }
    }
}

/// `a · b = p + e` exactly, `p` the rounded product (Dekker's algorithm with Veltkamp's split;
/// exact when nothing overflows or underflows, as for the moderate magnitudes it is used on).
#[cfg_attr(not(feature = "rug"), allow(dead_code))]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let split = |x: f64| {
        let c = 134_217_729.0 * x; // 2^27 + 1
        let hi = c - (c - x);
        (hi, x - hi)
    };
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}

/// `a / b` where the caller's predicate decisions imply `b != 0`.
///
/// With exact decisions a zero `b` never gets here. Plain-f64 decisions
/// ([`crate::num::filter::Arithmetic::F64`]) can contradict exact arithmetic, and then this
/// panics with a message — a Rust panic, which the pipeline returns as an error of that mode
/// — where GMP would raise `SIGFPE` and kill the process.
///
/// ```
/// use penumbra::num::{div_decided, RationalBackend, Q};
/// assert_eq!(div_decided(Q::from_i64_exact(3), Q::from_i64_exact(6)), Q::from_ratio(1, 2));
/// assert!(std::panic::catch_unwind(|| div_decided(Q::from_i64_exact(1), Q::from_i64_exact(0))).is_err());
/// ```
pub fn div_decided<R: RationalBackend>(a: R, b: R) -> R {
    assert!(
        !b.is_zero(),
        "division by zero: the sign decisions contradict exact arithmetic"
    );
    a / b
}

/// The primitive integer vector of the direction of `v`: its positive multiple with integer
/// coordinates of gcd 1 (`v` itself when zero). A plane's normal or a direction carried with
/// the least digits: every sign and ratio it enters is the same.
///
/// # Example
/// ```
/// use penumbra::num::{primitive_multiple, RationalBackend, Q};
/// let q = |n, d| Q::from_ratio(n, d);
/// assert_eq!(
///     primitive_multiple(&[q(3, 4), q(-3, 2), q(0, 1)]),
///     [q(1, 1), q(-2, 1), q(0, 1)]
/// );
/// assert_eq!(primitive_multiple(&[q(0, 1), q(0, 1), q(12, 1)]), [0, 0, 1].map(|v| q(v, 1)));
/// ```
pub fn primitive_multiple<R: RationalBackend>(v: &[R; 3]) -> [R; 3] {
    R::primitive_multiple3(v)
}

/// The simplest rational strictly between `lo` and `hi` (`lo < hi`): the one with the smallest
/// denominator, and among those the smallest numerator in absolute value — the first rational
/// of the interval in the Stern–Brocot tree (continued fractions). It depends on the interval
/// alone, and its size on the interval's width, not on the size of its ends: where a midpoint
/// of two 300-bit rationals has 300 bits, this has about `log2(1 / (hi − lo))`.
///
/// Panics unless `lo < hi`.
///
/// # Example
/// ```
/// use penumbra::num::{simplest_between, RationalBackend, Q};
/// let q = |n, d| Q::from_ratio(n, d);
/// assert_eq!(simplest_between(&q(1, 3), &q(1, 2)), q(2, 5));
/// assert_eq!(simplest_between(&q(-7, 2), &q(5, 3)), q(0, 1));
/// assert_eq!(simplest_between(&q(3, 1), &q(4, 1)), q(7, 2));
/// assert_eq!(simplest_between(&q(-22, 7), &q(-3, 1)), q(-25, 8));
/// ```
pub fn simplest_between<R: RationalBackend>(lo: &R, hi: &R) -> R {
    use num_integer::Integer;
    assert!(lo < hi, "simplest_between: an empty interval");
    let (zero, one) = (BigInt::zero(), BigInt::from(1));
    let ((mut an, mut ad), (mut bn, mut bd)) = (lo.to_bigints(), hi.to_bigints());
    let negate = bn <= zero;
    if an < zero && bn > zero {
        return R::zero();
    }
    if negate {
        // (lo, hi) ⊂ (−∞, 0]: the mirror image of the simplest in (−hi, −lo)
        (an, ad, bn, bd) = (-bn, bd, -an, ad);
    }
    // 0 ≤ a = an/ad < b = bn/bd: the continued fraction [t0; t1, …] of the answer, term by term
    let mut terms: Vec<BigInt> = Vec::new();
    loop {
        let fl = an.div_floor(&ad);
        let next = &fl + &one;
        if &next * &bd < bn {
            terms.push(next); // an integer strictly inside: the smallest one
            break;
        }
        // b ≤ fl + 1: both in [fl, fl + 1]; continue with the reciprocals of the fractional parts
        let (ar, br) = (&an - &fl * &ad, &bn - &fl * &bd);
        terms.push(fl);
        if ar.is_zero() {
            // (0, b'): 1/k for the least k with 1/k < b' = br/bd
            terms.push(bd.div_floor(&br) + &one);
            break;
        }
        // (a', b') ↦ (1/b', 1/a')
        (an, ad, bn, bd) = (bd, br, ad, ar);
    }
    // the convergent p/q of [t0; t1, …, tk], from the last term up
    let mut it = terms.into_iter().rev();
    let (mut p, mut q) = (it.next().expect("one term"), one);
    for t in it {
        (p, q) = (t * &p + q, p);
    }
    if negate {
        p = -p;
    }
    R::from_bigints(&p, &q)
}

/// The name of [`Q`]'s backend: `"rug"` (GMP) or `"num"` (num-rational).
pub const BACKEND: &str = <Q as RationalBackend>::NAME;

/// The default exact rational type selected by cargo features.
#[cfg(all(feature = "rug", not(feature = "num")))]
pub type Q = rug::Rational;
/// The default exact rational type selected by cargo features.
#[cfg(not(all(feature = "rug", not(feature = "num"))))]
pub type Q = num_rational::BigRational;

/// The pure-Rust backend type (always available).
pub type NumQ = num_rational::BigRational;
/// The GMP backend type.
#[cfg(feature = "rug")]
pub type RugQ = rug::Rational;

// ---------------------------------------------------------------- num-rational backend

impl Ring for num_rational::BigRational {
    fn zero() -> Self {
        Zero::zero()
    }
    fn one() -> Self {
        num_traits::One::one()
    }
    fn from_i64(v: i64) -> Self {
        num_rational::BigRational::from_integer(BigInt::from(v))
    }
    fn sign(&self) -> Option<Sign> {
        Some(self.exact_sign())
    }
    fn inv(&self) -> Option<Self> {
        if Zero::is_zero(self) {
            None
        } else {
            Some(self.recip())
        }
    }
}

impl ExactRing for num_rational::BigRational {
    fn exact_sign(&self) -> Sign {
        if self.numer().is_negative() {
            Sign::Negative
        } else if Zero::is_zero(self.numer()) {
            Sign::Zero
        } else {
            Sign::Positive
        }
    }
}

impl RationalBackend for num_rational::BigRational {
    const NAME: &'static str = "num";
    fn from_f64_exact(v: f64) -> Option<Self> {
        num_rational::BigRational::from_float(v)
    }
    fn from_bigints(n: &BigInt, d: &BigInt) -> Self {
        num_rational::BigRational::new(n.clone(), d.clone())
    }
    fn to_bigints(&self) -> (BigInt, BigInt) {
        (self.numer().clone(), self.denom().clone())
    }
    fn to_f64(&self) -> f64 {
        bigratio_to_f64(self.numer(), self.denom())
    }
}

/// Correctly rounded n/d for big integers (d > 0), ties to even, subnormal results included.
fn bigratio_to_f64(n: &BigInt, d: &BigInt) -> f64 {
    if Zero::is_zero(n) {
        return 0.0;
    }
    let neg = n.is_negative();
    let n = n.abs();
    // Scale so that the quotient has 54+ significant bits, then round once.
    let nb = n.bits() as i64;
    let db = d.bits() as i64;
    let shift = 65 - (nb - db); // quotient then has about 65 bits
    let (num, den) = if shift >= 0 {
        (n << (shift as usize), d.clone())
    } else {
        (n, d << ((-shift) as usize))
    };
    let q = &num / &den;
    let r = &num % &den;
    // q has 64..66 bits
    let r = round_quotient(q.to_u128().unwrap_or(u128::MAX), !Zero::is_zero(&r), shift);
    if neg {
        -r
    } else {
        r
    }
}

/// The double nearest to `(q + ε) · 2^-shift` (ties to even), where `q ≥ 2⁶³` and `ε` in
/// `[0, 1)` is positive exactly when `inexact`: the quotient of a long division scaled to 64
/// bits or more, with its remainder's sign. In the normal range the conversion of `q` (with a
/// sticky bit for `ε`) rounds once and the power of two scales exactly; below `2⁻¹⁰²¹` the
/// grid of doubles is `2⁻¹⁰⁷⁴` (fewer significant bits), so `q` is rounded to that grid
/// directly: converting it to 53 bits first would round twice.
fn round_quotient(q: u128, inexact: bool, shift: i64) -> f64 {
    debug_assert!(q >= 1 << 63);
    // the value lies in [2^lead, 2^(lead + 1))
    let lead = i64::from(127 - q.leading_zeros()) - shift;
    if lead >= -1021 {
        return scale_pow2((q | u128::from(inexact)) as f64, -shift);
    }
    // bits of q below the 2^-1074 grid: at least 11 (q has 64 bits or more, lead < -1021)
    let drop = shift - 1074;
    let (kept, rest) = match drop {
        // the value is below 2^-1075: nearer 0 than the least subnormal
        129.. => (0, Ordering::Less),
        128 => (0, (q, inexact).cmp(&(1 << 127, false))),
        _ => {
            let d = drop as u32;
            let low = q & ((1u128 << d) - 1);
            (q >> d, (low, inexact).cmp(&(1u128 << (d - 1), false)))
        }
    };
    let up = rest == Ordering::Greater || (rest == Ordering::Equal && kept % 2 == 1);
    // at most 2^53 (the value is below 2^-1021): exact as a double, and times 2^-1074 a double
    scale_pow2((kept + u128::from(up)) as f64, -1074)
}

fn scale_pow2(mut f: f64, mut e: i64) -> f64 {
    while e > 1000 {
        f *= 2f64.powi(1000);
        e -= 1000;
    }
    while e < -1000 {
        f *= 2f64.powi(-1000);
        e += 1000;
    }
    f * 2f64.powi(e as i32)
}

// ---------------------------------------------------------------- rug backend

#[cfg(feature = "rug")]
mod rug_impl {
    use super::*;
    use rug::Rational;

    impl Ring for Rational {
        fn zero() -> Self {
            Rational::new()
        }
        fn one() -> Self {
            Rational::from(1)
        }
        fn from_i64(v: i64) -> Self {
            Rational::from(v)
        }
        fn sign(&self) -> Option<Sign> {
            Some(self.exact_sign())
        }
        fn inv(&self) -> Option<Self> {
            if self.cmp0() == Ordering::Equal {
                None
            } else {
                Some(self.clone().recip())
            }
        }
        fn sum_of_products(terms: &[(&Self, &Self, bool)]) -> Self {
            use rug::Integer;
            // num / den accumulated without reduction (den the product of the distinct
            // denominators met in a row), reduced once at the end
            let mut num = Integer::new();
            let mut den = Integer::from(1);
            for (a, b, minus) in terms {
                if a.cmp0() == Ordering::Equal || b.cmp0() == Ordering::Equal {
                    continue;
                }
                let mut n = Integer::from(a.numer() * b.numer());
                if *minus {
                    n = -n;
                }
                let d = Integer::from(a.denom() * b.denom());
                if d == den {
                    num += n;
                } else if num.cmp0() == Ordering::Equal {
                    (num, den) = (n, d);
                } else {
                    num *= &d;
                    num += n * &den;
                    den *= d;
                }
            }
            Rational::from((num, den))
        }
    }

    impl ExactRing for Rational {
        fn exact_sign(&self) -> Sign {
            match self.cmp0() {
                Ordering::Less => Sign::Negative,
                Ordering::Equal => Sign::Zero,
                Ordering::Greater => Sign::Positive,
            }
        }
    }

    impl RationalBackend for Rational {
        const NAME: &'static str = "rug";
        fn from_f64_exact(v: f64) -> Option<Self> {
            Rational::from_f64(v)
        }
        fn from_bigints(n: &BigInt, d: &BigInt) -> Self {
            let n = rug::Integer::from_str_radix(&n.to_str_radix(16), 16).expect("hex digits");
            let d = rug::Integer::from_str_radix(&d.to_str_radix(16), 16).expect("hex digits");
            Rational::from((n, d))
        }
        fn line_crossing(p: &[Self; 2], q: &[Self; 2], r: &[Self; 2], s: &[Self; 2]) -> [Self; 2] {
            use rug::Integer;
            // (x, y) as integer homogeneous coordinates (x·w, y·w, w)
            let hom = |p: &[Rational; 2]| -> [Integer; 3] {
                let (xn, xd, yn, yd) = (p[0].numer(), p[0].denom(), p[1].numer(), p[1].denom());
                if xd == yd {
                    [xn.clone(), yn.clone(), xd.clone()]
                } else {
                    [
                        Integer::from(xn * yd),
                        Integer::from(yn * xd),
                        Integer::from(xd * yd),
                    ]
                }
            };
            let cross = |a: &[Integer; 3], b: &[Integer; 3]| -> [Integer; 3] {
                std::array::from_fn(|k| {
                    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
                    Integer::from(&a[i] * &b[j]) - Integer::from(&a[j] * &b[i])
                })
            };
            // the lines through the pairs, and their common point
            let [x, y, w] = cross(&cross(&hom(p), &hom(q)), &cross(&hom(r), &hom(s)));
            assert!(
                w != 0,
                "division by zero: the sign decisions contradict exact arithmetic"
            );
            [Rational::from((x, w.clone())), Rational::from((y, w))]
        }
        fn int_combination3(c: &[i64; 3], x: &[Self; 3]) -> Self {
            // over the least common denominator of the terms used, reduced once
            let mut den = rug::Integer::from(1);
            for k in (0..3).filter(|&k| c[k] != 0) {
                if *x[k].denom() != den {
                    den.lcm_mut(x[k].denom());
                }
            }
            let mut num = rug::Integer::new();
            for k in (0..3).filter(|&k| c[k] != 0) {
                let (n, d) = (x[k].numer(), x[k].denom());
                if *d == den {
                    num += rug::Integer::from(n * c[k]);
                } else {
                    num += rug::Integer::from(&den / d) * n * c[k];
                }
            }
            Rational::from((num, den))
        }
        fn primitive_multiple_of(v: &[Self]) -> Vec<Self> {
            let mut lcm = rug::Integer::from(1);
            for c in v {
                lcm.lcm_mut(c.denom());
            }
            let ints: Vec<rug::Integer> = v
                .iter()
                .map(|c| {
                    let mut n = rug::Integer::from(&lcm / c.denom());
                    n *= c.numer();
                    n
                })
                .collect();
            let mut g = rug::Integer::new();
            for n in &ints {
                g.gcd_mut(n);
            }
            if g == 0 {
                return v.to_vec();
            }
            ints.into_iter()
                .map(|n| Rational::from(n.div_exact(&g)))
                .collect()
        }
        fn to_bigints(&self) -> (BigInt, BigInt) {
            let n = BigInt::parse_bytes(self.numer().to_string_radix(16).as_bytes(), 16)
                .expect("hex digits");
            let d = BigInt::parse_bytes(self.denom().to_string_radix(16).as_bytes(), 16)
                .expect("hex digits");
            (n, d)
        }
        fn denominator(&self) -> Self {
            Rational::from(self.denom().clone())
        }
        fn cmp_exact(&self, other: &Self) -> Ordering {
            // canonical: equal values have equal numerators and denominators (mpq_equal
            // compares their limbs; mpq_cmp would form two products)
            if self == other {
                Ordering::Equal
            } else {
                self.cmp(other)
            }
        }
        fn to_f64(&self) -> f64 {
            // GMP's mpq_get_d truncates; round to nearest like the num backend (2.2 reads
            // back as 2.2, and both backends give the same doubles)
            let (n, d) = (self.numer(), self.denom());
            if n.cmp0() == Ordering::Equal {
                return 0.0;
            }
            if n.significant_bits() <= 53
                && d.is_power_of_two()
                && i64::from(n.significant_bits()) - i64::from(d.significant_bits()) >= -1021
            {
                // a dyadic of 53 bits at least 2^-1022 (normal): a double, which GMP's
                // truncation returns exactly
                return Rational::to_f64(self);
            }
            if n.significant_bits() <= 53 && d.significant_bits() <= 53 {
                // both exact as doubles: IEEE division rounds the exact quotient to nearest,
                // ties to even
                return n.to_f64() / d.to_f64();
            }
            let neg = n.cmp0() == Ordering::Less;
            if let Some(f) = long_quotient(n, d).rounded() {
                return if neg { -f } else { f };
            }
            let n = n.clone().abs();
            let shift = 65 - (n.significant_bits() as i64 - d.significant_bits() as i64);
            let (num, den) = if shift >= 0 {
                (n << shift as u32, d.clone())
            } else {
                (n, d.clone() << (-shift) as u32)
            };
            let (q, r) = num.div_rem(den);
            let inexact = r.cmp0() != Ordering::Equal;
            let f = super::round_quotient(q.to_u128().unwrap_or(u128::MAX), inexact, shift);
            if neg {
                -f
            } else {
                f
            }
        }
        fn enclose(&self) -> (f64, f64) {
            let (n, d) = (self.numer(), self.denom());
            if n.cmp0() != Ordering::Equal
                && n.significant_bits() <= 53
                && d.significant_bits() <= 53
            {
                let (nf, df) = (n.to_f64(), d.to_f64()); // exact
                let f = nf / df; // nearest
                                 // the sign of f·df − nf, exactly: f·df = p + e (Dekker), and p − nf is exact
                                 // (Sterbenz: p is within a factor 1 ± 2⁻⁵² of nf); the rounded sum of the two
                                 // exact terms has the sign of their exact sum
                let (p, e) = super::two_prod(f, df);
                let r = (p - nf) + e;
                return if r > 0.0 {
                    (f.next_down(), f)
                } else if r < 0.0 {
                    (f, f.next_up())
                } else {
                    (f, f)
                };
            }
            if n.cmp0() != Ordering::Equal {
                if let Some((lo, hi)) = long_quotient(n, d).enclosure() {
                    return if n.cmp0() == Ordering::Less {
                        (-hi, -lo)
                    } else {
                        (lo, hi)
                    };
                }
            }
            let f = RationalBackend::to_f64(self);
            super::enclose_around(self, f)
        }
        fn sqrt_exact(&self) -> Option<Self> {
            if self.cmp0() == Ordering::Less {
                return None;
            }
            let (n, d) = (self.numer(), self.denom());
            if n.is_perfect_square() && d.is_perfect_square() {
                Some(Rational::from((n.clone().sqrt(), d.clone().sqrt())))
            } else {
                None
            }
        }
    }

    /// The top 64 bits of `|z|` (`z ≠ 0`, `b` its significant bits): `m` in `[2⁶³, 2⁶⁴)` with
    /// `|z|` in `[m, m + 1) · 2^(b − 64)`, and whether `|z| = m · 2^(b − 64)` is known (the
    /// bits below the top 64 are not read: a longer `|z|` counts as inexact). No allocation.
    fn top64(z: &rug::Integer) -> (u64, bool) {
        let limbs = z.as_limbs();
        let bits = z.significant_bits();
        let w = 8 * std::mem::size_of_val(&limbs[0]) as u32;
        // the top limbs, as many as a u128 holds
        let (mut acc, mut taken, mut idx) = (0u128, 0u32, limbs.len());
        while idx > 0 && taken + w <= 128 {
            idx -= 1;
            acc = (acc << w) | u128::from(limbs[idx]);
            taken += w;
        }
        let top = bits - w * idx as u32; // the significant bits of `acc`
        if top <= 64 {
            ((acc << (64 - top)) as u64, idx == 0)
        } else {
            let low = top - 64;
            let exact = idx == 0 && acc & ((1u128 << low) - 1) == 0;
            ((acc >> low) as u64, exact)
        }
    }

    /// `|n| / d` (`n ≠ 0`, `d > 0`) between two integers at one scale: `|n| / d` in
    /// `[lo, hi] · 2^e`, with `lo, hi` in `[2⁶², 2⁶⁴]` and a few units apart, from the top 64
    /// bits of each (no allocation).
    struct LongQuotient {
        lo: u128,
        hi: u128,
        e: i64,
    }

    /// [`LongQuotient`] of `n / d`, `n ≠ 0`, `d > 0`.
    fn long_quotient(n: &rug::Integer, d: &rug::Integer) -> LongQuotient {
        let (nm, n_exact) = top64(n);
        let (dm, d_exact) = top64(d);
        let (nm, dm) = (u128::from(nm), u128::from(dm));
        // |n| in [nm, nm + δn] 2^(bn − 64), d in [dm, dm + δd] 2^(bd − 64)
        let (n_hi, d_hi) = (nm + u128::from(!n_exact), dm + u128::from(!d_exact));
        // both numerators at most 2^127: no overflow
        let lo = (nm << 63) / d_hi;
        let hi = (n_hi << 63).div_ceil(dm);
        let e = i64::from(n.significant_bits()) - i64::from(d.significant_bits()) - 63;
        LongQuotient { lo, hi, e }
    }

    impl LongQuotient {
        /// Both bounds scaled into the normal range of doubles (then `2^e` scales exactly).
        fn normal(&self) -> bool {
            // lo, hi in [2^62, 2^64]: the value is in [2^(e + 62), 2^(e + 64)]
            self.e + 62 >= -1021 && self.e + 64 <= 1023
        }
        /// The nearest double to the value, when both bounds round to it: rounding to nearest
        /// is monotone, so the value between them rounds to it too.
        fn rounded(&self) -> Option<f64> {
            let (a, b) = (self.lo as f64, self.hi as f64);
            (a == b && self.normal()).then(|| super::scale_pow2(a, self.e))
        }
        /// The tightest enclosure of the value, when its nearest double is known and the bounds
        /// say on which side of it the value lies: the value is then not a double, and lies
        /// within half a unit of the nearest one. A value too near its double for the bounds
        /// (a double among them) is left to the exact comparison.
        fn enclosure(&self) -> Option<(f64, f64)> {
            let f = self.rounded()?;
            let m = self.lo as f64 as u128; // the nearest double at this scale: an integer
            if m < self.lo {
                Some((f, f.next_up()))
            } else if m > self.hi {
                Some((f.next_down(), f))
            } else {
                None
            }
        }
    }
}

/// Converts between the two backends exactly.
pub fn convert<A: RationalBackend, B: RationalBackend>(a: &A) -> B {
    let (n, d) = a.to_bigints();
    B::from_bigints(&n, &d)
}

/// A canonical text form `"p"` or `"p/q"` (lowest terms, q > 0) of any backend's value.
pub fn to_ratio_string<R: RationalBackend>(r: &R) -> String {
    let (n, d) = r.to_bigints();
    if d == BigInt::from(1) {
        n.to_string()
    } else {
        format!("{n}/{d}")
    }
}
