//! [`WindEnvironment`]: the wind a vehicle meets along its flight path, step by step.
//!
//! Per step, from the flight state (height above ground, true airspeed relative to the air
//! mass, attitude):
//! 1. The turbulence parameters at that height (`TurbulenceSpec::params`: the low-altitude
//!    model below 1000 ft, the exceedance table above 2000 ft, parameters interpolated
//!    between) and the airspeed `V_eff = max(V, floor)` move the gust generator
//!    ([`turb_filters::GustGenerator::set_conditions`]): its filter states are carried in
//!    normalized form, so a new intensity acts on the next sample and a new length or
//!    airspeed changes only the time scale, with no variance jump. A constant flight state
//!    gives the numbers of the stationary generator of the same noise source exactly (by
//!    default the environment draws the stream [`WIND_STREAM`], not `turb gust`'s: the two
//!    commands are independent unless one is told to draw the other's).
//! 2. The gust `[u_g, v_g, w_g]` is in turbulence axes (along the mean wind) below 1000 ft
//!    and in body axes above 2000 ft (MIL-F-8785C); it goes to body axes by
//!    `C_bn C_nt(psi_w)` below, unchanged above, and by the slerp between the two rotations
//!    in the blend band. The rotational gusts `p q r` are body quantities (gradients along
//!    the path and span) and are not rotated.
//! 3. The mean wind `u_w(h)` ([`Shear`]) blows toward `psi_w` in NED; timed gusts add in
//!    NED; 1-cosine gusts add in body axes at the distance flown.
//!
//! Body output `W_b = C_bn (W_mean + W_turb,n + W_timed) + W_gust,b` (the velocity of the
//! air relative to the ground, in body axes: the vehicle's air-relative velocity is
//! `v_b - W_b`), and the same in NED for logging. Every length in ft, speed in ft/s.
//!
//! Hover and low speed: the frozen-field models need the speed relative to the air mass;
//! below `airspeed_floor_ft_s` the floor is used and the sample says so. The thesis's hover
//! (a vehicle holding position in a wind of W20 at 20 ft) is the airspeed `V = W20`.

use crate::error::{Result, WindError, positive};
use crate::frames::{self, Dcm, IDENTITY};
use crate::gust::{GustStart, OneMinusCosine, TimedGust, one_minus_cosine};
use crate::shear::Shear;
pub use turb_filters::NoiseSource;

/// The stream name of the wind environment unless told otherwise: that of `turb wind`.
pub const WIND_STREAM: &str = "wind";
use turb_filters::{GustConfig, GustGenerator, Method, RateSigns};
use turb_spectra::{LengthUnit, Model, TurbulenceParams, TurbulenceSpec};

/// Heights (ft) between which the frame is blended from turbulence to body axes.
pub const BLEND_BAND_FT: [f64; 2] = [1000.0, 2000.0];

/// The wind environment's configuration (builder); validate with [`WindConfig::check`].
#[derive(Debug, Clone, PartialEq)]
pub struct WindConfig {
    /// Spectral model.
    pub model: Model,
    /// The turbulence description without its altitude: `spec`, `w20` (ft/s) or
    /// `severity`, `exceedance`, `span` (ft); the altitude comes from each flight state.
    pub turbulence: TurbulenceSpec,
    /// Step, s.
    pub dt_s: f64,
    /// State-space realization method (zoh, tustin, recursive, exact).
    pub method: Method,
    /// The noise source: the seed and the identity (default the name [`WIND_STREAM`], that
    /// of `turb wind`).
    pub noise: NoiseSource,
    /// Rate-gust signs.
    pub signs: RateSigns,
    /// Where the mean wind comes from, deg clockwise from north.
    pub wind_from_deg: f64,
    /// Mean wind at 20 ft, ft/s (the mean wind of the profile; default the turbulence's W20,
    /// given or its severity's, else 0).
    pub mean_wind_20ft_ft_s: Option<f64>,
    /// The mean-wind profile.
    pub shear: Shear,
    /// Smallest airspeed the turbulence models are evaluated at, ft/s (> 0).
    pub airspeed_floor_ft_s: f64,
    /// 1-cosine gusts (body axes).
    pub gusts: Vec<OneMinusCosine>,
    /// Timed gusts (NED).
    pub timed_gusts: Vec<TimedGust>,
}

