//! # turb-ade: Atmospheric Disturbance Equivalents
//!
//! A CETI model gives control inputs `delta_CETI` that make a vehicle move as in
//! turbulence: `x' = A x + B_CETI delta_CETI`. Setting this equal to `x' = A x + Bt x_t`
//! with gust components `x_t = [u_t v_t w_t p_t q_t r_t]` (thesis eqs. 16-19), the
//! least-squares solution is `x_t = Bt+ B_CETI delta_CETI`: a fixed 6 x m matrix, so the gust
//! history is a linear combination of the control histories (eq. 20).
//!
//! [`pseudo_inverse`] uses faer's SVD with an explicit tolerance (default MATLAB's
//! `max(rows, cols) eps sigma_max`), and every [`AdeMapping`] reports singular values, rank,
//! tolerance, condition number and the residual `||B_CETI - Bt Bt+ B_CETI||_F /
//! ||B_CETI||_F` (zero when eq. 18 has an exact solution). A rank-deficient or badly
//! conditioned Bt is reported in `warnings`, never a panic. [`BtVariant`] builds the thesis's
//! gust matrices from a vehicle: A columns with or without the kinematic rows, or the
//! physics-derived Bt.

#![warn(missing_docs)]

pub mod extraction;
pub mod frequency;
pub mod hybrid;
pub mod options;
pub mod records;

pub use extraction::{
    ExtractedSpectra, ExtractionLimits, PsdDistance, extract_control_spectra, extraction_limits,
    extraction_maps, output_psd_distance,
};
pub use frequency::{
    FrequencyAde, FrequencyAdeOptions, ResponseFit, ValidFrequencyAde, frequency_ade, response_fit,
};
pub use options::{AdeDiagnostics, AdeMapped, AdeOptions, HybridOptions, ValidAde, ValidHybrid};

use turb_lti_sim::{Matrix, Signals};
use turb_vehicles::LinearVehicle;

