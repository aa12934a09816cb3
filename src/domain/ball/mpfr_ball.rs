//! Balls with MPFR midpoints: [`BallMpfrField`] and its elements [`MpfrBall`].

use super::{RadiusSum, accuracy_bits, interval, interval_contains};
use crate::domain::mpfr::{MAX_PREC, MIN_PREC};
use crate::domain::{
    ConvertExact, F64Ball, Field, Magnitude, NumericRing, RealField, Ring, fmt_float,
};
use crate::error::{Error, Result};
use rug::float::Round;
use rug::{Float, Rational};
use std::cmp::Ordering;
use std::fmt;

/// A real ball `[mid ± rad]`: every real number within `rad` of the MPFR midpoint `mid`.
///
/// Built by the operations of [`BallMpfrField`] or directly with [`MpfrBall::new`]; see the
/// [module documentation](crate::domain::ball) for what the operations guarantee.
///
/// ```
/// use hensel_lab::domain::{Magnitude, MpfrBall};
/// let b = MpfrBall::new(rug::Float::with_val(64, 3), Magnitude::from_f64(0.25));
/// assert!(b.contains(&rug::Rational::from((13, 4))));
/// assert!(!b.contains_zero());
/// assert_eq!(b.relative_accuracy_bits(), (3.0f64 / 0.25).log2());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MpfrBall {
    mid: Float,
    rad: Magnitude,
}

impl MpfrBall {
    /// The ball `[mid ± rad]`, at the midpoint's own precision. A midpoint that is not finite
    /// gets an infinite radius (the ball encloses every real).
    pub fn new(mid: Float, rad: Magnitude) -> MpfrBall {
        let rad = if mid.is_finite() {
            rad
        } else {
            Magnitude::INFINITY
        };
        MpfrBall { mid, rad }
    }

    /// The exact point `x` (radius zero).
    pub fn exact(x: Float) -> MpfrBall {
        MpfrBall::new(x, Magnitude::ZERO)
    }

    /// The midpoint.
    pub fn mid(&self) -> &Float {
        &self.mid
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
        !matches!(self.rad.cmp_abs_float(&self.mid), Some(Ordering::Less))
    }

    /// True when the ball contains the rational `x`, decided exactly.
    pub fn contains(&self, x: &Rational) -> bool {
        match self.mid.to_rational() {
            Some(m) => interval_contains(&m, self.rad, x),
            None => true, // a non-finite midpoint: the radius is infinite
        }
    }

    /// The exact end points `(mid − rad, mid + rad)` (`None` when the ball is not finite).
    pub fn endpoints(&self) -> Option<(Rational, Rational)> {
        interval(&self.mid.to_rational()?, self.rad)
    }

    /// The relative accuracy `log2(|mid| / rad)` in bits: `+∞` for an exact ball, `−∞` for
    /// a ball centred at 0 with a positive radius.
    pub fn relative_accuracy_bits(&self) -> f64 {
        accuracy_bits(Magnitude::from_float(&self.mid), self.rad)
    }

    /// `mid ± rad` as a decimal statement that holds ([`crate::encode::certified::ball`]):
    /// the midpoint with the digits that read its bits back, the radius widened by the
    /// decimal move of the midpoint and rounded up (6 digits).
    ///
    /// ```
    /// use hensel_lab::domain::{BallMpfrField, NumericRing, Ring};
    /// let f = BallMpfrField::new(20);
    /// let third = f.from_rational(&rug::Rational::from((1, 3)));
    /// // the 20-bit midpoint 699051/2^21 = 0.333333492279..., printed with 8 digits; the
    /// // radius: half an ulp 2^-22 = 2.3841858e-7 plus the move 2.2790527e-9, rounded up
    /// assert_eq!(third.to_string_with_radius(), "3.3333349e-1 ± 2.40698e-7");
    /// ```
    pub fn to_string_with_radius(&self) -> String {
        match self.mid.to_rational() {
            Some(m) => {
                let digits = crate::encode::number::roundtrip_digits(self.mid.prec());
                crate::encode::certified::ball(&m, self.rad, digits).to_string()
            }
            None => format!("{} ± inf", self.mid),
        }
    }
}

