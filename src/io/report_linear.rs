//! The linear-light parts of `report.json` (schema: `docs/report.md`): each linear light's
//! critical points and counts, and its shadow edges — the endpoints' point-light edges, the
//! traced segments and conic arcs, the edges cast at planar critical points — exact, with
//! coordinates in `Q` or `Q(√D)`.

use super::report::{
    edge_ref, edge_refs, exact_point, polygon_ref, shadow_edge, vertex_kind, vertex_ref, Tolerance,
};
use super::schema::{
    CastSource, ConicEntry, ContactEdge as ContactEntry, ContactEnd as ContactEndEntry,
    CriticalCounts, CriticalEntry, CriticalKindEntry, EdgeShape, Endpoints, ExactPoint, ExactValue,
    Frame, LightDelimiterEntry, LinearEdgeCounts, LinearLightEntry, MapUse, MapVertex, PartEntry,
    ShadowEdgeEntry, SkippedCounts, Through, TraceEndEntry, TracedEdge as TracedEntry,
};
use crate::num::{to_ratio_string, RationalBackend, Surd, Q};
use crate::scene::Scene;
use crate::shadow::{
    ContactEdge, LightDelimiter, LinearShadows, PlanarEdge, TouchEdge, TraceCurve, TraceEnd,
    TraceGenerator, TracedEdge, VisiblePart,
};
use crate::visibility::{CriticalKind, CriticalPoint};

/// An exact surd as a string SymPy reads: `"p/q"` when rational, else `"a+b*sqrt(d)"` (or
/// `"b*sqrt(d)"` when `a = 0`), each of `a`, `b`, `d` an integer or `p/q`; a number of several
/// quadratic fields as `"(A)+(B)*sqrt(d)"` (its [`Display`](std::fmt::Display)).
///
/// ```
/// use penumbra::io::report_linear::surd_string;
/// use penumbra::num::{Q, Surd, RationalBackend};
/// let q = |n| Q::from_i64_exact(n);
/// assert_eq!(surd_string(&Surd::rational(q(3) / q(4))), "3/4");
/// assert_eq!(surd_string(&Surd::new(q(1), q(-2), q(5))), "1-2*sqrt(5)");
/// assert_eq!(surd_string(&Surd::new(q(0), q(1) / q(3), q(2))), "1/3*sqrt(2)");
/// ```
pub fn surd_string(s: &Surd<Q>) -> String {
    s.to_string()
}

fn exact_surd_point(x: &[Surd<Q>; 3]) -> ExactPoint {
    x.each_ref().map(surd_string)
}

fn surd_value(t: &Surd<Q>) -> ExactValue {
    ExactValue {
        exact: surd_string(t),
        f64: t.to_f64(),
    }
}

fn kind_entry(scene: &Scene, k: &CriticalKind) -> CriticalKindEntry {
    match k {
        CriticalKind::Ev { vertex, edge } => CriticalKindEntry::Ev {
            vertex: vertex_ref(scene, *vertex),
            edge: edge_ref(scene, *edge),
        },
        CriticalKind::Eee { edges } => CriticalKindEntry::Eee {
            edges: edge_refs(scene, edges),
        },
        CriticalKind::Face { polygon } => CriticalKindEntry::Face {
            polygon: polygon_ref(scene, *polygon),
        },
    }
}

fn kind_entries(scene: &Scene, ks: &[CriticalKind]) -> Vec<CriticalKindEntry> {
    ks.iter().map(|k| kind_entry(scene, k)).collect()
}

fn critical_entry(scene: &Scene, c: &CriticalPoint) -> CriticalEntry {
    CriticalEntry {
        kind: kind_entry(scene, &c.kind),
        t: surd_value(&c.t),
        changes_map: c.changes_map,
    }
}

