//! Running the `penumbra` binary from integration tests.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::Command;

/// A fresh, absent temporary directory `penumbra-{prefix}-{pid}-{name}`.
pub fn tmp(prefix: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("penumbra-{prefix}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// Runs `penumbra ARGS`: (exit code, stdout, stderr).
pub fn penumbra(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_penumbra"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}
