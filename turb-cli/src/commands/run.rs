//! `turb run SCENARIO.toml`: a whole study from a scenario file.

use crate::error::{CliError, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::path::{Path, PathBuf};
use turb::output::limits::Limits;

/// Options of `turb run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The scenario file (TOML; schema in scenarios/README.md)
    pub scenario: String,
    /// Output folder [default: results/NAME, NAME the scenario name]
    #[arg(short = 'o', long)]
    pub out: Option<String>,
    /// A quick look: every duration capped at this many seconds, one realization per study point
    #[arg(long, allow_hyphen_values = true)]
    pub quick: Option<f64>,
}

/// Runs `turb run`: writes series, spectra, models, figures and `summary.json` to the output
/// folder, which is checked and locked before any work and replaced whole, atomically, once
/// the whole study has run (see [`turb::study::run_to_folder`]); a spinner names the stage on
/// a terminal, nothing is printed otherwise.
pub fn run(args: &RunArgs, limits: &Limits) -> Result<()> {
    if let Some(q) = args.quick
        && !(q.is_finite() && q > 0.0)
    {
        return Err(CliError::Usage(format!("--quick must be finite and > 0, got {q}")));
    }
    let plan = turb::study::plan_file(&args.scenario, args.quick, limits)?;
    let file = Path::new(&args.scenario);
    let name = plan.scenario().scenario.name.clone();
    let out = args.out.as_ref().map_or_else(|| PathBuf::from("results").join(&name), PathBuf::from);
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{spinner} {prefix}: {msg} [{elapsed}]").expect("template"),
    );
    bar.set_prefix(name);
    let stop = turb::study::Stop(&crate::interrupt::requested);
    let report = turb::study::run_to_folder_until(
        &plan,
        file,
        &out,
        &mut |stage| bar.set_message(stage.to_string()),
        stop,
    );
    bar.finish_and_clear();
    report.map(|_| ()).map_err(CliError::from)
}
