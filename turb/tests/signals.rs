//! Every producer of signals gives what its time-major counterpart gives, bit for bit, with
//! names and units; consumers read channels by name and check units.

use turb::prelude::*;

fn table2(units: LengthUnit) -> TurbulenceParams {
    let k = units.from_feet(1.0);
    TurbulenceSpec {
        altitude: Some(20.0 * k),
        w20: Some(15.0 * k),
        span: 4.0 * 26.83 * k,
        units,
        ..Default::default()
    }
    .params(Model::VonKarman)
    .unwrap()
}

fn config(units: LengthUnit) -> turb::filters::ValidGustConfig {
    let v = 15.0 * units.from_feet(1.0);
    GustConfig::new(Model::VonKarman, table2(units), v, 0.02)
        .method(Method::Exact)
        .seed(7)
        .check()
        .unwrap()
}

#[test]
fn a_gust_record_is_the_generated_series_by_name_and_unit() {
    let cfg = config(LengthUnit::Feet);
    let s = cfg.record(2000, 3).unwrap();
    let g = cfg.generate(2000, 3).unwrap();
    for (j, name) in ["u", "v", "w", "p", "q", "r"].iter().enumerate() {
        assert_eq!(s.channel(name).unwrap(), g.component(j).as_slice());
    }
    assert_eq!(s.unit("u").unwrap(), "ft/s");
    assert_eq!(s.unit("r").unwrap(), "rad/s");
    assert_eq!(config(LengthUnit::Meters).record(10, 0).unwrap().unit("w").unwrap(), "m/s");
}

#[test]
fn a_gust_response_is_lsim_of_the_gust_system_and_checks_units() {
    let (uh60, _) = Stabilization::Mirror.apply(&presets::uh60().unwrap()).unwrap();
    let cfg = config(LengthUnit::Feet);
    let gusts = cfg.record(3000, 0).unwrap();
    let response = uh60.gust_response(&gusts).unwrap();
    let rows = cfg.generate(3000, 0).unwrap();
    let u: Vec<f64> = rows.samples.iter().flatten().copied().collect();
    let time = gusts.time_s();
    let r =
        turb::lti::lsim(&uh60.gust_system().unwrap(), &u, &time, None, Interpolation::Foh).unwrap();
    for (j, name) in uh60.output_names().iter().enumerate() {
        assert_eq!(response.channel(name).unwrap(), r.output_column(j).as_slice(), "{name}");
        assert_eq!(response.unit(name).unwrap(), uh60.outputs()[j].1);
    }
    let metric = config(LengthUnit::Meters).record(100, 0).unwrap();
    let e = uh60.gust_response(&metric).unwrap_err().to_string();
    assert!(e.contains("channel 'u' is in m/s, expected ft/s"), "{e}");
}

#[test]
fn ceti_records_and_ade_maps_are_their_row_forms() {
    let m = Uh60Ceti::new(Uh60Coefficients::default(), 3.0, 15.0, 26.83).unwrap();
    let tfs = m.transfer_functions().unwrap().to_vec();
    let channels = turb::ceti::UH60_CHANNELS.map(|c| (c, "in"));
    let conv = NoiseConvention::UnitIntensity;
    let noise = (turb::ceti::NoiseSource::new(5, turb::ceti::CETI_STREAM), 0);
    let s = turb::ceti::record(&tfs, &channels, 0.01, 1500, noise, conv).unwrap();
    let rows = turb::ceti::generate(&tfs, 0.01, 1500, noise, conv).unwrap();
    for (j, c) in turb::ceti::UH60_CHANNELS.iter().enumerate() {
        let col: Vec<f64> = rows.iter().map(|r| r[j]).collect();
        assert_eq!(s.channel(c).unwrap(), col.as_slice());
    }
    let uh60 = presets::uh60().unwrap();
    let map = vehicle_mapping_weighted(&uh60, BtVariant::Columns, Weighting::None, None).unwrap();
    let gusts = map.map_signals(&s, uh60.gust_units()).unwrap();
    let by_rows = map.map(&rows).unwrap();
    for (j, name) in ["u", "v", "w", "p", "q", "r"].iter().enumerate() {
        let col: Vec<f64> = by_rows.iter().map(|r| r[j]).collect();
        assert_eq!(gusts.channel(name).unwrap(), col.as_slice());
    }
    assert!(map.map_signals(&s.select(&["lat"]).unwrap(), uh60.gust_units()).is_err());
}

#[test]
fn welch_reads_a_channel_by_name_and_errors_convert_into_turb_error() {
    let s = config(LengthUnit::Feet).record(4096, 1).unwrap();
    let w = WelchParams::new(50.0).nperseg(512).check(s.len()).unwrap();
    assert_eq!(w.psd_of(&s, "q").unwrap(), w.psd(s.channel("q").unwrap()).unwrap());
    let e: turb::Error = w.psd_of(&s, "x").unwrap_err().into();
    assert_eq!(e.to_string(), "no channel 'x' (channels: u, v, w, p, q, r)");
    let e: turb::Error = "kolmogorov".parse::<Model>().unwrap_err().into();
    assert_eq!(e.to_string(), "model 'kolmogorov' is not one of dryden, von-karman");
}
