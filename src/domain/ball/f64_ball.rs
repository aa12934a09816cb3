//! Balls with f64 midpoints: [`BallF64Field`] and its elements [`F64Ball`].
//!
//! # Rounding errors of f64 midpoints
//!
//! Hardware round-to-nearest errs by at most `2^-53·|fl(x)|` for a normal result and by at
//! most `2^-1075` (half the subnormal spacing) in the subnormal range, so
//! [`rounding_bound`] `= 2^-53·|r| + 2^-1074` (the second term only below `2^-1022`) bounds
//! every rounding. Exact results add nothing; exactness and, where cheap, the exact error are
//! found with error-free transformations:
//!
//! * sums: TwoSum gives the exact error of `a + b` for all finite operands;
//! * products: `fma(a, b, −p)` is the exact error of `p = a·b` when `|p| ≥ 2^-900` (the
//!   error's spacing is then far above the subnormal range);
//! * quotients and square roots: the residual `fma(−q, b, a)` (`fma(−s, s, x)`) is computed
//!   exactly when `|a| ≥ 2^-900` (`x ≥ 2^-900`); it is zero exactly when the operation was
//!   exact; otherwise [`rounding_bound`] is used.
//!
//! An overflow gives an infinite midpoint, and with it an infinite radius.

use super::{RadiusSum, accuracy_bits, interval, interval_contains};
use crate::domain::{ConvertExact, Field, Magnitude, MpfrBall, NumericRing, RealField, Ring};
use crate::error::{Error, Result};
use rug::float::Round;
use rug::{Float, Rational};
use std::cmp::Ordering;
use std::fmt;

/// Below this size the error-free transformations of products, quotients and square roots
/// are not trusted (their error terms could fall into the subnormal range).
const SAFE_TINY: f64 = f64::from_bits((1023 - 900) << 52); // 2^-900

/// A real ball `[mid ± rad]` with an f64 midpoint and a [`Magnitude`] radius (the radius may
/// exceed the f64 range).
///
/// ```
/// use hensel_lab::domain::{F64Ball, Magnitude};
/// let b = F64Ball::new(0.5, Magnitude::from_f64(0.25));
/// assert!(b.contains(&rug::Rational::from((3, 4))));
/// assert!(!b.contains(&rug::Rational::from(1)));
/// assert_eq!(b.to_string_with_radius(), "5e-1 ± 2.5e-1");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct F64Ball {
    mid: f64,
    rad: Magnitude,
}

impl F64Ball {
    /// The ball `[mid ± rad]`; a midpoint that is not finite gets an infinite radius.
    pub fn new(mid: f64, rad: Magnitude) -> F64Ball {
        let rad = if mid.is_finite() {
            rad
        } else {
            Magnitude::INFINITY
        };
        F64Ball { mid, rad }
    }

    /// The exact point `x` (radius zero; an infinite radius if `x` is not finite).
    pub fn exact(x: f64) -> F64Ball {
        F64Ball::new(x, Magnitude::ZERO)
    }

    /// The midpoint.
    pub fn mid(&self) -> f64 {
        self.mid
    }

    /// The radius.
    pub fn rad(&self) -> Magnitude {
        self.rad
    }

    /// True when the midpoint is finite (and so the radius may be finite).
    pub fn is_finite(&self) -> bool {
        self.mid.is_finite() && !self.rad.is_infinite()
    }

    /// True when the ball contains zero, decided exactly (`|mid| ≤ rad`).
    pub fn contains_zero(&self) -> bool {
        !self.mid.is_finite() || Magnitude::from_f64(self.mid) <= self.rad
    }

    /// True when the ball contains the rational `x`, decided exactly.
    pub fn contains(&self, x: &Rational) -> bool {
        match Rational::from_f64(self.mid) {
            Some(m) => interval_contains(&m, self.rad, x),
            None => true,
        }
    }

    /// The exact end points `(mid − rad, mid + rad)` (`None` when the ball is not finite).
    pub fn endpoints(&self) -> Option<(Rational, Rational)> {
        interval(&Rational::from_f64(self.mid)?, self.rad)
    }

