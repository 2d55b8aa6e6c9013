//! The optional `camera` of a scene file: where `penumbra render` looks from
//! (`docs/scene.md`). Exact points like the rest of the scene; checked here, used by
//! `render::Camera`.

use super::error::SceneError;
use super::json::{fields, object, point, schema};
use crate::kernel::vec3;
use crate::num::{rational_from_json, ExactRing, RationalBackend, Q};
use serde_json::Value;
use std::path::Path;

/// A pinhole camera: the eye, the point looked at, the up direction and the vertical field
/// of view in degrees.
///
/// ```
/// use penumbra::num::{RationalBackend, Q};
/// use penumbra::scene::CameraSpec;
/// let q = |v: [i64; 3]| v.map(Q::from_i64_exact);
/// let c = CameraSpec::new(q([0, -5, 2]), q([0, 0, 0]), q([0, 0, 1]), Q::from_i64_exact(40));
/// assert!(c.is_ok());
/// // up along the view direction: no camera
/// assert!(CameraSpec::new(q([0, 0, 5]), q([0, 0, 0]), q([0, 0, 1]), Q::from_i64_exact(40)).is_err());
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CameraSpec {
    /// The pinhole.
    pub eye: [Q; 3],
    /// A point on the view axis, in front of the eye.
    pub look_at: [Q; 3],
    /// Not parallel to the view axis; the image's up is its part across the axis.
    pub up: [Q; 3],
    /// The vertical field of view, in degrees, strictly between 0 and 180.
    pub fov_deg: Q,
}

impl CameraSpec {
    /// A camera, checked exactly: `look_at ≠ eye`, `up` not parallel to `look_at − eye`,
    /// `0 < fov_deg < 180`; else why not, as text.
    pub fn new(eye: [Q; 3], look_at: [Q; 3], up: [Q; 3], fov_deg: Q) -> Result<CameraSpec, String> {
        let f = vec3::sub(&look_at, &eye);
        if f.iter().all(|c| c.is_zero()) {
            return Err("look_at equals eye".into());
        }
        if vec3::cross(&f, &up).iter().all(|c| c.is_zero()) {
            return Err("up is zero or parallel to the view direction look_at - eye".into());
        }
        if fov_deg <= Q::from_i64_exact(0) || fov_deg >= Q::from_i64_exact(180) {
            return Err(format!(
                "fov_deg must lie strictly between 0 and 180, found {fov_deg}"
            ));
        }
        Ok(CameraSpec {
            eye,
            look_at,
            up,
            fov_deg,
        })
    }
}

/// The default vertical field of view, in degrees, when `fov_deg` is absent.
pub const DEFAULT_FOV_DEG: i64 = 45;

/// Reads the `camera` object at `path`: `eye` and `look_at` required, `up` (default
/// `[0, 0, 1]`) and `fov_deg` (default [`DEFAULT_FOV_DEG`]) optional.
pub(super) fn parse(v: &Value, path: &str) -> Result<CameraSpec, SceneError> {
    let m = object(v, path)?;
    fields(
        m,
        path,
        &["eye", "look_at", "up", "fov_deg"],
        &["eye", "look_at"],
    )?;
    let at = |k: &str| format!("{path}.{k}");
    let eye = point(&m["eye"], &at("eye"))?.coords().clone();
    let look_at = point(&m["look_at"], &at("look_at"))?.coords().clone();
    let up = match m.get("up") {
        Some(u) => point(u, &at("up"))?.coords().clone(),
        None => [0, 0, 1].map(Q::from_i64_exact),
    };
    let fov_deg = match m.get("fov_deg") {
        Some(f) if f.is_number() || f.is_string() => {
            rational_from_json::<Q>(f).map_err(|error| SceneError::Number {
                path: at("fov_deg"),
                error,
            })?
        }
        Some(_) => return Err(schema(&at("fov_deg"), "expected a number or a string")),
        None => Q::from_i64_exact(DEFAULT_FOV_DEG),
    };
    CameraSpec::new(eye, look_at, up, fov_deg).map_err(|m| schema(path, m))
}

/// The `camera` of scene JSON text, if it has one (`None` without; a schema or number error
/// when it is malformed). The rest of the scene is not read: [`super::Scene::from_json_str`]
/// reads it, and checks the camera the same way.
///
/// ```
/// use penumbra::scene::camera_from_json_str;
/// let text = r#"{"solids": [], "camera": {"eye": [0, -5, 2], "look_at": [0, 0, 0]}}"#;
/// let c = camera_from_json_str(text).unwrap().unwrap();
/// assert_eq!(c.fov_deg.to_string(), "45");
/// assert!(camera_from_json_str(r#"{"solids": [], "camera": {"eye": [0, 0, 0]}}"#).is_err());
/// ```
pub fn camera_from_json_str(text: &str) -> Result<Option<CameraSpec>, SceneError> {
    let v: Value = serde_json::from_str(text).map_err(|e| SceneError::Json {
        message: e.to_string(),
    })?;
    match object(&v, "")?.get("camera") {
        Some(c) => parse(c, "camera").map(Some),
        None => Ok(None),
    }
}

/// The `camera` of a scene file ([`camera_from_json_str`]).
pub fn load_camera(path: &Path) -> Result<Option<CameraSpec>, SceneError> {
    camera_from_json_str(&super::read_text(path)?)
}
