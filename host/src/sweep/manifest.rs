//! `manifest.json`: what a sweep directory holds: inputs, version, shard, and per case its
//! parameter values, state hash and wall time.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::plan::Param;
use crate::HostError;
use crate::io::atomic_write::write_atomically;

/// One case's record in the manifest.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct CaseEntry {
    /// Case number.
    pub case: usize,
    /// (key, value) per swept parameter.
    pub values: Vec<(String, String)>,
    /// State hash after the run, 16 hex digits.
    pub state_hash: String,
    /// Wall time of the run, s (null for a case recovered from `cases.csv` after an
    /// interruption).
    pub wall_s: Option<f64>,
    /// Real-time factor of the run (null as for `wall_s`).
    pub realtime_factor: Option<f64>,
}

/// The manifest of a sweep directory.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Manifest {
    /// railslip version that ran it.
    pub version: String,
    /// The base scenario's name.
    pub base: String,
    /// The base scenario as TOML.
    pub base_toml: String,
    /// The swept parameters.
    pub params: Vec<Param>,
    /// Cases in the whole product.
    pub total_cases: usize,
    /// Which shard this directory holds (`None` after a merge or for an unsharded sweep).
    pub shard: Option<(usize, usize)>,
    /// The cases present, sorted by number.
    pub cases: Vec<CaseEntry>,
}

impl Manifest {
    /// Reads `path` if it exists.
    ///
    /// # Errors
    ///
    /// Unreadable or malformed JSON.
    pub fn read(path: &Path) -> Result<Option<Self>, HostError> {
        match std::fs::read_to_string(path) {
            Ok(t) => serde_json::from_str(&t).map(Some).map_err(|e| {
                HostError::Usage(format!("{}: not a sweep manifest: {e}", path.display()))
            }),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(source) => Err(HostError::write(path, source)),
        }
    }

    /// Writes it to `path` (temporary file and rename).
    ///
    /// # Errors
    ///
    /// [`HostError::Write`].
    pub fn write(&mut self, path: &Path) -> Result<(), HostError> {
        self.cases.sort_by_key(|c| c.case);
        let text = serde_json::to_string_pretty(self)
            .map_err(|e| HostError::write(path, std::io::Error::other(e)))?;
        Ok(write_atomically(path, text.as_bytes())?)
    }
}
