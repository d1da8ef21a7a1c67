//! Reading and writing model files (JSON or TOML by extension).

use crate::error::{CliError, Result};
use turb::lti::ModelFile;
use turb::lti::matrix::dense_work_bytes;
use turb::output::limits::{Limits, MAX_SMALL_FILE_BYTES, read_text};
use turb::output::{Output, extension, stdout_bytes};

/// Reads a model file; unknown fields, wrong shapes and non-finite entries are errors that
/// name the file and the field. The text is read through the least of
/// [`MAX_SMALL_FILE_BYTES`] and a tenth of the memory cap (a parsed number takes about as
/// much memory as its text), and the model's order is checked against the cap
/// ([`check_model_memory`]) before any work on it.
pub fn read_model(path: &str, limits: &Limits) -> Result<ModelFile> {
    let bound = MAX_SMALL_FILE_BYTES.min(limits.max_memory_bytes / 10);
    let text = read_text(path, bound, "the bound of a model file, or a tenth of the memory cap")?;
    let fmt = |message: String| CliError::Format { path: path.into(), message };
    let file: ModelFile = match extension(path).as_deref() {
        Some("toml") => toml::from_str(&text).map_err(|e| fmt(one_line(&e.to_string())))?,
        _ => serde_json::from_str(&text).map_err(|e| fmt(e.to_string()))?,
    };
    let sys = file.to_state_space().map_err(|e| fmt(e.to_string()))?;
    check_model_memory(limits, path, sys.n_states() + sys.n_inputs() + sys.n_outputs())?;
    Ok(file)
}

/// Refuses work on a model of order `order` (states + inputs + outputs, which bounds the
/// augmented matrices of c2d and the closed loops) whose dense algorithms would hold more
/// than the cap ([`dense_work_bytes`]).
pub fn check_model_memory(limits: &Limits, what: &str, order: usize) -> Result<()> {
    let detail = format!("sixteen {order} x {order} matrices of the dense algorithms");
    Ok(limits.check(&format!("{what} (order {order})"), dense_work_bytes(order), &detail)?)
}

/// The extensions of model files.
pub const MODEL_EXTENSIONS: [&str; 2] = ["json", "toml"];

/// Writes a model file to the checked `output` as JSON (or TOML for a `.toml` path; JSON on
/// standard output). A model with a non-finite entry is an error and nothing is written.
pub fn write_model(file: &ModelFile, output: &Output) -> Result<()> {
    file.to_state_space().map_err(|e| CliError::Usage(format!("the model to write: {e}")))?;
    let json = || serde_json::to_string_pretty(file).expect("a model serializes") + "\n";
    match output {
        Output::Stdout => Ok(stdout_bytes(json().as_bytes())?),
        Output::File(target) => {
            let text = match target.extension() {
                "toml" => toml::to_string(file).map_err(|e| CliError::Format {
                    path: target.path().display().to_string(),
                    message: e.to_string(),
                })?,
                _ => json(),
            };
            Ok(turb::output::write_atomic(target, text.as_bytes())?)
        }
    }
}

/// Folds a multi-line message (TOML errors show the source line) into one line.
pub fn one_line(s: &str) -> String {
    s.lines().map(str::trim).filter(|l| !l.is_empty()).collect::<Vec<_>>().join(" ")
}
