//! Output files: checked before any work, written to a temporary file beside the target and
//! renamed into place; several files staged together land together or not at all.
//!
//! Nothing here follows a symbolic link it did not name itself or opens a name another
//! process could have planted:
//! - the target is inspected with `lstat` (a symbolic link, folder, device, FIFO or socket
//!   there is refused), at the check and again just before the rename;
//! - the temporary file is created by the `tempfile` crate: exclusively (`O_CREAT |
//!   O_EXCL`, which never follows a link and fails on any existing name) under a random name
//!   `.<target>.<random>.tmp`, so nothing can be made ready for it;
//! - the check of the folder is `access(W_OK | X_OK)`, not a probe file;
//! - the rename onto an absent target is `renameat2(RENAME_NOREPLACE)` (it fails if a name
//!   appeared meanwhile); onto an existing regular file it replaces that file.
//!
//! A replaced file keeps its permission bits (the temporary file gets them before the
//! rename); it is a new file, so hard links to the old one keep the old content, as with any
//! atomic writer (`sed -i`, an editor's safe save). A new file gets `0o666` less the umask.

use crate::error::{OutputError, Result};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// What is at an output path now, read without following a symbolic link.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum AtTarget {
    Absent,
    /// A regular file, with its permission bits.
    File {
        mode: u32,
    },
    Folder,
    Link,
    Special,
}

fn at_target(path: &Path) -> Result<AtTarget> {
    match std::fs::symlink_metadata(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(AtTarget::Absent),
        Err(e) => Err(OutputError::io(path)(e)),
        Ok(m) if m.file_type().is_symlink() => Ok(AtTarget::Link),
        Ok(m) if m.is_file() => Ok(AtTarget::File { mode: permission_bits(&m) }),
        Ok(m) if m.is_dir() => Ok(AtTarget::Folder),
        Ok(_) => Ok(AtTarget::Special),
    }
}

#[cfg(unix)]
fn permission_bits(m: &std::fs::Metadata) -> u32 {
    use std::os::unix::fs::PermissionsExt;
    m.permissions().mode() & 0o777
}

#[cfg(not(unix))]
fn permission_bits(_m: &std::fs::Metadata) -> u32 {
    0o666
}

/// The refusal of what `at` found at an output path (`None`: absent or a regular file).
fn refusal(at: AtTarget) -> Option<&'static str> {
    match at {
        AtTarget::Absent | AtTarget::File { .. } => None,
        AtTarget::Folder => Some("is a folder; name a file"),
        AtTarget::Link => {
            Some("is a symbolic link; turb never writes through one: name the file it points to")
        }
        AtTarget::Special => {
            Some("is not a regular file (a device, FIFO or socket): turb writes regular files only")
        }
    }
}

/// An output file path that has been checked: its extension is one of those allowed, its
/// folder exists and may be written, and it is absent or a regular file (never a folder,
/// device, FIFO, socket or symbolic link).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FileTarget {
    path: PathBuf,
    extension: String,
}

impl FileTarget {
    /// Checks `path` as an output file whose lower-case extension is one of `allowed`
    /// (without the dot; any extension when `allowed` is empty). Creates nothing.
    pub fn check(path: &Path, allowed: &[&str]) -> Result<Self> {
        let refuse = |reason: String| Err(OutputError::refused(path, reason));
        let text = path.to_string_lossy();
        if text.is_empty() || text.ends_with('/') || text.ends_with(std::path::MAIN_SEPARATOR) {
            return refuse("names a folder, not a file".into());
        }
        let extension =
            path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
        if !allowed.is_empty() && !allowed.contains(&extension.as_str()) {
            let list: Vec<String> = allowed.iter().map(|a| format!(".{a}")).collect();
            return refuse(format!("the extension must be {}", list.join(", ")));
        }
        if path.file_name().is_none() {
            return refuse("names a folder, not a file".into());
        }
        let folder = parent_of(path);
        match std::fs::metadata(&folder) {
            Ok(m) if m.is_dir() => {}
            Ok(_) => return refuse(format!("{} is not a folder", folder.display())),
            Err(_) => {
                return refuse(format!(
                    "the folder {} does not exist; create it first",
                    folder.display()
                ));
            }
        }
        if let Some(reason) = refusal(at_target(path)?) {
            return refuse(reason.into());
        }
        check_writable(&folder).map_err(OutputError::io(path))?;
        Ok(Self { path: path.to_path_buf(), extension })
    }

