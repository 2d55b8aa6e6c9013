//! The visibility map over the whole sphere of directions: the six sector charts glued along
//! their seams.
//!
//! A *piece* is an arrangement edge of one chart whose two faces have different labels. Pieces
//! meeting at a point where exactly two pieces end, carrying the same scene edges and the same
//! labels on the same sides, are one map edge (this removes the seams and the crossings with
//! hidden edges); every other end point is a map vertex, *real* when it is the projection of a
//! scene vertex and *apparent* otherwise. Faces are the classes of chart faces joined across
//! non-map edges and across the seams. The result satisfies Euler's formula on the sphere,
//! `V − E + F = 1 + C`, which [`VisibilityMap::build`] checks.

use super::frame::{in_seam_plane_frame, Frame, SectorId};
use super::sector::{edge_midpoint, project_edges, Label, ProjectedEdges, Sector};
use super::view::View;
use super::VisibilityError;
use crate::hash::FxHashMap;
use crate::kernel::vec3;
use crate::num::{ExactRing, Interval, RationalBackend, Sign, Q};
use crate::scene::{EdgeId, PolygonId, Scene, VertexId};
use crate::topology::UnionFind;
use std::collections::BTreeMap;

/// What defines a vertex of the visibility map.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum VertexKind {
    /// The projection of a scene vertex.
    Real(VertexId),
    /// The apparent crossing of the projections of two (or, degenerately, more) scene edges;
    /// the edges are listed sorted.
    Apparent(Vec<EdgeId>),
}

/// A vertex of the visibility map. Its direction from the eye is
/// [`VisibilityMap::direction`].
#[derive(Clone, Debug)]
pub struct MapVertex {
    /// Its symbolic definition.
    pub kind: VertexKind,
    /// The map edges ending here (an edge appears twice if both its ends are here).
    pub edges: Vec<usize>,
    /// A chart point that is the vertex: (sector index, arrangement vertex).
    site: (usize, usize),
    /// Its world direction, formed on first use.
    direction: std::sync::OnceLock<[Q; 3]>,
}

/// An edge of the visibility map: a maximal arc of the projection of one scene edge (or of
/// several collinear ones, degenerately) with the same two labels on its sides.
#[derive(Clone, Debug)]
pub struct MapEdge {
    /// The scene edges whose projection is this arc (sorted; one on generic input).
    pub curves: Vec<EdgeId>,
    /// The two end vertices, in the edge's direction.
    pub ends: [usize; 2],
    /// The label on the left (the side of `direction(ends[0]) × direction(ends[1])`).
    pub left: Label,
    /// The label on the right.
    pub right: Label,
    /// Its pieces: `(sector index, arrangement edge)` in order along the edge.
    pub pieces: Vec<(usize, usize)>,
}

/// The visibility map from a point.
#[derive(Debug)]
pub struct VisibilityMap {
    /// The frame whose cube defines the sectors.
    pub frame: Frame,
    /// The six charts.
    pub sectors: Vec<Sector>,
    /// Map vertices, ordered by their cube point.
    pub vertices: Vec<MapVertex>,
    /// Map edges.
    pub edges: Vec<MapEdge>,
    /// The label of every map face.
    pub faces: Vec<Label>,
    /// Connected components of the map's edge graph.
    pub components: usize,
    /// Number of front-facing polygons considered.
    pub front_polygons: usize,
    /// The polygons front-facing from the eye ([`View::is_front`]), sorted: what the shadow
    /// edges read off the map ask of its view, without building the view again.
    pub front_facing: Vec<PolygonId>,
}

struct Piece {
    sector: usize,
    edge: usize,
    /// Its ends' cube points, as indices into the [`CubePoints`].
    ends: [usize; 2],
    curves: Vec<EdgeId>,
    left: Label,
    right: Label,
}

/// The cube points of the pieces' ends (frame coordinates), each arrangement vertex's once,
/// with their enclosures (from the chart points' cached ones).
type CubePoints = Vec<([Q; 3], [Interval; 3])>;

