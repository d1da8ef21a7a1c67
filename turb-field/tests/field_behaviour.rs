//! Exact identities of the field's records: determinism across threads, batches and
//! chunked streaming; coincident points; refused inputs naming their parameter.

use turb_field::{CoherenceModel, FieldError, FieldSettings, Point, Points, ValidField};
use turb_lti_sim::NoiseSource;
use turb_spectra::{LengthUnit, Model, Specification, TurbulenceParams, ValidTurbulence};

fn turbulence(v: f64) -> ValidTurbulence {
    let params = TurbulenceParams::low_altitude(
        Specification::MilHdbk1797,
        60.0,
        25.3,
        10.0,
        LengthUnit::Feet,
    )
    .unwrap();
    ValidTurbulence { model: Model::VonKarman, params, airspeed: v }
}

fn quad_points() -> Vec<Point> {
    let arm = 3.0;
    [("fr", 1.0, 1.0), ("rl", -1.0, -1.0), ("fl", 1.0, -1.0), ("rr", -1.0, 1.0)]
        .iter()
        .map(|(n, x, y)| Point::new(*n, [arm * x, arm * y, 0.0]))
        .collect()
}

fn field(points: Vec<Point>, settings: &FieldSettings, n: usize) -> ValidField {
    let noise = NoiseSource::new(5, "behaviour");
    ValidField::new(turbulence(40.0), Points::new(points).unwrap(), (0.02, n), noise, settings)
        .unwrap()
}

#[test]
fn records_do_not_depend_on_threads_batches_or_chunks() {
    let settings = FieldSettings { block: Some(20.0), ..FieldSettings::default() };
    let f = field(quad_points(), &settings, 5000);
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let four = rayon::ThreadPoolBuilder::new().num_threads(4).build().unwrap();
    let a = one.install(|| f.record(2).unwrap());
    let b = four.install(|| f.record(2).unwrap());
    assert_eq!(a.values, b.values, "one thread and four");
    // lane 1 of a batch from realization 1 is realization 2
    let c = f.channels();
    let mut bufs = vec![vec![0.0; 5000 * c]; 3];
    let mut refs: Vec<&mut [f64]> = bufs.iter_mut().map(|b| b.as_mut_slice()).collect();
    f.streams(1, 3).unwrap().fill_lanes(&mut refs).unwrap();
    assert_eq!(bufs[1], a.values, "batch lane");
    assert_ne!(bufs[0], a.values, "realizations differ");
    // streamed in uneven chunks
    let mut s = f.stream(2).unwrap();
    let mut chunked = vec![0.0; 5000 * c];
    let (first, rest) = chunked.split_at_mut(777 * c);
    s.fill(first).unwrap();
    s.fill(rest).unwrap();
    assert_eq!(chunked, a.values, "chunked stream");
}

#[test]
fn coincident_points_see_one_signal_and_the_matrix_is_reported() {
    let mut points = quad_points();
    points.push(Point::new("fr-again", points[0].offset));
    for coherence in [CoherenceModel::Isotropic, CoherenceModel::Iec, CoherenceModel::Davenport] {
        let settings = FieldSettings { coherence, block: Some(20.0), ..FieldSettings::default() };
        let rec = field(points.clone(), &settings, 3000).record(0).unwrap();
        let (a, b) = (rec.channel(0, 2), rec.channel(4, 2));
        let rms = (a.iter().map(|x| x * x).sum::<f64>() / a.len() as f64).sqrt();
        let worst = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        assert!(
            worst < 1e-6 * rms,
            "{coherence:?}: coincident points differ by {worst} (rms {rms})"
        );
        assert!(rec.diagnostics.semidefinite_bins > 0, "{coherence:?}: {:?}", rec.diagnostics);
        assert!(rec.diagnostics.most_negative > -1e-10, "{coherence:?}: {:?}", rec.diagnostics);
    }
}

#[test]
fn bad_points_and_settings_are_refused_by_name() {
    let err = |r: Result<Points, FieldError>| r.unwrap_err().to_string();
    assert_eq!(err(Points::new(vec![])), "points must be at least one point, got none");
    let nan = vec![Point::new("a", [0.0, f64::NAN, 0.0])];
    assert_eq!(err(Points::new(nan)), "points[0].y must be finite, got NaN");
    let twice = vec![Point::new("a", [0.0; 3]), Point::new("a", [1.0, 0.0, 0.0])];
    assert_eq!(err(Points::new(twice)), "points[1].name 'a' appears twice (first at points[0])");
    let comma = vec![Point::new("a,b", [0.0; 3])];
    assert!(err(Points::new(comma)).starts_with("points[0].name must be"));
    let pts = || Points::new(quad_points()).unwrap();
    let noise = NoiseSource::new(0, "x");
    let d = FieldSettings::default();
    let hover = ValidField::new(turbulence(0.0), pts(), (0.02, 10), noise, &d).unwrap_err();
    assert_eq!(hover.to_string(), "airspeed must be finite and > 0, got 0");
    let block = FieldSettings { block: Some(0.05), ..d.clone() };
    let short = ValidField::new(turbulence(40.0), pts(), (0.02, 10), noise, &block).unwrap_err();
    assert!(short.to_string().starts_with("block must be between 8 steps"), "{short}");
    let decay = FieldSettings { decay: -1.0, ..d };
    let e = ValidField::new(turbulence(40.0), pts(), (0.02, 10), noise, &decay).unwrap_err();
    assert_eq!(e.to_string(), "decay must be finite and > 0, got -1");
}

