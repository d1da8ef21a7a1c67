//! The `rotor-field` study: its analytic point-model RMS against the Lyapunov variance of the
//! Dryden forming filters in series with the closed loop (an oracle with no frequency grid),
//! its simulated RMS of both models against its analytic RMS within the Student bound, its
//! independence of the thread count, and its refusals.

use std::path::Path;
use turb_lti_sim::{Matrix, StateSpace, solve_continuous_lyapunov};
use turb_study::Plan;
use turb_study::summary::{RotorFieldRecord, StudyRecord};

const AXES: [&str; 3] = ["p", "q", "w"];

fn scenario(model: &str, study: &str) -> String {
    format!(
        "[scenario]\nname = \"s\"\ntitle = \"t\"\ndt_s = 0.01\nduration_s = 10.0\nseed = 11\n\n\
         [sources.turb]\nkind = \"theoretical\"\nmodel = \"{model}\"\naltitude_ft = 20.0\n\
         w20_ft_s = 15.0\nairspeed_ft_s = 15.0\nspan_ft = 2.0\n\n\
         [studies.rf]\nkind = \"rotor-field\"\nsource = \"turb\"\ncontrol_law = \"acah\"\n{study}\n"
    )
}

fn resolve(text: &str) -> Result<Plan, String> {
    let s = turb_study::parse(text, "s.toml").map_err(|e| e.to_string())?;
    Plan::resolve(s, Path::new(".")).map_err(|e| e.to_string())
}

fn run(text: &str) -> RotorFieldRecord {
    let results = resolve(text).unwrap().execute(&mut |_| {}).unwrap();
    let StudyRecord::RotorField(rec) = &results.summary.studies["rf"] else { panic!() };
    rec.clone()
}

/// The stationary output variances of the Dryden point gusts (forming filters driven by
/// white noise of intensity pi, `turb_filters::forming`) in series with `closed`'s gust
/// system: `A P + P A' + pi B B' = 0`, `var y_o = C_o P C_o'`.
fn lyapunov_variances(t: &turb_study::schema::TheoreticalSource, h: f64) -> [f64; 3] {
    let at = turb_study::schema::TheoreticalSource { altitude_ft: Some(h), ..t.clone() };
    let turbulence = turb_study::convert::turbulence(&at).unwrap();
    let channels = turb_filters::forming::channel_systems(
        turbulence.model,
        &turbulence.params,
        turbulence.airspeed,
        at.signs,
    )
    .unwrap();
    // outputs of the channels U -> [u], V -> [v, r], W -> [w, q], P -> [p] in u v w p q r
    let rows: [&[usize]; 4] = [&[0], &[1, 5], &[2, 4], &[3]];
    let ng: usize = channels.iter().map(StateSpace::n_states).sum();
    let (mut ag, mut bg, mut cg) =
        (Matrix::zeros(ng, ng), Matrix::zeros(ng, 4), Matrix::zeros(6, ng));
    let mut k = 0;
    for (j, (ch, outs)) in channels.iter().zip(rows).enumerate() {
        let n = ch.n_states();
        for i in 0..n {
            for l in 0..n {
                ag[(k + i, k + l)] = ch.a()[(i, l)];
            }
            bg[(k + i, j)] = ch.b()[(i, 0)];
            for (o, &row) in outs.iter().enumerate() {
                cg[(row, k + i)] = ch.c()[(o, i)];
            }
        }
        k += n;
    }
    let parts = turb_vehicles::presets::preset_parts("iris-plus").unwrap().unwrap();
    let open = parts.at(turb_vehicles::Fidelity::QuasiStatic).unwrap();
    let (closed, _) = turb_vehicles::Stabilization::AttitudeHold.apply(&open).unwrap();
    let gusts = closed.gust_system().unwrap();
    let sys = StateSpace::new(ag, bg, cg, Matrix::zeros(6, 4)).unwrap().series(&gusts).unwrap();
    let q = -(sys.b() * sys.b().transpose()) * faer::Scale(std::f64::consts::PI);
    let p = solve_continuous_lyapunov(sys.a(), &q).unwrap();
    let names = closed.output_names();
    AXES.map(|axis| {
        let o = names.iter().position(|m| *m == axis).unwrap();
        let c = sys.c().row(o);
        let n = sys.n_states();
        (0..n).map(|i| (0..n).map(|j| c[i] * p[(i, j)] * c[j]).sum::<f64>()).sum()
    })
}

