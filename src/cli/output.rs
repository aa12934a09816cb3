//! Everything the command line writes goes through here: the result on stdout, messages and
//! progress on stderr.
//!
//! A closed stdout pipe (`hensel-lab expand '(a+b+c)^60' | head -c 100`) is not an error: the
//! reader has all it wanted, the command ends quietly with exit code 0. Any other failure to
//! write stdout (a full disk, `>/dev/full`) is [`Error::Write`] (exit code 1). Writing to
//! stderr never fails loudly: a message that cannot be written is dropped, never a panic.

use super::{OutputArgs, exit_code};
use crate::error::{Error, Result};
use std::io::{ErrorKind, Write};
use std::path::PathBuf;

/// Writes `text` and a newline to stdout and flushes it.
///
/// # Errors
/// [`Error::Write`] naming `<stdout>` for a failed write other than a closed pipe (a closed
/// pipe is `Ok`: the reader has gone and nothing is lost that it wanted).
pub fn write_stdout(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    let written = out
        .write_all(text.as_bytes())
        .and_then(|()| out.write_all(b"\n"))
        .and_then(|()| out.flush());
    match written {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == ErrorKind::BrokenPipe => Ok(()),
        Err(source) => Err(Error::Write {
            path: PathBuf::from("<stdout>"),
            source,
        }),
    }
}

/// Writes `text` and a newline to stderr; a failure to write is ignored (there is nowhere
/// left to report it).
pub fn write_stderr(text: &str) {
    let mut err = std::io::stderr().lock();
    let _ = err
        .write_all(text.as_bytes())
        .and_then(|()| err.write_all(b"\n"))
        .and_then(|()| err.flush());
}

/// Prints a command's result — the JSON object with `--json`, else the text — or its error
/// (`hensel-lab: ...` on stderr), and returns the process exit code (see [`exit_code`]).
pub fn emit(result: Result<(String, serde_json::Value)>, output: OutputArgs) -> i32 {
    let printed = result.and_then(|(text, value)| {
        if output.json {
            write_stdout(&json_document(&value)?)
        } else {
            write_stdout(&text)
        }
    });
    match printed {
        Ok(()) => 0,
        Err(e) => {
            write_stderr(&format!("hensel-lab: {e}"));
            exit_code(&e)
        }
    }
}

/// The text of a `--json` document: the value, which must carry the envelope of schema
/// [`crate::encode::json::SCHEMA`] (built by [`crate::encode::json::Envelope::wrap`]).
///
/// # Errors
/// [`Error::Internal`] when a command returned a document without its envelope (a bug: every
/// command wraps its body).
pub fn json_document(value: &serde_json::Value) -> Result<String> {
    crate::encode::json::check_envelope(value).map_err(Error::internal)?;
    Ok(value.to_string())
}

/// Prints a command-line parse error (or `--help` / `--version`, which clap reports as
/// errors) and returns the exit code: 0 for help and version, 2 for a usage error.
pub fn emit_parse_error(e: &clap::Error) -> i32 {
    let text = e.render().to_string();
    let text = text.trim_end();
    if e.use_stderr() {
        write_stderr(text);
        super::EXIT_BAD_INPUT
    } else {
        match write_stdout(text) {
            Ok(()) => 0,
            Err(w) => {
                write_stderr(&format!("hensel-lab: {w}"));
                exit_code(&w)
            }
        }
    }
}

/// A progress reporter for long commands: a bar on stderr when stderr is a terminal, plain
/// lines (`[3/9] title (1.2 s)`) otherwise.
pub struct Progress {
    bar: Option<indicatif::ProgressBar>,
    total: u64,
    started: std::time::Instant,
}

impl Progress {
    /// A reporter for `total` steps, timed from now. A command with steps of its own shows
    /// those: the library's order-by-order reports ([`TerminalProgress`]) are switched off.
    pub fn new(total: u64) -> Self {
        use std::io::IsTerminal;
        crate::progress::clear();
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = indicatif::ProgressBar::new(total);
            if let Ok(style) = indicatif::ProgressStyle::with_template(
                "{bar:30} {pos}/{len} {elapsed_precise} {msg}",
            ) {
                bar.set_style(style);
            }
            bar
        });
        Progress {
            bar,
            total,
            started: std::time::Instant::now(),
        }
    }

    /// Step `done` (0-based) is `title`.
    pub fn step(&self, done: u64, title: &str) {
        let msg = format!("{title} ({:.1} s)", self.elapsed());
        match &self.bar {
            Some(b) => {
                b.set_position(done);
                b.set_message(msg);
            }
            None => write_stderr(&format!("[{}/{}] {msg}", done + 1, self.total)),
        }
    }

    /// Seconds since [`Progress::new`].
    pub fn elapsed(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    /// Removes the bar (if any).
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

/// The command line's [`crate::progress::ProgressSink`]: one bar on stderr for the running
/// order-by-order loop (`Hensel lift: order 37/200`), drawn only when stderr is a terminal
/// and removed before the result is printed.
pub struct TerminalProgress {
    bar: std::sync::Mutex<Option<(String, indicatif::ProgressBar)>>,
}

impl TerminalProgress {
    /// Installs a terminal reporter when stderr is a terminal; `None` (and nothing installed)
    /// otherwise, so pipes, files and tests never see a bar.
    pub fn install_if_terminal() -> Option<std::sync::Arc<TerminalProgress>> {
        use std::io::IsTerminal;
        if !std::io::stderr().is_terminal() {
            return None;
        }
        let sink = std::sync::Arc::new(TerminalProgress {
            bar: std::sync::Mutex::new(None),
        });
        crate::progress::install(sink.clone());
        Some(sink)
    }

    /// Uninstalls the reporter and removes its bar from the terminal.
    pub fn finish(&self) {
        crate::progress::clear();
        if let Ok(mut bar) = self.bar.lock()
            && let Some((_, b)) = bar.take()
        {
            b.finish_and_clear();
        }
    }
}

impl crate::progress::ProgressSink for TerminalProgress {
    fn report(&self, task: &str, done: u64, total: u64) {
        let Ok(mut slot) = self.bar.lock() else {
            return;
        };
        let same = matches!(&*slot, Some((t, _)) if t == task);
        if !same {
            if let Some((_, old)) = slot.take() {
                old.finish_and_clear();
            }
            let bar = indicatif::ProgressBar::new(total);
            if let Ok(style) = indicatif::ProgressStyle::with_template(
                "{msg} {pos}/{len} {bar:30} {elapsed_precise}",
            ) {
                bar.set_style(style);
            }
            bar.set_message(task.to_string());
            *slot = Some((task.to_string(), bar));
        }
        if let Some((_, bar)) = &*slot {
            bar.set_length(total);
            bar.set_position(done);
        }
    }
}
