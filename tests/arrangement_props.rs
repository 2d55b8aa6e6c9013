//! Property tests of `Arrangement` on random (often degenerate) segment sets on small grids:
//! the planar map is valid and satisfies Euler; the structure is invariant under permutation
//! of the input and exact transforms; sample points lie in their faces (checked with an
//! independent exact point-in-polygon test); a brute-force all-pairs oracle gives the same
//! vertices, edges and multiplicities.

use penumbra::arrangement::{Arrangement, Location};
use penumbra::kernel::Point2;
use penumbra::num::{RationalBackend, Q};
use proptest::prelude::*;
use std::collections::BTreeMap;

type P = Point2<Q>;

fn q(n: i64, d: i64) -> Q {
    Q::from_ratio(n, d)
}
fn pt(x: Q, y: Q) -> P {
    P::new([x, y])
}
fn xy(p: &P) -> (Q, Q) {
    (p.coords()[0].clone(), p.coords()[1].clone())
}

/// Inputs: segments with coordinates `k / den` for `k` in `0..=grid`, isolated points, and
/// some segments repeated.
fn input(grid: i64, den: i64, max_n: usize) -> impl Strategy<Value = (Vec<[P; 2]>, Vec<P>)> {
    let c = move || (0..=grid).prop_map(move |k| q(k, den));
    let point = move || (c(), c()).prop_map(|(x, y)| pt(x, y));
    let seg = move || (point(), point()).prop_map(|(a, b)| [a, b]);
    (
        prop::collection::vec(seg(), 0..max_n),
        prop::collection::vec(point(), 0..3),
        prop::collection::vec(any::<prop::sample::Index>(), 0..3),
    )
        .prop_map(|(mut segs, pts, reps)| {
            if !segs.is_empty() {
                for r in reps {
                    let s = segs[r.index(segs.len())].clone();
                    segs.push(s);
                }
            }
            (segs, pts)
        })
}

// ---------------------------------------------------------------- independent oracles

/// `(b - a) x (c - a)` in plain exact rationals.
fn cross(a: &(Q, Q), b: &(Q, Q), c: &(Q, Q)) -> Q {
    (b.0.clone() - a.0.clone()) * (c.1.clone() - a.1.clone())
        - (b.1.clone() - a.1.clone()) * (c.0.clone() - a.0.clone())
}

/// `p` on the closed segment `ab` (a != b).
fn on_segment(a: &(Q, Q), b: &(Q, Q), p: &(Q, Q)) -> bool {
    cross(a, b, p) == Q::from_i64_exact(0)
        && (a.0.clone().min(b.0.clone()) <= p.0 && p.0 <= a.0.clone().max(b.0.clone()))
        && (a.1.clone().min(b.1.clone()) <= p.1 && p.1 <= a.1.clone().max(b.1.clone()))
}

/// Brute force: all vertices, and the edges with their multiplicities.
#[allow(clippy::type_complexity)]
fn oracle(segs: &[[P; 2]], iso: &[P]) -> (Vec<(Q, Q)>, BTreeMap<((Q, Q), (Q, Q)), usize>) {
    let s: Vec<((Q, Q), (Q, Q))> = segs
        .iter()
        .map(|s| (xy(&s[0]), xy(&s[1])))
        .filter(|(a, b)| a != b)
        .collect();
    let mut verts: Vec<(Q, Q)> = segs.iter().flat_map(|s| [xy(&s[0]), xy(&s[1])]).collect();
    verts.extend(iso.iter().map(xy));
    let zero = Q::from_i64_exact(0);
    let one = Q::from_i64_exact(1);
    for i in 0..s.len() {
        for j in i + 1..s.len() {
            let ((p, p2), (r, r2)) = (&s[i], &s[j]);
            let d1 = (p2.0.clone() - p.0.clone(), p2.1.clone() - p.1.clone());
            let d2 = (r2.0.clone() - r.0.clone(), r2.1.clone() - r.1.clone());
            let den = d1.0.clone() * d2.1.clone() - d1.1.clone() * d2.0.clone();
            if den == zero {
                // parallel: overlap endpoints are endpoints already
                continue;
            }
            let w = (r.0.clone() - p.0.clone(), r.1.clone() - p.1.clone());
            let t = (w.0.clone() * d2.1.clone() - w.1.clone() * d2.0.clone()) / den.clone();
            let u = (w.0.clone() * d1.1.clone() - w.1.clone() * d1.0.clone()) / den;
            if t >= zero && t <= one && u >= zero && u <= one {
                verts.push((
                    p.0.clone() + t.clone() * d1.0.clone(),
                    p.1.clone() + t * d1.1.clone(),
                ));
            }
        }
    }
    verts.sort();
    verts.dedup();
    let mut edges = BTreeMap::new();
    for (a, b) in &s {
        let mut on: Vec<(Q, Q)> = verts
            .iter()
            .filter(|v| on_segment(a, b, v))
            .cloned()
            .collect();
        on.sort();
        for w in on.windows(2) {
            *edges.entry((w[0].clone(), w[1].clone())).or_insert(0) += 1;
        }
    }
    (verts, edges)
}

