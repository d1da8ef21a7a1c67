//! The wind environment against the reference values of docs/wind-environment.md (frames,
//! shear, gusts), the stationary generator (a constant flight state), rotation identities,
//! the specification's parameters at every step, and sampling bounds over altitude
//! segments.

use turb_filters::{GustConfig, Method};
use turb_spectra::{Model, TurbulenceSpec};
use turb_wind::frames::{self, IDENTITY};
use turb_wind::{
    Axis, FlightState, GustStart, OneMinusCosine, Shear, TimedGust, WindConfig, WindError,
    one_minus_cosine,
};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

fn turbulence() -> TurbulenceSpec {
    TurbulenceSpec { w20: Some(15.0), span: 26.0, ..Default::default() }
}

fn state(h: f64, v: f64, phi: f64, theta: f64, psi: f64) -> FlightState {
    FlightState { height_ft: h, airspeed_ft_s: v, phi_rad: phi, theta_rad: theta, psi_rad: psi }
}

#[test]
fn frames_equal_the_reference_values() {
    let d = f64::to_radians;
    let psi_w = frames::toward_heading(270.0);
    let w_n = [20.0 * psi_w.cos(), 20.0 * psi_w.sin(), 0.0];
    assert!(close(w_n[0], 0.0, 1e-12) && close(w_n[1], 20.0, 1e-12));
    let cases: [([f64; 3], [f64; 3], [f64; 3]); 6] = [
        ([90.0, 0.0, 0.0], [0.0, 20.0, 0.0], [20.0, 0.0, 0.0]),
        ([30.0, 10.0, 20.0], [0.0, 20.0, 0.0], [9.848078, 16.869865, -4.292204]),
        ([0.0, 0.0, 0.0], [-10.0, 5.0, 2.0], [-10.0, 5.0, 2.0]),
        ([90.0, 0.0, 0.0], [-10.0, 5.0, 2.0], [5.0, 10.0, 2.0]),
        ([30.0, 10.0, 20.0], [-10.0, 5.0, 2.0], [-6.413962, 9.075235, -2.345463]),
        ([-135.0, -5.0, 45.0], [-10.0, 5.0, 2.0], [3.696392, -6.309057, 8.690943]),
    ];
    for ([psi, theta, phi], w, expected) in cases {
        let c = frames::body_from_ned(d(phi), d(theta), d(psi));
        let b = frames::apply(&c, w);
        for i in 0..3 {
            assert!(close(b[i], expected[i], 1e-6), "{psi} {theta} {phi}: {b:?}");
        }
        // orthonormal, determinant +1
        let ctc = frames::mul(&frames::transpose(&c), &c);
        for i in 0..3 {
            for j in 0..3 {
                assert!(close(ctc[i][j], IDENTITY[i][j], 1e-14));
            }
        }
        let det = c[0][0] * (c[1][1] * c[2][2] - c[1][2] * c[2][1])
            - c[0][1] * (c[1][0] * c[2][2] - c[1][2] * c[2][0])
            + c[0][2] * (c[1][0] * c[2][1] - c[1][1] * c[2][0]);
        assert!(close(det, 1.0, 1e-14));
    }
    // turbulence axes: u_g along the wind (JSBSim's transposed matrix would give [0, -1, 0])
    let t = frames::ned_from_turbulence(d(90.0));
    let u = frames::apply(&t, [1.0, 0.0, 0.0]);
    assert!(close(u[0], 0.0, 1e-15) && close(u[1], 1.0, 1e-15));
    let v = frames::apply(&t, [0.0, 1.0, 0.0]);
    assert!(close(v[0], -1.0, 1e-15) && close(v[1], 0.0, 1e-15));
    let t45 = frames::apply(&frames::ned_from_turbulence(d(45.0)), [1.0, 0.0, 0.0]);
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!(close(t45[0], h, 1e-12) && close(t45[1], h, 1e-12));
    let c = frames::body_from_ned(d(20.0), d(10.0), d(30.0));
    let b = frames::apply(&frames::mul(&c, &t), [1.0, 2.0, 0.5]);
    for (x, e) in b.iter().zip([-1.300157, 1.848729, -0.376551]) {
        assert!(close(*x, e, 1e-6), "{b:?}");
    }
}

