//! Output folders: what is refused, what is replaced, crash safety under SIGKILL at many
//! points of a replacement, and two writers of one folder.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};
use turb_output::{Destination, MARKER, Marker, OutputDir, OutputError};

/// Every file below `dir` with its content, sorted (the tool's markers included).
fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    fn walk(d: &Path, prefix: &str, out: &mut Vec<(String, Vec<u8>)>) {
        for e in std::fs::read_dir(d).unwrap() {
            let e = e.unwrap();
            let rel = format!("{prefix}{}", e.file_name().to_string_lossy());
            if e.file_type().unwrap().is_dir() {
                walk(&e.path(), &format!("{rel}/"), out);
            } else {
                out.push((rel, std::fs::read(e.path()).unwrap()));
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, "", &mut out);
    out.sort();
    out
}

fn write_generation(dir: &Destination, generation: usize, files: usize, pause: Duration) {
    for i in 0..files {
        let sub = if i % 3 == 0 { "sub/" } else { "" };
        let path = dir.path(&format!("{sub}f{i}.txt")).unwrap();
        std::fs::write(path, format!("generation {generation}\n")).unwrap();
        std::thread::sleep(pause);
    }
}

/// Generation g holds 5 + g files, all saying "generation g": a mix of two generations, a
/// missing file or a partial folder cannot pass this check.
fn assert_whole(dir: &Path) -> usize {
    let marker: Marker =
        serde_json::from_str(&std::fs::read_to_string(dir.join(MARKER)).unwrap()).unwrap();
    let generation: usize = marker.label.parse().unwrap();
    let files = snapshot(dir);
    let listed: Vec<&str> =
        files.iter().map(|(n, _)| n.as_str()).filter(|n| *n != MARKER).collect();
    assert_eq!(listed, marker.files, "the marker lists exactly the files present");
    assert_eq!(listed.len(), 5 + generation, "generation {generation}: {listed:?}");
    for (name, content) in &files {
        if name != MARKER {
            assert_eq!(content, format!("generation {generation}\n").as_bytes(), "{name}");
        }
    }
    generation
}

fn siblings(dir: &Path) -> Vec<String> {
    let parent = dir.parent().unwrap();
    let mut v: Vec<String> = std::fs::read_dir(parent)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn publish(out: &Path, generation: usize) -> PathBuf {
    let d = OutputDir::prepare(out, &[]).unwrap();
    write_generation(&d.destination(), generation, 5 + generation, Duration::ZERO);
    d.commit(&generation.to_string()).unwrap()
}

#[test]
fn refuses_the_current_folder_its_ancestors_inputs_and_foreign_folders() {
    let dir = tempfile::tempdir().unwrap();
    let base = std::fs::canonicalize(dir.path()).unwrap();
    let user = base.join("user");
    std::fs::create_dir_all(user.join("data")).unwrap();
    std::fs::write(user.join("notes.txt"), "mine").unwrap();
    std::fs::write(user.join("data/x.csv"), "1").unwrap();
    let before = snapshot(&user);
    // The current folder and what is above it: refused by a child process whose cwd is `user`.
    let probe = |out: &str| {
        let status = Command::new(std::env::current_exe().unwrap())
            .args(["--exact", "child_prepare", "--ignored", "--nocapture"])
            .env("TURB_OUTPUT_CHILD_OUT", out)
            .current_dir(&user)
            .output()
            .unwrap();
        String::from_utf8_lossy(&status.stdout).into_owned()
    };
    for out in [".", "./", "..", "../", "data/..", &user.display().to_string(), "/"] {
        let said = probe(out);
        assert!(said.contains("REFUSED"), "{out}: {said}");
    }
    // A folder holding an input; a folder of the user's; a file.
    let scenario = user.join("data/x.csv");
    let r = OutputDir::prepare(&user.join("data"), &[&scenario]);
    assert!(matches!(r, Err(OutputError::Refused { .. })), "{r:?}");
    let r = OutputDir::prepare(&user.join("data/"), &[]);
    let msg = r.unwrap_err().to_string();
    assert!(msg.contains("not an output of turb"), "{msg}");
    let r = OutputDir::prepare(&user.join("notes.txt"), &[]);
    assert!(r.unwrap_err().to_string().contains("not a folder"));
    assert_eq!(snapshot(&user), before, "nothing of the user's changed");
    assert_eq!(siblings(&user.join("x")), ["data", "notes.txt"], "no lock or staging left");
}

/// Child of the refusal test: prepares the folder named by the environment in its cwd.
#[test]
#[ignore = "run as a child process by the tests above"]
fn child_prepare() {
    let Ok(out) = std::env::var("TURB_OUTPUT_CHILD_OUT") else { return };
    match OutputDir::prepare(Path::new(&out), &[]) {
        Err(OutputError::Refused { .. }) => println!("REFUSED"),
        other => println!("ACCEPTED {other:?}"),
    }
}

#[test]
fn replaces_its_own_output_and_refuses_one_with_a_users_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("results");
    publish(&out, 1);
    assert_eq!(assert_whole(&out), 1);
    // DIR/ and DIR are the same folder: replaced, no folder made inside it.
    publish(&PathBuf::from(format!("{}/", out.display())), 2);
    assert_eq!(assert_whole(&out), 2);
    assert_eq!(siblings(&out), ["results"]);
    // A user's file in the output: refused, nothing changed.
    std::fs::write(out.join("sub/mine.txt"), "mine").unwrap();
    let before = snapshot(&out);
    let r = OutputDir::prepare(&out, &[]);
    let msg = r.unwrap_err().to_string();
    assert!(msg.contains("sub/mine.txt") && msg.contains("did not write"), "{msg}");
    assert_eq!(snapshot(&out), before);
    // ... also when it appears while the run is under way: the commit refuses.
    std::fs::remove_file(out.join("sub/mine.txt")).unwrap();
    let d = OutputDir::prepare(&out, &[]).unwrap();
    write_generation(&d.destination(), 3, 8, Duration::ZERO);
    std::fs::write(out.join("late.txt"), "mine").unwrap();
    let before = snapshot(&out);
    assert!(d.commit("3").unwrap_err().to_string().contains("late.txt"));
    assert_eq!(snapshot(&out), before);
    assert_eq!(siblings(&out), ["results"], "the refused staging folder is gone");
}

#[test]
fn an_empty_folder_is_used_and_missing_parents_are_removed_on_failure() {
    let dir = tempfile::tempdir().unwrap();
    let empty = dir.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    publish(&empty, 0);
    assert_eq!(assert_whole(&empty), 0);
    let deep = dir.path().join("a/b/c");
    let d = OutputDir::prepare(&deep, &[]).unwrap();
    assert!(dir.path().join("a/b").is_dir());
    drop(d); // a failed run
    assert!(!dir.path().join("a").exists(), "the parents it made are gone");
}

/// Child of the crash test: writes generation `TURB_OUTPUT_CHILD_GEN` slowly, then commits.
#[test]
#[ignore = "run as a child process by the tests above"]
fn child_publish() {
    let (Ok(out), Ok(generation)) =
        (std::env::var("TURB_OUTPUT_CHILD_OUT"), std::env::var("TURB_OUTPUT_CHILD_GEN"))
    else {
        return;
    };
    let generation: usize = generation.parse().unwrap();
    let d = match OutputDir::prepare(Path::new(&out), &[]) {
        Ok(d) => d,
        Err(e) => {
            println!("FAILED {e}");
            std::process::exit(2);
        }
    };
    write_generation(&d.destination(), generation, 5 + generation, Duration::from_micros(300));
    d.commit(&generation.to_string()).unwrap();
    println!("COMMITTED");
}

fn spawn_child(out: &Path, generation: usize) -> std::process::Child {
    Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "child_publish", "--ignored", "--nocapture", "--test-threads", "1"])
        .env("TURB_OUTPUT_CHILD_OUT", out)
        .env("TURB_OUTPUT_CHILD_GEN", generation.to_string())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap()
}

