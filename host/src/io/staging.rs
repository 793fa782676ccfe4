//! The output directory of `railslip run`, written whole or not at all: every file goes into
//! a staging directory beside it, moved into place at the end, so a run that fails (bad
//! input, divergence, a full disk) leaves no partial output directory behind.

use std::path::{Path, PathBuf};

use super::WriteError;

/// A staging directory beside the output directory, moved into place on success.
///
/// Dropping it removes whatever is left of it, so an early return, an error or a panic
/// (which unwinds through the drop) never leaves `.<name>.partial-<pid>` behind; after a
/// [`commit`](Self::commit) nothing is left to remove.
#[derive(Debug)]
pub struct Staging {
    tmp: PathBuf,
    target: PathBuf,
}

impl Staging {
    /// Creates `.<name>.partial-<pid>` next to `target`.
    ///
    /// # Errors
    ///
    /// A [`WriteError`] naming `target` if its parent cannot be written.
    pub fn create(target: &Path) -> Result<Self, WriteError> {
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let name = target
            .file_name()
            .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
        if target.exists() && !target.is_dir() {
            return Err(WriteError::new(
                target,
                std::io::Error::other("exists and is not a directory"),
            ));
        }
        std::fs::create_dir_all(&parent).map_err(|e| WriteError::new(target, e))?;
        let tmp = parent.join(format!(".{name}.partial-{}", std::process::id()));
        std::fs::create_dir(&tmp).map_err(|e| WriteError::new(target, e))?;
        Ok(Self {
            tmp,
            target: target.to_path_buf(),
        })
    }

    /// Where to write.
    pub fn path(&self) -> &Path {
        &self.tmp
    }

    /// Moves the files into the target directory.
    ///
    /// # Errors
    ///
    /// A [`WriteError`] if the move fails (the staging directory is then removed).
    pub fn commit(self) -> Result<(), WriteError> {
        self.move_into_place()
    }

    fn move_into_place(&self) -> Result<(), WriteError> {
        if !self.target.exists() {
            return std::fs::rename(&self.tmp, &self.target)
                .map_err(|e| WriteError::new(&self.target, e));
        }
        let entries = std::fs::read_dir(&self.tmp).map_err(|e| WriteError::new(&self.tmp, e))?;
        for entry in entries {
            let entry = entry.map_err(|e| WriteError::new(&self.tmp, e))?;
            let to = self.target.join(entry.file_name());
            std::fs::rename(entry.path(), &to).map_err(|e| WriteError::new(&to, e))?;
        }
        std::fs::remove_dir(&self.tmp).map_err(|e| WriteError::new(&self.tmp, e))
    }

    /// Removes the staging directory and everything in it.
    pub fn discard(self) {}
}

impl Drop for Staging {
    fn drop(&mut self) {
        // NOTE: after a successful commit the directory is gone and this fails harmlessly.
        let _ = std::fs::remove_dir_all(&self.tmp);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_while_writing_leaves_no_staging_directory() {
        let parent = std::env::temp_dir().join(format!("railslip-staging-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&parent);
        std::fs::create_dir_all(&parent).unwrap();
        let target = parent.join("out");
        let caught = std::panic::catch_unwind(|| {
            let staging = Staging::create(&target).unwrap();
            std::fs::write(staging.path().join("summary.json"), "{}").unwrap();
            panic!("an internal bug while writing");
        });
        assert!(caught.is_err());
        let left: Vec<_> = std::fs::read_dir(&parent).unwrap().collect();
        assert!(left.is_empty(), "left behind: {left:?}");
        let staging = Staging::create(&target).unwrap();
        std::fs::write(staging.path().join("summary.json"), "{}").unwrap();
        staging.commit().unwrap();
        assert!(target.join("summary.json").exists());
        let names: Vec<_> = std::fs::read_dir(&parent)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, ["out"]);
        std::fs::remove_dir_all(&parent).unwrap();
    }
}
