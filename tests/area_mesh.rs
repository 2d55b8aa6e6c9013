//! The area light's discontinuity mesh on a receiver (`shadow::area_mesh`): backprojection
//! constancy — at random exact points of every face the combinatorial view of the light
//! (`visible_region`, itself checked against ray casting in `area_view`) is the face's — and
//! minimality — across every edge inside the receiver the views differ — on scenes whose
//! occluder is one convex solid, lattice and generic, and on generic scenes of two solids,
//! whose meshes need EEE events (conic arcs); and the paper's Fig. 20 by hand.
#![cfg(feature = "proptest")]

use crate::common::area::face_points;
use penumbra::kernel::{lift_to_plane, Point2, Point3};
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::Scene;
use penumbra::shadow::{
    area_mesh, area_mesh_with, view_signature, visible_region, AreaMesh, AreaOptions,
};
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::TestRunner;

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

/// Checks constancy at `per_face` random points of every face and minimality; returns the
/// points checked.
fn check_mesh(
    scene: &Scene,
    light: &[Point3<Q>],
    mesh: &AreaMesh,
    runner: &mut TestRunner,
    per_face: usize,
    what: &str,
) -> usize {
    let arr = &mesh.arrangement;
    let r = &scene.polygons[mesh.receiver];
    let mut checked = 0;
    for f in &mesh.faces {
        let sig = view_signature(&f.view);
        let draw = || {
            Q::from_ratio(
                (0i64..=1_000_003).new_tree(runner).unwrap().current(),
                1_000_003,
            )
        };
        for s in face_points(arr, f.face, per_face, draw) {
            let x = lift_to_plane(&Point2::new(s), mesh.axis, &r.normal, &r.offset);
            let v = visible_region(scene, mesh.receiver, &x, light);
            assert_eq!(
                view_signature(&v),
                sig,
                "{what}: face {} (sample {:?}, fraction {}) and its point {:?} (fraction {}) see the light differently",
                f.face,
                f.sample_point.clone().map(|c| c.to_f64()),
                f.view.fraction,
                x.clone().map(|c| c.to_f64()),
                v.fraction
            );
            checked += 1;
        }
    }
    // minimality: the views differ across every edge inside the receiver
    let sig_of: std::collections::HashMap<usize, _> = mesh
        .faces
        .iter()
        .map(|f| (f.face, view_signature(&f.view)))
        .collect();
    assert_eq!(
        mesh.eee.partly_kept, 0,
        "{what}: an arc kept along a part only"
    );
    assert!(mesh.conic_events_computed, "{what}: {:?}", mesh.eee);
    for e in 0..arr.num_edges() {
        let (f, g) = arr.edge_faces(e);
        if let (Some(a), Some(b)) = (sig_of.get(&f), sig_of.get(&g)) {
            assert_ne!(
                a, b,
                "{what}: edge {e} separates faces {f} and {g} that see the light alike"
            );
        }
    }
    checked
}

