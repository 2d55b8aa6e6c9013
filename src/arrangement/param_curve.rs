//! Segments and conic arcs as parametrized curves: the image of a parameter interval
//! `[lo, hi]` (ends in `Q(√D)`) under a rational map `t ↦ (X(t) : Y(t) : W(t))` with rational
//! polynomial coordinates of degree ≤ 2, common factors removed — degree 1 a segment of a
//! line, degree 2 an arc of a nondegenerate conic (the map is then birational onto it); `W`
//! has no root on `[lo, hi]`. Shadow edges under a linear light are such curves in the light's
//! own parameter: a real vertex's trace has degree 1, an apparent vertex's trace on a swath
//! conic degree 2.
//!
//! Each curve carries its support's implicit equation `I(p) = 0` (a line `n · p`, or a conic
//! `(l₁·p)² − (l₀·p)(l₂·p)`, from the basis dual to the map's coefficient vectors) and the
//! inverse `t = (l₁·p) / (l₀·p)` on its support: what [`super::CurveArrangement`] decides
//! with.

use crate::kernel::Point2;
use crate::num::{Algebraic, ExactRing, Interval, Poly, RationalBackend, Ring, Sign, Surd, Q};
use std::cmp::Ordering;
use std::fmt;
use std::sync::Arc;

/// Why a [`ParamCurve`] could not be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CurveError {
    /// The map is constant (a point, not a curve).
    Constant,
    /// After removing common factors the map still has degree above 2.
    DegreeTooHigh(usize),
    /// A degree-2 map onto a line (two-to-one): not a conic arc.
    Folded,
    /// `W` vanishes on the interval: the curve runs through infinity.
    ThroughInfinity,
    /// `lo >= hi`.
    EmptyInterval,
    /// An end of the parameter interval is not in one quadratic field `Q(√D)` (a number of
    /// several fields: the arrangement decides crossings against ends of one field).
    EndNotQuadratic,
}

impl fmt::Display for CurveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CurveError::Constant => write!(f, "the curve's map is constant"),
            CurveError::DegreeTooHigh(d) => write!(f, "the curve's map has degree {d} > 2"),
            CurveError::Folded => write!(f, "a degree-2 map onto a line"),
            CurveError::ThroughInfinity => write!(f, "the curve runs through infinity"),
            CurveError::EmptyInterval => write!(f, "the parameter interval is empty"),
            CurveError::EndNotQuadratic => {
                write!(
                    f,
                    "an end of the parameter interval is not in one field Q(√D)"
                )
            }
        }
    }
}

impl std::error::Error for CurveError {}

/// A segment or conic arc: `t ↦ (X(t) : Y(t) : W(t))` on `[lo, hi]` (module docs).
///
/// ```
/// use penumbra::arrangement::ParamCurve;
/// use penumbra::kernel::Point2;
/// use penumbra::num::{Poly, RationalBackend, Surd, Q};
/// let q = |v| Q::from_i64_exact(v);
/// // the upper half of the unit circle: ((1 - t²) : 2t : (1 + t²)), t in [-1, 1]
/// let arc = ParamCurve::new(
///     [
///         Poly::new(vec![q(1), q(0), q(-1)]),
///         Poly::new(vec![q(0), q(2)]),
///         Poly::new(vec![q(1), q(0), q(1)]),
///     ],
///     Surd::rational(q(-1)),
///     Surd::rational(q(1)),
/// )
/// .unwrap();
/// assert!(arc.is_conic());
/// let seg = ParamCurve::segment(&Point2::from_i64(0, 0), &Point2::from_i64(1, 1)).unwrap();
/// assert!(!seg.is_conic());
/// ```
///
/// The curve is immutable and shared: a clone is a reference count (arrangements rebuilt
/// after a light's insertion take their old curves so).
#[derive(Clone)]
pub struct ParamCurve(pub(super) Arc<CurveData>);

