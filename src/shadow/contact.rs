//! Contact shadow edges of a linear light: scene edges lying on a receiver — the feet of
//! solids standing on the floor, the sides of a lamina lying on it — seen from some part of
//! the light.
//!
//! Under a point light such an edge is a shadow edge where the light sees it: the receiver
//! beside it is lit, the receiver under the solid is not. Under a linear light the receiver
//! beside it sees a part of the light wherever *some* light point sees the edge, so the shadow
//! edge is the union over the light of the parts each light point sees. The endpoints' edges
//! hold only the parts seen from the ends; a foot hidden from both ends but seen from the middle
//! of the light is the rest (found by the lattice property test: boxes side by side, the light
//! along their face planes or ending in them, boxes in contact).
//!
//! Within an interval between consecutive critical points the visibility map's combinatorics
//! is constant, and a contact edge's visible piece `[μ0(t), μ1(t)]` along the edge has ends
//! traced by two map vertices: a scene vertex seen from `L(t)` (a real vertex; fixed when it
//! lies on the receiver) or the apparent crossing of the edge with another edge (moving along
//! the edge). Each end's parameter is a Möbius function of `t` — monotone on the interval — and
//! the pieces vary continuously, so their union over the interval is the segment between the
//! least and the greatest of the ends' limits at the interval's bounds: exact, in `Q`, or in
//! `Q(√D)` at an EEE event. The unions of one edge over all intervals are merged where they
//! overlap or touch.

use super::linear::{trace_at, TraceGenerator};
use super::point::{shadow_edges_of, Only};
use super::ShadowError;
use crate::kernel::vec3;
use crate::num::{cmp_surds, ExactRing, Ring, Surd, Q};
use crate::scene::{EdgeId, PolygonId, Scene};
use crate::visibility::{VertexKind, VisibilityMap};
use std::cmp::Ordering;
use std::collections::{BTreeMap, BTreeSet};

/// A contact shadow edge: the part of a scene edge lying on the receiver that some point of
/// the linear light sees, with the receiver beside it on the seen side.
///
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::{Ring, Q};
/// use penumbra::scene::{Light, Scene};
/// use penumbra::shadow::linear_light_shadows;
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// // a unit box on the floor, a light high above it: every foot edge facing the light is seen
/// let scene = Scene::builder()
///     .add_lamina(vec![p(-9, -9, 0), p(9, -9, 0), p(9, 9, 0), p(-9, 9, 0)])
///     .add_box(p(0, 0, 0), p(1, 1, 1))
///     .add_light(Light::Linear([p(3, 2, 5), p(4, 2, 5)]))
///     .build()
///     .unwrap();
/// let s = linear_light_shadows(&scene, 0).unwrap();
/// assert_eq!(s.contact.len(), 2); // the feet x = 1 and y = 1, whole
/// for c in &s.contact {
///     assert_eq!(c.range[0].as_rational(), Some(&Q::zero()));
///     assert_eq!(c.range[1].as_rational(), Some(&Q::one()));
/// }
/// ```
#[derive(Clone, Debug)]
pub struct ContactEdge {
    /// The linear light (index into the scene's lights).
    pub light: usize,
    /// The polygon the edge lies on.
    pub receiver: PolygonId,
    /// The scene edge lying on the receiver (the smallest casting edge of its pieces).
    pub edge: EdgeId,
    /// The polygons whose boundary it is, seen from the light next to the receiver.
    pub occluders: Vec<PolygonId>,
    /// Its extent as parameters `μ` along the edge (`a + μ (b − a)` for the edge's ends `a`,
    /// `b`), `range[0] < range[1]`.
    pub range: [Surd<Q>; 2],
    /// Its endpoints on the receiver, at `range[0]` and `range[1]`.
    pub endpoints: [[Surd<Q>; 3]; 2],
    /// What delimits each end.
    pub ends: [ContactEnd; 2],
}

/// The end of a contact edge: where the map vertex `vertex`'s trace along the edge stops, at
/// the light's parameter `t` (a critical point, or an end of the light).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ContactEnd {
    /// The map vertex delimiting the edge's visible piece: a scene vertex, or the apparent
    /// crossing of the edge with other scene edges.
    pub vertex: VertexKind,
    /// The light's parameter at which that piece reaches this end.
    pub t: Surd<Q>,
}

/// The scene edges lying in the plane of a polygon they do not bound: the only possible
/// casting edges of contact edges (none: no contact machinery runs, effects on demand).
/// `holding[e]`: the polygons whose plane holds edge `e` ([`Scene::planes_holding_edges`]).
pub(super) fn contact_candidates(scene: &Scene, holding: &[Vec<PolygonId>]) -> Vec<bool> {
    scene
        .edges
        .iter()
        .zip(holding)
        .map(|(ed, ps)| ps.iter().any(|p| !ed.polygons.contains(p)))
        .collect()
}

/// One end of a piece: its parameter along the edge and what delimits it.
#[derive(Clone, Debug)]
struct PieceEnd {
    mu: Surd<Q>,
    end: ContactEnd,
}

#[derive(Clone, Debug)]
struct Piece {
    lo: PieceEnd,
    hi: PieceEnd,
    occluders: BTreeSet<PolygonId>,
}

/// The contact edges' pieces of a linear light, gathered interval by interval.
#[derive(Debug)]
pub(super) struct ContactPieces {
    /// Which scene edges may cast contact edges ([`contact_candidates`]).
    candidates: Vec<bool>,
    by_edge: BTreeMap<(PolygonId, EdgeId), Vec<Piece>>,
}

