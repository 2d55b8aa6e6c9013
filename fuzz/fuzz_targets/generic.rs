//! Fuzzes the whole pipeline on the generic rational families (`penumbra::generators`: skewed
//! sticks, rotated boxes, tetrahedra and nearly parallel slabs, generic solids on lattice boxes,
//! generic point and linear lights), drawn by the strategies from a ChaCha generator seeded
//! with the bytes (folded into 32). Not `RngAlgorithm::PassThrough`, which would make the
//! bytes the choices themselves: once the bytes run out it yields zeros, and `rand`'s uniform
//! integer sampling rejects a zero draw forever (the empty input hung). So mutations give new
//! scenes rather than small changes of one; coverage still selects the corpus.
//!
//! Draws that fail validation are skipped. Otherwise asserts: no panic; no internal
//! inconsistency from `scene_shadows`; every receiver face's point lights seen equal exact ray
//! casting at its sample point (`tests/common/raycast.rs`); at the sample point of every built
//! linear-light face, the library's `visible_parts` equals the backprojection oracle
//! (`tests/common/backproj.rs`) cut to the light in front of the receiver, up to the one
//! documented difference (an edge in the plane of the point and the light blocks for the
//! oracle only).
#![no_main]

// The test suite's exact oracles, shared rather than copied (`backproj` uses `raycast`).
#[path = "../../tests/common/raycast.rs"]
mod raycast;

#[path = "../../tests/common/backproj.rs"]
mod backproj;

use libfuzzer_sys::fuzz_target;
use penumbra::generators::generic_families_spec;
use penumbra::scene::Light;
use penumbra::shadow::{scene_shadows, visible_parts, Options, ShadowError};
use penumbra::visibility::VisibilityError;
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

fuzz_target!(|data: &[u8]| {
    let mut seed = [0u8; 32];
    for (i, &x) in data.iter().enumerate() {
        seed[i % 32] = seed[i % 32].rotate_left(3) ^ x;
    }
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &seed),
    );
    let Ok(tree) = generic_families_spec().new_tree(&mut runner) else {
        return;
    };
    let Ok(scene) = tree.current().build() else {
        return;
    };
    let opts = Options {
        threads: Some(1),
        ..Default::default()
    };
    let s = match scene_shadows(&scene, &opts) {
        Ok(s) => s,
        Err(
            e @ (ShadowError::Inconsistent(_)
            | ShadowError::Visibility(VisibilityError::Inconsistent(_))),
        ) => panic!("internal inconsistency: {e}"),
        Err(_) => return,
    };
    raycast::check_faces_by_ray_casting(&scene, &s);
    let Some((li, [la, lb])) = scene.lights.iter().enumerate().find_map(|(i, l)| match l {
        Light::Linear(ab) => Some((i, ab)),
        _ => None,
    }) else {
        return;
    };
    let (a, b) = (la.coords(), lb.coords());
    for lr in s.receivers.iter().filter(|r| !r.linear.is_empty()) {
        for k in 0..lr.faces.len() {
            let (f, x) = (lr.faces[k].face, lr.sample_point(&scene, k));
            let ours: Vec<_> = visible_parts(&scene, lr.polygon, &x, a, b)
                .into_iter()
                .map(|v| (v.from, v.to))
                .collect();
            let seen: Vec<_> = backproj::backprojection_parts(&scene, &x, a, b)
                .into_iter()
                .map(|(u, v)| (u.0, v.0))
                .collect();
            let oracle = backproj::in_front_of(&scene, lr.polygon, a, b, &seen);
            assert!(
                ours == oracle
                    || (backproj::grazes(&scene, &x, a, b) && backproj::covers(&ours, &oracle)),
                "light {li}, receiver {}, face {f}: ours {ours:?}, oracle {oracle:?}",
                lr.polygon
            );
        }
    }
});
