//! The `ceti-ade-fidelity` study: its realization 0 against the scenario's own CETI and ADE
//! simulations (the same record, the same models), its means and standard errors against its
//! per-realization table, the actuator level against the level without actuators, and its
//! refusals.

use std::path::Path;
use turb_study::Plan;
use turb_study::summary::{FidelityRecord, MeanSe, StudyRecord};

const LEVELS: [&str; 3] = ["quasi-static", "flapping-inflow", "full"];
const BT: [&str; 2] = ["columns", "physics"];
const R: usize = 3;
const AXES: [&str; 6] = ["u", "v", "w", "p", "q", "r"];

fn scenario(study: &str) -> String {
    format!(
        "[scenario]\nname = \"s\"\ntitle = \"t\"\ndt_s = 0.01\nduration_s = 60.0\nseed = 7\n\n\
         [sources.ceti]\nkind = \"ceti\"\nmodel = \"uh60\"\nsigma_ft_s = 3.0\nu0_ft_s = 15.0\n\n\
         [sources.ade]\nkind = \"ade\"\nceti = \"ceti\"\nvehicle = \"uh60\"\nbt = \"columns\"\n\n\
         [vehicles.uh60]\npreset = \"uh60\"\n\n\
         [simulations.sim_ceti]\nvehicle = \"uh60\"\nsource = \"ceti\"\n\n\
         [simulations.sim_ade]\nvehicle = \"uh60\"\nsource = \"ade\"\nbt = \"columns\"\n\n\
         [[analysis.compare]]\nreference = \"sim_ceti\"\ntest = \"sim_ade\"\n\n\
         [[analysis.coherence]]\nreference = \"sim_ceti\"\ntest = \"sim_ade\"\n\n\
         [analysis.welch]\nnperseg = 1024\n\n\
         [studies.fid]\nkind = \"ceti-ade-fidelity\"\n{study}\n"
    )
}

fn study_keys(levels: &[&str], bt: &[&str], realizations: usize) -> String {
    let list = |v: &[&str]| v.iter().map(|s| format!("\"{s}\"")).collect::<Vec<_>>().join(", ");
    format!(
        "ceti = \"ceti\"\npreset = \"uh60\"\nlevels = [{}]\nbt = [{}]\nrealizations = {realizations}",
        list(levels),
        list(bt)
    )
}

