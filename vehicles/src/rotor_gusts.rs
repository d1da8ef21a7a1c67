//! Per-rotor gust inputs: the turbulence at each rotor's hub, for a vehicle flown through a
//! field that differs across it (`docs/spatial-turbulence.md` section 8).
//!
//! The point model gives every rotor the hub velocity through the air
//! `v - v_g + (omega - omega_g) x r_hub`: one gust `v_g` at the centre of gravity and the
//! rotational gust `omega_g` standing in for its gradient across the vehicle (the MIL
//! `p_g, q_g, r_g`). With per-rotor inputs rotor `i` sees instead
//!
//! ```text
//! v_hub,i = v + omega x r_i - v_i,     v_i = (u_i, v_i, w_i) at its hub (ft/s, body axes)
//! ```
//!
//! which enters its own thrust, flapping and inflow equations through the hub advance
//! ratios `mu` (`crate::dynamics`); the air-relative rates of its flapping equations keep
//! `omega` alone (a per-rotor field has no rotation within a disc). The gust matrix of these
//! inputs, `G_rot` (n x 3N, columns `u_LABEL v_LABEL w_LABEL` per rotor), comes from the same
//! equations as `Bt`: the full model is built with both gust blocks, and each level
//! residualizes them alike. Because `v_g` and `v_i` enter every hub equation in the same
//! place, a field uniform over the rotors is the point model without rotational gusts:
//!
//! ```text
//! sum_i G_rot[:, 3 i + j] = Bt[:, j],  j = 0, 1, 2   (to round-off; tested)
//! ```

use crate::error::{Result, VehicleError};
use crate::fidelity::Fidelity;
use crate::model::LinearVehicle;
use turb_lti_sim::{Matrix, StateSpace, SystemNames};

/// A rotor hub: its label (the state-name prefix, e.g. `rotor1`) and its position from the
/// centre of gravity, ft, body axes (x forward, y right, z down).
#[derive(Debug, Clone, PartialEq)]
pub struct Hub {
    /// The rotor's label.
    pub label: String,
    /// Hub position, ft, body axes.
    pub position_ft: [f64; 3],
}

/// The per-rotor gust inputs of a hover model (module docs): the hubs and the gust matrix
/// `G_rot` over the model's states.
#[derive(Debug, Clone, PartialEq)]
pub struct RotorGusts {
    hubs: Vec<Hub>,
    states: Vec<(String, String)>,
    matrix: Matrix,
    level: Fidelity,
}

impl RotorGusts {
    /// Checks the shapes (`matrix` states x 3 hubs, finite).
    pub(crate) fn new(
        hubs: Vec<Hub>,
        states: Vec<(String, String)>,
        matrix: Matrix,
        level: Fidelity,
    ) -> Result<Self> {
        if matrix.nrows() != states.len() || matrix.ncols() != 3 * hubs.len() {
            return Err(VehicleError::Field {
                field: "rotor_gusts",
                problem: format!(
                    "{}x{}, expected {}x{}",
                    matrix.nrows(),
                    matrix.ncols(),
                    states.len(),
                    3 * hubs.len()
                ),
            });
        }
        let bad = (0..matrix.nrows())
            .flat_map(|i| (0..matrix.ncols()).map(move |j| (i, j)))
            .find(|&(i, j)| !matrix[(i, j)].is_finite());
        if let Some((i, j)) = bad {
            return Err(VehicleError::Field {
                field: "rotor_gusts",
                problem: format!("entry ({i}, {j}) is not finite"),
            });
        }
        Ok(Self { hubs, states, matrix, level })
    }

    /// The rotor hubs, in column order.
    pub fn hubs(&self) -> &[Hub] {
        &self.hubs
    }

    /// `G_rot`, n x 3N: column `3 i + j` is the state derivatives per ft/s of rotor i's
    /// gust along body axis j (`u`, `v`, `w`).
    pub fn matrix(&self) -> &Matrix {
        &self.matrix
    }

    /// `(name, unit)` of the states the rows belong to.
    pub fn states(&self) -> &[(String, String)] {
        &self.states
    }

    /// The fidelity level of the model the matrix belongs to.
    pub fn level(&self) -> Fidelity {
        self.level
    }

    /// The input names `u_LABEL, v_LABEL, w_LABEL` per rotor, in column order, with their
    /// unit (ft/s).
    pub fn inputs(&self) -> Vec<(String, String)> {
        self.hubs
            .iter()
            .flat_map(|h| ["u", "v", "w"].map(|c| (format!("{c}_{}", h.label), "ft/s".into())))
            .collect()
    }

    /// The columns of a field uniform over the rotors: `sum_i G_rot[:, 3 i + j]` (n x 3),
    /// which equals the first three columns of the point model's `Bt`.
    pub fn uniform(&self) -> Matrix {
        Matrix::from_fn(self.matrix.nrows(), 3, |r, j| {
            (0..self.hubs.len()).map(|i| self.matrix[(r, 3 * i + j)]).sum()
        })
    }

    /// The system from the per-rotor gusts to the outputs of `vehicle`, `(A, G_rot, C, 0)`,
    /// inputs named as [`RotorGusts::inputs`]. `vehicle` is the model these inputs were
    /// built for or one derived from it by state feedback (a closed loop): its states must
    /// be these, by name and unit, in order.
    pub fn gust_system(&self, vehicle: &LinearVehicle) -> Result<StateSpace> {
        if vehicle.states() != self.states.as_slice() {
            return Err(VehicleError::Field {
                field: "rotor_gusts",
                problem: format!(
                    "the vehicle's states ({}) are not those of the per-rotor inputs ({})",
                    vehicle.state_names().join(", "),
                    self.states.iter().map(|s| s.0.as_str()).collect::<Vec<_>>().join(", ")
                ),
            });
        }
        let zeros = Matrix::zeros(vehicle.n_outputs(), self.matrix.ncols());
        let sys =
            StateSpace::new(vehicle.a().clone(), self.matrix.clone(), vehicle.c().clone(), zeros)?;
        let names = SystemNames {
            states: self.states.clone(),
            inputs: self.inputs(),
            outputs: vehicle.outputs().to_vec(),
        };
        Ok(sys.named(names)?)
    }
}
