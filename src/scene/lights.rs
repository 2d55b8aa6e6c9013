//! Light checks: degenerate lights, and lights (partly) inside a closed solid.
//!
//! * A point light must not lie in the interior of a closed solid (on its boundary is fine).
//! * A linear light: the closed segment must not meet a closed solid's interior. Exact: the
//!   segment is cut at every parameter where it meets a face plane (or, lying in a face's plane,
//!   crosses the face's edges); each open piece is inside, outside or on the surface as a whole,
//!   and its midpoint decides. (A closed segment meets the open interior iff an open piece does.)
//! * An area light: the closed polygon must not meet a closed solid's interior, decided exactly
//!   like a lamina against a solid (`interpenetration::face_enters`): every vertex, edge and
//!   interior point is covered because the interior is open.
//!
//! Laminae have no volume: lights touching or crossing laminae are accepted.

use super::error::SceneError;
use super::geom::{line_crossing_param, newell, project, segments_intersect, sgn, BBox, Loc, P2};
use super::inside::{locate, FaceGeom, Geometry};
use super::interpenetration::face_enters;
use super::model::{Light, Scene};
use super::validate::{check_polygon, Defect};
use crate::kernel::{vec3, Point3};
use crate::num::{ExactRing, RationalBackend, Ring, Sign, Q};

/// A light's own degeneracies (before any solid is looked at).
pub(crate) fn check_degenerate(index: usize, light: &Light) -> Result<(), SceneError> {
    let err = |m: &str| {
        Err(SceneError::DegenerateLight {
            light: index,
            message: m.to_string(),
        })
    };
    match light {
        Light::Point(_) => Ok(()),
        Light::Linear([a, b]) => {
            if a == b {
                err("zero-length linear light")
            } else {
                Ok(())
            }
        }
        Light::Area(pts) => {
            let refs: Vec<&Point3<Q>> = pts.iter().collect();
            match check_polygon(&refs) {
                Ok(_) => Ok(()),
                Err(Defect::Degenerate) => {
                    err("degenerate area light (fewer than 3 vertices, collinear or zero area)")
                }
                Err(Defect::Repeated(i)) => err(&format!("area light vertex {i} is repeated")),
                Err(Defect::NonPlanar) => err("area light vertices are not coplanar"),
                Err(Defect::SelfIntersecting) => err("area light polygon intersects itself"),
            }
        }
        Light::Distant(d) => {
            if d.iter().all(|c| c.is_zero()) {
                err("zero direction of a distant light")
            } else {
                Ok(())
            }
        }
        Light::DistantArea(ds) => check_directions(ds).map_err(|m| SceneError::DegenerateLight {
            light: index,
            message: m,
        }),
    }
}

/// A polygon of directions: at least three, nonzero, no two the same direction, in one open
/// hemisphere and not on one great circle, and simple in its gnomonic chart
/// ([`super::DistantFrame`]).
fn check_directions(ds: &[[Q; 3]]) -> Result<(), String> {
    if ds.len() < 3 {
        return Err("a distant area light has fewer than 3 directions".into());
    }
    if let Some(i) = ds.iter().position(|d| d.iter().all(|c| c.is_zero())) {
        return Err(format!("distant area light direction {i} is zero"));
    }
    for (i, a) in ds.iter().enumerate() {
        for b in &ds[..i] {
            let same = vec3::cross(a, b).iter().all(|c| c.is_zero())
                && vec3::dot(a, b).exact_sign() == Sign::Positive;
            if same {
                return Err(format!("distant area light direction {i} is repeated"));
            }
        }
    }
    let Some(h) = super::distant::pole(ds) else {
        return Err(
            "the directions of a distant area light are not in one open hemisphere (or lie on \
             one great circle)"
                .into(),
        );
    };
    let chart: Vec<Point3<Q>> = ds
        .iter()
        .map(|d| {
            let w = vec3::dot(&h, d);
            Point3::new(d.clone().map(|c| c / w.clone()))
        })
        .collect();
    let refs: Vec<&Point3<Q>> = chart.iter().collect();
    match check_polygon(&refs) {
        Ok(_) => Ok(()),
        Err(Defect::Degenerate | Defect::NonPlanar) => {
            Err("degenerate distant area light (zero area in its chart of directions)".into())
        }
        Err(Defect::Repeated(i)) => Err(format!("distant area light direction {i} is repeated")),
        Err(Defect::SelfIntersecting) => Err("distant area light polygon intersects itself".into()),
    }
}

