//! What part of an area light a point sees: the exact visible region of the light polygon, as
//! polygons with holes whose every edge names what delimits it, and the exact visible fraction.
//!
//! The 2D analogue of [`super::visible_parts`], computed the same way, polygon by polygon,
//! clipping first and projecting after. Light points `l` hidden from `x` by a polygon `P` are
//! those whose segment `x l` crosses `P` strictly between its ends: the central projection
//! from `x` onto the light's plane `Π` of the part of `P` strictly between `x` and `Π`. That
//! part is cut out of `P` by the pyramid with apex `x` over a box `B` of `Π` holding the light
//! (four side planes through `x`, and `Π` itself; Sutherland–Hodgman, each output edge
//! remembering the edge of `P` or the plane it lies on), so that its projection is a bounded
//! polygon of `Π` whose winding number is ±1 on the hidden points of `B` and 0 elsewhere.
//! Polygons whose plane contains `x` hide nothing, except that a point on the surface of a
//! closed solid does not see through the solid (the light points behind every face of the
//! solid through `x`), and the receiver sees nothing strictly behind its own plane; both are
//! half-planes of `Π` cut to `B`.
//!
//! All of it is read in one chart of `Π` (the coordinate of `Π`'s dominant normal axis
//! dropped: an affine bijection, so ratios of areas are kept): the exact segment
//! [`Arrangement`] of the light's edges and the hidden polygons' edges; a face is visible
//! when its exact sample point lies inside the light and in no hidden polygon (winding
//! numbers); the boundary of the union of the visible faces, traced with the visible side on
//! the left, gives the rings — outer boundaries counter-clockwise about the light's normal,
//! holes clockwise; where the region touches itself at a vertex a ring may pass through the
//! vertex twice — and each boundary edge's delimiter comes from the segments covering it. The
//! light emits on the side of its counter-clockwise normal: a point behind its plane, or in
//! it, sees nothing.
//!
//! Occluders are open, as for linear lights: a line of sight that only grazes a polygon's
//! boundary is not blocked.

use super::linear::lerp_q;
use crate::arrangement::{cmp_points, Arrangement};
use crate::kernel::{
    dominant_axis, drop_axis, lift_to_plane, newell_normal, orient2d, signed_area2, vec3, Point2,
    Point3,
};
use crate::num::filter::{record_many, Pred};
use crate::num::{
    primitive_multiple, simplest_between, ExactRing, Interval, RationalBackend, Ring, Sign, Q,
};
use crate::scene::{EdgeId, Polygon, PolygonId, Scene};
use std::cmp::Ordering;

/// What bounds the visible region of an area light, seen from a point, along one edge.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum AreaDelimiter {
    /// Edge `k` of the light polygon (from its vertex `k` to vertex `k + 1`).
    LightEdge(usize),
    /// Occluder edges whose shadow from the point, cast onto the light's plane, runs along
    /// the edge (several when they cast onto one line there).
    Edges(Vec<EdgeId>),
    /// The plane of this polygon meets the light's plane there: the receiver's own plane or
    /// a face of a solid the point lies on (the light goes behind it), or an occluder
    /// crossing the light's plane.
    Plane(PolygonId),
}

/// A closed boundary ring of a visible region: `points[i]` to `points[i + 1]` (cyclically) is
/// delimited by `delimiters[i]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VisibleRing {
    /// The ring's corners, in the light's plane.
    pub points: Vec<[Q; 3]>,
    /// What delimits each edge.
    pub delimiters: Vec<AreaDelimiter>,
}

/// One connected visible region of an area light: its outer ring (counter-clockwise about the
/// light's normal) and its holes (clockwise).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VisiblePolygon {
    /// The outer boundary.
    pub outer: VisibleRing,
    /// The holes.
    pub holes: Vec<VisibleRing>,
}

/// What a point sees of an area light ([`visible_region`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AreaView {
    /// The visible regions (empty in the umbra).
    pub polygons: Vec<VisiblePolygon>,
    /// The visible area over the light's area, exact.
    pub fraction: Q,
}

