//! Inputs found by the fuzz targets, kept as regression tests (the bytes inline).

use penumbra::num::{parse_rational, RationalBackend, Q};
use penumbra::scene::grid::read_obj;

/// `scene_mesh` (CI run of 2026-12-14): an over-long number whose 40th byte falls inside a
/// multi-byte character panicked while the `TooLarge` message was truncated.
#[test]
fn too_large_number_message_with_multibyte_text() {
    let mut text = "-324E9029/99~9".to_string();
    text.push_str(&"\u{ffff}".repeat(40));
    let long = format!("1{}", "0".repeat(3000)) + "\u{e9}\u{e9}";
    for t in [text.as_str(), long.as_str()] {
        if let Err(e) = parse_rational::<Q>(t) {
            assert!(!e.to_string().is_empty());
        }
    }
    // The crash input itself, as OBJ text.
    let mut obj = b"\x0cv\x0c-02E68\x0c-324E9029/99~9".to_vec();
    obj.extend(std::iter::repeat_n(0xffu8, 64));
    let text = String::from_utf8_lossy(&obj);
    if let Err(e) = read_obj(&text, "crash.obj") {
        assert!(!e.to_string().is_empty());
    }
    // A too-large decimal whose 40th byte is inside 'é' (2 bytes): digits then é's.
    let t = format!("{}{}", "9".repeat(39), "\u{e9}".repeat(2000));
    if let Err(e) = parse_rational::<Q>(&t) {
        assert!(!e.to_string().is_empty());
    }
}

/// The fuzz target `pipeline_f64`'s assertions on a decoded scene: the filtered mode computes
/// the shadows, and the f64 mode returns `Ok` or `F64Inconsistent` without a panic escaping.
fn pipeline_f64_target(json: &str) -> penumbra::shadow::Shadows {
    use penumbra::num::filter::{self, Arithmetic};
    use penumbra::scene::Scene;
    use penumbra::shadow::{scene_shadows, Options, ShadowError};
    let scene = Scene::from_json_str(json, std::path::Path::new(".")).unwrap();
    let run = |arithmetic| {
        let opts = Options {
            threads: Some(1),
            arithmetic,
            ..Default::default()
        };
        filter::with_arithmetic(arithmetic, || scene_shadows(&scene, &opts))
    };
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run(Arithmetic::F64)));
    match r.expect("no panic escapes the f64 mode") {
        Ok(_) | Err(ShadowError::F64Inconsistent(_)) => {}
        Err(e) => panic!("f64 mode: {e}"),
    }
    run(Arithmetic::Filtered).expect("the filtered mode computes the shadows")
}

/// `pipeline_f64` (2026-12-15), bytes `fe ff f7 8e 00 00 80 8e d6 d6 d6 d6 f7 8e 00 00 80 8e d6
/// d6 ff ff 57 00 00 00 ff 8e` decoded by the target: three boxes at decimal coordinates and a
/// linear light along a box's top edge, from one corner to the other. The *filtered* mode
/// reported an internal inconsistency (a vertex at the light's end traced from the light's end
/// itself); the receivers' arrangements are now checked against the backprojection oracle in
/// `tests/linear_arrangement.rs` (`light_along_an_edge_ending_at_its_vertex`).
#[test]
fn pipeline_f64_light_along_a_box_edge() {
    let s = pipeline_f64_target(
        r#"{"solids": [
        {"lamina": [[-4, -4, 0], [4, -4, 0], [4, 4, 0], [-4, 4, 0]]},
        {"box": {"min": ["-13/10", 1, 1], "max": ["-6/5", "11/10", 2]}},
        {"box": {"min": ["-1/5", "4/5", 1], "max": ["13/10", "23/10", 3]}},
        {"box": {"min": ["-1/5", -2, 0], "max": ["7/10", "-17/10", 1]}}],
      "lights": [{"point": ["1/10", "-19/10", 1]},
                 {"linear": [["-13/10", 1, 2], ["-6/5", 1, 2]]}]}"#,
    );
    assert!(
        s.linear[0].stats.on_light_line >= 2,
        "{:?}",
        s.linear[0].stats
    );
}

/// `pipeline_f64` (2026-12-15), bytes `29 29 39 32 32 00 00 00 00 00 70 32 32 43 32 00 12 32 00
/// 00 00 00 ed 81 01 32 32 32 29 32 32 32 30 32 32`: a light in the plane of a box's face,
/// crossing the face's top edge. The filtered mode reported "the trace of Edges([13, 29])
/// misses polygon 0's plane": at the crossing the eye is on the edge's line and the trace's
/// construction degenerates; its end is now the limit from inside its span. (The arrangements
/// then missed an edge, cast where the light runs onto the face: touch points now cast it,
/// `a_light_crossing_an_edge_in_its_face_plane` in `tests/linear_arrangement.rs`.)
#[test]
fn pipeline_f64_light_crossing_an_edge_in_its_face_plane() {
    let s = pipeline_f64_target(
        r#"{"solids": [
        {"lamina": [[-4, -4, 0], [4, -4, 0], [4, 4, 0], [-4, 4, 0]]},
        {"box": {"min": [-1, "3/5", 2], "max": ["1/10", "7/10", 3]}},
        {"box": {"min": [-2, -2, 0], "max": ["-7/10", "-9/10", 1]}},
        {"box": {"min": ["-3/2", "-1/10", 0], "max": ["2/5", 1, 1]}}],
      "lights": [{"point": [-3, -3, 1]},
                 {"linear": [["-3/2", "3/5", "18/5"], ["3/5", "3/5", "13/5"]]}]}"#,
    );
    // the trace of the apparent vertex of edges 13 and 29 that failed: present, ending where
    // the light crosses edge 13 (t = 3/5)
    let t = penumbra::num::Surd::rational(Q::from_ratio(3, 5));
    assert!(s.linear[0].traced.iter().any(|e| e.generator
        == penumbra::shadow::TraceGenerator::Edges([13, 29])
        && e.interval.contains(&t)));
}