#[test]
fn sigkill_at_any_point_leaves_the_old_or_the_new_output_whole() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("results");
    publish(&out, 0);
    // How long an unkilled child takes, to spread the kills over its whole life.
    let t0 = Instant::now();
    let c = spawn_child(&out, 1).wait_with_output().unwrap();
    assert!(String::from_utf8_lossy(&c.stdout).contains("COMMITTED"));
    let life = t0.elapsed();
    assert_eq!(assert_whole(&out), 1);
    let kills = 60;
    let mut counts = [0usize; 2]; // kills that left the old, the new generation
    let kill_after = |k: usize, delay: Duration, counts: &mut [usize; 2]| {
        let generation = 2 + k % 7;
        let previous = assert_whole(&out);
        let mut child = spawn_child(&out, generation);
        std::thread::sleep(delay);
        let _ = child.kill(); // SIGKILL
        let _ = child.wait();
        // The invariant: the folder is one generation whole, the old one or the new one.
        let now = assert_whole(&out);
        assert!(now == previous || now == generation, "kill {k}: {now} (was {previous})");
        counts[usize::from(now != previous)] += 1;
    };
    for k in 0..kills {
        kill_after(k, life.mul_f64(1.2 * k as f64 / kills as f64), &mut counts);
    }
    // On a loaded machine a child can outlast the probe: later kills land after the swap.
    for extra in 2..12 {
        if counts[1] > 0 {
            break;
        }
        kill_after(kills + extra, life.mul_f64(extra as f64), &mut counts);
    }
    let [old, new] = counts;
    // The next run removes what the killed ones left; afterwards only the output remains.
    publish(&out, 3);
    assert_eq!(assert_whole(&out), 3);
    assert_eq!(siblings(&out), ["results"], "no staging, old folder or lock left");
    assert!(old > 0 && new > 0, "kills landed before ({old}) and after ({new}) the swap");
}

#[test]
fn two_writers_of_one_folder_one_wins_whole_the_other_names_the_lock() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("results");
    let held = OutputDir::prepare(&out, &[]).unwrap();
    let c = spawn_child(&out, 4).wait_with_output().unwrap();
    assert_eq!(c.status.code(), Some(2));
    let said = String::from_utf8_lossy(&c.stdout);
    assert!(said.contains("results.lock") && said.contains("another turb run"), "{said}");
    write_generation(&held.destination(), 2, 7, Duration::ZERO);
    held.commit("2").unwrap();
    assert_eq!(assert_whole(&out), 2);
    // Two at once: every run either commits whole or exits 2 naming the lock.
    let children: Vec<_> = (0..4).map(|g| spawn_child(&out, 3 + g)).collect();
    let mut committed = 0;
    for c in children {
        let o = c.wait_with_output().unwrap();
        let said = String::from_utf8_lossy(&o.stdout);
        if o.status.success() {
            assert!(said.contains("COMMITTED"));
            committed += 1;
        } else {
            assert_eq!(o.status.code(), Some(2), "{said}");
            assert!(said.contains(".lock"), "{said}");
        }
    }
    assert!(committed >= 1);
    assert!((3..7).contains(&assert_whole(&out)));
    assert_eq!(siblings(&out), ["results"]);
}
