//! Generic rational geometry (skewed sticks, rotated boxes, tetrahedra, nearly parallel slabs,
//! generic solids on lattice boxes: `penumbra::generators`), where critical points of different
//! EEE quadratics lie in different quadratic fields and meet in one computation, through the
//! independent oracles: exact ray casting for point lights (`common::raycast`), the
//! backprojection oracle for linear lights on built and counted receivers
//! (`linear_arrangement::{backprojection_failure, check_counted}`), and the SymPy report oracle
//! on a few scenes.

use crate::common;
use crate::linear_arrangement::{
    backprojection_failure, check_counted, shadows, Checked, CountedChecked,
};
use penumbra::generators::{self, SceneSpec};
use penumbra::num::{Surd, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::Shadows;
use proptest::strategy::{BoxedStrategy, Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

/// The scene of issue 20: three thin skewed sticks at three heights on a floor under one
/// linear light. `penumbra shadows` panicked on it ("surds from different fields combined"):
/// a traced edge's ends lie in two different quadratic fields.
const ISSUE_20_STICKS: &str = r#"{"solids": [{"box": {"min": [-10, -10, -1], "max": [10, 10, 0]}}, {"polyhedron": {"vertices": [["-23/16", "-1221/400", "19/10"], ["-23/16", "-1221/400", "21/10"], ["-25/16", "-1179/400", "19/10"], ["-25/16", "-1179/400", "21/10"], ["61/16", "1279/400", "19/10"], ["61/16", "1279/400", "21/10"], ["59/16", "1321/400", "19/10"], ["59/16", "1321/400", "21/10"]], "faces": [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]}}, {"polyhedron": {"vertices": [["-129/100", "-167/100", "39/10"], ["-129/100", "-167/100", "41/10"], ["-171/100", "-133/100", "39/10"], ["-171/100", "-133/100", "41/10"], ["74/25", "179/50", "49/10"], ["74/25", "179/50", "51/10"], ["127/50", "98/25", "49/10"], ["127/50", "98/25", "51/10"]], "faces": [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]}}, {"polyhedron": {"vertices": [["-2771/800", "-1411/400", "59/10"], ["-2771/800", "-1411/400", "61/10"], ["-2829/800", "-1389/400", "59/10"], ["-2829/800", "-1389/400", "61/10"], ["1629/800", "1489/400", "59/10"], ["1629/800", "1489/400", "61/10"], ["1571/800", "1511/400", "59/10"], ["1571/800", "1511/400", "61/10"]], "faces": [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]}}], "lights": [{"linear": [[-4, 3, 12], [6, 0, 11]]}]}"#;

/// Whether two surds lie in different quadratic fields (neither rational, radicands whose
/// ratio is not a rational square).
fn different_fields(x: &Surd<Q>, y: &Surd<Q>) -> bool {
    use penumbra::num::{ExactRing, RationalBackend};
    match (x.quadratic(), y.quadratic()) {
        (Some((_, bx, dx)), Some((_, by, dy))) => {
            !bx.is_zero() && !by.is_zero() && (dx.clone() / dy.clone()).sqrt_exact().is_none()
        }
        _ => true,
    }
}

/// Traced edges whose two ends lie in different quadratic fields.
fn cross_field_traces(s: &Shadows) -> usize {
    s.linear
        .iter()
        .flat_map(|l| &l.traced)
        .filter(|e| different_fields(&e.interval[0], &e.interval[1]))
        .count()
}

/// What the oracles checked over a set of scenes.
#[derive(Default)]
struct Tally {
    /// Random points per counted receiver (besides every face's sample point).
    samples: usize,
    scenes: usize,
    ray_cast: usize,
    built: Checked,
    counted: CountedChecked,
    cross_field: usize,
}

impl Tally {
    fn summary(&self) -> String {
        format!(
            "{} scenes: {} ray-cast checks; built receivers {}, faces {}, separating edges {}; \
             counted receivers {}, faces {} ({} with conics), separating edges {}; {} traces \
             with ends in two fields",
            self.scenes,
            self.ray_cast,
            self.built.built,
            self.built.faces,
            self.built.separated,
            self.counted.receivers,
            self.counted.faces,
            self.counted.conic_faces,
            self.counted.separated,
            self.cross_field
        )
    }
}

/// `scene` through every oracle that applies: ray casting at every face's sample point and at
/// random points for point lights; the backprojection oracle on built and counted receivers
/// for a linear light. Panics on the first disagreement.
fn check_scene(name: &str, scene: &Scene, rng: &mut common::raycast::Rng, t: &mut Tally) {
    let s = shadows(scene);
    t.scenes += 1;
    if scene.lights.iter().any(|l| matches!(l, Light::Point(_))) {
        t.ray_cast += common::raycast::check_faces_by_ray_casting(scene, &s);
        t.ray_cast += common::raycast::check_random_points(scene, &s, rng, 8);
    }
    if scene.lights.iter().any(|l| matches!(l, Light::Linear(_))) {
        if let Err(m) = backprojection_failure(name, scene, &s, rng, &mut t.built) {
            panic!("{m}");
        }
        check_counted(name, scene, &s, rng, &mut t.counted, t.samples);
        t.cross_field += cross_field_traces(&s);
    }
}

#[test]
fn skewed_sticks_of_issue_20() {
    let scene = Scene::from_json_str(ISSUE_20_STICKS, std::path::Path::new(".")).unwrap();
    let s = shadows(&scene);
    // the computation that panicked: traced edges from one critical point to another of a
    // different field
    let cross = cross_field_traces(&s);
    assert!(cross > 0, "no trace with ends in two fields");
    let mut t = Tally::default();
    check_scene(
        "issue 20",
        &scene,
        &mut common::raycast::Rng(0x2020),
        &mut t,
    );
    assert!(
        t.counted.receivers >= 1
            && t.counted.conic_faces > least(0)
            && t.counted.separated > least(0),
        "{} counted receivers, {} conic faces, {} separating edges",
        t.counted.receivers,
        t.counted.conic_faces,
        t.counted.separated
    );
}

/// Campaign case 451 (seed 2026), the first failure of the 1,000-scene run: box 3's face
/// `x = 4` (receiver 14) is coplanar with box 2's, and the light starts just behind that plane
/// (`a_x = 307417155/76839386 > 4`), crossing it at `t0 = (4 − a_x)/(b_x − a_x)`. From every
/// point of the face the light is hidden before `t0` (behind the receiver, inside box 3) and
/// seen just after it (by hand: the face looks towards `−x`; the light rises over box 1 and
/// its tetrahedron, which hide later parts from some points only): the first visible part
/// starts at `t0` at every point, the plane's crossing. At `t0` the line of
/// sight lies in the plane `x = 4`, so it "meets" every edge in that plane; the oracle named
/// them, and which it named depended on the point (one sample point lay in the plane `z = 1`
/// of box 2's top face and lost that face's edge), and the library named the receiver's own
/// boundary edge the line crossed, also point by point. The delimiter is the plane: both now
/// say so (edges lying in the plane of a polygon holding the point are not delimiters where
/// the light crosses that plane).
#[test]
fn a_light_crossing_the_plane_of_coplanar_faces() {
    use penumbra::num::RationalBackend;
    use penumbra::shadow::{visible_parts, LightDelimiter};
    const CASE_451: &str = r#"{"solids":[{"lamina":[["-8","-8","0"],["8","-8","0"],["8","8","0"],["-8","8","0"]]},{"box":{"min":["2","2","0"],"max":["3","3","2"]}},{"box":{"min":["4","4","0"],"max":["5","5","1"]}},{"box":{"min":["4","2","0"],"max":["5","3","2"]}},{"polyhedron":{"vertices":[["179/65","309/130","2"],["2235/1009","16/7","2"],["1241/505","4983/2000","2"],["143/58","149/70","15368/5045"]],"faces":[[1,2,0],[3,1,0],[2,3,0],[3,2,1]]}}],"lights":[{"linear":[["307417155/76839386","29233/18382","7296/1009"],["-397102109/368981210","64511/88270","7296/1009"]]}]}"#;
    let scene = Scene::from_json_str(CASE_451, std::path::Path::new(".")).unwrap();
    let Light::Linear([a, b]) = &scene.lights[0] else {
        unreachable!()
    };
    let (a, b) = (a.coords(), b.coords());
    let four = Q::from_i64_exact(4);
    let t0 = (four.clone() - a[0].clone()) / (b[0].clone() - a[0].clone());
    assert!(
        scene.polygons[14].normal[0] < Q::from_i64_exact(0),
        "the face x = 4 of box 3"
    );
    let mut rng = common::raycast::Rng(451);
    for _ in 0..40 {
        // a random point of the face x = 4, 2 < y < 3, 0 < z < 2
        let x = [
            four.clone(),
            Q::from_i64_exact(2) + rng.unit(),
            Q::from_i64_exact(2) * rng.unit(),
        ];
        let parts = visible_parts(&scene, 14, &x, a, b);
        let at = x.clone().map(|c| c.to_f64());
        assert_eq!(parts[0].from, t0, "{at:?}");
        assert_eq!(parts[0].delimiters[0], LightDelimiter::Plane(14), "{at:?}");
        let oracle = common::backproj::backprojection_parts(&scene, &x, a, b);
        assert_eq!(
            oracle[0].0,
            (t0.clone(), common::backproj::Delim::Plane(14)),
            "{at:?}"
        );
    }
    let mut t = Tally::default();
    check_scene(
        "campaign case 451",
        &scene,
        &mut common::raycast::Rng(0x451),
        &mut t,
    );
    assert!(t.counted.receivers >= 1 && t.counted.separated > 0);
}

/// A family's valid draws, with their data (saved as a scene file when a check fails).
fn family(name: &str) -> BoxedStrategy<(SceneSpec, Scene)> {
    let spec = match name {
        "skewed_sticks" => generators::skewed_sticks_spec().boxed(),
        "rotated_boxes" => generators::rotated_boxes_spec().boxed(),
        "tetrahedra_and_slabs" => generators::tetrahedra_and_slabs_spec().boxed(),
        "generic_on_lattice" => generators::generic_on_lattice_spec().boxed(),
        _ => generators::generic_families_spec().boxed(),
    };
    spec.prop_filter_map("scene does not validate", |s| {
        s.build().ok().map(|sc| (s, sc))
    })
    .boxed()
}

/// A runner drawing the same cases on every machine (ChaCha from `seed`).
fn runner(seed: u64) -> TestRunner {
    let mut key = [0u8; 32];
    key[..8].copy_from_slice(&seed.to_le_bytes());
    TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &key),
    )
}

