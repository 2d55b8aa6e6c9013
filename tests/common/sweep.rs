//! The critical-point sweep against the brute force (both exact).
#![allow(dead_code)]

use penumbra::kernel::Point3;
use penumbra::num::{cmp_surds, Surd, Q};
use penumbra::scene::Scene;
use penumbra::visibility::{critical_points_sweep, CriticalKind, CriticalPoint};
use std::cmp::Ordering;

/// Groups critical points by equal parameter.
pub fn groups(cps: &[CriticalPoint]) -> Vec<(Surd<Q>, Vec<&CriticalPoint>)> {
    let mut out: Vec<(Surd<Q>, Vec<&CriticalPoint>)> = Vec::new();
    for c in cps {
        match out.last_mut() {
            Some((t, v)) if cmp_surds(t, &c.t) == Ordering::Equal => v.push(c),
            _ => out.push((c.t.clone(), vec![c])),
        }
    }
    out
}

/// The sweep against the brute force: the same parameters, exactly, the same face critical
/// points with the same flags, and at every parameter the sweep's generators among the brute
/// force's. Returns the number of parameters compared.
pub fn check_sweep(scene: &Scene, a: &Point3<Q>, b: &Point3<Q>, brute: &[CriticalPoint]) -> usize {
    let (sweep, _) = critical_points_sweep(scene, a, b);
    let (gs, gb) = (groups(&sweep), groups(brute));
    let show = |g: &[(Surd<Q>, Vec<&CriticalPoint>)]| {
        g.iter()
            .map(|(t, v)| {
                (
                    t.to_f64(),
                    v.iter().map(|c| c.kind.clone()).collect::<Vec<_>>(),
                )
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(
        gs.len(),
        gb.len(),
        "sweep {:?}\nbrute force {:?}",
        show(&gs),
        show(&gb)
    );
    for ((ts, vs), (tb, vb)) in gs.iter().zip(&gb) {
        assert_eq!(
            cmp_surds(ts, tb),
            Ordering::Equal,
            "sweep {:?}\nbrute force {:?}",
            show(&gs),
            show(&gb)
        );
        let faces = |v: &[&CriticalPoint]| {
            v.iter()
                .filter(|c| matches!(c.kind, CriticalKind::Face { .. }))
                .map(|c| (c.kind.clone(), c.changes_map))
                .collect::<Vec<_>>()
        };
        assert_eq!(faces(vs), faces(vb), "face points at t = {}", ts.to_f64());
        for c in vs {
            assert!(
                vb.iter().any(|d| d.kind == c.kind),
                "t = {}: the sweep's {:?} is not among the brute force's {:?}",
                ts.to_f64(),
                c.kind,
                vb.iter().map(|d| &d.kind).collect::<Vec<_>>()
            );
        }
    }
    gs.len()
}