impl VisibilityMap {
    /// The visibility map of `scene` from `eye` (outside every solid's interior).
    ///
    /// ```
    /// use penumbra::scene::Scene;
    /// use penumbra::visibility::VisibilityMap;
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::Q;
    /// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    /// let scene = Scene::builder().add_box(p(0, 0, 0), p(1, 1, 1)).build().unwrap();
    /// let map = VisibilityMap::build(&scene, p(3, 4, 5).coords()).unwrap();
    /// // Three faces of the box are seen: 7 vertices, 9 edges, 3 + 1 faces (background).
    /// assert_eq!((map.vertices.len(), map.edges.len(), map.faces.len()), (7, 9, 4));
    /// ```
    pub fn build(scene: &Scene, eye: &[Q; 3]) -> Result<VisibilityMap, VisibilityError> {
        let view = View::new(scene, eye);
        let (frame, projected) = choose_frame(&view)?;
        let sectors = SectorId::ALL
            .iter()
            .map(|&s| Sector::build_projected(&view, &frame, s, &projected))
            .collect::<Result<Vec<_>, _>>()?;
        let (pieces, cube) = collect_pieces(scene, &frame, &sectors)?;
        let (vertices, edges) = chain(&view, &projected, &sectors, &pieces, &cube)?;
        let (faces, _) = glue_faces(&frame, &sectors)?;
        let components = {
            let mut d = UnionFind::new(vertices.len());
            for e in &edges {
                d.union(e.ends[0], e.ends[1]);
            }
            (0..vertices.len()).filter(|&v| d.find(v) == v).count()
        };
        let (v, e, f) = (
            vertices.len() as i64,
            edges.len() as i64,
            faces.len() as i64,
        );
        if v - e + f != 1 + components as i64 {
            return Err(VisibilityError::Inconsistent(format!(
                "Euler's formula fails: V={v} E={e} F={f} C={components}"
            )));
        }
        Ok(VisibilityMap {
            frame,
            sectors,
            vertices,
            edges,
            faces,
            components,
            front_polygons: view.front.len(),
            front_facing: view
                .front
                .iter()
                .copied()
                .filter(|&p| view.is_front(p))
                .collect(),
        })
    }

    /// The direction of map vertex `v` from the eye, in world coordinates: its point on the
    /// frame's cube mapped back (formed on first use, then kept).
    ///
    /// ```
    /// use penumbra::kernel::{vec3, Point3};
    /// use penumbra::num::{RationalBackend, Q};
    /// use penumbra::scene::Scene;
    /// use penumbra::visibility::{VertexKind, VisibilityMap};
    /// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    /// let scene = Scene::builder().add_box(p(0, 0, 0), p(1, 1, 1)).build().unwrap();
    /// let eye = p(3, 4, 5);
    /// let map = VisibilityMap::build(&scene, eye.coords()).unwrap();
    /// for (v, mv) in map.vertices.iter().enumerate() {
    ///     let VertexKind::Real(w) = mv.kind else { panic!("a box alone has real vertices") };
    ///     // the direction points at the scene vertex: parallel to it, same way
    ///     let to = vec3::sub(scene.vertices[w].coords(), eye.coords());
    ///     let d = map.direction(v);
    ///     let zero = Q::from_i64_exact(0);
    ///     assert!(vec3::cross(d, &to).iter().all(|c| *c == zero));
    ///     assert!(vec3::dot(d, &to) > zero);
    /// }
    /// ```
    pub fn direction(&self, v: usize) -> &[Q; 3] {
        let mv = &self.vertices[v];
        mv.direction.get_or_init(|| {
            let (si, w) = mv.site;
            let s = &self.sectors[si];
            self.frame.direction(s.id, s.arrangement.point(w).coords())
        })
    }

    /// A direction strictly inside map edge `e`: the midpoint of its first piece (computed on
    /// demand).
    ///
    /// ```
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::Q;
    /// use penumbra::scene::Scene;
    /// use penumbra::visibility::VisibilityMap;
    /// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    /// let scene = Scene::builder().add_box(p(0, 0, 0), p(1, 1, 1)).build().unwrap();
    /// let map = VisibilityMap::build(&scene, p(3, 4, 5).coords()).unwrap();
    /// for e in 0..map.edges.len() {
    ///     // strictly between the edge's two labels: on the edge, so no label is seen there
    ///     assert_eq!(map.label_at(&map.inner(e)), None);
    /// }
    /// ```
    pub fn inner(&self, e: usize) -> [Q; 3] {
        let (si, ae) = self.edges[e].pieces[0];
        let s = &self.sectors[si];
        self.frame
            .direction(s.id, &edge_midpoint(&s.arrangement, ae))
    }

    /// Whether polygon `p` is front-facing from the map's eye: [`View::is_front`] of the view
    /// the map was built in.
    pub fn is_front(&self, p: PolygonId) -> bool {
        self.front_facing.binary_search(&p).is_ok()
    }

