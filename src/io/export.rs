//! `penumbra export`: the receivers' faces as a triangle mesh in ASCII PLY, with per-face
//! attributes (docs/cli.md). Each face of every receiver's arrangement is triangulated
//! exactly ([`triangulate`]: corners are the face's own vertices, the triangles' areas add up
//! to the face's area exactly); a face bounded by conic arcs or by segments with irrational
//! ends is triangulated on its boundary's exact rational polyline within 1/65536 of the
//! receiver's extent (`UnifiedArrangement::face_rings`, the report's rings). Coordinates are
//! written as the nearest f64 (the exact ones are in report.json).

use crate::kernel::{triangulate, Point2};
use crate::num::{RationalBackend, Q};
use crate::render::add_irradiance;
use crate::scene::Scene;
use crate::shadow::irradiance::Irradiance;
use crate::shadow::{FaceLight, ReceiverArrangement, Shadows};
use std::collections::BTreeMap;
use std::fmt::Write;

/// One triangle of the mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshTriangle {
    /// Indices into [`FaceMesh::vertices`], counter-clockwise seen from the receiver's outer
    /// side.
    pub corners: [usize; 3],
    /// The receiving polygon.
    pub receiver: usize,
    /// The face (an index into the receiver's `faces`, as in report.json).
    pub face: usize,
}

/// The receivers' faces triangulated, with each face's attributes.
#[derive(Clone, Debug, PartialEq)]
pub struct FaceMesh {
    /// Exact vertices (shared within a receiver).
    pub vertices: Vec<[Q; 3]>,
    /// The triangles, receiver by receiver, face by face.
    pub triangles: Vec<MeshTriangle>,
    /// Per receiver and face (`attributes[&(receiver, face)]`): the lights it sees and its
    /// irradiance at its sample point summed over the lights.
    pub attributes: BTreeMap<(usize, usize), (Vec<usize>, Irradiance)>,
    /// Faces left out: a curved boundary that could not be made a polyline, or rings that
    /// could not be triangulated (not met on valid input).
    pub skipped: Vec<(usize, usize)>,
}

/// A polygon's outer ring and holes.
pub type Rings = (Vec<Point2<Q>>, Vec<Vec<Point2<Q>>>);

/// The exact rational rings of face `k` of receiver `ra` (its vertices on the fast path, the
/// report's polylines of curved boundaries otherwise), `None` when a curved boundary cannot
/// be made one.
pub fn face_rings(scene: &Scene, ra: &ReceiverArrangement, k: usize) -> Option<Rings> {
    let pts: Vec<Point2<Q>> = scene
        .polygon_points(ra.polygon)
        .map(|p| p.drop_axis(ra.axis))
        .collect();
    let extent = (0..2)
        .map(|i| {
            let lo = pts.iter().map(|p| p.coords()[i].clone()).min()?;
            let hi = pts.iter().map(|p| p.coords()[i].clone()).max()?;
            Some(hi - lo)
        })
        .collect::<Option<Vec<Q>>>()?
        .into_iter()
        .max()?;
    let target = extent / Q::from_i64_exact(65536);
    let rings = ra.arrangement.face_rings(ra.faces[k].face, &target)?;
    let ring = |r: &[[Q; 2]]| r.iter().map(|p| Point2::new(p.clone())).collect::<Vec<_>>();
    Some((
        ring(&rings.outer),
        rings.holes.iter().map(|h| ring(h)).collect(),
    ))
}

