//! Resource limits: sample counts in checked arithmetic, and a memory cap checked against an
//! estimate before any large allocation, so that a request too large fails at once with the
//! estimate in the message instead of aborting in the allocator.
//!
//! The default cap is the least of:
//! - half of the machine's physical memory (`MemTotal` of `/proc/meminfo`; 8 GiB where that
//!   cannot be read);
//! - three quarters of what the address-space limit (`RLIMIT_AS`, `ulimit -v`) leaves beyond
//!   the address space already mapped (`VmSize`);
//! - three quarters of what the control group's memory limit (`memory.max` of cgroup v2, or
//!   `memory.limit_in_bytes` of v1, the least over the group and its ancestors) leaves beyond
//!   its current use.
//!
//! The quarter kept back is for what an estimate does not count: thread stacks, the
//! allocator's arenas and slack, code. `turb --max-memory SIZE` sets the cap; it can lower the
//! cap below the operating system's limits, never raise it above them (a cap above them would
//! only turn a refusal into an abort). Estimates count the buffers a command holds at once:
//! 8 bytes for each f64 held, [`TEXT_BYTES_PER_VALUE`] for each number formatted as CSV or
//! JSON text, and the records of the method.

use crate::error::{OutputError, Result};
use crate::number::number;
use turb_names::InvalidParameter;

/// Share of physical memory a command may use by default.
pub const DEFAULT_FRACTION: f64 = 0.5;
/// Share of what an address-space or control-group limit leaves that the cap takes.
pub const LIMIT_FRACTION: f64 = 0.75;
/// Cap where the machine's memory cannot be read, bytes (8 GiB).
pub const FALLBACK_CAP_BYTES: u64 = 8 << 30;
/// Upper bound of one number as text with its separator (Rust's shortest round-trip form of
/// an f64 is at most 24 characters, `-2.2250738585072014e-308`).
pub const TEXT_BYTES_PER_VALUE: u64 = 25;
/// A typical number as text with its separator, for the size of a file on disk.
pub const TYPICAL_TEXT_BYTES_PER_VALUE: u64 = 20;
/// Largest sample count a time grid `k dt` can hold exactly (2^53).
pub const MAX_SAMPLES: f64 = 9_007_199_254_740_992.0;

/// What set the memory cap, named in a refusal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CapSource {
    /// The user's setting (`--max-memory`, `turb.set_max_memory()`).
    Setting,
    /// Half of the machine's physical memory, bytes.
    MachineMemory(u64),
    /// The address-space limit (`ulimit -v`), bytes.
    AddressSpace(u64),
    /// The control group's memory limit, bytes.
    ControlGroup(u64),
    /// The machine's memory could not be read.
    Fallback,
}

/// The memory cap of a command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Bytes a command may hold at once.
    pub max_memory_bytes: u64,
    /// What set the cap.
    pub source: CapSource,
    /// How a user sets the cap, named in the refusal: `--max-memory` on the command line,
    /// `turb.set_max_memory()` in Python.
    pub setting: &'static str,
}

impl Default for Limits {
    fn default() -> Self {
        let (max_memory_bytes, source) = system_cap();
        Self { max_memory_bytes, source, setting: "--max-memory" }
    }
}

/// The least of the machine's, the address space's and the control group's caps.
fn system_cap() -> (u64, CapSource) {
    let mut cap = match machine_memory_bytes() {
        Some(m) => ((m as f64 * DEFAULT_FRACTION) as u64, CapSource::MachineMemory(m)),
        None => (FALLBACK_CAP_BYTES, CapSource::Fallback),
    };
    let left = |limit: u64, used: u64| (limit.saturating_sub(used) as f64 * LIMIT_FRACTION) as u64;
    if let Some(limit) = address_space_limit_bytes() {
        let c = left(limit, mapped_bytes().unwrap_or(0));
        if c < cap.0 {
            cap = (c, CapSource::AddressSpace(limit));
        }
    }
    if let Some((limit, used)) = cgroup_limit_bytes() {
        let c = left(limit, used);
        if c < cap.0 {
            cap = (c, CapSource::ControlGroup(limit));
        }
    }
    cap
}

