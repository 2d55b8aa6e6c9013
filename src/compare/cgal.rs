//! penumbra's inputs handed to CGAL through the `penumbra-cgal` bridge (feature `cgal`), and
//! CGAL's answers read back exactly.

use super::{awg, ArrangementSummary, Region};
use crate::kernel::Point2;
use crate::num::{parse_rational, to_ratio_string, Q};
use crate::scene::{PolygonId, Scene};
pub use penumbra_cgal::CgalError;
use penumbra_cgal::PointStr;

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
    Ok(s)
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
