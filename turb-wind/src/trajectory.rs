//! [`Trajectory`]: the flight states of a path against time, as a simulator logs them or a
//! user writes them (the columns `time, height, airspeed, phi, theta, psi`).
//!
//! A trajectory is either sampled at the environment's step already ([`Trajectory::uniform_step_s`]
//! says so, as `turb wind` requires), or a list of waypoints at any increasing times that
//! [`Trajectory::resample`] interpolates linearly onto a uniform grid (what a scenario's
//! `wind` source does). Linear interpolation of the Euler angles is only sensible for angles
//! that are given unwrapped (a heading from 350 deg to 10 deg written as 350 to 370).

use crate::environment::{FlightState, check_state};
use crate::error::{Result, WindError};
use turb_spectra::LengthUnit;

/// The unit of a trajectory's attitude angles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AngleUnit {
    /// Radians.
    Rad,
    /// Degrees.
    Deg,
}

turb_names::names!(AngleUnit, "angle unit", { Rad => "rad" | "radians", Deg => "deg" | "degrees" });

impl AngleUnit {
    /// Radians per unit.
    pub fn to_rad(self) -> f64 {
        match self {
            AngleUnit::Rad => 1.0,
            AngleUnit::Deg => std::f64::consts::PI / 180.0,
        }
    }
}

/// The columns a trajectory table must have, in this order of meaning.
pub const TRAJECTORY_COLUMNS: [&str; 6] = ["time", "height", "airspeed", "phi", "theta", "psi"];

/// Flight states at increasing times (s), every length in ft and angle in rad.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    time_s: Vec<f64>,
    states: Vec<FlightState>,
}

impl Trajectory {
    /// The trajectory of the columns [`TRAJECTORY_COLUMNS`] (time s, height above ground and
    /// true airspeed in `length` units, attitude in `angles`). Errors name the row and the
    /// column: fewer than 2 rows, columns of different lengths, a time that is not finite
    /// or does not increase, a state that [`FlightState`] refuses.
    pub fn from_columns(
        columns: [&[f64]; 6],
        length: LengthUnit,
        angles: AngleUnit,
    ) -> Result<Self> {
        let rows = columns[0].len();
        if let Some((i, c)) = columns.iter().enumerate().find(|(_, c)| c.len() != rows) {
            return Err(WindError::Trajectory {
                row: c.len().min(rows),
                column: TRAJECTORY_COLUMNS[i],
                requirement: "as many rows as the time column",
                value: c.len() as f64,
            });
        }
        let (ft, rad) = (length.to_feet(1.0), angles.to_rad());
        let states = (0..rows)
            .map(|k| FlightState {
                height_ft: columns[1][k] * ft,
                airspeed_ft_s: columns[2][k] * ft,
                phi_rad: columns[3][k] * rad,
                theta_rad: columns[4][k] * rad,
                psi_rad: columns[5][k] * rad,
            })
            .collect();
        Self::new(columns[0].to_vec(), states)
    }

    /// The trajectory of `states` at `time_s` (ft, rad); errors as [`Self::from_columns`].
    pub fn new(time_s: Vec<f64>, states: Vec<FlightState>) -> Result<Self> {
        let bad = |row, requirement, value| WindError::Trajectory {
            row,
            column: "time",
            requirement,
            value,
        };
        if time_s.len() < 2 || states.len() != time_s.len() {
            return Err(bad(0, "at least 2 rows, one state per time", time_s.len() as f64));
        }
        for (k, t) in time_s.iter().enumerate() {
            if !t.is_finite() {
                return Err(bad(k, "finite", *t));
            }
            if k > 0 && *t <= time_s[k - 1] {
                return Err(bad(k, "greater than the row before (increasing)", *t));
            }
        }
        for (k, s) in states.iter().enumerate() {
            check_state(k, s)?;
        }
        Ok(Trajectory { time_s, states })
    }

    /// The times, s.
    pub fn time_s(&self) -> &[f64] {
        &self.time_s
    }

    /// The flight states.
    pub fn states(&self) -> &[FlightState] {
        &self.states
    }

    /// The step of a uniformly sampled trajectory, s: every time within `1e-6` steps of
    /// `t_0 + k dt`, `dt = t_1 - t_0`; otherwise an error naming the first row off it.
    pub fn uniform_step_s(&self) -> Result<f64> {
        let t = &self.time_s;
        let dt = t[1] - t[0];
        for (k, tk) in t.iter().enumerate() {
            if (tk - t[0] - k as f64 * dt).abs() > 1e-6 * dt {
                return Err(WindError::Trajectory {
                    row: k,
                    column: "time",
                    requirement: "on the uniform step of the first two rows",
                    value: *tk,
                });
            }
        }
        Ok(dt)
    }

    /// `n` states at `t_0 + k dt_s`, interpolated linearly between the rows (exact at a row).
    /// The grid must end within the trajectory: `(n - 1) dt_s <= t_last - t_0`.
    pub fn resample(&self, dt_s: f64, n: usize) -> Result<Vec<FlightState>> {
        crate::error::positive("dt_s", dt_s)?;
        let (t0, span) = (self.time_s[0], self.time_s[self.time_s.len() - 1] - self.time_s[0]);
        let end = n.saturating_sub(1) as f64 * dt_s;
        if end > span * (1.0 + 1e-12) {
            return Err(WindError::InvalidParameter(turb_names::InvalidParameter::new(
                format!("trajectory duration ({span} s from its first row)"),
                "at least the record's duration",
                end,
            )));
        }
        let mut row = 0;
        let mut out = Vec::with_capacity(n);
        for k in 0..n {
            let t = t0 + (k as f64 * dt_s).min(span);
            while row + 2 < self.time_s.len() && self.time_s[row + 1] <= t {
                row += 1;
            }
            out.push(self.interpolate(row, t));
        }
        Ok(out)
    }

    /// The state at time `t` between rows `row` and `row + 1`.
    fn interpolate(&self, row: usize, t: f64) -> FlightState {
        let (ta, tb) = (self.time_s[row], self.time_s[row + 1]);
        let (a, b) = (&self.states[row], &self.states[row + 1]);
        let f = ((t - ta) / (tb - ta)).clamp(0.0, 1.0);
        let mix = |x: f64, y: f64| {
            if f == 0.0 {
                x
            } else if f == 1.0 {
                y
            } else {
                x + f * (y - x)
            }
        };
        FlightState {
            height_ft: mix(a.height_ft, b.height_ft),
            airspeed_ft_s: mix(a.airspeed_ft_s, b.airspeed_ft_s),
            phi_rad: mix(a.phi_rad, b.phi_rad),
            theta_rad: mix(a.theta_rad, b.theta_rad),
            psi_rad: mix(a.psi_rad, b.psi_rad),
        }
    }
}
