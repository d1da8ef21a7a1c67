//! Output folders replaced whole, atomically, and only when they are the tool's own.

use crate::error::{OutputError, Result};
use crate::lock::FolderLock;
use crate::path::normalize;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The marker file of a finished output folder, written last (JSON, see [`Marker`]).
pub const MARKER: &str = ".turb-output";
/// The marker of a staging folder, created first and removed just before the swap, so a
/// staging folder left by a killed run always carries one of the two markers. It records,
/// one per line, every name the run writes into the folder (`a/` for a folder, `a/b.csv`
/// for a file), each before its file is created: the next run deletes exactly those.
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

/// Name of the temporary file the [`MARKER`] is written through.
const MARKER_TMP: &str = ".turb-output.tmp";
/// Longest marker read back (a list of a few thousand names is a few hundred kB).
const MAX_MARKER_BYTES: u64 = 16 << 20;

/// An output folder being written: work goes into the staging folder through
/// [`OutputDir::destination`]; [`OutputDir::commit`] swaps it into place. Dropped
/// uncommitted, it removes what it wrote in the staging folder (and any parent folder it
/// created), leaving everything as it was.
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
    /// Removes what killed runs left beside it (only the files their markers list), creates
    /// missing parent folders and a new staging folder `<out>.partial-<pid>-<random>`
    /// (created exclusively: a name planted beforehand cannot be it).
    pub fn prepare(out: &Path, inputs: &[&Path]) -> Result<Self> {
        let target = normalize(out)?;
        if target.file_name().is_none() {
            return Err(OutputError::refused(out, "is the root folder; name a folder of its own"));
        }
        refuse_protected(out, &target, inputs)?;
        let mut dir = OutputDir {
            shown: out.to_path_buf(),
            staging: PathBuf::new(),
            target,
            created: Vec::new(),
            lock: None,
            committed: false,
        };
        let parent = dir.target.parent().expect("has a name, so a parent").to_path_buf();
        dir.created = create_parents(&parent)?;
        dir.lock = Some(FolderLock::acquire(&sibling(&dir.target, ".lock"), out)?);
        inspect_existing(out, &dir.target)?;
        remove_leftovers(&dir.target);
        dir.staging = create_staging(&dir.target)?;
        Ok(dir)
    }

    /// The staging folder (`<out>.partial-<pid>-<random>`); write into it through
    /// [`OutputDir::destination`], which records every name.
    pub fn staging(&self) -> &Path {
        &self.staging
    }

    /// Where the run's files go: each name is recorded in the staging marker before its file
    /// is created, so a killed run's leftovers can be removed file by file.
    pub fn destination(&self) -> Destination {
        Destination {
            root: self.staging.clone(),
            prefix: String::new(),
            ledger: Some(self.staging.join(PARTIAL_MARKER)),
        }
    }

    /// The normalized output folder.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Marks the staging folder as finished (the [`MARKER`] listing its files, labelled
    /// `label`) and swaps it with the output folder in one atomic rename; then deletes the
    /// old output (the files its marker lists). Refuses (and writes nothing) if the user has
    /// put a file into the old output meanwhile. Returns the output folder.
    pub fn commit(mut self, label: &str) -> Result<PathBuf> {
        let mut files = Vec::new();
        list_files(&self.staging, "", &mut files).map_err(OutputError::io(&self.staging))?;
        files.retain(|f| f != PARTIAL_MARKER && f != MARKER && f != MARKER_TMP);
        files.sort();
        let marker = Marker { tool: TOOL.into(), format: FORMAT, label: label.into(), files };
        let text = serde_json::to_string_pretty(&marker).expect("a marker serializes") + "\n";
        write_marker(&self.staging, text.as_bytes()).map_err(OutputError::io(&self.staging))?;
        std::fs::remove_file(self.staging.join(PARTIAL_MARKER))
            .map_err(OutputError::io(&self.staging))?;
        inspect_existing(&self.shown, &self.target)?;
        if self.target.exists() {
            exchange(&self.staging, &self.target).map_err(OutputError::io(&self.shown))?;
            // The old output now sits at the staging path: delete it (a kill here leaves a
            // marked leftover that the next run removes).
            remove_ours(&self.staging, true);
        } else {
            rename_no_replace(&self.staging, &self.target).map_err(OutputError::io(&self.shown))?;
        }
        self.committed = true;
        Ok(self.target.clone())
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        if !self.committed && !self.staging.as_os_str().is_empty() {
            remove_ours(&self.staging, false);
        }
        self.lock = None;
        for d in self.created.iter().rev() {
            let _ = std::fs::remove_dir(d);
        }
    }
}