/// The analytic point-model RMS (the 6 x 6 spectral matrix with the rate filters' cross
/// terms, `H S H^H` on the grid, to the Nyquist frequency) is the Lyapunov RMS of the
/// forming filters in series with the vehicle, for the Dryden model whose filters are exact.
/// The grid's trapezoids and the tail above 50 Hz (where the responses have fallen by orders
/// of magnitude) leave less than 0.3 % in RMS.
#[test]
fn the_analytic_point_rms_is_the_lyapunov_rms_of_the_forming_filters() {
    let keys = "preset = \"iris-plus\"\naltitudes_ft = [5.0, 200.0]\nspan_ft = 2.0\nduration_s = 5.0\nrealizations = 2";
    let text = scenario("dryden", keys);
    let rec = run(&text);
    let s = turb_study::parse(&text, "s.toml").unwrap();
    let turb_study::schema::Source::Theoretical(t) = &s.sources["turb"] else { panic!() };
    for case in &rec.cases {
        let var = lyapunov_variances(t, case.altitude_ft);
        for (axis, v) in AXES.iter().zip(var) {
            let analytic = case.axes[*axis].analytic_rms_point;
            let rel = (analytic - v.sqrt()).abs() / v.sqrt();
            eprintln!(
                "h {} {axis}: analytic {analytic:.6e} lyapunov {:.6e} rel {rel:.1e}",
                case.altitude_ft,
                v.sqrt()
            );
            assert!(
                rel < 3e-3,
                "h {} {axis}: {analytic:e} vs {:e} ({rel:e})",
                case.altitude_ft,
                v.sqrt()
            );
        }
    }
}

/// The simulated RMS of both models against the analytic RMS: `z = (simulated - analytic) /
/// se` with `se` from 16 realizations is Student's t with 15 degrees of freedom; over the 12
/// values (2 altitudes, 3 axes, 2 models) a family-wise false alarm of 1e-3 puts the bound
/// at `t_15(1 - 1e-3 / 24)` = 5.33.
#[test]
fn the_simulated_rms_of_both_models_agrees_with_the_analytic_rms() {
    let keys = "preset = \"nasa-quad\"\naltitudes_ft = [10.0, 300.0]\nduration_s = 150.0\nrealizations = 16";
    let rec = run(&scenario("von-karman", keys));
    for case in &rec.cases {
        for (axis, a) in &case.axes {
            for (model, z) in [("rotors", a.z_rotors), ("point", a.z_point)] {
                eprintln!("h {} {axis} {model}: z = {z:.2}", case.altitude_ft);
                assert!(z.abs() < 5.33, "h {} {axis} {model}: z = {z:.2}", case.altitude_ft);
            }
            assert!(a.simulated_rms_rotors.standard_error > 0.0);
        }
    }
}

/// The same study on one thread and on three gives the same summary, bit for bit.
#[test]
fn the_study_does_not_depend_on_the_thread_count() {
    let keys =
        "preset = \"iris-plus\"\naltitudes_ft = [3.0, 30.0]\nduration_s = 40.0\nrealizations = 3";
    let text = scenario("von-karman", keys);
    let json = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| resolve(&text).unwrap().execute(&mut |_| {}).unwrap().summary.to_json())
    };
    assert_eq!(json(1), json(3));
}

#[test]
fn bad_rotor_field_studies_are_refused_naming_the_key() {
    let base = "preset = \"iris-plus\"\naltitudes_ft = [10.0]\nduration_s = 5.0\nrealizations = 2";
    for (from, to, needle) in [
        ("altitudes_ft = [10.0]", "altitudes_ft = []", "studies.rf.altitudes_ft"),
        ("altitudes_ft = [10.0]", "altitudes_ft = [10.0, -1.0]", "studies.rf.altitudes_ft"),
        ("altitudes_ft = [10.0]", "altitudes_ft = [10.0, 10.0]", "appears twice"),
        ("realizations = 2", "realizations = 1", "studies.rf.realizations"),
        ("preset = \"iris-plus\"", "preset = \"iris-plus-longitudinal\"", "studies.rf.preset"),
        ("preset = \"iris-plus\"", "preset = \"nope\"", "studies.rf.preset"),
        ("duration_s = 5.0", "duration_s = 5.0\nspan_ft = 0.0", "studies.rf.span_ft"),
        ("duration_s = 5.0", "duration_s = 5.0\ncoherence = \"nope\"", "coherence"),
    ] {
        let text = scenario("von-karman", &base.replace(from, to));
        let e = resolve(&text).err().unwrap_or_else(|| panic!("{to} accepted"));
        assert!(e.contains(needle), "{to}: {e}");
    }
    let metres = scenario("von-karman", base)
        .replace("altitude_ft = 20.0", "altitude_m = 6.0")
        .replace("w20_ft_s = 15.0", "w20_m_s = 4.5")
        .replace("airspeed_ft_s = 15.0", "airspeed_m_s = 4.5")
        .replace("span_ft = 2.0", "span_m = 0.6");
    let e = resolve(&metres).unwrap_err();
    assert!(e.contains("studies.rf.source") && e.contains("metres"), "{e}");
}
