//! The discontinuity mesh of an area light on one receiver, by candidates and exact
//! validation: every place where what a point sees of the light can change lies on a
//! *critical surface*; the plane ones are inserted whole (cut to where their generators can
//! align), and an edge of their arrangement is kept exactly when the views on its two sides
//! differ ([`view_signature`]). So the mesh is complete when the candidates are, and minimal.
//!
//! What a point `x` sees of the light is the light polygon minus the shadows, cast from `x`
//! onto the light's plane `Π`, of the occluders' edges ([`super::visible_region`]). Its
//! combinatorics change only where a vertex of it appears, vanishes or slides off an edge:
//! three of its boundary lines meet, or a vertex meets a line. The lines are the light's edges
//! and the sections of polygons by `Π` (fixed), and the shadows of occluder edges (moving with
//! `x`); the points are the fixed ones (the light's vertices, scene vertices and edge
//! crossings in `Π`, meets of two fixed lines) and the shadows of scene vertices. So the
//! events are
//!
//! * a fixed point on the shadow of an edge `e`: `x` in the plane of the point and `e` (VE);
//! * the shadow of a vertex `v` on a fixed line `g`: `x` in the plane of `v` and `g` (EV with a
//!   light edge, or with a section);
//! * the shadow of a vertex `v` on the shadow of an edge `e`: `x` in the plane of `v` and `e`
//!   (EV inside the light, and, for `v` and `e` of one polygon or coplanar edges, `x` seeing
//!   them edge-on);
//! * three lines meeting, one fixed (EEE with a light edge or a section) or none (EEE inside
//!   the light): `x` on a ruled quadric — conic arcs on the receiver, cut exactly where the
//!   event can start or stop (`area_eee`), validated like the rest and kept whole;
//!
//! plus where `x` leaves a solid's face lying on the receiver (contact edges) and where the
//! light's plane crosses the receiver. Each plane event lies on the line where its plane meets
//! the receiver's, in the part where the line from `x` through the generating point can meet
//! the generating segment (a double wedge: an exact sign condition, affine along the line).

use super::area_eee::{eee_candidates, EeeCandidates, GenLine, LightChart};
use super::area_view::{lerp2, visible_region, AreaDelimiter, AreaView};
use super::contour::may_be_contour;
use super::linear::lerp_q;
use crate::arrangement::{CurveLocation, FaceError, ParamCurve, Piece, UnifiedArrangement};
use crate::kernel::{
    dominant_axis, drop_axis, lift_to_plane, newell_normal, point_in_polygon, vec3, Containment,
    Point2, Point3,
};
use crate::num::{cmp_surds, ExactRing, Poly, RationalBackend, Ring, Sign, Surd, Q};
use crate::scene::{EdgeId, PolygonId, Scene, VertexId};
use std::cmp::Ordering;

/// The combinatorial view of an area light: each visible polygon's rings as cyclic sequences
/// of delimiters, each rotated to its least rotation, holes sorted, polygons sorted. Two points
/// see the light alike exactly when their signatures are equal.
pub fn view_signature(view: &AreaView) -> Vec<Vec<Vec<AreaDelimiter>>> {
    let least = |d: &[AreaDelimiter]| -> Vec<AreaDelimiter> {
        (0..d.len().max(1))
            .map(|r| {
                let mut v = d.to_vec();
                v.rotate_left(r.min(d.len()));
                v
            })
            .min()
            .unwrap_or_default()
    };
    let mut polys: Vec<Vec<Vec<AreaDelimiter>>> = view
        .polygons
        .iter()
        .map(|p| {
            let mut holes: Vec<Vec<AreaDelimiter>> =
                p.holes.iter().map(|h| least(&h.delimiters)).collect();
            holes.sort();
            std::iter::once(least(&p.outer.delimiters))
                .chain(holes)
                .collect()
        })
        .collect();
    polys.sort();
    polys
}

/// A point of the light's plane that does not move with the viewer: where the view's
/// vertices can sit still.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FixedPoint {
    /// A vertex of the light.
    LightVertex(usize),
    /// A scene vertex lying in the light's plane.
    SceneVertex(VertexId),
    /// Where a scene edge crosses the light's plane.
    Crossing(EdgeId),
    /// Where two fixed segments meet.
    Meet(FixedSegment, FixedSegment),
    /// Where a fixed segment crosses the receiver's plane.
    OnReceiverPlane(FixedSegment),
}

/// A segment of the light's plane that does not move with the viewer.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum FixedSegment {
    /// Edge `k` of the light (from its vertex `k` to `k + 1`).
    LightEdge(usize),
    /// A piece of a polygon's section by the light's plane (between consecutive crossings).
    Section {
        /// The polygon.
        polygon: PolygonId,
        /// Which piece, along the section.
        piece: usize,
    },
    /// The line where the receiver's plane meets the light's (the visible region's boundary
    /// where the light goes behind the receiver). In EEE events only: with two edges crossing
    /// the receiver's plane at `c₂`, `c₃`, the point sees them aligned on it along the line
    /// `c₂ c₃` of the receiver's plane.
    ReceiverPlane,
}

