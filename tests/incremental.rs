//! Incremental lights (`shadow::Model`) against the batch computation (`scene_shadows`) of the
//! same final scene: lights inserted one at a time in seeded random orders, each at its final
//! position, and removed in random orders, give the batch's report byte for byte, except
//! `stats.predicates` (the decisions actually made: an insertion makes fewer); only the
//! receivers a light has edges on are rebuilt. On lattice scenes (the demos with point lights
//! added, the `boxes` example, `grid_boxes` draws with several lights) and generic rational
//! ones (the generic families' draws with point and linear lights).

use crate::common;
use penumbra::io::report::report;
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{scene_shadows, Model, ModelError, Options};

fn opts() -> Options {
    Options {
        threads: Some(2),
        ..Default::default()
    }
}

/// The report without the work counters, as text.
fn text(scene: &Scene, s: &penumbra::shadow::Shadows) -> String {
    let mut r = report(scene, s, false);
    r.stats.predicates = Default::default();
    r.to_json()
}

/// A seeded permutation of `0..n`.
fn permutation(n: usize, rng: &mut common::raycast::Rng) -> Vec<usize> {
    let mut p: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        let j = (rng.next() % (i as u64 + 1)) as usize;
        p.swap(i, j);
    }
    p
}

/// After inserting or removing `light`: the receivers labelled in full are among those
/// rebuilt, and for a point light none is, unless its curves could not be arranged — every
/// rebuilt receiver took its faces' labels of the other lights from the faces before
/// (through the arrangement's lineage; a wrong link there would show as a face linked to
/// none, or as a label differing from the batch's in the report compared after).
fn labels_taken_over(name: &str, model: &Model, light: &Light) {
    let recomputed = model.recomputed();
    for r in model.labelled_in_full() {
        assert!(
            recomputed.contains(r),
            "{name}: receiver {r} labelled, not rebuilt"
        );
    }
    if matches!(light, Light::Point(_)) {
        let failed: Vec<usize> = model
            .shadows()
            .receivers
            .iter()
            .filter(|ra| ra.failure.is_some())
            .map(|ra| ra.polygon)
            .collect();
        for r in model.labelled_in_full() {
            assert!(
                failed.contains(r),
                "{name}: receiver {r} labelled in full after a point light's change"
            );
        }
    }
}

/// `scene`'s lights inserted in `orders` random orders into the scene without lights, and
/// removed in as many random orders down to a random subset: every outcome equals the batch
/// computation. Returns the number of comparisons.
fn check(name: &str, scene: &Scene, orders: usize, rng: &mut common::raycast::Rng) -> usize {
    let n = scene.lights.len();
    let batch = text(scene, &scene_shadows(scene, &opts()).expect("batch"));
    let mut bare = scene.clone();
    bare.lights.clear();
    let mut compared = 0;
    for _ in 0..orders {
        let order = permutation(n, rng);
        let mut model = Model::new(bare.clone(), opts()).expect("no lights");
        let mut inserted: Vec<usize> = Vec::new();
        for &k in &order {
            let at = inserted.iter().filter(|&&j| j < k).count();
            model
                .insert_light(at, scene.lights[k].clone())
                .unwrap_or_else(|e| panic!("{name}: inserting light {k}: {e}"));
            inserted.insert(at, k);
            // every receiver the light has an edge on, and only those, rebuilt
            let s = model.shadows();
            let with_edges: std::collections::BTreeSet<usize> = s
                .edges
                .iter()
                .filter(|e| e.light == at)
                .map(|e| e.receiver)
                .chain(
                    s.receivers
                        .iter()
                        .filter(|r| r.linear.iter().any(|e| s.linear[e.light()].light == at))
                        .map(|r| r.polygon),
                )
                .chain(
                    s.receivers
                        .iter()
                        .filter(|r| r.area.iter().any(|e| e.light == at))
                        .map(|r| r.polygon),
                )
                .collect();
            assert_eq!(
                model.recomputed(),
                with_edges.into_iter().collect::<Vec<_>>().as_slice(),
                "{name}: light {k} inserted at {at}"
            );
            labels_taken_over(name, &model, &scene.lights[k]);
        }
        assert_eq!(
            model.scene().lights,
            scene.lights,
            "{name}: the order of the lights"
        );
        assert_eq!(
            text(model.scene(), model.shadows()),
            batch,
            "{name}: insertions in the order {order:?}"
        );
        compared += 1;
        // remove a random part, in a random order
        let keep = 1 + (rng.next() as usize) % n.max(1);
        let mut left: Vec<usize> = (0..n).collect();
        for &k in permutation(n, rng).iter().take(n - keep.min(n)) {
            let i = left.iter().position(|&j| j == k).expect("present");
            model.remove_light(i).expect("removal");
            labels_taken_over(name, &model, &scene.lights[k]);
            left.remove(i);
        }
        let mut rest = scene.clone();
        rest.lights = left.iter().map(|&k| scene.lights[k].clone()).collect();
        let expect = text(&rest, &scene_shadows(&rest, &opts()).expect("batch"));
        assert_eq!(
            text(model.scene(), model.shadows()),
            expect,
            "{name}: after removing down to {left:?}"
        );
        compared += 1;
    }
    compared
}

