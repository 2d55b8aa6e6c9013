//! Layer 6 — shadow edges and their arrangements on the receivers (paper §2.2–2.3).
//!
//! [`point_light_shadows`] runs the point-light pipeline on a scene:
//! 1. the visibility map from every point light ([`VisibilityMap`]);
//! 2. the shadow edges read off each map ([`ShadowEdge`]): for every map edge, every polygon
//!    seen on one side only and continuing across it receives a shadow edge from the nearer
//!    polygon whose boundary the edge is — which contains the paper's rule (no shadow edge
//!    towards the background or between polygons adjacent along the edge) and also handles
//!    contact (an edge lying on the receiver) and coplanar overlap exactly;
//! 3. one arrangement per receiving polygon holding the shadow edges of all lights, every face
//!    labelled by the lights it sees ([`ReceiverArrangement`]).
//!
//! [`linear_light_shadows`] computes the shadow edges of one linear light (§3): its
//! endpoints' point-light edges, the edges traced between critical points, segments and conic
//! arcs ([`TracedEdge`]), and the edges cast at planar critical points ([`PlanarEdge`]);
//! [`scene_shadows`] adds them to the same receivers' arrangements, one per receiver whatever
//! the lights ([`crate::arrangement::UnifiedArrangement`]).
//!
//! Effects on demand: a light contributes nothing to a polygon facing away from it, and only
//! polygons with shadow edges or seen by a light get more than their boundary.

mod area_eee;
mod area_mesh;
mod area_move;
mod area_view;
mod backprojection;
mod closing;
mod contact;
mod contour;
mod distant;
mod face_lights;
mod face_plane;
pub mod irradiance;
mod limit;
mod linear;
mod linear_receiver;
mod model;
mod point;
mod pool;
mod progress;
use progress::Counter;
mod receiver;
mod seam;
mod shaft;
mod touch;

pub use area_mesh::{
    area_mesh, area_mesh_with, view_signature, AreaEdge, AreaEvent, AreaFace, AreaLine, AreaMesh,
    AreaOptions, EeeCounts, FixedPoint, FixedSegment,
};
pub use area_view::{visible_region, AreaDelimiter, AreaView, VisiblePolygon, VisibleRing};
pub use backprojection::{visible_parts, LightDelimiter, VisiblePart};
pub use contact::{ContactEdge, ContactEnd};
pub use distant::visible_region as distant_visible_region;
pub use face_lights::{FaceLights, FaceSample};
pub use linear::{
    linear_light_shadows, on_conic, LinearShadows, LinearStats, PlanarEdge, TraceCurve, TraceEnd,
    TraceGenerator, TracedEdge,
};
pub use linear_receiver::{edge_curve, edge_piece, linear_edges_by_receiver, LinearEdgeRef};
pub use model::{Model, ModelError};
pub use point::{
    lit_left, lit_left_in, lit_side, real_vertex, shadow_edges, Delimiter, ShadowEdge,
};
pub use progress::{Progress, Stage};
pub use receiver::{
    degree_histogram, AreaEdgeRef, ArrangementFailure, FaceLight, LightView, ReceiverArrangement,
    ReceiverFace,
};
pub use seam::free_parts;
pub use touch::TouchEdge;

use crate::num::filter::{self, Arithmetic, Stats};
use crate::num::Q;
use crate::scene::{DistantFrame, Light, Scene};
use crate::visibility::{VisibilityError, VisibilityMap};
use rayon::prelude::*;
use std::sync::Arc;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Why shadows could not be computed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ShadowError {
    /// The light kind is not supported by this pipeline yet.
    UnsupportedLight {
        /// Index into the scene's lights.
        light: usize,
        /// `"linear"` or `"area"`.
        kind: &'static str,
    },
    /// The visibility map failed an invariant.
    Visibility(VisibilityError),
    /// An internal invariant failed (a bug, reported instead of a wrong answer).
    Inconsistent(String),
    /// In [`Arithmetic::F64`] mode only: the uncertified floating-point decisions contradicted
    /// each other (an invariant failed, or a step could not continue), so there is no answer.
    /// Never happens in the exact modes.
    F64Inconsistent(String),
}

impl std::fmt::Display for ShadowError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ShadowError::UnsupportedLight { light, kind } => write!(
                f,
                "light {light}: {kind} lights are not supported yet by this computation"
            ),
            ShadowError::Visibility(e) => write!(f, "{e}"),
            ShadowError::Inconsistent(m) => write!(f, "internal inconsistency: {m}"),
            ShadowError::F64Inconsistent(m) => write!(
                f,
                "plain f64 arithmetic gave inconsistent decisions (no answer in mode f64): {m}"
            ),
        }
    }
}

