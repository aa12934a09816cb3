//! `sqf`: the exact square-free decomposition (`SquareFree`) and the approximate tolerance
//! ladder (`SqfLadder` of `Structure`, with `Centre`s), as ``hensel-lab sqf [--approx]``.

use crate::aircraft::{Aircraft, constant_set};
use crate::captured::{Captured, dense_to_any, measure_to_py};
use crate::charpoly::{assignments, substitute};
use crate::compute::compute;
use crate::errors::invalid;
use crate::poly::{AnyPoly, Poly, PyField, field_spec, pythonize_json};
use crate::values::{py_to_parts, rational_to_fraction};
use hensel_lab::Error;
use hensel_lab::algorithms::approx_gcd::Weights;
use hensel_lab::algorithms::sqf::{
    APPROX_SQF_FIELDS, ApproxSqf, Centre as EngineCentre, SqfOptions, SqfStructure,
    approx_squarefree_of_exact, exact_squarefree, ladder_json, squarefree_input, structure_json,
};
use hensel_lab::domain::{FieldSpec, Magnitude, RationalField, RealField};
use hensel_lab::model::{build_model, model_charpoly};
use hensel_lab::poly::{DensePoly, MultiPoly};
use pyo3::prelude::*;
use pyo3::types::{PyComplex, PyDict, PyList};
use rug::Rational;

/// A tolerance given as any positive number (read exactly).
pub fn tolerance(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Magnitude> {
    let (re, im) = py_to_parts(obj)
        .map_err(|e| Python::attach(|py| invalid(format!("{what}: {}", e.value(py)))))?;
    if im != 0 || re <= 0 {
        return Err(invalid(format!(
            "{what}: {obj} must be a positive real number"
        )));
    }
    Ok(Magnitude::from_rational(&re))
}

/// `weights=`: normwise, hybrid or coefficientwise.
pub fn weights(name: Option<&str>, default: Weights) -> PyResult<Weights> {
    name.map_or(Ok(default), |w| {
        Weights::parse(w, "weights").map_err(crate::errors::engine_error)
    })
}

pub(crate) fn factor_list(factors: &[(AnyPoly, usize)]) -> Vec<(Poly, usize)> {
    factors
        .iter()
        .map(|(p, m)| (Poly { inner: p.clone() }, *m))
        .collect()
}

/// `[{"multiplicity", "poly"}]` with `Poly` values (the shape of the JSON's `factors`).
pub(crate) fn factor_dicts<'py>(
    py: Python<'py>,
    factors: &[(AnyPoly, usize)],
) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    for (p, m) in factor_list(factors) {
        let f = PyDict::new(py);
        f.set_item("multiplicity", m)?;
        f.set_item("poly", p)?;
        list.append(f)?;
    }
    Ok(list)
}

/// The exact square-free decomposition ``p = leading · ∏ f_i^i`` over Q.
///
/// ``factors`` is ``[(f_i, i)]`` (monic, square-free, pairwise coprime ``Poly``, ascending
/// multiplicity); ``str()`` is the product as the command line prints it.
#[pyclass(module = "hensel_lab", frozen)]
pub struct SquareFree {
    var: String,
    leading: Rational,
    factors: Vec<(AnyPoly, usize)>,
    json: serde_json::Value,
    text: String,
}

#[pymethods]
impl SquareFree {
    /// The variable.
    #[getter]
    fn var(&self) -> String {
        self.var.clone()
    }

    /// The leading coefficient (``Fraction``).
    #[getter]
    fn leading<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        rational_to_fraction(py, &self.leading)
    }

    /// ``[(factor, multiplicity)]``.
    #[getter]
    fn factors(&self) -> Vec<(Poly, usize)> {
        factor_list(&self.factors)
    }

    /// The multiplicities, ascending.
    #[getter]
    fn multiplicities(&self) -> Vec<usize> {
        self.factors.iter().map(|(_, m)| *m).collect()
    }

    /// The degree of the polynomial decomposed.
    #[getter]
    fn degree(&self) -> u64 {
        self.json["degree"].as_u64().unwrap_or(0)
    }

    /// ``{"var", "degree", "leading", "exact", "method", "factors": [{"multiplicity",
    /// "poly"}]}``: ``Fraction`` / ``Poly`` values, or the command line's JSON with
    /// ``strings=True``.
    #[pyo3(signature = (strings = false))]
    fn to_dict<'py>(&self, py: Python<'py>, strings: bool) -> PyResult<Bound<'py, PyAny>> {
        let d = pythonize_json(py, &self.json)?;
        if !strings {
            d.set_item("leading", self.leading(py)?)?;
            d.set_item("factors", factor_dicts(py, &self.factors)?)?;
        }
        Ok(d)
    }

    fn __len__(&self) -> usize {
        self.factors.len()
    }

    fn __str__(&self) -> String {
        self.text.clone()
    }

    fn __repr__(&self) -> String {
        format!("SquareFree({})", self.text)
    }
}

