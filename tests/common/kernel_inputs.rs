//! Deterministic inputs shared by `tests/kernel_inputs.rs`, `tests/stab_filter.rs` and
//! `benches/kernel.rs` (included there with `#[path]`), so the checked inputs are the timed ones.
#![allow(dead_code)]

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Four points of space.
pub type Quad = [[f64; 3]; 4];
/// Four lines, each by two points.
pub type Lines4 = [[[f64; 3]; 2]; 4];

pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// `x` moved by `k` ulps up (`k > 0`) or down.
pub fn nudge(x: f64, k: i32) -> f64 {
    let mut y = x;
    for _ in 0..k.unsigned_abs() {
        y = if k > 0 { y.next_up() } else { y.next_down() };
    }
    y
}

fn unit(r: &mut ChaCha8Rng) -> [f64; 3] {
    [0, 1, 2].map(|_| r.gen_range(-1.0..1.0))
}

/// Random points, uniform in [-1, 1)^3.
pub fn orient_random(n: usize, seed: u64) -> Vec<Quad> {
    let mut r = rng(seed);
    (0..n)
        .map(|_| [unit(&mut r), unit(&mut r), unit(&mut r), unit(&mut r)])
        .collect()
}

/// `s` computed (in f64) on the plane of random `p, q, r`, then moved by 1–4 ulps in one
/// coordinate: a few ulps off coplanar (rarely exactly on it).
pub fn orient_near_degenerate(n: usize, seed: u64) -> Vec<Quad> {
    let mut r = rng(seed);
    (0..n)
        .map(|_| {
            let (p, q, s0) = (unit(&mut r), unit(&mut r), unit(&mut r));
            let (a, b): (f64, f64) = (r.gen_range(-1.0..1.0), r.gen_range(-1.0..1.0));
            let mut s = [0, 1, 2].map(|i| p[i] + a * (q[i] - p[i]) + b * (s0[i] - p[i]));
            let i = r.gen_range(0..3);
            let k = r.gen_range(1..=4) * if r.gen_bool(0.5) { 1 } else { -1 };
            s[i] = nudge(s[i], k);
            [p, q, s0, s]
        })
        .collect()
}

/// Exactly coplanar points: `p + a u + b v` with integers (all exact in f64, ~2^21) on a
/// random, non-axis-aligned plane.
pub fn orient_degenerate(n: usize, seed: u64) -> Vec<Quad> {
    let mut r = rng(seed);
    let iv = |r: &mut ChaCha8Rng| [0, 1, 2].map(|_| r.gen_range(-1000i64..=1000) as f64);
    (0..n)
        .map(|_| {
            let (o, u, v) = (iv(&mut r), iv(&mut r), iv(&mut r));
            let pt = |r: &mut ChaCha8Rng| {
                let (a, b) = (
                    r.gen_range(-1000i64..=1000) as f64,
                    r.gen_range(-1000i64..=1000) as f64,
                );
                [0, 1, 2].map(|i| o[i] + a * u[i] + b * v[i])
            };
            [pt(&mut r), pt(&mut r), pt(&mut r), pt(&mut r)]
        })
        .collect()
}

fn ipt(r: &mut ChaCha8Rng, m: i64) -> [f64; 3] {
    [0, 1, 2].map(|_| r.gen_range(-m..=m) as f64)
}

/// Four random lines through integer points in [-m, m]^3 (two points of a line distinct).
pub fn lines_random(n: usize, m: i64, seed: u64) -> Vec<Lines4> {
    let mut r = rng(seed);
    (0..n)
        .map(|_| {
            [0; 4].map(|_| loop {
                let (p, q) = (ipt(&mut r, m), ipt(&mut r, m));
                if p != q {
                    break [p, q];
                }
            })
        })
        .collect()
}

