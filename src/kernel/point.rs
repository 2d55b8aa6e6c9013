//! Points and vectors with exact rational coordinates and a cached f64 shadow.

use crate::num::{rational_from_f64, Interval, NumberError, RationalBackend, Ring, Sign, Q};

/// A point (or vector) of 3-space with exact rational coordinates.
///
/// Each point caches the f64 nearest to every coordinate and whether those doubles *are* the
/// coordinates (`f64_exact`): predicates on such points can use the static f64 filters.
///
/// # Example
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::{Q, RationalBackend};
/// let p = Point3::new([Q::from_ratio(1, 10), Q::from_i64_exact(2), Q::from_i64_exact(3)]);
/// assert!(!p.is_f64_exact()); // 1/10 has no exact double
/// assert!(Point3::<Q>::from_i64(1, 2, 3).is_f64_exact());
/// ```
#[derive(Clone, Debug)]
// The filters read `approx` and `f64_exact` first: `repr(C)` keeps them side by side at the
// start of the point (one cache line), not after the rationals.
#[repr(C)]
pub struct Point3<R = Q> {
    approx: [f64; 3],
    f64_exact: bool,
    /// Enclosing intervals of the coordinates, computed once.
    enc: [Interval; 3],
    c: [R; 3],
}

impl<R: PartialEq> PartialEq for Point3<R> {
    fn eq(&self, o: &Self) -> bool {
        self.c == o.c
    }
}
impl<R: Eq> Eq for Point3<R> {}
impl<R: std::hash::Hash> std::hash::Hash for Point3<R> {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        self.c.hash(h)
    }
}

impl<R: RationalBackend> Point3<R> {
    /// A point from exact coordinates.
    pub fn new(c: [R; 3]) -> Point3<R> {
        let approx = [c[0].to_f64(), c[1].to_f64(), c[2].to_f64()];
        let enc = [0, 1, 2].map(|i| {
            let (lo, hi) = c[i].enclose();
            Interval::new(lo, hi)
        });
        let f64_exact = (0..3).all(|i| approx[i].is_finite() && enc[i].lo() == enc[i].hi());
        Point3 {
            c,
            approx,
            enc,
            f64_exact,
        }
    }
    /// The point of the plane with axis `k` dropped: coordinates `(k+1, k+2) mod 3`, reusing
    /// this point's doubles and enclosures.
    pub(crate) fn drop_axis(&self, k: usize) -> crate::kernel::Point2<R> {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        crate::kernel::Point2::from_cached(
            [self.c[i].clone(), self.c[j].clone()],
            [self.approx[i], self.approx[j]],
            [self.enc[i], self.enc[j]],
        )
    }
    /// A point with integer coordinates.
    pub fn from_i64(x: i64, y: i64, z: i64) -> Point3<R> {
        Point3::new([R::from_i64(x), R::from_i64(y), R::from_i64(z)])
    }
    /// A point whose coordinates are the exact values of finite doubles.
    pub fn from_f64(x: f64, y: f64, z: f64) -> Result<Point3<R>, NumberError> {
        Ok(Point3::new([
            rational_from_f64(x)?,
            rational_from_f64(y)?,
            rational_from_f64(z)?,
        ]))
    }
    /// The exact coordinates.
    pub fn coords(&self) -> &[R; 3] {
        &self.c
    }
    /// Coordinate `i` (0, 1, 2).
    pub fn coord(&self, i: usize) -> &R {
        &self.c[i]
    }
    /// The f64 approximation (nearest doubles) — for drawing and filters only.
    pub fn approx(&self) -> [f64; 3] {
        self.approx
    }
    /// Whether [`Point3::approx`] is exactly this point.
    pub fn is_f64_exact(&self) -> bool {
        self.f64_exact
    }
    /// Enclosing intervals of the coordinates.
    pub fn enclose(&self) -> [Interval; 3] {
        self.enc
    }
    /// `self - o` as an exact vector.
    pub fn sub(&self, o: &Point3<R>) -> [R; 3] {
        [0, 1, 2].map(|i| self.c[i].clone() - o.c[i].clone())
    }
    /// `self + t·v`.
    pub fn add_scaled(&self, t: &R, v: &[R; 3]) -> Point3<R> {
        Point3::new([0, 1, 2].map(|i| self.c[i].clone() + t.clone() * v[i].clone()))
    }
    /// Converts to another rational backend exactly.
    pub fn convert<S: RationalBackend>(&self) -> Point3<S> {
        Point3::new(self.c.clone().map(|r| crate::num::convert(&r)))
    }
    /// Lexicographic exact comparison.
    pub fn cmp_lex(&self, o: &Point3<R>) -> std::cmp::Ordering {
        self.c.cmp(&o.c)
    }
}

/// Exact vector helpers on coordinate triples in any ring.
pub mod vec3 {
    use crate::num::Ring;
    /// Cross product.
    pub fn cross<F: Ring>(a: &[F; 3], b: &[F; 3]) -> [F; 3] {
        std::array::from_fn(|k| {
            let (i, j) = ((k + 1) % 3, (k + 2) % 3);
            F::sum_of_products(&[(&a[i], &b[j], false), (&a[j], &b[i], true)])
        })
    }
    /// Dot product.
    pub fn dot<F: Ring>(a: &[F; 3], b: &[F; 3]) -> F {
        F::sum_of_products(&[
            (&a[0], &b[0], false),
            (&a[1], &b[1], false),
            (&a[2], &b[2], false),
        ])
    }
    /// Difference.
    pub fn sub<F: Ring>(a: &[F; 3], b: &[F; 3]) -> [F; 3] {
        [
            a[0].clone() - b[0].clone(),
            a[1].clone() - b[1].clone(),
            a[2].clone() - b[2].clone(),
        ]
    }
    /// Scalar multiple.
    pub fn scale<F: Ring>(s: &F, a: &[F; 3]) -> [F; 3] {
        [
            s.clone() * a[0].clone(),
            s.clone() * a[1].clone(),
            s.clone() * a[2].clone(),
        ]
    }
    /// `det[a; b; c]` (rows).
    pub fn det3<F: Ring>(a: &[F; 3], b: &[F; 3], c: &[F; 3]) -> F {
        dot(a, &cross(b, c))
    }
}

/// Whether a vector is zero: `Some(false)` as soon as one component is certainly nonzero,
/// `None` when that cannot be decided in `F`.
pub fn is_zero_vec<F: Ring>(v: &[F; 3]) -> Option<bool> {
    let mut uncertain = false;
    for x in v {
        match x.sign() {
            Some(Sign::Zero) => {}
            Some(_) => return Some(false),
            None => uncertain = true,
        }
    }
    if uncertain {
        None
    } else {
        Some(true)
    }
}
