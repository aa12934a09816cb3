//! The root locus of the aircraft's eigenvalues: the roots of `C(X, am, e, f)` as one
//! parameter moves along a grid and the others stay fixed.

use crate::algorithms::roots::roots_exact;
use crate::encode::number::rational_exact;
use crate::error::{Error, Result};
use crate::model::{Aircraft, ConstantSet, build_model, model_charpoly};
use crate::poly::substitute_values;
use rug::Rational;
use serde::Serialize;

/// The eigenvalues at one parameter value.
#[derive(Clone, Debug, Serialize)]
pub struct LocusPoint {
    /// The moving parameter's value, exactly (`p/q`).
    pub value: String,
    /// The roots of C (real, imaginary parts), certified to `digits` digits.
    pub roots: Vec<(f64, f64)>,
}

/// A root locus along one parameter.
#[derive(Clone, Debug, Serialize)]
pub struct RootLocus {
    /// The moving parameter.
    pub param: String,
    /// The fixed parameters and their values, exactly as given (`p/q`, e.g. `1/1000`).
    pub fixed: Vec<(String, String)>,
    /// The points, in grid order.
    pub points: Vec<LocusPoint>,
}

/// The roots of the paper's `C(X, am, e, f)` for `param` on the grid `values` (exact
/// rationals), the other parameters at `fixed`; each root certified to 10 digits.
///
/// # Errors
/// When a parameter name is unknown.
pub fn root_locus(
    param: &str,
    values: &[Rational],
    fixed: &[(&str, Rational)],
) -> Result<RootLocus> {
    let m = build_model(&Aircraft::paper(), ConstantSet::Paper, false)?;
    let c = model_charpoly(&m)?.c;
    let assign: Vec<(String, Rational)> = fixed
        .iter()
        .map(|(n, v)| (n.to_string(), v.clone()))
        .collect();
    let c = substitute_values(&c, &assign)?;
    let mut points = Vec::with_capacity(values.len());
    for v in values {
        let u = substitute_values(&c, &[(param.to_string(), v.clone())])?;
        if u.vars().len() > 1 && u.terms().any(|(e, _)| e[1..].iter().any(|&d| d > 0)) {
            return Err(Error::invalid(format!(
                "the root locus along {param} needs every other parameter fixed"
            )));
        }
        let dense = u.univariate_at_zero(0);
        let roots = roots_exact(&dense, 10)?;
        points.push(LocusPoint {
            value: rational_exact(v),
            roots: roots
                .roots
                .iter()
                .flat_map(|r| std::iter::repeat_n((r.re.to_f64(), r.im.to_f64()), r.multiplicity))
                .collect(),
        });
    }
    Ok(RootLocus {
        param: param.into(),
        fixed: fixed
            .iter()
            .map(|(n, v)| (n.to_string(), rational_exact(v)))
            .collect(),
        points,
    })
}

impl RootLocus {
    /// The legend entry: the moving parameter and the fixed ones with their values as given,
    /// e.g. `f_plus varying (alpha_m0 = 1/1000, e_plus = 0)`.
    pub fn label(&self) -> String {
        let fixed: Vec<String> = self
            .fixed
            .iter()
            .map(|(n, v)| format!("{n} = {v}"))
            .collect();
        format!("{} varying ({})", self.param, fixed.join(", "))
    }
}

/// `n + 1` equally spaced exact rationals from `a` to `b`.
pub fn grid(a: &Rational, b: &Rational, n: u32) -> Vec<Rational> {
    (0..=n)
        .map(|i| a.clone() + Rational::from(b - a) * Rational::from((i, n.max(1))))
        .collect()
}
