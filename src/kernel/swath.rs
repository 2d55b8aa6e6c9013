//! The swath: the ruled quadric through three pairwise skew lines, and its plane sections.
//!
//! Under a linear light, the shadow edge traced by an apparent vertex (the crossing of two
//! scene edges seen from the light) lies on the quadric swept by the lines meeting the light
//! and both edges; its trace on a receiver's plane is a conic with rational coefficients.

use super::linalg::null_space;
use super::line::{plane_frame, Line, Plane};
use super::point::{vec3, Point3};
use crate::num::filter::{self, Construction};
use crate::num::{RationalBackend, Sign};

/// A quadric `xᵀ M x = 0` in homogeneous coordinates `x = (x, y, z, 1)`; `M` symmetric 4×4.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Quadric<R> {
    /// The symmetric matrix.
    pub m: [[R; 4]; 4],
}

/// Why three lines do not define a swath.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SwathDegeneracy {
    /// Two of the lines are the same line.
    Identical(usize, usize),
    /// Two lines meet in a finite point.
    Intersecting(usize, usize),
    /// Two lines are parallel.
    Parallel(usize, usize),
    /// All three pass through one point.
    Concurrent,
    /// All three lie in one plane.
    Coplanar,
}

impl<R: RationalBackend> Quadric<R> {
    /// The value of the quadratic form at an affine point.
    pub fn eval(&self, p: &[R; 3]) -> R {
        let x = [p[0].clone(), p[1].clone(), p[2].clone(), R::one()];
        let mut s = R::zero();
        for i in 0..4 {
            for j in 0..4 {
                s = s + self.m[i][j].clone() * x[i].clone() * x[j].clone();
            }
        }
        s
    }
}

/// The quadric containing three pairwise skew lines (unique up to a factor).
///
/// # Example
/// ```
/// use penumbra::kernel::{swath, Line, Point3};
/// use penumbra::num::{Q, Ring};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// // three lines x = c, z = c y of the paraboloid z = x y
/// let l = |c| Line::through(&p(c, 0, 0), &p(c, 1, c)).unwrap();
/// let q = swath(&l(0), &l(1), &l(2)).unwrap();
/// assert_eq!(q.eval(&[Q::from_i64(3), Q::from_i64(5), Q::from_i64(15)]), Q::zero()); // (3, 5, 15) on z = xy
/// ```
pub fn swath<R: RationalBackend>(
    a: &Line<R>,
    b: &Line<R>,
    c: &Line<R>,
) -> Result<Quadric<R>, SwathDegeneracy> {
    let ls = [a, b, c];
    if let Some(d) = degeneracy(&ls) {
        return Err(d);
    }
    filter::built(Construction::Swath);
    // three points on each line, 10 unknown coefficients of the quadric
    let mut rows: Vec<Vec<R>> = Vec::new();
    for l in ls {
        let p0 = l.nearest_origin().ok_or(SwathDegeneracy::Coplanar)?;
        for t in [0i64, 1, 2] {
            let t = R::from_i64(t);
            let x = [0, 1, 2].map(|i| p0[i].clone() + t.clone() * l.d[i].clone());
            rows.push(monomials(&x));
        }
    }
    let ns = null_space(&rows, 10);
    let v = ns.first().ok_or(SwathDegeneracy::Coplanar)?;
    Ok(from_coefficients(v))
}

/// `[x², y², z², xy, xz, yz, x, y, z, 1]`.
fn monomials<R: RationalBackend>(x: &[R; 3]) -> Vec<R> {
    let [a, b, c] = x.clone();
    vec![
        a.clone() * a.clone(),
        b.clone() * b.clone(),
        c.clone() * c.clone(),
        a.clone() * b.clone(),
        a.clone() * c.clone(),
        b.clone() * c.clone(),
        a,
        b,
        c,
        R::one(),
    ]
}

fn from_coefficients<R: RationalBackend>(v: &[R]) -> Quadric<R> {
    let h = |x: &R| x.clone() / R::from_i64(2);
    let m = [
        [v[0].clone(), h(&v[3]), h(&v[4]), h(&v[6])],
        [h(&v[3]), v[1].clone(), h(&v[5]), h(&v[7])],
        [h(&v[4]), h(&v[5]), v[2].clone(), h(&v[8])],
        [h(&v[6]), h(&v[7]), h(&v[8]), v[9].clone()],
    ];
    Quadric { m }
}

