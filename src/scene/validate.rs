//! Per-face checks (repeated vertices, degeneracy, planarity, simplicity) and per-solid
//! topology (manifold edges, closedness, consistent and outward orientation).

use super::error::SceneError;
use super::geom::{drop_axis, newell, orient2, project, segments_intersect, sgn, P2};
use super::model::{PolygonId, SceneEdge, VertexId};
use crate::hash::{FxHashMap, FxHashSet};
use crate::kernel::{orient3d, vec3, Point3};
use crate::num::{ExactRing, Ring, Sign, Q};

/// What is wrong with a polygon (mapped to a [`SceneError`] by the caller).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Defect {
    /// The vertex at this slot repeats an earlier one's coordinates.
    Repeated(usize),
    /// Fewer than 3 vertices, collinear, or zero area.
    Degenerate,
    /// Not all vertices in one plane.
    NonPlanar,
    /// Not a simple polygon.
    SelfIntersecting,
}

/// Checks a polygon given by its points in order and returns its Newell normal and offset.
///
/// Order of the checks: at least 3 vertices; no two slots with equal coordinates; three
/// non-collinear vertices exist; every vertex coplanar with them (exact `orient3d`); nonzero
/// Newell normal (nonzero area); in the projection dropping the largest normal coordinate,
/// consecutive edges do not fold back onto each other and non-consecutive edges do not meet.
pub(crate) fn check_polygon(pts: &[&Point3<Q>]) -> Result<([Q; 3], Q), Defect> {
    let n = pts.len();
    if n < 3 {
        return Err(Defect::Degenerate);
    }
    let mut seen = FxHashSet::with_capacity_and_hasher(n, Default::default());
    for (i, p) in pts.iter().enumerate() {
        if !seen.insert(*p) {
            return Err(Defect::Repeated(i));
        }
    }
    let (p0, p1) = (pts[0], pts[1]);
    let e1 = p1.sub(p0);
    let k = (2..n)
        .find(|&k| {
            !vec3::cross(&e1, &pts[k].sub(p0))
                .iter()
                .all(|c| c.is_zero())
        })
        .ok_or(Defect::Degenerate)?;
    // the points spanning the plane lie in it: only the others are tested (none for a triangle)
    if pts
        .iter()
        .enumerate()
        .any(|(i, p)| i != 0 && i != 1 && i != k && orient3d(p0, p1, pts[k], p) != Sign::Zero)
    {
        return Err(Defect::NonPlanar);
    }
    let normal = newell(pts);
    if normal.iter().all(|c| c.is_zero()) {
        return Err(Defect::Degenerate);
    }
    let axis = drop_axis(&normal);
    let q: Vec<P2> = pts.iter().map(|p| project(p, axis)).collect();
    if !is_simple(&q) {
        return Err(Defect::SelfIntersecting);
    }
    let offset = vec3::dot(&normal, p0.coords());
    Ok((normal, offset))
}

/// Whether a closed 2D polyline with pairwise distinct vertices is a simple polygon.
fn is_simple(q: &[P2]) -> bool {
    let n = q.len();
    for i in 0..n {
        let (a, b, c) = (&q[(i + n - 1) % n], &q[i], &q[(i + 1) % n]);
        if orient2(a, b, c) == Sign::Zero {
            let d = (b[0].clone() - a[0].clone()) * (c[0].clone() - b[0].clone())
                + (b[1].clone() - a[1].clone()) * (c[1].clone() - b[1].clone());
            if sgn(&d) == Sign::Negative {
                return false; // folds back
            }
        }
    }
    if n <= 3 {
        return true;
    }
    let lohi = |a: &P2, b: &P2| {
        [0, 1].map(|k| {
            if a[k] <= b[k] {
                (a[k].clone(), b[k].clone())
            } else {
                (b[k].clone(), a[k].clone())
            }
        })
    };
    let boxes: Vec<_> = (0..n).map(|i| lohi(&q[i], &q[(i + 1) % n])).collect();
    for i in 0..n {
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue;
            }
            let (bi, bj) = (&boxes[i], &boxes[j]);
            if (0..2).any(|k| bi[k].1 < bj[k].0 || bj[k].1 < bi[k].0) {
                continue;
            }
            if segments_intersect(&q[i], &q[(i + 1) % n], &q[j], &q[(j + 1) % n]) {
                return false;
            }
        }
    }
    true
}

