//! Real algebraic numbers: a rational, or the only root of a square-free rational polynomial
//! in an open rational interval. Exact comparison (equality by the gcd of the two
//! polynomials), exact signs of polynomials at them, refinement by bisection.

use super::filter::{record, Pred};
use super::poly::{roots_between, Poly};
use super::{ExactRing, Interval, RationalBackend, Sign, Surd};
use std::cmp::Ordering;

/// A real algebraic number.
///
/// ```
/// use penumbra::num::{Algebraic, Poly, RationalBackend, Surd, Q};
/// let q = |v| Q::from_i64_exact(v);
/// // the roots of x² - 2, in increasing order
/// let r = Algebraic::real_roots(&Poly::new(vec![q(-2), q(0), q(1)]));
/// assert_eq!(r.len(), 2);
/// // the larger one is 0 + 1·√2
/// let s = Algebraic::from_surd(&Surd::new(q(0), q(1), q(2)));
/// assert_eq!(r[1].cmp(&s), std::cmp::Ordering::Equal);
/// assert_eq!(r[0].cmp(&Algebraic::Rational(q(-1))), std::cmp::Ordering::Less);
/// ```
#[derive(Clone, Debug)]
pub enum Algebraic<R> {
    /// A rational number.
    Rational(R),
    /// The only root of `poly` (square-free and primitive — integer coefficients, coprime,
    /// leading one positive —, degree ≥ 2 or not known to be rational)
    /// in the open interval `(lo, hi)`, where `poly(lo)` and `poly(hi)` are nonzero.
    Root {
        /// The square-free defining polynomial.
        poly: Poly<R>,
        /// Lower end of the isolating interval.
        lo: R,
        /// Upper end.
        hi: R,
    },
}

impl<R: RationalBackend> Algebraic<R> {
    /// The distinct real roots of a nonzero polynomial, in increasing order.
    ///
    /// # Panics
    /// When `p` is the zero polynomial (every number is a root).
    pub fn real_roots(p: &Poly<R>) -> Vec<Algebraic<R>> {
        assert!(!p.is_zero(), "Algebraic::real_roots of the zero polynomial");
        let p = p.square_free();
        match p.degree() {
            Some(0) => return Vec::new(),
            Some(1) => {
                let c = p.coeffs();
                return vec![Algebraic::Rational(-c[0].clone() / c[1].clone())];
            }
            _ => {}
        }
        let seq = p.sturm();
        let b = p.root_bound();
        isolate(&p, &seq, -b.clone(), b)
    }

    /// The real roots of `p` strictly between the rationals `lo < hi`, increasing.
    ///
    /// A filter decides first (counted as [`Pred::RootIsolation`]): when the Bernstein
    /// coefficients of `p` on `[lo, hi]`, enclosed in outward-rounded interval arithmetic,
    /// share one strict sign, `p` has that sign on all of `[lo, hi]` (a convex combination of
    /// them there) and has no root; otherwise the roots are isolated exactly, by a Sturm
    /// sequence on `(lo, hi)` alone.
    ///
    /// # Example
    /// ```
    /// use penumbra::num::{Algebraic, Poly, RationalBackend, Q};
    /// // (2t − 1)(t² − 2): roots 1/2 and ±√2
    /// let p = Poly::new(vec![2, -4, -1, 2].into_iter().map(Q::from_i64_exact).collect());
    /// let r = Algebraic::real_roots_between(&p, &Q::from_i64_exact(0), &Q::from_i64_exact(1));
    /// assert_eq!(r, vec![Algebraic::Rational(Q::from_ratio(1, 2))]);
    /// assert_eq!(Algebraic::real_roots_between(&p, &Q::from_i64_exact(2), &Q::from_i64_exact(9)), vec![]);
    /// ```
    pub fn real_roots_between(p: &Poly<R>, lo: &R, hi: &R) -> Vec<Algebraic<R>> {
        assert!(
            !p.is_zero(),
            "Algebraic::real_roots_between of the zero polynomial"
        );
        assert!(lo < hi, "Algebraic::real_roots_between: an empty interval");
        let proven = bernstein_sign(p, lo, hi).is_some();
        record(Pred::RootIsolation, proven);
        if proven {
            return Vec::new();
        }
        let p = p.square_free();
        let inside = |r: &R| r > lo && r < hi;
        match p.degree() {
            Some(0) => return Vec::new(),
            Some(1) => {
                let c = p.coeffs();
                let r = -c[0].clone() / c[1].clone();
                return if inside(&r) {
                    vec![Algebraic::Rational(r)]
                } else {
                    Vec::new()
                };
            }
            _ => {}
        }
        if p.sign_at(lo) == Sign::Zero || p.sign_at(hi) == Sign::Zero {
            // an end is a root: isolate on the whole line and keep the roots inside
            let (l, h) = (
                Algebraic::Rational(lo.clone()),
                Algebraic::Rational(hi.clone()),
            );
            return Algebraic::real_roots(&p)
                .into_iter()
                .filter(|r| *r > l && *r < h)
                .collect();
        }
        let seq = p.sturm();
        isolate(&p, &seq, lo.clone(), hi.clone())
    }

