//! Shadow edges under a linear light: hand-derived values, exact incidences, agreement with the
//! endpoints' point-light edges, and the backprojection oracle (`common::backproj`: the parts
//! of the light a receiver point sees, from the polygons alone) — it must change across every
//! traced shadow edge.

use crate::common;

use crate::common::backproj::backprojection;
use penumbra::kernel::{point_in_polygon_3d, vec3, Containment, Point3};
use penumbra::num::{ExactRing, RationalBackend, Ring, Surd, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{
    linear_light_shadows, on_conic, LinearShadows, TraceCurve, TraceEnd, TraceGenerator,
};
use penumbra::visibility::VertexKind;

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}
fn q(n: i64, d: i64) -> Q {
    Q::from_ratio(n, d)
}
fn qs(v: [Q; 3]) -> [Surd<Q>; 3] {
    v.map(Surd::rational)
}

fn floor() -> Vec<Point3<Q>> {
    vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)]
}

/// The floor lamina's upper face.
fn upper_floor(scene: &Scene) -> usize {
    (0..2)
        .find(|&i| scene.polygons[i].normal[2].exact_sign() == penumbra::num::Sign::Positive)
        .unwrap()
}

/// Fig. 10 of the paper: a unit box on a floor under a short light — no critical point. The
/// top contour vertices (0,0,1), (1,0,1), (0,1,1) each trace one segment on the floor, from
/// their shadow seen from a = (3,2,5) to their shadow seen from b = (4,2,5): from a point L at
/// height 5, a vertex at height 1 falls on the floor at L + 5/4 (v − L). The bottom contour
/// vertices lie on the floor (contact), and (1,1,1) is not on the contour.
#[test]
fn short_light_hand_derived() {
    let scene = Scene::builder()
        .add_lamina(floor())
        .add_box(p(0, 0, 0), p(1, 1, 1))
        .add_light(Light::Linear([p(3, 2, 5), p(4, 2, 5)]))
        .build()
        .unwrap();
    let s = linear_light_shadows(&scene, 0).unwrap();
    assert_eq!(s.critical.len(), 0, "{:?}", s.critical);
    assert_eq!(s.stats.intervals, 1);
    let fl = upper_floor(&scene);
    let expect = [
        ([0, 0, 1], [q(-3, 4), q(-1, 2)], [q(-1, 1), q(-1, 2)]),
        ([1, 0, 1], [q(1, 2), q(-1, 2)], [q(1, 4), q(-1, 2)]),
        ([0, 1, 1], [q(-3, 4), q(3, 4)], [q(-1, 1), q(3, 4)]),
    ];
    assert_eq!(s.traced.len(), 3, "{:#?}", s.traced);
    for (v, xa, xb) in expect {
        let vid = scene
            .vertices
            .iter()
            .position(|x| *x == p(v[0], v[1], v[2]))
            .unwrap();
        let e = s
            .traced
            .iter()
            .find(|e| e.generator == TraceGenerator::Vertex(vid))
            .unwrap_or_else(|| panic!("no trace of {v:?}"));
        assert_eq!(e.receiver, fl);
        assert_eq!(e.curve, TraceCurve::Segment);
        let end = |k: u8| TraceEnd::LightEnd {
            end: k,
            events: vec![],
        };
        assert_eq!(e.ends, [end(0), end(1)]);
        let z = Q::from_i64_exact(0);
        assert_eq!(
            e.endpoints[0],
            qs([xa[0].clone(), xa[1].clone(), z.clone()])
        );
        assert_eq!(e.endpoints[1], qs([xb[0].clone(), xb[1].clone(), z]));
    }
    assert_eq!(s.stats.conics, 0);
    // the box's shadow from each end is a hexagon: six shadow edges on the floor
    for k in 0..2 {
        assert_eq!(
            s.endpoint_edges[k]
                .iter()
                .filter(|e| e.receiver == fl)
                .count(),
            6
        );
    }
}

/// The two boxes [0,1]²×[0,3] and [-3,-1]×[-2,2]×[0,2] on the floor [-h, h]² under the light
/// `a b`.
fn two_boxes_under(h: i64, a: Point3<Q>, b: Point3<Q>) -> (Scene, [Q; 3], [Q; 3]) {
    let scene = Scene::builder()
        .add_lamina(vec![p(-h, -h, 0), p(h, -h, 0), p(h, h, 0), p(-h, h, 0)])
        .add_box(p(0, 0, 0), p(1, 1, 3))
        .add_box(p(-3, -2, 0), p(-1, 2, 2))
        .add_light(Light::Linear([a.clone(), b.clone()]))
        .build()
        .unwrap();
    (scene, a.coords().clone(), b.coords().clone())
}

/// The two boxes under a light above them, crossing no polygon's plane (but, at t = 1/3, the
/// plane of two parallel edges of different boxes), with EV/EEE events and apparent vertices
/// casting conics; the light's end b is itself critical (ten EV events there).
fn two_boxes() -> (Scene, [Q; 3], [Q; 3]) {
    two_boxes_under(8, p(4, 5, 6), p(7, 6, 6))
}

/// The same boxes under a vertical light above them: six critical points inside the light
/// (EV and EEE), none a face critical point (no polygon plane is crossed), so traces are
/// merged across critical points and end at critical points.
fn vertical() -> (Scene, [Q; 3], [Q; 3]) {
    two_boxes_under(8, p(5, 4, 4), p(5, 4, 9))
}

/// The eee regression scene of `tests/critical_points.rs` (light crossing face planes).
fn regression_scene() -> (Scene, [Q; 3], [Q; 3]) {
    let (a, b) = (p(4, 3, 1), p(-2, 4, 3));
    let mut sb = Scene::builder();
    sb.add_lamina(vec![p(-5, -5, 0), p(9, -5, 0), p(9, 9, 0), p(-5, 9, 0)]);
    sb.add_box(p(3, 1, 0), p(4, 2, 2));
    sb.add_box(p(1, 2, 0), p(2, 3, 2));
    sb.add_light(Light::Linear([a.clone(), b.clone()]));
    (sb.build().unwrap(), a.coords().clone(), b.coords().clone())
}

fn scenes() -> Vec<(&'static str, Scene, [Q; 3], [Q; 3])> {
    let (s1, a1, b1) = two_boxes();
    let (s2, a2, b2) = regression_scene();
    let (s3, a3, b3) = vertical();
    let mut v = vec![
        ("two_boxes", s1, a1, b1),
        ("regression", s2, a2, b2),
        ("vertical", s3, a3, b3),
    ];
    // and the linear-light demo scenes (the paper's Figs. 10-18)
    for d in penumbra::io::demo::DEMOS {
        let scene = Scene::from_json_str(d.json, std::path::Path::new(".")).unwrap();
        if let [Light::Linear([a, b])] = scene.lights.as_slice() {
            let (a, b) = (a.coords().clone(), b.coords().clone());
            v.push((d.name, scene, a, b));
        }
    }
    assert_eq!(v.len(), 6);
    v
}

fn eval_light(a: &[Q; 3], b: &[Q; 3], t: &Surd<Q>) -> [Surd<Q>; 3] {
    let (a, b) = (qs(a.clone()), qs(b.clone()));
    [0, 1, 2].map(|k| a[k].clone() + t.clone() * (b[k].clone() - a[k].clone()))
}

