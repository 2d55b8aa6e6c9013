//! The four arithmetic modes as the command line and `bench accuracy` name them: `f64`,
//! `filtered`, `exact-rug` and `exact-num`.
//!
//! The library's own mode ([`Arithmetic`]) has three values, run in the build's exact backend
//! ([`BACKEND`]). The fourth comes from the other backend: the default GMP build carries the
//! library compiled a second time on the pure-Rust backend (`penumbra::exact_num`, feature
//! `exact-num`), and [`Mode::ExactNum`] runs the whole pipeline there. A build without it
//! (the pure-Rust build, or the GMP build without the feature) reports the mode as
//! [`ModeError::Unavailable`].
//!
//! ```
//! use penumbra::io::mode::Mode;
//! use penumbra::num::filter::Arithmetic;
//! assert_eq!(Mode::parse("filtered").unwrap().local(), Some(Arithmetic::Filtered));
//! // `exact` is the build's own backend.
//! assert_eq!(Mode::parse("exact").unwrap().name(), format!("exact-{}", penumbra::num::BACKEND));
//! assert!(Mode::parse("exact-gmp").is_err());
//! ```

use crate::num::filter::Arithmetic;
use crate::num::BACKEND;
use std::fmt;

/// An arithmetic mode of the whole pipeline.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mode {
    /// Plain floating-point decisions, uncertified ([`Arithmetic::F64`]).
    F64,
    /// The default: filtered f64, exact fallback in the build's backend
    /// ([`Arithmetic::Filtered`]).
    Filtered,
    /// Every decision in exact GMP rationals (`rug`).
    ExactRug,
    /// Every decision in exact pure-Rust rationals (`num-rational`).
    ExactNum,
}

/// A mode that cannot be run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ModeError {
    /// Not the name of a mode.
    Unknown(String),
    /// A mode this build does not carry (the other exact backend).
    Unavailable(Mode),
}

impl fmt::Display for ModeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModeError::Unknown(s) => write!(
                f,
                "{s:?} is not an arithmetic mode (f64, filtered, exact, exact-rug, exact-num)"
            ),
            ModeError::Unavailable(m) => write!(
                f,
                "arithmetic mode {} is not in this build (backend {BACKEND}); the default \
                 build (GMP, feature exact-num) has all four modes",
                m.name()
            ),
        }
    }
}

impl std::error::Error for ModeError {}

impl Mode {
    /// All four, in the order of reports: f64, filtered, exact-rug, exact-num.
    pub const ALL: [Mode; 4] = [Mode::F64, Mode::Filtered, Mode::ExactRug, Mode::ExactNum];

    /// The mode's name: `f64`, `filtered`, `exact-rug`, `exact-num`.
    pub fn name(self) -> &'static str {
        match self {
            Mode::F64 => "f64",
            Mode::Filtered => "filtered",
            Mode::ExactRug => "exact-rug",
            Mode::ExactNum => "exact-num",
        }
    }

    /// The always-exact mode in the build's own backend.
    pub fn exact() -> Mode {
        if BACKEND == "rug" {
            Mode::ExactRug
        } else {
            Mode::ExactNum
        }
    }

    /// Reads a name; `exact` is [`Mode::exact`]. A mode this build cannot run is
    /// [`ModeError::Unavailable`].
    pub fn parse(s: &str) -> Result<Mode, ModeError> {
        let m = match s {
            "exact" => Mode::exact(),
            _ => *Mode::ALL
                .iter()
                .find(|m| m.name() == s)
                .ok_or_else(|| ModeError::Unknown(s.to_string()))?,
        };
        if m.available() {
            Ok(m)
        } else {
            Err(ModeError::Unavailable(m))
        }
    }

    /// The library mode this build runs `self` in, or `None` when it runs in the other
    /// backend's compilation (`penumbra::exact_num`) or not at all.
    pub fn local(self) -> Option<Arithmetic> {
        match self {
            Mode::F64 => Some(Arithmetic::F64),
            Mode::Filtered => Some(Arithmetic::Filtered),
            m if m == Mode::exact() => Some(Arithmetic::Exact),
            _ => None,
        }
    }

    /// Whether this build can run the mode: its own three, and `exact-num` in the GMP build
    /// with feature `exact-num`.
    pub fn available(self) -> bool {
        self.local().is_some()
            || (self == Mode::ExactNum && cfg!(all(feature = "exact-num", feature = "rug")))
    }

    /// The modes this build can run, in the order of [`Mode::ALL`].
    pub fn available_modes() -> Vec<Mode> {
        Mode::ALL.into_iter().filter(|m| m.available()).collect()
    }

    /// The mode's name for a library mode of this build (`Exact` becomes `exact-rug` or
    /// `exact-num`, after [`BACKEND`]).
    pub fn of(a: Arithmetic) -> Mode {
        match a {
            Arithmetic::F64 => Mode::F64,
            Arithmetic::Filtered => Mode::Filtered,
            Arithmetic::Exact => Mode::exact(),
        }
    }
}
