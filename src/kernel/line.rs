//! Lines in Plücker coordinates, homogeneous points and planes, and their incidences.
//!
//! Conventions: the line through affine points `p`, `q` is `(d, m)` with direction
//! `d = q - p` and moment `m = p × q`; a point `x` lies on it iff `x × d = m`. The side
//! operator (permuted inner product) is `⟨L1, L2⟩ = d1·m2 + m1·d2`; it vanishes iff the lines
//! are coplanar (they meet, possibly at infinity), and `⟨L, L⟩ = 2 d·m = 0` is the Klein
//! quadric. For lines through point pairs, `⟨pq, rs⟩ = orient3d(p, q, r, s)`.
//! A plane `(n, n0)` is `{x : n·x + n0 = 0}`; a homogeneous point is `(x, w)`.

use super::point::{is_zero_vec, vec3, Point3};
use crate::num::{ExactRing, RationalBackend, Ring, Sign, Surd};

/// A line of projective 3-space in Plücker coordinates over the ring `F`.
///
/// `d = 0` (and `m != 0`) is a line at infinity.
///
/// # Example
/// ```
/// use penumbra::kernel::{Line, Point3};
/// use penumbra::num::{Q, Sign};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let x_axis = Line::through(&p(0, 0, 0), &p(1, 0, 0)).unwrap();
/// let skew = Line::through(&p(0, 1, 0), &p(0, 1, 1)).unwrap();
/// assert_eq!(x_axis.side_exact(&skew), Sign::Positive);
/// assert!(x_axis.contains(&p(7, 0, 0)));
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Line<F> {
    /// Direction `d`.
    pub d: [F; 3],
    /// Moment `m`.
    pub m: [F; 3],
}

/// A homogeneous point `(x, w)`: affine `x / w` when `w != 0`, the direction `x` at infinity
/// when `w = 0`.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct HPoint<F> {
    /// Homogeneous coordinates `x`.
    pub x: [F; 3],
    /// The weight `w`.
    pub w: F,
}

/// A plane `n·x + n0 = 0` (with `n = 0` the plane at infinity).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Plane<F> {
    /// Normal `n`.
    pub n: [F; 3],
    /// Offset `n0`.
    pub n0: F,
}

impl<F: Ring> Line<F> {
    /// The line `(d, m)` as a 6-vector `[d, m]`.
    pub fn to_array(&self) -> [F; 6] {
        [
            self.d[0].clone(),
            self.d[1].clone(),
            self.d[2].clone(),
            self.m[0].clone(),
            self.m[1].clone(),
            self.m[2].clone(),
        ]
    }
    /// From a 6-vector `[d, m]`.
    pub fn from_array(a: &[F; 6]) -> Line<F> {
        Line {
            d: [a[0].clone(), a[1].clone(), a[2].clone()],
            m: [a[3].clone(), a[4].clone(), a[5].clone()],
        }
    }
    /// The permuted inner product `⟨self, o⟩` (uncertain in inexact rings).
    pub fn side_value(&self, o: &Line<F>) -> F {
        vec3::dot(&self.d, &o.m) + vec3::dot(&self.m, &o.d)
    }
    /// `d·m`, zero iff the 6-vector is a real line (on the Klein quadric).
    pub fn klein(&self) -> F {
        vec3::dot(&self.d, &self.m)
    }
    /// The plane through this line and a homogeneous point; `n = 0 and n0 = 0` when the point
    /// lies on the line.
    pub fn join_point(&self, p: &HPoint<F>) -> Plane<F> {
        let n = vec3::cross(&self.d, &p.x);
        let n = [0, 1, 2].map(|i| n[i].clone() + p.w.clone() * self.m[i].clone());
        Plane {
            n,
            n0: -vec3::dot(&p.x, &self.m),
        }
    }
    /// The homogeneous intersection point with a plane; all-zero when the line lies in it.
    pub fn meet_plane(&self, pl: &Plane<F>) -> HPoint<F> {
        let c = vec3::cross(&pl.n, &self.m);
        let x = [0, 1, 2].map(|i| c[i].clone() - pl.n0.clone() * self.d[i].clone());
        HPoint {
            x,
            w: vec3::dot(&pl.n, &self.d),
        }
    }
    /// Scales both parts by `s`.
    pub fn scale(&self, s: &F) -> Line<F> {
        Line {
            d: vec3::scale(s, &self.d),
            m: vec3::scale(s, &self.m),
        }
    }
    /// Maps every coordinate.
    pub fn map<G>(&self, f: impl Fn(&F) -> G) -> Line<G> {
        Line {
            d: [f(&self.d[0]), f(&self.d[1]), f(&self.d[2])],
            m: [f(&self.m[0]), f(&self.m[1]), f(&self.m[2])],
        }
    }
    /// The line through the points with coordinates `p` and `q` (`d = q - p`, `m = p × q`);
    /// all-zero when they coincide.
    pub fn through_coords(p: &[F; 3], q: &[F; 3]) -> Line<F> {
        Line {
            d: vec3::sub(q, p),
            m: vec3::cross(p, q),
        }
    }
    /// The point of the line nearest the origin, `(d × m) / (d·d)`; `None` at infinity (or
    /// when `d·d` may be zero in an inexact ring).
    pub fn nearest_origin(&self) -> Option<[F; 3]> {
        let inv = vec3::dot(&self.d, &self.d).inv()?;
        Some(vec3::scale(&inv, &vec3::cross(&self.d, &self.m)))
    }
}

