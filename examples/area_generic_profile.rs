//! The area light on a generic scene with long rational coordinates, for
//! `docs/bench/area-light.md`: the eleventh draw of the generic families
//! (`generators::generic_families_spec`, proptest's deterministic runner: the floor and two
//! skewed sticks, numerators of up to 11 digits) under a tilted triangle of light above it,
//! the area light alone, one thread. Prints the scene's faces and lights, the seconds and the
//! area stage's time.
//!
//! `cargo run --release --example area_generic_profile` (about half a minute).

use penumbra::scene::Scene;
use penumbra::shadow::{scene_shadows, Options};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;

#[path = "../tests/common/triangle_light.rs"]
mod triangle_light;

/// `scene` lit by [`triangle_light::triangle_light_above`] alone.
fn under_a_triangle(scene: &Scene) -> Scene {
    let bare = (0..scene.lights.len()).fold(scene.clone(), |s, _| s.without_light(0));
    bare.with_light(0, triangle_light::triangle_light_above(scene))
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