/// Exact incidences: every endpoint and interior point lies on the receiver's plane; a vertex's
/// trace is on the ray from the light point through the vertex; a conic trace's points satisfy
/// the reported conic; an apparent vertex's trace point is on a line meeting both its edges.
#[test]
fn traces_lie_on_their_curves() {
    for (name, scene, a, b) in scenes() {
        let s = linear_light_shadows(&scene, 0).unwrap();
        assert!(!s.traced.is_empty(), "{name}: no traces");
        for e in &s.traced {
            let poly = &scene.polygons[e.receiver];
            let pts: Vec<([Surd<Q>; 3], Surd<Q>)> = vec![
                (e.endpoints[0].clone(), e.interval[0].clone()),
                (e.endpoints[1].clone(), e.interval[1].clone()),
                (qs(e.through.clone()), Surd::rational(e.through_t.clone())),
            ];
            for (x, t) in &pts {
                let n = qs(poly.normal.clone());
                assert!(
                    (vec3::dot(&n, x) - Surd::rational(poly.offset.clone())).is_zero(),
                    "{name}: off the receiver's plane"
                );
                let l = eval_light(&a, &b, t);
                match &e.generator {
                    TraceGenerator::Vertex(v) => {
                        let vv = qs(scene.vertices[*v].coords().clone());
                        let c = vec3::cross(&vec3::sub(&vv, &l), &vec3::sub(x, &l));
                        assert!(c.iter().all(|c| c.is_zero()), "{name}: not on the ray");
                    }
                    TraceGenerator::Edges(es) => {
                        for &ed in es {
                            let sed = &scene.edges[ed];
                            let p0 = qs(scene.vertices[sed.a].coords().clone());
                            let p1 = qs(scene.vertices[sed.b].coords().clone());
                            // l, x and the edge's line coplanar: the line l x meets it
                            let d = vec3::dot(
                                &vec3::cross(&vec3::sub(x, &l), &vec3::sub(&p1, &p0)),
                                &vec3::sub(&p0, &l),
                            );
                            assert!(d.is_zero(), "{name}: trace line misses edge {ed}");
                        }
                    }
                }
                if let TraceCurve::Conic(c) = &e.curve {
                    assert_eq!(on_conic(c, x), Some(true), "{name}: off its conic");
                }
            }
            assert!(
                penumbra::num::cmp_surds(&e.interval[0], &e.interval[1]).is_lt(),
                "{name}: empty interval"
            );
        }
    }
}

/// A vertex trace that ends at an end of the light ends on that end's point-light shadow
/// edges: at an endpoint delimited by the same vertex when no critical point falls on the end
/// (the two sets of shadow edges meet exactly), on some shadow edge of the receiver otherwise
/// (the `two_boxes` light ends exactly at ten EV events).
#[test]
fn traces_meet_the_endpoint_shadows() {
    let mut degenerate_ends = 0;
    for (name, scene, _, _) in scenes() {
        let s = linear_light_shadows(&scene, 0).unwrap();
        let mut checked = 0;
        for e in &s.traced {
            let TraceGenerator::Vertex(v) = e.generator else {
                continue;
            };
            for k in 0..2 {
                let TraceEnd::LightEnd { end, events } = &e.ends[k] else {
                    continue;
                };
                assert_eq!(*end as usize, k);
                let x = &e.endpoints[k];
                let edges = s.endpoint_edges[k]
                    .iter()
                    .filter(|se| se.receiver == e.receiver);
                if events.is_empty() {
                    let hit = edges.clone().any(|se| {
                        (0..2).any(|j| {
                            se.delimiters[j].vertex == VertexKind::Real(v)
                                && qs(se.endpoints[j].coords().clone()) == *x
                        })
                    });
                    assert!(
                        hit,
                        "{name}: trace of vertex {v} at end {k} meets no endpoint edge"
                    );
                } else {
                    degenerate_ends += 1;
                    let on = edges.clone().any(|se| {
                        let (p0, p1) = (
                            qs(se.endpoints[0].coords().clone()),
                            qs(se.endpoints[1].coords().clone()),
                        );
                        let c = vec3::cross(&vec3::sub(&p1, &p0), &vec3::sub(x, &p0));
                        let along = vec3::dot(&vec3::sub(&p1, &p0), &vec3::sub(x, &p0));
                        let len = vec3::dot(&vec3::sub(&p1, &p0), &vec3::sub(&p1, &p0));
                        c.iter().all(|c| c.is_zero())
                            && along.exact_sign() != penumbra::num::Sign::Negative
                            && (along - len).exact_sign() != penumbra::num::Sign::Positive
                    });
                    // or the end lies on the receiver's boundary (linear-face: at b the box's
                    // vertex 6 is aligned with the lamina's edge it falls on, and b casts
                    // nothing inside the lamina)
                    let xq = x
                        .clone()
                        .map(|c| c.as_rational().cloned().expect("rational end"));
                    let pts: Vec<_> = scene.polygon_points(e.receiver).collect();
                    let rim = point_in_polygon_3d(&xq, &pts, &scene.polygons[e.receiver].normal)
                        == Containment::Boundary;
                    assert!(
                        on || rim,
                        "{name}: trace of vertex {v} at end {k} is on no endpoint edge"
                    );
                }
                checked += 1;
            }
        }
        assert!(checked > 0, "{name}: nothing checked");
    }
    assert!(degenerate_ends > 0, "no degenerate end exercised");
}

/// Points on either side of every traced edge (just off its interior point, inside the
/// receiver) see qualitatively different parts of the light.
#[test]
fn backprojection_changes_across_every_trace() {
    let mut conics = 0;
    for (name, scene, a, b) in scenes() {
        let s: LinearShadows = linear_light_shadows(&scene, 0).unwrap();
        conics += s.stats.conics;
        for e in &s.traced {
            let poly = &scene.polygons[e.receiver];
            let n = poly.normal.clone();
            // a direction in the receiver's plane transverse to the trace at `through`
            let w: [Q; 3] = match &e.curve {
                TraceCurve::Segment => {
                    let d = match &e.generator {
                        TraceGenerator::Vertex(v) => vec3::sub(scene.vertices[*v].coords(), &a),
                        TraceGenerator::Edges(_) => {
                            // the segment's direction: from the through point to an endpoint
                            // is along the trace; use the light point at through_t instead
                            let l = [0, 1, 2].map(|k| {
                                a[k].clone() + e.through_t.clone() * (b[k].clone() - a[k].clone())
                            });
                            vec3::sub(&e.through, &l)
                        }
                    };
                    // normal of the plane through the light line and the trace point
                    let m = vec3::cross(&vec3::sub(&b, &a), &d);
                    let k = vec3::dot(&m, &n) / vec3::dot(&n, &n);
                    [0, 1, 2].map(|i| m[i].clone() - k.clone() * n[i].clone())
                }
                TraceCurve::Conic(c) => {
                    // the gradient of the conic at through, in frame coordinates
                    let d = vec3::sub(&e.through, &c.origin);
                    let nn = vec3::cross(&c.e1, &c.e2);
                    let den = vec3::dot(&nn, &nn);
                    let u = vec3::dot(&vec3::cross(&d, &c.e2), &nn) / den.clone();
                    let v = vec3::dot(&vec3::cross(&c.e1, &d), &nn) / den;
                    let k = &c.coefficients;
                    let two = Q::from_i64_exact(2);
                    let gu = two.clone() * k[0].clone() * u.clone()
                        + k[1].clone() * v.clone()
                        + k[3].clone();
                    let gv = k[1].clone() * u + two * k[2].clone() * v + k[4].clone();
                    [0, 1, 2].map(|i| gu.clone() * c.e1[i].clone() + gv.clone() * c.e2[i].clone())
                }
            };
            let norm = max_abs(&w);
            assert!(
                norm.exact_sign() == penumbra::num::Sign::Positive,
                "{name}: zero transverse direction"
            );
            let delta = q(1, 1000) / norm;
            let side = |sg: i64| {
                let f = delta.clone() * Q::from_i64_exact(sg);
                [0, 1, 2].map(|i| e.through[i].clone() + f.clone() * w[i].clone())
            };
            let (x1, x2) = (side(1), side(-1));
            let bp1 = backprojection(&scene, &x1, &a, &b);
            let bp2 = backprojection(&scene, &x2, &a, &b);
            assert_ne!(
                bp1, bp2,
                "{name}: trace {:?} on {} separates nothing ({bp1:?})",
                e.generator, e.receiver
            );
        }
    }
    assert!(conics > 0, "no conic trace in the test scenes");
}