impl fmt::Debug for ParamCurve {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

/// What a [`ParamCurve`] holds.
#[derive(Debug)]
pub(super) struct CurveData {
    pub(super) h: [Poly<Q>; 3],
    pub(super) lo: Surd<Q>,
    pub(super) hi: Surd<Q>,
    pub(super) lo_a: Algebraic<Q>,
    pub(super) hi_a: Algebraic<Q>,
    /// Linear forms: the implicit line (`[n]`) or the conic's `[l1, l2, l3]`.
    pub(super) forms: Vec<[Q; 3]>,
    /// The inverse `t = (inv[0]·p) / (inv[1]·p)`.
    pub(super) inv: [[Q; 3]; 2],
    /// [`ParamCurve::bbox`], computed once.
    pub(super) bbox: Option<[f64; 4]>,
}

pub(super) fn dot(a: &[Q; 3], b: &[Q; 3]) -> Q {
    a[0].clone() * b[0].clone() + a[1].clone() * b[1].clone() + a[2].clone() * b[2].clone()
}

fn cross(a: &[Q; 3], b: &[Q; 3]) -> [Q; 3] {
    [
        a[1].clone() * b[2].clone() - a[2].clone() * b[1].clone(),
        a[2].clone() * b[0].clone() - a[0].clone() * b[2].clone(),
        a[0].clone() * b[1].clone() - a[1].clone() * b[0].clone(),
    ]
}

/// The rows `r` of the inverse of the matrix with rows `m`: `r[k] · m[i] = δ_ki`
/// (the columns of `m⁻¹`, read as rows); `None` when singular.
fn dual_basis(m: &[[Q; 3]; 3]) -> Option<[[Q; 3]; 3]> {
    let det = dot(&m[0], &cross(&m[1], &m[2]));
    if det.is_zero() {
        return None;
    }
    let c = [
        cross(&m[1], &m[2]),
        cross(&m[2], &m[0]),
        cross(&m[0], &m[1]),
    ];
    Some(c.map(|v| v.map(|x| x / det.clone())))
}

impl ParamCurve {
    /// What defines the curve (its map and interval; everything else follows from them).
    pub(super) fn key(&self) -> super::curves::CurveKey<'_> {
        (&self.0.h, &self.0.lo, &self.0.hi)
    }

    /// The curve `t ↦ (h[0](t) : h[1](t) : h[2](t))`, `t ∈ [lo, hi]` (common factors of the
    /// three polynomials are removed first).
    pub fn new(h: [Poly<Q>; 3], lo: Surd<Q>, hi: Surd<Q>) -> Result<ParamCurve, CurveError> {
        if lo.quadratic().is_none() || hi.quadratic().is_none() {
            return Err(CurveError::EndNotQuadratic);
        }
        let g = h[0].gcd(&h[1]).gcd(&h[2]);
        let h = if g.degree().unwrap_or(0) > 0 {
            h.map(|p| p.div_rem(&g).0)
        } else {
            h
        };
        let deg = h.iter().filter_map(|p| p.degree()).max().unwrap_or(0);
        if deg > 2 {
            return Err(CurveError::DegreeTooHigh(deg));
        }
        let coef = |k: usize| -> [Q; 3] {
            [0, 1, 2].map(|i| h[i].coeffs().get(k).cloned().unwrap_or_else(Q::zero))
        };
        let (p0, p1, p2) = (coef(0), coef(1), coef(2));
        let (forms, inv) = match deg {
            0 => return Err(CurveError::Constant),
            1 => {
                let n = cross(&p0, &p1);
                if n.iter().all(|c| c.is_zero()) {
                    return Err(CurveError::Constant);
                }
                let d = dual_basis(&[p0, p1, n.clone()]).expect("independent rows");
                (vec![n], [d[1].clone(), d[0].clone()])
            }
            _ => {
                let d = dual_basis(&[p0, p1, p2]).ok_or(CurveError::Folded)?;
                let [l2, l1, l3] = d;
                (vec![l1.clone(), l2.clone(), l3], [l1, l2])
            }
        };
        let lo_a = Algebraic::from_surd(&lo);
        let hi_a = Algebraic::from_surd(&hi);
        if lo_a.cmp(&hi_a) != Ordering::Less {
            return Err(CurveError::EmptyInterval);
        }
        if h[2].is_zero() || !Algebraic::real_roots_in(&h[2], &lo_a, &hi_a).is_empty() {
            return Err(CurveError::ThroughInfinity);
        }
        let bbox = interval_box(&h, &lo_a, &hi_a);
        Ok(ParamCurve(Arc::new(CurveData {
            h,
            lo,
            hi,
            lo_a,
            hi_a,
            forms,
            inv,
            bbox,
        })))
    }

