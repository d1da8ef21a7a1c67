//! The exclusive lock of an output folder: `<out>.lock`, held from before any work until the
//! swap is done (`std::fs::File::try_lock`, an advisory `flock` on Unix).
//!
//! The lock file is opened without following a symbolic link (a link there is refused, so
//! `ln -s /some/path out.lock` makes turb create nothing) and without blocking (a FIFO there
//! is refused, not waited on). A run creates it exclusively when it is absent, writes
//! [`SIGNATURE`] into it and removes it on release, while the lock is still held. A lock file
//! that was there before is only locked, never written to, and deleted on release only if
//! it holds exactly the signature (the lock of a killed run); a user's file of that name is
//! left as it was. A run that opened the file just before another's removal may take the lock on
//! the unlinked file; it detects that by comparing the file it locked with what the path
//! names now, and reports the folder as busy.

use crate::error::{OutputError, Result};
use std::fs::{File, OpenOptions, TryLockError};
use std::path::{Path, PathBuf};

/// The content of a lock file turb created.
pub(crate) const SIGNATURE: &[u8] = b"turb output lock\n";

/// A held lock; released on drop, and its file removed if it is turb's.
#[derive(Debug)]
pub(crate) struct FolderLock {
    path: PathBuf,
    file: File,
    created: bool,
}

impl FolderLock {
    /// Takes the lock at `path` without waiting; `shown` names the output folder in errors.
    pub(crate) fn acquire(path: &Path, shown: &Path) -> Result<Self> {
        let busy = || OutputError::Locked { path: shown.to_path_buf(), lock: path.to_path_buf() };
        let (file, created) = open_lock_file(path)?;
        match file.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => return Err(busy()),
            Err(TryLockError::Error(e)) => return Err(OutputError::io(path)(e)),
        }
        if !same_file(&file, path) {
            return Err(busy());
        }
        Ok(Self { path: path.to_path_buf(), file, created })
    }
}

/// The lock file, created exclusively, or opened as it is, and whether it is turb's (created
/// now, or holding [`SIGNATURE`]): never through a symbolic link, never a FIFO, device or
/// folder.
fn open_lock_file(path: &Path) -> Result<(File, bool)> {
    use std::io::Read;
    let io = OutputError::io(path);
    let refuse = |what: &str| {
        OutputError::refused(
            path,
            format!(
                "{what}: turb locks a regular file there; remove it or name another output folder"
            ),
        )
    };
    if let Some(created) = create_signed(path)? {
        return Ok((created, true));
    }
    let mut options = OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        let flags = rustix::fs::OFlags::NOFOLLOW | rustix::fs::OFlags::NONBLOCK;
        options.custom_flags(flags.bits() as i32);
    }
    let file = match options.open(path) {
        Ok(f) => f,
        Err(e) if is_symlink(path) => {
            let _ = e;
            return Err(refuse("is a symbolic link"));
        }
        Err(e) => return Err(io(e)),
    };
    let meta = file.metadata().map_err(OutputError::io(path))?;
    if !meta.is_file() {
        return Err(refuse("is not a regular file"));
    }
    let mut head = Vec::new();
    (&file)
        .take(SIGNATURE.len() as u64 + 1)
        .read_to_end(&mut head)
        .map_err(OutputError::io(path))?;
    Ok((file, head == SIGNATURE))
}

