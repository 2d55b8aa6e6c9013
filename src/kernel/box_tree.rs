//! Certified spatial filtering: a bounding-volume tree over f64 boxes that enclose exact
//! objects, and one-parameter families of planes tested against boxes in interval arithmetic.
//!
//! Every box is an enclosure ([`Interval`] per axis: outward-rounded bounds of exact
//! rational or algebraic coordinates), and every test answers "certainly misses" only when
//! the interval evaluation proves it; otherwise the object is kept. A query therefore returns
//! a superset of the objects that meet what is asked: the exact tests that follow decide, and
//! filtering changes no result (`visibility::reach`, `visibility::sweep`).

use crate::kernel::vec3::{cross, dot, sub};
use crate::num::{Interval, Ring, Sign};

/// An axis-aligned box: one closed interval per axis.
pub type Box3 = [Interval; 3];

/// The smallest box holding every point of `pts` (each an enclosure).
///
/// ```
/// use penumbra::kernel::box_tree::{enclosing_box, Box3};
/// use penumbra::num::Interval;
/// let p = |x: f64, y: f64, z: f64| [x, y, z].map(Interval::point);
/// let b: Box3 = enclosing_box(&[p(1.0, 5.0, 0.0), p(-2.0, 3.0, 4.0)]);
/// assert_eq!((b[0].lo(), b[0].hi(), b[1].lo(), b[2].hi()), (-2.0, 1.0, 3.0, 4.0));
/// ```
pub fn enclosing_box(pts: &[[Interval; 3]]) -> Box3 {
    let mut out = pts[0];
    for p in &pts[1..] {
        for k in 0..3 {
            out[k] = Interval::new(out[k].lo().min(p[k].lo()), out[k].hi().max(p[k].hi()));
        }
    }
    out
}

/// Whether two boxes may share a point (closed boxes; `false` is proven).
pub fn boxes_meet(a: &Box3, b: &Box3) -> bool {
    (0..3).all(|k| a[k].lo() <= b[k].hi() && b[k].lo() <= a[k].hi())
}

/// Whether the segment `p0 p1` (enclosures of its ends) may meet the closed box `b`
/// (`false` is proven): the segment's parameter range inside each slab of the box, bounded
/// outwards in interval arithmetic, and the ranges' intersection with `[0, 1]`.
///
/// ```
/// use penumbra::kernel::box_tree::segment_meets_box;
/// use penumbra::num::Interval;
/// let p = |x: f64, y: f64, z: f64| [x, y, z].map(Interval::point);
/// let unit = [Interval::new(0.0, 1.0); 3];
/// assert!(segment_meets_box(&p(-1.0, 0.5, 0.5), &p(2.0, 0.5, 0.5), &unit));
/// // the segment passes beside the box, though its own box overlaps it
/// assert!(!segment_meets_box(&p(-1.0, 0.0, 0.5), &p(0.0, 2.0, 0.5), &unit));
/// ```
pub fn segment_meets_box(p0: &[Interval; 3], p1: &[Interval; 3], b: &Box3) -> bool {
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for k in 0..3 {
        let d = p1[k] - p0[k];
        match d.inv() {
            Some(inv) => {
                // where the coordinate crosses the slab's two planes
                let x = (Interval::point(b[k].lo()) - p0[k]) * inv;
                let y = (Interval::point(b[k].hi()) - p0[k]) * inv;
                lo = lo.max(x.lo().min(y.lo()));
                hi = hi.min(x.hi().max(y.hi()));
            }
            None => {
                // the coordinate may stay put: it ranges within the ends' hull
                let (c_lo, c_hi) = (p0[k].lo().min(p1[k].lo()), p0[k].hi().max(p1[k].hi()));
                if c_hi < b[k].lo() || b[k].hi() < c_lo {
                    return false;
                }
            }
        }
        if lo > hi || lo.is_nan() || hi.is_nan() {
            return lo.is_nan() || hi.is_nan();
        }
    }
    true
}

/// The eight corners of a box, as point enclosures.
pub fn corners(b: &Box3) -> [[Interval; 3]; 8] {
    std::array::from_fn(|i| {
        std::array::from_fn(|k| {
            let v = if i >> k & 1 == 0 {
                b[k].lo()
            } else {
                b[k].hi()
            };
            Interval::point(v)
        })
    })
}

/// The planes `f_s(x) = (n0 + s n1) · x + (c0 + s c1) = 0` for `s` in an interval: a single
/// plane (`n1 = 0`, `c1 = 0`) or the pencil of planes through a fixed line and a point moving
/// along a segment ([`PlaneFamily::pencil`]). Coefficients are enclosures of exact ones.
#[derive(Clone, Copy, Debug)]
pub struct PlaneFamily {
    n0: [Interval; 3],
    c0: Interval,
    n1: [Interval; 3],
    c1: Interval,
}

