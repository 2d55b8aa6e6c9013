//! The `sun` helper of the scene file: a regular polygon of directions, expanded once, at load
//! time, into a rational `distant_area` light.
//!
//! The direction towards the sun's centre, for azimuth `a` and elevation `e`, is
//! `(cos e sin a, sin e, −cos e cos a)` with `"up": "y"` (the public box-stack benchmark's
//! convention) and `(cos e sin a, cos e cos a, sin e)` with `"up": "z"`. The polygon's `k`
//! vertices lie on the circle of angular radius `diameter / 2` about it:
//! `cos r·c + sin r·(cos φᵢ u + sin φᵢ v)`, `φᵢ = 2πi/k`, with `u` the unit horizontal vector
//! `up × c / |up × c|` (the east–west axis; `(1, 0, 0)` for a sun at the zenith) and
//! `v = c × u`.
//!
//! **Rounding**: these are evaluated in f64 (the platform's `sin`/`cos`), and each coordinate is
//! rounded to the nearest multiple of 2⁻³² (an error of at most 2⁻³³ ≈ 1.2·10⁻¹⁰ per
//! coordinate of a unit vector, under 10⁻⁶ arcminutes in direction; small denominators keep
//! the exact computation after cheap). Everything after is exact: the light is the
//! `distant_area` polygon of these rational directions, which the report lists.

use crate::num::{RationalBackend, Q};

/// Which axis points up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Up {
    /// `y` up (the box-stack benchmark's).
    Y,
    /// `z` up.
    Z,
}

/// A sun as the scene file gives it ([module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sun {
    /// Degrees.
    pub azimuth_deg: f64,
    /// Degrees.
    pub elevation_deg: f64,
    /// Angular diameter, arcminutes.
    pub diameter_arcmin: f64,
    /// Sides of the polygon (3 to 64).
    pub sides: usize,
    /// Which axis points up.
    pub up: Up,
}

impl Sun {
    /// The polygon's directions, exact rationals of the f64 values ([module docs](self)).
    pub fn directions(&self) -> Vec<[Q; 3]> {
        let (a, e) = (
            self.azimuth_deg.to_radians(),
            self.elevation_deg.to_radians(),
        );
        let r = (self.diameter_arcmin / 120.0).to_radians();
        let (c, up) = match self.up {
            Up::Y => (
                [e.cos() * a.sin(), e.sin(), -e.cos() * a.cos()],
                [0.0, 1.0, 0.0],
            ),
            Up::Z => (
                [e.cos() * a.sin(), e.cos() * a.cos(), e.sin()],
                [0.0, 0.0, 1.0],
            ),
        };
        let mut u = cross(up, c);
        let len = dot(u, u).sqrt();
        u = if len < 1e-12 {
            [1.0, 0.0, 0.0]
        } else {
            u.map(|x| x / len)
        };
        let v = cross(c, u);
        (0..self.sides)
            .map(|i| {
                let phi = std::f64::consts::TAU * i as f64 / self.sides as f64;
                let (cr, sr) = (r.cos(), r.sin());
                [0, 1, 2].map(|k| {
                    let x = cr * c[k] + sr * (phi.cos() * u[k] + phi.sin() * v[k]);
                    // to the nearest multiple of 2⁻³² (exact: |x| ≤ 1)
                    Q::from_ratio((x * 4_294_967_296.0).round() as i64, 1 << 32)
                })
            })
            .collect()
    }
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