    /// The relative accuracy `log2(|mid| / rad)` in bits (`+∞` for an exact ball, `−∞` for a
    /// ball centred at 0 with a positive radius).
    pub fn relative_accuracy_bits(&self) -> f64 {
        accuracy_bits(Magnitude::from_f64(self.mid), self.rad)
    }

    /// `mid ± rad` as a decimal statement that holds ([`crate::encode::certified::ball`]):
    /// the midpoint with 17 digits (trailing zeros dropped), the radius widened by the decimal
    /// move of the midpoint and rounded up (6 digits).
    ///
    /// ```
    /// use hensel_lab::domain::{F64Ball, Magnitude};
    /// // 0.1 in f64 is 0.1000000000000000055511151231257827...: 17 digits print
    /// // 0.10000000000000001, which moves the midpoint by 4.4488848768742e-18, and the
    /// // radius covers it
    /// assert_eq!(
    ///     F64Ball::exact(0.1).to_string_with_radius(),
    ///     "1.0000000000000001e-1 ± 4.44889e-18"
    /// );
    /// ```
    pub fn to_string_with_radius(&self) -> String {
        match Rational::from_f64(self.mid) {
            Some(m) => crate::encode::certified::ball(&m, self.rad, 17).to_string(),
            None => format!("{} ± inf", self.mid),
        }
    }
}

/// `2^-53·|r|`, plus `2^-1074` below the normal range: bounds the error of any f64 rounding
/// to nearest whose result is `r` (infinite for a non-finite `r`).
fn rounding_bound(r: f64) -> Magnitude {
    if !r.is_finite() {
        return Magnitude::INFINITY;
    }
    let rel = Magnitude::from_f64(r).mul_up(Magnitude::pow2(-53));
    if r.abs() < f64::MIN_POSITIVE {
        rel.plus(Magnitude::pow2(-1074))
    } else {
        rel
    }
}

/// `(a + b, |exact error|)` by TwoSum (an infinite error if anything overflowed).
fn two_sum(a: f64, b: f64) -> (f64, Magnitude) {
    let s = a + b;
    if !s.is_finite() {
        return (s, Magnitude::INFINITY);
    }
    let bb = s - a;
    let err = (a - (s - bb)) + (b - bb);
    // from_f64 maps NaN/inf (an intermediate overflow) to infinity
    (s, Magnitude::from_f64(err))
}

/// `(a·b, error bound)`: the exact error by FMA in the safe range, else [`rounding_bound`].
fn two_prod(a: f64, b: f64) -> (f64, Magnitude) {
    let p = a * b;
    if a == 0.0 || b == 0.0 {
        return (p, Magnitude::ZERO);
    }
    if !p.is_finite() {
        return (p, Magnitude::INFINITY);
    }
    if p.abs() >= SAFE_TINY {
        (p, Magnitude::from_f64(a.mul_add(b, -p)))
    } else {
        (p, rounding_bound(p))
    }
}

/// Real balls with f64 midpoints (hardware rounding to nearest) and rigorous [`Magnitude`]
/// radii; see the [module documentation](crate::domain::ball).
///
/// ```
/// use hensel_lab::domain::{BallF64Field, Field, NumericRing, Ring};
/// let f = BallF64Field;
/// let tenth = f.from_rational(&rug::Rational::from((1, 10)));
/// assert_eq!(tenth.mid(), 0.1);
/// assert!(tenth.contains(&rug::Rational::from((1, 10))));
/// let s = f.add(&tenth, &f.from_rational(&rug::Rational::from((2, 10))));
/// assert!(s.contains(&rug::Rational::from((3, 10))));
/// assert_eq!(f.name(), "ball-f64");
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BallF64Field;

