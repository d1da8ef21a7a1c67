//! Hover models against hand calculations from the sheet's closed forms, symmetry,
//! eigenstructure, stabilization, file round trips and validation.

use std::f64::consts::PI;
use turb_lti_sim::{Matrix, c64, state_space::eigenvalues};
use turb_vehicles::hover::quad_mixer;
use turb_vehicles::presets::{nasa_quad, nasa_quad_params, uh60, uh60_params};
use turb_vehicles::rotor::{G_FT_S2, Inflow, RHO_SEA_LEVEL_SLUG_FT3, RotorTerms};
use turb_vehicles::{
    LinearVehicle, Multirotor, RotorControl, RotorParams, Spin, VehicleError, modes,
    stabilize_mirror,
};

const U: usize = 0;
const V: usize = 1;
const W: usize = 2;
const P: usize = 3;
const Q: usize = 4;
const R: usize = 5;

/// dT/d(climb) by hand: rho A (Omega R) 2 a sigma lambda0 / (16 lambda0 + a sigma).
fn hand_dt_dclimb(thrust: f64, r: f64, omega: f64, a: f64, sigma: f64) -> f64 {
    let rho = RHO_SEA_LEVEL_SLUG_FT3;
    let area = PI * r * r;
    let tip = omega * r;
    let ct = thrust / (rho * area * tip * tip);
    let l0 = (ct / 2.0).sqrt();
    rho * area * tip * 2.0 * a * sigma * l0 / (16.0 * l0 + a * sigma)
}

/// The UH-60 with the rotor terms of the earlier quasi-static model, whose hand formulas
/// these tests check: no flap-stiffness coupling, no coning-speed term, uniform main-rotor
/// inflow (no lift deficiency) and no tail-rotor delta_3. The full terms are checked by
/// `residualization.rs` and `rotor_closed_forms.rs`.
fn classic_uh60() -> turb_vehicles::Helicopter {
    let mut h = uh60_params();
    h.main.terms = RotorTerms::classic();
    h.tail.terms = RotorTerms::classic();
    h.main.inflow = Inflow::Uniform;
    h.tail.pitch_flap_coupling = 0.0;
    h
}

#[test]
fn uh60_heave_damping_from_momentum_theory() {
    // Sheet: Z_w near -0.29 1/s. Hand: C_T = 16400 / (rho pi R^2 (Omega R)^2) = 0.005814,
    // lambda0 = 0.05392, dT/dw = 148.2 lb/(ft/s), / m (509.7 slug) = -0.2908.
    let v = classic_uh60().linearize().unwrap();
    let m = 16400.0 / G_FT_S2;
    let momentum = -hand_dt_dclimb(16400.0, 26.83, 27.0, 5.73, 0.0821) / m;
    assert!((momentum + 0.2908).abs() < 5e-4, "hand {momentum}");
    // The model adds two flapping terms: the main shaft is tilted 3 deg, so w is partly
    // in-plane (thrust component cos^2 i, disc tilt sin^2 i), and w is in-plane for the
    // tail rotor, tilting its thrust vertically. Disc tilt per ft/s:
    // ((8/3) theta_.75 - 2 lambda0) / (Omega R), theta_.75 = 6 C_T / (sigma a) + 1.5 lambda0.
    let tilt_rate = |t: f64, r: f64, om: f64, s: f64| {
        let ct = t / (RHO_SEA_LEVEL_SLUG_FT3 * PI * r * r * (om * r).powi(2));
        let l0 = (ct / 2.0).sqrt();
        ((8.0 / 3.0) * (6.0 * ct / (s * 5.73) + 1.5 * l0) - 2.0 * l0) / (om * r)
    };
    let i = 3f64.to_radians();
    let h = classic_uh60();
    let tail_t = v.trim()["tail_thrust_lb"];
    let main_flap = 16400.0 * tilt_rate(16400.0, 26.83, 27.0, 0.0821) * i.sin().powi(2);
    let tail_flap = tail_t * tilt_rate(tail_t, h.tail.radius_ft, h.tail.omega_rad_s, 0.1875);
    let hand = momentum * i.cos().powi(2) - (main_flap + tail_flap) / m;
    assert!((v.a()[(W, W)] - hand).abs() < 1e-12, "{} vs {hand}", v.a()[(W, W)]);
    assert!((v.a()[(W, W)] + 0.29).abs() < 0.01);
    // the full rotor terms (tail delta_3 lowers its thrust per velocity) keep Z_w there
    assert!((uh60().unwrap().a()[(W, W)] + 0.29).abs() < 0.01);
    // the tail torque balance: T_tr |x_t| = Q_main
    let arm = h.tail.hub_ft[0].abs();
    assert!((tail_t * arm - v.trim()["main_torque_ft_lb"]).abs() < 1e-9 * tail_t * arm);
}

