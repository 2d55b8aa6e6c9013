//! penumbra against CGAL 5.5 through the `penumbra-cgal` bridge (feature `cgal`):
//! (1) CGAL's own construction-test data, (2) random segment sets, (3) the per-receiver
//! arrangements of point-light scenes, (4) lit regions against the Atherton–Weiler–Greenberg
//! baseline in CGAL's `Polygon_set_2`, (5) CGAL precondition failures arrive as `Err`,
//! (6) the linear lights' receiver arrangements (overlapping shadow edges included).
#![cfg(feature = "cgal")]

use penumbra::arrangement::Arrangement;
use penumbra::compare::cgal as cg;
use penumbra::compare::{ArrangementSummary, Region};
use penumbra::kernel::{Point2, Point3};
use penumbra::num::{parse_rational, RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::{point_light_shadows, Options};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::Path;

type P = Point2<Q>;

const DATA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../shared/testdata/cgal-arrangement-segments/segments"
);

fn compare(segs: &[[P; 2]], pts: &[P]) -> Result<ArrangementSummary, String> {
    let ours = ArrangementSummary::of(&Arrangement::build(segs, pts));
    let theirs = cg::arrangement(segs, pts).map_err(|e| e.to_string())?;
    match ours.first_difference(&theirs) {
        None => Ok(ours),
        Some(d) => Err(d),
    }
}

// ---- (1) CGAL's construction-test data -------------------------------------------------

struct Case {
    segs: Vec<[P; 2]>,
    pts: Vec<P>,
    vef: (usize, usize, usize),
    vertices: Vec<P>,
    edges: Vec<(P, P, usize)>,
}

fn parse_case(text: &str) -> Case {
    let mut t = text.split_ascii_whitespace();
    let mut word = move || t.next().expect("unexpected end of file").to_string();
    let int = |w: &mut dyn FnMut() -> String| -> usize { w().parse().unwrap() };
    let pt = |w: &mut dyn FnMut() -> String| -> P {
        let x = parse_rational::<Q>(&w()).unwrap();
        let y = parse_rational::<Q>(&w()).unwrap();
        P::new([x, y])
    };
    let n = int(&mut word);
    let segs: Vec<[P; 2]> = (0..n).map(|_| [pt(&mut word), pt(&mut word)]).collect();
    let m = int(&mut word);
    let pts: Vec<P> = (0..m).map(|_| pt(&mut word)).collect();
    let (v, e, f) = (int(&mut word), int(&mut word), int(&mut word));
    let vertices = (0..v).map(|_| pt(&mut word)).collect();
    let edges = (0..e)
        .map(|_| {
            let a = pt(&mut word);
            let b = pt(&mut word);
            (a, b, int(&mut word))
        })
        .collect();
    Case {
        segs,
        pts,
        vef: (v, e, f),
        vertices,
        edges,
    }
}

#[test]
fn cgal_test_data_both_implementations() {
    let dir = Path::new(DATA);
    let Ok(rd) = std::fs::read_dir(dir) else {
        println!("NOTICE: {DATA} is absent; skipped");
        return;
    };
    let mut files: Vec<_> = rd
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "txt"))
        .collect();
    files.sort();
    assert_eq!(files.len(), 38);
    for f in files {
        let c = parse_case(&std::fs::read_to_string(&f).unwrap());
        let mut exp_v = c.vertices.clone();
        exp_v.sort_by(penumbra::arrangement::cmp_points);
        let mut exp_edges: Vec<(P, P, usize)> = c
            .edges
            .iter()
            .map(|(a, b, k)| {
                if penumbra::arrangement::cmp_points(a, b).is_gt() {
                    (b.clone(), a.clone(), *k)
                } else {
                    (a.clone(), b.clone(), *k)
                }
            })
            .collect();
        exp_edges.sort_by(|x, y| {
            penumbra::arrangement::cmp_points(&x.0, &y.0)
                .then_with(|| penumbra::arrangement::cmp_points(&x.1, &y.1))
                .then(x.2.cmp(&y.2))
        });
        let ours = ArrangementSummary::of(&Arrangement::build(&c.segs, &c.pts));
        let theirs = cg::arrangement(&c.segs, &c.pts).unwrap();
        for (who, s) in [("ours", &ours), ("cgal", &theirs)] {
            assert_eq!(
                (s.vertices, s.edges, s.faces),
                c.vef,
                "{who} {}",
                f.display()
            );
            let v: Vec<P> = s.points.iter().map(|p| p.0.clone()).collect();
            assert_eq!(v, exp_v, "{who} vertices {}", f.display());
            assert_eq!(s.edge_list, exp_edges, "{who} edges {}", f.display());
        }
        assert_eq!(ours.first_difference(&theirs), None, "{}", f.display());
    }
}

