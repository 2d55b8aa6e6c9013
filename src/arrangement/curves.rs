//! Exact arrangements of [`ParamCurve`]s — segments and conic arcs whose ends may be
//! irrational — counted exactly (vertices, edges, faces, overlap multiplicity, vertex degrees).
//!
//! Everything is decided in the curves' parameters, never in coordinates:
//!
//! * curve `i` meets curve `j` where `I_j(P_i(t)) = 0` (`I_j` the implicit equation of `j`'s
//!   support), a polynomial of degree ≤ 4 in `t` whose real roots in `[loᵢ, hiᵢ]` are
//!   isolated exactly ([`Algebraic`]); a root `α` is a vertex when `j`'s inverse
//!   `u = N(α)/D(α)` lies in `[loⱼ, hiⱼ]` (signs of polynomials in `Q(√D)` at `α`), and `u` is
//!   identified among the roots of `I_i(P_j(u))` by refining `α`;
//! * `I_j(P_i(t)) ≡ 0` means one support: the curves overlap where their intervals do, and
//!   each one's ends are mapped into the other's parameter exactly;
//! * the points of one curve are sorted by parameter; equal parameters are one vertex.
//!
//! Faces are counted by Euler's formula for planar graphs, `F = E − V + 1 + C` (`C` connected
//! components; the unbounded face counted), so no angular order around vertices is needed.
//! Face boundaries and point location are built on top, by [`super::CurveFaces`].

use super::param_curve::{ratio_box, ParamCurve};
use crate::hash::FxHashMap;
use crate::kernel::Point2;
use crate::num::{Algebraic, Poly, RationalBackend, Ring, Sign, Surd, Q};
use crate::topology::UnionFind;
use std::cmp::Ordering;
use std::collections::VecDeque;
use std::sync::Arc;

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
    /// Where it lies: on this curve, from the parameter at `ends[0]` to the one at `ends[1]`
    /// (increasing; for the face structure, [`super::CurveFaces`]).
    pub(super) span: (usize, Algebraic<Q>, Algebraic<Q>),
    /// The rank of the span's first parameter among its curve's vertices (the second's is
    /// the next).
    pub(super) span_rank: usize,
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
    pub(super) curves: Vec<ParamCurve>,
    /// What each pair of curves `(i, j)`, `i < j`, has in common, for the pairs that have
    /// anything: kept for [`CurveArrangement::build_reusing`].
    meets: FxHashMap<(usize, usize), Arc<Meet>>,
    /// Pairs of curves whose common points were computed (not reused, not apart by boxes).
    pairs_computed: usize,
    /// Per curve, the parameters of its vertices, increasing, and every parameter found on
    /// it with the rank of its vertex there: kept for [`CurveArrangement::build_reusing`],
    /// which places the same points again without comparing them.
    breaks: Vec<Breaks>,
    /// When built from a previous arrangement: per curve and vertex rank on it, the rank on
    /// the previous arrangement's equal curve of the same vertex, when it was one there
    /// (placed by its representation: a point found again). Empty otherwise.
    pub(super) rank_before: Vec<Vec<Option<usize>>>,
    /// Per curve and rank `k` on it, the edge holding its piece from its `k`-th vertex to the
    /// next, and whether the edge runs the same way (from `ends[0]` at the `k`-th vertex);
    /// `None` for a piece from a vertex back to itself.
    pub(super) piece_edge: Vec<Vec<Option<(usize, bool)>>>,
}

/// What two curves have in common.
#[derive(Clone, Debug)]
enum Meet {
    /// The same support (a line or conic) under both.
    Overlap,
    /// Crossing or touching points: the parameter on the first curve and on the second.
    Points(Vec<(Algebraic<Q>, Algebraic<Q>)>),
}

/// What defines a curve ([`ParamCurve::key`]): its map and interval.
pub(super) type CurveKey<'a> = (&'a [Poly<Q>; 3], &'a Surd<Q>, &'a Surd<Q>);

