//! Univariate polynomials with exact rational coefficients: arithmetic, Euclid's gcd,
//! square-free parts, interpolation and Sturm sequences — what [`super::Algebraic`] needs to
//! isolate and compare real roots exactly.

use super::filter::{record, Pred};
use super::interval::Interval;
use super::{RationalBackend, Sign};
use std::cmp::Ordering;

/// A polynomial `c[0] + c[1] x + … + c[n] xⁿ` over an exact rational backend, stored with no
/// trailing zero coefficient (the zero polynomial has no coefficients).
///
/// ```
/// use penumbra::num::{Poly, RationalBackend, Q};
/// let q = |v| Q::from_i64_exact(v);
/// // (x - 1)(x - 2) = x² - 3x + 2
/// let p = Poly::new(vec![q(-1), q(1)]).mul(&Poly::new(vec![q(-2), q(1)]));
/// assert_eq!(p.coeffs(), &[q(2), q(-3), q(1)]);
/// assert_eq!(p.eval(&q(2)), q(0));
/// // its gcd with x - 1 is x - 1 (monic)
/// assert_eq!(p.gcd(&Poly::new(vec![q(-1), q(1)])).coeffs(), &[q(-1), q(1)]);
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Poly<R> {
    c: Vec<R>,
}

impl<R: RationalBackend> Poly<R> {
    /// The polynomial with these coefficients, lowest degree first (trailing zeros dropped).
    pub fn new(mut c: Vec<R>) -> Poly<R> {
        while c.last().is_some_and(|x| x.is_zero()) {
            c.pop();
        }
        Poly { c }
    }

    /// The zero polynomial.
    pub fn zero() -> Poly<R> {
        Poly { c: Vec::new() }
    }

    /// The constant `v`.
    pub fn constant(v: R) -> Poly<R> {
        Poly::new(vec![v])
    }

    /// The coefficients, lowest degree first.
    pub fn coeffs(&self) -> &[R] {
        &self.c
    }

