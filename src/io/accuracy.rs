//! `penumbra bench accuracy` (feature `proptest`): what exactness costs in time, and what
//! plain floating point gets wrong, family by family.
//!
//! For each scene family of [`crate::generators`] (and the four-segment regulus family of the
//! kernel), a fixed seeded set of cases is computed in every [`Arithmetic`] mode: the always
//! exact mode first — its result is the reference —, then the filtered default, then plain
//! f64. A case is *wrong* in a mode when its result differs from the reference at all: an
//! error, different shadow edges (a receiver's `shadow_edges` in `report.json`), a different
//! receiver arrangement or faces (topology), or anything else in the report except the
//! statistics. Only the pipeline calls are timed, one thread each, cases one after another.
//!
//! Constructions are exact rationals in every mode (see [`Arithmetic`]): the f64 row measures
//! uncertified *decisions*, not a floating-point geometry library.
//!
//! ```
//! use penumbra::io::accuracy::{run, AccuracyOptions};
//! let rows = run(&AccuracyOptions { cases: 1, families: Some(vec!["regulus".into()]) }).unwrap();
//! assert_eq!(rows.len(), 3); // one per mode
//! assert!(rows.iter().all(|r| r.family == "regulus" && r.cases == 1));
//! assert!(rows.iter().filter(|r| r.mode != "f64").all(|r| r.wrong == 0));
//! ```

use crate::generators::{self, regulus_segments};
use crate::io::report::report;
use crate::kernel::stab_segments;
use crate::num::filter::{self, Arithmetic};
use crate::num::{BACKEND, Q};
use crate::scene::Scene;
use crate::shadow::{scene_shadows, Options};
use proptest::strategy::{BoxedStrategy, Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use serde_json::{json, Value};
use std::time::Instant;

/// One family of the benchmark.
pub struct Family {
    /// Its name in the report.
    pub name: &'static str,
    /// What it is made of.
    pub about: &'static str,
    cases: CaseKind,
}

#[derive(Clone, Copy)]
enum CaseKind {
    Scenes(fn() -> BoxedStrategy<Scene>),
    Regulus,
}

/// The families, in report order.
pub const FAMILIES: &[Family] = &[
    Family {
        name: "grid-boxes",
        about: "lattice boxes touching on the floor, lattice point lights",
        cases: CaseKind::Scenes(|| generators::grid_boxes().boxed()),
    },
    Family {
        name: "stacked-boxes",
        about: "columns of boxes face to face",
        cases: CaseKind::Scenes(|| generators::stacked_boxes().boxed()),
    },
    Family {
        name: "touching-laminae",
        about: "coplanar and touching rectangles",
        cases: CaseKind::Scenes(|| generators::touching_laminae().boxed()),
    },
    Family {
        name: "degenerate-lights",
        about: "point lights at vertices, on edges, in polygon planes",
        cases: CaseKind::Scenes(|| generators::degenerate_lights().boxed()),
    },
    Family {
        name: "decimal-boxes",
        about: "grid-boxes scaled by 1/10: decimal coordinates that are not doubles",
        cases: CaseKind::Scenes(|| generators::decimal_boxes().boxed()),
    },
    Family {
        name: "linear-lights",
        about: "linear lights along, above and across box edges",
        cases: CaseKind::Scenes(|| generators::linear_lights().boxed()),
    },
    Family {
        name: "generic",
        about: "random boxes and a triangle at coordinates n/97, generic lights",
        cases: CaseKind::Scenes(|| generators::generic_scene().boxed()),
    },
    Family {
        name: "regulus",
        about: "four segments on one regulus: lines through four segments (kernel)",
        cases: CaseKind::Regulus,
    },
];

/// What to run.
#[derive(Clone, Debug)]
pub struct AccuracyOptions {
    /// Cases per family.
    pub cases: usize,
    /// Only these families (by name); `None`: all.
    pub families: Option<Vec<String>>,
}

impl AccuracyOptions {
    /// `--quick`: 8 cases per family (a few seconds, release build; well under a minute in a
    /// debug build).
    pub fn quick() -> Self {
        AccuracyOptions {
            cases: 8,
            families: None,
        }
    }
    /// The full run: 40 cases per family.
    pub fn full() -> Self {
        AccuracyOptions {
            cases: 40,
            families: None,
        }
    }
}

/// Results of one family in one mode.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// The family's name.
    pub family: &'static str,
    /// `"f64"`, `"filtered"` or `"exact-rug"` / `"exact-num"` (the build's backend).
    pub mode: String,
    /// The exact backend of the build (`"rug"` or `"num"`): the filtered mode's fallback.
    pub backend: &'static str,
    /// Cases run.
    pub cases: usize,
    /// Cases whose result differs from the exact one in any way (errors included).
    pub wrong: usize,
    /// Cases that returned an error (f64: inconsistent decisions).
    pub errors: usize,
    /// Cases whose shadow edges differ (missing, extra or moved).
    pub wrong_edges: usize,
    /// Cases whose receiver arrangements or faces differ.
    pub wrong_topology: usize,
    /// Time in the computation, summed over the cases.
    pub seconds: f64,
    /// Decisions of the counted predicates over the cases that returned:
    /// `[filtered, exact, unchecked f64]`.
    pub decisions: [u64; 3],
}

