//! The point-light pipeline against hand-derived values and exact ray casting.

use crate::common::raycast::{
    check_faces_by_ray_casting, check_map_directions, check_map_faces, check_random_points, Rng,
};
use penumbra::io::report::report;
use penumbra::kernel::Point3;
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{point_light_shadows, Options, Shadows};

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}
fn pq(x: Q, y: Q, z: Q) -> Point3<Q> {
    Point3::new([x, y, z])
}
fn r(n: i64, d: i64) -> Q {
    Q::from_ratio(n, d)
}

fn floor_and_box(light: Point3<Q>) -> Scene {
    Scene::builder()
        .add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)])
        .add_box(p(0, 0, 0), p(1, 1, 1))
        .add_light(Light::Point(light))
        .build()
        .unwrap()
}

fn run(scene: &Scene) -> Shadows {
    point_light_shadows(scene, &Options::default()).unwrap()
}

/// Twice the signed area of a cycle of the receiver's 2D image.
fn area2(s: &Shadows, ri: usize, cycle: &[usize]) -> Q {
    let arr = s.receivers[ri].arrangement.segments().expect("segments");
    let mut a = Q::from_i64_exact(0);
    for k in 0..cycle.len() {
        let (u, v) = (
            arr.point(cycle[k]).coords(),
            arr.point(cycle[(k + 1) % cycle.len()]).coords(),
        );
        a += u[0].clone() * v[1].clone() - v[0].clone() * u[1].clone();
    }
    a
}

fn upper_floor(scene: &Scene) -> usize {
    (0..scene.polygons.len())
        .find(|&i| {
            scene.polygons[i].solid == 0 && scene.polygons[i].normal[2] > Q::from_i64_exact(0)
        })
        .unwrap()
}

#[test]
fn box_on_floor_hand_derived_shadow() {
    // Light (3, 2, 5) over the unit box on the floor z = 0. The shadow on the floor is the
    // hull of the footprint and of the top square projected from the light (scale 5/4 about
    // the light): (-3/4,-1/2) (1/2,-1/2) (1,0) (1,1) (0,1) (-3/4,3/4), area 77/32 (by hand).
    let scene = floor_and_box(p(3, 2, 5));
    let s = run(&scene);
    let f = upper_floor(&scene);
    let ra = &s.receivers[f];
    // Six shadow edges: two top edges, two vertical silhouette edges, two contact edges.
    assert_eq!(ra.shadow.len(), 6);
    let arr = ra.arrangement.segments().expect("segments");
    // The floor square and the shadow hexagon: V = 4 + 6, E = 4 + 6, F = unbounded + lit + dark.
    assert_eq!(
        (arr.num_vertices(), arr.num_edges(), arr.num_faces()),
        (10, 10, 3)
    );
    let mut lit = Q::from_i64_exact(0);
    let mut dark = Q::from_i64_exact(0);
    for face in &ra.faces {
        let outer = arr.face_outer(face.face).unwrap();
        let mut a = area2(&s, f, &outer).abs();
        for h in arr.face_holes(face.face) {
            a -= area2(&s, f, &h).abs();
        }
        if face.lights_seen == vec![0] {
            lit += a;
        } else {
            assert!(face.lights_seen.is_empty());
            dark += a;
        }
    }
    // Areas are doubled by the shoelace sums.
    assert_eq!(dark, r(77, 16));
    assert_eq!(lit, Q::from_i64_exact(128) - r(77, 16));
    let hexagon = [
        (r(-3, 4), r(-1, 2)),
        (r(1, 2), r(-1, 2)),
        (r(1, 1), r(0, 1)),
        (r(1, 1), r(1, 1)),
        (r(0, 1), r(1, 1)),
        (r(-3, 4), r(3, 4)),
    ];
    for (x, y) in hexagon {
        assert!(
            (0..arr.num_vertices()).any(|v| arr.point(v).coords() == &[x.clone(), y.clone()]),
            "shadow vertex ({x}, {y}) missing"
        );
    }
    // The box receives nothing; its faces facing away see no light.
    for ra in &s.receivers[scene.solids[1].polygons.clone()] {
        assert!(ra.shadow.is_empty());
        assert_eq!(ra.faces.len(), 1);
    }
    // The visibility map from the light (by hand): the box's hexagonal silhouette with the
    // three edges meeting at (1,1,1), and the floor's outline: V = 7 + 4, E = 9 + 4,
    // F = background, floor, three box faces.
    let m = &s.lights[0].map;
    assert_eq!(
        (m.vertices.len(), m.edges.len(), m.faces.len(), m.components),
        (11, 13, 5, 2)
    );
    assert!(check_faces_by_ray_casting(&scene, &s) > 0);
}