/// The staging folder beside `target`: made exclusively under a random name, with mode
/// `0o777` less the umask (the output folder's mode after the swap), and its marker.
fn create_staging(target: &Path) -> Result<PathBuf> {
    let parent = target.parent().expect("has a name, so a parent");
    let name = target.file_name().expect("has a name").to_string_lossy();
    let prefix = format!("{name}.partial-{}-", std::process::id());
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).rand_bytes(8);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o777));
    }
    let staging = builder.tempdir_in(parent).map_err(OutputError::io(parent))?.keep();
    let marker =
        std::fs::OpenOptions::new().write(true).create_new(true).open(staging.join(PARTIAL_MARKER));
    if let Err(e) = marker {
        let _ = std::fs::remove_dir(&staging);
        return Err(OutputError::io(&staging)(e));
    }
    Ok(staging)
}

/// Where a run writes its files: the staging folder of an [`OutputDir`] (every name
/// recorded in its marker first) or a plain folder of the caller's ([`Destination::plain`]).
#[derive(Debug, Clone)]
pub struct Destination {
    root: PathBuf,
    prefix: String,
    ledger: Option<PathBuf>,
}

impl Destination {
    /// A folder of the caller's own: files are written into it (it and missing folders below
    /// it made as needed) without a record; nothing is ever removed from it.
    pub fn plain(folder: &Path) -> Self {
        Self { root: folder.to_path_buf(), prefix: String::new(), ledger: None }
    }

    /// The path of the file `name` (relative, `/`-separated, no `.` or `..`) in this
    /// destination: the name is recorded first, and missing folders on the way are made.
    pub fn path(&self, name: &str) -> Result<PathBuf> {
        let rel = format!("{}{name}", self.prefix);
        let parts = relative_parts(&rel).ok_or_else(|| {
            OutputError::Invalid(format!("'{rel}' is not a relative file name inside the folder"))
        })?;
        let mut folder = self.root.clone();
        if self.ledger.is_none() {
            let parent = folder.join(parts[..parts.len() - 1].join("/"));
            std::fs::create_dir_all(&parent).map_err(OutputError::io(&parent))?;
            return Ok(parent.join(parts[parts.len() - 1]));
        }
        let mut made = String::new();
        for part in &parts[..parts.len() - 1] {
            made.push_str(part);
            made.push('/');
            folder.push(part);
            if std::fs::symlink_metadata(&folder).is_err() {
                self.record(&made)?;
                std::fs::create_dir(&folder).map_err(OutputError::io(&folder))?;
            }
        }
        self.record(&rel)?;
        Ok(folder.join(parts[parts.len() - 1]))
    }

    /// The sub-folder `name` of this destination (made when its first file is).
    pub fn folder(&self, name: &str) -> Result<Destination> {
        let prefix = format!("{}{name}/", self.prefix);
        if relative_parts(&format!("{prefix}x")).is_none() {
            return Err(OutputError::Invalid(format!("'{name}' is not a folder name")));
        }
        Ok(Destination { prefix, ..self.clone() })
    }

    fn record(&self, rel: &str) -> Result<()> {
        use std::io::Write;
        let Some(ledger) = &self.ledger else { return Ok(()) };
        let mut f = open_ledger(ledger).map_err(OutputError::io(ledger))?;
        f.write_all(format!("{rel}\n").as_bytes()).map_err(OutputError::io(ledger))
    }
}

/// The staging marker, opened to append, never through a symbolic link.
fn open_ledger(path: &Path) -> std::io::Result<std::fs::File> {
    let mut o = std::fs::OpenOptions::new();
    o.append(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(rustix::fs::OFlags::NOFOLLOW.bits() as i32);
    }
    o.open(path)
}

