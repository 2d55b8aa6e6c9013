//! Lines through four lines (or points): Teller–Hohmeyer in Plücker space, made exact.
//!
//! Each input line `L` imposes one linear condition `⟨X, L⟩ = 0` on the Plücker vector `X`
//! of a transversal, each input point three (`X` passes through it). The solutions are the
//! real points of `N ∩ K`, where `N` is the exact null space of the conditions and `K` the
//! Klein quadric; the restriction of `K` to `N` is a symmetric form whose exact signature
//! decides everything:
//!
//! | `dim N` | form                  | transversals (projective)                          |
//! |---------|-----------------------|----------------------------------------------------|
//! | 1       | `g ≠ 0` / `g = 0`     | none / one                                         |
//! | 2       | indefinite / definite / rank 1 / zero | two (surds) / none / one / a pencil |
//! | 3       | indefinite rank 3     | a regulus                                          |
//! | 3       | definite rank 3       | none                                               |
//! | 3       | rank 2 indefinite     | two pencils sharing a line                         |
//! | 3       | rank 2 definite       | one                                                |
//! | 3       | rank 1 / zero         | a pencil / a star or a plane field                 |
//! | 4       | (two distinct lines)  | lines meeting two skew lines, or star + plane      |
//! | 5       | (one distinct line)   | all lines meeting it                               |
//!
//! Then the affine restriction: a transversal must be an affine line (not at infinity) and
//! must not meet any input line only at infinity (parallel without being equal). Families
//! whose members all fail collapse to isolated lines or to nothing.

use super::linalg::{diagonalize, null_space};
use super::line::{HPoint, Line, Plane};
use super::point::{vec3, Point3};
use super::through_point::parallel_through;
use crate::num::filter::{self, Construction, Pred};
use crate::num::{ExactRing, RationalBackend, Ring, Sign, Surd};

/// An input of the stabbing problem: a line, or a point (a segment of length zero).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Flat<R> {
    /// A line.
    Line(Line<R>),
    /// A point: transversals must pass through it.
    Point(Point3<R>),
}

/// A transversal with coordinates in `Q(√D)`.
pub type SurdLine<R> = Line<Surd<R>>;

/// A one- or more-parameter family of transversals.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Family<R> {
    /// The lines meeting three pairwise skew lines (`directrices`): one ruling of a hyperboloid
    /// of one sheet or of a hyperbolic paraboloid; the inputs lie on the other ruling.
    /// `excluded` lists the affine members parallel to an input (they meet it only at
    /// infinity); the ruling's line at infinity (paraboloid) is not an affine line at all.
    Regulus {
        /// Three pairwise skew input lines defining the family.
        directrices: [Line<R>; 3],
        /// Members that are not affine transversals.
        excluded: Vec<Line<R>>,
    },
    /// All lines through `apex` lying in `plane`, except `excluded` (members parallel to an
    /// input line of the plane that does not pass through the apex).
    Pencil {
        /// The common point.
        apex: Point3<R>,
        /// The common plane.
        plane: Plane<R>,
        /// Members that are not affine transversals.
        excluded: Vec<Line<R>>,
    },
    /// All lines through `apex` (every input passes through it).
    Star {
        /// The common point.
        apex: Point3<R>,
    },
    /// All lines lying in `plane` (every input lies in it), except those whose direction is in
    /// `excluded_directions` — they meet an input only at infinity — though the lines in
    /// `kept` (inputs alone in their direction class) are members.
    Plane {
        /// The common plane.
        plane: Plane<R>,
        /// Directions of input lines: members with these directions are excluded...
        excluded_directions: Vec<[R; 3]>,
        /// ...except these lines.
        kept: Vec<Line<R>>,
    },
    /// All lines meeting two skew lines `a` and `b` (a linear congruence), except those
    /// parallel to `a` or to `b`.
    Congruence {
        /// First line.
        a: Line<R>,
        /// Second line.
        b: Line<R>,
    },
    /// All lines meeting one line (all inputs are that line), except those parallel to it
    /// (the line itself is a member).
    Complex {
        /// The line.
        axis: Line<R>,
    },
}

impl<R> Family<R> {
    /// A stable name: `regulus`, `pencil`, `star`, `plane`, `congruence`, `complex`.
    pub fn name(&self) -> &'static str {
        match self {
            Family::Regulus { .. } => "regulus",
            Family::Pencil { .. } => "pencil",
            Family::Star { .. } => "star",
            Family::Plane { .. } => "plane",
            Family::Congruence { .. } => "congruence",
            Family::Complex { .. } => "complex",
        }
    }
    /// Number of parameters of the family (1 for regulus and pencil, 2 for star, plane and
    /// congruence, 3 for the complex).
    pub fn dimension(&self) -> usize {
        match self {
            Family::Regulus { .. } | Family::Pencil { .. } => 1,
            Family::Star { .. } | Family::Plane { .. } | Family::Congruence { .. } => 2,
            Family::Complex { .. } => 3,
        }
    }
}