/// Exact crossing-number test: `Some(inside)` for `p` off the closed polygon, `None` on it.
fn inside_polygon(poly: &[(Q, Q)], p: &(Q, Q)) -> Option<bool> {
    let mut inside = false;
    for i in 0..poly.len() {
        let (a, b) = (&poly[i], &poly[(i + 1) % poly.len()]);
        if on_segment(a, b, p) {
            return None;
        }
        if (a.1 > p.1) != (b.1 > p.1) {
            // x of the edge at height p.y, compared with p.x without division
            let c = cross(a, b, p);
            let upward = b.1 > a.1;
            let zero = Q::from_i64_exact(0);
            if (c > zero) == upward {
                inside = !inside;
            }
        }
    }
    Some(inside)
}

fn check_structure(segs: &[[P; 2]], iso: &[P]) -> Result<Arrangement, TestCaseError> {
    let arr = Arrangement::build(segs, iso);
    prop_assert_eq!(arr.map().validate(), Ok(()));
    let (v, e, f, c) = (
        arr.num_vertices(),
        arr.num_edges(),
        arr.num_faces(),
        arr.num_components(),
    );
    prop_assert_eq!(v + f, e + 1 + c, "Euler");
    Ok(arr)
}

#[allow(clippy::type_complexity)]
fn edge_multiset(arr: &Arrangement, map: impl Fn(&P) -> (Q, Q)) -> Vec<((Q, Q), (Q, Q), usize)> {
    let mut es: Vec<_> = (0..arr.num_edges())
        .map(|e| {
            let (u, v) = arr.edge_endpoints(e);
            let (a, b) = (map(arr.point(u)), map(arr.point(v)));
            let (a, b) = if a <= b { (a, b) } else { (b, a) };
            (a, b, arr.edge_curves(e).len())
        })
        .collect();
    es.sort();
    es
}

