//! The area light's mesh on the floor (`shadow::area_mesh_with`, brute force) under scenes of
//! two generic tetrahedra and one square light, for `docs/bench/area-light.md`: per scene, with
//! the EEE events (conic arcs) and without them, side by side: faces, kept edges, arcs,
//! candidates, dropped edges, time, and how many random points of the faces (20 per face) see
//! the light unlike their face's label — what the arcs fix, which two occluders make necessary
//! and one convex occluder does not.
//!
//! `cargo run --release --example area_light_profile -- [SCENES]` (default 8).

// only its `face_points`
#[allow(dead_code)]
#[path = "../tests/common/area.rs"]
mod area;

use penumbra::kernel::{lift_to_plane, Point2, Point3};
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::Scene;
use penumbra::shadow::{area_mesh_with, view_signature, visible_region, AreaOptions};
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
        "| scene | EEE | faces | edges | arcs kept of | candidates | dropped | seconds | points seeing otherwise |"
    );
    println!("|---:|:---|---:|---:|---:|---:|---:|---:|---:|");
    let mut sampler = TestRunner::deterministic();
    let (mut done, mut missing) = (0, [0, 0]);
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
        for eee in [false, true] {
            let t = Instant::now();
            let mesh = area_mesh_with(&scene, &light, 0, &AreaOptions { eee });
            let secs = t.elapsed().as_secs_f64();
            let r = &scene.polygons[0];
            let (mut bad, mut n) = (0, 0);
            // 20 random points of each face (in the box of its outer ring), checked against
            // the face's label
            for f in &mesh.faces {
                let draw = || {
                    let t = (0i64..=999_983).new_tree(&mut sampler).unwrap().current();
                    Q::from_ratio(t, 999_983)
                };
                for s in area::face_points(&mesh.arrangement, f.face, 20, draw) {
                    let x = lift_to_plane(&Point2::new(s), mesh.axis, &r.normal, &r.offset);
                    n += 1;
                    if view_signature(&visible_region(&scene, 0, &x, &light))
                        != view_signature(&f.view)
                    {
                        bad += 1;
                    }
                }
            }
            missing[usize::from(eee)] += usize::from(bad > 0);
            println!(
                "| {done} | {} | {} | {} | {} of {} | {} | {} | {secs:.2} | {bad} of {n} |",
                if eee { "yes" } else { "no" },
                mesh.faces.len(),
                mesh.edges.len(),
                mesh.eee.kept,
                mesh.eee.arcs,
                mesh.candidates,
                mesh.dropped
            );
        }
    }
    println!(
        "\nmeshes with a point seeing the light unlike its face: {} of {done} without EEE events, {} of {done} with them",
        missing[0], missing[1]
    );
}
