//! Incremental lights: a computed scene that takes lights one at a time ([`Model`]), as the
//! paper's system takes `insertPointLight` and `insertLinearLight`. Inserting or removing a
//! light computes that light alone (its visibility map and shadow edges, or its linear-light
//! edges) and rebuilds only the receivers it has shadow edges on; on every other receiver the
//! faces stay and only their labels change (a point light without edges there is seen from
//! all of the receiver or from none of it). Light indices after the changed one move by one,
//! in every stored result. The outcome equals the batch computation of the same final scene
//! ([`scene_shadows`]): the same shadows, the same report bytes except
//! `stats.predicates`, which counts the decisions actually made (an insertion makes fewer:
//! that is its point).

use super::linear::{linear_light_shadows, LinearShadows};
use super::linear_receiver::linear_edges_by_receiver;
use super::point::ShadowEdge;
use super::receiver::{self, ReceiverArrangement};
use super::{
    guarded, harvest, pool, scene_shadows, AreaShadows, LightResult, Options, ShadowError, Shadows,
};
use crate::num::filter::{self, Stats};
use crate::scene::{Light, PolygonId, Scene, SceneError};
use rayon::prelude::*;
use std::collections::BTreeSet;
use std::sync::Mutex;

/// Why a light could not be inserted or removed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ModelError {
    /// The scene with the light is not valid (a degenerate light, a light inside a solid).
    Scene(SceneError),
    /// The light's shadows could not be computed (an unsupported kind, an invariant).
    Shadow(ShadowError),
    /// No light at this index (removal), or an insertion past the end.
    NoSuchPosition {
        /// The index asked for.
        index: usize,
        /// The number of lights.
        lights: usize,
    },
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModelError::Scene(e) => write!(f, "{e}"),
            ModelError::Shadow(e) => write!(f, "{e}"),
            ModelError::NoSuchPosition { index, lights } => {
                write!(f, "no light position {index} in a scene of {lights} lights")
            }
        }
    }
}

impl std::error::Error for ModelError {}

impl From<ShadowError> for ModelError {
    fn from(e: ShadowError) -> Self {
        ModelError::Shadow(e)
    }
}

impl From<SceneError> for ModelError {
    fn from(e: SceneError) -> Self {
        ModelError::Scene(e)
    }
}

/// A scene with its computed shadows, taking lights one at a time (module docs).
///
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::scene::{Light, Scene};
/// use penumbra::shadow::{scene_shadows, Model, Options};
/// let p = |x, y, z| Point3::from_i64(x, y, z);
/// let mut b = Scene::builder();
/// b.add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)])
///     .add_box(p(0, 0, 0), p(1, 1, 1));
/// let mut model = Model::new(b.build().unwrap(), Options::default()).unwrap();
/// model.insert_light(0, Light::Linear([p(3, 2, 5), p(4, 2, 5)])).unwrap();
/// model.insert_light(0, Light::Point(p(3, 2, 5))).unwrap();
/// // the floor and the box's faces facing the light: recomputed or relabelled, not the rest
/// assert!(model.recomputed().contains(&0));
/// let batch = scene_shadows(model.scene(), &Options::default()).unwrap();
/// assert_eq!(model.shadows().edges.len(), batch.edges.len());
/// assert_eq!(model.shadows().linear[0].light, 1);
/// ```
#[derive(Debug)]
pub struct Model {
    scene: Scene,
    options: Options,
    shadows: Shadows,
    recomputed: Vec<PolygonId>,
    labelled_in_full: Vec<PolygonId>,
}

impl Model {
    /// Computes the shadows of every light of `scene` ([`scene_shadows`]).
    /// Area lights are not taken yet ([`ShadowError::UnsupportedLight`]).
    pub fn new(scene: Scene, options: Options) -> Result<Model, ShadowError> {
        if let Some(i) = scene
            .lights
            .iter()
            .position(|l| matches!(l, Light::Area(_)))
        {
            return Err(ShadowError::UnsupportedLight {
                light: i,
                kind: "area",
            });
        }
        let shadows = scene_shadows(&scene, &options)?;
        let recomputed = (0..scene.polygons.len()).collect();
        Ok(Model {
            scene,
            options,
            shadows,
            recomputed,
            labelled_in_full: Vec::new(),
        })
    }

    /// The scene, with its current lights.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// The shadows of the current lights.
    pub fn shadows(&self) -> &Shadows {
        &self.shadows
    }

