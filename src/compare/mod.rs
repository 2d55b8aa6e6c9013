//! Comparisons of penumbra's results with independent baselines.
//!
//! * [`ArrangementSummary`]: an arrangement reduced to what two implementations must agree on
//!   (V, E, F, isolated vertices, the exact vertex set with degrees, the edge multiset with
//!   multiplicities, the multiset of face shapes), for ours and — with the `cgal` feature —
//!   CGAL's `Arrangement_2`.
//! * [`awg`]: the exact projections of the Atherton–Weiler–Greenberg shadow baseline.
//! * [`Region`]: a planar region reduced to exact area and boundary corners, for comparing our
//!   lit faces with the baseline's polygon set.
//! * `cgal` (feature `cgal`): the calls into the `penumbra-cgal` bridge.

pub mod awg;
#[cfg(feature = "cgal")]
pub mod cgal;

use crate::arrangement::{cmp_points, Arrangement};
use crate::kernel::{orient2d, Point2};
use crate::num::{to_ratio_string, RationalBackend, Sign, Q};
use crate::shadow::ReceiverArrangement;
use std::collections::BTreeMap;

/// The shape of one face of an arrangement, as two implementations can compare it without
/// matching faces: the lengths of its boundary components, in half-edges.
///
/// # Example
/// ```
/// use penumbra::arrangement::Arrangement;
/// use penumbra::compare::{ArrangementSummary, FaceShape};
/// use penumbra::kernel::Point2;
/// use penumbra::num::Q;
/// let p = |x, y| Point2::<Q>::from_i64(x, y);
/// // a triangle: the unbounded face with the triangle as a hole, and the triangle's inside
/// let arr = Arrangement::build(&[[p(0, 0), p(4, 0)], [p(4, 0), p(0, 4)], [p(0, 4), p(0, 0)]], &[]);
/// let s = ArrangementSummary::of(&arr);
/// let shape = |outer, holes: Vec<usize>| FaceShape { outer, holes, isolated: 0 };
/// assert_eq!(s.face_shapes, Some(vec![shape(0, vec![3]), shape(3, vec![])]));
/// ```
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct FaceShape {
    /// Half-edges on the outer boundary (an antenna counts twice); 0 for the unbounded face.
    pub outer: usize,
    /// Half-edges on each hole's boundary, sorted.
    pub holes: Vec<usize>,
    /// Isolated vertices in the face.
    pub isolated: usize,
}

impl FaceShape {
    /// A shape with its holes sorted (the canonical form compared).
    pub fn new(outer: usize, mut holes: Vec<usize>, isolated: usize) -> FaceShape {
        holes.sort_unstable();
        FaceShape {
            outer,
            holes,
            isolated,
        }
    }
}

/// What two arrangement implementations must agree on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArrangementSummary {
    /// Vertices (isolated ones included).
    pub vertices: usize,
    /// Edges.
    pub edges: usize,
    /// Faces, the unbounded face counted.
    pub faces: usize,
    /// Vertices without edges.
    pub isolated_vertices: usize,
    /// Largest edge multiplicity (0 without edges).
    pub max_multiplicity: usize,
    /// Vertex points with degrees, sorted lexicographically.
    pub points: Vec<(Point2<Q>, usize)>,
    /// Edges as (smaller end, larger end, multiplicity), sorted.
    pub edge_list: Vec<(Point2<Q>, Point2<Q>, usize)>,
    /// Every face's shape, sorted; `None` when the source does not give them (peer test data
    /// lists counts and vertices only).
    pub face_shapes: Option<Vec<FaceShape>>,
}

fn fmt_point(p: &Point2<Q>) -> String {
    format!(
        "({}, {})",
        to_ratio_string(&p.coords()[0]),
        to_ratio_string(&p.coords()[1])
    )
}

impl ArrangementSummary {
    /// From vertex points with degrees and edges given by vertex indices with multiplicities.
    pub fn from_parts(
        faces: usize,
        points: Vec<(Point2<Q>, usize)>,
        edges: impl Iterator<Item = (usize, usize, usize)>,
    ) -> ArrangementSummary {
        let mut edge_list: Vec<(Point2<Q>, Point2<Q>, usize)> = edges
            .map(|(u, v, m)| {
                let (a, b) = (points[u].0.clone(), points[v].0.clone());
                if cmp_points(&a, &b).is_gt() {
                    (b, a, m)
                } else {
                    (a, b, m)
                }
            })
            .collect();
        edge_list.sort_by(|x, y| {
            cmp_points(&x.0, &y.0)
                .then_with(|| cmp_points(&x.1, &y.1))
                .then(x.2.cmp(&y.2))
        });
        let mut points = points;
        points.sort_by(|a, b| cmp_points(&a.0, &b.0).then(a.1.cmp(&b.1)));
        ArrangementSummary {
            vertices: points.len(),
            edges: edge_list.len(),
            faces,
            isolated_vertices: points.iter().filter(|p| p.1 == 0).count(),
            max_multiplicity: edge_list.iter().map(|e| e.2).max().unwrap_or(0),
            points,
            edge_list,
            face_shapes: None,
        }
    }

    /// The same summary with the faces' shapes (sorted here).
    pub fn with_face_shapes(mut self, mut shapes: Vec<FaceShape>) -> ArrangementSummary {
        shapes.sort();
        self.face_shapes = Some(shapes);
        self
    }

