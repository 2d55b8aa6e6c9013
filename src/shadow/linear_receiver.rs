//! The linear lights' shadow edges as pieces of the receivers' arrangements
//! ([`super::ReceiverArrangement`]): which edges lie on which receiver ([`LinearEdgeRef`]:
//! the endpoints' edges, the traced edges, the edges cast at planar critical points and at
//! touch points, the contact edges; the endpoints' contact edges are left out, the contact
//! edges contain them), and each edge as a piece of the receiver's plane — a rational segment
//! when it is one (EV events, planar critical points, the light's ends), else a traced edge's
//! map in the light's parameter or a contact edge's line in its own ([`edge_piece`]).

use super::linear::{LinearShadows, TraceCurve};
use super::receiver::point_segment;
use crate::arrangement::{CurveError, ParamCurve, Piece};
use crate::kernel::{drop_axis, Point2};
use crate::num::{Poly, Ring, Surd, Q};
use crate::scene::Scene;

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
    /// `linear[light].contact[index]`.
    Contact {
        /// Index into `Shadows::linear`.
        light: usize,
        /// Index into its contact edges.
        index: usize,
    },
}

impl LinearEdgeRef {
    /// The linear light it belongs to: its index into [`crate::shadow::Shadows::linear`].
    pub fn light(&self) -> usize {
        match *self {
            LinearEdgeRef::Endpoint { light, .. }
            | LinearEdgeRef::Traced { light, .. }
            | LinearEdgeRef::Planar { light, .. }
            | LinearEdgeRef::Touch { light, .. }
            | LinearEdgeRef::Contact { light, .. } => light,
        }
    }

    /// The same edge of the linear light at index `light` (after lights were inserted or
    /// removed before it).
    pub(super) fn with_light(self, to: usize) -> LinearEdgeRef {
        match self {
            LinearEdgeRef::Endpoint { end, index, .. } => LinearEdgeRef::Endpoint {
                light: to,
                end,
                index,
            },
            LinearEdgeRef::Traced { index, .. } => LinearEdgeRef::Traced { light: to, index },
            LinearEdgeRef::Planar { index, .. } => LinearEdgeRef::Planar { light: to, index },
            LinearEdgeRef::Touch { index, .. } => LinearEdgeRef::Touch { light: to, index },
            LinearEdgeRef::Contact { index, .. } => LinearEdgeRef::Contact { light: to, index },
        }
    }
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
            surd_segment(&t.endpoints, k)
        }
        LinearEdgeRef::Contact { light, index } => {
            surd_segment(&linear[light].contact[index].endpoints, k)
        }
    }
}

/// The segment between two surd points as a rational 2D segment, when both are rational.
fn surd_segment(e: &[[Surd<Q>; 3]; 2], k: usize) -> Option<[Point2<Q>; 2]> {
    let a = rational_point(&e[0])?;
    let b = rational_point(&e[1])?;
    Some([drop_axis(&a, k), drop_axis(&b, k)])
}

/// The edge as a curve of the receiver's plane with coordinate `k` dropped: a rational
/// segment, or a traced edge's map in the light's parameter over its interval.
pub fn edge_curve(
    scene: &Scene,
    linear: &[LinearShadows],
    e: &LinearEdgeRef,
    k: usize,
) -> Result<ParamCurve, CurveError> {
    if let LinearEdgeRef::Traced { light, index } = *e {
        let t = &linear[light].traced[index];
        let (x, w) = t.trace_polys(scene).ok_or(CurveError::Constant)?;
        // the two coordinates `drop_axis` keeps
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let h = [x[i].clone(), x[j].clone(), w];
        return ParamCurve::new(h, t.interval[0].clone(), t.interval[1].clone());
    }
    if let LinearEdgeRef::Contact { light, index } = *e {
        // the edge's line in its parameter μ over the contact's range
        let c = &linear[light].contact[index];
        let ed = &scene.edges[c.edge];
        let (o, w) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
        let lin = |i: usize| Poly::new(vec![o[i].clone(), w[i].clone() - o[i].clone()]);
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let h = [lin(i), lin(j), Poly::constant(Q::one())];
        return ParamCurve::new(h, c.range[0].clone(), c.range[1].clone());
    }
    let s = rational_segment(linear, e, k).expect("rational unless traced");
    ParamCurve::segment(&s[0], &s[1])
}

/// What kind of piece a linear-light edge is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum EdgeKind {
    /// A segment with rational endpoints.
    Rational,
    /// A traced edge on a conic arc.
    Conic,
    /// A straight edge with an endpoint in `Q(√D)`, `D` not a square.
    Irrational,
}

/// The kind of piece edge `e` is in the plane with coordinate `k` dropped.
pub(super) fn edge_kind(linear: &[LinearShadows], e: &LinearEdgeRef, k: usize) -> EdgeKind {
    if rational_segment(linear, e, k).is_some() {
        return EdgeKind::Rational;
    }
    match *e {
        LinearEdgeRef::Traced { light, index }
            if !matches!(linear[light].traced[index].curve, TraceCurve::Segment) =>
        {
            EdgeKind::Conic
        }
        _ => EdgeKind::Irrational,
    }
}

/// The edge as a piece of the receiver's plane with coordinate `k` dropped: a rational
/// segment when it is one, else its curve ([`edge_curve`]).
pub fn edge_piece(
    scene: &Scene,
    linear: &[LinearShadows],
    e: &LinearEdgeRef,
    k: usize,
) -> Result<Piece, CurveError> {
    edge_piece_or(scene, linear, e, k, None)
}

/// [`edge_piece`], the curve taken as `known` when it is given (the same edge's curve, derived
/// before) instead of derived again.
pub(super) fn edge_piece_or(
    scene: &Scene,
    linear: &[LinearShadows],
    e: &LinearEdgeRef,
    k: usize,
    known: Option<&ParamCurve>,
) -> Result<Piece, CurveError> {
    match rational_segment(linear, e, k) {
        Some(s) => Ok(Piece::Segment(s)),
        None => match known {
            Some(c) => Ok(Piece::Curve(c.clone())),
            None => edge_curve(scene, linear, e, k).map(Piece::Curve),
        },
    }
}

/// The linear lights' shadow edges on each polygon (indexed by polygon), in light order and
/// within a light by kind (endpoints' edges, traced, planar, touch, contact) and index.
pub fn linear_edges_by_receiver(
    scene: &Scene,
    linear: &[LinearShadows],
) -> Vec<Vec<LinearEdgeRef>> {
    let mut by_receiver: Vec<Vec<LinearEdgeRef>> = vec![Vec::new(); scene.polygons.len()];
    for (light, l) in linear.iter().enumerate() {
        for (end, edges) in l.endpoint_edges.iter().enumerate() {
            for (index, e) in edges.iter().enumerate() {
                if !e.lies_on_receiver(scene) {
                    by_receiver[e.receiver].push(LinearEdgeRef::Endpoint { light, end, index });
                }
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
        for (index, e) in l.contact.iter().enumerate() {
            by_receiver[e.receiver].push(LinearEdgeRef::Contact { light, index });
        }
    }
    by_receiver
}