    /// The receivers whose arrangements the last change rebuilt (all of them after
    /// [`Model::new`]), increasing.
    pub fn recomputed(&self) -> &[PolygonId] {
        &self.recomputed
    }

    /// The receivers among [`Model::recomputed`] whose faces the last change labelled for
    /// every point light, increasing (empty after [`Model::new`], which labels everything).
    /// Every other rebuilt receiver took each face's labels from the face it lies in (or the
    /// faces it holds) before the change and labelled only the inserted point light, if any.
    /// Labelling in full is needed where the arrangement changed kind (a receiver gaining or
    /// losing conic arcs or irrational ends: its faces are not related to the ones before)
    /// or its curves could not be arranged ([`ReceiverArrangement::failure`]); inserting or
    /// removing a point light leaves this empty unless such a failure is among the rebuilt.
    ///
    /// ```
    /// use penumbra::kernel::Point3;
    /// use penumbra::scene::{Light, Scene};
    /// use penumbra::shadow::{Model, Options};
    /// let p = |x, y, z| Point3::from_i64(x, y, z);
    /// let mut b = Scene::builder();
    /// b.add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)])
    ///     .add_box(p(0, 0, 0), p(1, 1, 1));
    /// let mut model = Model::new(b.build().unwrap(), Options::default()).unwrap();
    /// model.insert_light(0, Light::Point(p(3, 2, 5))).unwrap();
    /// model.insert_light(1, Light::Point(p(-2, 1, 6))).unwrap();
    /// // the floor rebuilt with both lights' shadow edges, its labels of the first taken over
    /// assert!(model.recomputed().contains(&0));
    /// assert!(model.labelled_in_full().is_empty());
    /// ```
    ///
    /// [`ReceiverArrangement::failure`]: super::ReceiverArrangement::failure
    pub fn labelled_in_full(&self) -> &[PolygonId] {
        &self.labelled_in_full
    }

    /// Inserts `light` at index `at` (`0..=lights`; the lights from `at` on move up by one).
    /// On an error the model is unchanged.
    pub fn insert_light(&mut self, at: usize, light: Light) -> Result<(), ModelError> {
        let n = self.scene.lights.len();
        if at > n {
            return Err(ModelError::NoSuchPosition {
                index: at,
                lights: n,
            });
        }
        let scene = self.scene.with_light(at, light.clone())?;
        let opts = self.options.clone();
        let acc = Mutex::new(Stats::default());
        let pool = pool::lease(opts.threads, opts.arithmetic)?;
        filter::take();
        // the new light alone
        let new = guarded(opts.arithmetic, || {
            pool.install(|| -> Result<NewLight, ShadowError> {
                let r = match &light {
                    Light::Point(_) | Light::Distant(_) => {
                        let (l, edges) = LightResult::compute(&scene, at)?;
                        NewLight::Point(l, edges)
                    }
                    Light::Linear(_) => NewLight::Linear(linear_light_shadows(&scene, at)?),
                    Light::Area(_) | Light::DistantArea(_) => {
                        let mut a = super::area_shadows(&scene, &[at], &pool, &acc, None);
                        NewLight::Area(a.remove(0))
                    }
                };
                harvest(&acc);
                Ok(r)
            })
        })?;
        let empty = placeholder(&self.shadows);
        let mut s = std::mem::replace(&mut self.shadows, empty);
        shift(&mut s, |i| if i >= at { i + 1 } else { i });
        let touched: BTreeSet<PolygonId> = match new {
            NewLight::Point(l, edges) => {
                let touched = edges.iter().map(|e| e.receiver).collect();
                let pos = s.lights.iter().filter(|m| m.index < at).count();
                let first = s.edges.iter().filter(|e| e.light < at).count();
                s.edges.splice(first..first, edges);
                s.lights.insert(pos, l);
                touched
            }
            NewLight::Linear(ls) => {
                let pos = s.linear.iter().filter(|m| m.light < at).count();
                for ra in &mut s.receivers {
                    for e in &mut ra.linear {
                        if e.light() >= pos {
                            *e = e.with_light(e.light() + 1);
                        }
                    }
                }
                let touched = linear_receivers_of(&scene, std::slice::from_ref(&ls));
                s.linear.insert(pos, ls);
                touched
            }
            NewLight::Area(a) => {
                let pos = s.area.iter().filter(|m| m.light < at).count();
                let touched = area_receivers_of(&a);
                s.area.insert(pos, a);
                touched
            }
        };
        let result = self.rebuild(&scene, &mut s, &touched, Some(at), &pool, &acc);
        self.finish(scene, s, touched, result, acc)
    }