// ---- (2) random segment sets -----------------------------------------------------------

fn grid_case(rng: &mut ChaCha8Rng, n: usize, g: i64) -> (Vec<[P; 2]>, Vec<P>) {
    let pt = |rng: &mut ChaCha8Rng| P::from_i64(rng.gen_range(0..=g), rng.gen_range(0..=g));
    let mut segs = Vec::new();
    while segs.len() < n {
        let a = pt(rng);
        // many axis-parallel and diagonal segments: overlaps, collinear chains, T-junctions
        let b = match rng.gen_range(0..4) {
            0 => P::from_i64(rng.gen_range(0..=g), 0),
            _ => pt(rng),
        };
        let b = if rng.gen_bool(0.3) {
            P::new([a.coords()[0].clone(), b.coords()[1].clone()])
        } else {
            b
        };
        if a != b {
            segs.push([a, b]);
        }
    }
    let pts = (0..rng.gen_range(0..4)).map(|_| pt(rng)).collect();
    (segs, pts)
}

#[test]
fn random_grid_segments_agree() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for case in 0..300 {
        let n = rng.gen_range(1..30);
        let g = rng.gen_range(2..8);
        let (segs, pts) = grid_case(&mut rng, n, g);
        if let Err(d) = compare(&segs, &pts) {
            panic!("grid case {case}: {d}\nsegments {segs:?}\npoints {pts:?}");
        }
    }
}

#[test]
fn random_general_segments_agree() {
    let mut rng = ChaCha8Rng::seed_from_u64(55);
    for case in 0..20 {
        let n = rng.gen_range(10..200);
        let c = |rng: &mut ChaCha8Rng| {
            Q::from_ratio(rng.gen_range(-1_000_000..1_000_000), rng.gen_range(1..1000))
        };
        let segs: Vec<[P; 2]> = (0..n)
            .map(|_| {
                [
                    P::new([c(&mut rng), c(&mut rng)]),
                    P::new([c(&mut rng), c(&mut rng)]),
                ]
            })
            .collect();
        if let Err(d) = compare(&segs, &[]) {
            panic!("general case {case}: {d}");
        }
    }
}

// ---- (3), (4) point-light scenes -------------------------------------------------------

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

fn scenes() -> Vec<(&'static str, Scene)> {
    let floor = || vec![p(-6, -6, 0), p(6, -6, 0), p(6, 6, 0), p(-6, 6, 0)];
    let mut out = Vec::new();
    let mut b = Scene::builder();
    b.add_lamina(floor())
        .add_box(p(0, 0, 0), p(1, 1, 1))
        .add_light(Light::Point(p(3, 2, 5)));
    out.push(("box on floor", b.build().unwrap()));
    let mut b = Scene::builder();
    b.add_lamina(floor())
        .add_box(p(0, 0, 0), p(2, 2, 1))
        .add_box(p(0, 0, 1), p(1, 1, 2))
        .add_box(p(1, 0, 1), p(2, 1, 3))
        .add_light(Light::Point(p(4, 3, 7)))
        .add_light(Light::Point(p(-2, 1, 5)));
    out.push(("stacked boxes, two lights", b.build().unwrap()));
    let mut b = Scene::builder();
    b.add_lamina(floor())
        .add_box(p(0, 0, 0), p(2, 2, 1))
        .add_box(p(0, 0, 1), p(1, 1, 2))
        .add_light(Light::Point(p(2, 2, 1)));
    out.push(("light at a box vertex", b.build().unwrap()));
    let mut b = Scene::builder();
    b.add_lamina(floor())
        .add_box(p(-1, -1, 0), p(0, 0, 2))
        .add_light(Light::Point(p(0, 0, 3)));
    out.push(("light above a top corner", b.build().unwrap()));
    let mut b = Scene::builder();
    b.add_lamina(floor())
        .add_lamina(vec![p(-2, -1, 2), p(1, -1, 3), p(0, 2, 2)])
        .add_lamina(vec![
            p(-3, 0, 1),
            p(0, 0, 1),
            p(0, 1, 1),
            p(-2, 1, 1),
            p(-2, 3, 1),
            p(-3, 3, 1),
        ])
        .add_light(Light::Point(p(1, 1, 6)));
    out.push(("laminae (one non-convex)", b.build().unwrap()));
    out
}

