//! Linear-light shadows vs scene size, for `docs/bench/linear-light.md`: the box-stack grids of
//! the public discontinuity-meshing benchmark and grids of boxes on a floor, each under a
//! linear light; the time of the critical-point search — the sweep, and the brute force on the
//! smaller scenes — and of the whole computation, filtered and always-exact, and what was
//! computed.
//!
//! `cargo run --release --example linear_light_report -- [GRID_STEPS] [BOX_GRIDS]`, each a
//! comma-separated list (default `1,2` and `1,2,3`).

#[path = "../benches/support/box_stack.rs"]
mod box_stack;

use penumbra::num::filter;
use penumbra::scene::grid::{box_stack_linear_benchmark, boxes_under_linear_light};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::linear_light_shadows;
use penumbra::visibility::{critical_points, critical_points_sweep};
use std::time::Instant;

fn stack_grid(n: usize) -> Scene {
    box_stack_linear_benchmark(&box_stack::box_stack_obj(), n).expect("valid grid")
}

/// Scenes with more edges are not run by the brute force (O(E³) edge triples).
const BRUTE_MAX_EDGES: usize = 120;

struct Row {
    brute_ms: Option<f64>,
    critical_ms: f64,
    total_ms: f64,
    exact_ms: f64,
    line: String,
}

fn best<T>(runs: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..runs {
        let t = Instant::now();
        let r = f();
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
        out = Some(r);
    }
    (best, out.expect("one run"))
}

fn measure(name: &str, scene: &Scene, runs: usize) -> Row {
    let Light::Linear([a, b]) = &scene.lights[0] else {
        unreachable!("a linear light")
    };
    filter::set_always_exact(false);
    let (critical_ms, (cps, cs)) = best(runs, || critical_points_sweep(scene, a, b));
    // the brute force is O(E^3): only on small scenes, once
    let brute_ms = (scene.edges.len() <= BRUTE_MAX_EDGES).then(|| {
        let (ms, (bps, _)) = best(1, || critical_points(scene, a, b));
        let ts = |v: &[penumbra::visibility::CriticalPoint]| {
            let mut t: Vec<_> = v.iter().map(|c| c.t.clone()).collect();
            t.dedup();
            t
        };
        assert_eq!(
            ts(&bps),
            ts(&cps),
            "{name}: the sweep and the brute force differ"
        );
        ms
    });
    filter::take();
    let (total_ms, s) = best(runs, || linear_light_shadows(scene, 0).expect("shadows"));
    let st = filter::take();
    filter::set_always_exact(true);
    let (exact_ms, _) = best(runs, || linear_light_shadows(scene, 0).expect("shadows"));
    filter::set_always_exact(false);
    let count = |k: &str| {
        cps.iter()
            .filter(|c| format!("{:?}", c.kind).starts_with(k))
            .count()
    };
    let (filtered, exact) = filter::Pred::ALL
        .iter()
        .fold((0, 0), |(f, e), &p| (f + st.filtered(p), e + st.exact(p)));
    let ee = s.endpoint_edges[0].len() + s.endpoint_edges[1].len();
    let line = format!(
        "| {name} | {} | {} / {} / {} | {} / {} | {} | {} | {} | {} / {} / {} / {} / {} | {} | {:.1} | {:.1} | {:.1} | {:.2} | {} / {} |",
        scene.polygons.len(),
        count("Ev"),
        count("Eee"),
        count("Face"),
        cs.ev_candidates,
        cs.eee_candidates,
        cs.stabbers,
        cs.maps,
        s.stats.intervals,
        ee,
        s.stats.traced,
        s.stats.conics,
        s.stats.planar,
        s.stats.contact,
        brute_ms.map_or("—".to_string(), |b| format!("{b:.1}")),
        critical_ms,
        total_ms,
        exact_ms,
        exact_ms / total_ms,
        filtered / runs as u64,
        exact / runs as u64,
    );
    Row {
        brute_ms,
        critical_ms,
        total_ms,
        exact_ms,
        line,
    }
}

fn list(arg: Option<String>, default: &[usize]) -> Vec<usize> {
    match arg {
        Some(s) => s
            .split(',')
            .map(|x| x.trim().parse().expect("a comma-separated list of sizes"))
            .collect(),
        None => default.to_vec(),
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let steps = list(args.next(), &[1, 2]);
    let grids = list(args.next(), &[1, 2, 3]);
    println!(
        "| scene | faces | critical EV / EEE / face | candidates EV / EEE | quadratics | maps (sweep) | intervals | edges endpoint / traced / conic / planar / contact | brute force ms | sweep ms | total ms | always-exact ms | exact / filtered | decisions filtered / exact |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let mut rows = Vec::new();
    for n in steps {
        let scene = stack_grid(n);
        let runs = if scene.polygons.len() <= 200 { 3 } else { 1 };
        rows.push(measure(&format!("box-stack grid N={n}"), &scene, runs));
        println!("{}", rows.last().expect("row").line);
    }
    for k in grids {
        let scene = boxes_under_linear_light(k as i64).expect("valid grid");
        let runs = if scene.polygons.len() <= 200 { 3 } else { 1 };
        rows.push(measure(&format!("{k}×{k} boxes"), &scene, runs));
        println!("{}", rows.last().expect("row").line);
    }
    let share: Vec<String> = rows
        .iter()
        .map(|r| format!("{:.0}%", 100.0 * r.critical_ms / r.total_ms))
        .collect();
    let exact: Vec<String> = rows
        .iter()
        .map(|r| format!("{:.2}", r.exact_ms / r.total_ms))
        .collect();
    let speedup: Vec<String> = rows
        .iter()
        .filter_map(|r| r.brute_ms.map(|b| format!("{:.1}", b / r.critical_ms)))
        .collect();
    println!("\nbrute force / sweep: {}", speedup.join(", "));
    println!("sweep share of the total: {}", share.join(", "));
    println!("always-exact / filtered: {}", exact.join(", "));
}
