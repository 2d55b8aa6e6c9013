//! The exact arrangement of 2D segments with rational endpoints (CGAL's `Arrangement_2` with
//! curve data recording which input segments cover each edge).
//!
//! See [`Arrangement`] and `docs/arrangement.md` for semantics, determinism and complexity.
//! Curves with irrational ends and conic arcs: [`CurveArrangement`] (counted exactly, `curves`).
//! Both behind one interface, whatever the curves: [`UnifiedArrangement`] (`unified`).

mod curve_faces;
mod curves;
mod lineage;
mod param_curve;
mod unified;

pub use curve_faces::{CurveFace, CurveFaces, CurveLocation, FaceError};
pub use curves::{CurveArrangement, CurveEdge, CurveOptions, CurveVertex, VertexSite};
pub use lineage::Lineage;
pub use param_curve::{CurveError, ParamCurve};
pub use unified::{FaceRings, Piece, UnifiedArrangement};

use crate::kernel::{orient2d, Point2};
use crate::num::{div_decided, simplest_between, RationalBackend, Sign, Q};
use crate::topology::{FaceId, FaceSpec, HalfEdgeId, PlanarMap, RotationSystem, VertexId};
use std::borrow::Cow;
use std::cmp::Ordering;

/// Where a point lies in an [`Arrangement`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Location {
    /// On the vertex.
    Vertex(VertexId),
    /// In the relative interior of the edge.
    Edge(usize),
    /// In the interior of the face.
    Face(FaceId),
}

/// The exact arrangement of a set of segments and isolated points.
///
/// * Vertices are all segment endpoints, all intersection points (crossings, touchings,
///   endpoints of overlaps) and the isolated points; they are numbered in lexicographic order
///   of their exact coordinates `(x, then y)`.
/// * Edges are the maximal pieces of segments between vertices; overlapping pieces merge and
///   keep the sorted ids of all input segments covering them ([`Arrangement::edge_curves`]).
///   Edges are numbered in lexicographic order of `(first endpoint, second endpoint)`, the
///   first endpoint being the smaller vertex; half-edge `2e` runs from the first to the second
///   endpoint.
/// * Face 0 is the unbounded face; bounded faces are numbered in increasing order of the
///   smallest half-edge id on their outer boundary.
///
/// # Example
/// ```
/// use penumbra::arrangement::{Arrangement, Location};
/// use penumbra::kernel::Point2;
/// use penumbra::num::Q;
/// let p = |x, y| Point2::<Q>::from_i64(x, y);
/// // a square crossed by one of its diagonals, plus a repeated side
/// let segs = [
///     [p(0, 0), p(2, 0)], [p(2, 0), p(2, 2)], [p(2, 2), p(0, 2)], [p(0, 2), p(0, 0)],
///     [p(0, 0), p(2, 2)], [p(2, 0), p(0, 0)],
/// ];
/// let arr = Arrangement::build(&segs, &[p(5, 5)]);
/// assert_eq!((arr.num_vertices(), arr.num_edges(), arr.num_faces()), (5, 5, 3));
/// assert_eq!(arr.edge_endpoints(1), (0, 2)); // (0,0)-(2,0), covered twice
/// assert_eq!(arr.edge_curves(1), &[0, 5]);
/// assert_eq!(arr.locate(&p(5, 5)), Location::Vertex(4));
/// assert_eq!(arr.locate(&p(9, 9)), Location::Face(0));
/// assert!(arr.map().validate().is_ok());
/// ```
#[derive(Clone, Debug)]
pub struct Arrangement {
    map: PlanarMap,
    points: Vec<Point2<Q>>,
    /// Conservative f64 boxes of the vertices: `[xlo, xhi, ylo, yhi]`.
    vbox: Vec<[f64; 4]>,
    edges: Vec<(VertexId, VertexId)>,
    curves: Vec<Vec<u32>>,
    degree: Vec<usize>,
    rotation: Vec<Vec<HalfEdgeId>>,
    xindex: XIndex,
    /// Points given as points (isolated points and zero-length segments) at the build: an
    /// arrangement built without any can be reused ([`Arrangement::build_reusing`]).
    point_inputs: usize,
}

/// A point splitting a segment, with the vertex of the arrangement before at it, if any: an
/// input's end or a vertex before borrowed, a crossing owned (no point is copied before the
/// vertices are formed).
type Split<'a> = (Cow<'a, Point2<Q>>, Option<VertexId>);

/// The order of points that may be vertices of the arrangement before: two of them by their
/// numbers there (the lexicographic order), any other pair by [`cmp_points`].
fn cmp_traced(a: (&Point2<Q>, Option<VertexId>), b: (&Point2<Q>, Option<VertexId>)) -> Ordering {
    match (a.1, b.1) {
        (Some(u), Some(v)) => u.cmp(&v),
        _ => cmp_points(a.0, b.0),
    }
}

/// Lexicographic exact comparison of points (counted as
/// [`Pred::Compare`](crate::num::filter::Pred::Compare)): a coordinate whose doubles differ
/// decides (both backends round monotonically, so different doubles order the exact values
/// the same way), equal doubles that are the points' exact values ([`Point2::is_f64_exact`])
/// are equal coordinates, and only the rest is compared exactly (in the f64 mode the doubles'
/// decisions count as unchecked, equal doubles are still compared exactly). In the exact mode
/// ([`Arithmetic::Exact`](crate::num::filter::Arithmetic::Exact)) every coordinate is
/// compared exactly.
///
/// ```
/// use penumbra::arrangement::cmp_points;
/// use penumbra::kernel::Point2;
/// use penumbra::num::{RationalBackend, Q};
/// use std::cmp::Ordering;
/// let q = |n, d| Q::from_ratio(n, d);
/// // 1/3 and 1/3 + 2^-80 round to the same double: decided exactly
/// let a = Point2::new([q(1, 3), q(0, 1)]);
/// let b = Point2::new([q(1, 3) + q(1, 1 << 40) * q(1, 1 << 40), q(-5, 1)]);
/// assert_eq!(cmp_points(&a, &b), Ordering::Less);
/// assert_eq!(cmp_points(&b, &a), Ordering::Greater);
/// assert_eq!(cmp_points(&a, &a.clone()), Ordering::Equal);
/// ```
pub fn cmp_points(a: &Point2<Q>, b: &Point2<Q>) -> Ordering {
    let (fa, fb) = (a.approx(), b.approx());
    let both_exact = a.is_f64_exact() && b.is_f64_exact();
    crate::num::filter::compare_lex(
        2,
        |i| match fa[i].partial_cmp(&fb[i]) {
            Some(Ordering::Equal) => both_exact.then_some(Ordering::Equal),
            o => o,
        },
        |i| a.coords()[i].cmp_exact(&b.coords()[i]),
    )
}

