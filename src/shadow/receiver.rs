//! The one arrangement of a receiving polygon: its boundary and the shadow edges of every
//! light on it — point lights' segments, linear lights' segments and conic arcs — with every
//! face labelled by what it sees of each light.
//!
//! Built in two steps. [`build`] arranges the boundary and the point lights' edges (rational
//! segments) and labels the faces for the point lights combinatorially (the side of each
//! shadow edge, flooded across the others). [`add_linear`] then rebuilds the arrangement with
//! the linear lights' edges too ([`UnifiedArrangement`]: the segment fast path when they are
//! all rational segments) and labels its faces for the point lights the same way, in the one
//! arrangement (no point is located); what a face sees of a linear light is read at its
//! sample point on demand ([`ReceiverArrangement::face_lights`]).
//!
//! A receiver rebuilt after a light was inserted or removed ([`Before`]) takes every other
//! point light's labels from its faces before, through the faces before that each face lies
//! in or holds ([`UnifiedArrangement::build_tracing`]: the segment arrangement's
//! [`Lineage`](crate::arrangement::Lineage), or the curve faces' vertices found again), and
//! labels only the new light's; when its arrangement changes kind, in full.

use super::linear::LinearShadows;
use super::linear_receiver::{edge_piece_or, LinearEdgeRef};
use super::point::{lit_left, ShadowEdge};
use super::{
    visible_parts, visible_region, AreaEdge, AreaView, LightResult, ShadowError, VisiblePart,
};
use crate::arrangement::{Arrangement, CurveError, FaceError, Piece, UnifiedArrangement};
use crate::hash::{FxHashMap, FxHashSet};
use crate::kernel::{dominant_axis, Point2};
use crate::num::{Sign, Q};
use crate::scene::{Light, PolygonId, Scene};
use crate::visibility::VertexKind;
use std::collections::BTreeMap;

/// A light as the receiver pass needs it.
#[derive(Clone, Debug)]
pub struct LightView {
    /// Index into the scene's lights.
    pub index: usize,
    /// Whether the receiver is front-facing from the light.
    pub front: bool,
    /// Whether some face of the light's visibility map is labelled with the receiver.
    pub seen_somewhere: bool,
}

/// A bounded face of a receiver's arrangement.
#[derive(Clone, Debug)]
pub struct ReceiverFace {
    /// The arrangement face.
    pub face: usize,
    /// The point lights (scene indices, sorted) that reach the face's interior.
    pub lights_seen: Vec<usize>,
}

/// An area light's shadow edge on a receiver: the light and the edge.
#[derive(Clone, Debug)]
pub struct AreaEdgeRef {
    /// Index into the scene's lights.
    pub light: usize,
    /// The edge, in the receiver's chart.
    pub edge: AreaEdge,
}

/// What a face sees of one light ([`ReceiverArrangement::face_lights`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum FaceLight {
    /// A point light: seen from the face's interior or not.
    Point {
        /// Index into the scene's lights.
        light: usize,
        /// Whether it is seen.
        seen: bool,
    },
    /// A linear light: the parts the face sees (the same, delimited alike, at every point of
    /// the face), empty when none.
    Linear {
        /// Index into the scene's lights.
        light: usize,
        /// The visible parts, in increasing parameter.
        parts: Vec<VisiblePart>,
    },
    /// An area light: its visible region and fraction at the face's sample point (the same
    /// view at every point of the face when the mesh is complete).
    Area {
        /// Index into the scene's lights.
        light: usize,
        /// The visible region.
        view: AreaView,
    },
}

impl FaceLight {
    /// Whether the face sees any part of the light.
    pub fn sees(&self) -> bool {
        match self {
            FaceLight::Point { seen, .. } => *seen,
            FaceLight::Linear { parts, .. } => !parts.is_empty(),
            FaceLight::Area { view, .. } => !view.polygons.is_empty(),
        }
    }

    /// The light's index in the scene.
    pub fn light(&self) -> usize {
        match self {
            FaceLight::Point { light, .. }
            | FaceLight::Linear { light, .. }
            | FaceLight::Area { light, .. } => *light,
        }
    }

