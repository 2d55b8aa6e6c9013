//! Lines through four segments: the transversals of the supporting lines, cut to the
//! segments' extents.
//!
//! Finite candidates are tested against each segment exactly. A family is cut by walking its
//! one-dimensional parameter space (the directions of a pencil or of a plane's lines, the
//! points of a regulus directrix): membership can only change at *critical* parameters — the
//! members through segment endpoints — so the exact membership of every critical parameter
//! and of one rational sample strictly between consecutive ones decides the connected
//! components.

use super::line::{plane_frame, HPoint, Line, Plane};
use super::point::{vec3, Point3};
use super::stab::{stab_flats, Component, Family, Flat, StabError, SurdLine, Transversals};
use crate::num::{ExactRing, RationalBackend, Ring, Sign, Surd};

/// A segment `[p, q]`; `p == q` is a point.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Segment<R> {
    /// First endpoint.
    pub p: Point3<R>,
    /// Second endpoint.
    pub q: Point3<R>,
}

impl<R: RationalBackend> Segment<R> {
    /// The segment's supporting line or point.
    pub fn flat(&self) -> Flat<R> {
        match Line::through(&self.p, &self.q) {
            Some(l) => Flat::Line(l),
            None => Flat::Point(self.p.clone()),
        }
    }
}

/// One connected set of transversals of segments.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SegmentComponent<R> {
    /// An isolated transversal.
    Line(SurdLine<R>),
    /// A connected set of positive dimension inside one family of the supporting lines.
    Set {
        /// Name of the family it lies in (see [`Family::name`]; `star+plane` for the union).
        family: &'static str,
        /// Its dimension (number of free parameters).
        dimension: usize,
        /// One member.
        sample: Line<R>,
    },
}

/// All transversals of segments.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SegmentTransversals<R> {
    /// Finitely many lines.
    Finite(Vec<SurdLine<R>>),
    /// Infinitely many: connected components (sets, and isolated lines if any).
    Infinite(Vec<SegmentComponent<R>>),
}

/// Whether the (exact) line meets the segment.
pub fn meets_segment<R: RationalBackend>(x: &SurdLine<R>, s: &Segment<R>) -> bool {
    let p = s.p.coords().clone().map(Surd::rational);
    if s.p == s.q {
        return x.contains_h(&HPoint {
            x: p,
            w: Surd::one(),
        });
    }
    let l = Line::through(&s.p, &s.q)
        .expect("distinct endpoints")
        .to_surd();
    if x.same_line(&l) {
        return true;
    }
    if !x.side_value(&l).is_zero() || x.is_at_infinity() || x.is_parallel(&l) {
        return false;
    }
    // (p + t d) × dx = mx  =>  c + t e = 0 with c = p × dx - mx, e = d × dx
    let c = vec3::sub(&vec3::cross(&p, &x.d), &x.m);
    let e = vec3::cross(&l.d, &x.d);
    let Some(k) = (0..3).find(|&k| !e[k].is_zero()) else {
        return false;
    };
    // t = -c_k / e_k in [0, 1]  <=>  -c_k e_k in [0, e_k²]
    let num = -(c[k].clone() * e[k].clone());
    let den = e[k].clone() * e[k].clone();
    num.exact_sign() != Sign::Negative && (den - num).exact_sign() != Sign::Negative
}

fn meets_all<R: RationalBackend>(x: &SurdLine<R>, segs: &[Segment<R>]) -> bool {
    segs.iter().all(|s| meets_segment(x, s))
}

