//! Counters of filtered vs exact decisions, per predicate, and of constructions.
//!
//! The counters are thread-local `Cell`s (an increment costs about a cycle), so the filters
//! stay close to f64 speed. [`snapshot`] reads the calling thread's counters and [`take`]
//! reads and resets them; multi-threaded callers collect each worker's `take()` and add them
//! with [`Stats::merge`], which is order-independent (sums), so totals do not depend on the
//! thread count.

use std::cell::Cell;

macro_rules! named_enum {
    ($(#[$m:meta])* $name:ident { $($(#[$vm:meta])* $v:ident => $s:literal),* $(,)? }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $name { $($(#[$vm])* $v),* }
        impl $name {
            /// Every variant, in declaration order.
            pub const ALL: &'static [$name] = &[$($name::$v),*];
            /// The stable name used in JSON stats.
            pub fn name(self) -> &'static str { match self { $($name::$v => $s),* } }
        }
    };
}

named_enum!(
    /// A predicate whose decisions are counted.
    Pred {
        /// Orientation of three points in the plane.
        Orient2d => "orient2d",
        /// Orientation of four points in space.
        Orient3d => "orient3d",
        /// The Plücker side operator of two lines given by Plücker coordinates.
        Side => "side",
        /// Sign of a quadratic surd.
        SurdSign => "surd_sign",
        /// Comparison of surds of two different fields.
        SurdCompare => "surd_compare",
        /// The four-line stabber's decisions (rank, discriminant, affine checks).
        Stab => "stab",
        /// Whether a polynomial has roots between two rationals (a Bernstein enclosure proves
        /// none; otherwise exact isolation).
        RootIsolation => "root_isolation",
        /// The sign of a polynomial at a rational (interval Horner, else exact): Sturm
        /// sequences' signs in root isolation and refinement.
        PolySign => "poly_sign",
        /// Which side of a point light's shadow edge on its receiver is lit, in the receiver's
        /// chart ([`crate::shadow::lit_left`]).
        LitSide => "lit_side",
        /// Which polygons a ray from a viewpoint meets first, among those covering its
        /// direction ([`crate::visibility::View::nearest`]): the depths' intervals first.
        Depth => "depth",
        /// The directions of the curves leaving a vertex of a curve arrangement
        /// ([`crate::arrangement::CurveFaces`]): the signs of their components and of their
        /// cross and dot products, from enclosures of the tangents on the isolating intervals.
        Tangent => "tangent",
        /// Which side of a polygon's plane a viewpoint lies on (front- or back-facing, or in
        /// the plane: [`crate::visibility::View::new`]).
        Facing => "facing",
        /// The lexicographic order of two exact points: the arrangements' vertices
        /// ([`crate::arrangement::cmp_points`]) and the visibility maps' cube points, by
        /// their doubles or enclosures first.
        Compare => "compare",
    }
);

named_enum!(
    /// A construction whose occurrences are counted (effects on demand: what was computed).
    Construction {
        /// Four-line stabber problems solved.
        Stabber => "stabbers",
        /// Swath quadrics built.
        Swath => "swaths",
        /// Conic sections of swaths computed.
        Conic => "conics",
    }
);

const NP: usize = 13;
const NC: usize = 3;

thread_local! {
    static FILTERED: [Cell<u64>; NP] = const { [const { Cell::new(0) }; NP] };
    static EXACT: [Cell<u64>; NP] = const { [const { Cell::new(0) }; NP] };
    static UNCHECKED: [Cell<u64>; NP] = const { [const { Cell::new(0) }; NP] };
    static BUILT: [Cell<u64>; NC] = const { [const { Cell::new(0) }; NC] };
}

/// Records one decision of `p`: by the filter (`true`) or by exact arithmetic (`false`).
#[inline]
pub fn record(p: Pred, filtered: bool) {
    let i = p as usize;
    if filtered {
        FILTERED.with(|c| c[i].set(c[i].get() + 1));
    } else {
        EXACT.with(|c| c[i].set(c[i].get() + 1));
    }
}

/// Records `filtered` decisions of `p` by the filter and `exact` ones by exact arithmetic at
/// once (callers that keep their own counts, such as [`crate::kernel::PointSet3`]).
pub fn record_many(p: Pred, filtered: u64, exact: u64) {
    let i = p as usize;
    FILTERED.with(|c| c[i].set(c[i].get() + filtered));
    EXACT.with(|c| c[i].set(c[i].get() + exact));
}

/// A sign decided by `interval` when it proves one (counted as a filtered decision of `p`),
/// else by `exact` (counted as exact). The interval filter is skipped in the
/// [`Arithmetic::Exact`] mode; the [`Arithmetic::F64`] mode filters like the default one, so
/// the decision is never approximate (the scene's input checks, the closing gaps' sides).
pub(crate) fn proven_or_exact(
    p: Pred,
    interval: impl FnOnce() -> Option<crate::num::Sign>,
    exact: impl FnOnce() -> crate::num::Sign,
) -> crate::num::Sign {
    if arithmetic() != Arithmetic::Exact {
        if let Some(s) = interval() {
            record(p, true);
            return s;
        }
    }
    record(p, false);
    exact()
}

/// The lexicographic order of two exact points of `dims` coordinates, counted as one
/// [`Pred::Compare`] decision: `filter(k)` gives coordinate `k`'s order when doubles prove it
/// (`Some(Equal)`: proven equal), `exact(k)` compares it exactly. The decision is filtered
/// when no coordinate needed `exact`; in the exact mode every coordinate is compared exactly,
/// in the f64 mode the filter's decisions count as unchecked.
pub fn compare_lex(
    dims: usize,
    filter: impl Fn(usize) -> Option<std::cmp::Ordering>,
    exact: impl Fn(usize) -> std::cmp::Ordering,
) -> std::cmp::Ordering {
    use std::cmp::Ordering;
    let mode = arithmetic();
    let count = |filtered: bool| {
        if mode == Arithmetic::F64 && filtered {
            record_unchecked(Pred::Compare);
        } else {
            record(Pred::Compare, filtered);
        }
    };
    let mut filtered = true;
    for k in 0..dims {
        let o = match (mode != Arithmetic::Exact).then(|| filter(k)).flatten() {
            Some(o) => o,
            None => {
                filtered = false;
                exact(k)
            }
        };
        if o != Ordering::Equal {
            count(filtered);
            return o;
        }
    }
    count(filtered);
    Ordering::Equal
}

/// Records one decision of `p` taken by plain f64 evaluation ([`Arithmetic::F64`]): not
/// certified.
#[inline]
pub fn record_unchecked(p: Pred) {
    let i = p as usize;
    UNCHECKED.with(|c| c[i].set(c[i].get() + 1));
}

/// Records one construction of kind `c`.
#[inline]
pub fn built(c: Construction) {
    let i = c as usize;
    BUILT.with(|b| b[i].set(b[i].get() + 1));
}

/// Counts of decisions and constructions.
///
/// # Example
/// ```
/// use penumbra::num::filter::{self, Pred};
/// let before = filter::take();
/// filter::record(Pred::Orient3d, true);
/// filter::record(Pred::Orient3d, false);
/// let s = filter::take();
/// assert_eq!(s.filtered(Pred::Orient3d), 1);
/// assert_eq!(s.exact(Pred::Orient3d), 1);
/// # let _ = before;
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    filtered: [u64; NP],
    exact: [u64; NP],
    unchecked: [u64; NP],
    built: [u64; NC],
}