impl PlaneFamily {
    /// The plane through `p` with normal `n`.
    pub fn plane(p: &[Interval; 3], n: &[Interval; 3]) -> PlaneFamily {
        let z = Interval::point(0.0);
        PlaneFamily {
            n0: *n,
            c0: -dot(n, p),
            n1: [z; 3],
            c1: z,
        }
    }

    /// The planes through the line `p + λ w` and the moving point `a + s u`: normal
    /// `w × (a + s u − p)`, linear in `s`. Where the moving point lies on the line the plane
    /// degenerates (all of space: it meets everything, as the test below agrees).
    ///
    /// ```
    /// use penumbra::kernel::box_tree::PlaneFamily;
    /// use penumbra::num::Interval;
    /// let p = |x: f64, y: f64, z: f64| [x, y, z].map(Interval::point);
    /// // planes through the z axis and a point moving from (1, 0, 0) to (1, 1, 0)
    /// let f = PlaneFamily::pencil(&p(0.0, 0.0, 0.0), &p(0.0, 0.0, 1.0), &p(1.0, 0.0, 0.0), &p(0.0, 1.0, 0.0));
    /// let s = [Interval::point(0.0), Interval::point(1.0)];
    /// // the planes sweep the angles 0..45° about the z axis (and the opposite wedge)
    /// assert!(!f.misses(&[p(5.0, 1.0, 3.0)], s));
    /// assert!(!f.misses(&[p(-5.0, -1.0, 3.0)], s));
    /// assert!(f.misses(&[p(1.0, 5.0, 3.0), p(1.0, 4.0, -3.0)], s));
    /// ```
    pub fn pencil(
        p: &[Interval; 3],
        w: &[Interval; 3],
        a: &[Interval; 3],
        u: &[Interval; 3],
    ) -> PlaneFamily {
        let n0 = cross(w, &sub(a, p));
        let n1 = cross(w, u);
        PlaneFamily {
            n0,
            c0: -dot(&n0, p),
            n1,
            c1: -dot(&n1, p),
        }
    }

    fn value(&self, x: &[Interval; 3], s: Interval) -> Interval {
        dot(&self.n0, x) + self.c0 + s * (dot(&self.n1, x) + self.c1)
    }

    /// Whether the convex hull of `pts` certainly misses every plane `f_s`, `s ∈ [lo, hi]`
    /// (`s` given by enclosures of the exact bounds). `f_s(x)` is affine in `x` and in `s`,
    /// so the hull misses the whole family exactly when the values at the points and the
    /// two bounds are all of one strict sign: then no plane of the family meets a point,
    /// and a hull on one side of every plane meets none. `true` only when intervals prove
    /// it.
    pub fn misses(&self, pts: &[[Interval; 3]], s: [Interval; 2]) -> bool {
        let mut side: Option<Sign> = None;
        for x in pts {
            for &t in &s {
                match self.value(x, t).sign() {
                    Some(g @ (Sign::Positive | Sign::Negative)) if side.is_none_or(|h| h == g) => {
                        side = Some(g)
                    }
                    _ => return false,
                }
            }
        }
        side.is_some()
    }

    /// [`misses`](Self::misses) for a box: whether every plane `f_s`, `s ∈ [lo, hi]`,
    /// certainly misses the closed box `b`.
    ///
    /// The value at the box is evaluated in intervals once per bound instead of once per
    /// corner: `f_t` is affine in each coordinate separately, so the interval
    /// `Σ (n0 + t n1)_k · b_k + (c0 + t c1)` is, up to rounding, the hull of the values at the
    /// eight corners (its lower bound is the sum of the per-axis minima, which one corner
    /// attains). One strict sign at both bounds is then the corners' test of
    /// [`misses`](Self::misses), with a quarter of the products.
    ///
    /// ```
    /// use penumbra::kernel::box_tree::{corners, PlaneFamily};
    /// use penumbra::num::Interval;
    /// let p = |x: f64, y: f64, z: f64| [x, y, z].map(Interval::point);
    /// // planes through the z axis turning from the x axis by 0..45°
    /// let f = PlaneFamily::pencil(&p(0.0, 0.0, 0.0), &p(0.0, 0.0, 1.0), &p(1.0, 0.0, 0.0), &p(0.0, 1.0, 0.0));
    /// let s = [Interval::point(0.0), Interval::point(1.0)];
    /// let far = [Interval::new(1.0, 2.0), Interval::new(4.0, 5.0), Interval::new(-3.0, 3.0)];
    /// let across = [Interval::new(1.0, 2.0), Interval::new(-1.0, 0.5), Interval::new(-3.0, 3.0)];
    /// assert!(f.misses_box(&far, s) && f.misses(&corners(&far), s));
    /// assert!(!f.misses_box(&across, s) && !f.misses(&corners(&across), s));
    /// ```
    pub fn misses_box(&self, b: &Box3, s: [Interval; 2]) -> bool {
        let mut side: Option<Sign> = None;
        for &t in &s {
            let n: [Interval; 3] = std::array::from_fn(|k| self.n0[k] + t * self.n1[k]);
            let v = n[0] * b[0] + n[1] * b[1] + n[2] * b[2] + (self.c0 + t * self.c1);
            match v.sign() {
                Some(g @ (Sign::Positive | Sign::Negative)) if side.is_none_or(|h| h == g) => {
                    side = Some(g)
                }
                _ => return false,
            }
        }
        side.is_some()
    }
}

