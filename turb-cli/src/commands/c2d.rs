//! `turb c2d`: discretize a continuous model file.

use crate::error::{CliError, Context, Result};
use crate::model_io::{MODEL_EXTENSIONS, read_model, write_model};
use crate::output::Output;
use clap::Args;
use turb_lti_sim::{Discretization, ModelFile, c2d};
use turb_output::limits::Limits;
use turb_output::number::number;

/// Options of `turb c2d`.
#[derive(Debug, Args)]
pub struct C2dArgs {
    /// Continuous model file (.json or .toml; `dt` null or absent)
    #[arg(long)]
    pub model: String,
    /// Sample time in seconds
    #[arg(long)]
    pub dt: f64,
    /// Discretization method: zero-order hold, first-order (triangle) hold, or the bilinear
    /// transform (see --prewarp)
    #[arg(long, value_enum, default_value = "zoh")]
    pub method: Discretization,
    /// Tustin prewarp frequency in rad/s
    #[arg(long)]
    pub prewarp: Option<f64>,
    /// Output model file (.json or .toml); JSON on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Runs `turb c2d`.
pub fn run(args: &C2dArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &MODEL_EXTENSIONS, "-o")?;
    let file = read_model(&args.model, limits)?;
    let sys = file.to_state_space()?;
    let method = match args.method {
        Discretization::Tustin { .. } => Discretization::Tustin { prewarp_rad_s: args.prewarp },
        _ if args.prewarp.is_some() => {
            return Err(CliError::Usage("--prewarp applies to --method tustin only".into()));
        }
        other => other,
    };
    if sys.is_discrete() {
        return Err(CliError::Usage(format!(
            "{}: the model is already discrete (dt set)",
            args.model
        )));
    }
    let d = c2d(&sys, args.dt, method).context(|| format!("--dt {}", number(args.dt)))?;
    let out = ModelFile::from_state_space(
        &d,
        Some(file.state_names_or_default()),
        Some(file.input_names_or_default()),
        Some(file.output_names_or_default()),
    )?;
    write_model(&out, &output)
}
