//! File-system transactions and file formats: what the host writes whole or not at all, and
//! the files it reads and writes besides scenarios and profiles.
//!
//! - [`atomic_write`]: one file, through a temporary beside it and a rename;
//! - [`staging`]: one output directory, through a staging directory beside it;
//! - [`snapshot_file`]: the snapshot file of `run --snapshot` / `--resume` (the scenario
//!   and the core snapshot);
//! - [`frame_log`]: the JSON-lines log of CAN frames (`hil --record`, `rig --record`,
//!   `decode`), written on its own thread;
//! - [`candump`]: reading `candump -L` logs into that form (`railslip decode`).
//!
//! Input files are read through [`crate::limits::read_input`], which bounds their size.
//!
//! A write that fails is a [`WriteError`] naming the file or stream; each format has its
//! own error for what it reads ([`snapshot_file::SnapshotFileError`],
//! [`candump::CanLogError`]) and the frame log for its file ([`frame_log::FrameLogError`]).

pub mod atomic_write;
pub mod candump;
pub mod frame_log;
pub mod snapshot_file;
pub mod staging;

use std::path::Path;

/// A file or stream that could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {path}: {source}")]
pub struct WriteError {
    /// The file or stream (`stdout`).
    pub path: String,
    /// The underlying I/O error.
    #[source]
    pub source: std::io::Error,
}

impl WriteError {
    /// The failure to write `path`.
    pub fn new(path: &Path, source: std::io::Error) -> Self {
        Self::named(path.display().to_string(), source)
    }

    /// The failure to write what `name` names (a stream, or a path already shown).
    pub fn named(name: impl Into<String>, source: std::io::Error) -> Self {
        Self {
            path: name.into(),
            source,
        }
    }
}