/// All lines meeting every segment.
///
/// # Example
/// ```
/// use penumbra::kernel::{stab_segments, Point3, Segment, SegmentTransversals};
/// use penumbra::num::Q;
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let s = |a, b| Segment { p: a, q: b };
/// // a triangle in z = 0 pierced by a vertical segment: the three lines through the piercing
/// // point and a vertex (CGAL's 4_segs_triangle)
/// let segs = [s(p(1,1,0), p(9,3,0)), s(p(9,3,0), p(4,9,0)), s(p(4,9,0), p(1,1,0)), s(p(4,4,-5), p(4,4,7))];
/// match stab_segments(&segs).unwrap() {
///     SegmentTransversals::Finite(v) => assert_eq!(v.len(), 3),
///     other => panic!("{other:?}"),
/// }
/// ```
pub fn stab_segments<R: RationalBackend>(
    segs: &[Segment<R>],
) -> Result<SegmentTransversals<R>, StabError> {
    let flats: Vec<Flat<R>> = segs.iter().map(|s| s.flat()).collect();
    let t = stab_flats(&flats)?;
    let comps: Vec<Component<R>> = match t {
        Transversals::Finite(v) => v.into_iter().map(Component::Line).collect(),
        Transversals::Infinite(c) => c,
    };
    let mut out: Vec<SegmentComponent<R>> = Vec::new();
    // star + plane are processed together (they share a pencil)
    let star = comps.iter().find_map(|c| match c {
        Component::Family(Family::Star { apex }) => Some(apex.clone()),
        _ => None,
    });
    let plane = comps.iter().find_map(|c| match c {
        Component::Family(Family::Plane { plane, .. }) => Some(plane.clone()),
        _ => None,
    });
    for c in &comps {
        match c {
            Component::Line(l) => {
                if meets_all(l, segs) {
                    out.push(SegmentComponent::Line(l.clone()));
                }
            }
            Component::Family(Family::Star { apex }) => {
                if plane.is_none() {
                    out.extend(cut_star(apex, segs));
                }
            }
            Component::Family(Family::Plane { plane: pl, .. }) => {
                let whole_star = star.as_ref().is_some_and(|apex| {
                    cut_star(apex, segs)
                        .iter()
                        .any(|c| matches!(c, SegmentComponent::Set { .. }))
                });
                if whole_star {
                    // every segment contains the apex: the star and the plane's lines form
                    // one connected set
                    let (apex, (_, e1, _)) = (star.as_ref().expect("star"), frame(pl));
                    out.push(SegmentComponent::Set {
                        family: "star+plane",
                        dimension: 2,
                        sample: Line {
                            m: vec3::cross(apex.coords(), &e1),
                            d: e1,
                        },
                    });
                } else {
                    out.extend(cut_plane(pl, segs));
                }
            }
            Component::Family(Family::Pencil { apex, plane, .. }) => {
                out.extend(cut_pencil(apex, plane, segs))
            }
            Component::Family(Family::Regulus { directrices, .. }) => {
                out.extend(cut_regulus(directrices, segs))
            }
            Component::Family(Family::Congruence { a, b }) => {
                out.extend(cut_congruence(a, b, segs))
            }
            Component::Family(Family::Complex { axis }) => out.extend(cut_complex(axis, segs)),
        }
    }
    // isolated lines that lie in a set are not isolated
    let mut dedup: Vec<SegmentComponent<R>> = Vec::new();
    for c in out {
        if let SegmentComponent::Line(l) = &c {
            if dedup
                .iter()
                .any(|d| matches!(d, SegmentComponent::Line(x) if x.same_line(l)))
            {
                continue;
            }
        }
        dedup.push(c);
    }
    if dedup.iter().all(|c| matches!(c, SegmentComponent::Line(_))) {
        Ok(SegmentTransversals::Finite(
            dedup
                .into_iter()
                .filter_map(|c| match c {
                    SegmentComponent::Line(l) => Some(l),
                    _ => None,
                })
                .collect(),
        ))
    } else {
        Ok(SegmentTransversals::Infinite(dedup))
    }
}

/// The frame of a finite plane (every plane reaching this module contains a finite point).
fn frame<R: RationalBackend>(pl: &Plane<R>) -> ([R; 3], [R; 3], [R; 3]) {
    plane_frame(pl).expect("a finite plane")
}