#[derive(Clone, Debug)]
enum Node {
    Leaf { start: usize, end: usize },
    Inner { left: usize, right: usize },
}

/// A bounding-volume tree over boxes (items `0..n`), split at the median along the widest
/// axis of the boxes' centres, four items or fewer per leaf. Queries return the items whose
/// boxes, and every enclosing node box, pass a "may meet" test, in increasing order: the same
/// set, in the same order, as testing every box in turn.
///
/// ```
/// use penumbra::kernel::box_tree::{boxes_meet, BoxTree, Box3};
/// use penumbra::num::Interval;
/// let unit = |x: f64| -> Box3 { [Interval::new(x, x + 1.0), Interval::new(0.0, 1.0), Interval::new(0.0, 1.0)] };
/// let tree = BoxTree::new((0..100).map(|i| unit(2.0 * i as f64)).collect());
/// // x from 8.5 to 10.5: the boxes [8, 9] and [10, 11]
/// let q = [Interval::new(8.5, 10.5), Interval::new(0.0, 1.0), Interval::new(0.0, 1.0)];
/// assert_eq!(tree.query(|b| boxes_meet(b, &q)), vec![4, 5]);
/// ```
#[derive(Clone, Debug)]
pub struct BoxTree {
    boxes: Vec<Box3>,
    order: Vec<usize>,
    nodes: Vec<(Box3, Node)>,
}

impl BoxTree {
    /// The tree over `boxes` (item `i` is `boxes[i]`).
    pub fn new(boxes: Vec<Box3>) -> BoxTree {
        let mut order: Vec<usize> = (0..boxes.len()).collect();
        let mut tree = BoxTree {
            boxes,
            order: Vec::new(),
            nodes: Vec::new(),
        };
        if !order.is_empty() {
            let n = order.len();
            tree.build(&mut order, 0, n);
        }
        tree.order = order;
        tree
    }

    /// Number of items.
    pub fn len(&self) -> usize {
        self.boxes.len()
    }

    /// Whether the tree holds no item.
    pub fn is_empty(&self) -> bool {
        self.boxes.is_empty()
    }

    fn build(&mut self, order: &mut [usize], start: usize, end: usize) -> usize {
        let span = &mut order[start..end];
        let pts: Vec<[Interval; 3]> = span
            .iter()
            .flat_map(|&i| {
                let b = &self.boxes[i];
                [
                    [0, 1, 2].map(|k| Interval::point(b[k].lo())),
                    [0, 1, 2].map(|k| Interval::point(b[k].hi())),
                ]
            })
            .collect();
        let bbox = enclosing_box(&pts);
        let id = self.nodes.len();
        if end - start <= 4 {
            self.nodes.push((bbox, Node::Leaf { start, end }));
            return id;
        }
        let centre = |i: usize, k: usize| self.boxes[i][k].lo() / 2.0 + self.boxes[i][k].hi() / 2.0;
        let axis = (0..3)
            .max_by(|&x, &y| {
                let w = |k: usize| bbox[k].hi() - bbox[k].lo();
                w(x).total_cmp(&w(y))
            })
            .unwrap_or(0);
        span.sort_by(|&x, &y| centre(x, axis).total_cmp(&centre(y, axis)).then(x.cmp(&y)));
        self.nodes.push((bbox, Node::Leaf { start, end }));
        let mid = start + (end - start) / 2;
        let left = self.build(order, start, mid);
        let right = self.build(order, mid, end);
        self.nodes[id].1 = Node::Inner { left, right };
        id
    }

