//! What an ADE mapping, an Iris ADE and the Hybrid model report: the records of a study's
//! `summary.json` and `<source>_diagnostics.json`, `turb ade --diagnostics`, `turb hybrid
//! --diagnostics` and Python's `turb.ade` / `turb.iris_ade`, built here once (serialized with
//! the feature `serde`).

use crate::hybrid::{HybridModel, IrisAde};
use crate::{AdeMapping, BtVariant};
use turb_ceti::FirstOrderCeti;
use turb_vehicles::LinearVehicle;

/// The names of the rows of a vehicle mapping: the gust components.
pub const GUST_ROWS: [&str; 6] = ["u_t", "v_t", "w_t", "p_t", "q_t", "r_t"];

/// The diagnostics of an ADE mapping `x_g = M delta`.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MappingDiagnostics {
    /// Singular values of the (weighted) gust matrix.
    pub singular_values: Vec<f64>,
    /// Numerical rank.
    pub rank: usize,
    /// Rank tolerance on the singular values.
    pub tolerance: f64,
    /// Largest over smallest kept singular value.
    pub condition_number: f64,
    /// Relative residual `||Bt M - B|| / ||B||` (of the weighted fit).
    pub residual: f64,
    /// Row weighting.
    pub weighting: String,
    /// The row weights (1 without weighting).
    pub row_weights: Vec<f64>,
    /// `M` by rows.
    pub mapping: Vec<Vec<f64>>,
    /// Names of the rows of `M` (gusts).
    pub mapping_rows: Vec<String>,
    /// Names of the columns of `M` (controls).
    pub mapping_columns: Vec<String>,
    /// Warnings (rank deficiency, a large residual).
    pub warnings: Vec<String>,
}

impl MappingDiagnostics {
    /// The diagnostics of `map`, its rows and columns named.
    pub fn new(map: &AdeMapping, rows: &[&str], cols: &[&str]) -> Self {
        let names = |list: &[&str]| list.iter().map(|s| s.to_string()).collect();
        MappingDiagnostics {
            singular_values: map.pinv.singular_values.clone(),
            rank: map.pinv.rank,
            tolerance: map.pinv.tolerance,
            condition_number: map.condition_number,
            residual: map.residual,
            weighting: map.weighting.name().into(),
            row_weights: map.weights.clone(),
            mapping: turb_lti_sim::matrix::to_rows(&map.mapping),
            mapping_rows: names(rows),
            mapping_columns: names(cols),
            warnings: map.warnings.clone(),
        }
    }
}

/// An ADE of a vehicle: the mapping's diagnostics, the gust-matrix variant and the vehicle.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct AdeRecord {
    /// The mapping's diagnostics.
    #[cfg_attr(feature = "serde", serde(flatten))]
    pub diagnostics: MappingDiagnostics,
    /// The gust-matrix variant.
    pub bt: BtVariant,
    /// Vehicle model name.
    pub vehicle: String,
}

impl AdeRecord {
    /// The record of the mapping `map` of vehicle `v` through the gust matrix `bt` (rows
    /// `u_t .. r_t`, columns the vehicle's controls).
    pub fn new(map: &AdeMapping, v: &LinearVehicle, bt: BtVariant) -> Self {
        let cols = v.input_names();
        AdeRecord {
            diagnostics: MappingDiagnostics::new(map, &GUST_ROWS, &cols),
            bt,
            vehicle: v.name().into(),
        }
    }
}

/// The Iris longitudinal ADE of a CETI record.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct IrisAdeRecord {
    /// `u_t` per lagged input.
    pub u_per_delta: f64,
    /// `q_t` per lagged input.
    pub q_per_delta: f64,
    /// Actuator lag, 1/s.
    pub lag_per_s: f64,
    /// Singular values of the gust matrix.
    pub singular_values: Vec<f64>,
    /// Numerical rank.
    pub rank: usize,
    /// Relative residual.
    pub residual: f64,
    /// Warnings.
    pub warnings: Vec<String>,
}

impl IrisAdeRecord {
    /// The record of `ade`: its gains, lag and the mapping's diagnostics.
    pub fn new(ade: &IrisAde) -> Self {
        IrisAdeRecord {
            u_per_delta: ade.u_per_delta,
            q_per_delta: ade.q_per_delta,
            lag_per_s: ade.lag_per_s,
            singular_values: ade.map.pinv.singular_values.clone(),
            rank: ade.map.pinv.rank,
            residual: ade.map.residual,
            warnings: ade.map.warnings.clone(),
        }
    }
}

/// A first-order CETI `K / (s + a)` as a record.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct FirstOrderRecord {
    /// Gain K.
    pub gain: f64,
    /// Break a, rad/s.
    pub break_rad_s: f64,
}

impl From<&FirstOrderCeti> for FirstOrderRecord {
    fn from(c: &FirstOrderCeti) -> Self {
        Self { gain: c.gain, break_rad_s: c.break_rad_s }
    }
}

/// `turb ade --ceti iris-plus --diagnostics`: the Iris ADE's record with the vehicle it maps
/// through and the CETI it maps.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct IrisAdeDiagnostics {
    /// The Iris ADE.
    #[cfg_attr(feature = "serde", serde(flatten))]
    pub record: IrisAdeRecord,
    /// The vehicle model's name.
    pub vehicle: String,
    /// The CETI mapped.
    pub iris_ceti: FirstOrderRecord,
}

/// `turb hybrid --diagnostics`: the Hybrid model's scales and gains.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct HybridDiagnostics {
    /// Scale of `u_t` and `v_t`.
    pub lateral_scale: f64,
    /// `u_t` per lagged input, ft/s per input unit.
    pub u_per_delta: f64,
    /// `w_t` per inch of collective, ft/s per in.
    pub w_per_col_ft_s_per_in: f64,
    /// The RMS of `u_t` in closed form, ft/s.
    pub u_rms_closed_form_ft_s: f64,
    /// The Iris CETI and its actuator lag.
    pub iris_ceti: LaggedCetiRecord,
}

/// A first-order CETI with the actuator lag it drives.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct LaggedCetiRecord {
    /// Gain K.
    pub gain: f64,
    /// Break a, rad/s.
    pub break_rad_s: f64,
    /// Actuator lag, 1/s.
    pub lag_per_s: f64,
}

impl HybridDiagnostics {
    /// The diagnostics of `h`.
    pub fn new(h: &HybridModel) -> Self {
        HybridDiagnostics {
            lateral_scale: h.lateral_scale,
            u_per_delta: h.u_per_delta,
            w_per_col_ft_s_per_in: h.w_per_col,
            u_rms_closed_form_ft_s: h.u_rms_closed_form(),
            iris_ceti: LaggedCetiRecord {
                gain: h.iris.gain,
                break_rad_s: h.iris.break_rad_s,
                lag_per_s: h.lag_per_s,
            },
        }
    }
}
