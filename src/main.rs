//! The `penumbra` command-line tool.
#![forbid(unsafe_code)]

use clap::{Args, CommandFactory, Parser, Subcommand, ValueEnum};
use clap_complete::Shell;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use penumbra::io::demo::DEMOS;
use penumbra::io::mode::Mode;
use penumbra::io::render_cli::{run_export, run_render, RenderOptions};
use penumbra::io::shadows_cli::{run, RunOptions, Source};
use penumbra::io::stab_json::run_stab;
use penumbra::num::Q;
use penumbra::shadow::{Progress, Stage};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Exact object-space shadow geometry: shadow edges, discontinuity meshes and their
/// arrangements, every decision an exact sign. Bad input: a message on stderr, exit code 2.
#[derive(Parser)]
#[command(name = "penumbra", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Exact point- and linear-light shadows of a scene file: DIR/report.json and SVGs
    /// (docs/report.md; nothing is written on bad input)
    Shadows {
        /// The scene file (docs/scene.md)
        scene: PathBuf,
        /// The directory to write
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        #[command(flatten)]
        run: RunArgs,
    },
    /// The built-in scenes of the paper's figures, each into DIR/NAME
    Demo {
        /// The directory to write
        #[arg(long, value_name = "DIR", default_value = "demo-out")]
        out: PathBuf,
        #[command(flatten)]
        run: RunArgs,
    },
    /// The scene through a pinhole camera as a PNG: each pixel's irradiance from the face of
    /// the exact mesh it shows (or, with --samples, by Monte Carlo); docs/cli.md
    Render {
        /// The scene file (docs/scene.md; its optional `camera`)
        scene: PathBuf,
        /// The PNG file to write
        #[arg(long, value_name = "FILE.png")]
        out: PathBuf,
        /// Override camera fields: `eye=X,Y,Z;look_at=X,Y,Z;up=X,Y,Z;fov_deg=F` (any of them)
        #[arg(long, value_name = "FIELDS")]
        camera: Option<String>,
        /// Image size in pixels
        #[arg(long, value_name = "WxH", default_value = "320x240", value_parser = size)]
        size: (u32, u32),
        /// Render by Monte Carlo with N light samples per light and pixel instead
        #[arg(long, value_name = "N", value_parser = positive)]
        samples: Option<usize>,
        /// Exposure: irradiance times it is white [default: 1 / the greatest irradiance]
        #[arg(long, value_name = "X", value_parser = exposure)]
        exposure: Option<f64>,
        /// Worker threads (default: all cores); the image does not depend on it
        #[arg(long, value_name = "N", value_parser = positive)]
        threads: Option<usize>,
    },
    /// The receivers' faces as a triangle mesh in ASCII PLY, with per-face irradiance and
    /// lights seen (docs/cli.md)
    Export {
        /// The scene file (docs/scene.md)
        scene: PathBuf,
        /// The PLY file to write
        #[arg(long, value_name = "FILE.ply")]
        out: PathBuf,
        /// Worker threads (default: all cores); the output does not depend on it
        #[arg(long, value_name = "N", value_parser = positive)]
        threads: Option<usize>,
    },
    /// Lines through four lines or segments (JSON in, JSON out)
    Stab {
        /// The JSON input (docs/cli.md)
        file: PathBuf,
    },
    /// Exact segment arrangement counts (JSON), optionally compared with CGAL's
    Arrange {
        /// The JSON input (docs/cli.md)
        file: PathBuf,
        /// Compare with a peer's arrangement
        #[arg(long, value_enum, value_name = "PEER")]
        compare: Option<Peer>,
    },
    /// Benchmarks
    Bench {
        #[command(subcommand)]
        which: Bench,
    },
    /// A shell completion script, on stdout (e.g. `penumbra completions bash >
    /// /etc/bash_completion.d/penumbra`)
    Completions {
        /// The shell
        shell: Shell,
    },
}