impl Stats {
    /// Decisions of `p` taken by the filter.
    pub fn filtered(&self, p: Pred) -> u64 {
        self.filtered[p as usize]
    }
    /// Decisions of `p` that needed exact arithmetic (filter failures).
    pub fn exact(&self, p: Pred) -> u64 {
        self.exact[p as usize]
    }
    /// Decisions of `p` taken by uncertified f64 evaluation ([`Arithmetic::F64`] mode).
    pub fn unchecked(&self, p: Pred) -> u64 {
        self.unchecked[p as usize]
    }
    /// Constructions of kind `c`.
    pub fn built(&self, c: Construction) -> u64 {
        self.built[c as usize]
    }
    /// Adds another count (sums: the order of merging does not matter).
    pub fn merge(&mut self, o: &Stats) {
        for i in 0..NP {
            self.filtered[i] += o.filtered[i];
            self.exact[i] += o.exact[i];
            self.unchecked[i] += o.unchecked[i];
        }
        for i in 0..NC {
            self.built[i] += o.built[i];
        }
    }
}

/// The calling thread's counters.
pub fn snapshot() -> Stats {
    let mut s = Stats::default();
    FILTERED.with(|c| (0..NP).for_each(|i| s.filtered[i] = c[i].get()));
    EXACT.with(|c| (0..NP).for_each(|i| s.exact[i] = c[i].get()));
    UNCHECKED.with(|c| (0..NP).for_each(|i| s.unchecked[i] = c[i].get()));
    BUILT.with(|c| (0..NC).for_each(|i| s.built[i] = c[i].get()));
    s
}

