//! Layer 2 — geometry: points, lines (Plücker), planes, exact filtered predicates, the line
//! through a point and two lines, lines through four lines or segments, where a moving point
//! sees three lines aligned, and swaths.

mod aligned;
pub mod box_tree;
pub mod linalg;
mod line;
mod point;
mod point_set;
mod polygon;
mod predicates;
mod stab;
mod stab_filter;
mod stab_segments;
mod swath;
mod through_point;
mod triangulate;

pub use aligned::{aligned_parameters, Aligned};
pub use line::{plane_frame, HPoint, Line, Plane};
pub use point::{is_zero_vec, vec3, Point3};
pub use point_set::PointSet3;
pub use polygon::{
    clip_closed, dominant_axis, drop_axis, lift_to_plane, newell_normal, point_in_polygon,
    point_in_polygon_3d, signed_area2, Containment,
};
pub use predicates::{
    orient2d, orient2d_exact, orient2d_f64, orient2d_in, orient2d_static, orient3d,
    orient3d_adaptive, orient3d_doubles, orient3d_exact, orient3d_f64, orient3d_fixed, orient3d_in,
    orient3d_static, Point2,
};
pub use stab::{
    canonical, meets_flat, stab_flats, Component, Family, Flat, PointDirection, StabError,
    SurdLine, Transversals,
};
pub use stab_filter::{
    count_of, stab_count, stab_count_exact, stab_count_in, INFINITE_TRANSVERSALS,
};
pub use stab_segments::{
    meets_segment, stab_segments, Segment, SegmentComponent, SegmentTransversals,
};
pub use swath::{
    classify_conic, on_quadric, section, swath, Conic, ConicKind, Quadric, SwathDegeneracy,
};
pub use through_point::{line_through_point, ThroughPoint};
pub use triangulate::{triangulate, TriangulateError};
