//! Cross-check against an independent SymPy oracle (`tests/oracle/stab_oracle.py`).
//!
//! Generates, deterministically, four-line stabbing problems (random and constructed degenerate
//! families) and swath/plane sections, runs the library on each, writes all inputs and our
//! outputs to one JSON file and calls the oracle once. The oracle solves everything again by a
//! different method (point-pair parametrisation + resultants; direct elimination of the swath)
//! with exact arithmetic and exits nonzero with a report on any disagreement.
//!
//! Requires `python3` with `sympy` (CI installs it): the test fails otherwise. Set
//! `PENUMBRA_ORACLE_KEEP=1` to keep the case file (it is always kept on failure); rerun the
//! oracle alone with `python3 tests/oracle/stab_oracle.py FILE`.

use penumbra::io::stab_json::run_stab;
use penumbra::kernel::{section, swath, Line, Plane, Point3};
use penumbra::num::{to_ratio_string, RationalBackend, Q};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Value};
use std::process::Command;

type P = [Q; 3];

fn qi(v: i64) -> Q {
    Q::from_i64_exact(v)
}
fn qr(n: i64, d: i64) -> Q {
    Q::from_ratio(n, d)
}
fn pi(x: i64, y: i64, z: i64) -> P {
    [qi(x), qi(y), qi(z)]
}
fn add(a: &P, b: &P) -> P {
    [0, 1, 2].map(|i| a[i].clone() + b[i].clone())
}
fn sub(a: &P, b: &P) -> P {
    [0, 1, 2].map(|i| a[i].clone() - b[i].clone())
}
fn scale(k: &Q, a: &P) -> P {
    [0, 1, 2].map(|i| k.clone() * a[i].clone())
}
fn cross(a: &P, b: &P) -> P {
    [
        a[1].clone() * b[2].clone() - a[2].clone() * b[1].clone(),
        a[2].clone() * b[0].clone() - a[0].clone() * b[2].clone(),
        a[0].clone() * b[1].clone() - a[1].clone() * b[0].clone(),
    ]
}
fn dot(a: &P, b: &P) -> Q {
    a[0].clone() * b[0].clone() + a[1].clone() * b[1].clone() + a[2].clone() * b[2].clone()
}
fn is_zero(a: &P) -> bool {
    a.iter().all(|c| *c == qi(0))
}
fn sj(q: &Q) -> Value {
    Value::String(to_ratio_string(q))
}
fn pj(p: &P) -> Value {
    json!(p.iter().map(sj).collect::<Vec<_>>())
}

/// A line given by two distinct points.
type Seg = (P, P);

fn by_dir(p: &P, d: &P) -> Seg {
    (p.clone(), add(p, d))
}

/// An invertible integer affine map `x -> M x + t`.
struct Aff {
    m: [[i64; 3]; 3],
    t: [i64; 3],
}

