//! Inserting one light into a computed scene (`shadow::Model`) against computing every light
//! in one batch (`shadow::scene_shadows`), on the box-stack grids, one thread, for
//! `docs/bench/incremental.md`: the scene's point lights (the benchmark's, shifted along x by
//! `−6, −2, 2, 6`) with and without its linear light; the batch time of all of them, and the
//! time to insert the last light of each kind into the model of the others, against that light's
//! share of the batch (the batch time of the lights with it minus without it); the receivers
//! the insertion rebuilt, and how many of them it labelled for every light
//! (`Model::labelled_in_full`: the others took their labels from their faces before); and whether the model's report equals the batch's (statistics of
//! the decisions aside). Batch times are the best of 7 runs, with and without the light run
//! alternately (a light's share is a difference of two batch times: its noise is theirs);
//! insertion times the best of 3 (inserted, removed, inserted again).
//!
//! `cargo run --release --example incremental_lights -- [GRID_STEPS]` (comma-separated,
//! default `2,3`). `-- N repeat K` instead inserts and removes the last point light K times
//! on grid N (with the linear light; `-- N repeat K points`: without it), for a profiler:
//! `perf record --call-graph dwarf`. `-- N count with|without|insert [points]` runs one task
//! for an instruction counter (`valgrind --tool=callgrind`; `points`: the scene without its
//! linear light), which
//! `scripts/incremental-instructions` runs and subtracts.

#[path = "../benches/support/box_stack.rs"]
mod box_stack;

use penumbra::io::report::report;
use penumbra::kernel::Point3;
use penumbra::num::{RationalBackend as _, Q};
use penumbra::scene::grid::box_stack_linear_benchmark;
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{scene_shadows, Model, Options};
use std::time::Instant;

fn opts() -> Options {
    Options {
        threads: Some(1),
        ..Default::default()
    }
}

fn text(scene: &Scene, s: &penumbra::shadow::Shadows) -> String {
    let mut r = report(scene, s, false);
    r.stats.predicates = Default::default();
    r.to_json()
}

/// Best of `k` batch runs of each scene, run alternately (so that a slow spell of the machine
/// falls on both), seconds.
fn batches(a: &Scene, b: &Scene, k: usize) -> (f64, f64) {
    let time = |s: &Scene| {
        let t = Instant::now();
        scene_shadows(s, &opts()).unwrap();
        t.elapsed().as_secs_f64()
    };
    (0..k).fold((f64::INFINITY, f64::INFINITY), |(x, y), _| {
        (x.min(time(a)), y.min(time(b)))
    })
}

/// Best of `k` insertions of light `last` of `scene` into the model without it, seconds.
fn insertions(scene: &Scene, last: usize, k: usize) -> (f64, Model) {
    let mut model = Model::new(scene.without_light(last), opts()).unwrap();
    let mut best = f64::INFINITY;
    for i in 0..k {
        let t = Instant::now();
        model
            .insert_light(last, scene.lights[last].clone())
            .unwrap();
        best = best.min(t.elapsed().as_secs_f64());
        if i + 1 < k {
            model.remove_light(last).unwrap();
        }
    }
    (best, model)
}

/// `K` insertions and removals of the last point light of `scene`, timed.
fn repeat(scene: &Scene, k: usize) {
    let last = scene.lights.len() - 1;
    let mut model = Model::new(scene.without_light(last), opts()).unwrap();
    let t = Instant::now();
    for _ in 0..k {
        model
            .insert_light(last, scene.lights[last].clone())
            .unwrap();
        model.remove_light(last).unwrap();
    }
    println!(
        "{k} insertions and removals: {:.3} s",
        t.elapsed().as_secs_f64()
    );
}

/// One task for an instruction counter (`valgrind --tool=callgrind`): the batch of `scene`
/// (`with`), of `scene` without its last point light (`without`), or that and the light's
/// insertion (`insert`). Counts are deterministic on one thread, so `with − without` (the
/// light's share) and `insert − without` (its insertion) are exact differences.
fn count(scene: &Scene, task: &str) {
    let last = scene.lights.len() - 1;
    match task {
        "with" => drop(scene_shadows(scene, &opts()).unwrap()),
        "without" => drop(Model::new(scene.without_light(last), opts()).unwrap()),
        "insert" => {
            let mut model = Model::new(scene.without_light(last), opts()).unwrap();
            model
                .insert_light(last, scene.lights[last].clone())
                .unwrap();
        }
        other => panic!("count task {other}: with, without or insert"),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let repeats: Option<usize> = (args.get(2).map(String::as_str) == Some("repeat"))
        .then(|| args[3].parse().expect("repeat count"));
    let task: Option<&str> = (args.get(2).map(String::as_str) == Some("count"))
        .then(|| args.get(3).map(String::as_str).expect("count task"));
    let steps: Vec<usize> = args
        .get(1)
        .map_or("2,3", String::as_str)
        .split(',')
        .map(|s| s.parse().expect("grid steps"))
        .collect();
    if repeats.is_none() && task.is_none() {
        println!("| N | faces | lights | batch s | light | share s | batch / lights s | insert s | insert / share | rebuilt receivers | labelled in full | same report |");
        println!("|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---|");
    }
    for n in steps {
        let base = box_stack_linear_benchmark(&box_stack::box_stack_obj(), n).expect("grid");
        let Light::Linear([a, b]) = base.lights[0].clone() else {
            unreachable!()
        };
        // point lights beside the linear light's middle, at its height
        let mid: [Q; 3] = std::array::from_fn(|i| {
            (a.coords()[i].clone() + b.coords()[i].clone()) / Q::from_i64_exact(2)
        });
        let mut scene = base.clone();
        for dx in [-6i64, -2, 2, 6] {
            let mut p = mid.clone();
            p[0] += Q::from_i64_exact(dx);
            let at = scene.lights.len();
            scene = scene
                .with_light(at, Light::Point(Point3::new(p)))
                .expect("valid light");
        }
        let points = scene.without_light(0);
        let only_points = args.get(4).map(String::as_str) == Some("points");
        if let Some(k) = repeats {
            repeat(if only_points { &points } else { &scene }, k);
            continue;
        }
        if let Some(t) = task {
            count(if only_points { &points } else { &scene }, t);
            continue;
        }
        for (name, scene, last) in [
            ("point (points only)", &points, points.lights.len() - 1),
            ("point", &scene, scene.lights.len() - 1),
            ("linear", &scene, 0),
        ] {
            let without = scene.without_light(last);
            let (all, rest) = batches(scene, &without, 7);
            let share = all - rest;
            let (insert, model) = insertions(scene, last, 3);
            let same = text(model.scene(), model.shadows())
                == text(scene, &scene_shadows(scene, &opts()).unwrap());
            println!(
                "| {n} | {} | {} | {all:.3} | {name} | {share:.3} | {:.3} | {insert:.3} | {:.2} | {} of {} | {} | {same} |",
                scene.polygons.len(),
                scene.lights.len(),
                all / scene.lights.len() as f64,
                insert / share,
                model.recomputed().len(),
                scene.polygons.len(),
                model.labelled_in_full().len()
            );
        }
    }
}
