//! `penumbra stab`: JSON input and output of the four-line / four-segment stabber.
//!
//! Input: `{"lines": [[P, Q], [P, Q], [P, Q], [P, Q]]}` (each line through two distinct points)
//! or `{"segments": [[P, Q], ...]}` (four segments; `P == Q` is a point), each point
//! `[x, y, z]` with JSON numbers (exact decimals) or strings (`"1/3"`, `"0.25"`).
//! Output: see `docs/cli.md`.

use crate::kernel::{
    canonical, stab_flats, stab_segments, Component, Family, Flat, Line, Plane, Point3, Segment,
    SegmentComponent, SegmentTransversals, StabError, SurdLine, Transversals,
};
use crate::num::{rational_from_json, to_ratio_string, NumberError, RationalBackend, Surd};
use serde_json::{json, Value};
use std::fmt;

/// A bad `stab` input.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum InputError {
    /// Not JSON.
    Json(String),
    /// JSON of the wrong shape (message names the place).
    Shape(String),
    /// A coordinate that is not an exact finite number.
    Number {
        /// Where (e.g. `lines[2][1][0]`).
        at: String,
        /// Why.
        err: NumberError,
    },
    /// A line given by two equal points.
    EqualPoints(String),
    /// The solver failed.
    Stab(StabError),
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InputError::Json(m) => write!(f, "malformed JSON: {m}"),
            InputError::Shape(m) => write!(f, "bad input: {m}"),
            InputError::Number { at, err } => write!(f, "bad number at {at}: {err}"),
            InputError::EqualPoints(at) => {
                write!(f, "bad input: {at}: a line needs two distinct points")
            }
            InputError::Stab(e) => write!(f, "{e}"),
        }
    }
}
impl std::error::Error for InputError {}

/// The parsed problem.
#[derive(Clone, Debug)]
pub enum StabInput<R> {
    /// Four lines.
    Lines(Vec<Line<R>>),
    /// Four segments.
    Segments(Vec<Segment<R>>),
}

/// Reads a point `[x, y, z]`.
pub fn point_from_json<R: RationalBackend>(v: &Value, at: &str) -> Result<Point3<R>, InputError> {
    let a = v
        .as_array()
        .filter(|a| a.len() == 3)
        .ok_or_else(|| InputError::Shape(format!("{at}: a point is [x, y, z]")))?;
    let mut c = Vec::with_capacity(3);
    for (i, x) in a.iter().enumerate() {
        c.push(
            rational_from_json::<R>(x).map_err(|err| InputError::Number {
                at: format!("{at}[{i}]"),
                err,
            })?,
        );
    }
    let [x, y, z]: [R; 3] = c
        .try_into()
        .map_err(|_| InputError::Shape(at.to_string()))?;
    Ok(Point3::new([x, y, z]))
}