/// One of the three lines of an EEE event: a fixed segment of the light's plane or an
/// occluder edge.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum AreaLine {
    /// A light edge or a polygon's section.
    Segment(FixedSegment),
    /// A scene edge.
    Edge(EdgeId),
}

/// What generates an area light's shadow edge (module docs).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum AreaEvent {
    /// A fixed point seen on an occluder edge: the plane through them (VE).
    PointEdge {
        /// The point.
        point: FixedPoint,
        /// The edge.
        edge: EdgeId,
    },
    /// A scene vertex seen on a fixed segment: the plane through them (EV).
    VertexSegment {
        /// The vertex.
        vertex: VertexId,
        /// The segment.
        segment: FixedSegment,
    },
    /// A scene vertex seen on a scene edge: the plane through them (EV inside the light, or a
    /// polygon seen edge-on).
    VertexEdge {
        /// The vertex.
        vertex: VertexId,
        /// The edge.
        edge: EdgeId,
    },
    /// Three lines seen through one point (EEE): `x` on the ruled quadric of the lines
    /// meeting them (a conic arc of the receiver); or, for two edges crossing, on the plane
    /// of the crossing and the third line. Sorted.
    Lines {
        /// The lines.
        lines: [AreaLine; 3],
    },
    /// A scene edge lying on the receiver.
    Contact {
        /// The edge.
        edge: EdgeId,
    },
    /// The light's plane crossing the receiver.
    LightPlane,
}

/// A shadow edge of an area light on a receiver: a piece of its chart and what generates it
/// (every event whose candidate covers it).
#[derive(Clone, Debug)]
pub struct AreaEdge {
    /// The edge in the receiver's chart: a segment (rational ends, or ends in `Q(√D)` where
    /// it meets a conic arc) or an arc of a conic (an EEE event).
    pub piece: Piece,
    /// Its generators, sorted.
    pub events: Vec<AreaEvent>,
}

/// A face of an [`AreaMesh`]: its arrangement face, exact sample point and view there.
#[derive(Clone, Debug)]
pub struct AreaFace {
    /// The face of [`AreaMesh::arrangement`].
    pub face: usize,
    /// A rational point strictly inside it, on the receiver.
    pub sample_point: [Q; 3],
    /// What it sees of the light (the same at every point of the face).
    pub view: AreaView,
}

/// The discontinuity mesh of one area light on one receiver ([`area_mesh`]).
#[derive(Clone, Debug)]
pub struct AreaMesh {
    /// The receiving polygon.
    pub receiver: PolygonId,
    /// The axis dropped for the receiver's chart ([`drop_axis`]).
    pub axis: usize,
    /// The arrangement, in that chart, of the receiver's boundary (its pieces `0..n`, `n`
    /// the polygon's vertex count) and the shadow edges (piece `n + i` is `edges[i]`).
    pub arrangement: UnifiedArrangement,
    /// The shadow edges: the candidates' arrangement edges with different views on their two
    /// sides.
    pub edges: Vec<AreaEdge>,
    /// Its bounded faces inside the receiver, each with its view.
    pub faces: Vec<AreaFace>,
    /// Candidate segments inserted (after cutting to the receiver and the wedges).
    pub candidates: usize,
    /// Edges of the candidates' arrangement dropped (the same view on both sides).
    pub dropped: usize,
    /// The EEE events: what was examined and kept.
    pub eee: EeeCounts,
    /// Whether every EEE event was computed: `false` only when an arc could not be made an
    /// exact curve or the curve arrangement failed an invariant ([`EeeCounts::failures`];
    /// the plane events are complete all the same).
    pub conic_events_computed: bool,
}

impl AreaMesh {
    /// The face holding the point `p` of the receiver's chart (coordinate [`AreaMesh::axis`]
    /// dropped); `None` on an edge or a vertex, or outside the receiver.
    pub fn face_at(&self, p: &[Q; 2]) -> Option<&AreaFace> {
        match self.arrangement.locate(p) {
            CurveLocation::Face(f) => self.faces.iter().find(|a| a.face == f),
            _ => None,
        }
    }
}

/// What an [`AreaMesh`] did about EEE events.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EeeCounts {
    /// Triples of pairwise skew lines examined.
    pub triples: usize,
    /// Four-line stabbers found (where a fourth line cuts a triple's conic).
    pub stabbers: usize,
    /// Candidate arcs inserted (each between consecutive cuts, [`AreaEvent::Lines`]).
    pub arcs: usize,
    /// Arcs kept as shadow edges.
    pub kept: usize,
    /// Kept arcs along which the views differ on part of the arc only (kept whole: a face
    /// of the mesh may then see the light alike on both sides of such an arc).
    pub partly_kept: usize,
    /// Arcs that could not be made exact curves, plus curve arrangements that failed (then
    /// the conic candidates were left out).
    pub failures: usize,
}

/// The receiver's plane `n · x = off` and its chart (axis `k` dropped), with the polygon.
pub(super) struct Chart {
    pub(super) n: [Q; 3],
    pub(super) off: Q,
    pub(super) k: usize,
    pub(super) ring: Vec<Point2<Q>>,
}

