//! `penumbra bench accuracy` (feature `proptest`): what exactness costs in time, and what
//! plain floating point gets wrong, family by family.
//!
//! For each scene family of [`crate::generators`] (and the four-segment regulus family of the
//! kernel), a fixed seeded set of cases is computed in every [`Mode`] the build carries —
//! f64, filtered, exact-rug and, in the default build, exact-num (the crate compiled on the
//! pure-Rust backend, `penumbra::exact_num`, which draws the same cases itself; their
//! [`Case::fingerprint`]s are checked equal). The build's own always-exact mode runs first:
//! its result is the reference. A case is *wrong* in a mode when its result differs from the
//! reference at all: an error, different shadow edges (a receiver's `shadow_edges` in
//! `report.json`), a different receiver arrangement or faces (topology), or anything else in
//! the report except the statistics. Only the pipeline calls are timed, one thread each, all
//! modes of a case one after the other.
//!
//! Constructions are exact rationals in every mode (see [`Arithmetic`]): the f64 row measures
//! uncertified *decisions*, not a floating-point geometry library.
//!
//! ```
//! use penumbra::io::accuracy::{run, AccuracyOptions};
//! use penumbra::io::mode::Mode;
//! let rows = run(&AccuracyOptions { cases: 1, families: Some(vec!["regulus".into()]) }).unwrap();
//! assert_eq!(rows.len(), Mode::available_modes().len()); // one per mode
//! assert!(rows.iter().all(|r| r.family == "regulus" && r.cases == 1));
//! assert!(rows.iter().filter(|r| r.mode != "f64").all(|r| r.wrong == 0));
//! ```

use crate::generators::{self, regulus_segments};
use crate::io::mode::Mode;
use crate::io::report::report;
use crate::io::stab_json::segments_output;
use crate::kernel::{stab_segments, Point3, Segment};
use crate::num::filter::{self, Arithmetic};
use crate::num::{to_ratio_string, BACKEND, Q};
use crate::scene::{Light, Scene};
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
    /// At most this many cases in any run.
    most: usize,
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
        most: usize::MAX,
    },
    Family {
        name: "stacked-boxes",
        about: "columns of boxes face to face",
        cases: CaseKind::Scenes(|| generators::stacked_boxes().boxed()),
        most: usize::MAX,
    },
    Family {
        name: "touching-laminae",
        about: "coplanar and touching rectangles",
        cases: CaseKind::Scenes(|| generators::touching_laminae().boxed()),
        most: usize::MAX,
    },
    Family {
        name: "degenerate-lights",
        about: "point lights at vertices, on edges, in polygon planes",
        cases: CaseKind::Scenes(|| generators::degenerate_lights().boxed()),
        most: usize::MAX,
    },
    Family {
        name: "decimal-boxes",
        about: "grid-boxes scaled by 1/10: decimal coordinates that are not doubles",
        cases: CaseKind::Scenes(|| generators::decimal_boxes().boxed()),
        most: usize::MAX,
    },
    Family {
        name: "linear-lights",
        about: "linear lights along, above and across box edges",
        cases: CaseKind::Scenes(|| generators::linear_lights().boxed()),
        most: usize::MAX,
    },
    Family {
        name: "mirrored-boxes",
        about: "boxes mirrored in a linear light's plane: coincident critical points",
        cases: CaseKind::Scenes(|| generators::mirrored_boxes().boxed()),
        most: usize::MAX,
    },
    Family {
        name: "regulus-light",
        about: "a linear light and triangle edges on one regulus",
        cases: CaseKind::Scenes(|| generators::regulus_light().boxed()),
        most: usize::MAX,
    },
    Family {
        name: "generic",
        about: "random boxes and a triangle at coordinates n/97, generic lights",
        cases: CaseKind::Scenes(|| generators::generic_scene().boxed()),
        most: usize::MAX,
    },
    Family {
        name: "generic-solids",
        about: "rotated boxes, tetrahedra, nearly parallel slabs, generic solids on lattice boxes; generic point and linear lights",
        cases: CaseKind::Scenes(|| {
            proptest::prop_oneof![
                generators::rotated_boxes(),
                generators::tetrahedra_and_slabs(),
                generators::generic_on_lattice(),
            ]
            .boxed()
        }),
        most: usize::MAX,
    },
    Family {
        name: "skewed-sticks",
        about: "thin skewed sticks under a long generic linear light: EEE events, conics, traces across fields",
        cases: CaseKind::Scenes(|| generators::skewed_sticks().boxed()),
        // the exact-num report of a case takes from seconds to many minutes (point location
        // in counted faces with algebraic vertices, in pure-Rust arithmetic)
        most: 2,
    },
    Family {
        name: "regulus",
        about: "four segments on one regulus: lines through four segments (kernel)",
        cases: CaseKind::Regulus,
        most: usize::MAX,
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
    /// The mode's name ([`Mode::name`]): `"f64"`, `"filtered"`, `"exact-rug"`, `"exact-num"`.
    pub mode: String,
    /// The exact backend of the build (`"rug"` or `"num"`): the filtered mode's fallback
    /// (`exact-num` runs in the pure-Rust compilation of the crate whatever this is).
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
    /// The `exact-num` compilation of the crate failed to draw the same cases.
    Twin(String),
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
            AccuracyError::Twin(m) => write!(f, "mode exact-num: {m}"),
        }
    }
}

