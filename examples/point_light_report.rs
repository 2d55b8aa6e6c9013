//! Stage times and map sizes of the point-light pipeline on the benchmark scenes, for
//! `docs/bench/point-light.md` (the filtered-vs-exact ratios come from `benches/point_light.rs`).
//!
//! `cargo run --release --example point_light_report -- [GRID_STEPS] [SOUP_SIZES]`, each a
//! comma-separated list (default `1,2,3` and `50,200`).

#[path = "../benches/support/box_stack.rs"]
mod box_stack;

use penumbra::kernel::Point3;
use penumbra::num::filter::{Arithmetic, Pred};
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::grid::box_stack_benchmark;
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{point_light_shadows, Options, Shadows};
use std::time::Instant;

fn grid(n: usize) -> Scene {
    box_stack_benchmark(&box_stack::box_stack_obj(), n).expect("valid grid")
}

/// `count` random triangles, each inside its own unit cell of a k × k × 3 block (so none
/// interpenetrate), over a floor, lit from above. Coordinates are multiples of 1/64.
fn soup(count: usize, seed: u64) -> Scene {
    let mut x = seed;
    let mut next = move || {
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (x >> 33) as i64
    };
    let k = ((count as f64 / 3.0).sqrt().ceil() as i64).max(1);
    let mut b = Scene::builder();
    let e = k * 2;
    b.add_lamina(vec![
        Point3::from_i64(-1, -1, 0),
        Point3::from_i64(e + 1, -1, 0),
        Point3::from_i64(e + 1, e + 1, 0),
        Point3::from_i64(-1, e + 1, 0),
    ]);
    let mut made = 0;
    'cells: for cz in 0..3 {
        for cy in 0..k {
            for cx in 0..k {
                if made == count {
                    break 'cells;
                }
                let base = [2 * cx, 2 * cy, 1 + 2 * cz];
                let pt = |n: &mut dyn FnMut() -> i64| {
                    Point3::new([0, 1, 2].map(|a| Q::from_ratio(64 * base[a] + 4 + n() % 120, 64)))
                };
                let (p0, p1, p2) = (pt(&mut next), pt(&mut next), pt(&mut next));
                let (a, c) = (p1.sub(&p0), p2.sub(&p0));
                let n = penumbra::kernel::vec3::cross(&a, &c);
                if n.iter().all(|v| *v == Q::from_i64_exact(0)) {
                    continue;
                }
                b.add_lamina(vec![p0, p1, p2]);
                made += 1;
            }
        }
    }
    b.add_light(Light::Point(Point3::new([
        Q::from_ratio(2 * k + 3, 3),
        Q::from_ratio(k, 2),
        Q::from_i64_exact(4 * k + 9),
    ])));
    b.build().expect("valid soup")
}

fn best_of(scene: &Scene, runs: usize, arithmetic: Arithmetic) -> (Shadows, f64) {
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..runs {
        let t = Instant::now();
        let opts = Options {
            threads: Some(1),
            arithmetic,
            ..Default::default()
        };
        let s = point_light_shadows(scene, &opts).unwrap();
        best = best.min(t.elapsed().as_secs_f64());
        last = Some(s);
    }
    (last.unwrap(), best)
}

fn row(name: &str, scene: &Scene) {
    let (s, t) = best_of(scene, 3, Arithmetic::Filtered);
    let (_, te) = best_of(scene, 3, Arithmetic::Exact);
    let m = &s.lights[0].map;
    let chart_edges: usize = m.sectors.iter().map(|x| x.arrangement.num_edges()).sum();
    println!(
        "| {name} | {} | {} / {} / {} | {chart_edges} | {} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.2} | {} / {} |",
        scene.polygons.len(),
        m.vertices.len(),
        m.edges.len(),
        m.faces.len(),
        s.edges.len(),
        s.timings.visibility.as_secs_f64() * 1e3,
        s.timings.shadow_edges.as_secs_f64() * 1e3,
        s.timings.arrangements.as_secs_f64() * 1e3,
        t * 1e3,
        te * 1e3,
        te / t,
        s.stats.filtered(Pred::Orient2d),
        s.stats.exact(Pred::Orient2d),
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let list = |i: usize, default: &str| -> Vec<usize> {
        args.get(i)
            .map(String::as_str)
            .unwrap_or(default)
            .split(',')
            .filter_map(|x| x.parse().ok())
            .collect()
    };
    let (grids, soups) = (list(0, "1,2,3"), list(1, "50,200"));
    println!("| scene | faces | map V / E / F | chart edges | shadow edges | visibility ms | shadow edges ms | arrangements ms | total ms | always-exact ms | exact / filtered | orient2d filtered / exact |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for n in grids {
        row(&format!("box-stack grid N={n}"), &grid(n));
    }
    for c in soups {
        row(&format!("triangle soup {c}"), &soup(c, 7));
    }
}
