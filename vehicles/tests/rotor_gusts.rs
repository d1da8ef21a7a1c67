//! Per-rotor gust inputs (`turb_vehicles::rotor_gusts`): the uniform-field identity with the
//! point model's `Bt`, the closed form against the residualized full model, the
//! simulated identity of a uniform field to 1e-9, and the sign and symmetry of a
//! differential gust.

use turb_lti_sim::{Interpolation, Matrix, lsim};
use turb_vehicles::presets::Preset;
use turb_vehicles::{AttitudeHoldOptions, Fidelity, HoverParts, attitude_hold};

fn rel_diff(a: &Matrix, b: &Matrix) -> f64 {
    assert_eq!((a.nrows(), a.ncols()), (b.nrows(), b.ncols()));
    (a - b).norm_max() / b.norm_max().max(1e-300)
}

fn parts(p: Preset) -> HoverParts {
    p.parts().expect("a physical preset").unwrap()
}

const PHYSICAL: [Preset; 4] =
    [Preset::NasaQuad, Preset::NasaQuadRpm, Preset::IrisPlus, Preset::Uh60];

/// The same u v w at every hub is the point model's u_g v_g w_g: the per-rotor columns
/// summed over the rotors are Bt's first three columns, at every level (round-off only:
/// both are the same equations with the gust entering in the same place).
#[test]
fn a_uniform_field_gives_the_point_models_velocity_columns_at_every_level() {
    for p in PHYSICAL {
        let parts = parts(p);
        for &level in Fidelity::VARIANTS {
            let point = parts.at(level).unwrap();
            let rotors = parts.rotor_gusts(level).unwrap();
            assert_eq!(rotors.states(), point.states(), "{p} {level}");
            let bt_v = point.bt().as_ref().subcols(0, 3).to_owned();
            let d = rel_diff(&rotors.uniform(), &bt_v);
            assert!(d < 1e-12, "{p} {level}: sum of per-rotor columns vs Bt differs by {d:e}");
            assert_eq!(rotors.matrix().ncols(), 3 * rotors.hubs().len());
        }
    }
}

/// A field uniform plus a rigid rotation of the air gives every hub `v_g + omega_g x r_i`
/// and every disk `omega_g`: the hub and disk columns so combined are the point model's
/// whole `Bt`, rotational columns included, at every level (round-off: the same equations).
#[test]
fn a_uniform_field_with_a_rigid_rotation_gives_the_point_models_bt_at_every_level() {
    for p in PHYSICAL {
        let parts = parts(p);
        for &level in Fidelity::VARIANTS {
            let point = parts.at(level).unwrap();
            let rotors = parts.rotor_gusts(level).unwrap();
            let d = rel_diff(&rotors.rigid_field(), point.bt());
            assert!(d < 1e-12, "{p} {level}: rigid field vs Bt differs by {d:e}");
            assert_eq!(rotors.disk_matrix().ncols(), 3 * rotors.hubs().len());
            // the disk rates act: without them the rotational columns would differ
            let disk = rotors.disk_matrix().norm_max();
            assert!(disk > 1e-3 * point.bt().norm_max(), "{p} {level}: G_disk {disk:e}");
        }
    }
}

/// The quasi-static per-rotor matrix (closed form of each rotor's response) equals the full
/// model's per-rotor columns with every rotor, inflow and actuator state residualized.
#[test]
fn the_quasi_static_closed_form_equals_the_residualized_full_model() {
    for p in PHYSICAL {
        let parts = parts(p);
        let closed = parts.rotor_gusts(Fidelity::QuasiStatic).unwrap();
        let (d, names, _) = parts.descriptor(Fidelity::QuasiStatic).unwrap();
        assert_eq!(names, closed.states().iter().map(|s| s.0.clone()).collect::<Vec<_>>());
        let (_, _, g) = d.explicit().unwrap();
        let n = closed.hubs().len();
        assert_eq!(g.ncols(), 6 + 6 * n, "{p}");
        let residualized = g.as_ref().subcols(6, 3 * n).to_owned();
        let diff = rel_diff(closed.matrix(), &residualized);
        assert!(diff < 1e-9, "{p}: closed form vs residualized differ by {diff:e}");
        let disk = g.as_ref().subcols(6 + 3 * n, 3 * n).to_owned();
        let diff = rel_diff(closed.disk_matrix(), &disk);
        assert!(diff < 1e-9, "{p}: disk rates, closed form vs residualized differ by {diff:e}");
    }
}

