//! Exact vs Monte Carlo images (`docs/bench/illumination.md`): for a linear-light and an
//! area-light scene of `examples/scenes/`, the exact render's time (the shadow pipeline and
//! the image), then for N = 1, 4, 16, 64, 256 light samples per pixel the Monte Carlo
//! render's time and its mean absolute error against the exact image (over the pixels showing
//! the scene). Writes the exact and the N = 16 images of each scene to `docs/bench/`.
//!
//! `cargo run --release --example illumination_bench [-- WxH [THREADS]]` (default 160x120, 1
//! thread).

use penumbra::render::{
    auto_exposure, encode_png, render_exact, render_monte_carlo, to_rgb, Camera,
};
use penumbra::scene::Scene;
use penumbra::shadow::{scene_shadows, Options};
use std::path::Path;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (w, h) = args
        .get(1)
        .and_then(|s| s.split_once('x'))
        .map(|(a, b)| (a.parse().unwrap(), b.parse().unwrap()))
        .unwrap_or((160u32, 120u32));
    let threads: usize = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(1);
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    println!("{w}x{h} pixels, {threads} thread(s)\n");
    println!("| scene | render | samples N | time (s) | mean abs error | mean relative error | mean std error |");
    println!("|---|---|---:|---:|---:|---:|---:|");
    for name in ["linear-short", "area-box"] {
        let path = dir.join("examples/scenes").join(format!("{name}.json"));
        let scene = Scene::load(&path).expect("a scene");
        let cam = Camera::new(&Camera::framing(&scene).expect("a camera"));
        let t = Instant::now();
        let opts = Options {
            threads: Some(threads),
            ..Options::default()
        };
        let shadows = scene_shadows(&scene, &opts).expect("shadows");
        let t_shadows = t.elapsed().as_secs_f64();
        let exact = render_exact(&scene, &shadows, &cam, w, h, Some(threads)).expect("image");
        let t_exact = t.elapsed().as_secs_f64();
        println!(
            "| {name} | exact (shadows {t_shadows:.3} s + image) | — | {t_exact:.3} | 0 | 0 | — |"
        );
        let values = exact.values();
        let exposure = auto_exposure(&values);
        let png = encode_png(w, h, &to_rgb(&values, exposure)).unwrap();
        std::fs::write(
            dir.join(format!("docs/bench/illumination-{name}-exact.png")),
            png,
        )
        .unwrap();
        let covered = values.iter().flatten().count() as f64;
        let mean_e = values.iter().flatten().sum::<f64>() / covered;
        for n in [1usize, 4, 16, 64, 256] {
            let t = Instant::now();
            let mc = render_monte_carlo(&scene, &cam, w, h, n, Some(threads)).expect("image");
            let secs = t.elapsed().as_secs_f64();
            let (mut err, mut se) = (0.0, 0.0);
            for (a, b) in values.iter().zip(&mc.pixels) {
                if let (Some(a), Some(b)) = (a, b) {
                    err += (a - b.value).abs();
                    se += b.std_error;
                }
            }
            let (err, se) = (err / covered, se / covered);
            let se = if n > 1 {
                format!("{se:.5}")
            } else {
                "—".into()
            };
            println!(
                "| {name} | Monte Carlo | {n} | {secs:.3} | {err:.5} | {:.4} | {se} |",
                err / mean_e
            );
            if n == 16 {
                let png = encode_png(w, h, &to_rgb(&mc.values(), exposure)).unwrap();
                std::fs::write(
                    dir.join(format!("docs/bench/illumination-{name}-mc16.png")),
                    png,
                )
                .unwrap();
            }
        }
    }
}
