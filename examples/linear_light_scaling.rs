//! Linear light against point light on the box-stack grids, one thread, the whole pipeline
//! (`shadow::scene_shadows`: maps, shadow edges, receiver arrangements), for
//! `docs/bench/linear-light.md`: the time of each, their ratio, the growth exponent of the
//! linear light's time against faces between consecutive grids, and a digest of the report
//! without its statistics (the same digest from two builds: the same output).
//!
//! `cargo run --release --example linear_light_scaling -- [GRID_STEPS] [THREADS]`
//! (comma-separated, default `1,2,3,4`; worker threads, default 1). It uses only the public
//! API it had before the linear light's scaling work, so the same file runs on an older
//! checkout for a side-by-side table.

#[path = "../benches/support/box_stack.rs"]
mod box_stack;

use penumbra::io::report::report;
use penumbra::scene::grid::{box_stack_benchmark, box_stack_linear_benchmark};
use penumbra::scene::Scene;
use penumbra::shadow::{scene_shadows, Options};
use serde_json::Value;
use std::time::Instant;

/// The report without statistics or timings (keys that differ between builds computing the
/// same shadows).
fn strip(v: &mut Value) {
    match v {
        Value::Object(m) => {
            for k in ["search", "maps", "stats", "timings"] {
                m.remove(k);
            }
            m.values_mut().for_each(strip);
        }
        Value::Array(a) => a.iter_mut().for_each(strip),
        _ => {}
    }
}

/// FNV-1a, 64 bits.
fn digest(s: &str) -> u64 {
    s.bytes().fold(0xcbf29ce484222325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x100000001b3)
    })
}

fn run(scene: &Scene) -> (f64, u64) {
    let opts = Options {
        threads: Some(threads()),
        ..Default::default()
    };
    let t = Instant::now();
    let s = scene_shadows(scene, &opts).expect("shadows");
    let secs = t.elapsed().as_secs_f64();
    let mut r = serde_json::to_value(report(scene, &s, false)).expect("a report serializes");
    strip(&mut r);
    (secs, digest(&r.to_string()))
}

/// The worker threads (the second argument, default 1).
fn threads() -> usize {
    std::env::args()
        .nth(2)
        .map(|t| t.parse().expect("a number of threads"))
        .unwrap_or(1)
}

fn main() {
    let steps: Vec<usize> = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "1,2,3,4".into())
        .split(',')
        .map(|x| {
            x.trim()
                .parse()
                .expect("a comma-separated list of grid steps")
        })
        .collect();
    let obj = box_stack::box_stack_obj();
    println!("| N | faces | point light s | linear light s | linear / point | exponent | digest |");
    println!("|---:|---:|---:|---:|---:|---:|---|");
    let mut prev: Option<(usize, f64)> = None;
    for n in steps {
        let point = box_stack_benchmark(&obj, n).expect("valid grid");
        let linear = box_stack_linear_benchmark(&obj, n).expect("valid grid");
        let faces = linear.polygons.len();
        let (tp, _) = run(&point);
        let (tl, d) = run(&linear);
        let exponent = prev
            .map(|(f, t)| format!("{:.2}", (tl / t).ln() / (faces as f64 / f as f64).ln()))
            .unwrap_or_else(|| "—".into());
        println!(
            "| {n} | {faces} | {tp:.3} | {tl:.3} | {:.1} | {exponent} | {d:016x} |",
            tl / tp
        );
        prev = Some((faces, tl));
    }
}
