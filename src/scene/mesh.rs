//! OBJ and OFF mesh readers: exact decimal coordinates, typed errors with file and line.
//!
//! * **OBJ**: `v x y z` (also `v x y z w`, divided exactly by `w != 0`, and `v x y z r g b`
//!   with colours ignored); `f i j k ...` with `i`, `i/t`, `i//n`, `i/t/n` forms, 1-based
//!   indices, negative indices relative to the vertices read so far; `vn vt o g s mtllib usemtl`
//!   and `#` comments are ignored; any other statement is an error. Positive indices may refer
//!   to vertices defined later in the file.
//! * **OFF**: a first line `OFF` (counts may follow on the same line), then `nv nf [ne]`, `nv`
//!   vertex lines `x y z` (extra values ignored), `nf` face lines `k i1 ... ik` (0-based, extra
//!   values such as colours ignored); `#` comments.
//!
//! Coordinates are parsed from their text with [`parse_rational`] (never through f64).

use super::build::{MAX_POLYGONS, MAX_VERTICES};
use super::error::SceneError;
use crate::kernel::Point3;
use crate::num::{parse_rational, ExactRing, NumberError, Q};

/// A mesh as read: vertices and faces (0-based indices).
pub(crate) type RawMesh = (Vec<Point3<Q>>, Vec<Vec<usize>>);

fn mesh_err(file: &str, line: usize, message: impl Into<String>) -> SceneError {
    SceneError::Mesh {
        file: file.to_string(),
        line,
        message: message.into(),
    }
}

fn number(file: &str, line: usize, tok: &str) -> Result<Q, SceneError> {
    parse_rational::<Q>(tok).map_err(|e: NumberError| mesh_err(file, line, e.to_string()))
}

fn lines(text: &str) -> impl Iterator<Item = (usize, Vec<&str>)> {
    text.lines().enumerate().filter_map(|(i, l)| {
        let l = l.split('#').next().unwrap_or("");
        let toks: Vec<&str> = l.split_ascii_whitespace().collect();
        (!toks.is_empty()).then_some((i + 1, toks))
    })
}

/// Reads OBJ text (`file` names it in errors).
pub(crate) fn parse_obj(text: &str, file: &str) -> Result<RawMesh, SceneError> {
    let mut vertices = Vec::new();
    // (line, raw signed index) per corner, resolved at the end for positive indices
    let mut faces: Vec<(usize, Vec<i64>)> = Vec::new();
    for (ln, toks) in lines(text) {
        match toks[0] {
            "v" => {
                let c: Vec<Q> = match toks.len() {
                    4 | 5 | 7 => toks[1..4]
                        .iter()
                        .map(|t| number(file, ln, t))
                        .collect::<Result<_, _>>()?,
                    _ => return Err(mesh_err(file, ln, "a vertex needs x y z [w]")),
                };
                let c: [Q; 3] = c.try_into().expect("three coordinates");
                let c = if toks.len() == 5 {
                    let w = number(file, ln, toks[4])?;
                    if w.is_zero() {
                        return Err(mesh_err(file, ln, "vertex weight w = 0"));
                    }
                    c.map(|x| x / w.clone())
                } else {
                    c
                };
                vertices.push(Point3::new(c));
                if vertices.len() > MAX_VERTICES {
                    return Err(SceneError::TooLarge {
                        what: format!("vertices in {file}"),
                        limit: MAX_VERTICES,
                    });
                }
            }
            "f" => {
                if toks.len() < 2 {
                    return Err(mesh_err(file, ln, "a face needs vertex indices"));
                }
                let mut idx = Vec::with_capacity(toks.len() - 1);
                for t in &toks[1..] {
                    let first = t.split('/').next().unwrap_or("");
                    let i: i64 = first
                        .parse()
                        .map_err(|_| mesh_err(file, ln, format!("bad vertex index {t:?}")))?;
                    let resolved = match i {
                        0 => return Err(mesh_err(file, ln, "vertex index 0 (OBJ is 1-based)")),
                        i if i < 0 => {
                            let r = vertices.len() as i64 + i;
                            if r < 0 {
                                return Err(mesh_err(
                                    file,
                                    ln,
                                    format!("vertex index {i} out of range"),
                                ));
                            }
                            r + 1
                        }
                        i => i,
                    };
                    idx.push(resolved);
                }
                faces.push((ln, idx));
                if faces.len() > MAX_POLYGONS {
                    return Err(SceneError::TooLarge {
                        what: format!("faces in {file}"),
                        limit: MAX_POLYGONS,
                    });
                }
            }
            "vn" | "vt" | "o" | "g" | "s" | "mtllib" | "usemtl" => {}
            other => {
                return Err(mesh_err(
                    file,
                    ln,
                    format!("unsupported OBJ statement {other:?}"),
                ))
            }
        }
    }
    let n = vertices.len() as i64;
    let faces = faces
        .into_iter()
        .map(|(ln, idx)| {
            idx.into_iter()
                .map(|i| {
                    if i > n {
                        Err(mesh_err(
                            file,
                            ln,
                            format!("vertex index {i} out of range (1..={n})"),
                        ))
                    } else {
                        Ok((i - 1) as usize)
                    }
                })
                .collect::<Result<Vec<usize>, _>>()
        })
        .collect::<Result<_, _>>()?;
    Ok((vertices, faces))
}