/// A point of the complex plane with coordinates in the field of an approximate
/// decomposition: ``re`` and ``im`` are the field's Python values (``Ball`` in a ball field,
/// whose radius is the centre's certified accuracy).
#[pyclass(module = "hensel_lab", frozen)]
#[derive(Clone)]
pub struct Centre {
    re: Captured,
    im: Captured,
    json: serde_json::Value,
}

impl Centre {
    pub(crate) fn of<F: PyField + RealField>(
        f: &F,
        c: &EngineCentre<F>,
    ) -> hensel_lab::Result<Self> {
        Ok(Centre {
            re: Captured::of(f, &c.re)?,
            im: Captured::of(f, &c.im)?,
            json: serde_json::json!({"re": f.encode(&c.re), "im": f.encode(&c.im)}),
        })
    }
}

#[pymethods]
impl Centre {
    /// The real part.
    #[getter]
    fn re<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.re.to_py(py)
    }

    /// The imaginary part (exactly 0 for a real centre).
    #[getter]
    fn im<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.im.to_py(py)
    }

    /// True when the imaginary part is exactly zero.
    #[getter]
    fn is_real(&self) -> bool {
        self.im.is_exact_zero()
    }

    /// The accuracy the field certifies: the larger radius of the two parts in a ball
    /// field (``mpmath.mpf``), ``None`` in the other fields (they certify nothing).
    #[getter]
    fn accuracy<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        if !self.re.is_ball() {
            return Ok(None);
        }
        measure_to_py(py, self.re.radius().max(self.im.radius())).map(Some)
    }

    fn __complex__<'py>(&self, py: Python<'py>) -> Bound<'py, PyComplex> {
        PyComplex::from_doubles(py, self.re.to_f64(), self.im.to_f64())
    }

    /// ``{"re", "im"}``: Python values, or the command line's encoding with ``strings=True``.
    #[pyo3(signature = (strings = false))]
    pub(crate) fn to_dict<'py>(
        &self,
        py: Python<'py>,
        strings: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        if strings {
            return pythonize_json(py, &self.json);
        }
        let d = PyDict::new(py);
        d.set_item("re", self.re(py)?)?;
        d.set_item("im", self.im(py)?)?;
        Ok(d.into_any())
    }

    fn __repr__(&self) -> String {
        format!("Centre({})", self.json)
    }
}

/// One rung of the approximate square-free ladder: a multiplicity structure near the input.
///
/// ``multiplicities`` (the clusters', each ≥ 2, descending) with their ``centres`` (input
/// variable; ``centres_scaled`` in the scaled variable X = s·x), the monic ``cofactor``
/// (``cofactor_scaled``), the paper's ``tolerance_remainder`` (‖R‖∞), the ``backward_error``
/// (smallest relative perturbation with exactly this structure), ``paper_backward_error``,
/// the ``refined_centres`` and square-free ``factors`` ``[(F_j, j)]`` of the
/// pejorative-manifold fit, its ``condition``, ``iterations``; sizes are ``mpmath.mpf``.
#[pyclass(module = "hensel_lab", frozen)]
#[derive(Clone)]
pub struct Structure {
    multiplicities: Vec<usize>,
    structure: Vec<usize>,
    centres: Vec<Centre>,
    centres_scaled: Vec<Centre>,
    refined_centres: Vec<Centre>,
    cofactor: AnyPoly,
    cofactor_scaled: AnyPoly,
    factors: Vec<(AnyPoly, usize)>,
    factors_scaled: Vec<(AnyPoly, usize)>,
    tolerance_remainder: Magnitude,
    backward_error: Magnitude,
    paper_backward_error: Option<Magnitude>,
    condition: Magnitude,
    condition_absolute: Magnitude,
    from_paper_method: bool,
    iterations: usize,
    json: serde_json::Value,
}

