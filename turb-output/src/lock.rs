//! The exclusive lock of an output folder: `<out>.lock`, held from before any work until the
//! swap is done (`std::fs::File::try_lock`, an advisory `flock` on Unix).
//!
//! The lock file is removed on release while the lock is still held. A run that opened the
//! file just before its removal may then take the lock on the unlinked file; it detects that by
//! comparing the file it locked with what the path names now, and reports the folder as busy.

use crate::error::{OutputError, Result};
use std::fs::{File, OpenOptions, TryLockError};
use std::path::{Path, PathBuf};

/// A held lock; released (and its file removed) on drop.
#[derive(Debug)]
pub(crate) struct FolderLock {
    path: PathBuf,
    file: File,
}

impl FolderLock {
    /// Takes the lock at `path` without waiting; `shown` names the output folder in errors.
    pub(crate) fn acquire(path: &Path, shown: &Path) -> Result<Self> {
        let busy = || OutputError::Locked { path: shown.to_path_buf(), lock: path.to_path_buf() };
        let file = OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(path)
            .map_err(OutputError::io(path))?;
        match file.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => return Err(busy()),
            Err(TryLockError::Error(e)) => return Err(OutputError::io(path)(e)),
        }
        if !same_file(&file, path) {
            return Err(busy());
        }
        Ok(Self { path: path.to_path_buf(), file })
    }
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
        let _ = self.file.unlock();
    }
}

#[cfg(unix)]
fn same_file(file: &File, path: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (file.metadata(), std::fs::metadata(path)) {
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
        assert!(!p.exists(), "the lock file goes with the lock");
        let third = FolderLock::acquire(&p, Path::new("out")).unwrap();
        drop(third);
    }
}