#[test]
fn uh60_control_and_damping_derivatives_by_hand() {
    let h = classic_uh60();
    let v = h.linearize().unwrap();
    let m = 16400.0 / G_FT_S2;
    let rho = RHO_SEA_LEVEL_SLUG_FT3;
    let (r, om, a, s) = (26.83, 27.0, 5.73, 0.0821);
    let tip = om * r;
    let f0 = rho * PI * r * r * tip * tip;
    let ct = 16400.0 / f0;
    let l0 = (ct / 2.0).sqrt();
    // collective: dT/dtheta0 = F0 (8/3) a s l0 / (16 l0 + a s), times 0.02792 rad/in, along
    // the tilted shaft (z component cos 3 deg)
    let dt = f0 * (8.0 / 3.0) * a * s * l0 / (16.0 * l0 + a * s) * 0.02792;
    let zcol = -dt * 3f64.to_radians().cos() / m;
    assert!((v.b()[(W, 3)] - zcol).abs() < 1e-12, "{} vs {zcol}", v.b()[(W, 3)]);
    // longitudinal cyclic: disc tilt K_lon per inch forward; pitching moment = (hub height
    // x thrust + hub stiffness) x tilt, with the stiffness (Nb/2) I_beta Omega^2
    // (lambda_beta^2 - 1), I_beta = rho a c R^4 / gamma
    let i_beta = rho * a * 1.73 * r.powi(4) / 8.1936;
    let lb2 = h.main.flap_frequency_ratio.powi(2);
    let k_beta = 2.0 * i_beta * om * om * (lb2 - 1.0);
    let zh = h.main.hub_ft[2];
    let xh = h.main.hub_ft[0];
    // forward tilt dn = K (cos i, 0, sin i) (normal to the tilted shaft n = (sin i, 0,
    // -cos i)): force T dn at the hub; moment r x F + K_beta n x dn
    let n = h.main.axis;
    let kl = 0.04939;
    let i = 3f64.to_radians();
    let dn = [kl * i.cos(), 0.0, kl * i.sin()];
    let my = zh * 16400.0 * dn[0] - xh * 16400.0 * dn[2] + k_beta * (n[2] * dn[0] - n[0] * dn[2]);
    assert!((v.b()[(Q, 1)] - my / 40000.0).abs() < 1e-9, "{} vs {}", v.b()[(Q, 1)], my / 40000.0);
    assert!(v.b()[(Q, 1)] < 0.0, "forward stick pitches nose down");
    // speed stability M_u > 0 and pitch damping M_q < 0 (classic hover), yaw damping N_r < 0
    assert!(v.a()[(Q, U)] > 0.0 && v.a()[(Q, Q)] < 0.0 && v.a()[(R, R)] < 0.0);
    // right pedal yaws nose right, right stick rolls right, up collective climbs
    assert!(v.b()[(R, 2)] > 0.0 && v.b()[(P, 0)] > 0.0 && v.b()[(W, 3)] < 0.0);
}

fn symmetric_quad(height: f64) -> Multirotor {
    let mut q = nasa_quad_params(RotorControl::Collective);
    for r in q.rotors.iter_mut() {
        r.hub_ft[2] = height;
        r.terms = RotorTerms::classic();
    }
    q.mixer = quad_mixer(&q.rotors);
    q
}

