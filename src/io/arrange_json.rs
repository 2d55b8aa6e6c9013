//! The `arrange` command: an exact arrangement of segments (and conic arcs) from JSON,
//! optionally compared with CGAL's (`--compare cgal`, feature `cgal`). Format in
//! `docs/cli.md`.

use crate::arrangement::{Arrangement, CurveArrangement, ParamCurve};
use crate::compare::ArrangementSummary;
use crate::kernel::Point2;
use crate::num::{rational_from_json, Poly, RationalBackend, Surd, Q};
use serde_json::{json, Map, Value};

/// Which implementation to compare with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompareWith {
    /// CGAL 5.5's `Arrangement_2` (needs the `cgal` feature).
    Cgal,
}

/// Input as parsed: segments, isolated points and arcs.
#[derive(Clone, Debug)]
pub struct Input {
    /// `"segments"`.
    pub segments: Vec<[Point2<Q>; 2]>,
    /// `"points"`.
    pub points: Vec<Point2<Q>>,
    /// `"arcs"`: conic arcs (or segments) as parametrized curves.
    pub arcs: Vec<ParamCurve>,
}

/// A parameter bound: a number, or `[a, b, d]` for `a + b√d`.
fn bound(v: &Value, what: &str) -> Result<Surd<Q>, String> {
    let r = |x: &Value| rational_from_json::<Q>(x).map_err(|e| format!("{what}: {e}"));
    match v {
        Value::Array(a) if a.len() == 3 => {
            let d = r(&a[2])?;
            if d < Q::from_i64_exact(0) {
                return Err(format!("{what}: negative radicand"));
            }
            Ok(Surd::new(r(&a[0])?, r(&a[1])?, d))
        }
        Value::Array(_) => Err(format!("{what}: expected a number or [a, b, d]")),
        _ => Ok(Surd::rational(r(v)?)),
    }
}

/// `{"x": [c0, c1, c2], "y": [...], "w": [...], "t": [lo, hi]}`.
fn arc(v: &Value, what: &str) -> Result<ParamCurve, String> {
    let o = v
        .as_object()
        .ok_or_else(|| format!("{what}: expected {{\"x\", \"y\", \"w\", \"t\"}}"))?;
    if let Some(k) = o
        .keys()
        .find(|k| !["x", "y", "w", "t"].contains(&k.as_str()))
    {
        return Err(format!("{what}: unknown field {k:?}"));
    }
    let poly = |k: &str| -> Result<Poly<Q>, String> {
        let a = o
            .get(k)
            .and_then(Value::as_array)
            .filter(|a| a.len() <= 3)
            .ok_or_else(|| format!("{what}.{k}: expected at most 3 coefficients"))?;
        let c = a
            .iter()
            .map(|x| rational_from_json::<Q>(x).map_err(|e| format!("{what}.{k}: {e}")))
            .collect::<Result<Vec<Q>, String>>()?;
        Ok(Poly::new(c))
    };
    let t = o
        .get("t")
        .and_then(Value::as_array)
        .filter(|a| a.len() == 2)
        .ok_or_else(|| format!("{what}.t: expected [lo, hi]"))?;
    let (lo, hi) = (
        bound(&t[0], &format!("{what}.t[0]"))?,
        bound(&t[1], &format!("{what}.t[1]"))?,
    );
    ParamCurve::new([poly("x")?, poly("y")?, poly("w")?], lo, hi)
        .map_err(|e| format!("{what}: {e}"))
}

fn point(v: &Value, what: &str) -> Result<Point2<Q>, String> {
    let a = v
        .as_array()
        .filter(|a| a.len() == 2)
        .ok_or_else(|| format!("{what}: expected [x, y]"))?;
    let c = |i: usize| rational_from_json::<Q>(&a[i]).map_err(|e| format!("{what}: {e}"));
    Ok(Point2::new([c(0)?, c(1)?]))
}

