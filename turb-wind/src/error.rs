//! Errors of the `turb-wind` crate.

/// Every way the wind environment can refuse its input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WindError {
    /// A parameter outside its valid range (the toolkit's one shape, [`turb_names::InvalidParameter`]).
    #[error(transparent)]
    InvalidParameter(#[from] turb_names::InvalidParameter),
    /// A flight state is not usable at a step.
    #[error("flight state at step {step}: {name} must be {requirement}, got {value}")]
    FlightState {
        /// Step index.
        step: usize,
        /// Field (`height_ft`, `airspeed_ft_s`, `phi_rad`, ...).
        name: &'static str,
        /// What it must be.
        requirement: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A trajectory table is not usable at a row.
    #[error("trajectory row {row}: {column} must be {requirement}, got {value}")]
    Trajectory {
        /// Row index (from 0, the header not counted).
        row: usize,
        /// Column (`time`, `height`, ...).
        column: &'static str,
        /// What it must be.
        requirement: &'static str,
        /// The offending value.
        value: f64,
    },
    /// From the turbulence parameters.
    #[error(transparent)]
    Spectra(#[from] turb_spectra::SpectraError),
    /// From the gust generator.
    #[error(transparent)]
    Filters(#[from] turb_filters::FilterError),
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, WindError>;

pub(crate) use turb_names::positive;
