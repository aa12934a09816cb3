//! `hensel-lab series`: the Taylor series root of `F(X, u)` at a simple root, with its
//! convergence diagnostics.

use super::{AircraftArgs, FieldArgs, FieldSpec, OutputArgs, PolySourceArgs, poly_or_aircraft};
use crate::algorithms::collisions::{CollisionKind, axis_directions, collisions};
use crate::algorithms::roots::{RootOptions, roots_exact_complex_with};
use crate::algorithms::series_roots::{
    degree_norms, radius_along, radius_estimate, shifted_univariate, taylor_root_lifting,
    taylor_root_newton,
};
use crate::domain::{
    BallF64Field, BallMpfrField, ComplexF64Field, ComplexMpfrField, ConvertExact, F64Field,
    Magnitude, MpfrField, NumericRing, RationalField, read_gaussian, read_rational,
};
use crate::encode::json::{self, Envelope, JsonField};
use crate::encode::number::float_full;
use crate::error::{Error, Result};
use crate::poly::{DensePoly, MultiPoly};
use crate::poly::{parse_assignments, substitute_values};
use rug::{Float, Rational};
use serde_json::{Value, json};

/// The command-line arguments of `series`. Fields: q (a rational root), f64, mpfr:BITS,
/// ball:BITS or ball-f64 (real roots); default mpfr:256 (`--prec BITS`: mpfr:BITS).
#[derive(clap::Args, Clone, Debug)]
pub struct SeriesArgs {
    /// F(X, u): EXPR or `--file F`.
    #[command(flatten)]
    pub source: PolySourceArgs,
    /// Or the aircraft's C = det(X*I - A)/X: `--aircraft [FILE]`, `--constants`.
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    /// The main variable.
    #[arg(long, default_value = "X")]
    pub var: String,
    /// The expansion parameters, comma-separated (e.g. f_plus,e_plus).
    #[arg(long, value_delimiter = ',', required = true)]
    pub params: Vec<String>,
    /// Values of the other variables, e.g. alpha_m0=1/1000.
    #[arg(long, value_name = "NAME=VALUE,...")]
    pub at: Option<String>,
    /// The expansion point u0 (default: all parameters 0).
    #[arg(long, value_name = "NAME=VALUE,...")]
    pub point: Option<String>,
    /// The root of F(X, u0) nearest this value is expanded (e.g. -0.003371, 2/3 or
    /// "-0.16 + 3.5*I"; read exactly, so over q it must be the exact root).
    #[arg(long, allow_hyphen_values = true)]
    pub root: String,
    /// The total degree k of the expansion.
    #[arg(long, default_value_t = 3)]
    pub order: u32,
    /// `--field` / `--prec`.
    #[command(flatten)]
    pub field: FieldArgs,
    /// Directions for radius estimates and the collision search, e.g. "1,0;0,1"
    /// (default: the parameter axes).
    #[arg(long)]
    pub directions: Option<String>,
    /// Collisions reported per direction (0 skips the discriminant search).
    #[arg(long, default_value_t = 3)]
    pub collisions: usize,
    /// Judge convergence at this parameter point, e.g. f_plus=0.01,e_plus=0.
    #[arg(long, value_name = "NAME=VALUE,...")]
    pub verdict_at: Option<String>,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Runs `series` from its command-line arguments: builds the exact polynomial (EXPR, file or
/// aircraft; `--at` substituted), reads the point, directions and verdict point, then
/// [`series_report`].
///
/// # Errors
/// Bad input of any argument (naming the flag), and as [`series_report`].
pub fn series_command(args: &SeriesArgs) -> Result<(String, Value)> {
    let poly = poly_or_aircraft(&args.source, &args.aircraft)?;
    let at = fixed_values(args.at.as_deref(), &args.var, &args.params)?;
    let poly = substitute_values(&poly, &at)?;
    let point = values_in_order(
        &args.params,
        &assignments(args.point.as_deref(), "--point")?,
        "--point",
    )?;
    let verdict_at = args
        .verdict_at
        .as_deref()
        .map(|t| {
            assignments(Some(t), "--verdict-at")
                .and_then(|v| values_in_order(&args.params, &v, "--verdict-at"))
        })
        .transpose()?;
    let directions = args
        .directions
        .as_deref()
        .map(|d| parse_directions(d, args.params.len()))
        .transpose()?
        .unwrap_or_default();
    series_report(&SeriesInput {
        poly,
        var: args.var.clone(),
        params: args.params.clone(),
        point,
        root: parse_root_value(&args.root)?,
        order: args.order,
        field: args.field.field_or(FieldSpec::Mpfr(256)),
        directions,
        collisions: args.collisions,
        verdict_at,
    })
}

/// `name=value,...` given to the option `flag` (or nothing: no values); an error names the
/// option.
pub(super) fn assignments(text: Option<&str>, flag: &str) -> Result<Vec<(String, Rational)>> {
    let Some(text) = text else {
        return Ok(Vec::new());
    };
    parse_assignments(text).map_err(|e| match e {
        Error::InvalidInput(m) => Error::invalid(format!("{flag}: {m}")),
        other => other,
    })
}

/// The `--at` values: as [`assignments`], refusing a name that is also the main variable or
/// one of the expansion parameters (the two options would contradict each other).
///
/// # Errors
/// A malformed list, or a name that `--var` or `--params` already uses.
pub(super) fn fixed_values(
    text: Option<&str>,
    var: &str,
    params: &[String],
) -> Result<Vec<(String, Rational)>> {
    let at = assignments(text, "--at")?;
    if let Some((n, _)) = at.iter().find(|(n, _)| n == var || params.contains(n)) {
        let role = if n == var {
            "the main variable (--var)"
        } else {
            "an expansion parameter (--params)"
        };
        return Err(Error::invalid(format!(
            "--at {n}=...: '{n}' is {role}; a variable is either fixed or expanded in, not both"
        )));
    }
    Ok(at)
}

/// The values of `names` from assignments (missing names are 0).
///
/// # Errors
/// [`Error::InvalidInput`] naming `flag` for a name that is not one of `names`.
pub fn values_in_order(
    names: &[String],
    values: &[(String, Rational)],
    flag: &str,
) -> Result<Vec<Rational>> {
    if let Some((n, _)) = values.iter().find(|(n, _)| !names.contains(n)) {
        return Err(Error::invalid(format!(
            "{flag}: '{n}' is not one of the parameters ({})",
            names.join(", ")
        )));
    }
    Ok(names
        .iter()
        .map(|n| {
            values
                .iter()
                .find(|(m, _)| m == n)
                .map(|(_, v)| v.clone())
                .unwrap_or_default()
        })
        .collect())
}

/// Parses `--directions`: `"1,0;0,1"` → two directions of `n` exact coordinates each.
///
/// # Errors
/// [`Error::InvalidInput`] for a coordinate that is not a number or a direction with other
/// than `n` coordinates.
pub fn parse_directions(text: &str, n: usize) -> Result<Vec<Vec<Rational>>> {
    text.split(';')
        .map(|d| {
            let v = d
                .split(',')
                .map(|c| read_rational(c.trim(), "--directions"))
                .collect::<Result<Vec<_>>>()?;
            if v.len() != n {
                return Err(Error::invalid(format!(
                    "--directions: '{d}' has {} coordinates, the parameters are {n}",
                    v.len()
                )));
            }
            Ok(v)
        })
        .collect()
}

/// The input of [`series_report`] (the polynomial is already built and exact).
#[derive(Clone, Debug)]
pub struct SeriesInput {
    /// F, exact, with the non-parameter variables already given values.
    pub poly: MultiPoly<RationalField>,
    /// The main variable.
    pub var: String,
    /// The expansion parameters.
    pub params: Vec<String>,
    /// The expansion point (one value per parameter).
    pub point: Vec<Rational>,
    /// An approximation of the root (real and imaginary parts, exact).
    pub root: (Rational, Rational),
    /// The total degree k.
    pub order: u32,
    /// The field to compute in (`q`, `f64`, `mpfr:BITS`; complex roots switch to the complex
    /// version automatically).
    pub field: FieldSpec,
    /// Directions for collision search (default: the parameter axes); empty with
    /// `collisions == 0`.
    pub directions: Vec<Vec<Rational>>,
    /// How many collisions per direction to report (0: skip the search).
    pub collisions: usize,
    /// A parameter point at which to judge convergence.
    pub verdict_at: Option<Vec<Rational>>,
}

/// Parses a root value such as `-0.003371`, `2/3` or `-0.1592 + 3.504*I` exactly (the grammar
/// of [`crate::domain::parse_gaussian`]; no binary float on the way).
///
/// ```
/// use hensel_lab::cli::parse_root_value;
/// use rug::Rational;
/// assert_eq!(parse_root_value("2/3").unwrap(), (Rational::from((2, 3)), Rational::new()));
/// assert!(parse_root_value("x + 1").is_err());
/// ```
///
/// # Errors
/// [`Error::InvalidInput`] naming `--root` and the text when it is not a number.
pub fn parse_root_value(text: &str) -> Result<(Rational, Rational)> {
    read_gaussian(text, "--root")
}

/// `g(re + im·i)` over Q(i), exactly: Horner on (real, imaginary) pairs.
fn eval_gaussian(
    g: &DensePoly<RationalField>,
    re: &Rational,
    im: &Rational,
) -> (Rational, Rational) {
    let mut acc = (Rational::new(), Rational::new());
    for c in g.coeffs().iter().rev() {
        let r = Rational::from(&acc.0 * re) - Rational::from(&acc.1 * im) + c;
        let i = Rational::from(&acc.0 * im) + Rational::from(&acc.1 * re);
        acc = (r, i);
    }
    acc
}

/// Runs `series`.
///
/// # Errors
/// When the root is not simple, a variable lacks a value, or the field is unsuitable (an
/// irrational root over q).
pub fn series_report(args: &SeriesInput) -> Result<(String, Value)> {
    let params: Vec<&str> = args.params.iter().map(String::as_str).collect();
    let g = shifted_univariate(&args.poly, &args.var, &params, &args.point)?;
    let g0 = g.at_params_zero();
    let bits = args.field.precision_bits().unwrap_or(256).max(64);
    let digits = ((bits as f64) * std::f64::consts::LOG10_2)
        .floor()
        .max(15.0) as u32;
    let set = roots_exact_complex_with(
        &g0,
        &DensePoly::zero(RationalField),
        &RootOptions::new(digits.min(300)),
    )?;
    let target = Float::with_val(bits, &args.root.0);
    let target_im = Float::with_val(bits, &args.root.1);
    // an exact root given by the user is the starting value itself, rounded once into the
    // field; otherwise the nearest certified root's midpoint (exact as a rational)
    let (value, value_im) = eval_gaussian(&g0, &args.root.0, &args.root.1);
    let user_root_is_exact = *value.numer() == 0 && *value_im.numer() == 0;
    let chosen = set
        .roots
        .iter()
        .min_by(|a, b| {
            let da = distance(&a.re, &a.im, &target, &target_im);
            let db = distance(&b.re, &b.im, &target, &target_im);
            da.partial_cmp(&db).unwrap_or(std::cmp::Ordering::Equal)
        })
        .ok_or_else(|| Error::invalid("F(X, u0) has no roots"))?;
    if chosen.multiplicity > 1 {
        return Err(Error::invalid(format!(
            "the root of F(X, u0) nearest {} has multiplicity {}: no Taylor series root (use hensel-series)",
            show_root(&args.root),
            chosen.multiplicity
        )));
    }
    let is_real = chosen.is_real;
    let start = if user_root_is_exact {
        args.root.clone()
    } else {
        (
            super::exact_midpoint(&chosen.re)?,
            if is_real {
                Rational::new()
            } else {
                super::exact_midpoint(&chosen.im)?
            },
        )
    };
    let (mut out, field_used) = match (args.field, is_real) {
        (FieldSpec::Q, true) => {
            if !user_root_is_exact {
                return Err(Error::invalid(format!(
                    "--field q needs an exact rational root: the given --root {} is not a root of F(X, u0)",
                    show_root(&args.root)
                )));
            }
            run(&RationalField, args, &params, start.0)?
        }
        (FieldSpec::Q, false) => {
            return Err(Error::invalid(
                "--field q needs a rational root; this root is not real",
            ));
        }
        (FieldSpec::F64, true) => run(&F64Field, args, &params, F64Field.from_rational(&start.0))?,
        (FieldSpec::F64, false) | (FieldSpec::ComplexF64, _) => {
            let c = ComplexF64Field;
            run(
                &c,
                args,
                &params,
                c.from_rational_parts(&start.0, &start.1)?,
            )?
        }
        (FieldSpec::Mpfr(p), true) => {
            let f = MpfrField::try_new(p)?;
            run(&f, args, &params, f.from_rational(&start.0))?
        }
        (FieldSpec::Mpfr(p), false) | (FieldSpec::ComplexMpfr(p), _) => {
            let c = ComplexMpfrField::try_new(p)?;
            run(
                &c,
                args,
                &params,
                c.from_rational_parts(&start.0, &start.1)?,
            )?
        }
        (FieldSpec::BallMpfr(p), true) => {
            let f = BallMpfrField::try_new(p)?;
            run(&f, args, &params, f.from_rational(&start.0))?
        }
        (FieldSpec::BallF64, true) => {
            let f = BallF64Field;
            run(&f, args, &params, f.from_rational(&start.0))?
        }
        (FieldSpec::BallMpfr(_) | FieldSpec::BallF64, false) => {
            return Err(Error::invalid(
                "the ball fields are real and this root is not: use complex-mpfr:BITS",
            ));
        }
        (FieldSpec::QNum, _) => {
            return Err(Error::invalid(
                "series runs over q, f64, mpfr:BITS, the complex fields and the ball fields",
            ));
        }
    };
    // collisions (exact)
    let mut coll = Vec::new();
    if args.collisions > 0 {
        let dirs = if args.directions.is_empty() {
            axis_directions(params.len())
        } else {
            args.directions.clone()
        };
        for c in collisions(
            &args.poly,
            &args.var,
            &params,
            &args.point,
            (&chosen.re, &chosen.im),
            &dirs,
            args.collisions,
        )? {
            coll.push(json!({
                "direction": c.direction.iter().map(|q| q.to_string()).collect::<Vec<_>>(),
                "s": {"re": float_full(&c.s.re), "im": float_full(&c.s.im), "radius": json::measure(c.s.radius)},
                "distance": json::measure(Magnitude::from_f64(c.distance)),
                "colliding_root": json::complex(float_full(&c.root.0), float_full(&c.root.1)),
                "involves_root": c.involves_root,
                "kind": match c.kind { CollisionKind::BranchPoint => "branch_point", CollisionKind::Crossing => "crossing" },
                "multiplicity_in_discriminant": c.multiplicity,
            }));
        }
        let bound = coll
            .iter()
            .filter(|c| c["involves_root"] == true && c["kind"] == "branch_point")
            .map(|c| {
                c["distance"]
                    .as_str()
                    .unwrap_or("inf")
                    .parse::<f64>()
                    .unwrap_or(f64::INFINITY)
            })
            .fold(f64::INFINITY, f64::min);
        out["radius_bound_from_branch_points"] = if bound.is_finite() {
            json::measure(Magnitude::from_f64(bound))
        } else {
            Value::Null
        };
    }
    out["nearest_collisions"] = Value::Array(coll);
    let out = field_used.wrap(out);
    let text = render_text(&out);
    Ok((text, out))
}

/// The user's root as typed back, exactly (`2/3`, `-1/10 + 7/2*I`).
fn show_root((re, im): &(Rational, Rational)) -> String {
    if *im.numer() == 0 {
        re.to_string()
    } else {
        format!("{re} + {im}*I")
    }
}

fn distance(re: &Float, im: &Float, tr: &Float, ti: &Float) -> f64 {
    let dr = Float::with_val(64, re - tr).to_f64();
    let di = Float::with_val(64, im - ti).to_f64();
    dr.hypot(di)
}

fn run<F: ConvertExact + JsonField>(
    field: &F,
    args: &SeriesInput,
    params: &[&str],
    root: F::Element,
) -> Result<(Value, Envelope)> {
    let f = args.poly.change_field(field)?;
    let point: Vec<F::Element> = args.point.iter().map(|q| field.from_rational(q)).collect();
    let t = std::time::Instant::now();
    let newton = taylor_root_newton(&f, &args.var, params, &point, &root, args.order)?;
    let elapsed = t.elapsed();
    let lifting = taylor_root_lifting(&f, &args.var, params, &point, &root, args.order)?;
    let diff = newton
        .series
        .to_poly()
        .sub(&lifting.series.to_poly())
        .norm_max();
    let poly = newton.series.to_poly();
    let norms = degree_norms(&newton.series);
    let l1: Vec<Magnitude> = norms.iter().map(|n| n.1).collect();
    let radius = radius_estimate(&l1);
    let dirs = if args.directions.is_empty() {
        axis_directions(params.len())
    } else {
        args.directions.clone()
    };
    let mut along = Vec::new();
    for d in &dirs {
        let v: Vec<F::Element> = d.iter().map(|q| field.from_rational(q)).collect();
        along.push(json!({
            "direction": d.iter().map(|q| q.to_string()).collect::<Vec<_>>(),
            "radius_estimate": radius_along(&newton.series, &v)?.map(|r| json::measure(Magnitude::from_f64(r))),
        }));
    }
    let mut value = json!({
        "root": field.encode(&newton.root),
        "derivative_at_root": field.encode(&newton.derivative),
        "params": params,
        "point": args.point.iter().map(|q| q.to_string()).collect::<Vec<_>>(),
        "order": args.order,
        "series": json::poly(&poly),
        "degree_norms": norms.iter().map(|n| json::measure(n.0)).collect::<Vec<_>>(),
        "degree_norms_l1": norms.iter().map(|n| json::measure(n.1)).collect::<Vec<_>>(),
        "radius_estimate": radius.map(|r| json::measure(Magnitude::from_f64(r))),
        "radius_along": along,
        "method": "Newton iteration on truncated power series (order doubling)",
        "cross_check": {"method": "term-by-term lifting", "max_difference": json::measure(diff)},
        "newton_time_seconds": json::float64(elapsed.as_secs_f64()),
    });
    if let Some(at) = &args.verdict_at {
        value["verdict"] = verdict(field, args, params, &newton.series, at)?;
    }
    Ok((value, Envelope::for_ring("series", field)))
}

/// Convergence verdict at `u*`: partial sums against the true root there.
fn verdict<F: ConvertExact + JsonField>(
    field: &F,
    args: &SeriesInput,
    params: &[&str],
    series: &crate::poly::Series<F>,
    at: &[Rational],
) -> Result<Value> {
    if at.len() != params.len() {
        return Err(Error::invalid(format!(
            "--verdict-at needs a value for each of {}",
            params.join(", ")
        )));
    }
    let t: Vec<F::Element> = at
        .iter()
        .zip(&args.point)
        .map(|(a, p)| field.from_rational(&Rational::from(a - p)))
        .collect();
    let mut partial = field.zero();
    let mut sums = Vec::new();
    let mut term_sizes = Vec::new();
    for d in 0..=series.order() as u64 {
        let h = series.homogeneous_part(d).eval(&t)?;
        term_sizes.push(field.magnitude(&h));
        field.add_assign(&mut partial, &h);
        sums.push(partial.clone());
    }
    // the true root at u*: Newton on F(X, u*) from the last partial sum
    let f = args.poly.change_field(field)?;
    let at_point: Vec<F::Element> = at.iter().map(|q| field.from_rational(q)).collect();
    let g = shifted_univariate(&f, &args.var, params, &at_point)?;
    let g0 = g.at_params_zero();
    let truth = crate::algorithms::series_roots::refine_simple_root(&g0, &partial).map(|(z, _)| z);
    let k = term_sizes.len() - 1;
    let lo = (k / 2).max(1);
    let ratio = if k >= 2 && !term_sizes[lo].is_zero() && !term_sizes[k].is_zero() {
        Some(
            term_sizes[k]
                .div(term_sizes[lo])
                .powf(1.0 / (k - lo) as f64)
                .to_f64(),
        )
    } else {
        None
    };
    let (errors, verdict) = match &truth {
        Ok(z) => {
            let errors: Vec<Magnitude> = sums
                .iter()
                .map(|s| field.magnitude(&field.sub(s, z)))
                .collect();
            let improving = errors[k] < errors[lo];
            let v = match ratio {
                Some(q) if q < 0.9 && improving => "converges",
                Some(q) if q > 1.1 => "diverges",
                _ => "undecided",
            };
            (Some(errors), v)
        }
        Err(_) => (
            None,
            if ratio.is_some_and(|q| q > 1.1) {
                "diverges"
            } else {
                "undecided"
            },
        ),
    };
    Ok(json!({
        "at": at.iter().map(|q| q.to_string()).collect::<Vec<_>>(),
        "verdict": verdict,
        "term_ratio": ratio.map(|q| json::measure(Magnitude::from_f64(q))),
        "term_sizes": term_sizes.iter().map(|&m| json::measure(m)).collect::<Vec<_>>(),
        "true_root": truth.as_ref().ok().map(|z| field.encode(z)),
        "errors_of_partial_sums": errors.map(|e| e.iter().map(|&m| json::measure(m)).collect::<Vec<_>>()),
        "rule": "converges: terms shrink (geometric ratio over the upper half of the degrees < 0.9) and the partial sums approach the true root; diverges: ratio > 1.1; otherwise undecided",
    }))
}

fn render_text(v: &Value) -> String {
    let mut s = format!(
        "root {} ({}), order {}\n",
        json::element_text(&v["root"]),
        v["field"].as_str().unwrap_or(""),
        v["order"]
    );
    for (m, c) in json::terms_text(&v["series"]) {
        s += &format!("  {m:>24}  {c}\n");
    }
    s += &format!("radius estimate (l1 norms): {}\n", v["radius_estimate"]);
    for a in v["radius_along"].as_array().into_iter().flatten() {
        s += &format!("  along {}: {}\n", a["direction"], a["radius_estimate"]);
    }
    for c in v["nearest_collisions"].as_array().into_iter().flatten() {
        s += &format!(
            "collision along {} at s = {} {} (|s| = {}), {}, involves this root: {}\n",
            c["direction"],
            c["s"]["re"].as_str().unwrap_or(""),
            c["s"]["im"].as_str().unwrap_or(""),
            c["distance"].as_str().unwrap_or(""),
            c["kind"].as_str().unwrap_or(""),
            c["involves_root"]
        );
    }
    if let Some(vd) = v.get("verdict") {
        s += &format!(
            "verdict at {}: {} (term ratio {})\n",
            vd["at"],
            vd["verdict"].as_str().unwrap_or(""),
            vd["term_ratio"]
        );
    }
    s.trim_end().to_string()
}
