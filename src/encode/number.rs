//! Decimal spellings of rationals, binary floats and [`Magnitude`]s, with a chosen rounding.
//!
//! ```
//! use hensel_lab::encode::number::{Rounding, f64_full, float_full, measure, rational_sci};
//! use hensel_lab::domain::Magnitude;
//! use rug::{Float, Rational};
//! assert_eq!(f64_full(0.1), "1e-1");
//! // 0.1 at 60 bits: 20 digits, which read back the same bits
//! let x = Float::with_val(60, Float::parse("0.1").unwrap());
//! let s = float_full(&x);
//! assert_eq!(s.trim_end_matches("e-1").len(), 21);
//! assert_eq!(Float::with_val(60, Float::parse(&s).unwrap()), x);
//! let third = Rational::from((1, 3));
//! assert_eq!(rational_sci(&third, 4, Rounding::Up), "3.334e-1");
//! assert_eq!(rational_sci(&-third, 4, Rounding::Up), "-3.333e-1");
//! // measures keep their exponent far below the f64 range
//! assert_eq!(measure(Magnitude::pow2(-5000)), "7.07981e-1506");
//! ```

use crate::domain::Magnitude;
use rug::float::Round;
use rug::{Float, Integer, Rational};

/// Significant digits of a printed measure (relative error, bound, tolerance, roundoff).
pub const MEASURE_DIGITS: usize = 6;

/// The direction of a decimal rounding.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rounding {
    /// To the nearest decimal (ties to even).
    Nearest,
    /// Towards +∞: the printed value is ≥ the exact one (an upper bound).
    Up,
    /// Towards −∞: the printed value is ≤ the exact one (a lower bound).
    Down,
}

impl Rounding {
    fn to_rug(self) -> Round {
        match self {
            Rounding::Nearest => Round::Nearest,
            Rounding::Up => Round::Up,
            Rounding::Down => Round::Down,
        }
    }
}

/// Decimal digits that read a `prec_bits`-bit binary float back to the same bits:
/// `1 + ⌈p · log10 2⌉` (17 for f64's 53 bits).
///
/// ```
/// use hensel_lab::encode::number::roundtrip_digits;
/// assert_eq!(roundtrip_digits(53), 17);
/// assert_eq!(roundtrip_digits(1024), 310);
/// ```
pub fn roundtrip_digits(prec_bits: u32) -> usize {
    // ⌈p log10 2⌉ computed exactly: the smallest d with 10^d ≥ 2^p
    let two_p = Integer::from(Integer::u_pow_u(2, prec_bits));
    let mut d = (f64::from(prec_bits) * std::f64::consts::LOG10_2).floor() as u32;
    while Integer::from(Integer::u_pow_u(10, d)) < two_p {
        d += 1;
    }
    while d > 0 && Integer::from(Integer::u_pow_u(10, d - 1)) >= two_p {
        d -= 1;
    }
    1 + d as usize
}

/// `[-]d.ddd` digits and a decimal exponent into the scientific form, trailing zeros of the
/// fraction dropped.
fn scientific(negative: bool, digits: &str, exp10: i64) -> String {
    let digits = digits.trim_end_matches('0');
    let digits = if digits.is_empty() { "0" } else { digits };
    let sign = if negative { "-" } else { "" };
    let (lead, rest) = digits.split_at(1);
    if rest.is_empty() {
        format!("{sign}{lead}e{exp10}")
    } else {
        format!("{sign}{lead}.{rest}e{exp10}")
    }
}

/// A binary float in decimal, `digits` significant digits (`None`: enough to read back the
/// same bits), rounded as asked.
///
/// ```
/// use hensel_lab::encode::number::{Rounding, float_sci};
/// let x = rug::Float::with_val(53, 2.0f64.sqrt());
/// assert_eq!(float_sci(&x, Some(3), Rounding::Down), "1.41e0");
/// assert_eq!(float_sci(&x, Some(3), Rounding::Up), "1.42e0");
/// ```
pub fn float_sci(x: &Float, digits: Option<usize>, rounding: Rounding) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x.is_sign_negative() { "-inf" } else { "inf" }.into();
    }
    if x.is_zero() {
        return "0".into();
    }
    let digits = digits.map(|d| d.max(1));
    let (negative, s, exp) = x.to_sign_string_exp_round(10, digits, rounding.to_rug());
    // value = 0.s × 10^exp
    let exp = exp.map_or(0, i64::from) - 1;
    scientific(negative, &s, exp)
}