fn resolve(text: &str) -> Result<Plan, String> {
    let s = turb_study::parse(text, "s.toml").map_err(|e| e.to_string())?;
    Plan::resolve(s, Path::new(".")).map_err(|e| e.to_string())
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn realization_zero_is_the_scenarios_own_simulation_and_the_errors_are_the_tables() {
    let plan = resolve(&scenario(&study_keys(&LEVELS, &BT, R))).unwrap();
    let results = plan.execute(&mut |_| {}).unwrap();
    let StudyRecord::CetiAdeFidelity(rec) = &results.summary.studies["fid"] else { panic!() };
    assert_eq!(rec.level_order, LEVELS);
    assert_eq!((rec.realizations, rec.seed), (R, 7));
    let table = &results.studies["fid"].table;
    let row = |level: usize, bt: usize, r: usize| {
        (0..table.rows())
            .find(|&i| {
                let c = |n: &str| table.column(n).unwrap()[i];
                (c("level"), c("bt"), c("realization")) == (level as f64, bt as f64, r as f64)
            })
            .expect("a row per level, gust matrix and realization")
    };
    assert_eq!(table.rows(), LEVELS.len() * BT.len() * R);
    // realization 0 at quasi-static through the A columns is the scenario's CETI source and
    // its `columns` ADE flying the scenario's (mirror-stabilized, quasi-static) UH-60
    let cmp = &results.summary.compare["sim_ade_vs_sim_ceti"];
    let i = row(0, 0, 0);
    for axis in AXES {
        let c = &cmp[axis];
        let got = |q: &str| table.column(&format!("{q}_{axis}")).unwrap()[i];
        assert!(
            close(got("ceti_rms"), c.reference_rms, 1e-12),
            "{axis}: {} vs {}",
            got("ceti_rms"),
            c.reference_rms
        );
        assert!(close(got("ade_rms"), c.test_rms, 1e-12), "{axis}");
        let coh = results.summary.coherence["sim_ade_vs_sim_ceti"][axis].mean_0p1_10_rad_s;
        assert!(close(got("coherence_0p1_10_rad_s"), coh, 1e-12), "{axis}");
    }
    // the scenario's comparison carries batch-means standard errors of its one record
    let (x, y) = (&results.series["sim_ceti"], &results.series["sim_ade"]);
    let bm = turb_analysis::BatchMeans::new(0.01).check(x.len()).unwrap();
    for axis in AXES {
        let se = cmp[axis].standard_errors.expect("6001 samples make 20 batches");
        let (a, b) = (x.channel(axis).unwrap(), y.channel(axis).unwrap());
        assert_eq!(se.rel_diff, bm.rms_ratio(a, b).unwrap().standard_error, "{axis}");
        assert_eq!(se.test_rms, bm.rms(b).unwrap().standard_error, "{axis}");
        assert_eq!(se.batch_length_s, 3.0, "{axis}");
        let rms_se = results.summary.rms_standard_error["sim_ade"][axis];
        assert_eq!(rms_se, se.test_rms, "{axis}: the series' own RMS error");
        assert!(se.reference_rms > 0.0 && se.rel_diff_correlation_time_s > 0.0, "{axis}");
    }
    means_and_errors_are_those_of_the_table(rec, table);
    // the full level: through B the fit is zero (residual 1); at the actuator outputs it is
    // the fit of the model without servos, exactly
    let (full, inflow) = (&rec.levels["full"], &rec.levels["flapping-inflow"]);
    assert_eq!((full.b_ceti.as_str(), inflow.b_ceti.as_str()), ("actuator-outputs", "inputs"));
    for bt in BT {
        assert_eq!(full.bt[bt].residual_through_inputs, 1.0, "{bt}");
        assert!(close(full.bt[bt].residual, inflow.bt[bt].residual, 1e-12), "{bt}");
        assert_eq!(inflow.bt[bt].residual, inflow.bt[bt].residual_through_inputs, "{bt}");
    }
    assert!(full.states > inflow.states && inflow.states > rec.levels["quasi-static"].states);
    // the frequency-domain ADE minimizes the response metric the static one is judged in
    for (level, lr) in &rec.levels {
        for (bt, br) in &lr.bt {
            let f = &br.frequency_ade;
            // up to round-off where both fits are exact (quasi-static physics Bt, residuals
            // near 1e-10): the frequency problem's condition number there is 2e8, so its
            // round-off floor is about 2e8 eps = 4e-8
            assert!(f.residual <= f.static_residual + 4e-8, "{level} {bt}: {f:?}");
            assert_eq!(f.row_residuals.len(), 6, "{level} {bt}: every output reached");
        }
    }
}

/// Every mean and standard error of the summary recomputed from the per-realization rows.
fn means_and_errors_are_those_of_the_table(rec: &FidelityRecord, table: &turb_output::Table) {
    let col = |name: &str, level: usize, bt: usize| -> Vec<f64> {
        (0..table.rows())
            .filter(|&i| {
                table.column("level").unwrap()[i] == level as f64
                    && table.column("bt").unwrap()[i] == bt as f64
            })
            .map(|i| table.column(name).unwrap()[i])
            .collect()
    };
    let check = |x: &[f64], got: &MeanSe, what: &str| {
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
        assert!(close(got.mean, mean, 1e-12), "{what}: {} vs {mean}", got.mean);
        assert!(close(got.standard_error, (var / n).sqrt(), 1e-9), "{what}");
        assert!(close(got.standard_deviation, var.sqrt(), 1e-9), "{what}");
    };
    for (l, level) in LEVELS.iter().enumerate() {
        let lr = &rec.levels[*level];
        for (b, bt) in BT.iter().enumerate() {
            let br = &lr.bt[*bt];
            for axis in AXES {
                let what = format!("{level} {bt} {axis}");
                let ceti = col(&format!("ceti_rms_{axis}"), l, b);
                let ade = col(&format!("ade_rms_{axis}"), l, b);
                check(&ceti, &lr.ceti_rms[axis], &what);
                // independent realizations differ (a relative difference can be zero in all)
                assert!(lr.ceti_rms[axis].standard_error > 0.0, "{what}");
                check(&ade, &br.ade_rms[axis], &what);
                let rel: Vec<f64> = ade.iter().zip(&ceti).map(|(a, c)| a / c - 1.0).collect();
                check(&rel, &br.rel_diff[axis], &what);
                let coh = col(&format!("coherence_6_12_hz_{axis}"), l, b);
                check(&coh, &br.coherence_6_12_hz[axis], &what);
                check(&col(&format!("gust_rms_{axis}"), l, b), &br.gust_rms[axis], &what);
            }
        }
    }
}

#[test]
fn the_study_does_not_depend_on_the_thread_count() {
    let text = scenario(&study_keys(&["flapping"], &["columns-no-phi-theta"], 2));
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| resolve(&text).unwrap().execute(&mut |_| {}).unwrap())
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one.summary.to_json(), two.summary.to_json());
    assert_eq!(one.studies["fid"].table, two.studies["fid"].table);
}

