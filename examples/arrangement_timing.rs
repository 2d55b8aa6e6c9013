//! Timing of `Arrangement::build` on random segments (about as many crossings as segments).
//!
//! `cargo run --release --example arrangement_timing -- [n ...]` (default: 1000 10000).

use penumbra::arrangement::Arrangement;
use penumbra::kernel::Point2;
use penumbra::num::filter::{self, Pred};
use penumbra::num::Q;
use rand::{Rng, SeedableRng};
use std::time::Instant;

fn main() {
    let ns: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let ns = if ns.is_empty() { vec![1000, 10000] } else { ns };
    for n in ns {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(n as u64);
        // segments of length L in a square of side S: about n^2 L^2 / (pi S^2) crossings
        let side = 1i64 << 24;
        let len = (side as f64 * (std::f64::consts::PI / n as f64).sqrt()) as i64;
        let segs: Vec<[Point2<Q>; 2]> = (0..n)
            .map(|_| {
                let x = rng.gen_range(0..side);
                let y = rng.gen_range(0..side);
                let a: f64 = rng.gen_range(0.0..std::f64::consts::TAU);
                let dx = (len as f64 * a.cos()) as i64;
                let dy = (len as f64 * a.sin()) as i64;
                [Point2::from_i64(x, y), Point2::from_i64(x + dx, y + dy)]
            })
            .collect();
        filter::take();
        let t = Instant::now();
        let arr = Arrangement::build(&segs, &[]);
        let dt = t.elapsed();
        let s = filter::take();
        let crossings = arr.num_vertices() - 2 * n;
        println!(
            "n = {n:>7}: {:>9.3} s  V = {} E = {} F = {} (about {crossings} crossings); orient2d filtered {} exact {}",
            dt.as_secs_f64(),
            arr.num_vertices(),
            arr.num_edges(),
            arr.num_faces(),
            s.filtered(Pred::Orient2d),
            s.exact(Pred::Orient2d)
        );
        let t = Instant::now();
        let mut hits = 0;
        for f in 0..arr.num_faces().min(200) {
            let p = arr.sample_point(f);
            if arr.locate(&p) == penumbra::arrangement::Location::Face(f) {
                hits += 1;
            }
        }
        println!(
            "           sample_point + locate of {} faces: {:.3} s ({hits} located back)",
            arr.num_faces().min(200),
            t.elapsed().as_secs_f64()
        );
    }
}
