//! `PointSet3`: the static `orient3d` filter of a validated point set, against exact
//! orientation (both backends), with hand-derived bounds and the soundness of the bound itself
//! checked on inputs where plain f64 is wrong.

use crate::common::kernel_inputs::{orient_degenerate, orient_near_degenerate, orient_random};
use penumbra::kernel::{orient3d_exact, orient3d_f64, Point3, PointSet3};
use penumbra::num::filter::{self, Arithmetic, Pred};
use penumbra::num::{NumQ, RationalBackend, Sign, Q};

fn set_of<R: RationalBackend>(quads: &[[[f64; 3]; 4]]) -> PointSet3<R> {
    PointSet3::new(
        quads
            .iter()
            .flatten()
            .map(|c| Point3::from_f64(c[0], c[1], c[2]).unwrap())
            .collect(),
    )
}

/// The indices of the `n`-th quadruple of a set built by [`set_of`], and its exact orientation
/// (from the set's own points, with no filter).
fn quad_exact<R: RationalBackend>(set: &PointSet3<R>, n: usize) -> ([usize; 4], Sign) {
    let ix = [4 * n, 4 * n + 1, 4 * n + 2, 4 * n + 3];
    let [p, q, r, s] = ix.map(|i| set.point(i));
    (ix, orient3d_exact(p, q, r, s))
}

fn agrees<R: RationalBackend>(quads: &[[[f64; 3]; 4]]) -> (u64, u64) {
    let set = set_of::<R>(quads);
    for (n, quad) in quads.iter().enumerate() {
        let ([i, j, k, l], e) = quad_exact(&set, n);
        assert_eq!(set.orient3d(i, j, k, l), e, "{quad:?}");
        // metamorphic: an odd permutation flips the sign, an even one keeps it
        assert_eq!(set.orient3d(j, i, k, l), e.flip());
        assert_eq!(set.orient3d(k, i, j, l), e);
    }
    set.decisions()
}

/// The benchmark's three input classes: every sign equals the exact one (both backends);
/// random input is decided by the static bound, near-degenerate and degenerate input by the
/// exact stages.
#[test]
fn agrees_with_exact_orientation_on_the_benchmark_inputs() {
    for (name, quads) in [
        ("random", orient_random(1000, 1)),
        ("near_degenerate", orient_near_degenerate(1000, 2)),
        ("degenerate", orient_degenerate(300, 3)),
    ] {
        let (f, e) = agrees::<Q>(&quads);
        let (nf, ne) = agrees::<NumQ>(&quads[..200]);
        assert_eq!(f + e, 3 * quads.len() as u64, "{name}");
        assert_eq!(nf + ne, 600, "{name}");
        match name {
            "random" => assert!(f >= 2990, "random input decided by the bound: {f}"),
            _ => assert!(e >= 3 * quads.len() as u64 - 10, "{name}: {e} exact"),
        }
    }
}

/// The bound is `c·(2M)³` with `M` the least power of two bounding the magnitudes, `c` =
/// 5.12e-15 for doubles and 9.12e-15 when some coordinate is rounded (derived in the docs of
/// `PointSet3::bound`).
#[test]
fn bounds_are_the_hand_derived_ones() {
    let p = |x: f64, y: f64, z: f64| Point3::<Q>::from_f64(x, y, z).unwrap();
    let bound = |pts: Vec<Point3<Q>>| PointSet3::new(pts).bound();
    // |c| <= 1, 1 attained: M = 1, 2M = 2
    assert_eq!(
        bound(vec![p(1.0, -0.5, 0.0), p(0.25, 0.0, -1.0)]),
        Some(5.12e-15 * 8.0)
    );
    // 0.75 < 1: M = 1 still
    assert_eq!(bound(vec![p(0.75, 0.0, 0.0)]), Some(5.12e-15 * 8.0));
    // 3: M = 4, 2M = 8
    assert_eq!(
        bound(vec![p(3.0, 0.0, 0.0), p(-1.0, 2.0, 0.0)]),
        Some(5.12e-15 * 512.0)
    );
    // 2^-100: M = 2^-100
    let t = 2f64.powi(-100);
    assert_eq!(
        bound(vec![p(t, 0.0, -t)]),
        Some(5.12e-15 * (2.0 * t).powi(3))
    );
    // a coordinate that is not a double: 1/3 rounds, c grows
    let third = Point3::<Q>::new([
        Q::from_ratio(1, 3),
        Q::from_i64_exact(1),
        Q::from_i64_exact(0),
    ]);
    assert_eq!(bound(vec![third, p(0.5, 0.0, 0.0)]), Some(9.12e-15 * 8.0));
    // outside the proven range: 2M above 2^300 or below 2^-200
    assert_eq!(bound(vec![p(2f64.powi(300), 0.0, 0.0)]), None);
    assert_eq!(bound(vec![p(2f64.powi(-250), 0.0, 0.0)]), None);
    // the empty set and the origin: any bound holds (there is no nonzero determinant)
    assert_eq!(bound(vec![]), Some(5.12e-15 * 8.0));
}

