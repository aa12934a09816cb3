//! `sqf(approx=True, noise=θ)`: the multiplicity structure at a noise level
//! (`SqfAtNoise`, its `NoisyStructure`s), as ``hensel-lab sqf --approx --noise θ``.

use crate::captured::measure_to_py;
use crate::compute::compute;
use crate::errors::invalid;
use crate::poly::{AnyPoly, Poly, PyField, pythonize_json};
use crate::sqf::{Centre, SqfLadder, capture_ladder, factor_dicts, factor_list, factors_of};
use crate::values::py_to_parts;
use hensel_lab::Error;
use hensel_lab::algorithms::approx_gcd::Weights;
use hensel_lab::algorithms::linalg::LsqField;
use hensel_lab::algorithms::sqf::{
    APPROX_SQF_FIELDS, NoiseOptions, NoiseSource, NoiseSqf, NoisyStructure as EngineStructure,
    decimal_noise, noise_answer_json, noise_field, noise_json,
    squarefree_at_noise_complex_of_exact, squarefree_at_noise_mpfr, squarefree_at_noise_of_exact,
    squarefree_input,
};
use hensel_lab::domain::{
    ComplexF64Field, ComplexMpfrField, FieldSpec, Magnitude, RationalField, RealField,
};
use hensel_lab::encode::json::JsonField;
use hensel_lab::poly::MultiPoly;
use pyo3::prelude::*;
use pyo3::types::PyList;

/// One multiplicity structure fitted at a noise level: ``structure`` (every distinct root's
/// multiplicity, descending), ``roots`` ``[(Centre, multiplicity)]``, ``factors``
/// ``[(F_j, j)]``, ``backward_error``, the structure-preserving ``condition`` (relative) and
/// ``condition_absolute``, ``attainable_digits`` (−log10(κ·θ), a float), ``iterations``,
/// ``source`` (the candidate generator that found it).
#[pyclass(module = "hensel_lab", frozen)]
#[derive(Clone)]
pub struct NoisyStructure {
    structure: Vec<usize>,
    roots: Vec<(Centre, usize)>,
    factors: Vec<(AnyPoly, usize)>,
    backward_error: Magnitude,
    condition: Magnitude,
    condition_absolute: Magnitude,
    attainable_digits: f64,
    iterations: usize,
    source: String,
    json: serde_json::Value,
}

impl NoisyStructure {
    /// `field` is the real field of the structure's field (the roots' parts are in it).
    fn of<F>(field: &F::Real, s: &EngineStructure<F>, var: &str) -> hensel_lab::Result<Self>
    where
        F: PyField + LsqField,
        F::Real: PyField + RealField + JsonField,
    {
        Ok(NoisyStructure {
            structure: s.structure.clone(),
            roots: s
                .roots
                .iter()
                .map(|(z, m)| Ok((Centre::of(field, z)?, *m)))
                .collect::<hensel_lab::Result<_>>()?,
            factors: factors_of(&s.factors, var)?,
            backward_error: s.backward_error,
            condition: s.condition,
            condition_absolute: s.condition_absolute,
            attainable_digits: s.attainable_digits,
            iterations: s.iterations,
            source: s.source.name(),
            json: hensel_lab::algorithms::sqf::noisy_structure_json(s, var),
        })
    }
}

#[pymethods]
impl NoisyStructure {
    /// Every distinct root's multiplicity, descending.
    #[getter]
    fn structure(&self) -> Vec<usize> {
        self.structure.clone()
    }

    /// The distinct roots ``[(Centre, multiplicity)]``, multiplicity descending.
    #[getter]
    fn roots(&self) -> Vec<(Centre, usize)> {
        self.roots.clone()
    }

    /// The square-free factors ``[(F_j, j)]`` (monic) of the nearest polynomial.
    #[getter]
    fn factors(&self) -> Vec<(Poly, usize)> {
        factor_list(&self.factors)
    }

    /// The relative backward error (``mpmath.mpf``).
    #[getter]
    fn backward_error<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.backward_error)
    }

    /// The structure-preserving condition number of the roots, relative (``mpmath.mpf``).
    #[getter]
    fn condition<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.condition)
    }

    /// The absolute condition number ‖J⁺‖₂ (``mpmath.mpf``).
    #[getter]
    fn condition_absolute<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.condition_absolute)
    }

    /// −log10(κ·θ), at least 0: the relative accuracy the data allow the roots, in digits.
    #[getter]
    fn attainable_digits(&self) -> f64 {
        self.attainable_digits
    }

    /// Gauss–Newton iterations of the fit.
    #[getter]
    fn iterations(&self) -> usize {
        self.iterations
    }

    /// The candidate generator that found it: ``gcd-chain-G``, ``residues``, ``ladder``,
    /// ``split``, ``repartition``, ``transfer``, ``clusters`` or ``simple``.
    #[getter]
    fn source(&self) -> String {
        self.source.clone()
    }

    /// The fields as a dict: Python values, or the command line's JSON with ``strings=True``.
    #[pyo3(signature = (strings = false))]
    fn to_dict<'py>(&self, py: Python<'py>, strings: bool) -> PyResult<Bound<'py, PyAny>> {
        let d = pythonize_json(py, &self.json)?;
        if strings {
            return Ok(d);
        }
        let roots = PyList::empty(py);
        for (c, m) in &self.roots {
            let r = c.to_dict(py, false)?;
            r.set_item("multiplicity", m)?;
            roots.append(r)?;
        }
        d.set_item("roots", roots)?;
        d.set_item("factors", factor_dicts(py, &self.factors)?)?;
        d.set_item("backward_error", self.backward_error(py)?)?;
        d.set_item("condition", self.condition(py)?)?;
        d.set_item("condition_absolute", self.condition_absolute(py)?)?;
        d.set_item("attainable_digits", self.attainable_digits)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "NoisyStructure(structure={:?}, backward_error={}, attainable_digits={:.2})",
            self.structure, self.backward_error, self.attainable_digits
        )
    }
}

