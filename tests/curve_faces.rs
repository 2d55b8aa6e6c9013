//! `CurveFaces` (faces, holes and point location of arrangements of segments and conic arcs,
//! decided in the curves' parameters) against independent results: the rational segment
//! arrangement `Arrangement` (a half-edge structure built from coordinates) on random
//! degenerate segment sets, hand-derived circle configurations (crossing, nested, tangent inside
//! and outside, a chord with an isolated point), on random circles the circles' own
//! inside/outside signs, which two points of one face share, and the faces before of an
//! insertion or removal (`CurveFaces::build_tracing`) against point location, on lattice
//! circles and segments and on generic conic arcs and segments.

use crate::curve_arrangement::{circle_halves, grid_segments};
use penumbra::arrangement::{Arrangement, CurveFaces, CurveLocation, Location, ParamCurve};
use penumbra::kernel::Point2;
use penumbra::num::{Poly, RationalBackend, Surd, Q};
use proptest::prelude::*;
use std::collections::HashMap;

type P = Point2<Q>;

fn q(n: i64, d: i64) -> Q {
    Q::from_ratio(n, d)
}

fn circles(cs: &[(i64, i64, i64)]) -> Vec<ParamCurve> {
    cs.iter()
        .flat_map(|&(x, y, r)| circle_halves(q(x, 1), q(y, 1), q(r, 1)))
        .collect()
}

fn face_at(f: &CurveFaces, x: Q, y: Q) -> usize {
    match f.locate(&[x.clone(), y.clone()]) {
        CurveLocation::Face(k) => k,
        other => panic!("({x}, {y}) is not inside a face: {other:?}"),
    }
}

/// Every face's sample point lies in that face, and its boundary polylines are closed rings
/// of finite points.
fn self_consistent(f: &CurveFaces) {
    for k in 0..f.num_faces() {
        let s = f.sample_point(k);
        assert_eq!(
            f.locate(&s),
            CurveLocation::Face(k),
            "sample point of face {k}"
        );
        let face = f.face(k);
        assert_eq!(face.outer.is_none(), k == 0, "only face 0 is unbounded");
        for c in face.outer.iter().chain(&face.holes) {
            let pl = f.polyline(*c, 1e-3);
            assert!(!pl.is_empty() && pl.iter().flatten().all(|v| v.is_finite()));
        }
    }
    rings_follow_their_cycles(f, &q(1, 100), 1e-6);
}

fn seg_dist(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    ((p[0] - a[0] - t * dx).powi(2) + (p[1] - a[1] - t * dy).powi(2)).sqrt()
}

fn ring_dist(p: [f64; 2], ring: &[[f64; 2]]) -> f64 {
    (0..ring.len())
        .map(|i| seg_dist(p, ring[i], ring[(i + 1) % ring.len()]))
        .fold(f64::INFINITY, f64::min)
}

/// Sampling oracle for `boundary_points`: each cycle, densely sampled by evaluating its curves
/// in doubles (`polyline` with a tiny tolerance), and the exact ring are within the ring's
/// bound of each other both ways (up to `slack` for the sampling), and the bound is at most
/// `tol`.
pub(crate) fn rings_follow_their_cycles(f: &CurveFaces, tol: &Q, slack: f64) {
    for c in 0..f.num_cycles() {
        let (ring, bound) = f.boundary_points(c, tol).expect("a ring");
        assert!(bound <= *tol, "cycle {c}: bound {bound} above {tol}");
        let b = bound.to_f64() + slack;
        let ring: Vec<[f64; 2]> = ring.iter().map(|p| p.clone().map(|x| x.to_f64())).collect();
        let dense = f.polyline(c, 1e-9);
        for p in &ring {
            assert!(
                ring_dist(*p, &dense) <= b,
                "cycle {c}: ring point {p:?} off the cycle"
            );
        }
        for p in &dense {
            assert!(
                ring_dist(*p, &ring) <= b,
                "cycle {c}: cycle point {p:?} off the ring"
            );
        }
    }
}

