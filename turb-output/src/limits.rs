//! Resource limits: sample counts in checked arithmetic, and a memory cap checked against an
//! estimate before any large allocation, so that a request too large fails at once with the
//! estimate in the message instead of aborting in the allocator.
//!
//! The cap defaults to half of the machine's physical memory (`MemTotal` of `/proc/meminfo`;
//! 8 GiB where that cannot be read) and is set with `turb --max-memory SIZE`. Estimates count
//! the buffers a command holds at once: 8 bytes for each f64 held, [`TEXT_BYTES_PER_VALUE`]
//! for each number formatted as CSV or JSON text, and the records of the method.

use crate::error::{OutputError, Result};
use crate::number::number;

/// Share of physical memory a command may use by default.
pub const DEFAULT_FRACTION: f64 = 0.5;
/// Cap where the machine's memory cannot be read, bytes (8 GiB).
pub const FALLBACK_CAP_BYTES: u64 = 8 << 30;
/// Upper bound of one number as text with its separator (Rust's shortest round-trip form of
/// an f64 is at most 24 characters, `-2.2250738585072014e-308`).
pub const TEXT_BYTES_PER_VALUE: u64 = 25;
/// A typical number as text with its separator, for the size of a file on disk.
pub const TYPICAL_TEXT_BYTES_PER_VALUE: u64 = 20;
/// Largest sample count a time grid `k dt` can hold exactly (2^53).
pub const MAX_SAMPLES: f64 = 9_007_199_254_740_992.0;

/// The memory cap of a command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Bytes a command may hold at once.
    pub max_memory_bytes: u64,
    /// Whether the cap came from `--max-memory` (else the machine's memory).
    pub from_option: bool,
    /// How a user sets the cap, named in the refusal: `--max-memory` on the command line,
    /// `turb.set_max_memory()` in Python.
    pub setting: &'static str,
}

impl Default for Limits {
    fn default() -> Self {
        let cap = machine_memory_bytes()
            .map_or(FALLBACK_CAP_BYTES, |m| (m as f64 * DEFAULT_FRACTION) as u64);
        Self { max_memory_bytes: cap, from_option: false, setting: "--max-memory" }
    }
}

impl Limits {
    /// The cap from `--max-memory` (a size such as `512MB`, `4GiB`, `2e9`), or the default.
    pub fn new(max_memory: Option<&str>) -> Result<Self> {
        match max_memory {
            None => Ok(Self::default()),
            Some(s) => Ok(Self { from_option: true, ..Self::with_cap(parse_size(s)?) }),
        }
    }

    /// A cap of `bytes`, set by the user (through [`Limits::setting`]).
    pub fn with_cap(bytes: u64) -> Self {
        Self { max_memory_bytes: bytes, from_option: true, ..Self::default() }
    }

    /// The same cap, with `setting` named as the way to change it.
    pub fn named(self, setting: &'static str) -> Self {
        Self { setting, ..self }
    }

    /// Refuses `bytes` (an estimate; any non-negative number, even one beyond u64) above the
    /// cap: `what` names the request, `detail` how the estimate was made.
    pub fn check(&self, what: &str, bytes: f64, detail: &str) -> Result<()> {
        if bytes <= self.max_memory_bytes as f64 {
            return Ok(());
        }
        let setting = self.setting;
        let source = if self.from_option {
            format!("set by {setting}")
        } else {
            match machine_memory_bytes() {
                Some(m) => {
                    format!("half of this machine's {}; {setting} to change it", human(m as f64))
                }
                None => format!("the default; {setting} to change it"),
            }
        };
        Err(OutputError::Limit(format!(
            "{what} needs about {} of memory ({detail}), above the cap of {} ({source})",
            human(bytes),
            human(self.max_memory_bytes as f64)
        )))
    }
}

/// Bytes in a size such as `2e9`, `512MB`, `4GiB`, `16G` (k, M, G, T and kB, MB, GB, TB are
/// powers of 1000; KiB, MiB, GiB, TiB powers of 1024; a bare number is bytes).
pub fn parse_size(s: &str) -> Result<u64> {
    let t = s.trim();
    let split =
        t.find(|c: char| c.is_ascii_alphabetic() && c != 'e' && c != 'E').unwrap_or(t.len());
    let (num, unit) = t.split_at(split);
    let scale: f64 = match unit.trim() {
        "" | "B" => 1.0,
        "k" | "K" | "kB" | "KB" => 1e3,
        "M" | "MB" => 1e6,
        "G" | "GB" => 1e9,
        "T" | "TB" => 1e12,
        "KiB" => 1024.0,
        "MiB" => 1024.0 * 1024.0,
        "GiB" => 1024.0 * 1024.0 * 1024.0,
        "TiB" => 1024.0 * 1024.0 * 1024.0 * 1024.0,
        _ => f64::NAN,
    };
    let value = num.trim().parse::<f64>().map(|v| v * scale).unwrap_or(f64::NAN);
    if !(value.is_finite() && value >= 1.0 && value < u64::MAX as f64) {
        return Err(OutputError::Invalid(format!(
            "--max-memory {s}: expected a size such as 512MB, 4GiB or 2e9 (bytes), at least 1 byte"
        )));
    }
    Ok(value as u64)
}