fn cut_star<R: RationalBackend>(apex: &Point3<R>, segs: &[Segment<R>]) -> Vec<SegmentComponent<R>> {
    // every supporting line passes through the apex; a segment not containing the apex is met
    // only by its own supporting line
    let mut required: Option<Line<R>> = None;
    for s in segs {
        if point_in_segment(apex, s) {
            continue;
        }
        let Some(l) = Line::through(&s.p, &s.q) else {
            return vec![];
        };
        match &required {
            None => required = Some(l),
            Some(r) if r.same_line(&l) => {}
            Some(_) => return vec![],
        }
    }
    match required {
        None => {
            let d = [R::one(), R::zero(), R::zero()];
            let sample = Line {
                m: vec3::cross(apex.coords(), &d),
                d,
            };
            vec![SegmentComponent::Set {
                family: "star",
                dimension: 2,
                sample,
            }]
        }
        Some(l) => {
            let l = l.to_surd();
            if meets_all(&l, segs) {
                vec![SegmentComponent::Line(l)]
            } else {
                vec![]
            }
        }
    }
}

fn point_in_segment<R: RationalBackend>(x: &Point3<R>, s: &Segment<R>) -> bool {
    if s.p == s.q {
        return x == &s.p;
    }
    let d = s.q.sub(&s.p);
    let v = x.sub(&s.p);
    if vec3::cross(&d, &v).iter().any(|c| !c.is_zero()) {
        return false;
    }
    let t = vec3::dot(&v, &d);
    let dd = vec3::dot(&d, &d);
    t.exact_sign() != Sign::Negative && (dd - t).exact_sign() != Sign::Negative
}

/// A walk over a projective parameter line: critical values (sorted, deduplicated), whether
/// `∞` is a parameter, and a membership test. Returns the components as (is_point, sample
/// parameter) pairs, where `None` stands for `∞`.
fn walk<R: RationalBackend>(
    mut crit: Vec<R>,
    member: &dyn Fn(Option<&R>) -> bool,
) -> Vec<(bool, Option<R>)> {
    crit.sort();
    crit.dedup();
    // circular sequence of cells: c0, (c0,c1), c1, ..., c_{n-1}, (c_{n-1}, +inf), inf, (-inf, c0)
    let mut cells: Vec<(bool, Option<R>)> = Vec::new(); // (is_point, param)
    let two = R::from_i64(2);
    for i in 0..crit.len() {
        cells.push((true, Some(crit[i].clone())));
        if i + 1 < crit.len() {
            cells.push((
                false,
                Some((crit[i].clone() + crit[i + 1].clone()) / two.clone()),
            ));
        }
    }
    match (crit.first(), crit.last()) {
        (Some(f), Some(l)) => {
            cells.push((false, Some(l.clone() + R::one())));
            cells.push((true, None));
            cells.push((false, Some(f.clone() - R::one())));
        }
        _ => {
            cells.push((false, Some(R::zero())));
            cells.push((true, None));
        }
    }
    let inside: Vec<bool> = cells.iter().map(|(_, t)| member(t.as_ref())).collect();
    let n = cells.len();
    if inside.iter().all(|&b| b) {
        return vec![(false, cells.iter().find(|c| !c.0).and_then(|c| c.1.clone()))];
    }
    // rotate so that we start right after a non-member cell
    let start = (0..n).find(|&i| !inside[i]).expect("some non-member") + 1;
    let mut comps = Vec::new();
    let mut cur: Option<(bool, Option<R>)> = None;
    for k in 0..n {
        let i = (start + k) % n;
        if inside[i] {
            let (pt, t) = &cells[i];
            cur = Some(match cur.take() {
                None => (*pt, t.clone()),
                Some((cpt, ct)) => {
                    if cpt && !*pt {
                        (false, t.clone())
                    } else {
                        (false, ct)
                    }
                }
            });
        } else if let Some(c) = cur.take() {
            comps.push(c);
        }
    }
    if let Some(c) = cur.take() {
        comps.push(c);
    }
    comps
}

