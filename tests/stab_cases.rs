//! Lines through four lines and swaths on hand-derived cases, and metamorphic invariance
//! (permutations, exact rotations from Pythagorean triples, integer translations, power-of-two
//! scaling) on random and lattice-degenerate inputs.

use penumbra::kernel::{
    canonical, line_through_point, meets_flat, section, stab_flats, swath, ConicKind, Flat, Line,
    Plane, Point3, SwathDegeneracy, ThroughPoint, Transversals,
};
use penumbra::num::{ExactRing, RationalBackend, Ring, Surd, Q};
use proptest::prelude::*;

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}
fn l(a: Point3<Q>, b: Point3<Q>) -> Line<Q> {
    Line::through(&a, &b).unwrap()
}
fn flats(ls: &[Line<Q>]) -> Vec<Flat<Q>> {
    ls.iter().cloned().map(Flat::Line).collect()
}
fn solve(ls: &[Line<Q>]) -> Transversals<Q> {
    stab_flats(&flats(ls)).unwrap()
}
fn finite(t: &Transversals<Q>) -> &Vec<Line<Surd<Q>>> {
    match t {
        Transversals::Finite(v) => v,
        other => panic!("expected finite, got {other:?}"),
    }
}

#[test]
fn regulus_of_the_paraboloid() {
    // x = c, z = c y lie on z = x y (one ruling); transversals are the other ruling
    let ls: Vec<_> = (0..4).map(|c| l(p(c, 0, 0), p(c, 1, c))).collect();
    assert_eq!(solve(&ls).family_name(), "regulus");
}

#[test]
fn three_of_a_regulus_and_one_of_the_other_ruling() {
    // y = c, z = c x is the other ruling of z = x y; it meets the first three only where...
    // it is itself the unique transversal (it coincides with itself)
    let mut ls: Vec<_> = (0..3).map(|c| l(p(c, 0, 0), p(c, 1, c))).collect();
    let m = l(p(0, 5, 0), p(1, 5, 5));
    ls.push(m.clone());
    let t = solve(&ls);
    let v = finite(&t);
    assert_eq!(v.len(), 1);
    assert!(v[0].same_line(&m.to_surd()));
}

#[test]
fn concurrent_lines_give_a_star_and_coplanar_a_plane() {
    let o = || p(0, 0, 0);
    let star = [
        l(o(), p(1, 0, 0)),
        l(o(), p(0, 1, 0)),
        l(o(), p(0, 0, 1)),
        l(o(), p(1, 2, 3)),
    ];
    assert_eq!(solve(&star).family_name(), "star");
    let plane = [
        l(p(0, 0, 0), p(1, 0, 0)),
        l(p(0, 1, 0), p(1, 3, 0)),
        l(p(5, 0, 0), p(0, 7, 0)),
        l(p(-2, 1, 0), p(3, 3, 0)),
    ];
    assert_eq!(solve(&plane).family_name(), "plane");
}

#[test]
fn two_crossing_pairs_give_two_lines() {
    // L1, L2 meet at the origin in z = 0; L3, L4 generic: one transversal through the origin,
    // one in the plane z = 0 (through L3 ∩ {z=0} = (1,1,0) and L4 ∩ {z=0} = (3,-1,0))
    let ls = [
        l(p(0, 0, 0), p(1, 0, 0)),
        l(p(0, 0, 0), p(0, 1, 0)),
        l(p(1, 1, 0), p(2, 3, 5)),
        l(p(3, -1, 0), p(1, 1, 7)),
    ];
    let t = solve(&ls);
    let v = finite(&t);
    assert_eq!(v.len(), 2);
    let in_plane = l(p(1, 1, 0), p(3, -1, 0)).to_surd();
    assert!(v.iter().any(|x| x.same_line(&in_plane)));
}

#[test]
fn parallel_candidate_is_rejected() {
    // L1 ∥ L2 (both along x, in z = 0); L3, L4 cross z = 0 at (0,5,0) and (7,3,0).
    // Projectively: the line through those crossing points, and the line parallel to x
    // meeting L3 and L4 — the latter meets L1, L2 only at infinity.
    let ls = [
        l(p(0, 0, 0), p(1, 0, 0)),
        l(p(0, 1, 0), p(1, 1, 0)),
        l(p(0, 5, 0), p(1, 2, 3)),
        l(p(7, 3, 0), p(2, 2, 9)),
    ];
    let t = solve(&ls);
    let v = finite(&t);
    assert_eq!(v.len(), 1);
    assert!(v[0].same_line(&l(p(0, 5, 0), p(7, 3, 0)).to_surd()));
}

