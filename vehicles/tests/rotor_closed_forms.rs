//! The rotor, inflow, servo and delay equations against closed forms and the computed test
//! values of `docs/rotor-dynamics.md` (sections 1.4, 1.5, 2.3, 3, 4 and 4.3).
//!
//! Tolerances: closed forms evaluated here are matched to 1e-9 (round-off of 8x8
//! eigenproblems is ~1e-13 of Omega); the sheet's tabulated values are printed with 3 decimals
//! (eigenvalues, 1/s), 4 decimals (gains, flapping per input) or 2 (degrees, ms), so they are
//! matched to one unit in the last printed digit.

use std::f64::consts::PI;
use turb_lti_sim::{Matrix, c64, state_space::eigenvalues};
use turb_vehicles::descriptor::Descriptor;
// written for the Pitt-Peters main rotor (the default preset has uniform inflow since it
// was brought back to TM 85890's L_p): the same fixtures as before
use turb_vehicles::presets::{
    iris_plus_params, nasa_quad_params, uh60_pitt_peters_params as uh60_params,
};
use turb_vehicles::rotor::{ApparentMass, Inflow, RHO_SEA_LEVEL_SLUG_FT3, RotorInput, RotorTerms};
use turb_vehicles::{Fidelity, Helicopter, RotorControl};

/// Indices of the states whose names pass `keep`.
fn select(names: &[String], keep: impl Fn(&str) -> bool) -> Vec<usize> {
    (0..names.len()).filter(|&i| keep(&names[i])).collect()
}

fn sub(m: &Matrix, rows: &[usize], cols: &[usize]) -> Matrix {
    Matrix::from_fn(rows.len(), cols.len(), |i, j| m[(rows[i], cols[j])])
}

/// Eigenvalues of the sub-system on `idx` with every other state held at zero (a fixed hub,
/// frozen body or frozen inflow): `E_ii^-1 A_ii`.
fn sub_eigenvalues(d: &Descriptor, idx: &[usize]) -> Vec<c64> {
    let e = sub(&d.e, idx, idx);
    let a = sub(&d.a, idx, idx);
    let x = turb_lti_sim::matrix::solve(&e, &a, "E").unwrap();
    eigenvalues(&x).unwrap()
}

/// Every expected eigenvalue (and its conjugate) is found within `tol`, one to one.
fn assert_spectrum(got: &[c64], expected: &[(f64, f64)], tol: f64, label: &str) {
    let mut want: Vec<c64> = Vec::new();
    for &(re, im) in expected {
        want.push(c64::new(re, im));
        if im != 0.0 {
            want.push(c64::new(re, -im));
        }
    }
    let matches = turb_lti_sim::state_space::match_eigenvalues(&want, got)
        .unwrap_or_else(|| panic!("{label}: {} eigenvalues, expected {}", got.len(), want.len()));
    for (w, (k, d)) in want.iter().zip(matches) {
        assert!(d <= tol, "{label}: expected {w}, nearest {} ({d:e} away) in {got:?}", got[k]);
    }
}

/// The hub-fixed flap eigenvalues of section 1.4 from the closed forms.
fn flap_closed_form(gamma: f64, omega: f64, nu_e2: f64, blades: u32) -> Vec<(f64, f64)> {
    let re = -gamma * omega / 16.0;
    let wd = omega * (nu_e2 - (gamma / 16.0).powi(2)).sqrt();
    let mut v = vec![(re, wd), (re, (omega - wd).abs()), (re, omega + wd)];
    if blades.is_multiple_of(2) {
        v.push((re, wd));
    }
    v
}

fn flap_states(prefix: &'static str) -> impl Fn(&str) -> bool {
    move |s: &str| s.starts_with(prefix) && s.contains(".beta")
}

/// One hub-fixed rotor case: the model, the state prefix, gamma, Omega (rad/s), nu_e^2,
/// the blade count and the sheet's table row (re, im).
struct FlapCase {
    label: &'static str,
    parts: turb_vehicles::HoverParts,
    prefix: &'static str,
    gamma: f64,
    omega: f64,
    nu_e2: f64,
    blades: u32,
    table: Vec<(f64, f64)>,
}

