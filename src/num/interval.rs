//! f64 interval arithmetic with outward rounding: the dynamic filter.
//!
//! Rust has no access to the FPU rounding mode, so every operation computes the
//! round-to-nearest result and then widens it by one ulp on each side (`next_down`/`next_up`).
//! Round-to-nearest is within half an ulp of the exact result, so the widened interval always
//! contains it: a sign read off an interval that excludes 0 is proven.

use super::rational::RationalBackend;
use super::ring::{Ring, Sign};
use std::ops::{Add, Mul, Neg, Sub};

/// A closed interval `[lo, hi]` of reals, with f64 bounds, containing the exact value.
///
/// # Example
/// ```
/// use penumbra::num::{Interval, Ring, Sign};
/// let a = Interval::point(0.1); // 0.1 as the double nearest to 1/10
/// let b = a * a - Interval::point(0.01);
/// assert!(b.lo() <= b.hi());
/// assert_eq!(Interval::point(2.0).sign(), Some(Sign::Positive));
/// assert_eq!((Interval::point(3.0) - Interval::point(3.0)).sign(), Some(Sign::Zero));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    lo: f64,
    hi: f64,
}

#[inline]
fn down(x: f64) -> f64 {
    if x == f64::NEG_INFINITY || x.is_nan() {
        x
    } else {
        x.next_down()
    }
}
#[inline]
fn up(x: f64) -> f64 {
    if x == f64::INFINITY || x.is_nan() {
        x
    } else {
        x.next_up()
    }
}

/// Rounded-to-nearest result `r` of an operation whose exact value is `r` whenever the
/// operation was exact; we widen only when it may not have been. `a + b` is exact when the
/// error term is 0, which `two_sum` checks cheaply.
#[inline]
fn add_bounds(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    // Knuth's two-sum: err is the exact rounding error of s (valid without overflow).
    let bb = s - a;
    let err = (a - (s - bb)) + (b - bb);
    if err == 0.0 && s.is_finite() {
        (s, s)
    } else if err > 0.0 && s.is_finite() {
        (s, up(s))
    } else if err < 0.0 && s.is_finite() {
        (down(s), s)
    } else {
        (down(s), up(s))
    }
}

/// Below this magnitude a product's rounding error may itself underflow, so the fused
/// multiply-add no longer gives it exactly: such products are widened both ways. (An exact
/// zero factor gives an exact zero product and is handled before.)
const UNDERFLOW_GUARD: f64 = f64::MIN_POSITIVE * 9_007_199_254_740_992.0;

#[inline]
fn mul_bounds(a: f64, b: f64) -> (f64, f64) {
    if a == 0.0 || b == 0.0 {
        return (0.0, 0.0);
    }
    let p = a * b;
    if !p.is_finite() || p.abs() < UNDERFLOW_GUARD {
        return (down(p), up(p));
    }
    // The exact error of the product via fused multiply-add.
    let err = a.mul_add(b, -p);
    if err == 0.0 {
        (p, p)
    } else if err > 0.0 {
        (p, up(p))
    } else {
        (down(p), p)
    }
}

impl Interval {
    /// `[0, 0]`.
    pub const ZERO: Interval = Interval { lo: 0.0, hi: 0.0 };
    /// `[1, 1]`.
    pub const ONE: Interval = Interval { lo: 1.0, hi: 1.0 };
    /// The degenerate interval `[v, v]` (exact: `v` is an exact dyadic rational).
    #[inline]
    pub fn point(v: f64) -> Interval {
        Interval { lo: v, hi: v }
    }
    /// The tightest interval of doubles holding the exact rational `q`.
    ///
    /// ```
    /// use penumbra::num::{Interval, RationalBackend, Q};
    /// let third = Interval::enclosing(&Q::from_ratio(1, 3));
    /// assert!(third.lo() < third.hi() && third.lo() < 1.0 / 3.0 + 1e-16);
    /// assert_eq!(Interval::enclosing(&Q::from_ratio(1, 4)).lo(), 0.25);
    /// ```
    pub fn enclosing<R: RationalBackend>(q: &R) -> Interval {
        let (lo, hi) = q.enclose();
        Interval::new(lo, hi)
    }
    /// `[lo, hi]`; requires `lo <= hi`.
    #[inline]
    pub fn new(lo: f64, hi: f64) -> Interval {
        debug_assert!(lo <= hi || lo.is_nan() || hi.is_nan());
        Interval { lo, hi }
    }
    /// Lower bound.
    #[inline]
    pub fn lo(&self) -> f64 {
        self.lo
    }
    /// Upper bound.
    #[inline]
    pub fn hi(&self) -> f64 {
        self.hi
    }
    /// The midpoint (an approximation, for drawing and heuristics).
    pub fn mid(&self) -> f64 {
        0.5 * self.lo + 0.5 * self.hi
    }
    /// Whether the bounds are finite numbers (NaN or infinite bounds decide nothing).
    pub fn is_finite(&self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }
    /// Square root of an interval (its negative part clamped to 0).
    pub fn sqrt(self) -> Interval {
        let lo = if self.lo <= 0.0 {
            0.0
        } else {
            down(self.lo.sqrt()).max(0.0)
        };
        Interval {
            lo,
            hi: up(self.hi.max(0.0).sqrt()),
        }
    }
}