impl<F: Ring> Plane<F> {
    /// The line common to two planes (all-zero when they coincide).
    pub fn meet(&self, o: &Plane<F>) -> Line<F> {
        Line {
            d: vec3::cross(&self.n, &o.n),
            m: vec3::sub(&vec3::scale(&self.n0, &o.n), &vec3::scale(&o.n0, &self.n)),
        }
    }
}

impl<F: ExactRing> Line<F> {
    /// Exact side operator sign.
    pub fn side_exact(&self, o: &Line<F>) -> Sign {
        self.side_value(o).exact_sign()
    }
    /// Whether this is a line at infinity (`d = 0`).
    pub fn is_at_infinity(&self) -> bool {
        self.d.iter().all(|x| x.is_zero())
    }
    /// Whether the two lines are parallel (directions proportional; lines at infinity never).
    pub fn is_parallel(&self, o: &Line<F>) -> bool {
        !self.is_at_infinity()
            && !o.is_at_infinity()
            && is_zero_vec(&vec3::cross(&self.d, &o.d)) == Some(true)
    }
    /// Whether the two 6-vectors are proportional (the same projective line).
    pub fn same_line(&self, o: &Line<F>) -> bool {
        let a = self.to_array();
        let b = o.to_array();
        for i in 0..6 {
            for j in i + 1..6 {
                if !(a[i].clone() * b[j].clone() - a[j].clone() * b[i].clone()).is_zero() {
                    return false;
                }
            }
        }
        true
    }
    /// Whether the homogeneous point lies on the line.
    pub fn contains_h(&self, p: &HPoint<F>) -> bool {
        let pl = self.join_point(p);
        pl.n.iter().all(|x| x.is_zero()) && pl.n0.is_zero()
    }
    /// Whether the two lines meet in a *finite* point or coincide.
    pub fn meets_affinely(&self, o: &Line<F>) -> bool {
        if self.same_line(o) {
            return true;
        }
        self.side_exact(o) == Sign::Zero
            && !self.is_parallel(o)
            && !self.is_at_infinity()
            && !o.is_at_infinity()
    }
    /// The common point of two distinct coplanar lines (homogeneous; `w = 0` when parallel).
    pub fn meet_line(&self, o: &Line<F>) -> Option<HPoint<F>> {
        if self.same_line(o) || self.side_exact(o) != Sign::Zero {
            return None;
        }
        for e in basis_points::<F>() {
            let pl = o.join_point(&e);
            if plane_is_null(&pl) {
                continue;
            }
            let x = self.meet_plane(&pl);
            if !hpoint_is_null(&x) {
                return Some(x);
            }
        }
        None
    }
    /// The plane spanned by two distinct coplanar lines.
    pub fn join_line(&self, o: &Line<F>) -> Option<Plane<F>> {
        if self.same_line(o) || self.side_exact(o) != Sign::Zero {
            return None;
        }
        for pl in basis_planes::<F>() {
            let x = o.meet_plane(&pl);
            if hpoint_is_null(&x) || self.contains_h(&x) {
                continue;
            }
            return Some(self.join_point(&x));
        }
        None
    }
}

