//! Arithmetic modes (`num::filter::Arithmetic`) and `penumbra bench accuracy`.
#![cfg(feature = "proptest")]

use penumbra::io::accuracy::{run, AccuracyOptions, FAMILIES};
use penumbra::kernel::{orient3d, Point3};
use penumbra::num::filter::{self, Arithmetic, Pred};
use penumbra::num::{RationalBackend, Sign, Q};
use penumbra::scene::Scene;
use penumbra::shadow::{scene_shadows, Options, ShadowError};
use std::path::Path;

/// `n / 10`.
fn dec(n: i64) -> Q {
    Q::from_ratio(n, 10)
}

/// Hand-derived: `(0.1, 0.2, 0.3)` lies exactly on the plane `z = x + y` through the other
/// three points, but the nearest doubles of 0.1 and 0.2 sum to more than the nearest double
/// of 0.3 — so plain f64 sees the point off the plane, and only f64 does.
#[test]
fn each_mode_decides_as_documented() {
    let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    let d = Point3::new([dec(1), dec(2), dec(3)]);
    let (o, a, b) = (p(0, 0, 0), p(1, 0, 1), p(0, 1, 1));
    assert_ne!(0.1f64 + 0.2, 0.3, "the premise");
    let mut got = Vec::new();
    for mode in Arithmetic::ALL {
        filter::take();
        let s = filter::with_arithmetic(*mode, || orient3d(&o, &a, &b, &d));
        got.push((*mode, s, filter::take()));
    }
    for (mode, s, st) in got {
        match mode {
            Arithmetic::F64 => {
                assert_ne!(s, Sign::Zero, "f64 misses the exact coplanarity");
                assert_eq!(st.unchecked(Pred::Orient3d), 1);
            }
            Arithmetic::Filtered => {
                assert_eq!(s, Sign::Zero);
                assert_eq!(
                    st.exact(Pred::Orient3d),
                    1,
                    "the filter cannot decide a zero"
                );
            }
            Arithmetic::Exact => {
                assert_eq!(s, Sign::Zero);
                assert_eq!(
                    (st.filtered(Pred::Orient3d), st.exact(Pred::Orient3d)),
                    (0, 1)
                );
            }
        }
    }
    assert_eq!(filter::arithmetic(), Arithmetic::Filtered, "restored");
}

#[test]
fn the_mode_is_restored_after_a_panic() {
    let r = std::panic::catch_unwind(|| {
        filter::with_arithmetic(Arithmetic::F64, || panic!("inside"));
    });
    assert!(r.is_err());
    assert_eq!(filter::arithmetic(), Arithmetic::Filtered);
}

/// The pipeline's worker threads take the mode of the options, not of the caller's thread:
/// the stats say which mode decided.
#[test]
fn the_pipeline_decides_in_the_mode_of_its_options() {
    let scene = Scene::load(Path::new("examples/scenes/boxes.json")).expect("scene");
    let run = |m| {
        scene_shadows(
            &scene,
            &Options {
                threads: Some(2),
                arithmetic: m,
                ..Default::default()
            },
        )
    };
    let exact = run(Arithmetic::Exact).expect("exact");
    let filtered = run(Arithmetic::Filtered).expect("filtered");
    assert_eq!(exact.arithmetic, Arithmetic::Exact);
    let count = |s: &penumbra::shadow::Shadows, f: fn(&filter::Stats, Pred) -> u64| {
        Pred::ALL.iter().map(|p| f(&s.stats, *p)).sum::<u64>()
    };
    assert_eq!(count(&exact, filter::Stats::filtered), 0);
    assert!(count(&exact, filter::Stats::exact) > 0);
    assert!(count(&filtered, filter::Stats::filtered) > 0);
    assert_eq!(count(&filtered, filter::Stats::unchecked), 0);
    // identical results
    let key = |s: &penumbra::shadow::Shadows| {
        let mut v = penumbra::io::report::report(&scene, s, false);
        // the work counters and the mode's name differ, nothing else
        v.stats.predicates = Default::default();
        v.stats.arithmetic.clear();
        v
    };
    assert_eq!(key(&exact), key(&filtered));
    match run(Arithmetic::F64) {
        Ok(s) => assert!(count(&s, filter::Stats::unchecked) > 0),
        Err(e) => assert!(matches!(e, ShadowError::F64Inconsistent(_)), "{e}"),
    }
}

/// Every family, a few cases: the filtered mode is never wrong (its results equal the
/// always-exact ones on every degenerate family), nor is the other exact backend (exact-num,
/// the crate compiled on num-rational, against exact-rug), the f64 mode returns (no panic escapes,
/// no hang), and the counts add up.
///
/// The skewed sticks (seconds per case and mode, far more on the pure-Rust backend) have a test
/// of their own below.
#[test]
fn filtered_is_never_wrong_on_the_degenerate_families() {
    let families: Vec<String> = FAMILIES
        .iter()
        .map(|f| f.name.to_string())
        .filter(|n| n != "skewed-sticks")
        .collect();
    let rows = run(&AccuracyOptions {
        cases: 2,
        families: Some(families.clone()),
    })
    .expect("benchmark");
    let modes = penumbra::io::mode::Mode::available_modes();
    assert_eq!(rows.len(), modes.len() * families.len());
    check_rows(&rows, 2);
}

