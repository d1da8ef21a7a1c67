//! `turb vehicle` (write or describe a vehicle model) and the vehicle loading shared with
//! `turb simulate`.

use crate::error::{CliError, Result};
use crate::limits::{MAX_SMALL_FILE_BYTES, read_text};
use crate::model_io::MODEL_EXTENSIONS;
use crate::output::{Output, stdout_bytes};
use crate::table::extension;
use clap::{Args, ValueEnum};
use turb_vehicles::{LinearVehicle, modes, presets, stabilize_mirror};

/// Stabilization choices.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum StabilizeArg {
    /// Minimum-energy feedback mirroring the right-half-plane poles
    Mirror,
}

/// Options of `turb vehicle`.
#[derive(Debug, Args)]
pub struct VehicleArgs {
    /// A preset: uh60, nasa-quad, nasa-quad-rpm, iris-plus, iris-plus-longitudinal
    #[arg(long, conflicts_with = "from")]
    pub preset: Option<String>,
    /// A vehicle file (.json or .toml)
    #[arg(long)]
    pub from: Option<String>,
    /// Close the loop before writing or describing
    #[arg(long, value_enum)]
    pub stabilize: Option<StabilizeArg>,
    /// Print derivatives, eigenvalues and mode names instead of the model
    #[arg(long)]
    pub describe: bool,
    /// Output file (.json or .toml); JSON on stdout if absent
    #[arg(short = 'o', long)]
    pub output: Option<String>,
}

/// A vehicle from a preset name or a file path.
pub fn load(spec: &str) -> Result<LinearVehicle> {
    if let Some(v) = presets::preset(spec) {
        return v.map_err(|e| CliError::Usage(format!("preset {spec}: {e}")));
    }
    let ext = extension(spec);
    if !matches!(ext.as_deref(), Some("toml" | "json")) {
        return Err(CliError::Usage(format!(
            "{spec}: not a preset (uh60, nasa-quad, nasa-quad-rpm, iris-plus, iris-plus-longitudinal) nor a .json or .toml file"
        )));
    }
    let text = read_text(spec, MAX_SMALL_FILE_BYTES, "the bound of a vehicle file")?;
    let parsed = match ext.as_deref() {
        Some("toml") => LinearVehicle::from_toml(&text),
        _ => LinearVehicle::from_json(&text),
    };
    parsed.map_err(|e| CliError::Format { path: spec.into(), message: e.to_string() })
}

/// The vehicle, closed-loop if asked.
pub fn prepared(spec: &str, stabilize: Option<StabilizeArg>) -> Result<LinearVehicle> {
    let v = load(spec)?;
    Ok(match stabilize {
        None => v,
        Some(StabilizeArg::Mirror) => {
            stabilize_mirror(&v).map_err(|e| CliError::Usage(format!("{spec}: {e}")))?.1
        }
    })
}

fn describe(v: &LinearVehicle) -> Result<String> {
    let mut s = String::new();
    let table = |s: &mut String, title: &str, m: &[Vec<f64>], cols: &[String]| {
        s.push_str(&format!("{title} [{}]\n", cols.join(" ")));
        for (name, row) in v.state_names.iter().zip(m) {
            s.push_str(&format!("  {name:>6}:"));
            for x in row {
                s.push_str(&format!(" {x:>11.4e}"));
            }
            s.push('\n');
        }
    };
    s.push_str(&format!("{}\nprovenance: {}\n", v.name, v.provenance));
    table(&mut s, "A", &v.a, &v.state_names);
    let inputs: Vec<String> =
        v.input_names.iter().zip(&v.input_units).map(|(n, u)| format!("{n} ({u})")).collect();
    table(&mut s, "B", &v.b, &inputs);
    let gusts: Vec<String> = turb_vehicles::GUST_NAMES.iter().map(|g| g.to_string()).collect();
    table(&mut s, "Bt", &v.bt, &gusts);
    s.push_str("eigenvalues (rad/s):\n");
    for m in modes(v).map_err(|e| CliError::Usage(e.to_string()))? {
        s.push_str(&format!("  {:>10.5} {:+.5}i  {}\n", m.eigenvalue.re, m.eigenvalue.im, m.name));
    }
    Ok(s)
}

/// Runs `turb vehicle`.
pub fn run(args: &VehicleArgs) -> Result<()> {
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
    let v = prepared(spec, args.stabilize)?;
    if args.describe {
        let mut text = describe(&v)?;
        if args.stabilize.is_none() {
            let closed = prepared(spec, Some(StabilizeArg::Mirror))?;
            text.push_str("closed loop (--stabilize mirror):\n");
            for m in modes(&closed).map_err(|e| CliError::Usage(e.to_string()))? {
                text.push_str(&format!(
                    "  {:>10.5} {:+.5}i  {}\n",
                    m.eigenvalue.re, m.eigenvalue.im, m.name
                ));
            }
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
