//! Shadow edges under a point light, read off the visibility map from the light (paper §2.3).

use super::ShadowError;
use crate::kernel::{point_in_polygon_3d, vec3, Containment, Point3};
use crate::num::{ExactRing, Ring, Sign, Q};
use crate::scene::{EdgeId, PolygonId, Scene, VertexId};
use crate::visibility::{Hits, VertexKind, VisibilityMap};

/// How one end of a shadow edge is delimited (the paper's `getOtherEdge`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Delimiter {
    /// The map vertex's definition: a scene vertex seen from the light, or the crossing of
    /// scene edges seen from the light. Together with the light it is the endpoint's
    /// signature: endpoints with equal signatures coincide.
    pub vertex: VertexKind,
    /// λ: another scene edge whose projection ends or crosses at the map vertex, not a casting
    /// edge (the smallest such id; `None` only if the vertex has no other edge).
    pub lambda: Option<EdgeId>,
}

/// A shadow edge cast by a point light: a segment on the receiver.
#[derive(Clone, Debug)]
pub struct ShadowEdge {
    /// The light (index into the scene's lights).
    pub light: usize,
    /// The polygon the shadow falls on.
    pub receiver: PolygonId,
    /// The nearer polygon whose boundary casts it.
    pub occluder: PolygonId,
    /// The casting scene edges (edges of the occluder whose projection is the map edge; one on
    /// generic input).
    pub casting: Vec<EdgeId>,
    /// The map edge it comes from (index into the light's visibility map).
    pub map_edge: usize,
    /// Exact endpoints on the receiver's plane.
    pub endpoints: [Point3<Q>; 2],
    /// The delimiters at the two endpoints.
    pub delimiters: [Delimiter; 2],
    /// The normal of the plane through the light and the edge, oriented so that a point `x` of
    /// the receiver is on the lit side iff `lit_normal · x > lit_offset` ([`lit_side`]).
    pub lit_normal: [Q; 3],
    /// The plane's offset: `lit_normal · light` for a finite light (the plane holds a light
    /// at infinity's direction).
    pub lit_offset: Q,
}

/// The shadow edges cast by the point light `light` at `eye`, from its visibility map.
pub fn shadow_edges(
    scene: &Scene,
    light: usize,
    eye: &[Q; 3],
    map: &VisibilityMap,
) -> Result<Vec<ShadowEdge>, ShadowError> {
    shadow_edges_of(scene, light, eye, map, Only::all())
}

/// Which shadow edges to cast: those of map edges some of whose scene edges pass `edges`, on
/// receivers that pass `on`.
pub(super) struct Only<E, P> {
    pub(super) edges: E,
    pub(super) on: P,
}

impl Only<fn(EdgeId) -> bool, fn(PolygonId) -> bool> {
    /// Every shadow edge.
    pub(super) fn all() -> Self {
        Only {
            edges: |_| true,
            on: |_| true,
        }
    }
}

