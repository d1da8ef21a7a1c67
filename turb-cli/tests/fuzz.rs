//! A fuzz test of the command line: every subcommand and every option its `--help` lists,
//! driven by random mutations of a small valid invocation with hostile values (NaN,
//! infinities, 2^64, subnormals, negative and empty values, FIFOs, devices, folders,
//! symbolic links, missing files, paths out of the folder). Each case runs under an
//! address-space limit of 4 GB, a file-size limit of 64 MB (a full disk) and a time limit,
//! with standard output closed after 256 kB, and must end:
//!
//! - with exit 0, 2 (one line on stderr, `turb: ...`) or 141 (its standard output closed);
//!   never a panic, an abort, a signal, a hang;
//! - with no file of the folder changed that the arguments did not name as an output, and
//!   on failure nothing changed or left behind at all.
//!
//! `TURB_FUZZ_CASES` sets the number of cases (default 300; the note of issue 25 gives a
//! larger run) and `TURB_FUZZ_SEED` the seed.

mod common;

use std::collections::BTreeMap;
use std::io::Read;
use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// SplitMix64: the fuzz's deterministic choices.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<'a>(&mut self, v: &[&'a str]) -> &'a str {
        v[self.below(v.len())]
    }
}

/// An option of a subcommand as its help lists it.
#[derive(Debug, Clone)]
struct Opt {
    flag: String,
    short: Option<String>,
    takes_value: bool,
    possible: Vec<String>,
}

fn help(args: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_turb")).args(args).output().unwrap();
    assert!(o.status.success(), "{args:?}");
    String::from_utf8(o.stdout).unwrap()
}

/// The subcommands `turb --help` lists (but `help`).
fn subcommands() -> Vec<String> {
    let text = help(&["--help"]);
    let section = text.split("Commands:").nth(1).unwrap().split("Options:").next().unwrap();
    section
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(String::from)
        .collect()
}

/// The options of `turb SUB -h`, each with its possible values.
fn options(sub: &str) -> Vec<Opt> {
    let text = help(&[sub, "-h"]);
    let section = text.split("Options:").nth(1).unwrap_or("");
    let mut opts: Vec<Opt> = Vec::new();
    for line in section.lines() {
        let t = line.trim_start();
        let is_opt = t.starts_with('-') && line.starts_with("  ");
        if is_opt {
            let spec = t.split("  ").next().unwrap();
            let flag = spec
                .split([',', ' '])
                .find(|w| w.starts_with("--"))
                .unwrap_or_else(|| spec.split(' ').next().unwrap())
                .to_string();
            if flag == "--help" || flag == "-h" {
                continue;
            }
            let short = spec
                .strip_prefix('-')
                .filter(|r| !r.starts_with('-'))
                .map(|r| format!("-{}", &r[..1]));
            opts.push(Opt { flag, short, takes_value: spec.contains('<'), possible: Vec::new() });
        }
        if let (Some(o), Some(p)) = (opts.last_mut(), t.split("[possible values: ").nth(1)) {
            let list = p.split(']').next().unwrap();
            o.possible = list.split(", ").map(String::from).collect();
        }
    }
    opts
}

/// A small valid invocation of each subcommand.
fn base(sub: &str) -> Vec<&'static str> {
    let v: &[&str] = match sub {
        "psd" => &["--input", "log.csv", "--nperseg", "64", "-o", "out.csv"],
        "coherence" => {
            &["--input", "log.csv", "--x", "u", "--y", "w", "--nperseg", "64", "-o", "out.csv"]
        }
        "c2d" => &["--model", "model.json", "--dt", "0.1", "-o", "out.json"],
        "gust" => {
            return [&common::SMALL_GUST[1..], &["5", "-o", "out.csv"]].concat();
        }
        "field" => {
            return [
                &["--points", "points.csv"],
                &common::SMALL_GUST[1..],
                &["5", "-o", "out.csv"],
            ]
            .concat();
        }
        "wind" => &[
            "--trajectory",
            "traj.csv",
            "--model",
            "dryden",
            "--w20",
            "15",
            "--span",
            "26",
            "-o",
            "out.csv",
        ],
        "spectrum" => return [&common::SMALL_SPECTRUM[1..], &["-o", "out.csv"]].concat(),
        "vehicle" => &["--preset", "nasa-quad", "-o", "out.json"],
        "simulate" => &[
            "--vehicle",
            "nasa-quad",
            "--gusts",
            "gusts.csv",
            "--stabilize",
            "mirror",
            "-o",
            "out.csv",
        ],
        "ceti" => {
            &["--sigma", "3", "--u0", "15", "--dt", "0.1", "--duration", "5", "-o", "out.csv"]
        }
        "ade" => &["--sigma", "3", "--u0", "15", "--dt", "0.1", "--duration", "5", "-o", "out.csv"],
        "lsim" => &["--model", "model.json", "--input", "u.csv", "-o", "out.csv"],
        "run" => &["small.toml", "-o", "outdir"],
        "hybrid" => {
            &["--sigma", "3", "--u0", "15", "--dt", "0.1", "--duration", "5", "-o", "out.csv"]
        }
        other => panic!("no base invocation for the new subcommand '{other}': add one here"),
    };
    v.to_vec()
}

