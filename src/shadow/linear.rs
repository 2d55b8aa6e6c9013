//! Shadow edges under a linear light (paper §3): the shadow edges of its two endpoints (the
//! point-light edges of each end as seen from inside the light: `limit`), the edges traced by the vertices of the visibility map as the eye moves along
//! the light between consecutive critical points, and the edges cast at planar critical
//! points.
//!
//! With the light `L(t) = a + t (b − a)`, `t ∈ [0, 1]`, and the critical points
//! `0 < t1 < … < tk < 1` ([`critical_points_sweep`]), the labelled visibility map is the same for all
//! `t` strictly between two consecutive bounds of `0, t1, …, tk, 1`. In that map:
//!
//! * a **real vertex** `v` casts when an adjacent map face shows a polygon `P` that is not
//!   adjacent to `v` in the scene; as the eye moves, the ray `L(t) → v` draws on `P`'s plane
//!   the segment from its point at one bound to its point at the other (the plane through `v`
//!   and the light, cut by `P`'s plane);
//! * an **apparent vertex**, the crossing of the projections of two contour edges `e2`, `e3`,
//!   casts on the adjacent polygon `P` adjacent to neither edge; the line through `L(t)`
//!   meeting `e2` and `e3` draws on `P`'s plane an arc of the conic in which the swath of the
//!   light, `e2` and `e3` (the quadric of the lines meeting all three) cuts the plane —
//!   straight when the swath degenerates (the light meets or is parallel to an edge) or cuts
//!   the plane in a directrix.
//!
//! A vertex that keeps casting on the same polygon across a critical point draws one edge:
//! traces are merged over consecutive intervals, and end where the vertex stops casting there
//! (at a critical point) or at an end of the light. Endpoints are exact, in `Q` or in the field
//! `Q(√D)` of their critical point's parameter.
//!
//! At a **planar critical point** `t` — the light crosses a plane holding two or more scene
//! edges: a polygon's plane (the paper's face critical points, §3.3) or the plane of two
//! parallel or crossing edges of different polygons (a degenerate case the paper does not
//! mention, and boxes have many) — receiver points on either side of the plane see the parts
//! of the light delimited by those edges in opposite orders. These shadow edges are cast at the
//! instant `t`: the parts of the point-light shadow edges from `L(t)` whose rays also meet a
//! *partner* edge of that plane between the light and the receiver ([`PlanarEdge`]). They
//! overlap one another (several edges of one plane cast along one line).
//!
//! A partner reaching above the eye's height (the plane through `L(t)` parallel to the
//! receiver) casts to infinity: the planar edge then runs to the receiver's boundary.
//!
//! At a **touch point** — the light, lying in a polygon's plane, runs onto the polygon — the
//! light point is an end for the receiver points behind that surface: the parts of the
//! one-sided limit edges there that the other side's limits do not cover ([`TouchEdge`],
//! `super::touch`).
//!
//! A scene edge lying on a receiver (a solid's foot) is a shadow edge wherever some light
//! point sees it: the **contact edges** ([`ContactEdge`], `super::contact`), the union over the
//! light of the parts each light point sees.
//!
//! When the two edges of a planar critical point bound solids on opposite sides of their
//! common plane, the receiver is seen from `L(t)` only exactly along the plane, through a
//! closing gap, and the point-light edges there miss it: those planar edges are limits from
//! the open side (`super::closing`). A partner edge partly lying on another solid partners
//! only with its other parts (`super::seam`).
//!
//! The receivers' arrangements holding these edges, with their faces whatever the curves:
//! [`super::ReceiverArrangement`].

use super::closing::{closing_edges, gap_pairs};
use super::contact::{ContactEdge, ContactPieces};
use super::limit::{end_edges, end_edges_of, trace_limit};
use super::point::{shadow_edges_of, Only, ShadowEdge};
use super::seam::free_parts_among;
use super::touch::{crossed_polygons, touch_points, uncovered, TouchEdge};
use super::ShadowError;
use crate::kernel::{
    is_zero_vec, point_in_polygon_3d, section, swath, vec3, Conic, ConicKind, Containment, Line,
    Plane,
};
use crate::num::{cmp_surds, filter, ExactRing, Poly, RationalBackend, Ring, Sign, Surd, Q};
use crate::scene::{EdgeId, Light, PolygonId, Scene, VertexId};
use crate::visibility::{
    critical_points_sweep_maps, rational_between, CriticalKind, CriticalPoint, CriticalStats,
    VertexKind, VisibilityMap,
};
use std::cmp::Ordering;
use std::collections::BTreeMap;

/// What traces a shadow edge under a linear light: a vertex of the visibility map.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum TraceGenerator {
    /// A real vertex: the projection of this scene vertex.
    Vertex(VertexId),
    /// An apparent vertex: the crossing of the projections of these two scene edges (sorted).
    Edges([EdgeId; 2]),
}

/// Where a traced shadow edge ends along the light.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TraceEnd {
    /// An end of the light: `end` 0 for `a` (t = 0), 1 for `b` (t = 1), with the critical
    /// points that fall exactly there (usually none: then the map at the end is the map just
    /// inside).
    LightEnd {
        /// 0 or 1.
        end: u8,
        /// Events at the end itself.
        events: Vec<CriticalKind>,
    },
    /// A critical point: the events at that parameter (several when they coincide).
    Critical(Vec<CriticalKind>),
}

/// The curve a traced shadow edge lies on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TraceCurve {
    /// A straight segment between the endpoints.
    Segment,
    /// An arc of this conic (rational coefficients in the frame of the receiver's plane given
    /// with it, [`crate::kernel::plane_frame`]) from one endpoint to the other through
    /// [`TracedEdge::through`].
    Conic(Box<Conic<Q>>),
}

/// A shadow edge traced by a vertex of the visibility map while the eye moves along the light.
#[derive(Clone, Debug)]
pub struct TracedEdge {
    /// The light (index into the scene's lights).
    pub light: usize,
    /// The polygon it falls on.
    pub receiver: PolygonId,
    /// The map vertex that traces it.
    pub generator: TraceGenerator,
    /// The parameters of its two ends along the light, `interval[0] < interval[1]`.
    pub interval: [Surd<Q>; 2],
    /// What ends it at each end.
    pub ends: [TraceEnd; 2],
    /// Its exact endpoints on the receiver's plane (all coordinates of one endpoint in one
    /// field `Q(√D)`, the field of its parameter).
    pub endpoints: [[Surd<Q>; 3]; 2],
    /// A rational parameter strictly inside the interval, and the point traced there.
    pub through_t: Q,
    /// The point traced at [`TracedEdge::through_t`] (rational).
    pub through: [Q; 3],
    /// Its curve.
    pub curve: TraceCurve,
}

impl TracedEdge {
    /// The point traced on the receiver's plane when the eye is at `L(t)`, for a rational `t`
    /// (exact; `None` if `scene` does not hold this edge's light or the trace leaves the
    /// plane there). Points at `t` inside [`TracedEdge::interval`] lie on the edge's curve:
    /// that is how pictures follow conic arcs faithfully.
    ///
    /// ```
    /// use penumbra::scene::{Light, Scene};
    /// use penumbra::shadow::linear_light_shadows;
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::Q;
    /// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    /// let scene = Scene::builder()
    ///     .add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)])
    ///     .add_box(p(0, 0, 0), p(1, 1, 1))
    ///     .add_light(Light::Linear([p(3, 2, 5), p(4, 2, 5)]))
    ///     .build()
    ///     .unwrap();
    /// let s = linear_light_shadows(&scene, 0).unwrap();
    /// let e = &s.traced[0];
    /// assert_eq!(e.point_at(&scene, &e.through_t), Some(e.through.clone()));
    /// ```
    pub fn point_at(&self, scene: &Scene, t: &Q) -> Option<[Q; 3]> {
        let Some(Light::Linear([a, b])) = scene.lights.get(self.light) else {
            return None;
        };
        let eye = lerp_q(a.coords(), b.coords(), t);
        traced_point(scene, &self.generator, self.receiver, &eye, |q: &Q| {
            q.clone()
        })
    }

