//! **Generic rational families**: solids and lights in general position with coordinates of
//! many different denominators, so that critical points of different EEE quadratics lie in
//! different quadratic fields and meet in one computation (skewed sticks, rotated boxes,
//! tetrahedra, nearly parallel slabs), alone or mixed with the lattice (a generic solid resting
//! on a lattice box, a light in a generic solid's face plane). `docs/generators.md` pictures
//! them.

use super::{pt, q, valid, Polyhedron, SceneSpec};
use crate::kernel::Point3;
use crate::num::{ExactRing, RationalBackend, Ring, Q};
use crate::scene::Scene;
use proptest::prelude::*;

/// The denominators of generic coordinates: primes and composites of different sizes, so that
/// two drawn coordinates rarely share one.
const DENOMINATORS: [i64; 8] = [7, 13, 29, 97, 101, 211, 400, 1009];

/// A generic rational `n / d` in `[lo, hi]`, `d` one of 7, 13, 29, 97, 101, 211, 400, 1009.
pub fn generic_coord(lo: i64, hi: i64) -> impl Strategy<Value = Q> {
    prop::sample::select(DENOMINATORS.to_vec())
        .prop_flat_map(move |d| (lo * d..=hi * d).prop_map(move |n| q(n, d)))
}

/// A generic point in the box `[lo, hi]` (per coordinate).
pub fn generic_point(lo: [i64; 3], hi: [i64; 3]) -> impl Strategy<Value = Point3<Q>> {
    (
        generic_coord(lo[0], hi[0]),
        generic_coord(lo[1], hi[1]),
        generic_coord(lo[2], hi[2]),
    )
        .prop_map(|(x, y, z)| Point3::new([x, y, z]))
}

/// The wide floor of the generic families: the square `[-8, 8]²` at `z = 0`.
pub fn wide_floor() -> Vec<Point3<Q>> {
    vec![pt(-8, -8, 0), pt(8, -8, 0), pt(8, 8, 0), pt(-8, 8, 0)]
}

fn add(a: &[Q; 3], b: &[Q; 3]) -> [Q; 3] {
    [0, 1, 2].map(|k| a[k].clone() + b[k].clone())
}

fn det3(u: &[Q; 3], v: &[Q; 3], w: &[Q; 3]) -> Q {
    u[0].clone() * (v[1].clone() * w[2].clone() - v[2].clone() * w[1].clone())
        - u[1].clone() * (v[0].clone() * w[2].clone() - v[2].clone() * w[0].clone())
        + u[2].clone() * (v[0].clone() * w[1].clone() - v[1].clone() * w[0].clone())
}

/// The parallelepiped `o + i·u + j·v + k·w` (`i, j, k` in `{0, 1}`; vertex `i + 2j + 4k`) as a
/// closed polyhedron with its faces counter-clockwise seen from outside; `None` when `u, v, w`
/// are linearly dependent.
///
/// ```
/// use penumbra::generators::parallelepiped;
/// use penumbra::num::{RationalBackend, Q};
/// let z = Q::from_i64_exact(0);
/// let one = Q::from_i64_exact(1);
/// let o = [z.clone(), z.clone(), one.clone()];
/// let e = |k: usize| [0, 1, 2].map(|i| if i == k { one.clone() } else { z.clone() });
/// let (v, f) = parallelepiped(&o, &e(0), &e(1), &e(2)).unwrap();
/// assert_eq!((v.len(), f.len()), (8, 6));
/// assert!(parallelepiped(&o, &e(0), &e(0), &e(2)).is_none());
/// ```
pub fn parallelepiped(o: &[Q; 3], u: &[Q; 3], v: &[Q; 3], w: &[Q; 3]) -> Option<Polyhedron> {
    let det = det3(u, v, w);
    if det.is_zero() {
        return None;
    }
    let zero = [Q::zero(), Q::zero(), Q::zero()];
    let vertices = (0..8)
        .map(|n| {
            let pick = |bit: usize, d: &[Q; 3]| {
                if n & bit != 0 {
                    d.clone()
                } else {
                    zero.clone()
                }
            };
            Point3::new(add(&add(o, &pick(1, u)), &add(&pick(2, v), &pick(4, w))))
        })
        .collect();
    // the unit cube's faces (x = 0, x = 1, y = 0, y = 1, z = 0, z = 1), outward for det > 0
    let mut faces: Vec<Vec<usize>> = vec![
        vec![0, 4, 6, 2],
        vec![1, 3, 7, 5],
        vec![0, 1, 5, 4],
        vec![2, 6, 7, 3],
        vec![0, 2, 3, 1],
        vec![4, 5, 7, 6],
    ];
    if det < Q::zero() {
        faces.iter_mut().for_each(|f| f.reverse());
    }
    Some((vertices, faces))
}

