//! Fuzzes the linear-light pipeline on small lattice scenes built from the bytes, degenerate on
//! purpose: the pipeline targets' floor and lattice solids (stacked, touching, laminae), a
//! linear light between two half-lattice points (along edges, in face planes, ending on
//! polygons, crossing face planes).
//!
//! Scenes that fail validation are skipped (a typed error). Otherwise asserts: no panic and no
//! internal inconsistency from `linear_light_shadows` or the receivers' arrangements; and every
//! contact edge (`shadow::contact`: a scene edge lying on a receiver, where some light point sees
//! it) separates — receiver points just beside the middle of its extent, on its two sides, see
//! different parts of the light by the test suite's exact ray-casting oracle
//! (`tests/common/backproj.rs`).
#![no_main]

// The test suite's exact oracles, shared rather than copied (`backproj` uses `raycast`).
#[path = "../../tests/common/raycast.rs"]
mod raycast;

#[path = "../../tests/common/backproj.rs"]
mod backproj;

#[path = "../common/bytes.rs"]
mod bytes;

#[path = "../common/lattice.rs"]
mod lattice;

#[path = "../common/linear_scene.rs"]
mod linear_scene;

use bytes::Bytes;
use libfuzzer_sys::fuzz_target;
use penumbra::kernel::{point_in_polygon_3d, vec3, Containment, Point3};
use penumbra::num::{ExactRing, RationalBackend, Q};
use penumbra::shadow::{scene_shadows, Options, ShadowError};
use penumbra::visibility::rational_between;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data, 0);
    let Some((builder, la, lb)) = linear_scene::floor_solids_linear_light(&mut b) else {
        return;
    };
    let Ok(scene) = builder.build() else {
        return;
    };
    let opts = Options {
        threads: Some(1),
        ..Default::default()
    };
    // the light's edges and the receivers' arrangements holding them
    let all = match scene_shadows(&scene, &opts) {
        Ok(s) => s,
        Err(ShadowError::Inconsistent(m)) => panic!("internal inconsistency: {m}"),
        Err(_) => return,
    };
    for r in &all.receivers {
        assert!(r.failure.is_none(), "receiver {}: {:?}", r.polygon, r.failure);
    }
    let s = &all.linear[0];
    let (a, l) = (la.coords(), lb.coords());
    for c in &s.contact {
        let mu = rational_between(&c.range[0], &c.range[1]);
        let ed = &scene.edges[c.edge];
        let (o, e) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
        let d = vec3::sub(e, o);
        let x: [Q; 3] = std::array::from_fn(|k| o[k].clone() + mu.clone() * d[k].clone());
        let poly = &scene.polygons[c.receiver];
        let w = vec3::cross(&poly.normal, &d);
        let m = w
            .iter()
            .map(|c| {
                if c.exact_sign() == penumbra::num::Sign::Negative {
                    -c.clone()
                } else {
                    c.clone()
                }
            })
            .fold(Q::from_i64_exact(0), |acc, c| if c > acc { c } else { acc });
        let delta = Q::from_ratio(1, 1000) / m;
        let side = |sg: i64| -> [Q; 3] {
            let f = delta.clone() * Q::from_i64_exact(sg);
            std::array::from_fn(|k| x[k].clone() + f.clone() * w[k].clone())
        };
        let (x1, x2) = (side(1), side(-1));
        let pts: Vec<&Point3<Q>> = scene.polygon_points(c.receiver).collect();
        let inside = |x: &[Q; 3]| point_in_polygon_3d(x, &pts, &poly.normal) == Containment::Inside;
        if !inside(&x1) || !inside(&x2) {
            continue; // a contact edge along the receiver's own boundary
        }
        let (b1, b2) = (
            backproj::backprojection(&scene, &x1, a, l),
            backproj::backprojection(&scene, &x2, a, l),
        );
        assert_ne!(
            b1, b2,
            "contact edge {} on polygon {} separates nothing",
            c.edge, c.receiver
        );
    }
});
