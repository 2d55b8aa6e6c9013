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

/// `Scene::planes_holding_edges` (grouped by plane direction, its dot products filtered in
/// intervals) equals `edge_in_plane` for every edge and polygon, in the filtered and the exact
/// mode: on the box-stack grid N = 2 (tilted cubes with decimal coordinates whose triangulated
/// faces are not exactly coplanar; translated copies put edges in other copies' planes) and on
/// generic rational scenes; the filter decides most of the grid's pairs.
#[test]
fn planes_holding_edges_is_edge_in_plane() {
    use penumbra::num::filter::{self, Arithmetic, Pred};
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let mut scenes: Vec<Scene> = Vec::new();
    if let Ok(text) = std::fs::read_to_string(BOX_STACK) {
        scenes.push(grid(&text, 2, false).build().unwrap());
    } else {
        eprintln!("box stack skipped: {BOX_STACK} not present");
    }
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]),
    );
    let drawn = crate::common::scenes::generic_draws(&mut runner, 4, 50, |_| true);
    scenes.extend(drawn.into_iter().map(|(_, s)| s));
    assert!(scenes.len() >= 4);
    let (mut held, mut decided) = (0, 0);
    for (k, scene) in scenes.iter().enumerate() {
        filter::take();
        let fast = scene.planes_holding_edges();
        let st = filter::take();
        let exact = filter::with_arithmetic(Arithmetic::Exact, || scene.planes_holding_edges());
        assert_eq!(fast, exact, "scene {k}: filtered and exact modes");
        for (e, ps) in fast.iter().enumerate() {
            let direct: Vec<usize> = (0..scene.polygons.len())
                .filter(|&p| scene.edge_in_plane(e, p))
                .collect();
            assert_eq!(*ps, direct, "scene {k}, edge {e}");
            held += ps.len();
        }
        decided += st.filtered(Pred::Facing);
        // a vertex on a plane needs the exact test; on the grid few are
        if k == 0 && scenes.len() > 4 {
            assert!(
                st.filtered(Pred::Facing) > 10 * st.exact(Pred::Facing),
                "the grid: the filter decides most pairs ({st:?})"
            );
        }
    }
    assert!(held > 0 && decided > 0);
}
