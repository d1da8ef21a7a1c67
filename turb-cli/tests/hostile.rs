//! The command line against a hostile or careless user: symbolic links planted at output,
//! temporary, lock and staging names; the memory cap under an address-space limit; inputs
//! that would block; signals; a full disk (`RLIMIT_FSIZE`); scenarios that reach outside
//! their folder; options that used to be accepted silently. Every case ends in exit 2 (or
//! 130 for a signal) with nothing of the user's touched.

mod common;

use std::collections::BTreeMap;
use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Every entry below `dir` (links as their target text, not followed) with its bytes.
fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(d: &Path, prefix: &str, out: &mut BTreeMap<String, Vec<u8>>) {
        for e in std::fs::read_dir(d).unwrap() {
            let e = e.unwrap();
            let rel = format!("{prefix}{}", e.file_name().to_string_lossy());
            let t = e.file_type().unwrap();
            if t.is_symlink() {
                let target = std::fs::read_link(e.path()).unwrap();
                out.insert(format!("{rel} ->"), target.to_string_lossy().as_bytes().to_vec());
            } else if t.is_dir() {
                out.insert(format!("{rel}/"), Vec::new());
                walk(&e.path(), &format!("{rel}/"), out);
            } else if t.is_file() {
                out.insert(rel, std::fs::read(e.path()).unwrap());
            } else {
                out.insert(format!("{rel} (special)"), Vec::new());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, "", &mut out);
    out
}

/// Resource limits for a child `turb`.
#[derive(Clone, Copy, Default)]
struct Rlimits {
    /// `RLIMIT_AS`, bytes (`ulimit -v`).
    address_space: Option<u64>,
    /// `RLIMIT_FSIZE`, bytes: writes past it fail with EFBIG (SIGXFSZ ignored): a full disk.
    file_size: Option<u64>,
}

fn command(dir: &Path, args: &[&str], limits: Rlimits) -> Command {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_turb"));
    cmd.args(args).current_dir(dir).stdin(Stdio::null());
    // SAFETY: between fork and exec only async-signal-safe calls: setrlimit and signal.
    unsafe {
        cmd.pre_exec(move || {
            use rustix::process::{Resource, Rlimit, setrlimit};
            if let Some(b) = limits.address_space {
                setrlimit(Resource::As, Rlimit { current: Some(b), maximum: Some(b) })?;
            }
            if let Some(b) = limits.file_size {
                libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
                setrlimit(Resource::Fsize, Rlimit { current: Some(b), maximum: Some(b) })?;
            }
            Ok(())
        });
    }
    cmd
}

fn run(dir: &Path, args: &[&str], limits: Rlimits) -> Output {
    command(dir, args, limits).output().unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// Exit 2, one line on stderr containing every needle, nothing on stdout.
fn assert_refused(o: &Output, args: &[&str], needles: &[&str]) {
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: '{err}' lacks '{n}'");
    }
    assert!(o.stdout.is_empty(), "{args:?}");
}

const GUST: [&str; 14] = common::SMALL_GUST;

/// The CETI options of `turb ceti`, `turb ade` and `turb hybrid`: 1 s at 0.1 s.
const CETI: [&str; 8] = ["--sigma", "3", "--u0", "15", "--dt", "0.1", "--duration", "1"];

/// `head`, then the CETI options, then `tail`.
fn ceti<'a>(head: &[&'a str], tail: &[&'a str]) -> Vec<&'a str> {
    [head, &CETI[..], tail].concat()
}

/// A Dryden spectrum's options (`turb spectrum`).
const SPECTRUM: [&str; 13] = common::SMALL_SPECTRUM;

fn gust(duration: &'static str, out: &'static str) -> Vec<&'static str> {
    let mut v = GUST.to_vec();
    v.extend([duration, "-o", out]);
    v
}

/// The small study of `common::small_scenario`, its duration a placeholder.
const SCENARIO: &str = common::SMALL_SCENARIO;

fn scenario(dir: &Path, name: &str, duration: f64) {
    std::fs::write(dir.join(name), SCENARIO.replace("DURATION", &format!("{duration:?}"))).unwrap();
}