/// A size in decimal units with three significant digits (`5.6 TB`).
pub fn human(bytes: f64) -> String {
    let units = ["B", "kB", "MB", "GB", "TB", "PB", "EB"];
    let mut v = bytes;
    let mut i = 0;
    while v >= 1000.0 && i + 1 < units.len() {
        v /= 1000.0;
        i += 1;
    }
    if v >= 1000.0 {
        return format!("{bytes:.3e} B");
    }
    format!("{} {}", significant(v), units[i])
}

fn significant(v: f64) -> String {
    if v >= 100.0 {
        format!("{v:.0}")
    } else if v >= 10.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

/// Largest model, vehicle or scenario file read (64 MiB): such files are a few kB, and a
/// device such as `/dev/zero` must not be read without end.
pub const MAX_SMALL_FILE_BYTES: u64 = 64 << 20;

/// The text of `path`, read through a bound of `max_bytes` (a size from the file system is
/// not trusted: a device or FIFO reports 0); more is an error naming the file, the bound and
/// `what` set it, as is text that is not UTF-8.
pub fn read_text(path: &str, max_bytes: u64, what: &str) -> Result<String> {
    use std::io::Read;
    let io = |source| OutputError::Io { path: path.into(), source };
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .map_err(io)?
        .take(max_bytes + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > max_bytes {
        return Err(OutputError::Limit(format!(
            "{path}: more than {} ({what})",
            human(max_bytes as f64)
        )));
    }
    String::from_utf8(bytes).map_err(|e| OutputError::Format {
        path: path.into(),
        message: format!("not UTF-8 text (byte {})", e.utf8_error().valid_up_to()),
    })
}

/// Physical memory from `/proc/meminfo` (`MemTotal`), bytes.
pub fn machine_memory_bytes() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    kb.checked_mul(1024)
}

/// Samples of a grid `0, dt, ..., duration` (`round(duration / dt) + 1`), with both options
/// checked finite and > 0, and the count checked against [`MAX_SAMPLES`] and `usize`.
/// `duration_name` and `dt_name` name the options in errors.
pub fn sample_count(
    duration_s: f64,
    dt_s: f64,
    duration_name: &str,
    dt_name: &str,
) -> Result<usize> {
    for (name, v) in [(dt_name, dt_s), (duration_name, duration_s)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(OutputError::Invalid(format!(
                "{name} must be finite and > 0, got {}",
                number(v)
            )));
        }
    }
    let steps = (duration_s / dt_s).round();
    if !(steps.is_finite() && steps < MAX_SAMPLES && steps < usize::MAX as f64) {
        return Err(OutputError::Limit(format!(
            "{duration_name} {} s at {dt_name} {} s is {steps:.3e} samples, more than a time grid can count (2^53)",
            number(duration_s),
            number(dt_s)
        )));
    }
    Ok(steps as usize + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_in_decimal_and_binary_units() {
        assert_eq!(parse_size("2e9").unwrap(), 2_000_000_000);
        assert_eq!(parse_size("512MB").unwrap(), 512_000_000);
        assert_eq!(parse_size("4GiB").unwrap(), 4 << 30);
        assert_eq!(parse_size(" 1.5 G ").unwrap(), 1_500_000_000);
        for bad in ["", "x", "0", "-1GB", "1e400", "NaN", "5 parsecs", "1e30TB"] {
            assert!(parse_size(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn sample_counts_are_checked() {
        assert_eq!(sample_count(600.0, 0.01, "--duration", "--dt").unwrap(), 60_001);
        assert_eq!(sample_count(0.004, 0.01, "--duration", "--dt").unwrap(), 1);
        let e = sample_count(1e308, 0.01, "--duration", "--dt").unwrap_err().to_string();
        assert!(e.contains("--duration 1e308") && e.contains("2^53"), "{e}");
        assert!(sample_count(1e9, 1e-9, "d", "t").is_err(), "1e18 samples");
        let e = sample_count(f64::NAN, 0.01, "--duration", "--dt").unwrap_err().to_string();
        assert!(e.contains("--duration must be finite"), "{e}");
        assert!(sample_count(1.0, 0.0, "d", "--dt").unwrap_err().to_string().contains("--dt"));
    }

    #[test]
    fn the_cap_names_the_estimate_and_its_source() {
        let l = Limits::with_cap(1_000_000);
        assert!(l.check("x", 1e6, "d").is_ok());
        let e = l.check("gust", 5.6e12, "1e11 samples x 56 B").unwrap_err().to_string();
        assert!(
            e.contains("5.60 TB") && e.contains("1.00 MB") && e.contains("--max-memory"),
            "{e}"
        );
        assert_eq!(human(f64::INFINITY), "inf B");
        let py = l.named("turb.set_max_memory()").check("gust", 5.6e12, "d").unwrap_err();
        assert!(py.to_string().contains("set by turb.set_max_memory()"), "{py}");
    }
}
