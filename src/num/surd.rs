//! Quadratic surds `a + b·√d` with rational `a`, `b`, `d` (`d >= 0`): the numbers of
//! four-line stabbers (roots of a quadratic with rational coefficients).
//!
//! All surds that are combined arithmetically must live in the same field `Q(√d)` (or be
//! rational); the kernel guarantees that by construction. Comparing surds from *different*
//! fields is [`cmp_surds`].

use super::filter::{self, Pred};
use super::interval::Interval;
use super::rational::RationalBackend;
use super::ring::{ExactRing, Ring, Sign};
use std::cmp::Ordering;
use std::ops::{Add, Mul, Neg, Sub};

/// `a + b·√d`, exactly.
///
/// # Example
/// ```
/// use penumbra::num::{Surd, Q, RationalBackend, ExactRing, Sign};
/// // 1 - √2 < 0
/// let x = Surd::new(Q::from_i64_exact(1), Q::from_i64_exact(-1), Q::from_i64_exact(2));
/// assert_eq!(x.exact_sign(), Sign::Negative);
/// // (1 + √2)(1 - √2) = -1
/// let y = Surd::new(Q::from_i64_exact(1), Q::from_i64_exact(1), Q::from_i64_exact(2));
/// assert_eq!((x * y).as_rational(), Some(&Q::from_i64_exact(-1)));
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Surd<R> {
    a: R,
    b: R,
    d: R,
}

impl<R: RationalBackend> Surd<R> {
    /// `a + b√d`; `d` must be `>= 0`. A perfect-square `d` is folded into `a` (so `b != 0`
    /// implies `√d` is irrational) and a fractional `d = p/q` becomes the integer `pq` (with `b`
    /// divided by `q`); square factors of the integer are not extracted.
    pub fn new(a: R, b: R, d: R) -> Surd<R> {
        assert!(
            d.exact_sign() != Sign::Negative,
            "Surd::new: negative radicand"
        );
        if b.is_zero() || d.is_zero() {
            return Surd::rational(a);
        }
        if let Some(r) = d.sqrt_exact() {
            return Surd::rational(a + b * r);
        }
        // an integer radicand: √(p/q) = √(pq)/q
        let (p, q) = d.to_bigints();
        if q != num_bigint::BigInt::from(1) {
            let qr = R::from_bigints(&q, &num_bigint::BigInt::from(1));
            let d = R::from_bigints(&(p * &q), &num_bigint::BigInt::from(1));
            return Surd { a, b: b / qr, d };
        }
        Surd { a, b, d }
    }
    /// A rational value.
    pub fn rational(a: R) -> Surd<R> {
        Surd {
            a,
            b: R::zero(),
            d: R::zero(),
        }
    }
    /// The rational part `a`.
    pub fn a(&self) -> &R {
        &self.a
    }
    /// The coefficient `b` of `√d`.
    pub fn b(&self) -> &R {
        &self.b
    }
    /// The radicand `d` (0 for a rational value).
    pub fn d(&self) -> &R {
        &self.d
    }
    /// `Some(a)` when the value is rational.
    pub fn as_rational(&self) -> Option<&R> {
        if self.b.is_zero() {
            Some(&self.a)
        } else {
            None
        }
    }
    /// The conjugate `a - b√d`.
    pub fn conjugate(&self) -> Surd<R> {
        Surd {
            a: self.a.clone(),
            b: -self.b.clone(),
            d: self.d.clone(),
        }
    }
    /// The norm `(a + b√d)(a - b√d) = a² - b²d`, a rational.
    pub fn norm(&self) -> R {
        self.a.clone() * self.a.clone() - self.b.clone() * self.b.clone() * self.d.clone()
    }
    /// An enclosing f64 interval.
    pub fn enclose(&self) -> Interval {
        let iv = |r: &R| {
            let (lo, hi) = r.enclose();
            Interval::new(lo, hi)
        };
        if self.b.is_zero() {
            iv(&self.a)
        } else {
            iv(&self.a) + iv(&self.b) * iv(&self.d).sqrt()
        }
    }
    /// The nearest-ish f64 (for output and drawing only).
    pub fn to_f64(&self) -> f64 {
        if self.b.is_zero() {
            self.a.to_f64()
        } else {
            self.a.to_f64() + self.b.to_f64() * self.d.to_f64().sqrt()
        }
    }
    /// Both operands over one radicand. `Q(√d1) = Q(√d2)` exactly when `d1/d2` is a rational
    /// square `r²`; then `b√d1 = (b·r)√d2`. Combining surds of two different quadratic fields
    /// is a programming error (their sum is not a surd): compare them with [`cmp_surds`].
    fn unify(self, o: Surd<R>) -> (Surd<R>, Surd<R>) {
        if self.b.is_zero() || o.b.is_zero() || self.d == o.d {
            return (self, o);
        }
        let r = (self.d.clone() / o.d.clone())
            .sqrt_exact()
            .unwrap_or_else(|| {
                panic!(
                    "surds from different fields Q(√{}) and Q(√{}) combined",
                    self.d, o.d
                )
            });
        // keep the smaller radicand
        if self.d > o.d {
            (
                Surd {
                    a: self.a,
                    b: self.b * r,
                    d: o.d.clone(),
                },
                o,
            )
        } else {
            let inv = R::one() / r;
            let d = self.d.clone();
            (
                self,
                Surd {
                    a: o.a,
                    b: o.b * inv,
                    d,
                },
            )
        }
    }
    fn field(&self, o: &Surd<R>) -> R {
        if self.b.is_zero() {
            o.d.clone()
        } else {
            self.d.clone()
        }
    }
    fn exact_sign_uncounted(&self) -> Sign {
        let sa = self.a.exact_sign();
        let sb = self.b.exact_sign();
        if sb == Sign::Zero {
            return sa;
        }
        if sa == Sign::Zero || sa == sb {
            return sb;
        }
        // opposite signs: compare a² with b²d
        let a2 = self.a.clone() * self.a.clone();
        let b2d = self.b.clone() * self.b.clone() * self.d.clone();
        match a2.cmp(&b2d) {
            Ordering::Greater => sa,
            Ordering::Less => sb,
            Ordering::Equal => Sign::Zero,
        }
    }
}

