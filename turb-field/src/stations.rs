//! Where the modal field ([`crate::modes`]) is sampled: points fixed on the vehicle and
//! stations on rotating blades (`docs/spatial-turbulence.md`, section 9).
//!
//! **Blade stations.** Rotor `hub` (body axes, length), disk normal `n` (unit, body axes;
//! body `z`, down, by default: the disk in the body x-y plane), radius `R`, `N` blades,
//! speed `Omega = 2 pi rpm / 60` rad/s (signed, about `n`). The disk's axes are `e_1`, body
//! `x` projected on the disk (body `z` where `n` is along `x`) and normalized, and
//! `e_2 = n x e_1`, so `(e_1, e_2, n)` is right-handed (`e_1 = x`, `e_2 = y` for the default
//! `n`). Blade `k` is at azimuth `psi_k(t) = Omega t + 2 pi k / N` from `e_1` towards `e_2`,
//! so a station at `r = x_j R` is at `hub + r (cos psi_k e_1 + sin psi_k e_2)`. With the
//! default normal a positive rpm turns from `+x` to `+y`, clockwise seen from above (z is
//! down); a UH-60 main rotor, counter-clockwise seen from above, has `rpm < 0`.
//!
//! **Components.** A fixed point gives the body-axis `u v w`. A blade station gives, in the
//! rotating frame, `u` radial (outward along the blade), `v` in the plane along the blade's
//! motion (towards its leading edge: `sign(Omega) (-sin psi e_1 + cos psi e_2)`, `+psi` at
//! rest) and `w` along `n`, normal to the disk: the velocity a blade element's flap and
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
        /// The disk's axes `[e_1, e_2, n]` (rows, unit, body axes).
        axes: [[f64; 3]; 3],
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
            Motion::Blade { hub, axes, radius, azimuth0, omega } => {
                let (sin, cos) = (omega * t + azimuth0).sin_cos();
                std::array::from_fn(|i| hub[i] + radius * (cos * axes[0][i] + sin * axes[1][i]))
            }
        }
    }

    /// The body-axis velocity `body` seen in the station's frame (module docs) at `t` (s).
    pub fn to_frame(&self, t: f64, body: [f64; 3]) -> [f64; 3] {
        match *self {
            Motion::Fixed(_) => body,
            Motion::Blade { axes, azimuth0, omega, .. } => {
                let (sin, cos) = (omega * t + azimuth0).sin_cos();
                let sense = if omega < 0.0 { -1.0 } else { 1.0 };
                let [a, b, n] = axes.map(|e| e[0] * body[0] + e[1] * body[1] + e[2] * body[2]);
                [cos * a + sin * b, sense * (-sin * a + cos * b), n]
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

/// The stations of the modal field (`turb field`, Python's `turb.modal_field`): the points
/// without a rotor; with one, a copy of `rotor` at each point (named after it, its hub the
/// point's offset), or `rotor` itself where there are no points. Checked as [`Points::new`]
/// and [`Rotor::blade_stations`] check them.
pub fn modal_stations(points: Option<Vec<Point>>, rotor: Option<&Rotor>) -> Result<Vec<Station>> {
    match (points, rotor) {
        (Some(points), None) => Station::fixed(points),
        (None, Some(rotor)) => rotor.blade_stations(),
        (Some(points), Some(rotor)) => {
            let points = Points::new(points)?;
            let mut out = Vec::new();
            for p in points.as_slice() {
                let at = Rotor { name: Some(p.name.clone()), hub: p.offset, ..rotor.clone() };
                out.extend(at.blade_stations()?);
            }
            Ok(out)
        }
        (None, None) => {
            Err(InvalidParameter::new("points", "points or a rotor (or both)", "neither").into())
        }
    }
}

/// A rotor whose blade stations are sampled (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Rotor {
    /// The prefix of its stations' names (`NAME_b{k}_s{j}`), or none (`b{k}_s{j}`).
    pub name: Option<String>,
    /// The hub, body axes, length.
    pub hub: [f64; 3],
    /// The disk's normal `n`, body axes (any length > 0, made unit; `[0, 0, 1]`, body z,
    /// for a disk in the body x-y plane): the direction of the stations' `w` and the axis
    /// of the rpm's sign.
    pub normal: [f64; 3],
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
        let axes = self.check()?;
        let omega = 2.0 * PI * self.rpm / 60.0;
        let prefix = self.name.as_ref().map_or(String::new(), |n| format!("{n}_"));
        let mut out = Vec::with_capacity(self.blades * self.stations.len());
        for k in 0..self.blades {
            let azimuth0 = 2.0 * PI * k as f64 / self.blades as f64;
            for (j, &x) in self.stations.iter().enumerate() {
                let radius = x * self.radius;
                let motion = Motion::Blade { hub: self.hub, axes, radius, azimuth0, omega };
                out.push(Station { name: format!("{prefix}b{k}_s{j}"), motion });
            }
        }
        Ok(out)
    }

    /// Checks every value; returns the disk's axes `[e_1, e_2, n]` (module docs).
    fn check(&self) -> Result<[[f64; 3]; 3]> {
        for (axis, v) in ["x", "y", "z"].iter().zip(self.hub) {
            bounded(format!("hub.{axis}"), finite(format!("hub.{axis}"), v)?, MAX_OFFSET)?;
        }
        let axes = disk_axes(self.normal)?;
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
        Ok(axes)
    }
}

/// The disk moments of one rotor's blade stations (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct DiskMoments {
    blades: usize,
    axes: [[f64; 3]; 3],
    /// Per station (the rotor's order), the thrust weight `a_j` and the moment weight
    /// `4 c_j / R^4` (1/length).
    thrust: Vec<f64>,
    moment: Vec<f64>,
    azimuth0: Vec<f64>,
    omega: f64,
}