impl Chart {
    fn up(&self, p: &Point2<Q>) -> [Q; 3] {
        lift_to_plane(p, self.k, &self.n, &self.off)
    }
}

/// The line where the plane `m · x = c` meets the receiver's plane, as two chart points; `None`
/// when the planes are parallel (or equal).
fn plane_line(chart: &Chart, m: &[Q; 3], c: &Q) -> Option<(Point2<Q>, Point2<Q>)> {
    // m · lift(u, v) = c, i.e. α u + β v = γ in the chart
    let (k, n) = (chart.k, &chart.n);
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let r = m[k].clone() / n[k].clone();
    let alpha = m[i].clone() - r.clone() * n[i].clone();
    let beta = m[j].clone() - r.clone() * n[j].clone();
    let gamma = c.clone() - r * chart.off.clone();
    if alpha.is_zero() && beta.is_zero() {
        return None;
    }
    let p0 = if beta.is_zero() {
        Point2::new([gamma / alpha.clone(), Q::zero()])
    } else {
        Point2::new([Q::zero(), gamma / beta.clone()])
    };
    let p1 = Point2::new([
        p0.coords()[0].clone() + beta,
        p0.coords()[1].clone() - alpha,
    ]);
    Some((p0, p1))
}

/// The pieces of the line `p0 + s (p1 − p0)` inside the receiver, split at `roots` too, that
/// `keep` accepts (it is given each piece's middle parameter), consecutive ones joined.
fn line_pieces(
    chart: &Chart,
    p0: &Point2<Q>,
    p1: &Point2<Q>,
    mut ss: Vec<Q>,
    keep: impl Fn(&Q) -> bool,
) -> Vec<[Point2<Q>; 2]> {
    let dir = [
        p1.coords()[0].clone() - p0.coords()[0].clone(),
        p1.coords()[1].clone() - p0.coords()[1].clone(),
    ];
    let side = |q: &Point2<Q>| {
        let (p, w) = (p0.coords(), q.coords());
        dir[0].clone() * (w[1].clone() - p[1].clone())
            - dir[1].clone() * (w[0].clone() - p[0].clone())
    };
    let ax = if dir[0].is_zero() { 1 } else { 0 };
    let nr = chart.ring.len();
    for e in 0..nr {
        let (c, d) = (&chart.ring[e], &chart.ring[(e + 1) % nr]);
        let (sc, sd) = (side(c), side(d));
        if sc.is_zero() && sd.is_zero() {
            continue; // along the boundary: no crossing inside
        }
        if sc.exact_sign() == sd.exact_sign() && !sc.is_zero() {
            continue;
        }
        let t = sc.clone() / (sc - sd);
        let q = lerp2(c, d, &t);
        ss.push((q.coords()[ax].clone() - p0.coords()[ax].clone()) / dir[ax].clone());
    }
    ss.sort();
    ss.dedup();
    let half = Q::from_ratio(1, 2);
    let mut out: Vec<[Point2<Q>; 2]> = Vec::new();
    for w in ss.windows(2) {
        let mid = (w[0].clone() + w[1].clone()) * half.clone();
        if point_in_polygon(&lerp2(p0, p1, &mid), &chart.ring) != Containment::Inside || !keep(&mid)
        {
            continue;
        }
        let (a2, b2) = (lerp2(p0, p1, &w[0]), lerp2(p0, p1, &w[1]));
        match out.last_mut() {
            Some(last) if last[1] == a2 => last[1] = b2,
            _ => out.push([a2, b2]),
        }
    }
    out
}

/// The parts of the receiver where the line from `x` through `a` meets the segment `b0 b1`:
/// its supporting plane's line on the receiver, inside the double wedge at `a`; none when `a`,
/// `b0`, `b1` are collinear or their plane is parallel to the receiver's.
pub(super) fn wedge_on_receiver(
    chart: &Chart,
    a: &[Q; 3],
    b0: &[Q; 3],
    b1: &[Q; 3],
) -> Vec<[Point2<Q>; 2]> {
    let (u0, u1) = (vec3::sub(b0, a), vec3::sub(b1, a));
    let m = vec3::cross(&u0, &u1);
    if m.iter().all(|c| c.is_zero()) {
        return Vec::new();
    }
    let Some((p0, p1)) = plane_line(chart, &m, &vec3::dot(&m, a)) else {
        return Vec::new();
    };
    // λ(x) = ((x − a) × u1) · m and μ(x) = (u0 × (x − a)) · m: x − a = λ u0 + μ u1 up to
    // the positive |m|²; the double wedge is λ μ >= 0. Both affine along the line.
    let lam = |x: &[Q; 3]| vec3::dot(&vec3::cross(&vec3::sub(x, a), &u1), &m);
    let mu = |x: &[Q; 3]| vec3::dot(&vec3::cross(&u0, &vec3::sub(x, a)), &m);
    let (x0, x1) = (chart.up(&p0), chart.up(&p1));
    let (l0, l1, m0, m1) = (lam(&x0), lam(&x1), mu(&x0), mu(&x1));
    let mut roots = Vec::new();
    for (v0, v1) in [(&l0, &l1), (&m0, &m1)] {
        if v0 != v1 {
            roots.push(v0.clone() / (v0.clone() - v1.clone()));
        }
    }
    line_pieces(chart, &p0, &p1, roots, |mid| {
        let lm = l0.clone() + mid.clone() * (l1.clone() - l0.clone());
        let mm = m0.clone() + mid.clone() * (m1.clone() - m0.clone());
        lm.is_zero() || mm.is_zero() || lm.exact_sign() == mm.exact_sign()
    })
}