/// Polynomials in `t` (coefficients from degree 0 up).
#[derive(Clone, Debug)]
struct Poly(Vec<Q>);
impl Poly {
    fn c(v: Q) -> Poly {
        Poly(vec![v])
    }
    fn lin(c0: Q, c1: Q) -> Poly {
        Poly(vec![c0, c1])
    }
    fn add(&self, o: &Poly) -> Poly {
        let n = self.0.len().max(o.0.len());
        let z = Q::from_i64_exact(0);
        Poly(
            (0..n)
                .map(|i| self.0.get(i).unwrap_or(&z).clone() + o.0.get(i).unwrap_or(&z).clone())
                .collect(),
        )
    }
    fn neg(&self) -> Poly {
        Poly(self.0.iter().map(|c| -c.clone()).collect())
    }
    fn sub(&self, o: &Poly) -> Poly {
        self.add(&o.neg())
    }
    fn mul(&self, o: &Poly) -> Poly {
        let mut r = vec![Q::from_i64_exact(0); self.0.len() + o.0.len() - 1];
        for (i, x) in self.0.iter().enumerate() {
            for (j, y) in o.0.iter().enumerate() {
                r[i + j] = r[i + j].clone() + x.clone() * y.clone();
            }
        }
        Poly(r)
    }
    fn eval(&self, t: &Surd<Q>) -> Surd<Q> {
        let mut acc = Surd::rational(Q::from_i64_exact(0));
        for c in self.0.iter().rev() {
            acc = acc * t.clone() + Surd::rational(c.clone());
        }
        acc
    }
    /// Real roots (degree <= 2); `None` if identically zero.
    fn roots(&self) -> Option<Vec<Surd<Q>>> {
        let mut c = self.0.clone();
        while c.last().is_some_and(|x| x.is_zero()) {
            c.pop();
        }
        let z = Q::from_i64_exact(0);
        match c.len() {
            0 => None,
            1 => Some(vec![]),
            2 => Some(vec![Surd::rational(-c[0].clone() / c[1].clone())]),
            3 => {
                let (a2, b1, c0) = (c[2].clone(), c[1].clone(), c[0].clone());
                let disc = b1.clone() * b1.clone() - Q::from_i64_exact(4) * a2.clone() * c0;
                if disc < z {
                    return Some(vec![]);
                }
                let den = Q::from_i64_exact(2) * a2;
                let a = -b1 / den.clone();
                let b = Q::from_i64_exact(1) / den;
                Some(vec![
                    Surd::new(a.clone(), b.clone(), disc.clone()),
                    Surd::new(a, -b, disc),
                ])
            }
            _ => panic!("degree > 2"),
        }
    }
}

type V3 = [Poly; 3];
fn pdot(a: &V3, b: &V3) -> Poly {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]))
}
fn pcross(a: &V3, b: &V3) -> V3 {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}
fn pconst(v: &[Q; 3]) -> V3 {
    v.clone().map(Poly::c)
}

/// Whether the traced edge `e` crosses the segment `p1 p2` of its receiver's plane, computed
/// from the definition alone: the traced point `X(t)`, in homogeneous coordinates, is
/// `(π·K) L − (π·L) K`, with `π` the receiver's plane, `L = (L(t), 1)`, and `K` the vertex, or
/// for edges `e2, e3` the point where the line through `L(t)` meeting `e2` meets `e3`
/// (`λ p3 − μ d3` with weight `λ`, `λ = ((p2 − L) × d2)·d3`, `μ = ((p2 − L) × d2)·(p3 − L)`);
/// degree ≤ 2 in `t`, so its meeting with the segment's line is a quadratic.
fn trace_crosses(
    scene: &Scene,
    e: &penumbra::shadow::TracedEdge,
    a: &[Q; 3],
    b: &[Q; 3],
    p1: &[Q; 3],
    p2: &[Q; 3],
) -> bool {
    let poly = &scene.polygons[e.receiver];
    let u = vec3::sub(b, a);
    let l: V3 = [0, 1, 2].map(|k| Poly::lin(a[k].clone(), u[k].clone()));
    let one = Poly::c(Q::from_i64_exact(1));
    let (kx, kw): (V3, Poly) = match &e.generator {
        TraceGenerator::Vertex(v) => (pconst(scene.vertices[*v].coords()), one.clone()),
        TraceGenerator::Edges([e2, e3]) => {
            let pts = |ed: usize| {
                let s = &scene.edges[ed];
                let (x, y) = (scene.vertices[s.a].coords(), scene.vertices[s.b].coords());
                (x.clone(), vec3::sub(y, x))
            };
            let ((p2e, d2), (p3e, d3)) = (pts(*e2), pts(*e3));
            let am: V3 = [0, 1, 2].map(|k| Poly::c(p2e[k].clone()).sub(&l[k]));
            let bm: V3 = [0, 1, 2].map(|k| Poly::c(p3e[k].clone()).sub(&l[k]));
            let n2 = pcross(&am, &pconst(&d2));
            let lam = pdot(&n2, &pconst(&d3));
            let mu = pdot(&n2, &bm);
            let kx = [0, 1, 2].map(|k| {
                lam.mul(&Poly::c(p3e[k].clone()))
                    .sub(&mu.mul(&Poly::c(d3[k].clone())))
            });
            (kx, lam)
        }
    };
    let n = pconst(&poly.normal);
    let off = Poly::c(poly.offset.clone());
    // π·P for P = (x, w): n·x − off·w
    let pi_k = pdot(&n, &kx).sub(&off.mul(&kw));
    let pi_l = pdot(&n, &l).sub(&off);
    let xx: V3 = [0, 1, 2].map(|k| pi_k.mul(&l[k]).sub(&pi_l.mul(&kx[k])));
    let xw = pi_k.sub(&pi_l.mul(&kw));
    // X on the line p1 p2 (within the plane): ((p2 − p1) × (X − w p1)) · n = 0
    let d = pconst(&vec3::sub(p2, p1));
    let rel: V3 = [0, 1, 2].map(|k| xx[k].sub(&xw.mul(&Poly::c(p1[k].clone()))));
    let g = pdot(&pcross(&d, &rel), &n);
    let Some(roots) = g.roots() else {
        return true; // the segment runs along the trace
    };
    let lift = |v: &[Q; 3]| v.clone().map(Surd::rational);
    for t in roots {
        if penumbra::num::cmp_surds(&t, &e.interval[0]).is_lt()
            || penumbra::num::cmp_surds(&t, &e.interval[1]).is_gt()
        {
            continue;
        }
        let w = xw.eval(&t);
        let Some(wi) = w.inv() else { continue };
        let x: [Surd<Q>; 3] = [0, 1, 2].map(|k| xx[k].eval(&t) * wi.clone());
        let dd = vec3::sub(&lift(p2), &lift(p1));
        let along = vec3::dot(&vec3::sub(&x, &lift(p1)), &dd);
        let len = vec3::dot(&dd, &dd);
        if along.exact_sign() != penumbra::num::Sign::Negative
            && (along - len).exact_sign() != penumbra::num::Sign::Positive
        {
            return true;
        }
    }
    false
}

/// Whether the point-light shadow edge `se` (a rational segment on the same plane) crosses or
/// touches the segment `p1 p2`.
fn segment_crosses(
    se: &penumbra::shadow::ShadowEdge,
    n: &[Q; 3],
    p1: &[Q; 3],
    p2: &[Q; 3],
) -> bool {
    crosses(
        se.endpoints[0].coords(),
        se.endpoints[1].coords(),
        n,
        p1,
        p2,
    )
}

/// Whether the contact edge `c` (a segment with ends in `Q(√D)` on the same plane) crosses or
/// touches the segment `p1 p2`.
fn contact_crosses(
    c: &penumbra::shadow::ContactEdge,
    n: &[Q; 3],
    p1: &[Q; 3],
    p2: &[Q; 3],
) -> bool {
    let lift = |v: &[Q; 3]| v.clone().map(Surd::rational);
    crosses(
        &c.endpoints[0],
        &c.endpoints[1],
        &lift(n),
        &lift(p1),
        &lift(p2),
    )
}

