//! # turb-field: turbulence that differs across the vehicle
//!
//! A correlated field of Dryden or von Karman turbulence at `N` points fixed on a vehicle
//! (body axes, x forward), frozen and advected at the airspeed: the u v w each point sees,
//! with the exact two-point statistics of isotropic turbulence.
//!
//! - [`isotropic`]: the correlations `f`, `g`, the tensor `R_ij`, the spectral tensor and
//!   its closed-form cross-spectrum across the flow (`K_nu` of [`bessel`]).
//! - [`cross`]: the channels' cross-spectral matrix at a frequency (points along the path
//!   are delays `d_x / V`; isotropic, IEC 61400-1 or Davenport coherence).
//! - [`synthesis`]: Veers synthesis per block (Cholesky per frequency, eigendecomposition
//!   where the matrix is only semi-definite, reported) and the overlap-add that streams.
//! - [`field`]: the options, checked once into [`ValidField`], and its records.
//! - [`modes`]: the field as random Fourier modes, at points that move (blade stations of
//!   [`stations`]) and evolving in time by random sweeping (hover without airspeed).
//!
//! A crate of its own, beside `turb-filters` (the point models): the field needs the
//! tensor, the Bessel functions and the per-frequency factorizations, none of which the
//! point generators use, and a vehicle that needs one point keeps the small crate.
//!
//! One point of the field has the MIL-F-8785C spectra (`a = L / c` exactly):
//!
//! ```
//! use turb_field::isotropic::Isotropic;
//! use turb_spectra::Model;
//! let f = Isotropic::new(Model::VonKarman, 1.0, 1.0);
//! // docs/spatial-turbulence.md's checked values: Phi_11(1) = 0.270502, g(0.7) = 0.30909
//! assert!((f.one_sided(0, 1.0) - 0.270502).abs() < 2e-6);
//! assert!((f.f_g(0.7).1 - 0.30909).abs() < 1e-5);
//! ```

#![warn(missing_docs)]

pub mod bessel;
pub mod cross;
pub mod error;
pub mod field;
pub mod isotropic;
pub mod modes;
pub mod points;
mod sincos;
pub mod stations;
pub mod synthesis;

pub use cross::{CoherenceModel, CrossSpectra, Layout};
pub use error::{FieldError, Result};
pub use field::{FIELD_STREAM, FieldOptions, FieldRecord, FieldSettings, FieldStream, ValidField};
pub use modes::{MODAL_STREAM, ModalSettings, ModalStream, ValidModalField};
pub use points::{Point, Points};
pub use stations::{DiskMoments, Motion, Rotor, Station, modal_stations};
pub use synthesis::Diagnostics;
