//! The command-line layer as library code: field specifications, input reading and the
//! output conventions every subcommand follows (`--json` prints one JSON object; numbers that
//! may exceed f64 are strings). `src/main.rs` only parses arguments and calls these.

mod expand;
mod field_spec;
mod hensel;
mod hensel_series;
mod model;
mod perturb;
mod roots;
mod series;
mod sqf;
mod study;

pub use expand::{ExpandArgs, expand};
pub use field_spec::FieldSpec;
pub use hensel::{HenselArgs, InitialFactors, hensel_command, parse_number, split_factor_list};
pub use hensel_series::{HenselSeriesArgs, hensel_series_command};
pub use model::{CONSTANT_SYMBOLS, CharpolyArgs, charpoly_command, load_aircraft, model_command};
pub use perturb::{PerturbArgs, perturb_command};
pub use roots::{RootsArgs, roots_command};
pub use series::{SeriesArgs, parse_root_value, series_command};
pub use sqf::{GcdArgs, SqfArgs, gcd_command, parse_tolerance, parse_weights, sqf_command};
pub use study::{CancellationArgs, STAGES, StudyInput, cancellation_command, problem_a_command};

use crate::error::{Error, Result};
use std::path::Path;

/// Exit code for bad input (malformed expression, unknown field, unreadable file).
pub const EXIT_BAD_INPUT: i32 = 2;
/// Exit code for a failure that is not the input's fault.
pub const EXIT_FAILURE: i32 = 1;

/// The exit code an error maps to.
pub fn exit_code(e: &Error) -> i32 {
    match e {
        Error::Parse { .. }
        | Error::InvalidInput(_)
        | Error::Io { .. }
        | Error::NotRepresentable(_)
        | Error::DivisionByZero(_) => EXIT_BAD_INPUT,
        _ => EXIT_FAILURE,
    }
}

/// Reads an input file whole, naming the file in the error.
///
/// # Errors
/// [`Error::Io`] with the path.
pub fn read_input(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// The expression text from either a positional argument or `--file`.
///
/// # Errors
/// When both or neither are given, or the file cannot be read.
pub fn expression_source(expr: Option<&str>, file: Option<&Path>) -> Result<String> {
    match (expr, file) {
        (Some(e), None) => Ok(e.to_string()),
        (None, Some(f)) => read_input(f),
        (Some(_), Some(_)) => Err(Error::invalid("give either EXPR or --file, not both")),
        (None, None) => Err(Error::invalid(
            "an expression is required (EXPR or --file F)",
        )),
    }
}