/// One connected piece of an infinite solution set.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Component<R> {
    /// An isolated transversal.
    Line(SurdLine<R>),
    /// A whole family.
    Family(Family<R>),
}

/// All transversals of the inputs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Transversals<R> {
    /// Finitely many lines (for four lines in general position: 0, 1 or 2).
    Finite(Vec<SurdLine<R>>),
    /// Infinitely many: the pieces (families; possibly also isolated lines).
    Infinite(Vec<Component<R>>),
}

impl<R: RationalBackend> Transversals<R> {
    /// `"finite"` or `"infinite"`.
    pub fn kind(&self) -> &'static str {
        match self {
            Transversals::Finite(_) => "finite",
            Transversals::Infinite(_) => "infinite",
        }
    }
    /// The family names of the components joined by `+` (`"line"` for isolated lines), e.g.
    /// `"pencil+pencil"`; empty for finite outcomes.
    pub fn family_name(&self) -> String {
        match self {
            Transversals::Finite(_) => String::new(),
            Transversals::Infinite(c) => c
                .iter()
                .map(|c| match c {
                    Component::Line(_) => "line",
                    Component::Family(f) => f.name(),
                })
                .collect::<Vec<_>>()
                .join("+"),
        }
    }
}

/// Why a stabbing problem could not be solved.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StabError {
    /// No input given.
    Empty,
    /// An internal consistency check failed (a bug: please report the input).
    Internal(&'static str),
}

impl std::fmt::Display for StabError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StabError::Empty => write!(f, "no input lines"),
            StabError::Internal(m) => write!(f, "internal inconsistency: {m}"),
        }
    }
}
impl std::error::Error for StabError {}

fn rows_of<R: RationalBackend>(f: &Flat<R>) -> Vec<Vec<R>> {
    match f {
        Flat::Line(l) => vec![vec![
            l.m[0].clone(),
            l.m[1].clone(),
            l.m[2].clone(),
            l.d[0].clone(),
            l.d[1].clone(),
            l.d[2].clone(),
        ]],
        Flat::Point(p) => {
            let [x, y, z] = p.coords().clone();
            let (o, i) = (R::zero(), R::one());
            vec![
                vec![
                    o.clone(),
                    z.clone(),
                    -y.clone(),
                    i.clone(),
                    o.clone(),
                    o.clone(),
                ],
                vec![-z, o.clone(), x.clone(), o.clone(), i.clone(), o.clone()],
                vec![y, -x, o.clone(), o.clone(), o.clone(), i],
            ]
        }
    }
}

fn vec_to_line<R: RationalBackend>(v: &[R]) -> Line<R> {
    Line {
        d: [v[0].clone(), v[1].clone(), v[2].clone()],
        m: [v[3].clone(), v[4].clone(), v[5].clone()],
    }
}

fn lin<R: RationalBackend>(a: &R, x: &[R], b: &R, y: &[R]) -> Vec<R> {
    x.iter()
        .zip(y)
        .map(|(u, v)| a.clone() * u.clone() + b.clone() * v.clone())
        .collect()
}

fn distinct_lines<R: RationalBackend>(inputs: &[Flat<R>]) -> Vec<Line<R>> {
    let mut out: Vec<Line<R>> = Vec::new();
    for f in inputs {
        if let Flat::Line(l) = f {
            if !out.iter().any(|x| x.same_line(l)) {
                out.push(l.clone());
            }
        }
    }
    out
}

/// Whether a candidate transversal is an affine transversal of the inputs.
fn affine_ok<R: RationalBackend>(x: &SurdLine<R>, inputs: &[Flat<R>]) -> bool {
    if x.is_at_infinity() {
        return false;
    }
    inputs.iter().all(|f| match f {
        Flat::Line(l) => {
            let l = l.to_surd();
            !x.is_parallel(&l) || x.same_line(&l)
        }
        Flat::Point(_) => true,
    })
}

