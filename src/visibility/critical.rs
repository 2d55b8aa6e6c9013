//! Critical points along a linear light (paper §3.1): the parameters where the visibility map
//! seen from a point moving along the light changes, found by brute force (the oracle of the
//! sweep, `visibility::sweep`, which shares its per-candidate tests).
//!
//! With the light `L(t) = a + t (b − a)`, `t ∈ [0, 1]`:
//! * **EV events** — a vertex `v` and an edge `e` aligned with `L(t)`: `t` is where the light
//!   meets the plane through `v` and `e` (rational);
//! * **EEE events** — three edges aligned with `L(t)`: a line through the light and the three
//!   edges, the four-line problem solved as a quadratic in `t` ([`crate::kernel::aligned_parameters`]; `t`
//!   in `Q(√D)`);
//! * **face critical points** — the light crosses a polygon's plane (rational).
//!
//! An EV or EEE candidate is a real visibility event when the labelled visibility map differs
//! on its two sides; candidates are first filtered by necessary conditions — its critical line
//! meets every generator within its extent, ahead of `L(t)`, and the segment from `L(t)` to
//! the farthest generator is free — it crosses no polygon through its relative interior and
//! runs through no solid's interior (tested exactly between consecutive contacts, in `Q` or in
//! `Q(√D)`) — and then compared: exact map signatures at rational parameters on both sides. Degenerate configurations that give no isolated parameter (the light in the plane
//! of `v` and `e`, the light parallel to a critical line, infinite families of transversals)
//! are counted, not listed.

use super::reach::{strict, Reach};
use super::{Label, VertexKind, VisibilityMap};
use crate::kernel::{aligned_parameters, vec3, Aligned, Point3};
use crate::num::{cmp_surds, filter, ExactRing, Interval, RationalBackend, Ring, Sign, Surd, Q};
use crate::scene::{EdgeId, PolygonId, Scene, SolidKind, VertexId};
use std::cmp::Ordering;

/// What generates a critical point.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum CriticalKind {
    /// A vertex and an edge aligned with the light point.
    Ev {
        /// The vertex.
        vertex: VertexId,
        /// The edge.
        edge: EdgeId,
    },
    /// Three edges aligned with the light point (sorted).
    Eee {
        /// The edges.
        edges: [EdgeId; 3],
    },
    /// The light crosses the polygon's plane.
    Face {
        /// The polygon.
        polygon: PolygonId,
    },
}

/// A critical point: its parameter on the light and its generators.
#[derive(Clone, Debug)]
pub struct CriticalPoint {
    /// The parameter `t ∈ [0, 1]` (exact; rational for EV and face events).
    pub t: Surd<Q>,
    /// The generators.
    pub kind: CriticalKind,
    /// Whether the labelled visibility map differs on the two sides of `t` (at an endpoint of
    /// the light: between the map at `t` and the map just inside). Always true for the EV and
    /// EEE points returned; a face critical point may leave the map unchanged (the polygon is
    /// hidden there).
    pub changes_map: bool,
}

/// What the enumerator found and skipped (in the report: a linear light's `search`).
#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriticalStats {
    /// EV candidates (vertex–edge pairs whose plane the light crosses in `[0, 1]`).
    pub ev_candidates: usize,
    /// EEE candidates (transversals of the light and three edges meeting the light in `[0, 1]`).
    pub eee_candidates: usize,
    /// Four-line problems (the light and three edges) solved, as quadratics in `t`.
    pub stabbers: usize,
    /// Degenerate configurations without an isolated parameter.
    pub degenerate: usize,
    /// Candidates whose critical line is free but across which the map does not change
    /// (tangencies seen only at the instant, lines sandwiched between two solids...).
    pub no_change: usize,
    /// Visibility maps computed to validate the candidates.
    pub maps: usize,
}

/// Exact comparisons for the rings used here (`Q` and `Q(√D)`).
trait Exact: ExactRing {
    fn cmp_exact(&self, o: &Self) -> Ordering {
        match (self.clone() - o.clone()).exact_sign() {
            Sign::Negative => Ordering::Less,
            Sign::Zero => Ordering::Equal,
            Sign::Positive => Ordering::Greater,
        }
    }
    fn from_q(q: &Q) -> Self;
    /// An enclosure of the value.
    fn interval(&self) -> Interval;
}
impl Exact for Q {
    fn from_q(q: &Q) -> Self {
        q.clone()
    }
    fn interval(&self) -> Interval {
        super::reach::interval(self)
    }
}
impl Exact for Surd<Q> {
    fn from_q(q: &Q) -> Self {
        Surd::rational(q.clone())
    }
    fn interval(&self) -> Interval {
        self.enclose()
    }
}

fn lift<F: Exact>(p: &[Q; 3]) -> [F; 3] {
    [F::from_q(&p[0]), F::from_q(&p[1]), F::from_q(&p[2])]
}

fn lerp<F: Exact>(p: &[F; 3], q: &[F; 3], s: &F) -> [F; 3] {
    [0, 1, 2].map(|k| p[k].clone() + s.clone() * (q[k].clone() - p[k].clone()))
}

#[derive(PartialEq, Eq)]
enum Where {
    Inside,
    Boundary,
    Outside,
}