impl std::error::Error for ShadowError {}

impl From<VisibilityError> for ShadowError {
    fn from(e: VisibilityError) -> Self {
        ShadowError::Visibility(e)
    }
}

/// Options of the pipeline.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Worker threads (`None`: rayon's default). The output does not depend on it. Pools are
    /// kept for later calls with the same thread count and arithmetic mode (one call on a pool
    /// at a time).
    pub threads: Option<usize>,
    /// How the predicates decide (default [`Arithmetic::Filtered`]). The exact modes give
    /// identical results; [`Arithmetic::F64`] exists to measure what exactness costs.
    pub arithmetic: Arithmetic,
    /// Told how far each stage has got (a progress bar; [`Progress`]). No effect on the
    /// results.
    pub progress: Option<Progress>,
}

/// One point light's results (a finite point light, or a point light at infinity).
#[derive(Debug)]
pub struct LightResult {
    /// Index into the scene's lights.
    pub index: usize,
    /// Its position: in the scene, or for a light at infinity in its frame (the image of its
    /// direction).
    pub eye: [Q; 3],
    /// Its visibility map (in the frame's scene for a light at infinity: the scene seen from
    /// the eye there is the scene seen along the direction).
    pub map: VisibilityMap,
    /// For a light at infinity, the exact frame in which it is the finite light `eye`
    /// ([`DistantFrame`]); `None` for a finite light.
    pub frame: Option<Arc<DistantFrame>>,
    /// Per polygon, whether it faces the light ([`LightResult::front_facing`]), decided once.
    front: Vec<crate::num::Sign>,
}

impl LightResult {
    /// The map and shadow edges of point light `index` of `scene`, finite or at infinity (then
    /// computed in its frame and brought back: [`DistantFrame`]).
    pub(crate) fn compute(
        scene: &Scene,
        index: usize,
    ) -> Result<(LightResult, Vec<ShadowEdge>), ShadowError> {
        let l = LightResult::map_of(scene, index)?;
        let edges = l.shadow_edges(scene)?;
        Ok((l, edges))
    }

    /// The visibility map of point light `index` (finite or at infinity).
    fn map_of(scene: &Scene, index: usize) -> Result<LightResult, ShadowError> {
        let frame = match &scene.lights[index] {
            Light::Point(_) => None,
            Light::Distant(_) => Some(scene.distant_frame(index).ok_or_else(|| {
                ShadowError::Inconsistent(format!("light {index}: no frame at infinity"))
            })?),
            l => {
                return Err(ShadowError::UnsupportedLight {
                    light: index,
                    kind: l.kind(),
                })
            }
        };
        let in_scene = frame.as_ref().map_or(scene, |f| &f.scene);
        let Some(Light::Point(p)) = in_scene.lights.get(if frame.is_some() { 0 } else { index })
        else {
            unreachable!("a point light, in the scene or its frame")
        };
        let eye = p.coords().clone();
        let map = VisibilityMap::build(in_scene, &eye)?;
        let front = in_scene.polygons.iter().map(|p| p.side(&eye)).collect();
        Ok(LightResult {
            index,
            eye,
            map,
            frame,
            front,
        })
    }

    /// The shadow edges read off the map, in the scene's coordinates.
    fn shadow_edges(&self, scene: &Scene) -> Result<Vec<ShadowEdge>, ShadowError> {
        match &self.frame {
            None => shadow_edges(scene, self.index, &self.eye, &self.map),
            Some(f) => Ok(shadow_edges(&f.scene, self.index, &self.eye, &self.map)?
                .into_iter()
                .map(|e| distant::edge_from_frame(f, e))
                .collect()),
        }
    }

    /// Whether polygon `r` faces the light (`Positive`), is edge-on (`Zero`) or faces away
    /// (decided once, when the light's map was built; for a light at infinity in its frame).
    pub fn front_facing(&self, r: crate::scene::PolygonId) -> crate::num::Sign {
        self.front[r]
    }
}

/// Wall-clock time per stage (not part of the deterministic report unless asked for).
#[derive(Clone, Debug, Default)]
pub struct Timings {
    /// Visibility maps.
    pub visibility: Duration,
    /// Shadow edges.
    pub shadow_edges: Duration,
    /// Receiver arrangements.
    pub arrangements: Duration,
    /// Linear lights (critical points, traces, planar and endpoint edges).
    pub linear: Duration,
    /// Area lights' meshes.
    pub area: Duration,
}

