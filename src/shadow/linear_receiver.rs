//! The arrangement of the linear lights' shadow edges on one receiving polygon: its boundary
//! and every linear-light shadow edge on it — the endpoints' edges, the traced edges, the
//! edges cast at planar critical points and at touch points — with overlaps merged and counted (the planar edges
//! of one face critical point always overlap).
//!
//! Built exactly when every one of those edges is a segment with rational endpoints, which is
//! the case whenever the receiver's traces start and end at rational critical parameters (EV
//! events, planar critical points, the light's ends) and no apparent vertex casts a conic
//! there. A receiver with a conic arc or an endpoint in `Q(√D)` (an EEE event) keeps
//! [`LinearArrangement::Omitted`]: the arrangement of conic arcs and of segments with
//! algebraic endpoints is not built yet (issue 4). Faces are not labelled by what part of the
//! light they see yet.

use super::linear::{LinearShadows, TraceCurve};
use super::point::ShadowEdge;
use crate::arrangement::Arrangement;
use crate::kernel::{dominant_axis, drop_axis, Point2};
use crate::num::{Surd, Q};
use crate::scene::{PolygonId, Scene};

/// Which linear-light shadow edge a curve of the arrangement is (indices into
/// [`crate::shadow::Shadows::linear`] and its lists).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum LinearEdgeRef {
    /// `linear[light].endpoint_edges[end][index]`.
    Endpoint {
        /// Index into `Shadows::linear`.
        light: usize,
        /// 0 for the light's end `a`, 1 for `b`.
        end: usize,
        /// Index into that end's edges.
        index: usize,
    },
    /// `linear[light].traced[index]`.
    Traced {
        /// Index into `Shadows::linear`.
        light: usize,
        /// Index into its traced edges.
        index: usize,
    },
    /// `linear[light].planar[index]`.
    Planar {
        /// Index into `Shadows::linear`.
        light: usize,
        /// Index into its planar edges.
        index: usize,
    },
    /// `linear[light].touch[index]`.
    Touch {
        /// Index into `Shadows::linear`.
        light: usize,
        /// Index into its touch edges.
        index: usize,
    },
}

/// The outcome for one receiver.
#[derive(Debug)]
pub enum LinearArrangement {
    /// Every edge is a rational segment: the exact arrangement of the boundary (curves
    /// `0..n_boundary`) and the edges (curve `n_boundary + i` is `edges[i]`), in the receiver's
    /// plane with coordinate `axis` dropped.
    Built {
        /// The arrangement.
        arrangement: Box<Arrangement>,
        /// Number of boundary edges.
        n_boundary: usize,
    },
    /// Not built: some edges are conic arcs or have endpoints with irrational coordinates.
    Omitted {
        /// Edges on conic arcs.
        conics: usize,
        /// Straight edges with an endpoint in `Q(√D)`, `D` not a square.
        irrational: usize,
    },
}

/// The linear lights' arrangement on one receiver.
#[derive(Debug)]
pub struct LinearReceiver {
    /// The receiving polygon.
    pub polygon: PolygonId,
    /// The coordinate dropped to map its plane to 2D (its dominant normal axis).
    pub axis: usize,
    /// Its linear-light shadow edges, in the order of their curves.
    pub edges: Vec<LinearEdgeRef>,
    /// The arrangement, or why there is none yet.
    pub outcome: LinearArrangement,
}

impl LinearReceiver {
    /// Lifts a point of the arrangement's plane back to the receiver's plane in space.
    pub fn lift(&self, scene: &Scene, p: &Point2<Q>) -> [Q; 3] {
        super::receiver::lift(scene, self.polygon, self.axis, p)
    }

    /// What part of linear light `light` the bounded face `f` of the built arrangement sees
    /// ([`super::visible_parts`] at the face's sample point: on a face of a complete
    /// arrangement every point sees the same parts, delimited alike). `None` when the
    /// arrangement is not built, `f` is the unbounded face, or light `light` is not linear.
    pub fn face_light_seen(
        &self,
        scene: &Scene,
        f: usize,
        light: usize,
    ) -> Option<Vec<super::VisiblePart>> {
        let arr = self.arrangement()?;
        let Some(crate::scene::Light::Linear([a, b])) = scene.lights.get(light) else {
            return None;
        };
        if f == 0 || f >= arr.num_faces() {
            return None;
        }
        let x = self.lift(scene, &arr.sample_point(f));
        Some(super::visible_parts(
            scene,
            self.polygon,
            &x,
            a.coords(),
            b.coords(),
        ))
    }

    /// The arrangement, when built.
    pub fn arrangement(&self) -> Option<&Arrangement> {
        match &self.outcome {
            LinearArrangement::Built { arrangement, .. } => Some(arrangement),
            LinearArrangement::Omitted { .. } => None,
        }
    }