impl Limits {
    /// The cap from `--max-memory` (a size such as `512MB`, `4GiB`, `2e9`), or the default;
    /// a size above the operating system's limits is held to them.
    pub fn new(max_memory: Option<&str>) -> Result<Self> {
        match max_memory {
            None => Ok(Self::default()),
            Some(s) => Ok(Self::with_cap(parse_size(s)?)),
        }
    }

    /// A cap of `bytes`, set by the user (through [`Limits::setting`]), held to the address
    /// space's and the control group's limits.
    pub fn with_cap(bytes: u64) -> Self {
        let system = Self::default();
        match system.source {
            CapSource::AddressSpace(_) | CapSource::ControlGroup(_)
                if system.max_memory_bytes < bytes =>
            {
                system
            }
            _ => Self { max_memory_bytes: bytes, source: CapSource::Setting, ..system },
        }
    }

    /// The same cap, with `setting` named as the way to change it.
    pub fn named(self, setting: &'static str) -> Self {
        Self { setting, ..self }
    }

    /// What set the cap, in words.
    pub fn source_text(&self) -> String {
        let setting = self.setting;
        match self.source {
            CapSource::Setting => format!("set by {setting}"),
            CapSource::MachineMemory(m) => {
                format!("half of this machine's {}; {setting} to change it", human(m as f64))
            }
            CapSource::AddressSpace(l) => format!(
                "three quarters of what the address-space limit (ulimit -v) of {} leaves",
                human(l as f64)
            ),
            CapSource::ControlGroup(l) => format!(
                "three quarters of what the control group's memory limit of {} leaves",
                human(l as f64)
            ),
            CapSource::Fallback => format!("the default; {setting} to change it"),
        }
    }

    /// Refuses `bytes` (an estimate; any non-negative number, even one beyond u64) above the
    /// cap: `what` names the request, `detail` how the estimate was made.
    pub fn check(&self, what: &str, bytes: f64, detail: &str) -> Result<()> {
        if bytes <= self.max_memory_bytes as f64 {
            return Ok(());
        }
        Err(OutputError::Limit(format!(
            "{what} needs about {} of memory ({detail}), above the cap of {} ({})",
            human(bytes),
            human(self.max_memory_bytes as f64),
            self.source_text()
        )))
    }
}

/// The soft address-space limit (`RLIMIT_AS`), bytes; `None` when unlimited.
pub fn address_space_limit_bytes() -> Option<u64> {
    #[cfg(target_os = "linux")]
    {
        rustix::process::getrlimit(rustix::process::Resource::As).current
    }
    #[cfg(not(target_os = "linux"))]
    {
        None
    }
}

/// The address space this process has mapped (`VmSize` of `/proc/self/status`), bytes.
pub fn mapped_bytes() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/self/status").ok()?;
    kib_field(&text, "VmSize:")
}

fn kib_field(text: &str, key: &str) -> Option<u64> {
    let line = text.lines().find(|l| l.starts_with(key))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    kb.checked_mul(1024)
}

/// The control group's memory limit and current use, bytes (the least limit over the
/// group's path and its ancestors, cgroup v2 or v1); `None` where no limit is set.
pub fn cgroup_limit_bytes() -> Option<(u64, u64)> {
    let groups = std::fs::read_to_string("/proc/self/cgroup").ok()?;
    let read = |p: String| std::fs::read_to_string(p).ok();
    if let Some(path) = cgroup_path(&groups, true) {
        for root in ["/sys/fs/cgroup", "/sys/fs/cgroup/unified"] {
            if let Some(found) = least_limit(root, &path, "memory.max", "memory.current", &read) {
                return Some(found);
            }
        }
    }
    let path = cgroup_path(&groups, false)?;
    least_limit(
        "/sys/fs/cgroup/memory",
        &path,
        "memory.limit_in_bytes",
        "memory.usage_in_bytes",
        &read,
    )
}

/// The path of this process's memory control group in `/proc/self/cgroup` text: the
/// unified (v2, `0::PATH`) entry or the v1 `memory` controller's.
pub fn cgroup_path(text: &str, unified: bool) -> Option<String> {
    text.lines().find_map(|l| {
        let mut f = l.splitn(3, ':');
        let (id, controllers, path) = (f.next()?, f.next()?, f.next()?);
        let hit = if unified {
            id == "0" && controllers.is_empty()
        } else {
            controllers.split(',').any(|c| c == "memory")
        };
        hit.then(|| path.to_string())
    })
}