#[test]
fn two_crossing_circles_hand_derived() {
    // unit circles around (0, 0) and (1, 0): outside, two crescents and the lens
    let f = CurveFaces::build(&circles(&[(0, 0, 1), (1, 0, 1)]), &[]).unwrap();
    assert_eq!(f.num_faces(), 4);
    let ids = [
        face_at(&f, q(-1, 2), q(0, 1)),
        face_at(&f, q(1, 2), q(0, 1)),
        face_at(&f, q(3, 2), q(0, 1)),
        face_at(&f, q(3, 1), q(0, 1)),
    ];
    assert_eq!(ids[3], 0);
    let mut sorted = ids.to_vec();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), 4, "{ids:?}");
    // the lens is bounded by two arcs meeting at (1/2, ±√3/2): no holes anywhere
    assert!((0..4).all(|k| f.face(k).holes.len() == usize::from(k == 0)));
    self_consistent(&f);
}

#[test]
fn nested_circles_make_an_annulus_with_a_hole() {
    let f = CurveFaces::build(&circles(&[(0, 0, 1), (0, 0, 3)]), &[]).unwrap();
    assert_eq!(f.num_faces(), 3);
    let (disc, ring, out) = (
        face_at(&f, q(0, 1), q(0, 1)),
        face_at(&f, q(2, 1), q(0, 1)),
        face_at(&f, q(5, 1), q(0, 1)),
    );
    assert_eq!(out, 0);
    assert_ne!(disc, ring);
    assert!(f.face(ring).outer.is_some());
    assert_eq!(
        f.face(ring).holes.len(),
        1,
        "the annulus has the small circle as its hole"
    );
    assert_eq!(f.face(disc).holes.len(), 0);
    assert_eq!(f.face(0).holes.len(), 1);
    // the same point set located off-centre and on the axes
    assert_eq!(face_at(&f, q(0, 1), q(-2, 1)), ring);
    assert_eq!(face_at(&f, q(-7, 10), q(7, 10)), disc);
    assert_eq!(face_at(&f, q(0, 1), q(-4, 1)), 0);
    self_consistent(&f);
}

/// Three circles crossing pairwise without a common point: around (−1, 0) radius 1, (1, −2)
/// radius 2, (2, 2) radius 3. Six crossings, twelve arcs: 8 faces (Euler), the unbounded one,
/// six inside one or two circles (no point is inside all three: the pairwise lenses do not
/// meet) and one bounded gap outside all three — by hand, (−1/40, −1/4) lies at squared
/// distances 1621/1600 > 1, 6581/1600 > 4 and 14661/1600 > 9 from the centres, inside the
/// triangle of the centres, whose sides lie in the union of the discs (each no longer than
/// the sum of its two radii): a point there cannot reach infinity outside the discs.
#[test]
fn three_circles_leave_a_gap_between_them() {
    let cs = [(-1, 0, 1), (1, -2, 2), (2, 2, 3)];
    let f = CurveFaces::build(&circles(&cs), &[]).unwrap();
    assert_eq!(f.num_faces(), 8);
    let gap = face_at(&f, q(-1, 40), q(-1, 4));
    assert_ne!(gap, 0, "the gap is bounded");
    assert_eq!(face_at(&f, q(-10, 1), q(0, 1)), 0);
    let inside = |p: &[Q; 2]| -> Vec<bool> {
        cs.iter()
            .map(|&(x, y, r)| {
                let (dx, dy) = (p[0].clone() - q(x, 1), p[1].clone() - q(y, 1));
                dx.clone() * dx + dy.clone() * dy < q(r * r, 1)
            })
            .collect()
    };
    let mut kinds: Vec<Vec<bool>> = (1..8).map(|k| inside(&f.sample_point(k))).collect();
    kinds.sort();
    let expect: Vec<Vec<bool>> = vec![
        vec![false, false, false],
        vec![false, false, true],
        vec![false, true, false],
        vec![false, true, true],
        vec![true, false, false],
        vec![true, false, true],
        vec![true, true, false],
    ];
    assert_eq!(kinds, expect);
    self_consistent(&f);
}

