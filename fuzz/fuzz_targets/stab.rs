//! Fuzzes `penumbra stab`: arbitrary bytes as input text must never panic; small lattice
//! configurations built from the bytes (dense in degeneracies) must give transversals that
//! meet all four inputs exactly, as affine lines, within the segments' extents.
#![no_main]

use libfuzzer_sys::fuzz_target;
use penumbra::io::stab_json::run_stab;
use penumbra::kernel::{
    meets_flat, meets_segment, stab_flats, stab_segments, Flat, Line, Point3, Segment,
    SegmentTransversals, Transversals,
};
use penumbra::num::Q;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = run_stab::<Q>(text);
    }
    if data.len() < 25 {
        return;
    }
    // 24 coordinates in -3..=3 (a small lattice: collinear, coplanar, concurrent by the dozen)
    let c: Vec<i64> = data[1..25].iter().map(|b| (*b % 7) as i64 - 3).collect();
    let pt = |i: usize| Point3::<Q>::from_i64(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
    if data[0] % 2 == 0 {
        let mut flats = Vec::new();
        for k in 0..4 {
            match Line::through(&pt(2 * k), &pt(2 * k + 1)) {
                Some(l) => flats.push(Flat::Line(l)),
                None => return,
            }
        }
        let t = stab_flats(&flats).expect("no internal error on lattice input");
        if let Transversals::Finite(ls) = t {
            assert!(
                ls.len() <= 2,
                "more than two isolated transversals of four lines"
            );
            for l in &ls {
                assert!(!l.is_at_infinity());
                for f in &flats {
                    assert!(meets_flat(l, f), "transversal misses an input");
                }
            }
        }
    } else {
        let segs: Vec<Segment<Q>> = (0..4)
            .map(|k| Segment {
                p: pt(2 * k),
                q: pt(2 * k + 1),
            })
            .collect();
        let t = stab_segments(&segs).expect("no internal error on lattice input");
        if let SegmentTransversals::Finite(ls) = t {
            for l in &ls {
                for s in &segs {
                    assert!(meets_segment(l, s), "transversal misses a segment");
                }
            }
        }
    }
});
