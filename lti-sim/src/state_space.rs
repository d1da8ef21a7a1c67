//! State-space systems `x' = A x + B u, y = C x + D u` (continuous) and
//! `x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k]` (discrete, sample time `dt` in s).

use crate::error::{LtiError, Result};
use crate::matrix::{
    Matrix, check_finite, check_positive, check_shape, eye, from_rows, put, solve,
};
use faer::{Mat, c64};

/// A linear time-invariant system in state-space form, continuous (`dt == None`) or
/// discrete with sample time `dt` seconds.
///
/// Dimensions: `A` is n x n, `B` n x m, `C` p x n, `D` p x m (n states, m inputs, p outputs).
/// Construction validates shapes and finiteness, so every `StateSpace` is well formed.
///
/// A system may carry the names and units of its states, inputs and outputs (as
/// python-control's systems do): [`StateSpace::named`]. A simulation of
/// [`Signals`](turb_signals::Signals)
/// ([`crate::lsim_signals`]) then reads its inputs by name, checks their units, and names its
/// outputs. State feedback ([`StateSpace::with_state_feedback`]), [`StateSpace::select`] and
/// [`crate::c2d()`] keep the names (after FOH or Tustin the states are that method's
/// transformed states under the same names, as python-control's `sample_system` keeps them);
/// interconnections (`series`, `parallel`, `feedback`) make unnamed systems.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    a: Matrix,
    b: Matrix,
    c: Matrix,
    d: Matrix,
    dt: Option<f64>,
    names: Option<Box<SystemNames>>,
}

/// Names and units of a system's channels, one `(name, unit)` pair per channel.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SystemNames {
    /// The states.
    pub states: Vec<(String, String)>,
    /// The inputs.
    pub inputs: Vec<(String, String)>,
    /// The outputs.
    pub outputs: Vec<(String, String)>,
}

/// `(name, unit)` pairs from parallel lists.
pub fn pairs(names: &[String], units: &[String]) -> Vec<(String, String)> {
    names.iter().cloned().zip(units.iter().cloned()).collect()
}

impl StateSpace {
    /// A continuous-time system. Errors name the matrix whose shape or entries are wrong.
    pub fn new(a: Matrix, b: Matrix, c: Matrix, d: Matrix) -> Result<Self> {
        Self::build(a, b, c, d, None)
    }

    /// A discrete-time system with sample time `dt` > 0 seconds.
    pub fn new_discrete(a: Matrix, b: Matrix, c: Matrix, d: Matrix, dt: f64) -> Result<Self> {
        check_positive("dt", dt)?;
        Self::build(a, b, c, d, Some(dt))
    }

    /// Builds from row-major nested rows, as in the JSON model format; `dt = None` is
    /// continuous. The numbers of inputs and outputs are read from `d` when `b` or `c`
    /// have no rows or columns to tell.
    pub fn from_rows(
        a: &[Vec<f64>],
        b: &[Vec<f64>],
        c: &[Vec<f64>],
        d: &[Vec<f64>],
        dt: Option<f64>,
    ) -> Result<Self> {
        let n = a.len();
        let m = b.first().map(Vec::len).or_else(|| d.first().map(Vec::len)).unwrap_or(0);
        let p = if c.is_empty() { d.len() } else { c.len() };
        let a = from_rows("a", a, n)?;
        let b = from_rows("b", b, m)?;
        let c = from_rows("c", c, n)?;
        let d =
            if d.is_empty() && p * m == 0 { Matrix::zeros(p, m) } else { from_rows("d", d, m)? };
        match dt {
            None => Self::new(a, b, c, d),
            Some(dt) => Self::new_discrete(a, b, c, d, dt),
        }
    }

    fn build(a: Matrix, b: Matrix, c: Matrix, d: Matrix, dt: Option<f64>) -> Result<Self> {
        let n = a.nrows();
        check_shape("a", &a, n, n)?;
        let m = b.ncols();
        check_shape("b", &b, n, m)?;
        let p = c.nrows();
        check_shape("c", &c, p, n)?;
        check_shape("d", &d, p, m)?;
        for (name, mat) in [("a", &a), ("b", &b), ("c", &c), ("d", &d)] {
            check_finite(name, mat)?;
        }
        Ok(Self { a, b, c, d, dt, names: None })
    }

