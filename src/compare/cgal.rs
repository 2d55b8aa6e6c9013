//! penumbra's inputs handed to CGAL through the `penumbra-cgal` bridge (feature `cgal`), and
//! CGAL's answers read back exactly.

use super::{awg, ArrangementSummary, FaceShape, Region};
use crate::arrangement::{CurveArrangement, CurveFaces, CurveOptions, ParamCurve};
use crate::kernel::Point2;
use crate::num::{parse_rational, to_ratio_string, RationalBackend, Surd, Q};
use crate::scene::{PolygonId, Scene};
pub use penumbra_cgal::{CgalError, ConicArrangementResult};
use penumbra_cgal::{ConicArcStr, PointStr, SurdStr};

/// A point as the bridge's strings.
pub fn point_str(p: &Point2<Q>) -> PointStr {
    PointStr {
        x: to_ratio_string(&p.coords()[0]),
        y: to_ratio_string(&p.coords()[1]),
    }
}

fn read(s: &str) -> Result<Q, CgalError> {
    parse_rational::<Q>(s).map_err(|e| CgalError(format!("bridge returned {s:?}: {e}")))
}

/// A bridge point read back exactly.
pub fn point_from_str(p: &PointStr) -> Result<Point2<Q>, CgalError> {
    Ok(Point2::new([read(&p.x)?, read(&p.y)?]))
}

/// CGAL's arrangement of `segments` and `isolated` points, with our semantics for
/// zero-length segments (an isolated point each), summarised like ours.
pub fn arrangement(
    segments: &[[Point2<Q>; 2]],
    isolated: &[Point2<Q>],
) -> Result<ArrangementSummary, CgalError> {
    let mut segs = Vec::with_capacity(segments.len());
    let mut pts: Vec<PointStr> = isolated.iter().map(point_str).collect();
    for [a, b] in segments {
        if a == b {
            pts.push(point_str(a));
        } else {
            segs.push([point_str(a), point_str(b)]);
        }
    }
    let out = penumbra_cgal::arrange_segments(&segs, &pts)?;
    let points = out
        .vertices
        .iter()
        .map(|v| Ok((point_from_str(&v.point)?, v.degree)))
        .collect::<Result<Vec<_>, CgalError>>()?;
    let s = ArrangementSummary::from_parts(
        out.num_faces,
        points,
        out.edges
            .iter()
            .map(|e| (e.ends[0], e.ends[1], e.multiplicity)),
    );
    if s.vertices != out.num_vertices || s.isolated_vertices != out.num_isolated {
        return Err(CgalError("vertex counts inconsistent".into()));
    }
    Ok(s.with_face_shapes(out.faces.iter().map(shape).collect()))
}

/// A CGAL face shape in our canonical form.
fn shape(f: &penumbra_cgal::FaceShape) -> FaceShape {
    FaceShape::new(f.outer, f.holes.clone(), f.isolated)
}

/// The AWG lit region of receiver `r` under a point light at `light`, computed by CGAL's
/// `Polygon_set_2` from our exact projections ([`awg::occluder_projections`]); `None` when the
/// light is not strictly in front of `r`. Rings: outer boundaries CCW, holes CW.
pub fn awg_lit_rings(
    scene: &Scene,
    light: &[Q; 3],
    r: PolygonId,
) -> Result<Option<Vec<Vec<Point2<Q>>>>, CgalError> {
    let Some(occ) = awg::occluder_projections(scene, light, r) else {
        return Ok(None);
    };
    let (_, rec) = awg::receiver_2d(scene, r);
    let rec: Vec<PointStr> = rec.iter().map(point_str).collect();
    let occ: Vec<Vec<PointStr>> = occ
        .iter()
        .map(|p| p.iter().map(point_str).collect())
        .collect();
    let res = penumbra_cgal::lit_region(&rec, &occ)?;
    let mut rings = Vec::new();
    for pwh in &res {
        for ring in std::iter::once(&pwh.outer).chain(&pwh.holes) {
            rings.push(ring.iter().map(point_from_str).collect::<Result<_, _>>()?);
        }
    }
    Ok(Some(rings))
}

/// [`awg_lit_rings`] as a [`Region`].
pub fn awg_lit_region(
    scene: &Scene,
    light: &[Q; 3],
    r: PolygonId,
) -> Result<Option<Region>, CgalError> {
    Ok(awg_lit_rings(scene, light, r)?.map(|rings| Region::from_rings(&rings)))
}

/// A coordinate of a curve's end for the bridge (the ends of a [`ParamCurve`] lie in one
/// quadratic field, checked by its constructor).
fn surd_str(s: &Surd<Q>) -> Result<SurdStr, CgalError> {
    let (a, b, d) = s
        .quadratic()
        .ok_or_else(|| CgalError(format!("an end coordinate {s} is not in one field Q(√D)")))?;
    Ok(SurdStr {
        a: to_ratio_string(a),
        b: to_ratio_string(b),
        d: to_ratio_string(d),
    })
}