#[test]
fn transversal_of_parallel_lines_through_points() {
    // four lines parallel to z through the corners of a square: no transversal at all (they
    // meet any common line only at infinity, and are not coplanar)
    let ls = [
        l(p(0, 0, 0), p(0, 0, 1)),
        l(p(1, 0, 0), p(1, 0, 1)),
        l(p(0, 1, 0), p(0, 1, 1)),
        l(p(1, 1, 0), p(1, 1, 1)),
    ];
    assert_eq!(finite(&solve(&ls)).len(), 0);
}

#[test]
fn line_through_point_outcomes() {
    let a = l(p(0, 0, 0), p(1, 0, 0));
    let b = l(p(0, 1, 1), p(0, 2, 1));
    assert!(matches!(
        line_through_point(&p(5, 5, 5), &a, &b),
        ThroughPoint::One(_)
    ));
    assert!(matches!(
        line_through_point(&p(3, 0, 0), &a, &b),
        ThroughPoint::Pencil { .. }
    ));
    let c = l(p(0, 0, 0), p(0, 1, 0)); // meets a at the origin
    assert!(matches!(
        line_through_point(&p(0, 0, 0), &a, &c),
        ThroughPoint::Star(_)
    ));
    assert!(matches!(
        line_through_point(&p(4, 7, 0), &a, &c),
        ThroughPoint::Pencil { .. }
    ));
    // a ∥ d; from p = (0, 0, 5) the only candidate is parallel to both: none
    let d = l(p(0, 3, 0), p(1, 3, 0));
    assert!(matches!(
        line_through_point(&p(0, 0, 5), &a, &d),
        ThroughPoint::None
    ));
}

fn hyperboloid_rulings() -> [Line<Q>; 3] {
    // x² + y² - z² = 1: lines (cos θ, sin θ, 0) + t (-sin θ, cos θ, 1) for (cos, sin) =
    // (1, 0), (0, 1), (3/5, 4/5)
    let q = |n, d| Q::from_ratio(n, d);
    let line = |c: Q, s: Q| {
        let a = Point3::new([c.clone(), s.clone(), Q::zero()]);
        let b = Point3::new([c.clone() - s.clone(), s + c, Q::one()]);
        Line::through(&a, &b).unwrap()
    };
    [
        line(q(1, 1), q(0, 1)),
        line(q(0, 1), q(1, 1)),
        line(q(3, 5), q(4, 5)),
    ]
}

#[test]
fn swath_sections_are_classified() {
    let [a, b, c] = hyperboloid_rulings();
    let quad = swath(&a, &b, &c).unwrap();
    let plane = |n: [i64; 3], n0: i64| Plane {
        n: n.map(Q::from_i64_exact),
        n0: Q::from_i64_exact(n0),
    };
    // z = 0: the circle x² + y² = 1
    assert_eq!(
        section(&quad, &plane([0, 0, 1], 0)).unwrap().kind,
        ConicKind::Ellipse
    );
    // x = 1 is tangent along two rulings: y = ±z (the directrix case)
    assert_eq!(
        section(&quad, &plane([1, 0, 0], -1)).unwrap().kind,
        ConicKind::CrossingLines
    );
    // x = 2: 4 + y² - z² = 1, a hyperbola
    assert_eq!(
        section(&quad, &plane([1, 0, 0], -2)).unwrap().kind,
        ConicKind::Hyperbola
    );
    // z = x + 1 is parallel to a generator of the asymptotic cone: a parabola
    assert_eq!(
        section(&quad, &plane([1, 0, -1], 1)).unwrap().kind,
        ConicKind::Parabola
    );
    // degenerate triples are typed outcomes
    let m = l(p(0, 0, 0), p(1, 1, 1));
    let n = l(p(0, 0, 0), p(1, -1, 2));
    assert_eq!(swath(&m, &n, &a), Err(SwathDegeneracy::Intersecting(0, 1)));
    let o = l(p(0, 0, 0), p(0, 1, 5));
    assert_eq!(swath(&m, &n, &o), Err(SwathDegeneracy::Concurrent));
}

// ---------------------------------------------------------------- metamorphic

/// An exact rigid motion with scaling: x -> s R x + t, R a rotation from a Pythagorean triple.
#[derive(Clone, Debug)]
struct Motion {
    axis: usize,
    triple: (i64, i64, i64),
    t: [i64; 3],
    scale_pow: i32,
}

