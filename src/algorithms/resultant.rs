//! Resultants and discriminants of univariate polynomials over any commutative ring.

use crate::domain::Ring;
use crate::error::{Error, Result};
use crate::matrix::Matrix;
use crate::matrix::charpoly::charpoly_berkowitz;
use crate::poly::DensePoly;

/// The Sylvester matrix of `a` (degree m) and `b` (degree n): (m + n) × (m + n), n shifted
/// rows of a's coefficients then m shifted rows of b's, highest degree first.
///
/// # Errors
/// When a polynomial is zero.
pub fn sylvester_matrix<R: Ring>(a: &DensePoly<R>, b: &DensePoly<R>) -> Result<Matrix<R>> {
    let (Some(m), Some(n)) = (a.degree(), b.degree()) else {
        return Err(Error::invalid("the Sylvester matrix of a zero polynomial"));
    };
    let ring = a.ring().clone();
    let size = m + n;
    let mut s = Matrix::zeros(ring, size, size);
    for i in 0..n {
        for k in 0..=m {
            s.set(i, i + k, a.coeffs()[m - k].clone());
        }
    }
    for i in 0..m {
        for k in 0..=n {
            s.set(n + i, i + k, b.coeffs()[n - k].clone());
        }
    }
    Ok(s)
}

/// `Res(a, b)` = det of the Sylvester matrix, by Berkowitz (division-free: works over
/// polynomial rings, so it gives resultants in several variables).
///
/// ```
/// use hensel_lab::algorithms::resultant::resultant_sylvester;
/// use hensel_lab::domain::{RationalField, Ring};
/// use hensel_lab::poly::DensePoly;
/// let q = RationalField;
/// let a = DensePoly::new(q, vec![q.from_i64(-2), q.zero(), q.one()]); // x^2 − 2
/// let b = DensePoly::new(q, vec![q.from_i64(-1), q.one()]);           // x − 1
/// assert_eq!(q.to_string(&resultant_sylvester(&a, &b).unwrap()), "-1"); // (1)^2 − 2
/// ```
///
/// # Algorithm
/// Berkowitz on the (m+n)×(m+n) Sylvester matrix: det = (−1)^N · charpoly(0). O((m+n)⁴).
///
/// # Errors
/// When a polynomial is zero.
pub fn resultant_sylvester<R: Ring>(a: &DensePoly<R>, b: &DensePoly<R>) -> Result<R::Element> {
    let s = sylvester_matrix(a, b)?;
    let n = s.rows();
    let cp = charpoly_berkowitz(&s)?;
    let c0 = cp.coeff(0);
    let ring = a.ring();
    Ok(if n % 2 == 0 { c0 } else { ring.neg(&c0) })
}

/// `Res(p, p')`: the discriminant up to the factor `(−1)^(n(n−1)/2) · lc(p)`, which does not
/// change its zeros — what collision searches need.
///
/// # Errors
/// When `p` is constant.
pub fn discriminant_resultant<R: Ring>(p: &DensePoly<R>) -> Result<R::Element> {
    if p.degree().unwrap_or(0) < 1 {
        return Err(Error::invalid("the discriminant of a constant"));
    }
    resultant_sylvester(p, &p.derivative())
}
