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

pub mod atomic_write;
pub mod candump;
pub mod frame_log;
pub mod snapshot_file;
pub mod staging;