/// The tetrahedron on four points with its faces counter-clockwise seen from outside; `None`
/// when the points are coplanar.
pub fn tetrahedron(p: &[Point3<Q>; 4]) -> Option<Polyhedron> {
    let d = |k: usize| [0, 1, 2].map(|i| p[k].coord(i).clone() - p[0].coord(i).clone());
    let det = det3(&d(1), &d(2), &d(3));
    if det.is_zero() {
        return None;
    }
    let mut faces = vec![vec![0, 2, 1], vec![0, 1, 3], vec![0, 3, 2], vec![1, 2, 3]];
    if det < Q::zero() {
        faces.iter_mut().for_each(|f| f.reverse());
    }
    Some((p.to_vec(), faces))
}

/// The rotation with rational entries of the integer quaternion `(w, x, y, z)` (not all zero):
/// rows of `R / n`, `n = w² + x² + y² + z²`, a rotation about the axis `(x, y, z)` (a
/// Pythagorean angle: its cosine and sine are rational).
pub fn rational_rotation(w: i64, x: i64, y: i64, z: i64) -> [[Q; 3]; 3] {
    let n = (w * w + x * x + y * y + z * z).max(1);
    [
        [
            w * w + x * x - y * y - z * z,
            2 * (x * y - w * z),
            2 * (x * z + w * y),
        ],
        [
            2 * (x * y + w * z),
            w * w - x * x + y * y - z * z,
            2 * (y * z - w * x),
        ],
        [
            2 * (x * z - w * y),
            2 * (y * z + w * x),
            w * w - x * x - y * y + z * z,
        ],
    ]
    .map(|r| r.map(|e| q(e, n)))
}

fn rotate(r: &[[Q; 3]; 3], v: &[Q; 3]) -> [Q; 3] {
    r.clone().map(|row| {
        row[0].clone() * v[0].clone()
            + row[1].clone() * v[1].clone()
            + row[2].clone() * v[2].clone()
    })
}

/// Lights in general position above the generic families: 1–2 point lights (`|x|, |y| <= 3`,
/// `z` in `[8, 11]`), one linear light between two such points (`z` in `[8, 12]`), or both.
pub fn generic_lights() -> impl Strategy<Value = (Vec<Point3<Q>>, Vec<[Point3<Q>; 2]>)> {
    generic_lights_of(0..3)
}

fn generic_lights_of(
    kinds: std::ops::Range<usize>,
) -> impl Strategy<Value = (Vec<Point3<Q>>, Vec<[Point3<Q>; 2]>)> {
    let p = |zlo, zhi| generic_point([-3, -3, zlo], [3, 3, zhi]);
    (
        kinds,
        prop::collection::vec(p(8, 11), 1..=2),
        (p(8, 12), p(8, 12)),
    )
        .prop_map(|(kind, points, (a, b))| match kind {
            0 => (points, Vec::new()),
            1 => (Vec::new(), vec![[a, b]]),
            _ => (points[..1].to_vec(), vec![[a, b]]),
        })
}