/// `draws` seeded draws of a family through [`check_scene`], with `samples` random points per
/// counted receiver.
fn family_through_the_oracles(name: &str, draws: usize, seed: u64, samples: usize) -> Tally {
    family_range_through_the_oracles(name, 0..draws, seed, samples)
}

/// The draws `cases` of a family's seeded sequence through [`check_scene`]: every draw before
/// `cases.end` is made (so case `k` is the same scene whatever the range), only those in the
/// range are checked, case `k`'s random oracle points from its own generator (seeded by `seed`
/// and `k`), so a long run can be split into ranges run apart.
fn family_range_through_the_oracles(
    name: &str,
    cases: std::ops::Range<usize>,
    seed: u64,
    samples: usize,
) -> Tally {
    let strategy = family(name);
    let mut runner = runner(seed);
    let mut t = Tally {
        samples,
        ..Tally::default()
    };
    for case in 0..cases.end {
        let (spec, scene) = strategy.new_tree(&mut runner).expect("a draw").current();
        if case < cases.start {
            continue;
        }
        let mut rng = common::raycast::Rng((seed ^ 0x9e37).wrapping_add((case as u64) << 32));
        let checked = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            check_scene(&format!("{name} case {case}"), &scene, &mut rng, &mut t)
        }));
        if let Err(e) = checked {
            eprintln!("{name} case {case} failed; the scene:\n{}", spec.to_json());
            std::panic::resume_unwind(e);
        }
        if (case + 1) % 25 == 0 {
            eprintln!("{name}: cases {}..{} done", cases.start, case + 1);
        }
    }
    println!("{name}: {}", t.summary());
    t
}

