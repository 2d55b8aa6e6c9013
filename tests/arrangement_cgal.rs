//! Our arrangement against CGAL's `Arrangement_2` construction test data
//! (`../shared/testdata/cgal-arrangement-segments/`, read in place; format in its `FORMAT.md`).
//!
//! For every case: V, E, F, the sorted exact vertex list, and the undirected edges with their
//! multiplicities.
//!
//! **Polylines.** We build a polyline as its segments, so every bend is one of our vertices.
//! CGAL splits a polyline only into x-monotone pieces; a bend inside a piece is not a CGAL
//! vertex. Before comparing we therefore *dissolve* exactly the vertices CGAL cannot have,
//! decided from the input alone (never from the expected data): a vertex of degree 2 whose two
//! edges carry the same curves, that is no isolated input point, and that is, for every curve
//! through it, not an end of one of that curve's x-monotone pieces (CGAL's split points: the
//! polyline's ends and the bends where the direction class — right, left, up, down — changes).
//! The two edges then merge into one x-monotone polyline edge, compared with its bend points.

use penumbra::arrangement::Arrangement;
use penumbra::kernel::Point2;
use penumbra::num::{parse_rational, Q};
use std::cmp::Ordering;
use std::path::{Path, PathBuf};

const DIR: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../shared/testdata/cgal-arrangement-segments"
);

type P = Point2<Q>;
/// Edges as point chains with multiplicity.
type Edges = Vec<(Vec<P>, usize)>;
/// Vertices, edges, number of dissolved vertices.
type View = (Vec<P>, Edges, usize);

struct Tokens<'a>(std::str::SplitAsciiWhitespace<'a>);
impl Tokens<'_> {
    fn word(&mut self) -> &str {
        self.0.next().expect("unexpected end of file")
    }
    fn int(&mut self) -> usize {
        self.word().parse().expect("count")
    }
    fn q(&mut self) -> Q {
        parse_rational::<Q>(self.word()).expect("rational")
    }
    fn point(&mut self) -> P {
        let x = self.q();
        let y = self.q();
        P::new([x, y])
    }
}

pub(crate) struct Case {
    pub(crate) curves: Vec<Vec<P>>, // each curve as a point chain (a segment has two points)
    pub(crate) isolated: Vec<P>,
    pub(crate) v: usize,
    pub(crate) e: usize,
    pub(crate) f: usize,
    vertices: Vec<P>,
    edges: Vec<(Vec<P>, usize)>,
}

pub(crate) fn parse(text: &str, polyline: bool) -> Case {
    let mut t = Tokens(text.split_ascii_whitespace());
    let n = t.int();
    let mut curves = Vec::new();
    for _ in 0..n {
        let k = if polyline { t.int() } else { 2 };
        curves.push((0..k).map(|_| t.point()).collect());
    }
    let m = t.int();
    let isolated = (0..m).map(|_| t.point()).collect();
    let (v, e, f) = (t.int(), t.int(), t.int());
    let vertices = (0..v).map(|_| t.point()).collect();
    let mut edges = Vec::new();
    for _ in 0..e {
        let k = if polyline { t.int() } else { 2 };
        let pts: Vec<P> = (0..k).map(|_| t.point()).collect();
        edges.push((pts, t.int()));
    }
    assert!(t.0.next().is_none(), "trailing tokens");
    Case {
        curves,
        isolated,
        v,
        e,
        f,
        vertices,
        edges,
    }
}

fn lex(a: &P, b: &P) -> Ordering {
    a.coords().cmp(b.coords())
}

/// Direction class of a segment: 0 right, 1 left, 2 up, 3 down.
fn class(a: &P, b: &P) -> u8 {
    match a.coords()[0].cmp(&b.coords()[0]) {
        Ordering::Less => 0,
        Ordering::Greater => 1,
        Ordering::Equal => {
            if a.coords()[1] < b.coords()[1] {
                2
            } else {
                3
            }
        }
    }
}

/// The ends of every x-monotone piece of `curve` (CGAL's split points).
fn piece_ends(curve: &[P]) -> Vec<P> {
    let mut out = vec![curve[0].clone(), curve[curve.len() - 1].clone()];
    for i in 1..curve.len() - 1 {
        if class(&curve[i - 1], &curve[i]) != class(&curve[i], &curve[i + 1]) {
            out.push(curve[i].clone());
        }
    }
    out
}

/// Our result in CGAL's terms (vertices, edges as point chains with multiplicity, number of
/// dissolved vertices), with `curves[e]` the sorted curve (polyline) ids covering edge `e`.
fn cgal_view(arr: &Arrangement, case: &Case) -> View {
    let curves: Vec<Vec<u32>> = (0..arr.num_edges())
        .map(|e| arr.edge_curves(e).to_vec())
        .collect();
    cgal_view_with(arr, &curves, case)
}

fn normalise(mut edges: Vec<(Vec<P>, usize)>) -> Vec<(Vec<P>, usize)> {
    for (c, _) in edges.iter_mut() {
        if lex(&c[0], &c[c.len() - 1]) == Ordering::Greater {
            c.reverse();
        }
    }
    edges.sort_by(|a, b| {
        let ka: Vec<_> = a.0.iter().map(|p| p.coords().clone()).collect();
        let kb: Vec<_> = b.0.iter().map(|p| p.coords().clone()).collect();
        ka.cmp(&kb).then(a.1.cmp(&b.1))
    });
    edges
}