impl BallF64Field {
    /// An MPFR ball as an f64 ball: the midpoint correctly rounded (subnormals included), the
    /// exact rounding error added to the radius. Beyond the f64 range the ball is infinite.
    pub fn from_mpfr_ball(&self, x: &MpfrBall) -> F64Ball {
        match x.mid().to_rational() {
            Some(q) => {
                let b = self.from_rational(&q);
                F64Ball::new(b.mid, b.rad.plus(x.rad()))
            }
            None => F64Ball::new(f64::NAN, Magnitude::INFINITY),
        }
    }

    /// The square root of a ball inside `[0, ∞)`, or `None` when the ball contains a negative
    /// number or is not finite (the same rules as [`crate::domain::BallMpfrField::sqrt`]).
    ///
    /// ```
    /// use hensel_lab::domain::{BallF64Field, Ring};
    /// let s = BallF64Field.sqrt(&BallF64Field.from_i64(2)).unwrap();
    /// assert!(s.contains(&rug::Rational::from_f64(2f64.sqrt()).unwrap()));
    /// assert!(BallF64Field.sqrt(&BallF64Field.from_i64(-2)).is_none());
    /// ```
    pub fn sqrt(&self, a: &F64Ball) -> Option<F64Ball> {
        if !a.is_finite() || a.mid < 0.0 {
            return None;
        }
        if a.mid == 0.0 && a.rad.is_zero() {
            return Some(F64Ball::exact(0.0));
        }
        let m = Magnitude::from_f64(a.mid); // exact
        match a.rad.partial_cmp(&m)? {
            Ordering::Greater => None,
            Ordering::Equal => {
                // [0, 2·mid] inside [h ± h], h ≥ √(2·mid)/2
                let half = m.plus(a.rad).sqrt_up().mul_up(Magnitude::pow2(-1));
                let h = half.to_f64_up();
                Some(F64Ball::new(h, Magnitude::from_f64(h)))
            }
            Ordering::Less => {
                let den = m.sub_down(a.rad).sqrt_down().add_down(m.sqrt_down());
                let rad = a.rad.div_up(den);
                let s = a.mid.sqrt();
                let exact = a.mid >= SAFE_TINY && (-s).mul_add(s, a.mid) == 0.0;
                let err = if exact {
                    Magnitude::ZERO
                } else {
                    rounding_bound(s)
                };
                Some(F64Ball::new(s, rad.plus(err)))
            }
        }
    }

    /// Checks that `b` does not contain zero; returns `|mid|` and a lower bound of
    /// `|mid| − rad` (positive).
    fn invertible(&self, b: &F64Ball) -> Result<(Magnitude, Magnitude)> {
        if !b.mid.is_finite() {
            return Err(Error::NotRepresentable(format!(
                "the inverse of a non-finite ball {} in ball-f64",
                b.to_string_with_radius()
            )));
        }
        if b.mid == 0.0 && b.rad.is_zero() {
            return Err(Error::DivisionByZero(" in ball-f64".into()));
        }
        let m = Magnitude::from_f64(b.mid);
        let gap = m.sub_down(b.rad);
        if gap.is_zero() {
            return Err(Error::InsufficientPrecision {
                bits: 53,
                what: format!(
                    "division by the ball {}, which contains zero (or nearly touches it)",
                    b.to_string_with_radius()
                ),
            });
        }
        Ok((m, gap))
    }

    /// Error bound of the quotient `q = fl(a/b)`: zero when the residual shows it exact.
    fn quotient_error(a: f64, b: f64, q: f64) -> Magnitude {
        if a == 0.0 {
            return Magnitude::ZERO;
        }
        if a.abs() >= SAFE_TINY && q.is_finite() && (-q).mul_add(b, a) == 0.0 {
            Magnitude::ZERO
        } else {
            rounding_bound(q)
        }
    }

    /// The propagated radius of a product: `|a|·rb + |b|·ra + ra·rb`, rounded up.
    fn product_radius(a: &F64Ball, b: &F64Ball) -> Magnitude {
        Magnitude::from_f64(a.mid)
            .mul_up(b.rad)
            .plus(Magnitude::from_f64(b.mid).mul_up(a.rad))
            .plus(a.rad.mul_up(b.rad))
    }
}