/// Errors of the benchmark itself (not of a mode: those are counted).
#[derive(Debug)]
pub enum AccuracyError {
    /// A family name that is not in [`FAMILIES`].
    UnknownFamily(String),
    /// The reference computation (always exact) failed: a bug, reported.
    Reference {
        /// The family.
        family: &'static str,
        /// The case number.
        case: usize,
        /// The error.
        message: String,
    },
    /// The family's generator found no valid case.
    NoCases(&'static str),
}

impl std::fmt::Display for AccuracyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AccuracyError::UnknownFamily(n) => {
                let names: Vec<&str> = FAMILIES.iter().map(|f| f.name).collect();
                write!(f, "unknown family {n:?} (families: {})", names.join(", "))
            }
            AccuracyError::Reference {
                family,
                case,
                message,
            } => write!(
                f,
                "{family} case {case}: the exact computation failed: {message}"
            ),
            AccuracyError::NoCases(n) => write!(f, "{n}: the generator produced no valid case"),
        }
    }
}

impl std::error::Error for AccuracyError {}

/// The modes in run order: the reference first.
const MODES: [Arithmetic; 3] = [Arithmetic::Exact, Arithmetic::Filtered, Arithmetic::F64];

fn mode_name(m: Arithmetic) -> String {
    match m {
        Arithmetic::Exact => format!("exact-{BACKEND}"),
        _ => m.name().to_string(),
    }
}

/// One case's outcome in one mode, reduced to what is compared.
#[derive(PartialEq)]
enum Outcome {
    Error,
    /// (shadow edges, topology, everything else).
    Done(Box<[Value; 3]>),
}

/// The seeded generator of a family (the seed is the family's name).
fn runner(name: &str) -> TestRunner {
    let mut seed = [0u8; 32];
    for (i, b) in name.bytes().enumerate() {
        seed[i % 32] ^= b;
    }
    TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &seed),
    )
}

/// Draws `n` cases of a strategy (rejections retried, bounded).
fn draw<T: std::fmt::Debug>(
    strategy: &BoxedStrategy<T>,
    runner: &mut TestRunner,
    n: usize,
) -> Vec<T> {
    let mut out = Vec::with_capacity(n);
    let mut tries = 0;
    while out.len() < n && tries < 50 * n {
        tries += 1;
        if let Ok(tree) = strategy.new_tree(runner) {
            out.push(tree.current());
        }
    }
    out
}