/// The trace generator of a map vertex: the scene vertex, or two of the crossing edges on
/// distinct lines (`None` if there are no two).
fn generator(scene: &Scene, kind: &VertexKind) -> Option<TraceGenerator> {
    match kind {
        VertexKind::Real(v) => Some(TraceGenerator::Vertex(*v)),
        VertexKind::Apparent(es) => {
            let dir = |e: EdgeId| {
                let ed = &scene.edges[e];
                vec3::sub(scene.vertices[ed.b].coords(), scene.vertices[ed.a].coords())
            };
            let first = *es.first()?;
            let p0 = scene.vertices[scene.edges[first].a].coords();
            let other = es.iter().copied().find(|&f| {
                let q = scene.vertices[scene.edges[f].a].coords();
                let parallel = vec3::cross(&dir(first), &dir(f))
                    .iter()
                    .all(|c| c.is_zero());
                let through = vec3::cross(&dir(first), &vec3::sub(q, p0))
                    .iter()
                    .all(|c| c.is_zero());
                !(parallel && through)
            })?;
            Some(TraceGenerator::Edges([first, other]))
        }
    }
}

impl ContactPieces {
    /// Gathers the contact edges of a scene, or `None` when it has no candidate edge.
    pub(super) fn new(scene: &Scene, holding: &[Vec<PolygonId>]) -> Option<ContactPieces> {
        let candidates = contact_candidates(scene, holding);
        candidates.iter().any(|&c| c).then(|| ContactPieces {
            candidates,
            by_edge: BTreeMap::new(),
        })
    }

    /// Adds the contact pieces of the interval `(t0, t1)` of the light `a b`, from its
    /// visibility map `map` at the interior point `eye`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn add_interval(
        &mut self,
        scene: &Scene,
        light: usize,
        (a, b): (&[Q; 3], &[Q; 3]),
        eye: &[Q; 3],
        map: &VisibilityMap,
        [t0, t1]: [&Surd<Q>; 2],
    ) -> Result<(), ShadowError> {
        for se in shadow_edges_of(
            scene,
            light,
            eye,
            map,
            Only {
                edges: |e| self.candidates[e],
                on: |_| true,
            },
        )? {
            let Some(edge) = se.contact_edge(scene) else {
                continue;
            };
            let ed = &scene.edges[edge];
            let (o, d) = (
                scene.vertices[ed.a].coords(),
                vec3::sub(scene.vertices[ed.b].coords(), scene.vertices[ed.a].coords()),
            );
            let dd = vec3::dot(&d, &d);
            let mu = |x: &[Surd<Q>; 3]| {
                (0..3).fold(Surd::rational(Q::zero()), |acc, k| {
                    acc + (x[k].clone() - Surd::rational(o[k].clone()))
                        * Surd::rational(d[k].clone() / dd.clone())
                })
            };
            let mut ends = Vec::with_capacity(4);
            for dl in &se.delimiters {
                let g = generator(scene, &dl.vertex).ok_or_else(|| {
                    ShadowError::Inconsistent(format!(
                        "light {light}: contact edge {edge}: map vertex {:?} traces nothing",
                        dl.vertex
                    ))
                })?;
                for (t, forward) in [(t0, true), (t1, false)] {
                    let x =
                        trace_at(scene, &g, se.receiver, a, b, t, forward).ok_or_else(|| {
                            ShadowError::Inconsistent(format!(
                                "light {light}: contact edge {edge}: the trace of {g:?} misses \
                             polygon {}",
                                se.receiver
                            ))
                        })?;
                    ends.push(PieceEnd {
                        mu: mu(&x),
                        end: ContactEnd {
                            vertex: dl.vertex.clone(),
                            t: t.clone(),
                        },
                    });
                }
            }
            let by = |x: &&PieceEnd, y: &&PieceEnd| cmp_surds(&x.mu, &y.mu);
            let lo = ends.iter().min_by(by).expect("four ends").clone();
            let hi = ends.iter().max_by(by).expect("four ends").clone();
            if cmp_surds(&lo.mu, &hi.mu) != Ordering::Less {
                continue; // a point: the piece has no length over the whole interval
            }
            self.by_edge
                .entry((se.receiver, edge))
                .or_default()
                .push(Piece {
                    lo,
                    hi,
                    occluders: BTreeSet::from([se.occluder]),
                });
        }
        Ok(())
    }

    /// The contact edges: each edge's pieces merged where they overlap or touch, by receiver,
    /// edge and extent.
    pub(super) fn finish(self, scene: &Scene, light: usize) -> Vec<ContactEdge> {
        let mut out = Vec::new();
        for ((receiver, edge), mut pieces) in self.by_edge {
            pieces.sort_by(|x, y| cmp_surds(&x.lo.mu, &y.lo.mu));
            let mut merged: Vec<Piece> = Vec::new();
            for pc in pieces {
                match merged.last_mut() {
                    Some(m) if cmp_surds(&pc.lo.mu, &m.hi.mu) != Ordering::Greater => {
                        if cmp_surds(&pc.hi.mu, &m.hi.mu) == Ordering::Greater {
                            m.hi = pc.hi;
                        }
                        m.occluders.extend(pc.occluders);
                    }
                    _ => merged.push(pc),
                }
            }
            let ed = &scene.edges[edge];
            let (o, w) = (scene.vertices[ed.a].coords(), scene.vertices[ed.b].coords());
            let at = |mu: &Surd<Q>| {
                [0, 1, 2].map(|k| {
                    Surd::rational(o[k].clone())
                        + mu.clone() * Surd::rational(w[k].clone() - o[k].clone())
                })
            };
            for m in merged {
                out.push(ContactEdge {
                    light,
                    receiver,
                    edge,
                    occluders: m.occluders.into_iter().collect(),
                    endpoints: [at(&m.lo.mu), at(&m.hi.mu)],
                    range: [m.lo.mu, m.hi.mu],
                    ends: [m.lo.end, m.hi.end],
                });
            }
        }
        out
    }
}
