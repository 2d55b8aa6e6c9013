//! The typed report (`io::schema`): `report.json` is the serialization of a `Report`; it reads
//! back into the same value and writes the same bytes, on the demo scenes, lattice draws and
//! generic rational draws with point and linear lights, every variant of the layout met; the
//! file the command line writes is that serialization; a report of another layout or version
//! is a typed error naming what is wrong.

use crate::common;
use penumbra::io::report::report;
use penumbra::io::schema::{
    AreaDelimiterEntry, AreaEventEntry, CastSource, CriticalKindEntry, EdgeShape, FaceLightEntry,
    LightDelimiterEntry, LightEntry, Report, ReportError, ShadowEdgeEntry, TraceEndEntry,
    SCHEMA_VERSION,
};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{scene_shadows, Options};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::collections::BTreeSet;

/// The variants of the layout a report holds, by name.
fn variants(r: &Report) -> BTreeSet<&'static str> {
    let mut v = BTreeSet::new();
    let kinds = |v: &mut BTreeSet<&'static str>, ks: &[CriticalKindEntry]| {
        for k in ks {
            v.insert(match k {
                CriticalKindEntry::Ev { .. } => "critical ev",
                CriticalKindEntry::Eee { .. } => "critical eee",
                CriticalKindEntry::Face { .. } => "critical face",
            });
        }
    };
    for l in &r.lights {
        match l {
            LightEntry::Point(_) => v.insert("point light"),
            LightEntry::Area(_) => v.insert("area light"),
            LightEntry::Distant(_) => v.insert("distant light"),
            LightEntry::DistantArea(_) => v.insert("distant area light"),
            LightEntry::Linear(l) => {
                let ks: Vec<_> = l.critical_points.iter().map(|c| c.kind.clone()).collect();
                kinds(&mut v, &ks);
                v.insert("linear light")
            }
        };
    }
    for rc in &r.receivers {
        for e in &rc.shadow_edges {
            match e {
                ShadowEdgeEntry::Cast(c) => {
                    v.insert(match &c.source {
                        None => "point edge",
                        Some(CastSource::Endpoint(_)) => "endpoint edge",
                        Some(CastSource::Planar { .. }) => "planar edge",
                        Some(CastSource::Touch { .. }) => "touch edge",
                    });
                }
                ShadowEdgeEntry::Traced(t) => {
                    v.insert(match t.kind {
                        EdgeShape::Segment => "traced segment",
                        EdgeShape::Conic => "traced conic",
                    });
                    for end in &t.ends {
                        match end {
                            TraceEndEntry::Critical(ks) => {
                                kinds(&mut v, ks);
                                v.insert("end critical");
                            }
                            TraceEndEntry::LightEnd { events, .. } => {
                                kinds(&mut v, events);
                                v.insert("end light");
                            }
                        }
                    }
                }
                ShadowEdgeEntry::Contact(_) => {
                    v.insert("contact edge");
                }
                ShadowEdgeEntry::Area(a) => {
                    v.insert("area edge");
                    for e in &a.events {
                        v.insert(match e {
                            AreaEventEntry::PointEdge { .. } => "area event ve",
                            AreaEventEntry::VertexSegment { .. } => "area event ev",
                            AreaEventEntry::VertexEdge { .. } => "area event vertex-edge",
                            AreaEventEntry::Lines(_) => "area event lines",
                            AreaEventEntry::FacePlane(_) => "area event face plane",
                            AreaEventEntry::Contact(_) => "area event contact",
                            AreaEventEntry::LightPlane => "area event light plane",
                        });
                    }
                }
            }
        }
        for f in &rc.faces {
            for l in &f.lights {
                match l {
                    FaceLightEntry::Point { seen, .. } => {
                        v.insert(if *seen { "point seen" } else { "point unseen" });
                    }
                    FaceLightEntry::Linear { parts, .. } => {
                        v.insert(if parts.is_empty() {
                            "linear unseen"
                        } else {
                            "linear parts"
                        });
                        for d in parts.iter().flat_map(|p| &p.delimiters) {
                            v.insert(match d {
                                LightDelimiterEntry::End(_) => "delimiter end",
                                LightDelimiterEntry::Edges(_) => "delimiter edges",
                                LightDelimiterEntry::Plane(_) => "delimiter plane",
                            });
                        }
                    }
                    FaceLightEntry::Area { visible, .. } => {
                        v.insert(if visible.is_empty() {
                            "area unseen"
                        } else {
                            "area visible"
                        });
                        for d in visible.iter().flat_map(|p| p.delimiters.iter().flatten()) {
                            v.insert(match d {
                                AreaDelimiterEntry::LightEdge(_) => "area delimiter light edge",
                                AreaDelimiterEntry::Edges(_) => "area delimiter edges",
                                AreaDelimiterEntry::Plane(_) => "area delimiter plane",
                            });
                        }
                    }
                }
            }
        }
    }
    v
}