fn face_shapes(arr: &Arrangement) -> Vec<(usize, usize, usize)> {
    let mut s: Vec<_> = (0..arr.num_faces())
        .map(|f| {
            (
                arr.face_outer(f).map_or(0, |c| c.len()),
                arr.face_holes(f).len(),
                arr.face_isolated(f).len(),
            )
        })
        .collect();
    s.sort();
    s
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn valid_and_matches_brute_force((segs, iso) in input(4, 1, 16)) {
        let arr = check_structure(&segs, &iso)?;
        let (verts, edges) = oracle(&segs, &iso);
        let ours: Vec<(Q, Q)> = arr.points().iter().map(xy).collect();
        prop_assert_eq!(&ours, &verts);
        let mut our_edges = BTreeMap::new();
        for e in 0..arr.num_edges() {
            let (u, v) = arr.edge_endpoints(e);
            our_edges.insert((xy(arr.point(u)), xy(arr.point(v))), arr.edge_curves(e).len());
        }
        prop_assert_eq!(our_edges, edges);
    }

    #[test]
    fn valid_on_a_half_grid((segs, iso) in input(8, 2, 14)) {
        let arr = check_structure(&segs, &iso)?;
        let (verts, edges) = oracle(&segs, &iso);
        prop_assert_eq!(arr.num_vertices(), verts.len());
        prop_assert_eq!(arr.num_edges(), edges.len());
    }

    #[test]
    fn invariant_under_permutation(
        (segs, iso) in input(4, 1, 14),
        seed in any::<u64>(),
    ) {
        let arr = check_structure(&segs, &iso)?;
        // a permutation of the segments (and flipped endpoints), isolated points reversed
        let n = segs.len();
        let mut perm: Vec<usize> = (0..n).collect();
        let mut s = seed;
        for i in (1..n).rev() {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            perm.swap(i, (s >> 33) as usize % (i + 1));
        }
        let segs2: Vec<[P; 2]> = perm
            .iter()
            .enumerate()
            .map(|(k, &i)| {
                let [a, b] = segs[i].clone();
                if (seed >> (k % 64)) & 1 == 1 { [b, a] } else { [a, b] }
            })
            .collect();
        let iso2: Vec<P> = iso.iter().rev().cloned().collect();
        let arr2 = check_structure(&segs2, &iso2)?;
        prop_assert_eq!(arr.points(), arr2.points());
        prop_assert_eq!(arr.num_edges(), arr2.num_edges());
        prop_assert_eq!(arr.num_faces(), arr2.num_faces());
        for e in 0..arr.num_edges() {
            prop_assert_eq!(arr.edge_endpoints(e), arr2.edge_endpoints(e));
            prop_assert_eq!(arr.edge_faces(e), arr2.edge_faces(e));
            // curve k of the permuted input is curve perm[k] of the original
            let mut c2: Vec<u32> = arr2.edge_curves(e).iter().map(|&k| perm[k as usize] as u32).collect();
            c2.sort_unstable();
            prop_assert_eq!(arr.edge_curves(e), &c2[..]);
        }
        for f in 0..arr.num_faces() {
            prop_assert_eq!(arr.face_outer(f), arr2.face_outer(f));
            prop_assert_eq!(arr.face_holes(f), arr2.face_holes(f));
            prop_assert_eq!(arr.face_isolated(f), arr2.face_isolated(f));
            prop_assert_eq!(arr.sample_point(f), arr2.sample_point(f));
        }
    }

    #[test]
    fn invariant_under_exact_transforms(
        (segs, iso) in input(4, 1, 14),
        tx in -7i64..7, ty in -7i64..7,
        kind in 0usize..3,
    ) {
        let arr = check_structure(&segs, &iso)?;
        let t = |p: &P| -> (Q, Q) {
            let (x, y) = xy(p);
            match kind {
                0 => (x + Q::from_i64_exact(tx), y + Q::from_i64_exact(ty)),
                1 => (y, x),
                _ => (-x, -y),
            }
        };
        let tp = |p: &P| { let (x, y) = t(p); pt(x, y) };
        let segs2: Vec<[P; 2]> = segs.iter().map(|s| [tp(&s[0]), tp(&s[1])]).collect();
        let iso2: Vec<P> = iso.iter().map(tp).collect();
        let arr2 = check_structure(&segs2, &iso2)?;
        prop_assert_eq!(
            (arr.num_vertices(), arr.num_edges(), arr.num_faces()),
            (arr2.num_vertices(), arr2.num_edges(), arr2.num_faces())
        );
        let mut mapped: Vec<(Q, Q)> = arr.points().iter().map(t).collect();
        mapped.sort();
        let theirs: Vec<(Q, Q)> = arr2.points().iter().map(xy).collect();
        prop_assert_eq!(mapped, theirs);
        prop_assert_eq!(edge_multiset(&arr, t), edge_multiset(&arr2, xy));
        prop_assert_eq!(face_shapes(&arr), face_shapes(&arr2));
    }

    #[test]
    fn sample_points_lie_in_their_faces((segs, iso) in input(5, 1, 14)) {
        let arr = check_structure(&segs, &iso)?;
        for f in 0..arr.num_faces() {
            let s = arr.sample_point(f);
            prop_assert_eq!(arr.locate(&s), Location::Face(f));
            let sp = xy(&s);
            if let Some(outer) = arr.face_outer(f) {
                let poly: Vec<(Q, Q)> = outer.iter().map(|&v| xy(arr.point(v))).collect();
                prop_assert_eq!(inside_polygon(&poly, &sp), Some(true), "face {} outer", f);
            }
            for hole in arr.face_holes(f) {
                let poly: Vec<(Q, Q)> = hole.iter().map(|&v| xy(arr.point(v))).collect();
                prop_assert_eq!(inside_polygon(&poly, &sp), Some(false), "face {} hole", f);
            }
            for &v in arr.face_isolated(f) {
                prop_assert!(arr.point(v) != &s);
            }
        }
        // vertices and edge midpoints locate to themselves
        for v in 0..arr.num_vertices() {
            prop_assert_eq!(arr.locate(arr.point(v)), Location::Vertex(v));
        }
        for e in 0..arr.num_edges() {
            let (u, v) = arr.edge_endpoints(e);
            let (a, b) = (xy(arr.point(u)), xy(arr.point(v)));
            let two = Q::from_i64_exact(2);
            let m = pt((a.0 + b.0) / two.clone(), (a.1 + b.1) / two);
            prop_assert_eq!(arr.locate(&m), Location::Edge(e));
        }
    }
}

