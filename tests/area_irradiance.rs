//! Area-light irradiance (`shadow::irradiance::area_irradiance`, Lambert's formula over the
//! exact visible region) and the interval arctangent under it: against the closed form of a
//! rectangle seen from a point of a parallel plane (inclusion–exclusion of the corner
//! formula), with and without a blocker; against composite quadrature of `cos θ cos θ' / r²`
//! over generic triangles from generic points with generic normals; and every enclosure of
//! `Interval::atan` against mpmath at 50 digits.

use penumbra::kernel::Point3;
use penumbra::num::{Interval, RationalBackend, Q};
use penumbra::scene::Scene;
use penumbra::shadow::irradiance::area_irradiance;
use penumbra::shadow::visible_region;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::process::Command;

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

/// Radiance-1 irradiance under the corner of an `a × b` rectangle in a parallel plane at
/// distance `h`: `½ [A/√(1+A²) atan(B/√(1+A²)) + B/√(1+B²) atan(A/√(1+B²))]`, `A = a/h`,
/// `B = b/h` (π times the classical form factor).
fn corner(a: f64, b: f64, h: f64) -> f64 {
    let (ca, cb) = (a / h, b / h);
    let (sa, sb) = ((1.0 + ca * ca).sqrt(), (1.0 + cb * cb).sqrt());
    0.5 * (ca / sa * (cb / sa).atan() + cb / sb * (ca / sb).atan())
}

/// The rectangle `[x0, x1] × [y0, y1]` at height `h` above the origin, by inclusion–exclusion
/// of signed corners.
fn rect(x0: f64, x1: f64, y0: f64, y1: f64, h: f64) -> f64 {
    let f = |a: f64, b: f64| a.signum() * b.signum() * corner(a.abs(), b.abs(), h);
    f(x1, y1) - f(x0, y1) - f(x1, y0) + f(x0, y0)
}

fn floor_scene(blockers: &[Vec<Point3<Q>>]) -> Scene {
    let mut b = Scene::builder();
    b.add_lamina(vec![
        p(-20, -20, 0),
        p(20, -20, 0),
        p(20, 20, 0),
        p(-20, 20, 0),
    ]);
    for bl in blockers {
        b.add_lamina(bl.clone());
    }
    b.build().unwrap()
}

fn close(value: f64, error: f64, truth: f64, rel: f64) -> bool {
    (value - truth).abs() <= error + rel * truth.abs()
}

#[test]
fn rectangles_against_the_closed_form() {
    let scene = floor_scene(&[]);
    let up = [0, 0, 1].map(Q::from_i64_exact);
    let o = [0, 0, 0].map(Q::from_i64_exact);
    // lights [x0, x1] × [y0, y1] at height h facing down, from the origin
    for (x0, x1, y0, y1, h) in [
        (-2, 2, -2, 2, 2),
        (0, 1, 0, 1, 1),
        (1, 4, -3, 2, 3),
        (-5, -1, 2, 7, 1),
    ] {
        let light = vec![p(x0, y0, h), p(x0, y1, h), p(x1, y1, h), p(x1, y0, h)];
        let e = area_irradiance(&up, &visible_region(&scene, 0, &o, &light), &o);
        let truth = rect(x0 as f64, x1 as f64, y0 as f64, y1 as f64, h as f64);
        assert!(close(e.value, e.error, truth, 1e-13), "{e:?} vs {truth}");
        assert!(e.error < 1e-12, "{e:?}");
    }
    // the same light given the other way round emits upwards: nothing reaches the floor
    let light = vec![p(-2, -2, 2), p(2, -2, 2), p(2, 2, 2), p(-2, 2, 2)];
    assert_eq!(
        area_irradiance(&up, &visible_region(&scene, 0, &o, &light), &o).value,
        0.0
    );
}

/// A central blocker `[-1/2, 1/2]²` at height 1 under the light `[-2, 2]²` at height 2: the
/// origin sees the light minus `[-1, 1]²`, so `E = rect(4 × 4) − rect(2 × 2)`; a blocker over
/// `x >= 0` leaves the half `x <= 0`.
#[test]
fn blocked_rectangles_against_the_closed_form() {
    let h = |v: i64| Q::from_ratio(v, 2);
    let pt = |x: Q, y: Q, z: i64| Point3::new([x, y, Q::from_i64_exact(z)]);
    let centre = vec![
        pt(h(-1), h(-1), 1),
        pt(h(1), h(-1), 1),
        pt(h(1), h(1), 1),
        pt(h(-1), h(1), 1),
    ];
    let half = vec![p(0, -4, 1), p(3, -4, 1), p(3, 4, 1), p(0, 4, 1)];
    let up = [0, 0, 1].map(Q::from_i64_exact);
    let o = [0, 0, 0].map(Q::from_i64_exact);
    let light = vec![p(-2, -2, 2), p(-2, 2, 2), p(2, 2, 2), p(2, -2, 2)];
    let scene = floor_scene(&[centre]);
    let e = area_irradiance(&up, &visible_region(&scene, 0, &o, &light), &o);
    let truth = rect(-2.0, 2.0, -2.0, 2.0, 2.0) - rect(-1.0, 1.0, -1.0, 1.0, 2.0);
    assert!(close(e.value, e.error, truth, 1e-13), "{e:?} vs {truth}");
    let scene = floor_scene(&[half]);
    let e = area_irradiance(&up, &visible_region(&scene, 0, &o, &light), &o);
    let truth = rect(-2.0, 0.0, -2.0, 2.0, 2.0);
    assert!(close(e.value, e.error, truth, 1e-13), "{e:?} vs {truth}");
}