/// By hand (the paper's Fig. 20): a triangular light over one rectangular blocker, a floor
/// below. The fully lit faces, penumbrae and the umbra are there; every mesh vertex inside the
/// floor has degree 4 — a VE and an EV edge crossing, or an edge ending on two others — since
/// the scene is generic enough (the triangle's edges are parallel to none of the blocker's).
#[test]
fn fig20_triangle_over_a_rectangle() {
    let mut b = Scene::builder();
    b.add_lamina(vec![
        p(-30, -30, 0),
        p(30, -30, 0),
        p(30, 30, 0),
        p(-30, 30, 0),
    ]);
    b.add_lamina(vec![p(-3, -2, 2), p(3, -2, 2), p(3, 2, 2), p(-3, 2, 2)]);
    let scene = b.build().unwrap();
    // facing down: clockwise seen from above
    let light = vec![p(-1, -2, 4), p(0, 3, 4), p(2, -1, 4)];
    let floor = (0..scene.polygons.len())
        .find(|&r| {
            scene.polygons[r].solid == 0 && scene.polygons[r].normal[2] > Q::from_i64_exact(0)
        })
        .unwrap();
    let mesh = area_mesh(&scene, &light, floor);
    let zero = Q::from_i64_exact(0);
    let one = Q::from_i64_exact(1);
    assert!(
        mesh.faces.iter().any(|f| f.view.fraction == zero),
        "an umbra"
    );
    assert!(mesh.faces.iter().any(|f| f.view.fraction == one), "lit");
    assert!(
        mesh.faces
            .iter()
            .filter(|f| f.view.fraction > zero && f.view.fraction < one)
            .count()
            >= 8
    );
    let arr = mesh.arrangement.segments().expect("no EEE arcs here");
    let on_boundary = |v: usize| {
        let c = arr.point(v).approx();
        c[0].abs() == 30.0 || c[1].abs() == 30.0
    };
    let degrees: Vec<usize> = (0..arr.num_vertices())
        .filter(|&v| !on_boundary(v))
        .map(|v| arr.degree(v))
        .collect();
    assert!(!degrees.is_empty());
    assert!(degrees.iter().all(|&d| d == 4), "degrees {degrees:?}");
    // the paper's first two sets: VE edges from the light's vertices, EV edges from its edges
    use penumbra::shadow::{AreaEvent, FixedPoint, FixedSegment};
    let ve = |e: &AreaEvent| {
        matches!(
            e,
            AreaEvent::PointEdge {
                point: FixedPoint::LightVertex(_),
                ..
            }
        )
    };
    let ev = |e: &AreaEvent| {
        matches!(
            e,
            AreaEvent::VertexSegment {
                segment: FixedSegment::LightEdge(_),
                ..
            }
        )
    };
    assert!(
        mesh.edges
            .iter()
            .all(|e| e.events.iter().any(|x| ve(x) || ev(x))),
        "{:?}",
        mesh.edges
    );
    assert!(
        mesh.edges.iter().any(|e| e.events.iter().any(ve))
            && mesh.edges.iter().any(|e| e.events.iter().any(ev))
    );
    let mut runner = TestRunner::deterministic();
    check_mesh(&scene, &light, &mesh, &mut runner, 3, "fig20");
}

/// One box over or on the floor (lattice), a lattice rectangle light above, facing down.
fn lattice_case() -> impl Strategy<Value = (Scene, Vec<Point3<Q>>)> {
    (
        (-2i64..=1, -2i64..=1, 0i64..=1),
        (1i64..=2, 1i64..=2, 1i64..=2),
        (-2i64..=1, -2i64..=1, 1i64..=3, 1i64..=3, 3i64..=5),
    )
        .prop_filter_map("valid", |((x, y, z), (dx, dy, dz), (lx, ly, w, h, lz))| {
            if z + dz > lz {
                return None;
            }
            let mut b = Scene::builder();
            b.add_lamina(vec![
                p(-12, -12, 0),
                p(12, -12, 0),
                p(12, 12, 0),
                p(-12, 12, 0),
            ]);
            b.add_box(p(x, y, z), p(x + dx, y + dy, z + dz));
            let scene = b.build().ok()?;
            Some((
                scene,
                vec![
                    p(lx, ly, lz),
                    p(lx, ly + h, lz),
                    p(lx + w, ly + h, lz),
                    p(lx + w, ly, lz),
                ],
            ))
        })
}

#[test]
fn lattice_box_meshes_are_constant_and_minimal() {
    let mut runner = TestRunner::deterministic();
    let cases = lattice_case();
    let mut checked = 0;
    let cases_n = if cfg!(feature = "rug") { 6 } else { 3 };
    for case in 0..cases_n {
        let (scene, light) = cases.new_tree(&mut runner).unwrap().current();
        for r in 0..scene.polygons.len() {
            let n = &scene.polygons[r].normal;
            if n[2] <= Q::from_i64_exact(0) && case % 2 == 0 {
                continue; // the side faces in every other case
            }
            let mesh = area_mesh(&scene, &light, r);
            checked += check_mesh(
                &scene,
                &light,
                &mesh,
                &mut runner,
                2,
                &format!("lattice case {case}, receiver {r}"),
            );
        }
    }
    assert!(checked > 100 * cases_n / 6, "{checked}");
}

