//! Independent oracles for the point-light pipeline: exact ray casting against every polygon
//! of the scene, with no visibility map, no arrangement and no label propagation.
#![allow(dead_code)]

use penumbra::kernel::{point_in_polygon_3d, vec3, Containment, Point3};
use penumbra::num::{ExactRing, RationalBackend, Sign, Q};
use penumbra::scene::Scene;
use penumbra::shadow::Shadows;

/// Whether `x` lies strictly inside closed solid `s` (box, polyhedron, mesh), by exact ray
/// parity along the directions (1, k, k²), skipping a direction whenever its ray lies in a
/// face plane or meets a face's boundary.
pub fn inside_solid(scene: &Scene, s: usize, x: &[Q; 3]) -> bool {
    use penumbra::scene::SolidKind;
    if scene.solids[s].kind == SolidKind::Lamina {
        return false;
    }
    'dirs: for k in 2i64.. {
        let d = [
            Q::from_i64_exact(1),
            Q::from_i64_exact(k),
            Q::from_i64_exact(k * k),
        ];
        let mut inside = false;
        for p in scene.solids[s].polygons.clone() {
            let poly = &scene.polygons[p];
            let v = vec3::dot(&poly.normal, x) - poly.offset.clone();
            let nd = vec3::dot(&poly.normal, &d);
            let pts: Vec<&Point3<Q>> = scene.polygon_points(p).collect();
            if v.is_zero() && point_in_polygon_3d(x, &pts, &poly.normal) != Containment::Outside {
                return false; // on the boundary
            }
            if nd.is_zero() {
                if v.is_zero() {
                    continue 'dirs;
                }
                continue;
            }
            let t = -v / nd;
            if t.exact_sign() != Sign::Positive {
                continue;
            }
            let h = [0, 1, 2].map(|c| x[c].clone() + t.clone() * d[c].clone());
            match point_in_polygon_3d(&h, &pts, &poly.normal) {
                Containment::Inside => inside = !inside,
                Containment::Boundary => continue 'dirs,
                Containment::Outside => {}
            }
        }
        return inside;
    }
    unreachable!()
}

/// Whether the open segment from `x` to `light` is blocked: it crosses a polygon of the scene
/// (closed polygons; a polygon containing the whole segment in its plane is grazed, not
/// crossed), or runs through the interior of the union of the closed solids (tested at 1/3,
/// 1/2 and 2/3 of the segment, which suffices when nothing is crossed). The union matters:
/// between two boxes stacked face to face the segment may run inside their common face, on
/// the boundary of each box and yet inside the pile.
pub fn blocked(scene: &Scene, x: &[Q; 3], light: &[Q; 3]) -> bool {
    if crosses(scene, x, light) {
        return true;
    }
    let d = vec3::sub(light, x);
    let boxes = solid_boxes(scene);
    for (n, den) in [(1, 3), (1, 2), (2, 3)] {
        let t = Q::from_ratio(n, den);
        let m = [0, 1, 2].map(|k| x[k].clone() + t.clone() * d[k].clone());
        // a point outside every solid's closed bounding box is in no solid's interior
        let near = boxes
            .iter()
            .any(|(lo, hi)| (0..3).all(|k| lo[k] <= m[k] && m[k] <= hi[k]));
        if near && in_union_interior(scene, &m, &d) {
            return true;
        }
    }
    false
}

/// The exact bounding box of every closed solid (laminae have no interior).
fn solid_boxes(scene: &Scene) -> Vec<([Q; 3], [Q; 3])> {
    use penumbra::scene::SolidKind;
    scene
        .solids
        .iter()
        .filter(|s| s.kind != SolidKind::Lamina)
        .map(|s| {
            let mut vs = s.vertices.clone().map(|v| scene.vertices[v].coords());
            let first = vs.next().expect("a solid has vertices").clone();
            vs.fold((first.clone(), first), |(mut lo, mut hi), c| {
                for k in 0..3 {
                    if c[k] < lo[k] {
                        lo[k] = c[k].clone();
                    }
                    if c[k] > hi[k] {
                        hi[k] = c[k].clone();
                    }
                }
                (lo, hi)
            })
        })
        .collect()
}

