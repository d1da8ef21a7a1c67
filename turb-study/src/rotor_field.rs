//! `rotor-field`: a multirotor flown through turbulence that differs across it (per-rotor
//! gusts from the correlated field at its hubs, [`turb_field`], [`turb_vehicles::rotor_gusts`])
//! against the point model (`u v w` at the centre of gravity with the MIL-F-8785C rotational
//! gusts `p_g q_g r_g`), the same spectra, over a list of altitudes (the low-altitude model:
//! `L_w = h`, so the rotor spacing over `L_w` sweeps with it). `docs/spatial-turbulence.md`
//! section 8.
//!
//! Per altitude, both responses of the closed loop (roll rate `p`, pitch rate `q`, heave
//! velocity `w`) are computed two ways:
//!
//! - **Analytic** (exact for the linear model; no sampling error): the two-sided output PSD
//!   `S_y(w) = H(jw) S_x(w) H(jw)^H` with `H = C (jw I - A)^-1 G`, where for the per-rotor
//!   model `G = G_rot` and `S_x` is the field's `3N x 3N` cross-spectral matrix at the hubs
//!   (`S_x = conj(S)` of [`turb_field::CrossSpectra::spectrum`], whose `S_ab` belongs to
//!   `E x_a(t) x_b(t + tau)`), and for the point model `G = Bt` and `S_x` the `6 x 6` matrix
//!   of the point spectra: `Phi_u, Phi_v, Phi_w, Phi_p` (one-sided, halved) and
//!   `q = H_q w`, `r = H_r v` with the MIL rate filters `H_q = +-(jw / V) / (1 + jw 4b / (pi V))`,
//!   `H_r = -+(jw / V) / (1 + jw 3b / (pi V))` (so `S_qw = H_q Phi_w / 2`). The variance is
//!   `2 int_0^{pi / dt} S_y dw` (to the Nyquist frequency of the simulation it is compared
//!   with), by the trapezoidal rule on a grid of [`POINTS_PER_DECADE`] points per decade
//!   from [`LOWEST_HZ`], with `S_y(w_min) w_min` for `[0, w_min]`.
//! - **Simulated**: `R` independent realizations of each model, flown by `lsim` (inputs
//!   linear between samples). The per-rotor gusts are the field at the hubs (Veers
//!   synthesis). The point gusts are Gaussian with the exact spectra too, whatever the
//!   source's method: `u v w` the same field at one point (the centre of gravity), `q` and
//!   `r` that `w` and `v` through the MIL rate filters, and `p` the exact discretization of
//!   its first-order forming filter (`turb_filters::forming::roll_filter`, the same for both
//!   models), so the two models differ by their spatial structure alone and neither by a
//!   realization method (the sum of sinusoids puts all of a long `L_u`'s spectrum below
//!   `V / L_u` into one or two terms, whose responses are far from Gaussian). The mean square of each over the record after a settling time of ten
//!   closed-loop slowest time constants, averaged over the realizations with the standard
//!   error `sd / sqrt(R)`; the RMS is its square root, with the delta-method error
//!   `se / (2 RMS)`. `z = (RMS_sim - RMS_analytic) / se` checks the analytic numbers (and
//!   the conventions in them) against the generators.
//!
//! Where the point model is adequate is told per axis by the ratio of the analytic PSDs,
//! `10 log10(S_rot / S_point)` dB, against frequency (the figure and the table), by the RMS
//! ratio, and by the power ratio in each decade of [`BANDS_HZ`],
//! `10 log10(int_band S_rot / int_band S_point)`: within [`ADEQUATE_DB`] the point model
//! gives that band's power to 26 %. (A band ratio, not the first frequency where the PSD
//! ratio leaves 1 dB: the PSDs have notches, at the front-to-rear delay's half period among
//! others, where a ratio of small numbers swings without weight in the response.)
//!
//! The gradient limit beside it (`docs/spatial-turbulence.md` section 7): the one-sided
//! spectrum of the two-point lateral gradient `(w(+b/2) - w(-b/2)) / b` of the field's `w`
//! component, `(G_33(Omega, 0) - G_33(Omega, b)) / (b/2)^2`, over the MIL `Phi_p(Omega)` of the
//! same b, at the spatial frequencies `Omega L_w` of [`GRADIENT_OMEGA_L`].
//!
//! Noise: realization `r` of the streams `studies.KEY.field.H` (the hubs),
//! `studies.KEY.cg.H` (the point model's `u v w`) and `studies.KEY.roll.H` (its `p`), H the
//! altitude in ft, of the source's seed: every altitude and model draws its own.