/// Reads OFF text (`file` names it in errors).
pub(crate) fn parse_off(text: &str, file: &str) -> Result<RawMesh, SceneError> {
    let mut it = lines(text);
    let (ln, head) = it
        .next()
        .ok_or_else(|| mesh_err(file, 0, "empty OFF file"))?;
    if head[0] != "OFF" {
        return Err(mesh_err(file, ln, "an OFF file starts with OFF"));
    }
    let (ln, counts) = if head.len() > 1 {
        (ln, head[1..].to_vec())
    } else {
        it.next()
            .ok_or_else(|| mesh_err(file, ln, "missing vertex and face counts"))?
    };
    let count = |t: Option<&&str>| -> Result<usize, SceneError> {
        t.and_then(|t| t.parse::<usize>().ok())
            .ok_or_else(|| mesh_err(file, ln, "expected the counts nv nf [ne]"))
    };
    let (nv, nf) = (count(counts.first())?, count(counts.get(1))?);
    if nv > MAX_VERTICES {
        return Err(SceneError::TooLarge {
            what: format!("vertices in {file}"),
            limit: MAX_VERTICES,
        });
    }
    if nf > MAX_POLYGONS {
        return Err(SceneError::TooLarge {
            what: format!("faces in {file}"),
            limit: MAX_POLYGONS,
        });
    }
    let mut vertices = Vec::with_capacity(nv);
    for k in 0..nv {
        let (ln, t) = it
            .next()
            .ok_or_else(|| mesh_err(file, 0, format!("missing vertex {k} of {nv}")))?;
        if t.len() < 3 {
            return Err(mesh_err(file, ln, "a vertex needs x y z"));
        }
        vertices.push(Point3::new([
            number(file, ln, t[0])?,
            number(file, ln, t[1])?,
            number(file, ln, t[2])?,
        ]));
    }
    let mut faces = Vec::with_capacity(nf);
    for k in 0..nf {
        let (ln, t) = it
            .next()
            .ok_or_else(|| mesh_err(file, 0, format!("missing face {k} of {nf}")))?;
        let m: usize = t[0]
            .parse()
            .map_err(|_| mesh_err(file, ln, "a face starts with its vertex count"))?;
        if t.len() <= m {
            return Err(mesh_err(file, ln, format!("expected {m} vertex indices")));
        }
        let idx = t[1..=m]
            .iter()
            .map(|s| match s.parse::<usize>() {
                Ok(i) if i < nv => Ok(i),
                Ok(i) => Err(mesh_err(
                    file,
                    ln,
                    format!("vertex index {i} out of range (0..{nv})"),
                )),
                Err(_) => Err(mesh_err(file, ln, format!("bad vertex index {s:?}"))),
            })
            .collect::<Result<Vec<usize>, _>>()?;
        faces.push(idx);
    }
    Ok((vertices, faces))
}
