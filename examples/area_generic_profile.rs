//! The area light on a generic scene with long rational coordinates, for
//! `docs/bench/area-light.md`: the eleventh draw of the generic families
//! (`generators::generic_families_spec`, proptest's deterministic runner: the floor and two
//! skewed sticks, numerators of up to 11 digits) under a tilted triangle of light above it,
//! the area light alone, one thread. Prints the scene's faces and lights, the seconds and the
//! area stage's time.
//!
//! `cargo run --release --example area_generic_profile` (about half a minute).

use penumbra::kernel::Point3;
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{scene_shadows, Options};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;

/// `scene` lit by a tilted triangle above its highest vertex, facing down, alone.
fn under_a_triangle(scene: &Scene) -> Scene {
    let q = |n: i64, d: i64| Q::from_ratio(n, d);
    let coords: Vec<[Q; 3]> = scene.vertices.iter().map(|v| v.coords().clone()).collect();
    let n = Q::from_i64_exact(coords.len() as i64);
    let mean = |i: usize| coords.iter().map(|c| c[i].clone()).sum::<Q>() / n.clone();
    let top = coords.iter().map(|c| c[2].clone()).max().expect("vertices") + q(3, 1);
    let (cx, cy) = (mean(0), mean(1));
    let at =
        |dx: Q, dy: Q, dz: Q| Point3::new([cx.clone() + dx, cy.clone() + dy, top.clone() + dz]);
    // (0,1,0) × (1,0,0) points down
    let light = vec![
        at(q(0, 1), q(0, 1), q(0, 1)),
        at(q(1, 7), q(5, 4), q(1, 13)),
        at(q(6, 5), q(-1, 9), q(-1, 17)),
    ];
    let bare = (0..scene.lights.len()).fold(scene.clone(), |s, _| s.without_light(0));
    bare.with_light(0, Light::Area(light))
        .expect("a valid area light")
}

fn main() {
    let mut runner = TestRunner::deterministic();
    let specs = penumbra::generators::generic_families_spec();
    let spec = (0..11)
        .map(|_| specs.new_tree(&mut runner).expect("a draw").current())
        .last()
        .expect("eleven draws");
    let scene = under_a_triangle(&spec.build().expect("a valid scene"));
    let opts = Options {
        threads: Some(1),
        ..Default::default()
    };
    let t = std::time::Instant::now();
    let s = scene_shadows(&scene, &opts).expect("shadows");
    println!(
        "{} polygons, {} light(s): {:.2} s (area stage {:.2} s), {} receivers",
        scene.polygons.len(),
        scene.lights.len(),
        t.elapsed().as_secs_f64(),
        s.timings.area.as_secs_f64(),
        s.receivers.len()
    );
}