#[test]
fn bad_studies_are_refused_naming_the_key() {
    let keys = |levels: &str, bt: &str, r: &str, ceti: &str, preset: &str| {
        format!(
            "ceti = \"{ceti}\"\npreset = \"{preset}\"\nlevels = [{levels}]\nbt = [{bt}]\nrealizations = {r}"
        )
    };
    let q = "\"quasi-static\"";
    for (study, needle) in [
        (keys(q, "\"physics\"", "1", "ceti", "uh60"), "realizations': 1 is below 2"),
        (keys(q, "\"physics\"", "5000000", "ceti", "uh60"), "realizations': 5000000 is above"),
        (keys("", "\"physics\"", "2", "ceti", "uh60"), "studies.fid.levels': empty"),
        (keys(q, "", "2", "ceti", "uh60"), "studies.fid.bt': empty"),
        (keys(&format!("{q}, {q}"), "\"physics\"", "2", "ceti", "uh60"), "appears twice"),
        (keys(q, "\"physics\"", "2", "ade", "uh60"), "'ade' is not a CETI source"),
        (keys(q, "\"physics\"", "2", "ceti", "uh61"), "'uh61' is not a preset"),
        (keys("\"hi-fi\"", "\"physics\"", "2", "ceti", "uh60"), "hi-fi"),
        (
            keys(q, "\"physics\"", "2", "ceti", "uh60") + "\ncontrol_law = \"none\"",
            "control_law': 'none'",
        ),
        (keys(q, "\"physics\"", "2", "ceti", "uh60") + "\ncontrol_law = \"pid\"", "pid"),
    ] {
        let e = resolve(&scenario(&study)).err().unwrap_or_else(|| panic!("accepted: {study}"));
        assert!(e.contains(needle), "{study}: {e}");
    }
}

/// The oracle of the mean-square response: the CETI filters (started stationary, as the
/// record is) in series with the closed loop (started at rest), driven by unit-intensity
/// white noise. With `P` the stationary covariance (`A P + P A' + B B' = 0`) and `X` the
/// integrated transient (`A X + X A' + (P0 - P) = 0`, `P0` the start covariance), a record
/// of length T has `E[mean square] = C P C' + C X C' / T` (terms in `exp(A T)` dropped).
fn expected_mean_square(text: &str, duration_s: f64) -> Vec<(String, f64)> {
    use turb_lti_sim::{Matrix, StateSpace, solve_continuous_lyapunov};
    let s = turb_study::parse(text, "s.toml").unwrap();
    let turb_study::schema::Source::Ceti(c) = &s.sources["ceti"] else { panic!() };
    let grid = (s.scenario.dt_s, s.scenario.duration_s);
    let options = turb_study::convert::ceti_options(c, grid);
    let tfs = options.model(c.model).unwrap().transfer_functions().unwrap();
    let parts: Vec<StateSpace> = tfs.iter().map(|tf| tf.to_state_space().unwrap()).collect();
    let nc: usize = parts.iter().map(|p| p.n_states()).sum();
    let (mut a, mut b, mut cm) =
        (Matrix::zeros(nc, nc), Matrix::zeros(nc, 4), Matrix::zeros(4, nc));
    let mut k = 0;
    for (j, p) in parts.iter().enumerate() {
        for i in 0..p.n_states() {
            for l in 0..p.n_states() {
                a[(k + i, k + l)] = p.a()[(i, l)];
            }
            b[(k + i, j)] = p.b()[(i, 0)];
            cm[(j, k + i)] = p.c()[(0, i)];
        }
        k += p.n_states();
    }
    let ceti = StateSpace::new(a, b, cm, Matrix::zeros(4, 4)).unwrap();
    let open = turb_vehicles::presets::preset_at("uh60", turb_vehicles::Fidelity::QuasiStatic)
        .unwrap()
        .unwrap();
    let (closed, _) = turb_vehicles::Stabilization::Mirror.apply(&open).unwrap();
    let sys = without_unobserved_integrators(&ceti.series(closed.system()).unwrap());
    let n = sys.n_states();
    let q = -(sys.b() * sys.b().transpose());
    let p = solve_continuous_lyapunov(sys.a(), &q).unwrap();
    let mut p0 = Matrix::zeros(n, n);
    for i in 0..nc {
        for j in 0..nc {
            p0[(i, j)] = p[(i, j)];
        }
    }
    let x = solve_continuous_lyapunov(sys.a(), &(&p - &p0)).unwrap();
    let names = closed.output_names();
    AXES.iter()
        .map(|axis| {
            let o = names.iter().position(|m| m == axis).unwrap();
            let quad = |m: &Matrix| {
                let row = sys.c().row(o);
                let mut acc = 0.0;
                for i in 0..n {
                    for j in 0..n {
                        acc += row[i] * m[(i, j)] * row[j];
                    }
                }
                acc
            };
            (axis.to_string(), quad(&p) + quad(&x) / duration_s)
        })
        .collect()
}

