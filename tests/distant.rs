//! Lights at infinity (`distant`, `distant_area`, the `sun` helper), against independent
//! oracles: exact ray casting along the direction (lit iff the ray from the point misses every
//! polygon), a metamorphic projective map that sends the light to a finite point by another
//! frame than the library's, ray casting towards random directions of the polygon (the
//! visible fraction in the chart of directions), Lambert's formula written out here, and the
//! benchmark's sun direction.

use crate::common::raycast::blocked;
use penumbra::kernel::{point_in_polygon_3d, vec3, Containment, Point3};
use penumbra::num::{ExactRing, RationalBackend, Sign, Q};
use penumbra::scene::{Light, Scene, SceneError, SolidKind};
use penumbra::shadow::{distant_visible_region, scene_shadows, view_signature, Options, Shadows};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;

fn q(v: i64) -> Q {
    Q::from_i64_exact(v)
}

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

fn dir(x: i64, y: i64, z: i64) -> [Q; 3] {
    [q(x), q(y), q(z)]
}

/// A point far along the ray `x + t d`, beyond every polygon of the scene.
fn far(scene: &Scene, x: &[Q; 3], d: &[Q; 3]) -> [Q; 3] {
    let k = (0..3)
        .max_by(|&a, &b| d[a].clone().abs().partial_cmp(&d[b].clone().abs()).unwrap())
        .unwrap();
    let mut span = q(1);
    for v in &scene.vertices {
        span += (v.coords()[k].clone() - x[k].clone()).abs();
    }
    let t = span / d[k].clone().abs();
    [0, 1, 2].map(|c| x[c].clone() + t.clone() * d[c].clone())
}

/// The scene's solids with `light` as its only light.
fn with_only(scene: &Scene, light: Light) -> Scene {
    let mut s = scene.clone();
    while !s.lights.is_empty() {
        s = s.without_light(0);
    }
    s.with_light(0, light).expect("a valid light")
}

fn floor_and(boxes: &[([i64; 3], [i64; 3])]) -> penumbra::scene::SceneBuilder {
    let mut b = Scene::builder();
    b.add_lamina(vec![p(-9, -9, 0), p(9, -9, 0), p(9, 9, 0), p(-9, 9, 0)]);
    for (lo, hi) in boxes {
        b.add_box(p(lo[0], lo[1], lo[2]), p(hi[0], hi[1], hi[2]));
    }
    b
}

/// Every face of every receiver is labelled seen iff it faces the light and the ray from its
/// sample point towards the light misses every polygon. Returns (faces, seen faces).
fn check_rays(scene: &Scene, s: &Shadows, d: &[Q; 3]) -> (usize, usize) {
    let (mut faces, mut seen) = (0, 0);
    for ra in &s.receivers {
        let n = &scene.polygons[ra.polygon].normal;
        for k in 0..ra.faces.len() {
            let x = ra.sample_point(scene, k);
            let label = ra.faces[k].lights_seen.contains(&0);
            let front = vec3::dot(n, d).exact_sign() == Sign::Positive;
            let truth = front && !blocked(scene, &x, &far(scene, &x, d));
            assert_eq!(
                label,
                truth,
                "receiver {} face {k} at {:?}: labelled {label}",
                ra.polygon,
                x.clone().map(|c| c.to_f64())
            );
            faces += 1;
            seen += usize::from(label);
        }
    }
    (faces, seen)
}

#[test]
fn distant_point_lights_agree_with_ray_casting_on_lattices() {
    // boxes stacked face to face and side by side; directions along an axis (faces edge-on,
    // shadows along box edges), along a diagonal through lattice points, and generic
    let stack = [
        ([0, 0, 0], [2, 2, 2]),
        ([0, 0, 2], [1, 1, 3]),
        ([2, 0, 0], [3, 1, 1]),
    ];
    let dirs = [
        dir(1, 2, 3),
        dir(0, 0, 1),
        dir(1, 0, 1),
        dir(1, 1, 1),
        dir(-3, 1, 7),
    ];
    let mut total = (0, 0);
    for d in &dirs {
        let scene = floor_and(&stack)
            .add_light(Light::Distant(d.clone()))
            .build()
            .unwrap();
        let s = scene_shadows(&scene, &Options::default()).unwrap();
        let (f, lit) = check_rays(&scene, &s, d);
        assert!(
            lit > 0 && lit < f,
            "direction {d:?}: {lit} of {f} faces seen"
        );
        total = (total.0 + f, total.1 + lit);
    }
    assert!(total.0 > 60, "{total:?}");
}

