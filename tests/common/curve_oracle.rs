//! The SymPy oracle of curve arrangements (`tests/oracle/curve_arrangement_oracle.py`): counts
//! computed from resultants and exact real roots, independently of `CurveArrangement`.

use penumbra::arrangement::ParamCurve;
use penumbra::num::{to_ratio_string, Poly, Surd, Q};
use serde_json::{json, Value};
use std::io::Write;

fn coeffs(p: &Poly<Q>) -> Value {
    json!(p.coeffs().iter().map(to_ratio_string).collect::<Vec<_>>())
}

fn surd(s: &Surd<Q>) -> Value {
    let (a, b, d) = s.quadratic().expect("a curve's ends lie in one field");
    json!([to_ratio_string(a), to_ratio_string(b), to_ratio_string(d)])
}

/// `(vertices, edges, faces, max_multiplicity)` of the curves' arrangement by SymPy.
pub fn sympy_counts(curves: &[ParamCurve]) -> (usize, usize, usize, usize) {
    let input = json!({
        "curves": curves.iter().map(|c| {
            let [x, y, w] = c.coords();
            let [lo, hi] = c.interval();
            json!({"x": coeffs(x), "y": coeffs(y), "w": coeffs(w), "lo": surd(lo), "hi": surd(hi)})
        }).collect::<Vec<_>>()
    });
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/oracle/curve_arrangement_oracle.py"
    );
    let mut child = std::process::Command::new("python3")
        .arg(script)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("run python3 (pip install sympy)");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(input.to_string().as_bytes())
        .expect("write the curves");
    let out = child.wait_with_output().expect("the oracle's output");
    assert!(
        out.status.success(),
        "curve oracle failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).expect("JSON from the oracle");
    let n = |k: &str| v[k].as_u64().expect("a count") as usize;
    (n("vertices"), n("edges"), n("faces"), n("max_multiplicity"))
}