#[test]
fn square_quad_symmetry_and_decoupling() {
    // All rotors at one height, square layout: L_p Ixx = M_q Iyy (1e-12 relative) and no
    // coupling between the longitudinal (u w q theta) and lateral (v p r phi psi) sets.
    for h in [-1.5, 0.0, -4.0] {
        let q = symmetric_quad(h);
        let v = q.linearize().unwrap();
        let lp = v.a()[(P, P)] * q.airframe.ixx;
        let mq = v.a()[(Q, Q)] * q.airframe.iyy;
        assert!((lp - mq).abs() <= 1e-12 * lp.abs(), "h {h}: {lp} vs {mq}");
        let lon = [0usize, 2, 4, 7];
        let lat = [1usize, 3, 5, 6, 8];
        for &i in &lon {
            for &j in &lat {
                assert!(
                    v.a()[(i, j)].abs() < 1e-12 && v.a()[(j, i)].abs() < 1e-12,
                    "h {h}: A[{i}][{j}]"
                );
            }
        }
        // the gust matrix decouples the same way: longitudinal states take no lateral gust
        // (v_g p_g r_g) and lateral states no longitudinal gust (u_g w_g q_g)
        for &i in &lon {
            for g in [V, P, R] {
                assert!(v.bt()[(i, g)].abs() < 1e-12, "h {h}: Bt[{i}][{g}]");
            }
        }
        for &i in &lat {
            for g in [U, W, Q] {
                assert!(v.bt()[(i, g)].abs() < 1e-12, "h {h}: Bt[{i}][{g}]");
            }
        }
        // quad heave damping: Z_w = -4 dT/dclimb / m by hand
        let r0 = &q.rotors[0];
        let hand = -4.0 * hand_dt_dclimb(1287.0 / 4.0, r0.radius_ft, r0.omega_rad_s, 5.73, 0.065)
            / (1287.0 / G_FT_S2);
        assert!((v.a()[(W, W)] - hand).abs() < 1e-12);
    }
}

#[test]
fn gust_matrix_is_the_aerodynamic_part() {
    for v in [uh60().unwrap(), nasa_quad().unwrap()] {
        // velocity derivatives are purely aerodynamic: Bt = -A there
        for i in 0..9 {
            for j in 0..3 {
                assert!(
                    (v.bt()[(i, j)] + v.a()[(i, j)]).abs() < 1e-15,
                    "{} Bt[{i}][{j}]",
                    v.name()
                );
            }
        }
        // kinematic rows take no gust
        for i in 6..9 {
            assert!((0..6).all(|j| v.bt()[(i, j)] == 0.0));
        }
        // rotational gusts differ from -A by the gyroscopic disc lag only: pitch damping of
        // a rotor includes the lag, the gust response does not
        assert!((v.bt()[(Q, 4)] + v.a()[(Q, Q)]).abs() > 1e-3, "{}", v.name());
    }
}

fn names(v: &LinearVehicle) -> Vec<(String, c64)> {
    modes(v).unwrap().into_iter().map(|m| (m.name, m.eigenvalue)).collect()
}

#[test]
fn hover_eigenstructure_is_plausible() {
    for v in
        [uh60().unwrap(), nasa_quad().unwrap(), turb_vehicles::presets::nasa_quad_rpm().unwrap()]
    {
        let m = names(&v);
        let find = |n: &str| m.iter().find(|(k, _)| k == n).map(|(_, l)| *l);
        // Heave is real and stable, near Z_w. It is not equal to Z_w: heave couples with yaw
        // through the torque reaction and the tail rotor (UH-60: -0.309 vs Z_w -0.291, 6 %);
        // the quadrotors' heave is decoupled (equal to Z_w to round-off, checked below).
        let heave = find("heave subsidence").unwrap_or_else(|| panic!("{}: {m:?}", v.name()));
        assert!(heave.im == 0.0 && heave.re < 0.0, "{}: {heave}", v.name());
        assert!(
            (heave.re - v.a()[(W, W)]).abs() < 0.1 * v.a()[(W, W)].abs(),
            "{}: heave {heave} vs Z_w {}",
            v.name(),
            v.a()[(W, W)]
        );
        if v.name().starts_with("nasa") {
            assert!((heave.re - v.a()[(W, W)]).abs() < 1e-12, "{}", v.name());
        }
        assert!(find("yaw subsidence").is_some_and(|l| l.re < 0.0), "{}: {m:?}", v.name());
        assert!(find("heading integrator").is_some(), "{}: {m:?}", v.name());
        let pitch =
            find("hover pitch oscillation").unwrap_or_else(|| panic!("{}: {m:?}", v.name()));
        assert!(pitch.re > 0.0, "{}: the hover pitch oscillation is unstable: {pitch}", v.name());
        assert!(find("hover roll oscillation").is_some(), "{}: {m:?}", v.name());
    }
}

