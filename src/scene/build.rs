//! The scene builder: solids and lights in, a validated [`Scene`] out.

use super::error::SceneError;
use super::geom::sgn;
use super::inside::Geometry;
use super::model::{Light, Polygon, Scene, Solid, SolidKind};
use super::validate::{check_polygon, face_error, six_volume, solid_edges};
use super::{interpenetration, lights};
use crate::hash::FxHashSet;
use crate::kernel::Point3;
use crate::num::{Sign, Q};

/// At most this many vertices in a scene (all solids together).
pub const MAX_VERTICES: usize = 1_000_000;
/// At most this many polygons in a scene (a lamina counts two).
pub const MAX_POLYGONS: usize = 1_000_000;
/// At most this many vertices in one face (simplicity is checked in quadratic time).
pub const MAX_FACE_VERTICES: usize = 4096;
/// At most this many lights.
pub const MAX_LIGHTS: usize = 10_000;

#[derive(Clone, Debug)]
struct Pending {
    kind: SolidKind,
    vertices: Vec<Point3<Q>>,
    faces: Vec<Vec<usize>>,
    bounds: Option<[Point3<Q>; 2]>,
}

/// Collects solids and lights; [`SceneBuilder::build`] validates everything.
///
/// # Example
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::Q;
/// use penumbra::scene::{Light, Scene, SceneError};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let mut b = Scene::builder();
/// b.add_box(p(0, 0, 0), p(2, 2, 2))
///     .add_box(p(0, 0, 2), p(2, 2, 4)) // stacked face to face: touching is fine
///     .add_lamina(vec![p(0, 0, 4), p(2, 0, 4), p(2, 2, 4)]) // lying on the top face
///     .add_light(Light::Point(p(1, 1, 10)));
/// let scene = b.build().unwrap();
/// assert_eq!(scene.polygons.len(), 6 + 6 + 2);
/// b.add_box(p(1, 1, 1), p(3, 3, 3)); // overlaps the first box
/// assert!(matches!(b.build(), Err(SceneError::Interpenetrating { a: 0, b: 3 })));
/// ```
#[derive(Clone, Debug, Default)]
pub struct SceneBuilder {
    solids: Vec<Pending>,
    lights: Vec<Light>,
}

/// The corner indices (bit 0: x, bit 1: y, bit 2: z set to max) of a box's faces, each
/// counter-clockwise seen from outside: -x, +x, -y, +y, -z, +z.
const BOX_FACES: [[usize; 4]; 6] = [
    [0, 4, 6, 2],
    [1, 3, 7, 5],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 2, 3, 1],
    [4, 5, 7, 6],
];

impl SceneBuilder {
    /// An empty builder.
    pub fn new() -> SceneBuilder {
        SceneBuilder::default()
    }

    /// The number of solids added so far.
    pub fn solid_count(&self) -> usize {
        self.solids.len()
    }

    /// Adds the axis-aligned box `[min, max]`: 8 vertices (vertex `i` takes `max` on axis
    /// `k` iff bit `k` of `i` is set) and 6 quadrilateral faces in the order -x, +x, -y, +y,
    /// -z, +z. `min < max` on every axis is checked by [`SceneBuilder::build`].
    pub fn add_box(&mut self, min: Point3<Q>, max: Point3<Q>) -> &mut SceneBuilder {
        let vertices = (0..8)
            .map(|i: usize| {
                Point3::new([0, 1, 2].map(|k| {
                    if i >> k & 1 == 1 {
                        max.coord(k).clone()
                    } else {
                        min.coord(k).clone()
                    }
                }))
            })
            .collect();
        let faces = BOX_FACES.iter().map(|f| f.to_vec()).collect();
        self.solids.push(Pending {
            kind: SolidKind::Box,
            vertices,
            faces,
            bounds: Some([min, max]),
        });
        self
    }

    /// Adds a lamina (a two-sided simple planar polygon): face 0 has the given vertex order,
    /// face 1 the reversed order; both share all edges.
    pub fn add_lamina(&mut self, vertices: Vec<Point3<Q>>) -> &mut SceneBuilder {
        let n = vertices.len();
        let faces = vec![(0..n).collect(), (0..n).rev().collect()];
        self.solids.push(Pending {
            kind: SolidKind::Lamina,
            vertices,
            faces,
            bounds: None,
        });
        self
    }

    /// Adds a closed polyhedron: faces index `vertices` (0-based) and are counter-clockwise
    /// seen from outside.
    pub fn add_polyhedron(
        &mut self,
        vertices: Vec<Point3<Q>>,
        faces: Vec<Vec<usize>>,
    ) -> &mut SceneBuilder {
        self.solids.push(Pending {
            kind: SolidKind::Polyhedron,
            vertices,
            faces,
            bounds: None,
        });
        self
    }

