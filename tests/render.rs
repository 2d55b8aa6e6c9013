//! `penumbra render`: the exact image against independent oracles — with no occluder, every
//! pixel's irradiance is the analytic value at its hit point (a point light's `cos θ / r²`, an
//! area light's Lambert formula, both computed here in f64); the Monte Carlo image against the
//! exact one within its standard errors, its error shrinking like `1/√N`; the same bytes on 1
//! and 2 threads; bad input exits 2.

use crate::common::cli::{penumbra, tmp};
use penumbra::io::render_cli::{render_png, RenderOptions};
use penumbra::kernel::vec3;
use penumbra::num::{ExactRing, RationalBackend, Q};
use penumbra::render::{render_exact, render_monte_carlo, Camera, ExactImage};
use penumbra::scene::{CameraSpec, Scene};
use penumbra::shadow::{scene_shadows, Options};
use std::path::Path;

fn scene(json: &str) -> Scene {
    Scene::from_json_str(json, Path::new(".")).unwrap()
}

fn q3(v: [i64; 3]) -> [Q; 3] {
    v.map(Q::from_i64_exact)
}

fn f3(v: &[Q; 3]) -> [f64; 3] {
    [0, 1, 2].map(|k| RationalBackend::to_f64(&v[k]))
}

/// A camera above the floor, looking down at it obliquely.
fn camera() -> CameraSpec {
    CameraSpec::new(
        q3([1, -9, 7]),
        q3([0, 0, 0]),
        q3([0, 0, 1]),
        Q::from_i64_exact(50),
    )
    .unwrap()
}

const FLOOR: &str = r#"{"lamina": [[-4, -4, 0], [4, -4, 0], [4, 4, 0], [-4, 4, 0]]}"#;

fn exact_image(s: &Scene, cam: &CameraSpec, w: u32, h: u32) -> ExactImage {
    let shadows = scene_shadows(s, &Options::default()).unwrap();
    render_exact(s, &shadows, &Camera::new(cam), w, h, Some(2)).unwrap()
}

/// Every pixel whose ray meets the floor square shows the floor's upper side at the ray's
/// exact point there; the others are background.
fn check_floor_hits(img: &ExactImage, cam: &CameraSpec) {
    let c = Camera::new(cam);
    for row in 0..img.height {
        for col in 0..img.width {
            let d = c.ray(col, row, img.width, img.height);
            let px = &img.pixels[(row * img.width + col) as usize];
            // z(eye + t d) = 0
            let t = -cam.eye[2].clone() / d[2].clone();
            let x: [Q; 3] = [0, 1, 2].map(|k| cam.eye[k].clone() + t.clone() * d[k].clone());
            let four = Q::from_i64_exact(4);
            let inside = t > Q::from_i64_exact(0)
                && x[..2]
                    .iter()
                    .all(|v| v.clone() <= four && v.clone() >= -four.clone());
            match px {
                Some(h) => {
                    assert!(inside, "pixel {col},{row} shows something off the floor");
                    assert_eq!(h.x, x, "pixel {col},{row}: not the ray's exact hit");
                    assert_eq!(h.polygon, 0, "the floor's upper side");
                    assert!(h.face.is_some());
                }
                None => {
                    // a ray through the floor's boundary may count either way: only strict
                    // interiors must be hit
                    let strict = t > Q::from_i64_exact(0)
                        && x[..2]
                            .iter()
                            .all(|v| v.clone() < four && v.clone() > -four.clone());
                    assert!(!strict, "pixel {col},{row} misses the floor");
                }
            }
        }
    }
}

#[test]
fn render_point_light_without_occluders_is_cos_over_r_squared() {
    let s = scene(&format!(
        r#"{{"solids": [{FLOOR}], "lights": [{{"point": [1, 2, 3]}}]}}"#
    ));
    let cam = camera();
    let img = exact_image(&s, &cam, 40, 30);
    check_floor_hits(&img, &cam);
    let mut n = 0;
    for h in img.pixels.iter().flatten() {
        let x = f3(&h.x);
        let v = [1.0 - x[0], 2.0 - x[1], 3.0 - x[2]];
        let r = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let truth = (v[2] / r) / (r * r);
        let e = h.irradiance;
        assert!(
            (e.value - truth).abs() <= e.error + 1e-14 * truth,
            "{} vs {truth} ± {}",
            e.value,
            e.error
        );
        assert!(e.error < 1e-12);
        n += 1;
    }
    assert!(n > 300, "{n} pixels on the floor");
}