/// Draws per family in CI: with GMP, and a quarter (at least one) with the pure-Rust backend,
/// whose exact arithmetic on generic denominators is several times slower (the campaign below
/// draws many more).
fn draws(gmp: usize) -> usize {
    if cfg!(feature = "rug") {
        gmp
    } else {
        gmp.div_ceil(4)
    }
}

/// A lower bound on what the oracles checked, for `n` with GMP's draws (an eighth, at least one,
/// with the pure-Rust backend's quarter of the draws).
fn least(n: usize) -> usize {
    if cfg!(feature = "rug") {
        n
    } else {
        (n / 8).max(1)
    }
}

#[test]
fn skewed_sticks_pass_the_oracles() {
    let t = family_through_the_oracles("skewed_sticks", draws(3), 20, 60);
    assert!(
        t.counted.conic_faces > least(20) && t.counted.separated > least(20),
        "{}",
        t.summary()
    );
}

#[test]
fn rotated_boxes_pass_the_oracles() {
    let t = family_through_the_oracles("rotated_boxes", draws(16), 21, 60);
    assert!(
        t.ray_cast > least(50) && t.built.faces > least(20),
        "{}",
        t.summary()
    );
}

#[test]
fn tetrahedra_and_slabs_pass_the_oracles() {
    let t = family_through_the_oracles("tetrahedra_and_slabs", draws(8), 22, 60);
    assert!(
        t.built.faces + t.counted.faces > least(20),
        "{}",
        t.summary()
    );
}