/// A random integer affine map `x -> A x + t` with `det A != 0` (entries in [-3, 3]).
fn affine(r: &mut ChaCha8Rng) -> impl Fn([f64; 3]) -> [f64; 3] {
    let a = loop {
        let a: [[f64; 3]; 3] = [0; 3].map(|_| [0; 3].map(|_| r.gen_range(-3i64..=3) as f64));
        let det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
            - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
            + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
        if det != 0.0 {
            break a;
        }
    };
    let t = ipt(r, 50);
    move |x| [0, 1, 2].map(|i| a[i][0] * x[0] + a[i][1] * x[1] + a[i][2] * x[2] + t[i])
}

fn map4(f: &impl Fn([f64; 3]) -> [f64; 3], l: Lines4) -> Lines4 {
    l.map(|pq| pq.map(f))
}

fn distinct_ints(r: &mut ChaCha8Rng, k: usize, m: i64) -> Vec<i64> {
    let mut v: Vec<i64> = Vec::new();
    while v.len() < k {
        let c = r.gen_range(-m..=m);
        if !v.contains(&c) {
            v.push(c);
        }
    }
    v
}

fn nz(r: &mut ChaCha8Rng, m: i64) -> i64 {
    loop {
        let c = r.gen_range(-m..=m);
        if c != 0 {
            break c;
        }
    }
}

/// A ruling `x = c, z = c y` of the paraboloid `z = xy` (two points).
fn rule_a(c: i64, k: i64) -> [[f64; 3]; 2] {
    let (c, k) = (c as f64, k as f64);
    [[c, 0.0, 0.0], [c, k, c * k]]
}

/// Named kinds of exactly degenerate four-line configurations (before a random affine map).
pub const DEGENERATE_KINDS: &[&str] = &[
    "regulus",
    "tangent",
    "parallel_to_l4",
    "at_infinity",
    "concurrent",
    "three_concurrent",
    "two_meet",
    "two_parallel",
    "coplanar",
];

