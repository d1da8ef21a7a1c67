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
//!
//! **Disk rates** (blade-element inputs, `docs/spatial-turbulence.md` section 10). A field
//! that varies across one disk reaches its blades through the first harmonics of its normal
//! velocity; to first order in the disk's size that is a rotation of the air over that disk
//! alone, `omega_i = (p_i, q_i, r_i)` (rad/s, body axes), which enters rotor i's blade
//! aerodynamics where `omega_g` enters the point model's (the flap moments and the inflow's
//! first harmonics through the rates in its disk's plane, `pbar_a, qbar_a`), and not its
//! hub velocity. For a disk in the body x-y plane only `p_i, q_i` act; `r_i` is the in-plane
//! rate of a disk in the x-z plane (a tail rotor). `G_disk` (n x 3N, columns `p_LABEL
//! q_LABEL r_LABEL`) is built as `G_rot` is. A field that is uniform plus a rigid rotation
//! `v_g + omega_g x r` gives every hub `v_g + omega_g x r_i` and every disk `omega_g`, and
//! then the point model:
//!
//! ```text
//! sum_i [G_rot,i (e_k x r_i) + G_disk[:, 3 i + k]] = Bt[:, 3 + k],   k = 0 (p), 1 (q), 2 (r)
//! ```
//!
//! (tested at every level of every preset).

use crate::error::{Result, VehicleError};
use crate::fidelity::Fidelity;
use crate::model::LinearVehicle;
use turb_lti_sim::{Matrix, StateSpace, SystemNames};

/// A rotor hub: its label (the state-name prefix, e.g. `rotor1`), its position from the
/// centre of gravity (ft, body axes: x forward, y right, z down) and the rotor's disk, for
/// sampling a field at its blades.
#[derive(Debug, Clone, PartialEq)]
pub struct Hub {
    /// The rotor's label.
    pub label: String,
    /// Hub position, ft, body axes.
    pub position_ft: [f64; 3],
    /// Rotor radius, ft.
    pub radius_ft: f64,
    /// Blades.
    pub blades: u32,
    /// The thrust direction at trim, body axes, unit (`-z` for a level disk).
    pub thrust_axis: [f64; 3],
    /// The rotor's angular velocity, body axes, rad/s: `Omega` along the thrust axis for a
    /// counter-clockwise rotor, against it for a clockwise one.
    pub angular_velocity_rad_s: [f64; 3],
}

/// The per-rotor gust inputs of a hover model (module docs): the hubs and the gust matrix
/// `G_rot` over the model's states.
#[derive(Debug, Clone, PartialEq)]
pub struct RotorGusts {
    hubs: Vec<Hub>,
    states: Vec<(String, String)>,
    matrix: Matrix,
    disk: Matrix,
    level: Fidelity,
}

impl RotorGusts {
    /// Checks the shapes (`matrix` and `disk` states x 3 hubs, finite).
    pub(crate) fn new(
        hubs: Vec<Hub>,
        states: Vec<(String, String)>,
        (matrix, disk): (Matrix, Matrix),
        level: Fidelity,
    ) -> Result<Self> {
        for (m, per) in [(&matrix, 3), (&disk, 3)] {
            if m.nrows() != states.len() || m.ncols() != per * hubs.len() {
                return Err(VehicleError::Field {
                    field: "rotor_gusts",
                    problem: format!(
                        "{}x{}, expected {}x{}",
                        m.nrows(),
                        m.ncols(),
                        states.len(),
                        per * hubs.len()
                    ),
                });
            }
            let bad = (0..m.nrows())
                .flat_map(|i| (0..m.ncols()).map(move |j| (i, j)))
                .find(|&(i, j)| !m[(i, j)].is_finite());
            if let Some((i, j)) = bad {
                return Err(VehicleError::Field {
                    field: "rotor_gusts",
                    problem: format!("entry ({i}, {j}) is not finite"),
                });
            }
        }
        Ok(Self { hubs, states, matrix, disk, level })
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

    /// `G_disk`, n x 3N: column `3 i + k` is the state derivatives per rad/s of rotor i's
    /// disk rate about body axis k (`p`, `q`, `r`; module docs).
    pub fn disk_matrix(&self) -> &Matrix {
        &self.disk
    }

    /// The disk-rate input names `p_LABEL, q_LABEL, r_LABEL` per rotor, in column order,
    /// with their unit (rad/s).
    pub fn disk_inputs(&self) -> Vec<(String, String)> {
        self.hubs
            .iter()
            .flat_map(|h| ["p", "q", "r"].map(|c| (format!("{c}_{}", h.label), "rad/s".into())))
            .collect()
    }

    /// The columns of a field that is uniform plus a rigid rotation of the air
    /// (`u v w p q r`, n x 6): the hub and disk columns combined as the module docs' identity
    /// does, which equals the point model's `Bt`.
    pub fn rigid_field(&self) -> Matrix {
        Matrix::from_fn(self.matrix.nrows(), 6, |row, j| {
            let mut sum = 0.0;
            for (i, h) in self.hubs.iter().enumerate() {
                let r = h.position_ft;
                // the hub velocity of a unit u v w, or of a unit rate about axis j - 3: e x r
                let v = match j {
                    0..=2 => std::array::from_fn(|c| f64::from(c == j)),
                    3 => [0.0, -r[2], r[1]],
                    4 => [r[2], 0.0, -r[0]],
                    _ => [-r[1], r[0], 0.0],
                };
                sum += (0..3).map(|c| self.matrix[(row, 3 * i + c)] * v[c]).sum::<f64>();
                if j >= 3 {
                    sum += self.disk[(row, 3 * i + j - 3)];
                }
            }
            sum
        })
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

    /// The system from the blade-element inputs to the outputs of `vehicle` (the states
    /// checked as [`RotorGusts::gust_system`] does): `(A, [G_rot G_disk], C, 0)`, inputs the
    /// hubs' `u v w` ([`RotorGusts::inputs`]) and then the disks' `p q r`
    /// ([`RotorGusts::disk_inputs`]).
    pub fn blade_element_system(&self, vehicle: &LinearVehicle) -> Result<StateSpace> {
        self.gust_system(vehicle)?;
        let (n, h) = (self.matrix.nrows(), self.matrix.ncols());
        let g = Matrix::from_fn(n, h + self.disk.ncols(), |r, c| {
            if c < h { self.matrix[(r, c)] } else { self.disk[(r, c - h)] }
        });
        let zeros = Matrix::zeros(vehicle.n_outputs(), g.ncols());
        let sys = StateSpace::new(vehicle.a().clone(), g, vehicle.c().clone(), zeros)?;
        let mut inputs = self.inputs();
        inputs.extend(self.disk_inputs());
        let names = SystemNames {
            states: self.states.clone(),
            inputs,
            outputs: vehicle.outputs().to_vec(),
        };
        Ok(sys.named(names)?)
    }
}