    /// The image of the curve under the projective map of the plane with homogeneous matrix
    /// `m` (`(x : y : w) ↦ m·(x, y, w)`), over the same interval; an error if the image
    /// passes through infinity.
    ///
    /// ```
    /// use penumbra::arrangement::ParamCurve;
    /// use penumbra::kernel::Point2;
    /// use penumbra::num::{Q, RationalBackend};
    /// let q = |v: i64| Q::from_i64_exact(v);
    /// let p = |x: i64, y: i64| Point2::new([q(x), q(y)]);
    /// let s = ParamCurve::segment(&p(0, 0), &p(2, 0)).unwrap();
    /// // (x, y) ↦ (x, y) / (x + 1)
    /// let m = [[q(1), q(0), q(0)], [q(0), q(1), q(0)], [q(1), q(0), q(1)]];
    /// let t = s.transformed(&m).unwrap();
    /// assert_eq!(t.point_at(&q(1)), Some([Q::from_ratio(2, 3), q(0)]));
    /// ```
    pub fn transformed(&self, m: &[[Q; 3]; 3]) -> Result<ParamCurve, CurveError> {
        let h = [0, 1, 2]
            .map(|i| (0..3).fold(Poly::zero(), |acc, j| acc.add(&self.0.h[j].scale(&m[i][j]))));
        ParamCurve::new(h, self.0.lo.clone(), self.0.hi.clone())
    }

    /// The segment from `a` to `b` (`t ∈ [0, 1]`).
    pub fn segment(a: &Point2<Q>, b: &Point2<Q>) -> Result<ParamCurve, CurveError> {
        let (h, lo, hi) = ParamCurve::segment_map(a, b);
        ParamCurve::new(h, lo, hi)
    }

    /// The map and interval [`ParamCurve::segment`] builds its curve from (its
    /// [`ParamCurve::key`] when `a != b`).
    pub(super) fn segment_map(a: &Point2<Q>, b: &Point2<Q>) -> ([Poly<Q>; 3], Surd<Q>, Surd<Q>) {
        let (a, b) = (a.coords(), b.coords());
        let lin = |i: usize| Poly::new(vec![a[i].clone(), b[i].clone() - a[i].clone()]);
        (
            [lin(0), lin(1), Poly::constant(Q::one())],
            Surd::rational(Q::zero()),
            Surd::rational(Q::one()),
        )
    }

    /// Whether it is a conic arc (degree 2), not a segment.
    pub fn is_conic(&self) -> bool {
        self.0.forms.len() == 3
    }

    /// The homogeneous coordinate polynomials `X, Y, W` (common factors removed).
    pub fn coords(&self) -> &[Poly<Q>; 3] {
        &self.0.h
    }

    /// The parameter interval's ends.
    pub fn interval(&self) -> [&Surd<Q>; 2] {
        [&self.0.lo, &self.0.hi]
    }

    /// The support's implicit equation `r x² + s y² + t xy + u x + v y + w = 0` as
    /// `[r, s, t, u, v, w]` (CGAL's conic order; `r = s = t = 0` for a segment).
    pub fn implicit(&self) -> [Q; 6] {
        if self.0.forms.len() == 1 {
            let n = &self.0.forms[0];
            return [
                Q::zero(),
                Q::zero(),
                Q::zero(),
                n[0].clone(),
                n[1].clone(),
                n[2].clone(),
            ];
        }
        let [a, b, c] = [&self.0.forms[0], &self.0.forms[1], &self.0.forms[2]];
        // (a·p)² − (b·p)(c·p) with p = (x, y, 1)
        let sq = |i: usize, j: usize| {
            let two = if i == j {
                Q::one()
            } else {
                Q::from_i64_exact(2)
            };
            two * a[i].clone() * a[j].clone()
                - if i == j {
                    b[i].clone() * c[i].clone()
                } else {
                    b[i].clone() * c[j].clone() + b[j].clone() * c[i].clone()
                }
        };
        [sq(0, 0), sq(1, 1), sq(0, 1), sq(0, 2), sq(1, 2), sq(2, 2)]
    }

    /// Which way the curve turns going from its `lo` end to its `hi` end: `Positive`
    /// counterclockwise (to the left), `Negative` clockwise, `Zero` for a segment. A conic arc
    /// turns one way throughout: the affine curvature's numerator `det(P, P', P'') / W³` is
    /// `2 det(P₀, P₁, P₂) / W³` for `P = P₀ + P₁t + P₂t²`.
    pub fn orientation(&self) -> Sign {
        if self.0.forms.len() == 1 {
            return Sign::Zero;
        }
        let coef = |k: usize| -> [Q; 3] {
            [0, 1, 2].map(|i| self.0.h[i].coeffs().get(k).cloned().unwrap_or_else(Q::zero))
        };
        let det = dot(&coef(0), &cross(&coef(1), &coef(2)));
        let w = Algebraic::from_surd(&self.0.lo).sign_of(&self.0.h[2]);
        det.exact_sign().times(w)
    }

