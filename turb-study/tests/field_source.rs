//! The `field` source kind: its record is the library's field at the vehicle's hubs (the
//! source's own noise stream), a simulation of that vehicle flies it through the per-rotor
//! inputs, and bad sources and simulations are refused naming the key.

use std::path::Path;
use turb_lti_sim::{Interpolation, NoiseSource, lsim};
use turb_study::Plan;
use turb_study::summary::SourceRecord;

fn scenario(extra: &str) -> String {
    format!(
        "[scenario]\nname = \"s\"\ntitle = \"t\"\ndt_s = 0.01\nduration_s = 60.0\nseed = 5\n\n\
         [sources.vk]\nkind = \"theoretical\"\nmodel = \"von-karman\"\naltitude_ft = 30.0\n\
         w20_ft_s = 15.0\nairspeed_ft_s = 15.0\nspan_ft = 17.55\n\n\
         [sources.field]\nkind = \"field\"\nturbulence = \"vk\"\nvehicle = \"quad\"\n\n\
         [vehicles.quad]\npreset = \"nasa-quad\"\nfidelity = \"flapping\"\nstabilize = \"acah\"\n\n\
         [simulations.sim_field]\nvehicle = \"quad\"\nsource = \"field\"\n\n\
         [simulations.sim_point]\nvehicle = \"quad\"\nsource = \"vk\"\n{extra}\n"
    )
}

fn resolve(text: &str) -> Result<Plan, String> {
    let s = turb_study::parse(text, "s.toml").map_err(|e| e.to_string())?;
    Plan::resolve(s, Path::new(".")).map_err(|e| e.to_string())
}

/// The series is realization 0 of the field the library makes at the preset's hubs from the
/// source's stream `sources.field`, bit for bit; the simulation is `lsim` of the per-rotor
/// system of the closed loop on it (to round-off of the same arithmetic).
#[test]
fn the_field_source_is_the_librarys_field_and_flies_the_per_rotor_inputs() {
    let text = scenario("");
    let results = resolve(&text).unwrap().execute(&mut |_| {}).unwrap();
    let series = &results.series["field"];
    let names: Vec<String> =
        (1..=4).flat_map(|i| ["u", "v", "w"].map(|c| format!("{c}_rotor{i}"))).collect();
    assert_eq!(series.names(), names.as_slice());
    assert!(series.units().iter().all(|u| u == "ft/s"));

    // the library's field at the same hubs
    let parts = turb_vehicles::presets::preset_parts("nasa-quad").unwrap().unwrap();
    let gusts = parts.rotor_gusts(turb_vehicles::Fidelity::Flapping).unwrap();
    let points: Vec<turb_field::Point> = gusts
        .hubs()
        .iter()
        .map(|h| turb_field::Point::new(h.label.clone(), h.position_ft))
        .collect();
    let s = turb_study::parse(&text, "s.toml").unwrap();
    let turb_study::schema::Source::Theoretical(t) = &s.sources["vk"] else { panic!() };
    let turbulence = turb_study::convert::turbulence(t).unwrap();
    let field = turb_field::ValidField::new(
        turbulence,
        turb_field::Points::new(points).unwrap(),
        (0.01, series.len()),
        NoiseSource::new(5, "sources.field"),
        &turb_field::FieldSettings::default(),
    )
    .unwrap();
    let record = field.record(0).unwrap();
    for (c, name) in names.iter().enumerate() {
        assert_eq!(
            series.channel(name).unwrap(),
            record.channel(c / 3, c % 3).as_slice(),
            "{name}"
        );
    }
    let SourceRecord::Field(info) = &results.summary.sources["field"] else { panic!() };
    assert_eq!((info.layout.as_str(), info.points.len()), ("per-component", 4));

    // the simulation: the closed loop's per-rotor system on the record
    let open = parts.at(turb_vehicles::Fidelity::Flapping).unwrap();
    let (closed, _) = turb_vehicles::Stabilization::AttitudeHold.apply(&open).unwrap();
    let sys = gusts.gust_system(&closed).unwrap();
    let time: Vec<f64> = (0..series.len()).map(|k| k as f64 * 0.01).collect();
    let expected = lsim(&sys, &record.values, &time, None, Interpolation::Foh).unwrap();
    let flown = &results.series["sim_field"];
    let p = expected.n_outputs;
    for (o, name) in closed.output_names().iter().enumerate() {
        let got = flown.channel(name).unwrap();
        let scale = got.iter().fold(0.0_f64, |m, y| m.max(y.abs()));
        for (k, y) in got.iter().enumerate() {
            let want = expected.outputs[k * p + o];
            assert!((y - want).abs() <= 1e-12 * scale, "{name} at {k}: {y} vs {want}");
        }
    }
    // the point model flown beside it draws the theoretical source's own noise
    assert_ne!(results.series["sim_point"].channel("p").unwrap(), flown.channel("p").unwrap());
}

