//! The number layer against independent oracles: exact decimal parsing against hand values,
//! interval enclosures against exact rationals, surd signs against exact squaring, and the two
//! backends against each other.

use penumbra::num::{
    cmp_surds, convert, parse_rational, rational_from_json, simplest_between, ExactRing, Interval,
    NumQ, NumberError, RationalBackend, Ring, Sign, Surd, Q,
};
use proptest::prelude::*;
use std::cmp::Ordering;

#[test]
fn decimal_inputs_print_back_as_themselves() {
    // 11/5 lies 2.66e-16 above the double below it and 1.78e-16 below the one above
    // (the trait method: rug's inherent `Rational::to_f64` truncates, as GMP's mpq_get_d)
    let f = |x: Q| RationalBackend::to_f64(&x);
    assert_eq!(f(Q::from_ratio(11, 5)), 2.2);
    assert_eq!(RationalBackend::to_f64(&NumQ::from_ratio(11, 5)), 2.2);
    assert_eq!(f(Q::from_ratio(-1, 10)), -0.1);
    assert_eq!(f(Q::from_ratio(1, 3)), 1.0 / 3.0);
}

#[test]
fn decimals_are_exact() {
    let q = |n, d| Q::from_ratio(n, d);
    assert_eq!(parse_rational::<Q>("0.1").unwrap(), q(1, 10));
    assert_eq!(parse_rational::<Q>("1e-3").unwrap(), q(1, 1000));
    assert_eq!(parse_rational::<Q>("-2.5E+2").unwrap(), q(-250, 1));
    assert_eq!(parse_rational::<Q>("3/6").unwrap(), q(1, 2));
    assert_eq!(parse_rational::<Q>("0.5/3").unwrap(), q(1, 6));
    assert_eq!(parse_rational::<Q>(".5").unwrap(), q(1, 2));
    assert_eq!(parse_rational::<Q>("7.").unwrap(), q(7, 1));
    let v: serde_json::Value =
        serde_json::from_str("[0.1, 1e-3, \"1/3\", 12345678901234567890123]").unwrap();
    let a = v.as_array().unwrap();
    assert_eq!(rational_from_json::<Q>(&a[0]).unwrap(), q(1, 10));
    assert_eq!(rational_from_json::<Q>(&a[1]).unwrap(), q(1, 1000));
    assert_eq!(rational_from_json::<Q>(&a[2]).unwrap(), q(1, 3));
    assert_eq!(
        rational_from_json::<Q>(&a[3]).unwrap().to_string(),
        "12345678901234567890123"
    );
}

