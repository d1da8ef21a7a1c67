//! Blade-element inputs (`turb_study::blade_element`): the reduction identity, a
//! field uniform over each disk plus a linear gradient flies the vehicle exactly as the hub
//! model with the equivalent `w_g, p_g, q_g` does, in the body states and in every rotor
//! (flapping, inflow) state, to 1e-9 of the response; the rotors that are sampled at their
//! blades; refusals.

use turb_lti_sim::{Interpolation, Matrix, StateSpace, lsim};
use turb_study::blade_element::BladeElement;
use turb_vehicles::presets::Preset;
use turb_vehicles::{AttitudeHoldOptions, Fidelity, attitude_hold};

/// `(A, B, I, 0)`: every state as an output.
fn all_states(sys: &StateSpace) -> StateSpace {
    let n = sys.a().nrows();
    let m = sys.b().ncols();
    StateSpace::new(sys.a().clone(), sys.b().clone(), Matrix::identity(n, n), Matrix::zeros(n, m))
        .unwrap()
}

/// The air's velocity `v_g + omega_g x x` of a uniform field with a rigid rotation, both
/// sinusoids and a step (ft/s, rad/s).
fn rigid(t: f64) -> ([f64; 3], [f64; 3]) {
    let v = [
        2.0 * (1.3 * t).sin() + f64::from(t > 5.0),
        1.5 * (2.9 * t + 0.4).sin(),
        3.0 * (0.7 * t + 1.0).sin() + 0.5 * (11.0 * t).cos(),
    ];
    let w = [0.05 * (1.9 * t).sin(), -0.04 * (0.9 * t + 0.3).cos(), 0.03 * (2.3 * t).sin()];
    (v, w)
}

fn air(x: [f64; 3], t: f64) -> [f64; 3] {
    let (v, w) = rigid(t);
    [
        v[0] + w[1] * x[2] - w[2] * x[1],
        v[1] + w[2] * x[0] - w[0] * x[2],
        v[2] + w[0] * x[1] - w[1] * x[0],
    ]
}

#[test]
fn a_uniform_field_with_a_linear_gradient_flies_as_the_hub_model_with_the_equivalent_gusts() {
    let stations = [0.3, 0.5, 0.7, 0.85, 0.95];
    for (p, level) in [
        (Preset::NasaQuad, Fidelity::Flapping),
        (Preset::NasaQuad, Fidelity::Full),
        (Preset::Uh60, Fidelity::Flapping),
        (Preset::Uh60, Fidelity::Full),
    ] {
        let parts = p.parts().unwrap().unwrap();
        let open = parts.at(level).unwrap();
        let closed = if p == Preset::Uh60 {
            open.clone()
        } else {
            attitude_hold(&open, &AttitudeHoldOptions::default()).unwrap().1
        };
        let rotors = parts.rotor_gusts(level).unwrap();
        let mut be = BladeElement::new(&rotors, &stations).unwrap();
        let n = rotors.hubs().len();
        // every rotor at its blades: the quad's four, the UH-60's main and tail rotors (the
        // tail's disk in the x-z plane)
        let sampled: Vec<bool> = (0..n).map(|i| be.is_blade_element(i)).collect();
        assert_eq!(sampled, vec![true; n]);
        let per_rotor = all_states(&rotors.blade_element_system(&closed).unwrap());
        let point = all_states(&closed.gust_system().unwrap());
        let (dt, steps) = (0.005, 2000);
        let time: Vec<f64> = (0..steps).map(|k| k as f64 * dt).collect();
        let (mut u_be, mut u_pt) = (Vec::new(), Vec::new());
        let mut row = vec![0.0; be.width()];
        for &t in &time {
            be.sample(t, |x, t, _| air(x, t), &mut row).unwrap();
            let (v, w) = rigid(t);
            u_be.extend_from_slice(&row);
            u_pt.extend_from_slice(&[v[0], v[1], v[2], w[0], w[1], w[2]]);
        }
        let a = lsim(&per_rotor, &u_be, &time, None, Interpolation::Foh).unwrap();
        let b = lsim(&point, &u_pt, &time, None, Interpolation::Foh).unwrap();
        let ns = closed.states().len();
        for (k, (name, _)) in closed.states().iter().enumerate() {
            let col = |o: &[f64]| o.iter().skip(k).step_by(ns).copied().collect::<Vec<f64>>();
            let (x, y) = (col(&a.outputs), col(&b.outputs));
            let scale = y.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let diff = x.iter().zip(&y).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
            assert!(
                diff <= 1e-9 * scale.max(1e-300),
                "{p} {level} {name}: max difference {diff:e} of {scale:e}"
            );
        }
        // flapping states are among those compared, and they respond
        let flap = closed.states().iter().position(|s| s.0.ends_with("beta1c")).unwrap();
        let moved = b.outputs.iter().skip(flap).step_by(ns).fold(0.0_f64, |m, v| m.max(v.abs()));
        assert!(moved > 1e-6, "{p} {level}: beta1c does not respond ({moved:e})");
    }
}

#[test]
fn a_wrong_buffer_is_refused() {
    let parts = Preset::NasaQuad.parts().unwrap().unwrap();
    let rotors = parts.rotor_gusts(Fidelity::Flapping).unwrap();
    let mut be = BladeElement::new(&rotors, &[0.5, 1.0]).unwrap();
    let mut short = vec![0.0; 5];
    let e = be.sample(0.0, |_, _, _| [0.0; 3], &mut short).unwrap_err().to_string();
    assert_eq!(e, "out.len() must be 24 (6 per rotor), got 5");
    assert!(BladeElement::new(&rotors, &[1.5]).is_err());
}
