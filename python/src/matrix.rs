//! `Matrix`: a square or rectangular matrix whose entries are polynomials (constants
//! included) over a field of the module, and its characteristic polynomial.

use crate::captured::Captured;
use crate::compute::compute;
use crate::errors::{engine_error, invalid};
use crate::poly::{AnyPoly, Poly, PyField, field_spec};
use crate::values::py_to_parts;
use hensel_lab::Error;
use hensel_lab::domain::{
    BallF64Field, BallMpfrField, ComplexF64Field, ComplexMpfrField, ConvertExact, F64Field,
    FieldSpec, MpfrField, RationalField, ZeroTest,
};
use hensel_lab::limits::{Limit, check};
use hensel_lab::matrix::blocks::{FactoredCharpoly, charpoly_factored, charpoly_factored_q};
use hensel_lab::matrix::charpoly::{
    charpoly, charpoly_berkowitz, charpoly_hessenberg, charpoly_interpolation, charpoly_modular,
    charpoly_q, check_charpoly_exponents,
};
use hensel_lab::matrix::minors::{charpoly_minors, charpoly_minors_q};
use hensel_lab::matrix::{Matrix as EngineMatrix, parse_matrix};
use hensel_lab::poly::{MultiPoly, MultiPolyRing, Vars};
use pyo3::exceptions::{PyIndexError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyList, PyString};

/// A matrix over the polynomial ring of one of the module's fields.
#[derive(Clone, Debug)]
pub enum AnyMatrix {
    /// Exact rationals.
    Q(EngineMatrix<MultiPolyRing<RationalField>>),
    /// IEEE double precision.
    F64(EngineMatrix<MultiPolyRing<F64Field>>),
    /// MPFR at a fixed precision.
    Mpfr(EngineMatrix<MultiPolyRing<MpfrField>>),
    /// Complex f64.
    ComplexF64(EngineMatrix<MultiPolyRing<ComplexF64Field>>),
    /// Complex MPFR.
    ComplexMpfr(EngineMatrix<MultiPolyRing<ComplexMpfrField>>),
    /// Balls with MPFR midpoints.
    BallMpfr(EngineMatrix<MultiPolyRing<BallMpfrField>>),
    /// Balls with f64 midpoints.
    BallF64(EngineMatrix<MultiPolyRing<BallF64Field>>),
}

/// Runs `$body` with `$m` bound to the typed matrix inside an `AnyMatrix`.
#[macro_export]
macro_rules! on_matrix {
    ($any:expr, $m:ident => $body:expr) => {
        match $any {
            $crate::matrix::AnyMatrix::Q($m) => $body,
            $crate::matrix::AnyMatrix::F64($m) => $body,
            $crate::matrix::AnyMatrix::Mpfr($m) => $body,
            $crate::matrix::AnyMatrix::ComplexF64($m) => $body,
            $crate::matrix::AnyMatrix::ComplexMpfr($m) => $body,
            $crate::matrix::AnyMatrix::BallMpfr($m) => $body,
            $crate::matrix::AnyMatrix::BallF64($m) => $body,
        }
    };
}

/// A field whose matrices [`AnyMatrix`] holds.
pub trait MatrixField: PyField + hensel_lab::domain::NumericField {
    /// `m` inside its [`AnyMatrix`] variant.
    fn wrap_matrix(m: EngineMatrix<MultiPolyRing<Self>>) -> AnyMatrix;
    /// The polynomial inside `p` when `p` is over this field.
    fn unwrap_poly(p: AnyPoly) -> Option<MultiPoly<Self>>;
}

macro_rules! matrix_field {
    ($field:ty, $variant:ident) => {
        impl MatrixField for $field {
            fn wrap_matrix(m: EngineMatrix<MultiPolyRing<Self>>) -> AnyMatrix {
                AnyMatrix::$variant(m)
            }
            fn unwrap_poly(p: AnyPoly) -> Option<MultiPoly<Self>> {
                match p {
                    AnyPoly::$variant(q) => Some(q),
                    _ => None,
                }
            }
        }
    };
}

matrix_field!(RationalField, Q);
matrix_field!(F64Field, F64);
matrix_field!(MpfrField, Mpfr);
matrix_field!(ComplexF64Field, ComplexF64);
matrix_field!(ComplexMpfrField, ComplexMpfr);
matrix_field!(BallMpfrField, BallMpfr);
matrix_field!(BallF64Field, BallF64);