fn cut_pencil<R: RationalBackend>(
    apex: &Point3<R>,
    plane: &Plane<R>,
    segs: &[Segment<R>],
) -> Vec<SegmentComponent<R>> {
    // directions u(t) = e1 + t e2 in the plane, u(∞) = e2
    let (_, e1, e2) = frame(plane);
    let dir = |t: Option<&R>| match t {
        Some(t) => [0, 1, 2].map(|i| e1[i].clone() + t.clone() * e2[i].clone()),
        None => e2.clone(),
    };
    let member_line = |t: Option<&R>| {
        let d = dir(t);
        Line {
            m: vec3::cross(apex.coords(), &d),
            d,
        }
    };
    // parameter of a direction v of the plane: v = a e1 + b e2, t = b / a
    let n = &plane.n;
    let den = vec3::dot(&vec3::cross(&e1, &e2), n);
    let param = |v: &[R; 3]| -> Option<R> {
        let a = vec3::dot(&vec3::cross(v, &e2), n) / den.clone();
        let b = vec3::dot(&vec3::cross(&e1, v), n) / den.clone();
        if a.is_zero() {
            None
        } else {
            Some(b / a)
        }
    };
    let mut crit = Vec::new();
    for s in segs {
        for e in [&s.p, &s.q] {
            if e != apex && plane.contains_h(&HPoint::affine(e)) {
                crit.extend(param(&e.sub(apex)));
            }
        }
        if s.p != s.q {
            crit.extend(param(&s.q.sub(&s.p)));
        }
    }
    let member = |t: Option<&R>| meets_all(&member_line(t).to_surd(), segs);
    walk(crit, &member)
        .into_iter()
        .map(|(pt, t)| {
            let l = member_line(t.as_ref());
            if pt {
                SegmentComponent::Line(l.to_surd())
            } else {
                SegmentComponent::Set {
                    family: "pencil",
                    dimension: 1,
                    sample: l,
                }
            }
        })
        .collect()
}

fn cut_regulus<R: RationalBackend>(
    dirs: &[Line<R>; 3],
    segs: &[Segment<R>],
) -> Vec<SegmentComponent<R>> {
    let [l1, l2, l3] = dirs;
    // a point of l1: p1 + s d1 with p1 the closest point to the origin
    let p1 = l1.nearest_origin().expect("an affine directrix");
    let member_through = |x: &HPoint<R>, skip: &Line<R>| -> Line<R> {
        let (u, v) = if skip.same_line(l2) {
            (l1, l3)
        } else if skip.same_line(l3) {
            (l1, l2)
        } else {
            (l2, l3)
        };
        u.join_point(x).meet(&v.join_point(x))
    };
    let member = |s: Option<&R>| -> Line<R> {
        let x = match s {
            Some(s) => HPoint {
                x: [0, 1, 2].map(|i| p1[i].clone() + s.clone() * l1.d[i].clone()),
                w: R::one(),
            },
            None => HPoint {
                x: l1.d.clone(),
                w: R::zero(),
            },
        };
        member_through(&x, l1)
    };
    // parameter on l1 of the member's meeting point
    let param = |m: &Line<R>| -> Option<R> {
        let x = l1.meet_line(m)?;
        let w = x.w.inv()?;
        let v = vec3::sub(&x.x.clone().map(|c| c * w.clone()), &p1);
        Some(vec3::dot(&v, &l1.d) / vec3::dot(&l1.d, &l1.d))
    };
    let mut crit = Vec::new();
    for s in segs {
        let Some(sup) = Line::through(&s.p, &s.q) else {
            continue;
        };
        for e in [&s.p, &s.q] {
            let m = member_through(&HPoint::affine(e), &sup);
            crit.extend(param(&m));
        }
    }
    let inside = |s: Option<&R>| {
        let m = member(s);
        !m.is_at_infinity() && meets_all(&m.to_surd(), segs)
    };
    walk(crit, &inside)
        .into_iter()
        .map(|(pt, t)| {
            let l = member(t.as_ref());
            if pt {
                SegmentComponent::Line(l.to_surd())
            } else {
                SegmentComponent::Set {
                    family: "regulus",
                    dimension: 1,
                    sample: l,
                }
            }
        })
        .collect()
}

