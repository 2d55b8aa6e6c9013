//! Point-light shadows on the public discontinuity-meshing benchmark's box-stack grids
//! (`../shared/testdata/discontinuitymesh/`), filtered vs always-exact, side by side.
//!
//! The benchmark's light is a distant sun; penumbra's point-light pipeline uses a point light
//! placed along the sun direction (azimuth 210°, elevation 65°) 200 units from the grid's
//! centre (`scene::grid::box_stack_benchmark`). Report: `docs/bench/point-light.md`.

#[path = "support/box_stack.rs"]
mod box_stack;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use penumbra::num::filter::Arithmetic;
use penumbra::scene::grid::box_stack_benchmark;
use penumbra::scene::Scene;
use penumbra::shadow::{point_light_shadows, Options};
use std::time::Duration;

/// The benchmark scene of step `n` (`penumbra::scene::grid::box_stack_benchmark`).
pub fn grid(n: usize) -> Scene {
    box_stack_benchmark(&box_stack::box_stack_obj(), n).expect("valid grid")
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("point_light/box_stack");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(8))
        .warm_up_time(Duration::from_secs(1));
    for n in [1usize, 2, 3] {
        let scene = grid(n);
        let faces = scene.polygons.len();
        for mode in [Arithmetic::Filtered, Arithmetic::Exact] {
            let opts = Options {
                threads: Some(1),
                arithmetic: mode,
                ..Default::default()
            };
            let name = if mode == Arithmetic::Exact {
                "always_exact"
            } else {
                mode.name()
            };
            g.bench_with_input(BenchmarkId::new(name, faces), &scene, |b, s| {
                b.iter(|| point_light_shadows(s, &opts).unwrap())
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
