//! `penumbra export`: the PLY mesh of the receivers' faces. Oracles: each face's triangles
//! have positive exact area on the receiver's outer side, their corners are the face's own
//! vertices, their areas add up exactly to the face's area (the shoelace formula on the
//! arrangement's exact face rings, holes subtracted), and the faces' areas to the receiving
//! polygon's; the file parses and its counts match its header. Also the exact triangulation
//! itself on polygons with holes and collinear vertices.

use crate::common::cli::{penumbra, tmp};
use penumbra::io::export::{face_mesh, face_rings, to_ply};
use penumbra::kernel::{drop_axis, signed_area2, triangulate, vec3, Point2};
use penumbra::num::{ExactRing, RationalBackend, Sign, Q};
use penumbra::scene::Scene;
use penumbra::shadow::{scene_shadows, Options};
use std::collections::BTreeSet;
use std::path::Path;

fn example(name: &str) -> String {
    format!("{}/examples/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn abs(q: Q) -> Q {
    if q.exact_sign() == Sign::Negative {
        -q
    } else {
        q
    }
}

/// Twice the area of the polygon with these rings (outer first).
fn ring_area2(outer: &[Point2<Q>], holes: &[Vec<Point2<Q>>]) -> Q {
    let mut a = abs(signed_area2(outer));
    for h in holes {
        a -= abs(signed_area2(h));
    }
    a
}

fn check_tiling(scene_file: &str) {
    let scene = Scene::load(Path::new(&example(scene_file))).unwrap();
    let s = scene_shadows(&scene, &Options::default()).unwrap();
    let mesh = face_mesh(&scene, &s);
    assert!(mesh.skipped.is_empty(), "{scene_file}: {:?}", mesh.skipped);
    let zero = Q::from_i64_exact(0);
    for ra in &s.receivers {
        let r = ra.polygon;
        let poly = &scene.polygons[r];
        let pts: Vec<Point2<Q>> = scene
            .polygon_points(r)
            .map(|p| drop_axis(p.coords(), ra.axis))
            .collect();
        let polygon_area2 = abs(signed_area2(&pts));
        let mut faces_area2 = zero.clone();
        let curved = ra.arrangement.segments().is_none();
        for k in 0..ra.faces.len() {
            // the oracle's rings: the fast path's exact vertices straight from the
            // arrangement; curved faces' exact polylines (the same as the export's)
            let (outer, holes) = match ra.arrangement.segments() {
                Some(_) => {
                    let rings = ra.arrangement.face_rings(ra.faces[k].face, &zero).unwrap();
                    let ring = |r: &[[Q; 2]]| -> Vec<Point2<Q>> {
                        r.iter().map(|p| Point2::new(p.clone())).collect()
                    };
                    (
                        ring(&rings.outer),
                        rings.holes.iter().map(|h| ring(h)).collect(),
                    )
                }
                None => face_rings(&scene, ra, k).unwrap(),
            };
            let face_area2 = ring_area2(&outer, &holes);
            let vertices: BTreeSet<[Q; 2]> = outer
                .iter()
                .chain(holes.iter().flatten())
                .map(|p| p.coords().clone())
                .collect();
            let mut sum = zero.clone();
            for t in mesh
                .triangles
                .iter()
                .filter(|t| t.receiver == r && t.face == k)
            {
                let c = t.corners.map(|i| mesh.vertices[i].clone());
                for v in &c {
                    assert!(
                        vertices.contains(drop_axis(v, ra.axis).coords()),
                        "{scene_file}: receiver {r} face {k}: a corner not a face vertex"
                    );
                    assert_eq!(
                        poly.signed_offset(v),
                        zero,
                        "a corner off the receiver's plane"
                    );
                }
                // positive on the outer side: (b − a) × (c − a) along the outward normal
                let n = vec3::cross(&vec3::sub(&c[1], &c[0]), &vec3::sub(&c[2], &c[0]));
                assert_eq!(vec3::dot(&n, &poly.normal).exact_sign(), Sign::Positive);
                let flat: Vec<Point2<Q>> = c.iter().map(|v| drop_axis(v, ra.axis)).collect();
                sum += abs(signed_area2(&flat));
            }
            assert_eq!(sum, face_area2, "{scene_file}: receiver {r} face {k}: area");
            faces_area2 += face_area2;
        }
        if !curved {
            assert_eq!(
                faces_area2, polygon_area2,
                "{scene_file}: receiver {r}: faces tile it"
            );
        }
    }
}

#[test]
fn export_triangles_tile_every_face_point_lights() {
    check_tiling("boxes.json");
    check_tiling("two-tetrahedra.json");
}

#[test]
fn export_triangles_tile_every_face_linear_and_area_lights() {
    check_tiling("linear-short.json");
    if cfg!(feature = "rug") {
        check_tiling("area-triangle.json");
    }
}

#[test]
fn export_ply_parses_and_matches_its_header() {
    let scene = Scene::load(Path::new(&example("boxes.json"))).unwrap();
    let s = scene_shadows(&scene, &Options::default()).unwrap();
    let mesh = face_mesh(&scene, &s);
    let text = to_ply(&mesh);
    let (header, body) = text.split_once("end_header\n").unwrap();
    let count = |el: &str| -> usize {
        header
            .lines()
            .find_map(|l| l.strip_prefix(&format!("element {el} ")))
            .unwrap()
            .parse()
            .unwrap()
    };
    let (nv, nf) = (count("vertex"), count("face"));
    assert_eq!(nv, mesh.vertices.len());
    assert_eq!(nf, mesh.triangles.len());
    let lines: Vec<&str> = body.lines().collect();
    assert_eq!(lines.len(), nv + nf);
    for l in &lines[..nv] {
        let xs: Vec<f64> = l.split(' ').map(|x| x.parse().unwrap()).collect();
        assert_eq!(xs.len(), 3);
        assert!(xs.iter().all(|x| x.is_finite()));
    }
    let n_lights = scene.lights.len();
    for (l, t) in lines[nv..].iter().zip(&mesh.triangles) {
        let f: Vec<&str> = l.split(' ').collect();
        assert_eq!(f[0], "3");
        let idx: Vec<usize> = f[1..4].iter().map(|x| x.parse().unwrap()).collect();
        assert!(idx.iter().all(|&i| i < nv));
        assert_eq!(idx, t.corners.to_vec());
        assert_eq!(f[4].parse::<usize>().unwrap(), t.receiver);
        assert_eq!(f[5].parse::<usize>().unwrap(), t.face);
        let e: f64 = f[6].parse().unwrap();
        assert!(e >= 0.0 && e.is_finite());
        let seen: usize = f[7].parse().unwrap();
        assert_eq!(f.len(), 8 + seen);
        let lights: Vec<usize> = f[8..].iter().map(|x| x.parse().unwrap()).collect();
        assert!(lights.iter().all(|&i| i < n_lights));
        // a face seeing no light gets no irradiance, one seeing one gets some
        assert_eq!(lights.is_empty(), e == 0.0, "{l}");
        // the lights seen are the report's
        let ra = &s.receivers[t.receiver];
        let labels = ra.face_lights(&scene, t.face);
        assert_eq!(lights, penumbra::shadow::FaceLight::seen(&labels));
    }
}

#[test]
fn export_cli_writes_ply_and_refuses_bad_input() {
    let dir = tmp("export", "cli");
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("mesh.ply");
    let (code, stdout, stderr) = penumbra(&[
        "export",
        &example("two-tetrahedra.json"),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("triangles"), "{stdout}");
    assert!(std::fs::read_to_string(&out)
        .unwrap()
        .starts_with("ply\nformat ascii 1.0\n"));
    std::fs::remove_file(&out).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(
        &bad,
        r#"{"solids": [{"box": {"min": [0, 0, 0], "max": [0, 1, 1]}}]}"#,
    )
    .unwrap();
    for args in [
        vec![
            "export",
            bad.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        vec!["export", &example("boxes.json"), "--out", "mesh.stl"],
    ] {
        let (code, stdout, stderr) = penumbra(&args);
        assert_eq!(code, 2, "{stderr}");
        assert!(
            stdout.is_empty() && stderr.starts_with("penumbra: "),
            "{stderr}"
        );
        assert!(!out.exists());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Twice the area of triangles given by indices into `pts`, each checked counter-clockwise.
fn triangles_area2(pts: &[Point2<Q>], tris: &[[usize; 3]]) -> Q {
    let mut sum = Q::from_i64_exact(0);
    for t in tris {
        let a = signed_area2(&t.map(|i| pts[i].clone()));
        assert_eq!(a.exact_sign(), Sign::Positive, "{t:?}");
        sum += a;
    }
    sum
}

#[test]
fn export_triangulation_of_polygons_with_holes_is_exact() {
    let p = |x: i64, y: i64| Point2::<Q>::from_i64(x, y);
    // a comb (non-convex, collinear vertices along the base) with two holes, one of them
    // clockwise, one counter-clockwise, and a hole whose greatest vertex is level with another's
    let outer = vec![
        p(0, 0),
        p(3, 0),
        p(6, 0),
        p(9, 0),
        p(12, 0),
        p(12, 10),
        p(10, 10),
        p(10, 4),
        p(8, 4),
        p(8, 10),
        p(0, 10),
    ];
    let holes = vec![
        vec![p(1, 1), p(1, 3), p(3, 3), p(3, 1)],
        vec![p(4, 1), p(6, 1), p(6, 3), p(4, 3)],
        vec![p(2, 5), p(6, 5), p(6, 8)],
    ];
    let tris = triangulate(&outer, &holes).unwrap();
    let all: Vec<Point2<Q>> = outer
        .iter()
        .chain(holes.iter().flatten())
        .cloned()
        .collect();
    assert_eq!(triangles_area2(&all, &tris), ring_area2(&outer, &holes));
    // every vertex is used (the collinear ones too: no T-junction on the base)
    let used: BTreeSet<usize> = tris.iter().flatten().copied().collect();
    assert_eq!(used.len(), all.len());
    // a clockwise outer ring is taken as it is
    let mut cw = outer.clone();
    cw.reverse();
    let t2 = triangulate(&cw, &[]).unwrap();
    assert_eq!(triangles_area2(&cw, &t2), abs(signed_area2(&outer)));
    // a rational, non-convex ring
    let r =
        |a: i64, b: i64, c: i64, d: i64| Point2::new([Q::from_ratio(a, b), Q::from_ratio(c, d)]);
    let star = vec![
        r(0, 1, 0, 1),
        r(2, 1, 1, 3),
        r(4, 1, 0, 1),
        r(11, 3, 2, 1),
        r(4, 1, 4, 1),
        r(2, 1, 7, 2),
        r(0, 1, 4, 1),
        r(1, 3, 2, 1),
    ];
    let t3 = triangulate(&star, &[]).unwrap();
    assert_eq!(t3.len(), star.len() - 2);
    assert_eq!(triangles_area2(&star, &t3), abs(signed_area2(&star)));
    let _ = RationalBackend::to_f64(&Q::from_i64_exact(0));
}
