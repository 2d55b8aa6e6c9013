//! The half-edge planar map and its builder.

use thiserror::Error;

/// A vertex index (`0..num_vertices`).
pub type VertexId = usize;
/// A half-edge index (`0..2 * num_edges`); the twin of `h` is `h ^ 1`, its edge is `h / 2`.
pub type HalfEdgeId = usize;
/// A face index (`0..num_faces`); face 0 is the unbounded face.
pub type FaceId = usize;

/// A broken invariant of a [`PlanarMap`] (or of the input of [`RotationSystem::new`]).
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum TopologyError {
    /// The per-half-edge arrays differ in length or have odd length (a half-edge without twin).
    #[error("half-edge arrays: {0}")]
    Shape(String),
    /// An index out of range.
    #[error("{what} index {index} out of range")]
    OutOfRange {
        /// What kind of index.
        what: &'static str,
        /// The index.
        index: usize,
    },
    /// `prev(next(h)) != h` or `next(prev(h)) != h`.
    #[error("next/prev are not inverse at half-edge {0}")]
    NextPrev(HalfEdgeId),
    /// `origin(next(h)) != origin(twin(h))`.
    #[error("origin(next({0})) is not origin(twin({0}))")]
    NextOrigin(HalfEdgeId),
    /// A half-edge and its successor lie in different faces.
    #[error("the cycle through half-edge {0} has more than one face")]
    CycleFaces(HalfEdgeId),
    /// A face lists a boundary half-edge whose face is another one.
    #[error("face {face} lists half-edge {half_edge}, which belongs to another face")]
    ForeignCycle {
        /// The face.
        face: FaceId,
        /// The listed half-edge.
        half_edge: HalfEdgeId,
    },
    /// Face 0 has an outer boundary, or a bounded face has none.
    #[error("face {0}: the unbounded face (only face 0) has no outer boundary")]
    OuterBoundary(FaceId),
    /// A boundary cycle is registered (as outer boundary or hole) `times` times, not once.
    #[error("the cycle through half-edge {half_edge} is registered {times} times")]
    CycleRegistration {
        /// A half-edge of the cycle.
        half_edge: HalfEdgeId,
        /// How often it is registered.
        times: usize,
    },
    /// A vertex without edges is not listed as isolated in exactly one face, or a vertex with
    /// edges is listed as isolated.
    #[error("vertex {0}: isolated-vertex registration")]
    Isolated(VertexId),
    /// The outgoing half-edges of a vertex are inconsistent (wrong origin, or the rotation
    /// around it does not reach all its half-edges).
    #[error("vertex {0}: rotation")]
    Rotation(VertexId),
    /// Euler's relation `V - E + F = 1 + C` fails.
    #[error("Euler: V - E + F = {v} - {e} + {f} != 1 + C = 1 + {c}")]
    Euler {
        /// Vertices.
        v: usize,
        /// Edges.
        e: usize,
        /// Faces (with the unbounded one).
        f: usize,
        /// Connected components (isolated vertices count).
        c: usize,
    },
}

#[derive(Clone, Debug, Default, PartialEq, Eq)]
struct FaceRec {
    outer: Option<HalfEdgeId>,
    holes: Vec<HalfEdgeId>,
    isolated: Vec<VertexId>,
}

