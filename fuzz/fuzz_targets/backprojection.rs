//! Fuzzes `shadow::visible_parts` (what part of a linear light a point sees) on small lattice
//! scenes built from the bytes, degenerate on purpose: the pipeline targets' floor and lattice
//! solids, a linear light between two half-lattice points (along edges, in face planes,
//! touching solids), and a half-lattice point strictly inside one of the polygons (on shadow
//! edges, at the feet of faces, under boxes).
//!
//! Scenes that fail validation are skipped (a typed error). Otherwise asserts: no panic (GMP
//! aborts on a division by zero); the parts are ordered, disjoint and inside `[0, 1]`; and they
//! equal the test suite's ray-casting oracle (`tests/common/backproj.rs`, cut to the light
//! in front of the receiver's plane) exactly, except where
//! the two definitions part on purpose — an edge lying in the plane of the point and the light,
//! which blocks for the oracle only (then ours must contain the oracle's parts).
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
use penumbra::shadow::visible_parts;

use linear_scene::half;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data, 0);
    let Some((builder, la, lb)) = linear_scene::floor_solids_linear_light(&mut b) else {
        return;
    };
    let Ok(scene) = builder.build() else {
        return;
    };
    // a half-lattice point strictly inside a polygon: the polygons are axis-aligned here
    let r = b.next() as usize % scene.polygons.len();
    let poly = &scene.polygons[r];
    let pts: Vec<&Point3<Q>> = scene.polygon_points(r).collect();
    let x: [Q; 3] = std::array::from_fn(|k| {
        if poly.normal[k].is_zero() {
            half(&mut b, -4, 4)
        } else {
            poly.offset.clone() / poly.normal[k].clone() // the plane's coordinate
        }
    });
    let axes = poly.normal.iter().filter(|c| !c.is_zero()).count();
    if axes != 1 || point_in_polygon_3d(&x, &pts, &poly.normal) != Containment::Inside {
        return;
    }
    let (a, l) = (la.coords(), lb.coords());
    if vec3::cross(&vec3::sub(a, &x), &vec3::sub(l, &x))
        .iter()
        .all(|c| c.is_zero())
    {
        return; // on the light's line
    }
    let ours: Vec<(Q, Q)> = visible_parts(&scene, r, &x, a, l)
        .into_iter()
        .map(|v| (v.from, v.to))
        .collect();
    let (zero, one) = (Q::from_i64_exact(0), Q::from_i64_exact(1));
    for (i, (u, v)) in ours.iter().enumerate() {
        assert!(
            zero <= *u && u < v && *v <= one,
            "part {i} out of order: {ours:?}"
        );
        if i > 0 {
            assert!(
                ours[i - 1].1 < *u,
                "parts {} and {i} touch or overlap",
                i - 1
            );
        }
    }
    let seen: Vec<(Q, Q)> = backproj::backprojection_parts(&scene, &x, a, l)
        .into_iter()
        .map(|(u, v)| (u.0, v.0))
        .collect();
    // the oracle is a point's visibility; a receiver also gets nothing from behind its plane
    let oracle = backproj::in_front_of(&scene, r, a, l, &seen);
    if ours != oracle {
        assert!(
            backproj::grazes(&scene, &x, a, l) && backproj::covers(&ours, &oracle),
            "polygon {r}, x = {:?}: ours {:?}, oracle {:?}",
            x.clone().map(|c| c.to_f64()),
            ours.iter()
                .map(|(u, v)| (u.to_f64(), v.to_f64()))
                .collect::<Vec<_>>(),
            oracle
                .iter()
                .map(|(u, v)| (u.to_f64(), v.to_f64()))
                .collect::<Vec<_>>()
        );
    }
});
