//! The faces of a [`CurveArrangement`] — segments and conic arcs whose vertices may be
//! irrational — with their boundary cycles, holes and isolated vertices, point location and a
//! rational interior point per face. Every decision is an exact sign; nothing is decided in
//! floating point.
//!
//! * **Rotation at vertices.** The edges leaving a vertex are sorted counterclockwise by their
//!   tangent directions, all written as polynomials in the parameter `α` of the vertex on one
//!   curve through it (another curve's parameter there is the rational function `N(α)/D(α)`
//!   of its inverse map, and `D² > 0` scales its tangent without turning it). Equal tangents
//!   (curves touching) are ordered by which one bends left of the other: the sign of the first
//!   nonzero derivative of `I₁(P₂(u))` at the vertex against the side `∇I₁` points to.
//! * **Cycles.** `next(h)` is the edge leaving `h`'s head just clockwise of `h`'s twin: each
//!   orbit bounds one face, which lies to its left.
//! * **Outer or hole.** The turning number of a cycle is `+1` for the outer boundary of a
//!   bounded face and `−1` for a hole. It is counted exactly, as the signed number of times
//!   the direction of travel passes the direction `+x`: along a conic arc where `dy/dt`
//!   vanishes with `dx/dt > 0` (the tangent turns one way along a conic), and at a vertex from
//!   the signs of the incoming and outgoing directions and of their cross product (at a cusp
//!   between touching curves, the rotation order tells its inside, a counterclockwise
//!   half-turn, from its outside, a clockwise one).
//! * **Holes in faces.** A ray from a point of a hole's edge into the face (its left normal, and
//!   the axis directions on that side) meets first an edge of the same face, or nothing (the
//!   unbounded face); the two cycles are joined. Rays are cast from more and more points of the
//!   holes not yet joined to an outer cycle until each is (the topmost point of every set of
//!   holes sees above it an edge outside the set). A ray whose first hit is a vertex, a
//!   tangency or runs along a segment is not used. The face count is checked against Euler's
//!   formula.
//! * **Point location**: the first edge hit by a ray from the point (the first direction of a
//!   fixed sequence that meets no vertex or tangency first).
//!
//! Intersections along a ray are roots of a polynomial of degree ≤ 2 in a curve's
//! parameter, so every hit lies in some `Q(√D)` and distances along the ray are compared
//! exactly ([`cmp_surds`]).

use super::curves::{CurveArrangement, VertexSite};
use super::param_curve::{eval_surd, ParamCurve};
use crate::hash::FxHashMap;
use crate::kernel::Point2;
use crate::num::filter::{record, Pred};
use crate::num::{
    cmp_surds, Algebraic, ExactRing, Interval, Poly, RationalBackend, Ring, Sign, Surd, Q,
};
use crate::topology::UnionFind;
use std::cmp::Ordering;
use std::fmt;
use std::sync::Arc;

/// Why the faces of a [`CurveArrangement`] could not be assembled. Each is an internal
/// inconsistency (a bug), reported as a value, never a panic.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FaceError {
    /// A boundary cycle's turning number is not ±1.
    Turning {
        /// The cycle.
        cycle: usize,
        /// Its turning number.
        turning: i64,
    },
    /// Some holes could not be joined to their face by any ray tried.
    Unresolved {
        /// Holes left.
        holes: usize,
    },
    /// The faces built disagree with Euler's formula.
    FaceCount {
        /// Faces built.
        built: usize,
        /// `E − V + 1 + C`.
        euler: usize,
    },
}

impl fmt::Display for FaceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FaceError::Turning { cycle, turning } => {
                write!(
                    f,
                    "boundary cycle {cycle} has turning number {turning}, not ±1"
                )
            }
            FaceError::Unresolved { holes } => {
                write!(f, "{holes} holes could not be placed in a face")
            }
            FaceError::FaceCount { built, euler } => {
                write!(f, "{built} faces built, Euler's formula gives {euler}")
            }
        }
    }
}

impl std::error::Error for FaceError {}

/// A face of a [`CurveFaces`]: cycles are lists of half-edges ([`CurveFaces::cycle`]).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CurveFace {
    /// The outer boundary cycle (`None` for the unbounded face, face 0).
    pub outer: Option<usize>,
    /// The holes' boundary cycles, increasing.
    pub holes: Vec<usize>,
    /// Isolated vertices inside, increasing.
    pub isolated: Vec<usize>,
}

/// Where a point lies in a [`CurveFaces`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveLocation {
    /// Inside this face (0 is the unbounded face).
    Face(usize),
    /// On this edge, not at a vertex.
    OnEdge(usize),
    /// At this vertex.
    OnVertex(usize),
}

/// The faces of a [`CurveArrangement`] (module docs).
///
/// Half-edge `2e` runs along edge `e` from `ends[0]` to `ends[1]` (increasing parameter),
/// `2e + 1` back; the face of a half-edge lies to its left.
///
/// ```
/// use penumbra::arrangement::{CurveFaces, CurveLocation, ParamCurve};
/// use penumbra::kernel::Point2;
/// use penumbra::num::{Poly, RationalBackend, Surd, Q};
/// let q = |v| Q::from_i64_exact(v);
/// // the unit circle as its right and left halves (±(1 - t²) : 2t : 1 + t²), t in [-1, 1]
/// let arc = |s: i64| {
///     ParamCurve::new(
///         [
///             Poly::new(vec![q(s), q(0), q(-s)]),
///             Poly::new(vec![q(0), q(2)]),
///             Poly::new(vec![q(1), q(0), q(1)]),
///         ],
///         Surd::rational(q(-1)),
///         Surd::rational(q(1)),
///     )
///     .unwrap()
/// };
/// let faces = CurveFaces::build(&[arc(1), arc(-1)], &[]).unwrap();
/// assert_eq!(faces.num_faces(), 2);
/// assert_eq!(faces.locate(&[q(0), q(0)]), CurveLocation::Face(1));
/// assert_eq!(faces.locate(&[q(2), q(0)]), CurveLocation::Face(0));
/// // the halves meet at (0, ±1); (1, 0) is inside the right half
/// assert!(matches!(faces.locate(&[q(0), q(1)]), CurveLocation::OnVertex(_)));
/// assert!(matches!(faces.locate(&[q(1), q(0)]), CurveLocation::OnEdge(_)));
/// let s = faces.sample_point(1);
/// assert_eq!(faces.locate(&s), CurveLocation::Face(1));
/// ```
#[derive(Clone, Debug)]
pub struct CurveFaces {
    arr: CurveArrangement,
    geo: Vec<Arc<CurveGeo>>,
    /// Per half-edge: its direction leaving its origin, in the origin's frame.
    dirs: Vec<Dir>,
    /// Per curve and vertex rank on it (where an edge's span starts or ends): the direction
    /// of increasing parameter there, which a rebuild reuses at the same vertex of the same
    /// curve ([`CurveFaces::build_reusing`]).
    along_curve: Vec<Vec<Option<Dir>>>,
    next: Vec<usize>,
    cycle_of: Vec<usize>,
    cycles: Vec<Vec<usize>>,
    face_of_cycle: Vec<usize>,
    faces: Vec<CurveFace>,
    rays: usize,
}

/// Per-curve polynomials in its parameter.
#[derive(Clone, Debug)]
struct CurveGeo {
    /// `X'W − XW'`, `Y'W − YW'`: the tangent (times `W²`).
    tan: [Poly<Q>; 2],
    /// `W·∇I` at `P(t)`.
    grad: [Poly<Q>; 2],
    /// Turning sense from `lo` to `hi` (`Zero` for a segment).
    orient: Sign,
    /// A box of doubles holding the whole curve ([`ParamCurve::bbox`]), for filtering rays.
    bbox: Option<[f64; 4]>,
    /// The parameters in `[lo, hi]` where a conic arc's tangent is horizontal (`Y'W − YW'`
    /// vanishes), increasing; empty for a segment.
    level: Vec<Algebraic<Q>>,
}

/// The direction of a half-edge where it leaves its vertex: an enclosure in doubles of a
/// positive multiple of it (its curve's tangent on the isolating interval of the curve's
/// parameter there), and the exact signs of its components.
#[derive(Clone, Copy, Debug)]
struct Dir {
    iv: [Interval; 2],
    s: [Sign; 2],
}

impl Dir {
    /// The opposite direction.
    fn reversed(self) -> Dir {
        Dir {
            iv: self.iv.map(|e| -e),
            s: self.s.map(|x| x.times(Sign::Negative)),
        }
    }
}