impl Motion {
    fn lin(&self, v: &[Q; 3]) -> [Q; 3] {
        let (a, b, c) = self.triple;
        let (ca, sa) = (Q::from_ratio(a, c), Q::from_ratio(b, c));
        let (i, j) = match self.axis {
            0 => (1, 2),
            1 => (2, 0),
            _ => (0, 1),
        };
        let mut w = v.clone();
        w[i] = ca.clone() * v[i].clone() - sa.clone() * v[j].clone();
        w[j] = sa * v[i].clone() + ca * v[j].clone();
        let s = if self.scale_pow >= 0 {
            Q::from_i64_exact(1 << self.scale_pow)
        } else {
            Q::from_ratio(1, 1 << (-self.scale_pow))
        };
        w.map(|x| x * s.clone())
    }
    fn point(&self, p: &Point3<Q>) -> Point3<Q> {
        let w = self.lin(p.coords());
        Point3::new([0, 1, 2].map(|k| w[k].clone() + Q::from_i64_exact(self.t[k])))
    }
    fn line(&self, l: &Line<Q>) -> Line<Q> {
        // two points of the line
        let c = l.nearest_origin().unwrap();
        let a = Point3::new(c.clone());
        let b = Point3::new([0, 1, 2].map(|k| c[k].clone() + l.d[k].clone()));
        Line::through(&self.point(&a), &self.point(&b)).unwrap()
    }
    fn surd_line(&self, l: &Line<Surd<Q>>) -> Line<Surd<Q>> {
        let (pt, d) = canonical(l).unwrap();
        let lin_s = |v: &[Surd<Q>; 3]| -> [Surd<Q>; 3] {
            // apply the rational linear map to surd vectors componentwise by linearity:
            // M v = M a + √D M b
            fn part(x: &Surd<Q>) -> (Q, Q, Q) {
                let (a, b, d) = x.quadratic().expect("a transversal lies in one field");
                (a.clone(), b.clone(), d.clone())
            }
            let a = v.clone().map(|x| part(&x).0);
            let b = v.clone().map(|x| part(&x).1);
            let dsq = v
                .iter()
                .map(part)
                .find(|x| !x.1.is_zero())
                .map(|x| x.2)
                .unwrap_or_else(Q::zero);
            let (ma, mb) = (self.lin(&a), self.lin(&b));
            [0, 1, 2].map(|k| Surd::new(ma[k].clone(), mb[k].clone(), dsq.clone()))
        };
        let q = lin_s(&pt);
        let q = [0, 1, 2].map(|k| q[k].clone() + Surd::rational(Q::from_i64_exact(self.t[k])));
        let e = lin_s(&d);
        Line {
            m: penumbra::kernel::vec3::cross(&q, &e),
            d: e,
        }
    }
}

fn motion() -> impl Strategy<Value = Motion> {
    (
        0usize..3,
        prop::sample::select(vec![(3, 4, 5), (5, 12, 13), (8, 15, 17), (-4, 3, 5)]),
        prop::array::uniform3(-9i64..9),
        -3i32..4,
    )
        .prop_map(|(axis, triple, t, scale_pow)| Motion {
            axis,
            triple,
            t,
            scale_pow,
        })
}

fn lines_strategy() -> impl Strategy<Value = Vec<Line<Q>>> {
    // lattice points in -2..=2 (degenerate often) or -40..40 (generic)
    let small = prop::array::uniform4(prop::array::uniform2(prop::array::uniform3(-2i64..=2)));
    let large = prop::array::uniform4(prop::array::uniform2(prop::array::uniform3(-40i64..40)));
    prop_oneof![small, large].prop_filter_map("distinct points", |v| {
        v.iter()
            .map(|[a, b]| Line::through(&p(a[0], a[1], a[2]), &p(b[0], b[1], b[2])))
            .collect::<Option<Vec<_>>>()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn metamorphic_invariance(ls in lines_strategy(), m in motion(), perm in Just(()).prop_perturb(|_, mut r| { let mut v = vec![0usize,1,2,3]; for i in (1..4).rev() { let j = (r.next_u32() as usize) % (i + 1); v.swap(i, j);} v })) {
        let t0 = solve(&ls);
        // every finite transversal meets the four inputs exactly and is affine
        if let Transversals::Finite(v) = &t0 {
            prop_assert!(v.len() <= 2);
            for x in v { for f in flats(&ls) { prop_assert!(meets_flat(x, &f)); } prop_assert!(!x.is_at_infinity()); }
        }
        let moved: Vec<Line<Q>> = perm.iter().map(|&i| m.line(&ls[i])).collect();
        let t1 = solve(&moved);
        prop_assert_eq!(t0.kind(), t1.kind());
        prop_assert_eq!(t0.family_name(), t1.family_name());
        if let (Transversals::Finite(a), Transversals::Finite(b)) = (&t0, &t1) {
            prop_assert_eq!(a.len(), b.len());
            for x in a {
                let y = m.surd_line(x);
                prop_assert!(b.iter().any(|z| z.same_line(&y)), "moved transversal not found");
            }
        }
    }
}