/// Polygon `p` in its dominant-axis projection: the kept axes `(i, j)` and its vertices.
fn projected<F: Exact>(scene: &Scene, p: PolygonId) -> (usize, usize, Vec<[F; 2]>) {
    let k = crate::kernel::dominant_axis(&scene.polygons[p].normal);
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let pts = scene
        .polygon_points(p)
        .map(|v| [F::from_q(&v.coords()[i]), F::from_q(&v.coords()[j])])
        .collect();
    (i, j, pts)
}

/// Point-in-polygon for a point of the polygon's plane, in any exact ring.
fn in_polygon<F: Exact>(scene: &Scene, p: PolygonId, x: &[F; 3]) -> Where {
    let (i, j, pts) = projected::<F>(scene, p);
    let q = [x[i].clone(), x[j].clone()];
    let mut winding = 0i64;
    for a in 0..pts.len() {
        let (u, v) = (&pts[a], &pts[(a + 1) % pts.len()]);
        let o = crate::kernel::orient2d_in(u, v, &q).expect("exact ring");
        if o == Sign::Zero {
            let within = (0..2).all(|c| {
                let (lo, hi) = if u[c].cmp_exact(&v[c]) != Ordering::Greater {
                    (&u[c], &v[c])
                } else {
                    (&v[c], &u[c])
                };
                lo.cmp_exact(&q[c]) != Ordering::Greater && q[c].cmp_exact(hi) != Ordering::Greater
            });
            if within {
                return Where::Boundary;
            }
        }
        let (uy, vy) = (&u[1], &v[1]);
        let up =
            uy.cmp_exact(&q[1]) != Ordering::Greater && vy.cmp_exact(&q[1]) == Ordering::Greater;
        let down =
            vy.cmp_exact(&q[1]) != Ordering::Greater && uy.cmp_exact(&q[1]) == Ordering::Greater;
        if up && o == Sign::Positive {
            winding += 1;
        } else if down && o == Sign::Negative {
            winding -= 1;
        }
    }
    if winding != 0 {
        Where::Inside
    } else {
        Where::Outside
    }
}

fn plane_value<F: Exact>(scene: &Scene, p: PolygonId, x: &[F; 3]) -> F {
    let poly = &scene.polygons[p];
    vec3::dot(&lift::<F>(&poly.normal), x) - F::from_q(&poly.offset)
}

/// Strictly inside a closed solid (exact ray parity, directions `(1, k, k²)`).
fn inside_solid<F: Exact>(scene: &Scene, reach: Option<&Reach>, s: usize, x: &[F; 3]) -> bool {
    if scene.solids[s].kind == SolidKind::Lamina {
        return false;
    }
    // with the trees, each face's crossing by the ray in intervals first (not in the exact
    // mode): the point strictly off the face's plane, the ray's parameter there of a proven
    // sign, the hit strictly inside or outside the face
    let filtering = reach
        .filter(|_| filter::arithmetic() != filter::Arithmetic::Exact)
        .map(|r| (r, x.each_ref().map(|c| c.interval())));
    'dirs: for k in 2i64..64 {
        let d = [F::from_i64(1), F::from_i64(k), F::from_i64(k * k)];
        let mut inside = false;
        for p in scene.solids[s].polygons.clone() {
            // the normal's component along d, exactly (a rational: d has integer entries)
            let n = &scene.polygons[p].normal;
            let nd = n[0].clone()
                + n[1].clone() * Q::from_i64_exact(k)
                + n[2].clone() * Q::from_i64_exact(k * k);
            if let Some((r, xi)) = &filtering {
                let vi = r.plane_value(p, xi);
                let crossing = match (vi.sign().and_then(strict), nd.exact_sign()) {
                    (Some(_), Sign::Zero) => Some(false), // parallel, off the plane
                    (Some(sv), sn) if sv == sn => Some(false), // t = −v / nd < 0
                    (Some(_), _) => Interval::enclosing(&nd).inv().and_then(|w| {
                        let t = -(vi * w);
                        let di = [1.0, k as f64, (k * k) as f64].map(Interval::point);
                        let h: [Interval; 3] = std::array::from_fn(|c| xi[c] + t * di[c]);
                        r.locate(scene, p, &h)
                    }),
                    (None, _) => None,
                };
                if let Some(hit) = crossing {
                    filter::record(filter::Pred::Facing, true);
                    inside ^= hit;
                    continue;
                }
                filter::record(filter::Pred::Facing, false);
            }
            let v = plane_value(scene, p, x);
            let nd = F::from_q(&nd);
            if v.is_zero() && in_polygon(scene, p, x) != Where::Outside {
                return false;
            }
            if nd.is_zero() {
                if v.is_zero() {
                    continue 'dirs;
                }
                continue;
            }
            let t = -(v * nd.inv().expect("nonzero"));
            if t.exact_sign() != Sign::Positive {
                continue;
            }
            let h = [0, 1, 2].map(|c| x[c].clone() + t.clone() * d[c].clone());
            match in_polygon(scene, p, &h) {
                Where::Inside => inside = !inside,
                Where::Boundary => continue 'dirs,
                Where::Outside => {}
            }
        }
        return inside;
    }
    false
}