#[test]
fn the_frame_blend_is_a_rotation_with_exact_ends() {
    let d = f64::to_radians;
    // a headwind: body x against the wind, wings level; a linear blend would have gain
    // |1 - 2 t| at mid-band, the slerp keeps every vector's length
    let low = frames::mul(
        &frames::body_from_ned(0.0, 0.0, d(270.0)),
        &frames::ned_from_turbulence(d(90.0)),
    );
    for t in [0.0, 0.25, 0.5, 0.75, 1.0] {
        let r = frames::slerp(&low, &IDENTITY, t);
        let v = frames::apply(&r, [1.0, 2.0, 3.0]);
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        assert!(close(n, 14f64.sqrt(), 1e-12), "t {t}: {n}");
    }
    assert_eq!(frames::slerp(&low, &IDENTITY, 0.0), low);
    assert_eq!(frames::slerp(&low, &IDENTITY, 1.0), IDENTITY);
}

#[test]
fn shear_profiles_equal_the_reference_values() {
    let heights = [5.0, 100.0, 500.0, 1000.0];
    let cases = [
        (Shear::CATEGORY_C, [14.333390, 26.578731, 33.157462, 35.990767]),
        (Shear::OTHER_PHASES, [7.958800, 33.979400, 47.958800, 53.979400]),
        (Shear::Power { alpha: 1.0 / 7.0 }, [16.406707, 25.169979, 31.676392, 34.973572]),
        (Shear::Power { alpha: 0.2 }, [15.157166, 27.594593, 38.073079, 43.734483]),
    ];
    for (shear, expected) in cases {
        for (h, e) in heights.iter().zip(expected) {
            let (u, clamped) = shear.speed_ft_s(20.0, *h);
            assert!(close(u, e, 1e-6) && !clamped, "{shear:?} {h}: {u}");
        }
        assert_eq!(shear.speed_ft_s(20.0, 20.0).0, 20.0);
        // outside 3..1000 ft the height is clamped and flagged
        assert_eq!(shear.speed_ft_s(20.0, 1.0), (shear.speed_ft_s(20.0, 3.0).0, true));
        assert_eq!(shear.speed_ft_s(20.0, 2500.0), (shear.speed_ft_s(20.0, 1000.0).0, true));
    }
}

#[test]
fn gusts_equal_the_reference_values() {
    for (x, e) in [
        (-10.0, 0.0),
        (0.0, 0.0),
        (30.0, 0.512563),
        (60.0, 1.75),
        (90.0, 2.987437),
        (120.0, 3.5),
        (240.0, 3.5),
    ] {
        assert!(close(one_minus_cosine(x, 3.5, 120.0), e, 1e-6), "{x}");
    }
    for (x, e) in [(20.0, 0.439340), (40.0, 1.5), (60.0, 2.560660), (80.0, 3.0)] {
        assert!(close(one_minus_cosine(x, 3.0, 80.0), e, 1e-6));
    }
    let g = TimedGust {
        start_s: 1.0,
        rise_s: 2.0,
        hold_s: 4.0,
        fall_s: 2.0,
        magnitude_ft_s: 3.0,
        direction_ned: [0.0, 0.0, 2.0],
    };
    for (t, f) in [
        (0.5, 0.0),
        (1.0, 0.0),
        (2.0, 0.5),
        (3.0, 1.0),
        (7.0, 1.0),
        (8.0, 0.5),
        (9.0, 0.0),
        (12.0, 0.0),
    ] {
        assert!(close(g.factor(t), f, 1e-12), "t {t}: {}", g.factor(t));
    }
    assert!(close(g.ned_ft_s(5.0)[2], 3.0, 1e-15));
}