#[test]
fn endpoints_match_by_signature() {
    let scene = floor_and_box(p(3, 2, 5));
    let s = run(&scene);
    let f = upper_floor(&scene);
    // The hexagon's six vertices are each shared by two shadow edges: six matches.
    assert_eq!(s.receivers[f].matched_endpoints, 6);
}

#[test]
fn ray_casting_agrees_on_many_lights() {
    let mut rng = Rng(7);
    let mut checks = 0;
    let lights = [
        p(3, 2, 5),
        pq(r(-7, 3), r(5, 2), r(9, 4)),
        p(1, 1, 1),                      // at a box vertex
        pq(r(1, 2), r(0, 1), r(1, 1)),   // on a box edge
        pq(r(5, 2), r(1, 3), r(1, 1)),   // in the plane of the box's top
        pq(r(1, 2), r(1, 2), r(3, 1)),   // straight above
        pq(r(-1, 1), r(-3, 2), r(1, 3)), // low, long shadows
    ];
    for l in lights {
        let scene = floor_and_box(l);
        let s = run(&scene);
        checks += check_map_faces(&scene, &s);
        checks += check_faces_by_ray_casting(&scene, &s);
        checks += check_random_points(&scene, &s, &mut rng, 60);
        checks += check_map_directions(&scene, &s, &mut rng, 60);
    }
    assert!(checks > 1000, "{checks} checks");
}

#[test]
fn light_at_a_box_vertex() {
    // The light at the box's top corner (1,1,1): the three faces through it are edge-on, the
    // other three face away, and every ray into the octant x, y, z < 1 enters the box. On the
    // floor that is the square x, y < 1 (by hand): dark area 5·5 = 25, lit 64 − 25, bounded by
    // four shadow edges along x = 1 and y = 1 (two of them contact edges under the box).
    let scene = floor_and_box(p(1, 1, 1));
    let s = run(&scene);
    for ra in &s.receivers[scene.solids[1].polygons.clone()] {
        assert!(ra.faces.iter().all(|f| f.lights_seen.is_empty()));
    }
    let f = upper_floor(&scene);
    let ra = &s.receivers[f];
    assert_eq!(ra.shadow.len(), 4);
    let arr = ra.arrangement.segments().expect("segments");
    assert_eq!(
        (arr.num_vertices(), arr.num_edges(), arr.num_faces()),
        (9, 10, 3)
    );
    for face in &ra.faces {
        let outer = arr.face_outer(face.face).unwrap();
        let a = area2(&s, f, &outer).abs();
        if face.lights_seen.is_empty() {
            assert_eq!(a, Q::from_i64_exact(50));
        } else {
            assert_eq!(a, Q::from_i64_exact(78));
        }
    }
    assert!(check_map_faces(&scene, &s) > 0);
    check_faces_by_ray_casting(&scene, &s);
}

fn stick(t0: (Q, Q), t1: (Q, Q)) -> Vec<Point3<Q>> {
    // A planar strip along t0 -> t1 extended by 1/5 at both ends, falling from z = 2 to z = 1.
    let u = (t1.0.clone() - t0.0.clone(), t1.1.clone() - t0.1.clone());
    let w = (-u.1.clone() * r(1, 20), u.0.clone() * r(1, 20));
    let at = |s: Q, side: i64| {
        let z = Q::from_i64_exact(2) - (s.clone() + r(1, 5)) / r(7, 5);
        let sd = Q::from_i64_exact(side);
        pq(
            t0.0.clone() + s.clone() * u.0.clone() + sd.clone() * w.0.clone(),
            t0.1.clone() + s.clone() * u.1.clone() + sd * w.1.clone(),
            z,
        )
    };
    vec![
        at(r(-1, 5), -1),
        at(r(6, 5), -1),
        at(r(6, 5), 1),
        at(r(-1, 5), 1),
    ]
}

