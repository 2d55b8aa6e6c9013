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
//! (`tests/common/backproj.rs`, `contact_separates_at`), or, when the middle is an isolated
//! point where the lit side's view degenerates, just beside the middles of its two halves.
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
use penumbra::num::Surd;
use penumbra::shadow::{scene_shadows, Options, ShadowError};
use penumbra::visibility::rational_between;

fuzz_target!(|data: &[u8]| {
    let mut b = Bytes(data, 0);
    let Some((builder, _, _)) = linear_scene::floor_solids_linear_light(&mut b) else {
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
        assert!(
            r.failure.is_none(),
            "receiver {}: {:?}",
            r.polygon,
            r.failure
        );
    }
    for c in &all.linear[0].contact {
        let mid = rational_between(&c.range[0], &c.range[1]);
        if backproj::contact_separates_at(&scene, c, &mid) != Some(false) {
            continue;
        }
        // The midpoint may be an isolated point where the lit side's view degenerates (it sees
        // only grazing points of the light: `tests/fuzz_regressions.rs`,
        // `linear_contact_edge_degenerate_at_its_midpoint`): then both halves separate.
        let m = Surd::rational(mid);
        for (lo, hi) in [(&c.range[0], &m), (&m, &c.range[1])] {
            assert_ne!(
                backproj::contact_separates_at(&scene, c, &rational_between(lo, hi)),
                Some(false),
                "contact edge {} on polygon {} separates nothing at its midpoint nor at that of \
                 one of its halves",
                c.edge,
                c.receiver
            );
        }
    }
});
