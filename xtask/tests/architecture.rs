//! ARCHITECTURE.md's crate table is the workspace as its manifests say: one row per member,
//! in an order where every crate depends only on crates above it, the third column its
//! normal workspace dependencies exactly (from `cargo metadata`).

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace")
}

/// Each member's normal (not dev, not build) dependencies on other members.
fn manifests() -> BTreeMap<String, BTreeSet<String>> {
    let out = Command::new(env!("CARGO"))
        .args(["metadata", "--no-deps", "--format-version", "1", "--offline"])
        .current_dir(root())
        .output()
        .expect("cargo metadata runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let m: serde_json::Value = serde_json::from_slice(&out.stdout).expect("metadata JSON");
    let packages = m["packages"].as_array().expect("packages");
    let names: BTreeSet<String> =
        packages.iter().map(|p| p["name"].as_str().expect("name").to_string()).collect();
    packages
        .iter()
        .map(|p| {
            let deps = p["dependencies"]
                .as_array()
                .expect("dependencies")
                .iter()
                .filter(|d| d["kind"].is_null())
                .filter_map(|d| d["name"].as_str())
                .filter(|n| names.contains(*n))
                .map(String::from)
                .collect();
            (p["name"].as_str().expect("name").to_string(), deps)
        })
        .collect()
}

/// The rows `| crate | job | depends on |` of the table in ARCHITECTURE.md, in order.
fn table() -> Vec<(String, BTreeSet<String>)> {
    let text = std::fs::read_to_string(root().join("ARCHITECTURE.md")).expect("ARCHITECTURE.md");
    let mut rows = Vec::new();
    let mut inside = false;
    for line in text.lines() {
        if line.starts_with("| crate | job | depends on |") {
            inside = true;
            continue;
        }
        if !inside || line.starts_with("|---") {
            continue;
        }
        if !line.starts_with('|') {
            break;
        }
        let cells: Vec<&str> = line.trim_matches('|').split(" | ").map(str::trim).collect();
        let deps = cells.last().expect("cells");
        let deps = deps.split(", ").filter(|d| !d.is_empty()).map(String::from).collect();
        rows.push((cells[0].to_string(), deps));
    }
    rows
}

#[test]
fn the_crate_table_is_the_manifests() {
    let manifests = manifests();
    let rows = table();
    let listed: BTreeSet<&String> = rows.iter().map(|(c, _)| c).collect();
    let members: BTreeSet<&String> = manifests.keys().collect();
    assert_eq!(listed, members, "one row per workspace member");
    for (name, deps) in &rows {
        assert_eq!(deps, &manifests[name], "ARCHITECTURE.md's dependencies of {name}");
    }
}

#[test]
fn every_crate_depends_only_on_crates_above_it() {
    let rows = table();
    for (i, (name, deps)) in rows.iter().enumerate() {
        let above: BTreeSet<&String> = rows[..i].iter().map(|(c, _)| c).collect();
        for d in deps {
            assert!(above.contains(d), "{name} depends on {d}, which is not above it");
        }
    }
}