/// A small signal, a model, a trajectory, a victim and a folder of the user's.
fn fixture() -> tempfile::TempDir {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let mut log = String::from("time,u,w\n");
    for k in 0..300 {
        log.push_str(&format!("{},{},{}\n", k as f64 * 0.01, (k as f64 * 0.3).sin(), k % 5));
    }
    std::fs::write(d.join("log.csv"), log).unwrap();
    let mut traj = String::from("time,height,airspeed,phi,theta,psi\n");
    for k in 0..50 {
        traj.push_str(&format!("{},20,15,0,0,0\n", k as f64 * 0.1));
    }
    std::fs::write(d.join("traj.csv"), traj).unwrap();
    std::fs::write(
        d.join("model.json"),
        r#"{"a": [[-1.0]], "b": [[1.0]], "c": [[1.0]], "d": [[0.0]]}"#,
    )
    .unwrap();
    std::fs::write(d.join("victim.txt"), "the user's precious bytes\n").unwrap();
    std::fs::create_dir(d.join("mine")).unwrap();
    std::fs::write(d.join("mine/notes.txt"), "mine").unwrap();
    std::fs::create_dir(d.join("shared")).unwrap();
    tmp
}

#[test]
fn a_link_planted_at_the_old_temporary_name_is_never_followed() {
    let tmp = fixture();
    let d = tmp.path();
    // The reproducer: a link at `.g.csv.<pid>.tmp`, the pid known by `exec`.
    let cmd = format!(
        "ln -s ../victim.txt shared/.g.csv.$$.tmp; exec {} {} -o shared/g.csv",
        env!("CARGO_BIN_EXE_turb"),
        GUST.join(" ") + " 5"
    );
    let o = Command::new("sh").args(["-c", &cmd]).current_dir(d).output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert_eq!(
        std::fs::read_to_string(d.join("victim.txt")).unwrap(),
        "the user's precious bytes\n"
    );
    let written = std::fs::read_to_string(d.join("shared/g.csv")).unwrap();
    assert!(written.starts_with("time,u,v,w,p,q,r\n") && written.lines().count() == 52);
    // Only the output and the planted link (not ours: left alone) are in the folder.
    let names: Vec<String> = snapshot(&d.join("shared")).into_keys().collect();
    assert_eq!(names.len(), 2, "{names:?}");
    assert!(names.iter().any(|n| n.ends_with(".tmp ->")) && names.contains(&"g.csv".to_string()));
}

#[test]
fn every_output_path_refuses_a_symbolic_link_and_leaves_its_target() {
    let tmp = fixture();
    let d = tmp.path();
    std::os::unix::fs::symlink("victim.txt", d.join("link.csv")).unwrap();
    std::os::unix::fs::symlink("victim.txt", d.join("link.json")).unwrap();
    std::os::unix::fs::symlink("mine", d.join("linkdir")).unwrap();
    let before = snapshot(d);
    let cases: Vec<Vec<&str>> = vec![
        gust("1", "link.csv"),
        [&SPECTRUM[..], &["-o", "link.csv"]].concat(),
        vec!["psd", "--input", "log.csv", "--nperseg", "64", "-o", "link.csv"],
        [&common::LOG_COHERENCE[..], &["-o", "link.csv"]].concat(),
        vec!["c2d", "--model", "model.json", "--dt", "0.1", "-o", "link.json"],
        vec!["lsim", "--model", "model.json", "--input", "log.csv", "-o", "link.csv"],
        vec!["vehicle", "--preset", "nasa-quad", "-o", "link.json"],
        ceti(&["ceti"], &["-o", "link.csv"]),
        ceti(&["ade"], &["-o", "link.csv"]),
        ceti(&["ade"], &["--diagnostics", "link.json", "-o", "a.csv"]),
        vec![
            "wind",
            "--trajectory",
            "traj.csv",
            "--model",
            "dryden",
            "--w20",
            "15",
            "--span",
            "26",
            "-o",
            "link.csv",
        ],
    ];
    for args in &cases {
        let o = run(d, args, Rlimits::default());
        assert_refused(&o, args, &["symbolic link"]);
    }
    let mut sim =
        vec!["simulate", "--vehicle", "nasa-quad", "--gusts", "g.csv", "--stabilize", "mirror"];
    sim.extend(["-o", "link.csv"]);
    let made = run(d, &gust("2", "g.csv"), Rlimits::default());
    assert!(made.status.success());
    assert_refused(&run(d, &sim, Rlimits::default()), &sim, &["symbolic link"]);
    std::fs::remove_file(d.join("g.csv")).unwrap();
    // A study's output folder named through a link to a folder of the user's: refused.
    scenario(d, "s.toml", 2.0);
    let args = ["run", "s.toml", "-o", "linkdir"];
    assert_refused(&run(d, &args, Rlimits::default()), &args, &["not an output of turb"]);
    std::fs::remove_file(d.join("s.toml")).unwrap();
    assert!(snapshot(d) == before, "nothing of the user's changed, nothing left behind");
}