fn centres_of<F: PyField + RealField>(
    f: &F,
    v: &[EngineCentre<F>],
) -> hensel_lab::Result<Vec<Centre>> {
    v.iter().map(|c| Centre::of(f, c)).collect()
}

pub(crate) fn factors_of<F: PyField>(
    v: &[(DensePoly<F>, usize)],
    var: &str,
) -> hensel_lab::Result<Vec<(AnyPoly, usize)>> {
    v.iter()
        .map(|(p, m)| Ok((dense_to_any(p, var)?, *m)))
        .collect()
}

impl Structure {
    fn of<F: PyField + RealField>(s: &SqfStructure<F>, var: &str) -> hensel_lab::Result<Self> {
        let f = s.cofactor.ring();
        Ok(Structure {
            multiplicities: s.multiplicities.clone(),
            structure: s.structure.clone(),
            centres: centres_of(f, &s.centres)?,
            centres_scaled: centres_of(f, &s.centres_scaled)?,
            refined_centres: centres_of(f, &s.refined_centres)?,
            cofactor: dense_to_any(&s.cofactor, var)?,
            cofactor_scaled: dense_to_any(&s.cofactor_scaled, "X")?,
            factors: factors_of(&s.factors, var)?,
            factors_scaled: factors_of(&s.factors_scaled, "X")?,
            tolerance_remainder: s.tolerance_remainder,
            backward_error: s.backward_error,
            paper_backward_error: s.paper_backward_error,
            condition: s.condition,
            condition_absolute: s.condition_absolute,
            from_paper_method: s.from_paper_method,
            iterations: s.iterations,
            json: structure_json(s, var),
        })
    }
}

#[pymethods]
impl Structure {
    /// The multiplicities of the clusters (each ≥ 2), descending.
    #[getter]
    fn multiplicities(&self) -> Vec<usize> {
        self.multiplicities.clone()
    }

    /// Every distinct root's multiplicity, descending.
    #[getter]
    fn structure(&self) -> Vec<usize> {
        self.structure.clone()
    }

    /// The cluster centres in the input's variable (parallel to ``multiplicities``).
    #[getter]
    fn centres(&self) -> Vec<Centre> {
        self.centres.clone()
    }

    /// The centres in the scaled variable X = s·x (the paper prints these).
    #[getter]
    fn centres_scaled(&self) -> Vec<Centre> {
        self.centres_scaled.clone()
    }

    /// The refined multiple roots (input variable).
    #[getter]
    fn refined_centres(&self) -> Vec<Centre> {
        self.refined_centres.clone()
    }

    /// The monic cofactor in the input's variable.
    #[getter]
    fn cofactor(&self) -> Poly {
        Poly {
            inner: self.cofactor.clone(),
        }
    }

    /// The cofactor in the scaled variable X.
    #[getter]
    fn cofactor_scaled(&self) -> Poly {
        Poly {
            inner: self.cofactor_scaled.clone(),
        }
    }

    /// The refined square-free factors ``[(F_j, j)]`` (monic, input variable).
    #[getter]
    fn factors(&self) -> Vec<(Poly, usize)> {
        factor_list(&self.factors)
    }

    /// The factors in the scaled variable X.
    #[getter]
    fn factors_scaled(&self) -> Vec<(Poly, usize)> {
        factor_list(&self.factors_scaled)
    }