/// What a ray meets first.
enum Cast {
    /// Nothing: the ray goes to infinity, so it starts in the unbounded face.
    Escapes,
    /// The interior of an edge, transversally: the half-edge whose face it came through.
    Hit(usize),
    /// A vertex, a tangency or a segment along the ray first (or the start lies on an edge):
    /// not used.
    Degenerate,
}

fn q(v: i64) -> Q {
    Q::from_i64_exact(v)
}

fn cross(a: &[Poly<Q>; 2], b: &[Poly<Q>; 2]) -> Poly<Q> {
    a[0].mul(&b[1]).sub(&a[1].mul(&b[0]))
}

fn dot(a: &[Poly<Q>; 2], b: &[Poly<Q>; 2]) -> Poly<Q> {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1]))
}

fn neg(s: Sign) -> Sign {
    s.times(Sign::Negative)
}

/// An enclosure in doubles of the algebraic number `a` (its isolating interval, rounded out).
fn enclosure(a: &Algebraic<Q>) -> Interval {
    let (lo, hi) = a.bounds();
    Interval::new(Interval::enclosing(&lo).lo(), Interval::enclosing(&hi).hi())
}

/// The sign an interval proves ([`Pred::Tangent`] counted), or `None` (the caller decides
/// exactly, counted as the filter's failure).
fn proven(x: Interval) -> Option<Sign> {
    let s = x.is_finite().then(|| x.sign()).flatten();
    record(Pred::Tangent, s.is_some());
    s
}

/// An enclosure of curve `g`'s tangent at its parameter `a`: on `a`'s isolating interval,
/// narrowed (by bisection, a few dozen halvings at most) while the enclosure is wide, so that
/// the signs of the components and of cross products with other directions at the vertex
/// are proven in doubles whenever they are not zero.
fn tangent_enclosure(g: &CurveGeo, a: &Algebraic<Q>) -> [Interval; 2] {
    let at = |x: Interval| [0, 1].map(|k| g.tan[k].enclose_on(x));
    let narrow = |iv: &[Interval; 2]| {
        iv.iter()
            .all(|e| e.is_finite() && e.hi() - e.lo() <= (e.lo().abs().max(e.hi().abs())) * TIGHT)
    };
    let mut iv = at(enclosure(a));
    if narrow(&iv) || a.as_rational().is_some() {
        return iv;
    }
    let mut b = a.clone();
    for _ in 0..8 {
        b.refine_times(8);
        iv = at(enclosure(&b));
        if narrow(&iv) || b.as_rational().is_some() {
            break;
        }
    }
    iv
}

/// The relative width below which a tangent's enclosure is not narrowed further.
const TIGHT: f64 = 1.0 / (1u64 << 20) as f64;

fn cross_iv(a: &[Interval; 2], b: &[Interval; 2]) -> Interval {
    a[0] * b[1] - a[1] * b[0]
}

fn dot_iv(a: &[Interval; 2], b: &[Interval; 2]) -> Interval {
    a[0] * b[0] + a[1] * b[1]
}

impl CurveGeo {
    fn of(c: &ParamCurve) -> CurveGeo {
        let [x, y, w] = c.coords();
        let t = |p: &Poly<Q>| p.derivative().mul(w).sub(&p.mul(&w.derivative()));
        let [r, s, tt, u, v, _] = c.implicit();
        let two = q(2);
        let gx = x
            .scale(&(two.clone() * r))
            .add(&y.scale(&tt))
            .add(&w.scale(&u));
        let gy = y.scale(&(two * s)).add(&x.scale(&tt)).add(&w.scale(&v));
        let tan = [t(x), t(y)];
        let orient = c.orientation();
        let level = if orient == Sign::Zero || tan[1].is_zero() {
            Vec::new()
        } else {
            Algebraic::real_roots_in(&tan[1], &c.0.lo_a, &c.0.hi_a)
        };
        CurveGeo {
            tan,
            grad: [gx, gy],
            orient,
            bbox: c.bbox(),
            level,
        }
    }
}

/// `Σ p_k N^k D^(2−k)`: `D² · p(N/D)` for `p` of degree ≤ 2, given `powers = [D², N D, N²]`.
fn homog(p: &Poly<Q>, powers: &[Poly<Q>; 3]) -> Poly<Q> {
    let mut out = Poly::zero();
    for (c, m) in p.coeffs().iter().zip(powers) {
        out = out.add(&m.scale(c));
    }
    out
}

impl CurveFaces {
    /// The faces of the arrangement of `curves` and the points `isolated`
    /// ([`CurveArrangement::build`]).
    pub fn build(curves: &[ParamCurve], isolated: &[Point2<Q>]) -> Result<CurveFaces, FaceError> {
        CurveFaces::build_reusing(curves, isolated, None)
    }

    /// [`CurveFaces::build`], reusing the pairwise common points `previous` found
    /// ([`CurveArrangement::build_reusing`]); the same result.
    pub fn build_reusing(
        curves: &[ParamCurve],
        isolated: &[Point2<Q>],
        previous: Option<&CurveFaces>,
    ) -> Result<CurveFaces, FaceError> {
        let index = previous.map(|p| p.arr.index_of(curves));
        CurveFaces::build_indexing(curves, isolated, previous.zip(index.as_deref()))
    }

    /// [`CurveFaces::build_reusing`] from `previous`, with, for each face, the faces of
    /// `previous` it lies in (after curves were added) or holds (after some were removed),
    /// as [`Lineage::faces_before`](super::Lineage::faces_before) finds them for segments:
    /// an edge along a curve both hold, from or to a vertex found again on it, lies in or
    /// holds the edge of `previous` along that piece of the curve, its sides in or holding
    /// that edge's sides; faces beyond an edge of new curves only lie in one face before.
    /// With curves both added and removed the lists are not specified.
    #[allow(clippy::type_complexity)]
    pub fn build_tracing(
        curves: &[ParamCurve],
        isolated: &[Point2<Q>],
        previous: &CurveFaces,
    ) -> Result<(CurveFaces, Vec<Vec<usize>>), FaceError> {
        let index = previous.arr.index_of(curves);
        let (cf, links) = CurveFaces::build_indexed(curves, isolated, previous, index, true)?;
        Ok((cf, links.expect("traced")))
    }

    /// [`CurveFaces::build_reusing`] from `previous`, `index` giving each curve's equal
    /// curve there ([`CurveArrangement::index_of`]), with the faces before when `trace`
    /// ([`CurveFaces::build_tracing`]).
    #[allow(clippy::type_complexity)]
    pub(super) fn build_indexed(
        curves: &[ParamCurve],
        isolated: &[Point2<Q>],
        previous: &CurveFaces,
        index: Vec<Option<usize>>,
        trace: bool,
    ) -> Result<(CurveFaces, Option<Vec<Vec<usize>>>), FaceError> {
        let cf = CurveFaces::build_indexing(curves, isolated, Some((previous, &index)))?;
        let links = trace.then(|| cf.faces_before(previous, &index));
        Ok((cf, links))
    }

    /// The faces before of each face (`build_tracing`), `index` giving each curve's equal
    /// curve in `before`.
    fn faces_before(&self, before: &CurveFaces, index: &[Option<usize>]) -> Vec<Vec<usize>> {
        let mut links = vec![(0, 0)];
        let mut joins = Vec::new();
        for (e, edge) in self.arr.edges.iter().enumerate() {
            let (left, right) = (
                self.face_of_halfedge(2 * e),
                self.face_of_halfedge(2 * e + 1),
            );
            let old = |c: usize| index.get(c).copied().flatten();
            if edge.curves.iter().all(|&c| old(c).is_none()) {
                joins.push((left, right)); // new curves only: inside one face before
                continue;
            }
            // the span's piece, from a vertex found again at either end, in the piece of the
            // equal curve before from or to that vertex: both run with the parameter
            let (c, i) = (edge.span.0, edge.span_rank);
            let ranks = self.arr.rank_before.get(c);
            let at = |r: usize| ranks.and_then(|rs| rs.get(r).copied().flatten());
            let piece = match (at(i), at(i + 1)) {
                (Some(j), _) => Some(j),
                (None, Some(j)) => j.checked_sub(1),
                (None, None) => None,
            };
            let found = old(c)
                .zip(piece)
                .and_then(|(k, j)| before.arr.piece_edge.get(k)?.get(j).copied().flatten());
            if let Some((g, forward)) = found {
                let (bl, br) = (
                    before.face_of_halfedge(2 * g),
                    before.face_of_halfedge(2 * g + 1),
                );
                let (bl, br) = if forward { (bl, br) } else { (br, bl) };
                links.push((left, bl));
                links.push((right, br));
            }
        }
        super::lineage::faces_linked(self.faces.len(), &links, &joins)
    }