/// The report of a scene's shadows split into (shadow edges, topology, the rest), statistics
/// and search counters removed.
fn split_report(scene: &Scene, s: &crate::shadow::Shadows) -> (Value, Value, Value) {
    let mut rep = report(scene, s, false);
    let mut edges = Vec::new();
    let mut topology = Vec::new();
    if let Some(rs) = rep["receivers"].as_array_mut() {
        for r in rs {
            if let Some(o) = r.as_object_mut() {
                edges.push(o.remove("shadow_edges").unwrap_or(Value::Null));
                topology.push(json!([
                    o.remove("arrangement").unwrap_or(Value::Null),
                    o.remove("faces").unwrap_or(Value::Null)
                ]));
            }
        }
    }
    if let Some(o) = rep.as_object_mut() {
        o.remove("stats");
        o.remove("boundary_tolerance");
    }
    if let Some(ls) = rep["lights"].as_array_mut() {
        for l in ls {
            if let Some(o) = l.as_object_mut() {
                o.remove("search");
            }
        }
    }
    (Value::Array(edges), Value::Array(topology), rep)
}

/// Decisions of the counted predicates: `[filtered, exact, unchecked f64]`.
type Decisions = [u64; 3];

fn decisions(st: &filter::Stats) -> Decisions {
    let sum = |f: fn(&filter::Stats, filter::Pred) -> u64| {
        filter::Pred::ALL.iter().map(|p| f(st, *p)).sum::<u64>()
    };
    [
        sum(filter::Stats::filtered),
        sum(filter::Stats::exact),
        sum(filter::Stats::unchecked),
    ]
}

fn scene_case(scene: &Scene, mode: Arithmetic) -> (Outcome, f64, Decisions) {
    let opts = Options {
        threads: Some(1),
        arithmetic: mode,
    };
    let t = Instant::now();
    let r = scene_shadows(scene, &opts);
    let secs = t.elapsed().as_secs_f64();
    match r {
        Ok(s) => {
            let (e, t, rest) = split_report(scene, &s);
            (
                Outcome::Done(Box::new([e, t, rest])),
                secs,
                decisions(&s.stats),
            )
        }
        Err(_) => (Outcome::Error, secs, [0; 3]),
    }
}

fn regulus_case(segs: &[crate::kernel::Segment<Q>], mode: Arithmetic) -> (Outcome, f64, Decisions) {
    filter::take();
    let t = Instant::now();
    let r = filter::with_arithmetic(mode, || stab_segments(segs));
    let secs = t.elapsed().as_secs_f64();
    let d = decisions(&filter::take());
    let out = match r {
        Ok(x) => Outcome::Done(Box::new([
            json!(format!("{x:?}")),
            Value::Null,
            Value::Null,
        ])),
        Err(_) => Outcome::Error,
    };
    (out, secs, d)
}

/// Runs the benchmark.
pub fn run(opts: &AccuracyOptions) -> Result<Vec<Row>, AccuracyError> {
    let families: Vec<&Family> = match &opts.families {
        None => FAMILIES.iter().collect(),
        Some(names) => names
            .iter()
            .map(|n| {
                FAMILIES
                    .iter()
                    .find(|f| f.name == n)
                    .ok_or_else(|| AccuracyError::UnknownFamily(n.clone()))
            })
            .collect::<Result<_, _>>()?,
    };
    let mut rows = Vec::new();
    for fam in families {
        let mut rn = runner(fam.name);
        let results: Vec<Vec<(Outcome, f64, Decisions)>> = match fam.cases {
            CaseKind::Scenes(strategy) => {
                let scenes = draw(&strategy(), &mut rn, opts.cases);
                scenes
                    .iter()
                    .map(|s| MODES.iter().map(|&m| scene_case(s, m)).collect())
                    .collect()
            }
            CaseKind::Regulus => {
                let cases = draw(&regulus_segments().boxed(), &mut rn, opts.cases);
                cases
                    .iter()
                    .map(|s| MODES.iter().map(|&m| regulus_case(s, m)).collect())
                    .collect()
            }
        };
        if results.is_empty() && opts.cases > 0 {
            return Err(AccuracyError::NoCases(fam.name));
        }
        for (case, r) in results.iter().enumerate() {
            if r[0].0 == Outcome::Error {
                return Err(AccuracyError::Reference {
                    family: fam.name,
                    case,
                    message: "error in exact mode".into(),
                });
            }
        }
        for (k, &mode) in MODES.iter().enumerate() {
            let mut row = Row {
                family: fam.name,
                mode: mode_name(mode),
                backend: BACKEND,
                cases: results.len(),
                wrong: 0,
                errors: 0,
                wrong_edges: 0,
                wrong_topology: 0,
                seconds: 0.0,
                decisions: [0; 3],
            };
            for r in &results {
                let (reference, (out, secs, d)) = (&r[0].0, &r[k]);
                row.seconds += secs;
                for i in 0..3 {
                    row.decisions[i] += d[i];
                }
                match (reference, out) {
                    (_, Outcome::Error) => {
                        row.errors += 1;
                        row.wrong += 1;
                    }
                    (Outcome::Done(r0), Outcome::Done(r)) => {
                        let [e0, t0, x0] = &**r0;
                        let [e, t, x] = &**r;
                        let de = e != e0;
                        let dt = t != t0;
                        row.wrong_edges += de as usize;
                        row.wrong_topology += dt as usize;
                        row.wrong += (de || dt || x != x0) as usize;
                    }
                    (Outcome::Error, _) => unreachable!("reference errors returned above"),
                }
            }
            rows.push(row);
        }
    }
    Ok(rows)
}