#[test]
fn mirror_stabilization_mirrors_the_unstable_hover_modes() {
    for v in [uh60().unwrap(), nasa_quad().unwrap()] {
        let n = v.n_states();
        let a = Matrix::from_fn(n, n, |i, j| v.a()[(i, j)]);
        let open = eigenvalues(&a).unwrap();
        let (_, closed) = stabilize_mirror(&v).unwrap();
        let ac = Matrix::from_fn(n, n, |i, j| closed.a()[(i, j)]);
        let cl = eigenvalues(&ac).unwrap();
        let tol = 1e-9 * turb_lti_sim::matrix::norm_1(&a).max(1.0);
        let expected: Vec<c64> =
            open.iter().map(|l| if l.re > tol { c64::new(-l.re, l.im) } else { *l }).collect();
        assert!(
            turb_lti_sim::state_space::eigenvalue_set_distance(&expected, &cl) < 1e-9,
            "{}: {cl:?}",
            v.name()
        );
        assert!(cl.iter().all(|l| l.re <= 1e-9), "{}", v.name());
    }
}

/// Needs the `serde` feature (on in the workspace test run, which unifies features).
#[cfg(feature = "serde")]
#[test]
fn json_and_toml_round_trip_and_rejections() {
    let v = uh60().unwrap();
    assert_eq!(LinearVehicle::from_json(&v.to_json()).unwrap(), v);
    assert_eq!(LinearVehicle::from_toml(&v.to_toml()).unwrap(), v);
    let bad = v.to_json().replacen("\"provenance\"", "\"colour\": 1, \"provenance\"", 1);
    let e = LinearVehicle::from_json(&bad).unwrap_err().to_string();
    assert!(e.contains("colour"), "{e}");
    let mut short = v.to_file();
    short.bt[3].pop();
    let e = LinearVehicle::from_json(&short.to_json()).unwrap_err();
    assert!(matches!(e, VehicleError::Field { field: "bt", .. }), "{e}");
    let mut rows = v.to_file();
    rows.b.pop();
    assert!(matches!(
        LinearVehicle::from_json(&rows.to_json()).unwrap_err(),
        VehicleError::Field { field: "b", .. }
    ));
    let mut names = v.to_file();
    names.state_units.pop();
    assert!(matches!(
        LinearVehicle::from_toml(&names.to_toml()).unwrap_err(),
        VehicleError::Field { field: "state_units", .. }
    ));
}

/// A vehicle is a named continuous system plus an n x 6 finite gust matrix: the constructor
/// refuses the rest, naming the field; lookups go by name and agree with the matrices.
#[test]
fn the_vehicle_holds_a_named_system_and_checks_it() {
    let v = uh60().unwrap();
    let sys = v.system().clone();
    let bt = v.bt().clone();
    let trim = v.trim().clone();
    let field = |r: Result<LinearVehicle, VehicleError>| match r {
        Err(VehicleError::Field { field, .. }) => field,
        other => panic!("expected a field error, got {other:?}"),
    };
    let (a, b, c, d, _) = sys.clone().into_parts();
    let unnamed =
        turb_lti_sim::StateSpace::new(a.clone(), b.clone(), c.clone(), d.clone()).unwrap();
    assert_eq!(
        field(LinearVehicle::new("x", unnamed.clone(), bt.clone(), trim.clone(), "")),
        "system"
    );
    let discrete = turb_lti_sim::c2d(&sys, 0.01, turb_lti_sim::Discretization::Zoh).unwrap();
    assert_eq!(field(LinearVehicle::new("x", discrete, bt.clone(), trim.clone(), "")), "system");
    let narrow = Matrix::zeros(9, 5);
    assert_eq!(field(LinearVehicle::new("x", sys.clone(), narrow, trim.clone(), "")), "bt");
    let mut nan = bt.clone();
    nan[(4, 2)] = f64::NAN;
    assert_eq!(field(LinearVehicle::new("x", sys.clone(), nan, trim.clone(), "")), "bt");
    let mut bad_trim = trim.clone();
    bad_trim.insert("thrust_lb".into(), f64::INFINITY);
    assert_eq!(field(LinearVehicle::new("x", sys.clone(), bt.clone(), bad_trim, "")), "trim");
    let same = LinearVehicle::new(v.name(), sys, bt, trim, v.provenance()).unwrap();
    // the level is recorded by the builder, not by `new`
    assert_eq!(same.fidelity(), None);
    assert_eq!(same.with_fidelity(v.fidelity().unwrap()), v);
    assert_eq!(v.derivative("q", "u").unwrap(), v.a()[(Q, U)]);
    assert_eq!(v.control_derivative("w", "col").unwrap(), v.b()[(W, 3)]);
    assert!(v.control_derivative("w", "throttle").unwrap_err().to_string().contains("lat, lon"));
    assert_eq!(LinearVehicle::try_from(v.to_file()).unwrap(), v);
    let response = v.gust_system().unwrap();
    assert_eq!(response.names().unwrap().inputs[2], ("w".to_string(), "ft/s".to_string()));
    assert_eq!(response.names().unwrap().outputs, v.outputs());
}

