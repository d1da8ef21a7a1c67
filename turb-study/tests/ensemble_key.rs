//! The `realizations` key of a theoretical source: the ensemble record against the scalar
//! generator's records, and its refusals.

use std::path::Path;
use turb_study::Plan;
use turb_study::schema::Source;
use turb_study::summary::SourceRecord;

fn scenario(extra: &str) -> String {
    format!(
        "[scenario]\nname = \"s\"\ntitle = \"t\"\ndt_s = 0.05\nduration_s = 200.0\nseed = 4\n\n\
         [sources.gust]\nkind = \"theoretical\"\nmodel = \"dryden\"\n\
         altitude_ft = 20.0\nw20_ft_s = 15.0\nairspeed_ft_s = 15.0\nspan_ft = 26.0\n{extra}\n\n\
         [analysis.welch]\nnperseg = 256\n"
    )
}

fn resolve(text: &str) -> Result<Plan, String> {
    let s = turb_study::parse(text, "s.toml").map_err(|e| e.to_string())?;
    Plan::resolve(s, Path::new(".")).map_err(|e| e.to_string())
}

#[test]
fn the_ensemble_record_equals_the_scalar_records() {
    let text = scenario("method = \"exact\"\nrealizations = 6");
    let plan = resolve(&text).unwrap();
    let results = plan.execute(&mut |_| {}).unwrap();
    let SourceRecord::Theoretical(rec) = &results.summary.sources["gust"] else { panic!() };
    let e = rec.ensemble.as_ref().expect("an ensemble record");
    assert_eq!((e.realizations, e.samples), (6, results.summary.samples));
    // the oracle: the scalar generator's records 0..6, their mean squares averaged
    let s = turb_study::parse(&text, "s.toml").unwrap();
    let Source::Theoretical(t) = &s.sources["gust"] else { panic!() };
    let cfg = turb_study::convert::gust_config(t, t.method, 0.05, s.noise_of("gust")).unwrap();
    let n = e.samples;
    let records: Vec<_> = (0..6).map(|r| cfg.generate(n, r).unwrap()).collect();
    let predicted = cfg.predicted_variance(n).unwrap();
    for (c, comp) in e.components.iter().enumerate() {
        let ms: Vec<f64> = records
            .iter()
            .map(|g| g.samples.iter().map(|s| s[c] * s[c]).sum::<f64>() / n as f64)
            .collect();
        let mean_ms = ms.iter().sum::<f64>() / 6.0;
        let sd = (ms.iter().map(|v| (v - mean_ms).powi(2)).sum::<f64>() / 5.0).sqrt();
        let rms = mean_ms.sqrt();
        assert!((comp.rms / rms - 1.0).abs() < 1e-12, "{}: {} vs {rms}", comp.name, comp.rms);
        let se = sd / 6f64.sqrt() / (2.0 * rms);
        assert!((comp.rms_standard_error / se - 1.0).abs() < 1e-9, "{}", comp.name);
        assert_eq!(comp.predicted_rms, predicted[c].sqrt());
        let z = (rms - predicted[c].sqrt()) / se;
        let got = comp.rms_z.expect("a z value");
        assert!((got - z).abs() < 1e-8 * z.abs().max(1.0), "{}: z {got} vs {z}", comp.name);
    }
    assert_eq!(e.components[0].unit, "ft/s");
    assert_eq!(e.components[5].name, "r");
    // realization 0 of the ensemble is the series written
    let u = results.series["gust"].channel("u").unwrap();
    assert_eq!(u, records[0].component(0).as_slice());
    // and without the key there is no record (summary.json unchanged for old scenarios)
    let plain = resolve(&scenario("method = \"exact\"")).unwrap().execute(&mut |_| {}).unwrap();
    let SourceRecord::Theoretical(rec) = &plain.summary.sources["gust"] else { panic!() };
    assert!(rec.ensemble.is_none());
    assert!(!serde_json::to_string(&plain.summary).unwrap().contains("ensemble"));
}

#[test]
fn bad_realizations_are_refused_naming_the_key() {
    for (extra, needle) in [
        ("realizations = 1", "a standard error needs two"),
        ("realizations = 0", "a standard error needs two"),
        ("realizations = 5000000", "between 2 and"),
        ("method = \"fft\"\nrealizations = 4", "needs a state-space method"),
        ("method = \"sinusoids\"\nrealizations = 4", "needs a state-space method"),
    ] {
        let e = resolve(&scenario(extra)).err().unwrap_or_else(|| panic!("{extra} accepted"));
        assert!(e.contains("sources.gust.realizations"), "{extra}: {e}");
        assert!(e.contains(needle), "{extra}: {e}");
    }
}
