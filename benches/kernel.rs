//! Kernel benchmarks: `orient3d` and the four-line stabber, as plain f64 / filtered / exact
//! (rug and num backends) and, for `orient3d`, Shewchuk's adaptive predicate from `robust`.
//!
//! Every measured iteration runs one whole batch of precomputed inputs (1000 point quadruples
//! or 100 line quadruples), so per-call time = reported time / batch size.
//! Inputs come from `tests/common/kernel_inputs.rs`; `tests/kernel_inputs.rs` checks (untimed)
//! that the filtered and robust answers on them are the exact ones.
//!
//! Regenerate `docs/bench/kernel.md` with
//! `cargo bench --bench kernel -- --warm-up-time 1 --measurement-time 3` then
//! `python3 docs/bench/kernel_table.py`.

#[path = "../tests/common/kernel_inputs.rs"]
mod kernel_inputs;

use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use kernel_inputs::*;
use penumbra::kernel::{
    orient3d, orient3d_doubles, orient3d_exact, orient3d_f64, orient3d_static, stab_count,
    stab_count_in, stab_flats, Flat, Line, Point3, PointSet3,
};
use penumbra::num::filter::{self, Pred};
use penumbra::num::{NumQ, RationalBackend, Sign, Q};
use std::time::Duration;

const N_ORIENT: usize = 1000;
const N_STAB: usize = 100;

fn orient_classes() -> Vec<(&'static str, Vec<Quad>)> {
    vec![
        ("random", orient_random(N_ORIENT, 1)),
        ("near_degenerate", orient_near_degenerate(N_ORIENT, 2)),
        ("degenerate", orient_degenerate(N_ORIENT, 3)),
    ]
}

fn stab_classes() -> Vec<(&'static str, Vec<Lines4>)> {
    vec![
        ("random", lines_random(N_STAB, 1000, 1)),
        (
            "near_degenerate",
            lines_near_degenerate(N_STAB, STAB_BENCH_KINDS, 2),
        ),
        ("degenerate", lines_degenerate(N_STAB, STAB_BENCH_KINDS, 3)),
    ]
}

fn pts<R: RationalBackend>(q: &Quad) -> [Point3<R>; 4] {
    q.map(|p| Point3::from_f64(p[0], p[1], p[2]).unwrap())
}

fn line_pts<R: RationalBackend>(l: &Lines4) -> [[Point3<R>; 2]; 4] {
    l.map(|pq| pq.map(|p| Point3::from_f64(p[0], p[1], p[2]).unwrap()))
}

fn flats<R: RationalBackend>(l: &Lines4) -> Vec<Flat<R>> {
    line_pts::<R>(l)
        .iter()
        .map(|pq| Flat::Line(Line::through(&pq[0], &pq[1]).unwrap()))
        .collect()
}

fn c3(p: [f64; 3]) -> robust::Coord3D<f64> {
    robust::Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    }
}

fn sgn(s: Sign) -> i64 {
    s.as_i32() as i64
}

/// Filtered/exact decision counters of one pass of the filtered predicates per class
/// (printed, for docs/bench/kernel.md).
fn counters(_c: &mut Criterion) {
    for (name, data) in orient_classes() {
        let p: Vec<[Point3<Q>; 4]> = data.iter().map(pts).collect();
        filter::take();
        for [a, b, c, d] in &p {
            black_box(orient3d(a, b, c, d));
        }
        let s = filter::take();
        let (f, e) = (s.filtered(Pred::Orient3d), s.exact(Pred::Orient3d));
        println!(
            "COUNTERS orient3d/{name}: filtered {f} exact {e} ({:.1}% filtered)",
            100.0 * f as f64 / (f + e) as f64
        );
    }
    for (name, data) in stab_classes() {
        let p: Vec<[[Point3<Q>; 2]; 4]> = data.iter().map(line_pts).collect();
        filter::take();
        for l in &p {
            black_box(stab_count(l));
        }
        let s = filter::take();
        let (f, e) = (s.filtered(Pred::Stab), s.exact(Pred::Stab));
        println!(
            "COUNTERS stab/{name}: filtered {f} exact {e} ({:.1}% filtered)",
            100.0 * f as f64 / (f + e) as f64
        );
    }
}