#[test]
fn isolated_rotor_flap_eigenvalues_equal_the_closed_forms_and_the_table() {
    let mut central = uh60_params();
    central.main.flap_frequency_ratio = 1.0;
    let quad = nasa_quad_params(RotorControl::Collective);
    let uh = uh60_params();
    let kp = 35f64.to_radians().tan();
    let cases = vec![
        FlapCase {
            label: "UH-60 main",
            parts: uh.parts().unwrap(),
            prefix: "main.",
            gamma: 8.1936,
            omega: 27.0,
            nu_e2: 1.0 + 1.5 * 0.04659 / (1.0 - 0.04659),
            blades: 4,
            table: vec![(-13.827, 24.316), (-13.827, 2.684), (-13.827, 51.316), (-13.827, 24.316)],
        },
        FlapCase {
            label: "UH-60 main, central hinge",
            parts: central.parts().unwrap(),
            prefix: "main.",
            gamma: 8.1936,
            omega: 27.0,
            nu_e2: 1.0,
            blades: 4,
            table: vec![(-13.827, 23.191), (-13.827, 3.809), (-13.827, 50.191), (-13.827, 23.191)],
        },
        FlapCase {
            label: "NASA quad",
            parts: quad.parts().unwrap(),
            prefix: "rotor1.",
            gamma: 3.66,
            omega: 662.0 * PI / 30.0,
            nu_e2: 1.030f64.powi(2),
            blades: 3,
            table: vec![(-15.858, 69.621), (-15.858, 0.297), (-15.858, 138.945)],
        },
        FlapCase {
            label: "UH-60 tail, delta3 35 deg",
            parts: uh.parts().unwrap(),
            prefix: "tail.",
            gamma: 3.3783,
            omega: 124.62,
            nu_e2: 1.0 + 3.3783 / 8.0 * kp,
            blades: 4,
            table: vec![
                (-26.313, 139.391),
                (-26.313, 14.771),
                (-26.313, 264.011),
                (-26.313, 139.391),
            ],
        },
    ];
    for FlapCase { label, parts, prefix, gamma, omega, nu_e2, blades, table } in cases {
        let (d, names, _) = parts.descriptor(Fidelity::Full).unwrap();
        let idx = select(&names, flap_states(prefix));
        let got = sub_eigenvalues(&d, &idx);
        let closed = flap_closed_form(gamma, omega, nu_e2, blades);
        assert_spectrum(&got, &closed, 1e-9 * omega, label);
        assert_spectrum(&got, &table, 1e-3, &format!("{label} (table)"));
        // every mode decays at gamma Omega / 16, also with delta_3
        assert!(got.iter().all(|l| (l.re + gamma * omega / 16.0).abs() < 1e-9 * omega), "{label}");
    }
}

#[test]
fn hub_fixed_flap_with_pitt_peters_inflow_equals_the_table() {
    // UH-60 main rotor, flap and Pitt-Peters states, hub fixed (section 2.3)
    let run = |vm: f64, m11: ApparentMass| {
        let mut h = uh60_params();
        h.main.terms.moment_mass_flow_ratio = vm;
        h.main.terms.apparent_mass = m11;
        let (d, names, _) = h.parts().unwrap().descriptor(Fidelity::Full).unwrap();
        sub_eigenvalues(&d, &select(&names, |s| s.starts_with("main.")))
    };
    assert_spectrum(
        &run(2.0, ApparentMass::PittPeters),
        &[
            (-6.539, 0.125),
            (-11.463, 21.847),
            (-12.490, 49.662),
            (-13.827, 24.316),
            (-21.292, 0.0),
            (-28.501, 4.463),
        ],
        1e-3,
        "V_m = 2 lambda_h",
    );
    assert_spectrum(
        &run(1.0, ApparentMass::PittPeters),
        &[
            (-3.768, 0.350),
            (-11.463, 21.847),
            (-12.690, 49.477),
            (-13.827, 24.316),
            (-21.292, 0.0),
            (-24.640, 4.873),
        ],
        1e-3,
        "V_m = lambda_h",
    );
    assert_spectrum(
        &run(2.0, ApparentMass::ImpermeableDisc),
        &[
            (-6.539, 0.125),
            (-12.854, 22.268),
            (-12.490, 49.662),
            (-13.827, 24.316),
            (-12.547, 0.0),
            (-28.501, 4.463),
        ],
        1e-3,
        "M11 = 8/(3 pi)",
    );
}

