//! lsim against closed-form responses, and streaming against batch.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use turb_lti_sim::{
    DiscreteStepper, Interpolation, LtiError, Matrix, StateSpace, TransferFunction, lsim,
};

fn tf(num: &[f64], den: &[f64]) -> StateSpace {
    TransferFunction::new(num, den).unwrap().to_state_space().unwrap()
}

fn grid(n: usize, dt: f64) -> Vec<f64> {
    (0..n).map(|k| k as f64 * dt).collect()
}

#[test]
fn step_response_first_order_zoh_and_foh() {
    // 1/(s+1): y = 1 - e^{-t}; a constant input is exact under both holds.
    let sys = tf(&[1.0], &[1.0, 1.0]);
    let t = grid(100, 0.05);
    let u = vec![1.0; t.len()];
    for interp in [Interpolation::Zoh, Interpolation::Foh] {
        let r = lsim(&sys, &u, &t, None, interp).unwrap();
        for (k, &tk) in t.iter().enumerate() {
            assert!((r.output(k, 0) - (1.0 - (-tk).exp())).abs() < 1e-14);
        }
    }
}

#[test]
fn step_response_second_order_underdamped() {
    let (w, z) = (4.0, 0.2);
    let sys = tf(&[w * w], &[1.0, 2.0 * z * w, w * w]);
    let t = grid(300, 0.01);
    let u = vec![1.0; t.len()];
    let r = lsim(&sys, &u, &t, None, Interpolation::Zoh).unwrap();
    let wd = w * (1.0 - z * z).sqrt();
    let phi = (1.0 - z * z).sqrt().atan2(z);
    for (k, &tk) in t.iter().enumerate() {
        let exact = 1.0 - (-z * w * tk).exp() / (1.0 - z * z).sqrt() * (wd * tk + phi).sin();
        assert!((r.output(k, 0) - exact).abs() < 1e-13, "k {k}");
    }
}

#[test]
fn impulse_response_via_initial_state() {
    // The impulse response of (A, B, C) equals the free response from x0 = B:
    // w^2/(s^2 + 2 z w s + w^2) -> (w / sqrt(1 - z^2)) e^{-z w t} sin(wd t).
    let (w, z) = (3.0, 0.4);
    let sys = tf(&[w * w], &[1.0, 2.0 * z * w, w * w]);
    let x0: Vec<f64> = (0..2).map(|i| sys.b()[(i, 0)]).collect();
    let t = grid(200, 0.02);
    let u = vec![0.0; t.len()];
    let r = lsim(&sys, &u, &t, Some(&x0), Interpolation::Foh).unwrap();
    let wd = w * (1.0 - z * z).sqrt();
    for (k, &tk) in t.iter().enumerate() {
        let exact = w / (1.0 - z * z).sqrt() * (-z * w * tk).exp() * (wd * tk).sin();
        assert!((r.output(k, 0) - exact).abs() < 1e-12, "k {k}");
    }
    // the state history starts at x0
    assert_eq!(r.state(0, 0), x0[0]);
}

#[test]
fn sinusoid_response_first_order() {
    // 1/(s + a), u = sin(w t), x(0) = 0:
    // y = (a sin wt - w cos wt + w e^{-a t}) / (a^2 + w^2).
    // FOH is exact for linear segments; for a sinusoid the input error is at most
    // T^2 max|u''| / 8 = T^2 w^2 / 8, and the L1 norm of the impulse response is 1/a, so
    // |y_err| <= T^2 w^2 / (8 a). ZOH's error is first order: <= T w / a (hold error T w).
    let (a, w, dt) = (2.0, 3.0, 1e-3);
    let sys = tf(&[1.0], &[1.0, a]);
    let t = grid(5000, dt);
    let u: Vec<f64> = t.iter().map(|&tk| (w * tk).sin()).collect();
    let foh_bound = dt * dt * w * w / (8.0 * a);
    let zoh_bound = dt * w / a;
    for (interp, bound) in [(Interpolation::Foh, foh_bound), (Interpolation::Zoh, zoh_bound)] {
        let r = lsim(&sys, &u, &t, None, interp).unwrap();
        let worst = t
            .iter()
            .enumerate()
            .map(|(k, &tk)| {
                let exact = (a * (w * tk).sin() - w * (w * tk).cos() + w * (-a * tk).exp())
                    / (a * a + w * w);
                (r.output(k, 0) - exact).abs()
            })
            .fold(0.0, f64::max);
        assert!(worst <= bound, "{interp:?}: {worst:e} > {bound:e}");
    }
}