fn pbox(p: &Point2<Q>) -> [f64; 4] {
    let [x, y] = p.enclose();
    [x.lo(), x.hi(), y.lo(), y.hi()]
}

/// `p` strictly between `a` and `b` in lexicographic order (`a < b`).
fn strictly_between(a: &Point2<Q>, p: &Point2<Q>, b: &Point2<Q>) -> bool {
    cmp_points(a, p) == Ordering::Less && cmp_points(p, b) == Ordering::Less
}

/// The crossing point of the segments `pq` and `rs`, known to cross properly.
fn crossing(p: &Point2<Q>, q: &Point2<Q>, r: &Point2<Q>, s: &Point2<Q>) -> Point2<Q> {
    Point2::new(Q::line_crossing(
        p.coords(),
        q.coords(),
        r.coords(),
        s.coords(),
    ))
}

/// A uniform bucketing of the x-axis holding edges by their conservative x-range.
#[derive(Clone, Debug, Default)]
struct XIndex {
    x0: f64,
    scale: f64,
    k: usize,
    /// Prefix sums of the bucket sizes (`usize`: the sum over all items of the buckets each
    /// spans can exceed `u32` even when the item count does not).
    start: Vec<usize>,
    items: Vec<u32>,
}

impl XIndex {
    fn bucket(&self, x: f64) -> usize {
        let b = ((x - self.x0) * self.scale).floor();
        if b.is_nan() || b < 0.0 {
            0
        } else {
            (b as usize).min(self.k - 1)
        }
    }
    fn new(ranges: &[(f64, f64)], lo: f64, hi: f64) -> XIndex {
        let n = ranges.len();
        let mut k = ((n as f64).sqrt() * 4.0) as usize;
        k = k.clamp(1, n.max(1));
        let w = hi - lo;
        let (x0, scale) = if lo.is_finite() && hi.is_finite() && w > 0.0 && w.is_finite() {
            (lo, k as f64 / w)
        } else {
            k = 1;
            (0.0, 0.0)
        };
        let mut ix = XIndex {
            x0,
            scale,
            k,
            start: vec![0; k + 1],
            items: Vec::new(),
        };
        for &(a, b) in ranges {
            for bk in ix.bucket(a)..=ix.bucket(b) {
                ix.start[bk + 1] += 1;
            }
        }
        for i in 0..k {
            ix.start[i + 1] += ix.start[i];
        }
        let mut fill = ix.start.clone();
        ix.items = vec![0; ix.start[k]];
        for (e, &(a, b)) in ranges.iter().enumerate() {
            for bk in ix.bucket(a)..=ix.bucket(b) {
                ix.items[fill[bk]] = e as u32;
                fill[bk] += 1;
            }
        }
        ix
    }
    /// Every item whose range may meet `[a, b]` (possibly with repetitions).
    fn query(&self, a: f64, b: f64) -> impl Iterator<Item = usize> + '_ {
        let (s, t) = (self.bucket(a), self.bucket(b));
        let lo = self.start[s];
        let hi = self.start[t + 1];
        self.items[lo..hi].iter().map(|&e| e as usize)
    }
}

/// The half of the plane a nonzero direction `t - w` points into: 0 for angles in `[0, π)`,
/// 1 for `[π, 2π)`.
fn half(w: &Point2<Q>, t: &Point2<Q>) -> u8 {
    let (wx, wy) = (&w.coords()[0], &w.coords()[1]);
    let (tx, ty) = (&t.coords()[0], &t.coords()[1]);
    match ty.cmp(wy) {
        Ordering::Greater => 0,
        Ordering::Less => 1,
        Ordering::Equal => {
            if tx > wx {
                0
            } else {
                1
            }
        }
    }
}

/// Counter-clockwise angular order of the directions `a - w` and `b - w` from angle 0.
fn cmp_angle(w: &Point2<Q>, a: &Point2<Q>, b: &Point2<Q>) -> Ordering {
    match half(w, a).cmp(&half(w, b)) {
        Ordering::Equal => match orient2d(w, a, b) {
            Sign::Positive => Ordering::Less,
            Sign::Negative => Ordering::Greater,
            Sign::Zero => Ordering::Equal,
        },
        o => o,
    }
}

impl Arrangement {
    /// Builds the arrangement of `segments` (segment `i` gets curve id `i`; a zero-length
    /// segment counts as an isolated point) and `isolated` points (a point on a segment splits
    /// it, a point on a vertex adds nothing, a point inside a face becomes an isolated vertex).
    pub fn build(segments: &[[Point2<Q>; 2]], isolated: &[Point2<Q>]) -> Arrangement {
        Arrangement::build_reusing(segments, isolated, None)
    }

