//! Independent oracle for linear lights: the backprojection of a point, the exact parts of the
//! light segment it sees and what delimits them, from nothing but the scene's polygons (no
//! visibility map, no critical point, no shadow edge).
//!
//! For a point `x` and the light `L(t) = a + t (b − a)`, polygon `Q` hides `L(t)` from `x` when
//! the segment `x → L(t)` crosses `Q`'s plane strictly between its ends at a point inside `Q`.
//! As `t` moves, that crossing point moves along the line where the plane of `x, a, b` cuts
//! `Q`'s plane, and enters or leaves `Q` exactly where the plane through `x` and an edge of `Q`
//! meets the light. So the candidate parameters are those (one rational per edge) and where
//! the light crosses `Q`'s plane; between consecutive candidates a midpoint test decides
//! (`raycast::blocked`: the segment crosses a polygon, or runs inside the union of the closed
//! solids — from a receiver point under a box to a light along the box's edge it crosses no
//! face strictly between its ends, yet is hidden).
#![allow(dead_code)]

use penumbra::kernel::vec3;
use penumbra::num::{ExactRing, RationalBackend, Q};
use penumbra::scene::Scene;

/// What delimits a visible part of the light.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Delim {
    /// An end of the light (0: `a`, 1: `b`).
    End(u8),
    /// Scene edges whose plane with `x` meets the light there (one generically; two at a
    /// vertex).
    Edges(Vec<usize>),
    /// Where the light crosses a polygon's plane (the polygon sees `x` edge-on there).
    Plane(usize),
}

/// The visible parts of the light from `x`, in order, each with its two delimiters.
pub type Backprojection = Vec<(Delim, Delim)>;

fn lerp(a: &[Q; 3], b: &[Q; 3], t: &Q) -> [Q; 3] {
    [0, 1, 2].map(|k| a[k].clone() + t.clone() * (b[k].clone() - a[k].clone()))
}

/// The parameter where the plane through `x`, `p`, `r` meets the light, if at one point.
fn plane_meets_light(x: &[Q; 3], p: &[Q; 3], r: &[Q; 3], a: &[Q; 3], b: &[Q; 3]) -> Option<Q> {
    let n = vec3::cross(&vec3::sub(p, x), &vec3::sub(r, x));
    let den = vec3::dot(&n, &vec3::sub(b, a));
    if den.is_zero() {
        return None;
    }
    Some(vec3::dot(&n, &vec3::sub(x, a)) / den)
}

/// The backprojection of `x` (a point not on the light's line) onto the light `a b`.
pub fn backprojection(scene: &Scene, x: &[Q; 3], a: &[Q; 3], b: &[Q; 3]) -> Backprojection {
    backprojection_parts(scene, x, a, b)
        .into_iter()
        .map(|(p, q)| (p.1, q.1))
        .collect()
}

/// [`backprojection`] with the parameter of every delimiter: the visible parts
/// `[(t0, d0), (t1, d1)]` in order.
pub fn backprojection_parts(
    scene: &Scene,
    x: &[Q; 3],
    a: &[Q; 3],
    b: &[Q; 3],
) -> Vec<((Q, Delim), (Q, Delim))> {
    let zero = Q::from_i64_exact(0);
    let one = Q::from_i64_exact(1);
    let mut cand: Vec<(Q, Delim)> =
        vec![(zero.clone(), Delim::End(0)), (one.clone(), Delim::End(1))];
    let within = |t: &Q| *t > zero && *t < one;
    // the planes of the polygons holding x (closed): the line from x to a light point in one
    // lies in it, and the edges in it are met there because of that: the plane is the
    // candidate, not they
    let holding: Vec<usize> = (0..scene.polygons.len())
        .filter(|&q| {
            let poly = &scene.polygons[q];
            let pts: Vec<&penumbra::kernel::Point3<Q>> = scene.polygon_points(q).collect();
            (vec3::dot(&poly.normal, x) - poly.offset.clone()).is_zero()
                && penumbra::kernel::point_in_polygon_3d(x, &pts, &poly.normal)
                    != penumbra::kernel::Containment::Outside
        })
        .collect();
    let in_holding_plane = |p: &[Q; 3], r: &[Q; 3]| {
        holding.iter().any(|&q| {
            let poly = &scene.polygons[q];
            let h = |v: &[Q; 3]| vec3::dot(&poly.normal, v) - poly.offset.clone();
            h(p).is_zero() && h(r).is_zero()
        })
    };
    for (q, poly) in scene.polygons.iter().enumerate() {
        let on_plane = (vec3::dot(&poly.normal, x) - poly.offset.clone()).is_zero();
        if on_plane && !holding.contains(&q) {
            continue; // x on the plane, not on q: q plays no part
        }
        let va = vec3::dot(&poly.normal, a) - poly.offset.clone();
        let vb = vec3::dot(&poly.normal, b) - poly.offset.clone();
        if va != vb {
            let t = va.clone() / (va - vb);
            if within(&t) {
                cand.push((t, Delim::Plane(q)));
            }
        }
        if on_plane {
            continue; // x on q: q never hides the light from it
        }
        for &e in &poly.edges {
            let ed = &scene.edges[e];
            let (p, r) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
            if in_holding_plane(p, r) {
                continue;
            }
            if let Some(t) = plane_meets_light(x, p, r, a, b) {
                if within(&t) {
                    cand.push((t, Delim::Edges(vec![e])));
                }
            }
        }
    }
    cand.sort();
    // merge equal parameters: their delimiters together
    let mut ts: Vec<(Q, Vec<Delim>)> = Vec::new();
    for (t, d) in cand {
        match ts.last_mut() {
            Some((u, ds)) if *u == t => ds.push(d),
            _ => ts.push((t, vec![d])),
        }
    }
    let two = Q::from_i64_exact(2);
    let visible: Vec<bool> = ts
        .windows(2)
        .map(|w| {
            let m = (w[0].0.clone() + w[1].0.clone()) / two.clone();
            let l = lerp(a, b, &m);
            !super::raycast::blocked(scene, x, &l)
        })
        .collect();
    // the delimiter at a boundary: the edges (and planes, ends) there, edges merged
    let delim = |ds: &[Delim]| -> Delim {
        if let Some(Delim::End(k)) = ds.iter().find(|d| matches!(d, Delim::End(_))) {
            return Delim::End(*k);
        }
        let mut es: Vec<usize> = ds
            .iter()
            .flat_map(|d| match d {
                Delim::Edges(v) => v.clone(),
                _ => vec![],
            })
            .collect();
        es.sort_unstable();
        es.dedup();
        if es.is_empty() {
            ds[0].clone()
        } else {
            Delim::Edges(es)
        }
    };
    let mut out = Vec::new();
    let mut i = 0;
    while i < visible.len() {
        if !visible[i] {
            i += 1;
            continue;
        }
        let start = i;
        while i < visible.len() && visible[i] {
            i += 1;
        }
        out.push((
            (ts[start].0.clone(), delim(&ts[start].1)),
            (ts[i].0.clone(), delim(&ts[i].1)),
        ));
    }
    out
}

