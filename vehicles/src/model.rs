//! A linear vehicle model: `x' = A x + B u + Bt x_g`, `y = C x + D u`, with the gust input
//! `x_g = [u_g v_g w_g p_g q_g r_g]` (ft/s, rad/s). It holds the control system `(A, B, C,
//! D)` as a [`StateSpace`] whose states, inputs and outputs carry names and units, the gust
//! matrix `Bt`, the trim condition and the provenance of every number; lookups go by name
//! ([`LinearVehicle::derivative`]). Model files (JSON, TOML) use the row layout of
//! [`VehicleFile`](crate::VehicleFile); every matrix is checked for size and finiteness on load.

use crate::error::{Result, VehicleError};
use crate::fidelity::Fidelity;
use std::collections::BTreeMap;
use turb_lti_sim::{Interpolation, Matrix, Signals, StateSpace, SystemNames, lsim_signals};

/// Names of the six gust inputs, in `Bt` column order.
pub const GUST_NAMES: [&str; 6] = ["u_g", "v_g", "w_g", "p_g", "q_g", "r_g"];

/// The channel names of gust signals, in the order of the gust matrix's columns (as
/// `turb_filters` records them).
pub const GUST_SIGNALS: [&str; 6] = ["u", "v", "w", "p", "q", "r"];

/// The nine rigid-body states of every hover model, in order, with their units: the states
/// a quasi-static model keeps.
pub const BODY_STATE_UNITS: [(&str, &str); 9] = [
    ("u", "ft/s"),
    ("v", "ft/s"),
    ("w", "ft/s"),
    ("p", "rad/s"),
    ("q", "rad/s"),
    ("r", "rad/s"),
    ("phi", "rad"),
    ("theta", "rad"),
    ("psi", "rad"),
];

/// The names of [`BODY_STATE_UNITS`].
pub const BODY_STATES: [&str; 9] = {
    let mut names = [""; 9];
    let mut i = 0;
    while i < 9 {
        names[i] = BODY_STATE_UNITS[i].0;
        i += 1;
    }
    names
};

/// A continuous-time linear vehicle model (hover or any trim) with a gust input matrix.
/// Built by [`LinearVehicle::new`] or from a [`VehicleFile`](crate::VehicleFile); every instance is checked
/// (named, continuous, finite, `Bt` n x 6).
#[derive(Debug, Clone, PartialEq)]
pub struct LinearVehicle {
    name: String,
    system: StateSpace,
    bt: Matrix,
    trim: BTreeMap<String, f64>,
    provenance: String,
    fidelity: Option<Fidelity>,
}

/// The names of a system that [`LinearVehicle::new`] has checked to carry them.
static UNNAMED: SystemNames =
    SystemNames { states: Vec::new(), inputs: Vec::new(), outputs: Vec::new() };

fn position(
    field: &'static str,
    kind: &str,
    list: &[(String, String)],
    name: &str,
) -> Result<usize> {
    list.iter().position(|(n, _)| n == name).ok_or_else(|| VehicleError::Field {
        field,
        problem: format!(
            "no {kind} '{name}' ({kind}s: {})",
            list.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>().join(", ")
        ),
    })
}

impl LinearVehicle {
    /// A vehicle from its control system `(A, B, C, D)` (continuous, with names and units
    /// on every state, input and output: [`StateSpace::named`]), the gust matrix `bt`
    /// (n x 6, columns `u_g v_g w_g p_g q_g r_g`, finite), the trim values (finite; units in
    /// the keys) and the provenance. Errors name the field.
    pub fn new(
        name: impl Into<String>,
        system: StateSpace,
        bt: Matrix,
        trim: BTreeMap<String, f64>,
        provenance: impl Into<String>,
    ) -> Result<Self> {
        if system.is_discrete() {
            return Err(VehicleError::Field {
                field: "system",
                problem: "a vehicle model is continuous-time".into(),
            });
        }
        if system.names().is_none() {
            return Err(VehicleError::Field {
                field: "system",
                problem: "every state, input and output needs a name and unit".into(),
            });
        }
        let n = system.n_states();
        if bt.nrows() != n || bt.ncols() != 6 {
            return Err(VehicleError::Field {
                field: "bt",
                problem: format!("{}x{}, expected {n}x6", bt.nrows(), bt.ncols()),
            });
        }
        for i in 0..n {
            if let Some(j) = (0..6).find(|&j| !bt[(i, j)].is_finite()) {
                return Err(VehicleError::Field {
                    field: "bt",
                    problem: format!("entry ({i}, {j}) is not finite"),
                });
            }
        }
        if let Some((k, v)) = trim.iter().find(|(_, v)| !v.is_finite()) {
            return Err(VehicleError::Field {
                field: "trim",
                problem: format!("{k} = {v} is not finite"),
            });
        }
        let provenance = provenance.into();
        Ok(Self { name: name.into(), system, bt, trim, provenance, fidelity: None })
    }

