//! Why a snapshot could not be written or restored.

use core::fmt;

/// Why [`Simulation::snapshot`](crate::sim::Simulation::snapshot) or
/// [`Simulation::restore`](crate::sim::Simulation::restore) failed. A failed restore leaves
/// the simulation as it was.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum SnapshotError {
    /// The caller's buffer cannot hold the snapshot.
    BufferTooSmall {
        /// Bytes the snapshot needs.
        needed: usize,
        /// Bytes the buffer has.
        available: usize,
    },
    /// The bytes are shorter (truncated) or longer (trailing bytes) than the header says.
    Length {
        /// Bytes given.
        len: usize,
        /// Bytes the header (or, before a whole header, the header itself) requires.
        expected: usize,
    },
    /// The bytes do not start with the snapshot magic: not a railslip snapshot.
    NotASnapshot,
    /// A snapshot of another format version.
    Version {
        /// The version in the bytes.
        found: u16,
        /// The version this build reads and writes.
        supported: u16,
    },
    /// The CRC does not match: the bytes were changed after writing.
    Crc {
        /// The CRC in the header.
        stored: u32,
        /// The CRC of the bytes as given.
        computed: u32,
    },
    /// The snapshot is of another configuration (parameters, contact table or sizes).
    Config {
        /// The configuration hash in the snapshot.
        snapshot: u64,
        /// This simulation's configuration hash.
        simulation: u64,
    },
    /// The payload does not decode as this simulation's state (it passed the CRC, so it
    /// was written that way: a bug, or a hand-made file).
    Malformed,
    /// The payload decodes, but to a state `step()` must not start from.
    Invalid {
        /// What is wrong, e.g. `friction law`.
        what: &'static str,
    },
}

impl fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::BufferTooSmall { needed, available } => write!(
                f,
                "snapshot needs {needed} bytes, the buffer has {available}"
            ),
            Self::Length { len, expected } if len < expected => {
                write!(f, "snapshot is truncated: {len} bytes, expected {expected}")
            }
            Self::Length { len, expected } => write!(
                f,
                "snapshot has trailing bytes: {len} bytes, expected {expected}"
            ),
            Self::NotASnapshot => f.write_str("not a railslip snapshot (bad magic)"),
            Self::Version { found, supported } => write!(
                f,
                "snapshot format version {found}, this build reads version {supported}"
            ),
            Self::Crc { stored, computed } => write!(
                f,
                "snapshot is corrupt: CRC {computed:#010x}, header says {stored:#010x}"
            ),
            Self::Config {
                snapshot,
                simulation,
            } => write!(
                f,
                "snapshot is of another configuration: {snapshot:#018x}, this simulation is {simulation:#018x}"
            ),
            Self::Malformed => f.write_str("snapshot payload does not decode"),
            Self::Invalid { what } => write!(f, "snapshot holds an invalid {what}"),
        }
    }
}

impl core::error::Error for SnapshotError {}