#[test]
fn inflow_time_constants_equal_momentum_theory_and_the_table() {
    // tau_inflow = M11 / (4 lambda_h Omega) (loading held fixed) and tau_loaded = M11 /
    // (Omega (4 lambda_h + sigma a / 4)) = -1 / (the lambda0 row's own root), in ms, for the
    // Pitt-Peters and the impermeable-disc apparent mass (section 2.3)
    let uh = uh60_params();
    let tail_thrust = uh.linearize().unwrap().trim()["tail_thrust_lb"];
    let quad = nasa_quad_params(RotorControl::Collective);
    let rpm = nasa_quad_params(RotorControl::Rpm);
    let iris = iris_plus_params();
    let cases = [
        ("UH-60 main", uh.main.clone(), 16400.0, [93.30, 145.77], [60.37, 94.33]),
        ("UH-60 tail", uh.tail.clone(), tail_thrust, [15.74, 24.60], [7.99, 12.49]),
        (
            "NASA quad",
            quad.rotors[0].clone(),
            quad.airframe.weight_lb / 4.0,
            [39.09, 61.08],
            [26.69, 41.71],
        ),
        (
            "NASA quad RPM",
            rpm.rotors[0].clone(),
            rpm.airframe.weight_lb / 4.0,
            [37.90, 59.22],
            [26.02, 40.66],
        ),
        (
            "Iris+",
            iris.rotors[0].clone(),
            iris.airframe.weight_lb / 4.0,
            [3.43, 5.36],
            [2.36, 3.68],
        ),
    ];
    for (label, rotor, thrust, tau_inflow, tau_loaded) in cases {
        for (k, m11) in
            [ApparentMass::PittPeters, ApparentMass::ImpermeableDisc].into_iter().enumerate()
        {
            let mut p = rotor.clone();
            p.terms.apparent_mass = m11;
            let t = p.trim(thrust, RHO_SEA_LEVEL_SLUG_FT3, label).unwrap();
            let tau_i = 1000.0 * m11.m11() / (4.0 * t.lambda0 * p.omega_rad_s);
            assert!((tau_i - tau_inflow[k]).abs() < 0.01, "{label}: tau_inflow {tau_i} ms");
            // the model's lambda0 row, rigid blades (flap states frozen), fixed pitch and speed
            let h_or_q = |p: &turb_vehicles::RotorParams| -> f64 {
                let mut one = quad.clone();
                one.rotors = vec![turb_vehicles::RotorParams { hub_ft: [0.0; 3], ..p.clone() }];
                one.mixer = vec![[1.0; 4]];
                one.airframe.weight_lb = thrust;
                let (d, names, _) = one.parts().unwrap().descriptor(Fidelity::Full).unwrap();
                let i = names.iter().position(|s| s == "rotor1.lambda0").unwrap();
                -1000.0 * d.e[(i, i)] / d.a[(i, i)]
            };
            let tau_l = h_or_q(&p);
            assert!((tau_l - tau_loaded[k]).abs() < 0.01, "{label}: tau_loaded {tau_l} ms");
        }
    }
}

#[test]
fn uh60_rigid_blade_inflow_roots() {
    // s0 = -Omega (4 lambda_h + sigma a / 4) / M11 = -16.564 (PP), -10.601 (CF);
    // moment rows s1 = -(Omega / M22)(V_m / 2 + sigma a / 16) = -19.877 (V_m = 2 lambda_h),
    // -13.445 (V_m = lambda_h)
    for (m11, vm, s0, s1) in [
        (ApparentMass::PittPeters, 2.0, -16.564, -19.877),
        (ApparentMass::ImpermeableDisc, 1.0, -10.601, -13.445),
    ] {
        let mut h = uh60_params();
        h.main.terms.apparent_mass = m11;
        h.main.terms.moment_mass_flow_ratio = vm;
        let (d, names, _) = h.parts().unwrap().descriptor(Fidelity::Full).unwrap();
        let at = |n: &str| {
            let i = names.iter().position(|s| s == n).unwrap();
            d.a[(i, i)] / d.e[(i, i)]
        };
        assert!((at("main.lambda0") - s0).abs() < 1e-3, "{}", at("main.lambda0"));
        assert!((at("main.lambda1s") - s1).abs() < 1e-3, "{}", at("main.lambda1s"));
        assert!((at("main.lambda1c") - s1).abs() < 1e-3);
    }
}