    /// The real roots of `p` in the closed interval `[lo, hi]`, increasing. The Bernstein
    /// filter of [`Algebraic::real_roots_between`] first, on rational bounds around `[lo, hi]`.
    pub fn real_roots_in(p: &Poly<R>, lo: &Algebraic<R>, hi: &Algebraic<R>) -> Vec<Algebraic<R>> {
        let ((l, _), (_, h)) = (lo.bounds(), hi.bounds());
        let proven = l < h && bernstein_sign(p, &l, &h).is_some();
        record(Pred::RootIsolation, proven);
        if proven {
            return Vec::new();
        }
        Algebraic::real_roots(p)
            .into_iter()
            .filter(|r| r.cmp(lo) != Ordering::Less && r.cmp(hi) != Ordering::Greater)
            .collect()
    }

    /// A surd (of one quadratic field or of several) as an algebraic number.
    ///
    /// For `a + b√d` with rational parts, the root of `(x - a)² - b²d` of the sign of `b`. For a
    /// tower element, a rational polynomial with the number as a root by eliminating the
    /// radicands from the top down: `(x - a)² - b²d` has coefficients `A + B√d'` in the next
    /// field down and the number is a root of `A² - B²d'` (real identities, whatever relations
    /// hold between the radicands); its root is the one whose isolating interval holds the
    /// number (exact comparisons).
    pub fn from_surd(s: &Surd<R>) -> Algebraic<R> {
        if let Some(r) = s.as_rational() {
            return Algebraic::Rational(r.clone());
        }
        if let Some((a, b, d)) = s.quadratic() {
            let (a, b, d) = (a.clone(), b.clone(), d.clone());
            // (x - a)² - b² d: two simple roots a ∓ |b|√d
            let p = Poly::new(vec![
                a.clone() * a.clone() - b.clone() * b.clone() * d,
                R::from_i64_exact(-2) * a,
                R::one(),
            ]);
            let mut roots = Algebraic::real_roots(&p);
            if roots.len() == 2 {
                return if b.exact_sign() == Sign::Positive {
                    roots.swap_remove(1)
                } else {
                    roots.swap_remove(0)
                };
            }
        }
        let p = eliminate_radicands(s);
        Algebraic::real_roots(&p)
            .into_iter()
            .find(|r| match r {
                Algebraic::Rational(q) => {
                    (s.clone() - Surd::rational(q.clone())).exact_sign() == Sign::Zero
                }
                Algebraic::Root { lo, hi, .. } => {
                    (s.clone() - Surd::rational(lo.clone())).exact_sign() == Sign::Positive
                        && (s.clone() - Surd::rational(hi.clone())).exact_sign() == Sign::Negative
                }
            })
            .unwrap_or_else(|| {
                // unreachable: s is a root of p and the isolating intervals of p's real roots
                // cover them all; kept total all the same
                Algebraic::Rational(s.as_rational().cloned().unwrap_or_else(R::zero))
            })
    }

    /// The value, when it is rational (known to be: a `Root` whose bisection hit it exactly
    /// becomes `Rational`).
    pub fn as_rational(&self) -> Option<&R> {
        match self {
            Algebraic::Rational(r) => Some(r),
            Algebraic::Root { .. } => None,
        }
    }