    /// The trace as homogeneous polynomials in the light's parameter: the point traced at
    /// `L(t)` is `X(t) / W(t)` (`X` three coordinates), for every `t` where `W(t) ≠ 0` —
    /// `X = l·(n·d) + d·(offset − n·l)`, `W = n·d` with `l = L(t)`, `d` the ray's direction and
    /// `n · x = offset` the receiver's plane: degree ≤ 2 for a vertex, ≤ 3 for two edges
    /// (common factors not removed). `None` if `scene` does not hold this edge's light.
    pub fn trace_polys(&self, scene: &Scene) -> Option<([Poly<Q>; 3], Poly<Q>)> {
        let Some(Light::Linear([a, b])) = scene.lights.get(self.light) else {
            return None;
        };
        let poly = &scene.polygons[self.receiver];
        let ts: Vec<Q> = (0..4).map(Q::from_i64_exact).collect();
        let mut xs: [Vec<Q>; 3] = Default::default();
        let mut ws = Vec::new();
        for t in &ts {
            let l = lerp_q(a.coords(), b.coords(), t);
            let d = trace_dir(scene, &self.generator, &l, |q: &Q| q.clone());
            let w = vec3::dot(&poly.normal, &d);
            let s = poly.offset.clone() - vec3::dot(&poly.normal, &l);
            for k in 0..3 {
                xs[k].push(l[k].clone() * w.clone() + d[k].clone() * s.clone());
            }
            ws.push(w);
        }
        let x = xs.map(|v| Poly::interpolate(&ts, &v));
        Some((x, Poly::interpolate(&ts, &ws)))
    }
}

/// A shadow edge cast at a planar critical point `t`: the light point `L(t)` lies in a plane
/// holding the casting edge and another scene edge, the *partner* (a face's plane — the
/// paper's face critical points — or the plane of two parallel or crossing edges of different
/// polygons). Points of the receiver just beside the edge see the parts of the light delimited
/// by the casting edge and by the partner in opposite orders. It is the part of the point-light
/// shadow edge from `L(t)` whose rays also meet the partner between the light and the receiver.
#[derive(Clone, Debug)]
pub struct PlanarEdge {
    /// The critical parameter (rational: a plane through scene edges meets the light at a
    /// rational point).
    pub t: Q,
    /// The partner edge.
    pub partner: EdgeId,
    /// The shadow edge from `L(t)`, its endpoints clipped to the partner's extent (its
    /// delimiters are those of the unclipped edge).
    pub edge: ShadowEdge,
}

/// Counts of what the linear-light computation did and skipped.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LinearStats {
    /// Intervals between consecutive critical points (each with one visibility map).
    pub intervals: usize,
    /// Traces kept (after merging across critical points).
    pub traced: usize,
    /// Traced edges on conic arcs.
    pub conics: usize,
    /// Shadow edges cast at planar critical points (closing gaps included).
    pub planar: usize,
    /// Of those, the edges of closing gaps: two edges whose solids lie on opposite sides of
    /// their plane (`super::closing`).
    pub closing: usize,
    /// Apparent vertices of three or more edges (degenerate crossings), not traced.
    pub degenerate_vertices: usize,
    /// Casting vertices whose ray meets the receiver on its boundary (the trace runs along the
    /// receiver's edge and separates nothing on it), not traced.
    pub on_receiver_boundary: usize,
    /// Casting vertices lying on the receiver, or apparent vertices with an edge lying on it
    /// (contact: the trace is a point, or runs along that edge, where the contact edges
    /// are), not traced.
    pub contacts: usize,
    /// Real map vertices on the light's line (the light along an edge ending at the vertex):
    /// every ray from the light through the vertex runs along that line, so the trace is a
    /// single point, not an edge; not traced.
    pub on_light_line: usize,
    /// Real map vertices on a straight contour against the receiver (T-vertices of touching
    /// solids: the two contour edges at the vertex lie on one line), whose trace separates
    /// nothing; not traced.
    pub straight_contours: usize,
    /// Touch points that are critical points: where the light runs onto a polygon lying in
    /// its plane (`super::touch`); both one-sided limits computed at each.
    pub touch_points: usize,
    /// Critical points where the light crosses a receiver's plane (face critical points), each
    /// an end of the light for that receiver: both one-sided limits computed at each.
    pub crossings: usize,
    /// Shadow edges cast at touch points and crossings ([`TouchEdge`]).
    pub touch: usize,
    /// Contact shadow edges ([`ContactEdge`]); none computed when no scene edge lies in the
    /// plane of another polygon.
    pub contact: usize,
    /// Visibility maps built after the critical-point search (at the intervals' rational
    /// parameters the sweep did not use, and at the planar critical points); the sweep's own
    /// are counted in [`CriticalStats::maps`].
    pub maps_built: usize,
    /// Intervals whose map is the sweep's, built at the same parameter and not again.
    pub maps_reused: usize,
    /// Rational critical points that needed no map for their planar edges: no plane through
    /// the eye there holds two edges one ray can meet along a segment (collinear edges with
    /// disjoint interiors are held by such a plane at every eye and cast nothing there).
    pub planar_without_map: usize,
}

/// Everything computed for one linear light.
#[derive(Debug)]
pub struct LinearShadows {
    /// The light (index into the scene's lights).
    pub light: usize,
    /// Its ends `a`, `b`.
    pub ends: [[Q; 3]; 2],
    /// Its critical points (by the sweep, [`crate::visibility::critical_points_sweep`]), sorted.
    pub critical: Vec<CriticalPoint>,
    /// What the critical-point search did.
    pub critical_stats: CriticalStats,
    /// The shadow edges of `a` and of `b`: the point-light shadow edges cast from the
    /// interval next to each end, in the limit as the eye reaches the end (in general position
    /// the end's own point-light edges; their `map_edge` indexes that interval's map).
    pub endpoint_edges: [Vec<ShadowEdge>; 2],
    /// The traced shadow edges, sorted by receiver, generator and interval.
    pub traced: Vec<TracedEdge>,
    /// Shadow edges cast at planar critical points (see [`PlanarEdge`]).
    pub planar: Vec<PlanarEdge>,
    /// Shadow edges cast where the light runs onto a polygon (see [`TouchEdge`]), by touch
    /// parameter, side, then the order of that side's limit edges.
    pub touch: Vec<TouchEdge>,
    /// Contact shadow edges: scene edges lying on a receiver, where some light point sees
    /// them (see [`ContactEdge`]), by receiver, edge and extent. They contain the endpoint
    /// edges that are contact edges ([`ContactEdge`]'s parts seen from the ends), which the
    /// receivers' arrangements therefore leave out.
    pub contact: Vec<ContactEdge>,
    /// Counts.
    pub stats: LinearStats,
}

impl LinearShadows {
    /// The receiving polygon of each of its shadow edges — the endpoint edges of `a`, of `b`,
    /// the traced edges, the planar edges, the touch edges, the contact edges, in that order (a
    /// polygon once per edge).
    pub fn receivers(&self) -> impl Iterator<Item = PolygonId> + '_ {
        self.endpoint_edges
            .iter()
            .flatten()
            .map(|e| e.receiver)
            .chain(self.traced.iter().map(|e| e.receiver))
            .chain(self.planar.iter().map(|e| e.edge.receiver))
            .chain(self.touch.iter().map(|e| e.edge.receiver))
            .chain(self.contact.iter().map(|e| e.receiver))
    }

    /// Its number of shadow edges (endpoint, traced, planar, touch and contact).
    pub fn edge_count(&self) -> usize {
        self.receivers().count()
    }
}