#[test]
fn the_lock_is_never_a_users_file_and_never_a_link() {
    let tmp = fixture();
    let d = tmp.path();
    scenario(d, "s.toml", 2.0);
    std::fs::write(d.join("out.lock"), "my lock notes\n").unwrap();
    let o = run(d, &["run", "s.toml", "-o", "out"], Rlimits::default());
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(std::fs::read_to_string(d.join("out.lock")).unwrap(), "my lock notes\n");
    std::fs::remove_file(d.join("out.lock")).unwrap();
    let elsewhere = d.join("mine/created_by_turb");
    std::os::unix::fs::symlink(&elsewhere, d.join("out.lock")).unwrap();
    let before = snapshot(d);
    let args = ["run", "s.toml", "-o", "out"];
    assert_refused(&run(d, &args, Rlimits::default()), &args, &["out.lock", "symbolic link"]);
    assert!(!elsewhere.exists(), "nothing created through the link");
    assert!(snapshot(d) == before);
}

#[test]
fn leftovers_go_only_as_their_markers_list_and_links_are_skipped() {
    let tmp = fixture();
    let d = tmp.path();
    scenario(d, "s.toml", 2.0);
    // The reproducer: a link named like a staging folder, to a folder of the user's.
    std::os::unix::fs::symlink(d.join("mine"), d.join("out.partial-3")).unwrap();
    std::os::unix::fs::symlink(d.join("mine"), d.join("out.partial-77-abcdefgh")).unwrap();
    // A killed run's staging folder that the user put a file into.
    let left = d.join("out.partial-12-AbCd1234");
    std::fs::create_dir(&left).unwrap();
    std::fs::write(left.join(".turb-partial"), "a.csv\nsub/\nsub/b.csv\n").unwrap();
    std::fs::write(left.join("a.csv"), "1").unwrap();
    std::fs::create_dir(left.join("sub")).unwrap();
    std::fs::write(left.join("sub/b.csv"), "2").unwrap();
    std::fs::write(left.join("user.txt"), "mine").unwrap();
    // An old output swapped out by a killed run, holding a file its marker does not list.
    let old = d.join("out.old-5");
    std::fs::create_dir(&old).unwrap();
    let marker = r#"{"tool": "turb", "format": 1, "label": "x", "files": ["x.csv"]}"#;
    std::fs::write(old.join(".turb-output"), marker).unwrap();
    std::fs::write(old.join("x.csv"), "x").unwrap();
    std::fs::write(old.join("mine.txt"), "mine").unwrap();
    let mine = snapshot(&d.join("mine"));
    let o = run(d, &["run", "s.toml", "-o", "out"], Rlimits::default());
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(snapshot(&d.join("mine")) == mine, "the linked folder untouched");
    assert!(d.join("out.partial-3").is_symlink() && d.join("out.partial-77-abcdefgh").is_symlink());
    let left_now: Vec<String> = snapshot(&left).into_keys().collect();
    assert_eq!(left_now, ["user.txt"], "the listed files and folder went, the user's stayed");
    let old_now: Vec<String> = snapshot(&old).into_keys().collect();
    assert_eq!(old_now, ["mine.txt"]);
}

