//! The program a user writes first: von Karman gusts at the thesis's Table 2 (20 ft above
//! ground, W20 = 15 ft/s, hovering in a 15 ft/s wind) into the stabilized UH-60, and the Welch
//! PSD of its pitch rate q.
//!
//! `cargo run -p turb --example first_gusts [DURATION_S]` (default 600 s).

use turb::prelude::*;

fn main() -> Result<(), turb::Error> {
    let duration_s: f64 = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(600.0);
    let dt_s = 0.01;

    // Turbulence as the thesis's Table 2 gives it; span 4 R of the UH-60 (R = 26.83 ft).
    let table2 = TurbulenceSpec {
        altitude: Some(20.0),
        w20: Some(15.0),
        span: 4.0 * 26.83,
        ..Default::default()
    };
    let params = table2.params(Model::VonKarman)?;
    let gusts: Signals = GustConfig::new(Model::VonKarman, params, 15.0, dt_s)
        .method(Method::Exact)
        .seed(1)
        .check()?
        .record((duration_s / dt_s) as usize + 1, 0)?;

    // The UH-60 hover model, stabilized by mirroring its unstable poles, flown through them.
    let (uh60, _gain) = Stabilization::Mirror.apply(&presets::uh60()?)?;
    let response = uh60.gust_response(&gusts)?;

    // The Welch PSD of q, and where it peaks.
    let welch = WelchParams::new(1.0 / response.dt_s()).nperseg(4096).check(response.len())?;
    let psd = welch.psd_of(&response, "q")?;
    let (f_peak, g_peak) = psd
        .frequency_hz
        .iter()
        .zip(&psd.values)
        .skip(1)
        .fold((0.0, 0.0), |best, (f, g)| if *g > best.1 { (*f, *g) } else { best });
    let q_rms = turb::analysis::rms(response.channel("q")?)?;
    println!(
        "sigma_u = {:.3} ft/s, sigma_w = {:.3} ft/s; UH-60 q RMS {q_rms:.5} {}; q PSD peaks at {f_peak:.3} Hz ({g_peak:.3e} (rad/s)^2/Hz)",
        params.sigma()[0],
        params.sigma()[2],
        response.unit("q")?,
    );
    Ok(())
}