    /// Our arrangement's summary.
    pub fn of(arr: &Arrangement) -> ArrangementSummary {
        let points = (0..arr.num_vertices())
            .map(|v| (arr.point(v).clone(), arr.degree(v)))
            .collect();
        let edges = (0..arr.num_edges()).map(|e| {
            let (u, v) = arr.edge_endpoints(e);
            (u, v, arr.edge_curves(e).len())
        });
        let shapes = (0..arr.num_faces())
            .map(|f| {
                FaceShape::new(
                    arr.face_outer(f).map_or(0, |c| c.len()),
                    arr.face_holes(f).iter().map(Vec::len).collect(),
                    arr.face_isolated(f).len(),
                )
            })
            .collect();
        ArrangementSummary::from_parts(arr.num_faces(), points, edges).with_face_shapes(shapes)
    }

    /// The counts as a JSON object (`vertices`, `edges`, `faces`, `isolated_vertices`,
    /// `max_multiplicity`).
    pub fn counts_json(&self) -> serde_json::Value {
        serde_json::json!({
            "vertices": self.vertices,
            "edges": self.edges,
            "faces": self.faces,
            "isolated_vertices": self.isolated_vertices,
            "max_multiplicity": self.max_multiplicity,
        })
    }

    /// `None` when identical, else a description of the first difference (`self` is "ours").
    pub fn first_difference(&self, other: &ArrangementSummary) -> Option<String> {
        let c = |s: &ArrangementSummary| {
            (
                s.vertices,
                s.edges,
                s.faces,
                s.isolated_vertices,
                s.max_multiplicity,
            )
        };
        if c(self) != c(other) {
            return Some(format!(
                "counts (V, E, F, isolated, max multiplicity): ours {:?}, other {:?}",
                c(self),
                c(other)
            ));
        }
        for (a, b) in self.points.iter().zip(&other.points) {
            if a != b {
                return Some(format!(
                    "vertex: ours {} of degree {}, other {} of degree {}",
                    fmt_point(&a.0),
                    a.1,
                    fmt_point(&b.0),
                    b.1
                ));
            }
        }
        for (a, b) in self.edge_list.iter().zip(&other.edge_list) {
            if a != b {
                return Some(format!(
                    "edge: ours {}–{} x{}, other {}–{} x{}",
                    fmt_point(&a.0),
                    fmt_point(&a.1),
                    a.2,
                    fmt_point(&b.0),
                    fmt_point(&b.1),
                    b.2
                ));
            }
        }
        if let (Some(a), Some(b)) = (&self.face_shapes, &other.face_shapes) {
            if let Some((x, y)) = a.iter().zip(b).find(|(x, y)| x != y) {
                return Some(format!("face shapes: ours {x:?}, other {y:?}"));
            }
        }
        None
    }
}

/// A bounded planar region reduced to its exact twice-area and its boundary corners: the
/// points where boundary edges meet, except those with exactly two boundary edges that
/// continue straight (collinear degree-2 points are dropped).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Region {
    /// Twice the area (exact).
    pub area2: Q,
    /// Corners, sorted lexicographically.
    pub corners: Vec<Point2<Q>>,
}

impl Region {
    /// From boundary segments (each boundary piece once) and the twice-area.
    pub fn from_boundary(area2: Q, boundary: &[(Point2<Q>, Point2<Q>)]) -> Region {
        type Incidence = BTreeMap<Vec<Q>, (Point2<Q>, Vec<Point2<Q>>)>;
        let mut inc: Incidence = BTreeMap::new();
        for (a, b) in boundary {
            for (p, q) in [(a, b), (b, a)] {
                inc.entry(p.coords().to_vec())
                    .or_insert_with(|| (p.clone(), Vec::new()))
                    .1
                    .push(q.clone());
            }
        }
        let mut corners: Vec<Point2<Q>> = inc
            .into_values()
            .filter(|(p, nb)| !(nb.len() == 2 && orient2d(&nb[0], p, &nb[1]) == Sign::Zero))
            .map(|(p, _)| p)
            .collect();
        corners.sort_by(cmp_points);
        Region { area2, corners }
    }

    /// From rings (outer boundaries counter-clockwise, holes clockwise).
    pub fn from_rings(rings: &[Vec<Point2<Q>>]) -> Region {
        let mut area = Q::from_i64_exact(0);
        let mut boundary = Vec::new();
        for r in rings {
            area += awg::area2(r);
            for i in 0..r.len() {
                boundary.push((r[i].clone(), r[(i + 1) % r.len()].clone()));
            }
        }
        Region::from_boundary(area, &boundary)
    }

    /// The union of the faces of `rec` that see point light `light` (a scene light index);
    /// `None` when the receiver's arrangement is not of rational segments (conic arcs or
    /// irrational ends of a linear light's edges).
    pub fn lit(rec: &ReceiverArrangement, light: usize) -> Option<Region> {
        let arr = rec.arrangement.segments()?;
        let mut lit = vec![false; arr.num_faces()];
        for f in &rec.faces {
            if f.lights_seen.contains(&light) {
                lit[f.face] = true;
            }
        }
        let ring = |vs: Vec<usize>| -> Vec<Point2<Q>> {
            vs.into_iter().map(|v| arr.point(v).clone()).collect()
        };
        let mut area = Q::from_i64_exact(0);
        for f in 1..arr.num_faces() {
            if !lit[f] {
                continue;
            }
            if let Some(o) = arr.face_outer(f) {
                area += awg::area2(&ring(o));
            }
            for h in arr.face_holes(f) {
                area += awg::area2(&ring(h));
            }
        }
        let boundary: Vec<(Point2<Q>, Point2<Q>)> = (0..arr.num_edges())
            .filter(|&e| {
                let (l, r) = arr.edge_faces(e);
                lit[l] != lit[r]
            })
            .map(|e| {
                let (u, v) = arr.edge_endpoints(e);
                (arr.point(u).clone(), arr.point(v).clone())
            })
            .collect();
        Some(Region::from_boundary(area, &boundary))
    }
}
