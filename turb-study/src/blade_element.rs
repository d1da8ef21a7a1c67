//! Blade-element inputs of a vehicle flown through a field: the field sampled at blade
//! stations of each rotor and reduced to the rotor's disk moments
//! (`docs/spatial-turbulence.md` section 10).
//!
//! For a rotor of 3 or more blades, the stations `x_j R` of every blade on its disk (normal
//! `n` against the thrust, so body z for a level main rotor and `+-y` for a tail rotor)
//! sample the field's velocity along `n`, and [`turb_field::DiskMoments`] turns them into the
//! mean `w_0` (weighted as the thrust takes it) and the disk rates `omega_1, omega_2` about
//! the disk's axes `e_1, e_2` (the first harmonics, weighted as the flap moment takes them).
//! The rotor's inputs are then the hub's velocity with its component along `n` replaced by
//! `w_0`, and the disk rates `omega_1 e_1 + omega_2 e_2` in body axes. A two-bladed rotor is
//! hub-sampled: `u v w` at its hub and no disk rates, as the per-rotor model of section 8.
//! The order is that of `RotorGusts::blade_element_system`: every hub's `u v w`, then every
//! disk's `p q r`.

use crate::error::{Result, StudyError};
use turb_field::{DiskMoments, Rotor, Station};
use turb_vehicles::rotor_gusts::{Hub, RotorGusts};

/// How one rotor is sampled.
#[derive(Debug, Clone)]
enum Sampling {
    /// At its hub alone.
    Hub,
    /// At its blade stations, reduced by its disk moments.
    Blades { stations: Vec<Station>, moments: DiskMoments },
}

/// The blade-element inputs of a vehicle's rotors (module docs).
#[derive(Debug, Clone)]
pub struct BladeElement {
    hubs: Vec<Hub>,
    sampling: Vec<Sampling>,
    /// Scratch: one rotor's station `w` (no allocation per step).
    scratch: Vec<f64>,
}

impl BladeElement {
    /// The rotors of `gusts` sampled at stations `stations` (fractions `r / R` in `(0, 1]`).
    pub fn new(gusts: &RotorGusts, stations: &[f64]) -> Result<Self> {
        let mut sampling = Vec::with_capacity(gusts.hubs().len());
        for hub in gusts.hubs() {
            sampling.push(match rotor_of(hub, stations) {
                Some(rotor) => Sampling::Blades {
                    stations: rotor.blade_stations()?,
                    moments: rotor.disk_moments()?,
                },
                None => Sampling::Hub,
            });
        }
        let most = sampling
            .iter()
            .map(|s| match s {
                Sampling::Blades { stations, .. } => stations.len(),
                Sampling::Hub => 0,
            })
            .max()
            .unwrap_or(0);
        Ok(Self { hubs: gusts.hubs().to_vec(), sampling, scratch: vec![0.0; most] })
    }

    /// Inputs per step: `6N` (every hub's `u v w`, then every disk's `p q r`).
    pub fn width(&self) -> usize {
        6 * self.hubs.len()
    }

    /// The blade stations of every blade-element rotor, in rotor order (for a field to check
    /// what moves through it).
    pub fn stations(&self) -> Vec<Station> {
        self.sampling
            .iter()
            .flat_map(|s| match s {
                Sampling::Blades { stations, .. } => stations.clone(),
                Sampling::Hub => Vec::new(),
            })
            .collect()
    }

    /// The input names and units, in order: every hub's `u v w` (ft/s), then every disk's
    /// `p q r` (rad/s), with the rotor labels.
    pub fn inputs(&self) -> Vec<(String, String)> {
        let hub = self.hubs.iter().flat_map(|h| {
            ["u", "v", "w"].map(|c| (format!("{c}_{}", h.label), "ft/s".to_string()))
        });
        let disk = self.hubs.iter().flat_map(|h| {
            ["p", "q", "r"].map(|c| (format!("{c}_{}", h.label), "rad/s".to_string()))
        });
        hub.chain(disk).collect()
    }