#[test]
fn a_replaced_file_keeps_its_mode() {
    use std::os::unix::fs::PermissionsExt;
    let tmp = fixture();
    let d = tmp.path();
    std::fs::write(d.join("g.csv"), "old").unwrap();
    std::fs::set_permissions(d.join("g.csv"), std::fs::Permissions::from_mode(0o640)).unwrap();
    let o = run(d, &gust("1", "g.csv"), Rlimits::default());
    assert!(o.status.success(), "{}", text(&o.stderr));
    let mode = std::fs::metadata(d.join("g.csv")).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o640);
    assert!(std::fs::read_to_string(d.join("g.csv")).unwrap().starts_with("time,u,v,w,p,q,r\n"));
}

/// The reproducers of the memory cap: each refused at once, naming the estimate.
#[test]
fn options_that_size_buffers_are_judged_before_any_allocation() {
    let tmp = fixture();
    let d = tmp.path();
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            vec![
                "--max-memory",
                "4GiB",
                "psd",
                "--input",
                "log.csv",
                "--nperseg",
                "64",
                "--nfft",
                "1073741824",
            ],
            vec!["--nfft 1073741824", "needs about", "set by --max-memory"],
        ),
        (
            [&common::LOG_COHERENCE[..], &["--nfft", "100000000", "--max-memory", "4GiB"]].concat(),
            vec!["--nfft 100000000", "needs about"],
        ),
        (
            vec!["--max-memory", "1", "vehicle", "--preset", "uh60", "--fidelity", "full"],
            vec!["needs about"],
        ),
        (
            vec!["--max-memory", "1", "c2d", "--model", "model.json", "--dt", "0.1"],
            vec!["a tenth of the memory cap"],
        ),
        (
            vec!["--max-memory", "1kB", "c2d", "--model", "model.json", "--dt", "0.1"],
            vec!["model.json (order 3) needs about"],
        ),
        (ceti(&["--max-memory", "1", "ceti"], &[]), vec!["needs about"]),
        (ceti(&["--max-memory", "1", "ade"], &[]), vec!["needs about"]),
    ];
    let mut streamed = vec!["--max-memory", "1"];
    streamed.extend(gust("1", "g.csv"));
    let mut all = cases;
    all.push((streamed, vec!["the streamed gust record needs about"]));
    for (args, needles) in &all {
        let t0 = Instant::now();
        let o = run(d, args, Rlimits::default());
        assert_refused(&o, args, needles);
        assert!(t0.elapsed() < Duration::from_secs(10), "{args:?}: {:?}", t0.elapsed());
    }
    assert!(!d.join("g.csv").exists());
}

/// Under `ulimit -v` of 6 GB (6,000,000 kB) no command aborts: what needs more is refused
/// before allocating, naming the estimate and the address-space limit.
#[test]
fn under_an_address_space_limit_nothing_aborts() {
    let tmp = fixture();
    let d = tmp.path();
    scenario(d, "long.toml", 1e7);
    let limits = Rlimits { address_space: Some(6_000_000 * 1024), file_size: None };
    let mut fft = GUST[..13].to_vec();
    fft.extend(["--method", "fft", "--duration", "300000", "-o", "big.json"]);
    fft[12] = "0.01";
    let cases: Vec<Vec<&str>> = vec![
        fft,
        vec!["psd", "--input", "log.csv", "--nperseg", "64", "--nfft", "1073741824"],
        [&common::LOG_COHERENCE[..], &["--nfft", "100000000"]].concat(),
        vec![
            "ceti",
            "--sigma",
            "3",
            "--u0",
            "15",
            "--dt",
            "0.001",
            "--duration",
            "4e4",
            "-o",
            "c.json",
        ],
        [&SPECTRUM[..], &["--points", "1000000000"]].concat(),
        vec!["run", "long.toml", "-o", "out"],
    ];
    for args in &cases {
        let o = run(d, args, limits);
        assert_refused(&o, args, &["needs about", "address-space limit (ulimit -v) of 6.14 GB"]);
    }
    let names: Vec<String> = snapshot(d).into_keys().collect();
    assert!(
        !names.iter().any(|n| n.starts_with("big") || n.starts_with("out") || n.starts_with("c."))
    );
}