/// Whether `m` lies in the interior of the union of the scene's closed solids, given that
/// every polygon through `m` contains the line through `m` along `d` (true of a point of a
/// segment that crosses no polygon). Near `m` the polygons through it are then half-planes or
/// planes along `d`: their traces `±n × d` cut the plane normal to `d` at `m` into sectors,
/// each wholly inside some solid or outside all of them. One point per sector, nearer to `m`
/// than any other polygon, decides it by `inside_solid`; `m` is interior when every sector is
/// inside.
pub fn in_union_interior(scene: &Scene, m: &[Q; 3], d: &[Q; 3]) -> bool {
    use penumbra::scene::SolidKind;
    let solids: Vec<usize> = (0..scene.solids.len())
        .filter(|&s| scene.solids[s].kind != SolidKind::Lamina)
        .collect();
    let mut traces: Vec<[Q; 3]> = Vec::new();
    // Squared distance from `m` to the nearest polygon not through it.
    let mut clear: Option<Q> = None;
    let mut closer = |q: Q| {
        if clear.as_ref().is_none_or(|c| q < *c) {
            clear = Some(q);
        }
    };
    for (p, poly) in scene.polygons.iter().enumerate() {
        let pts: Vec<&Point3<Q>> = scene.polygon_points(p).collect();
        let v = vec3::dot(&poly.normal, m) - poly.offset.clone();
        if !v.is_zero() {
            closer(v.clone() * v / vec3::dot(&poly.normal, &poly.normal));
        } else if point_in_polygon_3d(m, &pts, &poly.normal) == Containment::Outside {
            for k in 0..pts.len() {
                closer(dist2_to_segment(
                    m,
                    pts[k].coords(),
                    pts[(k + 1) % pts.len()].coords(),
                ));
            }
        } else {
            let t = vec3::cross(&poly.normal, d);
            assert!(
                !t.iter().all(|c| c.is_zero()),
                "polygon {p} crosses the line at m"
            );
            traces.push(vec3::scale(&Q::from_i64_exact(-1), &t));
            traces.push(t);
        }
    }
    if traces.is_empty() {
        return solids.iter().any(|&s| inside_solid(scene, s, m));
    }
    let clear = clear.expect("a scene has polygons away from m");
    sort_around(&mut traces, d);
    traces.dedup_by(|a, b| {
        is_zero3(&vec3::cross(a, b)) && vec3::dot(a, b).exact_sign() == Sign::Positive
    });
    (0..traces.len()).all(|k| {
        let (a, b) = (&traces[k], &traces[(k + 1) % traces.len()]);
        // A direction strictly inside the sector from `a` counterclockwise (about `d`) to `b`.
        // (the traces come in opposite pairs, so there are at least two)
        let u = if vec3::det3(a, b, d).exact_sign() == Sign::Positive {
            [0, 1, 2].map(|c| a[c].clone() + b[c].clone())
        } else {
            vec3::cross(d, a)
        };
        let uu = vec3::dot(&u, &u);
        let mut delta = Q::from_i64_exact(1);
        while delta.clone() * delta.clone() * uu.clone() >= clear {
            delta *= Q::from_ratio(1, 2);
        }
        let q = [0, 1, 2].map(|c| m[c].clone() + delta.clone() * u[c].clone());
        solids.iter().any(|&s| inside_solid(scene, s, &q))
    })
}

fn is_zero3(v: &[Q; 3]) -> bool {
    v.iter().all(|c| c.is_zero())
}

/// Sorts vectors normal to `d` by their angle about `d` (counterclockwise seen from `d`'s
/// tip), from the first one's direction.
fn sort_around(v: &mut [[Q; 3]], d: &[Q; 3]) {
    let r = v[0].clone();
    // 0: along r; 1: the open half turn after r; 2: opposite r; 3: the other half.
    let half = |w: &[Q; 3]| match vec3::det3(&r, w, d).exact_sign() {
        Sign::Positive => 1,
        Sign::Negative => 3,
        Sign::Zero if vec3::dot(&r, w).exact_sign() == Sign::Positive => 0,
        Sign::Zero => 2,
    };
    v.sort_by(|a, b| {
        half(a)
            .cmp(&half(b))
            .then_with(|| match vec3::det3(a, b, d).exact_sign() {
                Sign::Positive => std::cmp::Ordering::Less,
                Sign::Negative => std::cmp::Ordering::Greater,
                Sign::Zero => std::cmp::Ordering::Equal,
            })
    });
}

/// Squared distance from `m` to the segment `[a, b]`.
fn dist2_to_segment(m: &[Q; 3], a: &[Q; 3], b: &[Q; 3]) -> Q {
    let ab = vec3::sub(b, a);
    let am = vec3::sub(m, a);
    let t = vec3::dot(&am, &ab) / vec3::dot(&ab, &ab);
    let zero = Q::from_i64_exact(0);
    let one = Q::from_i64_exact(1);
    let t = if t < zero {
        zero
    } else if t > one {
        one
    } else {
        t
    };
    let w = [0, 1, 2].map(|c| am[c].clone() - t.clone() * ab[c].clone());
    vec3::dot(&w, &w)
}

