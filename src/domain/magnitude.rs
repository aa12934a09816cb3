//! [`Magnitude`]: a non-negative real with an unbounded exponent, used for sizes of
//! coefficients, norms and thresholds.
//!
//! Zero tests and norms must work for MPFR values far outside the f64 range (1e-400 is an
//! ordinary number at 1000 bits), so magnitudes are kept as `m · 2^e` with an f64 mantissa
//! `0.5 ≤ m < 1` and an `i64` exponent. The plain arithmetic on magnitudes is approximate
//! (about 53 bits): it steers decisions and reports sizes, it never enters an exact result.
//! The directed operations (`add_up`, `mul_up`, `div_up`, `sqrt_up`, `sub_down`, the `_up` /
//! `_down` conversions) are rigorous bounds and carry the radii of the ball fields; they are
//! checked against exact rational arithmetic in `tests/ball_containment.rs`. Their limits:
//! exponents are `i64` and saturate (never reached from MPFR or f64 values), and
//! [`Magnitude::to_rational`] gives `None` for exponents beyond ±2^32.

use std::cmp::Ordering;
use std::fmt;

/// A non-negative real number `m · 2^e` (or zero, or infinity) of about 53 bits.
///
/// ```
/// use hensel_lab::domain::Magnitude;
/// let a = Magnitude::from_f64(3.0);
/// let b = Magnitude::from_f64(1e-300) * Magnitude::from_f64(1e-300);
/// assert!(b < a);
/// assert!((b.log10() + 600.0).abs() < 1e-9);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Magnitude {
    /// Mantissa in [0.5, 1), or 0 for zero, or +inf for infinity.
    mant: f64,
    exp: i64,
}

impl Magnitude {
    /// The magnitude zero.
    pub const ZERO: Magnitude = Magnitude { mant: 0.0, exp: 0 };
    /// The magnitude one.
    pub const ONE: Magnitude = Magnitude { mant: 0.5, exp: 1 };
    /// An infinite magnitude (for NaN and infinite values: never "negligible").
    pub const INFINITY: Magnitude = Magnitude {
        mant: f64::INFINITY,
        exp: 0,
    };

    /// `|x|` for an f64 (NaN gives infinity).
    pub fn from_f64(x: f64) -> Magnitude {
        let x = x.abs();
        if x == 0.0 {
            return Magnitude::ZERO;
        }
        if !x.is_finite() {
            return Magnitude::INFINITY;
        }
        let (m, e) = frexp(x);
        Magnitude { mant: m, exp: e }
    }

    /// `m · 2^e` from a mantissa of any size and an exponent.
    pub fn from_parts(m: f64, e: i64) -> Magnitude {
        let base = Magnitude::from_f64(m);
        if base.is_zero() || base.is_infinite() {
            return base;
        }
        Magnitude {
            mant: base.mant,
            exp: base.exp.saturating_add(e),
        }
    }

    /// `2^e`.
    pub fn pow2(e: i64) -> Magnitude {
        Magnitude {
            mant: 0.5,
            exp: e + 1,
        }
    }

    /// `|x|` of an MPFR value (NaN and infinities give infinity).
    pub fn from_float(x: &rug::Float) -> Magnitude {
        if x.is_zero() {
            return Magnitude::ZERO;
        }
        if !x.is_finite() {
            return Magnitude::INFINITY;
        }
        let (m, e) = x.to_f64_exp();
        Magnitude::from_parts(m, e as i64)
    }

    /// `|q|` of a rational, rounded to about 53 bits.
    pub fn from_rational(q: &rug::Rational) -> Magnitude {
        if *q.numer() == 0 {
            return Magnitude::ZERO;
        }
        // numerator and denominator separately: exact exponents, no overflow
        let (nm, ne) = integer_mant_exp(q.numer());
        let (dm, de) = integer_mant_exp(q.denom());
        Magnitude::from_parts(nm / dm, ne - de)
    }