/// The segment `a b` of the chart cut to the receiver.
fn clip_to_ring(chart: &Chart, a: &Point2<Q>, b: &Point2<Q>) -> Vec<[Point2<Q>; 2]> {
    let (zero, one) = (Q::zero(), Q::one());
    line_pieces(chart, a, b, vec![zero.clone(), one.clone()], |mid| {
        *mid > zero && *mid < one
    })
}

/// The area light `light`'s discontinuity mesh on `receiver` (module docs).
///
/// # Example
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::{RationalBackend, Q};
/// use penumbra::scene::Scene;
/// use penumbra::shadow::area_mesh;
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let mut b = Scene::builder();
/// b.add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)]);
/// b.add_lamina(vec![p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1)]);
/// let scene = b.build().unwrap();
/// // a square light facing down at height 2, as wide as the blocker: from (a, b, 0) the
/// // blocker covers the light's plane over [-2 - a, 2 - a] × [-2 - b, 2 - b]
/// let light = vec![p(-1, -1, 2), p(-1, 1, 2), p(1, 1, 2), p(1, -1, 2)];
/// let mesh = area_mesh(&scene, &light, 0);
/// let (zero, one) = (Q::from_i64_exact(0), Q::from_i64_exact(1));
/// // the umbra |a|, |b| <= 1 is one face, the lit region |a| > 3 or |b| > 3 another
/// assert_eq!(mesh.faces.iter().filter(|f| f.view.fraction == zero).count(), 1);
/// assert_eq!(mesh.faces.iter().filter(|f| f.view.fraction == one).count(), 1);
/// assert!(mesh.conic_events_computed); // none here: the blocker's edges are coplanar
/// ```
pub fn area_mesh(scene: &Scene, light: &[Point3<Q>], receiver: PolygonId) -> AreaMesh {
    area_mesh_with(scene, light, receiver, &AreaOptions::default())
}

/// Options of [`area_mesh_with`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AreaOptions {
    /// Compute the EEE events (conic arcs); default `true`. Without them the mesh is complete
    /// only where no three lines can align (one convex occluder, coplanar-edged occluders),
    /// and says so ([`AreaMesh::conic_events_computed`] is `false`): what the arcs cost,
    /// side by side (`examples/area_light_profile.rs`).
    pub eee: bool,
}

impl Default for AreaOptions {
    fn default() -> Self {
        AreaOptions { eee: true }
    }
}