/// A coordinate-free half-edge planar map: vertices, half-edges and faces.
///
/// Conventions:
/// * edge `e` has the half-edges `2e` and `2e + 1`; `twin(h) = h ^ 1`, `edge = h / 2`;
/// * `next(h)` follows `h` along the boundary of `face(h)`, the face to the *left* of `h`;
/// * `outgoing(v)` lists the half-edges leaving `v` in the map's rotation order (for an
///   embedding built by [`RotationSystem`], counter-clockwise);
/// * face 0 is the unbounded face (no outer boundary); every face may have holes (inner
///   boundary cycles, one half-edge each) and isolated vertices.
///
/// # Example
/// ```
/// use penumbra::topology::{FaceSpec, RotationSystem};
/// // a triangle 0-1-2; edges (0,1), (1,2), (2,0); CCW rotation at each vertex
/// let edges = [(0, 1), (1, 2), (2, 0)];
/// // half-edges: 0: 0->1, 1: 1->0, 2: 1->2, 3: 2->1, 4: 2->0, 5: 0->2
/// let rot = vec![vec![0, 5], vec![2, 1], vec![4, 3]];
/// let rs = RotationSystem::new(3, &edges, &rot).unwrap();
/// assert_eq!(rs.num_cycles(), 2);
/// let inner = rs.cycle_of(0); // 0 -> 2 -> 4: the CCW cycle
/// let outer = rs.cycle_of(1);
/// let faces = vec![
///     FaceSpec { outer: None, holes: vec![outer], isolated: vec![] },
///     FaceSpec { outer: Some(inner), holes: vec![], isolated: vec![] },
/// ];
/// let map = rs.into_map(faces).unwrap();
/// assert_eq!((map.num_vertices(), map.num_edges(), map.num_faces()), (3, 3, 2));
/// assert_eq!(map.cycle(0).collect::<Vec<_>>(), vec![0, 2, 4]);
/// assert!(map.validate().is_ok());
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PlanarMap {
    origin: Vec<VertexId>,
    next: Vec<HalfEdgeId>,
    prev: Vec<HalfEdgeId>,
    hface: Vec<FaceId>,
    vout: Vec<Option<HalfEdgeId>>,
    faces: Vec<FaceRec>,
}

