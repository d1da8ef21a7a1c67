//! Sensitivities of the central experiment (`ceti-ade-sensitivity`): the `ceti-ade-fidelity`
//! experiment ([`crate::fidelity`]) at one fidelity level with one physical parameter of the
//! preset swept over stated values ([`turb_vehicles::presets::Variation`]): the servo time
//! constant (which sets the 8-12 Hz ADE / CETI ratio, `servo_rolloff_db`) or a factor on
//! every rotor's Lock number. Each value is a point with the fields of a fidelity level
//! (every number with its standard error over the same `R` realizations), so a verdict's
//! number can be read at every value and judged against its error.

use crate::error::{Context, Result, Stop, StudyError};
use crate::fidelity::{Points, figure, level_model, run_points, servo_time_constant_s};
use crate::results::StudyResult;
use crate::schema::{Scenario, SensitivityStudy};
use crate::summary::{SensitivityRecord, StudyRecord};
use turb_vehicles::Preset;

/// Memory held by the study, bytes: as a fidelity study with one level per value.
pub fn memory_bytes(f: &SensitivityStudy, n: f64, nperseg: usize, threads: f64) -> f64 {
    let as_fidelity = crate::schema::FidelityStudy {
        ceti: f.ceti.clone(),
        preset: f.preset.clone(),
        control_law: f.control_law,
        levels: vec![f.level; f.values.len()],
        bt: f.bt.clone(),
        realizations: f.realizations,
        extracted_from: None,
    };
    crate::fidelity::memory_bytes(&as_fidelity, n, nperseg, threads)
}

/// Runs the study `k`.
pub fn ceti_ade_sensitivity(
    k: &str,
    f: &SensitivityStudy,
    (s, ceti): (&Scenario, &turb_ceti::ValidCeti),
    stop: Stop,
) -> Result<StudyResult> {
    let preset: Preset = f
        .preset
        .parse()
        .map_err(|_| StudyError::Invalid(format!("'{}' is not a preset", f.preset)))?;
    let parameter = f.parameter.name();
    let models = f
        .values
        .iter()
        .map(|&value| {
            let label = format!("{parameter} = {value}");
            let parts = preset
                .parts_varied(f.parameter.variation(value))
                .ok_or_else(|| StudyError::Invalid(format!("'{}' has no hover parts", f.preset)))?
                .context(|| label.clone())?;
            let open = parts.at(f.level).context(|| label.clone())?;
            let servo_s = servo_time_constant_s(parts.actuation(), f.level);
            let model = level_model((open, servo_s), f.control_law, &f.bt, ceti)
                .context(|| format!("{} at {}, {label}", f.preset, f.level))?;
            Ok((label, model))
        })
        .collect::<Result<Vec<_>>>()?;
    let points = Points {
        ceti: &f.ceti,
        preset: &f.preset,
        law: f.control_law,
        realizations: f.realizations,
    };
    let (record, table) = run_points(&points, models, (s, ceti), stop)?;
    let figure = figure(k, &record, &f.bt, (parameter, parameter));
    let summary = StudyRecord::CetiAdeSensitivity(SensitivityRecord {
        parameter: parameter.to_string(),
        values: f.values.clone(),
        level: f.level.name().to_string(),
        record,
    });
    Ok(StudyResult { table, figure, summary })
}