fn cyclic_scene() -> Scene {
    let t = [(r(0, 1), r(0, 1)), (r(4, 1), r(0, 1)), (r(2, 1), r(7, 2))];
    Scene::builder()
        .add_lamina(vec![p(-6, -6, 0), p(9, -6, 0), p(9, 9, 0), p(-6, 9, 0)])
        .add_lamina(stick(t[0].clone(), t[1].clone()))
        .add_lamina(stick(t[1].clone(), t[2].clone()))
        .add_lamina(stick(t[2].clone(), t[0].clone()))
        .add_light(Light::Point(pq(r(2, 1), r(6, 5), r(10, 1))))
        .build()
        .unwrap()
}

#[test]
fn cyclic_overlap_needs_no_splitting() {
    let scene = cyclic_scene();
    let s = run(&scene);
    // Each stick is crossed over by the next: each of the three upper faces receives a shadow.
    for solid in 1..=3 {
        let got = scene.solids[solid]
            .polygons
            .clone()
            .map(|q| s.receivers[q].shadow.len())
            .sum::<usize>();
        assert!(got > 0, "stick {solid} receives no shadow");
    }
    let mut rng = Rng(11);
    assert!(check_faces_by_ray_casting(&scene, &s) > 0);
    check_random_points(&scene, &s, &mut rng, 200);
    assert!(check_map_directions(&scene, &s, &mut rng, 400) > 50);
}

#[test]
fn report_is_deterministic_across_thread_counts() {
    let scene = cyclic_scene();
    let one = point_light_shadows(
        &scene,
        &Options {
            threads: Some(1),
            ..Default::default()
        },
    )
    .unwrap();
    let two = point_light_shadows(
        &scene,
        &Options {
            threads: Some(2),
            ..Default::default()
        },
    )
    .unwrap();
    let a = serde_json::to_string(&report(&scene, &one, false)).unwrap();
    let b = serde_json::to_string(&report(&scene, &two, false)).unwrap();
    assert_eq!(a, b);
}

