//! `hensel-lab sqf` and `hensel-lab gcd`: exact and approximate square-free decomposition and
//! GCDs of univariate polynomials (and exact multivariate GCDs).
//!
//! * `sqf (EXPR | --file F) [--json]` — exact square-free decomposition over Q:
//!   `{"var", "degree", "leading", "factors": [{"multiplicity", "poly"}]}`.
//! * `sqf --approx [--tol T] [--field FIELD | --prec BITS] [--no-scale] [--weights W] ...
//!   [--json]` — the tolerance ladder of [`crate::algorithms::sqf::approx_squarefree`]:
//!   `{"structures": [{"multiplicities", "centres", "cofactor", "tolerance_remainder",
//!   "backward_error", ...}], "scale", ...}`, most multiple first. Without `--field` the
//!   computation runs over Q (exact arithmetic, the tolerance deciding); with `--field f64`,
//!   `mpfr:BITS` (`--prec BITS`), `ball:BITS` or `ball-f64` in that field.
//! * `gcd A B [--tol T] [--field FIELD | --prec BITS] [--json]` — without `--tol` the exact
//!   GCD over Q (any number of variables); with `--tol` the approximate GCD of univariate
//!   inputs, over Q by default or in the field given (`complex-f64`, `complex-mpfr:BITS`
//!   read `I` as the imaginary unit).
//! * `sqf --approx --noise θ --field complex-f64 | complex-mpfr:BITS` — the structure at a
//!   noise level of a polynomial with complex coefficients (`I` the imaginary unit).
//!
//! Numbers that may exceed the f64 range are JSON strings.

use super::series::assignments;
use super::{AircraftArgs, FieldArgs, OutputArgs, PolySourceArgs, poly_or_aircraft};
use crate::algorithms::approx_gcd::{
    APPROX_GCD_FIELDS, ApproxGcd, ApproxGcdOptions, Weights, approx_gcd_in_field, approx_gcd_json,
    approx_gcd_of_exact,
};
use crate::algorithms::gcd::gcd_exact;
use crate::algorithms::linalg::LsqField;
use crate::algorithms::sqf::{
    APPROX_SQF_FIELDS, ApproxSqf, NoiseOptions, NoiseSource, NoiseSqf, SqfOptions,
    approx_squarefree_of_exact, decimal_noise, exact_squarefree, ladder_json, noise_answer_json,
    noise_field, noise_json, squarefree_at_noise_complex_of_exact, squarefree_at_noise_mpfr,
    squarefree_at_noise_of_exact, squarefree_input,
};
use crate::domain::{
    ComplexF64Field, ComplexMpfrField, ConvertExact, FieldSpec, Magnitude, MpfrField, NumericRing,
    RationalField, RealField, Ring,
};
use crate::encode::json::{Envelope, JsonField};
use crate::error::{Error, Result};
use crate::poly::substitute_values;
use crate::poly::{DensePoly, MultiPoly, ParseOptions, parse_exact, parse_with};
use rug::{Float, Rational};
use serde_json::Value;

