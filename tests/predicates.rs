//! Oracle 1 (filtered vs always-exact): every filtered predicate gives the exact sign, on
//! random, near-degenerate (a few ulps off) and exactly degenerate inputs, with each backend.

use penumbra::kernel::{
    orient2d, orient2d_exact, orient3d, orient3d_adaptive, orient3d_doubles, orient3d_exact,
    orient3d_fixed, Line, Point2, Point3, PointSet3,
};
use penumbra::num::{filter, NumQ, RationalBackend, Sign};
use proptest::prelude::*;

fn nudge(x: f64, k: i8) -> f64 {
    let mut y = x;
    for _ in 0..k.unsigned_abs() {
        y = if k > 0 { y.next_up() } else { y.next_down() };
    }
    y
}

fn check3<R: RationalBackend>(p: [[f64; 3]; 4]) {
    let pts: Vec<Point3<R>> = p
        .iter()
        .map(|c| Point3::from_f64(c[0], c[1], c[2]).unwrap())
        .collect();
    let f = orient3d(&pts[0], &pts[1], &pts[2], &pts[3]);
    let e = orient3d_exact(&pts[0], &pts[1], &pts[2], &pts[3]);
    assert_eq!(f, e, "orient3d filtered != exact on {p:?}");
    assert_eq!(
        orient3d_doubles(&p[0], &p[1], &p[2], &p[3]),
        Ok(e),
        "orient3d_doubles on {p:?}"
    );
    if let Some(a) = orient3d_adaptive(p[0], p[1], p[2], p[3]) {
        assert_eq!(a, e, "adaptive stage != exact on {p:?}");
    }
    if let Some(a) = orient3d_fixed(p[0], p[1], p[2], p[3]) {
        assert_eq!(a, e, "fixed-point stage != exact on {p:?}");
    }
    // the static filter of a validated set (its bound from these four points alone)
    let set = PointSet3::new(pts.clone());
    assert_eq!(set.orient3d(0, 1, 2, 3), e, "PointSet3 on {p:?}");
    // permutation antisymmetry (metamorphic)
    assert_eq!(orient3d(&pts[1], &pts[0], &pts[2], &pts[3]), e.flip());
    // the side operator of the lines p0p1, p2p3 equals orient3d (docs of kernel::line)
    if let (Some(a), Some(b)) = (
        Line::through(&pts[0], &pts[1]),
        Line::through(&pts[2], &pts[3]),
    ) {
        assert_eq!(a.side_exact(&b), e);
    }
}

fn check2<R: RationalBackend>(p: [[f64; 2]; 3]) {
    let pts: Vec<Point2<R>> = p
        .iter()
        .map(|c| {
            Point2::new([
                R::from_f64_exact(c[0]).unwrap(),
                R::from_f64_exact(c[1]).unwrap(),
            ])
        })
        .collect();
    assert_eq!(
        orient2d(&pts[0], &pts[1], &pts[2]),
        orient2d_exact(&pts[0], &pts[1], &pts[2]),
        "{p:?}"
    );
}

fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1.0e3..1.0e3f64,
        -1.0..1.0f64,
        (-20i32..20).prop_map(f64::from),
        -1.0e-200..1.0e-200f64
    ]
}

/// Points exactly on a plane through `o` spanned by `u`, `v` with small integer weights (all
/// coordinates stay doubles: integer inputs).
fn coplanar() -> impl Strategy<Value = [[f64; 3]; 4]> {
    let iv = || prop::array::uniform3(-50i32..50);
    (
        iv(),
        iv(),
        iv(),
        prop::array::uniform4((-5i32..5, -5i32..5)),
    )
        .prop_map(|(o, u, v, w)| {
            let pt = |(a, b): (i32, i32)| [0, 1, 2].map(|i| f64::from(o[i] + a * u[i] + b * v[i]));
            [pt(w[0]), pt(w[1]), pt(w[2]), pt(w[3])]
        })
}

