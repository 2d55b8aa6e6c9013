//! CGAL 5.5 (`Exact_predicates_exact_constructions_kernel`) behind a plain-data bridge, for
//! comparing penumbra against CGAL. Nothing here knows penumbra: rationals go in and come out
//! as decimal strings `"p"` or `"p/q"` (outputs are canonical: lowest terms, `q > 0`, always
//! written `p/q`), everything else is integers.
//!
//! Every call returns `Result`: a C++ exception — a failed CGAL precondition (CGAL is compiled
//! with its assertions on, so preconditions throw `CGAL::Precondition_exception`), an
//! unparsable number, a rejected input — arrives as `Err` with the exception's message; it
//! never aborts the process.
//!
//! * [`arrange_segments`]: `Arrangement_2` of `Arr_segment_traits_2<Epeck>` with curve data
//!   counting multiplicities (overlapping curves add), built by aggregate `insert` of all
//!   segments and `insert_point` of the isolated points.
//! * [`arrange_conics`]: `Arrangement_2` of `Arr_conic_traits_2` (CORE's exact algebraic
//!   numbers; CGAL 5.5's `Curve_2` constructor from coefficients, orientation and ends) with
//!   the same multiplicity data; arc ends given exactly as quadratic surds, vertices returned
//!   as enclosing double intervals.
//! * [`lit_region`]: the Atherton–Weiler–Greenberg baseline on one receiver — the receiver
//!   polygon minus the union of the given occluder polygons, in a `Polygon_set_2<Epeck>`
//!   (`join` of all occluders, `intersection` with the receiver, receiver `difference` that).

/// A rational given or returned as a string (`"p"` or `"p/q"`).
pub type RatStr = String;

#[cxx::bridge(namespace = "penumbra_cgal")]
mod ffi {
    /// Flat result of an arrangement construction.
    struct ArrangementOut {
        vertices: usize,
        edges: usize,
        faces: usize,
        isolated: usize,
        /// Per vertex: x numerator, x denominator, y numerator, y denominator.
        coords: Vec<String>,
        /// Per vertex: its degree (number of incident edges).
        degrees: Vec<usize>,
        /// Per edge: the indices of its two end vertices.
        edge_ends: Vec<usize>,
        /// Per edge: the number of input curves covering it.
        multiplicity: Vec<usize>,
        /// Per face: outer boundary length in halfedges (0: unbounded), number of holes, each
        /// hole's length, number of isolated vertices.
        face_shapes: Vec<usize>,
    }

    /// Flat result of a conic-arc arrangement.
    struct ConicArrangementOut {
        vertices: usize,
        edges: usize,
        faces: usize,
        isolated: usize,
        /// Per vertex: x_lo, x_hi, y_lo, y_hi (doubles enclosing the exact coordinates: CORE's
        /// intervals widened by two ulps each way, see conic.cc).
        boxes: Vec<f64>,
        /// Per vertex: its degree.
        degrees: Vec<usize>,
        /// Per edge: the indices of its two end vertices.
        edge_ends: Vec<usize>,
        /// Per edge: the number of input arcs covering it.
        multiplicity: Vec<usize>,
        /// Per face: outer boundary length in halfedges (0: unbounded), number of holes, each
        /// hole's length, number of isolated vertices.
        face_shapes: Vec<usize>,
    }

    /// Flat list of polygons with holes: rings of `"p/q"` coordinates (x, y, x, y, ...).
    struct PolygonsOut {
        coords: Vec<String>,
        /// Number of vertices of each ring.
        ring_sizes: Vec<usize>,
        /// Whether the ring is a hole of the last outer ring before it.
        ring_is_hole: Vec<bool>,
    }

    unsafe extern "C++" {
        include!("bridge.h");

        fn cgal_arrange_segments(
            segments: &Vec<String>,
            points: &Vec<String>,
        ) -> Result<ArrangementOut>;

        fn cgal_arrange_conics(arcs: &Vec<String>) -> Result<ConicArrangementOut>;

        fn cgal_lit_region(
            receiver: &Vec<String>,
            occluders: &Vec<String>,
            occluder_sizes: &Vec<usize>,
        ) -> Result<PolygonsOut>;
    }
}

