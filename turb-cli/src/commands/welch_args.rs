//! What `turb psd` and `turb coherence` share: the sampling frequency from a table's `time`
//! column, the memory check of a Welch estimate, and column lookup. Their Welch options are
//! [`turb::analysis::WelchOptions`].

use crate::error::{CliError, Result};
use turb::analysis::{WelchOptions, WelchParams, WelchSizes};
use turb::output::Table;
use turb::output::limits::{Limits, quoted};

/// Welch parameters of `options`; `fs` from the option or from the table's `time` column.
pub fn params(options: &WelchOptions, table: &Table, path: &str) -> Result<WelchParams> {
    options.params(|| {
        let t = table
            .column("time")
            .ok_or_else(|| CliError::Usage(format!("{path}: no 'time' column; give --fs")))?;
        let dt = turb::lti::lsim::uniform_step(t)
            .map_err(|e| CliError::Format { path: path.into(), message: e.to_string() })?;
        if dt == 0.0 {
            return Err(CliError::Usage(format!("{path}: one sample; give --fs")));
        }
        Ok(1.0 / dt)
    })
}

/// Refuses a Welch estimate of `sizes` whose buffers ([`WelchSizes::memory_bytes`]) and
/// output table (`table_bytes`) are above the cap, before any of them is allocated.
pub fn check_welch_memory(limits: &Limits, sizes: &WelchSizes, table_bytes: f64) -> Result<()> {
    let threads = std::thread::available_parallelism().map_or(1, |t| t.get());
    let bytes = sizes.memory_bytes(threads) + table_bytes;
    let what = format!("the Welch estimate at --nfft {} (--nperseg {})", sizes.nfft, sizes.nperseg);
    let detail = format!("FFT buffers of {threads} threads and the output table as text");
    Ok(limits.check(&what, bytes, &detail)?)
}

/// Looks up a column by name, or says which columns exist.
pub fn column<'a>(table: &'a Table, name: &str, path: &str) -> Result<&'a [f64]> {
    table.column(name).ok_or_else(|| {
        let names: Vec<String> = table.names.iter().map(|n| quoted(n)).collect();
        CliError::Usage(format!(
            "{path}: no column '{}' (columns: {})",
            quoted(name),
            names.join(", ")
        ))
    })
}
