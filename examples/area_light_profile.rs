//! The area light's mesh on the floor (`shadow::area_mesh`, brute force) under scenes of two
//! generic tetrahedra and one square light, for `docs/bench/area-light.md`: faces, kept edges,
//! candidates, dropped edges and time per scene, and how many of 20 random points per face see
//! the light unlike the face's label — the missing EEE events (conic shadow edges), which two
//! occluders make possible and one convex occluder does not.
//!
//! `cargo run --release --example area_light_profile -- [SCENES]` (default 8).

use penumbra::kernel::{lift_to_plane, Point2, Point3};
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::Scene;
use penumbra::shadow::{area_mesh, view_signature, visible_region};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;
use std::time::Instant;

fn main() {
    let want: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(8);
    let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    let mut runner = TestRunner::deterministic();
    let pt = |lo: [i64; 3], hi: [i64; 3]| penumbra::generators::generic_point(lo, hi);
    let tetra = |lo: [i64; 3], hi: [i64; 3]| (pt(lo, hi), pt(lo, hi), pt(lo, hi), pt(lo, hi));
    let (left, right) = (tetra([-3, -2, 1], [0, 2, 3]), tetra([0, -2, 1], [3, 2, 3]));
    let light = vec![p(-3, -3, 6), p(-3, 3, 6), p(3, 3, 6), p(3, -3, 6)];
    println!(
        "| scene | faces | edges | EEE arcs kept | candidates | dropped | seconds | points seeing otherwise |"
    );
    println!("|---:|---:|---:|---:|---:|---:|---:|---:|");
    let (mut done, mut missing) = (0, 0);
    while done < want {
        let a = left.new_tree(&mut runner).unwrap().current();
        let b = right.new_tree(&mut runner).unwrap().current();
        let (Some(a), Some(b)) = (
            penumbra::generators::tetrahedron(&[a.0, a.1, a.2, a.3]),
            penumbra::generators::tetrahedron(&[b.0, b.1, b.2, b.3]),
        ) else {
            continue;
        };
        let mut sb = Scene::builder();
        sb.add_lamina(vec![
            p(-20, -20, 0),
            p(20, -20, 0),
            p(20, 20, 0),
            p(-20, 20, 0),
        ]);
        sb.add_polyhedron(a.0, a.1);
        sb.add_polyhedron(b.0, b.1);
        let Ok(scene) = sb.build() else { continue };
        done += 1;
        let t = Instant::now();
        let mesh = area_mesh(&scene, &light, 0);
        let secs = t.elapsed().as_secs_f64();
        let r = &scene.polygons[0];
        let (mut bad, mut n) = (0, 0);
        // random points of the floor, each checked against its face's label
        let coord = |runner: &mut TestRunner| {
            let t = (0i64..=999_983).new_tree(runner).unwrap().current();
            Q::from_ratio(-20, 1) + Q::from_ratio(40 * t, 999_983)
        };
        for _ in 0..20 * mesh.faces.len() {
            let s = [coord(&mut runner), coord(&mut runner)];
            let Some(f) = mesh.face_at(&s) else { continue };
            let x = lift_to_plane(&Point2::new(s), mesh.axis, &r.normal, &r.offset);
            n += 1;
            if view_signature(&visible_region(&scene, 0, &x, &light)) != view_signature(&f.view) {
                bad += 1;
            }
        }
        missing += usize::from(bad > 0);
        println!(
            "| {done} | {} | {} | {} of {} | {} | {} | {secs:.2} | {bad} of {n} |",
            mesh.faces.len(),
            mesh.edges.len(),
            mesh.eee.kept,
            mesh.eee.arcs,
            mesh.candidates,
            mesh.dropped
        );
    }
    println!("\n{missing} of {done} meshes have a point seeing the light unlike its face");
}
