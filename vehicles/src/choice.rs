//! Which vehicle a front end asks for: a [`Preset`] at a fidelity level, or a model file.
//! The one parser of a vehicle spec (`--vehicle`, `--preset`/`--from`, a scenario's
//! `preset`/`file`, Python's `turb.vehicle(spec, fidelity)`), and its loading.

use crate::error::{Result, VehicleError};
use crate::fidelity::Fidelity;
use crate::model::LinearVehicle;
use crate::presets::Preset;
use std::path::{Path, PathBuf};
use turb_output::limits::{MAX_SMALL_FILE_BYTES, read_text};

/// A preset at a fidelity level, or a `.json` / `.toml` model file (a file is the model it
/// holds: no level).
#[derive(Debug, Clone, PartialEq)]
pub enum VehicleChoice {
    /// A preset built at a level.
    Preset(Preset, Fidelity),
    /// A model file.
    File(PathBuf),
}

impl VehicleChoice {
    /// `spec` as a preset name (at `fidelity`, default quasi-static) or the path of a
    /// `.json` / `.toml` model file; a level with a file, or a spec that is neither, is an
    /// error naming the presets.
    pub fn parse(spec: &str, fidelity: Option<Fidelity>) -> Result<Self> {
        if let Ok(p) = spec.parse::<Preset>() {
            return Ok(VehicleChoice::Preset(p, fidelity.unwrap_or_default()));
        }
        if fidelity.is_some() {
            return Err(VehicleError::Parse(format!(
                "{spec}: a fidelity level applies to presets ({}), not to model files",
                Preset::NAMES.join(", ")
            )));
        }
        let ext = Path::new(spec).extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
        if !matches!(ext.as_deref(), Some("toml" | "json")) {
            return Err(VehicleError::Parse(format!(
                "{spec}: not a preset ({}) nor a .json or .toml file",
                Preset::NAMES.join(", ")
            )));
        }
        Ok(VehicleChoice::File(PathBuf::from(spec)))
    }

    /// The model: the preset built at its level, or the file read (through
    /// [`MAX_SMALL_FILE_BYTES`], a regular file only) and checked.
    pub fn load(&self) -> Result<LinearVehicle> {
        match self {
            VehicleChoice::Preset(p, level) => p.at(*level),
            VehicleChoice::File(path) => load_file(path),
        }
    }
}

#[cfg(feature = "serde")]
fn load_file(path: &Path) -> Result<LinearVehicle> {
    let name = path.to_string_lossy();
    let text =
        read_text(&name, MAX_SMALL_FILE_BYTES, "the bound of a vehicle file").map_err(|e| {
            let io = matches!(
                e,
                turb_output::OutputError::Io { .. } | turb_output::OutputError::Refused { .. }
            );
            VehicleError::File { message: e.to_string(), io }
        })?;
    let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
    let parsed = match ext.as_deref() {
        Some("toml") => LinearVehicle::from_toml(&text),
        _ => LinearVehicle::from_json(&text),
    };
    parsed.map_err(|e| VehicleError::File { message: format!("{name}: {e}"), io: false })
}

#[cfg(not(feature = "serde"))]
fn load_file(path: &Path) -> Result<LinearVehicle> {
    let _ = (read_text, MAX_SMALL_FILE_BYTES);
    Err(VehicleError::Parse(format!(
        "{}: reading model files needs the feature serde of turb-vehicles",
        path.display()
    )))
}

/// The options of `turb vehicle`: a preset at a level or a model file, its quasi-static
/// reduction if asked, and the loop closure.
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct VehicleModelOptions {
    /// A preset vehicle
    #[cfg_attr(feature = "clap", arg(long, value_enum, conflicts_with = "from"))]
    pub preset: Option<Preset>,
    /// A vehicle file (.json or .toml)
    #[cfg_attr(feature = "clap", arg(long))]
    pub from: Option<String>,
    /// Model fidelity of a preset: quasi-static (9 states, default), tpp, flapping,
    /// flapping-inflow, full
    #[cfg_attr(feature = "clap", arg(long, value_enum, conflicts_with = "from"))]
    pub fidelity: Option<Fidelity>,
    /// Write the quasi-static (9 body states) reduction of the model: of a preset at
    /// --fidelity (default full) the exact residualization, equal to the quasi-static preset;
    /// of a file the singular perturbation of its explicit model (same static derivatives)
    #[cfg_attr(feature = "clap", arg(long))]
    pub reduce: bool,
    /// Close the loop before writing or describing
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub stabilize: Option<crate::stabilize::Stabilization>,
}

impl VehicleModelOptions {
    /// The vehicle asked for: the preset (at [`VehicleModelOptions::fidelity`]) or the file.
    pub fn choice(&self) -> Result<VehicleChoice> {
        match (&self.preset, &self.from) {
            (Some(p), None) => Ok(VehicleChoice::Preset(*p, self.fidelity.unwrap_or_default())),
            (None, Some(f)) => VehicleChoice::parse(f, self.fidelity),
            _ => Err(VehicleError::Parse("give a preset or a vehicle file, one of them".into())),
        }
    }

    /// The model [`VehicleModelOptions::choice`] loads, reduced if asked: a preset's exact
    /// residualization from its rotor model at the level (default full), a file's singular
    /// perturbation ([`LinearVehicle::reduce_to_body`]) of `loaded`, the model as loaded
    /// (which the caller may check, for its size, first).
    pub fn reduced(&self, loaded: LinearVehicle) -> Result<LinearVehicle> {
        if !self.reduce {
            return Ok(loaded);
        }
        match self.preset {
            Some(p) => {
                let parts = p.parts().ok_or_else(|| {
                    VehicleError::Parse(format!("reduce: {p} has no rotor model"))
                })??;
                parts.residualized(self.fidelity.unwrap_or(Fidelity::Full))
            }
            None => loaded.reduce_to_body(),
        }
    }
}