#[test]
fn bad_numbers_are_typed_errors() {
    for t in ["", "abc", "1..2", "1e", "--1", "1/2/3", "0x10", "1 2"] {
        assert!(
            matches!(parse_rational::<Q>(t), Err(NumberError::Malformed(_))),
            "{t:?}"
        );
    }
    for t in ["NaN", "inf", "-Infinity"] {
        assert!(
            matches!(parse_rational::<Q>(t), Err(NumberError::NonFinite(_))),
            "{t:?}"
        );
    }
    assert!(matches!(
        parse_rational::<Q>("1/0"),
        Err(NumberError::ZeroDenominator(_))
    ));
    assert!(matches!(
        parse_rational::<Q>("1e999999"),
        Err(NumberError::TooLarge(_))
    ));
    assert!(matches!(
        parse_rational::<Q>(&"9".repeat(5000)),
        Err(NumberError::TooLarge(_))
    ));
    assert!(rational_from_json::<Q>(&serde_json::json!(true)).is_err());
    assert!(penumbra::num::rational_from_f64::<Q>(f64::NAN).is_err());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    /// f64 values are read exactly, and the two backends agree exactly.
    #[test]
    fn f64_exact_and_backends_agree(x in any::<f64>().prop_filter("finite", |x| x.is_finite())) {
        let a = Q::from_f64_exact(x).unwrap();
        let b = NumQ::from_f64_exact(x).unwrap();
        prop_assert_eq!(convert::<Q, NumQ>(&a), b.clone());
        prop_assert_eq!(a.to_f64(), x);
        prop_assert_eq!(b.to_f64(), x);
    }

    /// Both backends round a rational to the nearest double: no double lies strictly closer
    /// (checked exactly against the two neighbours of the result), ties to even.
    #[test]
    fn to_f64_rounds_to_nearest(n in -(1i64 << 62)..(1i64 << 62), d in 1i64..(1i64 << 40), e in -60i32..60) {
        let mut x = Q::from_ratio(n, d);
        let two = Q::from_i64_exact(2);
        for _ in 0..e.abs() {
            x = if e > 0 { x * two.clone() } else { x / two.clone() };
        }
        let f = RationalBackend::to_f64(&x);
        prop_assert_eq!(f, RationalBackend::to_f64(&convert::<Q, NumQ>(&x)), "backends differ on {}", x);
        let err = |g: f64| (Q::from_f64_exact(g).unwrap() - x.clone()).abs();
        let e0 = err(f);
        for g in [f.next_up(), f.next_down()] {
            let eg = err(g);
            prop_assert!(e0 < eg || (e0 == eg && f.to_bits() % 2 == 0), "{} rounds to {} not {}", x, f, g);
        }
    }

    /// Interval arithmetic encloses the exact result of a random expression.
    #[test]
    fn intervals_enclose(xs in prop::array::uniform4(-1.0e6..1.0e6f64), ops in prop::array::uniform3(0u8..3)) {
        let mut iv = Interval::point(xs[0]);
        let mut ex = NumQ::from_f64_exact(xs[0]).unwrap();
        for (k, op) in ops.iter().enumerate() {
            let (i2, e2) = (Interval::point(xs[k + 1] / 3.0), NumQ::from_f64_exact(xs[k + 1] / 3.0).unwrap());
            match op {
                0 => { iv = iv + i2; ex += e2; }
                1 => { iv = iv - i2; ex -= e2; }
                _ => { iv = iv * i2; ex *= e2; }
            }
        }
        let lo = NumQ::from_f64_exact(iv.lo()).unwrap();
        let hi = NumQ::from_f64_exact(iv.hi()).unwrap();
        prop_assert!(lo <= ex && ex <= hi, "{:?} does not contain {}", iv, ex);
        if let Some(s) = iv.sign() { prop_assert_eq!(s, ex.exact_sign()); }
    }

    /// The sign of a + b√d against the independent oracle: compare a² with b²d by hand.
    #[test]
    fn surd_sign(a in -50i64..50, b in -50i64..50, d in 0i64..40, ad in 1i64..9, bd in 1i64..9) {
        let (aq, bq) = (Q::from_ratio(a, ad), Q::from_ratio(b, bd));
        let s = Surd::new(aq.clone(), bq.clone(), Q::from_i64_exact(d));
        let f = (a as f64 / ad as f64) + (b as f64 / bd as f64) * (d as f64).sqrt();
        // oracle: sign(a + b√d) from integer arithmetic on the squared magnitudes
        let (an, bn) = (a * bd, b * ad); // common denominator ad*bd > 0
        let want = if bn == 0 || d == 0 { Sign::of_i32(an.signum() as i32) }
            else if an == 0 { Sign::of_i32(bn.signum() as i32) }
            else if an.signum() == bn.signum() { Sign::of_i32(an.signum() as i32) }
            else { match (an * an).cmp(&(bn * bn * d)) { Ordering::Greater => Sign::of_i32(an.signum() as i32), Ordering::Less => Sign::of_i32(bn.signum() as i32), Ordering::Equal => Sign::Zero } };
        prop_assert_eq!(s.exact_sign(), want);
        if want != Sign::Zero && f.abs() > 1e-9 { prop_assert_eq!(Sign::of_i32(f.signum() as i32), want); }
        // inverse: s * s^-1 = 1
        if want != Sign::Zero {
            let one = s.clone() * s.inv().unwrap();
            prop_assert_eq!(one.as_rational(), Some(&Q::from_i64_exact(1)));
        }
    }

    /// Comparison across fields, against an independent integer computation:
    /// sign(c + √a - √b) with c = p - q by squaring in i128.
    #[test]
    fn surd_compare_fields(a in 1i64..200, b in 1i64..200, p in -20i64..20, q in -20i64..20) {
        let r = |x: i64| Q::from_i64_exact(x);
        let sa = Surd::new(r(p), r(1), r(a));
        let sb = Surd::new(r(q), r(1), r(b));
        let got = cmp_surds(&sa, &sb);
        let c = (p - q) as i128;
        let (a, b) = (a as i128, b as i128);
        // sign of t + 2c√a for integers t, c
        let sgn_surd = |t: i128, c: i128| -> i128 {
            if c == 0 || t.signum() == c.signum() { if t != 0 { t.signum() } else { c.signum() } }
            else if t == 0 { c.signum() }
            else { match (t * t).cmp(&(4 * c * c * a)) { Ordering::Greater => t.signum(), Ordering::Less => c.signum(), Ordering::Equal => 0 } }
        };
        // u = c + √a; sign(u) then compare u² = c² + a + 2c√a with b
        let su = if c >= 0 || c * c < a { 1 } else if c * c == a { 0 } else { -1 };
        // u <= 0 < √b: u - √b < 0
        let want = if su <= 0 { -1 } else { sgn_surd(c * c + a - b, c) };
        let want = match want { x if x < 0 => Ordering::Less, 0 => Ordering::Equal, _ => Ordering::Greater };
        prop_assert_eq!(got, want, "p={} q={} a={} b={}", p, q, a, b);
        prop_assert_eq!(cmp_surds(&sb, &sa), got.reverse());
    }
}

#[test]
fn interval_sign_of_exact_zero() {
    let z = Interval::point(3.0) - Interval::point(3.0);
    assert_eq!(z.sign(), Some(Sign::Zero));
    let t = Interval::point(0.1) * Interval::point(3.0) - Interval::point(0.3);
    // 0.1*3 is inexact in binary: the interval is wide enough to be honest
    let ex = NumQ::from_f64_exact(0.1).unwrap() * NumQ::from_i64_exact(3)
        - NumQ::from_f64_exact(0.3).unwrap();
    let lo = NumQ::from_f64_exact(t.lo()).unwrap();
    let hi = NumQ::from_f64_exact(t.hi()).unwrap();
    assert!(lo <= ex && ex <= hi);
}