    /// The paper's tolerance ‖R‖∞ (``mpmath.mpf``).
    #[getter]
    fn tolerance_remainder<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.tolerance_remainder)
    }

    /// The relative backward error of the structure (``mpmath.mpf``).
    #[getter]
    fn backward_error<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.backward_error)
    }

    /// The backward error reached from the paper's decomposition, or ``None``.
    #[getter]
    fn paper_backward_error<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        self.paper_backward_error
            .map(|m| measure_to_py(py, m))
            .transpose()
    }

    /// Zeng's structured condition number (relative).
    #[getter]
    fn condition<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.condition)
    }

    /// The absolute structured condition number ‖J⁺‖₂.
    #[getter]
    fn condition_absolute<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.condition_absolute)
    }

    /// True when centres, cofactor and tolerance come from the paper's remainder sequence.
    #[getter]
    #[allow(clippy::wrong_self_convention)]
    fn from_paper_method(&self) -> bool {
        self.from_paper_method
    }

    /// Gauss–Newton iterations of the refinement.
    #[getter]
    fn iterations(&self) -> usize {
        self.iterations
    }

    /// The structure's fields as a dict: Python values, or the command line's JSON with
    /// ``strings=True``.
    #[pyo3(signature = (strings = false))]
    fn to_dict<'py>(&self, py: Python<'py>, strings: bool) -> PyResult<Bound<'py, PyAny>> {
        let d = pythonize_json(py, &self.json)?;
        if strings {
            return Ok(d);
        }
        let centres = |v: &[Centre]| -> PyResult<Bound<'py, PyList>> {
            let l = PyList::empty(py);
            for c in v {
                l.append(c.to_dict(py, false)?)?;
            }
            Ok(l)
        };
        d.set_item("centres", centres(&self.centres)?)?;
        d.set_item("centres_scaled", centres(&self.centres_scaled)?)?;
        d.set_item("refined_centres", centres(&self.refined_centres)?)?;
        d.set_item("cofactor", self.cofactor())?;
        d.set_item("cofactor_scaled", self.cofactor_scaled())?;
        d.set_item("factors", factor_dicts(py, &self.factors)?)?;
        d.set_item("tolerance_remainder", self.tolerance_remainder(py)?)?;
        d.set_item("backward_error", self.backward_error(py)?)?;
        d.set_item("paper_backward_error", self.paper_backward_error(py)?)?;
        d.set_item("condition", self.condition(py)?)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "Structure(multiplicities={:?}, backward_error={}, cofactor={})",
            self.multiplicities,
            self.backward_error,
            crate::on_poly!(&self.cofactor, p => p.to_string())
        )
    }
}

/// The tolerance ladder of an approximate square-free decomposition: the ``structures``
/// reachable within ``tolerance``, most multiple first (iterate over the ladder, index it,
/// ``len()``), and how the polynomial was normalised (``scaled``, ``scale`` s of (4.13),
/// ``leading``, ``working`` = P(X)).
#[pyclass(module = "hensel_lab", frozen)]
#[derive(Clone)]
pub struct SqfLadder {
    var: String,
    field: FieldSpec,
    scale: Captured,
    leading: Captured,
    working: AnyPoly,
    tolerance: Magnitude,
    rounding_floor: Magnitude,
    structures: Vec<Structure>,
    json: serde_json::Value,
}

pub(crate) fn capture_ladder<F: PyField + RealField>(
    l: &ApproxSqf<F>,
    var: &str,
) -> hensel_lab::Result<SqfLadder> {
    let f = l.working.ring();
    Ok(SqfLadder {
        var: var.to_string(),
        field: f.spec(),
        scale: Captured::of(f, &l.scale)?,
        leading: Captured::of(f, &l.leading)?,
        working: dense_to_any(&l.working, "X")?,
        tolerance: l.tolerance,
        rounding_floor: l.rounding_floor,
        structures: l
            .structures
            .iter()
            .map(|s| Structure::of(s, var))
            .collect::<hensel_lab::Result<_>>()?,
        json: ladder_json(l, var),
    })
}

#[pymethods]
impl SqfLadder {
    /// The structures, most multiple first.
    #[getter]
    fn structures(&self) -> Vec<Structure> {
        self.structures.clone()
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

    /// Whether the (4.13) scaling was applied.
    #[getter]
    fn scaled(&self) -> bool {
        self.json["scaled"].as_bool().unwrap_or(false)
    }

    /// The scale s of (4.13), P(X) = s^n·C(X/s) (1 when not scaled).
    #[getter]
    fn scale<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.scale.to_py(py)
    }

