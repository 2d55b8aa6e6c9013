//! Our segment stabber against CGAL's `Lines_through_segments_3` test data
//! (`../shared/testdata/cgal-lines-through-segments/`, read in place, GPL-3.0+ fixtures).
//!
//! See `docs/testdata.md`, section "CGAL lines through segments", for the file format, the
//! mapping of our result onto CGAL's six counts, the number reading, and the verdicts.
//!
//! Summary of the mapping (ours -> CGAL count, in CGAL's order
//! `[LINES, ARR_CURVES, ARR_POLYGONS, POINT_3, ARR_ARCS, OVERLAP_SEG_3]`):
//! * isolated line                                   -> LINES
//! * 1-parameter set (regulus, 1-dim plane/congruence pieces, pencil) -> ARR_CURVES, except
//! * a pencil whose apex lies on >= 2 input segments (a "lines through a common point meeting
//!   the remaining segment" set: CGAL's `Through_point_3_segment_3`) -> ARR_ARCS
//! * 2-parameter plane / congruence set              -> ARR_POLYGONS
//! * 2-parameter star (all lines through a point)    -> POINT_3
//! * complex (every segment on one supporting line)  -> OVERLAP_SEG_3
//!
//! Numbers are read as the nearest double (what CGAL's driver did when the expected counts
//! were recorded) AND as exact decimals; every N = 4 file gives the same counts both ways.

use penumbra::kernel::{
    canonical, meets_segment, stab_flats, stab_segments, Component, Family, HPoint, Line, Point3,
    Segment, SegmentComponent, SegmentTransversals, SurdLine, Transversals,
};
use penumbra::num::{cmp_surds, parse_rational, RationalBackend, Surd, Q};
use std::path::{Path, PathBuf};

const DIR: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../shared/testdata/cgal-lines-through-segments"
);

type Counts = [u64; 6];
const LABELS: [&str; 6] = [
    "LINES",
    "ARR_CURVES",
    "ARR_POLYGONS",
    "POINT_3",
    "ARR_ARCS",
    "OVERLAP_SEG_3",
];

// ------------------------------------------------------------------------------------------
// parsing

/// How a decimal of the file becomes a rational.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Reading {
    /// The nearest double (`strtod`, as CGAL's driver), then its exact value.
    Double,
    /// The exact decimal fraction (`0.212428` = 212428/10⁶).
    Decimal,
}

struct Case {
    name: String,
    segs: Vec<Vec<String>>,
    output: Option<Counts>,
    flip: Option<Counts>,
}

fn parse_file(path: &Path) -> Case {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    let mut lines = text.lines();
    let n: usize = lines
        .next()
        .expect("N")
        .trim()
        .parse()
        .expect("N is an integer");
    let segs: Vec<Vec<String>> = (0..n)
        .map(|_| {
            lines
                .next()
                .expect("segment line")
                .split_whitespace()
                .map(String::from)
                .collect()
        })
        .collect();
    let rest: Vec<&str> = lines.collect();
    let block = |i: usize| -> Counts {
        let mut c = [0u64; 6];
        for (k, slot) in c.iter_mut().enumerate() {
            *slot = rest[i + 1 + k]
                .split_whitespace()
                .next()
                .unwrap()
                .parse()
                .expect("count");
        }
        c
    };
    let mut output = None;
    let mut flip = None;
    for (i, l) in rest.iter().enumerate() {
        if l.starts_with("OUTPUT:") {
            output = Some(block(i));
        } else if l.starts_with("AFTER FLIP:") {
            flip = Some(block(i));
        }
    }
    Case {
        name: path.file_name().unwrap().to_string_lossy().into_owned(),
        segs,
        output,
        flip,
    }
}

fn case(name: &str) -> Case {
    parse_file(&Path::new(DIR).join("test_cases").join(name))
}

fn num(t: &str, r: Reading) -> Q {
    match r {
        Reading::Decimal => parse_rational::<Q>(t).unwrap_or_else(|e| panic!("{t}: {e:?}")),
        Reading::Double => {
            Q::from_f64_exact(t.parse::<f64>().unwrap_or_else(|e| panic!("{t}: {e}")))
                .expect("finite")
        }
    }
}

fn segments(c: &Case, r: Reading) -> Vec<Segment<Q>> {
    c.segs
        .iter()
        .map(|v| {
            assert_eq!(v.len(), 6, "{}: segment line {v:?}", c.name);
            let x: Vec<Q> = v.iter().map(|t| num(t, r)).collect();
            Segment {
                p: Point3::new([x[0].clone(), x[1].clone(), x[2].clone()]),
                q: Point3::new([x[3].clone(), x[4].clone(), x[5].clone()]),
            }
        })
        .collect()
}

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

fn sl(l: &Line<Q>) -> SurdLine<Q> {
    l.to_surd()
}

// ------------------------------------------------------------------------------------------
// mapping our answer onto CGAL's six counts

fn on_segment(x: &Point3<Q>, s: &Segment<Q>) -> bool {
    if s.p == s.q {
        return x == &s.p;
    }
    // on the supporting line and between the endpoints: (x - p)·(x - q) <= 0
    let a = x.sub(&s.p);
    let b = x.sub(&s.q);
    let dot =
        a[0].clone() * b[0].clone() + a[1].clone() * b[1].clone() + a[2].clone() * b[2].clone();
    Line::through(&s.p, &s.q).unwrap().contains(x) && dot <= Q::from_i64_exact(0)
}

/// Asserts that every reported line (and every set's sample) meets every segment, exactly.
fn check_meets(segs: &[Segment<Q>], t: &SegmentTransversals<Q>, what: &str) {
    let lines: Vec<SurdLine<Q>> = match t {
        SegmentTransversals::Finite(v) => v.clone(),
        SegmentTransversals::Infinite(c) => c
            .iter()
            .map(|c| match c {
                SegmentComponent::Line(l) => l.clone(),
                SegmentComponent::Set { sample, .. } => sl(sample),
            })
            .collect(),
    };
    for l in &lines {
        for (k, s) in segs.iter().enumerate() {
            assert!(
                meets_segment(l, s),
                "{what}: reported transversal {l:?} misses segment {k}"
            );
        }
    }
}

