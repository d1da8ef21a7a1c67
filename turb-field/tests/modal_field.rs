//! The modal field (random Fourier modes, frozen or swept) at fixed points and on rotating
//! blades, against oracles that do not use the generator.
//!
//! - Rotational sampling: the autocorrelation of `w` at blade stations, averaged over the
//!   record, against `sigma^2 < g(|X(t + tau) - X(t)|) >_t` (the closed-form `g`), at
//!   `V = 0` and `V > 0`; at `V = 0` a frozen field puts all the power at multiples of the
//!   rotor frequency (an exact identity of a periodic record).
//! - Hover: the autocorrelation at one fixed point with sweeping against the quadrature
//!   `R(tau) = (2/3) int E(k) exp(-(k V_s tau)^2 / 2) dk`, the variance against `sigma^2`,
//!   and the approach to the frozen field's `sigma^2 g(V tau)` as `V / V_s` grows.
//! - Two points at zero lag against the tensor `R_ij(d)`; per-component variances at low
//!   altitude.
//!
//! Standard errors: every estimate is the mean over `R` independent realizations of a
//! per-realization statistic (the field is stationary, so each is unbiased whatever the
//! record length); its standard error is the realizations' standard deviation over
//! `sqrt(R)`. The bound [`T_BOUND`] is Student's `t_(R-1)` at a two-sided family-wise
//! 1e-3 over 40 checks per test.

use std::f64::consts::PI;
use turb_field::isotropic::Isotropic;
use turb_field::{FieldError, ModalSettings, Motion, Point, Rotor, Station, ValidModalField};
use turb_lti_sim::NoiseSource;
use turb_spectra::{LengthUnit, Model, Specification, TurbulenceParams, ValidTurbulence};

/// Realizations per estimate.
const R: u64 = 300;

/// `t_299` at `1 - 1e-3 / 80` (scipy.stats.t.isf(1e-3 / 80, 299) = 4.282).
const T_BOUND: f64 = 4.29;

fn isotropic(sigma: f64, length: f64) -> TurbulenceParams {
    TurbulenceParams::isotropic(Specification::MilF8785C, sigma, length, 10.0, LengthUnit::Feet)
        .unwrap()
}

/// The MIL-F-8785C low-altitude turbulence at 50 ft, W20 25.3 ft/s (per component).
fn low_altitude_50ft() -> TurbulenceParams {
    TurbulenceParams::low_altitude(Specification::MilF8785C, 50.0, 25.3, 10.0, LengthUnit::Feet)
        .unwrap()
}

fn modal(
    params: TurbulenceParams,
    stations: Vec<Station>,
    airspeed: f64,
    sweep: f64,
    (dt, n): (f64, usize),
) -> ValidModalField {
    let turbulence = ValidTurbulence { model: Model::VonKarman, params, airspeed };
    let settings = ModalSettings { modes: 256, sweep };
    ValidModalField::new(turbulence, stations, (dt, n), NoiseSource::new(3, "modal-test"), settings)
        .unwrap()
}

/// A rotor of radius 20 ft, `blades` blades, 300 rpm (5 rev/s), stations at 0.5 R and R.
fn rotor(blades: usize) -> Vec<Station> {
    let r = Rotor {
        name: None,
        hub: [0.0; 3],
        normal: [0.0, 0.0, 1.0],
        radius: 20.0,
        blades,
        rpm: 300.0,
        stations: vec![0.5, 1.0],
    };
    r.blade_stations().unwrap()
}

/// Per realization, the lagged products `mean_t x_p(t) x_q(t + lag)` over `t < n - lag` of
/// each pair `(p, q)`; their means over the realizations and standard errors, pair-major.
fn lagged(f: &ValidModalField, pairs: &[(usize, usize)], lags: &[usize]) -> Vec<Vec<(f64, f64)>> {
    let (c, n) = (f.channels(), f.samples());
    let mut per = vec![vec![Vec::new(); lags.len()]; pairs.len()];
    for real in 0..R {
        let rec = f.record(real).unwrap();
        for (&(p, q), out) in pairs.iter().zip(per.iter_mut()) {
            for (&l, v) in lags.iter().zip(out.iter_mut()) {
                let s: f64 = (0..n - l).map(|t| rec[t * c + p] * rec[(t + l) * c + q]).sum();
                v.push(s / (n - l) as f64);
            }
        }
    }
    per.iter().map(|pair| pair.iter().map(|v| mean_se(v)).collect()).collect()
}

