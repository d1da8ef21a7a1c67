//! The `noise` key of a CETI source: the record is turb-ceti's for that convention, and the
//! predicted RMS scales with sqrt(dt) for unit-variance samples.

use std::path::Path;
use turb_study::Plan;
use turb_study::summary::{CetiRecord, SourceRecord};

#[test]
fn unit_variance_samples_scale_the_ceti_by_the_root_of_the_step() {
    let text = "[scenario]\nname = \"s\"\ntitle = \"t\"\ndt_s = 0.01\nduration_s = 20.0\nseed = 5\n\n\
        [sources.a]\nkind = \"ceti\"\nmodel = \"uh60\"\nsigma_ft_s = 3.0\nu0_ft_s = 15.0\n\n\
        [sources.b]\nkind = \"ceti\"\nmodel = \"uh60\"\nsigma_ft_s = 3.0\nu0_ft_s = 15.0\n\
        noise = \"unit-variance-samples\"\n\n[analysis.welch]\nnperseg = 256\n";
    let s = turb_study::parse(text, "s.toml").unwrap();
    let results = Plan::resolve(s.clone(), Path::new(".")).unwrap().execute(&mut |_| {}).unwrap();
    let turb_study::schema::Source::Ceti(c) = &s.sources["b"] else { panic!() };
    let grid = (s.scenario.dt_s, s.scenario.duration_s);
    let options = turb_study::convert::ceti_options(c, grid);
    let tfs = options.model(c.model).unwrap().transfer_functions().unwrap();
    let n = results.summary.samples;
    let channels = turb_ceti::UH60_CHANNELS.map(|c| (c, "in"));
    let oracle = turb_ceti::record(
        &tfs,
        &channels,
        0.01,
        n,
        (s.noise_of("b"), 0),
        turb_ceti::NoiseConvention::UnitVarianceSamples,
    )
    .unwrap();
    assert_eq!(results.series["b"], oracle);
    assert_ne!(results.series["a"], oracle);
    let rec = |k: &str| match &results.summary.sources[k] {
        SourceRecord::Ceti(CetiRecord::Uh60 {
            cyclic_rms_closed_form_in,
            cyclic_rms_predicted_in,
            noise,
            ..
        }) => (*cyclic_rms_closed_form_in, *cyclic_rms_predicted_in, noise.clone()),
        _ => panic!(),
    };
    let (closed, predicted_a, noise_a) = rec("a");
    let (_, predicted_b, noise_b) = rec("b");
    assert_eq!((noise_a.as_str(), noise_b.as_str()), ("unit-intensity", "unit-variance-samples"));
    // unit intensity: the discrete record has the continuous variance exactly
    assert!((predicted_a / closed - 1.0).abs() < 1e-10);
    // ZOH-held unit-variance samples: intensity dt, up to O((a dt)^2) (a = 2 U0 / L)
    let a_dt = 2.0 * 15.0 / 26.83 * 0.01;
    assert!((predicted_b / (closed * 0.1) - 1.0).abs() < a_dt * a_dt, "{predicted_b} vs {closed}");
}
