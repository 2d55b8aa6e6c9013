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