/// Whether the open segment from `x` to `light` crosses a (closed) polygon of the scene: it
/// meets the polygon's plane strictly between its ends, at a point of the polygon.
pub fn crosses(scene: &Scene, x: &[Q; 3], light: &[Q; 3]) -> bool {
    for (p, poly) in scene.polygons.iter().enumerate() {
        let sx = vec3::dot(&poly.normal, x) - poly.offset.clone();
        let sl = vec3::dot(&poly.normal, light) - poly.offset.clone();
        let (a, b) = (sx.exact_sign(), sl.exact_sign());
        if a == Sign::Zero || b == Sign::Zero || a == b {
            // Endpoint in the plane (t = 0 or 1, excluded) or both strictly on one side.
            continue;
        }
        let t = sx.clone() / (sx - sl);
        let h = [0, 1, 2].map(|k| x[k].clone() + t.clone() * (light[k].clone() - x[k].clone()));
        let pts: Vec<&Point3<Q>> = scene.polygon_points(p).collect();
        if point_in_polygon_3d(&h, &pts, &poly.normal) != Containment::Outside {
            return true;
        }
    }
    false
}

/// Whether point `x` of polygon `r` is lit by the point light at `light`: `r` faces the light
/// and nothing blocks the segment.
pub fn lit(scene: &Scene, r: usize, x: &[Q; 3], light: &[Q; 3]) -> bool {
    scene.is_front_facing(r, &Point3::new(light.clone())) == Sign::Positive
        && !blocked(scene, x, light)
}

/// The polygons seen first along direction `d` from `eye` by brute force: every polygon the
/// ray meets ahead — front-facing ones, and back-facing ones of closed solids (met first only
/// when the ray runs inside the solid: then they block, and win ties) — at least depth
/// (sorted). Back faces of laminae are skipped (they tie with their front twin). Returns
/// `None` if the ray meets some polygon's boundary (the direction is then on a map edge or
/// vertex and has no face label).
pub fn first_hit(scene: &Scene, eye: &[Q; 3], d: &[Q; 3]) -> Option<Vec<usize>> {
    use penumbra::scene::SolidKind;
    // (depth, polygon, back-facing, hit on the polygon's boundary)
    let mut hits: Vec<(Q, usize, bool, bool)> = Vec::new();
    for (p, poly) in scene.polygons.iter().enumerate() {
        let num = poly.offset.clone() - vec3::dot(&poly.normal, eye);
        let den = vec3::dot(&poly.normal, d);
        let back = num.exact_sign() == Sign::Positive;
        if num.is_zero() || den.exact_sign() != num.exact_sign() {
            continue;
        }
        if back && scene.solids[poly.solid].kind == SolidKind::Lamina {
            continue;
        }
        let t = num / den;
        let h = [0, 1, 2].map(|k| eye[k].clone() + t.clone() * d[k].clone());
        let pts: Vec<&Point3<Q>> = scene.polygon_points(p).collect();
        match point_in_polygon_3d(&h, &pts, &poly.normal) {
            Containment::Outside => continue,
            Containment::Boundary => hits.push((t, p, back, true)),
            Containment::Inside => hits.push((t, p, back, false)),
        }
    }
    let Some(best) = hits.iter().map(|h| h.0.clone()).min() else {
        return Some(Vec::new());
    };
    // A boundary met first (or at the first depth): the direction is on a map edge.
    if hits.iter().any(|h| h.3 && h.0 == best) {
        return None;
    }
    let mut out: Vec<(usize, bool)> = hits
        .into_iter()
        .filter(|h| h.0 == best)
        .map(|h| (h.1, h.2))
        .collect();
    if out.iter().any(|x| x.1) {
        out.retain(|x| x.1);
    }
    let mut v: Vec<usize> = out.into_iter().map(|x| x.0).collect();
    v.sort_unstable();
    Some(v)
}

/// A small deterministic generator of rationals (no dependence on the code under test).
pub struct Rng(pub u64);
impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        self.0 >> 11
    }
    /// A rational in (0, 1) with a large odd denominator.
    pub fn unit(&mut self) -> Q {
        let den = 1_000_003i64;
        Q::from_ratio(1 + (self.next() % (den as u64 - 1)) as i64, den)
    }
}