fn bench_orient3d(c: &mut Criterion) {
    for (name, data) in orient_classes() {
        let mut g = c.benchmark_group(format!("orient3d/{name}"));
        g.throughput(Throughput::Elements(data.len() as u64));
        let filt: Vec<[Point3<Q>; 4]> = data.iter().map(pts).collect();
        #[cfg(feature = "rug")]
        let rug: Vec<[Point3<penumbra::num::RugQ>; 4]> = data.iter().map(pts).collect();
        let num: Vec<[Point3<NumQ>; 4]> = data.iter().map(pts).collect();
        g.bench_function(BenchmarkId::from_parameter("f64"), |b| {
            b.iter(|| {
                black_box(&data)
                    .iter()
                    .map(|q| sgn(orient3d_f64(q[0], q[1], q[2], q[3])))
                    .sum::<i64>()
            })
        });
        g.bench_function(BenchmarkId::from_parameter("filtered"), |b| {
            b.iter(|| {
                black_box(&filt)
                    .iter()
                    .map(|[p, q, r, s]| sgn(orient3d(p, q, r, s)))
                    .sum::<i64>()
            })
        });
        g.bench_function(BenchmarkId::from_parameter("filtered_doubles"), |b| {
            b.iter(|| {
                black_box(&data)
                    .iter()
                    .map(|q| sgn(orient3d_doubles(&q[0], &q[1], &q[2], &q[3]).expect("finite")))
                    .sum::<i64>()
            })
        });
        // the validated set's static filter, the points addressed by index
        let set = PointSet3::new(filt.iter().flatten().cloned().collect());
        let n = data.len();
        g.bench_function(BenchmarkId::from_parameter("point_set"), |b| {
            b.iter(|| {
                let set = black_box(&set);
                (0..n)
                    .map(|i| sgn(set.orient3d(4 * i, 4 * i + 1, 4 * i + 2, 4 * i + 3)))
                    .sum::<i64>()
            })
        });
        // diagnostic: the semi-static filter alone on raw doubles (abstentions count as 0)
        g.bench_function(BenchmarkId::from_parameter("static_only"), |b| {
            b.iter(|| {
                black_box(&data)
                    .iter()
                    .map(|q| orient3d_static(q[0], q[1], q[2], q[3]).map_or(0, sgn))
                    .sum::<i64>()
            })
        });
        g.bench_function(BenchmarkId::from_parameter("robust"), |b| {
            b.iter(|| {
                black_box(&data)
                    .iter()
                    .map(|q| {
                        let v = -robust::orient3d(c3(q[0]), c3(q[1]), c3(q[2]), c3(q[3]));
                        (v > 0.0) as i64 - (v < 0.0) as i64
                    })
                    .sum::<i64>()
            })
        });
        #[cfg(feature = "rug")]
        g.bench_function(BenchmarkId::from_parameter("exact_rug"), |b| {
            b.iter(|| {
                black_box(&rug)
                    .iter()
                    .map(|[p, q, r, s]| sgn(orient3d_exact(p, q, r, s)))
                    .sum::<i64>()
            })
        });
        g.bench_function(BenchmarkId::from_parameter("exact_num"), |b| {
            b.iter(|| {
                black_box(&num)
                    .iter()
                    .map(|[p, q, r, s]| sgn(orient3d_exact(p, q, r, s)))
                    .sum::<i64>()
            })
        });
        g.finish();
    }
}

fn bench_stab(c: &mut Criterion) {
    for (name, data) in stab_classes() {
        let mut g = c.benchmark_group(format!("stab/{name}"));
        g.throughput(Throughput::Elements(data.len() as u64));
        g.sample_size(20);
        let filt: Vec<[[Point3<Q>; 2]; 4]> = data.iter().map(line_pts).collect();
        #[cfg(feature = "rug")]
        let rug: Vec<Vec<Flat<penumbra::num::RugQ>>> = data.iter().map(flats).collect();
        let num: Vec<Vec<Flat<NumQ>>> = data.iter().map(flats).collect();
        g.bench_function(BenchmarkId::from_parameter("f64"), |b| {
            b.iter(|| {
                black_box(&data)
                    .iter()
                    .map(|l| stab_count_in::<f64>(l).unwrap_or(9))
                    .sum::<usize>()
            })
        });
        g.bench_function(BenchmarkId::from_parameter("filtered"), |b| {
            b.iter(|| {
                black_box(&filt)
                    .iter()
                    .map(|l| stab_count(l).min(9))
                    .sum::<usize>()
            })
        });
        #[cfg(feature = "rug")]
        g.bench_function(BenchmarkId::from_parameter("exact_rug"), |b| {
            b.iter(|| {
                black_box(&rug)
                    .iter()
                    .map(|f| stab_flats(f).unwrap().kind().len())
                    .sum::<usize>()
            })
        });
        g.bench_function(BenchmarkId::from_parameter("exact_num"), |b| {
            b.iter(|| {
                black_box(&num)
                    .iter()
                    .map(|f| stab_flats(f).unwrap().kind().len())
                    .sum::<usize>()
            })
        });
        g.finish();
    }
}

fn config() -> Criterion {
    Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
}

criterion_group! {
    name = benches;
    config = config();
    targets = counters, bench_orient3d, bench_stab
}
criterion_main!(benches);
