//! Layer 1 — numbers: exact rationals (two backends), f64 intervals (the filter), quadratic
//! surds, rational polynomials and real algebraic numbers, exact input parsing and the filtered/exact decision counters.
//!
//! See `docs/ARCHITECTURE.md` for the exactness contract these types implement.

mod algebraic;
pub mod filter;
mod interval;
mod parse;
mod poly;
mod rational;
mod ring;
mod surd;

pub use algebraic::Algebraic;
pub use interval::Interval;
pub use parse::{
    parse_rational, rational_from_f64, rational_from_json, NumberError, MAX_DIGITS, MAX_EXPONENT,
};
pub use poly::Poly;
#[cfg(feature = "rug")]
pub use rational::RugQ;
pub use rational::{
    convert, div_decided, primitive_multiple, simplest_between, to_ratio_string, NumQ,
    RationalBackend, BACKEND, Q,
};
pub use ring::{ExactRing, Ring, Sign};
pub use surd::{cmp_surds, Surd};