/// The multiplicity structure of a polynomial at a noise level θ: the ``answer`` (the
/// structure of highest multiplicity within backward error θ, a ``NoisyStructure``), the
/// structures of as many distinct roots within θ as well (``also_within_noise``), the
/// other ``alternatives`` fitted, the ``noise`` and where it came from (``noise_source``:
/// ``given``, ``decimal-digits``, ``roundoff``), the ``weights``, the working ``field``, and
/// the tolerance ``ladder`` at θ (a ``SqfLadder``).
#[pyclass(module = "hensel_lab", frozen)]
pub struct SqfAtNoise {
    var: String,
    field: FieldSpec,
    noise: Magnitude,
    noise_source: NoiseSource,
    weights: Weights,
    answer: NoisyStructure,
    also_within_noise: Vec<Vec<usize>>,
    alternatives: Vec<NoisyStructure>,
    ladder: Option<SqfLadder>,
    json: serde_json::Value,
}

fn capture<F: PyField + RealField>(
    a: &NoiseSqf<F>,
    source: NoiseSource,
    var: &str,
) -> hensel_lab::Result<SqfAtNoise> {
    let mut out = capture_without_ladder(a, source, var)?;
    out.ladder = a
        .ladder
        .as_ref()
        .map(|l| capture_ladder(l, var))
        .transpose()?;
    out.json = noise_json(a, source, var);
    Ok(out)
}

/// The answer without the tolerance ladder: over the complex fields (no ladder there), and
/// the part shared with the real fields.
fn capture_without_ladder<F>(
    a: &NoiseSqf<F>,
    source: NoiseSource,
    var: &str,
) -> hensel_lab::Result<SqfAtNoise>
where
    F: PyField + LsqField,
    F::Real: PyField + RealField + JsonField,
{
    let f = a.working.ring();
    let real = f.real_field();
    Ok(SqfAtNoise {
        var: var.to_string(),
        field: f.spec(),
        noise: a.noise,
        noise_source: source,
        weights: a.weights,
        answer: NoisyStructure::of(&real, &a.answer, var)?,
        also_within_noise: a.also_within_noise.clone(),
        alternatives: a
            .alternatives
            .iter()
            .map(|s| NoisyStructure::of(&real, s, var))
            .collect::<hensel_lab::Result<_>>()?,
        ladder: None,
        json: noise_answer_json(a, source, var),
    })
}

#[pymethods]
impl SqfAtNoise {
    /// The structure of highest multiplicity within the noise level.
    #[getter]
    fn answer(&self) -> NoisyStructure {
        self.answer.clone()
    }

    /// Shorthand for ``answer.structure``.
    #[getter]
    fn structure(&self) -> Vec<usize> {
        self.answer.structure.clone()
    }

    /// Shorthand for ``answer.roots``.
    #[getter]
    fn roots(&self) -> Vec<(Centre, usize)> {
        self.answer.roots.clone()
    }

    /// The other structures with as many distinct roots as the answer that lie within the
    /// noise too (multiplicity lists): non-empty when the data do not determine how the
    /// multiplicity is shared among the roots.
    #[getter]
    fn also_within_noise(&self) -> Vec<Vec<usize>> {
        self.also_within_noise.clone()
    }

    /// The other structures fitted, ascending backward error.
    #[getter]
    fn alternatives(&self) -> Vec<NoisyStructure> {
        self.alternatives.clone()
    }

    /// The tolerance ladder at the noise level (``SqfLadder``), or ``None``.
    #[getter]
    fn ladder(&self) -> Option<SqfLadder> {
        self.ladder.clone()
    }

