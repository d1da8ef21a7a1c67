//! SIGINT and SIGTERM: the first asks the command to stop, and it ends at the next block
//! (a few milliseconds of work) with its outputs untouched: a streamed file's temporary is
//! removed, a study's staging folder deleted, nothing renamed into place; exit status 130.
//! A second signal while the first is being handled ends the process at once (exit 130; the
//! next run removes what it left).

use crate::error::{CliError, Result};
use std::sync::Arc;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};

static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();

/// Exit status of a command ended by a signal (128 + SIGINT).
pub const EXIT_INTERRUPTED: i32 = 130;

/// Installs the handlers (once; later calls do nothing).
pub fn install() {
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        for signal in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
            // Registered first, so it sees the flag as it was: a second signal exits.
            let _ = signal_hook::flag::register_conditional_shutdown(
                signal,
                EXIT_INTERRUPTED,
                Arc::clone(&flag),
            );
            let _ = signal_hook::flag::register(signal, Arc::clone(&flag));
        }
        flag
    });
}

/// Whether a signal asked the command to stop.
pub fn requested() -> bool {
    FLAG.get().is_some_and(|f| f.load(Ordering::Relaxed))
}

/// `Err(Interrupted)` if a signal asked the command to stop.
pub fn check() -> Result<()> {
    if requested() { Err(CliError::Interrupted) } else { Ok(()) }
}