fn degeneracy<R: RationalBackend>(ls: &[&Line<R>; 3]) -> Option<SwathDegeneracy> {
    let pairs = [(0, 1), (0, 2), (1, 2)];
    let meeting: Vec<(usize, usize)> = pairs
        .iter()
        .copied()
        .filter(|&(i, j)| ls[i].side_exact(ls[j]) == Sign::Zero)
        .collect();
    if meeting.is_empty() {
        return None;
    }
    if meeting.len() == 3 && !pairs.iter().any(|&(i, j)| ls[i].same_line(ls[j])) {
        if let Some(p) = ls[0].meet_line(ls[1]) {
            if ls[2].contains_h(&p) {
                return Some(SwathDegeneracy::Concurrent);
            }
        }
        if let Some(pl) = ls[0].join_line(ls[1]) {
            if pl.contains_line(ls[2]) {
                return Some(SwathDegeneracy::Coplanar);
            }
        }
    }
    let (i, j) = meeting[0];
    Some(if ls[i].same_line(ls[j]) {
        SwathDegeneracy::Identical(i, j)
    } else if ls[i].is_parallel(ls[j]) {
        SwathDegeneracy::Parallel(i, j)
    } else {
        SwathDegeneracy::Intersecting(i, j)
    })
}

/// The kind of a real plane conic `A u² + B uv + C v² + D u + E v + F = 0` (in the report:
/// its `snake_case` name).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ConicKind {
    /// A real ellipse (circles included).
    Ellipse,
    /// A parabola.
    Parabola,
    /// A hyperbola.
    Hyperbola,
    /// Two lines crossing at a point: the directrix case of a swath section.
    CrossingLines,
    /// Two distinct parallel lines.
    ParallelLines,
    /// One (double) line.
    OneLine,
    /// A single real point (two conjugate imaginary lines).
    Point,
    /// No real point.
    Empty,
    /// Every point of the plane (all coefficients zero).
    WholePlane,
}

/// A conic in the plane frame `x = origin + u·e1 + v·e2`, with exact coefficients
/// `[A, B, C, D, E, F]` of `A u² + B uv + C v² + D u + E v + F`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Conic<R> {
    /// The frame's origin (a point of the plane).
    pub origin: [R; 3],
    /// First frame vector.
    pub e1: [R; 3],
    /// Second frame vector.
    pub e2: [R; 3],
    /// `[A, B, C, D, E, F]`.
    pub coefficients: [R; 6],
    /// Its classification.
    pub kind: ConicKind,
}

/// The section of a quadric by a plane, in the plane's documented frame ([`plane_frame`]).
///
/// # Example
/// ```
/// use penumbra::kernel::{swath, section, ConicKind, Line, Plane, Point3};
/// use penumbra::num::{Q, Ring};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let l = |c| Line::through(&p(c, 0, 0), &p(c, 1, c)).unwrap();
/// let q = swath(&l(0), &l(1), &l(2)).unwrap(); // z = xy
/// // z = 1 cuts z = xy in the hyperbola xy = 1
/// let z1 = Plane { n: [Q::zero(), Q::zero(), Q::one()], n0: -Q::one() };
/// assert_eq!(section(&q, &z1).unwrap().kind, ConicKind::Hyperbola);
/// // z = 0 cuts it in the two axes: the directrix case
/// let z0 = Plane { n: [Q::zero(), Q::zero(), Q::one()], n0: Q::zero() };
/// assert_eq!(section(&q, &z0).unwrap().kind, ConicKind::CrossingLines);
/// ```
pub fn section<R: RationalBackend>(q: &Quadric<R>, pl: &Plane<R>) -> Option<Conic<R>> {
    let (o, e1, e2) = plane_frame(pl)?;
    filter::built(Construction::Conic);
    // homogeneous frame columns: (e1, 0), (e2, 0), (o, 1)
    let cols: [[R; 4]; 3] = [
        [e1[0].clone(), e1[1].clone(), e1[2].clone(), R::zero()],
        [e2[0].clone(), e2[1].clone(), e2[2].clone(), R::zero()],
        [o[0].clone(), o[1].clone(), o[2].clone(), R::one()],
    ];
    let form = |a: &[R; 4], b: &[R; 4]| {
        let mut s = R::zero();
        for i in 0..4 {
            for j in 0..4 {
                s = s + a[i].clone() * q.m[i][j].clone() * b[j].clone();
            }
        }
        s
    };
    let g: Vec<Vec<R>> = (0..3)
        .map(|i| (0..3).map(|j| form(&cols[i], &cols[j])).collect())
        .collect();
    let two = R::from_i64(2);
    let coefficients = [
        g[0][0].clone(),
        two.clone() * g[0][1].clone(),
        g[1][1].clone(),
        two.clone() * g[0][2].clone(),
        two * g[1][2].clone(),
        g[2][2].clone(),
    ];
    let kind = classify_conic(&g);
    Some(Conic {
        origin: o,
        e1,
        e2,
        coefficients,
        kind,
    })
}

