//! Scenes shared by several test files.
#![allow(dead_code)]

use penumbra::kernel::Point3;
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::{Light, Scene};

/// A vertical linear light from (−1, −1/2, 3) ending on the floor [−8, 8]² at
/// b = (−1, −1/2, 0), beside the unit box [0, 1]³ (`tests/linear_ends.rs` derives b's edges
/// by hand).
pub fn light_ending_on_the_floor() -> Scene {
    let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    let at = |z| {
        Point3::new([
            Q::from_i64_exact(-1),
            Q::from_ratio(-1, 2),
            Q::from_i64_exact(z),
        ])
    };
    Scene::builder()
        .add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)])
        .add_box(p(0, 0, 0), p(1, 1, 1))
        .add_light(Light::Linear([at(3), at(0)]))
        .build()
        .expect("a valid scene")
}

/// Whether `scene` has a light of each kind asked for.
pub fn has_lights(scene: &Scene, point: bool, linear: bool) -> bool {
    (!point || scene.lights.iter().any(|l| matches!(l, Light::Point(_))))
        && (!linear || scene.lights.iter().any(|l| matches!(l, Light::Linear(_))))
}

/// Up to `want` generic rational scenes (`generators::generic_families`) drawn from `runner`
/// that `keep` accepts, trying at most `tries` draws; each with its draw number (from 1).
pub fn generic_draws(
    runner: &mut proptest::test_runner::TestRunner,
    want: usize,
    tries: usize,
    keep: impl Fn(&Scene) -> bool,
) -> Vec<(usize, Scene)> {
    use proptest::strategy::{Strategy, ValueTree};
    let drawn = penumbra::generators::generic_families();
    let mut out = Vec::new();
    let mut k = 0;
    while out.len() < want && k < tries {
        let s = drawn.new_tree(runner).unwrap().current();
        k += 1;
        if keep(&s) {
            out.push((k, s));
        }
    }
    out
}
