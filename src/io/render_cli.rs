//! `penumbra render` and `penumbra export` (docs/cli.md): read a scene, compute what is
//! needed, write one file. Everything is computed before anything is written, so bad input
//! writes nothing.

use super::export::{face_mesh, to_ply};
use crate::num::{parse_rational, Q};
use crate::render::{
    auto_exposure, encode_png, render_exact, render_monte_carlo, to_rgb, Camera, RenderError,
};
use crate::scene::{load_camera, CameraSpec, Scene, SceneError};
use crate::shadow::{scene_shadows, Options, Progress, ShadowError};
use std::fmt;
use std::path::Path;

/// Why a `render` or `export` run failed.
#[derive(Debug)]
pub enum RenderCliError {
    /// The scene (or its camera) could not be read or is invalid.
    Scene(SceneError),
    /// The `--camera` text is malformed, or the camera it gives is invalid.
    Camera(String),
    /// The scene has no vertex to frame and no camera.
    NothingToFrame,
    /// The output's extension is not one the command writes.
    Format(String),
    /// The shadow pipeline failed.
    Shadow(ShadowError),
    /// The image could not be rendered.
    Render(RenderError),
    /// The output could not be written.
    Write(String),
}

impl fmt::Display for RenderCliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderCliError::Scene(e) => write!(f, "{e}"),
            RenderCliError::Camera(m) => write!(f, "bad camera: {m}"),
            RenderCliError::NothingToFrame => {
                write!(f, "the scene has no vertex to frame and no camera")
            }
            RenderCliError::Format(m) => write!(f, "{m}"),
            RenderCliError::Shadow(e) => write!(f, "{e}"),
            RenderCliError::Render(e) => write!(f, "{e}"),
            RenderCliError::Write(m) => write!(f, "cannot write output: {m}"),
        }
    }
}

impl std::error::Error for RenderCliError {}

/// The options of `render`.
#[derive(Clone, Debug)]
pub struct RenderOptions {
    /// Pixels per row and rows.
    pub size: (u32, u32),
    /// `Some(N)`: the Monte Carlo image with `N` samples per light and pixel instead of the
    /// exact one.
    pub samples: Option<usize>,
    /// Worker threads (`None`: all cores); the image does not depend on it.
    pub threads: Option<usize>,
    /// The `--camera` text overriding the scene's (or the default) camera's fields.
    pub camera: Option<String>,
    /// The exposure (`None`: 1 / the image's greatest irradiance).
    pub exposure: Option<f64>,
    /// Told how far the shadow computation has got; no effect on the output.
    pub progress: Option<Progress>,
}

/// What `render` made.
#[derive(Clone, Debug)]
pub struct RenderSummary {
    /// Pixels per row and rows.
    pub size: (u32, u32),
    /// Pixels showing a polygon.
    pub covered: usize,
    /// The greatest irradiance of a pixel.
    pub max_irradiance: f64,
    /// The exposure used.
    pub exposure: f64,
    /// Monte Carlo samples, if it was that image.
    pub samples: Option<usize>,
}

impl fmt::Display for RenderSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = match self.samples {
            Some(n) => format!("Monte Carlo image, {n} samples per light and pixel"),
            None => "exact image".to_string(),
        };
        write!(
            f,
            "{what}, {}x{} pixels, {} showing the scene, greatest irradiance {:.6}, exposure {:.6}",
            self.size.0, self.size.1, self.covered, self.max_irradiance, self.exposure
        )
    }
}

/// `base` with the fields named in `flag` replaced: `;`-separated `key=value` pairs, keys
/// `eye`, `look_at`, `up` (values `x,y,z`) and `fov_deg` (or `fov`), numbers exact decimals
/// or fractions as in scene files; the result checked as a scene's camera is.
///
/// ```
/// use penumbra::io::render_cli::camera_override;
/// use penumbra::num::{RationalBackend, Q};
/// use penumbra::scene::CameraSpec;
/// let q = |v: [i64; 3]| v.map(Q::from_i64_exact);
/// let base = CameraSpec::new(q([0, -5, 2]), q([0, 0, 0]), q([0, 0, 1]), Q::from_i64_exact(45)).unwrap();
/// let c = camera_override(&base, "eye=1,-5,2; fov=30").unwrap();
/// assert_eq!(c.eye, q([1, -5, 2]));
/// assert_eq!(c.fov_deg, Q::from_i64_exact(30));
/// assert!(camera_override(&base, "eye=1,2").is_err());
/// assert!(camera_override(&base, "look_at=1,-5,2;eye=1,-5,2").is_err());
/// ```
pub fn camera_override(base: &CameraSpec, flag: &str) -> Result<CameraSpec, String> {
    let mut c = base.clone();
    let number = |s: &str| parse_rational::<Q>(s.trim()).map_err(|e| format!("{s:?}: {e}"));
    let point = |key: &str, v: &str| -> Result<[Q; 3], String> {
        let parts: Vec<&str> = v.split(',').collect();
        if parts.len() != 3 {
            return Err(format!("{key} needs x,y,z, found {v:?}"));
        }
        Ok([number(parts[0])?, number(parts[1])?, number(parts[2])?])
    };
    for item in flag.split(';').map(str::trim).filter(|s| !s.is_empty()) {
        let (key, value) = item
            .split_once('=')
            .ok_or_else(|| format!("expected key=value, found {item:?}"))?;
        match key.trim() {
            "eye" => c.eye = point("eye", value)?,
            "look_at" => c.look_at = point("look_at", value)?,
            "up" => c.up = point("up", value)?,
            "fov_deg" | "fov" => c.fov_deg = number(value)?,
            k => {
                return Err(format!(
                    "unknown key {k:?} (expected eye, look_at, up, fov_deg)"
                ))
            }
        }
    }
    CameraSpec::new(c.eye, c.look_at, c.up, c.fov_deg)
}

