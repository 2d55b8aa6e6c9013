//! Fuzzes the whole pipeline (point and linear lights) in the uncertified plain-f64 mode on
//! small scenes whose coordinates are decimals n/10 — not doubles, so plain f64 goes wrong
//! on them often (`docs/bench/accuracy.md`): a floor lamina, 1–3 boxes on the decimal
//! lattice (touching, stacked), one point light and at times one linear light (along box
//! edges, through vertices).
//!
//! The f64 mode promises no right answer, only an end: asserts that it returns `Ok` or
//! `ShadowError::F64Inconsistent` — no panic escapes, no other error, no endless loop
//! (libFuzzer's `-timeout` reports a hang). And the filtered default on the same scene
//! never reports an internal inconsistency.
#![no_main]

#[path = "../common/bytes.rs"]
mod bytes;

use bytes::Bytes;
use libfuzzer_sys::fuzz_target;
use penumbra::kernel::Point3;
use penumbra::num::filter::{self, Arithmetic};
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{scene_shadows, Options, ShadowError};
use penumbra::visibility::VisibilityError;
use std::sync::Once;

/// The point `(x, y, z) / 10`.
fn dec(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::new([x, y, z].map(|v| Q::from_ratio(v, 10)))
}

static QUIET_F64: Once = Once::new();

fuzz_target!(|data: &[u8]| {
    // The f64 mode's expected panics (caught by the pipeline) must not reach libFuzzer's
    // aborting hook; every other panic still does.
    QUIET_F64.call_once(|| {
        let fuzzer_hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !filter::plain_f64() {
                fuzzer_hook(info);
            }
        }));
    });
    let mut b = Bytes(data, 0);
    let mut builder = Scene::builder();
    builder.add_lamina(vec![
        dec(-40, -40, 0),
        dec(40, -40, 0),
        dec(40, 40, 0),
        dec(-40, 40, 0),
    ]);
    let n = b.int(1, 3);
    let mut corners = Vec::new();
    for _ in 0..n {
        let (x, y, z) = (b.int(-20, 10), b.int(-20, 10), 10 * b.int(0, 2));
        let (dx, dy, dz) = (b.int(1, 20), b.int(1, 20), 10 * b.int(1, 2));
        builder.add_box(dec(x, y, z), dec(x + dx, y + dy, z + dz));
        corners.push([x, y, z + dz, dx, dy]);
    }
    let c = [b.int(-30, 30), b.int(-30, 30), b.int(10, 60)];
    builder.add_light(Light::Point(dec(c[0], c[1], c[2])));
    if b.next() % 2 == 1 {
        let [x, y, top, dx, dy] = corners[b.int(0, n - 1) as usize];
        let h = top + b.int(0, 10);
        let (a, z) = match b.next() % 3 {
            // along the box's top edge (h = top) or above it
            0 => ([x, y, h], [x + dx, y, h]),
            // through the top vertex, diagonally
            1 => ([x - dx, y - dy, h], [x + dx, y + dy, h]),
            // across the box, sloping down through a face plane
            _ => ([x - 5, y + dy / 2, h + 5], [x + dx + 5, y + dy / 2, h - 5]),
        };
        builder.add_light(Light::Linear([
            dec(a[0], a[1], a[2]),
            dec(z[0], z[1], z[2]),
        ]));
    }
    let Ok(scene) = builder.build() else {
        return;
    };
    let run = |arithmetic| {
        let opts = Options {
            threads: Some(1),
            arithmetic,
            ..Default::default()
        };
        filter::with_arithmetic(arithmetic, || scene_shadows(&scene, &opts))
    };
    match run(Arithmetic::F64) {
        Ok(_) | Err(ShadowError::F64Inconsistent(_)) => {}
        Err(e) => panic!("f64 mode: an error other than F64Inconsistent: {e}"),
    }
    match run(Arithmetic::Filtered) {
        Err(
            e @ (ShadowError::Inconsistent(_)
            | ShadowError::Visibility(VisibilityError::Inconsistent(_))),
        ) => panic!("filtered mode: internal inconsistency: {e}"),
        _ => {}
    }
});
