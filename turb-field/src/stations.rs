//! Where the modal field ([`crate::modes`]) is sampled: points fixed on the vehicle and
//! stations on rotating blades (`docs/spatial-turbulence.md`, section 9).
//!
//! **Blade stations.** Rotor `hub` (body axes, length), disk in the body x-y plane, radius
//! `R`, `N` blades, speed `Omega = 2 pi rpm / 60` rad/s (signed). Blade `k` is at azimuth
//! `psi_k(t) = Omega t + 2 pi k / N` from the body `+x` axis towards `+y`, so a station at
//! `r = x_j R` is at `hub + r (cos psi_k, sin psi_k, 0)`. A positive rpm turns from `+x` to
//! `+y`, clockwise seen from above (z is down); a UH-60 main rotor, counter-clockwise seen
//! from above, has `rpm < 0`.
//!
//! **Components.** A fixed point gives the body-axis `u v w`. A blade station gives, in the
//! rotating frame, `u` radial (outward along the blade), `v` in the plane along the blade's
//! motion (towards its leading edge: `sign(Omega) (-sin psi, cos psi, 0)`, `+psi` at rest)
//! and `w` normal to the disk (body `z`, down): the velocity a blade element's flap and
//! inflow equations take is `w`.

use crate::error::Result;
use crate::points::{MAX_OFFSET, Point, Points};
use std::f64::consts::PI;
use turb_names::{InvalidParameter, finite, positive};

/// The most blades a rotor may have.
pub const MAX_BLADES: usize = 64;

/// The largest rotor speed magnitude, rpm.
pub const MAX_RPM: f64 = 1e5;

/// How one station moves with the vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Motion {
    /// Fixed on the vehicle at the body-axis offset (length).
    Fixed([f64; 3]),
    /// On a rotating blade (module docs).
    Blade {
        /// The hub, body axes, length.
        hub: [f64; 3],
        /// The station's radius `r`, length.
        radius: f64,
        /// Its azimuth at `t = 0`, rad.
        azimuth0: f64,
        /// The rotor speed `Omega`, rad/s (signed).
        omega: f64,
    },
}

impl Motion {
    /// The body-axis position at time `t` (s), length.
    pub fn position(&self, t: f64) -> [f64; 3] {
        match *self {
            Motion::Fixed(s) => s,
            Motion::Blade { hub, radius, azimuth0, omega } => {
                let (sin, cos) = (omega * t + azimuth0).sin_cos();
                [hub[0] + radius * cos, hub[1] + radius * sin, hub[2]]
            }
        }
    }

    /// The body-axis velocity `body` seen in the station's frame (module docs) at `t` (s).
    pub fn to_frame(&self, t: f64, body: [f64; 3]) -> [f64; 3] {
        match *self {
            Motion::Fixed(_) => body,
            Motion::Blade { azimuth0, omega, .. } => {
                let (sin, cos) = (omega * t + azimuth0).sin_cos();
                let sense = if omega < 0.0 { -1.0 } else { 1.0 };
                let radial = cos * body[0] + sin * body[1];
                let along = sense * (-sin * body[0] + cos * body[1]);
                [radial, along, body[2]]
            }
        }
    }

    /// Whether the station moves relative to the body (a blade station of a turning rotor).
    pub fn rotates(&self) -> bool {
        matches!(*self, Motion::Blade { omega, radius, .. } if omega != 0.0 && radius > 0.0)
    }
}

/// One named station: its name is the suffix of its columns `u_NAME v_NAME w_NAME`.
#[derive(Debug, Clone, PartialEq)]
pub struct Station {
    /// The name (the rules of [`Points`]).
    pub name: String,
    /// How it moves.
    pub motion: Motion,
}

impl Station {
    /// The stations of fixed points, checked as [`Points::new`] checks them.
    pub fn fixed(points: Vec<Point>) -> Result<Vec<Station>> {
        let points = Points::new(points)?;
        let each = |p: &Point| Station { name: p.name.clone(), motion: Motion::Fixed(p.offset) };
        Ok(points.as_slice().iter().map(each).collect())
    }
}

/// A rotor whose blade stations are sampled (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Rotor {
    /// The prefix of its stations' names (`NAME_b{k}_s{j}`), or none (`b{k}_s{j}`).
    pub name: Option<String>,
    /// The hub, body axes, length.
    pub hub: [f64; 3],
    /// The radius `R`, length: finite, > 0 and at most 1e9.
    pub radius: f64,
    /// Blades `N`, 1 to [`MAX_BLADES`].
    pub blades: usize,
    /// Rotor speed, rev/min, signed (module docs), at most [`MAX_RPM`] in magnitude.
    pub rpm: f64,
    /// The stations' radii as fractions `r / R` of the radius, each in `(0, 1]`.
    pub stations: Vec<f64>,
}

impl Rotor {
    /// The rotor's stations, blade-major: blade `k` (0-based, azimuth `2 pi k / N` at `t = 0`),
    /// station `j` (0-based, the order of [`Rotor::stations`]) named `b{k}_s{j}`, with the
    /// rotor's prefix where it has one. Every value checked, the error naming it.
    pub fn blade_stations(&self) -> Result<Vec<Station>> {
        self.check()?;
        let omega = 2.0 * PI * self.rpm / 60.0;
        let prefix = self.name.as_ref().map_or(String::new(), |n| format!("{n}_"));
        let mut out = Vec::with_capacity(self.blades * self.stations.len());
        for k in 0..self.blades {
            let azimuth0 = 2.0 * PI * k as f64 / self.blades as f64;
            for (j, &x) in self.stations.iter().enumerate() {
                let motion =
                    Motion::Blade { hub: self.hub, radius: x * self.radius, azimuth0, omega };
                out.push(Station { name: format!("{prefix}b{k}_s{j}"), motion });
            }
        }
        Ok(out)
    }

    fn check(&self) -> Result<()> {
        for (axis, v) in ["x", "y", "z"].iter().zip(self.hub) {
            bounded(format!("hub.{axis}"), finite(format!("hub.{axis}"), v)?, MAX_OFFSET)?;
        }
        bounded("rotor_radius".into(), positive("rotor_radius", self.radius)?, MAX_OFFSET)?;
        if !(1..=MAX_BLADES).contains(&self.blades) {
            return Err(InvalidParameter::new("blades", "between 1 and 64", self.blades).into());
        }
        bounded("rpm".into(), finite("rpm", self.rpm)?, MAX_RPM)?;
        if self.stations.is_empty() {
            return Err(InvalidParameter::new("stations", "at least one r / R", "none").into());
        }
        for (j, &x) in self.stations.iter().enumerate() {
            if !(x.is_finite() && x > 0.0 && x <= 1.0) {
                let name = format!("stations[{j}]");
                return Err(InvalidParameter::new(name, "a fraction r / R in (0, 1]", x).into());
            }
        }
        Ok(())
    }
}

fn bounded(name: String, v: f64, limit: f64) -> Result<f64> {
    if v.abs() <= limit {
        Ok(v)
    } else {
        let need = format!("at most {limit:e} in magnitude");
        Err(InvalidParameter::new(name, need, turb_output::number::number(v)).into())
    }
}