/// How [`Matrix::charpoly`] computes `det(x·I − A)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Berkowitz, division-free (any entries, every field).
    Berkowitz,
    /// The product of the characteristic polynomials of the diagonal blocks.
    Blocks,
    /// Hessenberg reduction (constant entries only).
    Hessenberg,
    /// Z/p images on a grid, interpolation and CRT (exact matrices, field "q").
    Modular,
    /// Evaluation and interpolation over Q (exact matrices, field "q").
    Interpolation,
    /// Expansion into minors (sparse matrices; any field).
    Minors,
    /// The engine's choice by cost: Berkowitz or minors, and over Q minors or modular.
    Auto,
}

impl Method {
    /// The method named `name` (default Berkowitz).
    pub fn parse(name: Option<&str>) -> PyResult<Method> {
        match name.unwrap_or("berkowitz") {
            "berkowitz" => Ok(Method::Berkowitz),
            "blocks" => Ok(Method::Blocks),
            "hessenberg" => Ok(Method::Hessenberg),
            "modular" => Ok(Method::Modular),
            "interpolation" => Ok(Method::Interpolation),
            "minors" => Ok(Method::Minors),
            "auto" => Ok(Method::Auto),
            other => Err(invalid(format!(
                "method='{other}' (expected berkowitz, blocks, hessenberg, modular, \
                 interpolation, minors or auto)"
            ))),
        }
    }
}

/// The matrix over the same field with the characteristic variable `var` put first in its
/// ring's variables (the entries must not contain it).
fn with_char_var<F: MatrixField>(
    m: &EngineMatrix<MultiPolyRing<F>>,
    var: &str,
) -> hensel_lab::Result<EngineMatrix<MultiPolyRing<F>>> {
    let vars = m.ring().vars();
    if let Some(i) = vars.index_of(var)
        && m.entries()
            .iter()
            .any(|e| e.degree_in(i).is_some_and(|d| d > 0))
    {
        return Err(Error::invalid(format!(
            "the characteristic variable '{var}' occurs in the entries; choose another with var="
        )));
    }
    let names = std::iter::once(var.to_string())
        .chain(vars.names().iter().filter(|n| *n != var).cloned())
        .collect::<Vec<_>>();
    let new_vars = Vars::new(&names)?;
    let ring = MultiPolyRing::new(m.ring().base().clone(), new_vars.clone());
    let data = m
        .entries()
        .iter()
        .map(|e| e.with_vars(&new_vars))
        .collect::<hensel_lab::Result<Vec<_>>>()?;
    EngineMatrix::new(ring, m.rows(), m.cols(), data)
}

/// `det(var·I − m)` by `method`, in the variables `[var] + the entries' variables`.
pub fn charpoly_of<F: MatrixField>(
    m: &EngineMatrix<MultiPolyRing<F>>,
    var: &str,
    method: Method,
) -> hensel_lab::Result<MultiPoly<F>> {
    let m = with_char_var(m, var)?;
    match method {
        Method::Berkowitz => {
            check_charpoly_exponents(&m)?;
            MultiPoly::from_univariate(0, &charpoly_berkowitz(&m)?)
        }
        Method::Blocks => Ok(charpoly_factored(&m)?.poly),
        Method::Minors => {
            check_charpoly_exponents(&m)?;
            MultiPoly::from_univariate(0, &charpoly_minors(&m)?)
        }
        Method::Auto => {
            check_charpoly_exponents(&m)?;
            MultiPoly::from_univariate(0, &charpoly(&m)?)
        }
        Method::Hessenberg => {
            if let Some(e) = m.entries().iter().find(|e| !e.is_constant()) {
                return Err(Error::invalid(format!(
                    "method='hessenberg' needs constant entries, not {e}; use berkowitz"
                )));
            }
            let f = m.ring().base().clone();
            let numeric = m.map(&f, |e| e.constant_term());
            let p = charpoly_hessenberg(&numeric, &ZeroTest::EXACT)?;
            let vars = m.ring().vars().clone();
            let n = vars.len();
            let terms = p
                .coeffs()
                .iter()
                .enumerate()
                .map(|(k, c)| {
                    let mut e = vec![0u32; n];
                    e[0] = k as u32;
                    (e, c.clone())
                })
                .collect();
            Ok(MultiPoly::from_terms(f, vars, terms))
        }
        Method::Modular | Method::Interpolation => Err(Error::invalid(
            "method='modular' and 'interpolation' run over exact matrices (field \"q\")",
        )),
    }
}

