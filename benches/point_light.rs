//! Point-light shadows on the public discontinuity-meshing benchmark's box-stack grids
//! (`../shared/testdata/discontinuitymesh/`), filtered vs always-exact, side by side.
//!
//! The benchmark's light is a distant sun; penumbra's point-light pipeline uses a point light
//! placed along the sun direction (azimuth 210°, elevation 65°) 200 units above the grid's
//! centre. Report: `docs/bench/point-light.md`.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use penumbra::kernel::Point3;
use penumbra::num::{filter, parse_rational, RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{point_light_shadows, Options};
use std::time::Duration;

/// The box-stack mesh: exact vertices and faces (1-based OBJ indices made 0-based).
fn box_stack() -> (Vec<[Q; 3]>, Vec<Vec<usize>>) {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/testdata/discontinuitymesh/box-stack.obj"
    );
    let text = std::fs::read_to_string(path).expect("box-stack.obj next to the repository");
    let mut vs = Vec::new();
    let mut fs = Vec::new();
    for line in text.lines() {
        let mut t = line.split_whitespace();
        match t.next() {
            Some("v") => {
                let c: Vec<Q> = t.take(3).map(|x| parse_rational::<Q>(x).unwrap()).collect();
                vs.push([c[0].clone(), c[1].clone(), c[2].clone()]);
            }
            Some("f") => fs.push(
                t.map(|x| x.split('/').next().unwrap().parse::<usize>().unwrap() - 1)
                    .collect(),
            ),
            _ => {}
        }
    }
    (vs, fs)
}

/// The grid of step `n`: copy (i, j) rotated about y by ((67 i + 79 j) mod 4) · 90° and
/// translated by (10 i, 0, 10 j) — the benchmark's recipe.
pub fn grid(n: usize) -> Scene {
    let (vs, fs) = box_stack();
    let mut b = Scene::builder();
    for i in 0..n {
        for j in 0..n {
            let quarter = (67 * i + 79 * j) % 4;
            let moved: Vec<Point3<Q>> = vs
                .iter()
                .map(|[x, y, z]| {
                    let (x, z) = match quarter {
                        0 => (x.clone(), z.clone()),
                        1 => (z.clone(), -x.clone()),
                        2 => (-x.clone(), -z.clone()),
                        _ => (-z.clone(), x.clone()),
                    };
                    Point3::new([
                        x + Q::from_i64_exact(10 * i as i64),
                        y.clone(),
                        z + Q::from_i64_exact(10 * j as i64),
                    ])
                })
                .collect();
            b.add_mesh(moved, fs.clone());
        }
    }
    // Towards the sun: (cos e sin a, sin e, -cos e cos a), a = 210°, e = 65°, to 3 decimals.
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
