//! Which scene edges can generate an area light's events: the necessary condition that
//! restricts the candidates of `area_mesh` (exact; it drops no event).
//!
//! (The other condition, the shaft, is [`super::shaft`].)
//!
//! * **Contours.** What `x` sees of the light is bounded by the projections of contour edges
//!   (the two polygons of the edge face `x` differently) and the light's own edges. Along an
//!   event line through `x`, a point `l` of the light and a point of the edge, `x` and `l` lie
//!   on opposite sides of both polygons' planes, so the edge is a contour from `x` iff it is
//!   one from `l`; facing is affine in `l`, so an edge whose two polygons both face every
//!   vertex of the light strictly (or both strictly face away from every vertex) is a contour
//!   from no point of the light and generates no event. A vertex generates events only as an
//!   end of a contour edge.

use crate::num::{ExactRing, Sign, Q};
use crate::scene::{EdgeId, Scene};

/// Whether scene edge `e` is a contour edge from some point of the light with vertices
/// `light` ([module docs](self)): not both its polygons strictly facing, or both strictly
/// facing away from, every vertex.
pub(super) fn may_be_contour(scene: &Scene, e: EdgeId, light: &[[Q; 3]]) -> bool {
    let side = |p: usize| -> Option<Sign> {
        let poly = &scene.polygons[p];
        let first = poly.signed_offset(&light[0]).exact_sign();
        (first != Sign::Zero
            && light[1..]
                .iter()
                .all(|l| poly.signed_offset(l).exact_sign() == first))
        .then_some(first)
    };
    let [p0, p1] = scene.edges[e].polygons;
    match (side(p0), side(p1)) {
        (Some(a), Some(b)) => a != b,
        _ => true,
    }
}
