//! Untimed correctness checks on exactly the inputs of `benches/kernel.rs`: the filtered
//! `orient3d` and `stab_count` equal the exact answers (both backends), and `robust::orient3d`
//! (negated: its sign convention is the opposite of ours) equals the exact sign on the random
//! and near-degenerate inputs.

use crate::common::kernel_inputs::*;
use penumbra::kernel::{
    orient3d, orient3d_exact, orient3d_f64, stab_count, stab_count_exact, Point3,
};
use penumbra::num::{NumQ, RationalBackend, Sign, Q};

fn pts<R: RationalBackend>(q: &Quad) -> [Point3<R>; 4] {
    q.map(|p| Point3::from_f64(p[0], p[1], p[2]).unwrap())
}

fn robust_sign(q: &Quad) -> Sign {
    let c = |p: [f64; 3]| robust::Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    };
    let v = -robust::orient3d(c(q[0]), c(q[1]), c(q[2]), c(q[3]));
    if v > 0.0 {
        Sign::Positive
    } else if v < 0.0 {
        Sign::Negative
    } else {
        Sign::Zero
    }
}

/// Returns (number of nonzero exact signs, number of f64 errors).
fn check_orient(data: &[Quad], robust_too: bool) -> (usize, usize) {
    let mut nonzero = 0;
    let mut f64_wrong = 0;
    for q in data {
        let [a, b, c, d] = pts::<Q>(q);
        let exact = orient3d_exact(&a, &b, &c, &d);
        assert_eq!(
            orient3d(&a, &b, &c, &d),
            exact,
            "filtered orient3d wrong on {q:?}"
        );
        let [a, b, c, d] = pts::<NumQ>(q);
        assert_eq!(
            orient3d_exact(&a, &b, &c, &d),
            exact,
            "backends disagree on {q:?}"
        );
        assert_eq!(orient3d(&a, &b, &c, &d), exact);
        if robust_too {
            assert_eq!(robust_sign(q), exact, "robust (negated) wrong on {q:?}");
        }
        nonzero += (exact != Sign::Zero) as usize;
        f64_wrong += (orient3d_f64(q[0], q[1], q[2], q[3]) != exact) as usize;
    }
    (nonzero, f64_wrong)
}

#[test]
fn orient3d_random() {
    let (nz, _) = check_orient(&orient_random(1000, 1), true);
    assert_eq!(nz, 1000);
}

#[test]
fn orient3d_near_degenerate() {
    let (nz, wrong) = check_orient(&orient_near_degenerate(1000, 2), true);
    eprintln!("near-degenerate orient3d: {nz}/1000 nonzero, plain f64 wrong on {wrong}");
    assert!(nz > 900);
}

#[test]
fn orient3d_degenerate() {
    let data = orient_degenerate(1000, 3);
    let (nz, wrong) = check_orient(&data, false);
    assert_eq!(nz, 0);
    // robust is exact too; reported, not required
    let rb = data.iter().filter(|q| robust_sign(q) == Sign::Zero).count();
    eprintln!("degenerate orient3d: plain f64 wrong on {wrong}/1000, robust zero on {rb}/1000");
}

#[test]
fn robust_sign_convention() {
    let q: Quad = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ];
    let [a, b, c, d] = pts::<Q>(&q);
    assert_eq!(orient3d(&a, &b, &c, &d), Sign::Positive);
    let cc = |p: [f64; 3]| robust::Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    };
    assert!(robust::orient3d(cc(q[0]), cc(q[1]), cc(q[2]), cc(q[3])) < 0.0);
}

fn check_stab(data: &[Lines4]) {
    for l in data {
        let p: [[Point3<Q>; 2]; 4] =
            l.map(|pq| pq.map(|p| Point3::from_f64(p[0], p[1], p[2]).unwrap()));
        let e = stab_count_exact(&p);
        assert_eq!(stab_count(&p), e, "filtered stab_count wrong on {l:?}");
        let pn: [[Point3<NumQ>; 2]; 4] =
            l.map(|pq| pq.map(|p| Point3::from_f64(p[0], p[1], p[2]).unwrap()));
        assert_eq!(stab_count_exact(&pn), e, "backends disagree on {l:?}");
    }
}

#[test]
fn stab_bench_inputs() {
    check_stab(&lines_random(100, 1000, 1));
    check_stab(&lines_near_degenerate(100, STAB_BENCH_KINDS, 2));
    check_stab(&lines_degenerate(100, STAB_BENCH_KINDS, 3));
}
