//! The command line on good and bad input: bad input exits with code 2, a message on stderr,
//! nothing on stdout, and never a panic.

use std::io::Write;
use std::process::Command;

/// `penumbra stab FILE` on `input` written to a directory of its own: one per call, as the
/// tests of this binary run in parallel in one process and two of them may write the same
/// input (a directory named after the input alone was removed under a concurrent run).
fn run(input: &[u8]) -> (i32, String, String) {
    static CALLS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("penumbra-cli-{}-{call}", std::process::id()));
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

/// `penumbra ARGS`: (exit code, stdout, stderr).
fn cli(args: &[&str]) -> (i32, String, String) {
    crate::common::cli::penumbra(args)
}

#[test]
fn every_command_has_its_own_help() {
    // (command, options its help must name)
    let commands: [(&[&str], &[&str]); 6] = [
        (
            &["shadows"],
            &["--out", "--threads", "--arithmetic", "--timings", "<SCENE>"],
        ),
        (&["demo"], &["--out", "demo-out", "--threads"]),
        (&["stab"], &["<FILE>"]),
        (&["arrange"], &["<FILE>", "--compare", "cgal"]),
        (
            &["bench", "accuracy"],
            &["--quick", "--json", "--cases", "--family", "--out"],
        ),
        (&["completions"], &["bash", "zsh", "fish"]),
    ];
    for (cmd, options) in commands {
        let mut args = cmd.to_vec();
        args.push("--help");
        let (code, out, err) = cli(&args);
        assert_eq!(code, 0, "{cmd:?} --help: {err}");
        for o in options {
            assert!(out.contains(o), "{cmd:?} --help names {o}:\n{out}");
        }
    }
    let (code, out, _) = cli(&["--help"]);
    assert_eq!(code, 0);
    for c in ["shadows", "demo", "stab", "arrange", "bench", "completions"] {
        assert!(out.contains(c), "the top help lists {c}");
    }
    let (code, out, _) = cli(&["--version"]);
    assert_eq!(
        (code, out.trim()),
        (0, concat!("penumbra ", env!("CARGO_PKG_VERSION")))
    );
}

#[test]
fn usage_errors_exit_2_with_the_message_on_stderr() {
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/scenes/boxes.json");
    for (args, says) in [
        (&["frobnicate"][..], "frobnicate"),
        (&[][..], "Usage"),
        (&["shadows", scene][..], "--out"),
        (
            &[
                "shadows",
                scene,
                "--out",
                "/tmp/penumbra-never",
                "--threads",
                "0",
            ][..],
            "--threads",
        ),
        (
            &["shadows", scene, "--out", "/tmp/penumbra-never", "--bogus"][..],
            "--bogus",
        ),
        (&["arrange", "x.json", "--compare", "leda"][..], "leda"),
        (&["completions", "tcsh"][..], "tcsh"),
        (&["bench", "accuracy", "--cases", "many"][..], "--cases"),
    ] {
        let (code, out, err) = cli(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?}: nothing on stdout");
        assert!(err.contains(says), "{args:?}: {err}");
    }
    assert!(!std::path::Path::new("/tmp/penumbra-never").exists());
}

#[test]
fn completion_scripts_name_the_commands_and_their_options() {
    // a closed pipe ends the output without a panic
    let mut child = Command::new(env!("CARGO_BIN_EXE_penumbra"))
        .args(["completions", "bash"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    assert!(!String::from_utf8_lossy(&out.stderr).contains("panicked"));
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let (code, out, err) = cli(&["completions", shell]);
        assert_eq!(code, 0, "{shell}: {err}");
        // (fish names long options without their dashes)
        for word in ["shadows", "demo", "arrange", "arithmetic", "threads"] {
            assert!(out.contains(word), "{shell} completions name {word}");
        }
    }
}