/// The rows as the JSON array of `--json`.
pub fn rows_json(rows: &[Row]) -> Value {
    Value::Array(
        rows.iter()
            .map(|r| {
                json!({
                    "family": r.family,
                    "mode": r.mode,
                    "backend": r.backend,
                    "cases": r.cases,
                    "wrong": r.wrong,
                    "errors": r.errors,
                    "wrong_edges": r.wrong_edges,
                    "wrong_topology": r.wrong_topology,
                    "seconds": r.seconds,
                    "decisions": {"filtered": r.decisions[0], "exact": r.decisions[1],
                                  "unchecked": r.decisions[2]},
                })
            })
            .collect(),
    )
}

/// A plain-text table of the rows.
pub fn table(rows: &[Row]) -> String {
    let mut s = format!(
        "{:<18} {:<10} {:>5} {:>6} {:>6} {:>6} {:>8} {:>10}\n",
        "family", "mode", "cases", "wrong", "errors", "edges", "topology", "seconds"
    );
    for r in rows {
        s += &format!(
            "{:<18} {:<10} {:>5} {:>6} {:>6} {:>6} {:>8} {:>10.3}\n",
            r.family,
            r.mode,
            r.cases,
            r.wrong,
            r.errors,
            r.wrong_edges,
            r.wrong_topology,
            r.seconds
        );
    }
    s
}

/// A row read back from an `accuracy-BACKEND.json` file (either build's).
struct Stored {
    family: String,
    mode: String,
    backend: String,
    cases: f64,
    wrong: f64,
    errors: f64,
    wrong_edges: f64,
    wrong_topology: f64,
    seconds: f64,
    /// `"filtered / exact / unchecked"` decision counts.
    decisions: String,
}

fn stored(v: &Value) -> Option<Stored> {
    let s = |k: &str| v[k].as_str().map(str::to_string);
    let n = |k: &str| v[k].as_f64();
    Some(Stored {
        family: s("family")?,
        mode: s("mode")?,
        backend: s("backend")?,
        cases: n("cases")?,
        wrong: n("wrong")?,
        errors: n("errors")?,
        wrong_edges: n("wrong_edges")?,
        wrong_topology: n("wrong_topology")?,
        seconds: n("seconds")?,
        decisions: ["filtered", "exact", "unchecked"]
            .map(|k| v["decisions"][k].as_u64().unwrap_or(0).to_string())
            .join(" / "),
    })
}

