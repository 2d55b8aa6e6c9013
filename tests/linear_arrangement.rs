//! The receivers' arrangements with linear lights' edges (`ReceiverArrangement::linear`)
//! against the backprojection oracle (`common::backproj`: the parts of the light a point sees and what
//! delimits them, from the polygons alone): constant inside every face, different across
//! every shadow edge; and their bookkeeping (built exactly when every edge is a rational
//! segment, every curve present, valid planar maps).

use crate::common;

use crate::common::backproj::{backprojection, Backprojection};
use penumbra::arrangement::{Arrangement, CurveArrangement, Location, Piece};
use penumbra::kernel::{Point2, Point3};
use penumbra::num::{ExactRing, RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{
    scene_shadows, FaceLight, LinearEdgeRef, Options, ReceiverArrangement, Shadows, TraceCurve,
    TraceGenerator, VisiblePart,
};

/// The receivers holding linear lights' edges.
pub(crate) fn with_linear(s: &Shadows) -> impl Iterator<Item = &ReceiverArrangement> {
    s.receivers.iter().filter(|r| !r.linear.is_empty())
}

/// What bounded face `f` of `ra` sees of linear light `light` (`face_lights`).
pub(crate) fn face_parts(
    scene: &Scene,
    ra: &ReceiverArrangement,
    f: usize,
    light: usize,
) -> Vec<VisiblePart> {
    let k = ra
        .faces
        .iter()
        .position(|g| g.face == f)
        .expect("a bounded face");
    ra.face_lights(scene, k)
        .into_iter()
        .find_map(|l| match l {
            FaceLight::Linear { light: i, parts } if i == light => Some(parts),
            _ => None,
        })
        .expect("a linear light")
}

/// The linear-light demo scenes and seeded lattice scenes.
fn scenes() -> Vec<(String, Scene)> {
    let mut v = Vec::new();
    for d in penumbra::io::demo::DEMOS {
        let scene = Scene::from_json_str(d.json, std::path::Path::new(".")).unwrap();
        if matches!(scene.lights.as_slice(), [Light::Linear(_)]) {
            v.push((d.name.to_string(), scene));
        }
    }
    assert_eq!(v.len(), 3);
    // Lattice boxes under lattice lights, many of them ending in a polygon's plane (once a
    // known gap: floor points beside a foot seen from the light's middle only, cast by no end;
    // now contact edges, `shadow::contact`)
    let mut rng = common::raycast::Rng(0x5ca1e);
    let mut r = |lo: i64, hi: i64| lo + (rng.next() % (hi - lo + 1) as u64) as i64;
    let mut in_plane = 0;
    while v.len() < 3 + 32 {
        let mut b = Scene::builder();
        b.add_lamina(vec![p(-5, -5, 0), p(5, -5, 0), p(5, 5, 0), p(-5, 5, 0)]);
        for _ in 0..r(1, 2) {
            let (x, y, h) = (r(-3, 2), r(-3, 2), r(1, 2));
            b.add_box(p(x, y, 0), p(x + 1, y + 1, h));
        }
        let (pa, pb) = (
            p(r(-4, 4), r(-4, 4), r(3, 5)),
            p(r(-4, 4), r(-4, 4), r(3, 5)),
        );
        if pa == pb {
            continue;
        }
        b.add_light(Light::Linear([pa, pb]));
        let Ok(scene) = b.build() else { continue };
        in_plane += usize::from(end_in_a_polygon_plane(&scene));
        v.push((format!("lattice #{}", v.len() - 3), scene));
    }
    assert!(
        in_plane >= 8,
        "only {in_plane} lights end in a polygon's plane"
    );
    v
}

/// Whether an end of the light lies in the plane of some polygon.
fn end_in_a_polygon_plane(scene: &Scene) -> bool {
    use penumbra::kernel::vec3;
    let (a, b) = ends(scene);
    scene.polygons.iter().any(|p| {
        let on = |x: &[Q; 3]| vec3::dot(&p.normal, x) == p.offset;
        on(&a) || on(&b)
    })
}

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

/// The scene's shadows on one thread (all its lights), panicking on an error.
pub(crate) fn shadows(scene: &Scene) -> Shadows {
    scene_shadows(
        scene,
        &Options {
            threads: Some(1),
            ..Default::default()
        },
    )
    .expect("shadows")
}

/// The ends of the scene's (first) linear light.
fn ends(scene: &Scene) -> ([Q; 3], [Q; 3]) {
    let Some([a, b]) = scene.lights.iter().find_map(|l| match l {
        Light::Linear(ab) => Some(ab),
        _ => None,
    }) else {
        panic!("one linear light")
    };
    (a.coords().clone(), b.coords().clone())
}

/// Random points strictly inside bounded face `f` (kept when exact point location puts them
/// in `f`): the face's sample point moved part of the way towards each outer vertex and then
/// by a small random offset, with a large prime denominator — so that, with overwhelming
/// odds, no point lies on a degenerate locus where the oracle names more delimiters than on
/// either side (a face plane through the point, say), which is not a shadow edge.
fn face_points(arr: &Arrangement, f: usize, rng: &mut common::raycast::Rng) -> Vec<Point2<Q>> {
    const P: i64 = 1_000_003;
    let s = arr.sample_point(f);
    let mut out = Vec::new();
    for v in arr.face_outer(f).expect("bounded") {
        let w = arr.point(v);
        for _ in 0..2 {
            let rho = Q::from_ratio(1 + (rng.next() % (P as u64 - 2)) as i64, P);
            let c = |i: usize, r: &mut common::raycast::Rng| {
                let jitter = Q::from_ratio((r.next() % 2001) as i64 - 1000, P * 1000);
                s.coords()[i].clone()
                    + (w.coords()[i].clone() - s.coords()[i].clone()) * rho.clone()
                    + jitter
            };
            let x = Point2::new([c(0, rng), c(1, rng)]);
            if arr.locate(&x) == Location::Face(f) {
                out.push(x);
            }
        }
    }
    out
}

/// The library's own backprojection (`shadow::visible_parts`, computed by clipping polygon
/// sections and projecting them back to the light) against the oracle's
/// (`common::backproj`, by candidate parameters and ray casting) at the random point `x` of
/// face `f`: the same visible parameter intervals, exactly. And the face's own
/// `ReceiverArrangement::face_lights` (at its sample point) has as many parts, with the same
/// kinds of delimiters (an end of the light or not) — the parameters themselves move with the
/// point inside a face.
fn light_seen_agrees(
    scene: &Scene,
    lr: &ReceiverArrangement,
    f: usize,
    x: &Point2<Q>,
    a: &[Q; 3],
    b: &[Q; 3],
) -> Result<(), String> {
    use penumbra::shadow::{LightDelimiter, VisiblePart};
    let x3 = lr.lift(scene, x);
    let at_x = parts_agree(scene, lr, f, &x3, a, b)?;
    let light = scene
        .lights
        .iter()
        .position(|l| matches!(l, Light::Linear(_)))
        .expect("a linear light");
    let face = face_parts(scene, lr, f, light);
    let ends = |v: &[VisiblePart]| -> Vec<[bool; 2]> {
        v.iter()
            .map(|p| {
                p.delimiters
                    .clone()
                    .map(|d| matches!(d, LightDelimiter::End(_)))
            })
            .collect()
    };
    if ends(&face) != ends(&at_x) {
        return Err(format!(
            "receiver {}, face {f}: face_lights {:?} at the sample point, {:?} at {:?}",
            lr.polygon,
            face,
            at_x,
            x3.map(|c| c.to_f64())
        ));
    }
    Ok(())
}

/// `shadow::visible_parts` at the point `x3` of face `f` against the oracle's parameters,
/// exactly; the library's parts when they agree.
fn parts_agree(
    scene: &Scene,
    lr: &ReceiverArrangement,
    f: usize,
    x3: &[Q; 3],
    a: &[Q; 3],
    b: &[Q; 3],
) -> Result<Vec<penumbra::shadow::VisiblePart>, String> {
    use penumbra::shadow::{visible_parts, VisiblePart};
    let at_x = visible_parts(scene, lr.polygon, x3, a, b);
    let oracle = common::backproj::backprojection_parts(scene, x3, a, b);
    let params = |v: &[VisiblePart]| -> Vec<(Q, Q)> {
        v.iter().map(|p| (p.from.clone(), p.to.clone())).collect()
    };
    let oracle_params: Vec<(Q, Q)> = oracle
        .iter()
        .map(|(p, q)| (p.0.clone(), q.0.clone()))
        .collect();
    let show = |v: &[(Q, Q)]| {
        v.iter()
            .map(|(p, q)| (p.to_f64(), q.to_f64()))
            .collect::<Vec<_>>()
    };
    if params(&at_x) != oracle_params {
        return Err(format!(
            "receiver {}, face {f}: visible_parts {:?}, oracle {:?} at {:?}",
            lr.polygon,
            show(&params(&at_x)),
            show(&oracle_params),
            x3.clone().map(|c| c.to_f64())
        ));
    }
    Ok(at_x)
}

/// Counts of what [`check_backprojection`] checked.
#[derive(Default)]
pub(crate) struct Checked {
    /// Faces whose `face_lights` was compared with the oracle.
    pub light_seen: usize,
    pub built: usize,
    pub faces: usize,
    pub separated: usize,
    pub overlaps: usize,
}

/// Every bounded face of every built arrangement of `scene`: one backprojection for all its
/// points. Every arrangement edge carrying a shadow edge between two bounded faces: different
/// backprojections on its two sides. Panics on the first failure; returns the shadows checked.
fn check_backprojection(
    name: &str,
    scene: &Scene,
    rng: &mut common::raycast::Rng,
    n: &mut Checked,
) -> Shadows {
    let s = shadows(scene);
    if let Err(m) = backprojection_failure(name, scene, &s, rng, n) {
        panic!("{m}");
    }
    s
}

/// [`check_backprojection`]'s checks on the scene's shadows `s`, the first failure as a
/// message.
pub(crate) fn backprojection_failure(
    name: &str,
    scene: &Scene,
    s: &Shadows,
    rng: &mut common::raycast::Rng,
    n: &mut Checked,
) -> Result<(), String> {
    let (a, b) = ends(scene);
    let (faces, separated, built, overlaps) = (
        &mut n.faces,
        &mut n.separated,
        &mut n.built,
        &mut n.overlaps,
    );
    for lr in with_linear(s) {
        let Some(arr) = lr.arrangement.segments() else {
            continue;
        };
        // boundary and point lights' edges come first
        let n_boundary = &(lr.n_boundary + lr.shadow.len());
        *built += 1;
        let mut bp: Vec<Option<Backprojection>> = vec![None; arr.num_faces()];
        for (f, slot) in bp.iter_mut().enumerate().skip(1) {
            let pts = face_points(arr, f, rng);
            if pts.is_empty() {
                continue; // a sliver the random points missed
            }
            let first = backprojection(scene, &lr.lift(scene, &pts[0]), &a, &b);
            light_seen_agrees(scene, lr, f, &pts[0], &a, &b).map_err(|m| format!("{name}: {m}"))?;
            n.light_seen += 1;
            for x in &pts[1..] {
                let other = backprojection(scene, &lr.lift(scene, x), &a, &b);
                if other != first {
                    return Err(format!(
                        "{name}: receiver {}, face {f}: two points see different parts: {:?} \
                         sees {other:?}, {:?} sees {first:?}",
                        lr.polygon,
                        lr.lift(scene, x).map(|c| c.to_f64()),
                        lr.lift(scene, &pts[0]).map(|c| c.to_f64())
                    ));
                }
            }
            *faces += 1;
            *slot = Some(first);
        }
        for e in 0..arr.num_edges() {
            let curves = arr.edge_curves(e);
            if curves.len() > 1 {
                *overlaps += 1;
            }
            if curves.iter().all(|&c| (c as usize) < *n_boundary) {
                continue; // the receiver's boundary or point lights' edges only
            }
            let (f1, f2) = arr.edge_faces(e);
            if f1 == 0 || f2 == 0 || f1 == f2 {
                continue;
            }
            if bp[f1] == bp[f2] {
                return Err(format!(
                    "{name}: receiver {}: arrangement edge {e} (curves {curves:?}) separates \
                     faces that both see {:?}",
                    lr.polygon, bp[f1]
                ));
            }
            *separated += 1;
        }
    }
    Ok(())
}

#[test]
fn faces_have_constant_backprojection_and_shadow_edges_separate_them() {
    let mut n = Checked::default();
    let mut rng = common::raycast::Rng(0x1ea5);
    for (name, scene) in scenes() {
        check_backprojection(&name, &scene, &mut rng, &mut n);
    }
    let Checked {
        built,
        faces,
        separated,
        overlaps,
        light_seen,
    } = n;
    assert!(
        built >= 6 && faces > 50 && separated > 50,
        "{built} {faces} {separated}"
    );
    assert!(overlaps > 0, "no overlapping shadow edges met");
    assert_eq!(light_seen, faces, "every face's light_seen compared");
}

/// Built exactly when every edge is a segment with rational endpoints; the curves are the
/// boundary and then the edges; each edge's curve is on some arrangement edge; the planar map
/// is valid.
#[test]
fn bookkeeping() {
    for (name, scene) in scenes() {
        let s = shadows(&scene);
        // the endpoints' contact edges are inside the contact edges, not arranged again
        let total: usize = s.linear.iter().map(|l| l.edge_count()).sum();
        let inside: usize = s
            .linear
            .iter()
            .flat_map(|l| l.endpoint_edges.iter().flatten())
            .filter(|e| e.lies_on_receiver(&scene))
            .count();
        let listed: usize = s.receivers.iter().map(|r| r.linear.len()).sum();
        assert_eq!(total - inside, listed, "{name}: every edge on one receiver");
        for lr in with_linear(&s) {
            let rational = lr.linear.iter().all(|e| match *e {
                LinearEdgeRef::Traced { light, index } => {
                    let t = &s.linear[light].traced[index];
                    matches!(t.curve, TraceCurve::Segment)
                        && t.endpoints
                            .iter()
                            .flatten()
                            .all(|c| c.as_rational().is_some())
                }
                _ => true,
            });
            assert!(
                lr.failure.is_none(),
                "{name}: receiver {}: {:?}",
                lr.polygon,
                lr.failure
            );
            let pieces = lr.pieces(&scene, &s.edges, &s.linear).expect("pieces");
            assert_eq!(
                pieces.len(),
                lr.n_boundary + lr.shadow.len() + lr.linear.len()
            );
            // the same arrangement by the other route: traced edges as their maps in the
            // light's parameter, decided by parameters, not coordinates
            let (curves, _, points) = Piece::split(&pieces);
            let counted = CurveArrangement::build(&curves, &points);
            let arr = &lr.arrangement;
            assert_eq!(
                (
                    counted.num_vertices(),
                    counted.num_edges(),
                    counted.num_faces(),
                    counted.max_multiplicity()
                ),
                (
                    arr.num_vertices(),
                    arr.num_edges(),
                    arr.num_faces(),
                    arr.max_multiplicity()
                ),
                "{name}: receiver {}",
                lr.polygon
            );
            for (c, piece) in pieces.iter().enumerate() {
                let on_some = (0..arr.num_edges()).any(|e| arr.edge_pieces(e).contains(&c));
                let point = matches!(piece, Piece::Segment([a, b]) if a == b);
                assert!(on_some || point, "{name}: piece {c} missing");
            }
            match arr.segments() {
                Some(arrangement) => {
                    assert!(rational, "{name}");
                    arrangement.map().validate().expect("valid planar map");
                    let segs = lr.input_segments(&scene, &s.edges, &s.linear).unwrap();
                    let rebuilt = Arrangement::build(&segs, &[]);
                    assert_eq!(rebuilt.num_faces(), arrangement.num_faces());
                }
                None => {
                    assert!(
                        !rational && lr.conic_edges + lr.irrational_endpoint_edges > 0,
                        "{name}"
                    );
                    assert!(lr.input_segments(&scene, &s.edges, &s.linear).is_none());
                }
            }
        }
    }
}

/// Effects on demand: a point-light scene arranges no linear light's edge and stays on the
/// segment fast path.
#[test]
fn point_lights_build_none() {
    let scene = Scene::load(std::path::Path::new("examples/scenes/boxes.json")).expect("the scene");
    let s = shadows(&scene);
    assert!(s
        .receivers
        .iter()
        .all(|r| r.linear.is_empty() && r.arrangement.segments().is_some()));
}

/// Found by the face-constancy check above on the 34th seeded lattice scene (a known gap until
/// the ends' edges became limits from inside the light, `shadow::limit`): the base of the
/// small box's `x = -1` face stands on the floor, and for `0 < y < 2/3` neither end of the
/// light sees that contact edge (from `a` the box itself hides it, from `b` the tall box), but
/// the light's middle does: floor points just outside see a sliver of the light (from where it
/// crosses the face's plane, `t = 3/8`, to where the tall box hides it), points under the box
/// nothing. The arrangement must separate them.
#[test]
fn a_contact_edge_seen_only_from_the_middle_of_the_light() {
    let mut b = Scene::builder();
    b.add_lamina(vec![p(-5, -5, 0), p(5, -5, 0), p(5, 5, 0), p(-5, 5, 0)])
        .add_box(p(-2, 0, 0), p(-1, 1, 1))
        .add_box(p(1, 1, 0), p(2, 2, 2))
        .add_light(Light::Linear([p(-4, -1, 4), p(4, 4, 5)]));
    let scene = b.build().unwrap();
    let (a, bb) = ends(&scene);
    let s = shadows(&scene);
    let lr = &s.receivers[0];
    assert!(!lr.linear.is_empty(), "the floor");
    let arr = lr.arrangement.segments().expect("rational edges only");
    // just outside the footprint and just inside it, at y = 1/7
    let out = Point2::new([Q::from_ratio(-99, 100), Q::from_ratio(1, 7)]);
    let inside = Point2::new([Q::from_ratio(-101, 100), Q::from_ratio(1, 7)]);
    let bp = |x: &Point2<Q>| backprojection(&scene, &lr.lift(&scene, x), &a, &bb);
    assert_ne!(
        bp(&out),
        bp(&inside),
        "the oracle: a discontinuity along x = -1"
    );
    assert_ne!(
        arr.locate(&out),
        arr.locate(&inside),
        "the arrangement separates the two points"
    );
}

/// Found by the fuzz target `pipeline_f64` (in the filtered mode): a linear light along the
/// top edge of a box, ending at the box's vertex (−6/5, 1, 2). From every point of the light
/// the ray through that vertex runs along the light's own line, so the vertex's "trace" on
/// the box behind is the single point (−1/5, 1, 2) — and at the light's end, where the eye
/// *is* the vertex, there is no ray at all: the pipeline reported an internal inconsistency
/// ("the trace of Vertex(9) misses polygon 8's plane"). Such vertices now cast nothing
/// (`skipped.on_light_line`); the receivers' arrangements pass the backprojection oracle.
#[test]
fn light_along_an_edge_ending_at_its_vertex() {
    let json = r#"{"solids": [
        {"lamina": [[-4, -4, 0], [4, -4, 0], [4, 4, 0], [-4, 4, 0]]},
        {"box": {"min": ["-13/10", 1, 1], "max": ["-6/5", "11/10", 2]}},
        {"box": {"min": ["-1/5", "4/5", 1], "max": ["13/10", "23/10", 3]}}],
      "lights": [{"linear": [["-13/10", 1, 2], ["-6/5", 1, 2]]}]}"#;
    let scene = Scene::from_json_str(json, std::path::Path::new(".")).unwrap();
    let s = shadows(&scene);
    // the light's two ends are the box's vertices (−13/10, 1, 2) and (−6/5, 1, 2); each is
    // a real map vertex seen from the rest of the light, so both are skipped, in each of the
    // intervals between critical points where they appear
    assert!(
        s.linear[0].stats.on_light_line >= 2,
        "{:?}",
        s.linear[0].stats
    );
    let mut n = Checked::default();
    let mut rng = common::raycast::Rng(0xed9e);
    check_backprojection("light along an edge", &scene, &mut rng, &mut n);
    assert!(n.built >= 2 && n.faces >= 4, "{} {}", n.built, n.faces);
}