    /// The two ends `[x, y]` (at `lo`, at `hi`), exactly in the fields of the parameters.
    pub fn ends(&self) -> [[Surd<Q>; 2]; 2] {
        [&self.0.lo, &self.0.hi].map(|t| {
            let p = self.at_surd(t);
            let w = p[2].inv().expect("W has no root on the interval");
            [p[0].clone() * w.clone(), p[1].clone() * w]
        })
    }

    /// The parameters strictly inside the interval where a conic arc has a vertical tangent
    /// (`dx/dt = (X'W − XW')/W² = 0`), increasing; none for a segment.
    pub fn vertical_tangents(&self) -> Vec<Algebraic<Q>> {
        if !self.is_conic() {
            return Vec::new();
        }
        let [x, _, w] = &self.0.h;
        let d = x.derivative().mul(w).sub(&x.mul(&w.derivative()));
        if d.is_zero() {
            return Vec::new();
        }
        Algebraic::real_roots_in(&d, &self.0.lo_a, &self.0.hi_a)
            .into_iter()
            .filter(|t| *t != self.0.lo_a && *t != self.0.hi_a)
            .collect()
    }

    /// Whether the parameter `u` lies in the closed interval `[lo, hi]`.
    pub(super) fn covers(&self, u: &Algebraic<Q>) -> bool {
        *u >= self.0.lo_a && *u <= self.0.hi_a
    }

    /// Whether the homogeneous rational point `p` lies on the support (its implicit equation).
    pub(super) fn on_support(&self, p: &[Q; 3]) -> bool {
        let f = |i: usize| dot(&self.0.forms[i], p);
        if self.0.forms.len() == 1 {
            f(0).is_zero()
        } else {
            (f(0) * f(0) - f(1) * f(2)).is_zero()
        }
    }

    /// A box `[x_lo, x_hi, y_lo, y_hi]` of doubles holding the whole curve (interval Horner
    /// in outward-rounded doubles over four pieces of an interval holding `[lo, hi]`), or
    /// `None` when `W` may vanish on a piece. A filter only: disjoint boxes mean no common
    /// point.
    pub(super) fn bbox(&self) -> Option<[f64; 4]> {
        self.0.bbox
    }

    /// `ℓ · P(t)` as a polynomial in `t`.
    pub(super) fn form_along(&self, l: &[Q; 3]) -> Poly<Q> {
        self.0.h[0]
            .scale(&l[0])
            .add(&self.0.h[1].scale(&l[1]))
            .add(&self.0.h[2].scale(&l[2]))
    }

    /// `I_o(P_self(t))`: zero exactly where this curve's support meets `o`'s.
    pub(super) fn implicit_of(&self, o: &ParamCurve) -> Poly<Q> {
        if o.0.forms.len() == 1 {
            self.form_along(&o.0.forms[0])
        } else {
            let a = self.form_along(&o.0.forms[0]);
            let b = self.form_along(&o.0.forms[1]);
            let c = self.form_along(&o.0.forms[2]);
            a.mul(&a).sub(&b.mul(&c))
        }
    }

    /// The point at a rational parameter, homogeneous.
    pub(super) fn at(&self, t: &Q) -> [Q; 3] {
        [0, 1, 2].map(|i| self.0.h[i].eval(t))
    }

    /// The point at a rational parameter (`None` where `W = 0`).
    pub fn point_at(&self, t: &Q) -> Option<[Q; 2]> {
        let p = self.at(t);
        if p[2].is_zero() {
            return None;
        }
        Some([p[0].clone() / p[2].clone(), p[1].clone() / p[2].clone()])
    }

    /// The parameter of a point of the support with surd coordinates (`None`: the point the
    /// parametrization reaches only at `t = ∞`).
    pub(super) fn param_of(&self, p: &[Surd<Q>; 3]) -> Option<Surd<Q>> {
        let lift = |l: &[Q; 3]| -> Surd<Q> {
            (0..3)
                .map(|i| Surd::rational(l[i].clone()) * p[i].clone())
                .fold(Surd::rational(Q::zero()), |a, b| a + b)
        };
        let (n, d) = (lift(&self.0.inv[0]), lift(&self.0.inv[1]));
        d.inv().map(|di| n * di)
    }