/// The point `a + t (b − a)`.
pub(super) fn lerp_q(a: &[Q; 3], b: &[Q; 3], t: &Q) -> [Q; 3] {
    [0, 1, 2].map(|k| a[k].clone() + t.clone() * (b[k].clone() - a[k].clone()))
}

fn lift(p: &[Q; 3]) -> [Surd<Q>; 3] {
    p.clone().map(Surd::rational)
}

/// The receiver's plane `normal · x = offset` met by the line `l + s·dir`.
fn on_plane<F: ExactRing>(
    scene: &Scene,
    p: PolygonId,
    l: &[F; 3],
    dir: &[F; 3],
    lift: impl Fn(&Q) -> F,
) -> Option<[F; 3]> {
    let poly = &scene.polygons[p];
    let n = poly.normal.clone().map(|c| lift(&c));
    let den = vec3::dot(&n, dir);
    let s = (lift(&poly.offset) - vec3::dot(&n, l)) * den.inv()?;
    Some([0, 1, 2].map(|k| l[k].clone() + s.clone() * dir[k].clone()))
}

/// The direction of the ray from the eye at `l` through what `g` is: the vertex, or the
/// line meeting both edges.
fn trace_dir<F: ExactRing>(
    scene: &Scene,
    g: &TraceGenerator,
    l: &[F; 3],
    lift: impl Fn(&Q) -> F + Copy,
) -> [F; 3] {
    let pt = |v: VertexId| scene.vertices[v].coords().clone().map(|c| lift(&c));
    match g {
        TraceGenerator::Vertex(v) => vec3::sub(&pt(*v), l),
        TraceGenerator::Edges([e2, e3]) => {
            // the line through l meeting both edges: the two planes through l and an edge meet
            let plane_normal = |e: EdgeId| {
                let ed = &scene.edges[e];
                let (p0, p1) = (pt(ed.a), pt(ed.b));
                vec3::cross(&vec3::sub(&p0, l), &vec3::sub(&p1, &p0))
            };
            vec3::cross(&plane_normal(*e2), &plane_normal(*e3))
        }
    }
}

/// The point traced by `g` on polygon `p`'s plane when the eye is at `l`.
fn traced_point<F: ExactRing>(
    scene: &Scene,
    g: &TraceGenerator,
    p: PolygonId,
    l: &[F; 3],
    lift: impl Fn(&Q) -> F + Copy,
) -> Option<[F; 3]> {
    let dir = trace_dir(scene, g, l, lift);
    if dir.iter().all(|c| c.is_zero()) {
        return None;
    }
    on_plane(scene, p, l, &dir, lift)
}

/// The point traced by `g` on polygon `p`'s plane at the light's parameter `t` (the light
/// `a b`), approached from inside a span of parameters (`forward`: from larger ones): the
/// trace at `L(t)` itself or, where that degenerates (the eye on a generating edge's line, at
/// a rational `t`), the limit from inside the span. `None` if neither is a point.
pub(super) fn trace_at(
    scene: &Scene,
    g: &TraceGenerator,
    p: PolygonId,
    a: &[Q; 3],
    b: &[Q; 3],
    t: &Surd<Q>,
    forward: bool,
) -> Option<[Surd<Q>; 3]> {
    let (a_s, b_s) = (lift(a), lift(b));
    let l = [0, 1, 2].map(|k| a_s[k].clone() + t.clone() * (b_s[k].clone() - a_s[k].clone()));
    traced_point(scene, g, p, &l, |q: &Q| Surd::rational(q.clone())).or_else(|| {
        let t = t.as_rational()?;
        let w = vec3::sub(b, a);
        let w = if forward { w } else { w.map(|c| -c) };
        trace_limit(scene, g, p, &lerp_q(a, b, t), &w).map(|x| lift(&x))
    })
}

/// Whether scene edge `e` is a contour seen from the view's eye: exactly one of its two
/// polygons faces the eye.
fn is_contour(scene: &Scene, map: &VisibilityMap, e: EdgeId) -> bool {
    let [p, q] = scene.edges[e].polygons;
    map.is_front(p) != map.is_front(q)
}

/// The casting vertices of one map and their receivers.
fn casters(
    scene: &Scene,
    light_line: &Line<Q>,
    map: &VisibilityMap,
    eye: &[Q; 3],
    st: &mut LinearStats,
) -> Vec<(TraceGenerator, PolygonId)> {
    let mut out = Vec::new();
    for mv in &map.vertices {
        let mut labels: Vec<PolygonId> = mv
            .edges
            .iter()
            .flat_map(|&e| map.edges[e].left.iter().chain(&map.edges[e].right).copied())
            .collect();
        labels.sort_unstable();
        labels.dedup();
        let (g, excluded): (TraceGenerator, Vec<PolygonId>) = match &mv.kind {
            VertexKind::Real(v) => {
                if light_line.contains(&scene.vertices[*v]) {
                    st.on_light_line += 1;
                    continue;
                }
                let adjacent: Vec<PolygonId> = (0..scene.polygons.len())
                    .filter(|&p| scene.polygons[p].vertices.contains(v))
                    .collect();
                (TraceGenerator::Vertex(*v), adjacent)
            }
            VertexKind::Apparent(es) => {
                if es.len() != 2 {
                    st.degenerate_vertices += 1;
                    continue;
                }
                if !es.iter().all(|&e| is_contour(scene, map, e)) {
                    continue;
                }
                let adjacent = es.iter().flat_map(|&e| scene.edges[e].polygons).collect();
                (TraceGenerator::Edges([es[0], es[1]]), adjacent)
            }
        };
        for &p in labels
            .iter()
            .filter(|p| !excluded.contains(p) && map.is_front(**p))
        {
            // contact: a generating vertex, or a generating edge, lies on the receiver (the
            // trace is a point, or runs along that edge: the contact edges, `super::contact`)
            let contact = match &g {
                TraceGenerator::Vertex(v) => scene.polygons[p]
                    .signed_offset(scene.vertices[*v].coords())
                    .is_zero(),
                TraceGenerator::Edges(es) => es.iter().any(|&e| scene.edge_in_plane(e, p)),
            };
            if contact {
                st.contacts += 1;
                continue;
            }
            if let TraceGenerator::Vertex(v) = &g {
                if straight_contour(scene, map, mv, p, *v) {
                    st.straight_contours += 1;
                    continue;
                }
            }
            let Some(x) = traced_point(scene, &g, p, eye, |q: &Q| q.clone()) else {
                continue;
            };
            let pts: Vec<_> = scene.polygon_points(p).collect();
            match point_in_polygon_3d(&x, &pts, &scene.polygons[p].normal) {
                Containment::Inside => out.push((g.clone(), p)),
                Containment::Boundary => st.on_receiver_boundary += 1,
                Containment::Outside => {}
            }
        }
    }
    out.sort();
    out.dedup();
    out
}

/// Whether the map vertex `mv` (the real vertex `v`) is a point of a straight contour against
/// the receiver `p`: exactly two map edges at `mv` have `p` on one side, and all their scene
/// edges lie on one line through `v`. Touching solids make such T-vertices (two boxes side by
/// side: the top back edges of both meet at a vertex of each, in one line). The visible part of
/// the light is then delimited by that line on both sides of the vertex's trace, which
/// separates nothing and is not traced.
fn straight_contour(
    scene: &Scene,
    map: &VisibilityMap,
    mv: &crate::visibility::MapVertex,
    p: PolygonId,
    v: VertexId,
) -> bool {
    let bounding: Vec<_> = mv
        .edges
        .iter()
        .map(|&e| &map.edges[e])
        .filter(|me| me.left.contains(&p) != me.right.contains(&p))
        .collect();
    if bounding.len() != 2 {
        return false;
    }
    let pv = scene.vertices[v].coords();
    let mut dir: Option<[Q; 3]> = None;
    for &e in bounding.iter().flat_map(|me| &me.curves) {
        let ed = &scene.edges[e];
        let a = scene.vertices[ed.a].coords();
        let d = vec3::sub(scene.vertices[ed.b].coords(), a);
        let zero = |w: [Q; 3]| is_zero_vec(&w) == Some(true);
        if !zero(vec3::cross(&d, &vec3::sub(pv, a))) {
            return false;
        }
        match &dir {
            Some(d0) if !zero(vec3::cross(d0, &d)) => return false,
            Some(_) => {}
            None => dir = Some(d),
        }
    }
    true
}