    /// The path, as given.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The lower-case extension without the dot (empty if none).
    pub fn extension(&self) -> &str {
        &self.extension
    }
}

/// Whether files can be created in `folder` (`access(W_OK | X_OK)`: no file is made).
#[cfg(unix)]
fn check_writable(folder: &Path) -> std::io::Result<()> {
    use rustix::fs::{Access, access};
    access(folder, Access::WRITE_OK | Access::EXEC_OK).map_err(std::io::Error::from)
}

#[cfg(not(unix))]
fn check_writable(folder: &Path) -> std::io::Result<()> {
    let m = std::fs::metadata(folder)?;
    if m.permissions().readonly() {
        return Err(std::io::Error::from(std::io::ErrorKind::PermissionDenied));
    }
    Ok(())
}

fn parent_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Free space for an unprivileged writer in the file system holding `path`, in bytes
/// (`statvfs`: `f_bavail * f_frsize`); `None` where it cannot be read.
pub fn free_space_bytes(path: &Path) -> Option<u64> {
    #[cfg(unix)]
    {
        let s = rustix::fs::statvfs(path).ok()?;
        Some(s.f_bavail.saturating_mul(s.f_frsize))
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        None
    }
}

/// A file being written beside its target, created exclusively under a random name;
/// [`TempFile::persist`] renames it into place, and dropping it unpersisted removes it.
#[derive(Debug)]
pub struct TempFile {
    target: PathBuf,
    file: Option<tempfile::NamedTempFile<BufWriter<File>>>,
}

impl TempFile {
    /// Creates the temporary file for `target`, with the permission bits of the file it will
    /// replace (or `0o666` less the umask for a new file).
    pub fn create(target: &FileTarget) -> Result<Self> {
        let io = OutputError::io(&target.path);
        let name = target.path.file_name().expect("checked: a file name").to_string_lossy();
        let prefix = format!(".{name}.");
        let mut builder = tempfile::Builder::new();
        builder.prefix(&prefix).suffix(".tmp").rand_bytes(12);
        let existing = at_target(&target.path)?;
        if let Some(reason) = refusal(existing) {
            return Err(OutputError::refused(&target.path, reason));
        }
        // `create_new`: O_CREAT | O_EXCL, mode 0o666 less the umask; `make_in` draws a new
        // random name if one exists.
        let tmp = builder
            .make_in(parent_of(&target.path), |p| {
                let f = std::fs::OpenOptions::new().write(true).create_new(true).open(p)?;
                Ok(BufWriter::with_capacity(1 << 20, f))
            })
            .map_err(io)?;
        if let AtTarget::File { mode } = existing {
            set_mode(tmp.as_file().get_ref(), mode).map_err(OutputError::io(&target.path))?;
        }
        Ok(Self { target: target.path.clone(), file: Some(tmp) })
    }

    /// The buffered writer of the temporary file.
    pub fn writer(&mut self) -> &mut BufWriter<File> {
        self.file.as_mut().expect("a TempFile is written before it is persisted").as_file_mut()
    }

    /// An I/O error of this file, named by its target.
    pub fn error(&self, source: std::io::Error) -> OutputError {
        OutputError::Io { path: self.target.clone(), source }
    }

    fn finish(&mut self) -> Result<()> {
        let f = self.file.as_mut().expect("finished once");
        f.as_file_mut()
            .flush()
            .map_err(|e| OutputError::Io { path: self.target.clone(), source: e })?;
        f.as_file().get_ref().sync_all().map_err(|e| self.error(e))
    }

