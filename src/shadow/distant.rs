//! Lights at infinity: what is computed in a light's exact frame
//! ([`crate::scene::DistantFrame`]) brought back to the scene.
//!
//! The frame's map `T` is projective with rational coefficients and keeps incidences, sides
//! and orientation on the half-space that holds the scene, so a shadow edge, an area mesh's
//! piece or a face computed in the frame is the image of the scene's: points come back by
//! `T⁻¹`, planes by its transpose, curves of a receiver's chart by the 3×3 homogeneous matrix
//! of `T⁻¹` between the two charts (a conic arc stays a conic arc, on the same parameter
//! interval). Combinatorial data (delimiters, generators, views of the light) carry over as
//! they are; a distant area light's views are regions of its chart of directions.

use super::area_mesh::{AreaEdge, AreaFace, AreaMesh};
use super::area_view::{visible_region as region_in, AreaView};
use super::point::ShadowEdge;
use crate::arrangement::{CurveLocation, Piece, UnifiedArrangement};
use crate::kernel::{dominant_axis, drop_axis, Point2, Point3};
use crate::num::{Ring, Q};
use crate::scene::{DistantFrame, Light, PolygonId, Scene};

/// A point light's shadow edge computed in frame `f`, in the scene's coordinates.
pub(super) fn edge_from_frame(f: &DistantFrame, mut e: ShadowEdge) -> ShadowEdge {
    e.endpoints = e.endpoints.map(|p| Point3::new(f.from_frame(p.coords())));
    let (n, o) = f.plane_from_frame(&e.lit_normal, &e.lit_offset);
    e.lit_normal = n;
    e.lit_offset = o;
    e
}

/// The light's polygon in its frame (its image; the frame's one light).
pub(super) fn frame_polygon(f: &DistantFrame) -> &[Point3<Q>] {
    match &f.scene.lights[0] {
        Light::Area(pts) => pts,
        _ => unreachable!("the frame of a distant area light holds an area light"),
    }
}

/// What part of distant area light `light` a point `x` of receiver `r` sees: the visible
/// region in the light's chart of directions (the plane `h·y = 1` of its frame), with its
/// exact fraction of the light's area there.
pub fn visible_region(scene: &Scene, light: usize, r: PolygonId, x: &[Q; 3]) -> AreaView {
    let f = scene
        .distant_frame(light)
        .expect("a light at infinity has a frame");
    region_in(&f.scene, r, &f.to_frame(x), frame_polygon(&f))
}

/// The homogeneous 3×3 matrix taking receiver `r`'s chart in the frame (axis `from` dropped)
/// to its chart in the scene (axis `to` dropped), through `T⁻¹`.
fn chart_matrix(f: &DistantFrame, r: PolygonId, from: usize, to: usize) -> [[Q; 3]; 3] {
    let poly = &f.scene.polygons[r];
    let (n, o) = (&poly.normal, &poly.offset);
    let (i, j, k) = ((from + 1) % 3, (from + 2) % 3, from);
    let z = Q::zero;
    // the point of the frame's plane over chart point (a : b : w), coordinate by coordinate
    let mut lift: [[Q; 3]; 3] = [[z(), z(), z()], [z(), z(), z()], [z(), z(), z()]];
    lift[i] = [Q::one(), z(), z()];
    lift[j] = [z(), Q::one(), z()];
    lift[k] = [
        -n[i].clone() / n[k].clone(),
        -n[j].clone() / n[k].clone(),
        o.clone() / n[k].clone(),
    ];
    // T⁻¹ homogeneously: (y : 1) ↦ (c·y : 1 − h·y)
    let row = |m: usize| lift[m].clone().map(|v| v * f.shift.clone());
    let mut w = [z(), z(), Q::one()];
    for (m, l) in lift.iter().enumerate() {
        for c in 0..3 {
            w[c] = w[c].clone() - f.pole[m].clone() * l[c].clone();
        }
    }
    [row((to + 1) % 3), row((to + 2) % 3), w]
}

fn map_point(m: &[[Q; 3]; 3], p: &Point2<Q>) -> Point2<Q> {
    let [a, b] = p.coords();
    let v: [Q; 3] = [0, 1, 2]
        .map(|r| m[r][0].clone() * a.clone() + m[r][1].clone() * b.clone() + m[r][2].clone());
    Point2::new([v[0].clone() / v[2].clone(), v[1].clone() / v[2].clone()])
}

/// An area light's mesh on receiver `m.receiver` computed in frame `f`, in the scene's chart
/// of that receiver: pieces mapped, the arrangement rebuilt from them, faces found again by
/// their sample points (mapped). `None` if a piece cannot be mapped or arranged (an internal
/// inconsistency).
pub(super) fn mesh_from_frame(scene: &Scene, f: &DistantFrame, m: AreaMesh) -> Option<AreaMesh> {
    let r = m.receiver;
    let axis = dominant_axis(&scene.polygons[r].normal);
    let mat = chart_matrix(f, r, m.axis, axis);
    let edges: Vec<AreaEdge> = m
        .edges
        .into_iter()
        .map(|e| {
            let piece = match e.piece {
                Piece::Segment([a, b]) => {
                    Piece::Segment([map_point(&mat, &a), map_point(&mat, &b)])
                }
                Piece::Curve(c) => Piece::Curve(c.transformed(&mat).ok()?),
            };
            Some(AreaEdge {
                piece,
                events: e.events,
            })
        })
        .collect::<Option<_>>()?;
    let mut pieces: Vec<Piece> = super::receiver::boundary(scene, r, axis)
        .into_iter()
        .map(Piece::Segment)
        .collect();
    pieces.extend(edges.iter().map(|e| e.piece.clone()));
    let arrangement = UnifiedArrangement::build(&pieces, &[]).ok()?;
    let faces: Vec<AreaFace> = m
        .faces
        .into_iter()
        .map(|a| {
            let x = f.from_frame(&a.sample_point);
            let p = drop_axis(&x, axis);
            match arrangement.locate(p.coords()) {
                CurveLocation::Face(face) => Some(AreaFace {
                    face,
                    sample_point: x,
                    view: a.view,
                }),
                _ => None,
            }
        })
        .collect::<Option<_>>()?;
    Some(AreaMesh {
        receiver: r,
        axis,
        arrangement,
        edges,
        faces,
        ..m
    })
}