impl std::error::Error for AccuracyError {}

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

/// One seeded case of a family: a scene, or four segments of the regulus family.
#[derive(Clone, Debug)]
pub enum Case {
    /// A scene of a [`crate::generators`] family.
    Scene(Box<Scene>),
    /// Four segments on one regulus ([`regulus_segments`]).
    Segments(Vec<Segment<Q>>),
}

impl Case {
    /// The case's exact input as text, the same in every backend's compilation of this
    /// crate: the benchmark checks with it that the `exact-num` build drew the same cases.
    pub fn fingerprint(&self) -> String {
        let p = |p: &Point3<Q>| {
            p.coords()
                .iter()
                .map(to_ratio_string)
                .collect::<Vec<_>>()
                .join(" ")
        };
        match self {
            Case::Scene(s) => {
                let mut t: Vec<String> = s.vertices.iter().map(p).collect();
                t.extend(s.polygons.iter().map(|f| format!("{:?}", f.vertices)));
                t.extend(s.lights.iter().map(|l| {
                    match l {
                        Light::Point(a) => p(a),
                        Light::Linear([a, b]) => format!("{} | {}", p(a), p(b)),
                        Light::Area(v) => v.iter().map(p).collect::<Vec<_>>().join(" | "),
                        Light::Distant(d) => format!("distant {}", p(&Point3::new(d.clone()))),
                        Light::DistantArea(v) => v
                            .iter()
                            .map(|d| p(&Point3::new(d.clone())))
                            .collect::<Vec<_>>()
                            .join(" | "),
                    }
                }));
                t.join("\n")
            }
            Case::Segments(v) => v
                .iter()
                .map(|g| format!("{} | {}", p(&g.p), p(&g.q)))
                .collect::<Vec<_>>()
                .join("\n"),
        }
    }
}

/// The cases of family `name`: `n` seeded draws (fewer when the generator rejects too
/// often), the same on every run and in every build.
pub fn draw_family(name: &str, n: usize) -> Result<Vec<Case>, AccuracyError> {
    let fam = FAMILIES
        .iter()
        .find(|f| f.name == name)
        .ok_or_else(|| AccuracyError::UnknownFamily(name.to_string()))?;
    let mut rn = runner(fam.name);
    Ok(match fam.cases {
        CaseKind::Scenes(strategy) => draw(&strategy(), &mut rn, n)
            .into_iter()
            .map(|s| Case::Scene(Box::new(s)))
            .collect(),
        CaseKind::Regulus => draw(&regulus_segments().boxed(), &mut rn, n)
            .into_iter()
            .map(Case::Segments)
            .collect(),
    })
}

/// One case computed in one mode: what is compared, the time, the decisions.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseRun {
    /// `None` on error; otherwise the receivers' shadow edges, their arrangements and faces
    /// (topology), and the rest of the report except statistics — or, for the regulus
    /// family, the kernel's answer as `penumbra stab` prints it.
    pub result: Option<Box<[Value; 3]>>,
    /// Seconds in the computation.
    pub seconds: f64,
    /// Decisions of the counted predicates: `[filtered, exact, unchecked f64]`.
    pub decisions: [u64; 3],
}