/// Parses `stab` input text.
///
/// # Example
/// ```
/// use penumbra::io::stab_json::{parse_stab_input, StabInput};
/// use penumbra::num::Q;
/// let t = r#"{"lines": [[[0,0,0],[1,0,0]], [[0,1,0],[0,1,1]], [[1,1,1],[2,3,5]], [["1/2",0,7],[0,5,"0.5"]]]}"#;
/// assert!(matches!(parse_stab_input::<Q>(t).unwrap(), StabInput::Lines(v) if v.len() == 4));
/// assert!(parse_stab_input::<Q>(r#"{"lines": []}"#).is_err());
/// ```
pub fn parse_stab_input<R: RationalBackend>(text: &str) -> Result<StabInput<R>, InputError> {
    let v: Value = serde_json::from_str(text).map_err(|e| InputError::Json(e.to_string()))?;
    let obj = v
        .as_object()
        .ok_or_else(|| InputError::Shape("top level must be an object".into()))?;
    if obj.len() != 1 {
        return Err(InputError::Shape(format!(
            "expected exactly one of \"lines\" or \"segments\", found keys {:?}",
            obj.keys().collect::<Vec<_>>()
        )));
    }
    let (key, items) = obj.iter().next().expect("one key");
    if key != "lines" && key != "segments" {
        return Err(InputError::Shape(format!(
            "unknown field {key:?} (expected \"lines\" or \"segments\")"
        )));
    }
    let items = items
        .as_array()
        .ok_or_else(|| InputError::Shape(format!("{key} must be an array")))?;
    if items.len() != 4 {
        return Err(InputError::Shape(format!(
            "{key}: expected 4 items, found {}",
            items.len()
        )));
    }
    let mut pairs = Vec::new();
    for (i, it) in items.iter().enumerate() {
        let at = format!("{key}[{i}]");
        let a = it
            .as_array()
            .filter(|a| a.len() == 2)
            .ok_or_else(|| InputError::Shape(format!("{at}: expected [P, Q]")))?;
        let p = point_from_json::<R>(&a[0], &format!("{at}[0]"))?;
        let q = point_from_json::<R>(&a[1], &format!("{at}[1]"))?;
        pairs.push((p, q, at));
    }
    if key == "lines" {
        let mut ls = Vec::new();
        for (p, q, at) in pairs {
            ls.push(Line::through(&p, &q).ok_or(InputError::EqualPoints(at))?);
        }
        Ok(StabInput::Lines(ls))
    } else {
        Ok(StabInput::Segments(
            pairs
                .into_iter()
                .map(|(p, q, _)| Segment { p, q })
                .collect(),
        ))
    }
}

fn q<R: RationalBackend>(r: &R) -> Value {
    Value::String(to_ratio_string(r))
}

/// `[a, b]` of a coordinate `a + b√D` (a transversal lives in one quadratic field; a number
/// of several, which no stabber gives, is written whole as its string).
fn surd_json<R: RationalBackend>(s: &Surd<R>) -> Value {
    match s.quadratic() {
        Some((a, b, _)) => json!([to_ratio_string(a), to_ratio_string(b)]),
        None => Value::String(s.to_string()),
    }
}

/// The radicand shared by a surd line's coordinates ("0" when rational).
fn radicand<R: RationalBackend>(l: &[Surd<R>]) -> String {
    l.iter()
        .find_map(|c| c.quadratic().filter(|(_, b, _)| !b.is_zero()))
        .map(|(_, _, d)| to_ratio_string(d))
        .unwrap_or_else(|| "0".into())
}

/// JSON of one exact transversal: f64 `point`/`direction` and the exact canonical form
/// `{"sqrt": D, "point": [[a, b] x3], "direction": [[a, b] x3]}` (coordinate = a + b·√D).
pub fn transversal_json<R: RationalBackend>(l: &SurdLine<R>) -> Value {
    match canonical(l) {
        Some((p, d)) => {
            let all: Vec<Surd<R>> = p.iter().chain(d.iter()).cloned().collect();
            json!({
                "point": p.iter().map(|c| c.to_f64()).collect::<Vec<_>>(),
                "direction": d.iter().map(|c| c.to_f64()).collect::<Vec<_>>(),
                "exact": {
                    "sqrt": radicand(&all),
                    "point": p.iter().map(surd_json).collect::<Vec<_>>(),
                    "direction": d.iter().map(surd_json).collect::<Vec<_>>(),
                }
            })
        }
        None => json!({"at_infinity": true}),
    }
}

fn rline<R: RationalBackend>(l: &Line<R>) -> Value {
    transversal_json(&l.to_surd())
}

fn point_json<R: RationalBackend>(p: &Point3<R>) -> Value {
    json!(p.coords().iter().map(q).collect::<Vec<_>>())
}

fn plane_json<R: RationalBackend>(p: &Plane<R>) -> Value {
    json!({"normal": p.n.iter().map(q).collect::<Vec<_>>(), "offset": q(&p.n0)})
}