fn end_entry(scene: &Scene, e: &TraceEnd) -> TraceEndEntry {
    match e {
        TraceEnd::LightEnd { end, events } => TraceEndEntry::LightEnd {
            light_end: usize::from(*end),
            events: kind_entries(scene, events),
        },
        TraceEnd::Critical(ks) => TraceEndEntry::Critical(kind_entries(scene, ks)),
    }
}

fn generator_entry(scene: &Scene, g: &TraceGenerator) -> MapVertex {
    match g {
        TraceGenerator::Vertex(v) => MapVertex::Real(vertex_ref(scene, *v)),
        TraceGenerator::Edges(es) => MapVertex::Apparent(edge_refs(scene, es)),
    }
}

pub(super) fn surd_endpoints(e: &[[Surd<Q>; 3]; 2], tol: &mut Tolerance) -> Endpoints {
    Endpoints {
        exact: [exact_surd_point(&e[0]), exact_surd_point(&e[1])],
        f64: [tol.surd_point(&e[0]), tol.surd_point(&e[1])],
    }
}

fn traced_entry(scene: &Scene, e: &TracedEdge, tol: &mut Tolerance) -> TracedEntry {
    let conic = match &e.curve {
        TraceCurve::Conic(c) => Some(ConicEntry {
            class: c.kind,
            frame: Frame {
                origin: exact_point(&c.origin),
                e1: exact_point(&c.e1),
                e2: exact_point(&c.e2),
            },
            coefficients: c.coefficients.each_ref().map(to_ratio_string),
        }),
        _ => None,
    };
    TracedEntry {
        kind: if conic.is_some() {
            EdgeShape::Conic
        } else {
            EdgeShape::Segment
        },
        light: e.light,
        generator: generator_entry(scene, &e.generator),
        interval: e.interval.each_ref().map(surd_value),
        ends: e.ends.each_ref().map(|x| end_entry(scene, x)),
        endpoints: surd_endpoints(&e.endpoints, tol),
        through: Through {
            t: to_ratio_string(&e.through_t),
            exact: exact_point(&e.through),
            f64: tol.point(&e.through),
        },
        conic,
    }
}

fn planar_entry(scene: &Scene, e: &PlanarEdge, tol: &mut Tolerance) -> ShadowEdgeEntry {
    let mut v = shadow_edge(scene, &e.edge, tol);
    v.source = Some(CastSource::Planar {
        t: to_ratio_string(&e.t),
        partner: edge_ref(scene, e.partner),
    });
    ShadowEdgeEntry::Cast(v)
}

fn touch_entry(scene: &Scene, e: &TouchEdge, tol: &mut Tolerance) -> ShadowEdgeEntry {
    let mut v = shadow_edge(scene, &e.edge, tol);
    v.source = Some(CastSource::Touch {
        t: to_ratio_string(&e.t),
        side: e.side,
    });
    ShadowEdgeEntry::Cast(v)
}

fn contact_entry(scene: &Scene, e: &ContactEdge, tol: &mut Tolerance) -> ContactEntry {
    let end = |c: &crate::shadow::ContactEnd| ContactEndEntry {
        vertex: vertex_kind(scene, &c.vertex),
        t: surd_value(&c.t),
    };
    ContactEntry {
        kind: EdgeShape::Segment,
        light: e.light,
        edge: edge_ref(scene, e.edge),
        occluders: e.occluders.iter().map(|&p| polygon_ref(scene, p)).collect(),
        range: e.range.each_ref().map(surd_value),
        ends: e.ends.each_ref().map(end),
        endpoints: surd_endpoints(&e.endpoints, tol),
    }
}