/// Parameters `s ∈ [0, 1]` where the segment `s0 → s1`, lying in the plane of polygon `p`,
/// meets the polygon's boundary edges at single points (in the dominant-axis projection).
fn in_plane_cuts<F: Exact>(
    scene: &Scene,
    p: PolygonId,
    s0: &[F; 3],
    s1: &[F; 3],
    cuts: &mut Vec<F>,
) {
    let (i, j, pts) = projected::<F>(scene, p);
    let a = [s0[i].clone(), s0[j].clone()];
    let d = [s1[i].clone() - s0[i].clone(), s1[j].clone() - s0[j].clone()];
    let cross = |x: &[F; 2], y: &[F; 2]| x[0].clone() * y[1].clone() - x[1].clone() * y[0].clone();
    for e in 0..pts.len() {
        let (u, v) = (&pts[e], &pts[(e + 1) % pts.len()]);
        let w = [v[0].clone() - u[0].clone(), v[1].clone() - u[1].clone()];
        let den = cross(&d, &w);
        if den.is_zero() {
            continue; // parallel: running along an edge is boundary contact
        }
        let au = [u[0].clone() - a[0].clone(), u[1].clone() - a[1].clone()];
        let inv = den.inv().expect("nonzero");
        let sv = cross(&au, &w) * inv.clone();
        let ev = cross(&au, &d) * inv;
        if in_unit(&sv) && in_unit(&ev) {
            cuts.push(sv);
        }
    }
}

/// Whether the segment `s0 → s1` is free: it crosses no polygon through its relative interior
/// and, between consecutive contacts (including where it crosses the boundary of a polygon in
/// whose plane it runs), runs through no solid's interior. Grazing a face within its plane is
/// not blocking: whether such a line of sight changes the map is decided by the maps.
/// With `reach`, only the polygons whose boxes the segment may meet and the solids whose
/// boxes hold the tested points are tested (the others cannot matter); without, all (the
/// brute force).
fn free<F: Exact>(scene: &Scene, reach: Option<&Reach>, s0: &[F; 3], s1: &[F; 3]) -> bool {
    let two = F::from_i64(2);
    let half = two.inv().expect("2 != 0");
    let enclose = |x: &[F; 3]| [0, 1, 2].map(|k| x[k].interval());
    let (e0, e1) = (enclose(s0), enclose(s1));
    let polygons: Vec<PolygonId> = match reach {
        Some(r) => r.polygons_meeting(&e0, &e1),
        None => (0..scene.polygons.len()).collect(),
    };
    // with the trees, the polygons' planes in intervals first (not in the exact mode)
    let filtering = reach.filter(|_| filter::arithmetic() != filter::Arithmetic::Exact);
    // Parameters of contacts along the segment (0 and 1 included).
    let mut cuts: Vec<F> = vec![F::zero(), F::one()];
    for p in polygons {
        if let Some(r) = filtering {
            let (v0, v1) = (r.plane_value(p, &e0), r.plane_value(p, &e1));
            match (v0.sign().and_then(strict), v1.sign().and_then(strict)) {
                // both ends strictly on one side: the exact test below skips it too
                (Some(a), Some(b)) if a == b => {
                    filter::record(filter::Pred::Facing, true);
                    continue;
                }
                // strictly on opposite sides: a proper crossing, perhaps located in intervals
                (Some(_), Some(_)) => {
                    let at = (v0 - v1).inv().map(|w| {
                        let s = v0 * w;
                        std::array::from_fn(|k| e0[k] + s * (e1[k] - e0[k]))
                    });
                    match at.and_then(|h| r.locate(scene, p, &h)) {
                        Some(true) => {
                            filter::record(filter::Pred::Facing, true);
                            return false;
                        }
                        Some(false) => {
                            filter::record(filter::Pred::Facing, true);
                            continue;
                        }
                        None => {}
                    }
                }
                _ => {}
            }
            filter::record(filter::Pred::Facing, false);
        }
        let v0 = plane_value(scene, p, s0);
        let v1 = plane_value(scene, p, s1);
        let (a, b) = (v0.exact_sign(), v1.exact_sign());
        if a == Sign::Zero && b == Sign::Zero {
            in_plane_cuts(scene, p, s0, s1, &mut cuts);
            continue;
        }
        if a == Sign::Zero || b == Sign::Zero || a == b {
            continue;
        }
        let s = v0.clone() * (v0 - v1).inv().expect("opposite signs");
        let h = lerp(s0, s1, &s);
        match in_polygon(scene, p, &h) {
            Where::Inside => return false,
            Where::Boundary => cuts.push(s),
            Where::Outside => {}
        }
    }
    cuts.sort_by(|x, y| x.cmp_exact(y));
    for w in cuts.windows(2) {
        if w[0].cmp_exact(&w[1]) == Ordering::Equal {
            continue;
        }
        let m = lerp(s0, s1, &((w[0].clone() + w[1].clone()) * half.clone()));
        let solids: Vec<usize> = match reach {
            Some(r) => r.solids_meeting(&enclose(&m)),
            None => (0..scene.solids.len()).collect(),
        };
        if solids.iter().any(|&s| inside_solid(scene, reach, s, &m)) {
            return false;
        }
    }
    true
}