/// Where a segment of the chart comes from.
#[derive(Clone, Debug)]
enum Source {
    Light(usize),
    Edge(EdgeId),
    Plane(PolygonId),
    /// A side of the box `B` (or of the pyramid over it): outside the light, never a
    /// delimiter.
    Clip,
}

/// A ring of points with the source of each edge (`i` to `i + 1`).
type Loop<P> = Vec<(P, Source)>;

/// The light's plane `n · y = c` read in the chart dropping axis `k`.
struct Chart {
    n: [Q; 3],
    c: Q,
    k: usize,
}

impl Chart {
    fn down(&self, p: &[Q; 3]) -> Point2<Q> {
        drop_axis(p, self.k)
    }
    fn up(&self, p: &Point2<Q>) -> [Q; 3] {
        lift_to_plane(p, self.k, &self.n, &self.c)
    }
}

/// Sutherland–Hodgman: the part of `ring` where `value > 0`; edges along the cut get `cut`.
/// Consecutive repeated points (zero-length edges) are dropped.
fn clip<P: Clone + PartialEq>(
    ring: Loop<P>,
    value: impl Fn(&P) -> Q,
    lerp: impl Fn(&P, &P, &Q) -> P,
    cut: &Source,
) -> Loop<P> {
    let vals: Vec<Q> = ring.iter().map(|(p, _)| value(p)).collect();
    if vals.iter().all(|v| v.exact_sign() == Sign::Positive) {
        return ring;
    }
    let n = ring.len();
    let mut out: Loop<P> = Vec::new();
    for i in 0..n {
        let j = (i + 1) % n;
        let (inside_i, inside_j) = (
            vals[i].exact_sign() == Sign::Positive,
            vals[j].exact_sign() == Sign::Positive,
        );
        let crossing = || {
            let t = vals[i].clone() / (vals[i].clone() - vals[j].clone());
            lerp(&ring[i].0, &ring[j].0, &t)
        };
        if inside_i {
            out.push(ring[i].clone());
            if !inside_j {
                out.push((crossing(), cut.clone()));
            }
        } else if inside_j {
            out.push((crossing(), ring[i].1.clone()));
        }
    }
    dedup_ring(out)
}

/// Drops a point equal to its successor (the zero-length edge goes, the successor's stays).
fn dedup_ring<P: PartialEq>(mut ring: Loop<P>) -> Loop<P> {
    let mut i = 0;
    while ring.len() > 1 && i < ring.len() {
        let j = (i + 1) % ring.len();
        if ring[i].0 == ring[j].0 {
            ring.remove(i);
        } else {
            i += 1;
        }
    }
    ring
}

/// `a + t (b − a)` in the plane.
pub(super) fn lerp2(a: &Point2<Q>, b: &Point2<Q>, t: &Q) -> Point2<Q> {
    let (a, b) = (a.coords(), b.coords());
    Point2::new([0, 1].map(|k| a[k].clone() + t.clone() * (b[k].clone() - a[k].clone())))
}

/// Whether interval arithmetic proves `value <= 0` at every vertex of `p` (`value(y) =
/// m · y − d` enclosed by `m_iv`, `d_iv`): all of `p` outside an open half-space.
fn proven_outside(scene: &Scene, p: &Polygon, m_iv: &[Interval; 3], d_iv: Interval) -> bool {
    p.vertices.iter().all(|&v| {
        let y = scene.vertices[v].enclose();
        (vec3::dot(m_iv, &y) - d_iv).hi() <= 0.0
    })
}

/// The corners of the chart box `[lo, hi]`, counter-clockwise from `lo`.
fn box_corners(lo: &[Q; 2], hi: &[Q; 2]) -> [Point2<Q>; 4] {
    let corner = |u: &Q, v: &Q| Point2::new([u.clone(), v.clone()]);
    [
        corner(&lo[0], &lo[1]),
        corner(&hi[0], &lo[1]),
        corner(&hi[0], &hi[1]),
        corner(&lo[0], &hi[1]),
    ]
}