    /// Whether rotor `i` is blade-element sampled.
    pub fn is_blade_element(&self, i: usize) -> bool {
        matches!(self.sampling.get(i), Some(Sampling::Blades { .. }))
    }

    /// Stations sampled per step (blade stations and hubs).
    pub fn samples_per_step(&self) -> usize {
        self.sampling
            .iter()
            .map(|s| match s {
                Sampling::Blades { stations, .. } => stations.len() + 1,
                Sampling::Hub => 1,
            })
            .sum()
    }

    /// The inputs at time `t` (s) into `out` (`6N`), from `velocity(x, t, wanted)`: the
    /// field's body `u v w` (ft/s) at body position `x` (ft) and time `t`, of which only the
    /// components `wanted` are read (at a blade station, those along the disk's normal; a
    /// field may skip the others).
    pub fn sample(
        &mut self,
        t: f64,
        velocity: impl FnMut([f64; 3], f64, [bool; 3]) -> [f64; 3],
        out: &mut [f64],
    ) -> Result<()> {
        self.sample_with_hubs(t, velocity, out, None)
    }

    /// [`BladeElement::sample`], and where `hub_out` is given (`6N`) the hub-sampled inputs of
    /// the same field beside it: every hub's `u v w` as sampled at the hub, no disk rates.
    pub fn sample_with_hubs(
        &mut self,
        t: f64,
        mut velocity: impl FnMut([f64; 3], f64, [bool; 3]) -> [f64; 3],
        out: &mut [f64],
        mut hub_out: Option<&mut [f64]>,
    ) -> Result<()> {
        let n = self.hubs.len();
        if out.len() != 6 * n || hub_out.as_ref().is_some_and(|h| h.len() != 6 * n) {
            let got = out.len();
            return Err(StudyError::Invalid(format!(
                "out.len() must be {} (6 per rotor), got {got}",
                6 * n
            )));
        }
        let (hubs, disks) = out.split_at_mut(3 * n);
        for (i, (hub, sampling)) in self.hubs.iter().zip(&self.sampling).enumerate() {
            let at_hub = velocity(hub.position_ft, t, [true; 3]);
            hubs[3 * i..3 * i + 3].copy_from_slice(&at_hub);
            if let Some(h) = hub_out.as_deref_mut() {
                h[3 * i..3 * i + 3].copy_from_slice(&at_hub);
                h[3 * (n + i)..3 * (n + i) + 3].fill(0.0);
            }
            disks[3 * i..3 * i + 3].fill(0.0);
            if let Sampling::Blades { stations, moments } = sampling {
                let [e1, e2, n] = moments.axes();
                let wanted = n.map(|c| c != 0.0);
                let w = &mut self.scratch[..stations.len()];
                for (v, s) in w.iter_mut().zip(stations) {
                    let u = velocity(s.motion.position(t), t, wanted);
                    *v = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
                }
                let [w0, omega1, omega2] = moments.equivalent(t, w)?;
                let along = at_hub[0] * n[0] + at_hub[1] * n[1] + at_hub[2] * n[2];
                for k in 0..3 {
                    hubs[3 * i + k] += (w0 - along) * n[k];
                    disks[3 * i + k] = omega1 * e1[k] + omega2 * e2[k];
                }
            }
        }
        Ok(())
    }
}

/// The blade stations of `hub`'s rotor when it has 3 or more blades: the disk's normal
/// against the thrust, the stations' rpm the angular velocity about it (positive from
/// `e_1` towards `e_2`, `turb_field::stations`).
pub fn rotor_of(hub: &Hub, stations: &[f64]) -> Option<Rotor> {
    let normal = hub.thrust_axis.map(|a| -a);
    let w = hub.angular_velocity_rad_s;
    let about_normal = w[0] * normal[0] + w[1] * normal[1] + w[2] * normal[2];
    (hub.blades >= 3).then(|| Rotor {
        name: Some(hub.label.clone()),
        hub: hub.position_ft,
        normal,
        radius: hub.radius_ft,
        blades: hub.blades as usize,
        rpm: about_normal * 60.0 / (2.0 * std::f64::consts::PI),
        stations: stations.to_vec(),
    })
}
