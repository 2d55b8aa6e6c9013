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

use crate::kernel::Point2;
use crate::num::{div_decided, ExactRing, Interval, RationalBackend, Ring, Sign, Q};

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
        in_seam_plane_frame(
            &FramePoint::new(self.to_frame(d0)),
            &FramePoint::new(self.to_frame(d1)),
        )
    }
    /// The part of the direction segment `d0 → d1` inside sector `s`, as chart points, or
    /// `None` when it meets the sector in at most one point. The segment must not pass through
    /// the eye.
    pub fn clip(&self, s: SectorId, d0: &[Q; 3], d1: &[Q; 3]) -> Option<[[Q; 2]; 2]> {
        clip_frame(
            s,
            &FramePoint::new(self.to_frame(d0)),
            &FramePoint::new(self.to_frame(d1)),
        )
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
    /// An enclosure of [`Frame::cube_point`] from an enclosure of the chart point.
    pub fn cube_enclosure(&self, s: SectorId, p: &[Interval; 2]) -> [Interval; 3] {
        let (i, j) = s.plane_axes();
        let mut f = [Interval::ZERO; 3];
        f[i] = p[0];
        f[j] = p[1];
        f[s.axis] = if s.positive {
            Interval::ONE
        } else {
            -Interval::ONE
        };
        f
    }
    /// The world direction of a chart point.
    pub fn direction(&self, s: SectorId, p: &[Q; 2]) -> [Q; 3] {
        self.to_world(&self.cube_point(s, p))
    }
    /// An enclosure of [`Frame::direction`] from an enclosure of the chart point (the
    /// matrix's integer entries are exact doubles).
    pub fn direction_enclosure(&self, s: SectorId, p: &[Interval; 2]) -> [Interval; 3] {
        let f = self.cube_enclosure(s, p);
        [0, 1, 2].map(|r| {
            (0..3)
                .filter(|&c| self.inv[r][c] != 0)
                .fold(Interval::ZERO, |acc, c| {
                    acc + Interval::from_i64(self.inv[r][c]) * f[c]
                })
        })
    }
    /// The sign relating chart orientation to world orientation: for chart points `a, b, c`,
    /// `sign det(dir a, dir b, dir c) = orientation_sign(s) · orient2d(a, b, c)`.
    pub fn orientation_sign(&self, s: SectorId) -> Sign {
        // det M by cofactors in i128: M's entries are products of at most three rotation
        // entries (each at most 85), so every triple product is below 2^70.
        let m = &self.m;
        let det: i128 = (0..3)
            .map(|k| {
                let (a, b) = ((k + 1) % 3, (k + 2) % 3);
                i128::from(m[0][k])
                    * (i128::from(m[1][a]) * i128::from(m[2][b])
                        - i128::from(m[1][b]) * i128::from(m[2][a]))
            })
            .sum();
        let d = Sign::of_i32(det.signum() as i32);
        if s.positive {
            d
        } else {
            d.flip()
        }
    }
}

/// A direction in frame coordinates with what the sectors' half-spaces and the seam planes
/// compare: for each pair of axes `(a, b)` in `(0, 1), (0, 2), (1, 2)`, the signs of the
/// difference `f_a − f_b` and the sum `f_a + f_b` (by comparing `f_a` with `±f_b`; the values
/// are formed only where a segment crosses the plane). Computed once per scene vertex, for
/// all six sectors.
#[derive(Clone, Debug)]
pub(crate) struct FramePoint {
    /// The frame coordinates `M d`.
    pub(crate) f: [Q; 3],
    /// The signs of `[f_a − f_b, f_a + f_b]` per pair.
    sign: [[Sign; 2]; 3],
    /// Its chart point in each sector where it is a clipped segment's end, formed on first
    /// use: a scene vertex ends every edge through it.
    charts: [std::sync::OnceLock<Point2<Q>>; 6],
}

const PAIRS: [(usize, usize); 3] = [(0, 1), (0, 2), (1, 2)];

impl FramePoint {
    /// The frame point of frame coordinates `f`.
    pub(crate) fn new(f: [Q; 3]) -> FramePoint {
        let of = |o: std::cmp::Ordering| Sign::of_i32(o as i32);
        let sign = PAIRS.map(|(a, b)| [of(f[a].cmp(&f[b])), of(f[a].cmp(&-f[b].clone()))]);
        FramePoint {
            f,
            sign,
            charts: Default::default(),
        }
    }
    /// `f_a − f_b` (`w = 0`) or `f_a + f_b` (`w = 1`) of pair `pair`.
    fn pm(&self, pair: usize, w: usize) -> Q {
        let (a, b) = PAIRS[pair];
        if w == 0 {
            self.f[a].clone() - &self.f[b]
        } else {
            self.f[a].clone() + &self.f[b]
        }
    }
}

