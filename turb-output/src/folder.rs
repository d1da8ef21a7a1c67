//! Output folders replaced whole, atomically, and only when they are the tool's own.

use crate::error::{OutputError, Result};
use crate::lock::FolderLock;
use crate::path::normalize;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The marker file of a finished output folder, written last (JSON, see [`Marker`]).
pub const MARKER: &str = ".turb-output";
/// The marker of a staging folder, written first and removed just before the swap, so a
/// staging folder left by a killed run always carries one of the two markers.
pub const PARTIAL_MARKER: &str = ".turb-partial";
/// Version of the marker's format.
const FORMAT: u32 = 1;
const TOOL: &str = "turb";

/// The content of [`MARKER`]: what wrote the folder and every file it holds.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Marker {
    /// Always `"turb"`.
    pub tool: String,
    /// Format version (1).
    pub format: u32,
    /// What was run (a scenario name, `reproduce`).
    pub label: String,
    /// Every file of the folder, relative, `/`-separated, sorted (the marker excluded).
    pub files: Vec<String>,
}

/// An output folder being written: work goes into [`OutputDir::staging`]; [`OutputDir::commit`]
/// swaps it into place. Dropped uncommitted, it removes the staging folder (and any parent
/// folder it created), leaving everything as it was.
#[derive(Debug)]
pub struct OutputDir {
    shown: PathBuf,
    target: PathBuf,
    staging: PathBuf,
    created: Vec<PathBuf>,
    lock: Option<FolderLock>,
    committed: bool,
}

fn sibling(target: &Path, suffix: &str) -> PathBuf {
    let mut name = target.file_name().expect("a normalized target has a name").to_owned();
    name.push(suffix);
    target.with_file_name(name)
}

impl OutputDir {
    /// Checks `out` and takes its lock, before any work: refuses the current folder and any
    /// folder above it, a folder holding one of `inputs`, a path that is not a folder, and an
    /// existing folder that is not an output of this tool or holds files it did not write.
    /// Removes what killed runs left beside it, creates missing parent folders and an empty
    /// staging folder.
    pub fn prepare(out: &Path, inputs: &[&Path]) -> Result<Self> {
        let target = normalize(out)?;
        if target.file_name().is_none() {
            return Err(OutputError::refused(out, "is the root folder; name a folder of its own"));
        }
        refuse_protected(out, &target, inputs)?;
        let mut dir = OutputDir {
            shown: out.to_path_buf(),
            staging: sibling(&target, &format!(".partial-{}", std::process::id())),
            target,
            created: Vec::new(),
            lock: None,
            committed: false,
        };
        dir.created = create_parents(dir.target.parent().expect("has a name, so a parent"))?;
        dir.lock = Some(FolderLock::acquire(&sibling(&dir.target, ".lock"), out)?);
        inspect_existing(out, &dir.target)?;
        remove_leftovers(&dir.target);
        std::fs::create_dir(&dir.staging).map_err(OutputError::io(&dir.staging))?;
        std::fs::write(dir.staging.join(PARTIAL_MARKER), b"")
            .map_err(OutputError::io(&dir.staging))?;
        Ok(dir)
    }

    /// The folder to write into (`<out>.partial-<pid>`).
    pub fn staging(&self) -> &Path {
        &self.staging
    }

    /// The normalized output folder.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Marks the staging folder as finished (the [`MARKER`] listing its files, labelled
    /// `label`) and swaps it with the output folder in one atomic rename; then deletes the
    /// old output. Refuses (and writes nothing) if the user has put a file into the old
    /// output meanwhile. Returns the output folder.
    pub fn commit(mut self, label: &str) -> Result<PathBuf> {
        let mut files = Vec::new();
        list_files(&self.staging, "", &mut files).map_err(OutputError::io(&self.staging))?;
        files.retain(|f| f != PARTIAL_MARKER && f != MARKER);
        files.sort();
        let marker = Marker { tool: TOOL.into(), format: FORMAT, label: label.into(), files };
        let text = serde_json::to_string_pretty(&marker).expect("a marker serializes") + "\n";
        write_synced(&self.staging.join(MARKER), text.as_bytes())
            .map_err(OutputError::io(&self.staging))?;
        std::fs::remove_file(self.staging.join(PARTIAL_MARKER))
            .map_err(OutputError::io(&self.staging))?;
        inspect_existing(&self.shown, &self.target)?;
        if self.target.exists() {
            exchange(&self.staging, &self.target).map_err(OutputError::io(&self.shown))?;
            // The old output now sits at the staging path: delete it (a kill here leaves a
            // marked leftover that the next run removes).
            remove_ours(&self.staging);
        } else {
            rename_no_replace(&self.staging, &self.target).map_err(OutputError::io(&self.shown))?;
        }
        self.committed = true;
        Ok(self.target.clone())
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        if !self.committed && self.lock.is_some() {
            remove_ours(&self.staging);
        }
        self.lock = None;
        for d in self.created.iter().rev() {
            let _ = std::fs::remove_dir(d);
        }
    }
}