/// Exact shadow edges of the linear light `light` of `scene`: its endpoints' point-light
/// shadow edges and the edges traced between critical points (see the module docs).
///
/// # Example
/// ```
/// use penumbra::scene::{Light, Scene};
/// use penumbra::shadow::{linear_light_shadows, TraceCurve};
/// use penumbra::kernel::Point3;
/// use penumbra::num::Q;
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// // A unit box on a floor under a short light: no critical point (the paper's Fig. 10).
/// let scene = Scene::builder()
///     .add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)])
///     .add_box(p(0, 0, 0), p(1, 1, 1))
///     .add_light(Light::Linear([p(3, 2, 5), p(4, 2, 5)]))
///     .build()
///     .unwrap();
/// let s = linear_light_shadows(&scene, 0).unwrap();
/// assert_eq!(s.stats.intervals, 1);
/// // every traced edge is a segment drawn by a box vertex on the floor
/// assert!(!s.traced.is_empty());
/// assert!(s.traced.iter().all(|e| e.curve == TraceCurve::Segment));
/// ```
pub fn linear_light_shadows(scene: &Scene, light: usize) -> Result<LinearShadows, ShadowError> {
    let Some(Light::Linear([pa, pb])) = scene.lights.get(light) else {
        return Err(ShadowError::Inconsistent(format!(
            "light {light} is not a linear light of the scene"
        )));
    };
    let (a, b) = (pa.coords().clone(), pb.coords().clone());
    let (critical, critical_stats, mut sweep_maps) = critical_points_sweep_maps(scene, pa, pb);
    let zero = Surd::rational(Q::zero());
    let one = Surd::rational(Q::one());
    // Bounds 0 < t1 < ... < tk < 1 with the events at each.
    let at_end = |t: &Surd<Q>| {
        critical
            .iter()
            .filter(|c| cmp_surds(&c.t, t) == Ordering::Equal)
            .map(|c| c.kind.clone())
            .collect::<Vec<_>>()
    };
    let mut bounds: Vec<(Surd<Q>, TraceEnd)> = vec![(
        zero.clone(),
        TraceEnd::LightEnd {
            end: 0,
            events: at_end(&zero),
        },
    )];
    for c in &critical {
        if cmp_surds(&c.t, &zero) != Ordering::Greater || cmp_surds(&c.t, &one) != Ordering::Less {
            continue;
        }
        match bounds.last_mut() {
            Some((t, TraceEnd::Critical(ks))) if cmp_surds(t, &c.t) == Ordering::Equal => {
                ks.push(c.kind.clone())
            }
            _ => bounds.push((c.t.clone(), TraceEnd::Critical(vec![c.kind.clone()]))),
        }
    }
    let events = at_end(&one);
    bounds.push((one, TraceEnd::LightEnd { end: 1, events }));

    let light_line = Line::through(pa, pb)
        .ok_or_else(|| ShadowError::Inconsistent(format!("light {light} has zero length")))?;
    let mut stats = LinearStats {
        intervals: bounds.len() - 1,
        ..LinearStats::default()
    };
    // (generator, receiver) -> (first interval, interior parameter of it)
    let mut open: BTreeMap<(TraceGenerator, PolygonId), (usize, Q)> = BTreeMap::new();
    let mut spans: Vec<(TraceGenerator, PolygonId, usize, usize, Q)> = Vec::new();
    // the ends' shadow edges, from the maps of the intervals next to them (`limit`)
    let mut endpoint_edges = [Vec::new(), Vec::new()];
    // touch points (`touch`): the limits from the intervals before and after each
    let touches = touch_points(scene, &a, &b);
    let touch_at = |t: &Surd<Q>| {
        t.as_rational()
            .filter(|q| touches.binary_search(q).is_ok())
            .cloned()
    };
    // planar critical points (rational interior bounds): the edges by plane through L(t), and
    // the pairs of edges whose solids lie on opposite sides of one (`closing`)
    let mut planes_at: BTreeMap<usize, EyePlanes> = BTreeMap::new();
    let mut gaps: BTreeMap<usize, Vec<(EdgeId, EdgeId)>> = BTreeMap::new();
    // crossings (`touch`): the receivers whose plane the light crosses there
    let mut crossed: BTreeMap<usize, Vec<PolygonId>> = BTreeMap::new();
    for (j, (t, _)) in bounds.iter().enumerate().take(bounds.len() - 1).skip(1) {
        let Some(t) = t.as_rational() else { continue }; // EEE events: three skew edges
        let across = crossed_polygons(scene, &a, &b, t);
        if !across.is_empty() && touch_at(&bounds[j].0).is_none() {
            crossed.insert(j, across);
        }
        let eye = lerp_q(&a, &b, t);
        let planes = EyePlanes::new(scene, &eye);
        let pairs = gap_pairs(scene, &eye, &planes);
        if !pairs.is_empty() {
            gaps.insert(j, pairs);
        }
        planes_at.insert(j, planes);
    }
    // one-sided limit edges at touch points (all of them) and closing gaps (of the pairs'
    // edges): before and after each
    let one_sided = |j: usize| {
        touch_at(&bounds[j].0).is_some() || gaps.contains_key(&j) || crossed.contains_key(&j)
    };
    let in_pair: BTreeMap<usize, Vec<bool>> = gaps
        .iter()
        .map(|(&j, pairs)| {
            let all = touch_at(&bounds[j].0).is_some() || crossed.contains_key(&j);
            let mut v = vec![all; scene.edges.len()];
            for &(e, f) in pairs {
                v[e] = true;
                v[f] = true;
            }
            (j, v)
        })
        .collect();
    let in_pair = &in_pair;
    let keep_at = |j: usize| move |e: EdgeId| in_pair.get(&j).is_none_or(|v| v[e]);
    // at a crossing that is nothing else, only the crossed receivers' limits are used
    let crossed_only: BTreeMap<usize, &[PolygonId]> = crossed
        .iter()
        .filter(|(j, _)| !gaps.contains_key(j) && touch_at(&bounds[**j].0).is_none())
        .map(|(&j, across)| (j, across.as_slice()))
        .collect();
    let crossed_only = &crossed_only;
    let only_at = |j: usize| Only {
        edges: keep_at(j),
        on: move |p: PolygonId| {
            crossed_only
                .get(&j)
                .is_none_or(|across| across.binary_search(&p).is_ok())
        },
    };
    let mut limits: BTreeMap<usize, [Vec<ShadowEdge>; 2]> = BTreeMap::new();
    // the polygons whose plane holds each edge (contact candidates, seams)
    let holding = scene.planes_holding_edges();
    let mut contact = ContactPieces::new(scene, &holding);
    for i in 0..bounds.len() - 1 {
        let m = rational_between(&bounds[i].0, &bounds[i + 1].0);
        let eye = lerp_q(&a, &b, &m);
        // the sweep's map at the same parameter when it built one (the same map)
        let map = match sweep_maps.iter().position(|(q, _)| *q == m) {
            Some(k) => {
                stats.maps_reused += 1;
                sweep_maps.swap_remove(k).1
            }
            None => {
                stats.maps_built += 1;
                VisibilityMap::build(scene, &eye)?
            }
        };
        if let Some(c) = contact.as_mut() {
            c.add_interval(
                scene,
                light,
                (&a, &b),
                &eye,
                &map,
                [&bounds[i].0, &bounds[i + 1].0],
            )?;
        }
        if i == 0 {
            endpoint_edges[0] = end_edges(scene, light, &a, &b, &m, &map)?;
        }
        if i == bounds.len() - 2 {
            endpoint_edges[1] = end_edges(scene, light, &b, &a, &(Q::one() - m.clone()), &map)?;
        }
        if i + 1 < bounds.len() - 1 && one_sided(i + 1) {
            // the part before t0: the eye moves to L(t0) from a
            let t0 = bounds[i + 1].0.as_rational().expect("rational").clone();
            let u = Q::one() - m.clone() / t0.clone();
            let end = lerp_q(&a, &b, &t0);
            limits.entry(i + 1).or_default()[0] =
                end_edges_of(scene, light, &end, &a, &u, &map, only_at(i + 1))?;
        }
        if i > 0 && one_sided(i) {
            // the part after t0: the eye moves to L(t0) from b
            let t0 = bounds[i].0.as_rational().expect("rational").clone();
            let u = (m.clone() - t0.clone()) / (Q::one() - t0.clone());
            let end = lerp_q(&a, &b, &t0);
            limits.entry(i).or_default()[1] =
                end_edges_of(scene, light, &end, &b, &u, &map, only_at(i))?;
        }
        let now = casters(scene, &light_line, &map, &eye, &mut stats);
        let keys: Vec<_> = open.keys().cloned().collect();
        for k in keys {
            if now.binary_search(&k).is_err() {
                let (s, mq) = open.remove(&k).expect("open key");
                spans.push((k.0, k.1, s, i, mq));
            }
        }
        for k in now {
            open.entry(k).or_insert((i, m.clone()));
        }
    }
    let last = bounds.len() - 1;
    for (k, (s, mq)) in open {
        spans.push((k.0, k.1, s, last, mq));
    }

    let mut traced = Vec::with_capacity(spans.len());
    for (g, p, s, e, mq) in spans {
        let at = |t: &Surd<Q>, forward: bool| {
            trace_at(scene, &g, p, &a, &b, t, forward).ok_or_else(|| {
                ShadowError::Inconsistent(format!(
                    "light {light}: the trace of {g:?} misses polygon {p}'s plane"
                ))
            })
        };
        let endpoints = [at(&bounds[s].0, true)?, at(&bounds[e].0, false)?];
        let eye = lerp_q(&a, &b, &mq);
        let through = traced_point(scene, &g, p, &eye, |q: &Q| q.clone()).ok_or_else(|| {
            ShadowError::Inconsistent(format!("light {light}: trace of {g:?} on {p}"))
        })?;
        let curve = match &g {
            TraceGenerator::Vertex(_) => TraceCurve::Segment,
            TraceGenerator::Edges([e2, e3]) => {
                let line = |e: EdgeId| {
                    let ed = &scene.edges[e];
                    Line::through(&scene.vertices[ed.a], &scene.vertices[ed.b])
                        .expect("edges have length")
                };
                let poly = &scene.polygons[p];
                let plane = Plane {
                    n: poly.normal.clone(),
                    n0: -poly.offset.clone(),
                };
                let conic = swath(&light_line, &line(*e2), &line(*e3))
                    .ok()
                    .and_then(|q| section(&q, &plane));
                let straight = collinear(&endpoints[0], &endpoints[1], &lift(&through));
                match conic {
                    Some(c) if !(straight && is_line_kind(c.kind)) => {
                        TraceCurve::Conic(Box::new(c))
                    }
                    _ if straight => TraceCurve::Segment,
                    _ => {
                        return Err(ShadowError::Inconsistent(format!(
                            "light {light}: degenerate swath of {g:?} but a curved trace on {p}"
                        )))
                    }
                }
            }
        };
        if matches!(curve, TraceCurve::Conic(_)) {
            stats.conics += 1;
        }
        traced.push(TracedEdge {
            light,
            receiver: p,
            generator: g,
            interval: [bounds[s].0.clone(), bounds[e].0.clone()],
            ends: [bounds[s].1.clone(), bounds[e].1.clone()],
            endpoints,
            through_t: mq,
            through,
            curve,
        });
    }
    traced.sort_by(|x, y| {
        (x.receiver, &x.generator)
            .cmp(&(y.receiver, &y.generator))
            .then_with(|| cmp_surds(&x.interval[0], &y.interval[0]))
    });
    stats.traced = traced.len();

    let mut planar = Vec::new();
    // the parts of edges lying on another solid (seams of touching solids) are never
    // partners; decided once per scene edge, not per shadow edge
    let free: Vec<Vec<[Q; 2]>> = (0..scene.edges.len())
        .map(|e| free_parts_among(scene, e, &holding[e]))
        .collect();
    // the maps at the planar critical points, in parallel (the same on any number of threads)
    // (only where a ray may meet two edges of one plane through the eye: `may_cast_planar`)
    let at: Vec<(usize, &EyePlanes)> = planes_at
        .iter()
        .filter(|(_, p)| p.may_cast_planar(scene))
        .map(|(&j, p)| (j, p))
        .collect();
    stats.planar_without_map = planes_at.len() - at.len();
    let cast = filter::par_map(&at, |&(j, planes)| {
        let t = bounds[j].0.as_rational().expect("rational");
        planar_at(scene, light, &lerp_q(&a, &b, t), t, &free, planes)
    });
    for (&(j, _), pieces) in at.iter().zip(cast) {
        let t = bounds[j].0.as_rational().expect("rational");
        stats.maps_built += 1;
        planar.extend(pieces?);
        if let (Some(pairs), Some(lim)) = (gaps.get(&j), limits.get(&j)) {
            let closing = closing_edges(t, pairs, lim);
            stats.closing += closing.len();
            planar.extend(closing);
        }
    }
    stats.planar = planar.len();

    let mut touch = Vec::new();
    for (&j, [before, after]) in &limits {
        if let Some(t) = touch_at(&bounds[j].0) {
            touch.extend(uncovered(&t, 0, before, after));
            touch.extend(uncovered(&t, 1, after, before));
            stats.touch_points += 1;
        } else if let Some(across) = crossed.get(&j) {
            // an end for the crossed receivers only: their limits from the two sides
            let t = bounds[j].0.as_rational().expect("rational").clone();
            let on = |v: &[ShadowEdge]| -> Vec<ShadowEdge> {
                v.iter()
                    .filter(|e| across.binary_search(&e.receiver).is_ok())
                    .cloned()
                    .collect()
            };
            let (before, after) = (on(before), on(after));
            touch.extend(uncovered(&t, 0, &before, &after));
            touch.extend(uncovered(&t, 1, &after, &before));
            stats.crossings += 1;
        }
    }
    stats.touch = touch.len();
    let contact = contact.map_or_else(Vec::new, |c| c.finish(scene, light));
    stats.contact = contact.len();

    Ok(LinearShadows {
        light,
        ends: [a, b],
        critical,
        critical_stats,
        endpoint_edges,
        traced,
        planar,
        touch,
        contact,
        stats,
    })
}

