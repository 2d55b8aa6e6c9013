//! Fuzzes the point-light pipeline on small lattice scenes built from the bytes, degenerate on
//! purpose: a floor lamina, 1–3 axis-aligned boxes on integer coordinates (stacked, touching),
//! horizontal or vertical laminae, 1–2 point lights at lattice or half-lattice points (at
//! vertices, on edges, in face planes).
//!
//! Scenes that fail validation are skipped (a typed error). Otherwise asserts: no panic; no
//! internal inconsistency; every receiver arrangement's planar map validates; every
//! visibility map satisfies `V − E + F = 1 + C`; and for three faces of every receiver, the
//! face's `lights_seen` equals exact ray casting at its sample point (`tests/common/raycast.rs`).
#![no_main]

// The test suite's exact ray-casting oracle, shared rather than copied.
#[path = "../../tests/common/raycast.rs"]
mod raycast;

#[path = "../common/bytes.rs"]
mod bytes;

#[path = "../common/lattice.rs"]
mod lattice;

use bytes::Bytes;
use libfuzzer_sys::fuzz_target;
use penumbra::kernel::Point3;
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{point_light_shadows, Options, ShadowError};
use penumbra::visibility::VisibilityError;

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data, 0);
    let mut builder = Scene::builder();
    builder.add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)]);
    lattice::add_solids(&mut b, &mut builder);
    let n_lights = b.int(1, 2);
    for _ in 0..n_lights {
        // half-lattice points: x, y in [-3, 3], z in [1/2, 5]
        let c = [b.int(-6, 6), b.int(-6, 6), b.int(1, 10)].map(|v| Q::from_ratio(v, 2));
        builder.add_light(Light::Point(Point3::new(c)));
    }
    let Ok(scene) = builder.build() else {
        return;
    };
    let shadows = match point_light_shadows(
        &scene,
        &Options {
            threads: Some(1),
            ..Default::default()
        },
    ) {
        Ok(s) => s,
        Err(
            e @ (ShadowError::Inconsistent(_)
            | ShadowError::Visibility(VisibilityError::Inconsistent(_))),
        ) => {
            panic!("internal inconsistency: {e}")
        }
        Err(_) => return,
    };
    for ra in &shadows.receivers {
        let arr = ra.arrangement.segments().expect("point lights: segments");
        if let Err(e) = arr.map().validate() {
            panic!("receiver {}: planar map invalid: {e:?}", ra.polygon);
        }
    }
    for l in &shadows.lights {
        let m = &l.map;
        let (v, e, f) = (
            m.vertices.len() as i64,
            m.edges.len() as i64,
            m.faces.len() as i64,
        );
        assert_eq!(
            v - e + f,
            1 + m.components as i64,
            "light {}: Euler's formula fails",
            l.index
        );
    }
    for ra in &shadows.receivers {
        let n = ra.faces.len();
        let mut picks = vec![0, n / 2, n.saturating_sub(1)];
        picks.dedup();
        for i in picks.into_iter().filter(|&i| i < n) {
            let face = &ra.faces[i];
            let x = ra.sample_point(&scene, i);
            for l in &shadows.lights {
                let expect = raycast::lit(&scene, ra.polygon, &x, &l.eye);
                let got = face.lights_seen.contains(&l.index);
                assert_eq!(
                    got, expect,
                    "receiver {} (solid {} face {}), face {}, light {}: label {got}, ray casting {expect}",
                    ra.polygon, scene.polygons[ra.polygon].solid, scene.polygons[ra.polygon].face, face.face, l.index
                );
            }
        }
    }
});
