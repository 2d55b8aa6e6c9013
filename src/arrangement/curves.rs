//! Exact arrangements of parametrized curves: segments and conic arcs whose ends may be
//! irrational, counted exactly (vertices, edges, faces, overlap multiplicity, vertex degrees).
//!
//! A curve is the image of a parameter interval `[lo, hi]` (ends in `Q(√D)`) under a rational
//! map `t ↦ (X(t) : Y(t) : W(t))` with rational polynomial coordinates of degree ≤ 2, common
//! factors removed: degree 1 is a segment of a line, degree 2 an arc of a nondegenerate conic
//! (the map is then birational onto the conic). `W` has no root on `[lo, hi]`. Shadow edges
//! under a linear light are such curves in the light's own parameter: a real vertex's trace
//! has degree 1, an apparent vertex's trace on a swath conic degree 2.
//!
//! Everything is decided in the curves' parameters, never in coordinates:
//!
//! * each curve has an implicit equation `I(p) = 0` (a line `n · p`, or a conic
//!   `(l₁·p)² − (l₂·p)(l₃·p)`) and an inverse `t = (l₁·p) / (l₂·p)` on its support;
//! * curve `i` meets curve `j` where `I_j(P_i(t)) = 0`, a polynomial of degree ≤ 4 in `t`
//!   whose real roots in `[loᵢ, hiᵢ]` are isolated exactly ([`Algebraic`]); a root `α` is a
//!   vertex when `u = (l₁ⱼ·P_i(α)) / (l₂ⱼ·P_i(α))` lies in `[loⱼ, hiⱼ]` (signs of polynomials
//!   in `Q(√D)` at `α`), and `u` is identified among the roots of `I_i(P_j(u))` by refining `α`;
//! * `I_j(P_i(t)) ≡ 0` means one support: the curves overlap where their intervals do, and
//!   each one's ends are mapped into the other's parameter exactly;
//! * the points of one curve are sorted by parameter; equal parameters are one vertex.
//!
//! Faces are counted by Euler's formula for planar graphs, `F = E − V + 1 + C` (`C` connected
//! components; the unbounded face counted), so no angular order around vertices is needed.
//! Face boundaries and point location are not built here (the rational segment arrangement,
//! [`super::Arrangement`], has them).

use crate::kernel::Point2;
use crate::num::{Algebraic, ExactRing, Poly, RationalBackend, Ring, Sign, Surd, Q};
use std::cmp::Ordering;
use std::collections::HashMap;
use std::fmt;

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
}

impl fmt::Display for CurveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CurveError::Constant => write!(f, "the curve's map is constant"),
            CurveError::DegreeTooHigh(d) => write!(f, "the curve's map has degree {d} > 2"),
            CurveError::Folded => write!(f, "a degree-2 map onto a line"),
            CurveError::ThroughInfinity => write!(f, "the curve runs through infinity"),
            CurveError::EmptyInterval => write!(f, "the parameter interval is empty"),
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
#[derive(Clone, Debug)]
pub struct ParamCurve {
    h: [Poly<Q>; 3],
    lo: Surd<Q>,
    hi: Surd<Q>,
    lo_a: Algebraic<Q>,
    hi_a: Algebraic<Q>,
    /// Linear forms: the implicit line (`[n]`) or the conic's `[l1, l2, l3]`.
    forms: Vec<[Q; 3]>,
    /// The inverse `t = (inv[0]·p) / (inv[1]·p)`.
    inv: [[Q; 3]; 2],
}

