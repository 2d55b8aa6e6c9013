//! Draws seeded scenes from the generic generator families (`penumbra::generators`), runs the
//! whole pipeline (`scene_shadows` and `report.json`) on each, and prints what failed and how
//! long the draws took. The oracles run in the test suite (`tests/generic.rs`); this is the
//! quick survey:
//!
//! ```sh
//! cargo run --release --example generic_scenes -- [FAMILY|all] [COUNT] [SEED]
//! ```
use penumbra::generators;
use penumbra::scene::Scene;
use penumbra::shadow::{scene_shadows, Options};
use proptest::strategy::{BoxedStrategy, Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::time::Instant;

fn family(name: &str) -> BoxedStrategy<Scene> {
    match name {
        "sticks" => generators::skewed_sticks().boxed(),
        "rotated" => generators::rotated_boxes().boxed(),
        "tetra" => generators::tetrahedra_and_slabs().boxed(),
        "lattice" => generators::generic_on_lattice().boxed(),
        _ => generators::generic_families().boxed(),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args.get(1).map(String::as_str).unwrap_or("all");
    let count: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(20);
    let seed: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1);
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &key),
    );
    let strategy = family(name);
    let opts = Options {
        threads: Some(1),
        ..Options::default()
    };
    let (mut failed, mut slowest) = (0, (0.0f64, 0usize));
    let start = Instant::now();
    for case in 0..count {
        let scene = strategy.new_tree(&mut runner).expect("a draw").current();
        let t = Instant::now();
        let outcome = std::panic::catch_unwind(|| {
            scene_shadows(&scene, &opts).map(|s| {
                penumbra::io::report::report(&scene, &s, false)
                    .to_json()
                    .len()
            })
        });
        let secs = t.elapsed().as_secs_f64();
        if secs > slowest.0 {
            slowest = (secs, case);
        }
        match outcome {
            Ok(Ok(_)) => {}
            Ok(Err(e)) => {
                failed += 1;
                println!("case {case}: error: {e}");
            }
            Err(_) => {
                failed += 1;
                println!("case {case}: panic");
            }
        }
        if std::env::var_os("PENUMBRA_VERBOSE").is_some() {
            println!(
                "case {case}: {} solids, {} polygons, {} lights, {secs:.2} s",
                scene.solids.len(),
                scene.polygons.len(),
                scene.lights.len()
            );
        }
    }
    println!(
        "{name}: {count} scenes (seed {seed}), {failed} failed, {:.1} s in all, slowest case {} ({:.2} s)",
        start.elapsed().as_secs_f64(),
        slowest.1,
        slowest.0
    );
}