    /// The map's combinatorial signature: every edge as (scene edges, definition of its first
    /// end, of its second end, label on the left, label on the right), ends ordered so that the
    /// first definition is the smaller (labels swapped with them), sorted. Two maps seen from
    /// different points with equal signatures are combinatorially the same labelled map — the
    /// test of visibility-map constancy between critical points.
    pub fn signature(&self) -> Vec<(Vec<EdgeId>, VertexKind, VertexKind, Label, Label)> {
        let mut v: Vec<_> = self
            .edges
            .iter()
            .map(|e| {
                let (k0, k1) = (
                    &self.vertices[e.ends[0]].kind,
                    &self.vertices[e.ends[1]].kind,
                );
                if k0 <= k1 {
                    (
                        e.curves.clone(),
                        k0.clone(),
                        k1.clone(),
                        e.left.clone(),
                        e.right.clone(),
                    )
                } else {
                    (
                        e.curves.clone(),
                        k1.clone(),
                        k0.clone(),
                        e.right.clone(),
                        e.left.clone(),
                    )
                }
            })
            .collect();
        v.sort();
        v
    }

    /// The label seen in direction `d` (exact point location in the sector charts), or
    /// `None` when `d` lies on a map edge or vertex or on a seam.
    pub fn label_at(&self, d: &[Q; 3]) -> Option<&Label> {
        use crate::arrangement::Location;
        use crate::kernel::Point2;
        let f = self.frame.to_frame(d);
        for s in &self.sectors {
            let (i, j) = s.id.plane_axes();
            let z = if s.id.positive {
                f[s.id.axis].clone()
            } else {
                -f[s.id.axis].clone()
            };
            if z.exact_sign() != Sign::Positive || f[i].clone().abs() > z || f[j].clone().abs() > z
            {
                continue;
            }
            let p = Point2::new([f[i].clone() / z.clone(), f[j].clone() / z]);
            return match s.arrangement.locate(&p) {
                Location::Face(face) => s.labels[face].as_ref(),
                _ => None,
            };
        }
        None
    }
}

/// `v / v_k` for the first nonzero `v_k`: equal for parallel vectors, whatever their sign.
fn canonical_direction(v: &[Q; 3]) -> [Q; 3] {
    let k = (0..3).find(|&k| !v[k].is_zero()).unwrap_or(0);
    if v[k].is_zero() {
        return v.clone();
    }
    let s = v[k].clone();
    v.clone().map(|c| c / s.clone())
}

/// The first candidate frame in which no inserted edge lies in a seam plane, with the frame
/// coordinates of the edges' ends ([`project_edges`]). The first candidate (the identity) is
/// tested on its own coordinates, which the sectors need anyway; when it fails, each edge's
/// plane through the eye is computed once (edges never pass through the eye, so the plane is
/// defined, and an edge lies in a seam plane iff the two planes are equal) and the candidates'
/// seam planes are looked up among them.
fn choose_frame(view: &View) -> Result<(Frame, ProjectedEdges), VisibilityError> {
    let mut candidates = Frame::candidates();
    let first = candidates.next().ok_or(VisibilityError::NoFrame)?;
    let projected = project_edges(view, &first);
    if !projected.iter().any(|[p0, p1]| in_seam_plane_frame(p0, p1)) {
        return Ok((first, projected));
    }
    let scene = view.scene;
    let planes: crate::hash::FxHashSet<[Q; 3]> = view
        .edges
        .iter()
        .map(|&e| {
            let ed = &scene.edges[e];
            canonical_direction(&vec3::cross(&view.rel(ed.a), &view.rel(ed.b)))
        })
        .collect();
    let frame = candidates
        .find(|f| {
            f.seam_normals()
                .iter()
                .all(|n| !planes.contains(&canonical_direction(&n.map(Q::from_i64_exact))))
        })
        .ok_or(VisibilityError::NoFrame)?;
    let projected = project_edges(view, &frame);
    Ok((frame, projected))
}