/// Parameter along the line through `p` with direction `w` where it meets the line `(d, m)`
/// (`(p + s w) × d = m`), if they meet at one affine point.
fn meet_param<F: Exact>(p: &[F; 3], w: &[F; 3], d: &[F; 3], m: &[F; 3]) -> Option<F> {
    let wd = vec3::cross(w, d);
    let k = (0..3).find(|&k| !wd[k].is_zero())?;
    let pd = vec3::cross(p, d);
    let num = m[k].clone() - pd[k].clone();
    let s = num * wd[k].inv()?;
    // Check all three components (the lines must really meet).
    let x = [0, 1, 2].map(|c| p[c].clone() + s.clone() * w[c].clone());
    let r = vec3::cross(&x, d);
    (0..3)
        .all(|c| (r[c].clone() - m[c].clone()).is_zero())
        .then_some(s)
}

fn in_unit<F: Exact>(s: &F) -> bool {
    s.exact_sign() != Sign::Negative && s.cmp_exact(&F::one()) != Ordering::Greater
}

/// Checks a critical line `(d, m)` through `L(t)`: it meets every generator (given as points
/// or segments) on one side of `L(t)` — all ahead along `d` or all behind (a stabber's
/// direction has no preferred orientation) — and the segment to the farthest is free.
fn real_event<F: Exact>(
    scene: &Scene,
    reach: Option<&Reach>,
    light: &[F; 3],
    d: &[F; 3],
    contacts: &[[F; 3]],
) -> bool {
    let lams: Vec<F> = contacts
        .iter()
        .map(|c| vec3::dot(&vec3::sub(c, light), d))
        .collect();
    let Some(side) = lams.first().map(|l| l.exact_sign()) else {
        return false;
    };
    if side == Sign::Zero || lams.iter().any(|l| l.exact_sign() != side) {
        return false;
    }
    let mut far: Option<(&F, &[F; 3])> = None;
    for (lam, c) in lams.iter().zip(contacts) {
        // the farthest contact: the largest |λ|, all λ of one sign
        let farther = far.as_ref().is_none_or(|(f, _)| {
            let o = lam.cmp_exact(f);
            if side == Sign::Positive {
                o == Ordering::Greater
            } else {
                o == Ordering::Less
            }
        });
        if farther {
            far = Some((lam, c));
        }
    }
    match far {
        Some((_, f)) => free(scene, reach, light, f),
        None => false,
    }
}

/// A visibility map's signature, `None` when the map could not be built.
pub(super) type MapSignature = Option<Vec<(Vec<EdgeId>, VertexKind, VertexKind, Label, Label)>>;

/// The light `L(t) = a + t u`, `u = b − a`.
pub(super) struct LightSeg {
    pub(super) a: [Q; 3],
    pub(super) b: [Q; 3],
    pub(super) u: [Q; 3],
    /// Enclosures of `a` and `u` (the EEE candidates' interval filters).
    enc: [[Interval; 3]; 2],
}

impl LightSeg {
    pub(super) fn new(a: &Point3<Q>, b: &Point3<Q>) -> LightSeg {
        let (a, b) = (a.coords().clone(), b.coords().clone());
        let u = vec3::sub(&b, &a);
        let enc = [&a, &u].map(|p| p.each_ref().map(Interval::enclosing));
        LightSeg { a, b, u, enc }
    }
    /// The light point `L(t)`.
    pub(super) fn at(&self, t: &Q) -> [Q; 3] {
        [0, 1, 2].map(|k| self.a[k].clone() + t.clone() * self.u[k].clone())
    }
    /// The signature of the visibility map from `L(t)` (`None` if it cannot be built),
    /// counted in `st.maps`.
    pub(super) fn signature_at(
        &self,
        scene: &Scene,
        t: &Q,
        st: &mut CriticalStats,
    ) -> MapSignature {
        st.maps += 1;
        VisibilityMap::build(scene, &self.at(t))
            .ok()
            .map(|m| m.signature())
    }
    fn on_light(&self, x: &[Q; 3]) -> bool {
        vec3::cross(&vec3::sub(x, &self.a), &self.u)
            .iter()
            .all(|c| c.is_zero())
    }
    fn touches(&self, scene: &Scene, e: EdgeId) -> bool {
        let ed = &scene.edges[e];
        self.on_light(scene.vertices[ed.a].coords()) || self.on_light(scene.vertices[ed.b].coords())
    }
}

/// The face critical points: every polygon plane the light crosses at one parameter of `[0, 1]`
/// (a light lying in a plane is counted as degenerate).
pub(super) fn face_points(
    scene: &Scene,
    l: &LightSeg,
    st: &mut CriticalStats,
) -> Vec<CriticalPoint> {
    let mut out = Vec::new();
    for (p, poly) in scene.polygons.iter().enumerate() {
        let nu = vec3::dot(&poly.normal, &l.u);
        let va = poly.offset.clone() - vec3::dot(&poly.normal, &l.a);
        if nu.is_zero() {
            if va.is_zero() {
                st.degenerate += 1; // the light lies in the polygon's plane
            }
            continue;
        }
        let t = va / nu;
        if in_unit(&t) {
            out.push(CriticalPoint {
                t: Surd::rational(t),
                kind: CriticalKind::Face { polygon: p },
                changes_map: false,
            });
        }
    }
    out
}

