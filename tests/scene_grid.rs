//! The box-stack benchmark grid (testdata README): N x N copies of the box stack, copy (i, j)
//! rotated about y by ((67 i + 79 j) mod 4) quarter turns (exact) and translated by
//! (10 i, 0, 10 j). Copies are 10 apart and each fits in |x|, |z| <= 4.5, so no two copies
//! touch: the scene must validate, with 4 N² solids and 48 N² faces. `PENUMBRA_GRID_N` sets N
//! (default 3).

use penumbra::kernel::Point3;
use penumbra::num::{parse_rational, RationalBackend, Q};
use penumbra::scene::{Scene, SceneError};

const BOX_STACK: &str = "/work/shared/testdata/discontinuitymesh/box-stack.obj";

fn grid(text: &str, n: usize, last_onto_first: bool) -> (Vec<Point3<Q>>, Vec<Vec<usize>>) {
    let verts: Vec<[Q; 3]> = text
        .lines()
        .filter_map(|l| l.strip_prefix("v "))
        .map(|l| {
            let t: Vec<Q> = l
                .split_whitespace()
                .map(|s| parse_rational::<Q>(s).unwrap())
                .collect();
            [t[0].clone(), t[1].clone(), t[2].clone()]
        })
        .collect();
    let faces: Vec<Vec<usize>> = text
        .lines()
        .filter_map(|l| l.strip_prefix("f "))
        .map(|f| {
            f.split_whitespace()
                .map(|t| t.split('/').next().unwrap().parse::<usize>().unwrap() - 1)
                .collect()
        })
        .collect();
    let (mut vs, mut fs) = (Vec::new(), Vec::new());
    for i in 0..n {
        for j in 0..n {
            let base = vs.len();
            let r = (67 * i + 79 * j) % 4;
            let (ti, tj) = if last_onto_first && i == n - 1 && j == n - 1 {
                (0, 0)
            } else {
                (i, j)
            };
            for [x, y, z] in &verts {
                let (rx, rz) = match r {
                    0 => (x.clone(), z.clone()),
                    1 => (z.clone(), -x.clone()),
                    2 => (-x.clone(), -z.clone()),
                    _ => (-z.clone(), x.clone()),
                };
                vs.push(Point3::new([
                    rx + Q::from_i64_exact(10 * ti as i64),
                    y.clone(),
                    rz + Q::from_i64_exact(10 * tj as i64),
                ]));
            }
            fs.extend(
                faces
                    .iter()
                    .map(|f| f.iter().map(|k| k + base).collect::<Vec<_>>()),
            );
        }
    }
    (vs, fs)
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
    let (vs, fs) = grid(&text, n, false);
    let t = std::time::Instant::now();
    let s = Scene::builder().add_mesh(vs, fs).build().unwrap();
    eprintln!(
        "grid {n}: {} faces validated in {:?}",
        s.polygons.len(),
        t.elapsed()
    );
    assert_eq!(s.solids.len(), 4 * n * n);
    assert_eq!(s.polygons.len(), 48 * n * n);
    if n > 1 {
        // the last copy moved onto the first (with another rotation) interpenetrates it
        let (vs, fs) = grid(&text, n, true);
        let r = Scene::builder().add_mesh(vs, fs).build();
        assert!(
            matches!(r, Err(SceneError::Interpenetrating { .. })),
            "{:?}",
            r.err()
        );
    }
}