/// Whether the segments `s0 s1` and `p1 p2` of the plane with normal `n` cross or touch.
fn crosses<F: penumbra::num::ExactRing>(
    s0: &[F; 3],
    s1: &[F; 3],
    n: &[F; 3],
    p1: &[F; 3],
    p2: &[F; 3],
) -> bool {
    use penumbra::num::Sign;
    let o = |a: &[F; 3], b: &[F; 3], c: &[F; 3]| {
        vec3::dot(&vec3::cross(&vec3::sub(b, a), &vec3::sub(c, a)), n).exact_sign()
    };
    let (d1, d2) = (o(p1, p2, s0), o(p1, p2, s1));
    let (d3, d4) = (o(s0, s1, p1), o(s0, s1, p2));
    let opposite = |x: Sign, y: Sign| x != y || x == Sign::Zero;
    opposite(d1, d2) && opposite(d3, d4) && !(d1 == Sign::Zero && d2 == Sign::Zero)
}

/// Planes holding two scene edges (coplanar, on distinct lines) that the light crosses
/// strictly inside: the planar critical points (face planes, planes of parallel edges...),
/// whose shadow edges are not computed yet. Pairs of edges of one convex solid not on one
/// face (a box's diagonal planes) are left out: from any point of such a plane one of the two
/// edges is hidden behind the solid, so nothing is cast there (the test scenes are boxes).
fn planar_crossings(scene: &Scene, a: &[Q; 3], b: &[Q; 3]) -> Vec<(Q, usize, usize)> {
    let z = Q::from_i64_exact(0);
    let one = Q::from_i64_exact(1);
    let mut out = Vec::new();
    let pt = |v: usize| scene.vertices[v].coords().clone();
    let solid = |e: usize| scene.polygons[scene.edges[e].polygons[0]].solid;
    let share_face = |i: usize, j: usize| {
        scene.edges[i]
            .polygons
            .iter()
            .any(|p| scene.edges[j].polygons.contains(p))
    };
    for i in 0..scene.edges.len() {
        for j in i + 1..scene.edges.len() {
            if solid(i) == solid(j) && !share_face(i, j) {
                continue;
            }
            let (p0, p1) = (pt(scene.edges[i].a), pt(scene.edges[i].b));
            let (r0, r1) = (pt(scene.edges[j].a), pt(scene.edges[j].b));
            let d = vec3::sub(&p1, &p0);
            // the plane through edge i and a point of edge j not on edge i's line
            let n = [&r0, &r1]
                .iter()
                .map(|r| vec3::cross(&d, &vec3::sub(r, &p0)))
                .find(|n| n.iter().any(|c| !c.is_zero()));
            let Some(n) = n else { continue }; // same line
            let on = |x: &[Q; 3]| vec3::dot(&n, &vec3::sub(x, &p0)).is_zero();
            if !on(&r0) || !on(&r1) {
                continue; // not coplanar
            }
            let (va, vb) = (
                vec3::dot(&n, &vec3::sub(a, &p0)),
                vec3::dot(&n, &vec3::sub(b, &p0)),
            );
            if va == vb {
                continue;
            }
            let t = va.clone() / (va - vb);
            if t > z && t < one {
                out.push((t, i, j));
            }
        }
    }
    out
}

/// Completeness: two nearby points of the floor that see qualitatively different parts of
/// the light must be separated by some shadow edge — an endpoint's point-light edge or a
/// traced edge (segment or conic), crossings computed exactly from the traces' definitions.
/// Only for lights with no planar critical point (see [`planar_crossings`]): their shadow
/// edges are not computed yet. Returns the number of separated pairs checked.
#[allow(clippy::too_many_arguments)]
fn check_completeness(
    name: &str,
    scene: &Scene,
    a: &[Q; 3],
    b: &[Q; 3],
    (cx, cy, h): (Q, Q, Q),
    len: Q,
    bound: i64,
    rng: &mut common::raycast::Rng,
) -> usize {
    let s = linear_light_shadows(scene, 0).unwrap();
    let fl = upper_floor(scene);
    let n = scene.polygons[fl].normal.clone();
    let mut differing = 0;
    // uniform pairs in the window (800 with GMP, 400 with the pure-Rust backend, whose CI run
    // spent 50–80 s on each scene checked here), then pairs around every trace's interior point
    let uniform = if cfg!(feature = "rug") { 800 } else { 400 };
    let mut centres: Vec<(Q, Q, Q, Q)> = (0..uniform)
        .map(|_| (cx.clone(), cy.clone(), h.clone(), len.clone()))
        .collect();
    // ... and around every endpoint of the endpoints' point-light edges, where traces begin
    // and end (independent of the traces computed)
    let near = len.clone() / Q::from_i64_exact(4);
    for e in s.traced.iter().filter(|e| e.receiver == fl) {
        for _ in 0..6 {
            centres.push((
                e.through[0].clone(),
                e.through[1].clone(),
                near.clone(),
                len.clone(),
            ));
        }
    }
    for se in s
        .endpoint_edges
        .iter()
        .flatten()
        .filter(|se| se.receiver == fl)
    {
        for x in &se.endpoints {
            for _ in 0..4 {
                centres.push((
                    x.coords()[0].clone(),
                    x.coords()[1].clone(),
                    near.clone(),
                    len.clone(),
                ));
            }
            // and a few tiny pairs close to the endpoint (thin slivers start there)
            for _ in 0..8 {
                let tiny = near.clone() / Q::from_i64_exact(20);
                centres.push((
                    x.coords()[0].clone(),
                    x.coords()[1].clone(),
                    tiny.clone(),
                    tiny,
                ));
            }
        }
    }
    for (cx, cy, h, len) in centres {
        let c = |rng: &mut common::raycast::Rng| {
            (rng.unit() * Q::from_i64_exact(2) - Q::from_i64_exact(1)) * h.clone()
        };
        let (x, y) = (cx.clone() + c(rng), cy.clone() + c(rng));
        let (dx, dy) = (
            (rng.unit() - q(1, 2)) * len.clone(),
            (rng.unit() - q(1, 2)) * len.clone(),
        );
        let z = Q::from_i64_exact(0);
        let p1 = [x.clone(), y.clone(), z.clone()];
        let p2 = [x + dx, y + dy, z];
        let lim = Q::from_i64_exact(bound);
        let inside = |v: &[Q; 3]| (0..2).all(|k| v[k] < lim && v[k] > -lim.clone());
        if !inside(&p1) || !inside(&p2) {
            continue; // off the receiver
        }
        let bp1 = backprojection(scene, &p1, a, b);
        let bp2 = backprojection(scene, &p2, a, b);
        if bp1 == bp2 {
            continue;
        }
        differing += 1;
        let crossed = s
            .endpoint_edges
            .iter()
            .flatten()
            .chain(s.planar.iter().map(|pe| &pe.edge))
            .chain(s.touch.iter().map(|te| &te.edge))
            .filter(|se| se.receiver == fl)
            .any(|se| segment_crosses(se, &n, &p1, &p2))
            || s.traced
                .iter()
                .filter(|e| e.receiver == fl)
                .any(|e| trace_crosses(scene, e, a, b, &p1, &p2))
            || s.contact
                .iter()
                .filter(|c| c.receiver == fl)
                .any(|c| contact_crosses(c, &n, &p1, &p2));
        assert!(
            crossed,
            "{name}: {p1:?} sees {bp1:?}, {p2:?} sees {bp2:?}, but no shadow edge separates them"
        );
    }
    differing
}

