//! What a viewer at a point can possibly see: the front-facing polygons, their edges, and
//! exact depths along rays.

use crate::kernel::box_tree::{enclosing_box, Box3};
use crate::kernel::{point_in_polygon_3d, vec3, Containment};
use crate::num::filter::{arithmetic, record, record_unchecked, Arithmetic, Pred};
use crate::num::{ExactRing, Interval, RationalBackend, Ring, Sign, Q};
use crate::scene::{EdgeId, PolygonId, Scene, VertexId};
use std::collections::HashMap;

/// The polygons and edges a viewer at `eye` may see.
///
/// A polygon whose plane contains the eye (the eye at one of its vertices, on one of its
/// edges, in its plane) projects to a curve of directions and covers nothing. A back-facing
/// polygon is hidden behind its own solid (or, for a lamina, behind its twin face) — except
/// when the eye lies on the boundary of a closed solid: the directions into that solid's
/// interior then meet its back-facing polygons first, and those polygons block what lies
/// behind them. So the candidates are the front-facing polygons and the back-facing polygons
/// of closed solids the eye touches; only their edges enter the map (an edge through the eye
/// belongs only to polygons whose plane contains the eye).
#[derive(Debug)]
pub struct View<'s> {
    /// The scene.
    pub scene: &'s Scene,
    /// The viewpoint.
    pub eye: [Q; 3],
    /// The candidate polygons, sorted: front-facing ones (the eye strictly on their outer
    /// side) and back-facing ones of closed solids whose boundary holds the eye.
    pub front: Vec<PolygonId>,
    /// The back-facing candidates, sorted (usually none).
    pub back: Vec<PolygonId>,
    /// Edges of candidate polygons, sorted.
    pub edges: Vec<EdgeId>,
    /// For each such edge, its candidate polygons (one or two), sorted.
    pub edge_front: HashMap<EdgeId, Vec<PolygonId>>,
    /// `offset − n·eye` per candidate polygon (negative for front-facing ones).
    depth_num: crate::hash::FxHashMap<PolygonId, Q>,
    /// Per polygon id, for candidates: enclosures of the normal, of `depth_num` and of the
    /// polygon's box (the filters of [`View::nearest`] and [`View::may_hit`]).
    depth_iv: Vec<Option<([Interval; 3], Interval, Box3)>>,
    /// The eye's enclosure.
    eye_iv: [Interval; 3],
}