/// The least numeric `limit_file` over `root/path` and its ancestors, with the group's own
/// `usage_file`; `None` if no level has a limit (`max`, or v1's near-2^63 "unlimited").
pub fn least_limit(
    root: &str,
    path: &str,
    limit_file: &str,
    usage_file: &str,
    read: &dyn Fn(String) -> Option<String>,
) -> Option<(u64, u64)> {
    let mut dir = format!("{root}{}", path.trim_end_matches('/'));
    let usage = read(format!("{dir}/{usage_file}")).and_then(|t| t.trim().parse().ok());
    let mut least: Option<u64> = None;
    loop {
        let limit = read(format!("{dir}/{limit_file}")).and_then(|t| t.trim().parse::<u64>().ok());
        if let Some(l) = limit.filter(|l| *l < 1 << 62) {
            least = Some(least.map_or(l, |m| m.min(l)));
        }
        if dir.len() <= root.len() {
            break;
        }
        dir.truncate(dir.rfind('/').unwrap_or(0));
    }
    least.map(|l| (l, usage.unwrap_or(0)))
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

/// Largest model, vehicle or scenario file read (64 MiB): such files are a few kB.
pub const MAX_SMALL_FILE_BYTES: u64 = 64 << 20;

/// Opens `path` to read if it is a regular file: opened without blocking (a FIFO does not
/// wait for a writer) and checked on the open file, so a FIFO, device, socket or folder is
/// refused naming it, before anything is read.
pub fn open_regular(path: &str) -> Result<std::fs::File> {
    let io = |source| OutputError::Io { path: path.into(), source };
    let mut o = std::fs::OpenOptions::new();
    o.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(rustix::fs::OFlags::NONBLOCK.bits() as i32);
    }
    let file = o.open(path).map_err(io)?;
    let meta = file.metadata().map_err(io)?;
    if !meta.is_file() {
        let kind = if meta.is_dir() {
            "a folder"
        } else {
            "not a regular file (a FIFO, device or socket)"
        };
        return Err(OutputError::Format {
            path: path.into(),
            message: format!("is {kind}: turb reads regular files only"),
        });
    }
    Ok(file)
}

/// The text of the regular file `path` ([`open_regular`]), read through a bound of
/// `max_bytes` (a size from the file system is not trusted); more is an error naming the
/// file, the bound and `what` set it, as is text that is not UTF-8.
pub fn read_text(path: &str, max_bytes: u64, what: &str) -> Result<String> {
    use std::io::Read;
    let io = |source| OutputError::Io { path: path.into(), source };
    let mut bytes = Vec::new();
    open_regular(path)?.take(max_bytes + 1).read_to_end(&mut bytes).map_err(io)?;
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

/// At most [`QUOTE_CHARS`] characters of `text` (an input cell quoted in a message), with
/// `...` where it was cut: an error never prints a whole line of a file.
pub fn quoted(text: &str) -> String {
    match text.char_indices().nth(QUOTE_CHARS) {
        None => text.to_string(),
        Some((i, _)) => format!("{}...", &text[..i]),
    }
}

/// Characters of an input value an error message quotes.
pub const QUOTE_CHARS: usize = 24;

/// Physical memory from `/proc/meminfo` (`MemTotal`), bytes.
pub fn machine_memory_bytes() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    kib_field(&text, "MemTotal:")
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
    Ok(grid_samples(duration_s, dt_s, (duration_name, dt_name))?)
}