/// The planar edges at the light's point `eye` = `L(t)`: the parts of the point-light shadow
/// edges from there whose rays also meet a partner edge (`planar_pieces`), from a map built
/// there.
fn planar_at(
    scene: &Scene,
    light: usize,
    eye: &[Q; 3],
    t: &Q,
    free: &[Vec<[Q; 2]>],
    planes: &EyePlanes,
) -> Result<Vec<PlanarEdge>, ShadowError> {
    let map = VisibilityMap::build(scene, eye)?;
    let mut out = Vec::new();
    // only the map edges some of whose scene edges have a partner yield pieces
    let only = Only {
        edges: |e| planes.has_partner(e),
        on: |_| true,
    };
    for se in shadow_edges_of(scene, light, eye, &map, only)? {
        out.extend(planar_pieces(scene, eye, t, &se, free, planes));
    }
    Ok(out)
}

/// The scene edges grouped by their plane through an eye: the edges a casting edge may have
/// as partners (those coplanar with it and the eye) without scanning every edge.
pub(super) struct EyePlanes {
    /// Each edge's plane through the eye, its normal scaled to a first nonzero component of
    /// 1 (`None`: the eye is on the edge's line).
    key: Vec<Option<[Q; 3]>>,
    /// Edges by plane, in index order.
    by_plane: BTreeMap<[Q; 3], Vec<EdgeId>>,
    /// Edges whose line passes through the eye (in many planes through it).
    through_eye: Vec<EdgeId>,
}