    /// [`CurveFaces::build_reusing`], with the index of each curve's equal curve in
    /// `previous`.
    #[allow(clippy::type_complexity)]
    fn build_indexing(
        curves: &[ParamCurve],
        isolated: &[Point2<Q>],
        previous: Option<(&CurveFaces, &[Option<usize>])>,
    ) -> Result<CurveFaces, FaceError> {
        let options = super::CurveOptions::default();
        let arr = CurveArrangement::build_indexed(
            curves,
            isolated,
            &options,
            previous.map(|(p, index)| (p.arrangement(), index)),
        );
        let Some((p, index)) = previous else {
            return CurveFaces::of(arr);
        };
        // a curve's polynomials (tangent, gradient, level points) depend on the curve alone
        let geo = index
            .iter()
            .zip(&arr.curves)
            .map(|(k, c)| k.map_or_else(|| Arc::new(CurveGeo::of(c)), |k| p.geo[k].clone()))
            .collect();
        CurveFaces::with_geometry(arr, geo, previous)
    }

    /// The faces of a built arrangement.
    pub fn of(arr: CurveArrangement) -> Result<CurveFaces, FaceError> {
        let geo: Vec<Arc<CurveGeo>> = arr
            .curves
            .iter()
            .map(|c| Arc::new(CurveGeo::of(c)))
            .collect();
        CurveFaces::with_geometry(arr, geo, None)
    }

    /// The faces of `arr`, whose curves' polynomials are `geo`; `previous` (with the index
    /// of each curve's equal curve there) lends its directions along the curves at the
    /// vertices found again.
    fn with_geometry(
        arr: CurveArrangement,
        geo: Vec<Arc<CurveGeo>>,
        previous: Option<(&CurveFaces, &[Option<usize>])>,
    ) -> Result<CurveFaces, FaceError> {
        let ne = arr.edges.len();
        let mut cf = CurveFaces {
            arr,
            geo,
            dirs: Vec::new(), // made by `rotations`
            along_curve: Vec::new(),
            next: vec![usize::MAX; 2 * ne],
            cycle_of: vec![usize::MAX; 2 * ne],
            cycles: Vec::new(),
            face_of_cycle: Vec::new(),
            faces: Vec::new(),
            rays: 0,
        };
        cf.rotations(previous);
        cf.trace_cycles();
        cf.assemble()?;
        Ok(cf)
    }

    /// The arrangement.
    pub fn arrangement(&self) -> &CurveArrangement {
        &self.arr
    }

    /// Number of faces, the unbounded one (face 0) counted.
    pub fn num_faces(&self) -> usize {
        self.faces.len()
    }

    /// Face `f`.
    pub fn face(&self, f: usize) -> &CurveFace {
        &self.faces[f]
    }

    /// The half-edges of cycle `c`, in order (each one's head is the next one's origin).
    pub fn cycle(&self, c: usize) -> &[usize] {
        &self.cycles[c]
    }

    /// Number of boundary cycles.
    pub fn num_cycles(&self) -> usize {
        self.cycles.len()
    }

    /// The face to the left of half-edge `h`.
    pub fn face_of_halfedge(&self, h: usize) -> usize {
        self.face_of_cycle[self.cycle_of[h]]
    }

    /// The direction of half-edge `2e` (increasing parameter) when edge `e` is straight;
    /// `None` on a conic arc.
    pub fn segment_direction(&self, e: usize) -> Option<[Q; 2]> {
        let c = self.arr.edges[e].span.0;
        if self.arr.curves[c].is_conic() {
            return None;
        }
        // a segment's tangent `X'W − XW'`, `Y'W − YW'` is constant
        let t = &self.geo[c].tan;
        Some([t[0].eval(&q(0)), t[1].eval(&q(0))])
    }

    /// Rays cast to place holes and isolated vertices (a cost statistic).
    pub fn rays_cast(&self) -> usize {
        self.rays
    }

    fn origin(&self, h: usize) -> usize {
        self.arr.edges[h / 2].ends[h % 2]
    }

    /// The curve, the parameter at the origin, and the direction along the parameter (+1 or
    /// −1) of half-edge `h`.
    fn along(&self, h: usize) -> (usize, &Algebraic<Q>, Sign) {
        let (c, a, b) = &self.arr.edges[h / 2].span;
        if h % 2 == 0 {
            (*c, a, Sign::Positive)
        } else {
            (*c, b, Sign::Negative)
        }
    }

    /// The frame of vertex `v`: a curve through it and its parameter there.
    fn frame(&self, v: usize) -> Option<(usize, &Algebraic<Q>)> {
        match &self.arr.vertices[v].site {
            VertexSite::OnCurve { curve, param } => Some((*curve, param)),
            VertexSite::Isolated(_) => None,
        }
    }

    /// Half-edge `h`'s direction as two polynomials in the parameter of its vertex's frame
    /// curve, a positive multiple of it at the vertex (the exact fallback of [`Dir`]'s
    /// enclosures): a segment's tangent is constant, and a conic's in another curve's
    /// parameter is its own at `N/D` times `D²`, which does not turn it.
    fn frame_tan(&self, h: usize) -> [Poly<Q>; 2] {
        let (c0, _) = self
            .frame(self.origin(h))
            .expect("an edge's end lies on a curve");
        let (c, _, s) = self.along(h);
        let g = &self.geo[c];
        let p = if c == c0 || !self.arr.curves[c].is_conic() {
            g.tan.clone()
        } else {
            let c0c = &self.arr.curves[c0];
            let n = c0c.form_along(&self.arr.curves[c].0.inv[0]);
            let d = c0c.form_along(&self.arr.curves[c].0.inv[1]);
            let powers = [d.mul(&d), n.mul(&d), n.mul(&n)];
            [homog(&g.tan[0], &powers), homog(&g.tan[1], &powers)]
        };
        if s == Sign::Negative {
            p.map(|x| x.scale(&q(-1)))
        } else {
            p
        }
    }

    /// The sign of the cross (`dot == false`) or dot product of the directions of half-edges
    /// `x` and `y`, which leave one vertex (frame parameter `a0`): from their enclosures when
    /// they prove it, exactly in the frame parameter otherwise.
    fn pair_sign(&self, a0: &Algebraic<Q>, x: usize, y: usize, dot_product: bool) -> Sign {
        let (dx, dy) = (&self.dirs[x].iv, &self.dirs[y].iv);
        let iv = if dot_product {
            dot_iv(dx, dy)
        } else {
            cross_iv(dx, dy)
        };
        proven(iv).unwrap_or_else(|| {
            let (px, py) = (self.frame_tan(x), self.frame_tan(y));
            a0.sign_of(&if dot_product {
                dot(&px, &py)
            } else {
                cross(&px, &py)
            })
        })
    }

    /// Sorts the half-edges leaving each vertex counterclockwise and links `next`.
    fn rotations(&mut self, previous: Option<(&CurveFaces, &[Option<usize>])>) {
        let ne = self.arr.edges.len();
        let mut out: Vec<Vec<usize>> = vec![Vec::new(); self.arr.vertices.len()];
        // per curve and vertex rank on it, the direction of increasing parameter there (both
        // half-edges along the curve leave with it, one each way): found again in `previous`
        // (the same vertex on the equal curve), else the tangent's enclosure at the curve's
        // parameter there, with the signs it does not prove decided exactly
        let mut along: Vec<Vec<Option<Dir>>> =
            self.arr.breaks_len().map(|n| vec![None; n]).collect();
        let before = |c: usize, rank: usize| -> Option<Dir> {
            let (p, index) = previous?;
            let k = index.get(c).copied().flatten()?;
            let j = self.arr.rank_before.get(c)?.get(rank).copied().flatten()?;
            p.along_curve.get(k)?.get(j).copied().flatten()
        };
        let mut dirs = Vec::with_capacity(2 * ne);
        for h in 0..2 * ne {
            // the curve's tangent at its own parameter there: a positive multiple of the
            // direction, as in any other parameter
            let (c, a, s) = self.along(h);
            let rank = self.arr.edges[h / 2].span_rank + h % 2;
            let up = match along[c][rank] {
                Some(d) => d,
                None => {
                    let d = before(c, rank).unwrap_or_else(|| {
                        let g = &self.geo[c];
                        let iv = tangent_enclosure(g, a);
                        let s =
                            [0, 1].map(|k| proven(iv[k]).unwrap_or_else(|| a.sign_of(&g.tan[k])));
                        Dir { iv, s }
                    });
                    along[c][rank] = Some(d);
                    d
                }
            };
            dirs.push(if s == Sign::Negative {
                up.reversed()
            } else {
                up
            });
            out[self.origin(h)].push(h);
        }
        self.dirs = dirs;
        self.along_curve = along;
        for (v, hs) in out.iter_mut().enumerate() {
            if hs.len() < 2 {
                if let Some(&h) = hs.first() {
                    self.next[h ^ 1] = h;
                }
                continue;
            }
            let a0 = self.frame(v).expect("on a curve").1.clone();
            hs.sort_by(|&x, &y| self.ccw(&a0, x, y));
            let n = hs.len();
            for i in 0..n {
                // the half-edge arriving along hs[i]'s twin continues with the one just
                // clockwise of hs[i]
                self.next[hs[i] ^ 1] = hs[(i + n - 1) % n];
            }
        }
    }

