//! `turb run` under SIGKILL and with two runs into one folder; the memory cap failing fast;
//! standard output closed or full; streamed records equal to the library's; subnormal values
//! written compactly.

mod common;
use std::collections::BTreeMap;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const SCENARIO: &str = r#"
[scenario]
name = "kill"
title = "kill test"
dt_s = 0.02
duration_s = 60.0
seed = SEED

[sources.gust]
kind = "theoretical"
model = "von-karman"
method = "exact"
sigma_ft_s = 3.0
length_ft = 500.0
airspeed_ft_s = 30.0
span_ft = 26.0

[vehicles.quad]
preset = "nasa-quad"

[simulations.sim]
vehicle = "quad"
source = "gust"

[figures.psd]
kind = "psd"
title = "PSD"
series = ["gust", "sim"]
"#;

fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut out = BTreeMap::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let e = e.unwrap();
        out.insert(e.file_name().to_string_lossy().into_owned(), std::fs::read(e.path()).unwrap());
    }
    out
}

fn siblings(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn spawn_run(dir: &Path, scenario: &str, out: &str) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_turb"))
        .args(["run", scenario, "-o", out])
        .current_dir(dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Two scenario files differing in their seed, and the output of each run alone.
fn two_studies(dir: &Path) -> [BTreeMap<String, Vec<u8>>; 2] {
    for (i, seed) in [(0, "1"), (1, "2")] {
        std::fs::write(dir.join(format!("s{i}.toml")), SCENARIO.replace("SEED", seed)).unwrap();
    }
    [0, 1].map(|i| {
        let out = format!("ref{i}");
        let o = spawn_run(dir, &format!("s{i}.toml"), &out).wait_with_output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let snap = snapshot(&dir.join(&out));
        std::fs::remove_dir_all(dir.join(&out)).unwrap();
        snap
    })
}

#[test]
fn sigkill_during_turb_run_leaves_the_old_or_the_new_folder_whole() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let refs = two_studies(d);
    assert!(refs[0] != refs[1] && refs[0].len() == refs[1].len());
    let o = spawn_run(d, "s0.toml", "out").wait_with_output().unwrap();
    assert!(o.status.success());
    let t0 = Instant::now();
    spawn_run(d, "s1.toml", "probe").wait().unwrap();
    let life = t0.elapsed();
    std::fs::remove_dir_all(d.join("probe")).unwrap();
    let kills = 40;
    let mut which = [0usize; 2];
    let kill_after = |delay: Duration, which: &mut [usize; 2]| {
        let previous = if snapshot(&d.join("out")) == refs[0] { 0 } else { 1 };
        let mut child = spawn_run(d, &format!("s{}.toml", 1 - previous), "out");
        std::thread::sleep(delay);
        let _ = child.kill();
        let _ = child.wait();
        let now = snapshot(&d.join("out"));
        let is = refs.iter().position(|r| *r == now);
        assert!(is.is_some(), "killed after {delay:?}: the folder is neither study whole");
        which[is.unwrap()] += 1;
        is != Some(previous)
    };
    for k in 0..kills {
        kill_after(life.mul_f64(1.5 * k as f64 / kills as f64), &mut which);
    }
    // On a loaded machine a run can outlast the probe: give some kills time to land after
    // a swap (a swap is seen as the other study in the folder).
    for extra in 2..12 {
        if which[0] > 0 && which[1] > 0 {
            break;
        }
        kill_after(life.mul_f64(extra as f64), &mut which);
    }
    // A later run removes what the killed ones left, and replaces the folder.
    let o = spawn_run(d, "s1.toml", "out").wait_with_output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(snapshot(&d.join("out")) == refs[1]);
    assert_eq!(siblings(d), ["out", "s0.toml", "s1.toml"], "no staging folder or lock left");
    assert!(which[0] > 0 && which[1] > 0, "kills before and after a swap: {which:?}");
}

#[test]
fn two_runs_into_one_folder_one_wins_whole_the_other_names_the_lock() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let refs = two_studies(d);
    let mut locked = 0;
    for _ in 0..3 {
        let a = spawn_run(d, "s0.toml", "out");
        let b = spawn_run(d, "s1.toml", "out");
        let (a, b) = (a.wait_with_output().unwrap(), b.wait_with_output().unwrap());
        for o in [&a, &b] {
            let err = String::from_utf8_lossy(&o.stderr);
            match o.status.code() {
                Some(0) => assert!(err.is_empty(), "{err}"),
                Some(2) => {
                    assert!(err.contains("out.lock") && err.contains("another turb run"), "{err}");
                    assert_eq!(err.trim_end().lines().count(), 1);
                    locked += 1;
                }
                other => panic!("exit {other:?}: {err}"),
            }
        }
        assert!(a.status.success() || b.status.success(), "one of them wins");
        let now = snapshot(&d.join("out"));
        assert!(refs.contains(&now), "the folder is one study whole");
        assert_eq!(siblings(d), ["out", "s0.toml", "s1.toml"]);
    }
    assert!(locked > 0, "the runs overlapped at least once");
}

