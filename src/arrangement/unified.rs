//! One arrangement type whatever the curves: [`UnifiedArrangement`] holds segments and conic
//! arcs, rational or `Q(√D)` ends, with overlap multiplicities and the input pieces covering
//! every edge. All-rational segment input takes the fast path ([`Arrangement`], decided in
//! coordinates); anything else is decided in the curves' parameters ([`CurveFaces`]). Callers
//! see one interface: counts, edges with their pieces and faces, exact sample points, face
//! boundaries as exact points (with a proven distance bound on curved boundaries).

use super::curves::EqualCurves;
use super::{Arrangement, CurveFaces, CurveLocation, FaceError, Location, ParamCurve};
use crate::kernel::Point2;
use crate::num::{ExactRing, RationalBackend, Ring, Surd, Q};
use std::collections::BTreeMap;

/// One input of a [`UnifiedArrangement`].
// Pieces are made once per receiver and read in place: the variants' sizes do not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum Piece {
    /// A segment with rational endpoints (the two may coincide: an isolated point).
    Segment([Point2<Q>; 2]),
    /// A segment or conic arc given as a rational map of its parameter ([`ParamCurve`]).
    Curve(ParamCurve),
}

impl Piece {
    /// The piece as a curve of the plane ([`ParamCurve`]); `None` for a segment of length 0
    /// (a point).
    pub fn as_curve(&self) -> Option<ParamCurve> {
        match self {
            Piece::Segment([a, b]) => ParamCurve::segment(a, b).ok().filter(|_| a != b),
            Piece::Curve(c) => Some(c.clone()),
        }
    }

    /// The pieces as curves of the plane, the piece of each curve, and the zero-length
    /// segments as points: the input of the parameter-decided arrangement ([`CurveFaces`]).
    pub fn split(pieces: &[Piece]) -> (Vec<ParamCurve>, Vec<usize>, Vec<Point2<Q>>) {
        let (curves, inputs, points, _) = Piece::split_reusing(pieces, None);
        (curves, inputs, points)
    }

    /// [`Piece::split`], taking a segment's curve from `previous` when it has it (built once,
    /// the same curve), with the index in `previous` of an equal curve for each curve (the
    /// `k`-th of equal curves there for the `k`-th here, as
    /// [`CurveArrangement::index_of`](super::CurveArrangement) finds it; all `None` without
    /// `previous`): one pass over the old curves' keys.
    #[allow(clippy::type_complexity)]
    fn split_reusing(
        pieces: &[Piece],
        previous: Option<&CurveFaces>,
    ) -> (
        Vec<ParamCurve>,
        Vec<usize>,
        Vec<Point2<Q>>,
        Vec<Option<usize>>,
    ) {
        let old: &[ParamCurve] = previous.map_or(&[], |f| f.arrangement().curves());
        let mut equal = EqualCurves::new(old);
        let (mut curves, mut inputs, mut points) = (Vec::new(), Vec::new(), Vec::new());
        let mut index = Vec::new();
        for (i, p) in pieces.iter().enumerate() {
            let (curve, k) = match p {
                Piece::Segment([a, b]) => {
                    let (h, lo, hi) = ParamCurve::segment_map(a, b);
                    match equal.take((&h, &lo, &hi)) {
                        Some(k) => (old[k].clone(), Some(k)),
                        None => match p.as_curve() {
                            Some(c) => (c, None),
                            None => {
                                points.push(a.clone());
                                continue;
                            }
                        },
                    }
                }
                Piece::Curve(c) => (c.clone(), equal.take(c.key())),
            };
            curves.push(curve);
            inputs.push(i);
            index.push(k);
        }
        (curves, inputs, points, index)
    }
}

/// The boundary of a bounded face as exact points: the outer cycle (counter-clockwise) and
/// the holes; every point of the true boundary lies within `bound` (in each coordinate's sum)
/// of the polylines through them, and they within `bound` of it (0 when every edge is a
/// segment with rational ends).
#[derive(Clone, Debug)]
pub struct FaceRings {
    /// The outer boundary.
    pub outer: Vec<[Q; 2]>,
    /// The holes.
    pub holes: Vec<Vec<[Q; 2]>>,
    /// The distance bound (exact).
    pub bound: Q,
}