proptest! {
    /// `enclose` holds the value and is tight: a point exactly when the value is a double,
    /// else two neighbouring doubles around it (checked exactly), in both backends.
    #[test]
    fn enclosures_are_tight(n in -(1i64 << 62)..(1i64 << 62), d in 1i64..(1i64 << 56), small in any::<bool>()) {
        let (n, d) = if small { (n >> 20, (d >> 20).max(1)) } else { (n, d) };
        let x = Q::from_ratio(n, d);
        for (lo, hi) in [x.enclose(), convert::<Q, NumQ>(&x).enclose()] {
            let (l, h) = (Q::from_f64_exact(lo).unwrap(), Q::from_f64_exact(hi).unwrap());
            prop_assert!(l <= x && x <= h, "{} not in [{}, {}]", x, lo, hi);
            if lo == hi {
                prop_assert_eq!(l, x.clone());
            } else {
                prop_assert_eq!(lo.next_up(), hi, "{} loose: [{}, {}]", x, lo, hi);
            }
        }
    }
}

proptest! {
    /// An integer combination of three rationals (`RationalBackend::int_combination3`, the
    /// GMP backend's over a common denominator) is the sum of the products, computed one by
    /// one in the pure-Rust backend: shared, coprime and equal denominators, zero and
    /// cancelling coefficients, numerators far beyond 64 bits.
    #[test]
    fn integer_combinations_are_the_sums_of_products(
        c in prop::array::uniform3(-3i64..4),
        n in prop::array::uniform3(-(1i64 << 62)..(1i64 << 62)),
        d in prop::array::uniform3(1i64..1000),
        shared in 0u8..3,
        big in any::<bool>(),
    ) {
        let x: [Q; 3] = std::array::from_fn(|k| {
            let den = match shared { 0 => d[0], 1 => d[0] * d[k], _ => d[k] };
            let v = Q::from_ratio(n[k], den);
            if big { v.clone() * v * Q::from_ratio(n[(k + 1) % 3] | 1, 7) } else { v }
        });
        let expected = (0..3).fold(NumQ::from_i64_exact(0), |acc, k| {
            acc + NumQ::from_i64_exact(c[k]) * convert::<Q, NumQ>(&x[k])
        });
        let xn: [NumQ; 3] = std::array::from_fn(|k| convert::<Q, NumQ>(&x[k]));
        prop_assert_eq!(convert::<Q, NumQ>(&Q::int_combination3(&c, &x)), expected.clone());
        prop_assert_eq!(NumQ::int_combination3(&c, &xn), expected);
    }
}

proptest! {
    /// The crossing of two lines (`RationalBackend::line_crossing`, the GMP backend's in
    /// integer homogeneous coordinates) is the pure-Rust backend's, computed along the first
    /// line, and lies on both lines (exact cross products); shared and different
    /// denominators, integer and fractional points.
    #[test]
    fn line_crossings_agree_and_lie_on_both_lines(
        n in prop::array::uniform8(-(1i64 << 40)..(1i64 << 40)),
        d in prop::array::uniform8(1i64..5000),
        shared in any::<bool>(),
    ) {
        let pt = |k: usize| -> [Q; 2] {
            let (d0, d1) = if shared { (d[k], d[k]) } else { (d[k], d[(k + 4) % 8]) };
            [Q::from_ratio(n[2 * k], d0), Q::from_ratio(n[2 * k + 1], d1)]
        };
        let (p, q, r, s) = (pt(0), pt(1), pt(2), pt(3));
        let det = |a: &[Q; 2], b: &[Q; 2], c: &[Q; 2]| {
            (b[0].clone() - a[0].clone()) * (c[1].clone() - a[1].clone())
                - (b[1].clone() - a[1].clone()) * (c[0].clone() - a[0].clone())
        };
        let dir = |a: &[Q; 2], b: &[Q; 2]| [b[0].clone() - a[0].clone(), b[1].clone() - a[1].clone()];
        let (u, v) = (dir(&p, &q), dir(&r, &s));
        prop_assume!(u[0].clone() * v[1].clone() - u[1].clone() * v[0].clone() != Q::zero());
        let x = Q::line_crossing(&p, &q, &r, &s);
        prop_assert!(det(&p, &q, &x).is_zero() && det(&r, &s, &x).is_zero());
        let num = |a: &[Q; 2]| a.clone().map(|c| convert::<Q, NumQ>(&c));
        let y = NumQ::line_crossing(&num(&p), &num(&q), &num(&r), &num(&s));
        prop_assert_eq!(num(&x), y);
    }
}

