//! # turb-study: turbulence studies as data
//!
//! A scenario names turbulence **sources** (theoretical Dryden / von Karman, CETI, ADE, Iris
//! ADE, Hybrid), **vehicles** (presets at a fidelity level or model files, stabilized by
//! default), **simulations** (a vehicle driven by a source), an **analysis** (Welch options,
//! RMS comparisons, coherences), **studies** (variance against step size, method PSDs, CETI
//! fit, the Iris frequency response) and **figures**. A run goes one way:
//!
//! ```text
//! TOML ──parse──▶ Scenario ──Plan::resolve──▶ Plan ──execute──▶ Results ──write──▶ folder
//!        (schema)           (all checks, no I/O)     (in memory)          (files, figures)
//! ```
//!
//! - [`parse`] / [`load`]: the schema ([`schema`]; every table rejects unknown keys, and an
//!   error names the file, the line, the key and the problem in one line) and its checks.
//! - [`Plan::resolve`]: every check that needs no run (names, options, sizes in checked
//!   arithmetic, file names that do not collide, the files it will read), once, keeping the
//!   checked library values of the sources (generator, wind and CETI configurations) and the
//!   vehicles as loaded; [`Plan::check_memory`] the memory estimate against a cap.
//! - [`Plan::execute`]: series ([`Signals`]), spectra, studies, figures ([`turb_plot`]) and a
//!   typed [`Summary`], in memory, from the resolved values (nothing converted or built
//!   twice): a library user needs no file.
//! - [`Results::write`]: the files (see [`results`]); [`run_to_folder`] writes them through
//!   [`turb_output::OutputDir`], so a failed run leaves the output folder as it was and
//!   nothing the tool did not write is ever deleted.
//!
//! The feature `plot` (default) renders figures to PNG and SVG; without it a run writes every
//! data file and no image. Every number is a function of the scenario alone: same scenario,
//! same bytes, whatever the thread count.

#![warn(missing_docs)]

pub mod blade_element;
pub mod checks;
pub mod convert;
pub mod error;
pub mod extraction;
pub mod extraction_welch;
pub mod fidelity;
pub mod figures;
pub mod memory;
pub mod noise;
pub mod plan;
pub mod results;
pub mod rotor_blades;
pub mod rotor_field;
pub mod schema;
pub mod sensitivity;
pub mod series;
pub mod simulate;
pub mod sources;
pub mod spectra;
pub mod studies;
pub mod summary;
mod validate;
pub mod vehicles;

pub use error::{Context, Result, Stop, StudyError};
pub use plan::Plan;
pub use results::Results;
pub use schema::Scenario;
pub use series::{GUST_CHANNELS, Signals};
pub use summary::Summary;
pub use validate::validate;

use std::path::{Path, PathBuf};
use turb_output::limits::{Limits, MAX_SMALL_FILE_BYTES, read_text};

/// Line (1-based) of a byte offset.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].bytes().filter(|b| *b == b'\n').count() + 1
}

/// Parses a scenario from TOML text and checks it ([`validate`]); `path` names it in errors.
pub fn parse(text: &str, path: &str) -> Result<Scenario> {
    let s = parse_schema(text, path)?;
    validate(&s).map_err(|message| StudyError::Format { path: path.into(), message })?;
    Ok(s)
}

/// Parses a scenario from TOML text against the schema only (every table's keys and types);
/// the checks that need more are [`validate`]'s.
fn parse_schema(text: &str, path: &str) -> Result<Scenario> {
    let fmt = |message: String| StudyError::Format { path: path.into(), message };
    let de = toml::Deserializer::parse(text).map_err(|e| {
        let line =
            e.span().map(|s| format!("line {}: ", line_of(text, s.start))).unwrap_or_default();
        fmt(format!("{line}{}", e.message()))
    })?;
    let s: Scenario = serde_path_to_error::deserialize(de).map_err(|e| {
        let key = e.path().to_string();
        let inner = e.into_inner();
        let line =
            inner.span().map(|s| format!("line {}: ", line_of(text, s.start))).unwrap_or_default();
        let message = inner.message().trim();
        // An error of a `kind` table names its whole key itself.
        let key = if key == "." || message.starts_with("key '") {
            String::new()
        } else {
            format!("key '{key}': ")
        };
        fmt(format!("{line}{key}{message}"))
    })?;
    Ok(s)
}

