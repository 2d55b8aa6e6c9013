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

const NP: usize = 6;
const NC: usize = 3;

thread_local! {
    static FILTERED: [Cell<u64>; NP] = const { [const { Cell::new(0) }; NP] };
    static EXACT: [Cell<u64>; NP] = const { [const { Cell::new(0) }; NP] };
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
    /// Constructions of kind `c`.
    pub fn built(&self, c: Construction) -> u64 {
        self.built[c as usize]
    }
    /// Adds another count (sums: the order of merging does not matter).
    pub fn merge(&mut self, o: &Stats) {
        for i in 0..NP {
            self.filtered[i] += o.filtered[i];
            self.exact[i] += o.exact[i];
        }
        for i in 0..NC {
            self.built[i] += o.built[i];
        }
    }
    /// A JSON object `{"predicates": {name: {"filtered": n, "exact": m}}, "constructions": {..}}`.
    pub fn to_json(&self) -> serde_json::Value {
        let mut preds = serde_json::Map::new();
        for p in Pred::ALL {
            preds.insert(
                p.name().to_string(),
                serde_json::json!({"filtered": self.filtered(*p), "exact": self.exact(*p)}),
            );
        }
        let mut cons = serde_json::Map::new();
        for c in Construction::ALL {
            cons.insert(c.name().to_string(), serde_json::json!(self.built(*c)));
        }
        serde_json::json!({"predicates": preds, "constructions": cons})
    }
}

/// The calling thread's counters.
pub fn snapshot() -> Stats {
    let mut s = Stats::default();
    FILTERED.with(|c| (0..NP).for_each(|i| s.filtered[i] = c[i].get()));
    EXACT.with(|c| (0..NP).for_each(|i| s.exact[i] = c[i].get()));
    BUILT.with(|c| (0..NC).for_each(|i| s.built[i] = c[i].get()));
    s
}

/// The calling thread's counters, reset to zero.
pub fn take() -> Stats {
    let s = snapshot();
    FILTERED.with(|c| c.iter().for_each(|x| x.set(0)));
    EXACT.with(|c| c.iter().for_each(|x| x.set(0)));
    BUILT.with(|c| c.iter().for_each(|x| x.set(0)));
    s
}

static ALWAYS_EXACT: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Switches the filters off process-wide (`true`): every filtered predicate then decides in
/// exact arithmetic, and counts the decision as exact. For measuring what the filters save
/// (`benches/point_light.rs`); results are identical either way.
pub fn set_always_exact(on: bool) {
    ALWAYS_EXACT.store(on, std::sync::atomic::Ordering::Relaxed);
}

/// Whether the filters are switched off (see [`set_always_exact`]).
#[inline]
pub fn always_exact() -> bool {
    ALWAYS_EXACT.load(std::sync::atomic::Ordering::Relaxed)
}