fn counts(segs: &[Segment<Q>], t: &SegmentTransversals<Q>) -> Counts {
    let mut c = [0u64; 6];
    let comps: Vec<SegmentComponent<Q>> = match t {
        SegmentTransversals::Finite(v) => v.iter().cloned().map(SegmentComponent::Line).collect(),
        SegmentTransversals::Infinite(c) => c.clone(),
    };
    // pencils of the supporting lines, to find the apex of a pencil piece
    let flats: Vec<_> = segs.iter().map(|s| s.flat()).collect();
    let pencils: Vec<(Point3<Q>, penumbra::kernel::Plane<Q>)> = match stab_flats(&flats).unwrap() {
        Transversals::Infinite(v) => v
            .into_iter()
            .filter_map(|c| match c {
                Component::Family(Family::Pencil { apex, plane, .. }) => Some((apex, plane)),
                _ => None,
            })
            .collect(),
        Transversals::Finite(_) => vec![],
    };
    for comp in &comps {
        let slot = match comp {
            SegmentComponent::Line(_) => 0,
            SegmentComponent::Set {
                family,
                dimension,
                sample,
            } => match (*family, *dimension) {
                ("pencil", 1) => {
                    let (apex, _) = pencils
                        .iter()
                        .find(|(a, pl)| sample.contains(a) && pl.contains_line(sample))
                        .expect("a pencil piece lies in a pencil of the supporting lines");
                    if segs.iter().filter(|s| on_segment(apex, s)).count() >= 2 {
                        4
                    } else {
                        1
                    }
                }
                ("star", 2) => 3,
                ("complex", _) => 5,
                (_, 1) => 1,
                (_, _) => 2, // plane / congruence / star+plane 2-dim sets
            },
        };
        c[slot] += 1;
    }
    c
}

fn solve(segs: &[Segment<Q>], what: &str) -> (SegmentTransversals<Q>, Counts) {
    let t = stab_segments(segs).unwrap_or_else(|e| panic!("{what}: {e}"));
    check_meets(segs, &t, what);
    let c = counts(segs, &t);
    (t, c)
}

// ------------------------------------------------------------------------------------------
// N = 4: the expected table

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Verdict {
    /// Our counts equal the OUTPUT block (and the AFTER FLIP block when it is the same).
    Output,
    /// Our counts equal the AFTER FLIP block, not the OUTPUT block.
    Flip,
    /// Neither block: a recorded disagreement, decided in a proof test below.
    Ours(Counts),
}

/// Every N = 4 file whose OUTPUT and AFTER FLIP blocks differ, or where we disagree with OUTPUT.
/// All other N = 4 files must match OUTPUT exactly. The reason for each entry is in the proof
/// test named after it. "Representation" means: the set of transversals is the same for both
/// orders (it does not depend on the order of the input), so two different blocks are two
/// different CGAL encodings of one set, and only one can count its connected pieces.
const TABLE: &[(&str, Verdict)] = &[
    // one isolated line (the x-axis through the two points); CGAL's OUTPUT encodes it as a
    // degenerate curve. The same four inputs reversed are 4_lines_L3_contains_P1_P2 below,
    // whose OUTPUT block says 1 line: CGAL agrees with itself only up to order.
    ("4_lines_2points.tst", Verdict::Flip),
    ("4_lines_L3_contains_P1_P2.tst", Verdict::Output),
    // one pencil interval; AFTER FLIP splits it into 2 x-monotone curves
    ("4_segs_3_intersect.tst", Verdict::Output),
    // one isolated line (proof_common_end_point); AFTER FLIP reports a curve
    ("4_segs_common_end_point.tst", Verdict::Output),
    ("4_segs_split_face13.tst", Verdict::Output),
    // one pencil interval; AFTER FLIP splits it into 3 curves
    ("4_segs_point_on_sphere.tst", Verdict::Output),
    // the same four segments as 4_segs_point_on_sphere, permuted: one connected pencil interval
    // and nothing else (proof_point_on_sphere2). CGAL says 1 line + 2 curves / 2 curves.
    (
        "4_segs_point_on_sphere2.tst",
        Verdict::Ours([0, 1, 0, 0, 0, 0]),
    ),
    // one pencil interval, no isolated line (proof_split_face_9_to_12); OUTPUT adds 1 line
    ("4_segs_split_face9.tst", Verdict::Flip),
    ("4_segs_split_face10.tst", Verdict::Flip),
    ("4_segs_split_face11.tst", Verdict::Flip),
    ("4_segs_split_face12.tst", Verdict::Flip),
    // two "point + segment" pencils sharing the line BC (proof_debug_two_arcs); AFTER FLIP
    // reports their (connected) union as one curve
    ("4_segs_debug.tst", Verdict::Output),
];

fn n4_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(Path::new(DIR).join("test_cases"))
        .expect("test data folder")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "tst"))
        .collect();
    files.push(Path::new(DIR).join("4_segs_debug.tst"));
    files.sort();
    files
}

