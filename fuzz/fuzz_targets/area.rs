//! Fuzzes the area lights: `shadow::visible_region` and `shadow::area_mesh` on small lattice
//! scenes built from the bytes, degenerate on purpose — the floor and 1–3 lattice solids
//! (`lattice`), an area light on half-lattice points (a triangle or a quadrilateral, in any
//! plane: touching solids, in face planes, crossing laminae, facing either way) and a
//! half-lattice point strictly inside an axis-aligned polygon.
//!
//! Scenes that fail validation are skipped (a typed error). Otherwise asserts: no panic; the
//! fraction in `[0, 1]`; at light points chosen from the bytes (strictly inside the light, not
//! on a ring of the region) inside the region exactly when the test suite's ray-casting oracle
//! (`tests/common/raycast.rs`) finds the segment unblocked and the light point in front of
//! the receiver and the point in front of the light; and the receiver's mesh builds, its faces'
//! sample points inside the receiver, every kept edge between different views, the point's
//! face seeing the light as the point does.
#![no_main]

#[path = "../../tests/common/raycast.rs"]
mod raycast;

// only its `in_region`
#[allow(dead_code)]
#[path = "../../tests/common/area.rs"]
mod area;

#[path = "../common/bytes.rs"]
mod bytes;

#[path = "../common/lattice.rs"]
mod lattice;

// only its `half`
#[allow(dead_code)]
#[path = "../common/linear_scene.rs"]
mod linear_scene;

use area::in_region;
use bytes::Bytes;
use libfuzzer_sys::fuzz_target;
use penumbra::kernel::{drop_axis, newell_normal, point_in_polygon_3d, vec3, Containment, Point3};
use penumbra::num::{ExactRing, RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{area_mesh, view_signature, visible_region};

use linear_scene::half;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data, 0);
    let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    let mut builder = Scene::builder();
    builder.add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)]);
    lattice::add_solids(&mut b, &mut builder);
    let n = 3 + (b.next() % 2) as usize;
    let light: Vec<Point3<Q>> = (0..n)
        .map(|_| Point3::new([half(&mut b, -3, 3), half(&mut b, -3, 3), half(&mut b, 0, 5)]))
        .collect();
    builder.add_light(Light::Area(light.clone()));
    let Ok(scene) = builder.build() else {
        return;
    };
    let r = b.next() as usize % scene.polygons.len();
    let poly = &scene.polygons[r];
    let pts: Vec<&Point3<Q>> = scene.polygon_points(r).collect();
    let x: [Q; 3] = std::array::from_fn(|k| {
        if poly.normal[k].is_zero() {
            half(&mut b, -4, 4)
        } else {
            poly.offset.clone() / poly.normal[k].clone()
        }
    });
    let axes = poly.normal.iter().filter(|c| !c.is_zero()).count();
    if axes != 1 || point_in_polygon_3d(&x, &pts, &poly.normal) != Containment::Inside {
        return;
    }
    let view = visible_region(&scene, r, &x, &light);
    let (zero, one) = (Q::from_i64_exact(0), Q::from_i64_exact(1));
    assert!(view.fraction >= zero && view.fraction <= one, "{}", view.fraction);
    let refs: Vec<&Point3<Q>> = light.iter().collect();
    let nl = newell_normal(&refs);
    let in_front = vec3::dot(&nl, &x) > vec3::dot(&nl, light[0].coords());
    for _ in 0..4 {
        // a strictly interior point of a convex light (a triangle: always; a quadrilateral
        // only when convex, so the fan's weights stay positive there: checked by the region
        // test itself, which needs the point inside the light)
        let w: Vec<i64> = (0..n).map(|_| 1 + b.next() as i64).collect();
        let total: i64 = w.iter().sum();
        let l: [Q; 3] = std::array::from_fn(|k| {
            let mut s = zero.clone();
            for (wi, v) in w.iter().zip(&light) {
                s += Q::from_i64_exact(*wi) * v.coords()[k].clone();
            }
            s / Q::from_i64_exact(total)
        });
        if point_in_polygon_3d(&l, &refs, &nl) != Containment::Inside {
            continue;
        }
        let Some(ours) = in_region(&view, &l, &nl) else {
            continue;
        };
        if poly.signed_offset(&l).is_zero() {
            continue;
        }
        let oracle = in_front
            && poly.signed_offset(&l) > zero
            && !raycast::blocked(&scene, &x, &l);
        assert_eq!(ours, oracle, "light point {:?}", l.clone().map(|c| c.to_f64()));
    }
    // the receiver's mesh (small scenes: brute force is fine): its faces' sample points lie
    // inside the receiver, and two faces across a kept edge see the light differently
    let mesh = area_mesh(&scene, &light, r);
    for f in &mesh.faces {
        assert_eq!(point_in_polygon_3d(&f.sample_point, &pts, &poly.normal), Containment::Inside);
    }
    // the point's face sees the light as the point does (unless the point is on an edge)
    if let Some(f) = mesh.face_at(drop_axis(&x, mesh.axis).coords()) {
        assert_eq!(view_signature(&f.view), view_signature(&view), "the point's face");
    }
    let sig: std::collections::HashMap<usize, _> =
        mesh.faces.iter().map(|f| (f.face, view_signature(&f.view))).collect();
    for e in 0..mesh.arrangement.num_edges() {
        let (f, g) = mesh.arrangement.edge_faces(e);
        if let (Some(a), Some(c)) = (sig.get(&f), sig.get(&g)) {
            assert_ne!(a, c, "edge {e} between faces that see the light alike");
        }
    }
});