fn collect_pieces(
    scene: &Scene,
    frame: &Frame,
    sectors: &[Sector],
) -> Result<(Vec<Piece>, CubePoints), VisibilityError> {
    let mut pieces = Vec::new();
    let mut cube: CubePoints = Vec::new();
    for (si, s) in sectors.iter().enumerate() {
        let arr = &s.arrangement;
        let mut slot: Vec<Option<usize>> = vec![None; arr.num_vertices()];
        for e in 0..arr.num_edges() {
            let (l, r) = arr.edge_faces(e);
            if l == 0 || r == 0 {
                continue;
            }
            let (ll, rl) = (s.labels[l].as_ref().unwrap(), s.labels[r].as_ref().unwrap());
            if ll == rl {
                continue;
            }
            let all = s.scene_curves(e);
            if all.is_empty() || s.is_seam(e) {
                return Err(VisibilityError::Inconsistent(format!(
                    "labels change across a non-scene edge in sector {si}"
                )));
            }
            // Only the edges of polygons seen beside the edge generate it: a hidden edge that
            // happens to project onto it (coplanar with the eye) is not part of the map.
            let curves: Vec<EdgeId> = all
                .iter()
                .copied()
                .filter(|&c| {
                    scene.edges[c]
                        .polygons
                        .iter()
                        .any(|q| ll.contains(q) || rl.contains(q))
                })
                .collect();
            if curves.is_empty() {
                return Err(VisibilityError::Inconsistent(format!(
                    "labels change across hidden edges only in sector {si}"
                )));
            }
            let (u, v) = arr.edge_endpoints(e);
            let ends = [u, v].map(|w| {
                *slot[w].get_or_insert_with(|| {
                    let p = arr.point(w);
                    cube.push((
                        frame.cube_point(s.id, p.coords()),
                        frame.cube_enclosure(s.id, &p.enclose()),
                    ));
                    cube.len() - 1
                })
            });
            let (left, right) = if frame.orientation_sign(s.id) == Sign::Positive {
                (ll.clone(), rl.clone())
            } else {
                (rl.clone(), ll.clone())
            };
            pieces.push(Piece {
                sector: si,
                edge: e,
                ends,
                curves,
                left,
                right,
            });
        }
    }
    Ok((pieces, cube))
}

fn pass_through(pieces: &[Piece], ends: &[(usize, usize)]) -> bool {
    if ends.len() != 2 {
        return false;
    }
    let (a, ea) = ends[0];
    let (b, eb) = ends[1];
    if a == b {
        return false;
    }
    let (pa, pb) = (&pieces[a], &pieces[b]);
    if pa.curves != pb.curves {
        return false;
    }
    // Continuing from a through the point into b: same orientation iff the ends differ.
    if ea != eb {
        pa.left == pb.left && pa.right == pb.right
    } else {
        pa.left == pb.right && pa.right == pb.left
    }
}

