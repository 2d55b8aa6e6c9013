//! `CurveArrangement` (segments and conic arcs with exact ends, counted by parameters) against
//! independent results: the rational segment arrangement `Arrangement` (a half-edge structure
//! built from coordinates) on random degenerate segment sets, CGAL's segment construction data,
//! reparametrized inputs (metamorphic), and hand-derived circle and ellipse configurations.

use penumbra::arrangement::{Arrangement, CurveArrangement, ParamCurve};
use penumbra::kernel::Point2;
use penumbra::num::{Poly, RationalBackend, Surd, Q};
use proptest::prelude::*;
use std::collections::BTreeMap;

type P = Point2<Q>;

fn q(n: i64, d: i64) -> Q {
    Q::from_ratio(n, d)
}
fn pl(c: &[Q]) -> Poly<Q> {
    Poly::new(c.to_vec())
}
fn r(v: Q) -> Surd<Q> {
    Surd::rational(v)
}

/// `(V, E, F, max multiplicity, degree histogram)`.
type Counts = (usize, usize, usize, usize, BTreeMap<usize, usize>);

fn curve_counts(a: &CurveArrangement) -> Counts {
    let mut h = BTreeMap::new();
    for v in &a.vertices {
        *h.entry(v.degree).or_insert(0) += 1;
    }
    (
        a.num_vertices(),
        a.num_edges(),
        a.num_faces(),
        a.max_multiplicity(),
        h,
    )
}

fn segment_counts(a: &Arrangement) -> Counts {
    let mut h = BTreeMap::new();
    for v in 0..a.num_vertices() {
        *h.entry(a.degree(v)).or_insert(0) += 1;
    }
    let m = (0..a.num_edges())
        .map(|e| a.edge_curves(e).len())
        .max()
        .unwrap_or(0);
    (a.num_vertices(), a.num_edges(), a.num_faces(), m, h)
}

/// The circle `x² + y² = rad²` around `(cx, cy)` as its right and left halves:
/// `(cx·W ± rad(1 − t²), cy·W + 2 rad t, W = 1 + t²)`, `t ∈ [−1, 1]`.
pub(crate) fn circle_halves(cx: Q, cy: Q, rad: Q) -> [ParamCurve; 2] {
    [1i64, -1].map(|s| {
        let w = pl(&[q(1, 1), q(0, 1), q(1, 1)]);
        let x = w
            .scale(&cx)
            .add(&pl(&[rad.clone(), q(0, 1), -rad.clone()]).scale(&q(s, 1)));
        let y = w.scale(&cy).add(&pl(&[q(0, 1), q(2, 1) * rad.clone()]));
        ParamCurve::new([x, y, w], r(q(-1, 1)), r(q(1, 1))).unwrap()
    })
}

/// The ellipse `(x/a)² + (y/b)² = 1` as two halves.
pub(crate) fn ellipse_halves(a: Q, b: Q) -> [ParamCurve; 2] {
    [1i64, -1].map(|s| {
        let w = pl(&[q(1, 1), q(0, 1), q(1, 1)]);
        let x = pl(&[a.clone(), q(0, 1), -a.clone()]).scale(&q(s, 1));
        let y = pl(&[q(0, 1), q(2, 1) * b.clone()]);
        ParamCurve::new([x, y, w], r(q(-1, 1)), r(q(1, 1))).unwrap()
    })
}

fn seg(ax: i64, ay: i64, bx: i64, by: i64) -> ParamCurve {
    ParamCurve::segment(&P::from_i64(ax, ay), &P::from_i64(bx, by)).unwrap()
}

fn vef(curves: &[ParamCurve]) -> (usize, usize, usize, usize) {
    let a = CurveArrangement::build(curves, &[]);
    (
        a.num_vertices(),
        a.num_edges(),
        a.num_faces(),
        a.max_multiplicity(),
    )
}

#[test]
fn a_circle_of_two_halves() {
    // two arcs with the same ends on one conic, not the same arc: V 2, E 2, F 2
    let c = circle_halves(q(0, 1), q(0, 1), q(1, 1));
    assert_eq!(vef(&c), (2, 2, 2, 1));
}