#[test]
fn non_physical_parameters_are_typed_errors() {
    let field = |r: Result<LinearVehicle, VehicleError>| match r {
        Err(VehicleError::InvalidParameter(p)) => p.name,
        other => panic!("expected an error, got {:?}", other.map(|v| v.name().to_string())),
    };
    let base = nasa_quad_params(RotorControl::Collective);
    let with = |f: &dyn Fn(&mut Multirotor)| {
        let mut q = base.clone();
        f(&mut q);
        q.linearize()
    };
    assert_eq!(field(with(&|q| q.rotors[2].radius_ft = 0.0)), "rotors[2].radius_ft");
    assert_eq!(field(with(&|q| q.airframe.weight_lb = -1287.0)), "rotors[0] trim thrust (lb)");
    assert_eq!(field(with(&|q| q.rotors[1].solidity = 1.2)), "rotors[1].solidity");
    assert_eq!(field(with(&|q| q.rotors[0].omega_rad_s = 0.0)), "rotors[0].omega_rad_s");
    assert_eq!(field(with(&|q| q.rotors[0].omega_rad_s = -5.0)), "rotors[0].omega_rad_s");
    assert_eq!(field(with(&|q| q.airframe.ixx = f64::NAN)), "ixx");
    let mut h = uh60_params();
    h.airframe.weight_lb = 0.0;
    assert!(h.linearize().is_err());
    let mut h = uh60_params();
    h.tail.lock_number = -1.0;
    assert_eq!(field(h.linearize()), "tail.lock_number");
    let r = RotorParams { axis: [0.0, 0.0, -2.0], ..base.rotors[0].clone() };
    assert!(r.validate("x").is_err());
}

#[test]
fn iris_longitudinal_model_is_read_from_the_hover_model() {
    use turb_vehicles::presets::{iris_longitudinal, iris_plus, preset};
    let h = iris_plus().unwrap();
    let l = iris_longitudinal(&h, Some(0.0), 20.0, 0.02).unwrap();
    assert_eq!(l.a()[(0, 0)], h.a()[(U, U)]);
    assert_eq!(l.a()[(0, 2)], h.a()[(U, 7)]);
    assert_eq!(l.a()[(1, 0)], h.a()[(Q, U)]);
    assert_eq!(l.a()[(1, 1)], 0.0);
    assert_eq!(l.a()[(1, 3)], h.b()[(Q, 1)]);
    assert_eq!((l.a()[(3, 3)], l.b()[(3, 0)]), (-20.0, 20.0));
    assert_eq!(l.trim()["input_delay_s"], 0.02);
    // Bt of thesis eq. 22: [[-Xu, 0], [-Mu, -Mq], 0, 0] in the u_g and q_g columns
    assert_eq!(
        (l.bt()[(0, 0)], l.bt()[(1, 0)], l.bt()[(1, 4)]),
        (-l.a()[(0, 0)], -l.a()[(1, 0)], -0.0)
    );
    assert!((2..4).all(|i| (0..6).all(|j| l.bt()[(i, j)] == 0.0)));
    let keep = iris_longitudinal(&h, None, 20.0, 0.0).unwrap();
    assert_eq!(keep.a()[(1, 1)], h.a()[(Q, Q)]);
    assert!(iris_longitudinal(&h, None, 0.0, 0.0).is_err());
    assert!(iris_longitudinal(&h, None, 20.0, -0.1).is_err());
    assert_eq!(preset("iris-plus-longitudinal").unwrap().unwrap(), l);
    // the lag state's eigenvalue -lag is the actuator's, not a body mode
    let ml = names(&l);
    assert!(ml.iter().any(|(n, e)| n == "actuator lag" && (e.re + 20.0).abs() < 1e-9), "{ml:?}");
    assert!(!ml.iter().any(|(n, _)| n.starts_with("heave")), "{ml:?}");
    // the small quadrotor shares the hover eigenstructure of the large one
    let m = names(&h);
    assert!(m.iter().any(|(n, l)| n == "hover pitch oscillation" && l.re > 0.0), "{m:?}");
    assert!(
        m.iter().any(|(n, l)| n == "heave subsidence" && (l.re - h.a()[(W, W)]).abs() < 1e-12),
        "{m:?}"
    );
    // RPM control: thrust per rad/s is 2 T / Omega per rotor, 4 rotors on collective
    let p = turb_vehicles::presets::iris_plus_params();
    let hand = -4.0 * 2.0 * (p.airframe.weight_lb / 4.0)
        / p.rotors[0].omega_rad_s
        / (p.airframe.weight_lb / G_FT_S2);
    assert!((h.b()[(W, 0)] - hand).abs() < 1e-12 * hand.abs());
}