impl Interval {
    /// π enclosed: the double just below it and the next one.
    pub fn pi() -> Interval {
        // f64::consts::PI is the double nearest π, and lies below it
        Interval {
            lo: std::f64::consts::PI,
            hi: std::f64::consts::PI.next_up(),
        }
    }

    /// The arctangent of an interval (monotone: the enclosures of its ends' arctangents),
    /// proven: argument reduction and an alternating series with its rest bounded, every step
    /// outward-rounded.
    ///
    /// ```
    /// use penumbra::num::Interval;
    /// let quarter = Interval::point(1.0).atan() * Interval::point(4.0);
    /// let pi = Interval::pi();
    /// assert!(quarter.lo() <= pi.lo() && pi.hi() <= quarter.hi());
    /// assert!(quarter.hi() - quarter.lo() < 1e-13);
    /// ```
    pub fn atan(self) -> Interval {
        Interval {
            lo: atan_enclose(self.lo).lo,
            hi: atan_enclose(self.hi).hi,
        }
    }

    /// The angle in `[0, π]` of the vector `(c, s)` with `s >= 0` — `atan2(s, c)` — enclosed,
    /// for intervals enclosing `c` and `s`; `[0, π]` when they do not decide it (`s` may be
    /// 0 while `c` may be either sign).
    pub fn angle(s: Interval, c: Interval) -> Interval {
        let full = Interval::new(0.0, Interval::pi().hi);
        let q = |a: Interval, b: Interval| b.inv().map(|i| (a * i).atan());
        let half_pi = Interval::pi() * Interval::point(0.5);
        let out = if c.lo > 0.0 {
            q(s, c)
        } else if c.hi < 0.0 {
            q(s, -c).map(|a| Interval::pi() - a)
        } else if s.lo > 0.0 {
            q(c, s).map(|a| half_pi - a)
        } else {
            None
        };
        match out {
            // an angle of a vector with s >= 0 lies in [0, π]
            Some(a) => Interval::new(a.lo.max(0.0), a.hi.min(full.hi)),
            None => full,
        }
    }
}

/// `atan(v)` enclosed, for a double `v`: odd symmetry; `π/2 − atan(1/v)` above 1; two
/// halvings `atan x = 2 atan(x / (1 + √(1 + x²)))` down to `|x| <= tan(π/16) < 0.2`; then 12
/// terms of the alternating series `x − x³/3 + x⁵/5 − …` whose terms decrease there, so the
/// rest is at most the next term (`< 0.2²⁵ / 25 < 2⁻⁶²`). Every step in outward-rounded
/// interval arithmetic, so the result contains the exact `atan(v)`.
fn atan_enclose(v: f64) -> Interval {
    let half_pi = Interval::pi() * Interval::point(0.5);
    if v.is_nan() {
        return Interval::new(f64::NEG_INFINITY, f64::INFINITY);
    }
    if v < 0.0 {
        return -atan_enclose(-v);
    }
    if v == f64::INFINITY {
        return half_pi;
    }
    let one = Interval::ONE;
    let x = Interval::point(v);
    let (x, flip) = if v > 1.0 {
        (x.inv().expect("v > 1"), true)
    } else {
        (x, false)
    };
    let mut u = x;
    for _ in 0..2 {
        let d = one + (one + u * u).sqrt();
        u = u * d.inv().expect("1 + sqrt(..) >= 1");
    }
    let u2 = u * u;
    let mut term = u;
    let mut sum = Interval::ZERO;
    for k in 0..12i64 {
        let t = term * Interval::from_i64(2 * k + 1).inv().expect("odd");
        sum = if k % 2 == 0 { sum + t } else { sum - t };
        term = term * u2;
    }
    let rest = (term * Interval::from_i64(25).inv().expect("25")).hi;
    let a = (sum + Interval::new(-rest, rest)) * Interval::point(4.0);
    if flip {
        half_pi - a
    } else {
        a
    }
}

