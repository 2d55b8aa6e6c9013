//! Irradiance (`shadow::irradiance`): hand-derived values; every face's report entry against
//! an independent f64 computation (cos θ / r² for point lights, composite Simpson quadrature
//! over the visible parts for linear lights) within its stated error; and at random points of
//! faces, the label's parts moved to the point (`FaceLight::parts_at`) equal the
//! backprojection oracle's exactly, and their irradiance agrees with quadrature over them.

use crate::common;
use crate::common::backproj::backprojection_parts;
use penumbra::arrangement::CurveLocation;
use penumbra::io::report::report;
use penumbra::io::schema::FaceLightEntry;
use penumbra::kernel::Point2;
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::irradiance::{linear_irradiance, point_irradiance};
use penumbra::shadow::{scene_shadows, FaceLight, Options};

fn q(n: i64, d: i64) -> Q {
    Q::from_ratio(n, d)
}

fn close(value: f64, error: f64, truth: f64, rel: f64) -> bool {
    (value - truth).abs() <= error + rel * truth.abs().max(1e-300) + 1e-300
}

#[test]
fn hand_derived_values() {
    let z = [q(0, 1), q(0, 1), q(1, 1)];
    let o = [q(0, 1), q(0, 1), q(0, 1)];
    let (a, b) = ([q(-1, 1), q(0, 1), q(1, 1)], [q(1, 1), q(0, 1), q(1, 1)]);
    // a light of length 2 at height 1 straight above the point: ∫ 1/(s²+1)^{3/2} ds over
    // [−1, 1] = [s/√(s²+1)] = √2
    let e = linear_irradiance(&z, [&a, &b], &[(q(0, 1), q(1, 1))], &o);
    assert!(close(e.value, e.error, 2f64.sqrt(), 1e-15), "{e:?}");
    assert!(e.error < 1e-13);
    // its half over the point's far side, s in [0, 1]: 1/√2
    let e = linear_irradiance(&z, [&a, &b], &[(q(1, 2), q(1, 1))], &o);
    assert!(close(e.value, e.error, 0.5f64.sqrt(), 1e-15), "{e:?}");
    // two parts add
    let e2 = linear_irradiance(&z, [&a, &b], &[(q(0, 1), q(1, 4)), (q(1, 2), q(1, 1))], &o);
    let e1 = linear_irradiance(&z, [&a, &b], &[(q(0, 1), q(1, 4))], &o);
    assert!((e2.value - e1.value - e.value).abs() <= e2.error + e1.error + e.error);
    // tilted 45° about y: the odd part (s/(s²+1)^{3/2}) cancels over [−1, 1], so (1/√2)·√2 = 1
    let tilt = [q(1, 1), q(0, 1), q(1, 1)];
    let e = linear_irradiance(&tilt, [&a, &b], &[(q(0, 1), q(1, 1))], &o);
    assert!(close(e.value, e.error, 1.0, 1e-15), "{e:?}");
    // facing away: nothing; nothing seen: nothing
    let down = [q(0, 1), q(0, 1), q(-1, 1)];
    assert_eq!(point_irradiance(&down, &a, &o).value, 0.0);
    assert_eq!(linear_irradiance(&z, [&a, &b], &[], &o).value, 0.0);
}

