//! `shadow::visible_region` (what part of an area light a point sees: polygons clipped to the
//! pyramid over the light, projected onto its plane, arranged) against the independent
//! ray-casting oracle (`common::raycast::blocked`): at random interior points of the light,
//! inside the returned region exactly when the segment from the point to the light point is
//! unblocked and the light point is in front of the receiver; and the exact fraction against
//! the area of the returned rings (their Newell normals against the light's). On lattice
//! scenes (boxes touching, stacked, coplanar laminae) at lattice points of the receivers, with
//! lattice lights (touching box tops, in the plane of faces), and on generic rational scenes
//! at generic points, with generic lights; the fraction against the share of random light
//! points ray casting finds unblocked. Plus cases derived by hand.
#![cfg(feature = "proptest")]

use crate::common;
use common::area::in_region;

use penumbra::kernel::{newell_normal, point_in_polygon_3d, vec3, Containment, Point3};
use penumbra::num::{ExactRing, RationalBackend, Q};
use penumbra::scene::Scene;
use penumbra::shadow::{visible_region, AreaDelimiter};
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::TestRunner;

fn q(v: i64) -> Q {
    Q::from_i64_exact(v)
}

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

/// Checks the view from `x` on receiver `r` of `light` at `samples` interior light points
/// (weights from `runner`); returns how many were compared (not on a ring).
fn check_view(
    scene: &Scene,
    r: usize,
    x: &[Q; 3],
    light: &[Point3<Q>],
    runner: &mut TestRunner,
    samples: usize,
    what: &str,
) -> usize {
    let view = visible_region(scene, r, x, light);
    let refs: Vec<&Point3<Q>> = light.iter().collect();
    let n = newell_normal(&refs);
    // the fraction is the rings' area: outer rings counter-clockwise about n, holes clockwise
    let mut sum = q(0);
    for poly in &view.polygons {
        for ring in std::iter::once(&poly.outer).chain(&poly.holes) {
            assert_eq!(ring.points.len(), ring.delimiters.len(), "{what}");
            let ps: Vec<Point3<Q>> = ring.points.iter().map(|c| Point3::new(c.clone())).collect();
            let rr: Vec<&Point3<Q>> = ps.iter().collect();
            sum += vec3::dot(&newell_normal(&rr), &n);
        }
        let ps: Vec<Point3<Q>> = poly
            .outer
            .points
            .iter()
            .map(|c| Point3::new(c.clone()))
            .collect();
        let rr: Vec<&Point3<Q>> = ps.iter().collect();
        assert!(
            vec3::dot(&newell_normal(&rr), &n) > q(0),
            "{what}: outer ring clockwise"
        );
    }
    assert_eq!(
        view.fraction,
        sum / vec3::dot(&n, &n),
        "{what}: fraction is not the rings' area"
    );
    assert!(view.fraction >= q(0) && view.fraction <= q(1), "{what}");
    let in_front = vec3::dot(&n, x) > vec3::dot(&n, light[0].coords());
    let recv = &scene.polygons[r];
    let weights = proptest::collection::vec(1i64..1000, light.len());
    let mut compared = 0;
    for _ in 0..samples {
        let w = weights.new_tree(runner).unwrap().current();
        let total: i64 = w.iter().sum();
        let l: [Q; 3] = [0, 1, 2].map(|k| {
            let mut s = q(0);
            for (wi, v) in w.iter().zip(light) {
                s += q(*wi) * v.coords()[k].clone();
            }
            s / q(total)
        });
        let Some(ours) = in_region(&view, &l, &n) else {
            continue;
        };
        if recv.signed_offset(&l).is_zero() {
            continue; // in the receiver's plane: on the region's boundary
        }
        let oracle =
            in_front && recv.signed_offset(&l) > q(0) && !common::raycast::blocked(scene, x, &l);
        assert_eq!(
            ours,
            oracle,
            "{what}: x = {:?}, light point {:?}, fraction {}",
            x.clone().map(|c| c.to_f64()),
            l.clone().map(|c| c.to_f64()),
            view.fraction
        );
        compared += 1;
    }
    compared
}

