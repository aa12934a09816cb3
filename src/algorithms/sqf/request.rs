//! Square-free decompositions as a user states the request: an exact polynomial (other
//! variables already given values), its variable, and — for the approximate ladder — the
//! field to compute in. The command line's `sqf` and the Python module's `sqf` both go
//! through [`squarefree_input`], [`exact_squarefree`] and [`approx_squarefree_of_exact`].

use super::{
    ApproxSqf, NoiseOptions, NoiseSqf, SqfOptions, approx_squarefree, squarefree_at_noise,
    squarefree_at_noise_complex,
};
use crate::algorithms::gcd::squarefree_q;
use crate::algorithms::linalg::LsqField;
use crate::domain::{
    ConvertExact, FieldSpec, Magnitude, MpfrField, NumericRing, RationalField, RealField,
};
use crate::encode::json;
use crate::error::{Error, Result};
use crate::poly::{DensePoly, MultiPoly, reduce_imaginary_unit};
use rug::Rational;
use serde_json::{Value, json};

/// The fields the approximate ladder runs over, for error messages.
pub const APPROX_SQF_FIELDS: &str = "q, f64, mpfr:BITS, ball:BITS or ball-f64";

/// What the exact decomposition computes, in words.
pub const EXACT_SQF_METHOD: &str =
    "Yun's algorithm over Z with heuristic or modular GCDs and their cofactors";

/// The exact square-free decomposition `p = leading · ∏ f_i^i`.
#[derive(Clone, Debug)]
pub struct ExactSquarefree {
    /// The leading coefficient of `p`.
    pub leading: Rational,
    /// The factors `f_i` (monic, square-free, pairwise coprime, non-constant) with their
    /// multiplicities `i`, ascending; empty for a constant.
    pub factors: Vec<(DensePoly<RationalField>, usize)>,
}

impl ExactSquarefree {
    /// The degree of the polynomial decomposed, `Σ i·deg f_i`.
    pub fn degree(&self) -> usize {
        self.factors
            .iter()
            .map(|(f, m)| m * f.degree().unwrap_or(0))
            .sum()
    }

    /// The decomposition as a product in the variable `var`, e.g. `3 * (x + 2) * (x - 1)^3`
    /// (the leading coefficient first unless it is 1).
    pub fn display(&self, var: &str) -> String {
        let mut parts = Vec::new();
        if self.leading != 1 || self.factors.is_empty() {
            parts.push(self.leading.to_string());
        }
        for (f, m) in &self.factors {
            let s = f.display(var).to_string();
            let base = if f.coeffs().len() > 2 || f.coeff(0) != 0 {
                format!("({s})")
            } else {
                s
            };
            parts.push(if *m == 1 { base } else { format!("{base}^{m}") });
        }
        parts.join(" * ")
    }

    /// The decomposition as JSON in the variable `var` (the fields of `hensel-lab sqf
    /// --json` inside its envelope; the Python module's `to_dict(strings=True)`): `var`,
    /// `degree`, `leading`, `exact`, `method`, `factors` (`{multiplicity, poly}`).
    pub fn to_json(&self, var: &str) -> Value {
        let list: Vec<Value> = self
            .factors
            .iter()
            .map(|(f, m)| json!({"multiplicity": m, "poly": json::dense_poly(f, var)}))
            .collect();
        json!({
            "var": var,
            "degree": self.degree(),
            "leading": json::rational(&self.leading),
            "exact": true,
            "method": EXACT_SQF_METHOD,
            "factors": list,
        })
    }
}

/// The univariate polynomial a decomposition is asked of: `p` in `var` (the only variable
/// when `var` is `None`), with the variable's name.
///
/// ```
/// use hensel_lab::algorithms::sqf::squarefree_input;
/// use hensel_lab::poly::parse_exact;
/// let (p, v) = squarefree_input(&parse_exact("(t - 1)^2").unwrap(), None).unwrap();
/// assert_eq!((p.degree(), v.as_str()), (Some(2), "t"));
/// assert!(squarefree_input(&parse_exact("0").unwrap(), None).is_err());
/// ```
///
/// # Errors
/// [`Error::InvalidInput`] for several variables without `var`, and for the zero polynomial.
pub fn squarefree_input(
    p: &MultiPoly<RationalField>,
    var: Option<&str>,
) -> Result<(DensePoly<RationalField>, String)> {
    let (dense, var) = p.to_dense(var)?;
    if dense.is_zero() {
        return Err(Error::invalid(
            "the zero polynomial has no square-free decomposition",
        ));
    }
    Ok((dense, var))
}

