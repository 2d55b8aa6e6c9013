//! Orientation predicates, exact and filtered.
//!
//! Each predicate is written once over [`Ring`] (`orient3d_in` ...) and offered as
//! * `orient3d` — **filtered** (the default): a semi-static f64 filter when all coordinates
//!   are doubles, else an interval filter, else exact; every outcome counted in
//!   [`crate::num::filter`];
//! * `orient3d_exact` — always exact rational arithmetic;
//! * `orient3d_f64` — plain floating point, no guarantee (for measuring only).
//!
//! The semi-static error bounds are CGAL's (`Filtered_kernel/internal/Static_filters/
//! Orientation_{2,3}.h`, derived with its `Static_filter_error` forward error analysis) for
//! exactly the same evaluation order, which the code below reproduces term by term:
//! differences to the first point, then `m01 = a00*a11 - a10*a01`, `m02 = a00*a21 - a20*a01`,
//! `m12 = a10*a21 - a20*a11`, `det = m01*a22 - m02*a12 + m12*a02`. The bound is
//! `eps = 5.1107127829973299e-15 · maxx · maxy · maxz` (maxima of the absolute differences per
//! axis), valid when the smallest maximum is at least 1e-97 (no underflow in `eps`) and the
//! largest below 1e102 (no overflow in `det`); outside that range the filter abstains.
//!
//! When the semi-static filter abstains on double coordinates, Shewchuk's adaptive exact
//! predicate decides ([`orient3d_adaptive`], within its proven range), before exact rationals.

use super::point::Point3;
use crate::num::filter::{record, record_unchecked, Arithmetic, Pred};
use crate::num::{Interval, RationalBackend, Ring, Sign};

/// A point of the plane with exact coordinates and an f64 shadow.
#[derive(Clone, Debug)]
pub struct Point2<R = crate::num::Q> {
    c: [R; 2],
    approx: [f64; 2],
    /// Enclosing intervals of the coordinates, computed once (the interval filter's input).
    enc: [Interval; 2],
    f64_exact: bool,
}

impl<R: PartialEq> PartialEq for Point2<R> {
    fn eq(&self, o: &Self) -> bool {
        self.c == o.c
    }
}
impl<R: Eq> Eq for Point2<R> {}

impl<R: RationalBackend> Point2<R> {
    /// A point from exact coordinates.
    pub fn new(c: [R; 2]) -> Point2<R> {
        let approx = [c[0].to_f64(), c[1].to_f64()];
        let enc = [0, 1].map(|i| {
            let (lo, hi) = c[i].enclose();
            Interval::new(lo, hi)
        });
        let f64_exact = (0..2).all(|i| approx[i].is_finite() && enc[i].lo() == enc[i].hi());
        Point2 {
            c,
            approx,
            enc,
            f64_exact,
        }
    }
    /// A point whose coordinates' nearest doubles and enclosures are known already (a
    /// projection of a [`crate::kernel::Point3`]): exactly what [`Point2::new`] would compute.
    pub(crate) fn from_cached(c: [R; 2], approx: [f64; 2], enc: [Interval; 2]) -> Point2<R> {
        debug_assert!((0..2).all(|i| approx[i] == c[i].to_f64()));
        let f64_exact = (0..2).all(|i| approx[i].is_finite() && enc[i].lo() == enc[i].hi());
        Point2 {
            c,
            approx,
            enc,
            f64_exact,
        }
    }
    /// Integer coordinates.
    pub fn from_i64(x: i64, y: i64) -> Point2<R> {
        Point2::new([R::from_i64(x), R::from_i64(y)])
    }
    /// The exact coordinates.
    pub fn coords(&self) -> &[R; 2] {
        &self.c
    }
    /// Nearest doubles.
    pub fn approx(&self) -> [f64; 2] {
        self.approx
    }
    /// Whether [`Point2::approx`] is exactly this point (both coordinates are finite doubles).
    pub fn is_f64_exact(&self) -> bool {
        self.f64_exact
    }
    /// Enclosing intervals of the coordinates (computed once, at construction).
    pub fn enclose(&self) -> [Interval; 2] {
        self.enc
    }
}