#[test]
fn backprojection_changes_only_across_shadow_edges() {
    let short = Scene::builder()
        .add_lamina(floor())
        .add_box(p(0, 0, 0), p(1, 1, 1))
        .add_light(Light::Linear([p(3, 2, 5), p(4, 2, 5)]))
        .build()
        .unwrap();
    // the two boxes under a short light placed (by a seeded search) where it crosses no
    // planar critical point, with one critical point and a conic trace
    let ga = [
        q(6798316, 1000003),
        q(4119141, 1000003),
        q(4880060, 1000003),
    ];
    let gb = [
        q(14516099, 2000006),
        q(8212517, 2000006),
        q(19185395, 4000012),
    ];
    let (generic, _, _) = two_boxes_under(8, Point3::new(ga.clone()), Point3::new(gb.clone()));
    let gs = linear_light_shadows(&generic, 0).unwrap();
    assert!(
        gs.stats.conics > 0 && gs.stats.intervals > 1,
        "{:?}",
        gs.stats
    );
    // and on a wide floor (from the same search), six vertex traces and a conic
    let (wa, wb) = (
        [q(39, 8), q(35, 8), q(225, 32)],
        [q(9, 2), q(135, 32), q(105, 16)],
    );
    let (wide, _, _) = two_boxes_under(30, Point3::new(wa.clone()), Point3::new(wb.clone()));
    let ws = linear_light_shadows(&wide, 0).unwrap();
    assert!(
        ws.stats.conics > 0 && ws.stats.traced >= 6,
        "{:?}",
        ws.stats
    );
    let mut rng = common::raycast::Rng(0x11ea_5eed);
    let (sa, sb) = (p(3, 2, 5).coords().clone(), p(4, 2, 5).coords().clone());
    for (name, scene, a, b, window, len, bound) in [
        (
            "short",
            &short,
            &sa,
            &sb,
            (q(0, 1), q(1, 5), q(3, 2)),
            q(1, 2),
            8,
        ),
        (
            "generic",
            &generic,
            &ga,
            &gb,
            (q(-3, 1), q(-2, 1), q(5, 1)),
            q(1, 1),
            8,
        ),
        (
            "wide",
            &wide,
            &wa,
            &wb,
            (q(-3, 1), q(-2, 1), q(7, 1)),
            q(1, 1),
            30,
        ),
    ] {
        assert_eq!(
            planar_crossings(scene, a, b),
            vec![],
            "{name}: planar critical points"
        );
        let n = check_completeness(name, scene, a, b, window, len, bound, &mut rng);
        assert!(n > 20, "{name}: only {n} separated pairs");
    }
}

/// Under the vertical light the light crosses, at t = 1/5, the plane y − 2z = −6 holding the
/// parallel top edges 13 (box 1) and 25 (box 2). Floor points on either side of that plane's
/// trace see the light's visible part start at the plane of edge 13 or of edge 25 — a
/// discontinuity no map vertex traces (parallel edges never cross in a view), cast at the
/// instant t = 1/5 like a face critical point's: a planar shadow edge with partner 25 (or 13).
#[test]
fn parallel_edge_plane_casts_a_planar_edge() {
    let (scene, a, b) = vertical();
    assert!(planar_crossings(&scene, &a, &b)
        .iter()
        .any(|c| (c.1, c.2) == (13, 25)));
    let s = linear_light_shadows(&scene, 0).unwrap();
    let fl = upper_floor(&scene);
    assert!(s.planar.iter().any(|pe| {
        pe.t == q(1, 5)
            && pe.edge.receiver == fl
            && ((pe.edge.casting == vec![13] && pe.partner == 25)
                || (pe.edge.casting == vec![25] && pe.partner == 13))
    }));
    let mut rng = common::raycast::Rng(0x11ea_5eed);
    let n = check_completeness(
        "vertical",
        &scene,
        &a,
        &b,
        (q(-3, 1), q(-2, 1), q(5, 1)),
        q(1, 1),
        8,
        &mut rng,
    );
    assert!(n > 20);
}

/// The largest absolute coordinate.
fn max_abs(w: &[Q; 3]) -> Q {
    w.iter()
        .map(|c| {
            if c.exact_sign() == penumbra::num::Sign::Negative {
                -c.clone()
            } else {
                c.clone()
            }
        })
        .fold(Q::from_i64_exact(0), |x, y| if y > x { y } else { x })
}

/// The backprojections of the two receiver points just off the midpoint of a planar edge, on
/// either side of it (1/1000 away in the max norm).
fn planar_sides(
    scene: &Scene,
    a: &[Q; 3],
    b: &[Q; 3],
    pe: &penumbra::shadow::PlanarEdge,
) -> (
    common::backproj::Backprojection,
    common::backproj::Backprojection,
) {
    let se = &pe.edge;
    let (x0, x1) = (se.endpoints[0].coords(), se.endpoints[1].coords());
    let mid = [0, 1, 2].map(|k| (x0[k].clone() + x1[k].clone()) * q(1, 2));
    let w = vec3::cross(&scene.polygons[se.receiver].normal, &vec3::sub(x1, x0));
    let d = q(1, 1000) / max_abs(&w);
    let side = |sg: i64| {
        [0, 1, 2].map(|i| mid[i].clone() + d.clone() * Q::from_i64_exact(sg) * w[i].clone())
    };
    (
        backprojection(scene, &side(1), a, b),
        backprojection(scene, &side(-1), a, b),
    )
}

/// Points on either side of every planar shadow edge (off its midpoint, inside the receiver)
/// see qualitatively different parts of the light.
#[test]
fn backprojection_changes_across_every_planar_edge() {
    let mut checked = 0;
    for (name, scene, a, b) in scenes() {
        let s = linear_light_shadows(&scene, 0).unwrap();
        for pe in &s.planar {
            let se = &pe.edge;
            let (bp1, bp2) = planar_sides(&scene, &a, &b, pe);
            assert_ne!(
                bp1, bp2,
                "{name}: planar edge at t = {:?} (casting {:?}, partner {}) separates nothing",
                pe.t, se.casting, pe.partner
            );
            checked += 1;
        }
    }
    assert!(checked > 0);
}

