//! `report.json` of `penumbra shadows` (schema: `docs/report.md`).
//!
//! The report is deterministic: the same scene gives the same bytes whatever the thread count
//! (wall-clock times are added only on request).

use super::report_linear;
use crate::arrangement::Arrangement;
use crate::kernel::Point2;
use crate::num::{to_ratio_string, RationalBackend, Surd, Q};
use crate::scene::{EdgeId, PolygonId, Scene, VertexId};
use crate::shadow::{
    degree_histogram, Delimiter, LinearArrangement, LinearReceiver, ShadowEdge, Shadows,
};
use crate::visibility::VertexKind;
use serde_json::{json, Map, Value};
use std::collections::BTreeMap;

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

/// `{"outer": [...], "holes": [[...], ...]}` of bounded face `f` of an arrangement: its
/// boundary cycles as f64 points in space (`lift` maps the arrangement's plane back).
pub(super) fn face_boundary(
    arr: &Arrangement,
    f: usize,
    lift: &dyn Fn(&Point2<Q>) -> [Q; 3],
    tol: &mut Tolerance,
) -> Value {
    let mut cycle = |vs: &[usize]| -> Value {
        Value::Array(vs.iter().map(|&v| tol.point(&lift(arr.point(v)))).collect())
    };
    let outer = cycle(&arr.face_outer(f).expect("bounded face"));
    let holes: Vec<Value> = arr.face_holes(f).iter().map(|h| cycle(h)).collect();
    json!({"outer": outer, "holes": holes})
}

/// The report of a run (point and linear lights). `timings` adds wall-clock times (which makes the report
/// differ between runs).
pub fn report(scene: &Scene, s: &Shadows, timings: bool) -> Value {
    let mut tol = Tolerance::default();
    let mut linear_edges = report_linear::edges_by_receiver(scene, &s.linear, &mut tol);
    let mut receivers = Vec::with_capacity(s.receivers.len());
    let mut max_degree_hist: std::collections::BTreeMap<usize, usize> = Default::default();
    let mut matched = 0;
    let mut linear_receivers = s.linear_receivers.iter().peekable();
    for ra in &s.receivers {
        let r = ra.polygon;
        let poly = &scene.polygons[r];
        let arr = &ra.arrangement;
        let lift = |p: &Point2<Q>| ra.lift(scene, p);
        let faces: Vec<Value> = ra
            .faces
            .iter()
            .map(|f| {
                let mut v = face_boundary(arr, f.face, &lift, &mut tol);
                v["lights_seen"] = json!(f.lights_seen);
                v
            })
            .collect();
        for (d, c) in &degree_histogram(arr) {
            *max_degree_hist.entry(*d).or_insert(0) += c;
        }
        matched += ra.matched_endpoints;
        let mut shadow: Vec<Value> = ra
            .shadow
            .iter()
            .map(|&i| shadow_edge(scene, &s.edges[i], &mut tol))
            .collect();
        let omitted = linear_edges[r].len();
        shadow.append(&mut linear_edges[r]);
        let mut arrangement = counts(arr);
        arrangement["omitted_shadow_edges"] = json!(omitted);
        let mut rec = json!({
            "solid": poly.solid,
            "face": poly.face,
            "normal": unit_normal(&poly.normal),
            "polygon": scene.polygon_points(r).map(|p| f64_point(p.coords())).collect::<Vec<_>>(),
            "shadow_edges": shadow,
            "arrangement": arrangement,
            "faces": faces,
        });
        if let Some(lr) = linear_receivers.peek().filter(|lr| lr.polygon == r) {
            rec["linear_arrangement"] = linear_arrangement_json(lr);
            if lr.arrangement().is_some() {
                rec["linear_faces"] = report_linear::arrangement_faces(scene, lr, &mut tol);
            } else if matches!(lr.outcome, LinearArrangement::Counted { .. }) {
                rec["linear_faces"] = report_linear::counted_faces(scene, lr, &s.linear, &mut tol);
            }
            linear_receivers.next();
        }
        receivers.push(rec);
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
        "linear_arrangements": {
            "built": s.linear_receivers.iter().filter(|r| r.arrangement().is_some()).count(),
            "counted": s.linear_receivers.iter().filter(|r| matches!(r.outcome, LinearArrangement::Counted { .. })).count(),
            "omitted": s.linear_receivers.iter().filter(|r| matches!(r.outcome, LinearArrangement::Omitted { .. })).count(),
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

/// `{"vertices", "edges", "faces", "max_multiplicity", "vertex_degrees"}` of an arrangement
/// (faces count the unbounded one).
fn counts(arr: &Arrangement) -> Value {
    let max_mult = (0..arr.num_edges())
        .map(|e| arr.edge_curves(e).len())
        .max()
        .unwrap_or(0);
    let mut h = Map::new();
    for (d, c) in degree_histogram(arr) {
        h.insert(d.to_string(), json!(c));
    }
    json!({
        "vertices": arr.num_vertices(),
        "edges": arr.num_edges(),
        "faces": arr.num_faces(),
        "max_multiplicity": max_mult,
        "vertex_degrees": Value::Object(h),
    })
}

/// A receiver's `linear_arrangement`: the counts when built (plus `overlapping_edges`, the
/// arrangement edges covered by two or more shadow edges); when counted (conic arcs, `Q(√D)`
/// ends: `"built": false, "counted": true`) the same counts without faces' boundaries; else why
/// not.
fn linear_arrangement_json(lr: &LinearReceiver) -> Value {
    match &lr.outcome {
        LinearArrangement::Built { arrangement, .. } => {
            let mut v = counts(arrangement);
            v["built"] = json!(true);
            v["shadow_edges"] = json!(lr.edges.len());
            v["overlapping_edges"] = json!((0..arrangement.num_edges())
                .filter(|&e| arrangement.edge_curves(e).len() > 1)
                .count());
            v
        }
        LinearArrangement::Counted {
            arrangement,
            conics,
            irrational,
            ..
        } => {
            let mut h = Map::new();
            let mut degrees: BTreeMap<usize, usize> = BTreeMap::new();
            for v in &arrangement.vertices {
                *degrees.entry(v.degree).or_insert(0) += 1;
            }
            for (d, c) in degrees {
                h.insert(d.to_string(), json!(c));
            }
            json!({
                "built": false,
                "counted": true,
                "vertices": arrangement.num_vertices(),
                "edges": arrangement.num_edges(),
                "faces": arrangement.num_faces(),
                "max_multiplicity": arrangement.max_multiplicity(),
                "vertex_degrees": Value::Object(h),
                "shadow_edges": lr.edges.len(),
                "overlapping_edges": arrangement.edges.iter().filter(|e| e.curves.len() > 1).count(),
                "conic_edges": conics,
                "irrational_endpoint_edges": irrational,
            })
        }
        LinearArrangement::Omitted {
            conics,
            irrational,
            failure,
        } => json!({
            "built": false,
            "counted": false,
            "shadow_edges": lr.edges.len(),
            "conic_edges": conics,
            "irrational_endpoint_edges": irrational,
            "failure": {"edge": failure.0, "reason": failure.1.to_string()},
        }),
    }
}
