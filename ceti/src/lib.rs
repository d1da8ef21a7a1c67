//! # turb-ceti: Control Equivalent Turbulence Input models
//!
//! CETI models reproduce a vehicle's motion in turbulence as control inputs: low-order
//! transfer functions driven by white noise, with gains and breaks in turbulence intensity
//! sigma, mean wind U0 and a length L ([`model`]). Histories under an explicit noise
//! convention, covariance-exact so the statistics do not depend on the step
//! ([`history`]), and extraction of a CETI model from response data ([`extract`]).
//! A CETI model is tied to the vehicle it was extracted on; `turb-ade` maps it to gusts.

#![warn(missing_docs)]

pub mod error;
pub mod extract;
pub mod history;
pub mod model;
pub mod options;

pub use error::{CetiError, Result};
pub use extract::{
    FirstOrderFit, SecondOrderFit, ceti_from_states, fit_first_order, fit_second_order,
};
pub use history::{CETI_STREAM, CetiStream, NoiseConvention, generate, predicted_variance, record};
pub use model::{
    CetiKind, FirstOrderCeti, SecondOrderCeti, UH60_CHANNELS, Uh60Ceti, Uh60Coefficients,
};
pub use options::{CetiModel, CetiOptions, Uh60Condition, ValidCeti};
pub use turb_lti_sim::NoiseSource;