/// `sign det[q - p; r - p]` in any ring: positive when `p, q, r` turn counter-clockwise.
pub fn orient2d_in<F: Ring>(p: &[F; 2], q: &[F; 2], r: &[F; 2]) -> Option<Sign> {
    let a00 = q[0].clone() - p[0].clone();
    let a01 = q[1].clone() - p[1].clone();
    let a10 = r[0].clone() - p[0].clone();
    let a11 = r[1].clone() - p[1].clone();
    (a00 * a11 - a10 * a01).sign()
}

/// `sign det[q - p; r - p; s - p]` in any ring: positive when `s` lies on the side of the
/// plane `(p, q, r)` that `(q - p) × (r - p)` points to (CGAL's `orientation`).
pub fn orient3d_in<F: Ring>(p: &[F; 3], q: &[F; 3], r: &[F; 3], s: &[F; 3]) -> Option<Sign> {
    orient3d_det(p, q, r, s).sign()
}

/// `det[q - p; r - p; s - p]` in any ring, by the 2×2 minors of the first two columns (the
/// order of operations the f64 filters' error bounds are for).
#[inline]
pub(super) fn orient3d_det<F: Ring>(p: &[F; 3], q: &[F; 3], r: &[F; 3], s: &[F; 3]) -> F {
    let d = |a: &[F; 3], i: usize| a[i].clone() - p[i].clone();
    let (a00, a01, a02) = (d(q, 0), d(q, 1), d(q, 2));
    let (a10, a11, a12) = (d(r, 0), d(r, 1), d(r, 2));
    let (a20, a21, a22) = (d(s, 0), d(s, 1), d(s, 2));
    let m01 = a00.clone() * a11.clone() - a10.clone() * a01.clone();
    let m02 = a00 * a21.clone() - a20.clone() * a01;
    let m12 = a10 * a21 - a20 * a11;
    m01 * a22 - m02 * a12 + m12 * a02
}

/// The semi-static filter of `orient2d` on doubles; `None` when it abstains. Inputs must be
/// finite.
#[inline]
pub fn orient2d_static(p: [f64; 2], q: [f64; 2], r: [f64; 2]) -> Option<Sign> {
    let (pqx, pqy, prx, pry) = (q[0] - p[0], q[1] - p[1], r[0] - p[0], r[1] - p[1]);
    let det = pqx * pry - prx * pqy;
    let mut maxx = pqx.abs().max(prx.abs());
    let mut maxy = pqy.abs().max(pry.abs());
    if maxx > maxy {
        std::mem::swap(&mut maxx, &mut maxy);
    }
    if maxx < 1e-146 {
        if maxx == 0.0 {
            return Some(Sign::Zero);
        }
    } else if maxy < 1e153 {
        let eps = 8.887_205_737_259_28e-16 * maxx * maxy;
        if det > eps {
            return Some(Sign::Positive);
        }
        if det < -eps {
            return Some(Sign::Negative);
        }
    }
    None
}

/// The semi-static filter of `orient3d` on doubles; `None` when it abstains. Inputs must be
/// finite.
#[inline]
pub fn orient3d_static(p: [f64; 3], q: [f64; 3], r: [f64; 3], s: [f64; 3]) -> Option<Sign> {
    let (strict, sign) = semi_static3(p, q, r, s);
    if strict {
        Some(sign)
    } else if zero_column(&p, &q, &r, &s) {
        // the three difference vectors span at most a plane
        Some(Sign::Zero)
    } else {
        None
    }
}

/// Whether a coordinate is the same in all four points: then the three difference vectors
/// have a zero column and `orient3d` is exactly zero. Only the abstention paths ask (it is
/// not computed on the hot path).
fn zero_column(p: &[f64; 3], q: &[f64; 3], r: &[f64; 3], s: &[f64; 3]) -> bool {
    (0..3).any(|i| p[i] == q[i] && p[i] == r[i] && p[i] == s[i])
}

