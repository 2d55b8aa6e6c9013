//! Critical points along a linear light: the sweep (`visibility::critical_points_sweep`, which
//! `linear_light_shadows` uses) vs the brute force (`visibility::critical_points`, every edge
//! triple), side by side on the same scenes; and `linear_light_shadows` on each. Report:
//! `docs/bench/linear-light.md` (scene sizes and counts there come from
//! `examples/linear_light_report.rs`).

#[path = "support/box_stack.rs"]
mod box_stack;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use penumbra::scene::grid::{box_stack_linear_benchmark, boxes_under_linear_light};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::linear_light_shadows;
use penumbra::visibility::{critical_points, critical_points_sweep};
use std::time::Duration;

fn stack(n: usize) -> Scene {
    box_stack_linear_benchmark(&box_stack::box_stack_obj(), n).expect("valid grid")
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("linear_light");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(5))
        .warm_up_time(Duration::from_secs(1));
    let scenes = [
        ("boxes1x1", boxes_under_linear_light(1).expect("valid")),
        ("boxes2x2", boxes_under_linear_light(2).expect("valid")),
        ("stack1", stack(1)),
    ];
    for (name, scene) in &scenes {
        let Light::Linear([a, b]) = &scene.lights[0] else {
            unreachable!("a linear light")
        };
        g.bench_with_input(BenchmarkId::new("critical/sweep", name), scene, |bn, s| {
            bn.iter(|| critical_points_sweep(s, a, b))
        });
        g.bench_with_input(
            BenchmarkId::new("critical/brute_force", name),
            scene,
            |bn, s| bn.iter(|| critical_points(s, a, b)),
        );
        g.bench_with_input(BenchmarkId::new("shadows", name), scene, |bn, s| {
            bn.iter(|| linear_light_shadows(s, 0).expect("shadows"))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