    /// Flushes, syncs and renames the file into place: onto an absent target without
    /// replacing anything that appeared meanwhile, onto a regular file by replacing it; a
    /// target that has become a link, folder or special file since the check is refused.
    pub fn persist(mut self) -> Result<()> {
        self.finish()?;
        let file = self.file.take().expect("persisted once");
        let at = at_target(&self.target)?;
        if let Some(reason) = refusal(at) {
            return Err(OutputError::refused(
                &self.target,
                format!("{reason} (since it was checked)"),
            ));
        }
        let landed = match at {
            AtTarget::Absent => file.persist_noclobber(&self.target),
            _ => file.persist(&self.target),
        };
        landed.map(drop).map_err(|e| self.error(e.error))
    }
}

#[cfg(unix)]
fn set_mode(file: &File, mode: u32) -> std::io::Result<()> {
    use std::os::unix::fs::PermissionsExt;
    file.set_permissions(std::fs::Permissions::from_mode(mode))
}

#[cfg(not(unix))]
fn set_mode(_file: &File, _mode: u32) -> std::io::Result<()> {
    Ok(())
}

/// Writes `bytes` to the checked `target` whole or not at all.
pub fn write_atomic(target: &FileTarget, bytes: &[u8]) -> Result<()> {
    let mut f = TempFile::create(target)?;
    f.writer().write_all(bytes).map_err(|e| f.error(e))?;
    f.persist()
}

/// Files of one command, written first and renamed into place together by
/// [`Staged::commit`]; dropped uncommitted, none of them lands.
#[derive(Debug, Default)]
pub struct Staged {
    files: Vec<TempFile>,
}

impl Staged {
    /// Nothing staged yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Stages `bytes` for `target`.
    pub fn add(&mut self, target: &FileTarget, bytes: &[u8]) -> Result<()> {
        let mut f = TempFile::create(target)?;
        f.writer().write_all(bytes).map_err(|e| f.error(e))?;
        f.finish()?;
        self.files.push(f);
        Ok(())
    }

    /// Stages a file written by the caller (a streamed record).
    pub fn push(&mut self, mut file: TempFile) -> Result<()> {
        file.finish()?;
        self.files.push(file);
        Ok(())
    }

    /// Renames every staged file into place.
    pub fn commit(self) -> Result<()> {
        for f in self.files {
            f.persist()?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn targets_are_checked_before_anything_is_written() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let ok = FileTarget::check(&d.join("a.CSV"), &["csv", "npy"]).unwrap();
        assert_eq!(ok.extension(), "csv");
        let refused = |p: PathBuf| {
            let r = FileTarget::check(&p, &["csv"]);
            assert!(matches!(r, Err(OutputError::Refused { .. })), "{p:?}: {r:?}");
        };
        refused(d.join("a.txt"));
        refused(d.join("missing/a.csv"));
        std::fs::create_dir(d.join("f.csv")).unwrap();
        refused(d.join("f.csv"));
        refused(PathBuf::from(format!("{}/", d.join("x.csv").display())));
        #[cfg(unix)]
        {
            let r = FileTarget::check(Path::new("/dev/null"), &[]);
            assert!(matches!(r, Err(OutputError::Refused { .. })), "{r:?}");
        }
        assert_eq!(std::fs::read_dir(d).unwrap().count(), 1, "only the folder f.csv");
    }

    #[test]
    fn staged_files_land_together_or_not_at_all() {
        let dir = tempfile::tempdir().unwrap();
        let a = FileTarget::check(&dir.path().join("a.json"), &[]).unwrap();
        let b = FileTarget::check(&dir.path().join("b.json"), &[]).unwrap();
        {
            let mut s = Staged::new();
            s.add(&a, b"1").unwrap();
            s.add(&b, b"2").unwrap();
        }
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0, "dropped: nothing lands");
        let mut s = Staged::new();
        s.add(&a, b"1").unwrap();
        s.add(&b, b"2").unwrap();
        s.commit().unwrap();
        assert_eq!(std::fs::read(dir.path().join("b.json")).unwrap(), b"2");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 2);
    }
}
