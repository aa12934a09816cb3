//! Midpoint–radius ball arithmetic: [`BallMpfrField`] (MPFR midpoints at any precision) and
//! [`BallF64Field`] (f64 midpoints), both with [`Magnitude`] radii.
//!
//! # The enclosure property
//!
//! An element `[m ± r]` stands for the closed interval `[m − r, m + r]` of real numbers. Every
//! operation is *rigorous*: for every choice of exact real points inside the input balls, the
//! exact result of the operation on those points lies in the output ball. The radius of a
//! result is the propagated input radii plus a bound on the rounding error of the midpoint,
//! all computed with the upward-rounded magnitude operations (`add_up`, `mul_up`, `div_up`,
//! `sqrt_up`, `from_float_up`, ...; see [`Magnitude`]). A midpoint that was computed exactly
//! (MPFR's ternary value is zero, or an exact f64 error-free transformation shows it) adds no
//! rounding term.
//!
//! A ball whose midpoint is not finite (an overflow, or NaN from `∞ − ∞`) always has an
//! infinite radius: it encloses every real, and no finite answer is ever read from it.
//!
//! # How balls meet the generic algorithms
//!
//! * [`Ring::error_radius`] is the radius, so [`super::ZeroTest::decide`] answers
//!   `Undecided` for a ball that straddles the threshold; the algorithms turn that into
//!   [`Error::InsufficientPrecision`], and [`with_increasing_precision`] retries with more
//!   bits.
//! * [`Field::try_inv`] of a ball that contains zero (but is not the exact zero) is
//!   [`Error::InsufficientPrecision`]: the quotient is unbounded.
//! * [`Ring::is_zero`] is structural (midpoint 0 **and** radius 0), as for every field: it
//!   keeps containers canonical and decides nothing about the enclosed number.
//! * [`RealField::lt`] and [`RealField::sign`] compare **midpoints** (an ordering the root
//!   finders can sort by, not a certified comparison); use `contains_zero` or the zero-test
//!   policy for certified answers. [`RealField::abs`] is a rigorous ball.
//! * [`ConvertExact::to_rational_parts`] reads back the **midpoint** exactly (the radius is
//!   dropped), so the generic [`super::convert`] between ball fields converts midpoints; use
//!   [`BallMpfrField::round_ball`], [`BallMpfrField::from_f64_ball`] and
//!   [`BallF64Field::from_mpfr_ball`] to change precision while keeping the enclosure.
//! * Square roots ([`BallMpfrField::sqrt`], [`BallF64Field::sqrt`], behind the
//!   `SquareRoots` trait of the extended Hensel construction) exist for balls inside
//!   `[0, ∞)`; a ball that contains any negative number gives `None` (its square root is not
//!   certainly real), see [`BallMpfrField::sqrt`].
//!
//! [`Ring::error_radius`]: super::NumericRing::error_radius
//! [`Ring::is_zero`]: super::Ring::is_zero
//! [`Field::try_inv`]: super::Field::try_inv
//! [`RealField::lt`]: super::RealField::lt
//! [`RealField::sign`]: super::RealField::sign
//! [`RealField::abs`]: super::RealField::abs
//! [`ConvertExact::to_rational_parts`]: super::ConvertExact::to_rational_parts
//! [`Error::InsufficientPrecision`]: crate::error::Error::InsufficientPrecision

mod driver;
mod f64_ball;
mod mpfr_ball;

pub use driver::with_increasing_precision;
pub use f64_ball::{BallF64Field, F64Ball};
pub use mpfr_ball::{BallMpfrField, MpfrBall};

use super::Magnitude;
use rug::Rational;

/// Radius sums that stay exact when one term is zero ([`Magnitude::add_up`] always widens,
/// which would make `−(−a)` or `|a|` grow the radius of an exact-op result).
trait RadiusSum {
    /// An upper bound of `self + other`, exactly `self` (or `other`) when the other is zero.
    fn plus(self, other: Magnitude) -> Magnitude;
}

impl RadiusSum for Magnitude {
    fn plus(self, other: Magnitude) -> Magnitude {
        if other.is_zero() {
            self
        } else if self.is_zero() {
            other
        } else {
            self.add_up(other)
        }
    }
}

/// `log2(|mid| / rad)`: `+∞` for an exact non-zero ball or the exact zero, `−∞` for a ball
/// centred at zero with a positive radius (or an infinite radius).
fn accuracy_bits(mid_mag: Magnitude, rad: Magnitude) -> f64 {
    if rad.is_zero() {
        return f64::INFINITY;
    }
    if mid_mag.is_zero() || rad.is_infinite() {
        return f64::NEG_INFINITY;
    }
    mid_mag.log2() - rad.log2()
}

/// The exact interval `[mid − rad, mid + rad]` (`None` for an infinite radius).
fn interval(mid: &Rational, rad: Magnitude) -> Option<(Rational, Rational)> {
    let r = rad.to_rational()?;
    Some((Rational::from(mid - &r), Rational::from(mid + &r)))
}

/// True when the exact interval `[mid − rad, mid + rad]` contains `x`.
fn interval_contains(mid: &Rational, rad: Magnitude, x: &Rational) -> bool {
    match rad.to_rational() {
        None => true,
        Some(r) => Rational::from(x - mid).abs() <= r,
    }
}