/// The demo scenes (the linear ones with point lights added), `lattice` grid draws and
/// `generic` rational draws holding a point and a linear light, seeded.
fn scenes(lattice: usize, generic: usize) -> Vec<(String, Scene)> {
    let mut out: Vec<(String, Scene)> = Vec::new();
    for d in penumbra::io::demo::DEMOS {
        let scene = Scene::from_json_str(d.json, std::path::Path::new(".")).unwrap();
        if matches!(scene.lights.as_slice(), [Light::Linear(_)]) {
            let (mixed, _) = crate::linear_arrangement::with_point_lights(d.json);
            out.push((format!("{} with point lights", d.name), mixed));
        }
        out.push((d.name.to_string(), scene));
    }
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[22; 32]),
    );
    let grid = penumbra::generators::grid_boxes();
    for k in 0..lattice {
        out.push((
            format!("grid_boxes #{k}"),
            grid.new_tree(&mut runner).unwrap().current(),
        ));
    }
    let both = |s: &Scene| common::scenes::has_lights(s, true, true);
    for (k, s) in common::scenes::generic_draws(&mut runner, generic, 200, both) {
        out.push((format!("generic #{k}"), s));
    }
    out
}

#[test]
fn reports_read_back_to_the_same_value_and_the_same_bytes() {
    // generic draws with GMP only (the pure-Rust backend is many times slower on them)
    let (lattice, generic) = if cfg!(feature = "rug") {
        (4, 6)
    } else {
        (2, 0)
    };
    let mut seen = BTreeSet::new();
    for (name, scene) in scenes(lattice, generic) {
        let s = scene_shadows(&scene, &Options::default()).unwrap();
        for timings in [false, true] {
            let r = report(&scene, &s, timings);
            let text = r.to_json();
            let back = Report::from_json(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(back, r, "{name}: the value read back");
            assert_eq!(back.to_json(), text, "{name}: the bytes written again");
            assert_eq!(back.stats.time_ms.is_some(), timings, "{name}");
            // what the report says agrees with the computation it serializes
            assert_eq!(back.receivers.len(), scene.polygons.len(), "{name}");
            assert_eq!(back.lights.len(), scene.lights.len(), "{name}");
            for (i, l) in back.lights.iter().enumerate() {
                assert_eq!(l.light(), i, "{name}: lights in scene order");
                let linear = matches!(scene.lights[i], Light::Linear(_));
                assert_eq!(
                    matches!(l, LightEntry::Linear(_)),
                    linear,
                    "{name}: light {i}"
                );
            }
            for (rc, ra) in back.receivers.iter().zip(&s.receivers) {
                assert_eq!(rc.faces.len(), ra.faces.len(), "{name}");
                assert_eq!(rc.arrangement.faces, ra.arrangement.num_faces(), "{name}");
                for f in &rc.faces {
                    let listed: Vec<usize> = f.lights.iter().map(|l| l.light()).collect();
                    assert_eq!(listed, (0..scene.lights.len()).collect::<Vec<_>>());
                }
            }
            seen.extend(variants(&back));
        }
    }
    // every variant of the layout the pipeline writes on these scenes went through the round
    // trip (touch edges need a light running onto a polygon in its plane: `tests/touch.rs`)
    for v in [
        "point light",
        "linear light",
        "critical ev",
        "critical eee",
        "critical face",
        "point edge",
        "endpoint edge",
        "planar edge",
        "traced segment",
        "traced conic",
        "end critical",
        "end light",
        "contact edge",
        "point seen",
        "point unseen",
        "linear parts",
        "linear unseen",
        "delimiter end",
        "delimiter edges",
        "delimiter plane",
        "area light",
        "distant light",
        "distant area light",
        "area edge",
        "area event ve",
        "area event ev",
        "area event vertex-edge",
        "area event face plane",
        "area event contact",
        "area visible",
        "area unseen",
        "area delimiter light edge",
        "area delimiter edges",
    ] {
        assert!(seen.contains(v), "no {v} met: {seen:?}");
    }
}

/// A small report's text.
fn small() -> String {
    let d = &penumbra::io::demo::DEMOS[0];
    let scene = Scene::from_json_str(d.json, std::path::Path::new(".")).unwrap();
    let s = scene_shadows(&scene, &Options::default()).unwrap();
    report(&scene, &s, false).to_json()
}

#[test]
fn another_layout_is_a_typed_error_naming_what_is_wrong() {
    let text = small();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let err = |v: &serde_json::Value| Report::from_json(&v.to_string()).unwrap_err();
    // another version
    let mut old = v.clone();
    old["schema_version"] = 1.into();
    match err(&old) {
        ReportError::Version { found, expected } => {
            assert_eq!((found, expected), (1, SCHEMA_VERSION))
        }
        e => panic!("{e}"),
    }
    assert!(err(&old).to_string().contains("schema_version 1"));
    // a missing field, an unknown one (at top level and deep inside), an unknown kind
    let mut missing = v.clone();
    missing
        .as_object_mut()
        .unwrap()
        .remove("boundary_tolerance");
    assert!(
        err(&missing).to_string().contains("boundary_tolerance"),
        "{}",
        err(&missing)
    );
    let mut extra = v.clone();
    extra["receivers"][0]["faces"][0]["lights"][0]["brightness"] = 1.into();
    assert!(
        err(&extra).to_string().contains("brightness"),
        "{}",
        err(&extra)
    );
    let mut extra = v.clone();
    extra["stats"]["colour"] = "red".into();
    assert!(
        err(&extra).to_string().contains("colour"),
        "{}",
        err(&extra)
    );
    let mut kind = v.clone();
    kind["receivers"][0]["faces"][0]["lights"][0]["kind"] = "spot".into();
    assert!(err(&kind).to_string().contains("spot"), "{}", err(&kind));
    // a known kind with another kind's fields
    let mut kind = v.clone();
    kind["receivers"][0]["faces"][0]["lights"][0]["kind"] = "area".into();
    assert!(err(&kind).to_string().contains("seen"), "{}", err(&kind));
    // not JSON
    assert!(matches!(
        Report::from_json("{\"schema_version\": 2,"),
        Err(ReportError::Json(_))
    ));
}

#[test]
fn the_command_line_writes_the_serialization_of_the_report() {
    let d = penumbra::io::demo::DEMOS
        .iter()
        .find(|d| d.json.contains("linear"))
        .expect("a linear demo");
    let (scene, _) = crate::linear_arrangement::with_point_lights(d.json);
    let dir = common::cli::tmp("schema", "mixed");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("scene.json");
    let (json, _) = crate::linear_arrangement::with_point_lights_json(d.json);
    std::fs::write(&file, json).unwrap();
    let out = dir.join("out");
    let (code, _, stderr) = common::cli::penumbra(&[
        "shadows",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    let text = std::fs::read_to_string(out.join("report.json")).unwrap();
    let read = Report::from_json(&text).unwrap();
    let s = scene_shadows(&scene, &Options::default()).unwrap();
    assert_eq!(read, report(&scene, &s, false));
    let _ = std::fs::remove_dir_all(&dir);
}
