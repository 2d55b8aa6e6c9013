//! Touch points (`shadow::touch`): where a linear light lying in a polygon's plane runs onto
//! the polygon, the light point there acts as an end for the receiver points behind the
//! surface, and the shadow edges it casts as an end are discontinuities. Hand-derived edges
//! and visible parts, a scene without touch points, and the metamorphic reversal of the light
//! (touch parameters `t ↦ 1 − t`, sides swapped, the same edges).

use crate::common::point_text;
use penumbra::kernel::Point3;
use penumbra::num::{to_ratio_string, ExactRing, Ring, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{linear_light_shadows, visible_parts, LightDelimiter, TouchEdge};

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

fn q(n: i64, d: i64) -> Q {
    Q::from_i64(n) / Q::from_i64(d)
}

/// The floor `[-8, 8]²`, the unit box `[0, 1]³`, and a light along the line of the box's top
/// front edge (`y = 0, z = 1`) from `x = -2` onto the box's corner `(0, 0, 1)` at `t = 2/3`,
/// then along the edge to `(1, 0, 1)`.
fn onto_the_corner() -> Scene {
    Scene::builder()
        .add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)])
        .add_box(p(0, 0, 0), p(1, 1, 1))
        .add_light(Light::Linear([p(-2, 0, 1), p(1, 0, 1)]))
        .build()
        .unwrap()
}

/// Hand-derived. From the floor point `(x, y, 0)` with `y > 1`, the light point
/// `L(t) = (-s, 0, 1)` before the corner (`s = 2 - 3t > 0`) is hidden by the box's face `x = 0`
/// exactly when `y ≤ 1 + x/s`, and the light on the edge (`t > 2/3`) is hidden from every point
/// with `y > 0` (the segment enters the box through its front and top faces at once). So:
/// * for `x < 0` the point sees `[0, 2/3]`, ending where the light runs onto the box;
/// * for `x > 0` it sees `[0, t]` with `s = x/(y − 1)`, ending at the vertical edge through
///   `(0, 1)`: at `(1/10, 3)`, `s = 1/20` and `t = 13/20`.
///
/// The delimiter changes across the line `x = 0, y ≥ 1` of the floor: the shadow of that
/// vertical edge cast from the corner `L(2/3)` as seen from the light before it — a touch edge
/// of side 0 from `(0, 1, 0)` to the floor's edge `(0, 8, 0)`. No trace draws it (the vertex
/// casting it at `t < 2/3` does not reach `x = 0` before the corner).
#[test]
fn a_light_running_onto_a_box_corner() {
    let scene = onto_the_corner();
    let s = linear_light_shadows(&scene, 0).unwrap();
    assert_eq!(s.stats.touch_points, 1);
    assert!(s.touch.iter().all(|e| e.t == q(2, 3)));
    let expected = ["0 1 0", "0 8 0"];
    let found = s.touch.iter().find(|e| {
        let mut ends = e.edge.endpoints.clone().map(|x| point_text(&x));
        ends.sort();
        e.edge.receiver == 0 && ends == expected
    });
    let e = found.unwrap_or_else(|| panic!("no touch edge x = 0, y in [1, 8]: {:#?}", s.touch));
    assert_eq!(e.side, 0);
    // cast by the box's vertical edge through (0, 1)
    assert!(e.edge.casting.iter().any(|&c| {
        let ed = &scene.edges[c];
        let (u, v) = (&scene.vertices[ed.a], &scene.vertices[ed.b]);
        [u, v]
            .iter()
            .all(|w| w.coords()[0].is_zero() && w.coords()[1] == Q::from_i64(1))
    }));
    // the visible parts on either side, exactly
    let (a, b) = (p(-2, 0, 1), p(1, 0, 1));
    let left = visible_parts(
        &scene,
        0,
        &[q(-1, 10), q(3, 1), q(0, 1)],
        a.coords(),
        b.coords(),
    );
    assert_eq!(left.len(), 1);
    assert_eq!((&left[0].from, &left[0].to), (&q(0, 1), &q(2, 3)));
    assert!(
        matches!(left[0].delimiters[1], LightDelimiter::Plane(_)),
        "{left:?}"
    );
    let right = visible_parts(
        &scene,
        0,
        &[q(1, 10), q(3, 1), q(0, 1)],
        a.coords(),
        b.coords(),
    );
    assert_eq!(right.len(), 1);
    assert_eq!((&right[0].from, &right[0].to), (&q(0, 1), &q(13, 20)));
    assert!(
        matches!(&right[0].delimiters[1], LightDelimiter::Edges(es) if es.contains(&e.edge.casting[0])),
        "{right:?}"
    );
}

/// Effects on demand: a light in general position (the paper's Fig. 10: a short light above
/// a box) lies in no polygon's plane, so no touch point is examined and none is cast.
#[test]
fn a_light_in_general_position_has_no_touch_points() {
    let scene = Scene::builder()
        .add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)])
        .add_box(p(0, 0, 0), p(1, 1, 1))
        .add_light(Light::Linear([p(3, 2, 5), p(4, 2, 5)]))
        .build()
        .unwrap();
    let s = linear_light_shadows(&scene, 0).unwrap();
    assert_eq!((s.stats.touch_points, s.touch.len()), (0, 0));
}

/// A touch edge as (parameter, side, receiver, casting edges, endpoints as exact text,
/// unordered), for comparing edge sets.
type Key = (String, usize, usize, Vec<usize>, [String; 2]);

fn key(e: &TouchEdge, reversed: bool) -> Key {
    let mut ends = e.edge.endpoints.clone().map(|x| point_text(&x));
    ends.sort();
    let (t, side) = if reversed {
        (Q::from_i64(1) - e.t.clone(), 1 - e.side)
    } else {
        (e.t.clone(), e.side)
    };
    (
        to_ratio_string(&t),
        side,
        e.edge.receiver,
        e.edge.casting.clone(),
        ends,
    )
}

/// Metamorphic: the same light with its ends swapped has its touch points at `1 − t`, each
/// side's limit becoming the other side's, so the same touch edges (as exact point sets, with
/// the same casting edges). On 40 draws of the degenerate `linear_lights` family (lights along
/// box edges, starting before a box's corner), which must contain touch edges.
#[cfg(feature = "proptest")]
#[test]
fn reversing_the_light_swaps_the_sides_of_the_touch_edges() {
    use proptest::strategy::{Strategy, ValueTree};
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let family = penumbra::generators::linear_lights_spec();
    let mut seen = 0;
    for _ in 0..40 {
        let spec = family.new_tree(&mut runner).unwrap().current();
        let mut reversed = spec.clone();
        reversed.linear[0].reverse();
        let (Ok(forward), Ok(backward)) = (spec.builder().build(), reversed.builder().build())
        else {
            continue;
        };
        let f = linear_light_shadows(&forward, 0).unwrap();
        let r = linear_light_shadows(&backward, 0).unwrap();
        let mut kf: Vec<Key> = f.touch.iter().map(|e| key(e, false)).collect();
        let mut kr: Vec<Key> = r.touch.iter().map(|e| key(e, true)).collect();
        kf.sort();
        kr.sort();
        assert_eq!(kf, kr, "{spec:?}");
        seen += kf.len();
    }
    assert!(seen >= 10, "{seen}");
}