    /// The leading coefficient of the input.
    #[getter]
    fn leading<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.leading.to_py(py)
    }

    /// The working polynomial P(X) (monic; scaled unless ``scale=False``).
    #[getter]
    fn working(&self) -> Poly {
        Poly {
            inner: self.working.clone(),
        }
    }

    /// The tolerance (the largest backward error listed).
    #[getter]
    fn tolerance<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.tolerance)
    }

    /// Residuals at or below this count as zero.
    #[getter]
    fn rounding_floor<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.rounding_floor)
    }

    /// The weights of the backward errors (``normwise``, ``hybrid``, ``coefficientwise``).
    #[getter]
    fn weights(&self) -> String {
        self.json["weights"].as_str().unwrap_or("").to_string()
    }

    /// Candidate structures examined.
    #[getter]
    fn candidates(&self) -> u64 {
        self.json["candidates"].as_u64().unwrap_or(0)
    }

    /// The ladder as a dict: the command line's JSON fields, with Python values (or its
    /// strings with ``strings=True``).
    #[pyo3(signature = (strings = false))]
    fn to_dict<'py>(&self, py: Python<'py>, strings: bool) -> PyResult<Bound<'py, PyAny>> {
        let d = pythonize_json(py, &self.json)?;
        if strings {
            return Ok(d);
        }
        d.set_item("scale", self.scale(py)?)?;
        d.set_item("leading", self.leading(py)?)?;
        d.set_item("working", self.working())?;
        d.set_item("tolerance", self.tolerance(py)?)?;
        d.set_item("rounding_floor", self.rounding_floor(py)?)?;
        let l = PyList::empty(py);
        for s in &self.structures {
            l.append(s.to_dict(py, false)?)?;
        }
        d.set_item("structures", l)?;
        Ok(d)
    }

    fn __len__(&self) -> usize {
        self.structures.len()
    }

    fn __getitem__(&self, i: isize) -> PyResult<Structure> {
        let n = self.structures.len() as isize;
        let k = if i < 0 { i + n } else { i };
        if k < 0 || k >= n {
            return Err(pyo3::exceptions::PyIndexError::new_err(format!(
                "structure {i} of a ladder of {n}"
            )));
        }
        Ok(self.structures[k as usize].clone())
    }

    fn __repr__(&self) -> String {
        let rungs: Vec<String> = self
            .structures
            .iter()
            .map(|s| format!("{:?}", s.multiplicities))
            .collect();
        format!(
            "SqfLadder(field='{}', tolerance={}, structures=[{}])",
            self.field,
            self.tolerance,
            rungs.join(", ")
        )
    }
}

/// The exact polynomial of `poly`: a `Poly`, text, or an `Aircraft` (its C).
/// `constants` applies to an aircraft only (`--constants` needs `--aircraft`).
pub fn exact_input(
    py: Python<'_>,
    poly: &Bound<'_, PyAny>,
    constants: Option<&str>,
) -> PyResult<MultiPoly<RationalField>> {
    if let Ok(a) = poly.cast::<Aircraft>() {
        let a = a.get().inner.clone();
        let set = constant_set(constants)?;
        return compute(py, move || {
            let m = build_model(&a, set, false)?;
            Ok(model_charpoly(&m)?.c)
        });
    }
    if constants.is_some() {
        return Err(invalid("constants= applies to an Aircraft"));
    }
    Poly::exact_from_py(poly)
}

/// `field=` or its shorthand `prec=BITS` (`"mpfr:BITS"`), not both.
pub fn field_or_prec(field: Option<&str>, prec: Option<u32>) -> PyResult<Option<FieldSpec>> {
    match (field, prec) {
        (Some(_), Some(_)) => Err(invalid(
            "give field= or its shorthand prec= (mpfr:BITS), not both",
        )),
        (Some(f), None) => field_spec(f).map(Some),
        (None, Some(bits)) => field_spec(&format!("mpfr:{bits}")).map(Some),
        (None, None) => Ok(None),
    }
}