/// The curves of a list grouped by key, handed out in order: the `k`-th curve asked for with
/// a key gets the `k`-th curve of the list with that key ([`CurveArrangement::index_of`]).
pub(super) struct EqualCurves<'a> {
    group: FxHashMap<CurveKey<'a>, usize>,
    left: Vec<VecDeque<usize>>,
}

impl<'a> EqualCurves<'a> {
    /// The curves of `curves`, none handed out yet.
    pub(super) fn new(curves: &'a [ParamCurve]) -> EqualCurves<'a> {
        let mut equal = EqualCurves {
            group: FxHashMap::default(),
            left: Vec::new(),
        };
        for (k, c) in curves.iter().enumerate() {
            let left = &mut equal.left;
            let g = *equal.group.entry(c.key()).or_insert_with(|| {
                left.push(VecDeque::new());
                left.len() - 1
            });
            equal.left[g].push_back(k);
        }
        equal
    }

    /// The index of the next curve with `key` not handed out yet, if any.
    pub(super) fn take(&mut self, key: CurveKey<'_>) -> Option<usize> {
        let g = *self.group.get(&key)?;
        self.left[g].pop_front()
    }
}

/// One point on one curve: its parameter and its node.
type Event = (Algebraic<Q>, usize);

/// A curve's vertex parameters, increasing, and each parameter found on it (in whatever
/// representation) with its vertex's rank among them.
#[derive(Clone, Debug, Default)]
struct Breaks {
    sorted: Vec<Algebraic<Q>>,
    found: Vec<(Algebraic<Q>, usize)>,
}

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
        CurveArrangement::build_reusing(curves, isolated, options, None)
    }

    /// [`CurveArrangement::build_with`], reusing what `previous` (an arrangement of other
    /// curves, most of them among `curves`) found for the pairs of curves it shares: the
    /// common points of two curves depend on the two alone, so a pair found in `previous` in
    /// the same order is not computed again. The result is the one `build_with` gives, to
    /// the representation of every number; only [`CurveArrangement::pairs_computed`] is lower.
    ///
    /// ```
    /// use penumbra::arrangement::{CurveArrangement, CurveOptions, ParamCurve};
    /// use penumbra::kernel::Point2;
    /// let p = |x, y| Point2::from_i64(x, y);
    /// let s = |a, b| ParamCurve::segment(&a, &b).unwrap();
    /// let old = vec![s(p(0, 0), p(4, 4)), s(p(0, 4), p(4, 0))];
    /// let first = CurveArrangement::build(&old, &[]);
    /// assert_eq!(first.pairs_computed(), 1);
    /// let mut more = old.clone();
    /// more.insert(1, s(p(2, -1), p(2, 5)));
    /// let opts = CurveOptions::default();
    /// let again = CurveArrangement::build_reusing(&more, &[], &opts, Some(&first));
    /// let fresh = CurveArrangement::build(&more, &[]);
    /// assert_eq!(again.pairs_computed(), 2); // the new segment against the two old ones
    /// assert_eq!(fresh.pairs_computed(), 3);
    /// assert_eq!((again.num_vertices(), again.num_edges()), (fresh.num_vertices(), fresh.num_edges()));
    /// ```
    pub fn build_reusing(
        curves: &[ParamCurve],
        isolated: &[Point2<Q>],
        options: &CurveOptions,
        previous: Option<&CurveArrangement>,
    ) -> CurveArrangement {
        let index = previous.map(|prev| prev.index_of(curves));
        let previous = previous.zip(index.as_deref());
        CurveArrangement::build_indexed(curves, isolated, options, previous)
    }

    /// [`CurveArrangement::build_reusing`] with `previous` given with the index there of each
    /// of `curves` ([`CurveArrangement::index_of`]).
    pub(super) fn build_indexed(
        curves: &[ParamCurve],
        isolated: &[Point2<Q>],
        options: &CurveOptions,
        previous: Option<(&CurveArrangement, &[Option<usize>])>,
    ) -> CurveArrangement {
        let n = curves.len();
        let mut nodes = UnionFind::new(0);
        let mut support = UnionFind::new(n);
        let mut ends = Vec::with_capacity(n);
        let mut events: Vec<Vec<Event>> = Vec::with_capacity(n);
        for c in curves {
            let (a, b) = (nodes.add(), nodes.add());
            ends.push([a, b]);
            events.push(vec![(c.0.lo_a.clone(), a), (c.0.hi_a.clone(), b)]);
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
        let mut meets: FxHashMap<(usize, usize), Arc<Meet>> = FxHashMap::default();
        let mut pairs_computed = 0;
        for i in 0..n {
            for j in i + 1..n {
                if apart(&boxes[i], &boxes[j]) {
                    continue;
                }
                let reused = match previous {
                    Some((prev, old)) => match (old[i], old[j]) {
                        (Some(oi), Some(oj)) if oi < oj => Some(prev.meets.get(&(oi, oj))),
                        _ => None,
                    },
                    None => None,
                };
                let meet = match reused {
                    Some(None) => continue, // nothing in common, as found before
                    Some(Some(m)) => m.clone(),
                    None => {
                        pairs_computed += 1;
                        match meet(&curves[i], &curves[j]) {
                            Some(m) => Arc::new(m),
                            None => continue,
                        }
                    }
                };
                match &*meet {
                    Meet::Overlap => {
                        support.union(i, j);
                        overlap_ends(curves, i, j, &ends, &mut events);
                        overlap_ends(curves, j, i, &ends, &mut events);
                    }
                    Meet::Points(points) => {
                        for (alpha, beta) in points {
                            let v = nodes.add();
                            events[i].push((alpha.clone(), v));
                            events[j].push((beta.clone(), v));
                        }
                    }
                }
                meets.insert((i, j), meet);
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
                if !cv.on_support(&hp) {
                    continue;
                }
                let Some(u) = cv.param_of(&hp.clone().map(Surd::rational)) else {
                    continue;
                };
                let ua = Algebraic::from_surd(&u);
                if cv.covers(&ua) {
                    events[k].push((ua, node));
                }
            }
        }
        // sort each curve's points; equal parameters are one vertex
        let mut pieces: Vec<(usize, usize, usize, usize)> = Vec::new(); // (curve, k, a, b)
        let mut sorted: Vec<Vec<Event>> = Vec::with_capacity(n);
        let mut breaks: Vec<Breaks> = Vec::with_capacity(n);
        let mut rank_before: Vec<Vec<Option<usize>>> = Vec::new();
        for (k, evs) in events.into_iter().enumerate() {
            let before = previous.and_then(|(prev, old)| old[k].map(|o| &prev.breaks[o]));
            let mut merged: Vec<Event> = Vec::new();
            let mut found = Vec::with_capacity(evs.len());
            let mut ranks = Vec::new();
            for (rank, (group, old)) in equal_groups(&evs, before).into_iter().enumerate() {
                ranks.push(old);
                let first = group[0];
                for &i in &group[1..] {
                    nodes.union(evs[first].1, evs[i].1);
                }
                merged.push(evs[first].clone());
                found.extend(group.iter().map(|&i| (evs[i].0.clone(), rank)));
            }
            breaks.push(Breaks {
                sorted: merged.iter().map(|(p, _)| p.clone()).collect(),
                found,
            });
            if previous.is_some() {
                rank_before.push(ranks);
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
        let mut vid: FxHashMap<usize, usize> = FxHashMap::default();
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
        let mut seen: FxHashMap<[Q; 2], usize> = FxHashMap::default();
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
        let mut by_key: FxHashMap<(usize, usize, usize), Vec<usize>> = FxHashMap::default();
        let mut piece_edge: Vec<Vec<Option<(usize, bool)>>> = sorted
            .iter()
            .map(|evs| vec![None; evs.len().saturating_sub(1)])
            .collect();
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
            let e = same.unwrap_or(edges.len());
            // a piece from a vertex back to itself has no direction along its edge
            piece_edge[c][k] = (va != vb).then(|| (e, same.is_none_or(|e| edges[e].ends[0] == va)));
            match same {
                Some(e) => edges[e].curves.push(c),
                None => {
                    cands.push(edges.len());
                    edges.push(CurveEdge {
                        ends: [va, vb],
                        curves: vec![c],
                        span: (c, sorted[c][k].0.clone(), sorted[c][k + 1].0.clone()),
                        span_rank: k,
                    });
                    first_piece.push((c, k));
                }
            }
        }
        for e in &mut edges {
            e.curves.sort_unstable();
            e.curves.dedup();
        }
        let mut comp = UnionFind::new(vertices.len());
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
            meets,
            pairs_computed,
            breaks,
            rank_before,
            piece_edge,
        }
    }

    /// Per curve, the number of its vertices (the ranks of [`CurveEdge`]'s span).
    pub(super) fn breaks_len(&self) -> impl Iterator<Item = usize> + '_ {
        self.breaks.iter().map(|b| b.sorted.len())
    }

    /// Pairs of curves whose common points this build computed: not apart by their boxes,
    /// and not reused from a previous arrangement ([`CurveArrangement::build_reusing`]).
    pub fn pairs_computed(&self) -> usize {
        self.pairs_computed
    }

    /// The curves, in the input's order (curve `i` of the input is curve `i` here).
    pub fn curves(&self) -> &[ParamCurve] {
        &self.curves
    }

    /// For each of `curves`, the index of an equal curve of this arrangement (the `k`-th of
    /// equal curves there the `k`-th here), if any.
    pub(super) fn index_of(&self, curves: &[ParamCurve]) -> Vec<Option<usize>> {
        let mut equal = EqualCurves::new(&self.curves);
        curves.iter().map(|c| equal.take(c.key())).collect()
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
            let x = ratio_box(&c.0.h[0], &c.0.h[2], &lo, &hi);
            let y = ratio_box(&c.0.h[1], &c.0.h[2], &lo, &hi);
            if let (Some(x), Some(y)) = (x, y) {
                let b = [x, y];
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

/// The events of one curve in groups of equal parameters, increasing, each group's indices
/// increasing (a stable sort by parameter, equal ones together). `before`: the curve's
/// parameters in a previous arrangement; an event with the same representation as one found
/// there ([`Algebraic::same_repr`]: a point found before) is placed by its vertex's rank
/// without a comparison, the others by binary search among the vertices' parameters, so
/// that only the new points falling between the same two old ones are compared with each
/// other.
///
/// Each group comes with the rank of its vertex among `before`'s when it is one of them.
fn equal_groups(evs: &[Event], before: Option<&Breaks>) -> Vec<(Vec<usize>, Option<usize>)> {
    let mut idx: Vec<usize> = (0..evs.len()).collect();
    let Some(before) = before else {
        idx.sort_by(|&a, &b| evs[a].0.cmp(&evs[b].0));
        let groups = group_by(&idx, |a, b| evs[a].0.cmp(&evs[b].0) == Ordering::Equal);
        return groups.into_iter().map(|g| (g, None)).collect();
    };
    let mut by_repr: FxHashMap<u64, Vec<usize>> = FxHashMap::default();
    for (i, (b, _)) in before.found.iter().enumerate() {
        by_repr.entry(repr_hash(b)).or_default().push(i);
    }
    // 2r + 1: equal to the r-th vertex; 2r: strictly between the (r − 1)-th and the r-th
    let slot: Vec<usize> = evs
        .iter()
        .map(|(p, _)| {
            let known = by_repr.get(&repr_hash(p)).and_then(|is| {
                is.iter()
                    .map(|&i| &before.found[i])
                    .find(|(b, _)| b.same_repr(p))
                    .map(|(_, r)| *r)
            });
            let search = || before.sorted.binary_search_by(|b| b.cmp(p));
            match known.map_or_else(search, Ok) {
                Ok(r) => 2 * r + 1,
                Err(r) => 2 * r,
            }
        })
        .collect();
    let cmp = |a: usize, b: usize| {
        slot[a].cmp(&slot[b]).then_with(|| {
            if slot[a] % 2 == 1 {
                Ordering::Equal
            } else {
                evs[a].0.cmp(&evs[b].0)
            }
        })
    };
    idx.sort_by(|&a, &b| cmp(a, b));
    group_by(&idx, |a, b| cmp(a, b) == Ordering::Equal)
        .into_iter()
        .map(|g| {
            let r = (slot[g[0]] % 2 == 1).then(|| slot[g[0]] / 2);
            (g, r)
        })
        .collect()
}

/// Consecutive runs of `idx` whose first element is `same` as each of the others.
fn group_by(idx: &[usize], same: impl Fn(usize, usize) -> bool) -> Vec<Vec<usize>> {
    let mut out: Vec<Vec<usize>> = Vec::new();
    for &i in idx {
        match out.last_mut() {
            Some(g) if same(g[0], i) => g.push(i),
            _ => out.push(vec![i]),
        }
    }
    out
}

/// A hash of an algebraic number's representation (not of its value: equal numbers with
/// different representations hash apart), for finding a representation met before.
fn repr_hash(a: &Algebraic<Q>) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = crate::hash::FxHasher::default();
    match a {
        Algebraic::Rational(r) => r.hash(&mut h),
        Algebraic::Root { poly, lo, hi } => {
            poly.hash(&mut h);
            lo.hash(&mut h);
            hi.hash(&mut h);
        }
    }
    h.finish()
}

/// What curves `ci` and `cj` have in common (`None`: nothing).
fn meet(ci: &ParamCurve, cj: &ParamCurve) -> Option<Meet> {
    // (primitive: the same roots, integer coefficients for everything that follows)
    let f = ci.implicit_of(cj).primitive();
    if f.is_zero() {
        return Some(Meet::Overlap);
    }
    let ri = Algebraic::real_roots_in(&f, &ci.0.lo_a, &ci.0.hi_a);
    if ri.is_empty() {
        return None;
    }
    let rj = Algebraic::real_roots_in(&cj.implicit_of(ci).primitive(), &cj.0.lo_a, &cj.0.hi_a);
    if rj.is_empty() {
        return None;
    }
    let num = ci.form_along(&cj.0.inv[0]);
    let den = ci.form_along(&cj.0.inv[1]);
    let mut points = Vec::new();
    for alpha in ri {
        let sd = alpha.sign_of(&den);
        if sd == Sign::Zero {
            continue;
        }
        if !ParamCurve::ratio_vs_surd(&alpha, &num, &den, sd, &cj.0.lo, false)
            || !ParamCurve::ratio_vs_surd(&alpha, &num, &den, sd, &cj.0.hi, true)
        {
            continue;
        }
        let beta = match_root(&alpha, &num, &den, &rj);
        points.push((alpha, beta));
    }
    (!points.is_empty()).then_some(Meet::Points(points))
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
    for (k, s) in [&ci.0.lo, &ci.0.hi].into_iter().enumerate() {
        let p = ci.at_surd(s);
        let Some(u) = cj.param_of(&p) else { continue };
        let ua = Algebraic::from_surd(&u);
        if cj.covers(&ua) {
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
    // Refined until the enclosure of N/D over α's interval fits inside one root's isolating
    // interval: u(α) is one of the roots, strictly inside its open interval, and the interval
    // Horner enclosure converges to u(α), so this ends (the number of steps grows with the
    // coordinates' size; no fixed budget, which extreme valid input could exceed).
    let mut a = alpha.clone();
    loop {
        let (lo, hi) = a.bounds();
        if let Some([ul, uh]) = ratio_box(num, den, &lo, &hi) {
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