impl<R: RationalBackend> Add for Surd<R> {
    type Output = Surd<R>;
    fn add(self, o: Surd<R>) -> Surd<R> {
        let (this, o) = self.unify(o);
        let d = this.field(&o);
        let self_ = this;
        Surd::new(self_.a + o.a, self_.b + o.b, d)
    }
}
impl<R: RationalBackend> Sub for Surd<R> {
    type Output = Surd<R>;
    fn sub(self, o: Surd<R>) -> Surd<R> {
        let (this, o) = self.unify(o);
        let d = this.field(&o);
        let self_ = this;
        Surd::new(self_.a - o.a, self_.b - o.b, d)
    }
}
impl<R: RationalBackend> Neg for Surd<R> {
    type Output = Surd<R>;
    fn neg(self) -> Surd<R> {
        Surd {
            a: -self.a,
            b: -self.b,
            d: self.d,
        }
    }
}
impl<R: RationalBackend> Mul for Surd<R> {
    type Output = Surd<R>;
    fn mul(self, o: Surd<R>) -> Surd<R> {
        let (s, o) = self.unify(o);
        let d = s.field(&o);
        let self_ = s;
        let a = self_.a.clone() * o.a.clone() + self_.b.clone() * o.b.clone() * d.clone();
        let b = self_.a * o.b + self_.b * o.a;
        Surd::new(a, b, d)
    }
}

impl<R: RationalBackend> Ring for Surd<R> {
    fn zero() -> Self {
        Surd::rational(R::zero())
    }
    fn one() -> Self {
        Surd::rational(R::one())
    }
    fn from_i64(v: i64) -> Self {
        Surd::rational(R::from_i64(v))
    }
    fn sign(&self) -> Option<Sign> {
        Some(self.exact_sign())
    }
    fn inv(&self) -> Option<Self> {
        let n = self.norm();
        let ninv = n.inv()?;
        let c = self.conjugate();
        Some(Surd::new(c.a * ninv.clone(), c.b * ninv, c.d))
    }
}