/// ∫ n̂·(P(t) − x) / |P(t) − x|³ |b − a| dt over `[t0, t1]` by composite Simpson, in f64.
fn simpson(n: [f64; 3], a: [f64; 3], b: [f64; 3], x: [f64; 3], t0: f64, t1: f64) -> f64 {
    let nl = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    let d = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    let f = |t: f64| {
        let v = [0, 1, 2].map(|k| a[k] + t * d[k] - x[k]);
        let r2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        (n[0] * v[0] + n[1] * v[1] + n[2] * v[2]) / nl / (r2 * r2.sqrt()) * len
    };
    let m = 4000;
    let h = (t1 - t0) / m as f64;
    let mut s = f(t0) + f(t1);
    for i in 1..m {
        s += f(t0 + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

fn f3(x: &[Q; 3]) -> [f64; 3] {
    x.each_ref().map(RationalBackend::to_f64)
}

/// Demo scenes (the linear ones with point lights added) and generic draws.
fn scenes() -> Vec<(String, Scene)> {
    let mut out = Vec::new();
    for d in penumbra::io::demo::DEMOS {
        let scene = Scene::from_json_str(d.json, std::path::Path::new(".")).unwrap();
        if matches!(scene.lights.as_slice(), [Light::Linear(_)]) {
            out.push((
                format!("{} with point lights", d.name),
                crate::linear_arrangement::with_point_lights(d.json).0,
            ));
        } else {
            out.push((d.name.to_string(), scene));
        }
    }
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[25; 32]),
    );
    // (none with the pure-Rust backend: its exact arithmetic on generic denominators is many
    // times slower, and the GMP run covers them)
    let want = if cfg!(feature = "rug") { 2 } else { 0 };
    let linear = |s: &Scene| common::scenes::has_lights(s, false, true);
    for (k, s) in common::scenes::generic_draws(&mut runner, want, 100, linear) {
        out.push((format!("generic #{k}"), s));
    }
    out
}

#[test]
fn report_irradiance_agrees_with_an_independent_computation() {
    let mut checked = [0usize; 3];
    for (name, scene) in scenes() {
        let s = scene_shadows(&scene, &Options::default()).unwrap();
        let r = report(&scene, &s, false);
        for ((rc, poly), ra) in r.receivers.iter().zip(&scene.polygons).zip(&s.receivers) {
            let n = f3(&poly.normal);
            for (k, f) in rc.faces.iter().enumerate() {
                // the exact sample point (the report's strings name the same one)
                let sample = ra.sample_point(&scene, k);
                assert_eq!(f.sample_point, sample.each_ref().map(|c| c.to_string()));
                let x = f3(&sample);
                for l in &f.lights {
                    let (truth, e, rel) = match (l, &scene.lights[l.light()]) {
                        (
                            FaceLightEntry::Point {
                                seen, irradiance, ..
                            },
                            Light::Point(p),
                        ) => {
                            let p = f3(p.coords());
                            let v = [0, 1, 2].map(|k| p[k] - x[k]);
                            let r2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
                            let nl = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                            let c = (n[0] * v[0] + n[1] * v[1] + n[2] * v[2]) / nl;
                            let t = if *seen {
                                c.max(0.0) / (r2 * r2.sqrt())
                            } else {
                                0.0
                            };
                            checked[0] += 1;
                            (t, irradiance, 1e-7)
                        }
                        (
                            FaceLightEntry::Linear {
                                parts, irradiance, ..
                            },
                            Light::Linear([a, b]),
                        ) => {
                            let t: f64 = parts
                                .iter()
                                .map(|p| {
                                    let ts = p.f64;
                                    simpson(n, f3(a.coords()), f3(b.coords()), x, ts[0], ts[1])
                                })
                                .sum();
                            checked[1] += 1;
                            (t, irradiance, 1e-7)
                        }
                        (
                            FaceLightEntry::Area {
                                visible,
                                irradiance,
                                ..
                            },
                            Light::Area(pts),
                        ) => {
                            // ∫ over the visible rings by signed fans from one point of the
                            // light's plane (the unclamped integrand: the fans' signs cancel
                            // what lies outside)
                            let m = {
                                let refs: Vec<_> = pts.iter().collect();
                                f3(&penumbra::kernel::newell_normal(&refs))
                            };
                            let t = fans(visible, n, m, x);
                            checked[2] += 1;
                            (t, irradiance, 1e-5)
                        }
                        (
                            FaceLightEntry::Point {
                                seen, irradiance, ..
                            },
                            Light::Distant(d),
                        ) => {
                            // intensity 1 at infinity: cos θ when seen
                            let d = f3(d);
                            let nl = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                            let dl = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
                            let c = (n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) / (nl * dl);
                            checked[0] += 1;
                            (if *seen { c.max(0.0) } else { 0.0 }, irradiance, 1e-7)
                        }
                        (
                            FaceLightEntry::Area {
                                visible,
                                irradiance,
                                ..
                            },
                            Light::DistantArea(_),
                        ) => {
                            // radiance 1 over the visible directions: the rings are points
                            // d/(h·d) of the chart h·y = 1, seen from the origin, the chart's
                            // normal towards the origin −h
                            let h = f3(&scene.distant_frame(l.light()).unwrap().pole);
                            let m = h.map(|c| -c);
                            let t = fans(visible, n, m, [0.0; 3]);
                            checked[2] += 1;
                            (t, irradiance, 1e-5)
                        }
                        _ => panic!("{name}: a light entry of another kind"),
                    };
                    assert!(
                        close(e.f64, e.error, truth, rel),
                        "{name}: irradiance {e:?}, independently {truth}"
                    );
                    assert!(
                        e.f64 >= 0.0 && e.error <= 1e-9 * e.f64.max(1.0),
                        "{name}: {e:?}"
                    );
                }
            }
        }
    }
    assert!(
        checked[0] > 50 && checked[1] > 50 && checked[2] > 20,
        "{checked:?}"
    );
}

/// The signed integral of `(n̂·d)(m̂·(−d)) / |d|⁴`, `d = l − x`, over the triangle `o a b`
/// (signed by its orientation about `m`): composite midpoint-of-edges rule on 4⁶ sub-triangles.
/// The integral over the visible rings (exact strings, read as f64) by signed fans from the
/// first ring's first point ([`fan`]).
fn fans(
    visible: &[penumbra::io::schema::VisibleEntry],
    n: [f64; 3],
    m: [f64; 3],
    x: [f64; 3],
) -> f64 {
    let ring = |r: &Vec<[String; 3]>| -> Vec<[f64; 3]> {
        r.iter()
            .map(|p| {
                p.clone()
                    .map(|c| penumbra::num::parse_rational::<Q>(&c).unwrap().to_f64())
            })
            .collect()
    };
    let mut t = 0.0;
    if let Some(first) = visible.first() {
        let o = ring(&first.outer)[0];
        for v in visible {
            for r in std::iter::once(&v.outer).chain(&v.holes) {
                let r = ring(r);
                for i in 0..r.len() {
                    t += fan(o, r[i], r[(i + 1) % r.len()], n, m, x);
                }
            }
        }
    }
    t
}

fn fan(o: [f64; 3], a: [f64; 3], b: [f64; 3], n: [f64; 3], m: [f64; 3], x: [f64; 3]) -> f64 {
    let sub = |p: [f64; 3], q: [f64; 3]| [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
    let dot = |p: [f64; 3], q: [f64; 3]| p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
    let cross = |p: [f64; 3], q: [f64; 3]| {
        [
            p[1] * q[2] - p[2] * q[1],
            p[2] * q[0] - p[0] * q[2],
            p[0] * q[1] - p[1] * q[0],
        ]
    };
    let (nl, ml) = (dot(n, n).sqrt(), dot(m, m).sqrt());
    let g = |l: [f64; 3]| {
        let d = sub(l, x);
        let r2 = dot(d, d);
        (dot(n, d) / nl) * (-dot(m, d) / ml) / (r2 * r2)
    };
    let area2 = dot(cross(sub(a, o), sub(b, o)), m) / ml; // signed, twice the area
    let mid = |p: [f64; 3], q: [f64; 3]| {
        [
            (p[0] + q[0]) / 2.0,
            (p[1] + q[1]) / 2.0,
            (p[2] + q[2]) / 2.0,
        ]
    };
    let mut tris = vec![[o, a, b]];
    for _ in 0..6 {
        tris = tris
            .into_iter()
            .flat_map(|[p, q, r]| {
                let (pq, qr, rp) = (mid(p, q), mid(q, r), mid(r, p));
                [[p, pq, rp], [pq, q, qr], [rp, qr, r], [pq, qr, rp]]
            })
            .collect();
    }
    let each = area2 / 2.0 / tris.len() as f64;
    tris.iter()
        .map(|&[p, q, r]| each * (g(mid(p, q)) + g(mid(q, r)) + g(mid(r, p))) / 3.0)
        .sum()
}

#[test]
fn a_face_label_gives_the_parts_and_irradiance_at_any_point_of_the_face() {
    let mut rng = common::raycast::Rng(0x1ad1);
    let mut checked = 0;
    for (name, scene) in scenes() {
        let s = scene_shadows(&scene, &Options::default()).unwrap();
        for ra in &s.receivers {
            let corners: Vec<Point2<Q>> = scene
                .polygon_points(ra.polygon)
                .map(|p| penumbra::kernel::drop_axis(p.coords(), ra.axis))
                .collect();
            if ra.linear.is_empty() || corners.len() < 3 {
                continue;
            }
            let n = f3(&scene.polygons[ra.polygon].normal);
            for _ in 0..6 {
                // a random convex combination of three corners: inside a convex receiver
                let w = [rng.unit(), rng.unit(), rng.unit()];
                let sum = w[0].clone() + w[1].clone() + w[2].clone();
                let k = corners.len();
                let idx = [0, k / 3, (2 * k) / 3];
                let x2: [Q; 2] = std::array::from_fn(|i| {
                    (0..3)
                        .map(|j| corners[idx[j]].coords()[i].clone() * w[j].clone())
                        .fold(Q::from_i64_exact(0), |acc, v| acc + v)
                        / sum.clone()
                });
                let CurveLocation::Face(f) = ra.arrangement.locate(&x2) else {
                    continue;
                };
                let Some(kf) = ra.faces.iter().position(|h| h.face == f) else {
                    continue;
                };
                let x = ra.lift(&scene, &Point2::new(x2.clone()));
                for label in ra.face_lights(&scene, kf) {
                    let FaceLight::Linear { light, .. } = &label else {
                        continue;
                    };
                    let Light::Linear([a, b]) = &scene.lights[*light] else {
                        unreachable!()
                    };
                    let oracle: Vec<(Q, Q)> =
                        backprojection_parts(&scene, &x, a.coords(), b.coords())
                            .into_iter()
                            .map(|(p, q)| (p.0, q.0))
                            .collect();
                    let moved = label.parts_at(&scene, &x).unwrap();
                    assert_eq!(moved, oracle, "{name}: receiver {}, face {f}", ra.polygon);
                    let e = label.irradiance_at(&scene, ra.polygon, &x);
                    let truth: f64 = oracle
                        .iter()
                        .map(|(t0, t1)| {
                            simpson(
                                n,
                                f3(a.coords()),
                                f3(b.coords()),
                                f3(&x),
                                t0.to_f64(),
                                t1.to_f64(),
                            )
                        })
                        .sum();
                    assert!(
                        close(e.value, e.error, truth, 1e-7),
                        "{name}: {e:?} vs {truth}"
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 30, "{checked} points checked");
}