/// A vertical light ending on the floor beside a box (`tests/linear_ends.rs` derives its end's
/// edges by hand): from the end itself the floor is edge-on, and only the limit from inside the
/// light gives the shadow the box casts along the floor. The arrangements pass the oracle.
#[test]
fn light_ending_on_the_floor() {
    let scene = common::scenes::light_ending_on_the_floor();
    let mut n = Checked::default();
    let mut rng = common::raycast::Rng(0xf100);
    check_backprojection("light ending on the floor", &scene, &mut rng, &mut n);
    // the floor: lit, the footprint, the wedge behind the box and the penumbrae beside it
    assert!(
        n.built >= 1 && n.faces >= 4 && n.separated >= 6,
        "{} {} {}",
        n.built,
        n.faces,
        n.separated
    );
}

/// `draws` deterministic draws of a generator family, each through the backprojection oracle
/// ([`backprojection_failure`]) and then `each(case, scene, shadows)`; asserts that exactly the
/// draws `known_gaps` fail the oracle (so a fix or a new failure both fail the test).
#[cfg(feature = "proptest")]
fn family_through_the_oracle(
    label: &str,
    family: impl proptest::strategy::Strategy<Value = Scene>,
    draws: usize,
    rng: &mut common::raycast::Rng,
    known_gaps: &[usize],
    n: &mut Checked,
    mut each: impl FnMut(usize, &Scene, &Shadows),
) {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let mut failing = Vec::new();
    for case in 0..draws {
        let scene = family.new_tree(&mut runner).unwrap().current();
        let s = shadows(&scene);
        let name = format!("{label}case {case}");
        if let Err(m) = backprojection_failure(&name, &scene, &s, rng, n) {
            failing.push((case, m));
        }
        each(case, &scene, &s);
    }
    let cases: Vec<usize> = failing.iter().map(|(c, _)| *c).collect();
    assert_eq!(cases, known_gaps, "{failing:#?}");
}