/// [`area_mesh`] with options.
///
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::Q;
/// use penumbra::scene::Scene;
/// use penumbra::shadow::{area_mesh_with, AreaOptions};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let mut b = Scene::builder();
/// b.add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)]);
/// b.add_lamina(vec![p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1)]);
/// let scene = b.build().unwrap();
/// let light = vec![p(-1, -1, 2), p(-1, 1, 2), p(1, 1, 2), p(1, -1, 2)];
/// let plane_only = area_mesh_with(&scene, &light, 0, &AreaOptions { eee: false });
/// assert!(!plane_only.conic_events_computed);
/// assert_eq!(plane_only.eee.triples, 0);
/// ```
pub fn area_mesh_with(
    scene: &Scene,
    light: &[Point3<Q>],
    receiver: PolygonId,
    options: &AreaOptions,
) -> AreaMesh {
    let r = &scene.polygons[receiver];
    let k = dominant_axis(&r.normal);
    let chart = Chart {
        n: r.normal.clone(),
        off: r.offset.clone(),
        k,
        ring: scene
            .polygon_points(receiver)
            .map(|p| drop_axis(p.coords(), k))
            .collect(),
    };
    let refs: Vec<&Point3<Q>> = light.iter().collect();
    let nl = newell_normal(&refs);
    let cl = vec3::dot(&nl, light[0].coords());
    let g_l = |x: &[Q; 3]| vec3::dot(&nl, x) - cl.clone(); // > 0 in front of the light
    let h_r = |x: &[Q; 3]| r.signed_offset(x); // > 0 in front of the receiver
    let pos = |q: &Q| q.exact_sign() == Sign::Positive;
    let m = light.len();
    let lpt = |i: usize| light[i % m].coords().clone();

    // fixed points of the light's plane and fixed segments (light edges, sections)
    let mut fixed_pts: Vec<([Q; 3], FixedPoint)> = (0..m)
        .map(|i| (lpt(i), FixedPoint::LightVertex(i)))
        .collect();
    let mut fixed_segs: Vec<([[Q; 3]; 2], FixedSegment)> = (0..m)
        .map(|i| ([lpt(i), lpt(i + 1)], FixedSegment::LightEdge(i)))
        .collect();
    for (pid, p) in scene.polygons.iter().enumerate() {
        let pts: Vec<[Q; 3]> = scene
            .polygon_points(pid)
            .map(|v| v.coords().clone())
            .collect();
        let gs: Vec<Q> = pts.iter().map(&g_l).collect();
        if gs.iter().all(pos) || gs.iter().all(|g| !pos(g) && !g.is_zero()) {
            continue;
        }
        // its vertices in the plane, its edges' crossings, its section's pieces
        let mut cross: Vec<[Q; 3]> = Vec::new();
        let n = pts.len();
        for i in 0..n {
            let j = (i + 1) % n;
            if gs[i].is_zero() {
                fixed_pts.push((pts[i].clone(), FixedPoint::SceneVertex(p.vertices[i])));
                cross.push(pts[i].clone());
            }
            if gs[i].exact_sign() == gs[j].exact_sign().flip() && !gs[i].is_zero() {
                let t = gs[i].clone() / (gs[i].clone() - gs[j].clone());
                let c = lerp_q(&pts[i], &pts[j], &t);
                fixed_pts.push((c.clone(), FixedPoint::Crossing(p.edges[i])));
                cross.push(c);
            }
        }
        if gs.iter().all(|g| g.is_zero()) {
            continue; // in the light's plane: hides nothing
        }
        // the section: the crossings (and vertices in the plane) along it, consecutive
        // pairs (a superset of its pieces)
        let dir = vec3::cross(&p.normal, &nl);
        cross.sort_by_cached_key(|c| vec3::dot(&dir, c));
        cross.dedup();
        for (piece, w) in cross.windows(2).enumerate() {
            fixed_segs.push((
                [w[0].clone(), w[1].clone()],
                FixedSegment::Section {
                    polygon: pid,
                    piece,
                },
            ));
        }
    }
    // meets of two fixed segments, and of a fixed segment with the receiver's plane
    let nseg = fixed_segs.len();
    for a in 0..nseg {
        let ([p, q], sa) = &fixed_segs[a];
        let (hp, hq) = (h_r(p), h_r(q));
        if hp.exact_sign() == hq.exact_sign().flip() && !hp.is_zero() {
            fixed_pts.push((
                lerp_q(p, q, &(hp.clone() / (hp - hq))),
                FixedPoint::OnReceiverPlane(sa.clone()),
            ));
        }
        for b in a + 1..nseg {
            if let Some(c) = segment_meet(&fixed_segs[a].0, &fixed_segs[b].0, &nl) {
                fixed_pts.push((c, FixedPoint::Meet(sa.clone(), fixed_segs[b].1.clone())));
            }
        }
    }
    // one generator per point (the first in this order)
    fixed_pts.sort_by(|x, y| x.0.cmp(&y.0));
    fixed_pts.dedup_by(|x, y| x.0 == y.0);

    // scene vertices and edges that can stand between the light and the receiver, contours
    // from some point of the light (`contour`: a necessary condition for an event)
    let between =
        |x: &[Q; 3]| g_l(x).exact_sign() != Sign::Negative && h_r(x).exact_sign() != Sign::Negative;
    let light_pts: Vec<[Q; 3]> = light.iter().map(|p| p.coords().clone()).collect();
    let contour: Vec<bool> = (0..scene.edges.len())
        .map(|e| may_be_contour(scene, e, &light_pts))
        .collect();
    let edges: Vec<(EdgeId, [Q; 3], [Q; 3])> = scene
        .edges
        .iter()
        .enumerate()
        .map(|(e, ed)| {
            (
                e,
                scene.vertices[ed.a].coords().clone(),
                scene.vertices[ed.b].coords().clone(),
            )
        })
        .filter(|(e, a, b)| {
            (pos(&g_l(a)) || pos(&g_l(b))) && (pos(&h_r(a)) || pos(&h_r(b))) && contour[*e]
        })
        .collect();
    // a vertex generates events only as an end of a contour edge
    let mut on_contour = vec![false; scene.vertices.len()];
    for (e, ed) in scene.edges.iter().enumerate() {
        if contour[e] {
            on_contour[ed.a] = true;
            on_contour[ed.b] = true;
        }
    }
    let verts: Vec<(VertexId, [Q; 3])> = scene
        .vertices
        .iter()
        .enumerate()
        .map(|(i, v)| (i, v.coords().clone()))
        .filter(|(i, v)| on_contour[*i] && between(v))
        .collect();

    let mut cand: Vec<([Point2<Q>; 2], AreaEvent)> = Vec::new();
    let mut add = |segs: Vec<[Point2<Q>; 2]>, ev: AreaEvent| {
        cand.extend(segs.into_iter().map(|sg| (sg, ev.clone())));
    };
    for (f, fp) in &fixed_pts {
        for (e, a, b) in &edges {
            let ev = AreaEvent::PointEdge {
                point: fp.clone(),
                edge: *e,
            };
            add(wedge_on_receiver(&chart, f, a, b), ev);
        }
    }
    for (vi, v) in &verts {
        for ([a, b], sg) in &fixed_segs {
            let ev = AreaEvent::VertexSegment {
                vertex: *vi,
                segment: sg.clone(),
            };
            add(wedge_on_receiver(&chart, v, a, b), ev);
        }
        for (e, a, b) in &edges {
            if a != v && b != v {
                let ev = AreaEvent::VertexEdge {
                    vertex: *vi,
                    edge: *e,
                };
                add(wedge_on_receiver(&chart, v, a, b), ev);
            }
        }
    }
    // EEE with the receiver's plane's trace: two edges crossing the receiver's plane, at
    // inner points c₂ and c₃, seen aligned from x on the line c₂ c₃ beyond both
    for (e2, a2, b2) in &edges {
        let (ha, hb) = (h_r(a2), h_r(b2));
        if ha.is_zero() || hb.is_zero() || ha.exact_sign() == hb.exact_sign() {
            continue;
        }
        let c2 = lerp_q(a2, b2, &(ha.clone() / (ha - hb)));
        for (e3, a3, b3) in &edges {
            if e3 == e2 {
                continue;
            }
            let mut lines = [
                AreaLine::Segment(FixedSegment::ReceiverPlane),
                AreaLine::Edge(*e2),
                AreaLine::Edge(*e3),
            ];
            lines.sort();
            add(
                wedge_on_receiver(&chart, &c2, a3, b3),
                AreaEvent::Lines { lines },
            );
        }
    }
    // contact edges: scene edges lying in the receiver's plane, cut to it
    for (e, ed) in scene.edges.iter().enumerate() {
        let (a, b) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
        if h_r(a).is_zero() && h_r(b).is_zero() {
            let segs = clip_to_ring(&chart, &drop_axis(a, k), &drop_axis(b, k));
            add(segs, AreaEvent::Contact { edge: e });
        }
    }
    // the light's plane across the receiver
    if let Some((p0, p1)) = plane_line(&chart, &nl, &cl) {
        add(
            line_pieces(&chart, &p0, &p1, Vec::new(), |_| true),
            AreaEvent::LightPlane,
        );
    }
    // the EEE events: triples of lines, at most one fixed
    let ka = dominant_axis(&nl);
    let light_chart = LightChart {
        n: nl.clone(),
        c: cl.clone(),
        k: ka,
        ring: light.iter().map(|p| drop_axis(p.coords(), ka)).collect(),
    };
    let mut lines: Vec<GenLine> = fixed_segs
        .iter()
        .map(|([a, b], sg)| GenLine {
            id: AreaLine::Segment(sg.clone()),
            a: a.clone(),
            b: b.clone(),
            planes: match sg {
                FixedSegment::LightEdge(_) | FixedSegment::ReceiverPlane => Vec::new(),
                FixedSegment::Section { polygon, .. } => {
                    vec![scene.polygons[*polygon].normal.clone()]
                }
            },
        })
        .collect();
    lines.extend(edges.iter().map(|(e, a, b)| {
        GenLine {
            id: AreaLine::Edge(*e),
            a: a.clone(),
            b: b.clone(),
            planes: scene.edges[*e]
                .polygons
                .iter()
                .map(|&p| scene.polygons[p].normal.clone())
                .collect(),
        }
    }));
    let conics = if options.eee {
        eee_candidates(&chart, &light_chart, &lines)
    } else {
        EeeCandidates::default()
    };
    cand.extend(conics.segments.iter().cloned());
    cand.retain(|([a, b], _)| a != b);
    let cmp_seg = |x: &[Point2<Q>; 2], y: &[Point2<Q>; 2]| {
        crate::arrangement::cmp_points(&x[0], &y[0])
            .then(crate::arrangement::cmp_points(&x[1], &y[1]))
    };
    cand.sort_by(|x, y| cmp_seg(&x.0, &y.0).then_with(|| x.1.cmp(&y.1)));
    // equal segments once, with all their events
    let mut unique: Vec<([Point2<Q>; 2], Vec<AreaEvent>)> = Vec::new();
    for (sg, ev) in cand {
        match unique.last_mut() {
            Some((last, evs)) if *last == sg => {
                if evs.last() != Some(&ev) {
                    evs.push(ev)
                }
            }
            _ => unique.push((sg, vec![ev])),
        }
    }
    let candidates = unique.len();

    let boundary: Vec<[Point2<Q>; 2]> = (0..chart.ring.len())
        .map(|i| {
            [
                chart.ring[i].clone(),
                chart.ring[(i + 1) % chart.ring.len()].clone(),
            ]
        })
        .collect();
    let mut eee = EeeCounts {
        triples: conics.triples,
        stabbers: conics.stabbers,
        arcs: conics.curves.len(),
        failures: conics.failures,
        ..EeeCounts::default()
    };
    let run = |arcs: &[(ParamCurve, AreaEvent)], eee: &mut EeeCounts| {
        validate(
            scene, &chart, receiver, light, &boundary, &unique, arcs, eee,
        )
    };
    let (arrangement, kept, dropped) = match run(&conics.curves, &mut eee) {
        Ok(r) => r,
        Err(_) => {
            // the curve arrangement failed: the plane events alone, counted as a failure
            eee.failures += 1;
            eee.kept = 0;
            eee.partly_kept = 0;
            run(&[], &mut eee).expect("segments only: the fast path has no failure")
        }
    };
    let faces = face_views(scene, &chart, &arrangement, receiver, light)
        .into_iter()
        .enumerate()
        .filter_map(|(face, v)| {
            v.map(|(sample_point, view)| AreaFace {
                face,
                sample_point,
                view,
            })
        })
        .collect();
    AreaMesh {
        receiver,
        axis: k,
        arrangement,
        edges: kept,
        faces,
        candidates: candidates + eee.arcs,
        dropped,
        conic_events_computed: options.eee && eee.failures == 0,
        eee,
    }
}