const NUMBERS: &[&str] = &[
    "0",
    "1",
    "-1",
    "0.5",
    "2",
    "7",
    "100",
    "1e6",
    "1e308",
    "-1e308",
    "1e-320",
    "5e-324",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "18446744073709551615",
    "18446744073709551616",
    "-0",
    "",
    "abc",
    "1,2",
    "0x10",
    " 1",
    "1e-9",
    "65536",
];
const INPUTS: &[&str] = &[
    "log.csv",
    "u.csv",
    "gusts.csv",
    "traj.csv",
    "points.csv",
    "model.json",
    "small.toml",
    "missing.csv",
    "fifo.csv",
    "dir",
    "/dev/zero",
    "/dev/null",
    "link.csv",
    "victim.txt",
    "garbage.csv",
    "empty.csv",
    "../outside.csv",
    "nasa-quad",
    "uh60",
    "iris-plus",
    "",
    "dangling.csv",
];
const OUTPUTS: &[&str] = &[
    "out.csv",
    "out.npy",
    "out.json",
    "out.toml",
    "out.txt",
    "link.csv",
    "fifo.csv",
    "dir",
    "dir/",
    "missing/o.csv",
    "victim.csv",
    ".",
    "..",
    "/",
    "",
    "dangling.csv",
    "outdir",
    "linkdir",
    "/dev/null",
];
const COLUMNS: &[&str] = &["u", "w", "time", "missing", "u,w", "u,u", "", "u1"];
const SIZES: &[&str] = &["1", "1kB", "64MB", "4GiB", "1e30TB", "NaN", "", "-5", "2e9", "5 parsecs"];

fn value_for(opt: &Opt, rng: &mut Rng) -> String {
    let name = opt.flag.trim_start_matches('-');
    if !opt.possible.is_empty() && rng.below(5) > 0 {
        return opt.possible[rng.below(opt.possible.len())].clone();
    }
    let pool: &[&str] = match name {
        "o" | "output" | "out" | "diagnostics" => OUTPUTS,
        "input" | "model" | "gusts" | "trajectory" | "from" | "vehicle" | "preset" => INPUTS,
        "columns" | "x" | "y" => COLUMNS,
        "max-memory" => SIZES,
        "common-noise" => {
            &["gust", "ceti", "wind", "hybrid", "sources.gust", "", "\u{e9}x", "s p a c e"]
        }
        "discrete-gust" => &["w:3:80:5", "w:3:80", "q:1:1:1", "u:NaN:1:1", "w:1e308:1e-308:0", ""],
        _ => NUMBERS,
    };
    rng.pick(pool).to_string()
}

/// A mutated invocation of `sub`: one to three options given a hostile value (or added, if
/// absent), dropped, or (rarely) repeated.
fn case(sub: &str, opts: &[Opt], rng: &mut Rng) -> Vec<String> {
    let mut args: Vec<String> = base(sub).into_iter().map(String::from).collect();
    for _ in 0..1 + rng.below(3) {
        let opt = &opts[rng.below(opts.len())];
        let at = args.iter().position(|a| *a == opt.flag || Some(a) == opt.short.as_ref());
        let roll = rng.below(20);
        match at {
            Some(i) if roll < 3 => {
                let width = if opt.takes_value && i + 1 < args.len() { 2 } else { 1 };
                args.drain(i..i + width);
            }
            Some(i) if roll < 19 && opt.takes_value && i + 1 < args.len() => {
                args[i + 1] = value_for(opt, rng);
            }
            Some(_) if roll < 19 => {}
            _ => {
                args.push(opt.flag.clone());
                if opt.takes_value {
                    args.push(value_for(opt, rng));
                }
            }
        }
    }
    if sub == "run" && rng.below(4) == 0 {
        args[0] = rng.pick(INPUTS).to_string();
    }
    let mut full = vec![sub.to_string()];
    full.extend(args);
    full
}