    /// The same vehicle with its provenance replaced (a control law appends its design).
    pub fn with_provenance(self, provenance: impl Into<String>) -> Self {
        Self { provenance: provenance.into(), ..self }
    }

    /// The same vehicle recording the fidelity level it was built at.
    pub fn with_fidelity(self, level: Fidelity) -> Self {
        Self { fidelity: Some(level), ..self }
    }

    /// The fidelity level it was built at: set by the hover builders
    /// ([`crate::HoverParts::at`]), read from a model file's provenance
    /// ([`crate::fidelity::FIDELITY_MARK`]), `None` for a model that records none. A
    /// derived model (closed loop, new gust matrix, m/s) keeps it; the 9-state reduction
    /// makes it quasi-static.
    pub fn fidelity(&self) -> Option<Fidelity> {
        self.fidelity
    }

    /// Model name (`uh60`, `nasa-quad`, ...).
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Where every number came from.
    pub fn provenance(&self) -> &str {
        &self.provenance
    }
    /// Trim condition: named values with units in the key (`thrust_lb`, `airspeed_ft_s`, ...).
    pub fn trim(&self) -> &BTreeMap<String, f64> {
        &self.trim
    }
    /// The control system `(A, B, C, D)`, named.
    pub fn system(&self) -> &StateSpace {
        &self.system
    }
    /// State matrix A, n x n.
    pub fn a(&self) -> &Matrix {
        self.system.a()
    }
    /// Control matrix B, n x m.
    pub fn b(&self) -> &Matrix {
        self.system.b()
    }
    /// Output matrix C, p x n.
    pub fn c(&self) -> &Matrix {
        self.system.c()
    }
    /// Feedthrough D, p x m.
    pub fn d(&self) -> &Matrix {
        self.system.d()
    }
    /// Gust matrix Bt, n x 6, columns `u_g v_g w_g p_g q_g r_g` ([`GUST_NAMES`]).
    pub fn bt(&self) -> &Matrix {
        &self.bt
    }
    fn names(&self) -> &SystemNames {
        self.system.names().unwrap_or(&UNNAMED)
    }
    /// `(name, unit)` of every state.
    pub fn states(&self) -> &[(String, String)] {
        &self.names().states
    }
    /// `(name, unit)` of every control input.
    pub fn inputs(&self) -> &[(String, String)] {
        &self.names().inputs
    }
    /// `(name, unit)` of every output.
    pub fn outputs(&self) -> &[(String, String)] {
        &self.names().outputs
    }
    /// The state names, in order.
    pub fn state_names(&self) -> Vec<&str> {
        self.states().iter().map(|(n, _)| n.as_str()).collect()
    }
    /// The control input names, in order.
    pub fn input_names(&self) -> Vec<&str> {
        self.inputs().iter().map(|(n, _)| n.as_str()).collect()
    }
    /// The output names, in order.
    pub fn output_names(&self) -> Vec<&str> {
        self.outputs().iter().map(|(n, _)| n.as_str()).collect()
    }
    /// The index of state `name` (an error listing the states if there is none).
    pub fn state_index(&self, name: &str) -> Result<usize> {
        position("state_names", "state", self.states(), name)
    }
    /// The index of control input `name`.
    pub fn input_index(&self, name: &str) -> Result<usize> {
        position("input_names", "input", self.inputs(), name)
    }
    /// Number of states.
    pub fn n_states(&self) -> usize {
        self.system.n_states()
    }
    /// Number of controls.
    pub fn n_inputs(&self) -> usize {
        self.system.n_inputs()
    }
    /// Number of outputs.
    pub fn n_outputs(&self) -> usize {
        self.system.n_outputs()
    }