/// Coordinates at the edges of the fixed-point stage's 60-bit grid: the largest magnitudes it
/// accepts (`(2^53 - 1)·2^7 < 2^60` next to `1`, with both signs, so that differences, minors
/// and products reach their bounds), and values just past it.
fn extreme() -> impl Strategy<Value = f64> {
    let big = ((1u64 << 53) - 1) as f64 * 128.0;
    prop_oneof![
        Just(big),
        Just(-big),
        Just(2f64.powi(59)),
        Just(-(2f64.powi(59))),
        Just(1.0),
        Just(-1.0),
        Just(3.0),
        Just(0.0),
        Just(big - 128.0),
        Just(0.5), // with `big`: a 61-bit spread, left to the adaptive stage
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]
    #[test]
    fn orient3d_fixed_point_bounds(p in prop::array::uniform4(prop::array::uniform3(extreme()))) {
        check3::<penumbra::num::Q>(p);
        let xs: Vec<f64> = p.iter().flatten().copied().filter(|x| *x != 0.0).collect();
        let big = xs.iter().any(|x| x.abs() > 1e17);
        let half = xs.contains(&0.5);
        // the stage declines exactly when the spread exceeds 60 bits
        prop_assert_eq!(orient3d_fixed(p[0], p[1], p[2], p[3]).is_none(), big && half);
    }
    #[test]
    fn orient3d_random(p in prop::array::uniform4(prop::array::uniform3(coord()))) {
        check3::<penumbra::num::Q>(p);
        check3::<NumQ>(p);
    }
    #[test]
    fn orient3d_degenerate(p in coplanar()) {
        check3::<penumbra::num::Q>(p);
        check3::<NumQ>(p);
        let pts: Vec<Point3> = p.iter().map(|c| Point3::from_f64(c[0], c[1], c[2]).unwrap()).collect();
        prop_assert_eq!(orient3d(&pts[0], &pts[1], &pts[2], &pts[3]), Sign::Zero);
    }
    #[test]
    fn orient3d_near_degenerate(p in coplanar(), i in 0usize..4, j in 0usize..3, k in -4i8..=4, scale in 1u32..40) {
        // scale to non-integers (exact: a power of two), then move one coordinate a few ulps
        let s = 2f64.powi(-(scale as i32));
        let mut q = p.map(|c| c.map(|x| x * s + 0.5));
        q[i][j] = nudge(q[i][j], k);
        check3::<penumbra::num::Q>(q);
        check3::<NumQ>(q);
    }
    #[test]
    fn orient2d_all(p in prop::array::uniform3(prop::array::uniform2(coord())), t in -3i32..3, k in -3i8..=3) {
        check2::<penumbra::num::Q>(p);
        // collinear, then nudged
        let mut c = p;
        c[2] = [p[0][0] + f64::from(t) * (p[1][0] - p[0][0]), p[0][1] + f64::from(t) * (p[1][1] - p[0][1])];
        check2::<penumbra::num::Q>(c);
        c[2][1] = nudge(c[2][1], k);
        check2::<penumbra::num::Q>(c);
        check2::<NumQ>(c);
    }
}

/// Points with coordinates that are not doubles (1/3, 1/10) use the interval filter.
#[test]
fn non_dyadic_coordinates_are_exact() {
    type Q = penumbra::num::Q;
    let r = |n: i64, d: i64| Q::from_ratio(n, d);
    let p = |a: Q, b: Q, c: Q| Point3::new([a, b, c]);
    // four points of the plane x + y + z = 1 with thirds and tenths: exactly coplanar
    let pts = [
        p(r(1, 3), r(1, 3), r(1, 3)),
        p(r(1, 10), r(2, 10), r(7, 10)),
        p(r(1, 1), r(0, 1), r(0, 1)),
        p(r(-1, 3), r(2, 3), r(2, 3)),
    ];
    let _ = filter::take();
    assert_eq!(orient3d(&pts[0], &pts[1], &pts[2], &pts[3]), Sign::Zero);
    let s = filter::take();
    assert_eq!(
        s.exact(filter::Pred::Orient3d),
        1,
        "exact zero needs the exact path"
    );
    // move one point off the plane by 1/10^30: the filter cannot decide, exact says positive
    let off = p(
        r(-1, 3),
        r(2, 3),
        r(2, 3) + Q::from_ratio(1, 1) / Q::from_i64_exact(10).pow_q(30),
    );
    assert_eq!(
        orient3d(&pts[0], &pts[1], &pts[2], &off),
        orient3d_exact(&pts[0], &pts[1], &pts[2], &off)
    );
}