/// The camera of a render: the scene's `camera`, else the default framing
/// ([`Camera::framing`]), with `flag`'s fields replaced.
pub fn choose_camera(
    scene: &Scene,
    in_file: Option<CameraSpec>,
    flag: Option<&str>,
) -> Result<CameraSpec, RenderCliError> {
    let base = match in_file {
        Some(c) => c,
        None => Camera::framing(scene).ok_or(RenderCliError::NothingToFrame)?,
    };
    match flag {
        Some(f) => camera_override(&base, f).map_err(RenderCliError::Camera),
        None => Ok(base),
    }
}

/// The PNG bytes of the render of `scene` through `camera` (module docs).
pub fn render_png(
    scene: &Scene,
    camera: &CameraSpec,
    opts: &RenderOptions,
) -> Result<(Vec<u8>, RenderSummary), RenderCliError> {
    let cam = Camera::new(camera);
    let (w, h) = opts.size;
    let values = match opts.samples {
        Some(n) => render_monte_carlo(scene, &cam, w, h, n, opts.threads)
            .map_err(RenderCliError::Render)?
            .values(),
        None => {
            let o = Options {
                threads: opts.threads,
                progress: opts.progress.clone(),
                ..Options::default()
            };
            let s = scene_shadows(scene, &o).map_err(RenderCliError::Shadow)?;
            render_exact(scene, &s, &cam, w, h, opts.threads)
                .map_err(RenderCliError::Render)?
                .values()
        }
    };
    let exposure = opts.exposure.unwrap_or_else(|| auto_exposure(&values));
    let png = encode_png(w, h, &to_rgb(&values, exposure)).map_err(RenderCliError::Write)?;
    let summary = RenderSummary {
        size: opts.size,
        covered: values.iter().flatten().count(),
        max_irradiance: values.iter().flatten().copied().fold(0.0, f64::max),
        exposure,
        samples: opts.samples,
    };
    Ok((png, summary))
}

fn extension(out: &Path) -> String {
    out.extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default()
}

fn write(out: &Path, bytes: &[u8]) -> Result<(), RenderCliError> {
    std::fs::write(out, bytes).map_err(|e| RenderCliError::Write(format!("{}: {e}", out.display())))
}

/// `penumbra render SCENE --out FILE.png`: reads the scene file and its camera, renders,
/// writes the PNG.
pub fn run_render(
    scene: &Path,
    out: &Path,
    opts: &RenderOptions,
) -> Result<RenderSummary, RenderCliError> {
    if extension(out) != "png" {
        return Err(RenderCliError::Format(format!(
            "{}: render writes PNG (a .png file)",
            out.display()
        )));
    }
    let s = Scene::load(scene).map_err(RenderCliError::Scene)?;
    let in_file = load_camera(scene).map_err(RenderCliError::Scene)?;
    let camera = choose_camera(&s, in_file, opts.camera.as_deref())?;
    let (png, summary) = render_png(&s, &camera, opts)?;
    write(out, &png)?;
    Ok(summary)
}

/// What `export` wrote.
#[derive(Clone, Debug)]
pub struct ExportSummary {
    /// Vertices.
    pub vertices: usize,
    /// Triangles.
    pub triangles: usize,
    /// Faces triangulated.
    pub faces: usize,
    /// Faces left out (not met on valid input).
    pub skipped: usize,
}

impl fmt::Display for ExportSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} faces as {} triangles on {} vertices",
            self.faces, self.triangles, self.vertices
        )?;
        if self.skipped > 0 {
            write!(f, ", {} faces left out", self.skipped)?;
        }
        Ok(())
    }
}

/// `penumbra export SCENE --out FILE.ply`: the receivers' faces as a PLY mesh
/// ([`super::export`]).
pub fn run_export(
    scene: &Path,
    out: &Path,
    threads: Option<usize>,
    progress: Option<Progress>,
) -> Result<ExportSummary, RenderCliError> {
    if extension(out) != "ply" {
        return Err(RenderCliError::Format(format!(
            "{}: export writes PLY (a .ply file)",
            out.display()
        )));
    }
    let s = Scene::load(scene).map_err(RenderCliError::Scene)?;
    let o = Options {
        threads,
        progress,
        ..Options::default()
    };
    let shadows = scene_shadows(&s, &o).map_err(RenderCliError::Shadow)?;
    let mesh = face_mesh(&s, &shadows);
    write(out, to_ply(&mesh).as_bytes())?;
    Ok(ExportSummary {
        vertices: mesh.vertices.len(),
        triangles: mesh.triangles.len(),
        faces: mesh.attributes.len() - mesh.skipped.len(),
        skipped: mesh.skipped.len(),
    })
}