#[test]
fn lights_inserted_and_removed_in_any_order_equal_the_batch() {
    let mut rng = common::raycast::Rng(0x1ce5);
    let mut compared = 0;
    let mut kinds = [0usize; 2];
    let mut scenes: Vec<(String, Scene)> = Vec::new();
    for d in penumbra::io::demo::DEMOS {
        if d.name == "area-eee" && !cfg!(feature = "rug") {
            continue; // its conic arcs take minutes with the pure-Rust backend
        }
        let scene = Scene::from_json_str(d.json, std::path::Path::new(".")).unwrap();
        if matches!(scene.lights.as_slice(), [Light::Linear(_)]) {
            let (mixed, _) = crate::linear_arrangement::with_point_lights(d.json);
            scenes.push((format!("{} with point lights", d.name), mixed));
        } else if matches!(scene.lights.as_slice(), [Light::Area(_)]) {
            // the area light among a point and a linear light
            let p = |x, y, z| penumbra::kernel::Point3::from_i64(x, y, z);
            let mixed = scene
                .with_light(0, Light::Point(p(1, 1, 7)))
                .and_then(|s| s.with_light(2, Light::Linear([p(-2, 0, 6), p(2, 1, 6)])))
                .unwrap();
            scenes.push((format!("{} with point and linear lights", d.name), mixed));
        } else {
            scenes.push((d.name.to_string(), scene));
        }
    }
    scenes.push((
        "boxes".into(),
        Scene::load(std::path::Path::new("examples/scenes/boxes.json")).unwrap(),
    ));
    {
        use proptest::strategy::{Strategy, ValueTree};
        use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
        let mut runner = TestRunner::new_with_rng(
            Config::default(),
            TestRng::from_seed(RngAlgorithm::ChaCha, &[9; 32]),
        );
        let lattice = penumbra::generators::grid_boxes();
        for k in 0..4 {
            scenes.push((
                format!("grid_boxes #{k}"),
                lattice.new_tree(&mut runner).unwrap().current(),
            ));
        }
        // generic rational draws holding a point and a linear light
        // (fewer with the pure-Rust backend, several times slower on generic denominators)
        let want = if cfg!(feature = "rug") { 8 } else { 3 };
        let both = |s: &Scene| common::scenes::has_lights(s, true, true);
        for (k, s) in common::scenes::generic_draws(&mut runner, want, 200, both) {
            scenes.push((format!("generic #{k}"), s));
        }
    }
    for (name, scene) in &scenes {
        for l in &scene.lights {
            kinds[matches!(l, Light::Linear(_)) as usize] += 1;
        }
        compared += check(name, scene, 2, &mut rng);
    }
    assert!(
        compared >= 40 && kinds[0] >= 15 && kinds[1] >= if cfg!(feature = "rug") { 8 } else { 5 },
        "{compared} comparisons, {kinds:?} point / linear lights"
    );
}

/// Bad positions and invalid lights are typed errors, and leave the model as it was.
#[test]
fn bad_insertions_are_errors_that_change_nothing() {
    use penumbra::kernel::Point3;
    let p = |x, y, z| Point3::from_i64(x, y, z);
    let scene = Scene::load(std::path::Path::new("examples/scenes/boxes.json")).unwrap();
    let mut model = Model::new(scene.clone(), opts()).unwrap();
    let before = text(model.scene(), model.shadows());
    let n = scene.lights.len();
    assert!(matches!(
        model.insert_light(n + 1, Light::Point(p(0, 0, 50))),
        Err(ModelError::NoSuchPosition { index, lights }) if index == n + 1 && lights == n
    ));
    assert!(matches!(
        model.remove_light(n),
        Err(ModelError::NoSuchPosition { .. })
    ));
    assert!(matches!(
        model.insert_light(0, Light::Linear([p(0, 0, 50), p(0, 0, 50)])),
        Err(ModelError::Scene(_))
    ));
    // a degenerate area light (collinear vertices)
    assert!(matches!(
        model.insert_light(0, Light::Area(vec![p(0, 0, 50), p(1, 0, 50), p(2, 0, 50)])),
        Err(ModelError::Scene(_))
    ));
    assert_eq!(text(model.scene(), model.shadows()), before);
}