#[test]
fn cyclic_flapping_closed_form_equals_the_section_4_values() {
    // UH-60 main rotor, [beta1c, beta1s] per unit input (section 4, item 1-3)
    let trim = |inflow: Inflow, terms: RotorTerms| {
        let mut p = uh60_params().main;
        p.inflow = inflow;
        p.terms = terms;
        p.trim(16400.0, RHO_SEA_LEVEL_SLUG_FT3, "main").unwrap()
    };
    let s_only = RotorTerms { coning_speed: false, ..RotorTerms::default() };
    let t = trim(Inflow::Uniform, s_only);
    let close = |got: (f64, f64), want: [f64; 2], what: &str| {
        assert!(
            (got.0 - want[0]).abs() < 1e-4 && (got.1 - want[1]).abs() < 1e-4,
            "{what}: {got:?} vs {want:?}"
        );
    };
    let th1s = RotorInput { theta1s_rad: 1.0, ..RotorInput::default() };
    let none = RotorInput::default();
    close(t.cyclic_flapping([0.0; 3], [0.0; 2], [0.0; 2], th1s), [-0.9949, 0.0712], "theta1s");
    close(t.cyclic_flapping([0.0; 3], [0.0, 1.0], [0.0, 1.0], none), [2.0140, 0.8559], "qbar");
    close(t.cyclic_flapping([0.0; 3], [1.0, 0.0], [1.0, 0.0], none), [-0.8559, 2.0140], "pbar");
    close(t.cyclic_flapping([1.0, 0.0, 0.0], [0.0; 2], [0.0; 2], none), [-0.3040, 0.0218], "mu_x");
    let c = trim(Inflow::Uniform, RotorTerms::default());
    close(
        c.cyclic_flapping([1.0, 0.0, 0.0], [0.0; 2], [0.0; 2], none),
        [-0.3101, -0.0636],
        "mu_x + coning",
    );
    // quasi-steady Pitt-Peters harmonics: gamma*/gamma = 0.6471 (V_m = 2 lambda_h), 0.4783
    let pp = trim(Inflow::PittPeters, s_only);
    assert!((pp.lock_cyclic / 8.1936 - 0.6471).abs() < 1e-4);
    close(
        pp.cyclic_flapping([0.0; 3], [1.0, 0.0], [1.0, 0.0], none),
        [-0.6582, 3.0904],
        "pbar, gamma*",
    );
    let pp1 = trim(Inflow::PittPeters, RotorTerms { moment_mass_flow_ratio: 1.0, ..s_only });
    assert!((pp1.lock_cyclic / 8.1936 - 0.4783).abs() < 1e-4);
    close(
        pp1.cyclic_flapping([0.0; 3], [1.0, 0.0], [1.0, 0.0], none),
        [-0.3806, 4.1395],
        "pbar, V_m = lambda_h",
    );
    // the stiffness number and the coning (3.687 deg without blade weight)
    assert!((t.stiffness_number() - 0.07157).abs() < 1e-5);
    assert!((t.beta0_trim.to_degrees() - 3.687).abs() < 1e-3);
}

/// `G(j w) = C (j w E - A)^-1 B` of the sub-system on `idx`, input column `input`, output
/// the state `out`.
fn response(d: &Descriptor, idx: &[usize], input: usize, out: usize, w: f64) -> c64 {
    let n = idx.len();
    let m = faer::Mat::<c64>::from_fn(n, n, |i, j| {
        c64::new(0.0, w) * d.e[(idx[i], idx[j])] - c64::new(d.a[(idx[i], idx[j])], 0.0)
    });
    let b = faer::Mat::<c64>::from_fn(n, 1, |i, _| c64::new(d.b[(idx[i], input)], 0.0));
    use faer::linalg::solvers::Solve;
    let x = m.partial_piv_lu().solve(&b);
    x[(out, 0)]
}