/// The pipelines keep their worker pools between calls (`shadow::pool`). A call's counted
/// decisions must still be its own: equal for a lone call, for the same call repeated, and for
/// calls running at the same time from several threads with the same options (each would
/// otherwise count the others' work, or have its counters cleared by their start).
#[test]
fn stats_are_per_call_with_kept_pools() {
    let scene = cyclic_scene();
    let opts = Options {
        threads: Some(1),
        ..Default::default()
    };
    let lone = point_light_shadows(&scene, &opts).unwrap().stats;
    assert_ne!(lone, Default::default(), "the call counts its decisions");
    assert_eq!(point_light_shadows(&scene, &opts).unwrap().stats, lone);
    let concurrent: Vec<_> = std::thread::scope(|s| {
        let calls: Vec<_> = (0..4)
            .map(|_| {
                s.spawn(|| {
                    (0..3)
                        .map(|_| point_light_shadows(&scene, &opts).unwrap().stats)
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        calls.into_iter().flat_map(|c| c.join().unwrap()).collect()
    });
    for st in concurrent {
        assert_eq!(st, lone);
    }
}

type Fingerprint = (
    Vec<(usize, usize, usize)>,
    Vec<(usize, usize, usize, usize)>,
);

/// Combinatorial fingerprint: map sizes per light and per-receiver arrangement sizes.
fn fingerprint(scene: &Scene) -> Fingerprint {
    let s = run(scene);
    let maps = s
        .lights
        .iter()
        .map(|l| (l.map.vertices.len(), l.map.edges.len(), l.map.faces.len()))
        .collect();
    let recv = s
        .receivers
        .iter()
        .map(|r| {
            (
                r.arrangement.num_vertices(),
                r.arrangement.num_edges(),
                r.arrangement.num_faces(),
                r.shadow.len(),
            )
        })
        .collect();
    (maps, recv)
}

fn transform(scene_fn: impl Fn(&dyn Fn(Point3<Q>) -> Point3<Q>) -> Scene) -> Vec<Scene> {
    let id = |q: Point3<Q>| q;
    let translate = |q: Point3<Q>| {
        let c = q.coords();
        pq(
            c[0].clone() + Q::from_i64_exact(7),
            c[1].clone() - Q::from_i64_exact(3),
            c[2].clone() + Q::from_i64_exact(2),
        )
    };
    let scale = |q: Point3<Q>| {
        let c = q.coords();
        pq(
            c[0].clone() * r(5, 2),
            c[1].clone() * r(5, 2),
            c[2].clone() * r(5, 2),
        )
    };
    // Rotation about z by the Pythagorean angle (3/5, 4/5): exact and orientation-preserving.
    let rotate = |q: Point3<Q>| {
        let c = q.coords();
        pq(
            r(3, 5) * c[0].clone() - r(4, 5) * c[1].clone(),
            r(4, 5) * c[0].clone() + r(3, 5) * c[1].clone(),
            c[2].clone(),
        )
    };
    vec![
        scene_fn(&id),
        scene_fn(&translate),
        scene_fn(&scale),
        scene_fn(&rotate),
    ]
}

#[test]
fn metamorphic_rigid_motions_and_scaling() {
    let scenes = transform(|f| {
        Scene::builder()
            .add_lamina(vec![
                f(p(-4, -4, 0)),
                f(p(4, -4, 0)),
                f(p(4, 4, 0)),
                f(p(-4, 4, 0)),
            ])
            .add_polyhedron(
                (0..8)
                    .map(|i| f(p(i & 1, (i >> 1) & 1, (i >> 2) & 1)))
                    .collect(),
                BOX_FACES.iter().map(|f| f.to_vec()).collect(),
            )
            .add_lamina(vec![
                f(p(-2, 0, 2)),
                f(p(0, 0, 2)),
                f(p(0, 2, 3)),
                f(p(-2, 2, 3)),
            ])
            .add_light(Light::Point(f(pq(r(3, 1), r(2, 1), r(5, 1)))))
            .add_light(Light::Point(f(pq(r(-3, 1), r(1, 2), r(6, 1)))))
            .build()
            .unwrap()
    });
    let base = fingerprint(&scenes[0]);
    for s in &scenes[1..] {
        assert_eq!(fingerprint(s), base);
    }
}

/// The unit cube's faces (vertex i = (i&1, i>>1&1, i>>2&1)), counter-clockwise from outside.
const BOX_FACES: [[usize; 4]; 6] = [
    [0, 2, 3, 1],
    [4, 5, 7, 6],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 4, 6, 2],
    [1, 3, 7, 5],
];

#[test]
fn metamorphic_permuted_solids_and_faces() {
    let floor = vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)];
    let tilted = vec![p(-2, 0, 2), p(0, 0, 2), p(0, 2, 3), p(-2, 2, 3)];
    let light = Light::Point(pq(r(3, 1), r(2, 1), r(5, 1)));
    let a = Scene::builder()
        .add_lamina(floor.clone())
        .add_box(p(0, 0, 0), p(1, 1, 1))
        .add_lamina(tilted.clone())
        .add_light(light.clone())
        .build()
        .unwrap();
    // Solids permuted, and the box given as a polyhedron with its faces in reverse order and
    // each face's cycle rotated.
    let faces: Vec<Vec<usize>> = BOX_FACES
        .iter()
        .rev()
        .map(|f| vec![f[2], f[3], f[0], f[1]])
        .collect();
    let b = Scene::builder()
        .add_lamina(tilted)
        .add_lamina(floor)
        .add_polyhedron(
            (0..8)
                .map(|i| p(i & 1, (i >> 1) & 1, (i >> 2) & 1))
                .collect(),
            faces,
        )
        .add_light(light)
        .build()
        .unwrap();
    // Receivers come in another order: compare their fingerprints as sorted lists.
    let key = |scene: &Scene| {
        let (maps, mut recv) = fingerprint(scene);
        recv.sort();
        (maps, recv)
    };
    assert_eq!(key(&a), key(&b));
}

#[test]
fn demo_scenes_agree_with_ray_casting() {
    // Several lights per scene: each face of each receiver is checked for every light.
    let mut rng = Rng(5);
    for d in penumbra::io::demo::DEMOS {
        let scene = Scene::from_json_str(d.json, std::path::Path::new(".")).unwrap();
        if scene.lights.iter().any(|l| l.kind() != "point") {
            continue; // the linear-light demos: tests/linear_light.rs
        }
        let s = run(&scene);
        assert!(check_map_faces(&scene, &s) > 0);
        assert!(check_faces_by_ray_casting(&scene, &s) > 0, "{}", d.name);
        check_random_points(&scene, &s, &mut rng, 40);
    }
}

/// A prism over a simple polygon `base` (counter-clockwise from above), from z = 0 to z = h.
fn prism(base: &[(i64, i64)], h: i64) -> (Vec<Point3<Q>>, Vec<Vec<usize>>) {
    let n = base.len();
    let mut v: Vec<Point3<Q>> = base.iter().map(|&(x, y)| p(x, y, 0)).collect();
    v.extend(base.iter().map(|&(x, y)| p(x, y, h)));
    let mut f = vec![(0..n).rev().collect::<Vec<_>>(), (n..2 * n).collect()];
    for k in 0..n {
        let k1 = (k + 1) % n;
        f.push(vec![k, k1, n + k1, n + k]);
    }
    (v, f)
}

#[test]
fn genus_one_solid_lets_light_through_its_hole() {
    // A square frame (outer [0,3]², hole [1,2]², height 1; 16 quads, genus 1) on a floor, lit
    // from above the hole: the floor's shadow is an annulus around a lit square — a dark face
    // with a hole and a lit face inside it.
    let o = [(0, 0), (3, 0), (3, 3), (0, 3)];
    let i = [(1, 1), (2, 1), (2, 2), (1, 2)];
    let mut v: Vec<Point3<Q>> = Vec::new();
    for z in [0, 1] {
        v.extend(o.iter().map(|&(x, y)| p(x, y, z)));
    }
    for z in [0, 1] {
        v.extend(i.iter().map(|&(x, y)| p(x, y, z)));
    }
    let mut f = Vec::new();
    for k in 0..4 {
        let k1 = (k + 1) % 4;
        f.push(vec![4 + k, 4 + k1, 12 + k1, 12 + k]); // top
        f.push(vec![k, 8 + k, 8 + k1, k1]); // bottom
        f.push(vec![k, k1, 4 + k1, 4 + k]); // outer wall
        f.push(vec![8 + k1, 8 + k, 12 + k, 12 + k1]); // inner wall
    }
    let scene = Scene::builder()
        .add_lamina(vec![p(-6, -6, 0), p(9, -6, 0), p(9, 9, 0), p(-6, 9, 0)])
        .add_polyhedron(v, f)
        .add_light(Light::Point(pq(r(3, 2), r(13, 10), r(6, 1))))
        .build()
        .unwrap();
    let s = run(&scene);
    let fl = upper_floor(&scene);
    let arr = s.receivers[fl].arrangement.segments().expect("segments");
    let dark_with_hole = s.receivers[fl]
        .faces
        .iter()
        .any(|face| face.lights_seen.is_empty() && !arr.face_holes(face.face).is_empty());
    assert!(dark_with_hole, "the shadow annulus is a face with a hole");
    let lit_faces = s.receivers[fl]
        .faces
        .iter()
        .filter(|f| f.lights_seen == vec![0])
        .count();
    assert_eq!(lit_faces, 2, "outside the shadow, and under the hole");
    let mut rng = Rng(13);
    assert!(check_map_faces(&scene, &s) > 0);
    check_faces_by_ray_casting(&scene, &s);
    check_random_points(&scene, &s, &mut rng, 200);
}

#[test]
fn non_convex_faces() {
    // An L-shaped prism (non-convex top and bottom hexagons) beside a U-shaped one, on a floor.
    let (lv, lf) = prism(&[(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)], 1);
    let (uv, uf) = prism(
        &[
            (3, 0),
            (6, 0),
            (6, 3),
            (5, 3),
            (5, 1),
            (4, 1),
            (4, 3),
            (3, 3),
        ],
        2,
    );
    for light in [
        pq(r(3, 1), r(3, 1), r(3, 1)),
        pq(r(9, 2), r(2, 1), r(5, 1)),
        pq(r(-1, 1), r(5, 2), r(3, 2)),
    ] {
        let scene = Scene::builder()
            .add_lamina(vec![p(-6, -6, 0), p(12, -6, 0), p(12, 12, 0), p(-6, 12, 0)])
            .add_polyhedron(lv.clone(), lf.clone())
            .add_polyhedron(uv.clone(), uf.clone())
            .add_light(Light::Point(light))
            .build()
            .unwrap();
        let s = run(&scene);
        assert!(!s.edges.is_empty());
        let mut rng = Rng(17);
        check_map_faces(&scene, &s);
        check_faces_by_ray_casting(&scene, &s);
        check_random_points(&scene, &s, &mut rng, 100);
    }
}
