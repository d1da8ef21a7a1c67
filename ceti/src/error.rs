//! Errors of the `turb-ceti` crate.

/// Every way a CETI model or history can be refused; each names the parameter.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CetiError {
    /// A parameter is out of range (sigma <= 0, U0 <= 0, L <= 0, NaN, ...).
    #[error("{name} must be {requirement}, got {value}")]
    InvalidParameter {
        /// Parameter name with its unit.
        name: &'static str,
        /// What it must be.
        requirement: &'static str,
        /// The offending value.
        value: f64,
    },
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

/// Requires a finite value > 0.
pub fn positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(CetiError::InvalidParameter { name, requirement: "finite and > 0", value })
    }
}