/// CGAL's semi-static `orient3d` filter: `(decided, sign)`, `sign` meaningful when `decided`
/// (then nonzero). Written with no branch on the sign, which on random input is a coin toss:
/// callers branch once, on `decided`, which is almost always true.
#[inline(always)]
fn semi_static3(p: [f64; 3], q: [f64; 3], r: [f64; 3], s: [f64; 3]) -> (bool, Sign) {
    let (pqx, pqy, pqz) = (q[0] - p[0], q[1] - p[1], q[2] - p[2]);
    let (prx, pry, prz) = (r[0] - p[0], r[1] - p[1], r[2] - p[2]);
    let (psx, psy, psz) = (s[0] - p[0], s[1] - p[1], s[2] - p[2]);
    let maxx = fmax(fmax(pqx.abs(), prx.abs()), psx.abs());
    let maxy = fmax(fmax(pqy.abs(), pry.abs()), psy.abs());
    let maxz = fmax(fmax(pqz.abs(), prz.abs()), psz.abs());
    let m01 = pqx * pry - prx * pqy;
    let m02 = pqx * psy - psx * pqy;
    let m12 = prx * psy - psx * pry;
    let det = m01 * psz - m02 * prz + m12 * pqz;
    let eps = 5.110_712_782_997_33e-15 * maxx * maxy * maxz;
    // The bound holds when no intermediate underflows or overflows: each column maximum at
    // least 1e-97 and below 1e102 (CGAL's thresholds). Positive doubles order like their bit
    // patterns, so each range test is one subtraction and one unsigned comparison (NaN's
    // patterns lie above the range: never decided).
    const LO: u64 = 1e-97f64.to_bits();
    const SPAN: u64 = 1e102f64.to_bits() - LO;
    let in_range = |m: f64| m.to_bits().wrapping_sub(LO) < SPAN;
    let decided = (det.abs() > eps) & in_range(maxx) & in_range(maxy) & in_range(maxz);
    let sign = if det > 0.0 {
        Sign::Positive
    } else {
        Sign::Negative
    };
    (decided, sign)
}