/// The exact arrangement of [`Piece`]s (module docs). Face 0 is the unbounded face.
///
/// # Example
/// ```
/// use penumbra::arrangement::{CurveLocation, ParamCurve, Piece, UnifiedArrangement};
/// use penumbra::kernel::Point2;
/// use penumbra::num::{Poly, RationalBackend, Surd, Q};
/// let p = |x, y| Point2::<Q>::from_i64(x, y);
/// let q = |v| Q::from_i64_exact(v);
/// let square = [
///     [p(-2, -2), p(2, -2)], [p(2, -2), p(2, 2)], [p(2, 2), p(-2, 2)], [p(-2, 2), p(-2, -2)],
/// ];
/// let mut pieces: Vec<Piece> = square.iter().cloned().map(Piece::Segment).collect();
/// // rational segments only: the fast path
/// let fast = UnifiedArrangement::build(&pieces, &[]).unwrap();
/// assert!(fast.segments().is_some());
/// assert_eq!((fast.num_vertices(), fast.num_edges(), fast.num_faces()), (4, 4, 2));
/// // the unit circle's right half (1 - t² : 2t : 1 + t²), t in [-1, 1], closed by a chord
/// let arc = ParamCurve::new(
///     [Poly::new(vec![q(1), q(0), q(-1)]), Poly::new(vec![q(0), q(2)]), Poly::new(vec![q(1), q(0), q(1)])],
///     Surd::rational(q(-1)),
///     Surd::rational(q(1)),
/// )
/// .unwrap();
/// pieces.push(Piece::Curve(arc));
/// pieces.push(Piece::Segment([p(0, -1), p(0, 1)]));
/// let mixed = UnifiedArrangement::build(&pieces, &[]).unwrap();
/// assert!(mixed.segments().is_none());
/// assert_eq!((mixed.num_vertices(), mixed.num_edges(), mixed.num_faces()), (6, 6, 3));
/// // every face's sample point lies in it; the half disc's edges are pieces 4 and 5
/// for f in 0..3 {
///     assert_eq!(mixed.locate(&mixed.sample_point(f)), CurveLocation::Face(f));
/// }
/// let half_disc = (1..3).find(|&f| mixed.face_edges(f).len() == 2).unwrap();
/// let mut pieces_of: Vec<usize> =
///     mixed.face_edges(half_disc).iter().flat_map(|&e| mixed.edge_pieces(e)).collect();
/// pieces_of.sort();
/// assert_eq!(pieces_of, vec![4, 5]);
/// ```
#[derive(Clone, Debug)]
pub enum UnifiedArrangement {
    /// Every piece a rational segment: the coordinate-decided arrangement (curve `i` is piece
    /// `i`).
    Segments(Box<Arrangement>),
    /// Some conic arc or irrational end: the parameter-decided arrangement with its faces;
    /// `inputs[c]` is the piece of its curve `c` (zero-length segments are isolated points).
    Curves {
        /// The faces.
        faces: Box<CurveFaces>,
        /// The piece of each curve.
        inputs: Vec<usize>,
    },
}

impl UnifiedArrangement {
    /// The arrangement of `pieces` and the points `isolated`.
    pub fn build(
        pieces: &[Piece],
        isolated: &[Point2<Q>],
    ) -> Result<UnifiedArrangement, FaceError> {
        UnifiedArrangement::build_reusing(pieces, isolated, None)
    }

    /// [`UnifiedArrangement::build`], reusing what the curve arrangement `previous` (of other
    /// pieces, most of them among `pieces`) computed for the pairs of curves it shares
    /// ([`CurveFaces::build_reusing`]); the same result. Inserting a light's edges into a
    /// receiver is this with the receiver's arrangement before.
    pub fn build_reusing(
        pieces: &[Piece],
        isolated: &[Point2<Q>],
        previous: Option<&UnifiedArrangement>,
    ) -> Result<UnifiedArrangement, FaceError> {
        Ok(UnifiedArrangement::build_traced(pieces, isolated, previous, false)?.0)
    }