/// The generator family `linear_lights` (lights along, above and across box edges, ending at
/// critical points, crossing face planes: degenerate on purpose), 60 deterministic cases,
/// through the backprojection oracle. All pass (the list of known gaps is empty; a listed case
/// that starts passing would fail the test too, so that the list stays true).
///
/// Cases 16 and 19 (the light meets a box's corner inside the light and runs along the box's
/// edge from there) and 47 (a light starting at the corner of a box touching a lower box) were
/// known gaps until touch points (`shadow::touch`) cast the corner's edges as an end's; case 5
/// (boxes touching face to face: the trace of a T-vertex separated two faces that see the same
/// part) until straight contours stopped casting ([`touching_boxes_side_by_side`]).
#[cfg(feature = "proptest")]
#[test]
fn the_linear_lights_family_passes_the_oracle() {
    let mut n = Checked::default();
    // 60 draws with GMP, 30 with the pure-Rust backend (61 s of its CI run at 60)
    let cases = if cfg!(feature = "rug") { 60 } else { 30 };
    family_through_the_oracle(
        "",
        penumbra::generators::linear_lights(),
        cases,
        &mut common::raycast::Rng(0x1ea5),
        &[],
        &mut n,
        |_, _, _| {},
    );
    assert!(
        n.built >= cases && n.faces > 5 * cases && n.separated > 5 * cases,
        "{} {} {}",
        n.built,
        n.faces,
        n.separated
    );
}