    /// The degree; `None` for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        self.c.len().checked_sub(1)
    }

    /// Whether this is the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.c.is_empty()
    }

    /// The value at `x` (Horner).
    pub fn eval(&self, x: &R) -> R {
        let mut acc = R::zero();
        for c in self.c.iter().rev() {
            acc = acc * x.clone() + c.clone();
        }
        acc
    }

    /// The exact sign of the value at `x`: Horner's scheme in outward-rounded intervals
    /// decides when its enclosure excludes zero, else the exact value (counted as
    /// [`Pred::PolySign`]).
    ///
    /// ```
    /// use penumbra::num::{Poly, RationalBackend, Sign, Q};
    /// let q = |n, d| Q::from_ratio(n, d);
    /// // (3t - 1)(t + 2) = 3t² + 5t - 2
    /// let p = Poly::new(vec![q(-2, 1), q(5, 1), q(3, 1)]);
    /// assert_eq!(p.sign_at(&q(1, 3)), Sign::Zero);
    /// assert_eq!(p.sign_at(&q(1, 2)), Sign::Positive);
    /// assert_eq!(p.sign_at(&q(-1, 1)), Sign::Negative);
    /// ```
    pub fn sign_at(&self, x: &R) -> Sign {
        let acc = self.enclose_on(Interval::enclosing(x));
        if acc.is_finite() && acc.lo() > 0.0 {
            record(Pred::PolySign, true);
            return Sign::Positive;
        }
        if acc.is_finite() && acc.hi() < 0.0 {
            record(Pred::PolySign, true);
            return Sign::Negative;
        }
        record(Pred::PolySign, false);
        self.eval(x).exact_sign()
    }

    /// An enclosure of the values on `x` (Horner in outward-rounded interval arithmetic, each
    /// coefficient enclosed).
    ///
    /// ```
    /// use penumbra::num::{Interval, Poly, RationalBackend, Q};
    /// // x² − 2 on [1, 2]: the enclosure holds −1 and 2, the values at the ends
    /// let p = Poly::new(vec![Q::from_i64_exact(-2), Q::from_i64_exact(0), Q::from_i64_exact(1)]);
    /// let v = p.enclose_on(Interval::new(1.0, 2.0));
    /// assert!(v.lo() <= -1.0 && v.hi() >= 2.0);
    /// ```
    pub fn enclose_on(&self, x: Interval) -> Interval {
        let mut acc = Interval::ZERO;
        for c in self.c.iter().rev() {
            acc = acc * x + Interval::enclosing(c);
        }
        acc
    }

    /// `self + o`.
    pub fn add(&self, o: &Poly<R>) -> Poly<R> {
        let n = self.c.len().max(o.c.len());
        let get = |p: &Poly<R>, i: usize| p.c.get(i).cloned().unwrap_or_else(R::zero);
        Poly::new((0..n).map(|i| get(self, i) + get(o, i)).collect())
    }

    /// `self - o`.
    pub fn sub(&self, o: &Poly<R>) -> Poly<R> {
        self.add(&o.scale(&-R::one()))
    }

    /// `self · o`.
    pub fn mul(&self, o: &Poly<R>) -> Poly<R> {
        if self.is_zero() || o.is_zero() {
            return Poly::zero();
        }
        let mut c = vec![R::zero(); self.c.len() + o.c.len() - 1];
        for (i, a) in self.c.iter().enumerate() {
            for (j, b) in o.c.iter().enumerate() {
                c[i + j] = c[i + j].clone() + a.clone() * b.clone();
            }
        }
        Poly::new(c)
    }

    /// `s · self`.
    pub fn scale(&self, s: &R) -> Poly<R> {
        Poly::new(self.c.iter().map(|c| c.clone() * s.clone()).collect())
    }

    /// The derivative.
    pub fn derivative(&self) -> Poly<R> {
        Poly::new(
            self.c
                .iter()
                .enumerate()
                .skip(1)
                .map(|(i, c)| c.clone() * R::from_i64_exact(i as i64))
                .collect(),
        )
    }

    /// Quotient and remainder of the division by the nonzero `d`.
    ///
    /// # Panics
    /// When `d` is the zero polynomial.
    pub fn div_rem(&self, d: &Poly<R>) -> (Poly<R>, Poly<R>) {
        let dn = d
            .degree()
            .expect("Poly::div_rem: division by the zero polynomial");
        let lead = d.c[dn].clone();
        let mut r = self.c.clone();
        let mut q = vec![R::zero(); self.c.len().saturating_sub(dn)];
        while r.len() > dn && !r.is_empty() {
            let k = r.len() - 1 - dn;
            let f = r[r.len() - 1].clone() / lead.clone();
            for (i, dc) in d.c.iter().enumerate() {
                r[k + i] = r[k + i].clone() - f.clone() * dc.clone();
            }
            q[k] = f;
            r.pop();
            while r.last().is_some_and(|x| x.is_zero()) {
                r.pop();
            }
        }
        (Poly::new(q), Poly::new(r))
    }

    /// The positive multiple with coprime integer coefficients (the zero polynomial stays
    /// zero): the same roots, the same signs, and the shortest coefficients of any such
    /// multiple — what keeps Euclid's remainders and Sturm sequences from growing.
    ///
    /// ```
    /// use penumbra::num::{Poly, RationalBackend, Q};
    /// let q = |n, d| Q::from_ratio(n, d);
    /// let p = Poly::new(vec![q(-3, 4), q(0, 1), q(3, 2)]); // (3/2) x² − 3/4
    /// assert_eq!(p.primitive().coeffs(), &[q(-1, 1), q(0, 1), q(2, 1)]);
    /// assert_eq!(p.scale(&q(-1, 1)).primitive().coeffs(), &[q(1, 1), q(0, 1), q(-2, 1)]);
    /// ```
    pub fn primitive(&self) -> Poly<R> {
        Poly::new(R::primitive_multiple_of(&self.c))
    }

    /// The monic multiple (the zero polynomial stays zero).
    pub fn monic(&self) -> Poly<R> {
        match self.c.last() {
            None => Poly::zero(),
            Some(l) => {
                let inv = R::one() / l.clone();
                self.scale(&inv)
            }
        }
    }

    /// The monic greatest common divisor (zero only when both are zero).
    pub fn gcd(&self, o: &Poly<R>) -> Poly<R> {
        let (mut a, mut b) = (self.clone(), o.clone());
        while !b.is_zero() {
            let r = a.div_rem(&b).1;
            a = b;
            b = r.primitive();
        }
        a.monic()
    }

    /// The square-free part `p / gcd(p, p')`, primitive ([`Poly::primitive`], a positive
    /// multiple of the monic one): the same real roots, each simple.
    pub fn square_free(&self) -> Poly<R> {
        if self.degree().unwrap_or(0) == 0 {
            return self.primitive();
        }
        let g = self.gcd(&self.derivative());
        self.div_rem(&g).0.primitive()
    }

    /// The polynomial of degree `< xs.len()` through the points `(xs[i], ys[i])` (Newton's
    /// divided differences; the `xs` must be distinct).
    pub fn interpolate(xs: &[R], ys: &[R]) -> Poly<R> {
        let n = xs.len();
        let mut dd: Vec<R> = ys.to_vec();
        for j in 1..n {
            for i in (j..n).rev() {
                dd[i] = (dd[i].clone() - dd[i - 1].clone()) / (xs[i].clone() - xs[i - j].clone());
            }
        }
        let mut p = Poly::constant(dd[n - 1].clone());
        for i in (0..n - 1).rev() {
            p = p
                .mul(&Poly::new(vec![-xs[i].clone(), R::one()]))
                .add(&Poly::constant(dd[i].clone()));
        }
        p
    }

    /// The Sturm sequence `p, p', -rem(p, p'), …` of a nonzero polynomial, every term after
    /// `p` made primitive ([`Poly::primitive`]: a positive multiple, so the sign variations at
    /// every point are those of the plain sequence, with short coefficients).
    pub fn sturm(&self) -> Vec<Poly<R>> {
        let mut seq = vec![self.clone()];
        let d = self.derivative().primitive();
        if d.is_zero() {
            return seq;
        }
        seq.push(d);
        loop {
            let n = seq.len();
            let r = seq[n - 2].div_rem(&seq[n - 1]).1;
            if r.is_zero() {
                return seq;
            }
            seq.push(r.scale(&-R::one()).primitive());
        }
    }

    /// A bound `B` with every real root in `(-B, B)` (Cauchy's: `1 + max |cᵢ / cₙ|`).
    pub fn root_bound(&self) -> R {
        let n = self.c.len() - 1;
        let lead = self.c[n].abs();
        let m = self.c[..n]
            .iter()
            .map(|c| c.abs() / lead.clone())
            .max()
            .unwrap_or_else(R::zero);
        m + R::one()
    }

    /// An enclosure `[lo, hi]` of the values on the interval `[a, b]` (`a <= b`), by interval
    /// Horner evaluation in exact rationals.
    pub fn enclose(&self, a: &R, b: &R) -> (R, R) {
        let (mut lo, mut hi) = (R::zero(), R::zero());
        for c in self.c.iter().rev() {
            let prods = [
                lo.clone() * a.clone(),
                lo.clone() * b.clone(),
                hi.clone() * a.clone(),
                hi.clone() * b.clone(),
            ];
            let mn = prods.iter().min().cloned().unwrap_or_else(R::zero);
            let mx = prods.iter().max().cloned().unwrap_or_else(R::zero);
            lo = mn + c.clone();
            hi = mx + c.clone();
        }
        (lo, hi)
    }
}

/// The number of sign changes of a Sturm sequence at `x` (zeros skipped).
pub(super) fn variations<R: RationalBackend>(seq: &[Poly<R>], x: &R) -> usize {
    let mut count = 0;
    let mut last = Sign::Zero;
    for p in seq {
        let s = p.sign_at(x);
        if s == Sign::Zero {
            continue;
        }
        if last != Sign::Zero && s != last {
            count += 1;
        }
        last = s;
    }
    count
}

/// The number of distinct real roots in the open interval `(a, b)` of the polynomial whose
/// Sturm sequence is `seq`, when neither `a` nor `b` is a root and `a < b`.
pub(super) fn roots_between<R: RationalBackend>(seq: &[Poly<R>], a: &R, b: &R) -> usize {
    debug_assert!(a.cmp(b) == Ordering::Less);
    variations(seq, a).saturating_sub(variations(seq, b))
}
