//! Exact reading of numbers: decimal text is an exact decimal fraction, never a double.
//!
//! Accepted forms (all exact): integers `-12`, decimals `0.1` (= 1/10), scientific `1e-3`
//! (= 1/1000) and `2.5E+2`, fractions `p/q` whose parts are integers or decimals (`"1/3"`,
//! `"0.5/3"`), surrounding ASCII whitespace in strings. Rejected with a typed error: empty
//! text, `NaN`, `inf`, a zero denominator, anything else, and numbers beyond the documented
//! limits ([`MAX_DIGITS`], [`MAX_EXPONENT`]) that would make exact arithmetic explode.

use super::rational::RationalBackend;
use num_bigint::BigInt;
use num_traits::{One, Zero};
use std::fmt;

/// At most this many digits in one number.
pub const MAX_DIGITS: usize = 2000;
/// Decimal exponents beyond `±MAX_EXPONENT` are rejected.
pub const MAX_EXPONENT: i64 = 2000;

/// Why a number could not be read exactly.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NumberError {
    /// Not a number at all (the text is kept).
    Malformed(String),
    /// `NaN` or an infinity: not a point of space.
    NonFinite(String),
    /// `p/0`.
    ZeroDenominator(String),
    /// More digits or a larger exponent than the documented limits.
    TooLarge(String),
}

impl fmt::Display for NumberError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NumberError::Malformed(t) => write!(f, "not a number: {t:?}"),
            NumberError::NonFinite(t) => write!(f, "non-finite number: {t:?}"),
            NumberError::ZeroDenominator(t) => write!(f, "zero denominator: {t:?}"),
            NumberError::TooLarge(t) => write!(
                f,
                "number too large for exact input (limits: {MAX_DIGITS} digits, exponent ±{MAX_EXPONENT}): {}",
                // Truncated by characters: byte 40 may fall inside a multi-byte character.
                if t.chars().count() > 40 { format!("{}…", t.chars().take(40).collect::<String>()) } else { t.clone() }
            ),
        }
    }
}

impl std::error::Error for NumberError {}

/// Parses a decimal (optionally scientific) into an exact fraction `num / den`.
fn parse_decimal(t: &str, whole: &str) -> Result<(BigInt, BigInt), NumberError> {
    let bad = || NumberError::Malformed(whole.to_string());
    let lower = t.to_ascii_lowercase();
    let l = lower.trim_start_matches(['+', '-']);
    if matches!(l, "nan" | "inf" | "infinity") {
        return Err(NumberError::NonFinite(whole.to_string()));
    }
    let (neg, rest) = match t.as_bytes().first() {
        Some(b'-') => (true, &t[1..]),
        Some(b'+') => (false, &t[1..]),
        _ => (false, t),
    };
    let (mant, exp) = match rest.find(['e', 'E']) {
        Some(i) => (&rest[..i], Some(&rest[i + 1..])),
        None => (rest, None),
    };
    let (ip, fp) = match mant.find('.') {
        Some(i) => (&mant[..i], &mant[i + 1..]),
        None => (mant, ""),
    };
    if ip.is_empty() && fp.is_empty() {
        return Err(bad());
    }
    if !ip.bytes().all(|b| b.is_ascii_digit()) || !fp.bytes().all(|b| b.is_ascii_digit()) {
        return Err(bad());
    }
    if ip.len() + fp.len() > MAX_DIGITS {
        return Err(NumberError::TooLarge(whole.to_string()));
    }
    let mut e: i64 = 0;
    if let Some(es) = exp {
        let digits = es.trim_start_matches(['+', '-']);
        if digits.is_empty()
            || !digits.bytes().all(|b| b.is_ascii_digit())
            || es.len() - digits.len() > 1
        {
            return Err(bad());
        }
        if digits.len() > 6 {
            return Err(NumberError::TooLarge(whole.to_string()));
        }
        e = es.parse::<i64>().map_err(|_| bad())?;
    }
    e -= fp.len() as i64;
    if e.abs() > MAX_EXPONENT + MAX_DIGITS as i64 {
        return Err(NumberError::TooLarge(whole.to_string()));
    }
    let digits = format!("{ip}{fp}");
    let mut n = BigInt::parse_bytes(digits.as_bytes(), 10).unwrap_or_else(BigInt::zero);
    if neg {
        n = -n;
    }
    let mut d = BigInt::one();
    let ten = BigInt::from(10);
    if e >= 0 {
        n *= num_traits::pow(ten, e as usize);
    } else {
        d = num_traits::pow(ten, (-e) as usize);
    }
    Ok((n, d))
}

/// Reads an exact rational from text: a decimal or `p/q`.
///
/// # Example
/// ```
/// use penumbra::num::{parse_rational, Q, RationalBackend};
/// assert_eq!(parse_rational::<Q>("0.1").unwrap(), Q::from_ratio(1, 10));
/// assert_eq!(parse_rational::<Q>("1e-3").unwrap(), Q::from_ratio(1, 1000));
/// assert_eq!(parse_rational::<Q>(" -2/6 ").unwrap(), Q::from_ratio(-1, 3));
/// assert!(parse_rational::<Q>("NaN").is_err());
/// assert!(parse_rational::<Q>("1/0").is_err());
/// ```
pub fn parse_rational<R: RationalBackend>(text: &str) -> Result<R, NumberError> {
    let t = text.trim_matches(|c: char| c.is_ascii_whitespace());
    if t.is_empty() {
        return Err(NumberError::Malformed(text.to_string()));
    }
    let (n, d) = match t.find('/') {
        Some(i) => {
            let (pn, pd) = parse_decimal(t[..i].trim(), text)?;
            let (qn, qd) = parse_decimal(t[i + 1..].trim(), text)?;
            if qn.is_zero() {
                return Err(NumberError::ZeroDenominator(text.to_string()));
            }
            (pn * qd, pd * qn)
        }
        None => parse_decimal(t, text)?,
    };
    let (n, d) = if d < BigInt::zero() { (-n, -d) } else { (n, d) };
    Ok(R::from_bigints(&n, &d))
}

/// Reads a JSON value holding a number exactly: a JSON number (its literal text, read as an
/// exact decimal — requires serde_json's `arbitrary_precision`, which penumbra enables) or a
/// string accepted by [`parse_rational`].
pub fn rational_from_json<R: RationalBackend>(v: &serde_json::Value) -> Result<R, NumberError> {
    match v {
        serde_json::Value::Number(n) => parse_rational(&n.to_string()),
        serde_json::Value::String(s) => parse_rational(s),
        other => Err(NumberError::Malformed(other.to_string())),
    }
}

/// The exact value of a finite f64, or [`NumberError::NonFinite`].
pub fn rational_from_f64<R: RationalBackend>(v: f64) -> Result<R, NumberError> {
    R::from_f64_exact(v).ok_or_else(|| NumberError::NonFinite(v.to_string()))
}