fn refuse_protected(out: &Path, target: &Path, inputs: &[&Path]) -> Result<()> {
    let how = "turb replaces its output folder whole, so it writes only into a folder of its own: name a new one, e.g. -o results";
    let cwd =
        std::env::current_dir().and_then(std::fs::canonicalize).map_err(OutputError::io("."))?;
    if cwd == target {
        return Err(OutputError::refused(out, format!("is the current folder; {how}")));
    }
    if cwd.starts_with(target) {
        return Err(OutputError::refused(out, format!("holds the current folder; {how}")));
    }
    for input in inputs {
        if let Ok(p) = std::fs::canonicalize(input)
            && p.starts_with(target)
        {
            return Err(OutputError::refused(
                out,
                format!("holds the input {}; name a folder that holds no input", input.display()),
            ));
        }
    }
    Ok(())
}

/// Creates the missing ancestors of `folder`; returns them, outermost first.
fn create_parents(folder: &Path) -> Result<Vec<PathBuf>> {
    let mut missing: Vec<PathBuf> =
        folder.ancestors().take_while(|a| !a.exists()).map(Path::to_path_buf).collect();
    missing.reverse();
    for (i, d) in missing.iter().enumerate() {
        if let Err(e) = std::fs::create_dir(d) {
            for made in missing[..i].iter().rev() {
                let _ = std::fs::remove_dir(made);
            }
            return Err(OutputError::io(d)(e));
        }
    }
    Ok(missing)
}

/// The marker of `dir`, if it has one that this tool wrote.
fn read_marker(dir: &Path) -> Option<Marker> {
    let text = std::fs::read_to_string(dir.join(MARKER)).ok()?;
    serde_json::from_str::<Marker>(&text).ok().filter(|m| m.tool == TOOL)
}

/// Refuses an existing `target` that may not be replaced.
fn inspect_existing(shown: &Path, target: &Path) -> Result<()> {
    let meta = match std::fs::symlink_metadata(target) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(OutputError::io(shown)(e)),
        Ok(m) => m,
    };
    if !meta.is_dir() {
        return Err(OutputError::refused(
            shown,
            "exists and is not a folder; remove it or name another folder",
        ));
    }
    let Some(marker) = read_marker(target) else {
        let empty = std::fs::read_dir(target).map_err(OutputError::io(shown))?.next().is_none();
        return if empty {
            Ok(())
        } else {
            Err(OutputError::refused(
                shown,
                format!(
                    "exists and is not an output of turb (no {MARKER} in it), so turb will not replace it; name a new folder"
                ),
            ))
        };
    };
    let mut present = Vec::new();
    list_entries(target, "", &mut present).map_err(OutputError::io(shown))?;
    for (rel, is_file) in present {
        let listed = if is_file {
            rel == MARKER || marker.files.binary_search(&rel).is_ok()
        } else {
            let prefix = format!("{rel}/");
            marker.files.iter().any(|f| f.starts_with(&prefix))
        };
        if !listed {
            return Err(OutputError::refused(
                shown,
                format!(
                    "holds {rel}, which turb did not write; move it out of the folder or name another folder"
                ),
            ));
        }
    }
    Ok(())
}

/// Every entry below `dir` as (relative path, is a regular file); symbolic links and other
/// special files count as not regular.
fn list_entries(dir: &Path, prefix: &str, out: &mut Vec<(String, bool)>) -> std::io::Result<()> {
    for e in std::fs::read_dir(dir)? {
        let e = e?;
        let rel = format!("{prefix}{}", e.file_name().to_string_lossy());
        let kind = e.file_type()?;
        if kind.is_dir() {
            out.push((rel.clone(), false));
            list_entries(&e.path(), &format!("{rel}/"), out)?;
        } else {
            // A symbolic link or a special file was never written by turb: listed as a
            // directory-like entry so that it is reported unless a file under it is listed.
            out.push((rel, kind.is_file()));
        }
    }
    Ok(())
}

