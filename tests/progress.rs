//! `Options::progress`: every stage that runs reports 0 first and its total as the largest
//! count, the totals are the scene's (point lights, polygons, linear lights), no report comes
//! from a stage the scene does not call for, and the results do not depend on the observer;
//! the command line draws no bar when stderr is not a terminal.

use penumbra::io::report::report;
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{scene_shadows, Options, Progress, Stage};
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

type Log = Arc<Mutex<Vec<(Stage, usize, usize)>>>;

fn observed(threads: usize) -> (Options, Log) {
    let log: Log = Arc::new(Mutex::new(Vec::new()));
    let to = log.clone();
    let opts = Options {
        threads: Some(threads),
        progress: Some(Progress::new(move |s, d, t| {
            to.lock().unwrap().push((s, d, t))
        })),
        ..Default::default()
    };
    (opts, log)
}

#[test]
fn every_stage_reports_from_zero_to_its_total() {
    let mut scenes: Vec<Scene> = Vec::new();
    for d in penumbra::io::demo::DEMOS {
        let scene = Scene::from_json_str(d.json, std::path::Path::new(".")).unwrap();
        if matches!(scene.lights.as_slice(), [Light::Linear(_)]) {
            scenes.push(crate::linear_arrangement::with_point_lights(d.json).0);
        }
        scenes.push(scene);
    }
    for (k, scene) in scenes.iter().enumerate() {
        let points = scene
            .lights
            .iter()
            .filter(|l| matches!(l, Light::Point(_) | Light::Distant(_)))
            .count();
        let linear = scene
            .lights
            .iter()
            .filter(|l| matches!(l, Light::Linear(_)))
            .count();
        let polygons = scene.polygons.len();
        // an area light ticks once per receiver it meshes (those it can reach)
        let plain = scene_shadows(scene, &Options::default()).unwrap();
        let reached: usize = plain.area.iter().map(|a| a.meshes.len()).sum();
        let area = scene.lights.len() - points - linear;
        let mut expect = BTreeMap::from([
            (Stage::VisibilityMaps, points),
            (Stage::ShadowEdges, points),
            (Stage::Receivers, polygons),
        ]);
        if linear > 0 {
            expect.insert(Stage::LinearLights, linear);
        }
        if area > 0 {
            expect.insert(Stage::AreaMeshes, reached);
        }
        if linear + area > 0 {
            expect.insert(Stage::LinearReceivers, polygons);
        }
        for threads in [1, 2] {
            let (opts, log) = observed(threads);
            let s = scene_shadows(scene, &opts).unwrap();
            assert_eq!(
                report(scene, &s, false),
                report(scene, &plain, false),
                "scene {k}: the observer changes nothing"
            );
            let log = log.lock().unwrap();
            let mut by: BTreeMap<Stage, Vec<(usize, usize)>> = BTreeMap::new();
            for &(st, d, t) in log.iter() {
                by.entry(st).or_default().push((d, t));
            }
            let totals: BTreeMap<Stage, usize> = by.iter().map(|(s, r)| (*s, r[0].1)).collect();
            assert_eq!(totals, expect, "scene {k}: the stages and their totals");
            for (st, reports) in &by {
                assert_eq!(reports[0].0, 0, "scene {k} {st:?}: starts at 0");
                assert!(reports.iter().all(|&(_, t)| t == expect[st]));
                let top = reports.iter().map(|r| r.0).max().unwrap();
                assert_eq!(top, expect[st], "scene {k} {st:?}: ends at its total");
                // one report per item, and the start
                assert_eq!(reports.len(), expect[st] + 1, "scene {k} {st:?}");
            }
        }
    }
}

#[test]
fn no_progress_bar_when_stderr_is_not_a_terminal() {
    let out = crate::common::cli::tmp("progress", "quiet");
    let scene = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/scenes/linear-face.json"
    );
    let (code, _, err) =
        crate::common::cli::penumbra(&["shadows", scene, "--out", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(err.is_empty(), "nothing on stderr: {err:?}");
    let _ = std::fs::remove_dir_all(&out);
}