#[test]
fn tip_path_plane_and_second_order_cyclic_responses() {
    // Hub-fixed cyclic flapping of the UH-60 main rotor (uniform inflow: no harmonics),
    // -beta1c / theta1s. Closed forms (ψ-time, s = j w / Omega, d = gamma/8, K = nu_e^2 - 1):
    // with z = beta1c + i beta1s and z~ = beta1c - i beta1s the equations decouple into
    // D(s) z = F, D~(s) z~ = F~ with F = F1c + i F1s = i d theta1s:
    //   second order  D2 = s^2 + (d - 2i) s + K - i d,  D2~ = s^2 + (d + 2i) s + K + i d,
    //   TPP           D1 = -2i s + K - i d,              D1~ = 2i s + K + i d,
    // so beta1c / theta1s = (i d / D - i d / D~) / 2. D2 - D1 = s^2 + d s; on s = j w~
    // (w~ = w / Omega < 1), |D1|, |D1~| >= d, |D2| >= d (1 - w~), |D2~| >= d (1 + w~), hence
    //   |G2 - G1| <= w~ sqrt(w~^2 + d^2) / (d (1 - w~^2)).
    let mut h = uh60_params();
    h.main.inflow = Inflow::Uniform;
    let g_lon = h.gearing.lon;
    let tau = 16.0 / (8.1936 * 27.0);
    let check = |h: &Helicopter, nu_e2: f64, table: Option<[[f64; 3]; 3]>, slopes: [f64; 2]| {
        let parts = h.parts().unwrap();
        let ilon = 1;
        let mut g = Vec::new();
        for level in [Fidelity::Flapping, Fidelity::Tpp] {
            let (d, names, _) = parts.descriptor(level).unwrap();
            let idx = select(&names, |s| s.starts_with("main.beta1"));
            let out = idx.iter().position(|&i| names[i] == "main.beta1c").unwrap();
            // theta1s = -g_lon per inch of lon: -beta1c / theta1s = beta1c / g_lon
            g.push(move |w: f64| response(&d, &idx, ilon, out, w) / g_lon);
        }
        let (d, om) = (8.1936 / 8.0, 27.0);
        let k = nu_e2 - 1.0;
        let i = c64::new(0.0, 1.0);
        for w in [0.5, 1.0, 2.0, 5.0, 10.0, 15.0, 20.0] {
            let s = c64::new(0.0, w / om);
            let d2 = s * s + (d - 2.0 * i) * s + k - i * d;
            let d2c = s * s + (d + 2.0 * i) * s + k + i * d;
            let d1 = -2.0 * i * s + k - i * d;
            let d1c = 2.0 * i * s + k + i * d;
            // -beta1c/theta1s
            let g2 = -(i * d / d2 - i * d / d2c) / 2.0;
            let g1 = -(i * d / d1 - i * d / d1c) / 2.0;
            assert!((g[0](w) - g2).norm() < 1e-12, "second order at {w}: {} vs {g2}", g[0](w));
            assert!((g[1](w) - g1).norm() < 1e-12, "TPP at {w}: {} vs {g1}", g[1](w));
            let wn = w / om;
            let bound = wn * (wn * wn + d * d).sqrt() / (d * (1.0 - wn * wn));
            assert!((g2 - g1).norm() <= bound, "bound at {w}: {} > {bound}", (g2 - g1).norm());
        }
        if let Some(rows) = table {
            for [w, gain2, phase2] in rows {
                let x = g[0](w);
                assert!(
                    (x.norm() - gain2).abs() < 1e-4 && (x.arg().to_degrees() - phase2).abs() < 0.01,
                    "{w}: {x}"
                );
            }
        }
        // low-frequency phase slope, s
        for (k, slope) in slopes.into_iter().enumerate() {
            let w = 1e-3;
            let got = -g[k](w).arg() / w;
            assert!((got - slope).abs() < 1e-5, "phase slope {got} vs {slope}");
        }
    };
    // nu_e^2 = 1.0733: the sheet's 1, 5, 10 rad/s values of the second-order model
    // (gain, phase deg) and phase slopes 0.07686 s (second order), 0.07159 s (TPP)
    let nu_e2 = 1.0 + 1.5 * 0.04659 / (1.0 - 0.04659);
    check(
        &h,
        nu_e2,
        Some([[1.0, 0.9932, -4.40], [5.0, 0.9537, -21.52], [10.0, 0.8559, -40.34]]),
        [0.07686, 0.07159],
    );
    // the TPP values of the sheet at 1, 5, 10 rad/s: 0.9924/-4.09, 0.9371/-19.72, 0.8094/-35.69
    let (dd, names, _) = h.parts().unwrap().descriptor(Fidelity::Tpp).unwrap();
    let idx = select(&names, |s| s.starts_with("main.beta1"));
    let out = idx.iter().position(|&i| names[i] == "main.beta1c").unwrap();
    for (w, gain, phase) in [(1.0, 0.9924, -4.09), (5.0, 0.9371, -19.72), (10.0, 0.8094, -35.69)] {
        let x = response(&dd, &idx, 1, out, w) / g_lon;
        assert!(
            (x.norm() - gain).abs() < 1e-4 && (x.arg().to_degrees() - phase).abs() < 0.01,
            "TPP {w}: {x}"
        );
    }
    // central hinge: both slopes equal 16 / (gamma Omega) = 0.07232 s exactly at nu = 1
    let mut c = h.clone();
    c.main.flap_frequency_ratio = 1.0;
    check(&c, 1.0, None, [tau, tau]);
}

