use penumbra::kernel::{meets_segment, stab_segments, Point3, Segment, SegmentComponent, SegmentTransversals};
use penumbra::num::{parse_rational, RationalBackend, Q};
use std::path::PathBuf;

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/testdata/cgal-lines-through-segments");

#[derive(Clone, Copy, PartialEq, Eq)]
enum Reading { Decimal, Double }

struct Case { name: String, segs_text: Vec<Vec<String>>, output: Option<[u64; 6]>, flip: Option<[u64; 6]> }

fn parse_file(path: &PathBuf) -> Option<Case> {
    let text = std::fs::read_to_string(path).ok()?;
    let mut lines = text.lines();
    let n: usize = lines.next()?.trim().parse().ok()?;
    let mut segs = Vec::new();
    for _ in 0..n { segs.push(lines.next()?.split_whitespace().map(String::from).collect()); }
    let mut output = None; let mut flip = None;
    let rest: Vec<&str> = lines.collect();
    let block = |i: usize| -> Option<[u64; 6]> {
        let mut c = [0u64; 6];
        for k in 0..6 { c[k] = rest.get(i + 1 + k)?.split_whitespace().next()?.parse().ok()?; }
        Some(c)
    };
    for (i, l) in rest.iter().enumerate() {
        if l.starts_with("OUTPUT:") { output = block(i); }
        if l.starts_with("AFTER FLIP:") { flip = block(i); }
    }
    Some(Case { name: path.file_name()?.to_string_lossy().into(), segs_text: segs, output, flip })
}

fn num(t: &str, r: Reading) -> Q {
    match r {
        Reading::Decimal => parse_rational::<Q>(t).unwrap(),
        Reading::Double => Q::from_f64_exact(t.parse::<f64>().unwrap()).unwrap(),
    }
}

fn segs(c: &Case, r: Reading) -> Vec<Segment<Q>> {
    c.segs_text.iter().map(|v| {
        let x: Vec<Q> = v.iter().map(|t| num(t, r)).collect();
        Segment { p: Point3::new([x[0].clone(), x[1].clone(), x[2].clone()]), q: Point3::new([x[3].clone(), x[4].clone(), x[5].clone()]) }
    }).collect()
}

fn describe(t: &SegmentTransversals<Q>) -> String {
    match t {
        SegmentTransversals::Finite(v) => format!("finite {}", v.len()),
        SegmentTransversals::Infinite(c) => c.iter().map(|c| match c {
            SegmentComponent::Line(_) => "line".to_string(),
            SegmentComponent::Set { family, dimension, .. } => format!("{family}/{dimension}"),
        }).collect::<Vec<_>>().join(" + "),
    }
}

#[test]
fn explore() {
    let mut files: Vec<PathBuf> = std::fs::read_dir(format!("{DIR}/test_cases")).unwrap().map(|e| e.unwrap().path()).collect();
    files.push(format!("{DIR}/4_segs_debug.tst").into());
    files.sort();
    for f in files {
        if f.extension().map(|e| e != "tst").unwrap_or(true) { continue; }
        let Some(c) = parse_file(&f) else { println!("{:?}: unparsable", f); continue };
        if c.segs_text.len() != 4 || c.output.is_none() { continue; }
        let a = stab_segments(&segs(&c, Reading::Decimal)).map(|t| describe(&t));
        let b = stab_segments(&segs(&c, Reading::Double)).map(|t| describe(&t));
        println!("{:45} out={:?} flip={:?} dec=[{:?}] dbl=[{:?}]", c.name, c.output.unwrap(), c.flip, a, b);
    }
}

fn same_canon(a: &penumbra::kernel::SurdLine<Q>, b: &penumbra::kernel::SurdLine<Q>) -> bool {
    use penumbra::num::cmp_surds;
    let (Some((p, d)), Some((q, e))) = (penumbra::kernel::canonical(a), penumbra::kernel::canonical(b)) else { return false };
    (0..3).all(|i| cmp_surds(&p[i], &q[i]).is_eq() && cmp_surds(&d[i], &e[i]).is_eq())
}