proptest! {
    /// `Ring::sum_of_products` (dot and cross products; the GMP backend's over a common
    /// denominator, reduced once) is the pure-Rust backend's product-by-product sum: zero
    /// factors, subtracted terms, equal, shared and coprime denominators, empty sums.
    #[test]
    fn sums_of_products_are_the_products_summed(
        n in prop::collection::vec((-(1i64 << 50)..(1i64 << 50), 1i64..400, any::<bool>()), 0..7),
        zero in 0usize..8,
        equal in any::<bool>(),
    ) {
        let xs: Vec<Q> = n
            .iter()
            .enumerate()
            .map(|(i, &(v, d, _))| if i == zero { Q::zero() } else { Q::from_ratio(v, if equal { 12 } else if d % 3 == 0 { 1 } else { d }) })
            .collect();
        let pairs: Vec<(&Q, &Q, bool)> =
            (0..xs.len() / 2).map(|i| (&xs[2 * i], &xs[2 * i + 1], n[2 * i].2)).collect();
        let expected = pairs.iter().fold(NumQ::zero(), |acc, (a, b, minus)| {
            let p = convert::<Q, NumQ>(a) * convert::<Q, NumQ>(b);
            if *minus { acc - p } else { acc + p }
        });
        prop_assert_eq!(convert::<Q, NumQ>(&Q::sum_of_products(&pairs)), expected);
    }
}

/// `b·√d` with rational `b`.
fn root(b: Q, d: i64) -> Surd<Q> {
    Surd::new(Q::from_i64_exact(0), b, Q::from_i64_exact(d))
}

/// Numbers of several quadratic fields (towers), against hand-derived signs: identities that
/// hold exactly (a redundant radicand, √6 beside √2 and √3), and cancellations far below the
/// resolution of f64.
#[test]
fn multiquadratic_signs_hand_derived() {
    let one = || Q::from_i64_exact(1);
    let q = Q::from_i64_exact;
    // (√2 + √3)² − 5 − 2√6 = 0, with √6 a radicand of its own
    let s23 = root(one(), 2) + root(one(), 3);
    let z = s23.clone() * s23.clone() - Surd::rational(q(5)) - root(q(2), 6);
    assert!(z.quadratic().is_none(), "a tower element");
    assert_eq!(z.exact_sign(), Sign::Zero);
    // √2 + √3 < √10: (√2 + √3)² = 5 + 2√6 < 10 since 24 < 25
    assert_eq!((s23.clone() - root(one(), 10)).exact_sign(), Sign::Negative);
    assert_eq!(cmp_surds(&s23, &root(one(), 10)), Ordering::Less);
    // √2·√3 + √6 = 2√6 ≠ 0, though its norm over √6 is (√2·√3)² − 6 = 0 (√6 lies in the
    // field of √2 and √3): its inverse is 1/(2√6) = √6/12
    let v = root(one(), 2) * root(one(), 3) + root(one(), 6);
    assert_eq!(v.norm().exact_sign(), Sign::Zero);
    let vi = v.inv().expect("nonzero");
    assert_eq!(
        (vi - root(Q::from_ratio(1, 12), 6)).exact_sign(),
        Sign::Zero
    );
    // 1/(√2 + √3) = √3 − √2
    let inv = s23.inv().expect("nonzero");
    assert_eq!(
        (inv - root(one(), 3) + root(one(), 2)).exact_sign(),
        Sign::Zero
    );
    // n < √(n² + 1) < n + 1/(2n): with n = 10⁸, m = 10⁸ + 7 the sum √(n²+1) + √(m²+1) exceeds
    // n + m by about 10⁻⁸, far below an ulp of 2·10⁸ (about 3·10⁻⁸): f64 cannot see it
    let (n, m) = (100_000_000i64, 100_000_007i64);
    let sum = root(one(), n * n + 1) + root(one(), m * m + 1);
    let lower = Surd::rational(q(n + m));
    assert_eq!((sum.clone() - lower.clone()).exact_sign(), Sign::Positive);
    let upper = lower + Surd::rational(Q::from_ratio(1, 2 * n) + Q::from_ratio(1, 2 * m));
    assert_eq!((sum.clone() - upper).exact_sign(), Sign::Negative);
    assert_eq!(
        ((n * n + 1) as f64).sqrt() + ((m * m + 1) as f64).sqrt() - (n + m) as f64,
        0.0,
        "f64 rounds the difference away (why the exact stage is needed)"
    );
    // the same numbers as algebraic numbers: a root of a rational polynomial, ordered alike
    use penumbra::num::Algebraic;
    let a = Algebraic::from_surd(&sum);
    assert_eq!(a.cmp(&Algebraic::Rational(q(n + m))), Ordering::Greater);
    let s3 = Algebraic::from_surd(&s23);
    let (lo, hi) = s3.bounds();
    assert!(lo <= Q::from_ratio(31463, 10000) && Q::from_ratio(31462, 10000) <= hi);
}