    /// The lights of which a face with these entries sees any part, in their order.
    pub fn seen(lights: &[FaceLight]) -> Vec<usize> {
        lights
            .iter()
            .filter(|l| l.sees())
            .map(FaceLight::light)
            .collect()
    }
}

/// Why a receiver kept the point lights' arrangement instead of the one with every light's
/// edges (the pipeline does not produce these; kept as values, not panics).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ArrangementFailure {
    /// A linear light's edge (index into [`ReceiverArrangement::linear`]) is not a segment or
    /// conic arc of the receiver's plane.
    NotACurve(usize, CurveError),
    /// The curve arrangement's faces failed an invariant.
    Faces(FaceError),
}

impl std::fmt::Display for ArrangementFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ArrangementFailure::NotACurve(e, err) => write!(f, "linear edge {e}: {err}"),
            ArrangementFailure::Faces(err) => write!(f, "{err}"),
        }
    }
}

/// The arrangement on one receiver.
#[derive(Debug)]
pub struct ReceiverArrangement {
    /// The receiving polygon.
    pub polygon: PolygonId,
    /// The coordinate dropped to map the polygon's plane to the plane (its dominant normal axis).
    pub axis: usize,
    /// Its pieces: the boundary edges `0..n_boundary`, then the point lights' shadow edges
    /// (`shadow[i]` is piece `n_boundary + i`), then the linear lights' (`linear[j]` is piece
    /// `n_boundary + shadow.len() + j`), then the area lights' (`area[k]` after those).
    pub arrangement: UnifiedArrangement,
    /// Number of boundary edges.
    pub n_boundary: usize,
    /// Indices (into the caller's shadow-edge list, e.g. `Shadows::edges`) of the point lights'
    /// shadow edges on this receiver.
    pub shadow: Vec<usize>,
    /// The linear lights' shadow edges on this receiver (the endpoints' contact edges left out:
    /// the contact edges contain them).
    pub linear: Vec<LinearEdgeRef>,
    /// The area lights' shadow edges on this receiver (segments and conic arcs).
    pub area: Vec<AreaEdgeRef>,
    /// The bounded faces with their point-light labels (the faces covering the polygon).
    pub faces: Vec<ReceiverFace>,
    /// Endpoints matched by signature (pairs of shadow-edge endpoints with equal signature,
    /// checked to coincide exactly).
    pub matched_endpoints: usize,
    /// Linear- and area-light edges on conic arcs.
    pub conic_edges: usize,
    /// Linear- and area-light straight edges with an endpoint in `Q(√D)`, `D` not a square.
    pub irrational_endpoint_edges: usize,
    /// Set when the linear lights' edges could not be arranged (the arrangement then holds
    /// the point lights' edges only).
    pub failure: Option<ArrangementFailure>,
}

impl ReceiverArrangement {
    /// Lifts a point of the arrangement's plane back to the receiver's plane in space.
    pub fn lift(&self, scene: &Scene, p: &Point2<Q>) -> [Q; 3] {
        lift(scene, self.polygon, self.axis, p)
    }

    /// The exact point of space inside bounded face `faces[k]` at which it is labelled.
    pub fn sample_point(&self, scene: &Scene, k: usize) -> [Q; 3] {
        let x = self.arrangement.sample_point(self.faces[k].face);
        self.lift(scene, &Point2::new(x))
    }

    /// What bounded face `faces[k]` sees of every light of the scene, in scene order: the
    /// point lights from the combinatorial labels, the linear lights by
    /// [`super::visible_parts`] at its sample point (on a face of the complete arrangement
    /// every point sees the same parts, delimited alike), the area lights by
    /// [`super::visible_region`] there.
    pub fn face_lights(&self, scene: &Scene, k: usize) -> Vec<FaceLight> {
        let needs_x = scene
            .lights
            .iter()
            .any(|l| !matches!(l, Light::Point(_) | Light::Distant(_)));
        let x = needs_x.then(|| self.sample_point(scene, k));
        self.face_lights_at(scene, k, x.as_ref())
    }