fn random_discrete(rng: &mut Pcg64Mcg, n: usize, m: usize, p: usize) -> StateSpace {
    // spectral radius < 1 by scaling a random matrix by 0.9 / ||A||_1
    let mut a = Matrix::from_fn(n, n, |_, _| rng.random_range(-1.0..1.0));
    let norm = turb_lti_sim::matrix::norm_1(&a);
    a = &a * faer::Scale(0.9 / norm);
    let b = Matrix::from_fn(n, m, |_, _| rng.random_range(-1.0..1.0));
    let c = Matrix::from_fn(p, n, |_, _| rng.random_range(-1.0..1.0));
    let d = Matrix::from_fn(p, m, |_, _| rng.random_range(-1.0..1.0));
    StateSpace::new_discrete(a, b, c, d, 0.01).unwrap()
}

#[test]
fn streaming_equals_batch_bit_for_bit_and_naive_to_round_off() {
    let mut rng = Pcg64Mcg::seed_from_u64(7);
    let (n, m, p) = (40, 4, 6);
    let sys = random_discrete(&mut rng, n, m, p);
    let steps = 500;
    let u: Vec<f64> = (0..steps * m).map(|_| rng.random_range(-1.0..1.0)).collect();
    let x0: Vec<f64> = (0..n).map(|_| rng.random_range(-1.0..1.0)).collect();
    let t = grid(steps, 0.01);
    let batch = lsim(&sys, &u, &t, Some(&x0), Interpolation::Zoh).unwrap();
    let mut st = DiscreteStepper::new(&sys).unwrap();
    st.set_state(&x0).unwrap();
    let mut y = vec![0.0; p];
    let mut x_naive = x0.clone();
    for k in 0..steps {
        let uk = &u[k * m..(k + 1) * m];
        st.step(uk, &mut y);
        assert_eq!(&y[..], &batch.outputs[k * p..(k + 1) * p], "step {k}");
        // naive oracle: y = C x + D u, x <- A x + B u
        for (i, yk) in y.iter().enumerate() {
            let yi: f64 = (0..n).map(|j| sys.c()[(i, j)] * x_naive[j]).sum::<f64>()
                + (0..m).map(|j| sys.d()[(i, j)] * uk[j]).sum::<f64>();
            assert!((yi - yk).abs() < 1e-12, "step {k} output {i}");
        }
        x_naive = (0..n)
            .map(|i| {
                (0..n).map(|j| sys.a()[(i, j)] * x_naive[j]).sum::<f64>()
                    + (0..m).map(|j| sys.b()[(i, j)] * uk[j]).sum::<f64>()
            })
            .collect();
    }
}

#[test]
fn lsim_rejects_bad_input() {
    let sys = tf(&[1.0], &[1.0, 1.0]);
    let t = grid(10, 0.1);
    assert!(matches!(
        lsim(&sys, &[1.0; 9], &t, None, Interpolation::Zoh),
        Err(LtiError::Dimension { name: "u", .. })
    ));
    let mut u = vec![1.0; 10];
    u[3] = f64::NAN;
    assert!(matches!(
        lsim(&sys, &u, &t, None, Interpolation::Zoh),
        Err(LtiError::NonFinite { name: "u", row: 3, .. })
    ));
    let mut t2 = t.clone();
    t2[5] += 0.05;
    assert!(lsim(&sys, &[1.0; 10], &t2, None, Interpolation::Zoh).is_err());
    assert!(matches!(
        lsim(&sys, &[1.0; 10], &t, Some(&[0.0, 1.0]), Interpolation::Zoh),
        Err(LtiError::Dimension { name: "x0", .. })
    ));
    let d = turb_lti_sim::c2d(&sys, 0.2, turb_lti_sim::Discretization::Zoh).unwrap();
    assert!(lsim(&d, &[1.0; 10], &t, None, Interpolation::Zoh).is_err(), "dt mismatch");
}