/// The system without the states nothing reads (a zero column of A and of C: the heading
/// psi of a hover model is a pure integrator the outputs u..r do not see, and its infinite
/// variance would make the Lyapunov equation singular).
fn without_unobserved_integrators(sys: &turb_lti_sim::StateSpace) -> turb_lti_sim::StateSpace {
    use turb_lti_sim::{Matrix, StateSpace};
    let n = sys.n_states();
    let read = |j: usize| {
        (0..n).any(|i| i != j && sys.a()[(i, j)] != 0.0)
            || (0..sys.n_outputs()).any(|i| sys.c()[(i, j)] != 0.0)
    };
    let keep: Vec<usize> = (0..n).filter(|&j| read(j)).collect();
    let m = keep.len();
    let a = Matrix::from_fn(m, m, |i, j| sys.a()[(keep[i], keep[j])]);
    let b = Matrix::from_fn(m, sys.n_inputs(), |i, j| sys.b()[(keep[i], j)]);
    let c = Matrix::from_fn(sys.n_outputs(), m, |i, j| sys.c()[(i, keep[j])]);
    StateSpace::new(a, b, c, sys.d().clone()).unwrap()
}

#[test]
fn the_mean_square_response_agrees_with_the_lyapunov_oracle_within_its_standard_error() {
    // 8 realizations of 600 s at the quasi-static level: the realizations' mean square of
    // each axis against the oracle, judged by its standard error: Student's t with 7 degrees
    // of freedom exceeds 4.5 in magnitude with probability 0.3 % per axis.
    const RZ: usize = 8;
    let text = scenario(&study_keys(&["quasi-static"], &["physics"], RZ))
        .replace("duration_s = 60.0", "duration_s = 600.0")
        .replace("nperseg = 1024", "nperseg = 4096");
    let results = resolve(&text).unwrap().execute(&mut |_| {}).unwrap();
    let table = &results.studies["fid"].table;
    for (axis, expected) in expected_mean_square(&text, 600.0) {
        let ms: Vec<f64> =
            table.column(&format!("ceti_rms_{axis}")).unwrap().iter().map(|r| r * r).collect();
        let mean = ms.iter().sum::<f64>() / RZ as f64;
        let sd = (ms.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (RZ - 1) as f64).sqrt();
        let t = (mean - expected) / (sd / (RZ as f64).sqrt());
        assert!(t.abs() < 4.5, "{axis}: mean square {mean:.5e}, oracle {expected:.5e}, t = {t:.2}");
        eprintln!("{axis}: mean square {mean:.5e} oracle {expected:.5e} t = {t:.2}");
    }
}