impl WindConfig {
    /// Dryden-or-von-Karman turbulence described by `turbulence` (its altitude ignored)
    /// at step `dt_s`; ZOH, seed 0, wind from north, no shear, a 1 ft/s airspeed floor, no
    /// discrete gusts.
    pub fn new(model: Model, turbulence: TurbulenceSpec, dt_s: f64) -> Self {
        Self {
            model,
            turbulence: TurbulenceSpec { altitude: None, ..turbulence },
            dt_s,
            method: Method::Zoh,
            noise: NoiseSource::new(0, WIND_STREAM),
            signs: RateSigns::default(),
            wind_from_deg: 0.0,
            mean_wind_20ft_ft_s: None,
            shear: Shear::None,
            airspeed_floor_ft_s: 1.0,
            gusts: Vec::new(),
            timed_gusts: Vec::new(),
        }
    }

    /// Validates every parameter (a first flight state is checked by
    /// [`ValidWindConfig::environment`]).
    pub fn check(&self) -> Result<ValidWindConfig> {
        positive("dt_s", self.dt_s)?;
        positive("airspeed_floor_ft_s", self.airspeed_floor_ft_s)?;
        // the span is fixed for the whole run: refused here, not at the first step
        positive("span", self.turbulence.span)?;
        if self.turbulence.units != LengthUnit::Feet {
            return Err(WindError::InvalidParameter(turb_names::InvalidParameter::new(
                "turbulence.units",
                "feet (the environment works in ft; convert at the boundary)",
                f64::NAN,
            )));
        }
        if !self.wind_from_deg.is_finite() {
            return Err(invalid("wind_from_deg", "finite", self.wind_from_deg));
        }
        match self.shear {
            Shear::Log { z0_ft } if !(z0_ft > 0.0 && z0_ft < 3.0) => {
                return Err(invalid("shear z0_ft", "in (0, 3) ft", z0_ft));
            }
            Shear::Power { alpha } if !(alpha.is_finite() && alpha > 0.0) => {
                return Err(invalid("shear alpha", "finite and > 0", alpha));
            }
            _ => {}
        }
        // the mean wind at 20 ft, named as given: its own key, or the turbulence's W20
        let (name, w20) = match (self.mean_wind_20ft_ft_s, self.turbulence.w20) {
            (Some(m), _) => ("mean_wind_20ft_ft_s", m),
            (None, Some(w)) => ("w20 (the mean wind's default)", w),
            (None, None) => ("w20", self.turbulence.severity.map_or(0.0, |s| s.w20_ft_s())),
        };
        if !(w20.is_finite() && w20 >= 0.0) {
            return Err(invalid(name, "finite and >= 0", w20));
        }
        for (i, g) in self.gusts.iter().enumerate() {
            positive(format!("gusts[{i}].length_ft"), g.length_ft)?;
            let start = match g.start {
                GustStart::DistanceFt(x) | GustStart::TimeS(x) => x,
            };
            if !(g.amplitude_ft_s.is_finite() && start.is_finite()) {
                return Err(invalid(
                    &format!("gusts[{i}] amplitude and start"),
                    "finite",
                    f64::NAN,
                ));
            }
        }
        for (i, g) in self.timed_gusts.iter().enumerate() {
            let durations = [g.rise_s, g.fall_s];
            if durations.iter().any(|d| !(d.is_finite() && *d > 0.0))
                || !(g.hold_s.is_finite() && g.hold_s >= 0.0)
            {
                return Err(invalid(
                    &format!("timed_gusts[{i}] durations"),
                    "rise, fall > 0, hold >= 0",
                    f64::NAN,
                ));
            }
            let n = g.direction_ned.iter().map(|v| v * v).sum::<f64>();
            if !(n.is_finite() && n > 0.0 && g.magnitude_ft_s.is_finite()) {
                return Err(invalid(
                    &format!("timed_gusts[{i}] direction"),
                    "finite and not zero",
                    n,
                ));
            }
        }
        if matches!(self.method, Method::Sinusoids(_) | Method::Fft) {
            return Err(WindError::InvalidParameter(turb_names::InvalidParameter::new(
                "method",
                "a state-space method (zoh, tustin, recursive, exact)",
                self.method,
            )));
        }
        let psi_w = frames::toward_heading(self.wind_from_deg);
        let c_nt = frames::ned_from_turbulence(psi_w);
        Ok(ValidWindConfig { cfg: self.clone(), mean_w20_ft_s: w20, c_nt, toward: psi_w.sin_cos() })
    }
}