/// A bound on `|x − fl(x)|` for an MPFR result `x` rounded to nearest at `x.prec()` bits with
/// ternary value `dir` (zero when the operation was exact).
///
/// Round to nearest errs by at most half an ulp, `2^(EXP(x) − p − 1) ≤ 2^-p·|x|` (MPFR's
/// exponent: `|x| ∈ [2^(EXP−1), 2^EXP)`). Near the bottom of MPFR's exponent range a result
/// may have underflowed (to zero or to the smallest positive float), so there an absolute
/// `2^emin` is added; an overflow to infinity gives an infinite bound.
fn rounding_error(x: &Float, dir: Ordering) -> Magnitude {
    if dir == Ordering::Equal {
        return Magnitude::ZERO;
    }
    if !x.is_finite() {
        return Magnitude::INFINITY;
    }
    let emin = i64::from(rug::float::exp_min());
    match x.get_exp() {
        None => Magnitude::pow2(emin),
        Some(e) => {
            let e = i64::from(e);
            let half_ulp = Magnitude::pow2(e - i64::from(x.prec()) - 1);
            if e <= emin + 1 {
                half_ulp.plus(Magnitude::pow2(emin))
            } else {
                half_ulp
            }
        }
    }
}

/// Real balls with `prec`-bit MPFR midpoints (rounded to nearest) and rigorous
/// [`Magnitude`] radii.
///
/// Every operation rounds the midpoint once to `prec` bits, whatever the precision of the
/// operands, and adds the rounding error to the radius.
///
/// ```
/// use hensel_lab::domain::{BallMpfrField, Field, NumericRing, Ring};
/// use rug::Rational;
/// let f = BallMpfrField::new(64);
/// let third = f.from_rational(&Rational::from((1, 3)));
/// assert!(!third.rad().is_zero()); // 1/3 is not a binary float
/// let one = f.mul(&third, &f.from_i64(3));
/// assert!(one.contains(&Rational::from(1))); // the exact product 1 is enclosed
/// // (1 + 2^-100) − 1 cannot be told apart from 0 at 64 bits: no inverse
/// let tiny = f.sub(&f.from_rational(&(Rational::from(1) + Rational::from((1, rug::Integer::from(1) << 100)))), &f.one());
/// assert!(f.try_inv(&tiny).is_err());
/// assert_eq!(f.name(), "ball:64");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BallMpfrField {
    prec: u32,
}

impl BallMpfrField {
    /// The field of balls with `prec`-bit midpoints.
    ///
    /// # Panics
    /// If `prec` is outside the MPFR range of [`crate::domain::MpfrField::try_new`] (use
    /// [`BallMpfrField::try_new`] for user input).
    pub fn new(prec: u32) -> Self {
        Self::try_new(prec).expect("MPFR precision out of range")
    }

    /// The field of balls with `prec`-bit midpoints, or an error naming the accepted range
    /// (the same as for [`crate::domain::MpfrField`]).
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when `prec` is outside `2..=2^24`.
    pub fn try_new(prec: u32) -> Result<Self> {
        if !(MIN_PREC..=MAX_PREC).contains(&prec) {
            return Err(Error::invalid(format!(
                "ball precision {prec} bits is outside {MIN_PREC}..={MAX_PREC}"
            )));
        }
        Ok(BallMpfrField { prec })
    }

    /// The midpoint precision in bits.
    pub fn prec(&self) -> u32 {
        self.prec
    }

    /// A ball from a midpoint result and its ternary value: the rounding error joins `rad`.
    fn ball(&self, (mid, dir): (Float, Ordering), rad: Magnitude) -> MpfrBall {
        let err = rounding_error(&mid, dir);
        MpfrBall::new(mid, rad.plus(err))
    }

