//! Simulations: a vehicle's closed loop driven by a source.
//!
//! Simulations interpolate their inputs first-order (FOH, as `turb simulate`), so an ADE
//! series, being a fixed linear combination of the CETI samples, drives the vehicle exactly
//! as `Bt x_t` would between samples: a CETI / ADE difference is the mapping's, not the
//! integrator's.

use crate::error::{Context, Result, StudyError};
use crate::schema::Simulation;
use crate::series::Signals;
use crate::vehicles::StudyVehicle;

/// The outputs of vehicle `veh` (closed loop) driven by `input`: through its control inputs
/// when the source is a CETI (`is_ceti`; channels and units must be the vehicle's inputs),
/// else through the open loop's gust matrix of the simulation's variant (feedback changes A
/// and C, not Bt; channels `u v w p q r` in the vehicle's gust units).
pub fn simulate(
    k: &str,
    sim: &Simulation,
    input: &Signals,
    is_ceti: bool,
    veh: &StudyVehicle,
) -> Result<Signals> {
    if is_ceti {
        if input.names() != veh.closed.input_names().as_slice() {
            return Err(StudyError::Invalid(format!(
                "simulations.{k}: the CETI channels ({}) are not the inputs of vehicle '{}' ({})",
                input.names().join(", "),
                sim.vehicle,
                veh.closed.input_names().join(", ")
            )));
        }
        return veh.closed.control_response(input).context(|| k.into());
    }
    let variant = sim.bt.unwrap_or(turb_ade::BtVariant::Physics);
    let bt = turb_ade::gust_matrix(&veh.open, variant);
    let v = veh.closed.with_gust_matrix(bt).context(|| k.into())?;
    v.gust_response(input).context(|| k.into())
}

/// The outputs of vehicle `veh` (closed loop) driven by a field source's record at its hubs
/// (channels `u_LABEL v_LABEL w_LABEL`, ft/s) through its per-rotor inputs
/// ([`turb_vehicles::rotor_gusts`]; `spec` is the vehicle's preset and level), inputs linear
/// between samples.
pub fn per_rotor(
    k: &str,
    input: &Signals,
    (spec, veh): (&crate::schema::VehicleSpec, &StudyVehicle),
    blade_element: bool,
) -> Result<Signals> {
    let gusts = crate::sources::rotor_gusts(spec)?;
    let sys = if blade_element {
        gusts.blade_element_system(&veh.closed)
    } else {
        gusts.gust_system(&veh.closed)
    }
    .context(|| k.into())?;
    Ok(turb_lti_sim::lsim_signals(&sys, input, None, turb_lti_sim::Interpolation::Foh)?)
}
