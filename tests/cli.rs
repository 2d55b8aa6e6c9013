//! The command line on good and bad input: bad input exits with code 2, a message on stderr,
//! nothing on stdout, and never a panic.

use std::io::Write;
use std::process::Command;

fn run(input: &[u8]) -> (i32, String, String) {
    let dir = std::env::temp_dir().join(format!(
        "penumbra-cli-{}-{}",
        std::process::id(),
        rand_suffix(input)
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("in.json");
    std::fs::File::create(&f).unwrap().write_all(input).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_penumbra"))
        .arg("stab")
        .arg(&f)
        .output()
        .unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn rand_suffix(b: &[u8]) -> u64 {
    b.iter().fold(1469598103934665603u64, |h, &x| {
        (h ^ x as u64).wrapping_mul(1099511628211)
    })
}

#[test]
fn shipped_example_gives_two_lines() {
    let text = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/stab-four-lines.json"
    ))
    .unwrap();
    let (code, out, _) = run(&text);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["kind"], "finite");
    assert_eq!(v["count"], 2);
}

#[test]
fn bad_inputs_exit_2() {
    let l = r#"[[0,0,0],[1,0,0]]"#;
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("malformed JSON", b"{\"lines\": [".to_vec()),
        ("not UTF-8", vec![0xff, 0xfe, 0x00]),
        (
            "three items",
            format!("{{\"lines\": [{l},{l},{l}]}}").into_bytes(),
        ),
        (
            "five items",
            format!("{{\"lines\": [{l},{l},{l},{l},{l}]}}").into_bytes(),
        ),
        (
            "unknown field",
            format!("{{\"lines\": [{l},{l},{l},{l}], \"extra\": 1}}").into_bytes(),
        ),
        (
            "misspelt key",
            format!("{{\"line\": [{l},{l},{l},{l}]}}").into_bytes(),
        ),
        (
            "NaN string",
            format!("{{\"lines\": [[[\"NaN\",0,0],[1,0,0]],{l},{l},{l}]}}").into_bytes(),
        ),
        (
            "infinite",
            format!("{{\"lines\": [[[\"inf\",0,0],[1,0,0]],{l},{l},{l}]}}").into_bytes(),
        ),
        (
            "huge exponent",
            format!("{{\"lines\": [[[1e999999,0,0],[1,0,0]],{l},{l},{l}]}}").into_bytes(),
        ),
        (
            "equal points",
            format!("{{\"lines\": [[[1,2,3],[1,2,3]],{l},{l},{l}]}}").into_bytes(),
        ),
        (
            "two coordinates",
            format!("{{\"lines\": [[[1,2],[1,2,3]],{l},{l},{l}]}}").into_bytes(),
        ),
        (
            "zero denominator",
            format!("{{\"lines\": [[[\"1/0\",0,0],[1,0,0]],{l},{l},{l}]}}").into_bytes(),
        ),
        (
            "bool coordinate",
            format!("{{\"lines\": [[[true,0,0],[1,0,0]],{l},{l},{l}]}}").into_bytes(),
        ),
        ("top-level array", b"[1,2,3]".to_vec()),
    ];
    for (what, input) in cases {
        let (code, out, err) = run(&input);
        assert_eq!(code, 2, "{what}: exit code (stderr: {err})");
        assert!(out.is_empty(), "{what}: stdout must be empty");
        assert!(err.starts_with("penumbra: "), "{what}: message {err:?}");
        assert!(!err.contains("panicked"), "{what}: {err}");
    }
}

#[test]
fn missing_file_and_usage_exit_2() {
    let out = Command::new(env!("CARGO_BIN_EXE_penumbra"))
        .args(["stab", "/nonexistent/x.json"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = Command::new(env!("CARGO_BIN_EXE_penumbra"))
        .arg("frobnicate")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn output_is_deterministic() {
    let text = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/stab-four-lines.json"
    ))
    .unwrap();
    let a = run(&text).1;
    let b = run(&text).1;
    assert_eq!(a, b);
}