/// The EV candidate of vertex `v` and edge `e`: the parameter where the light meets their
/// plane, kept when the critical line meets the edge within its extent and passes the
/// necessary conditions of [`real_event`].
pub(super) fn ev_candidate(
    scene: &Scene,
    l: &LightSeg,
    reach: Option<&Reach>,
    v: VertexId,
    e: EdgeId,
    st: &mut CriticalStats,
) -> Option<CriticalPoint> {
    let ed = &scene.edges[e];
    let x = scene.vertices[v].coords();
    if ed.a == v || ed.b == v || l.on_light(x) {
        return None;
    }
    let (p, q) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
    let n = vec3::cross(&vec3::sub(p, x), &vec3::sub(q, x));
    if n.iter().all(|c| c.is_zero()) {
        return None; // v on the edge's line
    }
    let nu = vec3::dot(&n, &l.u);
    let num = vec3::dot(&n, &vec3::sub(x, &l.a));
    if nu.is_zero() {
        if num.is_zero() {
            st.degenerate += 1; // the light in the plane of v and e
        }
        return None;
    }
    let t = num / nu;
    if !in_unit(&t) {
        return None;
    }
    st.ev_candidates += 1;
    let lt = [0, 1, 2].map(|k| l.a[k].clone() + t.clone() * l.u[k].clone());
    let d = vec3::sub(x, &lt);
    let m = vec3::cross(&lt, &d);
    let w = vec3::sub(q, p);
    let Some(s) = meet_param(p, &w, &d, &m) else {
        st.degenerate += 1; // the critical line is parallel to the edge
        return None;
    };
    if !in_unit(&s) {
        return None;
    }
    let hit = [0, 1, 2].map(|k| p[k].clone() + s.clone() * w[k].clone());
    real_event::<Q>(scene, reach, &lt, &d, &[x.clone(), hit]).then_some(CriticalPoint {
        t: Surd::rational(t),
        kind: CriticalKind::Ev { vertex: v, edge: e },
        changes_map: false,
    })
}

/// The EV candidates of every vertex–edge pair of the scene.
pub(super) fn ev_points(scene: &Scene, l: &LightSeg, st: &mut CriticalStats) -> Vec<CriticalPoint> {
    let mut out = Vec::new();
    for v in 0..scene.vertices.len() {
        for e in 0..scene.edges.len() {
            out.extend(ev_candidate(scene, l, None, v, e, st));
        }
    }
    out
}

/// The EV candidates of the vertex–edge pairs that `reach` keeps (`Reach::ev_edges`): the
/// same points as [`ev_points`], the others having none.
pub(super) fn ev_points_reached(
    scene: &Scene,
    l: &LightSeg,
    reach: &Reach,
    st: &mut CriticalStats,
) -> Vec<CriticalPoint> {
    let mut out = Vec::new();
    for v in 0..scene.vertices.len() {
        for e in reach.ev_edges(v) {
            out.extend(ev_candidate(scene, l, Some(reach), v, e, st));
        }
    }
    out
}

/// The EEE candidates of three edges (sorted): the parameters where the light point sees
/// them along one line ([`aligned_parameters`]), kept when that line meets each edge within
/// its extent and passes [`real_event`]. Edges sharing a vertex (EV events of that vertex) or
/// touching the light give none.
pub(super) fn eee_candidates(
    scene: &Scene,
    l: &LightSeg,
    reach: Option<&Reach>,
    es: [EdgeId; 3],
    st: &mut CriticalStats,
) -> Vec<CriticalPoint> {
    let mut out = Vec::new();
    let mut vs: Vec<VertexId> = es
        .iter()
        .flat_map(|&e| [scene.edges[e].a, scene.edges[e].b])
        .collect();
    vs.sort_unstable();
    vs.dedup();
    if vs.len() < 6 || es.iter().any(|&e| l.touches(scene, e)) {
        return out;
    }
    let ends = |e: EdgeId| {
        let ed = &scene.edges[e];
        [scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords()]
    };
    st.stabbers += 1;
    if filter::arithmetic() != filter::Arithmetic::Exact && no_root_in_unit(scene, l, es) {
        filter::record(filter::Pred::Stab, true);
        return out;
    }
    let ts = match aligned_parameters(&l.a, &l.b, [ends(es[0]), ends(es[1]), ends(es[2])]) {
        Aligned::Finite(ts) => ts,
        Aligned::Everywhere => {
            st.degenerate += 1;
            return out;
        }
    };
    let a_s = lift::<Surd<Q>>(&l.a);
    let u_s = lift::<Surd<Q>>(&l.u);
    for t in ts {
        if !in_unit(&t) {
            continue;
        }
        if filter::arithmetic() != filter::Arithmetic::Exact && misses_an_edge(scene, l, es, &t) {
            filter::record(filter::Pred::Stab, true);
            st.eee_candidates += 1; // a line exists (its direction is proven nonzero)
            continue;
        }
        filter::record(filter::Pred::Stab, false);
        let lp = [0, 1, 2].map(|k| a_s[k].clone() + t.clone() * u_s[k].clone());
        // the planes through L(t) and each edge share a line: its direction
        let normals = es.map(|e| {
            let [p, q] = ends(e);
            let (p, q) = (lift::<Surd<Q>>(p), lift::<Surd<Q>>(q));
            vec3::cross(&vec3::sub(&p, &lp), &vec3::sub(&q, &lp))
        });
        let Some(d) = [(1, 2), (0, 2), (0, 1)]
            .iter()
            .map(|&(i, j)| vec3::cross(&normals[i], &normals[j]))
            .find(|d| d.iter().any(|c| !c.is_zero()))
        else {
            st.degenerate += 1; // the light point and the three edges coplanar
            continue;
        };
        let m = vec3::cross(&lp, &d);
        st.eee_candidates += 1;
        let mut contacts = Vec::new();
        let mut ok = true;
        for &e in &es {
            let [p, q] = ends(e);
            let (p, q) = (lift::<Surd<Q>>(p), lift::<Surd<Q>>(q));
            let w = vec3::sub(&q, &p);
            match meet_param(&p, &w, &d, &m) {
                Some(s) if in_unit(&s) => contacts.push(lerp(&p, &q, &s)),
                _ => {
                    ok = false;
                    break;
                }
            }
        }
        if ok && real_event(scene, reach, &lp, &d, &contacts) {
            out.push(CriticalPoint {
                t,
                kind: CriticalKind::Eee { edges: es },
                changes_map: false,
            });
        }
    }
    out
}