/// Every traced conic agrees with SymPy's independent elimination of the swath of its
/// generators (the light and the apparent vertex's two edges) cut by its receiver's plane, in
/// the reported frame: coefficients proportional, same kind (`tests/oracle/stab_oracle.py`).
#[test]
fn traced_conics_agree_with_sympy() {
    use penumbra::kernel::{swath, Line};
    use penumbra::num::to_ratio_string;
    use serde_json::json;
    let sj = |v: &Q| json!(to_ratio_string(v));
    let pj = |v: &[Q; 3]| json!(v.iter().map(sj).collect::<Vec<_>>());
    let mut all: Vec<(String, Scene)> = scenes()
        .into_iter()
        .map(|(n, s, _, _)| (n.to_string(), s))
        .collect();
    // the seeded search's wide-floor lights (see backprojection_changes_only_across_shadow_edges)
    let lights = [
        (
            [q(413, 64), q(97, 16), q(425, 64)],
            [q(97, 16), q(363, 64), q(791, 128)],
        ),
        (
            [q(329, 64), q(413, 64), q(245, 32)],
            [q(337, 64), q(205, 32), q(1043, 128)],
        ),
        (
            [q(303, 64), q(209, 32), q(295, 64)],
            [q(359, 64), q(235, 32), q(325, 64)],
        ),
        (
            [q(39, 8), q(35, 8), q(225, 32)],
            [q(9, 2), q(135, 32), q(105, 16)],
        ),
        (
            [q(167, 64), q(13, 2), q(495, 64)],
            [q(173, 64), q(29, 4), q(985, 128)],
        ),
        ([q(3, 1), q(4, 1), q(7, 1)], [q(7, 1), q(5, 1), q(4, 1)]),
    ];
    for (i, (a, b)) in lights.iter().enumerate() {
        let (scene, _, _) = two_boxes_under(30, Point3::new(a.clone()), Point3::new(b.clone()));
        all.push((format!("wide{i}"), scene));
    }
    let mut cases = Vec::new();
    for (name, scene) in &all {
        let s = linear_light_shadows(scene, 0).unwrap();
        let Light::Linear([la, lb]) = &scene.lights[0] else {
            unreachable!()
        };
        for e in &s.traced {
            let (TraceCurve::Conic(c), TraceGenerator::Edges([e2, e3])) = (&e.curve, &e.generator)
            else {
                continue;
            };
            let seg = |ed: usize| {
                let x = &scene.edges[ed];
                (scene.vertices[x.a].clone(), scene.vertices[x.b].clone())
            };
            let (s2, s3) = (seg(*e2), seg(*e3));
            let quad = swath(
                &Line::through(la, lb).unwrap(),
                &Line::through(&s2.0, &s2.1).unwrap(),
                &Line::through(&s3.0, &s3.1).unwrap(),
            )
            .unwrap();
            let poly = &scene.polygons[e.receiver];
            cases.push(json!({
                "name": format!("traced-{name}#{}", cases.len()),
                "lines": [
                    [pj(la.coords()), pj(lb.coords())],
                    [pj(s2.0.coords()), pj(s2.1.coords())],
                    [pj(s3.0.coords()), pj(s3.1.coords())],
                ],
                "plane": {"normal": pj(&poly.normal), "offset": sj(&-poly.offset.clone())},
                "quadric": quad.m.iter().map(|r| r.iter().map(sj).collect::<Vec<_>>()).collect::<Vec<_>>(),
                "conic": {
                    "origin": pj(&c.origin), "e1": pj(&c.e1), "e2": pj(&c.e2),
                    "coefficients": c.coefficients.iter().map(sj).collect::<Vec<_>>(),
                    "kind": format!("{:?}", c.kind),
                }
            }));
        }
    }
    assert!(cases.len() >= 8, "only {} traced conics", cases.len());
    let path = std::env::temp_dir().join(format!(
        "penumbra-traced-conics-{}.json",
        std::process::id()
    ));
    std::fs::write(&path, json!({"stab": [], "swath": cases}).to_string()).unwrap();
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/oracle/stab_oracle.py");
    let out = std::process::Command::new("python3")
        .arg(script)
        .arg(&path)
        .output()
        .expect("run python3 (pip install sympy)");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "SymPy oracle disagrees ({}):\n{stdout}\n{}",
        path.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let _ = std::fs::remove_file(&path);
    println!("{} traced conics agree with SymPy\n{stdout}", cases.len());
}

mod props {
    use super::*;
    use proptest::prelude::*;

    /// Soundness across every trace and planar edge (backprojection differs on the two sides).
    fn check_sound(scene: &Scene, a: &[Q; 3], b: &[Q; 3], s: &LinearShadows) {
        for pe in &s.planar {
            let se = &pe.edge;
            let (bp1, bp2) = planar_sides(scene, a, b, pe);
            assert_ne!(
                bp1, bp2,
                "planar edge t = {:?} casting {:?} partner {} on {}",
                pe.t, se.casting, pe.partner, se.receiver
            );
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig {
            // 12 cases each with GMP, and the saved regressions replayed; 1 case with the
            // pure-Rust backend and no replay (the two saved regressions are named tests:
            // `seam_partner_hand_derived` and `closing_gap_hand_derived`), whose exact arithmetic
            // makes a lattice case take 60–150 s in the test profile (1 case and the 2 replays
            // took 188 s and 308 s of a 29-minute CI run; the CI's budget is 30)
            cases: if cfg!(feature = "rug") { 12 } else { 1 },
            failure_persistence: if cfg!(feature = "rug") {
                ProptestConfig::default().failure_persistence
            } else {
                None
            },
            rng_seed: proptest::test_runner::RngSeed::Fixed(0x11ea_0004),
            .. ProptestConfig::default()
        })]

        /// Lattice boxes on a floor and a lattice light (degenerate on purpose: along box
        /// edges' directions, in face planes, ending at critical points, with many coplanar
        /// and parallel edges): every planar edge separates, and floor points seeing different
        /// parts of the light are separated. The boxes sit on a lattice of pitch 2, so they
        /// never touch (touching solids: `complete_with_touching_solids`). The saved
        /// regression (boxes [2,3]×[0,1]×[0,2] and [0,1]³ under (5,3,4)–(0,2,4)) is a closing
        /// gap: at t = 1/4 the light crosses the plane x − y = 1 of the vertical edges (1,0)
        /// and (2,1) of boxes on opposite sides of it. 150 cases of seed 0x11ea_0005 and 100 of
        /// 0x11ea_0006 pass too.
        #[test]
        fn lattice_scenes(
            boxes in prop::collection::vec((0i64..3, 0i64..3, 1i64..4), 1..3),
            a in (-1i64..7, -1i64..7, 4i64..7),
            b in (-1i64..7, -1i64..7, 4i64..7),
        ) {
            lattice_case(2, &boxes, a, b);
        }

        /// The same with pitch 1: boxes in contact along faces and edges (seams, T-vertices,
        /// straight contours). Its saved regression is `seam_partner_hand_derived`; 100 cases
        /// of seed 0x11ea_0006 pass.
        #[test]
        fn touching_lattice_scenes(
            boxes in prop::collection::vec((0i64..3, 0i64..3, 1i64..4), 2..4),
            a in (-1i64..5, -1i64..5, 4i64..7),
            b in (-1i64..5, -1i64..5, 4i64..7),
        ) {
            lattice_case(1, &boxes, a, b);
        }
    }

    /// Boxes on the cells `(x, y)` of a lattice of pitch `pitch` (unit footprints, heights `h`;
    /// one box per cell) under the light `a b`: sound and complete.
    fn lattice_case(pitch: i64, boxes: &[(i64, i64, i64)], a: (i64, i64, i64), b: (i64, i64, i64)) {
        if a == b {
            return;
        }
        let mut cells = boxes.to_vec();
        cells.sort();
        cells.dedup_by_key(|c| (c.0, c.1));
        let corners: Vec<_> = cells
            .iter()
            .map(|(x, y, h)| {
                (
                    p(pitch * x, pitch * y, 0),
                    p(pitch * x + 1, pitch * y + 1, *h),
                )
            })
            .collect();
        let (pa, pb) = (p(a.0, a.1, a.2), p(b.0, b.1, b.2));
        let Ok(scene) = boxes_scene(&corners, &pa, &pb) else {
            return;
        };
        let s = linear_light_shadows(&scene, 0).unwrap();
        check_sound(&scene, pa.coords(), pb.coords(), &s);
        let mut rng = common::raycast::Rng(0x5eed ^ (a.0 as u64) << 8 ^ (b.1 as u64));
        check_completeness(
            "lattice",
            &scene,
            pa.coords(),
            pb.coords(),
            (q(2, 1), q(2, 1), q(9, 1)),
            q(1, 1),
            12,
            &mut rng,
        );
    }
}
/// Boxes (corner pairs) on a floor [-12, 12]² under the linear light `a b`, or the scene
/// validation error.
fn boxes_scene(
    boxes: &[(Point3<Q>, Point3<Q>)],
    a: &Point3<Q>,
    b: &Point3<Q>,
) -> Result<Scene, penumbra::scene::SceneError> {
    let mut sb = Scene::builder();
    sb.add_lamina(vec![
        p(-12, -12, 0),
        p(12, -12, 0),
        p(12, 12, 0),
        p(-12, 12, 0),
    ]);
    for (lo, hi) in boxes {
        sb.add_box(lo.clone(), hi.clone());
    }
    sb.add_light(Light::Linear([a.clone(), b.clone()]));
    sb.build()
}

/// Completeness on boxes under a light, for the known-gap cases below.
fn check_gap_case(name: &str, boxes: &[(Point3<Q>, Point3<Q>)], a: Point3<Q>, b: Point3<Q>) {
    let scene = boxes_scene(boxes, &a, &b).unwrap();
    let mut rng = common::raycast::Rng(0x5eed);
    let window = (q(2, 1), q(2, 1), q(9, 1));
    check_completeness(
        name,
        &scene,
        a.coords(),
        b.coords(),
        window,
        q(1, 1),
        12,
        &mut rng,
    );
}

