//! `AreaView::moved_to`: an area light's visible region moved through its delimiters to
//! random exact points of its area-mesh face equals the region computed there from scratch
//! (`visible_region`): the same fraction exactly and the same corners.

use crate::common::area::face_points;
use penumbra::kernel::{lift_to_plane, Point2};
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{scene_shadows, visible_region, AreaView, Options};
use std::collections::BTreeSet;
use std::path::Path;

fn corners(v: &AreaView) -> BTreeSet<[Q; 3]> {
    v.polygons
        .iter()
        .flat_map(|p| std::iter::once(&p.outer).chain(&p.holes))
        .flat_map(|r| r.points.iter().cloned())
        .collect()
}

#[test]
fn area_view_moved_to_equals_visible_region_on_mesh_faces() {
    let scenes: &[&str] = if cfg!(feature = "rug") {
        &["area-triangle.json", "area-box.json"]
    } else {
        &["area-triangle.json"]
    };
    let mut seed: u64 = 0x2545_f491_4f6c_dd1d;
    let mut draw = move || {
        // xorshift: fixed, deterministic
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        Q::from_ratio((seed % 1_000_003) as i64, 1_000_003)
    };
    let mut checked = 0;
    for name in scenes {
        let path = format!("{}/examples/scenes/{name}", env!("CARGO_MANIFEST_DIR"));
        let scene = Scene::load(Path::new(&path)).unwrap();
        let s = scene_shadows(&scene, &Options::default()).unwrap();
        for a in &s.area {
            let Light::Area(light) = &scene.lights[a.light] else {
                panic!("an area light")
            };
            for mesh in &a.meshes {
                let r = &scene.polygons[mesh.receiver];
                for f in &mesh.faces {
                    for pt in face_points(&mesh.arrangement, f.face, 3, &mut draw) {
                        let x = lift_to_plane(&Point2::new(pt), mesh.axis, &r.normal, &r.offset);
                        let fresh = visible_region(&scene, mesh.receiver, &x, light);
                        let moved = f.view.moved_to(&scene, light, &x).unwrap_or_else(|| {
                            panic!(
                                "{name}: face {} at {:?}: not moved",
                                f.face,
                                x.clone().map(|c| RationalBackend::to_f64(&c))
                            )
                        });
                        assert_eq!(moved.fraction, fresh.fraction, "{name}: face {}", f.face);
                        assert_eq!(corners(&moved), corners(&fresh), "{name}: face {}", f.face);
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked > 20, "{checked} points");
}
