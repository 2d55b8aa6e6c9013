//! `point_light_shadows` of the box-stack grid (the AWG comparison's scene,
//! `benches/cgal.rs`) called repeatedly on one thread: a harness for profilers.
//!
//! `cargo run --release --example point_light_profile -- [grid_step] [calls]` (default 1 200)
//! prints the mean and least wall time per call and the pipeline's own phase timings. Under
//! `valgrind --tool=callgrind` it counts instructions, which unlike times do not move with the
//! machine's load (`docs/bench/cgal.md` quotes instructions per call).

#[path = "../benches/support/box_stack.rs"]
mod box_stack;

use penumbra::scene::grid::box_stack_benchmark;
use penumbra::shadow::{point_light_shadows, Options};
use std::time::Instant;

fn main() {
    let arg = |k: usize, default: usize| -> usize {
        std::env::args()
            .nth(k)
            .and_then(|s| s.parse().ok())
            .unwrap_or(default)
    };
    let (step, calls) = (arg(1, 1), arg(2, 200).max(1));
    let scene = box_stack_benchmark(&box_stack::box_stack_obj(), step).expect("benchmark scene");
    let opts = Options {
        threads: Some(1),
        ..Default::default()
    };
    let start = Instant::now();
    let mut least = f64::MAX;
    let mut phases = [0f64; 3];
    for _ in 0..calls {
        let t = Instant::now();
        let s = point_light_shadows(&scene, &opts).expect("shadows");
        least = least.min(t.elapsed().as_secs_f64());
        let tm = &s.timings;
        for (acc, d) in phases
            .iter_mut()
            .zip([tm.visibility, tm.shadow_edges, tm.arrangements])
        {
            *acc += d.as_secs_f64();
        }
    }
    let ms = |s: f64| s * 1e3 / calls as f64;
    println!(
        "grid {step}x{step}, {} polygons, {calls} calls: mean {:.3} ms, least {:.3} ms \
         (visibility maps {:.3}, shadow edges {:.3}, receiver arrangements {:.3})",
        scene.polygons.len(),
        ms(start.elapsed().as_secs_f64()),
        least * 1e3,
        ms(phases[0]),
        ms(phases[1]),
        ms(phases[2]),
    );
}
