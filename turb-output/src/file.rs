//! Output files: checked before any work, written to a temporary file beside the target and
//! renamed into place; several files staged together land together or not at all.

use crate::error::{OutputError, Result};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// An output file path that has been checked: its extension is one of those allowed, its
/// folder exists, and it is absent or a regular file (never a folder, device, FIFO, socket or
/// symbolic link), and a file can be created beside it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FileTarget {
    path: PathBuf,
    extension: String,
}

impl FileTarget {
    /// Checks `path` as an output file whose lower-case extension is one of `allowed`
    /// (without the dot; any extension when `allowed` is empty).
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
        let Some(name) = path.file_name() else {
            return refuse("names a folder, not a file".into());
        };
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
        match std::fs::symlink_metadata(path) {
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(OutputError::io(path)(e)),
            Ok(m) if m.is_file() => {}
            Ok(m) if m.is_dir() => return refuse("is a folder; name a file".into()),
            Ok(m) if m.file_type().is_symlink() => {
                return refuse("is a symbolic link; name the file it points to".into());
            }
            Ok(_) => {
                return refuse(
                    "is not a regular file (a device, FIFO or socket): turb writes regular files only"
                        .into(),
                );
            }
        }
        // A probe: a file can be created (and is removed) where the temporary file will go.
        let probe = temp_path(&folder, name);
        File::create(&probe).map_err(OutputError::io(path))?;
        let _ = std::fs::remove_file(&probe);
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

fn parent_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

fn temp_path(folder: &Path, name: &std::ffi::OsStr) -> PathBuf {
    folder.join(format!(".{}.{}.tmp", name.to_string_lossy(), std::process::id()))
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

/// A file being written beside its target; [`TempFile::persist`] renames it into place, and
/// dropping it unpersisted removes it.
#[derive(Debug)]
pub struct TempFile {
    tmp: PathBuf,
    target: PathBuf,
    writer: Option<BufWriter<File>>,
}

impl TempFile {
    /// Creates the temporary file for `target`.
    pub fn create(target: &FileTarget) -> Result<Self> {
        let name = target.path.file_name().expect("checked: a file name");
        let tmp = temp_path(&parent_of(&target.path), name);
        let file = File::create(&tmp).map_err(OutputError::io(&target.path))?;
        Ok(Self {
            tmp,
            target: target.path.clone(),
            writer: Some(BufWriter::with_capacity(1 << 20, file)),
        })
    }

    /// The buffered writer of the temporary file.
    pub fn writer(&mut self) -> &mut BufWriter<File> {
        self.writer.as_mut().expect("a TempFile is written before it is persisted")
    }

    /// An I/O error of this file, named by its target.
    pub fn error(&self, source: std::io::Error) -> OutputError {
        OutputError::Io { path: self.target.clone(), source }
    }

    fn finish(&mut self) -> Result<()> {
        if let Some(w) = self.writer.take() {
            let file = w.into_inner().map_err(|e| self.error(e.into_error()))?;
            file.sync_all().map_err(|e| self.error(e))?;
        }
        Ok(())
    }

    /// Flushes, syncs and renames the file into place.
    pub fn persist(mut self) -> Result<()> {
        self.finish()?;
        std::fs::rename(&self.tmp, &self.target).map_err(|e| self.error(e))?;
        self.tmp = PathBuf::new();
        Ok(())
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        if !self.tmp.as_os_str().is_empty() {
            self.writer = None;
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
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