fn chain(
    view: &View,
    projected: &ProjectedEdges,
    sectors: &[Sector],
    pieces: &[Piece],
    cube: &CubePoints,
) -> Result<(Vec<MapVertex>, Vec<MapEdge>), VisibilityError> {
    // The pieces' end points, each cube point once, numbered in sorted order (the order
    // vertices and walks are made in); then everything below works on the numbers.
    // (the cube points sorted, the enclosures deciding first; equal points — a seam's vertex
    // in two sectors — next to each other, get one number)
    let mut order: Vec<usize> = (0..cube.len()).collect();
    let key = |c: usize| (&cube[c].0, &cube[c].1);
    order.sort_unstable_by(|&a, &b| cmp_cube_points(key(a), key(b)));
    let mut keys: Vec<&[Q; 3]> = Vec::new();
    let mut rank = vec![0; cube.len()];
    for &c in &order {
        let k = &cube[c].0;
        if keys.last() != Some(&k) {
            keys.push(k);
        }
        rank[c] = keys.len() - 1;
    }
    let piece_keys: Vec<[usize; 2]> = pieces.iter().map(|p| p.ends.map(|c| rank[c])).collect();
    let mut ends: Vec<Vec<(usize, usize)>> = vec![Vec::new(); keys.len()];
    for (i, pk) in piece_keys.iter().enumerate() {
        for (k, &key) in pk.iter().enumerate() {
            ends[key].push((i, k));
        }
    }
    let mut is_vertex: Vec<bool> = ends.iter().map(|v| !pass_through(pieces, v)).collect();
    let mut visited = vec![false; pieces.len()];
    // (pieces with their direction, first key, last key)
    type Walk = (Vec<(usize, bool)>, usize, usize);
    let mut raw_edges: Vec<Walk> = Vec::new();
    loop {
        let starts: Vec<usize> = (0..keys.len()).filter(|&k| is_vertex[k]).collect();
        for key in starts {
            for &(pi, end) in &ends[key] {
                if visited[pi] {
                    continue;
                }
                // Walk from `key` along piece pi (leaving through its other end).
                let mut walk = Vec::new();
                let (mut cur, mut from) = (pi, end);
                let last_key = loop {
                    visited[cur] = true;
                    walk.push((cur, from == 1));
                    let other = piece_keys[cur][1 - from];
                    if is_vertex[other] {
                        break other;
                    }
                    let e = &ends[other];
                    let &(next, nend) = e.iter().find(|&&(p, _)| p != cur).expect("pass-through");
                    if visited[next] {
                        break other;
                    }
                    cur = next;
                    from = nend;
                };
                raw_edges.push((walk, key, last_key));
            }
        }
        match (0..pieces.len()).find(|&i| !visited[i]) {
            None => break,
            Some(i) => {
                // A closed loop of pass-through points: promote its smallest point.
                is_vertex[piece_keys[i][0]] = true;
            }
        }
    }
    let vkeys: Vec<&[Q; 3]> = (0..keys.len())
        .filter(|&k| is_vertex[k])
        .map(|k| keys[k])
        .collect();
    let mut index = vec![usize::MAX; keys.len()];
    for (i, k) in (0..keys.len()).filter(|&k| is_vertex[k]).enumerate() {
        index[k] = i;
    }
    // each vertex's site: the chart point of one piece ending there
    let site = |key: usize| {
        let (i, k) = ends[key][0];
        let (u, v) = sectors[pieces[i].sector]
            .arrangement
            .edge_endpoints(pieces[i].edge);
        (pieces[i].sector, if k == 0 { u } else { v })
    };
    let mut vertices: Vec<MapVertex> = (0..keys.len())
        .filter(|&k| is_vertex[k])
        .map(|k| MapVertex {
            kind: VertexKind::Apparent(Vec::new()),
            edges: Vec::new(),
            site: site(k),
            direction: std::sync::OnceLock::new(),
        })
        .collect();
    let mut edges = Vec::new();
    for (walk, k0, k1) in raw_edges {
        let (p0, rev0) = walk[0];
        let first = &pieces[p0];
        let (left, right) = if rev0 {
            (first.right.clone(), first.left.clone())
        } else {
            (first.left.clone(), first.right.clone())
        };
        let id = edges.len();
        let (i0, i1) = (index[k0], index[k1]);
        vertices[i0].edges.push(id);
        vertices[i1].edges.push(id);
        edges.push(MapEdge {
            curves: first.curves.clone(),
            ends: [i0, i1],
            left,
            right,
            pieces: walk
                .iter()
                .map(|&(p, _)| (pieces[p].sector, pieces[p].edge))
                .collect(),
        });
    }
    for (v, key) in vertices.iter_mut().zip(&vkeys) {
        let mut curves: Vec<EdgeId> = v
            .edges
            .iter()
            .flat_map(|&e| edges[e].curves.clone())
            .collect();
        curves.sort_unstable();
        curves.dedup();
        v.kind = classify(view, projected, key, &curves);
    }
    Ok((vertices, edges))
}

/// The lexicographic order of two cube points, each with its enclosure (counted as
/// [`Pred::Compare`](crate::num::filter::Pred::Compare)): a coordinate whose enclosures are
/// disjoint decides, two equal point enclosures are equal coordinates, and only the rest is
/// compared exactly (every coordinate in the exact mode; in the f64 mode the enclosures'
/// decisions count as unchecked).
fn cmp_cube_points(
    a: (&[Q; 3], &[Interval; 3]),
    b: (&[Q; 3], &[Interval; 3]),
) -> std::cmp::Ordering {
    use std::cmp::Ordering;
    crate::num::filter::compare_lex(
        3,
        |k| {
            let (x, y) = (a.1[k], b.1[k]);
            if x.hi() < y.lo() {
                Some(Ordering::Less)
            } else if x.lo() > y.hi() {
                Some(Ordering::Greater)
            } else if x.lo() == x.hi() && y.lo() == y.hi() {
                // both enclosures are the one double they overlap in: the values are equal
                Some(Ordering::Equal)
            } else {
                None
            }
        },
        |k| a.0[k].cmp_exact(&b.0[k]),
    )
}