/// The soundness of the constant: on inputs within a few ulps of coplanar, spread over the
/// whole box `[-M, M]` (where the rounding error is largest), and on random ones, every
/// determinant whose computed magnitude exceeds the bound has the exact sign. The same inputs
/// make plain f64 wrong, so the check can fail.
#[test]
fn the_bound_is_sound_where_plain_f64_is_wrong() {
    let mut f64_wrong = 0;
    let mut above = 0;
    for scale in [1.0, 3.0, 1024.0, 2f64.powi(-60)] {
        let quads: Vec<[[f64; 3]; 4]> = orient_near_degenerate(2000, 7)
            .into_iter()
            .chain(orient_random(500, 8))
            .map(|q| q.map(|p| p.map(|x| x * scale)))
            .collect();
        let set = set_of::<Q>(&quads);
        let eps = set.bound().expect("in range");
        for (n, q) in quads.iter().enumerate() {
            let (ix, e) = quad_exact(&set, n);
            let plain = orient3d_f64(q[0], q[1], q[2], q[3]);
            f64_wrong += usize::from(plain != e);
            let det = {
                let d = |a: [f64; 3], i: usize| a[i] - q[0][i];
                let m01 = d(q[1], 0) * d(q[2], 1) - d(q[2], 0) * d(q[1], 1);
                let m02 = d(q[1], 0) * d(q[3], 1) - d(q[3], 0) * d(q[1], 1);
                let m12 = d(q[2], 0) * d(q[3], 1) - d(q[3], 0) * d(q[2], 1);
                m01 * d(q[3], 2) - m02 * d(q[2], 2) + m12 * d(q[1], 2)
            };
            if det.abs() > eps {
                above += 1;
                assert_eq!(plain, e, "decided by the bound yet wrong: {q:?}");
            }
            assert_eq!(set.orient3d(ix[0], ix[1], ix[2], ix[3]), e, "{q:?}");
        }
    }
    assert!(f64_wrong > 100, "plain f64 wrong on {f64_wrong} cases only");
    assert!(above > 1000, "the bound decided {above} cases only");
}

/// Coordinates that are not doubles (thirds, tenths): exactly coplanar sets are `Zero`, sets
/// moved off the plane by `10^-20` get the side's sign.
#[test]
fn rational_coordinates_are_exact() {
    let q = |n: i64, d: i64| Q::from_ratio(n, d);
    // the plane x + y + z = 1
    let on = |a: Q, b: Q| {
        let c = Q::from_i64_exact(1) - a.clone() - b.clone();
        Point3::new([a, b, c])
    };
    let tiny = Q::from_ratio(1, 100_000_000_000) * Q::from_ratio(1, 1_000_000_000);
    let mut pts = vec![
        on(q(1, 3), q(1, 10)),
        on(q(-2, 7), q(3, 10)),
        on(q(5, 9), q(-1, 3)),
        on(q(1, 10), q(1, 10)),
    ];
    let up = pts[3].coords().clone();
    pts.push(Point3::new([
        up[0].clone(),
        up[1].clone(),
        up[2].clone() + tiny.clone(),
    ]));
    pts.push(Point3::new([
        up[0].clone(),
        up[1].clone(),
        up[2].clone() - tiny,
    ]));
    let set = PointSet3::new(pts.clone());
    assert!(set.bound().is_some());
    for (l, want) in [(3, Sign::Zero), (4, Sign::Positive), (5, Sign::Negative)] {
        let e = orient3d_exact(&pts[0], &pts[1], &pts[2], &pts[l]);
        assert_eq!(set.orient3d(0, 1, 2, l), e);
        // by hand: on x + y + z = 1 the normal (p1 − p0) × (p2 − p0) is a multiple of
        // (1, 1, 1) whose z component is the projected triangle's orient2d,
        // (−13/21)(−13/30) − (1/5)(2/9) = 141/630 > 0; so raising z is the positive side
        assert_eq!(e, want);
    }
    // hand check of the orientation's sign convention: (0,0,0), (1,0,0), (0,1,0) and a point
    // above (z > 0) are positive
    let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    let s = PointSet3::new(vec![
        p(0, 0, 0),
        p(1, 0, 0),
        p(0, 1, 0),
        p(0, 0, 1),
        p(0, 0, -1),
    ]);
    assert_eq!(s.orient3d(0, 1, 2, 3), Sign::Positive);
    assert_eq!(s.orient3d(0, 1, 2, 4), Sign::Negative);
}

/// The set's counts reach the thread's stats when it is dropped; in the exact mode nothing is
/// filtered.
#[test]
fn counts_reach_the_stats_and_modes_are_kept() {
    let quads = orient_random(50, 11);
    let _ = filter::take();
    {
        let set = set_of::<Q>(&quads);
        for n in 0..50 {
            set.orient3d(4 * n, 4 * n + 1, 4 * n + 2, 4 * n + 3);
        }
        assert_eq!(set.decisions(), (50, 0));
    }
    let s = filter::take();
    assert_eq!(
        (s.filtered(Pred::Orient3d), s.exact(Pred::Orient3d)),
        (50, 0)
    );
    let set = filter::with_arithmetic(Arithmetic::Exact, || set_of::<Q>(&quads));
    assert_eq!(set.bound(), None);
    for n in 0..50 {
        let (ix, e) = quad_exact(&set, n);
        assert_eq!(set.orient3d(ix[0], ix[1], ix[2], ix[3]), e);
    }
    assert_eq!(set.decisions(), (0, 50));
}