/// Whether interval arithmetic proves that the polynomial whose roots are the
/// [`aligned_parameters`] of the three edges' lines has none in `[0, 1]` and is not
/// identically zero: its coefficients (formed as there, in intervals) in the Bernstein basis
/// of `[0, 1]` are all of one strict sign. Then no `t` of `[0, 1]` gives a candidate.
fn no_root_in_unit(scene: &Scene, l: &LightSeg, es: [EdgeId; 3]) -> bool {
    let [a, u] = l.enc;
    // n_i(t) = A_i + t B_i, the normal of the plane through L(t) and edge i
    let ab = es.map(|e| {
        let ed = &scene.edges[e];
        let (p, q) = (
            scene.vertices[ed.a].enclose(),
            scene.vertices[ed.b].enclose(),
        );
        let (pa, qa) = (vec3::sub(&p, &a), vec3::sub(&q, &a));
        (vec3::cross(&pa, &qa), vec3::cross(&u, &vec3::sub(&p, &q)))
    });
    let det =
        |x: &[Interval; 3], y: &[Interval; 3], z: &[Interval; 3]| vec3::dot(x, &vec3::cross(y, z));
    let ([a1, b1], [a2, b2], [a3, b3]) = (
        [&ab[0].0, &ab[0].1],
        [&ab[1].0, &ab[1].1],
        [&ab[2].0, &ab[2].1],
    );
    let c0 = det(a1, a2, a3);
    let c1 = det(b1, a2, a3) + det(a1, b2, a3) + det(a1, a2, b3);
    let c2 = det(b1, b2, a3) + det(b1, a2, b3) + det(a1, b2, b3);
    let half = Interval::point(0.5);
    let bern = [c0, c0 + c1 * half, c0 + c1 + c2];
    match bern[0].sign() {
        Some(s) if s != Sign::Zero => bern.iter().all(|b| b.sign() == Some(s)),
        _ => false,
    }
}

/// Whether interval arithmetic proves that the line through `L(t)` meeting the lines of the
/// three edges `es` (`t` a root of their [`aligned_parameters`]) misses one of the edges: its
/// direction is proven nonzero and its meeting parameter along some edge proven outside
/// `[0, 1]`. Then [`eee_candidates`]' exact test rejects `t` too: at such a root the planes
/// through `L(t)` and each edge share one line, so every nonzero cross product of two of their
/// normals is its direction (the scale changes nothing below), and where the line meets an
/// edge's line the meeting parameter is the same from every component that does not vanish.
/// `false` when the intervals prove nothing: the exact test decides (always, in the
/// [`Exact`](filter::Arithmetic::Exact) mode).
fn misses_an_edge(scene: &Scene, l: &LightSeg, es: [EdgeId; 3], t: &Surd<Q>) -> bool {
    let ([a, u], ti) = (l.enc, t.enclose());
    let lp = [0, 1, 2].map(|k| a[k] + ti * u[k]);
    let ends = |e: EdgeId| {
        let ed = &scene.edges[e];
        [
            scene.vertices[ed.a].enclose(),
            scene.vertices[ed.b].enclose(),
        ]
    };
    let normals = es.map(|e| {
        let [p, q] = ends(e);
        vec3::cross(&vec3::sub(&p, &lp), &vec3::sub(&q, &lp))
    });
    let nonzero = |v: &[Interval; 3]| v.iter().any(|c| c.sign().is_some_and(|s| s != Sign::Zero));
    let Some(d) = [(1, 2), (0, 2), (0, 1)]
        .iter()
        .map(|&(i, j)| vec3::cross(&normals[i], &normals[j]))
        .find(nonzero)
    else {
        return false;
    };
    let m = vec3::cross(&lp, &d);
    es.iter().any(|&e| {
        let [p, q] = ends(e);
        let w = vec3::sub(&q, &p);
        let wd = vec3::cross(&w, &d);
        let pd = vec3::cross(&p, &d);
        // s = num / den along p -> q, from a component where den is proven nonzero
        (0..3).any(|k| {
            let Some(den) = wd[k].sign().filter(|&s| s != Sign::Zero) else {
                return false;
            };
            let num = m[k] - pd[k];
            let below = num.sign().is_some_and(|s| s == den.times(Sign::Negative)); // s < 0
            let above = (num - wd[k]).sign().is_some_and(|s| s == den); // s > 1
            below || above
        })
    })
}