fn mean_se(v: &[f64]) -> (f64, f64) {
    let m = v.len() as f64;
    let mean = v.iter().sum::<f64>() / m;
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (m - 1.0);
    (mean, (var / m).sqrt())
}

fn check(what: &str, (est, se): (f64, f64), oracle: f64) -> f64 {
    let z = (est - oracle) / se;
    println!("{what}: estimate {est:.5} +- {se:.5}, oracle {oracle:.5}, z {z:+.2}");
    assert!(z.abs() < T_BOUND, "{what}: z = {z}");
    z
}

/// `sigma^2 < g(|X(t + tau) - X(t)|) >_t` of station `motion` (air-relative path at airspeed
/// `v`) over the estimator's times, with the sweeping `sweep` (0: frozen, closed form).
fn rotational_oracle(
    iso: &Isotropic,
    motion: &Motion,
    (v, sweep): (f64, f64),
    (dt, n, lag): (f64, usize, usize),
) -> f64 {
    let at = |k: usize| {
        let t = k as f64 * dt;
        let s = motion.position(t);
        [s[0] + v * t, s[1], s[2]]
    };
    let sum: f64 = (0..n - lag)
        .map(|t| {
            let (a, b) = (at(t), at(t + lag));
            let r = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
            iso.swept_f_g(r, lag as f64 * dt, sweep).1
        })
        .sum();
    iso.variance() * sum / (n - lag) as f64
}

#[test]
fn rotational_sampling_matches_the_transverse_correlation_in_hover_and_forward_flight() {
    let params = isotropic(1.0, 40.0);
    let iso = Isotropic::new(Model::VonKarman, 1.0, 40.0);
    // 40 samples a revolution; lags of a quarter, a half, one and (forward) several turns
    let dt = 0.2 / 40.0;
    for (v, n, lags) in [(0.0, 400, vec![0, 5, 10, 20, 27]), (20.0, 600, vec![0, 10, 20, 45, 160])]
    {
        let stations = rotor(1);
        let f = modal(params, stations.clone(), v, 0.0, (dt, n));
        // w of blade 0's stations (0.5 R, then R)
        let est = lagged(&f, &[(2, 2), (5, 5)], &lags);
        for (s, est) in est.into_iter().enumerate() {
            for (&l, e) in lags.iter().zip(est) {
                let oracle = rotational_oracle(&iso, &stations[s].motion, (v, 0.0), (dt, n, l));
                check(&format!("V {v} ft/s, {}, lag {l}", stations[s].name), e, oracle);
            }
        }
    }
}

#[test]
fn a_frozen_field_in_hover_puts_a_blade_stations_power_at_multiples_of_the_rotor_speed() {
    // 10 revolutions of 40 samples: the harmonics are every 10th bin of the DFT
    let dt = 0.2 / 40.0;
    let n = 400;
    for sweep in [0.0, 4.0] {
        let f = modal(isotropic(1.0, 40.0), rotor(2), 0.0, sweep, (dt, n));
        let rec = f.record(0).unwrap();
        let w: Vec<f64> = (0..n).map(|t| rec[t * f.channels() + 5]).collect();
        let (mut on, mut off) = (0.0, 0.0);
        for k in 1..n / 2 {
            let x = (0..n).fold((0.0, 0.0), |(re, im), t| {
                let th = -2.0 * PI * (k * t) as f64 / n as f64;
                (re + w[t] * th.cos(), im + w[t] * th.sin())
            });
            let p = x.0 * x.0 + x.1 * x.1;
            if k % 10 == 0 { on += p } else { off += p }
        }
        println!("sweep {sweep} ft/s: power off the harmonics / on them = {:.3e}", off / on);
        if sweep == 0.0 {
            // periodic to roundoff (positions repeat to ~1e-14 of the radius)
            assert!(off / on < 1e-18, "off / on = {}", off / on);
        } else {
            // an evolving field is not periodic: its power leaves the harmonics
            assert!(off / on > 1e-6, "off / on = {}", off / on);
        }
    }
}