/// The files a run of `s` reads: the scenario file itself and its vehicle files (relative
/// to the scenario's folder); a vehicle that is neither a preset nor an existing model file
/// is an error naming the key.
pub fn inputs(s: &Scenario, scenario_file: &Path) -> Result<Vec<PathBuf>> {
    let base = scenario_file.parent().unwrap_or(Path::new("."));
    let fmt =
        |message: String| StudyError::Format { path: scenario_file.display().to_string(), message };
    let mut files = vec![scenario_file.to_path_buf()];
    files.extend(checks::input_files(s, base).map_err(fmt)?);
    Ok(files)
}

/// Reads (through [`MAX_SMALL_FILE_BYTES`]) and parses a scenario file, and checks the files
/// it names.
pub fn load(path: &str) -> Result<Scenario> {
    let text = read_text(path, MAX_SMALL_FILE_BYTES, "the bound of a scenario file")?;
    let s = parse(&text, path)?;
    inputs(&s, Path::new(path))?;
    Ok(s)
}

/// The plan of the scenario file `path`: read and checked ([`load`]), with every duration
/// capped at `quick` s (finite and > 0; the caller checks it under its own option name) and
/// checked again, resolved relative to the file's folder, and its memory estimate checked
/// against `limits`. What `turb run`, the reproduction and Python's `run_scenario` execute;
/// errors name the file.
///
/// The scenario is checked once ([`Plan::resolve`]); with `quick`, the scenario as written is
/// checked first, so that an error not of the capped durations' making names no cap.
pub fn plan_file(path: &str, quick: Option<f64>, limits: &Limits) -> Result<Plan> {
    let text = read_text(path, MAX_SMALL_FILE_BYTES, "the bound of a scenario file")?;
    let mut s = parse_schema(&text, path)?;
    let fmt = |prefix: String| {
        move |m: String| StudyError::Format {
            path: path.to_string(),
            message: format!("{prefix}{m}"),
        }
    };
    let mut prefix = String::new();
    if let Some(q) = quick {
        validate(&s).map_err(fmt(String::new()))?;
        s = s.quick(q);
        prefix = format!("with durations capped at {q} s: ");
    }
    let base = Path::new(path).parent().unwrap_or(Path::new("."));
    // The checks' errors name the file themselves (`fmt`); the others get it as context.
    let plan = Plan::resolve_with(s, base, &fmt(prefix)).map_err(|e| match e {
        StudyError::Format { .. } => e,
        other => StudyError::Context { context: path.to_string(), source: Box::new(other) },
    })?;
    plan.check_memory(limits).context(|| path.to_string())?;
    Ok(plan)
}

/// Runs `plan` (resolved from the scenario file `scenario_file`) and writes it into the
/// output folder `out` through [`turb_output::OutputDir`]: `out` is checked and locked before
/// any work (never the current folder or one above it, one holding an input, or a folder turb
/// did not write), the results are written into a staging folder, and only a complete result
/// is swapped into place, atomically. A failure leaves `out` as it was; errors name the
/// scenario file and the key.
pub fn run_to_folder(
    plan: &Plan,
    scenario_file: &Path,
    out: &Path,
    progress: &mut dyn FnMut(&str),
) -> Result<Results> {
    run_to_folder_until(plan, scenario_file, out, progress, Stop::NEVER)
}

/// [`run_to_folder`], asking `stop` as [`Plan::execute_until`] does and once more before the
/// swap: a run asked to stop removes its staging folder and leaves `out` as it was.
pub fn run_to_folder_until(
    plan: &Plan,
    scenario_file: &Path,
    out: &Path,
    progress: &mut dyn FnMut(&str),
    stop: Stop,
) -> Result<Results> {
    let mut inputs = vec![scenario_file.to_path_buf()];
    inputs.extend(plan.inputs().iter().cloned());
    let refs: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
    let dir = turb_output::OutputDir::prepare(out, &refs)?;
    let context = || scenario_file.display().to_string();
    let results = plan.execute_until(progress, stop).context(context)?;
    results.write(&dir.destination()).context(context)?;
    stop.check()?;
    dir.commit(&plan.scenario().scenario.name)?;
    Ok(results)
}
