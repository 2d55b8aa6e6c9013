//! The scene JSON reader: a strict schema walk (unknown fields are errors) with paths.

use super::build::SceneBuilder;
use super::error::SceneError;
use super::mesh::{parse_obj, parse_off};
use super::model::Light;
use super::read_text;
use crate::kernel::Point3;
use crate::num::{rational_from_json, Q};
use serde_json::{Map, Value};
use std::path::Path;

pub(super) fn schema(path: &str, message: impl Into<String>) -> SceneError {
    SceneError::Schema {
        path: if path.is_empty() {
            "(root)".to_string()
        } else {
            path.to_string()
        },
        message: message.into(),
    }
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

pub(super) fn object<'a>(v: &'a Value, path: &str) -> Result<&'a Map<String, Value>, SceneError> {
    v.as_object()
        .ok_or_else(|| schema(path, "expected an object"))
}

fn array<'a>(v: &'a Value, path: &str) -> Result<&'a Vec<Value>, SceneError> {
    v.as_array()
        .ok_or_else(|| schema(path, "expected an array"))
}

/// Checks that `m` has only `allowed` keys and all `required` ones.
pub(super) fn fields(
    m: &Map<String, Value>,
    path: &str,
    allowed: &[&str],
    required: &[&str],
) -> Result<(), SceneError> {
    if let Some(k) = m.keys().find(|k| !allowed.contains(&k.as_str())) {
        return Err(schema(
            &join(path, k),
            format!("unknown field (expected {})", allowed.join(", ")),
        ));
    }
    if let Some(k) = required.iter().find(|k| !m.contains_key(**k)) {
        return Err(schema(path, format!("missing field {k}")));
    }
    Ok(())
}

/// The single key of an object that must hold exactly one of `kinds`.
fn one_of<'a>(
    v: &'a Value,
    path: &str,
    kinds: &[&str],
) -> Result<(&'a str, &'a Value), SceneError> {
    let m = object(v, path)?;
    fields(m, path, kinds, &[])?;
    if m.len() != 1 {
        return Err(schema(
            path,
            format!(
                "expected exactly one of {}, found {} fields",
                kinds.join(", "),
                m.len()
            ),
        ));
    }
    let (k, v) = m.iter().next().expect("one field");
    Ok((k.as_str(), v))
}

fn coordinate(v: &Value, path: &str) -> Result<Q, SceneError> {
    if !v.is_number() && !v.is_string() {
        return Err(schema(path, "expected a number or a string"));
    }
    rational_from_json::<Q>(v).map_err(|error| SceneError::Number {
        path: path.to_string(),
        error,
    })
}

pub(super) fn point(v: &Value, path: &str) -> Result<Point3<Q>, SceneError> {
    let a = array(v, path)?;
    if a.len() != 3 {
        return Err(schema(
            path,
            format!("expected [x, y, z], found {} values", a.len()),
        ));
    }
    Ok(Point3::new([
        coordinate(&a[0], &format!("{path}[0]"))?,
        coordinate(&a[1], &format!("{path}[1]"))?,
        coordinate(&a[2], &format!("{path}[2]"))?,
    ]))
}

/// A finite f64 field of a `sun` object, within `range` (inclusive).
fn sun_number(
    m: &Map<String, Value>,
    path: &str,
    key: &str,
    range: std::ops::RangeInclusive<f64>,
) -> Result<f64, SceneError> {
    let p = join(path, key);
    let x = m
        .get(key)
        .and_then(Value::as_f64)
        .ok_or_else(|| schema(&p, "expected a number"))?;
    if !x.is_finite() || !range.contains(&x) {
        return Err(schema(
            &p,
            format!("expected a number in [{}, {}]", range.start(), range.end()),
        ));
    }
    Ok(x)
}

/// The `sun` helper, expanded once into a `distant_area` light (`super::sun`).
fn sun(v: &Value, path: &str) -> Result<Light, SceneError> {
    let m = object(v, path)?;
    let keys = ["azimuth", "elevation", "diameter_arcmin", "sides", "up"];
    fields(m, path, &keys, &keys[..4])?;
    let azimuth = sun_number(m, path, "azimuth", -360.0..=360.0)?;
    let elevation = sun_number(m, path, "elevation", -90.0..=90.0)?;
    let diameter = sun_number(m, path, "diameter_arcmin", 1e-3..=600.0)?;
    let sides = m
        .get("sides")
        .and_then(Value::as_u64)
        .filter(|k| (3..=64).contains(k))
        .ok_or_else(|| schema(&join(path, "sides"), "expected an integer from 3 to 64"))?;
    let up = match m.get("up").map(|u| u.as_str()) {
        None | Some(Some("y")) => super::sun::Up::Y,
        Some(Some("z")) => super::sun::Up::Z,
        _ => return Err(schema(&join(path, "up"), "expected \"y\" or \"z\"")),
    };
    let sun = super::sun::Sun {
        azimuth_deg: azimuth,
        elevation_deg: elevation,
        diameter_arcmin: diameter,
        sides: sides as usize,
        up,
    };
    Ok(Light::DistantArea(sun.directions()))
}