/// The value of the sector constraint `s·f_k + ε·f_c >= 0` as `σ·v` with `v` one of the
/// stored differences or sums: `(pair, 0 = difference | 1 = sum, σ)`.
fn constraint(k: usize, positive: bool, c: usize, plus: bool) -> (usize, usize, bool) {
    // s·f_k + ε·f_c = s·(f_k + sε·f_c)
    let s_eps = positive == plus;
    let pair = PAIRS
        .iter()
        .position(|&(a, b)| (a, b) == (k.min(c), k.max(c)))
        .expect("distinct axes");
    if s_eps {
        (pair, 1, positive)
    } else {
        // f_k − f_c is the stored difference when k < c, its negation otherwise
        (pair, 0, positive == (k < c))
    }
}

/// [`Frame::in_seam_plane`] on frame points: both ends on one plane `f_a = ±f_b`.
pub(crate) fn in_seam_plane_frame(p0: &FramePoint, p1: &FramePoint) -> bool {
    (0..3).any(|pair| {
        (0..2).any(|w| p0.sign[pair][w] == Sign::Zero && p1.sign[pair][w] == Sign::Zero)
    })
}

/// [`Frame::clip`] on frame points (computed once per vertex for all six sectors).
///
/// The sector is four half-spaces `g = s·f_k ± f_c >= 0`, each linear along the segment and
/// each a signed stored sum or difference of the ends ([`FramePoint`]): a constraint negative
/// at both ends rejects the segment, one non-negative at both ends holds throughout, and only
/// a sign change costs a division (the parameter `t = v0 / (v0 − v1)` of the crossing, the
/// same for `g = ±v`).
pub(crate) fn clip_frame(s: SectorId, p0: &FramePoint, p1: &FramePoint) -> Option<[[Q; 2]; 2]> {
    clip_frame_points(s, p0, p1).map(|ends| ends.map(|p| p.coords().clone()))
}