impl PlanarMap {
    /// The vertex `h` leaves.
    pub fn origin(&self, h: HalfEdgeId) -> VertexId {
        self.origin[h]
    }
    /// The vertex `h` enters (`origin(twin(h))`).
    pub fn target(&self, h: HalfEdgeId) -> VertexId {
        self.origin[h ^ 1]
    }
    /// The opposite half-edge, `h ^ 1`.
    pub fn twin(h: HalfEdgeId) -> HalfEdgeId {
        h ^ 1
    }
    /// The successor of `h` on the boundary of its face.
    pub fn next(&self, h: HalfEdgeId) -> HalfEdgeId {
        self.next[h]
    }
    /// The predecessor of `h` on the boundary of its face.
    pub fn prev(&self, h: HalfEdgeId) -> HalfEdgeId {
        self.prev[h]
    }
    /// The face to the left of `h`.
    pub fn face(&self, h: HalfEdgeId) -> FaceId {
        self.hface[h]
    }
    /// A half-edge of the outer boundary of `f`; `None` for the unbounded face.
    pub fn outer(&self, f: FaceId) -> Option<HalfEdgeId> {
        self.faces[f].outer
    }
    /// One half-edge per inner boundary cycle (hole) of `f`.
    pub fn holes(&self, f: FaceId) -> &[HalfEdgeId] {
        &self.faces[f].holes
    }
    /// The isolated vertices inside `f`.
    pub fn isolated(&self, f: FaceId) -> &[VertexId] {
        &self.faces[f].isolated
    }
    /// One outgoing half-edge of `v`, `None` when `v` has no edges.
    pub fn any_outgoing(&self, v: VertexId) -> Option<HalfEdgeId> {
        self.vout[v]
    }
    /// The boundary cycle through `h`: `h, next(h), next(next(h)), ...` (once around).
    pub fn cycle(&self, h: HalfEdgeId) -> impl Iterator<Item = HalfEdgeId> + '_ {
        let mut cur = Some(h);
        std::iter::from_fn(move || {
            let c = cur?;
            let n = self.next[c];
            cur = if n == h { None } else { Some(n) };
            Some(c)
        })
    }
    /// The half-edges leaving `v`, in rotation order (`h`, then `twin(prev(h))`, ...).
    pub fn outgoing(&self, v: VertexId) -> impl Iterator<Item = HalfEdgeId> + '_ {
        let start = self.vout[v];
        let mut cur = start;
        std::iter::from_fn(move || {
            let c = cur?;
            let n = self.prev[c] ^ 1;
            cur = if Some(n) == start { None } else { Some(n) };
            Some(c)
        })
    }
    /// Number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.vout.len()
    }
    /// Number of edges (half the half-edges).
    pub fn num_edges(&self) -> usize {
        self.origin.len() / 2
    }
    /// Number of half-edges.
    pub fn num_half_edges(&self) -> usize {
        self.origin.len()
    }
    /// Number of faces, the unbounded one included.
    pub fn num_faces(&self) -> usize {
        self.faces.len()
    }
    /// Number of connected components (an isolated vertex is one).
    pub fn num_components(&self) -> usize {
        components(self.vout.len(), &self.origin)
    }

    /// Checks every invariant: twins (even half-edge count), `next`/`prev` inverse,
    /// `origin(next(h)) == origin(twin(h))`, every cycle has one face, every face's outer and
    /// hole cycles belong to it, every cycle is registered exactly once, face 0 alone is
    /// unbounded, isolated vertices registered once, rotation around every vertex complete,
    /// and Euler's relation `V - E + F = 1 + C`.
    pub fn validate(&self) -> Result<(), TopologyError> {
        let nh = self.origin.len();
        let nv = self.vout.len();
        let nf = self.faces.len();
        if nh % 2 != 0 {
            return Err(TopologyError::Shape(format!("odd half-edge count {nh}")));
        }
        if self.next.len() != nh || self.prev.len() != nh || self.hface.len() != nh {
            return Err(TopologyError::Shape("array lengths differ".into()));
        }
        if nf == 0 {
            return Err(TopologyError::Shape("no unbounded face".into()));
        }
        let range = |what, index, n| {
            if index < n {
                Ok(())
            } else {
                Err(TopologyError::OutOfRange { what, index })
            }
        };
        for h in 0..nh {
            range("vertex", self.origin[h], nv)?;
            range("half-edge", self.next[h], nh)?;
            range("half-edge", self.prev[h], nh)?;
            range("face", self.hface[h], nf)?;
        }
        for h in 0..nh {
            if self.prev[self.next[h]] != h || self.next[self.prev[h]] != h {
                return Err(TopologyError::NextPrev(h));
            }
            if self.origin[self.next[h]] != self.origin[h ^ 1] {
                return Err(TopologyError::NextOrigin(h));
            }
            if self.hface[self.next[h]] != self.hface[h] {
                return Err(TopologyError::CycleFaces(h));
            }
        }
        // cycles and their registrations
        let mut cyc = vec![usize::MAX; nh];
        let mut reps = Vec::new();
        for h in 0..nh {
            if cyc[h] == usize::MAX {
                let c = reps.len();
                reps.push(h);
                let mut g = h;
                loop {
                    cyc[g] = c;
                    g = self.next[g];
                    if g == h {
                        break;
                    }
                }
            }
        }
        let mut reg = vec![0usize; reps.len()];
        let mut iso_reg = vec![0usize; nv];
        for (f, rec) in self.faces.iter().enumerate() {
            if rec.outer.is_some() != (f != 0) {
                return Err(TopologyError::OuterBoundary(f));
            }
            for &h in rec.outer.iter().chain(rec.holes.iter()) {
                range("half-edge", h, nh)?;
                if self.hface[h] != f {
                    return Err(TopologyError::ForeignCycle {
                        face: f,
                        half_edge: h,
                    });
                }
                reg[cyc[h]] += 1;
            }
            for &v in &rec.isolated {
                range("vertex", v, nv)?;
                iso_reg[v] += 1;
            }
        }
        for (c, &n) in reg.iter().enumerate() {
            if n != 1 {
                return Err(TopologyError::CycleRegistration {
                    half_edge: reps[c],
                    times: n,
                });
            }
        }
        // vertices: rotation complete, isolated registration
        let mut deg = vec![0usize; nv];
        for h in 0..nh {
            deg[self.origin[h]] += 1;
        }
        for v in 0..nv {
            match self.vout[v] {
                None => {
                    if deg[v] != 0 || iso_reg[v] != 1 {
                        return Err(TopologyError::Isolated(v));
                    }
                }
                Some(h) => {
                    range("half-edge", h, nh)?;
                    if iso_reg[v] != 0 {
                        return Err(TopologyError::Isolated(v));
                    }
                    if self.origin[h] != v {
                        return Err(TopologyError::Rotation(v));
                    }
                    let mut n = 0;
                    let mut g = h;
                    loop {
                        n += 1;
                        g = self.prev[g] ^ 1;
                        if g == h || n > deg[v] {
                            break;
                        }
                    }
                    if n != deg[v] {
                        return Err(TopologyError::Rotation(v));
                    }
                }
            }
        }
        let c = self.num_components();
        let e = nh / 2;
        if nv + nf != 1 + c + e {
            return Err(TopologyError::Euler { v: nv, e, f: nf, c });
        }
        Ok(())
    }
}

