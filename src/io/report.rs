//! `report.json` of `penumbra shadows`: the typed [`Report`] (`super::schema`, layout in
//! `docs/report.md`) built from computed [`Shadows`].
//!
//! The report is deterministic: the same scene gives the same bytes whatever the thread count
//! (wall-clock times are added only on request).

use super::report_linear;
use super::schema::IrradianceEntry;
use super::schema::{
    ArrangementCounts, CastEdge, DecidedIn, Degeneracies, Delimiter as DelimiterEntry,
    DistantLightEntry, EdgeRef, EdgeShape, Endpoints, ExactPoint, F64Point, FaceEntry,
    FaceLightEntry, LightEntry, MapCounts, MapSize, MapVertex, PathCounts, PointLightEntry,
    PolygonRef, PredicateStats, Receiver, Report, RunStats, SceneCounts, ShadowEdgeEntry, TimeMs,
    VertexRef, SCHEMA_VERSION,
};
use crate::arrangement::UnifiedArrangement;
use crate::kernel::Point2;
use crate::num::{to_ratio_string, RationalBackend, Surd, Q};
use crate::scene::{EdgeId, Light, PolygonId, Scene, VertexId};
use crate::shadow::{
    degree_histogram, Delimiter, FaceLight, FaceLights, FaceSample, ReceiverArrangement,
    ShadowEdge, Shadows,
};
use crate::visibility::VertexKind;
use std::collections::BTreeMap;

/// Upper bound on the distance between exact points and their f64 rendering, kept while
/// writing.
#[derive(Default)]
pub(super) struct Tolerance(f64);

impl Tolerance {
    /// The f64 point of an exact one, recording the rounding distance (an upper bound: the sum
    /// of the per-coordinate errors, rounded up).
    pub(super) fn point(&mut self, x: &[Q; 3]) -> F64Point {
        self.point_within(x, 0.0)
    }

