//! `Poly` and `Algebraic` against independent exact computations: the order of quadratic surds
//! (`cmp_surds`, which squares instead of isolating roots), values of polynomials at surds
//! computed in `Q(√d)` arithmetic, and polynomials built from known roots.

use penumbra::num::{cmp_surds, Algebraic, ExactRing, Poly, RationalBackend, Sign, Surd, Q};
use proptest::prelude::*;
use std::cmp::Ordering;

fn q(n: i64, d: i64) -> Q {
    Q::from_ratio(n, d)
}

fn poly(c: &[i64]) -> Poly<Q> {
    Poly::new(c.iter().map(|&v| q(v, 1)).collect())
}

/// `a + b√d` with small parts; `d` among values with shared square classes (8 = 4·2,
/// 12 = 4·3, 18 = 9·2), so equal numbers come in different fields.
fn surd() -> impl Strategy<Value = Surd<Q>> {
    (
        -6i64..=6,
        1i64..=3,
        -4i64..=4,
        1i64..=2,
        prop::sample::select(vec![2i64, 3, 8, 12, 18, 5]),
    )
        .prop_map(|(an, ad, bn, bd, d)| Surd::new(q(an, ad), q(bn, bd), q(d, 1)))
}

/// `p(x)` evaluated in `Q(√d)`.
fn eval_surd(p: &Poly<Q>, x: &Surd<Q>) -> Surd<Q> {
    p.coeffs()
        .iter()
        .rev()
        .fold(Surd::rational(q(0, 1)), |acc, c| {
            acc * x.clone() + Surd::rational(c.clone())
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn surd_order_agrees_with_squaring(x in surd(), y in surd()) {
        let (a, b) = (Algebraic::from_surd(&x), Algebraic::from_surd(&y));
        prop_assert_eq!(a.cmp(&b), cmp_surds(&x, &y));
        prop_assert_eq!(b.cmp(&a), cmp_surds(&y, &x));
    }

    #[test]
    fn signs_at_surds_agree_with_field_arithmetic(
        x in surd(),
        c in prop::collection::vec(-5i64..=5, 1..6),
    ) {
        let p = poly(&c);
        let expected = eval_surd(&p, &x).exact_sign();
        prop_assert_eq!(Algebraic::from_surd(&x).sign_of(&p), expected);
        // and p(x) built to vanish there: (t² − 2a t + a² − b²d)·p
        if x.as_rational().is_none() {
            let (xa, xb, xd) = x.quadratic().expect("one field");
            let m = Poly::new(vec![
                xa.clone() * xa.clone() - xb.clone() * xb.clone() * xd.clone(),
                q(-2, 1) * xa.clone(),
                q(1, 1),
            ]);
            prop_assert_eq!(Algebraic::from_surd(&x).sign_of(&m.mul(&p)), Sign::Zero);
        }
    }

    #[test]
    fn roots_of_products_are_the_factors(
        rs in prop::collection::vec((-8i64..=8, 1i64..=4), 0..5),
        d in prop::sample::select(vec![2i64, 3, 7]),
        squared in any::<bool>(),
    ) {
        // ∏ (x − r) · (x² − d), possibly squared: roots are the distinct r and ±√d
        let mut p = poly(&[-d, 0, 1]);
        let mut expected: Vec<Surd<Q>> = vec![
            Surd::new(q(0, 1), q(-1, 1), q(d, 1)),
            Surd::new(q(0, 1), q(1, 1), q(d, 1)),
        ];
        for &(n, den) in &rs {
            p = p.mul(&Poly::new(vec![-q(n, den), q(1, 1)]));
            expected.push(Surd::rational(q(n, den)));
        }
        if squared {
            p = p.mul(&p);
        }
        expected.sort_by(cmp_surds);
        expected.dedup_by(|a, b| cmp_surds(a, b) == Ordering::Equal);
        let roots = Algebraic::real_roots(&p);
        prop_assert_eq!(roots.len(), expected.len());
        for (r, e) in roots.iter().zip(&expected) {
            prop_assert_eq!(r.cmp(&Algebraic::from_surd(e)), Ordering::Equal);
        }
        for w in roots.windows(2) {
            let m = w[0].rational_between(&w[1]);
            prop_assert_eq!(w[0].cmp(&Algebraic::Rational(m.clone())), Ordering::Less);
            prop_assert_eq!(w[1].cmp(&Algebraic::Rational(m)), Ordering::Greater);
        }
    }

    #[test]
    fn division_and_gcd_are_exact(
        a in prop::collection::vec(-4i64..=4, 1..5),
        b in prop::collection::vec(-4i64..=4, 1..4),
        c in prop::collection::vec(-4i64..=4, 2..4),
    ) {
        let (a, b, c) = (poly(&a), poly(&b), poly(&c));
        prop_assume!(!b.is_zero() && c.degree().unwrap_or(0) > 0);
        // a = q b + r with deg r < deg b
        let (qt, r) = a.div_rem(&b);
        prop_assert_eq!(qt.mul(&b).add(&r), a.clone());
        prop_assert!(r.is_zero() || r.degree() < b.degree());
        // c divides gcd(a c, b c)
        let g = a.mul(&c).gcd(&b.mul(&c));
        if !a.is_zero() {
            prop_assert!(g.div_rem(&c).1.is_zero());
        }
    }
}

#[test]
fn hand_values() {
    // x³ − 2: one real root, 2^(1/3) ∈ (1.25, 1.26)
    let r = Algebraic::real_roots(&poly(&[-2, 0, 0, 1]));
    assert_eq!(r.len(), 1);
    assert_eq!(r[0].cmp(&Algebraic::Rational(q(5, 4))), Ordering::Greater);
    assert_eq!(r[0].cmp(&Algebraic::Rational(q(126, 100))), Ordering::Less);
    assert!((r[0].to_f64() - 2f64.cbrt()).abs() < 1e-15);
    // x² + 1: none; (x − 1/3)²: one, exactly 1/3
    assert!(Algebraic::real_roots(&poly(&[1, 0, 1])).is_empty());
    let t = Algebraic::real_roots(&Poly::new(vec![q(1, 9), q(-2, 3), q(1, 1)]));
    assert_eq!(t.len(), 1);
    assert_eq!(t[0].cmp(&Algebraic::Rational(q(1, 3))), Ordering::Equal);
    // the root of x³ − 2 is no root of x² − 2: signs of x² − 2 there is negative (2^(2/3) < 2)
    assert_eq!(r[0].sign_of(&poly(&[-2, 0, 1])), Sign::Negative);
    // interpolation through (0,1), (1,2), (2,5): x² + 1
    let p = Poly::interpolate(&[q(0, 1), q(1, 1), q(2, 1)], &[q(1, 1), q(2, 1), q(5, 1)]);
    assert_eq!(p, poly(&[1, 0, 1]));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    /// The roots between two rationals (the Bernstein filter, then isolation on the interval
    /// alone) against the roots known by construction: products of rational linear factors
    /// (repeated ones too) and of an irreducible quadratic, the interval's ends on roots or
    /// not.
    #[test]
    fn roots_between_two_rationals_are_the_known_ones(
        roots in prop::collection::vec((-8i64..=8, 1i64..=4), 1..5),
        quadratic in prop::option::of(prop::sample::select(vec![2i64, 3, 5])),
        ends in ((-8i64..=8, 1i64..=4), (-8i64..=8, 1i64..=4)),
        scale in -3i64..=3,
    ) {
        prop_assume!(scale != 0);
        let (a, b) = (q(ends.0 .0, ends.0 .1), q(ends.1 .0, ends.1 .1));
        prop_assume!(a != b);
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        let mut p = poly(&[scale]);
        let mut known: Vec<Algebraic<Q>> = Vec::new();
        for &(n, d) in &roots {
            p = p.mul(&Poly::new(vec![q(-n, 1), q(d, 1)])); // d t − n
            known.push(Algebraic::Rational(q(n, d)));
        }
        if let Some(d) = quadratic {
            p = p.mul(&poly(&[-d, 0, 1]));
            for s in [-1, 1] {
                known.push(Algebraic::from_surd(&Surd::new(q(0, 1), q(s, 1), q(d, 1))));
            }
        }
        let (l, h) = (Algebraic::Rational(lo.clone()), Algebraic::Rational(hi.clone()));
        let mut expected: Vec<Algebraic<Q>> =
            known.into_iter().filter(|r| *r > l && *r < h).collect();
        expected.sort();
        expected.dedup();
        let got = Algebraic::real_roots_between(&p, &lo, &hi);
        prop_assert_eq!(got.len(), expected.len());
        for (g, e) in got.iter().zip(&expected) {
            prop_assert_eq!(g.cmp(e), Ordering::Equal);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    /// The filtered sign of a polynomial at a rational against the product of its factors'
    /// signs: products of rational linear factors `d t − n`, evaluated at points on a root,
    /// near one (within `10⁻³⁰`, where the interval Horner cannot decide) and anywhere.
    #[test]
    fn poly_sign_is_the_product_of_its_factors_signs(
        roots in prop::collection::vec((-50i64..=50, 1i64..=7), 1..7),
        at in 0usize..6,
        offset in prop::sample::select(vec![0i64, 1, -1]),
        free in (-400i64..=400, 1i64..=9),
        scale in prop::sample::select(vec![-5i64, -1, 1, 3]),
    ) {
        let mut p = poly(&[scale]);
        for &(n, d) in &roots {
            p = p.mul(&Poly::new(vec![q(-n, 1), q(d, 1)]));
        }
        let tiny = Q::from_ratio(1, 1_000_000_000_000_000) * Q::from_ratio(1, 1_000_000_000_000_000);
        let x = match roots.get(at) {
            Some(&(n, d)) => q(n, d) + tiny * q(offset, 1),
            None => q(free.0, free.1),
        };
        let mut expected = if scale > 0 { Sign::Positive } else { Sign::Negative };
        for &(n, d) in &roots {
            let f = q(d, 1) * x.clone() - q(n, 1);
            expected = match f.exact_sign() {
                Sign::Zero => Sign::Zero,
                Sign::Negative => expected.flip(),
                Sign::Positive => expected,
            };
            if expected == Sign::Zero {
                break;
            }
        }
        prop_assert_eq!(p.sign_at(&x), expected);
    }
}