/// The common part of the segments lying on `axis`, as a parameter interval `[lo, hi]` of
/// `p + t d` (`p` the point closest to the origin), or `None` when empty.
fn common_interval<R: RationalBackend>(axis: &Line<R>, segs: &[Segment<R>]) -> Option<(R, R)> {
    let dd = vec3::dot(&axis.d, &axis.d);
    let p0 = axis.nearest_origin().expect("an affine supporting line");
    let t = |x: &Point3<R>| vec3::dot(&vec3::sub(x.coords(), &p0), &axis.d) / dd.clone();
    let on_axis = segs
        .iter()
        .filter(|s| axis.contains(&s.p) && axis.contains(&s.q));
    let (lo, hi) = common_range(on_axis.map(|s| (t(&s.p), t(&s.q))))?;
    if lo > hi {
        None
    } else {
        Some((lo, hi))
    }
}

/// `[max of the lower ends, min of the upper ends]` of the intervals with ends `(a, b)` in
/// either order (empty when the first exceeds the second); `None` for no intervals.
fn common_range<R: RationalBackend>(ends: impl Iterator<Item = (R, R)>) -> Option<(R, R)> {
    ends.map(|(a, b)| if a <= b { (a, b) } else { (b, a) })
        .reduce(|(l1, h1), (l2, h2)| (l1.max(l2), h1.min(h2)))
}

fn point_at<R: RationalBackend>(axis: &Line<R>, t: &R) -> Point3<R> {
    let p0 = axis.nearest_origin().expect("an affine supporting line");
    Point3::new([0, 1, 2].map(|i| p0[i].clone() + t.clone() * axis.d[i].clone()))
}

fn cut_congruence<R: RationalBackend>(
    a: &Line<R>,
    b: &Line<R>,
    segs: &[Segment<R>],
) -> Vec<SegmentComponent<R>> {
    let (Some(ia), Some(ib)) = (common_interval(a, segs), common_interval(b, segs)) else {
        return vec![];
    };
    let two = R::from_i64(2);
    let pa = point_at(a, &((ia.0.clone() + ia.1.clone()) / two.clone()));
    let pb = point_at(b, &((ib.0.clone() + ib.1.clone()) / two));
    let sample = Line::through(&pa, &pb).expect("skew lines have distinct points");
    let dim = usize::from(ia.0 != ia.1) + usize::from(ib.0 != ib.1);
    if dim == 0 {
        vec![SegmentComponent::Line(sample.to_surd())]
    } else {
        vec![SegmentComponent::Set {
            family: "congruence",
            dimension: dim,
            sample,
        }]
    }
}

fn cut_complex<R: RationalBackend>(
    axis: &Line<R>,
    segs: &[Segment<R>],
) -> Vec<SegmentComponent<R>> {
    match common_interval(axis, segs) {
        // the axis itself always meets every segment on it
        None => vec![SegmentComponent::Line(axis.to_surd())],
        Some((lo, hi)) => {
            let dim = if lo == hi { 2 } else { 3 };
            vec![SegmentComponent::Set {
                family: "complex",
                dimension: dim,
                sample: axis.clone(),
            }]
        }
    }
}

