//! # turb-spectra: Dryden and von Karman turbulence spectra
//!
//! The spectra of MIL-F-8785C and MIL-HDBK-1797 for the gust velocities u, v, w and the
//! gust rates p, q, r ([`psd`]), and the scale lengths and intensities they take from
//! altitude, wind at 20 ft and probability of exceedance ([`altitude`]), in feet or metres
//! ([`units`]).
//!
//! ## The mathematics
//! Every PSD is one-sided and integrates to the variance. Spatial frequency Omega is in
//! rad/length; the temporal form at airspeed V is `Phi_t(omega) = Phi(omega / V) / V`
//! (Taylor's frozen field). The two specifications give the same physical spectra with
//! scale lengths that differ by a factor 2 for v and w; [`TurbulenceParams`] carries its
//! specification, so lengths and formulas cannot be mixed.
//!
//! ```
//! use turb_spectra::{Component, LengthUnit, Model, Specification, Spectra, TurbulenceParams};
//! // The thesis's Table 2: h = 20 ft, W20 = 15 ft/s, b = 26 ft.
//! let p = TurbulenceParams::low_altitude(Specification::MilF8785C, 20.0, 15.0, 26.0, LengthUnit::Feet).unwrap();
//! assert!((p.sigma()[0] - 2.8937).abs() < 1e-4);
//! assert!((p.length()[0] - 143.589).abs() < 1e-3);
//! let s = Spectra::new(Model::VonKarman, p);
//! let phi = s.temporal(Component::W, 1.0, 15.0).unwrap(); // (ft/s)^2 per rad/s
//! assert!(phi > 0.0);
//! ```
//!
//! ## What it is not for
//! Time series: the forming filters and realization methods live in `turb-filters`.

#![warn(missing_docs)]

pub mod altitude;
pub mod description;
pub mod error;
pub mod model;
pub mod options;
pub mod params;
pub mod psd;
pub mod units;

pub use altitude::{Exceedance, Severity};
pub use description::TurbulenceSpec;
pub use error::{Result, SpectraError};
pub use model::{Component, Model, Specification};
pub use options::{
    IntensityOptions, SpectrumOptions, TurbulenceOptions, ValidSpectrum, ValidTurbulence,
};
pub use params::TurbulenceParams;
pub use psd::{Spectra, VON_KARMAN_A_EXACT, VON_KARMAN_A_SPEC, VonKarmanConstant};
pub use units::LengthUnit;