#[test]
fn nested_components_get_the_right_faces() {
    // three nested squares with a triangle inside the innermost one and an isolated point in
    // the middle ring; faces: unbounded, three rings/squares, the triangle
    let p = |x: i64, y: i64| P::from_i64(x, y);
    let square = |a: i64, b: i64| {
        vec![
            [p(a, a), p(b, a)],
            [p(b, a), p(b, b)],
            [p(b, b), p(a, b)],
            [p(a, b), p(a, a)],
        ]
    };
    let mut segs = square(0, 20);
    segs.extend(square(2, 18));
    segs.extend(square(5, 15));
    segs.extend([
        [p(8, 8), p(12, 8)],
        [p(12, 8), p(10, 12)],
        [p(10, 12), p(8, 8)],
    ]);
    let arr = Arrangement::build(&segs, &[p(3, 10), p(30, 30)]);
    assert_eq!(arr.map().validate(), Ok(()));
    assert_eq!(arr.num_faces(), 5);
    let f_ring1 = match arr.locate(&p(1, 10)) {
        Location::Face(f) => f,
        l => panic!("{l:?}"),
    };
    let f_ring2 = match arr.locate(&p(4, 10)) {
        Location::Face(f) => f,
        l => panic!("{l:?}"),
    };
    let f_ring3 = match arr.locate(&p(6, 10)) {
        Location::Face(f) => f,
        l => panic!("{l:?}"),
    };
    let f_tri = match arr.locate(&p(10, 9)) {
        Location::Face(f) => f,
        l => panic!("{l:?}"),
    };
    assert_eq!(arr.locate(&p(50, 0)), Location::Face(0));
    let all = [0, f_ring1, f_ring2, f_ring3, f_tri];
    let mut sorted = all;
    sorted.sort();
    assert_eq!(sorted, [0, 1, 2, 3, 4]);
    for f in [f_ring1, f_ring2, f_ring3] {
        assert_eq!(arr.face_holes(f).len(), 1);
    }
    assert_eq!(arr.face_holes(f_tri).len(), 0);
    assert_eq!(arr.face_holes(0).len(), 1);
    let iso_mid = arr.locate(&p(3, 10));
    let Location::Vertex(vm) = iso_mid else {
        panic!()
    };
    assert_eq!(arr.face_isolated(f_ring2), &[vm]);
    let Location::Vertex(vf) = arr.locate(&p(30, 30)) else {
        panic!()
    };
    assert_eq!(arr.face_isolated(0), &[vf]);
    // the ring faces: the hole of ring k is the outer boundary of square k + 1, seen CW
    let hole = &arr.face_holes(f_ring2)[0];
    assert_eq!(hole.len(), 4);
    assert_eq!(arr.point(hole[0]), &p(5, 5));
    assert_eq!(arr.face_edges(f_ring2).len(), 8);
    assert_eq!(arr.degree(hole[0]), 2);
}