/// JSON of a family.
pub fn family_json<R: RationalBackend>(f: &Family<R>) -> Value {
    let mut v = match f {
        Family::Regulus {
            directrices,
            excluded,
        } => json!({
            "directrices": directrices.iter().map(rline).collect::<Vec<_>>(),
            "excluded": excluded.iter().map(rline).collect::<Vec<_>>(),
        }),
        Family::Pencil {
            apex,
            plane,
            excluded,
        } => json!({
            "apex": point_json(apex), "plane": plane_json(plane),
            "excluded": excluded.iter().map(rline).collect::<Vec<_>>(),
        }),
        Family::Star { apex } => json!({"apex": point_json(apex)}),
        Family::Plane {
            plane,
            excluded_directions,
            kept,
        } => json!({
            "plane": plane_json(plane),
            "excluded_directions": excluded_directions.iter().map(|d| d.iter().map(q).collect::<Vec<_>>()).collect::<Vec<_>>(),
            "kept": kept.iter().map(rline).collect::<Vec<_>>(),
        }),
        Family::Congruence { a, b } => json!({"a": rline(a), "b": rline(b)}),
        Family::Complex { axis } => json!({"axis": rline(axis)}),
    };
    v["family"] = json!(f.name());
    v["dimension"] = json!(f.dimension());
    v
}

/// The output JSON of a line problem.
pub fn lines_output<R: RationalBackend>(t: &Transversals<R>) -> Value {
    match t {
        Transversals::Finite(v) => json!({
            "kind": "finite", "count": v.len(),
            "transversals": v.iter().map(transversal_json).collect::<Vec<_>>(),
        }),
        Transversals::Infinite(c) => json!({
            "kind": "infinite", "family": t.family_name(),
            "components": c.iter().map(|c| match c {
                Component::Line(l) => { let mut v = transversal_json(l); v["family"] = json!("line"); v["dimension"] = json!(0); v }
                Component::Family(f) => family_json(f),
            }).collect::<Vec<_>>(),
        }),
    }
}

/// The output JSON of a segment problem.
pub fn segments_output<R: RationalBackend>(t: &SegmentTransversals<R>) -> Value {
    match t {
        SegmentTransversals::Finite(v) => json!({
            "kind": "finite", "count": v.len(),
            "transversals": v.iter().map(transversal_json).collect::<Vec<_>>(),
        }),
        SegmentTransversals::Infinite(c) => {
            let names: Vec<&str> = c
                .iter()
                .map(|c| match c {
                    SegmentComponent::Line(_) => "line",
                    SegmentComponent::Set { family, .. } => family,
                })
                .collect();
            json!({
                "kind": "infinite", "family": names.join("+"),
                "components": c.iter().map(|c| match c {
                    SegmentComponent::Line(l) => { let mut v = transversal_json(l); v["family"] = json!("line"); v["dimension"] = json!(0); v }
                    SegmentComponent::Set { family, dimension, sample } => json!({"family": family, "dimension": dimension, "sample": rline(sample)}),
                }).collect::<Vec<_>>(),
            })
        }
    }
}

/// Runs `stab` on input text: the output JSON, or a typed error. Its `stats` count this call
/// only: the calling thread's counters are reset first (and read, and reset, at the end).
pub fn run_stab<R: RationalBackend>(text: &str) -> Result<Value, InputError> {
    crate::num::filter::take();
    let mut out = match parse_stab_input::<R>(text)? {
        StabInput::Lines(ls) => {
            let flats: Vec<Flat<R>> = ls.into_iter().map(Flat::Line).collect();
            lines_output(&stab_flats(&flats).map_err(InputError::Stab)?)
        }
        StabInput::Segments(ss) => segments_output(&stab_segments(&ss).map_err(InputError::Stab)?),
    };
    let stats = super::schema::PredicateStats::from(&crate::num::filter::take());
    out["stats"] = serde_json::to_value(stats).expect("counts serialize");
    Ok(out)
}