impl DiskMoments {
    /// Stations per blade.
    pub fn stations(&self) -> usize {
        self.thrust.len()
    }

    /// The disk's axes `[e_1, e_2, n]` (rows, body axes).
    pub fn axes(&self) -> [[f64; 3]; 3] {
        self.axes
    }

    /// `(w_0, omega_1, omega_2)` (length/s, rad/s about `e_1`, rad/s about `e_2`) at time
    /// `t` (s) from the `w` of the rotor's stations, blade-major as
    /// [`Rotor::blade_stations`] orders them (`N J` values).
    pub fn equivalent(&self, t: f64, w: &[f64]) -> Result<[f64; 3]> {
        let j = self.thrust.len();
        if w.len() != self.blades * j {
            let need =
                format!("{} values ({} blades x {j} stations)", self.blades * j, self.blades);
            return Err(InvalidParameter::new("w.len()", need, w.len()).into());
        }
        let (mut w0, mut gc, mut gs) = (0.0, 0.0, 0.0);
        for (b, row) in w.chunks(j).enumerate() {
            let (sin, cos) = (self.omega * t + self.azimuth0[b]).sin_cos();
            let mean: f64 = row.iter().zip(&self.thrust).map(|(w, a)| w * a).sum();
            let moment: f64 = row.iter().zip(&self.moment).map(|(w, c)| w * c).sum();
            w0 += mean;
            gc += cos * moment;
            gs += sin * moment;
        }
        let n = self.blades as f64;
        Ok([w0 / n, 2.0 * gs / n, -2.0 * gc / n])
    }
}

impl Rotor {
    /// The disk moments of the rotor's stations (module docs): 3 blades or more (with two,
    /// `(2/N) sum cos^2 psi_b` is not constant and the harmonics are periodic in time).
    pub fn disk_moments(&self) -> Result<DiskMoments> {
        let axes = self.check()?;
        if self.blades < 3 {
            let need = "at least 3 for disk moments (two blades' harmonics are periodic)";
            return Err(InvalidParameter::new("blades", need, self.blades).into());
        }
        let big_r = self.radius;
        let mut order: Vec<usize> = (0..self.stations.len()).collect();
        order.sort_by(|&a, &b| self.stations[a].total_cmp(&self.stations[b]));
        let (mut thrust, mut moment) = (vec![0.0; order.len()], vec![0.0; order.len()]);
        for (k, &j) in order.iter().enumerate() {
            let x = self.stations[j];
            let inner = if k == 0 { 0.0 } else { 0.5 * (x + self.stations[order[k - 1]]) };
            let outer =
                if k + 1 == order.len() { 1.0 } else { 0.5 * (x + self.stations[order[k + 1]]) };
            // in fractions of R: int r dr / int_0^1 r dr, and 4 int r^3 dr / (x R) over R^4
            thrust[j] = outer * outer - inner * inner;
            moment[j] = (outer.powi(4) - inner.powi(4)) / (x * big_r);
        }
        let azimuth0 = (0..self.blades).map(|k| 2.0 * PI * k as f64 / self.blades as f64).collect();
        let omega = 2.0 * PI * self.rpm / 60.0;
        Ok(DiskMoments { blades: self.blades, axes, thrust, moment, azimuth0, omega })
    }
}

/// `[e_1, e_2, n]` of a disk normal (module docs), or an error naming `normal`.
fn disk_axes(normal: [f64; 3]) -> Result<[[f64; 3]; 3]> {
    let norm = normal.iter().map(|v| v * v).sum::<f64>().sqrt();
    if !(norm.is_finite() && norm > 0.0) {
        let value = format!("{normal:?}");
        return Err(InvalidParameter::new("normal", "a finite, non-zero vector", value).into());
    }
    let n = normal.map(|v| v / norm);
    // body x on the disk, or body z where the normal is (nearly) along x
    let reference = if n[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 0.0, 1.0] };
    let dot = reference.iter().zip(&n).map(|(a, b)| a * b).sum::<f64>();
    let e1 = std::array::from_fn::<f64, 3, _>(|i| reference[i] - dot * n[i]);
    let l = e1.iter().map(|v| v * v).sum::<f64>().sqrt();
    let e1 = e1.map(|v| v / l);
    let e2 =
        [n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]];
    Ok([e1, e2, n])
}

fn bounded(name: String, v: f64, limit: f64) -> Result<f64> {
    if v.abs() <= limit {
        Ok(v)
    } else {
        let need = format!("at most {limit:e} in magnitude");
        Err(InvalidParameter::new(name, need, turb_output::number::number(v)).into())
    }
}