#[test]
fn a_short_record_is_one_block_and_a_point_ahead_is_the_delayed_signal() {
    // isotropic, 60 ft/s at 0.1 s: a point 6 ft ahead leads by exactly one step, and the
    // record that fits one block is that block (no cross-fade): the samples agree to the
    // roundoff of a factor with one null pivot
    let params =
        TurbulenceParams::isotropic(Specification::MilF8785C, 5.0, 200.0, 10.0, LengthUnit::Feet)
            .unwrap();
    let turbulence = ValidTurbulence { model: Model::VonKarman, params, airspeed: 60.0 };
    let points = vec![
        Point::new("c", [0.0; 3]),
        Point::new("ahead", [6.0, 0.0, 0.0]),
        Point::new("side", [0.0, 30.0, 0.0]),
    ];
    let noise = NoiseSource::new(1, "delay");
    let f = ValidField::new(
        turbulence,
        Points::new(points).unwrap(),
        (0.1, 1000),
        noise,
        &FieldSettings::default(),
    )
    .unwrap();
    assert!(f.is_whole(), "1000 samples fit the default block of {}", f.block());
    let rec = f.record(0).unwrap();
    for i in 0..3 {
        let (c, ahead) = (rec.channel(0, i), rec.channel(1, i));
        let rms = (c.iter().map(|x| x * x).sum::<f64>() / c.len() as f64).sqrt();
        let worst = (0..999).map(|k| (ahead[k] - c[k + 1]).abs()).fold(0.0, f64::max);
        assert!(
            worst < 1e-6 * rms,
            "component {i}: ahead(t) - c(t + dt) up to {worst} (rms {rms})"
        );
    }
    // asking a whole record for more than its samples is an error
    let mut s = f.stream(0).unwrap();
    let mut buf = vec![0.0; 1001 * f.channels()];
    let e = s.fill(&mut buf).unwrap_err().to_string();
    assert!(e.starts_with("frames must be at most the record's 1000 samples"), "{e}");
}

#[test]
fn a_field_in_metres_is_the_field_in_feet_scaled() {
    // every length and speed in metres (sigma, L, span, airspeed, offsets): the same noise
    // gives the same record times 0.3048, to roundoff
    let ft = TurbulenceParams::low_altitude(
        Specification::MilF8785C,
        60.0,
        25.3,
        10.0,
        LengthUnit::Feet,
    )
    .unwrap();
    let m = ft.in_units(LengthUnit::Meters);
    let pts = |k: f64| -> Points {
        Points::new(
            quad_points()
                .into_iter()
                .map(|p| Point::new(p.name, p.offset.map(|x| x * k)))
                .collect(),
        )
        .unwrap()
    };
    let noise = NoiseSource::new(9, "units");
    let settings = FieldSettings::default();
    let make = |params, v: f64, k: f64| {
        let t = ValidTurbulence { model: Model::VonKarman, params, airspeed: v };
        ValidField::new(t, pts(k), (0.02, 4000), noise, &settings).unwrap().record(0).unwrap()
    };
    let (a, b) = (make(ft, 40.0, 1.0), make(m, 40.0 * 0.3048, 0.3048));
    let rms = (a.values.iter().map(|x| x * x).sum::<f64>() / a.values.len() as f64).sqrt();
    let worst =
        a.values.iter().zip(&b.values).map(|(x, y)| (x * 0.3048 - y).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-9 * rms, "metres against feet x 0.3048: {worst} (rms {rms} ft/s)");
}

#[test]
fn points_far_apart_are_finite_and_points_beyond_1e9_are_refused() {
    // 1e8 ft across the flow: the cross-spectrum is zero to working precision, the record finite
    let far = vec![Point::new("a", [0.0; 3]), Point::new("b", [0.0, 1e8, 0.0])];
    let rec = field(far, &FieldSettings::default(), 500).record(0).unwrap();
    assert!(rec.values.iter().all(|v| v.is_finite()));
    let beyond = vec![Point::new("a", [0.0; 3]), Point::new("b", [-2e9, 0.0, 0.0])];
    let e = Points::new(beyond).unwrap_err().to_string();
    assert_eq!(e, "points[1].x must be at most 1e9 in magnitude, got -2000000000");
}
