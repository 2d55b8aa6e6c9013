//! The area lights' parts of `report.json` (`docs/report.md`): each light's entry, its shadow
//! edges with what generates them, and what a face sees of it (the visible region, exact, with
//! every edge's delimiter, and the visible fraction).

use super::report::{edge_ref, edge_refs, exact_point, polygon_ref, vertex_ref, Tolerance};
use super::report_linear::surd_endpoints;
use super::schema::{
    AreaDelimiterEntry, AreaEdgeEntry, AreaEventEntry, AreaLightEntry, AreaLineEntry,
    AreaSetCounts, EdgeShape, EeeEntry, FixedPointEntry, FixedSegmentEntry, ShadowEdgeEntry,
    VisibleEntry,
};
use crate::arrangement::Piece;
use crate::num::{to_ratio_string, Ring, Surd, Q};
use crate::scene::{Light, Scene};
use crate::shadow::{
    AreaDelimiter, AreaEdgeRef, AreaEvent, AreaLine, AreaShadows, AreaView, FixedPoint,
    FixedSegment, ReceiverArrangement,
};

/// An area light's entry in `lights`.
pub(super) fn light_entry(scene: &Scene, a: &AreaShadows) -> AreaLightEntry {
    let (vertices, pole) = match &scene.lights[a.light] {
        Light::Area(pts) => (pts.iter().map(|p| p.coords().clone()).collect(), None),
        Light::DistantArea(ds) => (
            ds.clone(),
            scene
                .distant_frame(a.light)
                .map(|f| super::report::exact_point(&f.pole)),
        ),
        _ => unreachable!("an area light's results"),
    };
    AreaLightEntry {
        light: a.light,
        vertices: vertices
            .iter()
            .map(|p: &[Q; 3]| super::report::f64_point(p))
            .collect(),
        pole,
        receivers: a.meshes.len(),
        candidates: a.meshes.iter().map(|m| m.candidates).sum(),
        dropped_edges: a.meshes.iter().map(|m| m.dropped).sum(),
        shadow_edges: a.meshes.iter().map(|m| m.edges.len()).sum(),
        sets: sets(a),
        eee: a.meshes.iter().fold(
            EeeEntry {
                triples: 0,
                stabbers: 0,
                arcs: 0,
                kept: 0,
                partly_kept: 0,
                failures: 0,
            },
            |acc, m| EeeEntry {
                triples: acc.triples + m.eee.triples,
                stabbers: acc.stabbers + m.eee.stabbers,
                arcs: acc.arcs + m.eee.arcs,
                kept: acc.kept + m.eee.kept,
                partly_kept: acc.partly_kept + m.eee.partly_kept,
                failures: acc.failures + m.eee.failures,
            },
        ),
        conic_events_computed: a.meshes.iter().all(|m| m.conic_events_computed),
    }
}

/// The light's edges by set: each in the first of vertices, boundary, interior, contact, light
/// plane that one of its events belongs to.
fn sets(a: &AreaShadows) -> AreaSetCounts {
    let mut c = AreaSetCounts {
        vertices: 0,
        boundary: 0,
        interior: 0,
        contact: 0,
        light_plane: 0,
    };
    for e in a.meshes.iter().flat_map(|m| &m.edges) {
        let has = |f: &dyn Fn(&AreaEvent) -> bool| e.events.iter().any(f);
        if has(&|x| {
            matches!(
                x,
                AreaEvent::PointEdge {
                    point: FixedPoint::LightVertex(_),
                    ..
                }
            )
        }) {
            c.vertices += 1;
        } else if has(&|x| {
            matches!(
                x,
                AreaEvent::VertexSegment {
                    segment: FixedSegment::LightEdge(_),
                    ..
                }
            ) || matches!(x, AreaEvent::Lines { lines } if lines.iter().any(|l| {
                matches!(l, AreaLine::Segment(FixedSegment::LightEdge(_)))
            }))
        }) {
            c.boundary += 1;
        } else if has(&|x| !matches!(x, AreaEvent::Contact { .. } | AreaEvent::LightPlane)) {
            c.interior += 1;
        } else if has(&|x| matches!(x, AreaEvent::Contact { .. })) {
            c.contact += 1;
        } else {
            c.light_plane += 1;
        }
    }
    c
}

fn segment(scene: &Scene, s: &FixedSegment) -> FixedSegmentEntry {
    match s {
        FixedSegment::LightEdge(k) => FixedSegmentEntry::LightEdge(*k),
        FixedSegment::ReceiverPlane => FixedSegmentEntry::ReceiverPlane,
        FixedSegment::Section { polygon, piece } => FixedSegmentEntry::Section {
            polygon: polygon_ref(scene, *polygon),
            piece: *piece,
        },
    }
}