/// `max` of two doubles as one instruction (`f64::max` also orders NaN, which costs three or
/// four more; the filters meet NaN only on non-finite input, which their callers reject).
#[inline(always)]
fn fmax(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// Mantissa bits of an f64 (without the implicit leading one).
const MANTISSA: u64 = (1 << 52) - 1;

/// Exact `orient3d` of doubles in 128-bit integer arithmetic, when the twelve coordinates fit
/// one fixed-point grid of at most 60 bits; `None` otherwise (a zero point set is `Zero`).
///
/// Every nonzero normal double is `m·2^k` with an odd integer `m`; with `lo` the least such `k`
/// and `|x| < 2^hi` for all coordinates, `x / 2^lo` is an integer below `2^60` when
/// `hi - lo <= 60`. Differences are then below `2^61`, the 2×2 minors below `2^123` (`i128`),
/// and each term `d·minor` is split as `d·low64 + d·high64·2^64`, both `i128` without
/// overflow (`< 2^125` and `< 2^120`); the three-term sums and the final carry fit as well, so
/// the sign is exact. Typical coordinates (same-magnitude doubles, integers) pass; a spread of
/// magnitudes (or subnormals) leaves the decision to [`orient3d_adaptive`].
///
/// # Example
/// ```
/// use penumbra::kernel::orient3d_fixed;
/// use penumbra::num::Sign;
/// let o = [0.0, 0.0, 0.0];
/// // 0.1 + 0.2 is one ulp above 0.3 in doubles: the fourth point is just above z = x + y
/// let s = orient3d_fixed(o, [1.0, 0.0, 1.0], [0.0, 1.0, 1.0], [0.1, 0.2, 0.1 + 0.2]);
/// assert_eq!(s, Some(Sign::Positive));
/// assert_eq!(orient3d_fixed(o, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [3.0, 5.0, 0.0]), Some(Sign::Zero));
/// // 1 and 2^-80 do not fit one 60-bit grid
/// assert_eq!(orient3d_fixed(o, [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 2f64.powi(-80)]), None);
/// ```
pub fn orient3d_fixed(p: [f64; 3], q: [f64; 3], r: [f64; 3], s: [f64; 3]) -> Option<Sign> {
    // Branch-free over the coordinates (their signs and magnitudes are data, often random):
    // one pass over the exponents for the grid (a second, with trailing zeros, only when the
    // exponents spread too far), one to convert.
    let xs = [
        p[0], p[1], p[2], q[0], q[1], q[2], r[0], r[1], r[2], s[0], s[1], s[2],
    ];
    // Exponent fields: the largest, and the smallest of the nonzero coordinates.
    let mut emax = 0i32;
    let mut emin = 0x7ffi32;
    let mut bad = false;
    for &x in &xs {
        let b = x.to_bits();
        let e = ((b >> 52) & 0x7ff) as i32;
        bad |= (e == 0x7ff) | ((e == 0) & (b << 1 != 0)); // non-finite or subnormal
        emax = emax.max(e);
        emin = emin.min(if e == 0 { 0x7ff } else { e });
    }
    if bad {
        return None;
    }
    if emax == 0 {
        return Some(Sign::Zero); // all coordinates zero
    }
    // |x| < 2^(e - 1022) and x is a multiple of 2^(e - 1075 + tz), tz the trailing zeros of
    // its 53-bit significand: hi bounds all magnitudes, lo is the finest grid step. A spread of
    // exponents up to 7 fits 60 bits with tz ignored; wider ones need the trailing zeros
    // (integers of different sizes, for example).
    let hi = emax - 1022;
    let mut lo = emin - 1075;
    if hi - lo > 60 {
        lo = i32::MAX;
        for &x in &xs {
            let b = x.to_bits();
            let e = ((b >> 52) & 0x7ff) as i32;
            let tz = ((b & MANTISSA) | (1 << 52)).trailing_zeros() as i32;
            lo = lo.min(if e == 0 { i32::MAX } else { e - 1075 + tz });
        }
    }
    fixed_grid_sign(&xs, hi, lo)
}

/// The fixed-point stage of [`orient3d_fixed`] once the grid is known: `xs` the twelve
/// coordinates of `p, q, r, s` (finite, no subnormal), every one below `2^hi` in magnitude
/// and a multiple of `2^lo`. `None` when the grid is wider than 60 bits.
fn fixed_grid_sign(xs: &[f64; 12], hi: i32, lo: i32) -> Option<Sign> {
    // x / 2^lo is an integer below 2^60 (and no rounding: a power-of-two scaling of a double
    // with at most 53 significant bits), so the product by 2^-lo and the conversion are exact;
    // 2^-lo must itself be a normal double
    if hi.saturating_sub(lo) > 60 || !(-1022..=1022).contains(&lo) {
        return None;
    }
    let scale = f64::from_bits(((1023 - lo) as u64) << 52);
    let mut v = [0i64; 12];
    for (vi, &x) in v.iter_mut().zip(xs) {
        *vi = (x * scale) as i64;
    }
    Some(grid_orient3d_sign(&v))
}

/// The exact sign of `orient3d` of four points with integer coordinates below `2^60` in
/// magnitude (`v`: `p, q, r, s`, three each), in 128-bit arithmetic.
#[inline]
pub(super) fn grid_orient3d_sign(v: &[i64; 12]) -> Sign {
    // differences below 2^61, so every product below is i64 × i64
    let d = |i: usize| v[i] - v[i % 3];
    let (a00, a01, a02) = (d(3), d(4), d(5));
    let (a10, a11, a12) = (d(6), d(7), d(8));
    let (a20, a21, a22) = (d(9), d(10), d(11));
    let w = |x: i64, y: i64| x as i128 * y as i128;
    let m01 = w(a00, a11) - w(a10, a01);
    let m02 = w(a00, a21) - w(a20, a01);
    let m12 = w(a10, a21) - w(a20, a11);
    // each minor m = h·2^64 + l with l = the low word read as signed, |h| <= 2^59
    let split = |m: i128| {
        let l = m as i64;
        (((m - l as i128) >> 64) as i64, l)
    };
    let (h01, l01) = split(m01);
    let (h02, l02) = split(m02);
    let (h12, l12) = split(m12);
    // det = m01·a22 - m02·a12 + m12·a02 = high·2^64 + low, |low| < 3·2^124, |high| < 2^122
    let low = w(l01, a22) - w(l02, a12) + w(l12, a02);
    let high = w(h01, a22) - w(h02, a12) + w(h12, a02);
    let (low_h, low_l) = split(low);
    // det = top·2^64 + low_l with |low_l| <= 2^63: the sign of top unless top is 0
    let top = high + low_h as i128;
    if top > 0 {
        Sign::Positive
    } else if top < 0 {
        Sign::Negative
    } else {
        Sign::of_i32(low_l.signum() as i32)
    }
}

/// Filtered orientation of three points of the plane.
///
/// # Example
/// ```
/// use penumbra::kernel::{orient2d, Point2};
/// use penumbra::num::{Sign, Q};
/// let p = |x, y| Point2::<Q>::from_i64(x, y);
/// assert_eq!(orient2d(&p(0, 0), &p(1, 0), &p(0, 1)), Sign::Positive);
/// assert_eq!(orient2d(&p(0, 0), &p(1, 1), &p(2, 2)), Sign::Zero);
/// ```
pub fn orient2d<R: RationalBackend>(p: &Point2<R>, q: &Point2<R>, r: &Point2<R>) -> Sign {
    match crate::num::filter::arithmetic() {
        Arithmetic::Filtered => {}
        Arithmetic::Exact => {
            record(Pred::Orient2d, false);
            return orient2d_exact(p, q, r);
        }
        Arithmetic::F64 => {
            record_unchecked(Pred::Orient2d);
            return orient2d_f64(p.approx, q.approx, r.approx);
        }
    }
    if p.f64_exact && q.f64_exact && r.f64_exact {
        if let Some(s) = orient2d_static(p.approx, q.approx, r.approx) {
            record(Pred::Orient2d, true);
            return s;
        }
    }
    if let Some(s) = orient2d_in(&p.enclose(), &q.enclose(), &r.enclose()) {
        record(Pred::Orient2d, true);
        return s;
    }
    record(Pred::Orient2d, false);
    if p == q || q == r || p == r {
        return Sign::Zero;
    }
    orient2d_exact(p, q, r)
}

/// Exact orientation of three points of the plane (no filter).
pub fn orient2d_exact<R: RationalBackend>(p: &Point2<R>, q: &Point2<R>, r: &Point2<R>) -> Sign {
    orient2d_in(&p.c, &q.c, &r.c).unwrap_or(Sign::Zero)
}

/// Plain-f64 orientation of three points (no guarantee; measuring only).
pub fn orient2d_f64(p: [f64; 2], q: [f64; 2], r: [f64; 2]) -> Sign {
    orient2d_in(&p, &q, &r).unwrap_or(Sign::Zero)
}

/// Filtered orientation of four points of space.
///
/// # Example
/// ```
/// use penumbra::kernel::{orient3d, Point3};
/// use penumbra::num::{Sign, Q};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// assert_eq!(orient3d(&p(0,0,0), &p(1,0,0), &p(0,1,0), &p(0,0,1)), Sign::Positive);
/// assert_eq!(orient3d(&p(0,0,0), &p(1,0,0), &p(0,1,0), &p(5,7,0)), Sign::Zero);
/// ```
pub fn orient3d<R: RationalBackend>(
    p: &Point3<R>,
    q: &Point3<R>,
    r: &Point3<R>,
    s: &Point3<R>,
) -> Sign {
    // Hot path: points that are doubles, decided by the semi-static filter. Everything else
    // is out of line, so that the common case stays a few dozen instructions (the flags are
    // and-ed, not short-circuited: one branch instead of four).
    let doubles = p.is_f64_exact() & q.is_f64_exact() & r.is_f64_exact() & s.is_f64_exact();
    if doubles {
        let (decided, sign) = semi_static3(p.approx(), q.approx(), r.approx(), s.approx());
        if decided & (crate::num::filter::arithmetic() == Arithmetic::Filtered) {
            record(Pred::Orient3d, true);
            return sign;
        }
    }
    orient3d_slow(p, q, r, s, doubles)
}

#[cold]
#[inline(never)]
fn orient3d_slow<R: RationalBackend>(
    p: &Point3<R>,
    q: &Point3<R>,
    r: &Point3<R>,
    s: &Point3<R>,
    doubles: bool,
) -> Sign {
    match crate::num::filter::arithmetic() {
        Arithmetic::Filtered => {}
        Arithmetic::Exact => {
            record(Pred::Orient3d, false);
            return orient3d_exact(p, q, r, s);
        }
        Arithmetic::F64 => {
            record_unchecked(Pred::Orient3d);
            return orient3d_f64(p.approx(), q.approx(), r.approx(), s.approx());
        }
    }
    if doubles {
        let (a, b, c, d) = (p.approx(), q.approx(), r.approx(), s.approx());
        if zero_column(&a, &b, &c, &d) {
            record(Pred::Orient3d, true);
            return Sign::Zero;
        }
        if let Some(o) = orient3d_fixed(a, b, c, d).or_else(|| orient3d_adaptive(a, b, c, d)) {
            record(Pred::Orient3d, false);
            return o;
        }
    }
    let (o, filtered) = orient3d_general(p, q, r, s);
    record(Pred::Orient3d, filtered);
    o
}

/// The last stages of the filtered `orient3d`, for any points: intervals around the
/// coordinates, then exact rationals. Returns the sign and whether the intervals decided.
pub(super) fn orient3d_general<R: RationalBackend>(
    p: &Point3<R>,
    q: &Point3<R>,
    r: &Point3<R>,
    s: &Point3<R>,
) -> (Sign, bool) {
    match orient3d_in(&p.enclose(), &q.enclose(), &r.enclose(), &s.enclose()) {
        Some(o) => (o, true),
        None => (orient3d_exact(p, q, r, s), false),
    }
}

/// Nonzero coordinates of at least this magnitude, and at most [`ADAPTIVE_MAX`], keep
/// Shewchuk's adaptive orient3d exact (see [`orient3d_adaptive`]).
const ADAPTIVE_MIN: f64 = 1.0 / (1u64 << 60) as f64 / (1u64 << 60) as f64 / (1u64 << 20) as f64; // 2^-140
/// See [`ADAPTIVE_MIN`].
const ADAPTIVE_MAX: f64 = (1u64 << 60) as f64 * (1u64 << 60) as f64 * (1u64 << 20) as f64; // 2^140

/// Shewchuk's adaptive exact `orient3d` (the `robust` crate) on doubles, where its exactness
/// proof holds; `None` elsewhere.
///
/// Shewchuk's predicates are exact when no operation underflows or overflows. With every
/// nonzero coordinate of magnitude in `[2^-140, 2^140]`, every coordinate is a multiple of
/// `2^-192`, so every difference, rounding tail and product term of degree at most 3 that the
/// expansion arithmetic forms is a multiple of `2^-576` (far above the smallest normal double,
/// `2^-1022`), and every magnitude stays below `2^430` (far below the largest, `2^1024`); the
/// error-bound estimates it compares against are of the same orders times `2^-53`.
pub fn orient3d_adaptive(p: [f64; 3], q: [f64; 3], r: [f64; 3], s: [f64; 3]) -> Option<Sign> {
    let ok = |x: f64| x == 0.0 || (ADAPTIVE_MIN..=ADAPTIVE_MAX).contains(&x.abs());
    if ![p, q, r, s].iter().all(|c| c.iter().all(|&x| ok(x))) {
        return None;
    }
    let c = |a: [f64; 3]| robust::Coord3D {
        x: a[0],
        y: a[1],
        z: a[2],
    };
    // robust's sign is Shewchuk's convention, the opposite of ours (CGAL's)
    let v = robust::orient3d(c(p), c(q), c(r), c(s));
    Some(if v < 0.0 {
        Sign::Positive
    } else if v > 0.0 {
        Sign::Negative
    } else {
        Sign::Zero
    })
}

/// A coordinate given to [`orient3d_doubles`] was NaN or infinite.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NonFiniteInput;

impl std::fmt::Display for NonFiniteInput {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "a coordinate is NaN or infinite: not a point of space")
    }
}