    /// [`Arrangement::build`], reusing the common points of the pairs of segments that
    /// `previous` holds: when `previous` was built from segments and no points, each of
    /// `segments` that `previous` holds (matched as a multiset) starts from its vertices in
    /// `previous` (its ends and its meetings with the others, as a fresh build finds them: the
    /// same values) — less the meetings with segments `previous` holds and `segments` does
    /// not, found from `previous`'s edges alone — and only the pairs with a segment new to
    /// `previous` are intersected. The result is the same as the fresh build's, numbering
    /// included; with points among `previous`'s inputs it is a fresh build. Inserting a
    /// light's shadow edges into a receiver, or removing them, is this with the receiver's
    /// arrangement before.
    ///
    /// ```
    /// use penumbra::arrangement::Arrangement;
    /// use penumbra::kernel::Point2;
    /// use penumbra::num::Q;
    /// let p = |x, y| Point2::<Q>::from_i64(x, y);
    /// let square = vec![
    ///     [p(0, 0), p(4, 0)], [p(4, 0), p(4, 4)], [p(4, 4), p(0, 4)], [p(0, 4), p(0, 0)],
    /// ];
    /// let before = Arrangement::build(&square, &[]);
    /// let mut more = square.clone();
    /// more.insert(1, [p(0, 0), p(4, 4)]);
    /// let reused = Arrangement::build_reusing(&more, &[], Some(&before));
    /// let fresh = Arrangement::build(&more, &[]);
    /// assert_eq!(reused.points(), fresh.points());
    /// assert_eq!(reused.num_faces(), 3);
    /// assert_eq!((0..5).map(|e| reused.edge_curves(e).to_vec()).collect::<Vec<_>>(),
    ///            (0..5).map(|e| fresh.edge_curves(e).to_vec()).collect::<Vec<_>>());
    /// ```
    pub fn build_reusing(
        segments: &[[Point2<Q>; 2]],
        isolated: &[Point2<Q>],
        previous: Option<&Arrangement>,
    ) -> Arrangement {
        Arrangement::build_traced(segments, isolated, previous).0
    }

    /// [`Arrangement::build_reusing`] from `previous`, with the [`Lineage`] that relates the
    /// two arrangements when `previous` was reused (`None` when it was built from points: a
    /// fresh build, whose vertices and curves are not traced).
    ///
    /// ```
    /// use penumbra::arrangement::Arrangement;
    /// use penumbra::kernel::Point2;
    /// use penumbra::num::Q;
    /// let p = |x, y| Point2::<Q>::from_i64(x, y);
    /// let square = vec![
    ///     [p(0, 0), p(4, 0)], [p(4, 0), p(4, 4)], [p(4, 4), p(0, 4)], [p(0, 4), p(0, 0)],
    /// ];
    /// let before = Arrangement::build(&square, &[]);
    /// let mut more = square.clone();
    /// more.push([p(0, 0), p(4, 4)]); // a diagonal splits the square's face in two
    /// let (after, lineage) = Arrangement::build_with_lineage(&more, &[], &before);
    /// let lineage = lineage.expect("built from segments: reused");
    /// assert_eq!(lineage.vertex_before(0), Some(0));
    /// assert_eq!(lineage.curve_before(4), None); // the diagonal is new
    /// // both triangles lie in the square's one bounded face
    /// assert_eq!(lineage.faces_before(&after, &before), vec![vec![0], vec![1], vec![1]]);
    /// ```
    pub fn build_with_lineage(
        segments: &[[Point2<Q>; 2]],
        isolated: &[Point2<Q>],
        previous: &Arrangement,
    ) -> (Arrangement, Option<Lineage>) {
        Arrangement::build_traced(segments, isolated, Some(previous))
    }

    /// [`Arrangement::build_reusing`], with the faces of `previous` each face lies in or
    /// holds ([`Lineage::faces_before`]) when `previous` was reused.
    pub(crate) fn build_tracing(
        segments: &[[Point2<Q>; 2]],
        isolated: &[Point2<Q>],
        previous: Option<&Arrangement>,
    ) -> (Arrangement, Option<Vec<Vec<FaceId>>>) {
        let (arr, lineage) = Arrangement::build_traced(segments, isolated, previous);
        let links = lineage.zip(previous).map(|(l, p)| l.faces_before(&arr, p));
        (arr, links)
    }

