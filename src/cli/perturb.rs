//! `hensel-lab perturb`: eigenvalue (and eigenvector) perturbation series of the aircraft
//! matrix, (4.6)–(4.12) with the corrected recurrence.

use super::{AircraftArgs, FieldSpec, OutputArgs, PrecisionArgs};
use crate::algorithms::perturbation::{EigenSeries, eigen_perturbation, split_low_high};
use crate::algorithms::roots::{RootOptions, roots_exact_with};
use crate::domain::{
    ComplexField, ComplexMpfrField, ConvertExact, MpfrField, NumericField, NumericRing,
    RationalField,
};
use crate::encode::json::{self, Envelope, JsonField};
use crate::encode::number::float_full;
use crate::error::{Error, Result};
use crate::matrix::Matrix;
use crate::matrix::charpoly::charpoly_berkowitz;
use crate::model::build_model;
use crate::model::control::PARAMETERS;
use crate::poly::MultiPolyRing;
use crate::poly::substitute_values;
use serde_json::{Value, json};

/// The command-line arguments of `perturb` (working precision `--prec`, default 256 bits;
/// real eigenvalues in MPFR, complex ones in complex MPFR).
#[derive(clap::Args, Clone, Debug)]
pub struct PerturbArgs {
    /// `--aircraft [FILE]`, `--constants` (default: the paper's aircraft and constants).
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    /// Fixed parameter values, e.g. alpha_m0=1/1000; the other parameters are expanded in.
    #[arg(long, value_name = "NAME=VALUE,...", default_value = "alpha_m0=1/1000")]
    pub at: String,
    /// The order k (total degree).
    #[arg(long, default_value_t = 3)]
    pub order: u32,
    /// `--prec` (default 256).
    #[command(flatten)]
    pub precision: PrecisionArgs,
    /// Also print the eigenvector series.
    #[arg(long)]
    pub vectors: bool,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The working precision of `perturb` when `--prec` is not given.
pub const DEFAULT_PREC: u32 = 256;

fn series_json<F: NumericField + JsonField>(s: &EigenSeries<F>, vectors: bool) -> Value {
    let mut v = json!({
        "eigenvalue_series": json::poly(&s.eigenvalue()),
        "condition": json::measure(s.condition),
        "normalisation_index": s.normalisation_index + 1,
    });
    if vectors {
        v["eigenvector_series"] = Value::Array(s.eigenvector().iter().map(json::poly).collect());
    }
    v
}

fn run_in<F: ConvertExact + JsonField>(
    field: &F,
    low: &Matrix<RationalField>,
    high: &Matrix<MultiPolyRing<RationalField>>,
    zeta: F::Element,
    order: u32,
    vectors: bool,
) -> Result<Value> {
    let a_low = low.change_field(field)?;
    let ring = MultiPolyRing::new(field.clone(), high.ring().vars().clone());
    let data = high
        .entries()
        .iter()
        .map(|e| e.change_field(field))
        .collect::<Result<Vec<_>>>()?;
    let a_high = Matrix::new(ring, high.rows(), high.cols(), data)?;
    let s = eigen_perturbation(&a_low, &a_high, &zeta, order)?;
    Ok(series_json(&s, vectors))
}

/// Runs `perturb`: for every simple eigenvalue ζ of A_low = A(parameters = 0) the series
/// λ(u) (and v(u)) to total degree k in the free parameters.
///
/// # Errors
/// Bad `--at`, a parameter left without value that is not an expansion parameter.
pub fn perturb_command(args: &PerturbArgs) -> Result<(String, Value)> {
    let prec = args.precision.prec.unwrap_or(DEFAULT_PREC);
    let aircraft = args.aircraft.load()?;
    let model = build_model(&aircraft, args.aircraft.constant_set(), false)?;
    let at = super::series::assignments(Some(&args.at), "--at")?;
    for (n, _) in &at {
        if !PARAMETERS.contains(&n.as_str()) {
            return Err(Error::invalid(format!(
                "--at: '{n}' is not one of {}",
                PARAMETERS.join(", ")
            )));
        }
    }
    let params: Vec<&str> = PARAMETERS
        .iter()
        .copied()
        .filter(|p| !at.iter().any(|(n, _)| n == p))
        .collect();
    if params.is_empty() {
        return Err(Error::invalid(
            "every parameter has a value: nothing to expand in",
        ));
    }
    // checked once before any eigenvalue (their errors are reported per eigenvalue)
    let n = model.a.rows() as u64;
    crate::limits::check_series_work(
        "the eigenvalue perturbation series",
        args.order.into(),
        params.len() as u64,
        n * n,
    )?;
    let ring = model.a.ring().clone();
    let entries = model
        .a
        .entries()
        .iter()
        .map(|e| substitute_values(e, &at))
        .collect::<Result<Vec<_>>>()?;
    let a = Matrix::new(ring, 9, 9, entries)?;
    let (low, high) = split_low_high(&a, &params)?;
    let cp = charpoly_berkowitz(&low)?;
    let digits = ((prec as f64) * std::f64::consts::LOG10_2) as u32;
    let eig = roots_exact_with(&cp, &RootOptions::new(digits.clamp(15, 300)))?;
    let mut out = Vec::new();
    for r in &eig.roots {
        let zeta_json = json!({"re": float_full(&r.re), "im": float_full(&r.im), "multiplicity": r.multiplicity});
        if r.multiplicity > 1 {
            out.push(json!({"zeta": zeta_json, "skipped": "not a simple eigenvalue: no Taylor series (use the Hensel construction)"}));
            continue;
        }
        let result = if r.is_real {
            let f = MpfrField::try_new(prec)?;
            run_in(
                &f,
                &low,
                &high,
                f.from_rational(&super::exact_midpoint(&r.re)?),
                args.order,
                args.vectors,
            )
        } else {
            let c = ComplexMpfrField::try_new(prec)?;
            let rf = c.real_field();
            let z = c.from_parts(
                &rf.from_rational(&super::exact_midpoint(&r.re)?),
                &rf.from_rational(&super::exact_midpoint(&r.im)?),
            );
            run_in(&c, &low, &high, z, args.order, args.vectors)
        };
        let mut v = match result {
            Ok(v) => v,
            Err(e) => json!({"error": e.to_string()}),
        };
        v["zeta"] = zeta_json;
        out.push(v);
    }
    let value = Envelope::new("perturb", &FieldSpec::Mpfr(prec)).wrap(json!({
        "at": at.iter().map(|(n, v)| json!({"name": n, "value": json::rational(v)})).collect::<Vec<_>>(),
        "params": params,
        "order": args.order,
        "method": "corrected recurrence (4.12) with the lambda^(k) v^(0) term; A_low = A(params = 0)",
        "eigenvalues": out,
    }));
    let mut text = format!(
        "eigenvalue series in ({}) to order {} ({} bits)\n",
        params.join(", "),
        args.order,
        prec
    );
    for e in value["eigenvalues"].as_array().into_iter().flatten() {
        text += &format!(
            "zeta = {} {}\n",
            e["zeta"]["re"].as_str().unwrap_or(""),
            e["zeta"]["im"].as_str().unwrap_or("")
        );
        if let Some(s) = e["skipped"].as_str().or(e["error"].as_str()) {
            text += &format!("  {s}\n");
            continue;
        }
        for (m, c) in json::terms_text(&e["eigenvalue_series"]) {
            text += &format!("  {m:>20}  {c}\n");
        }
    }
    Ok((text.trim_end().to_string(), value))
}
