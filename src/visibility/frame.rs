//! The six sectors of directions around the eye: the faces of a cube in an integer frame.
//!
//! Directions `d` (relative to the eye) get frame coordinates `f = M d` for a unimodular
//! integer matrix `M`. Sector `(k, s)` (axis `k`, sign `s`) is the closed cone
//! `s·f_k >= |f_i|, |f_j|` with `(i, j) = (k+1, k+2) mod 3`; its chart maps a direction to
//! the square `[-1, 1]²` by `(f_i, f_j) / (s·f_k)`. The six cones cover the sphere and meet
//! only along their boundaries (the *seams*).
//!
//! `M` is the first matrix of a fixed list for which no inserted scene edge lies in a seam
//! plane (`f_a = ±f_b`): then no map edge runs along a seam and labels are continuous across
//! every seam. This is a choice of coordinates, exact and deterministic — the input is never
//! moved.

use crate::kernel::vec3;
use crate::num::{div_decided, ExactRing, RationalBackend, Ring, Sign, Q};

/// A sector of directions: the cone over one face of the frame's cube.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SectorId {
    /// The dominant frame axis (0, 1, 2).
    pub axis: usize,
    /// `true` for the positive side of the axis.
    pub positive: bool,
}

impl SectorId {
    /// All six sectors in a fixed order (+x, -x, +y, -y, +z, -z of the frame).
    pub const ALL: [SectorId; 6] = [
        SectorId {
            axis: 0,
            positive: true,
        },
        SectorId {
            axis: 0,
            positive: false,
        },
        SectorId {
            axis: 1,
            positive: true,
        },
        SectorId {
            axis: 1,
            positive: false,
        },
        SectorId {
            axis: 2,
            positive: true,
        },
        SectorId {
            axis: 2,
            positive: false,
        },
    ];
    /// The index of this sector in [`SectorId::ALL`].
    pub fn index(self) -> usize {
        2 * self.axis + usize::from(!self.positive)
    }
    /// The chart's two in-plane frame axes `(i, j)`.
    pub fn plane_axes(self) -> (usize, usize) {
        ((self.axis + 1) % 3, (self.axis + 2) % 3)
    }
    fn sign(self) -> Q {
        Q::from_i64_exact(if self.positive { 1 } else { -1 })
    }
}

/// The integer frame `M` (rows: a scaled exact rotation) and `adj(M)·sign(det M)`, a positive
/// multiple of its inverse — directions need no more.
#[derive(Clone, Debug)]
pub struct Frame {
    m: [[i64; 3]; 3],
    inv: [[i64; 3]; 3],
    /// Position of `M` in the candidate list (0 = identity).
    pub index: usize,
}

/// Pythagorean triples `(a, b, c)`, `a² + b² = c²`, of small angles first: rotation by the
/// angle with cosine `b/c` and sine `a/c`, scaled by `c` to an integer matrix.
const TRIPLES: [(i64, i64, i64); 8] = [
    (11, 60, 61),
    (9, 40, 41),
    (7, 24, 25),
    (5, 12, 13),
    (8, 15, 17),
    (20, 21, 29),
    (3, 4, 5),
    (13, 84, 85),
];

/// Rotation about `axis` by triple `t` with sign `s`, scaled by the hypotenuse.
fn rotation(axis: usize, t: (i64, i64, i64), s: i64) -> [[i64; 3]; 3] {
    let (sn, cs, h) = (s * t.0, t.1, t.2);
    let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
    let mut m = [[0; 3]; 3];
    m[axis][axis] = h;
    m[i][i] = cs;
    m[j][j] = cs;
    m[i][j] = -sn;
    m[j][i] = sn;
    m
}

/// Candidate `k`: the identity first, then compositions of small exact rotations about the
/// three axes (`k` read in base 17: 0 = no rotation, else one of 8 triples with a sign).
fn candidate(k: usize) -> [[i64; 3]; 3] {
    let mut m = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
    let mut r = k;
    for axis in [2, 0, 1] {
        let d = r % 17;
        r /= 17;
        if d > 0 {
            let t = TRIPLES[(d - 1) / 2];
            let s = if d % 2 == 1 { 1 } else { -1 };
            m = mul(&rotation(axis, t, s), &m);
        }
    }
    m
}

