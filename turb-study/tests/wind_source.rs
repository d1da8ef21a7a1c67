//! The `wind` source kind: its series are the environment's record along the interpolated
//! trajectory (the library as the oracle), its conditions series follow the specification,
//! and its refusals name the key.

use std::path::Path;
use turb_spectra::{LengthUnit, Model, TurbulenceSpec};
use turb_study::Plan;
use turb_study::summary::SourceRecord;
use turb_wind::{AngleUnit, Shear, Trajectory, WindConfig};

const TRAJECTORY: &str = "time,height,airspeed,phi,theta,psi\n\
                          0,10,20,0,0,0\n20,400,80,0,-5,0\n40,1200,150,20,3,90\n";

fn scenario(source_extra: &str, extra: &str) -> String {
    format!(
        "[scenario]\nname = \"s\"\ntitle = \"t\"\ndt_s = 0.05\nduration_s = 40.0\nseed = 7\n\n\
         [sources.wind]\nkind = \"wind\"\ntrajectory = \"path.csv\"\nangles = \"deg\"\n\
         model = \"dryden\"\nw20_ft_s = 20.0\nspan_ft = 26.0\nshear = \"log\"\n\
         wind_from_deg = 250.0\n{source_extra}\n\n[analysis.welch]\nnperseg = 128\n{extra}\n"
    )
}

fn resolve(dir: &Path, text: &str) -> Result<Plan, String> {
    std::fs::write(dir.join("path.csv"), TRAJECTORY).unwrap();
    let s = turb_study::parse(text, "s.toml").map_err(|e| e.to_string())?;
    Plan::resolve(s, dir).map_err(|e| e.to_string())
}

#[test]
fn the_series_is_the_environment_record_along_the_trajectory() {
    let dir = tempfile::tempdir().unwrap();
    let plan = resolve(dir.path(), &scenario("", "")).unwrap();
    let results = plan.execute(&mut |_| {}).unwrap();
    // the oracle: the library, driven by hand
    let t = TurbulenceSpec { w20: Some(20.0), span: 26.0, ..Default::default() };
    let mut cfg = WindConfig::new(Model::Dryden, t, 0.05);
    cfg.noise = turb_wind::NoiseSource::new(7, &turb_study::noise::stream_name("wind"));
    cfg.shear = Shear::CATEGORY_C;
    cfg.wind_from_deg = 250.0;
    let c: [Vec<f64>; 6] = [
        vec![0.0, 20.0, 40.0],
        vec![10.0, 400.0, 1200.0],
        vec![20.0, 80.0, 150.0],
        vec![0.0, 0.0, 20.0],
        vec![0.0, -5.0, 3.0],
        vec![0.0, 0.0, 90.0],
    ];
    let cols = [&c[0][..], &c[1][..], &c[2][..], &c[3][..], &c[4][..], &c[5][..]];
    let path = Trajectory::from_columns(cols, LengthUnit::Feet, AngleUnit::Deg).unwrap();
    let states = path.resample(0.05, 801).unwrap();
    let record = cfg.check().unwrap().record(0, &states).unwrap();
    let wind = &results.series["wind"];
    let cond = &results.conditions["wind_conditions"];
    assert_eq!(wind.len(), 801);
    for (k, w) in record.iter().enumerate() {
        for (i, ch) in ["u", "v", "w"].iter().enumerate() {
            assert_eq!(wind.channel(ch).unwrap()[k], w.body_ft_s[i]);
        }
        for (i, ch) in ["p", "q", "r"].iter().enumerate() {
            assert_eq!(wind.channel(ch).unwrap()[k], w.rates_rad_s[i]);
        }
        assert_eq!(cond.channel("height").unwrap()[k], states[k].height_ft);
        assert_eq!(cond.channel("sigma_w").unwrap()[k], w.sigma_ft_s[2]);
        assert_eq!(cond.channel("length_u").unwrap()[k], w.length_ft[0]);
        let norm = w.turbulence[2] / w.sigma_ft_s[2];
        assert_eq!(cond.channel("w_g_normalized").unwrap()[k], norm);
    }
    // below 1000 ft L_w = h and sigma_w = 0.1 W20 (MIL-F-8785C low altitude)
    let k = 200; // t = 10 s, h = 205 ft
    assert!((cond.channel("length_w").unwrap()[k] - 205.0).abs() < 1e-9);
    assert!((cond.channel("sigma_w").unwrap()[k] - 2.0).abs() < 1e-12);
    let SourceRecord::Wind(rec) = &results.summary.sources["wind"] else { panic!() };
    assert_eq!((rec.trajectory_rows, rec.floored_samples), (3, 0));
    assert_eq!(rec.height_range_ft, [10.0, 1200.0]);
    // written: the series with its PSD, and the conditions alone
    let out = dir.path().join("out");
    results.write(&turb_output::Destination::plain(&out)).unwrap();
    for f in ["wind.csv", "wind_psd.csv", "wind_conditions.csv"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    assert!(!out.join("wind_conditions_psd.csv").exists());
}

#[test]
fn refusals_name_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let e = resolve(dir.path(), &scenario("trajectory_units = \"yards\"", "")).unwrap_err();
    assert!(e.contains("yards"), "{e}");
    let text = scenario("", "").replace("path.csv", "missing.csv");
    let e = resolve(dir.path(), &text).unwrap_err();
    assert!(e.contains("sources.wind.trajectory") && e.contains("missing.csv"), "{e}");
    let e = resolve(dir.path(), &scenario("method = \"fft\"", "")).unwrap_err();
    assert!(e.contains("sources.wind") && e.contains("method"), "{e}");
    let power = scenario("shear_exponent = -1.0", "").replace("\"log\"", "\"power\"");
    let e = resolve(dir.path(), &power).unwrap_err();
    assert!(e.contains("sources.wind") && e.contains("shear_exponent"), "{e}");
    let e = resolve(dir.path(), &scenario("shear_exponent = nan", "")).unwrap_err();
    assert!(e.contains("sources.wind") && e.contains("shear_exponent") && e.contains("NaN"), "{e}");
    let psd = "[figures.f]\nkind = \"psd\"\nseries = [\"wind_conditions\"]\ntitle = \"x\"\n";
    let e = resolve(dir.path(), &scenario("", psd)).unwrap_err();
    assert!(e.contains("figures.f.series") && e.contains("time"), "{e}");
    // a record longer than the trajectory: an error at the run, naming the source
    let long = scenario("", "").replace("duration_s = 40.0", "duration_s = 41.0");
    let plan = resolve(dir.path(), &long).unwrap();
    let e = plan.execute(&mut |_| {}).unwrap_err().to_string();
    assert!(e.contains("sources.wind") && e.contains("trajectory duration"), "{e}");
}
