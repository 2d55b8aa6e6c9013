//! The box-stack benchmark grid (testdata README): N x N copies of the box stack, copy (i, j)
//! rotated about y by ((67 i + 79 j) mod 4) quarter turns (exact) and translated by
//! (10 i, 0, 10 j). Copies are 10 apart and each fits in |x|, |z| <= 4.5, so no two copies
//! touch: the scene must validate, with 4 N² solids and 48 N² faces. `PENUMBRA_GRID_N` sets N
//! (default 3).

use penumbra::kernel::Point3;
use penumbra::num::Q;
use penumbra::scene::grid::{add_box_stack_grid, read_obj};
use penumbra::scene::{Scene, SceneBuilder, SceneError};

const BOX_STACK: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../shared/testdata/discontinuitymesh/box-stack.obj"
);

/// The grid (`penumbra::scene::grid`), optionally with the last copy moved onto the first.
fn grid(text: &str, n: usize, last_onto_first: bool) -> SceneBuilder {
    let (vs, fs) = read_obj(text, BOX_STACK).unwrap();
    let mut b = Scene::builder();
    add_box_stack_grid(&mut b, &vs, &fs, n);
    if last_onto_first && n > 1 {
        // One more copy, turned a quarter, at the first copy's place.
        let turned: Vec<Point3<Q>> = vs
            .iter()
            .map(|v| {
                let [x, y, z] = v.coords();
                Point3::new([z.clone(), y.clone(), -x.clone()])
            })
            .collect();
        b.add_mesh(turned, fs);
    }
    b
}

#[test]
fn box_stack_grid_validates() {
    let Ok(text) = std::fs::read_to_string(BOX_STACK) else {
        eprintln!("skipping: {BOX_STACK} not present");
        return;
    };
    let n: usize = std::env::var("PENUMBRA_GRID_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let b = grid(&text, n, false);
    let t = std::time::Instant::now();
    let s = b.build().unwrap();
    eprintln!(
        "grid {n}: {} faces validated in {:?}",
        s.polygons.len(),
        t.elapsed()
    );
    assert_eq!(s.solids.len(), 4 * n * n);
    assert_eq!(s.polygons.len(), 48 * n * n);
    if n > 1 {
        // the last copy moved onto the first (with another rotation) interpenetrates it
        let r = grid(&text, n, true).build();
        assert!(
            matches!(r, Err(SceneError::Interpenetrating { .. })),
            "{:?}",
            r.err()
        );
    }
}