/// The calling thread's counters, reset to zero.
pub fn take() -> Stats {
    let s = snapshot();
    FILTERED.with(|c| c.iter().for_each(|x| x.set(0)));
    EXACT.with(|c| c.iter().for_each(|x| x.set(0)));
    UNCHECKED.with(|c| c.iter().for_each(|x| x.set(0)));
    BUILT.with(|c| c.iter().for_each(|x| x.set(0)));
    s
}

/// Adds `s` to the calling thread's counters.
pub fn add(s: &Stats) {
    FILTERED.with(|c| (0..NP).for_each(|i| c[i].set(c[i].get() + s.filtered[i])));
    EXACT.with(|c| (0..NP).for_each(|i| c[i].set(c[i].get() + s.exact[i])));
    UNCHECKED.with(|c| (0..NP).for_each(|i| c[i].set(c[i].get() + s.unchecked[i])));
    BUILT.with(|c| (0..NC).for_each(|i| c[i].set(c[i].get() + s.built[i])));
}

/// `f` over `items` in parallel (rayon, in the current pool), in order, as if run on the
/// calling thread: each task runs in the caller's arithmetic mode ([`arithmetic`]) and the
/// counters of its decisions are added to the caller's, while a worker's own counters and
/// mode are put back after each task (even one that panics). So the results and the counts
/// are those of a sequential map, whatever the threads.
///
/// ```
/// use penumbra::num::filter::{self, Arithmetic, Pred};
/// filter::take();
/// let out = filter::with_arithmetic(Arithmetic::Exact, || {
///     filter::par_map(&[1, 2, 3], |&k| {
///         filter::record(Pred::Orient3d, false);
///         (k, filter::arithmetic())
///     })
/// });
/// assert_eq!(out, vec![(1, Arithmetic::Exact), (2, Arithmetic::Exact), (3, Arithmetic::Exact)]);
/// assert_eq!(filter::take().exact(Pred::Orient3d), 3);
/// ```
pub fn par_map<T, U, F>(items: &[T], f: F) -> Vec<U>
where
    T: Sync,
    U: Send,
    F: Fn(&T) -> U + Sync,
{
    use rayon::prelude::*;
    /// What the worker had before the task: given back when the task ends.
    struct Back {
        mode: Arithmetic,
        counts: Stats,
    }
    impl Drop for Back {
        fn drop(&mut self) {
            set_arithmetic(self.mode);
            add(&self.counts);
        }
    }
    let mode = arithmetic();
    let done: Vec<(U, Stats)> = items
        .par_iter()
        .map(|x| {
            let _back = Back {
                counts: take(),
                mode: set_arithmetic(mode),
            };
            let u = f(x);
            (u, take())
        })
        .collect();
    done.into_iter()
        .map(|(u, counts)| {
            add(&counts);
            u
        })
        .collect()
}

named_enum!(
    /// How the counted predicates ([`Pred`]) decide a sign. The mode is per thread
    /// ([`set_arithmetic`], [`with_arithmetic`]); the pipelines take it from their options and
    /// set it on each of their worker threads.
    ///
    /// Only the *decisions* change with the mode: constructions (intersection points,
    /// transversals, conics) stay exact rationals in every mode, and so do the comparisons of
    /// already constructed numbers that no predicate filters.
    Arithmetic {
        /// Plain floating point, no guarantee: the predicates take the sign of their f64
        /// evaluation on the coordinates' nearest doubles, never certified and never
        /// recomputed. Exists to be measured (`penumbra bench accuracy`); a pipeline whose
        /// decisions become inconsistent in this mode returns an error. (The stabber's exact
        /// null space, a construction, still takes and counts its decision exactly.)
        F64 => "f64",
        /// The default: a proven floating-point filter decides when it can, exact arithmetic
        /// otherwise. Results identical to [`Arithmetic::Exact`].
        Filtered => "filtered",
        /// Filters off: every decision in exact rationals (the backend [`crate::num::Q`] of
        /// the build: GMP with feature `rug`, num-rational with `num` alone).
        Exact => "exact",
    }
);

impl Arithmetic {
    /// The mode named `s` (`"f64"`, `"filtered"` or `"exact"`).
    ///
    /// ```
    /// use penumbra::num::filter::Arithmetic;
    /// assert_eq!(Arithmetic::parse("exact"), Some(Arithmetic::Exact));
    /// assert_eq!(Arithmetic::parse("fast"), None);
    /// ```
    pub fn parse(s: &str) -> Option<Arithmetic> {
        Arithmetic::ALL.iter().copied().find(|m| m.name() == s)
    }
}

