//! Typed scene errors: every variant names the offending element.

use crate::num::NumberError;
use thiserror::Error;

/// Why a scene could not be read or is not valid.
///
/// Solid, face and light indices are 0-based positions in the order the solids and lights were
/// added (JSON order; a mesh file contributes one solid per connected component). Vertex indices
/// are 0-based and local to their solid (the position in the solid's own vertex list).
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum SceneError {
    /// A file could not be read.
    #[error("cannot read {path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// A file is not UTF-8 text.
    #[error("{path} is not UTF-8 text")]
    NotUtf8 {
        /// The file.
        path: String,
    },
    /// Malformed JSON (the message carries line and column).
    #[error("malformed JSON: {message}")]
    Json {
        /// serde_json's message, with line and column.
        message: String,
    },
    /// JSON of the wrong shape: wrong type, missing or unknown field.
    #[error("scene schema error at {path}: {message}")]
    Schema {
        /// Where, e.g. `solids[2].box.min`.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// A coordinate that is not an exact finite number.
    #[error("bad number at {path}: {error}")]
    Number {
        /// Where, e.g. `solids[0].lamina[2][1]`.
        path: String,
        /// Why.
        error: NumberError,
    },
    /// An OBJ/OFF syntax error.
    #[error("{file}:{line}: {message}")]
    Mesh {
        /// The mesh file.
        file: String,
        /// 1-based line number (0 when the file as a whole is at fault).
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A face whose vertices do not lie in one plane.
    #[error("solid {solid}, face {face}: vertices are not coplanar")]
    NonPlanarFace {
        /// Solid index.
        solid: usize,
        /// Face index within the solid.
        face: usize,
    },
    /// A face with fewer than 3 distinct vertices, all vertices collinear, or zero area.
    #[error("solid {solid}, face {face}: degenerate face (fewer than 3 vertices, collinear or zero area)")]
    DegenerateFace {
        /// Solid index.
        solid: usize,
        /// Face index within the solid.
        face: usize,
    },
    /// A face polygon that is not simple.
    #[error("solid {solid}, face {face}: the face polygon intersects itself")]
    SelfIntersectingFace {
        /// Solid index.
        solid: usize,
        /// Face index within the solid.
        face: usize,
    },
    /// A vertex occurring twice in one face (the same index, or equal coordinates).
    #[error("solid {solid}, face {face}: vertex {vertex} occurs twice")]
    RepeatedVertex {
        /// Solid index.
        solid: usize,
        /// Face index within the solid.
        face: usize,
        /// The repeated vertex (local index).
        vertex: usize,
    },
    /// A face index beyond the solid's vertex list.
    #[error("solid {solid}, face {face}: vertex index {index} out of range")]
    VertexOutOfRange {
        /// Solid index.
        solid: usize,
        /// Face index within the solid.
        face: usize,
        /// The offending index.
        index: usize,
    },
    /// An edge used by three or more faces.
    #[error("solid {solid}: edge {a}-{b} belongs to more than two faces")]
    NonManifoldEdge {
        /// Solid index.
        solid: usize,
        /// Smaller local vertex index of the edge.
        a: usize,
        /// Larger local vertex index of the edge.
        b: usize,
    },
    /// An edge used by one face only: the surface is not closed.
    #[error("solid {solid}: edge {a}-{b} belongs to one face only (open surface)")]
    OpenMesh {
        /// Solid index.
        solid: usize,
        /// Smaller local vertex index of the edge.
        a: usize,
        /// Larger local vertex index of the edge.
        b: usize,
    },
    /// An edge traversed twice in the same direction: neighbouring faces disagree on orientation.
    #[error("solid {solid}: edge {a}-{b} is traversed twice in the same direction (inconsistent orientation)")]
    InconsistentOrientation {
        /// Solid index.
        solid: usize,
        /// Smaller local vertex index of the edge.
        a: usize,
        /// Larger local vertex index of the edge.
        b: usize,
    },
    /// A closed, consistently oriented solid whose faces are clockwise seen from outside
    /// (signed volume not positive).
    #[error("solid {solid}: faces are oriented inwards (signed volume is not positive)")]
    InvertedOrientation {
        /// Solid index.
        solid: usize,
    },
    /// A box with `min >= max` on an axis.
    #[error("solid {solid}: box min is not below max on axis {axis}")]
    InvertedBox {
        /// Solid index.
        solid: usize,
        /// 0, 1 or 2 (x, y, z).
        axis: usize,
    },
    /// Two solids whose interiors intersect.
    #[error("solids {a} and {b} interpenetrate")]
    Interpenetrating {
        /// The smaller solid index.
        a: usize,
        /// The larger solid index.
        b: usize,
    },
    /// A light (or a part of it) strictly inside a solid.
    #[error("light {light} lies (partly) inside solid {solid}")]
    LightInsideSolid {
        /// Light index.
        light: usize,
        /// Solid index.
        solid: usize,
    },
    /// A light kind a later stage does not support (never reported when loading).
    #[error("light {light}: {kind} lights are not supported here")]
    UnsupportedLight {
        /// Light index.
        light: usize,
        /// The kind (`"linear"`, `"area"`).
        kind: String,
    },
    /// A zero-length linear light or a degenerate area light.
    #[error("light {light}: {message}")]
    DegenerateLight {
        /// Light index.
        light: usize,
        /// What is degenerate.
        message: String,
    },
    /// An input beyond a documented size limit.
    #[error("too large: {what} (limit {limit})")]
    TooLarge {
        /// What exceeded the limit.
        what: String,
        /// The limit.
        limit: usize,
    },
}