/// Found by the lattice property test: the light from (6,0,4) to (0,0,4) lies in the plane
/// y = 0 of both boxes' front faces. Floor points just outside the foot x = 1 of the box
/// [0,1]³ see a part of the light; points under the box see none. That foot is hidden from
/// `a` by the other box and faces away from `b`, so only the contact edges (the feet seen
/// from some point of the light) separate them.
#[test]
fn complete_with_the_light_in_face_planes() {
    let boxes = [(p(2, 0, 0), p(3, 1, 1)), (p(0, 0, 0), p(1, 1, 1))];
    check_gap_case("in-plane", &boxes, p(6, 0, 4), p(0, 0, 4));
}

/// Found by the lattice property test: the same boxes, the light from (6,0,4) to (0,1,4) (its
/// end `b` in the boxes' back face planes y = 1). Floor points beside the foot x = 1 of the box
/// [0,1]³, between the boxes, see the light between edges of the two boxes; points under the
/// box see nothing: separated by that foot's contact edge only.
#[test]
fn complete_with_a_foot_seen_from_the_light_s_middle_only() {
    let boxes = [(p(2, 0, 0), p(3, 1, 1)), (p(0, 0, 0), p(1, 1, 1))];
    check_gap_case("sliver", &boxes, p(6, 0, 4), p(0, 1, 4));
}

/// Found by the lattice property test: two boxes touching along a vertical edge line
/// ([1,2]×[1,2]×[0,1] and [2,3]×[0,1]×[0,3]); floor points near the contact see a sliver of
/// the light between the boxes, points under the low box see none: separated by its foot's
/// contact edge.
#[test]
fn complete_with_touching_solids() {
    let boxes = [(p(1, 1, 0), p(2, 2, 1)), (p(2, 0, 0), p(3, 1, 3))];
    check_gap_case("touching", &boxes, p(0, 3, 4), p(3, 0, 4));
}

/// Hand-derived: boxes [2,3]×[0,1]×[0,1] and [0,1]³ under the light `L(s) = (6 − 6s, s, 4)`.
/// A foot x = c of a box faces the light when `6 − 6s` is beyond `c` on the outside; the feet
/// y = 0 and y = 1 never do (`0 ≤ s ≤ 1`, edge-on at most). The foot x = 1 of [0,1]³ faces
/// the light for `s < 5/6`, and the ray from `L(s)` to `(1, y, 0)` is at `x = 1 + (5 − 6s)/4`
/// at the other box's height 1, clear of it for `s > 1/6`: seen whole, from the middle of the
/// light only (from `a` the other box hides it, from `b` it faces away). The feet x = 3
/// (`s < 1/2`) and x = 2 (`s > 2/3`, the ray at `x = 2 + (4 − 6s)/4 > 1` over the low box) are
/// seen whole. So the floor's contact edges are exactly those three feet, whole, and no end
/// casts the foot x = 1.
#[test]
fn contact_edges_hand_derived() {
    let (a, b) = (p(6, 0, 4), p(0, 1, 4));
    let boxes = [(p(2, 0, 0), p(3, 1, 1)), (p(0, 0, 0), p(1, 1, 1))];
    let scene = boxes_scene(&boxes, &a, &b).unwrap();
    let s = linear_light_shadows(&scene, 0).unwrap();
    let fl = upper_floor(&scene);
    let seg = |x: i64| {
        let mut e = [
            qs(p(x, 0, 0).coords().clone()),
            qs(p(x, 1, 0).coords().clone()),
        ];
        e.sort_by(|u, v| penumbra::num::cmp_surds(&u[1], &v[1]));
        e
    };
    let mut got: Vec<_> = s
        .contact
        .iter()
        .filter(|c| c.receiver == fl)
        .map(|c| {
            let mut e = c.endpoints.clone();
            e.sort_by(|u, v| penumbra::num::cmp_surds(&u[1], &v[1]));
            (c.endpoints[0][0].clone(), e)
        })
        .collect();
    got.sort_by(|x, y| penumbra::num::cmp_surds(&x.0, &y.0));
    let got: Vec<_> = got.into_iter().map(|(_, e)| e).collect();
    assert_eq!(got, vec![seg(1), seg(2), seg(3)]);
    assert_eq!(s.stats.contact, s.contact.len());
    let foot_x1 = |se: &&penumbra::shadow::ShadowEdge| {
        se.receiver == fl
            && se.lies_on_receiver(&scene)
            && se.endpoints.iter().all(|x| x.coords()[0] == q(1, 1))
    };
    for k in 0..2 {
        assert_eq!(
            s.endpoint_edges[k].iter().filter(foot_x1).count(),
            0,
            "end {k}"
        );
    }
}

/// Hand-derived closing gap (the lattice property's saved regression): boxes
/// [2,3]×[0,1]×[0,2] and [0,1]³ under `L(t) = (5 − 5t, 3 − t, 4)`. At t = 1/4 the light is at
/// (15/4, 11/4, 4) in the plane x − y = 1 of the vertical edges over (1,0) (height 1) and over
/// (2,1) (height 2), the boxes on opposite sides of it. In that plane, with `w = x` along the
/// floor line y = x − 1, the ray from `L(1/4)` to the floor point `w` is at height
/// `4(2 − w)/(15/4 − w)` over (2,1), at most 2 for `w ≥ 1/4`, and at `4(1 − w)/(15/4 − w)` over
/// (1,0), at most 1 for `w ≥ 1/12`: it meets both edges for `1/4 ≤ w ≤ 1`. So exactly one
/// closing edge, from (1/4, −3/4, 0) to (1, 0, 0), at t = 1/4, cast by one of the two edges
/// with the other as partner.
#[test]
fn closing_gap_hand_derived() {
    let boxes = [(p(2, 0, 0), p(3, 1, 2)), (p(0, 0, 0), p(1, 1, 1))];
    let scene = boxes_scene(&boxes, &p(5, 3, 4), &p(0, 2, 4)).unwrap();
    let s = linear_light_shadows(&scene, 0).unwrap();
    assert_eq!(s.stats.closing, 1, "{:?}", s.stats);
    let vertical = |x: i64, y: i64| {
        (0..scene.edges.len())
            .find(|&e| {
                let ed = &scene.edges[e];
                let (u, v) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
                u[0] == q(x, 1) && v[0] == q(x, 1) && u[1] == q(y, 1) && v[1] == q(y, 1)
            })
            .unwrap()
    };
    let pair = [vertical(1, 0), vertical(2, 1)];
    let closing: Vec<_> = s
        .planar
        .iter()
        .filter(|pe| pe.t == q(1, 4) && pair.contains(&pe.partner))
        .filter(|pe| {
            pe.edge
                .casting
                .iter()
                .any(|e| pair.contains(e) && *e != pe.partner)
        })
        .collect();
    assert_eq!(closing.len(), 1);
    let mut ends: Vec<_> = closing[0]
        .edge
        .endpoints
        .iter()
        .map(|x| x.coords().clone())
        .collect();
    ends.sort();
    let z = q(0, 1);
    assert_eq!(
        ends,
        vec![[q(1, 4), q(-3, 4), z.clone()], [q(1, 1), z.clone(), z]]
    );
}

