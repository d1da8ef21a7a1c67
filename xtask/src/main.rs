//! Project automation.
//!
//! - `cargo xtask reproduce [--out DIR] [--scenarios DIR] [--quick S]`: the thesis study of
//!   `scenarios/thesis/` into `results/` (figures, CSV, JSON, `summary.json`,
//!   `timings.json`, `REPORT.md`). The reproduction is timed, so an unoptimized xtask runs
//!   itself again in release.
//! - `cargo xtask fmu [--out FILE] [--profile dev|release]`: the FMI 2.0 co-simulation FMU
//!   of the wind environment, `target/turb-wind.fmu` by default (release).
//! - `cargo xtask ci`: the Rust part of `.ci/run` (rustfmt check, clippy with warnings as errors,
//!   the workspace tests), from the dev-profile xtask: nothing is built in release first.

mod fmu;
mod report;
mod reproduce;

use std::path::PathBuf;
use std::process::{Command, ExitCode};

fn cargo(args: &[&str]) -> bool {
    eprintln!("+ cargo {}", args.join(" "));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    Command::new(cargo).args(args).status().map(|s| s.success()).unwrap_or(false)
}

/// The CI steps, in order; the first failure stops the run.
const CI_STEPS: &[&[&str]] = &[
    &["fmt", "--all", "--", "--check"],
    &["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"],
    &["test", "--workspace"],
];

const USAGE: &str = "usage: cargo xtask reproduce [--out DIR] [--scenarios DIR] [--quick S]   (the thesis study)\n       cargo xtask fmu [--out FILE] [--profile dev|release]   (turb-wind.fmu, FMI 2.0)\n       cargo xtask ci                                         (fmt check, clippy -D warnings, tests)";

/// The workspace root (xtask lives one folder below it).
fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().map(PathBuf::from).unwrap_or_default()
}

/// Runs this xtask again, optimized, with the same arguments (for the timed reproduction).
fn rerun_in_release(args: &[String]) -> ExitCode {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["run", "--release", "--quiet", "--package", "xtask", "--"])
        .args(args)
        .status();
    match status {
        Ok(s) if s.success() => ExitCode::SUCCESS,
        Ok(s) => ExitCode::from(s.code().map_or(2, |c| c.clamp(1, 255) as u8)),
        Err(e) => {
            eprintln!("xtask: cargo run --release: {e}");
            ExitCode::from(2)
        }
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("reproduce") if cfg!(debug_assertions) => rerun_in_release(&args),
        Some("fmu") => {
            let mut out = root().join("target").join("turb-wind.fmu");
            let mut profile = "release".to_string();
            let mut it = args[1..].iter();
            while let Some(a) = it.next() {
                match (a.as_str(), it.next()) {
                    ("--out", Some(v)) => out = PathBuf::from(v),
                    ("--profile", Some(v)) => profile = v.clone(),
                    _ => {
                        eprintln!("xtask: unknown or incomplete option '{a}'\n{USAGE}");
                        return ExitCode::from(2);
                    }
                }
            }
            match fmu::fmu(&out, &profile) {
                Ok(p) => {
                    eprintln!("fmu: wrote {}", p.display());
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("xtask: {e}");
                    ExitCode::from(2)
                }
            }
        }
        Some("ci") => {
            for step in CI_STEPS {
                if !cargo(step) {
                    return ExitCode::FAILURE;
                }
            }
            ExitCode::SUCCESS
        }
        Some("reproduce") => {
            let mut o = reproduce::Options {
                scenarios: root().join("scenarios").join("thesis"),
                out: root().join("results"),
                quick: None,
            };
            let mut it = args[1..].iter();
            while let Some(a) = it.next() {
                let value = it.next();
                match (a.as_str(), value) {
                    ("--out", Some(v)) => o.out = PathBuf::from(v),
                    ("--scenarios", Some(v)) => o.scenarios = PathBuf::from(v),
                    ("--quick", Some(v)) => match v.parse::<f64>() {
                        Ok(q) if q.is_finite() && q > 0.0 => o.quick = Some(q),
                        _ => {
                            eprintln!(
                                "xtask: --quick must be a duration in seconds > 0, got '{v}'"
                            );
                            return ExitCode::from(2);
                        }
                    },
                    _ => {
                        eprintln!("xtask: unknown or incomplete option '{a}'\n{USAGE}");
                        return ExitCode::from(2);
                    }
                }
            }
            match reproduce::reproduce(&o) {
                Ok(t) => {
                    // quiet unless a person is watching
                    if std::io::IsTerminal::is_terminal(&std::io::stderr()) {
                        let total = t["total"].as_f64().unwrap_or(0.0);
                        eprintln!("reproduce: wrote {} in {total:.1} s", o.out.display());
                    }
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("xtask: {e}");
                    ExitCode::from(2)
                }
            }
        }
        _ => {
            eprintln!("{USAGE}");
            ExitCode::from(2)
        }
    }
}
