//! Higher-order models: mode naming and pole mirroring at 25-41 states.

use faer::linalg::solvers::SolveLstsq;
use turb_lti_sim::c64;
use turb_lti_sim::state_space::{eigenvalues, match_eigenvalues};
// written for the Pitt-Peters main rotor (the default preset has uniform inflow since it
// was brought back to TM 85890's L_p): the same fixtures as before
use turb_vehicles::presets::{
    iris_plus_params, nasa_quad_params, uh60_pitt_peters_params as uh60_params,
};
use turb_vehicles::{Fidelity, LinearVehicle, RotorControl, modes, stabilize_mirror};

fn full_models() -> Vec<LinearVehicle> {
    vec![
        uh60_params().linearize_at(Fidelity::Full).unwrap(),
        nasa_quad_params(RotorControl::Collective).linearize_at(Fidelity::Full).unwrap(),
        nasa_quad_params(RotorControl::Rpm).linearize_at(Fidelity::Full).unwrap(),
        iris_plus_params().linearize_at(Fidelity::Full).unwrap(),
    ]
}

#[test]
fn rotor_modes_are_named_by_kind() {
    let v = uh60_params().linearize_at(Fidelity::Full).unwrap();
    let names: Vec<String> = modes(&v).unwrap().into_iter().map(|m| m.name).collect();
    let count = |n: &str| names.iter().filter(|x| *x == n).count();
    // main and tail: advancing flap and coning pairs, differential coning; 4 servos at
    // -1/tau; main Pitt-Peters (uniform real, cyclic pair) and tail uniform inflow
    assert_eq!(count("advancing flap"), 2, "{names:?}");
    assert_eq!(count("coning"), 2, "{names:?}");
    assert_eq!(count("differential coning"), 2, "{names:?}");
    assert_eq!(count("servo"), 4, "{names:?}");
    assert_eq!(count("inflow"), 3, "{names:?}");
    assert!(count("regressing flap") >= 1, "{names:?}");
    assert_eq!(count("heading integrator"), 1, "{names:?}");
    assert_eq!(count("heave subsidence"), 1, "{names:?}");
    // the servo roots are exactly -1/tau
    let tau = turb_vehicles::presets::SERVO_TIME_CONSTANT_S;
    for m in modes(&v).unwrap().iter().filter(|m| m.name == "servo") {
        assert!((m.eigenvalue - c64::new(-1.0 / tau, 0.0)).norm() < 1e-9, "{}", m.eigenvalue);
    }
    // advancing flap above the rotor speed of its rotor, regressing below
    for m in modes(&v).unwrap() {
        if m.name == "regressing flap" {
            assert!(m.eigenvalue.im < 27.0, "{}", m.eigenvalue);
        }
    }
    let iris = iris_plus_params().linearize_at(Fidelity::Full).unwrap();
    let names: Vec<String> = modes(&iris).unwrap().into_iter().map(|m| m.name).collect();
    assert_eq!(names.iter().filter(|x| *x == "motor").count(), 4, "{names:?}");
    assert_eq!(names.iter().filter(|x| *x == "delay").count(), 4, "{names:?}");
}

#[test]
fn mirroring_full_models_moves_only_the_unstable_poles() {
    for v in full_models() {
        let open = eigenvalues(v.a()).unwrap();
        assert!(v.n_states() >= 25);
        assert!(open.iter().any(|l| l.re > 1e-6), "{}: nothing to mirror", v.name());
        let (_, closed) = stabilize_mirror(&v).unwrap();
        let got = eigenvalues(closed.a()).unwrap();
        let want: Vec<c64> =
            open.iter().map(|l| if l.re > 1e-7 { c64::new(-l.re, l.im) } else { *l }).collect();
        let matches = match_eigenvalues(&want, &got).unwrap();
        for ((l, &want), (k, d)) in open.iter().zip(&want).zip(matches) {
            // simple eigenvalues: 1e-8 relative (the bound). The Iris+ is exactly
            // four-fold symmetric, so its pitch and roll pairs (and motors, delays, inflow)
            // are double; a double eigenvalue can move by up to sqrt(eps ||A||) under
            // round-off (the Jordan-2 worst case; the closed loop's eigenvector matrix has
            // condition 1e14 there, so Bauer-Fike gives nothing).
            let double =
                open.iter().filter(|m| (*m - l).norm() <= 1e-6 * l.norm().max(1.0)).count() > 1;
            let tol = if double {
                (f64::EPSILON * v.a().norm_l2()).sqrt()
            } else {
                1e-8 * want.norm().max(1.0)
            };
            assert!(
                d <= tol,
                "{} ({} states): {l} -> {} expected {want}",
                v.name(),
                v.n_states(),
                got[k]
            );
        }
    }
}

#[test]
fn reducing_a_model_file_differs_from_the_quasi_static_model_by_a_mass_matrix_only() {
    // The explicit full model's singular perturbation keeps the acceleration coupling of the
    // rotor equations: [A_r B_r Bt_r] = M^-1 [A_qs B_qs Bt_qs] with M = I - A_sf A_ff^-1 E_fs
    // (9 x 9, identity in the kinematic rows). Solve M from the two and check the fit and
    // the structure: a wrong elimination would leave a residual of order one.
    for v in [
        uh60_params().linearize_at(Fidelity::Full).unwrap(),
        nasa_quad_params(RotorControl::Rpm).linearize_at(Fidelity::Full).unwrap(),
    ] {
        let name = v.name().to_string();
        let r = v.reduce_to_body().unwrap();
        let qs = match name.as_str() {
            "uh60-pitt-peters" => uh60_params().linearize().unwrap(),
            _ => nasa_quad_params(RotorControl::Rpm).linearize().unwrap(),
        };
        assert_eq!(r.state_names(), qs.state_names());
        let stack = |x: &LinearVehicle| {
            turb_lti_sim::Matrix::from_fn(9, 9 + x.n_inputs() + 6, |i, j| {
                if j < 9 {
                    x.a()[(i, j)]
                } else if j < 9 + x.n_inputs() {
                    x.b()[(i, j - 9)]
                } else {
                    x.bt()[(i, j - 9 - x.n_inputs())]
                }
            })
        };
        let (sr, sq) = (stack(&r), stack(&qs));
        // M sr = sq  =>  sr' M' = sq' (least squares, 19 equations per row of M)
        let mt = sr.transpose().to_owned().qr().solve_lstsq(sq.transpose().to_owned());
        let m = mt.transpose().to_owned();
        let fit = &(&m * &sr) - &sq;
        let norm = |x: &turb_lti_sim::Matrix| {
            let mut s = 0.0;
            for j in 0..x.ncols() {
                for i in 0..x.nrows() {
                    s += x[(i, j)] * x[(i, j)];
                }
            }
            s.sqrt()
        };
        assert!(
            norm(&fit) <= 1e-9 * norm(&sq),
            "{name}: not a mass-matrix factor ({:e})",
            norm(&fit) / norm(&sq)
        );
        for i in 6..9 {
            for j in 0..9 {
                assert!((m[(i, j)] - f64::from(i == j)).abs() < 1e-12, "{name}: kinematic row {i}");
            }
        }
    }
}

#[test]
fn residualize_refuses_a_flag_list_of_the_wrong_length() {
    let (d, names, _) = uh60_params().parts().unwrap().descriptor(Fidelity::Full).unwrap();
    let e = d.residualize(&vec![false; names.len() - 1], false).unwrap_err();
    assert!(e.to_string().contains("32 fast-state flags for 33 states"), "{e}");
}