#[test]
fn a_swept_field_in_hover_has_the_sweeping_autocorrelation_and_variance() {
    let iso = Isotropic::new(Model::VonKarman, 1.0, 40.0);
    let stations = Station::fixed(vec![Point::new("cg", [0.0; 3])]).unwrap();
    let sweep = 2.0;
    // a / V_s = 26.8 s: lags to twice that
    let (dt, n) = (0.5, 240);
    let f = modal(isotropic(1.0, 40.0), stations.clone(), 0.0, sweep, (dt, n));
    let lags = [0, 10, 27, 54, 107];
    let est = lagged(&f, &[(0, 0), (1, 1), (2, 2)], &lags);
    for (axis, est) in est.into_iter().enumerate() {
        for (&l, e) in lags.iter().zip(est) {
            let oracle = iso.swept_f_g(0.0, l as f64 * dt, sweep).0;
            check(&format!("hover, component {axis}, lag {} s", l as f64 * dt), e, oracle);
        }
    }
    // the rotor in hover with sweeping: |X(t + tau) - X(t)| = 2 r |sin(Omega tau / 2)|
    let stations = rotor(2);
    let (dt, n) = (0.2 / 40.0, 400);
    let f = modal(isotropic(1.0, 40.0), stations.clone(), 0.0, 8.0, (dt, n));
    let lags = [5, 20, 27, 200];
    for (&l, e) in lags.iter().zip(lagged(&f, &[(5, 5)], &lags).remove(0)) {
        let oracle = rotational_oracle(&iso, &stations[1].motion, (0.0, 8.0), (dt, n, l));
        check(&format!("swept rotor in hover, tip, lag {l}"), e, oracle);
    }
}

#[test]
fn the_swept_field_tends_to_the_frozen_field_as_the_airspeed_grows() {
    let iso = Isotropic::new(Model::VonKarman, 1.0, 40.0);
    let a = iso.a();
    let stations = Station::fixed(vec![Point::new("cg", [0.0; 3])]).unwrap();
    let sweep = 2.0;
    let mut gaps = Vec::new();
    for ratio in [1.0, 4.0, 16.0] {
        let v = ratio * sweep;
        // lags of 0.5, 1 and 2 a / V
        let dt = a / (10.0 * v);
        let f = modal(isotropic(1.0, 40.0), stations.clone(), v, sweep, (dt, 300));
        let lags = [5, 10, 20];
        let mut worst = 0.0f64;
        for (&l, e) in lags.iter().zip(lagged(&f, &[(2, 2)], &lags).remove(0)) {
            let tau = l as f64 * dt;
            let swept = iso.swept_f_g(v * tau, tau, sweep).1;
            let frozen = iso.f_g(v * tau).1;
            check(&format!("V / V_s = {ratio}, w, lag {:.2} a / V", tau * v / a), e, swept);
            let z_frozen = (e.0 - frozen) / e.1;
            println!("    frozen g(V tau) = {frozen:.5}, z against it {z_frozen:+.2}");
            worst = worst.max((swept - frozen).abs());
            if ratio == 1.0 && l == 5 {
                // at V = V_s the record is measurably not the frozen field
                assert!(z_frozen.abs() > T_BOUND, "z against frozen = {z_frozen}");
            }
        }
        gaps.push(worst);
    }
    println!("largest |swept - frozen| at V / V_s = 1, 4, 16: {gaps:.4?}");
    assert!(gaps[0] > gaps[1] && gaps[1] > gaps[2] && gaps[2] < 0.02, "{gaps:?}");
}

