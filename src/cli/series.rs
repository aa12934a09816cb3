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
    BallF64Field, BallMpfrField, ComplexF64Field, ComplexField, ComplexMpfrField, ConvertExact,
    F64Field, Magnitude, MpfrField, NumericRing, RationalField, RealField, Ring,
};
use crate::encode::certified::element_ball;
use crate::error::{Error, Result};
use crate::poly::{DensePoly, MultiPoly, ParseOptions, display_monomial, parse_with};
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
    /// The root of F(X, u0) nearest this value is expanded (e.g. -0.003371 or "-0.16 + 3.5*I").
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
        &assignments(args.point.as_deref())?,
        "--point",
    )?;
    let verdict_at = args
        .verdict_at
        .as_deref()
        .map(|t| {
            parse_assignments(t).and_then(|v| values_in_order(&args.params, &v, "--verdict-at"))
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

/// `name=value,...` (or nothing: no values).
pub(super) fn assignments(text: Option<&str>) -> Result<Vec<(String, Rational)>> {
    Ok(text.map(parse_assignments).transpose()?.unwrap_or_default())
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
    let at = assignments(text)?;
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
                .map(|c| {
                    let p = crate::poly::parse_exact(c.trim())?;
                    if !p.is_constant() {
                        return Err(Error::invalid(format!(
                            "--directions: '{c}' is not a number"
                        )));
                    }
                    Ok(p.constant_term())
                })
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

/// Parses a root value such as `-0.003371` or `-0.1592 + 3.504*I` exactly.
///
/// # Errors
/// When the text is not a constant.
pub fn parse_root_value(text: &str) -> Result<(Rational, Rational)> {
    let opts = ParseOptions {
        vars: None,
        imaginary_unit: Some("I".into()),
    };
    let p = parse_with(text, &ComplexMpfrField::new(4096), &opts)
        .map_err(|e| Error::invalid(format!("--root: {e}")))?;
    if !p.is_constant() {
        return Err(Error::invalid(format!(
            "--root must be a number, not '{text}'"
        )));
    }
    ComplexMpfrField::new(4096).to_rational_parts(&p.constant_term())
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
            target.to_f64(),
            chosen.multiplicity
        )));
    }
    let is_real = chosen.is_real;
    let mut out = match (args.field, is_real) {
        (FieldSpec::Q, true) => {
            let (re, im) = &args.root;
            if *im.numer() != 0 || !RationalField.is_zero(&g0.eval(re)) {
                return Err(Error::invalid(
                    "--field q needs an exact rational root: the given --root is not a root of F(X, u0)",
                ));
            }
            run(&RationalField, args, &params, re.clone())?
        }
        (FieldSpec::Q, false) => {
            return Err(Error::invalid(
                "--field q needs a rational root; this root is not real",
            ));
        }
        (FieldSpec::F64, true) => run(&F64Field, args, &params, chosen.re.to_f64())?,
        (FieldSpec::F64, false) => {
            let c = ComplexF64Field;
            run(
                &c,
                args,
                &params,
                c.from_parts(&chosen.re.to_f64(), &chosen.im.to_f64()),
            )?
        }
        (FieldSpec::Mpfr(p), true) => {
            let f = MpfrField::try_new(p)?;
            run(&f, args, &params, Float::with_val(p, &chosen.re))?
        }
        (FieldSpec::Mpfr(p), false) | (FieldSpec::ComplexMpfr(p), _) => {
            let c = ComplexMpfrField::try_new(p)?;
            let r = c.real_field();
            run(
                &c,
                args,
                &params,
                c.from_parts(
                    &r.from_rational(&super::exact_midpoint(&chosen.re)?),
                    &r.from_rational(&super::exact_midpoint(&chosen.im)?),
                ),
            )?
        }
        (FieldSpec::ComplexF64, _) => {
            let c = ComplexF64Field;
            run(
                &c,
                args,
                &params,
                c.from_parts(&chosen.re.to_f64(), &chosen.im.to_f64()),
            )?
        }
        (FieldSpec::BallMpfr(p), true) => {
            let f = BallMpfrField::try_new(p)?;
            run(&f, args, &params, f.from_point(&chosen.re))?
        }
        (FieldSpec::BallF64, true) => {
            let f = BallF64Field;
            run(&f, args, &params, f.from_f64(chosen.re.to_f64())?)?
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
                "s": {"re": c.s.re.to_string_radix(10, Some(12)), "im": c.s.im.to_string_radix(10, Some(12)), "radius": c.s.radius.to_string()},
                "distance": format!("{:.6e}", c.distance),
                "colliding_root": {"re": format!("{:.6e}", c.root.0.to_f64()), "im": format!("{:.6e}", c.root.1.to_f64())},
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
            json!(format!("{bound:.6e}"))
        } else {
            Value::Null
        };
    }
    out["nearest_collisions"] = Value::Array(coll);
    let text = render_text(&out);
    Ok((text, out))
}

