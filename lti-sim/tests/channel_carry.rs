//! Carrying a noise channel's state to new coefficients in normalized form.

use turb_lti_sim::{DiscreteChannel, LtiError, Matrix};

fn channel(a: &[[f64; 3]; 3], g_scale: f64) -> DiscreteChannel {
    let ad = Matrix::from_fn(3, 3, |i, j| a[i][j]);
    let g = Matrix::from_fn(3, 2, |i, j| g_scale * (0.3 + 0.2 * i as f64 - 0.4 * j as f64));
    let c = Matrix::from_fn(2, 3, |i, j| 1.0 + (i + j) as f64);
    let h = Matrix::from_fn(2, 2, |i, j| if i == j { 0.1 } else { 0.0 });
    DiscreteChannel::new(&ad, &g, &c, &h).unwrap()
}

const A_OLD: [[f64; 3]; 3] = [[0.9, 0.05, 0.0], [-0.1, 0.8, 0.1], [0.0, 0.2, 0.7]];
const A_NEW: [[f64; 3]; 3] = [[0.95, 0.02, 0.01], [-0.05, 0.85, 0.05], [0.02, 0.1, 0.6]];

/// The state map `M` (columns: carried unit vectors) takes the old stationary covariance to
/// the new one: `M P_old M' = P_new`.
#[test]
fn a_stationary_state_stays_stationary() {
    let old = channel(&A_OLD, 1.0);
    let mut new = channel(&A_NEW, 1.7);
    let mut m = Matrix::zeros(3, 3);
    for j in 0..3 {
        let mut o = old.clone();
        let mut e = [0.0; 3];
        e[j] = 1.0;
        o.set_state(&e);
        new.carry_state_from(&o).unwrap();
        for i in 0..3 {
            m[(i, j)] = new.state()[i];
        }
    }
    let p_old = old.stationary_covariance().unwrap();
    let p_new = new.stationary_covariance().unwrap();
    let mapped = &(&m * &p_old) * m.transpose();
    let scale = (0..3).map(|i| p_new[(i, i)]).fold(0.0, f64::max);
    for i in 0..3 {
        for j in 0..3 {
            assert!((mapped[(i, j)] - p_new[(i, j)]).abs() < 1e-12 * scale, "({i}, {j})");
        }
    }
}

/// An intensity change (noise scaled by k, so P by k^2) scales the state by k.
#[test]
fn an_intensity_change_scales_the_state() {
    let mut old = channel(&A_OLD, 1.0);
    old.set_state(&[0.3, -1.2, 0.7]);
    let mut new = channel(&A_OLD, 2.5);
    new.carry_state_from(&old).unwrap();
    for (n, o) in new.state().iter().zip(old.state()) {
        assert!((n - 2.5 * o).abs() < 1e-13 * o.abs().max(1.0), "{n} vs {}", 2.5 * o);
    }
    // a channel of another order is refused
    let two = DiscreteChannel::new(
        &Matrix::from_fn(2, 2, |i, j| if i == j { 0.5 } else { 0.0 }),
        &Matrix::from_fn(2, 1, |_, _| 1.0),
        &Matrix::from_fn(1, 2, |_, _| 1.0),
        &Matrix::zeros(1, 1),
    )
    .unwrap();
    assert!(matches!(new.carry_state_from(&two), Err(LtiError::Dimension { .. })));
}

/// A chain of carries (each channel's factor cached by the carry that made it) maps the
/// first stationary covariance to the last, also with a pole near 1 (a long time constant
/// at a short step); a recursion with a unit pole has no stationary law and is an error.
#[test]
fn chained_carries_and_slow_poles_keep_the_law_and_unit_poles_are_errors() {
    let slow = [[0.9999, 0.0, 0.0], [0.01, 0.9998, 0.0], [0.0, 0.0, 0.5]];
    let chain = [channel(&A_OLD, 1.0), channel(&slow, 0.02), channel(&A_NEW, 3.0)];
    let mut m = Matrix::zeros(3, 3);
    for j in 0..3 {
        let mut e = [0.0; 3];
        e[j] = 1.0;
        let mut prev = chain[0].clone();
        prev.set_state(&e);
        for next in &chain[1..] {
            let mut n = next.clone();
            n.carry_state_from(&prev).unwrap();
            prev = n;
        }
        for i in 0..3 {
            m[(i, j)] = prev.state()[i];
        }
    }
    let p_first = chain[0].stationary_covariance().unwrap();
    let p_last = chain[2].stationary_covariance().unwrap();
    let mapped = &(&m * &p_first) * m.transpose();
    let scale = (0..3).map(|i| p_last[(i, i)]).fold(0.0, f64::max);
    for i in 0..3 {
        for j in 0..3 {
            assert!((mapped[(i, j)] - p_last[(i, j)]).abs() < 1e-10 * scale, "({i}, {j})");
        }
    }
    let unit = [[1.0, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 0.5]];
    let mut bad = channel(&unit, 1.0);
    assert!(matches!(bad.carry_state_from(&chain[0]), Err(LtiError::InvalidParameter(_))));
}
