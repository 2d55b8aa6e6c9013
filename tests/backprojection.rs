//! `shadow::visible_parts` (what part of a linear light a point sees: polygon sections
//! clipped and projected back) against the independent ray-casting oracle
//! (`common::backproj`: candidate parameters, a midpoint ray cast between each two) — the same
//! visible parameter intervals, exactly — on points chosen to be degenerate: lattice points of
//! the floor and of box faces (on box edges, under boxes, on shadow edges, in the planes of
//! faces and of the light), under the `linear_lights`, `mirrored_boxes` and `regulus_light`
//! families.
#![cfg(feature = "proptest")]

use crate::common;

use penumbra::num::{ExactRing, RationalBackend, Q};
use penumbra::scene::{Light, Scene};
use penumbra::shadow::visible_parts;
use proptest::strategy::{BoxedStrategy, Strategy, ValueTree};

fn params_ours(scene: &Scene, receiver: usize, x: &[Q; 3], a: &[Q; 3], b: &[Q; 3]) -> Vec<(Q, Q)> {
    visible_parts(scene, receiver, x, a, b)
        .into_iter()
        .map(|p| (p.from, p.to))
        .collect()
}

fn params_oracle(scene: &Scene, x: &[Q; 3], a: &[Q; 3], b: &[Q; 3]) -> Vec<(Q, Q)> {
    common::backproj::backprojection_parts(scene, x, a, b)
        .into_iter()
        .map(|(p, q)| (p.0, q.0))
        .collect()
}

/// Points of polygon `r` on a half-integer lattice (its plane is axis-aligned in these
/// families' boxes and floor), strictly inside it: on its boundary the two definitions part
/// on purpose — a receiver receives nothing from behind its own plane (`visible_parts`, the
/// limit from inside the face), while from a box's top corner the oracle's ray to a light
/// below the top's plane passes outside the box.
fn lattice_points(scene: &Scene, r: usize) -> Vec<[Q; 3]> {
    use penumbra::kernel::{point_in_polygon_3d, Containment};
    let poly = &scene.polygons[r];
    let pts: Vec<_> = scene.polygon_points(r).collect();
    let lo: Vec<i64> = (0..3)
        .map(|k| {
            pts.iter()
                .map(|p| p.coords()[k].to_f64().floor() as i64)
                .min()
                .unwrap()
        })
        .collect();
    let hi: Vec<i64> = (0..3)
        .map(|k| {
            pts.iter()
                .map(|p| p.coords()[k].to_f64().ceil() as i64)
                .max()
                .unwrap()
        })
        .collect();
    let mut out = Vec::new();
    for x in 2 * lo[0]..=2 * hi[0] {
        for y in 2 * lo[1]..=2 * hi[1] {
            for z in 2 * lo[2]..=2 * hi[2] {
                let c = [x, y, z].map(|v| Q::from_ratio(v, 2));
                let on_plane = penumbra::kernel::vec3::dot(&poly.normal, &c) == poly.offset;
                if on_plane && point_in_polygon_3d(&c, &pts, &poly.normal) == Containment::Inside {
                    out.push(c);
                }
            }
        }
    }
    out
}

/// Compares at every lattice point of `draws` draws of `family`; returns the points compared
/// and how many of them were the grazing case.
fn check_family(name: &str, family: BoxedStrategy<Scene>, draws: usize) -> (usize, usize) {
    let mut grazing = 0;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let mut checked = 0;
    for case in 0..draws {
        let scene = family.new_tree(&mut runner).unwrap().current();
        let Some(Light::Linear([a, b])) = scene.lights.first() else {
            panic!("{name}: one linear light");
        };
        let (a, b) = (a.coords(), b.coords());
        // the floor's top face, and every box's top face
        let receivers: Vec<usize> = (0..scene.polygons.len())
            .filter(|&r| {
                let n = &scene.polygons[r].normal;
                n[0].is_zero() && n[1].is_zero() && n[2] > Q::from_i64_exact(0)
            })
            .collect();
        for r in receivers {
            for x in lattice_points(&scene, r) {
                let line = penumbra::kernel::vec3::cross(
                    &penumbra::kernel::vec3::sub(a, &x),
                    &penumbra::kernel::vec3::sub(b, &x),
                );
                if line.iter().all(|c| c.is_zero()) {
                    continue; // on the light's line: no plane through x and the light
                }
                let ours = params_ours(&scene, r, &x, a, b);
                let oracle = common::backproj::in_front_of(
                    &scene,
                    r,
                    a,
                    b,
                    &params_oracle(&scene, &x, a, b),
                );
                let f = |v: &[(Q, Q)]| {
                    v.iter()
                        .map(|(p, q)| (p.to_f64(), q.to_f64()))
                        .collect::<Vec<_>>()
                };
                if ours != oracle {
                    // the one place the definitions part: a line of sight grazing an edge that
                    // lies in the plane of x and the light (x on a planar critical surface, a
                    // shadow edge) blocks for the oracle, not for visible_parts
                    assert!(
                        common::backproj::grazes(&scene, &x, a, b)
                            && common::backproj::covers(&ours, &oracle),
                        "{name} case {case}, receiver {r}, x = {:?}: ours {:?}, oracle {:?}",
                        x.clone().map(|c| c.to_f64()),
                        f(&ours),
                        f(&oracle)
                    );
                    grazing += 1;
                }
                checked += 1;
            }
        }
    }
    (checked, grazing)
}

#[test]
fn linear_lights_family() {
    let (n, grazing) = check_family(
        "linear_lights",
        penumbra::generators::linear_lights().boxed(),
        12,
    );
    assert!(n > 500 && grazing > 0, "{n} {grazing}");
}

#[test]
fn mirrored_boxes_family() {
    let (n, grazing) = check_family(
        "mirrored_boxes",
        penumbra::generators::mirrored_boxes().boxed(),
        6,
    );
    assert!(n > 300 && grazing > 0, "{n} {grazing}");
}

#[test]
fn regulus_light_family() {
    let (n, grazing) = check_family(
        "regulus_light",
        penumbra::generators::regulus_light().boxed(),
        6,
    );
    assert!(n > 300, "{n} {grazing}");
}

/// By hand: the floor's lower face (polygon 1 of the floor lamina, facing down) receives
/// nothing from a light above it, though its points see the whole light; the upper face
/// receives all of it. (The `backprojection` fuzz target's first find: a mistake of the
/// target, which compared a receiver with a point's visibility.)
#[test]
fn a_receiver_gets_nothing_from_behind_its_plane() {
    use penumbra::kernel::Point3;
    let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    let mut b = Scene::builder();
    b.add_lamina(penumbra::generators::floor())
        .add_light(Light::Linear([p(-2, 0, 1), p(2, 0, 3)]));
    let scene = b.build().expect("a valid scene");
    let q = |v: i64| Q::from_i64_exact(v);
    let x = [Q::from_ratio(-5, 2), q(0), q(0)];
    let (a, l) = ([q(-2), q(0), q(1)], [q(2), q(0), q(3)]);
    assert!(scene.polygons[1].normal[2] < q(0));
    assert!(visible_parts(&scene, 1, &x, &a, &l).is_empty());
    let up = visible_parts(&scene, 0, &x, &a, &l);
    assert_eq!(up.len(), 1);
    assert_eq!((up[0].from.clone(), up[0].to.clone()), (q(0), q(1)));
}
