//! The `blade-element` study: its hub-sampled RMS (the modal field at the hubs through the
//! per-rotor model) against the `rotor-field` study's analytic per-rotor RMS for the same
//! vehicle, loop and turbulence (an oracle from the Veers field's exact cross-spectra, no
//! simulation), its independence of the thread count, the hover cases' shape, and its
//! refusals.

use std::path::Path;
use turb_study::Plan;
use turb_study::summary::StudyRecord;

fn scenario(studies: &str) -> String {
    format!(
        "[scenario]\nname = \"s\"\ntitle = \"t\"\ndt_s = 0.01\nduration_s = 5.0\nseed = 13\n\n\
         [sources.turb]\nkind = \"theoretical\"\nmodel = \"von-karman\"\naltitude_ft = 50.0\n\
         w20_ft_s = 15.0\nairspeed_ft_s = 15.0\nspan_ft = 17.55\n\n{studies}\n"
    )
}

fn blade_element(keys: &str) -> String {
    format!(
        "[studies.be]\nkind = \"blade-element\"\nsource = \"turb\"\npreset = \"nasa-quad\"\n\
         control_law = \"acah\"\nstations = [0.5, 0.9]\nsweep_velocity_ft_s = 3.0\n{keys}\n"
    )
}

fn resolve(text: &str) -> Result<Plan, String> {
    let s = turb_study::parse(text, "s.toml").map_err(|e| e.to_string())?;
    Plan::resolve(s, Path::new(".")).map_err(|e| e.to_string())
}

/// The hub-sampled frozen field at 15 ft/s is the per-rotor model flown by a field with the
/// isotropic statistics at the hubs: its RMS of p and q must be the analytic per-rotor RMS
/// of `rotor-field` (`H S H^H` of the exact cross-spectra) within the sampling error. Bound:
/// Student's t_11 at a two-sided family-wise 1e-3 over 2 checks
/// (`scipy.stats.t.isf(2.5e-4, 11)` = 4.86).
#[test]
fn the_hub_sampled_field_flies_as_the_analytic_per_rotor_model() {
    let rf = "[studies.rf]\nkind = \"rotor-field\"\nsource = \"turb\"\npreset = \"nasa-quad\"\n\
              level = \"flapping\"\ncontrol_law = \"acah\"\naltitudes_ft = [50.0]\n\
              duration_s = 5.0\nrealizations = 2\n";
    let be = blade_element("airspeeds_ft_s = [15.0]\nduration_s = 40.0\nrealizations = 12");
    let results = resolve(&scenario(&format!("{rf}\n{be}"))).unwrap().execute(&mut |_| {}).unwrap();
    let StudyRecord::RotorField(rf) = &results.summary.studies["rf"] else { panic!() };
    let StudyRecord::BladeElement(be) = &results.summary.studies["be"] else { panic!() };
    let frozen = &be.cases[0].fields["frozen"];
    for axis in ["p", "q"] {
        let analytic = rf.cases[0].axes[axis].analytic_rms_rotors;
        let hub = frozen.axes[axis].rms_hub.unwrap();
        let z = (hub.mean - analytic) / hub.standard_error;
        println!(
            "{axis}: hub-sampled {} +- {}, analytic {analytic}, z {z:+.2}",
            hub.mean, hub.standard_error
        );
        assert!(z.abs() < 4.87, "{axis}: z = {z}");
        // blade-element sampling of the same field: attenuated at 1-10 Hz (the disk average)
        assert!(frozen.axes[axis].attenuated["1_10_hz"], "{axis}");
    }
}

/// In hover the frozen field is constant at the hubs: no hub RMS and no ratio; the blades
/// still see it (a positive RMS); the evolving field moves at both.
#[test]
fn hover_gives_blade_turbulence_from_a_frozen_field_and_none_at_the_hubs() {
    let text =
        scenario(&blade_element("airspeeds_ft_s = [0.0]\nduration_s = 10.0\nrealizations = 2"));
    let results = resolve(&text).unwrap().execute(&mut |_| {}).unwrap();
    let StudyRecord::BladeElement(be) = &results.summary.studies["be"] else { panic!() };
    let (frozen, evolving) = (&be.cases[0].fields["frozen"], &be.cases[0].fields["evolving"]);
    for axis in ["p", "q", "phi", "theta"] {
        assert!(frozen.axes[axis].rms_hub.is_none());
        assert!(frozen.axes[axis].band_ratio_db.values().all(Option::is_none));
        assert!(frozen.axes[axis].rms_blade.mean > 0.0);
        assert!(evolving.axes[axis].rms_hub.as_ref().unwrap().mean > 0.0);
    }
}

#[test]
fn the_study_does_not_depend_on_the_thread_count() {
    let text = scenario(&blade_element(
        "airspeeds_ft_s = [0.0, 15.0]\nduration_s = 4.0\nrealizations = 3",
    ));
    let json = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| resolve(&text).unwrap().execute(&mut |_| {}).unwrap().summary.to_json())
    };
    assert_eq!(json(1), json(3));
}

#[test]
fn bad_blade_element_studies_are_refused_naming_the_key() {
    let base = "airspeeds_ft_s = [15.0]\nduration_s = 6.0\nrealizations = 2";
    for (from, to, needle) in [
        ("airspeeds_ft_s = [15.0]", "airspeeds_ft_s = []", "studies.be.airspeeds_ft_s"),
        ("airspeeds_ft_s = [15.0]", "airspeeds_ft_s = [-1.0]", "studies.be.airspeeds_ft_s"),
        ("airspeeds_ft_s = [15.0]", "airspeeds_ft_s = [0.0, 0.0]", "appears twice"),
        ("realizations = 2", "realizations = 1", "studies.be.realizations"),
        ("duration_s = 6.0", "duration_s = 0.0", "studies.be.duration_s"),
        ("duration_s = 6.0", "duration_s = 6.0\nmodes = 0", "studies.be.modes"),
        ("stations = [0.5, 0.9]", "stations = [0.5, 1.9]", "studies.be.stations"),
        (
            "sweep_velocity_ft_s = 3.0",
            "sweep_velocity_ft_s = 0.0",
            "studies.be.sweep_velocity_ft_s",
        ),
        ("preset = \"nasa-quad\"", "preset = \"iris-plus-longitudinal\"", "studies.be.preset"),
        ("source = \"turb\"", "source = \"nope\"", "studies.be.source"),
    ] {
        let text = scenario(&blade_element(base)).replacen(from, to, 1);
        assert!(text.contains(to), "{to}");
        let e = resolve(&text).err().unwrap_or_else(|| panic!("{to} accepted"));
        assert!(e.contains(needle), "{to}: {e}");
    }
}
