//! Numerical linear algebra over the generic fields, the one home of it in the crate: vector
//! helpers (dot products, norms, convolution), a QR factorisation by modified Gram–Schmidt
//! with re-orthogonalisation and least squares on it ([`Mgs`]), dense Gaussian elimination
//! (a square solve with partial pivoting, the null vector of a rank-`(n − 1)` matrix with
//! complete pivoting), condition estimates, and **one** Newton refinement of a simple root
//! of a univariate polynomial ([`newton_simple_root`], [`refine_simple_root`]); and the
//! least-squares line through measured points ([`fit_line`]) that the studies' rates use.
//! Least squares over a complex field runs on the real form of its matrices ([`LsqField`],
//! [`LsqQr`]).
//!
//! Everything runs unchanged over exact rationals, MPFR at any precision, f64 and (where the
//! bound is [`Field`](crate::domain::Field)) the complex fields: pivot and stopping decisions
//! are [`ZeroTest`](crate::domain::ZeroTest)s, exact over exact fields and at rounding level
//! otherwise. The approximate GCD, the approximate square-free decomposition, the
//! eigenvalue perturbation series and the collision tracking all use this module.
//!
//! References: Å. Björck, *Numerical Methods for Least Squares Problems*, SIAM 1996 (§2.4
//! modified Gram–Schmidt, re-orthogonalisation, least squares by MGS applied to the
//! right-hand side); G. H. Golub & C. F. Van Loan, *Matrix Computations*, 4th ed., 2013
//! (§3.4 Gaussian elimination with pivoting, §7.2.2 eigenvalue condition numbers);
//! N. J. Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., SIAM 2002.

mod dense;
mod line_fit;
mod newton;
mod qr;
mod scalar;
mod vector;

pub use dense::{
    NullVectorFailure, eigenvalue_condition, null_vector_complete_pivoting, solve_partial_pivoting,
};
pub use line_fit::{LineFit, fit_line};
pub use newton::{
    NewtonOptions, NewtonRoot, NewtonStop, RootRejection, SimpleRoot, newton_simple_root,
    refine_simple_root,
};
pub use qr::{Mgs, Snap};
pub use scalar::{LsqField, LsqQr, RealOf};
pub use vector::{
    argmax, conv, dot, euclidean_norm, norm2_squared, normalise_max, weighted_norm2_squared,
};

use crate::domain::{Magnitude, NumericRing};

/// The rounding floor `8·√len·u` of a residual computed from `len` coefficients: below it a
/// residual is indistinguishable from zero. `u` is the ring's unit roundoff, or
/// `2^-exact_bits` for an exact ring (whose iterates are rounded to `exact_bits`, see
/// [`Snap`]).
///
/// ```
/// use hensel_lab::algorithms::linalg::rounding_floor;
/// use hensel_lab::domain::F64Field;
/// let f = rounding_floor(&F64Field, 256, 4).to_f64();
/// assert!((f - 16.0 * f64::EPSILON / 2.0).abs() < 1e-30);
/// ```
pub fn rounding_floor<R: NumericRing>(ring: &R, exact_bits: u32, len: usize) -> Magnitude {
    let u = if ring.is_exact() {
        Magnitude::pow2(-(exact_bits as i64))
    } else {
        ring.unit_roundoff()
    };
    u * Magnitude::from_f64(8.0 * (len.max(1) as f64).sqrt())
}

#[cfg(test)]
mod tests;
