//! `penumbra shadows` and `penumbra demo`: run the point- and linear-light pipeline and write the report
//! and pictures. Everything is computed before anything is written, so bad input writes
//! nothing.

use super::mode::{Mode, ModeError};
use super::report::report_with;
use super::schema::{FaceEntry, FaceLightEntry, Report};
use crate::kernel::dominant_axis;
use crate::num::{RationalBackend, Q};
use crate::render::{encode_png, overview_svg, receiver_image, receiver_svg_with};
use crate::scene::{Scene, SceneError};
use crate::shadow::{scene_shadows, FaceLights, Options, Progress, ShadowError};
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
    /// The arithmetic mode cannot be run by this build.
    Mode(ModeError),
    /// A run in mode `exact-num` (the library compiled on the pure-Rust backend) failed.
    #[cfg(all(feature = "exact-num", feature = "rug"))]
    ExactNum(crate::exact_num::io::shadows_cli::RunError),
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunError::Scene(e) => write!(f, "{e}"),
            RunError::Shadow(e) => write!(f, "{e}"),
            RunError::Write(m) => write!(f, "cannot write output: {m}"),
            RunError::Mode(e) => write!(f, "{e}"),
            #[cfg(all(feature = "exact-num", feature = "rug"))]
            RunError::ExactNum(e) => write!(f, "{e}"),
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
    /// Area lights.
    pub area_lights: usize,
    /// SVG files written.
    pub svgs: usize,
    /// PNG files written (one beside each receiver's SVG).
    pub pngs: usize,
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} receivers, {} shadow edges from {} point, {} linear and {} area light(s); report.json, {} SVG and {} PNG file(s)",
            self.receivers,
            self.shadow_edges,
            self.lights,
            self.linear_lights,
            self.area_lights,
            self.svgs,
            self.pngs
        )
    }
}

/// Computes the shadows of `scene` and writes `out/report.json`, `out/light-L.svg` (the scene
/// seen from light L) and `out/receiver-S-F.svg` for every receiver with shadow edges, with
/// `out/receiver-S-F.png` beside it (its faces filled with the grey of their irradiance,
/// [`crate::render::receiver_image`]; one exposure for the scene, the brightest face white).
pub fn run_scene(
    scene: &Scene,
    out: &Path,
    opts: &Options,
    timings: bool,
) -> Result<Summary, RunError> {
    let s = scene_shadows(scene, opts).map_err(RunError::Shadow)?;
    // what the faces see, once for the report and the drawings, on the run's threads
    let views = FaceLights::compute_on(scene, &s, opts).map_err(RunError::Shadow)?;
    let rep = report_with(scene, &s, &views, timings);
    let mut files: Vec<(String, Vec<u8>)> = Vec::new();
    files.push(("report.json".into(), rep.to_json().into_bytes()));
    for l in &s.lights {
        files.push((
            format!("light-{}.svg", l.index),
            overview_svg(&l.map).into_bytes(),
        ));
    }
    let exposure = 1.0 / max_face_irradiance(&rep).max(f64::MIN_POSITIVE);
    let mut pngs = 0;
    let mut svgs = s.lights.len();
    let mut linear_on = vec![false; scene.polygons.len()];
    for r in s.linear.iter().flat_map(|l| l.receivers()) {
        linear_on[r] = true;
    }
    for ra in &s.receivers {
        if ra.shadow.is_empty() && ra.area.is_empty() && !linear_on[ra.polygon] {
            continue;
        }
        let p = &scene.polygons[ra.polygon];
        files.push((
            format!("receiver-{}-{}.svg", p.solid, p.face),
            receiver_svg_with(scene, &s, ra, views.receiver(ra.polygon)).into_bytes(),
        ));
        svgs += 1;
        let n = &p.normal;
        let faces = receiver_faces_2d(&rep, ra.polygon, n);
        let img = receiver_image(&faces, RECEIVER_PNG_SIDE, exposure);
        let png = encode_png(img.width, img.height, &img.rgb).map_err(RunError::Write)?;
        files.push((format!("receiver-{}-{}.png", p.solid, p.face), png));
        pngs += 1;
    }
    std::fs::create_dir_all(out).map_err(|e| RunError::Write(format!("{}: {e}", out.display())))?;
    for (name, text) in files {
        let path = out.join(&name);
        std::fs::write(&path, text)
            .map_err(|e| RunError::Write(format!("{}: {e}", path.display())))?;
    }
    let linear_edges: usize = s.linear.iter().map(|l| l.edge_count()).sum();
    let area_edges: usize = s.receivers.iter().map(|r| r.area.len()).sum();
    Ok(Summary {
        receivers: s.receivers.len(),
        shadow_edges: s.edges.len() + linear_edges + area_edges,
        lights: s.lights.len(),
        linear_lights: s.linear.len(),
        area_lights: s.area.len(),
        svgs,
        pngs,
    })
}

/// The longer side of a receiver's PNG, in pixels.
pub const RECEIVER_PNG_SIDE: u32 = 240;