impl std::error::Error for NonFiniteInput {}

/// Filtered exact orientation of four points given by doubles: the semi-static filter, then
/// the exact stages [`orient3d_fixed`] and [`orient3d_adaptive`], then exact rationals.
/// Non-finite input is an error, never a silently wrong sign.
///
/// # Example
/// ```
/// use penumbra::kernel::orient3d_doubles;
/// use penumbra::num::Sign;
/// let o = [0.0, 0.0, 0.0];
/// assert_eq!(orient3d_doubles(&o, &[1.0, 0.0, 0.0], &[0.0, 1.0, 0.0], &[0.0, 0.0, 1.0]), Ok(Sign::Positive));
/// // 0.1 + 0.2 is not 0.3 in doubles: the fourth point is off the plane z = x + y by an ulp
/// assert_eq!(orient3d_doubles(&o, &[1.0, 0.0, 1.0], &[0.0, 1.0, 1.0], &[0.1, 0.2, 0.1 + 0.2]), Ok(Sign::Positive));
/// assert!(orient3d_doubles(&o, &o, &o, &[f64::NAN, 0.0, 0.0]).is_err());
/// ```
#[inline(always)]
pub fn orient3d_doubles(
    p: &[f64; 3],
    q: &[f64; 3],
    r: &[f64; 3],
    s: &[f64; 3],
) -> Result<Sign, NonFiniteInput> {
    // The static filter presumes finite input: with a NaN or an infinity it never returns a
    // strict sign (every comparison with the NaN or infinite bound fails). Whether a Zero may
    // be trusted (only for finite input) is decided on the slow path.
    let (decided, sign) = semi_static3(*p, *q, *r, *s);
    if decided {
        record(Pred::Orient3d, true);
        Ok(sign)
    } else {
        // by reference: taken by value, the coordinates were copied to the stack on every
        // call for this rare one
        orient3d_doubles_slow(p, q, r, s)
    }
}

