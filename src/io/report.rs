//! `report.json` of `penumbra shadows` (schema: `docs/report.md`).
//!
//! The report is deterministic: the same scene gives the same bytes whatever the thread count
//! (wall-clock times are added only on request).

use super::report_linear;
use crate::arrangement::UnifiedArrangement;
use crate::kernel::{drop_axis, Point2};
use crate::num::{to_ratio_string, RationalBackend, Surd, Q};
use crate::scene::{EdgeId, PolygonId, Scene, VertexId};
use crate::shadow::{
    degree_histogram, Delimiter, FaceLight, ReceiverArrangement, ShadowEdge, Shadows,
};
use crate::visibility::VertexKind;
use serde_json::{json, Map, Value};

/// Upper bound on the distance between exact points and their f64 rendering, kept while
/// writing.
#[derive(Default)]
pub(super) struct Tolerance(f64);

impl Tolerance {
    /// The f64 point of an exact one, recording the rounding distance (an upper bound: the sum
    /// of the per-coordinate errors, rounded up).
    pub(super) fn point(&mut self, x: &[Q; 3]) -> Value {
        self.point_within(x, 0.0)
    }

    /// [`Tolerance::point`] for an exact point that itself stands within `extra` of the
    /// geometry it draws (a polyline point of a curved face boundary): records its rounding
    /// plus `extra`.
    pub(super) fn point_within(&mut self, x: &[Q; 3], extra: f64) -> Value {
        self.record(
            x.iter().map(|c| {
                let f = RationalBackend::to_f64(c);
                let e = match Q::from_f64_exact(f) {
                    Some(q) => RationalBackend::to_f64(&(q - c.clone()).abs()).next_up(),
                    None => f64::INFINITY,
                };
                (f, e)
            }),
            extra,
        )
    }

    /// The f64 point of an exact surd point, recording an upper bound on the rounding
    /// distance (from the surds' enclosing intervals).
    pub(super) fn surd_point(&mut self, x: &[Surd<Q>; 3]) -> Value {
        self.record(
            x.iter().map(|c| {
                let f = c.to_f64();
                let iv = c.enclose();
                let e = (f - iv.lo()).abs().max((iv.hi() - f).abs());
                (
                    f,
                    if e.is_finite() {
                        e.next_up()
                    } else {
                        f64::INFINITY
                    },
                )
            }),
            0.0,
        )
    }

    /// The coordinates `(value, error bound)` as a JSON point; their summed bound plus `extra`
    /// (rounded up) raises the tolerance.
    fn record(&mut self, coords: impl Iterator<Item = (f64, f64)>, extra: f64) -> Value {
        let mut err = extra;
        let out: Vec<Value> = coords
            .map(|(f, e)| {
                err = (err + e).next_up();
                json!(f)
            })
            .collect();
        if err > self.0 {
            self.0 = err;
        }
        Value::Array(out)
    }
}

pub(super) fn f64_point(x: &[Q; 3]) -> Value {
    Value::Array(
        x.iter()
            .map(|c| json!(RationalBackend::to_f64(c)))
            .collect(),
    )
}

pub(super) fn exact_point(x: &[Q; 3]) -> Value {
    json!([
        to_ratio_string(&x[0]),
        to_ratio_string(&x[1]),
        to_ratio_string(&x[2])
    ])
}

pub(super) fn vertex_ref(scene: &Scene, v: VertexId) -> Value {
    let s = scene
        .solids
        .iter()
        .position(|s| s.vertices.contains(&v))
        .expect("vertex of a solid");
    json!({"solid": s, "vertex": v - scene.solids[s].vertices.start})
}

pub(super) fn edge_ref(scene: &Scene, e: EdgeId) -> Value {
    let ed = &scene.edges[e];
    let s = scene.polygons[ed.polygons[0]].solid;
    let base = scene.solids[s].vertices.start;
    json!({"solid": s, "vertices": [ed.a - base, ed.b - base]})
}

pub(super) fn polygon_ref(scene: &Scene, p: PolygonId) -> Value {
    json!({"solid": scene.polygons[p].solid, "face": scene.polygons[p].face})
}

