//! Critical points along a linear light by a sweep: the EEE candidates read off the
//! visibility maps met along the light instead of every edge triple of the scene.
//!
//! An EEE event at `s` is a line through `L(s)` touching `e1` (nearest), `e2`, then `e3`, free
//! up to `e3`: every contact is visible at `s`. On either side of `s`, near the common point
//! of the three projections, `e1` stays visible and the projection of `e2` crosses it, the part
//! of `e2` beside `e1`'s solid visible: the map holds the **apparent vertex** of `e1` and `e2`
//! (when a contact is an edge's endpoint the event is an EV event of that vertex). `e3` may be
//! hidden on one side (it emerges through the crossing). So every EEE event at `s` is a
//! candidate of the map on either side of `s`, as long as no other event lies in between: an
//! apparent vertex of that map with **any** third edge. EV events are taken from the
//! vertex–edge pairs of the scene, as in the brute force: a vertex emerging from behind a
//! contour is in no map before it appears. "Any" edge and "every" pair are narrowed by
//! [`Reach`](super::reach): only edges that a line of the candidate's kind through the light
//! can meet (a bounding-volume tree queried with pencils of planes, proven in interval
//! arithmetic), which drops no pair or triple with a candidate. Each candidate is evaluated
//! once, with the brute force's exact tests ([`ev_points_reached`], [`eee_candidates`]).
//!
//! Hence an interval `(lo, hi)` whose map at an interior rational has no candidate strictly
//! inside holds no event: the event nearest to that parameter would be one. The sweep keeps a
//! partition of `[0, 1]` (first cut at the face critical points and the EV candidates),
//! certifies each interval by its map or splits it at the candidates inside, and ends when
//! every interval is certified. The events are then the candidates at the bounds across which
//! the certified signatures differ, as in the brute force
//! ([`critical_points`](super::critical_points)), which it must equal on the set of
//! parameters — `tests/critical_points.rs` checks it exactly on every scene there, degenerate
//! lattice scenes included; at an event the kinds listed are the candidates found (the brute
//! force may list more coincident EEE generators).
//!
//! Cost: a tree query per vertex (EV partners) and per distinct apparent vertex met (third
//! edges), one quadratic per edge they return — instead of `O(V·E)` pairs and `O(E³)`
//! triples. The statistics count the pairs and triples the filters keep.

use super::critical::{
    eee_candidates, ev_points_reached, face_points, keep_changes, rational_between, sort_points,
    CriticalPoint, CriticalStats, LightSeg, MapSignature,
};
use super::reach::Reach;
use super::{VertexKind, VisibilityMap};
use crate::kernel::Point3;
use crate::num::{cmp_surds, filter, RationalBackend, Surd, Q};
use crate::scene::{EdgeId, Scene};
use std::cmp::Ordering;
use std::collections::{BTreeMap, BTreeSet};

/// The apparent vertices of a map, as sorted pairs of scene edges (every pair of a
/// degenerate vertex of three or more edges).
fn apparent_pairs(map: &VisibilityMap) -> BTreeSet<[EdgeId; 2]> {
    let mut out = BTreeSet::new();
    for mv in &map.vertices {
        if let VertexKind::Apparent(es) = &mv.kind {
            for (i, &x) in es.iter().enumerate() {
                for &y in &es[i + 1..] {
                    out.insert([x.min(y), x.max(y)]);
                }
            }
        }
    }
    out
}

/// All critical points of the light segment `a b`, by the sweep described in the module docs:
/// the same parameters as the brute force [`critical_points`](super::critical_points), sorted
/// the same way, with its [`CriticalStats`] (`maps` counts the maps the sweep built).
///
/// ```
/// use penumbra::scene::{Light, Scene};
/// use penumbra::visibility::{critical_points, critical_points_sweep};
/// use penumbra::kernel::Point3;
/// use penumbra::num::Q;
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let scene = Scene::builder()
///     .add_lamina(vec![p(-8, -8, 0), p(8, -8, 0), p(8, 8, 0), p(-8, 8, 0)])
///     .add_box(p(0, 0, 0), p(1, 1, 1))
///     .add_box(p(3, 0, 0), p(4, 1, 2))
///     .build()
///     .unwrap();
/// let (a, b) = (p(-2, 3, 5), p(6, -1, 4));
/// let (sweep, _) = critical_points_sweep(&scene, &a, &b);
/// let (brute, _) = critical_points(&scene, &a, &b);
/// let ts = |v: &[penumbra::visibility::CriticalPoint]| {
///     let mut t: Vec<_> = v.iter().map(|c| c.t.clone()).collect();
///     t.dedup();
///     t
/// };
/// assert_eq!(ts(&sweep), ts(&brute));
/// ```
pub fn critical_points_sweep(
    scene: &Scene,
    a: &Point3<Q>,
    b: &Point3<Q>,
) -> (Vec<CriticalPoint>, CriticalStats) {
    let (cps, st, _) = critical_points_sweep_maps(scene, a, b);
    (cps, st)
}

/// The maps a sweep built, by the parameter of their light point (each once).
pub type SweepMaps = Vec<(Q, VisibilityMap)>;

