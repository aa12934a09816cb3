//! Clean interruption: on SIGINT (Ctrl-C), SIGTERM or SIGHUP the program removes every
//! temporary file and directory it is writing and exits with the conventional code 128 +
//! the signal's number (130, 143, 129).
//!
//! A computation is abandoned at once: nothing has been written yet (outputs are written
//! only after the computation, through [`crate::safe_write`]), so nothing is left behind. A
//! write in progress is allowed to finish first (it holds the write lock, which the handler
//! takes before cleaning up; writes take well under a second), so the destination holds
//! either its old content or the complete new one, never a part, and no temporary remains.
//!
//! The handler is a thread (signal-hook's iterator: the signal itself only wakes it), so the
//! clean-up runs as ordinary code, not in a signal context.

use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
use signal_hook::iterator::Signals;
use std::sync::Once;

/// Installs the handler once per process (later calls do nothing). Without it — a library
/// user, the in-process test harness — the signals keep their default actions. If the
/// handler cannot be installed the program runs on with the default actions; a run killed
/// that way leaves temporaries that the next run removes (see [`crate::safe_write`]).
pub fn install() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let Ok(mut signals) = Signals::new([SIGINT, SIGTERM, SIGHUP]) else {
            return;
        };
        let spawned = std::thread::Builder::new()
            .name("hensel-lab-signals".into())
            .spawn(move || {
                if let Some(signal) = signals.forever().next() {
                    let name = match signal {
                        SIGINT => "SIGINT",
                        SIGTERM => "SIGTERM",
                        _ => "SIGHUP",
                    };
                    crate::safe_write::exit_after_cleanup(
                        128 + signal,
                        &format!("interrupted ({name})"),
                    );
                }
            });
        drop(spawned);
    });
}