impl Ring for BallF64Field {
    type Element = F64Ball;

    fn name(&self) -> String {
        "ball-f64".into()
    }
    fn zero(&self) -> F64Ball {
        F64Ball::exact(0.0)
    }
    fn one(&self) -> F64Ball {
        F64Ball::exact(1.0)
    }
    fn from_i64(&self, n: i64) -> F64Ball {
        let x = n as f64; // rounds to nearest
        // |n − x| < 2^11 is exact in i128 and in f64
        let err = (i128::from(n) - x as i128).unsigned_abs() as f64;
        F64Ball::new(x, Magnitude::from_f64(err))
    }
    fn from_i128(&self, n: i128) -> Self::Element {
        // one correct rounding (the default would round each 62-bit piece)
        self.from_rational(&rug::Rational::from(n))
    }

    fn add(&self, a: &F64Ball, b: &F64Ball) -> F64Ball {
        let (s, err) = two_sum(a.mid, b.mid);
        F64Ball::new(s, a.rad.plus(b.rad).plus(err))
    }
    fn sub(&self, a: &F64Ball, b: &F64Ball) -> F64Ball {
        let (s, err) = two_sum(a.mid, -b.mid);
        F64Ball::new(s, a.rad.plus(b.rad).plus(err))
    }
    fn mul(&self, a: &F64Ball, b: &F64Ball) -> F64Ball {
        let (p, err) = two_prod(a.mid, b.mid);
        F64Ball::new(p, Self::product_radius(a, b).plus(err))
    }
    fn neg(&self, a: &F64Ball) -> F64Ball {
        F64Ball::new(-a.mid, a.rad)
    }
    /// `acc + fl(a·b)` with the exact errors of both roundings (two roundings of the
    /// midpoint, both accounted for).
    fn mul_add_assign(&self, acc: &mut F64Ball, a: &F64Ball, b: &F64Ball) {
        let (p, e1) = two_prod(a.mid, b.mid);
        let (s, e2) = two_sum(acc.mid, p);
        let rad = acc.rad.plus(Self::product_radius(a, b)).plus(e1).plus(e2);
        *acc = F64Ball::new(s, rad);
    }
    fn is_zero(&self, a: &F64Ball) -> bool {
        a.mid == 0.0 && a.rad.is_zero()
    }
    fn is_one(&self, a: &F64Ball) -> bool {
        a.mid == 1.0 && a.rad.is_zero()
    }
    fn eq_exact(&self, a: &F64Ball, b: &F64Ball) -> bool {
        a.mid == b.mid && a.rad == b.rad
    }
    /// The midpoint, as [`crate::domain::F64Field`] prints it (the radius is not printed; use
    /// [`F64Ball::to_string_with_radius`]).
    fn fmt_element(&self, a: &F64Ball, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?}", a.mid)
    }
    fn is_negative_for_display(&self, a: &F64Ball) -> bool {
        a.mid < 0.0
    }
}

impl NumericRing for BallF64Field {
    fn is_exact(&self) -> bool {
        false
    }
    fn unit_roundoff(&self) -> Magnitude {
        Magnitude::pow2(-53)
    }
    /// The correctly rounded f64 (subnormals included) with the exact rounding error as the
    /// radius; an overflow gives an infinite ball.
    fn from_rational(&self, q: &Rational) -> F64Ball {
        let (mut f, dir) = Float::with_val_round(53, q, Round::Nearest);
        // IEEE subnormals: re-round in the subnormal range using the first ternary value
        f.subnormalize_ieee_round(dir, Round::Nearest);
        let x = f.to_f64();
        if !x.is_finite() {
            return F64Ball::new(x, Magnitude::INFINITY);
        }
        let back = Rational::from_f64(x).expect("finite");
        let err = Rational::from(q - &back);
        F64Ball::new(x, Magnitude::from_rational_up(&err))
    }
    /// `|mid|` (the radius is reported separately by [`NumericRing::error_radius`](crate::domain::NumericRing::error_radius)).
    fn magnitude(&self, a: &F64Ball) -> Magnitude {
        Magnitude::from_f64(a.mid)
    }
    fn error_radius(&self, a: &F64Ball) -> Magnitude {
        a.rad
    }
    /// The exact midpoint (radius zero; infinite for a non-finite midpoint).
    fn midpoint(&self, a: &F64Ball) -> F64Ball {
        F64Ball::exact(a.mid)
    }
    fn precision_bits(&self) -> Option<u32> {
        Some(53)
    }
}