use crate::convert::{gust_config, turbulence};
use crate::error::{Context, Result, Stop, StudyError};
use crate::results::StudyResult;
use crate::schema::{RotorFieldStudy, Scenario, Source, TheoreticalSource};
use crate::summary::{MeanSe, RotorFieldAxis, RotorFieldCase, RotorFieldRecord, StudyRecord};
use faer::{Mat, c64};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::f64::consts::PI;
use turb_field::{FieldSettings, Point, Points, ValidField};
use turb_filters::Method;
use turb_filters::forming::{rate_filter, rate_time_constants};
use turb_lti_sim::{Interpolation, NoiseSource, StateSpace, lsim};
use turb_output::Table;
use turb_plot::{Line, LineFigure, LineStyle, Panel};
use turb_spectra::{Component, Spectra, ValidTurbulence};
use turb_vehicles::{LinearVehicle, RotorGusts, presets, time_constants};

/// The responses compared: roll rate (rad/s), pitch rate (rad/s), heave velocity (ft/s).
pub const AXES: [(&str, &str); 3] = [("p", "rad/s"), ("q", "rad/s"), ("w", "ft/s")];

/// Lowest frequency of the analytic grid, Hz.
pub const LOWEST_HZ: f64 = 1e-3;

/// Points per decade of the analytic grid.
pub const POINTS_PER_DECADE: f64 = 40.0;

/// The power ratio within which the point model is called adequate, dB.
pub const ADEQUATE_DB: f64 = 1.0;

/// The spatial frequencies `Omega L_w` of the gradient ratio, with their keys.
pub const GRADIENT_OMEGA_L: [(&str, f64); 3] = [("0p01", 0.01), ("1", 1.0), ("10", 10.0)];

/// The decades of the band power ratios, Hz, with their keys in the summary.
pub const BANDS_HZ: [(&str, [f64; 2]); 4] = [
    ("0p001_0p01_hz", [0.001, 0.01]),
    ("0p01_0p1_hz", [0.01, 0.1]),
    ("0p1_1_hz", [0.1, 1.0]),
    ("1_10_hz", [1.0, 10.0]),
];

/// The closed loop and its two gust systems.
struct Flight {
    closed: LinearVehicle,
    rotors: RotorGusts,
    per_rotor: StateSpace,
    point: StateSpace,
    /// Output indices of [`AXES`].
    outputs: [usize; 3],
    /// Settling time before the statistics, s.
    settle_s: f64,
}

/// Memory held by the study, bytes: the realizations of one altitude's field at the hubs
/// (`R x n x 3N`, up to 8 rotors counted), and per flight in flight (one per thread) the
/// point gusts and the responses (outputs and states, up to 64) of `n` samples.
pub fn memory_bytes(f: &RotorFieldStudy, n: f64, threads: f64) -> f64 {
    let r = f.realizations as f64;
    let records = 8.0 * r * n * 3.0 * 8.0;
    let per_flight = 8.0 * n * (6.0 + 3.0 + 2.0 * 64.0);
    records + threads.min(r) * per_flight
}

/// Runs the study `k`.
pub fn rotor_field(k: &str, f: &RotorFieldStudy, s: &Scenario, stop: Stop) -> Result<StudyResult> {
    let Source::Theoretical(t) = &s.sources[&f.source] else { unreachable!("validated") };
    let flight = flight(f).context(|| format!("studies.{k}: {} at {}", f.preset, f.level))?;
    let span_ft = f.span_ft.unwrap_or_else(|| separation(&flight.rotors, 1));
    let dt = s.scenario.dt_s;
    let omega = grid(dt);
    let seed = s.noise_of(&f.source).seed;
    let cases: Vec<CaseModel> = f
        .altitudes_ft
        .iter()
        .map(|&h| case_model(k, (t, h, span_ft), (&flight, f), (dt, seed)))
        .collect::<Result<_>>()?;
    let analytic: Vec<Analytic> =
        cases.par_iter().map(|c| analytic(&flight, c, &omega)).collect::<Result<_>>()?;
    let simulated = simulate(&flight, &cases, (f, dt), stop)?;
    let record = record(f, (&flight, span_ft), &cases, (&analytic, &simulated), &omega)?;
    let table = table(&cases, &analytic, &omega);
    let figure = figure(k, f, &record, &table);
    Ok(StudyResult { table, figure, summary: StudyRecord::RotorField(record) })
}

