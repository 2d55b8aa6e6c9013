//! A point set validated once for `orient3d`: a static filter whose error bound is fixed by the
//! set's coordinate bound, and a fixed-point exact stage on integer coordinates computed in
//! advance (each point on its own grid, moved to the quadruple's finest by shifts).

use super::point::Point3;
use super::predicates::{grid_orient3d_sign, orient3d_adaptive, orient3d_det, orient3d_general};
use crate::num::filter::{record_many, Arithmetic, Pred};
use crate::num::{RationalBackend, Sign, Q};
use std::cell::Cell;

/// CGAL's semi-static `orient3d` bound (`5.1107127829973299e-15`, for the computed
/// determinant of doubles whose differences are at most 1 in magnitude), rounded up far
/// enough to absorb the absolute error of underflowed products (see [`PointSet3::bound`]).
const EXACT_INPUT: f64 = 5.12e-15;
/// [`EXACT_INPUT`] plus the effect of input rounding when some coordinate is not a double: each
/// approximation is within `2^-52·M` of its coordinate (one ulp when all magnitudes are at
/// most the power of two `M`; checked against the coordinate's enclosing interval), so each
/// difference moves by at most `2^-52·a` with `a = 2M`, and the six products of three
/// differences by at most `6·((1 + 2^-52)^3 − 1)·a³ < 4.0e-15·a³`.
const ROUNDED_INPUT: f64 = EXACT_INPUT + 4.0e-15;
/// The range of `a = 2M` (twice the coordinate bound, a power of two) in which the static bound
/// is proven: no product of three differences overflows, and the absolute error of
/// underflowed operations (below `2^-770` there) is absorbed by the margin of [`EXACT_INPUT`]
/// over CGAL's constant, at least `9e-18·a³ ≥ 2^-656`.
const MIN_EXP: i32 = -200;
const MAX_EXP: i32 = 300;

/// One point on its own fixed-point grid, for the exact stage: its coordinates are
/// `ints·2^lo` exactly, every one below `2^hi` in magnitude (`hi − lo <= 60`). `fits` is false
/// for a point with a non-double or subnormal coordinate, or a spread of more than 60 bits.
/// The origin has `lo = i32::MAX`, `hi = i32::MIN`.
#[derive(Clone, Copy, Debug)]
struct Grid {
    ints: [i64; 3],
    lo: i32,
    hi: i32,
    fits: bool,
}

impl Grid {
    fn of(p: &[f64; 3], double: bool) -> Grid {
        let mut g = Grid {
            ints: [0; 3],
            lo: i32::MAX,
            hi: i32::MIN,
            fits: double,
        };
        if !double {
            return g;
        }
        // x = ±m·2^k with the 53-bit significand m (implicit bit set)
        let parts = p.map(|x| {
            let b = x.to_bits();
            let e = ((b >> 52) & 0x7ff) as i32;
            let m = ((b & ((1 << 52) - 1)) | (1 << 52)) as i64;
            (b >> 63 == 1, e, m)
        });
        if parts.iter().any(|&(_, e, m)| e == 0 && m != 1 << 52) {
            // a subnormal coordinate (exponent field 0, fraction nonzero): no grid
            g.fits = false;
            return g;
        }
        for &(_, e, m) in &parts {
            if e != 0 {
                g.hi = g.hi.max(e - 1022);
                g.lo = g.lo.min(e - 1075 + m.trailing_zeros() as i32);
            }
        }
        if g.hi != i32::MIN && g.hi - g.lo > 60 {
            g.fits = false;
            return g;
        }
        for (c, &(neg, e, m)) in parts.iter().enumerate() {
            if e == 0 {
                continue;
            }
            // x / 2^lo = m·2^(k − lo), k = e − 1075: exact either way (lo <= k + tz(m))
            let k = e - 1075;
            let v = if k >= g.lo {
                m << (k - g.lo)
            } else {
                m >> (g.lo - k)
            };
            g.ints[c] = if neg { -v } else { v };
        }
        g
    }
}