#[derive(Subcommand)]
enum Bench {
    /// Time and wrong results per arithmetic mode and scene family; the full run (no --quick,
    /// no --json) writes DIR/accuracy.md and accuracy.svg (feature proptest)
    Accuracy {
        /// A few cases per family
        #[arg(long)]
        quick: bool,
        /// Rows as JSON on stdout instead of the table
        #[arg(long)]
        json: bool,
        /// Cases per family
        #[arg(long, value_name = "N", value_parser = positive)]
        cases: Option<usize>,
        /// Only this family (repeatable)
        #[arg(long, value_name = "NAME")]
        family: Vec<String>,
        /// Where the report goes [default: docs/bench]
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// The public discontinuity-meshing benchmark as published: box-stack grids N = 1, 2, …
    /// under its sun (a distant area light), seconds per N with one thread and all threads,
    /// beside the published figures and the public mesher measured here
    BoxStack {
        /// Sides of the sun's polygon
        #[arg(long, default_value_t = 6, value_parser = sun_sides)]
        sides: usize,
        /// The largest grid step
        #[arg(long, value_name = "N", default_value_t = 3, value_parser = positive)]
        max_n: usize,
        /// The benchmark's mesh
        #[arg(
            long,
            value_name = "FILE",
            default_value = "../shared/testdata/discontinuitymesh/box-stack.obj"
        )]
        obj: PathBuf,
        /// One thread only (no second run on all cores)
        #[arg(long)]
        one_thread: bool,
        /// Rows as JSON on stdout instead of the table
        #[arg(long)]
        json: bool,
        /// Also write the plot of time against faces, DIR/sun-SIDES.svg
        #[arg(long, value_name = "DIR")]
        plot: Option<PathBuf>,
    },
}

fn sun_sides(s: &str) -> Result<usize, String> {
    match s.parse::<usize>() {
        Ok(n @ (6 | 12)) => Ok(n),
        _ => Err("the benchmark's sun has 6 or 12 sides".into()),
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum Peer {
    /// CGAL's Arrangement_2 (feature cgal)
    Cgal,
}

/// The options of a shadow computation.
#[derive(Args)]
struct RunArgs {
    /// Worker threads (default: all cores); the output does not depend on it
    #[arg(long, value_name = "N", value_parser = positive)]
    threads: Option<usize>,
    /// filtered (the default: f64 filters, exact fallback), exact, exact-rug or exact-num
    /// (always exact), f64 (uncertified)
    #[arg(long, value_name = "MODE", default_value = "filtered", value_parser = mode)]
    arithmetic: Mode,
    /// Record the stages' wall-clock times in the report (stats.time_ms)
    #[arg(long)]
    timings: bool,
}

impl RunArgs {
    /// The run's options, with a progress bar when stderr is a terminal (cleared when the
    /// returned bar is dropped).
    fn options(&self) -> (RunOptions, Option<Bar>) {
        let bar = Bar::on_terminal();
        let opts = RunOptions {
            threads: self.threads,
            mode: self.arithmetic,
            timings: self.timings,
            progress: bar.as_ref().map(Bar::progress),
        };
        (opts, bar)
    }
}

/// A progress bar on stderr, shown once a run has taken a second; the stage it names is the
/// latest begun (late reports of an earlier stage, from other threads, are ignored).
struct Bar {
    bar: ProgressBar,
    start: Instant,
    /// The stage shown and the most items seen done.
    state: Arc<Mutex<Option<(Stage, usize)>>>,
}

impl Bar {
    fn on_terminal() -> Option<Bar> {
        use std::io::IsTerminal;
        if !std::io::stderr().is_terminal() {
            return None;
        }
        let bar = ProgressBar::hidden();
        let style = ProgressStyle::with_template("{prefix:>28} [{bar:30}] {pos}/{len} {elapsed}")
            .expect("a valid template")
            .progress_chars("=> ");
        bar.set_style(style);
        Some(Bar {
            bar,
            start: Instant::now(),
            state: Arc::new(Mutex::new(None)),
        })
    }

    fn progress(&self) -> Progress {
        let (bar, start, state) = (self.bar.clone(), self.start, self.state.clone());
        Progress::new(move |stage, done, total| {
            let Ok(mut st) = state.lock() else { return };
            match *st {
                Some((s, _)) if s > stage => return,
                Some((s, seen)) if s == stage => {
                    if done <= seen {
                        return;
                    }
                    *st = Some((s, done));
                }
                _ => {
                    *st = Some((stage, done));
                    bar.set_prefix(stage.name());
                    bar.set_length(total as u64);
                }
            }
            bar.set_position(done as u64);
            if bar.is_hidden() && start.elapsed() >= Duration::from_secs(1) {
                bar.set_draw_target(ProgressDrawTarget::stderr());
            }
        })
    }
}

impl Drop for Bar {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}

fn positive(s: &str) -> Result<usize, String> {
    match s.parse::<usize>() {
        Ok(n) if n > 0 => Ok(n),
        Ok(_) => Err("must be at least 1".into()),
        Err(_) => Err(format!("not a number: {s:?}")),
    }
}

/// `WxH`, both from 1 to 16384.
fn size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("expected WxH, found {s:?}"))?;
    let side = |v: &str| match v.trim().parse::<u32>() {
        Ok(n) if (1..=16384).contains(&n) => Ok(n),
        _ => Err(format!("{v:?} is not a side from 1 to 16384")),
    };
    Ok((side(w)?, side(h)?))
}