/// Sends `signal` to `child` after `delay`; asserts that it ends within a second with status
/// 130 (interrupted) and returns its output.
fn signal_after(
    child: std::process::Child,
    delay: Duration,
    signal: rustix::process::Signal,
) -> Output {
    std::thread::sleep(delay);
    let t0 = Instant::now();
    rustix::process::kill_process(rustix::process::Pid::from_child(&child), signal).unwrap();
    let o = child.wait_with_output().unwrap();
    assert!(t0.elapsed() < Duration::from_secs(1), "stopped after {:?}", t0.elapsed());
    assert_eq!(o.status.code(), Some(130), "{}", text(&o.stderr));
    o
}

#[test]
fn a_signal_stops_a_stream_and_a_run_with_outputs_untouched() {
    let tmp = fixture();
    let d = tmp.path();
    // A stream of about a minute in a debug build, 140 MB of CSV: the disk check must pass
    // on a machine with little free space (the test is of the signal, not of the disk).
    let child = command(d, &gust("1e5", "g.csv"), Rlimits::default())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let o = signal_after(child, Duration::from_millis(500), rustix::process::Signal::INT);
    assert!(text(&o.stderr).contains("interrupted"));
    let before_run = snapshot(d);
    let names: Vec<&String> = before_run.keys().collect();
    assert!(!names.iter().any(|k| k.starts_with("g.csv") || k.starts_with(".g.csv")), "{names:?}");
    // A study into its existing output: SIGTERM mid-run leaves the old output whole.
    scenario(d, "s.toml", 2.0);
    let o = run(d, &["run", "s.toml", "-o", "out"], Rlimits::default());
    assert!(o.status.success());
    // A million realizations of the source: seconds of work, asked to stop between batches.
    let long = SCENARIO
        .replace("DURATION", "2.0")
        .replace("span_ft = 26.0", "span_ft = 26.0\nrealizations = 1000000");
    std::fs::write(d.join("s.toml"), long).unwrap();
    let before = snapshot(d);
    let child = command(d, &["run", "s.toml", "-o", "out"], Rlimits::default())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    signal_after(child, Duration::from_millis(700), rustix::process::Signal::TERM);
    assert!(snapshot(d) == before, "the old output whole, no staging folder, no lock");
}

#[test]
fn options_that_were_accepted_silently_are_one_line_errors() {
    let tmp = fixture();
    let d = tmp.path();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            // The reproducer named `--ceti hybrid`, now the command `turb hybrid`: the Iris
            // ADE, which maps through its own vehicle, refuses --vehicle the same way.
            // (The option is named below; here the value.)
            ceti(&["ade", "--ceti", "iris-plus", "--vehicle", "NaN"], &[]),
            "got NaN",
        ),
        (ceti(&["ade", "--ceti", "iris-plus", "--vehicle", "uh60"], &[]), "--vehicle"),
        (vec!["c2d", "--model", "model.json", "--dt", "1e-320"], "normal number"),
        (
            vec!["c2d", "--model", "model.json", "--dt", "1e-320", "--method", "tustin"],
            "normal number",
        ),
        (
            vec!["psd", "--input", "log.csv", "--columns", "u,w", "--columns", "u"],
            "'u' is named twice",
        ),
    ];
    for (args, needle) in &cases {
        assert_refused(&run(d, args, Rlimits::default()), args, &[needle]);
    }
    let full = std::fs::File::create("/dev/full").unwrap();
    for args in [vec!["help"], vec!["--help"], vec!["gust", "--help"], vec!["--version"]] {
        let o = command(d, &args, Rlimits::default())
            .stdout(full.try_clone().unwrap())
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(text(&o.stderr).contains("No space left"), "{args:?}");
    }
    // A method-PSD study with no methods (it panicked).
    let s = SCENARIO.replace("DURATION", "2.0")
        + "\n[studies.m]\nkind = \"method-psd\"\nsource = \"gust\"\nmethods = []\ncomponent = \"w\"\nduration_s = 2.0\nslope_band_hz = [1.0, 5.0]\n";
    std::fs::write(d.join("m.toml"), s).unwrap();
    let args = ["run", "m.toml", "-o", "out"];
    assert_refused(&run(d, &args, Rlimits::default()), &args, &["studies.m.methods", "empty"]);
}