    /// [`Arrangement::build_reusing`], with the lineage when `previous` was reused.
    fn build_traced(
        segments: &[[Point2<Q>; 2]],
        isolated: &[Point2<Q>],
        previous: Option<&Arrangement>,
    ) -> (Arrangement, Option<Lineage>) {
        // 1. normalised segments (a < b) and isolated points
        let mut seg: Vec<(Point2<Q>, Point2<Q>, u32)> = Vec::with_capacity(segments.len());
        let mut pts: Vec<Point2<Q>> = isolated.to_vec();
        for (i, s) in segments.iter().enumerate() {
            match cmp_points(&s[0], &s[1]) {
                Ordering::Equal => pts.push(s[0].clone()),
                Ordering::Less => seg.push((s[0].clone(), s[1].clone(), i as u32)),
                Ordering::Greater => seg.push((s[1].clone(), s[0].clone(), i as u32)),
            }
        }
        let ns = seg.len();
        // 2. conservative boxes; items 0..ns are segments, ns.. points
        let mut boxes: Vec<[f64; 4]> = Vec::with_capacity(ns + pts.len());
        for (a, b, _) in &seg {
            let (ba, bb) = (pbox(a), pbox(b));
            boxes.push([ba[0], bb[1], ba[2].min(bb[2]), ba[3].max(bb[3])]);
        }
        boxes.extend(pts.iter().map(pbox));
        // 3. split points of every segment, from candidate pairs (sweep over x-intervals);
        // a segment `previous` holds starts from its vertices there
        let reused = previous.and_then(|p| p.curves_of(&seg).map(|(old, on)| (p, old, on)));
        // each split point with the vertex of `previous` it is, when it is one
        let mut splits: Vec<Vec<Split>> = seg
            .iter()
            .enumerate()
            .map(|(i, (a, b, _))| {
                let before = reused.as_ref().and_then(|(p, old, on)| {
                    old[i].map(|c| {
                        on[c as usize]
                            .iter()
                            .map(|&v| (Cow::Borrowed(&p.points[v]), Some(v)))
                            .collect()
                    })
                });
                before.unwrap_or_else(|| vec![(Cow::Borrowed(a), None), (Cow::Borrowed(b), None)])
            })
            .collect();
        let known = |i: usize| reused.as_ref().is_some_and(|(_, old, _)| old[i].is_some());
        let mut order: Vec<usize> = (0..boxes.len()).collect();
        order.sort_by(|&i, &j| boxes[i][0].total_cmp(&boxes[j][0]));
        for (oi, &i) in order.iter().enumerate() {
            let bi = boxes[i];
            for &j in &order[oi + 1..] {
                let bj = boxes[j];
                if bj[0] > bi[1] {
                    break;
                }
                if bj[2] > bi[3] || bj[3] < bi[2] {
                    continue;
                }
                match (i < ns, j < ns) {
                    (true, true) if known(i) && known(j) => {}
                    (true, true) => Self::intersect(&seg, &mut splits, i, j),
                    (true, false) => Self::point_on(&seg, &mut splits, i, &pts[j - ns]),
                    (false, true) => Self::point_on(&seg, &mut splits, j, &pts[i - ns]),
                    (false, false) => {}
                }
            }
        }
        // points that are vertices of `previous` are ordered by their numbers there
        let cmp_split = |a: &Split, b: &Split| cmp_traced((&*a.0, a.1), (&*b.0, b.1));
        for s in splits.iter_mut() {
            s.sort_by(cmp_split);
            s.dedup_by(|a, b| {
                let same = cmp_split(a, b) == Ordering::Equal;
                if same && b.1.is_none() {
                    b.1 = a.1; // the point kept is the vertex of `previous` the other was
                }
                same
            });
        }
        // 4. vertices: every occurrence sorted, equal points merged
        let mut occ: Vec<(u32, u32)> = Vec::new(); // (segment or ns + point index, position)
        for (i, s) in splits.iter().enumerate() {
            occ.extend((0..s.len()).map(|k| (i as u32, k as u32)));
        }
        occ.extend((0..pts.len()).map(|k| ((ns + k) as u32, 0)));
        let at = |o: &(u32, u32)| -> (&Point2<Q>, Option<VertexId>) {
            let i = o.0 as usize;
            if i < ns {
                let (p, v) = &splits[i][o.1 as usize];
                (&**p, *v)
            } else {
                (&pts[i - ns], None)
            }
        };
        occ.sort_by(|a, b| cmp_traced(at(a), at(b)));
        let mut vid: Vec<Vec<VertexId>> = splits.iter().map(|s| vec![0; s.len()]).collect();
        let mut points: Vec<Point2<Q>> = Vec::new();
        let mut vertex_before: Vec<Option<VertexId>> = Vec::new();
        for o in &occ {
            let (p, v) = at(o);
            let last = points
                .last()
                .map(|l| (l, *vertex_before.last().expect("paired")));
            if last.is_none_or(|l| cmp_traced(l, (p, v)) != Ordering::Equal) {
                points.push(p.clone());
                vertex_before.push(None);
            }
            if (o.0 as usize) < ns {
                vid[o.0 as usize][o.1 as usize] = points.len() - 1;
                if v.is_some() {
                    *vertex_before.last_mut().expect("pushed") = v;
                }
            }
        }
        drop(occ);
        let lineage = reused.as_ref().map(|(_, old, _)| {
            let mut curve_before = vec![None; segments.len()];
            for (i, (_, _, c)) in seg.iter().enumerate() {
                curve_before[*c as usize] = old[i];
            }
            Lineage::new(vertex_before, curve_before)
        });
        let nv = points.len();
        // 5. edges with their curves
        let mut pieces: Vec<(VertexId, VertexId, u32)> = Vec::new();
        for (i, ids) in vid.iter().enumerate() {
            for w in ids.windows(2) {
                pieces.push((w[0], w[1], seg[i].2));
            }
        }
        pieces.sort_unstable();
        let mut edges: Vec<(VertexId, VertexId)> = Vec::new();
        let mut curves: Vec<Vec<u32>> = Vec::new();
        for (u, v, c) in pieces {
            if edges.last() == Some(&(u, v)) {
                curves.last_mut().expect("edge").push(c);
            } else {
                edges.push((u, v));
                curves.push(vec![c]);
            }
        }
        let ne = edges.len();
        // 6. rotation: outgoing half-edges CCW from angle 0
        let mut rotation: Vec<Vec<HalfEdgeId>> = vec![Vec::new(); nv];
        for (e, &(u, v)) in edges.iter().enumerate() {
            rotation[u].push(2 * e);
            rotation[v].push(2 * e + 1);
        }
        let target = |h: HalfEdgeId| {
            let (u, v) = edges[h / 2];
            if h % 2 == 0 {
                v
            } else {
                u
            }
        };
        for (w, rot) in rotation.iter_mut().enumerate() {
            if rot.len() > 1 {
                rot.sort_by(|&a, &b| cmp_angle(&points[w], &points[target(a)], &points[target(b)]));
            }
        }
        let degree: Vec<usize> = rotation.iter().map(|r| r.len()).collect();
        let rs = RotationSystem::new(nv, &edges, &rotation).expect("consistent rotation system");
        // 7. classify cycles: outer boundaries of bounded faces (CCW) or holes
        let nc = rs.num_cycles();
        let mut min_vertex = vec![usize::MAX; nc];
        for h in 0..2 * ne {
            let c = rs.cycle_of(h);
            min_vertex[c] = min_vertex[c].min(rs.origin(h));
        }
        let mut is_hole = vec![false; nc];
        for h in 0..2 * ne {
            let c = rs.cycle_of(h);
            let v = rs.origin(h);
            if v != min_vertex[c] || is_hole[c] {
                continue;
            }
            let a = rs.origin(rs.prev(h));
            let b = target(h);
            if a == b || orient2d(&points[v], &points[a], &points[b]) == Sign::Positive {
                is_hole[c] = true;
            }
        }
        let mut face_of_cycle = vec![usize::MAX; nc];
        let mut faces = vec![FaceSpec::default()];
        for c in 0..nc {
            if !is_hole[c] {
                face_of_cycle[c] = faces.len();
                faces.push(FaceSpec {
                    outer: Some(c),
                    ..FaceSpec::default()
                });
            }
        }
        // 8. holes and isolated vertices: the face below their lowest vertex
        let vbox: Vec<[f64; 4]> = points.iter().map(pbox).collect();
        let xindex = Self::make_index(&edges, &vbox);
        let mut arr = Arrangement {
            map: RotationSystem::new(0, &[], &[])
                .and_then(|r| r.into_map(vec![FaceSpec::default()]))
                .expect("empty map"),
            points,
            vbox,
            edges,
            curves,
            degree,
            rotation,
            xindex,
            point_inputs: pts.len(),
        };
        let mut holes: Vec<usize> = (0..nc).filter(|&c| is_hole[c]).collect();
        holes.sort_by_key(|&c| min_vertex[c]);
        let mut hole_of: Vec<Option<usize>> = vec![None; nv]; // component min vertex -> cycle
        for &c in &holes {
            hole_of[min_vertex[c]] = Some(c);
        }
        let mut isolated_in: Vec<(FaceId, VertexId)> = Vec::new();
        for v in 0..nv {
            let is_iso = arr.degree[v] == 0;
            if !is_iso && hole_of[v].is_none() {
                continue;
            }
            let f = match arr.ray_down(&arr.points[v].clone()) {
                None => 0,
                Some(g) => {
                    let c = rs.cycle_of(g);
                    let f = face_of_cycle[c];
                    assert!(f != usize::MAX, "hole below an unresolved component");
                    f
                }
            };
            if is_iso {
                isolated_in.push((f, v));
            } else {
                let c = hole_of[v].expect("hole");
                face_of_cycle[c] = f;
                faces[f].holes.push(c);
            }
        }
        for (f, v) in isolated_in {
            faces[f].isolated.push(v);
        }
        for f in faces.iter_mut() {
            f.holes.sort_unstable();
        }
        arr.map = rs.into_map(faces).expect("valid planar map");
        (arr, lineage)
    }