/// The roll-only fixture of section 4.3: UH-60 main rotor on a vertical shaft 5.650 ft above
/// the CG, Ixx 5629 slug ft^2 with no product of inertia, the tail rotor at CG height (so
/// that roll rate does not reach it), every body state but p frozen.
fn roll_fixture(inflow: Inflow, vm: f64) -> Helicopter {
    let mut h = uh60_params();
    h.main.axis = [0.0, 0.0, -1.0];
    h.main.hub_ft = [0.0, 0.0, -5.650];
    h.main.inflow = inflow;
    h.main.terms.moment_mass_flow_ratio = vm;
    // the sheet's fixture has no coning-speed term
    h.main.terms.coning_speed = false;
    h.tail.hub_ft[2] = 0.0;
    h.airframe.ixz = 0.0;
    h
}

fn roll_eigenvalues(h: &Helicopter, level: Fidelity, extra: &str) -> Vec<c64> {
    let (d, names, _) = h.parts().unwrap().descriptor(level).unwrap();
    let idx = select(&names, |s| {
        s == "p" || s.starts_with("main.beta1") || (!extra.is_empty() && s.starts_with(extra))
    });
    sub_eigenvalues(&d, &idx)
}

#[test]
fn roll_only_fixture_eigenvalues_and_roll_damping() {
    let h = roll_fixture(Inflow::Uniform, 2.0);
    // hub roll moment per beta1s: -(T h + (N_b/2) K_b) = -(92660 + 159257) ft lb/rad
    let t = h.main.trim(16400.0, RHO_SEA_LEVEL_SLUG_FT3, "main").unwrap();
    assert!(
        (16400.0f64 * 5.650 - 92660.0).abs() < 1.0 && (t.hub_stiffness - 159257.0).abs() < 1.0,
        "{}",
        t.hub_stiffness
    );
    assert_spectrum(
        &roll_eigenvalues(&h, Fidelity::Flapping, ""),
        &[(-4.824, 0.0), (-11.522, 3.064), (-13.719, 51.246)],
        1e-3,
        "second-order flap",
    );
    assert_spectrum(
        &roll_eigenvalues(&h, Fidelity::Tpp, ""),
        &[(-6.822, 0.841), (-14.010, 0.0)],
        1e-3,
        "TPP",
    );
    for (vm, want) in [
        (2.0, vec![(-3.657, 4.624), (-6.561, 0.0), (-12.357, 49.617), (-28.235, 4.633)]),
        (1.0, vec![(-2.436, 4.609), (-3.789, 0.0), (-12.554, 49.429), (-24.215, 5.176)]),
    ] {
        let pp = roll_fixture(Inflow::PittPeters, vm);
        let got = roll_eigenvalues(&pp, Fidelity::FlappingInflow, "main.lambda1");
        assert_spectrum(&got, &want, 1e-3, &format!("Pitt-Peters V_m = {vm} lambda_h"));
    }
    // residualized L_p: -3.343 (S = 0), -3.444 (exact S = 0.0716), -5.228 / -6.966 (gamma*)
    let lp = |inflow: Inflow, vm: f64, terms: RotorTerms| {
        let mut h = roll_fixture(inflow, vm);
        h.main.terms = RotorTerms { moment_mass_flow_ratio: vm, coning_speed: false, ..terms };
        h.linearize().unwrap().a()[(3, 3)]
    };
    // (the tail rotor, at CG height on the x axis, adds no roll moment under p)
    for (inflow, vm, terms, want) in [
        (Inflow::Uniform, 2.0, RotorTerms::classic(), -3.343),
        (Inflow::Uniform, 2.0, RotorTerms::default(), -3.444),
        (Inflow::PittPeters, 2.0, RotorTerms::default(), -5.228),
        (Inflow::PittPeters, 1.0, RotorTerms::default(), -6.966),
    ] {
        let got = lp(inflow, vm, terms);
        assert!((got - want).abs() < 1e-3, "L_p {got} vs {want} ({inflow:?}, V_m {vm})");
    }
}

