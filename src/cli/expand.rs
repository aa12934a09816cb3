//! `hensel-lab expand`: the expanded canonical form of an expression in a chosen field.

use super::{FieldArgs, FieldSpec, OutputArgs, PolySourceArgs};
use crate::encode::json::{self, Envelope};
use crate::error::Result;
use crate::poly::{ParseOptions, Vars, parse_with};
use serde_json::json;

/// The command-line arguments of `expand` (field default `q`; every field applies).
#[derive(clap::Args, Clone, Debug)]
pub struct ExpandArgs {
    /// The expression: EXPR or `--file F`.
    #[command(flatten)]
    pub source: PolySourceArgs,
    /// `--field` / `--prec`.
    #[command(flatten)]
    pub field: FieldArgs,
    /// Variable order, comma-separated (default: the names found, sorted).
    #[arg(long, value_delimiter = ',')]
    pub vars: Option<Vec<String>>,
    /// `--json`.
    #[command(flatten)]
    pub output: OutputArgs,
}

/// Runs `expand` from its command-line arguments: [`expand`] on the text read.
///
/// # Errors
/// As [`PolySourceArgs::read`] and [`expand`].
pub fn expand_command(args: &ExpandArgs) -> Result<(String, serde_json::Value)> {
    expand(&ExpandInput {
        text: args.source.read()?,
        field: args.field.field_or(FieldSpec::Q),
        vars: args.vars.clone(),
    })
}

/// The input of [`expand`].
#[derive(Clone, Debug)]
pub struct ExpandInput {
    /// The expression text.
    pub text: String,
    /// The target field.
    pub field: FieldSpec,
    /// A fixed variable order (`None`: sorted names).
    pub vars: Option<Vec<String>>,
}

/// Expands exactly over Q, rounds each coefficient once into the field, and returns the
/// printed polynomial and the JSON document (schema `hensel-lab/1`): the envelope, `poly`
/// (`{vars, terms, text}`) and `accuracy`.
///
/// ```
/// use hensel_lab::cli::{expand, ExpandInput, FieldSpec};
/// let (text, json) = expand(&ExpandInput {
///     text: "(x + 1/3)^2".into(), field: FieldSpec::Q, vars: None,
/// }).unwrap();
/// assert_eq!(text, "x^2 + 2/3*x + 1/9");
/// assert_eq!(json["poly"]["text"], "x^2 + 2/3*x + 1/9");
/// assert_eq!(json["poly"]["terms"][1]["coeff"], "2/3");
/// ```
///
/// # Errors
/// Parse errors (with position), unknown variables, coefficients not representable in the
/// field.
pub fn expand(args: &ExpandInput) -> Result<(String, serde_json::Value)> {
    let options = ParseOptions {
        vars: args.vars.as_ref().map(Vars::new).transpose()?,
        imaginary_unit: args.field.is_complex().then(|| "I".to_string()),
    };
    let (text, poly) = crate::with_field!(args.field, f => {
        let p = parse_with(&args.text, &f, &options)?;
        (p.to_string(), json::poly(&p))
    });
    let accuracy = match args.field.precision_bits() {
        None => json!({"exact": true}),
        Some(_) => json!({
            "exact": false,
            "relative_error_bound": json::measure(args.field.unit_roundoff()),
            "method": "exact expansion over Q, then each coefficient rounded once to nearest",
        }),
    };
    let value = Envelope::new("expand", &args.field).wrap(json!({
        "poly": poly,
        "accuracy": accuracy,
    }));
    Ok((text, value))
}
