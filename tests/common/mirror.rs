//! The mirror `y ↦ -y` as an oracle: scenes of `penumbra::generators::mirrored_boxes` map
//! onto themselves, so their critical points and shadows must too. Everything is compared
//! by exact coordinates (printed rationals), never by ids, so the check is independent of how
//! the pipeline numbers things.
#![allow(dead_code)]

use penumbra::arrangement::Arrangement;
use penumbra::kernel::Point2;
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::Scene;
use penumbra::visibility::{CriticalKind, CriticalPoint};

/// A point of space as exact text, optionally mirrored.
fn point3(scene: &Scene, v: usize, mirror: bool) -> [String; 3] {
    let c = scene.vertices[v].coords();
    let y = if mirror {
        Q::from_i64_exact(0) - c[1].clone()
    } else {
        c[1].clone()
    };
    [c[0].to_string(), y.to_string(), c[2].to_string()]
}

/// An edge as its sorted pair of endpoints.
fn edge3(scene: &Scene, e: usize, mirror: bool) -> Vec<[String; 3]> {
    let mut v = vec![
        point3(scene, scene.edges[e].a, mirror),
        point3(scene, scene.edges[e].b, mirror),
    ];
    v.sort();
    v
}

/// The generators of a critical point, by coordinates.
fn generators(scene: &Scene, k: &CriticalKind, mirror: bool) -> Vec<Vec<[String; 3]>> {
    match k {
        CriticalKind::Ev { vertex, edge } => {
            vec![
                vec![point3(scene, *vertex, mirror)],
                edge3(scene, *edge, mirror),
            ]
        }
        CriticalKind::Eee { edges } => {
            let mut v: Vec<_> = edges.iter().map(|&e| edge3(scene, e, mirror)).collect();
            v.sort();
            v
        }
        CriticalKind::Face { polygon } => {
            let mut v: Vec<_> = scene.polygons[*polygon]
                .vertices
                .iter()
                .map(|&p| point3(scene, p, mirror))
                .collect();
            v.sort();
            vec![v]
        }
    }
}

/// Checks that the critical points, grouped by parameter, are the mirror images of
/// themselves: at every parameter, the multiset of generator sets equals the multiset of their
/// mirror images. Returns the number of parameters carrying two or more critical points.
pub fn check_critical_points(scene: &Scene, cps: &[CriticalPoint]) -> usize {
    let mut coincident = 0;
    for (t, group) in super::sweep::groups(cps) {
        let mut own: Vec<_> = group
            .iter()
            .map(|c| generators(scene, &c.kind, false))
            .collect();
        let mut mirrored: Vec<_> = group
            .iter()
            .map(|c| generators(scene, &c.kind, true))
            .collect();
        own.sort();
        mirrored.sort();
        assert_eq!(own, mirrored, "critical points at t = {}", t.to_f64());
        coincident += usize::from(group.len() >= 2);
    }
    coincident
}

fn point2(p: &Point2<Q>, mirror: bool) -> [String; 2] {
    let c = p.coords();
    let y = if mirror {
        Q::from_i64_exact(0) - c[1].clone()
    } else {
        c[1].clone()
    };
    [c[0].to_string(), y.to_string()]
}

/// Checks that an arrangement of a horizontal receiver (coordinates `x, y`) is its own mirror
/// image: the same vertex set, and the same edges with the same multiplicities.
pub fn check_arrangement(name: &str, arr: &Arrangement) {
    let sorted = |mirror: bool| {
        let mut v: Vec<_> = arr.points().iter().map(|p| point2(p, mirror)).collect();
        v.sort();
        v
    };
    assert_eq!(sorted(false), sorted(true), "{name}: vertices");
    let edges = |mirror: bool| {
        let mut v: Vec<_> = (0..arr.num_edges())
            .map(|e| {
                let (a, b) = arr.edge_endpoints(e);
                let mut ends = [point2(arr.point(a), mirror), point2(arr.point(b), mirror)];
                ends.sort();
                (ends, arr.edge_curves(e).len())
            })
            .collect();
        v.sort();
        v
    };
    assert_eq!(
        edges(false),
        edges(true),
        "{name}: edges and multiplicities"
    );
}