/// The side planes `m · (y − x) > 0` inside of the pyramid from `x` over the chart box
/// `[lo, hi]` of the light's plane.
fn pyramid_sides(chart: &Chart, x: &[Q; 3], lo: &[Q; 2], hi: &[Q; 2]) -> Vec<[Q; 3]> {
    let b2 = box_corners(lo, hi);
    let b3 = b2.each_ref().map(|p| chart.up(p));
    let centre = chart.up(&lerp2(&b2[0], &b2[2], &Q::from_ratio(1, 2)));
    (0..4)
        .map(|i| {
            let m = primitive_multiple(&vec3::cross(
                &vec3::sub(&b3[i], x),
                &vec3::sub(&b3[(i + 1) % 4], x),
            ));
            if vec3::dot(&m, &vec3::sub(&centre, x)).exact_sign() == Sign::Negative {
                m.map(|v| Q::zero() - v)
            } else {
                m
            }
        })
        .collect()
}

/// The winding numbers of the closed rings of `segments` (segment `i` on ring `ring_of[i]`,
/// running from its first point to its second) around every face of `arr`, their arrangement:
/// per face the rings winding around it, sorted, with their nonzero numbers. Found by walking
/// from the unbounded face (where every ring winds zero times) across edges: crossing a ring's
/// segment from its right to its left adds one. Exact, and the same as the winding number at a
/// point inside the face, with no point formed.
fn face_windings(
    arr: &Arrangement,
    segments: &[[Point2<Q>; 2]],
    ring_of: &[usize],
) -> Vec<Vec<(usize, i64)>> {
    // the arrangement's edges run from the lesser end to the greater
    let forward: Vec<bool> = segments
        .iter()
        .map(|s| cmp_points(&s[0], &s[1]) == Ordering::Less)
        .collect();
    // `w` (sorted by ring, nonzero numbers) with `k` added to ring `r`'s number
    fn add(w: &mut Vec<(usize, i64)>, r: usize, k: i64) {
        match w.binary_search_by_key(&r, |x| x.0) {
            Ok(i) if w[i].1 + k == 0 => {
                w.remove(i);
            }
            Ok(i) => w[i].1 += k,
            Err(i) => w.insert(i, (r, k)),
        }
    }
    // winding on an edge's left minus on its right, per ring
    let delta = |e: usize| -> Vec<(usize, i64)> {
        let mut d: Vec<(usize, i64)> = Vec::new();
        for &c in arr.edge_curves(e) {
            let c = c as usize;
            add(&mut d, ring_of[c], if forward[c] { 1 } else { -1 });
        }
        d
    };
    let shifted = |w: &[(usize, i64)], d: &[(usize, i64)], sign: i64| -> Vec<(usize, i64)> {
        let mut out = w.to_vec();
        for &(r, k) in d {
            add(&mut out, r, sign * k);
        }
        out
    };
    let mut winding: Vec<Option<Vec<(usize, i64)>>> = vec![None; arr.num_faces()];
    winding[0] = Some(Vec::new());
    let mut stack = vec![0];
    while let Some(f) = stack.pop() {
        let wf = winding[f].clone().expect("reached");
        for e in arr.face_edges(f) {
            let (l, r) = arr.edge_faces(e);
            if l == r {
                continue;
            }
            let (g, sign) = if l == f { (r, -1) } else { (l, 1) };
            if winding[g].is_none() {
                winding[g] = Some(shifted(&wf, &delta(e), sign));
                stack.push(g);
            }
        }
    }
    winding
        .into_iter()
        .map(|w| w.expect("every face is reached from the unbounded one"))
        .collect()
}