proptest! {
    /// Towers of two or three fields: ring identities hold exactly ((x + y)·z = x·z + y·z,
    /// x·x⁻¹ = 1), and signs agree with f64 evaluation wherever the value is far from zero
    /// (an independent computation); the algebraic number of each has the same sign.
    #[test]
    fn multiquadratic_arithmetic(
        c in prop::collection::vec((-20i64..20, 1i64..7, -9i64..9, 1i64..5), 3),
        d in prop::sample::subsequence(vec![2i64, 3, 5, 6, 7, 10, 11, 15], 3),
    ) {
        let mk = |k: usize| {
            let (a, ad, b, bd) = c[k];
            Surd::new(Q::from_ratio(a, ad), Q::from_ratio(b, bd), Q::from_i64_exact(d[k]))
        };
        let f = |k: usize| {
            let (a, ad, b, bd) = c[k];
            a as f64 / ad as f64 + b as f64 / bd as f64 * (d[k] as f64).sqrt()
        };
        let (x, y, z) = (mk(0), mk(1), mk(2));
        let lhs = (x.clone() + y.clone()) * z.clone();
        let rhs = x.clone() * z.clone() + y.clone() * z.clone();
        prop_assert_eq!((lhs - rhs).exact_sign(), Sign::Zero);
        let w = x.clone() * y.clone() + z.clone();
        let fw = f(0) * f(1) + f(2);
        let s = w.exact_sign();
        if fw.abs() > 1e-9 {
            prop_assert_eq!(s, Sign::of_i32(fw.signum() as i32), "{} ≈ {}", w, fw);
        }
        if s != Sign::Zero {
            let back = w.clone() * w.inv().expect("nonzero");
            prop_assert_eq!((back - Surd::rational(Q::from_i64_exact(1))).exact_sign(), Sign::Zero);
        }
        let alg = penumbra::num::Algebraic::from_surd(&w);
        prop_assert_eq!(alg.cmp(&penumbra::num::Algebraic::Rational(Q::from_i64_exact(0))) as i32, s as i32);
    }
}

/// The smallest denominator, then the smallest |numerator|, of a rational strictly inside
/// `(lo, hi)`, by search over denominators.
fn simplest_by_search(lo: &Q, hi: &Q) -> Q {
    for d in 1i64.. {
        let dq = Q::from_i64_exact(d);
        let mut best: Option<Q> = None;
        // the integers n with lo·d < n < hi·d, the one of least |n|
        let (l, h) = (
            (lo.clone() * dq.clone()).to_f64(),
            (hi.clone() * dq).to_f64(),
        );
        for n in (l.floor() as i64 - 1)..=(h.ceil() as i64 + 1) {
            let x = Q::from_ratio(n, d);
            if &x > lo
                && &x < hi
                && best
                    .as_ref()
                    .is_none_or(|b| RationalBackend::abs(&x) < RationalBackend::abs(b))
            {
                best = Some(x);
            }
        }
        if let Some(b) = best {
            return b;
        }
    }
    unreachable!()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    /// `simplest_between` against the search over denominators, on intervals with small ends
    /// of either sign, touching integers or not.
    #[test]
    fn simplest_between_is_the_least_denominator(
        a in -60i64..60, b in 1i64..40, c in -60i64..60, d in 1i64..40,
    ) {
        let (x, y) = (Q::from_ratio(a, b), Q::from_ratio(c, d));
        prop_assume!(x != y);
        let (lo, hi) = if x < y { (x, y) } else { (y, x) };
        prop_assert_eq!(simplest_between(&lo, &hi), simplest_by_search(&lo, &hi));
    }

    /// On ends of hundreds of bits: strictly inside, and its denominator at most
    /// `⌈1 / (hi − lo)⌉` (an interval that long holds a fraction with that denominator).
    #[test]
    fn simplest_between_long_ends(
        n in prop::collection::vec(any::<u64>(), 8), shift in 0u32..200,
    ) {
        let big = |w: &[u64]| w.iter().fold(Q::from_i64_exact(0), |acc, &v| {
            acc * Q::from_i64_exact(1 << 32) * Q::from_i64_exact(1 << 32)
                + Q::from_bigints(&num_bigint::BigInt::from(v), &num_bigint::BigInt::from(1))
        });
        let (p, q) = (big(&n[..4]), big(&n[4..]) + Q::from_i64_exact(1));
        let x = p / q;
        let w = Q::from_bigints(&1.into(), &(num_bigint::BigInt::from(1) << shift));
        let (lo, hi) = (x.clone() - w.clone(), x + w.clone());
        let s = simplest_between(&lo, &hi);
        prop_assert!(s > lo && s < hi);
        let (_, den) = s.to_bigints();
        let bound = (num_bigint::BigInt::from(1) << shift) / 2 + 1;
        prop_assert!(den <= bound, "{} > {}", den, bound);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    /// `primitive_multiple` of a positive rational multiple of an integer vector is that vector
    /// divided by the gcd of its entries (computed here by Euclid on `i64`): signs kept, zero
    /// entries kept, the zero vector itself.
    #[test]
    fn primitive_multiple_is_the_reduced_integer_vector(
        v in prop::array::uniform3(-60i64..=60),
        scale in (1i64..=1_000_000_007, 1i64..=999_983),
    ) {
        fn gcd(a: i64, b: i64) -> i64 {
            if b == 0 { a.abs() } else { gcd(b, a % b) }
        }
        let g = v.iter().fold(0, |g, &x| gcd(g, x));
        let s = Q::from_ratio(scale.0, scale.1);
        let scaled = v.map(|x| Q::from_i64_exact(x) * s.clone());
        let expected = if g == 0 { scaled.clone() } else { v.map(|x| Q::from_i64_exact(x / g)) };
        prop_assert_eq!(penumbra::num::primitive_multiple(&scaled), expected);
    }
}

/// `Poly::primitive` (both backends: the num run takes the generic path, the rug run GMP's)
/// is a positive multiple with coprime integer coefficients, checked against the definition
/// with `num_bigint` on random rational polynomials, and Sturm sequences made of such terms
/// count the same roots as the plain ones (the real roots of products of known linear and
/// quadratic factors, counted on intervals with rational ends).
#[test]
fn primitive_polynomials_are_positive_coprime_integer_multiples() {
    use num_bigint::BigInt;
    use num_integer::Integer;
    use penumbra::num::{Algebraic, Poly, RationalBackend, Q};
    let q = |n: i64, d: i64| Q::from_ratio(n, d);
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = |m: i64| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state % (2 * m as u64 + 1)) as i64 - m
    };
    for _ in 0..200 {
        let deg = 1 + next(3).unsigned_abs() as usize;
        let c: Vec<Q> = (0..=deg)
            .map(|_| q(next(1_000_000_007), 1 + next(10_000).abs()))
            .collect();
        let p = Poly::new(c);
        if p.is_zero() {
            continue;
        }
        let pp = p.primitive();
        assert_eq!(pp.coeffs().len(), p.coeffs().len());
        let mut g = BigInt::from(0);
        for c in pp.coeffs() {
            let (n, d) = c.to_bigints();
            assert_eq!(d, BigInt::from(1), "an integer coefficient");
            g = g.gcd(&n);
        }
        assert_eq!(g, BigInt::from(1), "coprime");
        // one ratio, positive, for every nonzero coefficient
        let ratios: Vec<Q> = p
            .coeffs()
            .iter()
            .zip(pp.coeffs())
            .filter(|(a, _)| !a.is_zero())
            .map(|(a, b)| b.clone() / a.clone())
            .collect();
        assert!(ratios.iter().all(|r| r == &ratios[0]) && ratios[0] > Q::zero());
    }
    // (t − 1/3)(t + 5/7)(t² − 2)(3t − 11/2): roots −√2, −5/7, 1/3, √2, 11/6
    let lin = |a: Q, b: Q| Poly::new(vec![a, b]);
    let p = lin(q(-1, 3), q(1, 1))
        .mul(&lin(q(5, 7), q(1, 1)))
        .mul(&Poly::new(vec![q(-2, 1), q(0, 1), q(1, 1)]))
        .mul(&lin(q(-11, 2), q(3, 1)))
        .scale(&q(-7, 13));
    let roots = Algebraic::real_roots(&p);
    assert_eq!(roots.len(), 5);
    for (k, want) in [(1, q(-5, 7)), (2, q(1, 3)), (4, q(11, 6))] {
        assert_eq!(
            roots[k].cmp(&Algebraic::Rational(want)),
            Ordering::Equal,
            "root {k}"
        );
    }
    let two = Algebraic::real_roots(&Poly::new(vec![q(-2, 1), q(0, 1), q(1, 1)]));
    assert_eq!(roots[0].cmp(&two[0]), Ordering::Equal, "−√2");
    assert_eq!(roots[3].cmp(&two[1]), Ordering::Equal, "√2");
    for (lo, hi, n) in [
        (q(-2, 1), q(0, 1), 2),
        (q(0, 1), q(3, 2), 2),
        (q(3, 2), q(2, 1), 1),
        (q(-1, 1), q(1, 1), 2),
    ] {
        assert_eq!(
            Algebraic::real_roots_between(&p, &lo, &hi).len(),
            n,
            "({lo:?}, {hi:?})"
        );
    }
}

