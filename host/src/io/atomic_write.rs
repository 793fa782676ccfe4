//! Writing a file whole or not at all: through a temporary beside it and a rename, so an
//! interrupted write (a killed sweep shard, a full disk) never leaves half a file under the
//! name that readers and resumptions look for.

use std::path::{Path, PathBuf};

use super::WriteError;

/// Writes `bytes` to `path` via `path` + `.part` and a rename.
///
/// The temporary is removed whenever the write does not complete: a failed write, a rename
/// that fails (`path` is a directory, another file system) or a panic.
///
/// # Errors
///
/// A [`WriteError`] naming `path`.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), WriteError> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".part");
    let tmp = TempFile(PathBuf::from(tmp));
    std::fs::write(&tmp.0, bytes)
        .and_then(|()| std::fs::rename(&tmp.0, path))
        .map_err(|e| WriteError::new(path, e))
}

/// A temporary file, removed when dropped (after a successful rename it is already gone).
struct TempFile(PathBuf);

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn replaces_the_file_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("railslip-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let f = dir.join("cases.csv");
        write_atomically(&f, b"old").unwrap();
        write_atomically(&f, b"new").unwrap();
        assert_eq!(std::fs::read(&f).unwrap(), b"new");
        assert!(!dir.join("cases.csv.part").exists());
        let e = write_atomically(&dir.join("missing/x.csv"), b"x").unwrap_err();
        assert!(e.to_string().contains("missing/x.csv"), "{e}");
        // A rename onto a directory fails after the temporary was written: it is removed.
        let d = dir.join("d");
        std::fs::create_dir(&d).unwrap();
        write_atomically(&d, b"x").unwrap_err();
        assert!(!dir.join("d.part").exists(), "d.part left behind");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
