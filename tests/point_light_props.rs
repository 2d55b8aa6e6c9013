//! Degenerate families for the point-light pipeline (proptest), each checked against exact ray
//! casting: grid-snapped boxes stacked face to face, touching and coplanar laminae, lights at
//! scene vertices, on edges and in polygon planes.

use crate::common::raycast::{
    check_faces_by_ray_casting, check_map_directions, check_map_faces, Rng,
};
use penumbra::kernel::Point3;
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::{Light, Scene, SceneError};
use penumbra::shadow::{point_light_shadows, Options};
use proptest::prelude::*;

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

/// A column of boxes stacked face to face on a 4x4 lattice cell grid, standing on a floor.
fn stacked(cells: &[(i64, i64, i64)]) -> Vec<(Point3<Q>, Point3<Q>)> {
    let mut height = std::collections::HashMap::new();
    let mut out = Vec::new();
    for &(x, y, h) in cells {
        let z0 = *height.get(&(x, y)).unwrap_or(&0);
        out.push((p(x, y, z0), p(x + 1, y + 1, z0 + h)));
        height.insert((x, y), z0 + h);
    }
    out
}

fn build(
    boxes: &[(Point3<Q>, Point3<Q>)],
    laminae: &[Vec<Point3<Q>>],
    light: Point3<Q>,
) -> Result<Scene, SceneError> {
    let mut b = Scene::builder();
    b.add_lamina(vec![p(-2, -2, 0), p(6, -2, 0), p(6, 6, 0), p(-2, 6, 0)]);
    for (lo, hi) in boxes {
        b.add_box(lo.clone(), hi.clone());
    }
    for l in laminae {
        b.add_lamina(l.clone());
    }
    b.add_light(Light::Point(light));
    b.build()
}

fn check(scene: &Scene, seed: u64) -> Result<(), TestCaseError> {
    let s = point_light_shadows(scene, &Options::default())
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    check_map_faces(scene, &s);
    check_faces_by_ray_casting(scene, &s);
    check_map_directions(scene, &s, &mut Rng(seed), 40);
    Ok(())
}