    /// True for zero.
    pub fn is_zero(&self) -> bool {
        self.mant == 0.0
    }

    /// True for infinity.
    pub fn is_infinite(&self) -> bool {
        self.mant.is_infinite()
    }

    /// log2 of the value (−inf for zero).
    pub fn log2(&self) -> f64 {
        if self.is_zero() {
            f64::NEG_INFINITY
        } else if self.is_infinite() {
            f64::INFINITY
        } else {
            self.mant.log2() + self.exp as f64
        }
    }

    /// log10 of the value (−inf for zero).
    pub fn log10(&self) -> f64 {
        self.log2() * std::f64::consts::LOG10_2
    }

    /// The value as an f64 (0 on underflow, inf on overflow).
    pub fn to_f64(&self) -> f64 {
        if self.is_zero() || self.is_infinite() {
            return self.mant;
        }
        if self.exp > 1100 {
            return f64::INFINITY;
        }
        if self.exp < -1100 {
            return 0.0;
        }
        self.mant * 2f64.powi(self.exp as i32)
    }

    /// The larger of two magnitudes.
    pub fn max(self, other: Magnitude) -> Magnitude {
        if self >= other { self } else { other }
    }

    /// The smaller of two magnitudes.
    pub fn min(self, other: Magnitude) -> Magnitude {
        if self <= other { self } else { other }
    }

    /// `self / other` (other non-zero; infinity if other is zero and self is not).
    // a method like `mul`, `div_up`, `div_down`; `Magnitude` has no `Div` impl on purpose, so
    // that every division in a bound names its rounding direction or this plain form
    #[allow(clippy::should_implement_trait)]
    pub fn div(self, other: Magnitude) -> Magnitude {
        if self.is_zero() {
            return Magnitude::ZERO;
        }
        if other.is_zero() || self.is_infinite() {
            return Magnitude::INFINITY;
        }
        if other.is_infinite() {
            return Magnitude::ZERO;
        }
        Magnitude::from_parts(self.mant / other.mant, self.exp - other.exp)
    }

    /// `self^k` for a real exponent (approximate).
    pub fn powf(self, k: f64) -> Magnitude {
        if self.is_zero() {
            return if k > 0.0 {
                Magnitude::ZERO
            } else {
                Magnitude::ONE
            };
        }
        let l = self.log2() * k;
        let e = l.floor();
        Magnitude::from_parts(2f64.powf(l - e), e as i64)
    }
}

/// Directed (rigorous) magnitude arithmetic.
///
/// The plain operators above round to nearest and may drop a negligible addend, so a
/// computed magnitude can be slightly below or above the true value. The methods below return
/// a value that is *guaranteed* to be an upper (`_up`) or lower (`_down`) bound of the exact
/// result of the operation on the exact operands.
///
/// # Algorithm
/// Every plain operation on the f64 mantissas is a single IEEE rounding to nearest (relative
/// error ≤ 2^-53): the product or quotient of two mantissas in [0.5, 1), a square root, or the
/// sum `big + small·2^-shift` (the scaling by a power of two is exact; when `shift > 80` the
/// addend is dropped, a relative error below 2^-79). Normalising with `frexp` is exact. The
/// result is then moved outward by [`Magnitude::widen_up`] / [`Magnitude::widen_down`]
/// (whole ulps of the mantissa, exact integer steps on the bit pattern), by at least
/// 2·2^-52 relative — more than the one rounding it covers. Zero and infinity are exact.
impl Magnitude {
    /// A value `≥ self · (1 + k·2^-52)` (zero and infinity unchanged).
    ///
    /// # Algorithm
    /// Adds `2k` to the bit pattern of the mantissa `m ∈ [0.5, 1)`: each step adds at least
    /// 2^-53 (the ulp in [0.5, 1); larger above 1), so the mantissa grows by at least
    /// `k·2^-52 ≥ m·k·2^-52`.
    ///
    /// ```
    /// use hensel_lab::domain::Magnitude;
    /// let a = Magnitude::from_f64(1.0);
    /// assert!(a.widen_up(1) > a && a.widen_down(1) < a);
    /// ```
    pub fn widen_up(self, k: u32) -> Magnitude {
        if self.is_zero() || self.is_infinite() {
            return self;
        }
        let m = f64::from_bits(self.mant.to_bits() + 2 * k as u64);
        Magnitude::from_parts(m, self.exp)
    }