/// The report of a scene's shadows split into (shadow edges, topology, the rest), statistics
/// and search counters removed.
fn split_report(scene: &Scene, s: &crate::shadow::Shadows) -> [Value; 3] {
    let mut rep = serde_json::to_value(report(scene, s, false)).expect("a report serializes");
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
    [Value::Array(edges), Value::Array(topology), rep]
}

fn decisions(st: &filter::Stats) -> [u64; 3] {
    let sum = |f: fn(&filter::Stats, filter::Pred) -> u64| {
        filter::Pred::ALL.iter().map(|p| f(st, *p)).sum::<u64>()
    };
    [
        sum(filter::Stats::filtered),
        sum(filter::Stats::exact),
        sum(filter::Stats::unchecked),
    ]
}

/// Computes a case in mode `a` of this build, on one thread.
pub fn run_case(case: &Case, a: Arithmetic) -> CaseRun {
    match case {
        Case::Scene(scene) => {
            let opts = Options {
                threads: Some(1),
                arithmetic: a,
                ..Default::default()
            };
            let t = Instant::now();
            let r = scene_shadows(scene, &opts);
            let seconds = t.elapsed().as_secs_f64();
            match r {
                Ok(s) => CaseRun {
                    result: Some(Box::new(split_report(scene, &s))),
                    seconds,
                    decisions: decisions(&s.stats),
                },
                Err(_) => CaseRun {
                    result: None,
                    seconds,
                    decisions: [0; 3],
                },
            }
        }
        Case::Segments(segs) => {
            filter::take();
            let t = Instant::now();
            let r = filter::with_arithmetic(a, || stab_segments(segs));
            let seconds = t.elapsed().as_secs_f64();
            let d = decisions(&filter::take());
            CaseRun {
                result: r
                    .ok()
                    .map(|x| Box::new([segments_output(&x), Value::Null, Value::Null])),
                seconds,
                decisions: d,
            }
        }
    }
}

/// A case as drawn by the other backend's compilation of this crate (mode `exact-num` of the
/// GMP build); nothing in a build without it.
#[cfg(all(feature = "exact-num", feature = "rug"))]
type Twin = crate::exact_num::io::accuracy::Case;
#[cfg(not(all(feature = "exact-num", feature = "rug")))]
type Twin = ();

/// The cases of a family in the other backend's compilation of this crate, checked to be
/// the same cases as `own`.
#[cfg(all(feature = "exact-num", feature = "rug"))]
fn twin_cases(name: &'static str, own: &[Case]) -> Result<Vec<Twin>, AccuracyError> {
    let twin = crate::exact_num::io::accuracy::draw_family(name, own.len())
        .map_err(|e| AccuracyError::Twin(e.to_string()))?;
    for (case, (a, b)) in own.iter().zip(&twin).enumerate() {
        if a.fingerprint() != b.fingerprint() {
            return Err(AccuracyError::Twin(format!(
                "{name} case {case}: the exact-num build drew a different case"
            )));
        }
    }
    if twin.len() != own.len() {
        return Err(AccuracyError::Twin(format!(
            "{name}: the exact-num build drew {} cases, not {}",
            twin.len(),
            own.len()
        )));
    }
    Ok(twin)
}

/// Runs one case in every mode of `modes` (the reference, this build's exact mode, first).
fn run_modes(modes: &[Mode], case: &Case, _twin: &Twin) -> Vec<CaseRun> {
    modes
        .iter()
        .map(|m| match m.local() {
            Some(a) => run_case(case, a),
            None => {
                #[cfg(all(feature = "exact-num", feature = "rug"))]
                {
                    use crate::exact_num::{io::accuracy as t, num::filter::Arithmetic as A};
                    let r = t::run_case(_twin, A::Exact);
                    CaseRun {
                        result: r.result,
                        seconds: r.seconds,
                        decisions: r.decisions,
                    }
                }
                #[cfg(not(all(feature = "exact-num", feature = "rug")))]
                unreachable!("only available modes are run")
            }
        })
        .collect()
}