/// An exact point: `(x, y)` as canonical `"p/q"` strings.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PointStr {
    /// `"p/q"`.
    pub x: RatStr,
    /// `"p/q"`.
    pub y: RatStr,
}

/// A vertex of CGAL's arrangement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Vertex {
    /// Its exact coordinates.
    pub point: PointStr,
    /// Number of incident edges (0 for an isolated vertex).
    pub degree: usize,
}

/// An edge of CGAL's arrangement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Edge {
    /// Indices into [`ArrangementResult::vertices`].
    pub ends: [usize; 2],
    /// Number of input segments covering it.
    pub multiplicity: usize,
}

/// CGAL's arrangement of segments and isolated points.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ArrangementResult {
    /// `number_of_vertices()` (isolated vertices included).
    pub num_vertices: usize,
    /// `number_of_edges()`.
    pub num_edges: usize,
    /// `number_of_faces()`, the unbounded face counted.
    pub num_faces: usize,
    /// `number_of_isolated_vertices()`.
    pub num_isolated: usize,
    /// Every vertex, in CGAL's iteration order.
    pub vertices: Vec<Vertex>,
    /// Every edge, in CGAL's iteration order.
    pub edges: Vec<Edge>,
    /// Every face's shape, in CGAL's iteration order.
    pub faces: Vec<FaceShape>,
}

/// A C++ exception (CGAL precondition, parse error, rejected input) as a Rust error.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CgalError(pub String);

impl std::fmt::Display for CgalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "CGAL: {}", self.0)
    }
}

impl std::error::Error for CgalError {}

impl From<cxx::Exception> for CgalError {
    fn from(e: cxx::Exception) -> Self {
        CgalError(e.what().to_string())
    }
}

fn check_rational(s: &str) -> Result<(), CgalError> {
    let ok_int = |t: &str| {
        let t = t.strip_prefix('-').unwrap_or(t);
        !t.is_empty() && t.bytes().all(|b| b.is_ascii_digit())
    };
    let ok = match s.split_once('/') {
        Some((n, d)) => {
            ok_int(n)
                && !d.is_empty()
                && d.bytes().all(|b| b.is_ascii_digit())
                && d.bytes().any(|b| b != b'0')
        }
        None => ok_int(s),
    };
    if ok {
        Ok(())
    } else {
        Err(CgalError(format!("not a rational \"p\" or \"p/q\": {s:?}")))
    }
}

fn flatten<'a>(pts: impl Iterator<Item = &'a PointStr>) -> Result<Vec<String>, CgalError> {
    let mut v = Vec::new();
    for p in pts {
        check_rational(&p.x)?;
        check_rational(&p.y)?;
        v.push(p.x.clone());
        v.push(p.y.clone());
    }
    Ok(v)
}

/// The shape of one face of CGAL's arrangement: how long its boundary components are.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct FaceShape {
    /// Halfedges on the outer boundary (an antenna counts twice); 0 for the unbounded face.
    pub outer: usize,
    /// Halfedges on each hole's boundary, in CGAL's order.
    pub holes: Vec<usize>,
    /// Isolated vertices in the face.
    pub isolated: usize,
}

/// Face shapes from the bridge's flat list (`outer, #holes, hole lengths..., #isolated` per
/// face); `None` if the list is malformed or does not hold `faces` faces.
fn face_shapes(flat: &[usize], faces: usize) -> Option<Vec<FaceShape>> {
    let mut out = Vec::with_capacity(faces);
    let mut k = 0;
    while k < flat.len() {
        let outer = *flat.get(k)?;
        let nh = *flat.get(k + 1)?;
        let holes = flat.get(k + 2..k + 2 + nh)?.to_vec();
        let isolated = *flat.get(k + 2 + nh)?;
        out.push(FaceShape {
            outer,
            holes,
            isolated,
        });
        k += 3 + nh;
    }
    (out.len() == faces).then_some(out)
}