    /// Counterclockwise order of two half-edges leaving one vertex (frame parameter `a0`),
    /// starting from the direction `+x`.
    fn ccw(&self, a0: &Algebraic<Q>, x: usize, y: usize) -> Ordering {
        let half = |d: &Dir| {
            let upper =
                d.s[1] == Sign::Positive || (d.s[1] == Sign::Zero && d.s[0] == Sign::Positive);
            if upper {
                0
            } else {
                1
            }
        };
        let (dx, dy) = (&self.dirs[x], &self.dirs[y]);
        match half(dx).cmp(&half(dy)) {
            Ordering::Equal => {}
            o => return o,
        }
        match self.pair_sign(a0, x, y, false) {
            Sign::Positive => Ordering::Less,
            Sign::Negative => Ordering::Greater,
            Sign::Zero => self.bend(x, y),
        }
    }

    /// Two half-edges leaving one vertex with the same tangent direction: `Less` when `y`
    /// bends to the left of `x` (comes after it counterclockwise).
    fn bend(&self, x: usize, y: usize) -> Ordering {
        let (c1, b1, s1) = self.along(x);
        let (c2, b2, s2) = self.along(y);
        let f = self.arr.curves[c2].implicit_of(&self.arr.curves[c1]);
        if f.is_zero() || c1 == c2 {
            return Ordering::Equal;
        }
        // the side of curve 1 that y enters: the first nonzero derivative of I₁(P₂(u)) at b2,
        // u moving by s2
        let mut d = f;
        let mut side = Sign::Zero;
        for k in 1..=4 {
            d = d.derivative();
            if d.is_zero() {
                break;
            }
            let sg = b2.sign_of(&d);
            if sg != Sign::Zero {
                side = if k % 2 == 1 { sg.times(s2) } else { sg };
                break;
            }
        }
        // I₁ of a line is linear in homogeneous coordinates: along curve 2 it carries W₂'s sign
        if !self.arr.curves[c1].is_conic() {
            side = side.times(b2.sign_of(&self.arr.curves[c2].coords()[2]));
        }
        // the sign of I₁ on the left of x: ∇I₁ · left normal of x's direction
        let g = &self.geo[c1];
        let t = &g.tan;
        let left = g.grad[1].mul(&t[0]).sub(&g.grad[0].mul(&t[1]));
        let w = b1.sign_of(&self.arr.curves[c1].coords()[2]);
        let on_left = b1.sign_of(&left).times(s1).times(w);
        if side == on_left {
            Ordering::Less
        } else {
            Ordering::Greater
        }
    }

    fn trace_cycles(&mut self) {
        for h0 in 0..self.next.len() {
            if self.cycle_of[h0] != usize::MAX {
                continue;
            }
            let c = self.cycles.len();
            let mut cyc = Vec::new();
            let mut h = h0;
            loop {
                self.cycle_of[h] = c;
                cyc.push(h);
                h = self.next[h];
                if h == h0 {
                    break;
                }
            }
            self.cycles.push(cyc);
        }
    }

    /// The turning number of cycle `c` (module docs).
    fn turning(&self, c: usize) -> i64 {
        let mut wraps = 0i64;
        for &h in &self.cycles[c] {
            wraps += self.arc_wraps(h);
            wraps += self.vertex_wraps(h);
        }
        wraps
    }

    /// Signed passes of half-edge `h`'s direction through `+x` along its arc.
    fn arc_wraps(&self, h: usize) -> i64 {
        let (c, a, b) = &self.arr.edges[h / 2].span;
        let g = &self.geo[*c];
        if g.orient == Sign::Zero || g.tan[1].is_zero() {
            return 0;
        }
        let forward = h % 2 == 0;
        let s = if forward {
            Sign::Positive
        } else {
            Sign::Negative
        };
        let sense = g.orient.times(s);
        let mut n = 0;
        for r in g.level.iter().filter(|r| *r >= a && *r <= b) {
            if r.sign_of(&g.tan[0]).times(s) != Sign::Positive {
                continue;
            }
            let (at_a, at_b) = (r == a, r == b);
            // counterclockwise: passes in (start, end]; clockwise: in [start, end)
            let excluded = match (sense == Sign::Positive, forward) {
                (true, true) | (false, false) => at_a,
                (true, false) | (false, true) => at_b,
            };
            if !excluded {
                n += if sense == Sign::Positive { 1 } else { -1 };
            }
        }
        n
    }

    /// Signed passes through `+x` while turning from `h` to `next(h)` at their vertex.
    fn vertex_wraps(&self, h: usize) -> i64 {
        let nx = self.next[h];
        let v = self.origin(nx);
        let a0 = self.frame(v).expect("on a curve").1;
        let (t, o) = (&self.dirs[h ^ 1], &self.dirs[nx]);
        let din = [neg(t.s[0]), neg(t.s[1])];
        let dout = o.s;
        let cr = neg(self.pair_sign(a0, h ^ 1, nx, false));
        let pos = Sign::Positive;
        let negs = Sign::Negative;
        let z = Sign::Zero;
        match cr {
            Sign::Positive => {
                let hit = din[1] == negs && (dout[1] == pos || (dout[1] == z && dout[0] == pos));
                hit as i64
            }
            Sign::Negative => {
                let hit = (din[1] == z && din[0] == pos) || (din[1] == pos && dout[1] == negs);
                -(hit as i64)
            }
            Sign::Zero => {
                if neg(self.pair_sign(a0, h ^ 1, nx, true)) == pos {
                    0
                } else if nx == (h ^ 1) || self.ccw(a0, nx, h ^ 1) != Ordering::Less {
                    // the face's angle here, swept clockwise from `h ^ 1` to `nx`, is 2π: the
                    // tip of an antenna, or the outside of a cusp between touching curves
                    // (`nx` bends left of `h ^ 1`, so clockwise from `h ^ 1` it comes last).
                    // A clockwise half-turn.
                    let hit = din[1] == pos || (din[1] == z && din[0] == pos);
                    -(hit as i64)
                } else {
                    // the inside of a cusp (`h ^ 1` bends left of `nx`: angle 0): a
                    // counterclockwise half-turn
                    let hit = din[1] == negs || (din[1] == z && din[0] == negs);
                    hit as i64
                }
            }
        }
    }