/// All lines meeting every input (lines meet them, points lie on them), exactly.
///
/// # Example
/// ```
/// use penumbra::kernel::{stab_flats, Flat, Line, Point3, Transversals};
/// use penumbra::num::Q;
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let l = |a, b| Flat::Line(Line::through(&a, &b).unwrap());
/// // four lines of a hyperbolic paraboloid z = xy ruling  x = c, z = c y : a regulus
/// let ins: Vec<_> = (0..4).map(|c| l(p(c, 0, 0), p(c, 1, c))).collect();
/// assert_eq!(stab_flats(&ins).unwrap().family_name(), "regulus");
/// ```
pub fn stab_flats<R: RationalBackend>(inputs: &[Flat<R>]) -> Result<Transversals<R>, StabError> {
    if inputs.is_empty() {
        return Err(StabError::Empty);
    }
    filter::built(Construction::Stabber);
    let rows: Vec<Vec<R>> = inputs.iter().flat_map(rows_of).collect();
    let n = null_space(&rows, 6);
    let k = n.len();
    filter::record(Pred::Stab, false);
    let comps: Vec<Component<R>> = match k {
        0 => vec![],
        1 => {
            let x = vec_to_line(&n[0]);
            if x.klein().is_zero() {
                vec![Component::Line(x.to_surd())]
            } else {
                vec![]
            }
        }
        2 => dim2(&n, inputs)?,
        3 => dim3(&n, inputs)?,
        4 => dim4(inputs)?,
        5 => {
            let d = distinct_lines(inputs);
            let axis = d
                .first()
                .ok_or(StabError::Internal("dim 5 without a line"))?
                .clone();
            vec![Component::Family(Family::Complex { axis })]
        }
        _ => return Err(StabError::Internal("no conditions")),
    };
    // affine restriction of isolated lines; families were restricted when built
    let mut out: Vec<Component<R>> = Vec::new();
    for c in comps {
        match c {
            Component::Line(l) => {
                if affine_ok(&l, inputs)
                    && !out
                        .iter()
                        .any(|o| matches!(o, Component::Line(x) if x.same_line(&l)))
                {
                    out.push(Component::Line(l));
                }
            }
            f => out.push(f),
        }
    }
    if out.iter().all(|c| matches!(c, Component::Line(_))) {
        Ok(Transversals::Finite(
            out.into_iter()
                .filter_map(|c| match c {
                    Component::Line(l) => Some(l),
                    _ => None,
                })
                .collect(),
        ))
    } else {
        Ok(Transversals::Infinite(out))
    }
}

fn gram<R: RationalBackend>(n: &[Vec<R>]) -> Vec<Vec<R>> {
    let ls: Vec<Line<R>> = n.iter().map(|v| vec_to_line(v)).collect();
    ls.iter()
        .map(|a| ls.iter().map(|b| a.side_value(b)).collect())
        .collect()
}

fn dim2<R: RationalBackend>(
    n: &[Vec<R>],
    inputs: &[Flat<R>],
) -> Result<Vec<Component<R>>, StabError> {
    let g = gram(n);
    // ⟨X, X⟩ for X = s n0 + t n1 is g00 s² + 2 g01 s t + g11 t² (g = side values, which are
    // already twice d·m): solve g00 s² + 2 g01 s t + g11 t² = 0.
    let (g00, g01, g11) = (g[0][0].clone(), g[0][1].clone(), g[1][1].clone());
    if g00.is_zero() && g01.is_zero() && g11.is_zero() {
        return Ok(pencil_from(
            &vec_to_line(&n[0]),
            &vec_to_line(&n[1]),
            inputs,
        ));
    }
    let disc = g01.clone() * g01.clone() - g00.clone() * g11.clone();
    let surd_comb = |a: Surd<R>, b: Surd<R>| -> SurdLine<R> {
        let x: Vec<Surd<R>> = n[0]
            .iter()
            .zip(&n[1])
            .map(|(u, v)| {
                a.clone() * Surd::rational(u.clone()) + b.clone() * Surd::rational(v.clone())
            })
            .collect();
        Line {
            d: [x[0].clone(), x[1].clone(), x[2].clone()],
            m: [x[3].clone(), x[4].clone(), x[5].clone()],
        }
    };
    let r = |v: R| Surd::rational(v);
    Ok(match disc.exact_sign() {
        Sign::Negative => vec![],
        Sign::Zero => {
            // double root
            let l = if !g00.is_zero() {
                surd_comb(r(-g01), r(g00))
            } else {
                surd_comb(r(R::one()), r(R::zero()))
            };
            vec![Component::Line(l)]
        }
        Sign::Positive => {
            if !g00.is_zero() {
                // s/t = (-g01 ± √disc) / g00  ->  X = (-g01 ± √disc) n0 + g00 n1
                let plus = Surd::new(-g01.clone(), R::one(), disc.clone());
                let minus = Surd::new(-g01, -R::one(), disc);
                vec![
                    Component::Line(surd_comb(plus, r(g00.clone()))),
                    Component::Line(surd_comb(minus, r(g00))),
                ]
            } else {
                // t (2 g01 s + g11 t) = 0
                vec![
                    Component::Line(surd_comb(r(R::one()), r(R::zero()))),
                    Component::Line(surd_comb(r(g11), r(-(g01.clone() + g01)))),
                ]
            }
        }
    })
}