    /// `x` rounded to this field's precision, with its rounding error added to the radius
    /// (a conversion between ball precisions that keeps the enclosure).
    ///
    /// ```
    /// use hensel_lab::domain::{BallMpfrField, NumericRing, Ring};
    /// let wide = BallMpfrField::new(200).from_rational(&rug::Rational::from((1, 3)));
    /// let narrow = BallMpfrField::new(10).round_ball(&wide);
    /// assert_eq!(narrow.mid().prec(), 10);
    /// assert!(narrow.contains(&rug::Rational::from((1, 3))));
    /// ```
    pub fn round_ball(&self, x: &MpfrBall) -> MpfrBall {
        self.ball(
            Float::with_val_round(self.prec, &x.mid, Round::Nearest),
            x.rad,
        )
    }

    /// An f64 ball as a ball of this field (exact for `prec ≥ 53`).
    pub fn from_f64_ball(&self, x: &F64Ball) -> MpfrBall {
        self.ball(
            Float::with_val_round(self.prec, x.mid(), Round::Nearest),
            x.rad(),
        )
    }

    /// The ball enclosing an MPFR point value (exact when `x` fits in `prec` bits).
    pub fn from_point(&self, x: &Float) -> MpfrBall {
        self.ball(
            Float::with_val_round(self.prec, x, Round::Nearest),
            Magnitude::ZERO,
        )
    }

    /// Checks that `b` does not contain zero and returns lower bounds of `|mid|` and of
    /// `|mid| − rad` (both positive).
    fn invertible(&self, b: &MpfrBall) -> Result<(Magnitude, Magnitude)> {
        if !b.mid.is_finite() {
            return Err(Error::NotRepresentable(format!(
                "the inverse of a non-finite ball {} in {}",
                b.to_string_with_radius(),
                self.name()
            )));
        }
        if b.mid.is_zero() && b.rad.is_zero() {
            return Err(Error::DivisionByZero(format!(" in {}", self.name())));
        }
        let lo = Magnitude::from_float_down(&b.mid);
        let gap = lo.sub_down(b.rad);
        if gap.is_zero() {
            return Err(Error::InsufficientPrecision {
                bits: self.prec,
                what: format!(
                    "division by the ball {}, which contains zero (or nearly touches it)",
                    b.to_string_with_radius()
                ),
            });
        }
        Ok((lo, gap))
    }

    /// The square root of a ball inside `[0, ∞)`, or `None` when the ball contains a negative
    /// number (or is not finite).
    ///
    /// # Algorithm
    /// For `0 < mid − rad`: midpoint `√mid` rounded once, radius
    /// `rad / (√(mid − rad) + √mid)` rounded up (the mean value theorem) plus the rounding
    /// error. For a ball touching zero (`mid − rad = 0`), the enclosure of `[0, √(mid + rad)]`
    /// is the ball `[h ± h]` with `h ≥ √(mid + rad)/2`.
    ///
    /// A ball straddling zero gives `None` rather than the square root of its non-negative
    /// part: the enclosed number may be negative, and then it has no real square root.
    ///
    /// ```
    /// use hensel_lab::domain::{BallMpfrField, Magnitude, MpfrBall, Ring};
    /// let f = BallMpfrField::new(80);
    /// let two = f.sqrt(&f.from_i64(4)).unwrap();
    /// assert_eq!(*two.mid(), 2);
    /// assert!(two.rad().is_zero());
    /// let straddling = MpfrBall::new(rug::Float::with_val(80, 0.1), Magnitude::from_f64(0.2));
    /// assert!(f.sqrt(&straddling).is_none());
    /// ```
    pub fn sqrt(&self, a: &MpfrBall) -> Option<MpfrBall> {
        if !a.is_finite() {
            return None;
        }
        if a.mid.is_zero() && a.rad.is_zero() {
            return Some(self.zero());
        }
        if a.mid.is_sign_negative() {
            return None;
        }
        match a.rad.cmp_abs_float(&a.mid)? {
            Ordering::Greater => None,
            Ordering::Equal => {
                // [0, 2·mid]: the ball [h ± h] with h ≥ √(2·mid)/2
                let top = Magnitude::from_float_up(&a.mid).plus(a.rad);
                let half = top.sqrt_up().mul_up(Magnitude::pow2(-1));
                let h = half.to_float_up(self.prec);
                let r = Magnitude::from_float_up(&h);
                Some(MpfrBall::new(h, r))
            }
            Ordering::Less => {
                let lo = Magnitude::from_float_down(&a.mid);
                let den = lo.sub_down(a.rad).sqrt_down().add_down(lo.sqrt_down());
                let rad = a.rad.div_up(den);
                Some(self.ball(
                    Float::with_val_round(self.prec, a.mid.sqrt_ref(), Round::Nearest),
                    rad,
                ))
            }
        }
    }

