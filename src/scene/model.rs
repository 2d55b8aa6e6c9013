//! The scene data model: solids, their polygons, the half-edge topology and the lights.

use crate::hash::FxHashSet;
use crate::kernel::{vec3, Point3};
use crate::num::{filter, ExactRing, Interval, Sign, Q};
use std::ops::Range;

/// Index into [`Scene::vertices`].
pub type VertexId = usize;
/// Index into [`Scene::polygons`].
pub type PolygonId = usize;
/// Index into [`Scene::edges`].
pub type EdgeId = usize;

/// A validated scene: closed solids and laminae, with their face topology, and lights.
///
/// Built by [`Scene::builder`] or loaded by [`Scene::from_json_str`] / [`Scene::load`]; a
/// `Scene` value has passed every check listed in `docs/scene.md`.
#[derive(Clone, Debug)]
pub struct Scene {
    /// Vertices of all solids; solids never share vertex ids.
    pub vertices: Vec<Point3<Q>>,
    /// All faces of all solids, solid by solid, in input face order.
    pub polygons: Vec<Polygon>,
    /// Every undirected edge once.
    pub edges: Vec<SceneEdge>,
    /// The solids.
    pub solids: Vec<Solid>,
    /// The lights.
    pub lights: Vec<Light>,
    /// Pairs `(p, q)`, `p < q`, of polygons sharing an edge.
    pub(crate) adjacency: FxHashSet<(PolygonId, PolygonId)>,
    /// The frames of the lights at infinity, made on first use ([`Scene::distant_frame`]).
    pub(crate) frames: super::distant::FrameCache,
    /// The solids' face geometry the validation uses (boxes, projected polygons), made once at
    /// build time and shared by clones: it does not depend on the lights, so a light inserted
    /// later ([`Scene::with_light`]) is checked against it without deriving it again. `None`
    /// where the vertices were moved after the build (a distant light's frame).
    pub(crate) geometry: Option<std::sync::Arc<super::inside::Geometry>>,
}

/// One face of a solid: a simple planar polygon.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Polygon {
    /// Index into [`Scene::solids`].
    pub solid: usize,
    /// Index of the face within its solid.
    pub face: usize,
    /// Counter-clockwise seen from outside (from the side `normal` points to).
    pub vertices: Vec<VertexId>,
    /// `edges[i]` joins `vertices[i]` and `vertices[(i + 1) % n]`.
    pub edges: Vec<EdgeId>,
    /// Outward normal, exact, not normalised (Newell's normal: twice the area vector).
    pub normal: [Q; 3],
    /// The plane is `normal · x = offset`.
    pub offset: Q,
}

impl Polygon {
    /// `normal · x − offset`: positive when `x` is strictly on the outer side of the polygon's
    /// plane, zero in the plane (a multiple of the signed distance).
    ///
    /// ```
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::{ExactRing, Sign, Q};
    /// use penumbra::scene::Scene;
    /// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    /// let scene = Scene::builder().add_box(p(0, 0, 0), p(1, 1, 1)).build().unwrap();
    /// // the box's top face z = 1 (outward normal +z)
    /// let up = |f: &&penumbra::scene::Polygon| f.normal[2].exact_sign() == Sign::Positive;
    /// let top = scene.polygons.iter().find(up).unwrap();
    /// assert_eq!(top.signed_offset(p(0, 0, 3).coords()).exact_sign(), Sign::Positive);
    /// assert!(top.signed_offset(p(5, 7, 1).coords()).is_zero());
    /// ```
    pub fn signed_offset(&self, x: &[Q; 3]) -> Q {
        vec3::dot(&self.normal, x) - self.offset.clone()
    }

    /// The exact sign of [`Polygon::signed_offset`] at `x`: outward-rounded intervals decide
    /// when their enclosure excludes zero, else the exact value (counted as an
    /// [`Pred::Orient3d`](crate::num::filter::Pred::Orient3d) decision: the side of a plane).
    ///
    /// ```
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::{ExactRing, Q, RationalBackend, Sign};
    /// use penumbra::scene::Scene;
    /// let p = |x, y, z| Point3::from_i64(x, y, z);
    /// let scene = Scene::builder().add_box(p(0, 0, 0), p(1, 1, 3)).build().unwrap();
    /// let up = |f: &&penumbra::scene::Polygon| f.normal[2].exact_sign() == Sign::Positive;
    /// let top = scene.polygons.iter().find(up).unwrap();
    /// let third = Q::from_ratio(1, 3);
    /// assert_eq!(top.side(&[third.clone(), third.clone(), Q::from_ratio(10, 3)]), Sign::Positive);
    /// assert_eq!(top.side(&[third.clone(), third, Q::from_i64_exact(3)]), Sign::Zero);
    /// ```
    pub fn side(&self, x: &[Q; 3]) -> Sign {
        use crate::num::filter::{arithmetic, record, Arithmetic, Pred};
        use crate::num::{Interval, Ring};
        if arithmetic() == Arithmetic::Filtered {
            let iv = |v: &[Q; 3]| v.each_ref().map(Interval::enclosing);
            let v = vec3::dot(&iv(&self.normal), &iv(x)) - Interval::enclosing(&self.offset);
            if let (true, Some(s)) = (v.is_finite(), v.sign()) {
                record(Pred::Orient3d, true);
                return s;
            }
        }
        record(Pred::Orient3d, false);
        self.signed_offset(x).exact_sign()
    }
}

