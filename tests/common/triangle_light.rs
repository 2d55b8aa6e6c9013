//! A tilted triangle of light above a scene, facing down: the area light the face-views test
//! adds to generic scenes, and `examples/area_generic_profile.rs` (included there with
//! `#[path]`) lights its scene with.

use penumbra::kernel::Point3;
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::{Light, Scene};

/// A triangle 3 above `scene`'s highest vertex, over the mean of its vertices, slightly
/// tilted, facing down.
pub fn triangle_light_above(scene: &Scene) -> Light {
    let q = |n: i64, d: i64| Q::from_ratio(n, d);
    let coords: Vec<[Q; 3]> = scene.vertices.iter().map(|v| v.coords().clone()).collect();
    let n = Q::from_i64_exact(coords.len() as i64);
    let mean = |i: usize| coords.iter().map(|c| c[i].clone()).sum::<Q>() / n.clone();
    let top = coords.iter().map(|c| c[2].clone()).max().expect("vertices") + q(3, 1);
    let (cx, cy) = (mean(0), mean(1));
    let at =
        |dx: Q, dy: Q, dz: Q| Point3::new([cx.clone() + dx, cy.clone() + dy, top.clone() + dz]);
    // (0,1,0) × (1,0,0) points down
    Light::Area(vec![
        at(q(0, 1), q(0, 1), q(0, 1)),
        at(q(1, 7), q(5, 4), q(1, 13)),
        at(q(6, 5), q(-1, 9), q(-1, 17)),
    ])
}
