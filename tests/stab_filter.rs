//! The filtered four-line transversal count agrees with the exact solver `stab_flats`, and
//! the generic-case count over exact rationals agrees whenever it answers.

use crate::common::kernel_inputs::*;
use penumbra::kernel::{
    stab_count, stab_count_exact, stab_count_in, Point3, INFINITE_TRANSVERSALS,
};
use penumbra::num::filter::{self, Pred};
use penumbra::num::{RationalBackend, Q};
use rand::Rng;

fn to_points(l: &Lines4) -> [[Point3<Q>; 2]; 4] {
    l.map(|pq| pq.map(|p| Point3::from_f64(p[0], p[1], p[2]).unwrap()))
}

fn to_ring(l: &[[Point3<Q>; 2]; 4]) -> [[[Q; 3]; 2]; 4] {
    [0, 1, 2, 3].map(|i| [l[i][0].coords().clone(), l[i][1].coords().clone()])
}

/// Checks one configuration; returns (exact count, generic count in Q, filter succeeded).
fn check(pts: &[[Point3<Q>; 2]; 4]) -> (usize, Option<usize>, bool) {
    let exact = stab_count_exact(pts);
    let generic = stab_count_in::<Q>(&to_ring(pts));
    if let Some(g) = generic {
        assert_eq!(
            g, exact,
            "generic count in Q disagrees with stab_flats on {pts:?}"
        );
    }
    filter::take();
    let filtered = stab_count(pts);
    let st = filter::take();
    assert_eq!(
        filtered, exact,
        "filtered count disagrees with stab_flats on {pts:?}"
    );
    let ok = st.filtered(Pred::Stab) == 1;
    assert_eq!(st.filtered(Pred::Stab) + st.exact(Pred::Stab), 1);
    if ok {
        // the filter only answers generic configurations
        assert!(
            generic.is_some(),
            "filter answered where the exact generic test abstains: {pts:?}"
        );
    }
    (exact, generic, ok)
}

#[test]
fn random_integer_lines() {
    let mut hist = [0usize; 3];
    let mut filtered = 0;
    let mut n = 0;
    for (m, seed) in [(1000, 1u64), (20, 2), (3, 3)] {
        let cases = lines_random(if m == 1000 { 2000 } else { 250 }, m, seed);
        for l in &cases {
            let (e, g, ok) = check(&to_points(l));
            n += 1;
            if e <= 2 {
                hist[e] += 1;
            }
            filtered += ok as usize;
            if m == 1000 {
                assert!(g.is_some(), "random large-range input degenerate? {l:?}");
                assert!(ok, "filter failed on a random input {l:?}");
            }
        }
    }
    assert!(n >= 2500);
    assert!(hist[0] > 100 && hist[2] > 100, "{hist:?}");
    assert!(filtered > 2200);
}

#[test]
fn random_rational_lines() {
    // non-dyadic coordinates: the filter works on enclosures of width one ulp
    let mut r = rng(7);
    let mut filtered = 0;
    for _ in 0..300 {
        let pts: [[Point3<Q>; 2]; 4] = [0; 4].map(|_| {
            [0; 2].map(|_| {
                Point3::new(
                    [0; 3].map(|_| Q::from_ratio(r.gen_range(-1000..=1000), r.gen_range(1..=9))),
                )
            })
        });
        if pts.iter().any(|pq| pq[0] == pq[1]) {
            continue;
        }
        filtered += check(&pts).2 as usize;
    }
    assert!(filtered > 250, "{filtered}");
}

#[test]
fn exactly_degenerate() {
    let mut r = rng(11);
    for kind in DEGENERATE_KINDS {
        for _ in 0..25 {
            let l = lines_degenerate_one(&mut r, kind);
            let (e, g, ok) = check(&to_points(&l));
            assert!(g.is_none(), "{kind}: generic test answered {g:?} on {l:?}");
            assert!(!ok);
            let expect: &[usize] = match *kind {
                "regulus" | "concurrent" | "three_concurrent" | "coplanar" => {
                    &[INFINITE_TRANSVERSALS]
                }
                "tangent" | "parallel_to_l4" => &[1],
                _ => &[0, 1, 2, INFINITE_TRANSVERSALS],
            };
            assert!(expect.contains(&e), "{kind}: exact count {e} on {l:?}");
        }
    }
}

#[test]
fn near_degenerate() {
    let mut filtered = 0;
    let mut total = 0;
    for (i, kind) in DEGENERATE_KINDS.iter().enumerate() {
        let cases = lines_near_degenerate(40, &[kind], 100 + i as u64);
        for l in &cases {
            let (_, _, ok) = check(&to_points(l));
            filtered += ok as usize;
            total += 1;
        }
    }
    // mostly undecidable for the filter (a few ulps from degenerate), but always correct
    assert!(total == 40 * DEGENERATE_KINDS.len());
    eprintln!("near-degenerate: filter decided {filtered}/{total}");
}

#[test]
fn f64_agrees_on_random() {
    // not a guarantee, a sanity check of the generic formula on well-conditioned input
    for l in &lines_random(200, 1000, 5) {
        let pts = to_points(l);
        assert_eq!(stab_count_in::<f64>(l), Some(stab_count_exact(&pts)));
    }
}

#[test]
fn backend_name() {
    // documents which backend this run used
    eprintln!("backend: {}", Q::NAME);
}