/// The candidates' arrangement (boundary, segments `unique`, arcs `arcs`), its edges kept
/// where the views on the two sides differ, and the arrangement of the boundary and the kept
/// edges; with the number of edges dropped.
#[allow(clippy::too_many_arguments)]
fn validate(
    scene: &Scene,
    chart: &Chart,
    receiver: PolygonId,
    light: &[Point3<Q>],
    boundary: &[[Point2<Q>; 2]],
    unique: &[([Point2<Q>; 2], Vec<AreaEvent>)],
    arcs: &[(ParamCurve, AreaEvent)],
    eee: &mut EeeCounts,
) -> Result<(UnifiedArrangement, Vec<AreaEdge>, usize), FaceError> {
    let nb = boundary.len();
    let ns = nb + unique.len();
    let mut pieces: Vec<Piece> = boundary.iter().cloned().map(Piece::Segment).collect();
    pieces.extend(unique.iter().map(|(sg, _)| Piece::Segment(sg.clone())));
    pieces.extend(arcs.iter().map(|(c, _)| Piece::Curve(c.clone())));
    let arr = UnifiedArrangement::build(&pieces, &[])?;
    let sig: Vec<Option<Vec<Vec<Vec<AreaDelimiter>>>>> =
        face_views(scene, chart, &arr, receiver, light)
            .iter()
            .map(|v| v.as_ref().map(|(_, v)| view_signature(v)))
            .collect();
    let mut kept: Vec<AreaEdge> = Vec::new();
    // kept pieces of segment candidates: the candidate, the ends (parameter along it and
    // point) in increasing order, the events
    type Run = (usize, [(Surd<Q>, [Surd<Q>; 2]); 2], Vec<AreaEvent>);
    let mut runs: Vec<Run> = Vec::new();
    let mut dropped = 0;
    let (mut arc_differs, mut arc_same) = (vec![false; arcs.len()], vec![false; arcs.len()]);
    for e in 0..arr.num_edges() {
        let ps = arr.edge_pieces(e);
        if ps.iter().all(|&c| c < nb) {
            continue; // the receiver's boundary, in anyway
        }
        let (f, g) = arr.edge_faces(e);
        let differ = match (&sig[f], &sig[g]) {
            (Some(a), Some(b)) => a != b,
            _ => continue, // outside the receiver
        };
        for &c in ps.iter().filter(|&&c| c >= ns) {
            if differ {
                arc_differs[c - ns] = true;
            } else {
                arc_same[c - ns] = true;
            }
        }
        if !differ {
            dropped += 1;
            continue;
        }
        // a piece of a segment candidate: the arrangement edge itself
        let Some(&line) = ps.iter().find(|&&c| c >= nb && c < ns) else {
            continue;
        };
        let mut events: Vec<AreaEvent> = ps
            .iter()
            .filter(|&&c| c >= nb)
            .flat_map(|&c| match c < ns {
                true => unique[c - nb].1.clone(),
                false => vec![arcs[c - ns].1.clone()],
            })
            .collect();
        events.sort();
        events.dedup();
        let ends = arr
            .edge_ends(e)
            .expect("an edge on a segment has ends in quadratic fields");
        let seg = &unique[line - nb].0;
        let mut run = ends.map(|p| (line_param(seg, &p), p));
        if cmp_surds(&run[0].0, &run[1].0) == Ordering::Greater {
            run.swap(0, 1);
        }
        runs.push((line, run, events));
    }
    // consecutive kept pieces of one candidate with the same events joined (no vertex of
    // degree 2 where a dropped candidate crossed)
    runs.sort_by(|a, b| a.0.cmp(&b.0).then_with(|| cmp_surds(&a.1[0].0, &b.1[0].0)));
    let mut joined: Vec<Run> = Vec::new();
    for r in runs {
        match joined.last_mut() {
            Some(last)
                if last.0 == r.0
                    && last.2 == r.2
                    && cmp_surds(&last.1[1].0, &r.1[0].0) == Ordering::Equal =>
            {
                last.1[1] = r.1[1].clone()
            }
            _ => joined.push(r),
        }
    }
    for (line, run, events) in joined {
        kept.push(AreaEdge {
            piece: segment_piece(&unique[line - nb].0, &run),
            events,
        });
    }
    // kept arcs, consecutive pieces of one conic with the same event joined
    let mut arcs_kept: Vec<(ParamCurve, AreaEvent)> = Vec::new();
    for (i, (c, ev)) in arcs.iter().enumerate() {
        if !arc_differs[i] {
            continue;
        }
        eee.kept += 1;
        if arc_same[i] {
            eee.partly_kept += 1;
        }
        if let Some((last, lev)) = arcs_kept.last_mut() {
            if lev == ev
                && last.coords() == c.coords()
                && cmp_surds(last.interval()[1], c.interval()[0]) == Ordering::Equal
            {
                let lo = last.interval()[0].clone();
                if let Ok(j) = ParamCurve::new(c.coords().clone(), lo, c.interval()[1].clone()) {
                    *last = j;
                    continue;
                }
            }
        }
        arcs_kept.push((c.clone(), ev.clone()));
    }
    kept.extend(arcs_kept.into_iter().map(|(c, ev)| AreaEdge {
        piece: Piece::Curve(c),
        events: vec![ev],
    }));
    let mut pieces: Vec<Piece> = boundary.iter().cloned().map(Piece::Segment).collect();
    pieces.extend(kept.iter().map(|e| e.piece.clone()));
    let arrangement = UnifiedArrangement::build(&pieces, &[])?;
    Ok((arrangement, kept, dropped))
}