/// Coincident critical points (`generators::mirrored_boxes`: boxes and their mirror images
/// in the vertical plane of the light), 24 deterministic draws, against two oracles: the
/// backprojection oracle on every built arrangement, and the mirror `y ↦ -y` — the critical
/// points at each parameter and the floor's arrangement map onto themselves (exact
/// coordinates). The draws must really put two or more critical points at one parameter.
///
/// No known gap (a listed case that passes, or a new failure, would fail the test). Case 16
/// (two boxes sharing the face `x = -2`, the light's end `(-2, 0, 3)` in that face's plane) was
/// one: the trace of a T-vertex of the touching boxes separated two faces seeing the same parts,
/// until straight contours stopped casting ([`touching_boxes_side_by_side`]).
#[cfg(feature = "proptest")]
#[test]
fn coincident_critical_points_of_mirrored_boxes() {
    let mut n = Checked::default();
    let (mut coincident, mut floors) = (0, 0);
    // 24 draws with GMP, 12 with the pure-Rust backend (98 s of its CI run at 24)
    let cases = if cfg!(feature = "rug") { 24 } else { 12 };
    family_through_the_oracle(
        "mirrored ",
        penumbra::generators::mirrored_boxes(),
        cases,
        &mut common::raycast::Rng(0x3177),
        &[],
        &mut n,
        |case, scene, s| {
            for l in &s.linear {
                coincident += common::mirror::check_critical_points(scene, &l.critical);
            }
            for lr in with_linear(s) {
                // the floor's faces (solid 0) are the receivers the mirror maps onto themselves
                if scene.polygons[lr.polygon].solid == 0 {
                    if let Some(arr) = lr.arrangement.segments() {
                        common::mirror::check_arrangement(&format!("mirrored case {case}"), arr);
                        floors += 1;
                    }
                }
            }
        },
    );
    assert!(
        coincident >= cases && floors >= cases * 2 / 3,
        "{coincident} {floors}"
    );
    assert!(
        n.faces > 100 * cases / 24 && n.separated > 100 * cases / 24,
        "{} {}",
        n.faces,
        n.separated
    );
}