#[test]
fn explore_n() {
    for name in ["5_segs_parallel.tst", "6_lines_2_on_the_same_supporting_line.tst", "6_lines_L3_intersects_both_L1_L2.tst", "6_lines_dup_iso_points.tst", "6_lines_hyp_tangent_at_0_1.tst", "6_lines_parallel.tst", "8_segs_2_triangles.tst", "8_segs_3_concurrent.tst", "8_segs_all_overlap.tst", "11_lines_2_parallel.tst", "14_lines.tst", "20_lines_with_points.tst", "20_lines.tst"] {
        let t0 = std::time::Instant::now();
        let c = parse_file(&format!("{DIR}/test_cases/{name}").into()).unwrap();
        let s = segs(&c, Reading::Double);
        let n = s.len();
        let mut objs: std::collections::BTreeMap<String, usize> = Default::default();
        let mut lines: Vec<penumbra::kernel::SurdLine<Q>> = vec![];
        let mut nl = 0;
        for a in 0..n { for b in a+1..n { for cc in b+1..n { for d in cc+1..n {
            let q = [s[a].clone(), s[b].clone(), s[cc].clone(), s[d].clone()];
            match stab_segments(&q).unwrap() {
                SegmentTransversals::Finite(v) => for l in v { nl += 1; if !lines.iter().any(|x| same_canon(x, &l)) { lines.push(l); } },
                SegmentTransversals::Infinite(cs) => for x in cs { match x {
                    SegmentComponent::Line(l) => { nl += 1; if !lines.iter().any(|x| same_canon(x, &l)) { lines.push(l); } },
                    SegmentComponent::Set { family, dimension, .. } => { *objs.entry(format!("{family}/{dimension} [{a}{b}{cc}{d}]")).or_default() += 1; }
                }},
            }
        }}}}
        println!("{name}: out={:?} flip={:?} lines(sum)={nl} distinct={} sets={:?} t={:?}", c.output, c.flip, lines.len(), objs, t0.elapsed());
    }
}

#[test]
fn explore_detail() {
    for name in ["8_segs_2_triangles.tst", "20_lines_with_points.tst"] {
        let c = parse_file(&format!("{DIR}/test_cases/{name}").into()).unwrap();
        let s = segs(&c, Reading::Double);
        let n = s.len();
        for a in 0..n { for b in a+1..n { for cc in b+1..n { for d in cc+1..n {
            let q = [s[a].clone(), s[b].clone(), s[cc].clone(), s[d].clone()];
            if let SegmentTransversals::Finite(v) = stab_segments(&q).unwrap() { for l in v {
                let (p, dd) = penumbra::kernel::canonical(&l).unwrap();
                let meets: Vec<usize> = (0..n).filter(|&k| meets_segment(&l, &s[k])).collect();
                println!("{name} [{a} {b} {cc} {d}] p={:?} d={:?} meets={meets:?}", p.iter().map(|x| x.to_f64()).collect::<Vec<_>>(), dd.iter().map(|x| x.to_f64()).collect::<Vec<_>>());
            }}
        }}}}
    }
}

#[test]
fn explore_21() {
    for (name, take) in [("14_lines.tst", 10usize), ("21_lines.tst", 21)] {
        let t0 = std::time::Instant::now();
        let c = parse_file(&format!("{DIR}/test_cases/{name}").into()).unwrap();
        let s = segs(&c, Reading::Double);
        let n = take;
        let mut nl = 0; let mut sets = 0;
        for a in 0..n { for b in a+1..n { for cc in b+1..n { for d in cc+1..n {
            let q = [s[a].clone(), s[b].clone(), s[cc].clone(), s[d].clone()];
            match stab_segments(&q).unwrap() {
                SegmentTransversals::Finite(v) => nl += v.len(),
                SegmentTransversals::Infinite(cs) => sets += cs.len(),
            }
        }}}}
        println!("{name}[..{n}]: lines={nl} sets={sets} t={:?}", t0.elapsed());
    }
}