#[test]
fn bad_field_sources_and_simulations_are_refused_naming_the_key() {
    let text = scenario("");
    for (from, to, needle) in [
        ("turbulence = \"vk\"", "turbulence = \"field\"", "sources.field.turbulence"),
        (
            "turbulence = \"vk\"\nvehicle = \"quad\"",
            "turbulence = \"vk\"\nvehicle = \"nope\"",
            "sources.field.vehicle",
        ),
        ("preset = \"nasa-quad\"", "preset = \"iris-plus-longitudinal\"", "sources.field.vehicle"),
        (
            "vehicle = \"quad\"\n\n[vehicles",
            "vehicle = \"quad\"\nblock_s = 0.01\n\n[vehicles",
            "block",
        ),
        (
            "vehicle = \"quad\"\n\n[vehicles",
            "vehicle = \"quad\"\ndecay = -1.0\n\n[vehicles",
            "decay",
        ),
    ] {
        assert!(text.contains(from), "{from}");
        let e =
            resolve(&text.replacen(from, to, 1)).err().unwrap_or_else(|| panic!("{to} accepted"));
        assert!(e.contains(needle), "{to}: {e}");
    }
    let other = scenario(
        "\n[vehicles.quad2]\npreset = \"nasa-quad\"\nstabilize = \"acah\"\n\n\
         [simulations.sim_other]\nvehicle = \"quad2\"\nsource = \"field\"\n",
    );
    let e = resolve(&other).unwrap_err();
    assert!(e.contains("simulations.sim_other.vehicle"), "{e}");
    let bt = text.replace("source = \"field\"\n", "source = \"field\"\nbt = \"columns\"\n");
    let e = resolve(&bt).unwrap_err();
    assert!(e.contains("simulations.sim_field.bt"), "{e}");
    let metres = text
        .replace("altitude_ft = 30.0", "altitude_m = 9.0")
        .replace("w20_ft_s = 15.0", "w20_m_s = 4.5")
        .replace("airspeed_ft_s = 15.0", "airspeed_m_s = 4.5")
        .replace("span_ft = 17.55", "span_m = 5.3");
    let e = resolve(&metres).unwrap_err();
    assert!(e.contains("sources.field.turbulence"), "{e}");
}