#[test]
fn an_overflowing_run_is_an_error_at_the_first_infinite_sample() {
    // x' = x + u from x = 0 under u = 1: x(t) = e^t - 1, which leaves f64 (max ~1.8e308)
    // at t = ln(1.8e308) = 709.78 s; on a 0.1 s grid the first infinite sample is at 709.8 s.
    let sys = StateSpace::from_rows(&[vec![1.0]], &[vec![1.0]], &[vec![1.0]], &[vec![0.0]], None)
        .unwrap();
    let t = grid(20_000, 0.1);
    let u = vec![1.0; t.len()];
    match lsim(&sys, &u, &t, None, Interpolation::Zoh) {
        Err(LtiError::Diverged { time_s, why }) => {
            assert!((time_s - 709.8).abs() < 0.15, "{time_s}");
            assert!(why.contains("unstable") && why.contains("1.000000"), "{why}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn models_without_states_or_outputs_are_gains_or_nothing() {
    // No state: y = D u exactly. No state and no output: an empty result, no panic.
    let gain = StateSpace::from_rows(&[], &[], &[vec![]], &[vec![2.5]], None).unwrap();
    let t = grid(5, 0.1);
    let u = [1.0, -2.0, 3.0, 0.5, 0.0];
    for interp in [Interpolation::Zoh, Interpolation::Foh] {
        let r = lsim(&gain, &u, &t, None, interp).unwrap();
        assert_eq!(r.output_column(0), u.map(|x| 2.5 * x));
    }
    let none = StateSpace::from_rows(&[], &[], &[], &[], None).unwrap();
    let r = lsim(&none, &[], &t, None, Interpolation::Foh).unwrap();
    assert!(r.outputs.is_empty() && r.states.is_empty());
}

#[test]
fn the_stepper_behind_lsim_streams_the_same_numbers_and_checks_its_step() {
    use turb_lti_sim::LsimStepper;
    // 2 states, FOH from a non-zero x0: the streamed outputs equal lsim's bit for bit.
    let sys = tf(&[1.0, 2.0], &[1.0, 0.6, 4.0]);
    let t = grid(500, 0.02);
    let u: Vec<f64> = t.iter().map(|x| (3.0 * x).sin()).collect();
    let x0 = [0.3, -0.1];
    let r = lsim(&sys, &u, &t, Some(&x0), Interpolation::Foh).unwrap();
    let mut s = LsimStepper::new(&sys, 0.02, Some(&x0), &u[..1], Interpolation::Foh).unwrap();
    let mut y = [0.0];
    for (k, uk) in u.iter().enumerate() {
        s.step(&[*uk], &mut y);
        assert_eq!(y[0], r.output(k, 0), "sample {k}");
    }
    for bad in [f64::NAN, -0.01, f64::INFINITY] {
        assert!(LsimStepper::new(&sys, bad, None, &[0.0], Interpolation::Zoh).is_err(), "{bad}");
    }
}

/// `lsim_signals` is `lsim` with names: a named system reads its inputs by name (any order,
/// extra channels ignored) in its units and names its outputs; an unnamed one takes the
/// channels in order and names its outputs `y0`, `y1`, ...
#[test]
fn signals_in_and_out_by_name_and_unit() {
    use turb_lti_sim::{Signals, SystemNames, lsim_signals};
    let sys =
        turb_lti_sim::TransferFunction::new(&[2.0], &[1.0, 3.0]).unwrap().to_state_space().unwrap();
    let n = 200;
    let u: Vec<f64> = (0..n).map(|k| ((k * 37 % 11) as f64 - 5.0) / 5.0).collect();
    let time: Vec<f64> = (0..n).map(|k| k as f64 * 0.05).collect();
    let direct = lsim(&sys, &u, &time, None, Interpolation::Foh).unwrap().output_column(0);
    let pair = |n: &str, u: &str| (n.to_string(), u.to_string());
    let named = sys
        .clone()
        .named(SystemNames {
            states: vec![pair("x", "m")],
            inputs: vec![pair("force", "N")],
            outputs: vec![pair("position", "m")],
        })
        .unwrap();
    let noise = vec![9.0; n];
    let inputs =
        Signals::new(0.05, &[("other", "s"), ("force", "N")], vec![noise, u.clone()]).unwrap();
    let y = lsim_signals(&named, &inputs, None, Interpolation::Foh).unwrap();
    assert_eq!(y.names(), ["position"]);
    assert_eq!(y.unit("position").unwrap(), "m");
    assert_eq!(y.channel("position").unwrap(), direct.as_slice());
    let wrong = Signals::new(0.05, &[("force", "lbf")], vec![u.clone()]).unwrap();
    let e = lsim_signals(&named, &wrong, None, Interpolation::Foh).unwrap_err().to_string();
    assert_eq!(e, "channel 'force' is in lbf, expected N");
    let plain = Signals::new(0.05, &[("a", "")], vec![u]).unwrap();
    let y = lsim_signals(&sys, &plain, None, Interpolation::Foh).unwrap();
    assert_eq!(y.channel("y0").unwrap(), direct.as_slice());
    assert!(sys.named(SystemNames::default()).is_err(), "counts are checked");
}

/// c2d, state feedback and `select` keep the channel names (select keeps the chosen inputs
/// and outputs, in the order asked); the matrices are those of the unnamed system exactly;
/// interconnections give unnamed systems.
#[test]
fn names_survive_c2d_feedback_and_select() {
    use turb_lti_sim::{Discretization, Matrix, StateSpace, SystemNames, c2d};
    let a = Matrix::from_fn(2, 2, |i, j| [[-1.0, 2.0], [-3.0, -0.5]][i][j]);
    let b = Matrix::from_fn(2, 2, |i, j| [[1.0, 0.0], [0.5, 2.0]][i][j]);
    let sys = StateSpace::new(a, b, Matrix::identity(2, 2), Matrix::zeros(2, 2)).unwrap();
    let pair = |n: &str, u: &str| (n.to_string(), u.to_string());
    let names = SystemNames {
        states: vec![pair("x", "m"), pair("v", "m/s")],
        inputs: vec![pair("f", "N"), pair("g", "N")],
        outputs: vec![pair("x", "m"), pair("v", "m/s")],
    };
    let named = sys.clone().named(names.clone()).unwrap();
    for method in
        [Discretization::Zoh, Discretization::Foh, Discretization::Tustin { prewarp_rad_s: None }]
    {
        let d = c2d(&named, 0.1, method).unwrap();
        assert_eq!(d.names(), Some(&names), "{method:?}");
        assert_eq!(d.a(), c2d(&sys, 0.1, method).unwrap().a(), "{method:?}");
    }
    let k = Matrix::from_fn(2, 2, |i, j| (i + 2 * j) as f64 * 0.1);
    let closed = named.with_state_feedback(&k).unwrap();
    assert_eq!(closed.names(), Some(&names));
    assert_eq!(closed.a(), sys.with_state_feedback(&k).unwrap().a());
    let sub = named.select(&[1], &[1, 0]).unwrap();
    let got = sub.names().unwrap();
    assert_eq!(got.states, names.states);
    assert_eq!(got.inputs, vec![pair("g", "N")]);
    assert_eq!(got.outputs, vec![pair("v", "m/s"), pair("x", "m")]);
    assert_eq!(named.series(&named).unwrap().names(), None);
}