/// Half-integer lattice points strictly inside polygon `r` (axis-aligned polygons).
fn lattice_points(scene: &Scene, r: usize) -> Vec<[Q; 3]> {
    let poly = &scene.polygons[r];
    let pts: Vec<_> = scene.polygon_points(r).collect();
    let bound =
        |k: usize, f: fn(f64) -> f64| pts.iter().map(move |p| f(p.coords()[k].to_f64()) as i64);
    let lo: Vec<i64> = (0..3)
        .map(|k| bound(k, f64::floor).min().unwrap())
        .collect();
    let hi: Vec<i64> = (0..3).map(|k| bound(k, f64::ceil).max().unwrap()).collect();
    let mut out = Vec::new();
    for x in 2 * lo[0]..=2 * hi[0] {
        for y in 2 * lo[1]..=2 * hi[1] {
            for z in 2 * lo[2]..=2 * hi[2] {
                let c = [x, y, z].map(|v| Q::from_ratio(v, 2));
                if vec3::dot(&poly.normal, &c) == poly.offset
                    && point_in_polygon_3d(&c, &pts, &poly.normal) == Containment::Inside
                {
                    out.push(c);
                }
            }
        }
    }
    out
}

/// Lattice area lights over the lattice families: axis-aligned rectangles at heights 2..=3
/// facing down (some touching box tops at height 2), and a vertical one facing `+x`.
fn lattice_light() -> impl Strategy<Value = Vec<Point3<Q>>> {
    (
        -3i64..=1,
        -3i64..=1,
        1i64..=3,
        1i64..=3,
        2i64..=3,
        any::<bool>(),
    )
        .prop_map(|(x, y, dx, dy, z, vertical)| {
            if vertical {
                // in the plane x = -4, facing +x (counter-clockwise seen from +x)
                vec![
                    p(-4, y, z - 1),
                    p(-4, y + dy, z - 1),
                    p(-4, y + dy, z + 1),
                    p(-4, y, z + 1),
                ]
            } else {
                // facing down: clockwise seen from above
                vec![
                    p(x, y, z),
                    p(x, y + dy, z),
                    p(x + dx, y + dy, z),
                    p(x + dx, y, z),
                ]
            }
        })
}

fn check_lattice_family(name: &str, family: BoxedStrategy<Scene>, draws: usize) -> usize {
    let mut runner = TestRunner::deterministic();
    let lights = lattice_light();
    let mut compared = 0;
    for case in 0..draws {
        let scene = family.new_tree(&mut runner).unwrap().current();
        let light = lights.new_tree(&mut runner).unwrap().current();
        // the upward faces: the floor's top and every box's top
        let receivers: Vec<usize> = (0..scene.polygons.len())
            .filter(|&r| {
                let n = &scene.polygons[r].normal;
                n[0].is_zero() && n[1].is_zero() && n[2] > q(0)
            })
            .collect();
        for r in receivers {
            let pts = lattice_points(&scene, r);
            // every 7th lattice point: under boxes, on shadow lines, beside faces
            for x in pts.iter().step_by(7) {
                compared += check_view(
                    &scene,
                    r,
                    x,
                    &light,
                    &mut runner,
                    12,
                    &format!("{name} case {case}, receiver {r}"),
                );
            }
        }
    }
    compared
}

#[test]
fn lattice_families_agree_with_ray_casting() {
    let n = check_lattice_family("grid_boxes", penumbra::generators::grid_boxes().boxed(), 6)
        + check_lattice_family(
            "stacked_boxes",
            penumbra::generators::stacked_boxes().boxed(),
            5,
        )
        + check_lattice_family(
            "touching_laminae",
            penumbra::generators::touching_laminae().boxed(),
            5,
        );
    assert!(n > 1500, "{n} light points compared");
}

/// A generic triangle of light above the generic families (`z` in `[8, 12]`), either way round.
fn generic_light() -> impl Strategy<Value = Vec<Point3<Q>>> {
    let pt = || penumbra::generators::generic_point([-4, -4, 6], [4, 4, 12]);
    (pt(), pt(), pt(), any::<bool>()).prop_map(
        |(a, b, c, flip)| {
            if flip {
                vec![a, c, b]
            } else {
                vec![a, b, c]
            }
        },
    )
}