/// `enclose` on rationals too long for doubles (numerators and denominators of 54 to 300
/// bits, both signs, dyadic values with long numerators that doubles hold exactly or not,
/// values next to the subnormal range) is the tightest enclosure: checked against exact
/// comparisons of the rationals with the bounds' exact values — the bounds hold the value,
/// are one double apart unless equal, equal exactly when the value is a double, and the
/// nearest double is one of them.
#[test]
fn enclosures_of_long_rationals_are_tight_and_hold_the_value() {
    use num_bigint::BigInt;
    use penumbra::num::{RationalBackend, Q};
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut bits = |n: u32| -> BigInt {
        let mut v = BigInt::from(1);
        for _ in 0..n {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            v = v * 2 + (state & 1);
        }
        v
    };
    let mut cases: Vec<Q> = Vec::new();
    for k in 0..300u32 {
        let (nb, db) = (54 + (k * 7) % 247, 1 + (k * 13) % 300);
        let (n, d) = (bits(nb), bits(db));
        let sign = if k % 2 == 0 { 1 } else { -1 };
        cases.push(Q::from_bigints(&(n * sign), &d));
    }
    // dyadics over powers of two: 2^70 + 2^18 (53 significant bits: a double, unless the
    // power makes it subnormal), 2^60 + 1 (61 bits: not a double), −3·2^90 (a double)
    let two = BigInt::from(2);
    for e in [0u32, 5, 80, 1000, 1070] {
        let den = two.pow(e);
        cases.push(Q::from_bigints(&(two.pow(70) + two.pow(18)), &den));
        cases.push(Q::from_bigints(&(two.pow(60) + 1), &den));
        cases.push(Q::from_bigints(&(two.pow(90) * BigInt::from(-3)), &den));
    }
    for x in &cases {
        let (lo, hi) = x.enclose();
        let exact = |f: f64| Q::from_f64_exact(f);
        match (exact(lo), exact(hi)) {
            (Some(l), Some(h)) => assert!(&l <= x && x <= &h, "{x:?} in [{lo}, {hi}]"),
            (None, Some(h)) => assert!(x <= &h && lo == f64::NEG_INFINITY, "{x:?}"),
            (Some(l), None) => assert!(&l <= x && hi == f64::INFINITY, "{x:?}"),
            (None, None) => panic!("{x:?}: no finite bound"),
        }
        let is_double = exact(RationalBackend::to_f64(x)).is_some_and(|f| &f == x);
        if is_double {
            assert_eq!(lo, hi, "{x:?} is a double");
        } else {
            assert_eq!(lo.next_up(), hi, "{x:?}: one double apart");
        }
        let f = RationalBackend::to_f64(x);
        assert!(
            f == lo || f == hi,
            "{x:?}: nearest {f} outside [{lo}, {hi}]"
        );
    }
}