/// The exact square-free decomposition over Q ([`squarefree_q`]).
///
/// ```
/// use hensel_lab::algorithms::sqf::exact_squarefree;
/// use hensel_lab::poly::{DensePoly, parse_exact};
/// let p = parse_exact("3*(x - 1)^3*(x + 2)").unwrap().univariate_at_zero(0);
/// let d = exact_squarefree(&p).unwrap();
/// assert_eq!(d.leading, 3);
/// assert_eq!(d.factors[1].1, 3);
/// assert_eq!(d.factors[1].0.to_string(), "x - 1");
/// ```
///
/// # Errors
/// [`Error::InvalidInput`] for the zero polynomial.
pub fn exact_squarefree(p: &DensePoly<RationalField>) -> Result<ExactSquarefree> {
    Ok(ExactSquarefree {
        leading: p.leading(),
        factors: squarefree_q(p)?,
    })
}

/// The approximate square-free ladder ([`approx_squarefree`]) of the exact polynomial `p`
/// rounded once into `field` (kept exact for Q), after the cost check
/// ([`crate::limits::check_univariate_work`], n⁴).
///
/// ```
/// use hensel_lab::algorithms::sqf::{SqfOptions, approx_squarefree_of_exact};
/// use hensel_lab::domain::F64Field;
/// use hensel_lab::poly::parse_exact;
/// let p = parse_exact("(x - 1)^3*(x - 2)^2").unwrap().univariate_at_zero(0);
/// let ladder = approx_squarefree_of_exact(&p, &F64Field, &SqfOptions::new(1e-3)).unwrap();
/// assert_eq!(ladder.structures[0].multiplicities, vec![3, 2]);
/// ```
///
/// # Errors
/// [`Error::LimitExceeded`] for a degree whose cost exceeds the limit; a coefficient with no
/// image in `field`; the errors of [`approx_squarefree`] (degree below 2).
pub fn approx_squarefree_of_exact<F: RealField + ConvertExact>(
    p: &DensePoly<RationalField>,
    field: &F,
    opts: &SqfOptions,
) -> Result<ApproxSqf<F>> {
    crate::limits::check_univariate_work(
        "the approximate square-free ladder",
        p.degree().unwrap_or(0) as u64,
        4,
        1,
    )?;
    approx_squarefree(&p.change_field(field)?, opts)
}

/// Where the noise level of [`squarefree_at_noise_of_exact`] came from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NoiseSource {
    /// Given by the user (`--noise θ`, `noise=θ`).
    Given,
    /// The decimal literals of the input: half a unit of the last digit of the shortest one,
    /// relative ([`decimal_noise`]), with that literal's number of significant digits.
    DecimalDigits(u32),
    /// The unit roundoff of the working field (exact data, or data without decimals).
    Roundoff,
}

impl NoiseSource {
    /// A short name for reports: `given`, `decimal-digits`, `roundoff`.
    pub fn name(&self) -> &'static str {
        match self {
            NoiseSource::Given => "given",
            NoiseSource::DecimalDigits(_) => "decimal-digits",
            NoiseSource::Roundoff => "roundoff",
        }
    }

    /// In words, e.g. `the decimal length of the coefficients as given (17 digits)`.
    pub fn describe(&self) -> String {
        match self {
            NoiseSource::Given => "given".into(),
            NoiseSource::DecimalDigits(d) => {
                format!("the decimal length of the coefficients as given ({d} digits)")
            }
            NoiseSource::Roundoff => "the unit roundoff of the working field".into(),
        }
    }
}

