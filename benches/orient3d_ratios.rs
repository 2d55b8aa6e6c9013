//! `orient3d` ratios measured interleaved: plain f64, filtered (`Point3`, raw doubles and the
//! validated `PointSet3`) and `robust`, on the inputs of `benches/kernel.rs`.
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
use penumbra::kernel::{orient3d, orient3d_doubles, orient3d_f64, Point3, PointSet3};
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

/// `PointSet3`: the static filter of a validated set (its bound fixed at construction by the
/// set's coordinate bound), the points addressed by index.
#[inline(never)]
fn point_set(set: &PointSet3, n: usize) -> i64 {
    (0..n)
        .map(|i| sgn(set.orient3d(4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3)))
        .sum()
}

/// Plain f64 on the same indexed layout as [`point_set`] (the points in one array, addressed
/// by index): the baseline with the same memory access.
#[inline(never)]
fn plain_indexed(pts: &[[f64; 3]], n: usize) -> i64 {
    (0..n)
        .map(|i| {
            sgn(orient3d_f64(
                pts[4 * i],
                pts[4 * i + 1],
                pts[4 * i + 2],
                pts[4 * i + 3],
            ))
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
    println!("| input | f64 | filtered (`Point3`) | filtered_doubles | robust | `PointSet3` | f64, indexed | `PointSet3` / f64, indexed |");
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
        let flat: Vec<[f64; 3]> = data.iter().flatten().copied().collect();
        let set = PointSet3::new(pts.iter().flatten().cloned().collect());
        let n = data.len();
        let mut best = [f64::INFINITY; 6];
        for _ in 0..ROUNDS {
            let t = [
                time(n, &mut || plain(black_box(&data))),
                time(n, &mut || filtered(black_box(&pts))),
                time(n, &mut || filtered_doubles(black_box(&data))),
                time(n, &mut || shewchuk(black_box(&data))),
                time(n, &mut || point_set(black_box(&set), n)),
                time(n, &mut || plain_indexed(black_box(&flat), n)),
            ];
            for (b, t) in best.iter_mut().zip(t) {
                *b = b.min(t);
            }
        }
        let [f, fi, fd, r, ps, fx] = best;
        let (filt, exact) = set.decisions();
        println!(
            "| {name} | {f:.2} ns | {fi:.2} ns ({:.2}×) | {fd:.2} ns ({:.2}×) | {r:.2} ns ({:.2}×) | {ps:.2} ns ({:.2}×) | {fx:.2} ns ({:.2}×) | {:.2}× |",
            fi / f,
            fd / f,
            r / f,
            ps / f,
            fx / f,
            ps / fx
        );
        eprintln!("{name}: PointSet3 decisions filtered {filt}, exact {exact}");
    }
}
