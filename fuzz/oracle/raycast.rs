//! Exact ray casting for the fuzz targets, independent of the pipeline's labels: a copy of the
//! lit test of `tests/common/raycast.rs` (fuzz targets cannot use `tests/common`).
#![allow(dead_code)]

use penumbra::kernel::{point_in_polygon_3d, vec3, Containment, Point3};
use penumbra::num::{ExactRing, RationalBackend, Sign, Q};
use penumbra::scene::{Scene, SolidKind};

/// Whether `x` lies strictly inside closed solid `s`, by exact ray parity along the
/// directions (1, k, k²), skipping a direction whenever its ray lies in a face plane or meets
/// a face's boundary.
pub fn inside_solid(scene: &Scene, s: usize, x: &[Q; 3]) -> bool {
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
                return false;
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

fn crosses(scene: &Scene, x: &[Q; 3], light: &[Q; 3]) -> bool {
    for (p, poly) in scene.polygons.iter().enumerate() {
        let sx = vec3::dot(&poly.normal, x) - poly.offset.clone();
        let sl = vec3::dot(&poly.normal, light) - poly.offset.clone();
        let (a, b) = (sx.exact_sign(), sl.exact_sign());
        if a == Sign::Zero || b == Sign::Zero || a == b {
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

/// Whether the open segment from `x` to `light` crosses a closed polygon or runs through a
/// closed solid's interior (tested at 1/3, 1/2, 2/3 of the segment).
pub fn blocked(scene: &Scene, x: &[Q; 3], light: &[Q; 3]) -> bool {
    if crosses(scene, x, light) {
        return true;
    }
    for (n, d) in [(1, 3), (1, 2), (2, 3)] {
        let t = Q::from_ratio(n, d);
        let m = [0, 1, 2].map(|k| x[k].clone() + t.clone() * (light[k].clone() - x[k].clone()));
        if (0..scene.solids.len()).any(|s| inside_solid(scene, s, &m)) {
            return true;
        }
    }
    false
}

/// Whether point `x` of polygon `r` is lit by the point light at `light`.
pub fn lit(scene: &Scene, r: usize, x: &[Q; 3], light: &[Q; 3]) -> bool {
    scene.is_front_facing(r, &Point3::new(light.clone())) == Sign::Positive
        && !blocked(scene, x, light)
}