    /// For each of the normalised segments `seg` (`a < b`), the curve of this arrangement that
    /// is the same segment, with the vertices on each curve (increasing), when this arrangement
    /// was built from segments all among them (a multiset) and no points; `None` otherwise.
    #[allow(clippy::type_complexity)]
    fn curves_of(
        &self,
        seg: &[(Point2<Q>, Point2<Q>, u32)],
    ) -> Option<(Vec<Option<u32>>, Vec<Vec<VertexId>>)> {
        if self.point_inputs > 0 {
            return None;
        }
        let mut on: Vec<Vec<VertexId>> = Vec::new();
        for (e, &(u, v)) in self.edges.iter().enumerate() {
            for &c in &self.curves[e] {
                let c = c as usize;
                if c >= on.len() {
                    on.resize(c + 1, Vec::new());
                }
                on[c].extend([u, v]);
            }
        }
        for l in &mut on {
            l.sort_unstable();
            l.dedup();
        }
        // each curve's ends: its least and greatest vertex (vertices are in lexicographic order)
        let mut by_ends: crate::hash::FxHashMap<(VertexId, VertexId), Vec<u32>> =
            crate::hash::FxHashMap::default();
        for (c, vs) in on.iter().enumerate().rev() {
            // a curve id without edges (`?`): not a plain segment input
            let (&lo, &hi) = (vs.first()?, vs.last()?);
            by_ends.entry((lo, hi)).or_default().push(c as u32);
        }
        let find = |p: &Point2<Q>| self.points.binary_search_by(|q| cmp_points(q, p)).ok();
        let mut matched = 0;
        let old: Vec<Option<u32>> = seg
            .iter()
            .map(|(a, b, _)| {
                let c = by_ends.get_mut(&(find(a)?, find(b)?))?.pop()?;
                matched += 1;
                Some(c)
            })
            .collect();
        if matched < on.len() {
            // some old segments are gone: keep on each remaining one only the points a fresh
            // build finds for its pairs with the other remaining ones
            let mut remains = vec![false; on.len()];
            for c in old.iter().flatten() {
                remains[*c as usize] = true;
            }
            self.keep_remaining_splits(&mut on, &remains);
        }
        Some((old, on))
    }

    /// Drops from `on[c]` (the vertices of curve `c`, sorted) of every remaining curve the
    /// vertices that a fresh build of the remaining curves would not split `c` at. A fresh
    /// build splits `c` at its ends, at the ends of the other curves lying on it, and where
    /// another curve crosses or touches it without running along it (`intersect`); among
    /// the vertices of `c` here those are the ends of remaining curves and the vertices with
    /// an edge of another remaining curve that `c` does not cover (a curve running along `c`
    /// through a vertex covers both its edges there, with `c`, unless one of them ends).
    fn keep_remaining_splits(&self, on: &mut [Vec<VertexId>], remains: &[bool]) {
        let nv = self.points.len();
        let mut ends_at: Vec<Vec<u32>> = vec![Vec::new(); nv];
        for (c, vs) in on.iter().enumerate() {
            if remains[c] {
                if let (Some(&lo), Some(&hi)) = (vs.first(), vs.last()) {
                    ends_at[lo].push(c as u32);
                    ends_at[hi].push(c as u32);
                }
            }
        }
        let mut incident: Vec<Vec<usize>> = vec![Vec::new(); nv];
        for (e, &(u, v)) in self.edges.iter().enumerate() {
            incident[u].push(e);
            incident[v].push(e);
        }
        for (c, vs) in on.iter_mut().enumerate() {
            if !remains[c] || vs.len() <= 2 {
                continue;
            }
            let c = c as u32;
            let (lo, hi) = (vs[0], vs[vs.len() - 1]);
            vs.retain(|&v| {
                v == lo
                    || v == hi
                    || ends_at[v].iter().any(|&d| d != c)
                    || incident[v].iter().any(|&e| {
                        let cs = &self.curves[e];
                        !cs.contains(&c) && cs.iter().any(|&d| remains[d as usize])
                    })
            });
        }
    }