#[test]
fn receiver_arrangements_agree_with_cgal() {
    for (name, scene) in scenes() {
        let s = point_light_shadows(&scene, &Options::default()).unwrap();
        for (r, rec) in s.receivers.iter().enumerate() {
            let segs = rec
                .input_segments(&scene, &s.edges, &s.linear)
                .expect("segments");
            let ours = ArrangementSummary::of(rec.arrangement.segments().expect("segments"));
            assert_eq!(
                ours,
                ArrangementSummary::of(&Arrangement::build(&segs, &[]))
            );
            let theirs = cg::arrangement(&segs, &[]).unwrap();
            if let Some(d) = ours.first_difference(&theirs) {
                panic!("{name}, receiver {r}: {d}");
            }
        }
    }
}

/// (6) The linear lights' receiver arrangements — endpoint, traced and planar shadow edges,
/// overlaps merged with multiplicity — on the linear-light demo scenes and a seeded sample of
/// the `linear_lights` generator family (lights along, above and across box edges: many
/// overlaps): identical to CGAL's `Arrangement_2` with multiplicities.
/// The linear-light demo scenes and 24 seeded draws of the `linear_lights` family.
fn linear_scenes() -> Vec<(String, Scene)> {
    use proptest::strategy::{Strategy, ValueTree};
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let mut scenes: Vec<(String, Scene)> = Vec::new();
    for d in penumbra::io::demo::DEMOS {
        let scene = Scene::from_json_str(d.json, Path::new(".")).unwrap();
        if let [Light::Linear(_)] = scene.lights.as_slice() {
            // and with point lights at an end (its edges overlap the end's limit edges) and
            // at the middle: one arrangement per receiver for lights of both kinds
            let (mixed, _) = crate::linear_arrangement::with_point_lights(d.json);
            scenes.push((d.name.to_string(), scene));
            scenes.push((format!("{} with point lights", d.name), mixed));
        }
    }
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[6; 32]),
    );
    let family = penumbra::generators::linear_lights();
    for k in 0..24 {
        scenes.push((
            format!("linear_lights #{k}"),
            family.new_tree(&mut runner).unwrap().current(),
        ));
    }
    scenes
}

#[test]
fn linear_receiver_arrangements_agree_with_cgal() {
    let scenes = linear_scenes();
    let (mut compared, mut overlapping, mut planar_overlaps, mut mixed_overlaps) = (0, 0, 0, 0);
    for (name, scene) in &scenes {
        let s = penumbra::shadow::scene_shadows(scene, &Options::default()).unwrap();
        for lr in crate::linear_arrangement::with_linear(&s) {
            let (Some(arr), Some(segs)) = (
                lr.arrangement.segments(),
                lr.input_segments(scene, &s.edges, &s.linear),
            ) else {
                continue;
            };
            let ours = ArrangementSummary::of(arr);
            let theirs = cg::arrangement(&segs, &[]).unwrap();
            if let Some(d) = ours.first_difference(&theirs) {
                panic!("{name}, receiver {}: {d}", lr.polygon);
            }
            compared += 1;
            let first_linear = lr.n_boundary + lr.shadow.len();
            let planar = |c: u32| {
                (c as usize) >= first_linear
                    && matches!(
                        lr.linear[c as usize - first_linear],
                        penumbra::shadow::LinearEdgeRef::Planar { .. }
                    )
            };
            let point = |c: u32| (lr.n_boundary..first_linear).contains(&(c as usize));
            for e in 0..arr.num_edges() {
                let cs = arr.edge_curves(e);
                if cs.len() > 1 {
                    overlapping += 1;
                    planar_overlaps += cs.iter().any(|&c| planar(c)) as usize;
                    mixed_overlaps += (cs.iter().any(|&c| point(c))
                        && cs.iter().any(|&c| c as usize >= first_linear))
                        as usize;
                }
            }
        }
    }
    eprintln!(
        "{compared} linear receiver arrangements, {overlapping} overlapping edges, \
         {planar_overlaps} with a planar critical edge, {mixed_overlaps} of a point and a \
         linear light's edges"
    );
    assert!(
        mixed_overlaps > 0,
        "no overlap of a point light's and a linear light's edges"
    );
    assert!(compared >= 30, "only {compared} arrangements compared");
    assert!(overlapping > 0, "no overlapping shadow edges compared");
    assert!(
        planar_overlaps > 0,
        "no overlap of a planar critical edge compared"
    );
}

