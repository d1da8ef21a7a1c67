//! The vehicles of a study: a preset (at a fidelity level) or a model file, and its closed
//! loop by pole mirroring.

use crate::error::{Context, Result, StudyError};
use crate::schema::VehicleSpec;
use crate::summary::{Eigenvalue, VehicleSummary};
use std::path::Path;
use turb_lti_sim::matrix::to_rows;
use turb_output::limits::{MAX_SMALL_FILE_BYTES, read_text};
use turb_vehicles::{Fidelity, LinearVehicle, modes, presets};

/// The preset names, for messages.
pub const PRESET_NAMES: &str = "uh60, nasa-quad, nasa-quad-rpm, iris-plus, iris-plus-longitudinal";

/// A vehicle from a preset name at a fidelity level (default quasi-static) or from a `.json`
/// or `.toml` model file (no level: a file is the model it holds), read through
/// [`MAX_SMALL_FILE_BYTES`].
pub fn load(spec: &str, fidelity: Option<Fidelity>) -> Result<LinearVehicle> {
    let level = fidelity.unwrap_or_default();
    if let Some(v) = presets::preset_at(spec, level) {
        return v.context(|| format!("preset {spec}"));
    }
    if fidelity.is_some() {
        return Err(StudyError::Invalid(format!(
            "{spec}: a fidelity level applies to presets (uh60, nasa-quad, nasa-quad-rpm, iris-plus), not to model files"
        )));
    }
    let ext = Path::new(spec).extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
    if !matches!(ext.as_deref(), Some("toml" | "json")) {
        return Err(StudyError::Invalid(format!(
            "{spec}: not a preset ({PRESET_NAMES}) nor a .json or .toml file"
        )));
    }
    let text = read_text(spec, MAX_SMALL_FILE_BYTES, "the bound of a vehicle file")?;
    let parsed = match ext.as_deref() {
        Some("toml") => LinearVehicle::from_toml(&text),
        _ => LinearVehicle::from_json(&text),
    };
    parsed.map_err(|e| StudyError::Format { path: spec.into(), message: e.to_string() })
}

/// A vehicle of a study, open and closed loop.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyVehicle {
    /// The model as loaded.
    pub open: LinearVehicle,
    /// The model the simulations fly: stabilized by pole mirroring, or the open loop.
    pub closed: LinearVehicle,
    /// What `summary.json` says of it.
    pub summary: VehicleSummary,
}

/// Loads the vehicle `spec` (files relative to `base`) and closes its loop if asked.
pub fn prepare(spec: &VehicleSpec, base: &Path) -> Result<StudyVehicle> {
    let open = match (&spec.preset, &spec.file) {
        (Some(p), _) => load(p, spec.fidelity)?,
        (None, Some(f)) => {
            let path =
                crate::checks::scenario_file(base, f, "file").map_err(StudyError::Invalid)?;
            load(&path.to_string_lossy(), None)?
        }
        (None, None) => {
            return Err(StudyError::Invalid("give exactly one of preset and file".into()));
        }
    };
    let (closed, gain) = spec.stabilize.apply(&open).context(|| "stabilize".into())?;
    let gain = gain.map(|k| to_rows(&k));
    let summary = VehicleSummary {
        name: open.name().to_string(),
        states: open.state_names().into_iter().map(String::from).collect(),
        inputs: open.input_names().into_iter().map(String::from).collect(),
        open_loop: eigenvalues(&open)?,
        closed_loop: eigenvalues(&closed)?,
        feedback_gain: gain,
    };
    Ok(StudyVehicle { open, closed, summary })
}

fn eigenvalues(v: &LinearVehicle) -> Result<Vec<Eigenvalue>> {
    let m = modes(v).context(|| v.name().to_string())?;
    Ok(m.into_iter()
        .map(|m| Eigenvalue { re: m.eigenvalue.re, im: m.eigenvalue.im, mode: m.name })
        .collect())
}
