//! `orient3d` ratios measured interleaved: plain f64, filtered (`Point3` and raw doubles) and
//! `robust`, on the inputs of `benches/kernel.rs`.
//!
//! On a shared VM the machine's speed changes between criterion's back-to-back groups (a
//! group's plain-f64 median moved between 6 and 11 ns from one run to the next), so ratios of
//! separately measured medians carry that drift. Here every round times each variant once
//! (`ROUNDS` rounds of `REPS` batches of 1000 calls), in turn, and each variant keeps its
//! fastest round: the variants see the same machine, and the minimum discards the rounds
//! another job slowed down. Run with `cargo bench --bench orient3d_ratios`; pin it for steadier
//! numbers (`taskset -c 1 cargo bench --bench orient3d_ratios`).

#[path = "../tests/common/kernel_inputs.rs"]
mod kernel_inputs;

use kernel_inputs::*;
use penumbra::kernel::{orient3d, orient3d_doubles, orient3d_f64, Point3};
use penumbra::num::{Sign, Q};
use std::hint::black_box;
use std::time::Instant;

const ROUNDS: usize = 40;
const REPS: usize = 100;

fn sgn(s: Sign) -> i64 {
    s.as_i32() as i64
}

#[inline(never)]
fn plain(d: &[Quad]) -> i64 {
    d.iter()
        .map(|q| sgn(orient3d_f64(q[0], q[1], q[2], q[3])))
        .sum()
}

#[inline(never)]
fn filtered(d: &[[Point3<Q>; 4]]) -> i64 {
    d.iter().map(|[p, q, r, s]| sgn(orient3d(p, q, r, s))).sum()
}

#[inline(never)]
fn filtered_doubles(d: &[Quad]) -> i64 {
    d.iter()
        .map(|q| sgn(orient3d_doubles(&q[0], &q[1], &q[2], &q[3]).expect("finite")))
        .sum()
}

#[inline(never)]
fn shewchuk(d: &[Quad]) -> i64 {
    let c = |p: [f64; 3]| robust::Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    };
    d.iter()
        .map(|q| {
            let v = -robust::orient3d(c(q[0]), c(q[1]), c(q[2]), c(q[3]));
            (v > 0.0) as i64 - (v < 0.0) as i64
        })
        .sum()
}

/// Diagnostic, not an API: what a *static* filter would cost, one whose bound is fixed by a
/// known bound on the coordinates instead of computed from each call's differences. All the
/// inputs lie in `[-1, 1]`, so every difference is at most 2 in magnitude and CGAL's bound
/// with all three column maxima replaced by 2, `5.1107e-15 · 8` (doubled here for the
/// underflow terms the per-call thresholds exclude), decides; abstentions go to the filtered
/// path. The caller must guarantee the bound, which is why penumbra does not offer it.
#[inline(never)]
fn static_bound(d: &[Quad]) -> i64 {
    const EPS: f64 = 2.0 * 5.110_712_782_997_33e-15 * 8.0;
    d.iter()
        .map(|q| {
            let [p, a, b, c] = *q;
            let v = |x: [f64; 3], i: usize| x[i] - p[i];
            let m01 = v(a, 0) * v(b, 1) - v(b, 0) * v(a, 1);
            let m02 = v(a, 0) * v(c, 1) - v(c, 0) * v(a, 1);
            let m12 = v(b, 0) * v(c, 1) - v(c, 0) * v(b, 1);
            let det = m01 * v(c, 2) - m02 * v(b, 2) + m12 * v(a, 2);
            if det.abs() > EPS {
                (det > 0.0) as i64 - (det < 0.0) as i64
            } else {
                sgn(orient3d_doubles(&q[0], &q[1], &q[2], &q[3]).expect("finite"))
            }
        })
        .sum()
}

/// Nanoseconds per call of one batch run `REPS` times.
fn time(n: usize, f: &mut dyn FnMut() -> i64) -> f64 {
    let t = Instant::now();
    let mut acc = 0;
    for _ in 0..REPS {
        acc += f();
    }
    black_box(acc);
    t.elapsed().as_nanos() as f64 / (REPS * n) as f64
}

fn main() {
    println!("| input | f64 | filtered | filtered_doubles | robust | filtered / robust | filtered_doubles / robust | static bound (diagnostic) |");
    println!("|---|---|---|---|---|---|---|---|");
    for (name, data) in [
        ("random", orient_random(1000, 1)),
        ("near_degenerate", orient_near_degenerate(1000, 2)),
        ("degenerate", orient_degenerate(1000, 3)),
    ] {
        let pts: Vec<[Point3<Q>; 4]> = data
            .iter()
            .map(|q| q.map(|p| Point3::from_f64(p[0], p[1], p[2]).expect("finite")))
            .collect();
        let n = data.len();
        let unit = data.iter().flatten().flatten().all(|x| x.abs() <= 1.0);
        let mut best = [f64::INFINITY; 5];
        for _ in 0..ROUNDS {
            let t = [
                time(n, &mut || plain(black_box(&data))),
                time(n, &mut || filtered(black_box(&pts))),
                time(n, &mut || filtered_doubles(black_box(&data))),
                time(n, &mut || shewchuk(black_box(&data))),
                if unit {
                    time(n, &mut || static_bound(black_box(&data)))
                } else {
                    f64::NAN
                },
            ];
            for (b, t) in best.iter_mut().zip(t) {
                *b = b.min(t);
            }
        }
        let [f, fi, fd, r, st] = best;
        let st = if unit {
            format!("{st:.2} ns ({:.2}×)", st / f)
        } else {
            "— (inputs not in [-1, 1])".to_string()
        };
        println!(
            "| {name} | {f:.2} ns | {fi:.2} ns ({:.2}×) | {fd:.2} ns ({:.2}×) | {r:.2} ns ({:.2}×) | {:.2}× | {:.2}× | {st} |",
            fi / f,
            fd / f,
            r / f,
            fi / r,
            fd / r
        );
    }
}