    /// The noise level θ (``mpmath.mpf``).
    #[getter]
    fn noise<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        measure_to_py(py, self.noise)
    }

    /// Where θ came from: ``given``, ``decimal-digits`` or ``roundoff``.
    #[getter]
    fn noise_source(&self) -> &'static str {
        self.noise_source.name()
    }

    /// The weights of the noise: ``coefficientwise``, ``normwise`` or ``hybrid``.
    #[getter]
    fn weights(&self) -> &'static str {
        self.weights.short_name()
    }

    /// The field the numerical phases ran in, e.g. ``"mpfr:96"``.
    #[getter]
    fn field(&self) -> String {
        self.field.to_string()
    }

    /// The variable.
    #[getter]
    fn var(&self) -> String {
        self.var.clone()
    }

    /// The whole answer as a dict: Python values, or the command line's JSON with
    /// ``strings=True``.
    #[pyo3(signature = (strings = false))]
    fn to_dict<'py>(&self, py: Python<'py>, strings: bool) -> PyResult<Bound<'py, PyAny>> {
        let d = pythonize_json(py, &self.json)?;
        if strings {
            return Ok(d);
        }
        d.set_item("answer", self.answer.to_dict(py, false)?)?;
        let alt = PyList::empty(py);
        for s in &self.alternatives {
            alt.append(s.to_dict(py, false)?)?;
        }
        d.set_item("alternatives", alt)?;
        d.set_item("noise", self.noise(py)?)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "SqfAtNoise(noise={}, structure={:?}, attainable_digits={:.2}, field='{}')",
            self.noise, self.answer.structure, self.answer.attainable_digits, self.field
        )
    }
}

/// `noise=`: a non-negative number (read exactly), or ``"data"`` for the default from the
/// data (`None`).
pub fn noise_level(obj: &Bound<'_, PyAny>) -> PyResult<Option<Magnitude>> {
    if let Ok(s) = obj.extract::<String>() {
        return match s.as_str() {
            "data" | "auto" => Ok(None),
            _ => Err(invalid(format!(
                "noise: '{s}' (expected a non-negative number or 'data')"
            ))),
        };
    }
    let (re, im) = py_to_parts(obj)
        .map_err(|e| Python::attach(|py| invalid(format!("noise: {}", e.value(py)))))?;
    if im != 0 || re < 0 {
        return Err(invalid(format!(
            "noise: {obj} must be a non-negative real number"
        )));
    }
    Ok(Some(Magnitude::from_rational(&re)))
}

/// The structure at a noise level over a complex field (`I` in `p` the imaginary unit).
fn complex<K>(
    p: &MultiPoly<RationalField>,
    var: Option<String>,
    field: &K,
    noise: Option<Magnitude>,
    decimal: Option<(Magnitude, u32)>,
    opts: &NoiseOptions,
) -> hensel_lab::Result<SqfAtNoise>
where
    K: PyField + LsqField,
    K::Real: PyField + RealField + JsonField,
{
    let (a, source, var) =
        squarefree_at_noise_complex_of_exact(p, var.as_deref(), field, noise, decimal, opts)?;
    capture_without_ladder(&a, source, &var)
}

/// Runs the structure at a noise level for `sqf(approx=True, noise=...)`: `text` is the
/// input as typed (for the default noise from its decimals), `spec` the field asked for
/// (`None` or q: MPFR at a precision chosen from θ and the condition).
pub fn sqf_at_noise(
    py: Python<'_>,
    p: MultiPoly<RationalField>,
    var: Option<String>,
    noise: Option<Magnitude>,
    text: Option<String>,
    spec: Option<FieldSpec>,
    weights: Weights,
) -> PyResult<Py<PyAny>> {
    let decimal = text.as_deref().and_then(decimal_noise);
    let opts = NoiseOptions::new(Magnitude::ZERO).with_weights(weights);
    let result = compute(py, move || {
        if spec.is_some_and(|s| s.is_complex()) {
            return match spec {
                Some(FieldSpec::ComplexF64) => {
                    complex(&p, var, &ComplexF64Field, noise, decimal, &opts)
                }
                Some(FieldSpec::ComplexMpfr(bits)) => {
                    let field = ComplexMpfrField::try_new(bits)?;
                    complex(&p, var, &field, noise, decimal, &opts)
                }
                _ => Err(Error::Internal(
                    "a complex field that is not complex".into(),
                )),
            };
        }
        let (d, var) = squarefree_input(&p, var.as_deref())?;
        let n = d.degree().unwrap_or(0);
        match spec {
            None | Some(FieldSpec::Q) => {
                let start = noise.or(decimal.map(|x| x.0)).unwrap_or(Magnitude::ZERO);
                let FieldSpec::Mpfr(bits) = noise_field(FieldSpec::Q, start, n) else {
                    return Err(Error::Internal("noise_field of q is not MPFR".into()));
                };
                let exact = noise.is_none() && decimal.is_none();
                let given = if exact { Some(Magnitude::ZERO) } else { noise };
                let (a, source) = squarefree_at_noise_mpfr(&d, bits, given, decimal, &opts)?;
                let source = if exact { NoiseSource::Roundoff } else { source };
                capture(&a, source, &var)
            }
            Some(spec) => hensel_lab::with_real_field!(spec, f => {
                let (a, source) = squarefree_at_noise_of_exact(&d, &f, noise, decimal, &opts)?;
                capture(&a, source, &var)
            }, other => Err(Error::invalid(format!(
                "sqf(approx=True, noise=...) runs over {APPROX_SQF_FIELDS}, not field={other}"
            )))),
        }
    })?;
    Ok(Bound::new(py, result)?.into_any().unbind())
}
