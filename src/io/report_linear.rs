//! The linear-light parts of `report.json` (schema: `docs/report.md`): each linear light's
//! critical points and counts, and its shadow edges — the endpoints' point-light edges, the
//! traced segments and conic arcs, the edges cast at planar critical points — exact, with
//! coordinates in `Q` or `Q(√D)`.

use super::report::{
    edge_ref, exact_point, polygon_ref, shadow_edge, vertex_kind, vertex_ref, Tolerance,
};
use crate::kernel::ConicKind;
use crate::num::{to_ratio_string, RationalBackend, Surd, Q};
use crate::scene::Scene;
use crate::shadow::{
    ContactEdge, LightDelimiter, LinearShadows, PlanarEdge, TouchEdge, TraceCurve, TraceEnd,
    TraceGenerator, TracedEdge, VisiblePart,
};
use crate::visibility::{CriticalKind, CriticalPoint};
use serde_json::{json, Value};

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

fn exact_surd_point(x: &[Surd<Q>; 3]) -> Value {
    Value::Array(x.iter().map(|c| json!(surd_string(c))).collect())
}

fn surd_value(t: &Surd<Q>) -> Value {
    json!({"exact": surd_string(t), "f64": t.to_f64()})
}

fn kind_json(scene: &Scene, k: &CriticalKind) -> Value {
    match k {
        CriticalKind::Ev { vertex, edge } => json!({
            "kind": "ev", "vertex": vertex_ref(scene, *vertex), "edge": edge_ref(scene, *edge),
        }),
        CriticalKind::Eee { edges } => json!({
            "kind": "eee", "edges": edges.iter().map(|&e| edge_ref(scene, e)).collect::<Vec<_>>(),
        }),
        CriticalKind::Face { polygon } => {
            json!({"kind": "face", "polygon": polygon_ref(scene, *polygon)})
        }
    }
}

fn critical_json(scene: &Scene, c: &CriticalPoint) -> Value {
    let mut v = kind_json(scene, &c.kind);
    v["t"] = surd_value(&c.t);
    v["changes_map"] = json!(c.changes_map);
    v
}

fn end_json(scene: &Scene, e: &TraceEnd) -> Value {
    let kinds = |ks: &[CriticalKind]| ks.iter().map(|k| kind_json(scene, k)).collect::<Vec<_>>();
    match e {
        TraceEnd::LightEnd { end, events } => json!({"light_end": end, "events": kinds(events)}),
        TraceEnd::Critical(ks) => json!({"critical": kinds(ks)}),
    }
}

fn generator_json(scene: &Scene, g: &TraceGenerator) -> Value {
    match g {
        TraceGenerator::Vertex(v) => json!({"real": vertex_ref(scene, *v)}),
        TraceGenerator::Edges(es) => {
            json!({"apparent": es.iter().map(|&e| edge_ref(scene, e)).collect::<Vec<_>>()})
        }
    }
}

fn traced_json(scene: &Scene, e: &TracedEdge, tol: &mut Tolerance) -> Value {
    let mut v = json!({
        "kind": "segment",
        "source": "traced",
        "light": e.light,
        "generator": generator_json(scene, &e.generator),
        "interval": [surd_value(&e.interval[0]), surd_value(&e.interval[1])],
        "ends": [end_json(scene, &e.ends[0]), end_json(scene, &e.ends[1])],
        "endpoints": {
            "exact": [exact_surd_point(&e.endpoints[0]), exact_surd_point(&e.endpoints[1])],
            "f64": [tol.surd_point(&e.endpoints[0]), tol.surd_point(&e.endpoints[1])],
        },
        "through": {"t": to_ratio_string(&e.through_t), "exact": exact_point(&e.through),
                    "f64": tol.point(&e.through)},
    });
    if let TraceCurve::Conic(c) = &e.curve {
        v["kind"] = json!("conic");
        v["conic"] = json!({
            "class": conic_class(c.kind),
            "frame": {"origin": exact_point(&c.origin), "e1": exact_point(&c.e1), "e2": exact_point(&c.e2)},
            "coefficients": c.coefficients.iter().map(to_ratio_string).collect::<Vec<_>>(),
        });
    }
    v
}

fn conic_class(k: ConicKind) -> &'static str {
    match k {
        ConicKind::Ellipse => "ellipse",
        ConicKind::Parabola => "parabola",
        ConicKind::Hyperbola => "hyperbola",
        ConicKind::CrossingLines => "crossing_lines",
        ConicKind::ParallelLines => "parallel_lines",
        ConicKind::OneLine => "one_line",
        ConicKind::Point => "point",
        ConicKind::Empty => "empty",
        ConicKind::WholePlane => "whole_plane",
    }
}

fn planar_json(scene: &Scene, e: &PlanarEdge, tol: &mut Tolerance) -> Value {
    let mut v = shadow_edge(scene, &e.edge, tol);
    v["source"] =
        json!({"planar": {"t": to_ratio_string(&e.t), "partner": edge_ref(scene, e.partner)}});
    v
}

fn touch_json(scene: &Scene, e: &TouchEdge, tol: &mut Tolerance) -> Value {
    let mut v = shadow_edge(scene, &e.edge, tol);
    v["source"] = json!({"touch": {"t": to_ratio_string(&e.t), "side": e.side}});
    v
}

