//! Point-light shadows on the public discontinuity-meshing benchmark's box-stack grids
//! (`../shared/testdata/discontinuitymesh/`), filtered vs always-exact, side by side.
//!
//! The benchmark's light is a distant sun; penumbra's point-light pipeline uses a point light
//! placed along the sun direction (azimuth 210°, elevation 65°) 200 units above the grid's
//! centre. Report: `docs/bench/point-light.md`.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use penumbra::kernel::Point3;
use penumbra::num::{filter, RationalBackend, Q};
use penumbra::scene::grid::{add_box_stack_grid, read_obj};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{point_light_shadows, Options};
use std::time::Duration;

/// The grid of step `n` (the benchmark's recipe) with a point light towards the sun.
pub fn grid(n: usize) -> Scene {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/testdata/discontinuitymesh/box-stack.obj"
    );
    let text = std::fs::read_to_string(path).expect("box-stack.obj in ../shared/testdata");
    let (vs, fs) = read_obj(&text, path).expect("valid OBJ");
    let mut b = Scene::builder();
    add_box_stack_grid(&mut b, &vs, &fs, n);
    // Towards the sun: (cos e sin a, sin e, -cos e cos a), a = 210°, e = 65°, to 3 decimals,
    // 200 units from the grid's centre.
    let c = 5.0 * (n as f64 - 1.0);
    let at = |v: f64, d: f64| {
        Q::from_f64_exact(((c * d + 200.0 * v) * 1000.0).round() / 1000.0).unwrap()
    };
    b.add_light(Light::Point(Point3::new([
        at(-0.211, 1.0),
        at(0.906, 0.0),
        at(0.366, 1.0),
    ])));
    b.build().expect("valid grid")
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("point_light/box_stack");
    g.sample_size(10)
        .measurement_time(Duration::from_secs(8))
        .warm_up_time(Duration::from_secs(1));
    for n in [1usize, 2, 3] {
        let scene = grid(n);
        let faces = scene.polygons.len();
        let opts = Options { threads: Some(1) };
        g.bench_with_input(BenchmarkId::new("filtered", faces), &scene, |b, s| {
            filter::set_always_exact(false);
            b.iter(|| point_light_shadows(s, &opts).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("always_exact", faces), &scene, |b, s| {
            filter::set_always_exact(true);
            b.iter(|| point_light_shadows(s, &opts).unwrap());
            filter::set_always_exact(false);
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