impl<R: RationalBackend> ExactRing for Surd<R> {
    /// Filtered: an interval enclosure decides when it excludes 0; otherwise exact.
    fn exact_sign(&self) -> Sign {
        if self.b.is_zero() {
            return self.a.exact_sign();
        }
        match filter::arithmetic() {
            filter::Arithmetic::Filtered => {}
            filter::Arithmetic::Exact => {
                filter::record(Pred::SurdSign, false);
                return self.exact_sign_uncounted();
            }
            filter::Arithmetic::F64 => {
                filter::record_unchecked(Pred::SurdSign);
                return self.to_f64().sign().unwrap_or(Sign::Zero);
            }
        }
        if let Some(s) = self.enclose().sign() {
            filter::record(Pred::SurdSign, true);
            return s;
        }
        filter::record(Pred::SurdSign, false);
        self.exact_sign_uncounted()
    }
}

/// Exact comparison of two surds that may live in different fields `Q(√d1)`, `Q(√d2)`.
///
/// # Example
/// ```
/// use penumbra::num::{cmp_surds, Surd, Q, RationalBackend};
/// use std::cmp::Ordering;
/// let r2 = Surd::new(Q::from_i64_exact(0), Q::from_i64_exact(1), Q::from_i64_exact(2));
/// let r3 = Surd::new(Q::from_i64_exact(0), Q::from_i64_exact(1), Q::from_i64_exact(3));
/// assert_eq!(cmp_surds(&r2, &r3), Ordering::Less);
/// ```
pub fn cmp_surds<R: RationalBackend>(x: &Surd<R>, y: &Surd<R>) -> Ordering {
    let same_field = x.b.is_zero()
        || y.b.is_zero()
        || x.d == y.d
        || (x.d.clone() / y.d.clone()).sqrt_exact().is_some();
    if same_field {
        return match (x.clone() - y.clone()).exact_sign() {
            Sign::Negative => Ordering::Less,
            Sign::Zero => Ordering::Equal,
            Sign::Positive => Ordering::Greater,
        };
    }
    let decided = match filter::arithmetic() {
        filter::Arithmetic::Filtered => (x.enclose() - y.enclose()).sign(),
        filter::Arithmetic::Exact => None,
        filter::Arithmetic::F64 => {
            filter::record_unchecked(Pred::SurdCompare);
            return (x.to_f64() - y.to_f64())
                .partial_cmp(&0.0)
                .unwrap_or(Ordering::Equal);
        }
    };
    if let Some(s) = decided {
        filter::record(Pred::SurdCompare, true);
        return match s {
            Sign::Negative => Ordering::Less,
            Sign::Zero => Ordering::Equal,
            Sign::Positive => Ordering::Greater,
        };
    }
    filter::record(Pred::SurdCompare, false);
    // x - y = u - v with u = (ax - ay) + bx√dx (in Q(√dx)) and v = by√dy.
    let u = Surd::new(x.a.clone() - y.a.clone(), x.b.clone(), x.d.clone());
    let su = u.exact_sign_uncounted();
    let sv = y.b.exact_sign(); // sign of by√dy
    let s = if su != sv {
        // u - v has the sign of u (or of -v) whenever the two differ in sign
        if su == Sign::Zero {
            sv.flip()
        } else {
            su
        }
    } else {
        // same sign s: u - v = s(|u| - |v|); compare u² with v² = by²dy
        let u2 = u.clone() * u;
        let v2 = y.b.clone() * y.b.clone() * y.d.clone();
        let diff = Surd::new(u2.a - v2, u2.b, u2.d);
        su.times(diff.exact_sign_uncounted())
    };
    match s {
        Sign::Negative => Ordering::Less,
        Sign::Zero => Ordering::Equal,
        Sign::Positive => Ordering::Greater,
    }
}