#[test]
fn a_circle_cut_by_a_diameter_and_a_tangent() {
    let [a, b] = circle_halves(q(0, 1), q(0, 1), q(1, 1));
    // the diameter y = 0 from x = -2 to 2 meets it at (±1, 0): V 2 + 2 + 2, E 4 + 3, F 3
    let d = seg(-2, 0, 2, 0);
    assert_eq!(vef(&[a.clone(), b.clone(), d.clone()]), (6, 7, 3, 1));
    // the tangent y = 1 touches it at (0, 1), an end of both halves: two more ends and one
    // more edge of the tangent; no new face
    let t = seg(-2, 1, 2, 1);
    assert_eq!(vef(&[a, b, d, t]), (8, 9, 3, 1));
}

#[test]
fn a_circle_and_an_ellipse_meet_in_four_irrational_points() {
    // x² + y² = 1 and x²/4 + 4y² = 1 meet where y² = 1/5, x² = 4/5: (±2/√5, ±1/√5).
    // V = 2 + 2 ends + 4, each half split in three: E = 12, F = 12 − 8 + 2 = 6 (outside, the
    // two caps of each, and the common lens)
    let [a, b] = circle_halves(q(0, 1), q(0, 1), q(1, 1));
    let [c, d] = ellipse_halves(q(2, 1), q(1, 2));
    let arr = CurveArrangement::build(&[a, b, c, d], &[]);
    assert_eq!(
        (arr.num_vertices(), arr.num_edges(), arr.num_faces()),
        (8, 12, 6)
    );
    // the crossings, approximately: |x| = 2/√5, |y| = 1/√5
    let deg4: Vec<[f64; 2]> = (0..arr.num_vertices())
        .filter(|&v| arr.vertices[v].degree == 4)
        .map(|v| arr.vertex_f64(v))
        .collect();
    assert_eq!(deg4.len(), 4);
    for [x, y] in deg4 {
        assert!((x.abs() - 2.0 / 5f64.sqrt()).abs() < 1e-15, "{x}");
        assert!((y.abs() - 1.0 / 5f64.sqrt()).abs() < 1e-15, "{y}");
    }
}

#[test]
fn a_segment_with_an_irrational_end() {
    // (t, 0), t ∈ [0, √2] crosses the circle's right half at (1, 0): V = 2 + 2 ends + 1,
    // E = 2 + 1 arcs + 2 pieces of the segment, F = 5 − 5 + 2 (inside and outside)
    let [a, b] = circle_halves(q(0, 1), q(0, 1), q(1, 1));
    let s = ParamCurve::new(
        [pl(&[q(0, 1), q(1, 1)]), Poly::zero(), pl(&[q(1, 1)])],
        r(q(0, 1)),
        Surd::new(q(0, 1), q(1, 1), q(2, 1)),
    )
    .unwrap();
    assert_eq!(vef(&[a, b, s]), (5, 5, 2, 1));
    // the segment ending on the circle instead: its end is a vertex of degree 3
    let [a, b] = circle_halves(q(0, 1), q(0, 1), q(1, 1));
    let s = seg(0, 0, 1, 0);
    let arr = CurveArrangement::build(&[a, b, s], &[]);
    assert_eq!(
        (arr.num_vertices(), arr.num_edges(), arr.num_faces()),
        (4, 4, 2)
    );
    assert_eq!(arr.vertices.iter().filter(|v| v.degree == 3).count(), 1);
}