    /// [`UnifiedArrangement::build_reusing`] from `previous`, with, when both are of the
    /// same kind and `previous` was reused, the faces of `previous` each face lies in or
    /// holds ([`Lineage::faces_before`](super::Lineage::faces_before),
    /// [`CurveFaces::build_tracing`]: after pieces were added or removed, not both); `None`
    /// otherwise.
    ///
    /// ```
    /// use penumbra::arrangement::{Piece, UnifiedArrangement};
    /// use penumbra::kernel::Point2;
    /// use penumbra::num::Q;
    /// let p = |x, y| Point2::<Q>::from_i64(x, y);
    /// let square: Vec<Piece> = [(0, 0, 4, 0), (4, 0, 4, 4), (4, 4, 0, 4), (0, 4, 0, 0)]
    ///     .iter()
    ///     .map(|&(a, b, c, d)| Piece::Segment([p(a, b), p(c, d)]))
    ///     .collect();
    /// let before = UnifiedArrangement::build(&square, &[]).unwrap();
    /// let mut cut = square.clone();
    /// cut.push(Piece::Segment([p(0, 0), p(4, 4)]));
    /// let (after, links) = UnifiedArrangement::build_tracing(&cut, &[], &before).unwrap();
    /// assert_eq!(after.num_faces(), 3);
    /// assert_eq!(links, Some(vec![vec![0], vec![1], vec![1]]));
    /// ```
    #[allow(clippy::type_complexity)]
    pub fn build_tracing(
        pieces: &[Piece],
        isolated: &[Point2<Q>],
        previous: &UnifiedArrangement,
    ) -> Result<(UnifiedArrangement, Option<Vec<Vec<usize>>>), FaceError> {
        UnifiedArrangement::build_traced(pieces, isolated, Some(previous), true)
    }

    /// The build from `previous`, with the faces before when `trace` and the two are of the
    /// same kind.
    #[allow(clippy::type_complexity)]
    fn build_traced(
        pieces: &[Piece],
        isolated: &[Point2<Q>],
        previous: Option<&UnifiedArrangement>,
        trace: bool,
    ) -> Result<(UnifiedArrangement, Option<Vec<Vec<usize>>>), FaceError> {
        let segments: Option<Vec<[Point2<Q>; 2]>> = pieces
            .iter()
            .map(|p| match p {
                Piece::Segment(s) => Some(s.clone()),
                Piece::Curve(_) => None,
            })
            .collect();
        if let Some(segs) = segments {
            let prev = previous.and_then(UnifiedArrangement::segments);
            let (arr, links) = if trace {
                Arrangement::build_tracing(&segs, isolated, prev)
            } else {
                (Arrangement::build_reusing(&segs, isolated, prev), None)
            };
            return Ok((UnifiedArrangement::Segments(Box::new(arr)), links));
        }
        let prev = previous.and_then(UnifiedArrangement::curve_faces);
        let (curves, inputs, zero_length, index) = Piece::split_reusing(pieces, prev);
        let mut points = isolated.to_vec();
        points.extend(zero_length);
        let (faces, links) = match prev {
            Some(p) => CurveFaces::build_indexed(&curves, &points, p, index, trace)?,
            None => (CurveFaces::build(&curves, &points)?, None),
        };
        let arr = UnifiedArrangement::Curves {
            faces: Box::new(faces),
            inputs,
        };
        Ok((arr, links))
    }

    /// The fast path's arrangement, when every piece is a rational segment.
    pub fn segments(&self) -> Option<&Arrangement> {
        match self {
            UnifiedArrangement::Segments(a) => Some(a),
            UnifiedArrangement::Curves { .. } => None,
        }
    }

    /// The curve arrangement's faces, when some piece is not a rational segment.
    pub fn curve_faces(&self) -> Option<&CurveFaces> {
        match self {
            UnifiedArrangement::Segments(_) => None,
            UnifiedArrangement::Curves { faces, .. } => Some(faces),
        }
    }

    /// Number of vertices.
    pub fn num_vertices(&self) -> usize {
        match self {
            UnifiedArrangement::Segments(a) => a.num_vertices(),
            UnifiedArrangement::Curves { faces, .. } => faces.arrangement().num_vertices(),
        }
    }

    /// Number of edges.
    pub fn num_edges(&self) -> usize {
        match self {
            UnifiedArrangement::Segments(a) => a.num_edges(),
            UnifiedArrangement::Curves { faces, .. } => faces.arrangement().num_edges(),
        }
    }

    /// Number of faces, the unbounded one (face 0) included.
    pub fn num_faces(&self) -> usize {
        match self {
            UnifiedArrangement::Segments(a) => a.num_faces(),
            UnifiedArrangement::Curves { faces, .. } => faces.num_faces(),
        }
    }

