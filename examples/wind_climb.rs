//! The wind along a climb out of hover: Dryden turbulence whose intensities and scale
//! lengths follow the height (W20 = 15 ft/s, MIL-F-8785C), a logarithmic mean-wind profile
//! from the west, the airspeed rising from 0 to 60 ft/s (floored at 1 ft/s in hover).
//!
//! `cargo run -p turb --example wind_climb`

use turb::prelude::*;
use turb::spectra::IntensityOptions;
use turb::wind::{FlightState, ShearLaw, WIND_STREAM, WindOptions};

fn main() -> Result<(), turb::Error> {
    let intensity = IntensityOptions { w20: Some(15.0), span: 4.0 * 26.83, ..Default::default() };
    let options = WindOptions {
        shear: ShearLaw::Log,
        wind_direction: 270.0,
        ..WindOptions::new(Model::Dryden, intensity)
    };
    let dt_s = 0.02;
    let wind = options.config(dt_s, WIND_STREAM)?.check()?;
    // 150 s: climbing at 10 ft/s from 20 ft, accelerating at 0.5 ft/s^2 to 60 ft/s.
    let path: Vec<FlightState> = (0..7_500)
        .map(|k| {
            let t = k as f64 * dt_s;
            let (height_ft, airspeed_ft_s) = (20.0 + 10.0 * t, (0.5 * t).min(60.0));
            FlightState { height_ft, airspeed_ft_s, phi_rad: 0.0, theta_rad: 0.0, psi_rad: 0.0 }
        })
        .collect();
    let samples = wind.record(0, &path)?;
    println!("height_ft  airspeed_used_ft_s  sigma_u  L_u_ft  L_w_ft  mean_wind_ft_s  east_ft_s");
    for k in (0..path.len()).step_by(1_500).chain([path.len() - 1]) {
        let (h, w) = (path[k].height_ft, &samples[k]);
        let (sigma_u, l) = (w.sigma_ft_s[0], w.length_ft);
        println!(
            "{h:9.0}  {:18.1}  {sigma_u:7.3}  {:6.0}  {:6.0}  {:14.2}  {:9.2}",
            w.airspeed_used_ft_s, l[0], l[2], w.mean_wind_ft_s, w.ned_ft_s[1]
        );
    }
    Ok(())
}