    /// [`Tolerance::point`] for an exact point that itself stands within `extra` of the
    /// geometry it draws (a polyline point of a curved face boundary): records its rounding
    /// plus `extra`.
    pub(super) fn point_within(&mut self, x: &[Q; 3], extra: f64) -> F64Point {
        self.record(
            x.each_ref().map(|c| {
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
    pub(super) fn surd_point(&mut self, x: &[Surd<Q>; 3]) -> F64Point {
        self.record(
            x.each_ref().map(|c| {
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

    /// The coordinates `(value, error bound)` as a point; their summed bound plus `extra`
    /// (rounded up) raises the tolerance.
    fn record(&mut self, coords: [(f64, f64); 3], extra: f64) -> F64Point {
        let mut err = extra;
        for (_, e) in &coords {
            err = (err + e).next_up();
        }
        if err > self.0 {
            self.0 = err;
        }
        coords.map(|(f, _)| f)
    }
}

pub(super) fn f64_point(x: &[Q; 3]) -> F64Point {
    x.each_ref().map(RationalBackend::to_f64)
}

pub(super) fn exact_point(x: &[Q; 3]) -> ExactPoint {
    x.each_ref().map(to_ratio_string)
}

pub(super) fn vertex_ref(scene: &Scene, v: VertexId) -> VertexRef {
    let s = scene
        .solids
        .iter()
        .position(|s| s.vertices.contains(&v))
        .expect("vertex of a solid");
    VertexRef {
        solid: s,
        vertex: v - scene.solids[s].vertices.start,
    }
}

pub(super) fn edge_ref(scene: &Scene, e: EdgeId) -> EdgeRef {
    let ed = &scene.edges[e];
    let s = scene.polygons[ed.polygons[0]].solid;
    let base = scene.solids[s].vertices.start;
    EdgeRef {
        solid: s,
        vertices: [ed.a - base, ed.b - base],
    }
}

pub(super) fn edge_refs(scene: &Scene, es: &[EdgeId]) -> Vec<EdgeRef> {
    es.iter().map(|&e| edge_ref(scene, e)).collect()
}

pub(super) fn polygon_ref(scene: &Scene, p: PolygonId) -> PolygonRef {
    PolygonRef {
        solid: scene.polygons[p].solid,
        face: scene.polygons[p].face,
    }
}

/// A map vertex's definition: `{"real": vertex}` or `{"apparent": [edges]}`.
pub(super) fn vertex_kind(scene: &Scene, k: &VertexKind) -> MapVertex {
    match k {
        VertexKind::Real(v) => MapVertex::Real(vertex_ref(scene, *v)),
        VertexKind::Apparent(es) => MapVertex::Apparent(edge_refs(scene, es)),
    }
}

fn delimiter(scene: &Scene, d: &Delimiter) -> DelimiterEntry {
    DelimiterEntry {
        vertex: vertex_kind(scene, &d.vertex),
        lambda: d.lambda.map(|e| edge_ref(scene, e)),
    }
}

/// A shadow edge in the point-light format (no `source`).
pub(super) fn shadow_edge(scene: &Scene, e: &ShadowEdge, tol: &mut Tolerance) -> CastEdge {
    let [a, b] = &e.endpoints;
    CastEdge {
        kind: EdgeShape::Segment,
        light: e.light,
        occluder: polygon_ref(scene, e.occluder),
        casting_edges: edge_refs(scene, &e.casting),
        delimiters: e.delimiters.each_ref().map(|d| delimiter(scene, d)),
        endpoints: Endpoints {
            exact: [exact_point(a.coords()), exact_point(b.coords())],
            f64: [tol.point(a.coords()), tol.point(b.coords())],
        },
        source: None,
    }
}

fn unit_normal(n: &[Q; 3]) -> F64Point {
    let f = |c: &Q| RationalBackend::to_f64(c);
    let v = glam::DVec3::new(f(&n[0]), f(&n[1]), f(&n[2])).normalize();
    [v.x, v.y, v.z]
}

/// The bounded faces of a receiver's arrangement: boundary cycles as f64 points in space,
/// the exact sample point, the lights seen, and what the face sees of every light (scene
/// order). Curved boundaries are polylines within `2⁻¹⁶` of the receiver's extent in its
/// plane ([`UnifiedArrangement::face_rings`]: a proven bound, both ways), times 2 for the lift
/// into space (the dropped axis is the normal's dominant one, so the lift stretches lengths
/// by at most `√3`); each point records that bound plus its rounding in `boundary_tolerance`.
fn receiver_faces(
    scene: &Scene,
    ra: &ReceiverArrangement,
    views: &[FaceSample],
    tol: &mut Tolerance,
) -> Vec<FaceEntry> {
    let pts: Vec<Point2<Q>> = scene
        .polygon_points(ra.polygon)
        .map(|p| p.drop_axis(ra.axis))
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
                    let mut ring = |r: &[[Q; 2]]| -> Vec<F64Point> {
                        r.iter()
                            .map(|p| tol.point_within(&lift(p), extra))
                            .collect()
                    };
                    let outer = ring(&rings.outer);
                    let holes = rings.holes.iter().map(|h| ring(h)).collect();
                    (Some(outer), Some(holes))
                }
                None => (None, None),
            };
            let FaceSample { x, lights } = &views[k];
            let lights_seen = FaceLight::seen(lights);
            let lights = lights
                .iter()
                .map(|l| {
                    let e = l.irradiance_here(scene, ra.polygon, x);
                    let irradiance = IrradianceEntry {
                        f64: e.value,
                        error: e.error,
                    };
                    match l {
                        FaceLight::Point { light, seen } => FaceLightEntry::Point {
                            light: *light,
                            seen: *seen,
                            irradiance,
                        },
                        FaceLight::Linear { light, parts } => FaceLightEntry::Linear {
                            light: *light,
                            parts: parts
                                .iter()
                                .map(|p| report_linear::visible_part(scene, p))
                                .collect(),
                            irradiance,
                        },
                        FaceLight::Area { light, view } => {
                            let (visible_fraction, visible) =
                                super::report_area::visible(scene, view);
                            FaceLightEntry::Area {
                                light: *light,
                                visible_fraction,
                                visible,
                                irradiance,
                            }
                        }
                    }
                })
                .collect();
            FaceEntry {
                outer,
                holes,
                sample_point: exact_point(x),
                lights_seen,
                lights,
            }
        })
        .collect()
}

/// The report of a run (point and linear lights). `timings` adds wall-clock times (which makes the report
/// differ between runs).
pub fn report(scene: &Scene, s: &Shadows, timings: bool) -> Report {
    report_with(scene, s, &FaceLights::compute(scene, s), timings)
}

/// [`report`] with what the faces see computed already ([`FaceLights::compute`] of `s`):
/// a run that also draws the receivers computes it once for both.
pub fn report_with(scene: &Scene, s: &Shadows, views: &FaceLights, timings: bool) -> Report {
    let mut tol = Tolerance::default();
    let mut linear_edges = report_linear::edges_by_receiver(scene, &s.linear, &mut tol);
    let mut receivers = Vec::with_capacity(s.receivers.len());
    let mut max_degree_hist: BTreeMap<usize, usize> = BTreeMap::new();
    let mut matched = 0;
    for ra in &s.receivers {
        let r = ra.polygon;
        let poly = &scene.polygons[r];
        let faces = receiver_faces(scene, ra, views.receiver(r), &mut tol);
        for (d, c) in &degree_histogram(&ra.arrangement) {
            *max_degree_hist.entry(*d).or_insert(0) += c;
        }
        matched += ra.matched_endpoints;
        let mut shadow_edges: Vec<ShadowEdgeEntry> = ra
            .shadow
            .iter()
            .map(|&i| ShadowEdgeEntry::Cast(shadow_edge(scene, &s.edges[i], &mut tol)))
            .collect();
        shadow_edges.append(&mut linear_edges[r]);
        shadow_edges.extend(super::report_area::edges(scene, ra, &mut tol));
        receivers.push(Receiver {
            solid: poly.solid,
            face: poly.face,
            normal: unit_normal(&poly.normal),
            polygon: scene
                .polygon_points(r)
                .map(|p| f64_point(p.coords()))
                .collect(),
            shadow_edges,
            arrangement: counts(ra),
            faces,
        });
    }
    let map_counts = |m: &crate::visibility::VisibilityMap| {
        let real = m
            .vertices
            .iter()
            .filter(|v| matches!(v.kind, VertexKind::Real(_)))
            .count();
        MapCounts {
            vertices: m.vertices.len(),
            real_vertices: real,
            apparent_vertices: m.vertices.len() - real,
            edges: m.edges.len(),
            faces: m.faces.len(),
            components: m.components,
            front_polygons: m.front_polygons,
            frame: m.frame.index,
            sector_arrangement_edges: m.sectors.iter().map(|x| x.arrangement.num_edges()).sum(),
        }
    };
    let visibility_maps = s
        .lights
        .iter()
        .map(|l| MapSize {
            light: l.index,
            vertices: l.map.vertices.len(),
            edges: l.map.edges.len(),
            faces: l.map.faces.len(),
        })
        .collect();
    let mut lights: Vec<LightEntry> = s
        .lights
        .iter()
        .map(|l| match &scene.lights[l.index] {
            Light::Distant(d) => LightEntry::Distant(DistantLightEntry {
                light: l.index,
                direction: exact_point(d),
                visibility_map: map_counts(&l.map),
            }),
            _ => LightEntry::Point(PointLightEntry {
                light: l.index,
                position: f64_point(&l.eye),
                visibility_map: map_counts(&l.map),
            }),
        })
        .collect();
    lights.extend(
        s.linear
            .iter()
            .map(|l| LightEntry::Linear(report_linear::light_entry(l, scene))),
    );
    lights.extend(s.area.iter().map(|a| {
        let e = super::report_area::light_entry(scene, a);
        if scene.lights[a.light].is_distant() {
            LightEntry::DistantArea(e)
        } else {
            LightEntry::Area(e)
        }
    }));
    lights.sort_by_key(LightEntry::light);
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
                .filter(|&p| l.front_facing(p) == crate::num::Sign::Zero)
                .count()
        })
        .sum::<usize>();
    let linear_edge_count: usize = s.linear.iter().map(|l| l.edge_count()).sum();
    let stats = RunStats {
        arithmetic: super::mode::Mode::of(s.arithmetic).name().to_string(),
        predicates: PredicateStats::from(&s.stats),
        visibility_maps,
        shadow_edges: s.edges.len(),
        receivers_with_shadow_edges: s.receivers.iter().filter(|r| !r.shadow.is_empty()).count(),
        matched_endpoints: matched,
        arrangement_vertex_degrees: max_degree_hist,
        linear_light_shadow_edges: linear_edge_count,
        critical_points: report_linear::critical_counts(&s.linear),
        arrangements: PathCounts {
            segments: s
                .receivers
                .iter()
                .filter(|r| r.arrangement.segments().is_some())
                .count(),
            curves: s
                .receivers
                .iter()
                .filter(|r| r.arrangement.curve_faces().is_some())
                .count(),
            failed: s.receivers.iter().filter(|r| r.failure.is_some()).count(),
        },
        stabbers: s.linear.iter().map(|l| l.critical_stats.stabbers).sum(),
        conics: s.linear.iter().map(|l| l.stats.conics).sum(),
        degeneracies: Degeneracies {
            polygons_edge_on_to_a_light: edge_on,
            map_faces_with_coplanar_ties: tied,
            map_vertices_of_three_or_more_edges: degenerate_vertices,
            shadow_edges_with_several_casting_edges: multi_cast,
        },
        time_ms: timings.then_some(TimeMs {
            visibility_maps: s.timings.visibility.as_secs_f64() * 1e3,
            shadow_edges: s.timings.shadow_edges.as_secs_f64() * 1e3,
            arrangements: s.timings.arrangements.as_secs_f64() * 1e3,
            linear_lights: s.timings.linear.as_secs_f64() * 1e3,
            area_lights: s.timings.area.as_secs_f64() * 1e3,
        }),
    };
    Report {
        schema_version: SCHEMA_VERSION,
        penumbra: env!("CARGO_PKG_VERSION").to_string(),
        scene: SceneCounts {
            solids: scene.solids.len(),
            polygons: scene.polygons.len(),
            lights: scene.lights.len(),
        },
        lights,
        receivers,
        boundary_tolerance: tol.0,
        stats,
    }
}

/// A receiver's `arrangement` (faces count the unbounded one; `decided_in`: coordinates on
/// the segment fast path, curve parameters otherwise), with the `failure` when the linear
/// lights' edges could not be arranged.
fn counts(ra: &ReceiverArrangement) -> ArrangementCounts {
    let arr = &ra.arrangement;
    ArrangementCounts {
        vertices: arr.num_vertices(),
        edges: arr.num_edges(),
        faces: arr.num_faces(),
        max_multiplicity: arr.max_multiplicity(),
        vertex_degrees: arr.vertex_degrees(),
        overlapping_edges: arr.overlapping_edges(),
        conic_edges: ra.conic_edges,
        irrational_endpoint_edges: ra.irrational_endpoint_edges,
        decided_in: if arr.segments().is_some() {
            DecidedIn::Coordinates
        } else {
            DecidedIn::CurveParameters
        },
        failure: ra.failure.as_ref().map(|f| f.to_string()),
    }
}
