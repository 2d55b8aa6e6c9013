//! The EEE events of an area light on one receiver: the places where the shadows, cast from
//! the viewer `x` onto the light's plane `Π`, of three lines meet (paper §4: the interior
//! critical conics, and the light-edge swaths). At most one of the lines is fixed in `Π` (a
//! light edge or a polygon's section; two fixed lines meet at a fixed point, a VE event of
//! [`super::area_mesh`]); the others are occluder edges.
//!
//! For three pairwise skew lines `L₁ = a₁ + s u₁`, `L₂`, `L₃`, the line through `p(s) ∈ L₁`
//! meeting `L₂` and `L₃` has direction `d(s) = n₂(s) × n₃(s)`, `nᵢ(s) = (aᵢ − p(s)) × uᵢ` the
//! normal of the plane through `p(s)` and `Lᵢ`: quadratic in `s`. It meets the receiver's
//! plane `n · x = c` at `x(s) = (p W − d G) / W`, `W = n · d`, `G = n · p − c`, whose cubic
//! terms cancel: a conic arc of the receiver's chart in the rational parameter `s`
//! ([`ParamCurve`]). Its moment `p × d` is quadratic too, so it meets a fourth line at the
//! roots of a quadratic (the side product).
//!
//! Each conic is cut, exactly in `s`, at every point where the event can start or stop being
//! one: the ends of the three segments (`s ∈ [0, 1]`, the meets with `L₂`, `L₃` Möbius in `s`),
//! the receiver's boundary, the line through a fourth line (it is hidden, or its point in
//! `Π` leaves the light: four-line stabbers), the line lying in the plane of a polygon at one
//! of the three lines (that polygon seen edge-on), and the line through a point where one of
//! the lines crosses the receiver's plane or `Π` (the order along the line changes). Every cut
//! is a root of a polynomial of degree at most 2, so the arcs have ends in `Q(√D)`. An arc is
//! a candidate when, at a rational parameter inside it, `x` lies in the receiver, the three
//! meets lie on their segments strictly between `x` and the line's point `y` in `Π`, and `y`
//! lies inside the light (for a light edge: on it). Whether the view really changes across it
//! is decided by [`super::area_mesh`], on the arrangement.
//!
//! Three lines that are not pairwise skew: two meeting at a point `c` that is a vertex of
//! neither (edges crossing) give the plane of `c` and the third line (a VE event at `c`); the
//! others (parallel, coplanar, through a common vertex) are plane events of the mesh already.

use super::area_mesh::{wedge_on_receiver, AreaEvent, AreaLine, Chart};
use crate::arrangement::ParamCurve;
use crate::kernel::{drop_axis, point_in_polygon, vec3, Containment, Point2};
use crate::num::{Algebraic, ExactRing, Poly, Ring, Sign, Q};

/// A line an EEE event can be made of: its segment, and the normals of the planes whose
/// containing the critical line matters (the polygons at it, the light's plane).
pub(super) struct GenLine {
    /// What it is.
    pub(super) id: AreaLine,
    /// Its segment, from `a` to `b`.
    pub(super) a: [Q; 3],
    pub(super) b: [Q; 3],
    /// Normals of the polygons it bounds (or cuts, for a section).
    pub(super) planes: Vec<[Q; 3]>,
}

impl GenLine {
    fn fixed(&self) -> bool {
        matches!(self.id, AreaLine::Segment(_))
    }
}

/// The light's plane `n · y = c` and the light polygon in the chart dropping axis `k`.
pub(super) struct LightChart {
    pub(super) n: [Q; 3],
    pub(super) c: Q,
    pub(super) k: usize,
    pub(super) ring: Vec<Point2<Q>>,
}

/// The EEE candidates on a receiver.
#[derive(Default)]
pub(super) struct EeeCandidates {
    /// Conic (or straight) arcs with rational maps, each with its event.
    pub(super) curves: Vec<(ParamCurve, AreaEvent)>,
    /// Plane events of degenerate triples (two edges crossing), as segments.
    pub(super) segments: Vec<([Point2<Q>; 2], AreaEvent)>,
    /// Triples of pairwise skew lines examined.
    pub(super) triples: usize,
    /// Four-line stabbers found (a fourth line met by a critical line of a triple, inside the
    /// parameter range where the triple's arcs can lie).
    pub(super) stabbers: usize,
    /// Arcs that could not be made curves (an end not in a quadratic field, a map that folds):
    /// nonzero means the EEE events are incomplete.
    pub(super) failures: usize,
}