/// The parameter of the point `p` of the segment `line`'s line (0 at its first end, 1 at its
/// second).
fn line_param(line: &[Point2<Q>; 2], p: &[Surd<Q>; 2]) -> Surd<Q> {
    let (a, b) = (line[0].coords(), line[1].coords());
    let ax = if a[0] != b[0] { 0 } else { 1 };
    let span = b[ax].clone() - a[ax].clone();
    (p[ax].clone() - Surd::rational(a[ax].clone())) * Surd::rational(Q::one() / span)
}

/// The part of the segment `line`'s line between the two ends `run` (parameter and point,
/// increasing): a rational segment when the points are rational, else the line's map in its
/// parameter between theirs.
fn segment_piece(line: &[Point2<Q>; 2], run: &[(Surd<Q>, [Surd<Q>; 2]); 2]) -> Piece {
    let rational = |p: &[Surd<Q>; 2]| -> Option<Point2<Q>> {
        Some(Point2::new([
            p[0].as_rational()?.clone(),
            p[1].as_rational()?.clone(),
        ]))
    };
    if let (Some(a), Some(b)) = (rational(&run[0].1), rational(&run[1].1)) {
        return Piece::Segment([a, b]);
    }
    let (a, b) = (line[0].coords(), line[1].coords());
    let lin = |i: usize| Poly::new(vec![a[i].clone(), b[i].clone() - a[i].clone()]);
    ParamCurve::new(
        [lin(0), lin(1), Poly::constant(Q::one())],
        run[0].0.clone(),
        run[1].0.clone(),
    )
    .map(Piece::Curve)
    .expect("a nonempty piece of a line, ends in quadratic fields")
}

