//! `gcd` (exact, any number of variables; `Gcd`) and `approx_gcd` (the ε-GCD of univariate
//! inexact polynomials; `ApproxGcd`), as ``hensel-lab gcd [--tol]``.

use crate::captured::{dense_to_any, measure_to_py};
use crate::compute::compute;
use crate::poly::{AnyPoly, Poly, PyField, pythonize_json};
use crate::sqf::{field_or_prec, tolerance, weights};
use hensel_lab::Error;
use hensel_lab::algorithms::approx_gcd::{
    APPROX_GCD_FIELDS, ApproxGcd as EngineApproxGcd, ApproxGcdOptions, Weights,
    approx_gcd_in_field, approx_gcd_json, approx_gcd_of_exact,
};
use hensel_lab::algorithms::gcd::gcd_exact;
use hensel_lab::algorithms::linalg::LsqField;
use hensel_lab::domain::{ComplexF64Field, ComplexMpfrField, FieldSpec, Magnitude, RationalField};
use hensel_lab::poly::{MultiPoly, reduce_imaginary_unit};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// One degree the scan tried, as Python values: `(degree, sigma, backward error or None)`.
type Attempt<'py> = (usize, Bound<'py, PyAny>, Option<Bound<'py, PyAny>>);

fn poly(p: &AnyPoly) -> Poly {
    Poly { inner: p.clone() }
}

/// The exact GCD over Q of two polynomials in any number of variables, normalised to
/// leading coefficient 1 (graded lexicographic order), with the ``cofactors`` ``(a/g, b/g)``.
#[pyclass(module = "hensel_lab", frozen)]
pub struct Gcd {
    gcd: AnyPoly,
    cofactors: (AnyPoly, AnyPoly),
    method: String,
    json: serde_json::Value,
}

#[pymethods]
impl Gcd {
    /// The GCD (zero when both inputs are zero).
    #[getter]
    fn gcd(&self) -> Poly {
        poly(&self.gcd)
    }

    /// ``(a / gcd, b / gcd)``.
    #[getter]
    fn cofactors(&self) -> (Poly, Poly) {
        (poly(&self.cofactors.0), poly(&self.cofactors.1))
    }

    /// What computed it.
    #[getter]
    fn method(&self) -> String {
        self.method.clone()
    }

    /// ``{"exact", "gcd", "total_degree", "cofactors", "normalisation", "method"}`` with
    /// ``Poly`` values, or the command line's JSON with ``strings=True``.
    #[pyo3(signature = (strings = false))]
    fn to_dict<'py>(&self, py: Python<'py>, strings: bool) -> PyResult<Bound<'py, PyAny>> {
        let d = pythonize_json(py, &self.json)?;
        if !strings {
            d.set_item("gcd", self.gcd())?;
            let (a, b) = self.cofactors();
            d.set_item("cofactors", vec![a, b])?;
        }
        Ok(d)
    }

    fn __str__(&self) -> String {
        crate::on_poly!(&self.gcd, p => p.to_string())
    }

    fn __repr__(&self) -> String {
        format!("Gcd({})", self.__str__())
    }
}

/// The exact GCD of ``a`` and ``b`` (``Poly`` or text, any number of variables) over Q.
#[pyfunction]
pub fn gcd(py: Python<'_>, a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>) -> PyResult<Gcd> {
    let a = Poly::exact_from_py(a)?;
    let b = Poly::exact_from_py(b)?;
    compute(py, move || {
        let g = gcd_exact(&a, &b)?;
        Ok(Gcd {
            json: g.to_json(),
            gcd: AnyPoly::Q(g.gcd),
            cofactors: (AnyPoly::Q(g.cofactors.0), AnyPoly::Q(g.cofactors.1)),
            method: g.method.to_string(),
        })
    })
}

/// The approximate GCD (ε-GCD) of two univariate polynomials: the GCD of highest degree of
/// a pair within relative ``backward_error`` ≤ ``tolerance`` of the input, with the
/// ``cofactors``, the ``perturbed`` pair (which has ``gcd`` as an exact factor), the
/// backward errors of each input, the ``condition`` and every degree the scan
/// ``attempts``; sizes are ``mpmath.mpf``.
#[pyclass(module = "hensel_lab", frozen)]
pub struct ApproxGcd {
    field: FieldSpec,
    var: String,
    gcd: AnyPoly,
    degree: usize,
    cofactors: (AnyPoly, AnyPoly),
    perturbed: (AnyPoly, AnyPoly),
    backward_error: Magnitude,
    backward_errors: (Magnitude, Magnitude),
    condition: Magnitude,
    tolerance: Magnitude,
    rounding_floor: Magnitude,
    attempts: Vec<(usize, Magnitude, Option<Magnitude>)>,
    iterations: usize,
    exhausted: bool,
    json: serde_json::Value,
}