/// The relative noise that decimal literals in `text` carry: the largest `0.5/|M|` over the
/// literals with a decimal point or an exponent (`M` the integer of their significant digits:
/// half a unit of the last digit, relative to the value), with the number of significant
/// digits of that literal; `None` when there is no such literal (integers and fractions are
/// exact). A literal directly after a letter, digit or `_` is part of a name and skipped.
///
/// ```
/// use hensel_lab::algorithms::sqf::decimal_noise;
/// let (noise, digits) = decimal_noise("x^2 - 3.000000*x + 2.25").unwrap();
/// assert_eq!(digits, 3);
/// assert!((noise.to_f64() - 0.5 / 225.0).abs() < 1e-15);
/// assert!(decimal_noise("x^2 - 3*x + 1/3").is_none());
/// ```
pub fn decimal_noise(text: &str) -> Option<(Magnitude, u32)> {
    let b = text.as_bytes();
    let mut i = 0;
    let mut best: Option<(Magnitude, u32)> = None;
    while i < b.len() {
        let starts = b[i].is_ascii_digit()
            || (b[i] == b'.' && b.get(i + 1).is_some_and(|c| c.is_ascii_digit()));
        let in_name = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        if !starts || in_name {
            i += 1;
            continue;
        }
        let mut digits = String::new();
        let mut decimal = false;
        while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
            if b[i] == b'.' {
                decimal = true;
            } else {
                digits.push(b[i] as char);
            }
            i += 1;
        }
        if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
            let mut j = i + 1;
            if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
                j += 1;
            }
            if j < b.len() && b[j].is_ascii_digit() {
                decimal = true;
                while j < b.len() && b[j].is_ascii_digit() {
                    j += 1;
                }
                i = j;
            }
        }
        let significant = digits.trim_start_matches('0');
        if !decimal || significant.is_empty() {
            continue;
        }
        let m = rug::Integer::from_str_radix(significant, 10).unwrap_or_default();
        let rel = Magnitude::from_rational(&Rational::from((1, m * 2u32)));
        if best.as_ref().is_none_or(|(r, _)| rel > *r) {
            best = Some((rel, significant.len() as u32));
        }
    }
    best
}

/// The MPFR precision of the numerical phases for exact data at the noise level `noise`
/// (zero for exact data) and degree `n`: `⌈log2((n + 1)/θ)⌉ + 24` bits, at least 64 (128 for
/// exact data), so that rounding adds at most about 2⁻²⁴θ to the data's own uncertainty.
///
/// ```
/// use hensel_lab::algorithms::sqf::noise_precision;
/// use hensel_lab::domain::Magnitude;
/// // log2(51) - log2(1e-20) = 72.1: 73 + 24 bits
/// assert_eq!(noise_precision(Magnitude::from_f64(1e-20), 50), 73 + 24);
/// // log2(51) - log2(1e-8) = 32.2: 33 + 24 = 57 bits, raised to the floor of 64
/// assert_eq!(noise_precision(Magnitude::from_f64(1e-8), 50), 64);
/// assert_eq!(noise_precision(Magnitude::ZERO, 50), 128);
/// ```
pub fn noise_precision(noise: Magnitude, n: usize) -> u32 {
    if noise.is_zero() {
        return 128;
    }
    let bits = ((n + 1) as f64).log2() - noise.log2();
    (bits.ceil() as i64 + 24).clamp(64, crate::domain::MPFR_MAX_PREC as i64) as u32
}

/// The field the structure at a noise level is computed in: the one given, or for exact
/// rationals (`q`, the default) MPFR at [`noise_precision`]. Over Q the numerical phases
/// would run in exact arithmetic with rounded iterates (40–60 s on degree 50); the data are
/// only known to θ, so a precision chosen from θ loses nothing.
pub fn noise_field(spec: FieldSpec, noise: Magnitude, degree: usize) -> FieldSpec {
    match spec {
        FieldSpec::Q | FieldSpec::QNum => FieldSpec::Mpfr(noise_precision(noise, degree)),
        other => other,
    }
}