#[test]
fn generic_convex_occluder_meshes_are_constant_and_minimal() {
    let mut runner = TestRunner::deterministic();
    let pt = |lo: [i64; 3], hi: [i64; 3]| penumbra::generators::generic_point(lo, hi);
    let tetra = (
        pt([-2, -2, 1], [2, 2, 3]),
        pt([-2, -2, 1], [2, 2, 3]),
        pt([-2, -2, 1], [2, 2, 3]),
        pt([-2, -2, 1], [2, 2, 3]),
    );
    let tri = (
        pt([-3, -3, 5], [3, 3, 7]),
        pt([-3, -3, 5], [3, 3, 7]),
        pt([-3, -3, 5], [3, 3, 7]),
    );
    let mut checked = 0;
    let mut done = 0;
    while done < 4 {
        let (a, b, c, d) = tetra.new_tree(&mut runner).unwrap().current();
        let Some(solid) = penumbra::generators::tetrahedron(&[a, b, c, d]) else {
            continue;
        };
        let (l0, l1, l2) = tri.new_tree(&mut runner).unwrap().current();
        let mut sb = Scene::builder();
        sb.add_lamina(vec![
            p(-20, -20, 0),
            p(20, -20, 0),
            p(20, 20, 0),
            p(-20, 20, 0),
        ]);
        sb.add_polyhedron(solid.0, solid.1);
        let Ok(scene) = sb.build() else { continue };
        // facing down
        let up = penumbra::kernel::newell_normal(&[&l0, &l1, &l2])[2] > Q::from_i64_exact(0);
        let light = if up {
            vec![l0, l2, l1]
        } else {
            vec![l0, l1, l2]
        };
        let floor = 0;
        let mesh = area_mesh(&scene, &light, floor);
        checked += check_mesh(
            &scene,
            &light,
            &mesh,
            &mut runner,
            2,
            &format!("generic case {done}"),
        );
        done += 1;
    }
    assert!(checked > 40, "{checked}");
}

/// Two generic tetrahedra side by side under a square light: three edges, of both solids or
/// with a light edge, can be seen through one point (EEE events), and the mesh's conic arcs
/// are what keep it constant — at random points of every face the view is the face's, across
/// every edge the views differ. Without the arcs, 2 of these 4 scenes (the 2nd and the 4th)
/// have points seeing the light unlike their face (`docs/bench/area-light.md`).
#[test]
fn generic_two_solids_meshes_with_eee_arcs_are_constant_and_minimal() {
    // scenes drawn from one runner, points from another: the scenes are the first four of
    // `examples/area_light_profile.rs` whatever the sampling
    let (mut runner, mut sampler) = (TestRunner::deterministic(), TestRunner::deterministic());
    let pt = |lo: [i64; 3], hi: [i64; 3]| penumbra::generators::generic_point(lo, hi);
    let tetra = |lo: [i64; 3], hi: [i64; 3]| (pt(lo, hi), pt(lo, hi), pt(lo, hi), pt(lo, hi));
    let (left, right) = (tetra([-3, -2, 1], [0, 2, 3]), tetra([0, -2, 1], [3, 2, 3]));
    let light = vec![p(-3, -3, 6), p(-3, 3, 6), p(3, 3, 6), p(3, -3, 6)];
    // fewer with the pure-Rust backend (several times slower on these denominators): the
    // first two scenes' floors, the second of which needs arcs
    let (scenes, faces_too) = if cfg!(feature = "rug") {
        (4, 2)
    } else {
        (2, 0)
    };
    let (mut done, mut checked, mut arcs, mut plane_only_misses) = (0, 0, 0, 0);
    while done < scenes {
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
        let mesh = area_mesh(&scene, &light, 0);
        arcs += mesh.eee.kept;
        checked += check_mesh(
            &scene,
            &light,
            &mesh,
            &mut sampler,
            2,
            &format!("two solids, case {done}"),
        );
        // the same mesh without the arcs: somewhere, a point sees the light unlike its face
        // (what makes the check above able to fail)
        let plain = area_mesh_with(&scene, &light, 0, &AreaOptions { eee: false });
        let r0 = &scene.polygons[0];
        for f in &plain.faces {
            let draw = || {
                Q::from_ratio(
                    (0i64..=1_000_003).new_tree(&mut sampler).unwrap().current(),
                    1_000_003,
                )
            };
            for s in face_points(&plain.arrangement, f.face, 4, draw) {
                let x = lift_to_plane(&Point2::new(s), plain.axis, &r0.normal, &r0.offset);
                if view_signature(&visible_region(&scene, 0, &x, &light)) != view_signature(&f.view)
                {
                    plane_only_misses += 1;
                }
            }
        }
        // in the first two scenes the solids' faces too: the other solid's edges cross
        // their planes (EEE events with the receiver's plane's trace)
        for r in (1..scene.polygons.len()).filter(|_| done < faces_too) {
            let mesh = area_mesh(&scene, &light, r);
            checked += check_mesh(
                &scene,
                &light,
                &mesh,
                &mut sampler,
                2,
                &format!("two solids, case {done}, receiver {r}"),
            );
        }
        done += 1;
    }
    assert!(arcs > 0, "some scene keeps a conic arc");
    assert!(
        plane_only_misses > 0,
        "without arcs, some point sees otherwise"
    );
    assert!(checked > 100 * scenes, "{checked}");
}

