//! The `penumbra` command-line tool.
#![forbid(unsafe_code)]

use penumbra::io::demo::DEMOS;
use penumbra::io::mode::Mode;
use penumbra::io::shadows_cli::{run, RunOptions, Source};
use penumbra::io::stab_json::run_stab;
use penumbra::num::Q;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const USAGE: &str = "usage:
  penumbra shadows SCENE --out DIR [--threads N] [--timings] [--arithmetic MODE]
                                 exact point- and linear-light shadows: DIR/report.json and SVGs
                                 (MODE: filtered, the default; exact, exact-rug or exact-num,
                                 always exact; f64, uncertified)
  penumbra demo [--out DIR]      the built-in scenes of the paper's figures (default DIR: demo-out)
  penumbra stab FILE             lines through four lines or segments (JSON in, JSON out)
  penumbra arrange FILE [--compare cgal]
                                 exact segment arrangement counts (JSON), optionally vs CGAL
  penumbra bench accuracy [--quick] [--json] [--cases N] [--family NAME]... [--out DIR]
                                 time and wrong results per arithmetic mode and scene family;
                                 the full run (no --quick, no --json) writes DIR (default
                                 docs/bench)/accuracy.md and accuracy.svg (feature proptest)
  penumbra --help";

struct Flags {
    out: Option<PathBuf>,
    threads: Option<usize>,
    mode: Mode,
    timings: bool,
    rest: Vec<String>,
}

fn flags(args: &[String]) -> Result<Flags, String> {
    let mut f = Flags {
        out: None,
        threads: None,
        mode: Mode::Filtered,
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
            "--arithmetic" => {
                let m = it
                    .next()
                    .ok_or("--arithmetic needs f64, filtered, exact, exact-rug or exact-num")?;
                f.mode = Mode::parse(m).map_err(|e| format!("--arithmetic: {e}"))?;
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
            let opts = RunOptions {
                threads: f.threads,
                mode: f.mode,
                timings: f.timings,
            };
            match run(Source::File(Path::new(scene)), out, &opts) {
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
            let opts = RunOptions {
                threads: f.threads,
                mode: f.mode,
                timings: f.timings,
            };
            for d in DEMOS {
                let dir = out.join(d.name);
                match run(Source::Json(d.json, Path::new(".")), &dir, &opts) {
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
        "bench" if args.get(1).map(String::as_str) == Some("accuracy") => {
            bench_accuracy(&args[2..])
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

#[cfg(feature = "proptest")]
fn bench_accuracy(args: &[String]) -> ExitCode {
    use penumbra::io::accuracy::{self, AccuracyOptions};
    let mut opts = AccuracyOptions::full();
    let (mut quick, mut json, mut out, mut cases, mut families) =
        (false, false, None, None, Vec::new());
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => quick = true,
            "--json" => json = true,
            "--out" => match it.next() {
                Some(d) => out = Some(PathBuf::from(d)),
                None => return fail("--out needs a directory"),
            },
            "--cases" => match it.next().map(|n| n.parse::<usize>()) {
                Some(Ok(n)) if n > 0 => cases = Some(n),
                _ => return fail("--cases needs a positive number"),
            },
            "--family" => match it.next() {
                Some(f) => families.push(f.clone()),
                None => return fail("--family needs a name"),
            },
            s => return fail(&format!("bench accuracy: unknown argument {s:?}\n{USAGE}")),
        }
    }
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
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(&accuracy::rows_json(&rows)).expect("serializable")
        );
    } else {
        print!("{}", accuracy::table(&rows));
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
fn bench_accuracy(_: &[String]) -> ExitCode {
    fail("bench accuracy needs the scene generators: build with --features proptest")
}