/// With `stations` the source is the blade-element sampling of the modal field: its series is
/// what `BladeElement` gives from the library's modal field at the same stations and stream,
/// bit for bit, its channels the hubs' `u v w` and the disks' `p q r`; the simulation is
/// `lsim` of the blade-element system of the closed loop on it.
#[test]
fn a_field_source_with_stations_is_the_blade_element_sampling_and_flies_it() {
    let keys = "vehicle = \"quad\"\nstations = [0.5, 0.9]\nmodes = 32\nsweep_velocity_ft_s = 2.0";
    let text = scenario("")
        .replacen("vehicle = \"quad\"", keys, 1)
        .replace("duration_s = 60.0", "duration_s = 5.0");
    let results = resolve(&text).unwrap().execute(&mut |_| {}).unwrap();
    let series = &results.series["field"];
    let parts = turb_vehicles::presets::preset_parts("nasa-quad").unwrap().unwrap();
    let gusts = parts.rotor_gusts(turb_vehicles::Fidelity::Flapping).unwrap();
    let mut be = turb_study::blade_element::BladeElement::new(&gusts, &[0.5, 0.9]).unwrap();
    let names: Vec<String> = be.inputs().into_iter().map(|(n, _)| n).collect();
    assert_eq!(series.names(), names.as_slice());
    assert_eq!(&names[12..15], ["p_rotor1", "q_rotor1", "r_rotor1"]);
    // the library's modal field: the hubs and the blade stations checked, the source's stream
    let s = turb_study::parse(&text, "s.toml").unwrap();
    let turb_study::schema::Source::Theoretical(t) = &s.sources["vk"] else { panic!() };
    let turbulence = turb_study::convert::turbulence(t).unwrap();
    let hubs: Vec<turb_field::Point> = gusts
        .hubs()
        .iter()
        .map(|h| turb_field::Point::new(h.label.clone(), h.position_ft))
        .collect();
    let mut stations = turb_field::Station::fixed(hubs).unwrap();
    stations.extend(be.stations());
    let settings = turb_field::ModalSettings { modes: 32, sweep: 2.0 };
    let n = series.len();
    let noise = NoiseSource::new(5, "sources.field");
    let field =
        turb_field::ValidModalField::new(turbulence, stations, (0.01, n), noise, settings).unwrap();
    let mut stream = field.stream(0).unwrap();
    let v = field.airspeed();
    let mut expected = vec![0.0; n * be.width()];
    for (k, row) in expected.chunks_mut(be.width()).enumerate() {
        let time = k as f64 * 0.01;
        let air = |x: [f64; 3], t: f64, wanted: [bool; 3]| {
            stream.components([x[0] + v * t, x[1], x[2]], t, wanted)
        };
        be.sample(time, air, row).unwrap();
    }
    for (c, name) in names.iter().enumerate() {
        let want: Vec<f64> = expected.iter().skip(c).step_by(names.len()).copied().collect();
        assert_eq!(series.channel(name).unwrap(), want.as_slice(), "{name}");
    }
    let SourceRecord::Field(info) = &results.summary.sources["field"] else { panic!() };
    assert_eq!(
        (info.synthesis.as_str(), info.modes, info.stations.as_deref()),
        ("modes", Some(32), Some(&[0.5, 0.9][..]))
    );
    // the simulation: the blade-element system of the closed loop on the record
    let open = parts.at(turb_vehicles::Fidelity::Flapping).unwrap();
    let (closed, _) = turb_vehicles::Stabilization::AttitudeHold.apply(&open).unwrap();
    let sys = gusts.blade_element_system(&closed).unwrap();
    let time: Vec<f64> = (0..n).map(|k| k as f64 * 0.01).collect();
    let want = lsim(&sys, &expected, &time, None, Interpolation::Foh).unwrap();
    let flown = &results.series["sim_field"];
    let p = want.n_outputs;
    for (o, name) in closed.output_names().iter().enumerate() {
        let got = flown.channel(name).unwrap();
        let scale = got.iter().fold(0.0_f64, |m, y| m.max(y.abs()));
        assert!(scale > 0.0, "{name} does not respond");
        for (k, y) in got.iter().enumerate() {
            let w = want.outputs[k * p + o];
            assert!((y - w).abs() <= 1e-12 * scale, "{name} at {k}: {y} vs {w}");
        }
    }
}

#[test]
fn bad_modal_field_sources_are_refused_naming_the_key() {
    let text = scenario("");
    let at = "vehicle = \"quad\"\n\n[vehicles";
    for (keys, needle) in [
        ("stations = [0.5, 1.5]", "sources.field.stations"),
        ("stations = [0.5]\ncoherence = \"iec\"", "sources.field.coherence"),
        ("modes = 16\nblock_s = 10.0", "sources.field.block_s"),
        ("modes = 0", "modes must be between 1 and"),
        ("sweep_velocity_ft_s = -1.0", "sweep_velocity must be finite and >= 0"),
    ] {
        let bad = text.replacen(at, &format!("vehicle = \"quad\"\n{keys}\n\n[vehicles"), 1);
        let e = resolve(&bad).err().unwrap_or_else(|| panic!("{keys} accepted"));
        assert!(e.contains(needle), "{keys}: {e}");
    }
}
