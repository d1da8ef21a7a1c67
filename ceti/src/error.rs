//! Errors of the `turb-ceti` crate.

/// Every way a CETI model or history can be refused; each names the parameter.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CetiError {
    /// A parameter outside its valid range (the toolkit's one shape, [`turb_names::InvalidParameter`]).
    #[error(transparent)]
    InvalidParameter(#[from] turb_names::InvalidParameter),
    /// Inputs of the wrong size or an unsuitable model.
    #[error("{0}")]
    Mismatch(String),
    /// From the linear-systems layer.
    #[error(transparent)]
    Lti(#[from] turb_lti_sim::LtiError),
    /// From the analysis layer.
    #[error(transparent)]
    Analysis(#[from] turb_analysis::AnalysisError),
}

/// Result alias.
pub type Result<T> = std::result::Result<T, CetiError>;

pub use turb_names::positive;
