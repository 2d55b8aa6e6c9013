//! # penumbra — exact object-space shadow geometry
//!
//! Shadow boundaries (the discontinuity mesh) of polyhedral scenes under point, linear and area
//! lights, computed exactly from object-space visibility maps, after Ghali, Fiume and Seidel,
//! *Shadow Computation: A Unified Perspective*. Every decision is an exact sign: floating point
//! decides only where a proven error bound allows, exact rationals otherwise.
//!
//! Layers (dependencies point down only; see `docs/ARCHITECTURE.md`):
//! * [`num`] — exact rationals (GMP or pure Rust), f64 interval filters, quadratic surds;
//! * [`kernel`] — points, planes, Plücker lines, orientation predicates, stabbers, swaths;
//! * [`io`] — JSON input/output of the command-line tool.
//!
//! ```
//! use penumbra::kernel::{Point3, orient3d};
//! use penumbra::num::{Sign, Q};
//! let p = |x: i64, y: i64, z: i64| Point3::<Q>::from_i64(x, y, z);
//! assert_eq!(orient3d(&p(0,0,0), &p(1,0,0), &p(0,1,0), &p(0,0,1)), Sign::Positive);
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]
// Exact matrix code (null spaces, Gram matrices) reads best with explicit indices.
#![allow(clippy::needless_range_loop)]

pub mod arrangement;
pub mod compare;
#[cfg(feature = "proptest")]
pub mod generators;
pub(crate) mod hash;
pub mod io;
pub mod kernel;
pub mod num;
pub mod render;
pub mod scene;
pub mod shadow;
pub mod topology;
pub mod visibility;

/// This library compiled a second time on the pure-Rust rational backend (`num-rational`):
/// the whole pipeline always exact in `exact-num` while this build's own backend is GMP
/// (feature `exact-num`, on by default; the package `exact-num/`). Its types are its own —
/// a scene for it is read with `exact_num::scene::Scene` — and it links no GMP.
/// [`io::mode::Mode::ExactNum`] runs through it.
///
/// ```
/// use penumbra::exact_num;
/// assert_eq!(penumbra::num::BACKEND, "rug");
/// assert_eq!(exact_num::num::BACKEND, "num");
/// ```
#[cfg(all(feature = "exact-num", feature = "rug"))]
pub use penumbra_exact_num as exact_num;

/// The README's examples, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
