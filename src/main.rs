//! The `hensel-lab` command line: a thin layer over the library (see `hensel_lab::cli`).

use clap::{Parser, Subcommand};
use hensel_lab::cli::{self, ExpandArgs, FieldSpec};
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