    /// The system with its channels named: one `(name, unit)` pair per state, input and
    /// output (a count that differs is an error naming the list).
    pub fn named(mut self, names: SystemNames) -> Result<Self> {
        for (what, list, count) in [
            ("state names", &names.states, self.n_states()),
            ("input names", &names.inputs, self.n_inputs()),
            ("output names", &names.outputs, self.n_outputs()),
        ] {
            if list.len() != count {
                return Err(LtiError::Dimension {
                    name: what,
                    expected: count.to_string(),
                    got: list.len().to_string(),
                });
            }
        }
        self.names = Some(Box::new(names));
        Ok(self)
    }

    /// The channel names and units, if the system carries them.
    pub fn names(&self) -> Option<&SystemNames> {
        self.names.as_deref()
    }

    /// State matrix A (n x n).
    pub fn a(&self) -> &Matrix {
        &self.a
    }
    /// Input matrix B (n x m).
    pub fn b(&self) -> &Matrix {
        &self.b
    }
    /// Output matrix C (p x n).
    pub fn c(&self) -> &Matrix {
        &self.c
    }
    /// Feedthrough matrix D (p x m).
    pub fn d(&self) -> &Matrix {
        &self.d
    }
    /// Sample time in seconds, `None` for a continuous system.
    pub fn dt(&self) -> Option<f64> {
        self.dt
    }
    /// True for a discrete-time system.
    pub fn is_discrete(&self) -> bool {
        self.dt.is_some()
    }
    /// Number of states n.
    pub fn n_states(&self) -> usize {
        self.a.nrows()
    }
    /// Number of inputs m.
    pub fn n_inputs(&self) -> usize {
        self.b.ncols()
    }
    /// Number of outputs p.
    pub fn n_outputs(&self) -> usize {
        self.c.nrows()
    }

    /// Poles: the eigenvalues of A (rad/s for continuous, z-plane for discrete), in the order
    /// faer's eigensolver returns them.
    pub fn poles(&self) -> Result<Vec<c64>> {
        eigenvalues(&self.a)
    }

    /// Asymptotic stability: all poles with real part < 0 (continuous) or |z| < 1 (discrete).
    pub fn is_stable(&self) -> Result<bool> {
        let poles = self.poles()?;
        Ok(match self.dt {
            None => poles.iter().all(|p| p.re < 0.0),
            Some(_) => poles.iter().all(|p| p.norm() < 1.0),
        })
    }

    /// Steady-state gain: `D - C A^-1 B` (continuous) or `D + C (I - A)^-1 B` (discrete).
    /// A pole at s = 0 (z = 1) is an error ([`LtiError::Singular`]).
    pub fn dc_gain(&self) -> Result<Matrix> {
        let n = self.n_states();
        let (mat, sign) = match self.dt {
            None => (self.a.clone(), -1.0),
            Some(_) => (&eye(n) - &self.a, 1.0),
        };
        let x = solve(&mat, &self.b, "A (continuous) or I - A (discrete) for the DC gain")?;
        let cx = &self.c * &x;
        Ok(Mat::from_fn(self.n_outputs(), self.n_inputs(), |i, j| {
            self.d[(i, j)] + sign * cx[(i, j)]
        }))
    }

    /// Frequency response `H = C (s I - A)^-1 B + D` at `s = j omega` (continuous) or
    /// `z = exp(j omega dt)` (discrete), one p x m complex matrix per frequency.
    /// `omega` in rad/s. A frequency that hits a pole is an error.
    pub fn freq_response(&self, omega_rad_s: &[f64]) -> Result<Vec<Mat<c64>>> {
        use faer::linalg::solvers::Solve;
        crate::matrix::check_finite_slice("omega", omega_rad_s)?;
        let n = self.n_states();
        let (p, m) = (self.n_outputs(), self.n_inputs());
        let bc = Mat::from_fn(n, m, |i, j| c64::new(self.b[(i, j)], 0.0));
        let mut out = Vec::with_capacity(omega_rad_s.len());
        for &w in omega_rad_s {
            let s = match self.dt {
                None => c64::new(0.0, w),
                Some(dt) => c64::new((w * dt).cos(), (w * dt).sin()),
            };
            let x = if n == 0 {
                Mat::<c64>::zeros(0, m)
            } else {
                let si_a = Mat::from_fn(n, n, |i, j| {
                    let diag = if i == j { s } else { c64::new(0.0, 0.0) };
                    diag - c64::new(self.a[(i, j)], 0.0)
                });
                let x = si_a.partial_piv_lu().solve(&bc);
                if x.col_iter().any(|c| c.iter().any(|v| !v.re.is_finite() || !v.im.is_finite())) {
                    return Err(LtiError::Singular { what: "s I - A at a pole" });
                }
                x
            };
            let h = Mat::from_fn(p, m, |i, j| {
                let mut acc = c64::new(self.d[(i, j)], 0.0);
                for k in 0..n {
                    acc += x[(k, j)] * self.c[(i, k)];
                }
                acc
            });
            out.push(h);
        }
        Ok(out)
    }

