//! The arrangement of the linear lights' shadow edges on one receiving polygon: its boundary
//! and every linear-light shadow edge on it — the endpoints' edges, the traced edges, the
//! edges cast at planar critical points and at touch points, the contact edges — with overlaps
//! merged and counted (the planar edges of one face critical point always overlap). The
//! endpoints' contact edges are left out: the contact edges contain them.
//!
//! When every one of those edges is a segment with rational endpoints (the receiver's traces
//! start and end at rational critical parameters — EV events, planar critical points, the
//! light's ends — and no apparent vertex casts a conic there) the arrangement is built in full
//! ([`LinearArrangement::Built`]: faces, point location, what each face sees). Otherwise —
//! conic arcs, or ends in `Q(√D)` at EEE events — it is built exactly in the edges' own
//! parameters and counted ([`LinearArrangement::Counted`], [`CurveArrangement`]): vertices,
//! edges, faces, multiplicities and degrees; its faces — boundary cycles, holes, point
//! location — are built on demand ([`LinearReceiver::curve_faces`], by the report).

use super::linear::{LinearShadows, TraceCurve};
use super::point::ShadowEdge;
use crate::arrangement::{
    Arrangement, CurveArrangement, CurveError, CurveFaces, FaceError, ParamCurve,
};
use crate::kernel::{dominant_axis, drop_axis, Point2};
use crate::num::{Poly, Ring, Surd, Q};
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
    /// `linear[light].contact[index]`.
    Contact {
        /// Index into `Shadows::linear`.
        light: usize,
        /// Index into its contact edges.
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
    /// Some edges are conic arcs or have endpoints with irrational coordinates: the exact
    /// arrangement of the same curves (the boundary, then the edges; zero-length edges as
    /// points), counted in the curves' parameters; its faces on demand
    /// ([`LinearReceiver::curve_faces`]).
    Counted {
        /// The counted arrangement.
        arrangement: Box<CurveArrangement>,
        /// The input of each of its curves ([`ReceiverCurves::inputs`]).
        curve_inputs: Vec<usize>,
        /// Edges on conic arcs.
        conics: usize,
        /// Straight edges with an endpoint in `Q(√D)`, `D` not a square.
        irrational: usize,
    },
    /// Not built: a traced edge's map is not a segment or conic arc of this plane (its
    /// reason), which the pipeline does not produce; kept as a value, not a panic.
    Omitted {
        /// Edges on conic arcs.
        conics: usize,
        /// Straight edges with an endpoint in `Q(√D)`, `D` not a square.
        irrational: usize,
        /// Which edge (index into [`LinearReceiver::edges`]) and why.
        failure: (usize, CurveError),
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
            _ => None,
        }
    }

    /// The curves of this receiver's arrangement as [`ParamCurve`]s — boundary, then edges, traced
    /// edges as their maps in the light's parameter — whether or not the arrangement is built
    /// from segments (an independent route to the same arrangement); `Err` names the first
    /// edge that is not a curve of the plane.
    pub fn curves(
        &self,
        scene: &Scene,
        linear: &[LinearShadows],
    ) -> Result<ReceiverCurves, (usize, CurveError)> {
        curves_of(scene, linear, self.polygon, self.axis, &self.edges)
    }

    /// The faces of a counted arrangement ([`CurveFaces`]: boundary cycles, holes, point
    /// location, a rational point per face), built on demand from [`LinearReceiver::curves`];
    /// `None` when the arrangement is not counted (built ones have faces already,
    /// [`LinearReceiver::arrangement`]). What a face sees: [`super::visible_parts`] at
    /// [`CurveFaces::sample_point`] lifted by [`LinearReceiver::lift`].
    pub fn curve_faces(
        &self,
        scene: &Scene,
        linear: &[LinearShadows],
    ) -> Option<Result<CurveFaces, FaceError>> {
        if !matches!(self.outcome, LinearArrangement::Counted { .. }) {
            return None;
        }
        let c = self.curves(scene, linear).ok()?;
        Some(CurveFaces::build(&c.curves, &c.points))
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

/// The linear lights' arrangement of every receiver that has linear-light shadow edges, in
/// polygon order (effects on demand: receivers without any are skipped).
pub fn linear_receivers(scene: &Scene, linear: &[LinearShadows]) -> Vec<LinearReceiver> {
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
                counted(scene, linear, polygon, axis, &edges, conics, irrational)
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

/// The curves of a receiver's arrangement ([`LinearReceiver::curves`]).
#[derive(Clone, Debug)]
pub struct ReceiverCurves {
    /// The boundary's segments, then the edges' curves.
    pub curves: Vec<ParamCurve>,
    /// For each curve, its input: `i < n_boundary` a boundary edge, else edge `i − n_boundary`.
    pub inputs: Vec<usize>,
    /// Rational edges of length zero (points, not curves).
    pub points: Vec<Point2<Q>>,
}

/// The curves of a receiver's arrangement: its boundary, then its edges' curves
/// ([`edge_curve`]); the first edge that is not a curve, with why.
fn curves_of(
    scene: &Scene,
    linear: &[LinearShadows],
    polygon: PolygonId,
    axis: usize,
    edges: &[LinearEdgeRef],
) -> Result<ReceiverCurves, (usize, CurveError)> {
    let boundary = boundary(scene, polygon, axis);
    let nb = boundary.len();
    let mut out = ReceiverCurves {
        curves: Vec::with_capacity(nb + edges.len()),
        inputs: Vec::with_capacity(nb + edges.len()),
        points: Vec::new(),
    };
    for (i, s) in boundary.iter().enumerate() {
        out.curves
            .push(ParamCurve::segment(&s[0], &s[1]).expect("a polygon's edges have length"));
        out.inputs.push(i);
    }
    for (i, e) in edges.iter().enumerate() {
        if let Some(s) = rational_segment(linear, e, axis) {
            if s[0] == s[1] {
                out.points.push(s[0].clone());
                continue;
            }
        }
        out.curves
            .push(edge_curve(scene, linear, e, axis).map_err(|err| (i, err))?);
        out.inputs.push(nb + i);
    }
    Ok(out)
}

/// The counted arrangement of a receiver's boundary and edges (some not rational segments).
fn counted(
    scene: &Scene,
    linear: &[LinearShadows],
    polygon: PolygonId,
    axis: usize,
    edges: &[LinearEdgeRef],
    conics: usize,
    irrational: usize,
) -> LinearArrangement {
    match curves_of(scene, linear, polygon, axis, edges) {
        Ok(c) => LinearArrangement::Counted {
            arrangement: Box::new(CurveArrangement::build(&c.curves, &c.points)),
            curve_inputs: c.inputs,
            conics,
            irrational,
        },
        Err(failure) => LinearArrangement::Omitted {
            conics,
            irrational,
            failure,
        },
    }
}