    /// The pieces covering edge `e`, increasing (its multiplicity is their number).
    pub fn edge_pieces(&self, e: usize) -> Vec<usize> {
        match self {
            UnifiedArrangement::Segments(a) => {
                a.edge_curves(e).iter().map(|&c| c as usize).collect()
            }
            UnifiedArrangement::Curves { faces, inputs } => faces.arrangement().edges[e]
                .curves
                .iter()
                .map(|&c| inputs[c])
                .collect(),
        }
    }

    /// The two ends of edge `e` as exact points, in the order of the edge's parameter, when
    /// both lie in quadratic fields: always on a segment (its meets with segments and conic
    /// arcs are roots of quadratics), not always on an arc (two conics meet at roots of a
    /// quartic).
    pub fn edge_ends(&self, e: usize) -> Option<[[Surd<Q>; 2]; 2]> {
        match self {
            UnifiedArrangement::Segments(a) => {
                let (u, v) = a.edge_endpoints(e);
                let s = |p: &Point2<Q>| p.coords().clone().map(Surd::rational);
                Some([s(a.point(u)), s(a.point(v))])
            }
            UnifiedArrangement::Curves { faces, .. } => {
                let arr = faces.arrangement();
                let (c, lo, hi) = &arr.edges[e].span;
                let curve = &arr.curves[*c];
                let at = |t: &crate::num::Algebraic<Q>| -> Option<[Surd<Q>; 2]> {
                    let [x, y, w] = curve.at_surd(&t.to_surd()?);
                    let wi = w.inv()?;
                    Some([x * wi.clone(), y * wi])
                };
                Some([at(lo)?, at(hi)?])
            }
        }
    }

    /// The faces on the two sides of edge `e` (left and right of its first half-edge).
    pub fn edge_faces(&self, e: usize) -> (usize, usize) {
        match self {
            UnifiedArrangement::Segments(a) => a.edge_faces(e),
            UnifiedArrangement::Curves { faces, .. } => (
                faces.face_of_halfedge(2 * e),
                faces.face_of_halfedge(2 * e + 1),
            ),
        }
    }

    /// The faces left and right of edge `e` traversed in a direction along `e`'s line whose
    /// lexicographic sign is `lex` (the sign of its x component, or of its y component when
    /// that is 0), when `e` is straight (a segment's piece covers it); `None` for an arc or a
    /// zero `lex`.
    pub fn edge_faces_along(&self, e: usize, lex: crate::num::Sign) -> Option<(usize, usize)> {
        // on one line, two directions agree iff their lexicographic signs do; an edge of the
        // fast path runs from its lexicographically smaller end, so its sign is positive
        let along = match self {
            UnifiedArrangement::Segments(_) => crate::num::Sign::Positive,
            UnifiedArrangement::Curves { faces, .. } => {
                let d = faces.segment_direction(e)?;
                match d[0].exact_sign() {
                    crate::num::Sign::Zero => d[1].exact_sign(),
                    s => s,
                }
            }
        };
        let (l, r) = self.edge_faces(e);
        match along.times(lex) {
            crate::num::Sign::Positive => Some((l, r)),
            crate::num::Sign::Negative => Some((r, l)),
            crate::num::Sign::Zero => None,
        }
    }

    /// The edges on the boundary of face `f` (outer and holes), increasing, each once.
    pub fn face_edges(&self, f: usize) -> Vec<usize> {
        match self {
            UnifiedArrangement::Segments(a) => a.face_edges(f),
            UnifiedArrangement::Curves { faces, .. } => {
                let face = faces.face(f);
                let mut es: Vec<usize> = face
                    .outer
                    .iter()
                    .chain(face.holes.iter())
                    .flat_map(|&c| faces.cycle(c).iter().map(|h| h / 2))
                    .collect();
                es.sort_unstable();
                es.dedup();
                es
            }
        }
    }

    /// The largest number of pieces covering one edge (0 without edges).
    pub fn max_multiplicity(&self) -> usize {
        (0..self.num_edges())
            .map(|e| self.multiplicity(e))
            .max()
            .unwrap_or(0)
    }

    /// Edges covered by two or more pieces.
    pub fn overlapping_edges(&self) -> usize {
        (0..self.num_edges())
            .filter(|&e| self.multiplicity(e) > 1)
            .count()
    }

    fn multiplicity(&self, e: usize) -> usize {
        match self {
            UnifiedArrangement::Segments(a) => a.edge_curves(e).len(),
            UnifiedArrangement::Curves { faces, .. } => faces.arrangement().edges[e].curves.len(),
        }
    }