#[test]
fn empty_and_point_only_inputs() {
    let arr = Arrangement::build(&[], &[]);
    assert_eq!(
        (arr.num_vertices(), arr.num_edges(), arr.num_faces()),
        (0, 0, 1)
    );
    assert_eq!(arr.locate(&P::from_i64(1, 1)), Location::Face(0));
    let s = arr.sample_point(0);
    assert_eq!(arr.locate(&s), Location::Face(0));
    let p = |x: i64, y: i64| P::from_i64(x, y);
    // a zero-length segment is an isolated point
    let arr = Arrangement::build(&[[p(1, 1), p(1, 1)]], &[p(1, 1), p(2, 2)]);
    assert_eq!(
        (arr.num_vertices(), arr.num_edges(), arr.num_faces()),
        (2, 0, 1)
    );
    assert_eq!(arr.face_isolated(0), &[0, 1]);
    assert_eq!(arr.locate(&arr.sample_point(0)), Location::Face(0));
}

#[test]
fn random_general_segments_match_brute_force() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    for round in 0..4 {
        let n = 60 + 40 * round;
        let c = |rng: &mut rand_chacha::ChaCha8Rng| rng.gen_range(-(1i64 << 20)..(1i64 << 20));
        let segs: Vec<[P; 2]> = (0..n)
            .map(|_| {
                let (x, y) = (c(&mut rng), c(&mut rng));
                let (dx, dy) = (c(&mut rng) / 4, c(&mut rng) / 4);
                [P::from_i64(x, y), P::from_i64(x + dx, y + dy)]
            })
            .collect();
        let arr = Arrangement::build(&segs, &[]);
        assert_eq!(arr.map().validate(), Ok(()));
        let (verts, edges) = oracle(&segs, &[]);
        let ours: Vec<(Q, Q)> = arr.points().iter().map(xy).collect();
        assert_eq!(ours, verts);
        assert_eq!(arr.num_edges(), edges.len());
        for f in 0..arr.num_faces() {
            assert_eq!(arr.locate(&arr.sample_point(f)), Location::Face(f));
        }
    }
}

// ------------------------------------------------ reusing a previous arrangement's points

/// Generic rational segments: coordinates `n / d`, `d` in `1..=29`, never on a common grid.
fn generic_input(max_n: usize) -> impl Strategy<Value = Vec<[P; 2]>> {
    let c = || (-200i64..200, 1i64..30).prop_map(|(n, d)| q(n, d));
    let point = move || (c(), c()).prop_map(|(x, y)| pt(x, y));
    prop::collection::vec((point(), point()).prop_map(|(a, b)| [a, b]), 0..max_n)
}

/// Everything an arrangement exposes, in its own numbering.
#[allow(clippy::type_complexity)]
fn whole(arr: &Arrangement) -> (Vec<(Q, Q)>, Vec<(usize, usize, Vec<u32>)>, Vec<String>) {
    let points = arr.points().iter().map(xy).collect();
    let edges = (0..arr.num_edges())
        .map(|e| {
            let (u, v) = arr.edge_endpoints(e);
            (u, v, arr.edge_curves(e).to_vec())
        })
        .collect();
    let faces = (0..arr.num_faces())
        .map(|f| {
            format!(
                "{:?} {:?} {:?} {:?}",
                arr.face_outer(f),
                arr.face_holes(f),
                arr.face_isolated(f),
                (f > 0).then(|| xy(&arr.sample_point(f)))
            )
        })
        .collect();
    (points, edges, faces)
}