#[test]
fn circles_tangent_inside_and_outside() {
    // inside: radius 1 around (1, 0) in radius 2 around (2, 0), touching at the origin; the
    // crescent between them has a cusp there
    let f = CurveFaces::build(&circles(&[(1, 0, 1), (2, 0, 2)]), &[]).unwrap();
    assert_eq!(f.num_faces(), 3);
    let (small, crescent) = (face_at(&f, q(1, 1), q(0, 1)), face_at(&f, q(3, 1), q(0, 1)));
    assert!(small != crescent && small != 0 && crescent != 0);
    // (1, 3/2): (1 − 2)² + 9/4 = 13/4 < 4 inside the large one, 9/4 > 1 outside the small one
    assert_eq!(face_at(&f, q(1, 1), q(3, 2)), crescent);
    assert_eq!(face_at(&f, q(-1, 10), q(0, 1)), 0);
    assert_eq!(face_at(&f, q(5, 1), q(0, 1)), 0);
    assert!(matches!(
        f.locate(&[q(0, 1), q(0, 1)]),
        CurveLocation::OnVertex(_)
    ));
    self_consistent(&f);
    // outside: unit circles around (±1, 0), touching at the origin
    let g = CurveFaces::build(&circles(&[(-1, 0, 1), (1, 0, 1)]), &[]).unwrap();
    assert_eq!(g.num_faces(), 3);
    let (l, r) = (
        face_at(&g, q(-1, 1), q(0, 1)),
        face_at(&g, q(1, 1), q(0, 1)),
    );
    assert!(l != r && l != 0 && r != 0);
    assert_eq!(face_at(&g, q(0, 1), q(1, 10)), 0);
    assert_eq!(face_at(&g, q(0, 1), q(-1, 10)), 0);
    self_consistent(&g);
}

/// The curve `(x(t), y(t))` (polynomials, lowest degree first) for `t` in `[lo, hi]`.
fn poly_curve(x: &[i64], y: &[i64], lo: Q, hi: Q) -> ParamCurve {
    let p = |c: &[i64]| Poly::new(c.iter().map(|&v| q(v, 1)).collect());
    ParamCurve::new(
        [p(x), p(y), Poly::constant(q(1, 1))],
        Surd::rational(lo),
        Surd::rational(hi),
    )
    .unwrap()
}

#[test]
fn curves_ending_tangent_make_cusps_on_both_sides() {
    // Found by the `curves` fuzz target: the parabola (−2 − 3t², −3 − 2t − t²), t in [0, 1/2],
    // leaves (−2, −3) with tangent (0, −2), straight down like the segment from (−2, −3) to
    // (−2, −9), and bends to x < −2 without meeting it again (x < −2 for t > 0). A tree: one
    // face, the unbounded one, whose boundary turns once clockwise (a hole), with a half-turn
    // clockwise at the cusp's outside (the face's angle there is 2π), not counterclockwise.
    let tree = vec![
        poly_curve(&[-2, 0, -3], &[-3, -2, -1], q(0, 1), q(1, 2)),
        ParamCurve::segment(&P::from_i64(-2, -3), &P::from_i64(-2, -9)).unwrap(),
    ];
    let f = CurveFaces::build(&tree, &[]).unwrap();
    assert_eq!(f.num_faces(), 1);
    assert_eq!(f.face(0).holes.len(), 1);
    assert_eq!(face_at(&f, q(-1, 1), q(-4, 1)), 0);
    assert_eq!(face_at(&f, q(-9, 4), q(-4, 1)), 0);
    self_consistent(&f);
    // The horn between y = x² and y = 0 for x in [0, 1], closed by x = 1: at the origin the
    // bounded face has angle 0 (a counterclockwise half-turn) and the unbounded face 2π.
    let horn = vec![
        poly_curve(&[0, 1], &[0, 0, 1], q(0, 1), q(1, 1)),
        ParamCurve::segment(&P::from_i64(0, 0), &P::from_i64(1, 0)).unwrap(),
        ParamCurve::segment(&P::from_i64(1, 0), &P::from_i64(1, 1)).unwrap(),
    ];
    let g = CurveFaces::build(&horn, &[]).unwrap();
    assert_eq!(g.num_faces(), 2);
    // 0 < 1/8 < (1/2)² = 1/4: inside the horn; 1/2 > 1/4 and −1/8 < 0: outside
    let inside = face_at(&g, q(1, 2), q(1, 8));
    assert_ne!(inside, 0);
    assert_eq!(face_at(&g, q(1, 2), q(1, 2)), 0);
    assert_eq!(face_at(&g, q(1, 2), q(-1, 8)), 0);
    assert_eq!(face_at(&g, q(1, 100), q(1, 20000)), inside);
    assert!(matches!(
        g.locate(&[q(0, 1), q(0, 1)]),
        CurveLocation::OnVertex(_)
    ));
    self_consistent(&g);
}