/// A map vertex's definition: `{"real": vertex}` or `{"apparent": [edges]}`.
pub(super) fn vertex_kind(scene: &Scene, k: &VertexKind) -> Value {
    match k {
        VertexKind::Real(v) => json!({"real": vertex_ref(scene, *v)}),
        VertexKind::Apparent(es) => {
            json!({"apparent": es.iter().map(|&e| edge_ref(scene, e)).collect::<Vec<_>>()})
        }
    }
}

fn delimiter(scene: &Scene, d: &Delimiter) -> Value {
    json!({"vertex": vertex_kind(scene, &d.vertex), "lambda": d.lambda.map(|e| edge_ref(scene, e))})
}

pub(super) fn shadow_edge(scene: &Scene, e: &ShadowEdge, tol: &mut Tolerance) -> Value {
    json!({
        "kind": "segment",
        "light": e.light,
        "occluder": polygon_ref(scene, e.occluder),
        "casting_edges": e.casting.iter().map(|&c| edge_ref(scene, c)).collect::<Vec<_>>(),
        "delimiters": [delimiter(scene, &e.delimiters[0]), delimiter(scene, &e.delimiters[1])],
        "endpoints": {
            "exact": [exact_point(e.endpoints[0].coords()), exact_point(e.endpoints[1].coords())],
            "f64": [tol.point(e.endpoints[0].coords()), tol.point(e.endpoints[1].coords())],
        },
    })
}

fn unit_normal(n: &[Q; 3]) -> Value {
    let f = |c: &Q| RationalBackend::to_f64(c);
    let v = glam::DVec3::new(f(&n[0]), f(&n[1]), f(&n[2])).normalize();
    json!([v.x, v.y, v.z])
}

/// The bounded faces of a receiver's arrangement: boundary cycles as f64 points in space,
/// the exact sample point, the lights seen, and what the face sees of every light (scene
/// order). Curved boundaries are polylines within `2⁻¹⁶` of the receiver's extent in its
/// plane ([`UnifiedArrangement::face_rings`]: a proven bound, both ways), times 2 for the lift
/// into space (the dropped axis is the normal's dominant one, so the lift stretches lengths
/// by at most `√3`); each point records that bound plus its rounding in `boundary_tolerance`.
fn receiver_faces(scene: &Scene, ra: &ReceiverArrangement, tol: &mut Tolerance) -> Vec<Value> {
    let pts: Vec<Point2<Q>> = scene
        .polygon_points(ra.polygon)
        .map(|p| drop_axis(p.coords(), ra.axis))
        .collect();
    let extent = [0, 1]
        .into_iter()
        .map(|i| {
            let lo = pts.iter().map(|p| p.coords()[i].clone()).min();
            let hi = pts.iter().map(|p| p.coords()[i].clone()).max();
            hi.expect("a polygon") - lo.expect("a polygon")
        })
        .max()
        .expect("two axes");
    let target = extent / Q::from_i64_exact(65536);
    let lift = |x: &[Q; 2]| ra.lift(scene, &Point2::new(x.clone()));
    let arr: &UnifiedArrangement = &ra.arrangement;
    (0..ra.faces.len())
        .map(|k| {
            let (outer, holes) = match arr.face_rings(ra.faces[k].face, &target) {
                Some(rings) => {
                    let extra = (RationalBackend::to_f64(&rings.bound) * 2.0).next_up();
                    let mut ring = |r: &[[Q; 2]]| -> Value {
                        Value::Array(r.iter().map(|p| tol.point_within(&lift(p), extra)).collect())
                    };
                    let outer = ring(&rings.outer);
                    let holes: Vec<Value> = rings.holes.iter().map(|h| ring(h)).collect();
                    (outer, Value::Array(holes))
                }
                None => (Value::Null, Value::Null),
            };
            let x = ra.sample_point(scene, k);
            let lights = ra.face_lights_at(scene, k, Some(&x));
            let seen = FaceLight::seen(&lights);
            let lights: Vec<Value> = lights
                .iter()
                .map(|l| match l {
                    FaceLight::Point { light, seen } => {
                        json!({"light": light, "kind": "point", "seen": seen})
                    }
                    FaceLight::Linear { light, parts } => json!({
                        "light": light,
                        "kind": "linear",
                        "parts": parts.iter().map(|p| report_linear::visible_part_json(scene, p)).collect::<Vec<_>>(),
                    }),
                })
                .collect();
            json!({
                "outer": outer,
                "holes": holes,
                "sample_point": exact_point(&x),
                "lights_seen": seen,
                "lights": lights,
            })
        })
        .collect()
}