/// Checks every light against every closed solid.
pub(crate) fn check_inside(scene: &Scene, geo: &Geometry) -> Result<(), SceneError> {
    (0..scene.lights.len()).try_for_each(|li| check_light_inside(scene, geo, li))
}

/// Checks light `li` against every closed solid.
pub(crate) fn check_light_inside(
    scene: &Scene,
    geo: &Geometry,
    li: usize,
) -> Result<(), SceneError> {
    {
        let light = &scene.lights[li];
        if light.is_distant() {
            return Ok(()); // at infinity: inside no solid
        }
        let area = match light {
            Light::Area(pts) => {
                let refs: Vec<&Point3<Q>> = pts.iter().collect();
                let normal = newell(&refs);
                let offset = vec3::dot(&normal, pts[0].coords());
                Some(FaceGeom::new(pts.clone(), normal, offset))
            }
            _ => None,
        };
        for (si, solid) in scene.solids.iter().enumerate() {
            if !solid.kind.is_closed_volume() {
                continue;
            }
            let inside = match light {
                Light::Point(p) => locate(scene, geo, si, p) == Loc::Inside,
                Light::Linear([p, q]) => segment_enters(scene, geo, si, p, q),
                Light::Area(_) => {
                    face_enters(scene, geo, area.as_ref().expect("area geometry"), si, false)
                }
                Light::Distant(_) | Light::DistantArea(_) => false,
            };
            if inside {
                return Err(SceneError::LightInsideSolid {
                    light: li,
                    solid: si,
                });
            }
        }
    }
    Ok(())
}

/// Whether the closed segment `p q` meets the interior of closed solid `b`.
pub(crate) fn segment_enters(
    scene: &Scene,
    geo: &Geometry,
    b: usize,
    p: &Point3<Q>,
    q: &Point3<Q>,
) -> bool {
    let bbox = BBox::of([p, q].into_iter());
    if !bbox.overlaps(&geo.solid_boxes[b]) {
        return false;
    }
    let mut ts: Vec<Q> = vec![Q::zero(), Q::one()];
    for g in &geo.faces[scene.solids[b].polygons.clone()] {
        if !g.bbox.overlaps(&bbox) {
            continue;
        }
        let (sp, sq) = (g.value(p), g.value(q));
        if sp.is_zero() && sq.is_zero() {
            let (p2, q2) = (project(p, g.axis), project(q, g.axis));
            let m = g.pts2.len();
            for i in 0..m {
                let (a, c) = (&g.pts2[i], &g.pts2[(i + 1) % m]);
                if !segments_intersect(&p2, &q2, a, c) {
                    continue;
                }
                match line_crossing_param(&p2, &q2, a, c) {
                    Some(t) => ts.push(t),
                    None => {
                        ts.push(param_on(&p2, &q2, a));
                        ts.push(param_on(&p2, &q2, c));
                    }
                }
            }
        } else if sp != sq {
            ts.push(sp.clone() / (sp - sq));
        }
    }
    ts.retain(|t| sgn(t) != Sign::Negative && *t <= Q::one());
    ts.sort();
    ts.dedup();
    let dir = q.sub(p);
    let half = Q::from_ratio(1, 2);
    ts.windows(2).any(|w| {
        let t = (w[0].clone() + w[1].clone()) * half.clone();
        locate(scene, geo, b, &p.add_scaled(&t, &dir)) == Loc::Inside
    })
}

/// The parameter of `x` (on the line `p q`) along `p q`.
fn param_on(p: &P2, q: &P2, x: &P2) -> Q {
    let d = [q[0].clone() - p[0].clone(), q[1].clone() - p[1].clone()];
    let v = [x[0].clone() - p[0].clone(), x[1].clone() - p[1].clone()];
    (v[0].clone() * d[0].clone() + v[1].clone() * d[1].clone())
        / (d[0].clone() * d[0].clone() + d[1].clone() * d[1].clone())
}