#[cold]
#[inline(never)]
fn orient3d_doubles_slow(
    p: &[f64; 3],
    q: &[f64; 3],
    r: &[f64; 3],
    s: &[f64; 3],
) -> Result<Sign, NonFiniteInput> {
    let (p, q, r, s) = (*p, *q, *r, *s);
    let finite = || [p, q, r, s].iter().flatten().all(|x| x.is_finite());
    if zero_column(&p, &q, &r, &s) && finite() {
        record(Pred::Orient3d, true);
        return Ok(Sign::Zero);
    }
    // the fixed-point stage declines non-finite input itself
    if let Some(o) = orient3d_fixed(p, q, r, s) {
        record(Pred::Orient3d, false);
        return Ok(o);
    }
    if !finite() {
        return Err(NonFiniteInput);
    }
    record(Pred::Orient3d, false);
    if let Some(o) = orient3d_adaptive(p, q, r, s) {
        return Ok(o);
    }
    let pt = |a: [f64; 3]| {
        Point3::<crate::num::Q>::from_f64(a[0], a[1], a[2]).map_err(|_| NonFiniteInput)
    };
    Ok(orient3d_exact(&pt(p)?, &pt(q)?, &pt(r)?, &pt(s)?))
}

/// Exact orientation of four points (no filter).
pub fn orient3d_exact<R: RationalBackend>(
    p: &Point3<R>,
    q: &Point3<R>,
    r: &Point3<R>,
    s: &Point3<R>,
) -> Sign {
    orient3d_in(p.coords(), q.coords(), r.coords(), s.coords()).unwrap_or(Sign::Zero)
}

/// Plain-f64 orientation of four points (no guarantee; measuring only): the benchmarks'
/// baseline, so written as fast as plain floating point goes — the same determinant as the
/// filter's, and the sign taken without a branch (on random input the sign is a coin toss, and
/// a branch on it costs a misprediction every other call).
#[inline]
pub fn orient3d_f64(p: [f64; 3], q: [f64; 3], r: [f64; 3], s: [f64; 3]) -> Sign {
    let det = orient3d_det(&p, &q, &r, &s);
    match (det > 0.0) as i8 - (det < 0.0) as i8 {
        1 => Sign::Positive,
        -1 => Sign::Negative,
        _ => Sign::Zero,
    }
}
