//! The `penumbra` command-line tool.
#![forbid(unsafe_code)]

use penumbra::io::demo::DEMOS;
use penumbra::io::shadows_cli::{run_file, run_scene};
use penumbra::io::stab_json::run_stab;
use penumbra::num::Q;
use penumbra::scene::Scene;
use penumbra::shadow::Options;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const USAGE: &str = "usage:
  penumbra shadows SCENE --out DIR [--threads N] [--timings]
                                 exact point-light shadows: DIR/report.json and SVG pictures
  penumbra demo [--out DIR]      the built-in scenes of the paper's figures (default DIR: demo-out)
  penumbra stab FILE             lines through four lines or segments (JSON in, JSON out)
  penumbra arrange FILE [--compare cgal]
                                 exact segment arrangement counts (JSON), optionally vs CGAL
  penumbra --help";

struct Flags {
    out: Option<PathBuf>,
    threads: Option<usize>,
    timings: bool,
    rest: Vec<String>,
}

fn flags(args: &[String]) -> Result<Flags, String> {
    let mut f = Flags {
        out: None,
        threads: None,
        timings: false,
        rest: Vec::new(),
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--out" => f.out = Some(PathBuf::from(it.next().ok_or("--out needs a directory")?)),
            "--threads" => {
                let n = it.next().ok_or("--threads needs a number")?;
                let n: usize = n
                    .parse()
                    .map_err(|_| format!("--threads: not a number: {n:?}"))?;
                if n == 0 {
                    return Err("--threads must be at least 1".into());
                }
                f.threads = Some(n);
            }
            "--timings" => f.timings = true,
            s if s.starts_with("--") => return Err(format!("unknown option {s}\n{USAGE}")),
            _ => f.rest.push(a.clone()),
        }
    }
    Ok(f)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(cmd) = args.first() else {
        return fail(USAGE);
    };
    match cmd.as_str() {
        "stab" if args.len() == 2 => stab(&args[1]),
        "arrange" => arrange(&args[1..]),
        "shadows" => {
            let f = match flags(&args[1..]) {
                Ok(f) => f,
                Err(m) => return fail(&m),
            };
            let (Some(out), [scene]) = (&f.out, f.rest.as_slice()) else {
                return fail(USAGE);
            };
            let opts = Options { threads: f.threads };
            match run_file(Path::new(scene), out, &opts, f.timings) {
                Ok(s) => {
                    println!("penumbra: {s}, in {}", out.display());
                    ExitCode::SUCCESS
                }
                Err(e) => fail(&format!("{scene}: {e}")),
            }
        }
        "demo" => {
            let f = match flags(&args[1..]) {
                Ok(f) => f,
                Err(m) => return fail(&m),
            };
            if !f.rest.is_empty() {
                return fail(USAGE);
            }
            let out = f.out.unwrap_or_else(|| PathBuf::from("demo-out"));
            let opts = Options { threads: f.threads };
            for d in DEMOS {
                let scene = match Scene::from_json_str(d.json, Path::new(".")) {
                    Ok(s) => s,
                    Err(e) => return fail(&format!("demo {}: {e}", d.name)),
                };
                let dir = out.join(d.name);
                match run_scene(&scene, &dir, &opts, f.timings) {
                    Ok(s) => println!(
                        "penumbra demo {}: {s}, in {} — {}",
                        d.name,
                        dir.display(),
                        d.about
                    ),
                    Err(e) => return fail(&format!("demo {}: {e}", d.name)),
                }
            }
            ExitCode::SUCCESS
        }
        "--help" | "-h" if args.len() == 1 => {
            println!("{USAGE}");
            ExitCode::SUCCESS
        }
        _ => fail(USAGE),
    }
}

fn stab(file: &str) -> ExitCode {
    match read_text(file) {
        Ok(text) => print_json(file, run_stab::<Q>(&text)),
        Err(code) => code,
    }
}

/// The UTF-8 text of `file`, or the exit code of the message printed.
fn read_text(file: &str) -> Result<String, ExitCode> {
    let bytes = std::fs::read(file).map_err(|e| fail(&format!("cannot read {file}: {e}")))?;
    String::from_utf8(bytes).map_err(|_| fail(&format!("{file}: not UTF-8 text")))
}

/// Prints a command's JSON result, or its error (exit code 2).
fn print_json<E: std::fmt::Display>(file: &str, r: Result<serde_json::Value, E>) -> ExitCode {
    match r {
        Ok(v) => {
            println!(
                "{}",
                serde_json::to_string_pretty(&v).expect("serializable")
            );
            ExitCode::SUCCESS
        }
        Err(e) => fail(&format!("{file}: {e}")),
    }
}

fn arrange(args: &[String]) -> ExitCode {
    use penumbra::io::arrange_json::{run_arrange, CompareWith};
    let (file, cmp) = match args {
        [f] => (f, None),
        [f, c, w] | [c, w, f] if c == "--compare" && w == "cgal" => (f, Some(CompareWith::Cgal)),
        _ => return fail(USAGE),
    };
    match read_text(file) {
        Ok(text) => print_json(file, run_arrange(&text, cmp)),
        Err(code) => code,
    }
}

fn fail(msg: &str) -> ExitCode {
    eprintln!("penumbra: {msg}");
    ExitCode::from(2)
}
