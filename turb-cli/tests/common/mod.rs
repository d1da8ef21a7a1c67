//! Helpers shared by the CLI tests.

#![allow(dead_code)]

use std::process::Command;

/// The thesis's Table 2 turbulence options for `turb gust`: von Karman, h = 20 ft,
/// W20 = 15 ft/s, V = 15 ft/s, b = 26 ft.
pub const TABLE2: [&str; 10] = [
    "--altitude",
    "20",
    "--w20",
    "15",
    "--airspeed",
    "15",
    "--span",
    "26",
    "--model",
    "von-karman",
];

/// The turbulence parameters of [`TABLE2`] as the library takes them (MIL-F-8785C low
/// altitude, h = 20 ft, W20 = 15 ft/s, b = 26 ft).
pub fn table2_params() -> turb::spectra::TurbulenceParams {
    use turb::spectra::{LengthUnit, Specification, TurbulenceParams};
    TurbulenceParams::low_altitude(Specification::MilF8785C, 20.0, 15.0, 26.0, LengthUnit::Feet)
        .unwrap()
}

/// Runs `turb` with `args`: (exit code, stdout, stderr).
pub fn turb(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_turb")).args(args).output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// Parses CSV text with a header into (names, columns).
pub fn parse_csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let names: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let mut cols = vec![Vec::new(); names.len()];
    for l in lines {
        for (c, v) in l.split(',').enumerate() {
            cols[c].push(v.parse::<f64>().unwrap());
        }
    }
    (names, cols)
}

/// Asserts a failed run: exit 2, nothing on stdout, one stderr line containing `needle`.
pub fn assert_fails(args: &[&str], needle: &str) {
    let (code, out, err) = turb(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(out.is_empty(), "{args:?}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(needle), "{args:?}: '{err}' lacks '{needle}'");
}

/// Writes `text` to `dir/name`; returns the path as a string (for a command line).
pub fn write_file(dir: &std::path::Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_string_lossy().to_string()
}

/// A small study (`DURATION` to replace): Dryden gusts (3 ft/s, L 500 ft, 30 ft/s) into the
/// mirror-stabilized NASA quad at 0.05 s, Welch segments of 64.
pub const SMALL_SCENARIO: &str = r#"
[scenario]
name = "small"
title = "small"
dt_s = 0.05
duration_s = DURATION
seed = 1

[sources.gust]
kind = "theoretical"
model = "dryden"
sigma_ft_s = 3.0
length_ft = 500.0
airspeed_ft_s = 30.0
span_ft = 26.0

[vehicles.quad]
preset = "nasa-quad"

[simulations.sim]
vehicle = "quad"
source = "gust"

[analysis.welch]
nperseg = 64
"#;

/// A small Dryden gust record's options for `turb gust` (3 ft/s, L 500 ft, 50 ft/s, b 30
/// ft, dt 0.1 s), the duration to follow.
pub const SMALL_GUST: [&str; 14] = [
    "gust",
    "--model",
    "dryden",
    "--sigma",
    "3",
    "--length",
    "500",
    "--airspeed",
    "50",
    "--span",
    "30",
    "--dt",
    "0.1",
    "--duration",
];

/// A Dryden spectrum's options for `turb spectrum`.
pub const SMALL_SPECTRUM: [&str; 13] = [
    "spectrum",
    "--model",
    "dryden",
    "--component",
    "w",
    "--sigma",
    "3",
    "--length",
    "500",
    "--airspeed",
    "50",
    "--span",
    "30",
];

/// The coherence of columns u and w of `log.csv` (`turb coherence`), segments of 64.
pub const LOG_COHERENCE: [&str; 9] =
    ["coherence", "--input", "log.csv", "--x", "u", "--y", "w", "--nperseg", "64"];

/// The mean coherence over 0.1-20 Hz of two 100 Hz records (Welch, nperseg 1024) and the
/// bound for independent records (as `turb-study/tests/noise_streams.rs` derives it: the
/// mean 1 / K_eff plus five standard deviations of a band mean of M / 2 independent bins).
pub fn band_coherence(x: &[f64], y: &[f64]) -> (f64, f64) {
    let c = turb::analysis::WelchParams::new(100.0)
        .nperseg(1024)
        .check(x.len())
        .unwrap()
        .coherence(x, y)
        .unwrap();
    let v: Vec<f64> = c
        .frequency_hz
        .iter()
        .zip(&c.values)
        .filter(|(f, _)| (0.1..=20.0).contains(*f))
        .map(|(_, v)| *v)
        .collect();
    let k_eff = c.n_segments as f64 / (1.0 + 2.0 * 0.167f64.powi(2));
    let bound = (1.0 / k_eff) * (1.0 + 5.0 / (v.len() as f64 / 2.0).sqrt());
    (v.iter().sum::<f64>() / v.len() as f64, bound)
}
