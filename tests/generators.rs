//! Every degenerate scene family of `penumbra::generators` through the point-light pipeline,
//! checked against exact ray casting (receiver faces and visibility-map faces); the regulus
//! family through the stabber.
#![cfg(feature = "proptest")]

use crate::common;

use crate::common::raycast::{check_faces_by_ray_casting, check_map_faces};
use penumbra::generators::{
    decimal_boxes, degenerate_lights, generic_scene, grid_boxes, linear_lights, mirrored_boxes,
    regulus_light, regulus_segments, stacked_boxes, touching_laminae,
};
use penumbra::kernel::{meets_segment, stab_flats, stab_segments, Flat, Line};
use penumbra::kernel::{SegmentTransversals, Transversals};
use penumbra::scene::Light;
use penumbra::scene::Scene;
use penumbra::shadow::linear_light_shadows;
use penumbra::shadow::{point_light_shadows, Options};
use penumbra::visibility::critical_points;
use proptest::prelude::*;

fn check(scene: &Scene) {
    let s = point_light_shadows(
        scene,
        &Options {
            threads: Some(1),
            ..Default::default()
        },
    )
    .expect("pipeline");
    for ra in &s.receivers {
        let arr = ra.arrangement.segments().expect("point lights: segments");
        arr.map().validate().expect("receiver map valid");
    }
    assert!(check_faces_by_ray_casting(scene, &s) > 0);
    check_map_faces(scene, &s);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn grid_boxes_match_ray_casting(scene in grid_boxes()) {
        check(&scene);
    }

    #[test]
    fn stacked_boxes_match_ray_casting(scene in stacked_boxes()) {
        check(&scene);
    }

    #[test]
    fn touching_laminae_match_ray_casting(scene in touching_laminae()) {
        check(&scene);
    }

    #[test]
    fn degenerate_lights_match_ray_casting(scene in degenerate_lights()) {
        check(&scene);
    }

    #[test]
    fn generic_scenes_match_ray_casting(scene in generic_scene()) {
        check(&scene);
    }

    #[test]
    fn decimal_boxes_match_ray_casting(scene in decimal_boxes()) {
        check(&scene);
    }

    #[test]
    fn regulus_has_a_family_of_transversals(segs in regulus_segments()) {
        let flats: Vec<Flat<_>> = segs
            .iter()
            .map(|s| Flat::Line(Line::through(&s.p, &s.q).unwrap()))
            .collect();
        let t = stab_flats(&flats).expect("stab four lines");
        prop_assert!(matches!(t, Transversals::Infinite(_)), "four lines of one regulus");
        // The other ruling y = b, z = b x stabs the segments iff b is in every [t0, t1].
        let lo = segs.iter().map(|s| s.p.coord(1).clone()).max().unwrap();
        let hi = segs.iter().map(|s| s.q.coord(1).clone()).min().unwrap();
        let st = stab_segments(&segs).expect("stab four segments");
        match &st {
            SegmentTransversals::Finite(ls) => {
                prop_assert!(lo >= hi, "a range of transversals but finitely many found");
                prop_assert_eq!(ls.is_empty(), lo > hi);
                for l in ls {
                    for s in &segs {
                        prop_assert!(meets_segment(l, s));
                    }
                }
            }
            SegmentTransversals::Infinite(c) => {
                prop_assert!(lo < hi, "infinitely many transversals of disjoint ranges");
                prop_assert!(!c.is_empty());
            }
        }
    }
}

proptest! {
    // A fixed seed: with random seeds this family finds the known gap below
    // (`known_gap_light_ending_at_a_vertex_of_touching_boxes`), so CI would fail at random.
    #![proptest_config(ProptestConfig {
        cases: 16,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x0001_1ea7),
        ..ProptestConfig::default()
    })]

    /// Linear lights along, above and across box edges: the sweep finds exactly the brute
    /// force's critical points, and the linear-light pipeline completes.
    #[test]
    fn linear_lights_sweep_matches_the_brute_force(scene in linear_lights()) {
        let Some(Light::Linear([a, b])) = scene.lights.first() else {
            panic!("the family has one linear light");
        };
        let (brute, _) = critical_points(&scene, a, b);
        common::sweep::check_sweep(&scene, a, b, &brute);
        linear_light_shadows(&scene, 0).expect("linear-light shadows");
    }
}

proptest! {
    // Fewer cases: two to four boxes make the brute force's EEE triples many.
    #![proptest_config(ProptestConfig {
        cases: 8,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x0001_1ea7),
        ..ProptestConfig::default()
    })]

    /// Boxes mirrored in the light's vertical plane: the sweep finds exactly the brute
    /// force's critical points, coincident ones included, and both sets are their own mirror
    /// images (`common::mirror`).
    #[test]
    fn mirrored_boxes_sweep_matches_the_brute_force(scene in mirrored_boxes()) {
        let Some(Light::Linear([a, b])) = scene.lights.first() else {
            panic!("the family has one linear light");
        };
        let (brute, _) = critical_points(&scene, a, b);
        common::sweep::check_sweep(&scene, a, b, &brute);
        common::mirror::check_critical_points(&scene, &brute);
        let s = linear_light_shadows(&scene, 0).expect("linear-light shadows");
        common::mirror::check_critical_points(&scene, &s.critical);
    }
}