/// Creates the lock file at `path` already holding [`SIGNATURE`], so that no kill can leave
/// an unsigned one: the signature goes into a temporary file `.<name>.<random>.tmp`
/// (created exclusively) that is then hard-linked to `path` (`link` fails on any existing
/// name, a symbolic link included, and never follows one) and unlinked. `None` if `path`
/// exists. Where hard links are not offered, the file is created exclusively and signed.
fn create_signed(path: &Path) -> Result<Option<File>> {
    use std::io::Write;
    let io = |e: std::io::Error| OutputError::Io { path: path.to_path_buf(), source: e };
    let folder = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let mut tmp = tempfile::Builder::new()
        .prefix(&format!(".{name}."))
        .suffix(".tmp")
        .rand_bytes(12)
        .make_in(folder, |p| OpenOptions::new().read(true).write(true).create_new(true).open(p))
        .map_err(io)?;
    tmp.as_file_mut().write_all(SIGNATURE).map_err(io)?;
    match std::fs::hard_link(tmp.path(), path) {
        Ok(()) => Ok(Some(tmp.as_file().try_clone().map_err(io)?)),
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => Ok(None),
        Err(_) => match OpenOptions::new().write(true).create_new(true).open(path) {
            Ok(mut f) => {
                f.write_all(SIGNATURE).map_err(io)?;
                Ok(Some(f))
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => Ok(None),
            Err(e) => Err(io(e)),
        },
    }
}

/// Whether `path` is a temporary file of [`create_signed`] for the lock `lock_name` that a
/// kill left: `.<lock_name>.<12 letters or digits>.tmp`, a regular file holding the
/// signature or nothing.
pub(crate) fn is_left_lock_temporary(path: &Path, lock_name: &str) -> bool {
    let Some(name) = path.file_name().map(|n| n.to_string_lossy().into_owned()) else {
        return false;
    };
    let random = name.strip_prefix(&format!(".{lock_name}.")).and_then(|r| r.strip_suffix(".tmp"));
    let form =
        random.is_some_and(|r| r.len() == 12 && r.bytes().all(|b| b.is_ascii_alphanumeric()));
    form && std::fs::symlink_metadata(path)
        .is_ok_and(|m| m.is_file() && m.len() <= SIGNATURE.len() as u64)
        && std::fs::read(path).is_ok_and(|b| b.is_empty() || b == SIGNATURE)
}

fn is_symlink(path: &Path) -> bool {
    std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink())
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        if self.created && same_file(&self.file, &self.path) {
            let _ = std::fs::remove_file(&self.path);
        }
        let _ = self.file.unlock();
    }
}

#[cfg(unix)]
fn same_file(file: &File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (file.metadata(), std::fs::symlink_metadata(path)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

#[cfg(not(unix))]
fn same_file(_file: &File, path: &Path) -> bool {
    path.exists()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_lock_is_refused_until_the_first_is_released() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.lock");
        let first = FolderLock::acquire(&p, Path::new("out")).unwrap();
        let second = FolderLock::acquire(&p, Path::new("out"));
        assert!(matches!(second, Err(OutputError::Locked { .. })), "{second:?}");
        drop(first);
        assert!(!p.exists(), "the lock file this run created goes with the lock");
        let third = FolderLock::acquire(&p, Path::new("out")).unwrap();
        drop(third);
    }

    #[test]
    fn a_lock_file_that_was_there_is_locked_but_never_deleted_or_written() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.lock");
        std::fs::write(&p, b"the user's notes").unwrap();
        let held = FolderLock::acquire(&p, Path::new("out")).unwrap();
        assert!(matches!(
            FolderLock::acquire(&p, Path::new("out")),
            Err(OutputError::Locked { .. })
        ));
        drop(held);
        assert_eq!(std::fs::read(&p).unwrap(), b"the user's notes");
        // The lock a killed run left (its signature alone) is removed by the next release.
        std::fs::write(&p, SIGNATURE).unwrap();
        drop(FolderLock::acquire(&p, Path::new("out")).unwrap());
        assert!(!p.exists());
    }

    #[cfg(unix)]
    #[test]
    fn a_symbolic_link_at_the_lock_is_refused_and_its_target_not_created() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("out.lock");
        let target = dir.path().join("elsewhere");
        std::os::unix::fs::symlink(&target, &p).unwrap();
        let r = FolderLock::acquire(&p, Path::new("out"));
        assert!(matches!(r, Err(OutputError::Refused { .. })), "{r:?}");
        assert!(!target.exists(), "nothing created through the link");
        assert!(is_symlink(&p), "the link is left as it was");
    }
}