    /// Invariant (transmission) zeros of a square system (p == m): the finite generalized
    /// eigenvalues of the pencil `([[A, B], [C, D]], [[I, 0], [0, 0]])`.
    pub fn zeros(&self) -> Result<Vec<c64>> {
        let (n, m, p) = (self.n_states(), self.n_inputs(), self.n_outputs());
        if m != p {
            return Err(LtiError::Dimension {
                name: "zeros",
                expected: "a square system (inputs == outputs)".into(),
                got: format!("{p} outputs x {m} inputs"),
            });
        }
        if n == 0 {
            return Ok(Vec::new());
        }
        let k = n + m;
        let mut big = Matrix::zeros(k, k);
        put(&mut big, 0, 0, &self.a);
        put(&mut big, 0, n, &self.b);
        put(&mut big, n, 0, &self.c);
        put(&mut big, n, n, &self.d);
        let mut e = Matrix::zeros(k, k);
        put(&mut e, 0, 0, &eye(n));
        let gev = faer::linalg::solvers::GeneralizedEigen::new_from_real(big.as_ref(), e.as_ref())
            .map_err(|_| LtiError::NoConvergence("generalized eigenvalues for zeros"))?;
        let (sa, sb) = (gev.S_a(), gev.S_b());
        let scale = crate::matrix::norm_1(&big).max(1.0);
        let mut zs = Vec::new();
        for i in 0..k {
            let (alpha, beta) = (sa[i], sb[i]);
            if beta.norm() > 1e3 * f64::EPSILON * scale.max(alpha.norm()) {
                zs.push(alpha / beta);
            }
        }
        Ok(zs)
    }

    /// Series connection `self` then `next`: `y = next(self(u))`. `next` must have as many
    /// inputs as `self` has outputs, and the same sample time.
    pub fn series(&self, next: &StateSpace) -> Result<StateSpace> {
        let dt = self.same_dt(next)?;
        let (n1, n2) = (self.n_states(), next.n_states());
        if next.n_inputs() != self.n_outputs() {
            return Err(LtiError::Dimension {
                name: "series",
                expected: format!("{} inputs on the second system", self.n_outputs()),
                got: format!("{}", next.n_inputs()),
            });
        }
        let mut a = Matrix::zeros(n1 + n2, n1 + n2);
        put(&mut a, 0, 0, &self.a);
        put(&mut a, n1, n1, &next.a);
        put(&mut a, n1, 0, &(&next.b * &self.c));
        let mut b = Matrix::zeros(n1 + n2, self.n_inputs());
        put(&mut b, 0, 0, &self.b);
        put(&mut b, n1, 0, &(&next.b * &self.d));
        let mut c = Matrix::zeros(next.n_outputs(), n1 + n2);
        put(&mut c, 0, 0, &(&next.d * &self.c));
        put(&mut c, 0, n1, &next.c);
        let d = &next.d * &self.d;
        Self::build(a, b, c, d, dt)
    }