/// The preset at the level, closed by the control law, with its per-rotor and point gust
/// systems.
fn flight(f: &RotorFieldStudy) -> Result<Flight> {
    let parts = presets::preset_parts(&f.preset)
        .ok_or_else(|| StudyError::Invalid(format!("'{}' has no rotor model", f.preset)))??;
    let open = parts.at(f.level)?;
    let (closed, _) = f.control_law.apply(&open)?;
    let rotors = parts.rotor_gusts(f.level)?;
    let per_rotor = rotors.gust_system(&closed)?;
    let point = closed.gust_system()?;
    let outputs = AXES.map(|(name, _)| closed.output_names().iter().position(|o| *o == name));
    let outputs = match outputs {
        [Some(p), Some(q), Some(w)] => [p, q, w],
        _ => return Err(StudyError::Invalid("the vehicle has no output p, q or w".into())),
    };
    let settle_s = 10.0 * time_constants(&closed)?.slowest_s;
    Ok(Flight { closed, rotors, per_rotor, point, outputs, settle_s })
}

/// The distance between the mean hub positions on the positive and the negative side of
/// body axis `axis`, ft: `1` lateral (right minus left, the span the rotors sample), `0`
/// longitudinal (front minus rear). A side with no hub counts as 0.
fn separation(rotors: &RotorGusts, axis: usize) -> f64 {
    let side = |positive: bool| {
        let v: Vec<f64> = rotors
            .hubs()
            .iter()
            .map(|h| h.position_ft[axis])
            .filter(|x| *x != 0.0 && (*x > 0.0) == positive)
            .collect();
        v.iter().sum::<f64>() / v.len().max(1) as f64
    };
    side(true) - side(false)
}

/// The analytic grid, rad/s: [`POINTS_PER_DECADE`] per decade from [`LOWEST_HZ`] to the
/// Nyquist frequency `pi / dt`.
fn grid(dt: f64) -> Vec<f64> {
    let (lo, hi) = (2.0 * PI * LOWEST_HZ, PI / dt);
    let n = ((hi / lo).log10() * POINTS_PER_DECADE).ceil() as usize;
    (0..=n).map(|i| lo * (hi / lo).powf(i as f64 / n as f64)).collect()
}

/// One altitude: the source at it, its field at the hubs and its point generator.
struct CaseModel {
    altitude_ft: f64,
    turbulence: ValidTurbulence,
    spectra: Spectra,
    /// `(sign_q, sign_r)` and the rate-filter time constants `(4b, 3b) / (pi V)`, s.
    rates: ((f64, f64), (f64, f64)),
    field: ValidField,
    /// The point model: the field at the centre of gravity (`u v w`), the generator of `p`
    /// and the rate filters `w -> q`, `v -> r`.
    cg: ValidField,
    roll: turb_filters::ValidGustConfig,
    rate_filters: [StateSpace; 2],
}