    /// A value `≤ self · (1 − k·2^-53)` (zero and infinity unchanged; `k` is capped at 2^30).
    ///
    /// # Algorithm
    /// Subtracts `2k` from the bit pattern of the mantissa `m ∈ [0.5, 1)`: each step removes at
    /// least 2^-54 (the ulp just below 0.5), so the mantissa shrinks by at least
    /// `k·2^-53 ≥ m·k·2^-53`.
    pub fn widen_down(self, k: u32) -> Magnitude {
        if self.is_zero() || self.is_infinite() {
            return self;
        }
        let m = f64::from_bits(self.mant.to_bits() - 2 * u64::from(k.min(1 << 30)));
        Magnitude::from_parts(m, self.exp)
    }

    /// An upper bound of `self · rhs`.
    pub fn mul_up(self, rhs: Magnitude) -> Magnitude {
        (self * rhs).widen_up(2)
    }

    /// A lower bound of `self · rhs`.
    pub fn mul_down(self, rhs: Magnitude) -> Magnitude {
        (self * rhs).widen_down(2)
    }

    /// An upper bound of `self + rhs` (exact when either is zero).
    pub fn add_up(self, rhs: Magnitude) -> Magnitude {
        if self.is_zero() || rhs.is_zero() {
            return self + rhs;
        }
        (self + rhs).widen_up(2)
    }

    /// A lower bound of `self + rhs` (exact when either is zero).
    pub fn add_down(self, rhs: Magnitude) -> Magnitude {
        if self.is_zero() || rhs.is_zero() {
            return self + rhs;
        }
        (self + rhs).widen_down(2)
    }

    /// A lower bound of `max(self − rhs, 0)` (zero when `rhs ≥ self`; infinity minus a finite
    /// value stays infinite).
    ///
    /// ```
    /// use hensel_lab::domain::Magnitude;
    /// let d = Magnitude::from_f64(3.0).sub_down(Magnitude::from_f64(1.0));
    /// assert!(d <= Magnitude::from_f64(2.0) && d.to_f64() > 1.999999);
    /// assert!(Magnitude::from_f64(1.0).sub_down(Magnitude::from_f64(1.0)).is_zero());
    /// ```
    pub fn sub_down(self, rhs: Magnitude) -> Magnitude {
        if rhs >= self {
            return Magnitude::ZERO;
        }
        if rhs.is_zero() || self.is_infinite() {
            return self;
        }
        let shift = self.exp - rhs.exp;
        if shift > 80 {
            // the true difference is ≥ self·(1 − 2^-79)
            return self.widen_down(2);
        }
        // exact scaling, then one rounding of a positive difference
        let d = self.mant - rhs.mant * 2f64.powi(-(shift as i32));
        if d <= 0.0 {
            return Magnitude::ZERO;
        }
        Magnitude::from_parts(d, self.exp).widen_down(2)
    }

    /// An upper bound of `self / rhs` (infinity when `rhs` is zero and `self` is not).
    pub fn div_up(self, rhs: Magnitude) -> Magnitude {
        self.div(rhs).widen_up(2)
    }

    /// A lower bound of `self / rhs`.
    pub fn div_down(self, rhs: Magnitude) -> Magnitude {
        self.div(rhs).widen_down(2)
    }