/// Points validated once, so that [`PointSet3::orient3d`] on any four of them runs at about
/// plain-f64 speed and is always exact.
///
/// At construction the set finds a power of two `M` bounding every coordinate's magnitude.
/// Every difference of two coordinates is then at most `2M` and the rounding error of the
/// determinant computed in doubles is at most a constant times `(2M)³`: a **static** bound,
/// known before any call. A call computes the plain determinant and compares its magnitude
/// with that bound; nothing else is on the fast path. When the bound does not decide, the sign
/// is found exactly: in 128-bit integers on one fixed-point grid when the four points'
/// coordinates are doubles fitting 60 bits (each point's integer coordinates on its own grid
/// are computed at construction; a call shifts them onto the finest of the four), else by
/// Shewchuk's adaptive predicate, else by intervals and exact rationals. Points whose
/// coordinates are not doubles are allowed: the bound then includes the error of their
/// approximations.
///
/// The decision counts are kept in the set ([`PointSet3::decisions`]) and added to the thread's
/// [`crate::num::filter`] stats when the set is dropped. The arithmetic mode
/// ([`crate::num::filter::arithmetic`]) is the one in force when the set is built. A set is
/// not `Sync` (its counters are `Cell`s): build one per thread.
///
/// # Example
/// ```
/// use penumbra::kernel::{orient3d, Point3, PointSet3};
/// use penumbra::num::{Sign, Q};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let pts = vec![p(0, 0, 0), p(1, 0, 0), p(0, 1, 0), p(0, 0, 1), p(5, 7, 0)];
/// let set = PointSet3::new(pts.clone());
/// assert_eq!(set.orient3d(0, 1, 2, 3), Sign::Positive);
/// assert_eq!(set.orient3d(0, 1, 2, 4), Sign::Zero); // coplanar: decided exactly
/// assert_eq!(set.orient3d(0, 1, 2, 3), orient3d(&pts[0], &pts[1], &pts[2], &pts[3]));
/// assert_eq!(set.decisions(), (2, 1)); // (filtered, exact)
/// assert!(set.bound().is_some());
/// ```
#[derive(Debug)]
pub struct PointSet3<R: RationalBackend = Q> {
    approx: Vec<[f64; 3]>,
    grid: Vec<Grid>,
    points: Vec<Point3<R>>,
    /// The static error bound; `+∞` when none is proven (the mode is not filtered, or the
    /// coordinates are out of range), so that every call takes the exact path.
    eps: f64,
    mode: Arithmetic,
    filtered: Cell<u64>,
    exact: Cell<u64>,
}