#[test]
fn two_points_at_zero_lag_have_the_isotropic_tensor() {
    let iso = Isotropic::new(Model::VonKarman, 1.5, 40.0);
    let d = 0.5 * iso.a();
    let e = d / 2f64.sqrt();
    let points = vec![
        Point::new("a", [0.0; 3]),
        Point::new("lateral", [0.0, d, 0.0]),
        Point::new("oblique", [e, e, 0.0]),
    ];
    let f = modal(isotropic(1.5, 40.0), Station::fixed(points).unwrap(), 30.0, 0.0, (0.1, 100));
    let tensor = |s: [f64; 3]| iso.correlation(s);
    let lat = tensor([0.0, d, 0.0]);
    let obl = tensor([e, e, 0.0]);
    let cases = [
        ("u u lateral (g)", 0, 3, lat[0][0]),
        ("v v lateral (f)", 1, 4, lat[1][1]),
        ("w w lateral (g)", 2, 5, lat[2][2]),
        ("u v oblique ((f - g) / 2)", 0, 7, obl[0][1]),
        ("u w oblique (0)", 0, 8, obl[0][2]),
        ("v v at one point (sigma^2)", 1, 1, iso.variance()),
    ];
    let pairs: Vec<(usize, usize)> = cases.iter().map(|c| (c.1, c.2)).collect();
    for (case, est) in cases.iter().zip(lagged(&f, &pairs, &[0])) {
        check(case.0, est[0], case.3);
    }
}

#[test]
fn low_altitude_components_have_their_own_variance_and_are_uncorrelated() {
    let params = low_altitude_50ft();
    let sigma = params.sigma();
    let stations = Station::fixed(vec![Point::new("cg", [0.0; 3])]).unwrap();
    let f = modal(params, stations, 20.0, 0.0, (0.1, 200));
    assert_eq!(f.layout(), turb_field::Layout::PerComponent);
    let est = lagged(&f, &[(0, 0), (1, 1), (2, 2), (0, 2)], &[0]);
    for i in 0..3 {
        check(&format!("variance {i}"), est[i][0], sigma[i] * sigma[i]);
    }
    check("u w", est[3][0], 0.0);
}

#[test]
fn the_sweeping_quadrature_is_the_closed_form_where_it_must_be() {
    let iso = Isotropic::new(Model::VonKarman, 1.0, 1.0);
    // no sweep, or zero lag: exactly the closed forms
    assert_eq!(iso.swept_f_g(0.7, 0.0, 3.0), iso.f_g(0.7));
    assert_eq!(iso.swept_f_g(0.7, 2.0, 0.0), iso.f_g(0.7));
    // a sweep too slow to matter at r = 0.7 (docs/spatial-turbulence.md's g(0.7) = 0.30909)
    let (f, g) = iso.swept_f_g(0.7, 1e-3, 1.0);
    let (f0, g0) = iso.f_g(0.7);
    assert!((f - f0).abs() < 1e-4 && (g - g0).abs() < 1e-4, "{f} {g} against {f0} {g0}");
    assert!((g0 - 0.30909).abs() < 1e-5);
    // at one point: (2/3) int E exp(-(k s)^2 / 2) dk by the trapezoid rule in ln k on a
    // fine grid, an independent quadrature
    for s in [0.05f64, 0.5, 2.0] {
        let (lo, hi, m) = ((1e-7f64).ln(), (60.0 / s).ln(), 400_000);
        let h = (hi - lo) / m as f64;
        let sum: f64 = (0..=m)
            .map(|i| {
                let k = (lo + i as f64 * h).exp();
                let w = if i == 0 || i == m { 0.5 } else { 1.0 };
                w * k * iso.energy(k) * (-0.5 * (k * s).powi(2)).exp()
            })
            .sum();
        let trapezoid = 2.0 / 3.0 * sum * h;
        let (f, g) = iso.swept_f_g(0.0, s, 1.0);
        println!("s {s}: quadrature {f:.8} {g:.8}, trapezoid {trapezoid:.8}");
        assert!((f - trapezoid).abs() < 1e-8 && (g - trapezoid).abs() < 1e-8);
    }
}

#[test]
fn a_stream_in_chunks_is_the_record_and_realizations_are_independent() {
    let f = modal(isotropic(1.0, 40.0), rotor(2), 10.0, 2.0, (0.01, 500));
    let whole = f.record(4).unwrap();
    let c = f.channels();
    let mut s = f.stream(4).unwrap();
    let mut parts = Vec::new();
    for len in [1, 7, 250, 242] {
        let mut buf = vec![0.0; len * c];
        s.fill(&mut buf).unwrap();
        parts.extend(buf);
    }
    assert_eq!(parts, whole);
    assert_eq!(f.record(4).unwrap(), whole);
    assert_ne!(f.record(5).unwrap(), whole);
    let mut bad = vec![0.0; c + 1];
    assert!(s.fill(&mut bad).is_err());
}

