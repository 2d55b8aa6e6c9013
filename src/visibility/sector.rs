//! One chart of the visibility map: the exact arrangement of the scene edges seen in one
//! sector, its faces labelled by the polygon seen first.
//!
//! Labels are found without a depth order (so cyclic overlap needs nothing special): the set
//! of polygons whose projection covers a face (its *cover*) is computed exactly once, by
//! exact ray–polygon tests at one face's sample point, and then carried across every edge of
//! the arrangement — crossing the projection of a scene edge toggles the front-facing
//! polygons of that edge. The label of a face is the set of covering polygons at least depth
//! along the ray through the face's sample point (one polygon unless coplanar faces overlap);
//! an empty label is the background.

use super::frame::{clip_frame_points, Frame, FramePoint, SectorId};
use super::view::View;
use super::VisibilityError;
use crate::arrangement::Arrangement;
use crate::kernel::{point_in_polygon_3d, Containment, Point2};
use crate::num::{Interval, RationalBackend, Q};
use crate::scene::{EdgeId, PolygonId};

/// What an input curve of a sector's arrangement is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Curve {
    /// The projection of a scene edge (clipped to the sector).
    Scene(EdgeId),
    /// A side of the sector's square (0: y = -1, 1: x = 1, 2: y = 1, 3: x = -1).
    Seam(u8),
}

/// A face label: the polygons seen first (sorted; several only when coplanar polygons overlap
/// at equal depth); empty for the background.
pub type Label = Vec<PolygonId>;

/// One sector of the visibility map.
#[derive(Debug)]
pub struct Sector {
    /// Which sector.
    pub id: SectorId,
    /// The arrangement of the clipped projected edges and the sector's square.
    pub arrangement: Arrangement,
    /// The meaning of each input curve id of the arrangement.
    pub curves: Vec<Curve>,
    /// The label of every face (`None` for the unbounded face, outside the square).
    pub labels: Vec<Option<Label>>,
}

impl Sector {
    /// Builds the chart of sector `id`.
    pub fn build(view: &View, frame: &Frame, id: SectorId) -> Result<Sector, VisibilityError> {
        Sector::build_projected(view, frame, id, &project_edges(view, frame))
    }

    /// [`Sector::build`] from the frame coordinates of `view.edges` ([`project_edges`]),
    /// computed once for the six sectors.
    pub(crate) fn build_projected(
        view: &View,
        frame: &Frame,
        id: SectorId,
        projected: &ProjectedEdges,
    ) -> Result<Sector, VisibilityError> {
        let mut segments: Vec<[Point2<Q>; 2]> = Vec::new();
        let mut curves = Vec::new();
        for (&e, [p0, p1]) in view.edges.iter().zip(projected.iter()) {
            if let Some(ends) = clip_frame_points(id, p0, p1) {
                segments.push(ends);
                curves.push(Curve::Scene(e));
            }
        }
        let c = |x: i64, y: i64| Point2::<Q>::from_i64(x, y);
        let square = [c(-1, -1), c(1, -1), c(1, 1), c(-1, 1)];
        for k in 0..4 {
            segments.push([square[k].clone(), square[(k + 1) % 4].clone()]);
            curves.push(Curve::Seam(k as u8));
        }
        let arrangement = Arrangement::build(&segments, &[]);
        let labels = label_faces(view, frame, id, &arrangement, &curves)?;
        Ok(Sector {
            id,
            arrangement,
            curves,
            labels,
        })
    }

    /// The scene edges among the curves covering arrangement edge `e`.
    pub fn scene_curves(&self, e: usize) -> Vec<EdgeId> {
        let mut v: Vec<EdgeId> = self
            .arrangement
            .edge_curves(e)
            .iter()
            .filter_map(|&c| match self.curves[c as usize] {
                Curve::Scene(s) => Some(s),
                Curve::Seam(_) => None,
            })
            .collect();
        v.sort_unstable();
        v.dedup();
        v
    }

    /// Whether arrangement edge `e` lies on the sector's square.
    pub fn is_seam(&self, e: usize) -> bool {
        self.arrangement
            .edge_curves(e)
            .iter()
            .any(|&c| matches!(self.curves[c as usize], Curve::Seam(_)))
    }
}

/// The frame points ([`FramePoint`]: coordinates `M (v − eye)` with their sums and
/// differences) of the ends of every edge of `view.edges`, each scene vertex computed once.
#[derive(Debug)]
pub(crate) struct ProjectedEdges {
    points: Vec<FramePoint>,
    /// Per edge of `view.edges` (same order), its ends' indices into `points`.
    ends: Vec<[usize; 2]>,
}

impl ProjectedEdges {
    /// The ends of the `i`-th edge of `view.edges`.
    pub(crate) fn ends(&self, i: usize) -> [&FramePoint; 2] {
        self.ends[i].map(|k| &self.points[k])
    }
    /// The ends of every edge, in `view.edges` order.
    pub(crate) fn iter(&self) -> impl Iterator<Item = [&FramePoint; 2]> + '_ {
        (0..self.ends.len()).map(|i| self.ends(i))
    }
}

/// [`ProjectedEdges`] of `view` in `frame`.
pub(crate) fn project_edges(view: &View, frame: &Frame) -> ProjectedEdges {
    let mut index: Vec<Option<usize>> = vec![None; view.scene.vertices.len()];
    let mut points = Vec::new();
    let mut get = |v: usize| -> usize {
        *index[v].get_or_insert_with(|| {
            points.push(FramePoint::new(frame.to_frame(&view.rel(v))));
            points.len() - 1
        })
    };
    let ends = view
        .edges
        .iter()
        .map(|&e| {
            let ed = &view.scene.edges[e];
            [get(ed.a), get(ed.b)]
        })
        .collect();
    ProjectedEdges { points, ends }
}