#[test]
fn quad_flapping_damping_and_yaw_derivatives_by_hand() {
    // Closed forms for a square quad with all hubs at height z (n = (0, 0, -1)), from the
    // sheet: per rotor thrust T, dT/dclimb = -rho A (Omega R) 2 a s l0 / (16 l0 + a s) (< 0
    // along the axis), disc tilt per ft/s B = ((8/3) theta_.75 - 2 l0) / (Omega R), lag
    // c = 16 / (gamma Omega), hub stiffness K = (Nb / 2) I_beta Omega^2 (lambda_beta^2 - 1):
    //   X_u m = -4 T B,  M_u Iyy = 4 B (K - T z),
    //   L_p Ixx = 4 [dT/dclimb y^2 + (K - T z)(B z - c)],
    //   N_ped Izz = 4 (3/2) l0 R dT/dtheta (yaw torque of the collective differential).
    let z = -1.5;
    let q = symmetric_quad(z);
    let v = q.linearize().unwrap();
    let r0 = &q.rotors[0];
    let (r, om) = (r0.radius_ft, r0.omega_rad_s);
    let rho = RHO_SEA_LEVEL_SLUG_FT3;
    let t = q.airframe.weight_lb / 4.0;
    let tip = om * r;
    let f0 = rho * PI * r * r * tip * tip;
    let ct = t / f0;
    let l0 = (ct / 2.0).sqrt();
    let (a, s) = (r0.lift_slope_per_rad, r0.solidity);
    let th75 = 6.0 * ct / (s * a) + 1.5 * l0;
    let b = ((8.0 / 3.0) * th75 - 2.0 * l0) / tip;
    let c = 16.0 / (r0.lock_number * om);
    let i_beta = rho * a * r0.chord_ft * r.powi(4) / r0.lock_number;
    let k = r0.blades as f64 / 2.0 * i_beta * om * om * (r0.flap_frequency_ratio.powi(2) - 1.0);
    let dtdc = -f0 * 2.0 * a * s * l0 / (16.0 * l0 + a * s) / tip;
    let y = r0.hub_ft[1];
    let m = q.airframe.weight_lb / G_FT_S2;
    let rel = |x: f64, y: f64| (x - y).abs() <= 1e-12 * y.abs().max(1e-12);
    assert!(rel(v.a()[(U, U)], -4.0 * t * b / m), "X_u {} vs {}", v.a()[(U, U)], -4.0 * t * b / m);
    assert!(rel(v.a()[(Q, U)], 4.0 * b * (k - t * z) / q.airframe.iyy), "M_u");
    assert!(
        rel(v.a()[(P, P)], 4.0 * (dtdc * y * y + (k - t * z) * (b * z - c)) / q.airframe.ixx),
        "L_p"
    );
    let dtdth = f0 * (8.0 / 3.0) * a * s * l0 / (16.0 * l0 + a * s);
    assert!(rel(v.b()[(R, 3)], 4.0 * 1.5 * l0 * r * dtdth / q.airframe.izz), "N_ped");
    assert!(v.a()[(U, U)] < 0.0 && v.a()[(Q, U)] > 0.0 && v.a()[(P, P)] < 0.0);
}