#[test]
fn a_chord_and_an_isolated_point() {
    // the unit circle, the chord from (-1, 0) to (1, 0) (ending on it) and a point above
    let mut cs = circles(&[(0, 0, 1)]);
    cs.push(ParamCurve::segment(&P::from_i64(-1, 0), &P::from_i64(1, 0)).unwrap());
    let iso = [P::new([q(0, 1), q(1, 2)]), P::new([q(5, 1), q(5, 1)])];
    let f = CurveFaces::build(&cs, &iso).unwrap();
    assert_eq!(f.num_faces(), 3);
    let (up, down) = (
        face_at(&f, q(0, 1), q(1, 4)),
        face_at(&f, q(0, 1), q(-1, 2)),
    );
    assert!(up != down && up != 0 && down != 0);
    assert_eq!(f.face(up).isolated.len(), 1);
    assert_eq!(f.face(0).isolated.len(), 1);
    assert!(f.face(down).isolated.is_empty());
    assert!(matches!(
        f.locate(&[q(0, 1), q(1, 2)]),
        CurveLocation::OnVertex(_)
    ));
    assert!(matches!(
        f.locate(&[q(1, 2), q(0, 1)]),
        CurveLocation::OnEdge(_)
    ));
    self_consistent(&f);
}

/// Query points off the half-grid of `grid_segments`, a few on it.
fn queries() -> Vec<P> {
    let mut out = Vec::new();
    for i in -1..=9 {
        for j in -1..=9 {
            out.push(P::new([q(3 * i + 1, 6), q(5 * j + 2, 10)]));
        }
    }
    for i in 0..=4 {
        out.push(P::new([q(i, 2), q(1, 3)]));
        out.push(P::new([q(i, 2), q(i, 2)]));
    }
    out
}

/// The faces before (`CurveFaces::build_tracing`) against point location: after inserting
/// `all` minus `old` into `previous` (the faces of `old`), the one face before holding each
/// face's sample point; after removing them again from `fresh` (the faces of `all`), the
/// faces before whose sample points lie in the face, at least one per face.
fn faces_before_agree_with_point_location(
    all: &[ParamCurve],
    old: &[ParamCurve],
    previous: &CurveFaces,
    fresh: &CurveFaces,
) -> Result<(), TestCaseError> {
    let (traced, links) = CurveFaces::build_tracing(all, &[], previous).unwrap();
    prop_assert_eq!(links.len(), traced.num_faces());
    for (f, l) in links.iter().enumerate() {
        let at = previous.locate(&traced.sample_point(f));
        prop_assert_eq!(
            l.clone(),
            match at {
                CurveLocation::Face(g) => vec![g],
                other => return Err(TestCaseError::fail(format!("sample point on {other:?}"))),
            },
            "face {} after the insertion",
            f
        );
    }
    let (removed, links) = CurveFaces::build_tracing(old, &[], fresh).unwrap();
    prop_assert_eq!(links.len(), removed.num_faces());
    for (f, l) in links.iter().enumerate() {
        prop_assert!(
            !l.is_empty(),
            "face {} after the removal has no face before",
            f
        );
        for &g in l {
            prop_assert_eq!(
                removed.locate(&fresh.sample_point(g)),
                CurveLocation::Face(f)
            );
        }
    }
    Ok(())
}

/// A rational in `[-9, 9]` with a small generic denominator.
fn generic_q() -> impl Strategy<Value = Q> {
    (-9i64..=9, 1i64..=7).prop_map(|(n, d)| q(n, d))
}

/// A generic conic arc `(x(t) : y(t) : 1 + w₁t + w₂t²)`, `x` and `y` quadratics and `w₁`, `w₂`
/// generic rationals (arcs of ellipses, parabolas and hyperbolas), over `[lo, hi]`,
/// `lo ≤ 0 < hi`, `hi` rational or in `Q(√2)`, `Q(√3)` (as the linear lights' arcs end);
/// folded maps (lines) and arcs through infinity are drawn again.
fn generic_conic() -> impl Strategy<Value = ParamCurve> {
    (
        [generic_q(), generic_q(), generic_q()],
        [generic_q(), generic_q(), generic_q()],
        (generic_q(), generic_q()),
        (-14i64..=0, 1i64..=7),
        (1i64..=14, 1i64..=7),
        prop::option::of(prop::sample::select(vec![2i64, 3])),
    )
        .prop_filter_map("a conic arc", |(x, y, (w1, w2), lo, hi, root)| {
            let w = Poly::new(vec![q(1, 1), w1, w2]);
            let hi = match root {
                None => Surd::rational(q(hi.0, hi.1)),
                Some(d) => Surd::new(q(hi.0, hi.1), q(1, 3), q(d, 1)),
            };
            let h = [Poly::new(x.to_vec()), Poly::new(y.to_vec()), w];
            ParamCurve::new(h, Surd::rational(q(lo.0, lo.1)), hi).ok()
        })
}

