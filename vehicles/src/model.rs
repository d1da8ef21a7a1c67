//! A linear vehicle model as data: `x' = A x + B u + Bt x_g`, `y = C x + D u`, with the gust
//! input `x_g = [u_g v_g w_g p_g q_g r_g]` (ft/s, rad/s), names and units of every channel,
//! the trim condition and the provenance of every number. JSON and TOML through serde;
//! unknown fields are rejected and every matrix is checked for size and finiteness on load.

use crate::error::{Result, VehicleError};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use turb_lti_sim::state_space::pairs;
use turb_lti_sim::{
    Interpolation, Matrix, Signals, StateSpace, SystemNames, lsim_signals, matrix::to_rows,
};

/// Names of the six gust inputs, in `Bt` column order.
pub const GUST_NAMES: [&str; 6] = ["u_g", "v_g", "w_g", "p_g", "q_g", "r_g"];

/// The channel names of gust signals, in the order of the gust matrix's columns (as
/// `turb_filters` records them).
pub const GUST_SIGNALS: [&str; 6] = ["u", "v", "w", "p", "q", "r"];

/// A continuous-time linear vehicle model (hover or any trim) with a gust input matrix.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinearVehicle {
    /// Model name (`uh60`, `nasa-quad`, ...).
    pub name: String,
    /// State matrix, n x n, row-major.
    pub a: Vec<Vec<f64>>,
    /// Control matrix, n x m.
    pub b: Vec<Vec<f64>>,
    /// Output matrix, p x n.
    pub c: Vec<Vec<f64>>,
    /// Feedthrough, p x m.
    pub d: Vec<Vec<f64>>,
    /// Gust matrix, n x 6, for `[u_g v_g w_g p_g q_g r_g]`.
    pub bt: Vec<Vec<f64>>,
    /// State names (n).
    pub state_names: Vec<String>,
    /// State units (n), e.g. `ft/s`, `rad/s`, `rad`.
    pub state_units: Vec<String>,
    /// Control names (m).
    pub input_names: Vec<String>,
    /// Control units (m), e.g. `in`, `rad`, `rad/s`.
    pub input_units: Vec<String>,
    /// Output names (p).
    pub output_names: Vec<String>,
    /// Output units (p).
    pub output_units: Vec<String>,
    /// Trim condition: named values with units in the key (`thrust_lb`, `airspeed_ft_s`, ...).
    #[serde(default)]
    pub trim: BTreeMap<String, f64>,
    /// Where every number came from.
    pub provenance: String,
}

fn shape(field: &'static str, m: &[Vec<f64>], rows: usize, cols: usize) -> Result<()> {
    if m.len() != rows {
        return Err(VehicleError::Field {
            field,
            problem: format!("{} rows, expected {rows}", m.len()),
        });
    }
    for (i, r) in m.iter().enumerate() {
        if r.len() != cols {
            return Err(VehicleError::Field {
                field,
                problem: format!("row {i} has {} entries, expected {cols}", r.len()),
            });
        }
        if let Some(j) = r.iter().position(|v| !v.is_finite()) {
            return Err(VehicleError::Field {
                field,
                problem: format!("entry ({i}, {j}) is not finite"),
            });
        }
    }
    Ok(())
}

fn count(field: &'static str, v: &[String], n: usize) -> Result<()> {
    if v.len() != n {
        return Err(VehicleError::Field {
            field,
            problem: format!("{} names, expected {n}", v.len()),
        });
    }
    Ok(())
}

impl LinearVehicle {
    /// Number of states.
    pub fn n_states(&self) -> usize {
        self.a.len()
    }
    /// Number of controls.
    pub fn n_inputs(&self) -> usize {
        self.input_names.len()
    }

    /// Checks every size and entry; errors name the field.
    pub fn validate(&self) -> Result<()> {
        let n = self.a.len();
        let m = self.input_names.len();
        let p = self.output_names.len();
        shape("a", &self.a, n, n)?;
        shape("b", &self.b, n, m)?;
        shape("c", &self.c, p, n)?;
        shape("d", &self.d, p, m)?;
        shape("bt", &self.bt, n, 6)?;
        count("state_names", &self.state_names, n)?;
        count("state_units", &self.state_units, n)?;
        count("input_units", &self.input_units, m)?;
        count("output_units", &self.output_units, p)?;
        if let Some((k, v)) = self.trim.iter().find(|(_, v)| !v.is_finite()) {
            return Err(VehicleError::Field {
                field: "trim",
                problem: format!("{k} = {v} is not finite"),
            });
        }
        Ok(())
    }

