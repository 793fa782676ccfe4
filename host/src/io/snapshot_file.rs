//! The snapshot file of `railslip run --snapshot FILE` / `--resume FILE`: the scenario it
//! ran, as TOML, and the core snapshot of the plant, so that resuming needs nothing else.
//!
//! # Layout (little-endian)
//!
//! | bytes | field |
//! |---|---|
//! | 0..8 | magic `b"RSLPFILE"` |
//! | 8..10 | file format version, u16 ([`FILE_VERSION`]) |
//! | 10..14 | scenario length s, u32 |
//! | 14..14+s | the scenario, TOML, UTF-8 ([`Scenario::to_toml`]) |
//! | then 4 | core snapshot length c, u32 |
//! | then c | the core snapshot (`railslip_core::sim::snapshot`: its own header, CRC and configuration hash) |
//! | last 4 | CRC-32 (IEEE) of every byte before it |
//!
//! The core snapshot checks that it restores into the configuration it came from; the
//! file's CRC covers the scenario text too, so a hand-edited scenario inside a snapshot
//! file is refused rather than silently resumed with other parameters.

use std::path::Path;

use railslip_core::sim::SnapshotError;
use railslip_core::sim::snapshot::Crc32;

use super::WriteError;
use super::atomic_write::write_atomically;
use crate::plant::Plant;
use crate::scenario::{Scenario, ScenarioError};

/// The first bytes of every snapshot file.
pub const FILE_MAGIC: [u8; 8] = *b"RSLPFILE";

/// The file format version this build writes and reads.
pub const FILE_VERSION: u16 = 1;

/// Why a snapshot file could not be read or resumed. Each names the file.
#[derive(Debug, thiserror::Error)]
pub enum SnapshotFileError {
    /// The file could not be read.
    #[error("cannot read snapshot file {path}: {source}")]
    Read {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file does not start with the snapshot-file magic.
    #[error("{path} is not a railslip snapshot file")]
    NotASnapshotFile {
        /// The file.
        path: String,
    },
    /// A snapshot file of another format version.
    #[error("{path}: snapshot file format version {found}, this build reads version {supported}")]
    Version {
        /// The file.
        path: String,
        /// The version in the file.
        found: u16,
        /// The version this build reads.
        supported: u16,
    },
    /// The lengths inside the file do not add up to its size.
    #[error("{path}: snapshot file is truncated or has trailing bytes")]
    Length {
        /// The file.
        path: String,
    },
    /// The file's CRC does not match its bytes.
    #[error("{path}: snapshot file is corrupt (CRC {computed:#010x}, file says {stored:#010x})")]
    Crc {
        /// The file.
        path: String,
        /// The CRC stored in the file.
        stored: u32,
        /// The CRC of its bytes.
        computed: u32,
    },
    /// The embedded scenario is not UTF-8.
    #[error("{path}: the embedded scenario is not UTF-8 text")]
    ScenarioText {
        /// The file.
        path: String,
    },
    /// The core refused the state (another configuration, corrupt, other version, …).
    #[error("{path}: {source}")]
    Core {
        /// The file.
        path: String,
        /// Why the core refused it.
        source: SnapshotError,
    },
    /// The embedded scenario does not parse or build ([`Scenario::parse`],
    /// [`Scenario::build`]); its own message, which names the file.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
}

/// Writes `plant`'s snapshot and `scenario_toml` to `path` (through a temporary file and a
/// rename, so an interrupted write leaves no half file under the name).
///
/// # Errors
///
/// A [`WriteError`] when the file cannot be written.
pub fn save(path: &Path, scenario_toml: &str, plant: &dyn Plant) -> Result<(), WriteError> {
    let bytes = encode(scenario_toml, plant).map_err(|e| WriteError::new(path, e))?;
    write_atomically(path, &bytes)
}

/// Reads `path`: the embedded scenario TOML and the core snapshot bytes.
///
/// # Errors
///
/// A [`SnapshotFileError`] naming the file: unreadable, not a snapshot file, other version,
/// truncated, corrupt, scenario not UTF-8.
pub fn load(path: &Path) -> Result<(String, Vec<u8>), SnapshotFileError> {
    let name = path.display().to_string();
    let bytes = crate::limits::read_input(path).map_err(|source| SnapshotFileError::Read {
        path: name.clone(),
        source,
    })?;
    decode(&bytes, &name)
}

/// Reads `path`, builds its scenario's plant and restores the state into it: everything
/// `railslip run --resume FILE` needs.
///
/// # Errors
///
/// Any error of [`load`]; [`SnapshotFileError::Scenario`] for the scenario's own errors
/// ([`Scenario::parse`], [`Scenario::build`]); [`SnapshotFileError::Core`] when the core
/// refuses the state.
pub fn resume(path: &Path) -> Result<(Scenario, Box<dyn Plant>), SnapshotFileError> {
    let (toml, core) = load(path)?;
    let name = path.display().to_string();
    let scenario = Scenario::parse(&toml, &format!("{name} (embedded scenario)"))?;
    let mut plant = scenario.build()?;
    plant
        .restore(&core)
        .map_err(|source| SnapshotFileError::Core { path: name, source })?;
    Ok((scenario, plant))
}

/// The file's bytes for `scenario_toml` and `plant`'s current state.
fn encode(scenario_toml: &str, plant: &dyn Plant) -> Result<Vec<u8>, std::io::Error> {
    let mut core = vec![0; plant.snapshot_len()];
    let n = plant.snapshot(&mut core).map_err(std::io::Error::other)?;
    core.truncate(n);
    let mut out = Vec::with_capacity(core.len() + scenario_toml.len() + 32);
    out.extend_from_slice(&FILE_MAGIC);
    out.extend_from_slice(&FILE_VERSION.to_le_bytes());
    for part in [scenario_toml.as_bytes(), &core] {
        let len = u32::try_from(part.len()).map_err(std::io::Error::other)?;
        out.extend_from_slice(&len.to_le_bytes());
        out.extend_from_slice(part);
    }
    let crc = crc32(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    Ok(out)
}

/// Splits a file's bytes into (scenario TOML, core snapshot), checking magic, version,
/// lengths and CRC; `path` names the file in errors.
///
/// # Errors
///
/// A [`SnapshotFileError`]: not a snapshot file, other version, truncated, corrupt,
/// scenario not UTF-8.
pub fn decode(bytes: &[u8], path: &str) -> Result<(String, Vec<u8>), SnapshotFileError> {
    let length = || SnapshotFileError::Length { path: path.into() };
    if bytes.get(..FILE_MAGIC.len()) != Some(&FILE_MAGIC[..]) {
        return Err(SnapshotFileError::NotASnapshotFile { path: path.into() });
    }
    let mut r = Reader {
        bytes,
        at: FILE_MAGIC.len(),
    };
    let found = u16::from_le_bytes(r.array().ok_or_else(length)?);
    if found != FILE_VERSION {
        return Err(SnapshotFileError::Version {
            path: path.into(),
            found,
            supported: FILE_VERSION,
        });
    }
    let scenario = r.part().ok_or_else(length)?;
    let core = r.part().ok_or_else(length)?;
    let body_len = r.at;
    let stored = u32::from_le_bytes(r.array().ok_or_else(length)?);
    if r.at != bytes.len() {
        return Err(length());
    }
    let computed = crc32(&bytes[..body_len]);
    if computed != stored {
        return Err(SnapshotFileError::Crc {
            path: path.into(),
            stored,
            computed,
        });
    }
    let text = String::from_utf8(scenario.to_vec())
        .map_err(|_| SnapshotFileError::ScenarioText { path: path.into() })?;
    Ok((text, core.to_vec()))
}

/// A cursor over the file's bytes; `None` past the end.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        let s = self.bytes.get(self.at..self.at.checked_add(n)?)?;
        self.at += n;
        Some(s)
    }