/// Whether some scene edge lies in the plane through `x` and the light: the one place where
/// this oracle (closed occluders: a line of sight grazing an edge is blocked) and
/// `shadow::visible_parts` (open occluders) part, `x` being on a planar critical surface.
pub fn grazes(scene: &Scene, x: &[Q; 3], a: &[Q; 3], b: &[Q; 3]) -> bool {
    use penumbra::kernel::vec3;
    let n = vec3::cross(&vec3::sub(a, x), &vec3::sub(b, x));
    scene.edges.iter().any(|e| {
        let on = |v: usize| vec3::dot(&n, &vec3::sub(scene.vertices[v].coords(), x)).is_zero();
        on(e.a) && on(e.b)
    })
}

/// Whether the visible parts `big` contain the visible parts `small`.
pub fn covers(big: &[(Q, Q)], small: &[(Q, Q)]) -> bool {
    small
        .iter()
        .all(|(p, q)| big.iter().any(|(u, v)| u <= p && q <= v))
}

/// The parameter intervals `parts` cut to the light points strictly in front of receiver `r`
/// (`n · L(t) > offset`): this oracle is the visibility of a point, which knows no sides, while
/// a receiver receives nothing from behind its own plane.
pub fn in_front_of(
    scene: &Scene,
    r: usize,
    a: &[Q; 3],
    b: &[Q; 3],
    parts: &[(Q, Q)],
) -> Vec<(Q, Q)> {
    let p = &scene.polygons[r];
    let (ha, hb) = (
        vec3::dot(&p.normal, a) - p.offset.clone(),
        vec3::dot(&p.normal, b) - p.offset.clone(),
    );
    let (zero, one) = (Q::from_i64_exact(0), Q::from_i64_exact(1));
    let pos = |h: &Q| *h > zero;
    let (lo, hi) = match (pos(&ha), pos(&hb)) {
        (true, true) => (zero, one),
        (false, false) => return Vec::new(),
        _ => {
            let t = ha.clone() / (ha.clone() - hb.clone());
            if pos(&ha) {
                (zero, t)
            } else {
                (t, one)
            }
        }
    };
    parts
        .iter()
        .filter_map(|(u, v)| {
            let (u, v) = (u.clone().max(lo.clone()), v.clone().min(hi.clone()));
            (u < v).then_some((u, v))
        })
        .collect()
}

/// Whether receiver points just beside contact edge `c` at parameter `mu` along its scene
/// edge, `1/1000` (in the largest coordinate) away on its two sides, see different parts of
/// the light ([`backprojection`]); the check of the contact edges' fuzz target and tests;
/// `None` when one of them is not inside the receiver (an edge along its boundary).
pub fn contact_separates_at(
    scene: &penumbra::scene::Scene,
    c: &penumbra::shadow::ContactEdge,
    mu: &Q,
) -> Option<bool> {
    use penumbra::kernel::{point_in_polygon_3d, Containment, Point3};
    use penumbra::scene::Light;
    let Light::Linear([la, lb]) = &scene.lights[c.light] else {
        panic!("a contact edge of a linear light")
    };
    let ed = &scene.edges[c.edge];
    let (o, e) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
    let d = vec3::sub(e, o);
    let x: [Q; 3] = std::array::from_fn(|k| o[k].clone() + mu.clone() * d[k].clone());
    let poly = &scene.polygons[c.receiver];
    let w = vec3::cross(&poly.normal, &d);
    let m = w
        .iter()
        .map(RationalBackend::abs)
        .fold(Q::from_i64_exact(0), |acc, c| if c > acc { c } else { acc });
    let delta = Q::from_ratio(1, 1000) / m;
    let side = |sg: i64| -> [Q; 3] {
        let f = delta.clone() * Q::from_i64_exact(sg);
        std::array::from_fn(|k| x[k].clone() + f.clone() * w[k].clone())
    };
    let (x1, x2) = (side(1), side(-1));
    let pts: Vec<&Point3<Q>> = scene.polygon_points(c.receiver).collect();
    let inside = |x: &[Q; 3]| point_in_polygon_3d(x, &pts, &poly.normal) == Containment::Inside;
    if !inside(&x1) || !inside(&x2) {
        return None;
    }
    let (a, b) = (la.coords(), lb.coords());
    Some(backprojection(scene, &x1, a, b) != backprojection(scene, &x2, a, b))
}
