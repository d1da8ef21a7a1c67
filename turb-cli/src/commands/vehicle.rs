//! `turb vehicle` (write or describe a vehicle model) and the vehicle loading shared with
//! `turb simulate`.

use crate::error::{CliError, Context, Result};
use crate::model_io::{MODEL_EXTENSIONS, check_model_memory};
use crate::output::{Output, stdout_bytes};
use clap::Args;
use turb_lti_sim::Matrix;
use turb_output::limits::Limits;
use turb_vehicles::{Fidelity, LinearVehicle, Stabilization, modes, presets};

/// Options of `turb vehicle`.
#[derive(Debug, Args)]
pub struct VehicleArgs {
    /// A preset: uh60, nasa-quad, nasa-quad-rpm, iris-plus, iris-plus-longitudinal
    #[arg(long, conflicts_with = "from")]
    pub preset: Option<String>,
    /// A vehicle file (.json or .toml)
    #[arg(long)]
    pub from: Option<String>,
    /// Model fidelity of a preset: quasi-static (9 states, default), tpp, flapping,
    /// flapping-inflow, full
    #[arg(long, value_enum, conflicts_with = "from")]
    pub fidelity: Option<Fidelity>,
    /// Write the quasi-static (9 body states) reduction of the model: of a preset at
    /// --fidelity (default full) the exact residualization, equal to the quasi-static preset;
    /// of a file the singular perturbation of its explicit model (same static derivatives)
    #[arg(long)]
    pub reduce: bool,
    /// Close the loop before writing or describing
    #[arg(long, value_enum)]
    pub stabilize: Option<Stabilization>,
    /// Print derivatives, eigenvalues and mode names instead of the model
    #[arg(long)]
    pub describe: bool,
    /// Output file (.json or .toml); JSON on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// A vehicle from a preset name or a file path.
pub fn load(spec: &str) -> Result<LinearVehicle> {
    load_at(spec, None)
}

/// A vehicle from a preset name at a fidelity level (default quasi-static) or from a file
/// (no level: a file is the model it holds); see [`turb_study::vehicles::load`].
pub fn load_at(spec: &str, fidelity: Option<Fidelity>) -> Result<LinearVehicle> {
    Ok(turb_study::vehicles::load(spec, fidelity)?)
}

/// The vehicle, its order checked against the memory cap, closed-loop if asked.
pub fn prepared(
    spec: &str,
    stabilize: Option<Stabilization>,
    limits: &Limits,
) -> Result<LinearVehicle> {
    let v = load_at(spec, None)?;
    check_vehicle_memory(limits, spec, &v)?;
    close(spec, v, stabilize)
}

/// Refuses work on a vehicle whose dense algorithms (modes, mirroring, c2d) would hold more
/// than the cap.
fn check_vehicle_memory(limits: &Limits, spec: &str, v: &LinearVehicle) -> Result<()> {
    let order = v.n_states() + v.input_names().len() + turb_vehicles::GUST_NAMES.len();
    check_model_memory(limits, spec, order)
}

fn close(spec: &str, v: LinearVehicle, stabilize: Option<Stabilization>) -> Result<LinearVehicle> {
    Ok(match stabilize {
        None => v,
        Some(s) => s.apply(&v).map_err(|e| CliError::Usage(format!("{spec}: {e}")))?.0,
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
    let gusts: Vec<String> = turb_vehicles::GUST_NAMES.iter().map(|g| g.to_string()).collect();
    table(&mut s, "Bt", v.bt(), &gusts);
    s.push_str(&format!("fidelity: {} ({} states)\n", fidelity_of(v), v.n_states()));
    s.push_str("modes by kind (eigenvalues in rad/s):\n");
    s.push_str(&modes_by_kind(v)?);
    Ok(s)
}

/// The fidelity level recorded in a model's provenance (`Fidelity: <level> (`), or
/// `unrecorded` for a model file without it.
fn fidelity_of(v: &LinearVehicle) -> String {
    v.provenance()
        .split("Fidelity: ")
        .nth(1)
        .and_then(|rest| rest.split([' ', '(']).next())
        .filter(|l| l.parse::<Fidelity>().is_ok())
        .unwrap_or("unrecorded")
        .to_string()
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

/// The quasi-static reduction asked for by `--reduce`.
fn reduced(spec: &str, args: &VehicleArgs, limits: &Limits) -> Result<LinearVehicle> {
    if args.preset.is_some() {
        let parts = presets::preset_parts(spec).ok_or_else(|| {
            CliError::Usage(format!("--reduce: {spec} has no rotor model (iris-plus-longitudinal)"))
        })?;
        let level = args.fidelity.unwrap_or(Fidelity::Full);
        return parts.and_then(|p| p.residualized(level)).context(|| format!("--reduce {spec}"));
    }
    let v = load(spec)?;
    check_vehicle_memory(limits, spec, &v)?;
    v.reduce_to_body().context(|| format!("--reduce {spec}"))
}

/// Runs `turb vehicle`.
pub fn run(args: &VehicleArgs, limits: &Limits) -> Result<()> {
    let output = Output::check(args.output.as_deref(), &MODEL_EXTENSIONS, "-o")?;
    if args.describe && args.output.is_some() {
        return Err(CliError::Usage("--describe prints to standard output: drop -o".into()));
    }
    let spec = args
        .preset
        .as_deref()
        .or(args.from.as_deref())
        .ok_or_else(|| CliError::Usage("give --preset NAME or --from FILE".into()))?;
    if args.preset.is_some() && presets::preset(spec).is_none() {
        return Err(CliError::Usage(format!(
            "unknown preset '{spec}' (uh60, nasa-quad, nasa-quad-rpm, iris-plus, iris-plus-longitudinal)"
        )));
    }
    let open =
        if args.reduce { reduced(spec, args, limits)? } else { load_at(spec, args.fidelity)? };
    check_vehicle_memory(limits, spec, &open)?;
    let v = close(spec, open.clone(), args.stabilize)?;
    if args.describe {
        let mut text = describe(&v)?;
        if args.stabilize.is_none() {
            let closed = close(spec, open, Some(Stabilization::Mirror))?;
            text.push_str("closed loop (--stabilize mirror):\n");
            text.push_str(&modes_by_kind(&closed)?);
        }
        return stdout_bytes(text.as_bytes());
    }
    match &output {
        Output::Stdout => stdout_bytes(v.to_json().as_bytes()),
        Output::File(target) => {
            let text = if target.extension() == "toml" { v.to_toml() } else { v.to_json() };
            Ok(turb_output::write_atomic(target, text.as_bytes())?)
        }
    }
}