trait PowQ {
    fn pow_q(self, e: u32) -> Self;
}
impl<R: RationalBackend> PowQ for R {
    fn pow_q(self, e: u32) -> R {
        (0..e).fold(R::one(), |a, _| a * self.clone())
    }
}

/// A hand-computed value: det[(1,0,0),(0,1,0),(0,0,1)] = 1, and the mirror is -1.
#[test]
fn orient3d_hand_values() {
    let p = |x, y, z| Point3::<NumQ>::from_i64(x, y, z);
    assert_eq!(
        orient3d(&p(0, 0, 0), &p(1, 0, 0), &p(0, 1, 0), &p(0, 0, 1)),
        Sign::Positive
    );
    assert_eq!(
        orient3d(&p(0, 0, 0), &p(1, 0, 0), &p(0, 1, 0), &p(0, 0, -1)),
        Sign::Negative
    );
    // huge and tiny magnitudes outside the static filter's range still decide correctly
    let big = |x: f64, y: f64, z: f64| Point3::<NumQ>::from_f64(x, y, z).unwrap();
    let a = [
        big(0.0, 0.0, 0.0),
        big(1e150, 0.0, 0.0),
        big(0.0, 1e150, 0.0),
        big(0.0, 0.0, 1e-300),
    ];
    assert_eq!(orient3d(&a[0], &a[1], &a[2], &a[3]), Sign::Positive);
}

/// Four points with one coordinate in common: their difference vectors have a zero column, so
/// the determinant is exactly zero (hand-derived). The semi-static filter abstains there (its bound is zero), and the
/// filtered paths answer Zero from the zero column without exact arithmetic; a shared
/// infinite coordinate is still an error, not a Zero.
#[test]
fn zero_column_is_zero_without_exact_arithmetic() {
    type Q = penumbra::num::Q;
    let p = [
        [0.5, 1.0, 3.0],
        [0.25, 1.0, -2.0],
        [7.0, 1.0, 0.125],
        [-3.0, 1.0, 9.0],
    ];
    let pts: Vec<Point3<Q>> = p
        .iter()
        .map(|c| Point3::from_f64(c[0], c[1], c[2]).unwrap())
        .collect();
    let _ = filter::take();
    assert_eq!(orient3d(&pts[0], &pts[1], &pts[2], &pts[3]), Sign::Zero);
    assert_eq!(orient3d_doubles(&p[0], &p[1], &p[2], &p[3]), Ok(Sign::Zero));
    let s = filter::take();
    assert_eq!(s.exact(filter::Pred::Orient3d), 0);
    assert_eq!(s.filtered(filter::Pred::Orient3d), 2);
    let inf = [
        [f64::INFINITY, 0.0, 1.0],
        [f64::INFINITY, 1.0, 0.0],
        [f64::INFINITY, 2.0, 5.0],
        [f64::INFINITY, 3.0, 1.0],
    ];
    assert!(orient3d_doubles(&inf[0], &inf[1], &inf[2], &inf[3]).is_err());
}