    /// Parallel connection: `y = self(u) + other(u)`.
    pub fn parallel(&self, other: &StateSpace) -> Result<StateSpace> {
        let dt = self.same_dt(other)?;
        if other.n_inputs() != self.n_inputs() || other.n_outputs() != self.n_outputs() {
            return Err(LtiError::Dimension {
                name: "parallel",
                expected: format!("{} outputs x {} inputs", self.n_outputs(), self.n_inputs()),
                got: format!("{} outputs x {} inputs", other.n_outputs(), other.n_inputs()),
            });
        }
        let (n1, n2) = (self.n_states(), other.n_states());
        let mut a = Matrix::zeros(n1 + n2, n1 + n2);
        put(&mut a, 0, 0, &self.a);
        put(&mut a, n1, n1, &other.a);
        let mut b = Matrix::zeros(n1 + n2, self.n_inputs());
        put(&mut b, 0, 0, &self.b);
        put(&mut b, n1, 0, &other.b);
        let mut c = Matrix::zeros(self.n_outputs(), n1 + n2);
        put(&mut c, 0, 0, &self.c);
        put(&mut c, 0, n1, &other.c);
        let d = &self.d + &other.d;
        Self::build(a, b, c, d, dt)
    }

    /// Feedback loop: `u1 = r + sign * y2`, `u2 = y1`, output `y1`, with `sys2` in the
    /// return path. `sign = -1.0` is negative feedback (the usual `feedback(G, H)`).
    /// An algebraic loop whose `I - sign D1 D2` is singular is an error.
    pub fn feedback(&self, sys2: &StateSpace, sign: f64) -> Result<StateSpace> {
        let dt = self.same_dt(sys2)?;
        if sys2.n_inputs() != self.n_outputs() || sys2.n_outputs() != self.n_inputs() {
            return Err(LtiError::Dimension {
                name: "feedback",
                expected: format!("{} outputs x {} inputs", self.n_inputs(), self.n_outputs()),
                got: format!("{} outputs x {} inputs", sys2.n_outputs(), sys2.n_inputs()),
            });
        }
        if !(sign == 1.0 || sign == -1.0) {
            return Err(LtiError::InvalidParameter(turb_names::InvalidParameter::new(
                "sign", "+1 or -1", sign,
            )));
        }
        let (n1, n2, m, p) = (self.n_states(), sys2.n_states(), self.n_inputs(), self.n_outputs());
        let n = n1 + n2;
        let f_inv = &eye(p) - &(&self.d * &sys2.d) * faer::Scale(sign);
        // [C1, s D1 C2]
        let mut c_pre = Matrix::zeros(p, n);
        put(&mut c_pre, 0, 0, &self.c);
        put(&mut c_pre, 0, n1, &(&(&self.d * &sys2.c) * faer::Scale(sign)));
        let cy = solve(&f_inv, &c_pre, "I - sign D1 D2 (algebraic loop)")?;
        let dy = solve(&f_inv, &self.d, "I - sign D1 D2 (algebraic loop)")?;
        // u1 = cu x + du r
        let mut c2_wide = Matrix::zeros(m, n);
        put(&mut c2_wide, 0, n1, &(&sys2.c * faer::Scale(sign)));
        let cu = &c2_wide + &(&(&sys2.d * &cy) * faer::Scale(sign));
        let du = &eye(m) + &(&(&sys2.d * &dy) * faer::Scale(sign));
        let mut a = Matrix::zeros(n, n);
        put(&mut a, 0, 0, &self.a);
        put(&mut a, n1, n1, &sys2.a);
        let top = &self.b * &cu;
        let bottom = &sys2.b * &cy;
        let mut add = Matrix::zeros(n, n);
        put(&mut add, 0, 0, &top);
        put(&mut add, n1, 0, &bottom);
        let a = &a + &add;
        let mut b = Matrix::zeros(n, m);
        put(&mut b, 0, 0, &(&self.b * &du));
        put(&mut b, n1, 0, &(&sys2.b * &dy));
        Self::build(a, b, cy, dy, dt)
    }

    /// The same system with the state feedback `u = -K x + v` closed: `A - B K`, `C - D K`.
    /// `K` is m x n.
    pub fn with_state_feedback(&self, k: &Matrix) -> Result<StateSpace> {
        check_shape("k", k, self.n_inputs(), self.n_states())?;
        check_finite("k", k)?;
        let a = &self.a - &(&self.b * k);
        let c = &self.c - &(&self.d * k);
        Ok(Self::build(a, self.b.clone(), c, self.d.clone(), self.dt)?.with_names_of(self))
    }