/// Rationals whose nearest double is subnormal (or the least normal binade, whose grid is the
/// same `2⁻¹⁰⁷⁴`), hand-derived: there a double has fewer than 53 significant bits, so
/// rounding a quotient to 53 bits first and to the grid after rounds twice (found by
/// `long_rationals_near_ties_round_and_enclose_alike`: both backends did), and GMP's
/// truncating `mpq_get_d` is not the nearest double for a short dyadic below `2⁻¹⁰²²`.
#[test]
fn subnormal_quotients_round_once() {
    let two = Q::from_i64_exact(2);
    let pow2 = |p: i64| {
        let mut x = Q::from_i64_exact(1);
        for _ in 0..p.unsigned_abs() {
            x = if p > 0 {
                x * two.clone()
            } else {
                x / two.clone()
            };
        }
        x
    };
    let grid = pow2(-1074); // the least subnormal
    let int = |n: i64| Q::from_i64_exact(n);
    let third = |k: i64| Q::from_i64_exact(1) / (int(3) * pow2(k)); // 1/(3·2^k): not dyadic
                                                                    // (value in units of 2^-1074, expected nearest double in the same units)
    let cases: Vec<(Q, i64)> = vec![
        // k + 1/2 + ε with k = 2^20 even: 53 bits keep k + 1/2, whose tie goes to k; nearest k + 1
        (
            int(1 << 20) + Q::from_ratio(1, 2) + third(40),
            (1 << 20) + 1,
        ),
        ((int(1 << 20) + Q::from_ratio(1, 2)) - third(40), 1 << 20),
        // exact ties go to even
        (int(1 << 20) + Q::from_ratio(1, 2), 1 << 20),
        (Q::from_ratio(3, 2), 2),
        // around half the least subnormal
        (Q::from_ratio(1, 2), 0),
        (Q::from_ratio(1, 2) + third(60), 1),
        (Q::from_ratio(1, 2) - third(60), 0),
        (third(80), 0),
        // the least normal binade: 2^52 + 2^51 + 3/4 rounds up
        (
            int((1 << 52) + (1 << 51)) + Q::from_ratio(3, 4),
            (1 << 52) + (1 << 51) + 1,
        ),
        (int((1 << 53) - 1) + Q::from_ratio(2, 3), 1 << 53),
    ];
    for (units, nearest) in cases {
        let x = units.clone() * grid.clone();
        // the short dyadic (2^52 + 2^27 − 1) / 2^1100 = 2^26 + 2 − 2^-26 grid units
        for neg in [false, true] {
            let x = if neg { -x.clone() } else { x.clone() };
            let want = nearest as f64 * 2f64.powi(-1000) * 2f64.powi(-74);
            let want = if neg { -want } else { want };
            let y = convert::<Q, NumQ>(&x);
            assert_eq!(
                RationalBackend::to_f64(&x).to_bits(),
                want.to_bits(),
                "{units} units"
            );
            assert_eq!(
                RationalBackend::to_f64(&y).to_bits(),
                want.to_bits(),
                "num: {units}"
            );
            let (lo, hi) = x.enclose();
            assert_eq!((lo, hi), y.enclose(), "{units} units");
            let (l, h) = (
                Q::from_f64_exact(lo).unwrap(),
                Q::from_f64_exact(hi).unwrap(),
            );
            assert!(l <= x && x <= h, "{units} units in [{lo:e}, {hi:e}]");
            assert!(
                lo == want || hi == want,
                "{units} units: nearest in the enclosure"
            );
        }
    }
    let short = (int(1 << 52) + int(1 << 27) - int(1)) * pow2(-1100);
    let want = ((1i64 << 26) + 2) as f64 * 2f64.powi(-1000) * 2f64.powi(-74);
    assert_eq!(
        RationalBackend::to_f64(&short),
        want,
        "GMP truncates to 2^26 + 1 units"
    );
    assert_eq!(RationalBackend::to_f64(&convert::<Q, NumQ>(&short)), want);
}