fn contact_json(scene: &Scene, e: &ContactEdge, tol: &mut Tolerance) -> Value {
    let end = |c: &crate::shadow::ContactEnd| json!({"vertex": vertex_kind(scene, &c.vertex), "t": surd_value(&c.t)});
    json!({
        "kind": "segment",
        "source": "contact",
        "light": e.light,
        "edge": edge_ref(scene, e.edge),
        "occluders": e.occluders.iter().map(|&p| polygon_ref(scene, p)).collect::<Vec<_>>(),
        "range": [surd_value(&e.range[0]), surd_value(&e.range[1])],
        "ends": [end(&e.ends[0]), end(&e.ends[1])],
        "endpoints": {
            "exact": [exact_surd_point(&e.endpoints[0]), exact_surd_point(&e.endpoints[1])],
            "f64": [tol.surd_point(&e.endpoints[0]), tol.surd_point(&e.endpoints[1])],
        },
    })
}

/// The shadow edges of the linear lights, per polygon of the scene (in polygon order): for each
/// light in scene order, the endpoint edges of `a` then `b`, the traced edges, the planar edges,
/// the touch edges, the contact edges.
pub(super) fn edges_by_receiver(
    scene: &Scene,
    linear: &[LinearShadows],
    tol: &mut Tolerance,
) -> Vec<Vec<Value>> {
    let mut out = vec![Vec::new(); scene.polygons.len()];
    for l in linear {
        for (end, es) in l.endpoint_edges.iter().enumerate() {
            for e in es {
                let mut v = shadow_edge(scene, e, tol);
                v["source"] = json!({"endpoint": end});
                out[e.receiver].push(v);
            }
        }
        for e in &l.traced {
            out[e.receiver].push(traced_json(scene, e, tol));
        }
        for e in &l.planar {
            out[e.edge.receiver].push(planar_json(scene, e, tol));
        }
        for e in &l.touch {
            out[e.edge.receiver].push(touch_json(scene, e, tol));
        }
        for e in &l.contact {
            out[e.receiver].push(contact_json(scene, e, tol));
        }
    }
    out
}

/// A linear light's entry in the report's `lights`.
pub(super) fn light_json(l: &LinearShadows, scene: &Scene) -> Value {
    let f64s = |p: &[Q; 3]| json!(p.iter().map(RationalBackend::to_f64).collect::<Vec<_>>());
    let cs = &l.critical_stats;
    let st = &l.stats;
    json!({
        "light": l.light,
        "kind": "linear",
        "ends": {"exact": [exact_point(&l.ends[0]), exact_point(&l.ends[1])],
                 "f64": [f64s(&l.ends[0]), f64s(&l.ends[1])]},
        "critical_points": l.critical.iter().map(|c| critical_json(scene, c)).collect::<Vec<_>>(),
        "intervals": st.intervals,
        "shadow_edges": {
            "endpoint": l.endpoint_edges[0].len() + l.endpoint_edges[1].len(),
            "traced": st.traced,
            "conics": st.conics,
            "planar": st.planar,
            "closing": st.closing,
            "touch": st.touch,
            "contact": st.contact,
        },
        "touch_points": st.touch_points,
        "crossings": st.crossings,
        "maps": {"built": st.maps_built, "reused": st.maps_reused},
        "search": {
            "ev_candidates": cs.ev_candidates,
            "eee_candidates": cs.eee_candidates,
            "stabbers": cs.stabbers,
            "degenerate": cs.degenerate,
            "no_change": cs.no_change,
            "maps": cs.maps,
        },
        "skipped": {
            "degenerate_vertices": st.degenerate_vertices,
            "on_receiver_boundary": st.on_receiver_boundary,
            "contacts": st.contacts,
            "on_light_line": st.on_light_line,
            "straight_contours": st.straight_contours,
        },
    })
}

/// Counts of critical points by kind over all linear lights.
pub(super) fn critical_counts(linear: &[LinearShadows]) -> Value {
    let count = |f: fn(&CriticalKind) -> bool| {
        linear
            .iter()
            .flat_map(|l| &l.critical)
            .filter(|c| f(&c.kind))
            .count()
    };
    json!({
        "ev": count(|k| matches!(k, CriticalKind::Ev { .. })),
        "eee": count(|k| matches!(k, CriticalKind::Eee { .. })),
        "face": count(|k| matches!(k, CriticalKind::Face { .. })),
    })
}

fn light_delimiter_json(scene: &Scene, d: &LightDelimiter) -> Value {
    match d {
        LightDelimiter::End(k) => json!({"end": k}),
        LightDelimiter::Edges(es) => {
            json!({"edges": es.iter().map(|&e| edge_ref(scene, e)).collect::<Vec<_>>()})
        }
        LightDelimiter::Plane(p) => json!({"plane": polygon_ref(scene, *p)}),
    }
}

/// One visible part of a linear light: exact and f64 parameters, and its two delimiters.
pub(super) fn visible_part_json(scene: &Scene, p: &VisiblePart) -> Value {
    json!({
        "t": [to_ratio_string(&p.from), to_ratio_string(&p.to)],
        "f64": [RationalBackend::to_f64(&p.from), RationalBackend::to_f64(&p.to)],
        "delimiters": [
            light_delimiter_json(scene, &p.delimiters[0]),
            light_delimiter_json(scene, &p.delimiters[1]),
        ],
    })
}