/// Parses `{"segments": [[[x, y], [x, y]], ...], "points": [[x, y], ...], "arcs": [...]}`
/// (all optional; unknown fields are errors; arcs as in `docs/cli.md`).
pub fn parse(text: &str) -> Result<Input, String> {
    let v: Value = serde_json::from_str(text).map_err(|e| format!("invalid JSON: {e}"))?;
    let obj: &Map<String, Value> = v.as_object().ok_or("expected a JSON object")?;
    if let Some(k) = obj
        .keys()
        .find(|k| !["segments", "points", "arcs"].contains(&k.as_str()))
    {
        return Err(format!("unknown field {k:?}"));
    }
    let list = |k: &str| -> Result<Vec<Value>, String> {
        match obj.get(k) {
            None => Ok(Vec::new()),
            Some(Value::Array(a)) => Ok(a.clone()),
            Some(_) => Err(format!("{k}: expected an array")),
        }
    };
    let mut segs = Vec::new();
    for (i, s) in list("segments")?.iter().enumerate() {
        let a = s
            .as_array()
            .filter(|a| a.len() == 2)
            .ok_or_else(|| format!("segments[{i}]: expected [[x, y], [x, y]]"))?;
        segs.push([
            point(&a[0], &format!("segments[{i}][0]"))?,
            point(&a[1], &format!("segments[{i}][1]"))?,
        ]);
    }
    let pts = list("points")?
        .iter()
        .enumerate()
        .map(|(i, p)| point(p, &format!("points[{i}]")))
        .collect::<Result<_, _>>()?;
    let arcs = list("arcs")?
        .iter()
        .enumerate()
        .map(|(i, a)| arc(a, &format!("arcs[{i}]")))
        .collect::<Result<_, _>>()?;
    Ok(Input {
        segments: segs,
        points: pts,
        arcs,
    })
}

/// Counts of a curve arrangement, with the keys of [`ArrangementSummary::counts_json`].
fn curve_counts(a: &CurveArrangement) -> Value {
    json!({
        "vertices": a.num_vertices(),
        "edges": a.num_edges(),
        "faces": a.num_faces(),
        "isolated_vertices": a.vertices.iter().filter(|v| v.degree == 0).count(),
        "max_multiplicity": a.max_multiplicity(),
    })
}

/// All input curves: the segments (zero-length ones are points) and the arcs.
fn all_curves(input: &Input) -> (Vec<ParamCurve>, Vec<Point2<Q>>) {
    let mut points = input.points.clone();
    let mut curves = Vec::new();
    for [a, b] in &input.segments {
        match ParamCurve::segment(a, b) {
            Ok(c) => curves.push(c),
            Err(_) => points.push(a.clone()),
        }
    }
    curves.extend(input.arcs.iter().cloned());
    (curves, points)
}

/// Runs the command on the file's text: the JSON output, or the error message.
pub fn run_arrange(text: &str, compare: Option<CompareWith>) -> Result<Value, String> {
    if compare.is_some() && !cfg!(feature = "cgal") {
        return Err("--compare cgal: built without the `cgal` feature".into());
    }
    let input = parse(text)?;
    let mut out = Map::new();
    if !input.arcs.is_empty() {
        let (curves, points) = all_curves(&input);
        out.insert(
            "ours".into(),
            curve_counts(&CurveArrangement::build(&curves, &points)),
        );
        if compare == Some(CompareWith::Cgal) {
            if !points.is_empty() {
                return Err("--compare cgal: isolated points with arcs are not compared".into());
            }
            compare_cgal_arcs(&curves, &mut out)?;
        }
        return Ok(Value::Object(out));
    }
    let (segs, pts) = (&input.segments, &input.points);
    let ours = ArrangementSummary::of(&Arrangement::build(segs, pts));
    out.insert("ours".into(), ours.counts_json());
    if compare == Some(CompareWith::Cgal) {
        compare_cgal(segs, pts, &ours, &mut out)?;
    }
    Ok(Value::Object(out))
}

#[cfg(feature = "cgal")]
fn compare_cgal_arcs(curves: &[ParamCurve], out: &mut Map<String, Value>) -> Result<(), String> {
    let theirs = crate::compare::cgal::conic_arrangement(curves).map_err(|e| e.to_string())?;
    out.insert(
        "cgal".into(),
        json!({
            "vertices": theirs.num_vertices,
            "edges": theirs.num_edges,
            "faces": theirs.num_faces,
            "isolated_vertices": theirs.num_isolated,
            "max_multiplicity": theirs.edges.iter().map(|e| e.multiplicity).max().unwrap_or(0),
        }),
    );
    let opts = crate::arrangement::CurveOptions { x_monotone: true };
    let split = CurveArrangement::build_with(curves, &[], &opts);
    out.insert("ours_x_monotone".into(), curve_counts(&split));
    let diff = crate::compare::cgal::compare_conic(curves).err();
    out.insert("agree".into(), json!(diff.is_none()));
    if let Some(d) = diff {
        out.insert("first_difference".into(), json!(d));
    }
    Ok(())
}