/// The version of the report's layout (`docs/report.md`): 2 since one arrangement per
/// receiver holds every light's edges and every face lists every light (1: separate
/// `linear_arrangement` and `linear_faces`, without this field).
pub const SCHEMA_VERSION: u32 = 2;

/// The report of a run (point and linear lights). `timings` adds wall-clock times (which makes the report
/// differ between runs).
pub fn report(scene: &Scene, s: &Shadows, timings: bool) -> Value {
    let mut tol = Tolerance::default();
    let mut linear_edges = report_linear::edges_by_receiver(scene, &s.linear, &mut tol);
    let mut receivers = Vec::with_capacity(s.receivers.len());
    let mut max_degree_hist: std::collections::BTreeMap<usize, usize> = Default::default();
    let mut matched = 0;
    for ra in &s.receivers {
        let r = ra.polygon;
        let poly = &scene.polygons[r];
        let faces = receiver_faces(scene, ra, &mut tol);
        for (d, c) in &degree_histogram(&ra.arrangement) {
            *max_degree_hist.entry(*d).or_insert(0) += c;
        }
        matched += ra.matched_endpoints;
        let mut shadow: Vec<Value> = ra
            .shadow
            .iter()
            .map(|&i| shadow_edge(scene, &s.edges[i], &mut tol))
            .collect();
        shadow.append(&mut linear_edges[r]);
        receivers.push(json!({
            "solid": poly.solid,
            "face": poly.face,
            "normal": unit_normal(&poly.normal),
            "polygon": scene.polygon_points(r).map(|p| f64_point(p.coords())).collect::<Vec<_>>(),
            "shadow_edges": shadow,
            "arrangement": counts(ra),
            "faces": faces,
        }));
    }
    let mut lights: Vec<Value> = s
        .lights
        .iter()
        .map(|l| {
            let m = &l.map;
            let real = m.vertices.iter().filter(|v| matches!(v.kind, VertexKind::Real(_))).count();
            json!({
                "light": l.index,
                "kind": "point",
                "position": f64_point(&l.eye),
                "visibility_map": {
                    "vertices": m.vertices.len(),
                    "real_vertices": real,
                    "apparent_vertices": m.vertices.len() - real,
                    "edges": m.edges.len(),
                    "faces": m.faces.len(),
                    "components": m.components,
                    "front_polygons": m.front_polygons,
                    "frame": m.frame.index,
                    "sector_arrangement_edges": m.sectors.iter().map(|x| x.arrangement.num_edges()).sum::<usize>(),
                },
            })
        })
        .collect();
    let map_sizes: Vec<Value> = lights
        .iter()
        .map(|l| json!({"light": l["light"].clone(), "vertices": l["visibility_map"]["vertices"].clone(),
            "edges": l["visibility_map"]["edges"].clone(), "faces": l["visibility_map"]["faces"].clone()}))
        .collect();
    lights.extend(s.linear.iter().map(|l| report_linear::light_json(l, scene)));
    lights.sort_by_key(|l| l["light"].as_u64());
    let tied = s
        .lights
        .iter()
        .map(|l| l.map.faces.iter().filter(|f| f.len() > 1).count())
        .sum::<usize>();
    let multi_cast = s.edges.iter().filter(|e| e.casting.len() > 1).count();
    let degenerate_vertices = s
        .lights
        .iter()
        .flat_map(|l| l.map.vertices.iter())
        .filter(|v| matches!(&v.kind, VertexKind::Apparent(es) if es.len() > 2))
        .count();
    let edge_on = s
        .lights
        .iter()
        .map(|l| {
            (0..scene.polygons.len())
                .filter(|&p| {
                    scene.is_front_facing(p, &crate::kernel::Point3::new(l.eye.clone()))
                        == crate::num::Sign::Zero
                })
                .count()
        })
        .sum::<usize>();
    let mut hist = Map::new();
    for (d, c) in max_degree_hist {
        hist.insert(d.to_string(), json!(c));
    }
    let linear_edge_count: usize = s.linear.iter().map(|l| l.edge_count()).sum();
    let mut stats = json!({
        "arithmetic": super::mode::Mode::of(s.arithmetic).name(),
        "predicates": s.stats.to_json(),
        "visibility_maps": map_sizes,
        "shadow_edges": s.edges.len(),
        "receivers_with_shadow_edges": s.receivers.iter().filter(|r| !r.shadow.is_empty()).count(),
        "matched_endpoints": matched,
        "arrangement_vertex_degrees": Value::Object(hist),
        "linear_light_shadow_edges": linear_edge_count,
        "critical_points": report_linear::critical_counts(&s.linear),
        "arrangements": {
            "segments": s.receivers.iter().filter(|r| r.arrangement.segments().is_some()).count(),
            "curves": s.receivers.iter().filter(|r| r.arrangement.curve_faces().is_some()).count(),
            "failed": s.receivers.iter().filter(|r| r.failure.is_some()).count(),
        },
        "stabbers": s.linear.iter().map(|l| l.critical_stats.stabbers).sum::<usize>(),
        "conics": s.linear.iter().map(|l| l.stats.conics).sum::<usize>(),
        "degeneracies": {
            "polygons_edge_on_to_a_light": edge_on,
            "map_faces_with_coplanar_ties": tied,
            "map_vertices_of_three_or_more_edges": degenerate_vertices,
            "shadow_edges_with_several_casting_edges": multi_cast,
        },
    });
    if timings {
        stats["time_ms"] = json!({
            "visibility_maps": s.timings.visibility.as_secs_f64() * 1e3,
            "shadow_edges": s.timings.shadow_edges.as_secs_f64() * 1e3,
            "arrangements": s.timings.arrangements.as_secs_f64() * 1e3,
            "linear_lights": s.timings.linear.as_secs_f64() * 1e3,
        });
    }
    json!({
        "schema_version": SCHEMA_VERSION,
        "penumbra": env!("CARGO_PKG_VERSION"),
        "scene": {
            "solids": scene.solids.len(),
            "polygons": scene.polygons.len(),
            "lights": scene.lights.len(),
        },
        "lights": lights,
        "receivers": receivers,
        "boundary_tolerance": tol.0,
        "stats": stats,
    })
}