    /// The number as a surd `a + b√d` when its defining polynomial has degree at most 2
    /// (every rational, and every root of a rational quadratic); `None` for higher degrees.
    ///
    /// ```
    /// use penumbra::num::{cmp_surds, Algebraic, Poly, RationalBackend, Surd, Q};
    /// use std::cmp::Ordering;
    /// let q = |v| Q::from_i64_exact(v);
    /// // the roots of x² - 2x - 1 are 1 ∓ √2
    /// let r = Algebraic::real_roots(&Poly::new(vec![q(-1), q(-2), q(1)]));
    /// let (lo, hi) = (r[0].to_surd().unwrap(), r[1].to_surd().unwrap());
    /// assert_eq!(cmp_surds(&lo, &Surd::new(q(1), q(-1), q(2))), Ordering::Equal);
    /// assert_eq!(cmp_surds(&hi, &Surd::new(q(1), q(1), q(2))), Ordering::Equal);
    /// // a root of x³ - 2 is not a surd of one square root
    /// let c = Algebraic::real_roots(&Poly::new(vec![q(-2), q(0), q(0), q(1)]));
    /// assert_eq!(c[0].to_surd(), None);
    /// ```
    pub fn to_surd(&self) -> Option<Surd<R>> {
        let (poly, lo, hi) = match self {
            Algebraic::Rational(r) => return Some(Surd::rational(r.clone())),
            Algebraic::Root { poly, lo, hi } => (poly, lo, hi),
        };
        let c = poly.coeffs();
        match c.len() {
            2 => Some(Surd::rational(-c[0].clone() / c[1].clone())),
            3 => {
                // c₂x² + c₁x + c₀: (−c₁ ± √Δ) / 2c₂, the one in (lo, hi)
                let disc = c[1].clone() * c[1].clone()
                    - R::from_i64_exact(4) * c[0].clone() * c[2].clone();
                if disc.exact_sign() == Sign::Negative {
                    return None;
                }
                let two_a = R::from_i64_exact(2) * c[2].clone();
                let base = -c[1].clone() / two_a.clone();
                let unit = R::one() / two_a;
                [unit.clone(), -unit].into_iter().find_map(|b| {
                    let r = Surd::new(base.clone(), b, disc.clone());
                    let above = (r.clone() - Surd::rational(lo.clone())).exact_sign();
                    let below = (r.clone() - Surd::rational(hi.clone())).exact_sign();
                    (above == Sign::Positive && below == Sign::Negative).then_some(r)
                })
            }
            _ => None,
        }
    }

    /// Rational bounds `lo <= self <= hi` (equal for a rational).
    pub fn bounds(&self) -> (R, R) {
        match self {
            Algebraic::Rational(r) => (r.clone(), r.clone()),
            Algebraic::Root { lo, hi, .. } => (lo.clone(), hi.clone()),
        }
    }

    /// An f64 approximation (the midpoint of the isolating interval after refining it to a
    /// relative width below 2⁻⁶⁰).
    pub fn to_f64(&self) -> f64 {
        let mut x = self.clone();
        for _ in 0..400 {
            let (lo, hi) = x.bounds();
            let w = hi.clone() - lo.clone();
            let scale = lo.abs().max(hi.abs()).max(R::from_ratio(1, 1 << 30));
            if w * R::from_i64_exact(1 << 60) <= scale {
                break;
            }
            x.refine();
        }
        let (lo, hi) = x.bounds();
        RationalBackend::to_f64(&((lo + hi) / R::from_i64_exact(2)))
    }

    /// Halves the isolating interval (a root hit exactly becomes `Rational`).
    pub fn refine(&mut self) {
        let at_lo = self.sign_at_lo();
        self.halve(at_lo);
    }

    /// Whether `self` and `o` have the same representation (the same rational, or the same
    /// polynomial and isolating interval), so are equal; `false` says nothing about equality.
    /// Decided without arithmetic.
    pub fn same_repr(&self, o: &Algebraic<R>) -> bool {
        match (self, o) {
            (Algebraic::Rational(a), Algebraic::Rational(b)) => a == b,
            (
                Algebraic::Root { poly, lo, hi },
                Algebraic::Root {
                    poly: p2,
                    lo: l2,
                    hi: h2,
                },
            ) => lo == l2 && hi == h2 && poly == p2,
            _ => false,
        }
    }

    /// Halves the isolating interval `n` times ([`Algebraic::refine`], the polynomial's sign
    /// at the lower end found once).
    ///
    /// ```
    /// use penumbra::num::{Algebraic, Poly, RationalBackend, Q};
    /// // √2, the positive root of x² − 2, isolated in [1, 2]
    /// let p = Poly::new(vec![Q::from_i64_exact(-2), Q::from_i64_exact(0), Q::from_i64_exact(1)]);
    /// let mut r = Algebraic::real_roots(&p).pop().unwrap();
    /// r.refine_times(20);
    /// let (lo, hi) = r.bounds();
    /// let two = Q::from_i64_exact(2);
    /// assert!(lo.clone() * lo.clone() < two && hi.clone() * hi.clone() > two);
    /// assert!(hi - lo <= Q::from_ratio(1, 1 << 18));
    /// ```
    pub fn refine_times(&mut self, n: usize) {
        let at_lo = self.sign_at_lo();
        for _ in 0..n {
            self.halve(at_lo);
        }
    }

