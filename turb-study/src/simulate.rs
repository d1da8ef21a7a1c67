//! Simulations: a vehicle's closed loop driven by a source.
//!
//! Simulations interpolate their inputs first-order (FOH, as `turb simulate`), so an ADE
//! series, being a fixed linear combination of the CETI samples, drives the vehicle exactly
//! as `Bt x_t` would between samples: a CETI / ADE difference is the mapping's, not the
//! integrator's.

use crate::error::{Context, Result, StudyError};
use crate::schema::Simulation;
use crate::series::Series;
use crate::vehicles::StudyVehicle;
use turb_lti_sim::{Interpolation, lsim, matrix::to_rows};

/// The outputs of vehicle `veh` (closed loop) driven by `input`: through its control inputs
/// when the source is a CETI (`is_ceti`), else through the open loop's gust matrix of the
/// simulation's variant (feedback changes A and C, not Bt).
pub fn simulate(
    k: &str,
    sim: &Simulation,
    input: &Series,
    is_ceti: bool,
    veh: &StudyVehicle,
) -> Result<Series> {
    let sys = if is_ceti {
        if input.names != veh.closed.input_names {
            return Err(StudyError::Invalid(format!(
                "simulations.{k}: the CETI channels ({}) are not the inputs of vehicle '{}' ({})",
                input.names.join(", "),
                sim.vehicle,
                veh.closed.input_names.join(", ")
            )));
        }
        veh.closed.state_space().context(|| k.into())?
    } else {
        let mut v = veh.closed.clone();
        let variant = sim.bt.unwrap_or(turb_ade::BtVariant::Physics);
        v.bt = to_rows(&turb_ade::gust_matrix(&veh.open, variant));
        v.gust_system().context(|| k.into())?
    };
    let m = input.columns.len();
    let nt = input.time.len();
    let mut u = vec![0.0; nt * m];
    for (j, c) in input.columns.iter().enumerate() {
        for (i, x) in c.iter().enumerate() {
            u[i * m + j] = *x;
        }
    }
    let r = lsim(&sys, &u, &input.time, None, Interpolation::Foh)?;
    Ok(Series {
        time: input.time.clone(),
        names: veh.closed.output_names.clone(),
        units: veh.closed.output_units.clone(),
        columns: (0..sys.n_outputs()).map(|j| r.output_column(j)).collect(),
    })
}