    /// Outer cycles, holes joined to their faces by rays, isolated vertices placed.
    fn assemble(&mut self) -> Result<(), FaceError> {
        let nc = self.cycles.len();
        let mut outer = vec![false; nc];
        for (c, o) in outer.iter_mut().enumerate() {
            match self.turning(c) {
                1 => *o = true,
                -1 => {}
                t => {
                    return Err(FaceError::Turning {
                        cycle: c,
                        turning: t,
                    })
                }
            }
        }
        let inf = nc;
        let mut uf = UnionFind::new(nc + 1);
        let anchored = |uf: &mut UnionFind, outer: &[bool], c: usize| -> bool {
            let r = uf.find(c);
            r == uf.find(inf) || (0..nc).any(|k| outer[k] && uf.find(k) == r)
        };
        for round in 0..12u32 {
            let open: Vec<usize> = (0..nc)
                .filter(|&c| !outer[c] && !anchored(&mut uf, &outer, c))
                .collect();
            if open.is_empty() {
                break;
            }
            for c in open {
                if anchored(&mut uf, &outer, c) {
                    continue;
                }
                // every ray that decides joins `c` to a cycle of its face; once that set of
                // cycles holds an outer one (or the unbounded face), `c` is placed
                'cast: for h in self.cycles[c].clone() {
                    for t in self.sample_params(h, round) {
                        for (p, d) in self.rays_from(h, &t) {
                            match self.cast(&p, &d, Some((h / 2, &t))) {
                                Cast::Hit(g) => uf.union(c, self.cycle_of[g]),
                                Cast::Escapes => uf.union(c, inf),
                                Cast::Degenerate => continue,
                            };
                            if anchored(&mut uf, &outer, c) {
                                break 'cast;
                            }
                        }
                    }
                }
            }
        }
        let left = (0..nc)
            .filter(|&c| !outer[c] && !anchored(&mut uf, &outer, c))
            .count();
        if left > 0 {
            return Err(FaceError::Unresolved { holes: left });
        }
        // faces: 0 unbounded, then one per outer cycle in cycle order
        let mut face_of_root = crate::hash::FxHashMap::default();
        face_of_root.insert(uf.find(inf), 0usize);
        self.faces = vec![CurveFace::default()];
        for (c, &o) in outer.iter().enumerate() {
            if o {
                face_of_root.insert(uf.find(c), self.faces.len());
                self.faces.push(CurveFace {
                    outer: Some(c),
                    ..CurveFace::default()
                });
            }
        }
        self.face_of_cycle = (0..nc).map(|c| face_of_root[&uf.find(c)]).collect();
        for (c, &o) in outer.iter().enumerate() {
            if !o {
                let f = self.face_of_cycle[c];
                self.faces[f].holes.push(c);
            }
        }
        for v in 0..self.arr.vertices.len() {
            if let VertexSite::Isolated(p) = &self.arr.vertices[v].site {
                let (f, rays) = self.face_by_rays(p);
                self.rays += rays;
                let Some(f) = f else {
                    return Err(FaceError::Unresolved { holes: 1 });
                };
                self.faces[f].isolated.push(v);
            }
        }
        let euler = self.arr.num_faces();
        if self.faces.len() != euler {
            return Err(FaceError::FaceCount {
                built: self.faces.len(),
                euler,
            });
        }
        Ok(())
    }

    /// Rational parameters strictly inside half-edge `h`'s edge: the midpoint in round 0,
    /// then `2^round + 1` evenly spaced ones on an interval creeping towards both ends.
    fn sample_params(&self, h: usize, round: u32) -> Vec<Q> {
        let (_, a, b) = &self.arr.edges[h / 2].span;
        let m = a.rational_between(b);
        if round == 0 {
            return vec![m];
        }
        let (mut lo, mut hi) = (m.clone(), m);
        for _ in 0..round {
            lo = a.rational_between(&Algebraic::Rational(lo));
            hi = Algebraic::Rational(hi).rational_between(b);
        }
        let n = 1i64 << round.min(6);
        (0..=n)
            .map(|k| lo.clone() + (hi.clone() - lo.clone()) * q(k) / q(n))
            .collect()
    }

    /// The point of half-edge `h` at parameter `t` and the directions into its face: the
    /// left normal and the axis directions on the left.
    fn rays_from(&self, h: usize, t: &Q) -> Vec<([Q; 2], [Q; 2])> {
        let (c, _, s) = self.along(h);
        let Some(p) = self.arr.curves[c].point_at(t) else {
            return Vec::new();
        };
        let g = &self.geo[c];
        let sg = q(s.as_i32() as i64);
        let d = [g.tan[0].eval(t) * sg.clone(), g.tan[1].eval(t) * sg];
        let mut out = vec![(p.clone(), [-d[1].clone(), d[0].clone()])];
        let (sx, sy) = (d[0].exact_sign(), d[1].exact_sign());
        if sx != Sign::Zero {
            out.push((p.clone(), [q(0), q(sx.as_i32() as i64)]));
        }
        if sy != Sign::Zero {
            out.push((p, [q(-sy.as_i32() as i64), q(0)]));
        }
        out
    }

    /// Casts a ray from `p` in direction `d`; `skip` is the edge and parameter the ray starts
    /// on (its own crossing there is not a hit).
    fn cast(&mut self, p: &[Q; 2], d: &[Q; 2], skip: Option<(usize, &Q)>) -> Cast {
        self.rays += 1;
        cast_ray(&self.arr, &self.geo, p, d, skip)
    }

    /// The face of a point on no edge or vertex, by rays in a fixed sequence of directions,
    /// and the number of rays cast; `None` if every direction tried met a vertex or a
    /// tangency first.
    fn face_by_rays(&self, p: &[Q; 2]) -> (Option<usize>, usize) {
        // the directions never run out, and only finitely many from a point off the skeleton
        // are degenerate (through a vertex, tangent to a curve, along a segment): this ends
        for (k, d) in directions().enumerate() {
            match cast_ray(&self.arr, &self.geo, p, &d, None) {
                Cast::Hit(h) => return (Some(self.face_of_halfedge(h)), k + 1),
                Cast::Escapes => return (Some(0), k + 1),
                Cast::Degenerate => continue,
            }
        }
        (None, 0)
    }

    /// Where the rational point `p` lies.
    pub fn locate(&self, p: &[Q; 2]) -> CurveLocation {
        if let Some(l) = self.on_skeleton(p) {
            return l;
        }
        // `face_by_rays` casts rays until one decides (finitely many are degenerate); its
        // `None` (never returned) would be the unbounded face
        CurveLocation::Face(self.face_by_rays(p).0.unwrap_or(0))
    }

    /// The vertex or edge `p` lies on, if any.
    fn on_skeleton(&self, p: &[Q; 2]) -> Option<CurveLocation> {
        let at_vertex = |v: usize| match &self.arr.vertices[v].site {
            VertexSite::Isolated(c) => c == p,
            VertexSite::OnCurve { curve, param } => {
                let [x, y, w] = self.arr.curves[*curve].coords();
                param.sign_of(&x.sub(&w.scale(&p[0]))) == Sign::Zero
                    && param.sign_of(&y.sub(&w.scale(&p[1]))) == Sign::Zero
            }
        };
        // vertices without edges by themselves; the others as ends of their edges
        if let Some(v) =
            (0..self.arr.vertices.len()).find(|&v| self.arr.vertices[v].degree == 0 && at_vertex(v))
        {
            return Some(CurveLocation::OnVertex(v));
        }
        let hp = [p[0].clone(), p[1].clone(), Q::one()];
        let (px, py) = (Interval::enclosing(&p[0]), Interval::enclosing(&p[1]));
        for (e, ed) in self.arr.edges.iter().enumerate() {
            let (c, a, b) = &ed.span;
            let cv = &self.arr.curves[*c];
            // the curve's box of doubles holds the edge: a point outside is off it
            if let Some([xl, xh, yl, yh]) = cv.bbox() {
                if px.hi() < xl || px.lo() > xh || py.hi() < yl || py.lo() > yh {
                    continue;
                }
            }
            if !cv.on_support(&hp) {
                continue;
            }
            let Some(u) = cv.param_of(&hp.clone().map(Surd::rational)) else {
                continue;
            };
            let u = Algebraic::from_surd(&u);
            match (u.cmp(a), u.cmp(b)) {
                (Ordering::Equal, _) => return Some(CurveLocation::OnVertex(ed.ends[0])),
                (_, Ordering::Equal) => return Some(CurveLocation::OnVertex(ed.ends[1])),
                (Ordering::Greater, Ordering::Less) => return Some(CurveLocation::OnEdge(e)),
                _ => {}
            }
        }
        None
    }

    /// A rational point inside face `f`: off the middle of a boundary edge along its left
    /// normal, less than halfway to whatever the normal meets first.
    pub fn sample_point(&self, f: usize) -> [Q; 2] {
        let face = &self.faces[f];
        let Some(c) = face.outer.or_else(|| face.holes.first().copied()) else {
            // no edges at all: any point off the isolated vertices
            let mut x = q(0);
            for v in &self.arr.vertices {
                if let VertexSite::Isolated(p) = &v.site {
                    x = x.max(p[0].clone() + q(1));
                }
            }
            return [x, q(0)];
        };
        // more samples per edge each round; each ray along a segment or point on an isolated
        // vertex defeats one sample only, so some round succeeds. The ray starts into `f` (at a
        // point inside one edge, which no other edge meets there), so the first edge it meets
        // bounds `f`: only `f`'s own edges are tested, and the point short of that meeting lies
        // in the open face — on no edge, nor on a vertex other than `f`'s isolated ones.
        let mut own: Vec<usize> = face
            .outer
            .iter()
            .chain(face.holes.iter())
            .flat_map(|&k| self.cycles[k].iter().map(|h| h / 2))
            .collect();
        own.sort_unstable();
        own.dedup();
        let mut round = 0u32;
        loop {
            for &h in &self.cycles[c] {
                for t in self.sample_params(h, round) {
                    let rays = self.rays_from(h, &t);
                    let (p, n) = &rays[0];
                    if let Some(s) = free_length(&self.arr, &self.geo, p, n, (h / 2, &t), &own) {
                        let x = [
                            p[0].clone() + s.clone() * n[0].clone(),
                            p[1].clone() + s * n[1].clone(),
                        ];
                        let on_isolated = face.isolated.iter().any(|&v| {
                            matches!(&self.arr.vertices[v].site, VertexSite::Isolated(c) if *c == x)
                        });
                        if !on_isolated {
                            debug_assert!(self.on_skeleton(&x).is_none(), "inside the face");
                            return x;
                        }
                    }
                }
            }
            round = round.saturating_add(1);
        }
    }

    /// Cycle `c` as a closed polyline of doubles (first point not repeated): each conic arc
    /// subdivided in its parameter until every piece's midpoint lies within `tolerance` of its
    /// chord.
    pub fn polyline(&self, c: usize, tolerance: f64) -> Vec<[f64; 2]> {
        let mut out = Vec::new();
        for &h in &self.cycles[c] {
            let (ci, a, b) = &self.arr.edges[h / 2].span;
            let cv = &self.arr.curves[*ci];
            let (ta, tb) = (a.to_f64(), b.to_f64());
            let (t0, t1) = if h % 2 == 0 { (ta, tb) } else { (tb, ta) };
            let at = |t: f64| eval_f64(cv, t);
            out.push(at(t0));
            if cv.is_conic() {
                subdivide(&at, t0, t1, tolerance, 0, &mut out);
            }
        }
        out
    }
}