    /// The items whose box passes `may_meet`, along with every node box above it, sorted.
    /// `may_meet` must be conservative: `false` only for a box that holds nothing asked for
    /// (then neither does any box inside it).
    pub fn query(&self, may_meet: impl Fn(&Box3) -> bool) -> Vec<usize> {
        let mut out = Vec::new();
        if self.nodes.is_empty() {
            return out;
        }
        let mut stack = vec![0usize];
        while let Some(n) = stack.pop() {
            let (bbox, node) = &self.nodes[n];
            if !may_meet(bbox) {
                continue;
            }
            match *node {
                Node::Leaf { start, end } => out.extend(
                    self.order[start..end]
                        .iter()
                        .copied()
                        .filter(|&i| may_meet(&self.boxes[i])),
                ),
                Node::Inner { left, right } => {
                    stack.push(right);
                    stack.push(left);
                }
            }
        }
        out.sort_unstable();
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::{ExactRing, RationalBackend, Ring, Q};

    /// A small deterministic generator (the tests draw the same cases everywhere).
    struct Lcg(u64);
    impl Lcg {
        fn int(&mut self, lo: i64, hi: i64) -> i64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            lo + ((self.0 >> 33) % (hi - lo + 1) as u64) as i64
        }
        fn point(&mut self) -> [i64; 3] {
            [0, 1, 2].map(|_| self.int(-20, 20))
        }
    }

    fn iv(p: [i64; 3]) -> [Interval; 3] {
        p.map(|c| Interval::point(c as f64))
    }

    fn random_box(r: &mut Lcg) -> Box3 {
        let (a, b) = (r.point(), r.point());
        [0, 1, 2].map(|k| Interval::new(a[k].min(b[k]) as f64, a[k].max(b[k]) as f64))
    }

    #[test]
    fn queries_return_what_testing_every_box_returns() {
        let mut r = Lcg(7);
        let boxes: Vec<Box3> = (0..300).map(|_| random_box(&mut r)).collect();
        let tree = BoxTree::new(boxes.clone());
        for _ in 0..200 {
            let q = random_box(&mut r);
            let direct: Vec<usize> = (0..boxes.len())
                .filter(|&i| boxes_meet(&boxes[i], &q))
                .collect();
            assert_eq!(tree.query(|b| boxes_meet(b, &q)), direct);
        }
    }

    /// A segment's points at `s = k / 64` (exact in f64 for integer ends) inside a box: the
    /// test must not call it a miss.
    #[test]
    fn segments_are_never_wrongly_missed() {
        let mut r = Lcg(11);
        let mut hits = 0;
        for _ in 0..3000 {
            let (p0, p1, b) = (r.point(), r.point(), random_box(&mut r));
            let inside = (0..=64).any(|k| {
                let s = k as f64 / 64.0;
                (0..3).all(|c| {
                    let x = p0[c] as f64 + s * (p1[c] - p0[c]) as f64;
                    b[c].lo() <= x && x <= b[c].hi()
                })
            });
            if inside {
                hits += 1;
                assert!(
                    segment_meets_box(&iv(p0), &iv(p1), &b),
                    "{p0:?} {p1:?} {b:?}"
                );
            }
        }
        assert!(hits > 100, "{hits} segments meeting their box");
    }

    /// The exact value of the pencil's plane `f_s(x) = (w × (a + s u − p)) · (x − p)`.
    fn pencil_value(p: [Q; 3], w: [Q; 3], a: [Q; 3], u: [Q; 3], s: &Q, x: &[Q; 3]) -> Q {
        let m: [Q; 3] =
            std::array::from_fn(|c| a[c].clone() + s.clone() * u[c].clone() - p[c].clone());
        let n: [Q; 3] = std::array::from_fn(|c| {
            let (i, j) = ((c + 1) % 3, (c + 2) % 3);
            w[i].clone() * m[j].clone() - w[j].clone() * m[i].clone()
        });
        (0..3).fold(Q::zero(), |acc, c| {
            acc + n[c].clone() * (x[c].clone() - p[c].clone())
        })
    }

    /// Whether all the signs are one and the same nonzero sign.
    fn one_strict_sign(signs: &[Sign]) -> bool {
        signs.iter().all(|g| *g == signs[0] && *g != Sign::Zero)
    }