impl Aff {
    fn identity() -> Aff {
        Aff {
            m: [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
            t: [0, 0, 0],
        }
    }
    fn random(rng: &mut ChaCha8Rng) -> Aff {
        loop {
            let m = [[0; 3]; 3].map(|r: [i64; 3]| r.map(|_| rng.gen_range(-2..=2)));
            let d = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
            if d != 0 {
                return Aff {
                    m,
                    t: [0; 3].map(|_| rng.gen_range(-3..=3)),
                };
            }
        }
    }
    fn pt(&self, p: &P) -> P {
        [0, 1, 2].map(|i| {
            (0..3).fold(qi(self.t[i]), |acc, j| {
                acc + qi(self.m[i][j]) * p[j].clone()
            })
        })
    }
    fn seg(&self, s: &Seg) -> Seg {
        (self.pt(&s.0), self.pt(&s.1))
    }
}

fn rpt(rng: &mut ChaCha8Rng, r: i64) -> P {
    pi(
        rng.gen_range(-r..=r),
        rng.gen_range(-r..=r),
        rng.gen_range(-r..=r),
    )
}
fn rdir(rng: &mut ChaCha8Rng, r: i64) -> P {
    loop {
        let d = rpt(rng, r);
        if !is_zero(&d) {
            return d;
        }
    }
}
fn rline(rng: &mut ChaCha8Rng, r: i64) -> Seg {
    let p = rpt(rng, r);
    (p.clone(), add(&p, &rdir(rng, r)))
}
/// The same line through two other points (for repeated-line cases).
fn respell(s: &Seg) -> Seg {
    let d = sub(&s.1, &s.0);
    (add(&s.0, &scale(&qi(2), &d)), sub(&s.0, &scale(&qi(3), &d)))
}

/// Rational point of the unit circle: ((1-m²)/(1+m²), 2m/(1+m²)).
fn circle(m: &Q) -> (Q, Q) {
    let one = qi(1);
    let m2 = m.clone() * m.clone();
    let den = one.clone() + m2.clone();
    ((one - m2) / den.clone(), qi(2) * m.clone() / den)
}
/// Rulings of x² + y² - z² = 1 through (cos θ, sin θ, 0): direction (∓sin θ, ±cos θ, 1).
fn hyperboloid_line(m: &Q, ruling: bool) -> Seg {
    let (c, s) = circle(m);
    let p = [c.clone(), s.clone(), qi(0)];
    let d = if ruling {
        [-s, c, qi(1)]
    } else {
        [s, -c, qi(1)]
    };
    by_dir(&p, &d)
}
/// Ruling x = c, z = c y of the paraboloid z = x y.
fn para1(c: i64) -> Seg {
    (pi(c, 0, 0), pi(c, 1, c))
}
/// Ruling y = k, z = k x of the paraboloid z = x y.
fn para2(k: i64) -> Seg {
    (pi(0, k, 0), pi(1, k, k))
}

fn distinct_ints(rng: &mut ChaCha8Rng, n: usize, lo: i64, hi: i64) -> Vec<i64> {
    let mut v: Vec<i64> = Vec::new();
    while v.len() < n {
        let x = rng.gen_range(lo..=hi);
        if !v.contains(&x) {
            v.push(x);
        }
    }
    v
}

fn stab_cases(rng: &mut ChaCha8Rng) -> Vec<(String, Vec<Seg>)> {
    let mut cases: Vec<(String, Vec<Seg>)> = Vec::new();
    let push = |cases: &mut Vec<(String, Vec<Seg>)>, fam: &str, aff: &Aff, ls: Vec<Seg>| {
        let i = cases
            .iter()
            .filter(|c| c.0.starts_with(&format!("{fam}#")))
            .count();
        cases.push((
            format!("{fam}#{i}"),
            ls.iter().map(|s| aff.seg(s)).collect(),
        ));
    };
    let aff = |rng: &mut ChaCha8Rng, i: usize| {
        if i == 0 {
            Aff::identity()
        } else {
            Aff::random(rng)
        }
    };

    for _ in 0..100 {
        let ls = (0..4).map(|_| rline(rng, 9)).collect();
        push(&mut cases, "random", &Aff::identity(), ls);
    }
    // all directions horizontal: the line at infinity of z = 0 is a projective transversal
    for i in 0..20 {
        let ls = (0..4)
            .map(|_| {
                let p = rpt(rng, 6);
                let d = loop {
                    let d = pi(rng.gen_range(-4..=4), rng.gen_range(-4..=4), 0);
                    if !is_zero(&d) {
                        break d;
                    }
                };
                by_dir(&p, &d)
            })
            .collect();
        let a = aff(rng, i);
        push(&mut cases, "horizontal", &a, ls);
    }
    // lines joining points of a small pool: many incidences (pencils, stars, planes, ...)
    for i in 0..60 {
        let n = rng.gen_range(4..=5);
        let flat = i % 4 == 3;
        let pool: Vec<P> = loop {
            let pool: Vec<P> = (0..n)
                .map(|_| {
                    if flat {
                        pi(rng.gen_range(-4..=4), rng.gen_range(-4..=4), 0)
                    } else {
                        rpt(rng, 4)
                    }
                })
                .collect();
            if (0..n).all(|a| (a + 1..n).all(|b| pool[a] != pool[b])) {
                break pool;
            }
        };
        let ls = (0..4)
            .map(|_| {
                let a = rng.gen_range(0..n);
                let b = loop {
                    let b = rng.gen_range(0..n);
                    if b != a {
                        break b;
                    }
                };
                (pool[a].clone(), pool[b].clone())
            })
            .collect();
        let a = aff(rng, i);
        push(&mut cases, "pool", &a, ls);
    }
    // one regulus: four lines of one ruling of z = x y
    for i in 0..15 {
        let cs = distinct_ints(rng, 4, -5, 5);
        let a = aff(rng, i);
        push(
            &mut cases,
            "regulus-paraboloid",
            &a,
            cs.iter().map(|&c| para1(c)).collect(),
        );
    }
    // one regulus of the hyperboloid x² + y² - z² = 1 (rational parametrisation)
    for i in 0..15 {
        let ms = distinct_ints(rng, 4, -7, 7);
        let ruling = rng.gen_bool(0.5);
        let a = aff(rng, i);
        push(
            &mut cases,
            "regulus-hyperboloid",
            &a,
            ms.iter()
                .map(|&m| hyperboloid_line(&qr(m, 3), ruling))
                .collect(),
        );
    }
    // three lines of one ruling and one of the other: the only transversal is that line itself
    for i in 0..10 {
        let ms = distinct_ints(rng, 4, -7, 7);
        let mut ls: Vec<Seg> = ms[..3]
            .iter()
            .map(|&m| hyperboloid_line(&qr(m, 3), true))
            .collect();
        ls.insert(rng.gen_range(0..4), hyperboloid_line(&qr(ms[3], 2), false));
        let a = aff(rng, i);
        push(&mut cases, "hyperboloid-mixed", &a, ls);
    }
    // the same on the paraboloid z = x y: three lines x = c, z = c y and one line y = k, z = k x
    for i in 0..6 {
        let cs = distinct_ints(rng, 3, -4, 4);
        let mut ls: Vec<Seg> = cs.iter().map(|&c| para1(c)).collect();
        ls.insert(rng.gen_range(0..4), para2(rng.gen_range(-4..=4)));
        let a = aff(rng, i);
        push(&mut cases, "paraboloid-mixed", &a, ls);
    }
    // three lines of a regulus and a random line
    for i in 0..15 {
        let cs = distinct_ints(rng, 3, -5, 5);
        let mut ls: Vec<Seg> = cs.iter().map(|&c| para1(c)).collect();
        ls.push(rline(rng, 6));
        let a = aff(rng, i);
        push(&mut cases, "regulus3+random", &a, ls);
    }
    // two intersecting pairs
    for i in 0..15 {
        let (p, q) = loop {
            let (p, q) = (rpt(rng, 5), rpt(rng, 5));
            if p != q {
                break (p, q);
            }
        };
        let ls = vec![
            by_dir(&p, &rdir(rng, 4)),
            by_dir(&p, &rdir(rng, 4)),
            by_dir(&q, &rdir(rng, 4)),
            by_dir(&q, &rdir(rng, 4)),
        ];
        let a = aff(rng, i);
        push(&mut cases, "two-pairs", &a, ls);
    }
    // concurrent lines
    for i in 0..10 {
        let p = rpt(rng, 5);
        let ls = (0..4).map(|_| by_dir(&p, &rdir(rng, 4))).collect();
        let a = aff(rng, i);
        push(&mut cases, "concurrent4", &a, ls);
        let p = rpt(rng, 5);
        let mut ls: Vec<Seg> = (0..3).map(|_| by_dir(&p, &rdir(rng, 4))).collect();
        ls.push(rline(rng, 6));
        let a = aff(rng, i);
        push(&mut cases, "concurrent3+1", &a, ls);
    }
    // coplanar lines (built in z = 0, then moved)
    let flat_line = |rng: &mut ChaCha8Rng| loop {
        let p = pi(rng.gen_range(-6..=6), rng.gen_range(-6..=6), 0);
        let q = pi(rng.gen_range(-6..=6), rng.gen_range(-6..=6), 0);
        if p != q {
            break (p, q);
        }
    };
    for i in 0..10 {
        let ls = (0..4).map(|_| flat_line(rng)).collect();
        let a = aff(rng, i);
        push(&mut cases, "coplanar4", &a, ls);
        let mut ls: Vec<Seg> = (0..3).map(|_| flat_line(rng)).collect();
        ls.push(rline(rng, 6));
        let a = aff(rng, i);
        push(&mut cases, "coplanar3+1", &a, ls);
    }
    // concurrent and coplanar: star + plane
    for i in 0..8 {
        let p = pi(rng.gen_range(-4..=4), rng.gen_range(-4..=4), 0);
        let ls = (0..4)
            .map(|_| {
                let d = loop {
                    let d = pi(rng.gen_range(-3..=3), rng.gen_range(-3..=3), 0);
                    if !is_zero(&d) {
                        break d;
                    }
                };
                by_dir(&p, &d)
            })
            .collect();
        let a = aff(rng, i);
        push(&mut cases, "concurrent-coplanar", &a, ls);
    }
    // parallel lines
    for i in 0..4 {
        let d = rdir(rng, 3);
        let a = aff(rng, i);
        let ls = (0..4).map(|_| by_dir(&rpt(rng, 5), &d)).collect();
        push(&mut cases, "parallel4", &a, ls);
        // coplanar parallel: offsets along one vector
        let (p, w) = (rpt(rng, 4), rdir(rng, 3));
        let ls = distinct_ints(rng, 4, -4, 4)
            .iter()
            .map(|&k| by_dir(&add(&p, &scale(&qi(k), &w)), &d))
            .collect();
        push(&mut cases, "parallel4-coplanar", &a, ls);
        let mut ls = vec![by_dir(&rpt(rng, 5), &d), by_dir(&rpt(rng, 5), &d)];
        ls.push(rline(rng, 6));
        ls.push(rline(rng, 6));
        push(&mut cases, "parallel2+2", &a, ls);
        let mut ls: Vec<Seg> = (0..3).map(|_| by_dir(&rpt(rng, 5), &d)).collect();
        ls.push(rline(rng, 6));
        push(&mut cases, "parallel3+1", &a, ls);
    }
    // repeated lines
    for i in 0..4 {
        let a = aff(rng, i);
        let (x, y, z) = (rline(rng, 6), rline(rng, 6), rline(rng, 6));
        push(
            &mut cases,
            "repeat-3distinct",
            &a,
            vec![x.clone(), respell(&x), y.clone(), z.clone()],
        );
        push(
            &mut cases,
            "repeat-2skew",
            &a,
            vec![x.clone(), y.clone(), respell(&x), respell(&y)],
        );
        push(
            &mut cases,
            "repeat-1",
            &a,
            vec![x.clone(), respell(&x), x.clone(), respell(&respell(&x))],
        );
        let p = rpt(rng, 5);
        let (u, v) = (by_dir(&p, &rdir(rng, 3)), by_dir(&p, &rdir(rng, 3)));
        push(
            &mut cases,
            "repeat-2meeting",
            &a,
            vec![u.clone(), respell(&v), respell(&u), v.clone()],
        );
        let d = rdir(rng, 3);
        let (u, v) = (by_dir(&rpt(rng, 5), &d), by_dir(&rpt(rng, 5), &d));
        push(
            &mut cases,
            "repeat-2parallel",
            &a,
            vec![u.clone(), v.clone(), respell(&u), v.clone()],
        );
        // x, y skew; w meets x: lines meeting x, y, w
        let w = by_dir(&add(&x.0, &sub(&x.1, &x.0)), &rdir(rng, 3));
        push(
            &mut cases,
            "repeat-pencils",
            &a,
            vec![x.clone(), y.clone(), w.clone(), respell(&w)],
        );
    }
    // pencils: x, y skew, w meets x at p; fourth line through p (a pencil) or meeting y and w
    for i in 0..10 {
        let a = aff(rng, i);
        let (x, y) = (rline(rng, 6), rline(rng, 6));
        let p = add(&x.0, &scale(&qi(rng.gen_range(-2..=2)), &sub(&x.1, &x.0)));
        let w = by_dir(&p, &rdir(rng, 3));
        let z = by_dir(&p, &rdir(rng, 3));
        push(&mut cases, "pencil-through-apex", &a, vec![x, y, w, z]);
    }
    // a tangent fourth line: one double transversal. z = x y with x = c, z = c y rulings; L4
    // through (x0, y0, x0 y0) with direction (1, a, y0 + a x0) lies in the tangent plane
    for i in 0..10 {
        let cs = distinct_ints(rng, 3, -4, 4);
        let (x0, y0) = (rng.gen_range(-4..=4), rng.gen_range(-4..=4));
        let aa = *[-3i64, -2, -1, 1, 2, 3].get(rng.gen_range(0..6)).unwrap();
        let mut ls: Vec<Seg> = cs.iter().map(|&c| para1(c)).collect();
        ls.push(by_dir(&pi(x0, y0, x0 * y0), &pi(1, aa, y0 + aa * x0)));
        let a = aff(rng, i);
        push(&mut cases, "tangent", &a, ls);
    }
    // a projective transversal parallel to an input: L4 through (x1, k1, k1 x1) with direction
    // (1, 0, k2) meets z = x y there and at its point at infinity; the ruling y = k2 is parallel
    for i in 0..10 {
        let cs = distinct_ints(rng, 3, -4, 4);
        let ks = distinct_ints(rng, 2, -4, 4);
        let x1 = rng.gen_range(-4..=4);
        let mut ls: Vec<Seg> = cs.iter().map(|&c| para1(c)).collect();
        ls.insert(
            rng.gen_range(0..4),
            by_dir(&pi(x1, ks[0], ks[0] * x1), &pi(1, 0, ks[1])),
        );
        let a = aff(rng, i);
        push(&mut cases, "parallel-candidate", &a, ls);
    }
    // two intersecting pairs whose planes meet in a line parallel to one input
    for i in 0..8 {
        let (k, m) = (rng.gen_range(1..=4), rng.gen_range(2..=5));
        let ls = vec![
            (pi(k, 0, 0), pi(k, 1, 0)),     // x = k, z = 0: parallel to the y axis
            (pi(1, 5, 0), pi(2, 6, 0)),     // in z = 0, meets the y axis at (0, 4, 0)
            (pi(0, 2, m), pi(0, 3, m + 1)), // in x = 0
            (pi(0, 2, m), pi(0, 3, m - 1)),
        ];
        let a = aff(rng, i);
        push(&mut cases, "pairs-parallel-excluded", &a, ls);
    }
    // the same, paraboloid regulus with members parallel to inputs: three lines of z = x y and one
    // ruling of the other family moved off the surface but parallel to it
    for i in 0..6 {
        let cs = distinct_ints(rng, 3, -4, 4);
        let mut ls: Vec<Seg> = cs.iter().map(|&c| para1(c)).collect();
        let k = rng.gen_range(-3..=3);
        ls.push(by_dir(&pi(0, k, 1), &pi(1, 0, k)));
        let a = aff(rng, i);
        push(&mut cases, "regulus3+offset-ruling", &a, ls);
    }
    cases
}

fn seg_json(s: &Seg) -> Value {
    json!([pj(&s.0), pj(&s.1)])
}

fn plane_through(a: &P, b: &P, c: &P) -> Option<Plane<Q>> {
    let n = cross(&sub(b, a), &sub(c, a));
    if is_zero(&n) {
        return None;
    }
    let n0 = -dot(&n, a);
    Some(Plane { n, n0 })
}

fn line_of(s: &Seg) -> Line<Q> {
    Line::through(&Point3::new(s.0.clone()), &Point3::new(s.1.clone())).expect("distinct points")
}

fn skew(a: &Seg, b: &Seg) -> bool {
    let (da, db) = (sub(&a.1, &a.0), sub(&b.1, &b.0));
    dot(&sub(&b.0, &a.0), &cross(&da, &db)) != qi(0)
}

fn swath_cases(rng: &mut ChaCha8Rng) -> Vec<Value> {
    let mut out = Vec::new();
    let add_case = |out: &mut Vec<Value>,
                    name: String,
                    ls: [Seg; 3],
                    pl: Plane<Q>,
                    expect: Option<&str>| {
        let q = swath(&line_of(&ls[0]), &line_of(&ls[1]), &line_of(&ls[2]))
            .expect("skew lines have a swath");
        let c = section(&q, &pl).expect("affine plane");
        let mut v = json!({
            "name": name,
            "lines": ls.iter().map(seg_json).collect::<Vec<_>>(),
            "plane": {"normal": pl.n.iter().map(sj).collect::<Vec<_>>(), "offset": sj(&pl.n0)},
            "quadric": q.m.iter().map(|r| r.iter().map(sj).collect::<Vec<_>>()).collect::<Vec<_>>(),
            "conic": {
                "origin": c.origin.iter().map(sj).collect::<Vec<_>>(),
                "e1": c.e1.iter().map(sj).collect::<Vec<_>>(),
                "e2": c.e2.iter().map(sj).collect::<Vec<_>>(),
                "coefficients": c.coefficients.iter().map(sj).collect::<Vec<_>>(),
                "kind": format!("{:?}", c.kind),
            }
        });
        if let Some(e) = expect {
            v["expect"] = json!(e);
        }
        out.push(v);
    };
    let skew3 = |rng: &mut ChaCha8Rng| loop {
        let ls = [rline(rng, 6), rline(rng, 6), rline(rng, 6)];
        if skew(&ls[0], &ls[1]) && skew(&ls[0], &ls[2]) && skew(&ls[1], &ls[2]) {
            break ls;
        }
    };
    let rq = |rng: &mut ChaCha8Rng| qr(rng.gen_range(-6..=6), rng.gen_range(1..=4));
    for i in 0..45 {
        let ls = skew3(rng);
        let pl = loop {
            let n = [rq(rng), rq(rng), rq(rng)];
            if !is_zero(&n) {
                break Plane { n, n0: rq(rng) };
            }
        };
        add_case(&mut out, format!("swath-random#{i}"), ls, pl, None);
    }
    // planes through one of the lines (and a point off it): the line and a line of the other
    // ruling, crossing
    for i in 0..20 {
        let ls = skew3(rng);
        let k = i % 3;
        let pl = loop {
            if let Some(pl) = plane_through(&ls[k].0, &ls[k].1, &rpt(rng, 6)) {
                break pl;
            }
        };
        add_case(
            &mut out,
            format!("swath-directrix#{i}"),
            ls,
            pl,
            Some("CrossingLines"),
        );
    }
    // paraboloid z = x y, moved: vertical planes give parabolas (other planes hyperbolas)
    for i in 0..10 {
        let cs = distinct_ints(rng, 3, -4, 4);
        let a = if i == 0 {
            Aff::identity()
        } else {
            Aff::random(rng)
        };
        let ls = [
            a.seg(&para1(cs[0])),
            a.seg(&para1(cs[1])),
            a.seg(&para1(cs[2])),
        ];
        let (p1, p2) = loop {
            let p1 = pi(rng.gen_range(-4..=4), rng.gen_range(-4..=4), 0);
            let p2 = pi(rng.gen_range(-4..=4), rng.gen_range(-4..=4), 0);
            // not parallel to an axis (x = c or y = k planes contain rulings)
            let d = sub(&p2, &p1);
            if d[0] != qi(0) && d[1] != qi(0) {
                break (p1, p2);
            }
        };
        let p3 = add(&p1, &pi(0, 0, 1));
        let pl = plane_through(&a.pt(&p1), &a.pt(&p2), &a.pt(&p3)).expect("plane");
        add_case(
            &mut out,
            format!("swath-paraboloid-vertical#{i}"),
            ls.clone(),
            pl,
            Some("Parabola"),
        );
        let z = rng.gen_range(1..=5);
        let pl = plane_through(
            &a.pt(&pi(0, 0, z)),
            &a.pt(&pi(1, 0, z)),
            &a.pt(&pi(0, 1, z)),
        )
        .expect("plane");
        add_case(
            &mut out,
            format!("swath-paraboloid-level#{i}"),
            ls,
            pl,
            Some("Hyperbola"),
        );
    }
    // hyperboloid x² + y² - z² = 1, moved: z = k circles (ellipses), z = x + k parabolas,
    // x = k (|k| > 1) hyperbolas, x = 1 crossing lines
    for i in 0..10 {
        let ms = distinct_ints(rng, 3, -7, 7);
        let a = if i == 0 {
            Aff::identity()
        } else {
            Aff::random(rng)
        };
        let ls = [0, 1, 2].map(|j| a.seg(&hyperboloid_line(&qr(ms[j], 3), true)));
        let k = rng.gen_range(-4..=4);
        let pl = plane_through(
            &a.pt(&pi(0, 0, k)),
            &a.pt(&pi(1, 0, k)),
            &a.pt(&pi(0, 1, k)),
        )
        .expect("plane");
        add_case(
            &mut out,
            format!("swath-hyperboloid-level#{i}"),
            ls.clone(),
            pl,
            Some("Ellipse"),
        );
        let pl = plane_through(
            &a.pt(&pi(0, 0, k)),
            &a.pt(&pi(1, 0, k + 1)),
            &a.pt(&pi(0, 1, k)),
        )
        .expect("plane");
        add_case(
            &mut out,
            format!("swath-hyperboloid-oblique#{i}"),
            ls.clone(),
            pl,
            Some(if k == 0 { "ParallelLines" } else { "Parabola" }),
        );
        let x = *[-3i64, -2, 2, 3].get(rng.gen_range(0..4)).unwrap();
        let pl = plane_through(
            &a.pt(&pi(x, 0, 0)),
            &a.pt(&pi(x, 1, 0)),
            &a.pt(&pi(x, 0, 1)),
        )
        .expect("plane");
        add_case(
            &mut out,
            format!("swath-hyperboloid-vertical#{i}"),
            ls.clone(),
            pl,
            Some("Hyperbola"),
        );
        let pl = plane_through(
            &a.pt(&pi(1, 0, 0)),
            &a.pt(&pi(1, 1, 0)),
            &a.pt(&pi(1, 0, 1)),
        )
        .expect("plane");
        add_case(
            &mut out,
            format!("swath-hyperboloid-tangent#{i}"),
            ls,
            pl,
            Some("CrossingLines"),
        );
    }
    out
}

fn python_ok() -> Result<(), String> {
    match Command::new("python3")
        .args(["-c", "import sympy"])
        .output()
    {
        Err(e) => Err(format!(
            "python3 not runnable ({e}); install sympy: pip install sympy"
        )),
        Ok(o) if !o.status.success() => Err(format!(
            "python3 cannot import sympy ({}); install sympy: pip install sympy",
            String::from_utf8_lossy(&o.stderr).trim()
        )),
        Ok(_) => Ok(()),
    }
}

#[test]
fn sympy_oracle_agrees() {
    if let Err(m) = python_ok() {
        panic!("{m}");
    }
    let mut rng = ChaCha8Rng::seed_from_u64(0x5045_4e55_4d42_5241);
    let cases = stab_cases(&mut rng);
    assert!(cases.len() >= 300, "only {} stab cases", cases.len());
    let mut stab = Vec::new();
    for (name, ls) in &cases {
        let input = json!({"lines": ls.iter().map(seg_json).collect::<Vec<_>>()});
        let text = input.to_string();
        let ours = match run_stab::<Q>(&text) {
            Ok(mut v) => {
                if let Some(o) = v.as_object_mut() {
                    o.remove("stats");
                }
                v
            }
            Err(e) => json!({"error": e.to_string()}),
        };
        stab.push(json!({"name": name, "lines": input["lines"], "ours": ours}));
    }
    let sw = swath_cases(&mut rng);
    assert!(sw.len() >= 50);
    let all = json!({"stab": stab, "swath": sw});
    let path =
        std::env::temp_dir().join(format!("penumbra-sympy-oracle-{}.json", std::process::id()));
    std::fs::write(&path, serde_json::to_string(&all).unwrap()).expect("write cases");
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/oracle/stab_oracle.py");
    let out = Command::new("python3")
        .arg(script)
        .arg(&path)
        .output()
        .expect("run python3");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    println!("{stdout}");
    if !out.status.success() {
        panic!(
            "SymPy oracle disagrees (cases kept in {}):\n{stdout}\n{stderr}",
            path.display()
        );
    }
    if std::env::var_os("PENUMBRA_ORACLE_KEEP").is_some() {
        println!("cases kept in {}", path.display());
    } else {
        let _ = std::fs::remove_file(&path);
    }
}