impl<R: RationalBackend> PointSet3<R> {
    /// Validates the points: their coordinate bound, their approximations' error and their
    /// fixed-point summaries.
    pub fn new(points: Vec<Point3<R>>) -> PointSet3<R> {
        let approx: Vec<[f64; 3]> = points.iter().map(|p| p.approx()).collect();
        let grid = points
            .iter()
            .zip(&approx)
            .map(|(p, a)| Grid::of(a, p.is_f64_exact()))
            .collect();
        let mode = crate::num::filter::arithmetic();
        let eps = if mode == Arithmetic::Filtered {
            static_bound(&points)
        } else {
            None
        };
        PointSet3 {
            approx,
            grid,
            points,
            eps: eps.unwrap_or(f64::INFINITY),
            mode,
            filtered: Cell::new(0),
            exact: Cell::new(0),
        }
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// The `i`-th point.
    pub fn point(&self, i: usize) -> &Point3<R> {
        &self.points[i]
    }

    /// The static error bound: a determinant of magnitude above it, computed in doubles from
    /// the points' approximations, has the exact determinant's sign. `None` when no bound is
    /// proven for this set (a coordinate bound `M` with `2M` outside `[2^-200, 2^300]`, a
    /// non-finite approximation, or an arithmetic mode other than filtered); every call is
    /// then decided exactly.
    ///
    /// The bound is `c·(2M)³` with `M` the least power of two not below any coordinate's
    /// magnitude (an interval bound, so the approximations obey it too). CGAL's semi-static
    /// analysis gives `c = 5.1107127829973299e-15` for the computed determinant when the
    /// column maxima of the differences are at most 1 and nothing underflows; `2M` bounds
    /// every difference, and the bound only grows with the maxima. Underflowed operations add
    /// an absolute error below `2^-770` in the allowed range, absorbed by rounding `c` up to
    /// `5.12e-15`. When some coordinate is not a double, `c` grows by `4.0e-15` for the
    /// approximations' error (one ulp each). `c·(2M)³` is a power-of-two scaling of `c`: exact.
    pub fn bound(&self) -> Option<f64> {
        self.eps.is_finite().then_some(self.eps)
    }

    /// `(filtered, exact)`: how many calls a filter decided (the static bound, or the
    /// intervals around coordinates that are not doubles), and how many the exact stages did,
    /// since the set was built.
    pub fn decisions(&self) -> (u64, u64) {
        (self.filtered.get(), self.exact.get())
    }

    /// The orientation of points `i, j, k, l` of the set (the sign of
    /// `det[j − i; k − i; l − i]`, as [`super::orient3d`]), always exact. Panics if an index is
    /// out of range, as slice indexing does.
    #[inline]
    pub fn orient3d(&self, i: usize, j: usize, k: usize, l: usize) -> Sign {
        let a = &self.approx;
        let det = orient3d_det(&a[i], &a[j], &a[k], &a[l]);
        if det.abs() > self.eps {
            self.filtered.set(self.filtered.get() + 1);
            // no branch on the sign: on random input it is a coin toss
            return if det > 0.0 {
                Sign::Positive
            } else {
                Sign::Negative
            };
        }
        self.orient3d_slow([i, j, k, l])
    }

    #[cold]
    #[inline(never)]
    fn orient3d_slow(&self, ix: [usize; 4]) -> Sign {
        match self.mode {
            Arithmetic::Filtered => {}
            Arithmetic::Exact => {
                self.exact.set(self.exact.get() + 1);
                let [p, q, r, s] = ix.map(|i| &self.points[i]);
                return super::orient3d_exact(p, q, r, s);
            }
            Arithmetic::F64 => {
                crate::num::filter::record_unchecked(Pred::Orient3d);
                let [p, q, r, s] = ix.map(|i| self.approx[i]);
                return super::orient3d_f64(p, q, r, s);
            }
        }
        self.exact.set(self.exact.get() + 1);
        let g = ix.map(|i| &self.grid[i]);
        if g.iter().all(|g| g.fits) {
            let hi = g.iter().map(|g| g.hi).max().unwrap_or(i32::MIN);
            let lo = g.iter().map(|g| g.lo).min().unwrap_or(i32::MAX);
            if hi == i32::MIN {
                return Sign::Zero; // four times the origin
            }
            if hi - lo <= 60 {
                // every point moved onto the finest of the four grids: shifts of 0..=60 bits
                // of integers below 2^(hi_p − lo_p), so below 2^60 (the origin's zeros stay 0)
                let mut v = [0i64; 12];
                for (n, gp) in g.iter().enumerate() {
                    let sh = gp.lo.saturating_sub(lo) as u32;
                    for c in 0..3 {
                        v[3 * n + c] = gp.ints[c].wrapping_shl(sh);
                    }
                }
                return grid_orient3d_sign(&v);
            }
        }
        let [p, q, r, s] = ix.map(|i| &self.points[i]);
        // Shewchuk's stage declines coordinates outside its proven range (subnormals included)
        if p.is_f64_exact() & q.is_f64_exact() & r.is_f64_exact() & s.is_f64_exact() {
            if let Some(o) = orient3d_adaptive(p.approx(), q.approx(), r.approx(), s.approx()) {
                return o;
            }
        }
        let (o, filtered) = orient3d_general(p, q, r, s);
        if filtered {
            // the intervals decided, after all: count it as the filter's
            self.exact.set(self.exact.get() - 1);
            self.filtered.set(self.filtered.get() + 1);
        }
        o
    }
}

impl<R: RationalBackend> Drop for PointSet3<R> {
    fn drop(&mut self) {
        record_many(Pred::Orient3d, self.filtered.get(), self.exact.get());
    }
}

/// The static bound of a point set (see [`PointSet3::bound`]).
fn static_bound<R: RationalBackend>(points: &[Point3<R>]) -> Option<f64> {
    let mut m = 0.0f64;
    // the largest error of an approximation, bounded above by its enclosing interval
    let mut err = 0.0f64;
    for p in points {
        let a = p.approx();
        for (x, iv) in a.iter().zip(p.enclose()) {
            let (lo, hi) = (iv.lo(), iv.hi());
            if !(lo.is_finite() && hi.is_finite() && lo <= *x && *x <= hi) {
                return None;
            }
            m = m.max(lo.abs()).max(hi.abs());
            if !p.is_f64_exact() {
                // rounded up, so an upper bound
                err = err.max((x - lo).next_up()).max((hi - x).next_up());
            }
        }
    }
    let rounded = err > 0.0;
    // a = 2M, M the least power of two >= m (m = 0: all points at the origin, any bound)
    let e = if m == 0.0 {
        0
    } else {
        // m = f·2^(exp-1023) with f in [1, 2): M = 2^(exp-1022), or m itself when f = 1
        let bits = m.to_bits();
        let exp = ((bits >> 52) & 0x7ff) as i32;
        if exp == 0 {
            return None; // subnormal bound: outside the proven range anyway
        }
        let pow2 = bits & ((1 << 52) - 1) == 0;
        exp - 1023 + if pow2 { 0 } else { 1 }
    };
    let a_exp = e + 1;
    if !(MIN_EXP..=MAX_EXP).contains(&a_exp) {
        return None;
    }
    // each approximation within 2^-52·M of its coordinate (one ulp; checked, not assumed)
    if err > f64::from_bits(((1023 + e - 52) as u64) << 52) {
        return None;
    }
    let c = if rounded { ROUNDED_INPUT } else { EXACT_INPUT };
    // c · 2^(3·a_exp), by exact power-of-two steps (no intermediate over- or underflow: the
    // product stays within [2^-660, 2^860])
    let mut eps = c;
    let mut k = 3 * a_exp;
    while k > 0 {
        let step = k.min(500);
        eps *= f64::from_bits(((1023 + step) as u64) << 52);
        k -= step;
    }
    while k < 0 {
        let step = (-k).min(500);
        eps /= f64::from_bits(((1023 + step) as u64) << 52);
        k += step;
    }
    Some(eps)
}
