//! Layer 5 — the visibility map from a point (paper §2.1).
//!
//! [`VisibilityMap::build`] computes, for a viewer at any point outside the solids' interiors
//! (a scene vertex, an edge, a polygon's plane included), the labelled planar map of what it
//! sees over the whole sphere of directions:
//! * the sphere is cut into six exact sectors, the cones over the faces of a cube in an
//!   integer frame ([`Frame`]); in each, the scene edges of front-facing polygons are clipped
//!   and projected, and their exact arrangement is built ([`Sector`]);
//! * every chart face is labelled by the polygon seen first, found by exact depth comparison
//!   of the polygons covering it — no depth order, so cyclic overlap needs nothing special;
//! * the charts are glued along the seams ([`VisibilityMap`]): map edges are maximal arcs
//!   between different labels, map vertices are real (projected scene vertices) or apparent
//!   (crossings), each with its symbolic definition; faces may be multiply connected.

mod critical;
mod frame;
mod map;
mod reach;
mod sector;
mod sweep;
mod view;

pub use critical::{critical_points, rational_between, CriticalKind, CriticalPoint, CriticalStats};
pub use frame::{Frame, SectorId};
pub use map::{MapEdge, MapVertex, VertexKind, VisibilityMap};
pub use sector::{Curve, Label, Sector};
pub use sweep::{critical_points_sweep, critical_points_sweep_maps, SweepMaps};
pub(crate) use view::Hits;
pub use view::View;

/// Why a visibility map could not be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum VisibilityError {
    /// Every candidate frame has a scene edge in a seam plane (never seen; the list of frames
    /// is long enough for scenes with a handful of edge directions per plane).
    NoFrame,
    /// An internal invariant failed (labels disagree across an edge or seam, Euler's formula):
    /// a bug, reported instead of a wrong answer.
    Inconsistent(String),
}

impl std::fmt::Display for VisibilityError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            VisibilityError::NoFrame => write!(f, "no sector frame avoids every scene edge"),
            VisibilityError::Inconsistent(m) => {
                write!(f, "internal inconsistency in the visibility map: {m}")
            }
        }
    }
}

impl std::error::Error for VisibilityError {}
