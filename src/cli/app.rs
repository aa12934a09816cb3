//! The whole command line as one library call: [`run`] parses an argv, runs the command,
//! prints and returns the exit code (what `src/main.rs` does); [`execute`] does the same
//! without printing, for tests and the fuzzing harness that drive the command line
//! in-process.

use super::OutputArgs;
use super::output::{emit, emit_parse_error};
use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

/// Exact and arbitrary-precision computer algebra at singular points.
#[derive(Parser, Debug)]
#[command(name = "hensel-lab", version, about, long_about = None)]
pub struct Cli {
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
    /// The resource limits (global flags; see [`crate::limits`]).
    #[command(flatten)]
    pub limits: super::LimitArgs,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Expand an expression into its canonical polynomial (exactly over Q, then rounded once
    /// per coefficient into the chosen field; default q, any field).
    Expand(super::ExpandArgs),
    /// Show the aircraft model: constants (used, printed, derived) and the entries of A and b.
    Model(super::ModelArgs),
    /// Taylor series root of F(X, u) at a simple root of F(X, u0), with convergence
    /// diagnostics (degree norms, radius estimates, nearest root collisions, a verdict).
    /// Fields: q (rational root), f64, mpfr:BITS, ball:BITS, ball-f64; default mpfr:256.
    Series(super::SeriesArgs),
    /// The main job: recompute every number the paper prints and write report.md and
    /// report.json (paper, ours, status, explanation) into DIR. With --json, stdout is
    /// report.json's object (every item, ladder and study) plus "out", "files" (the report's
    /// files) and "summary" (the counts of the text line).
    Reproduce(super::ReproduceArgs),
    /// Studies: the precision ladder of a pipeline stage on any input, problem A.
    Study {
        /// The study.
        #[command(subcommand)]
        command: super::StudyCommand,
    },
    /// Multivariate Hensel construction: lift F(X, 0) = G1···Gr (given, or a cluster split
    /// X^m · cofactor) to F ≡ G1(k)···Gr(k) modulo the parameters' degree k + 1.
    /// Fields: q, f64, mpfr:BITS, ball:BITS, ball-f64; default mpfr:256.
    Hensel(super::HenselArgs),
    /// Hensel series of the roots of F(X, u) at a singular point (the extended Hensel
    /// construction): F(X, 0) = X^n, or X^n as the lowest part of F(X, 0) (that cluster
    /// factor is split off first). Fields: q, f64, mpfr:BITS, complex-f64,
    /// complex-mpfr:BITS, ball:BITS, ball-f64; default mpfr:256.
    HenselSeries(super::HenselSeriesArgs),
    /// Hensel factors at a singular point: the Newton polynomial of each Newton-polygon edge
    /// split into coprime factors (given, or by factorisation over Q), lifted as factors F~ = C·Y_low·G1···Gr
    /// mod t^(k+1) with rational-function coefficients. Fields: q (default), f64, mpfr:BITS,
    /// complex-f64, complex-mpfr:BITS, ball:BITS, ball-f64.
    HenselFactors(super::HenselFactorsArgs),
    /// Eigenvalue (and eigenvector) perturbation series of the aircraft matrix in the
    /// parameters left free by --at, by the corrected recurrence (4.12); --prec default 256.
    Perturb(super::PerturbArgs),
    /// Square-free decomposition: exact (Yun over Q), or with --approx the approximate
    /// multiplicity structures (tolerance ladder) with the paper's remainder tolerance and a
    /// backward error each. Fields (--approx): q (default), f64, mpfr:BITS, ball:BITS,
    /// ball-f64; with --noise also complex-f64, complex-mpfr:BITS (I the imaginary unit).
    Sqf(super::SqfArgs),
    /// Exact factorisation over Q into irreducible factors with multiplicities, in any
    /// number of variables (univariate: Zassenhaus with subset or lattice recombination;
    /// multivariate: evaluation and Hensel lifting).
    Factor(super::FactorArgs),
    /// Greatest common divisor: exact over Q, or approximate with --tol. Fields (--tol): q
    /// (default), f64, mpfr:BITS, complex-f64, complex-mpfr:BITS (I the imaginary unit),
    /// ball:BITS, ball-f64.
    Gcd(super::GcdArgs),
    /// Certified roots of a univariate polynomial: a disc for every root (or cluster) that
    /// provably contains it, with the number of correct digits. Fields: f64, mpfr:BITS
    /// (fixed precision); default: the precision grows until --digits are certified.
    Roots(super::RootsArgs),
    /// Characteristic polynomial: of the aircraft, C = det(X*I - A)/X with its block factors,
    /// or of any polynomial matrix given in a file, det(x*I - A).
    Charpoly(super::CharpolyArgs),
    /// The stable region of the pilot plane (e_plus, f_plus) at fixed alpha_m0, exactly:
    /// Routh–Hurwitz conditions of each block factor of C, boundary curves isolated on the
    /// grid lines, every cell certified stable / unstable / boundary; the most stable
    /// setting with a certified spectrum, the margin at e_plus = f_plus = 0, an SVG map.
    Stability(super::StabilityArgs),
    /// Damage sweep: over the damage axes of SPEC.toml (tail area, alpha_m0, any constant),
    /// is a stabilising pilot setting within the bounds, its margin, the optimum; in
    /// parallel, into a resumable SQLite store (a rerun skips what is done), --shard I/N
    /// for job arrays; `sweep merge` joins shard stores, `sweep plot` draws the
    /// stabilisable area against damage.
    Sweep(super::SweepArgs),
}

/// Runs the command once `ready` (the limits are installed and the requested precision
/// checked) is `Ok`; returns its result and where it prints.
fn dispatch(
    command: &Command,
    ready: crate::Result<()>,
) -> (
    crate::Result<(String, serde_json::Value)>,
    super::OutputArgs,
) {
    macro_rules! go {
        ($run:expr, $output:expr) => {
            (ready.and_then(|()| $run), $output)
        };
    }
    match command {
        Command::Expand(a) => go!(super::expand_command(a), a.output),
        Command::Model(a) => go!(super::model_command(a), a.output),
        Command::Series(a) => go!(super::series_command(a), a.output),
        Command::Reproduce(a) => go!(super::reproduce_command(a), a.output),
        Command::Study { command } => go!(super::study_command(command), command.output()),
        Command::Hensel(a) => go!(super::hensel_command(a), a.output),
        Command::HenselSeries(a) => go!(super::hensel_series_command(a), a.output),
        Command::HenselFactors(a) => go!(super::hensel_factors_command(a), a.output),
        Command::Perturb(a) => go!(super::perturb_command(a), a.output),
        Command::Sqf(a) => go!(super::sqf_command(a), a.output),
        Command::Factor(a) => go!(super::factor_command(a), a.output),
        Command::Gcd(a) => go!(super::gcd_command(a), a.output),
        Command::Roots(a) => go!(super::roots_command(a), a.output),
        Command::Charpoly(a) => go!(super::charpoly_command(a), a.output),
        Command::Stability(a) => go!(super::stability_command(a), a.output),
        Command::Sweep(a) => go!(super::sweep_command(a), a.output()),
    }
}

/// What one command-line invocation produced, before printing.
#[derive(Debug)]
pub enum Outcome {
    /// The arguments parsed and the command ran: its result and the output options.
    Ran {
        /// The text and JSON of the result, or the error.
        result: crate::Result<(String, serde_json::Value)>,
        /// `--json` or not.
        output: OutputArgs,
    },
    /// The arguments did not parse (or asked for `--help` / `--version`).
    Usage(clap::Error),
}

impl Outcome {
    /// The exit code this outcome gives when printing succeeds: 0, or the code of the error
    /// (see [`super::exit_code`]); 2 for a usage error, 0 for `--help` / `--version`.
    pub fn exit_code(&self) -> i32 {
        match self {
            Outcome::Ran { result: Ok(_), .. } => 0,
            Outcome::Ran { result: Err(e), .. } => super::exit_code(e),
            Outcome::Usage(e) if e.use_stderr() => super::EXIT_BAD_INPUT,
            Outcome::Usage(_) => 0,
        }
    }
}

/// Parses `argv` (the first item is the program name) and runs the command, printing
/// nothing (progress and notes of long commands still go to stderr).
pub fn execute<I, T>(argv: I) -> Outcome
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let parsed = Cli::command()
        .try_get_matches_from(argv)
        .and_then(|m| Cli::from_arg_matches(&m).map(|args| (m, args)));
    match parsed {
        Ok((matches, args)) => {
            let ready = args
                .limits
                .install()
                .and_then(|_| super::check_requested_precision(&matches));
            let (result, output) = dispatch(&args.command, ready);
            Outcome::Ran { result, output }
        }
        Err(e) => Outcome::Usage(e),
    }
}

/// The program: installs the interruption handler ([`super::interrupt::install`]), parses
/// `argv`, runs the command, prints its result or error and returns the exit code.
pub fn run<I, T>(argv: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    super::interrupt::install();
    // a bar for long order-by-order loops, on a terminal only
    let progress = super::output::TerminalProgress::install_if_terminal();
    let outcome = execute(argv);
    if let Some(p) = progress {
        p.finish();
    }
    match outcome {
        Outcome::Ran { result, output } => emit(result, output),
        Outcome::Usage(e) => emit_parse_error(&e),
    }
}
