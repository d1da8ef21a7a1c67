//! Errors of the `turb-spectra` crate.

/// Every way a turbulence parameter can be refused; each names the parameter and value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpectraError {
    /// A parameter outside its valid range (the toolkit's one shape, [`turb_names::InvalidParameter`]).
    #[error(transparent)]
    InvalidParameter(#[from] turb_names::InvalidParameter),
    /// A turbulence description is incomplete or contradictory: what to give.
    #[error("{0}")]
    Description(&'static str),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, SpectraError>;

pub use turb_names::{non_negative, positive};