#[test]
fn overlapping_arcs_of_one_circle_in_different_parameters() {
    // the arc (1 − s², 2s, 1 + s²), s ∈ [0, 3], from (1, 0) over (0, 1) to (−4/5, 3/5) over
    // the two halves: the circle is split at four points into four arcs, two of them doubly
    // covered
    let expected = (4, 4, 2, 2);
    let halves = circle_halves(q(0, 1), q(0, 1), q(1, 1));
    let arc = |x: Poly<Q>, y: Poly<Q>, w: Poly<Q>, lo: Q, hi: Q| {
        let mut v = halves.to_vec();
        v.push(ParamCurve::new([x, y, w], r(lo), r(hi)).unwrap());
        v
    };
    let one = || q(1, 1);
    let zero = || q(0, 1);
    // s = t
    let c1 = arc(
        pl(&[one(), zero(), -one()]),
        pl(&[zero(), q(2, 1)]),
        pl(&[one(), zero(), one()]),
        zero(),
        q(3, 1),
    );
    assert_eq!(vef(&c1), expected);
    // s = 2t, t ∈ [0, 3/2]
    let c2 = arc(
        pl(&[one(), zero(), q(-4, 1)]),
        pl(&[zero(), q(4, 1)]),
        pl(&[one(), zero(), q(4, 1)]),
        zero(),
        q(3, 2),
    );
    assert_eq!(vef(&c2), expected);
    // s = −t, t ∈ [−3, 0] (reversed)
    let c3 = arc(
        pl(&[one(), zero(), -one()]),
        pl(&[zero(), q(-2, 1)]),
        pl(&[one(), zero(), one()]),
        q(-3, 1),
        zero(),
    );
    assert_eq!(vef(&c3), expected);
    // s = (t − 1)/(t + 1)... as a Möbius map: homogeneous (t − 1 : t + 1), t ∈ [1, 4] gives
    // s ∈ [0, 3/5]: from (1, 0) to a point before (0, 1): V 3 + 1, E 4, max mult 2
    let (a, b) = (pl(&[-one(), one()]), pl(&[one(), one()]));
    let c4 = arc(
        b.mul(&b).sub(&a.mul(&a)),
        a.mul(&b).scale(&q(2, 1)),
        b.mul(&b).add(&a.mul(&a)),
        one(),
        q(4, 1),
    );
    assert_eq!(vef(&c4), (4, 4, 2, 2));
}

/// Segments on a small grid (many overlaps, T-junctions, shared ends).
pub(crate) fn grid_segments() -> impl Strategy<Value = Vec<[P; 2]>> {
    let c = || (0i64..=4).prop_map(|k| q(k, 2));
    let p = move || (c(), c()).prop_map(|(x, y)| P::new([x, y]));
    prop::collection::vec(
        (p(), p()).prop_filter("distinct ends", |(a, b)| a != b),
        1..9,
    )
    .prop_map(|v| v.into_iter().map(|(a, b)| [a, b]).collect())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    #[test]
    fn segments_count_as_in_the_half_edge_arrangement(
        segs in grid_segments(),
        pts in prop::collection::vec((0i64..=4, 0i64..=4), 0..3),
    ) {
        let pts: Vec<P> = pts.into_iter().map(|(x, y)| P::new([q(x, 2), q(y, 2)])).collect();
        let curves: Vec<ParamCurve> =
            segs.iter().map(|[a, b]| ParamCurve::segment(a, b).unwrap()).collect();
        let ours = curve_counts(&CurveArrangement::build(&curves, &pts));
        let theirs = segment_counts(&Arrangement::build(&segs, &pts));
        prop_assert_eq!(ours, theirs);
    }

    #[test]
    fn reparametrized_segments_count_the_same(
        segs in grid_segments(),
        w0 in 1i64..=4,
        w1 in 1i64..=4,
    ) {
        // t ↦ ((1 − t) w0 a + t w1 b : (1 − t) w0 + t w1): the same segment, a Möbius map
        let curve = |a: &P, b: &P| {
            let (a, b) = (a.coords(), b.coords());
            let (w0, w1) = (q(w0, 1), q(w1, 1));
            let h = |x: Q, y: Q| pl(&[x.clone() * w0.clone(), y * w1.clone() - x * w0.clone()]);
            ParamCurve::new(
                [h(a[0].clone(), b[0].clone()), h(a[1].clone(), b[1].clone()), h(q(1, 1), q(1, 1))],
                r(q(0, 1)),
                r(q(1, 1)),
            )
            .unwrap()
        };
        let plain: Vec<ParamCurve> =
            segs.iter().map(|[a, b]| ParamCurve::segment(a, b).unwrap()).collect();
        let moved: Vec<ParamCurve> = segs.iter().map(|[a, b]| curve(a, b)).collect();
        prop_assert_eq!(
            curve_counts(&CurveArrangement::build(&plain, &[])),
            curve_counts(&CurveArrangement::build(&moved, &[]))
        );
    }
}

