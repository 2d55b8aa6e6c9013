//! The bad-input catalogue (`docs/bad-input.md`): every defect through the CLI binary,
//! `penumbra shadows FILE --out DIR`. Each is refused with exit code 2, a message on stderr
//! naming the problem, nothing on stdout, no panic, and the output directory not created.

use std::path::PathBuf;
use std::process::Command;

const FLOOR: &str = r#"{"lamina": [[-4,-4,0],[4,-4,0],[4,4,0],[-4,4,0]]}"#;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("penumbra-bad-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `penumbra shadows` on `scene` (written to `scene.json` in a fresh directory, next to
/// the `files`) and checks the refusal; `expect` must occur in the message.
fn refused_with(name: &str, scene: &[u8], files: &[(&str, &[u8])], expect: &str) {
    let dir = tmp(name);
    for (f, bytes) in files {
        std::fs::write(dir.join(f), bytes).unwrap();
    }
    let file = dir.join("scene.json");
    std::fs::write(&file, scene).unwrap();
    let out = dir.join("out");
    let o = Command::new(env!("CARGO_BIN_EXE_penumbra"))
        .args([
            "shadows",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let (stdout, stderr) = (
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr),
    );
    assert_eq!(o.status.code(), Some(2), "{name}: {stderr}");
    assert!(stdout.is_empty(), "{name}: stdout {stdout:?}");
    assert!(!stderr.contains("panicked"), "{name}: {stderr}");
    assert!(
        stderr.contains(expect),
        "{name}: {stderr:?} lacks {expect:?}"
    );
    assert!(!out.exists(), "{name}: output directory created");
    // Shown with `--nocapture`: the catalogue of docs/bad-input.md.
    println!(
        "{name}: {}",
        stderr.trim_end().replace(&*dir.to_string_lossy(), "DIR")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

fn refused(name: &str, scene: &str, expect: &str) {
    refused_with(name, scene.as_bytes(), &[], expect);
}

/// A scene of the floor, the given solids, and a light high above.
fn with_solids(solids: &str) -> String {
    format!(r#"{{"solids": [{FLOOR}, {solids}], "lights": [{{"point": [1, 1, 9]}}]}}"#)
}

/// A scene of the floor and one light.
fn with_light(light: &str) -> String {
    format!(r#"{{"solids": [{FLOOR}], "lights": [{light}]}}"#)
}

/// A scene of the floor and a mesh `x.obj` with the given text.
fn mesh(name: &str, obj: &str, expect: &str) {
    let scene = with_solids(r#"{"mesh": "x.obj"}"#);
    refused_with(name, scene.as_bytes(), &[("x.obj", obj.as_bytes())], expect);
}

#[test]
fn nan_string() {
    refused("nan", &with_light(r#"{"point": [0, "NaN", 1]}"#), "NaN");
}

#[test]
fn infinity_string() {
    refused(
        "inf",
        &with_light(r#"{"point": ["inf", 0, 1]}"#),
        "non-finite",
    );
}

#[test]
fn huge_exponent_literal() {
    // serde_json's arbitrary_precision keeps the literal as text; it is beyond MAX_EXPONENT.
    refused(
        "huge-exponent",
        &with_light(r#"{"point": [1e99999, 0, 1]}"#),
        "number too large for exact input",
    );
}

#[test]
fn too_many_digits() {
    let digits = "1".repeat(3000);
    refused(
        "digits",
        &with_light(&format!(r#"{{"point": [{digits}, 0, 1]}}"#)),
        "number too large for exact input",
    );
}

#[test]
fn unparsable_number() {
    refused(
        "unparsable",
        &with_light(r#"{"point": ["1.2.3", 0, 1]}"#),
        "not a number",
    );
}

#[test]
fn zero_denominator() {
    refused(
        "zero-denominator",
        &with_light(r#"{"point": ["1/0", 0, 1]}"#),
        "zero denominator",
    );
}

#[test]
fn non_planar_face() {
    // A tetrahedron-like polyhedron whose quadrilateral base is bent.
    refused(
        "non-planar",
        &with_solids(
            r#"{"polyhedron": {"vertices": [[0,0,1],[2,0,1],[2,2,2],[0,2,1],[1,1,3]],
                "faces": [[0,3,2,1],[0,1,4],[1,2,4],[2,3,4],[3,0,4]]}}"#,
        ),
        "vertices are not coplanar",
    );
}

#[test]
fn non_manifold_mesh() {
    // Three triangles on the edge 1-2.
    mesh(
        "non-manifold",
        "v 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\nv 0 0 2\nf 1 2 3\nf 2 4 3\nf 2 3 5\n",
        "belongs to more than two faces",
    );
}

#[test]
fn open_mesh() {
    // A tetrahedron with one face missing.
    mesh(
        "open",
        "v 0 0 1\nv 1 0 1\nv 0 1 1\nv 0 0 2\nf 1 3 2\nf 1 2 4\nf 2 3 4\n",
        "open surface",
    );
}

#[test]
fn mesh_index_out_of_range() {
    mesh(
        "obj-index",
        "v 0 0 1\nv 1 0 1\nv 0 1 1\nf 1 2 7\n",
        "x.obj:4: vertex index 7 out of range",
    );
}

#[test]
fn polyhedron_index_out_of_range() {
    refused(
        "polyhedron-index",
        &with_solids(
            r#"{"polyhedron": {"vertices": [[5,0,0],[6,0,0],[5,1,0],[5,0,1]],
                "faces": [[0,2,1],[0,1,3],[0,3,2],[1,2,9]]}}"#,
        ),
        "vertex index 9 out of range",
    );
}

#[test]
fn zero_area_face() {
    // Collinear vertices: no area.
    refused(
        "zero-area",
        &with_solids(r#"{"lamina": [[0,0,1],[1,0,1],[2,0,1]]}"#),
        "degenerate face",
    );
}

#[test]
fn repeated_vertex() {
    refused(
        "repeated",
        &with_solids(r#"{"lamina": [[0,0,1],[1,0,1],[1,1,1],[1,0,1]]}"#),
        "occurs twice",
    );
}

#[test]
fn self_intersecting_polygon() {
    // An asymmetric bow tie (a symmetric one has zero area: `DegenerateFace`).
    refused(
        "bow-tie",
        &with_solids(r#"{"lamina": [[0,0,1],[3,2,1],[3,0,1],[0,3,1]]}"#),
        "intersects itself",
    );
}

#[test]
fn interpenetrating_solids() {
    refused(
        "interpenetrating",
        &with_solids(
            r#"{"box": {"min": [0,0,0], "max": [2,2,2]}}, {"box": {"min": [1,1,1], "max": [3,3,3]}}"#,
        ),
        "solids 1 and 2 interpenetrate",
    );
}

#[test]
fn inverted_box() {
    refused(
        "inverted-box",
        &with_solids(r#"{"box": {"min": [0,0,0], "max": [1,1,-1]}}"#),
        "box min is not below max on axis 2",
    );
}

#[test]
fn inverted_orientation() {
    // A tetrahedron with every face clockwise seen from outside.
    refused(
        "inverted-orientation",
        &with_solids(
            r#"{"polyhedron": {"vertices": [[5,0,0],[6,0,0],[5,1,0],[5,0,1]],
                "faces": [[0,1,2],[0,3,1],[0,2,3],[1,3,2]]}}"#,
        ),
        "oriented inwards",
    );
}

#[test]
fn light_inside_solid() {
    let scene = format!(
        r#"{{"solids": [{FLOOR}, {{"box": {{"min": [0,0,0], "max": [2,2,2]}}}}],
            "lights": [{{"point": [1, "1/2", 1]}}]}}"#
    );
    refused(
        "light-inside",
        &scene,
        "light 0 lies (partly) inside solid 1",
    );
}

#[test]
fn zero_length_linear_light() {
    refused(
        "zero-length-light",
        &with_light(r#"{"linear": [[0,0,5],[0,0,5]]}"#),
        "zero-length linear light",
    );
}

#[test]
fn unknown_field() {
    refused(
        "unknown-field",
        &with_solids(r#"{"box": {"min": [0,0,0], "max": [1,1,1], "tint": "red"}}"#),
        "solids[1].box.tint",
    );
}

#[test]
fn malformed_json() {
    refused("malformed", r#"{"solids": [{"box": }]}"#, "malformed JSON");
}

#[test]
fn non_utf8_file() {
    refused_with(
        "non-utf8",
        b"{\"solids\": [], \"lights\": [{\"point\": [0, 0, \"\xff\"]}]}",
        &[],
        "is not UTF-8 text",
    );
}

#[test]
fn face_over_size_limit() {
    // One vertex more than MAX_FACE_VERTICES (4096); the count is checked before the geometry.
    let n = penumbra::scene::MAX_FACE_VERTICES + 1;
    let pts: Vec<String> = (0..n).map(|i| format!("[{i},{},1]", i * i)).collect();
    refused(
        "face-too-large",
        &with_solids(&format!(r#"{{"lamina": [{}]}}"#, pts.join(","))),
        "too large",
    );
}

#[test]
fn too_many_lights() {
    let n = penumbra::scene::MAX_LIGHTS + 1;
    let lights: Vec<String> = (0..n)
        .map(|i| format!(r#"{{"point": [{i}, 0, 9]}}"#))
        .collect();
    refused(
        "too-many-lights",
        &format!(
            r#"{{"solids": [{FLOOR}], "lights": [{}]}}"#,
            lights.join(",")
        ),
        "too large: lights (limit 10000)",
    );
}