/// Runs the benchmark: every family of the options in every mode this build carries
/// ([`Mode::available_modes`]), rows in family order, modes in the order of [`Mode::ALL`].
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
    // The reference first, then the other modes; cases one after another, all modes of a
    // case together, so that slow drifts of the machine affect every mode alike.
    let mut modes = vec![Mode::exact()];
    modes.extend(
        Mode::available_modes()
            .into_iter()
            .filter(|m| *m != Mode::exact()),
    );
    let mut rows = Vec::new();
    for fam in families {
        let n = opts.cases.min(fam.most);
        let cases = draw_family(fam.name, n)?;
        if cases.is_empty() && n > 0 {
            return Err(AccuracyError::NoCases(fam.name));
        }
        #[cfg(all(feature = "exact-num", feature = "rug"))]
        let twin = twin_cases(fam.name, &cases)?;
        #[cfg(not(all(feature = "exact-num", feature = "rug")))]
        let twin: Vec<Twin> = vec![(); cases.len()];
        let results: Vec<Vec<CaseRun>> = cases
            .iter()
            .zip(&twin)
            .map(|(c, t)| run_modes(&modes, c, t))
            .collect();
        for (case, r) in results.iter().enumerate() {
            if r[0].result.is_none() {
                return Err(AccuracyError::Reference {
                    family: fam.name,
                    case,
                    message: "error in exact mode".into(),
                });
            }
        }
        for mode in Mode::available_modes() {
            let k = modes
                .iter()
                .position(|m| *m == mode)
                .expect("every mode runs");
            let mut row = Row {
                family: fam.name,
                mode: mode.name().to_string(),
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
                let (reference, run) = (&r[0].result, &r[k]);
                row.seconds += run.seconds;
                for i in 0..3 {
                    row.decisions[i] += run.decisions[i];
                }
                match (reference, &run.result) {
                    (_, None) => {
                        row.errors += 1;
                        row.wrong += 1;
                    }
                    (Some(r0), Some(r)) => {
                        let [e0, t0, x0] = &**r0;
                        let [e, t, x] = &**r;
                        let de = e != e0;
                        let dt = t != t0;
                        row.wrong_edges += de as usize;
                        row.wrong_topology += dt as usize;
                        row.wrong += (de || dt || x != x0) as usize;
                    }
                    (None, _) => unreachable!("reference errors returned above"),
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

/// Writes `accuracy.json` (the rows, as `--json` prints them), `accuracy.md` and
/// `accuracy.svg` into `dir`; returns the files written. In the default build the rows hold
/// all four modes, measured side by side in one run.
pub fn write_report(
    dir: &std::path::Path,
    rows: &[Row],
    opts: &AccuracyOptions,
) -> std::io::Result<Vec<std::path::PathBuf>> {
    std::fs::create_dir_all(dir)?;
    let data = dir.join("accuracy.json");
    let doc = json!({"cases_per_family": opts.cases, "backend": BACKEND, "rows": rows_json(rows)});
    std::fs::write(
        &data,
        serde_json::to_string_pretty(&doc).expect("serializable") + "\n",
    )?;
    let md = dir.join("accuracy.md");
    std::fs::write(&md, markdown(rows))?;
    let svg = dir.join("accuracy.svg");
    std::fs::write(&svg, plot(rows))?;
    Ok(vec![data, md, svg])
}

/// The modes present, in the order of [`Mode::ALL`].
fn modes_of(rows: &[Row]) -> Vec<&'static str> {
    Mode::ALL
        .iter()
        .map(|m| m.name())
        .filter(|m| rows.iter().any(|r| r.mode == *m))
        .collect()
}

fn families_of(rows: &[Row]) -> Vec<&'static str> {
    let mut f: Vec<&'static str> = Vec::new();
    for r in rows {
        if !f.contains(&r.family) {
            f.push(r.family);
        }
    }
    f
}

fn find<'a>(rows: &'a [Row], family: &str, mode: &str) -> Option<&'a Row> {
    rows.iter().find(|r| r.family == family && r.mode == mode)
}

fn ms_per_case(r: &Row) -> f64 {
    1e3 * r.seconds / r.cases.max(1) as f64
}

fn plot(rows: &[Row]) -> String {
    let modes = modes_of(rows);
    let families = families_of(rows);
    let values = |f: &dyn Fn(&Row) -> f64| -> Vec<Vec<Option<f64>>> {
        families
            .iter()
            .map(|fam| modes.iter().map(|m| find(rows, fam, m).map(f)).collect())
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
            values: values(&|r: &Row| r.wrong as f64),
        },
    ];
    crate::render::bar_chart(&families, &modes, &panels)
}