/// Frequency response of the sub-system on states with names passing `keep`, input k,
/// output state `out`.
fn chain_response(
    d: &Descriptor,
    names: &[String],
    keep: impl Fn(&str) -> bool,
    out: &str,
    k: usize,
    w: f64,
) -> c64 {
    let idx = select(names, keep);
    let o = idx.iter().position(|&i| names[i] == out).unwrap();
    response(d, &idx, k, o, w)
}

#[test]
fn servo_motor_and_pade_phases() {
    // servo: 1 / (tau s + 1): unit DC gain, -45 deg at 1/tau
    let (d, names, _) = uh60_params().parts().unwrap().descriptor(Fidelity::Full).unwrap();
    let tau = turb_vehicles::presets::SERVO_TIME_CONSTANT_S;
    let g0 = chain_response(&d, &names, |s| s == "servo.lon", "servo.lon", 1, 0.0);
    assert!((g0 - 1.0).norm() < 1e-12, "{g0}");
    let g = chain_response(&d, &names, |s| s == "servo.lon", "servo.lon", 1, 1.0 / tau);
    assert!((g.arg().to_degrees() + 45.0).abs() < 1e-9 && (g.norm() - 0.5f64.sqrt()).abs() < 1e-12);
    // Iris+: delay (Pade) then motor lag, input col to rotor1.omega; the mixer gain is 1
    for (order, phases) in [(2u8, [-28.65, -57.22, -112.62]), (1, [-28.07, -53.13, -90.00])] {
        let mut iris = iris_plus_params();
        iris.actuation.pade_order = Some(order);
        let delay = iris.actuation.input_delay_s.unwrap();
        let tm = iris.actuation.motor_time_constant_s.unwrap();
        let (d, names, _) = iris.parts().unwrap().descriptor(Fidelity::Full).unwrap();
        let keep = |s: &str| s.starts_with("delay.col.") || s == "rotor1.omega";
        assert!((chain_response(&d, &names, keep, "rotor1.omega", 0, 0.0) - 1.0).norm() < 1e-12);
        for (wt, want) in [0.5, 1.0, 2.0].into_iter().zip(phases) {
            let w = wt / delay;
            let h = chain_response(&d, &names, keep, "rotor1.omega", 0, w);
            let lag = c64::new(1.0, w * tm);
            let pade = h * lag;
            assert!((pade.norm() - 1.0).abs() < 1e-12, "all-pass: |P| = {}", pade.norm());
            assert!(
                (pade.arg().to_degrees() - want).abs() < 0.01,
                "order {order}, w tau {wt}: {}",
                pade.arg().to_degrees()
            );
        }
    }
    // rotor speed: the NASA quad RPM rotor's aerodynamic torque derivative 2 Q / Omega =
    // 3.905 ft lb s and J Omega / (2 Q) = 2.09 s with J = N_b I_beta = 8.16 slug ft^2
    let q = nasa_quad_params(RotorControl::Rpm);
    let t = q.rotors[0].trim(q.airframe.weight_lb / 4.0, RHO_SEA_LEVEL_SLUG_FT3, "r").unwrap();
    let j = 3.0 * t.i_beta;
    assert!(
        (t.dq_domega - 3.905).abs() < 1e-3
            && (t.dq_domega - 2.0 * t.torque_ft_lb / q.rotors[0].omega_rad_s).abs() < 1e-9
    );
    assert!((j - 8.16).abs() < 0.01 && (j / t.dq_domega - 2.09).abs() < 0.01, "J {j}");
}

