//! The `hensel-lab` command line: everything is `hensel_lab::cli::run` (arguments, output and
//! exit codes are documented in `hensel_lab::cli`).

use std::process::ExitCode;

fn main() -> ExitCode {
    let code = hensel_lab::cli::run(std::env::args_os());
    ExitCode::from(u8::try_from(code).unwrap_or(1))
}