/// Lines of a plane meeting segments of that plane, by directions of their normals.
fn cut_plane<R: RationalBackend>(
    plane: &Plane<R>,
    segs: &[Segment<R>],
) -> Vec<SegmentComponent<R>> {
    // 2D coordinates: drop the axis of a nonzero normal component
    let drop = (0..3)
        .find(|&i| !plane.n[i].is_zero())
        .expect("finite plane");
    let (u, v) = match drop {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    };
    let to2 = |p: &Point3<R>| [p.coord(u).clone(), p.coord(v).clone()];
    let pts: Vec<[[R; 2]; 2]> = segs.iter().map(|s| [to2(&s.p), to2(&s.q)]).collect();
    let dot2 = |a: &[R; 2], b: &[R; 2]| a[0].clone() * b[0].clone() + a[1].clone() * b[1].clone();
    // fiber at normal direction nn: [max lo, min hi] of the offsets nn·x
    let fiber = |nn: &[R; 2]| -> (R, R) {
        common_range(pts.iter().map(|s| (dot2(nn, &s[0]), dot2(nn, &s[1])))).expect("segments")
    };
    // normals as a projective parameter: nn(t) = (1, t), nn(∞) = (0, 1)
    let nn = |t: Option<&R>| match t {
        Some(t) => [R::one(), t.clone()],
        None => [R::zero(), R::one()],
    };
    let mut crit = Vec::new();
    for i in 0..pts.len() {
        for j in 0..pts.len() {
            for a in &pts[i] {
                for b in &pts[j] {
                    // normals perpendicular to a - b: (1, t) with (a-b)_x + t (a-b)_y = 0
                    let w = [a[0].clone() - b[0].clone(), a[1].clone() - b[1].clone()];
                    if !w[1].is_zero() {
                        crit.push(-(w[0].clone()) / w[1].clone());
                    }
                }
            }
        }
    }
    let member = |t: Option<&R>| {
        let (lo, hi) = fiber(&nn(t));
        lo <= hi
    };
    let lift = |t: Option<&R>| -> Line<R> {
        let n2 = nn(t);
        let (lo, hi) = fiber(&n2);
        let c = (lo + hi) / R::from_i64(2);
        // 2D line n2·x = c: a point and a direction, lifted into the plane
        let (x0, y0) = if !n2[0].is_zero() {
            (c / n2[0].clone(), R::zero())
        } else {
            (R::zero(), c / n2[1].clone())
        };
        let dir2 = [-(n2[1].clone()), n2[0].clone()];
        let lift_pt = |x: R, y: R| -> [R; 3] {
            let mut p = [R::zero(), R::zero(), R::zero()];
            p[u] = x;
            p[v] = y;
            // n·p + n0 = 0 solves the dropped coordinate
            let rest = plane.n[u].clone() * p[u].clone()
                + plane.n[v].clone() * p[v].clone()
                + plane.n0.clone();
            p[drop] = -rest / plane.n[drop].clone();
            p
        };
        let p0 = lift_pt(x0.clone(), y0.clone());
        let p1 = lift_pt(x0 + dir2[0].clone(), y0 + dir2[1].clone());
        Line::through(&Point3::new(p0), &Point3::new(p1)).expect("distinct lifted points")
    };
    let degenerate = |t: Option<&R>| {
        let (lo, hi) = fiber(&nn(t));
        lo == hi
    };
    walk(crit, &member)
        .into_iter()
        .map(|(pt, t)| {
            let l = lift(t.as_ref());
            if pt && degenerate(t.as_ref()) {
                SegmentComponent::Line(l.to_surd())
            } else {
                // a single direction with an interval of offsets is a 1-parameter family of
                // parallel lines; a range of directions is 2-dimensional unless every fibre
                // is a single line (then it is a pencil-like curve)
                let dim = if pt || degenerate(t.as_ref()) { 1 } else { 2 };
                SegmentComponent::Set {
                    family: "plane",
                    dimension: dim,
                    sample: l,
                }
            }
        })
        .collect()
}
