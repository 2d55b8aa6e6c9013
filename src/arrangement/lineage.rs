//! How an arrangement rebuilt from another one ([`Arrangement::build_with_lineage`]) descends
//! from it: which of its vertices and curves the other had, and so which faces of the other
//! each of its faces lies in (after segments were added) or holds (after some were removed).

use super::Arrangement;
use crate::topology::{FaceId, UnionFind, VertexId};

/// What an arrangement rebuilt by [`Arrangement::build_with_lineage`] kept of the one before:
/// for each of its vertices the vertex of the one before at the same point, and for each of
/// its input segments the curve of the one before that is the same segment (matched as a
/// multiset, as [`Arrangement::build_reusing`] matches them).
///
/// See [`Lineage::faces_before`] for what it tells of the faces.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Lineage {
    vertex_before: Vec<Option<VertexId>>,
    curve_before: Vec<Option<u32>>,
}

impl Lineage {
    pub(super) fn new(
        vertex_before: Vec<Option<VertexId>>,
        curve_before: Vec<Option<u32>>,
    ) -> Lineage {
        Lineage {
            vertex_before,
            curve_before,
        }
    }

    /// The vertex of the arrangement before at vertex `v`'s point, when a segment both hold
    /// passes through it (so every vertex before is found after segments were added).
    pub fn vertex_before(&self, v: VertexId) -> Option<VertexId> {
        self.vertex_before.get(v).copied().flatten()
    }

    /// The curve (input segment id) of the arrangement before that input segment `c` is.
    pub fn curve_before(&self, c: u32) -> Option<u32> {
        self.curve_before.get(c as usize).copied().flatten()
    }

    /// For each face of `after` (built from `before` with this lineage), the faces of
    /// `before` it shares a side of an edge with, through the curves both hold, sorted and
    /// without repetitions.
    ///
    /// * When `after` holds every segment of `before` and more, each of its faces lies in
    ///   exactly one face of `before`, and that is the one listed. An edge of `after` along a
    ///   curve of `before` lies in an edge of `before`, found at a vertex both have (every edge
    ///   of `before` starts at one, and every face of `after` in a face `F` of `before` is
    ///   joined to one along such an edge through edges of the new segments only, which lie
    ///   inside `F`): its sides lie in that edge's sides; the faces beyond an edge of new
    ///   segments only lie in the same face of `before`.
    /// * When `after` holds some of `before`'s segments, each face of `after` is the union of
    ///   faces of `before` (the closures'), and those listed are the ones beside its edges.
    ///   On any edge of `after` every vertex is a vertex of `before`. (The unbounded faces
    ///   are listed for each other in both cases.)
    /// * With segments both added and removed the lists are not specified.
    ///
    /// Linear in the size of `after`, plus the degrees in `before` of the vertices met.
    ///
    /// ```
    /// use penumbra::arrangement::Arrangement;
    /// use penumbra::kernel::Point2;
    /// use penumbra::num::Q;
    /// let p = |x, y| Point2::<Q>::from_i64(x, y);
    /// let square = vec![
    ///     [p(0, 0), p(4, 0)], [p(4, 0), p(4, 4)], [p(4, 4), p(0, 4)], [p(0, 4), p(0, 0)],
    /// ];
    /// let mut cut = square.clone();
    /// cut.push([p(0, 0), p(4, 4)]);
    /// cut.push([p(0, 4), p(4, 0)]); // both diagonals: four triangles
    /// let four = Arrangement::build(&cut, &[]);
    /// // removing the diagonals merges the four triangles into the square
    /// let (one, lineage) = Arrangement::build_with_lineage(&square, &[], &four);
    /// assert_eq!(lineage.unwrap().faces_before(&one, &four), vec![vec![0], vec![1, 2, 3, 4]]);
    /// ```
    pub fn faces_before(&self, after: &Arrangement, before: &Arrangement) -> Vec<Vec<FaceId>> {
        // the unbounded faces hold each other's far parts
        let mut links: Vec<(FaceId, FaceId)> = vec![(0, 0)];
        let mut joins: Vec<(FaceId, FaceId)> = Vec::new();
        for (e, &(u, v)) in after.edges.iter().enumerate() {
            let (left, right) = after.edge_faces(e);
            let old = after.curves[e].iter().find_map(|&c| self.curve_before(c));
            let Some(c) = old else {
                // new segments only: inside one face of `before`
                joins.push((left, right));
                continue;
            };
            // the edge of `before` along `c` out of a common end, in the same direction
            // (half-edge 2e runs from the first endpoint, the smaller one)
            let along = |w: VertexId, up: bool| {
                before.rotation[w]
                    .iter()
                    .find(|&&h| (h % 2 == 0) == up && before.curves[h / 2].contains(&c))
                    .map(|&h| h / 2)
            };
            let found = match (self.vertex_before(u), self.vertex_before(v)) {
                (Some(w), _) => along(w, true),
                (None, Some(w)) => along(w, false),
                (None, None) => None,
            };
            if let Some(g) = found {
                let (bl, br) = before.edge_faces(g);
                links.push((left, bl));
                links.push((right, br));
            }
        }
        faces_linked(after.num_faces(), &links, &joins)
    }
}

/// For each of `nf` faces, the faces before it is linked to (`links`: pairs (face, face
/// before) sharing a side of an edge), directly or through faces joined to it (`joins`:
/// pairs of faces on the two sides of an edge of new curves only, within one face before),
/// sorted and without repetitions: a union–find over the joins.
pub(super) fn faces_linked(
    nf: usize,
    links: &[(FaceId, FaceId)],
    joins: &[(FaceId, FaceId)],
) -> Vec<Vec<FaceId>> {
    let mut joined = UnionFind::new(nf);
    for &(a, b) in joins {
        joined.union(a, b);
    }
    let mut of_root: Vec<Vec<FaceId>> = vec![Vec::new(); nf];
    for &(f, g) in links {
        of_root[joined.find(f)].push(g);
    }
    for l in &mut of_root {
        l.sort_unstable();
        l.dedup();
    }
    (0..nf).map(|f| of_root[joined.find(f)].clone()).collect()
}