/// A generic point strictly inside polygon `r` (a convex combination of its vertices with
/// positive weights: the generic families' faces are convex).
fn generic_point_in(scene: &Scene, r: usize, runner: &mut TestRunner) -> [Q; 3] {
    let pts: Vec<_> = scene.polygon_points(r).collect();
    let w = proptest::collection::vec(1i64..1000, pts.len())
        .new_tree(runner)
        .unwrap()
        .current();
    let total: i64 = w.iter().sum();
    [0, 1, 2].map(|k| {
        let mut s = q(0);
        for (wi, v) in w.iter().zip(&pts) {
            s += q(*wi) * v.coords()[k].clone();
        }
        s / q(total)
    })
}

#[test]
fn generic_families_agree_with_ray_casting() {
    let mut runner = TestRunner::deterministic();
    let family = penumbra::generators::generic_families();
    let lights = generic_light();
    let (mut compared, mut partial) = (0, 0);
    for case in 0..10 {
        let scene = family.new_tree(&mut runner).unwrap().current();
        let light = lights.new_tree(&mut runner).unwrap().current();
        // the floor's upward face at generic points near the solids (where the penumbrae
        // are), and every third polygon at a generic point of it
        let floor = (0..scene.polygons.len())
            .find(|&r| {
                let pr = &scene.polygons[r];
                pr.offset.is_zero()
                    && pr.normal[0].is_zero()
                    && pr.normal[1].is_zero()
                    && pr.normal[2] > q(0)
            })
            .expect("the wide floor");
        let coord = penumbra::generators::generic_coord(-4, 4);
        let mut points: Vec<(usize, [Q; 3])> = (0..8)
            .map(|_| {
                let (a, b) = (
                    coord.new_tree(&mut runner).unwrap().current(),
                    coord.new_tree(&mut runner).unwrap().current(),
                );
                (floor, [a, b, q(0)])
            })
            .collect();
        for r in (0..scene.polygons.len()).step_by(3) {
            points.push((r, generic_point_in(&scene, r, &mut runner)));
        }
        for (r, x) in points {
            let view = visible_region(&scene, r, &x, &light);
            if view.fraction > q(0) && view.fraction < q(1) {
                partial += 1;
            }
            compared += check_view(
                &scene,
                r,
                &x,
                &light,
                &mut runner,
                10,
                &format!("generic case {case}, receiver {r}"),
            );
        }
    }
    assert!(
        compared > 400 && partial > 5,
        "{compared} compared, {partial} partly lit"
    );
}

/// By hand: a square light `[-2, 2]²` at height 2 facing down, a square blocker
/// `[-1/2, 1/2]²` at height 1 between it and the origin: the blocker's shadow on the light's
/// plane from the origin is `[-1, 1]²` (scaled by 2), so the origin sees the light minus a
/// central square: one polygon with one hole, fraction `1 − 4/16 = 3/4`, the hole's four
/// edges delimited by the blocker's four edges, the outer ring's by the light's.
#[test]
fn a_central_blocker_makes_a_hole() {
    let mut b = Scene::builder();
    b.add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)]);
    let h = |v: i64| Q::from_ratio(v, 2);
    let pt = |x: Q, y: Q, z: i64| Point3::new([x, y, q(z)]);
    b.add_lamina(vec![
        pt(h(-1), h(-1), 1),
        pt(h(1), h(-1), 1),
        pt(h(1), h(1), 1),
        pt(h(-1), h(1), 1),
    ]);
    let scene = b.build().unwrap();
    let light = vec![p(-2, -2, 2), p(-2, 2, 2), p(2, 2, 2), p(2, -2, 2)];
    let view = visible_region(&scene, 0, &[q(0), q(0), q(0)], &light);
    assert_eq!(view.fraction, Q::from_ratio(3, 4));
    assert_eq!(view.polygons.len(), 1);
    let poly = &view.polygons[0];
    assert_eq!(poly.outer.points.len(), 4);
    assert!(poly
        .outer
        .delimiters
        .iter()
        .all(|d| matches!(d, AreaDelimiter::LightEdge(_))));
    assert_eq!(poly.holes.len(), 1);
    let hole = &poly.holes[0];
    let mut corners = hole.points.clone();
    corners.sort();
    assert_eq!(
        corners,
        vec![
            [q(-1), q(-1), q(2)],
            [q(-1), q(1), q(2)],
            [q(1), q(-1), q(2)],
            [q(1), q(1), q(2)]
        ]
    );
    // the blocker lamina's upward face and downward face both cast each edge
    assert!(hole
        .delimiters
        .iter()
        .all(|d| matches!(d, AreaDelimiter::Edges(e) if !e.is_empty())));
    let mut ds = hole.delimiters.clone();
    ds.sort();
    ds.dedup();
    assert_eq!(ds.len(), 4, "four different edges: {ds:?}");
    // from beside the light's plane or behind it: nothing
    assert!(visible_region(&scene, 0, &[q(0), q(0), q(3)], &light)
        .polygons
        .is_empty());
}