/// A linear light and triangle edges on one regulus (`generators::regulus_light`), 24
/// deterministic draws through the backprojection oracle.
#[cfg(feature = "proptest")]
#[test]
fn a_light_and_edges_on_one_regulus() {
    let mut n = Checked::default();
    family_through_the_oracle(
        "regulus ",
        penumbra::generators::regulus_light(),
        24,
        &mut common::raycast::Rng(0x5add1e),
        &[],
        &mut n,
        |_, _, _| {},
    );
    assert!(
        n.faces > 50 && n.separated > 50,
        "{} {} {}",
        n.built,
        n.faces,
        n.separated
    );
}

/// A light lying in the plane `y = 3/5` of a box's face and crossing the face's top edge at
/// `t = 3/5` — a light in a polygon's plane running onto the polygon. The fuzz target
/// `pipeline_f64` found it as an internal inconsistency (`tests/fuzz_regressions.rs`: a trace's
/// end where its construction degenerates is its limit from inside its span); the lower box's
/// top then missed an edge where the edge delimiting the second visible part changes, until
/// touch points (`shadow::touch`) cast the crossing point's edges as an end's.
#[test]
fn a_light_crossing_an_edge_in_its_face_plane() {
    let scene = Scene::from_json_str(CROSSING_AN_EDGE, std::path::Path::new(".")).unwrap();
    let mut n = Checked::default();
    let mut rng = common::raycast::Rng(0xc2);
    let s = check_backprojection(
        "light crossing an edge in its face plane",
        &scene,
        &mut rng,
        &mut n,
    );
    assert!(s.linear[0].stats.touch_points >= 1 && !s.linear[0].touch.is_empty());
    assert!(n.built >= 1 && n.faces >= 10, "{} {}", n.built, n.faces);
}

/// A light along the line of a box's top edge, starting before the box and running onto its
/// corner (the hand-derived scene of `tests/touch.rs`), through the backprojection oracle.
#[test]
fn a_light_running_onto_a_box_corner() {
    let scene = Scene::builder()
        .add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)])
        .add_box(p(0, 0, 0), p(1, 1, 1))
        .add_light(Light::Linear([p(-2, 0, 1), p(1, 0, 1)]))
        .build()
        .unwrap();
    let mut n = Checked::default();
    let mut rng = common::raycast::Rng(0xc0);
    check_backprojection("onto the corner", &scene, &mut rng, &mut n);
    assert!(
        n.built >= 1 && n.separated >= 5,
        "{} {}",
        n.built,
        n.separated
    );
}

