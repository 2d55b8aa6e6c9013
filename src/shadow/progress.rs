//! Progress of a long computation, for a progress bar: the pipeline tells an observer, given in
//! [`Options::progress`](super::Options::progress), how many items of each stage are done.
//! Reports come from the worker threads, not necessarily in order (keep the largest `done`
//! seen): a stage that runs reports `0` first, and the largest `done` it reports is its
//! `total`. The results do not depend on whether anyone observes.
//!
//! ```
//! use penumbra::kernel::Point3;
//! use penumbra::scene::{Light, Scene};
//! use penumbra::shadow::{scene_shadows, Options, Progress, Stage};
//! use std::sync::{Arc, Mutex};
//! let p = |x, y, z| Point3::from_i64(x, y, z);
//! let mut b = Scene::builder();
//! b.add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)])
//!     .add_box(p(0, 0, 1), p(1, 1, 2))
//!     .add_light(Light::Point(p(0, 0, 6)));
//! let scene = b.build().unwrap();
//! let seen = Arc::new(Mutex::new(Vec::new()));
//! let log = seen.clone();
//! let opts = Options {
//!     progress: Some(Progress::new(move |stage, done, total| {
//!         log.lock().unwrap().push((stage, done, total))
//!     })),
//!     ..Options::default()
//! };
//! scene_shadows(&scene, &opts).unwrap();
//! // one visibility map; the receivers are the scene's 8 polygons
//! assert!(seen.lock().unwrap().contains(&(Stage::VisibilityMaps, 1, 1)));
//! assert!(seen.lock().unwrap().contains(&(Stage::Receivers, 8, 8)));
//! ```

use std::fmt;
use std::panic::RefUnwindSafe;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

/// A stage of the shadow pipeline, in the order they run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Stage {
    /// The point lights' visibility maps (one per point light).
    VisibilityMaps,
    /// The point lights' shadow edges (one per point light).
    ShadowEdges,
    /// The receivers' arrangements of the point lights' edges (one per polygon).
    Receivers,
    /// The linear lights' critical points and edges (one per linear light).
    LinearLights,
    /// The area lights' meshes (one per area light and receiver it can reach).
    AreaMeshes,
    /// The receivers' arrangements with the linear and area lights' edges (one per polygon).
    LinearReceivers,
}

impl Stage {
    /// Every stage, in order.
    pub const ALL: [Stage; 6] = [
        Stage::VisibilityMaps,
        Stage::ShadowEdges,
        Stage::Receivers,
        Stage::LinearLights,
        Stage::AreaMeshes,
        Stage::LinearReceivers,
    ];

    /// What the stage computes, for a progress line.
    pub fn name(self) -> &'static str {
        match self {
            Stage::VisibilityMaps => "visibility maps",
            Stage::ShadowEdges => "shadow edges",
            Stage::Receivers => "receivers",
            Stage::LinearLights => "linear lights",
            Stage::LinearReceivers => "receivers with linear and area lights",
            Stage::AreaMeshes => "area lights' meshes",
        }
    }
}

/// An observer of the pipeline's progress: called with the stage, the items done and the
/// stage's total, from any worker thread. It is `RefUnwindSafe` (as [`Options`](super::Options)
/// stays), which closures over `Arc<Mutex<_>>` or atomics are; wrap other captured state in
/// [`std::panic::AssertUnwindSafe`].
#[derive(Clone)]
pub struct Progress(Arc<Observer>);

type Observer = dyn Fn(Stage, usize, usize) + Send + Sync + RefUnwindSafe;

impl Progress {
    /// An observer calling `f(stage, done, total)`.
    pub fn new(
        f: impl Fn(Stage, usize, usize) + Send + Sync + RefUnwindSafe + 'static,
    ) -> Progress {
        Progress(Arc::new(f))
    }

    /// Reports `done` of `total` items of `stage`.
    pub fn report(&self, stage: Stage, done: usize, total: usize) {
        (self.0)(stage, done, total)
    }
}

impl fmt::Debug for Progress {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("Progress(..)")
    }
}

/// The items done of one stage, shared by its workers.
pub(crate) struct Counter<'a> {
    to: Option<&'a Progress>,
    stage: Stage,
    total: usize,
    done: AtomicUsize,
}

impl<'a> Counter<'a> {
    /// A stage of `total` items starting (reported as 0 done).
    pub(crate) fn start(to: Option<&'a Progress>, stage: Stage, total: usize) -> Counter<'a> {
        if let Some(p) = to {
            p.report(stage, 0, total);
        }
        Counter {
            to,
            stage,
            total,
            done: AtomicUsize::new(0),
        }
    }

    /// One more item done.
    pub(crate) fn tick(&self) {
        if let Some(p) = self.to {
            let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
            p.report(self.stage, done, self.total);
        }
    }
}
