//! The shadow edges of a linear light's end, as seen from *inside* the light: the limits, as
//! the eye moves to the end along the light, of the point-light shadow edges cast from the
//! interval next to it.
//!
//! The discontinuities a linear light's end contributes are where the visible part of the
//! light starting at that end appears or vanishes. They are the point-light shadow edges of
//! the end itself only when the end is in general position. When the end lies in a polygon's
//! plane — the light along an edge of a box ending at its vertex, or ending on the receiver —
//! the end's own view is degenerate: from a box's corner the box's faces through it are seen
//! edge-on and cast edges that separate nothing the light sees (points lit by the corner alone),
//! and from a point of the floor nothing is cast on the floor at all, while the light just
//! above the floor casts long shadows of everything standing on it.
//!
//! So the end's edges are taken from the visibility map of the interval next to the end (its
//! combinatorics is constant there, `visibility::sweep`): for each of its shadow edges, with the
//! eye `L(u) = E + u·(O − E)` moving to the end `E` (`u → 0+`), every endpoint — the hit of a
//! map vertex's direction on the receiver's plane — is a rational function of `u` with exact
//! coefficients, bounded on the interval, and its limit is read off the lowest-order terms.
//! Limits of zero length (a vertex on the light's line casts one point) are dropped. In general
//! position the limits are exactly the end's own point-light edges.

use super::linear::TraceGenerator;
use super::point::{shadow_edges_of, Only, ShadowEdge};
use super::ShadowError;
use crate::kernel::{vec3, Point3};
use crate::num::{ExactRing, Ring, Q};
use crate::scene::{EdgeId, PolygonId, Scene};
use crate::visibility::{VertexKind, VisibilityMap};

/// A polynomial in `u` with exact coefficients, lowest order first.
#[derive(Clone, Debug)]
struct Poly(Vec<Q>);

impl Poly {
    fn constant(c: Q) -> Poly {
        Poly(vec![c])
    }
    /// `c0 + c1·u`.
    fn linear(c0: Q, c1: Q) -> Poly {
        Poly(vec![c0, c1])
    }
    fn coef(&self, k: usize) -> Q {
        self.0.get(k).cloned().unwrap_or_else(Q::zero)
    }
    fn add(&self, o: &Poly) -> Poly {
        let n = self.0.len().max(o.0.len());
        Poly((0..n).map(|k| self.coef(k) + o.coef(k)).collect())
    }
    fn sub(&self, o: &Poly) -> Poly {
        let n = self.0.len().max(o.0.len());
        Poly((0..n).map(|k| self.coef(k) - o.coef(k)).collect())
    }
    fn mul(&self, o: &Poly) -> Poly {
        let mut c = vec![Q::zero(); self.0.len() + o.0.len() - 1];
        for (i, x) in self.0.iter().enumerate() {
            if x.is_zero() {
                continue;
            }
            for (j, y) in o.0.iter().enumerate() {
                c[i + j] = c[i + j].clone() + x.clone() * y.clone();
            }
        }
        Poly(c)
    }
    /// The value at `u`.
    fn at(&self, u: &Q) -> Q {
        self.0
            .iter()
            .rev()
            .fold(Q::zero(), |acc, c| acc * u.clone() + c.clone())
    }
    /// The lowest order with a nonzero coefficient.
    fn order(&self) -> Option<usize> {
        self.0.iter().position(|c| !c.is_zero())
    }
}

type PVec = [Poly; 3];

fn pdot(a: &PVec, b: &PVec) -> Poly {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1])).add(&a[2].mul(&b[2]))
}

fn pcross(a: &PVec, b: &PVec) -> PVec {
    [
        a[1].mul(&b[2]).sub(&a[2].mul(&b[1])),
        a[2].mul(&b[0]).sub(&a[0].mul(&b[2])),
        a[0].mul(&b[1]).sub(&a[1].mul(&b[0])),
    ]
}

fn pconst(v: &[Q; 3]) -> PVec {
    v.clone().map(Poly::constant)
}

/// The lowest-order nonzero coefficient vector of `v` (its direction as `u → 0+`).
fn leading(v: &PVec) -> Option<[Q; 3]> {
    let k = v.iter().filter_map(Poly::order).min()?;
    Some([0, 1, 2].map(|i| v[i].coef(k)))
}

/// The shadow edges of the end `end` of the linear light `light` (the other end `other`), as
/// limits of those cast from `eye = end + u_m·(other − end)`, a point of the interval next to
/// the end whose visibility map is `map`.
pub(super) fn end_edges(
    scene: &Scene,
    light: usize,
    end: &[Q; 3],
    other: &[Q; 3],
    u_m: &Q,
    map: &VisibilityMap,
) -> Result<Vec<ShadowEdge>, ShadowError> {
    end_edges_of(scene, light, end, other, u_m, map, Only::all())
}