#[allow(clippy::derivable_impls)] // the enum comes from a macro
impl Default for Arithmetic {
    fn default() -> Self {
        Arithmetic::Filtered
    }
}

thread_local! {
    static MODE: Cell<Arithmetic> = const { Cell::new(Arithmetic::Filtered) };
}

/// The calling thread's arithmetic mode ([`Arithmetic::Filtered`] unless set).
#[inline]
pub fn arithmetic() -> Arithmetic {
    MODE.with(|m| m.get())
}

/// Sets the calling thread's arithmetic mode; returns the previous one.
///
/// # Example
/// ```
/// use penumbra::kernel::{orient3d, Point3};
/// use penumbra::num::filter::{self, Arithmetic, Pred};
/// use penumbra::num::{Q, Sign};
/// let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
/// let before = filter::set_arithmetic(Arithmetic::Exact);
/// filter::take();
/// let s = orient3d(&p(0, 0, 0), &p(1, 0, 0), &p(0, 1, 0), &p(0, 0, 1));
/// assert_eq!(s, Sign::Positive);
/// assert_eq!(filter::take().exact(Pred::Orient3d), 1); // no filter ran
/// filter::set_arithmetic(before);
/// ```
pub fn set_arithmetic(mode: Arithmetic) -> Arithmetic {
    MODE.with(|m| m.replace(mode))
}

/// Runs `f` with the calling thread's mode set to `mode`, then restores the previous mode
/// (also when `f` panics).
pub fn with_arithmetic<T>(mode: Arithmetic, f: impl FnOnce() -> T) -> T {
    struct Restore(Arithmetic);
    impl Drop for Restore {
        fn drop(&mut self) {
            set_arithmetic(self.0);
        }
    }
    let _restore = Restore(set_arithmetic(mode));
    f()
}

/// Switches the calling thread's filters off (`true`: [`Arithmetic::Exact`]) or back on
/// (`false`: [`Arithmetic::Filtered`]). Results are identical either way.
pub fn set_always_exact(on: bool) {
    set_arithmetic(if on {
        Arithmetic::Exact
    } else {
        Arithmetic::Filtered
    });
}

/// Whether the calling thread decides everything exactly ([`Arithmetic::Exact`]).
#[inline]
pub fn always_exact() -> bool {
    arithmetic() == Arithmetic::Exact
}

/// Whether the calling thread decides in plain, uncertified f64 ([`Arithmetic::F64`]).
#[inline]
pub fn plain_f64() -> bool {
    arithmetic() == Arithmetic::F64
}

/// A bound on the steps of a loop whose end rests on its decisions being consistent.
///
/// In the certified modes such a loop provably ends (its code says why) and the budget is
/// unlimited. Plain f64 decisions may contradict each other and keep it going forever, so in
/// [`Arithmetic::F64`] the budget is the given number of steps, and running out panics with a
/// message naming the loop — which the pipeline returns as `ShadowError::F64Inconsistent`.
/// The f64 mode thus ends on every input.
///
/// ```
/// use penumbra::num::filter::{self, Arithmetic, StepBudget};
/// let mut b = StepBudget::new("a walk", 3);
/// for _ in 0..10 {
///     b.step(); // unlimited in the certified modes
/// }
/// let r = std::panic::catch_unwind(|| {
///     filter::with_arithmetic(Arithmetic::F64, || {
///         let mut b = StepBudget::new("a walk", 3);
///         for _ in 0..10 {
///             b.step();
///         }
///     })
/// });
/// assert!(r.is_err());
/// ```
#[derive(Debug)]
pub struct StepBudget {
    left: Option<u64>,
    what: &'static str,
}

impl StepBudget {
    /// A budget for the loop `what`: `f64_steps` steps in plain f64 mode, unlimited otherwise.
    pub fn new(what: &'static str, f64_steps: u64) -> StepBudget {
        StepBudget {
            left: plain_f64().then_some(f64_steps),
            what,
        }
    }

    /// Takes one step; panics when an f64 budget is spent.
    #[inline]
    pub fn step(&mut self) {
        if let Some(n) = &mut self.left {
            if *n == 0 {
                panic!(
                    "plain f64 decisions keep {} from ending (inconsistent)",
                    self.what
                );
            }
            *n -= 1;
        }
    }
}