/// Hand-derived (the touching lattice's saved regression): [0,1]³ against the taller
/// [1,2]×[0,1]×[0,2] under `L(t) = (2t, 1 − t, 4)`. At t = 1/2 the light is at (1, 1/2, 4) in
/// the common face plane x = 1. The tall box's top edge over x = 1 casts from there along the
/// floor line x = 1; its vertical edges over (1, 0) and (1, 1) lie on the low box's face up
/// to z = 1 (seams) and are silhouettes above. Their parts z ∈ [1, 2] seen from `L(1/2)` fall
/// on the floor at `y = 1/2 ∓ 2/(4 − z)`: from (1, −1/6) to (1, −1/2) and from (1, 7/6) to
/// (1, 3/2) — the planar edges, where floor points see the light's first part end at the top
/// edge on one side of x = 1 and at the vertical edge on the other.
#[test]
fn seam_partner_hand_derived() {
    let boxes = [(p(0, 0, 0), p(1, 1, 1)), (p(1, 0, 0), p(2, 1, 2))];
    let scene = boxes_scene(&boxes, &p(0, 1, 4), &p(2, 0, 4)).unwrap();
    let s = linear_light_shadows(&scene, 0).unwrap();
    let z = q(0, 1);
    let mut got: Vec<Vec<[Q; 3]>> = s
        .planar
        .iter()
        .filter(|pe| pe.t == q(1, 2))
        .map(|pe| {
            let mut e: Vec<[Q; 3]> = pe
                .edge
                .endpoints
                .iter()
                .map(|x| x.coords().clone())
                .collect();
            e.sort();
            e
        })
        .collect();
    got.sort();
    got.dedup();
    let pt = |y: Q| [q(1, 1), y, z.clone()];
    assert_eq!(
        got,
        vec![
            vec![pt(q(-1, 2)), pt(q(-1, 6))],
            vec![pt(q(7, 6)), pt(q(3, 2))],
        ]
    );
    // the partners are the tall box's vertical edges on x = 1
    for pe in s.planar.iter().filter(|pe| pe.t == q(1, 2)) {
        let ed = &scene.edges[pe.partner];
        let (u, v) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
        assert!(u[0] == q(1, 1) && v[0] == q(1, 1) && u[1] == v[1] && u[2] != v[2]);
        assert_eq!(scene.polygons[ed.polygons[0]].solid, 2);
    }
    check_gap_case("seam", &boxes, p(0, 1, 4), p(2, 0, 4));
}

/// Every contact edge separates: floor points just beside the middle of its extent, on either
/// side of it, see different parts of the light (the backprojection oracle) — on the test
/// scenes, the demo scenes and the lattice cases above.
#[test]
fn backprojection_changes_across_every_contact_edge() {
    let mut cases: Vec<(String, Scene, [Q; 3], [Q; 3])> = scenes()
        .into_iter()
        .map(|(n, s, a, b)| (n.to_string(), s, a, b))
        .collect();
    for (name, boxes, a, b) in [
        (
            "in-plane",
            [(p(2, 0, 0), p(3, 1, 1)), (p(0, 0, 0), p(1, 1, 1))],
            p(6, 0, 4),
            p(0, 0, 4),
        ),
        (
            "sliver",
            [(p(2, 0, 0), p(3, 1, 1)), (p(0, 0, 0), p(1, 1, 1))],
            p(6, 0, 4),
            p(0, 1, 4),
        ),
        (
            "touching",
            [(p(1, 1, 0), p(2, 2, 1)), (p(2, 0, 0), p(3, 1, 3))],
            p(0, 3, 4),
            p(3, 0, 4),
        ),
    ] {
        let scene = boxes_scene(&boxes, &a, &b).unwrap();
        cases.push((
            name.to_string(),
            scene,
            a.coords().clone(),
            b.coords().clone(),
        ));
    }
    let mut checked = 0;
    for (name, scene, a, b) in &cases {
        let s = linear_light_shadows(scene, 0).unwrap();
        for c in &s.contact {
            let mu = penumbra::visibility::rational_between(&c.range[0], &c.range[1]);
            let ed = &scene.edges[c.edge];
            let (o, e) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
            let d = vec3::sub(e, o);
            let x: [Q; 3] = [0, 1, 2].map(|k| o[k].clone() + mu.clone() * d[k].clone());
            let w = vec3::cross(&scene.polygons[c.receiver].normal, &d);
            let delta = q(1, 1000) / max_abs(&w);
            let side = |sg: i64| {
                let f = delta.clone() * Q::from_i64_exact(sg);
                [0, 1, 2].map(|i| x[i].clone() + f.clone() * w[i].clone())
            };
            let (bp1, bp2) = (
                backprojection(scene, &side(1), a, b),
                backprojection(scene, &side(-1), a, b),
            );
            assert_ne!(
                bp1, bp2,
                "{name}: contact edge {} on {} separates nothing",
                c.edge, c.receiver
            );
            checked += 1;
        }
    }
    assert!(checked >= 20, "only {checked} contact edges");
}

/// The linear-light demo scenes (boxes and tetrahedra standing on, or above, the floor; lights
/// crossing face planes, EEE events, conic traces): floor points that see different parts of
/// the light are separated by a shadow edge.
#[test]
fn demo_scenes_are_complete() {
    let mut rng = common::raycast::Rng(0xde30);
    for (name, scene, a, b) in scenes().into_iter().skip(3) {
        let n = check_completeness(
            name,
            &scene,
            &a,
            &b,
            (q(0, 1), q(0, 1), q(5, 1)),
            q(1, 1),
            6,
            &mut rng,
        );
        assert!(n > 20, "{name}: only {n} separated pairs");
    }
}

/// The sweep (which `linear_light_shadows` uses) finds exactly the brute force's critical
/// parameters on every linear-light test scene and demo scene.
#[test]
fn sweep_matches_the_brute_force() {
    for (name, scene, a, b) in scenes() {
        let (pa, pb) = (Point3::new(a), Point3::new(b));
        let (brute, _) = penumbra::visibility::critical_points(&scene, &pa, &pb);
        let n = common::sweep::check_sweep(&scene, &pa, &pb, &brute);
        assert!(
            n > 0 || name == "linear-short",
            "{name}: no critical point compared"
        );
    }
}

/// A linear light's work runs in parallel inside the light (the sweep's maps in rounds, the
/// maps at planar critical points: `num::filter::par_map`): on generic rational draws and the
/// demo scenes, the whole report — the decisions counted included — is the same on 1, 2 and 3
/// threads, in the filtered mode, and on the demos in the exact mode too.
#[test]
fn threads_change_nothing_inside_a_linear_light_not_even_the_counts() {
    use penumbra::io::report::report;
    use penumbra::num::filter::Arithmetic;
    use penumbra::shadow::{scene_shadows, Options};
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let mut scenes: Vec<Scene> = penumbra::io::demo::DEMOS
        .iter()
        .map(|d| Scene::from_json_str(d.json, std::path::Path::new(".")).unwrap())
        .filter(|s| s.lights.iter().any(|l| matches!(l, Light::Linear(_))))
        .collect();
    let demos = scenes.len();
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[21; 32]),
    );
    // generic draws and the exact mode with GMP only (the pure-Rust backend is many times
    // slower there; its run checks the demos in the filtered mode)
    let want = scenes.len() + if cfg!(feature = "rug") { 2 } else { 0 };
    let linear = |s: &Scene| common::scenes::has_lights(s, false, true);
    let drawn = common::scenes::generic_draws(&mut runner, want - scenes.len(), 200, linear);
    scenes.extend(drawn.into_iter().map(|(_, s)| s));
    assert!(
        scenes.len() >= want.max(1),
        "enough scenes with a linear light"
    );
    for (k, scene) in scenes.iter().enumerate() {
        let modes: &[Arithmetic] = if k < demos && cfg!(feature = "rug") {
            &[Arithmetic::Filtered, Arithmetic::Exact]
        } else {
            &[Arithmetic::Filtered]
        };
        for &arithmetic in modes {
            let at = |threads| {
                let opts = Options {
                    threads: Some(threads),
                    arithmetic,
                    ..Default::default()
                };
                report(scene, &scene_shadows(scene, &opts).unwrap(), false).to_json()
            };
            let one = at(1);
            assert_eq!(at(2), one, "scene {k}, {arithmetic:?}: 2 threads");
            assert_eq!(at(3), one, "scene {k}, {arithmetic:?}: 3 threads");
        }
    }
}