fn exposure(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
        _ => Err(format!("not a positive finite number: {s:?}")),
    }
}

fn mode(s: &str) -> Result<Mode, String> {
    Mode::parse(s).map_err(|e| e.to_string())
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            // help and version on stdout (exit 0); usage errors on stderr, exit code 2
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    match cli.command {
        Command::Shadows { scene, out, run: r } => {
            let (opts, bar) = r.options();
            let result = run(Source::File(&scene), &out, &opts);
            drop(bar);
            match result {
                Ok(s) => say(&format!("penumbra: {s}, in {}\n", out.display())),
                Err(e) => fail(&format!("{}: {e}", scene.display())),
            }
        }
        Command::Demo { out, run: r } => {
            for d in DEMOS {
                let dir = out.join(d.name);
                let (opts, bar) = r.options();
                let result = run(Source::Json(d.json, Path::new(".")), &dir, &opts);
                drop(bar);
                match result {
                    Ok(s) => {
                        let line = format!(
                            "penumbra demo {}: {s}, in {} — {}\n",
                            d.name,
                            dir.display(),
                            d.about
                        );
                        if say(&line) != ExitCode::SUCCESS {
                            return ExitCode::from(2);
                        }
                    }
                    Err(e) => return fail(&format!("demo {}: {e}", d.name)),
                }
            }
            ExitCode::SUCCESS
        }
        Command::Render {
            scene,
            out,
            camera,
            size,
            samples,
            exposure,
            threads,
        } => {
            let bar = Bar::on_terminal();
            let opts = RenderOptions {
                size,
                samples,
                threads,
                camera,
                exposure,
                progress: bar.as_ref().map(Bar::progress),
            };
            let result = run_render(&scene, &out, &opts);
            drop(bar);
            match result {
                Ok(s) => say(&format!("penumbra: {s}, in {}\n", out.display())),
                Err(e) => fail(&format!("{}: {e}", scene.display())),
            }
        }
        Command::Export {
            scene,
            out,
            threads,
        } => {
            let bar = Bar::on_terminal();
            let result = run_export(&scene, &out, threads, bar.as_ref().map(Bar::progress));
            drop(bar);
            match result {
                Ok(s) => say(&format!("penumbra: {s}, in {}\n", out.display())),
                Err(e) => fail(&format!("{}: {e}", scene.display())),
            }
        }
        Command::Stab { file } => stab(&file),
        Command::Arrange { file, compare } => arrange(&file, compare),
        Command::Bench {
            which:
                Bench::Accuracy {
                    quick,
                    json,
                    cases,
                    family,
                    out,
                },
        } => bench_accuracy(quick, json, cases, family, out),
        Command::Bench {
            which:
                Bench::BoxStack {
                    sides,
                    max_n,
                    obj,
                    one_thread,
                    json,
                    plot,
                },
        } => bench_box_stack(sides, max_n, &obj, !one_thread, json, plot),
        Command::Completions { shell } => {
            let mut script = Vec::new();
            clap_complete::generate(shell, &mut Cli::command(), "penumbra", &mut script);
            say(&String::from_utf8_lossy(&script))
        }
    }
}