fn invalid(name: &str, requirement: &'static str, value: f64) -> WindError {
    WindError::InvalidParameter(turb_names::InvalidParameter::new(
        name.to_string(),
        requirement,
        value,
    ))
}

/// A validated configuration: makes environments.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidWindConfig {
    cfg: WindConfig,
    mean_w20_ft_s: f64,
    /// `C_nt(psi_w)`.
    c_nt: Dcm,
    /// `(sin psi_w, cos psi_w)`.
    toward: (f64, f64),
}

/// The flight state of one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightState {
    /// Height above ground, ft (> 0).
    pub height_ft: f64,
    /// True airspeed relative to the air mass, ft/s (>= 0).
    pub airspeed_ft_s: f64,
    /// Roll, pitch, yaw (3-2-1 Euler angles, body from NED), rad.
    pub phi_rad: f64,
    /// Pitch, rad.
    pub theta_rad: f64,
    /// Yaw (heading), rad.
    pub psi_rad: f64,
}

/// The wind of one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindSample {
    /// Wind (air velocity relative to the ground) in body axes, ft/s.
    pub body_ft_s: [f64; 3],
    /// The same in NED, ft/s.
    pub ned_ft_s: [f64; 3],
    /// Rotational gusts `p q r`, body axes, rad/s.
    pub rates_rad_s: [f64; 3],
    /// The generator's raw output `u_g v_g w_g` (turbulence or body axes as the height
    /// says, before any rotation), ft/s, and `p q r`, rad/s.
    pub turbulence: [f64; 6],
    /// `sigma_u, sigma_v, sigma_w` used, ft/s.
    pub sigma_ft_s: [f64; 3],
    /// `L_u, L_v, L_w` used, ft.
    pub length_ft: [f64; 3],
    /// Airspeed the models were evaluated at (`max(V, floor)`), ft/s.
    pub airspeed_used_ft_s: f64,
    /// Whether the airspeed floor was used.
    pub floored: bool,
    /// Mean wind speed at this height, ft/s.
    pub mean_wind_ft_s: f64,
    /// Whether the height was clamped into the shear law's band.
    pub shear_clamped: bool,
}

/// The wind environment: a gust generator following the flight state, frames, mean wind
/// and discrete gusts. One [`WindEnvironment::step`] per time step.
#[derive(Debug, Clone)]
pub struct WindEnvironment {
    cfg: ValidWindConfig,
    generator: GustGenerator,
    step: usize,
    distance_ft: f64,
    gust_starts_ft: Vec<Option<f64>>,
    /// The last (height, airspeed) given and the parameters they gave: a repeated state
    /// skips the parameter formulas.
    last: Option<(f64, f64, TurbulenceParams)>,
    /// The last attitude and height given and what they gave: a repeated attitude and
    /// height skip the trigonometry and the shear law.
    last_geometry: Option<([f64; 4], Geometry)>,
}

/// What depends only on the attitude and the height: the rotations and the mean wind.
#[derive(Debug, Clone, Copy)]
struct Geometry {
    /// `C_bn`.
    c_bn: Dcm,
    /// `C_nb`.
    c_nb: Dcm,
    /// From the generator's axes to body axes.
    g_to_b: Dcm,
    /// The mean wind speed, ft/s, and whether the height was clamped into the shear band.
    mean_wind: (f64, bool),
}