    /// [`ReceiverArrangement::face_lights`] with the face's sample point given (`x`, from
    /// [`ReceiverArrangement::sample_point`]; needed only when the scene has linear or area
    /// lights).
    pub fn face_lights_at(&self, scene: &Scene, k: usize, x: Option<&[Q; 3]>) -> Vec<FaceLight> {
        scene
            .lights
            .iter()
            .enumerate()
            .map(|(light, l)| match l {
                Light::Point(_) | Light::Distant(_) => FaceLight::Point {
                    light,
                    seen: self.faces[k].lights_seen.contains(&light),
                },
                Light::Linear([a, b]) => {
                    let x = x.expect("a linear light needs the sample point");
                    FaceLight::Linear {
                        light,
                        parts: visible_parts(scene, self.polygon, x, a.coords(), b.coords()),
                    }
                }
                Light::Area(pts) => {
                    let x = x.expect("an area light needs the sample point");
                    FaceLight::Area {
                        light,
                        view: visible_region(scene, self.polygon, x, pts),
                    }
                }
                Light::DistantArea(_) => {
                    let x = x.expect("an area light needs the sample point");
                    FaceLight::Area {
                        light,
                        view: super::distant::visible_region(scene, light, self.polygon, x),
                    }
                }
            })
            .collect()
    }

    /// The pieces the arrangement is built from, in its order (boundary, point lights' edges,
    /// linear lights' edges: [`edge_piece`](super::edge_piece)); the first linear edge that is not a curve of
    /// the plane, with why.
    pub fn pieces(
        &self,
        scene: &Scene,
        edges: &[ShadowEdge],
        linear: &[LinearShadows],
    ) -> Result<Vec<Piece>, (usize, CurveError)> {
        self.pieces_reusing(scene, edges, linear, None)
    }

    /// [`ReceiverArrangement::pieces`], each linear light's edge that is not a rational
    /// segment taken from `previous` (this receiver before, its linear edges numbered as
    /// here) when that held it: the same curve, derived once.
    fn pieces_reusing(
        &self,
        scene: &Scene,
        edges: &[ShadowEdge],
        linear: &[LinearShadows],
        previous: Option<&ReceiverArrangement>,
    ) -> Result<Vec<Piece>, (usize, CurveError)> {
        let mut known: BTreeMap<LinearEdgeRef, &crate::arrangement::ParamCurve> = BTreeMap::new();
        if let Some(p) = previous {
            if let UnifiedArrangement::Curves { faces, inputs } = &p.arrangement {
                let base = p.n_boundary + p.shadow.len();
                for (k, &piece) in inputs.iter().enumerate() {
                    if let Some(e) = piece.checked_sub(base).and_then(|j| p.linear.get(j)) {
                        known.insert(*e, &faces.arrangement().curves()[k]);
                    }
                }
            }
        }
        let mut out: Vec<Piece> =
            point_segments(scene, self.polygon, self.axis, &self.shadow, edges)
                .into_iter()
                .map(Piece::Segment)
                .collect();
        for (j, e) in self.linear.iter().enumerate() {
            let known = known.get(e).copied();
            out.push(edge_piece_or(scene, linear, e, self.axis, known).map_err(|err| (j, err))?);
        }
        out.extend(self.area.iter().map(|a| a.edge.piece.clone()));
        Ok(out)
    }

    /// The pieces as rational 2D segments, when they all are (the fast path's input).
    pub fn input_segments(
        &self,
        scene: &Scene,
        edges: &[ShadowEdge],
        linear: &[LinearShadows],
    ) -> Option<Vec<[Point2<Q>; 2]>> {
        self.pieces(scene, edges, linear)
            .ok()?
            .into_iter()
            .map(|p| match p {
                Piece::Segment(s) => Some(s),
                Piece::Curve(_) => None,
            })
            .collect()
    }
}

/// The receiver's boundary edges, then the point lights' edges `shadow` (indices into `edges`).
fn point_segments(
    scene: &Scene,
    r: PolygonId,
    k: usize,
    shadow: &[usize],
    edges: &[ShadowEdge],
) -> Vec<[Point2<Q>; 2]> {
    let mut segments = boundary(scene, r, k);
    for &i in shadow {
        segments.push(point_segment(&edges[i], k));
    }
    segments
}