fn f(x: &Q) -> f64 {
    x.to_f64()
}

/// `∫ max(0, n̂·(l − x)) · max(0, m̂·(x − l)) / |l − x|⁴ dA` over the triangle `t`, `m` the
/// light's normal: composite midpoint-of-edges rule (exact for quadratics) on `4^levels`
/// sub-triangles, in f64.
fn quadrature(t: [[f64; 3]; 3], n: [f64; 3], x: [f64; 3], levels: u32) -> f64 {
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let m = cross(sub(t[1], t[0]), sub(t[2], t[0]));
    let area = dot(m, m).sqrt() / 2.0;
    let (nl, ml) = (dot(n, n).sqrt(), 2.0 * area);
    let g = |l: [f64; 3]| {
        let d = sub(l, x);
        let r2 = dot(d, d);
        (dot(n, d) / nl).max(0.0) * (-dot(m, d) / ml).max(0.0) / (r2 * r2)
    };
    let mid = |a: [f64; 3], b: [f64; 3]| {
        [
            (a[0] + b[0]) / 2.0,
            (a[1] + b[1]) / 2.0,
            (a[2] + b[2]) / 2.0,
        ]
    };
    let mut tris = vec![t];
    for _ in 0..levels {
        tris = tris
            .into_iter()
            .flat_map(|[a, b, c]| {
                let (ab, bc, ca) = (mid(a, b), mid(b, c), mid(c, a));
                [[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]
            })
            .collect();
    }
    let each = area / tris.len() as f64;
    tris.iter()
        .map(|&[a, b, c]| each * (g(mid(a, b)) + g(mid(b, c)) + g(mid(c, a))) / 3.0)
        .sum()
}

#[test]
fn generic_triangles_against_quadrature() {
    let mut rng = ChaCha8Rng::seed_from_u64(0x4152_4541);
    let scene = floor_scene(&[]);
    let mut compared = 0;
    for _ in 0..12 {
        let r = |rng: &mut ChaCha8Rng, lo: i64, hi: i64| {
            Q::from_ratio(rng.gen_range(lo * 97..=hi * 97), 97)
        };
        let light: Vec<Point3<Q>> = (0..3)
            .map(|_| Point3::new([r(&mut rng, -3, 3), r(&mut rng, -3, 3), r(&mut rng, 2, 5)]))
            .collect();
        // a generic floor point and a generic normal (the irradiance of a tilted surface there)
        let x = [r(&mut rng, -2, 2), r(&mut rng, -2, 2), Q::from_i64_exact(0)];
        let n = [r(&mut rng, -1, 1), r(&mut rng, -1, 1), Q::from_i64_exact(1)];
        let view = visible_region(&scene, 0, &x, &light);
        if view.polygons.is_empty() {
            continue; // the triangle faces up
        }
        let e = area_irradiance(&n, &view, &x);
        // the part of the light in front of the tilted surface is what counts: the quadrature
        // clamps cos θ at 0, the formula sees the region cut by the floor's plane only, so
        // compare where the whole light is in front of the tilted plane
        let front = light.iter().all(|l| {
            let d = penumbra::kernel::vec3::sub(l.coords(), &x);
            penumbra::kernel::vec3::dot(&n, &d) > Q::from_i64_exact(0)
        });
        if !front {
            continue;
        }
        let t = [0, 1, 2].map(|i| light[i].coords().each_ref().map(f));
        let truth = quadrature(t, n.each_ref().map(f), x.each_ref().map(f), 7);
        assert!(close(e.value, e.error, truth, 2e-4), "{e:?} vs {truth}");
        compared += 1;
    }
    assert!(compared >= 4, "{compared}");
}

#[test]
fn atan_encloses_mpmath() {
    let mut values: Vec<f64> = vec![
        0.0, 1e-300, 1e-20, 0.1, 0.19, 0.2, 0.5, 0.999, 1.0, 1.0000001, 2.0, 10.0, 1e10, 1e300,
    ];
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for _ in 0..200 {
        let v: f64 = rng.gen_range(-8.0..8.0);
        values.push(v * 10f64.powi(rng.gen_range(-5..5)));
    }
    values.extend(values.clone().iter().map(|v| -v));
    let lines: Vec<String> = values
        .iter()
        .map(|&v| {
            let e = Interval::point(v).atan();
            assert!(
                e.hi() - e.lo() <= 64.0 * f64::EPSILON * e.lo().abs().max(1e-300) + 1e-300,
                "{v}: {e:?}"
            );
            format!("{:e} {:e} {:e}", v, e.lo(), e.hi())
        })
        .collect();
    let script = "import sys\nfrom mpmath import mp, mpf, atan\nmp.dps = 50\nbad = 0\nfor line in sys.stdin:\n    v, lo, hi = (mpf(float(s)) for s in line.split())\n    a = atan(v)\n    if not (lo <= a <= hi):\n        bad += 1\n        print('outside', v, lo, hi, a)\nprint('checked', bad)\nsys.exit(1 if bad else 0)\n";
    let mut child = Command::new("python3")
        .args(["-c", script])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("python3 with mpmath (installed with sympy)");
    use std::io::Write;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(lines.join("\n").as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
}