/// `linear` (2026-12-25), bytes `0e 00 29 00 08 00 57 00 49 01 00 49 49 00 49 00 9f a8 1f 32 5d
/// 9f a8 00 a5 a8 a8` decoded by the target: a light along the floor, x = 3, y from −3 to 3; a
/// box under a lamina at z = 3, a second box between them and the light. The target's oracle
/// failed: contact edge 10 (the first box's top edge x = 0, z = 3, along y from −2 to 0) on
/// the lamina, extent y ∈ [−2, −1], sees the same (nothing) on both sides at its midpoint.
///
/// The oracle was wrong there, not the edge. By hand: the second box occupies
/// x ∈ [1, 2], y ∈ [−2, 0], z ∈ [1, 3]; the segment from a light point (3, y_l, 0) to a
/// lamina point (0⁺, y, 3) crosses x = 1 at y₁ = (y_l + 2y)/3 and x = 2 at y₂ = (2y_l + y)/3,
/// with z between 1 and 2, so it passes the box iff y₁, y₂ ≤ −2 (y_l ≤ −6 − 2y and
/// y_l ≤ (−6 − y)/2) or y₁, y₂ ≥ 0 (y_l ≥ −2y). For y < −3/2 the uncovered side sees the
/// light near its start (y_l ≤ −6 − 2y, above −3), for y > −3/2 near its end (y_l ≥ −2y,
/// below 3), and at y = −3/2 — the extent's midpoint — only the light's two end points,
/// grazing the box's edges: nothing, like the covered side. A single point where the lit
/// side's view degenerates; both halves of the extent separate. The target now samples the
/// midpoints of the two halves when the extent's midpoint separates nothing.
#[test]
fn linear_contact_edge_degenerate_at_its_midpoint() {
    use crate::common::backproj;
    use penumbra::scene::Scene;
    use penumbra::shadow::{scene_shadows, Options};
    use penumbra::visibility::rational_between;
    let scene = Scene::from_json_str(
        r#"{"solids": [
        {"lamina": [[-4, -4, 0], [4, -4, 0], [4, 4, 0], [-4, 4, 0]]},
        {"box": {"min": [-1, -2, 2], "max": [0, 0, 3]}},
        {"lamina": [[-1, -2, 3], [1, -2, 3], [1, -1, 3], [-1, -1, 3]]},
        {"box": {"min": [1, -2, 1], "max": [2, 0, 3]}}],
      "lights": [{"linear": [[3, -3, 0], [3, 3, 0]]}]}"#,
        std::path::Path::new("."),
    )
    .unwrap();
    let opts = Options {
        threads: Some(1),
        ..Default::default()
    };
    let all = scene_shadows(&scene, &opts).expect("shadows");
    let c = all.linear[0]
        .contact
        .iter()
        .find(|c| c.edge == 10)
        .expect("the box's top edge under the lamina is a contact edge");
    // its extent: y from −2 to −1 along the edge from (0, −2, 3) to (0, 0, 3)
    let (lo, hi) = (Q::from_i64_exact(0), Q::from_ratio(1, 2));
    assert_eq!(
        (c.range[0].as_rational(), c.range[1].as_rational()),
        (Some(&lo), Some(&hi))
    );
    // the extent's midpoint, y = −3/2 (the target's sample there was this midpoint; it is now
    // `rational_between`, the simplest rational of the extent, 1/3, where the sides separate)
    let mid = (lo.clone() + hi.clone()) / Q::from_i64_exact(2);
    assert_eq!(mid, Q::from_ratio(1, 4));
    let simplest = rational_between(&c.range[0], &c.range[1]);
    assert_eq!(simplest, Q::from_ratio(1, 3));
    assert_eq!(
        backproj::contact_separates_at(&scene, c, &simplest),
        Some(true)
    );
    assert_eq!(backproj::contact_separates_at(&scene, c, &mid), Some(false));
    for mu in [
        Q::from_ratio(1, 8),
        Q::from_ratio(3, 8),
        Q::from_ratio(1, 20),
        Q::from_ratio(9, 20),
    ] {
        assert_eq!(
            backproj::contact_separates_at(&scene, c, &mu),
            Some(true),
            "mu = {mu}"
        );
    }
}
