//! The argument groups the subcommands share, declared once and flattened into every
//! command's `*Args`: one spelling, one parser and one help text per concept.
//!
//! * [`OutputArgs`] — `--json`;
//! * [`PrecisionArgs`] — `--prec BITS`;
//! * [`FieldArgs`] — `--field FIELD` (with `--prec BITS` as the shorthand for `mpfr:BITS`);
//! * [`PolySourceArgs`] — the positional `EXPR` or `--file F`, `-` reading stdin for either;
//! * [`AircraftArgs`] — `--aircraft [FILE]` (no FILE: the paper's aircraft, embedded) and
//!   `--constants paper|derived`.

use super::read_input;
use crate::domain::{FieldSpec, MpfrField, RationalField, parse_rational};
use crate::error::{Error, Result};
use crate::model::{Aircraft, ConstantSet, build_model, model_charpoly};
use crate::poly::MultiPoly;
use rug::Rational;
use std::path::{Path, PathBuf};

/// `--json`.
#[derive(clap::Args, Clone, Copy, Debug, Default)]
pub struct OutputArgs {
    /// Print one JSON object on stdout instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `--prec BITS`.
#[derive(clap::Args, Clone, Copy, Debug, Default)]
pub struct PrecisionArgs {
    /// Working precision in bits (MPFR, at least 2); where --field applies, the shorthand for
    /// --field mpfr:BITS. The command's description gives its default.
    #[arg(long, value_name = "BITS", value_parser = parse_bits)]
    pub prec: Option<u32>,
}

/// `--field FIELD` and its shorthand `--prec BITS`.
#[derive(clap::Args, Clone, Copy, Debug, Default)]
pub struct FieldArgs {
    /// The field to compute in: q, q-num, f64, mpfr:BITS, complex-f64, complex-mpfr:BITS,
    /// ball:BITS or ball-f64. The command's description says which it accepts and its default.
    #[arg(long, value_name = "FIELD", value_parser = parse_field, conflicts_with = "prec")]
    pub field: Option<FieldSpec>,
    /// `--prec BITS`.
    #[command(flatten)]
    pub precision: PrecisionArgs,
}

impl FieldArgs {
    /// The field asked for: `--field`, else `mpfr:BITS` for `--prec BITS`, else `None`.
    pub fn given(&self) -> Option<FieldSpec> {
        self.field
            .or_else(|| self.precision.prec.map(FieldSpec::Mpfr))
    }

    /// The field asked for, or `default` when neither `--field` nor `--prec` is given.
    pub fn field_or(&self, default: FieldSpec) -> FieldSpec {
        self.given().unwrap_or(default)
    }
}

/// The polynomial (or expression) input: the positional `EXPR` or `--file F`.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct PolySourceArgs {
    /// The polynomial, e.g. "X^2 - 2*X + 1 - u" ("-": read it from stdin).
    #[arg(value_name = "EXPR")]
    pub expr: Option<String>,
    /// Read the polynomial from file F instead ("-": stdin).
    #[arg(long, value_name = "F", conflicts_with = "expr")]
    pub file: Option<PathBuf>,
}

impl PolySourceArgs {
    /// True when EXPR or `--file` is given.
    pub fn is_given(&self) -> bool {
        self.expr.is_some() || self.file.is_some()
    }

    /// The input text: EXPR itself, or the file's (`-`, in either place, reads stdin).
    ///
    /// # Errors
    /// [`Error::InvalidInput`] when both or neither are given; [`Error::Io`] naming the file
    /// (or `<stdin>`) that cannot be read.
    pub fn read(&self) -> Result<String> {
        match (self.expr.as_deref(), self.file.as_deref()) {
            (Some("-"), None) => read_input(Path::new("-")),
            (Some(e), None) => Ok(e.to_string()),
            (None, Some(f)) => read_input(f),
            (Some(_), Some(_)) => Err(Error::invalid("give either EXPR or --file, not both")),
            (None, None) => Err(Error::invalid(
                "an expression is required (EXPR, --file F, or - for stdin)",
            )),
        }
    }
}

/// The aircraft input: `--aircraft [FILE]` and `--constants paper|derived`.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct AircraftArgs {
    /// Use an aircraft (TOML file FILE; without FILE the paper's aircraft, embedded).
    #[arg(long, value_name = "FILE", num_args = 0..=1)]
    pub aircraft: Option<Option<PathBuf>>,
    /// Which constants drive the aircraft's matrix: paper (the printed ones, the default) or
    /// derived (from the physical data).
    #[arg(long, value_name = "SET", value_parser = parse_constant_set)]
    pub constants: Option<ConstantSet>,
}

impl AircraftArgs {
    /// True when `--aircraft` is given (with or without FILE).
    pub fn is_given(&self) -> bool {
        self.aircraft.is_some()
    }

    /// The constant set (default: the paper's).
    pub fn constant_set(&self) -> ConstantSet {
        self.constants.unwrap_or(ConstantSet::Paper)
    }

    /// The aircraft file named by `--aircraft FILE` (`None`: the paper's).
    pub fn file(&self) -> Option<&Path> {
        self.aircraft.as_ref().and_then(|f| f.as_deref())
    }

    /// Loads the aircraft: the file, or the embedded paper aircraft.
    ///
    /// # Errors
    /// When the file cannot be read or is malformed (the error names the file and field).
    pub fn load(&self) -> Result<Aircraft> {
        super::load_aircraft(self.file())
    }
}