    /// `√self`, rounded to about 53 bits.
    pub fn sqrt(self) -> Magnitude {
        if self.is_zero() || self.is_infinite() {
            return self;
        }
        // m·2^e with e even after moving one factor 2 into the mantissa
        let (m, e) = if self.exp % 2 == 0 {
            (self.mant, self.exp)
        } else {
            (self.mant * 2.0, self.exp - 1)
        };
        Magnitude::from_parts(m.sqrt(), e / 2)
    }

    /// An upper bound of `√self`.
    pub fn sqrt_up(self) -> Magnitude {
        self.sqrt().widen_up(2)
    }

    /// A lower bound of `√self`.
    pub fn sqrt_down(self) -> Magnitude {
        self.sqrt().widen_down(2)
    }

    /// An upper bound of `|x|` for an MPFR value (infinity for NaN and infinities).
    ///
    /// # Algorithm
    /// `to_f64_exp` rounds the mantissa to nearest once; widening covers it.
    pub fn from_float_up(x: &rug::Float) -> Magnitude {
        Magnitude::from_float(x).widen_up(2)
    }

    /// A lower bound of `|x|` for a finite MPFR value (zero for NaN: no information).
    pub fn from_float_down(x: &rug::Float) -> Magnitude {
        if x.is_nan() {
            return Magnitude::ZERO;
        }
        Magnitude::from_float(x).widen_down(2)
    }

    /// An upper bound of `|q|`.
    ///
    /// # Algorithm
    /// [`Magnitude::from_rational`] truncates numerator and denominator to their top 60 bits
    /// (relative error < 2^-59 each), converts each to f64 with truncation (< 2^-52) and
    /// divides (≤ 2^-53): a total relative error below 2^-50. Widening by 8 (≥ 2^-49) covers
    /// it.
    pub fn from_rational_up(q: &rug::Rational) -> Magnitude {
        Magnitude::from_rational(q).widen_up(8)
    }

    /// A lower bound of `|q|` (see [`Magnitude::from_rational_up`]; widened by 16·2^-53).
    pub fn from_rational_down(q: &rug::Rational) -> Magnitude {
        Magnitude::from_rational(q).widen_down(16)
    }

    /// The exact value as a rational (`None` for infinity).
    ///
    /// ```
    /// use hensel_lab::domain::Magnitude;
    /// let q = Magnitude::from_f64(0.375).to_rational().unwrap();
    /// assert_eq!(q, rug::Rational::from((3, 8)));
    /// ```
    pub fn to_rational(&self) -> Option<rug::Rational> {
        if self.is_infinite() {
            return None;
        }
        if self.is_zero() {
            return Some(rug::Rational::new());
        }
        // mant = k·2^-53 with an integer k < 2^53
        let k = rug::Integer::from((self.mant * 2f64.powi(53)) as u64);
        let e = self.exp - 53;
        let mut q = rug::Rational::from(k);
        if e >= 0 {
            q <<= u32::try_from(e).ok()?;
        } else {
            q >>= u32::try_from(-e).ok()?;
        }
        Some(q)
    }

    /// The exponent `e` with `self = m·2^e`, `0.5 ≤ m < 1` (`None` for zero and infinity).
    pub fn exponent(&self) -> Option<i64> {
        if self.is_zero() || self.is_infinite() {
            None
        } else {
            Some(self.exp)
        }
    }
}

