//! Scene JSON, OBJ and OFF reading: exact numbers, schema paths, mesh syntax, the box stack.

use penumbra::kernel::Point3;
use penumbra::num::{NumberError, RationalBackend, Q};
use penumbra::scene::{Light, Scene, SceneError, SolidKind};
use std::path::{Path, PathBuf};

fn q(n: i64, d: i64) -> Q {
    Q::from_ratio(n, d)
}

fn here() -> &'static Path {
    Path::new(".")
}

/// A fresh directory under the system temp dir.
fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("penumbra-scene-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn schema_path(r: Result<Scene, SceneError>) -> String {
    match r {
        Err(SceneError::Schema { path, .. }) => path,
        other => panic!("expected a schema error, got {other:?}"),
    }
}

#[test]
fn json_numbers_are_exact() {
    let text = r#"{"solids": [{"box": {"min": [0.1, "1/3", -2e-1], "max": ["0.5/3", 1, 1]}}],
                  "lights": [{"point": [0.1, 0.2, 0.3]}]}"#;
    let s = Scene::from_json_str(text, here()).unwrap();
    assert_eq!(s.vertices[0], Point3::new([q(1, 10), q(1, 3), q(-1, 5)]));
    assert_eq!(s.vertices[7], Point3::new([q(1, 6), q(1, 1), q(1, 1)]));
    assert_eq!(
        s.lights,
        vec![Light::Point(Point3::new([q(1, 10), q(1, 5), q(3, 10)]))]
    );
    // 0.1 + 0.2 == 0.3 exactly
    let c = s.lights[0].points()[0].coords().clone();
    assert_eq!(c[0].clone() + c[1].clone(), c[2]);
}