/// An area light's results: its discontinuity mesh on every receiver it can reach (a point of
/// the receiver strictly in front of the light, a point of the light strictly in front of the
/// receiver), in polygon order; its shadow edges are pieces of [`Shadows::receivers`]
/// ([`ReceiverArrangement::area`]).
#[derive(Debug)]
pub struct AreaShadows {
    /// Index into the scene's lights.
    pub light: usize,
    /// One per receiver it can reach.
    pub meshes: Vec<AreaMesh>,
}

/// Everything the point-light pipeline computed.
#[derive(Debug)]
pub struct Shadows {
    /// Per point light.
    pub lights: Vec<LightResult>,
    /// All shadow edges, light by light, in map-edge order.
    pub edges: Vec<ShadowEdge>,
    /// One arrangement per polygon of the scene (in polygon order), holding the shadow edges
    /// of every light.
    pub receivers: Vec<ReceiverArrangement>,
    /// Per linear light, in scene order (empty from [`point_light_shadows`]); their shadow
    /// edges are pieces of [`Shadows::receivers`] ([`ReceiverArrangement::linear`]).
    pub linear: Vec<LinearShadows>,
    /// Per area light, in scene order (empty from [`point_light_shadows`]).
    pub area: Vec<AreaShadows>,
    /// Filtered vs exact decisions made (point and linear lights).
    pub stats: Stats,
    /// The arithmetic the predicates decided in ([`Options::arithmetic`]).
    pub arithmetic: Arithmetic,
    /// Time per stage.
    pub timings: Timings,
}

fn harvest(acc: &Mutex<Stats>) {
    let s = filter::take();
    acc.lock().expect("stats lock").merge(&s);
}

/// Exact shadows of every point light of `scene` on every polygon.
///
/// ```
/// use penumbra::scene::{Light, Scene};
/// use penumbra::shadow::{point_light_shadows, Options};
/// use penumbra::kernel::Point3;
/// use penumbra::num::Q;
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// // A unit box on a floor, lit from above one corner.
/// let scene = Scene::builder()
///     .add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)])
///     .add_box(p(0, 0, 0), p(1, 1, 1))
///     .add_light(Light::Point(p(3, 2, 5)))
///     .build()
///     .unwrap();
/// let s = point_light_shadows(&scene, &Options::default()).unwrap();
/// // The floor's upper face receives the box's shadow.
/// let floor = &s.receivers[0];
/// assert!(!floor.shadow.is_empty());
/// ```
pub fn point_light_shadows(scene: &Scene, opts: &Options) -> Result<Shadows, ShadowError> {
    pipeline(scene, opts, false)
}

/// Exact shadows of every light of `scene`: [`point_light_shadows`] for the point lights
/// (their receiver arrangements), [`linear_light_shadows`] for each linear light, and
/// [`area_mesh`] for each area light on each receiver it can reach, computed in parallel;
/// every light's edges in each receiver's one arrangement, an area light's conic arcs (EEE
/// events) among them.
///
/// ```
/// use penumbra::scene::{Light, Scene};
/// use penumbra::shadow::{scene_shadows, Options};
/// use penumbra::kernel::Point3;
/// use penumbra::num::Q;
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let scene = Scene::builder()
///     .add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)])
///     .add_box(p(0, 0, 0), p(1, 1, 1))
///     .add_light(Light::Point(p(3, 2, 5)))
///     .add_light(Light::Linear([p(3, 2, 5), p(4, 2, 5)]))
///     .build()
///     .unwrap();
/// let s = scene_shadows(&scene, &Options::default()).unwrap();
/// assert_eq!(s.lights.len(), 1); // the point light's map
/// assert_eq!(s.linear.len(), 1);
/// assert_eq!(s.linear[0].light, 1);
/// ```
pub fn scene_shadows(scene: &Scene, opts: &Options) -> Result<Shadows, ShadowError> {
    pipeline(scene, opts, true)
}

fn pipeline(scene: &Scene, opts: &Options, with_linear: bool) -> Result<Shadows, ShadowError> {
    guarded(opts.arithmetic, || {
        pipeline_in_mode(scene, opts, with_linear)
    })
}