#[test]
fn distant_point_lights_agree_with_ray_casting_on_generic_scenes() {
    let mut runner = TestRunner::deterministic();
    let family = penumbra::generators::generic_families();
    let d = penumbra::generators::generic_point([-3, -3, 4], [3, 3, 9]);
    let cases = if cfg!(feature = "rug") { 6 } else { 2 };
    for _ in 0..cases {
        let scene = family.new_tree(&mut runner).unwrap().current();
        let d = d.new_tree(&mut runner).unwrap().current().coords().clone();
        let scene = with_only(&scene, Light::Distant(d.clone()));
        let s = scene_shadows(&scene, &Options::default()).unwrap();
        let (f, lit) = check_rays(&scene, &s, &d);
        assert!(lit > 0 && f > lit, "{lit} of {f}");
    }
}

/// `P(x) = A x / (g·x + c)`: a projective map other than the library's frame (another pole,
/// and a linear part), sending the direction `d` to the finite point `A d / (g·d)`.
struct Projective {
    a: [[Q; 3]; 3],
    g: [Q; 3],
    c: Q,
}

impl Projective {
    fn point(&self, x: &[Q; 3]) -> [Q; 3] {
        let w = vec3::dot(&self.g, x) + self.c.clone();
        self.a.clone().map(|row| vec3::dot(&row, x) / w.clone())
    }
    fn direction(&self, d: &[Q; 3]) -> [Q; 3] {
        let w = vec3::dot(&self.g, d);
        self.a.clone().map(|row| vec3::dot(&row, d) / w.clone())
    }
    /// The scene's solids mapped (boxes become polyhedra), without lights.
    fn scene(&self, scene: &Scene) -> penumbra::scene::SceneBuilder {
        let mut b = Scene::builder();
        for solid in &scene.solids {
            let vs: Vec<usize> = solid.vertices.clone().collect();
            let pts: Vec<Point3<Q>> = vs
                .iter()
                .map(|&v| Point3::new(self.point(scene.vertices[v].coords())))
                .collect();
            let faces: Vec<Vec<usize>> = solid
                .polygons
                .clone()
                .map(|f| {
                    scene.polygons[f]
                        .vertices
                        .iter()
                        .map(|v| v - solid.vertices.start)
                        .collect()
                })
                .collect();
            if solid.kind == SolidKind::Lamina {
                b.add_lamina(faces[0].iter().map(|&i| pts[i].clone()).collect());
            } else {
                b.add_polyhedron(pts, faces);
            }
        }
        b
    }
}

/// Per receiver: its faces' count and seen count, and its shadow edges' endpoints as sorted
/// exact strings (each edge's two ends sorted).
fn summary(scene: &Scene, s: &Shadows, map: impl Fn(&[Q; 3]) -> [Q; 3]) -> Vec<String> {
    s.receivers
        .iter()
        .map(|ra| {
            let mut ends: Vec<String> = ra
                .shadow
                .iter()
                .map(|&i| {
                    let mut e: Vec<String> = s.edges[i]
                        .endpoints
                        .iter()
                        .map(|x| format!("{:?}", map(x.coords()).map(|c| c.to_string())))
                        .collect();
                    e.sort();
                    e.join(" - ")
                })
                .collect();
            ends.sort();
            let seen = ra
                .faces
                .iter()
                .filter(|f| !f.lights_seen.is_empty())
                .count();
            let _ = scene;
            format!("{} faces, {seen} seen; {}", ra.faces.len(), ends.join("; "))
        })
        .collect()
}

#[test]
fn a_projective_map_to_a_finite_light_gives_the_same_shadows() {
    let d = dir(1, 2, 3);
    let scene = floor_and(&[([0, 0, 0], [2, 2, 2]), ([0, 0, 2], [1, 1, 3])])
        .add_light(Light::Distant(d.clone()))
        .build()
        .unwrap();
    let pm = Projective {
        a: [dir(2, 1, 0), dir(0, 1, 1), dir(1, 0, 3)], // det 7 > 0: orientation kept
        g: [Q::from_ratio(11, 10), q(2), q(3)],        // g·d > 0
        c: q(40),                                      // g·x + c > 0 on the scene
    };
    for v in &scene.vertices {
        assert!(vec3::dot(&pm.g, v.coords()) + pm.c.clone() > q(0));
    }
    let finite = pm
        .scene(&scene)
        .add_light(Light::Point(Point3::new(pm.direction(&d))))
        .build()
        .unwrap();
    let s = scene_shadows(&scene, &Options::default()).unwrap();
    let t = scene_shadows(&finite, &Options::default()).unwrap();
    let a = summary(&scene, &s, |x| pm.point(x));
    let b = summary(&finite, &t, |x| x.clone());
    assert_eq!(a, b);
    assert!(
        a.iter().any(|r| !r.ends_with("; ")),
        "some shadow edges: {a:?}"
    );
}