fn fixture(d: &Path) {
    let w = |n: &str, t: &str| std::fs::write(d.join(n), t).unwrap();
    let mut log = String::from("time,u,w\n");
    let mut u = String::from("time,u1\n");
    let mut gusts = String::from("time,u,v,w,p,q,r\n");
    let mut traj = String::from("time,height,airspeed,phi,theta,psi\n");
    for k in 0..200 {
        let t = k as f64 * 0.01;
        log.push_str(&format!("{t},{},{}\n", (k as f64 * 0.3).sin(), k % 5));
        u.push_str(&format!("{t},{}\n", (k % 3) as f64));
        gusts.push_str(&format!("{t},1,0,0.5,0,0,0\n"));
        traj.push_str(&format!("{t},20,15,0,0,0\n"));
    }
    w("log.csv", &log);
    w("u.csv", &u);
    w("gusts.csv", &gusts);
    w("traj.csv", &traj);
    w("points.csv", "name,x,y,z\nfr,3,3,0\nrl,-3,-3,0\nfl,3,-3,0\nrr,-3,3,0\n");
    w("model.json", r#"{"a": [[-1.0]], "b": [[1.0]], "c": [[1.0]], "d": [[0.0]]}"#);
    w("small.toml", &common::SMALL_SCENARIO.replace("DURATION", "2.0"));
    w("victim.txt", "precious\n");
    w("victim.csv", "time,u\n0,1\n");
    w("garbage.csv", "\u{1}\u{2} not a table");
    w("empty.csv", "");
    std::fs::create_dir(d.join("dir")).unwrap();
    std::fs::create_dir(d.join("mine")).unwrap();
    w("mine/notes.txt", "mine");
    std::os::unix::fs::symlink("victim.txt", d.join("link.csv")).unwrap();
    std::os::unix::fs::symlink("mine", d.join("linkdir")).unwrap();
    std::os::unix::fs::symlink("absent-target", d.join("dangling.csv")).unwrap();
    assert!(Command::new("mkfifo").arg(d.join("fifo.csv")).status().unwrap().success());
}

fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(d: &Path, prefix: &str, out: &mut BTreeMap<String, Vec<u8>>) {
        for e in std::fs::read_dir(d).unwrap() {
            let e = e.unwrap();
            let rel = format!("{prefix}{}", e.file_name().to_string_lossy());
            let t = e.file_type().unwrap();
            if t.is_symlink() {
                out.insert(
                    rel,
                    std::fs::read_link(e.path()).unwrap().to_string_lossy().as_bytes().to_vec(),
                );
            } else if t.is_dir() {
                out.insert(format!("{rel}/"), Vec::new());
                walk(&e.path(), &format!("{rel}/"), out);
            } else if t.is_file() {
                out.insert(rel, std::fs::read(e.path()).unwrap());
            } else {
                out.insert(rel, b"(special)".to_vec());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, "", &mut out);
    out
}

struct Ended {
    code: Option<i32>,
    signal: Option<i32>,
    stderr: String,
    timed_out: bool,
}

const TIME_LIMIT: Duration = Duration::from_secs(120);

fn run_case(dir: &Path, args: &[String]) -> Ended {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_turb"));
    cmd.args(args).current_dir(dir).stdin(Stdio::null()).stdout(Stdio::piped());
    cmd.stderr(Stdio::piped());
    // SAFETY: only async-signal-safe calls between fork and exec.
    unsafe {
        cmd.pre_exec(|| {
            use rustix::process::{Resource, Rlimit, setrlimit};
            let limit = |r, b| setrlimit(r, Rlimit { current: Some(b), maximum: Some(b) });
            libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
            limit(Resource::As, 4 << 30)?;
            limit(Resource::Fsize, 64 << 20)?;
            Ok(())
        });
    }
    let mut child = cmd.spawn().unwrap();
    let mut stdout = child.stdout.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut buf = vec![0u8; 256 << 10];
        let mut got = 0;
        while got < buf.len() {
            match stdout.read(&mut buf[got..]) {
                Ok(0) | Err(_) => break,
                Ok(n) => got += n,
            }
        }
        // dropped here: a longer stream sees a closed pipe
    });
    let mut stderr = child.stderr.take().unwrap();
    let err_reader = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = (&mut stderr).take(64 << 10).read_to_end(&mut s);
        String::from_utf8_lossy(&s).into_owned()
    });
    let t0 = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break Some(s);
        }
        if t0.elapsed() > TIME_LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let _ = reader.join();
    let stderr = err_reader.join().unwrap();
    use std::os::unix::process::ExitStatusExt;
    Ended {
        code: status.and_then(|s| s.code()),
        signal: status.and_then(|s| s.signal()),
        stderr,
        timed_out: status.is_none(),
    }
}