/// The polynomial of a command that takes EXPR, `--file F` or the aircraft's
/// `C = det(X·I − A)/X` (`--aircraft [FILE]`): exactly one of them.
///
/// # Errors
/// [`Error::InvalidInput`] for none or several sources, or `--constants` without
/// `--aircraft`; reading and parse errors of the source.
pub fn poly_or_aircraft(
    source: &PolySourceArgs,
    aircraft: &AircraftArgs,
) -> Result<MultiPoly<RationalField>> {
    match (source.is_given(), aircraft.is_given()) {
        (true, true) => Err(Error::invalid(
            "give the polynomial as EXPR, --file F or --aircraft [FILE], only one of them",
        )),
        (false, false) => Err(Error::invalid(
            "a polynomial is required: EXPR, --file F (- for stdin) or --aircraft [FILE]",
        )),
        (false, true) => {
            let model = build_model(&aircraft.load()?, aircraft.constant_set(), false)?;
            Ok(model_charpoly(&model)?.c)
        }
        (true, false) => {
            if aircraft.constants.is_some() {
                return Err(Error::invalid("--constants needs --aircraft"));
            }
            crate::poly::parse_exact(&source.read()?)
        }
    }
}

/// The clap parser of `--field`.
fn parse_field(s: &str) -> std::result::Result<FieldSpec, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

/// The clap parser of a coefficient threshold (`--drop-below T`): an exact number ≥ 0 in the
/// grammar of [`crate::domain::parse_rational`] (`1e-10`, `1/1000`, `1e-400`: no f64 on the
/// way, so a threshold below the f64 range is kept). NaN, infinities and negative numbers
/// are refused (a NaN threshold would drop nothing and an infinite one everything, both
/// silently). clap names the option in the message.
///
/// ```
/// use hensel_lab::cli::args::parse_threshold;
/// assert_eq!(parse_threshold("1/1000").unwrap(), rug::Rational::from((1, 1000)));
/// assert!(parse_threshold("nan").is_err() && parse_threshold("-1").is_err());
/// ```
///
/// # Errors
/// The text is not a number, or a negative one.
pub fn parse_threshold(s: &str) -> std::result::Result<Rational, String> {
    let t = parse_rational(s).map_err(|m| format!("'{s}' is not a number: {m}"))?;
    if t < 0 {
        return Err(format!("'{s}': the threshold must be a number >= 0"));
    }
    Ok(t)
}

/// The clap parser of `--constants`.
fn parse_constant_set(s: &str) -> std::result::Result<ConstantSet, String> {
    s.parse().map_err(|e: Error| e.to_string())
}

/// The clap parser of `--prec`: a whole number of bits MPFR accepts.
fn parse_bits(s: &str) -> std::result::Result<u32, String> {
    let bits: u32 = s
        .parse()
        .map_err(|_| format!("'{s}' is not a whole number of bits"))?;
    MpfrField::try_new(bits).map_err(|e| e.to_string())?;
    Ok(bits)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(clap::Parser)]
    struct Probe {
        #[command(flatten)]
        field: FieldArgs,
        #[command(flatten)]
        source: PolySourceArgs,
        #[command(flatten)]
        aircraft: AircraftArgs,
    }

    fn probe(args: &[&str]) -> std::result::Result<Probe, clap::Error> {
        Probe::try_parse_from(std::iter::once("probe").chain(args.iter().copied()))
    }

    #[test]
    fn prec_is_the_mpfr_shorthand_and_conflicts_with_field() {
        assert_eq!(
            probe(&["--prec", "100"]).unwrap().field.given(),
            Some(FieldSpec::Mpfr(100))
        );
        assert_eq!(
            probe(&["--field", "ball-f64"]).unwrap().field.given(),
            Some(FieldSpec::BallF64)
        );
        assert_eq!(
            probe(&[]).unwrap().field.field_or(FieldSpec::Q),
            FieldSpec::Q
        );
        assert!(probe(&["--prec", "100", "--field", "f64"]).is_err());
        assert!(probe(&["--prec", "1"]).is_err());
        assert!(probe(&["--prec", "x"]).is_err());
        assert!(probe(&["--field", "mpfr"]).is_err());
    }

    #[test]
    fn aircraft_with_and_without_file() {
        let p = probe(&["--aircraft"]).unwrap();
        assert!(p.aircraft.is_given() && p.aircraft.file().is_none());
        let p = probe(&["--aircraft", "a.toml", "--constants", "derived"]).unwrap();
        assert_eq!(p.aircraft.file(), Some(Path::new("a.toml")));
        assert_eq!(p.aircraft.constant_set(), ConstantSet::Derived);
        let p = probe(&[]).unwrap();
        assert!(!p.aircraft.is_given());
        assert_eq!(p.aircraft.constant_set(), ConstantSet::Paper);
    }

    #[test]
    fn one_polynomial_source() {
        let p = probe(&["x^2 - 1"]).unwrap();
        assert_eq!(p.source.read().unwrap(), "x^2 - 1");
        assert!(probe(&["x", "--file", "f.txt"]).is_err());
        let none = probe(&[]).unwrap();
        assert!(matches!(
            poly_or_aircraft(&none.source, &none.aircraft),
            Err(Error::InvalidInput(_))
        ));
        let both = probe(&["x", "--aircraft"]).unwrap();
        assert!(matches!(
            poly_or_aircraft(&both.source, &both.aircraft),
            Err(Error::InvalidInput(_))
        ));
        let constants = probe(&["x", "--constants", "paper"]).unwrap();
        assert!(matches!(
            poly_or_aircraft(&constants.source, &constants.aircraft),
            Err(Error::InvalidInput(_))
        ));
        let exact = probe(&["(x - 1)*(x + 1)"]).unwrap();
        assert_eq!(
            poly_or_aircraft(&exact.source, &exact.aircraft)
                .unwrap()
                .to_string(),
            "x^2 - 1"
        );
    }
}
