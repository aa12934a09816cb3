//! The `hensel-lab` command line: a thin layer over the library (see `hensel_lab::cli`).

use clap::{Parser, Subcommand};
use hensel_lab::cli::{self, ExpandArgs, FieldSpec};
use hensel_lab::model::ConstantSet;
use std::path::PathBuf;
use std::process::ExitCode;

/// Exact and arbitrary-precision computer algebra at singular points.
#[derive(Parser)]
#[command(name = "hensel-lab", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Expand an expression into its canonical polynomial (exactly over Q, then rounded once
    /// per coefficient into the chosen field).
    Expand {
        /// The expression, e.g. "(x + 1/3)^5 - x*y".
        expr: Option<String>,
        /// Read the expression from a file instead.
        #[arg(long, value_name = "F")]
        file: Option<PathBuf>,
        /// Coefficient field: q, q-num, f64, mpfr:BITS, complex-f64, complex-mpfr:BITS.
        #[arg(long, default_value = "q", value_parser = parse_field)]
        field: FieldSpec,
        /// Variable order, comma-separated (default: the names found, sorted).
        #[arg(long, value_delimiter = ',')]
        vars: Option<Vec<String>>,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Show the aircraft model: constants (used, printed, derived) and the entries of A and b.
    Model {
        /// An aircraft file (default: the paper's aircraft, embedded).
        #[arg(long, value_name = "FILE")]
        aircraft: Option<PathBuf>,
        /// Which constants drive the matrix: the paper's printed ones or those derived from the
        /// physical data.
        #[arg(long, default_value = "paper", value_parser = parse_constant_set)]
        constants: ConstantSet,
        /// Keep the 12 aircraft constants as symbols.
        #[arg(long)]
        symbolic: bool,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Characteristic polynomial: of the aircraft, C = det(X*I - A)/X with its block factors,
    /// or of any polynomial matrix given in a file, det(x*I - A).
    Charpoly {
        /// An aircraft file (default: the paper's aircraft, embedded).
        #[arg(long, value_name = "FILE")]
        aircraft: Option<PathBuf>,
        /// Which constants drive the matrix (paper or derived).
        #[arg(long, value_parser = parse_constant_set)]
        constants: Option<ConstantSet>,
        /// Substitute values, e.g. alpha_m0=1/1000,e_plus=0,f_plus=0.
        #[arg(long, value_name = "NAME=VALUE,...")]
        at: Option<String>,
        /// Keep the aircraft constants as symbols.
        #[arg(long)]
        symbolic: bool,
        /// A matrix file: first line "R C", then R lines of C entries separated by ", ".
        #[arg(long, value_name = "FILE")]
        matrix: Option<PathBuf>,
        /// The characteristic variable for --matrix (default x).
        #[arg(long)]
        var: Option<String>,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
}

fn parse_constant_set(s: &str) -> Result<ConstantSet, String> {
    s.parse().map_err(|e: hensel_lab::Error| e.to_string())
}

fn parse_field(s: &str) -> Result<FieldSpec, String> {
    s.parse().map_err(|e: hensel_lab::Error| e.to_string())
}

fn run(command: Command) -> hensel_lab::Result<(String, serde_json::Value, bool)> {
    match command {
        Command::Expand {
            expr,
            file,
            field,
            vars,
            json,
        } => {
            let text = cli::expression_source(expr.as_deref(), file.as_deref())?;
            let (out, value) = cli::expand(&ExpandArgs { text, field, vars })?;
            Ok((out, value, json))
        }
        Command::Model {
            aircraft,
            constants,
            symbolic,
            json,
        } => {
            let (out, value) = cli::model_command(aircraft.as_deref(), constants, symbolic)?;
            Ok((out, value, json))
        }
        Command::Charpoly {
            aircraft,
            constants,
            at,
            symbolic,
            matrix,
            var,
            json,
        } => {
            let (out, value) = cli::charpoly_command(&cli::CharpolyArgs {
                aircraft: aircraft.as_deref(),
                constants,
                symbolic,
                matrix: matrix.as_deref(),
                var: var.as_deref(),
                at: at.as_deref(),
            })?;
            Ok((out, value, json))
        }
    }
}

fn main() -> ExitCode {
    let args = Cli::parse();
    match run(args.command) {
        Ok((text, value, json)) => {
            if json {
                println!("{value}");
            } else {
                println!("{text}");
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("hensel-lab: {e}");
            ExitCode::from(cli::exit_code(&e) as u8)
        }
    }
}