/// CGAL's arrangement (conic traits over CORE) of the same curves as a
/// [`CurveArrangement`]: each curve as its support's implicit equation, its orientation and its
/// exact ends.
pub fn conic_arrangement(curves: &[ParamCurve]) -> Result<ConicArrangementResult, CgalError> {
    let arcs: Vec<ConicArcStr> = curves
        .iter()
        .map(|c| {
            let [[s0, s1], [t0, t1]] = c.ends();
            Ok(ConicArcStr {
                coeffs: c.implicit().map(|x| to_ratio_string(&x)),
                orientation: c.orientation().as_i32(),
                source: [surd_str(&s0)?, surd_str(&s1)?],
                target: [surd_str(&t0)?, surd_str(&t1)?],
            })
        })
        .collect::<Result<_, CgalError>>()?;
    penumbra_cgal::arrange_conics(&arcs)
}

/// Whether an exact interval `[lo, hi]` meets the double interval `[a, b]`.
fn meets(lo: &Q, hi: &Q, ab: [f64; 2]) -> bool {
    let (Some(a), Some(b)) = (Q::from_f64_exact(ab[0]), Q::from_f64_exact(ab[1])) else {
        return true; // an infinite bound meets everything
    };
    lo <= &b && &a <= hi
}

/// Our counted arrangement of `curves` against CGAL's ([`conic_arrangement`]). CGAL's
/// vertices include the points where its x-monotone pieces of a conic arc end, so ours is
/// built with [`CurveOptions::x_monotone`]; then: the same V, E, F, the same multiset of edge
/// multiplicities, and a one-to-one matching of vertices in which each of our exact vertex
/// boxes (2⁻⁶⁰ wide) meets its CGAL vertex's double interval, with equal degrees, and the same
/// multiset of face shapes ([`FaceShape`]: our [`CurveFaces`] against CGAL's faces). Returns
/// our (x-monotone) arrangement; `Err` names the first difference or CGAL's error.
pub fn compare_conic(curves: &[ParamCurve]) -> Result<CurveArrangement, String> {
    let opts = CurveOptions { x_monotone: true };
    let ours = CurveArrangement::build_with(curves, &[], &opts);
    let cgal = conic_arrangement(curves).map_err(|e| e.to_string())?;
    compare_counted(&ours, &cgal)?;
    let faces = CurveFaces::of(ours.clone()).map_err(|e| format!("our faces: {e}"))?;
    let mut our_shapes: Vec<FaceShape> = (0..faces.num_faces())
        .map(|f| {
            let face = faces.face(f);
            FaceShape::new(
                face.outer.map_or(0, |c| faces.cycle(c).len()),
                face.holes.iter().map(|&c| faces.cycle(c).len()).collect(),
                face.isolated.len(),
            )
        })
        .collect();
    let mut cgal_shapes: Vec<FaceShape> = cgal.faces.iter().map(shape).collect();
    our_shapes.sort();
    cgal_shapes.sort();
    if our_shapes != cgal_shapes {
        return Err(format!(
            "face shapes: ours {our_shapes:?}, CGAL {cgal_shapes:?}"
        ));
    }
    Ok(ours)
}

fn compare_counted(ours: &CurveArrangement, cgal: &ConicArrangementResult) -> Result<(), String> {
    let ov = (ours.num_vertices(), ours.num_edges(), ours.num_faces());
    let cv = (cgal.num_vertices, cgal.num_edges, cgal.num_faces);
    if ov != cv {
        return Err(format!("V E F: ours {ov:?}, CGAL {cv:?}"));
    }
    let mut om: Vec<usize> = ours.edges.iter().map(|e| e.curves.len()).collect();
    let mut cm: Vec<usize> = cgal.edges.iter().map(|e| e.multiplicity).collect();
    om.sort_unstable();
    cm.sort_unstable();
    if om != cm {
        return Err(format!("edge multiplicities: ours {om:?}, CGAL {cm:?}"));
    }
    let mut taken = vec![false; cgal.vertices.len()];
    for v in 0..ours.num_vertices() {
        let b = ours.vertex_box(v, 60);
        let hits: Vec<usize> = (0..cgal.vertices.len())
            .filter(|&k| {
                let cb = cgal.vertices[k].bounds;
                meets(&b[0][0], &b[0][1], cb[0]) && meets(&b[1][0], &b[1][1], cb[1])
            })
            .collect();
        let [k] = hits[..] else {
            return Err(format!(
                "our vertex {v} near {:?} meets {} CGAL vertices",
                ours.vertex_f64(v),
                hits.len()
            ));
        };
        if taken[k] {
            return Err(format!("CGAL vertex {k} matched twice"));
        }
        taken[k] = true;
        if cgal.vertices[k].degree != ours.vertices[v].degree {
            return Err(format!(
                "vertex near {:?}: degree ours {}, CGAL {}",
                ours.vertex_f64(v),
                ours.vertices[v].degree,
                cgal.vertices[k].degree
            ));
        }
    }
    Ok(())
}
