//! Layer 4 — the scene: solids (boxes, laminae, polyhedra, meshes) and lights, read from JSON,
//! OBJ and OFF with exact coordinates, validated exactly, with the half-edge face topology.
//!
//! * [`Scene`] — vertices, polygons (outward Newell normals and planes), undirected edges with
//!   their two polygons (the half-edge twins), solids and lights; O(1) [`Scene::adjacent`].
//! * [`SceneBuilder`] — `add_box`, `add_lamina`, `add_polyhedron`, `add_mesh`, `add_light`,
//!   `build` (validates everything).
//! * [`SceneError`] — one typed error per defect, naming the offending element.
//!
//! Every solid is a closed orientable 2-manifold of any genus (a lamina is closed by its two
//! faces of opposite orientation), faces are simple planar polygons (possibly non-convex, no
//! holes), no two solids interpenetrate (exact and complete, see `interpenetration`), and no
//! light lies inside a closed solid. The JSON schema, mesh rules, checks and limits are in
//! `docs/scene.md`.
//!
//! ```
//! use penumbra::scene::{Light, Scene, SolidKind};
//! use penumbra::num::{Q, RationalBackend};
//! use penumbra::kernel::Point3;
//! let text = r#"{"solids": [{"box": {"min": [0, 0, 0], "max": [1, 1, 0.5]}},
//!                           {"lamina": [[0, 0, 0.5], [1, 0, 0.5], [0, 1, 0.5]]}],
//!                "lights": [{"point": [0.1, "1/3", 2]}]}"#;
//! let scene = Scene::from_json_str(text, std::path::Path::new(".")).unwrap();
//! assert_eq!(scene.solids[1].kind, SolidKind::Lamina);
//! assert_eq!(scene.polygons.len(), 8);
//! let light = Point3::<Q>::new([Q::from_ratio(1, 10), Q::from_ratio(1, 3), Q::from_i64_exact(2)]);
//! assert_eq!(scene.lights[0], Light::Point(light));
//! ```

mod build;
mod camera;
mod distant;
mod error;
mod geom;
pub mod grid;
mod inside;
mod interpenetration;
mod json;
mod lights;
mod mesh;
mod model;
pub mod sun;
mod validate;

pub use build::{SceneBuilder, MAX_FACE_VERTICES, MAX_LIGHTS, MAX_POLYGONS, MAX_VERTICES};
pub use camera::{camera_from_json_str, load_camera, CameraSpec, DEFAULT_FOV_DEG};
pub use distant::DistantFrame;
pub use error::SceneError;
pub use model::{EdgeId, Light, Polygon, PolygonId, Scene, SceneEdge, Solid, SolidKind, VertexId};

use std::path::Path;

/// Scene and mesh files larger than this (256 MiB) are rejected.
pub const MAX_FILE_BYTES: usize = 256 << 20;

/// Reads a file as UTF-8 text within [`MAX_FILE_BYTES`].
fn read_text(path: &Path) -> Result<String, SceneError> {
    let name = path.display().to_string();
    let io = |e: std::io::Error| SceneError::Io {
        path: name.clone(),
        message: e.to_string(),
    };
    let len = std::fs::metadata(path).map_err(io)?.len();
    if len > MAX_FILE_BYTES as u64 {
        return Err(SceneError::TooLarge {
            what: format!("file {name}"),
            limit: MAX_FILE_BYTES,
        });
    }
    let bytes = std::fs::read(path).map_err(io)?;
    if bytes.len() > MAX_FILE_BYTES {
        return Err(SceneError::TooLarge {
            what: format!("file {name}"),
            limit: MAX_FILE_BYTES,
        });
    }
    String::from_utf8(bytes).map_err(|_| SceneError::NotUtf8 { path: name.clone() })
}

impl Scene {
    /// Reads a scene from JSON text; mesh file names are resolved relative to `base_dir`
    /// (absolute names are used as they are). Validates everything.
    pub fn from_json_str(text: &str, base_dir: &Path) -> Result<Scene, SceneError> {
        if text.len() > MAX_FILE_BYTES {
            return Err(SceneError::TooLarge {
                what: "scene text".to_string(),
                limit: MAX_FILE_BYTES,
            });
        }
        json::parse(text, base_dir)?.build()
    }

    /// Reads a scene JSON file (bytes; non-UTF-8 is [`SceneError::NotUtf8`]); meshes are
    /// resolved relative to the file's directory.
    pub fn load(path: &Path) -> Result<Scene, SceneError> {
        let text = read_text(path)?;
        let base = path.parent().unwrap_or(Path::new("."));
        Scene::from_json_str(&text, base)
    }

    /// A new, empty [`SceneBuilder`].
    pub fn builder() -> SceneBuilder {
        SceneBuilder::new()
    }
}