/// Per face of `arr`: its sample point and view when inside the receiver.
fn face_views(
    scene: &Scene,
    chart: &Chart,
    arr: &UnifiedArrangement,
    receiver: PolygonId,
    light: &[Point3<Q>],
) -> Vec<Option<([Q; 3], AreaView)>> {
    (0..arr.num_faces())
        .map(|f| {
            if f == 0 {
                return None;
            }
            let s = Point2::new(arr.sample_point(f));
            if point_in_polygon(&s, &chart.ring) != Containment::Inside {
                return None;
            }
            let x = chart.up(&s);
            let v = visible_region(scene, receiver, &x, light);
            Some((x, v))
        })
        .collect()
}

/// The common point of two segments of the light's plane (normal `n`) when they cross or
/// touch at one point.
fn segment_meet(s: &[[Q; 3]; 2], t: &[[Q; 3]; 2], n: &[Q; 3]) -> Option<[Q; 3]> {
    let k = dominant_axis(n);
    let (a, b) = (drop_axis(&s[0], k), drop_axis(&s[1], k));
    let (c, d) = (drop_axis(&t[0], k), drop_axis(&t[1], k));
    let cr = |p: &Point2<Q>, q: &Point2<Q>, r: &Point2<Q>| {
        let (p, q, r) = (p.coords(), q.coords(), r.coords());
        (q[0].clone() - p[0].clone()) * (r[1].clone() - p[1].clone())
            - (q[1].clone() - p[1].clone()) * (r[0].clone() - p[0].clone())
    };
    let (d1, d2) = (cr(&a, &b, &c), cr(&a, &b, &d));
    let (d3, d4) = (cr(&c, &d, &a), cr(&c, &d, &b));
    let opposite = |x: &Q, y: &Q| x.exact_sign() != y.exact_sign() || x.is_zero() || y.is_zero();
    if !(opposite(&d1, &d2) && opposite(&d3, &d4)) || d1 == d2 {
        return None; // apart, or parallel / collinear
    }
    // c + u (d − c) on the line a b
    let u = d1.clone() / (d1 - d2);
    Some(lerp_q(&t[0], &t[1], &u))
}
