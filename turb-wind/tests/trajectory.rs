//! Trajectories: unit conversion, interpolation against hand values, the refusals (naming
//! row and column), the record helper against stepping by hand, and the mean wind a severity
//! implies.

use turb_spectra::{LengthUnit, Model, Severity, TurbulenceSpec};
use turb_wind::{AngleUnit, FlightState, Shear, Trajectory, WindConfig, WindError};

fn columns() -> [Vec<f64>; 6] {
    [
        vec![0.0, 10.0, 30.0],
        vec![3.0, 30.0, 300.0],
        vec![0.0, 10.0, 40.0],
        vec![0.0, 20.0, 0.0],
        vec![0.0, 0.0, 6.0],
        vec![0.0, 90.0, 180.0],
    ]
}

fn trajectory(
    c: &[Vec<f64>; 6],
    length: LengthUnit,
    angles: AngleUnit,
) -> Result<Trajectory, WindError> {
    let cols = [&c[0][..], &c[1][..], &c[2][..], &c[3][..], &c[4][..], &c[5][..]];
    Trajectory::from_columns(cols, length, angles)
}

#[test]
fn columns_convert_and_resampling_interpolates_linearly() {
    let t = trajectory(&columns(), LengthUnit::Meters, AngleUnit::Deg).unwrap();
    let s = t.states();
    assert_eq!(s[1].height_ft, 30.0 / 0.3048);
    assert_eq!(s[1].phi_rad, 20.0 * std::f64::consts::PI / 180.0);
    // 5 s steps over 30 s: rows exactly at 0, 10 and 30 s, midpoints in between
    let r = t.resample(5.0, 7).unwrap();
    assert_eq!(r[0], s[0]);
    assert_eq!(r[2], s[1]);
    assert_eq!(r[6], s[2]);
    let mid = |a: f64, b: f64, f: f64| a + f * (b - a);
    assert!((r[1].height_ft - mid(s[0].height_ft, s[1].height_ft, 0.5)).abs() < 1e-12);
    assert!((r[3].airspeed_ft_s - mid(s[1].airspeed_ft_s, s[2].airspeed_ft_s, 0.25)).abs() < 1e-12);
    assert!((r[5].psi_rad - mid(s[1].psi_rad, s[2].psi_rad, 0.75)).abs() < 1e-12);
    // the grid may not run past the last row
    assert!(matches!(t.resample(5.0, 8), Err(WindError::InvalidParameter(_))));
    // uneven rows are not a uniform step; even ones are
    assert!(matches!(
        t.uniform_step_s(),
        Err(WindError::Trajectory { row: 2, column: "time", .. })
    ));
    let even = Trajectory::new(vec![1.0, 1.5, 2.0], s.to_vec()).unwrap();
    assert_eq!(even.uniform_step_s().unwrap(), 0.5);
}

#[test]
fn bad_rows_are_errors_naming_row_and_column() {
    let mut c = columns();
    c[0][2] = 10.0;
    match trajectory(&c, LengthUnit::Feet, AngleUnit::Rad) {
        Err(WindError::Trajectory { row: 2, column: "time", value, .. }) => assert_eq!(value, 10.0),
        other => panic!("{other:?}"),
    }
    let mut c = columns();
    c[1][1] = -1.0;
    assert!(matches!(
        trajectory(&c, LengthUnit::Feet, AngleUnit::Rad),
        Err(WindError::FlightState { step: 1, name: "height_ft", .. })
    ));
    let mut c = columns();
    c[4].pop();
    assert!(matches!(
        trajectory(&c, LengthUnit::Feet, AngleUnit::Rad),
        Err(WindError::Trajectory { column: "theta", .. })
    ));
    let mut c = columns();
    c[2][0] = f64::INFINITY;
    assert!(matches!(
        trajectory(&c, LengthUnit::Feet, AngleUnit::Rad),
        Err(WindError::FlightState { step: 0, name: "airspeed_ft_s", .. })
    ));
    assert!(Trajectory::new(vec![0.0], vec![]).is_err());
}

#[test]
fn the_record_is_the_environment_stepped_through_the_states() {
    let t = TurbulenceSpec { w20: Some(15.0), span: 26.0, ..Default::default() };
    let mut cfg = WindConfig::new(Model::VonKarman, t, 0.05);
    cfg.shear = Shear::CATEGORY_C;
    cfg.noise = cfg.noise.with_seed(9);
    let valid = cfg.check().unwrap();
    let path = trajectory(&columns(), LengthUnit::Feet, AngleUnit::Deg).unwrap();
    let states: Vec<FlightState> = path.resample(0.05, 601).unwrap();
    let record = valid.record(3, &states).unwrap();
    let mut env = valid.environment(3, &states[0]).unwrap();
    for (s, w) in states.iter().zip(&record) {
        assert_eq!(env.step(s).unwrap(), *w);
    }
    assert!(valid.record(0, &[]).is_err());
}

#[test]
fn a_severity_gives_the_mean_wind_its_w20() {
    let t = TurbulenceSpec { severity: Some(Severity::Moderate), span: 26.0, ..Default::default() };
    let valid = WindConfig::new(Model::Dryden, t, 0.1).check().unwrap();
    // MIL-F-8785C moderate: W20 = 30 kt
    assert!((valid.mean_wind_20ft_ft_s() - 30.0 * 1852.0 / 3600.0 / 0.3048).abs() < 1e-9);
    let s = FlightState {
        height_ft: 20.0,
        airspeed_ft_s: 50.0,
        phi_rad: 0.0,
        theta_rad: 0.0,
        psi_rad: 0.0,
    };
    let w = valid.record(0, &[s]).unwrap()[0];
    assert_eq!(w.mean_wind_ft_s, valid.mean_wind_20ft_ft_s());
}