/// The time-started 1-cosine gusts of the reference (V = 25, t0 = 5 s; u: 120 / 3.5, w:
/// 80 / 3.0) as the difference of two environments, with and without them.
#[test]
fn a_time_started_gust_is_flown_into_at_the_airspeed() {
    let mut cfg = WindConfig::new(Model::Dryden, turbulence(), 0.1);
    cfg.mean_wind_20ft_ft_s = Some(0.0);
    let plain = cfg.check().unwrap();
    cfg.gusts = vec![
        OneMinusCosine {
            axis: Axis::U,
            amplitude_ft_s: 3.5,
            length_ft: 120.0,
            start: GustStart::TimeS(5.0),
        },
        OneMinusCosine {
            axis: Axis::W,
            amplitude_ft_s: 3.0,
            length_ft: 80.0,
            start: GustStart::TimeS(5.0),
        },
    ];
    let with = cfg.check().unwrap();
    let s = state(100.0, 25.0, 0.1, 0.05, 1.0);
    let (mut a, mut b) = (plain.environment(0, &s).unwrap(), with.environment(0, &s).unwrap());
    for k in 0..=100 {
        let (x, y) = (a.step(&s).unwrap(), b.step(&s).unwrap());
        let gust: Vec<f64> = (0..3).map(|i| y.body_ft_s[i] - x.body_ft_s[i]).collect();
        let expected = match k {
            40 => Some([0.0, 0.0]),
            62 => Some([0.512563, 0.925975]),
            74 => Some([1.75, 2.560660]),
            98 => Some([3.5, 3.0]),
            _ => None,
        };
        if let Some([u, w]) = expected {
            assert!(
                close(gust[0], u, 1e-6) && close(gust[2], w, 1e-6) && close(gust[1], 0.0, 1e-12),
                "step {k}: {gust:?}"
            );
        }
    }
}

#[test]
fn a_constant_flight_state_gives_the_stationary_generator_exactly() {
    for model in [Model::Dryden, Model::VonKarman] {
        for method in [Method::Zoh, Method::Tustin, Method::Recursive, Method::Exact] {
            if model == Model::VonKarman && method == Method::Recursive {
                continue;
            }
            let mut cfg = WindConfig::new(model, turbulence(), 0.01);
            cfg.method = method;
            cfg.noise = cfg.noise.with_seed(9);
            let s = state(20.0, 15.0, 0.2, -0.1, 2.0);
            let mut env = cfg.check().unwrap().environment(3, &s).unwrap();
            let p = TurbulenceSpec { altitude: Some(20.0), ..turbulence() }.params(model).unwrap();
            // The same noise source (the environment's own, `wind`, seed 9).
            let g = GustConfig::new(model, p, 15.0, 0.01).method(method).noise(cfg.noise);
            let g = g.check().unwrap();
            let mut reference = g.generator(3).unwrap();
            for _ in 0..500 {
                let w = env.step(&s).unwrap();
                let r = reference.step();
                assert!(
                    w.turbulence.iter().zip(&r).all(|(a, b)| a.to_bits() == b.to_bits()),
                    "{model:?} {method:?}"
                );
            }
        }
    }
}

#[test]
fn yawing_rotates_the_horizontal_wind_and_rolling_moves_the_vertical_gust() {
    let mut cfg = WindConfig::new(Model::Dryden, turbulence(), 0.05);
    cfg.wind_from_deg = 225.0;
    let valid = cfg.check().unwrap();
    let psi = 0.7f64;
    let (level, yawed, rolled) = (
        state(200.0, 30.0, 0.0, 0.0, 0.0),
        state(200.0, 30.0, 0.0, 0.0, psi),
        state(200.0, 30.0, std::f64::consts::FRAC_PI_2, 0.0, 0.0),
    );
    let mut envs: Vec<_> =
        [level, yawed, rolled].iter().map(|s| valid.environment(0, s).unwrap()).collect();
    for _ in 0..200 {
        let a = envs[0].step(&level).unwrap();
        let b = envs[1].step(&yawed).unwrap();
        let c = envs[2].step(&rolled).unwrap();
        let (s, co) = psi.sin_cos();
        let rotated =
            [co * a.body_ft_s[0] + s * a.body_ft_s[1], -s * a.body_ft_s[0] + co * a.body_ft_s[1]];
        assert!(
            close(b.body_ft_s[0], rotated[0], 1e-12) && close(b.body_ft_s[1], rotated[1], 1e-12)
        );
        assert!(close(b.body_ft_s[2], a.body_ft_s[2], 1e-12));
        // rolled 90 deg right: the vertical (down) wind is on the body y axis
        assert!(
            close(c.body_ft_s[1], a.ned_ft_s[2], 1e-12)
                && close(c.body_ft_s[2], -a.ned_ft_s[1], 1e-12)
        );
        assert_eq!(b.rates_rad_s, a.rates_rad_s);
    }
}