fn distance(re: &Float, im: &Float, tr: &Float, ti: &Float) -> f64 {
    let dr = Float::with_val(64, re - tr).to_f64();
    let di = Float::with_val(64, im - ti).to_f64();
    dr.hypot(di)
}

fn run<F: ConvertExact>(
    field: &F,
    args: &SeriesInput,
    params: &[&str],
    root: F::Element,
) -> Result<Value> {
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
    let names: Vec<String> = poly.vars().names().to_vec();
    // over the ball fields every value is printed with its radius (a decimal statement that
    // holds, see encode::certified); the other fields print point values
    let balls = matches!(args.field, FieldSpec::BallMpfr(_) | FieldSpec::BallF64);
    let element = |c: &F::Element| -> Result<(String, Option<String>)> {
        if balls {
            let b = element_ball(field, c)?;
            Ok((b.mid, Some(b.radius)))
        } else {
            Ok((field.to_string(c), None))
        }
    };
    let mut terms: Vec<Value> = Vec::new();
    for (e, c) in poly.terms().rev() {
        let (coeff, radius) = element(c)?;
        let mut t = json!({"monomial": display_monomial(&names, e), "degree": e.iter().sum::<u32>(), "coeff": coeff});
        if let Some(r) = radius {
            t["radius"] = json!(r);
        }
        terms.push(t);
    }
    let (root_text, root_radius) = element(&newton.root)?;
    let (derivative_text, derivative_radius) = element(&newton.derivative)?;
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
            "radius_estimate": radius_along(&newton.series, &v)?.map(|r| format!("{r:.6e}")),
        }));
    }
    let mut value = json!({
        "field": field.name(),
        "precision_bits": args.field.precision_bits(),
        "root": root_text,
        "derivative_at_root": derivative_text,
        "params": params,
        "point": args.point.iter().map(|q| q.to_string()).collect::<Vec<_>>(),
        "order": args.order,
        "terms": terms,
        "degree_norms": norms.iter().map(|n| n.0.to_string()).collect::<Vec<_>>(),
        "degree_norms_l1": norms.iter().map(|n| n.1.to_string()).collect::<Vec<_>>(),
        "radius_estimate": radius.map(|r| format!("{r:.6e}")),
        "radius_along": along,
        "method": "Newton iteration on truncated power series (order doubling)",
        "cross_check": {"method": "term-by-term lifting", "max_difference": diff.to_string()},
        "newton_time_seconds": elapsed.as_secs_f64(),
    });
    if let (Some(r), Some(d)) = (root_radius, derivative_radius) {
        value["root_radius"] = json!(r);
        value["derivative_at_root_radius"] = json!(d);
    }
    if let Some(at) = &args.verdict_at {
        value["verdict"] = verdict(field, args, params, &newton.series, at)?;
    }
    Ok(value)
}

/// Convergence verdict at `u*`: partial sums against the true root there.
fn verdict<F: ConvertExact>(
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
        "term_ratio": ratio.map(|q| format!("{q:.4}")),
        "term_sizes": term_sizes.iter().map(|m| m.to_string()).collect::<Vec<_>>(),
        "true_root": truth.as_ref().ok().map(|z| field.to_string(z)),
        "errors_of_partial_sums": errors.map(|e| e.iter().map(|m| m.to_string()).collect::<Vec<_>>()),
        "rule": "converges: terms shrink (geometric ratio over the upper half of the degrees < 0.9) and the partial sums approach the true root; diverges: ratio > 1.1; otherwise undecided",
    }))
}

fn render_text(v: &Value) -> String {
    // a ball value prints as `mid ± radius`
    let with_radius = |x: &Value, r: &Value| match r.as_str() {
        Some(r) => format!("{} ± {r}", x.as_str().unwrap_or("")),
        None => x.as_str().unwrap_or("").to_string(),
    };
    let mut s = format!(
        "root {} ({}), order {}\n",
        with_radius(&v["root"], &v["root_radius"]),
        v["field"].as_str().unwrap_or(""),
        v["order"]
    );
    for t in v["terms"].as_array().into_iter().flatten() {
        let m = t["monomial"].as_str().unwrap_or("");
        s += &format!(
            "  {:>24}  {}\n",
            if m.is_empty() { "1" } else { m },
            with_radius(&t["coeff"], &t["radius"])
        );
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