/// Exact conversions and comparisons against floats (used by ball arithmetic).
///
/// A magnitude `m · 2^e` has a 53-bit mantissa, so it is exactly a 53-bit MPFR value whenever
/// `e` lies in MPFR's exponent range; the methods below are exact there and round in the stated
/// direction outside it.
impl Magnitude {
    /// An upper bound of `self` as a `prec`-bit MPFR value (exact when `prec ≥ 53` and the
    /// exponent is in MPFR's range; `+∞` above that range, the smallest positive float below
    /// it).
    ///
    /// ```
    /// use hensel_lab::domain::Magnitude;
    /// let m = Magnitude::from_f64(0.1);
    /// assert_eq!(m.to_float_up(53), 0.1);
    /// assert!(m.to_float_up(2) >= 0.1);
    /// ```
    pub fn to_float_up(&self, prec: u32) -> rug::Float {
        use rug::float::{Round, exp_max, exp_min};
        if self.is_zero() {
            return rug::Float::new(prec);
        }
        if self.is_infinite() || self.exp > i64::from(exp_max()) {
            return rug::Float::with_val(prec, rug::float::Special::Infinity);
        }
        if self.exp < i64::from(exp_min()) {
            // value < 2^exp < 2^(emin − 1), the smallest positive float
            let mut f = rug::Float::with_val(prec, 0.5);
            f <<= exp_min();
            return f;
        }
        let (mut f, _) = rug::Float::with_val_round(prec, self.mant, Round::Up);
        // exact: the exponent stays in range
        f <<= self.exp as i32;
        f
    }

    /// An upper bound of `self` as an f64 (`+∞` above the f64 range, the smallest subnormal
    /// 2^-1074 for positive values below it).
    pub fn to_f64_up(&self) -> f64 {
        if self.is_zero() || self.is_infinite() {
            return self.mant;
        }
        if self.exp > 1025 {
            return f64::INFINITY;
        }
        if self.exp < -1074 {
            return f64::from_bits(1);
        }
        // exact 53-bit value, then one directed rounding (subnormals included)
        let mut f = rug::Float::with_val(53, self.mant);
        f <<= self.exp as i32;
        f.to_f64_round(rug::float::Round::Up)
    }

    /// Compares `self` with `|x|` exactly (`None` when `x` is NaN).
    ///
    /// ```
    /// use hensel_lab::domain::Magnitude;
    /// use std::cmp::Ordering;
    /// let x = rug::Float::with_val(200, -3) / 7u32;
    /// let m = Magnitude::from_float(&x); // rounded to 53 bits
    /// assert_ne!(m.cmp_abs_float(&x), Some(Ordering::Equal));
    /// assert_eq!(Magnitude::from_f64(0.5).cmp_abs_float(&rug::Float::with_val(9, -0.5)), Some(Ordering::Equal));
    /// ```
    pub fn cmp_abs_float(&self, x: &rug::Float) -> Option<Ordering> {
        if x.is_nan() {
            return None;
        }
        if x.is_infinite() {
            return Some(if self.is_infinite() {
                Ordering::Equal
            } else {
                Ordering::Less
            });
        }
        if x.is_zero() {
            return Some(if self.is_zero() {
                Ordering::Equal
            } else {
                Ordering::Greater
            });
        }
        if self.is_zero() {
            return Some(Ordering::Less);
        }
        if self.is_infinite() {
            return Some(Ordering::Greater);
        }
        // both m·2^e with m in [0.5, 1): the exponents decide unless they are equal
        let xe = i64::from(x.get_exp().expect("finite non-zero"));
        if self.exp != xe {
            return Some(self.exp.cmp(&xe));
        }
        let mut m = rug::Float::with_val(53, self.mant);
        m <<= xe as i32;
        m.partial_cmp(&*x.as_abs())
    }
}

impl PartialOrd for Magnitude {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(match (self.is_zero(), other.is_zero()) {
            (true, true) => Ordering::Equal,
            (true, false) => Ordering::Less,
            (false, true) => Ordering::Greater,
            _ => match (self.is_infinite(), other.is_infinite()) {
                (true, true) => Ordering::Equal,
                (true, false) => Ordering::Greater,
                (false, true) => Ordering::Less,
                _ => self.exp.cmp(&other.exp).then(
                    self.mant
                        .partial_cmp(&other.mant)
                        .unwrap_or(Ordering::Equal),
                ),
            },
        })
    }
}