/// Connected components of the graph with `nv` vertices and half-edge origins `origin`.
fn components(nv: usize, origin: &[VertexId]) -> usize {
    let mut parent: Vec<usize> = (0..nv).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    let mut c = nv;
    for e in 0..origin.len() / 2 {
        let (a, b) = (
            find(&mut parent, origin[2 * e]),
            find(&mut parent, origin[2 * e + 1]),
        );
        if a != b {
            parent[a] = b;
            c -= 1;
        }
    }
    c
}

/// What the builder needs to know about one face: which boundary cycles (indices of
/// [`RotationSystem`] cycles) bound it, and its isolated vertices.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FaceSpec {
    /// The outer boundary cycle; `None` for the unbounded face (which must be first).
    pub outer: Option<usize>,
    /// The inner boundary cycles.
    pub holes: Vec<usize>,
    /// Isolated vertices inside the face.
    pub isolated: Vec<VertexId>,
}

/// The combinatorial embedding given by a rotation system: edges as vertex pairs and, at
/// every vertex, its outgoing half-edges in counter-clockwise order. It derives `next`
/// (`next(h)` is the outgoing half-edge at `target(h)` that precedes `twin(h)` in the
/// counter-clockwise order, so faces lie to the left of their half-edges) and the boundary
/// cycles; [`RotationSystem::into_map`] then takes the face assignment.
///
/// Cycles are numbered in increasing order of their smallest half-edge, and
/// [`RotationSystem::cycle_rep`] is that smallest half-edge.
#[derive(Clone, Debug)]
pub struct RotationSystem {
    origin: Vec<VertexId>,
    next: Vec<HalfEdgeId>,
    prev: Vec<HalfEdgeId>,
    vout: Vec<Option<HalfEdgeId>>,
    cycle_of: Vec<usize>,
    reps: Vec<HalfEdgeId>,
}