/// The scene of [`a_light_crossing_an_edge_in_its_face_plane`].
const CROSSING_AN_EDGE: &str = r#"{"solids": [
    {"lamina": [[-4, -4, 0], [4, -4, 0], [4, 4, 0], [-4, 4, 0]]},
    {"box": {"min": [-1, "3/5", 2], "max": ["1/10", "7/10", 3]}},
    {"box": {"min": [-2, -2, 0], "max": ["-7/10", "-9/10", 1]}},
    {"box": {"min": ["-3/2", "-1/10", 0], "max": ["2/5", 1, 1]}}],
  "lights": [{"linear": [["-3/2", "3/5", "18/5"], ["3/5", "3/5", "13/5"]]}]}"#;

/// The benchmark scene `scene::grid::boxes_under_linear_light(2)` (boxes of heights 1–3 under a
/// slanted light above the grid's corner, crossing face planes) through the oracle.
#[test]
fn boxes_under_a_slanted_linear_light() {
    let scene = penumbra::scene::grid::boxes_under_linear_light(2).unwrap();
    let mut n = Checked::default();
    let mut rng = common::raycast::Rng(0xb0);
    check_backprojection("2×2 boxes", &scene, &mut rng, &mut n);
    assert!(
        n.built >= 1 && n.faces >= 30 && n.separated >= 80,
        "{} {} {}",
        n.built,
        n.faces,
        n.separated
    );
}

/// Two boxes touching face to face (`[-2, -1] × [-1, 0] × [0, 2]` and `[-1, 0] × [-1, 0] ×
/// [0, 2]`) under a light from `(-3, -1, 3)` to `(-2, -2, 1)` (the `linear_lights` family's case
/// 5). Hand-derived: the vertices `(-1, 0, 2)` of both boxes are T-vertices of the union's
/// straight top back edge `y = 0, z = 2`; the light the floor behind it sees is delimited by
/// that line on both sides of their traces, so they must not cast (`straight_contours`), and the
/// floor's faces pass the backprojection oracle (before, a trace of `(-1, 0, 2)` from `(3, 2, 0)`
/// to `(4, 3, 0)` separated two faces that both see `[0, …]` delimited by those edges).
#[test]
fn touching_boxes_side_by_side() {
    let scene = Scene::builder()
        .add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)])
        .add_box(p(-1, -1, 0), p(0, 0, 2))
        .add_box(p(-2, -1, 0), p(-1, 0, 2))
        .add_light(Light::Linear([p(-3, -1, 3), p(-2, -2, 1)]))
        .build()
        .unwrap();
    let mut n = Checked::default();
    let mut rng = common::raycast::Rng(0x5e);
    let s = check_backprojection("side by side", &scene, &mut rng, &mut n);
    let l = &s.linear[0];
    assert!(l.stats.straight_contours >= 1, "{:?}", l.stats);
    let t_vertex = |v: usize| {
        let c = scene.vertices[v].coords();
        c[0] == Q::from_i64_exact(-1) && c[1].is_zero() && c[2] == Q::from_i64_exact(2)
    };
    assert!(
        !l.traced
            .iter()
            .any(|e| matches!(e.generator, TraceGenerator::Vertex(v) if t_vertex(v))),
        "a T-vertex casts"
    );
    assert!(
        n.built >= 1 && n.separated >= 10,
        "{} {}",
        n.built,
        n.separated
    );
}

/// The counted receivers (conic arcs, ends in `Q(√D)`: the face demo, the `regulus_light`
/// family, the linear demos) as faces (`CurveFaces`): as many faces as counted; random points
/// of the receiver, located exactly, see one part of the light per face by the
/// backprojection oracle; every face's sample point lies in it; and every shadow edge between
/// two bounded faces separates different backprojections. At each sample point the report's
/// `light_seen` (`visible_parts`) equals the oracle's parameters; the exact rings the report
/// draws follow their cycles within their bound (sampling).
#[test]
fn counted_receivers_faces_have_constant_backprojection() {
    use proptest::strategy::{Strategy, ValueTree};
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let mut scenes: Vec<(String, Scene)> = scenes().into_iter().take(3).collect();
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]),
    );
    let family = penumbra::generators::regulus_light();
    for k in 0..6 {
        scenes.push((
            format!("regulus_light #{k}"),
            family.new_tree(&mut runner).unwrap().current(),
        ));
    }
    // a large counted floor: 3×3 boxes under a linear light (181 edges, 70 faces; with GMP
    // only: ~4 s there, far longer with the pure-Rust backend in the test profile)
    if cfg!(feature = "rug") {
        scenes.push((
            "3×3 boxes".to_string(),
            penumbra::scene::grid::boxes_under_linear_light(3).expect("the grid"),
        ));
    }
    let mut rng = common::raycast::Rng(0xfa5e);
    let mut n = CountedChecked::default();
    for (name, scene) in &scenes {
        check_counted(name, scene, &shadows(scene), &mut rng, &mut n, 150);
    }
    let CountedChecked {
        receivers,
        faces: faces_checked,
        separated,
        conic_faces,
    } = n;
    assert!(
        receivers >= 5 && faces_checked > 20 && separated > 20 && conic_faces > 0,
        "{receivers} receivers, {faces_checked} faces, {separated} edges, {conic_faces} conic faces"
    );
}

