//! `penumbra shadows` and `penumbra demo`: run the point- and linear-light pipeline and write the report
//! and pictures. Everything is computed before anything is written, so bad input writes
//! nothing.

use super::report::report;
use crate::render::{overview_svg, receiver_svg};
use crate::scene::{Scene, SceneError};
use crate::shadow::{scene_shadows, Options, ShadowError};
use std::fmt;
use std::path::Path;

/// Why a `shadows` run failed.
#[derive(Debug)]
pub enum RunError {
    /// The scene could not be read or is invalid.
    Scene(SceneError),
    /// The pipeline refused the scene (unsupported light) or failed an invariant.
    Shadow(ShadowError),
    /// The output could not be written.
    Write(String),
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunError::Scene(e) => write!(f, "{e}"),
            RunError::Shadow(e) => write!(f, "{e}"),
            RunError::Write(m) => write!(f, "cannot write output: {m}"),
        }
    }
}

impl std::error::Error for RunError {}

/// What a run wrote, for the one-line summary.
#[derive(Debug)]
pub struct Summary {
    /// Polygons (receivers) in the report.
    pub receivers: usize,
    /// Shadow edges.
    pub shadow_edges: usize,
    /// Point lights.
    pub lights: usize,
    /// Linear lights.
    pub linear_lights: usize,
    /// SVG files written.
    pub svgs: usize,
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} receivers, {} shadow edges from {} point light(s) and {} linear light(s); report.json and {} SVG file(s)",
            self.receivers, self.shadow_edges, self.lights, self.linear_lights, self.svgs
        )
    }
}

/// Computes the shadows of `scene` and writes `out/report.json`, `out/light-L.svg` (the scene
/// seen from light L) and `out/receiver-S-F.svg` for every receiver with shadow edges.
pub fn run_scene(
    scene: &Scene,
    out: &Path,
    opts: &Options,
    timings: bool,
) -> Result<Summary, RunError> {
    let s = scene_shadows(scene, opts).map_err(RunError::Shadow)?;
    let rep = report(scene, &s, timings);
    let mut files: Vec<(String, String)> = Vec::new();
    files.push((
        "report.json".into(),
        serde_json::to_string_pretty(&rep).expect("serializable") + "\n",
    ));
    for l in &s.lights {
        files.push((format!("light-{}.svg", l.index), overview_svg(&l.map)));
    }
    let mut svgs = s.lights.len();
    let mut linear_on = vec![false; scene.polygons.len()];
    for r in s.linear.iter().flat_map(|l| l.receivers()) {
        linear_on[r] = true;
    }
    for ra in &s.receivers {
        if ra.shadow.is_empty() && !linear_on[ra.polygon] {
            continue;
        }
        let p = &scene.polygons[ra.polygon];
        files.push((
            format!("receiver-{}-{}.svg", p.solid, p.face),
            receiver_svg(scene, &s, ra),
        ));
        svgs += 1;
    }
    std::fs::create_dir_all(out).map_err(|e| RunError::Write(format!("{}: {e}", out.display())))?;
    for (name, text) in files {
        let path = out.join(&name);
        std::fs::write(&path, text)
            .map_err(|e| RunError::Write(format!("{}: {e}", path.display())))?;
    }
    let linear_edges: usize = s.linear.iter().map(|l| l.edge_count()).sum();
    Ok(Summary {
        receivers: s.receivers.len(),
        shadow_edges: s.edges.len() + linear_edges,
        lights: s.lights.len(),
        linear_lights: s.linear.len(),
        svgs,
    })
}

/// `penumbra shadows SCENE --out DIR`.
pub fn run_file(
    path: &Path,
    out: &Path,
    opts: &Options,
    timings: bool,
) -> Result<Summary, RunError> {
    let scene = Scene::load(path).map_err(RunError::Scene)?;
    run_scene(&scene, out, opts, timings)
}