    /// Removes light `i` (the lights after it move down by one). On an error the model is
    /// unchanged.
    pub fn remove_light(&mut self, i: usize) -> Result<(), ModelError> {
        let n = self.scene.lights.len();
        if i >= n {
            return Err(ModelError::NoSuchPosition {
                index: i,
                lights: n,
            });
        }
        let scene = self.scene.without_light(i);
        let opts = self.options.clone();
        let acc = Mutex::new(Stats::default());
        let pool = pool::lease(opts.threads, opts.arithmetic)?;
        let empty = placeholder(&self.shadows);
        let mut s = std::mem::replace(&mut self.shadows, empty);
        let touched: BTreeSet<PolygonId> = match self.scene.lights[i] {
            Light::Point(_) | Light::Distant(_) => {
                let touched = s
                    .edges
                    .iter()
                    .filter(|e| e.light == i)
                    .map(|e| e.receiver)
                    .collect();
                s.edges.retain(|e| e.light != i);
                s.lights.retain(|l| l.index != i);
                touched
            }
            Light::Area(_) | Light::DistantArea(_) => {
                let pos = s.area.iter().position(|a| a.light == i).expect("computed");
                let removed = s.area.remove(pos);
                for ra in &mut s.receivers {
                    ra.area.retain(|e| e.light != i);
                }
                area_receivers_of(&removed)
            }
            Light::Linear(_) => {
                let pos = s
                    .linear
                    .iter()
                    .position(|l| l.light == i)
                    .expect("computed");
                let removed = s.linear.remove(pos);
                for ra in &mut s.receivers {
                    ra.linear.retain(|e| e.light() != pos);
                    for e in &mut ra.linear {
                        if e.light() > pos {
                            *e = e.with_light(e.light() - 1);
                        }
                    }
                }
                linear_receivers_of(&self.scene, std::slice::from_ref(&removed))
            }
        };
        for ra in &mut s.receivers {
            for f in &mut ra.faces {
                f.lights_seen.retain(|&l| l != i);
            }
        }
        shift(&mut s, |j| if j > i { j - 1 } else { j });
        filter::take();
        let result = self.rebuild(&scene, &mut s, &touched, None, &pool, &acc);
        self.finish(scene, s, touched, result, acc)
    }

    /// Rebuilds the receivers `touched` from every light's edges on them, reusing what they
    /// computed before the light `inserted` (or a light removed: `None`) changed the scene
    /// ([`receiver::Before`]); on every other receiver adds the new point lights' labels (seen
    /// from all of the receiver or none).
    fn rebuild(
        &self,
        scene: &Scene,
        s: &mut Shadows,
        touched: &BTreeSet<PolygonId>,
        inserted: Option<usize>,
        pool: &rayon::ThreadPool,
        acc: &Mutex<Stats>,
    ) -> Result<Vec<PolygonId>, ShadowError> {
        let seen = receiver::seen_sets(&s.lights);
        let views = |r: PolygonId| receiver::light_views(&s.lights, &seen, r);
        let mut by_receiver: Vec<Vec<(usize, &ShadowEdge)>> =
            vec![Vec::new(); scene.polygons.len()];
        for (k, e) in s.edges.iter().enumerate() {
            by_receiver[e.receiver].push((k, e));
        }
        let linear_on = linear_edges_by_receiver(scene, &s.linear);
        let area_on = super::area_edges_by_receiver(scene, &s.area);
        let list: Vec<PolygonId> = touched.iter().copied().collect();
        let rebuilt: Vec<(ReceiverArrangement, bool)> = guarded(self.options.arithmetic, || {
            pool.install(|| {
                list.par_iter()
                    .map(|&r| {
                        let views = views(r);
                        let before = receiver::Before::new(&s.receivers[r], inserted);
                        let mut ra = if linear_on[r].is_empty() && area_on[r].is_empty() {
                            receiver::build_reusing(
                                scene,
                                r,
                                &by_receiver[r],
                                &views,
                                Some(&before),
                            )?
                        } else {
                            receiver::skeleton(scene, r, &by_receiver[r], Some(&before))?
                        };
                        receiver::add_linear(
                            scene,
                            &mut ra,
                            &s.edges,
                            &s.linear,
                            linear_on[r].clone(),
                            area_on[r].clone(),
                            &views,
                            Some(&before),
                        )?;
                        harvest(acc);
                        Ok((ra, before.labelled_in_full.get()))
                    })
                    .collect::<Result<_, ShadowError>>()
            })
        })?;
        let in_full = rebuilt
            .iter()
            .filter(|(_, f)| *f)
            .map(|(ra, _)| ra.polygon)
            .collect();
        // the other receivers: point-light edge indices renumbered, labels of point lights
        // without edges there (the new one) from their views
        for r in 0..scene.polygons.len() {
            if touched.contains(&r) {
                continue;
            }
            let ra = &mut s.receivers[r];
            ra.shadow = by_receiver[r].iter().map(|(k, _)| *k).collect();
            let seen_all: Vec<usize> = views(r)
                .iter()
                .filter(|v| v.front && v.seen_somewhere)
                .map(|v| v.index)
                .collect();
            for f in &mut ra.faces {
                for &l in &seen_all {
                    if let Err(at) = f.lights_seen.binary_search(&l) {
                        // a point light with no edge here sees the whole receiver
                        if !by_receiver[r].iter().any(|(_, e)| e.light == l) {
                            f.lights_seen.insert(at, l);
                        }
                    }
                }
            }
        }
        for (ra, _) in rebuilt {
            let r = ra.polygon;
            s.receivers[r] = ra;
        }
        Ok(in_full)
    }

