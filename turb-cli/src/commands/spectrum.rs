//! `turb spectrum`: the analytic temporal PSD of one component.

use super::turbulence_args::TurbulenceArgs;
use crate::error::{CliError, Context, Result};
use crate::output::TableOutput;
use crate::output::{Output, TABLE_EXTENSIONS};
use clap::Args;
use turb_output::Table;
use turb_output::limits::Limits;
use turb_spectra::{Component, Spectra};

/// Options of `turb spectrum`.
#[derive(Debug, Args)]
pub struct SpectrumArgs {
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub turbulence: TurbulenceArgs,
    /// Component: u, v, w (length/s), p, q, r (rad/s)
    #[arg(long, value_enum)]
    pub component: Component,
    /// Lowest frequency, rad/s
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
    pub omega_min: f64,
    /// Highest frequency, rad/s
    #[arg(long, default_value_t = 100.0, allow_hyphen_values = true)]
    pub omega_max: f64,
    /// Number of logarithmically spaced frequencies
    #[arg(long, default_value_t = 200, allow_hyphen_values = true)]
    pub points: usize,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Runs `turb spectrum`: `omega_rad_s,psd` (psd in (length/s)^2 or (rad/s)^2 per rad/s) on
/// a logarithmic grid `omega_i = exp(ln lo + i (ln hi - ln lo) / (n - 1))` (in logarithms,
/// so that `hi / lo` cannot overflow).
pub fn run(args: &SpectrumArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let params = args.turbulence.params()?;
    let (lo, hi, n) = (args.omega_min, args.omega_max, args.points);
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo) {
        return Err(CliError::Usage(format!(
            "need 0 < --omega-min < --omega-max, both finite, got {lo} and {hi}"
        )));
    }
    if n < 2 {
        return Err(CliError::Usage(format!("--points must be >= 2, got {n}")));
    }
    limits.check(&format!("--points {n}"), Table::text_bytes(n, 2), "2 columns as text")?;
    let c = args.component;
    let s = Spectra::new(args.turbulence.model, params);
    let (llo, lhi) = (lo.ln(), hi.ln());
    let omega: Vec<f64> = (0..n)
        .map(
            |i| if i + 1 == n { hi } else { (llo + (lhi - llo) * i as f64 / (n - 1) as f64).exp() },
        )
        .collect();
    let psd = omega
        .iter()
        .map(|&w| s.temporal(c, w, args.turbulence.airspeed))
        .collect::<std::result::Result<Vec<f64>, _>>()?;
    let table = Table::new(vec!["omega_rad_s".into(), "psd".into()], vec![omega, psd]);
    table
        .check_finite()
        .context(|| "spectrum: the formula overflowed; narrow --omega-min / --omega-max".into())?;
    table.write(&output)
}
