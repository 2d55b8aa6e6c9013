//! What the lines of a linear light's critical-point candidates can reach: bounding-volume
//! trees over the scene's edges, polygons and solids (`kernel::box_tree`), queried with the
//! families of planes that hold those lines, so that the sweep ([`super::sweep`]) evaluates
//! the vertex–edge pairs and edge triples that can meet one line through the light instead of
//! all of them.
//!
//! Every filter is a necessary condition, proven in interval arithmetic before anything is
//! dropped:
//! * an **EV** critical line through `L(t)` and vertex `v` lies in the plane through the
//!   light's line and `v`, and between the lines `L(0) v` and `L(1) v` of that plane — so its
//!   edge meets that plane and the pencil of planes through `L(t)` and the normal line at `v`;
//! * an **EEE** line through `L(s)` meeting edges `e1`, `e2` and `e3` lies in the plane
//!   through `L(s)` and `e1` and in the one through `L(s)` and `e2` — so `e3` meets both
//!   pencils (and `e2` the first, `e1` the second) for some `s ∈ [0, 1]`;
//! * a line of sight crosses or touches only polygons whose boxes it meets, and a point lies
//!   inside a solid only within the solid's box;
//! * a line of sight whose two ends lie strictly on one side of a polygon's plane does not
//!   cross the polygon, and where the ends lie strictly on opposite sides, the crossing point's
//!   enclosure may lie strictly inside or outside the polygon's projection
//!   ([`Reach::plane_value`], [`strict`], [`Reach::locate`]: every sign proven, counted as `facing`
//!   decisions; the exact test decides the rest).
//!
//! An item is dropped only when no line of its kind can meet it, where the exact test
//! (`critical::ev_candidate`, `critical::eee_candidates`, `critical::free`) would have
//! returned nothing; so the critical points found are the same, exactly
//! (`tests/critical_points.rs` checks the sweep against the brute force, which uses no
//! filter). The statistics of the sweep count only the candidates the filters keep.

use super::critical::LightSeg;
use crate::kernel::box_tree::{
    boxes_meet, enclosing_box, segment_meets_box, Box3, BoxTree, PlaneFamily,
};
use crate::kernel::vec3::{cross, dot, sub};
use crate::num::{Interval, Sign, Q};
use crate::scene::{EdgeId, PolygonId, Scene, VertexId};

/// The enclosure of a rational.
pub(super) fn interval(q: &Q) -> Interval {
    Interval::enclosing(q)
}

fn point(c: &[Q; 3]) -> [Interval; 3] {
    [0, 1, 2].map(|k| interval(&c[k]))
}

/// A sign proven nonzero (`None` for zero, or an interval that may hold zero): the side of a
/// plane a box lies strictly on, from [`Reach::plane_value`].
pub(super) fn strict(s: Sign) -> Option<Sign> {
    matches!(s, Sign::Positive | Sign::Negative).then_some(s)
}

/// The whole light, `s ∈ [0, 1]`.
const WHOLE: [Interval; 2] = [Interval::ZERO, Interval::ONE];

/// The scene's trees and the light, in interval arithmetic.
pub(super) struct Reach {
    a: [Interval; 3],
    u: [Interval; 3],
    vertices: Vec<[Interval; 3]>,
    ends: Vec<[VertexId; 2]>,
    edges: BoxTree,
    polygons: BoxTree,
    solids: BoxTree,
    /// Each polygon's plane `n · x = offset` in enclosures, and the two axes its
    /// dominant-axis projection keeps (as `critical::in_polygon` projects it).
    planes: Vec<PlaneEnc>,
}

struct PlaneEnc {
    n: [Interval; 3],
    offset: Interval,
    axes: (usize, usize),
}

impl Reach {
    /// The trees of `scene` for the light `l`.
    pub(super) fn new(scene: &Scene, l: &LightSeg) -> Reach {
        let vertices: Vec<[Interval; 3]> = scene.vertices.iter().map(|v| v.enclose()).collect();
        let ends: Vec<[VertexId; 2]> = scene.edges.iter().map(|e| [e.a, e.b]).collect();
        let hull = |vs: &mut dyn Iterator<Item = VertexId>| -> Box3 {
            let pts: Vec<[Interval; 3]> = vs.map(|v| vertices[v]).collect();
            enclosing_box(&pts)
        };
        let edges = BoxTree::new(
            ends.iter()
                .map(|&[a, b]| hull(&mut [a, b].into_iter()))
                .collect(),
        );
        let polygons = BoxTree::new(
            (0..scene.polygons.len())
                .map(|p| hull(&mut scene.polygons[p].vertices.iter().copied()))
                .collect(),
        );
        let solids = BoxTree::new(
            scene
                .solids
                .iter()
                .map(|s| hull(&mut s.vertices.clone()))
                .collect(),
        );
        let planes = scene
            .polygons
            .iter()
            .map(|poly| {
                let k = crate::kernel::dominant_axis(&poly.normal);
                PlaneEnc {
                    n: point(&poly.normal),
                    offset: interval(&poly.offset),
                    axes: ((k + 1) % 3, (k + 2) % 3),
                }
            })
            .collect();
        Reach {
            a: point(&l.a),
            u: point(&l.u),
            vertices,
            ends,
            edges,
            polygons,
            solids,
            planes,
        }
    }

