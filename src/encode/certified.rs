//! Certificates as decimal statements that hold after printing.
//!
//! A disc `|z − c| ≤ r` (or a ball `|x − m| ≤ r`) computed in binary is a promise about the
//! binary centre. Once the centre is printed with finitely many decimal digits it moves; the
//! printed radius must cover that move and round upward, so that the *printed* statement —
//! the decimal centre read back exactly, the decimal radius read back exactly — still
//! contains the value: `r_printed ≥ r + |c_printed − c|`.
//!
//! ```
//! use hensel_lab::domain::Magnitude;
//! use hensel_lab::encode::certified::disc;
//! use rug::Rational;
//! // the centre 10/11 (say, a root found to 1e-41) printed with 30 digits moves by up to 5e-31:
//! // the radius printed covers the move
//! let c = disc(&Rational::from((10, 11)), &Rational::new(), Magnitude::from_f64(1e-41), 30);
//! assert_eq!(c.re, "9.09090909090909090909090909091e-1");
//! assert_eq!(c.im, "0");
//! assert_eq!(c.radius, "9.09091e-32");
//! ```

use super::number::{MEASURE_DIGITS, Rounding, magnitude_sci, rational_decimal, roundtrip_digits};
use crate::domain::{ConvertExact, Magnitude};
use rug::{Integer, Rational};

/// How many significant decimal digits a printed disc certifies for every point in it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum CertifiedDigits {
    /// At least this many: `radius / (|centre| − radius) ≤ 10^-d`, a floor (never rounded
    /// up). `AtLeast(0)` claims nothing: it is also what a disc with `2·radius > |centre|`
    /// gets (one that may reach the origin, or hold points more than twice as far from the
    /// centre as the centre is from 0); from 1 on, the bound holds.
    AtLeast(u32),
    /// The radius is zero: the centre is the value.
    Exact,
}

impl CertifiedDigits {
    /// True when at least `target` digits are certified.
    pub fn reaches(self, target: u32) -> bool {
        match self {
            CertifiedDigits::Exact => true,
            CertifiedDigits::AtLeast(d) => d >= target,
        }
    }
}

impl std::fmt::Display for CertifiedDigits {
    /// `"exact"` or the floor, e.g. `"30"`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CertifiedDigits::Exact => f.write_str("exact"),
            CertifiedDigits::AtLeast(d) => write!(f, "{d}"),
        }
    }
}

/// A printed disc `|z − (re + i·im)| ≤ radius`: every string is a decimal that, read back
/// exactly, gives a disc containing the binary one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PrintedDisc {
    /// The real part of the centre, rounded to nearest.
    pub re: String,
    /// The imaginary part of the centre (`"0"` for a real centre).
    pub im: String,
    /// The radius, widened by the decimal rounding of the centre and rounded upward.
    pub radius: String,
    /// The relative accuracy the printed disc certifies, computed exactly from the printed
    /// decimals.
    pub digits: CertifiedDigits,
}

/// A printed ball `|x − mid| ≤ radius` (see [`PrintedDisc`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PrintedBall {
    /// The midpoint, rounded to nearest.
    pub mid: String,
    /// The radius, widened by the decimal rounding of the midpoint and rounded upward.
    pub radius: String,
}

impl std::fmt::Display for PrintedBall {
    /// `mid ± radius`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} ± {}", self.mid, self.radius)
    }
}

/// The exact value of a decimal in this module's scientific form (`[-]d[.ddd]e[-]N` or `0`);
/// `None` for `inf`/`nan`.
fn scientific_value(s: &str) -> Option<Rational> {
    let (negative, body) = match s.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, s),
    };
    if body == "0" {
        return Some(Rational::new());
    }
    let (mant, exp) = body.split_once('e')?;
    let exp: i64 = exp.parse().ok()?;
    let (int_part, frac_part) = mant.split_once('.').unwrap_or((mant, ""));
    let digits: Integer = format!("{int_part}{frac_part}").parse().ok()?;
    let shift = exp - frac_part.len() as i64;
    let ten = Integer::from(Integer::u_pow_u(10, shift.unsigned_abs().try_into().ok()?));
    let v = if shift >= 0 {
        Rational::from(digits * ten)
    } else {
        Rational::from((digits, ten))
    };
    Some(if negative { -v } else { v })
}

/// `x` printed to `digits` significant digits and the exact size of the move.
fn print_with_move(x: &Rational, digits: usize) -> (String, Rational, Magnitude) {
    let (s, printed) = rational_decimal(x, digits, Rounding::Nearest);
    let moved = Rational::from(&printed - x);
    (s, printed, Magnitude::from_rational_up(&moved))
}

