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

use super::number::{MEASURE_DIGITS, Rounding, magnitude_sci, rational_sci};
use crate::domain::Magnitude;
use rug::Rational;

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
}

/// A printed ball `|x − mid| ≤ radius` (see [`PrintedDisc`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PrintedBall {
    /// The midpoint, rounded to nearest.
    pub mid: String,
    /// The radius, widened by the decimal rounding of the midpoint and rounded upward.
    pub radius: String,
}

/// The exact value of a decimal string written by [`rational_sci`].
fn read_back(s: &str) -> Rational {
    let parsed = match s.strip_prefix('-') {
        Some(rest) => crate::domain::parse_decimal(rest).map(|q| -q),
        None => crate::domain::parse_decimal(s),
    };
    // rational_sci writes only what parse_decimal reads
    parsed.unwrap_or_else(|e| unreachable!("encode::number wrote an unreadable decimal: {e}"))
}

/// `x` printed to `digits` significant digits and the exact size of the move.
fn print_with_move(x: &Rational, digits: usize) -> (String, Magnitude) {
    let s = rational_sci(x, digits, Rounding::Nearest);
    let moved = Rational::from(&read_back(&s) - x);
    (s, Magnitude::from_rational_up(&moved))
}

/// The disc `|z − (re + i·im)| ≤ radius` printed with `digits` significant digits in each
/// part of the centre and [`MEASURE_DIGITS`] in the radius, rounded up after adding the
/// moves of both parts (`|Δ| ≤ |Δre| + |Δim|`).
pub fn disc(re: &Rational, im: &Rational, radius: Magnitude, digits: usize) -> PrintedDisc {
    let (re_s, d_re) = print_with_move(re, digits);
    let (im_s, d_im) = print_with_move(im, digits);
    let widened = radius.add_up(d_re).add_up(d_im);
    PrintedDisc {
        re: re_s,
        im: im_s,
        radius: magnitude_sci(widened, MEASURE_DIGITS, Rounding::Up),
    }
}

/// The ball `|x − mid| ≤ radius` printed with `digits` significant digits in the midpoint
/// (see [`disc`]).
pub fn ball(mid: &Rational, radius: Magnitude, digits: usize) -> PrintedBall {
    let (mid_s, moved) = print_with_move(mid, digits);
    PrintedBall {
        mid: mid_s,
        radius: magnitude_sci(radius.add_up(moved), MEASURE_DIGITS, Rounding::Up),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