/// The visible region of the area light `light` (a simple planar polygon, emitting on the side
/// of its counter-clockwise normal) from the point `x` of polygon `receiver`: exact polygons
/// with holes and the delimiter of every edge, and the visible fraction of the light's area.
///
/// # Example
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::{RationalBackend, Q};
/// use penumbra::scene::Scene;
/// use penumbra::shadow::{visible_region, AreaDelimiter};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let mut b = Scene::builder();
/// b.add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)]);
/// // a blocker over x in [0, 2] at height 1
/// b.add_lamina(vec![p(0, -4, 1), p(2, -4, 1), p(2, 4, 1), p(0, 4, 1)]);
/// let scene = b.build().unwrap();
/// // a square light [-2, 2]² at height 2, facing down (clockwise seen from above)
/// let light = vec![p(-2, -2, 2), p(-2, 2, 2), p(2, 2, 2), p(2, -2, 2)];
/// let view = visible_region(&scene, 0, &[0, 0, 0].map(Q::from_i64_exact), &light);
/// // from the origin the blocker hides x in [0, 4] at height 2: the light's half x >= 0
/// assert_eq!(view.fraction, Q::from_ratio(1, 2));
/// assert_eq!(view.polygons.len(), 1);
/// let outer = &view.polygons[0].outer;
/// assert_eq!(outer.points.len(), 4);
/// assert_eq!(outer.delimiters.iter().filter(|d| matches!(d, AreaDelimiter::Edges(_))).count(), 1);
/// ```
pub fn visible_region(
    scene: &Scene,
    receiver: PolygonId,
    x: &[Q; 3],
    light: &[Point3<Q>],
) -> AreaView {
    let umbra = AreaView {
        polygons: Vec::new(),
        fraction: Q::zero(),
    };
    let refs: Vec<&Point3<Q>> = light.iter().collect();
    let n = primitive_multiple(&newell_normal(&refs));
    let c = vec3::dot(&n, light[0].coords());
    let dx = vec3::dot(&n, x) - c.clone();
    if dx.exact_sign() != Sign::Positive {
        return umbra; // behind the light, or in its plane
    }
    let r = &scene.polygons[receiver];
    if light
        .iter()
        .all(|l| r.signed_offset(l.coords()).exact_sign() != Sign::Positive)
    {
        return umbra; // the whole light behind (or in) the receiver's plane
    }
    let chart = Chart {
        k: dominant_axis(&n),
        n: n.clone(),
        c: c.clone(),
    };
    let lring: Vec<Point2<Q>> = light.iter().map(|l| chart.down(l.coords())).collect();
    let light_area2 = signed_area2(&lring);
    // B: the light's chart box, widened by its extent on every side (so B's sides lie
    // strictly outside the light)
    let (mut lo, mut hi) = (lring[0].coords().clone(), lring[0].coords().clone());
    for p in &lring {
        for a in 0..2 {
            if p.coords()[a] < lo[a] {
                lo[a] = p.coords()[a].clone();
            }
            if p.coords()[a] > hi[a] {
                hi[a] = p.coords()[a].clone();
            }
        }
    }
    // polygons proven outside the pyramid over the light's own chart box hide none of it
    let skip_planes = pyramid_sides(&chart, x, &lo, &hi);
    // (the simplest rationals within the extent: B's corners short, so its sides' planes)
    let w = (hi[0].clone() - lo[0].clone()).max(hi[1].clone() - lo[1].clone());
    let (lo, hi) = (
        lo.map(|v| simplest_between(&(v.clone() - w.clone()), &v)),
        hi.map(|v| simplest_between(&v, &(v.clone() + w.clone()))),
    );
    let b2 = box_corners(&lo, &hi);
    let box_ring = || -> Loop<Point2<Q>> { b2.iter().map(|p| (p.clone(), Source::Clip)).collect() };
    // the pyramid over B: side planes m · (y − x) > 0 inside
    let sides = pyramid_sides(&chart, x, &lo, &hi);
    // planes through x as intervals, `m · y − m · x > 0` inside, and the light's `n · y − c`:
    // the pyramid over the light's box for skipping polygons proven outside it, the pyramid
    // over B for skipping clips proven idle
    let x_iv = x.each_ref().map(Interval::enclosing);
    let through_x = |planes: &[[Q; 3]]| -> Vec<([Interval; 3], Interval)> {
        planes
            .iter()
            .map(|m| {
                let m_iv = m.each_ref().map(Interval::enclosing);
                let d = vec3::dot(&m_iv, &x_iv);
                (m_iv, d)
            })
            .collect()
    };
    let plane_iv = (
        n.each_ref().map(Interval::enclosing),
        Interval::enclosing(&c),
    );
    let mut filters = through_x(&skip_planes);
    filters.push(plane_iv);
    let side_ivs = through_x(&sides);

    let mut hidden: Vec<Loop<Point2<Q>>> = Vec::new();
    // strictly behind the receiver's plane
    let behind = clip(
        box_ring(),
        |u| Q::zero() - r.signed_offset(&chart.up(u)),
        lerp2,
        &Source::Plane(receiver),
    );
    hidden.push(behind);
    let mut holding: Vec<PolygonId> = vec![receiver];
    let mut touching: Vec<(usize, Vec<PolygonId>)> = Vec::new();
    for (pid, p) in scene.polygons.iter().enumerate() {
        // (a polygon through x is never skipped: it may be a face of a solid x lies on, whose
        // faces through x together decide which light points lie inside the solid from x)
        let hx = p.signed_offset(x);
        if !hx.is_zero() && filters.iter().any(|(m, d)| proven_outside(scene, p, m, *d)) {
            continue;
        }
        if hx.is_zero() {
            if super::backprojection::note_touching(scene, pid, x, &mut touching) {
                holding.push(pid);
            }
            continue;
        }
        let mut ring: Loop<[Q; 3]> = p
            .vertices
            .iter()
            .zip(&p.edges)
            .map(|(&v, &e)| (scene.vertices[v].coords().clone(), Source::Edge(e)))
            .collect();
        // a clip leaves the ring as it is when every corner is strictly inside: proven for
        // p's own corners in interval arithmetic, that clip is skipped (counted as orient3d
        // decisions: the side of a corner is the orientation of it and the plane's points)
        let corners = p.vertices.len() as u64;
        let mut own = true; // the ring is still p's own corners
        let inside = |(m, d): &([Interval; 3], Interval)| {
            let proven = p
                .vertices
                .iter()
                .all(|&v| (vec3::dot(m, &scene.vertices[v].enclose()) - *d).lo() > 0.0);
            if proven {
                record_many(Pred::Orient3d, corners, 0);
            }
            proven
        };
        for (m, iv) in sides.iter().zip(&side_ivs) {
            if own && inside(iv) {
                continue;
            }
            record_many(Pred::Orient3d, 0, ring.len() as u64);
            own = false;
            let mx = vec3::dot(m, x);
            ring = clip(
                ring,
                |y| vec3::dot(m, y) - mx.clone(),
                lerp_q,
                &Source::Clip,
            );
            if ring.len() < 3 {
                break;
            }
        }
        if ring.len() >= 3 && !(own && inside(&plane_iv)) {
            record_many(Pred::Orient3d, 0, ring.len() as u64);
            ring = clip(
                ring,
                |y| vec3::dot(&n, y) - c.clone(),
                lerp_q,
                &Source::Plane(pid),
            );
        }
        if ring.len() < 3 {
            continue;
        }
        // y ↦ x + (y − x) dx / (dx − dy), dy = n · y − c in [0, dx)
        let projected: Loop<Point2<Q>> = ring
            .into_iter()
            .map(|(y, s)| {
                let dy = vec3::dot(&n, &y) - c.clone();
                let f = dx.clone() / (dx.clone() - dy);
                let l = [0, 1, 2].map(|k| x[k].clone() + (y[k].clone() - x[k].clone()) * f.clone());
                (chart.down(&l), s)
            })
            .collect();
        hidden.push(dedup_ring(projected));
    }
    // into a solid's interior from x: the light points behind every face of it through x
    for (_, faces) in &touching {
        let mut ring = box_ring();
        for &f in faces {
            let pf = &scene.polygons[f];
            ring = clip(
                ring,
                |u| Q::zero() - pf.signed_offset(&chart.up(u)),
                lerp2,
                &Source::Plane(f),
            );
        }
        hidden.push(ring);
    }
    hidden.retain(|h| h.len() >= 3);

    // the arrangement of the light's edges and the hidden polygons' edges
    let mut segments: Vec<[Point2<Q>; 2]> = Vec::new();
    let mut sources: Vec<Source> = Vec::new();
    // the ring of each segment: 0 the light's, 1 + i the i-th hidden one
    let mut segment_ring: Vec<usize> = Vec::new();
    let m = lring.len();
    for i in 0..m {
        segments.push([lring[i].clone(), lring[(i + 1) % m].clone()]);
        sources.push(Source::Light(i));
        segment_ring.push(0);
    }
    for (k, h) in hidden.iter().enumerate() {
        for i in 0..h.len() {
            let (a, b) = (&h[i].0, &h[(i + 1) % h.len()].0);
            if a != b {
                segments.push([a.clone(), b.clone()]);
                sources.push(h[i].1.clone());
                segment_ring.push(1 + k);
            }
        }
    }
    let arr = Arrangement::build(&segments, &[]);
    // a face is visible where the light's ring winds around it and no hidden ring does
    let winding = face_windings(&arr, &segments, &segment_ring);
    let visible: Vec<bool> = winding
        .iter()
        .enumerate()
        .map(|(f, w)| f != 0 && w.first().is_some_and(|&(r, _)| r == 0) && w.len() == 1)
        .collect();
    #[cfg(debug_assertions)]
    {
        use crate::kernel::{point_in_polygon, Containment};
        let rings2: Vec<Vec<Point2<Q>>> = hidden
            .iter()
            .map(|h| h.iter().map(|(p, _)| p.clone()).collect())
            .collect();
        for (f, &v) in visible.iter().enumerate().skip(1) {
            let s = arr.sample_point(f);
            let by_points = point_in_polygon(&s, &lring) == Containment::Inside
                && rings2
                    .iter()
                    .all(|h| point_in_polygon(&s, h) == Containment::Outside);
            debug_assert_eq!(v, by_points, "face {f}: windings against point location");
        }
    }
    let map = arr.map();
    let ring_of = |vs: Vec<usize>| -> Vec<Point2<Q>> {
        vs.into_iter().map(|v| arr.point(v).clone()).collect()
    };
    let mut area2 = Q::zero();
    for f in 1..arr.num_faces() {
        if visible[f] {
            if let Some(o) = arr.face_outer(f) {
                area2 += signed_area2(&ring_of(o));
            }
            for h in arr.face_holes(f) {
                area2 += signed_area2(&ring_of(h));
            }
        }
    }
    if area2.is_zero() {
        return umbra;
    }
    // faces joined across edges with the visible region on both sides
    let mut parent: Vec<usize> = (0..arr.num_faces()).collect();
    fn find(parent: &mut [usize], mut f: usize) -> usize {
        while parent[f] != f {
            parent[f] = parent[parent[f]];
            f = parent[f];
        }
        f
    }
    for e in 0..arr.num_edges() {
        let (a, b) = arr.edge_faces(e);
        if visible[a] && visible[b] {
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            parent[ra.max(rb)] = ra.min(rb);
        }
    }
    let boundary = |h: usize| visible[map.face(h)] && !visible[map.face(h ^ 1)];
    let mut done = vec![false; map.num_half_edges()];
    // (component, twice the chart area, ring)
    let mut cycles: Vec<(usize, Q, VisibleRing)> = Vec::new();
    for h0 in 0..map.num_half_edges() {
        if done[h0] || !boundary(h0) {
            continue;
        }
        let mut pts: Vec<Point2<Q>> = Vec::new();
        let mut delims: Vec<AreaDelimiter> = Vec::new();
        let mut h = h0;
        loop {
            done[h] = true;
            pts.push(arr.point(map.origin(h)).clone());
            let srcs = arr
                .edge_curves(h >> 1)
                .iter()
                .map(|&s| &sources[s as usize]);
            delims.push(delimiter(scene, srcs, &holding));
            let mut g = map.next(h);
            while !boundary(g) {
                g = map.next(g ^ 1);
            }
            h = g;
            if h == h0 {
                break;
            }
        }
        simplify(&mut pts, &mut delims);
        let a2 = signed_area2(&pts);
        let comp = find(&mut parent, map.face(h0));
        let mut points: Vec<[Q; 3]> = pts.iter().map(|p| chart.up(p)).collect();
        if light_area2.exact_sign() == Sign::Negative {
            // the chart's orientation is the opposite of the light's normal's
            points.reverse();
            delims.reverse();
            delims.rotate_left(1);
        }
        cycles.push((
            comp,
            a2,
            VisibleRing {
                points,
                delimiters: delims,
            },
        ));
    }
    let mut comps: Vec<usize> = cycles.iter().map(|c| c.0).collect();
    comps.dedup();
    let mut seen_comp = Vec::new();
    for c in comps {
        if !seen_comp.contains(&c) {
            seen_comp.push(c);
        }
    }
    let mut polygons = Vec::new();
    for comp in seen_comp {
        let (mut outers, mut holes) = (Vec::new(), Vec::new());
        for (cc, a2, ring) in &cycles {
            if *cc == comp {
                if a2.exact_sign() == Sign::Positive {
                    outers.push(ring.clone());
                } else {
                    holes.push(ring.clone());
                }
            }
        }
        debug_assert_eq!(
            outers.len(),
            1,
            "one outer ring per connected visible region"
        );
        let mut outers = outers.into_iter();
        if let Some(outer) = outers.next() {
            polygons.push(VisiblePolygon { outer, holes });
        }
        polygons.extend(outers.map(|outer| VisiblePolygon {
            outer,
            holes: Vec::new(),
        }));
    }
    AreaView {
        polygons,
        fraction: RationalBackend::abs(&(area2 / light_area2)),
    }
}