#[test]
fn distant_point_irradiance_is_the_cosine() {
    let d = dir(2, -1, 5);
    let scene = floor_and(&[([0, 0, 0], [1, 1, 1])])
        .add_light(Light::Distant(d.clone()))
        .build()
        .unwrap();
    let s = scene_shadows(&scene, &Options::default()).unwrap();
    let df: Vec<f64> = d.iter().map(|c| c.to_f64()).collect();
    let len = (df[0] * df[0] + df[1] * df[1] + df[2] * df[2]).sqrt();
    let mut lit = 0;
    for ra in &s.receivers {
        let n: Vec<f64> = scene.polygons[ra.polygon]
            .normal
            .iter()
            .map(|c| c.to_f64())
            .collect();
        let nl = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        let cos = (n[0] * df[0] + n[1] * df[1] + n[2] * df[2]) / (nl * len);
        for k in 0..ra.faces.len() {
            let x = ra.sample_point(&scene, k);
            let l = &ra.face_lights(&scene, k)[0];
            let e = l.irradiance_at(&scene, ra.polygon, &x);
            let want = if l.sees() { cos.max(0.0) } else { 0.0 };
            assert!(
                (e.value - want).abs() <= e.error + 1e-14,
                "{} vs {want}",
                e.value
            );
            lit += usize::from(l.sees());
        }
    }
    assert!(lit >= 3);
}

/// A square of directions about (1, 1, 4)-ish: a sky window about 25° across.
fn window() -> Vec<[Q; 3]> {
    vec![dir(1, 0, 4), dir(2, 1, 4), dir(1, 2, 4), dir(0, 1, 4)]
}

#[test]
fn distant_area_fraction_is_what_ray_casting_samples() {
    let scene = floor_and(&[([0, 0, 0], [2, 2, 2])])
        .add_light(Light::DistantArea(window()))
        .build()
        .unwrap();
    let frame = scene.distant_frame(0).unwrap();
    let chart: Vec<[Q; 3]> = window()
        .iter()
        .map(|d| {
            let w = vec3::dot(&frame.pole, d);
            d.clone().map(|c| c / w.clone())
        })
        .collect();
    let refs_pts: Vec<Point3<Q>> = chart.iter().map(|c| Point3::new(c.clone())).collect();
    let refs: Vec<&Point3<Q>> = refs_pts.iter().collect();
    let mut runner = TestRunner::deterministic();
    let unit = (0i64..=1_000_003).prop_map(|t| Q::from_ratio(t, 1_000_003));
    let n = if cfg!(feature = "rug") { 1_200 } else { 400 };
    let mut partial = 0;
    // floor points around the box, where the penumbra is (the light is up and to +x, +y)
    for (x, y) in [(-1, -1), (0, -1), (-1, 1), (1, -1), (-2, 0), (3, 3)] {
        let x = [
            Q::from_ratio(2 * x - 1, 3),
            Q::from_ratio(2 * y + 1, 3),
            q(0),
        ];
        let floor = 0; // the lamina's first face looks up
        assert!(scene.polygons[floor].normal[2] > q(0));
        let view = distant_visible_region(&scene, 0, floor, &x);
        let exact = view.fraction.to_f64();
        // uniform points of the chart polygon (rejection in its bounding box)
        let (mut lit, mut drawn) = (0, 0);
        while drawn < n {
            let mut y = [q(0), q(0), q(0)];
            for k in 0..3 {
                let (lo, hi) =
                    chart
                        .iter()
                        .fold((chart[0][k].clone(), chart[0][k].clone()), |(a, b), c| {
                            (
                                if c[k] < a { c[k].clone() } else { a },
                                if c[k] > b { c[k].clone() } else { b },
                            )
                        });
                y[k] = lo.clone() + (hi - lo) * unit.new_tree(&mut runner).unwrap().current();
            }
            // onto the chart's plane h·y = 1 along h
            let h = &frame.pole;
            let s = (q(1) - vec3::dot(h, &y)) / vec3::dot(h, h);
            let y = [0, 1, 2].map(|k| y[k].clone() + s.clone() * h[k].clone());
            if point_in_polygon_3d(&y, &refs, h) != Containment::Inside {
                continue;
            }
            drawn += 1;
            lit += usize::from(!blocked(&scene, &x, &far(&scene, &x, &y)));
        }
        let share = lit as f64 / n as f64;
        let sigma = (exact * (1.0 - exact) / n as f64).sqrt();
        assert!(
            (share - exact).abs() <= 4.0 * sigma + 1.0 / n as f64,
            "at {:?}: sampled {share}, exact {exact}",
            x.clone().map(|c| c.to_f64())
        );
        partial += usize::from(exact > 0.0 && exact < 1.0);
    }
    assert!(partial >= 2, "{partial} partly lit points");
}