impl CurveFaces {
    /// Cycle `c` as a closed ring of exact rational points (first point not repeated) and a
    /// bound on the distance between the ring and the cycle (Hausdorff, both ways), at most
    /// `tolerance` (> 0).
    ///
    /// * A vertex is the centre of a rational box around it ([`CurveArrangement::vertex_box`],
    ///   refined until its half-widths add up to at most `tolerance / 4`); a rational vertex is
    ///   itself.
    /// * A segment is the chord between its ends' points.
    /// * A conic arc is cut at rational parameters into pieces turning by less than π, each
    ///   lying in the triangle of its chord and its end tangents, whose height above the chord
    ///   is at most `tolerance` (exact). Next to an irrational end, the piece from the vertex
    ///   to the upper end of its parameter's isolating interval lies in an interval box of
    ///   width at most `tolerance / 2`.
    ///
    /// `None` only if an arc would need pieces shorter than `2^-60` of its parameter range.
    pub fn boundary_points(&self, c: usize, tolerance: &Q) -> Option<(Vec<[Q; 2]>, Q)> {
        let mut pts = Vec::new();
        let mut bound = Q::zero();
        for &h in &self.cycles[c] {
            let (u, err) = self.vertex_point(self.origin(h), &(tolerance.clone() / q(4)));
            pts.push(u);
            bound = bound.max(err.clone());
            let (ci, a, b) = &self.arr.edges[h / 2].span;
            let cv = &self.arr.curves[*ci];
            if !cv.is_conic() {
                continue;
            }
            // the two ends' pieces must not overlap: tighter boxes until they do not
            let mut half = tolerance.clone() / q(2);
            let (t0, e0, t1, e1) = loop {
                let (t0, e0) = end_param(cv, a, b, &half, false);
                let (t1, e1) = end_param(cv, b, a, &half, true);
                if t0 < t1 {
                    break (t0, e0, t1, e1);
                }
                half /= q(4);
            };
            bound = bound.max(err + e0.max(e1));
            let mut inner = vec![t0.clone()];
            if !arc_pieces(cv, &self.geo[*ci], &t0, &t1, tolerance, 0, &mut inner) {
                return None;
            }
            if a.as_rational().is_some() {
                inner.remove(0); // P(a) is the vertex itself
            }
            if b.as_rational().is_some() {
                inner.pop();
            }
            if h % 2 == 1 {
                inner.reverse();
            }
            for t in inner {
                pts.push(cv.point_at(&t).expect("W has no root on the interval"));
            }
            // each piece rises at most `tolerance` above its chord
            bound = bound.max(tolerance.clone());
        }
        Some((pts, bound))
    }

    /// A rational point for vertex `v` and its distance bound: the vertex itself when
    /// rational, else the centre of a box whose half-widths add up to at most `tol`.
    fn vertex_point(&self, v: usize, tol: &Q) -> ([Q; 2], Q) {
        let mut bits = 16;
        loop {
            let [x, y] = self.arr.vertex_box(v, bits);
            let half = |r: &[Q; 2]| (r[1].clone() - r[0].clone()) / q(2);
            let err = half(&x) + half(&y);
            if err <= *tol || bits > 400 {
                let mid = |r: [Q; 2]| (r[0].clone() + r[1].clone()) / q(2);
                return ([mid(x), mid(y)], err);
            }
            bits += 16;
        }
    }
}

/// The rational parameter where an arc's polyline leaves its end `e` (towards `other`) and
/// the size of the box holding the arc between them: `e` itself (size 0) when rational, else
/// the far end of `e`'s isolating interval once the interval box of the arc over it is at most
/// `tol` wide (sum of widths).
fn end_param(
    cv: &ParamCurve,
    e: &Algebraic<Q>,
    other: &Algebraic<Q>,
    tol: &Q,
    upper: bool,
) -> (Q, Q) {
    if let Some(r) = e.as_rational() {
        return (r.clone(), Q::zero());
    }
    let mut x = e.clone();
    loop {
        let (lo, hi) = x.bounds();
        let far = if upper { lo.clone() } else { hi.clone() };
        let inside = if upper {
            Algebraic::Rational(far.clone()) > *other
        } else {
            Algebraic::Rational(far.clone()) < *other
        };
        if inside {
            let [xs, ys, w] = cv.coords();
            if let (Some(bx), Some(by)) = (
                super::param_curve::ratio_box(xs, w, &lo, &hi),
                super::param_curve::ratio_box(ys, w, &lo, &hi),
            ) {
                let size = (bx[1].clone() - bx[0].clone()) + (by[1].clone() - by[0].clone());
                if size <= *tol {
                    return (far, size);
                }
            }
        }
        x.refine();
        if let Some(r) = x.as_rational() {
            return (r.clone(), Q::zero());
        }
    }
}

/// Appends to `out` the parameters after `s0` up to and including `s1` cutting the conic arc
/// `[s0, s1]` into pieces that turn by less than π and rise at most `tol` above their chords;
/// `false` when that needs more than 60 halvings.
fn arc_pieces(
    cv: &ParamCurve,
    g: &CurveGeo,
    s0: &Q,
    s1: &Q,
    tol: &Q,
    depth: u32,
    out: &mut Vec<Q>,
) -> bool {
    if depth > 60 {
        return false;
    }
    let ok = {
        let p0 = cv.point_at(s0).expect("on the arc");
        let p1 = cv.point_at(s1).expect("on the arc");
        let tan = |t: &Q| [g.tan[0].eval(t), g.tan[1].eval(t)];
        let (t0, t1) = (tan(s0), tan(s1));
        let cr = |a: &[Q; 2], b: &[Q; 2]| a[0].clone() * b[1].clone() - a[1].clone() * b[0].clone();
        let turn = cr(&t0, &t1);
        // the tangent turns by less than π between the ends: the cross product has the sign
        // of the turning sense (parameters increasing)
        if turn.exact_sign() != g.orient || turn.is_zero() {
            false
        } else {
            let d = [p1[0].clone() - p0[0].clone(), p1[1].clone() - p0[1].clone()];
            // apex of the triangle: p0 + λ t0 on both end tangents
            let lambda = cr(&d, &t1) / turn;
            let apex = [lambda.clone() * t0[0].clone(), lambda * t0[1].clone()];
            let h = cr(&d, &apex);
            let len2 = d[0].clone() * d[0].clone() + d[1].clone() * d[1].clone();
            h.clone() * h <= tol.clone() * tol.clone() * len2
        }
    };
    if ok {
        out.push(s1.clone());
        true
    } else {
        let m = (s0.clone() + s1.clone()) / q(2);
        arc_pieces(cv, g, s0, &m, tol, depth + 1, out)
            && arc_pieces(cv, g, &m, s1, tol, depth + 1, out)
    }
}