#[test]
fn lit_regions_equal_awg_baseline() {
    let mut compared = 0;
    for (name, scene) in scenes() {
        let s = point_light_shadows(&scene, &Options::default()).unwrap();
        for (li, l) in scene.lights.iter().enumerate() {
            let Light::Point(eye) = l else { unreachable!() };
            for (r, rec) in s.receivers.iter().enumerate() {
                let Some(awg) = cg::awg_lit_region(&scene, eye.coords(), r).unwrap() else {
                    assert!(rec.faces.iter().all(|f| !f.lights_seen.contains(&li)));
                    continue;
                };
                let ours = Region::lit(rec, li).expect("segments");
                assert_eq!(
                    ours.area2, awg.area2,
                    "{name}: light {li}, receiver {r}: area"
                );
                assert_eq!(
                    ours.corners, awg.corners,
                    "{name}: light {li}, receiver {r}: corners"
                );
                compared += 1;
            }
        }
    }
    assert!(compared > 20, "{compared}");
}

// ---- (5) errors ------------------------------------------------------------------------

#[test]
fn cgal_precondition_failure_is_err() {
    let s = |x: &str, y: &str| penumbra_cgal_point(x, y);
    let bowtie = vec![s("0", "0"), s("2", "2"), s("2", "0"), s("0", "2")];
    let e = penumbra_cgal::lit_region(&bowtie, &[]).unwrap_err();
    assert!(
        e.0.contains("precondition") || e.0.contains("simple"),
        "{e}"
    );
    // clockwise occluder: also CGAL's precondition
    let sq = vec![s("0", "0"), s("4", "0"), s("4", "4"), s("0", "4")];
    let cw = vec![s("1", "1"), s("1", "2"), s("2", "2"), s("2", "1")];
    assert!(penumbra_cgal::lit_region(&sq, &[cw]).is_err());
    // a rejected number and a degenerate segment
    assert!(penumbra_cgal::arrange_segments(&[[s("1/0", "0"), s("1", "1")]], &[]).is_err());
    assert!(penumbra_cgal::arrange_segments(&[[s("1", "1"), s("2/2", "1")]], &[]).is_err());
    // and the process is still fine
    assert!(penumbra_cgal::lit_region(&sq, &[]).is_ok());
}

fn penumbra_cgal_point(x: &str, y: &str) -> penumbra_cgal::PointStr {
    penumbra_cgal::PointStr {
        x: x.into(),
        y: y.into(),
    }
}

// ---- (7) conic-arc arrangements -------------------------------------------------------------

/// Hand-made conic configurations (tests/curve_arrangement.rs) through CGAL's conic traits.
#[test]
fn conic_cases_agree_with_cgal() {
    use crate::curve_arrangement::{circle_halves, ellipse_halves};
    use penumbra::arrangement::{CurveArrangement, ParamCurve};
    let q = |n: i64, d: i64| Q::from_ratio(n, d);
    let seg = |a: (i64, i64), b: (i64, i64)| {
        ParamCurve::segment(&P::from_i64(a.0, a.1), &P::from_i64(b.0, b.1)).unwrap()
    };
    let circle = circle_halves(q(0, 1), q(0, 1), q(1, 1));
    let shifted = circle_halves(q(1, 2), q(1, 3), q(1, 1));
    let ellipse = ellipse_halves(q(2, 1), q(1, 2));
    let cases: Vec<(&str, Vec<ParamCurve>)> = vec![
        ("circle", circle.to_vec()),
        (
            "circle and ellipse",
            [circle.to_vec(), ellipse.to_vec()].concat(),
        ),
        ("two circles", [circle.to_vec(), shifted.to_vec()].concat()),
        (
            "circle, diameter, tangent",
            [
                circle.to_vec(),
                vec![seg((-2, 0), (2, 0)), seg((-2, 1), (2, 1))],
            ]
            .concat(),
        ),
        (
            "all",
            [
                circle.to_vec(),
                shifted.to_vec(),
                ellipse.to_vec(),
                vec![seg((-2, -1), (3, 2))],
            ]
            .concat(),
        ),
    ];
    for (name, curves) in cases {
        let plain = CurveArrangement::build(&curves, &[]);
        assert!(
            !check_against_cgal(name, &curves, &plain),
            "{name}: CGAL failed"
        );
    }
}