    /// Adds a mesh (e.g. read from OBJ/OFF) as one solid of kind [`SolidKind::Mesh`] per
    /// connected component (faces sharing a vertex are connected). Components are ordered by
    /// their first face; each keeps its faces in input order and its vertices in input order
    /// (renumbered from 0); vertices used by no face are dropped. A mesh with an out-of-range
    /// index or an empty face is kept whole, so that validation reports it.
    pub fn add_mesh(
        &mut self,
        vertices: Vec<Point3<Q>>,
        faces: Vec<Vec<usize>>,
    ) -> &mut SceneBuilder {
        let nv = vertices.len();
        if faces
            .iter()
            .any(|f| f.is_empty() || f.iter().any(|&i| i >= nv))
        {
            self.solids.push(Pending {
                kind: SolidKind::Mesh,
                vertices,
                faces,
                bounds: None,
            });
            return self;
        }
        let mut parent: Vec<usize> = (0..nv).collect();
        fn root(parent: &mut [usize], mut x: usize) -> usize {
            while parent[x] != x {
                parent[x] = parent[parent[x]];
                x = parent[x];
            }
            x
        }
        for f in &faces {
            for w in f.windows(2) {
                let (a, b) = (root(&mut parent, w[0]), root(&mut parent, w[1]));
                if a != b {
                    parent[a.max(b)] = a.min(b);
                }
            }
        }
        // component id by first face
        let mut comp_of_root = crate::hash::FxHashMap::default();
        let mut comps: Vec<Vec<usize>> = Vec::new();
        for (fi, f) in faces.iter().enumerate() {
            let r = root(&mut parent, f[0]);
            let c = *comp_of_root.entry(r).or_insert_with(|| {
                comps.push(Vec::new());
                comps.len() - 1
            });
            comps[c].push(fi);
        }
        for comp in comps {
            let mut used: Vec<usize> = comp
                .iter()
                .flat_map(|&fi| faces[fi].iter().copied())
                .collect();
            used.sort_unstable();
            used.dedup();
            let mut local = vec![usize::MAX; nv];
            for (li, &g) in used.iter().enumerate() {
                local[g] = li;
            }
            self.solids.push(Pending {
                kind: SolidKind::Mesh,
                vertices: used.iter().map(|&g| vertices[g].clone()).collect(),
                faces: comp
                    .iter()
                    .map(|&fi| faces[fi].iter().map(|&g| local[g]).collect())
                    .collect(),
                bounds: None,
            });
        }
        self
    }

    /// Adds a light.
    pub fn add_light(&mut self, light: Light) -> &mut SceneBuilder {
        self.lights.push(light);
        self
    }

    /// Validates everything (see `docs/scene.md` for the list and order of the checks) and
    /// builds the scene with its half-edge topology.
    pub fn build(&self) -> Result<Scene, SceneError> {
        let nv: usize = self.solids.iter().map(|s| s.vertices.len()).sum();
        if nv > MAX_VERTICES {
            return Err(too_large("vertices", MAX_VERTICES));
        }
        let np: usize = self.solids.iter().map(|s| s.faces.len()).sum();
        if np > MAX_POLYGONS {
            return Err(too_large("polygons", MAX_POLYGONS));
        }
        if self.lights.len() > MAX_LIGHTS {
            return Err(too_large("lights", MAX_LIGHTS));
        }
        let mut scene = Scene {
            vertices: Vec::with_capacity(nv),
            polygons: Vec::with_capacity(np),
            edges: Vec::new(),
            solids: Vec::with_capacity(self.solids.len()),
            lights: self.lights.clone(),
            adjacency: FxHashSet::default(),
            frames: Default::default(),
            geometry: Default::default(),
        };
        for (s, pend) in self.solids.iter().enumerate() {
            add_solid(&mut scene, s, pend)?;
        }
        for e in &scene.edges {
            let [p, q] = e.polygons;
            scene.adjacency.insert((p.min(q), p.max(q)));
        }
        for (i, l) in scene.lights.iter().enumerate() {
            lights::check_degenerate(i, l)?;
        }
        let geo = Geometry::new(&scene);
        interpenetration::check_solids(&scene, &geo)?;
        lights::check_inside(&scene, &geo)?;
        scene.geometry = Some(std::sync::Arc::new(geo));
        Ok(scene)
    }
}

