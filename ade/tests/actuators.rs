//! The control matrix at the actuator outputs: exact identities against the models built
//! without the actuators.

use turb_ade::{AdeMapping, BtVariant, Weighting, control_matrix_at_actuator_outputs, gust_matrix};
use turb_vehicles::{Fidelity, LinearVehicle, presets};

fn uh60(level: Fidelity) -> LinearVehicle {
    presets::preset_at("uh60", level).expect("a preset").expect("builds")
}

#[test]
fn residualized_servos_give_the_control_matrix_of_the_model_without_them() {
    // Full = flapping-inflow with unit-DC-gain servos ahead of the controls: removing the
    // servos by residualization must give the flapping-inflow B in the shared rows and
    // zero in the servo rows.
    let (full, inflow) = (uh60(Fidelity::Full), uh60(Fidelity::FlappingInflow));
    let b_eff = control_matrix_at_actuator_outputs(&full).unwrap();
    let names = full.state_names();
    assert!(names.iter().any(|s| s.starts_with("servo.")), "the full UH-60 has servo states");
    let mut compared = 0;
    for (i, s) in names.iter().enumerate() {
        for j in 0..full.n_inputs() {
            let expected = match inflow.state_index(s) {
                Ok(k) => inflow.b()[(k, j)],
                Err(_) => 0.0,
            };
            let scale = inflow.b()[(0, j)].abs().max(1.0);
            assert!(
                (b_eff[(i, j)] - expected).abs() <= 1e-12 * scale,
                "{s}, input {j}: {} vs {expected}",
                b_eff[(i, j)]
            );
            compared += 1;
        }
    }
    assert_eq!(compared, full.n_states() * full.n_inputs());
}

#[test]
fn without_actuator_states_the_control_matrix_is_b_itself() {
    let v = uh60(Fidelity::FlappingInflow);
    assert_eq!(control_matrix_at_actuator_outputs(&v).unwrap(), *v.b());
}

#[test]
fn through_the_servo_rows_alone_the_ade_is_zero_with_residual_one() {
    // B is zero outside the servo rows and no gust column reaches them: Bt+ B = 0 exactly.
    let full = uh60(Fidelity::Full);
    for variant in [BtVariant::Columns, BtVariant::Physics] {
        let m = AdeMapping::weighted(&gust_matrix(&full, variant), full.b(), Weighting::None, None)
            .unwrap();
        assert_eq!(m.residual, 1.0, "{variant:?}");
        assert!(m.mapping.col_iter().all(|c| c.iter().all(|x| *x == 0.0)), "{variant:?}");
        // At the servo outputs the ADE is that of the model without servos: the servo rows
        // of Bt are zero too, so the least-squares problem is the same one.
        let eff = control_matrix_at_actuator_outputs(&full).unwrap();
        let m = AdeMapping::weighted(&gust_matrix(&full, variant), &eff, Weighting::None, None)
            .unwrap();
        let inflow = uh60(Fidelity::FlappingInflow);
        let r =
            AdeMapping::weighted(&gust_matrix(&inflow, variant), inflow.b(), Weighting::None, None)
                .unwrap();
        assert!(m.residual > 1e-3, "{variant:?}: the rotor states leave a residual");
        assert!(
            (m.residual - r.residual).abs() <= 1e-12,
            "{variant:?}: {} vs {}",
            m.residual,
            r.residual
        );
        let scale = r
            .mapping
            .col_iter()
            .flat_map(|c| c.iter().map(|x| x.abs()).collect::<Vec<_>>())
            .fold(0.0, f64::max);
        for i in 0..6 {
            for j in 0..full.n_inputs() {
                assert!(
                    (m.mapping[(i, j)] - r.mapping[(i, j)]).abs() <= 1e-9 * scale,
                    "{variant:?} ({i}, {j})"
                );
            }
        }
    }
}