/// Checks every face of every receiver: its exact sample point, lifted to the receiver's
/// plane, is lit by exactly the lights the face says it sees. Returns the number of checks.
pub fn check_faces_by_ray_casting(scene: &Scene, s: &Shadows) -> usize {
    let mut n = 0;
    for ra in &s.receivers {
        for f in &ra.faces {
            let p2 = ra.arrangement.sample_point(f.face);
            let x = ra.lift(scene, &penumbra::kernel::Point2::new(p2));
            for l in &s.lights {
                let expect = lit(scene, ra.polygon, &x, &l.eye);
                let got = f.lights_seen.contains(&l.index);
                assert_eq!(
                    got, expect,
                    "receiver {} (solid {} face {}), face {}, light {}: label {got}, ray casting {expect}",
                    ra.polygon, scene.polygons[ra.polygon].solid, scene.polygons[ra.polygon].face, f.face, l.index
                );
                n += 1;
            }
        }
    }
    n
}

/// Checks `count` random points per receiver: each point strictly inside an arrangement face
/// is lit by exactly that face's lights (exact ray casting). Returns the number of checks.
pub fn check_random_points(scene: &Scene, s: &Shadows, rng: &mut Rng, count: usize) -> usize {
    use penumbra::arrangement::CurveLocation;
    let mut n = 0;
    for ra in &s.receivers {
        let arr = &ra.arrangement;
        // Random points in the bounding box of the receiver's 2D image.
        let corners: Vec<penumbra::kernel::Point2<Q>> = scene
            .polygon_points(ra.polygon)
            .map(|p| penumbra::kernel::drop_axis(p.coords(), ra.axis))
            .collect();
        let (mut lo, mut hi) = (corners[0].coords().clone(), corners[0].coords().clone());
        for v in &corners {
            let c = v.coords();
            for k in 0..2 {
                if c[k] < lo[k] {
                    lo[k] = c[k].clone();
                }
                if c[k] > hi[k] {
                    hi[k] = c[k].clone();
                }
            }
        }
        for _ in 0..count {
            let p = penumbra::kernel::Point2::new(
                [0, 1].map(|k| lo[k].clone() + rng.unit() * (hi[k].clone() - lo[k].clone())),
            );
            let CurveLocation::Face(f) = arr.locate(p.coords()) else {
                continue;
            };
            if f == 0 {
                continue;
            }
            let face = ra
                .faces
                .iter()
                .find(|rf| rf.face == f)
                .expect("bounded face labelled");
            let x = ra.lift(scene, &p);
            for l in &s.lights {
                let expect = lit(scene, ra.polygon, &x, &l.eye);
                assert_eq!(
                    face.lights_seen.contains(&l.index),
                    expect,
                    "receiver {} face {f} light {}: random point {:?} disagrees with ray casting",
                    ra.polygon,
                    l.index,
                    x.clone().map(|c| c.to_f64())
                );
                n += 1;
            }
        }
    }
    n
}

/// Checks the visibility map of every light at `count` random directions against
/// [`first_hit`]. Returns the number of checks.
pub fn check_map_directions(scene: &Scene, s: &Shadows, rng: &mut Rng, count: usize) -> usize {
    let mut n = 0;
    let two = Q::from_i64_exact(2);
    for l in &s.lights {
        for _ in 0..count {
            let d = [0, 1, 2].map(|_| rng.unit() * two.clone() - Q::from_i64_exact(1));
            let Some(expect) = first_hit(scene, &l.eye, &d) else {
                continue;
            };
            let Some(got) = l.map.label_at(&d) else {
                continue;
            };
            assert_eq!(
                got,
                &expect,
                "light {}: direction {:?}",
                l.index,
                d.clone().map(|c| c.to_f64())
            );
            n += 1;
        }
    }
    n
}

/// Checks the label of every chart face of every light's visibility map at its sample point
/// against [`first_hit`]. Returns the number of checks.
pub fn check_map_faces(scene: &Scene, s: &Shadows) -> usize {
    let mut n = 0;
    for l in &s.lights {
        for sec in &l.map.sectors {
            for f in 1..sec.arrangement.num_faces() {
                let p = sec.arrangement.sample_point(f);
                let d = l.map.frame.direction(sec.id, p.coords());
                let expect = first_hit(scene, &l.eye, &d).expect("sample direction on no boundary");
                assert_eq!(
                    sec.labels[f].as_ref().unwrap(),
                    &expect,
                    "light {} sector {:?} face {f}: direction {:?}",
                    l.index,
                    sec.id,
                    d.clone().map(|c| c.to_f64())
                );
                n += 1;
            }
        }
    }
    n
}
