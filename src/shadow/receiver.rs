//! The arrangement of one receiving polygon: its boundary and the shadow edges on it, every
//! face labelled by the point lights it sees.

use super::point::{lit_side, ShadowEdge};
use super::ShadowError;
use crate::arrangement::Arrangement;
use crate::kernel::{dominant_axis, drop_axis, Point2};
use crate::num::{Sign, Q};
use crate::scene::{PolygonId, Scene};
use crate::visibility::VertexKind;
use std::collections::{BTreeMap, HashMap};

/// A light as the receiver pass needs it.
#[derive(Clone, Debug)]
pub struct LightView {
    /// Index into the scene's lights.
    pub index: usize,
    /// Its position.
    pub eye: [Q; 3],
    /// Whether the receiver is front-facing from the light.
    pub front: bool,
    /// Whether some face of the light's visibility map is labelled with the receiver.
    pub seen_somewhere: bool,
}

/// A face of a receiver's arrangement.
#[derive(Clone, Debug)]
pub struct ReceiverFace {
    /// The arrangement face.
    pub face: usize,
    /// The lights (scene indices, sorted) that reach the face's interior.
    pub lights_seen: Vec<usize>,
}

/// The arrangement on one receiver.
#[derive(Debug)]
pub struct ReceiverArrangement {
    /// The receiving polygon.
    pub polygon: PolygonId,
    /// The coordinate dropped to map the polygon's plane to the plane (its dominant normal axis).
    pub axis: usize,
    /// Boundary edges are curves `0..n_boundary`; shadow edge `shadow[i]` is curve
    /// `n_boundary + i`.
    pub arrangement: Arrangement,
    /// Number of boundary edges.
    pub n_boundary: usize,
    /// Indices (into the caller's shadow-edge list) of the shadow edges on this receiver.
    pub shadow: Vec<usize>,
    /// The bounded faces with their labels (the faces covering the polygon).
    pub faces: Vec<ReceiverFace>,
    /// Endpoints matched by signature (pairs of shadow-edge endpoints with equal signature,
    /// checked to coincide exactly).
    pub matched_endpoints: usize,
}

impl ReceiverArrangement {
    /// Lifts a point of the arrangement's plane back to the receiver's plane in space.
    pub fn lift(&self, scene: &Scene, p: &Point2<Q>) -> [Q; 3] {
        lift(scene, self.polygon, self.axis, p)
    }

    /// The segments the arrangement was built from, curve by curve: the receiver's boundary
    /// edges, then its shadow edges (`edges` is the full shadow-edge list the receiver's
    /// `shadow` indices point into, e.g. `Shadows::edges`), in the arrangement's 2D coordinates.
    pub fn input_segments(&self, scene: &Scene, edges: &[ShadowEdge]) -> Vec<[Point2<Q>; 2]> {
        let pts: Vec<Point2<Q>> = scene
            .polygon_points(self.polygon)
            .map(|p| drop_axis(p.coords(), self.axis))
            .collect();
        let n = pts.len();
        let mut segments: Vec<[Point2<Q>; 2]> = (0..n)
            .map(|i| [pts[i].clone(), pts[(i + 1) % n].clone()])
            .collect();
        for &i in &self.shadow {
            let e = &edges[i];
            segments.push([
                drop_axis(e.endpoints[0].coords(), self.axis),
                drop_axis(e.endpoints[1].coords(), self.axis),
            ]);
        }
        segments
    }
}

pub(super) fn lift(scene: &Scene, r: PolygonId, k: usize, p: &Point2<Q>) -> [Q; 3] {
    let poly = &scene.polygons[r];
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let [a, b] = p.coords().clone();
    let n = &poly.normal;
    let mut x = [a.clone(), b.clone(), a.clone()];
    x[i] = a;
    x[j] = b;
    x[k] = (poly.offset.clone() - n[i].clone() * x[i].clone() - n[j].clone() * x[j].clone())
        / n[k].clone();
    x
}

/// Builds the arrangement of receiver `r` holding `edges` (the shadow edges on it, with their
/// indices in the caller's list) and labels its faces for every light in `lights`.
pub fn build(
    scene: &Scene,
    r: PolygonId,
    edges: &[(usize, &ShadowEdge)],
    lights: &[LightView],
) -> Result<ReceiverArrangement, ShadowError> {
    let poly = &scene.polygons[r];
    let k = dominant_axis(&poly.normal);
    let pts: Vec<Point2<Q>> = scene
        .polygon_points(r)
        .map(|p| drop_axis(p.coords(), k))
        .collect();
    let n = pts.len();
    let mut segments: Vec<[Point2<Q>; 2]> = (0..n)
        .map(|i| [pts[i].clone(), pts[(i + 1) % n].clone()])
        .collect();
    for (_, e) in edges {
        segments.push([
            drop_axis(e.endpoints[0].coords(), k),
            drop_axis(e.endpoints[1].coords(), k),
        ]);
    }
    let matched = match_endpoints(edges)?;
    let arrangement = Arrangement::build(&segments, &[]);
    let nf = arrangement.num_faces();
    let mut seen: Vec<Vec<usize>> = vec![Vec::new(); nf];
    for l in lights {
        if !l.front {
            continue;
        }
        let status = label_light(scene, r, k, &arrangement, n, edges, l)?;
        for f in 1..nf {
            if status[f] == Some(true) {
                seen[f].push(l.index);
            }
        }
    }
    let faces = (1..nf)
        .map(|f| ReceiverFace {
            face: f,
            lights_seen: seen[f].clone(),
        })
        .collect();
    Ok(ReceiverArrangement {
        polygon: r,
        axis: k,
        arrangement,
        n_boundary: n,
        shadow: edges.iter().map(|(i, _)| *i).collect(),
        faces,
        matched_endpoints: matched,
    })
}