type V3 = [Poly<Q>; 3];

fn cst(c: &[Q; 3]) -> V3 {
    c.clone().map(Poly::constant)
}

fn vsub(a: &V3, b: &V3) -> V3 {
    [0, 1, 2].map(|i| a[i].sub(&b[i]))
}

fn vcross(a: &V3, b: &V3) -> V3 {
    [0, 1, 2].map(|i| {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        a[j].mul(&b[k]).sub(&a[k].mul(&b[j]))
    })
}

fn vdot(a: &V3, c: &[Q; 3]) -> Poly<Q> {
    (0..3).fold(Poly::zero(), |acc, i| acc.add(&a[i].scale(&c[i])))
}

fn at(v: &V3, s: &Q) -> [Q; 3] {
    [0, 1, 2].map(|i| v[i].eval(s))
}

/// The roots of `p` strictly inside `(0, 1)`.
fn roots01(p: &Poly<Q>, out: &mut Vec<Algebraic<Q>>) {
    if p.degree().unwrap_or(0) == 0 {
        return;
    }
    out.extend(Algebraic::real_roots_between(p, &Q::zero(), &Q::one()));
}

/// The parameter intervals between consecutive cuts (`0` and `1` included), each with a
/// rational parameter strictly inside.
fn pieces(mut cuts: Vec<Algebraic<Q>>) -> Vec<(Algebraic<Q>, Algebraic<Q>, Q)> {
    cuts.push(Algebraic::Rational(Q::zero()));
    cuts.push(Algebraic::Rational(Q::one()));
    cuts.sort();
    cuts.dedup();
    cuts.windows(2)
        .map(|w| {
            let mid = w[0].rational_between(&w[1]);
            (w[0].clone(), w[1].clone(), mid)
        })
        .collect()
}

/// `num / den ∈ [0, 1]` at `s` (`den ≠ 0`).
fn in_unit(num: &Poly<Q>, den: &Poly<Q>, s: &Q) -> Option<Q> {
    let d = den.eval(s);
    if d.is_zero() {
        return None;
    }
    let r = num.eval(s) / d;
    (r >= Q::zero() && r <= Q::one()).then_some(r)
}

/// The EEE candidates of the lines `lines` on the receiver `chart` (module docs).
pub(super) fn eee_candidates(
    chart: &Chart,
    light: &LightChart,
    lines: &[GenLine],
) -> EeeCandidates {
    let mut out = EeeCandidates::default();
    let n = lines.len();
    for i in 0..n {
        for j in i + 1..n {
            for l in j + 1..n {
                let mut t = [&lines[i], &lines[j], &lines[l]];
                if t.iter().filter(|g| g.fixed()).count() > 1 {
                    continue;
                }
                t.sort_by_key(|g| !g.fixed()); // the fixed line first
                let mut ids = [t[0].id.clone(), t[1].id.clone(), t[2].id.clone()];
                ids.sort();
                let event = AreaEvent::Lines { lines: ids };
                if let Some(segs) = degenerate(chart, &t) {
                    out.segments
                        .extend(segs.into_iter().map(|s| (s, event.clone())));
                    continue;
                }
                out.triples += 1;
                conic(chart, light, lines, &t, &event, &mut out);
            }
        }
    }
    out
}

/// `None` for three pairwise skew lines; else the plane events the triple stands for that the
/// mesh does not have otherwise (module docs).
fn degenerate(chart: &Chart, t: &[&GenLine; 3]) -> Option<Vec<[Point2<Q>; 2]>> {
    let mut segs = Vec::new();
    let mut skew = true;
    for (x, y, z) in [(0, 1, 2), (0, 2, 1), (1, 2, 0)] {
        let (p, q) = (t[x], t[y]);
        let (u, w) = (vec3::sub(&p.b, &p.a), vec3::sub(&q.b, &q.a));
        let nrm = vec3::cross(&u, &w);
        let gap = vec3::sub(&q.a, &p.a);
        if nrm.iter().all(|c| c.is_zero()) {
            skew = false; // parallel: lines meeting both lie in their plane
            continue;
        }
        if !vec3::dot(&gap, &nrm).is_zero() {
            continue;
        }
        skew = false;
        if p.fixed() || q.fixed() {
            continue; // a crossing of the light's plane: a fixed point
        }
        // p.a + σ u = q.a + τ w
        let nn = vec3::dot(&nrm, &nrm);
        let sigma = vec3::dot(&vec3::cross(&gap, &w), &nrm) / nn.clone();
        let tau = vec3::dot(&vec3::cross(&gap, &u), &nrm) / nn;
        let (zero, one) = (Q::zero(), Q::one());
        let inner = |v: &Q| *v > zero && *v < one;
        if inner(&sigma) && inner(&tau) {
            let c = super::linear::lerp_q(&p.a, &p.b, &sigma);
            let r = t[z];
            segs.extend(wedge_on_receiver(chart, &c, &r.a, &r.b));
        }
    }
    (!skew).then_some(segs)
}

