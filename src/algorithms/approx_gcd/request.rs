//! The approximate GCD as a user states the request: two exact polynomials in one common
//! variable, rounded once into the field to compute in. The command line's `gcd --tol` and
//! the Python module's `approx_gcd` both call [`approx_gcd_of_exact`].

use super::{ApproxGcd, ApproxGcdOptions, Weights, approx_gcd};
use crate::algorithms::linalg::LsqField;
use crate::domain::RationalField;
use crate::encode::json::{self, JsonField};
use crate::encode::number::measure;
use crate::error::Result;
use crate::poly::MultiPoly;
use serde_json::{Value, json};

/// The fields the approximate GCD runs over, for error messages.
pub const APPROX_GCD_FIELDS: &str =
    "q, f64, mpfr:BITS, complex-f64, complex-mpfr:BITS, ball:BITS or ball-f64";

/// The approximate GCD ([`approx_gcd`]) of the exact `a` and `b` in their common variable
/// (`var`, else the only one that occurs in either), each rounded once into `field` (kept
/// exact for Q); returns it with the variable's name.
///
/// ```
/// use hensel_lab::algorithms::approx_gcd::{ApproxGcdOptions, approx_gcd_of_exact};
/// use hensel_lab::domain::F64Field;
/// use hensel_lab::poly::parse_exact;
/// let a = parse_exact("(t - 1)*(t - 2) + 1/1000000000*t").unwrap();
/// let b = parse_exact("(t - 1)*(t + 3)").unwrap();
/// let (r, var) = approx_gcd_of_exact(&a, &b, None, &F64Field, &ApproxGcdOptions::new(1e-6)).unwrap();
/// assert_eq!((r.degree, var.as_str()), (1, "t"));
/// ```
///
/// # Errors
/// [`crate::Error::InvalidInput`] when the inputs are not univariate in one common
/// variable, or both are zero; a coefficient with no image in `field`.
pub fn approx_gcd_of_exact<F: LsqField>(
    a: &MultiPoly<RationalField>,
    b: &MultiPoly<RationalField>,
    var: Option<&str>,
    field: &F,
    opts: &ApproxGcdOptions,
) -> Result<(ApproxGcd<F>, String)> {
    approx_gcd_in_field(&a.change_field(field)?, &b.change_field(field)?, var, opts)
}

/// The approximate GCD ([`approx_gcd`]) of `a` and `b`, already in the field to compute in
/// (complex coefficients included, e.g. parsed with
/// [`crate::poly::parse_with`] and an imaginary unit), in their common variable (`var`, else
/// the only one that occurs in either); returns it with the variable's name.
///
/// ```
/// use hensel_lab::algorithms::approx_gcd::{ApproxGcdOptions, approx_gcd_in_field};
/// use hensel_lab::domain::ComplexF64Field;
/// use hensel_lab::poly::{ParseOptions, parse_with};
/// let opts = ParseOptions { imaginary_unit: Some("I".into()), ..Default::default() };
/// let a = parse_with("(x - I)*(x - 2) + 1/10^9*x", &ComplexF64Field, &opts).unwrap();
/// let b = parse_with("(x - I)*(x + 3*I)", &ComplexF64Field, &opts).unwrap();
/// let (r, _) = approx_gcd_in_field(&a, &b, None, &ApproxGcdOptions::new(1e-6)).unwrap();
/// assert_eq!(r.degree, 1);
/// assert!((r.gcd.coeff(0) + num_complex::Complex64::i()).norm() < 1e-8);
/// ```
///
/// # Errors
/// As [`approx_gcd_of_exact`].
pub fn approx_gcd_in_field<F: LsqField>(
    a: &MultiPoly<F>,
    b: &MultiPoly<F>,
    var: Option<&str>,
    opts: &ApproxGcdOptions,
) -> Result<(ApproxGcd<F>, String)> {
    let var = MultiPoly::common_univariate_variable(&[a, b], var, &[])?;
    let (pa, _) = a.to_dense(Some(&var))?;
    let (pb, _) = b.to_dense(Some(&var))?;
    let r = approx_gcd(&pa, &pb, opts)?;
    Ok((r, var))
}

/// The result as JSON (the fields of `hensel-lab gcd --tol --json` inside its envelope; the
/// Python module's `to_dict(strings=True)`): the GCD, cofactors and perturbed inputs in
/// `var`, the backward errors, condition, tolerance, rounding floor, the `weights` used and
/// every degree attempted; numbers that may leave the f64 range are strings.
pub fn approx_gcd_json<F: LsqField + JsonField>(
    r: &ApproxGcd<F>,
    var: &str,
    weights: Weights,
) -> Value {
    let attempts: Vec<Value> = r
        .attempts
        .iter()
        .map(|a| {
            json!({
                "degree": a.degree,
                "sigma": measure(a.sigma),
                "backward_error": a.backward_error.map(measure),
            })
        })
        .collect();
    json!({
        "exact": false,
        "gcd": json::dense_poly(&r.gcd, var),
        "degree": r.degree,
        "cofactors": [json::dense_poly(&r.cofactors.0, var), json::dense_poly(&r.cofactors.1, var)],
        "perturbed": [json::dense_poly(&r.perturbed.0, var), json::dense_poly(&r.perturbed.1, var)],
        "backward_error": measure(r.backward_error),
        "backward_errors": [measure(r.backward_errors.0), measure(r.backward_errors.1)],
        "condition": measure(r.condition),
        "tolerance": measure(r.tolerance),
        "rounding_floor": measure(r.rounding_floor),
        "weights": weights.short_name(),
        "norm": weights.name(),
        "attempts": attempts,
        "iterations": r.iterations,
    })
}
