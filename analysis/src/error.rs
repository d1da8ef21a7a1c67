//! Errors of the `turb-analysis` crate.

/// Every way an analysis function can refuse its input; each names the parameter.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// A parameter outside its valid range (the toolkit's one shape, [`turb_names::InvalidParameter`]).
    #[error(transparent)]
    InvalidParameter(#[from] turb_names::InvalidParameter),
    /// A sample is NaN or infinite.
    #[error("{name}: sample {index} is not finite ({value})")]
    NonFinite {
        /// Which input (`x`, `y`, `psd`, ...).
        name: &'static str,
        /// Index of the first bad sample.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// Two inputs that must have the same length do not.
    #[error("{name}: lengths differ ({left} vs {right})")]
    LengthMismatch {
        /// What was compared.
        name: &'static str,
        /// First length.
        left: usize,
        /// Second length.
        right: usize,
    },
    /// Too few samples or bins for the requested analysis.
    #[error("{name}: needs at least {needed} values, got {got}")]
    TooShort {
        /// Which input.
        name: &'static str,
        /// Required count.
        needed: usize,
        /// Given count.
        got: usize,
    },
    /// Signals that lack a channel.
    #[error(transparent)]
    Signal(#[from] turb_signals::SignalError),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, AnalysisError>;

pub(crate) fn check_finite(name: &'static str, x: &[f64]) -> Result<()> {
    match x.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(AnalysisError::NonFinite { name, index, value: x[index] }),
        None => Ok(()),
    }
}

pub(crate) fn check_positive(name: &'static str, v: f64) -> Result<()> {
    turb_names::positive(name, v)?;
    Ok(())
}