    fn make_index(edges: &[(VertexId, VertexId)], vbox: &[[f64; 4]]) -> XIndex {
        let ranges: Vec<(f64, f64)> = edges
            .iter()
            .map(|&(u, v)| (vbox[u][0], vbox[v][1]))
            .collect();
        let lo = vbox.iter().map(|b| b[0]).fold(f64::INFINITY, f64::min);
        let hi = vbox.iter().map(|b| b[1]).fold(f64::NEG_INFINITY, f64::max);
        XIndex::new(&ranges, lo, hi)
    }

    fn intersect<'a>(
        seg: &'a [(Point2<Q>, Point2<Q>, u32)],
        splits: &mut [Vec<Split<'a>>],
        i: usize,
        j: usize,
    ) {
        let (p, q) = (&seg[i].0, &seg[i].1);
        let (r, s) = (&seg[j].0, &seg[j].1);
        let o1 = orient2d(p, q, r);
        let o2 = orient2d(p, q, s);
        if o1 == Sign::Zero && o2 == Sign::Zero {
            // collinear: each endpoint inside the other segment splits it
            for x in [r, s] {
                if strictly_between(p, x, q) {
                    splits[i].push((Cow::Borrowed(x), None));
                }
            }
            for x in [p, q] {
                if strictly_between(r, x, s) {
                    splits[j].push((Cow::Borrowed(x), None));
                }
            }
            return;
        }
        if o1 == o2 {
            return;
        }
        let o3 = orient2d(r, s, p);
        let o4 = orient2d(r, s, q);
        if o3 == o4 {
            return; // both nonzero (not collinear)
        }
        if o1 == Sign::Zero || o2 == Sign::Zero || o3 == Sign::Zero || o4 == Sign::Zero {
            // touching at an endpoint of one of them
            for (x, o) in [(r, o1), (s, o2)] {
                if o == Sign::Zero && strictly_between(p, x, q) {
                    splits[i].push((Cow::Borrowed(x), None));
                }
            }
            for (x, o) in [(p, o3), (q, o4)] {
                if o == Sign::Zero && strictly_between(r, x, s) {
                    splits[j].push((Cow::Borrowed(x), None));
                }
            }
            return;
        }
        let x = crossing(p, q, r, s);
        splits[i].push((Cow::Owned(x.clone()), None));
        splits[j].push((Cow::Owned(x), None));
    }

    fn point_on<'a>(
        seg: &[(Point2<Q>, Point2<Q>, u32)],
        splits: &mut [Vec<Split<'a>>],
        i: usize,
        x: &'a Point2<Q>,
    ) {
        let (p, q) = (&seg[i].0, &seg[i].1);
        if strictly_between(p, x, q) && orient2d(p, q, x) == Sign::Zero {
            splits[i].push((Cow::Borrowed(x), None));
        }
    }

    /// Shoots a ray from `p` straight down. Returns the half-edge whose left face contains the
    /// open segment between `p` and the first edge or vertex hit (`None`: nothing below).
    /// `p` must not lie on an edge (it may be a vertex whose edges all lie to its right or
    /// above-right, like the lowest vertex of a component).
    fn ray_down(&self, p: &Point2<Q>) -> Option<HalfEdgeId> {
        let pb = pbox(p);
        let (px, py) = (&p.coords()[0], &p.coords()[1]);
        // best hit: (y, edge or vertex)
        let mut best: Option<(Q, Result<usize, VertexId>)> = None;
        let mut best_lo = f64::NEG_INFINITY;
        for e in self.xindex.query(pb[0], pb[1]) {
            let (u, v) = self.edges[e];
            let (bu, bv) = (&self.vbox[u], &self.vbox[v]);
            // conservative f64 rejection: x-range, below p, above the best hit so far
            if bu[0] > pb[1] || bv[1] < pb[0] {
                continue;
            }
            if bu[2].min(bv[2]) > pb[3] || bu[3].max(bv[3]) < best_lo {
                continue;
            }
            let (pu, pv) = (&self.points[u], &self.points[v]);
            let (ux, vx) = (&pu.coords()[0], &pv.coords()[0]);
            if px < ux || px > vx {
                continue;
            }
            let hit: (Q, Result<usize, VertexId>) = if ux == vx || px == vx || px == ux {
                // a vertex on the vertical line: the higher endpoint on it below p
                let w = if px == vx { v } else { u };
                let w = if ux == vx { v } else { w };
                let wy = &self.points[w].coords()[1];
                if wy >= py {
                    continue;
                }
                (wy.clone(), Err(w))
            } else {
                match orient2d(pu, pv, p) {
                    Sign::Positive => {}
                    _ => continue,
                }
                let uy = &pu.coords()[1];
                let y = uy.clone()
                    + div_decided(
                        (pv.coords()[1].clone() - uy.clone()) * (px.clone() - ux.clone()),
                        vx.clone() - ux.clone(),
                    );
                (y, Ok(e))
            };
            if best.as_ref().is_none_or(|b| hit.0 > b.0) {
                best_lo = hit.0.enclose().0;
                best = Some(hit);
            }
        }
        match best?.1 {
            Ok(e) => Some(2 * e),
            Err(w) => {
                // the sector at w containing the upward direction: after the last outgoing
                // half-edge with angle < π/2 (dx > 0, dy >= 0), cyclically
                let wp = &self.points[w];
                let rot = &self.rotation[w];
                let below_up = |h: &HalfEdgeId| {
                    let t = &self.points[self.target_of(*h)];
                    t.coords()[0] > wp.coords()[0] && t.coords()[1] >= wp.coords()[1]
                };
                let k = rot.iter().take_while(|h| below_up(h)).count();
                Some(if k == 0 {
                    rot[rot.len() - 1]
                } else {
                    rot[k - 1]
                })
            }
        }
    }