/// **Skewed sticks**: the paper's Fig. 15 setting — 2–3 thin sticks (parallelepipeds 3–7
/// units long, rising up to 1/2 along their length, 1/100–1/30 of their length wide and
/// 1/10–1/4 thick) crossing over the wide floor at heights near 1, 3 and 5, under a long
/// generic linear light across them (from `x` in `[-5, -3]` to `x` in `[4, 6]`, at heights 10
/// to 12, as in issue 20's scene), with a generic point light in one draw of two. Seen from a light point the sticks' long
/// edges are pairwise skew: EEE critical points with different discriminants, conic shadow
/// edges.
pub fn skewed_sticks_spec() -> impl Strategy<Value = SceneSpec> {
    let stick = (
        generic_point([-4, -4, 0], [-1, -1, 0]),
        (
            generic_coord(3, 7),
            generic_coord(2, 7),
            generic_coord(0, 1).prop_map(|z| z * q(1, 2)),
        ),
        generic_coord(1, 3).prop_map(|s| s * q(1, 100)),
        generic_coord(1, 2).prop_map(|t| t * q(1, 8)),
        generic_coord(0, 1).prop_map(|j| j * q(1, 4)),
    );
    let light = (
        generic_point([-5, 1, 10], [-3, 4, 12]),
        generic_point([4, -1, 10], [6, 1, 12]),
        prop::option::of(generic_point([-3, -3, 8], [3, 3, 11])),
    );
    (prop::collection::vec(stick, 2..=3), light).prop_map(|(sticks, (a, b, point))| {
        let polyhedra = sticks
            .into_iter()
            .enumerate()
            .filter_map(|(k, (o, (ux, uy, uz), s, t, jitter))| {
                let c = o.coords();
                let base = [
                    c[0].clone(),
                    c[1].clone(),
                    Q::from_i64_exact(1 + 2 * k as i64) + jitter,
                ];
                let v = [-uy.clone() * s.clone(), ux.clone() * s, Q::zero()];
                let u = [ux, uy, uz];
                parallelepiped(&base, &u, &v, &[Q::zero(), Q::zero(), t])
            })
            .collect();
        SceneSpec {
            laminae: vec![wide_floor()],
            polyhedra,
            lights: point.into_iter().collect(),
            linear: vec![[a, b]],
            ..SceneSpec::default()
        }
    })
}

/// [`skewed_sticks_spec`], validated.
pub fn skewed_sticks() -> impl Strategy<Value = Scene> {
    valid(skewed_sticks_spec())
}

/// **Rotated boxes**: 1–3 boxes (half-sides 3/10 to 1) rotated by Pythagorean angles about
/// arbitrary axes (integer quaternions with entries in -3..=3), in cells 4 apart along `x`
/// and floating 1/5 to 1 above the floor, under generic lights: no face, edge or light is
/// axis-parallel, and no two boxes share a plane.
pub fn rotated_boxes_spec() -> impl Strategy<Value = SceneSpec> {
    let rbox = (
        (-3i64..=3, -3i64..=3, -3i64..=3, -3i64..=3),
        (
            generic_coord(3, 10).prop_map(|a| a * q(1, 10)),
            generic_coord(3, 10).prop_map(|b| b * q(1, 10)),
            generic_coord(3, 10).prop_map(|h| h * q(1, 10)),
        ),
        generic_point([0, -2, 1], [1, 2, 5]).prop_map(|p| {
            let c = p.coords();
            [c[0].clone() * q(1, 5), c[1].clone(), c[2].clone() * q(1, 5)]
        }),
    );
    (prop::collection::vec(rbox, 1..=3), generic_lights()).prop_map(|(boxes, (lights, linear))| {
        let polyhedra = boxes
            .into_iter()
            .enumerate()
            .filter_map(|(k, ((w, x, y, z), (a, b, h), jit))| {
                if (w, x, y, z) == (0, 0, 0, 0) {
                    return None;
                }
                let r = rational_rotation(w, x, y, z);
                // the centre: high enough that the rotated box (radius < a + b + h) clears
                // the floor
                let lift = a.clone() + b.clone() + h.clone();
                let centre = [
                    Q::from_i64_exact(4 * k as i64 - 4) + jit[0].clone(),
                    jit[1].clone(),
                    lift + jit[2].clone(),
                ];
                let two = Q::from_i64_exact(2);
                let (u, v, t) = (
                    rotate(&r, &[a.clone() * two.clone(), Q::zero(), Q::zero()]),
                    rotate(&r, &[Q::zero(), b.clone() * two.clone(), Q::zero()]),
                    rotate(&r, &[Q::zero(), Q::zero(), h.clone() * two]),
                );
                let half = rotate(&r, &[a, b, h]);
                let o = [0, 1, 2].map(|i| centre[i].clone() - half[i].clone());
                parallelepiped(&o, &u, &v, &t)
            })
            .collect();
        SceneSpec {
            laminae: vec![wide_floor()],
            polyhedra,
            lights,
            linear,
            ..SceneSpec::default()
        }
    })
}

