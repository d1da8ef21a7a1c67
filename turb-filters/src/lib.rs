//! # turb-filters: Dryden and von Karman turbulence as time series
//!
//! Forming filters ([`forming`]) and six realization methods behind one generator
//! ([`generator`]):
//!
//! | method | spectrum realized | variance | streaming |
//! |---|---|---|---|
//! | `zoh` | forming filter, ZOH | `(2 tau / T) tanh(T / 2 tau)` of target (slightly low) | yes |
//! | `tustin` | forming filter, bilinear | about `1 - T / (2 tau)` of target | yes |
//! | `recursive` | MIL-HDBK-1797 first order (Dryden only) | `1 / (1 - V T / 2 L)` of target | yes |
//! | `exact` | forming filter, covariance-exact | exact at any T | yes |
//! | `sinusoids` | exact spectrum (irrational von Karman), phasor recurrence | sum of line powers | yes |
//! | `fft` | exact spectrum on the record's DFT grid | sum of line powers, exact sample variance | block only |
//!
//! [`GustBatch`] steps many realizations of a state-space method together (lanes side by
//! side, vectorized across lanes), each lane bit-identical to the scalar generator.
//!
//! Each method's predicted variance is exposed ([`ValidGustConfig::predicted_variance`]) so
//! the biases of Tustin and recursive are visible, and the continuous filters' own variance
//! ([`ValidGustConfig::filter_variance`]; the von Karman rational filters carry ~96-97 % of
//! sigma^2).
//!
//! Noise convention: the forming filters expect white noise of intensity pi; the state-space
//! methods draw `N(0, 1)` samples from one seeded PCG stream per noise channel and scale
//! them (`sqrt(pi / T)` for held samples). A port that feeds unit-variance samples directly
//! gets `sigma / sqrt(pi)`, a known bug that the variance tests here would catch.
//!
//! ```
//! use turb_filters::{GustConfig, Method};
//! use turb_spectra::{LengthUnit, Model, Specification, TurbulenceParams};
//! let p = TurbulenceParams::low_altitude(Specification::MilF8785C, 20.0, 15.0, 26.0, LengthUnit::Feet).unwrap();
//! let cfg = GustConfig::new(Model::Dryden, p, 15.0, 0.01).method(Method::Exact).seed(7).check().unwrap();
//! let mut g = cfg.generator(0).unwrap();
//! let [u, v, w, p, q, r] = g.step(); // ft/s and rad/s
//! # let _ = (u, v, w, p, q, r);
//! assert!((cfg.predicted_variance(0).unwrap()[0] - 2.8937085379144927f64.powi(2)).abs() < 1e-9);
//! ```

#![warn(missing_docs)]

pub mod batch;
pub mod discretize;
pub mod error;
pub mod fft;
pub mod forming;
pub mod generator;
pub mod options;
pub mod shaped;
pub mod sinusoids;

pub use batch::GustBatch;
pub use error::{FilterError, Result};
pub use forming::{NoiseChannel, RateSigns};
pub use generator::{GUST_STREAM, GustConfig, GustGenerator, GustSeries, Method, ValidGustConfig};
pub use options::{
    GustOptions, RealizationOptions, SINUSOID_BYTES_PER_TERM, ValidGustOptions,
    record_bytes_per_sample,
};
pub use sinusoids::{SinusoidOptions, Spacing};
pub use turb_lti_sim::NoiseSource;