fn case_model(
    k: &str,
    (t, h, span_ft): (&TheoreticalSource, f64, f64),
    (flight, f): (&Flight, &RotorFieldStudy),
    (dt, seed): (f64, u64),
) -> Result<CaseModel> {
    let at = TheoreticalSource {
        altitude_ft: Some(h),
        altitude_m: None,
        span_ft: Some(span_ft),
        span_m: None,
        ..t.clone()
    };
    let turbulence = turbulence(&at).context(|| format!("studies.{k} at {h} ft"))?;
    let tag = |model: &str| NoiseSource::new(seed, &format!("studies.{k}.{model}.{h}"));
    let roll = gust_config(&at, Method::Exact, dt, tag("roll"))?;
    let hubs: Vec<Point> =
        flight.rotors.hubs().iter().map(|h| Point::new(h.label.clone(), h.position_ft)).collect();
    let grid = (dt, (f.duration_s / dt).round() as usize);
    let settings = FieldSettings { coherence: f.coherence, ..FieldSettings::default() };
    let at_points = |points: Vec<Point>, stream: &str| {
        ValidField::new(turbulence, Points::new(points)?, grid, tag(stream), &settings)
    };
    let field = at_points(hubs, "field")?;
    let cg = at_points(vec![Point::new("cg", [0.0; 3])], "cg")?;
    let spectra = Spectra::new(turbulence.model, turbulence.params);
    let (signs, taus) = (at.signs.signs(), rate_time_constants(span_ft, turbulence.airspeed));
    let v = turbulence.airspeed;
    let rate_filters = [
        rate_filter(signs.0, v, taus.0)?.to_state_space()?,
        rate_filter(signs.1, v, taus.1)?.to_state_space()?,
    ];
    Ok(CaseModel {
        altitude_ft: h,
        turbulence,
        spectra,
        rates: (signs, taus),
        field,
        cg,
        roll,
        rate_filters,
    })
}

/// The analytic two-sided PSDs of one altitude, per axis and frequency, and the variances.
struct Analytic {
    rotors: [Vec<f64>; 3],
    point: [Vec<f64>; 3],
    rms_rotors: [f64; 3],
    rms_point: [f64; 3],
}

fn analytic(flight: &Flight, c: &CaseModel, omega: &[f64]) -> Result<Analytic> {
    let h_rot = flight.per_rotor.freq_response(omega)?;
    let h_pt = flight.point.freq_response(omega)?;
    let mut rotors: [Vec<f64>; 3] = Default::default();
    let mut point: [Vec<f64>; 3] = Default::default();
    for (k, &w) in omega.iter().enumerate() {
        let s_rot = field_matrix(&c.field, w);
        let s_pt = point_matrix(c, w)?;
        for (a, &o) in flight.outputs.iter().enumerate() {
            rotors[a].push(quadratic(&h_rot[k], o, &s_rot));
            point[a].push(quadratic(&h_pt[k], o, &s_pt));
        }
    }
    Ok(Analytic {
        rms_rotors: rotors.each_ref().map(|s| variance(omega, s).sqrt()),
        rms_point: point.each_ref().map(|s| variance(omega, s).sqrt()),
        rotors,
        point,
    })
}

/// `S_x` of the field at the hubs (`E x x^H` convention, module docs), `3N x 3N`: the
/// matrix [`turb_field::CrossSpectra::fill`] gives each mutually correlated group (zero
/// between groups).
fn field_matrix(field: &ValidField, w: f64) -> Mat<c64> {
    let n = field.channels();
    let sp = field.spectra();
    let mut s = Mat::<c64>::zeros(n, n);
    for group in sp.groups() {
        let mut m = Mat::<c64>::zeros(group.len(), group.len());
        sp.fill(&group, w, &mut m);
        for (p, &c) in group.iter().enumerate() {
            for (q, &d) in group.iter().enumerate() {
                s[(c, d)] = m[(p, q)];
            }
        }
    }
    s
}

/// `S_x` of the point gusts `u v w p q r` at `w` rad/s (module docs), `6 x 6`.
fn point_matrix(c: &CaseModel, w: f64) -> Result<Mat<c64>> {
    let v = c.turbulence.airspeed;
    let half = |comp: Component| -> Result<f64> { Ok(c.spectra.temporal(comp, w, v)? / 2.0) };
    let ((sq, sr), (tq, tr)) = c.rates;
    let hq = c64::new(0.0, sq * w / v) / c64::new(1.0, w * tq);
    let hr = c64::new(0.0, sr * w / v) / c64::new(1.0, w * tr);
    let (su, sv, sw, sp) =
        (half(Component::U)?, half(Component::V)?, half(Component::W)?, half(Component::P)?);
    let mut m = Mat::<c64>::zeros(6, 6);
    m[(0, 0)] = c64::new(su, 0.0);
    m[(1, 1)] = c64::new(sv, 0.0);
    m[(2, 2)] = c64::new(sw, 0.0);
    m[(3, 3)] = c64::new(sp, 0.0);
    m[(4, 4)] = c64::new(hq.norm_sqr() * sw, 0.0);
    m[(5, 5)] = c64::new(hr.norm_sqr() * sv, 0.0);
    m[(4, 2)] = hq * sw;
    m[(2, 4)] = hq.conj() * sw;
    m[(5, 1)] = hr * sv;
    m[(1, 5)] = hr.conj() * sv;
    Ok(m)
}