/// Light positions on purpose degenerate: lattice points (often scene vertices), edge
/// midpoints and points in face planes, as well as generic ones.
fn light_strategy() -> impl Strategy<Value = Point3<Q>> {
    prop_oneof![
        (0i64..5, 0i64..5, 1i64..6).prop_map(|(x, y, z)| p(x, y, z)),
        (0i64..5, 0i64..5, 1i64..6).prop_map(|(x, y, z)| Point3::new([
            Q::from_ratio(2 * x + 1, 2),
            Q::from_i64_exact(y),
            Q::from_i64_exact(z)
        ])),
        (-3i64..8, -3i64..8, 3i64..9, 1i64..7).prop_map(|(x, y, z, d)| Point3::new([
            Q::from_ratio(x, d),
            Q::from_ratio(y, d + 1),
            Q::from_ratio(z * 7, 5)
        ])),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

    #[test]
    fn stacked_boxes_on_a_grid(
        cells in prop::collection::vec((0i64..3, 0i64..3, 1i64..3), 1..4),
        light in light_strategy(),
        seed in any::<u64>(),
    ) {
        let boxes = stacked(&cells);
        match build(&boxes, &[], light) {
            Ok(scene) => check(&scene, seed)?,
            // A lattice light inside a box is refused by validation (typed error), fine.
            Err(SceneError::LightInsideSolid { .. }) => {}
            Err(e) => return Err(TestCaseError::fail(format!("unexpected {e}"))),
        }
    }

    #[test]
    fn touching_and_coplanar_laminae(
        quads in prop::collection::vec((0i64..4, 0i64..4, 1i64..3, 1i64..3, 1i64..4), 1..4),
        light in light_strategy(),
        seed in any::<u64>(),
    ) {
        // Horizontal laminae on lattice heights: coplanar ones overlap or touch.
        let laminae: Vec<Vec<Point3<Q>>> = quads
            .iter()
            .map(|&(x, y, w, h, z)| vec![p(x, y, z), p(x + w, y, z), p(x + w, y + h, z), p(x, y + h, z)])
            .collect();
        match build(&[], &laminae, light) {
            Ok(scene) => check(&scene, seed)?,
            Err(SceneError::Interpenetrating { .. }) => {}
            Err(e) => return Err(TestCaseError::fail(format!("unexpected {e}"))),
        }
    }
}

/// Found by CI (pure-Rust backend, 64 cases): two boxes stacked side by side, the light at the
/// middle of their common top edge. The floor's one face has its sample point at `(2, 2, 0)`,
/// from which the segment to the light runs inside the boxes' common face `y = 2`: on the
/// boundary of each box, inside the pile (its midpoint `(7/4, 2, 1/2)` has box `[1,2]×[1,2]`
/// on one side and box `[1,2]×[2,3]` on the other), so the point is dark. The oracle once
/// tested each box alone and called it lit.
#[test]
fn light_on_the_common_edge_of_side_by_side_boxes() {
    use crate::common::raycast::blocked;
    let light = Point3::new([
        Q::from_ratio(3, 2),
        Q::from_i64_exact(2),
        Q::from_i64_exact(1),
    ]);
    let x = [2, 2, 0].map(Q::from_i64_exact);
    let pile = build(&stacked(&[(1, 2, 1), (1, 1, 1)]), &[], light.clone()).unwrap();
    assert!(blocked(&pile, &x, light.coords()));
    // One box alone: the segment grazes its face `y = 2`, nothing is on the other side.
    let alone = build(&stacked(&[(1, 1, 1)]), &[], light.clone()).unwrap();
    assert!(!blocked(&alone, &x, light.coords()));
    check(&pile, 0).unwrap();
    check(&alone, 0).unwrap();
}

/// Three thin strips over a floor, each passing over the next at one crossing and under the
/// previous at the other (cyclic overlap), with lattice-random shapes and lights.
fn strips(t: [(i64, i64); 3], light: Point3<Q>) -> Result<Scene, SceneError> {
    let q = |v: i64, d: i64| Q::from_ratio(v, d);
    let mut b = Scene::builder();
    b.add_lamina(vec![
        p(-20, -20, 0),
        p(30, -20, 0),
        p(30, 30, 0),
        p(-20, 30, 0),
    ]);
    for k in 0..3 {
        let (a, c) = (t[k], t[(k + 1) % 3]);
        let u = (c.0 - a.0, c.1 - a.1);
        // Width 1/20 of the length, from 1/5 before a to 1/5 past c, falling from z = 2 to 1.
        let at = |s: Q, side: i64| {
            let z = Q::from_i64_exact(2) - (s.clone() + q(1, 5)) / q(7, 5);
            Point3::new([
                Q::from_i64_exact(a.0) + s.clone() * Q::from_i64_exact(u.0) - q(side * u.1, 20),
                Q::from_i64_exact(a.1) + s * Q::from_i64_exact(u.1) + q(side * u.0, 20),
                z,
            ])
        };
        b.add_lamina(vec![
            at(q(-1, 5), -1),
            at(q(6, 5), -1),
            at(q(6, 5), 1),
            at(q(-1, 5), 1),
        ]);
    }
    b.add_light(Light::Point(light));
    b.build()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    #[test]
    fn cyclic_overlap_triples(
        a in (0i64..3, 0i64..3),
        b in (6i64..10, 0i64..3),
        c in (2i64..7, 6i64..10),
        light in (-2i64..10, -2i64..10, 6i64..14),
        seed in any::<u64>(),
    ) {
        let l = p(light.0, light.1, light.2);
        match strips([a, b, c], l) {
            Ok(scene) => check(&scene, seed)?,
            // Strips of a degenerate (thin) triangle may cross at equal heights.
            Err(SceneError::Interpenetrating { .. }) => {}
            Err(e) => return Err(TestCaseError::fail(format!("unexpected {e}"))),
        }
    }
}
