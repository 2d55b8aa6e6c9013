//! Closing gaps: the planar shadow edges of two edges whose occluders lie on opposite sides
//! of their common plane.
//!
//! At a planar critical point `t` the light point `L(t)` lies in a plane `π` holding two scene
//! edges `e` and `f` of different solids. When the solids lie on opposite sides of `π` (two
//! boxes side by side, seen along the plane of a vertical edge of each), the gap between them
//! seen from the light closes at `t`: receiver points on one side of the line `ℓ = π ∩ R` see
//! a sliver of the light between `e` and `f` just after (or before) `t`, points on the other
//! side see none, and the sliver shrinks to nothing on `ℓ`. From `L(t)` itself the receiver
//! is seen along `π` only, so the point-light edges there (and `super::linear`'s planar
//! pieces of them) miss this edge.
//!
//! It is read off the interval on the open side, where the receiver is seen through the gap,
//! between a shadow edge cast by `e` and one cast by `f`. Their limits as the eye reaches
//! `L(t)` (`super::limit`) lie on `ℓ`; the gap's floor shrinks onto the part they share, which
//! is the planar edge (casting `e`, partner `f`).

use super::linear::{EyePlanes, PlanarEdge};
use super::point::ShadowEdge;
use crate::kernel::vec3;
use crate::num::{filter, ExactRing, Interval, Ring, Sign, Q};
use crate::scene::{EdgeId, Scene};

/// The side of the plane `n · (x − eye) = 0` a solid lies on: `Positive`/`Negative` when all
/// its vertices are on that closed side and some strictly, `Zero` when it crosses the plane
/// or lies in it.
fn side(scene: &Scene, solid: usize, n: &[Q; 3], eye: &[Q; 3]) -> Sign {
    let (mut pos, mut neg) = (false, false);
    let (ni, ei) = (
        n.each_ref().map(Interval::enclosing),
        eye.each_ref().map(Interval::enclosing),
    );
    for v in scene.solids[solid].vertices.clone() {
        // in intervals first (counted as `facing`), exactly when they straddle zero
        let x = &scene.vertices[v];
        let sign = filter::proven_or_exact(
            filter::Pred::Facing,
            || vec3::dot(&ni, &vec3::sub(&x.enclose(), &ei)).sign(),
            || vec3::dot(n, &vec3::sub(x.coords(), eye)).exact_sign(),
        );
        match sign {
            Sign::Positive => pos = true,
            Sign::Negative => neg = true,
            Sign::Zero => {}
        }
    }
    match (pos, neg) {
        (true, false) => Sign::Positive,
        (false, true) => Sign::Negative,
        _ => Sign::Zero,
    }
}

/// Whether two edges lie on one line.
fn collinear(scene: &Scene, e: EdgeId, f: EdgeId) -> bool {
    let pt = |v: usize| scene.vertices[v].coords();
    let (ea, eb) = (pt(scene.edges[e].a), pt(scene.edges[e].b));
    let d = vec3::sub(eb, ea);
    [scene.edges[f].a, scene.edges[f].b].iter().all(|&v| {
        vec3::cross(&d, &vec3::sub(pt(v), ea))
            .iter()
            .all(|c| c.is_zero())
    })
}

/// The pairs `(e, f)`, `e < f`, of edges in one plane through `eye` (on distinct lines) whose
/// solids lie on opposite sides of it: where a gap between occluders may close.
pub(super) fn gap_pairs(scene: &Scene, eye: &[Q; 3], planes: &EyePlanes) -> Vec<(EdgeId, EdgeId)> {
    let solid = |e: EdgeId| scene.polygons[scene.edges[e].polygons[0]].solid;
    let mut out = Vec::new();
    for (n, edges) in planes.groups() {
        if edges.len() < 2 || edges.iter().all(|&e| solid(e) == solid(edges[0])) {
            continue;
        }
        let sides: Vec<Sign> = edges
            .iter()
            .map(|&e| side(scene, solid(e), n, eye))
            .collect();
        for i in 0..edges.len() {
            for j in i + 1..edges.len() {
                let opposite = matches!(
                    (sides[i], sides[j]),
                    (Sign::Positive, Sign::Negative) | (Sign::Negative, Sign::Positive)
                );
                if opposite && !collinear(scene, edges[i], edges[j]) {
                    let (e, f) = (edges[i].min(edges[j]), edges[i].max(edges[j]));
                    out.push((e, f));
                }
            }
        }
    }
    out.sort_unstable();
    out
}