/// Edges from the bridge's flat lists: end vertex pairs and multiplicities.
fn edges(ends: &[usize], multiplicity: &[usize]) -> Vec<Edge> {
    multiplicity
        .iter()
        .enumerate()
        .map(|(e, &m)| Edge {
            ends: [ends[2 * e], ends[2 * e + 1]],
            multiplicity: m,
        })
        .collect()
}

/// CGAL's arrangement of `segments` (endpoints must differ; a zero-length segment is an
/// error) and isolated `points`.
pub fn arrange_segments(
    segments: &[[PointStr; 2]],
    points: &[PointStr],
) -> Result<ArrangementResult, CgalError> {
    let segs = flatten(segments.iter().flatten())?;
    let pts = flatten(points.iter())?;
    let out = ffi::cgal_arrange_segments(&segs, &pts)?;
    let n = out.degrees.len();
    if out.coords.len() != 4 * n
        || out.edge_ends.len() != 2 * out.multiplicity.len()
        || n != out.vertices
        || out.multiplicity.len() != out.edges
    {
        return Err(CgalError("malformed arrangement output".into()));
    }
    let faces = face_shapes(&out.face_shapes, out.faces)
        .ok_or_else(|| CgalError("malformed arrangement output (faces)".into()))?;
    let vertices = (0..n)
        .map(|i| Vertex {
            point: PointStr {
                x: format!("{}/{}", out.coords[4 * i], out.coords[4 * i + 1]),
                y: format!("{}/{}", out.coords[4 * i + 2], out.coords[4 * i + 3]),
            },
            degree: out.degrees[i],
        })
        .collect();
    let edges = edges(&out.edge_ends, &out.multiplicity);
    Ok(ArrangementResult {
        num_vertices: out.vertices,
        num_edges: out.edges,
        num_faces: out.faces,
        num_isolated: out.isolated,
        vertices,
        edges,
        faces,
    })
}

/// `a + b·√d` with rational `a`, `b`, `d >= 0` (canonical or plain `"p"`/`"p/q"` strings).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SurdStr {
    /// Rational part.
    pub a: RatStr,
    /// Coefficient of the root.
    pub b: RatStr,
    /// Radicand.
    pub d: RatStr,
}

/// A conic arc `r x² + s y² + t xy + u x + v y + w = 0` from `source` to `target`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ConicArcStr {
    /// `[r, s, t, u, v, w]`.
    pub coeffs: [RatStr; 6],
    /// 1 counterclockwise, −1 clockwise, 0 a segment (`r = s = t = 0`).
    pub orientation: i32,
    /// `[x, y]` of the source.
    pub source: [SurdStr; 2],
    /// `[x, y]` of the target.
    pub target: [SurdStr; 2],
}

/// A vertex of CGAL's conic arrangement.
#[derive(Clone, Debug, PartialEq)]
pub struct ConicVertex {
    /// `[[x_lo, x_hi], [y_lo, y_hi]]`: doubles enclosing the exact coordinates.
    pub bounds: [[f64; 2]; 2],
    /// Number of incident edges.
    pub degree: usize,
}

/// CGAL's arrangement of conic arcs.
#[derive(Clone, Debug, PartialEq)]
pub struct ConicArrangementResult {
    /// `number_of_vertices()`.
    pub num_vertices: usize,
    /// `number_of_edges()`.
    pub num_edges: usize,
    /// `number_of_faces()`, the unbounded face counted.
    pub num_faces: usize,
    /// `number_of_isolated_vertices()`.
    pub num_isolated: usize,
    /// Every vertex, in CGAL's iteration order.
    pub vertices: Vec<ConicVertex>,
    /// Every edge (indices into `vertices`, multiplicity), in CGAL's iteration order.
    pub edges: Vec<Edge>,
    /// Every face's shape, in CGAL's iteration order.
    pub faces: Vec<FaceShape>,
}