    /// The propagated radius of a product: `|a|·rb + |b|·ra + ra·rb`, rounded up.
    fn product_radius(a: &MpfrBall, b: &MpfrBall) -> Magnitude {
        let ma = Magnitude::from_float_up(&a.mid);
        let mb = Magnitude::from_float_up(&b.mid);
        ma.mul_up(b.rad)
            .plus(mb.mul_up(a.rad))
            .plus(a.rad.mul_up(b.rad))
    }
}

impl Ring for BallMpfrField {
    type Element = MpfrBall;

    fn name(&self) -> String {
        format!("ball:{}", self.prec)
    }
    fn zero(&self) -> MpfrBall {
        MpfrBall::exact(Float::new(self.prec))
    }
    fn one(&self) -> MpfrBall {
        MpfrBall::exact(Float::with_val(self.prec, 1))
    }
    fn from_i64(&self, n: i64) -> MpfrBall {
        self.ball(
            Float::with_val_round(self.prec, n, Round::Nearest),
            Magnitude::ZERO,
        )
    }
    fn from_i128(&self, n: i128) -> Self::Element {
        // one correct rounding (the default would round each 62-bit piece)
        self.from_rational(&rug::Rational::from(n))
    }

    fn add(&self, a: &MpfrBall, b: &MpfrBall) -> MpfrBall {
        self.ball(
            Float::with_val_round(self.prec, &a.mid + &b.mid, Round::Nearest),
            a.rad.plus(b.rad),
        )
    }
    fn sub(&self, a: &MpfrBall, b: &MpfrBall) -> MpfrBall {
        self.ball(
            Float::with_val_round(self.prec, &a.mid - &b.mid, Round::Nearest),
            a.rad.plus(b.rad),
        )
    }
    fn mul(&self, a: &MpfrBall, b: &MpfrBall) -> MpfrBall {
        self.ball(
            Float::with_val_round(self.prec, &a.mid * &b.mid, Round::Nearest),
            Self::product_radius(a, b),
        )
    }
    fn neg(&self, a: &MpfrBall) -> MpfrBall {
        self.ball(
            Float::with_val_round(self.prec, -&a.mid, Round::Nearest),
            a.rad,
        )
    }
    fn mul_add_assign(&self, acc: &mut MpfrBall, a: &MpfrBall, b: &MpfrBall) {
        // one fused rounding of acc + a·b
        let mid = Float::with_val_round(
            self.prec,
            a.mid.mul_add_ref(&b.mid, &acc.mid),
            Round::Nearest,
        );
        let rad = acc.rad.plus(Self::product_radius(a, b));
        *acc = self.ball(mid, rad);
    }
    fn is_zero(&self, a: &MpfrBall) -> bool {
        a.mid.is_zero() && a.rad.is_zero()
    }
    fn is_one(&self, a: &MpfrBall) -> bool {
        a.mid == 1 && a.rad.is_zero()
    }
    fn eq_exact(&self, a: &MpfrBall, b: &MpfrBall) -> bool {
        a.mid == b.mid && a.rad == b.rad
    }
    /// The midpoint at the field's precision (see [`crate::domain::MpfrField`]); the radius is
    /// not printed (use [`MpfrBall::to_string_with_radius`]).
    fn fmt_element(&self, a: &MpfrBall, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if a.mid.prec() == self.prec {
            fmt_float(&a.mid, f)
        } else {
            fmt_float(&Float::with_val(self.prec, &a.mid), f)
        }
    }
    fn is_negative_for_display(&self, a: &MpfrBall) -> bool {
        a.mid.is_sign_negative() && !a.mid.is_zero()
    }
}