/// One exactly degenerate configuration of kind `kind`, with small integer coordinates mapped
/// by a random integer affine map (exact in f64).
pub fn lines_degenerate_one(r: &mut ChaCha8Rng, kind: &str) -> Lines4 {
    let raw: Lines4 = match kind {
        // four rulings of one family: a regulus of transversals
        "regulus" => {
            let c = distinct_ints(r, 4, 6);
            [0, 1, 2, 3].map(|i| rule_a(c[i], nz(r, 3)))
        }
        // three rulings and a line tangent to z = xy at (x0, y0, x0 y0), direction in the
        // tangent plane and not a ruling: one (double) transversal
        "tangent" => {
            let c = distinct_ints(r, 3, 6);
            let (x0, y0) = (r.gen_range(-4i64..=4), r.gen_range(-4i64..=4));
            let (u, v) = (nz(r, 3), nz(r, 3));
            let p0 = [x0 as f64, y0 as f64, (x0 * y0) as f64];
            let d = [u as f64, v as f64, (y0 * u + x0 * v) as f64];
            let l4 = [p0, [p0[0] + d[0], p0[1] + d[1], p0[2] + d[2]]];
            [
                rule_a(c[0], nz(r, 3)),
                rule_a(c[1], nz(r, 3)),
                rule_a(c[2], nz(r, 3)),
                l4,
            ]
        }
        // L4 with direction (1, 0, k) (a point at infinity of the quadric): one transversal is
        // parallel to L4 (excluded), one remains
        "parallel_to_l4" => {
            let c = distinct_ints(r, 3, 6);
            let k = nz(r, 5) as f64;
            // y = p1 != k, else L4 is parallel to the ruling y = p1 (both roots at infinity)
            let p1 = loop {
                let p1 = nz(r, 5) as f64;
                if p1 != k {
                    break p1;
                }
            };
            let p = [
                r.gen_range(-5i64..=5) as f64,
                p1,
                r.gen_range(-9i64..=9) as f64,
            ];
            [
                rule_a(c[0], 1),
                rule_a(c[1], 2),
                rule_a(c[2], -1),
                [p, [p[0] + 1.0, p[1], p[2] + k]],
            ]
        }
        // all directions horizontal: the line at infinity of z = const is a projective transversal
        "at_infinity" => [0, 1, 2, 3].map(|i| {
            let p = [
                r.gen_range(-9i64..=9) as f64,
                r.gen_range(-9i64..=9) as f64,
                (i * 2 + 1) as f64,
            ];
            let d = [nz(r, 5) as f64, nz(r, 5) as f64, 0.0];
            [p, [p[0] + d[0], p[1] + d[1], p[2]]]
        }),
        "concurrent" => {
            let o = ipt(r, 5);
            [0; 4].map(|_| {
                let d = loop {
                    let d = ipt(r, 4);
                    if d != [0.0; 3] {
                        break d;
                    }
                };
                [o, [o[0] + d[0], o[1] + d[1], o[2] + d[2]]]
            })
        }
        "three_concurrent" => {
            let o = ipt(r, 5);
            let mut l = [[[0.0; 3]; 2]; 4];
            for li in l.iter_mut().take(3) {
                let d = loop {
                    let d = ipt(r, 4);
                    if d != [0.0; 3] {
                        break d;
                    }
                };
                *li = [o, [o[0] + d[0], o[1] + d[1], o[2] + d[2]]];
            }
            l[3] = [ipt(r, 9), ipt(r, 9)];
            if l[3][0] == l[3][1] {
                l[3][1][0] += 1.0;
            }
            l
        }
        // L1 and L2 meet; the rest random
        "two_meet" => {
            let o = ipt(r, 5);
            let mut l = lines_random(1, 9, r.gen())[0];
            l[0][0] = o;
            l[1][0] = o;
            if l[0][1] == o {
                l[0][1][0] += 1.0;
            }
            if l[1][1] == o {
                l[1][1][1] += 1.0;
            }
            l
        }
        "two_parallel" => {
            let mut l = lines_random(1, 9, r.gen())[0];
            let d = [0, 1, 2].map(|i| l[0][1][i] - l[0][0][i]);
            let p = ipt(r, 9);
            l[1] = [p, [p[0] + 2.0 * d[0], p[1] + 2.0 * d[1], p[2] + 2.0 * d[2]]];
            l
        }
        // all in the plane z = 0: a plane field
        "coplanar" => [0; 4].map(|_| {
            let p = [
                r.gen_range(-9i64..=9) as f64,
                r.gen_range(-9i64..=9) as f64,
                0.0,
            ];
            let q = [
                p[0] + nz(r, 5) as f64,
                p[1] + r.gen_range(-5i64..=5) as f64,
                0.0,
            ];
            [p, q]
        }),
        _ => panic!("unknown kind {kind}"),
    };
    let f = affine(r);
    map4(&f, raw)
}

/// `n` exactly degenerate configurations, cycling through `kinds`.
pub fn lines_degenerate(n: usize, kinds: &[&str], seed: u64) -> Vec<Lines4> {
    let mut r = rng(seed);
    (0..n)
        .map(|i| lines_degenerate_one(&mut r, kinds[i % kinds.len()]))
        .collect()
}

/// Degenerate configurations with one coordinate of one point moved by 1–4 ulps.
pub fn lines_near_degenerate(n: usize, kinds: &[&str], seed: u64) -> Vec<Lines4> {
    let mut r = rng(seed);
    (0..n)
        .map(|i| {
            let mut l = lines_degenerate_one(&mut r, kinds[i % kinds.len()]);
            // a nonzero coordinate (nudging 0 would give a subnormal)
            let (a, b, c) = loop {
                let (a, b, c) = (r.gen_range(0..4), r.gen_range(0..2), r.gen_range(0..3));
                if l[a][b][c] != 0.0 {
                    break (a, b, c);
                }
            };
            let k = r.gen_range(1..=4) * if r.gen_bool(0.5) { 1 } else { -1 };
            l[a][b][c] = nudge(l[a][b][c], k);
            l
        })
        .collect()
}

/// Stabber kinds used for the timed "degenerate" classes (the generic-looking but exactly
/// special ones: regulus, tangent, transversal parallel to an input).
pub const STAB_BENCH_KINDS: &[&str] = &["regulus", "tangent", "parallel_to_l4"];
