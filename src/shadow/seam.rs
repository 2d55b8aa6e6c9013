//! Seams: the parts of a scene edge lying on a polygon of another solid, where two solids
//! touch. A seam is never a silhouette of the solids' union, so it is never a planar edge's
//! partner; the rest of the edge is. Two boxes side by side, one taller: the tall box's
//! vertical edge on the common face is a seam up to the low box's height and a silhouette
//! above it.

use crate::kernel::{point_in_polygon_3d, vec3, Containment};
use crate::num::{ExactRing, Ring, Q};
use crate::scene::{EdgeId, PolygonId, Scene};

/// The parts of edge `e` that lie on no polygon of another solid (closed polygons), as
/// parameter intervals `[r0, r1]` of positive length along `a → b`, in order: `[[0, 1]]` for
/// an edge touching no other solid, empty for an edge lying wholly on one.
///
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::{Ring, Q};
/// use penumbra::scene::Scene;
/// use penumbra::shadow::free_parts;
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// // [0,1]³ against [1,2]×[0,1]×[0,2]: the tall box's edge over (1, 0) is a seam up to z = 1
/// let scene = Scene::builder()
///     .add_box(p(0, 0, 0), p(1, 1, 1))
///     .add_box(p(1, 0, 0), p(2, 1, 2))
///     .build()
///     .unwrap();
/// let e = (0..scene.edges.len())
///     .find(|&e| {
///         let ed = &scene.edges[e];
///         let (a, b) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
///         scene.polygons[ed.polygons[0]].solid == 1
///             && [a, b].iter().all(|v| v[0] == Q::from_i64(1) && v[1] == Q::zero())
///     })
///     .unwrap();
/// let parts = free_parts(&scene, e);
/// assert_eq!(parts.len(), 1);
/// let z = |r: &Q| {
///     let ed = &scene.edges[e];
///     let (a, b) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
///     a[2].clone() + r.clone() * (b[2].clone() - a[2].clone())
/// };
/// let mut zs = [z(&parts[0][0]), z(&parts[0][1])];
/// zs.sort();
/// assert_eq!(zs, [Q::from_i64(1), Q::from_i64(2)]);
/// ```
pub fn free_parts(scene: &Scene, e: EdgeId) -> Vec<[Q; 2]> {
    let holding: Vec<PolygonId> = (0..scene.polygons.len())
        .filter(|&i| scene.edge_in_plane(e, i))
        .collect();
    free_parts_among(scene, e, &holding)
}

/// [`free_parts`], given the polygons whose plane holds the edge
/// ([`Scene::planes_holding_edges`]).
pub(super) fn free_parts_among(scene: &Scene, e: EdgeId, holding: &[PolygonId]) -> Vec<[Q; 2]> {
    let ed = &scene.edges[e];
    let own = scene.polygons[ed.polygons[0]].solid;
    let (p, q) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
    let d = vec3::sub(q, p);
    let dd = vec3::dot(&d, &d);
    let at = |r: &Q| [0, 1, 2].map(|k| p[k].clone() + r.clone() * d[k].clone());
    // the polygons of other solids whose plane holds the edge, with their points
    let others: Vec<(usize, Vec<_>)> = holding
        .iter()
        .copied()
        .filter(|&i| scene.polygons[i].solid != own)
        .map(|i| (i, scene.polygon_points(i).collect()))
        .collect();
    if others.is_empty() {
        return vec![[Q::zero(), Q::one()]];
    }
    // cut the edge where it meets those polygons' boundaries (in their common plane)
    let mut cuts = vec![Q::zero(), Q::one()];
    for (i, pts) in &others {
        let n = &scene.polygons[*i].normal;
        for k in 0..pts.len() {
            let (u, v) = (pts[k].coords(), pts[(k + 1) % pts.len()].coords());
            let w = vec3::sub(v, u);
            let den = vec3::dot(&vec3::cross(&d, &w), n);
            let mut push = |r: Q| {
                if r > Q::zero() && r < Q::one() {
                    cuts.push(r);
                }
            };
            if den.is_zero() {
                // parallel: the boundary edge's ends along the edge's line, if collinear
                if vec3::dot(&vec3::cross(&vec3::sub(u, p), &d), n).is_zero() {
                    for x in [u, v] {
                        push(vec3::dot(&vec3::sub(x, p), &d) / dd.clone());
                    }
                }
            } else {
                push(vec3::dot(&vec3::cross(&vec3::sub(u, p), &w), n) / den);
            }
        }
    }
    cuts.sort();
    cuts.dedup();
    let mut out: Vec<[Q; 2]> = Vec::new();
    for c in cuts.windows(2) {
        let mid = at(&((c[0].clone() + c[1].clone()) / Q::from_i64(2)));
        let covered = others.iter().any(|(i, pts)| {
            point_in_polygon_3d(&mid, pts, &scene.polygons[*i].normal) != Containment::Outside
        });
        if covered {
            continue;
        }
        match out.last_mut() {
            Some(last) if last[1] == c[0] => last[1] = c[1].clone(),
            _ => out.push([c[0].clone(), c[1].clone()]),
        }
    }
    out
}