impl Scene {
    /// The scene with `light` inserted at index `at` (the lights from `at` on move up by one;
    /// past the end: appended),
    /// validated as [`SceneBuilder::build`] validates lights: not degenerate, not meeting a
    /// closed solid's interior. Errors name the light by its new index.
    ///
    /// ```
    /// use penumbra::kernel::Point3;
    /// use penumbra::scene::{Light, Scene, SceneError};
    /// let p = |x, y, z| Point3::from_i64(x, y, z);
    /// let scene = Scene::builder().add_box(p(0, 0, 0), p(2, 2, 2)).build().unwrap();
    /// let lit = scene.with_light(0, Light::Point(p(1, 1, 5))).unwrap();
    /// assert_eq!(lit.lights.len(), 1);
    /// // inside the box: refused
    /// let inside = scene.with_light(0, Light::Point(p(1, 1, 1)));
    /// assert!(matches!(inside, Err(SceneError::LightInsideSolid { light: 0, solid: 0 })));
    /// assert_eq!(lit.without_light(0).lights.len(), 0);
    /// ```
    pub fn with_light(&self, at: usize, light: Light) -> Result<Scene, SceneError> {
        let at = at.min(self.lights.len());
        if self.lights.len() >= MAX_LIGHTS {
            return Err(too_large("lights", MAX_LIGHTS));
        }
        lights::check_degenerate(at, &light)?;
        let mut scene = self.clone();
        scene.lights.insert(at, light);
        let fresh;
        let geo = match &self.geometry {
            Some(g) => g.as_ref(),
            None => {
                fresh = Geometry::new(&scene);
                &fresh
            }
        };
        lights::check_light_inside(&scene, geo, at)?;
        Ok(scene)
    }

    /// The scene without light `i` (the lights after it move down by one); the scene itself
    /// when there is no light `i`.
    pub fn without_light(&self, i: usize) -> Scene {
        let mut scene = self.clone();
        if i < scene.lights.len() {
            scene.lights.remove(i);
        }
        scene
    }
}

fn too_large(what: &str, limit: usize) -> SceneError {
    SceneError::TooLarge {
        what: what.to_string(),
        limit,
    }
}

/// Validates one solid and appends it to the scene.
fn add_solid(scene: &mut Scene, s: usize, pend: &Pending) -> Result<(), SceneError> {
    if let Some([lo, hi]) = &pend.bounds {
        if let Some(axis) = (0..3).find(|&k| lo.coord(k) >= hi.coord(k)) {
            return Err(SceneError::InvertedBox { solid: s, axis });
        }
    }
    let nv = pend.vertices.len();
    let lamina = pend.kind == SolidKind::Lamina;
    let mut planes = Vec::with_capacity(pend.faces.len());
    for (fi, face) in pend.faces.iter().enumerate() {
        if face.len() > MAX_FACE_VERTICES {
            return Err(too_large(
                &format!("vertices in face {fi} of solid {s}"),
                MAX_FACE_VERTICES,
            ));
        }
        if let Some(&index) = face.iter().find(|&&i| i >= nv) {
            return Err(SceneError::VertexOutOfRange {
                solid: s,
                face: fi,
                index,
            });
        }
        let mut seen = FxHashSet::with_capacity_and_hasher(face.len(), Default::default());
        if let Some(&vertex) = face.iter().find(|&&i| !seen.insert(i)) {
            return Err(SceneError::RepeatedVertex {
                solid: s,
                face: fi,
                vertex,
            });
        }
        if lamina && fi == 1 {
            let (n, o): &([Q; 3], Q) = &planes[0];
            planes.push((n.clone().map(|c| -c), -o.clone()));
            continue;
        }
        let pts: Vec<&Point3<Q>> = face.iter().map(|&i| &pend.vertices[i]).collect();
        planes.push(check_polygon(&pts).map_err(|d| face_error(d, s, fi, face))?);
    }
    let vstart = scene.vertices.len();
    let pstart = scene.polygons.len();
    let global: Vec<Vec<usize>> = pend
        .faces
        .iter()
        .map(|f| f.iter().map(|&i| i + vstart).collect())
        .collect();
    let (edges, face_edges) = solid_edges(s, &global, pstart, vstart, scene.edges.len())?;
    if pend.kind.is_closed_volume()
        && sgn(&six_volume(planes.iter().map(|p| &p.1))) != Sign::Positive
    {
        return Err(SceneError::InvertedOrientation { solid: s });
    }
    scene.vertices.extend(pend.vertices.iter().cloned());
    for (fi, ((vertices, edges), (normal, offset))) in
        global.into_iter().zip(face_edges).zip(planes).enumerate()
    {
        scene.polygons.push(Polygon {
            solid: s,
            face: fi,
            vertices,
            edges,
            normal,
            offset,
        });
    }
    scene.edges.extend(edges);
    scene.solids.push(Solid {
        kind: pend.kind,
        polygons: pstart..scene.polygons.len(),
        vertices: vstart..scene.vertices.len(),
    });
    Ok(())
}