/// A receiver's `arrangement`: `{"vertices", "edges", "faces", "max_multiplicity",
/// "vertex_degrees", "overlapping_edges", "conic_edges", "irrational_endpoint_edges",
/// "decided_in"}` (faces count the unbounded one; `decided_in`: `"coordinates"` on the segment
/// fast path, `"curve parameters"` otherwise), plus `"failure"` when the linear lights' edges
/// could not be arranged.
fn counts(ra: &ReceiverArrangement) -> Value {
    let arr = &ra.arrangement;
    let mut h = Map::new();
    for (d, c) in arr.vertex_degrees() {
        h.insert(d.to_string(), json!(c));
    }
    let mut v = json!({
        "vertices": arr.num_vertices(),
        "edges": arr.num_edges(),
        "faces": arr.num_faces(),
        "max_multiplicity": arr.max_multiplicity(),
        "vertex_degrees": Value::Object(h),
        "overlapping_edges": arr.overlapping_edges(),
        "conic_edges": ra.conic_edges,
        "irrational_endpoint_edges": ra.irrational_endpoint_edges,
        "decided_in": if arr.segments().is_some() { "coordinates" } else { "curve parameters" },
    });
    if let Some(f) = &ra.failure {
        v["failure"] = json!(f.to_string());
    }
    v
}
