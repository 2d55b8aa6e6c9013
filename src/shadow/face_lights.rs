//! What every bounded face of every receiver sees of every light, computed once per run for
//! all its consumers (the report, the receivers' drawings, the pictures): a linear light's
//! visible parts and an area light's visible region are exact computations at the face's
//! sample point, too costly to repeat per consumer.

use super::{FaceLight, Options, ReceiverArrangement, ShadowError, Shadows};
use crate::num::filter::{self, par_map};
use crate::num::Q;
use crate::scene::{Light, PolygonId, Scene};

/// One bounded face's sample point and what it sees there.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FaceSample {
    /// The exact point of space inside the face at which it is labelled
    /// ([`super::ReceiverArrangement::sample_point`]).
    pub x: [Q; 3],
    /// What the face sees of every light of the scene, in scene order
    /// ([`super::ReceiverArrangement::face_lights`]).
    pub lights: Vec<FaceLight>,
}

impl FaceSample {
    /// Bounded face `ra.faces[k]`'s sample point and what it sees there.
    pub fn of(scene: &Scene, ra: &ReceiverArrangement, k: usize) -> FaceSample {
        let x = ra.sample_point(scene, k);
        let needs_x = scene
            .lights
            .iter()
            .any(|l| !matches!(l, Light::Point(_) | Light::Distant(_)));
        let lights = ra.face_lights_at(scene, k, needs_x.then_some(&x));
        FaceSample { x, lights }
    }
}

/// What every bounded face of every receiver of a computed [`Shadows`] sees, in receiver and
/// face order ([`super::ReceiverArrangement::faces`]).
///
/// Computed on the current rayon pool, each task in the caller's arithmetic mode with its
/// counts added to the caller's ([`par_map`]): the same values whatever the threads.
///
/// # Example
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::Q;
/// use penumbra::scene::{Light, Scene};
/// use penumbra::shadow::{scene_shadows, FaceLights, Options};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let scene = Scene::builder()
///     .add_lamina(vec![p(-9, -9, 0), p(9, -9, 0), p(9, 9, 0), p(-9, 9, 0)])
///     .add_box(p(0, 0, 0), p(1, 1, 1))
///     .add_light(Light::Linear([p(-2, 0, 5), p(2, 0, 5)]))
///     .build()
///     .unwrap();
/// let s = scene_shadows(&scene, &Options::default()).unwrap();
/// let views = FaceLights::compute(&scene, &s);
/// let floor = &s.receivers[0];
/// assert_eq!(views.receiver(0).len(), floor.faces.len());
/// for (k, f) in views.receiver(0).iter().enumerate() {
///     assert_eq!(f.lights, floor.face_lights(&scene, k));
/// }
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FaceLights {
    receivers: Vec<Vec<FaceSample>>,
}

impl FaceLights {
    /// Every face's sample point and view of every light.
    pub fn compute(scene: &Scene, s: &Shadows) -> FaceLights {
        let jobs: Vec<(PolygonId, usize)> = s
            .receivers
            .iter()
            .enumerate()
            .flat_map(|(r, ra)| (0..ra.faces.len()).map(move |k| (r, k)))
            .collect();
        let done = par_map(&jobs, |&(r, k)| FaceSample::of(scene, &s.receivers[r], k));
        let mut receivers: Vec<Vec<FaceSample>> = s
            .receivers
            .iter()
            .map(|ra| Vec::with_capacity(ra.faces.len()))
            .collect();
        for ((r, _), f) in jobs.into_iter().zip(done) {
            receivers[r].push(f);
        }
        FaceLights { receivers }
    }

    /// [`FaceLights::compute`] on `options`' threads and in its arithmetic mode; the
    /// decisions it made are counted on the calling thread.
    pub fn compute_on(
        scene: &Scene,
        s: &Shadows,
        options: &Options,
    ) -> Result<FaceLights, ShadowError> {
        let pool = super::pool::lease(options.threads, options.arithmetic)?;
        // the decisions' counts go back to the caller, not stay on the pool's worker
        let (views, counts) = pool.install(|| (FaceLights::compute(scene, s), filter::take()));
        filter::add(&counts);
        Ok(views)
    }

    /// The faces of receiver `r` (index into [`Shadows::receivers`]).
    pub fn receiver(&self, r: PolygonId) -> &[FaceSample] {
        &self.receivers[r]
    }
}