impl<R: RationalBackend> Line<R> {
    /// The line through two distinct affine points; `None` when they coincide.
    pub fn through(p: &Point3<R>, q: &Point3<R>) -> Option<Line<R>> {
        if p == q {
            return None;
        }
        Some(Line::through_coords(p.coords(), q.coords()))
    }
    /// The same line with coordinates in `Q(√D)` (rational ones).
    pub fn to_surd(&self) -> Line<Surd<R>> {
        self.map(|c| Surd::rational(c.clone()))
    }
    /// Whether the affine point lies on the line.
    pub fn contains(&self, p: &Point3<R>) -> bool {
        self.contains_h(&HPoint::affine(p))
    }
}

impl<F: Ring> HPoint<F> {
    /// Whether the point is at infinity (uncertain in inexact rings).
    pub fn weight_sign(&self) -> Option<Sign> {
        self.w.sign()
    }
}

impl<R: RationalBackend> HPoint<R> {
    /// An affine point.
    pub fn affine(p: &Point3<R>) -> HPoint<R> {
        HPoint {
            x: p.coords().clone(),
            w: R::one(),
        }
    }
    /// The affine point `x / w`, or `None` at infinity.
    pub fn to_affine(&self) -> Option<Point3<R>> {
        let inv = self.w.inv()?;
        Some(Point3::new(self.x.clone().map(|c| c * inv.clone())))
    }
}

impl<F: ExactRing> Plane<F> {
    /// Whether the homogeneous point lies on the plane.
    pub fn contains_h(&self, p: &HPoint<F>) -> bool {
        (vec3::dot(&self.n, &p.x) + self.n0.clone() * p.w.clone()).is_zero()
    }
    /// Whether the line lies in the plane.
    pub fn contains_line(&self, l: &Line<F>) -> bool {
        hpoint_is_null(&l.meet_plane(self))
    }
    /// Whether this is the plane at infinity.
    pub fn is_at_infinity(&self) -> bool {
        self.n.iter().all(|x| x.is_zero())
    }
}

fn hpoint_is_null<F: ExactRing>(p: &HPoint<F>) -> bool {
    p.w.is_zero() && p.x.iter().all(|x| x.is_zero())
}
fn plane_is_null<F: ExactRing>(p: &Plane<F>) -> bool {
    p.n0.is_zero() && p.n.iter().all(|x| x.is_zero())
}

/// The origin and the three points at infinity of the axes.
pub(crate) fn basis_points<F: Ring>() -> [HPoint<F>; 4] {
    let z = F::zero;
    let o = F::one;
    [
        HPoint {
            x: [z(), z(), z()],
            w: o(),
        },
        HPoint {
            x: [o(), z(), z()],
            w: z(),
        },
        HPoint {
            x: [z(), o(), z()],
            w: z(),
        },
        HPoint {
            x: [z(), z(), o()],
            w: z(),
        },
    ]
}

/// The planes x = 0, y = 0, z = 0 and the plane at infinity.
pub(crate) fn basis_planes<F: Ring>() -> [Plane<F>; 4] {
    let z = F::zero;
    let o = F::one;
    [
        Plane {
            n: [o(), z(), z()],
            n0: z(),
        },
        Plane {
            n: [z(), o(), z()],
            n0: z(),
        },
        Plane {
            n: [z(), z(), o()],
            n0: z(),
        },
        Plane {
            n: [z(), z(), z()],
            n0: o(),
        },
    ]
}

/// The documented frame of a plane `n·x + n0 = 0`: with `k` the first axis where `n_k != 0`,
/// the origin is `-n0/n_k · e_k`, `e1 = n × a`, `e2 = n × e1`, where `a` is the first unit axis
/// not parallel to `n`. Returns `None` for the plane at infinity.
pub fn plane_frame<R: RationalBackend>(pl: &Plane<R>) -> Option<([R; 3], [R; 3], [R; 3])> {
    let k = (0..3).find(|&i| !pl.n[i].is_zero())?;
    let mut o = [R::zero(), R::zero(), R::zero()];
    o[k] = -pl.n0.clone() / pl.n[k].clone();
    let axes = [0, 1, 2].map(|i| {
        let mut a = [R::zero(), R::zero(), R::zero()];
        a[i] = R::one();
        a
    });
    let e1 = axes
        .iter()
        .map(|a| vec3::cross(&pl.n, a))
        .find(|v| v.iter().any(|c| !c.is_zero()))?;
    let e2 = vec3::cross(&pl.n, &e1);
    Some((o, e1, e2))
}