/// Lambert's formula for a polygon fully in front of `x` on a surface of unit normal `n`:
/// `E = ½ |Σ Θ_i n · unit(r_i × r_{i+1})|`.
fn lambert(light: &[[f64; 3]], x: [f64; 3], n: [f64; 3]) -> f64 {
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let m = light.len();
    let mut sum = 0.0;
    for i in 0..m {
        let (a, b) = (sub(light[i], x), sub(light[(i + 1) % m], x));
        let c = cross(a, b);
        let theta = dot(c, c).sqrt().atan2(dot(a, b));
        sum += theta * dot(n, c) / dot(c, c).sqrt();
    }
    0.5 * sum.abs()
}

#[test]
fn render_area_light_without_occluders_is_lamberts_formula() {
    // a quadrilateral light facing down (clockwise seen from above)
    let s = scene(&format!(
        r#"{{"solids": [{FLOOR}], "lights": [{{"area": [[-1, -1, 3], [-1, 1, 3], [1, 2, 3], [2, -1, 3]]}}]}}"#
    ));
    let light = [
        [-1.0, -1.0, 3.0],
        [-1.0, 1.0, 3.0],
        [1.0, 2.0, 3.0],
        [2.0, -1.0, 3.0],
    ];
    let cam = camera();
    let (w, h) = if cfg!(feature = "rug") {
        (32, 24)
    } else {
        (16, 12)
    };
    let img = exact_image(&s, &cam, w, h);
    check_floor_hits(&img, &cam);
    let mut n = 0;
    for px in img.pixels.iter().flatten() {
        let truth = lambert(&light, f3(&px.x), [0.0, 0.0, 1.0]);
        let e = px.irradiance;
        assert!(
            (e.value - truth).abs() <= e.error + 1e-12 * truth,
            "{} vs {truth} ± {}",
            e.value,
            e.error
        );
        n += 1;
    }
    assert!(n > 50, "{n} pixels on the floor");
}

/// A scene with soft shadows: a box on the floor under a linear or an area light.
fn soft(light: &str) -> Scene {
    scene(&format!(
        r#"{{"solids": [{FLOOR}, {{"box": {{"min": [0, 0, 0], "max": [1, 1, 1]}}}}], "lights": [{light}]}}"#
    ))
}

fn mean_abs_diff(exact: &ExactImage, mc: &penumbra::render::McImage) -> (f64, f64) {
    let (mut diff, mut se, mut n) = (0.0, 0.0, 0.0);
    for (a, b) in exact.pixels.iter().zip(&mc.pixels) {
        match (a, b) {
            (Some(a), Some(b)) => {
                assert_eq!(a.polygon, b.polygon, "the same exact hits");
                diff += (a.irradiance.value - b.value).abs();
                se += b.std_error;
                n += 1.0;
            }
            (None, None) => {}
            _ => panic!("the same pixels covered"),
        }
    }
    (diff / n, se / n)
}

#[test]
fn render_monte_carlo_converges_to_the_exact_image() {
    let lights = [
        r#"{"linear": [[-1, 1, 3], [2, 0, 3]]}"#,
        r#"{"area": [[-1, -1, 3], [-1, 1, 3], [1, 2, 3], [2, -1, 3]]}"#,
        // a window of sky about 25 degrees across: directions, sampled in its chart
        r#"{"distant_area": [[1, 0, 4], [2, 1, 4], [1, 2, 4], [0, 1, 4]]}"#,
    ];
    let (w, h) = if cfg!(feature = "rug") {
        (32, 24)
    } else {
        (16, 12)
    };
    let cam = camera();
    for light in lights {
        let s = soft(light);
        let exact = exact_image(&s, &cam, w, h);
        let c = Camera::new(&cam);
        let errs: Vec<(f64, f64)> = [4, 64]
            .iter()
            .map(|&n| {
                let mc = render_monte_carlo(&s, &c, w, h, n, Some(2)).unwrap();
                mean_abs_diff(&exact, &mc)
            })
            .collect();
        for (n, (d, se)) in [4, 64].iter().zip(&errs) {
            // E|X − μ| = σ √(2/π) for a normal error: well within 2 standard errors on average
            assert!(
                *d <= 2.0 * se + 1e-12,
                "{light}, N = {n}: mean |diff| {d}, mean se {se}"
            );
        }
        // 16 times the samples: a quarter of the error, expected; at most a half
        assert!(errs[1].0 < 0.5 * errs[0].0, "{light}: {errs:?}");
        assert!(errs[0].0 > 0.0, "{light}: some noise at N = 4");
    }
}