#[cfg(not(feature = "cgal"))]
fn compare_cgal_arcs(_: &[ParamCurve], _: &mut Map<String, Value>) -> Result<(), String> {
    Err("--compare cgal: built without the `cgal` feature".into())
}

#[cfg(feature = "cgal")]
fn compare_cgal(
    segs: &[[Point2<Q>; 2]],
    pts: &[Point2<Q>],
    ours: &ArrangementSummary,
    out: &mut Map<String, Value>,
) -> Result<(), String> {
    let theirs = crate::compare::cgal::arrangement(segs, pts).map_err(|e| e.to_string())?;
    out.insert("cgal".into(), theirs.counts_json());
    let diff = ours.first_difference(&theirs);
    out.insert("agree".into(), serde_json::json!(diff.is_none()));
    if let Some(d) = diff {
        out.insert("first_difference".into(), serde_json::json!(d));
    }
    Ok(())
}

#[cfg(not(feature = "cgal"))]
fn compare_cgal(
    _: &[[Point2<Q>; 2]],
    _: &[Point2<Q>],
    _: &ArrangementSummary,
    _: &mut Map<String, Value>,
) -> Result<(), String> {
    Err("--compare cgal: built without the `cgal` feature".into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn counts_and_errors() {
        let v = run_arrange(
            r#"{"segments": [[[0, 0], [2, 2]], [[0, 2], ["2", "0"]], [[0, 0], [1, 1]]],
                "points": [[5, "1/2"]]}"#,
            None,
        )
        .unwrap();
        assert_eq!(
            v,
            json!({"ours": {"vertices": 6, "edges": 4, "faces": 1,
                            "isolated_vertices": 1, "max_multiplicity": 2}})
        );
        assert!(run_arrange(r#"{"segs": []}"#, None).is_err());
        assert!(run_arrange(r#"{"segments": [[[0, 0]]]}"#, None).is_err());
        assert!(run_arrange(r#"{"points": [[0, "x"]]}"#, None).is_err());
        // the unit circle's right half ((1 − t²) : 2t : (1 + t²)), t ∈ [−1, 1], its left half,
        // and the diameter y = 0 from x = −2 to 2: V 6, E 7, F 3 (hand-derived)
        let circle = r#"{"segments": [[[-2, 0], [2, 0]]], "arcs": [
            {"x": [1, 0, -1], "y": [0, 2], "w": [1, 0, 1], "t": [-1, 1]},
            {"x": [-1, 0, 1], "y": [0, 2], "w": [1, 0, 1], "t": [-1, 1]}]}"#;
        let v = run_arrange(circle, None).unwrap();
        assert_eq!(
            v["ours"],
            json!({"vertices": 6, "edges": 7, "faces": 3, "isolated_vertices": 0,
                   "max_multiplicity": 1})
        );
        // an arc ending at √2 (a + b√d as [a, b, d]); bad arcs are errors
        let v = run_arrange(
            r#"{"arcs": [{"x": [0, 1], "y": [], "w": [1], "t": [0, [0, 1, 2]]}]}"#,
            None,
        )
        .unwrap();
        assert_eq!(v["ours"]["vertices"], json!(2));
        for bad in [
            r#"{"arcs": [{"x": [1], "y": [2], "w": [1], "t": [0, 1]}]}"#, // constant
            r#"{"arcs": [{"x": [1], "y": [0], "w": [0, 1], "t": [-1, 1]}]}"#, // through ∞
            r#"{"arcs": [{"x": [0, 1], "y": [0], "w": [1], "t": [1, 0]}]}"#, // empty
            r#"{"arcs": [{"x": [0, 1], "y": [0], "w": [1], "t": [0, [0, 1, -2]]}]}"#,
            r#"{"arcs": [{"x": [0, 1, 0, 1], "y": [0], "w": [1], "t": [0, 1]}]}"#,
            r#"{"arcs": [{"x": [0, 1], "y": [0], "w": [1], "t": [0, 1], "z": 0}]}"#,
        ] {
            assert!(run_arrange(bad, None).is_err(), "{bad}");
        }
        if cfg!(feature = "cgal") {
            let c = run_arrange(circle, Some(CompareWith::Cgal)).unwrap();
            assert_eq!(c["agree"], json!(true), "{c}");
        }
        let c = run_arrange(
            r#"{"segments": [[[0, 0], [1, 0.5]]]}"#,
            Some(CompareWith::Cgal),
        );
        if cfg!(feature = "cgal") {
            assert_eq!(c.unwrap()["agree"], json!(true));
        } else {
            assert!(c.unwrap_err().contains("built without the `cgal` feature"));
        }
    }
}