#[test]
fn distant_area_meshes_are_constant_on_their_faces() {
    let scene = floor_and(&[([0, 0, 0], [2, 2, 2])])
        .add_light(Light::DistantArea(window()))
        .build()
        .unwrap();
    let s = scene_shadows(&scene, &Options::default()).unwrap();
    let mesh = s.area[0]
        .meshes
        .iter()
        .find(|m| m.receiver == 0)
        .expect("the floor's mesh");
    assert!(mesh.conic_events_computed && mesh.eee.partly_kept == 0);
    let mut runner = TestRunner::deterministic();
    let unit = (0i64..=1_000_003).prop_map(|t| Q::from_ratio(t, 1_000_003));
    let (mut checked, mut kinds) = (0, std::collections::BTreeSet::new());
    for face in &mesh.faces {
        let pts = crate::common::area::face_points(&mesh.arrangement, face.face, 3, || {
            unit.new_tree(&mut runner).unwrap().current()
        });
        let want = view_signature(&face.view);
        kinds.insert(format!("{want:?}"));
        for c in pts {
            let x = lift_floor(&c, mesh.axis);
            let v = distant_visible_region(&scene, 0, 0, &x);
            assert_eq!(view_signature(&v), want, "face {} at {x:?}", face.face);
            checked += 1;
        }
        // the face's own point sees its view
        let v = distant_visible_region(&scene, 0, 0, &face.sample_point);
        assert_eq!(v.fraction, face.view.fraction);
    }
    assert!(
        checked > 10 && kinds.len() >= 4,
        "{checked} points, {} views",
        kinds.len()
    );
    // the umbra, the penumbra and the lit floor all appear
    let fr: Vec<f64> = mesh
        .faces
        .iter()
        .map(|f| f.view.fraction.to_f64())
        .collect();
    assert!(fr.contains(&0.0) && fr.contains(&1.0) && fr.iter().any(|&f| f > 0.0 && f < 1.0));
}

/// A point of the floor `z = 0` from its chart coordinates.
fn lift_floor(c: &[Q; 2], axis: usize) -> [Q; 3] {
    assert_eq!(axis, 2, "the floor's chart drops z");
    [c[0].clone(), c[1].clone(), q(0)]
}

/// Lambert's formula for a polygon of directions (radiance 1) on a surface of unit normal `n`,
/// in f64: `E = ½ Σ Θᵢ (γᵢ · n)` with `Θᵢ` the angle between consecutive unit directions and
/// `γᵢ` the unit normal of their plane, the polygon counter-clockwise about the normal.
fn lambert(dirs: &[[f64; 3]], n: [f64; 3]) -> f64 {
    let unit = |v: [f64; 3]| {
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|c| c / l)
    };
    let m = dirs.len();
    let mut e = 0.0;
    for i in 0..m {
        let (a, b) = (unit(dirs[i]), unit(dirs[(i + 1) % m]));
        let c = [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ];
        let theta = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]).acos();
        e += theta * (unit(c)[0] * n[0] + unit(c)[1] * n[1] + unit(c)[2] * n[2]);
    }
    0.5 * e.abs()
}