    /// The stability derivative `dx_row'/dx_column` (the entry of A in the row of state
    /// `row` and the column of state `column`, by name: `derivative("q", "u")` is `M_u`), in
    /// the units of `row` per second per unit of `column`.
    pub fn derivative(&self, row: &str, column: &str) -> Result<f64> {
        Ok(self.a()[(self.state_index(row)?, self.state_index(column)?)])
    }
    /// The control derivative `dx_row'/du_input` (the entry of B: `control_derivative("q",
    /// "lon")` is `M_lon`), in the units of `row` per second per unit of `input`.
    pub fn control_derivative(&self, row: &str, input: &str) -> Result<f64> {
        Ok(self.b()[(self.state_index(row)?, self.input_index(input)?)])
    }

    /// The unit of the gust channels `u v w p q r` this vehicle takes: the unit of its `u`
    /// state (`ft/s` for every preset) and rad/s.
    pub fn gust_units(&self) -> [&str; 6] {
        let speed =
            self.states().iter().find(|(n, _)| n == "u").map_or("ft/s", |(_, u)| u.as_str());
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
        Ok(lsim_signals(&self.system, controls, None, Interpolation::Foh)?)
    }

    /// The system from gusts to outputs, `(A, Bt, C, 0)`, its inputs named `u v w p q r` in
    /// [`LinearVehicle::gust_units`].
    pub fn gust_system(&self) -> Result<StateSpace> {
        let zeros = Matrix::zeros(self.n_outputs(), 6);
        let sys = StateSpace::new(self.a().clone(), self.bt.clone(), self.c().clone(), zeros)?;
        let gusts =
            GUST_SIGNALS.iter().zip(self.gust_units()).map(|(n, u)| (n.to_string(), u.to_string()));
        let names = SystemNames { inputs: gusts.collect(), ..self.names().clone() };
        Ok(sys.named(names)?)
    }

    /// The same vehicle with the gust matrix replaced (n x 6, finite).
    pub fn with_gust_matrix(&self, bt: Matrix) -> Result<Self> {
        Self::new(&*self.name, self.system.clone(), bt, self.trim.clone(), &*self.provenance)
            .map(|v| Self { fidelity: self.fidelity, ..v })
    }

    /// The same vehicle with its velocity states and outputs in m/s instead of ft/s (every
    /// other unit kept; the gust inputs stay in ft/s and rad/s, as the model format fixes
    /// them). With `x_m = S x_ft`, `S` = 0.3048 on the ft/s states and 1 elsewhere, and `S_y`
    /// the same on the outputs: `A_m = S A S^-1`, `B_m = S B`, `Bt_m = S Bt`,
    /// `C_m = S_y C S^-1`, `D_m = S_y D`. The dynamics are the same; only the numbers that a
    /// units-dependent method (such as the unweighted ADE fit) sees change.
    pub fn with_velocities_in_m_s(&self) -> Result<Self> {
        const M_PER_FT: f64 = 0.3048;
        let ft = self.to_file();
        let scale = |u: &String| if u == "ft/s" { M_PER_FT } else { 1.0 };
        let s: Vec<f64> = ft.state_units.iter().map(scale).collect();
        let sy: Vec<f64> = ft.output_units.iter().map(scale).collect();
        let mut m = ft.clone();
        for (i, si) in s.iter().enumerate() {
            for (j, sj) in s.iter().enumerate() {
                m.a[i][j] = si * ft.a[i][j] / sj;
            }
            m.b[i].iter_mut().for_each(|x| *x *= si);
            m.bt[i].iter_mut().for_each(|x| *x *= si);
        }
        for (i, syi) in sy.iter().enumerate() {
            for (j, sj) in s.iter().enumerate() {
                m.c[i][j] = syi * ft.c[i][j] / sj;
            }
            m.d[i].iter_mut().for_each(|x| *x *= syi);
        }
        for u in m.state_units.iter_mut().chain(m.output_units.iter_mut()) {
            if u == "ft/s" {
                *u = "m/s".into();
            }
        }
        let v: Self = m.try_into()?;
        Ok(Self { fidelity: self.fidelity, ..v })
    }