impl EyePlanes {
    pub(super) fn new(scene: &Scene, eye: &[Q; 3]) -> EyePlanes {
        let mut by_plane: BTreeMap<[Q; 3], Vec<EdgeId>> = BTreeMap::new();
        let mut through_eye = Vec::new();
        let key: Vec<Option<[Q; 3]>> = scene
            .edges
            .iter()
            .enumerate()
            .map(|(e, ed)| {
                let (p, q) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
                let n = vec3::cross(&vec3::sub(p, eye), &vec3::sub(q, eye));
                let Some(k) = n.iter().position(|c| !c.is_zero()) else {
                    through_eye.push(e);
                    return None;
                };
                let inv = n[k].inv().expect("nonzero");
                let n = n.map(|c| c * inv.clone());
                by_plane.entry(n.clone()).or_default().push(e);
                Some(n)
            })
            .collect();
        EyePlanes {
            key,
            by_plane,
            through_eye,
        }
    }

    /// The planes through the eye holding two or more edges (normal, edges in index order);
    /// edges through the eye are in none.
    pub(super) fn groups(&self) -> impl Iterator<Item = (&[Q; 3], &Vec<EdgeId>)> {
        self.by_plane.iter().filter(|(_, es)| es.len() > 1)
    }

    /// Whether some ray from the eye may meet two edges along a set of positive length — the
    /// only way [`planar_pieces`] finds a piece: an edge through the eye, or a plane through
    /// the eye holding two edges that are not collinear or that share a segment. Two collinear
    /// edges with disjoint interiors are met by one ray at most (through a shared end: a
    /// single point), since a ray meeting their line twice lies on it and the eye is off it.
    /// Collinear edges are common (a grid of translated boxes), and every eye sees their plane
    /// hold them, so without this test every rational critical point would need a map.
    pub(super) fn may_cast_planar(&self, scene: &Scene) -> bool {
        if !self.through_eye.is_empty() {
            return true;
        }
        let pt = |v: VertexId| scene.vertices[v].coords();
        self.groups().any(|(_, es)| {
            es.iter().enumerate().any(|(i, &e)| {
                let (p, q) = (pt(scene.edges[e].a), pt(scene.edges[e].b));
                let d = vec3::sub(q, p);
                let on_line = |x: &[Q; 3]| vec3::cross(&d, &vec3::sub(x, p)).iter().all(Q::is_zero);
                // the parameter of a point of the line along p -> q
                let at = |x: &[Q; 3]| vec3::dot(&vec3::sub(x, p), &d) / vec3::dot(&d, &d);
                es[i + 1..].iter().any(|&f| {
                    let (u, w) = (pt(scene.edges[f].a), pt(scene.edges[f].b));
                    if !(on_line(u) && on_line(w)) {
                        return true;
                    }
                    let (su, sw) = (at(u), at(w));
                    let (lo, hi) = if su <= sw { (su, sw) } else { (sw, su) };
                    // [lo, hi] and [0, 1] share a segment
                    lo < Q::one() && hi > Q::zero()
                })
            })
        })
    }

    /// Whether [`EyePlanes::coplanar_with`] of `e` is not empty: some other edge may lie in the
    /// plane of `e` and the eye.
    fn has_partner(&self, e: EdgeId) -> bool {
        match &self.key[e] {
            None => self.key.len() > 1,
            Some(k) => self.by_plane[k].len() > 1 || !self.through_eye.is_empty(),
        }
    }

    /// The edges other than `e` that may lie in the plane of `e` and the eye, in index order
    /// (a superset: the caller checks their endpoints exactly).
    fn coplanar_with(&self, e: EdgeId) -> Vec<EdgeId> {
        let Some(k) = &self.key[e] else {
            // the eye on e's line: every plane through the eye and e holds it (as before)
            return (0..self.key.len()).filter(|&x| x != e).collect();
        };
        let mut out: Vec<EdgeId> = self.by_plane[k]
            .iter()
            .chain(&self.through_eye)
            .copied()
            .filter(|&x| x != e)
            .collect();
        out.sort_unstable();
        out
    }
}

/// The parts of the point-light shadow edge `se` from `eye` whose rays also meet a partner
/// edge: an edge other than the casting ones, in the plane of the eye and a casting edge,
/// strictly between the eye and the receiver's plane, and no seam (of each partner only its
/// parts `free[e]` lying on no other solid, `super::seam`).
fn planar_pieces(
    scene: &Scene,
    eye: &[Q; 3],
    t: &Q,
    se: &ShadowEdge,
    free: &[Vec<[Q; 2]>],
    planes: &EyePlanes,
) -> Vec<PlanarEdge> {
    let mut out = Vec::new();
    let poly = &scene.polygons[se.receiver];
    let pt = |v: VertexId| scene.vertices[v].coords();
    let (x0, x1) = (se.endpoints[0].coords(), se.endpoints[1].coords());
    let dx = vec3::sub(x1, x0);
    let len2 = vec3::dot(&dx, &dx);
    if len2.is_zero() {
        return out;
    }
    // where the ray from the eye through v meets the receiver's plane, as a parameter along
    // x0 -> x1 (v strictly below the eye's horizon: the plane through the eye parallel to the
    // receiver's)
    let along = |v: &[Q; 3]| -> Option<Q> {
        let d = vec3::sub(v, eye);
        let den = vec3::dot(&poly.normal, &d);
        let s = (poly.offset.clone() - vec3::dot(&poly.normal, eye)) * den.inv()?;
        let x = [0, 1, 2].map(|k| eye[k].clone() + s.clone() * d[k].clone());
        Some(vec3::dot(&vec3::sub(&x, x0), &dx) / len2.clone())
    };
    // λ(v): 0 on the receiver's plane, 1 on the eye's horizon; the rays that meet the partner
    // between the eye and the receiver are those through its part with 0 <= λ < 1 (a partner
    // standing on the receiver, such as the vertical edge of a box face on the floor, bounds
    // the planar edge at its foot; one reaching above the eye's height casts to infinity)
    let f_eye = vec3::dot(&poly.normal, eye) - poly.offset.clone();
    let Some(inv_f_eye) = f_eye.inv() else {
        return out; // the eye on the receiver's plane casts no edge on it
    };
    let lam = |v: &[Q; 3]| (vec3::dot(&poly.normal, v) - poly.offset.clone()) * inv_f_eye.clone();
    // The partner's shadow on the line of `se` as parameters along x0 -> x1: `None` for an end
    // at infinity (its side given by the other end and an inner point: the central projection
    // is monotone on the part below the horizon).
    let partner_shadow = |pa: &[Q; 3], pb: &[Q; 3]| -> Option<(Q, Q)> {
        let (la, lb) = (lam(pa), lam(pb));
        let at_r =
            |r: &Q| [0, 1, 2].map(|k| pa[k].clone() + r.clone() * (pb[k].clone() - pa[k].clone()));
        // r in [0, 1] with 0 <= la + r (lb - la) < 1
        let (mut r0, mut r1) = (Q::zero(), Q::one());
        let mut open_end: Option<bool> = None; // which end (false: r0, true: r1) is at λ = 1
        let dl = lb.clone() - la.clone();
        if dl.is_zero() {
            if la < Q::zero() || la >= Q::one() {
                return None;
            }
        } else {
            let r_at = |l: Q| (l - la.clone()) / dl.clone();
            let (rz, rh) = (r_at(Q::zero()), r_at(Q::one()));
            if dl > Q::zero() {
                // λ grows with r: r >= rz, r < rh
                if rz > r0 {
                    r0 = rz;
                }
                if rh <= r1 {
                    r1 = rh;
                    open_end = Some(true);
                }
            } else {
                if rz < r1 {
                    r1 = rz;
                }
                if rh >= r0 {
                    r0 = rh;
                    open_end = Some(false);
                }
            }
            if r0 >= r1 {
                return None;
            }
        }
        let mid = (r0.clone() + r1.clone()) / Q::from_i64(2);
        let u_mid = along(&at_r(&mid))?;
        let big = |toward: &Q, from: &Q| {
            // an end at infinity: as far as needed beyond the receiver's parameter range
            if toward > from {
                Q::from_i64(2)
            } else {
                Q::from_i64(-1)
            }
        };
        let (ua, ub) = match open_end {
            None => (along(&at_r(&r0))?, along(&at_r(&r1))?),
            Some(true) => {
                let ua = along(&at_r(&r0))?;
                let ub = big(&u_mid, &ua);
                (ua, ub)
            }
            Some(false) => {
                let ub = along(&at_r(&r1))?;
                let ua = big(&u_mid, &ub);
                (ua, ub)
            }
        };
        Some((ua, ub))
    };
    for &ei in &se.casting {
        let (p, q) = (pt(scene.edges[ei].a), pt(scene.edges[ei].b));
        let n = vec3::cross(&vec3::sub(p, eye), &vec3::sub(q, eye));
        for ej in planes.coplanar_with(ei) {
            let ed = &scene.edges[ej];
            if se.casting.contains(&ej) {
                continue;
            }
            let on = |v: VertexId| vec3::dot(&n, &vec3::sub(pt(v), eye)).is_zero();
            if !(on(ed.a) && on(ed.b)) {
                continue;
            }
            let (pa, pb) = (pt(ed.a), pt(ed.b));
            for [r0, r1] in &free[ej] {
                let part = |r: &Q| {
                    [0, 1, 2].map(|k| pa[k].clone() + r.clone() * (pb[k].clone() - pa[k].clone()))
                };
                let Some(edge) =
                    partner_shadow(&part(r0), &part(r1)).and_then(|(sa, sb)| se.cut(sa, sb))
                else {
                    continue;
                };
                out.push(PlanarEdge {
                    t: t.clone(),
                    partner: ej,
                    edge,
                });
            }
        }
    }
    out
}