/// By hand: a wall `x = 0` facing `+x` as the receiver, at its point `(0, 0, 1)`; a light
/// square `[-1, 3] × [-2, 2]` at height 3 facing down. The part `x < 0` is behind the wall's
/// plane: fraction `3/4`, the cut delimited by the wall's plane. A box standing on the floor,
/// seen from the floor under it: nothing. From the floor at `(1, 0, 0)` the wall (height 5,
/// above the light) hides the part `x < 0` again, now as an occluder crossing the light's
/// plane: the cut is where the wall's plane meets the light's.
#[test]
fn the_receiver_plane_and_a_solid_underfoot_hide() {
    let mut b = Scene::builder();
    b.add_lamina(vec![p(0, -5, 0), p(0, 5, 0), p(0, 5, 5), p(0, -5, 5)]);
    b.add_box(p(4, -1, 0), p(6, 1, 1));
    b.add_lamina(vec![p(-9, -9, 0), p(9, -9, 0), p(9, 9, 0), p(-9, 9, 0)]);
    let scene = b.build().unwrap();
    let wall = (0..scene.polygons.len())
        .find(|&r| scene.polygons[r].normal[0] > q(0) && scene.polygons[r].solid == 0)
        .unwrap();
    let light = vec![p(-1, -2, 3), p(-1, 2, 3), p(3, 2, 3), p(3, -2, 3)];
    let view = visible_region(&scene, wall, &[q(0), q(0), q(1)], &light);
    assert_eq!(view.fraction, Q::from_ratio(3, 4));
    assert_eq!(view.polygons.len(), 1);
    let d = &view.polygons[0].outer.delimiters;
    assert_eq!(
        d.iter()
            .filter(|d| **d == AreaDelimiter::Plane(wall))
            .count(),
        1,
        "{d:?}"
    );
    assert_eq!(
        d.iter()
            .filter(|d| matches!(d, AreaDelimiter::LightEdge(_)))
            .count(),
        3,
        "{d:?}"
    );
    let floor = (0..scene.polygons.len())
        .find(|&r| scene.polygons[r].solid == 2 && scene.polygons[r].normal[2] > q(0))
        .unwrap();
    let under = visible_region(&scene, floor, &[q(5), q(0), q(0)], &light);
    assert_eq!(under.fraction, q(0));
    assert!(under.polygons.is_empty());
    let beside = visible_region(&scene, floor, &[q(1), q(0), q(0)], &light);
    assert_eq!(beside.fraction, Q::from_ratio(3, 4));
    let d = &beside.polygons[0].outer.delimiters;
    assert_eq!(
        d.iter()
            .filter(|d| matches!(d, AreaDelimiter::Plane(p) if *p < 2))
            .count(),
        1,
        "{d:?}"
    );
}

