//! What the faces see, computed once for a run (`FaceLights`): on generic rational scenes
//! (skewed sticks, rotated boxes, tetrahedra and slabs) with their point and linear lights and
//! an area light added above them, the table holds, face by face and in order, exactly what
//! each face's own computation gives (`ReceiverArrangement::face_lights` at its sample
//! point), the same on one thread and on two, and the report made from it is the report.
//! The decisions counted while computing it are the caller's, not left on the pool's workers.

use crate::common::scenes::generic_draws;
use crate::common::triangle_light::triangle_light_above;
use penumbra::io::report::{report, report_with};
use penumbra::kernel::Point3;
use penumbra::num::{Ring, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{
    point_light_shadows, scene_shadows, FaceLight, FaceLights, FaceSample, Options,
};
use proptest::test_runner::TestRunner;

/// `scene` with a tilted triangle of light above its highest vertex, facing down.
fn with_area_light(scene: &Scene) -> Scene {
    let end = scene.lights.len();
    scene
        .with_light(end, triangle_light_above(scene))
        .expect("a valid area light")
}

#[test]
fn computed_once_is_each_face_computed_alone() {
    let mut runner = TestRunner::deterministic();
    let scenes = generic_draws(&mut runner, 2, 40, |s| {
        s.polygons.len() <= 10 && s.lights.iter().any(|l| matches!(l, Light::Linear(_)))
    });
    assert!(!scenes.is_empty(), "no generic scene drawn");
    let mut partial = 0;
    for (draw, scene) in scenes {
        let scene = with_area_light(&scene);
        let one = Options {
            threads: Some(1),
            ..Default::default()
        };
        // the decisions counted while computing the table are the caller's: none is left on
        // the pool's workers for the next computation on that pool to count as its own
        let points = (0..scene.lights.len())
            .fold(scene.clone(), |sc, _| sc.without_light(0))
            .with_light(0, Light::Point(Point3::from_i64(1, 2, 40)))
            .expect("a point light");
        let before = point_light_shadows(&points, &one).expect("point light");
        let s = scene_shadows(&scene, &one).expect("shadows");
        let views = FaceLights::compute_on(&scene, &s, &one).expect("one thread");
        let two = Options {
            threads: Some(2),
            ..Default::default()
        };
        assert_eq!(
            FaceLights::compute_on(&scene, &s, &two).expect("two threads"),
            views,
            "draw {draw}: threads"
        );
        let after = point_light_shadows(&points, &one).expect("point light");
        assert_eq!(
            format!("{:?}", after.stats),
            format!("{:?}", before.stats),
            "draw {draw}: a computation after the table counts only its own decisions"
        );
        for (r, ra) in s.receivers.iter().enumerate() {
            assert_eq!(views.receiver(r).len(), ra.faces.len(), "draw {draw}");
            for (k, got) in views.receiver(r).iter().enumerate() {
                let alone = FaceSample {
                    x: ra.sample_point(&scene, k),
                    lights: ra.face_lights(&scene, k),
                };
                assert_eq!(got, &alone, "draw {draw}, receiver {r}, face {k}");
                partial += got
                    .lights
                    .iter()
                    .filter(|l| match l {
                        FaceLight::Area { view, .. } => {
                            view.fraction > Q::zero() && view.fraction < Q::one()
                        }
                        _ => false,
                    })
                    .count();
            }
        }
        assert_eq!(
            report_with(&scene, &s, &views, false).to_json(),
            report(&scene, &s, false).to_json(),
            "draw {draw}: report"
        );
    }
    assert!(partial > 0, "no face in an area light's penumbra");
}