#[test]
fn generic_solids_on_lattice_boxes_pass_the_oracles() {
    let t = family_through_the_oracles("generic_on_lattice", draws(16), 23, 60);
    assert!(
        t.ray_cast > least(50) && t.built.faces + t.counted.faces > least(20),
        "{}",
        t.summary()
    );
}

/// The long seeded run of the generic families (issue 20's "1,000 drawn generic scenes"):
/// every family in turn through every oracle (20 random points per counted receiver besides
/// the faces' sample points). Not in CI; run it with
///
/// ```sh
/// PENUMBRA_GENERIC_DRAWS=1000 PENUMBRA_GENERIC_SEED=2026 \
///     cargo test --release --test integration generic::campaign -- --ignored --nocapture
/// ```
///
/// `PENUMBRA_GENERIC_FROM=k` checks only the cases from `k` on (the same scenes: every draw is
/// still made), so the run can be split over cores or sessions; `PENUMBRA_GENERIC_SAMPLES=n`
/// sets the random points per counted receiver (default 20; the oracles' exact
/// backprojections at them are most of the run's time).
#[test]
#[ignore]
fn campaign() {
    let var = |k: &str, d: u64| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    let (draws, seed) = (
        var("PENUMBRA_GENERIC_DRAWS", 1000) as usize,
        var("PENUMBRA_GENERIC_SEED", 2026),
    );
    let from = (var("PENUMBRA_GENERIC_FROM", 0) as usize).min(draws);
    let samples = var("PENUMBRA_GENERIC_SAMPLES", 20) as usize;
    let t = family_range_through_the_oracles("all", from..draws, seed, samples);
    assert_eq!(t.scenes, draws - from);
}

/// A few generic scenes with a linear light through the CLI: every claim of `report.json`
/// about the linear light checked by the independent SymPy script
/// (`tests/oracle/linear_report_oracle.py`), which reads the scene file itself — surds of two
/// fields included. The scene of issue 20 and one drawn scene of three families.
#[test]
fn generic_reports_agree_with_sympy() {
    let script = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/oracle/linear_report_oracle.py"
    );
    let mut scenes: Vec<(String, String)> = vec![("issue 20".into(), ISSUE_20_STICKS.into())];
    // the drawn scenes with GMP only (the pure-Rust build checks the scene of the issue)
    let families = if cfg!(feature = "rug") { 3 } else { 0 };
    let specs: Vec<(String, SceneSpec)> = {
        let mut out = Vec::new();
        let mut r = runner(24);
        for (name, strategy) in [
            ("skewed_sticks", generators::skewed_sticks_spec().boxed()),
            (
                "tetrahedra_and_slabs",
                generators::tetrahedra_and_slabs_spec().boxed(),
            ),
            (
                "generic_on_lattice",
                generators::generic_on_lattice_spec().boxed(),
            ),
        ]
        .into_iter()
        .take(families)
        {
            let mut found = 0;
            while found < 1 {
                let spec = strategy.new_tree(&mut r).expect("a draw").current();
                if spec.linear.is_empty() || spec.build().is_err() {
                    continue;
                }
                found += 1;
                out.push((name.to_string(), spec));
            }
        }
        out
    };
    scenes.extend(specs.into_iter().map(|(n, s)| (n, s.to_json())));
    let mut checked = 0;
    for (k, (name, text)) in scenes.iter().enumerate() {
        let dir = common::cli::tmp("generic-sympy", &format!("{k}"));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("scene.json");
        std::fs::write(&file, text).unwrap();
        let out = dir.join("out");
        let (code, _, stderr) = common::cli::penumbra(&[
            "shadows",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{name}: {stderr}");
        let o = std::process::Command::new("python3")
            .arg(script)
            .arg(&file)
            .arg(out.join("report.json"))
            .output()
            .expect("run python3 (pip install sympy)");
        assert!(
            o.status.success(),
            "{name}: SymPy disagrees:\n{}{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        );
        checked += 1;
        let _ = std::fs::remove_dir_all(&dir);
    }
    assert_eq!(checked, 1 + families);
}