fn point(scene: &Scene, p: &FixedPoint) -> FixedPointEntry {
    match p {
        FixedPoint::LightVertex(k) => FixedPointEntry::LightVertex(*k),
        FixedPoint::SceneVertex(v) => FixedPointEntry::SceneVertex(vertex_ref(scene, *v)),
        FixedPoint::Crossing(e) => FixedPointEntry::Crossing(edge_ref(scene, *e)),
        FixedPoint::Meet(a, b) => FixedPointEntry::Meet([segment(scene, a), segment(scene, b)]),
        FixedPoint::OnReceiverPlane(s) => FixedPointEntry::OnReceiverPlane(segment(scene, s)),
    }
}

fn event(scene: &Scene, e: &AreaEvent) -> AreaEventEntry {
    match e {
        AreaEvent::PointEdge { point: p, edge } => AreaEventEntry::PointEdge {
            point: point(scene, p),
            edge: edge_ref(scene, *edge),
        },
        AreaEvent::VertexSegment { vertex, segment: s } => AreaEventEntry::VertexSegment {
            vertex: vertex_ref(scene, *vertex),
            segment: segment(scene, s),
        },
        AreaEvent::VertexEdge { vertex, edge } => AreaEventEntry::VertexEdge {
            vertex: vertex_ref(scene, *vertex),
            edge: edge_ref(scene, *edge),
        },
        AreaEvent::Lines { lines } => AreaEventEntry::Lines(lines.clone().map(|l| match l {
            AreaLine::Segment(s) => AreaLineEntry::Segment(segment(scene, &s)),
            AreaLine::Edge(e) => AreaLineEntry::Edge(edge_ref(scene, e)),
        })),
        AreaEvent::FacePlane { polygon } => AreaEventEntry::FacePlane(polygon_ref(scene, *polygon)),
        AreaEvent::Contact { edge } => AreaEventEntry::Contact(edge_ref(scene, *edge)),
        AreaEvent::LightPlane => AreaEventEntry::LightPlane,
    }
}

/// The area lights' shadow edges on receiver `ra`.
pub(super) fn edges(
    scene: &Scene,
    ra: &ReceiverArrangement,
    tol: &mut Tolerance,
) -> Vec<ShadowEdgeEntry> {
    ra.area
        .iter()
        .map(|AreaEdgeRef { light, edge }| {
            let (kind, ends) = match &edge.piece {
                Piece::Segment(s) => (
                    EdgeShape::Segment,
                    s.clone().map(|p| p.coords().clone().map(Surd::rational)),
                ),
                Piece::Curve(c) => (
                    if c.is_conic() {
                        EdgeShape::Conic
                    } else {
                        EdgeShape::Segment
                    },
                    c.ends(),
                ),
            };
            let lift = |p: &[Surd<Q>; 2]| lift_surd(scene, ra, p);
            ShadowEdgeEntry::Area(AreaEdgeEntry {
                kind,
                light: *light,
                events: edge.events.iter().map(|e| event(scene, e)).collect(),
                endpoints: surd_endpoints(&[lift(&ends[0]), lift(&ends[1])], tol),
            })
        })
        .collect()
}

/// A point of the receiver's chart with surd coordinates, on the receiver's plane.
fn lift_surd(scene: &Scene, ra: &ReceiverArrangement, p: &[Surd<Q>; 2]) -> [Surd<Q>; 3] {
    let r = &scene.polygons[ra.polygon];
    let k = ra.axis;
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let q = |v: &Q| Surd::rational(v.clone());
    // n_k x_k = off − n_i x_i − n_j x_j
    let rest = q(&r.offset) - q(&r.normal[i]) * p[0].clone() - q(&r.normal[j]) * p[1].clone();
    let mut out = [q(&Q::zero()), q(&Q::zero()), q(&Q::zero())];
    out[k] = rest * q(&(Q::one() / r.normal[k].clone()));
    out[i] = p[0].clone();
    out[j] = p[1].clone();
    out
}

fn delimiter(scene: &Scene, d: &AreaDelimiter) -> AreaDelimiterEntry {
    match d {
        AreaDelimiter::LightEdge(k) => AreaDelimiterEntry::LightEdge(*k),
        AreaDelimiter::Edges(es) => AreaDelimiterEntry::Edges(edge_refs(scene, es)),
        AreaDelimiter::Plane(p) => AreaDelimiterEntry::Plane(polygon_ref(scene, *p)),
    }
}

/// A face's visible region of an area light, and its fraction as `"p/q"`.
pub(super) fn visible(scene: &Scene, view: &AreaView) -> (String, Vec<VisibleEntry>) {
    let regions = view
        .polygons
        .iter()
        .map(|p| VisibleEntry {
            outer: p.outer.points.iter().map(exact_point).collect(),
            holes: p
                .holes
                .iter()
                .map(|h| h.points.iter().map(exact_point).collect())
                .collect(),
            delimiters: std::iter::once(&p.outer)
                .chain(&p.holes)
                .map(|r| r.delimiters.iter().map(|d| delimiter(scene, d)).collect())
                .collect(),
        })
        .collect();
    (to_ratio_string(&view.fraction), regions)
}