/// Endpoints with the same signature (light, map vertex definition) must coincide exactly.
fn match_endpoints(edges: &[(usize, &ShadowEdge)]) -> Result<usize, ShadowError> {
    let mut by_sig: HashMap<(usize, VertexKind), &[Q; 3]> = HashMap::new();
    let mut matched = 0;
    for (_, e) in edges {
        for k in 0..2 {
            let sig = (e.light, e.delimiters[k].vertex.clone());
            let p = e.endpoints[k].coords();
            match by_sig.get(&sig) {
                Some(q) => {
                    if *q != p {
                        return Err(ShadowError::Inconsistent(format!(
                            "endpoints with signature {sig:?} differ"
                        )));
                    }
                    matched += 1;
                }
                None => {
                    by_sig.insert(sig, p);
                }
            }
        }
    }
    Ok(matched)
}

/// Lit (`Some(true)`) or shadowed status of every bounded face for one light: faces beside
/// one of the light's shadow edges from the side of its plane, the others by flooding across
/// edges that are not the light's shadow edges; with no shadow edge of the light on the
/// receiver, the whole polygon is lit iff the light's map shows it somewhere.
fn label_light(
    scene: &Scene,
    r: PolygonId,
    k: usize,
    arr: &Arrangement,
    n_boundary: usize,
    edges: &[(usize, &ShadowEdge)],
    l: &LightView,
) -> Result<Vec<Option<bool>>, ShadowError> {
    let nf = arr.num_faces();
    let mut status: Vec<Option<bool>> = vec![None; nf];
    let of_light = |e: usize| -> Option<&ShadowEdge> {
        arr.edge_curves(e).iter().find_map(|&c| {
            let c = c as usize;
            (c >= n_boundary && edges[c - n_boundary].1.light == l.index)
                .then(|| edges[c - n_boundary].1)
        })
    };
    let mut any = false;
    for e in 0..arr.num_edges() {
        let Some(se) = of_light(e) else { continue };
        any = true;
        let (u, v) = arr.edge_endpoints(e);
        let (a, b) = (arr.point(u).coords(), arr.point(v).coords());
        // A point off the edge's line, to its left in the plane.
        let c = Point2::new([
            a[0].clone() - (b[1].clone() - a[1].clone()),
            a[1].clone() + (b[0].clone() - a[0].clone()),
        ]);
        let x = lift(scene, r, k, &c);
        let left_lit = match lit_side(se, &l.eye, &x) {
            Sign::Positive => true,
            Sign::Negative => false,
            Sign::Zero => {
                return Err(ShadowError::Inconsistent(
                    "shadow plane contains the receiver".into(),
                ))
            }
        };
        let (lf, rf) = arr.edge_faces(e);
        for (f, lit) in [(lf, left_lit), (rf, !left_lit)] {
            if f == 0 {
                continue;
            }
            match status[f] {
                Some(s) if s != lit => {
                    return Err(ShadowError::Inconsistent(format!(
                        "face {f} of receiver {r} both lit and shadowed by light {}",
                        l.index
                    )))
                }
                _ => status[f] = Some(lit),
            }
        }
    }
    if !any {
        let all = l.seen_somewhere;
        return Ok((0..nf).map(|f| (f != 0).then_some(all)).collect());
    }
    let mut stack: Vec<usize> = (1..nf).filter(|&f| status[f].is_some()).collect();
    while let Some(f) = stack.pop() {
        let s = status[f];
        for e in arr.face_edges(f) {
            if of_light(e).is_some() {
                continue;
            }
            let (lf, rf) = arr.edge_faces(e);
            let g = if lf == f { rf } else { lf };
            if g == 0 || g == f {
                continue;
            }
            match status[g] {
                None => {
                    status[g] = s;
                    stack.push(g);
                }
                Some(t) if Some(t) != s => {
                    return Err(ShadowError::Inconsistent(format!(
                        "receiver {r}: faces {f} and {g} disagree for light {}",
                        l.index
                    )))
                }
                _ => {}
            }
        }
    }
    if let Some(f) = (1..nf).find(|&f| status[f].is_none()) {
        return Err(ShadowError::Inconsistent(format!(
            "receiver {r}: face {f} unreached"
        )));
    }
    Ok(status)
}

/// Degree histogram of an arrangement's vertices (degree → count).
pub fn degree_histogram(arr: &Arrangement) -> BTreeMap<usize, usize> {
    let mut h = BTreeMap::new();
    for v in 0..arr.num_vertices() {
        *h.entry(arr.degree(v)).or_insert(0) += 1;
    }
    h
}
