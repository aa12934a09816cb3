//! `hensel-lab model` and `hensel-lab charpoly`.

use super::{AircraftArgs, FieldSpec, OutputArgs};
use crate::encode::json::{self, Envelope};
use crate::encode::number::float_full;
use crate::error::Result;
use crate::matrix::blocks::{FactoredCharpoly, charpoly_factored_q};
use crate::matrix::parse_matrix;
use crate::model::control::STATE_NAMES;
use crate::model::{Aircraft, CONSTANT_NAMES, ControlModel, build_model, model_charpoly};
use serde_json::{Value, json};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The paper's symbols for the constant names, for reports.
pub const CONSTANT_SYMBOLS: [&str; 12] = [
    "L'", "D'", "T'_2", "P'_h", "P'_v", "A'", "Q'_o", "Q'_h", "Q'_v", "Q''_v", "F_ac", "F_as",
];

/// Loads the aircraft file, or the embedded paper aircraft.
///
/// # Errors
/// When the file cannot be read or is malformed (the error names the field).
pub fn load_aircraft(path: Option<&Path>) -> Result<Aircraft> {
    match path {
        Some(p) => Aircraft::from_file(p),
        None => Ok(Aircraft::paper()),
    }
}

/// A rational as a decimal: exact when it terminates, else 15 significant digits.
fn decimal(q: &rug::Rational) -> String {
    crate::domain::rational_to_decimal(q)
        .unwrap_or_else(|| rug::Float::with_val(64, q).to_string_radix(10, Some(15)))
}

