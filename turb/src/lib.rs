//! # turb: atmospheric turbulence for rotorcraft and UAM flight simulation
//!
//! One facade over the toolkit's one-job crates; `use turb::prelude::*` brings what a first
//! program needs:
//!
//! ```no_run
//! use turb::prelude::*;
//!
//! # fn main() -> Result<(), turb::Error> {
//! // The thesis's Table 2: 20 ft above ground, W20 = 15 ft/s, hovering in a 15 ft/s wind,
//! // span 4 R of the UH-60 (R = 26.83 ft).
//! let table2 = TurbulenceSpec { altitude: Some(20.0), w20: Some(15.0), span: 4.0 * 26.83, ..Default::default() };
//! let gusts: Signals = GustConfig::new(Model::VonKarman, table2.params(Model::VonKarman)?, 15.0, 0.01)
//!     .method(Method::Exact)
//!     .seed(1)
//!     .check()?
//!     .record(60_001, 0)?;                                      // 600 s of u v w p q r
//! let (uh60, _gain) = Stabilization::Mirror.apply(&presets::uh60()?)?;
//! let response = uh60.gust_response(&gusts)?;                    // the vehicle's outputs
//! let psd = WelchParams::new(1.0 / response.dt_s()).nperseg(4096).check(response.len())?
//!     .psd_of(&response, "q")?;                                   // (rad/s)^2/Hz
//! # let _ = psd; Ok(()) }
//! ```
//!
//! | module | crate | job |
//! |---|---|---|
//! | [`signals`] | turb-signals | the one signal type: named, unit-carrying channels on a uniform grid |
//! | [`spectra`] | turb-spectra | Dryden / von Karman PSDs, scale lengths and intensities |
//! | [`filters`] | turb-filters | forming filters and the six realization methods |
//! | [`field`] | turb-field | correlated turbulence at many points of a vehicle (Veers, isotropic coherence) |
//! | [`lti`] | turb-lti-sim | state space, c2d, Lyapunov, lsim, the streaming stepper |
//! | [`analysis`] | turb-analysis | Welch PSD / coherence, RMS, slopes, batch-means errors |
//! | [`ceti`] | turb-ceti | CETI models, histories, extraction and fit |
//! | [`vehicles`] | turb-vehicles | linear vehicles from rotor physics at five fidelity levels |
//! | [`ade`] | turb-ade | ADE mappings and the Hybrid model |
//! | [`ensemble`] | turb-ensemble | batched Monte Carlo: statistics with standard errors across realizations |
//! | [`wind`] | turb-wind | the wind along a flight path: turbulence following height, airspeed and attitude, shear, gusts |
//! | [`output`] | turb-output | files written whole, output folders, limits, tables |
//! | [`study`] | turb-study | scenario files: plan, execute, write (feature `study`) |
//!
//! Every error of every crate converts into [`Error`] with `?`.

#![warn(missing_docs)]

pub use turb_ade as ade;
pub use turb_analysis as analysis;
pub use turb_ceti as ceti;
pub use turb_ensemble as ensemble;
pub use turb_field as field;
pub use turb_filters as filters;
pub use turb_lti_sim as lti;
pub use turb_names as names;
pub use turb_output as output;
pub use turb_signals as signals;
pub use turb_spectra as spectra;
#[cfg(feature = "study")]
pub use turb_study as study;
pub use turb_vehicles as vehicles;
pub use turb_wind as wind;

/// What a first program needs.
pub mod prelude {
    pub use crate::Error;
    pub use turb_ade::{AdeMapping, BtVariant, Weighting, gust_matrix, vehicle_mapping_weighted};
    pub use turb_analysis::{Detrend, Spectrum, WelchParams, Window};
    pub use turb_ceti::{FirstOrderCeti, NoiseConvention, Uh60Ceti, Uh60Coefficients};
    pub use turb_filters::{GustConfig, Method, RateSigns};
    pub use turb_lti_sim::{Interpolation, StateSpace, TransferFunction, lsim_signals};
    pub use turb_names::Params;
    pub use turb_signals::Signals;
    pub use turb_spectra::{
        Component, Exceedance, LengthUnit, Model, Severity, Specification, Spectra,
        TurbulenceParams, TurbulenceSpec,
    };
    #[cfg(feature = "study")]
    pub use turb_study::{Plan, Results, Scenario};
    pub use turb_vehicles::{Fidelity, LinearVehicle, Stabilization, presets};
}

/// Any error of the toolkit, each crate's error as it was raised.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Signals that cannot be built or lack a channel.
    #[error(transparent)]
    Signal(#[from] turb_signals::SignalError),
    /// A name that is not one of an option's names.
    #[error(transparent)]
    Name(#[from] turb_names::ParseNameError),
    /// A parameter outside its valid range (raised where no crate's error wraps it).
    #[error(transparent)]
    Parameter(#[from] turb_names::InvalidParameter),
    /// A turbulence parameter or description.
    #[error(transparent)]
    Spectra(#[from] turb_spectra::SpectraError),
    /// A gust generator.
    #[error(transparent)]
    Filters(#[from] turb_filters::FilterError),
    /// A field over many points.
    #[error(transparent)]
    Field(#[from] turb_field::FieldError),
    /// Linear systems.
    #[error(transparent)]
    Lti(#[from] turb_lti_sim::LtiError),
    /// Spectral analysis.
    #[error(transparent)]
    Analysis(#[from] turb_analysis::AnalysisError),
    /// A CETI model.
    #[error(transparent)]
    Ceti(#[from] turb_ceti::CetiError),
    /// A vehicle model.
    #[error(transparent)]
    Vehicle(#[from] turb_vehicles::VehicleError),
    /// An ADE mapping.
    #[error(transparent)]
    Ade(#[from] turb_ade::AdeError),
    /// Monte Carlo ensembles.
    #[error(transparent)]
    Ensemble(#[from] turb_ensemble::EnsembleError),
    /// The wind environment.
    #[error(transparent)]
    Wind(#[from] turb_wind::WindError),
    /// A file or folder.
    #[error(transparent)]
    Output(#[from] turb_output::OutputError),
    /// A study.
    #[cfg(feature = "study")]
    #[error(transparent)]
    Study(#[from] turb_study::StudyError),
}
