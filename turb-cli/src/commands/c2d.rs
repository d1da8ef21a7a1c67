//! `turb c2d`: discretize a continuous model file; its options are
//! [`turb::lti::C2dOptions`].

use crate::error::{CliError, Context, Result};
use crate::model_io::{MODEL_EXTENSIONS, read_model, write_model};
use clap::Args;
use turb::lti::{C2dOptions, ModelFile, c2d};
use turb::output::Output;
use turb::output::limits::Limits;
use turb::output::number::number;

/// Options of `turb c2d`.
#[derive(Debug, Args)]
pub struct C2dArgs {
    /// Continuous model file (.json or .toml; `dt` null or absent)
    #[arg(long)]
    pub model: String,
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub c2d: C2dOptions,
    /// Output model file (.json or .toml); JSON on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Runs `turb c2d`.
pub fn run(args: &C2dArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &MODEL_EXTENSIONS, "-o")?;
    let file = read_model(&args.model, limits)?;
    let sys = file.to_state_space()?;
    let method = args.c2d.discretization()?;
    if sys.is_discrete() {
        return Err(CliError::Usage(format!(
            "{}: the model is already discrete (dt set)",
            args.model
        )));
    }
    let dt = args.c2d.dt;
    let d = c2d(&sys, dt, method).context(|| format!("--dt {}", number(dt)))?;
    let out = ModelFile::from_state_space(
        &d,
        Some(file.state_names_or_default()),
        Some(file.input_names_or_default()),
        Some(file.output_names_or_default()),
    )?;
    write_model(&out, &output)
}