fn capture<F: PyField + LsqField>(
    r: &EngineApproxGcd<F>,
    var: &str,
    w: Weights,
) -> hensel_lab::Result<ApproxGcd> {
    Ok(ApproxGcd {
        field: r.gcd.ring().spec(),
        var: var.to_string(),
        gcd: dense_to_any(&r.gcd, var)?,
        degree: r.degree,
        cofactors: (
            dense_to_any(&r.cofactors.0, var)?,
            dense_to_any(&r.cofactors.1, var)?,
        ),
        perturbed: (
            dense_to_any(&r.perturbed.0, var)?,
            dense_to_any(&r.perturbed.1, var)?,
        ),
        backward_error: r.backward_error,
        backward_errors: r.backward_errors,
        condition: r.condition,
        tolerance: r.tolerance,
        rounding_floor: r.rounding_floor,
        attempts: r
            .attempts
            .iter()
            .map(|a| (a.degree, a.sigma, a.backward_error))
            .collect(),
        iterations: r.iterations,
        exhausted: r.exhausted,
        json: approx_gcd_json(r, var, w),
    })
}

#[pymethods]
impl ApproxGcd {
    /// The ε-GCD (monic; the constant 1 for degree 0).
    #[getter]
    fn gcd(&self) -> Poly {
        poly(&self.gcd)
    }

    /// Its degree.
    #[getter]
    fn degree(&self) -> usize {
        self.degree
    }

    /// The variable.
    #[getter]
    fn var(&self) -> String {
        self.var.clone()
    }

    /// The field computed in.
    #[getter]
    fn field(&self) -> String {
        self.field.to_string()
    }

    /// ``(v, w)`` with ``ã = gcd·v``, ``b̃ = gcd·w``.
    #[getter]
    fn cofactors(&self) -> (Poly, Poly) {
        (poly(&self.cofactors.0), poly(&self.cofactors.1))
    }

    /// The perturbed inputs ``(ã, b̃)``.
    #[getter]
    fn perturbed(&self) -> (Poly, Poly) {
        (poly(&self.perturbed.0), poly(&self.perturbed.1))
    }

    /// The joint relative backward error.
    #[getter]
    fn backward_error<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.backward_error)
    }

    /// The relative backward errors of ``a`` and of ``b``.
    #[getter]
    fn backward_errors<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        Ok((
            measure_to_py(py, self.backward_errors.0)?,
            measure_to_py(py, self.backward_errors.1)?,
        ))
    }

    /// Zeng's relative condition estimate (``inf`` when numerically singular).
    #[getter]
    fn condition<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.condition)
    }

    /// The tolerance used.
    #[getter]
    fn tolerance<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.tolerance)
    }

    /// Residuals at or below this count as zero.
    #[getter]
    fn rounding_floor<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.rounding_floor)
    }

    /// ``[(degree, sigma, backward_error or None)]``, highest degree first.
    #[getter]
    fn attempts<'py>(&self, py: Python<'py>) -> PyResult<Vec<Attempt<'py>>> {
        self.attempts
            .iter()
            .map(|(d, s, b)| {
                Ok((
                    *d,
                    measure_to_py(py, *s)?,
                    b.map(|b| measure_to_py(py, b)).transpose()?,
                ))
            })
            .collect()
    }

    /// Gauss–Newton iterations for the accepted degree.
    #[getter]
    fn iterations(&self) -> usize {
        self.iterations
    }

    /// True when the scan gave up after too many failed candidates (degree 0 then means
    /// "none found").
    #[getter]
    fn exhausted(&self) -> bool {
        self.exhausted
    }

    /// The command line's JSON fields, with Python values (or its strings with
    /// ``strings=True``).
    #[pyo3(signature = (strings = false))]
    fn to_dict<'py>(&self, py: Python<'py>, strings: bool) -> PyResult<Bound<'py, PyAny>> {
        let d = pythonize_json(py, &self.json)?;
        if strings {
            return Ok(d);
        }
        d.set_item("gcd", self.gcd())?;
        let (a, b) = self.cofactors();
        d.set_item("cofactors", vec![a, b])?;
        let (a, b) = self.perturbed();
        d.set_item("perturbed", vec![a, b])?;
        d.set_item("backward_error", self.backward_error(py)?)?;
        let (a, b) = self.backward_errors(py)?;
        d.set_item("backward_errors", vec![a, b])?;
        let attempts = PyList::empty(py);
        for (degree, sigma, backward_error) in self.attempts(py)? {
            let item = PyDict::new(py);
            item.set_item("degree", degree)?;
            item.set_item("sigma", sigma)?;
            item.set_item("backward_error", backward_error)?;
            attempts.append(item)?;
        }
        d.set_item("attempts", attempts)?;
        d.set_item("condition", self.condition(py)?)?;
        d.set_item("tolerance", self.tolerance(py)?)?;
        d.set_item("rounding_floor", self.rounding_floor(py)?)?;
        d.set_item("exhausted", self.exhausted)?;
        Ok(d)
    }

    fn __str__(&self) -> String {
        format!(
            "{}  (degree {}, backward error {}, condition {}, tolerance {})",
            crate::on_poly!(&self.gcd, p => p.to_string()),
            self.degree,
            self.backward_error,
            self.condition,
            self.tolerance
        )
    }

    fn __repr__(&self) -> String {
        format!("ApproxGcd({})", self.__str__())
    }
}