/// Writes `accuracy-BACKEND.json` (this build's rows) into `dir`, then `accuracy.md` and
/// `accuracy.svg` from every `accuracy-*.json` there — so running the full benchmark in the
/// default build (rug) and in the num build (`--no-default-features --features
/// num,proptest`) gives all four modes: f64, filtered, exact-rug, exact-num. Returns the files
/// written.
pub fn write_report(
    dir: &std::path::Path,
    rows: &[Row],
    opts: &AccuracyOptions,
) -> std::io::Result<Vec<std::path::PathBuf>> {
    std::fs::create_dir_all(dir)?;
    let own = dir.join(format!("accuracy-{BACKEND}.json"));
    let doc = json!({"cases_per_family": opts.cases, "rows": rows_json(rows)});
    std::fs::write(
        &own,
        serde_json::to_string_pretty(&doc).expect("serializable") + "\n",
    )?;
    let mut all: Vec<Stored> = Vec::new();
    for b in ["rug", "num"] {
        let p = dir.join(format!("accuracy-{b}.json"));
        let Ok(text) = std::fs::read_to_string(&p) else {
            continue;
        };
        let v: Value = serde_json::from_str(&text)
            .map_err(|e| std::io::Error::new(std::io::ErrorKind::InvalidData, e))?;
        all.extend(
            v["rows"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(stored),
        );
    }
    let md = dir.join("accuracy.md");
    std::fs::write(&md, markdown(&all))?;
    let svg = dir.join("accuracy.svg");
    std::fs::write(&svg, plot(&all))?;
    Ok(vec![own, md, svg])
}

/// The plot's series: f64 and filtered from the rug build when there is one, and both exact
/// backends.
fn series_of(all: &[Stored]) -> Vec<(String, String)> {
    let base = if all.iter().any(|r| r.backend == "rug") {
        "rug"
    } else {
        "num"
    };
    let mut s = vec![
        ("f64".to_string(), base.to_string()),
        ("filtered".to_string(), base.to_string()),
    ];
    for b in ["rug", "num"] {
        if all.iter().any(|r| r.backend == b) {
            s.push((format!("exact-{b}"), b.to_string()));
        }
    }
    s
}

fn families_of(all: &[Stored]) -> Vec<String> {
    let mut f: Vec<String> = Vec::new();
    for r in all {
        if !f.contains(&r.family) {
            f.push(r.family.clone());
        }
    }
    f
}

fn find<'a>(all: &'a [Stored], family: &str, mode: &str, backend: &str) -> Option<&'a Stored> {
    all.iter()
        .find(|r| r.family == family && r.mode == mode && r.backend == backend)
}

fn ms_per_case(r: &Stored) -> f64 {
    1e3 * r.seconds / r.cases.max(1.0)
}

fn plot(all: &[Stored]) -> String {
    let series = series_of(all);
    let families = families_of(all);
    let values = |f: &dyn Fn(&Stored) -> f64| -> Vec<Vec<Option<f64>>> {
        families
            .iter()
            .map(|fam| {
                series
                    .iter()
                    .map(|(m, b)| find(all, fam, m, b).map(f))
                    .collect()
            })
            .collect()
    };
    let panels = [
        crate::render::Panel {
            title: "milliseconds per case (log scale)",
            log: true,
            values: values(&ms_per_case),
        },
        crate::render::Panel {
            title: "wrong results (differ from exact, errors included)",
            log: false,
            values: values(&|r: &Stored| r.wrong),
        },
    ];
    let g: Vec<&str> = families.iter().map(String::as_str).collect();
    let names: Vec<String> = series.iter().map(|(m, _)| m.clone()).collect();
    let s: Vec<&str> = names.iter().map(String::as_str).collect();
    crate::render::bar_chart(&g, &s, &panels)
}