fn eval_f64(c: &ParamCurve, t: f64) -> [f64; 2] {
    let ev = |p: &Poly<Q>| {
        p.coeffs()
            .iter()
            .rev()
            .fold(0.0, |acc, k| acc * t + RationalBackend::to_f64(k))
    };
    let [x, y, w] = c.coords();
    let w = ev(w);
    [ev(x) / w, ev(y) / w]
}

/// Appends the interior points of the piece `(t0, t1)` (not `t0`, not `t1`).
fn subdivide(
    at: &dyn Fn(f64) -> [f64; 2],
    t0: f64,
    t1: f64,
    tol: f64,
    depth: u32,
    out: &mut Vec<[f64; 2]>,
) {
    let tm = 0.5 * (t0 + t1);
    let (p0, p1, pm) = (at(t0), at(t1), at(tm));
    let (dx, dy) = (p1[0] - p0[0], p1[1] - p0[1]);
    let len = (dx * dx + dy * dy).sqrt();
    let dev = if len > 0.0 {
        ((pm[0] - p0[0]) * dy - (pm[1] - p0[1]) * dx).abs() / len
    } else {
        ((pm[0] - p0[0]).powi(2) + (pm[1] - p0[1]).powi(2)).sqrt()
    };
    if depth < 20 && (dev > tol || depth < 2) {
        subdivide(at, t0, tm, tol, depth + 1, out);
        out.push(pm);
        subdivide(at, tm, t1, tol, depth + 1, out);
    }
}

/// The fixed sequence of ray directions for points: the four axis directions, the diagonals,
/// then `(±1, ±k)`, `(±k, ±1)`.
fn directions() -> impl Iterator<Item = [Q; 2]> {
    let axes = [
        [0, 1],
        [1, 0],
        [0, -1],
        [-1, 0],
        [1, 1],
        [1, -1],
        [-1, 1],
        [-1, -1],
    ];
    let more = (2i64..).flat_map(|k| {
        [
            [1, k],
            [k, 1],
            [-1, k],
            [k, -1],
            [1, -k],
            [-k, 1],
            [-1, -k],
            [-k, -1],
        ]
    });
    axes.into_iter().chain(more).map(|[x, y]| [q(x), q(y)])
}

/// One crossing of a ray with an edge: its distance along the ray (in units of `|d|²`) and
/// what it is.
struct Crossing {
    s: Surd<Q>,
    hit: Option<usize>,
}

/// Every crossing at `s > 0` of the ray `p + s d` with the edges; `None` when a segment runs
/// along the ray's line over a part in front of `p` (or through `p`).
fn crossings(
    arr: &CurveArrangement,
    geo: &[Arc<CurveGeo>],
    p: &[Q; 2],
    d: &[Q; 2],
    skip: Option<(usize, &Q)>,
    only: Option<&[usize]>,
) -> Option<Vec<Crossing>> {
    let mut out = Vec::new();
    let all: Vec<usize>;
    let edges = match only {
        Some(es) => es,
        None => {
            all = (0..arr.edges.len()).collect();
            &all
        }
    };
    let (pi, di) = (
        p.each_ref().map(Interval::enclosing),
        d.each_ref().map(Interval::enclosing),
    );
    // what the ray's line meets of each curve, found once for all the curve's edges
    let mut on_curve: FxHashMap<usize, Option<RayOnCurve>> = FxHashMap::default();
    for &e in edges {
        let ed = &arr.edges[e];
        let (c, a, b) = &ed.span;
        let Some(rc) = on_curve
            .entry(*c)
            .or_insert_with(|| RayOnCurve::of(&arr.curves[*c], &geo[*c], p, d, &pi, &di))
        else {
            continue; // proven: the curve's box misses the closed ray
        };
        let w = &arr.curves[*c].coords()[2];
        if rc.along {
            // a segment on the ray's line: harmless only when wholly behind p
            let behind = [a, b]
                .iter()
                .all(|t| t.sign_of(&rc.sw).times(t.sign_of(w)) == Sign::Negative);
            if behind {
                continue;
            }
            return None;
        }
        for (t, ta) in &rc.roots {
            if ta < a || ta > b {
                continue;
            }
            if let Some((se, st)) = skip {
                if se == e && t.as_rational() == Some(st) {
                    continue;
                }
            }
            let wt = eval_surd(w, t);
            let s = eval_surd(&rc.sw, t) * wt.inv().expect("W has no root on the interval");
            if s.exact_sign() != Sign::Positive {
                continue;
            }
            let hit = if rc.double || ta == a || ta == b {
                None
            } else {
                let g = &geo[*c];
                let cr = Surd::rational(d[0].clone()) * eval_surd(&g.tan[1], t)
                    - Surd::rational(d[1].clone()) * eval_surd(&g.tan[0], t);
                match cr.exact_sign() {
                    Sign::Positive => Some(2 * e),
                    Sign::Negative => Some(2 * e + 1),
                    Sign::Zero => None,
                }
            };
            out.push(Crossing { s, hit });
        }
    }
    Some(out)
}

/// What the line of a ray `p + s d` meets of one curve `P(t) = (X : Y : W)(t)`, for all the
/// curve's edges at once ([`crossings`]).
struct RayOnCurve {
    /// `(P − p)·d` times `W`: the distance along the ray, times `W`.
    sw: Poly<Q>,
    /// The curve is a segment on the ray's line.
    along: bool,
    /// The parameters where the curve meets the line, as surds and as algebraic numbers.
    roots: Vec<(Surd<Q>, Algebraic<Q>)>,
    /// The line touches the curve (one double root).
    double: bool,
}

impl RayOnCurve {
    /// `None` when the curve's box is proven to miss the closed ray (enclosures `pi`, `di`
    /// of `p`, `d`).
    fn of(
        cv: &ParamCurve,
        g: &CurveGeo,
        p: &[Q; 2],
        d: &[Q; 2],
        pi: &[Interval; 2],
        di: &[Interval; 2],
    ) -> Option<RayOnCurve> {
        if g.bbox.is_some_and(|bx| box_misses_ray(&bx, pi, di)) {
            return None;
        }
        let [x, y, w] = cv.coords();
        let gx = x.sub(&w.scale(&p[0]));
        let gy = y.sub(&w.scale(&p[1]));
        let side = gx.scale(&d[1]).sub(&gy.scale(&d[0]));
        let sw = gx.scale(&d[0]).add(&gy.scale(&d[1]));
        if side.is_zero() {
            return Some(RayOnCurve {
                sw,
                along: true,
                roots: Vec::new(),
                double: false,
            });
        }
        let roots: Vec<(Surd<Q>, Algebraic<Q>)> = surd_roots(&side)
            .into_iter()
            .map(|t| {
                let ta = Algebraic::from_surd(&t);
                (t, ta)
            })
            .collect();
        let double = roots.len() == 1 && side.degree() == Some(2);
        Some(RayOnCurve {
            sw,
            along: false,
            roots,
            double,
        })
    }
}

/// The real roots of a polynomial of degree ≤ 2 as surds (a double root once).
fn surd_roots(g: &Poly<Q>) -> Vec<Surd<Q>> {
    let c = |k: usize| g.coeffs().get(k).cloned().unwrap_or_else(Q::zero);
    match g.degree() {
        Some(1) => vec![Surd::rational(-c(0) / c(1))],
        Some(2) => {
            let (a, b, cc) = (c(2), c(1), c(0));
            let disc = b.clone() * b.clone() - q(4) * a.clone() * cc;
            let two_a = q(2) * a;
            let mid = -b / two_a.clone();
            match disc.exact_sign() {
                Sign::Negative => Vec::new(),
                Sign::Zero => vec![Surd::rational(mid)],
                Sign::Positive => {
                    let h = Q::one() / two_a;
                    let mut r = vec![
                        Surd::new(mid.clone(), -h.clone(), disc.clone()),
                        Surd::new(mid, h, disc),
                    ];
                    if cmp_surds(&r[0], &r[1]) == Ordering::Greater {
                        r.swap(0, 1);
                    }
                    r
                }
            }
        }
        _ => Vec::new(),
    }
}

