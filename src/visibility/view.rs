//! What a viewer at a point can possibly see: the front-facing polygons, their edges, and
//! exact depths along rays.

use crate::kernel::{point_in_polygon_3d, vec3, Containment};
use crate::num::{ExactRing, Ring, Sign, Q};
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
    depth_num: HashMap<PolygonId, Q>,
}

impl<'s> View<'s> {
    /// The view from `eye`.
    pub fn new(scene: &'s Scene, eye: &[Q; 3]) -> View<'s> {
        let mut front = Vec::new();
        let mut back = Vec::new();
        let mut depth_num = HashMap::new();
        let nums: Vec<Q> = scene
            .polygons
            .iter()
            .map(|poly| poly.offset.clone() - vec3::dot(&poly.normal, eye))
            .collect();
        let eye_pt = crate::kernel::Point3::new(eye.clone());
        let touched: Vec<bool> = scene
            .solids
            .iter()
            .map(|s| {
                s.kind.is_closed_volume()
                    && s.polygons.clone().any(|p| {
                        nums[p].is_zero() && {
                            let pts: Vec<_> = scene.polygon_points(p).collect();
                            point_in_polygon_3d(eye_pt.coords(), &pts, &scene.polygons[p].normal)
                                != Containment::Outside
                        }
                    })
            })
            .collect();
        for (p, poly) in scene.polygons.iter().enumerate() {
            match nums[p].exact_sign() {
                Sign::Negative => front.push(p),
                Sign::Positive if touched[poly.solid] => back.push(p),
                _ => continue,
            }
            depth_num.insert(p, nums[p].clone());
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
        }
    }
    /// The direction from the eye to scene vertex `v`.
    pub fn rel(&self, v: VertexId) -> [Q; 3] {
        vec3::sub(self.scene.vertices[v].coords(), &self.eye)
    }
    /// The ray parameter `t` at which `eye + t d` meets the plane of front-facing polygon `p`,
    /// or `None` when the ray does not meet it ahead (`t <= 0` or parallel).
    pub fn depth(&self, p: PolygonId, d: &[Q; 3]) -> Option<Q> {
        let num = &self.depth_num[&p];
        // n·d, skipping zero terms (axis-parallel polygons have two)
        let n = &self.scene.polygons[p].normal;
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
    /// The point where the ray `eye + t d` meets the plane of `p` ahead, if it does.
    pub fn hit(&self, p: PolygonId, d: &[Q; 3]) -> Option<[Q; 3]> {
        let t = self.depth(p, d)?;
        Some([0, 1, 2].map(|k| self.eye[k].clone() + t.clone() * d[k].clone()))
    }
    /// The polygons of `cover` at least depth along `d` (ties kept, sorted). A back-facing
    /// polygon among them means the ray travelled through a solid's interior: then only the
    /// back-facing ones are kept (whatever touches them there is not reached).
    pub fn nearest(&self, cover: &[PolygonId], d: &[Q; 3]) -> Vec<PolygonId> {
        let mut best: Option<Q> = None;
        let mut out = Vec::new();
        for &p in cover {
            let Some(t) = self.depth(p, d) else { continue };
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
        if !self.back.is_empty() && out.iter().any(|p| self.back.binary_search(p).is_ok()) {
            out.retain(|p| self.back.binary_search(p).is_ok());
        }
        out
    }
    /// Whether `p` is a front-facing candidate.
    pub fn is_front(&self, p: PolygonId) -> bool {
        self.back.binary_search(&p).is_err() && self.depth_num.contains_key(&p)
    }
}