/// [`rotated_boxes_spec`], validated.
pub fn rotated_boxes() -> impl Strategy<Value = Scene> {
    valid(rotated_boxes_spec())
}

/// **Tetrahedra and nearly parallel slabs**: 1–2 random tetrahedra (vertices within 6/5 of
/// their cell's centre, cells 4 apart) and two thin slabs (4 × 4, 1/10 thick) over each other
/// at heights near 4 and 5½ whose planes are tilted by at most 1/20 from the horizontal and
/// from each other, under generic lights; or, in one draw of two, under a linear light nearly
/// parallel to the slabs (its height changing by at most 1/5 along 6 units).
pub fn tetrahedra_and_slabs_spec() -> impl Strategy<Value = SceneSpec> {
    let corner = || generic_point([-6, -6, -6], [6, 6, 6]);
    let tetra = prop::collection::vec(corner(), 4);
    let tilt = || generic_coord(-1, 1).prop_map(|e| e * q(1, 20));
    let slab = (generic_point([-3, -3, 0], [-1, -1, 0]), tilt(), tilt());
    (
        prop::collection::vec(tetra, 1..=2),
        prop::collection::vec(slab, 2),
        generic_lights(),
        any::<bool>(),
        (
            generic_point([-4, -3, 9], [-2, 3, 10]),
            generic_coord(-1, 1),
        ),
    )
        .prop_map(
            |(tetras, slabs, (lights, linear), grazing, (start, rise))| {
                let mut polyhedra: Vec<_> = tetras
                    .into_iter()
                    .enumerate()
                    .filter_map(|(k, c)| {
                        let centre = [4 * k as i64 - 2, 3, 2];
                        let p: Vec<Point3<Q>> = c
                            .iter()
                            .map(|v| {
                                Point3::new([0, 1, 2].map(|i| {
                                    Q::from_i64_exact(centre[i]) + v.coord(i).clone() * q(1, 5)
                                }))
                            })
                            .collect();
                        tetrahedron(&[p[0].clone(), p[1].clone(), p[2].clone(), p[3].clone()])
                    })
                    .collect();
                for (k, (o, ex, ey)) in slabs.into_iter().enumerate() {
                    let c = o.coords();
                    let base = [
                        c[0].clone() + Q::from_i64_exact(-1),
                        c[1].clone() + Q::from_i64_exact(-4),
                        q(8 + 3 * k as i64, 2),
                    ];
                    let four = Q::from_i64_exact(4);
                    let u = [four.clone(), Q::zero(), ex * four.clone()];
                    let v = [Q::zero(), four.clone(), ey * four];
                    let w = [Q::zero(), Q::zero(), q(1, 10)];
                    polyhedra.extend(parallelepiped(&base, &u, &v, &w));
                }
                let linear = if grazing {
                    let s = start.coords();
                    let end = [
                        s[0].clone() + Q::from_i64_exact(6),
                        s[1].clone() + q(1, 3),
                        s[2].clone() + rise * q(1, 5),
                    ];
                    vec![[start.clone(), Point3::new(end)]]
                } else {
                    linear
                };
                SceneSpec {
                    laminae: vec![wide_floor()],
                    polyhedra,
                    lights: if grazing { Vec::new() } else { lights },
                    linear,
                    ..SceneSpec::default()
                }
            },
        )
}

/// [`tetrahedra_and_slabs_spec`], validated.
pub fn tetrahedra_and_slabs() -> impl Strategy<Value = Scene> {
    valid(tetrahedra_and_slabs_spec())
}

