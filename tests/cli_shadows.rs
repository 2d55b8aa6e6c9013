//! `penumbra shadows` and `penumbra demo` end to end: the files written, the report's schema,
//! byte-identical output across thread counts, and bad input (exit code 2, a message, nothing
//! written).

use std::path::{Path, PathBuf};

use crate::common;

use crate::common::cli::penumbra;

fn tmp(name: &str) -> PathBuf {
    common::cli::tmp("shadows", name)
}

fn example(name: &str) -> String {
    format!("{}/examples/scenes/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn report(dir: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap()
}

#[test]
fn shadows_writes_report_and_pictures() {
    let out = tmp("boxes");
    let (code, stdout, stderr) = penumbra(&[
        "shadows",
        &example("boxes.json"),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("22 receivers"), "{stdout}");
    let r = report(&out);
    assert_eq!(r["schema_version"], 7, "the layout of docs/report.md");
    // Every polygon is a receiver: floor lamina 2 + three boxes 3·6 + tilted lamina 2.
    let recv = r["receivers"].as_array().unwrap();
    assert_eq!(recv.len(), 22);
    for x in recv {
        for key in [
            "solid",
            "face",
            "normal",
            "polygon",
            "shadow_edges",
            "faces",
            "arrangement",
        ] {
            assert!(x.get(key).is_some(), "receiver lacks {key}");
        }
        for f in x["faces"].as_array().unwrap() {
            assert!(f["outer"].as_array().unwrap().len() >= 3);
            assert!(f["holes"].is_array() && f["lights_seen"].is_array());
        }
        for e in x["shadow_edges"].as_array().unwrap() {
            assert_eq!(e["kind"], "segment");
            assert_eq!(e["endpoints"]["exact"].as_array().unwrap().len(), 2);
            assert_eq!(e["delimiters"].as_array().unwrap().len(), 2);
        }
    }
    assert!(r["boundary_tolerance"].as_f64().unwrap() < 1e-12);
    assert_eq!(r["stats"]["stabbers"], 0);
    assert!(r["stats"].get("time_ms").is_none());
    // The scene seen from each light, and one picture per receiver with shadow edges.
    assert!(out.join("light-0.svg").exists() && out.join("light-1.svg").exists());
    let with_edges = recv
        .iter()
        .filter(|x| !x["shadow_edges"].as_array().unwrap().is_empty())
        .count();
    let svgs = std::fs::read_dir(&out)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .starts_with("receiver-")
        })
        .count();
    // an SVG and a PNG per receiver with shadow edges
    assert_eq!(svgs, 2 * with_edges);
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn report_is_byte_identical_across_runs_and_threads() {
    for scene in ["boxes.json", "linear-face.json"] {
        let a = tmp("det-a");
        let b = tmp("det-b");
        for (dir, threads) in [(&a, "1"), (&b, "2")] {
            let (code, _, stderr) = penumbra(&[
                "shadows",
                &example(scene),
                "--out",
                dir.to_str().unwrap(),
                "--threads",
                threads,
            ]);
            assert_eq!(code, 0, "{scene}: {stderr}");
        }
        let mut files: Vec<_> = std::fs::read_dir(&a)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        files.sort();
        assert!(files.len() >= 2, "{scene}: {files:?}");
        for f in files {
            assert_eq!(
                std::fs::read(a.join(&f)).unwrap(),
                std::fs::read(b.join(&f)).unwrap(),
                "{scene}: {f:?}"
            );
        }
        let _ = std::fs::remove_dir_all(&a);
        let _ = std::fs::remove_dir_all(&b);
    }
}

/// The linear-light scenes: every claim of the report about a linear light (critical points,
/// endpoint, traced, conic, planar and contact shadow edges) checked exactly by an independent SymPy
/// script reading the scene file itself (`tests/oracle/linear_report_oracle.py`), and the
/// report's counts consistent with its lists.
#[test]
fn linear_light_report_agrees_with_sympy() {
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/oracle/linear_report_oracle.py"
    );
    let mut conics = 0;
    let mut planar = 0;
    let mut contact = 0;
    let mut critical = 0;
    let mut counted_faces = 0;
    for scene in [
        "linear-short.json",
        "linear-tetrahedra.json",
        "linear-face.json",
    ] {
        let out = tmp(scene);
        let (code, stdout, stderr) =
            penumbra(&["shadows", &example(scene), "--out", out.to_str().unwrap()]);
        assert_eq!(code, 0, "{scene}: {stderr}");
        assert!(
            stdout.contains("0 point, 1 linear and 0 area light(s)"),
            "{stdout}"
        );
        let r = report(&out);
        let lights = r["lights"].as_array().unwrap();
        assert_eq!(lights.len(), 1);
        let l = &lights[0];
        assert_eq!(l["kind"], "linear");
        let cps = l["critical_points"].as_array().unwrap();
        assert_eq!(l["intervals"].as_u64().unwrap() as usize, {
            // coincident critical points share one bound; the ends are bounds already
            let mut ts: Vec<&str> = cps
                .iter()
                .map(|c| c["t"]["exact"].as_str().unwrap())
                .filter(|t| *t != "0" && *t != "1")
                .collect();
            ts.dedup();
            ts.len() + 1
        });
        for kind in ["ev", "eee", "face"] {
            let n = cps.iter().filter(|c| c["kind"] == kind).count();
            assert_eq!(
                r["stats"]["critical_points"][kind].as_u64().unwrap() as usize,
                n
            );
        }
        critical += cps.len();
        assert_eq!(r["stats"]["stabbers"], l["search"]["stabbers"]);
        let mut listed = 0;
        let mut conic_edges = 0;
        for rc in r["receivers"].as_array().unwrap() {
            let lin: Vec<_> = rc["shadow_edges"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|e| e.get("source").is_some())
                .collect();
            let n_conic = lin.iter().filter(|e| e["kind"] == "conic").count();
            assert_eq!(
                rc["arrangement"]["conic_edges"].as_u64().unwrap() as usize,
                n_conic
            );
            if n_conic > 0 {
                assert_eq!(rc["arrangement"]["decided_in"], "curve parameters");
            }
            listed += lin.len();
            conic_edges += lin.iter().filter(|e| e["kind"] == "conic").count();
            planar += lin
                .iter()
                .filter(|e| e["source"].get("planar").is_some())
                .count();
            contact += lin.iter().filter(|e| e["source"] == "contact").count();
            // every receiver lists its bounded faces, each with what it sees of every light
            let faces = rc["faces"].as_array().expect("faces");
            assert_eq!(
                faces.len() as u64 + 1,
                rc["arrangement"]["faces"].as_u64().unwrap()
            );
            for f in faces {
                assert!(f["outer"].as_array().unwrap().len() >= 3);
                assert!(f["holes"].is_array());
                assert_eq!(f["sample_point"].as_array().unwrap().len(), 3);
                let lights = f["lights"].as_array().unwrap();
                assert_eq!(lights.len(), r["lights"].as_array().unwrap().len());
                let seen: Vec<u64> = lights
                    .iter()
                    .filter(|e| match e["kind"].as_str().unwrap() {
                        "point" => e["seen"] == true,
                        "linear" => !e["parts"].as_array().unwrap().is_empty(),
                        k => panic!("kind {k}"),
                    })
                    .map(|e| e["light"].as_u64().unwrap())
                    .collect();
                let listed_seen: Vec<u64> = f["lights_seen"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|v| v.as_u64().unwrap())
                    .collect();
                assert_eq!(seen, listed_seen);
            }
            if n_conic > 0 {
                counted_faces += faces.len();
            }
            if !lin.is_empty() {
                let (s, f) = (&rc["solid"], &rc["face"]);
                assert!(out.join(format!("receiver-{s}-{f}.svg")).exists());
            }
        }
        assert_eq!(
            r["stats"]["linear_light_shadow_edges"].as_u64().unwrap() as usize,
            listed
        );
        assert_eq!(r["stats"]["conics"].as_u64().unwrap() as usize, conic_edges);
        assert_eq!(
            l["shadow_edges"]["conics"].as_u64().unwrap() as usize,
            conic_edges
        );
        conics += conic_edges;
        let o = std::process::Command::new("python3")
            .arg(script)
            .arg(example(scene))
            .arg(out.join("report.json"))
            .output()
            .expect("run python3 (pip install sympy)");
        assert!(
            o.status.success(),
            "{scene}: SymPy disagrees:\n{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        );
        let _ = std::fs::remove_dir_all(&out);
    }
    // the scenes exercise every kind of edge the report can hold
    assert!(
        conics >= 1 && planar >= 1 && contact >= 2 && critical >= 10 && counted_faces >= 5,
        "{conics} {planar} {contact} {critical} {counted_faces}"
    );
}

#[test]
fn timings_on_request() {
    let out = tmp("timings");
    assert_eq!(
        penumbra(&[
            "shadows",
            &example("two-tetrahedra.json"),
            "--out",
            out.to_str().unwrap(),
            "--timings"
        ])
        .0,
        0
    );
    assert!(report(&out)["stats"]["time_ms"]["visibility_maps"].is_number());
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn demo_writes_every_scene() {
    let out = tmp("demo");
    let (code, stdout, stderr) = penumbra(&["demo", "--out", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{stderr}");
    for name in ["two-tetrahedra", "boxes"] {
        assert!(stdout.contains(name));
        assert!(out.join(name).join("report.json").exists());
        assert!(out.join(name).join("light-0.svg").exists());
    }
    // the linear-light figures: a receiver picture with the light's edges on the floor
    for name in ["linear-short", "linear-tetrahedra", "linear-face"] {
        assert!(stdout.contains(name), "{stdout}");
        let r = report(&out.join(name));
        assert_eq!(r["lights"][0]["kind"], "linear");
        assert!(out.join(name).join("receiver-0-0.svg").exists());
    }
    let _ = std::fs::remove_dir_all(&out);
}

/// Bad input: exit code 2, a message naming the problem, and the output directory untouched.
fn refused(name: &str, scene: &[u8], expect: &str) {
    let dir = tmp(&format!("bad-{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("scene.json");
    std::fs::write(&file, scene).unwrap();
    let out = dir.join("out");
    let (code, stdout, stderr) = penumbra(&[
        "shadows",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 2, "{name}: {stderr}");
    assert!(stdout.is_empty(), "{name}: {stdout}");
    assert!(
        stderr.contains(expect),
        "{name}: {stderr:?} lacks {expect:?}"
    );
    assert!(!stderr.contains("panicked"), "{name}");
    assert!(!out.exists(), "{name}: output written");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_writes_nothing() {
    let floor = r#"{"lamina": [[-4,-4,0],[4,-4,0],[4,4,0],[-4,4,0]]}"#;
    refused("json", b"{\"solids\": [", "JSON");
    refused("utf8", b"{\"solids\": [\xff]}", "UTF-8");
    refused(
        "unknown-field",
        format!(r#"{{"solids": [{floor}], "lights": [{{"point": [0,0,1], "colour": 1}}]}}"#)
            .as_bytes(),
        "colour",
    );
    refused(
        "nan",
        format!(r#"{{"solids": [{floor}], "lights": [{{"point": [0,"NaN",1]}}]}}"#).as_bytes(),
        "NaN",
    );
    refused(
        "inverted-box",
        br#"{"solids": [{"box": {"min": [0,0,0], "max": [1,-1,1]}}], "lights": []}"#,
        "box",
    );
    refused(
        "light-inside",
        br#"{"solids": [{"box": {"min": [0,0,0], "max": [2,2,2]}}], "lights": [{"point": [1,1,1]}]}"#,
        "light",
    );
    let (code, _, stderr) = penumbra(&[
        "shadows",
        "/nonexistent/scene.json",
        "--out",
        "/tmp/penumbra-never",
    ]);
    assert_eq!(code, 2);
    assert!(stderr.contains("nonexistent"));
    assert!(!Path::new("/tmp/penumbra-never").exists());
    assert_eq!(penumbra(&["shadows", &example("boxes.json")]).0, 2); // no --out
    assert_eq!(
        penumbra(&[
            "shadows",
            &example("boxes.json"),
            "--out",
            "/tmp/x",
            "--threads",
            "0"
        ])
        .0,
        2
    );
}
