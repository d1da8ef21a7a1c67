//! The Rust library's wind for the configuration and climb of `examples/c/wind.c`, printed
//! as that example prints it (time,u,v,w,p,q,r with 17 significant digits): `.ci/run`
//! compares the two outputs byte for byte.

use turb_wind::{FlightState, WIND_STREAM, WindOptions};

/// `%.17g` of C's printf: 17 significant digits, the shorter of fixed and exponent form.
fn g17(v: f64) -> String {
    if v == 0.0 {
        return if v.is_sign_negative() { "-0".into() } else { "0".into() };
    }
    let exp = v.abs().log10().floor() as i32;
    let e = format!("{v:.16e}");
    let (mantissa, power) = e.split_once('e').expect("exponent form");
    let power: i32 = power.parse().expect("an exponent");
    let exp = if (-4..17).contains(&power) { power } else { exp };
    if (-4..17).contains(&exp) {
        let decimals = (16 - exp).max(0) as usize;
        let fixed = format!("{v:.decimals$}");
        let trimmed = if fixed.contains('.') {
            fixed.trim_end_matches('0').trim_end_matches('.')
        } else {
            &fixed
        };
        trimmed.to_string()
    } else {
        let m = mantissa.trim_end_matches('0').trim_end_matches('.');
        format!("{m}e{}{:02}", if power < 0 { '-' } else { '+' }, power.abs())
    }
}

fn main() {
    let mut options = WindOptions::new(
        turb_spectra::Model::VonKarman,
        turb_spectra::IntensityOptions {
            spec: turb_spectra::Specification::MilF8785C,
            w20: Some(20.0),
            severity: None,
            exceedance: None,
            span: 30.0,
            units: turb_spectra::LengthUnit::Feet,
        },
    );
    options.wind_direction = 45.0;
    options.shear = turb_wind::ShearLaw::Log;
    options.method = turb_filters::Method::Exact;
    options.noise.seed = 9;
    let config = options.config(0.02, WIND_STREAM).and_then(|c| c.check()).expect("valid");
    let steps = 2000;
    let states: Vec<FlightState> = (0..steps)
        .map(|k| {
            let x = k as f64 / steps as f64;
            FlightState {
                height_ft: 10.0 + 390.0 * x,
                airspeed_ft_s: 60.0 * x,
                phi_rad: 0.3 * (3.0 * x).sin(),
                theta_rad: -0.05 * x,
                psi_rad: 1.5 * x,
            }
        })
        .collect();
    println!("time,u,v,w,p,q,r");
    for (k, w) in config.record(0, &states).expect("the climb").iter().enumerate() {
        let ([u, v, ww], [p, q, r]) = (w.body_ft_s, w.rates_rad_s);
        let row: Vec<String> =
            [k as f64 * 0.02, u, v, ww, p, q, r].iter().map(|x| g17(*x)).collect();
        println!("{}", row.join(","));
    }
}