/// Whether map vertex `key` (a cube point, frame coordinates) is a scene vertex of `curves`
/// (seen at that direction) or an apparent crossing of them. A candidate vertex is real when
/// its frame coordinates `f` ([`project_edges`]) are a positive multiple of `key`: since
/// `key[a] = ±1` on the axis `a` of its sector, the multiple is `λ = ±f[a]`, and `f = λ key`
/// is two products — the same test as "direction of the vertex parallel to the map vertex's,
/// pointing the same way", on the numbers at hand.
fn classify(
    view: &View,
    projected: &ProjectedEdges,
    key: &[Q; 3],
    curves: &[EdgeId],
) -> VertexKind {
    let scene: &Scene = view.scene;
    let mut cands: Vec<(VertexId, &[Q; 3])> = curves
        .iter()
        .flat_map(|&e| {
            let i = view
                .edges
                .binary_search(&e)
                .expect("a map edge's curves are view edges");
            let ed = &scene.edges[e];
            let [p0, p1] = projected.ends(i);
            [(ed.a, &p0.f), (ed.b, &p1.f)]
        })
        .collect();
    cands.sort_unstable_by_key(|c| c.0);
    cands.dedup_by_key(|c| c.0);
    let one = Q::from_i64_exact(1);
    let minus_one = -one.clone();
    let a = (0..3)
        .find(|&i| key[i] == one || key[i] == minus_one)
        .expect("a cube point has a coordinate ±1");
    for (v, f) in cands {
        let lambda = f[a].clone() * key[a].clone(); // key[a] = ±1
        if lambda.exact_sign() == Sign::Positive
            && (0..3).all(|i| i == a || f[i] == lambda.clone() * key[i].clone())
        {
            return VertexKind::Real(v);
        }
    }
    VertexKind::Apparent(curves.to_vec())
}

/// Joins chart faces into map faces: across arrangement edges with equal labels and across
/// seams. Returns the label of each map face and the face of every `(sector, face)`.
#[allow(clippy::type_complexity)]
fn glue_faces(
    frame: &Frame,
    sectors: &[Sector],
) -> Result<(Vec<Label>, FxHashMap<(usize, usize), usize>), VisibilityError> {
    let mut base = Vec::new();
    let mut off = 0;
    for s in sectors {
        base.push(off);
        off += s.arrangement.num_faces();
    }
    let mut d = UnionFind::new(off);
    // Seam pieces grouped by cube edge: (fixed axes and values) -> (lo, hi, global face, sector).
    let mut seams: BTreeMap<(usize, [Q; 3]), Vec<(Q, Q, usize, usize)>> = BTreeMap::new();
    for (si, s) in sectors.iter().enumerate() {
        let arr = &s.arrangement;
        for e in 0..arr.num_edges() {
            let (l, r) = arr.edge_faces(e);
            if l != 0 && r != 0 {
                if s.labels[l] == s.labels[r] {
                    d.union(base[si] + l, base[si] + r);
                }
                continue;
            }
            let inner = if l == 0 { r } else { l };
            let (u, v) = arr.edge_endpoints(e);
            let ku = frame.cube_point(s.id, arr.point(u).coords());
            let kv = frame.cube_point(s.id, arr.point(v).coords());
            // The varying axis is the one where the two cube points differ.
            let a = (0..3)
                .find(|&k| ku[k] != kv[k])
                .expect("seam piece has length");
            let mut fixed = ku.clone();
            fixed[a] = Q::from_i64_exact(0);
            let (lo, hi) = if ku[a] < kv[a] {
                (ku[a].clone(), kv[a].clone())
            } else {
                (kv[a].clone(), ku[a].clone())
            };
            seams
                .entry((a, fixed))
                .or_default()
                .push((lo, hi, base[si] + inner, si));
        }
    }
    let label_of = |g: usize| -> &Option<Label> {
        let si = base.iter().rposition(|&b| b <= g).unwrap();
        &sectors[si].labels[g - base[si]]
    };
    for (_, mut list) in seams {
        list.sort_by(|x, y| x.0.cmp(&y.0).then(x.1.cmp(&y.1)));
        for i in 0..list.len() {
            for j in i + 1..list.len() {
                if list[j].0 >= list[i].1 {
                    break;
                }
                if list[j].3 != list[i].3 {
                    if label_of(list[i].2) != label_of(list[j].2) {
                        return Err(VisibilityError::Inconsistent(
                            "labels differ across a seam".into(),
                        ));
                    }
                    d.union(list[i].2, list[j].2);
                }
            }
        }
    }
    let mut class: FxHashMap<usize, usize> = FxHashMap::default();
    let mut labels = Vec::new();
    let mut of = FxHashMap::default();
    for (si, s) in sectors.iter().enumerate() {
        for f in 1..s.arrangement.num_faces() {
            let r = d.find(base[si] + f);
            let id = *class.entry(r).or_insert_with(|| {
                labels.push(s.labels[f].clone().unwrap());
                labels.len() - 1
            });
            of.insert((si, f), id);
        }
    }
    Ok((labels, of))
}