/// Splitting arcs at vertical tangents adds as many vertices as edges and no face.
fn same_up_to_splits(
    name: &str,
    plain: &penumbra::arrangement::CurveArrangement,
    split: &penumbra::arrangement::CurveArrangement,
) {
    assert_eq!(plain.num_faces(), split.num_faces(), "{name}");
    assert_eq!(
        split.num_vertices() - plain.num_vertices(),
        split.num_edges() - plain.num_edges(),
        "{name}"
    );
}

/// `curves` turned by the rotation `(c, s) = (a/h, b/h)` of a Pythagorean triple and moved by
/// `(1/3, −2/7)`: the same arrangement (counts, multiplicities, degrees), in a position where
/// no piece is vertical.
fn rotated(
    curves: &[penumbra::arrangement::ParamCurve],
    (a, b, h): (i64, i64, i64),
) -> Vec<penumbra::arrangement::ParamCurve> {
    let (c, s) = (Q::from_ratio(a, h), Q::from_ratio(b, h));
    let (dx, dy) = (Q::from_ratio(1, 3), Q::from_ratio(-2, 7));
    curves
        .iter()
        .map(|k| {
            let [x, y, w] = k.coords();
            let nx = x.scale(&c).sub(&y.scale(&s)).add(&w.scale(&dx));
            let ny = x.scale(&s).add(&y.scale(&c)).add(&w.scale(&dy));
            let [lo, hi] = k.interval();
            penumbra::arrangement::ParamCurve::new([nx, ny, w.clone()], lo.clone(), hi.clone())
                .expect("a rigid motion keeps a curve a curve")
        })
        .collect()
}

/// Our counted arrangement of `curves` against CGAL's conic traits. Where CGAL fails an
/// assertion of its own (seen on the `regulus_light` family; see
/// `cgal_fails_on_two_hyperbolic_arcs_sharing_an_end`), the verdict comes from rotated copies
/// — CGAL must agree with us on one of them, and our arrangement of that copy must count as
/// the original (rigid motions keep the arrangement) — or, when CGAL fails on all of them, from
/// the SymPy oracle (`tests/oracle/curve_arrangement_oracle.py`). Returns whether CGAL failed
/// on the original.
fn check_against_cgal(
    where_: &str,
    curves: &[penumbra::arrangement::ParamCurve],
    ours: &penumbra::arrangement::CurveArrangement,
) -> bool {
    use penumbra::arrangement::CurveArrangement;
    let counts = |a: &CurveArrangement| {
        let mut m: Vec<usize> = a.edges.iter().map(|e| e.curves.len()).collect();
        let mut d: Vec<usize> = a.vertices.iter().map(|v| v.degree).collect();
        m.sort_unstable();
        d.sort_unstable();
        (a.num_vertices(), a.num_edges(), a.num_faces(), m, d)
    };
    let first = match cg::compare_conic(curves) {
        Ok(split) => {
            same_up_to_splits(where_, ours, &split);
            return false;
        }
        Err(e) => e,
    };
    assert!(first.starts_with("CGAL"), "{where_}: {first}");
    for triple in [(3, 4, 5), (5, 12, 13), (8, 15, 17), (7, 24, 25)] {
        let moved = rotated(curves, triple);
        let plain = CurveArrangement::build(&moved, &[]);
        assert_eq!(counts(&plain), counts(ours), "{where_}: rotated {triple:?}");
        if let Ok(split) = cg::compare_conic(&moved) {
            same_up_to_splits(where_, &plain, &split);
            return true;
        }
    }
    // CGAL fails on every copy: the SymPy oracle decides
    let o = (
        ours.num_vertices(),
        ours.num_edges(),
        ours.num_faces(),
        ours.max_multiplicity(),
    );
    assert_eq!(
        crate::common::curve_oracle::sympy_counts(curves),
        o,
        "{where_}: CGAL failed ({first}) and SymPy disagrees"
    );
    true
}