fn is_line_kind(k: ConicKind) -> bool {
    matches!(
        k,
        ConicKind::CrossingLines | ConicKind::ParallelLines | ConicKind::OneLine
    )
}

/// Whether three points are collinear (exactly).
fn collinear(p: &[Surd<Q>; 3], q: &[Surd<Q>; 3], r: &[Surd<Q>; 3]) -> bool {
    vec3::cross(&vec3::sub(q, p), &vec3::sub(r, p))
        .iter()
        .all(|c| c.exact_sign() == Sign::Zero)
}

/// Whether a point with surd coordinates lies on a conic of the receiver's plane: its frame
/// coordinates `(u, v)` with `x = origin + u·e1 + v·e2` satisfy the conic's equation exactly.
/// `None` if the point is not on the frame's plane.
pub fn on_conic(c: &Conic<Q>, x: &[Surd<Q>; 3]) -> Option<bool> {
    let o = lift(&c.origin);
    let (e1, e2) = (lift(&c.e1), lift(&c.e2));
    let d = vec3::sub(x, &o);
    // solve d = u e1 + v e2 by Cramer on the normal n = e1 × e2
    let n = vec3::cross(&e1, &e2);
    let nn = vec3::dot(&n, &n).inv()?;
    let u = vec3::dot(&vec3::cross(&d, &e2), &n) * nn.clone();
    let v = vec3::dot(&vec3::cross(&e1, &d), &n) * nn;
    let back: [Surd<Q>; 3] =
        [0, 1, 2].map(|k| o[k].clone() + u.clone() * e1[k].clone() + v.clone() * e2[k].clone());
    if (0..3).any(|k| !(back[k].clone() - x[k].clone()).is_zero()) {
        return None;
    }
    let k = c.coefficients.clone().map(Surd::rational);
    let val = k[0].clone() * u.clone() * u.clone()
        + k[1].clone() * u.clone() * v.clone()
        + k[2].clone() * v.clone() * v.clone()
        + k[3].clone() * u
        + k[4].clone() * v
        + k[5].clone();
    Some(val.is_zero())
}

// (the scenes are made with `generators`, which comes with the `proptest` feature)
#[cfg(all(test, feature = "proptest"))]
mod tests {
    use super::*;
    use crate::kernel::Point3;

    fn q(n: i64, d: i64) -> Q {
        Q::from_i64_exact(n) / Q::from_i64_exact(d)
    }

    fn pt(v: [Q; 3]) -> Point3<Q> {
        Point3::new(v)
    }

    /// A floor and three copies of the tetrahedron `p` translated by `step (p1 − p0)` (so the
    /// copies' edges `p0 p1` are collinear, and no other two edges of a vertex are parallel to
    /// an edge elsewhere unless `p` is special), under a linear light `a b`.
    fn row(p: [[Q; 3]; 4], step: Q, a: [Q; 3], b: [Q; 3]) -> Scene {
        let mut sb = Scene::builder();
        let f = |x: i64, y: i64| pt([Q::from_i64_exact(x), Q::from_i64_exact(y), Q::zero()]);
        sb.add_lamina(vec![f(-20, -20), f(20, -20), f(20, 20), f(-20, 20)]);
        let u = vec3::sub(&p[1], &p[0]);
        for k in 0..3 {
            let shift = u.clone().map(|c| c * step.clone() * Q::from_i64_exact(k));
            let corners = p
                .clone()
                .map(|x| pt([0, 1, 2].map(|i| x[i].clone() + shift[i].clone())));
            let (vs, faces) = crate::generators::tetrahedron(&corners).expect("not flat");
            sb.add_polyhedron(vs, faces);
        }
        sb.add_light(Light::Linear([pt(a), pt(b)]));
        sb.build().expect("a valid row")
    }

    fn i3(x: i64, y: i64, z: i64) -> [Q; 3] {
        [x, y, z].map(Q::from_i64_exact)
    }

    /// The scene's linear-light shadows, the free parts of every edge (`planar_at`'s input),
    /// and the rational critical points strictly inside the light with the light's point there.
    #[allow(clippy::type_complexity)]
    fn planar_points(scene: &Scene) -> (LinearShadows, Vec<Vec<[Q; 2]>>, Vec<(Q, [Q; 3])>) {
        let Some(Light::Linear([a, b])) = scene.lights.first() else {
            unreachable!("a linear light")
        };
        let (a, b) = (a.coords().clone(), b.coords().clone());
        let s = linear_light_shadows(scene, 0).expect("shadows");
        let holding = scene.planes_holding_edges();
        let free: Vec<Vec<[Q; 2]>> = (0..scene.edges.len())
            .map(|e| free_parts_among(scene, e, &holding[e]))
            .collect();
        let mut ts: Vec<Q> = s
            .critical
            .iter()
            .filter_map(|c| c.t.as_rational().cloned())
            .filter(|t| *t > Q::zero() && *t < Q::one())
            .collect();
        ts.dedup();
        let eyes = ts
            .into_iter()
            .map(|t| {
                let eye = lerp_q(&a, &b, &t);
                (t, eye)
            })
            .collect();
        (s, free, eyes)
    }