    /// Parses JSON and validates.
    pub fn from_json(text: &str) -> Result<Self> {
        let v: Self = serde_json::from_str(text).map_err(|e| VehicleError::Parse(e.to_string()))?;
        v.validate()?;
        Ok(v)
    }

    /// Parses TOML and validates.
    pub fn from_toml(text: &str) -> Result<Self> {
        let v: Self = toml::from_str(text).map_err(|e| {
            VehicleError::Parse(e.to_string().lines().map(str::trim).collect::<Vec<_>>().join(" "))
        })?;
        v.validate()?;
        Ok(v)
    }

    /// Pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("finite numbers serialize") + "\n"
    }

    /// TOML.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a vehicle serializes to TOML")
    }

    /// `(A, B, C, D)` as a continuous state-space system (controls as inputs).
    pub fn state_space(&self) -> Result<StateSpace> {
        let sys = StateSpace::from_rows(&self.a, &self.b, &self.c, &self.d, None)?;
        self.name_system(sys, pairs(&self.input_names, &self.input_units))
    }

    /// The gust matrix.
    pub fn bt_matrix(&self) -> Matrix {
        Matrix::from_fn(self.a.len(), 6, |i, j| self.bt[i][j])
    }

    /// The stability derivative `dx_row'/dx_column` (the entry of A in the row of state
    /// `row` and the column of state `column`, by name: `derivative("q", "u")` is `M_u`), in
    /// the units of `row` per second per unit of `column`.
    pub fn derivative(&self, row: &str, column: &str) -> Result<f64> {
        let index = |name: &str| {
            self.state_names.iter().position(|s| s == name).ok_or_else(|| VehicleError::Field {
                field: "state_names",
                problem: format!("no state '{name}' (states: {})", self.state_names.join(", ")),
            })
        };
        Ok(self.a[index(row)?][index(column)?])
    }

    /// The unit of the gust channels `u v w p q r` this vehicle takes: the unit of its `u`
    /// state (`ft/s` for every preset) and rad/s.
    pub fn gust_units(&self) -> [&str; 6] {
        let speed = self
            .state_names
            .iter()
            .position(|n| n == "u")
            .and_then(|i| self.state_units.get(i))
            .map_or("ft/s", String::as_str);
        [speed, speed, speed, "rad/s", "rad/s", "rad/s"]
    }

    /// The outputs driven by the gust signals `gusts` (channels `u v w p q r`, in
    /// [`LinearVehicle::gust_units`], any others ignored) through `(A, Bt, C, 0)`, inputs
    /// linear between samples: the outputs as signals, named and in units as the vehicle's.
    pub fn gust_response(&self, gusts: &Signals) -> Result<Signals> {
        Ok(lsim_signals(&self.gust_system()?, gusts, None, Interpolation::Foh)?)
    }

    /// The outputs driven by the control signals `controls` (channels named as the inputs,
    /// in their units) through `(A, B, C, D)`, inputs linear between samples.
    pub fn control_response(&self, controls: &Signals) -> Result<Signals> {
        Ok(lsim_signals(&self.state_space()?, controls, None, Interpolation::Foh)?)
    }

    /// The system from gusts to outputs, `(A, Bt, C, 0)`.
    pub fn gust_system(&self) -> Result<StateSpace> {
        let p = self.c.len();
        let zeros = vec![vec![0.0; 6]; p];
        let sys = StateSpace::from_rows(&self.a, &self.bt, &self.c, &zeros, None)?;
        let gusts =
            GUST_SIGNALS.iter().zip(self.gust_units()).map(|(n, u)| (n.to_string(), u.to_string()));
        self.name_system(sys, gusts.collect())
    }

    /// `sys` with the vehicle's state and output names and the given inputs, when every
    /// name has its unit (a model file may leave units out: the system is then unnamed).
    fn name_system(&self, sys: StateSpace, inputs: Vec<(String, String)>) -> Result<StateSpace> {
        let names = SystemNames {
            states: pairs(&self.state_names, &self.state_units),
            inputs,
            outputs: pairs(&self.output_names, &self.output_units),
        };
        let complete = names.states.len() == sys.n_states()
            && names.inputs.len() == sys.n_inputs()
            && names.outputs.len() == sys.n_outputs();
        Ok(if complete { sys.named(names)? } else { sys })
    }

    /// The quasi-static reduction onto the 9 hover body states `u v w p q r phi theta psi`:
    /// every other state (rotor, inflow, servo, motor, delay, actuator) is residualized,
    /// `x_f = -A_ff^-1 (A_fs x_s + B_f u + Bt_f x_g)` (singular perturbation of the explicit
    /// model, so the acceleration coupling of the rotor equations is kept in A; static
    /// derivatives equal those of the quasi-static model). Outputs may not read the removed
    /// states where gusts reach them (that would need a gust feedthrough).
    pub fn reduce_to_body(&self) -> Result<Self> {
        const BODY: [&str; 9] = ["u", "v", "w", "p", "q", "r", "phi", "theta", "psi"];
        let n = self.n_states();
        let idx: Vec<usize> = BODY
            .iter()
            .map(|b| {
                self.state_names.iter().position(|s| s == b).ok_or_else(|| VehicleError::Field {
                    field: "state_names",
                    problem: format!(
                        "no state '{b}': the reduction keeps u v w p q r phi theta psi"
                    ),
                })
            })
            .collect::<Result<_>>()?;
        let fast: Vec<bool> = (0..n).map(|i| !idx.contains(&i)).collect();
        let m = self.n_inputs();
        let mat = |rows: &[Vec<f64>], c: usize| Matrix::from_fn(rows.len(), c, |i, j| rows[i][j]);
        let d = crate::descriptor::Descriptor {
            e: Matrix::identity(n, n),
            a: mat(&self.a, n),
            b: mat(&self.b, m),
            g: mat(&self.bt, 6),
        };
        // the body states in the model's order
        let slow: Vec<usize> = (0..n).filter(|i| !fast[*i]).collect();
        let reduced = d.residualize(&fast, true)?;
        let (a, b, g) = reduced.explicit()?;
        // outputs: y = C_s x_s + C_f x_f
        let f_idx: Vec<usize> = (0..n).filter(|i| fast[*i]).collect();
        let p = self.c.len();
        let c_f = Matrix::from_fn(p, f_idx.len(), |i, j| self.c[i][f_idx[j]]);
        let a_ff = Matrix::from_fn(f_idx.len(), f_idx.len(), |i, j| self.a[f_idx[i]][f_idx[j]]);
        let rhs = Matrix::from_fn(f_idx.len(), slow.len() + m + 6, |i, j| {
            let r = f_idx[i];
            if j < slow.len() {
                self.a[r][slow[j]]
            } else if j < slow.len() + m {
                self.b[r][j - slow.len()]
            } else {
                self.bt[r][j - slow.len() - m]
            }
        });
        let x = turb_lti_sim::matrix::solve(&a_ff, &rhs, "A_ff of the removed states")?;
        let cx = &c_f * &x;
        if (0..p).any(|i| (0..6).any(|j| cx[(i, slow.len() + m + j)].abs() > 0.0)) {
            return Err(VehicleError::Field {
                field: "c",
                problem: "an output reads a removed state that gusts reach (no gust feedthrough)"
                    .into(),
            });
        }
        let mut v = self.clone();
        v.a = to_rows(&a);
        v.b = to_rows(&b);
        v.bt = to_rows(&g);
        v.c = (0..p)
            .map(|i| (0..slow.len()).map(|j| self.c[i][slow[j]] - cx[(i, j)]).collect())
            .collect();
        v.d = (0..p)
            .map(|i| (0..m).map(|j| self.d[i][j] - cx[(i, slow.len() + j)]).collect())
            .collect();
        v.state_names = slow.iter().map(|&i| self.state_names[i].clone()).collect();
        v.state_units = slow.iter().map(|&i| self.state_units[i].clone()).collect();
        v.provenance = format!(
            "{} Reduced to the 9 body states (quasi-static residualization).",
            self.provenance
        );
        v.validate()?;
        Ok(v)
    }

    /// The same vehicle with `A` and `C` replaced by the closed loop `A - B K`, `C - D K`
    /// of the state feedback `u = -K x`.
    pub fn with_feedback(&self, k: &Matrix) -> Result<Self> {
        let cl = self.state_space()?.with_state_feedback(k)?;
        let mut v = self.clone();
        v.a = to_rows(cl.a());
        v.c = to_rows(cl.c());
        Ok(v)
    }
}
