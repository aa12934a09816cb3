//! `hensel-lab roots`: certified roots of a univariate polynomial.

use super::{FieldArgs, OutputArgs, PolySourceArgs};
use crate::algorithms::roots::{
    RootKind, RootOptions, RootSet, roots_exact_complex_with, roots_f64,
};
use crate::domain::{F64Field, FieldSpec, RationalField};
use crate::encode::json::Envelope;
use crate::error::{Error, Result};
use crate::poly::{DensePoly, MultiPoly, parse_exact};
use rug::Rational;
use serde_json::{Value, json};

/// The command-line arguments of `roots` (the polynomial is univariate; `I` is the imaginary
/// unit). Fields: `--field f64` (the same as `--f64`) or `--field mpfr:BITS` (the same as
/// `--prec BITS`, a fixed working precision); by default the precision is increased until
/// `--digits` (default 30) are certified.
#[derive(clap::Args, Clone, Debug)]
pub struct RootsArgs {
    /// The polynomial: EXPR or `--file F`.
    #[command(flatten)]
    pub source: PolySourceArgs,
    /// The variable (needed when the input has several names).
    #[arg(long)]
    pub var: Option<String>,
    /// Correct significant digits wanted for every root (default 30); the precision is
    /// increased until they are certified.
    #[arg(long, conflicts_with_all = ["prec", "field"])]
    pub digits: Option<u32>,
    /// `--field` (f64 or mpfr:BITS) / `--prec` (a fixed working precision, no increase).
    #[command(flatten)]
    pub field: FieldArgs,
    /// Round the coefficients to f64 and solve in double precision (discs still certified);
    /// the same as --field f64.
    #[arg(long, conflicts_with_all = ["digits", "prec", "field"])]
    pub f64: bool,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Splits an exact polynomial in `var` and `I` into real and imaginary dense parts.
fn gaussian_parts(
    p: &MultiPoly<RationalField>,
    var: Option<&str>,
) -> Result<(DensePoly<RationalField>, DensePoly<RationalField>, String)> {
    let i_idx = p.vars().index_of("I");
    let v = p.univariate_variable(var, &["I"])?;
    let xi = p.vars().index_of(&v);
    let deg = xi.and_then(|i| p.degree_in(i)).unwrap_or(0) as usize;
    let mut re = vec![Rational::new(); deg + 1];
    let mut im = vec![Rational::new(); deg + 1];
    for (e, c) in p.terms() {
        let k = xi.map_or(0, |i| e[i] as usize);
        let ipow = i_idx.map_or(0, |i| e[i]);
        let signed = if ipow % 4 >= 2 {
            Rational::from(-c)
        } else {
            c.clone()
        };
        if ipow.is_multiple_of(2) {
            re[k] += signed;
        } else {
            im[k] += signed;
        }
    }
    Ok((
        DensePoly::new(RationalField, re),
        DensePoly::new(RationalField, im),
        v,
    ))
}

/// Runs `roots`; JSON `{"precision_bits", "roots": [{"re", "im", "radius", "multiplicity",
/// "kind", "is_real", "certified_digits", "certified"}], ...}`.
///
/// Every disc is printed by [`RootSet::printed`]: `re`, `im` and `radius` are decimal strings
/// whose exact values form a disc that contains the roots it claims (the radius is widened
/// by the decimal rounding of the centre and rounded up); `certified_digits` is the floor
/// of the digits that printed disc certifies, or `"exact"`. The roots are in the canonical
/// order of [`crate::algorithms::roots::sort_canonical`].
///
/// # Errors
/// Parse errors, several variables without `--var`, the zero polynomial.
pub fn roots_command(args: &RootsArgs) -> Result<(String, Value)> {
    let (f64_mode, prec) = match args.field.given() {
        None => (args.f64, None),
        Some(FieldSpec::F64) => (true, None),
        Some(FieldSpec::Mpfr(bits)) => (false, Some(bits)),
        Some(other) => {
            return Err(Error::invalid(format!(
                "roots runs over f64 or mpfr:BITS (complex roots included), not --field {other}"
            )));
        }
    };
    let p = parse_exact(&args.source.read()?)?;
    let (re, im, var) = gaussian_parts(&p, args.var.as_deref())?;
    if re.is_zero() && im.is_zero() {
        return Err(Error::invalid(
            "the zero polynomial has every number as a root",
        ));
    }
    let degree = re.degree().max(im.degree()).unwrap_or(0) as u64;
    crate::limits::check_univariate_work("certified roots", degree, 2, 100)?;
    let (set, mode): (RootSet, String) = if f64_mode {
        if !im.is_zero() {
            return Err(Error::invalid("--f64 takes real coefficients"));
        }
        let rounded = re.change_field(&F64Field)?;
        if rounded.degree() != re.degree() {
            // a leading coefficient below the f64 range would silently lower the degree
            return Err(Error::invalid(format!(
                "the leading coefficient (about {}) of this degree-{} polynomial underflows to 0 in f64; use --prec BITS or the exact default",
                crate::domain::Magnitude::from_rational(&re.leading()),
                re.degree().unwrap_or(0)
            )));
        }
        (
            roots_f64(&rounded)?,
            "f64 coefficients (rounded), double-precision Aberth, discs certified".into(),
        )
    } else {
        let opts = match (args.digits, prec) {
            (_, Some(bits)) => {
                let d = ((bits as f64) * std::f64::consts::LOG10_2 - 3.0).max(1.0) as u32;
                RootOptions::new(args.digits.unwrap_or(d)).precision(bits, bits)
            }
            (Some(d), None) => RootOptions::new(d),
            (None, None) => RootOptions::new(30),
        };
        (
            roots_exact_complex_with(&re, &im, &opts)?,
            "exact input; precision increased until the digits are certified".into(),
        )
    };
    let printed = set.printed()?;
    let roots: Vec<Value> = printed
        .iter()
        .map(|r| {
            json!({
                "re": r.disc.re,
                "im": r.disc.im,
                "radius": r.disc.radius,
                "multiplicity": r.multiplicity,
                "kind": match r.kind { RootKind::Isolated => "isolated", RootKind::Cluster => "cluster" },
                "is_real": r.is_real,
                "certified_digits": r.digits().to_string(),
                "certified": r.certified,
            })
        })
        .collect();
    let field = if f64_mode {
        FieldSpec::F64
    } else {
        FieldSpec::Mpfr(set.precision_bits)
    };
    let value = Envelope::new("roots", &field).wrap(json!({
        "var": var,
        "degree": set.count(),
        "target_digits": set.target_digits,
        "all_certified": printed.iter().all(|r| r.certified),
        "method": mode,
        "roots": roots,
    }));
    let mut text = format!(
        "{} roots of degree-{} polynomial in {var} ({} bits):\n",
        set.roots.len(),
        set.count(),
        set.precision_bits
    );
    for r in &roots {
        let im = r["im"].as_str().unwrap_or("0");
        let z = if r["is_real"] == true {
            r["re"].as_str().unwrap_or("").to_string()
        } else if let Some(neg) = im.strip_prefix('-') {
            format!("{} - {neg}*I", r["re"].as_str().unwrap_or(""))
        } else {
            format!("{} + {im}*I", r["re"].as_str().unwrap_or(""))
        };
        text += &format!(
            "  {z}  (radius {}, multiplicity {}{}, digits {})\n",
            r["radius"].as_str().unwrap_or(""),
            r["multiplicity"],
            if r["kind"] == "cluster" {
                ", cluster"
            } else {
                ""
            },
            r["certified_digits"].as_str().unwrap_or("")
        );
    }
    Ok((text.trim_end().to_string(), value))
}