/// A binary float with the digits to read back the same bits (MPFR's `1 + ⌈p log10 2⌉`).
pub fn float_full(x: &Float) -> String {
    float_sci(x, None, Rounding::Nearest)
}

/// An f64 with the shortest decimal that reads back the same bits (`0.1` → `1e-1`).
pub fn f64_full(x: f64) -> String {
    if x.is_nan() {
        return "nan".into();
    }
    if x.is_infinite() {
        return if x < 0.0 { "-inf" } else { "inf" }.into();
    }
    if x == 0.0 {
        return "0".into();
    }
    // Rust's `{:e}` is the shortest representation that round-trips
    format!("{x:e}")
}

/// An exact rational: `p/q`, or `p` for integers.
pub fn rational_exact(q: &Rational) -> String {
    q.to_string()
}

/// The exact power 10^k as a rational.
fn pow10(k: i64) -> Rational {
    let p = Integer::from(Integer::u_pow_u(10, k.unsigned_abs() as u32));
    if k >= 0 {
        Rational::from(p)
    } else {
        Rational::from((Integer::from(1), p))
    }
}

/// A rational in decimal with `digits` significant digits, rounded exactly as asked (no
/// intermediate binary rounding).
///
/// # Panics
/// Never for ordinary values; the decimal exponent of `q` must fit the `u32` exponents of
/// the powers of ten (|q| between 10^-4294967295 and 10^4294967295).
pub fn rational_sci(q: &Rational, digits: usize, rounding: Rounding) -> String {
    rational_decimal(q, digits, rounding).0
}

/// [`rational_sci`] and the exact value of the printed decimal (what the string reads back
/// to), computed without parsing the string.
///
/// ```
/// use hensel_lab::encode::number::{Rounding, rational_decimal};
/// use rug::Rational;
/// let (s, v) = rational_decimal(&Rational::from((2, 3)), 3, Rounding::Nearest);
/// assert_eq!(s, "6.67e-1");
/// assert_eq!(v, Rational::from((667, 1000)));
/// ```
///
/// # Panics
/// As [`rational_sci`].
pub fn rational_decimal(q: &Rational, digits: usize, rounding: Rounding) -> (String, Rational) {
    if *q.numer() == 0 {
        return ("0".into(), Rational::new());
    }
    let digits = digits.max(1);
    let negative = *q.numer() < 0;
    let a = Rational::from(q.abs_ref());
    // e = ⌊log10 a⌋: estimate from the binary size, then correct exactly
    let mut e = Magnitude::from_rational(&a).log10().floor() as i64;
    while a >= pow10(e + 1) {
        e += 1;
    }
    while a < pow10(e) {
        e -= 1;
    }
    let scaled = a * pow10(digits as i64 - 1 - e);
    // the rounding of |q| that gives the asked rounding of q
    let magnitude_up = match rounding {
        Rounding::Nearest => None,
        Rounding::Up => Some(!negative),
        Rounding::Down => Some(negative),
    };
    let (rem, floor) = scaled.fract_floor(Integer::new());
    let mut n = floor;
    let bump = match magnitude_up {
        Some(up) => up && *rem.numer() != 0,
        None => {
            let twice = Rational::from(&rem * 2u32);
            twice > 1 || (twice == 1 && n.is_odd())
        }
    };
    if bump {
        n += 1u32;
    }
    if n == Integer::from(Integer::u_pow_u(10, digits as u32)) {
        n /= 10u32;
        e += 1;
    }
    let mut value = Rational::from(n.clone()) * pow10(e + 1 - digits as i64);
    if negative {
        value = -value;
    }
    (scientific(negative, &n.to_string(), e), value)
}

/// A magnitude in decimal with `digits` significant digits, rounded as asked; its exponent is
/// never cut to the f64 range (`2^-5000` is `7.08e-1506`, not `0`).
pub fn magnitude_sci(m: Magnitude, digits: usize, rounding: Rounding) -> String {
    if m.is_zero() {
        return "0".into();
    }
    if m.is_infinite() {
        return "inf".into();
    }
    // a magnitude is a 53-bit mantissa times a power of two: exact at 53 bits
    float_sci(&m.to_float_up(53), Some(digits), rounding)
}