#[test]
fn bad_configurations_are_refused_by_name() {
    let fixed = Station::fixed(vec![Point::new("cg", [0.0; 3])]).unwrap();
    let turbulence =
        ValidTurbulence { model: Model::Dryden, params: isotropic(1.0, 40.0), airspeed: 0.0 };
    let noise = NoiseSource::new(0, "x");
    let try_new = |stations: Vec<Station>, v: f64, s: ModalSettings| {
        let t = ValidTurbulence { airspeed: v, ..turbulence };
        ValidModalField::new(t, stations, (0.01, 10), noise, s).unwrap_err().to_string()
    };
    let ok = ModalSettings::default();
    assert!(try_new(fixed.clone(), 0.0, ok).starts_with("airspeed must be > 0, or a sweep"));
    assert!(try_new(fixed.clone(), -1.0, ok).contains("airspeed"));
    assert!(try_new(fixed.clone(), f64::NAN, ok).contains("airspeed"));
    assert!(try_new(fixed.clone(), 1.0, ModalSettings { modes: 0, sweep: 0.0 }).contains("modes"));
    let nan = ModalSettings { modes: 4, sweep: f64::NAN };
    assert!(try_new(fixed.clone(), 1.0, nan).contains("sweep_velocity"));
    let mut twice = fixed.clone();
    twice.extend(fixed.clone());
    assert!(matches!(
        ValidModalField::new(
            ValidTurbulence { airspeed: 1.0, ..turbulence },
            twice,
            (0.01, 10),
            noise,
            ok
        ),
        Err(FieldError::DuplicateName { index: 1, first: 0, .. })
    ));
    let base = Rotor {
        name: None,
        hub: [0.0; 3],
        normal: [0.0, 0.0, 1.0],
        radius: 20.0,
        blades: 2,
        rpm: 300.0,
        stations: vec![0.5],
    };
    let refuse = |r: Rotor| r.blade_stations().unwrap_err().to_string();
    assert!(refuse(Rotor { radius: 0.0, ..base.clone() }).starts_with("rotor_radius"));
    assert!(refuse(Rotor { blades: 0, ..base.clone() }).starts_with("blades"));
    assert!(refuse(Rotor { rpm: f64::INFINITY, ..base.clone() }).starts_with("rpm"));
    assert!(refuse(Rotor { rpm: 2e5, ..base.clone() }).starts_with("rpm"));
    assert!(refuse(Rotor { stations: vec![0.5, 1.5], ..base.clone() }).starts_with("stations[1]"));
    assert!(refuse(Rotor { stations: vec![], ..base.clone() }).starts_with("stations"));
    assert!(refuse(Rotor { hub: [0.0, f64::NAN, 0.0], ..base.clone() }).starts_with("hub.y"));
    // a rotor in hover with a frozen field is accepted: its blades move through the field
    let stations = base.blade_stations().unwrap();
    let t = ValidTurbulence { airspeed: 0.0, ..turbulence };
    assert!(ValidModalField::new(t, stations, (0.01, 10), noise, ok).is_ok());
}

#[test]
fn a_wanted_component_is_the_velocitys_bit_for_bit_in_both_layouts() {
    let low = low_altitude_50ft();
    for params in [isotropic(1.0, 40.0), low] {
        let f = modal(params, rotor(2), 10.0, 2.0, (0.01, 10));
        let mut s = f.stream(1).unwrap();
        for (x, t) in [([1.0, -2.0, 0.5], 0.3), ([40.0, 7.0, -3.0], 12.5)] {
            let all = s.velocity(x, t);
            for i in 0..3 {
                let mut wanted = [false; 3];
                wanted[i] = true;
                let one = s.components(x, t, wanted);
                assert_eq!(one[i], all[i], "{:?} component {i}", f.layout());
                assert!((0..3).filter(|&j| j != i).all(|j| one[j] == 0.0));
            }
        }
    }
}