/// An undirected edge and its two polygons (its two half-edges).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneEdge {
    /// The smaller vertex id.
    pub a: VertexId,
    /// The larger vertex id.
    pub b: VertexId,
    /// `polygons[0]` traverses `a -> b`, `polygons[1]` traverses `b -> a`.
    pub polygons: [PolygonId; 2],
}

/// A solid: a contiguous range of polygons and of vertices.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Solid {
    /// How it was given.
    pub kind: SolidKind,
    /// Its polygons.
    pub polygons: Range<PolygonId>,
    /// Its vertices.
    pub vertices: Range<VertexId>,
}

/// How a solid was given.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SolidKind {
    /// An axis-aligned box (6 quadrilateral faces).
    Box,
    /// A two-sided polygon: two faces of opposite orientation sharing all edges.
    Lamina,
    /// A closed polyhedron given by vertices and faces.
    Polyhedron,
    /// One connected component of an OBJ/OFF mesh file.
    Mesh,
}

impl SolidKind {
    /// Whether the solid encloses a volume (everything but a lamina).
    pub fn is_closed_volume(self) -> bool {
        self != SolidKind::Lamina
    }
}

/// A light source.
#[derive(Clone, Debug, PartialEq, Eq)]
// The variants' sizes depend on the backend (a pure-Rust rational is much larger than a GMP
// handle); lights are few, and boxing would only obscure the plain data.
#[allow(clippy::large_enum_variant)]
pub enum Light {
    /// A point light.
    Point(Point3<Q>),
    /// A segment light.
    Linear([Point3<Q>; 2]),
    /// A planar polygonal light.
    Area(Vec<Point3<Q>>),
    /// A point light at infinity: the direction towards it (exact, nonzero). Its light
    /// reaches a point `x` along the ray `x + t·d`, `t > 0`.
    Distant([Q; 3]),
    /// A polygon of directions at infinity (the sun, a window of sky): the directions towards
    /// its vertices, all in one open hemisphere, the polygon simple in the gnomonic chart
    /// ([`crate::scene::DistantFrame`]); orientation not significant.
    DistantArea(Vec<[Q; 3]>),
}

impl Light {
    /// `"point"`, `"linear"`, `"area"`, `"distant"` or `"distant_area"`.
    pub fn kind(&self) -> &'static str {
        match self {
            Light::Point(_) => "point",
            Light::Linear(_) => "linear",
            Light::Area(_) => "area",
            Light::Distant(_) => "distant",
            Light::DistantArea(_) => "distant_area",
        }
    }
    /// The light's points (one, two, or the polygon's vertices); none for a light at
    /// infinity.
    pub fn points(&self) -> &[Point3<Q>] {
        match self {
            Light::Point(p) => std::slice::from_ref(p),
            Light::Linear(s) => s,
            Light::Area(v) => v,
            Light::Distant(_) | Light::DistantArea(_) => &[],
        }
    }

    /// Whether the light is at infinity (`Distant`, `DistantArea`).
    pub fn is_distant(&self) -> bool {
        matches!(self, Light::Distant(_) | Light::DistantArea(_))
    }
}

impl Scene {
    /// Whether polygons `p` and `q` share an edge (O(1)).
    ///
    /// # Example
    /// ```
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::Q;
    /// use penumbra::scene::Scene;
    /// let scene = Scene::builder()
    ///     .add_box(Point3::<Q>::from_i64(0, 0, 0), Point3::<Q>::from_i64(1, 1, 1))
    ///     .build()
    ///     .unwrap();
    /// let n = (0..6).filter(|&q| scene.adjacent(0, q)).count();
    /// assert_eq!(n, 4); // a box face meets four others, not its opposite face nor itself
    /// ```
    pub fn adjacent(&self, p: PolygonId, q: PolygonId) -> bool {
        self.adjacency.contains(&(p.min(q), p.max(q)))
    }