/// How many candidate frames [`Frame::candidates`] yields.
pub const MAX_FRAMES: usize = 17 * 17 * 17;

fn mul(a: &[[i64; 3]; 3], b: &[[i64; 3]; 3]) -> [[i64; 3]; 3] {
    let mut c = [[0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            c[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

impl Frame {
    /// The candidate frames, in the order they are tried.
    pub fn candidates() -> impl Iterator<Item = Frame> {
        (0..MAX_FRAMES).map(|index| {
            let m = candidate(index);
            Frame {
                m,
                inv: adjugate_signed(&m),
                index,
            }
        })
    }
    /// Frame coordinates `M d`.
    pub fn to_frame(&self, d: &[Q; 3]) -> [Q; 3] {
        apply(&self.m, d)
    }
    /// World direction of frame coordinates `f`: a positive multiple of `M⁻¹ f`.
    pub fn to_world(&self, f: &[Q; 3]) -> [Q; 3] {
        apply(&self.inv, f)
    }
    /// The normals (world coordinates, integer) of the six seam planes `f_a ± f_b = 0`.
    pub fn seam_normals(&self) -> [[i64; 3]; 6] {
        let mut out = [[0; 3]; 6];
        let mut k = 0;
        for (a, b) in [(0, 1), (0, 2), (1, 2)] {
            for s in [1, -1] {
                out[k] = [0, 1, 2].map(|c| self.m[a][c] + s * self.m[b][c]);
                k += 1;
            }
        }
        out
    }
    /// Whether the direction segment `d0 d1` (relative to the eye) lies in a seam plane.
    pub fn in_seam_plane(&self, d0: &[Q; 3], d1: &[Q; 3]) -> bool {
        let (f0, f1) = (self.to_frame(d0), self.to_frame(d1));
        for (a, b) in [(0, 1), (0, 2), (1, 2)] {
            for plus in [true, false] {
                let on = |f: &[Q; 3]| {
                    let v = if plus {
                        f[a].clone() + f[b].clone()
                    } else {
                        f[a].clone() - f[b].clone()
                    };
                    v.is_zero()
                };
                if on(&f0) && on(&f1) {
                    return true;
                }
            }
        }
        false
    }
    /// The part of the direction segment `d0 → d1` inside sector `s`, as chart points, or
    /// `None` when it meets the sector in at most one point. The segment must not pass through
    /// the eye.
    pub fn clip(&self, s: SectorId, d0: &[Q; 3], d1: &[Q; 3]) -> Option<[[Q; 2]; 2]> {
        let (f0, f1) = (self.to_frame(d0), self.to_frame(d1));
        let (i, j) = s.plane_axes();
        let sg = s.sign();
        // Constraints g(t) = g0 + t (g1 - g0) >= 0 for g = z - x, z + x, z - y, z + y.
        let z0 = sg.clone() * f0[s.axis].clone();
        let z1 = sg.clone() * f1[s.axis].clone();
        let mut lo = Q::zero();
        let mut hi = Q::from_i64_exact(1);
        for (c, plus) in [(i, false), (i, true), (j, false), (j, true)] {
            let g = |z: &Q, f: &[Q; 3]| {
                if plus {
                    z.clone() + f[c].clone()
                } else {
                    z.clone() - f[c].clone()
                }
            };
            let g0 = g(&z0, &f0);
            let g1 = g(&z1, &f1);
            let dg = g1.clone() - g0.clone();
            match dg.exact_sign() {
                Sign::Zero => {
                    if g0.exact_sign() == Sign::Negative {
                        return None;
                    }
                }
                Sign::Positive => {
                    // t >= -g0 / dg
                    let t = -g0 / dg;
                    if t > lo {
                        lo = t;
                    }
                }
                Sign::Negative => {
                    let t = -g0 / dg;
                    if t < hi {
                        hi = t;
                    }
                }
            }
            if lo >= hi {
                return None;
            }
        }
        let at = |t: &Q| -> [Q; 3] {
            [0, 1, 2].map(|k| f0[k].clone() + t.clone() * (f1[k].clone() - f0[k].clone()))
        };
        let chart = |f: [Q; 3]| -> [Q; 2] {
            let z = sg.clone() * f[s.axis].clone();
            [
                div_decided(f[i].clone(), z.clone()),
                div_decided(f[j].clone(), z),
            ]
        };
        Some([chart(at(&lo)), chart(at(&hi))])
    }
    /// The frame coordinates of a chart point of sector `s` (a point of the cube's surface).
    pub fn cube_point(&self, s: SectorId, p: &[Q; 2]) -> [Q; 3] {
        let (i, j) = s.plane_axes();
        let mut f = [Q::zero(), Q::zero(), Q::zero()];
        f[i] = p[0].clone();
        f[j] = p[1].clone();
        f[s.axis] = s.sign();
        f
    }
    /// The world direction of a chart point.
    pub fn direction(&self, s: SectorId, p: &[Q; 2]) -> [Q; 3] {
        self.to_world(&self.cube_point(s, p))
    }
    /// The sign relating chart orientation to world orientation: for chart points `a, b, c`,
    /// `sign det(dir a, dir b, dir c) = orientation_sign(s) · orient2d(a, b, c)`.
    pub fn orientation_sign(&self, s: SectorId) -> Sign {
        let det = vec3::det3(
            &self.m[0].map(Q::from_i64_exact),
            &self.m[1].map(Q::from_i64_exact),
            &self.m[2].map(Q::from_i64_exact),
        );
        let d = det.exact_sign();
        if s.positive {
            d
        } else {
            d.flip()
        }
    }
}

/// `adj(m) · sign(det m)`.
fn adjugate_signed(m: &[[i64; 3]; 3]) -> [[i64; 3]; 3] {
    let mut a = [[0i64; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let (r0, r1) = ((j + 1) % 3, (j + 2) % 3);
            let (c0, c1) = ((i + 1) % 3, (i + 2) % 3);
            a[i][j] = m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0];
        }
    }
    let det: i64 = (0..3).map(|k| m[0][k] * a[k][0]).sum();
    if det < 0 {
        a = a.map(|row| row.map(|v| -v));
    }
    a
}

fn apply(m: &[[i64; 3]; 3], d: &[Q; 3]) -> [Q; 3] {
    [0, 1, 2].map(|r| {
        let mut acc = Q::zero();
        for c in 0..3 {
            if m[r][c] != 0 {
                acc += Q::from_i64_exact(m[r][c]) * d[c].clone();
            }
        }
        acc
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_invert_up_to_a_positive_scale() {
        for f in Frame::candidates().step_by(37) {
            let p = mul(&f.m, &f.inv);
            let d = p[0][0];
            assert!(d > 0, "frame {}", f.index);
            assert_eq!(p, [[d, 0, 0], [0, d, 0], [0, 0, d]], "frame {}", f.index);
        }
    }

    #[test]
    fn every_direction_is_in_some_sector_chart() {
        let f = Frame::candidates().nth(3).unwrap();
        let q = |v: i64| Q::from_i64_exact(v);
        for d in [[1, 2, 3], [-4, 1, 0], [0, 0, -1], [5, -5, 5]] {
            let d0 = d.map(q);
            let covered = SectorId::ALL.iter().any(|&s| {
                // A tiny segment around d: d itself and d + (1/1000, 0, 0).
                let d1 = [
                    d0[0].clone() + Q::from_ratio(1, 1000),
                    d0[1].clone(),
                    d0[2].clone(),
                ];
                f.clip(s, &d0, &d1).is_some() || f.clip(s, &d1, &d0).is_some()
            });
            assert!(covered, "{d:?}");
        }
    }

    #[test]
    fn chart_round_trip() {
        let f = Frame::candidates().nth(5).unwrap();
        let q = |v: i64| Q::from_i64_exact(v);
        let d0 = [q(1), q(1), q(9)];
        let d1 = [q(-1), q(2), q(8)];
        for s in SectorId::ALL {
            if let Some([a, b]) = f.clip(s, &d0, &d1) {
                for p in [a, b] {
                    let d = f.direction(s, &p);
                    // d is parallel to a point of the segment d0 d1: det(d, d0, d1) = 0.
                    assert!(vec3::det3(&d, &d0, &d1).is_zero());
                }
            }
        }
    }
}