#[test]
fn a_one_channel_ceti_drives_its_input_alone_and_only_the_axes_it_reaches_are_judged() {
    // The Iris CETI drives lon; the 9-state Iris+ has M_q != 0, so the physics q_t column is
    // parallel to B's lon column: the ADE is exact (residual 0) and the responses agree. The
    // lateral axes stay at round-off and are left out of the judged quantities.
    let text = "[scenario]\nname = \"s\"\ntitle = \"t\"\ndt_s = 0.01\nduration_s = 60.0\nseed = 9\n\n\
        [sources.ceti]\nkind = \"ceti\"\nmodel = \"iris-plus\"\n\n[analysis.welch]\nnperseg = 1024\n\n\
        [studies.fid]\nkind = \"ceti-ade-fidelity\"\nceti = \"ceti\"\npreset = \"iris-plus\"\n\
        levels = [\"quasi-static\", \"full\"]\nbt = [\"physics\"]\nrealizations = 2\n";
    let results = resolve(text).unwrap().execute(&mut |_| {}).unwrap();
    let StudyRecord::CetiAdeFidelity(rec) = &results.summary.studies["fid"] else { panic!() };
    let qs = &rec.levels["quasi-static"];
    assert_eq!(qs.excited_axes, ["u", "q"]);
    let physics = &qs.bt["physics"];
    assert!(physics.residual < 1e-12, "{}", physics.residual);
    for axis in ["u", "q"] {
        assert!(physics.rel_diff[axis].mean.abs() < 1e-9, "{axis}: {:?}", physics.rel_diff[axis]);
    }
    assert!(!physics.rel_diff.contains_key("v") && !physics.coherence_6_12_hz.contains_key("p"));
    // the frequency-domain ADE judges and fits the reached outputs alone (round-off lateral
    // outputs would otherwise carry weights of 1e9 and more), and it is exact here too
    let f = &physics.frequency_ade;
    assert_eq!(f.row_residuals.keys().collect::<Vec<_>>(), ["q", "u"]);
    assert!(f.residual < 1e-12 && f.static_residual < 1e-12, "{f:?}");
    // the lateral responses are round-off against the longitudinal ones
    assert!(qs.ceti_rms["v"].mean < 1e-9 * qs.ceti_rms["u"].mean);
    // the full model's rotors take RPM commands through delays: through B the fit is zero
    let full = &rec.levels["full"];
    assert_eq!(full.b_ceti, "actuator-outputs");
    assert_eq!(full.bt["physics"].residual_through_inputs, 1.0);
    // the table has coherence columns for the axes excited everywhere only
    let table = &results.studies["fid"].table;
    assert!(table.column("coherence_6_12_hz_q").is_some());
    assert!(table.column("coherence_6_12_hz_r").is_none());
    assert!(table.column("ceti_rms_r").is_some());
}

/// A sensitivity point at the preset's own value is the fidelity study's level, number for
/// number (the same vehicle, the same realizations); the swept servo time constant moves the
/// 8-12 Hz power ratio as its roll-off predicts.
#[test]
fn a_sensitivity_point_at_the_presets_value_is_the_fidelity_level() {
    let fid = study_keys(&["full"], &["physics"], 2);
    let sens = "\n\n[studies.servo]\nkind = \"ceti-ade-sensitivity\"\nceti = \"ceti\"\n\
        preset = \"uh60\"\nlevel = \"full\"\nbt = [\"physics\"]\n\
        parameter = \"servo-time-constant-s\"\nvalues = [0.04, 0.08]\nrealizations = 2\n";
    let results = resolve(&(scenario(&fid) + sens)).unwrap().execute(&mut |_| {}).unwrap();
    let StudyRecord::CetiAdeFidelity(f) = &results.summary.studies["fid"] else { panic!() };
    let StudyRecord::CetiAdeSensitivity(s) = &results.summary.studies["servo"] else { panic!() };
    assert_eq!(
        s.record.level_order,
        ["servo-time-constant-s = 0.04", "servo-time-constant-s = 0.08"]
    );
    assert_eq!(s.record.levels["servo-time-constant-s = 0.04"], f.levels["full"]);
    // doubling tau: the ratio rises by the change of the predicted roll-off. The two models
    // differ only in the servo (the ADE enters after it), so this is close to an identity:
    // 0.004 dB apart when written; 0.1 dB would already be a different cause
    let ratio = |l: &str| s.record.levels[l].bt["physics"].psd_ratio_db["8_12_hz"]["p"].mean;
    let roll = |l: &str| s.record.levels[l].servo_rolloff_db["8_12_hz"]["p"].mean;
    let (a, b) = ("servo-time-constant-s = 0.04", "servo-time-constant-s = 0.08");
    let (rise, predicted) = (ratio(b) - ratio(a), roll(b) - roll(a));
    assert!(rise > 4.0 && (rise - predicted).abs() < 0.1, "{rise} dB against {predicted} dB");
}

