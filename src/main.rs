//! The `hensel-lab` command line: parse, dispatch to `hensel_lab::cli::*_command`, print, exit.
//! Arguments, output and exit codes are documented in `hensel_lab::cli`.

use clap::{CommandFactory, FromArgMatches, Subcommand};
use hensel_lab::cli;
use std::process::ExitCode;

/// Exact and arbitrary-precision computer algebra at singular points.
#[derive(clap::Parser)]
#[command(name = "hensel-lab", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// The resource limits (global flags; see `hensel_lab::limits`).
    #[command(flatten)]
    limits: cli::LimitArgs,
}

#[derive(Subcommand)]
enum Command {
    /// Expand an expression into its canonical polynomial (exactly over Q, then rounded once
    /// per coefficient into the chosen field; default q, any field).
    Expand(cli::ExpandArgs),
    /// Show the aircraft model: constants (used, printed, derived) and the entries of A and b.
    Model(cli::ModelArgs),
    /// Taylor series root of F(X, u) at a simple root of F(X, u0), with convergence
    /// diagnostics (degree norms, radius estimates, nearest root collisions, a verdict).
    /// Fields: q (rational root), f64, mpfr:BITS, ball:BITS, ball-f64; default mpfr:256.
    Series(cli::SeriesArgs),
    /// The main job: recompute every number the paper prints and write report.md and
    /// report.json (paper, ours, status, explanation) into DIR.
    Reproduce(cli::ReproduceArgs),
    /// Studies: the precision ladder of a pipeline stage on any input, problem A.
    Study {
        #[command(subcommand)]
        command: cli::StudyCommand,
    },
    /// Multivariate Hensel construction: lift F(X, 0) = G1···Gr (given, or a cluster split
    /// X^m · cofactor) to F ≡ G1(k)···Gr(k) modulo the parameters' degree k + 1.
    /// Fields: q, f64, mpfr:BITS, ball:BITS, ball-f64; default mpfr:256.
    Hensel(cli::HenselArgs),
    /// Hensel series of the roots of F(X, u) at a singular point (the extended Hensel
    /// construction): F(X, 0) = X^n, or X^n as the lowest part of F(X, 0) (that cluster
    /// factor is split off first). Fields: q, f64, mpfr:BITS, complex-f64,
    /// complex-mpfr:BITS, ball:BITS, ball-f64; default mpfr:256.
    HenselSeries(cli::HenselSeriesArgs),
    /// Eigenvalue (and eigenvector) perturbation series of the aircraft matrix in the
    /// parameters left free by --at, by the corrected recurrence (4.12); --prec default 256.
    Perturb(cli::PerturbArgs),
    /// Square-free decomposition: exact (Yun over Q), or with --approx the approximate
    /// multiplicity structures (tolerance ladder) with the paper's remainder tolerance and a
    /// backward error each. Fields (--approx): q (default), f64, mpfr:BITS, ball:BITS,
    /// ball-f64.
    Sqf(cli::SqfArgs),
    /// Greatest common divisor: exact over Q, or approximate with --tol. Fields (--tol): q
    /// (default), f64, mpfr:BITS, ball:BITS, ball-f64.
    Gcd(cli::GcdArgs),
    /// Certified roots of a univariate polynomial: a disc for every root (or cluster) that
    /// provably contains it, with the number of correct digits. Fields: f64, mpfr:BITS
    /// (fixed precision); default: the precision grows until --digits are certified.
    Roots(cli::RootsArgs),
    /// Characteristic polynomial: of the aircraft, C = det(X*I - A)/X with its block factors,
    /// or of any polynomial matrix given in a file, det(x*I - A).
    Charpoly(cli::CharpolyArgs),
}

/// Runs the command once `ready` (the limits are installed and the requested precision
/// checked) is `Ok`; returns its result and where it prints.
fn run(
    command: &Command,
    ready: hensel_lab::Result<()>,
) -> (
    hensel_lab::Result<(String, serde_json::Value)>,
    cli::OutputArgs,
) {
    macro_rules! go {
        ($run:expr, $output:expr) => {
            (ready.and_then(|()| $run), $output)
        };
    }
    match command {
        Command::Expand(a) => go!(cli::expand_command(a), a.output),
        Command::Model(a) => go!(cli::model_command(a), a.output),
        Command::Series(a) => go!(cli::series_command(a), a.output),
        Command::Reproduce(a) => go!(cli::reproduce_command(a), a.output),
        Command::Study { command } => go!(cli::study_command(command), command.output()),
        Command::Hensel(a) => go!(cli::hensel_command(a), a.output),
        Command::HenselSeries(a) => go!(cli::hensel_series_command(a), a.output),
        Command::Perturb(a) => go!(cli::perturb_command(a), a.output),
        Command::Sqf(a) => go!(cli::sqf_command(a), a.output),
        Command::Gcd(a) => go!(cli::gcd_command(a), a.output),
        Command::Roots(a) => go!(cli::roots_command(a), a.output),
        Command::Charpoly(a) => go!(cli::charpoly_command(a), a.output),
    }
}

fn main() -> ExitCode {
    let parsed = Cli::command()
        .try_get_matches()
        .and_then(|m| Cli::from_arg_matches(&m).map(|args| (m, args)));
    let code = match parsed {
        Ok((matches, args)) => {
            let ready = args
                .limits
                .install()
                .and_then(|_| cli::check_requested_precision(&matches));
            let (result, output) = run(&args.command, ready);
            cli::output::emit(result, output)
        }
        Err(e) => cli::output::emit_parse_error(&e),
    };
    ExitCode::from(u8::try_from(code).unwrap_or(1))
}