/// [`clip_frame`] as chart points; an end that is one of the frame points (not clipped) is
/// that point's chart point in `s`, formed once for all the segments ending there.
pub(crate) fn clip_frame_points(
    s: SectorId,
    p0: &FramePoint,
    p1: &FramePoint,
) -> Option<[Point2<Q>; 2]> {
    let (i, j) = s.plane_axes();
    let mut crossings: Vec<(Q, Q, bool)> = Vec::new();
    for (c, plus) in [(i, false), (i, true), (j, false), (j, true)] {
        let (pair, w, sigma) = constraint(s.axis, s.positive, c, plus);
        let sg = |p: &FramePoint| {
            let v = p.sign[pair][w];
            if sigma {
                v
            } else {
                v.flip()
            }
        };
        let neg0 = sg(p0) == Sign::Negative;
        let neg1 = sg(p1) == Sign::Negative;
        match (neg0, neg1) {
            (true, true) => return None,
            (false, false) => {}
            _ => crossings.push((p0.pm(pair, w), p1.pm(pair, w), neg0)),
        }
    }
    // The parameter interval [lo, hi] (None: the segment's own end, 0 or 1).
    let mut lo: Option<Q> = None;
    let mut hi: Option<Q> = None;
    for (v0, v1, entering) in crossings {
        // entering: g0 < 0 <= g1, so t >= t*; else g0 >= 0 > g1, t <= t*
        let t = v0.clone() / (v0 - v1);
        if entering {
            if lo.as_ref().is_none_or(|l| t > *l) {
                lo = Some(t);
            }
        } else if hi.as_ref().is_none_or(|h| t < *h) {
            hi = Some(t);
        }
    }
    if let (Some(l), Some(h)) = (&lo, &hi) {
        if l >= h {
            return None;
        }
    }
    // t* = 1 when entering (g1 = 0) or 0 when leaving (g0 = 0): one point only.
    let one = Q::from_i64_exact(1);
    if lo.as_ref().is_some_and(|l| *l >= one) || hi.as_ref().is_some_and(|h| h.is_zero()) {
        return None;
    }
    let (f0, f1) = (&p0.f, &p1.f);
    let signed = |v: &Q| if s.positive { v.clone() } else { -v.clone() };
    let chart = |f: &[Q; 3]| -> Point2<Q> {
        let z = signed(&f[s.axis]);
        Point2::new([
            div_decided(f[i].clone(), z.clone()),
            div_decided(f[j].clone(), z),
        ])
    };
    let at = |t: &Option<Q>, end: &FramePoint| -> Point2<Q> {
        match t {
            None => end.charts[s.index()].get_or_init(|| chart(&end.f)).clone(),
            Some(t) => {
                chart(&[0, 1, 2].map(|k| f0[k].clone() + t.clone() * (f1[k].clone() - &f0[k])))
            }
        }
    };
    Some([at(&lo, p0), at(&hi, p1)])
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
    m.each_ref().map(|row| Q::int_combination3(row, d))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::vec3;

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
    fn orientation_sign_is_the_exact_determinant_sign() {
        // Oracle: det M over the rationals, for every candidate frame.
        for f in Frame::candidates() {
            let rows = f.m.map(|r| r.map(Q::from_i64_exact));
            let det = vec3::det3(&rows[0], &rows[1], &rows[2]).exact_sign();
            assert_ne!(det, Sign::Zero);
            assert_eq!(
                f.orientation_sign(SectorId::ALL[0]),
                det,
                "frame {}",
                f.index
            );
            assert_eq!(f.orientation_sign(SectorId::ALL[1]), det.flip());
        }
    }

    /// Oracle by sampling: along a direction segment, the samples `t = k/16` inside sector `s`
    /// (its inequalities `s·f_k >= |f_i|, |f_j|` checked directly) are exactly those whose
    /// chart point lies on the clipped chart segment. Segments from small integer directions,
    /// many on seam planes (`f_a = ±f_b`) or ending on them, in the identity frame and a
    /// rotated one.
    #[test]
    fn clipping_agrees_with_sampled_sector_membership() {
        let q = |v: i64| Q::from_i64_exact(v);
        let dirs: Vec<[Q; 3]> = [
            [1, 1, 1],
            [1, -1, 2],
            [2, 1, -1],
            [-1, -1, 1],
            [0, 1, 1],
            [3, 0, -1],
            [1, 2, 3],
            [-2, 2, 1],
            [0, 0, 1],
            [1, -3, -3],
        ]
        .iter()
        .map(|d| d.map(q))
        .collect();
        let frames: Vec<Frame> = Frame::candidates().take(4).step_by(3).collect();
        let mut inside_some = 0;
        for f in &frames {
            for d0 in &dirs {
                for d1 in &dirs {
                    if vec3::cross(d0, d1).iter().all(|c| c.is_zero()) {
                        continue; // parallel: the segment would pass through the eye or be a point
                    }
                    for s in SectorId::ALL {
                        let (i, j) = s.plane_axes();
                        let clip = f.clip(s, d0, d1);
                        // sample k: its frame point g and s·g_axis
                        let sample = |k: i64| -> ([Q; 3], Q) {
                            let t = Q::from_ratio(k, 16);
                            let d = [0, 1, 2]
                                .map(|c| d0[c].clone() + t.clone() * (d1[c].clone() - &d0[c]));
                            let g = f.to_frame(&d);
                            let z = if s.positive {
                                g[s.axis].clone()
                            } else {
                                -g[s.axis].clone()
                            };
                            (g, z)
                        };
                        let samples: Vec<([Q; 3], Q)> = (0..=16).map(sample).collect();
                        let inside: Vec<bool> = samples
                            .iter()
                            .map(|(g, z)| *z >= g[i].clone().abs() && *z >= g[j].clone().abs())
                            .collect();
                        let n_inside = inside.iter().filter(|&&x| x).count();
                        let Some([a, b]) = &clip else {
                            // at most one point of the segment in the sector: one sample at most
                            assert!(n_inside <= 1, "frame {} {s:?} {d0:?} {d1:?}", f.index);
                            continue;
                        };
                        inside_some += n_inside;
                        for ((g, z), inside) in samples.iter().zip(inside) {
                            // a sample's chart point (where its ray meets the chart's plane, if
                            // ahead) is on the clipped segment iff the sample is in the sector
                            let on_clip = z.exact_sign() == Sign::Positive && {
                                let c = [g[i].clone() / z, g[j].clone() / z];
                                let cross = (b[0].clone() - &a[0]) * (c[1].clone() - &a[1])
                                    - (b[1].clone() - &a[1]) * (c[0].clone() - &a[0]);
                                cross.is_zero()
                                    && (0..2).all(|m| {
                                        let (lo, hi) = if a[m] <= b[m] {
                                            (&a[m], &b[m])
                                        } else {
                                            (&b[m], &a[m])
                                        };
                                        *lo <= c[m] && c[m] <= *hi
                                    })
                            };
                            assert_eq!(
                                inside, on_clip,
                                "frame {} {s:?} {d0:?} {d1:?} {g:?}",
                                f.index
                            );
                        }
                    }
                }
            }
        }
        assert!(inside_some > 1000, "{inside_some}");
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