#[test]
fn n4_all_files_match_cgal_counts() {
    let mut seen = 0;
    let mut report = Vec::new();
    let mut failures = Vec::new();
    let mut table_hits = Vec::new();
    for f in n4_files() {
        let c = parse_file(&f);
        if c.segs.len() != 4 {
            continue;
        }
        let Some(out) = c.output else { continue };
        seen += 1;
        let (_, ours) = solve(&segments(&c, Reading::Double), &c.name);
        let (_, ours_dec) = solve(&segments(&c, Reading::Decimal), &c.name);
        assert_eq!(
            ours, ours_dec,
            "{}: the two readings of the numbers disagree",
            c.name
        );
        let got = if ours == out {
            Verdict::Output
        } else if c.flip == Some(ours) {
            Verdict::Flip
        } else {
            Verdict::Ours(ours)
        };
        let expected = TABLE.iter().find(|(n, _)| *n == c.name).map(|(_, v)| *v);
        match expected {
            Some(v) => {
                table_hits.push(c.name.clone());
                if v != got {
                    failures.push(format!("{}: table says {v:?}, got {got:?}", c.name));
                }
            }
            None => {
                if got != Verdict::Output {
                    failures.push(format!(
                        "{}: ours {ours:?}, OUTPUT {out:?}, FLIP {:?}",
                        c.name, c.flip
                    ));
                }
                if c.flip.is_some_and(|fl| fl != out) {
                    failures.push(format!(
                        "{}: OUTPUT and AFTER FLIP differ but the file is not in TABLE",
                        c.name
                    ));
                }
            }
        }
        report.push(format!(
            "{:45} ours {ours:?} OUTPUT {out:?} FLIP {:?} -> {got:?}",
            c.name, c.flip
        ));
    }
    println!("counts are {LABELS:?}\n{}", report.join("\n"));
    assert_eq!(
        seen, 79,
        "79 N = 4 files with an OUTPUT block (78 in test_cases/ + 4_segs_debug.tst)"
    );
    for (n, _) in TABLE {
        assert!(
            table_hits.iter().any(|h| h == n),
            "TABLE entry {n} not found in the data"
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

// ------------------------------------------------------------------------------------------
// N = 4: independent proofs for the table entries

/// Independent scan of the pencil of lines through `apex` (in the plane y = 0) against the
/// segments, using only exact `meets_segment` on explicitly built lines.
///
/// The member with direction u(t) = (1, 0, t) (u(∞) = (0, 0, 1)) meets a segment of y = 0 not
/// containing the apex iff u(t) lies in the angle the segment subtends; that can only change
/// at the directions of the endpoints and the segment's own direction. A segment crossing
/// y = 0 at the apex is met by every member. So the membership of every critical t and of one
/// t strictly between consecutive ones (and beyond both ends, and ∞) is the whole answer.
/// Returns (isolated members, intervals) counted circularly on the projective line of t.
fn pencil_scan_y0(apex: &Point3<Q>, segs: &[Segment<Q>]) -> (usize, usize) {
    let zero = Q::from_i64_exact(0);
    assert_eq!(apex.coord(1), &zero);
    let mut crit: Vec<Q> = Vec::new();
    for s in segs {
        for e in [&s.p, &s.q] {
            if e.coord(1) == &zero && e != apex {
                let dx = e.coord(0).clone() - apex.coord(0).clone();
                if dx != zero {
                    crit.push((e.coord(2).clone() - apex.coord(2).clone()) / dx);
                }
            }
        }
        let d = s.q.sub(&s.p);
        if d[1] == zero && d[0] != zero {
            crit.push(d[2].clone() / d[0].clone());
        }
    }
    crit.sort();
    crit.dedup();
    let member = |t: Option<&Q>| -> bool {
        let one = Q::from_i64_exact(1);
        let u = match t {
            Some(t) => [one, zero.clone(), t.clone()],
            None => [zero.clone(), zero.clone(), one],
        };
        let q = apex.add_scaled(&Q::from_i64_exact(1), &u);
        let l = sl(&Line::through(apex, &q).unwrap());
        segs.iter().all(|s| meets_segment(&l, s))
    };
    // circular cells: point c0, (c0,c1), c1, ..., c_last, (c_last, +inf), inf, (-inf, c0)
    let two = Q::from_i64_exact(2);
    let mut cells: Vec<(bool, bool)> = Vec::new(); // (is_point, member)
    for (i, c) in crit.iter().enumerate() {
        cells.push((true, member(Some(c))));
        if let Some(n) = crit.get(i + 1) {
            cells.push((
                false,
                member(Some(&((c.clone() + n.clone()) / two.clone()))),
            ));
        }
    }
    let last = crit.last().cloned().unwrap_or_else(|| zero.clone());
    let first = crit.first().cloned().unwrap_or_else(|| zero.clone());
    cells.push((false, member(Some(&(last + Q::from_i64_exact(1))))));
    cells.push((true, member(None)));
    cells.push((false, member(Some(&(first - Q::from_i64_exact(1))))));
    let n = cells.len();
    if cells.iter().all(|c| c.1) {
        return (0, 1);
    }
    let start = (0..n).find(|&i| !cells[i].1).unwrap();
    let (mut iso, mut ivs) = (0, 0);
    let mut run: Vec<bool> = Vec::new();
    for k in 1..=n {
        let (pt, m) = cells[(start + k) % n];
        if m {
            run.push(pt);
        } else if !run.is_empty() {
            if run.len() == 1 && run[0] {
                iso += 1;
            } else {
                ivs += 1;
            }
            run.clear();
        }
    }
    (iso, ivs)
}

/// For three segments in y = 0 and a fourth crossing y = 0: checks exactly that every
/// transversal lies in the pencil at the crossing point P (the three supporting lines are not
/// concurrent, so a transversal not in y = 0 would have to cross y = 0 on all three at once),
/// and returns P.
fn coplanar_three_and_crossing(segs: &[Segment<Q>], crossing: usize) -> Point3<Q> {
    let zero = Q::from_i64_exact(0);
    let plane: Vec<usize> = (0..4).filter(|&k| k != crossing).collect();
    for &k in &plane {
        assert!(
            segs[k].p.coord(1) == &zero && segs[k].q.coord(1) == &zero,
            "segment {k} in y = 0"
        );
    }
    let s = &segs[crossing];
    let (y0, y1) = (s.p.coord(1).clone(), s.q.coord(1).clone());
    assert!(
        y0.clone() * y1.clone() < zero,
        "the fourth segment crosses y = 0 strictly inside"
    );
    // P = p + t (q - p) with t = y0 / (y0 - y1)
    let t = y0.clone() / (y0 - y1);
    let apex = s.p.add_scaled(&t, &s.q.sub(&s.p));
    // not concurrent: the three supporting lines have no common point
    let l: Vec<Line<Q>> = plane
        .iter()
        .map(|&k| Line::through(&segs[k].p, &segs[k].q).unwrap())
        .collect();
    let common = l[0]
        .meet_line(&l[1])
        .map(|x| l[2].contains_h(&x))
        .unwrap_or(false)
        || l[0]
            .meet_line(&l[2])
            .map(|x| l[1].contains_h(&x))
            .unwrap_or(false);
    assert!(
        !common,
        "the three coplanar supporting lines are not concurrent"
    );
    apex
}

#[test]
fn reading_sixteen_elevenths() {
    // 4_lines_3_on_the_same_plane.tst writes 1.454545, most likely the 16/11 of
    // 8_lines_at_example.tst: the third reading of that endpoint gives the same counts.
    let c = case("4_lines_3_on_the_same_plane.tst");
    assert_eq!(c.segs[2][5], "1.454545");
    let mut s = segments(&c, Reading::Decimal);
    s[2].q = Point3::new([
        Q::from_i64_exact(2),
        Q::from_i64_exact(0),
        Q::from_ratio(16, 11),
    ]);
    assert_eq!(solve(&s, "16/11").1, c.output.unwrap());
    assert_eq!(
        solve(&segments(&c, Reading::Double), "double").1,
        c.output.unwrap()
    );
}

#[test]
fn proof_point_on_sphere2() {
    // Segments (in the file's order): s1 (5,0,6)-(4,0,-5), s2 (8,0,6)-(-3,0,-4),
    // s3 (3,2,-5)-(3,-1,-5), s4 (14,0,-9)-(-1,0,6): the set of 4_segs_point_on_sphere.tst
    // permuted. s1, s2, s4 lie in y = 0 and are not concurrent; s3 crosses y = 0 at
    // P = (3,0,-5). Every transversal lies in y = 0 (it meets three non-concurrent lines of
    // the plane) and so passes through P. Seen from P (directions (dx, dz)), s4 covers the
    // angles [-20.0°, 110.0°], s2 [65.6°, 170.5°], s1 [0°, 79.7°] (mod 180°); their common
    // part is the single interval [65.6°, 79.7°] (between the directions to (8,0,6) and to
    // (5,0,6)). So: one connected 1-parameter set, no isolated line.
    // CGAL: OUTPUT 1 line + 2 curves, AFTER FLIP 2 curves, and for the same set in the order
    // of 4_segs_point_on_sphere.tst 1 curve / 3 curves: its counts are pieces of its own
    // parametrisation. Verdict: ours (1 connected set) is right; CGAL's "1 line" is not an
    // isolated transversal.
    let c = case("4_segs_point_on_sphere2.tst");
    let s = segments(&c, Reading::Double);
    let apex = coplanar_three_and_crossing(&s, 2);
    assert_eq!(apex, p(3, 0, -5));
    assert_eq!(pencil_scan_y0(&apex, &s), (0, 1));
    // endpoints of the interval: the lines from P through (8,0,6) and through (5,0,6)
    for e in [p(8, 0, 6), p(5, 0, 6)] {
        let l = sl(&Line::through(&apex, &e).unwrap());
        assert!(s.iter().all(|x| meets_segment(&l, x)));
    }
    // the same set as 4_segs_point_on_sphere.tst, where CGAL's OUTPUT says 1 curve
    let c0 = case("4_segs_point_on_sphere.tst");
    let mut a = segments(&c0, Reading::Double);
    let mut b = s.clone();
    let key = |x: &Segment<Q>| format!("{:?}", x);
    a.sort_by_key(key);
    b.sort_by_key(key);
    assert_eq!(a, b);
    assert_eq!(solve(&s, &c.name).1, [0, 1, 0, 0, 0, 0]);
}

#[test]
fn proof_split_face_9_to_12() {
    // 4_segs_split_face9: s1 (1,0,1)-(7,0,7), s2 (0,0,7)-(3,0,1), s3 (2,0,5)-(2,0,6),
    // s4 (3,0,-5)-(20,2,-2). s1..s3 in y = 0, supporting lines z = x, z = 7 - 2x, x = 2: not
    // concurrent. s4 touches y = 0 only at its endpoint P = (3,0,-5) (its other endpoint has
    // y = 2). Every transversal lies
    // in y = 0, passes through P, and its direction from P must hit s3, i.e. lie between
    // (-1, 10) and (-1, 11) (95.19°..95.71°), which is inside s1's range [71.6°, 108.4°] and
    // s2's [90°, 104.0°]: one interval, no isolated line. 10, 11, 12 are the same segments
    // with endpoints swapped. CGAL's OUTPUT (1 line + 1 curve) reports an extra line that is
    // not an isolated transversal; AFTER FLIP (1 curve) agrees with us.
    for name in [
        "4_segs_split_face9.tst",
        "4_segs_split_face10.tst",
        "4_segs_split_face11.tst",
        "4_segs_split_face12.tst",
    ] {
        let c = case(name);
        let s = segments(&c, Reading::Double);
        let apex = p(3, 0, -5);
        assert!(s[3].p == apex, "{name}: s4 starts at P");
        let l: Vec<Line<Q>> = (0..3)
            .map(|k| Line::through(&s[k].p, &s[k].q).unwrap())
            .collect();
        let m = l[0].meet_line(&l[1]).unwrap();
        assert!(!l[2].contains_h(&m), "{name}: not concurrent");
        // s4 leaves y = 0 at P: a transversal in y = 0 meets s4 only at P; one not in y = 0
        // meets y = 0 in one point, which would have to lie on three non-concurrent lines
        assert!(s[3].q.coord(1) != &Q::from_i64_exact(0));
        assert_eq!(pencil_scan_y0(&apex, &s), (0, 1), "{name}");
        assert_eq!(solve(&s, name).1, [0, 1, 0, 0, 0, 0]);
    }
}

#[test]
fn proof_common_end_point() {
    // 4_segs_common_end_point: s1 (10,0,3)-(3,0,-6), s2 (7,0,7)-(-3,0,-6), s3 (3,0,3)-(3,0,40)
    // in y = 0 (supporting lines not concurrent), s4 (3,0,-5)-(20,2,-2) leaves y = 0 at
    // P = (3,0,-5). A transversal passes through P in y = 0; to meet s3 (x = 3, z >= 3) it
    // must be the line x = 3 itself (any other line through P meets x = 3 only at P, z = -5).
    // x = 3 meets s1 at its endpoint (3,0,-6) and s2 at (3,0,9/5): exactly one isolated line.
    // 4_segs_split_face13 is the same with s1 = (2,0,3)-(3,0,-6): the same argument.
    for name in ["4_segs_common_end_point.tst", "4_segs_split_face13.tst"] {
        let s = segments(&case(name), Reading::Double);
        assert_eq!(pencil_scan_y0(&p(3, 0, -5), &s), (1, 0), "{name}");
        let x3 = sl(&Line::through(&p(3, 0, -5), &p(3, 0, 0)).unwrap());
        assert!(s.iter().all(|x| meets_segment(&x3, x)));
        assert_eq!(solve(&s, name).1, [1, 0, 0, 0, 0, 0]);
    }
}

#[test]
fn proof_two_points() {
    // 4_lines_2points: s (0,0,0)-(5,5,5), s (3,0,0)-(4,0,0), points (1,0,0), (2,0,0). A
    // transversal passes through both points: it is the x-axis, which contains the second
    // segment and meets the first at the origin. Exactly one line; it is isolated (a line is
    // fixed by two of its points). CGAL's OUTPUT "1 curve" is its encoding of a line lying
    // on an input; the reversed file 4_lines_L3_contains_P1_P2 gets "1 line" from CGAL.
    let s = segments(&case("4_lines_2points.tst"), Reading::Double);
    let x = sl(&Line::through(&p(1, 0, 0), &p(2, 0, 0)).unwrap());
    assert!(s.iter().all(|q| meets_segment(&x, q)));
    let (t, c) = solve(&s, "4_lines_2points");
    assert_eq!(c, [1, 0, 0, 0, 0, 0]);
    let SegmentTransversals::Finite(v) = t else {
        panic!()
    };
    assert!(v[0].same_line(&x));
    let key = |x: &Segment<Q>| format!("{x:?}");
    let mut r = segments(&case("4_lines_L3_contains_P1_P2.tst"), Reading::Double);
    let mut s2 = s.clone();
    r.sort_by_key(key);
    s2.sort_by_key(key);
    assert_eq!(r, s2, "the two files are one input in two orders");
}

#[test]
fn proof_debug_two_arcs() {
    // 4_segs_debug: with A = (8.66791, ...), B = (4.80709, ...), C = (0.20463, ...),
    // D = (-6.8155, ...): s1 = AB, s2 = CB, s3 = DC, s4 = CD (= s3). The supporting lines
    // L1, L2 meet at B; L2, L3 at C. Transversals of L1, L2, L3: lines through B meeting L3
    // (the pencil at B in plane(B, L3)) and lines of plane(L1, L2) through L3 ∩ plane = C
    // (the pencil at C). Cut to the segments: lines through B meeting segment DC, and lines
    // through C meeting segment AB: two "point + segment" sets, CGAL's OUTPUT "2 arcs".
    // Both contain the line BC, so their union is connected: CGAL's AFTER FLIP reports it as
    // 1 curve. Our solver reports the two family pieces separately (it does not merge pieces
    // of different families that share a line), which matches the OUTPUT block.
    for r in [Reading::Double, Reading::Decimal] {
        let s = segments(&parse_file(&Path::new(DIR).join("4_segs_debug.tst")), r);
        let (b, c) = (s[0].q.clone(), s[1].p.clone());
        assert_eq!(s[1].q, b);
        assert_eq!(s[2].q, c);
        assert_eq!(
            (s[3].p.clone(), s[3].q.clone()),
            (s[2].q.clone(), s[2].p.clone())
        );
        let bc = sl(&Line::through(&b, &c).unwrap());
        assert!(
            s.iter().all(|x| meets_segment(&bc, x)),
            "BC is a transversal"
        );
        let (t, cnt) = solve(&s, "4_segs_debug");
        assert_eq!(cnt, [0, 0, 0, 0, 2, 0]);
        let SegmentTransversals::Infinite(v) = t else {
            panic!()
        };
        let samples: Vec<Line<Q>> = v
            .iter()
            .map(|x| match x {
                SegmentComponent::Set { sample, .. } => sample.clone(),
                _ => panic!(),
            })
            .collect();
        // one piece through B, one through C, and BC lies in both pencils
        assert!(samples.iter().any(|l| l.contains(&b)) && samples.iter().any(|l| l.contains(&c)));
    }
}

// ------------------------------------------------------------------------------------------
// N > 4: transversals of every 4-subset

struct Enumeration {
    /// Isolated lines summed over the 4-subsets.
    lines: usize,
    /// Isolated lines, each with the number of the N inputs it meets.
    found: Vec<(SurdLine<Q>, usize, [usize; 4])>,
    /// Sets (family, dimension, subset).
    sets: Vec<(&'static str, usize, [usize; 4], Line<Q>)>,
}

fn enumerate4(s: &[Segment<Q>]) -> Enumeration {
    let n = s.len();
    let mut e = Enumeration {
        lines: 0,
        found: vec![],
        sets: vec![],
    };
    for a in 0..n {
        for b in a + 1..n {
            for c in b + 1..n {
                for d in c + 1..n {
                    let idx = [a, b, c, d];
                    let q = idx.map(|i| s[i].clone());
                    let t = stab_segments(&q).unwrap_or_else(|err| panic!("{idx:?}: {err}"));
                    check_meets(&q, &t, &format!("subset {idx:?}"));
                    let comps = match t {
                        SegmentTransversals::Finite(v) => {
                            v.into_iter().map(SegmentComponent::Line).collect()
                        }
                        SegmentTransversals::Infinite(v) => v,
                    };
                    for x in comps {
                        match x {
                            SegmentComponent::Line(l) => {
                                e.lines += 1;
                                let k = s.iter().filter(|x| meets_segment(&l, x)).count();
                                e.found.push((l, k, idx));
                            }
                            SegmentComponent::Set {
                                family,
                                dimension,
                                sample,
                            } => e.sets.push((family, dimension, idx, sample)),
                        }
                    }
                }
            }
        }
    }
    e
}

fn same_line_any_field(a: &SurdLine<Q>, b: &SurdLine<Q>) -> bool {
    let (Some((p, d)), Some((q, e))) = (canonical(a), canonical(b)) else {
        return false;
    };
    (0..3).all(|i| cmp_surds(&p[i], &q[i]).is_eq() && cmp_surds(&d[i], &e[i]).is_eq())
}

fn distinct(lines: &[SurdLine<Q>]) -> Vec<SurdLine<Q>> {
    let mut out: Vec<SurdLine<Q>> = Vec::new();
    for l in lines {
        if !out.iter().any(|x| same_line_any_field(x, l)) {
            out.push(l.clone());
        }
    }
    out
}

/// The generic N > 4 files: no sets; every line meets exactly four inputs, so the sum over
/// 4-subsets is also the number of distinct lines meeting at least four inputs.
fn generic(name: &str, take: Option<usize>, expected: usize) -> Enumeration {
    let c = case(name);
    let mut s = segments(&c, Reading::Double);
    if let Some(k) = take {
        s.truncate(k);
    } else {
        let out = c.output.expect("OUTPUT block");
        assert_eq!(out, [expected as u64, 0, 0, 0, 0, 0], "{name}: CGAL block");
        if let Some(f) = c.flip {
            assert_eq!(f, out, "{name}: AFTER FLIP block");
        }
    }
    let e = enumerate4(&s);
    assert!(e.sets.is_empty(), "{name}: no sets expected");
    for (_, k, idx) in &e.found {
        assert_eq!(*k, 4, "{name}: line of {idx:?} meets {k} inputs");
    }
    assert_eq!(e.lines, expected, "{name}: 4-subset transversal count");
    e
}

#[test]
fn n_gt_4_small_generic_files() {
    generic("5_segs_parallel.tst", None, 3);
    generic("6_lines_L3_intersects_both_L1_L2.tst", None, 3);
    generic("6_lines_hyp_tangent_at_0_1.tst", None, 2);
    generic("6_lines_parallel.tst", None, 3);
    generic("11_lines_2_parallel.tst", None, 39);
}

#[test]
fn n14_lines_and_its_10_line_prefix() {
    generic("14_lines.tst", None, 30);
    // 10_lines_expected_output: 13 rows for the first 10 segments of 14_lines.tst
    let rows = expected_rows("10_lines_expected_output");
    assert_eq!(rows.len(), 13);
    let e = generic("14_lines.tst", Some(10), 13);
    match_rows(&e, &rows, "10_lines_expected_output");
}

/// Rows `(x,y,z)\t\t(x,y,z)` of a `*_expected_output` file.
fn expected_rows(name: &str) -> Vec<[[f64; 3]; 2]> {
    let text = std::fs::read_to_string(Path::new(DIR).join("test_cases").join(name)).unwrap();
    text.lines()
        .filter(|l| l.trim_start().starts_with('('))
        .map(|l| {
            let v: Vec<f64> = l
                .split(['(', ')', ',', '\t'])
                .filter(|t| !t.trim().is_empty())
                .map(|t| t.trim().parse::<f64>().unwrap())
                .collect();
            assert_eq!(v.len(), 6, "{l}");
            [[v[0], v[1], v[2]], [v[3], v[4], v[5]]]
        })
        .collect()
}

/// Matches each row (two far points printed with 6 digits) to a distinct line of ours: the
/// distance of both points from our line, relative to their size, must be small.
fn match_rows(e: &Enumeration, rows: &[[[f64; 3]; 2]], what: &str) {
    let ours: Vec<([f64; 3], [f64; 3])> = e
        .found
        .iter()
        .map(|(l, _, _)| {
            let (p, d) = canonical(l).unwrap();
            (p.clone().map(|x| x.to_f64()), d.clone().map(|x| x.to_f64()))
        })
        .collect();
    let dist = |x: &[f64; 3], (p, d): &([f64; 3], [f64; 3])| -> f64 {
        let v = [x[0] - p[0], x[1] - p[1], x[2] - p[2]];
        let dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        let t = (v[0] * d[0] + v[1] * d[1] + v[2] * d[2]) / dd;
        let r = [v[0] - t * d[0], v[1] - t * d[1], v[2] - t * d[2]];
        (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt()
            / (1.0 + x.iter().map(|c| c.abs()).fold(0.0, f64::max))
    };
    let mut used = vec![false; ours.len()];
    for (i, row) in rows.iter().enumerate() {
        let best = (0..ours.len())
            .filter(|&j| !used[j])
            .map(|j| (j, dist(&row[0], &ours[j]).max(dist(&row[1], &ours[j]))))
            .min_by(|a, b| a.1.partial_cmp(&b.1).unwrap())
            .unwrap_or_else(|| panic!("{what}: row {i} has no line left"));
        assert!(
            best.1 < 1e-4,
            "{what}: row {i} {row:?}: nearest line off by {:e}",
            best.1
        );
        used[best.0] = true;
    }
}

#[test]
fn n20_lines() {
    // ~16 s in a debug build
    let e = generic("20_lines.tst", None, 107);
    let rows = expected_rows("20_lines_expected_output");
    assert_eq!(rows.len(), 107);
    match_rows(&e, &rows, "20_lines_expected_output");
}

#[test]
#[ignore = "C(21,4) = 5985 subsets take ~18 s of CPU in a debug build; passes: cargo test --test integration cgal_lines_through_segments:: -- --ignored"]
fn n21_lines() {
    // C(21, 4) = 5985 subsets, ~18 s of CPU in a debug build
    generic("21_lines.tst", None, 1269);
}

#[test]
fn n8_two_triangles_disagreement() {
    // CGAL: 29 lines (both orders). Ours: 30 isolated lines over the 70 4-subsets, each
    // checked exactly to meet its four segments, pairwise distinct, and each meeting exactly
    // four of the eight segments (so no line is counted twice, whatever "count" means).
    // 9 of them join a vertex of one triangle to a vertex of the other (each meets two edges
    // at their shared endpoint, twice), e.g. x = 15, z = 15 through (15,0,15) and (15,-6,15);
    // 17 more pass through one triangle vertex (26 of 30 touch a vertex). A line through a shared endpoint is the
    // degenerate case of CGAL's parametrisation (the two edges' parameter curves end at the
    // same point), so CGAL most likely drops one of those; without CGAL we cannot say which.
    // Verdict: at least 30 distinct lines meet four of the segments; CGAL's 29 is one short.
    let c = case("8_segs_2_triangles.tst");
    assert_eq!(c.output, Some([29, 0, 0, 0, 0, 0]));
    let s = segments(&c, Reading::Double);
    let e = enumerate4(&s);
    assert!(e.sets.is_empty());
    assert_eq!(e.lines, 30);
    assert!(e.found.iter().all(|(_, k, _)| *k == 4));
    let lines: Vec<SurdLine<Q>> = e.found.iter().map(|x| x.0.clone()).collect();
    assert_eq!(distinct(&lines).len(), 30);
    // lines through a triangle vertex (a point shared by two input edges)
    let verts = [
        p(3, -1, 3),
        p(15, 0, 15),
        p(4, 0, 17),
        p(3, -6, 3),
        p(15, -6, 15),
        p(4, -4, 17),
    ];
    let one = Surd::rational(Q::from_i64_exact(1));
    let through_vertex = lines
        .iter()
        .filter(|l| {
            verts.iter().any(|v| {
                l.contains_h(&HPoint {
                    x: v.coords().clone().map(Surd::rational),
                    w: one.clone(),
                })
            })
        })
        .count();
    assert_eq!(through_vertex, 26, "lines through a vertex of a triangle");
    // the nine vertex-to-vertex lines, built by hand
    let t1 = [p(3, -1, 3), p(15, 0, 15), p(4, 0, 17)];
    let t2 = [p(3, -6, 3), p(15, -6, 15), p(4, -4, 17)];
    for v in &t1 {
        for w in &t2 {
            let l = sl(&Line::through(v, w).unwrap());
            assert_eq!(s.iter().filter(|x| meets_segment(&l, x)).count(), 4);
            assert!(lines.iter().any(|x| same_line_any_field(x, &l)));
        }
    }
}

#[test]
fn n20_lines_with_points_disagreement() {
    // CGAL: 23 lines (both orders). Ours: 8. Independent count: 8 of the 20 inputs are
    // points. Subsets with two or more points have at most the line through two of them;
    // subsets with one point P and segments a, b, c have at most the line
    // plane(P, a) ∩ plane(P, b) (when P is on neither supporting line and those planes differ;
    // otherwise we fall back to the solver). Both are built here with exact rationals and
    // checked with meets_segment, without the solver. Subsets without points are solved
    // by stab_segments (validated by 20_lines.tst, which shares 9 of these segments).
    // Verdict: exactly 8 lines meet four of the inputs; CGAL's 23 cannot be that number
    // (we could not find what else it counts; see docs/testdata.md).
    let c = case("20_lines_with_points.tst");
    assert_eq!(c.output, Some([23, 0, 0, 0, 0, 0]));
    let s = segments(&c, Reading::Double);
    let n = s.len();
    let is_pt = |k: usize| s[k].p == s[k].q;
    assert_eq!((0..n).filter(|&k| is_pt(k)).count(), 8);
    let mut indep = 0usize;
    let mut fallback = 0usize;
    for a in 0..n {
        for b in a + 1..n {
            for cc in b + 1..n {
                for d in cc + 1..n {
                    let idx = [a, b, cc, d];
                    let pts: Vec<usize> = idx.iter().copied().filter(|&k| is_pt(k)).collect();
                    let q: Vec<Segment<Q>> = idx.iter().map(|&k| s[k].clone()).collect();
                    let count = match pts.len() {
                        0 => solve(&q, "subset").0.count_lines(),
                        1 => {
                            let pp = s[pts[0]].p.clone();
                            let others: Vec<usize> =
                                idx.iter().copied().filter(|&k| k != pts[0]).collect();
                            let planes: Vec<_> = others
                                .iter()
                                .map(|&k| {
                                    Line::through(&s[k].p, &s[k].q)
                                        .unwrap()
                                        .join_point(&HPoint::affine(&pp))
                                })
                                .collect();
                            if planes
                                .iter()
                                .any(|pl| pl.n.iter().all(|x| x == &Q::from_i64_exact(0)))
                            {
                                fallback += 1;
                                solve(&q, "subset").0.count_lines()
                            } else {
                                // both planes contain P: their common line is P + t (n1 × n2)
                                let (n1, n2) = (&planes[0].n, &planes[1].n);
                                let dir = [
                                    n1[1].clone() * n2[2].clone() - n1[2].clone() * n2[1].clone(),
                                    n1[2].clone() * n2[0].clone() - n1[0].clone() * n2[2].clone(),
                                    n1[0].clone() * n2[1].clone() - n1[1].clone() * n2[0].clone(),
                                ];
                                if dir.iter().all(|x| x == &Q::from_i64_exact(0)) {
                                    fallback += 1;
                                    solve(&q, "subset").0.count_lines()
                                } else {
                                    let m = Line::through(
                                        &pp,
                                        &pp.add_scaled(&Q::from_i64_exact(1), &dir),
                                    )
                                    .unwrap();
                                    assert!(planes.iter().take(2).all(|pl| pl.contains_line(&m)));
                                    usize::from(q.iter().all(|x| meets_segment(&sl(&m), x)))
                                }
                            }
                        }
                        _ => {
                            let l = Line::through(&s[pts[0]].p, &s[pts[1]].p).unwrap();
                            usize::from(q.iter().all(|x| meets_segment(&sl(&l), x)))
                        }
                    };
                    indep += count;
                }
            }
        }
    }
    println!("20_lines_with_points: independent count {indep} ({fallback} subsets fell back to the solver)");
    assert_eq!(indep, 8);
    let e = enumerate4(&s);
    assert!(e.sets.is_empty());
    assert_eq!(e.lines, 8);
    assert!(e.found.iter().all(|(_, k, _)| *k == 4));
}

trait CountLines {
    fn count_lines(&self) -> usize;
}
impl CountLines for SegmentTransversals<Q> {
    fn count_lines(&self) -> usize {
        match self {
            SegmentTransversals::Finite(v) => v.len(),
            SegmentTransversals::Infinite(_) => panic!("unexpected set"),
        }
    }
}

#[test]
fn n_gt_4_degenerate_files_record_semantics() {
    // These four files' counts depend on how CGAL merges the objects of different parameter
    // pairs; the 4-subset enumeration does not reproduce them. Recorded here with the exact
    // ground truth so that a change in our answer is noticed.

    // 6_lines_2_on_the_same_supporting_line: five of the six inputs lie on the diagonal
    // D: x = y = z (segments [-1,1], [-7,-3], [5,20] in units of (1,1,1), points 8 and 100),
    // the sixth starts at the origin, on D. Any 4-subset has >= 3 inputs on D with empty
    // common part, so D is its only transversal: D is the only line meeting >= 4 inputs (it
    // meets all 6). Ours: D in each of the 15 subsets. CGAL: 5 lines + 2 curves / 7 lines.
    let s = segments(
        &case("6_lines_2_on_the_same_supporting_line.tst"),
        Reading::Double,
    );
    let e = enumerate4(&s);
    assert!(e.sets.is_empty());
    assert_eq!(e.lines, 15);
    let all: Vec<SurdLine<Q>> = e.found.iter().map(|x| x.0.clone()).collect();
    let d = distinct(&all);
    assert_eq!(d.len(), 1);
    assert!(d[0].same_line(&sl(&Line::through(&p(0, 0, 0), &p(1, 1, 1)).unwrap())));
    assert!(e.found.iter().all(|(_, k, _)| *k == 6));

    // 6_lines_dup_iso_points: one set, {0,1,2,3}: lines through (-1,1,0) (the common endpoint
    // of inputs 0 and 1) in the plane x + y = 0 meeting both vertical segments. A "point +
    // segment" set: ARR_ARCS. CGAL: 2 arcs (OUTPUT) / 1 curve (AFTER FLIP); as one connected
    // 1-parameter set it agrees with AFTER FLIP.
    let s = segments(&case("6_lines_dup_iso_points.tst"), Reading::Double);
    let e = enumerate4(&s);
    assert_eq!(e.lines, 0);
    assert_eq!(e.sets.len(), 1);
    assert_eq!(
        (e.sets[0].0, e.sets[0].1, e.sets[0].2),
        ("pencil", 1, [0, 1, 2, 3])
    );
    let q = [0, 1, 2, 3].map(|k| s[k].clone());
    assert_eq!(solve(&q, "dup_iso_points").1, [0, 0, 0, 0, 1, 0]);

    // 8_segs_3_concurrent: inputs 0, 1, 3 pass through the origin. Ours: five sets
    // {0,1,3,k} = lines through the origin meeting segment k (k = 2, 4, 5, 6, 7), and 13
    // isolated lines over the subsets, which are 5 distinct lines: four through the origin,
    // each meeting exactly two of the k's (found in 3 subsets each, and lying in two of the
    // five sets), and one ordinary line meeting 2, 4, 5, 6. Cutting the five sets at the four
    // shared lines gives 5 + 8 = 13 pieces. CGAL AFTER FLIP: 5 lines + 13 curves -- the same
    // 5 lines and 13 pieces. CGAL OUTPUT (9 lines + 18 arcs) is another encoding.
    let s = segments(&case("8_segs_3_concurrent.tst"), Reading::Double);
    let e = enumerate4(&s);
    assert_eq!(e.lines, 13);
    let sets: Vec<[usize; 4]> = e.sets.iter().map(|x| x.2).collect();
    assert_eq!(
        sets,
        vec![
            [0, 1, 2, 3],
            [0, 1, 3, 4],
            [0, 1, 3, 5],
            [0, 1, 3, 6],
            [0, 1, 3, 7]
        ]
    );
    assert!(e.sets.iter().all(|x| x.0 == "pencil" && x.1 == 1));
    let all: Vec<SurdLine<Q>> = e.found.iter().map(|x| x.0.clone()).collect();
    let d = distinct(&all);
    assert_eq!(d.len(), 5);
    let origin = HPoint::affine(&p(0, 0, 0)).x.map(Surd::rational);
    let one = Surd::rational(Q::from_i64_exact(1));
    let through_origin: Vec<&SurdLine<Q>> = d
        .iter()
        .filter(|l| {
            l.contains_h(&HPoint {
                x: origin.clone(),
                w: one.clone(),
            })
        })
        .collect();
    assert_eq!(
        through_origin.len(),
        4,
        "four of the five lines pass through the origin"
    );
    let generic: Vec<usize> = d
        .iter()
        .filter(|l| {
            !l.contains_h(&HPoint {
                x: origin.clone(),
                w: one.clone(),
            })
        })
        .map(|l| {
            (0..8)
                .filter(|&j| meets_segment(l, &s[j]))
                .fold(0usize, |acc, j| acc | (1 << j))
        })
        .collect();
    assert_eq!(
        generic,
        vec![(1 << 2) | (1 << 4) | (1 << 5) | (1 << 6)],
        "the fifth meets exactly 2, 4, 5, 6"
    );
    let mut pieces = 5;
    for l in through_origin {
        let ks: Vec<usize> = [2, 4, 5, 6, 7]
            .into_iter()
            .filter(|&k| meets_segment(l, &s[k]))
            .collect();
        assert_eq!(ks.len(), 2, "each shared line meets two of the k's");
        for k in ks {
            // an interior cut adds a piece; a cut at an endpoint of segment k does not
            let at_end = [&s[k].p, &s[k].q].iter().any(|e| {
                l.contains_h(&HPoint {
                    x: e.coords().clone().map(Surd::rational),
                    w: one.clone(),
                })
            });
            if !at_end {
                pieces += 1;
            }
        }
    }
    assert_eq!(pieces, 13, "13 pieces, as CGAL's AFTER FLIP 13 curves");

    // 8_segs_all_overlap: all eight segments on D: x = y = z, common part [3, 4]·(1,1,1).
    // Ours: a complex (OVERLAP_SEG_3) for each of the 70 subsets, all with the axis D, and the
    // union is connected (all contain the lines meeting D in [3, 4]): one object, as CGAL.
    let s = segments(&case("8_segs_all_overlap.tst"), Reading::Double);
    let e = enumerate4(&s);
    assert_eq!(e.lines, 0);
    assert_eq!(e.sets.len(), 70);
    let dd = Line::through(&p(0, 0, 0), &p(1, 1, 1)).unwrap();
    assert!(e
        .sets
        .iter()
        .all(|x| x.0 == "complex" && x.3.same_line(&dd)));
    // a line through (3.5, 3.5, 3.5) meets all eight segments: the 70 sets share it
    let h = Q::from_ratio(7, 2);
    let x = sl(&Line::through(&Point3::new([h.clone(), h.clone(), h]), &p(0, 1, 0)).unwrap());
    assert!(s.iter().all(|q| meets_segment(&x, q)));
}