/// Sorts critical points by exact parameter, ties by generators, and drops repeats.
pub(super) fn sort_points(out: &mut Vec<CriticalPoint>) {
    out.sort_by(|x, y| cmp_surds(&x.t, &y.t).then_with(|| x.kind.cmp(&y.kind)));
    out.dedup_by(|x, y| cmp_surds(&x.t, &y.t) == Ordering::Equal && x.kind == y.kind);
}

/// All critical points of the light segment `a b` in the scene, sorted by exact parameter
/// (ties by generators), by brute force over vertex–edge pairs, edge triples and polygons
/// (`O(V·E·P + E³·P)`: small scenes, and the oracle of the sweep
/// [`critical_points_sweep`](super::critical_points_sweep)). The segment must not pass
/// through a solid's interior — scene validation guarantees it for the scene's lights.
pub fn critical_points(
    scene: &Scene,
    a: &Point3<Q>,
    b: &Point3<Q>,
) -> (Vec<CriticalPoint>, CriticalStats) {
    let mut st = CriticalStats::default();
    let l = LightSeg::new(a, b);
    let mut out = face_points(scene, &l, &mut st);
    out.extend(ev_points(scene, &l, &mut st));
    let ne = scene.edges.len();
    for e1 in 0..ne {
        if l.touches(scene, e1) {
            continue;
        }
        for e2 in e1 + 1..ne {
            if l.touches(scene, e2) {
                continue;
            }
            for e3 in e2 + 1..ne {
                out.extend(eee_candidates(scene, &l, None, [e1, e2, e3], &mut st));
            }
        }
    }
    sort_points(&mut out);
    let out = validate_by_maps(scene, &l, out, &mut st);
    (out, st)
}

/// Keeps the EV and EEE candidates across which the labelled visibility map changes (the
/// definition of a visibility event), comparing exact map signatures at rational parameters
/// strictly between consecutive candidate parameters; face critical points are all kept,
/// flagged. One map per interval: candidates form a superset of the events, so maps inside an
/// interval are all the same.
fn validate_by_maps(
    scene: &Scene,
    l: &LightSeg,
    cps: Vec<CriticalPoint>,
    st: &mut CriticalStats,
) -> Vec<CriticalPoint> {
    let zero = Surd::rational(Q::from_i64_exact(0));
    let one = Surd::rational(Q::from_i64_exact(1));
    let sig = |t: &Q, st: &mut CriticalStats| l.signature_at(scene, t, st);
    // Distinct parameters, in order.
    let mut ts: Vec<Surd<Q>> = Vec::new();
    for c in &cps {
        if ts
            .last()
            .is_none_or(|t| cmp_surds(t, &c.t) != Ordering::Equal)
        {
            ts.push(c.t.clone());
        }
    }
    // Signature of every open interval between consecutive parameters (0 and 1 included).
    let mut bounds = vec![zero.clone()];
    bounds.extend(
        ts.iter()
            .filter(|t| {
                cmp_surds(t, &zero) == Ordering::Greater && cmp_surds(t, &one) == Ordering::Less
            })
            .cloned(),
    );
    bounds.push(one.clone());
    let inner: Vec<_> = bounds
        .windows(2)
        .map(|w| sig(&rational_between(&w[0], &w[1]), st))
        .collect();
    let changes = |t: &Surd<Q>, st: &mut CriticalStats| -> bool {
        if cmp_surds(t, &zero) == Ordering::Equal {
            return sig(&Q::from_i64_exact(0), st) != inner[0];
        }
        if cmp_surds(t, &one) == Ordering::Equal {
            return sig(&Q::from_i64_exact(1), st) != inner[inner.len() - 1];
        }
        let i = bounds
            .iter()
            .position(|x| cmp_surds(x, t) == Ordering::Equal)
            .expect("a bound");
        inner[i - 1] != inner[i]
    };
    keep_changes(cps, st, changes)
}

/// Keeps the face critical points (flagged) and the EV and EEE candidates at parameters
/// where `changes` says the map changes; the others are counted in `st.no_change`.
/// `changes` is asked once per distinct parameter (`cps` is sorted).
pub(super) fn keep_changes(
    cps: Vec<CriticalPoint>,
    st: &mut CriticalStats,
    mut changes: impl FnMut(&Surd<Q>, &mut CriticalStats) -> bool,
) -> Vec<CriticalPoint> {
    let mut out = Vec::with_capacity(cps.len());
    let mut memo: Option<(Surd<Q>, bool)> = None;
    for mut c in cps {
        let ch = match &memo {
            Some((t, v)) if cmp_surds(t, &c.t) == Ordering::Equal => *v,
            _ => {
                let v = changes(&c.t, st);
                memo = Some((c.t.clone(), v));
                v
            }
        };
        c.changes_map = ch;
        match c.kind {
            CriticalKind::Face { .. } => out.push(c),
            _ if ch => out.push(c),
            _ => st.no_change += 1,
        }
    }
    out
}