/// The delimiter of a boundary edge from the segments covering it: a light edge wins, then
/// occluder edges (unless they all lie in the plane of a polygon holding the point whose
/// plane also runs there: then that plane, which stays when the point moves), then a plane.
fn delimiter<'a>(
    scene: &Scene,
    srcs: impl Iterator<Item = &'a Source>,
    holding: &[PolygonId],
) -> AreaDelimiter {
    let (mut edges, mut planes) = (Vec::new(), Vec::new());
    for s in srcs {
        match s {
            Source::Light(i) => return AreaDelimiter::LightEdge(*i),
            Source::Edge(e) => edges.push(*e),
            Source::Plane(p) => planes.push(*p),
            Source::Clip => {}
        }
    }
    edges.sort_unstable();
    edges.dedup();
    planes.sort_unstable();
    if edges.is_empty() {
        // a boundary edge lies inside the light, so never on B's sides alone
        debug_assert!(!planes.is_empty(), "a visible boundary on the box B");
        return AreaDelimiter::Plane(planes.first().copied().unwrap_or(0));
    }
    for q in planes.iter().filter(|q| holding.contains(q)) {
        let pq = &scene.polygons[*q];
        let in_plane = |e: &EdgeId| {
            let ed = &scene.edges[*e];
            pq.signed_offset(scene.vertices[ed.a].coords()).is_zero()
                && pq.signed_offset(scene.vertices[ed.b].coords()).is_zero()
        };
        if edges.iter().all(in_plane) {
            return AreaDelimiter::Plane(*q);
        }
    }
    AreaDelimiter::Edges(edges)
}

/// Drops ring corners between two collinear edges with the same delimiter.
fn simplify(pts: &mut Vec<Point2<Q>>, delims: &mut Vec<AreaDelimiter>) {
    let mut i = 0;
    while pts.len() > 3 && i < pts.len() {
        let n = pts.len();
        let prev = (i + n - 1) % n;
        if delims[prev] == delims[i]
            && orient2d(&pts[prev], &pts[i], &pts[(i + 1) % n]) == Sign::Zero
        {
            pts.remove(i);
            delims.remove(i);
            i = i.saturating_sub(1);
        } else {
            i += 1;
        }
    }
}