    /// Vertex degree → number of vertices of that degree.
    pub fn vertex_degrees(&self) -> BTreeMap<usize, usize> {
        let mut h = BTreeMap::new();
        match self {
            UnifiedArrangement::Segments(a) => {
                for v in 0..a.num_vertices() {
                    *h.entry(a.degree(v)).or_insert(0) += 1;
                }
            }
            UnifiedArrangement::Curves { faces, .. } => {
                for v in &faces.arrangement().vertices {
                    *h.entry(v.degree).or_insert(0) += 1;
                }
            }
        }
        h
    }

    /// Where the point `p` lies: in a face (0 is the unbounded one), on an edge, at a vertex.
    pub fn locate(&self, p: &[Q; 2]) -> CurveLocation {
        match self {
            UnifiedArrangement::Segments(a) => match a.locate(&Point2::new(p.clone())) {
                Location::Face(f) => CurveLocation::Face(f),
                Location::Edge(e) => CurveLocation::OnEdge(e),
                Location::Vertex(v) => CurveLocation::OnVertex(v),
            },
            UnifiedArrangement::Curves { faces, .. } => faces.locate(p),
        }
    }

    /// The bounded face a point of the arrangement's plane belongs to, decided exactly: the
    /// face containing `p`; for `p` on an edge or at a vertex, the least-numbered bounded face
    /// beside it (the faces meeting there see the light alike but for the edge itself). 0 when
    /// `p` lies in no bounded face's closure.
    pub fn face_at(&self, p: &[Q; 2]) -> usize {
        let bounded = |(l, r): (usize, usize)| match (l, r) {
            (0, 0) => None,
            (0, f) | (f, 0) => Some(f),
            (l, r) => Some(l.min(r)),
        };
        match self.locate(p) {
            CurveLocation::Face(f) => f,
            CurveLocation::OnEdge(e) => bounded(self.edge_faces(e)).unwrap_or(0),
            CurveLocation::OnVertex(v) => (0..self.num_edges())
                .filter(|&e| self.edge_vertices(e).contains(&v))
                .filter_map(|e| bounded(self.edge_faces(e)))
                .min()
                .unwrap_or(0),
        }
    }

    /// The end vertices of edge `e`.
    pub fn edge_vertices(&self, e: usize) -> [usize; 2] {
        match self {
            UnifiedArrangement::Segments(a) => {
                let (u, v) = a.edge_endpoints(e);
                [u, v]
            }
            UnifiedArrangement::Curves { faces, .. } => faces.arrangement().edges[e].ends,
        }
    }

    /// An exact rational point strictly inside face `f`.
    pub fn sample_point(&self, f: usize) -> [Q; 2] {
        match self {
            UnifiedArrangement::Segments(a) => a.sample_point(f).coords().clone(),
            UnifiedArrangement::Curves { faces, .. } => faces.sample_point(f),
        }
    }

    /// The boundary of bounded face `f` as exact points: the vertices themselves on the fast
    /// path; polylines within `tolerance` of curved boundaries otherwise
    /// ([`CurveFaces::boundary_points`]). `None` for the unbounded face, or when a curved
    /// boundary would need pieces shorter than `2⁻⁶⁰` of a parameter range.
    pub fn face_rings(&self, f: usize, tolerance: &Q) -> Option<FaceRings> {
        match self {
            UnifiedArrangement::Segments(a) => {
                let ring = |vs: Vec<usize>| -> Vec<[Q; 2]> {
                    vs.iter().map(|&v| a.point(v).coords().clone()).collect()
                };
                Some(FaceRings {
                    outer: ring(a.face_outer(f)?),
                    holes: a.face_holes(f).into_iter().map(ring).collect(),
                    bound: Q::from_i64_exact(0),
                })
            }
            UnifiedArrangement::Curves { faces, .. } => {
                let face = faces.face(f);
                let (outer, mut bound) = faces.boundary_points(face.outer?, tolerance)?;
                let mut holes = Vec::with_capacity(face.holes.len());
                for &c in &face.holes {
                    let (pts, b) = faces.boundary_points(c, tolerance)?;
                    bound = bound.max(b);
                    holes.push(pts);
                }
                Some(FaceRings {
                    outer,
                    holes,
                    bound,
                })
            }
        }
    }
}