impl Field for BallF64Field {
    /// # Errors
    /// [`Error::DivisionByZero`] for the exact zero; [`Error::InsufficientPrecision`] for any
    /// other ball that contains zero; [`Error::NotRepresentable`] for a non-finite ball.
    fn try_inv(&self, a: &F64Ball) -> Result<F64Ball> {
        let (m, gap) = self.invertible(a)?;
        let q = 1.0 / a.mid;
        let rad = a.rad.div_up(gap.mul_down(m));
        Ok(F64Ball::new(
            q,
            rad.plus(Self::quotient_error(1.0, a.mid, q)),
        ))
    }
    /// # Errors
    /// As [`Field::try_inv`] of `b`.
    fn try_div(&self, a: &F64Ball, b: &F64Ball) -> Result<F64Ball> {
        let (mb, gap) = self.invertible(b)?;
        let q = a.mid / b.mid;
        let num = a
            .rad
            .mul_up(mb)
            .plus(Magnitude::from_f64(a.mid).mul_up(b.rad));
        let rad = num.div_up(gap.mul_down(mb));
        Ok(F64Ball::new(
            q,
            rad.plus(Self::quotient_error(a.mid, b.mid, q)),
        ))
    }
}

impl ConvertExact for BallF64Field {
    /// The **midpoint**, exactly (the radius is dropped).
    ///
    /// # Errors
    /// [`Error::NotRepresentable`] for a non-finite midpoint.
    fn to_rational_parts(&self, a: &F64Ball) -> Result<(Rational, Rational)> {
        let re = Rational::from_f64(a.mid).ok_or_else(|| {
            Error::NotRepresentable(format!(
                "the ball {} is not finite",
                a.to_string_with_radius()
            ))
        })?;
        Ok((re, Rational::new()))
    }
    /// The correctly rounded midpoint with its exact rounding error as the radius.
    ///
    /// # Errors
    /// [`Error::NotRepresentable`] for a non-zero imaginary part or an overflow.
    fn from_rational_parts(&self, re: &Rational, im: &Rational) -> Result<F64Ball> {
        if *im.numer() != 0 {
            return Err(Error::NotRepresentable(format!(
                "the complex number {re} + {im}·i in the real field ball-f64"
            )));
        }
        let b = self.from_rational(re);
        if !b.is_finite() {
            return Err(Error::NotRepresentable(format!(
                "a rational of magnitude {} overflows ball-f64",
                Magnitude::from_rational(re)
            )));
        }
        Ok(b)
    }
}

