//! `--arithmetic` and `penumbra bench accuracy` end to end.

use std::path::PathBuf;

mod common;

use common::cli::penumbra;

fn tmp(name: &str) -> PathBuf {
    common::cli::tmp("acc", name)
}

fn report(dir: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap()
}

/// `--arithmetic exact` switches the filters off: the same report except the statistics,
/// which say so (no filtered decision).
#[test]
fn exact_arithmetic_gives_the_same_report() {
    let scene = format!("{}/examples/scenes/boxes.json", env!("CARGO_MANIFEST_DIR"));
    let (a, b) = (tmp("filtered"), tmp("exact"));
    let (code, _, err) = penumbra(&["shadows", &scene, "--out", a.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let (code, _, err) = penumbra(&[
        "shadows",
        &scene,
        "--out",
        b.to_str().unwrap(),
        "--arithmetic",
        "exact",
    ]);
    assert_eq!(code, 0, "{err}");
    let (mut ra, mut rb) = (report(&a), report(&b));
    assert_eq!(ra["stats"]["arithmetic"], "filtered");
    assert_eq!(rb["stats"]["arithmetic"], "exact");
    for (_, v) in rb["stats"]["predicates"]["predicates"].as_object().unwrap() {
        assert_eq!(v["filtered"], 0, "{v}");
    }
    ra.as_object_mut().unwrap().remove("stats");
    rb.as_object_mut().unwrap().remove("stats");
    assert_eq!(ra, rb);
    for d in [a, b] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn unknown_arithmetic_is_refused() {
    let scene = format!("{}/examples/scenes/boxes.json", env!("CARGO_MANIFEST_DIR"));
    let out = tmp("bogus");
    let (code, _, err) = penumbra(&[
        "shadows",
        &scene,
        "--out",
        out.to_str().unwrap(),
        "--arithmetic",
        "float",
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("\"float\" is not one of f64, filtered, exact"),
        "{err}"
    );
    assert!(!out.exists(), "nothing written");
}

#[cfg(feature = "proptest")]
#[test]
fn bench_accuracy_json_rows() {
    let (code, out, err) = penumbra(&[
        "bench",
        "accuracy",
        "--json",
        "--cases",
        "1",
        "--family",
        "regulus",
        "--family",
        "grid-boxes",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON on stdout");
    let rows = v.as_array().expect("an array");
    assert_eq!(rows.len(), 6, "two families × three modes");
    let backend = penumbra::num::BACKEND;
    for r in rows {
        for k in ["family", "mode", "cases", "wrong", "seconds", "decisions"] {
            assert!(r.get(k).is_some(), "{k} in {r}");
        }
        assert_eq!(r["cases"], 1);
        // an exact mode never decides by the filter or by plain f64; the f64 mode never by
        // the filter (the stabber's exact null space still counts its one exact decision)
        let d = &r["decisions"];
        match r["mode"].as_str().unwrap() {
            "f64" => assert_eq!(d["filtered"], 0),
            "filtered" => assert_eq!(d["unchecked"], 0),
            _ => assert_eq!(
                (d["filtered"].as_u64(), d["unchecked"].as_u64()),
                (Some(0), Some(0))
            ),
        }
        let m = r["mode"].as_str().unwrap();
        assert!(
            ["f64", "filtered", &format!("exact-{backend}")].contains(&m),
            "{m}"
        );
    }
}

#[cfg(feature = "proptest")]
#[test]
fn bench_accuracy_writes_the_report() {
    let dir = tmp("report");
    let (code, out, err) = penumbra(&[
        "bench",
        "accuracy",
        "--cases",
        "1",
        "--family",
        "regulus",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("regulus"), "{out}");
    let md = std::fs::read_to_string(dir.join("accuracy.md")).unwrap();
    assert!(md.contains("| regulus | filtered | 1 | 0 |"), "{md}");
    let svg = std::fs::read_to_string(dir.join("accuracy.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("regulus"));
    let backend = penumbra::num::BACKEND;
    assert!(dir.join(format!("accuracy-{backend}.json")).exists());
    let _ = std::fs::remove_dir_all(dir);
}

#[cfg(feature = "proptest")]
#[test]
fn bench_accuracy_bad_arguments() {
    let (code, _, err) = penumbra(&["bench", "accuracy", "--family", "nope", "--json"]);
    assert_eq!(code, 2);
    assert!(err.contains("unknown family"), "{err}");
    let (code, _, err) = penumbra(&["bench", "accuracy", "--cases", "0"]);
    assert_eq!(code, 2);
    assert!(err.contains("--cases"), "{err}");
}