/// `h_o S h_o^H` for row `o` of `h` (real: S is Hermitian).
fn quadratic(h: &Mat<c64>, o: usize, s: &Mat<c64>) -> f64 {
    let m = s.nrows();
    let mut acc = c64::new(0.0, 0.0);
    for c in 0..m {
        let hc = h[(o, c)];
        for d in 0..m {
            acc += hc * s[(c, d)] * h[(o, d)].conj();
        }
    }
    acc.re
}

/// `2 int_0^{w_max} S dw` of a two-sided PSD on the grid: trapezoids, and `S(w_0) w_0` below.
fn variance(omega: &[f64], s: &[f64]) -> f64 {
    let below = s[0] * omega[0];
    let trapezoids: f64 =
        omega.windows(2).zip(s.windows(2)).map(|(w, y)| 0.5 * (y[0] + y[1]) * (w[1] - w[0])).sum();
    2.0 * (below + trapezoids)
}

/// Per altitude and model, the mean square per axis of each realization.
type MeanSquares = Vec<[Vec<[f64; 3]>; 2]>;

/// Simulates every altitude: the realizations of each field are synthesized together (each
/// frequency's factor computed once for all of them, [`ValidField::streams`]), then every
/// flight runs in parallel; results are kept in realization order, so they do not depend
/// on the thread count.
fn simulate(
    flight: &Flight,
    cases: &[CaseModel],
    (f, dt): (&RotorFieldStudy, f64),
    stop: Stop,
) -> Result<MeanSquares> {
    let n = (f.duration_s / dt).round() as usize;
    let skip = ((flight.settle_s / dt).ceil() as usize).min(n / 2);
    let time: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let mean_squares = |sys: &StateSpace, inputs: &[f64]| -> Result<[f64; 3]> {
        let out = lsim(sys, inputs, &time, None, Interpolation::Foh)?;
        let p = out.n_outputs;
        let used = &out.outputs[skip * p..];
        Ok(flight.outputs.map(|o| {
            used.iter().skip(o).step_by(p).map(|y| y * y).sum::<f64>() / (n - skip) as f64
        }))
    };
    cases
        .iter()
        .map(|case| -> Result<[Vec<[f64; 3]>; 2]> {
            stop.check()?;
            let hubs = records(&case.field, f.realizations)?;
            let rotors: Vec<[f64; 3]> = hubs
                .par_iter()
                .map(|x| mean_squares(&flight.per_rotor, x))
                .collect::<Result<_>>()?;
            drop(hubs);
            stop.check()?;
            let cg = records(&case.cg, f.realizations)?;
            let point: Vec<[f64; 3]> = cg
                .par_iter()
                .enumerate()
                .map(|(r, x)| {
                    mean_squares(&flight.point, &point_gusts(case, (x, &time), r as u64)?)
                })
                .collect::<Result<_>>()?;
            Ok([rotors, point])
        })
        .collect()
}

/// Realizations `0 .. lanes` of `field`, each `samples x channels` (time-major).
fn records(field: &ValidField, lanes: usize) -> Result<Vec<Vec<f64>>> {
    let len = field.samples() * field.channels();
    let mut outs = vec![vec![0.0; len]; lanes];
    let mut refs: Vec<&mut [f64]> = outs.iter_mut().map(Vec::as_mut_slice).collect();
    field.streams(0, lanes)?.fill_lanes(&mut refs)?;
    Ok(outs)
}

