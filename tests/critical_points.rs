//! Critical points along a linear light, checked by visibility-map constancy: at rational
//! parameters strictly between two consecutive critical points the labelled maps seen from the
//! light point are identical; across every EV or EEE critical point they differ.

use crate::common;
use penumbra::kernel::Point3;
use penumbra::num::{cmp_surds, RationalBackend, Surd, Q};
use penumbra::scene::{Light, Scene};

use crate::common::sweep::groups;
use penumbra::visibility::{critical_points, rational_between, CriticalKind, VisibilityMap};
use std::cmp::Ordering;

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}
fn pq(x: (i64, i64), y: (i64, i64), z: (i64, i64)) -> Point3<Q> {
    Point3::new([
        Q::from_ratio(x.0, x.1),
        Q::from_ratio(y.0, y.1),
        Q::from_ratio(z.0, z.1),
    ])
}

type Sig = Vec<(
    Vec<usize>,
    penumbra::visibility::VertexKind,
    penumbra::visibility::VertexKind,
    Vec<usize>,
    Vec<usize>,
)>;

fn map_at(scene: &Scene, a: &Point3<Q>, b: &Point3<Q>, t: &Q) -> Sig {
    let eye = [0, 1, 2].map(|k| {
        a.coords()[k].clone() + t.clone() * (b.coords()[k].clone() - a.coords()[k].clone())
    });
    VisibilityMap::build(scene, &eye).unwrap().signature()
}

/// Returns (EV events, EEE events) checked.
fn check_constancy(scene: &Scene, a: &Point3<Q>, b: &Point3<Q>) -> (usize, usize) {
    let (cps, _stats) = critical_points(scene, a, b);
    common::sweep::check_sweep(scene, a, b, &cps);
    let zero = Surd::rational(Q::from_i64_exact(0));
    let one = Surd::rational(Q::from_i64_exact(1));
    let inner: Vec<_> = groups(&cps)
        .into_iter()
        .filter(|(t, _)| {
            cmp_surds(t, &zero) == Ordering::Greater && cmp_surds(t, &one) == Ordering::Less
        })
        .collect();
    let mut bounds = vec![zero];
    bounds.extend(inner.iter().map(|(t, _)| t.clone()));
    bounds.push(one);
    let mut sigs = Vec::new();
    for w in bounds.windows(2) {
        let m = rational_between(&w[0], &w[1]);
        let m1 = rational_between(&w[0], &Surd::rational(m.clone()));
        let m2 = rational_between(&Surd::rational(m.clone()), &w[1]);
        let s = map_at(scene, a, b, &m);
        assert_eq!(
            map_at(scene, a, b, &m1),
            s,
            "map changes inside ({:.6}, {:.6})",
            w[0].to_f64(),
            w[1].to_f64()
        );
        assert_eq!(
            map_at(scene, a, b, &m2),
            s,
            "map changes inside ({:.6}, {:.6})",
            w[0].to_f64(),
            w[1].to_f64()
        );
        sigs.push(s);
    }
    let (mut ev, mut eee) = (0, 0);
    for (i, (t, g)) in inner.iter().enumerate() {
        let visual = g
            .iter()
            .any(|c| !matches!(c.kind, CriticalKind::Face { .. }));
        ev += g
            .iter()
            .filter(|c| matches!(c.kind, CriticalKind::Ev { .. }))
            .count();
        eee += g
            .iter()
            .filter(|c| matches!(c.kind, CriticalKind::Eee { .. }))
            .count();
        if visual {
            assert_ne!(
                sigs[i],
                sigs[i + 1],
                "no change across the critical point at {:.6}: {:?}",
                t.to_f64(),
                g.iter().map(|c| &c.kind).collect::<Vec<_>>()
            );
        }
    }
    (ev, eee)
}

fn floor_and_boxes() -> Scene {
    Scene::builder()
        .add_lamina(vec![p(-6, -6, 0), p(6, -6, 0), p(6, 6, 0), p(-6, 6, 0)])
        .add_box(p(0, 0, 0), p(1, 1, 1))
        .add_box(p(2, -2, 0), p(3, -1, 2))
        .add_light(Light::Point(p(0, 0, 9)))
        .build()
        .unwrap()
}

#[test]
fn constancy_between_critical_points_generic_light() {
    let scene = floor_and_boxes();
    let (ev, eee) = check_constancy(
        &scene,
        &pq((-3, 1), (-2, 1), (4, 1)),
        &pq((4, 1), (3, 1), (5, 1)),
    );
    assert!(ev > 0, "some EV events (EEE: {eee})");
}

#[test]
fn constancy_light_crossing_face_planes() {
    // From beside the boxes at half their height to above them (missing both boxes, by hand):
    // the light crosses the planes z = 1 and z = 2 of the boxes' tops at t = 1/7 and 3/7.
    let scene = floor_and_boxes();
    let (ev, eee) = check_constancy(
        &scene,
        &pq((5, 1), (1, 1), (1, 2)),
        &pq((-2, 1), (3, 1), (4, 1)),
    );
    assert!(ev > 0 && eee > 0, "EV {ev}, EEE {eee}");
}