#[test]
fn the_parameters_follow_the_specification_at_every_step_and_are_continuous() {
    let cfg = WindConfig::new(Model::VonKarman, turbulence(), 0.1).check().unwrap();
    let climb = |k: usize| state(10.0 + 3.0 * k as f64, 40.0, 0.0, 0.05, 0.3);
    let mut env = cfg.environment(0, &climb(0)).unwrap();
    for k in 0..1200 {
        let s = climb(k);
        let w = env.step(&s).unwrap();
        let p = TurbulenceSpec { altitude: Some(s.height_ft), ..turbulence() }
            .params(Model::VonKarman)
            .unwrap();
        assert_eq!((w.sigma_ft_s, w.length_ft), (p.sigma(), p.length()), "step {k}");
    }
    for h in [1000.0, 2000.0] {
        let at = |h: f64| {
            TurbulenceSpec { altitude: Some(h), ..turbulence() }.params(Model::VonKarman).unwrap()
        };
        let (lo, hi) = (at(h - 1e-7), at(h + 1e-7));
        for i in 0..3 {
            assert!(
                close(lo.sigma()[i], hi.sigma()[i], 1e-6)
                    && close(lo.length()[i], hi.length()[i], 1e-4),
                "{h}"
            );
        }
    }
}

/// The exact variance of the mean of x^2 over n samples of a zero-mean Gaussian AR(1)
/// sequence of variance s2 and coefficient phi: (2 / n^2) sum_k (n - |k|) R_k^2.
fn ar1_mean_square_variance(s2: f64, phi: f64, n: usize) -> f64 {
    let (mut total, mut rk) = (n as f64 * s2 * s2, s2);
    for k in 1..n {
        rk *= phi;
        total += 2.0 * (n - k) as f64 * rk * rk;
    }
    2.0 * total / (n as f64 * n as f64)
}

#[test]
fn the_variance_of_each_altitude_segment_is_that_segments_sigma_squared() {
    // a stepped climb 50 -> 500 -> 3000 ft at 30 ft/s, 40 realizations; Dryden u under ZOH
    // is AR(1) with phi = exp(-dt V / L_u) and the predicted variance of the segment's
    // parameters. The carried state is stationary from the first step of a segment.
    let (dt, v, n, r) = (0.1, 30.0, 4000usize, 40u64);
    let cfg = WindConfig::new(Model::Dryden, turbulence(), dt).check().unwrap();
    let segments = [50.0, 500.0, 3000.0];
    let mut sums = [0.0; 3];
    for k in 0..r {
        let mut env = cfg.environment(k, &state(segments[0], v, 0.0, 0.0, 0.0)).unwrap();
        for (i, h) in segments.iter().enumerate() {
            for _ in 0..n {
                let u = env.step(&state(*h, v, 0.0, 0.0, 0.0)).unwrap().turbulence[0];
                sums[i] += u * u;
            }
        }
    }
    for (i, h) in segments.iter().enumerate() {
        let p =
            TurbulenceSpec { altitude: Some(*h), ..turbulence() }.params(Model::Dryden).unwrap();
        let s2 = GustConfig::new(Model::Dryden, p, v, dt)
            .check()
            .unwrap()
            .predicted_variance(0)
            .unwrap()[0];
        let phi = (-dt * v / p.length()[0]).exp();
        let se = (ar1_mean_square_variance(s2, phi, n) / r as f64).sqrt();
        let ms = sums[i] / (n as f64 * r as f64);
        assert!((ms - s2).abs() < 5.0 * se, "{h} ft: mean square {ms} vs {s2} (se {se})");
    }
}