/// Realization `r` of the point model's `u v w p q r` (time-major) from the field record
/// `cg` at the centre of gravity (module docs).
fn point_gusts(case: &CaseModel, (cg, time): (&[f64], &[f64]), r: u64) -> Result<Vec<f64>> {
    let n = time.len();
    let channel = |i: usize| cg.iter().skip(i).step_by(3).copied().collect::<Vec<_>>();
    let (v, w) = (channel(1), channel(2));
    let p = case.roll.generate(n, r)?.component(3);
    let [fq, fr] = &case.rate_filters;
    let q = lsim(fq, &w, time, None, Interpolation::Foh)?.outputs;
    let rr = lsim(fr, &v, time, None, Interpolation::Foh)?.outputs;
    let mut out = Vec::with_capacity(6 * n);
    for k in 0..n {
        out.extend_from_slice(&cg[3 * k..3 * k + 3]);
        out.extend_from_slice(&[p[k], q[k], rr[k]]);
    }
    Ok(out)
}

/// `int S dw` over the grid intervals inside `[lo, hi]` Hz (trapezoids).
fn band_power(omega: &[f64], s: &[f64], [lo, hi]: [f64; 2]) -> f64 {
    let inside = |w: f64| (2.0 * PI * lo..=2.0 * PI * hi).contains(&w);
    omega
        .windows(2)
        .zip(s.windows(2))
        .filter(|(w, _)| inside(w[0]) && inside(w[1]))
        .map(|(w, y)| 0.5 * (y[0] + y[1]) * (w[1] - w[0]))
        .sum()
}

/// The power ratio per band of [`BANDS_HZ`] (those inside the grid), dB.
fn band_ratios_db(omega: &[f64], rotors: &[f64], point: &[f64]) -> BTreeMap<String, f64> {
    let top_hz = omega.last().map_or(0.0, |w| w / (2.0 * PI));
    BANDS_HZ
        .iter()
        .filter(|(_, [_, hi])| *hi <= top_hz)
        .map(|(key, band)| {
            let r = band_power(omega, rotors, *band) / band_power(omega, point, *band);
            (key.to_string(), 10.0 * r.log10())
        })
        .collect()
}

fn ratio_db(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| 10.0 * (x / y).log10()).collect()
}

fn record(
    f: &RotorFieldStudy,
    (flight, span_ft): (&Flight, f64),
    cases: &[CaseModel],
    (analytic, simulated): (&[Analytic], &MeanSquares),
    omega: &[f64],
) -> Result<RotorFieldRecord> {
    let lateral = separation(&flight.rotors, 1);
    let longitudinal = separation(&flight.rotors, 0);
    let case_records = cases
        .iter()
        .zip(analytic)
        .zip(simulated)
        .map(|((c, an), sim)| {
            let p = &c.turbulence.params;
            let mut axes = BTreeMap::new();
            for (a, (name, unit)) in AXES.iter().enumerate() {
                let column = |m: usize| sim[m].iter().map(|x| x[a]).collect::<Vec<_>>();
                let (rot, pt) = (MeanSe::rms_of(&column(0))?, MeanSe::rms_of(&column(1))?);
                axes.insert(
                    name.to_string(),
                    RotorFieldAxis {
                        unit: unit.to_string(),
                        analytic_rms_rotors: an.rms_rotors[a],
                        analytic_rms_point: an.rms_point[a],
                        rms_ratio: an.rms_rotors[a] / an.rms_point[a],
                        simulated_rms_rotors: rot,
                        simulated_rms_point: pt,
                        z_rotors: (rot.mean - an.rms_rotors[a]) / rot.standard_error,
                        z_point: (pt.mean - an.rms_point[a]) / pt.standard_error,
                        band_ratio_db: band_ratios_db(omega, &an.rotors[a], &an.point[a]),
                    },
                );
            }
            Ok(RotorFieldCase {
                gradient_over_p_g: gradient_ratios(c, span_ft),
                altitude_ft: c.altitude_ft,
                sigma_ft_s: p.sigma(),
                length_ft: p.length(),
                lateral_spacing_over_lw: lateral / p.length()[2],
                longitudinal_spacing_over_lw: longitudinal / p.length()[2],
                axes,
            })
        })
        .collect::<Result<_>>()?;
    Ok(RotorFieldRecord {
        preset: f.preset.clone(),
        level: f.level.to_string(),
        control_law: f.control_law.to_string(),
        coherence: f.coherence.to_string(),
        states: flight.closed.n_states(),
        hubs: flight.rotors.hubs().len(),
        lateral_spacing_ft: lateral,
        longitudinal_spacing_ft: longitudinal,
        point_span_ft: span_ft,
        realizations: f.realizations,
        duration_s: f.duration_s,
        settle_s: flight.settle_s,
        adequate_db: ADEQUATE_DB,
        cases: case_records,
    })
}