impl NumericRing for BallMpfrField {
    fn is_exact(&self) -> bool {
        false
    }
    fn unit_roundoff(&self) -> Magnitude {
        Magnitude::pow2(-i64::from(self.prec))
    }
    fn from_rational(&self, q: &Rational) -> MpfrBall {
        self.ball(
            Float::with_val_round(self.prec, q, Round::Nearest),
            Magnitude::ZERO,
        )
    }
    /// `|mid|` (the radius is reported separately by [`NumericRing::error_radius`](crate::domain::NumericRing::error_radius)).
    fn magnitude(&self, a: &MpfrBall) -> Magnitude {
        Magnitude::from_float(&a.mid)
    }
    fn error_radius(&self, a: &MpfrBall) -> Magnitude {
        a.rad
    }
    /// The midpoint rounded to the field's precision, with only that rounding as radius.
    fn midpoint(&self, a: &MpfrBall) -> MpfrBall {
        self.from_point(&a.mid)
    }
    fn precision_bits(&self) -> Option<u32> {
        Some(self.prec())
    }
}

impl Field for BallMpfrField {
    /// # Errors
    /// [`Error::DivisionByZero`] for the exact zero; [`Error::InsufficientPrecision`] for any
    /// other ball that contains zero; [`Error::NotRepresentable`] for a non-finite ball.
    fn try_inv(&self, a: &MpfrBall) -> Result<MpfrBall> {
        let (lo, gap) = self.invertible(a)?;
        // |1/y − 1/m| = |y − m| / (|y|·|m|) ≤ r / ((|m| − r)·|m|)
        let rad = a.rad.div_up(gap.mul_down(lo));
        Ok(self.ball(
            Float::with_val_round(self.prec, a.mid.recip_ref(), Round::Nearest),
            rad,
        ))
    }
    /// # Errors
    /// As [`Field::try_inv`] of `b`.
    fn try_div(&self, a: &MpfrBall, b: &MpfrBall) -> Result<MpfrBall> {
        let (lo, gap) = self.invertible(b)?;
        // |x/y − ma/mb| = |δa·mb − ma·δb| / (|y|·|mb|) ≤ (ra·|mb| + |ma|·rb) / ((|mb| − rb)·|mb|)
        let num = a
            .rad
            .mul_up(Magnitude::from_float_up(&b.mid))
            .plus(Magnitude::from_float_up(&a.mid).mul_up(b.rad));
        let rad = num.div_up(gap.mul_down(lo));
        Ok(self.ball(
            Float::with_val_round(self.prec, &a.mid / &b.mid, Round::Nearest),
            rad,
        ))
    }
}

