//! `hensel-lab reproduce`: every number the paper prints, recomputed, and the studies, written
//! as a report directory (with progress on stderr).

use super::OutputArgs;
use super::output::Progress;
use crate::domain::FieldSpec;
use crate::encode::json::Envelope;
use crate::error::{Error, Result};
use crate::study::{reproduce, studies};
use serde_json::{Value, json};
use std::path::PathBuf;

/// The command-line arguments of `reproduce`.
#[derive(clap::Args, Clone, Debug)]
pub struct ReproduceArgs {
    /// Output directory (replaced atomically; only a previous report is ever replaced).
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
    /// Smaller studies (lower orders, four rungs, a coarse root locus): for tests.
    #[arg(long, hide = true)]
    pub quick: bool,
    /// `--json` (the report's items).
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The number of progress steps: the report items and the studies.
const STEPS: u64 = 9;

/// Runs `reproduce`: the report items, the studies, and the report written into `--out`
/// (`report.md`, `report.json`, the ladders' CSV and JSON, and the SVG plots when built with
/// the `plots` feature). Returns a one-line summary and `{"items", "out"}`.
///
/// # Errors
/// [`Error::InvalidInput`] when `--out` exists and is not a previous report;
/// [`Error::Write`] when the report cannot be written; failures of the computations.
pub fn reproduce_command(args: &ReproduceArgs) -> Result<(String, Value)> {
    let progress = Progress::new(STEPS);
    let items =
        reproduce::reproduce_items(&mut |step, _, title| progress.step(step as u64 - 1, title))?;
    let opts = if args.quick {
        studies::StudyOptions::quick()
    } else {
        studies::StudyOptions::default()
    };
    let st = studies::run_studies(&opts, &mut |step, _, title| {
        progress.step(3 + step as u64, title)
    })?;
    progress.finish();
    reproduce::write_report(&args.out, &items, Some(&st)).map_err(Error::when_writing)?;
    let count = |s: &str| items.iter().filter(|i| i.status == s).count();
    let plots = if cfg!(feature = "plots") {
        ""
    } else {
        "; no SVG plots (built without the `plots` feature)"
    };
    let text = format!(
        "{} items: {} reproduced, {} misprint, {} differs; precision ladders of {} stages, problems A and B, root locus; report in {}/report.md and report.json{plots} ({:.1} s)",
        items.len(),
        count("reproduced"),
        count("misprint"),
        count("differs"),
        st.ladders.len(),
        args.out.display(),
        progress.elapsed()
    );
    // the report spans several fields: the envelope names the exact one of the paper's data
    let value = Envelope::new("reproduce", &FieldSpec::Q)
        .wrap(json!({"items": items, "out": args.out.display().to_string()}));
    Ok((text, value))
}