    fn segment(&self, e: EdgeId) -> [[Interval; 3]; 2] {
        self.ends[e].map(|v| self.vertices[v])
    }

    /// The pencil of planes through edge `e`'s line and the light point.
    fn pencil(&self, e: EdgeId) -> PlaneFamily {
        let [p, q] = self.segment(e);
        PlaneFamily::pencil(&p, &sub(&q, &p), &self.a, &self.u)
    }

    /// The edges (sorted) that may meet a line through `L(t)`, `t ∈ [0, 1]`, and vertex `v`:
    /// the only partners of `v`'s EV candidates.
    pub(super) fn ev_edges(&self, v: VertexId) -> Vec<EdgeId> {
        let x = self.vertices[v];
        // the plane through the light's line and v, and the pencil through L(t) and the
        // normal line of that plane at v: their common lines are the lines L(t) v
        let n = cross(&self.u, &sub(&x, &self.a));
        let plane = PlaneFamily::plane(&x, &n);
        let fan = PlaneFamily::pencil(&x, &n, &self.a, &self.u);
        let keep = |pts: &[[Interval; 3]]| !plane.misses(pts, WHOLE) && !fan.misses(pts, WHOLE);
        let mut out = self
            .edges
            .query(|b| !plane.misses_box(b, WHOLE) && !fan.misses_box(b, WHOLE));
        out.retain(|&e| keep(&self.segment(e)));
        out
    }

    /// The third edges (sorted, the pair's own excluded) that may meet a line through
    /// `L(s)`, `s ∈ [0, 1]`, meeting both edges of `pair`: the only partners of the pair's EEE
    /// candidates. Empty when no such line meets the pair itself.
    pub(super) fn eee_edges(&self, pair: [EdgeId; 2]) -> Vec<EdgeId> {
        let (f, g) = (self.pencil(pair[0]), self.pencil(pair[1]));
        if f.misses(&self.segment(pair[1]), WHOLE) || g.misses(&self.segment(pair[0]), WHOLE) {
            return Vec::new();
        }
        let mut out = self
            .edges
            .query(|b| !f.misses_box(b, WHOLE) && !g.misses_box(b, WHOLE));
        out.retain(|&e| {
            let s = self.segment(e);
            !pair.contains(&e) && !f.misses(&s, WHOLE) && !g.misses(&s, WHOLE)
        });
        out
    }

    /// The polygons (sorted) whose boxes the segment `p0 p1` (enclosures of its ends) may
    /// meet: the only ones it can cross or touch.
    pub(super) fn polygons_meeting(
        &self,
        p0: &[Interval; 3],
        p1: &[Interval; 3],
    ) -> Vec<PolygonId> {
        self.polygons.query(|x| segment_meets_box(p0, p1, x))
    }

    /// An enclosure of `n · x − offset` for polygon `p`'s plane over the box `x`.
    pub(super) fn plane_value(&self, p: PolygonId, x: &[Interval; 3]) -> Interval {
        let pl = &self.planes[p];
        dot(&pl.n, x) - pl.offset
    }

    /// Whether every point of the box `x` projects strictly inside (`Some(true)`) or
    /// strictly outside (`Some(false)`) polygon `p` in its dominant-axis projection, when
    /// intervals decide every test of the winding count `critical::in_polygon` makes (each
    /// edge's orientation nonzero, each comparison of ordinates strict); `None` otherwise.
    /// The exact test then takes the same branches and returns the same answer.
    pub(super) fn locate(&self, scene: &Scene, p: PolygonId, x: &[Interval; 3]) -> Option<bool> {
        let (i, j) = self.planes[p].axes;
        let q = [x[i], x[j]];
        let vs = &scene.polygons[p].vertices;
        // `a <= b` and `a > b`, proven
        let le = |a: Interval, b: Interval| {
            if a.hi() <= b.lo() {
                Some(true)
            } else if a.lo() > b.hi() {
                Some(false)
            } else {
                None
            }
        };
        let mut winding = 0i64;
        for k in 0..vs.len() {
            let (u, v) = (self.vertices[vs[k]], self.vertices[vs[(k + 1) % vs.len()]]);
            let (u, v) = ([u[i], u[j]], [v[i], v[j]]);
            let o = crate::kernel::orient2d_in(&u, &v, &q).and_then(strict)?;
            let (u_le, v_le) = (le(u[1], q[1])?, le(v[1], q[1])?);
            let (up, down) = (u_le && !v_le, v_le && !u_le);
            if up && o == Sign::Positive {
                winding += 1;
            } else if down && o == Sign::Negative {
                winding -= 1;
            }
        }
        Some(winding != 0)
    }