impl Add for Interval {
    type Output = Interval;
    #[inline]
    fn add(self, o: Interval) -> Interval {
        let lo = add_bounds(self.lo, o.lo).0;
        let hi = add_bounds(self.hi, o.hi).1;
        Interval { lo, hi }
    }
}
impl Sub for Interval {
    type Output = Interval;
    #[inline]
    fn sub(self, o: Interval) -> Interval {
        self + (-o)
    }
}
impl Neg for Interval {
    type Output = Interval;
    #[inline]
    fn neg(self) -> Interval {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}
impl Mul for Interval {
    type Output = Interval;
    #[inline]
    fn mul(self, o: Interval) -> Interval {
        // Factors of one sign each (the common case): the extreme products are known, and
        // directed rounding is monotone, so their bounds are the bounds of all four.
        if self.is_finite() && o.is_finite() {
            let one_sign = |a: Interval, b: Interval| -> Option<(f64, f64, f64, f64)> {
                match (a.lo >= 0.0, a.hi <= 0.0, b.lo >= 0.0, b.hi <= 0.0) {
                    (true, _, true, _) => Some((a.lo, b.lo, a.hi, b.hi)),
                    (true, _, _, true) => Some((a.hi, b.lo, a.lo, b.hi)),
                    (_, true, true, _) => Some((a.lo, b.hi, a.hi, b.lo)),
                    (_, true, _, true) => Some((a.hi, b.hi, a.lo, b.lo)),
                    _ => None,
                }
            };
            if let Some((x0, y0, x1, y1)) = one_sign(self, o) {
                return Interval {
                    lo: mul_bounds(x0, y0).0,
                    hi: mul_bounds(x1, y1).1,
                };
            }
        }
        four_products(self, o)
    }
}

/// The product as the bounds of all four products of the bounds (the whole line when one is
/// NaN): the definition, which factors straddling zero need.
fn four_products(a: Interval, b: Interval) -> Interval {
    let c = [
        mul_bounds(a.lo, b.lo),
        mul_bounds(a.lo, b.hi),
        mul_bounds(a.hi, b.lo),
        mul_bounds(a.hi, b.hi),
    ];
    if c.iter().any(|(l, h)| l.is_nan() || h.is_nan()) {
        return Interval {
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
        };
    }
    let lo = c.iter().map(|x| x.0).fold(f64::INFINITY, f64::min);
    let hi = c.iter().map(|x| x.1).fold(f64::NEG_INFINITY, f64::max);
    Interval { lo, hi }
}

impl Ring for Interval {
    fn zero() -> Self {
        Interval::point(0.0)
    }
    fn one() -> Self {
        Interval::point(1.0)
    }
    fn from_i64(v: i64) -> Self {
        let f = v as f64;
        if v.unsigned_abs() < (1u64 << 53) {
            Interval::point(f)
        } else {
            Interval {
                lo: down(f),
                hi: up(f),
            }
        }
    }
    /// Proven sign, or `None` when the interval contains 0 (and is not exactly `[0, 0]`).
    fn sign(&self) -> Option<Sign> {
        if self.lo > 0.0 {
            Some(Sign::Positive)
        } else if self.hi < 0.0 {
            Some(Sign::Negative)
        } else if self.lo == 0.0 && self.hi == 0.0 {
            Some(Sign::Zero)
        } else {
            None
        }
    }
    fn inv(&self) -> Option<Self> {
        if self.lo > 0.0 || self.hi < 0.0 {
            Some(Interval {
                lo: down(1.0 / self.hi),
                hi: up(1.0 / self.lo),
            })
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::{RationalBackend, Q};

    #[test]
    fn products_of_one_signed_factors_are_the_four_products() {
        // bounds of every sign and size: zeros, near the underflow guard, inexact products
        let mut vals = vec![0.0, -0.0, 1.0, -1.0, 0.1, -0.3, 3.0, 1e300, -1e300];
        for k in [-1074, -1060, -1030, -1022, -540, -520, -100, 0, 60, 500] {
            let x = 2f64.powi(k);
            vals.extend([x, -x, x * 1.1, -x / 3.0]);
        }
        vals.extend([UNDERFLOW_GUARD, -UNDERFLOW_GUARD, UNDERFLOW_GUARD.sqrt()]);
        let mut ivs = Vec::new();
        for &a in &vals {
            for &b in &vals {
                if a <= b {
                    ivs.push(Interval::new(a, b));
                }
            }
        }
        let mut one_signed = 0;
        for &a in &ivs {
            for &b in &ivs {
                let (got, want) = (a * b, four_products(a, b));
                // never looser than the four products (equal but near the underflow guard,
                // where those widen a product both ways and a zero factor's exact zero is
                // the bound)
                assert!(
                    want.lo <= got.lo && got.hi <= want.hi,
                    "{a:?} * {b:?}: {got:?}, the four products give {want:?}"
                );
                let tiny =
                    |(x, y): (f64, f64)| x != 0.0 && y != 0.0 && (x * y).abs() < UNDERFLOW_GUARD;
                let pairs = [(a.lo, b.lo), (a.lo, b.hi), (a.hi, b.lo), (a.hi, b.hi)];
                if !pairs.into_iter().any(tiny) {
                    assert_eq!(
                        (got.lo.to_bits(), got.hi.to_bits()),
                        (want.lo.to_bits(), want.hi.to_bits()),
                        "{a:?} * {b:?}"
                    );
                }
                // and sound: the exact products of the bounds lie inside
                let q = |x: f64| Q::from_f64_exact(x).expect("finite");
                for (x, y) in pairs {
                    let p = q(x) * q(y);
                    assert!(
                        (got.lo == f64::NEG_INFINITY || q(got.lo) <= p)
                            && (got.hi == f64::INFINITY || p <= q(got.hi)),
                        "{a:?} * {b:?}: {got:?}"
                    );
                }
                if (a.lo >= 0.0 || a.hi <= 0.0) && (b.lo >= 0.0 || b.hi <= 0.0) {
                    one_signed += 1;
                }
            }
        }
        assert!(one_signed > 1000, "{one_signed}");
    }
}