fn markdown(rows: &[Row]) -> String {
    let mut s = String::from(
        "# What accuracy costs: arithmetic modes on degenerate scene families\n\n\
         Written by `penumbra bench accuracy` (the full run; see `docs/cli.md`): every family of\n\
         `penumbra::generators` plus the kernel's regulus family, a fixed seeded set of cases\n\
         each, computed in every arithmetic mode, one thread, release build, all modes of a\n\
         case one after the other. A case is *wrong* when anything in its result differs from\n\
         the always-exact result of the build's backend: an error, different shadow edges, a\n\
         different receiver arrangement (topology), or any other part of `report.json` except\n\
         statistics. Constructions are exact rationals in every mode; the modes differ in how\n\
         the predicates decide signs (`Arithmetic` in `num::filter`). `exact-num` runs the\n\
         library compiled a second time on the pure-Rust backend (`penumbra::exact_num`), so\n\
         its constructions are pure-Rust rationals too. Regenerate with\n\
         `cargo run --release -- bench accuracy`.\n\n\
         ![time and wrong results per mode](accuracy.svg)\n\n\
         Reading the times: every mode *constructs* exactly (intersection points, projections,\n\
         transversals, conics are rationals or surds in all of them), so the differences between\n\
         f64, filtered and exact-rug are the decisions' share of the work only; exact-num also\n\
         pays for pure-Rust constructions. Per predicate, certainty costs far more where the\n\
         filter fails (`kernel.md`: filtered orient3d about 10× plain f64 on near-degenerate\n\
         inputs, 1.3–1.5× on random ones); here most decisions are filtered, and exact\n\
         constructions dominate the time of every mode. The f64 mode is the uncertified\n\
         decisions over the same exact constructions, not a floating-point geometry library;\n\
         its errors are inconsistencies the pipeline detected (an invariant failed or a\n\
         division by an exact zero was refused), its other wrong results are silent. The last\n\
         column counts the predicates' decisions (filtered, exact fallbacks, unchecked f64)\n\
         over the cases that returned.\n\n",
    );
    s += &summary(rows);
    s += &format!(
        "\n## Build with backend `{BACKEND}`\n\n\
         | family | mode | cases | wrong | errors | wrong edges | wrong topology | ms per case | × filtered | decisions filtered / exact / f64 |\n\
         |---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n"
    );
    for r in rows {
        let base = find(rows, r.family, "filtered").map(ms_per_case);
        let ratio = base
            .filter(|x| *x > 0.0)
            .map(|x| format!("{:.2}", ms_per_case(r) / x))
            .unwrap_or_default();
        s += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {:.2} | {} | {} / {} / {} |\n",
            r.family,
            r.mode,
            r.cases,
            r.wrong,
            r.errors,
            r.wrong_edges,
            r.wrong_topology,
            ms_per_case(r),
            ratio,
            r.decisions[0],
            r.decisions[1],
            r.decisions[2]
        );
    }
    s
}

/// The shape of the results in sentences computed from the numbers.
fn summary(rows: &[Row]) -> String {
    let total = |mode: &str, f: fn(&Row) -> f64| -> f64 {
        rows.iter().filter(|r| r.mode == mode).map(f).sum()
    };
    let cases = total("filtered", |r| r.cases as f64);
    let wrong = |m: &str| total(m, |r| r.wrong as f64);
    let t = |m: &str| total(m, |r| r.seconds);
    let bad_families: Vec<&str> = families_of(rows)
        .into_iter()
        .filter(|f| find(rows, f, "f64").is_some_and(|r| r.wrong > 0))
        .collect();
    let mut s = format!(
        "## Shape\n\n\
         * {cases} cases per mode. **f64** wrong on {} ({} inconsistencies detected and \
         returned as errors, {} silently wrong answers), in families {}.\n",
        wrong("f64"),
        total("f64", |r| r.errors as f64),
        wrong("f64") - total("f64", |r| r.errors as f64),
        if bad_families.is_empty() {
            "none".to_string()
        } else {
            bad_families.join(", ")
        },
    );
    for m in modes_of(rows).into_iter().filter(|m| *m != "f64") {
        s += &format!("* **{m}** wrong on {}.\n", wrong(m));
    }
    s += &format!("* Total time: f64 {:.2} s", t("f64"));
    for m in modes_of(rows).into_iter().filter(|m| *m != "f64") {
        s += &format!(", {m} {:.2} s ({:.2}× f64)", t(m), t(m) / t("f64"));
    }
    s += ".\n";
    s
}