#[test]
fn second_order_servo_gain_and_phase() {
    // w^2 / (s^2 + 2 zeta w s + w^2): unit DC gain, -90 deg and gain 1/(2 zeta) at w, the
    // state and its rate named with units; residualized, the same quasi-static model
    let mut h = uh60_params();
    h.actuation.servo_damping_ratio = Some(0.7);
    let tau = h.actuation.servo_time_constant_s.unwrap();
    let (d, names, units) = h.parts().unwrap().descriptor(Fidelity::Full).unwrap();
    let i = names.iter().position(|s| s == "servo.lon_rate").unwrap();
    assert_eq!(units[i], "in/s");
    let keep = |s: &str| s == "servo.lon" || s == "servo.lon_rate";
    assert!((chain_response(&d, &names, keep, "servo.lon", 1, 0.0) - 1.0).norm() < 1e-12);
    let g = chain_response(&d, &names, keep, "servo.lon", 1, 1.0 / tau);
    assert!((g.arg().to_degrees() + 90.0).abs() < 1e-9, "{g}");
    assert!((g.norm() - 1.0 / (2.0 * 0.7)).abs() < 1e-12, "{g}");
    assert_eq!(h.linearize_at(Fidelity::Full).unwrap().n_states(), 33 + 4);
    let qs = h.parts().unwrap().at(Fidelity::QuasiStatic).unwrap();
    let r = h.parts().unwrap().residualized(Fidelity::Full).unwrap();
    assert_eq!((r.b().nrows(), r.b().ncols()), (qs.b().nrows(), qs.b().ncols()));
    assert!((r.b() - qs.b()).norm_max() <= 1e-9 * qs.b().norm_max());
    let mut bad = uh60_params();
    bad.actuation.servo_damping_ratio = Some(-0.1);
    assert!(bad.linearize_at(Fidelity::Full).is_err());
}

/// An apparent mass given as a value scales the uniform-inflow root as `1 / M11` (the
/// row is `(M11 / Omega) lambda0' = ...`): `s0 M11` is the same for every value, equal to
/// Pitt-Peters' at its own; the sensitivity variation carrying it refuses a value <= 0.
#[test]
fn an_apparent_mass_value_scales_the_inflow_root() {
    let s0_times_m11 = |m11: ApparentMass| {
        let mut h = uh60_params();
        h.main.terms.apparent_mass = m11;
        let (d, names, _) = h.parts().unwrap().descriptor(Fidelity::Full).unwrap();
        let i = names.iter().position(|s| s == "main.lambda0").unwrap();
        d.a[(i, i)] / d.e[(i, i)] * m11.m11()
    };
    let reference = s0_times_m11(ApparentMass::PittPeters);
    for m in [0.5, 0.7, 8.0 / (3.0 * PI)] {
        let got = s0_times_m11(ApparentMass::Value(m));
        assert!((got / reference - 1.0).abs() < 1e-12, "M11 {m}: {got} vs {reference}");
    }
    use turb_vehicles::presets::Variation;
    for bad in [0.0, -0.5, f64::NAN] {
        let e = turb_vehicles::Preset::Uh60.parts_varied(Variation::InflowApparentMass(bad));
        let e = e.unwrap().err();
        assert!(e.unwrap().to_string().contains("inflow_apparent_mass"), "{bad}");
    }
}