/// The structure of the exact polynomial `p` at a noise level ([`squarefree_at_noise`]),
/// rounded once into `field`, after the cost check ([`crate::limits::check_univariate_work`],
/// n⁴). `noise = None` takes it from the data: `decimal` (from [`decimal_noise`] of the
/// input text) if given, else the unit roundoff of `field`.
///
/// Over MPFR the precision is then checked against the condition: when rounding at the
/// working precision could cost more than 3 of the attainable digits
/// (`κ·(n + 1)·u > 10⁻³·κ·max(θ, u)` fails to hold, i.e. `u` is not well below θ) — or
/// for exact data, when the roots would keep fewer than 20 digits — the run is repeated
/// at twice the bits (up to 4 times); also once when no multiple root was found while
/// `κ·u > 10⁻³·θ` for the simple roots (the rank decisions of the GCDs may have suffered).
///
/// ```
/// use hensel_lab::algorithms::sqf::{NoiseOptions, NoiseSource, squarefree_at_noise_of_exact};
/// use hensel_lab::domain::{Magnitude, MpfrField};
/// use hensel_lab::poly::parse_exact;
/// let p = parse_exact("(x - 1)^3*(x - 2)^2").unwrap().univariate_at_zero(0);
/// let opts = NoiseOptions::new(Magnitude::ZERO);
/// let (a, src) = squarefree_at_noise_of_exact(&p, &MpfrField::new(128), None, None, &opts).unwrap();
/// assert_eq!(a.answer.structure, vec![3, 2]);
/// assert_eq!(src, NoiseSource::Roundoff);
/// ```
///
/// # Errors
/// [`Error::LimitExceeded`] for a degree whose cost exceeds the limit; [`Error::InvalidInput`]
/// for a negative noise; a coefficient with no image in `field`; the errors of
/// [`squarefree_at_noise`] (degree below 2).
pub fn squarefree_at_noise_of_exact<F: RealField + ConvertExact>(
    p: &DensePoly<RationalField>,
    field: &F,
    noise: Option<Magnitude>,
    decimal: Option<(Magnitude, u32)>,
    opts: &NoiseOptions,
) -> Result<(NoiseSqf<F>, NoiseSource)> {
    crate::limits::check_univariate_work(
        "the multiplicity structure at a noise level",
        p.degree().unwrap_or(0) as u64,
        4,
        1,
    )?;
    let (theta, source) = resolve_noise(noise, decimal, field.unit_roundoff());
    let mut o = *opts;
    o.noise = theta;
    Ok((squarefree_at_noise(&p.change_field(field)?, &o)?, source))
}

/// The noise level and where it came from: given, else from the input's decimals, else the
/// working field's unit roundoff `roundoff`.
fn resolve_noise(
    noise: Option<Magnitude>,
    decimal: Option<(Magnitude, u32)>,
    roundoff: Magnitude,
) -> (Magnitude, NoiseSource) {
    match (noise, decimal) {
        (Some(t), _) => (t, NoiseSource::Given),
        (None, Some((t, d))) => (t, NoiseSource::DecimalDigits(d)),
        (None, None) => (roundoff, NoiseSource::Roundoff),
    }
}

/// The structure at a noise level ([`squarefree_at_noise_complex`]) of the exact `p` in a
/// complex field: the variable `I` of `p`, if it occurs, is the imaginary unit; `p` is then
/// univariate in `var` (else its only other variable), rounded once into `field`, after the
/// cost check (n⁴). `noise = None` takes it from the data as
/// [`squarefree_at_noise_of_exact`] does. Returns the variable's name as well: the
/// `--field complex-…` path of `sqf --approx --noise` and of the Python module.
///
/// ```
/// use hensel_lab::algorithms::sqf::{NoiseOptions, squarefree_at_noise_complex_of_exact};
/// use hensel_lab::domain::{ComplexMpfrField, Magnitude};
/// use hensel_lab::poly::parse_exact;
/// let p = parse_exact("(x - I)^3*(x + 2*I)^2 + 1/10^12*x").unwrap();
/// let opts = NoiseOptions::new(Magnitude::ZERO);
/// let noise = Some(Magnitude::from_f64(1e-10));
/// let (a, _, var) = squarefree_at_noise_complex_of_exact(&p, None, &ComplexMpfrField::new(128), noise, None, &opts).unwrap();
/// assert_eq!((a.answer.structure.clone(), var.as_str()), (vec![3, 2], "x"));
/// ```
///
/// # Errors
/// As [`squarefree_at_noise_of_exact`]; [`Error::InvalidInput`] when `p` is not univariate
/// besides `I`.
pub fn squarefree_at_noise_complex_of_exact<K: LsqField>(
    p: &MultiPoly<RationalField>,
    var: Option<&str>,
    field: &K,
    noise: Option<Magnitude>,
    decimal: Option<(Magnitude, u32)>,
    opts: &NoiseOptions,
) -> Result<(NoiseSqf<K>, NoiseSource, String)> {
    let poly = reduce_imaginary_unit(p, "I", field)?;
    let (d, var) = poly.to_dense(var)?;
    crate::limits::check_univariate_work(
        "the multiplicity structure at a noise level",
        d.degree().unwrap_or(0) as u64,
        4,
        1,
    )?;
    let (theta, source) = resolve_noise(noise, decimal, field.unit_roundoff());
    let mut o = *opts;
    o.noise = theta;
    Ok((squarefree_at_noise_complex(&d, &o)?, source, var))
}