/// Found by `linear_lights_sweep_matches_the_brute_force` with a random seed (a known gap
/// until vertices on the light's line stopped casting): two boxes touching along the vertical
/// edge `x = y = 1`, and the light ending exactly at a top vertex `(1, 2, 1)` of one of them.
/// `linear_light_shadows` reported an internal inconsistency — the trace of that vertex, the
/// light's own end, "misses the floor's plane"; now that vertex casts nothing (its trace is a
/// point: `LinearStats::on_light_line`).
#[test]
fn a_light_ending_at_a_vertex_of_touching_boxes() {
    use penumbra::kernel::Point3;
    let p = |x, y, z| Point3::<penumbra::num::Q>::from_i64(x, y, z);
    let mut b = Scene::builder();
    b.add_lamina(penumbra::generators::floor())
        .add_box(p(0, 1, 0), p(1, 2, 1))
        .add_box(p(1, 0, 0), p(2, 1, 2))
        .add_light(Light::Linear([p(2, 1, 3), p(1, 2, 1)]));
    let scene = b.build().expect("a valid scene");
    let (brute, _) = critical_points(&scene, &p(2, 1, 3), &p(1, 2, 1));
    common::sweep::check_sweep(&scene, &p(2, 1, 3), &p(1, 2, 1), &brute);
    let s = linear_light_shadows(&scene, 0).expect("linear-light shadows");
    assert!(s.stats.on_light_line >= 1, "{:?}", s.stats);
}

/// Whether scene edge `e` lies on the saddle `z = x·y` (both ends on it, in one plane
/// `x = a`: then the whole edge is the ruling `x = a, z = a·y`).
fn on_the_saddle(scene: &Scene, e: usize) -> bool {
    let on = |v: usize| {
        let c = scene.vertices[v].coords();
        c[2] == c[0].clone() * c[1].clone()
    };
    let (a, b) = (scene.edges[e].a, scene.edges[e].b);
    on(a) && on(b) && scene.vertices[a].coords()[0] == scene.vertices[b].coords()[0]
}

/// A linear light and triangle edges on one regulus (`regulus_light`), 16 deterministic draws:
/// the sweep finds exactly the brute force's critical points (the light with three hypotenuses
/// is a degenerate EEE configuration with no isolated parameter, counted, not an event), and
/// every trace of an apparent vertex of two hypotenuses is straight and lies on the line
/// `x = 0` of the floor — by hand: the lines through the light and both hypotenuses are the
/// rulings `y = b, z = b·x` of the saddle's other family, which meet `z = 0` at `(0, b, 0)`.
/// Exact ray casting (`common::backproj`) sees different parts of the light just on either
/// side of each such trace's middle. The draws must contain such traces.
#[test]
fn a_light_and_hypotenuses_on_one_regulus() {
    use crate::common::backproj::backprojection;
    use penumbra::num::{ExactRing, RationalBackend, Q};
    use penumbra::shadow::{TraceCurve, TraceGenerator};
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let mut checked = 0;
    for case in 0..16 {
        let scene = regulus_light().new_tree(&mut runner).unwrap().current();
        let Some(Light::Linear([a, b])) = scene.lights.first() else {
            panic!("the family has one linear light");
        };
        let (brute, stats) = critical_points(&scene, a, b);
        assert!(stats.degenerate >= 1, "case {case}: {stats:?}");
        common::sweep::check_sweep(&scene, a, b, &brute);
        let s = linear_light_shadows(&scene, 0).expect("linear-light shadows");
        for t in &s.traced {
            let TraceGenerator::Edges([e, f]) = t.generator else {
                continue;
            };
            if !(on_the_saddle(&scene, e) && on_the_saddle(&scene, f)) || t.receiver > 1 {
                continue;
            }
            assert!(
                matches!(t.curve, TraceCurve::Segment),
                "case {case}: {:?}",
                t.curve
            );
            for p in &t.endpoints {
                assert!(p[0].is_zero() && p[2].is_zero(), "case {case}: {p:?}");
            }
            // just beside the middle (the endpoints' y are rational here: x = z = 0)
            let y: Vec<Q> = t
                .endpoints
                .iter()
                .map(|p| p[1].as_rational().expect("rational y").clone())
                .collect();
            let mid = (y[0].clone() + y[1].clone()) / Q::from_i64_exact(2);
            let side = |dx: i64| [Q::from_ratio(dx, 1000), mid.clone(), Q::from_i64_exact(0)];
            let (ends_a, ends_b) = (a.coords(), b.coords());
            assert_ne!(
                backprojection(&scene, &side(1), ends_a, ends_b),
                backprojection(&scene, &side(-1), ends_a, ends_b),
                "case {case}"
            );
            checked += 1;
        }
    }
    assert!(checked >= 8, "{checked} traces checked");
}

/// The mirror oracle can fail: one box beside the light's vertical plane, without its mirror
/// image, has critical points whose mirror images are not critical points.
#[test]
#[should_panic(expected = "critical points at t")]
fn the_mirror_oracle_rejects_a_scene_without_its_mirror_image() {
    use penumbra::kernel::Point3;
    let p = |x, y, z| Point3::<penumbra::num::Q>::from_i64(x, y, z);
    let mut b = Scene::builder();
    b.add_lamina(penumbra::generators::floor())
        .add_box(p(0, 1, 0), p(1, 2, 1))
        .add_light(Light::Linear([p(-2, 0, 2), p(2, 0, 2)]));
    let scene = b.build().expect("a valid scene");
    let (brute, _) = critical_points(&scene, &p(-2, 0, 2), &p(2, 0, 2));
    assert!(!brute.is_empty());
    common::mirror::check_critical_points(&scene, &brute);
}
