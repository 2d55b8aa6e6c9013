//! `penumbra bench box-stack`: the public discontinuity-meshing benchmark as published — the
//! box-stack grids `N = 1, 2, …` under the benchmark's sun (a distant area light of 6 or 12
//! sides, `scene::grid::box_stack_sun_benchmark`) — timed with one thread and with all,
//! beside the published figures and those measured for the public mesher on this kind of
//! machine (`testdata/discontinuitymesh/README.md`).
//!
//! penumbra's meshes are complete (VE, EV and EEE events, exact); the public mesher's are
//! VE/EV only, in floating point with tolerances: the columns time different work.

use crate::num::filter::Arithmetic;
use crate::scene::grid::box_stack_sun_benchmark;
use crate::shadow::{scene_shadows, Options};
use serde::Serialize;
use std::time::Instant;

/// Published figures (faces, seconds; the author's machine, 2009).
pub const PUBLISHED: &[(usize, f64)] = &[
    (48, 0.67),
    (192, 3.83),
    (432, 11.59),
    (768, 32.16),
    (1200, 70.18),
    (1728, 126.66),
    (2352, 235.06),
    (3072, 395.94),
];

/// The public mesher measured on a 2-core Debian 12 machine (faces, 6-sided sun, 12-sided
/// sun; seconds, one thread, `-O3`).
pub const MEASURED: &[(usize, Option<f64>, Option<f64>)] = &[
    (48, Some(0.08), Some(0.16)),
    (192, Some(0.45), Some(0.99)),
    (432, Some(1.43), Some(3.10)),
    (768, Some(3.98), Some(8.73)),
    (1200, Some(8.32), Some(20.3)),
    (1728, Some(18.1), Some(43.5)),
    (2352, None, Some(85.8)),
    (3072, None, Some(134.4)),
];

/// One grid's row.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    /// The grid's step.
    pub n: usize,
    /// Its faces (polygons).
    pub faces: usize,
    /// Seconds with one thread.
    pub seconds_one_thread: f64,
    /// Seconds with all threads (`None` when not run).
    pub seconds_all_threads: Option<f64>,
    /// Receivers the sun reaches (a mesh each).
    pub meshes: usize,
    /// Shadow edges kept, over all meshes.
    pub shadow_edges: usize,
    /// Of which conic arcs (EEE events).
    pub conic_edges: usize,
    /// Whether every mesh computed its EEE events.
    pub complete: bool,
    /// The published figure for this many faces.
    pub published: Option<f64>,
    /// The public mesher measured here, for this many faces and sides.
    pub measured: Option<f64>,
}

/// Runs the grids `1..=max_n` with a sun of `sides` sides (`box-stack.obj`'s text in
/// `obj_text`); `all_threads`: time a second run on all cores. `progress` is told each row.
pub fn run(
    obj_text: &str,
    sides: usize,
    max_n: usize,
    all_threads: bool,
    mut progress: impl FnMut(&Row),
) -> Result<Vec<Row>, String> {
    let mut rows = Vec::new();
    for n in 1..=max_n {
        let scene = box_stack_sun_benchmark(obj_text, n, sides).map_err(|e| e.to_string())?;
        let time = |threads: Option<usize>| -> Result<(f64, crate::shadow::Shadows), String> {
            let opts = Options {
                threads,
                arithmetic: Arithmetic::Filtered,
                progress: None,
            };
            let t = Instant::now();
            let s = scene_shadows(&scene, &opts).map_err(|e| e.to_string())?;
            Ok((t.elapsed().as_secs_f64(), s))
        };
        let (one, s) = time(Some(1))?;
        let all = if all_threads {
            Some(time(None)?.0)
        } else {
            None
        };
        let meshes = &s.area[0].meshes;
        let faces = scene.polygons.len();
        let row = Row {
            n,
            faces,
            seconds_one_thread: one,
            seconds_all_threads: all,
            meshes: meshes.len(),
            shadow_edges: meshes.iter().map(|m| m.edges.len()).sum(),
            conic_edges: meshes.iter().map(|m| m.eee.kept).sum(),
            complete: meshes.iter().all(|m| m.conic_events_computed),
            published: PUBLISHED.iter().find(|p| p.0 == faces).map(|p| p.1),
            measured: MEASURED.iter().find(|p| p.0 == faces).and_then(|p| {
                if sides == 12 {
                    p.2
                } else {
                    p.1
                }
            }),
        };
        progress(&row);
        rows.push(row);
    }
    Ok(rows)
}

/// The rows as a Markdown table.
pub fn table(rows: &[Row], sides: usize) -> String {
    let f = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.2}"));
    let mut out = format!(
        "| N | faces | penumbra, 1 thread (s) | all threads (s) | meshes | shadow edges | conic | complete | published 2009 (s) | public mesher here, {sides}-sided (s) |\n|---|---|---|---|---|---|---|---|---|---|\n"
    );
    for r in rows {
        out.push_str(&format!(
            "| {} | {} | {:.2} | {} | {} | {} | {} | {} | {} | {} |\n",
            r.n,
            r.faces,
            r.seconds_one_thread,
            f(r.seconds_all_threads),
            r.meshes,
            r.shadow_edges,
            r.conic_edges,
            r.complete,
            f(r.published),
            f(r.measured)
        ));
    }
    out
}