fn points(v: &Value, path: &str) -> Result<Vec<Point3<Q>>, SceneError> {
    array(v, path)?
        .iter()
        .enumerate()
        .map(|(i, p)| point(p, &format!("{path}[{i}]")))
        .collect()
}

fn faces(v: &Value, path: &str) -> Result<Vec<Vec<usize>>, SceneError> {
    let mut out = Vec::new();
    for (i, f) in array(v, path)?.iter().enumerate() {
        let fp = format!("{path}[{i}]");
        let idx = array(f, &fp)?
            .iter()
            .enumerate()
            .map(|(j, x)| {
                x.as_u64()
                    .and_then(|u| usize::try_from(u).ok())
                    .ok_or_else(|| {
                        schema(
                            &format!("{fp}[{j}]"),
                            "expected a non-negative integer vertex index",
                        )
                    })
            })
            .collect::<Result<Vec<usize>, _>>()?;
        out.push(idx);
    }
    Ok(out)
}

/// Parses scene JSON text into a builder (meshes are read relative to `base_dir`).
pub(crate) fn parse(text: &str, base_dir: &Path) -> Result<SceneBuilder, SceneError> {
    let v: Value = serde_json::from_str(text).map_err(|e| SceneError::Json {
        message: e.to_string(),
    })?;
    let top = object(&v, "")?;
    fields(top, "", &["solids", "lights", "camera"], &["solids"])?;
    if let Some(c) = top.get("camera") {
        super::camera::parse(c, "camera")?; // checked here; `render` reads it (`load_camera`)
    }
    let mut b = SceneBuilder::new();
    for (i, s) in array(&top["solids"], "solids")?.iter().enumerate() {
        let path = format!("solids[{i}]");
        let (kind, body) = one_of(s, &path, &["box", "lamina", "polyhedron", "mesh"])?;
        let path = join(&path, kind);
        match kind {
            "box" => {
                let m = object(body, &path)?;
                fields(m, &path, &["min", "max"], &["min", "max"])?;
                let lo = point(&m["min"], &join(&path, "min"))?;
                let hi = point(&m["max"], &join(&path, "max"))?;
                b.add_box(lo, hi);
            }
            "lamina" => {
                b.add_lamina(points(body, &path)?);
            }
            "polyhedron" => {
                let m = object(body, &path)?;
                fields(m, &path, &["vertices", "faces"], &["vertices", "faces"])?;
                let vs = points(&m["vertices"], &join(&path, "vertices"))?;
                let fs = faces(&m["faces"], &join(&path, "faces"))?;
                b.add_polyhedron(vs, fs);
            }
            _ => {
                let name = body
                    .as_str()
                    .ok_or_else(|| schema(&path, "expected a file name"))?;
                let file = base_dir.join(name);
                let ext = file
                    .extension()
                    .and_then(|e| e.to_str())
                    .map(|e| e.to_ascii_lowercase());
                let parser = match ext.as_deref() {
                    Some("obj") => parse_obj,
                    Some("off") => parse_off,
                    _ => {
                        return Err(schema(
                            &path,
                            "unknown mesh format (expected a .obj or .off file)",
                        ))
                    }
                };
                let text = read_text(&file)?;
                let (vs, fs) = parser(&text, &file.display().to_string())?;
                b.add_mesh(vs, fs);
            }
        }
    }
    if let Some(lights) = top.get("lights") {
        for (i, l) in array(lights, "lights")?.iter().enumerate() {
            let path = format!("lights[{i}]");
            let (kind, body) = one_of(
                l,
                &path,
                &["point", "linear", "area", "distant", "distant_area", "sun"],
            )?;
            let path = join(&path, kind);
            let light = match kind {
                "point" => Light::Point(point(body, &path)?),
                "linear" => {
                    let ps = points(body, &path)?;
                    let pair: [Point3<Q>; 2] = ps
                        .try_into()
                        .map_err(|_| schema(&path, "a linear light has exactly two points"))?;
                    Light::Linear(pair)
                }
                "area" => Light::Area(points(body, &path)?),
                "distant" => Light::Distant(point(body, &path)?.coords().clone()),
                "distant_area" => Light::DistantArea(
                    points(body, &path)?
                        .into_iter()
                        .map(|p| p.coords().clone())
                        .collect(),
                ),
                _ => sun(body, &path)?,
            };
            b.add_light(light);
        }
    }
    Ok(b)
}