fn dim3<R: RationalBackend>(
    n: &[Vec<R>],
    inputs: &[Flat<R>],
) -> Result<Vec<Component<R>>, StabError> {
    let g = gram(n);
    let dg = diagonalize(&g);
    let (pos, neg, _zero) = dg.signature();
    // basis vectors of the null space, expressed in Plücker coordinates
    let b: Vec<Vec<R>> = dg
        .basis
        .iter()
        .map(|c| {
            (0..6)
                .map(|j| (0..3).fold(R::zero(), |acc, i| acc + c[i].clone() * n[i][j].clone()))
                .collect()
        })
        .collect();
    let line = |i: usize| vec_to_line(&b[i]);
    Ok(match (pos, neg) {
        (0, 0) => plane_or_star(&line(0), &line(1), &line(2), inputs),
        (1, 0) | (0, 1) => {
            // rank 1: zero set = the 2-dim radical (basis 1, 2): a pencil
            pencil_from(&line(1), &line(2), inputs)
        }
        (2, 0) | (0, 2) => vec![Component::Line(line(2).to_surd())],
        (1, 1) => {
            // a e1² + c e2² with a, c of opposite signs: e1 = ±√(-c/a) e2
            let (a, c) = (dg.diag[0].clone(), dg.diag[1].clone());
            let ratio = -c / a;
            let r = ratio
                .sqrt_exact()
                .ok_or(StabError::Internal("irrational pair of pencils"))?;
            let x0 = line(2);
            let y1 = vec_to_line(&lin(&r, &b[0], &R::one(), &b[1]));
            let y2 = vec_to_line(&lin(&-r, &b[0], &R::one(), &b[1]));
            let mut v = pencil_from(&x0, &y1, inputs);
            v.extend(pencil_from(&x0, &y2, inputs));
            v
        }
        (3, 0) | (0, 3) => vec![],
        _ => regulus(inputs)?,
    })
}

fn dim4<R: RationalBackend>(inputs: &[Flat<R>]) -> Result<Vec<Component<R>>, StabError> {
    let d = distinct_lines(inputs);
    if d.len() < 2 {
        return Err(StabError::Internal("dim 4 with fewer than two lines"));
    }
    let (a, b) = (&d[0], &d[1]);
    if a.side_exact(b) != Sign::Zero {
        return Ok(vec![Component::Family(Family::Congruence {
            a: a.clone(),
            b: b.clone(),
        })]);
    }
    let apex = a
        .meet_line(b)
        .ok_or(StabError::Internal("coplanar lines without a common point"))?;
    let plane = a
        .join_line(b)
        .ok_or(StabError::Internal("coplanar lines without a plane"))?;
    let mut v = Vec::new();
    if let Some(p) = apex.to_affine() {
        v.push(Component::Family(Family::Star { apex: p }));
    }
    v.extend(plane_field(plane, inputs));
    Ok(v)
}

/// The members of the projective pencil spanned by two intersecting lines `x`, `y`, restricted
/// to affine transversals.
fn pencil_from<R: RationalBackend>(
    x: &Line<R>,
    y: &Line<R>,
    inputs: &[Flat<R>],
) -> Vec<Component<R>> {
    let (Some(apex), Some(plane)) = (x.meet_line(y), x.join_line(y)) else {
        return vec![];
    };
    let lines = distinct_lines(inputs);
    match apex.to_affine() {
        Some(p) => {
            let mut excluded: Vec<Line<R>> = Vec::new();
            for l in &lines {
                if !l.contains(&p) && plane.contains_line(l) {
                    let e = parallel_through(&p, l);
                    if !excluded.iter().any(|x| x.same_line(&e)) {
                        excluded.push(e);
                    }
                }
            }
            vec![Component::Family(Family::Pencil {
                apex: p,
                plane,
                excluded,
            })]
        }
        None => {
            // apex at infinity: members are the lines of `plane` with direction u (and the
            // plane's line at infinity). Inputs parallel to u meet them only at infinity.
            if plane.is_at_infinity() {
                return vec![];
            }
            let u = apex.x.clone();
            let par: Vec<&Line<R>> = lines
                .iter()
                .filter(|l| vec3::cross(&l.d, &u).iter().all(|c| c.is_zero()))
                .collect();
            match par.as_slice() {
                [] => {
                    // never produced by four inputs (they would all lie in `plane`, a plane
                    // field); kept for completeness as its members: a line of each offset
                    vec![]
                }
                [only] if plane.contains_line(only) => vec![Component::Line(only.to_surd())],
                _ => vec![],
            }
        }
    }
}