    /// `self` with the names of `other` (same dimensions), if `other` has them.
    pub(crate) fn with_names_of(mut self, other: &StateSpace) -> Self {
        self.names = other.names.clone();
        self
    }

    /// The subsystem from the inputs `inputs` to the outputs `outputs` (indices).
    pub fn select(&self, inputs: &[usize], outputs: &[usize]) -> Result<StateSpace> {
        let (m, p) = (self.n_inputs(), self.n_outputs());
        if let Some(&i) = inputs.iter().find(|&&i| i >= m) {
            return Err(LtiError::Dimension {
                name: "inputs",
                expected: format!("indices < {m}"),
                got: i.to_string(),
            });
        }
        if let Some(&i) = outputs.iter().find(|&&i| i >= p) {
            return Err(LtiError::Dimension {
                name: "outputs",
                expected: format!("indices < {p}"),
                got: i.to_string(),
            });
        }
        let n = self.n_states();
        let b = Mat::from_fn(n, inputs.len(), |i, j| self.b[(i, inputs[j])]);
        let c = Mat::from_fn(outputs.len(), n, |i, j| self.c[(outputs[i], j)]);
        let d = Mat::from_fn(outputs.len(), inputs.len(), |i, j| self.d[(outputs[i], inputs[j])]);
        let mut sub = Self::build(self.a.clone(), b, c, d, self.dt)?;
        sub.names = self.names.as_ref().map(|names| {
            Box::new(SystemNames {
                states: names.states.clone(),
                inputs: inputs.iter().map(|&i| names.inputs[i].clone()).collect(),
                outputs: outputs.iter().map(|&i| names.outputs[i].clone()).collect(),
            })
        });
        Ok(sub)
    }

    fn same_dt(&self, other: &StateSpace) -> Result<Option<f64>> {
        match (self.dt, other.dt) {
            (None, None) => Ok(None),
            (Some(a), Some(b)) if a == b => Ok(Some(a)),
            (Some(a), Some(b)) => Err(LtiError::SampleTimeMismatch(a, b)),
            _ => Err(LtiError::WrongDomain {
                operation: "connecting systems",
                needed: "matching continuous/discrete",
            }),
        }
    }

    /// Splits the matrices out: `(A, B, C, D, dt)`.
    pub fn into_parts(self) -> (Matrix, Matrix, Matrix, Matrix, Option<f64>) {
        (self.a, self.b, self.c, self.d, self.dt)
    }
}

/// Eigenvalues of a real square matrix through faer.
pub fn eigenvalues(a: &Matrix) -> Result<Vec<c64>> {
    if a.nrows() == 0 {
        return Ok(Vec::new());
    }
    a.eigenvalues().map_err(|_| LtiError::NoConvergence("eigenvalue decomposition"))
}

/// One-to-one greedy matching of two eigenvalue lists of equal length: each value of
/// `expected`, in order, takes the nearest value of `got` not yet taken. Returns, per
/// expected value, the index in `got` and the distance `|expected - got|`; `None` when the
/// lengths differ.
pub fn match_eigenvalues(expected: &[c64], got: &[c64]) -> Option<Vec<(usize, f64)>> {
    if expected.len() != got.len() {
        return None;
    }
    let mut used = vec![false; got.len()];
    let mut out = Vec::with_capacity(expected.len());
    for &x in expected {
        let (j, d) = got
            .iter()
            .enumerate()
            .filter(|(j, _)| !used[*j])
            .map(|(j, &y)| (j, (x - y).norm()))
            .min_by(|p, q| p.1.total_cmp(&q.1))?;
        used[j] = true;
        out.push((j, d));
    }
    Some(out)
}

/// Distance between two eigenvalue sets of equal size: the largest `|difference| /
/// max(1, |expected|)` of [`match_eigenvalues`] (for checks such as "the closed-loop poles
/// are the mirrored set"); infinite when the sizes differ.
pub fn eigenvalue_set_distance(expected: &[c64], got: &[c64]) -> f64 {
    match match_eigenvalues(expected, got) {
        Some(m) => {
            expected.iter().zip(m).fold(0.0f64, |w, (x, (_, d))| w.max(d / x.norm().max(1.0)))
        }
        None => f64::INFINITY,
    }
}