/// Runs `f`; in [`Arithmetic::F64`] mode, where plain f64 decisions may contradict each other
/// anywhere, whatever breaks (an invariant check or an internal assertion) becomes the typed
/// error of that mode.
fn guarded<T>(
    mode: Arithmetic,
    f: impl FnOnce() -> Result<T, ShadowError>,
) -> Result<T, ShadowError> {
    if mode != Arithmetic::F64 {
        return f();
    }
    let run = std::panic::AssertUnwindSafe(f);
    match std::panic::catch_unwind(run) {
        Ok(Ok(s)) => Ok(s),
        Ok(Err(e @ ShadowError::UnsupportedLight { .. })) => Err(e),
        Ok(Err(e)) => Err(ShadowError::F64Inconsistent(e.to_string())),
        Err(panic) => Err(ShadowError::F64Inconsistent(panic_message(&*panic))),
    }
}

/// The text of a caught panic's payload.
fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "a step could not continue".to_string()
    }
}

fn pipeline_in_mode(
    scene: &Scene,
    opts: &Options,
    with_linear: bool,
) -> Result<Shadows, ShadowError> {
    let mut eyes = Vec::new();
    let mut linear = Vec::new();
    let mut area = Vec::new();
    for (i, l) in scene.lights.iter().enumerate() {
        match l {
            Light::Point(_) | Light::Distant(_) => eyes.push(i),
            Light::Linear(_) if with_linear => linear.push(i),
            Light::Area(_) | Light::DistantArea(_) if with_linear => area.push(i),
            _ => {
                return Err(ShadowError::UnsupportedLight {
                    light: i,
                    kind: l.kind(),
                })
            }
        }
    }
    let mode = opts.arithmetic;
    let pool = pool::lease(opts.threads, mode)?;
    let acc = Mutex::new(Stats::default());
    filter::take();
    let progress = opts.progress.as_ref();
    let out = pool.install(|| run(scene, &eyes, &acc, progress));
    harvest(&acc);
    let (lights, edges, mut receivers, mut timings) = out?;
    let t = Instant::now();
    // No linear light: nothing to trace (and no round trip to the workers).
    let linear: Vec<LinearShadows> = if linear.is_empty() {
        Vec::new()
    } else {
        let count = Counter::start(progress, Stage::LinearLights, linear.len());
        pool.install(|| {
            linear
                .par_iter()
                .map(|&i| {
                    let r = linear_light_shadows(scene, i);
                    harvest(&acc);
                    count.tick();
                    r
                })
                .collect::<Result<_, _>>()
        })?
    };
    timings.linear = t.elapsed();
    let t = Instant::now();
    let area = area_shadows(scene, &area, &pool, &acc, progress);
    timings.area = t.elapsed();
    if !linear.is_empty() || !area.is_empty() {
        let by_receiver = linear_edges_by_receiver(scene, &linear);
        let area_on = area_edges_by_receiver(scene, &area);
        let seen = receiver::seen_sets(&lights);
        let count = Counter::start(progress, Stage::LinearReceivers, receivers.len());
        pool.install(|| {
            receivers
                .par_iter_mut()
                .zip(by_receiver.into_par_iter().zip(area_on))
                .try_for_each(|(ra, (on, ar))| {
                    let views = receiver::light_views(&lights, &seen, ra.polygon);
                    let r = receiver::add_linear(scene, ra, &edges, &linear, on, ar, &views, None);
                    harvest(&acc);
                    count.tick();
                    r
                })
        })?;
    }
    timings.linear = t.elapsed();
    let stats = acc.into_inner().expect("stats lock");
    Ok(Shadows {
        lights,
        edges,
        receivers,
        linear,
        area,
        stats,
        arithmetic: mode,
        timings,
    })
}

/// Whether area light `light` can reach receiver `r`: a vertex of `r` strictly in front of
/// the light's plane and a vertex of the light strictly in front of `r`'s.
fn area_reaches(scene: &Scene, light: &[crate::kernel::Point3<Q>], r: usize) -> bool {
    use crate::num::{ExactRing, Sign};
    let refs: Vec<&crate::kernel::Point3<Q>> = light.iter().collect();
    let n = crate::kernel::newell_normal(&refs);
    let c = crate::kernel::vec3::dot(&n, light[0].coords());
    let poly = &scene.polygons[r];
    scene.polygon_points(r).any(|p| {
        (crate::kernel::vec3::dot(&n, p.coords()) - c.clone()).exact_sign() == Sign::Positive
    }) && light
        .iter()
        .any(|l| poly.signed_offset(l.coords()).exact_sign() == Sign::Positive)
}

