//! `linear_light_shadows` of a box-stack grid under the benchmark's linear light
//! (`scene::grid::box_stack_linear_benchmark`) on one thread: a harness for profilers.
//!
//! `cargo run --release --example linear_light_profile -- [grid_step] [calls]` (default 2, 1)
//! prints the time of the critical-point sweep and of the whole computation per call, and what
//! was computed. Under `valgrind --tool=callgrind` or `perf record` it shows where a linear
//! light's time goes (`docs/bench/linear-light.md`).

#[path = "../benches/support/box_stack.rs"]
mod box_stack;

use penumbra::scene::grid::box_stack_linear_benchmark;
use penumbra::scene::Light;
use penumbra::shadow::linear_light_shadows;
use penumbra::visibility::critical_points_sweep;
use std::time::Instant;

fn main() {
    let arg = |k: usize, default: usize| -> usize {
        std::env::args()
            .nth(k)
            .and_then(|s| s.parse().ok())
            .unwrap_or(default)
    };
    let (step, calls) = (arg(1, 2), arg(2, 1).max(1));
    let scene = box_stack_linear_benchmark(&box_stack::box_stack_obj(), step).expect("valid grid");
    let Light::Linear([a, b]) = &scene.lights[0] else {
        unreachable!("the benchmark's light is linear")
    };
    for _ in 0..calls {
        let t = Instant::now();
        let (cps, st) = critical_points_sweep(&scene, a, b);
        let sweep = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let s = linear_light_shadows(&scene, 0).expect("shadows");
        let total = t.elapsed().as_secs_f64();
        println!(
            "N={step}: {} faces, {} critical points, sweep {sweep:.3} s, total {total:.3} s; {st:?}; {:?}",
            scene.polygons.len(),
            cps.len(),
            s.stats
        );
    }
}