impl<'s> View<'s> {
    /// The view from `eye`.
    pub fn new(scene: &'s Scene, eye: &[Q; 3]) -> View<'s> {
        let mut front = Vec::new();
        let mut back = Vec::new();
        let mut depth_num = crate::hash::FxHashMap::default();
        let eye_iv = eye.each_ref().map(Interval::enclosing);
        let exact_num = |p: usize| {
            let poly = &scene.polygons[p];
            poly.offset.clone() - vec3::dot(&poly.normal, eye)
        };
        // which side of each polygon's plane the eye is on: `offset − n·eye`, its sign proven
        // in intervals when they can (counted as `facing`), else exact; the exact value is
        // formed only for the polygons that need it (candidates, and undecided signs)
        let normal_iv: Vec<[Interval; 3]> = scene
            .polygons
            .iter()
            .map(|poly| poly.normal.each_ref().map(Interval::enclosing))
            .collect();
        let mut nums: Vec<Option<Q>> = vec![None; scene.polygons.len()];
        let signs: Vec<Sign> = scene
            .polygons
            .iter()
            .enumerate()
            .map(|(p, poly)| {
                if arithmetic() == Arithmetic::Filtered {
                    let iv = Interval::enclosing(&poly.offset) - vec3::dot(&normal_iv[p], &eye_iv);
                    let proven = iv.is_finite().then(|| iv.sign()).flatten();
                    record(Pred::Facing, proven.is_some());
                    if let Some(sg) = proven {
                        return sg;
                    }
                } else {
                    record(Pred::Facing, false);
                }
                let num = exact_num(p);
                let sg = num.exact_sign();
                nums[p] = Some(num);
                sg
            })
            .collect();
        let eye_pt = crate::kernel::Point3::new(eye.clone());
        let touched: Vec<bool> = scene
            .solids
            .iter()
            .map(|s| {
                s.kind.is_closed_volume()
                    && s.polygons.clone().any(|p| {
                        signs[p] == Sign::Zero && {
                            let pts: Vec<_> = scene.polygon_points(p).collect();
                            point_in_polygon_3d(eye_pt.coords(), &pts, &scene.polygons[p].normal)
                                != Containment::Outside
                        }
                    })
            })
            .collect();
        for (p, poly) in scene.polygons.iter().enumerate() {
            match signs[p] {
                Sign::Negative => front.push(p),
                Sign::Positive if touched[poly.solid] => back.push(p),
                _ => continue,
            }
            let num = nums[p].take().unwrap_or_else(|| exact_num(p));
            depth_num.insert(p, num);
        }
        let mut depth_iv = vec![None; scene.polygons.len()];
        for (&p, num) in &depth_num {
            let corners: Vec<[Interval; 3]> =
                scene.polygon_points(p).map(|v| v.enclose()).collect();
            depth_iv[p] = Some((
                normal_iv[p],
                Interval::enclosing(num),
                enclosing_box(&corners),
            ));
        }
        let mut front_and_back = front.clone();
        front_and_back.extend(back.iter().copied());
        front_and_back.sort_unstable();
        let front = front_and_back;
        let mut edge_front: HashMap<EdgeId, Vec<PolygonId>> = HashMap::new();
        for &p in &front {
            for &e in &scene.polygons[p].edges {
                edge_front.entry(e).or_default().push(p);
            }
        }
        let mut edges: Vec<EdgeId> = edge_front.keys().copied().collect();
        edges.sort_unstable();
        for v in edge_front.values_mut() {
            v.sort_unstable();
        }
        View {
            scene,
            eye: eye.clone(),
            front,
            back,
            edges,
            edge_front,
            depth_num,
            depth_iv,
            eye_iv,
        }
    }
    /// The direction from the eye to scene vertex `v`.
    pub fn rel(&self, v: VertexId) -> [Q; 3] {
        vec3::sub(self.scene.vertices[v].coords(), &self.eye)
    }
    /// The ray parameter `t` at which `eye + t d` meets the plane of front-facing polygon `p`,
    /// or `None` when the ray does not meet it ahead (`t <= 0` or parallel).
    pub fn depth(&self, p: PolygonId, d: &[Q; 3]) -> Option<Q> {
        depth_along(&self.depth_num[&p], &self.scene.polygons[p].normal, d)
    }
    /// The point where the ray `eye + t d` meets the plane of `p` ahead, if it does.
    pub fn hit(&self, p: PolygonId, d: &[Q; 3]) -> Option<[Q; 3]> {
        let t = self.depth(p, d)?;
        Some([0, 1, 2].map(|k| self.eye[k].clone() + t.clone() * d[k].clone()))
    }
    /// The polygons of `cover` at least depth along `d` (ties kept, sorted). A back-facing
    /// polygon among them means the ray travelled through a solid's interior: then only the
    /// back-facing ones are kept (whatever touches them there is not reached).
    ///
    /// Decided on the depths' enclosures when one polygon's is strictly below all others
    /// (counted as [`Pred::Depth`]); in exact rationals otherwise, among the polygons whose
    /// enclosures may hold the least depth.
    pub fn nearest(&self, cover: &[PolygonId], d: &[Q; 3]) -> Vec<PolygonId> {
        self.nearest_enclosed(cover, &d.each_ref().map(Interval::enclosing), || d.clone())
    }

    /// [`View::nearest`] along the direction `exact()`, enclosed in `di`: the exact direction
    /// is formed only when the enclosures cannot decide.
    pub(crate) fn nearest_enclosed(
        &self,
        cover: &[PolygonId],
        di: &[Interval; 3],
        exact: impl FnOnce() -> [Q; 3],
    ) -> Vec<PolygonId> {
        let mut out = match arithmetic() {
            Arithmetic::Filtered => match self.nearest_filtered(cover, di) {
                Ok(first) => {
                    record(Pred::Depth, true);
                    first
                }
                Err(maybe) => {
                    record(Pred::Depth, false);
                    self.nearest_exact(&maybe, &exact())
                }
            },
            Arithmetic::F64 => {
                record_unchecked(Pred::Depth);
                self.nearest_f64(cover, &exact())
            }
            Arithmetic::Exact => {
                record(Pred::Depth, false);
                self.nearest_exact(cover, &exact())
            }
        };
        if !self.back.is_empty() && out.iter().any(|p| self.back.binary_search(p).is_ok()) {
            out.retain(|p| self.back.binary_search(p).is_ok());
        }
        out
    }

    /// Whether the ray `eye + t d` (`d` enclosed in `di`) may meet candidate polygon `p`
    /// ahead: `false` when intervals prove it meets `p`'s plane behind the eye or not at all,
    /// or outside `p`'s box (counted as [`Pred::Depth`]); `true` when it may (the caller
    /// decides exactly). Always `true` outside [`Arithmetic::Filtered`].
    pub fn may_hit(&self, p: PolygonId, di: &[Interval; 3]) -> bool {
        if arithmetic() != Arithmetic::Filtered {
            return true;
        }
        let missed = match self.depth_enclosure(p, di) {
            Ok(None) => true,
            Ok(Some(t)) => {
                let b = &self.depth_iv[p].as_ref().expect("a candidate polygon").2;
                (0..3).any(|k| {
                    let x = self.eye_iv[k] + t * di[k];
                    x.hi() < b[k].lo() || x.lo() > b[k].hi()
                })
            }
            Err(()) => false,
        };
        record(Pred::Depth, missed);
        !missed
    }

    /// The enclosure of the depth of `p` along `d` (enclosed in `di`), `Ok(None)` when the ray
    /// proves not to meet its plane ahead, `Err(())` when the enclosure cannot tell.
    fn depth_enclosure(&self, p: PolygonId, di: &[Interval; 3]) -> Result<Option<Interval>, ()> {
        let (n, num, _) = self.depth_iv[p].as_ref().expect("a candidate polygon");
        let den = vec3::dot(n, di);
        let (Some(sd), Some(sn)) = (den.sign(), num.sign()) else {
            return Err(());
        };
        if sd == Sign::Zero || sn == Sign::Zero {
            return Err(());
        }
        if sd != sn {
            return Ok(None);
        }
        let t = *num * den.inv().ok_or(())?;
        if t.is_finite() {
            Ok(Some(t))
        } else {
            Err(())
        }
    }

    /// The one polygon of `cover` met first along `d` (or none), when the depths' enclosures
    /// prove it; otherwise the polygons that may be met first (a superset of the exact answer).
    fn nearest_filtered(
        &self,
        cover: &[PolygonId],
        di: &[Interval; 3],
    ) -> Result<Vec<PolygonId>, Vec<PolygonId>> {
        let mut ts: Vec<(PolygonId, Interval)> = Vec::with_capacity(cover.len());
        for &p in cover {
            match self.depth_enclosure(p, di) {
                Ok(Some(t)) => ts.push((p, t)),
                Ok(None) => {}
                Err(()) => return Err(cover.to_vec()),
            }
        }
        let Some(least_hi) = ts.iter().map(|(_, t)| t.hi()).reduce(f64::min) else {
            return Ok(Vec::new());
        };
        let maybe: Vec<PolygonId> = ts
            .iter()
            .filter(|(_, t)| t.lo() <= least_hi)
            .map(|&(p, _)| p)
            .collect();
        if maybe.len() == 1 {
            Ok(maybe)
        } else {
            Err(maybe)
        }
    }

    /// [`View::nearest`] in plain doubles (no guarantee: [`Arithmetic::F64`]).
    fn nearest_f64(&self, cover: &[PolygonId], d: &[Q; 3]) -> Vec<PolygonId> {
        let df = d.each_ref().map(RationalBackend::to_f64);
        least_with_ties(cover.iter().filter_map(|&p| {
            let n = &self.scene.polygons[p].normal;
            let den: f64 = (0..3).map(|k| RationalBackend::to_f64(&n[k]) * df[k]).sum();
            let num = RationalBackend::to_f64(&self.depth_num[&p]);
            (den != 0.0 && (den > 0.0) == (num > 0.0)).then(|| (p, num / den))
        }))
    }

    /// [`View::nearest`] in exact rationals, before the back-facing rule.
    fn nearest_exact(&self, cover: &[PolygonId], d: &[Q; 3]) -> Vec<PolygonId> {
        least_with_ties(cover.iter().filter_map(|&p| Some((p, self.depth(p, d)?))))
    }
    /// Whether `p` is a front-facing candidate.
    pub fn is_front(&self, p: PolygonId) -> bool {
        self.back.binary_search(&p).is_err() && self.depth_num.contains_key(&p)
    }
}

/// The ray parameter `t` where `eye + t d` meets the plane `n · x = offset` ahead, from
/// `num = offset − n·eye`; `None` when `t <= 0` or the ray is parallel.
fn depth_along(num: &Q, n: &[Q; 3], d: &[Q; 3]) -> Option<Q> {
    // n·d, skipping zero terms (axis-parallel polygons have two)
    let mut den = Q::zero();
    for k in 0..3 {
        if !n[k].is_zero() && !d[k].is_zero() {
            let mut t = n[k].clone();
            t *= &d[k];
            den += t;
        }
    }
    if den.exact_sign() != num.exact_sign() {
        return None;
    }
    Some(num.clone() / den)
}

/// The points where rays from one eye meet polygons' planes ([`View::hit`]), each polygon's
/// `offset − n·eye` formed when first asked: for callers that need a few polygons' hits and
/// nothing else of a [`View`] (the shadow edges read off a visibility map).
pub(crate) struct Hits<'s> {
    scene: &'s Scene,
    eye: [Q; 3],
    num: Vec<Option<Q>>,
}

