//! Errors of the `turb-vehicles` crate.

/// Every way a vehicle model or parameter set can be refused; each names the field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VehicleError {
    /// A parameter outside its valid range (the toolkit's one shape, [`turb_names::InvalidParameter`]).
    #[error(transparent)]
    InvalidParameter(#[from] turb_names::InvalidParameter),
    /// A model file field has the wrong size or a non-finite entry.
    #[error("field {field}: {problem}")]
    Field {
        /// The field (`a`, `bt`, `state_names`, ...).
        field: &'static str,
        /// What is wrong.
        problem: String,
    },
    /// The file could not be parsed (unknown field, syntax).
    #[error("{0}")]
    Parse(String),
    /// A model file could not be read (`io`: the file system refused it) or parsed.
    #[error("{message}")]
    File {
        /// What went wrong, naming the file.
        message: String,
        /// Whether the file system refused it (missing, unreadable, not a regular file),
        /// rather than its content.
        io: bool,
    },
    /// An error from the linear-systems layer.
    #[error(transparent)]
    Lti(#[from] turb_lti_sim::LtiError),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, VehicleError>;

pub use turb_names::{finite, positive};
