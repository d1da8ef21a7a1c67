//! Reading and writing model files (JSON or TOML by extension).

use crate::error::{CliError, Result};
use crate::output::extension;
use crate::output::{Output, stdout_bytes};
use turb_lti_sim::ModelFile;
use turb_output::limits::{MAX_SMALL_FILE_BYTES, read_text};

/// Reads a model file; unknown fields, wrong shapes and non-finite entries are errors that
/// name the file and the field.
pub fn read_model(path: &str) -> Result<ModelFile> {
    let text = read_text(path, MAX_SMALL_FILE_BYTES, "the bound of a model file")?;
    let fmt = |message: String| CliError::Format { path: path.into(), message };
    let file: ModelFile = match extension(path).as_deref() {
        Some("toml") => toml::from_str(&text).map_err(|e| fmt(one_line(&e.to_string())))?,
        _ => serde_json::from_str(&text).map_err(|e| fmt(e.to_string()))?,
    };
    file.to_state_space().map_err(|e| fmt(e.to_string()))?;
    Ok(file)
}

/// The extensions of model files.
pub const MODEL_EXTENSIONS: [&str; 2] = ["json", "toml"];

/// Writes a model file to the checked `output` as JSON (or TOML for a `.toml` path; JSON on
/// standard output). A model with a non-finite entry is an error and nothing is written.
pub fn write_model(file: &ModelFile, output: &Output) -> Result<()> {
    file.to_state_space().map_err(|e| CliError::NonFinite(format!("the model to write: {e}")))?;
    let json = || serde_json::to_string_pretty(file).expect("a model serializes") + "\n";
    match output {
        Output::Stdout => stdout_bytes(json().as_bytes()),
        Output::File(target) => {
            let text = match target.extension() {
                "toml" => toml::to_string(file).map_err(|e| CliError::Format {
                    path: target.path().display().to_string(),
                    message: e.to_string(),
                })?,
                _ => json(),
            };
            Ok(turb_output::write_atomic(target, text.as_bytes())?)
        }
    }
}

/// Folds a multi-line message (TOML errors show the source line) into one line.
pub fn one_line(s: &str) -> String {
    s.lines().map(str::trim).filter(|l| !l.is_empty()).collect::<Vec<_>>().join(" ")
}