    /// At every rational critical point inside the light, a plane set that
    /// [`EyePlanes::may_cast_planar`] rejects gives no planar edge from a map built there (the
    /// computation it lets the light skip); returns how many it rejected and accepted.
    fn skipped_maps_cast_nothing(scene: &Scene) -> (usize, usize) {
        let (s, free, eyes) = planar_points(scene);
        let (mut rejected, mut accepted) = (0, 0);
        for (t, eye) in &eyes {
            let planes = EyePlanes::new(scene, eye);
            if planes.may_cast_planar(scene) {
                accepted += 1;
                continue;
            }
            rejected += 1;
            let pieces = planar_at(scene, 0, eye, t, &free, &planes).expect("a map");
            assert!(pieces.is_empty(), "t = {t:?}: {pieces:?}");
        }
        assert_eq!(s.stats.planar_without_map, rejected);
        (rejected, accepted)
    }

    #[test]
    fn collinear_edges_alone_need_no_map_on_a_lattice() {
        // unit tetrahedra at x = 0, 2, 4 under a light above them
        let scene = row(
            [i3(0, 0, 0), i3(2, 0, 0), i3(0, 2, 0), i3(1, 1, 3)],
            Q::from_i64_exact(2),
            i3(-6, -5, 2),
            i3(9, 4, 4),
        );
        let (rejected, accepted) = skipped_maps_cast_nothing(&scene);
        assert!(rejected > 0, "rejected {rejected}, accepted {accepted}");
    }

    #[test]
    fn collinear_edges_alone_need_no_map_on_generic_solids() {
        // a generic rational tetrahedron repeated along its edge p0 p1, a skew light
        let scene = row(
            [
                [q(1, 3), q(-2, 7), q(0, 1)],
                [q(9, 7), q(1, 5), q(1, 11)],
                [q(-1, 4), q(8, 9), q(1, 13)],
                [q(1, 6), q(-1, 8), q(11, 10)],
            ],
            q(5, 3),
            [q(-17, 5), q(-13, 6), q(29, 7)],
            [q(41, 6), q(-5, 4), q(32, 9)],
        );
        let (rejected, accepted) = skipped_maps_cast_nothing(&scene);
        assert!(rejected > 0, "rejected {rejected}, accepted {accepted}");
    }

    /// At every rational critical point inside the light where a map is built, the planar
    /// edges cast from the map edges with a possible partner only (`planar_at`) are those cast
    /// from every shadow edge of the map; returns how many pieces there were.
    fn planar_pieces_from_partnered_edges_are_all(scene: &Scene) -> usize {
        let (_, free, eyes) = planar_points(scene);
        let mut pieces = 0;
        for (t, eye) in &eyes {
            let planes = EyePlanes::new(scene, eye);
            if !planes.may_cast_planar(scene) {
                continue;
            }
            let got = planar_at(scene, 0, eye, t, &free, &planes).expect("a map");
            let map = VisibilityMap::build(scene, eye).expect("a map");
            let all: Vec<PlanarEdge> = super::super::point::shadow_edges(scene, 0, eye, &map)
                .expect("shadow edges")
                .iter()
                .flat_map(|se| planar_pieces(scene, eye, t, se, &free, &planes))
                .collect();
            assert_eq!(format!("{got:?}"), format!("{all:?}"), "t = {t:?}");
            pieces += all.len();
        }
        pieces
    }

    #[test]
    fn planar_edges_come_from_edges_with_partners() {
        // boxes side by side and on top of each other (shared face planes, collinear and
        // touching edges), on a lattice and skewed by a generic rational shear, under a light
        let scene = |shear: Q| {
            let mut sb = Scene::builder();
            let f = |x: i64, y: i64| pt([Q::from_i64_exact(x), Q::from_i64_exact(y), Q::zero()]);
            sb.add_lamina(vec![f(-20, -20), f(20, -20), f(20, 20), f(-20, 20)]);
            for (lo, hi) in [
                (i3(0, 0, 0), i3(1, 1, 1)),
                (i3(1, 0, 0), i3(2, 1, 2)),
                (i3(0, 0, 1), i3(1, 1, 3)),
                (i3(3, 0, 0), i3(4, 1, 1)),
            ] {
                // the box lo..hi with x += shear · z
                let o = [
                    lo[0].clone() + shear.clone() * lo[2].clone(),
                    lo[1].clone(),
                    lo[2].clone(),
                ];
                let d = vec3::sub(&hi, &lo);
                let (u, v) = (
                    [d[0].clone(), Q::zero(), Q::zero()],
                    [Q::zero(), d[1].clone(), Q::zero()],
                );
                let w = [shear.clone() * d[2].clone(), Q::zero(), d[2].clone()];
                let (vs, faces) =
                    crate::generators::parallelepiped(&o, &u, &v, &w).expect("not flat");
                sb.add_polyhedron(vs, faces);
            }
            sb.add_light(Light::Linear([
                pt([q(-7, 2), q(-4, 1), q(6, 1)]),
                pt([q(15, 2), q(-3, 1), q(13, 2)]),
            ]));
            sb.build().expect("valid boxes")
        };
        let lattice = planar_pieces_from_partnered_edges_are_all(&scene(Q::zero()));
        let generic = planar_pieces_from_partnered_edges_are_all(&scene(q(2, 7)));
        assert!(lattice > 0 && generic > 0, "pieces: {lattice}, {generic}");
        // two triangles with parallel edges, the only two edges of their plane, which the light
        // crosses; on a lattice and under a generic rational shear (which keeps the floor)
        let pair = |shear: bool| {
            let m = |v: [Q; 3]| {
                if !shear {
                    return pt(v);
                }
                let [x, y, z] = v;
                pt([
                    x + q(2, 7) * y.clone() + q(3, 11) * z.clone(),
                    y + q(1, 5) * z.clone(),
                    z,
                ])
            };
            let mut sb = Scene::builder();
            sb.add_lamina(
                [
                    i3(-20, -20, 0),
                    i3(20, -20, 0),
                    i3(20, 20, 0),
                    i3(-20, 20, 0),
                ]
                .map(m)
                .to_vec(),
            );
            sb.add_lamina([i3(0, 0, 2), i3(3, 0, 2), i3(1, -2, 2)].map(m).to_vec());
            sb.add_lamina([i3(0, 2, 1), i3(2, 2, 1), i3(1, 1, 1)].map(m).to_vec());
            let [a, b] = [i3(-4, -6, 3), i3(6, 4, 5)].map(m);
            sb.add_light(Light::Linear([a, b]));
            sb.build().expect("two triangles over a floor")
        };
        for shear in [false, true] {
            let n = planar_pieces_from_partnered_edges_are_all(&pair(shear));
            assert!(n > 0, "pieces with shear {shear}: {n}");
        }
    }

    #[test]
    fn a_ray_meets_two_edges_of_a_plane_unless_they_are_collinear_and_apart() {
        // edges x = [0, 1] and [1, 2] on y = 0, z = 0 share an end: no segment of rays;
        // touching boxes duplicate the edges of their common face x = 1: a shared segment
        let scene = |second: i64| {
            let mut sb = Scene::builder();
            sb.add_box(pt(i3(0, 0, 0)), pt(i3(1, 1, 1)));
            sb.add_box(pt(i3(second, 0, 0)), pt(i3(second + 1, 1, 1)));
            sb.build().expect("two boxes")
        };
        let eye = [q(1, 3), q(-5, 1), q(7, 2)];
        let apart = scene(3);
        assert!(!EyePlanes::new(&apart, &eye).may_cast_planar(&apart));
        let touching = scene(1);
        assert!(EyePlanes::new(&touching, &eye).may_cast_planar(&touching));
        // an eye in the plane z = 1 of both top faces: their edges are coplanar with it
        let level = [q(1, 3), q(-5, 1), q(1, 1)];
        assert!(EyePlanes::new(&apart, &level).may_cast_planar(&apart));
    }
}