    /// The point at a surd parameter, homogeneous, in that surd's field.
    pub(super) fn at_surd(&self, t: &Surd<Q>) -> [Surd<Q>; 3] {
        [0, 1, 2].map(|i| eval_surd(&self.0.h[i], t))
    }

    /// Whether `u(α) = N(α)/D(α)` (with `D(α)` of sign `sd`, nonzero) is `>= s` (`upper`
    /// false) or `<= s` (`upper` true).
    pub(super) fn ratio_vs_surd(
        alpha: &Algebraic<Q>,
        n: &Poly<Q>,
        d: &Poly<Q>,
        sd: Sign,
        s: &Surd<Q>,
        upper: bool,
    ) -> bool {
        // sign of N − s·D = (N − a D) + (−b D)√d; the ends of a curve lie in one quadratic
        // field (checked by `new`), so `s` has flat parts
        let Some((a, b, dd)) = s.quadratic() else {
            return false;
        };
        let u = n.sub(&d.scale(a));
        let v = d.scale(&-b.clone());
        let sg = alpha.sign_of_surd(&u, &v, dd).times(sd);
        if upper {
            sg != Sign::Positive
        } else {
            sg != Sign::Negative
        }
    }
}

/// `p(t)` at a surd `t`, in `t`'s field (Horner).
pub(super) fn eval_surd(p: &Poly<Q>, t: &Surd<Q>) -> Surd<Q> {
    p.coeffs()
        .iter()
        .rev()
        .fold(Surd::rational(Q::zero()), |acc, c| {
            acc * t.clone() + Surd::rational(c.clone())
        })
}

/// [`ParamCurve::bbox`] of the curve `h` on `[lo, hi]`.
fn interval_box(h: &[Poly<Q>; 3], lo: &Algebraic<Q>, hi: &Algebraic<Q>) -> Option<[f64; 4]> {
    let (a, _) = lo.bounds();
    let (_, b) = hi.bounds();
    let (a, b) = (a.enclose().0, b.enclose().1);
    let mut out = [
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ];
    let step = (b - a) / 4.0;
    for k in 0..4 {
        // the pieces' ends need not be exact: their union covers [a, b], which holds [lo, hi]
        let s0 = if k == 0 { a } else { a + step * k as f64 };
        let s1 = if k == 3 { b } else { a + step * (k + 1) as f64 };
        if s0.partial_cmp(&s1) != Some(Ordering::Less) && s0 != s1 {
            return None; // NaN or out of order
        }
        let t = Interval::new(s0, s1);
        let w = h[2].enclose_on(t);
        if w.lo().partial_cmp(&0.0) != Some(Ordering::Greater)
            && w.hi().partial_cmp(&0.0) != Some(Ordering::Less)
        {
            return None; // W may vanish (or NaN)
        }
        for i in 0..2 {
            let x = h[i].enclose_on(t);
            let q = [
                x.lo() / w.lo(),
                x.lo() / w.hi(),
                x.hi() / w.lo(),
                x.hi() / w.hi(),
            ];
            if q.iter().any(|v| v.is_nan()) {
                return None;
            }
            // each quotient rounded to nearest: one ulp outward holds the exact one
            let l = q.iter().copied().fold(f64::INFINITY, f64::min).next_down();
            let u = q
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max)
                .next_up();
            out[2 * i] = out[2 * i].min(l);
            out[2 * i + 1] = out[2 * i + 1].max(u);
        }
    }
    Some(out)
}

/// An enclosure `[lo, hi]` of `n(t) / d(t)` for all `t ∈ [a, b]` (interval Horner), or `None`
/// when `d`'s enclosure there may contain 0.
pub(super) fn ratio_box(n: &Poly<Q>, d: &Poly<Q>, a: &Q, b: &Q) -> Option<[Q; 2]> {
    let w = d.enclose(a, b);
    let s = w.0.exact_sign();
    if s == Sign::Zero || s != w.1.exact_sign() {
        return None;
    }
    let x = n.enclose(a, b);
    let q = [
        x.0.clone() / w.0.clone(),
        x.0 / w.1.clone(),
        x.1.clone() / w.0,
        x.1 / w.1,
    ];
    let lo = q.iter().min().cloned().expect("four");
    let hi = q.iter().max().cloned().expect("four");
    Some([lo, hi])
}