    /// For every edge, the polygons (sorted) whose plane holds it — [`edge_in_plane`]
    /// for every pair at once, its own two polygons included. Planes are grouped by exact
    /// direction, so the cost is one dot product per vertex and plane direction (six for
    /// axis-aligned boxes) instead of one per edge and polygon — in interval arithmetic,
    /// exactly only where the enclosures leave it open (counted as
    /// [`Pred::Facing`](crate::num::filter::Pred::Facing); the exact mode skips the filter).
    ///
    /// [`edge_in_plane`]: Scene::edge_in_plane
    ///
    /// ```
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::Q;
    /// use penumbra::scene::Scene;
    /// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    /// let scene = Scene::builder()
    ///     .add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)])
    ///     .add_box(p(0, 0, 0), p(1, 1, 1))
    ///     .build()
    ///     .unwrap();
    /// let holding = scene.planes_holding_edges();
    /// for e in 0..scene.edges.len() {
    ///     let direct: Vec<usize> =
    ///         (0..scene.polygons.len()).filter(|&q| scene.edge_in_plane(e, q)).collect();
    ///     assert_eq!(holding[e], direct);
    /// }
    /// ```
    pub fn planes_holding_edges(&self) -> Vec<Vec<PolygonId>> {
        use std::collections::BTreeMap;
        // planes by direction (normal scaled to a first nonzero component of 1), then offset
        let mut dirs: BTreeMap<[Q; 3], BTreeMap<Q, Vec<PolygonId>>> = BTreeMap::new();
        for (p, poly) in self.polygons.iter().enumerate() {
            let Some(s) = poly.normal.iter().find(|c| !c.is_zero()) else {
                continue; // validated polygons have a normal
            };
            let n = poly.normal.clone().map(|c| c / s.clone());
            let c = poly.offset.clone() / s.clone();
            dirs.entry(n).or_default().entry(c).or_default().push(p);
        }
        let mut at: Vec<Vec<PolygonId>> = vec![Vec::new(); self.vertices.len()];
        let exact_only = filter::arithmetic() == filter::Arithmetic::Exact;
        let (mut filtered, mut exact) = (0, 0);
        for (n, planes) in &dirs {
            let ni = n.each_ref().map(Interval::enclosing);
            let offsets: Vec<Interval> = planes.keys().map(Interval::enclosing).collect();
            for (v, x) in self.vertices.iter().enumerate() {
                // the value's enclosure meets no offset's: on none of these planes
                let e = x.enclose();
                let d = ni[0] * e[0] + ni[1] * e[1] + ni[2] * e[2];
                if !exact_only && offsets.iter().all(|c| d.hi() < c.lo() || c.hi() < d.lo()) {
                    filtered += 1;
                    continue;
                }
                exact += 1;
                if let Some(ps) = planes.get(&vec3::dot(n, x.coords())) {
                    at[v].extend(ps);
                }
            }
        }
        filter::record_many(filter::Pred::Facing, filtered, exact);
        for ps in &mut at {
            ps.sort_unstable();
        }
        self.edges
            .iter()
            .map(|ed| {
                let (x, y) = (&at[ed.a], &at[ed.b]);
                x.iter()
                    .filter(|p| y.binary_search(p).is_ok())
                    .copied()
                    .collect()
            })
            .collect()
    }

    /// Whether both ends of edge `e` lie on polygon `p`'s plane.
    ///
    /// ```
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::Q;
    /// use penumbra::scene::Scene;
    /// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    /// let scene = Scene::builder()
    ///     .add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)])
    ///     .add_box(p(0, 0, 0), p(1, 1, 1))
    ///     .build()
    ///     .unwrap();
    /// // the box's feet lie on the floor's plane, its vertical edges do not
    /// let on = (0..scene.edges.len()).filter(|&e| scene.edge_in_plane(e, 0)).count();
    /// assert_eq!(on, 4 + 4); // the floor's own edges and the box's feet
    /// ```
    pub fn edge_in_plane(&self, e: EdgeId, p: PolygonId) -> bool {
        let (ed, poly) = (&self.edges[e], &self.polygons[p]);
        [ed.a, ed.b]
            .iter()
            .all(|&v| poly.signed_offset(self.vertices[v].coords()).is_zero())
    }

    /// The vertices of polygon `p`, in order.
    pub fn polygon_points(&self, p: PolygonId) -> impl Iterator<Item = &Point3<Q>> + '_ {
        self.polygons[p]
            .vertices
            .iter()
            .map(move |&v| &self.vertices[v])
    }

    /// The sign of `normal · eye - offset`: `Positive` when `eye` is strictly on the outer side
    /// of polygon `p`'s plane, `Zero` when it lies in the plane.
    pub fn is_front_facing(&self, p: PolygonId, eye: &Point3<Q>) -> Sign {
        self.polygons[p].side(eye.coords())
    }

    /// The polygons of solid `s`.
    pub fn solid_polygons(&self, s: usize) -> Range<PolygonId> {
        self.solids[s].polygons.clone()
    }
}
