//! # turb-vehicles: rotorcraft hover models from rotor physics
//!
//! A linear vehicle is data ([`LinearVehicle`]: a named state-space system `(A, B, C, D)`,
//! the gust matrix Bt, trim, provenance; model files in JSON/TOML through [`VehicleFile`]). Hover models are built from physical rotor and mass
//! parameters ([`hover`], [`rotor`]) for a single-main-rotor helicopter with tail rotor and
//! for N-rotor multirotors with collective or RPM control, with a gust matrix from the same
//! aerodynamics (air-relative hub velocities; rotational gusts act through differential
//! thrust and flapping). Presets with provenance: [`presets`]. Stabilization by pole
//! mirroring and a modal report: [`stabilize`].
//!
//! The thesis's UH-60, Iris+ and NASA quadrotor matrices are not public; these models are
//! physics-derived stand-ins, quasi-static (no rotor dynamics, no fuselage aerodynamics), and
//! say so in their provenance.

#![warn(missing_docs)]

pub mod choice;
pub mod control_law;
pub mod descriptor;
pub mod dynamics;
pub mod error;
pub mod fidelity;
pub mod hover;
pub mod model;
pub mod presets;
pub mod rotor;
pub mod rotor_gusts;
pub mod stabilize;
pub mod vehicle_file;

pub use choice::{VehicleChoice, VehicleModelOptions};
pub use control_law::{
    AttitudeAxis, AttitudeHoldOptions, TimeConstants, attitude_bandwidth, attitude_hold,
    time_constants,
};
pub use dynamics::Actuation;
pub use error::{Result, VehicleError};
pub use fidelity::{Fidelity, StateKind};
pub use hover::{Airframe, Gearing, Helicopter, HoverParts, Multirotor, RotorControl};
pub use model::{BODY_STATE_UNITS, BODY_STATES, GUST_NAMES, GUST_SIGNALS, LinearVehicle};
pub use presets::Preset;
pub use rotor::{RotorParams, Spin};
pub use rotor_gusts::{Hub, RotorGusts};
pub use stabilize::{Mode, Stabilization, modes, stabilize_mirror};
pub use vehicle_file::VehicleFile;