/// Maps a polygon defect of face `face` of solid `solid` to its error.
pub(crate) fn face_error(d: Defect, solid: usize, face: usize, local: &[usize]) -> SceneError {
    match d {
        Defect::Repeated(slot) => SceneError::RepeatedVertex {
            solid,
            face,
            vertex: local[slot],
        },
        Defect::Degenerate => SceneError::DegenerateFace { solid, face },
        Defect::NonPlanar => SceneError::NonPlanarFace { solid, face },
        Defect::SelfIntersecting => SceneError::SelfIntersectingFace { solid, face },
    }
}

/// An undirected edge `(a, b)`, `a < b`, with the faces traversing it `a -> b` and `b -> a`.
type EdgeUses = ((VertexId, VertexId), Vec<PolygonId>, Vec<PolygonId>);

/// The edges of one solid: checks that every undirected edge is used by exactly two faces in
/// opposite directions, and returns the edges (ids from `first_edge`) and each face's edge ids.
///
/// `faces` holds global vertex ids; `first_vertex` converts them back to local ids for errors.
/// Checks run over all edges in the order: non-manifold, inconsistent, open.
pub(crate) fn solid_edges(
    solid: usize,
    faces: &[Vec<VertexId>],
    first_polygon: PolygonId,
    first_vertex: VertexId,
    first_edge: usize,
) -> Result<(Vec<SceneEdge>, Vec<Vec<usize>>), SceneError> {
    // (a, b) with a < b -> (uses a->b, uses b->a)
    let mut index: FxHashMap<(VertexId, VertexId), usize> = FxHashMap::default();
    let mut uses: Vec<EdgeUses> = Vec::new();
    let mut face_edges = Vec::with_capacity(faces.len());
    for (f, vs) in faces.iter().enumerate() {
        let n = vs.len();
        let mut ids = Vec::with_capacity(n);
        for i in 0..n {
            let (u, v) = (vs[i], vs[(i + 1) % n]);
            let key = (u.min(v), u.max(v));
            let e = *index.entry(key).or_insert_with(|| {
                uses.push((key, Vec::new(), Vec::new()));
                uses.len() - 1
            });
            if u < v {
                uses[e].1.push(first_polygon + f);
            } else {
                uses[e].2.push(first_polygon + f);
            }
            ids.push(first_edge + e);
        }
        face_edges.push(ids);
    }
    let local = |(a, b): (VertexId, VertexId)| (a - first_vertex, b - first_vertex);
    for (key, fw, bw) in &uses {
        if fw.len() + bw.len() > 2 {
            let (a, b) = local(*key);
            return Err(SceneError::NonManifoldEdge { solid, a, b });
        }
    }
    for (key, fw, bw) in &uses {
        if fw.len() == 2 || bw.len() == 2 {
            let (a, b) = local(*key);
            return Err(SceneError::InconsistentOrientation { solid, a, b });
        }
    }
    let mut edges = Vec::with_capacity(uses.len());
    for (key, fw, bw) in &uses {
        if fw.len() != 1 || bw.len() != 1 {
            let (a, b) = local(*key);
            return Err(SceneError::OpenMesh { solid, a, b });
        }
        edges.push(SceneEdge {
            a: key.0,
            b: key.1,
            polygons: [fw[0], bw[0]],
        });
    }
    Ok((edges, face_edges))
}

/// Six times the signed volume of a closed surface with Newell normals: `Σ normal · p₀ =
/// Σ offset` (each face's plane constant times its area vector, by the divergence theorem).
pub(crate) fn six_volume<'a>(offsets: impl Iterator<Item = &'a Q>) -> Q {
    offsets.fold(Q::zero(), |acc, o| acc + o.clone())
}