/// A measure — relative error, bound, tolerance, unit roundoff — with
/// [`MEASURE_DIGITS`] significant digits, rounded to nearest.
pub fn measure(m: Magnitude) -> String {
    magnitude_sci(m, MEASURE_DIGITS, Rounding::Nearest)
}

/// An upper bound with [`MEASURE_DIGITS`] significant digits, rounded up so that the printed
/// number is still a bound.
pub fn bound_up(m: Magnitude) -> String {
    magnitude_sci(m, MEASURE_DIGITS, Rounding::Up)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::parse_decimal;

    fn read_back(s: &str) -> Rational {
        match s.strip_prefix('-') {
            Some(rest) => -parse_decimal(rest).unwrap(),
            None => parse_decimal(s).unwrap(),
        }
    }

    #[test]
    fn roundtrip_digits_match_mpfr_formula() {
        // 1 + ⌈p log10 2⌉, with log10 2 = 0.30102999566398...; checked by hand for small p
        assert_eq!(roundtrip_digits(1), 2);
        assert_eq!(roundtrip_digits(10), 5); // 2^10 = 1024 > 10^3
        assert_eq!(roundtrip_digits(24), 9);
        assert_eq!(roundtrip_digits(64), 21);
        assert_eq!(roundtrip_digits(113), 36);
    }

    #[test]
    fn full_floats_read_back_the_same_bits() {
        for prec in [2u32, 24, 53, 64, 113, 200, 1024, 4096] {
            for text in [
                "0.1",
                "-2.718281828459045235360287",
                "1e-400",
                "3e9000",
                "7",
            ] {
                let x = Float::with_val(prec, Float::parse(text).unwrap());
                let s = float_full(&x);
                let back = Float::with_val(prec, Float::parse(&s).unwrap());
                assert_eq!(x, back, "{text} at {prec} bits printed as {s}");
            }
        }
        for x in [0.1, -1.0 / 3.0, 5e-324, f64::MAX, 1.0] {
            assert_eq!(f64_full(x).parse::<f64>().unwrap(), x);
        }
    }

    #[test]
    fn rational_rounding_directions_hold() {
        for (n, d) in [
            (1, 3),
            (-2, 3),
            (10, 11),
            (123456789, 1000),
            (-1, 7),
            (5, 1),
            (95, 10),
        ] {
            let q = Rational::from((n, d));
            for digits in 1..8 {
                let up = read_back(&rational_sci(&q, digits, Rounding::Up));
                let down = read_back(&rational_sci(&q, digits, Rounding::Down));
                let near = read_back(&rational_sci(&q, digits, Rounding::Nearest));
                assert!(down <= q && q <= up, "{q} at {digits} digits: {down} {up}");
                assert!(down <= near && near <= up);
                // one unit in the last place apart at most
                let ulp = Rational::from(&up - &down);
                let e = Magnitude::from_rational(&q).log10().floor() as i64;
                assert!(ulp <= pow10(e + 2 - digits as i64));
            }
        }
        assert_eq!(
            rational_sci(&Rational::from((95, 10)), 1, Rounding::Nearest),
            "1e1"
        );
        assert_eq!(
            rational_sci(&Rational::from((25, 10)), 1, Rounding::Nearest),
            "2e0"
        );
        assert_eq!(
            rational_sci(&Rational::from((35, 10)), 1, Rounding::Nearest),
            "4e0"
        );
    }

    #[test]
    fn magnitudes_keep_their_exponent() {
        // 2^-5000 = 7.07981126...e-1506 (Python: Decimal(2)**-5000)
        assert_eq!(measure(Magnitude::pow2(-5000)), "7.07981e-1506");
        assert_eq!(measure(Magnitude::ZERO), "0");
        assert_eq!(measure(Magnitude::INFINITY), "inf");
        let m = Magnitude::from_f64(1.24835174e-14);
        assert_eq!(measure(m), "1.24835e-14");
        assert_eq!(bound_up(m), "1.24836e-14");
    }
}