impl ValidWindConfig {
    /// The configuration.
    pub fn config(&self) -> &WindConfig {
        &self.cfg
    }

    /// An environment for realization `realization`, its generator started in the
    /// stationary law of the first flight state `first`.
    pub fn environment(&self, realization: u64, first: &FlightState) -> Result<WindEnvironment> {
        check_state(0, first)?;
        let (params, v) = self.conditions(first)?;
        let gusts = GustConfig::new(self.cfg.model, params, v, self.cfg.dt_s)
            .method(self.cfg.method)
            .signs(self.cfg.signs)
            .noise(self.cfg.noise)
            .check()?;
        Ok(WindEnvironment {
            cfg: self.clone(),
            generator: gusts.generator(realization)?,
            step: 0,
            distance_ft: 0.0,
            gust_starts_ft: self.cfg.gusts.iter().map(|_| None).collect(),
            last: None,
            last_geometry: None,
        })
    }

    /// The mean wind at 20 ft the profile uses, ft/s (the configuration's, or the
    /// turbulence's W20, given or its severity's, or 0).
    pub fn mean_wind_20ft_ft_s(&self) -> f64 {
        self.mean_w20_ft_s
    }

    /// The wind along `states` (one step each) for realization `realization`: an
    /// environment started at `states[0]` and stepped through them. Errors: no states, or a
    /// state refused at its step.
    pub fn record(&self, realization: u64, states: &[FlightState]) -> Result<Vec<WindSample>> {
        let first = states.first().ok_or_else(|| {
            WindError::InvalidParameter(turb_names::InvalidParameter::new(
                "flight states",
                "at least one",
                0.0,
            ))
        })?;
        let mut env = self.environment(realization, first)?;
        states.iter().map(|s| env.step(s)).collect()
    }

    /// The turbulence parameters at the state's height and the airspeed used.
    fn conditions(&self, s: &FlightState) -> Result<(TurbulenceParams, f64)> {
        let t = TurbulenceSpec { altitude: Some(s.height_ft), ..self.cfg.turbulence };
        let v = s.airspeed_ft_s.max(self.cfg.airspeed_floor_ft_s);
        Ok((t.params(self.cfg.model)?, v))
    }

    /// `C_b<-g`: the rotation from the generator's axes to body axes at height `h_ft` for
    /// the attitude `c_bn`.
    fn turbulence_to_body(&self, c_bn: &Dcm, h_ft: f64) -> Dcm {
        let t = (h_ft - BLEND_BAND_FT[0]) / (BLEND_BAND_FT[1] - BLEND_BAND_FT[0]);
        if t >= 1.0 {
            return IDENTITY;
        }
        frames::slerp(&frames::mul(c_bn, &self.c_nt), &IDENTITY, t)
    }
}

pub(crate) fn check_state(step: usize, s: &FlightState) -> Result<()> {
    let bad = |name, requirement, value| WindError::FlightState { step, name, requirement, value };
    if !(s.height_ft.is_finite() && s.height_ft > 0.0) {
        return Err(bad("height_ft", "finite and > 0 (above ground)", s.height_ft));
    }
    if !(s.airspeed_ft_s.is_finite() && s.airspeed_ft_s >= 0.0) {
        return Err(bad("airspeed_ft_s", "finite and >= 0", s.airspeed_ft_s));
    }
    for (name, v) in [("phi_rad", s.phi_rad), ("theta_rad", s.theta_rad), ("psi_rad", s.psi_rad)] {
        if !v.is_finite() {
            return Err(bad(name, "finite", v));
        }
    }
    Ok(())
}

impl WindEnvironment {
    /// Steps taken so far.
    pub fn steps(&self) -> usize {
        self.step
    }

    /// Sets the mean wind at 20 ft, ft/s (finite, >= 0), for this step on: the profile
    /// (shear) and the direction stay the configuration's. A simulator's mean wind that
    /// changes along the run (an FMU input).
    pub fn set_mean_wind_20ft_ft_s(&mut self, w20_ft_s: f64) -> Result<()> {
        if !(w20_ft_s.is_finite() && w20_ft_s >= 0.0) {
            return Err(invalid("mean_wind_20ft_ft_s", "finite and >= 0", w20_ft_s));
        }
        if w20_ft_s != self.cfg.mean_w20_ft_s {
            self.cfg.mean_w20_ft_s = w20_ft_s;
            self.last_geometry = None;
        }
        Ok(())
    }

