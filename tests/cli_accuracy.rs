//! `--arithmetic` and `penumbra bench accuracy` end to end.

use std::path::PathBuf;

use crate::common;

use crate::common::cli::penumbra;

fn tmp(name: &str) -> PathBuf {
    common::cli::tmp("acc", name)
}

fn report(dir: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap()).unwrap()
}

/// The always-exact modes switch the filters off: the same report as the filtered default
/// except the statistics, which say which mode ran and that no decision was filtered. Both
/// backends (`exact-num` runs the crate compiled on num-rational) take the same decisions.
#[test]
fn exact_arithmetic_gives_the_same_report() {
    let scene = format!("{}/examples/scenes/boxes.json", env!("CARGO_MANIFEST_DIR"));
    let a = tmp("filtered");
    let (code, _, err) = penumbra(&["shadows", &scene, "--out", a.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let mut ra = report(&a);
    assert_eq!(ra["stats"]["arithmetic"], "filtered");
    ra.as_object_mut().unwrap().remove("stats");
    let own = format!("exact-{}", penumbra::num::BACKEND);
    let mut modes = vec![("exact", own.clone()), (own.as_str(), own.clone())];
    if cfg!(all(feature = "rug", feature = "exact-num")) {
        modes.push(("exact-num", "exact-num".to_string()));
    }
    let mut decisions = Vec::new();
    for (flag, name) in &modes {
        let b = tmp(&format!("mode-{flag}"));
        let (code, _, err) = penumbra(&[
            "shadows",
            &scene,
            "--out",
            b.to_str().unwrap(),
            "--arithmetic",
            flag,
        ]);
        assert_eq!(code, 0, "{flag}: {err}");
        let mut rb = report(&b);
        assert_eq!(rb["stats"]["arithmetic"], name.as_str(), "{flag}");
        for (_, v) in rb["stats"]["predicates"]["predicates"].as_object().unwrap() {
            assert_eq!(v["filtered"], 0, "{flag}: {v}");
        }
        decisions.push(rb["stats"]["predicates"].clone());
        rb.as_object_mut().unwrap().remove("stats");
        assert_eq!(ra, rb, "{flag}");
        let _ = std::fs::remove_dir_all(b);
    }
    assert!(decisions.windows(2).all(|w| w[0] == w[1]), "{decisions:?}");
    let _ = std::fs::remove_dir_all(a);
}

/// A mode of the other backend that the build does not carry is refused, not substituted.
#[cfg(not(all(feature = "rug", feature = "exact-num")))]
#[test]
fn a_mode_the_build_lacks_is_refused() {
    let scene = format!("{}/examples/scenes/boxes.json", env!("CARGO_MANIFEST_DIR"));
    let out = tmp("lacking");
    let other = if cfg!(feature = "rug") {
        "exact-num"
    } else {
        "exact-rug"
    };
    let (code, _, err) = penumbra(&[
        "shadows",
        &scene,
        "--out",
        out.to_str().unwrap(),
        "--arithmetic",
        other,
    ]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("is not in this build"), "{err}");
    assert!(!out.exists(), "nothing written");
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
        err.contains(
            "\"float\" is not an arithmetic mode (f64, filtered, exact, exact-rug, exact-num)"
        ),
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
    let modes = penumbra::io::mode::Mode::available_modes();
    assert_eq!(rows.len(), 2 * modes.len(), "two families × every mode");
    if cfg!(all(feature = "rug", feature = "exact-num")) {
        assert_eq!(modes.len(), 4, "the default build has all four modes");
    }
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
        assert!(modes.iter().any(|x| x.name() == m), "{m}");
        assert_eq!(r["backend"], backend);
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
    let data: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("accuracy.json")).unwrap()).unwrap();
    assert_eq!(
        data["rows"].as_array().map(Vec::len),
        Some(penumbra::io::mode::Mode::available_modes().len())
    );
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