    fn array<const N: usize>(&mut self) -> Option<[u8; N]> {
        self.take(N)?.try_into().ok()
    }

    /// A u32 length, then that many bytes.
    fn part(&mut self) -> Option<&'a [u8]> {
        let n = u32::from_le_bytes(self.array()?);
        self.take(usize::try_from(n).ok()?)
    }
}

/// The file's CRC-32 (IEEE) of `bytes`: what the last four bytes of a snapshot file hold
/// for the bytes before them.
pub fn crc32(bytes: &[u8]) -> u32 {
    let mut c = Crc32::new();
    c.update(bytes);
    c.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(scenario: &str, core: &[u8]) -> Vec<u8> {
        let mut out = FILE_MAGIC.to_vec();
        out.extend_from_slice(&FILE_VERSION.to_le_bytes());
        for part in [scenario.as_bytes(), core] {
            out.extend_from_slice(&(part.len() as u32).to_le_bytes());
            out.extend_from_slice(part);
        }
        let crc = crc32(&out);
        out.extend_from_slice(&crc.to_le_bytes());
        out
    }

    #[test]
    fn decodes_what_it_lays_out() {
        let bytes = file("name = \"x\"\n", &[1, 2, 3]);
        let (toml, core) = decode(&bytes, "f").unwrap();
        assert_eq!(toml, "name = \"x\"\n");
        assert_eq!(core, [1, 2, 3]);
    }

    #[test]
    fn rejects_each_kind_of_damage_with_its_error() {
        let good = file("name = \"x\"\n", &[1, 2, 3]);
        let err = |b: &[u8]| decode(b, "f.snap").unwrap_err();
        assert!(matches!(
            err(b"hello"),
            SnapshotFileError::NotASnapshotFile { .. }
        ));
        let mut v = good.clone();
        v[8] = 9;
        assert!(matches!(
            err(&v),
            SnapshotFileError::Version { found: 9, .. }
        ));
        for cut in [10, 20, good.len() - 1] {
            assert!(
                matches!(err(&good[..cut]), SnapshotFileError::Length { .. }),
                "{cut}"
            );
        }
        let mut v = good.clone();
        v.push(0);
        assert!(matches!(err(&v), SnapshotFileError::Length { .. }));
        let mut v = good.clone();
        v[15] ^= 0x20; // a letter of the scenario
        let e = err(&v);
        assert!(matches!(e, SnapshotFileError::Crc { .. }));
        assert!(
            e.to_string()
                .starts_with("f.snap: snapshot file is corrupt"),
            "{e}"
        );
        let bad_text = file("\u{0}", &[]);
        let mut v = bad_text.clone();
        v[14] = 0xff;
        let n = v.len() - 4;
        let crc = crc32(&v[..n]);
        v[n..].copy_from_slice(&crc.to_le_bytes());
        assert!(matches!(err(&v), SnapshotFileError::ScenarioText { .. }));
    }
}