/// The closing-gap planar edges at `t` of the pairs `pairs`, from the one-sided limit edges
/// `limits` (`[before, after]`, `super::limit`): for each pair and side, the part two limit
/// edges on one receiver, one casting `e` and one casting `f`, share on their common line.
pub(super) fn closing_edges(
    t: &Q,
    pairs: &[(EdgeId, EdgeId)],
    limits: &[Vec<ShadowEdge>; 2],
) -> Vec<PlanarEdge> {
    let mut out: Vec<PlanarEdge> = Vec::new();
    for side in limits {
        for &(e, f) in pairs {
            for s1 in side.iter().filter(|s| s.casting.contains(&e)) {
                for s2 in side
                    .iter()
                    .filter(|s| s.casting.contains(&f) && s.receiver == s1.receiver)
                {
                    let Some(edge) = shared(s1, s2) else { continue };
                    let dup = out.iter().any(|p| {
                        p.partner == f && p.edge.receiver == edge.receiver && {
                            let mut a = p.edge.endpoints.clone();
                            let mut b = edge.endpoints.clone();
                            a.sort_by(|x, y| x.coords().cmp(y.coords()));
                            b.sort_by(|x, y| x.coords().cmp(y.coords()));
                            a == b
                        }
                    });
                    if !dup {
                        out.push(PlanarEdge {
                            t: t.clone(),
                            partner: f,
                            edge,
                        });
                    }
                }
            }
        }
    }
    out
}

/// `s1` cut to the part of positive length it shares with `s2`, when they lie on one line.
fn shared(s1: &ShadowEdge, s2: &ShadowEdge) -> Option<ShadowEdge> {
    let (x0, x1) = (s1.endpoints[0].coords(), s1.endpoints[1].coords());
    let d = vec3::sub(x1, x0);
    let len2 = vec3::dot(&d, &d);
    let inv = len2.inv()?;
    let along = |x: &[Q; 3]| -> Option<Q> {
        let r = vec3::sub(x, x0);
        if !vec3::cross(&d, &r).iter().all(|c| c.is_zero()) {
            return None; // off s1's line
        }
        Some(vec3::dot(&r, &d) * inv.clone())
    };
    let (ua, ub) = (
        along(s2.endpoints[0].coords())?,
        along(s2.endpoints[1].coords())?,
    );
    s1.cut(ua, ub)
}

// (the boxes are made with `generators`, which comes with the `proptest` feature)
#[cfg(all(test, feature = "proptest"))]
mod tests {
    use super::*;
    use crate::kernel::Point3;
    use crate::num::RationalBackend;
    use crate::scene::Light;
    use crate::shadow::linear::lerp_q;
    use crate::shadow::linear_light_shadows;

    fn q(n: i64, d: i64) -> Q {
        Q::from_i64_exact(n) / Q::from_i64_exact(d)
    }

    /// The pairs at every rational critical point of the light, in the filtered and the exact
    /// mode (which must agree), and how many there are.
    fn pairs_both_modes(scene: &Scene) -> usize {
        let Some(Light::Linear([a, b])) = scene.lights.first() else {
            unreachable!("a linear light")
        };
        let (a, b) = (a.coords().clone(), b.coords().clone());
        let s = linear_light_shadows(scene, 0).expect("shadows");
        let mut n = 0;
        for t in s.critical.iter().filter_map(|c| c.t.as_rational()) {
            let eye = lerp_q(&a, &b, t);
            let planes = EyePlanes::new(scene, &eye);
            let fast = gap_pairs(scene, &eye, &planes);
            let exact = filter::with_arithmetic(filter::Arithmetic::Exact, || {
                gap_pairs(scene, &eye, &planes)
            });
            assert_eq!(fast, exact, "t = {t:?}");
            n += fast.len();
        }
        n
    }

    /// `gap_pairs` (the solids' sides of a plane through the eye decided in intervals first) is
    /// the same in the exact mode: on `tests/linear_light.rs`' hand-derived closing gap (two
    /// lattice boxes side by side, vertices in the plane) and on the same scene moved by a
    /// generic rational shear and offset (every coordinate a fraction of many bits).
    #[test]
    fn gap_pairs_filtered_are_exact() {
        let boxes = |map: &dyn Fn([i64; 3]) -> [Q; 3]| {
            let mut sb = Scene::builder();
            let p = |v: [i64; 3]| Point3::new(map(v));
            for (lo, hi) in [([2, 0, 0], [3, 1, 2]), ([0, 0, 0], [1, 1, 1])] {
                // a box as a parallelepiped, so that a sheared one stays a solid: the map is
                // affine, so its edges are the images' differences
                let o = map(lo);
                let side = |k: usize| {
                    let mut c = lo;
                    c[k] = hi[k];
                    vec3::sub(&map(c), &o)
                };
                let (vs, faces) =
                    crate::generators::parallelepiped(&o, &side(0), &side(1), &side(2))
                        .expect("not flat");
                sb.add_polyhedron(vs, faces);
            }
            sb.add_light(Light::Linear([p([5, 3, 4]), p([0, 2, 4])]));
            sb.build().expect("valid")
        };
        let lattice = boxes(&|v: [i64; 3]| v.map(Q::from_i64_exact));
        assert!(pairs_both_modes(&lattice) > 0, "the closing gap's pair");
        let generic = boxes(&|v: [i64; 3]| {
            let [x, y, z] = v.map(Q::from_i64_exact);
            [
                x.clone() + q(3, 17) * y.clone() + q(1, 1_000_003),
                y.clone() + q(-2, 13) * z.clone() + q(7, 999_983),
                z + q(5, 23) * x - q(1, 7_919),
            ]
        });
        assert!(
            pairs_both_modes(&generic) > 0,
            "the sheared closing gap's pair"
        );
    }
}
