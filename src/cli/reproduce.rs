//! `hensel-lab reproduce`: every number the paper prints, recomputed, and the studies, written
//! as a report directory (with progress on stderr).

use super::OutputArgs;
use super::output::{Progress, write_stderr};
use crate::domain::FieldSpec;
use crate::encode::json::Envelope;
use crate::error::{Error, Result};
use crate::safe_write::ReportDir;
use crate::study::{reproduce, studies};
use serde_json::{Value, json};
use std::path::PathBuf;

/// The command-line arguments of `reproduce`.
#[derive(clap::Args, Clone, Debug)]
pub struct ReproduceArgs {
    /// Output directory (checked before the computation; written atomically; only a previous
    /// report is ever replaced, never a symbolic link, file or other directory).
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
    /// Smaller studies (lower orders, four rungs, a coarse root locus): for tests.
    #[arg(long, hide = true)]
    pub quick: bool,
    /// `--json`: report.json's object on stdout (see the command's description).
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The number of progress steps: the report items and the studies.
const STEPS: u64 = 9;

/// Runs `reproduce`: the report items, the studies, and the report written into `--out`
/// (`report.md`, `report.json`, the ladders' CSV and JSON, and the SVG plots when built with
/// the `plots` feature). Returns a one-line summary and, for `--json`, the object of
/// `report.json` ([`reproduce::report_json`]: every item and every study) with `"out"` (the
/// directory), `"files"` (the report's files, relative to it) and `"summary"` (the counts
/// the text line gives: items, reproduced, misprint, differs, stages, seconds).
///
/// # Errors
/// [`Error::InvalidInput`] at once (before any computation) when `--out` is not an acceptable
/// destination (see [`crate::safe_write::ReportDir::prepare`]); [`Error::Write`] when the
/// report cannot be written; failures of the computations.
pub fn reproduce_command(args: &ReproduceArgs) -> Result<(String, Value)> {
    let target = ReportDir::prepare(&args.out, reproduce::MARKER)?;
    for note in target.notes() {
        write_stderr(&format!("hensel-lab: {note}"));
    }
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
    reproduce::write_report(&target, &items, Some(&st)).map_err(Error::when_writing)?;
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
    let mut value = reproduce::report_json(&items, Some(&st));
    let mut files = vec!["report.md".to_string(), "report.json".to_string()];
    for l in &st.ladders {
        files.push(format!("ladder/{}.csv", l.stage));
        files.push(format!("ladder/{}.json", l.stage));
    }
    if let Some(plots) = value["plots"].as_array() {
        files.extend(plots.iter().filter_map(|p| p.as_str().map(str::to_string)));
    }
    value["out"] = json!(args.out.display().to_string());
    value["files"] = json!(files);
    value["summary"] = json!({
        "items": items.len(),
        "reproduced": count("reproduced"),
        "misprint": count("misprint"),
        "differs": count("differs"),
        "stages": st.ladders.len(),
        "seconds": format!("{:.3}", progress.elapsed()),
    });
    // the report spans several fields: the envelope names the exact one of the paper's data
    let value = Envelope::new("reproduce", &FieldSpec::Q).wrap(value);
    Ok((text, value))
}
