//! Roots as printed decimal statements: the disc of a [`Root`] in decimal, with a radius that
//! still holds once the centre is rounded to the printed digits (see
//! [`crate::encode::certified`]).
//!
//! This is the one printing path of `roots` (text and JSON) and of anything else that prints
//! certified root discs.

use super::{Root, RootKind, RootSet};
use crate::encode::certified::{CertifiedDigits, PrintedDisc, disc};
use crate::encode::number::roundtrip_digits;
use crate::error::{Error, Result};

/// Significant digits printed beyond the certified ones: the decimal move of the centre is
/// then below 5·10^-4 of the radius, so printing costs no certified digit in practice.
const GUARD_DIGITS: usize = 4;
/// The fewest significant digits a centre is printed with (an f64's round-trip width).
const MIN_CENTRE_DIGITS: usize = 17;

/// One root as printed: a decimal disc that contains the root(s) it claims, read back exactly.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PrintedRoot {
    /// Centre and radius in decimal, and the digits the printed disc certifies.
    pub disc: PrintedDisc,
    /// Roots in the disc, counted with multiplicity.
    pub multiplicity: usize,
    /// One distinct root or an unresolved cluster.
    pub kind: RootKind,
    /// Proved real (the imaginary part of the centre is then `"0"`).
    pub is_real: bool,
    /// Isolated and certified (by the printed disc) to the target number of digits.
    pub certified: bool,
}

impl PrintedRoot {
    /// The certified digits of the printed disc (a floor, or exact).
    pub fn digits(&self) -> CertifiedDigits {
        self.disc.digits
    }
}

/// The significant digits a root's centre is printed with: the certified digits (rounded
/// down) plus guard digits, at least an f64's 17; the round-trip width of the centre's
/// precision when the radius is zero (the centre is the root).
pub fn centre_digits(root: &Root) -> usize {
    if root.radius.is_zero() {
        let prec = root.re.prec().max(root.im.prec());
        return roundtrip_digits(prec).max(MIN_CENTRE_DIGITS);
    }
    let d = root.certified_digits;
    let known = if d.is_finite() && d > 0.0 {
        // certified_digits is bounded by the precision (MPFR's cap), so this fits
        d.floor().min(f64::from(u32::MAX)) as usize
    } else {
        0
    };
    (known + GUARD_DIGITS).max(MIN_CENTRE_DIGITS)
}

impl Root {
    /// The root as a printed decimal disc; `target` is the requested number of digits (0 when
    /// only isolation was asked).
    ///
    /// # Errors
    /// [`Error::NotRepresentable`] when the centre is not finite (no reported root has one).
    ///
    /// ```
    /// use hensel_lab::algorithms::roots::roots_exact;
    /// use hensel_lab::domain::RationalField;
    /// use hensel_lab::encode::certified::CertifiedDigits;
    /// use hensel_lab::poly::DensePoly;
    /// // 3x − 1: the root 1/3, certified to 30 digits
    /// let p = DensePoly::new(RationalField, vec![(-1).into(), 3.into()]);
    /// let set = roots_exact(&p, 30).unwrap();
    /// let printed = set.roots[0].printed(30).unwrap();
    /// assert!(printed.disc.re.starts_with("3.33333333333333333333333333333"));
    /// assert!(printed.digits() >= CertifiedDigits::AtLeast(30) && printed.certified);
    /// ```
    pub fn printed(&self, target: u32) -> Result<PrintedRoot> {
        let (Some(re), Some(im)) = (self.re.to_rational(), self.im.to_rational()) else {
            return Err(Error::NotRepresentable(format!(
                "a root centre is not finite ({} + {}i)",
                self.re, self.im
            )));
        };
        let disc = disc(&re, &im, self.radius, centre_digits(self));
        let certified = self.kind == RootKind::Isolated && disc.digits.reaches(target);
        Ok(PrintedRoot {
            disc,
            multiplicity: self.multiplicity,
            kind: self.kind,
            is_real: self.is_real,
            certified,
        })
    }
}

impl RootSet {
    /// Every root as a printed decimal disc, in the set's (canonical) order.
    ///
    /// # Errors
    /// As [`Root::printed`].
    pub fn printed(&self) -> Result<Vec<PrintedRoot>> {
        self.roots
            .iter()
            .map(|r| r.printed(self.target_digits))
            .collect()
    }
}