/// The boundary edges of polygon `r` in the plane with coordinate `k` dropped.
pub(super) fn boundary(scene: &Scene, r: PolygonId, k: usize) -> Vec<[Point2<Q>; 2]> {
    let pts: Vec<Point2<Q>> = scene.polygon_points(r).map(|p| p.drop_axis(k)).collect();
    let n = pts.len();
    (0..n)
        .map(|i| [pts[i].clone(), pts[(i + 1) % n].clone()])
        .collect()
}

/// A point light's shadow edge in the plane with coordinate `k` dropped.
pub(super) fn point_segment(e: &ShadowEdge, k: usize) -> [Point2<Q>; 2] {
    [e.endpoints[0].drop_axis(k), e.endpoints[1].drop_axis(k)]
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
    build_reusing(scene, r, edges, lights, None)
}

/// A receiver as it was before one light was inserted into the scene or removed from it,
/// which its rebuild reuses: its arrangement's vertices and meetings
/// ([`Arrangement::build_with_lineage`], [`UnifiedArrangement::build_tracing`]), its faces' labels for every point light but the
/// one inserted (face by face, through the [`Lineage`](crate::arrangement::Lineage)), and its
/// matched endpoints (signatures hold the light: only the new light's are matched).
///
/// Its faces' labels must be in the new scene's light numbering, without the light removed.
pub(super) struct Before<'a> {
    pub(super) receiver: &'a ReceiverArrangement,
    /// The light inserted, if one was (its index in the new scene).
    pub(super) inserted: Option<usize>,
    /// Set by the rebuild when it labelled the faces for every point light, not only the
    /// inserted one: some face had no face before to take its labels from (the arrangement
    /// changed kind, or a face was not linked), or the curves could not be arranged.
    pub(super) labelled_in_full: std::cell::Cell<bool>,
}