/// **Generic on lattice**: 1–3 unit lattice boxes (cells of pitch 2 in `[0, 4]²`, heights 1–3)
/// and a generic tetrahedron resting on the first box: its base triangle lies in the box's top
/// face (generic points at least 1/10 inside), its apex 1/2 to 3/2 above. Lit, in turn, by
/// generic lights, by a linear light lying in the plane of one of the tetrahedron's slanted
/// faces (both ends beyond the apex: the plane supports the solid, so the light sees the face
/// edge-on), or by a point light in that plane.
pub fn generic_on_lattice_spec() -> impl Strategy<Value = SceneSpec> {
    let inside = || generic_coord(1, 9).prop_map(|c| c * q(1, 10));
    (
        prop::collection::vec((0i64..3, 0i64..3, 1i64..4), 1..=3),
        prop::collection::vec((inside(), inside()), 3),
        (
            inside(),
            inside(),
            generic_coord(5, 15).prop_map(|h| h * q(1, 10)),
        ),
        generic_lights(),
        0usize..3,
        (
            generic_coord(3, 6),
            generic_coord(3, 6),
            generic_coord(3, 6),
        ),
    )
        .prop_map(
            |(cells, base, (ax, ay, az), (lights, linear), kind, (s0, s1, s2))| {
                let (x, y, h) = cells[0];
                let at = |u: &Q, v: &Q, z: Q| {
                    Point3::new([
                        Q::from_i64_exact(2 * x) + u.clone(),
                        Q::from_i64_exact(2 * y) + v.clone(),
                        z,
                    ])
                };
                let hz = Q::from_i64_exact(h);
                let b: Vec<Point3<Q>> = base.iter().map(|(u, v)| at(u, v, hz.clone())).collect();
                let apex = at(&ax, &ay, hz.clone() + az);
                let tetra = tetrahedron(&[b[0].clone(), b[1].clone(), b[2].clone(), apex.clone()]);
                // points of the plane of the face (b0, b1, apex) beyond the apex: b0 + α(b1 − b0)
                // + β(apex − b0) with β > 1
                let in_plane = |alpha: &Q, beta: &Q| {
                    Point3::new([0, 1, 2].map(|i| {
                        let o = b[0].coord(i).clone();
                        o.clone()
                            + alpha.clone() * (b[1].coord(i).clone() - o.clone())
                            + beta.clone() * (apex.coord(i).clone() - o)
                    }))
                };
                let (lights, linear) = match kind {
                    0 => (lights, linear),
                    1 => (
                        Vec::new(),
                        vec![[in_plane(&-s0.clone(), &s1), in_plane(&s2, &s1)]],
                    ),
                    _ => (vec![in_plane(&q(1, 3), &s1)], Vec::new()),
                };
                let mut seen = Vec::new();
                let boxes = cells
                    .iter()
                    .filter(|c| {
                        let fresh = !seen.contains(&(c.0, c.1));
                        seen.push((c.0, c.1));
                        fresh
                    })
                    .map(|&(x, y, h)| [pt(2 * x, 2 * y, 0), pt(2 * x + 1, 2 * y + 1, h)])
                    .collect();
                SceneSpec {
                    laminae: vec![wide_floor()],
                    boxes,
                    polyhedra: tetra.into_iter().collect(),
                    lights,
                    linear,
                }
            },
        )
}

/// [`generic_on_lattice_spec`], validated.
pub fn generic_on_lattice() -> impl Strategy<Value = Scene> {
    valid(generic_on_lattice_spec())
}

/// Every generic family, one drawn at random each time: [`skewed_sticks_spec`],
/// [`rotated_boxes_spec`], [`tetrahedra_and_slabs_spec`], [`generic_on_lattice_spec`].
pub fn generic_families_spec() -> impl Strategy<Value = SceneSpec> {
    prop_oneof![
        skewed_sticks_spec(),
        rotated_boxes_spec(),
        tetrahedra_and_slabs_spec(),
        generic_on_lattice_spec(),
    ]
}

/// [`generic_families_spec`], validated.
pub fn generic_families() -> impl Strategy<Value = Scene> {
    valid(generic_families_spec())
}