/// The components of a relative `/`-separated path with no empty, `.` or `..` part, or
/// `None`.
fn relative_parts(rel: &str) -> Option<Vec<&str>> {
    let parts: Vec<&str> = rel.split('/').collect();
    let bad = |p: &&str| p.is_empty() || *p == "." || *p == ".." || p.contains('\\');
    (!parts.iter().any(bad)).then_some(parts)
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

/// The bytes of the regular file `path` (never through a symbolic link, never a FIFO),
/// at most `max` of them; `None` for anything else.
fn read_regular(path: &Path, max: u64) -> Option<Vec<u8>> {
    use std::io::Read;
    if !std::fs::symlink_metadata(path).ok()?.is_file() {
        return None;
    }
    let mut o = std::fs::OpenOptions::new();
    o.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        let flags = rustix::fs::OFlags::NOFOLLOW | rustix::fs::OFlags::NONBLOCK;
        o.custom_flags(flags.bits() as i32);
    }
    let f = o.open(path).ok()?;
    if !f.metadata().ok()?.is_file() {
        return None;
    }
    let mut bytes = Vec::new();
    f.take(max + 1).read_to_end(&mut bytes).ok()?;
    (bytes.len() as u64 <= max).then_some(bytes)
}

/// The marker of `dir`, if it has one that this tool wrote.
fn read_marker(dir: &Path) -> Option<Marker> {
    let bytes = read_regular(&dir.join(MARKER), MAX_MARKER_BYTES)?;
    serde_json::from_slice::<Marker>(&bytes).ok().filter(|m| m.tool == TOOL)
}