/// Every linear receiver's arrangement counted from the edges' own curves (conic arcs, ends in
/// `Q(√D)`; for rational receivers the same edges again, through their traced maps) against
/// CGAL's conic-traits arrangement of those curves: the linear-light scenes above and seeded
/// draws of the `regulus_light` and `mirrored_boxes` families (where the conic arcs are).
#[test]
fn counted_linear_arrangements_agree_with_cgal_conics() {
    use penumbra::arrangement::CurveArrangement;
    use proptest::strategy::{Strategy, ValueTree};
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let mut scenes = linear_scenes();
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]),
    );
    for (family, f, n) in [
        (
            "regulus_light",
            penumbra::generators::regulus_light().boxed(),
            16,
        ),
        (
            "mirrored_boxes",
            penumbra::generators::mirrored_boxes().boxed(),
            8,
        ),
    ] {
        for k in 0..n {
            scenes.push((
                format!("{family} #{k}"),
                f.new_tree(&mut runner).unwrap().current(),
            ));
        }
    }
    let (mut counted, mut conics, mut rational, mut failed) = (0, 0, 0, 0);
    for (name, scene) in &scenes {
        let s = penumbra::shadow::scene_shadows(scene, &Options::default()).unwrap();
        for lr in crate::linear_arrangement::with_linear(&s) {
            let pieces = lr.pieces(scene, &s.edges, &s.linear).expect("pieces");
            let (curves, _, points) = penumbra::arrangement::Piece::split(&pieces);
            let ours = match lr.arrangement.curve_faces() {
                Some(f) => {
                    counted += 1;
                    f.arrangement().clone()
                }
                None => {
                    rational += 1;
                    CurveArrangement::build(&curves, &points)
                }
            };
            if !points.is_empty() {
                continue; // CGAL's conic traits take no isolated points here
            }
            conics += curves.iter().filter(|k| k.is_conic()).count();
            let where_ = format!("{name}, receiver {}", lr.polygon);
            failed += check_against_cgal(&where_, &curves, &ours) as usize;
        }
    }
    eprintln!(
        "{counted} counted and {rational} rational receivers, {conics} conic arcs; \
         CGAL failed on {failed} (decided on a rotated copy or by SymPy)"
    );
    assert!(
        counted >= 15 && conics >= 40,
        "{counted} counted, {conics} conics"
    );
}

/// Peer data can be wrong, and here the peer fails: CGAL 5.5.1's conic sweep fails an
/// assertion (`sl_iter != m_statusLine.end()`) on two hyperbolic arcs, from the
/// `regulus_light` family, that start at one point (6/19, 221/133) with different tangents
/// and meet nowhere else: SymPy (the resultants of the two parametrizations against the other
/// support, `(2t + 3)(2t + 11)(14t − 13)` and `(2t + 3)(4t + 7)(14t − 13)`, exact roots) puts
/// their only common point in range at `t = 13/14` on both. V 3, E 2, F 1 — ours, and SymPy's.
/// Each arc alone CGAL accepts (and rejects the opposite orientation as unbounded, so the
/// orientations given are CGAL's).
#[test]
fn cgal_fails_on_two_hyperbolic_arcs_sharing_an_end() {
    use penumbra::arrangement::{CurveArrangement, ParamCurve};
    use penumbra::num::{Poly, Surd};
    let pl = |c: &[i64]| Poly::new(c.iter().map(|&v| Q::from_i64_exact(v)).collect());
    let arc = |x: &[i64], y: &[i64], w: &[i64]| {
        ParamCurve::new(
            [pl(x), pl(y), pl(w)],
            Surd::rational(Q::from_ratio(13, 14)),
            Surd::rational(Q::from_i64_exact(1)),
        )
        .unwrap()
    };
    let curves = [
        arc(&[1440, -2880], &[-4680, -2400, 480], &[-1680, -2400]),
        arc(&[-324, -648], &[-4212, -1512, 864], &[-1728, -1296]),
    ];
    let ours = CurveArrangement::build(&curves, &[]);
    let counts = (ours.num_vertices(), ours.num_edges(), ours.num_faces());
    assert_eq!(counts, (3, 2, 1));
    let sympy = crate::common::curve_oracle::sympy_counts(&curves);
    assert_eq!((sympy.0, sympy.1, sympy.2), counts);
    for c in &curves {
        assert!(cg::conic_arrangement(std::slice::from_ref(c)).is_ok());
    }
    match cg::conic_arrangement(&curves) {
        // a CGAL that no longer fails must then agree
        Ok(_) => {
            cg::compare_conic(&curves).expect("agree");
        }
        Err(e) => assert!(e.0.contains("assertion violation"), "{e}"),
    }
}