/// The square-free decomposition of a univariate polynomial (as ``hensel-lab sqf``).
///
/// ``poly``: a ``Poly``, text, or an ``Aircraft`` (its C = det(X·I − A)/X with the
/// constants ``constants``: ``"paper"``, the default, or ``"derived"``); ``at={"alpha_m0": 0, ...}`` gives the other variables values first, ``var``
/// names the variable when several remain declared. Without ``approx`` the exact
/// decomposition over Q (a ``SquareFree``). With ``approx=True`` the tolerance ladder (a
/// ``SqfLadder`` of ``Structure``): ``tol`` (default 1e-3, any positive number, read
/// exactly), ``field`` (``"q"`` — exact arithmetic, the default —, ``"f64"``,
/// ``"mpfr:BITS"`` or its shorthand ``prec=BITS``, ``"ball:BITS"``, ``"ball-f64"``),
/// ``weights`` (``"hybrid"`` — the
/// default —, ``"normwise"``, ``"coefficientwise"``), ``scale=False`` skips the (4.13)
/// scaling. With ``approx=True, noise=θ`` (a non-negative number, or ``"data"``: from the
/// decimal length of the coefficients of a text input, else the field's unit roundoff) the
/// multiplicity structure at that noise level (a ``SqfAtNoise``): the structure of highest
/// multiplicity within backward error θ, its roots, condition and attainable digits, and the
/// ladder at θ; ``weights`` then defaults to ``"coefficientwise"``, ``tol`` and
/// ``scale=False`` do not apply, and exact input runs in MPFR at a precision chosen from θ.
/// With ``field="complex-f64"`` or ``"complex-mpfr:BITS"`` (``I`` in the text the imaginary
/// unit) the structure at a noise level over the complex numbers (no ladder there).
#[pyfunction]
#[pyo3(signature = (poly, *, approx = false, tol = None, field = None, prec = None, weights = None, scale = true, at = None, var = None, constants = None, noise = None))]
#[allow(clippy::too_many_arguments)]
pub fn sqf(
    py: Python<'_>,
    poly: &Bound<'_, PyAny>,
    approx: bool,
    tol: Option<&Bound<'_, PyAny>>,
    field: Option<&str>,
    prec: Option<u32>,
    weights: Option<&str>,
    scale: bool,
    at: Option<&Bound<'_, PyDict>>,
    var: Option<String>,
    constants: Option<&str>,
    noise: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    let at = assignments(at)?;
    let p = substitute(&exact_input(py, poly, constants)?, &at)?;
    let spec = field_or_prec(field, prec)?;
    if !approx {
        if tol.is_some() || spec.is_some() || weights.is_some() || !scale || noise.is_some() {
            return Err(invalid(
                "tol, field, prec, weights, scale=False and noise need approx=True",
            ));
        }
        let result = compute(py, move || {
            let (d, var) = squarefree_input(&p, var.as_deref())?;
            let sq = exact_squarefree(&d)?;
            let factors = sq
                .factors
                .iter()
                .map(|(f, m)| Ok((dense_to_any(f, &var)?, *m)))
                .collect::<hensel_lab::Result<Vec<_>>>()?;
            Ok(SquareFree {
                json: sq.to_json(&var),
                text: sq.display(&var),
                leading: sq.leading,
                factors,
                var,
            })
        })?;
        return Ok(Bound::new(py, result)?.into_any().unbind());
    }
    if let Some(level) = noise {
        if tol.is_some() || !scale {
            return Err(invalid(
                "noise= is the tolerance and works on the unscaled coefficients: drop tol= and scale=False",
            ));
        }
        let theta = crate::sqf_noise::noise_level(level)?;
        let text = poly.extract::<String>().ok();
        let w = self::weights(weights, Weights::Coefficientwise)?;
        return crate::sqf_noise::sqf_at_noise(py, p, var, theta, text, spec, w);
    }
    let tol = match tol {
        Some(t) => tolerance(t, "tol")?,
        None => Magnitude::from_f64(1e-3),
    };
    let opts = SqfOptions::new(1e-3)
        .with_tolerance(tol)
        .with_scale(scale)
        .with_weights(self::weights(weights, Weights::Hybrid)?);
    let spec = spec.unwrap_or(FieldSpec::Q);
    let ladder = compute(py, move || {
        let (d, var) = squarefree_input(&p, var.as_deref())?;
        hensel_lab::with_real_field!(spec, f => {
            capture_ladder(&approx_squarefree_of_exact(&d, &f, &opts)?, &var)
        }, other => Err(Error::invalid(format!(
            "sqf(approx=True) runs over {APPROX_SQF_FIELDS}, not field={other}"
        ))))
    })?;
    Ok(Bound::new(py, ladder)?.into_any().unbind())
}