/// [`end_edges`] of the map edges some of whose scene edges pass `keep` only.
pub(super) fn end_edges_of(
    scene: &Scene,
    light: usize,
    end: &[Q; 3],
    other: &[Q; 3],
    u_m: &Q,
    map: &VisibilityMap,
    only: Only<impl Fn(EdgeId) -> bool, impl Fn(PolygonId) -> bool>,
) -> Result<Vec<ShadowEdge>, ShadowError> {
    let w = vec3::sub(other, end);
    let eye = [0, 1, 2].map(|k| end[k].clone() + u_m.clone() * w[k].clone());
    // L(u) = end + u w
    let l: PVec = [0, 1, 2].map(|k| Poly::linear(end[k].clone(), w[k].clone()));
    let mut out = Vec::new();
    for mut se in shadow_edges_of(scene, light, &eye, map, only)? {
        let me = &map.edges[se.map_edge];
        let mut dirs: Vec<PVec> = Vec::with_capacity(2);
        let mut ends: Vec<Point3<Q>> = Vec::with_capacity(2);
        for &v in &me.ends {
            let mv = &map.vertices[v];
            let dir = direction(scene, &mv.kind, &l, u_m, map.direction(v)).ok_or_else(|| {
                ShadowError::Inconsistent(format!(
                    "light {light}: map vertex {v} has no direction near the light's end"
                ))
            })?;
            let x = hit_limit(scene, se.receiver, &l, &dir).ok_or_else(|| {
                ShadowError::Inconsistent(format!(
                    "light {light}: the shadow of map vertex {v} on polygon {} leaves it at the \
                     light's end",
                    se.receiver
                ))
            })?;
            ends.push(Point3::new(x));
            dirs.push(dir);
        }
        let [e0, e1]: [Point3<Q>; 2] = ends.try_into().expect("two ends");
        if e0 == e1 {
            continue; // the limit is one point (a vertex on the light's line)
        }
        // the lit side: the limit direction of the normal, with the orientation of the edge
        // cast from the interval (d0 × d1 there, up to the sign shadow_edges chose)
        let n_m = vec3::cross(map.direction(me.ends[0]), map.direction(me.ends[1]));
        let flip = vec3::dot(&n_m, &se.lit_normal) < Q::zero();
        if let Some(nl) = leading(&pcross(&dirs[0], &dirs[1])) {
            se.lit_normal = if flip { nl.map(|c| -c) } else { nl };
        }
        se.lit_offset = vec3::dot(&se.lit_normal, end);
        se.endpoints = [e0, e1];
        out.push(se);
    }
    Ok(out)
}

/// `v − L(u)` for scene vertex `v`.
fn to_vertex(scene: &Scene, l: &PVec, v: usize) -> PVec {
    let p = pconst(scene.vertices[v].coords());
    [0, 1, 2].map(|k| p[k].sub(&l[k]))
}

/// A normal of the plane through `L(u)` and scene edge `e`.
fn edge_plane(scene: &Scene, l: &PVec, e: usize) -> PVec {
    let ed = &scene.edges[e];
    pcross(&to_vertex(scene, l, ed.a), &to_vertex(scene, l, ed.b))
}

/// A map vertex's direction from `L(u)` as polynomials: `v − L` for a real vertex; for an
/// apparent one the line where the planes through the eye and its two edges meet, oriented
/// like the map's direction at `u_m`.
fn direction(scene: &Scene, kind: &VertexKind, l: &PVec, u_m: &Q, at_m: &[Q; 3]) -> Option<PVec> {
    let d = match kind {
        VertexKind::Real(v) => to_vertex(scene, l, *v),
        VertexKind::Apparent(es) => {
            // two of its edges whose planes through the eye differ at u_m (three or more
            // edges cross at a degenerate apparent vertex)
            let (d, s) = es
                .iter()
                .enumerate()
                .flat_map(|(i, &e1)| es[i + 1..].iter().map(move |&e2| (e1, e2)))
                .map(|(e1, e2)| {
                    let d = pcross(&edge_plane(scene, l, e1), &edge_plane(scene, l, e2));
                    let s = vec3::dot(&d.clone().map(|c| c.at(u_m)), at_m);
                    (d, s)
                })
                .find(|(_, s)| !s.is_zero())?;
            if s < Q::zero() {
                d.map(|c| Poly::constant(Q::zero()).sub(&c))
            } else {
                d
            }
        }
    };
    Some(d)
}

/// The limit as `u → 0+` of the point where the line through `L(u)` with direction `dir(u)`
/// meets polygon `p`'s plane, when it is finite:
/// `X = L + s·dir`, `s = (offset − n·L) / (n·dir)`, i.e.
/// `X = (L (n·dir) + (offset − n·L) dir) / (n·dir)`.
fn hit_limit(scene: &Scene, p: usize, l: &PVec, dir: &PVec) -> Option<[Q; 3]> {
    let poly = &scene.polygons[p];
    let n = pconst(&poly.normal);
    let den = pdot(&n, dir);
    let f = Poly::constant(poly.offset.clone()).sub(&pdot(&n, l));
    let num: PVec = [0, 1, 2].map(|k| l[k].mul(&den).add(&f.mul(&dir[k])));
    limit(&num, &den)
}

/// The limit of `num / den` as `u → 0+`, when it is finite.
fn limit(num: &PVec, den: &Poly) -> Option<[Q; 3]> {
    let k = den.order()?;
    if num.iter().any(|c| (0..k).any(|j| !c.coef(j).is_zero())) {
        return None;
    }
    let d = den.coef(k);
    Some([0, 1, 2].map(|i| num[i].coef(k) / d.clone()))
}

/// The point traced by `g` on polygon `p`'s plane as the eye `L(u) = at + u·w` reaches `at`
/// (`u → 0+`): the trace's end at a bound of its span where the construction at the bound
/// itself degenerates (the eye on one of the edges' lines, so that the line through the eye
/// meeting both is not the meet of two planes). `None` if the limit is not finite.
pub(super) fn trace_limit(
    scene: &Scene,
    g: &TraceGenerator,
    p: usize,
    at: &[Q; 3],
    w: &[Q; 3],
) -> Option<[Q; 3]> {
    let l: PVec = [0, 1, 2].map(|k| Poly::linear(at[k].clone(), w[k].clone()));
    let dir = match g {
        TraceGenerator::Vertex(v) => to_vertex(scene, &l, *v),
        TraceGenerator::Edges([e2, e3]) => {
            pcross(&edge_plane(scene, &l, *e2), &edge_plane(scene, &l, *e3))
        }
    };
    hit_limit(scene, p, &l, &dir)
}