    /// The segments the arrangement was built from (boundary, then edges), when built.
    pub fn input_segments(
        &self,
        scene: &Scene,
        linear: &[LinearShadows],
    ) -> Option<Vec<[Point2<Q>; 2]>> {
        self.arrangement()?;
        let mut segs = boundary(scene, self.polygon, self.axis);
        for e in &self.edges {
            segs.push(rational_segment(linear, e, self.axis)?);
        }
        Some(segs)
    }
}

fn boundary(scene: &Scene, r: PolygonId, k: usize) -> Vec<[Point2<Q>; 2]> {
    let pts: Vec<Point2<Q>> = scene
        .polygon_points(r)
        .map(|p| drop_axis(p.coords(), k))
        .collect();
    let n = pts.len();
    (0..n)
        .map(|i| [pts[i].clone(), pts[(i + 1) % n].clone()])
        .collect()
}

fn point_segment(e: &ShadowEdge, k: usize) -> [Point2<Q>; 2] {
    [
        drop_axis(e.endpoints[0].coords(), k),
        drop_axis(e.endpoints[1].coords(), k),
    ]
}

/// The point of `Q³` a surd point is, when every coordinate is rational.
fn rational_point(p: &[Surd<Q>; 3]) -> Option<[Q; 3]> {
    let c = |s: &Surd<Q>| s.as_rational().cloned();
    Some([c(&p[0])?, c(&p[1])?, c(&p[2])?])
}

/// The edge as a rational 2D segment, or `None` (a conic arc, or an irrational endpoint).
fn rational_segment(
    linear: &[LinearShadows],
    e: &LinearEdgeRef,
    k: usize,
) -> Option<[Point2<Q>; 2]> {
    match *e {
        LinearEdgeRef::Endpoint { light, end, index } => {
            Some(point_segment(&linear[light].endpoint_edges[end][index], k))
        }
        LinearEdgeRef::Planar { light, index } => {
            Some(point_segment(&linear[light].planar[index].edge, k))
        }
        LinearEdgeRef::Touch { light, index } => {
            Some(point_segment(&linear[light].touch[index].edge, k))
        }
        LinearEdgeRef::Traced { light, index } => {
            let t = &linear[light].traced[index];
            if !matches!(t.curve, TraceCurve::Segment) {
                return None;
            }
            let a = rational_point(&t.endpoints[0])?;
            let b = rational_point(&t.endpoints[1])?;
            Some([drop_axis(&a, k), drop_axis(&b, k)])
        }
    }
}

/// The linear lights' arrangement of every receiver that has linear-light shadow edges, in
/// polygon order (effects on demand: receivers without any are skipped).
pub fn linear_receivers(scene: &Scene, linear: &[LinearShadows]) -> Vec<LinearReceiver> {
    let mut by_receiver: Vec<Vec<LinearEdgeRef>> = vec![Vec::new(); scene.polygons.len()];
    for (light, l) in linear.iter().enumerate() {
        for (end, edges) in l.endpoint_edges.iter().enumerate() {
            for (index, e) in edges.iter().enumerate() {
                by_receiver[e.receiver].push(LinearEdgeRef::Endpoint { light, end, index });
            }
        }
        for (index, e) in l.traced.iter().enumerate() {
            by_receiver[e.receiver].push(LinearEdgeRef::Traced { light, index });
        }
        for (index, e) in l.planar.iter().enumerate() {
            by_receiver[e.edge.receiver].push(LinearEdgeRef::Planar { light, index });
        }
        for (index, e) in l.touch.iter().enumerate() {
            by_receiver[e.edge.receiver].push(LinearEdgeRef::Touch { light, index });
        }
    }
    by_receiver
        .into_iter()
        .enumerate()
        .filter(|(_, edges)| !edges.is_empty())
        .map(|(polygon, edges)| {
            let axis = dominant_axis(&scene.polygons[polygon].normal);
            let mut segs = boundary(scene, polygon, axis);
            let n_boundary = segs.len();
            let (mut conics, mut irrational) = (0, 0);
            for e in &edges {
                match rational_segment(linear, e, axis) {
                    Some(s) => segs.push(s),
                    None => match e {
                        LinearEdgeRef::Traced { light, index }
                            if !matches!(
                                linear[*light].traced[*index].curve,
                                TraceCurve::Segment
                            ) =>
                        {
                            conics += 1
                        }
                        _ => irrational += 1,
                    },
                }
            }
            let outcome = if conics + irrational == 0 {
                LinearArrangement::Built {
                    arrangement: Box::new(Arrangement::build(&segs, &[])),
                    n_boundary,
                }
            } else {
                LinearArrangement::Omitted { conics, irrational }
            };
            LinearReceiver {
                polygon,
                axis,
                edges,
                outcome,
            }
        })
        .collect()
}