/// `det(var·I − m)` of an exact matrix, by any method.
pub fn charpoly_exact(
    m: &EngineMatrix<MultiPolyRing<RationalField>>,
    var: &str,
    method: Method,
) -> hensel_lab::Result<MultiPoly<RationalField>> {
    match method {
        Method::Modular => {
            let m = with_char_var(m, var)?;
            MultiPoly::from_univariate(0, &charpoly_modular(&m)?)
        }
        Method::Interpolation => {
            let m = with_char_var(m, var)?;
            check_charpoly_exponents(&m)?;
            charpoly_interpolation(&m, var)
        }
        Method::Blocks => Ok(charpoly_factored_q(&with_char_var(m, var)?)?.poly),
        Method::Minors => {
            let m = with_char_var(m, var)?;
            check_charpoly_exponents(&m)?;
            match charpoly_minors_q(&m, u64::MAX)? {
                Some(p) => MultiPoly::from_univariate(0, &p),
                // monomials that do not pack into 64 bits: the generic expansion
                None => MultiPoly::from_univariate(0, &charpoly_minors(&m)?),
            }
        }
        Method::Auto => MultiPoly::from_univariate(0, &charpoly_q(&with_char_var(m, var)?)?),
        other => charpoly_of(m, var, other),
    }
}

/// The block-factored `det(var·I − m)` ([`charpoly_factored`]).
pub fn factored_of<F: MatrixField>(
    m: &EngineMatrix<MultiPolyRing<F>>,
    var: &str,
) -> hensel_lab::Result<FactoredCharpoly<F>> {
    charpoly_factored(&with_char_var(m, var)?)
}

/// An exact matrix rounded entry by entry into the field `f`.
pub fn from_exact<F: MatrixField>(
    m: &EngineMatrix<MultiPolyRing<RationalField>>,
    f: F,
) -> hensel_lab::Result<AnyMatrix> {
    let vars = m.ring().vars().clone();
    let data = m
        .entries()
        .iter()
        .map(|e| e.change_field(&f))
        .collect::<hensel_lab::Result<Vec<_>>>()?;
    Ok(F::wrap_matrix(EngineMatrix::new(
        MultiPolyRing::new(f, vars),
        m.rows(),
        m.cols(),
        data,
    )?))
}

fn from_entries<F: MatrixField>(
    f: F,
    rows: usize,
    cols: usize,
    entries: Vec<AnyPoly>,
) -> PyResult<AnyMatrix> {
    let mut vars = Vars::empty();
    for e in &entries {
        vars = vars.union(&e.vars());
    }
    let mut data = Vec::with_capacity(entries.len());
    for e in entries {
        let p = F::unwrap_poly(e)
            .ok_or_else(|| invalid("an entry is over another field (internal)"))?;
        data.push(p.with_vars(&vars).map_err(engine_error)?);
    }
    let ring = MultiPolyRing::new(f, vars);
    Ok(F::wrap_matrix(
        EngineMatrix::new(ring, rows, cols, data).map_err(engine_error)?,
    ))
}

/// A matrix whose entries are numbers or polynomials over one field.
///
/// ``Matrix([[1, "1/2"], ["a", Poly("b + 1")]], field="q")`` from rows (numbers of any
/// kind, text in the expression syntax, ``Poly``); ``Matrix(text)`` from the command line's
/// matrix format (first line ``R C``, then ``R`` lines of ``C`` entries separated by ``,``;
/// blank lines and ``#`` comments ignored). Every number is read exactly and rounded once
/// into ``field``. ``m[i, j]`` is an entry (a Python value when constant, else a ``Poly``);
/// ``m.charpoly()`` the characteristic polynomial ``det(x·I − A)``.
#[pyclass(module = "hensel_lab", frozen)]
#[derive(Clone)]
pub struct Matrix {
    /// The matrix.
    pub inner: AnyMatrix,
}

impl Matrix {
    fn spec(&self) -> FieldSpec {
        on_matrix!(&self.inner, m => m.ring().base().spec())
    }