fn plane_or_star<R: RationalBackend>(
    x: &Line<R>,
    y: &Line<R>,
    z: &Line<R>,
    inputs: &[Flat<R>],
) -> Vec<Component<R>> {
    // a projective plane inside the Klein quadric: a star (three members concurrent) or a
    // plane field (three members coplanar)
    let Some(p) = x.meet_line(y) else {
        return vec![];
    };
    if z.contains_h(&p) {
        return match p.to_affine() {
            Some(apex) => vec![Component::Family(Family::Star { apex })],
            None => vec![], // all lines parallel to a direction: every input met only at infinity
        };
    }
    match x.join_line(y) {
        Some(plane) => plane_field(plane, inputs),
        None => vec![],
    }
}

fn plane_field<R: RationalBackend>(plane: Plane<R>, inputs: &[Flat<R>]) -> Vec<Component<R>> {
    if plane.is_at_infinity() {
        return vec![];
    }
    let lines = distinct_lines(inputs);
    let mut excluded_directions: Vec<[R; 3]> = Vec::new();
    let mut kept: Vec<Line<R>> = Vec::new();
    let mut seen = vec![false; lines.len()];
    for i in 0..lines.len() {
        if seen[i] {
            continue;
        }
        let class: Vec<usize> = (i..lines.len())
            .filter(|&j| lines[i].is_parallel(&lines[j]) || i == j)
            .collect();
        for &j in &class {
            seen[j] = true;
        }
        excluded_directions.push(lines[i].d.clone());
        if class.len() == 1 {
            kept.push(lines[i].clone());
        }
    }
    vec![Component::Family(Family::Plane {
        plane,
        excluded_directions,
        kept,
    })]
}

fn regulus<R: RationalBackend>(inputs: &[Flat<R>]) -> Result<Vec<Component<R>>, StabError> {
    let d = distinct_lines(inputs);
    if d.len() < 3 {
        return Err(StabError::Internal("regulus with fewer than three lines"));
    }
    let (a, b, c) = (d[0].clone(), d[1].clone(), d[2].clone());
    if a.side_exact(&b) == Sign::Zero
        || a.side_exact(&c) == Sign::Zero
        || b.side_exact(&c) == Sign::Zero
    {
        return Err(StabError::Internal("regulus directrices not skew"));
    }
    let mut excluded: Vec<Line<R>> = Vec::new();
    for l in &d {
        // the member through the input's point at infinity
        let pinf = HPoint {
            x: l.d.clone(),
            w: R::zero(),
        };
        // two directrices other than `l` (the point at infinity lies on `l` itself, so the
        // plane through `l` and it would be null)
        let (u, v) = if l.same_line(&a) {
            (&b, &c)
        } else if l.same_line(&b) {
            (&a, &c)
        } else {
            (&a, &b)
        };
        let m = u.join_point(&pinf).meet(&v.join_point(&pinf));
        if !m.is_at_infinity() && !excluded.iter().any(|x| x.same_line(&m)) {
            excluded.push(m);
        }
    }
    Ok(vec![Component::Family(Family::Regulus {
        directrices: [a, b, c],
        excluded,
    })])
}

/// A point and a direction with coordinates in `Q(√D)`.
pub type PointDirection<R> = ([Surd<R>; 3], [Surd<R>; 3]);

/// Canonical affine form of a transversal: `(point, direction)` with the direction's first
/// nonzero component equal to 1 and the point the line's point closest to the origin.
/// `None` for a line at infinity.
pub fn canonical<R: RationalBackend>(l: &SurdLine<R>) -> Option<PointDirection<R>> {
    let k = l.d.iter().position(|c| !c.is_zero())?;
    let inv = l.d[k].inv()?;
    // the nearest point does not depend on the scale of (d, m)
    Some((l.nearest_origin()?, vec3::scale(&inv, &l.d)))
}

/// Whether `l` meets the input `f` (a line: coplanar with it; a point: through it).
pub fn meets_flat<R: RationalBackend>(l: &SurdLine<R>, f: &Flat<R>) -> bool {
    match f {
        Flat::Line(x) => l.side_value(&x.to_surd()).is_zero(),
        Flat::Point(p) => l.contains_h(&HPoint {
            x: p.coords().clone().map(Surd::rational),
            w: Surd::<R>::one(),
        }),
    }
}