#[test]
fn constancy_light_along_a_scene_edge() {
    // The light is an edge of a lamina panel above the scene (the paper's usual case).
    let scene = Scene::builder()
        .add_lamina(vec![p(-6, -6, 0), p(6, -6, 0), p(6, 6, 0), p(-6, 6, 0)])
        .add_box(p(0, 0, 0), p(1, 1, 1))
        .add_box(p(2, -2, 0), p(3, -1, 2))
        .add_lamina(vec![p(-2, 3, 4), p(2, 3, 4), p(2, 4, 5), p(-2, 4, 5)])
        .add_light(Light::Point(p(0, 0, 9)))
        .build()
        .unwrap();
    let (ev, _) = check_constancy(&scene, &p(-2, 3, 4), &p(2, 3, 4));
    assert!(ev > 0);
}

#[test]
fn parameters_are_exact_and_sorted() {
    let scene = floor_and_boxes();
    let (cps, stats) = critical_points(
        &scene,
        &pq((-3, 1), (-2, 1), (4, 1)),
        &pq((4, 1), (3, 1), (5, 1)),
    );
    for w in cps.windows(2) {
        assert_ne!(cmp_surds(&w[0].t, &w[1].t), Ordering::Greater);
    }
    assert!(stats.stabbers > 0);
    // Face critical points of this light: it rises from z = 4 to 5 and crosses no horizontal
    // plane; it crosses the vertical planes x = 0, 1, 2, 3 and y = 0, 1, -1, -2 (by hand:
    // x = -3 + 7t, y = -2 + 5t), each carrying one or two box faces.
    let faces: Vec<f64> = cps
        .iter()
        .filter(|c| matches!(c.kind, CriticalKind::Face { .. }))
        .map(|c| c.t.to_f64())
        .collect();
    for t in [
        3.0 / 7.0,
        4.0 / 7.0,
        5.0 / 7.0,
        6.0 / 7.0,
        2.0 / 5.0,
        3.0 / 5.0,
        1.0 / 5.0,
        0.0,
    ] {
        assert!(
            faces.iter().any(|f| (f - t).abs() < 1e-15),
            "plane crossing at t = {t}"
        );
    }
}

mod props {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        // A fixed seed: the runs are reproducible. Random seeds are run by hand with more
        // cases (see `eee_event_behind_the_stabber_direction`, which one of them found).
        #![proptest_config(ProptestConfig {
            cases: 6,
            rng_seed: proptest::test_runner::RngSeed::Fixed(0x5eed_c21c),
            .. ProptestConfig::default()
        })]

        /// Lattice boxes and a lattice light segment (degenerate on purpose: the light often
        /// runs along box edges, ends at critical points or lies in face planes).
        #[test]
        fn constancy_on_lattice_scenes(
            boxes in prop::collection::vec((0i64..4, 0i64..4, 1i64..3), 1..3),
            a in (-2i64..6, -2i64..6, 1i64..5),
            b in (-2i64..6, -2i64..6, 1i64..5),
        ) {
            prop_assume!(a != b);
            let mut sb = Scene::builder();
            sb.add_lamina(vec![p(-5, -5, 0), p(9, -5, 0), p(9, 9, 0), p(-5, 9, 0)]);
            for &(x, y, h) in &boxes {
                sb.add_box(p(x, y, 0), p(x + 1, y + 1, h));
            }
            let (pa, pb) = (p(a.0, a.1, a.2), p(b.0, b.1, b.2));
            sb.add_light(Light::Linear([pa.clone(), pb.clone()]));
            // Invalid scenes (overlapping boxes, a light through a box) are refused by
            // validation with a typed error: nothing to check then.
            let Ok(scene) = sb.build() else { return Ok(()) };
            check_constancy(&scene, &pa, &pb);
        }

        /// The paper's usual case: the light lies along a scene edge — here the line of a
        /// top edge of the last box (one of its four, chosen by `side`), from `s0` to `s1`
        /// edge lengths along it (so it may cover the edge, stick out of it, or only touch
        /// its end). Constancy, and the sweep equal to the brute force.
        #[test]
        fn constancy_light_along_a_box_edge(
            boxes in prop::collection::vec((0i64..4, 0i64..4, 1i64..3), 1..3),
            side in 0usize..4,
            (s0, s1) in (-2i64..2, -1i64..3),
        ) {
            prop_assume!(s0 < s1);
            let mut sb = Scene::builder();
            sb.add_lamina(vec![p(-5, -5, 0), p(9, -5, 0), p(9, 9, 0), p(-5, 9, 0)]);
            for &(x, y, h) in &boxes {
                sb.add_box(p(x, y, 0), p(x + 1, y + 1, h));
            }
            let &(x, y, h) = boxes.last().expect("one box");
            // the top edge's start and direction (unit length: boxes are unit squares)
            let (o, d) = [((x, y), (1, 0)), ((x + 1, y), (0, 1)), ((x + 1, y + 1), (-1, 0)), ((x, y + 1), (0, -1))][side];
            let at = |s: i64| p(o.0 + s * d.0, o.1 + s * d.1, h);
            let (pa, pb) = (at(s0), at(s1));
            sb.add_light(Light::Linear([pa.clone(), pb.clone()]));
            let Ok(scene) = sb.build() else { return Ok(()) };
            check_constancy(&scene, &pa, &pb);
        }
    }
}