/// Whether interval arithmetic proves that the box `[x_lo, x_hi, y_lo, y_hi]` misses the
/// closed ray from `p` along `d` (enclosed): every corner strictly on one side of the ray's
/// line, or every corner strictly behind `p` (the box is convex and both tests are linear).
fn box_misses_ray(bx: &[f64; 4], p: &[Interval; 2], d: &[Interval; 2]) -> bool {
    let corners = [
        [bx[0], bx[2]],
        [bx[1], bx[2]],
        [bx[0], bx[3]],
        [bx[1], bx[3]],
    ];
    let (mut left, mut right, mut behind) = (true, true, true);
    for c in corners {
        let u = [Interval::point(c[0]) - p[0], Interval::point(c[1]) - p[1]];
        let side = d[0] * u[1] - d[1] * u[0];
        let along = d[0] * u[0] + d[1] * u[1];
        left &= side.lo() > 0.0;
        right &= side.hi() < 0.0;
        behind &= along.hi() < 0.0;
    }
    left || right || behind
}

fn cast_ray(
    arr: &CurveArrangement,
    geo: &[Arc<CurveGeo>],
    p: &[Q; 2],
    d: &[Q; 2],
    skip: Option<(usize, &Q)>,
) -> Cast {
    let Some(cs) = crossings(arr, geo, p, d, skip, None) else {
        return Cast::Degenerate;
    };
    let mut best: Option<&Crossing> = None;
    let mut tie = false;
    for c in &cs {
        match best.map(|b| cmp_surds(&c.s, &b.s)) {
            None | Some(Ordering::Less) => {
                best = Some(c);
                tie = false;
            }
            Some(Ordering::Equal) => tie = true,
            Some(Ordering::Greater) => {}
        }
    }
    match best {
        None => Cast::Escapes,
        Some(c) => match (c.hit, tie) {
            (Some(h), false) => Cast::Hit(h),
            _ => Cast::Degenerate,
        },
    }
}

/// A rational `s > 0` with the open segment from `p` to `p + s d` (and a bit beyond) free of
/// edges: half of a rational below the first crossing, or 1 when there is none.
fn free_length(
    arr: &CurveArrangement,
    geo: &[Arc<CurveGeo>],
    p: &[Q; 2],
    d: &[Q; 2],
    skip: (usize, &Q),
    only: &[usize],
) -> Option<Q> {
    let cs = crossings(arr, geo, p, d, Some(skip), Some(only))?;
    let first = cs
        .iter()
        .min_by(|a, b| cmp_surds(&a.s, &b.s))
        .map(|c| Algebraic::from_surd(&c.s));
    // crossings are at (X − p)·d = s|d|²
    let norm = d[0].clone() * d[0].clone() + d[1].clone() * d[1].clone();
    Some(match first {
        None => Q::one(),
        Some(s) => Algebraic::Rational(Q::zero()).rational_between(&s) / (q(2) * norm),
    })
}

#[cfg(test)]
mod tests {
    //! The tangent filter ([`Pred::Tangent`]) against the exact decisions it replaces: at every
    //! vertex, each direction's component signs and every pair's cross and dot signs equal
    //! the exact ones in the vertex's frame parameter, on lattice circles that touch (exact
    //! zeros: the filter must fall back) and on generic rational parabolas and segments.
    use super::*;
    use crate::num::filter;

    fn q(n: i64, d: i64) -> Q {
        Q::from_ratio(n, d)
    }

    fn pl(c: &[Q]) -> Poly<Q> {
        Poly::new(c.to_vec())
    }

    /// The circle of centre `(cx, cy)` and radius `r` as two rational halves.
    fn circle(cx: i64, cy: i64, r: i64) -> [ParamCurve; 2] {
        [1i64, -1].map(|s| {
            let w = pl(&[q(1, 1), q(0, 1), q(1, 1)]);
            let x = w
                .scale(&q(cx, 1))
                .add(&pl(&[q(r, 1), q(0, 1), q(-r, 1)]).scale(&q(s, 1)));
            let y = w.scale(&q(cy, 1)).add(&pl(&[q(0, 1), q(2 * r, 1)]));
            ParamCurve::new([x, y, w], Surd::rational(q(-1, 1)), Surd::rational(q(1, 1))).unwrap()
        })
    }

    fn segment(a: [Q; 2], b: [Q; 2]) -> ParamCurve {
        ParamCurve::segment(&Point2::new(a), &Point2::new(b)).unwrap()
    }

    /// Builds the faces of `curves`, then checks every filtered tangent decision against the
    /// exact one; the filter's counts during the build.
    fn check(curves: &[ParamCurve]) -> filter::Stats {
        filter::take();
        let f = CurveFaces::build(curves, &[]).expect("faces");
        let st = filter::take();
        let mut at: Vec<Vec<usize>> = vec![Vec::new(); f.arr.vertices.len()];
        for h in 0..f.dirs.len() {
            at[f.origin(h)].push(h);
        }
        for hs in &at {
            for &x in hs {
                let a0 = f.frame(f.origin(x)).expect("on a curve").1;
                let px = f.frame_tan(x);
                assert_eq!(f.dirs[x].s, [a0.sign_of(&px[0]), a0.sign_of(&px[1])]);
                for &y in hs {
                    let py = f.frame_tan(y);
                    assert_eq!(f.pair_sign(a0, x, y, false), a0.sign_of(&cross(&px, &py)));
                    assert_eq!(f.pair_sign(a0, x, y, true), a0.sign_of(&dot(&px, &py)));
                }
            }
        }
        st
    }

    #[test]
    fn tangents_decided_on_enclosures_are_the_exact_ones_on_a_lattice() {
        // circles touching inside (at the origin) and outside (at (3, 0)), a line through
        // the touching point tangent to both, diameters, and the axis through the centres
        let mut curves: Vec<ParamCurve> = [(1, 0, 1), (2, 0, 2), (5, 0, 1)]
            .into_iter()
            .flat_map(|(x, y, r)| circle(x, y, r))
            .collect();
        curves.push(segment([q(0, 1), q(-3, 1)], [q(0, 1), q(3, 1)]));
        curves.push(segment([q(-1, 1), q(0, 1)], [q(7, 1), q(0, 1)]));
        curves.push(segment([q(2, 1), q(-3, 1)], [q(2, 1), q(3, 1)]));
        curves.push(segment([q(-1, 1), q(-2, 1)], [q(6, 1), q(5, 1)]));
        let st = check(&curves);
        assert!(st.filtered(Pred::Tangent) > 0);
    }

    #[test]
    fn curves_touching_at_irrational_points_fall_back_to_exact_tangents() {
        // the circle x² + y² = 2 (through (−1, 1): slope t from (1, 1)) and the ellipse
        // x² + 2y² = 2 (slope t from (0, 1)) touch at (±√2, 0), where both run vertically at
        // irrational parameters (t = −1 ± √2 on the circle, ∓1/√2 on the ellipse): the cross
        // product there is zero and no enclosure proves it, nor the zero x-components
        let w = pl(&[q(1, 1), q(0, 1), q(1, 1)]);
        let circle = ParamCurve::new(
            [
                pl(&[q(-1, 1), q(-2, 1), q(1, 1)]),
                pl(&[q(1, 1), q(-2, 1), q(-1, 1)]),
                w,
            ],
            Surd::rational(q(-5, 1)),
            Surd::rational(q(5, 1)),
        )
        .unwrap();
        let ellipse = ParamCurve::new(
            [
                pl(&[q(0, 1), q(-4, 1)]),
                pl(&[q(1, 1), q(0, 1), q(-2, 1)]),
                pl(&[q(1, 1), q(0, 1), q(2, 1)]),
            ],
            Surd::rational(q(-2, 1)),
            Surd::rational(q(2, 1)),
        )
        .unwrap();
        let st = check(&[circle, ellipse]);
        assert!(
            st.exact(Pred::Tangent) > 0,
            "touching curves need the exact signs"
        );
    }

    #[test]
    fn tangents_decided_on_enclosures_are_the_exact_ones_on_generic_curves() {
        // parabolas and segments with generic rational coefficients (a fixed linear
        // congruential sequence), meeting at roots of quartics and quadratics
        let mut seed = 0x2545_f491_u64;
        let mut next = |scale: i64| {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            let n = ((seed >> 33) % 2001) as i64 - 1000;
            q(n * scale, 997)
        };
        let mut curves = Vec::new();
        for _ in 0..5 {
            let x = pl(&[next(3), next(2), next(1)]);
            let y = pl(&[next(3), next(2), next(1)]);
            let w = Poly::constant(q(1, 1));
            curves.push(
                ParamCurve::new([x, y, w], Surd::rational(q(-1, 1)), Surd::rational(q(1, 1)))
                    .unwrap(),
            );
        }
        for _ in 0..4 {
            curves.push(segment([next(3), next(3)], [next(3), next(3)]));
        }
        let st = check(&curves);
        assert!(st.filtered(Pred::Tangent) > 0);
    }
}