impl RotationSystem {
    /// Builds the rotation system. `edges[e] = (u, v)` gives half-edge `2e` from `u` to `v`
    /// and `2e + 1` back; `rotation[v]` lists every half-edge leaving `v` exactly once, in
    /// counter-clockwise order. Errors on out-of-range indices, loops, or rotations that do
    /// not list exactly the half-edges leaving each vertex.
    pub fn new(
        num_vertices: usize,
        edges: &[(VertexId, VertexId)],
        rotation: &[Vec<HalfEdgeId>],
    ) -> Result<RotationSystem, TopologyError> {
        let nh = 2 * edges.len();
        if rotation.len() != num_vertices {
            return Err(TopologyError::Shape(
                "one rotation per vertex needed".into(),
            ));
        }
        let mut origin = vec![0; nh];
        for (e, &(u, v)) in edges.iter().enumerate() {
            for w in [u, v] {
                if w >= num_vertices {
                    return Err(TopologyError::OutOfRange {
                        what: "vertex",
                        index: w,
                    });
                }
            }
            if u == v {
                return Err(TopologyError::Rotation(u));
            }
            origin[2 * e] = u;
            origin[2 * e + 1] = v;
        }
        // position of every half-edge in its vertex's rotation
        let mut seen = vec![false; nh];
        let mut cw_next = vec![usize::MAX; nh];
        let mut vout = vec![None; num_vertices];
        for (v, rot) in rotation.iter().enumerate() {
            for (i, &h) in rot.iter().enumerate() {
                if h >= nh || origin[h] != v || seen[h] {
                    return Err(TopologyError::Rotation(v));
                }
                seen[h] = true;
                let k = rot.len();
                cw_next[h] = rot[(i + k - 1) % k];
            }
            vout[v] = rot.first().copied();
        }
        if let Some(h) = seen.iter().position(|s| !s) {
            return Err(TopologyError::Rotation(origin[h]));
        }
        let next: Vec<HalfEdgeId> = (0..nh).map(|h| cw_next[h ^ 1]).collect();
        let mut prev = vec![0; nh];
        for h in 0..nh {
            prev[next[h]] = h;
        }
        let mut cycle_of = vec![usize::MAX; nh];
        let mut reps = Vec::new();
        for h in 0..nh {
            if cycle_of[h] == usize::MAX {
                let c = reps.len();
                reps.push(h);
                let mut g = h;
                loop {
                    cycle_of[g] = c;
                    g = next[g];
                    if g == h {
                        break;
                    }
                }
            }
        }
        Ok(RotationSystem {
            origin,
            next,
            prev,
            vout,
            cycle_of,
            reps,
        })
    }
    /// Number of boundary cycles.
    pub fn num_cycles(&self) -> usize {
        self.reps.len()
    }
    /// The cycle containing half-edge `h`.
    pub fn cycle_of(&self, h: HalfEdgeId) -> usize {
        self.cycle_of[h]
    }
    /// The smallest half-edge of cycle `c`.
    pub fn cycle_rep(&self, c: usize) -> HalfEdgeId {
        self.reps[c]
    }
    /// The vertex `h` leaves.
    pub fn origin(&self, h: HalfEdgeId) -> VertexId {
        self.origin[h]
    }
    /// The successor of `h` on its boundary cycle.
    pub fn next(&self, h: HalfEdgeId) -> HalfEdgeId {
        self.next[h]
    }
    /// The predecessor of `h` on its boundary cycle.
    pub fn prev(&self, h: HalfEdgeId) -> HalfEdgeId {
        self.prev[h]
    }
    /// The half-edges of the cycle through `h`, starting at `h`.
    pub fn cycle(&self, h: HalfEdgeId) -> impl Iterator<Item = HalfEdgeId> + '_ {
        let mut cur = Some(h);
        std::iter::from_fn(move || {
            let c = cur?;
            let n = self.next[c];
            cur = if n == h { None } else { Some(n) };
            Some(c)
        })
    }
    /// The planar map with the given faces (`faces[0]` is the unbounded face); every cycle
    /// must be used exactly once. The result is validated.
    pub fn into_map(self, faces: Vec<FaceSpec>) -> Result<PlanarMap, TopologyError> {
        let nh = self.origin.len();
        let mut hface = vec![usize::MAX; nh];
        let mut recs = Vec::with_capacity(faces.len());
        for (f, spec) in faces.into_iter().enumerate() {
            let mut cyc = |c: usize| -> Result<HalfEdgeId, TopologyError> {
                let rep = *self.reps.get(c).ok_or(TopologyError::OutOfRange {
                    what: "cycle",
                    index: c,
                })?;
                let mut g = rep;
                loop {
                    if hface[g] != usize::MAX {
                        return Err(TopologyError::CycleRegistration {
                            half_edge: rep,
                            times: 2,
                        });
                    }
                    hface[g] = f;
                    g = self.next[g];
                    if g == rep {
                        break;
                    }
                }
                Ok(rep)
            };
            let outer = spec.outer.map(&mut cyc).transpose()?;
            let holes = spec
                .holes
                .iter()
                .map(|&c| cyc(c))
                .collect::<Result<Vec<_>, _>>()?;
            recs.push(FaceRec {
                outer,
                holes,
                isolated: spec.isolated,
            });
        }
        if let Some(h) = hface.iter().position(|&f| f == usize::MAX) {
            return Err(TopologyError::CycleRegistration {
                half_edge: self.reps[self.cycle_of[h]],
                times: 0,
            });
        }
        let map = PlanarMap {
            origin: self.origin,
            next: self.next,
            prev: self.prev,
            hface,
            vout: self.vout,
            faces: recs,
        };
        map.validate()?;
        Ok(map)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rotation at each vertex from (vertex, CCW list of neighbours).
    fn rot_from(nv: usize, edges: &[(usize, usize)], nbrs: &[Vec<usize>]) -> Vec<Vec<usize>> {
        (0..nv)
            .map(|v| {
                nbrs[v]
                    .iter()
                    .map(|&w| {
                        let e = edges
                            .iter()
                            .position(|&(a, b)| (a, b) == (v, w) || (a, b) == (w, v))
                            .unwrap();
                        if edges[e].0 == v {
                            2 * e
                        } else {
                            2 * e + 1
                        }
                    })
                    .collect()
            })
            .collect()
    }

    /// Square 0(0,0) 1(4,0) 2(4,4) 3(0,4) with a square hole 4(1,1) 5(2,1) 6(2,2) 7(1,2).
    fn square_with_hole() -> PlanarMap {
        let edges = [
            (0, 1),
            (1, 2),
            (2, 3),
            (3, 0),
            (4, 5),
            (5, 6),
            (6, 7),
            (7, 4),
        ];
        // CCW neighbour order (by angle) at each vertex
        let nbrs = vec![
            vec![1, 3],
            vec![2, 0],
            vec![3, 1],
            vec![0, 2],
            vec![5, 7],
            vec![6, 4],
            vec![7, 5],
            vec![4, 6],
        ];
        let rot = rot_from(8, &edges, &nbrs);
        let rs = RotationSystem::new(8, &edges, &rot).unwrap();
        assert_eq!(rs.num_cycles(), 4);
        let (outer_ccw, outer_cw) = (rs.cycle_of(0), rs.cycle_of(1));
        let (hole_ccw, hole_cw) = (rs.cycle_of(8), rs.cycle_of(9));
        let faces = vec![
            FaceSpec {
                outer: None,
                holes: vec![outer_cw],
                isolated: vec![],
            },
            FaceSpec {
                outer: Some(outer_ccw),
                holes: vec![hole_cw],
                isolated: vec![],
            },
            FaceSpec {
                outer: Some(hole_ccw),
                holes: vec![],
                isolated: vec![],
            },
        ];
        rs.into_map(faces).unwrap()
    }

    #[test]
    fn square_with_hole_is_valid() {
        let m = square_with_hole();
        assert_eq!(m.validate(), Ok(()));
        assert_eq!((m.num_vertices(), m.num_edges(), m.num_faces()), (8, 8, 3));
        assert_eq!(m.num_components(), 2);
        assert_eq!(m.cycle(0).collect::<Vec<_>>(), vec![0, 2, 4, 6]);
        assert_eq!(m.holes(1).len(), 1);
        assert_eq!(m.outer(0), None);
        assert_eq!(m.outgoing(0).collect::<Vec<_>>(), vec![0, 7]);
        for h in 0..m.num_half_edges() {
            assert_eq!(m.prev(m.next(h)), h);
            assert_eq!(m.origin(m.next(h)), m.target(h));
        }
    }

    #[test]
    fn two_triangles_and_an_isolated_vertex() {
        // triangles 0,1,2 and 3,4,5 (both CCW as listed), isolated vertex 6 outside
        let edges = [(0, 1), (1, 2), (2, 0), (3, 4), (4, 5), (5, 3)];
        let nbrs = vec![
            vec![1, 2],
            vec![2, 0],
            vec![0, 1],
            vec![4, 5],
            vec![5, 3],
            vec![3, 4],
            vec![],
        ];
        let rot = rot_from(7, &edges, &nbrs);
        let rs = RotationSystem::new(7, &edges, &rot).unwrap();
        assert_eq!(rs.num_cycles(), 4);
        let faces = vec![
            FaceSpec {
                outer: None,
                holes: vec![rs.cycle_of(1), rs.cycle_of(7)],
                isolated: vec![6],
            },
            FaceSpec {
                outer: Some(rs.cycle_of(0)),
                ..FaceSpec::default()
            },
            FaceSpec {
                outer: Some(rs.cycle_of(6)),
                ..FaceSpec::default()
            },
        ];
        let m = rs.into_map(faces).unwrap();
        assert_eq!(m.validate(), Ok(()));
        assert_eq!(m.num_components(), 3);
        assert_eq!(m.isolated(0), &[6]);
        assert_eq!(m.outgoing(6).count(), 0);
    }

    #[test]
    fn lone_isolated_vertex() {
        let rs = RotationSystem::new(1, &[], &[vec![]]).unwrap();
        let m = rs
            .into_map(vec![FaceSpec {
                outer: None,
                holes: vec![],
                isolated: vec![0],
            }])
            .unwrap();
        assert_eq!(m.validate(), Ok(()));
        assert_eq!((m.num_vertices(), m.num_edges(), m.num_faces()), (1, 0, 1));
    }

    #[test]
    fn rejects_missing_twin() {
        let mut m = square_with_hole();
        m.origin.push(0);
        m.next.push(0);
        m.prev.push(0);
        m.hface.push(0);
        assert!(matches!(m.validate(), Err(TopologyError::Shape(_))));
    }

    #[test]
    fn rejects_next_prev_not_inverse() {
        let mut m = square_with_hole();
        m.prev[2] = 4;
        assert!(matches!(m.validate(), Err(TopologyError::NextPrev(_))));
    }

    #[test]
    fn rejects_next_origin_mismatch() {
        let mut m = square_with_hole();
        // swap the successors of two half-edges of different cycles (keeps next/prev inverse)
        let (a, b) = (0, 8);
        let (na, nb) = (m.next[a], m.next[b]);
        m.next[a] = nb;
        m.next[b] = na;
        m.prev[nb] = a;
        m.prev[na] = b;
        assert!(matches!(m.validate(), Err(TopologyError::NextOrigin(_))));
    }

    #[test]
    fn rejects_cycle_with_two_faces() {
        let mut m = square_with_hole();
        m.hface[2] = 0;
        assert!(matches!(m.validate(), Err(TopologyError::CycleFaces(_))));
    }

    #[test]
    fn rejects_foreign_boundary() {
        let mut m = square_with_hole();
        m.faces[2].outer = Some(1); // half-edge 1 lies in face 0
        assert!(matches!(
            m.validate(),
            Err(TopologyError::ForeignCycle { face: 2, .. })
        ));
    }

    #[test]
    fn rejects_cycle_registered_twice() {
        let mut m = square_with_hole();
        m.faces[1].holes.push(11); // the hole cycle (9, 15, 13, 11) again
        assert!(matches!(
            m.validate(),
            Err(TopologyError::CycleRegistration { times: 2, .. })
        ));
    }

    #[test]
    fn rejects_unregistered_cycle() {
        let mut m = square_with_hole();
        m.faces[1].holes.clear();
        assert!(matches!(
            m.validate(),
            Err(TopologyError::CycleRegistration { times: 0, .. })
        ));
    }

    #[test]
    fn rejects_bounded_face_without_outer() {
        let mut m = square_with_hole();
        m.faces[0].outer = Some(1);
        assert!(matches!(m.validate(), Err(TopologyError::OuterBoundary(0))));
    }

    #[test]
    fn rejects_isolated_vertex_misregistered() {
        let mut m = square_with_hole();
        m.faces[0].isolated.push(3); // vertex 3 has edges
        assert!(matches!(m.validate(), Err(TopologyError::Isolated(3))));
    }

    #[test]
    fn rejects_broken_rotation() {
        let mut m = square_with_hole();
        m.vout[0] = Some(2); // half-edge 2 leaves vertex 1
        assert!(matches!(m.validate(), Err(TopologyError::Rotation(0))));
    }

    #[test]
    fn rejects_euler_violation() {
        // claim the hole is the outer boundary of nothing: merge faces 1 and 2 into one face
        // whose outer boundary is the square and which has the hole's both cycles as holes
        let mut m = square_with_hole();
        let hole_ccw = m.faces[2].outer.unwrap();
        m.faces.pop();
        m.faces[1].holes.push(hole_ccw);
        for f in m.hface.iter_mut() {
            if *f == 2 {
                *f = 1;
            }
        }
        assert!(matches!(m.validate(), Err(TopologyError::Euler { .. })));
    }

    #[test]
    fn builder_rejects_bad_rotation() {
        let edges = [(0, 1)];
        assert!(RotationSystem::new(2, &edges, &[vec![0], vec![0]]).is_err());
        assert!(RotationSystem::new(2, &edges, &[vec![0], vec![]]).is_err());
        assert!(RotationSystem::new(2, &[(0, 0)], &[vec![0, 1], vec![]]).is_err());
    }
}