#[test]
fn unoccluded_distant_area_irradiance_is_lamberts() {
    let scene = Scene::builder()
        .add_lamina(vec![p(-3, -3, 0), p(3, -3, 0), p(3, 3, 0), p(-3, 3, 0)])
        .add_light(Light::DistantArea(window()))
        .build()
        .unwrap();
    let s = scene_shadows(&scene, &Options::default()).unwrap();
    let dirs: Vec<[f64; 3]> = window()
        .iter()
        .map(|d| d.clone().map(|c| c.to_f64()))
        .collect();
    let want = lambert(&dirs, [0.0, 0.0, 1.0]);
    let ra = &s.receivers[0];
    assert_eq!(ra.faces.len(), 1);
    let l = &ra.face_lights(&scene, 0)[0];
    let x = ra.sample_point(&scene, 0);
    let e = l.irradiance_here(&scene, 0, &x);
    assert!(
        (e.value - want).abs() <= e.error + 1e-12,
        "{} vs {want}",
        e.value
    );
    let e = l.irradiance_at(&scene, 0, &[q(1), q(2), q(0)]);
    assert!((e.value - want).abs() <= e.error + 1e-12);
    // the back face sees nothing
    assert!(!s.receivers[1].face_lights(&scene, 0)[0].sees());
}

#[test]
fn the_benchmark_sun_is_where_its_readme_says() {
    let text = r#"{"solids": [], "lights": [{"sun": {"azimuth": 210, "elevation": 65,
        "diameter_arcmin": 32.25, "sides": 12, "up": "y"}}]}"#;
    let scene = Scene::from_json_str(text, std::path::Path::new(".")).unwrap();
    let Light::DistantArea(ds) = &scene.lights[0] else {
        panic!("a distant area light")
    };
    assert_eq!(ds.len(), 12);
    let f: Vec<[f64; 3]> = ds.iter().map(|d| d.clone().map(|c| c.to_f64())).collect();
    let mut c = [0.0; 3];
    for d in &f {
        for k in 0..3 {
            c[k] += d[k] / 12.0;
        }
    }
    // README: about (-0.211, 0.906, 0.366)
    for (got, want) in c.iter().zip([-0.211, 0.906, 0.366]) {
        assert!((got - want).abs() < 1e-3, "{c:?}");
    }
    // every vertex 16.125 arcminutes from the centre
    let cl = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
    for d in &f {
        let dl = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let cos = (d[0] * c[0] + d[1] * c[1] + d[2] * c[2]) / (dl * cl);
        let arcmin = cos.min(1.0).acos().to_degrees() * 60.0;
        assert!((arcmin - 16.125).abs() < 1e-3, "{arcmin}");
    }
}

#[test]
fn bad_distant_lights_are_typed_errors() {
    let bad = |l: Light| {
        let r = Scene::builder()
            .add_box(p(0, 0, 0), p(1, 1, 1))
            .add_light(l)
            .build();
        match r {
            Err(SceneError::DegenerateLight { light: 0, message }) => message,
            other => panic!("{other:?}"),
        }
    };
    assert!(bad(Light::Distant(dir(0, 0, 0))).contains("zero"));
    assert!(bad(Light::DistantArea(vec![
        dir(1, 0, 1),
        dir(2, 0, 2),
        dir(0, 1, 1)
    ]))
    .contains("repeated"));
    // on one great circle (the plane z = 0), and around the whole circle
    assert!(bad(Light::DistantArea(vec![
        dir(1, 0, 0),
        dir(0, 1, 0),
        dir(-1, -1, 0)
    ]))
    .contains("hemisphere"));
    // a bow tie in the chart
    let bow = vec![dir(0, 0, 4), dir(2, 2, 4), dir(2, 0, 4), dir(0, 1, 4)];
    assert!(bad(Light::DistantArea(bow)).contains("intersects"));
    assert!(bad(Light::DistantArea(vec![dir(0, 0, 1), dir(1, 0, 1)])).contains("fewer"));
    // the scene file: the sun's fields are checked
    let text = r#"{"solids": [], "lights": [{"sun": {"azimuth": 0, "elevation": 95,
        "diameter_arcmin": 30, "sides": 6}}]}"#;
    let e = Scene::from_json_str(text, std::path::Path::new(".")).unwrap_err();
    assert!(e.to_string().contains("elevation"), "{e}");
    // distant lights are never inside a solid
    let inside = Scene::builder()
        .add_box(p(0, 0, 0), p(1, 1, 1))
        .add_light(Light::Distant(dir(0, 0, 1)))
        .build();
    assert!(inside.is_ok());
}