    /// The wind at the current step for flight state `s`, then advances one step.
    pub fn step(&mut self, s: &FlightState) -> Result<WindSample> {
        check_state(self.step, s)?;
        let time_s = self.step as f64 * self.cfg.cfg.dt_s;
        let discrete = self.discrete_gusts(time_s);
        let (params, v) = match self.last {
            Some((h, a, p)) if h == s.height_ft && a == s.airspeed_ft_s => {
                (p, a.max(self.cfg.cfg.airspeed_floor_ft_s))
            }
            _ => {
                let (p, v) = self.cfg.conditions(s)?;
                self.last = Some((s.height_ft, s.airspeed_ft_s, p));
                (p, v)
            }
        };
        self.generator.set_conditions(params, v)?;
        let g = self.generator.step();
        let Geometry { c_bn, c_nb, g_to_b, mean_wind: (u_w, clamped) } = self.geometry(s);
        let cfg = &self.cfg;
        let turb_b = frames::apply(&g_to_b, [g[0], g[1], g[2]]);
        let (sw, cw) = cfg.toward;
        let mut ned = frames::apply(&c_nb, turb_b);
        ned[0] += u_w * cw;
        ned[1] += u_w * sw;
        for t in &cfg.cfg.timed_gusts {
            let d = t.ned_ft_s(time_s);
            (0..3).for_each(|i| ned[i] += d[i]);
        }
        let mut body = frames::apply(&c_bn, ned);
        (0..3).for_each(|i| body[i] += discrete[i]);
        self.distance_ft += v * cfg.cfg.dt_s;
        self.step += 1;
        Ok(WindSample {
            body_ft_s: body,
            ned_ft_s: frames::apply(&c_nb, body),
            rates_rad_s: [g[3], g[4], g[5]],
            turbulence: g,
            sigma_ft_s: params.sigma(),
            length_ft: params.length(),
            airspeed_used_ft_s: v,
            floored: s.airspeed_ft_s < cfg.cfg.airspeed_floor_ft_s,
            mean_wind_ft_s: u_w,
            shear_clamped: clamped,
        })
    }

    /// The rotations and the mean wind of the state's attitude and height (the last step's
    /// when they are the same).
    fn geometry(&mut self, s: &FlightState) -> Geometry {
        let key = [s.phi_rad, s.theta_rad, s.psi_rad, s.height_ft];
        if let Some((k, g)) = self.last_geometry
            && k == key
        {
            return g;
        }
        let c_bn = frames::body_from_ned(s.phi_rad, s.theta_rad, s.psi_rad);
        let cfg = &self.cfg;
        let g = Geometry {
            c_bn,
            c_nb: frames::transpose(&c_bn),
            g_to_b: cfg.turbulence_to_body(&c_bn, s.height_ft),
            mean_wind: cfg.cfg.shear.speed_ft_s(cfg.mean_w20_ft_s, s.height_ft),
        };
        self.last_geometry = Some((key, g));
        g
    }

    /// The 1-cosine gusts in body axes at this step (distance flown `self.distance_ft`).
    fn discrete_gusts(&mut self, time_s: f64) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (g, start) in self.cfg.cfg.gusts.iter().zip(self.gust_starts_ft.iter_mut()) {
            let begun = match g.start {
                GustStart::DistanceFt(x0) => Some(x0),
                GustStart::TimeS(t0) if time_s >= t0 => {
                    Some(*start.get_or_insert(self.distance_ft))
                }
                GustStart::TimeS(_) => None,
            };
            if let Some(x0) = begun {
                out[g.axis.index()] +=
                    one_minus_cosine(self.distance_ft - x0, g.amplitude_ft_s, g.length_ft);
            }
        }
        out
    }
}