impl<'a> Before<'a> {
    /// `receiver` before light `inserted` was inserted (or a light removed: `None`).
    pub(super) fn new(receiver: &'a ReceiverArrangement, inserted: Option<usize>) -> Before<'a> {
        Before {
            receiver,
            inserted,
            labelled_in_full: std::cell::Cell::new(false),
        }
    }
}

/// [`build`], reusing what the receiver computed `before` (with some of these edges): the
/// same result.
pub(super) fn build_reusing(
    scene: &Scene,
    r: PolygonId,
    edges: &[(usize, &ShadowEdge)],
    lights: &[LightView],
    before: Option<&Before>,
) -> Result<ReceiverArrangement, ShadowError> {
    let k = dominant_axis(&scene.polygons[r].normal);
    let (arrangement, faces) = point_arrangement(scene, r, k, edges, lights, before)?;
    with_arrangement(scene, r, k, edges, arrangement, faces, before)
}

/// Receiver `r` with the point lights' `edges` on it, their endpoints matched (those of the
/// light inserted only, when there is a receiver `before`), but no arrangement yet (an empty
/// one, no faces): [`add_linear`] builds it when linear lights have edges there too, so that
/// the point lights' arrangement alone is not built for nothing.
pub(super) fn skeleton(
    scene: &Scene,
    r: PolygonId,
    edges: &[(usize, &ShadowEdge)],
    before: Option<&Before>,
) -> Result<ReceiverArrangement, ShadowError> {
    let k = dominant_axis(&scene.polygons[r].normal);
    let empty = UnifiedArrangement::Segments(Box::new(Arrangement::build(&[], &[])));
    with_arrangement(scene, r, k, edges, empty, Vec::new(), before)
}

/// Receiver `r` (plane mapped by dropping axis `k`) with the point lights' `edges` on it
/// (endpoints matched: all of them, or the inserted light's added to those matched `before`)
/// and an arrangement.
fn with_arrangement(
    scene: &Scene,
    r: PolygonId,
    k: usize,
    edges: &[(usize, &ShadowEdge)],
    arrangement: UnifiedArrangement,
    faces: Vec<ReceiverFace>,
    before: Option<&Before>,
) -> Result<ReceiverArrangement, ShadowError> {
    let matched_endpoints = match before {
        Some(Before {
            receiver,
            inserted: Some(l),
            ..
        }) => {
            let new: Vec<(usize, &ShadowEdge)> = edges
                .iter()
                .filter(|(_, e)| e.light == *l)
                .copied()
                .collect();
            receiver.matched_endpoints + match_endpoints(&new)?
        }
        _ => match_endpoints(edges)?,
    };
    Ok(ReceiverArrangement {
        polygon: r,
        axis: k,
        arrangement,
        n_boundary: scene.polygons[r].vertices.len(),
        shadow: edges.iter().map(|(i, _)| *i).collect(),
        linear: Vec::new(),
        area: Vec::new(),
        faces,
        matched_endpoints,
        conic_edges: 0,
        irrational_endpoint_edges: 0,
        failure: None,
    })
}

/// The arrangement of receiver `r`'s boundary and the point lights' `edges` on it, with its
/// labelled faces.
fn point_arrangement(
    scene: &Scene,
    r: PolygonId,
    k: usize,
    edges: &[(usize, &ShadowEdge)],
    lights: &[LightView],
    before: Option<&Before>,
) -> Result<(UnifiedArrangement, Vec<ReceiverFace>), ShadowError> {
    let mut segments = boundary(scene, r, k);
    let n = segments.len();
    for (_, e) in edges {
        segments.push(point_segment(e, k));
    }
    let prev = before.and_then(|b| b.receiver.arrangement.segments());
    let (arr, links) = Arrangement::build_tracing(&segments, &[], prev);
    let known = labels_before(r, links, before)?;
    let arrangement = UnifiedArrangement::Segments(Box::new(arr));
    let faces = label_faces(scene, r, k, &arrangement, n, edges, lights, known)?;
    Ok((arrangement, faces))
}

/// What a rebuilt receiver knows of its labels: every face's labels for every point light
/// but the one inserted (all of them, after a removal), and that light.
type Known = (Vec<Vec<usize>>, Option<usize>);

/// The point lights' labels of every face of an arrangement rebuilt from the receiver's
/// arrangement `before` (pieces added or removed), taken from the faces before that `links`
/// lists for it ([`Lineage::faces_before`](crate::arrangement::Lineage::faces_before)),
/// which must agree; `None` without links, or when a bounded face is not linked to a bounded
/// face before or the faces before are not all labelled.
fn labels_before(
    r: PolygonId,
    links: Option<Vec<Vec<usize>>>,
    before: Option<&Before>,
) -> Result<Option<Known>, ShadowError> {
    let Some(b) = before else {
        return Ok(None);
    };
    let in_full = || {
        b.labelled_in_full.set(true);
        Ok(None)
    };
    let Some(links) = links else {
        return in_full();
    };
    let faces = &b.receiver.faces;
    if faces.len() + 1 != b.receiver.arrangement.num_faces()
        || faces.iter().enumerate().any(|(i, f)| f.face != i + 1)
    {
        return in_full();
    }
    let mut seen: Vec<Vec<usize>> = vec![Vec::new(); links.len()];
    for (f, l) in links.iter().enumerate().skip(1) {
        let Some((&g, rest)) = l.split_first().filter(|(&g, _)| g != 0) else {
            return in_full();
        };
        let labels = &faces[g - 1].lights_seen;
        if let Some(&h) = rest.iter().find(|&&h| faces[h - 1].lights_seen != *labels) {
            return Err(ShadowError::Inconsistent(format!(
                "receiver {r}: face {f} holds faces {g} and {h} seeing different point lights"
            )));
        }
        seen[f] = labels.clone();
    }
    Ok(Some((seen, b.inserted)))
}

/// The bounded faces of `arr` (pieces: `n_boundary` boundary edges, then the point lights'
/// `edges`, then any others) with the point lights of `lights` each sees
/// ([`label_light`]); with `known` labels of every face for every light but one (or all),
/// only that one is labelled.
#[allow(clippy::too_many_arguments)]
fn label_faces(
    scene: &Scene,
    r: PolygonId,
    k: usize,
    arr: &UnifiedArrangement,
    n_boundary: usize,
    edges: &[(usize, &ShadowEdge)],
    lights: &[LightView],
    known: Option<Known>,
) -> Result<Vec<ReceiverFace>, ShadowError> {
    let nf = arr.num_faces();
    let (mut seen, only) = match known {
        Some((seen, only)) => (seen, Some(only)),
        None => (vec![Vec::new(); nf], None),
    };
    // per edge, the point lights' shadow edges covering it (indices into `edges`)
    let shadow_of = |c: usize| c.checked_sub(n_boundary).filter(|&i| i < edges.len());
    let pieces: Vec<Vec<usize>> = (0..arr.num_edges())
        .map(|e| match arr.segments() {
            Some(a) => a
                .edge_curves(e)
                .iter()
                .filter_map(|&c| shadow_of(c as usize))
                .collect(),
            None => arr
                .edge_pieces(e)
                .into_iter()
                .filter_map(shadow_of)
                .collect(),
        })
        .collect();
    for l in lights {
        if !l.front || only.is_some_and(|o| o != Some(l.index)) {
            continue;
        }
        let status = label_light(scene, r, k, arr, &pieces, edges, l)?;
        for f in 1..nf {
            if status[f] == Some(true) {
                if let Err(at) = seen[f].binary_search(&l.index) {
                    seen[f].insert(at, l.index);
                }
            }
        }
    }
    Ok((1..nf)
        .map(|f| ReceiverFace {
            face: f,
            lights_seen: std::mem::take(&mut seen[f]),
        })
        .collect())
}

/// Endpoints with the same signature (light, map vertex definition) must coincide exactly.
fn match_endpoints(edges: &[(usize, &ShadowEdge)]) -> Result<usize, ShadowError> {
    let mut by_sig: FxHashMap<(usize, VertexKind), &[Q; 3]> = FxHashMap::default();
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

/// Lit (`Some(true)`) or shadowed status of every bounded face for one light (`pieces[e]`:
/// the point lights' shadow edges covering edge `e`, indices into `edges`): faces beside
/// one of the light's shadow edges from the side of its plane, the others by flooding across
/// edges that are not the light's shadow edges; with no shadow edge of the light on the
/// receiver, the whole polygon is lit iff the light's map shows it somewhere. Only the
/// arrangement's combinatorics and the shadow edges' own (rational) segments are used, so
/// every face is labelled, whatever other curves the arrangement holds, without locating a
/// point.
#[allow(clippy::too_many_arguments)]
fn label_light(
    scene: &Scene,
    r: PolygonId,
    k: usize,
    arr: &UnifiedArrangement,
    pieces: &[Vec<usize>],
    edges: &[(usize, &ShadowEdge)],
    l: &LightView,
) -> Result<Vec<Option<bool>>, ShadowError> {
    let nf = arr.num_faces();
    let mut status: Vec<Option<bool>> = vec![None; nf];
    let of_light = |e: usize| -> Option<usize> {
        pieces[e]
            .iter()
            .copied()
            .find(|&i| edges[i].1.light == l.index)
    };
    // per shadow edge: whether the left of its segment is lit, and the lexicographic sign of
    // its direction in the chart
    let mut sides: Vec<Option<(bool, Sign)>> = vec![None; edges.len()];
    let (ci, cj) = ((k + 1) % 3, (k + 2) % 3);
    let mut any = false;
    for e in 0..arr.num_edges() {
        let Some(i) = of_light(e) else { continue };
        any = true;
        if sides[i].is_none() {
            let se = edges[i].1;
            let left_lit = match lit_left(se, &scene.polygons[r].normal, k) {
                Sign::Positive => true,
                Sign::Negative => false,
                Sign::Zero => {
                    return Err(ShadowError::Inconsistent(
                        "shadow plane contains the receiver".into(),
                    ))
                }
            };
            let [a, b] = [0, 1].map(|t| se.endpoints[t].coords());
            let lex = b[ci].cmp(&a[ci]).then_with(|| b[cj].cmp(&a[cj]));
            sides[i] = Some((left_lit, Sign::of_i32(lex as i32)));
        }
        let (left_lit, lex) = sides[i].expect("just set");
        let Some((lf, rf)) = arr.edge_faces_along(e, lex) else {
            return Err(ShadowError::Inconsistent(format!(
                "receiver {r}: edge {e} of a point light's shadow edge is not along it"
            )));
        };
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
pub fn degree_histogram(arr: &UnifiedArrangement) -> BTreeMap<usize, usize> {
    arr.vertex_degrees()
}

/// Adds the linear lights' edges `linear` and the area lights' `area` to receiver `ra` (built
/// by [`build`], or a [`skeleton`], from the point lights' edges, indices into `edges`): the
/// arrangement of every piece, its faces labelled for the point lights `lights` as [`build`]
/// labels them. On a
/// failure the point lights' arrangement stays (or is built), with
/// [`ReceiverArrangement::failure`] set. `previous` is the receiver's arrangement before a
/// light was inserted or removed, if any: what its curves' pairs have in common is not
/// computed again ([`UnifiedArrangement::build_reusing`]).
#[allow(clippy::too_many_arguments)]
pub(super) fn add_linear(
    scene: &Scene,
    ra: &mut ReceiverArrangement,
    edges: &[ShadowEdge],
    linear_shadows: &[LinearShadows],
    linear: Vec<LinearEdgeRef>,
    area: Vec<AreaEdgeRef>,
    lights: &[LightView],
    before: Option<&Before>,
) -> Result<(), ShadowError> {
    if linear.is_empty() && area.is_empty() {
        return Ok(());
    }
    ra.linear = linear;
    ra.area = area;
    for e in &ra.linear {
        match super::linear_receiver::edge_kind(linear_shadows, e, ra.axis) {
            super::linear_receiver::EdgeKind::Conic => ra.conic_edges += 1,
            super::linear_receiver::EdgeKind::Irrational => ra.irrational_endpoint_edges += 1,
            super::linear_receiver::EdgeKind::Rational => {}
        }
    }
    for a in &ra.area {
        match &a.edge.piece {
            Piece::Curve(c) if c.is_conic() => ra.conic_edges += 1,
            Piece::Curve(_) => ra.irrational_endpoint_edges += 1,
            Piece::Segment(_) => {}
        }
    }
    let point: Vec<(usize, &ShadowEdge)> = ra.shadow.iter().map(|&i| (i, &edges[i])).collect();
    let previous = before.map(|b| b.receiver);
    let unified = ra
        .pieces_reusing(scene, edges, linear_shadows, previous)
        .map_err(|(j, err)| ArrangementFailure::NotACurve(j, err))
        .and_then(|pieces| {
            match previous {
                Some(p) => UnifiedArrangement::build_tracing(&pieces, &[], &p.arrangement),
                None => UnifiedArrangement::build(&pieces, &[]).map(|u| (u, None)),
            }
            .map_err(ArrangementFailure::Faces)
        });
    let (unified, links) = match unified {
        Ok(u) => u,
        Err(failure) => {
            ra.failure = Some(failure);
            if ra.faces.is_empty() {
                if let Some(b) = before {
                    b.labelled_in_full.set(true); // labelled below, without the faces before
                }
                // a skeleton: the point lights' arrangement was left to this step
                (ra.arrangement, ra.faces) =
                    point_arrangement(scene, ra.polygon, ra.axis, &point, lights, None)?;
            }
            return Ok(());
        }
    };
    let known = labels_before(ra.polygon, links, before)?;
    ra.faces = label_faces(
        scene,
        ra.polygon,
        ra.axis,
        &unified,
        ra.n_boundary,
        &point,
        lights,
        known,
    )?;
    ra.arrangement = unified;
    Ok(())
}

/// How receiver `r` sees each point light of `lights` (`seen[i]`: the polygons labelling
/// some face of light `i`'s visibility map).
pub(super) fn light_views(
    lights: &[LightResult],
    seen: &[FxHashSet<usize>],
    r: PolygonId,
) -> Vec<LightView> {
    lights
        .iter()
        .zip(seen)
        .map(|(l, s)| LightView {
            index: l.index,
            front: l.front_facing(r) == Sign::Positive,
            seen_somewhere: s.contains(&r),
        })
        .collect()
}

/// For each light, the polygons labelling some face of its visibility map.
pub(super) fn seen_sets(lights: &[LightResult]) -> Vec<FxHashSet<usize>> {
    lights
        .iter()
        .map(|l| l.map.faces.iter().flatten().copied().collect())
        .collect()
}
