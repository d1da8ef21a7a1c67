//! Path normalization: one spelling of a folder, whatever the user typed.

use crate::error::{OutputError, Result};
use std::path::{Component, Path, PathBuf};

/// The absolute, symlink-free spelling of `path`, which need not exist: the longest existing
/// ancestor is canonicalized (`std::fs::canonicalize`) and the rest is appended with `.`
/// dropped and `..` taken lexically (safe there: nothing below an absent folder can be a
/// symlink). `DIR/`, `DIR` and `./DIR` give the same result.
pub fn normalize(path: &Path) -> Result<PathBuf> {
    if path.as_os_str().is_empty() {
        return Err(OutputError::refused(path, "an empty path names no folder"));
    }
    let absolute = std::path::absolute(path).map_err(OutputError::io(path))?;
    let mut existing = absolute.as_path();
    let mut rest: Vec<Component<'_>> = Vec::new();
    let canonical = loop {
        match std::fs::canonicalize(existing) {
            Ok(c) => break c,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                let (Some(parent), Some(last)) =
                    (existing.parent(), existing.components().next_back())
                else {
                    return Err(OutputError::io(path)(e));
                };
                rest.push(last);
                existing = parent;
            }
            Err(e) => return Err(OutputError::io(path)(e)),
        }
    };
    let mut out = canonical;
    for c in rest.into_iter().rev() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => {
                out.pop();
            }
            other => out.push(other.as_os_str()),
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trailing_slash_dot_and_dotdot_name_one_folder() {
        let dir = tempfile::tempdir().unwrap();
        let base = std::fs::canonicalize(dir.path()).unwrap();
        std::fs::create_dir(base.join("a")).unwrap();
        let want = base.join("out");
        for spelling in ["out", "out/", "./out", "a/../out", "out/.", "new/../out"] {
            assert_eq!(normalize(&base.join(spelling)).unwrap(), want, "{spelling}");
        }
        assert_eq!(normalize(&base.join(".")).unwrap(), base);
        assert_eq!(normalize(&base.join("a/..")).unwrap(), base);
    }

    #[test]
    fn symlinks_resolve_to_their_target() {
        let dir = tempfile::tempdir().unwrap();
        let base = std::fs::canonicalize(dir.path()).unwrap();
        std::fs::create_dir(base.join("real")).unwrap();
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink(base.join("real"), base.join("link")).unwrap();
            assert_eq!(normalize(&base.join("link/out")).unwrap(), base.join("real/out"));
        }
    }

    #[test]
    fn empty_path_is_refused() {
        assert!(matches!(normalize(Path::new("")), Err(OutputError::Refused { .. })));
    }
}
