//! The attitude-hold law (`turb_vehicles::control_law`): on its design model (the
//! quasi-static body model) the closed-loop rows of p, q, r, w are exactly the requested
//! dynamics; on every preset and fidelity level the loop meets ADS-33E-PRF's hover
//! bandwidth (2 rad/s in roll and pitch, measured from the closed-loop frequency response)
//! and every closed-loop time constant is below 10 s, where pole mirroring leaves neutral
//! poles; the gains are in the provenance.

use turb_vehicles::{
    AttitudeAxis, AttitudeHoldOptions, Fidelity, Preset, Stabilization, attitude_bandwidth,
    attitude_hold, stabilize_mirror, time_constants,
};

#[test]
fn on_the_design_model_the_controlled_rows_are_the_requested_dynamics() {
    let o = AttitudeHoldOptions::default();
    let (wa, z) = (o.attitude_natural_rad_s, o.damping_ratio);
    for preset in [Preset::Uh60, Preset::NasaQuad, Preset::IrisPlus] {
        let v = preset.at(Fidelity::QuasiStatic).unwrap();
        let (_, closed) = attitude_hold(&v, &o).unwrap();
        let a = closed.a();
        let i = |s: &str| v.state_index(s).unwrap();
        let g_u = v.a()[(i("u"), i("theta"))];
        let g_v = v.a()[(i("v"), i("phi"))];
        // every entry of the row: the requested ones, zero elsewhere
        let expected = [
            ("p", vec![("p", -2.0 * z * wa), ("phi", -wa * wa), ("v", -wa * wa / (5.0 * g_v))]),
            ("q", vec![("q", -2.0 * z * wa), ("theta", -wa * wa), ("u", -wa * wa / (5.0 * g_u))]),
            ("r", vec![("r", -2.0 * 0.7 * 1.0), ("psi", -1.0)]),
            ("w", vec![("w", -1.0)]),
        ];
        for (row, entries) in expected {
            for (col, _) in v.states() {
                let want = entries.iter().find(|(c, _)| c == col).map_or(0.0, |e| e.1);
                let got = a[(i(row), i(col))];
                assert!(
                    (got - want).abs() < 1e-9 * (1.0 + want.abs()),
                    "{preset} {row}' by {col}: {got} vs {want}"
                );
            }
        }
        assert!(closed.provenance().contains("attitude command / attitude hold"), "{preset}");
        assert!(closed.provenance().contains("lat: ["), "{preset}: the gains are recorded");
    }
}

#[test]
fn every_preset_and_level_meets_the_hover_bandwidth_with_time_constants_below_10_s() {
    for preset in [Preset::Uh60, Preset::NasaQuad, Preset::IrisPlus] {
        for &level in Fidelity::VARIANTS {
            let v = preset.at(level).unwrap();
            let (k, closed) = attitude_hold(&v, &AttitudeHoldOptions::default()).unwrap();
            let t = time_constants(&closed).unwrap();
            assert_eq!(t.neutral_or_unstable, 0, "{preset} {level}");
            assert!(t.slowest_s < 10.0, "{preset} {level}: {} s", t.slowest_s);
            for axis in [AttitudeAxis::Roll, AttitudeAxis::Pitch] {
                let bw = attitude_bandwidth(&closed, &k, axis).unwrap().unwrap();
                assert!(bw >= 2.0, "{preset} {level} {axis:?}: {bw} rad/s");
                eprintln!(
                    "{preset} {level} {axis:?}: bandwidth {bw:.2} rad/s, slowest {:.2} s",
                    t.slowest_s
                );
            }
            // the same law through the Stabilization switch
            let (same, gain) = Stabilization::AttitudeHold.apply(&v).unwrap();
            assert_eq!((same, gain.unwrap()), (closed, k));
            // pole mirroring leaves the heading integrator (and any neutral mode) in place
            let (_, mirrored) = stabilize_mirror(&v).unwrap();
            assert!(
                time_constants(&mirrored).unwrap().neutral_or_unstable >= 1,
                "{preset} {level}"
            );
        }
    }
}

#[test]
fn bad_designs_are_errors_that_name_the_parameter() {
    let v = Preset::Uh60.at(Fidelity::QuasiStatic).unwrap();
    for (o, name) in [
        (
            AttitudeHoldOptions { attitude_natural_rad_s: 0.0, ..Default::default() },
            "attitude_natural_rad_s",
        ),
        (AttitudeHoldOptions { damping_ratio: f64::NAN, ..Default::default() }, "damping_ratio"),
        (
            AttitudeHoldOptions { speed_time_constant_s: -1.0, ..Default::default() },
            "speed_time_constant_s",
        ),
    ] {
        let e = attitude_hold(&v, &o).unwrap_err().to_string();
        assert!(e.starts_with(name), "{e}");
    }
}