/// [`shadow_edges`], of the edges `only` keeps.
pub(super) fn shadow_edges_of(
    scene: &Scene,
    light: usize,
    eye: &[Q; 3],
    map: &VisibilityMap,
    only: Only<impl Fn(EdgeId) -> bool, impl Fn(PolygonId) -> bool>,
) -> Result<Vec<ShadowEdge>, ShadowError> {
    let Only { edges: keep, on } = only;
    // the receivers' hits only: the map knows the front-facing polygons
    let mut hits = Hits::new(scene, eye);
    let mut out = Vec::new();
    for (mi, me) in map.edges.iter().enumerate() {
        if !me.curves.iter().any(|&e| keep(e)) {
            continue;
        }
        for near_is_left in [true, false] {
            let (near, far) = if near_is_left {
                (&me.left, &me.right)
            } else {
                (&me.right, &me.left)
            };
            for &r in far
                .iter()
                .filter(|r| on(**r) && !near.contains(r) && map.is_front(**r))
            {
                let owns = |c: PolygonId| {
                    me.curves
                        .iter()
                        .filter(|&&e| scene.edges[e].polygons.contains(&c))
                        .copied()
                        .collect::<Vec<EdgeId>>()
                };
                // The receiver must continue across the edge: the ray through the edge's inner
                // direction meets it strictly inside. `r` is seen on the far side, so its
                // projection covers the far face and the inner direction is in its closure;
                // `map.inner(mi)` is interior to an arrangement edge, which no other projected edge
                // crosses, so it is on the projection of `r`'s boundary iff an edge of `r`
                // runs along the map edge — and every such edge is among `me.curves` (they
                // keep the edges of the polygons seen on either side). Debug builds check this
                // against the exact ray–polygon test.
                let continues = owns(r).is_empty();
                debug_assert_eq!(
                    continues,
                    hits.hit(r, &map.inner(mi)).is_some_and(|x| {
                        let pts: Vec<_> = scene.polygon_points(r).collect();
                        point_in_polygon_3d(&x, &pts, &scene.polygons[r].normal)
                            == Containment::Inside
                    }),
                    "map edge {mi}, receiver {r}"
                );
                if !continues {
                    continue;
                }
                let Some((occluder, casting)) = near
                    .iter()
                    .map(|&c| (c, owns(c)))
                    .find(|(_, v)| !v.is_empty())
                else {
                    return Err(ShadowError::Inconsistent(format!(
                        "map edge {mi}: no nearer polygon owns the edge"
                    )));
                };
                let mut endpoints = Vec::with_capacity(2);
                let mut delimiters = Vec::with_capacity(2);
                for &v in &me.ends {
                    let mv = &map.vertices[v];
                    let p = hits.hit(r, map.direction(v)).ok_or_else(|| {
                        ShadowError::Inconsistent(format!("map vertex {v} misses receiver {r}"))
                    })?;
                    endpoints.push(Point3::new(p));
                    let mut others: Vec<EdgeId> = mv
                        .edges
                        .iter()
                        .flat_map(|&e| map.edges[e].curves.iter().copied())
                        .filter(|e| !casting.contains(e))
                        .collect();
                    if let VertexKind::Apparent(es) = &mv.kind {
                        others.extend(es.iter().copied().filter(|e| !casting.contains(e)));
                    }
                    others.sort_unstable();
                    delimiters.push(Delimiter {
                        vertex: mv.kind.clone(),
                        lambda: others.first().copied(),
                    });
                }
                let d0 = map.direction(me.ends[0]);
                let d1 = map.direction(me.ends[1]);
                let n = vec3::cross(d0, d1);
                // `left` is the positive side of d0 × d1; the lit side is the far side.
                let lit_normal = if near_is_left { n.map(|c| -c) } else { n };
                let [e0, e1]: [Point3<Q>; 2] = endpoints.try_into().expect("two ends");
                let [l0, l1]: [Delimiter; 2] = delimiters.try_into().expect("two ends");
                out.push(ShadowEdge {
                    light,
                    receiver: r,
                    occluder,
                    casting,
                    map_edge: mi,
                    endpoints: [e0, e1],
                    delimiters: [l0, l1],
                    lit_offset: vec3::dot(&lit_normal, eye),
                    lit_normal,
                });
            }
        }
    }
    Ok(out)
}

impl ShadowEdge {
    /// Whether it is a contact edge: a casting edge lies on the receiver's plane (the foot of
    /// a solid standing on the receiver, the side of a polygon lying on it), so that the shadow
    /// edge is part of that scene edge.
    ///
    /// ```
    /// use penumbra::kernel::Point3;
    /// use penumbra::num::{Ring, Q};
    /// use penumbra::scene::{Light, Scene};
    /// use penumbra::shadow::{point_light_shadows, Options};
    /// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    /// let scene = Scene::builder()
    ///     .add_lamina(vec![p(-9, -9, 0), p(9, -9, 0), p(9, 9, 0), p(-9, 9, 0)])
    ///     .add_box(p(0, 0, 0), p(1, 1, 1))
    ///     .add_light(Light::Point(p(3, 2, 5)))
    ///     .build()
    ///     .unwrap();
    /// let s = point_light_shadows(&scene, &Options::default()).unwrap();
    /// // the feet x = 1 and y = 1 face the light; the box's shadow ends at the feet
    /// assert_eq!(s.edges.iter().filter(|e| e.lies_on_receiver(&scene)).count(), 2);
    /// ```
    pub fn lies_on_receiver(&self, scene: &Scene) -> bool {
        self.contact_edge(scene).is_some()
    }

    /// It cut to the parameters between `u0` and `u1` (either order) along
    /// `endpoints[0] → endpoints[1]`, within its extent, when that part has positive length;
    /// its other fields (delimiters included) unchanged.
    pub(super) fn cut(&self, u0: Q, u1: Q) -> Option<ShadowEdge> {
        let (lo, hi) = if u0 <= u1 { (u0, u1) } else { (u1, u0) };
        let lo = if lo > Q::zero() { lo } else { Q::zero() };
        let hi = if hi < Q::one() { hi } else { Q::one() };
        if lo >= hi {
            return None;
        }
        let (x0, x1) = (self.endpoints[0].coords(), self.endpoints[1].coords());
        let at = |u: &Q| {
            Point3::new(
                [0, 1, 2].map(|k| x0[k].clone() + u.clone() * (x1[k].clone() - x0[k].clone())),
            )
        };
        let mut edge = self.clone();
        edge.endpoints = [at(&lo), at(&hi)];
        Some(edge)
    }

    /// The first casting edge lying on the receiver's plane, if it is a contact edge
    /// ([`ShadowEdge::lies_on_receiver`]).
    pub fn contact_edge(&self, scene: &Scene) -> Option<EdgeId> {
        self.casting
            .iter()
            .copied()
            .find(|&e| scene.edge_in_plane(e, self.receiver))
    }
}

/// Whether the point `x` (on the receiver of `e`) lies strictly on the lit side of `e`'s plane
/// through the light (`Positive`), on it, or on the shadowed side.
pub fn lit_side(e: &ShadowEdge, x: &[Q; 3]) -> Sign {
    (vec3::dot(&e.lit_normal, x) - e.lit_offset.clone()).exact_sign()
}

