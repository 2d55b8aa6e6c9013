//! Layer 3 — topology: a generic, coordinate-free half-edge planar map (the paper's
//! `PlanarMap`).
//!
//! See [`PlanarMap`] for the conventions (twins `h ^ 1`, edge `h / 2`, face 0 unbounded) and
//! [`RotationSystem`] for the builder from a rotation system; [`UnionFind`] for disjoint sets.

mod planar_map;
mod union_find;

pub use planar_map::{
    FaceId, FaceSpec, HalfEdgeId, PlanarMap, RotationSystem, TopologyError, VertexId,
};
pub use union_find::UnionFind;
