//! Printing a command's report as text or as one JSON object.

use std::io::Write;

use serde::Serialize;

use crate::HostError;
use crate::io::WriteError;

/// A command's result: serialisable for `--json`, and readable as text.
pub trait Report: Serialize {
    /// The human-readable form, one quantity per line with its unit.
    fn human(&self) -> String;
}

/// Writes `report` to stdout, as JSON (one object, one line) or as text.
///
/// # Errors
///
/// [`HostError::Write`] when stdout is closed.
pub fn emit<R: Report>(report: &R, json: bool) -> Result<(), HostError> {
    let text = if json {
        serde_json::to_string(report).map_err(|e| {
            HostError::Write(WriteError::named("<stdout>", std::io::Error::other(e)))
        })?
    } else {
        report.human()
    };
    let mut out = std::io::stdout().lock();
    writeln!(out, "{}", text.trim_end())
        .map_err(|source| HostError::Write(WriteError::named("<stdout>", source)))
}