/// Which side of `e`'s segment is lit, in its receiver's chart: the sign, on the receiver, of
/// `e`'s plane through the light ([`lit_side`]) at the points to the left of the segment
/// directed from `e.endpoints[0]` to `e.endpoints[1]` (`Positive`: lit). The chart drops axis
/// `k` of the receiver's plane, of normal `normal` (`normal[k] ≠ 0`), keeping `(x_i, x_j)` with
/// `i = k + 1`, `j = k + 2` mod 3. `Zero` when the plane holds the receiver (or the endpoints
/// coincide in the chart).
pub fn lit_left(e: &ShadowEdge, normal: &[Q; 3], k: usize) -> Sign {
    let [a, b] = &e.endpoints;
    lit_left_in(&e.lit_normal, normal, k, a, b)
}

/// [`lit_left`] for the plane of normal `lit_normal` holding the points `from` and `to` of the
/// receiver.
///
/// The plane's function `f` vanishes on the segment, so at `from + (−d_1, d_0)` (`d = to −
/// from` in the chart) it is its gradient along the receiver applied to `(−d_1, d_0)`:
/// `(d_0 A − d_1 B) / n_k` with `A = L_j n_k − L_k n_j`, `B = L_i n_k − L_k n_i` (`L` =
/// `lit_normal`, `n` = `normal`). Decided in outward-rounded intervals when their enclosure
/// excludes zero, else exactly (counted as
/// [`Pred::LitSide`](crate::num::filter::Pred::LitSide)).
///
/// ```
/// use penumbra::kernel::Point3;
/// use penumbra::num::{Q, RationalBackend, Sign};
/// use penumbra::shadow::lit_left_in;
/// let q = |v| Q::from_i64_exact(v);
/// // receiver z = 0 (chart (x, y)); shadow plane x = 1, lit where x > 1
/// let (l, n) = ([q(1), q(0), q(0)], [q(0), q(0), q(1)]);
/// let (lo, hi) = (Point3::from_i64(1, 0, 0), Point3::from_i64(1, 5, 0));
/// // going up (+y), the left is −x: shadowed; going down, lit
/// assert_eq!(lit_left_in(&l, &n, 2, &lo, &hi), Sign::Negative);
/// assert_eq!(lit_left_in(&l, &n, 2, &hi, &lo), Sign::Positive);
/// ```
pub fn lit_left_in(
    lit_normal: &[Q; 3],
    normal: &[Q; 3],
    k: usize,
    from: &Point3<Q>,
    to: &Point3<Q>,
) -> Sign {
    use crate::num::filter::{arithmetic, record, record_unchecked, Arithmetic, Pred};
    use crate::num::{Interval, RationalBackend};
    let f64s = |v: &[Q; 3]| v.each_ref().map(RationalBackend::to_f64);
    match arithmetic() {
        Arithmetic::Filtered => {
            let iv = |v: &[Q; 3]| v.each_ref().map(Interval::enclosing);
            let (l, n) = (iv(lit_normal), iv(normal));
            let (v, nk) = lit_left_value(&l, &n, &from.enclose(), &to.enclose(), k);
            if let (true, Some(s), Some(t)) = (v.is_finite(), v.sign(), nk.sign()) {
                record(Pred::LitSide, true);
                return s.times(t);
            }
        }
        Arithmetic::Exact => {}
        Arithmetic::F64 => {
            record_unchecked(Pred::LitSide);
            let (l, n) = (f64s(lit_normal), f64s(normal));
            let (f, t) = (f64s(from.coords()), f64s(to.coords()));
            let (v, nk) = lit_left_value(&l, &n, &f, &t, k);
            let sign = |x: f64| x.sign().unwrap_or(Sign::Zero);
            return sign(v).times(sign(nk));
        }
    }
    record(Pred::LitSide, false);
    let (v, nk) = lit_left_value(lit_normal, normal, from.coords(), to.coords(), k);
    v.exact_sign().times(nk.exact_sign())
}

/// `(d_0 A − d_1 B, n_k)` of [`lit_left_in`], in any ring.
fn lit_left_value<T: Ring>(l: &[T; 3], n: &[T; 3], from: &[T; 3], to: &[T; 3], k: usize) -> (T, T) {
    let (i, j) = ((k + 1) % 3, (k + 2) % 3);
    let d0 = to[i].clone() - from[i].clone();
    let d1 = to[j].clone() - from[j].clone();
    let a = l[j].clone() * n[k].clone() - l[k].clone() * n[j].clone();
    let b = l[i].clone() * n[k].clone() - l[k].clone() * n[i].clone();
    (d0 * a - d1 * b, n[k].clone())
}

/// The scene vertex a delimiter names, if it is a real vertex.
pub fn real_vertex(d: &Delimiter) -> Option<VertexId> {
    match d.vertex {
        VertexKind::Real(v) => Some(v),
        VertexKind::Apparent(_) => None,
    }
}