/// [`critical_points_sweep`], with the visibility maps it built (at the rational parameters
/// it chose between candidates), for callers that need maps along the light
/// (`shadow::linear` takes those at its own interval parameters instead of building them
/// again).
pub fn critical_points_sweep_maps(
    scene: &Scene,
    a: &Point3<Q>,
    b: &Point3<Q>,
) -> (Vec<CriticalPoint>, CriticalStats, SweepMaps) {
    let mut st = CriticalStats::default();
    let mut maps: SweepMaps = Vec::new();
    let l = LightSeg::new(a, b);
    let zero = Surd::rational(Q::from_i64_exact(0));
    let one = Surd::rational(Q::from_i64_exact(1));
    let reach = Reach::new(scene, &l);
    let mut cands = face_points(scene, &l, &mut st);
    cands.extend(ev_points_reached(scene, &l, &reach, &mut st));
    // EEE candidates of the apparent vertices met, by triple
    let mut memo: BTreeMap<[EdgeId; 3], Vec<CriticalPoint>> = BTreeMap::new();
    let mut pairs_done: BTreeSet<[EdgeId; 2]> = BTreeSet::new();
    let inside = |t: &Surd<Q>, lo: &Surd<Q>, hi: &Surd<Q>| {
        cmp_surds(lo, t) == Ordering::Less && cmp_surds(t, hi) == Ordering::Less
    };
    // the partition: cut at the face critical points and the EV candidates first
    let mut cuts: Vec<Surd<Q>> = cands
        .iter()
        .map(|c| c.t.clone())
        .filter(|t| inside(t, &zero, &one))
        .collect();
    cuts.sort_by(cmp_surds);
    cuts.dedup_by(|x, y| cmp_surds(x, y) == Ordering::Equal);
    let mut pending: Vec<(Surd<Q>, Surd<Q>)> = Vec::new();
    let mut prev = zero.clone();
    for c in cuts.into_iter().chain(std::iter::once(one.clone())) {
        pending.push((prev, c.clone()));
        prev = c;
    }
    let mut certified: Vec<(Surd<Q>, Surd<Q>, MapSignature)> = Vec::new();
    // Exactly, the intervals ever pending form a tree whose leaves (the certified intervals)
    // partition [0, 1] at distinct candidates and whose inner nodes split in two or more: with
    // C candidates at most 2C + 2 intervals are ever popped. Plain f64 comparisons may not
    // be consistent enough for that (a candidate inside an interval it bounds): the bound
    // is checked, so that every mode ends.
    //
    // The pending intervals are taken in rounds: the maps at their midpoints built in
    // parallel (`filter::par_map`: the same maps and counts on any number of threads), then
    // each interval, in a fixed order, split at every candidate known so far or certified.
    let mut popped = 0usize;
    while !pending.is_empty() {
        let round: Vec<(Surd<Q>, Surd<Q>, Q)> = std::mem::take(&mut pending)
            .into_iter()
            .rev()
            .map(|(lo, hi)| {
                let m = rational_between(&lo, &hi);
                (lo, hi, m)
            })
            .collect();
        let built = filter::par_map(&round, |(_, _, m)| VisibilityMap::build(scene, &l.at(m)));
        for ((lo, hi, m), map) in round.into_iter().zip(built) {
            popped += 1;
            let known = cands.len() + memo.values().map(Vec::len).sum::<usize>();
            assert!(
                popped <= 2 * known + 2,
                "more intervals than the critical-point candidates allow: inconsistent comparisons"
            );
            st.maps += 1;
            let sig: MapSignature = map.as_ref().ok().map(|mp| mp.signature());
            let mut split: Vec<Surd<Q>> = Vec::new();
            if let Ok(map) = &map {
                for pair in apparent_pairs(map) {
                    if !pairs_done.insert(pair) {
                        continue;
                    }
                    for e1 in reach.eee_edges(pair) {
                        let mut es = [e1, pair[0], pair[1]];
                        es.sort_unstable();
                        memo.entry(es).or_insert_with(|| {
                            eee_candidates(scene, &l, Some(&reach), es, &mut st)
                        });
                    }
                }
            }
            if let Ok(map) = map {
                maps.push((m, map));
            }
            // every candidate known so far splits the interval (EV ones included)
            split.extend(
                cands
                    .iter()
                    .chain(memo.values().flatten())
                    .map(|c| c.t.clone())
                    .filter(|t| inside(t, &lo, &hi)),
            );
            if split.is_empty() {
                certified.push((lo, hi, sig));
                continue;
            }
            split.sort_by(cmp_surds);
            split.dedup_by(|x, y| cmp_surds(x, y) == Ordering::Equal);
            let mut prev = lo;
            for c in split.into_iter().chain(std::iter::once(hi)) {
                pending.push((prev, c.clone()));
                prev = c;
            }
        }
    }
    certified.sort_by(|x, y| cmp_surds(&x.0, &y.0));
    cands.extend(memo.into_values().flatten());
    sort_points(&mut cands);
    // the certified interval holding the open interval just left (or right) of t
    let sig_near = |t: &Surd<Q>, left: bool| -> &MapSignature {
        let i = certified
            .iter()
            .position(|(lo, hi, _)| {
                if left {
                    cmp_surds(lo, t) == Ordering::Less && cmp_surds(t, hi) != Ordering::Greater
                } else {
                    cmp_surds(lo, t) != Ordering::Greater && cmp_surds(t, hi) == Ordering::Less
                }
            })
            .expect("the certified intervals partition [0, 1]");
        &certified[i].2
    };
    let out = keep_changes(cands, &mut st, |t, st| {
        if cmp_surds(t, &zero) == Ordering::Equal {
            l.signature_at(scene, &Q::from_i64_exact(0), st) != *sig_near(&zero, false)
        } else if cmp_surds(t, &one) == Ordering::Equal {
            l.signature_at(scene, &Q::from_i64_exact(1), st) != *sig_near(&one, true)
        } else {
            sig_near(t, true) != sig_near(t, false)
        }
    });
    (out, st, maps)
}
