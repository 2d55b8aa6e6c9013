//! `kernel::aligned_parameters` (the critical-point search's four-line problem as a quadratic in
//! the light's parameter) against the exact four-line stabber `stab_flats` (null space and
//! Klein quadric), an independent method, on lattice configurations chosen to be degenerate
//! (coordinates in -2..=2: meeting, parallel and coplanar lines, lights on reguli...), and on
//! hand-derived cases.

use penumbra::kernel::{
    aligned_parameters, canonical, stab_flats, vec3, Aligned, Flat, Line, Point3, Transversals,
};
use penumbra::num::{cmp_surds, ExactRing, RationalBackend, Ring, Surd, Q};
use proptest::prelude::*;
use std::cmp::Ordering;

fn qv(v: [i64; 3]) -> [Q; 3] {
    v.map(Q::from_i64_exact)
}

/// `aligned_parameters` for the light `a b` and the lines through `lq[i][0]`, `lq[i][1]`.
fn aligned(a: &[Q; 3], b: &[Q; 3], lq: &[[[Q; 3]; 2]; 3]) -> Aligned<Q> {
    aligned_parameters(a, b, lq.each_ref().map(|[p, q]| [p, q]))
}

fn sv(v: &[Q; 3]) -> [Surd<Q>; 3] {
    v.clone().map(Surd::rational)
}

/// Where the line `p + s d` meets the line `a + t u`, as `t` (None if they do not meet at one
/// affine point).
fn meet_t(
    p: &[Surd<Q>; 3],
    d: &[Surd<Q>; 3],
    a: &[Surd<Q>; 3],
    u: &[Surd<Q>; 3],
) -> Option<Surd<Q>> {
    // (a + t u - p) x d = 0  =>  t (u x d) = (p - a) x d
    let ud = vec3::cross(u, d);
    let k = (0..3).find(|&k| !ud[k].is_zero())?;
    let rhs = vec3::cross(&vec3::sub(p, a), d);
    let t = rhs[k].clone() * ud[k].inv()?;
    let x = [0, 1, 2].map(|i| a[i].clone() + t.clone() * u[i].clone());
    vec3::cross(&vec3::sub(&x, p), d)
        .iter()
        .all(|c| c.is_zero())
        .then_some(t)
}

/// Whether `p + s d` meets the line through `x`, `y` at one affine point.
fn meets_affinely(p: &[Surd<Q>; 3], d: &[Surd<Q>; 3], x: &[Q; 3], y: &[Q; 3]) -> bool {
    let (x, y) = (sv(x), sv(y));
    meet_t(p, d, &x, &vec3::sub(&y, &x)).is_some()
}

#[derive(Default, Debug)]
struct Seen {
    finite_roots: usize,
    matched_transversals: usize,
    everywhere: usize,
    roots_meeting_at_infinity: usize,
}

fn check(
    a: [i64; 3],
    b: [i64; 3],
    ls: [[[i64; 3]; 2]; 3],
    seen: &mut Seen,
) -> Result<(), TestCaseError> {
    let (aq, bq) = (qv(a), qv(b));
    let lq = ls.map(|[p, q]| [qv(p), qv(q)]);
    let got = aligned(&aq, &bq, &lq);
    let line = |p: &[Q; 3], q: &[Q; 3]| {
        Line::through(&Point3::new(p.clone()), &Point3::new(q.clone())).unwrap()
    };
    let flats: Vec<Flat<Q>> = std::iter::once(Flat::Line(line(&aq, &bq)))
        .chain(lq.iter().map(|[p, q]| Flat::Line(line(p, q))))
        .collect();
    let stab = stab_flats(&flats).unwrap();
    let (a_s, u_s) = (sv(&aq), vec3::sub(&sv(&bq), &sv(&aq)));
    let roots = match &got {
        Aligned::Everywhere => {
            seen.everywhere += 1;
            None
        }
        Aligned::Finite(ts) => {
            for w in ts.windows(2) {
                prop_assert_eq!(cmp_surds(&w[0], &w[1]), Ordering::Less, "roots sorted");
            }
            seen.finite_roots += ts.len();
            Some(ts.clone())
        }
    };
    // every affine transversal of the four lines meets the light at a root
    if let (Transversals::Finite(tr), Some(ts)) = (&stab, &roots) {
        for l in tr {
            let Some((p, d)) = canonical(l) else { continue };
            let Some(t) = meet_t(&p, &d, &a_s, &u_s) else {
                continue;
            };
            prop_assert!(
                ts.iter().any(|r| cmp_surds(r, &t) == Ordering::Equal),
                "transversal meets the light at t = {:?}, roots {:?}",
                t,
                ts
            );
            seen.matched_transversals += 1;
        }
    }
    // every root gives a line through L(t) in the three planes; when it meets the three lines
    // at affine points and is not the light's own line, the stabber has it
    if let Some(ts) = &roots {
        for t in ts {
            let lp: [Surd<Q>; 3] = [0, 1, 2].map(|k| a_s[k].clone() + t.clone() * u_s[k].clone());
            let normals: Vec<[Surd<Q>; 3]> = lq
                .iter()
                .map(|[p, q]| vec3::cross(&vec3::sub(&sv(p), &lp), &vec3::sub(&sv(q), &lp)))
                .collect();
            // the three planes share a line (the defining property of a root)
            let det = vec3::dot(&normals[0], &vec3::cross(&normals[1], &normals[2]));
            prop_assert!(det.is_zero(), "det(n1, n2, n3) = {:?} at root {:?}", det, t);
            let Some(d) = [(1, 2), (0, 2), (0, 1)]
                .iter()
                .map(|&(i, j)| vec3::cross(&normals[i], &normals[j]))
                .find(|d| d.iter().any(|c| !c.is_zero()))
            else {
                continue;
            };
            let affine = lq.iter().all(|[p, q]| meets_affinely(&lp, &d, p, q))
                && meet_t(&lp, &d, &a_s, &u_s).is_some();
            if !affine {
                seen.roots_meeting_at_infinity += 1;
                continue;
            }
            if let Transversals::Finite(tr) = &stab {
                let dn = {
                    let k = d.iter().position(|c| !c.is_zero()).unwrap();
                    let inv = d[k].inv().unwrap();
                    vec3::scale(&inv, &d)
                };
                // exact comparisons (one field may be written with different radicands)
                let found = tr.iter().filter_map(canonical).any(|(p, dd)| {
                    vec3::sub(&dd, &dn).iter().all(|c| c.is_zero())
                        && vec3::cross(&vec3::sub(&p, &lp), &dd)
                            .iter()
                            .all(|c| c.is_zero())
                });
                prop_assert!(
                    found,
                    "root t = {:?}: line through L(t) missing from the stabber's {:?}",
                    t,
                    tr
                );
            }
        }
    }
    Ok(())
}

