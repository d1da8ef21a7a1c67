//! Residualization identity: the rotor, inflow, servo, motor and delay states of every
//! fidelity level, set to their quasi-steady values with the mass coupling dropped
//! (`docs/rotor-dynamics.md` section 4), give back the closed-form quasi-static model of the
//! same parameters: A, B and Bt to 1e-9 relative to the largest entry of each matrix.
//! Two derivations meet here: the closed forms of `rotor.rs` (section 4's
//! `beta1c = (S f_c - f_s)/(1 + S^2)`, `gamma*`, the coning-inflow thrust) and the
//! multi-blade-coordinate equations of `dynamics.rs` eliminated numerically.

use turb_lti_sim::Matrix;
// written for the Pitt-Peters main rotor (the default preset has uniform inflow since it
// was brought back to TM 85890's L_p): the same fixtures as before
use turb_vehicles::presets::{
    iris_plus_params, nasa_quad_params, uh60_pitt_peters_params as uh60_params,
};
use turb_vehicles::rotor::{Inflow, RotorTerms};
use turb_vehicles::{Fidelity, HoverParts, LinearVehicle, RotorControl};

fn rel_diff(a: &Matrix, b: &Matrix) -> f64 {
    assert_eq!((a.nrows(), a.ncols()), (b.nrows(), b.ncols()));
    (a - b).norm_max() / b.norm_max().max(1e-300)
}

fn check(parts: &HoverParts, label: &str) {
    let qs = parts.at(Fidelity::QuasiStatic).unwrap();
    assert_eq!(qs.n_states(), 9);
    for &level in Fidelity::VARIANTS {
        let r: LinearVehicle = parts.residualized(level).unwrap();
        assert_eq!(r.state_names(), qs.state_names(), "{label} {level}");
        for (what, x, y) in [("A", r.a(), qs.a()), ("B", r.b(), qs.b()), ("Bt", r.bt(), qs.bt())] {
            let d = rel_diff(x, y);
            assert!(d < 1e-9, "{label} from {level}: {what} differs by {d:e} (relative)");
        }
    }
}

fn helicopter_variants() -> Vec<(String, turb_vehicles::Helicopter)> {
    let mut out = Vec::new();
    for stiffness in [false, true] {
        for coning in [false, true] {
            for inflow in [Inflow::Uniform, Inflow::PittPeters] {
                let mut h = uh60_params();
                let terms = RotorTerms {
                    stiffness_coupling: stiffness,
                    coning_speed: coning,
                    ..RotorTerms::default()
                };
                h.main.terms = terms;
                h.tail.terms = terms;
                h.main.inflow = inflow;
                out.push((format!("uh60 S {stiffness} coning {coning} {inflow:?}"), h));
            }
        }
    }
    // the Pitt-Peters moment mass flow V_m = lambda_h (Johnson) and the impermeable-disc
    // apparent mass
    let mut h = uh60_params();
    h.main.terms.moment_mass_flow_ratio = 1.0;
    h.main.terms.apparent_mass = turb_vehicles::rotor::ApparentMass::ImpermeableDisc;
    out.push(("uh60 V_m = lambda_h, M11 8/(3 pi)".into(), h));
    out
}

#[test]
fn uh60_every_level_and_switch_residualizes_to_the_closed_form() {
    for (label, h) in helicopter_variants() {
        check(&h.parts().unwrap(), &label);
    }
}

#[test]
fn multirotors_residualize_to_the_closed_form() {
    for control in [RotorControl::Collective, RotorControl::Rpm] {
        for terms in [RotorTerms::default(), RotorTerms::classic()] {
            let mut q = nasa_quad_params(control);
            q.rotors.iter_mut().for_each(|r| r.terms = terms);
            check(&q.parts().unwrap(), &format!("nasa quad {control:?} {terms:?}"));
        }
    }
    check(&iris_plus_params().parts().unwrap(), "iris-plus");
}

#[test]
fn model_orders_per_level() {
    // UH-60: body 9; main rotor flap 8 (4 blades: coning, 2 cyclic, differential, each with
    // its rate), Pitt-Peters 3; tail flap 8, uniform inflow 1; 4 servos. TPP: 2 per rotor.
    let h = uh60_params();
    let n = |l| h.linearize_at(l).unwrap().n_states();
    assert_eq!(
        Fidelity::VARIANTS.iter().map(|l| n(*l)).collect::<Vec<_>>(),
        [9, 9 + 2 + 2, 9 + 8 + 8, 9 + 8 + 8 + 3 + 1, 9 + 8 + 8 + 3 + 1 + 4]
    );
    // NASA quad, RPM: 4 x (3 blades: flap 6, inflow 1), 4 motors
    let q = nasa_quad_params(RotorControl::Rpm);
    assert_eq!(q.linearize_at(Fidelity::Full).unwrap().n_states(), 9 + 4 * 7 + 4);
    // Iris+: 2-blade propellers keep quasi-static flapping: 4 inflow, 4 motors, 4 x 2 Pade
    let i = iris_plus_params();
    assert_eq!(i.linearize_at(Fidelity::Full).unwrap().n_states(), 9 + 4 + 4 + 8);
    let full = h.linearize_at(Fidelity::Full).unwrap();
    // every state is named with a unit
    assert!(full.state_names().iter().all(|s| !s.is_empty()));
    assert!(
        full.states()
            .iter()
            .all(|(_, u)| ["ft/s", "rad/s", "rad", "-", "in"].contains(&u.as_str()))
    );
    assert!(full.provenance().contains("Fidelity: full (33 states"), "{}", full.provenance());
}

/// The builder records the level it built and the kind of every state; a model file keeps
/// the level in its provenance and the kind in the state's name, and both read back the same.
#[test]
fn built_models_record_their_level_and_files_read_it_back() {
    use turb_vehicles::{StateKind, VehicleFile};
    let parts = [
        uh60_params().parts().unwrap(),
        nasa_quad_params(RotorControl::Collective).parts().unwrap(),
        iris_plus_params().parts().unwrap(),
    ];
    for p in &parts {
        for &level in Fidelity::VARIANTS {
            let v = p.at(level).unwrap();
            assert_eq!(v.fidelity(), Some(level), "{} {level}", v.name());
            // every state the model kept is of a kind the level keeps dynamic
            for name in v.state_names() {
                assert!(level.keeps(StateKind::of(name)), "{} {level}: {name}", v.name());
            }
            let back = LinearVehicle::try_from(VehicleFile::from(&v)).unwrap();
            assert_eq!(back.fidelity(), Some(level), "file round trip of {} {level}", v.name());
            let closed = v.with_feedback(&Matrix::zeros(v.n_inputs(), v.n_states())).unwrap();
            assert_eq!(closed.fidelity(), Some(level));
            assert_eq!(v.reduce_to_body().unwrap().fidelity(), Some(Fidelity::QuasiStatic));
        }
    }
    let mut file = VehicleFile::from(&parts[0].at(Fidelity::Full).unwrap());
    file.provenance = "hand-written, no level".into();
    assert_eq!(LinearVehicle::try_from(file).unwrap().fidelity(), None);
}