fn markdown(all: &[Stored]) -> String {
    let mut s = String::from(
        "# What accuracy costs: arithmetic modes on degenerate scene families\n\n\
         Written by `penumbra bench accuracy` (the full run; see `docs/cli.md`): every family of\n\
         `penumbra::generators` plus the kernel's regulus family, a fixed seeded set of cases\n\
         each, computed in every arithmetic mode, one thread, release build. A case is *wrong*\n\
         when anything in its result differs from the always-exact result: an error, different\n\
         shadow edges, a different receiver arrangement (topology), or any other part of\n\
         `report.json` except statistics. Constructions are exact rationals in every mode; the\n\
         modes differ in how the predicates decide signs (`Arithmetic` in `num::filter`).\n\
         Regenerate with `cargo run --release -- bench accuracy` and, for the pure-Rust\n\
         backend, `cargo run --release --no-default-features --features num,proptest -- bench\n\
         accuracy`.\n\n![time and wrong results per mode](accuracy.svg)\n\n\
         Reading the times: every mode *constructs* exactly (intersection points, projections,\n\
         transversals, conics are rationals or surds in all of them), so the differences between\n\
         modes are the decisions' share of the work only. Per predicate, certainty costs far more\n\
         where the filter fails (`kernel.md`: filtered orient3d about 10× plain f64 on\n\
         near-degenerate inputs, 1.3–1.5× on random ones); here most\n\
         decisions are filtered, and exact constructions dominate the time of every mode. The\n\
         f64 mode is the uncertified decisions over the same exact constructions, not a\n\
         floating-point geometry library; its errors are inconsistencies the pipeline detected\n\
         (an invariant failed or a division by an exact zero was refused), its other wrong\n\
         results are silent. The last column counts the predicates' decisions (filtered,\n\
         exact fallbacks, unchecked f64) over the cases that returned.\n\n",
    );
    s += &summary(all);
    for b in ["rug", "num"] {
        let rows: Vec<&Stored> = all.iter().filter(|r| r.backend == b).collect();
        if rows.is_empty() {
            continue;
        }
        s += &format!(
            "\n## Build with backend `{b}`\n\n\
             | family | mode | cases | wrong | errors | wrong edges | wrong topology | ms per case | × filtered | decisions filtered / exact / f64 |\n\
             |---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n"
        );
        for r in rows {
            let base = find(all, &r.family, "filtered", b).map(ms_per_case);
            let ratio = base
                .filter(|x| *x > 0.0)
                .map(|x| format!("{:.2}", ms_per_case(r) / x))
                .unwrap_or_default();
            s += &format!(
                "| {} | {} | {} | {} | {} | {} | {} | {:.2} | {} | {} |\n",
                r.family,
                r.mode,
                r.cases,
                r.wrong,
                r.errors,
                r.wrong_edges,
                r.wrong_topology,
                ms_per_case(r),
                ratio,
                r.decisions
            );
        }
    }
    s
}

/// The shape of the results in sentences computed from the numbers.
fn summary(all: &[Stored]) -> String {
    let families = families_of(all);
    let total = |mode: &str, b: &str, f: fn(&Stored) -> f64| -> f64 {
        all.iter()
            .filter(|r| r.mode == mode && r.backend == b)
            .map(f)
            .sum()
    };
    let mut s = String::from("## Shape\n\n");
    for b in ["rug", "num"] {
        if !all.iter().any(|r| r.backend == b) {
            continue;
        }
        let cases = total("filtered", b, |r| r.cases);
        let wrong_f64 = total("f64", b, |r| r.wrong);
        let err_f64 = total("f64", b, |r| r.errors);
        let wrong_filtered = total("filtered", b, |r| r.wrong);
        let exact = format!("exact-{b}");
        let t = |m: &str| total(m, b, |r| r.seconds);
        let bad_families: Vec<&str> = families
            .iter()
            .filter(|f| find(all, f, "f64", b).is_some_and(|r| r.wrong > 0.0))
            .map(String::as_str)
            .collect();
        s += &format!(
            "* Build `{b}`, {cases} cases per mode: **f64** wrong on {wrong_f64} ({err_f64} \
             inconsistencies detected and returned as errors, {} silently wrong answers), in \
             families {}; **filtered** wrong on {wrong_filtered}; total time f64 \
             {:.2} s, filtered {:.2} s ({:.2}× f64), {exact} {:.2} s ({:.2}× filtered).\n",
            wrong_f64 - err_f64,
            if bad_families.is_empty() {
                "none".to_string()
            } else {
                bad_families.join(", ")
            },
            t("f64"),
            t("filtered"),
            t("filtered") / t("f64"),
            t(&exact),
            t(&exact) / t("filtered")
        );
    }
    s
}
