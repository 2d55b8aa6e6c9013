//! penumbra against CGAL 5.5 (feature `cgal`), side by side in one run:
//! * segment arrangements: ours (`Arrangement::build`) vs CGAL's `Arrangement_2` over Epeck
//!   with multiplicity curve data, on random segment sets with many crossings and overlaps
//!   (10^3, 10^4; 10^5 with `PENUMBRA_BENCH_BIG=1`) and on the receivers' segment sets
//!   (boundary + shadow edges) of the box-stack grid;
//! * conic-arc arrangements: the linear lights' counted receivers, ours (`CurveArrangement`)
//!   vs CGAL's `Arr_conic_traits_2` over CORE;
//! * point-light shadows (`point_light_shadows`, one thread) vs the Atherton–Weiler–Greenberg
//!   baseline (our exact projections + CGAL `Polygon_set_2` per receiver and light).
//!
//! Every pair is checked for identical output before it is timed. Report: `docs/bench/cgal.md`.
//! Run: `cargo bench --features cgal --bench cgal -- --quick`.

#[path = "support/box_stack.rs"]
mod box_stack;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use penumbra::arrangement::Arrangement;
use penumbra::compare::{cgal as cg, ArrangementSummary, Region};
use penumbra::kernel::Point2;
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::grid::box_stack_benchmark;
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{point_light_shadows, Options};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::time::Duration;

type P = Point2<Q>;

/// The benchmark scene of step `n` (`penumbra::scene::grid::box_stack_benchmark`).
fn grid(n: usize) -> Scene {
    box_stack_benchmark(&box_stack::box_stack_obj(), n).expect("valid grid")
}

/// `n` random segments in a square of side 2^24 with lengths for about `n` crossings, plus
/// `n / 10` overlapping copies (a random sub-piece of an earlier segment, on its line).
fn random_segments(n: usize, seed: u64) -> Vec<[P; 2]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let side: i64 = 1 << 24;
    let len = (side as f64 * (std::f64::consts::PI / n as f64).sqrt()) as i64;
    let mut segs: Vec<[P; 2]> = Vec::with_capacity(n + n / 10);
    while segs.len() < n {
        let x = rng.gen_range(0..side);
        let y = rng.gen_range(0..side);
        let a: f64 = rng.gen_range(0.0..std::f64::consts::TAU);
        let (dx, dy) = (
            (len as f64 * a.cos()) as i64 / 4 * 4,
            (len as f64 * a.sin()) as i64 / 4 * 4,
        );
        if dx == 0 && dy == 0 {
            continue;
        }
        segs.push([P::from_i64(x, y), P::from_i64(x + dx, y + dy)]);
    }
    for _ in 0..n / 10 {
        let s = segs[rng.gen_range(0..n)].clone();
        let (a, b) = (s[0].coords(), s[1].coords());
        // the quarter points and the middle: exact points on the segment's line
        let at = |t: i64| {
            P::new([
                a[0].clone() + (b[0].clone() - a[0].clone()) * Q::from_ratio(t, 4),
                a[1].clone() + (b[1].clone() - a[1].clone()) * Q::from_ratio(t, 4),
            ])
        };
        let (t0, t1) = [(0, 2), (1, 3), (2, 4), (1, 4), (0, 3)][rng.gen_range(0..5)];
        segs.push([at(t0), at(t1)]);
    }
    segs
}

fn check_same(segs: &[[P; 2]]) -> ArrangementSummary {
    let ours = ArrangementSummary::of(&Arrangement::build(segs, &[]));
    let theirs = cg::arrangement(segs, &[]).expect("CGAL");
    assert_eq!(ours.first_difference(&theirs), None, "outputs differ");
    ours
}

fn arrangements(c: &mut Criterion) {
    let mut g = c.benchmark_group("cgal/arrangement_random");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(5))
        .warm_up_time(Duration::from_millis(500));
    let mut sizes = vec![1_000usize, 10_000];
    if std::env::var_os("PENUMBRA_BENCH_BIG").is_some() {
        sizes.push(100_000);
    }
    for n in sizes {
        let segs = random_segments(n, n as u64);
        let s = check_same(&segs);
        eprintln!(
            "random n={n} (+{} overlapping): V={} E={} F={} max multiplicity {} — identical",
            n / 10,
            s.vertices,
            s.edges,
            s.faces,
            s.max_multiplicity
        );
        g.bench_with_input(BenchmarkId::new("ours", n), &segs, |b, s| {
            b.iter(|| Arrangement::build(s, &[]))
        });
        g.bench_with_input(BenchmarkId::new("cgal", n), &segs, |b, s| {
            b.iter(|| cg::arrangement(s, &[]).unwrap())
        });
    }
    g.finish();

    let mut g = c.benchmark_group("cgal/arrangement_box_stack_receivers");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(5))
        .warm_up_time(Duration::from_millis(500));
    for n in [1usize, 2] {
        let scene = grid(n);
        let sh = point_light_shadows(
            &scene,
            &Options {
                threads: Some(1),
                ..Default::default()
            },
        )
        .unwrap();
        let sets: Vec<Vec<[P; 2]>> = sh
            .receivers
            .iter()
            .map(|r| {
                r.input_segments(&scene, &sh.edges, &sh.linear)
                    .expect("segments")
            })
            .collect();
        let total: usize = sets.iter().map(Vec::len).sum();
        for s in &sets {
            check_same(s);
        }
        eprintln!(
            "box-stack grid {n}x{n}: {} receivers, {total} segments — identical",
            sets.len()
        );
        g.bench_with_input(BenchmarkId::new("ours", total), &sets, |b, sets| {
            b.iter(|| {
                sets.iter()
                    .map(|s| Arrangement::build(s, &[]).num_faces())
                    .sum::<usize>()
            })
        });
        g.bench_with_input(BenchmarkId::new("cgal", total), &sets, |b, sets| {
            b.iter(|| {
                sets.iter()
                    .map(|s| cg::arrangement(s, &[]).unwrap().faces)
                    .sum::<usize>()
            })
        });
    }
    g.finish();
}