/// The regular files below `dir`, relative and `/`-separated.
fn list_files(dir: &Path, prefix: &str, out: &mut Vec<String>) -> std::io::Result<()> {
    let mut all = Vec::new();
    list_entries(dir, prefix, &mut all)?;
    out.extend(all.into_iter().filter(|(_, f)| *f).map(|(r, _)| r));
    Ok(())
}

fn write_synced(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let tmp = path.with_extension("tmp");
    let mut f = std::fs::File::create(&tmp)?;
    f.write_all(bytes)?;
    f.sync_all()?;
    std::fs::rename(&tmp, path)?;
    if let Some(dir) = path.parent() {
        std::fs::File::open(dir)?.sync_all()?;
    }
    Ok(())
}

/// Whether the folder `dir` is one this tool made: empty, or carrying one of the markers.
fn is_ours(dir: &Path) -> bool {
    dir.join(PARTIAL_MARKER).is_file()
        || read_marker(dir).is_some()
        || std::fs::read_dir(dir).is_ok_and(|mut d| d.next().is_none())
}

/// Deletes a staging or old output folder of this tool, its markers last, so that a folder
/// half deleted by a kill is still recognised as the tool's by the next run.
fn remove_ours(dir: &Path) {
    if !dir.is_dir() || !is_ours(dir) {
        return;
    }
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let name = e.file_name();
            if name == MARKER || name == PARTIAL_MARKER {
                continue;
            }
            let p = e.path();
            let _ = if e.file_type().is_ok_and(|t| t.is_dir()) {
                std::fs::remove_dir_all(&p)
            } else {
                std::fs::remove_file(&p)
            };
        }
    }
    let _ = std::fs::remove_file(dir.join(MARKER));
    let _ = std::fs::remove_file(dir.join(PARTIAL_MARKER));
    let _ = std::fs::remove_dir(dir);
}

/// Removes the staging and old folders that killed runs left beside `target`
/// (`<name>.partial-<pid>`, `<name>.old-<pid>`), when they are this tool's. Runs under the
/// lock, so none of them belongs to a live run.
fn remove_leftovers(target: &Path) {
    let (Some(parent), Some(name)) = (target.parent(), target.file_name()) else { return };
    let name = name.to_string_lossy();
    let Ok(entries) = std::fs::read_dir(parent) else { return };
    for e in entries.flatten() {
        let entry = e.file_name().to_string_lossy().into_owned();
        let Some(rest) = entry.strip_prefix(&*name) else { continue };
        let pid = rest.strip_prefix(".partial-").or_else(|| rest.strip_prefix(".old-"));
        if pid.is_some_and(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit())) {
            remove_ours(&e.path());
        }
    }
}

/// `renameat2(from, to, flags)` on Linux; `None` where the file system or kernel does not
/// offer the flag (the caller falls back), `Some(result)` otherwise.
#[cfg(target_os = "linux")]
fn rename_with(
    from: &Path,
    to: &Path,
    flags: rustix::fs::RenameFlags,
) -> Option<std::io::Result<()>> {
    use rustix::fs::{CWD, renameat_with};
    match renameat_with(CWD, from, CWD, to, flags) {
        Ok(()) => Some(Ok(())),
        Err(e) if e == rustix::io::Errno::INVAL || e == rustix::io::Errno::NOSYS => None,
        Err(e) => Some(Err(e.into())),
    }
}

/// Swaps two folders atomically (Linux `renameat2(RENAME_EXCHANGE)`); where the file system
/// cannot, falls back to two renames through `<target>.old-<pid>` (not atomic: a kill between
/// them leaves the old output whole at that name and the new one whole at the staging name).
fn exchange(staging: &Path, target: &Path) -> std::io::Result<()> {
    #[cfg(target_os = "linux")]
    if let Some(r) = rename_with(staging, target, rustix::fs::RenameFlags::EXCHANGE) {
        return r;
    }
    let old = sibling(target, &format!(".old-{}", std::process::id()));
    std::fs::rename(target, &old)?;
    std::fs::rename(staging, target)?;
    std::fs::rename(&old, staging)
}

/// Renames `from` to `to`, failing if `to` appeared meanwhile (`RENAME_NOREPLACE` on Linux).
fn rename_no_replace(from: &Path, to: &Path) -> std::io::Result<()> {
    #[cfg(target_os = "linux")]
    if let Some(r) = rename_with(from, to, rustix::fs::RenameFlags::NOREPLACE) {
        return r;
    }
    if to.exists() {
        return Err(std::io::Error::from(std::io::ErrorKind::AlreadyExists));
    }
    std::fs::rename(from, to)
}