fn dot(a: &[Q; 3], b: &[Q; 3]) -> Q {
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
    /// The curve `t ↦ (h[0](t) : h[1](t) : h[2](t))`, `t ∈ [lo, hi]` (common factors of the
    /// three polynomials are removed first).
    pub fn new(h: [Poly<Q>; 3], lo: Surd<Q>, hi: Surd<Q>) -> Result<ParamCurve, CurveError> {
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
        Ok(ParamCurve {
            h,
            lo,
            hi,
            lo_a,
            hi_a,
            forms,
            inv,
        })
    }

    /// The segment from `a` to `b` (`t ∈ [0, 1]`).
    pub fn segment(a: &Point2<Q>, b: &Point2<Q>) -> Result<ParamCurve, CurveError> {
        let (a, b) = (a.coords(), b.coords());
        let lin = |i: usize| Poly::new(vec![a[i].clone(), b[i].clone() - a[i].clone()]);
        ParamCurve::new(
            [lin(0), lin(1), Poly::constant(Q::one())],
            Surd::rational(Q::zero()),
            Surd::rational(Q::one()),
        )
    }

    /// Whether it is a conic arc (degree 2), not a segment.
    pub fn is_conic(&self) -> bool {
        self.forms.len() == 3
    }

    /// The homogeneous coordinate polynomials `X, Y, W` (common factors removed).
    pub fn coords(&self) -> &[Poly<Q>; 3] {
        &self.h
    }

    /// The parameter interval's ends.
    pub fn interval(&self) -> [&Surd<Q>; 2] {
        [&self.lo, &self.hi]
    }

    /// The support's implicit equation `r x² + s y² + t xy + u x + v y + w = 0` as
    /// `[r, s, t, u, v, w]` (CGAL's conic order; `r = s = t = 0` for a segment).
    pub fn implicit(&self) -> [Q; 6] {
        if self.forms.len() == 1 {
            let n = &self.forms[0];
            return [
                Q::zero(),
                Q::zero(),
                Q::zero(),
                n[0].clone(),
                n[1].clone(),
                n[2].clone(),
            ];
        }
        let [a, b, c] = [&self.forms[0], &self.forms[1], &self.forms[2]];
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
        if self.forms.len() == 1 {
            return Sign::Zero;
        }
        let coef = |k: usize| -> [Q; 3] {
            [0, 1, 2].map(|i| self.h[i].coeffs().get(k).cloned().unwrap_or_else(Q::zero))
        };
        let det = dot(&coef(0), &cross(&coef(1), &coef(2)));
        let w = Algebraic::from_surd(&self.lo).sign_of(&self.h[2]);
        det.exact_sign().times(w)
    }

    /// The two ends `[x, y]` (at `lo`, at `hi`), exactly in the fields of the parameters.
    pub fn ends(&self) -> [[Surd<Q>; 2]; 2] {
        [&self.lo, &self.hi].map(|t| {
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
        let [x, _, w] = &self.h;
        let d = x.derivative().mul(w).sub(&x.mul(&w.derivative()));
        if d.is_zero() {
            return Vec::new();
        }
        Algebraic::real_roots_in(&d, &self.lo_a, &self.hi_a)
            .into_iter()
            .filter(|t| *t != self.lo_a && *t != self.hi_a)
            .collect()
    }

    /// A box `[x_lo, x_hi, y_lo, y_hi]` of doubles holding the whole curve (interval Horner
    /// over four pieces of an interval holding `[lo, hi]`, outward), or `None` when `W` may
    /// vanish on a piece. A filter only: disjoint boxes mean no common point.
    fn bbox(&self) -> Option<[f64; 4]> {
        let (a, _) = self.lo_a.bounds();
        let (_, b) = self.hi_a.bounds();
        let mut out = [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        let step = (b - a.clone()) / Q::from_i64_exact(4);
        for k in 0..4 {
            let s0 = a.clone() + step.clone() * Q::from_i64_exact(k);
            let s1 = s0.clone() + step.clone();
            let w = self.h[2].enclose(&s0, &s1);
            let (sl, sh) = (w.0.exact_sign(), w.1.exact_sign());
            if sl == Sign::Zero || sl != sh {
                return None;
            }
            for (i, p) in self.h[..2].iter().enumerate() {
                let [l, h] = quotient_box(&p.enclose(&s0, &s1), &w);
                out[2 * i] = out[2 * i].min(l.enclose().0);
                out[2 * i + 1] = out[2 * i + 1].max(h.enclose().1);
            }
        }
        Some(out)
    }

    /// `ℓ · P(t)` as a polynomial in `t`.
    fn form_along(&self, l: &[Q; 3]) -> Poly<Q> {
        self.h[0]
            .scale(&l[0])
            .add(&self.h[1].scale(&l[1]))
            .add(&self.h[2].scale(&l[2]))
    }

    /// `I_o(P_self(t))`: zero exactly where this curve's support meets `o`'s.
    fn implicit_of(&self, o: &ParamCurve) -> Poly<Q> {
        if o.forms.len() == 1 {
            self.form_along(&o.forms[0])
        } else {
            let a = self.form_along(&o.forms[0]);
            let b = self.form_along(&o.forms[1]);
            let c = self.form_along(&o.forms[2]);
            a.mul(&a).sub(&b.mul(&c))
        }
    }

    /// The point at a rational parameter, homogeneous.
    fn at(&self, t: &Q) -> [Q; 3] {
        [0, 1, 2].map(|i| self.h[i].eval(t))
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
    fn param_of(&self, p: &[Surd<Q>; 3]) -> Option<Surd<Q>> {
        let lift = |l: &[Q; 3]| -> Surd<Q> {
            (0..3)
                .map(|i| Surd::rational(l[i].clone()) * p[i].clone())
                .fold(Surd::rational(Q::zero()), |a, b| a + b)
        };
        let (n, d) = (lift(&self.inv[0]), lift(&self.inv[1]));
        d.inv().map(|di| n * di)
    }

    /// The point at a surd parameter, homogeneous, in that surd's field.
    fn at_surd(&self, t: &Surd<Q>) -> [Surd<Q>; 3] {
        [0, 1, 2].map(|i| {
            self.h[i]
                .coeffs()
                .iter()
                .rev()
                .fold(Surd::rational(Q::zero()), |acc, c| {
                    acc * t.clone() + Surd::rational(c.clone())
                })
        })
    }

    /// Whether `u(α) = N(α)/D(α)` (with `D(α)` of sign `sd`, nonzero) is `>= s` (`upper`
    /// false) or `<= s` (`upper` true).
    fn ratio_vs_surd(
        alpha: &Algebraic<Q>,
        n: &Poly<Q>,
        d: &Poly<Q>,
        sd: Sign,
        s: &Surd<Q>,
        upper: bool,
    ) -> bool {
        // sign of N − s·D = (N − a D) + (−b D)√d
        let u = n.sub(&d.scale(s.a()));
        let v = d.scale(&-s.b().clone());
        let sg = alpha.sign_of_surd(&u, &v, s.d()).times(sd);
        if upper {
            sg != Sign::Positive
        } else {
            sg != Sign::Negative
        }
    }
}

/// Options of [`CurveArrangement::build_with`].
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CurveOptions {
    /// Split conic arcs at their vertical tangents into x-monotone pieces, each split point a
    /// vertex (CGAL's `Arrangement_2` semantics: its vertices include them). Each split adds
    /// one vertex and one edge; the faces do not change.
    pub x_monotone: bool,
}

/// Where a vertex of a [`CurveArrangement`] is given.
#[derive(Clone, Debug)]
pub enum VertexSite {
    /// On this curve at this parameter (one of the curves through it).
    OnCurve {
        /// The curve.
        curve: usize,
        /// Its parameter there.
        param: Algebraic<Q>,
    },
    /// An input point on no curve (an isolated vertex).
    Isolated([Q; 2]),
}

/// A vertex of a [`CurveArrangement`].
#[derive(Clone, Debug)]
pub struct CurveVertex {
    /// Where it is.
    pub site: VertexSite,
    /// Number of arrangement edges at it.
    pub degree: usize,
}

/// An edge of a [`CurveArrangement`].
#[derive(Clone, Debug)]
pub struct CurveEdge {
    /// Its end vertices (indices into [`CurveArrangement::vertices`]).
    pub ends: [usize; 2],
    /// The input curves covering it (its multiplicity is their number), increasing.
    pub curves: Vec<usize>,
}

/// The exact arrangement of a set of [`ParamCurve`]s, counted (module docs).
#[derive(Clone, Debug)]
pub struct CurveArrangement {
    /// The vertices.
    pub vertices: Vec<CurveVertex>,
    /// The edges.
    pub edges: Vec<CurveEdge>,
    /// Connected components of the curves' union.
    pub components: usize,
    curves: Vec<ParamCurve>,
}

struct Dsu(Vec<usize>);

impl Dsu {
    fn add(&mut self) -> usize {
        self.0.push(self.0.len());
        self.0.len() - 1
    }
    fn find(&mut self, x: usize) -> usize {
        let mut r = x;
        while self.0[r] != r {
            r = self.0[r];
        }
        let mut y = x;
        while self.0[y] != r {
            let n = self.0[y];
            self.0[y] = r;
            y = n;
        }
        r
    }
    fn union(&mut self, a: usize, b: usize) {
        let (a, b) = (self.find(a), self.find(b));
        if a != b {
            self.0[a.max(b)] = a.min(b);
        }
    }
}

/// One point on one curve: its parameter and its node.
type Event = (Algebraic<Q>, usize);

impl CurveArrangement {
    /// Builds the arrangement of `curves` (curve `i` of the input is curve `i` here) and the
    /// points `isolated` (each a vertex: isolated, or splitting the curves through it).
    pub fn build(curves: &[ParamCurve], isolated: &[Point2<Q>]) -> CurveArrangement {
        CurveArrangement::build_with(curves, isolated, &CurveOptions::default())
    }

    /// [`CurveArrangement::build`] with options.
    pub fn build_with(
        curves: &[ParamCurve],
        isolated: &[Point2<Q>],
        options: &CurveOptions,
    ) -> CurveArrangement {
        let n = curves.len();
        let mut nodes = Dsu(Vec::new());
        let mut support = Dsu((0..n).collect());
        let mut ends = Vec::with_capacity(n);
        let mut events: Vec<Vec<Event>> = Vec::with_capacity(n);
        for c in curves {
            let (a, b) = (nodes.add(), nodes.add());
            ends.push([a, b]);
            events.push(vec![(c.lo_a.clone(), a), (c.hi_a.clone(), b)]);
        }
        if options.x_monotone {
            for (k, c) in curves.iter().enumerate() {
                for t in c.vertical_tangents() {
                    let v = nodes.add();
                    events[k].push((t, v));
                }
            }
        }
        let boxes: Vec<Option<[f64; 4]>> = curves.iter().map(ParamCurve::bbox).collect();
        let apart = |a: &Option<[f64; 4]>, b: &Option<[f64; 4]>| match (a, b) {
            (Some(a), Some(b)) => a[1] < b[0] || b[1] < a[0] || a[3] < b[2] || b[3] < a[2],
            _ => false,
        };
        for i in 0..n {
            for j in i + 1..n {
                if apart(&boxes[i], &boxes[j]) {
                    continue;
                }
                let (ci, cj) = (&curves[i], &curves[j]);
                let f = ci.implicit_of(cj);
                if f.is_zero() {
                    support.union(i, j);
                    overlap_ends(curves, i, j, &ends, &mut events);
                    overlap_ends(curves, j, i, &ends, &mut events);
                    continue;
                }
                let ri = Algebraic::real_roots_in(&f, &ci.lo_a, &ci.hi_a);
                if ri.is_empty() {
                    continue;
                }
                let rj = Algebraic::real_roots_in(&cj.implicit_of(ci), &cj.lo_a, &cj.hi_a);
                if rj.is_empty() {
                    continue;
                }
                let num = ci.form_along(&cj.inv[0]);
                let den = ci.form_along(&cj.inv[1]);
                for alpha in ri {
                    let sd = alpha.sign_of(&den);
                    if sd == Sign::Zero {
                        continue;
                    }
                    if !ParamCurve::ratio_vs_surd(&alpha, &num, &den, sd, &cj.lo, false)
                        || !ParamCurve::ratio_vs_surd(&alpha, &num, &den, sd, &cj.hi, true)
                    {
                        continue;
                    }
                    let beta = match_root(&alpha, &num, &den, &rj);
                    let v = nodes.add();
                    events[i].push((alpha, v));
                    events[j].push((beta, v));
                }
            }
        }
        // input points: on the curves through them, or isolated
        let mut point_nodes = Vec::with_capacity(isolated.len());
        for p in isolated {
            let node = nodes.add();
            point_nodes.push(node);
            let c = p.coords();
            let hp = [c[0].clone(), c[1].clone(), Q::one()];
            for (k, cv) in curves.iter().enumerate() {
                let on = if cv.forms.len() == 1 {
                    dot(&cv.forms[0], &hp).is_zero()
                } else {
                    let f = |i: usize| dot(&cv.forms[i], &hp);
                    (f(0) * f(0) - f(1) * f(2)).is_zero()
                };
                if !on {
                    continue;
                }
                let Some(u) = cv.param_of(&hp.clone().map(Surd::rational)) else {
                    continue;
                };
                let ua = Algebraic::from_surd(&u);
                if ua.cmp(&cv.lo_a) != Ordering::Less && ua.cmp(&cv.hi_a) != Ordering::Greater {
                    events[k].push((ua, node));
                }
            }
        }
        // sort each curve's points; equal parameters are one vertex
        let mut pieces: Vec<(usize, usize, usize, usize)> = Vec::new(); // (curve, k, a, b)
        let mut sorted: Vec<Vec<Event>> = Vec::with_capacity(n);
        for evs in events {
            let mut evs = evs;
            evs.sort_by(|a, b| a.0.cmp(&b.0));
            let mut merged: Vec<Event> = Vec::new();
            for (p, v) in evs {
                if let Some(last) = merged.last() {
                    if last.0.cmp(&p) == Ordering::Equal {
                        nodes.union(last.1, v);
                        continue;
                    }
                }
                merged.push((p, v));
            }
            sorted.push(merged);
        }
        for (c, evs) in sorted.iter().enumerate() {
            for k in 0..evs.len().saturating_sub(1) {
                let (a, b) = (nodes.find(evs[k].1), nodes.find(evs[k + 1].1));
                pieces.push((c, k, a, b));
            }
        }
        // vertices
        let mut vid: HashMap<usize, usize> = HashMap::new();
        let mut vertices: Vec<CurveVertex> = Vec::new();
        for (c, evs) in sorted.iter().enumerate() {
            for (p, v) in evs {
                let r = nodes.find(*v);
                vid.entry(r).or_insert_with(|| {
                    vertices.push(CurveVertex {
                        site: VertexSite::OnCurve {
                            curve: c,
                            param: p.clone(),
                        },
                        degree: 0,
                    });
                    vertices.len() - 1
                });
            }
        }
        // isolated points (equal ones are one vertex)
        let mut seen: HashMap<[Q; 2], usize> = HashMap::new();
        for (p, &node) in isolated.iter().zip(&point_nodes) {
            let r = nodes.find(node);
            if vid.contains_key(&r) {
                continue;
            }
            let c = p.coords().clone();
            if let Some(&v) = seen.get(&c) {
                vid.insert(r, v);
                continue;
            }
            vertices.push(CurveVertex {
                site: VertexSite::Isolated(c.clone()),
                degree: 0,
            });
            seen.insert(c, vertices.len() - 1);
            vid.insert(r, vertices.len() - 1);
        }
        // edges: pieces with the same support and ends are one edge (for conics, when the
        // one's midpoint lies on the other)
        let mut edges: Vec<CurveEdge> = Vec::new();
        let mut first_piece: Vec<(usize, usize)> = Vec::new();
        let mut by_key: HashMap<(usize, usize, usize), Vec<usize>> = HashMap::new();
        for (c, k, a, b) in pieces {
            let (va, vb) = (vid[&a], vid[&b]);
            let key = (support.find(c), va.min(vb), va.max(vb));
            let cands = by_key.entry(key).or_default();
            let same = cands.iter().copied().find(|&e| {
                !curves[c].is_conic() || {
                    let (c2, k2) = first_piece[e];
                    same_arc(&curves[c], &sorted[c], k, &curves[c2], &sorted[c2], k2)
                }
            });
            match same {
                Some(e) => edges[e].curves.push(c),
                None => {
                    cands.push(edges.len());
                    edges.push(CurveEdge {
                        ends: [va, vb],
                        curves: vec![c],
                    });
                    first_piece.push((c, k));
                }
            }
        }
        for e in &mut edges {
            e.curves.sort_unstable();
            e.curves.dedup();
        }
        let mut comp = Dsu((0..vertices.len()).collect());
        for e in &edges {
            vertices[e.ends[0]].degree += 1;
            vertices[e.ends[1]].degree += 1;
            comp.union(e.ends[0], e.ends[1]);
        }
        let components = (0..vertices.len()).filter(|&v| comp.find(v) == v).count();
        CurveArrangement {
            vertices,
            edges,
            components,
            curves: curves.to_vec(),
        }
    }

    /// Number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.vertices.len()
    }

    /// Number of edges.
    pub fn num_edges(&self) -> usize {
        self.edges.len()
    }

    /// Number of faces, the unbounded one counted: `E − V + 1 + C`.
    pub fn num_faces(&self) -> usize {
        self.edges.len() + 1 + self.components - self.vertices.len()
    }

    /// The largest number of input curves covering one edge (0 without edges).
    pub fn max_multiplicity(&self) -> usize {
        self.edges.iter().map(|e| e.curves.len()).max().unwrap_or(0)
    }

    /// A rational box `[[x_lo, x_hi], [y_lo, y_hi]]` holding vertex `v`, of width at most
    /// `2^-bits` (relative to the coordinates' size when they exceed 1).
    pub fn vertex_box(&self, v: usize, bits: u32) -> [[Q; 2]; 2] {
        let (c, mut t) = match &self.vertices[v].site {
            VertexSite::OnCurve { curve, param } => (&self.curves[*curve], param.clone()),
            VertexSite::Isolated(p) => return p.clone().map(|x| [x.clone(), x]),
        };
        let tol = (0..bits).fold(Q::one(), |a, _| a / Q::from_i64_exact(2));
        loop {
            let (lo, hi) = t.bounds();
            let enc: Vec<(Q, Q)> = c.h.iter().map(|p| p.enclose(&lo, &hi)).collect();
            let (wl, wh) = enc[2].clone();
            if wl.exact_sign() == wh.exact_sign() && wl.exact_sign() != Sign::Zero {
                let b = [0, 1].map(|i| quotient_box(&enc[i], &enc[2]));
                let ok = b.iter().all(|[l, h]| {
                    let scale = l.abs().max(h.abs()).max(Q::one());
                    h.clone() - l.clone() <= tol.clone() * scale
                });
                if ok || t.as_rational().is_some() {
                    return b;
                }
            }
            t.refine();
        }
    }

    /// Vertex `v` as f64 coordinates (the middle of a 2⁻⁶⁰-wide box).
    pub fn vertex_f64(&self, v: usize) -> [f64; 2] {
        let b = self.vertex_box(v, 60);
        b.map(|[l, h]| RationalBackend::to_f64(&((l + h) / Q::from_i64_exact(2))))
    }
}

/// `x / w` over boxes (`w` of one strict sign).
fn quotient_box(x: &(Q, Q), w: &(Q, Q)) -> [Q; 2] {
    let q = [
        x.0.clone() / w.0.clone(),
        x.0.clone() / w.1.clone(),
        x.1.clone() / w.0.clone(),
        x.1.clone() / w.1.clone(),
    ];
    let lo = q.iter().min().cloned().expect("four");
    let hi = q.iter().max().cloned().expect("four");
    [lo, hi]
}

/// Curve `i`'s ends that lie on curve `j` (one support) become points of `j`.
fn overlap_ends(
    curves: &[ParamCurve],
    i: usize,
    j: usize,
    ends: &[[usize; 2]],
    events: &mut [Vec<Event>],
) {
    let (ci, cj) = (&curves[i], &curves[j]);
    for (k, s) in [&ci.lo, &ci.hi].into_iter().enumerate() {
        let p = ci.at_surd(s);
        let Some(u) = cj.param_of(&p) else { continue };
        let ua = Algebraic::from_surd(&u);
        if ua.cmp(&cj.lo_a) != Ordering::Less && ua.cmp(&cj.hi_a) != Ordering::Greater {
            events[j].push((ua, ends[i][k]));
        }
    }
}

/// The root of `roots` equal to `N(α) / D(α)` (known to be one of them).
fn match_root(
    alpha: &Algebraic<Q>,
    num: &Poly<Q>,
    den: &Poly<Q>,
    roots: &[Algebraic<Q>],
) -> Algebraic<Q> {
    for r in roots {
        if let Some(b) = r.as_rational() {
            if alpha.sign_of(&num.sub(&den.scale(b))) == Sign::Zero {
                return r.clone();
            }
        }
    }
    let mut a = alpha.clone();
    for _ in 0..10_000 {
        let (lo, hi) = a.bounds();
        let (nl, nh) = num.enclose(&lo, &hi);
        let (dl, dh) = den.enclose(&lo, &hi);
        if dl.exact_sign() == dh.exact_sign() && dl.exact_sign() != Sign::Zero {
            let [ul, uh] = quotient_box(&(nl, nh), &(dl, dh));
            for r in roots {
                if let Algebraic::Root { lo, hi, .. } = r {
                    if lo < &ul && &uh < hi {
                        return r.clone();
                    }
                }
            }
        }
        if let Some(t) = a.as_rational() {
            // α became rational: u(α) is rational, compare exactly
            let u = num.eval(t) / den.eval(t);
            let ua = Algebraic::Rational(u);
            if let Some(r) = roots.iter().find(|r| **r == ua) {
                return r.clone();
            }
        }
        a.refine();
    }
    panic!(
        "internal: an intersection's parameter on the other curve was not found among its roots"
    );
}

/// Whether piece `k` of curve `c` (between its sorted points `k` and `k + 1`) is the same
/// arc as piece `k2` of `c2`, on one conic with the same ends: the first's midpoint lies
/// inside the second.
fn same_arc(
    c: &ParamCurve,
    evs: &[Event],
    k: usize,
    c2: &ParamCurve,
    evs2: &[Event],
    k2: usize,
) -> bool {
    let m = evs[k].0.rational_between(&evs[k + 1].0);
    let p = c.at(&m).map(Surd::rational);
    let Some(u) = c2.param_of(&p) else {
        return false;
    };
    let u = Algebraic::from_surd(&u);
    u.cmp(&evs2[k2].0) == Ordering::Greater && u.cmp(&evs2[k2 + 1].0) == Ordering::Less
}