fn run_case(path: &Path, polyline: bool) -> Result<(), String> {
    let text = std::fs::read_to_string(path).unwrap();
    let case = parse(&text, polyline);
    let mut segs = Vec::new();
    for c in &case.curves {
        for w in c.windows(2) {
            segs.push([w[0].clone(), w[1].clone()]);
        }
    }
    // curve id of each segment = its polyline
    let owner: Vec<u32> = case
        .curves
        .iter()
        .enumerate()
        .flat_map(|(i, c)| std::iter::repeat_n(i as u32, c.len() - 1))
        .collect();
    let arr = Arrangement::build(&segs, &case.isolated);
    arr.map()
        .validate()
        .map_err(|e| format!("invalid map: {e}"))?;
    // curve ids per polyline (a segment of polyline i covers an edge on behalf of i)
    let curves: Vec<Vec<u32>> = (0..arr.num_edges())
        .map(|e| {
            let mut c: Vec<u32> = arr
                .edge_curves(e)
                .iter()
                .map(|&s| owner[s as usize])
                .collect();
            c.sort_unstable();
            c
        })
        .collect();
    let (vertices, edges, dissolved) = cgal_view_with(&arr, &curves, &case);
    let f = arr.num_faces();
    if (vertices.len(), edges.len(), f) != (case.v, case.e, case.f) {
        return Err(format!(
            "V E F = {} {} {} (dissolved {dissolved}), expected {} {} {}",
            vertices.len(),
            edges.len(),
            f,
            case.v,
            case.e,
            case.f
        ));
    }
    if vertices != case.vertices {
        return Err("vertex lists differ".into());
    }
    let (ours, theirs) = (normalise(edges), normalise(case.edges));
    if ours != theirs {
        let diff: Vec<String> = ours
            .iter()
            .zip(&theirs)
            .filter(|(a, b)| a != b)
            .take(3)
            .map(|(a, b)| format!("ours {:?} vs {:?}", fmt_edge(a), fmt_edge(b)))
            .collect();
        return Err(format!("edges differ: {diff:?}"));
    }
    Ok(())
}

fn fmt_edge(e: &(Vec<P>, usize)) -> String {
    let pts: Vec<String> =
        e.0.iter()
            .map(|p| format!("({} {})", p.coords()[0], p.coords()[1]))
            .collect();
    format!("{} x{}", pts.join(" "), e.1)
}

fn cgal_view_with(arr: &Arrangement, curves: &[Vec<u32>], case: &Case) -> View {
    let nv = arr.num_vertices();
    let ends: Vec<Vec<P>> = case.curves.iter().map(|c| piece_ends(c)).collect();
    let mut inc: Vec<Vec<usize>> = vec![Vec::new(); nv];
    for e in 0..arr.num_edges() {
        let (u, v) = arr.edge_endpoints(e);
        inc[u].push(e);
        inc[v].push(e);
    }
    let mut keep = vec![true; nv];
    for w in 0..nv {
        if inc[w].len() != 2 {
            continue;
        }
        let (c1, c2) = (&curves[inc[w][0]], &curves[inc[w][1]]);
        let p = arr.point(w);
        let split = c1.iter().any(|&c| ends[c as usize].iter().any(|q| q == p));
        if c1 == c2 && !split && !case.isolated.iter().any(|q| q == p) {
            keep[w] = false;
        }
    }
    let vertices: Vec<P> = (0..nv)
        .filter(|&w| keep[w])
        .map(|w| arr.point(w).clone())
        .collect();
    let mut used = vec![false; arr.num_edges()];
    let mut edges = Vec::new();
    for start in 0..nv {
        if !keep[start] {
            continue;
        }
        for &e0 in &inc[start] {
            if used[e0] {
                continue;
            }
            let mut chain = vec![arr.point(start).clone()];
            let (mut e, mut at) = (e0, start);
            loop {
                used[e] = true;
                let (u, v) = arr.edge_endpoints(e);
                at = if u == at { v } else { u };
                chain.push(arr.point(at).clone());
                if keep[at] {
                    break;
                }
                e = if inc[at][0] == e {
                    inc[at][1]
                } else {
                    inc[at][0]
                };
            }
            edges.push((chain, curves[e0].len()));
        }
    }
    let dissolved = keep.iter().filter(|k| !**k).count();
    (vertices, edges, dissolved)
}

pub(crate) fn cases(sub: &str) -> Option<Vec<PathBuf>> {
    let dir = Path::new(DIR).join(sub);
    let rd = std::fs::read_dir(&dir).ok()?;
    let mut v: Vec<PathBuf> = rd
        .map(|e| e.unwrap().path())
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("test") && n.ends_with(".txt"))
        })
        .collect();
    v.sort();
    Some(v)
}

fn run_all(sub: &str, polyline: bool, expected_count: usize) {
    let Some(files) = cases(sub) else {
        println!("NOTICE: {DIR}/{sub} is absent; CGAL arrangement cases skipped");
        return;
    };
    assert_eq!(files.len(), expected_count, "number of {sub} cases");
    let mut failures = Vec::new();
    for f in &files {
        if let Err(e) = run_case(f, polyline) {
            failures.push(format!("{}: {e}", f.display()));
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn cgal_segments() {
    run_all("segments", false, 38);
}

#[test]
fn cgal_polylines() {
    run_all("polylines", true, 10);
}

#[test]
fn segments_vertex_and_edge_view_is_plain() {
    // for segment cases nothing is dissolved: every vertex CGAL lists is one of ours
    let Some(files) = cases("segments") else {
        return;
    };
    for f in files {
        let case = parse(&std::fs::read_to_string(&f).unwrap(), false);
        let segs: Vec<[P; 2]> = case
            .curves
            .iter()
            .map(|c| [c[0].clone(), c[1].clone()])
            .collect();
        let arr = Arrangement::build(&segs, &case.isolated);
        let (_, _, dissolved) = cgal_view(&arr, &case);
        assert_eq!(dissolved, 0, "{}", f.display());
        assert_eq!(arr.num_vertices(), case.v, "{}", f.display());
    }
}
