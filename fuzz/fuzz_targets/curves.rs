//! Fuzzes `CurveArrangement` on small segments and conic arcs (coefficients in -3..=3, so
//! shared ends, tangencies, overlaps and repeated curves come often; some ends in `Q(√2)`).
//!
//! Asserts, from the invariants of an arrangement: no panic, and the same counts (V, E, F,
//! the multiset of edge multiplicities, the multiset of vertex degrees) for the curves in the
//! reverse order, for every curve with its parameter reversed (`t ↦ −t` on `[−hi, −lo]`), and
//! for the curves turned by the rotation (3/5, 4/5) and moved by (1/3, −2/7) — each the same
//! point set, decided through different polynomials.
//!
//! And of the faces (`CurveFaces`): they assemble (no `FaceError`: every cycle's turning number
//! is ±1, every hole is placed, the count is Euler's), every face's sample point locates back
//! to that face, and the faces' shapes (numbers of holes and of isolated vertices, as a
//! multiset) are the same after the rigid motion.
#![no_main]

use libfuzzer_sys::fuzz_target;
use penumbra::arrangement::{CurveArrangement, CurveFaces, CurveLocation, ParamCurve};
use penumbra::num::{Poly, RationalBackend, Surd, Q};

type Counts = (usize, usize, usize, Vec<usize>, Vec<usize>);

fn counts(a: &CurveArrangement) -> Counts {
    let mut m: Vec<usize> = a.edges.iter().map(|e| e.curves.len()).collect();
    let mut d: Vec<usize> = a.vertices.iter().map(|v| v.degree).collect();
    m.sort_unstable();
    d.sort_unstable();
    (a.num_vertices(), a.num_edges(), a.num_faces(), m, d)
}

/// The faces' shapes, each checked to hold its sample point.
fn shapes(curves: &[ParamCurve]) -> Vec<(usize, usize)> {
    let f = CurveFaces::build(curves, &[]).unwrap_or_else(|e| panic!("faces: {e}"));
    let mut out = Vec::new();
    for k in 0..f.num_faces() {
        let s = f.sample_point(k);
        assert_eq!(f.locate(&s), CurveLocation::Face(k), "sample point of face {k}");
        out.push((f.face(k).holes.len(), f.face(k).isolated.len()));
    }
    out.sort_unstable();
    out
}

fn reversed(c: &ParamCurve) -> ParamCurve {
    let flip = |p: &Poly<Q>| {
        Poly::new(
            p.coeffs()
                .iter()
                .enumerate()
                .map(|(k, x)| if k % 2 == 1 { -x.clone() } else { x.clone() })
                .collect(),
        )
    };
    let [x, y, w] = c.coords();
    let [lo, hi] = c.interval();
    ParamCurve::new([flip(x), flip(y), flip(w)], -hi.clone(), -lo.clone()).expect("a curve")
}

fn moved(c: &ParamCurve) -> ParamCurve {
    let (co, si) = (Q::from_ratio(3, 5), Q::from_ratio(4, 5));
    let (dx, dy) = (Q::from_ratio(1, 3), Q::from_ratio(-2, 7));
    let [x, y, w] = c.coords();
    let nx = x.scale(&co).sub(&y.scale(&si)).add(&w.scale(&dx));
    let ny = x.scale(&si).add(&y.scale(&co)).add(&w.scale(&dy));
    let [lo, hi] = c.interval();
    ParamCurve::new([nx, ny, w.clone()], lo.clone(), hi.clone()).expect("a curve")
}

fuzz_target!(|data: &[u8]| {
    let mut curves = Vec::new();
    for chunk in data.chunks_exact(12).take(6) {
        let v = |i: usize| Q::from_i64_exact((chunk[i] % 7) as i64 - 3);
        let lo = Surd::rational(Q::from_ratio((chunk[10] % 9) as i64 - 4, 2));
        let hi = if chunk[11] % 5 == 0 {
            // 1 + √2 / 2 or so: an irrational end
            Surd::new(
                Q::from_ratio((chunk[11] % 3) as i64, 1),
                Q::from_ratio(1, 2),
                Q::from_i64_exact(2),
            )
        } else {
            Surd::rational(Q::from_ratio((chunk[11] % 9) as i64 - 4, 2))
        };
        let deg = if chunk[0] % 2 == 0 { 2 } else { 3 };
        let p = |k: usize| Poly::new((0..deg).map(|j| v(1 + 3 * k + j)).collect());
        let (x, y) = (p(0), p(1));
        let w = if chunk[0] % 4 < 2 {
            Poly::constant(Q::from_i64_exact(1))
        } else {
            p(2)
        };
        if let Ok(c) = ParamCurve::new([x, y, w], lo, hi) {
            curves.push(c);
        }
    }
    let base = counts(&CurveArrangement::build(&curves, &[]));
    let rev: Vec<ParamCurve> = curves.iter().rev().cloned().collect();
    assert_eq!(counts(&CurveArrangement::build(&rev, &[])), base, "order");
    let flipped: Vec<ParamCurve> = curves.iter().map(reversed).collect();
    assert_eq!(
        counts(&CurveArrangement::build(&flipped, &[])),
        base,
        "reversed parameters"
    );
    let turned: Vec<ParamCurve> = curves.iter().map(moved).collect();
    assert_eq!(
        counts(&CurveArrangement::build(&turned, &[])),
        base,
        "rigid motion"
    );
    assert_eq!(shapes(&curves), shapes(&turned), "faces under the rigid motion");
});