/// The names a staging folder's marker records (files, and folders with a trailing `/`).
fn read_partial(dir: &Path) -> Option<Vec<String>> {
    let bytes = read_regular(&dir.join(PARTIAL_MARKER), MAX_MARKER_BYTES)?;
    let text = String::from_utf8(bytes).ok()?;
    Some(text.lines().map(str::to_string).collect())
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

/// Writes the [`MARKER`] of the staging folder `dir` through [`MARKER_TMP`] (created
/// exclusively), synced, then the folder synced.
fn write_marker(dir: &Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::io::Write;
    let tmp = dir.join(MARKER_TMP);
    let mut f = std::fs::OpenOptions::new().write(true).create_new(true).open(&tmp)?;
    f.write_all(bytes)?;
    f.sync_all()?;
    std::fs::rename(&tmp, dir.join(MARKER))?;
    std::fs::File::open(dir)?.sync_all()
}

/// What a folder of this tool's holds, by its marker: the files of a finished output (its
/// [`MARKER`]) or the names a staging folder recorded (its [`PARTIAL_MARKER`]); `None` for a
/// folder without either, which is not the tool's.
fn listed_names(dir: &Path) -> Option<Vec<String>> {
    if let Some(names) = read_partial(dir) {
        // A staging folder killed after its final marker was written lists both.
        let mut names = names;
        if let Some(m) = read_marker(dir) {
            names.extend(m.files);
        }
        return Some(names);
    }
    read_marker(dir).map(|m| m.files)
}

/// Deletes a staging or old output folder of this tool: only the regular files its marker
/// lists (reached through real folders, never a symbolic link), then the folders left empty,
/// its markers last, so that a folder half deleted by a kill is still recognised as the
/// tool's by the next run. A folder without a marker, or a symbolic link, is left alone
/// (but for an empty folder when `unmarked_empty` is true: the empty folder a commit swapped
/// out).
fn remove_ours(dir: &Path, unmarked_empty: bool) {
    if !std::fs::symlink_metadata(dir).is_ok_and(|m| m.is_dir()) {
        return;
    }
    let Some(names) = listed_names(dir) else {
        if unmarked_empty {
            let _ = std::fs::remove_dir(dir);
        }
        return;
    };
    let mut folders: Vec<Vec<&str>> = Vec::new();
    for name in &names {
        let Some(parts) = relative_parts(name.trim_end_matches('/')) else { continue };
        for depth in 1..parts.len() {
            folders.push(parts[..depth].to_vec());
        }
        if name.ends_with('/') {
            folders.push(parts);
        } else if let Some(path) = real_path(dir, &parts) {
            remove_file_and_its_temporaries(&path);
        }
    }
    folders.sort_by_key(|f| std::cmp::Reverse(f.len()));
    folders.dedup();
    for f in &folders {
        if let Some(path) = real_path(dir, f) {
            let _ = std::fs::remove_dir(path);
        }
    }
    let _ = std::fs::remove_file(dir.join(MARKER_TMP));
    let _ = std::fs::remove_file(dir.join(MARKER));
    let _ = std::fs::remove_file(dir.join(PARTIAL_MARKER));
    let _ = std::fs::remove_dir(dir);
}

/// Removes the regular file `path` and the temporary files a killed write of it left beside
/// it (`.<name>.<12 letters or digits>.tmp`, the names of [`crate::TempFile`]).
fn remove_file_and_its_temporaries(path: &Path) {
    let regular = |p: &Path| std::fs::symlink_metadata(p).is_ok_and(|m| m.is_file());
    if regular(path) {
        let _ = std::fs::remove_file(path);
    }
    let (Some(folder), Some(name)) = (path.parent(), path.file_name()) else { return };
    let prefix = format!(".{}.", name.to_string_lossy());
    let Ok(entries) = std::fs::read_dir(folder) else { return };
    for e in entries.flatten() {
        let entry = e.file_name().to_string_lossy().into_owned();
        let random = entry.strip_prefix(&prefix).and_then(|r| r.strip_suffix(".tmp"));
        let ours =
            random.is_some_and(|r| r.len() == 12 && r.bytes().all(|b| b.is_ascii_alphanumeric()));
        if ours && regular(&e.path()) {
            let _ = std::fs::remove_file(e.path());
        }
    }
}

/// `dir/parts...` if every folder on the way is a real folder (`lstat`), else `None`.
fn real_path(dir: &Path, parts: &[&str]) -> Option<PathBuf> {
    let mut p = dir.to_path_buf();
    for (i, part) in parts.iter().enumerate() {
        p.push(part);
        if i + 1 < parts.len() && !std::fs::symlink_metadata(&p).is_ok_and(|m| m.is_dir()) {
            return None;
        }
    }
    Some(p)
}

/// Removes the staging and old folders that killed runs left beside `target`
/// (`<name>.partial-<pid>-<random>`, `<name>.old-<pid>`): each is `lstat`ed, a symbolic link
/// or anything but a folder is skipped, and of a folder only what its marker lists is
/// deleted. A staging folder killed before its marker was made is an empty folder of exactly
/// the staging name's form: it is removed (`rmdir`, which fails on anything not empty); so
/// is a temporary file of the lock's creation that a kill left (`.<name>.lock.<random>.tmp`
/// holding the lock's signature or nothing). Runs under the lock, so none of them belongs to
/// a live run.
fn remove_leftovers(target: &Path) {
    let (Some(parent), Some(name)) = (target.parent(), target.file_name()) else { return };
    let name = name.to_string_lossy();
    let Ok(entries) = std::fs::read_dir(parent) else { return };
    for e in entries.flatten() {
        let entry = e.file_name().to_string_lossy().into_owned();
        let rest = entry.strip_prefix(&*name).unwrap_or("");
        let staging = rest.strip_prefix(".partial-").filter(|s| is_staging_suffix(s));
        let old = rest.strip_prefix(".old-").filter(|s| is_number(s));
        let is_folder = e.file_type().is_ok_and(|t| t.is_dir());
        if is_folder && (staging.is_some() || old.is_some()) {
            remove_ours(&e.path(), staging.is_some());
        }
        if crate::lock::is_left_lock_temporary(&e.path(), &format!("{name}.lock")) {
            let _ = std::fs::remove_file(e.path());
        }
    }
}

fn is_number(s: &str) -> bool {
    !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit())
}

/// `<pid>-<8 letters or digits>`, the suffix [`create_staging`] gives.
fn is_staging_suffix(s: &str) -> bool {
    s.split_once('-').is_some_and(|(pid, random)| {
        is_number(pid) && random.len() == 8 && random.bytes().all(|b| b.is_ascii_alphanumeric())
    })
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
