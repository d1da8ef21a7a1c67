//! The batch stepper against the scalar stepper: every lane bit for bit.

use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_pcg::Pcg64Mcg;
use turb_lti_sim::{BatchStepper, DiscreteStepper, LtiError, Matrix, StateSpace};

fn random_discrete(n: usize, m: usize, p: usize, seed: u64) -> StateSpace {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let mut r = |rows, cols, s: f64| {
        Matrix::from_fn(rows, cols, |_, _| s * rng.sample::<f64, _>(StandardNormal))
    };
    // spectral radius about 0.9 / sqrt(n) * sqrt(n) = 0.9: a stable recursion
    let a = r(n, n, 0.9 / (n as f64).sqrt());
    StateSpace::new_discrete(a, r(n, m, 1.0), r(p, n, 1.0), r(p, m, 1.0), 0.01).unwrap()
}

#[test]
fn every_lane_equals_the_scalar_stepper_bit_for_bit() {
    for (n, m, p, lanes) in
        [(41, 6, 6, 13), (4, 1, 2, 1), (9, 4, 9, 8), (12, 3, 1, 17), (1, 1, 1, 3)]
    {
        let sys = random_discrete(n, m, p, (n * 100 + lanes) as u64);
        let mut batch = BatchStepper::new(&sys, lanes).unwrap();
        let mut scalars: Vec<DiscreteStepper> =
            (0..lanes).map(|_| DiscreteStepper::new(&sys).unwrap()).collect();
        let mut rng = Pcg64Mcg::seed_from_u64(7);
        for (l, s) in scalars.iter_mut().enumerate() {
            let x0: Vec<f64> = (0..n).map(|i| (i + l) as f64 * 0.01 - 0.3).collect();
            s.set_state(&x0).unwrap();
            batch.set_lane_state(l, &x0).unwrap();
        }
        let (mut u, mut y) = (vec![0.0; m * lanes], vec![0.0; p * lanes]);
        let mut ys = vec![0.0; p];
        for _ in 0..200 {
            for v in u.iter_mut() {
                *v = rng.sample(StandardNormal);
            }
            batch.step(&u, &mut y);
            for (l, s) in scalars.iter_mut().enumerate() {
                let ul: Vec<f64> = (0..m).map(|j| u[j * lanes + l]).collect();
                s.step(&ul, &mut ys);
                for i in 0..p {
                    assert_eq!(ys[i].to_bits(), y[i * lanes + l].to_bits(), "n {n} lane {l}");
                }
                for i in 0..n {
                    assert_eq!(s.state()[i].to_bits(), batch.state(l, i).to_bits());
                }
            }
        }
    }
}

#[test]
fn bad_batches_are_errors() {
    let sys = random_discrete(3, 1, 1, 1);
    assert!(matches!(
        BatchStepper::new(&sys, 0),
        Err(LtiError::InvalidParameter(p)) if p.name == "lanes"
    ));
    assert!(matches!(
        BatchStepper::new(&sys, usize::MAX),
        Err(LtiError::InvalidParameter(p)) if p.name == "lanes"
    ));
    let cont = StateSpace::new(
        Matrix::from_fn(1, 1, |_, _| -1.0),
        Matrix::from_fn(1, 1, |_, _| 1.0),
        Matrix::from_fn(1, 1, |_, _| 1.0),
        Matrix::zeros(1, 1),
    )
    .unwrap();
    assert!(matches!(BatchStepper::new(&cont, 4), Err(LtiError::WrongDomain { .. })));
    let mut b = BatchStepper::new(&sys, 2).unwrap();
    assert!(b.set_lane_state(2, &[0.0; 3]).is_err());
    assert!(b.set_lane_state(0, &[0.0; 2]).is_err());
    assert!(matches!(b.set_lane_state(0, &[0.0, f64::NAN, 0.0]), Err(LtiError::NonFinite { .. })));
}