fn sym_diff(a: &[PolygonId], b: &[PolygonId]) -> Vec<PolygonId> {
    let (mut i, mut j) = (0, 0);
    let mut out = Vec::with_capacity(a.len() + b.len());
    while i < a.len() || j < b.len() {
        if j == b.len() || (i < a.len() && a[i] < b[j]) {
            out.push(a[i]);
            i += 1;
        } else if i == a.len() || b[j] < a[i] {
            out.push(b[j]);
            j += 1;
        } else {
            i += 1;
            j += 1;
        }
    }
    out
}

/// The midpoint of arrangement edge `e` (a point interior to it, on no other edge).
pub(crate) fn edge_midpoint(arr: &Arrangement, e: usize) -> [Q; 2] {
    let (u, v) = arr.edge_endpoints(e);
    let (a, b) = (arr.point(u).coords(), arr.point(v).coords());
    let two = Q::from_i64_exact(2);
    [0, 1].map(|k| (a[k].clone() + &b[k]) / &two)
}

/// The label of face `f` whose cover is `cover`.
///
/// A cover of at most one polygon is its own label (a covering polygon is met ahead). For an
/// overlap, the depth order of the covering polygons is the same at every point of the open
/// face (scenes do not interpenetrate, so two covering polygons meet at an interior direction
/// only where they coincide) and, by continuity, weakly the same on its boundary: a polygon
/// strictly nearest at the midpoint of one boundary edge is the label. Only a tie there (a
/// coplanar overlap, or polygons touching along that edge) needs a point strictly inside.
fn label_of(
    view: &View,
    frame: &Frame,
    id: SectorId,
    arr: &Arrangement,
    f: usize,
    cover: Vec<PolygonId>,
) -> Label {
    if cover.len() <= 1 {
        return cover;
    }
    if let Some(&e) = arr.face_edges(f).first() {
        // the midpoint's enclosure first: the exact midpoint only if the depths need it
        let (u, v) = arr.edge_endpoints(e);
        let (a, b) = (arr.point(u).enclose(), arr.point(v).enclose());
        let half = Interval::point(0.5);
        let m = [0, 1].map(|k| (a[k] + b[k]) * half);
        let at_edge = view.nearest_enclosed(&cover, &frame.direction_enclosure(id, &m), || {
            frame.direction(id, &edge_midpoint(arr, e))
        });
        if at_edge.len() == 1 {
            debug_assert_eq!(
                at_edge,
                view.nearest(&cover, &frame.direction(id, arr.sample_point(f).coords())),
                "face {f}: the label at an edge midpoint differs from the one inside"
            );
            return at_edge;
        }
    }
    let s2 = arr.sample_point(f);
    view.nearest_enclosed(
        &cover,
        &frame.direction_enclosure(id, &s2.enclose()),
        || frame.direction(id, s2.coords()),
    )
}

/// The front-facing polygons whose projection contains direction `d` (strictly inside), by
/// exact ray–polygon tests.
fn cover_at(view: &View, d: &[Q; 3]) -> Result<Vec<PolygonId>, VisibilityError> {
    let mut out = Vec::new();
    let di = d.each_ref().map(Interval::enclosing);
    for &p in &view.front {
        if !view.may_hit(p, &di) {
            continue;
        }
        let Some(x) = view.hit(p, d) else { continue };
        let pts: Vec<_> = view.scene.polygon_points(p).collect();
        match point_in_polygon_3d(&x, &pts, &view.scene.polygons[p].normal) {
            Containment::Inside => out.push(p),
            Containment::Outside => {}
            Containment::Boundary => {
                return Err(VisibilityError::Inconsistent(
                    "anchor sample on a polygon boundary".into(),
                ))
            }
        }
    }
    Ok(out)
}

fn label_faces(
    view: &View,
    frame: &Frame,
    id: SectorId,
    arr: &Arrangement,
    curves: &[Curve],
) -> Result<Vec<Option<Label>>, VisibilityError> {
    let nf = arr.num_faces();
    let ne = arr.num_edges();
    // What crossing each edge toggles, once per edge.
    let toggles: Vec<Vec<PolygonId>> = (0..ne)
        .map(|e| {
            let mut t: Vec<PolygonId> = Vec::new();
            for &c in arr.edge_curves(e) {
                if let Curve::Scene(se) = curves[c as usize] {
                    t = sym_diff(&t, &view.edge_front[&se]);
                }
            }
            t
        })
        .collect();
    let mut cover: Vec<Option<Vec<PolygonId>>> = vec![None; nf];
    let mut stack = Vec::new();
    for start in 1..nf {
        if cover[start].is_some() {
            continue;
        }
        let s2 = arr.sample_point(start);
        let d = frame.direction(id, s2.coords());
        cover[start] = Some(cover_at(view, &d)?);
        stack.push(start);
        while let Some(f) = stack.pop() {
            for e in arr.face_edges(f) {
                let (l, r) = arr.edge_faces(e);
                if l == r {
                    continue;
                }
                let g = if l == f { r } else { l };
                if g == 0 {
                    continue;
                }
                let cg = sym_diff(cover[f].as_ref().expect("labelled"), &toggles[e]);
                match &cover[g] {
                    Some(old) => {
                        if *old != cg {
                            return Err(VisibilityError::Inconsistent(format!(
                                "cover of face {g} differs across edge {e}"
                            )));
                        }
                    }
                    None => {
                        cover[g] = Some(cg);
                        stack.push(g);
                    }
                }
            }
        }
    }
    let labels = cover
        .into_iter()
        .enumerate()
        .map(|(f, c)| Some(label_of(view, frame, id, arr, f, c?)))
        .collect();
    Ok(labels)
}