/// Through the pipeline and the report: a floor, the Fig. 20 blocker, a triangular area light
/// and a point light. The floor's one arrangement holds both lights' edges; every face's area
/// entry is the view at its sample point, the same at random points of the face
/// (constancy on the unified arrangement); the report reads back as the typed `Report`; the
/// light's entry counts its edges.
#[test]
fn area_lights_in_the_pipeline_and_the_report() {
    use penumbra::io::schema::{FaceLightEntry, LightEntry, Report, ShadowEdgeEntry};
    use penumbra::scene::Light;
    let mut b = Scene::builder();
    b.add_lamina(vec![
        p(-30, -30, 0),
        p(30, -30, 0),
        p(30, 30, 0),
        p(-30, 30, 0),
    ]);
    b.add_lamina(vec![p(-3, -2, 2), p(3, -2, 2), p(3, 2, 2), p(-3, 2, 2)]);
    let light = vec![p(-1, -2, 4), p(0, 3, 4), p(2, -1, 4)];
    b.add_light(Light::Point(p(1, 1, 6)));
    b.add_light(Light::Area(light.clone()));
    let scene = b.build().unwrap();
    let s = penumbra::shadow::scene_shadows(&scene, &penumbra::shadow::Options::default()).unwrap();
    assert_eq!(s.area.len(), 1);
    let floor = 0;
    let ra = &s.receivers[floor];
    assert!(
        !ra.area.is_empty() && !ra.shadow.is_empty(),
        "both lights' edges on the floor"
    );
    let alone = area_mesh(&scene, &light, floor);
    assert_eq!(ra.area.len(), alone.edges.len());
    // constancy of the area light's view on the one arrangement's faces
    let mut runner = TestRunner::deterministic();
    let arr = &ra.arrangement;
    let mut checked = 0;
    for k in 0..ra.faces.len() {
        let x = ra.sample_point(&scene, k);
        let here = view_signature(&visible_region(&scene, floor, &x, &light));
        let f = ra.faces[k].face;
        let draw = || {
            Q::from_ratio(
                (0i64..=999_983).new_tree(&mut runner).unwrap().current(),
                999_983,
            )
        };
        for s2 in face_points(arr, f, 40, draw) {
            let y = ra.lift(&scene, &Point2::new(s2));
            assert_eq!(
                view_signature(&visible_region(&scene, floor, &y, &light)),
                here,
                "face {f}"
            );
            checked += 1;
        }
    }
    assert!(checked > 50, "{checked}");
    let report = penumbra::io::report::report(&scene, &s, false);
    let text = serde_json::to_string(&report).unwrap();
    let back = Report::from_json(&text).expect("reads back");
    assert_eq!(back, report);
    let Some(LightEntry::Area(entry)) = report.lights.iter().find(|l| l.light() == 1) else {
        panic!("an area light entry")
    };
    assert_eq!(
        entry.shadow_edges,
        s.area[0]
            .meshes
            .iter()
            .map(|m| m.edges.len())
            .sum::<usize>()
    );
    assert!(entry.conic_events_computed);
    // the paper's first two sets, and nothing else on this scene (one blocker parallel to
    // the floor: no plane of it crosses the floor)
    let sets = &entry.sets;
    assert_eq!(
        sets.vertices + sets.boundary + sets.interior + sets.contact + sets.light_plane,
        entry.shadow_edges
    );
    assert!(sets.vertices > 0 && sets.boundary > 0, "{sets:?}");
    assert_eq!(
        (sets.interior, sets.contact, sets.light_plane),
        (0, 0, 0),
        "{sets:?}"
    );
    let rec = &report.receivers[floor];
    assert_eq!(
        rec.shadow_edges
            .iter()
            .filter(|e| matches!(e, ShadowEdgeEntry::Area(_)))
            .count(),
        ra.area.len()
    );
    let mut fractions = std::collections::BTreeSet::new();
    for f in &rec.faces {
        let Some(FaceLightEntry::Area {
            visible_fraction,
            visible,
            irradiance,
            ..
        }) = f.lights.iter().find(|l| l.light() == 1)
        else {
            panic!("every face has an area entry")
        };
        assert_eq!(visible.is_empty(), visible_fraction == "0");
        assert!(irradiance.f64 >= 0.0);
        fractions.insert(visible_fraction.clone());
    }
    assert!(
        fractions.contains("0") && fractions.contains("1"),
        "{fractions:?}"
    );
}