    fn target_of(&self, h: HalfEdgeId) -> VertexId {
        let (u, v) = self.edges[h / 2];
        if h % 2 == 0 {
            v
        } else {
            u
        }
    }

    /// The underlying coordinate-free planar map (half-edge `2e` runs from the first to the
    /// second endpoint of edge `e`; the rotation at every vertex is counter-clockwise from
    /// angle 0).
    pub fn map(&self) -> &PlanarMap {
        &self.map
    }
    /// Number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.points.len()
    }
    /// Number of edges.
    pub fn num_edges(&self) -> usize {
        self.edges.len()
    }
    /// Number of faces, the unbounded face included.
    pub fn num_faces(&self) -> usize {
        self.map.num_faces()
    }
    /// Number of connected components (an isolated vertex counts as one).
    pub fn num_components(&self) -> usize {
        self.map.num_components()
    }
    /// The exact coordinates of vertex `v`.
    pub fn point(&self, v: VertexId) -> &Point2<Q> {
        &self.points[v]
    }
    /// All vertices, in lexicographic order.
    pub fn points(&self) -> &[Point2<Q>] {
        &self.points
    }
    /// The number of edges at `v`.
    pub fn degree(&self, v: VertexId) -> usize {
        self.degree[v]
    }
    /// The endpoints of edge `e`, the lexicographically smaller first.
    pub fn edge_endpoints(&self, e: usize) -> (VertexId, VertexId) {
        self.edges[e]
    }
    /// The sorted ids of the input segments covering edge `e` (its multiplicity is the length).
    pub fn edge_curves(&self, e: usize) -> &[u32] {
        &self.curves[e]
    }
    /// The faces `(left, right)` of edge `e` directed from its first to its second endpoint.
    pub fn edge_faces(&self, e: usize) -> (FaceId, FaceId) {
        (self.map.face(2 * e), self.map.face(2 * e + 1))
    }
    /// The outer boundary of `f` as a counter-clockwise vertex cycle (starting at the origin
    /// of its smallest half-edge); `None` for the unbounded face.
    pub fn face_outer(&self, f: FaceId) -> Option<Vec<VertexId>> {
        let h = self.map.outer(f)?;
        Some(self.map.cycle(h).map(|g| self.map.origin(g)).collect())
    }
    /// The inner boundaries of `f`, each a clockwise vertex cycle.
    pub fn face_holes(&self, f: FaceId) -> Vec<Vec<VertexId>> {
        self.map
            .holes(f)
            .iter()
            .map(|&h| self.map.cycle(h).map(|g| self.map.origin(g)).collect())
            .collect()
    }
    /// The isolated vertices inside `f`, sorted.
    pub fn face_isolated(&self, f: FaceId) -> &[VertexId] {
        self.map.isolated(f)
    }
    /// All edges on the boundary of `f` (outer and holes), sorted, without repetitions.
    pub fn face_edges(&self, f: FaceId) -> Vec<usize> {
        let mut es: Vec<usize> = self
            .map
            .outer(f)
            .iter()
            .chain(self.map.holes(f).iter())
            .flat_map(|&h| self.map.cycle(h).map(|g| g / 2))
            .collect();
        es.sort_unstable();
        es.dedup();
        es
    }

    /// An exact point strictly inside face `f` (deterministic), with short coordinates: on the
    /// first boundary edge of `f`, the point `m` whose x (y for a vertical edge) is the
    /// simplest rational between the edge's ends' ([`simplest_between`]); then along the
    /// axis-parallel ray from `m` into `f`, the simplest rational short of the nearest point of
    /// `f`'s own boundary (its cycles and isolated vertices) met by the ray (or of one unit on,
    /// if there is none). Linear in the size of `f`'s boundary.
    ///
    /// # Example
    /// ```
    /// use penumbra::arrangement::{Arrangement, Location};
    /// use penumbra::kernel::Point2;
    /// use penumbra::num::Q;
    /// let p = |x, y| Point2::<Q>::from_i64(x, y);
    /// let arr = Arrangement::build(&[[p(0, 0), p(4, 0)], [p(4, 0), p(0, 4)], [p(0, 4), p(0, 0)]], &[]);
    /// for f in 0..arr.num_faces() {
    ///     assert_eq!(arr.locate(&arr.sample_point(f)), Location::Face(f));
    /// }
    /// // on the edge from (0, 0) to (4, 0): x = 1, the simplest rational in (0, 4); up from it
    /// // to the hypotenuse at y = 3: y = 1, the simplest in (0, 3)
    /// assert_eq!(arr.sample_point(1), Point2::<Q>::from_i64(1, 1));
    /// ```
    pub fn sample_point(&self, f: FaceId) -> Point2<Q> {
        let h = match self
            .map
            .outer(f)
            .or_else(|| self.map.holes(f).first().copied())
        {
            Some(h) => h,
            None => {
                // no edges at all: right of every (isolated) vertex
                let x = self
                    .points
                    .iter()
                    .map(|p| p.coords()[0].clone())
                    .max()
                    .map_or_else(|| Q::from_i64_exact(0), |x| x + Q::from_i64_exact(1));
                return Point2::new([x, Q::from_i64_exact(0)]);
            }
        };
        let (a, b) = (
            &self.points[self.map.origin(h)],
            &self.points[self.map.target(h)],
        );
        // moving axis k, direction s (+1 / -1): the left of h
        let (k, up) = if a.coords()[0] != b.coords()[0] {
            (1, a.coords()[0] < b.coords()[0]) // vertical ray: up if h runs to the right
        } else {
            (0, a.coords()[1] > b.coords()[1]) // horizontal ray: right if h runs down
        };
        let fx = 1 - k;
        // the point of h's relative interior whose fixed coordinate is the simplest rational
        // between its ends' (short numbers, whatever the size of the ends')
        let between = |u: &Q, v: &Q| {
            if u < v {
                simplest_between(u, v)
            } else {
                simplest_between(v, u)
            }
        };
        let (af, bf) = (&a.coords()[fx], &b.coords()[fx]);
        let mfx = between(af, bf);
        let mut m: [Q; 2] = [Q::from_i64_exact(0), Q::from_i64_exact(0)];
        m[k] = a.coords()[k].clone()
            + (b.coords()[k].clone() - a.coords()[k].clone()) * (mfx.clone() - af.clone())
                / (bf.clone() - af.clone());
        m[fx] = mfx;
        let mf = &m[fx];
        let (mlo, mhi) = mf.enclose();
        let ahead = |t: &Q| if up { t > &m[k] } else { t < &m[k] };
        let mut best: Option<Q> = None;
        let mut consider = |t: Q| {
            if ahead(&t)
                && best
                    .as_ref()
                    .is_none_or(|b| if up { &t < b } else { &t > b })
            {
                best = Some(t);
            }
        };
        let fb = |v: VertexId| (self.vbox[v][2 * fx], self.vbox[v][2 * fx + 1]);
        // Only the face's own boundary can stop the ray before it leaves the face: any path
        // out of `f` crosses `f`'s boundary (outer cycle, holes, isolated vertices).
        for e in self.face_edges(f) {
            let (u, v) = self.edges[e];
            let ((ul, uh), (vl, vh)) = (fb(u), fb(v));
            if ul.min(vl) > mhi || uh.max(vh) < mlo {
                continue;
            }
            let (pu, pv) = (&self.points[u], &self.points[v]);
            let (uf, vf) = (&pu.coords()[fx], &pv.coords()[fx]);
            let (lo, hi) = if uf <= vf { (uf, vf) } else { (vf, uf) };
            if mf < lo || mf > hi {
                continue;
            }
            if uf == vf {
                consider(pu.coords()[k].clone());
                consider(pv.coords()[k].clone());
            } else {
                let uk = &pu.coords()[k];
                let t = uk.clone()
                    + div_decided(
                        (pv.coords()[k].clone() - uk.clone()) * (mf.clone() - uf.clone()),
                        vf.clone() - uf.clone(),
                    );
                consider(t);
            }
        }
        for &v in self.face_isolated(f) {
            if &self.points[v].coords()[fx] == mf {
                consider(self.points[v].coords()[k].clone());
            }
        }
        // the simplest rational strictly between h and what the ray meets first (one unit on
        // if it meets nothing)
        let far = best.unwrap_or_else(|| {
            let one = Q::from_i64_exact(1);
            if up {
                m[k].clone() + one
            } else {
                m[k].clone() - one
            }
        });
        let mut out = m.clone();
        out[k] = between(&m[k], &far);
        Point2::new(out)
    }

    /// Where `p` lies: on a vertex, in an edge's relative interior, or inside a face. Exact.
    ///
    /// # Example
    /// ```
    /// use penumbra::arrangement::{Arrangement, Location};
    /// use penumbra::kernel::Point2;
    /// use penumbra::num::{RationalBackend, Q};
    /// let p = |x, y| Point2::<Q>::from_i64(x, y);
    /// // a square with a square hole
    /// let sq = |a: i64, b: i64| vec![
    ///     [p(a, a), p(b, a)], [p(b, a), p(b, b)], [p(b, b), p(a, b)], [p(a, b), p(a, a)],
    /// ];
    /// let mut segs = sq(0, 6);
    /// segs.extend(sq(2, 4));
    /// let arr = Arrangement::build(&segs, &[]);
    /// assert_eq!(arr.num_faces(), 3);
    /// let Location::Face(ring) = arr.locate(&p(1, 3)) else { panic!() };
    /// // CCW, from the origin of the smallest half-edge (1: from (0,6) down to (0,0))
    /// assert_eq!(arr.face_outer(ring), Some(vec![1, 0, 6, 7]));
    /// assert_eq!(arr.face_holes(ring), vec![vec![2, 3, 5, 4]]); // CW from (2,2)
    /// let third = Point2::<Q>::new([Q::from_ratio(1, 3), Q::from_i64_exact(0)]);
    /// assert!(matches!(arr.locate(&third), Location::Edge(_)));
    /// ```
    pub fn locate(&self, p: &Point2<Q>) -> Location {
        if let Ok(v) = self.points.binary_search_by(|q| cmp_points(q, p)) {
            return Location::Vertex(v);
        }
        let pb = pbox(p);
        for e in self.xindex.query(pb[0], pb[1]) {
            let (u, v) = self.edges[e];
            let (bu, bv) = (&self.vbox[u], &self.vbox[v]);
            if bu[0] > pb[1]
                || bv[1] < pb[0]
                || bu[2].min(bv[2]) > pb[3]
                || bu[3].max(bv[3]) < pb[2]
            {
                continue;
            }
            let (pu, pv) = (&self.points[u], &self.points[v]);
            if strictly_between(pu, p, pv) && orient2d(pu, pv, p) == Sign::Zero {
                return Location::Edge(e);
            }
        }
        match self.ray_down(p) {
            None => Location::Face(0),
            Some(g) => Location::Face(self.map.face(g)),
        }
    }
}