/// The two-point gradient spectrum over the MIL `Phi_p` at [`GRADIENT_OMEGA_L`] (module
/// docs), for the `w` component's isotropic field and the point model's span `b`.
fn gradient_ratios(c: &CaseModel, b: f64) -> BTreeMap<String, f64> {
    let p = c.turbulence.params.to_spec(turb_spectra::Specification::MilF8785C);
    let iso =
        turb_field::isotropic::Isotropic::new(c.turbulence.model, p.sigma()[2], p.length()[2]);
    GRADIENT_OMEGA_L
        .iter()
        .map(|(key, omega_l)| {
            let omega = omega_l / p.length()[2];
            let wn = iso.at(omega);
            let g = |d: f64| wn.tensor((d, 0.0))[2][2].re;
            let gradient = (g(0.0) - g(b)) / (b / 2.0).powi(2);
            (key.to_string(), gradient / c.spectra.spatial(Component::P, omega))
        })
        .collect()
}

/// `frequency_hz`, then per altitude and axis the one-sided PSDs per Hz of both models
/// (`G = 4 pi S`) and their ratio in dB.
fn table(cases: &[CaseModel], analytic: &[Analytic], omega: &[f64]) -> Table {
    let mut names = vec!["frequency_hz".to_string()];
    let mut cols = vec![omega.iter().map(|w| w / (2.0 * PI)).collect::<Vec<_>>()];
    let per_hz = |s: &[f64]| s.iter().map(|x| 4.0 * PI * x).collect::<Vec<_>>();
    for (c, an) in cases.iter().zip(analytic) {
        let h = c.altitude_ft;
        for (a, (name, _)) in AXES.iter().enumerate() {
            names.push(format!("h{h}_{name}_rotors"));
            cols.push(per_hz(&an.rotors[a]));
            names.push(format!("h{h}_{name}_point"));
            cols.push(per_hz(&an.point[a]));
            names.push(format!("h{h}_{name}_ratio_db"));
            cols.push(ratio_db(&an.rotors[a], &an.point[a]));
        }
    }
    Table::new(names, cols)
}

fn figure(k: &str, f: &RotorFieldStudy, rec: &RotorFieldRecord, table: &Table) -> LineFigure {
    let col = |name: &str| table.column(name).map(|c| c.to_vec()).unwrap_or_default();
    let x = col("frequency_hz");
    let panels = AXES
        .iter()
        .map(|(name, _)| {
            let mut lines: Vec<Line> = rec
                .cases
                .iter()
                .enumerate()
                .map(|(i, c)| Line {
                    label: format!(
                        "h = {} ft (lateral spacing / L_w = {:.2})",
                        c.altitude_ft, c.lateral_spacing_over_lw
                    ),
                    x: x.clone(),
                    y: col(&format!("h{}_{name}_ratio_db", c.altitude_ft)),
                    style: LineStyle::Solid,
                    colour: i,
                })
                .collect();
            for (sign, label) in [(1.0, "+1 dB"), (-1.0, "-1 dB")] {
                lines.push(Line {
                    label: label.into(),
                    x: vec![x[0], x[x.len() - 1]],
                    y: vec![sign * ADEQUATE_DB; 2],
                    style: LineStyle::Dashed,
                    colour: rec.cases.len(),
                });
            }
            Panel {
                title: format!("{name}: per-rotor field over point model, PSD ratio"),
                x_label: "frequency, Hz".into(),
                y_label: "dB".into(),
                log_x: true,
                log_y: false,
                lines,
                ..Panel::default()
            }
        })
        .collect();
    LineFigure {
        title: format!(
            "{k}: {} ({}, {}) per-rotor gusts against the point model",
            f.preset, f.level, f.control_law
        ),
        panels,
        columns: 3,
    }
}