proptest! {
    /// Long rationals next to a double or to the midpoint between two neighbouring doubles
    /// (`δ` of 2⁻⁶⁰ to 2⁻²⁰⁰ relative, with a non-dyadic denominator, on either side), the
    /// midpoints themselves and the doubles (long denominators when tiny): both backends round them to the same nearest double and enclose
    /// them in the same two neighbouring doubles. The GMP backend reads only the top bits of
    /// such numbers when they decide; the pure-Rust backend divides them exactly. Checked
    /// exactly as well: the enclosure holds the value, and the rounding error of the nearest
    /// double is no larger than either neighbour's (ties to even).
    #[test]
    fn long_rationals_near_ties_round_and_enclose_alike(
        m in (1u64 << 52)..(1u64 << 53),
        e in -1100i32..960,
        k in 60u32..200,
        third in 1u64..1000,
        side in 0u8..6,
        neg in any::<bool>(),
    ) {
        let two = Q::from_i64_exact(2);
        let pow2 = |p: i32| {
            let mut x = Q::from_i64_exact(1);
            for _ in 0..p.unsigned_abs() {
                x = if p > 0 { x * two.clone() } else { x / two.clone() };
            }
            x
        };
        let f = Q::from_i64_exact(m as i64) * pow2(e); // a double (unless the scale leaves the range)
        let ulp = pow2(e);
        let half = ulp.clone() / two.clone();
        // δ = ulp · 2^-k / (3 · third + 1), never dyadic
        let delta = ulp.clone() * pow2(-(k as i32)) / Q::from_i64_exact((3 * third + 1) as i64);
        let x = match side {
            0 => f.clone() + delta,
            1 => f.clone() - delta,
            2 => f.clone() + half.clone() + delta,
            3 => f.clone() + half.clone() - delta,
            4 => f.clone() + half.clone(),
            _ => f.clone(),
        };
        let x = if neg { -x } else { x };
        let y = convert::<Q, NumQ>(&x);
        let r = RationalBackend::to_f64(&x);
        prop_assert_eq!(r.to_bits(), RationalBackend::to_f64(&y).to_bits(), "to_f64 of {}", x);
        prop_assert_eq!(x.enclose(), y.enclose(), "enclose of {}", x);
        let (lo, hi) = x.enclose();
        if let (Some(l), Some(h)) = (Q::from_f64_exact(lo), Q::from_f64_exact(hi)) {
            prop_assert!(l <= x && x <= h, "{} not in [{}, {}]", x, lo, hi);
        }
        if let Some(rq) = Q::from_f64_exact(r) {
            let err = |g: &Q| (g.clone() - x.clone()).abs();
            let e0 = err(&rq);
            for g in [r.next_up(), r.next_down()] {
                if let Some(gq) = Q::from_f64_exact(g) {
                    let eg = err(&gq);
                    prop_assert!(e0 < eg || (e0 == eg && r.to_bits() % 2 == 0), "{} rounds to {} not {}", x, r, g);
                }
            }
        }
    }
}

proptest! {
    /// `cmp_exact` (the GMP backend's tests equal representations first) is the exact order:
    /// the same as `cmp` and as the pure-Rust backend's, on values built along different
    /// paths that are often equal (`a/b` and `ka/kb`) and on nearby different ones.
    #[test]
    fn cmp_exact_is_the_order(a in -1000i64..1000, b in 1i64..1000, k in 1i64..50, c in -1000i64..1000, d in 1i64..1000, same in any::<bool>()) {
        let x = Q::from_ratio(a, b);
        let y = if same { Q::from_ratio(a * k, b * k) } else { Q::from_ratio(c, d) };
        let o = x.cmp_exact(&y);
        prop_assert_eq!(o, x.cmp(&y));
        prop_assert_eq!(o, convert::<Q, NumQ>(&x).cmp_exact(&convert::<Q, NumQ>(&y)));
        // the order of the cross products, independently
        let (lhs, rhs) = (
            if same { (a * k) as i128 * b as i128 } else { a as i128 * d as i128 },
            if same { a as i128 * (b * k) as i128 } else { c as i128 * b as i128 },
        );
        prop_assert_eq!(o, lhs.cmp(&rhs));
    }
}

proptest! {
    /// `a + b√(p/q)` with a fractional radicand (kept as `√(pq)/q`): its sign against the
    /// integer comparison of `a²q` with `b²p`, and `(s − a)² = b² p/q` exactly.
    #[test]
    fn surds_of_fractions(a in -50i64..50, b in -50i64..50, p in 0i64..40, q in 1i64..12) {
        let d = Q::from_ratio(p, q);
        let s = Surd::new(Q::from_i64_exact(a), Q::from_i64_exact(b), d.clone());
        let want = if b == 0 || p == 0 {
            Sign::of_i32(a.signum() as i32)
        } else if a == 0 || a.signum() == b.signum() {
            Sign::of_i32(if a == 0 { b.signum() } else { a.signum() } as i32)
        } else {
            match (a * a * q).cmp(&(b * b * p)) {
                Ordering::Greater => Sign::of_i32(a.signum() as i32),
                Ordering::Less => Sign::of_i32(b.signum() as i32),
                Ordering::Equal => Sign::Zero,
            }
        };
        prop_assert_eq!(s.exact_sign(), want);
        let r = s - Surd::rational(Q::from_i64_exact(a));
        let sq = r.clone() * r;
        prop_assert_eq!(sq.as_rational(), Some(&(Q::from_i64_exact(b * b) * d)));
    }
}