/// The digits certified by the disc `|z − (re + i·im)| ≤ r` (exact rationals): the largest
/// `d` with `r·(10^d + 1) ≤ |re + i·im|`, i.e. `r / (|c| − r) ≤ 10^-d`.
///
/// ```
/// use hensel_lab::encode::certified::{CertifiedDigits, relative_digits};
/// use rug::Rational;
/// // |c| = 1, r = 1/1001: r·(10^3 + 1) = 1 ≤ 1, but r·(10^4 + 1) > 1
/// let d = relative_digits(&1.into(), &0.into(), &Rational::from((1, 1001)));
/// assert_eq!(d, CertifiedDigits::AtLeast(3));
/// assert_eq!(relative_digits(&1.into(), &0.into(), &0.into()), CertifiedDigits::Exact);
/// ```
pub fn relative_digits(re: &Rational, im: &Rational, r: &Rational) -> CertifiedDigits {
    if *r.numer() == 0 {
        return CertifiedDigits::Exact;
    }
    let c2 = Rational::from(re * re) + Rational::from(im * im);
    let r2 = Rational::from(r * r);
    let holds = |d: u32| {
        let t = Rational::from(Integer::from(Integer::u_pow_u(10, d)) + 1u32);
        Rational::from(&t * &t) * &r2 <= c2
    };
    if !holds(0) {
        return CertifiedDigits::AtLeast(0);
    }
    // estimate from the sizes, then settle exactly
    let est = (Magnitude::from_rational(&c2).log10() - Magnitude::from_rational(&r2).log10()) / 2.0;
    let mut d = if est.is_finite() {
        est.floor().clamp(0.0, f64::from(u32::MAX - 1)) as u32
    } else {
        0
    };
    while d > 0 && !holds(d) {
        d -= 1;
    }
    while holds(d + 1) {
        d += 1;
    }
    CertifiedDigits::AtLeast(d)
}

/// The disc `|z − (re + i·im)| ≤ radius` printed with `digits` significant digits in each
/// part of the centre and [`MEASURE_DIGITS`] in the radius, rounded up after adding the
/// moves of both parts (`|Δ| ≤ |Δre| + |Δim|`).
pub fn disc(re: &Rational, im: &Rational, radius: Magnitude, digits: usize) -> PrintedDisc {
    let (re_s, re_v, d_re) = print_with_move(re, digits);
    let (im_s, im_v, d_im) = print_with_move(im, digits);
    let widened = radius.add_up(d_re).add_up(d_im);
    let radius = magnitude_sci(widened, MEASURE_DIGITS, Rounding::Up);
    let digits = match scientific_value(&radius) {
        Some(r) => relative_digits(&re_v, &im_v, &r),
        None => CertifiedDigits::AtLeast(0), // an infinite radius certifies nothing
    };
    PrintedDisc {
        re: re_s,
        im: im_s,
        radius,
        digits,
    }
}

/// The ball `|x − mid| ≤ radius` printed with `digits` significant digits in the midpoint
/// (see [`disc`]).
pub fn ball(mid: &Rational, radius: Magnitude, digits: usize) -> PrintedBall {
    let (mid_s, _, moved) = print_with_move(mid, digits);
    PrintedBall {
        mid: mid_s,
        radius: magnitude_sci(radius.add_up(moved), MEASURE_DIGITS, Rounding::Up),
    }
}

/// A real element of a numeric field printed as a ball: the exact midpoint
/// ([`ConvertExact::to_rational_parts`]) with the digits that read its bits back
/// ([`roundtrip_digits`] of the field's precision; 17 for f64), and the element's error radius
/// ([`crate::domain::NumericRing::error_radius`]: a ball's radius, zero for a point value)
/// widened by the decimal move of the midpoint.
///
/// ```
/// use hensel_lab::domain::{BallMpfrField, NumericRing};
/// use hensel_lab::encode::certified::element_ball;
/// let f = BallMpfrField::new(20);
/// let third = f.from_rational(&rug::Rational::from((1, 3)));
/// let b = element_ball(&f, &third).unwrap();
/// assert_eq!(b.mid, "3.3333349e-1"); // 8 digits read the 20-bit midpoint back
/// // half an ulp, 2^-22 = 2.3841858e-7, plus the move |699051/2^21 − 0.33333349| = 2.279e-9
/// assert_eq!(b.radius, "2.40698e-7");
/// ```
///
/// # Errors
/// [`crate::Error::NotRepresentable`] for a non-finite midpoint.
pub fn element_ball<F: ConvertExact>(field: &F, a: &F::Element) -> crate::Result<PrintedBall> {
    let (mid, _) = field.to_rational_parts(a)?;
    let digits = roundtrip_digits(field.precision_bits().unwrap_or(53));
    Ok(ball(&mid, field.error_radius(a), digits))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_back(s: &str) -> Rational {
        let parsed = match s.strip_prefix('-') {
            Some(rest) => crate::domain::parse_decimal(rest).map(|q| -q),
            None => crate::domain::parse_decimal(s),
        };
        parsed.unwrap()
    }

    #[test]
    fn printed_discs_contain_the_binary_disc() {
        // the issue's case: centre 10/11 + 7e-41, radius 6.68e-41, printed with 30 digits
        let tiny = Rational::from((
            rug::Integer::from(7),
            rug::Integer::from(rug::Integer::u_pow_u(10, 41)),
        ));
        let c = Rational::from((10, 11)) + tiny;
        let r = Magnitude::from_f64(6.68e-41);
        let p = disc(&c, &Rational::new(), r, 30);
        let centre = read_back(&p.re);
        let radius = read_back(&p.radius);
        let truth = Rational::from((10, 11));
        assert!(Rational::from(&centre - &truth).abs() <= radius);
        // and the printed disc contains every point of the binary one
        let rr = r.to_rational().unwrap();
        assert!(Rational::from(&centre - &c).abs() + rr <= radius);
    }

    #[test]
    fn exact_centres_keep_the_radius() {
        let b = ball(&Rational::from((3, 8)), Magnitude::from_f64(0.5), 10);
        assert_eq!(b.mid, "3.75e-1");
        assert_eq!(b.radius, "5e-1");
        let d = disc(
            &Rational::from(-2),
            &Rational::from((1, 4)),
            Magnitude::ZERO,
            5,
        );
        assert_eq!(
            (d.re.as_str(), d.im.as_str(), d.radius.as_str()),
            ("-2e0", "2.5e-1", "0")
        );
    }
}
