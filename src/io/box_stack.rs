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
use serde::{Deserialize, Serialize};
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
#[derive(Clone, Debug, Serialize, Deserialize)]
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

/// Time against faces on logarithmic axes (SVG): penumbra's rows (one thread), the published
/// figures and the public mesher measured here with a sun of `sides` sides.
pub fn plot_svg(rows: &[Row], sides: usize) -> String {
    let ours: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| (r.faces as f64, r.seconds_one_thread))
        .collect();
    let published: Vec<(f64, f64)> = PUBLISHED.iter().map(|&(f, s)| (f as f64, s)).collect();
    let measured: Vec<(f64, f64)> = MEASURED
        .iter()
        .filter_map(|&(f, six, twelve)| {
            let s = if sides == 12 { twelve } else { six };
            s.map(|s| (f as f64, s))
        })
        .collect();
    let series = [
        (
            "penumbra, complete exact meshes (1 thread)",
            "#c0392b",
            &ours,
        ),
        ("published figures (2009)", "#7f8c8d", &published),
        ("public mesher here (VE/EV, f64)", "#2471a3", &measured),
    ];
    let all: Vec<(f64, f64)> = series.iter().flat_map(|s| s.2.iter().copied()).collect();
    let (w, h, m) = (640.0, 420.0, 60.0);
    let lx = |v: f64| v.log10();
    let (x0, x1) = (lx(40.0), lx(4000.0));
    let ymin = all.iter().map(|p| p.1).fold(f64::MAX, f64::min).max(1e-3);
    let ymax = all.iter().map(|p| p.1).fold(0.0, f64::max).max(1.0);
    let (y0, y1) = (ymin.log10().floor(), ymax.log10().ceil());
    let px = |f: f64| m + (lx(f) - x0) / (x1 - x0) * (w - 2.0 * m);
    let py = |s: f64| h - m - (s.max(1e-3).log10() - y0) / (y1 - y0) * (h - 2.0 * m);
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>\n"
    );
    for f in [48.0, 192.0, 432.0, 768.0, 1200.0, 1728.0, 3072.0] {
        out.push_str(&format!(
            "<line x1=\"{0:.1}\" y1=\"{1}\" x2=\"{0:.1}\" y2=\"{2}\" stroke=\"#ddd\"/><text x=\"{0:.1}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
            px(f), m, h - m, h - m + 14.0, f
        ));
    }
    let mut e = y0;
    while e <= y1 {
        let y = py(10f64.powf(e));
        out.push_str(&format!(
            "<line x1=\"{m}\" y1=\"{y:.1}\" x2=\"{}\" y2=\"{y:.1}\" stroke=\"#ddd\"/><text x=\"{}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>\n",
            w - m, m - 4.0, y + 4.0, 10f64.powf(e)
        ));
        e += 1.0;
    }
    out.push_str(&format!(
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">faces (log)</text><text x=\"14\" y=\"{}\" transform=\"rotate(-90 14 {})\" text-anchor=\"middle\">seconds (log)</text>\n",
        w / 2.0, h - 20.0, h / 2.0, h / 2.0
    ));
    for (i, (name, colour, pts)) in series.iter().enumerate() {
        let path: Vec<String> = pts
            .iter()
            .map(|&(f, s)| format!("{:.1},{:.1}", px(f), py(s)))
            .collect();
        out.push_str(&format!(
            "<polyline points=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"2\"/>\n",
            path.join(" ")
        ));
        for &(f, s) in pts.iter() {
            out.push_str(&format!(
                "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"3\" fill=\"{colour}\"/>\n",
                px(f),
                py(s)
            ));
        }
        let ly = m - 30.0 + 13.0 * i as f64;
        out.push_str(&format!(
            "<rect x=\"{}\" y=\"{:.1}\" width=\"12\" height=\"3\" fill=\"{colour}\"/><text x=\"{}\" y=\"{:.1}\">{name}</text>\n",
            m + 4.0, ly - 3.0, m + 20.0, ly
        ));
    }
    out.push_str(&format!(
        "<text x=\"{}\" y=\"{}\" text-anchor=\"end\">box-stack grids, {sides}-sided sun</text>\n</svg>\n",
        w - m,
        m - 30.0
    ));
    out
}