    fn entry_to_py<'py, F: MatrixField>(
        py: Python<'py>,
        e: &MultiPoly<F>,
    ) -> PyResult<Bound<'py, PyAny>> {
        if e.is_constant() {
            Captured::of(e.ring(), &e.constant_term())
                .map_err(engine_error)?
                .to_py(py)
        } else {
            Ok(Bound::new(
                py,
                Poly {
                    inner: F::wrap(e.clone()),
                },
            )?
            .into_any())
        }
    }

    fn index(&self, key: &Bound<'_, PyAny>) -> PyResult<(usize, usize)> {
        let (rows, cols) = self.dim();
        let (i, j): (i64, i64) = key
            .extract()
            .map_err(|_| PyTypeError::new_err("a matrix index is a pair m[i, j] of ints"))?;
        let fix = |k: i64, n: usize, what: &str| -> PyResult<usize> {
            let k2 = if k < 0 { k + n as i64 } else { k };
            if k2 < 0 || k2 >= n as i64 {
                return Err(PyIndexError::new_err(format!(
                    "{what} index {k} out of range for {rows}×{cols}"
                )));
            }
            Ok(k2 as usize)
        };
        Ok((fix(i, rows, "row")?, fix(j, cols, "column")?))
    }
}

/// The entries of `rows` (a list of lists) as polynomials over `spec`, with the shape.
fn entries_of(rows: &Bound<'_, PyAny>, spec: FieldSpec) -> PyResult<(usize, usize, Vec<AnyPoly>)> {
    let rows: Vec<Bound<'_, PyAny>> = rows.extract().map_err(|_| {
        PyTypeError::new_err("Matrix takes a list of rows (lists of entries) or the matrix text")
    })?;
    let n = rows.len();
    let mut m = None;
    let mut entries = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        let row: Vec<Bound<'_, PyAny>> = row.extract().map_err(|_| {
            PyTypeError::new_err(format!("row {} of the matrix is not a list", i + 1))
        })?;
        match m {
            None => m = Some(row.len()),
            Some(len) if len != row.len() => {
                return Err(invalid(format!(
                    "row {} has {} entries, row 1 has {len}",
                    i + 1,
                    row.len()
                )));
            }
            _ => {}
        }
        for (j, e) in row.iter().enumerate() {
            let p = if e.cast::<Poly>().is_ok() || e.cast::<PyString>().is_ok() {
                Poly::from_py(e, Some(spec))
            } else {
                py_to_parts(e).and_then(|parts| constant_in(spec, parts))
            };
            entries.push(p.map_err(|err| {
                Python::attach(|py| {
                    let msg = err.value(py).to_string();
                    invalid(format!("entry [{i}, {j}] of the matrix: {msg}"))
                })
            })?);
        }
    }
    let m = m.unwrap_or(0);
    check(Limit::MatrixDim, "the matrix dimension", n.max(m) as u64).map_err(engine_error)?;
    Ok((n, m, entries))
}

fn constant_in(spec: FieldSpec, parts: (rug::Rational, rug::Rational)) -> PyResult<AnyPoly> {
    let vars = Vars::empty();
    crate::on_field!(spec, f => {
        let c = f.from_rational_parts(&parts.0, &parts.1).map_err(engine_error)?;
        Ok(PyField::wrap(MultiPoly::constant(f, vars, c)))
    })
}

#[pymethods]
impl Matrix {
    /// From rows (a list of lists of numbers, text or ``Poly``) or the matrix text, over
    /// ``field`` (default ``"q"``).
    #[new]
    #[pyo3(signature = (data, field = "q"))]
    fn py_new(py: Python<'_>, data: &Bound<'_, PyAny>, field: &str) -> PyResult<Self> {
        let spec = field_spec(field)?;
        if let Ok(s) = data.cast::<PyString>() {
            let text = s.to_cow()?.into_owned();
            let inner = compute(py, move || {
                let exact = parse_matrix(&text, None)?;
                crate::on_engine_field!(spec, f => from_exact(&exact, f))
            })?;
            return Ok(Matrix { inner });
        }
        let (n, m, entries) = entries_of(data, spec)?;
        let inner = crate::on_field!(spec, f => from_entries(f, n, m, entries))?;
        Ok(Matrix { inner })
    }

    /// ``(rows, columns)``.
    #[getter]
    fn dim(&self) -> (usize, usize) {
        on_matrix!(&self.inner, m => (m.rows(), m.cols()))
    }

    /// The field's name (``"q"``, ``"mpfr:256"``, ...).
    #[getter]
    fn field(&self) -> String {
        self.spec().to_string()
    }