/// `build_reusing(segs, iso, previous)` equals `build(segs, iso)` (numbering, curves, faces,
/// sample points), for `previous` built from the segments `keep` selects (a sub-multiset:
/// an insertion), from all of them plus one more (a removal) and from those `keep` selects
/// plus that one (both). Returns the orientation decisions of the reused and the fresh
/// build (the insertion's, and the removal's, which needs none for the pairs it keeps).
fn reuse_agrees(segs: &[[P; 2]], iso: &[P], keep: &[bool]) -> Result<(u64, u64), TestCaseError> {
    use penumbra::num::filter::{self, Pred};
    let sub: Vec<[P; 2]> = segs
        .iter()
        .zip(keep.iter().cycle())
        .filter(|(_, &k)| k)
        .map(|(s, _)| s.clone())
        .collect();
    let previous = Arrangement::build(&sub, &[]);
    filter::take();
    let fresh = Arrangement::build(segs, iso);
    let fresh_decisions = filter::take();
    let reused = Arrangement::build_reusing(segs, iso, Some(&previous));
    let reused_decisions = filter::take();
    prop_assert_eq!(reused.map().validate(), Ok(()));
    prop_assert_eq!(whole(&reused), whole(&fresh));
    lineage_agrees(segs, iso, &previous, &sub, true)?;
    let extra = [pt(q(-7, 3), q(1, 5)), pt(q(11, 2), q(-3, 7))];
    let mut more = segs.to_vec();
    more.push(extra.clone());
    let superset = Arrangement::build(&more, &[]);
    filter::take();
    let removed = Arrangement::build_reusing(segs, iso, Some(&superset));
    let removed_decisions = filter::take();
    prop_assert_eq!(whole(&removed), whole(&fresh));
    lineage_agrees(segs, iso, &superset, &more, false)?;
    let mut mixed = sub.clone();
    mixed.push(extra);
    let both = Arrangement::build(&mixed, &[]);
    prop_assert_eq!(
        whole(&Arrangement::build_reusing(segs, iso, Some(&both))),
        whole(&fresh)
    );
    let n = |s: &filter::Stats| s.filtered(Pred::Orient2d) + s.exact(Pred::Orient2d);
    prop_assert!(
        n(&removed_decisions) <= n(&fresh_decisions),
        "{} orientations reusing the superset, {} fresh",
        n(&removed_decisions),
        n(&fresh_decisions)
    );
    Ok((n(&reused_decisions), n(&fresh_decisions)))
}

