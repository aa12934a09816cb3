//! Reading the numbers a user types, exactly: the one grammar of every numeric option and
//! numeric file entry (`--root`, `--at`, `--shift`, `--scale`, `--centre`, `--split-at`,
//! `--tol`, `--drop-below`, aircraft constants, ...).
//!
//! A number is read as an exact rational (or a Gaussian rational, where the option takes a
//! complex value) and only then rounded, **once**, into the working field by its
//! `from_rational` / [`ConvertExact::from_rational_parts`](super::ConvertExact) — or kept
//! exact over Q. Nothing passes through a binary float on the way in, so `2/3` over Q is
//! exactly 2/3, `0.1` over Q is exactly 1/10, and `1e-400` is not lost below the f64 range.
//!
//! # Grammar
//!
//! ```text
//! rational := sign? unsigned ( "/" unsigned )?      -- spaces allowed around "/"
//! unsigned := decimal                                -- 12, 0.1, .5, 5., 1.5e-3, 2E+10
//! sign     := "+" | "-"
//! complex  := term ( ("+" | "-") term )*            -- optionally in one pair of ( )
//! term     := rational | rational "*" I | I "*" rational | I   (I or i, the imaginary unit)
//! ```
//!
//! `nan`, `inf` and `infinity` are refused with a message saying so. Decimal exponents and
//! digit counts are bounded as in [`parse_decimal`] (bounded work on hostile input).

use super::parse_decimal;
use crate::error::{Error, Result};
use rug::Rational;

/// Parses an exact rational number: `2/3`, `-0.1`, `1e-400`, `-1.5e3`, `+7`, `3 / 4`.
///
/// ```
/// use hensel_lab::domain::parse_rational;
/// use rug::Rational;
/// assert_eq!(parse_rational("2/3").unwrap(), Rational::from((2, 3)));
/// assert_eq!(parse_rational("-0.1").unwrap(), Rational::from((-1, 10)));
/// assert_eq!(parse_rational("-1.5e3").unwrap(), Rational::from(-1500));
/// assert!(parse_rational("nan").is_err() && parse_rational("1/0").is_err());
/// ```
///
/// # Errors
/// A message (without the option's name: the caller adds it, see [`read_rational`]) saying
/// what is wrong with the text.
pub fn parse_rational(text: &str) -> std::result::Result<Rational, String> {
    let t = text.trim();
    if t.is_empty() {
        return Err("no number given".into());
    }
    let (negative, body) = match t.as_bytes()[0] {
        b'-' => (true, t[1..].trim_start()),
        b'+' => (false, t[1..].trim_start()),
        _ => (false, t),
    };
    refuse_non_finite(body)?;
    let value = match body.split_once('/') {
        Some((n, d)) => {
            let n = unsigned(n.trim())?;
            let d = unsigned(d.trim())?;
            if *d.numer() == 0 {
                return Err("the denominator is zero".into());
            }
            n / d
        }
        None => unsigned(body)?,
    };
    Ok(if negative { -value } else { value })
}

/// Parses an exact Gaussian rational `(re, im)`: any [`parse_rational`] number, or a sum of
/// real and imaginary terms such as `-0.16 + 3.5*I`, `2/3 - 1/7*I`, `I`, `-I`, `3*i`,
/// `(1 + 2*I)`.
///
/// ```
/// use hensel_lab::domain::parse_gaussian;
/// use rug::Rational;
/// let (re, im) = parse_gaussian("-0.16 + 3.5*I").unwrap();
/// assert_eq!(re, Rational::from((-4, 25)));
/// assert_eq!(im, Rational::from((7, 2)));
/// assert_eq!(parse_gaussian("2/3").unwrap(), (Rational::from((2, 3)), Rational::new()));
/// assert_eq!(parse_gaussian("-I").unwrap(), (Rational::new(), Rational::from(-1)));
/// assert!(parse_gaussian("1 + 2*J").is_err());
/// ```
///
/// # Errors
/// A message saying which part of the text is not a number.
pub fn parse_gaussian(text: &str) -> std::result::Result<(Rational, Rational), String> {
    let mut t = text.trim();
    if let Some(inner) = t.strip_prefix('(').and_then(|s| s.strip_suffix(')')) {
        t = inner.trim();
    }
    if t.is_empty() {
        return Err("no number given".into());
    }
    let mut re = Rational::new();
    let mut im = Rational::new();
    for term in split_terms(t) {
        let (negative, body) = match term.as_bytes().first() {
            Some(b'-') => (true, term[1..].trim()),
            Some(b'+') => (false, term[1..].trim()),
            _ => (false, term),
        };
        if body.is_empty() {
            return Err(format!("'{t}': a sign without a number"));
        }
        let (value, imaginary) = gaussian_term(body)?;
        let value = if negative { -value } else { value };
        if imaginary {
            im += value;
        } else {
            re += value;
        }
    }
    Ok((re, im))
}