    /// The variables of the entries (the parameters), in order.
    #[getter]
    fn vars(&self) -> Vec<String> {
        on_matrix!(&self.inner, m => m.ring().vars().names().to_vec())
    }

    /// The entry ``m[i, j]`` (0-based; negative indices count from the end): a Python value
    /// of the field when constant, else a ``Poly``.
    fn __getitem__<'py>(
        &self,
        py: Python<'py>,
        key: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (i, j) = self.index(key)?;
        on_matrix!(&self.inner, m => Matrix::entry_to_py(py, m.get(i, j)))
    }

    /// The entries as a list of rows (see ``m[i, j]``).
    fn to_list<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let (rows, cols) = self.dim();
        let out = PyList::empty(py);
        for i in 0..rows {
            let row = PyList::empty(py);
            for j in 0..cols {
                row.append(on_matrix!(&self.inner, m => Matrix::entry_to_py(py, m.get(i, j)))?)?;
            }
            out.append(row)?;
        }
        Ok(out)
    }

    /// The same matrix over another field (one correct rounding per coefficient).
    fn change_field(&self, field: &str) -> PyResult<Matrix> {
        let spec = field_spec(field)?;
        let exact = on_matrix!(&self.inner, m => {
            let vars = m.ring().vars().clone();
            let data = m
                .entries()
                .iter()
                .map(|e| e.change_field(&RationalField))
                .collect::<hensel_lab::Result<Vec<_>>>()
                .map_err(engine_error)?;
            EngineMatrix::new(MultiPolyRing::new(RationalField, vars), m.rows(), m.cols(), data)
                .map_err(engine_error)?
        });
        let inner = crate::on_field!(spec, f => from_exact(&exact, f).map_err(engine_error))?;
        Ok(Matrix { inner })
    }

    /// The characteristic polynomial ``det(var·I − A)`` as a ``Poly`` in ``var`` and the
    /// entries' variables. ``method``: ``"berkowitz"`` (the default; division-free, any
    /// entries), ``"blocks"`` (the product over the diagonal blocks), ``"hessenberg"``
    /// (constant entries), ``"modular"`` or ``"interpolation"`` (exact matrices only).
    #[pyo3(signature = (var = "x", method = None))]
    fn charpoly(&self, py: Python<'_>, var: &str, method: Option<&str>) -> PyResult<Poly> {
        let method = Method::parse(method)?;
        let m = self.inner.clone();
        let var = var.to_string();
        let inner = compute(py, move || match &m {
            AnyMatrix::Q(m) => Ok(AnyPoly::Q(charpoly_exact(m, &var, method)?)),
            other => on_matrix!(other, m => Ok(PyField::wrap(charpoly_of(m, &var, method)?))),
        })?;
        Ok(Poly { inner })
    }

    /// Exact equality: same field, shape, variables and entries.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        let Ok(o) = other.cast::<Matrix>() else {
            return false;
        };
        match (&self.inner, &o.get().inner) {
            (AnyMatrix::Q(a), AnyMatrix::Q(b)) => a.eq_exact(b),
            (AnyMatrix::F64(a), AnyMatrix::F64(b)) => a.eq_exact(b),
            (AnyMatrix::Mpfr(a), AnyMatrix::Mpfr(b)) => a.eq_exact(b),
            (AnyMatrix::ComplexF64(a), AnyMatrix::ComplexF64(b)) => a.eq_exact(b),
            (AnyMatrix::ComplexMpfr(a), AnyMatrix::ComplexMpfr(b)) => a.eq_exact(b),
            (AnyMatrix::BallMpfr(a), AnyMatrix::BallMpfr(b)) => a.eq_exact(b),
            (AnyMatrix::BallF64(a), AnyMatrix::BallF64(b)) => a.eq_exact(b),
            _ => false,
        }
    }

    /// The matrix in the command line's matrix format (``R C``, then the rows).
    fn __str__(&self) -> String {
        on_matrix!(&self.inner, m => m.to_string())
    }

    fn __repr__(&self) -> String {
        let (r, c) = self.dim();
        let rows: Vec<String> = self
            .__str__()
            .lines()
            .skip(1)
            .map(|l| format!("[{l}]"))
            .collect();
        format!(
            "Matrix({r}×{c}, field='{}', [{}])",
            self.spec(),
            rows.join(", ")
        )
    }

    fn __len__(&self) -> usize {
        self.dim().0
    }
}