#[test]
fn a_request_beyond_the_memory_cap_fails_at_once_with_the_estimate() {
    // 1e11 samples held whole: about 30 TB, refused before any allocation.
    let t0 = Instant::now();
    let mut args = vec!["gust", "--method", "fft", "--dt", "0.01", "--duration", "1e9"];
    args.extend(common::TABLE2);
    let (code, _, err) = common::turb(&args);
    let took = t0.elapsed();
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("needs about 30.3 TB") && err.contains("100000000001 samples"), "{err}");
    assert!(err.contains("--max-memory"), "{err}");
    // A generous bound: the refusal is arithmetic, the run it replaces takes hours.
    assert!(took < Duration::from_secs(2), "took {took:?}");
    // --max-memory moves the cap both ways.
    let mut small = vec!["--max-memory", "1MB", "gust", "--method", "fft", "--dt", "0.01"];
    small.extend(["--duration", "100"]);
    small.extend(common::TABLE2);
    let (code, _, err) = common::turb(&small);
    assert_eq!(code, 2);
    assert!(
        err.contains("10001 samples") && err.contains("1.00 MB (set by --max-memory)"),
        "{err}"
    );
    let (code, out, err) = common::turb(&small[2..]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().count(), 10002);
}

#[test]
fn a_closed_pipe_ends_quietly_and_a_full_disk_is_an_error() {
    let mut args = vec!["gust", "--dt", "0.01", "--duration", "10000"];
    args.extend(common::TABLE2);
    let mut child = Command::new(env!("CARGO_BIN_EXE_turb"))
        .args(&args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    {
        use std::io::Read;
        let mut first = [0u8; 64];
        child.stdout.as_mut().unwrap().read_exact(&mut first).unwrap();
        assert!(first.starts_with(b"time,u,v,w,p,q,r\n0,"));
    }
    drop(child.stdout.take()); // the reader goes away, as `head` does
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(141), "the status of a SIGPIPE death");
    assert!(o.stderr.is_empty(), "{}", String::from_utf8_lossy(&o.stderr));
    let full = std::fs::File::create("/dev/full").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_turb")).args(&args).stdout(full).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("<stdout>") && err.contains("No space left"), "{err}");
}

#[test]
fn streamed_records_equal_the_librarys_in_csv_and_npy() {
    use turb::filters::{GustConfig, Method};
    use turb::spectra::Model;
    let tmp = tempfile::tempdir().unwrap();
    // 200001 samples: more than three streaming blocks, the last one partial.
    let (dt, n) = (0.01, 200_001);
    let p = common::table2_params();
    let lib = GustConfig::new(Model::VonKarman, p, 15.0, dt)
        .method(Method::Tustin)
        .seed(4)
        .check()
        .unwrap()
        .generate(n, 0)
        .unwrap();
    for ext in ["csv", "npy"] {
        let out = tmp.path().join(format!("g.{ext}"));
        let mut args = vec!["gust", "--method", "tustin", "--seed", "4", "--dt", "0.01"];
        args.extend(["--duration", "2000", "-o", out.to_str().unwrap()]);
        args.extend(common::TABLE2);
        let (code, _, err) = common::turb(&args);
        assert_eq!(code, 0, "{err}");
        let rows: Vec<Vec<f64>> = if ext == "csv" {
            let (_, cols) = common::parse_csv(&std::fs::read_to_string(&out).unwrap());
            (0..n).map(|k| cols.iter().map(|c| c[k]).collect()).collect()
        } else {
            let bytes = std::fs::read(&out).unwrap();
            let npy = npyz::NpyFile::new(&bytes[..]).unwrap();
            assert_eq!(npy.shape(), &[n as u64, 7]);
            let flat: Vec<f64> = npy.into_vec().unwrap();
            flat.chunks(7).map(<[f64]>::to_vec).collect()
        };
        assert_eq!(rows.len(), n);
        for (k, row) in rows.iter().enumerate() {
            assert_eq!(row[0], k as f64 * dt, "{ext}: time at {k}");
            assert_eq!(&row[1..], &lib.samples[k], "{ext}: sample {k}");
        }
    }
}

#[test]
fn subnormal_values_are_written_compactly() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("s.csv");
    let args = [
        "gust",
        "--model",
        "dryden",
        "--altitude",
        "20",
        "--w20",
        "1e-320",
        "--airspeed",
        "15",
        "--span",
        "26",
        "--dt",
        "0.01",
        "--duration",
        "5",
        "-o",
        out.to_str().unwrap(),
    ];
    let (code, _, err) = common::turb(&args);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&out).unwrap();
    let (_, cols) = common::parse_csv(&text);
    assert_eq!(cols[0].len(), 501);
    // 501 rows x 7 values, each at most 24 characters and a separator (was 966 kB).
    assert!(text.len() <= 501 * 7 * 25 + 20, "{} bytes", text.len());
    assert!(cols[1].iter().any(|v| *v != 0.0 && v.abs() < f64::MIN_POSITIVE), "subnormal");
}