/// Conic-arc arrangements: the counted receivers (conic arcs, `Q(√D)` ends) of linear-light
/// scenes, ours (`CurveArrangement`, split x-monotone as CGAL's) vs CGAL's `Arr_conic_traits_2`
/// over CORE; each set checked to agree first (sets CGAL fails on are left out and counted).
fn conic_arrangements(c: &mut Criterion) {
    use penumbra::arrangement::{CurveArrangement, CurveOptions, ParamCurve};
    use penumbra::scene::grid::{box_stack_linear_benchmark, boxes_under_linear_light};
    use penumbra::shadow::{scene_shadows, Options};
    let mut g = c.benchmark_group("cgal/conic_arrangements");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(5))
        .warm_up_time(Duration::from_millis(500));
    let scenes = [
        (
            "box-stack linear N=1",
            box_stack_linear_benchmark(&box_stack::box_stack_obj(), 1).expect("valid grid"),
        ),
        (
            "3x3 boxes",
            boxes_under_linear_light(3).expect("valid grid"),
        ),
        (
            "4x4 boxes",
            boxes_under_linear_light(4).expect("valid grid"),
        ),
    ];
    let opts = CurveOptions { x_monotone: true };
    for (name, scene) in &scenes {
        let sh = scene_shadows(scene, &Options::default()).unwrap();
        let mut sets: Vec<Vec<ParamCurve>> = Vec::new();
        let mut failed = 0;
        for r in &sh.receivers {
            if r.arrangement.curve_faces().is_none() {
                continue;
            }
            let pieces = r.pieces(scene, &sh.edges, &sh.linear).unwrap();
            let curves: Option<Vec<ParamCurve>> = pieces.iter().map(|p| p.as_curve()).collect();
            let Some(curves) = curves else {
                continue; // isolated points: not taken by CGAL's conic traits here
            };
            match cg::compare_conic(&curves) {
                Ok(_) => sets.push(curves),
                Err(e) if e.starts_with("CGAL") => failed += 1,
                Err(e) => panic!("{name}: {e}"),
            }
        }
        let total: usize = sets.iter().map(Vec::len).sum();
        let conics: usize = sets.iter().flatten().filter(|c| c.is_conic()).count();
        eprintln!(
            "{name}: {} counted receivers agree ({total} curves, {conics} conic arcs); \
             CGAL failed on {failed}",
            sets.len()
        );
        if sets.is_empty() {
            continue;
        }
        g.bench_with_input(BenchmarkId::new("ours", total), &sets, |b, sets| {
            b.iter(|| {
                sets.iter()
                    .map(|s| CurveArrangement::build_with(s, &[], &opts).num_faces())
                    .sum::<usize>()
            })
        });
        g.bench_with_input(BenchmarkId::new("cgal", total), &sets, |b, sets| {
            b.iter(|| {
                sets.iter()
                    .map(|s| cg::conic_arrangement(s).unwrap().num_faces)
                    .sum::<usize>()
            })
        });
    }
    g.finish();
}

/// The AWG baseline for every point light and receiver: lit rings per (light, receiver).
fn awg_all(scene: &Scene) -> usize {
    let mut n = 0;
    for l in &scene.lights {
        let Light::Point(eye) = l else { continue };
        for r in 0..scene.polygons.len() {
            if let Some(rings) = cg::awg_lit_rings(scene, eye.coords(), r).unwrap() {
                n += rings.len();
            }
        }
    }
    n
}

fn shadows(c: &mut Criterion) {
    let mut g = c.benchmark_group("cgal/point_light_vs_awg");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(5))
        .warm_up_time(Duration::from_millis(500));
    let opts = Options {
        threads: Some(1),
        ..Default::default()
    };
    // Grid steps 1 and 2; `PENUMBRA_BENCH_AWG_MAX=N` goes up to step N.
    let max: usize = std::env::var("PENUMBRA_BENCH_AWG_MAX")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2);
    for n in 1..=max {
        let scene = grid(n);
        // identical lit regions before timing
        let sh = point_light_shadows(&scene, &opts).unwrap();
        let Light::Point(eye) = &scene.lights[0] else {
            unreachable!()
        };
        let mut compared = 0;
        for (r, rec) in sh.receivers.iter().enumerate() {
            if let Some(awg) = cg::awg_lit_region(&scene, eye.coords(), r).unwrap() {
                assert_eq!(Region::lit(rec, 0).expect("segments"), awg, "receiver {r}");
                compared += 1;
            }
        }
        let faces = scene.polygons.len();
        eprintln!(
            "box-stack grid {n}x{n}: {faces} polygons, {compared} lit receivers identical to AWG"
        );
        g.bench_with_input(BenchmarkId::new("ours", faces), &scene, |b, s| {
            b.iter(|| point_light_shadows(s, &opts).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("awg_cgal", faces), &scene, |b, s| {
            b.iter(|| awg_all(s))
        });
    }
    g.finish();
}

criterion_group!(benches, arrangements, conic_arrangements, shadows);
criterion_main!(benches);