/// `lit_left_in` against its definition: the plane's sign at the chart point left of the
/// segment, lifted to the receiver's plane, in plain exact rationals; generic rational planes,
/// both arithmetic modes.
fn lit_left_case(n: [i64; 3], o: (i64, i64), l: [i64; 3], ol: (i64, i64), t: (i64, i64)) {
    use penumbra::num::filter::{with_arithmetic, Arithmetic};
    use penumbra::num::Q;
    use penumbra::shadow::lit_left_in;
    let qi = Q::from_i64_exact;
    let (n, l) = (n.map(qi), l.map(qi));
    let (o, ol, t) = (
        Q::from_ratio(o.0, o.1),
        Q::from_ratio(ol.0, ol.1),
        Q::from_ratio(t.0, t.1),
    );
    let cross = |a: &[Q; 3], b: &[Q; 3]| {
        [0, 1, 2].map(|i| {
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            a[j].clone() * b[k].clone() - a[k].clone() * b[j].clone()
        })
    };
    let dot = |a: &[Q; 3], b: &[Q; 3]| (0..3).fold(qi(0), |s, i| s + a[i].clone() * b[i].clone());
    let d = cross(&l, &n);
    if dot(&d, &d) == qi(0) {
        return; // parallel planes: no segment
    }
    // the point of both planes on the plane d · x = 0 (Cramer: the rows l, n, d)
    let det = dot(&d, &d);
    let (ln, nd) = (cross(&n, &d), cross(&d, &l));
    let a: [Q; 3] =
        [0, 1, 2].map(|i| (ol.clone() * ln[i].clone() + o.clone() * nd[i].clone()) / det.clone());
    let b: [Q; 3] = [0, 1, 2].map(|i| a[i].clone() + t.clone() * d[i].clone());
    assert_eq!(dot(&l, &a), ol);
    assert_eq!(dot(&n, &b), o);
    let k = (0..3).max_by_key(|&i| n[i].clone().abs()).unwrap();
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let (ci, cj) = (
        a[i].clone() - (b[j].clone() - a[j].clone()),
        a[j].clone() + (b[i].clone() - a[i].clone()),
    );
    let mut x = [qi(0), qi(0), qi(0)];
    x[k] = (o.clone() - n[i].clone() * ci.clone() - n[j].clone() * cj.clone()) / n[k].clone();
    x[i] = ci;
    x[j] = cj;
    let v = dot(&l, &x) - ol;
    let want = if v > qi(0) {
        Sign::Positive
    } else if v < qi(0) {
        Sign::Negative
    } else {
        Sign::Zero
    };
    let (pa, pb) = (Point3::new(a), Point3::new(b));
    for mode in [Arithmetic::Filtered, Arithmetic::Exact] {
        let got = with_arithmetic(mode, || lit_left_in(&l, &n, k, &pa, &pb));
        assert_eq!(got, want, "{mode:?}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    #[test]
    fn lit_left_is_the_plane_sign_left_of_the_segment(
        n in prop::array::uniform3(-9i64..10),
        o in (-50i64..50, 1i64..40),
        l in prop::array::uniform3(-9i64..10),
        ol in (-50i64..50, 1i64..40),
        t in (-30i64..30, 1i64..17),
    ) {
        prop_assume!(n.iter().any(|&c| c != 0) && t.0 != 0);
        lit_left_case(n, o, l, ol, t);
    }
}

#[test]
fn lit_left_on_a_receiver_seen_edge_on_by_huge_and_tiny_planes() {
    // nearly parallel planes: the gradient along the receiver is tiny against the normals
    lit_left_case(
        [1, 0, 1 << 20],
        (3, 7),
        [1, 1, (1 << 20) + 1],
        (5, 3),
        (1, 1 << 30),
    );
    lit_left_case([0, 0, 1], (0, 1), [1, 0, 0], (1, 1), (-1, 3));
}

/// A floor, a box, a slab a hair (`2^-60`) above it, and a generic rational tetrahedron: rays
/// from `eye` meet polygons at depths no double tells apart (the box's top and the slab's
/// bottom, `2^-60` apart, and its top), at generic depths, and polygons they miss.
fn depth_scene() -> penumbra::scene::Scene {
    use penumbra::num::Q;
    let q = |n: i64, d: i64| Q::from_i64_exact(n) / Q::from_i64_exact(d);
    let hair = Q::from_i64_exact(1) / Q::from_i64_exact(1 << 60);
    let pt = |x: Q, y: Q, z: Q| Point3::new([x, y, z]);
    let i = |v: i64| Q::from_i64_exact(v);
    let mut sb = penumbra::scene::Scene::builder();
    sb.add_lamina(vec![
        pt(i(-9), i(-9), i(0)),
        pt(i(9), i(-9), i(0)),
        pt(i(9), i(9), i(0)),
        pt(i(-9), i(9), i(0)),
    ]);
    sb.add_box(pt(i(0), i(0), i(0)), pt(i(2), i(2), i(1)));
    sb.add_box(
        pt(i(0), i(0), i(1) + hair.clone()),
        pt(i(2), i(2), i(1) + hair.clone() + hair),
    );
    let (tet, faces) = penumbra::generators::tetrahedron(&[
        pt(q(31, 7), q(-5, 3), q(1, 9)),
        pt(q(61, 11), q(-4, 7), q(2, 13)),
        pt(q(9, 2), q(-1, 5), q(3, 17)),
        pt(q(14, 3), q(-6, 5), q(17, 6)),
    ])
    .expect("not flat");
    sb.add_polyhedron(tet, faces);
    sb.build().expect("a valid scene")
}

fn check_depths(eye: [penumbra::num::Q; 3], targets: &[[penumbra::num::Q; 3]]) -> u64 {
    use penumbra::kernel::{point_in_polygon_3d, Containment};
    use penumbra::num::filter::Arithmetic;
    use penumbra::num::Interval;
    use penumbra::visibility::View;
    let scene = depth_scene();
    let view = View::new(&scene, &eye);
    let (mut decided, mut fell_back) = (0, 0);
    for x in targets {
        let d: [penumbra::num::Q; 3] = [0, 1, 2].map(|k| x[k].clone() - eye[k].clone());
        if d.iter().all(penumbra::num::ExactRing::is_zero) {
            continue;
        }
        let exact = filter::with_arithmetic(Arithmetic::Exact, || view.nearest(&view.front, &d));
        filter::take();
        let filtered = view.nearest(&view.front, &d);
        let st = filter::take();
        decided += st.filtered(filter::Pred::Depth);
        fell_back += st.exact(filter::Pred::Depth);
        assert_eq!(filtered, exact, "nearest along {d:?} from {eye:?}");
        // a polygon the box filter rules out is missed or not covering, exactly
        let di = d.each_ref().map(Interval::enclosing);
        for &p in &view.front {
            if !view.may_hit(p, &di) {
                if let Some(x) = view.hit(p, &d) {
                    let pts: Vec<_> = scene.polygon_points(p).collect();
                    let inside = point_in_polygon_3d(&x, &pts, &scene.polygons[p].normal);
                    assert_eq!(inside, Containment::Outside, "polygon {p} along {d:?}");
                }
            }
        }
    }
    assert!(decided > 0, "the filter decided nothing");
    fell_back
}

#[test]
fn nearest_polygons_filtered_are_the_exact_ones() {
    use penumbra::num::Q;
    let q = |n: i64, d: i64| Q::from_i64_exact(n) / Q::from_i64_exact(d);
    let eyes = [
        [q(1, 1), q(1, 1), q(7, 1)],
        [q(-13, 3), q(29, 7), q(41, 5)],
        [q(11, 2), q(-7, 3), q(9, 4)],
    ];
    // floor points on a grid with generic offsets, the box's and slab's corners and edges
    // (directions through edges and corners of the near-coincident tops), the tetrahedron's
    // corners
    let mut targets = Vec::new();
    for a in -6..=6 {
        for b in -6..=6 {
            targets.push([q(a * 7 + 1, 5), q(b * 5 - 2, 3), q(0, 1)]);
        }
    }
    for a in 0..=4 {
        for b in 0..=4 {
            targets.push([q(a, 2), q(b, 2), q(1, 1)]);
        }
    }
    targets.push([q(31, 7), q(-5, 3), q(1, 9)]);
    targets.push([q(14, 3), q(-6, 5), q(17, 6)]);
    let fell_back: u64 = eyes.into_iter().map(|e| check_depths(e, &targets)).sum();
    assert!(fell_back > 0, "no ray needed exact depths");
}

/// `View::new`'s front- and back-facing candidates with the plane sides decided in intervals
/// (`facing`) equal those of the exact arithmetic mode, from a generic eye, a box corner (the
/// eye on a closed solid: its back faces become candidates), the floor's plane, and a point
/// in the plane of the slab `2^-60` above the box (that plane and the box's top are closer to
/// the eye's height than doubles tell: the filter must fall back).
#[test]
fn facing_decided_in_intervals_is_the_exact_classification() {
    use penumbra::num::filter::Arithmetic;
    use penumbra::num::Q;
    use penumbra::visibility::{View, VisibilityMap};
    let q = |n: i64, d: i64| Q::from_i64_exact(n) / Q::from_i64_exact(d);
    let hair = Q::from_i64_exact(1) / Q::from_i64_exact(1 << 60);
    let scene = depth_scene();
    let eyes = [
        [q(-13, 3), q(29, 7), q(41, 5)],
        [q(2, 1), q(2, 1), q(1, 1)],
        [q(17, 3), q(-11, 2), q(0, 1)],
        [q(5, 1), q(-3, 1), q(1, 1) + hair],
    ];
    let (mut decided, mut fell_back) = (0, 0);
    for eye in &eyes {
        let exact = filter::with_arithmetic(Arithmetic::Exact, || View::new(&scene, eye));
        filter::take();
        let view = View::new(&scene, eye);
        let st = filter::take();
        decided += st.filtered(filter::Pred::Facing);
        fell_back += st.exact(filter::Pred::Facing);
        assert_eq!(view.front, exact.front, "front from {eye:?}");
        assert_eq!(view.back, exact.back, "back from {eye:?}");
        assert_eq!(view.edges, exact.edges, "edges from {eye:?}");
    }
    // the box corner sees the box's back faces
    let corner = View::new(&scene, &eyes[1]);
    assert!(!corner.back.is_empty());
    assert!(decided > 0, "the filter decided nothing");
    assert!(fell_back > 0, "no plane needed the exact side");
    // the map keeps its view's front-facing polygons (the corner's back faces are not)
    for eye in &eyes {
        let (view, map) = (View::new(&scene, eye), VisibilityMap::build(&scene, eye));
        for p in 0..scene.polygons.len() {
            assert_eq!(
                map.as_ref().map(|m| m.is_front(p)),
                Ok(view.is_front(p)),
                "{p} from {eye:?}"
            );
        }
    }
}

/// `cmp_points` (counted as `compare`) is the exact lexicographic order on generic rational
/// points, on lattice points (exact doubles, equal coordinates), on pairs closer than doubles
/// tell (`2^-70` apart) and on equal values in different forms; the independent oracle is the
/// order of the exact coordinates' pairs. The exact mode decides the same without the filter.
#[test]
fn compare_points_is_the_exact_lexicographic_order() {
    use penumbra::arrangement::cmp_points;
    use penumbra::kernel::Point2;
    use penumbra::num::filter::Arithmetic;
    use penumbra::num::Q;
    let q = |n: i64, d: i64| Q::from_i64_exact(n) / Q::from_i64_exact(d);
    let hair = q(1, 1 << 35) * q(1, 1 << 35);
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = |m: i64| {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 33) as i64 % m) - m / 2
    };
    let mut pts: Vec<[Q; 2]> = Vec::new();
    for _ in 0..40 {
        pts.push([q(next(9), 1), q(next(9), 1)]); // lattice
        pts.push([
            q(next(1000), 1 + next(97).abs()),
            q(next(1000), 1 + next(89).abs()),
        ]);
    }
    for k in 0..10 {
        let (x, y) = (q(k, 3), q(2 * k + 1, 7));
        pts.push([x.clone() + hair.clone(), y.clone()]);
        pts.push([x.clone(), y.clone() - hair.clone()]);
        pts.push([x.clone(), y.clone()]);
        pts.push([q(2 * k, 6), q(4 * k + 2, 14)]); // the same point
    }
    let points: Vec<Point2<Q>> = pts.iter().map(|c| Point2::new(c.clone())).collect();
    filter::take();
    let mut want = Vec::new();
    let mut got = Vec::new();
    for (i, a) in points.iter().enumerate() {
        for (j, b) in points.iter().enumerate() {
            want.push(pts[i].cmp(&pts[j]));
            got.push(cmp_points(a, b));
        }
    }
    let st = filter::take();
    assert_eq!(got, want);
    let n = (points.len() * points.len()) as u64;
    assert_eq!(
        st.filtered(filter::Pred::Compare) + st.exact(filter::Pred::Compare),
        n
    );
    assert!(
        st.filtered(filter::Pred::Compare) > n / 2,
        "the doubles decided little"
    );
    assert!(
        st.exact(filter::Pred::Compare) > 0,
        "the hair-close pairs need exact"
    );
    let exact: Vec<_> = filter::with_arithmetic(Arithmetic::Exact, || {
        let mut v = Vec::new();
        for a in &points {
            for b in &points {
                v.push(cmp_points(a, b));
            }
        }
        v
    });
    let st = filter::take();
    assert_eq!(exact, want);
    assert_eq!(st.filtered(filter::Pred::Compare), 0);
}