/// Errors of the ADE mapping.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AdeError {
    /// Matrices that do not fit together, or non-finite entries.
    #[error("{0}")]
    Mismatch(String),
    /// The SVD did not converge.
    #[error("the SVD of {0} did not converge")]
    Svd(&'static str),
    /// A parameter outside its valid range.
    #[error(transparent)]
    InvalidParameter(#[from] turb_names::InvalidParameter),
    /// From the linear systems (a filter, a simulation, signals).
    #[error(transparent)]
    Lti(#[from] turb_lti_sim::LtiError),
    /// From a CETI model or history.
    #[error(transparent)]
    Ceti(#[from] turb_ceti::CetiError),
    /// From a vehicle model (a derivative that is not there, a preset, a model file).
    #[error(transparent)]
    Vehicle(#[from] turb_vehicles::VehicleError),
}

/// Result alias.
pub type Result<T> = std::result::Result<T, AdeError>;

/// The pseudo-inverse with its diagnostics.
#[derive(Debug, Clone, PartialEq)]
pub struct PseudoInverse {
    /// `A+` (cols x rows of A).
    pub matrix: Matrix,
    /// Singular values of A, descending.
    pub singular_values: Vec<f64>,
    /// Numerical rank: singular values above the tolerance.
    pub rank: usize,
    /// The tolerance used.
    pub tolerance: f64,
}

/// `A+` by SVD, zeroing singular values `<= tol` (default `max(rows, cols) eps sigma_max`,
/// as MATLAB's `pinv`).
pub fn pseudo_inverse(a: &Matrix, tol: Option<f64>) -> Result<PseudoInverse> {
    let (r, c) = (a.nrows(), a.ncols());
    if a.col_iter().any(|col| col.iter().any(|v| !v.is_finite())) {
        return Err(AdeError::Mismatch("matrix has a non-finite entry".into()));
    }
    let svd = a.thin_svd().map_err(|_| AdeError::Svd("Bt"))?;
    let k = r.min(c);
    let s: Vec<f64> = (0..k).map(|i| svd.S()[i]).collect();
    let smax = s.first().copied().unwrap_or(0.0);
    let tolerance = tol.unwrap_or(r.max(c) as f64 * f64::EPSILON * smax);
    let rank = s.iter().filter(|&&v| v > tolerance).count();
    let (u, v) = (svd.U(), svd.V());
    let matrix =
        Matrix::from_fn(c, r, |i, j| (0..rank).map(|l| v[(i, l)] * u[(j, l)] / s[l]).sum());
    Ok(PseudoInverse { matrix, singular_values: s, rank, tolerance })
}

/// Row weighting of the ADE least-squares problem `min || W (Bt x_t - B_CETI delta) ||`.
///
/// The rows of `x' = A x + B u` are state derivatives in mixed units (ft/s^2, rad/s^2,
/// rad/s, ...), so the unweighted pseudo-inverse depends on the units the model is written
/// in: rescaling a state (ft to m) rescales its row and moves the fit. With
/// [`Weighting::RowNorm`], row i is divided by the norm of the control row `B_CETI_i` (the
/// controls' authority on that derivative, in its own unit). A row the controls do not reach
/// is divided by the norm of `Bt_i` with each gust column j first divided by
/// `c_j = ||(Bt_kj / ||B_CETI_k||)_k||` over the controlled rows k (so that the column scale
/// carries the gust column's unit); a row zero in both keeps weight 1 (it does not change the
/// fit). A change of state units `x' = S x` multiplies row i of `B_CETI` and `Bt` by `s_i`
/// and a change of gust units divides column j of `Bt` by `d_j`: every weight then changes
/// by `1/s_i` and every `c_j` by `1/d_j`, so `W B_CETI` is unchanged and `W Bt` changes by
/// the column scaling alone, which leaves a full-column-rank least-squares gust history
/// unchanged: the mapping (in physical units), the residual and the vehicle response are
/// unit-invariant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Weighting {
    /// `W = I`: the thesis's pseudo-inverse, in the model's units.
    #[default]
    None,
    /// `W_ii = 1 / ||B_CETI_i||` (or `1 / ||Bt_i||` where `B_CETI_i = 0`).
    RowNorm,
}

impl Weighting {
    /// The row weights for `bt` and `b_ceti` (same row count).
    pub fn weights(self, bt: &Matrix, b_ceti: &Matrix) -> Vec<f64> {
        let n = bt.nrows();
        if self == Weighting::None {
            return vec![1.0; n];
        }
        let control: Vec<f64> = (0..n)
            .map(|i| (0..b_ceti.ncols()).map(|j| b_ceti[(i, j)].powi(2)).sum::<f64>().sqrt())
            .collect();
        // gust-column scales from the controlled rows once weighted (these scale with the
        // gust units only), all rows where a column reaches no controlled row
        let column: Vec<f64> = (0..bt.ncols())
            .map(|j| {
                let on = |i: usize| control[i] > 0.0;
                let norm = |rows: &dyn Fn(usize) -> bool, w: &dyn Fn(usize) -> f64| {
                    (0..n)
                        .filter(|&i| rows(i))
                        .map(|i| (bt[(i, j)] * w(i)).powi(2))
                        .sum::<f64>()
                        .sqrt()
                };
                let c = norm(&on, &|i| 1.0 / control[i]);
                if c > 0.0 {
                    c
                } else {
                    let all = norm(&|_| true, &|_| 1.0);
                    if all > 0.0 { all } else { 1.0 }
                }
            })
            .collect();
        (0..n)
            .map(|i| {
                if control[i] > 0.0 {
                    return 1.0 / control[i];
                }
                let g =
                    (0..bt.ncols()).map(|j| (bt[(i, j)] / column[j]).powi(2)).sum::<f64>().sqrt();
                if g > 0.0 { 1.0 / g } else { 1.0 }
            })
            .collect()
    }
}

turb_names::names!(Weighting, "weighting", { None => "none", RowNorm => "row-norm" });

/// The ADE mapping `x_t = M delta`, `M = (W Bt)+ W B_CETI`, with diagnostics.
#[derive(Debug, Clone, PartialEq)]
pub struct AdeMapping {
    /// The mapping M (6 x m).
    pub mapping: Matrix,
    /// The pseudo-inverse of `W Bt` and its diagnostics.
    pub pinv: PseudoInverse,
    /// The row weighting and its weights (all 1 for [`Weighting::None`]).
    pub weighting: Weighting,
    /// The row weights `W_ii`.
    pub weights: Vec<f64>,
    /// `sigma_max / sigma_min` over the retained singular values (inf if rank 0).
    pub condition_number: f64,
    /// `||W (B_CETI - Bt M)||_F / ||W B_CETI||_F`.
    pub residual: f64,
    /// Rank deficiency, bad conditioning (> 1e8) or a large residual (> 1e-6), in words.
    pub warnings: Vec<String>,
}

fn frob(m: &Matrix) -> f64 {
    m.col_iter()
        .flat_map(|c| c.iter().copied().collect::<Vec<_>>())
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt()
}

impl AdeMapping {
    /// Builds the unweighted mapping for gust matrix `bt` (n x 6) and CETI input matrix
    /// `b_ceti` (n x m).
    ///
    /// The thesis's Iris check (`docs/ceti-ade.md` section 4): with `Bt = [[-X_u, 0], [-M_u,
    /// -M_q], [0, 0]]` and `B = [0, M_delta, 0]'`, a nonzero `M_q` puts the whole control in
    /// `q_t = -M_delta / M_q delta` and none in `u_t`, and the fit is exact:
    ///
    /// ```
    /// use turb_ade::AdeMapping;
    /// use turb_lti_sim::Matrix;
    /// let (xu, mu, mq, md) = (-0.3, 0.05, -1.2, 40.0);
    /// let bt = Matrix::from_fn(3, 2, |i, j| [[-xu, 0.0], [-mu, -mq], [0.0, 0.0]][i][j]);
    /// let b = Matrix::from_fn(3, 1, |i, _| [0.0, md, 0.0][i]);
    /// let map = AdeMapping::new(&bt, &b, None)?;
    /// assert!(map.mapping[(0, 0)].abs() < 1e-12);                  // u_t
    /// assert!((map.mapping[(1, 0)] - md / -mq).abs() < 1e-12);     // q_t per delta
    /// assert!(map.residual < 1e-12);
    /// # Ok::<(), turb_ade::AdeError>(())
    /// ```
    pub fn new(bt: &Matrix, b_ceti: &Matrix, tol: Option<f64>) -> Result<Self> {
        Self::weighted(bt, b_ceti, Weighting::None, tol)
    }

    /// Builds the mapping with a row weighting: `M = (W Bt)+ W B_CETI`.
    pub fn weighted(
        bt: &Matrix,
        b_ceti: &Matrix,
        weighting: Weighting,
        tol: Option<f64>,
    ) -> Result<Self> {
        if bt.nrows() != b_ceti.nrows() {
            return Err(AdeError::Mismatch(format!(
                "Bt has {} rows but B_CETI has {} (the vehicle's states)",
                bt.nrows(),
                b_ceti.nrows()
            )));
        }
        let weights = weighting.weights(bt, b_ceti);
        let scale =
            |m: &Matrix| Matrix::from_fn(m.nrows(), m.ncols(), |i, j| weights[i] * m[(i, j)]);
        let (bt, b_ceti) = (&scale(bt), &scale(b_ceti));
        let pinv = pseudo_inverse(bt, tol)?;
        let mapping = &pinv.matrix * b_ceti;
        let resid = b_ceti - &(bt * &mapping);
        let bn = frob(b_ceti);
        let residual = if bn > 0.0 { frob(&resid) / bn } else { 0.0 };
        let condition_number = if pinv.rank == 0 {
            f64::INFINITY
        } else {
            pinv.singular_values[0] / pinv.singular_values[pinv.rank - 1]
        };
        let mut warnings = Vec::new();
        let full = bt.nrows().min(bt.ncols());
        if pinv.rank < full {
            warnings.push(format!(
                "Bt is rank deficient: rank {} of {full} (tolerance {:e})",
                pinv.rank, pinv.tolerance
            ));
        }
        if condition_number > 1e8 {
            warnings
                .push(format!("Bt is badly conditioned: condition number {condition_number:e}"));
        }
        if residual > 1e-6 {
            warnings.push(format!("B_CETI is not in the range of Bt: relative residual {residual:.4} (least-squares gusts)"));
        }
        Ok(Self { mapping, pinv, weighting, weights, condition_number, residual, warnings })
    }

    /// Maps control histories (time-major, m per sample) to gust histories (6 per sample).
    pub fn map(&self, deltas: &[Vec<f64>]) -> Result<Vec<[f64; 6]>> {
        deltas.iter().map(|d| self.map_one(d)).collect()
    }

    /// [`AdeMapping::map`] of control signals: the gusts `u v w p q r` (in `gust_units`,
    /// those of the vehicle the mapping was made for: its velocity unit and rad/s) of the
    /// control channels of `controls`, which must be as many as the mapping takes.
    pub fn map_signals(&self, controls: &Signals, gust_units: [&str; 6]) -> Result<Signals> {
        map_control_signals(&self.mapping, controls, gust_units)
    }

    /// The gust equivalent `x_t = M delta` of one control sample (the same sums as
    /// [`AdeMapping::map`], so a streamed history equals the whole one bit for bit).
    pub fn map_one(&self, delta: &[f64]) -> Result<[f64; 6]> {
        let m = self.mapping.ncols();
        if delta.len() != m {
            return Err(AdeError::Mismatch(format!(
                "control sample has {} channels, the mapping takes {m}",
                delta.len()
            )));
        }
        let mut x = [0.0; 6];
        for (i, xi) in x.iter_mut().enumerate() {
            *xi = (0..m).map(|j| self.mapping[(i, j)] * delta[j]).sum();
        }
        Ok(x)
    }
}

/// Which gust matrix to use (thesis section 2.1 and ceti-ade.md section 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum BtVariant {
    /// The u..r columns of A, kinematic rows included (thesis variant a).
    Columns,
    /// The same with the three kinematic rows `phi', theta', psi'` removed.
    ColumnsNoKinematics,
    /// The thesis's variant b exactly: only the `phi'` and `theta'` rows removed (`psi' = r`
    /// kept).
    ColumnsNoPhiTheta,
    /// The vehicle's physics-derived Bt (aerodynamic derivatives only).
    Physics,
}

turb_names::names!(BtVariant, "gust matrix", {
    Columns => "columns",
    ColumnsNoKinematics => "columns-no-kinematics",
    ColumnsNoPhiTheta => "columns-no-phi-theta",
    Physics => "physics",
});

/// The thesis's crude gust matrices: the columns of A of the states `u v w p q r` (a zero
/// column for any of them the model lacks, as the 4-state Iris model lacks v, w, p, r), with
/// the kinematic rows (`phi' = p`, `theta' = q`, `psi' = r`) kept (`with_kinematics = true`,
/// thesis variant a) or zeroed (all three; [`crude_bt_without`] zeroes a chosen set, such as
/// the thesis's variant b, `phi` and `theta` only).
pub fn crude_bt(vehicle: &LinearVehicle, with_kinematics: bool) -> Matrix {
    let rows: &[&str] = if with_kinematics { &[] } else { &["phi", "theta", "psi"] };
    crude_bt_without(vehicle, rows)
}

/// The u..r columns of A (by state name, zero where a state is missing) with the rows of the
/// states named in `zeroed` set to zero.
pub fn crude_bt_without(vehicle: &LinearVehicle, zeroed: &[&str]) -> Matrix {
    let n = vehicle.n_states();
    let names = vehicle.state_names();
    let drop: Vec<bool> = names.iter().map(|s| zeroed.contains(s)).collect();
    let cols: Vec<Option<usize>> =
        turb_vehicles::GUST_SIGNALS.iter().map(|g| vehicle.state_index(g).ok()).collect();
    Matrix::from_fn(n, 6, |i, j| match cols[j] {
        Some(c) if !drop[i] => vehicle.a()[(i, c)],
        _ => 0.0,
    })
}

/// The gust matrix of `vehicle` for a variant.
pub fn gust_matrix(vehicle: &LinearVehicle, variant: BtVariant) -> Matrix {
    match variant {
        BtVariant::Columns => crude_bt(vehicle, true),
        BtVariant::ColumnsNoKinematics => crude_bt(vehicle, false),
        BtVariant::ColumnsNoPhiTheta => crude_bt_without(vehicle, &["phi", "theta"]),
        BtVariant::Physics => vehicle.bt().clone(),
    }
}

/// The inverse direction: the control inputs equivalent to a gust history,
/// `delta = B+ Bt x_g` per sample (`B` the vehicle's control matrix, `Bt` its physics gust
/// matrix). This is the CETI extraction of `docs/ceti-ade.md` (section 6) with exact state
/// derivatives: the input a calm-air vehicle needs to move as the gusts make it move.
///
/// `gusts` must carry the channels `u v w p q r` in the vehicle's
/// [`gust_units`](LinearVehicle::gust_units) (read by name; other channels are ignored); the
/// result is named and in units as the vehicle's inputs.
pub fn ceti_equivalent(vehicle: &LinearVehicle, gusts: &Signals) -> Result<Signals> {
    let bp = pseudo_inverse(vehicle.b(), None)?.matrix;
    let m = &bp * vehicle.bt();
    let units = vehicle.gust_units();
    let columns: Vec<&[f64]> = turb_vehicles::GUST_SIGNALS
        .iter()
        .zip(units)
        .map(|(name, unit)| gusts.require_unit(name, unit))
        .collect::<std::result::Result<_, _>>()
        .map_err(|e| AdeError::Mismatch(format!("gust signals: {e}")))?;
    let controls: Vec<Vec<f64>> = (0..m.nrows())
        .map(|i| {
            (0..gusts.len()).map(|k| (0..6).map(|j| m[(i, j)] * columns[j][k]).sum()).collect()
        })
        .collect();
    let (names, units): (Vec<String>, Vec<String>) = vehicle.inputs().iter().cloned().unzip();
    Ok(Signals::from_channels(gusts.dt_s(), names, units, controls)
        .map_err(turb_lti_sim::LtiError::from)?)
}

/// The gusts `x_t = M delta` (`mapping` 6 x m, any static ADE) of the control signals
/// `controls` (m channels): named `u v w p q r`, in `gust_units`, on the controls' grid.
pub fn map_control_signals(
    mapping: &Matrix,
    controls: &Signals,
    gust_units: [&str; 6],
) -> Result<Signals> {
    let m = mapping.ncols();
    if controls.n_channels() != m || mapping.nrows() != 6 {
        return Err(AdeError::Mismatch(format!(
            "{} control signals ({}) for a {} x {m} gust mapping",
            controls.n_channels(),
            controls.names().join(", "),
            mapping.nrows()
        )));
    }
    let mut delta = vec![0.0; m];
    let mut frames = Vec::with_capacity(controls.len());
    for k in 0..controls.len() {
        controls.frame(k, &mut delta);
        let mut x = [0.0; 6];
        for (i, xi) in x.iter_mut().enumerate() {
            *xi = (0..m).map(|j| mapping[(i, j)] * delta[j]).sum();
        }
        frames.push(x);
    }
    let names = turb_vehicles::GUST_SIGNALS.map(String::from).to_vec();
    let units = gust_units.map(String::from).to_vec();
    Ok(Signals::from_frames(controls.dt_s(), names, units, &frames)
        .map_err(turb_lti_sim::LtiError::from)?)
}

/// The ADE mapping of a vehicle whose controls are the CETI channels (`B_CETI = B`, as in
/// the thesis).
pub fn vehicle_mapping(
    vehicle: &LinearVehicle,
    variant: BtVariant,
    tol: Option<f64>,
) -> Result<AdeMapping> {
    vehicle_mapping_weighted(vehicle, variant, Weighting::None, tol)
}

/// [`vehicle_mapping`] with a row [`Weighting`].
pub fn vehicle_mapping_weighted(
    vehicle: &LinearVehicle,
    variant: BtVariant,
    weighting: Weighting,
    tol: Option<f64>,
) -> Result<AdeMapping> {
    AdeMapping::weighted(&gust_matrix(vehicle, variant), vehicle.b(), weighting, tol)
}

/// Whether a state is an actuator state (servo, motor speed, Pade delay), by its name as the
/// vehicle builder writes it ([`turb_vehicles::StateKind::of`]).
fn is_actuator(name: &str) -> bool {
    use turb_vehicles::StateKind;
    matches!(StateKind::of(name), StateKind::Servo | StateKind::Motor | StateKind::Delay)
}

/// The control matrix at the actuator outputs: the controls' effect once the servo, motor
/// and delay states `a` are residualized, with the other states `s` dynamic,
///
/// `B_eff[s] = B_s - A_sa A_aa^-1 B_a`, `B_eff[a] = 0`,
///
/// the singular-perturbation step of `docs/rotor-dynamics.md` (section 4) applied to the
/// actuators alone. An actuator of unit DC gain gives `-A_aa^-1 B_a = I`, so `B_eff[s]` is
/// `A_sa`: how the actuator outputs drive the rotor and the body. A model without actuator
/// states gives its own `B`.
///
/// This is the `B_CETI` for an ADE of a vehicle whose controls act through actuators: there
/// `B` is zero outside the actuator rows, which no gust column reaches, so `Bt+ B = 0` and the
/// ADE through `B` itself is identically zero (residual 1). Through `B_eff` the ADE asks the
/// gusts for what the actuator outputs do; what the actuators' own lag adds to the CETI
/// response is then the part it cannot match.
pub fn control_matrix_at_actuator_outputs(vehicle: &LinearVehicle) -> Result<Matrix> {
    let names = vehicle.state_names();
    let fast: Vec<usize> = (0..names.len()).filter(|&i| is_actuator(names[i])).collect();
    let (a, b) = (vehicle.a(), vehicle.b());
    if fast.is_empty() {
        return Ok(b.clone());
    }
    let m = b.ncols();
    let a_aa = Matrix::from_fn(fast.len(), fast.len(), |i, j| a[(fast[i], fast[j])]);
    let b_a = Matrix::from_fn(fast.len(), m, |i, j| b[(fast[i], j)]);
    let steady = turb_lti_sim::matrix::solve(&a_aa, &b_a, "the actuator block A_aa")?;
    Ok(Matrix::from_fn(b.nrows(), m, |i, j| {
        if fast.contains(&i) {
            return 0.0;
        }
        b[(i, j)] - fast.iter().enumerate().map(|(k, &c)| a[(i, c)] * steady[(k, j)]).sum::<f64>()
    }))
}