/// [`parse_rational`] with the error naming `what` (an option such as `--root`, or a file
/// field) and the offending text.
///
/// ```
/// use hensel_lab::domain::read_rational;
/// let e = read_rational("0.1.2", "--scale").unwrap_err().to_string();
/// assert!(e.contains("--scale") && e.contains("'0.1.2'"), "{e}");
/// ```
///
/// # Errors
/// [`Error::InvalidInput`] naming `what` and the text.
pub fn read_rational(text: &str, what: &str) -> Result<Rational> {
    parse_rational(text)
        .map_err(|m| Error::invalid(format!("{what}: '{text}' is not a number: {m}")))
}

/// [`parse_gaussian`] with the error naming `what` and the offending text.
///
/// # Errors
/// [`Error::InvalidInput`] naming `what` and the text.
pub fn read_gaussian(text: &str, what: &str) -> Result<(Rational, Rational)> {
    parse_gaussian(text)
        .map_err(|m| Error::invalid(format!("{what}: '{text}' is not a number: {m}")))
}

/// An unsigned decimal, with NaN and infinities named as such.
fn unsigned(s: &str) -> std::result::Result<Rational, String> {
    refuse_non_finite(s)?;
    if s.starts_with(['+', '-']) {
        return Err(format!(
            "'{s}': a sign belongs in front of the whole number"
        ));
    }
    parse_decimal(s)
}

fn refuse_non_finite(s: &str) -> std::result::Result<(), String> {
    let lower = s.to_ascii_lowercase();
    if matches!(lower.as_str(), "nan" | "inf" | "infinity") {
        return Err(format!(
            "'{s}' is not a finite number (NaN and infinities are refused)"
        ));
    }
    Ok(())
}

/// Splits at the top-level `+` / `-` signs (not those of a decimal exponent such as `1e-3`),
/// each term keeping its sign.
fn split_terms(t: &str) -> Vec<&str> {
    let bytes = t.as_bytes();
    let mut terms = Vec::new();
    let mut start = 0;
    for i in 1..bytes.len() {
        let c = bytes[i];
        if (c == b'+' || c == b'-') && !matches!(bytes[i - 1], b'e' | b'E') {
            // a sign right after another operator (`* -2`, `/ -3`) belongs to the number
            let before = t[start..i].trim_end();
            if before.is_empty() || before.ends_with(['*', '/', '+', '-']) {
                continue;
            }
            terms.push(t[start..i].trim());
            start = i;
        }
    }
    terms.push(t[start..].trim());
    terms
}