#[test]
fn a_scenario_reads_only_files_in_its_own_folder() {
    let tmp = fixture();
    let d = tmp.path();
    std::fs::create_dir(d.join("s")).unwrap();
    std::fs::copy(d.join("traj.csv"), d.join("s/traj.csv")).unwrap();
    std::os::unix::fs::symlink("/etc/passwd", d.join("s/passwd.csv")).unwrap();
    std::os::unix::fs::symlink("../traj.csv", d.join("s/up.csv")).unwrap();
    let wind = |trajectory: &str| {
        SCENARIO.replace("DURATION", "2.0").replace(
            "[sources.gust]\nkind = \"theoretical\"\nmodel = \"dryden\"\nsigma_ft_s = 3.0\nlength_ft = 500.0\nairspeed_ft_s = 30.0\nspan_ft = 26.0",
            &format!("[sources.gust]\nkind = \"wind\"\ntrajectory = \"{trajectory}\"\nmodel = \"dryden\"\nw20_ft_s = 15.0\nspan_ft = 26.0"),
        )
    };
    let fine = wind("traj.csv");
    assert!(fine.contains("kind = \"wind\""));
    std::fs::write(d.join("s/fine.toml"), &fine).unwrap();
    let o = run(d, &["run", "s/fine.toml", "-o", "out"], Rlimits::default());
    assert!(o.status.success(), "{}", text(&o.stderr));
    for (name, needle) in [
        ("../traj.csv", "relative path inside the scenario's folder"),
        (&*d.join("traj.csv").to_string_lossy(), "relative path inside the scenario's folder"),
        ("passwd.csv", "leads outside the scenario's folder"),
        ("up.csv", "leads outside the scenario's folder"),
    ] {
        std::fs::write(d.join("s/bad.toml"), wind(name)).unwrap();
        let args = ["run", "s/bad.toml", "-o", "out2"];
        let o = run(d, &args, Rlimits::default());
        assert_refused(&o, &args, &[needle]);
        assert!(!text(&o.stderr).contains("root:"), "no line of the file quoted");
    }
    let vehicle = SCENARIO
        .replace("DURATION", "2.0")
        .replace("preset = \"nasa-quad\"", "file = \"../model.json\"");
    std::fs::write(d.join("s/v.toml"), vehicle).unwrap();
    let args = ["run", "s/v.toml", "-o", "out2"];
    assert_refused(&run(d, &args, Rlimits::default()), &args, &["vehicles.quad.file"]);
}

/// A full disk at every few hundred bytes of a streamed file and of a study's folder: exit
/// 2, the old file or folder whole, nothing left behind.
#[test]
fn a_full_disk_at_any_point_leaves_the_old_output_whole() {
    let tmp = fixture();
    let d = tmp.path();
    let o = run(d, &gust("30", "g.csv"), Rlimits::default());
    assert!(o.status.success());
    let full_size = std::fs::metadata(d.join("g.csv")).unwrap().len();
    std::fs::write(d.join("g.csv"), "the previous record\n").unwrap();
    let before = snapshot(d);
    let levels = 40;
    for k in 0..levels {
        let limit = 1 + full_size * k / levels;
        let limits = Rlimits { file_size: Some(limit), address_space: None };
        let args = gust("30", "g.csv");
        let o = run(d, &args, limits);
        assert_refused(&o, &args, &["g.csv", "File too large"]);
        assert!(snapshot(d) == before, "limit {limit} B: the old file whole, no temporary left");
    }
    scenario(d, "s.toml", 2.0);
    let o = run(d, &["run", "s.toml", "-o", "out"], Rlimits::default());
    assert!(o.status.success());
    let largest = snapshot(&d.join("out")).values().map(Vec::len).max().unwrap() as u64;
    scenario(d, "s.toml", 3.0);
    let before = snapshot(d);
    for k in 0..20u64 {
        let limits = Rlimits { file_size: Some(1 + largest * k / 20), address_space: None };
        let args = ["run", "s.toml", "-o", "out"];
        let o = run(d, &args, limits);
        assert_refused(&o, &args, &["File too large"]);
        assert!(snapshot(d) == before, "file-size limit {k}: the old output whole, nothing left");
    }
}
