//! Property test of the general interpenetration method on grid-snapped boxes: two boxes
//! interpenetrate iff the open boxes intersect, i.e. iff on every axis
//! `max(lo_a, lo_b) < min(hi_a, hi_b)` (a hand-derived oracle). The boxes go through the
//! general face-sampling path (there is no box special case), also as polyhedra.

use penumbra::kernel::Point3;
use penumbra::num::Q;
use penumbra::scene::{Scene, SceneError};
use proptest::prelude::*;

type B = ([i64; 3], [i64; 3]);

fn boxes() -> impl Strategy<Value = B> {
    (
        prop::array::uniform3(0i64..4),
        prop::array::uniform3(1i64..3),
    )
        .prop_map(|(lo, ext)| (lo, [lo[0] + ext[0], lo[1] + ext[1], lo[2] + ext[2]]))
}

fn overlap(a: &B, b: &B) -> bool {
    (0..3).all(|k| a.0[k].max(b.0[k]) < a.1[k].min(b.1[k]))
}

fn pt(c: [i64; 3]) -> Point3<Q> {
    Point3::<Q>::from_i64(c[0], c[1], c[2])
}

/// The box as a general polyhedron: triangulated faces, counter-clockwise from outside.
fn tri_box(b: &B) -> (Vec<Point3<Q>>, Vec<Vec<usize>>) {
    let v: Vec<Point3<Q>> = (0..8)
        .map(|i: usize| pt([0, 1, 2].map(|k| if i >> k & 1 == 1 { b.1[k] } else { b.0[k] })))
        .collect();
    let quads = [
        [0, 4, 6, 2],
        [1, 3, 7, 5],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 2, 3, 1],
        [4, 5, 7, 6],
    ];
    let mut f = Vec::new();
    for qd in quads {
        f.push(vec![qd[0], qd[1], qd[2]]);
        f.push(vec![qd[0], qd[2], qd[3]]);
    }
    (v, f)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]
    #[test]
    fn boxes_interpenetrate_iff_open_boxes_meet(a in boxes(), b in boxes(), tri in any::<bool>()) {
        let mut s = Scene::builder();
        s.add_box(pt(a.0), pt(a.1));
        if tri {
            let (v, f) = tri_box(&b);
            s.add_polyhedron(v, f);
        } else {
            s.add_box(pt(b.0), pt(b.1));
        }
        let r = s.build();
        if overlap(&a, &b) {
            prop_assert_eq!(r.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 1 });
        } else {
            prop_assert!(r.is_ok(), "{:?}", r.err());
        }
    }

    #[test]
    fn three_boxes(a in boxes(), b in boxes(), c in boxes()) {
        let mut s = Scene::builder();
        for x in [&a, &b, &c] {
            s.add_box(pt(x.0), pt(x.1));
        }
        let expect = [(0, 1, &a, &b), (0, 2, &a, &c), (1, 2, &b, &c)]
            .into_iter()
            .find(|(_, _, x, y)| overlap(x, y))
            .map(|(i, j, _, _)| SceneError::Interpenetrating { a: i, b: j });
        prop_assert_eq!(s.build().err(), expect);
    }
}