#[test]
fn render_is_the_same_bytes_on_one_and_two_threads() {
    let s = soft(r#"{"linear": [[-1, 1, 3], [2, 0, 3]]}"#);
    let cam = camera();
    for samples in [None, Some(3)] {
        let png = |threads| {
            let opts = RenderOptions {
                size: (24, 18),
                samples,
                threads: Some(threads),
                camera: None,
                exposure: None,
                progress: None,
            };
            render_png(&s, &cam, &opts).unwrap().0
        };
        let one = png(1);
        assert_eq!(one, png(2), "samples {samples:?}");
        assert_eq!(&one[1..4], b"PNG");
    }
}

#[test]
fn render_writes_a_png_and_refuses_bad_input_with_exit_code_2() {
    let dir = tmp("render", "cli");
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("good.json");
    std::fs::write(
        &good,
        format!(
            r#"{{"solids": [{FLOOR}], "lights": [{{"point": [1, 2, 3]}}],
                "camera": {{"eye": [1, -9, 7], "look_at": [0, 0, 0], "fov_deg": 50}}}}"#
        ),
    )
    .unwrap();
    let out = dir.join("out.png");
    let (code, stdout, stderr) = penumbra(&[
        "render",
        good.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--size",
        "12x9",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("exact image, 12x9 pixels"), "{stdout}");
    let png = std::fs::read(&out).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    std::fs::remove_file(&out).unwrap();
    let bad_scenes = [
        ("malformed", "{\"solids\": [".to_string()),
        ("unknown", r#"{"solids": [], "lamps": []}"#.to_string()),
        (
            "camera-eye",
            format!(
                r#"{{"solids": [{FLOOR}], "camera": {{"eye": [0, 0, 1], "look_at": [0, 0, 1]}}}}"#
            ),
        ),
        (
            "camera-field",
            format!(
                r#"{{"solids": [{FLOOR}], "camera": {{"eye": [0, 0, 1], "look_at": [0, 0, 0], "zoom": 2}}}}"#
            ),
        ),
        (
            "camera-fov",
            format!(
                r#"{{"solids": [{FLOOR}], "camera": {{"eye": [0, -1, 1], "look_at": [0, 0, 0], "fov_deg": 180}}}}"#
            ),
        ),
        ("empty", r#"{"solids": []}"#.to_string()),
    ];
    for (name, text) in &bad_scenes {
        let f = dir.join(format!("{name}.json"));
        std::fs::write(&f, text).unwrap();
        let (code, stdout, stderr) = penumbra(&[
            "render",
            f.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, 2, "{name}: {stderr}");
        assert!(stdout.is_empty(), "{name}: {stdout}");
        assert!(stderr.starts_with("penumbra: "), "{name}: {stderr}");
        assert!(!out.exists(), "{name}: nothing written");
    }
    let g = good.to_str().unwrap();
    let o = out.to_str().unwrap();
    for (name, args) in [
        ("flag", vec!["render", g, "--out", o, "--camera", "eye=1,2"]),
        (
            "flag-key",
            vec!["render", g, "--out", o, "--camera", "zoom=2"],
        ),
        (
            "flag-up",
            vec!["render", g, "--out", o, "--camera", "up=1,-9,7"],
        ),
        ("jpg", vec!["render", g, "--out", "x.jpg"]),
        (
            "missing",
            vec!["render", "/nonexistent/scene.json", "--out", o],
        ),
        ("size", vec!["render", g, "--out", o, "--size", "0x3"]),
        ("samples", vec!["render", g, "--out", o, "--samples", "0"]),
    ] {
        let (code, stdout, stderr) = penumbra(&args);
        assert_eq!(code, 2, "{name}: {stderr}");
        assert!(stdout.is_empty(), "{name}: {stdout}");
        assert!(!stderr.is_empty(), "{name}");
        assert!(!out.exists(), "{name}: nothing written");
    }
    // a --camera override is taken: another view, another image
    let (code, _, stderr) = penumbra(&[
        "render",
        g,
        "--out",
        o,
        "--size",
        "12x9",
        "--camera",
        "eye=2,-9,7;fov_deg=40",
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert_ne!(std::fs::read(&out).unwrap(), png);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn render_camera_rays_are_exact_and_through_pixel_centres() {
    // the ray through the image's centre pixel of an odd-sized image is the view axis
    let cam = camera();
    let c = Camera::new(&cam);
    let d = c.ray(4, 3, 9, 7);
    let f = vec3::sub(&cam.look_at, &cam.eye);
    let cross = vec3::cross(&d, &f);
    // parallel up to the f64 frame's rounding: |d × f| tiny relative to |d||f|
    let size = |v: &[Q; 3]| f3(v).iter().map(|x| x * x).sum::<f64>().sqrt();
    assert!(size(&cross) <= 1e-14 * size(&d) * size(&f));
    assert!(vec3::dot(&d, &f).exact_sign() == penumbra::num::Sign::Positive);
}