/// The inflow apparent mass at Pitt-Peters' 128/(75 pi), written to the last digit, is the
/// preset's own: the point equals the fidelity level number for number.
#[test]
fn an_apparent_mass_point_at_the_presets_value_is_the_fidelity_level() {
    let m11 = 128.0 / (75.0 * std::f64::consts::PI);
    let fid = study_keys(&["full"], &["physics"], 2);
    let sens = format!(
        "\n\n[studies.m11]\nkind = \"ceti-ade-sensitivity\"\nceti = \"ceti\"\n\
         preset = \"uh60\"\nlevel = \"full\"\nbt = [\"physics\"]\n\
         parameter = \"inflow-apparent-mass\"\nvalues = [{m11:?}, 0.8488]\nrealizations = 2\n"
    );
    let results = resolve(&(scenario(&fid) + &sens)).unwrap().execute(&mut |_| {}).unwrap();
    let StudyRecord::CetiAdeFidelity(f) = &results.summary.studies["fid"] else { panic!() };
    let StudyRecord::CetiAdeSensitivity(s) = &results.summary.studies["m11"] else { panic!() };
    let own = format!("inflow-apparent-mass = {m11}");
    assert_eq!(s.record.levels[&own], f.levels["full"]);
    assert_ne!(s.record.levels["inflow-apparent-mass = 0.8488"], f.levels["full"]);
}

#[test]
fn bad_sensitivity_studies_are_refused_naming_the_key() {
    let base = |preset: &str, values: &str, law: &str| {
        format!(
            "{}\n\n[studies.sens]\nkind = \"ceti-ade-sensitivity\"\nceti = \"ceti\"\n\
             preset = \"{preset}\"\nlevel = \"full\"\nbt = [\"physics\"]\n\
             parameter = \"lock-number-scale\"\nvalues = [{values}]\nrealizations = 2\n{law}",
            scenario(&study_keys(&["quasi-static"], &["physics"], 2))
        )
    };
    for (text, needle) in [
        (base("uh60", "", ""), "studies.sens.values': empty"),
        (base("uh60", "1.0, 0.0", ""), "item 1 must be finite and > 0, got 0"),
        (base("uh60", "1.0, 1.0", ""), "1 appears twice"),
        (base("iris-plus-longitudinal", "1.0", ""), "not a preset with hover parts"),
        (base("uh60", "1.0", "control_law = \"none\"\n"), "control_law': 'none'"),
    ] {
        let e = resolve(&text).err().unwrap_or_else(|| panic!("accepted: {text}"));
        assert!(e.contains(needle), "{needle}: {e}");
    }
}