/// The check: the per-rotor quad (closed by the attitude-hold law, flapping level)
/// flown through a field uniform over its rotors equals the point model flown through the
/// same u v w with p = q = r = 0, to 1e-9 of the response.
#[test]
fn a_uniform_field_flies_like_the_point_model_without_rotational_gusts() {
    for (p, level) in [(Preset::NasaQuad, Fidelity::Flapping), (Preset::IrisPlus, Fidelity::Full)] {
        let parts = parts(p);
        let open = parts.at(level).unwrap();
        let (_, closed) = attitude_hold(&open, &AttitudeHoldOptions::default()).unwrap();
        let rotors = parts.rotor_gusts(level).unwrap();
        let per_rotor = rotors.gust_system(&closed).unwrap();
        let point = closed.gust_system().unwrap();
        let (dt, steps) = (0.01, 3000);
        let time: Vec<f64> = (0..steps).map(|k| k as f64 * dt).collect();
        // three incommensurate sinusoids and a step, so every mode is excited
        let uvw = |t: f64| {
            [
                2.0 * (1.3 * t).sin() + f64::from(t > 5.0),
                1.5 * (2.9 * t + 0.4).sin(),
                3.0 * (0.7 * t + 1.0).sin() + 0.5 * (11.0 * t).cos(),
            ]
        };
        let n_rot = rotors.hubs().len();
        let mut u_rot = Vec::with_capacity(steps * 3 * n_rot);
        let mut u_pt = Vec::with_capacity(steps * 6);
        for &t in &time {
            let g = uvw(t);
            for _ in 0..n_rot {
                u_rot.extend_from_slice(&g);
            }
            u_pt.extend_from_slice(&[g[0], g[1], g[2], 0.0, 0.0, 0.0]);
        }
        let a = lsim(&per_rotor, &u_rot, &time, None, Interpolation::Foh).unwrap();
        let b = lsim(&point, &u_pt, &time, None, Interpolation::Foh).unwrap();
        let scale = b.outputs.iter().fold(0.0_f64, |m, y| m.max(y.abs()));
        let diff = a.outputs.iter().zip(&b.outputs).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
        assert!(scale > 0.1, "{p}: the response is not trivial ({scale})");
        assert!(diff <= 1e-9 * scale, "{p} {level}: max difference {diff:e} of {scale:e}");
    }
}

/// A downward gust (w > 0) at the rotors on the right (y > 0) lowers their thrust, as a climb
/// would: it rolls the vehicle right (p' > 0), and the left rotors' gust rolls it left by the
/// same amount (the presets are symmetric about the x-z plane). The same differential gust
/// is what the point model's p_g > 0 stands for: `Bt[p', p_g] > 0`.
#[test]
fn a_differential_gust_rolls_the_multirotor_towards_the_downward_side() {
    for p in [Preset::NasaQuad, Preset::IrisPlus] {
        let parts = parts(p);
        let rotors = parts.rotor_gusts(Fidelity::QuasiStatic).unwrap();
        let pdot = rotors.states().iter().position(|s| s.0 == "p").unwrap();
        let (mut right, mut left) = (0.0, 0.0);
        for (i, h) in rotors.hubs().iter().enumerate() {
            let g = rotors.matrix()[(pdot, 3 * i + 2)];
            if h.position_ft[1] > 0.0 {
                right += g;
            } else {
                left += g;
            }
        }
        assert!(right > 0.0, "{p}: {right}");
        assert!((right + left).abs() <= 1e-12 * right, "{p}: {right} vs {left}");
        let point = parts.at(Fidelity::QuasiStatic).unwrap();
        assert!(point.bt()[(pdot, 3)] > 0.0);
    }
}

/// The per-rotor system refuses a vehicle with other states (a model of another level).
#[test]
fn a_vehicle_of_another_level_is_refused() {
    let parts = parts(Preset::NasaQuad);
    let rotors = parts.rotor_gusts(Fidelity::QuasiStatic).unwrap();
    let flapping = parts.at(Fidelity::Flapping).unwrap();
    let e = rotors.gust_system(&flapping).unwrap_err().to_string();
    assert!(e.contains("rotor_gusts") && e.contains("states"), "{e}");
    let names: Vec<String> = rotors.inputs().into_iter().map(|(n, _)| n).collect();
    assert_eq!(&names[..3], ["u_rotor1", "v_rotor1", "w_rotor1"]);
}