/// Every area light's meshes on the receivers it can reach, (light, receiver) pairs in
/// parallel, in order.
pub(super) fn area_shadows(
    scene: &Scene,
    area: &[usize],
    pool: &rayon::ThreadPool,
    acc: &Mutex<Stats>,
    progress: Option<&Progress>,
) -> Vec<AreaShadows> {
    if area.is_empty() {
        return Vec::new();
    }
    // each light in the scene, or its frame's image if it is at infinity
    let sources: Vec<(usize, Option<Arc<DistantFrame>>)> =
        area.iter().map(|&i| (i, scene.distant_frame(i))).collect();
    let source = |k: usize| -> (&Scene, &[crate::kernel::Point3<Q>]) {
        match &sources[k].1 {
            Some(f) => (&f.scene, distant::frame_polygon(f)),
            None => match &scene.lights[sources[k].0] {
                Light::Area(pts) => (scene, pts),
                _ => unreachable!("area lights only"),
            },
        }
    };
    let pairs: Vec<(usize, usize)> = (0..sources.len())
        .flat_map(|k| {
            let (sc, pts) = source(k);
            (0..scene.polygons.len())
                .filter(move |&r| area_reaches(sc, pts, r))
                .map(move |r| (k, r))
        })
        .collect();
    let count = Counter::start(progress, Stage::AreaMeshes, pairs.len());
    let meshes: Vec<AreaMesh> = pool.install(|| {
        pairs
            .par_iter()
            .map(|&(k, r)| {
                let (sc, pts) = source(k);
                let m = area_mesh(sc, pts, r);
                let m = match &sources[k].1 {
                    None => m,
                    Some(f) => distant::mesh_from_frame(scene, f, m)
                        .expect("a mesh in a light's frame maps back to the scene"),
                };
                harvest(acc);
                count.tick();
                m
            })
            .collect()
    });
    let mut out: Vec<AreaShadows> = area
        .iter()
        .map(|&light| AreaShadows {
            light,
            meshes: Vec::new(),
        })
        .collect();
    for ((k, _), m) in pairs.into_iter().zip(meshes) {
        out[k].meshes.push(m);
    }
    out
}

/// Per receiver, the area lights' shadow edges on it.
pub(super) fn area_edges_by_receiver(scene: &Scene, area: &[AreaShadows]) -> Vec<Vec<AreaEdgeRef>> {
    let mut out: Vec<Vec<AreaEdgeRef>> = vec![Vec::new(); scene.polygons.len()];
    for a in area {
        for m in &a.meshes {
            out[m.receiver].extend(m.edges.iter().map(|e| AreaEdgeRef {
                light: a.light,
                edge: e.clone(),
            }));
        }
    }
    out
}

type RunOut = (
    Vec<LightResult>,
    Vec<ShadowEdge>,
    Vec<ReceiverArrangement>,
    Timings,
);

fn run(
    scene: &Scene,
    eyes: &[usize],
    acc: &Mutex<Stats>,
    progress: Option<&Progress>,
) -> Result<RunOut, ShadowError> {
    let mut timings = Timings::default();
    let t0 = Instant::now();
    let count = Counter::start(progress, Stage::VisibilityMaps, eyes.len());
    let lights: Vec<LightResult> = eyes
        .par_iter()
        .map(|&i| {
            let m = LightResult::map_of(scene, i);
            harvest(acc);
            count.tick();
            m
        })
        .collect::<Result<_, _>>()?;
    timings.visibility = t0.elapsed();
    let t1 = Instant::now();
    let count = Counter::start(progress, Stage::ShadowEdges, lights.len());
    let per_light: Vec<Vec<ShadowEdge>> = lights
        .par_iter()
        .map(|l| {
            let r = l.shadow_edges(scene);
            harvest(acc);
            count.tick();
            r
        })
        .collect::<Result<_, _>>()?;
    let edges: Vec<ShadowEdge> = per_light.into_iter().flatten().collect();
    timings.shadow_edges = t1.elapsed();
    let t2 = Instant::now();
    let mut by_receiver: Vec<Vec<(usize, &ShadowEdge)>> = vec![Vec::new(); scene.polygons.len()];
    for (i, e) in edges.iter().enumerate() {
        by_receiver[e.receiver].push((i, e));
    }
    let seen = receiver::seen_sets(&lights);
    let count = Counter::start(progress, Stage::Receivers, scene.polygons.len());
    let receivers: Vec<ReceiverArrangement> = (0..scene.polygons.len())
        .into_par_iter()
        .map(|r| {
            let views = receiver::light_views(&lights, &seen, r);
            let a = receiver::build(scene, r, &by_receiver[r], &views);
            harvest(acc);
            count.tick();
            a
        })
        .collect::<Result<_, _>>()?;
    timings.arrangements = t2.elapsed();
    Ok((lights, edges, receivers, timings))
}