/// What [`check_counted`] checked.
#[derive(Default)]
pub(crate) struct CountedChecked {
    /// Counted receivers.
    pub receivers: usize,
    /// Their bounded faces.
    pub faces: usize,
    /// Shadow edges between two bounded faces seen to separate.
    pub separated: usize,
    /// Faces of receivers with conic arcs.
    pub conic_faces: usize,
}

/// Every counted receiver of `s` (conic arcs, ends in `Q(√D)`) as faces (`CurveFaces`): as
/// many faces as counted; `samples` random points of the receiver, located exactly, see one
/// part of the light per face by the backprojection oracle; every face's sample point lies in it, and the
/// report's `lights` parts there equal the oracle's; every shadow edge between two bounded
/// faces separates different backprojections. Panics on the first failure.
pub(crate) fn check_counted(
    name: &str,
    scene: &Scene,
    s: &Shadows,
    rng: &mut common::raycast::Rng,
    n: &mut CountedChecked,
    samples: usize,
) {
    use penumbra::arrangement::CurveLocation;
    let (a, b) = ends(scene);
    for lr in with_linear(s) {
        let Some(f) = lr.arrangement.curve_faces() else {
            continue;
        };
        let conics = &lr.conic_edges;
        n.receivers += 1;
        let pieces = lr.pieces(scene, &s.edges, &s.linear).expect("pieces");
        let (curves, _, points) = Piece::split(&pieces);
        let counted = CurveArrangement::build(&curves, &points);
        assert_eq!(f.num_faces(), counted.num_faces(), "{name}");
        crate::curve_faces::rings_follow_their_cycles(f, &Q::from_ratio(1, 1000), 1e-6);
        let nb = lr.n_boundary;
        // the receiver's box in the plane
        let pts: Vec<[Q; 2]> = scene
            .polygon_points(lr.polygon)
            .map(|p| {
                penumbra::kernel::drop_axis(p.coords(), lr.axis)
                    .coords()
                    .clone()
            })
            .collect();
        let lo = [0, 1].map(|i| pts.iter().map(|p| p[i].clone()).min().unwrap());
        let hi = [0, 1].map(|i| pts.iter().map(|p| p[i].clone()).max().unwrap());
        const P: i64 = 1_000_003;
        let mut bp: Vec<Option<Backprojection>> = vec![None; f.num_faces()];
        let see = |k: usize, x: &[Q; 2], bp: &mut Vec<Option<Backprojection>>| {
            let got = backprojection(scene, &lr.lift(scene, &Point2::new(x.clone())), &a, &b);
            match &bp[k] {
                None => bp[k] = Some(got),
                Some(first) => assert_eq!(
                    first,
                    &got,
                    "{name}: receiver {}, face {k}: two points see different parts ({:?})",
                    lr.polygon,
                    x.clone().map(|v| v.to_f64())
                ),
            }
        };
        for k in 1..f.num_faces() {
            let x = f.sample_point(k);
            assert_eq!(f.locate(&x), CurveLocation::Face(k), "{name}");
            see(k, &x, &mut bp);
            // what the report lists for the face: visible_parts at its sample point
            let x3 = lr.lift(scene, &Point2::new(x));
            parts_agree(scene, lr, k, &x3, &a, &b).unwrap_or_else(|m| panic!("{name}: {m}"));
        }
        for _ in 0..samples {
            let x = [0, 1].map(|i| {
                let u = Q::from_ratio(1 + (rng.next() % (P as u64 - 2)) as i64, P);
                lo[i].clone() + (hi[i].clone() - lo[i].clone()) * u
            });
            if let CurveLocation::Face(k) = f.locate(&x) {
                if k > 0 {
                    see(k, &x, &mut bp);
                }
            }
        }
        n.faces += f.num_faces() - 1;
        if *conics > 0 {
            n.conic_faces += f.num_faces() - 1;
        }
        let arr = f.arrangement();
        for e in 0..arr.num_edges() {
            if lr
                .arrangement
                .edge_pieces(e)
                .iter()
                .all(|&k| k < nb + lr.shadow.len())
            {
                continue; // the receiver's boundary or point lights' edges only
            }
            let (f1, f2) = (f.face_of_halfedge(2 * e), f.face_of_halfedge(2 * e + 1));
            if f1 == 0 || f2 == 0 || f1 == f2 {
                continue;
            }
            assert_ne!(
                bp[f1], bp[f2],
                "{name}: receiver {}: edge {e} separates faces that see alike",
                lr.polygon
            );
            n.separated += 1;
        }
    }
}

/// The scene of `json` with point lights added at the first linear light's end `a` (the
/// point light's shadow edges overlap that end's limit edges) and at its middle, after the
/// scene's own lights; and the same scene with those point lights only.
pub(crate) fn with_point_lights(json: &str) -> (Scene, Scene) {
    let (mixed, only) = with_point_lights_json(json);
    let load = |v: &str| Scene::from_json_str(v, std::path::Path::new(".")).unwrap();
    (load(&mixed), load(&only))
}

/// The scene files of [`with_point_lights`].
pub(crate) fn with_point_lights_json(json: &str) -> (String, String) {
    let scene = Scene::from_json_str(json, std::path::Path::new(".")).unwrap();
    let (a, b) = ends(&scene);
    let exact = |x: &[Q; 3]| -> serde_json::Value {
        x.iter().map(|c| serde_json::json!(c.to_string())).collect()
    };
    let half = Q::from_ratio(1, 2);
    let mid: [Q; 3] = std::array::from_fn(|i| (a[i].clone() + b[i].clone()) * half.clone());
    let points = [
        serde_json::json!({"point": exact(&a)}),
        serde_json::json!({"point": exact(&mid)}),
    ];
    let mut mixed: serde_json::Value = serde_json::from_str(json).unwrap();
    mixed["lights"]
        .as_array_mut()
        .unwrap()
        .extend(points.clone());
    let mut only: serde_json::Value = serde_json::from_str(json).unwrap();
    only["lights"] = serde_json::Value::Array(points.to_vec());
    (mixed.to_string(), only.to_string())
}