/// The skewed sticks (EEE critical points of many fields, traces across fields): one case in
/// every mode, with GMP only (the pure-Rust build's exact mode takes minutes on it in the
/// test profile); the filtered and the other exact backend are never wrong.
#[cfg(feature = "rug")]
#[test]
fn filtered_is_never_wrong_on_skewed_sticks() {
    let rows = run(&AccuracyOptions {
        cases: 1,
        families: Some(vec!["skewed-sticks".into()]),
    })
    .expect("benchmark");
    assert_eq!(
        rows.len(),
        penumbra::io::mode::Mode::available_modes().len()
    );
    check_rows(&rows, 1);
}

/// Each row: `cases` cases, the counts consistent, no wrong result outside plain f64.
fn check_rows(rows: &[penumbra::io::accuracy::Row], cases: usize) {
    for r in rows {
        assert_eq!(r.cases, cases, "{}: {}", r.family, r.mode);
        assert!(r.wrong <= r.cases && r.errors <= r.wrong, "{r:?}");
        assert!(r.wrong_edges + r.errors <= r.cases + r.wrong, "{r:?}");
        if r.mode != "f64" {
            assert_eq!(r.wrong, 0, "{r:?}");
        }
    }
}

/// Generic solids on lattice boxes have rational coordinates that are not doubles: the
/// corners of a face are exactly coplanar, their nearest doubles in general are not, so plain
/// f64 takes wrong decisions there — wrong answers in a release build as in a debug one
/// (`docs/bench/accuracy.md`: 17 of 40 cases). (The `generic` family's coordinates `n/97`
/// are not doubles either, but there the release build's f64 answers happen to survive:
/// 0 of 40 wrong; only a debug build's extra consistency checks catch its contradictions, so
/// that family proves nothing about f64 in every build.)
#[test]
fn f64_goes_wrong_on_coordinates_that_are_not_doubles() {
    let rows = run(&AccuracyOptions {
        cases: 4,
        families: Some(vec!["generic-solids".into()]),
    })
    .expect("benchmark");
    let f64_row = rows.iter().find(|r| r.mode == "f64").expect("f64 row");
    assert!(f64_row.wrong > 0, "{f64_row:?}");
}

#[test]
fn unknown_families_are_errors() {
    let e = run(&AccuracyOptions {
        cases: 1,
        families: Some(vec!["nope".into()]),
    })
    .unwrap_err();
    assert!(e.to_string().contains("unknown family \"nope\""), "{e}");
}

/// Hand-derived: let d be the double nearest √2 (it rounds up: d − √2 ≈ 9.7e-17), e the
/// next double, s the double nearest √3, and hi = (e − s) + √3 (e − s is a double: Sterbenz).
/// Exactly √2 < d < hi (hi − e = √3 − s, below 1.2e-16 in size, while e − √2 ≈ 3.2e-16), and
/// the bisection finds a rational in between. In plain f64, hi evaluates to e exactly; every
/// midpoint near the end rounds to d or e, which f64 sees as *equal* to √2 or to hi: the
/// bisection would never end. The step budget ends it with a panic, which the pipeline turns
/// into `ShadowError::F64Inconsistent`.
#[test]
fn plain_f64_cannot_keep_a_bisection_running_forever() {
    use penumbra::num::{cmp_surds, Surd};
    use penumbra::visibility::rational_between;
    use std::cmp::Ordering;
    let d = 2f64.sqrt();
    let e = f64::from_bits(d.to_bits() + 1);
    let s = 3f64.sqrt();
    assert!(s / 2.0 <= e && e <= 2.0 * s, "Sterbenz: e - s is exact");
    let int = |n| Q::from_i64_exact(n);
    let root2 = Surd::new(int(0), int(1), int(2));
    let hi = Surd::new(Q::from_f64_exact(e - s).unwrap(), int(1), int(3));
    assert_eq!(hi.to_f64(), e, "the premise");
    for mode in [Arithmetic::Filtered, Arithmetic::Exact] {
        let m = filter::with_arithmetic(mode, || rational_between(&root2, &hi));
        let m = Surd::rational(m);
        assert_eq!(cmp_surds(&root2, &m), Ordering::Less, "{mode:?}");
        assert_eq!(cmp_surds(&m, &hi), Ordering::Less, "{mode:?}");
    }
    let r = std::panic::catch_unwind(|| {
        filter::with_arithmetic(Arithmetic::F64, || rational_between(&root2, &hi))
    });
    let msg = r.expect_err("f64 cannot separate them");
    let msg = msg.downcast_ref::<String>().cloned().unwrap_or_default();
    assert!(msg.contains("plain f64 decisions keep"), "{msg}");
}