/// The cancellation in forming the nearest polynomial of `a`'s answer: the largest ratio
/// over the coefficients of `∏(x + |z_i|)^{m_i}` (the product with every term of the same
/// sign, which bounds the terms summed into each coefficient) to the working polynomial's
/// `|p_j|` (at least 1; a zero coefficient compares with `‖p‖∞`). The rounding error of each
/// coefficient of the product, relative to the coefficient, is about `(n + 1)·u` times this.
fn product_growth<F: RealField>(a: &NoiseSqf<F>) -> Magnitude {
    let field = a.working.ring();
    let mut abs = vec![Magnitude::ONE];
    for (z, m) in &a.answer.roots {
        let (x, y) = (field.magnitude(&z.re), field.magnitude(&z.im));
        let r = (x * x + y * y).sqrt();
        for _ in 0..*m {
            let mut next = vec![Magnitude::ZERO; abs.len() + 1];
            for (i, c) in abs.iter().enumerate() {
                next[i + 1] = next[i + 1] + *c;
                next[i] = next[i] + *c * r;
            }
            abs = next;
        }
    }
    let pc = a.working.coeffs();
    let norm = pc
        .iter()
        .map(|c| field.magnitude(c))
        .fold(Magnitude::ZERO, Magnitude::max);
    abs.iter()
        .zip(pc)
        .map(|(g, c)| {
            let d = field.magnitude(c);
            g.div(if d.is_zero() { norm } else { d })
        })
        .fold(Magnitude::ONE, Magnitude::max)
}

/// [`squarefree_at_noise_of_exact`] in MPFR, starting at `bits` and doubling the precision
/// while rounding could cost attainable digits (see there; the rounding counted with the
/// cancellation in forming the nearest polynomial, `product_growth`): the exact-input path of
/// `sqf --approx --noise` and of the Python module's `sqf(noise=...)`.
///
/// # Errors
/// As [`squarefree_at_noise_of_exact`]; [`Error::LimitExceeded`] when the precision needed
/// exceeds the precision limit.
pub fn squarefree_at_noise_mpfr(
    p: &DensePoly<RationalField>,
    bits: u32,
    noise: Option<Magnitude>,
    decimal: Option<(Magnitude, u32)>,
    opts: &NoiseOptions,
) -> Result<(NoiseSqf<MpfrField>, NoiseSource)> {
    let n = p.degree().unwrap_or(0);
    let mut bits = bits;
    let mut tries = 0;
    loop {
        crate::limits::check(
            crate::limits::Limit::PrecBits,
            "the working precision of the structure at a noise level",
            bits as u64,
        )?;
        let field = MpfrField::try_new(bits)?;
        let (a, source) = squarefree_at_noise_of_exact(p, &field, noise, decimal, opts)?;
        // rounding in forming lc·∏F_j^j: relative (n + 1)·u times the cancellation growth
        let u = field.unit_roundoff() * product_growth(&a);
        let kappa = a.answer.condition;
        let rounding = kappa * u * Magnitude::from_f64((n + 1) as f64);
        let enough = if a.noise.is_zero() {
            rounding.is_infinite() || rounding <= Magnitude::from_f64(1e-20)
        } else {
            u * Magnitude::from_f64((n + 1) as f64) <= a.noise * Magnitude::from_f64(1e-3)
        };
        // no multiple root found while rounding is not negligible against the noise for
        // these roots: the GCD rank decisions may have suffered; one retry at twice the bits
        let unresolved = a.answer.excess() == 0
            && !a.noise.is_zero()
            && kappa * u > a.noise * Magnitude::from_f64(1e-3);
        if (enough && !(unresolved && tries == 0)) || tries >= 4 {
            return Ok((a, source));
        }
        // at least twice the bits; with noise, straight to the bits at which the rounding
        // (growth included) is 10⁻³ of it
        let needed = if a.noise.is_zero() {
            0
        } else {
            // how far the rounding is above 10⁻³·θ now
            let ratio =
                (u * Magnitude::from_f64((n + 1) as f64)).div(a.noise * Magnitude::from_f64(1e-3));
            (ratio.log2().ceil().max(0.0) as u32).saturating_add(1)
        };
        bits = (bits * 2).max(bits.saturating_add(needed));
        tries += 1;
    }
}