/// Every edge of every receiver's arrangement covered by point lights' edges only separates
/// faces labelled differently for the point lights (their labels moved onto the arrangement
/// holding every light's edges). Returns the number of edges checked.
pub(crate) fn point_edges_separate(name: &str, s: &Shadows) -> usize {
    let mut n = 0;
    for ra in &s.receivers {
        let arr = &ra.arrangement;
        let label = |f: usize| {
            ra.faces
                .iter()
                .find(|g| g.face == f)
                .map(|g| g.lights_seen.clone())
        };
        for e in 0..arr.num_edges() {
            let pieces = arr.edge_pieces(e);
            let point = |&k: &usize| (ra.n_boundary..ra.n_boundary + ra.shadow.len()).contains(&k);
            if !pieces.iter().any(point) || pieces.iter().any(|&k| k < ra.n_boundary) {
                continue;
            }
            if !pieces.iter().all(point) {
                continue;
            }
            let (f1, f2) = arr.edge_faces(e);
            if f1 == 0 || f2 == 0 || f1 == f2 {
                continue;
            }
            assert_ne!(
                label(f1),
                label(f2),
                "{name}: receiver {}: edge {e} of point lights' edges {pieces:?} separates \
                 faces that see the same point lights",
                ra.polygon
            );
            n += 1;
        }
    }
    n
}

/// Point and linear lights on the same receivers: one arrangement holds the boundary and
/// every light's edges (overlaps of a point light's edges with a linear light's end edges
/// merged with their multiplicity); at every face's sample point and at random points the
/// point-light labels agree with exact ray casting, the linear light's with the
/// backprojection oracle (constant on every face, different across its edges); edges of
/// point lights only separate different point-light labels; and the arrangement refines the
/// point lights' own (the same scene without the linear light): random points get the same
/// point-light label in both.
#[test]
fn point_and_linear_lights_share_one_arrangement() {
    use penumbra::arrangement::CurveLocation;
    use penumbra::shadow::point_light_shadows;
    let mut rng = common::raycast::Rng(0x0e1a);
    let mut n = Checked::default();
    let (mut rays, mut separated, mut mixed_overlaps, mut refined) = (0, 0, 0, 0);
    for d in penumbra::io::demo::DEMOS {
        let scene = Scene::from_json_str(d.json, std::path::Path::new(".")).unwrap();
        if !matches!(scene.lights.as_slice(), [Light::Linear(_)]) {
            continue;
        }
        let (mixed, only) = with_point_lights(d.json);
        let s = shadows(&mixed);
        rays += common::raycast::check_faces_by_ray_casting(&mixed, &s);
        rays += common::raycast::check_random_points(&mixed, &s, &mut rng, 40);
        backprojection_failure(d.name, &mixed, &s, &mut rng, &mut n).unwrap();
        separated += point_edges_separate(d.name, &s);
        let p = point_light_shadows(&only, &Options::default()).unwrap();
        for (ra, rp) in s.receivers.iter().zip(&p.receivers) {
            let first_linear = ra.n_boundary + ra.shadow.len();
            for e in 0..ra.arrangement.num_edges() {
                let pieces = ra.arrangement.edge_pieces(e);
                let point = pieces
                    .iter()
                    .any(|&k| (ra.n_boundary..first_linear).contains(&k));
                mixed_overlaps += (point && pieces.iter().any(|&k| k >= first_linear)) as usize;
            }
            let only_arr = rp.arrangement.segments().expect("point lights: segments");
            assert!(ra.arrangement.num_vertices() >= only_arr.num_vertices());
            let corners: Vec<Point2<Q>> = mixed
                .polygon_points(ra.polygon)
                .map(|q| penumbra::kernel::drop_axis(q.coords(), ra.axis))
                .collect();
            for _ in 0..20 {
                // a random convex combination of three corners: inside a convex receiver
                let w = [rng.unit(), rng.unit(), rng.unit()];
                let sum = w[0].clone() + w[1].clone() + w[2].clone();
                let k = corners.len();
                let idx = [0, k / 3, (2 * k) / 3];
                let x: [Q; 2] = std::array::from_fn(|i| {
                    (0..3)
                        .map(|j| corners[idx[j]].coords()[i].clone() * w[j].clone())
                        .fold(Q::from_i64_exact(0), |acc, v| acc + v)
                        / sum.clone()
                });
                let (CurveLocation::Face(f), Location::Face(g)) = (
                    ra.arrangement.locate(&x),
                    only_arr.locate(&Point2::new(x.clone())),
                ) else {
                    continue;
                };
                let (Some(fu), Some(fo)) = (
                    ra.faces.iter().find(|h| h.face == f),
                    rp.faces.iter().find(|h| h.face == g),
                ) else {
                    continue;
                };
                // the point lights come after the scene's own lights in `mixed`
                let shifted: Vec<usize> = fo
                    .lights_seen
                    .iter()
                    .map(|i| i + scene.lights.len())
                    .collect();
                assert_eq!(
                    fu.lights_seen, shifted,
                    "{}: receiver {}: the point lights' labels differ at {x:?}",
                    d.name, ra.polygon
                );
                refined += 1;
            }
        }
    }
    assert!(
        rays > 200 && separated > 10 && mixed_overlaps > 0 && refined > 100 && n.faces > 20,
        "{rays} ray casts, {separated} point edges, {mixed_overlaps} mixed overlaps, \
         {refined} refinement points, {} faces",
        n.faces
    );
}