/// The lineage of `segs` and `iso` rebuilt from `before` (built from `before_segs`: a
/// sub-multiset of `segs` when `added`, a super-multiset otherwise) against point location:
/// the vertices it names are at the same points (all of `before`'s after an insertion), the
/// curves it names are the same segments, and each face's list is what locating the faces'
/// sample points says — after an insertion, the one face of `before` holding the face's
/// sample point; after a removal, faces of `before` whose sample points lie in the face.
fn lineage_agrees(
    segs: &[[P; 2]],
    iso: &[P],
    before: &Arrangement,
    before_segs: &[[P; 2]],
    added: bool,
) -> Result<(), TestCaseError> {
    let (after, lineage) = Arrangement::build_with_lineage(segs, iso, before);
    let Some(lineage) = lineage else {
        // not reused only when `before` was built from points (zero-length segments) too
        prop_assert!(before_segs.iter().any(|s| xy(&s[0]) == xy(&s[1])));
        return Ok(());
    };
    let mut hit = vec![false; before.num_vertices()];
    for v in 0..after.num_vertices() {
        if let Some(w) = lineage.vertex_before(v) {
            prop_assert_eq!(xy(after.point(v)), xy(before.point(w)));
            hit[w] = true;
        }
    }
    if added {
        prop_assert!(hit.iter().all(|&h| h), "a vertex before is not found");
    }
    let same = |a: &[P; 2], b: &[P; 2]| {
        let key = |s: &[P; 2]| {
            let (u, v) = (xy(&s[0]), xy(&s[1]));
            if u <= v {
                (u, v)
            } else {
                (v, u)
            }
        };
        key(a) == key(b)
    };
    for (c, seg) in segs.iter().enumerate() {
        if let Some(d) = lineage.curve_before(c as u32) {
            prop_assert!(
                same(seg, &before_segs[d as usize]),
                "curve {} is not {}",
                c,
                d
            );
        }
    }
    let links = lineage.faces_before(&after, before);
    prop_assert_eq!(links.len(), after.num_faces());
    for (f, l) in links.iter().enumerate() {
        prop_assert!(!l.is_empty(), "face {} has no face before", f);
        if added {
            let at = before.locate(&after.sample_point(f));
            prop_assert_eq!(at, Location::Face(l[0]), "face {}", f);
            prop_assert_eq!(l.len(), 1);
        } else {
            for &g in l {
                match after.locate(&before.sample_point(g)) {
                    // an isolated point of `after` where `before` had none
                    Location::Vertex(_) => {}
                    at => prop_assert_eq!(at, Location::Face(f), "face {} before", g),
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn reusing_a_sub_arrangement_changes_nothing_on_a_lattice(
        (segs, iso) in input(4, 1, 16),
        keep in prop::collection::vec(any::<bool>(), 1..8),
    ) {
        let (reused, fresh) = reuse_agrees(&segs, &iso, &keep)?;
        prop_assert!(reused <= fresh, "{reused} orientations reusing, {fresh} fresh");
    }

    #[test]
    fn reusing_a_sub_arrangement_changes_nothing_on_generic_segments(
        segs in generic_input(14),
        keep in prop::collection::vec(any::<bool>(), 1..8),
    ) {
        let (reused, fresh) = reuse_agrees(&segs, &[], &keep)?;
        prop_assert!(reused <= fresh, "{reused} orientations reusing, {fresh} fresh");
    }
}

#[test]
fn reusing_skips_the_pairs_the_previous_arrangement_met() {
    // two crossing diagonals, then a third segment: the diagonals' crossing is not tested again
    let p = |x, y| P::from_i64(x, y);
    let x = vec![[p(0, 0), p(4, 4)], [p(0, 4), p(4, 0)]];
    let mut all = x.clone();
    all.push([p(0, 1), p(4, 1)]);
    let (reused, fresh) = reuse_agrees(&all, &[], &[true, true, false]).unwrap();
    assert!(
        reused < fresh,
        "{reused} orientations reusing, {fresh} fresh"
    );
}

#[test]
fn removing_segments_keeps_only_the_remaining_pairs_meetings() {
    // duplicates and a partial overlap along y = 0, crossed by segments that are then
    // removed: the crossings on the overlaps must go, the overlap's ends stay
    use penumbra::num::filter::{self, Pred};
    let p = |x, y| P::from_i64(x, y);
    let all = vec![
        [p(0, 0), p(4, 0)],
        [p(0, 0), p(4, 0)],
        [p(2, 0), p(6, 0)],
        [p(3, -1), p(3, 1)],
        [p(1, -2), p(5, 2)],
        [p(0, 3), p(6, -3)],
    ];
    let previous = Arrangement::build(&all, &[]);
    for keep in [
        vec![0, 1],
        vec![0, 2],
        vec![0, 1, 2, 4],
        vec![2, 5],
        vec![3, 4, 5],
    ] {
        let segs: Vec<[P; 2]> = keep.iter().map(|&i| all[i].clone()).collect();
        let n = |s: &filter::Stats| s.filtered(Pred::Orient2d) + s.exact(Pred::Orient2d);
        filter::take();
        let fresh = Arrangement::build(&segs, &[]);
        let fresh_n = n(&filter::take());
        let reused = Arrangement::build_reusing(&segs, &[], Some(&previous));
        let reused_n = n(&filter::take());
        assert_eq!(reused.map().validate(), Ok(()));
        assert_eq!(whole(&reused), whole(&fresh), "keeping {keep:?}");
        // every kept pair meets or overlaps: none is tested again
        assert!(
            reused_n < fresh_n,
            "keeping {keep:?}: {reused_n} vs {fresh_n}"
        );
    }
}