fn bench_box_stack(
    sides: usize,
    max_n: usize,
    obj: &Path,
    all: bool,
    json: bool,
    plot: Option<PathBuf>,
) -> ExitCode {
    use penumbra::io::box_stack;
    let text = match read_text(obj) {
        Ok(t) => t,
        Err(code) => return code,
    };
    let tty = std::io::IsTerminal::is_terminal(&std::io::stderr());
    let rows = box_stack::run(&text, sides, max_n, all, |r| {
        if tty {
            eprintln!(
                "N = {}: {} faces, {:.2} s",
                r.n, r.faces, r.seconds_one_thread
            );
        }
    });
    if let (Ok(rows), Some(dir)) = (&rows, &plot) {
        let file = dir.join(format!("sun-{sides}.svg"));
        if let Err(e) = std::fs::write(&file, box_stack::plot_svg(rows, sides)) {
            return fail(&format!("cannot write {}: {e}", file.display()));
        }
    }
    match rows {
        Ok(rows) if json => {
            say(&(serde_json::to_string_pretty(&rows).expect("serializable") + "\n"))
        }
        Ok(rows) => say(&box_stack::table(&rows, sides)),
        Err(e) => fail(&format!("bench box-stack: {e}")),
    }
}

fn stab(file: &Path) -> ExitCode {
    match read_text(file) {
        Ok(text) => print_json(file, run_stab::<Q>(&text)),
        Err(code) => code,
    }
}

/// The UTF-8 text of `file`, or the exit code of the message printed.
fn read_text(file: &Path) -> Result<String, ExitCode> {
    let f = file.display();
    let bytes = std::fs::read(file).map_err(|e| fail(&format!("cannot read {f}: {e}")))?;
    String::from_utf8(bytes).map_err(|_| fail(&format!("{f}: not UTF-8 text")))
}

/// Prints a command's JSON result, or its error (exit code 2).
fn print_json<E: std::fmt::Display>(file: &Path, r: Result<serde_json::Value, E>) -> ExitCode {
    match r {
        Ok(v) => say(&(serde_json::to_string_pretty(&v).expect("serializable") + "\n")),
        Err(e) => fail(&format!("{}: {e}", file.display())),
    }
}

fn arrange(file: &Path, compare: Option<Peer>) -> ExitCode {
    use penumbra::io::arrange_json::{run_arrange, CompareWith};
    let cmp = compare.map(|Peer::Cgal| CompareWith::Cgal);
    match read_text(file) {
        Ok(text) => print_json(file, run_arrange(&text, cmp)),
        Err(code) => code,
    }
}

/// Writes `text` to stdout. A closed pipe (`penumbra … | head`) ends the output quietly;
/// another write error is reported (exit code 2) instead of a panic.
fn say(text: &str) -> ExitCode {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => fail(&format!("cannot write the output: {e}")),
    }
}

fn fail(msg: &str) -> ExitCode {
    eprintln!("penumbra: {msg}");
    ExitCode::from(2)
}

#[cfg(feature = "proptest")]
fn bench_accuracy(
    quick: bool,
    json: bool,
    cases: Option<usize>,
    families: Vec<String>,
    out: Option<PathBuf>,
) -> ExitCode {
    use penumbra::io::accuracy::{self, AccuracyOptions};
    let mut opts = AccuracyOptions::full();
    if quick {
        opts = AccuracyOptions::quick();
    }
    if let Some(n) = cases {
        opts.cases = n;
    }
    if !families.is_empty() {
        opts.families = Some(families);
    }
    // Plain f64 decisions may trip internal assertions; the pipeline turns those into errors
    // of the f64 mode (counted in the table). Their panic messages are noise here.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !penumbra::num::filter::plain_f64() {
            default_hook(info);
        }
    }));
    let rows = match accuracy::run(&opts) {
        Ok(r) => r,
        Err(e) => return fail(&format!("bench accuracy: {e}")),
    };
    let text = if json {
        serde_json::to_string_pretty(&accuracy::rows_json(&rows)).expect("serializable") + "\n"
    } else {
        accuracy::table(&rows)
    };
    if say(&text) != ExitCode::SUCCESS {
        return ExitCode::from(2);
    }
    if !quick && !json || out.is_some() {
        let dir = out.unwrap_or_else(|| PathBuf::from("docs/bench"));
        match accuracy::write_report(&dir, &rows, &opts) {
            Ok(files) => {
                for f in files {
                    eprintln!("penumbra: wrote {}", f.display());
                }
            }
            Err(e) => return fail(&format!("bench accuracy: {}: {e}", dir.display())),
        }
    }
    ExitCode::SUCCESS
}

#[cfg(not(feature = "proptest"))]
fn bench_accuracy(
    _: bool,
    _: bool,
    _: Option<usize>,
    _: Vec<String>,
    _: Option<PathBuf>,
) -> ExitCode {
    fail("bench accuracy needs the scene generators: build with --features proptest")
}
