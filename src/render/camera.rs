//! The pinhole camera of `penumbra render`: exact rational rays, one through each pixel's
//! centre. The camera's frame is computed in f64 (normalising needs square roots) and then
//! taken exactly — every finite double is a dyadic rational — so each ray is an exact
//! rational ray, and what it hits is decided exactly.

use crate::kernel::vec3;
use crate::num::{RationalBackend, Q};
use crate::scene::{CameraSpec, Scene, DEFAULT_FOV_DEG};

/// A camera ready to cast rays: the eye and, exactly, the unit view direction and the image's
/// right and up directions scaled by `tan(fov / 2)`.
#[derive(Clone, Debug)]
pub struct Camera {
    eye: [Q; 3],
    forward: [Q; 3],
    right: [Q; 3],
    up: [Q; 3],
}

fn approx(v: &[Q; 3]) -> [f64; 3] {
    [0, 1, 2].map(|k| RationalBackend::to_f64(&v[k]))
}

fn normalized(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| c / n)
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn exact(v: [f64; 3]) -> [Q; 3] {
    // finite by construction (a checked CameraSpec); 0 is a safe stand-in otherwise
    v.map(|c| Q::from_f64_exact(c).unwrap_or_else(|| Q::from_i64_exact(0)))
}

impl Camera {
    /// The camera of `spec`.
    ///
    /// ```
    /// use penumbra::num::{RationalBackend, Q};
    /// use penumbra::render::Camera;
    /// use penumbra::scene::CameraSpec;
    /// let q = |v: [i64; 3]| v.map(Q::from_i64_exact);
    /// let spec = CameraSpec::new(q([0, 0, 5]), q([0, 0, 0]), q([0, 1, 0]), Q::from_i64_exact(90)).unwrap();
    /// let cam = Camera::new(&spec);
    /// // the middle of a 1 × 1 image looks straight at look_at
    /// assert_eq!(cam.ray(0, 0, 1, 1), q([0, 0, -1]));
    /// ```
    pub fn new(spec: &CameraSpec) -> Camera {
        let f = normalized(approx(&vec3::sub(&spec.look_at, &spec.eye)));
        let r = normalized(cross(f, approx(&spec.up)));
        let u = cross(r, f);
        let half = (RationalBackend::to_f64(&spec.fov_deg) / 2.0)
            .to_radians()
            .tan();
        Camera {
            eye: spec.eye.clone(),
            forward: exact(f),
            right: exact(r.map(|c| c * half)),
            up: exact(u.map(|c| c * half)),
        }
    }

    /// The default camera of a scene: looking at the centre of the bounding box of its
    /// vertices (lights included) from the direction `(0.6, −1, 0.75)` at a distance of about
    /// 1.3 times its largest extent (outside the box), `z` up, the default field of view; `None` for a scene
    /// without vertices.
    ///
    /// ```
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::{RationalBackend, Q};
    /// use penumbra::render::Camera;
    /// use penumbra::scene::Scene;
    /// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    /// let scene = Scene::builder().add_box(p(0, 0, 0), p(2, 2, 2)).build().unwrap();
    /// let spec = Camera::framing(&scene).unwrap();
    /// assert_eq!(spec.look_at, [1, 1, 1].map(Q::from_i64_exact));
    /// ```
    pub fn framing(scene: &Scene) -> Option<CameraSpec> {
        let pts = scene
            .vertices
            .iter()
            .chain(scene.lights.iter().flat_map(|l| l.points()));
        let mut lo: Option<[Q; 3]> = None;
        let mut hi: Option<[Q; 3]> = None;
        for p in pts {
            let c = p.coords();
            match (&mut lo, &mut hi) {
                (Some(l), Some(h)) => {
                    for k in 0..3 {
                        if c[k] < l[k] {
                            l[k] = c[k].clone();
                        }
                        if c[k] > h[k] {
                            h[k] = c[k].clone();
                        }
                    }
                }
                _ => {
                    lo = Some(c.clone());
                    hi = Some(c.clone());
                }
            }
        }
        let (lo, hi) = (lo?, hi?);
        let two = Q::from_i64_exact(2);
        let centre: [Q; 3] = [0, 1, 2].map(|k| (lo[k].clone() + hi[k].clone()) / two.clone());
        let mut size = Q::from_i64_exact(0);
        for k in 0..3 {
            let e = hi[k].clone() - lo[k].clone();
            if e > size {
                size = e;
            }
        }
        if size == Q::from_i64_exact(0) {
            size = Q::from_i64_exact(1);
        }
        let dir = [
            Q::from_ratio(3, 5),
            Q::from_i64_exact(-1),
            Q::from_ratio(3, 4),
        ];
        let eye = [0, 1, 2].map(|k| centre[k].clone() + size.clone() * dir[k].clone());
        CameraSpec::new(
            eye,
            centre,
            [0, 0, 1].map(Q::from_i64_exact),
            Q::from_i64_exact(DEFAULT_FOV_DEG),
        )
        .ok()
    }

    /// The eye.
    pub fn eye(&self) -> &[Q; 3] {
        &self.eye
    }

    /// The exact direction of the ray through the centre of pixel `(column, row)` of a
    /// `width × height` image (row 0 at the top): `forward + a·right + b·up` with
    /// `a = (2·column + 1 − width) / height`, `b = (height − 2·row − 1) / height` (square
    /// pixels; the field of view is the vertical one).
    pub fn ray(&self, column: u32, row: u32, width: u32, height: u32) -> [Q; 3] {
        let h = Q::from_i64_exact(i64::from(height));
        let a = Q::from_i64_exact(2 * i64::from(column) + 1 - i64::from(width)) / h.clone();
        let b = Q::from_i64_exact(i64::from(height) - 2 * i64::from(row) - 1) / h;
        let r = vec3::scale(&a, &self.right);
        let u = vec3::scale(&b, &self.up);
        [0, 1, 2].map(|k| self.forward[k].clone() + r[k].clone() + u[k].clone())
    }
}