/// CGAL's arrangement of conic arcs (each end must lie exactly on its conic, and hyperbolic
/// or parabolic arcs be bounded; otherwise `Err`).
pub fn arrange_conics(arcs: &[ConicArcStr]) -> Result<ConicArrangementResult, CgalError> {
    let mut flat = Vec::with_capacity(19 * arcs.len());
    for a in arcs {
        for c in &a.coeffs {
            check_rational(c)?;
            flat.push(c.clone());
        }
        if !(-1..=1).contains(&a.orientation) {
            return Err(CgalError(format!("orientation {}", a.orientation)));
        }
        flat.push(a.orientation.to_string());
        for s in a.source.iter().chain(&a.target) {
            for x in [&s.a, &s.b, &s.d] {
                check_rational(x)?;
                flat.push(x.clone());
            }
        }
    }
    let out = ffi::cgal_arrange_conics(&flat)?;
    let n = out.degrees.len();
    if out.boxes.len() != 4 * n
        || out.edge_ends.len() != 2 * out.multiplicity.len()
        || n != out.vertices
        || out.multiplicity.len() != out.edges
    {
        return Err(CgalError("malformed conic arrangement output".into()));
    }
    let faces = face_shapes(&out.face_shapes, out.faces)
        .ok_or_else(|| CgalError("malformed conic arrangement output (faces)".into()))?;
    let vertices = (0..n)
        .map(|i| ConicVertex {
            bounds: [
                [out.boxes[4 * i], out.boxes[4 * i + 1]],
                [out.boxes[4 * i + 2], out.boxes[4 * i + 3]],
            ],
            degree: out.degrees[i],
        })
        .collect();
    let edges = edges(&out.edge_ends, &out.multiplicity);
    Ok(ConicArrangementResult {
        num_vertices: out.vertices,
        num_edges: out.edges,
        num_faces: out.faces,
        num_isolated: out.isolated,
        vertices,
        edges,
        faces,
    })
}

/// A polygon with holes: the outer boundary (counter-clockwise) and the holes (clockwise).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PolygonWithHoles {
    /// Outer boundary.
    pub outer: Vec<PointStr>,
    /// Holes.
    pub holes: Vec<Vec<PointStr>>,
}

/// `receiver` minus the union of `occluders`, by CGAL's `Polygon_set_2<Epeck>`. Every polygon
/// must be simple and counter-clockwise (CGAL's precondition; a violation is an `Err`).
pub fn lit_region(
    receiver: &[PointStr],
    occluders: &[Vec<PointStr>],
) -> Result<Vec<PolygonWithHoles>, CgalError> {
    let r = flatten(receiver.iter())?;
    let o = flatten(occluders.iter().flatten())?;
    let sizes: Vec<usize> = occluders.iter().map(Vec::len).collect();
    let out = ffi::cgal_lit_region(&r, &o, &sizes)?;
    let mut res: Vec<PolygonWithHoles> = Vec::new();
    let mut at = 0;
    for (k, &n) in out.ring_sizes.iter().enumerate() {
        let ring: Vec<PointStr> = (0..n)
            .map(|i| PointStr {
                x: out.coords[at + 2 * i].clone(),
                y: out.coords[at + 2 * i + 1].clone(),
            })
            .collect();
        at += 2 * n;
        if out.ring_is_hole[k] {
            res.last_mut()
                .ok_or_else(|| CgalError("hole before outer boundary".into()))?
                .holes
                .push(ring);
        } else {
            res.push(PolygonWithHoles {
                outer: ring,
                holes: Vec::new(),
            });
        }
    }
    Ok(res)
}

#[cfg(test)]
mod tests {
    use super::*;
    fn p(x: &str, y: &str) -> PointStr {
        PointStr {
            x: x.into(),
            y: y.into(),
        }
    }