fn det3<R: RationalBackend>(g: &[Vec<R>]) -> R {
    let r = |i: usize| [g[i][0].clone(), g[i][1].clone(), g[i][2].clone()];
    vec3::det3(&r(0), &r(1), &r(2))
}

/// Classifies the conic with symmetric matrix `g` (3×3, last row/column the affine part).
pub fn classify_conic<R: RationalBackend>(g: &[Vec<R>]) -> ConicKind {
    let big = det3(g);
    let small = g[0][0].clone() * g[1][1].clone() - g[0][1].clone() * g[0][1].clone();
    if g.iter().all(|r| r.iter().all(|x| x.is_zero())) {
        return ConicKind::WholePlane;
    }
    if !big.is_zero() {
        return match small.exact_sign() {
            Sign::Positive => {
                // real iff the trace of the quadratic part and det have opposite signs
                let tr = g[0][0].clone() + g[1][1].clone();
                if tr.exact_sign().times(big.exact_sign()) == Sign::Negative {
                    ConicKind::Ellipse
                } else {
                    ConicKind::Empty
                }
            }
            Sign::Zero => ConicKind::Parabola,
            Sign::Negative => ConicKind::Hyperbola,
        };
    }
    match small.exact_sign() {
        Sign::Negative => ConicKind::CrossingLines,
        Sign::Positive => ConicKind::Point,
        Sign::Zero => {
            // the quadratic part is (a u + b v)² times a constant, or zero: the conic is a
            // quadratic in one linear form w: α w² + β w + γ (or linear when α = 0)
            let (a, c) = (g[0][0].clone(), g[1][1].clone());
            if a.is_zero() && c.is_zero() {
                // degenerate linear equation D u + E v + F = 0 with Δ = 0 => D = E = 0
                return if g[0][2].is_zero() && g[1][2].is_zero() {
                    ConicKind::Empty
                } else {
                    ConicKind::OneLine
                };
            }
            // rank of g: 1 => double line; 2 => two parallel lines or empty
            let minors = [
                g[0][0].clone() * g[2][2].clone() - g[0][2].clone() * g[0][2].clone(),
                g[1][1].clone() * g[2][2].clone() - g[1][2].clone() * g[1][2].clone(),
            ];
            let lead = if !a.is_zero() { 0 } else { 1 };
            let m = &minors[lead];
            match m.exact_sign() {
                Sign::Zero => ConicKind::OneLine,
                s => {
                    // α w² + γ' = 0 after completing the square: real iff -γ'/α >= 0, i.e. the
                    // principal minor (α γ - β²/4) is negative
                    if s == Sign::Negative {
                        ConicKind::ParallelLines
                    } else {
                        ConicKind::Empty
                    }
                }
            }
        }
    }
}

/// A point of `q` for tests: whether an affine point lies on the quadric.
pub fn on_quadric<R: RationalBackend>(q: &Quadric<R>, p: &Point3<R>) -> bool {
    q.eval(p.coords()).is_zero()
}