/// A rational strictly between two exact parameters `lo < hi`: the simplest one
/// ([`simplest_between`](crate::num::simplest_between): least denominator) strictly between
/// the inner ends of their enclosures when those ends are apart, else a bisection from the
/// outer ends. The light points, maps and sample points formed at it inherit its size: a
/// parameter like `2/5` where a midpoint of the enclosures' doubles has 50-bit terms.
///
/// ```
/// use penumbra::num::{RationalBackend, Surd, Q};
/// use penumbra::visibility::rational_between;
/// let s = |n| Surd::new(Q::from_i64_exact(0), Q::from_i64_exact(1), Q::from_i64_exact(n));
/// let r = |n, d| Surd::rational(Q::from_ratio(n, d));
/// // 1.414… < 3/2 < 1.732…: no rational with denominator 1 lies between
/// assert_eq!(rational_between(&s(2), &s(3)), Q::from_ratio(3, 2));
/// // between 1/3 (its enclosure's upper end lies just above it) and 1/2
/// assert_eq!(rational_between(&r(1, 3), &r(1, 2)), Q::from_ratio(2, 5));
/// ```
pub fn rational_between(lo: &Surd<Q>, hi: &Surd<Q>) -> Q {
    assert_eq!(cmp_surds(lo, hi), Ordering::Less, "lo < hi");
    let (lo_iv, hi_iv) = (lo.enclose(), hi.enclose());
    if let (Some(x), Some(y)) = (Q::from_f64_exact(lo_iv.hi()), Q::from_f64_exact(hi_iv.lo())) {
        if x < y {
            return crate::num::simplest_between(&x, &y);
        }
    }
    let (mut x, mut y) = (
        Q::from_f64_exact(lo_iv.lo()).unwrap_or_else(|| Q::from_i64_exact(-1)),
        Q::from_f64_exact(hi_iv.hi()).unwrap_or_else(|| Q::from_i64_exact(2)),
    );
    let two = Q::from_i64_exact(2);
    // Exactly, x <= lo < hi <= y throughout and y - x halves at each step, so the midpoint
    // falls strictly between lo and hi within log2((y - x) / (hi - lo)) steps. Plain f64
    // comparisons can keep it from ever doing so (two adjacent doubles), hence the budget:
    // far more steps than the double range needs.
    let mut budget = filter::StepBudget::new("the bisection between two critical points", 4096);
    loop {
        budget.step();
        let m = (x.clone() + y.clone()) / two.clone();
        let ms = Surd::rational(m.clone());
        if cmp_surds(&ms, lo) != Ordering::Greater {
            x = m;
        } else if cmp_surds(&ms, hi) != Ordering::Less {
            y = m;
        } else {
            return m;
        }
    }
}

#[cfg(all(test, feature = "proptest"))]
mod tests {
    use super::*;
    use crate::generators;
    use proptest::strategy::{Strategy, ValueTree};
    use proptest::test_runner::TestRunner;

    /// Whether the segments between the scene's vertices (many through solids' interiors,
    /// along faces and edges, through other vertices) and from them to points above are free:
    /// with the trees and their interval filters, as the exact brute force without trees
    /// says; returns (free, blocked) and the decisions the filters took.
    fn check(scene: &Scene) -> (usize, usize, u64) {
        let (a, b) = (Point3::from_i64(-3, -2, 9), Point3::from_i64(4, 3, 9));
        let reach = Reach::new(scene, &LightSeg::new(&a, &b));
        let above = [[1, 1, 7], [-2, 3, 6], [3, -1, 5]]
            .map(|[x, y, z]| [x, y, z].map(|c| Q::from_ratio(3 * c + 1, 3)));
        let pts: Vec<[Q; 3]> = scene.vertices.iter().map(|v| v.coords().clone()).collect();
        let before = filter::snapshot().filtered(filter::Pred::Facing);
        let (mut open, mut blocked) = (0, 0);
        for (i, p) in pts.iter().enumerate() {
            for q in pts[i + 1..].iter().step_by(3).chain(&above) {
                let fast = free(scene, Some(&reach), p, q);
                let exact = filter::with_arithmetic(filter::Arithmetic::Exact, || {
                    free::<Q>(scene, None, p, q)
                });
                assert_eq!(fast, exact, "{p:?} -> {q:?}");
                if fast {
                    open += 1
                } else {
                    blocked += 1
                }
            }
        }
        (
            open,
            blocked,
            filter::snapshot().filtered(filter::Pred::Facing) - before,
        )
    }

    #[test]
    fn free_segments_filtered_are_the_exact_ones() {
        let mut runner = TestRunner::deterministic();
        let (mut open, mut blocked, mut decided) = (0, 0, 0);
        for k in 0..6 {
            let scene = if k % 2 == 0 {
                generators::grid_boxes()
                    .new_tree(&mut runner)
                    .unwrap()
                    .current()
            } else {
                generators::generic_families()
                    .new_tree(&mut runner)
                    .unwrap()
                    .current()
            };
            let (o, b, d) = check(&scene);
            (open, blocked, decided) = (open + o, blocked + b, decided + d);
        }
        assert!(
            open > 50 && blocked > 50 && decided > 500,
            "{open} free, {blocked} blocked, {decided} decided"
        );
    }
}