/// The command-line arguments of `model`.
#[derive(clap::Args, Clone, Debug)]
pub struct ModelArgs {
    /// `--aircraft [FILE]`, `--constants` (default: the paper's aircraft and constants).
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    /// Keep the 12 aircraft constants as symbols.
    #[arg(long)]
    pub symbolic: bool,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// `model`: the constants (used, printed, derived) and the matrix entries.
///
/// # Errors
/// As [`load_aircraft`].
pub fn model_command(args: &ModelArgs) -> Result<(String, Value)> {
    let a = args.aircraft.load()?;
    let (set, symbolic) = (args.aircraft.constant_set(), args.symbolic);
    let m = build_model(&a, set, symbolic)?;
    let constants: Vec<Value> = CONSTANT_NAMES
        .iter()
        .enumerate()
        .map(|(i, name)| {
            json!({
                "name": name,
                "symbol": CONSTANT_SYMBOLS[i],
                "used": m.constants.values[i].to_string(),
                "printed": m.printed.values[i].to_string(),
                "printed_decimal": decimal(&m.printed.values[i]),
                "derived": m.derived.model.values[i].to_string(),
                "derived_decimal": decimal(&m.derived.model.values[i]),
            })
        })
        .collect();
    let rows: Vec<Vec<Value>> = (0..9)
        .map(|i| (0..9).map(|j| json::poly(m.a.get(i, j))).collect())
        .collect();
    let b: Vec<Value> = m.b.iter().map(json::poly).collect();
    let intermediates: Vec<Value> = m
        .derived
        .intermediates
        .iter()
        .map(|(n, v, d)| json!({"name": n, "value": float_full(v), "description": d}))
        .collect();
    let b_constants: Vec<Value> = m
        .derived
        .b_constants
        .iter()
        .map(|(n, v)| json!({"name": n, "value": v.to_string(), "decimal": decimal(v)}))
        .collect();
    let value = Envelope::new("model", &FieldSpec::Q).wrap(json!({
        "aircraft": m.aircraft,
        "constant_set": set.to_string(),
        "symbolic": symbolic,
        "constants": constants,
        "b_constants": b_constants,
        "intermediates": intermediates,
        "states": STATE_NAMES,
        "matrix": rows,
        "b": b,
    }));
    let mut text = String::new();
    let _ = writeln!(
        text,
        "aircraft: {}   constants: {set}{}",
        m.aircraft,
        if symbolic { " (symbolic)" } else { "" }
    );
    let _ = writeln!(
        text,
        "{:<6} {:<6} {:>12} {:>10} {:>18}",
        "name", "symbol", "used", "printed", "derived"
    );
    for (i, name) in CONSTANT_NAMES.iter().enumerate() {
        let _ = writeln!(
            text,
            "{:<6} {:<6} {:>12} {:>10} {:>18}",
            name,
            CONSTANT_SYMBOLS[i],
            m.constants.values[i].to_string(),
            decimal(&m.printed.values[i]),
            decimal(&m.derived.model.values[i]),
        );
    }
    let _ = writeln!(
        text,
        "\nA (rows u_x, u_y, u_z, phi, theta, psi, omega_phi, omega_theta, omega_psi):"
    );
    for (i, row) in rows.iter().enumerate() {
        for (j, e) in row.iter().enumerate() {
            if e != "0" {
                let _ = writeln!(text, "  A[{},{}] = {e}", i + 1, j + 1);
            }
        }
    }
    let _ = writeln!(text, "\nb:");
    for (i, e) in b.iter().enumerate() {
        let _ = writeln!(text, "  b[{}] = {e}", i + 1);
    }
    Ok((text.trim_end().to_string(), value))
}

/// The command-line arguments of `charpoly`.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct CharpolyArgs {
    /// `--aircraft [FILE]`, `--constants` (default: the paper's aircraft and constants).
    #[command(flatten)]
    pub aircraft: AircraftArgs,
    /// Substitute values, e.g. alpha_m0=1/1000,e_plus=0,f_plus=0.
    #[arg(long, value_name = "NAME=VALUE,...")]
    pub at: Option<String>,
    /// Keep the aircraft constants as symbols.
    #[arg(long)]
    pub symbolic: bool,
    /// A matrix file instead of the aircraft ("-": stdin): first line "R C", then R lines of
    /// C entries separated by ", ".
    #[arg(long, value_name = "FILE")]
    pub matrix: Option<PathBuf>,
    /// The characteristic variable for --matrix (default x).
    #[arg(long)]
    pub var: Option<String>,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// `charpoly`: the aircraft's C = det(X·I − A)/X with its factors, or det(x·I − A) of a
/// matrix file; JSON `{"poly", "factors", "blocks", "vars", "definition"}`.
///
/// # Errors
/// Bad files (with positions), unknown variables in `--at`.
pub fn charpoly_command(args: &CharpolyArgs) -> Result<(String, Value)> {
    let at = super::series::assignments(args.at.as_deref(), "--at")?;
    let factored = if let Some(path) = args.matrix.as_deref() {
        if args.aircraft.is_given() || args.symbolic || args.aircraft.constants.is_some() {
            return Err(crate::Error::invalid(
                "--matrix cannot be combined with --aircraft, --constants or --symbolic",
            ));
        }
        let var = args.var.as_deref().unwrap_or("x");
        let text = super::read_input(path)?;
        let m = parse_matrix(&text, Some(var)).map_err(|e| match e {
            crate::Error::Parse {
                line,
                column,
                message,
            } => crate::Error::Parse {
                line,
                column,
                message: format!("{}: {message}", path.display()),
            },
            other => other,
        })?;
        charpoly_factored_q(&m)?
    } else {
        let a = args.aircraft.load()?;
        let m: ControlModel = build_model(&a, args.aircraft.constant_set(), args.symbolic)?;
        model_charpoly(&m)?.factored()
    };
    let FactoredCharpoly {
        definition,
        poly,
        factors,
    } = factored.at(&at)?;
    let mut factor_strings = Vec::new();
    let mut block_values = Vec::new();
    for f in &factors {
        factor_strings.push(f.poly.to_string());
        block_values.push(json!({"name": f.name, "states": f.states, "poly": json::poly(&f.poly)}));
    }
    let used_vars: Vec<String> = poly
        .vars()
        .names()
        .iter()
        .enumerate()
        .filter(|(i, _)| poly.degree_in(*i).is_some_and(|d| d > 0))
        .map(|(_, n)| n.clone())
        .collect();
    let value = Envelope::new("charpoly", &FieldSpec::Q).wrap(json!({
        "definition": definition,
        "poly": json::poly(&poly),
        "factors": block_values.iter().map(|b| b["poly"].clone()).collect::<Vec<_>>(),
        "blocks": block_values,
        "vars": used_vars,
        "at": at.iter().map(|(n, v)| json!({"name": n, "value": json::rational(v)})).collect::<Vec<_>>(),
    }));
    let mut text = format!("{definition} = {poly}\n");
    for (b, f) in factors.iter().zip(&factor_strings) {
        let _ = writeln!(text, "{} [{}]: {f}", b.name, b.states.join(", "));
    }
    Ok((text.trim_end().to_string(), value))
}