#[test]
fn saddle_lines_hand_derived() {
    // the lines (c, 0, 0) + s (0, 1, c) lie on z = xy; a light crossing the saddle where z = xy
    // at parameters solving (x(t) y(t) - z(t)) = 0
    let ls = [0, 1, 2].map(|c| [[c, 0, 0], [c, 1, c]]);
    // light from (0, 0, 1) to (2, 2, 1): x = y = 2t, z = 1 → 4t² = 1 → t = 1/2 (t = -1/2 too)
    let (aq, bq) = (qv([0, 0, 1]), qv([2, 2, 1]));
    let lq = ls.map(|[p, q]| [qv(p), qv(q)]);
    let got = aligned(&aq, &bq, &lq);
    let h = Q::from_ratio(1, 2);
    assert_eq!(
        got,
        Aligned::Finite(vec![Surd::rational(-h.clone()), Surd::rational(h)])
    );
    // light from (0, 0, 2) to (1, 1, 2): t² = 2 → t = ±√2
    let got = aligned(&qv([0, 0, 2]), &qv([1, 1, 2]), &lq);
    let z = Q::from_i64_exact(0);
    let one = Q::from_i64_exact(1);
    let want = [
        Surd::new(z.clone(), -one.clone(), Q::from_i64_exact(2)),
        Surd::new(z, one, Q::from_i64_exact(2)),
    ];
    let Aligned::Finite(ts) = got else {
        panic!("{got:?}")
    };
    assert_eq!(ts.len(), 2);
    for (t, w) in ts.iter().zip(&want) {
        assert_eq!(cmp_surds(t, w), Ordering::Equal, "{t:?} vs {w:?}");
    }
    // a light along a line of the other ruling (y = 0 axis direction... the line x = 0, z = 0
    // is one of the inputs' ruling; the line y = 0, z = 0 is of the other): every point of it
    // sees the three lines aligned (the light lies on their swath)
    let got = aligned(&qv([0, 0, 0]), &qv([1, 0, 0]), &lq);
    assert_eq!(got, Aligned::Everywhere);
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 3000,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x0a11_90ed),
        failure_persistence: None,
        .. ProptestConfig::default()
    })]

    #[test]
    fn agrees_with_the_four_line_stabber(
        a in prop::array::uniform3(-2i64..=2),
        b in prop::array::uniform3(-2i64..=2),
        ls in prop::array::uniform3(prop::array::uniform2(prop::array::uniform3(-2i64..=2))),
    ) {
        prop_assume!(a != b && ls.iter().all(|[p, q]| p != q));
        let mut seen = Seen::default();
        check(a, b, ls, &mut seen)?;
    }
}

/// The same comparison over a fixed sweep, with counts showing every branch is exercised.
#[test]
fn every_branch_is_exercised() {
    let mut seen = Seen::default();
    let mut x: u64 = 0x5eed;
    let mut next = || {
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((x >> 33) % 5) as i64 - 2
    };
    let mut cases = 0;
    while cases < 4000 {
        let mut pt = || [next(), next(), next()];
        let (a, b) = (pt(), pt());
        let ls = [[pt(), pt()], [pt(), pt()], [pt(), pt()]];
        if a == b || ls.iter().any(|[p, q]| p == q) {
            continue;
        }
        cases += 1;
        check(a, b, ls, &mut seen).unwrap();
    }
    assert!(
        seen.finite_roots > 100
            && seen.matched_transversals > 100
            && seen.everywhere > 0
            && seen.roots_meeting_at_infinity > 0,
        "{seen:?}"
    );
}