impl std::ops::Mul for Magnitude {
    type Output = Magnitude;
    fn mul(self, rhs: Magnitude) -> Magnitude {
        if self.is_zero() || rhs.is_zero() {
            return Magnitude::ZERO;
        }
        if self.is_infinite() || rhs.is_infinite() {
            return Magnitude::INFINITY;
        }
        Magnitude::from_parts(self.mant * rhs.mant, self.exp + rhs.exp)
    }
}

impl std::ops::Add for Magnitude {
    type Output = Magnitude;
    fn add(self, rhs: Magnitude) -> Magnitude {
        if self.is_zero() {
            return rhs;
        }
        if rhs.is_zero() {
            return self;
        }
        if self.is_infinite() || rhs.is_infinite() {
            return Magnitude::INFINITY;
        }
        let (big, small) = if self >= rhs {
            (self, rhs)
        } else {
            (rhs, self)
        };
        let shift = big.exp - small.exp;
        if shift > 80 {
            return big;
        }
        Magnitude::from_parts(big.mant + small.mant * 2f64.powi(-(shift as i32)), big.exp)
    }
}

impl fmt::Display for Magnitude {
    /// Scientific notation with 3 significant digits, e.g. `4.46e-6`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_zero() {
            return write!(f, "0");
        }
        if self.is_infinite() {
            return write!(f, "inf");
        }
        let l = self.log10();
        let e = l.floor();
        let mut m = 10f64.powf(l - e);
        let mut e = e as i64;
        let digits = f.precision().unwrap_or(3);
        let scale = 10f64.powi(digits as i32 - 1);
        m = (m * scale).round() / scale;
        if m >= 10.0 {
            m /= 10.0;
            e += 1;
        }
        write!(f, "{:.*}e{}", digits.saturating_sub(1), m, e)
    }
}

fn frexp(x: f64) -> (f64, i64) {
    // x finite, non-zero, positive
    let bits = x.to_bits();
    let raw_exp = ((bits >> 52) & 0x7ff) as i64;
    if raw_exp == 0 {
        // subnormal: scale up first
        let (m, e) = frexp(x * 2f64.powi(64));
        return (m, e - 64);
    }
    let m = f64::from_bits((bits & !(0x7ffu64 << 52)) | (1022u64 << 52));
    (m, raw_exp - 1022)
}

fn integer_mant_exp(n: &rug::Integer) -> (f64, i64) {
    let bits = n.significant_bits() as i64;
    if bits <= 60 {
        return (n.to_f64().abs(), 0);
    }
    let shift = bits - 60;
    let top = rug::Integer::from(n >> (shift as u32));
    (top.to_f64().abs(), shift)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frexp_matches_definition() {
        for &x in &[1.0, 0.75, 3.0, 1e-310, 1e300, f64::MIN_POSITIVE] {
            let (m, e) = frexp(x);
            assert!((0.5..1.0).contains(&m), "{x}: {m}");
            let exact = rug::Rational::from_f64(m).unwrap();
            let scaled = if e >= 0 {
                exact << e as u32
            } else {
                exact >> (-e) as u32
            };
            assert_eq!(scaled, rug::Rational::from_f64(x).unwrap());
        }
    }

    #[test]
    fn rational_magnitude_beyond_f64_range() {
        let q = rug::Rational::from((1, rug::Integer::from(rug::Integer::u_pow_u(10, 400))));
        assert!((Magnitude::from_rational(&q).log10() + 400.0).abs() < 1e-9);
    }

    #[test]
    fn ordering_and_sum() {
        let a = Magnitude::from_f64(2.0);
        let b = Magnitude::from_f64(3.0);
        assert!(a < b);
        assert_eq!((a + b).to_f64(), 5.0);
        assert_eq!((a * b).to_f64(), 6.0);
        assert!(Magnitude::ZERO < a && a < Magnitude::INFINITY);
        assert_eq!(format!("{}", Magnitude::from_f64(4.4567e-6)), "4.46e-6");
    }
}