/// The candidate arcs of the skew triple `t` (the fixed line, if any, first).
fn conic(
    chart: &Chart,
    light: &LightChart,
    lines: &[GenLine],
    t: &[&GenLine; 3],
    event: &AreaEvent,
    out: &mut EeeCandidates,
) {
    let (l1, l2, l3) = (t[0], t[1], t[2]);
    let u = |g: &GenLine| vec3::sub(&g.b, &g.a);
    let (u1, u2, u3) = (u(l1), u(l2), u(l3));
    let p: V3 = [0, 1, 2].map(|i| Poly::new(vec![l1.a[i].clone(), u1[i].clone()]));
    let n2 = vcross(&vsub(&cst(&l2.a), &p), &cst(&u2));
    let n3 = vcross(&vsub(&cst(&l3.a), &p), &cst(&u3));
    let d = vcross(&n2, &n3);
    let m = vcross(&p, &d);
    let w = vdot(&d, &chart.n);
    let g = vdot(&p, &chart.n).sub(&Poly::constant(chart.off.clone()));
    let x: V3 = [0, 1, 2].map(|i| p[i].mul(&w).sub(&d[i].mul(&g)));
    let k = chart.k;
    let h = [x[(k + 1) % 3].clone(), x[(k + 2) % 3].clone(), w.clone()];
    // the meets with L₂ and L₃: μ = n₃·(a₃ − a₂) / n₃·u₂, ν = n₂·(a₂ − a₃) / n₂·u₃
    let (num_mu, den_mu) = (vdot(&n3, &vec3::sub(&l3.a, &l2.a)), vdot(&n3, &u2));
    let (num_nu, den_nu) = (vdot(&n2, &vec3::sub(&l2.a, &l3.a)), vdot(&n2, &u3));

    // coarse cuts: the segments' ends, x at infinity, the receiver's boundary
    let mut cuts = Vec::new();
    for (nu, de) in [(&num_mu, &den_mu), (&num_nu, &den_nu)] {
        roots01(nu, &mut cuts);
        roots01(de, &mut cuts);
        roots01(&de.sub(nu), &mut cuts);
    }
    roots01(&w, &mut cuts);
    let ring = &chart.ring;
    for e in 0..ring.len() {
        let (c, f) = (ring[e].coords(), ring[(e + 1) % ring.len()].coords());
        let side = h[1]
            .sub(&w.scale(&c[1]))
            .scale(&(f[0].clone() - c[0].clone()))
            .sub(
                &h[0]
                    .sub(&w.scale(&c[0]))
                    .scale(&(f[1].clone() - c[1].clone())),
            );
        roots01(&side, &mut cuts);
    }
    let inside = |s: &Q| -> bool {
        let wv = w.eval(s);
        if wv.is_zero()
            || in_unit(&num_mu, &den_mu, s).is_none()
            || in_unit(&num_nu, &den_nu, s).is_none()
        {
            return false;
        }
        let xp = Point2::new([h[0].eval(s) / wv.clone(), h[1].eval(s) / wv]);
        point_in_polygon(&xp, ring) == Containment::Inside
    };
    let coarse: Vec<_> = pieces(cuts)
        .into_iter()
        .filter(|(_, _, mid)| inside(mid))
        .collect();
    if coarse.is_empty() {
        return;
    }

    // fine cuts: fourth lines, planes at the lines, order changes along the line
    let mut fine = Vec::new();
    for q in lines {
        if std::ptr::eq(q, l1) || std::ptr::eq(q, l2) || std::ptr::eq(q, l3) {
            continue;
        }
        let wq = u(q);
        let side = vdot(&d, &vec3::cross(&q.a, &wq)).add(&vdot(&m, &wq));
        let before = fine.len();
        roots01(&side, &mut fine);
        out.stabbers += fine.len() - before;
    }
    for nrm in t.iter().flat_map(|g| g.planes.iter()).chain([&light.n]) {
        roots01(&vdot(&d, nrm), &mut fine);
    }
    // x crossing the light's plane
    roots01(&vdot(&x, &light.n).sub(&w.scale(&light.c)), &mut fine);
    // the line through a point where L₂ or L₃ crosses the receiver's plane or Π
    for (gi, go) in [(l2, l3), (l3, l2)] {
        let ui = u(gi);
        for (nn, cc) in [(&chart.n, &chart.off), (&light.n, &light.c)] {
            let den = vec3::dot(nn, &ui);
            if den.is_zero() {
                continue;
            }
            let tau = (cc.clone() - vec3::dot(nn, &gi.a)) / den;
            let c = super::linear::lerp_q(&gi.a, &gi.b, &tau);
            let normal = vec3::cross(&vec3::sub(&go.a, &c), &u(go));
            roots01(&vdot(&vsub(&p, &cst(&c)), &normal), &mut fine);
        }
    }
    roots01(&g, &mut fine); // L₁ through the receiver's plane
    roots01(
        &vdot(&p, &light.n).sub(&Poly::constant(light.c.clone())),
        &mut fine,
    );

    let on_light_edge = matches!(
        l1.id,
        AreaLine::Segment(super::area_mesh::FixedSegment::LightEdge(_))
    );
    for (lo, hi, _) in coarse {
        let mut cuts: Vec<Algebraic<Q>> = fine
            .iter()
            .filter(|r| **r > lo && **r < hi)
            .cloned()
            .collect();
        cuts.push(lo.clone());
        cuts.push(hi.clone());
        cuts.sort();
        cuts.dedup();
        for wdw in cuts.windows(2) {
            let mid = wdw[0].rational_between(&wdw[1]);
            if !critical_at(
                &mid,
                [&p, &d],
                &w,
                &x,
                [(&num_mu, &den_mu, l2), (&num_nu, &den_nu, l3)],
                l1.fixed(),
                light,
                on_light_edge,
            ) {
                continue;
            }
            let curve = match (wdw[0].to_surd(), wdw[1].to_surd()) {
                (Some(a), Some(b)) => ParamCurve::new(h.clone(), a, b).ok(),
                _ => None,
            };
            match curve {
                Some(c) => out.curves.push((c, event.clone())),
                None => out.failures += 1,
            }
        }
    }
}