    /// The defining polynomial's sign at the lower end of the isolating interval (nonzero,
    /// the same after every halving); `Zero` for a rational.
    fn sign_at_lo(&self) -> Sign {
        match self {
            Algebraic::Rational(_) => Sign::Zero,
            Algebraic::Root { poly, lo, .. } => poly.sign_at(lo),
        }
    }

    /// One halving of the isolating interval, given [`Algebraic::sign_at_lo`].
    fn halve(&mut self, at_lo: Sign) {
        let Algebraic::Root { poly, lo, hi } = self else {
            return;
        };
        let m = (lo.clone() + hi.clone()) / R::from_i64_exact(2);
        let sm = poly.sign_at(&m);
        if sm == Sign::Zero {
            *self = Algebraic::Rational(m);
        } else if sm == at_lo {
            *lo = m;
        } else {
            *hi = m;
        }
    }

    /// The exact sign of `q(self)`.
    pub fn sign_of(&self, q: &Poly<R>) -> Sign {
        match self {
            Algebraic::Rational(r) => q.sign_at(r),
            Algebraic::Root { poly, lo, hi } => {
                if q.is_zero() {
                    return Sign::Zero;
                }
                // q's values on the isolating interval, enclosed exactly: away from 0, the sign
                let (ql, qh) = q.enclose(lo, hi);
                if ql.exact_sign() == Sign::Positive {
                    return Sign::Positive;
                }
                if qh.exact_sign() == Sign::Negative {
                    return Sign::Negative;
                }
                let g = poly.gcd(q);
                if g.degree().unwrap_or(0) > 0 && roots_between(&g.sturm(), lo, hi) == 1 {
                    return Sign::Zero;
                }
                // q has no root at self: shrink until it has none in the interval either
                let qs = q.square_free().sturm();
                let mut x = self.clone();
                loop {
                    match &x {
                        Algebraic::Rational(r) => return q.sign_at(r),
                        Algebraic::Root { lo, hi, .. } => {
                            let (sl, sh) = (q.sign_at(lo), q.sign_at(hi));
                            if sl != Sign::Zero
                                && sh != Sign::Zero
                                && roots_between(&qs, lo, hi) == 0
                            {
                                return sl;
                            }
                        }
                    }
                    x.refine();
                }
            }
        }
    }

    /// The exact sign of `u(self) + v(self)·√d` (`d >= 0`).
    pub fn sign_of_surd(&self, u: &Poly<R>, v: &Poly<R>, d: &R) -> Sign {
        let su = self.sign_of(u);
        let sv = if d.is_zero() {
            Sign::Zero
        } else {
            self.sign_of(v)
        };
        if sv == Sign::Zero {
            return su;
        }
        if su == Sign::Zero || su == sv {
            return if su == Sign::Zero { sv } else { su };
        }
        // opposite signs: the sign of u² − v²d decides which part is larger
        let n = u.mul(u).sub(&v.mul(v).scale(d));
        match self.sign_of(&n) {
            Sign::Zero => Sign::Zero,
            Sign::Positive => su,
            Sign::Negative => sv,
        }
    }

    /// Exact comparison (the [`Ord`] implementation).
    fn compare(&self, o: &Algebraic<R>) -> Ordering {
        match (self, o) {
            (Algebraic::Rational(a), Algebraic::Rational(b)) => a.cmp(b),
            (Algebraic::Root { .. }, Algebraic::Rational(r)) => cmp_root_rational(self, r),
            (Algebraic::Rational(r), Algebraic::Root { .. }) => cmp_root_rational(o, r).reverse(),
            (
                Algebraic::Root {
                    poly: p,
                    lo: pl,
                    hi: ph,
                },
                Algebraic::Root {
                    poly: q,
                    lo: ql,
                    hi: qh,
                },
            ) => {
                if ph <= ql {
                    return Ordering::Less;
                }
                if qh <= pl {
                    return Ordering::Greater;
                }
                if self.same_repr(o) {
                    return Ordering::Equal;
                }
                // overlapping intervals: equal exactly when a common root lies in both
                let g = p.gcd(q);
                if g.degree().unwrap_or(0) > 0 {
                    let lo = pl.clone().max(ql.clone());
                    let hi = ph.clone().min(qh.clone());
                    if roots_between(&g.sturm(), &lo, &hi) == 1 {
                        return Ordering::Equal;
                    }
                }
                let (mut a, mut b) = (self.clone(), o.clone());
                let (sa, sb) = (a.sign_at_lo(), b.sign_at_lo());
                loop {
                    a.halve(sa);
                    b.halve(sb);
                    let (al, ah) = a.bounds();
                    let (bl, bh) = b.bounds();
                    if ah < bl || (ah == bl && !(a.is_rational() && b.is_rational())) {
                        return Ordering::Less;
                    }
                    if bh < al || (bh == al && !(a.is_rational() && b.is_rational())) {
                        return Ordering::Greater;
                    }
                    if let (Some(x), Some(y)) = (a.as_rational(), b.as_rational()) {
                        return x.cmp(y);
                    }
                    if a.is_rational() || b.is_rational() {
                        return a.cmp(&b);
                    }
                }
            }
        }
    }