#[test]
fn hover_uses_the_floor_and_bad_input_is_an_error_naming_it() {
    let mut cfg = WindConfig::new(Model::Dryden, turbulence(), 0.1);
    cfg.airspeed_floor_ft_s = 2.0;
    let valid = cfg.check().unwrap();
    let s = state(20.0, 0.0, 0.0, 0.0, 0.0);
    let w = valid.environment(0, &s).unwrap().step(&s).unwrap();
    assert!(w.floored && w.airspeed_used_ft_s == 2.0);
    cfg.airspeed_floor_ft_s = 0.0;
    assert!(
        matches!(cfg.check(), Err(WindError::InvalidParameter(p)) if p.name == "airspeed_floor_ft_s")
    );
    let mut env = valid.environment(0, &s).unwrap();
    env.step(&s).unwrap();
    match env.step(&state(f64::NAN, 10.0, 0.0, 0.0, 0.0)) {
        Err(WindError::FlightState { step: 1, name: "height_ft", .. }) => {}
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        env.step(&state(20.0, -1.0, 0.0, 0.0, 0.0)),
        Err(WindError::FlightState { name: "airspeed_ft_s", .. })
    ));
    let mut bad = WindConfig::new(Model::Dryden, turbulence(), 0.1);
    bad.method = Method::Fft;
    assert!(matches!(bad.check(), Err(WindError::InvalidParameter(p)) if p.name == "method"));
}

/// A continuous climb from 10 to 1500 ft accelerating from 20 to 150 ft/s (new parameters
/// at every step, through the 1000-2000 ft blend): with the covariance-exact method the
/// normalized outputs `u_g / sigma_u, ...` have unit variance at every step. At several
/// instants the mean of `z^2` over R independent flights is 1 within 5 standard errors
/// (each estimated from the R squares themselves).
#[test]
fn the_normalized_outputs_keep_unit_variance_through_a_continuous_climb() {
    let t = TurbulenceSpec {
        severity: Some(turb_spectra::Severity::Light),
        span: 26.0,
        ..Default::default()
    };
    let mut cfg = WindConfig::new(Model::Dryden, t, 0.15);
    cfg.method = Method::Exact;
    let valid = cfg.check().unwrap();
    let n = 200;
    let states: Vec<FlightState> = (0..n)
        .map(|k| {
            let f = k as f64 / (n - 1) as f64;
            state(10.0 + 1490.0 * f, 20.0 + 130.0 * f, 0.0, 0.1, 0.3)
        })
        .collect();
    let marks = [0usize, 40, 80, 120, 160, 199];
    let r = 300;
    let mut squares = vec![[Vec::with_capacity(r), Vec::new(), Vec::new()]; marks.len()];
    for k in 0..r as u64 {
        let w = valid.record(k, &states).unwrap();
        for (m, &i) in marks.iter().enumerate() {
            for (c, z2) in squares[m].iter_mut().enumerate() {
                z2.push((w[i].turbulence[c] / w[i].sigma_ft_s[c]).powi(2));
            }
        }
    }
    for (m, &i) in marks.iter().enumerate() {
        for (c, z2) in squares[m].iter().enumerate() {
            let mean = z2.iter().sum::<f64>() / r as f64;
            let var = z2.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (r - 1) as f64;
            let se = (var / r as f64).sqrt();
            assert!(
                (mean - 1.0).abs() < 5.0 * se,
                "step {i} (h = {:.0} ft) component {c}: {mean:.3} +- {se:.3}",
                states[i].height_ft
            );
        }
    }
}
