//! Errors of the `turb-spectra` crate.

/// Every way a turbulence parameter can be refused; each names the parameter and value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpectraError {
    /// A parameter is outside its valid range.
    #[error("{name} must be {requirement}, got {value}")]
    InvalidParameter {
        /// Parameter name, with its unit (`altitude_ft`, `airspeed`, `span`, ...).
        name: &'static str,
        /// What it must be.
        requirement: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A turbulence description is incomplete or contradictory: what to give.
    #[error("{0}")]
    Description(&'static str),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, SpectraError>;

/// Requires a finite value > 0.
pub fn positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(SpectraError::InvalidParameter { name, requirement: "finite and > 0", value })
    }
}

/// Requires a finite value >= 0.
pub fn non_negative(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(SpectraError::InvalidParameter { name, requirement: "finite and >= 0", value })
    }
}
