//! The `arrange` command: an exact segment arrangement from JSON, optionally compared with
//! CGAL's (`--compare cgal`, feature `cgal`). Format in `docs/cli.md`.

use crate::arrangement::Arrangement;
use crate::compare::ArrangementSummary;
use crate::kernel::Point2;
use crate::num::{rational_from_json, Q};
use serde_json::{Map, Value};

/// Which implementation to compare with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CompareWith {
    /// CGAL 5.5's `Arrangement_2` (needs the `cgal` feature).
    Cgal,
}

/// Input as parsed: segments and isolated points.
pub type Input = (Vec<[Point2<Q>; 2]>, Vec<Point2<Q>>);

fn point(v: &Value, what: &str) -> Result<Point2<Q>, String> {
    let a = v
        .as_array()
        .filter(|a| a.len() == 2)
        .ok_or_else(|| format!("{what}: expected [x, y]"))?;
    let c = |i: usize| rational_from_json::<Q>(&a[i]).map_err(|e| format!("{what}: {e}"));
    Ok(Point2::new([c(0)?, c(1)?]))
}

/// Parses `{"segments": [[[x, y], [x, y]], ...], "points": [[x, y], ...]}` (both optional;
/// unknown fields are errors).
pub fn parse(text: &str) -> Result<Input, String> {
    let v: Value = serde_json::from_str(text).map_err(|e| format!("invalid JSON: {e}"))?;
    let obj: &Map<String, Value> = v.as_object().ok_or("expected a JSON object")?;
    if let Some(k) = obj.keys().find(|k| *k != "segments" && *k != "points") {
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
    Ok((segs, pts))
}

/// Runs the command on the file's text: the JSON output, or the error message.
pub fn run_arrange(text: &str, compare: Option<CompareWith>) -> Result<Value, String> {
    if compare.is_some() && !cfg!(feature = "cgal") {
        return Err("--compare cgal: built without the `cgal` feature".into());
    }
    let (segs, pts) = parse(text)?;
    let ours = ArrangementSummary::of(&Arrangement::build(&segs, &pts));
    let mut out = Map::new();
    out.insert("ours".into(), ours.counts_json());
    if compare == Some(CompareWith::Cgal) {
        compare_cgal(&segs, &pts, &ours, &mut out)?;
    }
    Ok(Value::Object(out))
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
