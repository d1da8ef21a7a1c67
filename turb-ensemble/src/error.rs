//! Errors of the `turb-ensemble` crate: its own parameter checks and the lower crates'
//! errors, passed through.

/// Every way an ensemble can refuse its input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnsembleError {
    /// A parameter outside its valid range (the toolkit's one shape, [`turb_names::InvalidParameter`]).
    #[error(transparent)]
    InvalidParameter(#[from] turb_names::InvalidParameter),
    /// A simulated output left the floating-point range.
    #[error("output {channel} of realization {realization} is not finite at step {step}")]
    NonFinite {
        /// Output channel name.
        channel: String,
        /// Realization number.
        realization: u64,
        /// Step index.
        step: usize,
    },
    /// The caller asked the run to stop (`run_until`).
    #[error("interrupted")]
    Interrupted,
    /// From the gust generators.
    #[error(transparent)]
    Filters(#[from] turb_filters::FilterError),
    /// From the linear systems.
    #[error(transparent)]
    Lti(#[from] turb_lti_sim::LtiError),
    /// From the spectral analysis.
    #[error(transparent)]
    Analysis(#[from] turb_analysis::AnalysisError),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, EnsembleError>;

pub(crate) fn invalid(
    name: &'static str,
    requirement: &str,
    value: impl ToString,
) -> EnsembleError {
    turb_names::InvalidParameter::new(name, requirement.to_string(), value.to_string()).into()
}
