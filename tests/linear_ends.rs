//! The shadow edges of a linear light's ends (`shadow::limit`): the limits, as the eye
//! reaches an end along the light, of the point-light edges cast from the interval next to it.
//! In general position they are the end's own point-light edges (a metamorphic check against
//! `shadow_edges` from the end); at an end lying in the receiver's plane they are the shadow
//! the light just above the receiver casts (hand-derived).

use crate::common;

use penumbra::kernel::{vec3, Point3};
use penumbra::num::{ExactRing, RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{linear_light_shadows, shadow_edges, ShadowEdge};
use penumbra::visibility::VisibilityMap;

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

/// An edge as (receiver, casting edges, endpoints as exact text, unordered).
fn key(e: &ShadowEdge) -> (usize, Vec<usize>, [String; 2]) {
    let mut ends = e.endpoints.clone().map(|x| common::point_text(&x));
    ends.sort();
    (e.receiver, e.casting.clone(), ends)
}

/// Seeded lattice boxes under lights whose ends are critical for nothing (no critical point
/// at t = 0 or 1), plus the linear demos where that holds: the ends' edges equal the ends' own
/// point-light shadow edges, edge for edge.
#[test]
fn ends_in_general_position_cast_their_own_point_light_edges() {
    let mut scenes: Vec<Scene> = penumbra::io::demo::DEMOS
        .iter()
        .map(|d| Scene::from_json_str(d.json, std::path::Path::new(".")).unwrap())
        .filter(|s| matches!(s.lights.as_slice(), [Light::Linear(_)]))
        .collect();
    let mut seed: u64 = 0x11d5;
    let mut r = |lo: i64, hi: i64| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + ((seed >> 33) % (hi - lo + 1) as u64) as i64
    };
    while scenes.len() < 3 + 32 {
        let mut b = Scene::builder();
        b.add_lamina(vec![p(-5, -5, 0), p(5, -5, 0), p(5, 5, 0), p(-5, 5, 0)]);
        for _ in 0..r(1, 3) {
            let (x, y, h) = (r(-3, 2), r(-3, 2), r(1, 3));
            b.add_box(p(x, y, 0), p(x + 1, y + r(1, 2), h));
        }
        let a = Point3::new([r(-9, 9), r(-9, 9), r(7, 12)].map(|v| Q::from_ratio(v, 2)));
        let e = Point3::new([r(-9, 9), r(-9, 9), r(7, 12)].map(|v| Q::from_ratio(v, 2)));
        if a == e {
            continue;
        }
        b.add_light(Light::Linear([a, e]));
        if let Ok(s) = b.build() {
            scenes.push(s);
        }
    }
    let (mut ends_checked, mut edges_checked) = (0, 0);
    for scene in &scenes {
        let s = linear_light_shadows(scene, 0).expect("shadows");
        let zero = penumbra::num::Surd::rational(Q::from_i64_exact(0));
        let one = penumbra::num::Surd::rational(Q::from_i64_exact(1));
        for (k, t) in [zero, one].iter().enumerate() {
            if s.critical.iter().any(|c| &c.t == t) {
                continue; // an end that is itself critical: its own map is degenerate
            }
            let end = &s.ends[k];
            let map = VisibilityMap::build(scene, end).expect("map");
            let mut own: Vec<_> = shadow_edges(scene, 0, end, &map)
                .expect("edges")
                .iter()
                .map(key)
                .collect();
            let mut lim: Vec<_> = s.endpoint_edges[k].iter().map(key).collect();
            own.sort();
            lim.sort();
            assert_eq!(lim, own, "end {k}");
            ends_checked += 1;
            edges_checked += own.len();
        }
    }
    assert!(
        ends_checked >= 20 && edges_checked > 200,
        "{ends_checked} {edges_checked}"
    );
}

/// Hand-derived: a vertical light ending on the floor at b = (−1, −1/2, 0) beside the unit box
/// [0, 1]³. From b itself the floor is edge-on and receives nothing; from just above b the box
/// hides the floor behind it as seen within the floor's plane from b: the wedge between the
/// rays from b through the footprint's corners (1, 0) (direction (2, 1/2), the smallest
/// slope) and (0, 1) (direction (1, 3/2), the largest). So b's edges on the floor are those two
/// rays from the corners to the floor's boundary — (1, 0) to (8, 7/4) and (0, 1) to (14/3, 8)
/// on the floor [−8, 8]² — and the footprint's two sides facing b, where the box stands (from
/// (0, 0) to (1, 0) and to (0, 1)): nothing else, and all of each.
#[test]
fn a_light_ending_on_the_floor_casts_what_the_light_just_above_it_casts() {
    let scene = common::scenes::light_ending_on_the_floor();
    let s = linear_light_shadows(&scene, 0).expect("shadows");
    let up = (0..2)
        .find(|&i| scene.polygons[i].normal[2] > Q::from_i64_exact(0))
        .unwrap();
    let pt = |x: Q, y: Q| [x, y, Q::from_i64_exact(0)];
    let i = Q::from_i64_exact;
    let expected = [
        (pt(i(1), i(0)), pt(i(8), Q::from_ratio(7, 4))),
        (pt(i(0), i(1)), pt(Q::from_ratio(14, 3), i(8))),
        (pt(i(0), i(0)), pt(i(1), i(0))),
        (pt(i(0), i(0)), pt(i(0), i(1))),
    ];
    // each edge on the floor lies on one expected segment; the pieces tile each segment
    let mut pieces: Vec<Vec<(Q, Q)>> = vec![Vec::new(); expected.len()];
    for e in s.endpoint_edges[1].iter().filter(|e| e.receiver == up) {
        let (x0, x1) = (e.endpoints[0].coords(), e.endpoints[1].coords());
        let found = expected.iter().enumerate().find_map(|(j, (p0, p1))| {
            let d = vec3::sub(p1, p0);
            let on = |x: &[Q; 3]| {
                vec3::cross(&d, &vec3::sub(x, p0))
                    .iter()
                    .all(|c| c.is_zero())
            };
            if !(on(x0) && on(x1)) {
                return None;
            }
            let par = |x: &[Q; 3]| vec3::dot(&vec3::sub(x, p0), &d) / vec3::dot(&d, &d);
            let (u0, u1) = (par(x0), par(x1));
            Some((j, if u0 <= u1 { (u0, u1) } else { (u1, u0) }))
        });
        let (j, span) = found.unwrap_or_else(|| {
            panic!(
                "an edge of b off the expected ones: {:?}",
                e.endpoints
                    .clone()
                    .map(|x| x.coords().clone().map(|c| c.to_f64()))
            )
        });
        pieces[j].push(span);
    }
    for (j, mut ps) in pieces.into_iter().enumerate() {
        ps.sort();
        let mut at = Q::from_i64_exact(0);
        for (u0, u1) in &ps {
            assert!(*u0 == at && u1 > u0, "segment {j}: pieces {ps:?}");
            at = u1.clone();
        }
        assert_eq!(at, Q::from_i64_exact(1), "segment {j} covered: {ps:?}");
    }
    // the end itself casts nothing on the floor (it lies in the floor's plane)
    let end = &s.ends[1];
    let own = shadow_edges(&scene, 0, end, &VisibilityMap::build(&scene, end).unwrap()).unwrap();
    assert!(own.iter().all(|e| e.receiver != up));
}