impl ConvertExact for BallMpfrField {
    /// The **midpoint**, exactly (the radius is dropped).
    ///
    /// # Errors
    /// [`Error::NotRepresentable`] for a non-finite midpoint.
    fn to_rational_parts(&self, a: &MpfrBall) -> Result<(Rational, Rational)> {
        let re = a.mid.to_rational().ok_or_else(|| {
            Error::NotRepresentable(format!(
                "the ball {} is not finite",
                a.to_string_with_radius()
            ))
        })?;
        Ok((re, Rational::new()))
    }
    /// The correctly rounded midpoint with its rounding error as the radius.
    ///
    /// # Errors
    /// [`Error::NotRepresentable`] for a non-zero imaginary part, or a value beyond MPFR's
    /// exponent range.
    fn from_rational_parts(&self, re: &Rational, im: &Rational) -> Result<MpfrBall> {
        if *im.numer() != 0 {
            return Err(Error::NotRepresentable(format!(
                "the complex number {re} + {im}·i in the real field {}",
                self.name()
            )));
        }
        let b = self.from_rational(re);
        if !b.is_finite() {
            return Err(Error::NotRepresentable(format!(
                "a rational of magnitude {} overflows {}",
                Magnitude::from_rational(re),
                self.name()
            )));
        }
        Ok(b)
    }
}