impl RealField for BallF64Field {
    /// `[|mid| ± rad]`, which contains `|x|` for every `x` of the ball.
    fn abs(&self, a: &F64Ball) -> F64Ball {
        F64Ball::new(a.mid.abs(), a.rad)
    }
    /// Compares midpoints (not a certified comparison).
    fn lt(&self, a: &F64Ball, b: &F64Ball) -> bool {
        a.mid < b.mid
    }
    /// The sign of the midpoint (not a certified sign; see [`F64Ball::contains_zero`]).
    fn sign(&self, a: &F64Ball) -> i32 {
        if a.mid > 0.0 {
            1
        } else if a.mid < 0.0 {
            -1
        } else {
            0
        }
    }
    fn to_f64(&self, a: &F64Ball) -> f64 {
        a.mid
    }
    fn from_f64(&self, x: f64) -> Result<F64Ball> {
        if !x.is_finite() {
            return Err(Error::NotRepresentable(format!(
                "{x} is not a finite number"
            )));
        }
        Ok(F64Ball::exact(x))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn safe_tiny_is_two_to_minus_900() {
        assert_eq!(SAFE_TINY, 2f64.powi(-900));
    }

    #[test]
    fn exact_operations_add_no_radius() {
        let f = BallF64Field;
        let a = f.from_i64(3);
        let b = f.from_rational(&Rational::from((1, 4)));
        assert!(f.add(&a, &b).rad().is_zero());
        assert!(f.mul(&a, &b).rad().is_zero());
        assert!(f.try_div(&a, &f.from_i64(4)).unwrap().rad().is_zero());
        assert!(f.sqrt(&f.from_i64(9)).unwrap().rad().is_zero());
        let t = f.try_inv(&a).unwrap();
        assert!(!t.rad().is_zero());
        assert!(t.contains(&Rational::from((1, 3))));
        // i64 → f64 rounding is enclosed
        let big = f.from_i64(i64::MAX);
        assert!(big.contains(&Rational::from(i64::MAX)));
        assert!(!big.rad().is_zero());
    }

    #[test]
    fn division_by_a_ball_containing_zero() {
        let f = BallF64Field;
        let z = F64Ball::new(1e-10, Magnitude::from_f64(1e-9));
        assert!(matches!(
            f.try_inv(&z),
            Err(Error::InsufficientPrecision { bits: 53, .. })
        ));
        assert!(matches!(
            f.try_inv(&f.zero()),
            Err(Error::DivisionByZero(_))
        ));
        assert!(
            f.try_div(&f.one(), &F64Ball::new(2.0, Magnitude::from_f64(2.0)))
                .is_err()
        );
    }

    #[test]
    fn overflow_and_non_finite_inputs() {
        let f = BallF64Field;
        let big = F64Ball::exact(f64::MAX);
        let s = f.add(&big, &big);
        assert!(s.mid().is_infinite() && s.rad().is_infinite());
        assert!(f.mul(&big, &big).rad().is_infinite());
        assert!(f.from_f64(f64::NAN).is_err());
        assert!(matches!(f.try_inv(&s), Err(Error::NotRepresentable(_))));
        let huge = Rational::from(rug::Integer::from(1) << 2000);
        assert!(f.from_rational_parts(&huge, &Rational::new()).is_err());
        assert!(!f.from_rational(&huge).is_finite());
        assert!(F64Ball::new(f64::NAN, Magnitude::ZERO).rad().is_infinite());
    }

    #[test]
    fn subnormal_results_are_enclosed() {
        let f = BallF64Field;
        let tiny = F64Ball::exact(3.0 * 2f64.powi(-1074)); // 3 subnormal ulps
        let half = f.from_rational(&Rational::from((1, 2)));
        let p = f.mul(&tiny, &half); // 1.5 ulps: rounds to 2 ulps (ties to even)
        let exact = Rational::from_f64(tiny.mid()).unwrap() / 2u32;
        assert!(p.contains(&exact));
        assert!(!p.rad().is_zero());
        let q = f.try_div(&tiny, &f.from_i64(3)).unwrap(); // exact: 1 ulp
        assert_eq!(q.mid(), 2f64.powi(-1074));
        assert!(q.contains(&Rational::from_f64(2f64.powi(-1074)).unwrap()));
        // a product underflowing to zero still has a positive radius
        let z = f.mul(&tiny, &tiny);
        assert_eq!(z.mid(), 0.0);
        assert!(z.rad() >= Magnitude::pow2(-1074));
        // correct rounding into the subnormal range (no double rounding)
        // (1/2 + 2^-60) ulp: a 53-bit rounding first would make it an exact tie (→ 0)
        let ulp = Rational::from((1, rug::Integer::from(1) << 1074));
        let r = ulp * (Rational::from((1, 2)) + Rational::from((1, rug::Integer::from(1) << 60)));
        let b = f.from_rational(&r);
        assert_eq!(b.mid(), 2f64.powi(-1074));
        assert!(b.contains(&r));
    }
}