    /// The same vehicle with `A` and `C` replaced by the closed loop `A - B K`, `C - D K`
    /// of the state feedback `u = -K x`.
    pub fn with_feedback(&self, k: &Matrix) -> Result<Self> {
        let closed = self.system.with_state_feedback(k)?;
        Self::new(&*self.name, closed, self.bt.clone(), self.trim.clone(), &*self.provenance)
            .map(|v| Self { fidelity: self.fidelity, ..v })
    }

    /// The quasi-static reduction onto the 9 hover body states [`BODY_STATES`]:
    /// every other state (rotor, inflow, servo, motor, delay, actuator) is residualized,
    /// `x_f = -A_ff^-1 (A_fs x_s + B_f u + Bt_f x_g)` (singular perturbation of the explicit
    /// model, so the acceleration coupling of the rotor equations is kept in A; static
    /// derivatives equal those of the quasi-static model). Outputs may not read the removed
    /// states where gusts reach them (that would need a gust feedthrough).
    pub fn reduce_to_body(&self) -> Result<Self> {
        let n = self.n_states();
        let body: Vec<usize> = BODY_STATES
            .iter()
            .map(|b| {
                self.state_index(b).map_err(|_| VehicleError::Field {
                    field: "state_names",
                    problem: format!(
                        "no state '{b}': the reduction keeps u v w p q r phi theta psi"
                    ),
                })
            })
            .collect::<Result<_>>()?;
        let fast: Vec<bool> = (0..n).map(|i| !body.contains(&i)).collect();
        let slow: Vec<usize> = (0..n).filter(|i| !fast[*i]).collect();
        let f_idx: Vec<usize> = (0..n).filter(|i| fast[*i]).collect();
        let d = crate::descriptor::Descriptor {
            e: Matrix::identity(n, n),
            a: self.a().clone(),
            b: self.b().clone(),
            g: self.bt.clone(),
        };
        let (a, b, g) = d.residualize(&fast, true)?.explicit()?;
        let (c, dd) = self.residualized_outputs(&slow, &f_idx)?;
        let pick = |list: &[(String, String)]| slow.iter().map(|&i| list[i].clone()).collect();
        let names = SystemNames { states: pick(self.states()), ..self.names().clone() };
        let system = StateSpace::new(a, b, c, dd)?.named(names)?;
        let provenance = format!(
            "{} Reduced to the 9 body states (quasi-static residualization).",
            self.provenance
        );
        Ok(Self::new(&*self.name, system, g, self.trim.clone(), provenance)?
            .with_fidelity(Fidelity::QuasiStatic))
    }

    /// `(C, D)` of the outputs with the fast states `f_idx` residualized,
    /// `y = C_s x_s + C_f x_f`, `x_f = -A_ff^-1 (A_fs x_s + B_f u + Bt_f x_g)`; an error if
    /// a gust would reach an output that way.
    fn residualized_outputs(&self, slow: &[usize], f_idx: &[usize]) -> Result<(Matrix, Matrix)> {
        let (a, b, c, d) = (self.a(), self.b(), self.c(), self.d());
        let (p, m, ns, nf) = (self.n_outputs(), self.n_inputs(), slow.len(), f_idx.len());
        let c_f = Matrix::from_fn(p, nf, |i, j| c[(i, f_idx[j])]);
        let a_ff = Matrix::from_fn(nf, nf, |i, j| a[(f_idx[i], f_idx[j])]);
        let rhs = Matrix::from_fn(nf, ns + m + 6, |i, j| {
            let r = f_idx[i];
            if j < ns {
                a[(r, slow[j])]
            } else if j < ns + m {
                b[(r, j - ns)]
            } else {
                self.bt[(r, j - ns - m)]
            }
        });
        let x = turb_lti_sim::matrix::solve(&a_ff, &rhs, "A_ff of the removed states")?;
        let cx = &c_f * &x;
        if (0..p).any(|i| (0..6).any(|j| cx[(i, ns + m + j)].abs() > 0.0)) {
            return Err(VehicleError::Field {
                field: "c",
                problem: "an output reads a removed state that gusts reach (no gust feedthrough)"
                    .into(),
            });
        }
        let c_s = Matrix::from_fn(p, ns, |i, j| c[(i, slow[j])] - cx[(i, j)]);
        let d_s = Matrix::from_fn(p, m, |i, j| d[(i, j)] - cx[(i, ns + j)]);
        Ok((c_s, d_s))
    }
}