    fn is_rational(&self) -> bool {
        matches!(self, Algebraic::Rational(_))
    }

    /// A rational strictly between `self` and a larger `o`: the simplest one
    /// ([`simplest_between`](super::simplest_between)) between the bounds that first separate
    /// the two (both refined in turn).
    ///
    /// # Panics
    /// When `o <= self`.
    pub fn rational_between(&self, o: &Algebraic<R>) -> R {
        assert_eq!(
            self.cmp(o),
            Ordering::Less,
            "rational_between: not increasing"
        );
        let (mut a, mut b) = (self.clone(), o.clone());
        loop {
            let (_, ah) = a.bounds();
            let (bl, _) = b.bounds();
            if ah < bl {
                return super::rational::simplest_between(&ah, &bl);
            }
            if ah == bl && !a.is_rational() && !b.is_rational() {
                return ah;
            }
            a.refine();
            b.refine();
        }
    }
}

impl<R: RationalBackend> PartialEq for Algebraic<R> {
    fn eq(&self, o: &Algebraic<R>) -> bool {
        self.compare(o) == Ordering::Equal
    }
}

impl<R: RationalBackend> Eq for Algebraic<R> {}

impl<R: RationalBackend> PartialOrd for Algebraic<R> {
    fn partial_cmp(&self, o: &Algebraic<R>) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// Exact: equal numbers compare `Equal` whatever their polynomials and intervals.
impl<R: RationalBackend> Ord for Algebraic<R> {
    fn cmp(&self, o: &Algebraic<R>) -> Ordering {
        self.compare(o)
    }
}

/// `self` (a root) against a rational.
fn cmp_root_rational<R: RationalBackend>(a: &Algebraic<R>, r: &R) -> Ordering {
    let Algebraic::Root { poly, lo, hi } = a else {
        unreachable!("cmp_root_rational of a rational");
    };
    if r <= lo {
        return Ordering::Greater;
    }
    if r >= hi {
        return Ordering::Less;
    }
    let sr = poly.sign_at(r);
    if sr == Sign::Zero {
        Ordering::Equal
    } else if sr == poly.sign_at(lo) {
        // no sign change on (lo, r]: the root is above r
        Ordering::Greater
    } else {
        Ordering::Less
    }
}

/// The roots of the square-free `p` (Sturm sequence `seq`) in `(lo, hi)`, whose ends are not
/// roots, each in an isolating interval, increasing.
fn isolate<R: RationalBackend>(p: &Poly<R>, seq: &[Poly<R>], lo: R, hi: R) -> Vec<Algebraic<R>> {
    let mut out = Vec::new();
    // (lo, hi, roots inside), ends never roots
    let mut stack = vec![(lo, hi)];
    while let Some((lo, hi)) = stack.pop() {
        let n = roots_between(seq, &lo, &hi);
        if n == 0 {
            continue;
        }
        if n == 1 {
            out.push(Algebraic::Root {
                poly: p.clone(),
                lo,
                hi,
            });
            continue;
        }
        let m = split_point(p, &lo, &hi, &mut out);
        stack.push((lo, m.clone()));
        stack.push((m, hi));
    }
    out.sort();
    out.dedup_by(|a, b| *a == *b);
    out
}

/// The sign `p` has on all of `[lo, hi]` when interval arithmetic proves one: `p(lo + w s)`,
/// `w = hi − lo`, in the Bernstein basis of degree `n` on `s ∈ [0, 1]` has the coefficients
/// `β_j / C(n, j)` with `β_j = Σ_{i ≤ j} C(n − i, j − i) a_i` (`a` the shifted and scaled
/// coefficients), so the sign of every `β_j` strictly alike proves it.
fn bernstein_sign<R: RationalBackend>(p: &Poly<R>, lo: &R, hi: &R) -> Option<Sign> {
    let c = p.coeffs();
    let n = c.len().checked_sub(1)?;
    if n > 50 {
        return None; // binomials (and their partial products) past f64's exact integers
    }
    let (l, w) = (
        Interval::enclosing(lo),
        Interval::enclosing(&(hi.clone() - lo.clone())),
    );
    let mut a: Vec<Interval> = c.iter().map(Interval::enclosing).collect();
    // Taylor shift by l: a(s) = p(l + s)
    for i in 0..n {
        for j in (i..n).rev() {
            a[j] = a[j] + l * a[j + 1];
        }
    }
    let mut wk = Interval::point(1.0);
    for ak in a.iter_mut() {
        *ak = *ak * wk;
        wk = wk * w;
    }
    let binom = |m: usize, k: usize| -> f64 {
        let mut b = 1.0f64;
        for t in 0..k {
            b = b * (m - t) as f64 / (t + 1) as f64;
        }
        b.round()
    };
    let mut sign = None;
    for j in 0..=n {
        let mut b = Interval::point(0.0);
        for (i, ai) in a.iter().enumerate().take(j + 1) {
            b = b + *ai * Interval::point(binom(n - i, j - i));
        }
        let s = if b.lo() > 0.0 {
            Sign::Positive
        } else if b.hi() < 0.0 {
            Sign::Negative
        } else {
            return None;
        };
        if sign.is_some_and(|t| t != s) {
            return None;
        }
        sign = Some(s);
    }
    sign
}

/// A rational in `(lo, hi)` that is not a root of `p`, splitting the interval; roots hit on
/// the way are recorded in `out` (they are rational).
fn split_point<R: RationalBackend>(p: &Poly<R>, lo: &R, hi: &R, out: &mut Vec<Algebraic<R>>) -> R {
    let w = hi.clone() - lo.clone();
    for (n, d) in [
        (1, 2),
        (1, 3),
        (2, 3),
        (1, 5),
        (2, 5),
        (3, 5),
        (4, 5),
        (1, 7),
    ] {
        let m = lo.clone() + w.clone() * R::from_ratio(n, d);
        if p.sign_at(&m) != Sign::Zero {
            return m;
        }
        out.push(Algebraic::Rational(m));
    }
    // more rational roots in one interval than the degree allows cannot happen for degree < 8;
    // keep trying finer points
    let mut k = 11;
    loop {
        let m = lo.clone() + w.clone() * R::from_ratio(1, k);
        if p.sign_at(&m) != Sign::Zero {
            return m;
        }
        out.push(Algebraic::Rational(m));
        k += 2;
    }
}

/// A nonzero rational polynomial with the surd `s` as a root: `x - s` with its radicands
/// eliminated from the largest down (`P = A + B√d` ↦ `A² - B²d`, coefficient by coefficient).
fn eliminate_radicands<R: RationalBackend>(s: &Surd<R>) -> Poly<R> {
    let mut p: Vec<Surd<R>> = vec![-s.clone(), Surd::rational(R::one())];
    loop {
        let top = p.iter().filter_map(|c| c.top_radicand()).max().cloned();
        let Some(d) = top else {
            let c = p
                .iter()
                .map(|c| c.as_rational().cloned().unwrap_or_else(R::zero))
                .collect();
            return Poly::new(c);
        };
        let (a, b): (Vec<_>, Vec<_>) = p.iter().map(|c| c.parts_over(&d)).unzip();
        let dd = Surd::rational(d);
        let a2 = surd_poly_mul(&a, &a);
        let b2 = surd_poly_mul(&b, &b);
        p = a2
            .into_iter()
            .zip(b2)
            .map(|(x, y)| x - y * dd.clone())
            .collect();
    }
}

fn surd_poly_mul<R: RationalBackend>(x: &[Surd<R>], y: &[Surd<R>]) -> Vec<Surd<R>> {
    let mut out = vec![Surd::rational(R::zero()); x.len() + y.len() - 1];
    for (i, a) in x.iter().enumerate() {
        for (j, b) in y.iter().enumerate() {
            out[i + j] = out[i + j].clone() + a.clone() * b.clone();
        }
    }
    out
}