impl RealField for BallMpfrField {
    /// `[|mid| ± rad]`: it contains `|x|` for every `x` of the ball (`||x| − |mid|| ≤
    /// |x − mid|`), also when the ball straddles zero.
    fn abs(&self, a: &MpfrBall) -> MpfrBall {
        self.ball(
            Float::with_val_round(self.prec, a.mid.abs_ref(), Round::Nearest),
            a.rad,
        )
    }
    /// Compares midpoints (not a certified comparison).
    fn lt(&self, a: &MpfrBall, b: &MpfrBall) -> bool {
        a.mid < b.mid
    }
    /// The sign of the midpoint (not a certified sign; see [`MpfrBall::contains_zero`]).
    fn sign(&self, a: &MpfrBall) -> i32 {
        match a.mid.cmp0() {
            Some(Ordering::Less) => -1,
            Some(Ordering::Greater) => 1,
            _ => 0,
        }
    }
    /// The midpoint rounded to the nearest f64.
    fn to_f64(&self, a: &MpfrBall) -> f64 {
        a.mid.to_f64()
    }
    fn from_f64(&self, x: f64) -> Result<MpfrBall> {
        if !x.is_finite() {
            return Err(Error::NotRepresentable(format!(
                "{x} is not a finite number"
            )));
        }
        Ok(self.ball(
            Float::with_val_round(self.prec, x, Round::Nearest),
            Magnitude::ZERO,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pow2(e: i32) -> Rational {
        if e >= 0 {
            Rational::from(rug::Integer::from(1) << e as u32)
        } else {
            Rational::from((1, rug::Integer::from(1) << (-e) as u32))
        }
    }

    #[test]
    fn exact_operations_add_no_radius() {
        let f = BallMpfrField::new(53);
        let a = f.from_i64(3);
        let b = f.from_rational(&Rational::from((1, 4)));
        assert!(f.add(&a, &b).rad().is_zero());
        assert!(f.mul(&a, &b).rad().is_zero());
        assert!(f.try_div(&a, &f.from_i64(4)).unwrap().rad().is_zero());
        assert!(f.sqrt(&f.from_i64(9)).unwrap().rad().is_zero());
        // 1/3 is inexact: radius at most half an ulp of 0.333
        let t = f.try_inv(&a).unwrap();
        assert!(!t.rad().is_zero() && t.rad() <= Magnitude::pow2(-54));
        assert!(t.contains(&Rational::from((1, 3))));
    }

    #[test]
    fn division_by_a_ball_containing_zero() {
        let f = BallMpfrField::new(64);
        let z = MpfrBall::new(Float::with_val(64, 1e-10), Magnitude::from_f64(1e-9));
        assert!(matches!(
            f.try_inv(&z),
            Err(Error::InsufficientPrecision { bits: 64, .. })
        ));
        assert!(matches!(
            f.try_div(&f.one(), &z),
            Err(Error::InsufficientPrecision { .. })
        ));
        assert!(matches!(
            f.try_inv(&f.zero()),
            Err(Error::DivisionByZero(_))
        ));
        // touching zero: |mid| = rad
        let touch = MpfrBall::new(Float::with_val(64, 0.5), Magnitude::from_f64(0.5));
        assert!(touch.contains_zero());
        assert!(f.try_inv(&touch).is_err());
    }

    #[test]
    fn non_finite_inputs_are_errors_not_panics() {
        let f = BallMpfrField::new(64);
        assert!(f.from_f64(f64::NAN).is_err());
        assert!(f.from_f64(f64::INFINITY).is_err());
        let inf = MpfrBall::new(
            Float::with_val(64, rug::float::Special::Infinity),
            Magnitude::ZERO,
        );
        assert!(inf.rad().is_infinite());
        assert!(matches!(f.try_inv(&inf), Err(Error::NotRepresentable(_))));
        assert!(f.to_rational(&inf).is_err());
        let nan = f.sub(&inf, &inf);
        assert!(nan.mid().is_nan() && nan.rad().is_infinite());
        assert!(f.sqrt(&nan).is_none());
        assert!(nan.contains(&Rational::from(12345)));
        // an overflow in MPFR's exponent range gives an infinite ball, never a finite one
        let huge = MpfrBall::exact(Float::with_val(64, 0.75) << (rug::float::exp_max() - 1));
        let sq = f.mul(&huge, &huge);
        assert!(!sq.is_finite());
    }

    #[test]
    fn underflow_is_enclosed() {
        let f = BallMpfrField::new(30);
        let emin = rug::float::exp_min();
        let tiny = MpfrBall::exact(Float::with_val(30, 0.75) << emin);
        let sq = f.mul(&tiny, &tiny); // 0.5625·2^(2·emin): far below the smallest float
        // the underflow term 2^emin covers it (compared on exponents: the exact rationals
        // would have a billion bits)
        assert!(sq.rad() >= Magnitude::pow2(i64::from(emin)));
        assert!(sq.mid().is_zero() || sq.mid().get_exp() == Some(emin));
    }

    #[test]
    fn sqrt_cases() {
        let f = BallMpfrField::new(40);
        let neg = MpfrBall::new(Float::with_val(40, -1), Magnitude::from_f64(0.5));
        assert!(f.sqrt(&neg).is_none());
        let touching = MpfrBall::new(Float::with_val(40, 2), Magnitude::from_f64(2.0));
        let s = f.sqrt(&touching).unwrap();
        assert!(s.contains(&Rational::new()));
        // √4 = 2 ∈ s
        assert!(s.contains(&Rational::from(2)));
        assert!(f.sqrt(&f.zero()).unwrap().rad().is_zero());
    }

    #[test]
    fn radius_printing_rounds_up() {
        let b = MpfrBall::new(Float::with_val(10, 1), Magnitude::from_f64(1.2301));
        // the f64 1.2301 is 1.2301 − 2.9e-17: six digits rounded up give 1.2301 again
        assert_eq!(b.to_string_with_radius(), "1e0 ± 1.2301e0");
        let b = MpfrBall::new(Float::with_val(10, 1), Magnitude::ZERO);
        assert_eq!(b.to_string_with_radius(), "1e0 ± 0");
        // a midpoint that 5 digits do not spell exactly (10 bits: 341/1024 = 0.3330078125):
        // the radius covers the move 0.33301 − 341/1024 = 2.1875e-6 (held as an upper-bound
        // magnitude a little above it, so six digits rounded up give 2.18751e-6)
        let b = MpfrBall::new(Float::with_val(10, 341) / 1024u32, Magnitude::ZERO);
        assert_eq!(b.to_string_with_radius(), "3.3301e-1 ± 2.18751e-6");
        let p = pow2(-3);
        assert!(MpfrBall::exact(Float::with_val(10, 0.125)).contains(&p));
    }
}