/// The approximate GCD of two univariate polynomials (as ``hensel-lab gcd --tol``).
///
/// ``a``, ``b``: ``Poly`` or text (exact; rounded once into ``field``), univariate in one
/// common variable (``var`` names it). ``tol``: the largest relative backward error
/// accepted (any positive number, read exactly). ``field``: ``"q"`` (exact arithmetic, the
/// default), ``"f64"``, ``"mpfr:BITS"`` (or ``prec=BITS``), ``"ball:BITS"``, ``"ball-f64"``. ``weights``:
/// ``"normwise"`` (the default), ``"hybrid"``, ``"coefficientwise"``.
#[pyfunction]
#[pyo3(signature = (a, b, *, tol, field = None, prec = None, weights = None, var = None))]
#[allow(clippy::too_many_arguments)]
pub fn approx_gcd(
    py: Python<'_>,
    a: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
    tol: &Bound<'_, PyAny>,
    field: Option<&str>,
    prec: Option<u32>,
    weights: Option<&str>,
    var: Option<String>,
) -> PyResult<ApproxGcd> {
    let a = Poly::exact_from_py(a)?;
    let b = Poly::exact_from_py(b)?;
    let w = self::weights(weights, Weights::Normwise)?;
    let opts = ApproxGcdOptions::new(1e-10)
        .with_tolerance(tolerance(tol, "tol")?)
        .with_weights(w);
    let spec = field_or_prec(field, prec)?.unwrap_or(FieldSpec::Q);
    compute(py, move || match spec {
        FieldSpec::ComplexF64 => complex(&a, &b, var.as_deref(), &ComplexF64Field, &opts, w),
        FieldSpec::ComplexMpfr(bits) => {
            let field = ComplexMpfrField::try_new(bits)?;
            complex(&a, &b, var.as_deref(), &field, &opts, w)
        }
        _ => hensel_lab::with_real_field!(spec, f => {
            let (r, var) = approx_gcd_of_exact(&a, &b, var.as_deref(), &f, &opts)?;
            capture(&r, &var, w)
        }, other => Err(Error::invalid(format!(
            "approx_gcd runs over {APPROX_GCD_FIELDS}, not field={other}"
        )))),
    })
}

/// The approximate GCD over a complex field: `I` in `a` and `b` is the imaginary unit.
fn complex<K: PyField + LsqField>(
    a: &MultiPoly<RationalField>,
    b: &MultiPoly<RationalField>,
    var: Option<&str>,
    field: &K,
    opts: &ApproxGcdOptions,
    w: Weights,
) -> hensel_lab::Result<ApproxGcd> {
    let a = reduce_imaginary_unit(a, "I", field)?;
    let b = reduce_imaginary_unit(b, "I", field)?;
    let (r, var) = approx_gcd_in_field(&a, &b, var, opts)?;
    capture(&r, &var, w)
}
