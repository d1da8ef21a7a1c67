//! The loop of a streamed record: blocks of rows, a check for a stopping signal before
//! each, and a progress bar on a terminal for long records.

use crate::error::Result;
use std::io::IsTerminal;

/// Calls `block(first, len)` for consecutive blocks of at most `block_rows` of `n` rows,
/// checking for a signal before each; a progress bar on standard error when it is a
/// terminal and the record is more than ten blocks.
pub fn in_blocks(
    n: usize,
    block_rows: usize,
    mut block: impl FnMut(usize, usize) -> Result<()>,
) -> Result<()> {
    let bar = (std::io::stderr().is_terminal() && n > 10 * block_rows)
        .then(|| indicatif::ProgressBar::new(n as u64));
    let mut k = 0;
    while k < n {
        crate::interrupt::check()?;
        let len = block_rows.min(n - k);
        block(k, len)?;
        k += len;
        if let Some(b) = &bar {
            b.inc(len as u64);
        }
    }
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    Ok(())
}