    #[test]
    fn cross() {
        let a = arrange_segments(
            &[[p("0", "0"), p("2", "2")], [p("0", "2"), p("2", "0")]],
            &[p("5", "1/2")],
        )
        .unwrap();
        assert_eq!(
            (a.num_vertices, a.num_edges, a.num_faces, a.num_isolated),
            (6, 4, 1, 1)
        );
        assert!(a
            .vertices
            .iter()
            .any(|v| v.point == p("1/1", "1/1") && v.degree == 4));
        // by hand: the one (unbounded) face has the cross as a hole, its four edges walked
        // both ways, and the point inside it
        assert_eq!(
            a.faces,
            vec![FaceShape {
                outer: 0,
                holes: vec![8],
                isolated: 1
            }]
        );
    }

    fn rat(v: &str) -> SurdStr {
        SurdStr {
            a: v.into(),
            b: "0".into(),
            d: "0".into(),
        }
    }

    #[test]
    fn a_unit_circle_of_two_arcs_and_a_diameter() {
        // x² + y² − 1 = 0: right half counterclockwise from (0, −1) to (0, 1), left half
        // counterclockwise from (0, 1) to (0, −1); the diameter y = 0 from (−2, 0) to (2, 0)
        let circle = |src: (&str, &str), tgt: (&str, &str)| ConicArcStr {
            coeffs: ["1", "1", "0", "0", "0", "-1"].map(String::from),
            orientation: 1,
            source: [rat(src.0), rat(src.1)],
            target: [rat(tgt.0), rat(tgt.1)],
        };
        let diameter = ConicArcStr {
            coeffs: ["0", "0", "0", "0", "1", "0"].map(String::from),
            orientation: 0,
            source: [rat("-2"), rat("0")],
            target: [rat("2"), rat("0")],
        };
        let a = arrange_conics(&[
            circle(("0", "-1"), ("0", "1")),
            circle(("0", "1"), ("0", "-1")),
            diameter,
        ])
        .unwrap();
        assert_eq!((a.num_vertices, a.num_edges, a.num_faces), (6, 7, 3));
        // by hand: two half-disks, each bounded by two quarter arcs and the middle piece of the
        // diameter (3 halfedges); the unbounded face's one hole runs round the four quarter
        // arcs and up and down the two outer pieces of the diameter (4 + 2·2 halfedges)
        let mut shapes = a.faces.clone();
        shapes.sort();
        let face = |outer, holes: Vec<usize>| FaceShape {
            outer,
            holes,
            isolated: 0,
        };
        assert_eq!(
            shapes,
            vec![face(0, vec![8]), face(3, vec![]), face(3, vec![])]
        );
        // an end off its conic is an error, not an abort
        let off = circle(("0", "-1"), ("1", "1"));
        assert!(arrange_conics(&[off]).is_err());
        // an end at √2/2 on both axes, on the circle; the second arc runs counterclockwise
        // from (0, 1) over (−1, 0), (0, −1) and (1, 0) there: CGAL's vertices are the arcs'
        // ends and the ends of their x-monotone pieces, (±1, 0)
        let h = SurdStr {
            a: "0".into(),
            b: "1/2".into(),
            d: "2".into(),
        };
        let a = arrange_conics(&[circle(("0", "-1"), ("0", "1")), {
            let mut c = circle(("0", "1"), ("0", "-1"));
            c.target = [h.clone(), h];
            c
        }])
        .unwrap();
        assert_eq!((a.num_vertices, a.num_edges, a.num_faces), (5, 5, 2));
        assert_eq!(a.edges.iter().filter(|e| e.multiplicity == 2).count(), 2);
    }

    #[test]
    fn errors_are_results() {
        assert!(arrange_segments(&[[p("0", "0"), p("0", "0")]], &[]).is_err());
        assert!(arrange_segments(&[[p("x", "0"), p("1", "0")]], &[]).is_err());
        let bowtie = [p("0", "0"), p("1", "1"), p("1", "0"), p("0", "1")];
        assert!(lit_region(&bowtie, &[]).is_err());
    }
}