/// Whether, at the parameter `s`, the line through `x(s)` meeting the three lines has its
/// three meets on their segments strictly between `x` and its point `y` in the light's
/// plane, with `x` in front of the light and `y` inside the light polygon (on its edge
/// `L₁` when `L₁` is one).
#[allow(clippy::too_many_arguments)]
fn critical_at(
    s: &Q,
    [p, d]: [&V3; 2],
    w: &Poly<Q>,
    x: &V3,
    meets: [(&Poly<Q>, &Poly<Q>, &GenLine); 2],
    first_fixed: bool,
    light: &LightChart,
    on_light_edge: bool,
) -> bool {
    let wv = w.eval(s);
    if wv.is_zero() {
        return false;
    }
    let xs = at(x, s).map(|c| c / wv.clone());
    let ds = at(d, s);
    if (vec3::dot(&light.n, &xs) - light.c.clone()).exact_sign() != Sign::Positive {
        return false;
    }
    let nd = vec3::dot(&light.n, &ds);
    if nd.is_zero() {
        return false;
    }
    // y = x + λ_y d
    let lam_y = (light.c.clone() - vec3::dot(&light.n, &xs)) / nd;
    let lam = |q: &[Q; 3]| vec3::dot(&vec3::sub(q, &xs), &ds) / vec3::dot(&ds, &ds);
    let between = |q: &[Q; 3]| {
        let l = lam(q);
        let (a, b) = if lam_y.exact_sign() == Sign::Positive {
            (Q::zero(), lam_y.clone())
        } else {
            (lam_y.clone(), Q::zero())
        };
        l > a && l < b
    };
    let ps = at(p, s);
    if !first_fixed && !between(&ps) {
        return false;
    }
    for (num, den, g) in meets {
        let Some(mu) = in_unit(num, den, s) else {
            return false;
        };
        if !between(&super::linear::lerp_q(&g.a, &g.b, &mu)) {
            return false;
        }
    }
    if on_light_edge {
        return true;
    }
    let y: [Q; 3] = [0, 1, 2].map(|i| xs[i].clone() + lam_y.clone() * ds[i].clone());
    point_in_polygon(&drop_axis(&y, light.k), &light.ring) == Containment::Inside
}