/// The fixture's entries the arguments may change: those named after an output option, and
/// `results/` (the default folder of `turb run`).
fn named_outputs(args: &[String]) -> Vec<String> {
    let mut out = vec!["results".to_string()];
    for w in args.windows(2) {
        if ["-o", "--output", "--out", "--diagnostics"].contains(&w[0].as_str()) {
            out.push(w[1].trim_end_matches('/').to_string());
        }
    }
    out
}

/// What went wrong with one case, if anything.
fn judge(
    args: &[String],
    before: &BTreeMap<String, Vec<u8>>,
    dir: &Path,
    e: &Ended,
) -> Option<String> {
    if e.timed_out {
        return Some(format!("no end within {TIME_LIMIT:?}"));
    }
    if let Some(s) = e.signal {
        return Some(format!("killed by signal {s}: {}", e.stderr));
    }
    if e.stderr.contains("panicked") {
        return Some(format!("panic: {}", e.stderr));
    }
    let code = e.code.unwrap_or(-1);
    if ![0, 2, 141].contains(&code) {
        return Some(format!("exit {code}: {}", e.stderr));
    }
    if code == 2 && !(e.stderr.starts_with("turb: ") && e.stderr.trim_end().lines().count() == 1) {
        return Some(format!("exit 2 without one line: {:?}", e.stderr));
    }
    let after = snapshot(dir);
    let outputs = named_outputs(args);
    let may_change = |k: &str| {
        let top = k.trim_end_matches('/').split('/').next().unwrap_or("");
        code == 0
            && outputs
                .iter()
                .any(|o| o == top || o.starts_with(&format!("{top}/")) || k.starts_with(o.as_str()))
    };
    for (k, v) in before {
        if after.get(k) != Some(v) && !may_change(k) {
            return Some(format!("{k} changed or went (exit {code})"));
        }
    }
    for k in after.keys().filter(|k| !before.contains_key(*k)) {
        if !may_change(k) {
            return Some(format!("{k} appeared (exit {code})"));
        }
    }
    None
}

#[test]
fn every_subcommand_and_option_survives_hostile_values() {
    let cases: usize =
        std::env::var("TURB_FUZZ_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(300);
    let seed: u64 = std::env::var("TURB_FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(25);
    let subs = subcommands();
    assert!(subs.len() >= 12, "{subs:?}");
    let opts: BTreeMap<String, Vec<Opt>> = subs.iter().map(|s| (s.clone(), options(s))).collect();
    let workers = 2;
    let failures = std::sync::Mutex::new(Vec::new());
    let counts = std::sync::Mutex::new(BTreeMap::<i32, usize>::new());
    std::thread::scope(|scope| {
        for w in 0..workers {
            let (subs, opts, failures, counts) = (&subs, &opts, &failures, &counts);
            scope.spawn(move || {
                let mut rng = Rng(seed.wrapping_mul(1_000_003).wrapping_add(w as u64));
                for i in (w..cases).step_by(workers) {
                    let sub = &subs[i % subs.len()];
                    let args = case(sub, &opts[sub], &mut rng);
                    let tmp = tempfile::tempdir().unwrap();
                    fixture(tmp.path());
                    let before = snapshot(tmp.path());
                    let ended = run_case(tmp.path(), &args);
                    *counts.lock().unwrap().entry(ended.code.unwrap_or(-1)).or_default() += 1;
                    if std::env::var("TURB_FUZZ_SHOW").is_ok() {
                        eprintln!(
                            "CASE turb {} => {:?} {}",
                            args.join(" "),
                            ended.code,
                            ended.stderr.trim_end()
                        );
                    }
                    if let Some(why) = judge(&args, &before, tmp.path(), &ended) {
                        failures.lock().unwrap().push(format!("turb {}: {why}", args.join(" ")));
                    }
                }
            });
        }
    });
    let failures = failures.into_inner().unwrap();
    let counts = counts.into_inner().unwrap();
    eprintln!("fuzz: {cases} cases, exit codes {counts:?}");
    assert!(
        failures.is_empty(),
        "{} of {cases} cases failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    // The cases reach past the argument parser: some succeed, some are refused.
    assert!(counts.get(&0).copied().unwrap_or(0) > cases / 10, "{counts:?}");
    assert!(counts.get(&2).copied().unwrap_or(0) > cases / 10, "{counts:?}");
}