#[test]
fn cgal_segment_cases_count_as_cgal() {
    let Some(files) = crate::arrangement_cgal::cases("segments") else {
        println!("NOTICE: CGAL arrangement data absent; skipped");
        return;
    };
    for f in &files {
        let case = crate::arrangement_cgal::parse(&std::fs::read_to_string(f).unwrap(), false);
        // a segment of length zero is a point
        let mut points = case.isolated.clone();
        let mut curves = Vec::new();
        for c in &case.curves {
            match ParamCurve::segment(&c[0], &c[1]) {
                Ok(s) => curves.push(s),
                Err(_) => points.push(c[0].clone()),
            }
        }
        let a = CurveArrangement::build(&curves, &points);
        assert_eq!(
            (a.num_vertices(), a.num_edges(), a.num_faces()),
            (case.v, case.e, case.f),
            "{}",
            f.display()
        );
    }
}

/// The hand-made cases and the counted receivers of linear-light scenes (conic arcs, ends in
/// `Q(√D)`: the `regulus_light` family, the face demo) against the SymPy oracle.
#[test]
fn counted_arrangements_agree_with_sympy() {
    use crate::common::curve_oracle::sympy_counts;
    use penumbra::scene::Scene;
    use penumbra::shadow::{scene_shadows, Options};
    use proptest::strategy::ValueTree;
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let [a, b] = circle_halves(q(0, 1), q(0, 1), q(1, 1));
    let [c, d] = ellipse_halves(q(2, 1), q(1, 2));
    let hand = vec![a, b, c, d, seg(-2, -1, 3, 2)];
    assert_eq!(sympy_counts(&hand), vef(&hand));
    let mut scenes: Vec<Scene> = penumbra::io::demo::DEMOS
        .iter()
        .filter(|d| d.name == "linear-face")
        .map(|d| Scene::from_json_str(d.json, std::path::Path::new(".")).unwrap())
        .collect();
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]),
    );
    let family = penumbra::generators::regulus_light();
    for _ in 0..6 {
        scenes.push(family.new_tree(&mut runner).unwrap().current());
    }
    let mut checked = 0;
    for scene in &scenes {
        let s = scene_shadows(scene, &Options::default()).unwrap();
        for lr in crate::linear_arrangement::with_linear(&s) {
            if lr.arrangement.curve_faces().is_none() {
                continue;
            }
            let pieces = lr.pieces(scene, &s.edges, &s.linear).unwrap();
            let (curves, _, points) = penumbra::arrangement::Piece::split(&pieces);
            assert!(points.is_empty());
            let arrangement = &lr.arrangement;
            let ours = (
                arrangement.num_vertices(),
                arrangement.num_edges(),
                arrangement.num_faces(),
                arrangement.max_multiplicity(),
            );
            assert_eq!(sympy_counts(&curves), ours, "receiver {}", lr.polygon);
            checked += 1;
        }
    }
    assert!(checked >= 5, "only {checked} counted receivers");
}

/// `penumbra arrange` with arcs: the circle of two halves and its diameter (hand-derived
/// V 6, E 7, F 3), and a bad arc (exit code 2, a message).
#[test]
fn the_arrange_command_takes_arcs() {
    use crate::common::cli::{penumbra, tmp};
    let f = tmp("arcs", "circle.json");
    std::fs::write(
        &f,
        r#"{"segments": [[[-2, 0], [2, 0]]], "arcs": [
            {"x": [1, 0, -1], "y": [0, 2], "w": [1, 0, 1], "t": [-1, 1]},
            {"x": [-1, 0, 1], "y": [0, 2], "w": [1, 0, 1], "t": ["-1", "1"]}]}"#,
    )
    .unwrap();
    let (code, out, _) = penumbra(&["arrange", f.to_str().unwrap()]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        (
            v["ours"]["vertices"].as_u64(),
            v["ours"]["edges"].as_u64(),
            v["ours"]["faces"].as_u64()
        ),
        (Some(6), Some(7), Some(3))
    );
    std::fs::write(
        &f,
        r#"{"arcs": [{"x": [1], "y": [2], "w": [1], "t": [0, 1]}]}"#,
    )
    .unwrap();
    let (code, _, err) = penumbra(&["arrange", f.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("constant"), "{err}");
}