/// The shadow edges of the linear lights, per polygon of the scene (in polygon order): for each
/// light in scene order, the endpoint edges of `a` then `b`, the traced edges, the planar edges,
/// the touch edges, the contact edges.
pub(super) fn edges_by_receiver(
    scene: &Scene,
    linear: &[LinearShadows],
    tol: &mut Tolerance,
) -> Vec<Vec<ShadowEdgeEntry>> {
    let mut out = vec![Vec::new(); scene.polygons.len()];
    for l in linear {
        for (end, es) in l.endpoint_edges.iter().enumerate() {
            for e in es {
                let mut v = shadow_edge(scene, e, tol);
                v.source = Some(CastSource::Endpoint(end));
                out[e.receiver].push(ShadowEdgeEntry::Cast(v));
            }
        }
        for e in &l.traced {
            out[e.receiver].push(ShadowEdgeEntry::Traced(traced_entry(scene, e, tol)));
        }
        for e in &l.planar {
            out[e.edge.receiver].push(planar_entry(scene, e, tol));
        }
        for e in &l.touch {
            out[e.edge.receiver].push(touch_entry(scene, e, tol));
        }
        for e in &l.contact {
            out[e.receiver].push(ShadowEdgeEntry::Contact(contact_entry(scene, e, tol)));
        }
    }
    out
}

/// A linear light's entry in the report's `lights`.
pub(super) fn light_entry(l: &LinearShadows, scene: &Scene) -> LinearLightEntry {
    let f64s = |p: &[Q; 3]| p.each_ref().map(RationalBackend::to_f64);
    let cs = &l.critical_stats;
    let st = &l.stats;
    LinearLightEntry {
        light: l.light,
        ends: Endpoints {
            exact: [exact_point(&l.ends[0]), exact_point(&l.ends[1])],
            f64: [f64s(&l.ends[0]), f64s(&l.ends[1])],
        },
        critical_points: l
            .critical
            .iter()
            .map(|c| critical_entry(scene, c))
            .collect(),
        intervals: st.intervals,
        shadow_edges: LinearEdgeCounts {
            endpoint: l.endpoint_edges[0].len() + l.endpoint_edges[1].len(),
            traced: st.traced,
            conics: st.conics,
            planar: st.planar,
            closing: st.closing,
            touch: st.touch,
            contact: st.contact,
        },
        touch_points: st.touch_points,
        crossings: st.crossings,
        maps: MapUse {
            built: st.maps_built,
            reused: st.maps_reused,
        },
        search: cs.clone(),
        skipped: SkippedCounts {
            degenerate_vertices: st.degenerate_vertices,
            on_receiver_boundary: st.on_receiver_boundary,
            contacts: st.contacts,
            on_light_line: st.on_light_line,
            straight_contours: st.straight_contours,
        },
    }
}

/// Counts of critical points by kind over all linear lights.
pub(super) fn critical_counts(linear: &[LinearShadows]) -> CriticalCounts {
    let count = |f: fn(&CriticalKind) -> bool| {
        linear
            .iter()
            .flat_map(|l| &l.critical)
            .filter(|c| f(&c.kind))
            .count()
    };
    CriticalCounts {
        ev: count(|k| matches!(k, CriticalKind::Ev { .. })),
        eee: count(|k| matches!(k, CriticalKind::Eee { .. })),
        face: count(|k| matches!(k, CriticalKind::Face { .. })),
    }
}

fn light_delimiter(scene: &Scene, d: &LightDelimiter) -> LightDelimiterEntry {
    match d {
        LightDelimiter::End(k) => LightDelimiterEntry::End(usize::from(*k)),
        LightDelimiter::Edges(es) => LightDelimiterEntry::Edges(edge_refs(scene, es)),
        LightDelimiter::Plane(p) => LightDelimiterEntry::Plane(polygon_ref(scene, *p)),
    }
}

/// One visible part of a linear light: exact and f64 parameters, and its two delimiters.
pub(super) fn visible_part(scene: &Scene, p: &VisiblePart) -> PartEntry {
    PartEntry {
        t: [to_ratio_string(&p.from), to_ratio_string(&p.to)],
        f64: [
            RationalBackend::to_f64(&p.from),
            RationalBackend::to_f64(&p.to),
        ],
        delimiters: p.delimiters.each_ref().map(|d| light_delimiter(scene, d)),
    }
}