    /// The solids (sorted) whose boxes meet `b`: the only ones with interior points in `b`.
    pub(super) fn solids_meeting(&self, b: &Box3) -> Vec<usize> {
        self.solids.query(|x| boxes_meet(x, b))
    }
}

#[cfg(all(test, feature = "proptest"))]
mod tests {
    use super::*;
    use crate::generators;
    use crate::scene::Light;
    use crate::visibility::critical::{eee_candidates, ev_candidate, CriticalStats};
    use proptest::strategy::{Strategy, ValueTree};
    use proptest::test_runner::TestRunner;

    /// Every vertex–edge pair and edge triple with an exact candidate (the brute force's tests,
    /// no filter) is kept by the filters, with the same candidates when `free` uses the trees.
    fn check(scene: &Scene) -> (usize, usize) {
        let Some(Light::Linear([a, b])) =
            scene.lights.iter().find(|l| matches!(l, Light::Linear(_)))
        else {
            panic!("a linear light");
        };
        let l = LightSeg::new(a, b);
        let reach = Reach::new(scene, &l);
        let mut st = CriticalStats::default();
        let (mut ev, mut eee) = (0, 0);
        for v in 0..scene.vertices.len() {
            let kept = reach.ev_edges(v);
            for e in 0..scene.edges.len() {
                let exact = ev_candidate(scene, &l, None, v, e, &mut st);
                if let Some(c) = &exact {
                    ev += 1;
                    assert!(kept.contains(&e), "EV pair ({v}, {e}) dropped: {c:?}");
                    let again = ev_candidate(scene, &l, Some(&reach), v, e, &mut st);
                    assert_eq!(again.map(|c| c.t), Some(c.t.clone()));
                }
            }
        }
        let ne = scene.edges.len();
        let kept: Vec<Vec<Vec<EdgeId>>> = (0..ne)
            .map(|x| (0..ne).map(|y| reach.eee_edges([x, y])).collect())
            .collect();
        for e1 in 0..ne {
            for e2 in e1 + 1..ne {
                for e3 in e2 + 1..ne {
                    let es = [e1, e2, e3];
                    let exact = eee_candidates(scene, &l, None, es, &mut st);
                    if exact.is_empty() {
                        continue;
                    }
                    eee += 1;
                    for (x, y, z) in [(e1, e2, e3), (e1, e3, e2), (e2, e3, e1)] {
                        assert!(
                            kept[x][y].contains(&z),
                            "EEE {es:?} dropped for pair ({x}, {y})"
                        );
                    }
                    let again = eee_candidates(scene, &l, Some(&reach), es, &mut st);
                    let ts = |v: &[crate::visibility::CriticalPoint]| {
                        v.iter().map(|c| c.t.to_string()).collect::<Vec<_>>()
                    };
                    assert_eq!(ts(&again), ts(&exact));
                }
            }
        }
        (ev, eee)
    }

    #[test]
    fn filters_keep_every_exact_candidate_on_lattice_scenes() {
        let scene = crate::scene::grid::boxes_under_linear_light(2).expect("valid grid");
        let (ev, _) = check(&scene);
        assert!(ev > 0, "{ev} EV candidates");
    }

    #[test]
    fn filters_keep_every_exact_candidate_on_generic_scenes() {
        let mut runner = TestRunner::deterministic();
        let (mut ev, mut eee, mut scenes) = (0, 0, 0);
        for strategy in [
            generators::skewed_sticks_spec().boxed(),
            generators::generic_families_spec().boxed(),
        ] {
            let mut found = 0;
            while found < 2 {
                let spec = strategy.new_tree(&mut runner).expect("a draw").current();
                let Ok(scene) = spec.build() else { continue };
                if scene.edges.len() > 60
                    || !scene.lights.iter().any(|l| matches!(l, Light::Linear(_)))
                {
                    continue;
                }
                found += 1;
                scenes += 1;
                let (a, b) = check(&scene);
                ev += a;
                eee += b;
            }
        }
        assert!(
            scenes == 4 && ev > 10 && eee > 0,
            "{scenes} scenes, {ev} EV, {eee} EEE"
        );
    }
}