/// One term of a complex number: `(value, is_imaginary)`.
fn gaussian_term(body: &str) -> std::result::Result<(Rational, bool), String> {
    let is_unit = |s: &str| matches!(s.trim(), "I" | "i");
    if is_unit(body) {
        return Ok((Rational::from(1), true));
    }
    if let Some((a, b)) = body.rsplit_once('*') {
        if is_unit(b) {
            return Ok((parse_rational(a)?, true));
        }
        if let Some((u, rest)) = body.split_once('*')
            && is_unit(u)
        {
            return Ok((parse_rational(rest)?, true));
        }
        return Err(format!(
            "'{body}' is neither a number nor a number times the imaginary unit I"
        ));
    }
    if body.ends_with(['I', 'i']) && !body.to_ascii_lowercase().ends_with("inf") {
        return Err(format!(
            "'{body}': write the imaginary part as a number times I, e.g. 3*I"
        ));
    }
    Ok((parse_rational(body)?, false))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rug::Integer;

    /// 10^k as an exact rational, built without the parser.
    fn ten_pow(k: i32) -> Rational {
        let p = Integer::from(Integer::u_pow_u(10, k.unsigned_abs()));
        if k >= 0 {
            Rational::from(p)
        } else {
            Rational::from((Integer::from(1), p))
        }
    }

    #[test]
    fn integers_fractions_decimals_and_scientific_are_exact() {
        let cases: Vec<(&str, Rational)> = vec![
            ("0", Rational::new()),
            ("-0", Rational::new()),
            ("42", Rational::from(42)),
            ("+42", Rational::from(42)),
            ("2/3", Rational::from((2, 3))),
            ("-2/3", Rational::from((-2, 3))),
            (" 4 / 6 ", Rational::from((2, 3))),
            ("0.1", Rational::from((1, 10))),
            ("-.5", Rational::from((-1, 2))),
            ("5.", Rational::from(5)),
            ("-1.5e3", Rational::from(-1500)),
            ("2E+10", Rational::from(20_000_000_000i64)),
            ("1.5/0.5", Rational::from(3)),
            ("1e-400", ten_pow(-400)),
            ("-3e-400", -Rational::from(3) * ten_pow(-400)),
            ("1e400", ten_pow(400)),
            (
                "0.19046395263182608",
                Rational::from((
                    Integer::from(19046395263182608i64),
                    ten_pow(17).numer().clone(),
                )),
            ),
        ];
        for (text, want) in cases {
            assert_eq!(parse_rational(text).unwrap(), want, "{text}");
        }
    }

    #[test]
    fn malformed_numbers_are_refused_with_a_reason() {
        for bad in [
            "",
            " ",
            "-",
            "+",
            "abc",
            "1.2.3",
            "1/2/3",
            "1/0",
            "2/-3",
            "--1",
            "1e",
            "e5",
            "0x10",
            "1,5",
            "nan",
            "NaN",
            "-inf",
            "inf",
            "Infinity",
            "1/inf",
            "2*3",
            "1e999999999",
        ] {
            assert!(parse_rational(bad).is_err(), "{bad:?} was accepted");
        }
        assert!(parse_rational("nan").unwrap_err().contains("NaN"));
        assert!(parse_rational("1/0").unwrap_err().contains("zero"));
    }

    #[test]
    fn complex_forms() {
        let q = |n: i64, d: i64| Rational::from((n, d));
        let cases: Vec<(&str, (Rational, Rational))> = vec![
            ("2/3", (q(2, 3), q(0, 1))),
            ("-0.003371", (q(-3371, 1_000_000), q(0, 1))),
            ("-0.1592 + 3.504*I", (q(-1592, 10_000), q(3504, 1000))),
            ("1e-3 - 2e-3*I", (q(1, 1000), q(-2, 1000))),
            ("1e-3-2e-3*I", (q(1, 1000), q(-2, 1000))),
            ("I", (q(0, 1), q(1, 1))),
            ("-I", (q(0, 1), q(-1, 1))),
            ("3*i", (q(0, 1), q(3, 1))),
            ("I*2/3", (q(0, 1), q(2, 3))),
            ("(1 + 2*I)", (q(1, 1), q(2, 1))),
            ("2/3*I + 1/7", (q(1, 7), q(2, 3))),
            ("-1/7 - 1/7*I", (q(-1, 7), q(-1, 7))),
        ];
        for (text, want) in cases {
            assert_eq!(parse_gaussian(text).unwrap(), want, "{text}");
        }
        for bad in ["", "1 +", "2*J", "3I", "1 + nan*I", "I*I*2", "(1 + 2*I"] {
            assert!(parse_gaussian(bad).is_err(), "{bad:?} was accepted");
        }
    }

    #[test]
    fn one_rounding_into_mpfr_is_the_correct_rounding() {
        use crate::domain::{MpfrField, NumericRing};
        use rug::Float;
        use rug::float::Round;
        for bits in [2u32, 24, 53, 100, 256, 2000] {
            let field = MpfrField::new(bits);
            for (text, exact) in [
                ("0.1", Rational::from((1, 10))),
                ("2/3", Rational::from((2, 3))),
                ("-1e-400", -ten_pow(-400)),
            ] {
                let got = field.from_rational(&parse_rational(text).unwrap());
                let (want, _) = Float::with_val_round(bits, &exact, Round::Nearest);
                assert_eq!(got, want, "{text} at {bits} bits");
            }
        }
    }

    #[test]
    fn errors_name_the_option_and_the_text() {
        let e = read_rational("1/x", "--shift f_plus").unwrap_err();
        assert!(matches!(e, Error::InvalidInput(_)));
        let e = e.to_string();
        assert!(e.contains("--shift f_plus") && e.contains("'1/x'"), "{e}");
        let e = read_gaussian("1 + 2*J", "--root").unwrap_err().to_string();
        assert!(e.contains("--root") && e.contains("'1 + 2*J'"), "{e}");
    }
}