/// Found by the lattice proptest with a random seed: between t = 0.86 and 0.87 the map
/// changes — the projections of floor edge 1, box edge 4 and box edge 25 become concurrent at
/// t = √3/2, an EEE event whose four-line stabber returns two lines in Q(√8112) = Q(√3) — but
/// the enumerator dropped it: the stabber's direction pointed away from the three contacts
/// (every λ negative) and the event test wanted them ahead. A line has no preferred
/// orientation; contacts all on one side of the light point, either side, are aligned.
#[test]
fn eee_event_behind_the_stabber_direction() {
    let mut sb = Scene::builder();
    sb.add_lamina(vec![p(-5, -5, 0), p(9, -5, 0), p(9, 9, 0), p(-5, 9, 0)]);
    sb.add_box(p(3, 1, 0), p(4, 2, 2));
    sb.add_box(p(1, 2, 0), p(2, 3, 2));
    let (a, b) = (p(4, 3, 1), p(-2, 4, 3));
    sb.add_light(Light::Linear([a.clone(), b.clone()]));
    let scene = sb.build().unwrap();
    check_constancy(&scene, &a, &b);
    let (cps, _) = critical_points(&scene, &a, &b);
    // t = √3/2 exactly: t² = 3/4 with t > 0
    let three_quarters = Surd::rational(Q::from_ratio(3, 4));
    let at = cps
        .iter()
        .find(|c| matches!(c.kind, CriticalKind::Eee { edges: [1, 4, 25] }))
        .expect("the EEE event of edges 1, 4, 25");
    assert_eq!(
        cmp_surds(&(at.t.clone() * at.t.clone()), &three_quarters),
        Ordering::Equal
    );
}

/// The interval filter in the EEE candidates (a root whose line provably misses one of the
/// three edges is dropped before the exact test) changes nothing: the brute force's critical
/// points, parameters and generators, are the same in the filtered and the exact mode, on
/// lattice scenes (degenerate: lights along box edges, in face planes) and on generic rational
/// ones; and the filter does decide some of them there (`stab` decisions counted as filtered).
#[test]
fn eee_filter_changes_no_critical_point() {
    use penumbra::num::filter::{self, Arithmetic, Pred};
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let mut cases: Vec<(Scene, Point3<Q>, Point3<Q>)> = Vec::new();
    let lattice = |boxes: &[(i64, i64, i64)], a: Point3<Q>, b: Point3<Q>| {
        let mut sb = Scene::builder();
        sb.add_lamina(vec![p(-5, -5, 0), p(9, -5, 0), p(9, 9, 0), p(-5, 9, 0)]);
        for &(x, y, h) in boxes {
            sb.add_box(p(x, y, 0), p(x + 1, y + 1, h));
        }
        sb.add_light(Light::Linear([a.clone(), b.clone()]));
        (sb.build().expect("valid lattice scene"), a, b)
    };
    cases.push(lattice(&[(0, 0, 2), (2, 1, 1)], p(-2, 3, 5), p(6, -1, 4)));
    // along the top edge of the first box, and in the plane x = 0 of its face
    cases.push(lattice(&[(0, 0, 2), (2, 1, 1)], p(-1, 0, 2), p(3, 0, 2)));
    cases.push(lattice(
        &[(0, 0, 1), (1, 2, 2), (3, 0, 2)],
        p(0, -2, 4),
        p(0, 5, 3),
    ));
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[24; 32]),
    );
    let small_linear =
        |s: &Scene| common::scenes::has_lights(s, false, true) && s.edges.len() <= 60;
    for (_, s) in common::scenes::generic_draws(&mut runner, 3, 200, small_linear) {
        let Some(Light::Linear([a, b])) = s.lights.iter().find(|l| matches!(l, Light::Linear(_)))
        else {
            unreachable!("kept for its linear light")
        };
        let (a, b) = (a.clone(), b.clone());
        cases.push((s, a, b));
    }
    assert!(
        cases.len() >= 5,
        "lattice and generic scenes: {}",
        cases.len()
    );
    let key = |cps: &[penumbra::visibility::CriticalPoint]| -> Vec<(String, CriticalKind)> {
        cps.iter()
            .map(|c| (format!("{:?}", c.t), c.kind.clone()))
            .collect()
    };
    let mut decided = 0;
    for (k, (scene, a, b)) in cases.iter().enumerate() {
        filter::take();
        let (filtered, _) = critical_points(scene, a, b);
        decided += filter::take().filtered(Pred::Stab);
        let (exact, _) =
            filter::with_arithmetic(Arithmetic::Exact, || critical_points(scene, a, b));
        assert_eq!(key(&filtered), key(&exact), "scene {k}");
        assert!(filtered.iter().all(|c| exact
            .iter()
            .any(|e| cmp_surds(&e.t, &c.t) == Ordering::Equal)));
    }
    assert!(decided > 0, "the filter decided no EEE root");
}