#[test]
fn all_solid_and_light_kinds_load() {
    let text = r#"{"solids": [
        {"box": {"min": [0, 0, 0], "max": [1, 1, 1]}},
        {"lamina": [[0, 0, 1], [1, 0, 1], [1, 1, 1]]},
        {"polyhedron": {"vertices": [[5, 0, 0], [6, 0, 0], [5, 1, 0], [5, 0, 1]],
                        "faces": [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]}}],
      "lights": [{"point": [3, 3, 3]}, {"linear": [[3, 3, 3], [4, 3, 3]]},
                 {"area": [[0, 0, 9], [1, 0, 9], [0, 1, 9]]}]}"#;
    let s = Scene::from_json_str(text, here()).unwrap();
    let kinds: Vec<SolidKind> = s.solids.iter().map(|x| x.kind).collect();
    assert_eq!(
        kinds,
        vec![SolidKind::Box, SolidKind::Lamina, SolidKind::Polyhedron]
    );
    assert_eq!(s.polygons.len(), 6 + 2 + 4);
    assert_eq!(s.solids[2].polygons, 8..12);
    assert_eq!(s.solids[2].vertices, 11..15);
    let light_kinds: Vec<&str> = s.lights.iter().map(|l| l.kind()).collect();
    assert_eq!(light_kinds, vec!["point", "linear", "area"]);
    // lights may be absent or empty
    assert!(Scene::from_json_str(r#"{"solids": []}"#, here())
        .unwrap()
        .lights
        .is_empty());
    assert!(Scene::from_json_str(r#"{"solids": [], "lights": []}"#, here()).is_ok());
}

#[test]
fn unknown_and_missing_fields_are_schema_errors() {
    let bad = |t: &str| schema_path(Scene::from_json_str(t, here()));
    assert_eq!(bad(r#"{"solids": [], "colour": 1}"#), "colour");
    assert_eq!(
        bad(r#"{"solids": [{"box": {"min": [0,0,0], "max": [1,1,1], "tint": 2}}]}"#),
        "solids[0].box.tint"
    );
    assert_eq!(
        bad(r#"{"solids": [{"box": {"min": [0,0,0], "max": [1,1,1]}}, {"sphere": 1}]}"#),
        "solids[1].sphere"
    );
    assert_eq!(
        bad(r#"{"solids": [{"box": {"min": [0,0,0]}}]}"#),
        "solids[0].box"
    );
    assert_eq!(
        bad(r#"{"solids": [{"box": {"min": [0,0], "max": [1,1,1]}}]}"#),
        "solids[0].box.min"
    );
    assert_eq!(
        bad(r#"{"solids": [{"box": {"min": [0,true,0], "max": [1,1,1]}}]}"#),
        "solids[0].box.min[1]"
    );
    assert_eq!(bad(r#"{"lights": []}"#), "(root)");
    assert_eq!(bad(r#"{"solids": {}}"#), "solids");
    assert_eq!(
        bad(r#"{"solids": [], "lights": [{"spot": [0,0,0]}]}"#),
        "lights[0].spot"
    );
    assert_eq!(
        bad(r#"{"solids": [], "lights": [{"point": [0,0,0], "linear": []}]}"#),
        "lights[0]"
    );
    assert_eq!(
        bad(r#"{"solids": [{"polyhedron": {"vertices": [], "faces": [[0, -1, 2]]}}]}"#),
        "solids[0].polyhedron.faces[0][1]"
    );
    assert_eq!(
        bad(r#"{"solids": [{"polyhedron": {"vertices": [], "faces": [[0, 1.5, 2]]}}]}"#),
        "solids[0].polyhedron.faces[0][1]"
    );
    let msg = Scene::from_json_str(
        r#"{"solids": [{"box": {"min": [0,0,0], "max": [1,1,1], "tint": 2}}]}"#,
        here(),
    )
    .unwrap_err()
    .to_string();
    assert!(msg.contains("solids[0].box.tint"), "{msg}");
}

#[test]
fn bad_numbers_and_bad_json() {
    let r = Scene::from_json_str(
        r#"{"solids": [{"lamina": [[0,0,0],[1,0,0],[0,"1/0",0]]}]}"#,
        here(),
    );
    assert_eq!(
        r.unwrap_err(),
        SceneError::Number {
            path: "solids[0].lamina[2][1]".to_string(),
            error: NumberError::ZeroDenominator("1/0".to_string()),
        }
    );
    let r = Scene::from_json_str(
        r#"{"solids": [{"lamina": [[0,0,0],[1,0,0],[0,"NaN",0]]}]}"#,
        here(),
    );
    assert!(matches!(
        r,
        Err(SceneError::Number {
            error: NumberError::NonFinite(_),
            ..
        })
    ));
    match Scene::from_json_str("{\"solids\": [\n  {\"box\": }]}", here()) {
        Err(SceneError::Json { message }) => assert!(message.contains("line 2"), "{message}"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn validation_errors_via_json() {
    let r = Scene::from_json_str(
        r#"{"solids": [{"box": {"min": [0,0,0], "max": [2,2,2]}}, {"box": {"min": [1,1,1], "max": [3,3,3]}}]}"#,
        here(),
    );
    assert_eq!(r.unwrap_err(), SceneError::Interpenetrating { a: 0, b: 1 });
    let r = Scene::from_json_str(
        r#"{"solids": [{"box": {"min": [0,0,0], "max": [2,0,2]}}]}"#,
        here(),
    );
    assert_eq!(
        r.unwrap_err(),
        SceneError::InvertedBox { solid: 0, axis: 1 }
    );
    let r = Scene::from_json_str(
        r#"{"solids": [{"polyhedron": {"vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]],
             "faces": [[0,2,1],[0,1,3],[0,3,2]]}}]}"#,
        here(),
    );
    assert_eq!(
        r.unwrap_err(),
        SceneError::OpenMesh {
            solid: 0,
            a: 1,
            b: 2
        }
    );
    let r = Scene::from_json_str(
        r#"{"solids": [{"box": {"min": [0,0,0], "max": [2,2,2]}}], "lights": [{"point": [1, 1, 1.5]}]}"#,
        here(),
    );
    assert_eq!(
        r.unwrap_err(),
        SceneError::LightInsideSolid { light: 0, solid: 0 }
    );
    let r = Scene::from_json_str(
        r#"{"solids": [], "lights": [{"linear": [[0,0,0], [0,0,0]]}]}"#,
        here(),
    );
    assert!(matches!(
        r,
        Err(SceneError::DegenerateLight { light: 0, .. })
    ));
    let r = Scene::from_json_str(
        r#"{"solids": [{"lamina": [[0,0,0],[1,1,0],[1,0,0],[0,0.5,0]]}]}"#,
        here(),
    );
    assert_eq!(
        r.unwrap_err(),
        SceneError::SelfIntersectingFace { solid: 0, face: 0 }
    );
}

const CUBE_OBJ: &str = "# a unit cube, quads, with normals and texture indices\n\
mtllib cube.mtl\no cube\n\
v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n\
vn 0 0 1\nvt 0 0\ng side\nusemtl red\ns off\n\
f 1/1/1 5/1/1 7/1/1 3/1/1\nf 2//1 4//1 8//1 6//1\nf 1 2 6 5\n\
f 3 7 8 4\nf -8 -6 -5 -7\nf 5/1 6/1 8/1 7/1\n";

#[test]
fn obj_reading() {
    let dir = temp_dir("obj");
    std::fs::write(dir.join("cube.obj"), CUBE_OBJ).unwrap();
    // the same cube shifted by 0.1 along x... written with decimals, read exactly
    std::fs::write(
        dir.join("tri.obj"),
        "v 0.1 0 0\nv 1.1 0 0\nv 0.1 1 0\nv 0.1 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n",
    )
    .unwrap();
    let text = r#"{"solids": [{"mesh": "cube.obj"}, {"mesh": "tri.obj"}]}"#;
    std::fs::write(dir.join("scene.json"), text).unwrap();
    let s = Scene::load(&dir.join("scene.json")).unwrap_err();
    // the tetrahedron at x >= 0.1 overlaps the unit cube
    assert_eq!(s, SceneError::Interpenetrating { a: 0, b: 1 });
    let s = Scene::from_json_str(r#"{"solids": [{"mesh": "cube.obj"}]}"#, &dir).unwrap();
    assert_eq!(s.solids.len(), 1);
    assert_eq!(s.solids[0].kind, SolidKind::Mesh);
    assert_eq!(
        (s.vertices.len(), s.edges.len(), s.polygons.len()),
        (8, 12, 6)
    );
    // negative indices: -8 -6 -5 -7 with 8 vertices read = 1 3 4 2
    assert_eq!(s.polygons[4].vertices, vec![0, 2, 3, 1]);
    let t = Scene::from_json_str(r#"{"solids": [{"mesh": "tri.obj"}]}"#, &dir).unwrap();
    assert_eq!(t.vertices[0], Point3::new([q(1, 10), q(0, 1), q(0, 1)]));
    // absolute names are used as they are
    let abs = dir.join("cube.obj");
    let text = format!(
        r#"{{"solids": [{{"mesh": {:?}}}]}}"#,
        abs.display().to_string()
    );
    assert!(Scene::from_json_str(&text, Path::new("/nonexistent")).is_ok());
}

#[test]
fn obj_errors_name_file_and_line() {
    let dir = temp_dir("objerr");
    let cases = [
        ("bad1.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", 4),
        ("bad2.obj", "v 0 0 0\nv 1 0 x\n", 2),
        ("bad3.obj", "v 0 0 0\n\ncurv 1 2\n", 3),
        ("bad4.obj", "v 0 0 0\nf 0 1 1\n", 2),
        ("bad5.obj", "v 0 0 0\nf -2 1 1\n", 2),
    ];
    for (name, text, line) in cases {
        std::fs::write(dir.join(name), text).unwrap();
        let json = format!(r#"{{"solids": [{{"mesh": "{name}"}}]}}"#);
        match Scene::from_json_str(&json, &dir) {
            Err(SceneError::Mesh { file, line: l, .. }) => {
                assert!(file.ends_with(name), "{file}");
                assert_eq!(l, line, "{name}");
            }
            other => panic!("{name}: {other:?}"),
        }
    }
    // missing file
    let r = Scene::from_json_str(r#"{"solids": [{"mesh": "nope.obj"}]}"#, &dir);
    assert!(matches!(r, Err(SceneError::Io { path, .. }) if path.ends_with("nope.obj")));
    // unknown extension
    assert_eq!(
        schema_path(Scene::from_json_str(
            r#"{"solids": [{"mesh": "x.stl"}]}"#,
            &dir
        )),
        "solids[0].mesh"
    );
    // not UTF-8
    std::fs::write(dir.join("latin1.obj"), b"v 0 0 0 \xe9\n").unwrap();
    let r = Scene::from_json_str(r#"{"solids": [{"mesh": "latin1.obj"}]}"#, &dir);
    assert!(matches!(r, Err(SceneError::NotUtf8 { path }) if path.ends_with("latin1.obj")));
    std::fs::write(dir.join("latin1.json"), b"{\"solids\": [] } \xff").unwrap();
    assert!(matches!(
        Scene::load(&dir.join("latin1.json")),
        Err(SceneError::NotUtf8 { .. })
    ));
    assert!(matches!(
        Scene::load(&dir.join("missing.json")),
        Err(SceneError::Io { .. })
    ));
}

#[test]
fn off_reading() {
    let dir = temp_dir("off");
    let off = "OFF\n# a tetrahedron and, apart, a second one\n8 8 0\n\
0 0 0\n1 0 0\n0 1 0\n0 0 1\n\
5 0 0\n6 0 0\n5 1 0\n5 0 1.5\n\
3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3 255 0 0\n\
3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n";
    std::fs::write(dir.join("two.off"), off).unwrap();
    let s = Scene::from_json_str(r#"{"solids": [{"mesh": "two.off"}]}"#, &dir).unwrap();
    // one mesh, two connected components -> two solids
    assert_eq!(s.solids.len(), 2);
    assert!(s.solids.iter().all(|x| x.kind == SolidKind::Mesh));
    assert_eq!(s.solids[1].vertices, 4..8);
    assert_eq!(s.vertices[7], Point3::new([q(5, 1), q(0, 1), q(3, 2)]));
    std::fs::write(dir.join("bad.off"), "OFF\n1 1 0\n0 0 0\n3 0 1 2\n").unwrap();
    let r = Scene::from_json_str(r#"{"solids": [{"mesh": "bad.off"}]}"#, &dir);
    assert!(matches!(r, Err(SceneError::Mesh { line: 4, .. })), "{r:?}");
    std::fs::write(dir.join("bad2.off"), "OF\n").unwrap();
    let r = Scene::from_json_str(r#"{"solids": [{"mesh": "bad2.off"}]}"#, &dir);
    assert!(matches!(r, Err(SceneError::Mesh { line: 1, .. })), "{r:?}");
}

#[test]
fn box_stack_mesh_is_four_closed_boxes() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/testdata/discontinuitymesh/box-stack.obj"
    );
    if !Path::new(path).exists() {
        eprintln!("skipping: {path} not present");
        return;
    }
    let text = format!(r#"{{"solids": [{{"mesh": "{path}"}}]}}"#);
    let s = Scene::from_json_str(&text, here()).unwrap();
    assert_eq!(s.solids.len(), 4);
    assert_eq!(s.polygons.len(), 48);
    assert_eq!(s.vertices.len(), 32);
    for solid in &s.solids {
        assert_eq!(solid.kind, SolidKind::Mesh);
        assert_eq!(solid.polygons.len(), 12);
        assert_eq!(solid.vertices.len(), 8);
    }
    // each a closed triangulated box: 18 edges, Euler characteristic 2
    assert_eq!(s.edges.len(), 4 * 18);
    // read exactly: the first vertex is 0.987130 1.537065 -1.159079
    assert_eq!(
        s.vertices[0],
        Point3::new([q(98713, 100000), q(1537065, 1000000), q(-1159079, 1000000)])
    );
}