/// A segment between generic rational points.
fn generic_segment() -> impl Strategy<Value = ParamCurve> {
    [generic_q(), generic_q(), generic_q(), generic_q()]
        .prop_filter_map("distinct ends", |[ax, ay, bx, by]| {
            ParamCurve::segment(&P::new([ax, ay]), &P::new([bx, by])).ok()
        })
}

proptest! {
    // 60 cases each with GMP; 8 with the pure-Rust backend (slower exact arithmetic in the
    // test profile: the CI's time budget)
    #![proptest_config(ProptestConfig::with_cases(if cfg!(feature = "rug") { 60 } else { 8 }))]

    /// On segments, faces and point location agree with the half-edge arrangement built from
    /// coordinates: one bijection of faces carries every located point, every sample point,
    /// and the numbers of holes and isolated vertices.
    #[test]
    fn segment_faces_agree_with_the_half_edge_arrangement(
        segs in grid_segments(),
        pts in prop::collection::vec((0i64..=8, 0i64..=8), 0..3),
    ) {
        let pts: Vec<P> = pts.into_iter().map(|(x, y)| P::new([q(x, 4), q(y, 4)])).collect();
        let curves: Vec<ParamCurve> =
            segs.iter().map(|[a, b]| ParamCurve::segment(a, b).unwrap()).collect();
        let ours = CurveFaces::build(&curves, &pts).unwrap();
        let theirs = Arrangement::build(&segs, &pts);
        prop_assert_eq!(ours.num_faces(), theirs.num_faces());
        let mut fwd: HashMap<usize, usize> = HashMap::new();
        let mut back: HashMap<usize, usize> = HashMap::new();
        let mut pair = |a: usize, b: usize| -> bool {
            *fwd.entry(a).or_insert(b) == b && *back.entry(b).or_insert(a) == a
        };
        for p in queries() {
            match (ours.locate(p.coords()), theirs.locate(&p)) {
                (CurveLocation::Face(a), Location::Face(b)) => {
                    prop_assert!(pair(a, b), "face map broken at {:?}", p);
                }
                (CurveLocation::OnEdge(_), Location::Edge(_))
                | (CurveLocation::OnVertex(_), Location::Vertex(_)) => {}
                (a, b) => prop_assert!(false, "{:?}: ours {:?}, theirs {:?}", p, a, b),
            }
        }
        for f in 0..ours.num_faces() {
            let s = ours.sample_point(f);
            prop_assert_eq!(ours.locate(&s), CurveLocation::Face(f));
            match theirs.locate(&P::new(s.clone())) {
                Location::Face(g) => {
                    prop_assert!(pair(f, g), "sample point of face {} maps elsewhere", f);
                    prop_assert_eq!(ours.face(f).holes.len(), theirs.face_holes(g).len());
                    prop_assert_eq!(ours.face(f).isolated.len(), theirs.face_isolated(g).len());
                    prop_assert_eq!(ours.face(f).outer.is_some(), theirs.face_outer(g).is_some());
                }
                other => prop_assert!(false, "sample point {:?} of face {} is {:?}", s, f, other),
            }
        }
        prop_assert_eq!(fwd.len(), ours.num_faces(), "every face reached once");
    }

    /// Building again with what a previous arrangement of some of the curves found (any of
    /// them, in any order: shuffled pairs are computed again) gives the arrangement built from
    /// scratch: the same counts, the same faces in the same order with the same sample points
    /// (exact rationals), while fewer pairs are computed.
    #[test]
    fn reusing_a_previous_arrangement_changes_nothing(
        cs in prop::collection::vec((-2i64..=2, -2i64..=2, 1i64..=3), 1..4),
        segs in grid_segments(),
        keep in prop::collection::vec(any::<bool>(), 24),
        reverse in any::<bool>(),
    ) {
        let mut cs = cs;
        cs.sort();
        cs.dedup();
        let mut all = circles(&cs);
        all.extend(segs.iter().map(|[a, b]| ParamCurve::segment(a, b).unwrap()));
        let mut old: Vec<ParamCurve> = all
            .iter()
            .zip(keep.iter().cycle())
            .filter(|(_, &k)| k)
            .map(|(c, _)| c.clone())
            .collect();
        if reverse {
            old.reverse();
        }
        let fresh = CurveFaces::build(&all, &[]).unwrap();
        let previous = CurveFaces::build(&old, &[]).unwrap();
        let again = CurveFaces::build_reusing(&all, &[], Some(&previous)).unwrap();
        let (a, b) = (fresh.arrangement(), again.arrangement());
        prop_assert_eq!(
            (a.num_vertices(), a.num_edges(), a.num_faces()),
            (b.num_vertices(), b.num_edges(), b.num_faces())
        );
        prop_assert_eq!(fresh.num_faces(), again.num_faces());
        for f in 0..fresh.num_faces() {
            prop_assert_eq!(fresh.face(f), again.face(f));
            prop_assert_eq!(fresh.sample_point(f), again.sample_point(f));
        }
        for c in 0..fresh.num_cycles() {
            prop_assert_eq!(fresh.cycle(c), again.cycle(c));
        }
        prop_assert!(b.pairs_computed() <= a.pairs_computed());
        faces_before_agree_with_point_location(&all, &old, &previous, &fresh)?;
        if !reverse && old.len() >= 2 && old.len() == all.len() {
            prop_assert_eq!(b.pairs_computed(), 0, "nothing new to compute");
        }
    }

    /// Generic conic arcs and segments (no lattice, ends in `Q(√d)`): the faces before of an
    /// insertion and of a removal agree with point location, as on the lattice above.
    #[test]
    fn generic_conics_faces_before_agree_with_point_location(
        conics in prop::collection::vec(generic_conic(), 1..4),
        segs in prop::collection::vec(generic_segment(), 0..3),
        keep in prop::collection::vec(any::<bool>(), 6),
    ) {
        let all: Vec<ParamCurve> = conics.into_iter().chain(segs).collect();
        let old: Vec<ParamCurve> = all
            .iter()
            .zip(keep.iter().cycle())
            .filter(|(_, &k)| k)
            .map(|(c, _)| c.clone())
            .collect();
        let fresh = CurveFaces::build(&all, &[]).unwrap();
        let previous = CurveFaces::build(&old, &[]).unwrap();
        faces_before_agree_with_point_location(&all, &old, &previous, &fresh)?;
    }

    /// Random circles: two points in one face are on the same side of every circle (the
    /// circles' equations, evaluated directly), and every face's sample point lies in it.
    #[test]
    fn random_circles_faces_respect_the_circles(
        cs in prop::collection::vec((-2i64..=2, -2i64..=2, 1i64..=3), 1..4),
    ) {
        let mut cs = cs;
        cs.sort();
        cs.dedup();
        let f = CurveFaces::build(&circles(&cs), &[]).unwrap();
        prop_assert_eq!(f.num_faces(), f.arrangement().num_faces());
        let signs = |p: &[Q; 2]| -> Vec<bool> {
            cs.iter()
                .map(|&(x, y, r)| {
                    let (dx, dy) = (p[0].clone() - q(x, 1), p[1].clone() - q(y, 1));
                    dx.clone() * dx + dy.clone() * dy < q(r * r, 1)
                })
                .collect()
        };
        let mut by_face: HashMap<usize, Vec<bool>> = HashMap::new();
        for i in -12..=12 {
            for j in -12..=12 {
                let p = [q(2 * i + 1, 5), q(2 * j + 1, 7)];
                if let CurveLocation::Face(k) = f.locate(&p) {
                    let s = signs(&p);
                    let e = by_face.entry(k).or_insert_with(|| s.clone());
                    prop_assert_eq!(&*e, &s, "face {} holds points on both sides of a circle", k);
                }
            }
        }
        for k in 0..f.num_faces() {
            let s = f.sample_point(k);
            prop_assert_eq!(f.locate(&s), CurveLocation::Face(k));
            if let Some(e) = by_face.get(&k) {
                prop_assert_eq!(e, &signs(&s));
            }
            // the unbounded face lies outside every circle; a bounded face may too: three
            // circles crossing pairwise can leave a curvilinear triangle between them, e.g.
            // (−1, 0, 1), (1, −2, 2), (2, 2, 3) around (−0.025, −0.249), at distances 1.006,
            // 2.03 and 3.03 from the centres (exact signs above; drawn by a random seed)
            if k == 0 {
                prop_assert!(signs(&s).iter().all(|b| !b));
            }
        }
    }
}
