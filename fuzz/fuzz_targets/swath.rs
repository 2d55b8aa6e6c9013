//! Fuzzes the swath and its plane sections on a small lattice (coordinates in -3..=3: skew,
//! meeting, parallel, identical and coplanar lines by the dozen).
//!
//! Asserts, from the rustdoc of `swath` and `section`: no panic; a returned quadric is not
//! zero and contains the three lines (points beyond the three the construction used); a
//! returned conic is exactly the quadric restricted to the plane (`conic(u, v) = q(o + u e1 +
//! v e2)` at rational samples), its frame lies in the plane; every affine point where an input
//! line meets the plane satisfies the conic's equation, so the conic is not `Empty`; a line
//! lying in the plane makes the conic degenerate (it contains that line).
#![no_main]

use libfuzzer_sys::fuzz_target;
use penumbra::kernel::{section, swath, vec3, Conic, ConicKind, Line, Plane, Point3, Quadric};
use penumbra::num::{ExactRing, RationalBackend, Q};

fn conic_at(c: &Conic<Q>, u: &Q, v: &Q) -> Q {
    let [a, b, cc, d, e, f] = c.coefficients.clone();
    a * u.clone() * u.clone()
        + b * u.clone() * v.clone()
        + cc * v.clone() * v.clone()
        + d * u.clone()
        + e * v.clone()
        + f
}

fn frame_point(c: &Conic<Q>, u: &Q, v: &Q) -> [Q; 3] {
    [0, 1, 2]
        .map(|i| c.origin[i].clone() + u.clone() * c.e1[i].clone() + v.clone() * c.e2[i].clone())
}

fn is_zero_quadric(q: &Quadric<Q>) -> bool {
    q.m.iter().all(|r| r.iter().all(|x| x.is_zero()))
}

fuzz_target!(|data: &[u8]| {
    if data.len() < 22 {
        return;
    }
    let c: Vec<i64> = data[..22].iter().map(|b| (*b % 7) as i64 - 3).collect();
    let pt = |i: usize| Point3::<Q>::from_i64(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
    let mut lines = Vec::new();
    for k in 0..3 {
        match Line::through(&pt(2 * k), &pt(2 * k + 1)) {
            Some(l) => lines.push((l, pt(2 * k), pt(2 * k + 1))),
            None => return,
        }
    }
    let q = match swath(&lines[0].0, &lines[1].0, &lines[2].0) {
        Ok(q) => q,
        Err(_) => return,
    };
    assert!(!is_zero_quadric(&q), "swath returned the zero quadric");
    for (l, p, r) in &lines {
        for (n, d) in [(-5i64, 7i64), (3, 1), (1, 2), (-2, 1)] {
            let t = Q::from_ratio(n, d);
            let x = [0, 1, 2].map(|i| {
                p.coord(i).clone() + t.clone() * (r.coord(i).clone() - p.coord(i).clone())
            });
            assert!(q.eval(&x).is_zero(), "an input line point is off the swath");
        }
        let _ = l;
    }
    // A lattice plane n·x + n0 = 0.
    let n = [c[18], c[19], c[20]].map(Q::from_i64_exact);
    let plane = Plane {
        n: n.clone(),
        n0: Q::from_i64_exact(c[21] * 2) / Q::from_i64_exact(3),
    };
    let Some(con) = section(&q, &plane) else {
        assert!(
            n.iter().all(|x| x.is_zero()),
            "no section of a proper plane"
        );
        return;
    };
    // The frame lies in the plane and spans it.
    assert!(
        (vec3::dot(&n, &con.origin) + plane.n0.clone()).is_zero(),
        "origin off the plane"
    );
    assert!(
        vec3::dot(&n, &con.e1).is_zero() && vec3::dot(&n, &con.e2).is_zero(),
        "frame not in the plane"
    );
    assert!(
        vec3::cross(&con.e1, &con.e2).iter().any(|x| !x.is_zero()),
        "frame vectors dependent"
    );
    // The conic is the restriction of the quadric.
    let samples = [(0i64, 1i64), (1, 1), (-2, 3), (5, 2)];
    for (a, b) in samples {
        for (cn, cd) in samples {
            let (u, v) = (Q::from_ratio(a, b), Q::from_ratio(cn, cd));
            assert_eq!(
                conic_at(&con, &u, &v),
                q.eval(&frame_point(&con, &u, &v)),
                "conic is not the section"
            );
        }
    }
    let (e1e1, e2e2) = (vec3::dot(&con.e1, &con.e1), vec3::dot(&con.e2, &con.e2));
    let mut met = false;
    for (l, _, _) in &lines {
        if plane.contains_line(l) {
            assert!(
                matches!(
                    con.kind,
                    ConicKind::CrossingLines
                        | ConicKind::ParallelLines
                        | ConicKind::OneLine
                        | ConicKind::WholePlane
                ),
                "a line in the plane but the conic is {:?}",
                con.kind
            );
            met = true;
            continue;
        }
        let Some(x) = l.meet_plane(&plane).to_affine() else {
            continue;
        };
        met = true;
        let w = vec3::sub(x.coords(), &con.origin);
        let (u, v) = (
            vec3::dot(&w, &con.e1) / e1e1.clone(),
            vec3::dot(&w, &con.e2) / e2e2.clone(),
        );
        assert_eq!(
            &frame_point(&con, &u, &v),
            x.coords(),
            "frame coordinates wrong"
        );
        assert!(
            conic_at(&con, &u, &v).is_zero(),
            "an input line meets the plane off the conic"
        );
    }
    if met {
        assert!(
            !matches!(con.kind, ConicKind::Empty | ConicKind::Point),
            "the section of a ruled quadric has a real point on an input line but is classified {:?}",
            con.kind
        );
    }
});
