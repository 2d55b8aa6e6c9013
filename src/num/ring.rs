//! The arithmetic concepts the kernel is written against.
//!
//! Every geometric predicate and construction in [`crate::kernel`] is generic over [`Ring`], so
//! one piece of code runs in three number types:
//!
//! * [`Interval`](super::Interval) — f64 intervals with outward rounding: the *filter*; a sign
//!   it cannot prove is `None`, and the caller falls back to exact arithmetic;
//! * an exact rational backend ([`Rational`](super::RationalBackend)) or a quadratic surd
//!   ([`Surd`](super::Surd)) — always a definite sign;
//! * plain `f64` — no guarantee at all; it exists to be measured against.

use std::fmt::Debug;
use std::ops::{Add, Mul, Neg, Sub};

/// The sign of a number: the outcome of every decision penumbra makes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Sign {
    /// Strictly negative.
    Negative = -1,
    /// Exactly zero.
    Zero = 0,
    /// Strictly positive.
    Positive = 1,
}

impl Sign {
    /// The sign of an `i32`-like value.
    pub fn of_i32(v: i32) -> Sign {
        match v {
            v if v < 0 => Sign::Negative,
            0 => Sign::Zero,
            _ => Sign::Positive,
        }
    }
    /// The sign of a product.
    pub fn times(self, other: Sign) -> Sign {
        Sign::of_i32(self as i32 * other as i32)
    }
    /// The opposite sign.
    pub fn flip(self) -> Sign {
        Sign::of_i32(-(self as i32))
    }
    /// `-1`, `0` or `1`.
    pub fn as_i32(self) -> i32 {
        self as i32
    }
}

/// A commutative ring with a (possibly uncertain) sign: the kernel's number concept.
///
/// Owned operators only: kernel code clones explicitly, which keeps the trait object-free and
/// the bounds simple.
pub trait Ring:
    Clone
    + Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
    + Sized
{
    /// The additive identity.
    fn zero() -> Self;
    /// The multiplicative identity.
    fn one() -> Self;
    /// An integer, exactly where the type can hold it.
    fn from_i64(v: i64) -> Self;
    /// The sign, or `None` when this number type cannot prove it (an interval straddling 0).
    fn sign(&self) -> Option<Sign>;
    /// The multiplicative inverse; `None` when the value is (or may be) zero.
    fn inv(&self) -> Option<Self>;
    /// `Σ ±a·b` over `terms` (`true`: the product subtracted), the value `a·b ± c·d ± …`
    /// that dot and cross products are made of. A type may evaluate it more cheaply than
    /// product by product (exact rationals: over a common denominator, reduced once).
    ///
    /// ```
    /// use penumbra::num::{RationalBackend, Ring, Q};
    /// let q = |n, d| Q::from_ratio(n, d);
    /// let (a, b, c, d) = (q(1, 2), q(2, 3), q(-3, 4), q(5, 6));
    /// // 1/2 · 2/3 − (−3/4) · 5/6 = 1/3 + 5/8
    /// assert_eq!(Q::sum_of_products(&[(&a, &b, false), (&c, &d, true)]), q(23, 24));
    /// ```
    fn sum_of_products(terms: &[(&Self, &Self, bool)]) -> Self {
        let product = |(a, b, _): &(&Self, &Self, bool)| (*a).clone() * (*b).clone();
        let Some((first, rest)) = terms.split_first() else {
            return Self::zero();
        };
        let start = if first.2 {
            -product(first)
        } else {
            product(first)
        };
        rest.iter().fold(start, |acc, t| {
            if t.2 {
                acc - product(t)
            } else {
                acc + product(t)
            }
        })
    }
}

/// A [`Ring`] whose signs are always certain: exact rationals and surds.
pub trait ExactRing: Ring + PartialEq {
    /// The exact sign (never uncertain); [`Ring::sign`] is `Some` of it.
    fn exact_sign(&self) -> Sign;
    /// Whether the value is exactly zero.
    fn is_zero(&self) -> bool {
        self.exact_sign() == Sign::Zero
    }
}

impl Ring for f64 {
    fn zero() -> Self {
        0.0
    }
    fn one() -> Self {
        1.0
    }
    fn from_i64(v: i64) -> Self {
        v as f64
    }
    /// Plain floating point: the sign of the rounded value, *not* a proof.
    fn sign(&self) -> Option<Sign> {
        if self.is_nan() {
            None
        } else if *self > 0.0 {
            Some(Sign::Positive)
        } else if *self < 0.0 {
            Some(Sign::Negative)
        } else {
            Some(Sign::Zero)
        }
    }
    fn inv(&self) -> Option<Self> {
        if *self == 0.0 || !self.is_finite() {
            None
        } else {
            Some(1.0 / self)
        }
    }
}
