//! The row-weighted ADE is unit-invariant, the unweighted one is not: the same vehicle
//! written with its velocity states u, v, w in ft/s and in m/s gives the same weighted
//! mapping and response, while the unweighted fit moves. (The gust inputs stay in ft/s and
//! rad/s: the model format fixes them.)
//!
//! With `x_m = S x_ft` (S = 0.3048 on the ft/s states, 1 elsewhere): `A_m = S A S^-1`,
//! `B_m = S B`, `Bt_m = S Bt`, `C_m = S_y C S^-1`. The ADE drives the vehicle through
//! `P = Bt M` (n x m); the responses agree in physical units iff `P_m = S P_ft`. Exact in
//! exact arithmetic for the weighted ADE (here to the round-off bound `16 eps cond(W Bt)`);
//! the unweighted mapping changes at the 1e-3 level or more.

use turb_ade::{BtVariant, Weighting, gust_matrix, vehicle_mapping_weighted};
use turb_lti_sim::{Interpolation, Matrix, StateSpace, lsim};
use turb_vehicles::{LinearVehicle, presets, stabilize_mirror};

const M_PER_FT: f64 = 0.3048;

/// The vehicle in m/s ([`LinearVehicle::with_velocities_in_m_s`]) and the diagonal of `S`.
fn in_meters(v: &LinearVehicle) -> (LinearVehicle, Vec<f64>) {
    let s =
        v.to_file().state_units.iter().map(|u| if u == "ft/s" { M_PER_FT } else { 1.0 }).collect();
    (v.with_velocities_in_m_s().unwrap(), s)
}

/// `P = Bt M`, the input matrix through which the ADE drives the vehicle, the residual and
/// the condition number of the (weighted) gust matrix.
fn projected(v: &LinearVehicle, variant: BtVariant, w: Weighting) -> (Matrix, f64, f64) {
    let map = vehicle_mapping_weighted(v, variant, w, None).unwrap();
    (&gust_matrix(v, variant) * &map.mapping, map.residual, map.condition_number)
}

fn rel(a: &Matrix, b: &Matrix) -> f64 {
    (a - b).norm_l2() / b.norm_l2()
}

#[test]
fn the_weighted_ade_does_not_depend_on_the_units_and_the_unweighted_one_does() {
    for name in ["uh60", "nasa-quad", "iris-plus"] {
        let ft = presets::preset(name).unwrap().unwrap();
        let (m, s) = in_meters(&ft);
        let s_mat = Matrix::from_fn(s.len(), s.len(), |i, j| if i == j { s[i] } else { 0.0 });
        for variant in [BtVariant::Columns, BtVariant::Physics] {
            let (p_ft, r_ft, c_ft) = projected(&ft, variant, Weighting::RowNorm);
            let (p_m, r_m, c_m) = projected(&m, variant, Weighting::RowNorm);
            // exact up to round-off of the least-squares solve, eps cond(W Bt) at worst
            let tol = 16.0 * f64::EPSILON * c_ft.max(c_m);
            let d = rel(&p_m, &(&s_mat * &p_ft));
            assert!(d < tol, "{name} {variant:?}: weighted P differs by {d:e} (bound {tol:e})");
            assert!((r_ft - r_m).abs() < tol, "{name} {variant:?}: residual {r_ft} vs {r_m}");
        }
        // the unweighted thesis form moves with the units wherever the fit is inexact
        let (p_ft, r_ft, _) = projected(&ft, BtVariant::Columns, Weighting::None);
        let (p_m, r_m, _) = projected(&m, BtVariant::Columns, Weighting::None);
        let d = rel(&p_m, &(&s_mat * &p_ft));
        eprintln!("{name}: unweighted residual ft {r_ft:.4} m {r_m:.4}, P differs by {d:.3e}");
        assert!(d > 1e-3, "{name}: the unweighted mapping should depend on the units ({d:e})");
    }
}

#[test]
fn the_weighted_ade_gives_the_same_vehicle_response_in_ft_and_in_m() {
    // the same closed loop in both units (mirroring in ft, then converted: the minimum-energy
    // gain itself depends on the units), 20 s of a deterministic control history through the
    // ADE, outputs converted back
    let ft = presets::preset("uh60").unwrap().unwrap();
    let (m, _) = in_meters(&ft);
    let (_, cl_ft) = stabilize_mirror(&ft).unwrap();
    let (cl_m, _) = in_meters(&cl_ft);
    let dt = 0.01;
    let n = 2000;
    let time: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
    let u: Vec<f64> =
        (0..n * 4).map(|k| ((k as f64) * 0.37).sin() + 0.5 * ((k as f64) * 0.011).cos()).collect();
    let run = |v: &LinearVehicle, cl: &LinearVehicle, w: Weighting| {
        let (p, _, _) = projected(v, BtVariant::Columns, w);
        let sys =
            StateSpace::new(cl.a().clone(), p, cl.c().clone(), Matrix::zeros(cl.n_outputs(), 4))
                .unwrap();
        lsim(&sys, &u, &time, None, Interpolation::Zoh).unwrap().outputs
    };
    let to_ft = |y: &[f64]| -> Vec<f64> {
        y.iter().enumerate().map(|(k, v)| if k % 6 < 3 { v / M_PER_FT } else { *v }).collect()
    };
    for (w, same) in [(Weighting::RowNorm, true), (Weighting::None, false)] {
        let y_ft = run(&ft, &cl_ft, w);
        let y_m = to_ft(&run(&m, &cl_m, w));
        let scale = y_ft.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let diff = y_ft.iter().zip(&y_m).fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
        if same {
            assert!(diff <= 1e-9 * scale, "{w:?}: responses differ by {diff:e} of {scale:e}");
        } else {
            assert!(diff > 1e-4 * scale, "{w:?}: responses should differ ({diff:e} of {scale:e})");
        }
    }
}

#[test]
fn thesis_variant_b_drops_the_phi_and_theta_rows_only() {
    // variant b of the thesis removes phi' = p and theta' = q from the A columns; psi' = r
    // stays (ColumnsNoKinematics removes all three)
    let v = presets::preset("uh60").unwrap().unwrap();
    let a = gust_matrix(&v, BtVariant::Columns);
    let b = gust_matrix(&v, BtVariant::ColumnsNoPhiTheta);
    let all = gust_matrix(&v, BtVariant::ColumnsNoKinematics);
    let row = |name: &str| v.state_index(name).unwrap();
    for j in 0..6 {
        assert_eq!(b[(row("phi"), j)], 0.0);
        assert_eq!(b[(row("theta"), j)], 0.0);
        assert_eq!(b[(row("psi"), j)], a[(row("psi"), j)]);
        assert_eq!(all[(row("psi"), j)], 0.0);
        for i in 0..6 {
            assert_eq!(b[(i, j)], a[(i, j)]);
        }
    }
    assert_eq!(b[(row("psi"), 5)], 1.0, "psi' = r");
}
