//! The vehicles of a study: a preset (at a fidelity level) or a model file, and its closed
//! loop by pole mirroring.

use crate::error::{Context, Result, StudyError};
use crate::schema::VehicleSpec;
use crate::summary::{Eigenvalue, VehicleSummary};
use std::path::Path;
use turb_lti_sim::matrix::to_rows;
use turb_vehicles::{Fidelity, LinearVehicle, VehicleChoice, modes};

/// A vehicle from a preset name at a fidelity level (default quasi-static) or from a `.json`
/// or `.toml` model file (no level: a file is the model it holds), read through
/// [`turb_output::limits::MAX_SMALL_FILE_BYTES`] ([`VehicleChoice`]).
pub fn load(spec: &str, fidelity: Option<Fidelity>) -> Result<LinearVehicle> {
    let choice = VehicleChoice::parse(spec, fidelity)?;
    match choice {
        VehicleChoice::Preset(..) => choice.load().context(|| format!("preset {spec}")),
        VehicleChoice::File(_) => Ok(choice.load()?),
    }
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

/// The vehicle `spec` open loop: a preset at its level, or its model file (relative to
/// `base`, the scenario's folder).
pub fn load_spec(spec: &VehicleSpec, base: &Path) -> Result<LinearVehicle> {
    match (&spec.preset, &spec.file) {
        (Some(p), _) => load(p, spec.fidelity),
        (None, Some(f)) => {
            let path =
                crate::checks::scenario_file(base, f, "file").map_err(StudyError::Invalid)?;
            load(&path.to_string_lossy(), None)
        }
        (None, None) => Err(StudyError::Invalid("give exactly one of preset and file".into())),
    }
}

/// The vehicle `spec` as loaded (`open`, [`load_spec`]) and its loop closed if asked.
pub fn prepare(spec: &VehicleSpec, open: LinearVehicle) -> Result<StudyVehicle> {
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