/// The command-line arguments of `sqf`. Fields (with `--approx` only): q (the default), f64,
/// mpfr:BITS (`--prec BITS`), ball:BITS or ball-f64; with `--noise` also complex-f64 and
/// complex-mpfr:BITS (`I` the imaginary unit).
#[derive(clap::Args, Clone, Debug)]
pub struct SqfArgs {
    /// The polynomial: EXPR or `--file F`.
    #[command(flatten)]
    pub source: PolySourceArgs,
    /// Or the aircraft's C = det(X*I - A)/X: `--aircraft [FILE]`, `--constants`.
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    /// The variable (default: the only one).
    #[arg(long)]
    pub var: Option<String>,
    /// Values of other variables, e.g. alpha_m0=0,e_plus=0,f_plus=1/230.
    #[arg(long, value_name = "NAME=VALUE,...")]
    pub at: Option<String>,
    /// Approximate decomposition (the tolerance ladder) instead of the exact one.
    #[arg(long)]
    pub approx: bool,
    /// Tolerance of the approximate decomposition (default 1e-3).
    #[arg(long, requires = "approx", allow_hyphen_values = true)]
    pub tol: Option<String>,
    /// `--field` / `--prec` (only with --approx).
    #[command(flatten)]
    pub field: FieldArgs,
    /// Do not apply the (4.13) scaling first.
    #[arg(long, requires = "approx")]
    pub no_scale: bool,
    /// Backward-error weights: normwise, hybrid (default) or coefficientwise (the default
    /// with --noise).
    #[arg(long, requires = "approx")]
    pub weights: Option<String>,
    /// The noise level θ of the coefficients (relative, in the norm of --weights): answer
    /// the structure of highest multiplicity within backward error θ, its roots, condition
    /// and attainable digits (the ladder at θ follows). Without a value (or `data`): from the
    /// decimal length of the coefficients as given, else the field's unit roundoff.
    #[arg(
        long,
        requires = "approx",
        conflicts_with = "tol",
        num_args = 0..=1,
        default_missing_value = "data",
        allow_negative_numbers = true,
        value_name = "THETA"
    )]
    pub noise: Option<String>,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Runs `sqf` from its command-line arguments: builds the exact polynomial (EXPR, file or
/// aircraft; `--at` substituted), then [`sqf_report`].
///
/// # Errors
/// Bad input of any argument, and as [`sqf_report`].
pub fn sqf_command(args: &SqfArgs) -> Result<(String, Value)> {
    // the text is read (once) when the noise is to come from its decimals
    let from_data = args.noise.as_deref().is_some_and(is_from_data);
    let source_text = if from_data && args.source.is_given() && !args.aircraft.is_given() {
        if args.aircraft.constants.is_some() {
            return Err(Error::invalid("--constants needs --aircraft"));
        }
        Some(args.source.read()?)
    } else {
        None
    };
    let poly = match &source_text {
        Some(text) => parse_exact(text)?,
        None => poly_or_aircraft(&args.source, &args.aircraft)?,
    };
    let poly = substitute_values(&poly, &assignments(args.at.as_deref(), "--at")?)?;
    sqf_report(&SqfInput {
        noise: args.noise.clone(),
        source_text,
        poly,
        var: args.var.clone(),
        approx: args.approx,
        tol: args.tol.clone(),
        field: args.field.given(),
        no_scale: args.no_scale,
        weights: args.weights.clone(),
    })
}

/// The input of [`sqf_report`].
#[derive(Clone, Debug)]
pub struct SqfInput {
    /// The polynomial, exact (other variables already given values).
    pub poly: MultiPoly<RationalField>,
    /// The variable (default: the only one).
    pub var: Option<String>,
    /// Approximate decomposition (the tolerance ladder) instead of the exact one.
    pub approx: bool,
    /// The tolerance, e.g. `1e-3` (default 1e-3; only with `approx`).
    pub tol: Option<String>,
    /// The field of the approximate decomposition: q (the default: exact arithmetic), f64,
    /// mpfr:BITS, ball:BITS or ball-f64 (only with `approx`).
    pub field: Option<FieldSpec>,
    /// Do not apply the (4.13) scaling (only with `approx`).
    pub no_scale: bool,
    /// `normwise`, `hybrid` (default) or `coefficientwise` (the default with `noise`; only
    /// with `approx`).
    pub weights: Option<String>,
    /// The noise level θ (`--noise`): a positive number, or `data` (also `auto`) for the
    /// default from the data; only with `approx`, not with `tol`.
    pub noise: Option<String>,
    /// The input text, for the default noise from its decimals (`None`: no decimals known).
    pub source_text: Option<String>,
}

/// True for the `--noise` values that ask for the noise level from the data.
fn is_from_data(text: &str) -> bool {
    matches!(text, "data" | "auto")
}

/// The command-line arguments of `gcd`. Fields (with `--tol` only): q (the default), f64,
/// mpfr:BITS (`--prec BITS`), ball:BITS or ball-f64.
#[derive(clap::Args, Clone, Debug)]
pub struct GcdArgs {
    /// The first polynomial.
    pub a: String,
    /// The second polynomial.
    pub b: String,
    /// The variable of the approximate GCD (default: the only one).
    #[arg(long)]
    pub var: Option<String>,
    /// Tolerance: compute the approximate GCD.
    #[arg(long, allow_hyphen_values = true)]
    pub tol: Option<String>,
    /// `--field` / `--prec` (only with --tol).
    #[command(flatten)]
    pub field: FieldArgs,
    /// Weights: normwise (default), hybrid or coefficientwise.
    #[arg(long)]
    pub weights: Option<String>,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Parses a tolerance: a positive number such as `1e-10` or `1/1000` (any exponent), read
/// exactly ([`crate::domain::parse_rational`]) and held as an extended-range [`Magnitude`].
///
/// # Errors
/// [`Error::InvalidInput`] for text that is not a positive number.
///
/// ```
/// use hensel_lab::cli::parse_tolerance;
/// assert!((parse_tolerance("1e-400").unwrap().log10() + 400.0).abs() < 1e-9);
/// assert!(parse_tolerance("-1").is_err() && parse_tolerance("x").is_err());
/// ```
pub fn parse_tolerance(text: &str) -> Result<Magnitude> {
    let q = crate::domain::read_rational(text, "--tol")?;
    if q <= 0 {
        return Err(Error::invalid(format!("--tol: '{text}' must be positive")));
    }
    Ok(Magnitude::from_rational(&q))
}

/// Parses `--weights` ([`Weights::parse`]).
///
/// # Errors
/// [`Error::InvalidInput`] for an unknown name.
pub fn parse_weights(text: &str) -> Result<Weights> {
    Weights::parse(text, "--weights")
}

/// Runs `sqf`: the exact square-free decomposition, or the approximate tolerance ladder with
/// `approx`. Returns the text and the JSON object.
///
/// ```
/// use hensel_lab::cli::{SqfInput, sqf_report};
/// use hensel_lab::poly::parse_exact;
/// let args = SqfInput {
///     poly: parse_exact("3*(x - 1)^3*(x + 2)").unwrap(),
///     var: None, approx: false, tol: None, field: None, no_scale: false, weights: None,
///     noise: None, source_text: None,
/// };
/// let (_, json) = sqf_report(&args).unwrap();
/// assert_eq!(json["factors"][0]["multiplicity"], 1);
/// assert_eq!(json["factors"][0]["poly"]["text"], "x + 2");
/// assert_eq!(json["schema"], "hensel-lab/1");
/// assert_eq!(json["factors"][1]["multiplicity"], 3);
/// assert_eq!(json["leading"], "3");
/// ```
///
/// # Errors
/// [`Error::InvalidInput`] for several variables without `--var`, the zero polynomial, a
/// bad tolerance, precision or weight name, options of `--approx` without it, or a degree
/// below 2 with `--approx`.
pub fn sqf_report(args: &SqfInput) -> Result<(String, Value)> {
    if let Some(spec) = args.field.filter(|f| f.is_complex()) {
        return complex_sqf(args, spec);
    }
    let (p, var) = squarefree_input(&args.poly, args.var.as_deref())?;
    if !args.approx {
        if args.tol.is_some()
            || args.field.is_some()
            || args.no_scale
            || args.weights.is_some()
            || args.noise.is_some()
        {
            return Err(Error::invalid(
                "--tol, --field, --prec, --no-scale, --weights and --noise need --approx",
            ));
        }
        return exact_sqf(&p, &var);
    }
    if let Some(noise) = &args.noise {
        return noise_sqf(&p, &var, noise, args);
    }
    let tol = match &args.tol {
        Some(t) => parse_tolerance(t)?,
        None => Magnitude::from_f64(1e-3),
    };
    let weights = match &args.weights {
        Some(w) => parse_weights(w)?,
        None => Weights::Hybrid,
    };
    let opts = SqfOptions::new(1e-3)
        .with_tolerance(tol)
        .with_scale(!args.no_scale)
        .with_weights(weights);
    let field = args.field.unwrap_or(FieldSpec::Q);
    let name = field.to_string();
    crate::with_real_field!(field, f => {
        let ladder = approx_squarefree_of_exact(&p, &f, &opts)?;
        Ok(ladder_output(&ladder, &var, &name, f.precision_bits().unwrap_or(128)))
    }, other => Err(Error::invalid(format!(
        "sqf --approx runs over {APPROX_SQF_FIELDS}, not --field {other}"
    ))))
}

/// `sqf --approx --noise`: the structure at the noise level, in the field asked for or, for
/// exact data, in MPFR at a precision chosen from θ and the condition.
fn noise_sqf(
    p: &DensePoly<RationalField>,
    var: &str,
    noise: &str,
    args: &SqfInput,
) -> Result<(String, Value)> {
    let NoiseRequest {
        theta,
        decimal,
        opts,
    } = noise_request(noise, args)?;
    let n = p.degree().unwrap_or(0);
    match args.field {
        None | Some(FieldSpec::Q) => {
            let start = theta.or(decimal.map(|d| d.0)).unwrap_or(Magnitude::ZERO);
            let FieldSpec::Mpfr(bits) = noise_field(FieldSpec::Q, start, n) else {
                return Err(Error::Internal("noise_field of q is not MPFR".into()));
            };
            let exact = theta.is_none() && decimal.is_none();
            let given = if exact { Some(Magnitude::ZERO) } else { theta };
            let (a, source) = squarefree_at_noise_mpfr(p, bits, given, decimal, &opts)?;
            let source = if exact { NoiseSource::Roundoff } else { source };
            let name = format!(
                "q, numerical phases in mpfr:{}",
                a.precision_bits.unwrap_or(bits)
            );
            Ok(noise_output(
                &a,
                noise_json(&a, source, var),
                source,
                var,
                &name,
            ))
        }
        Some(spec) => {
            let name = spec.to_string();
            crate::with_real_field!(spec, f => {
                let (a, source) = squarefree_at_noise_of_exact(p, &f, theta, decimal, &opts)?;
                Ok(noise_output(&a, noise_json(&a, source, var), source, var, &name))
            }, other => Err(Error::invalid(format!(
                "sqf --approx --noise runs over {APPROX_SQF_FIELDS}, not --field {other}"
            ))))
        }
    }
}

/// What `--noise` asks for, over the real and the complex fields alike.
struct NoiseRequest {
    /// The noise given (`None`: from the data).
    theta: Option<Magnitude>,
    /// The noise of the input's decimals ([`decimal_noise`]) and their digits.
    decimal: Option<(Magnitude, u32)>,
    /// The options (weights; the noise is set when it is known).
    opts: NoiseOptions,
}

/// The checks and options of `--noise` shared by the real and the complex fields.
fn noise_request(noise: &str, args: &SqfInput) -> Result<NoiseRequest> {
    if args.tol.is_some() {
        return Err(Error::invalid(
            "--noise and --tol exclude each other: the noise level is the tolerance",
        ));
    }
    if args.no_scale {
        return Err(Error::invalid(
            "--noise works on the unscaled coefficients (the noise is relative to them): drop --no-scale",
        ));
    }
    let theta = if is_from_data(noise) {
        None
    } else {
        Some(parse_noise(noise)?)
    };
    let decimal = args.source_text.as_deref().and_then(decimal_noise);
    let weights = match &args.weights {
        Some(w) => parse_weights(w)?,
        None => Weights::Coefficientwise,
    };
    Ok(NoiseRequest {
        theta,
        decimal,
        opts: NoiseOptions::new(Magnitude::ZERO).with_weights(weights),
    })
}

/// `sqf` over a complex field (`--field complex-f64` or `complex-mpfr:BITS`): the variable
/// `I` of the input is the imaginary unit; only the structure at a noise level
/// (`--approx --noise`) runs there.
fn complex_sqf(args: &SqfInput, spec: FieldSpec) -> Result<(String, Value)> {
    let Some(noise) = args.noise.as_deref().filter(|_| args.approx) else {
        return Err(Error::invalid(format!(
            "over --field {spec}, sqf runs as the structure at a noise level only: give --approx --noise [THETA] (the exact decomposition and the tolerance ladder are over Q and the real fields)"
        )));
    };
    let request = noise_request(noise, args)?;
    match spec {
        FieldSpec::ComplexF64 => complex_noise_sqf(args, &ComplexF64Field, &spec, request),
        FieldSpec::ComplexMpfr(bits) => {
            let field = ComplexMpfrField::try_new(bits)?;
            complex_noise_sqf(args, &field, &spec, request)
        }
        other => Err(Error::Internal(format!("{other} is not a complex field"))),
    }
}

fn complex_noise_sqf<K>(
    args: &SqfInput,
    field: &K,
    spec: &FieldSpec,
    request: NoiseRequest,
) -> Result<(String, Value)>
where
    K: LsqField + JsonField,
    K::Real: JsonField,
{
    let (a, source, var) = squarefree_at_noise_complex_of_exact(
        &args.poly,
        args.var.as_deref(),
        field,
        request.theta,
        request.decimal,
        &request.opts,
    )?;
    let body = noise_answer_json(&a, source, &var);
    Ok(noise_output(&a, body, source, &var, &spec.to_string()))
}

/// Parses `--noise`: a non-negative number such as `1e-10` (any exponent), read exactly.
fn parse_noise(text: &str) -> Result<Magnitude> {
    let q = crate::domain::read_rational(text, "--noise")?;
    if q < 0 {
        return Err(Error::invalid(format!(
            "--noise: '{text}' must be a non-negative number (or 'data')"
        )));
    }
    Ok(Magnitude::from_rational(&q))
}

fn noise_output<F>(
    a: &NoiseSqf<F>,
    body: Value,
    source: NoiseSource,
    var: &str,
    field_name: &str,
) -> (String, Value)
where
    F: LsqField + JsonField,
{
    let field = a.working.ring();
    let real = field.real_field();
    let bits = a.precision_bits.unwrap_or(128);
    let s = &a.answer;
    let mut text = format!(
        "multiplicity structure at noise {} ({}; {}), {field_name}\n  structure {:?}: backward error {}, condition {}, attainable digits {:.1}\n",
        a.noise,
        source.describe(),
        a.weights.short_name(),
        s.structure,
        s.backward_error,
        s.condition,
        s.attainable_digits,
    );
    for (z, m) in &s.roots {
        if s.structure.len() > 12 && *m == 1 {
            continue;
        }
        let re = num(&real, &z.re, bits);
        let root = if real.is_zero(&z.im) {
            re
        } else if real.sign(&z.im) < 0 {
            format!("{re} - {}*I", num(&real, &real.neg(&z.im), bits))
        } else {
            format!("{re} + {}*I", num(&real, &z.im, bits))
        };
        text += &format!("    {var} = {root}  (multiplicity {m})\n");
    }
    if !a.also_within_noise.is_empty() {
        let same: Vec<String> = a
            .also_within_noise
            .iter()
            .map(|m| format!("{m:?}"))
            .collect();
        text += &format!(
            "  multiplicities not determined by the data: {} (as many distinct roots) lie within the noise as well\n",
            same.join(", ")
        );
    }
    let others: Vec<String> = a
        .alternatives
        .iter()
        .take(6)
        .map(|o| format!("{:?} at {}", o.structure, o.backward_error))
        .collect();
    if !others.is_empty() {
        text += &format!("  other structures fitted: {}\n", others.join(", "));
    }
    let value = Envelope::for_ring("sqf", field).wrap(body);
    (text.trim_end().to_string(), value)
}

fn exact_sqf(p: &DensePoly<RationalField>, var: &str) -> Result<(String, Value)> {
    let d = exact_squarefree(p)?;
    let value = Envelope::new("sqf", &FieldSpec::Q).wrap(d.to_json(var));
    Ok((d.display(var), value))
}

/// A decimal string of `x` with `digits` significant digits.
fn num<F: RealField>(field: &F, x: &F::Element, bits: u32) -> String {
    match field.to_rational(x) {
        Ok(q) => decimal(&q, bits),
        Err(_) => field.to_string(x),
    }
}

fn decimal(q: &Rational, bits: u32) -> String {
    if *q == 0 {
        return "0".into();
    }
    let digits = ((bits as f64) * std::f64::consts::LOG10_2).ceil() as usize + 1;
    let f = Float::with_val(bits.max(53) + 8, q);
    let s = f.to_string_radix(10, Some(digits.clamp(3, 2000)));
    tidy(&s)
}

/// `1.2340000e-5` → `1.234e-5`.
fn tidy(s: &str) -> String {
    let (mant, exp) = match s.find(['e', 'E']) {
        Some(i) => (&s[..i], Some(&s[i + 1..])),
        None => (s, None),
    };
    let mant = if mant.contains('.') {
        let t = mant.trim_end_matches('0');
        t.strip_suffix('.').map_or(t.to_string(), |x| x.to_string())
    } else {
        mant.to_string()
    };
    match exp {
        Some(e) => {
            let v: i64 = e.trim_start_matches('+').parse().unwrap_or(0);
            if v == 0 { mant } else { format!("{mant}e{v}") }
        }
        None => mant,
    }
}

/// A polynomial with decimal coefficients at `bits` bits.
fn poly_string<F: ConvertExact>(p: &DensePoly<F>, var: &str, bits: u32) -> String {
    let field = p.ring();
    let parts: Vec<(Rational, Rational)> = p
        .coeffs()
        .iter()
        .map(|c| field.to_rational_parts(c).unwrap_or_default())
        .collect();
    let bits = bits.max(53);
    let text = if parts.iter().all(|(_, im)| *im.numer() == 0) {
        let r = MpfrField::new(bits);
        let coeffs = parts.iter().map(|(re, _)| r.from_rational(re)).collect();
        DensePoly::new(r, coeffs).display(var).to_string()
    } else {
        let c = ComplexMpfrField::new(bits);
        let coeffs = parts
            .iter()
            .map(|(re, im)| c.from_rational_parts(re, im).unwrap_or_else(|_| c.zero()))
            .collect();
        DensePoly::new(c, coeffs).display(var).to_string()
    };
    tidy_poly(&text)
}

/// Strips the trailing zeros MPFR printing leaves in a polynomial's coefficients.
fn tidy_poly(s: &str) -> String {
    s.split(' ')
        .map(|tok| {
            let (coef, rest) = match tok.find('*') {
                Some(i) => (&tok[..i], &tok[i..]),
                None => (tok, ""),
            };
            // a complex coefficient prints as "(re + im*I)": its real part keeps the "("
            let (open, coef) = match coef.strip_prefix('(') {
                Some(c) => ("(", c),
                None => ("", coef),
            };
            if coef.chars().next().is_some_and(|c| c.is_ascii_digit()) && coef.contains('.') {
                format!("{open}{}{rest}", tidy(coef))
            } else {
                tok.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

fn ladder_output<F: RealField + JsonField>(
    ladder: &ApproxSqf<F>,
    var: &str,
    field_name: &str,
    bits: u32,
) -> (String, Value) {
    let field = ladder.working.ring();
    let body = ladder_json(ladder, var);
    let structures: Vec<Value> = body["structures"].as_array().cloned().unwrap_or_default();
    let scale = num(field, &ladder.scale, bits);
    let value = Envelope::for_ring("sqf", field).wrap(body);
    let mut text = format!(
        "approximate square-free decompositions of a degree-{} polynomial in {var} ({field_name}), tolerance {}, {} weights{}\n",
        ladder.working.degree().unwrap_or(0),
        ladder.tolerance,
        ladder.weights.short_name(),
        if ladder.scaled {
            format!(
                ", scaled by (4.13) with s = {scale}: factors in the scaled variable X = s*{var}"
            )
        } else {
            String::new()
        }
    );
    let sv = if ladder.scaled { "X" } else { var };
    if ladder.structures.is_empty() {
        text += "  no multiple roots within the tolerance\n";
    }
    for (s, v) in ladder.structures.iter().zip(&structures) {
        let cl: Vec<String> = s
            .multiplicities
            .iter()
            .zip(v["centres_scaled"].as_array().into_iter().flatten())
            .map(|(m, c)| format!("({sv} - ({}))^{m}", c.as_str().unwrap_or("")))
            .collect();
        text += &format!(
            "  {} * ({})\n    tolerance (paper, ||R||inf) {}, backward error {}{}, condition {}\n    refined centres ({var}): {}\n",
            cl.join(" * "),
            poly_string(&s.cofactor_scaled, sv, bits),
            s.tolerance_remainder,
            s.backward_error,
            s.paper_backward_error
                .map(|b| format!(" (from the paper's decomposition {b})"))
                .unwrap_or_default(),
            s.condition,
            v["refined_centres"]
                .as_array()
                .map(|a| a
                    .iter()
                    .map(|c| c.as_str().unwrap_or("").to_string())
                    .collect::<Vec<_>>()
                    .join(", "))
                .unwrap_or_default(),
        );
    }
    (text.trim_end().to_string(), value)
}

/// Runs `gcd`: exact (any number of variables) without `--tol`, approximate with it.
///
/// ```
/// use hensel_lab::cli::{GcdArgs, gcd_command};
/// use clap::Parser;
/// #[derive(clap::Parser)]
/// struct Gcd {
///     #[command(flatten)]
///     args: GcdArgs,
/// }
/// let args = Gcd::parse_from(["gcd", "(x - 1)^2*(x + 3)", "(x - 1)*(x + 5)"]).args;
/// let (text, json) = gcd_command(&args).unwrap();
/// assert_eq!(text, "x - 1");
/// assert_eq!(json["exact"], true);
/// ```
///
/// # Errors
/// Parse errors; [`Error::InvalidInput`] for a bad tolerance, precision or weight name,
/// several variables with `--tol`, or two zero inputs with `--tol`.
pub fn gcd_command(args: &GcdArgs) -> Result<(String, Value)> {
    let Some(tol) = &args.tol else {
        if args.field.given().is_some() || args.weights.is_some() {
            return Err(Error::invalid("--field, --prec and --weights need --tol"));
        }
        return exact_gcd(&parse_exact(&args.a)?, &parse_exact(&args.b)?);
    };
    let tol = parse_tolerance(tol)?;
    let weights = match &args.weights {
        Some(w) => parse_weights(w)?,
        None => Weights::Normwise,
    };
    let opts = ApproxGcdOptions::new(1e-10)
        .with_tolerance(tol)
        .with_weights(weights);
    let field = args.field.field_or(FieldSpec::Q);
    match field {
        FieldSpec::ComplexF64 => complex_gcd(args, &ComplexF64Field, 53, &opts),
        FieldSpec::ComplexMpfr(bits) => {
            complex_gcd(args, &ComplexMpfrField::try_new(bits)?, bits, &opts)
        }
        _ => {
            let a = parse_exact(&args.a)?;
            let b = parse_exact(&args.b)?;
            crate::with_real_field!(field, f => {
                let (r, var) = approx_gcd_of_exact(&a, &b, args.var.as_deref(), &f, &opts)?;
                Ok(gcd_output(&r, &var, f.precision_bits().unwrap_or(128), weights))
            }, other => Err(Error::invalid(format!(
                "gcd --tol runs over {APPROX_GCD_FIELDS}, not --field {other}"
            ))))
        }
    }
}

/// `gcd --tol` over a complex field: the inputs are read with `I` as the imaginary unit.
fn complex_gcd<K: LsqField + JsonField>(
    args: &GcdArgs,
    field: &K,
    bits: u32,
    opts: &ApproxGcdOptions,
) -> Result<(String, Value)> {
    let parse_options = ParseOptions {
        imaginary_unit: Some("I".to_string()),
        ..Default::default()
    };
    let a = parse_with(&args.a, field, &parse_options)?;
    let b = parse_with(&args.b, field, &parse_options)?;
    let (r, var) = approx_gcd_in_field(&a, &b, args.var.as_deref(), opts)?;
    Ok(gcd_output(&r, &var, bits, opts.weights))
}

fn exact_gcd(
    a: &MultiPoly<RationalField>,
    b: &MultiPoly<RationalField>,
) -> Result<(String, Value)> {
    let result = gcd_exact(a, b)?;
    let text = result.gcd.to_string();
    let value = Envelope::new("gcd", &FieldSpec::Q).wrap(result.to_json());
    Ok((text, value))
}

fn gcd_output<F: LsqField + JsonField>(
    r: &ApproxGcd<F>,
    var: &str,
    bits: u32,
    weights: Weights,
) -> (String, Value) {
    let gcd = poly_string(&r.gcd, var, bits);
    let value = Envelope::for_ring("gcd", r.gcd.ring()).wrap(approx_gcd_json(r, var, weights));
    let text = format!(
        "{gcd}\n  degree {}, backward error {} (A: {}, B: {}), condition {}, tolerance {} ({})",
        r.degree,
        r.backward_error,
        r.backward_errors.0,
        r.backward_errors.1,
        r.condition,
        r.tolerance,
        weights.name()
    );
    (text, value)
}