/// The extraction study is the library's extraction of the same vehicle in the source's
/// spectra (two-sided: pi times the one-sided temporal PSD): the fitted lon CETI equals a
/// direct call, and the fitted CETI drives the outputs nearer the turbulence's power than
/// the published one, by the record's own distances.
#[test]
fn the_extraction_study_is_the_librarys_extraction() {
    use turb_ade::{FrequencyAdeOptions, extract_control_spectra};
    use turb_names::Params;
    use turb_spectra::{LengthUnit, Model, Specification, Spectra, TurbulenceParams};
    let study = "\n\n[sources.vk]\nkind = \"theoretical\"\nmodel = \"von-karman\"\n\
        spec = \"mil-f-8785c\"\nmethod = \"zoh\"\naltitude_ft = 20.0\nw20_ft_s = 15.0\n\
        airspeed_ft_s = 15.0\nspan_ft = 26.0\n\n[studies.ex]\nkind = \"ceti-extraction\"\n\
        source = \"vk\"\nceti = \"ceti\"\npreset = \"uh60\"\nlevels = [\"quasi-static\"]\n\
        band_rad_s = [0.1, 10.0]\nrealizations = 2\n";
    let text = scenario(&study_keys(&["quasi-static"], &["physics"], 2)) + study;
    let results = resolve(&text).unwrap().execute(&mut |_| {}).unwrap();
    let StudyRecord::CetiExtraction(rec) = &results.summary.studies["ex"] else { panic!() };
    let level = &rec.levels["quasi-static"];
    // the same extraction by hand
    let (_, v) = turb_vehicles::stabilize_mirror(&turb_vehicles::presets::uh60().unwrap()).unwrap();
    let params = TurbulenceParams::low_altitude(
        Specification::MilF8785C,
        20.0,
        15.0,
        26.0,
        LengthUnit::Feet,
    )
    .unwrap();
    let sp = Spectra::new(Model::VonKarman, params);
    let gust = |w: f64| {
        turb_filters::fft::shaping(&sp, 15.0, turb_filters::RateSigns::default(), w)
            .unwrap()
            .to_vec()
    };
    let band = FrequencyAdeOptions::default().check().unwrap();
    let spectra = extract_control_spectra(&v, &gust, &band).unwrap();
    let lon = v.input_index("lon").unwrap();
    let (lo, hi) = (0.1 / (2.0 * std::f64::consts::PI), 10.0 / (2.0 * std::f64::consts::PI));
    let fit = turb_ceti::fit_first_order(&spectra.one_sided_per_hz(lon), lo, hi).unwrap();
    let recorded = &level.channels["lon"];
    assert_eq!(recorded.form, "first-order");
    assert!((recorded.gain / fit.gain - 1.0).abs() < 1e-12, "{} vs {}", recorded.gain, fit.gain);
    assert!((recorded.poles_rad_s[0] / fit.break_rad_s - 1.0).abs() < 1e-12);
    for (out, r) in &level.extracted_power_ratio_db {
        let published = level.published_power_ratio_db[out];
        assert!(r.abs() < published.abs(), "{out}: extracted {r} dB, published {published} dB");
    }
}

#[test]
fn bad_extraction_studies_are_refused_naming_the_key() {
    let base = |source: &str, band: &str| {
        format!(
            "{}\n\n[studies.ex]\nkind = \"ceti-extraction\"\nsource = \"{source}\"\n\
             ceti = \"ceti\"\npreset = \"uh60\"\nlevels = [\"quasi-static\"]\nband_rad_s = [{band}]\n\
             realizations = 2\n",
            scenario(&study_keys(&["quasi-static"], &["physics"], 2))
        )
    };
    for (text, needle) in [
        (base("ceti", "0.1, 10.0"), "studies.ex.source': 'ceti' is not a theoretical source"),
        (base("ade", "0.1, 10.0"), "is not a theoretical source"),
    ] {
        let e = resolve(&text).err().unwrap_or_else(|| panic!("accepted: {text}"));
        assert!(e.contains(needle), "{needle}: {e}");
    }
    let with_vk = |band: &str| {
        base("vk", band).replace(
            "[studies.ex]",
            "[sources.vk]\nkind = \"theoretical\"\nmodel = \"von-karman\"\nspec = \"mil-f-8785c\"\n\
             method = \"zoh\"\naltitude_ft = 20.0\nw20_ft_s = 15.0\nairspeed_ft_s = 15.0\n\
             span_ft = 26.0\n\n[studies.ex]",
        )
    };
    for band in ["0.0, 10.0", "5.0, 1.0", "0.1, inf"] {
        let e = resolve(&with_vk(band)).err().unwrap_or_else(|| panic!("accepted {band}"));
        assert!(e.contains("studies.ex.band_rad_s"), "{band}: {e}");
    }
    // the flown check's realizations: two at least (a standard error), a million at most
    for (count, needle) in [("1", "1 is below 2"), ("0", "0 is below 2"), ("1000001", "above")] {
        let text = with_vk("0.1, 10.0")
            .replace("realizations = 2\n", &format!("realizations = {count}\n"));
        let e = resolve(&text).err().unwrap_or_else(|| panic!("accepted {count}"));
        assert!(e.contains("studies.ex.realizations") && e.contains(needle), "{count}: {e}");
    }
    // a fidelity study's extracted CETI needs a theoretical source's turbulence
    for (from, needle) in [("ceti", "'ceti' is not a theoretical source"), ("nope", "'nope'")] {
        let text = scenario(&format!(
            "{}\nextracted_from = \"{from}\"",
            study_keys(&["quasi-static"], &["physics"], 2)
        ));
        let e = resolve(&text).err().unwrap_or_else(|| panic!("accepted {from}"));
        assert!(e.contains("studies.fid.extracted_from") && e.contains(needle), "{from}: {e}");
    }
}