/// [`sample_count`] with the parameter error itself: what [`RecordOptions`](crate::RecordOptions)
/// gives every front end.
pub fn grid_samples(
    duration_s: f64,
    dt_s: f64,
    (duration_name, dt_name): (&str, &str),
) -> std::result::Result<usize, InvalidParameter> {
    turb_names::positive(dt_name.to_string(), dt_s)?;
    turb_names::positive(duration_name.to_string(), duration_s)?;
    let steps = (duration_s / dt_s).round();
    if !(steps.is_finite() && steps < MAX_SAMPLES && steps < usize::MAX as f64) {
        return Err(InvalidParameter::new(
            duration_name.to_string(),
            format!(
                "at most 2^53 samples at {dt_name} {} s (a time grid's count; it gives {steps:.3e})",
                number(dt_s)
            ),
            number(duration_s),
        ));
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
        assert!(e.contains("--duration must be") && e.contains("got 1e308"), "{e}");
        assert!(e.contains("2^53") && e.contains("--dt 0.01 s"), "{e}");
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

    #[test]
    fn the_control_group_path_and_its_least_limit_are_read() {
        let v1 = "9:name=systemd:/\n4:memory:/a/b\n0::/u/v\n";
        assert_eq!(cgroup_path(v1, false).as_deref(), Some("/a/b"));
        assert_eq!(cgroup_path(v1, true).as_deref(), Some("/u/v"));
        assert_eq!(cgroup_path("1:cpu:/\n", true), None);
        // v2 limits along the path: the least counts, `max` is no limit.
        let files: std::collections::BTreeMap<&str, &str> = [
            ("/r/memory.max", "max\n"),
            ("/r/u/memory.max", "3000000000\n"),
            ("/r/u/v/memory.max", "max"),
            ("/r/u/v/memory.current", "1000\n"),
        ]
        .into_iter()
        .collect();
        let read = |p: String| files.get(p.as_str()).map(|s| s.to_string());
        assert_eq!(
            least_limit("/r", "/u/v", "memory.max", "memory.current", &read),
            Some((3_000_000_000, 1000))
        );
        assert_eq!(least_limit("/r", "/", "memory.max", "memory.current", &read), None);
        // v1's "unlimited" is a number near 2^63.
        let v1_files = |p: String| {
            (p == "/m/x/memory.limit_in_bytes").then(|| "9223372036854771712".to_string())
        };
        assert_eq!(
            least_limit("/m", "/x", "memory.limit_in_bytes", "memory.usage_in_bytes", &v1_files),
            None
        );
    }

    /// Under an address-space limit (set in a child process), the default cap is three
    /// quarters of what the limit leaves, and names it; a larger `--max-memory` is held to it.
    #[cfg(target_os = "linux")]
    #[test]
    fn the_address_space_limit_sets_the_default_cap() {
        use std::os::unix::process::CommandExt;
        let limit: u64 = 3 << 30;
        let mut cmd = std::process::Command::new(std::env::current_exe().unwrap());
        cmd.args([
            "--exact",
            "limits::tests::child_report_cap",
            "--ignored",
            "--nocapture",
            "--test-threads",
            "1",
        ]);
        // SAFETY: setrlimit is async-signal-safe; nothing else runs between fork and exec.
        unsafe {
            cmd.pre_exec(move || {
                let r = rustix::process::Rlimit { current: Some(limit), maximum: Some(limit) };
                rustix::process::setrlimit(rustix::process::Resource::As, r)
                    .map_err(std::io::Error::from)
            });
        }
        let out = cmd.env("TURB_LIMITS_CHILD", "1").output().unwrap();
        let said = String::from_utf8_lossy(&out.stdout);
        let line =
            said.lines().find_map(|l| l.split_once("CAP ")).unwrap_or_else(|| panic!("{said}")).1;
        let f: Vec<&str> = line.split_whitespace().collect();
        let f = [""].into_iter().chain(f).collect::<Vec<_>>();
        let (cap, mapped, held): (u64, u64, u64) =
            (f[1].parse().unwrap(), f[2].parse().unwrap(), f[3].parse().unwrap());
        let want = ((limit - mapped) as f64 * LIMIT_FRACTION) as u64;
        assert!(cap <= want && cap + (64 << 20) >= want, "cap {cap}, want about {want} ({line})");
        assert_eq!(held, cap, "--max-memory above the limit is held to it");
        assert!(said.contains("address-space limit (ulimit -v) of 3.22 GB"), "{said}");
    }

    #[test]
    #[ignore = "run as a child process by the_address_space_limit_sets_the_default_cap"]
    fn child_report_cap() {
        if std::env::var("TURB_LIMITS_CHILD").is_err() {
            return;
        }
        let l = Limits::default();
        let held = Limits::new(Some("1TB")).unwrap();
        println!(
            "CAP {} {} {}",
            l.max_memory_bytes,
            mapped_bytes().unwrap(),
            held.max_memory_bytes
        );
        println!("{}", l.check("x", 1e15, "d").unwrap_err());
    }
}