impl<'s> Hits<'s> {
    pub(crate) fn new(scene: &'s Scene, eye: &[Q; 3]) -> Hits<'s> {
        Hits {
            scene,
            eye: eye.clone(),
            num: vec![None; scene.polygons.len()],
        }
    }

    /// [`View::hit`] for polygon `p`.
    pub(crate) fn hit(&mut self, p: PolygonId, d: &[Q; 3]) -> Option<[Q; 3]> {
        let poly = &self.scene.polygons[p];
        let eye = &self.eye;
        let num =
            self.num[p].get_or_insert_with(|| poly.offset.clone() - vec3::dot(&poly.normal, eye));
        let t = depth_along(num, &poly.normal, d)?;
        Some([0, 1, 2].map(|k| self.eye[k].clone() + t.clone() * d[k].clone()))
    }
}

/// The polygons of least depth among `(polygon, depth)` pairs, ties kept, in input order.
fn least_with_ties<T: PartialOrd>(depths: impl Iterator<Item = (PolygonId, T)>) -> Vec<PolygonId> {
    let mut best: Option<T> = None;
    let mut out = Vec::new();
    for (p, t) in depths {
        match &best {
            Some(b) if t > *b => {}
            Some(b) if t == *b => out.push(p),
            _ => {
                best = Some(t);
                out.clear();
                out.push(p);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::Point3;

    /// A polygon's hit computed on demand is the view's, ahead of the eye or not, for rays
    /// through every vertex and away from it, from a generic eye and from one in a face's plane.
    #[test]
    fn hits_on_demand_are_the_views() {
        let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
        let scene = Scene::builder()
            .add_box(p(0, 0, 0), p(2, 1, 1))
            .add_box(p(3, -1, 0), p(4, 2, 3))
            .build()
            .unwrap();
        let third = |v: i64| Q::from_ratio(v, 3);
        for eye in [
            [third(-7), third(5), third(17)],
            [third(9), third(-4), Q::from_i64_exact(1)],
        ] {
            let view = View::new(&scene, &eye);
            let mut hits = Hits::new(&scene, &eye);
            let (mut ahead, mut none) = (0, 0);
            for &f in &view.front {
                let rays = (0..scene.vertices.len()).flat_map(|v| {
                    let d = view.rel(v);
                    [d.clone().map(|c| -c), d]
                });
                for (v, d) in rays.enumerate() {
                    let h = hits.hit(f, &d);
                    assert_eq!(h, view.hit(f, &d), "polygon {f}, ray {v}");
                    if h.is_some() {
                        ahead += 1
                    } else {
                        none += 1
                    }
                }
            }
            assert!(ahead > 10 && none > 10, "{ahead} hits, {none} misses");
        }
    }
}