/// A face's irradiance at its sample point, summed over the lights.
fn face_irradiance(f: &FaceEntry) -> f64 {
    f.lights
        .iter()
        .map(|l| match l {
            FaceLightEntry::Point { irradiance, .. }
            | FaceLightEntry::Linear { irradiance, .. }
            | FaceLightEntry::Area { irradiance, .. } => irradiance.f64,
        })
        .sum()
}

/// The greatest face irradiance of the report (0 without faces).
fn max_face_irradiance(rep: &Report) -> f64 {
    rep.receivers
        .iter()
        .flat_map(|r| &r.faces)
        .map(face_irradiance)
        .filter(|e| e.is_finite())
        .fold(0.0, f64::max)
}

/// Receiver `r`'s faces from the report in its chart seen from outside (the dominant normal
/// axis dropped, mirrored when that axis points inwards), with their irradiance.
fn receiver_faces_2d(rep: &Report, r: usize, n: &[Q; 3]) -> Vec<(Vec<Vec<[f64; 2]>>, f64)> {
    let k = dominant_axis(n);
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let mirror = if RationalBackend::to_f64(&n[k]) < 0.0 {
        -1.0
    } else {
        1.0
    };
    let flat = |ring: &Vec<[f64; 3]>| ring.iter().map(|p| [mirror * p[i], p[j]]).collect();
    rep.receivers[r]
        .faces
        .iter()
        .filter_map(|f| {
            let mut rings: Vec<Vec<[f64; 2]>> = vec![flat(f.outer.as_ref()?)];
            rings.extend(f.holes.iter().flatten().map(flat));
            Some((rings, face_irradiance(f)))
        })
        .collect()
}

/// How to run: threads, mode and whether to record timings — [`Options`] with the four
/// modes of [`Mode`] instead of this build's three.
#[derive(Clone, Debug)]
pub struct RunOptions {
    /// Worker threads (`None`: all cores); the output does not depend on it.
    pub threads: Option<usize>,
    /// The arithmetic mode.
    pub mode: Mode,
    /// Record the stage times in `stats.time_ms`.
    pub timings: bool,
    /// Told how far the computation has got (a progress bar); no effect on the output.
    pub progress: Option<Progress>,
}

/// Where a scene comes from.
#[derive(Clone, Copy, Debug)]
pub enum Source<'a> {
    /// A scene file (meshes relative to its directory).
    File(&'a Path),
    /// Scene JSON text and the directory its mesh names are relative to.
    Json(&'a str, &'a Path),
}

/// Runs a scene in any [`Mode`] this build carries, writing into `out` as [`run_scene`]
/// does: `exact-num` in the GMP build runs in `penumbra::exact_num`, which reads the scene
/// itself (so the same validation applies).
///
/// ```
/// use penumbra::io::mode::Mode;
/// use penumbra::io::shadows_cli::{run, RunOptions, Source};
/// let json = r#"{"solids": [{"lamina": [[0,0,0],[4,0,0],[4,4,0],[0,4,0]]},
///                           {"lamina": [[1,1,1],[3,1,1],[2,3,1]]}],
///                "lights": [{"point": [2,2,5]}]}"#;
/// let dir = std::env::temp_dir().join(format!("penumbra-doc-run-{}", std::process::id()));
/// let opts = RunOptions { threads: Some(1), mode: Mode::parse("exact").unwrap(), timings: false, progress: None };
/// let s = run(Source::Json(json, std::path::Path::new(".")), &dir, &opts).unwrap();
/// assert_eq!(s.shadow_edges, 3);
/// # std::fs::remove_dir_all(&dir).ok();
/// ```
pub fn run(src: Source<'_>, out: &Path, opts: &RunOptions) -> Result<Summary, RunError> {
    if let Some(arithmetic) = opts.mode.local() {
        let o = Options {
            threads: opts.threads,
            arithmetic,
            progress: opts.progress.clone(),
        };
        let scene = match src {
            Source::File(p) => Scene::load(p),
            Source::Json(text, base) => Scene::from_json_str(text, base),
        }
        .map_err(RunError::Scene)?;
        return run_scene(&scene, out, &o, opts.timings);
    }
    #[cfg(all(feature = "exact-num", feature = "rug"))]
    if opts.mode == Mode::ExactNum {
        use crate::exact_num as twin;
        let src = match src {
            Source::File(p) => twin::io::shadows_cli::Source::File(p),
            Source::Json(t, b) => twin::io::shadows_cli::Source::Json(t, b),
        };
        let t = twin::io::shadows_cli::RunOptions {
            threads: opts.threads,
            mode: twin::io::mode::Mode::ExactNum,
            timings: opts.timings,
            // the twin's stages are the same enum compiled again: the same order
            progress: opts.progress.clone().map(|p| {
                twin::shadow::Progress::new(move |s, done, total| {
                    p.report(crate::shadow::Stage::ALL[s as usize], done, total)
                })
            }),
        };
        let s = twin::io::shadows_cli::run(src, out, &t).map_err(RunError::ExactNum)?;
        return Ok(Summary {
            receivers: s.receivers,
            shadow_edges: s.shadow_edges,
            lights: s.lights,
            linear_lights: s.linear_lights,
            area_lights: s.area_lights,
            svgs: s.svgs,
            pngs: s.pngs,
        });
    }
    Err(RunError::Mode(ModeError::Unavailable(opts.mode)))
}
