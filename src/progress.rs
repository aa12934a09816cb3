//! Progress of long computations: the library reports, a front end shows.
//!
//! The order-by-order loops (Hensel lifts, eigen-perturbation series, Hensel series, Taylor
//! roots by Newton steps) call [`report`] once per order. Nothing is shown unless a front end
//! has installed a [`ProgressSink`] with [`install`]: the command line installs one that
//! draws a bar on stderr when stderr is a terminal (`cli::output::TerminalProgress`), so a
//! long computation shows how far it is, and a library user or a test sees nothing. With no
//! sink a report is one relaxed atomic load.
//!
//! ```
//! use hensel_lab::progress::{self, ProgressSink};
//! use std::sync::{Arc, Mutex};
//! struct Record(Mutex<Vec<(String, u64, u64)>>);
//! impl ProgressSink for Record {
//!     fn report(&self, task: &str, done: u64, total: u64) {
//!         self.0.lock().unwrap().push((task.to_string(), done, total));
//!     }
//! }
//! let sink = Arc::new(Record(Mutex::new(Vec::new())));
//! progress::install(sink.clone());
//! progress::report("a lift", 1, 3);
//! progress::clear();
//! progress::report("not seen", 2, 3);
//! assert_eq!(*sink.0.lock().unwrap(), vec![("a lift".to_string(), 1, 3)]);
//! ```

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, RwLock};

/// Where progress reports go.
pub trait ProgressSink: Send + Sync {
    /// Task `task` has finished `done` of its `total` steps (`done == total` at the end).
    fn report(&self, task: &str, done: u64, total: u64);
}

static INSTALLED: AtomicBool = AtomicBool::new(false);
static SINK: RwLock<Option<Arc<dyn ProgressSink>>> = RwLock::new(None);

/// Sends every later [`report`] of this process to `sink` (replacing a previous one).
pub fn install(sink: Arc<dyn ProgressSink>) {
    if let Ok(mut s) = SINK.write() {
        *s = Some(sink);
        INSTALLED.store(true, Ordering::Release);
    }
}

/// Removes the installed sink: later reports are dropped.
pub fn clear() {
    if let Ok(mut s) = SINK.write() {
        *s = None;
        INSTALLED.store(false, Ordering::Release);
    }
}

/// Reports that `task` has finished `done` of `total` steps to the installed sink, if any.
pub fn report(task: &str, done: u64, total: u64) {
    if !INSTALLED.load(Ordering::Acquire) {
        return;
    }
    let sink = SINK.read().ok().and_then(|s| s.clone());
    if let Some(sink) = sink {
        sink.report(task, done, total);
    }
}