/// Sampling (the second oracle): at generic points of the floor under generic solids,
/// the share of 1,500 uniformly drawn points of a square light that exact ray casting finds
/// unblocked agrees with the exact `visible_fraction` within the sampling error (four standard
/// deviations of a binomial, plus one sample).
#[test]
fn the_fraction_is_what_ray_casting_samples() {
    let mut runner = TestRunner::deterministic();
    let family = penumbra::generators::generic_families();
    // a square light at height 8 facing down (clockwise seen from above)
    let light = vec![p(-3, -3, 8), p(-3, 3, 8), p(3, 3, 8), p(3, -3, 8)];
    let coord = penumbra::generators::generic_coord(-4, 4);
    let n = 1_500;
    let (mut partial, mut compared) = (0, 0);
    for case in 0..6 {
        let scene = family.new_tree(&mut runner).unwrap().current();
        let floor = (0..scene.polygons.len())
            .find(|&r| {
                let pr = &scene.polygons[r];
                pr.offset.is_zero()
                    && pr.normal[0].is_zero()
                    && pr.normal[1].is_zero()
                    && pr.normal[2] > q(0)
            })
            .expect("the wide floor");
        for _ in 0..3 {
            let x = [
                coord.new_tree(&mut runner).unwrap().current(),
                coord.new_tree(&mut runner).unwrap().current(),
                q(0),
            ];
            let view = visible_region(&scene, floor, &x, &light);
            let exact = view.fraction.to_f64();
            let mut lit = 0;
            for _ in 0..n {
                let mut u = || {
                    let t = (0i64..=1_000_003).new_tree(&mut runner).unwrap().current();
                    q(-3) + q(6) * Q::from_ratio(t, 1_000_003)
                };
                let l = [u(), u(), q(8)];
                lit += usize::from(!common::raycast::blocked(&scene, &x, &l));
            }
            let share = lit as f64 / n as f64;
            let sigma = (exact * (1.0 - exact) / n as f64).sqrt();
            assert!(
                (share - exact).abs() <= 4.0 * sigma + 1.0 / n as f64,
                "case {case}: sampled {share}, exact {exact} (x = {:?})",
                x.clone().map(|c| c.to_f64())
            );
            partial += usize::from(exact > 0.0 && exact < 1.0);
            compared += 1;
        }
    }
    assert!(
        compared == 18 && partial >= 3,
        "{partial} partly lit of {compared}"
    );
}

/// The `area` fuzz target's input `+QAf9wACGiQAEIYrhoaGgqq0ALQK` (base64; 2026-12-24): the
/// floor, a unit box standing on it at `[1, 2] × [1, 2]`, a triangular light off to the side,
/// and the point `(1, 1, 0)` at the box's foot corner. Its three faces through the point
/// decide which light points lie inside the box from there (none: the light is at `x < 1`).
/// With exact interval bounds (the pyramid's sides as primitive integer vectors) the two side
/// faces were proven outside the pyramid over the light's box and skipped before the point was
/// found on them, so the bottom face alone made the whole half-space above the floor "inside
/// the solid": the light's centroid, unblocked by ray casting, was reported hidden. A polygon
/// through the point is never skipped now.
#[test]
fn fuzz_point_at_the_foot_corner_of_a_box() {
    let mut b = Scene::builder();
    b.add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)]);
    b.add_box(p(1, 1, 0), p(2, 2, 1));
    let scene = b.build().unwrap();
    let light = vec![
        Point3::new([q(-3) / q(2), q(-1), q(5)]),
        p(-1, -1, 1),
        Point3::new([q(-3), q(-5) / q(2), q(2)]),
    ];
    let x = [q(1), q(1), q(0)];
    let view = visible_region(&scene, 0, &x, &light);
    let refs: Vec<&Point3<Q>> = light.iter().collect();
    let n = newell_normal(&refs);
    let centroid: [Q; 3] =
        std::array::from_fn(|k| light.iter().fold(q(0), |s, l| s + l.coords()[k].clone()) / q(3));
    assert!(
        !common::raycast::blocked(&scene, &x, &centroid),
        "the oracle: unblocked"
    );
    assert_eq!(
        in_region(&view, &centroid, &n),
        Some(true),
        "{}",
        view.fraction
    );
}
