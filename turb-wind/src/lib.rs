//! # turb-wind: the wind environment along a flight path
//!
//! Turbulence is a stationary process at one altitude and airspeed in turbulence axes;
//! a vehicle takes off, climbs through the altitudes where the scale lengths and
//! intensities change fastest, speeds up from hover and turns. [`WindEnvironment`] takes
//! the flight state every step (height above ground, true airspeed, attitude) and returns
//! the wind in body axes (and NED): MIL-F-8785C / MIL-HDBK-1797 turbulence whose
//! parameters follow the height and airspeed (filter states carried in normalized form, so
//! no variance jump and intensity changes at once), rotated from turbulence axes (low
//! altitude, along the mean wind) or kept in body axes (medium/high altitude) with a
//! rotation-preserving blend between, the mean wind with its profile ([`Shear`]), and
//! discrete gusts ([`OneMinusCosine`] by distance in body axes, [`TimedGust`] in NED).
//! Conventions (frames, wind direction "from", the DCM): [`frames`] and
//! `docs/wind-environment.md`.
//!
//! ```
//! use turb_spectra::{Model, TurbulenceSpec};
//! use turb_wind::{FlightState, WindConfig};
//! let t = TurbulenceSpec { w20: Some(15.0), span: 26.0, ..Default::default() };
//! let cfg = WindConfig::new(Model::Dryden, t, 0.01).check().unwrap();
//! let hover = FlightState { height_ft: 20.0, airspeed_ft_s: 15.0, phi_rad: 0.0, theta_rad: 0.0, psi_rad: 0.0 };
//! let mut env = cfg.environment(0, &hover).unwrap();
//! let w = env.step(&hover).unwrap();
//! assert_eq!(w.length_ft[2], 20.0); // L_w = h below 1000 ft
//! ```

#![warn(missing_docs)]

pub mod environment;
pub mod error;
pub mod frames;
pub mod gust;
pub mod options;
pub mod shear;
pub mod trajectory;

pub use environment::{
    BLEND_BAND_FT, FlightState, NoiseSource, ValidWindConfig, WIND_STREAM, WindConfig,
    WindEnvironment, WindSample,
};
pub use error::{Result, WindError};
pub use gust::{Axis, GustStart, OneMinusCosine, TimedGust, one_minus_cosine};
pub use options::{DiscreteGust, WindOptions};
pub use shear::{DEFAULT_POWER_EXPONENT, FlightPhase, SHEAR_BAND_FT, Shear, ShearLaw};
pub use trajectory::{AngleUnit, TRAJECTORY_COLUMNS, Trajectory};
pub use turb_names::ParseNameError;