    /// On integer data (every interval operation exact) the box's one evaluation per bound
    /// decides as the eight corners do, for pencils and single planes and for sub-ranges of
    /// `s` (dyadic bounds).
    #[test]
    fn a_box_is_missed_exactly_when_its_corners_are() {
        let mut r = Lcg(17);
        let (mut missed, mut kept) = (0, 0);
        for i in 0..3000 {
            let (p, w, a, u) = (r.point(), r.point(), r.point(), r.point());
            let f = if i % 4 == 0 {
                PlaneFamily::plane(&iv(p), &iv(w))
            } else {
                PlaneFamily::pencil(&iv(p), &iv(w), &iv(a), &iv(u))
            };
            let k = r.int(0, 7) as f64;
            let s = if i % 2 == 0 {
                [Interval::ZERO, Interval::ONE]
            } else {
                [Interval::point(k / 8.0), Interval::point((k + 1.0) / 8.0)]
            };
            let b = random_box(&mut r);
            let by_box = f.misses_box(&b, s);
            assert_eq!(
                by_box,
                f.misses(&corners(&b), s),
                "{p:?} {w:?} {a:?} {u:?} {b:?}"
            );
            if by_box {
                missed += 1
            } else {
                kept += 1
            }
        }
        assert!(missed > 300 && kept > 300, "{missed} missed, {kept} kept");
    }

    /// Boxes and pencils whose exact coordinates are thirds (no double is one: every
    /// coefficient is a rounded enclosure): where the box test says "missed", the exact value
    /// at every corner and at `s = k / 16` is nonzero and of one sign.
    #[test]
    fn a_missed_box_of_inexact_data_is_missed_exactly() {
        let mut r = Lcg(19);
        let third = |v: i64| Q::from_ratio(v, 3);
        let enc = |x: &[Q; 3]| {
            x.clone().map(|c| {
                let (lo, hi) = c.enclose();
                Interval::new(lo, hi)
            })
        };
        let (mut missed, mut kept) = (0, 0);
        for _ in 0..1500 {
            let [p, w, a, u] = [0; 4].map(|_| r.point().map(|v| third(3 * v + 1)));
            let f = PlaneFamily::pencil(&enc(&p), &enc(&w), &enc(&a), &enc(&u));
            let (lo, hi) = (
                r.point().map(|v| third(3 * v - 1)),
                r.point().map(|v| third(3 * v + 1)),
            );
            let (lo, hi): ([Q; 3], [Q; 3]) = (
                std::array::from_fn(|k| lo[k].clone().min(hi[k].clone())),
                std::array::from_fn(|k| lo[k].clone().max(hi[k].clone())),
            );
            let b: Box3 =
                std::array::from_fn(|k| Interval::new(lo[k].enclose().0, hi[k].enclose().1));
            if !f.misses_box(&b, [Interval::ZERO, Interval::ONE]) {
                kept += 1;
                continue;
            }
            missed += 1;
            let mut signs = Vec::new();
            for j in 0..=16 {
                let s = Q::from_ratio(j, 16);
                for c in 0..8 {
                    let x: [Q; 3] = std::array::from_fn(|k| {
                        if c >> k & 1 == 0 {
                            lo[k].clone()
                        } else {
                            hi[k].clone()
                        }
                    });
                    signs.push(
                        pencil_value(p.clone(), w.clone(), a.clone(), u.clone(), &s, &x)
                            .exact_sign(),
                    );
                }
            }
            assert!(
                one_strict_sign(&signs),
                "{p:?} {w:?} {a:?} {u:?} {lo:?} {hi:?}"
            );
        }
        assert!(missed > 100 && kept > 100, "{missed} missed, {kept} kept");
    }

    /// Where the family "misses" points, the exact value of every plane of the family at
    /// them, at `s = k / 16`, is nonzero and of one sign.
    #[test]
    fn misses_only_what_no_plane_meets() {
        let mut r = Lcg(13);
        let q = |v: i64| Q::from_i64_exact(v);
        let (mut missed, mut kept) = (0, 0);
        for _ in 0..2000 {
            let (p, w, a, u) = (r.point(), r.point(), r.point(), r.point());
            let f = PlaneFamily::pencil(&iv(p), &iv(w), &iv(a), &iv(u));
            let pts = [r.point(), r.point()];
            if !f.misses(&pts.map(iv), [Interval::ZERO, Interval::ONE]) {
                kept += 1;
                continue;
            }
            missed += 1;
            let lift = |v: [i64; 3]| v.map(q);
            let signs: Vec<_> = (0..=16)
                .flat_map(|k| {
                    let s = Q::from_ratio(k, 16);
                    pts.iter()
                        .map(|x| {
                            pencil_value(lift(p), lift(w), lift(a), lift(u), &s, &lift(*x))
                                .exact_sign()
                        })
                        .collect::<Vec<_>>()
                })
                .collect();
            assert!(one_strict_sign(&signs), "{p:?} {w:?} {a:?} {u:?} {pts:?}");
        }
        assert!(missed > 100 && kept > 100, "{missed} missed, {kept} kept");
    }
}
