//! `turb simulate`: the response of a (stabilized) vehicle to a gust CSV.

use super::lsim::Simulation;
use super::vehicle::prepared;
use super::welch_args::column;
use crate::error::{CliError, Result};
use clap::Args;
use turb::lti::Interpolation;
use turb::output::limits::Limits;
use turb::output::{Output, TABLE_EXTENSIONS, Table};
use turb::vehicles::Stabilization;

/// Options of `turb simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Vehicle: a preset (turb vehicle --preset lists them) or a .json/.toml file
    #[arg(long)]
    pub vehicle: String,
    /// Gust CSV with columns time,u,v,w,p,q,r (ft/s, rad/s), e.g. from `turb gust`
    #[arg(long)]
    pub gusts: String,
    /// Close the loop first (the bare airframes are unstable)
    #[arg(long, value_enum)]
    pub stabilize: Option<Stabilization>,
    /// Gust interpolation between samples
    #[arg(long, value_enum, default_value = "foh")]
    pub interp: Interpolation,
    /// Output file (.csv, .npy, .json); CSV on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// Runs `turb simulate`: `time` then the vehicle outputs (u v w p q r for the presets).
pub fn run(args: &SimulateArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &TABLE_EXTENSIONS, "-o")?;
    let v = prepared(&args.vehicle, args.stabilize, limits)?;
    let table = Table::read_csv(&args.gusts, limits)?;
    let time = table
        .column("time")
        .ok_or_else(|| CliError::Usage(format!("{}: no 'time' column", args.gusts)))?
        .to_vec();
    let cols: Vec<&[f64]> = ["u", "v", "w", "p", "q", "r"]
        .iter()
        .map(|c| column(&table, c, &args.gusts))
        .collect::<Result<_>>()?;
    let sys = v.gust_system().map_err(|e| CliError::Usage(e.to_string()))?;
    let interp = args.interp;
    let mut names = vec!["time".to_string()];
    names.extend(v.output_names().into_iter().map(String::from));
    let sim = Simulation { sys: &sys, time: &time, inputs: &cols, x0: None, interp };
    sim.write(&names, &output, limits)
}
