//! `turb spectrum`: the analytic temporal PSD of one component; its options are
//! [`turb::spectra::SpectrumOptions`].

use crate::error::{Context, Result};
use clap::Args;
use turb::names::Params;
use turb::output::limits::Limits;
use turb::output::{Output, TABLE_EXTENSIONS, Table};
use turb::spectra::SpectrumOptions;

/// Options of `turb spectrum`.
#[derive(Debug, Args)]
pub struct SpectrumArgs {
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub spectrum: SpectrumOptions,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Runs `turb spectrum`: `omega_rad_s,psd` (psd in (length/s)^2 or (rad/s)^2 per rad/s) on
/// the logarithmic grid of [`turb::spectra::ValidSpectrum::omega`].
pub fn run(args: &SpectrumArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let valid = args.spectrum.check()?;
    let n = valid.points;
    limits.check(&format!("--points {n}"), Table::text_bytes(n, 2), "2 columns as text")?;
    let omega = valid.omega();
    let psd = valid.psd(&omega)?;
    let table = Table::new(vec!["omega_rad_s".into(), "psd".into()], vec![omega, psd]);
    table
        .check_finite()
        .context(|| "spectrum: the formula overflowed; narrow --omega-min / --omega-max".into())?;
    Ok(table.write(&output)?)
}