#[test]
fn rate_flapping_signs_of_a_single_rotor() {
    // A rotor at the CG under a nose-up rate q: the disc lags forward (gyroscopic, only in
    // Part::All) by 16 q / (gamma Omega) and tilts left (CCW) or right (CW) by q / Omega
    // (aerodynamic): force = T x tilt.
    use turb_vehicles::rotor::{Part, RotorInput};
    let base = nasa_quad_params(RotorControl::Collective).rotors[0].clone();
    for spin in [Spin::Ccw, Spin::Cw] {
        let r =
            RotorParams { hub_ft: [0.0; 3], spin, terms: RotorTerms::classic(), ..base.clone() };
        let t = r.trim(300.0, RHO_SEA_LEVEL_SLUG_FT3, "r").unwrap();
        let q = 0.1;
        let all = t.response([0.0; 3], [0.0, q, 0.0], RotorInput::default(), Part::All);
        let aero = t.response([0.0; 3], [0.0, q, 0.0], RotorInput::default(), Part::Aerodynamic);
        let om = r.omega_rad_s;
        let fwd = 300.0 * 16.0 * q / (r.lock_number * om);
        assert!((all.force[0] - fwd).abs() < 1e-12 * fwd, "{:?}", all.force);
        assert_eq!(aero.force[0], 0.0);
        let side = -spin.sign() * 300.0 * q / om;
        assert!((aero.force[1] - side).abs() < 1e-12 * side.abs(), "{spin:?}: {:?}", aero.force);
        assert!((all.force[1] - side).abs() < 1e-12 * side.abs());
    }
}

#[test]
fn derivatives_are_read_by_state_name() {
    let v = uh60().unwrap();
    assert_eq!(v.derivative("theta", "q").unwrap(), 1.0, "theta' = q");
    let (w, q) = (2, 4);
    assert_eq!(v.derivative("w", "w").unwrap(), v.a()[(w, w)]);
    assert_eq!(v.derivative("q", "w").unwrap(), v.a()[(q, w)]);
    let e = v.derivative("q", "delta_lag").unwrap_err().to_string();
    assert!(e.contains("no state 'delta_lag'") && e.contains("u, v, w"), "{e}");
}

#[test]
fn the_vehicle_in_metres_flies_the_same_and_names_its_units() {
    // the control response of the m/s model, its velocity outputs divided by 0.3048, is the
    // ft/s model's (a change of state coordinates leaves the input-output map unchanged)
    let ft = turb_vehicles::presets::preset("uh60").unwrap().unwrap();
    let m = ft.with_velocities_in_m_s().unwrap();
    let units = |v: &turb_vehicles::LinearVehicle| v.to_file().output_units;
    assert_eq!(&units(&m)[..3], ["m/s", "m/s", "m/s"]);
    assert_eq!(units(&m)[3..], units(&ft)[3..]);
    assert_eq!(m.to_file().input_units, ft.to_file().input_units);
    let n = 1500;
    let channels: Vec<Vec<f64>> =
        (0..4).map(|j| (0..n).map(|k| ((k * (j + 2)) as f64 * 0.013).sin()).collect()).collect();
    let (names, inputs): (Vec<String>, Vec<String>) = ft.inputs().iter().cloned().unzip();
    let u = turb_lti_sim::Signals::from_channels(0.01, names, inputs, channels).unwrap();
    let (y_ft, y_m) = (ft.control_response(&u).unwrap(), m.control_response(&u).unwrap());
    for (k, name) in ft.output_names().iter().enumerate() {
        let to_ft = if k < 3 { 1.0 / 0.3048 } else { 1.0 };
        let (a, b) = (y_ft.channel(name).unwrap(), y_m.channel(name).unwrap());
        let scale = a.iter().fold(1e-30f64, |s, v| s.max(v.abs()));
        let diff = a.iter().zip(b).fold(0.0f64, |s, (x, y)| s.max((x - y * to_ft).abs()));
        assert!(diff <= 1e-9 * scale, "{name}: {diff:e} of {scale:e}");
    }
}