/// The mesh of every receiver's faces (module docs).
///
/// ```
/// use penumbra::io::export::face_mesh;
/// use penumbra::kernel::Point3;
/// use penumbra::num::Q;
/// use penumbra::scene::{Light, Scene};
/// use penumbra::shadow::{scene_shadows, Options};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let scene = Scene::builder()
///     .add_lamina(vec![p(0, 0, 0), p(4, 0, 0), p(4, 4, 0), p(0, 4, 0)])
///     .add_light(Light::Point(p(2, 2, 5)))
///     .build()
///     .unwrap();
/// let s = scene_shadows(&scene, &Options::default()).unwrap();
/// let mesh = face_mesh(&scene, &s);
/// // two polygons (the lamina's two sides), one face each, two triangles each
/// assert_eq!(mesh.triangles.len(), 4);
/// assert_eq!(mesh.attributes[&(0, 0)].0, vec![0]); // the upper side sees the light
/// ```
pub fn face_mesh(scene: &Scene, shadows: &Shadows) -> FaceMesh {
    let mut mesh = FaceMesh {
        vertices: Vec::new(),
        triangles: Vec::new(),
        attributes: BTreeMap::new(),
        skipped: Vec::new(),
    };
    for ra in &shadows.receivers {
        let r = ra.polygon;
        // the chart shows the polygon from outside iff the dropped axis's normal part is positive
        let flipped = scene.polygons[r].normal[ra.axis] < Q::from_i64_exact(0);
        let mut index: BTreeMap<[Q; 2], usize> = BTreeMap::new();
        for k in 0..ra.faces.len() {
            let x = ra.sample_point(scene, k);
            let lights = ra.face_lights_at(scene, k, Some(&x));
            let e = lights
                .iter()
                .map(|l| l.irradiance_here(scene, r, &x))
                .fold(Irradiance::ZERO, add_irradiance);
            mesh.attributes
                .insert((r, k), (FaceLight::seen(&lights), e));
            let Some((outer, holes)) = face_rings(scene, ra, k) else {
                mesh.skipped.push((r, k));
                continue;
            };
            let Ok(tris) = triangulate(&outer, &holes) else {
                mesh.skipped.push((r, k));
                continue;
            };
            let all: Vec<&Point2<Q>> = outer.iter().chain(holes.iter().flatten()).collect();
            for t in tris {
                let mut corners = t.map(|i| {
                    let p = all[i];
                    *index.entry(p.coords().clone()).or_insert_with(|| {
                        mesh.vertices.push(ra.lift(scene, p));
                        mesh.vertices.len() - 1
                    })
                });
                if flipped {
                    corners.swap(1, 2);
                }
                mesh.triangles.push(MeshTriangle {
                    corners,
                    receiver: r,
                    face: k,
                });
            }
        }
    }
    mesh
}

/// The mesh as ASCII PLY: vertices `x y z` (f64), faces with `vertex_indices`, `receiver`,
/// `face`, `irradiance` (f64, at the face's sample point, summed over the lights) and the
/// list `lights_seen`.
pub fn to_ply(mesh: &FaceMesh) -> String {
    let mut out = String::new();
    out.push_str("ply\nformat ascii 1.0\n");
    out.push_str(
        "comment penumbra export: every receiver's arrangement faces, triangulated exactly\n",
    );
    out.push_str("comment coordinates are the nearest doubles to exact rationals (report.json has them exactly)\n");
    out.push_str("comment irradiance: at the face's sample point, summed over the lights (point: intensity 1; linear: 1 per unit length; area: radiance 1)\n");
    if !mesh.skipped.is_empty() {
        let _ = writeln!(out, "comment faces left out: {}", mesh.skipped.len());
    }
    let _ = writeln!(out, "element vertex {}", mesh.vertices.len());
    out.push_str("property double x\nproperty double y\nproperty double z\n");
    let _ = writeln!(out, "element face {}", mesh.triangles.len());
    out.push_str("property list uchar uint vertex_indices\nproperty uint receiver\nproperty uint face\nproperty double irradiance\nproperty list uint uint lights_seen\nend_header\n");
    for v in &mesh.vertices {
        let c = v.clone().map(|c| RationalBackend::to_f64(&c));
        let _ = writeln!(out, "{} {} {}", c[0], c[1], c[2]);
    }
    for t in &mesh.triangles {
        let (seen, e) = &mesh.attributes[&(t.receiver, t.face)];
        let _ = write!(
            out,
            "3 {} {} {} {} {} {} {}",
            t.corners[0],
            t.corners[1],
            t.corners[2],
            t.receiver,
            t.face,
            e.value,
            seen.len()
        );
        for l in seen {
            let _ = write!(out, " {l}");
        }
        out.push('\n');
    }
    out
}