/// The `area` fuzz target's input `AAAAGQQkAPWAgARAK+wAAACAgIDy` (base64; 2026-12-24), decoded
/// by the target: the floor, the box `[-2, -1] × [-1, 0] × [1, 3]` and a triangular light with
/// one vertex on the floor, `(-1, -2, 0)`. A candidate filter that kept only features inside the
/// hull of the receiver and the light (tried, then removed) made the mesh of receiver 2 (a face
/// of the box) non-minimal: "edge 26 between faces that see the light alike", and here, with
/// every receiver checked for constancy and minimality, the floor's mesh not constant (a face
/// whose random point has box edge 4 where the face's sample point has edge 7 on its visible
/// region's boundary): checked against that code, this test fails. The cause: the box face
/// `x = -2` seen edge-on from the floor, at the corner `(-2, -1, 1)` of edges 7 and 4, while the
/// face's top corners, which alone named its plane's event, lie off every line of sight. With
/// the hull filter back and the face's plane generated by the face (`FacePlane`), it passes;
/// without the `FacePlane` events it fails (40 points per face; two did not find the sliver).
#[test]
fn fuzz_area_light_touching_the_floor_beside_a_box() {
    let mut b = Scene::builder();
    b.add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)]);
    b.add_box(p(-2, -1, 1), p(-1, 0, 3));
    let h = |n: i64| Q::from_ratio(n, 2);
    let light = vec![
        Point3::new([h(5), h(-2), h(9)]),
        p(-1, -2, 0),
        Point3::new([h(-6), h(-6), h(7)]),
    ];
    b.add_light(penumbra::scene::Light::Area(light.clone()));
    let scene = b.build().expect("the fuzz target's scene is valid");
    let mut runner = TestRunner::deterministic();
    let mut checked = 0;
    for r in 0..scene.polygons.len() {
        let mesh = area_mesh(&scene, &light, r);
        checked += check_mesh(
            &scene,
            &light,
            &mesh,
            &mut runner,
            40,
            &format!("receiver {r}"),
        );
    }
    assert!(checked > 0);
}
