//! Every error of the toolkit becomes a Python exception with the command line's one-line
//! message: `OSError` when a file or folder could not be read or written (or is refused, or
//! locked by another run), `ValueError` for everything else (bad input).

use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::{PyErr, PyResult};
use turb::output::OutputError;
use turb::study::StudyError;

/// The message on one line, as `turb` prints it after `turb: `.
pub fn one_line(s: &str) -> String {
    s.lines().map(str::trim).filter(|l| !l.is_empty()).collect::<Vec<_>>().join(" ")
}

fn is_file_error(e: &OutputError) -> bool {
    matches!(e, OutputError::Io { .. } | OutputError::Refused { .. } | OutputError::Locked { .. })
}

/// A model file the file system refused (missing, unreadable, not a regular file).
fn is_vehicle_file_error(e: &turb::vehicles::VehicleError) -> bool {
    matches!(e, turb::vehicles::VehicleError::File { io: true, .. })
}

fn is_study_file_error(e: &StudyError) -> bool {
    match e {
        StudyError::Output(o) => is_file_error(o),
        StudyError::Vehicle(v) => is_vehicle_file_error(v),
        StudyError::Context { source, .. } => is_study_file_error(source),
        _ => false,
    }
}

/// The Python exception of a toolkit error.
pub fn to_py(e: impl Into<turb::Error>) -> PyErr {
    let e: turb::Error = e.into();
    let message = one_line(&e.to_string());
    let file = match &e {
        turb::Error::Output(o) => is_file_error(o),
        turb::Error::Study(s) => is_study_file_error(s),
        turb::Error::Vehicle(v) => is_vehicle_file_error(v),
        _ => false,
    };
    if file { PyOSError::new_err(message) } else { PyValueError::new_err(message) }
}

/// A `ValueError` with `message`.
pub fn value_error(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}

/// Extension trait: `.py()?` on any toolkit result.
pub trait IntoPyResult<T> {
    /// The result with its error as a Python exception.
    fn py(self) -> pyo3::PyResult<T>;
}

impl<T, E: Into<turb::Error>> IntoPyResult<T> for Result<T, E> {
    fn py(self) -> pyo3::PyResult<T> {
        self.map_err(to_py)
    }
}

/// Parses an option's name (`"von-karman"`, `"exact"`, ...) with the library's one message.
pub fn parse<T: std::str::FromStr<Err = turb::names::ParseNameError>>(s: &str) -> PyResult<T> {
    s.parse::<T>().py()
}

pub fn parse_opt<T: std::str::FromStr<Err = turb::names::ParseNameError>>(
    s: Option<&str>,
) -> PyResult<Option<T>> {
    s.map(parse).transpose()
}