    fn finish(
        &mut self,
        scene: Scene,
        s: Shadows,
        touched: BTreeSet<PolygonId>,
        result: Result<Vec<PolygonId>, ShadowError>,
        acc: Mutex<Stats>,
    ) -> Result<(), ModelError> {
        harvest(&acc);
        let in_full = match result {
            Ok(in_full) => in_full,
            Err(e) => {
                // the old state is gone; recompute it in full rather than keep a half-changed
                // one
                self.shadows = scene_shadows(&self.scene, &self.options)?;
                return Err(e.into());
            }
        };
        let mut s = s;
        s.stats.merge(&acc.into_inner().expect("stats lock"));
        self.shadows = s;
        self.scene = scene;
        self.recomputed = touched.into_iter().collect();
        self.labelled_in_full = in_full;
        Ok(())
    }
}

/// The new light's results (made once per insertion: the variants' sizes do not matter).
#[allow(clippy::large_enum_variant)]
enum NewLight {
    Point(LightResult, Vec<ShadowEdge>),
    Linear(LinearShadows),
    Area(AreaShadows),
}

/// The receivers holding any of area light `a`'s edges.
fn area_receivers_of(a: &AreaShadows) -> BTreeSet<PolygonId> {
    a.meshes
        .iter()
        .filter(|m| !m.edges.is_empty())
        .map(|m| m.receiver)
        .collect()
}

/// An empty stand-in while the model's shadows are being changed.
fn placeholder(s: &Shadows) -> Shadows {
    Shadows {
        lights: Vec::new(),
        edges: Vec::new(),
        receivers: Vec::new(),
        linear: Vec::new(),
        area: Vec::new(),
        stats: Stats::default(),
        arithmetic: s.arithmetic,
        timings: Default::default(),
    }
}

/// The receivers holding any of `linear`'s edges.
fn linear_receivers_of(scene: &Scene, linear: &[LinearShadows]) -> BTreeSet<PolygonId> {
    linear_edges_by_receiver(scene, linear)
        .iter()
        .enumerate()
        .filter(|(_, es)| !es.is_empty())
        .map(|(r, _)| r)
        .collect()
}

/// Renames every stored scene light index `i` to `f(i)`.
fn shift(s: &mut Shadows, f: impl Fn(usize) -> usize) {
    for l in &mut s.lights {
        l.index = f(l.index);
    }
    for e in &mut s.edges {
        e.light = f(e.light);
    }
    for l in &mut s.linear {
        l.light = f(l.light);
        for e in l.endpoint_edges.iter_mut().flatten() {
            e.light = f(e.light);
        }
        for e in &mut l.traced {
            e.light = f(e.light);
        }
        for e in &mut l.planar {
            e.edge.light = f(e.edge.light);
        }
        for e in &mut l.touch {
            e.edge.light = f(e.edge.light);
        }
        for e in &mut l.contact {
            e.light = f(e.light);
        }
    }
    for a in &mut s.area {
        a.light = f(a.light);
    }
    for ra in &mut s.receivers {
        for face in &mut ra.faces {
            for l in &mut face.lights_seen {
                *l = f(*l);
            }
        }
        for e in &mut ra.area {
            e.light = f(e.light);
        }
    }
}
