//! `turb vehicle` (write or describe a vehicle model; its options are
//! [`turb::vehicles::VehicleModelOptions`]) and the vehicle loading shared with `turb
//! simulate` ([`turb::vehicles::VehicleChoice`]).

use crate::error::{CliError, Context, Result};
use crate::model_io::{MODEL_EXTENSIONS, check_model_memory};
use clap::Args;
use turb::lti::Matrix;
use turb::output::limits::Limits;
use turb::output::{Output, stdout_bytes};
use turb::vehicles::{LinearVehicle, Stabilization, VehicleChoice, VehicleModelOptions, modes};

/// Options of `turb vehicle`.
#[derive(Debug, Args)]
pub struct VehicleArgs {
    #[allow(missing_docs)] // flattened: documented on its own type
    #[command(flatten)]
    pub vehicle: VehicleModelOptions,
    /// Print derivatives, eigenvalues and mode names instead of the model
    #[arg(long)]
    pub describe: bool,
    /// Output file (.json or .toml); JSON on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// A vehicle from a preset name or a file path ([`VehicleChoice::parse`]).
pub fn load(spec: &str) -> Result<LinearVehicle> {
    Ok(VehicleChoice::parse(spec, None)?.load()?)
}

/// The vehicle `spec`, its order checked against the memory cap, closed-loop if asked.
pub fn prepared(
    spec: &str,
    stabilize: Option<Stabilization>,
    limits: &Limits,
) -> Result<LinearVehicle> {
    let v = load(spec)?;
    check_vehicle_memory(limits, spec, &v)?;
    close(spec, v, stabilize)
}

/// Refuses work on a vehicle whose dense algorithms (modes, mirroring, c2d) would hold more
/// than the cap.
fn check_vehicle_memory(limits: &Limits, spec: &str, v: &LinearVehicle) -> Result<()> {
    let order = v.n_states() + v.input_names().len() + turb::vehicles::GUST_NAMES.len();
    check_model_memory(limits, spec, order)
}

fn close(spec: &str, v: LinearVehicle, stabilize: Option<Stabilization>) -> Result<LinearVehicle> {
    Ok(match stabilize {
        None => v,
        Some(s) => s.apply(&v).context(|| spec.to_string())?.0,
    })
}

fn describe(v: &LinearVehicle) -> Result<String> {
    let mut s = String::new();
    let states = v.state_names();
    let table = |s: &mut String, title: &str, m: &Matrix, cols: &[String]| {
        s.push_str(&format!("{title} [{}]\n", cols.join(" ")));
        for (i, name) in states.iter().enumerate() {
            s.push_str(&format!("  {name:>6}:"));
            for j in 0..m.ncols() {
                s.push_str(&format!(" {:>11.4e}", m[(i, j)]));
            }
            s.push('\n');
        }
    };
    s.push_str(&format!("{}\nprovenance: {}\n", v.name(), v.provenance()));
    let state_cols: Vec<String> = states.iter().map(|n| n.to_string()).collect();
    table(&mut s, "A", v.a(), &state_cols);
    let inputs: Vec<String> = v.inputs().iter().map(|(n, u)| format!("{n} ({u})")).collect();
    table(&mut s, "B", v.b(), &inputs);
    let gusts: Vec<String> = turb::vehicles::GUST_NAMES.iter().map(|g| g.to_string()).collect();
    table(&mut s, "Bt", v.bt(), &gusts);
    let level = v.fidelity().map_or("unrecorded", |l| l.name());
    s.push_str(&format!("fidelity: {level} ({} states)\n", v.n_states()));
    s.push_str("modes by kind (eigenvalues in rad/s):\n");
    s.push_str(&modes_by_kind(v)?);
    Ok(s)
}

/// The modes, grouped by name in the order the names first appear.
fn modes_by_kind(v: &LinearVehicle) -> Result<String> {
    let all = modes(v)?;
    let mut names: Vec<&str> = Vec::new();
    for m in &all {
        if !names.contains(&m.name.as_str()) {
            names.push(&m.name);
        }
    }
    let mut s = String::new();
    for name in names {
        s.push_str(&format!("  {name}:\n"));
        for m in all.iter().filter(|m| m.name == name) {
            s.push_str(&format!("    {:>11.5} {:+.5}i\n", m.eigenvalue.re, m.eigenvalue.im));
        }
    }
    Ok(s)
}

/// Runs `turb vehicle`.
pub fn run(args: &VehicleArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &MODEL_EXTENSIONS, "-o")?;
    if args.describe && args.output.is_some() {
        return Err(CliError::Usage("--describe prints to standard output: drop -o".into()));
    }
    let options = &args.vehicle;
    let choice = options.choice()?;
    let spec = match &choice {
        VehicleChoice::Preset(p, _) => p.name().to_string(),
        VehicleChoice::File(f) => f.display().to_string(),
    };
    let loaded = choice.load()?;
    check_vehicle_memory(limits, &spec, &loaded)?;
    let open = options.reduced(loaded).context(|| format!("--reduce {spec}"))?;
    check_vehicle_memory(limits, &spec, &open)?;
    let v = close(&spec, open.clone(), options.stabilize)?;
    if args.describe {
        let mut text = describe(&v)?;
        if options.stabilize.is_none() {
            let closed = close(&spec, open, Some(Stabilization::Mirror))?;
            text.push_str("closed loop (--stabilize mirror):\n");
            text.push_str(&modes_by_kind(&closed)?);
        }
        return Ok(stdout_bytes(text.as_bytes())?);
    }
    match &output {
        Output::Stdout => Ok(stdout_bytes(v.to_json().as_bytes())?),
        Output::File(target) => {
            let text = if target.extension() == "toml" { v.to_toml() } else { v.to_json() };
            Ok(turb::output::write_atomic(target, text.as_bytes())?)
        }
    }
}
