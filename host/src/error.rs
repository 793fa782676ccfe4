//! The host error type. Each variant says what was wrong and where (file, line, key or
//! value); only `main.rs` turns it into an exit code.

use railslip_core::ParamError;

use crate::contact_table::ProfileError;

/// Anything a CLI command can fail with.
#[derive(Debug, thiserror::Error)]
pub enum HostError {
    /// A physical parameter given on the command line or in a file is out of range.
    #[error("{0}")]
    Param(#[from] ParamError),
    /// A profile file could not be read or is malformed.
    #[error("{0}")]
    Profile(#[from] ProfileError),
    /// A scenario file or name that is malformed, unknown or out of range.
    #[error("{0}")]
    Scenario(#[from] crate::scenario::ScenarioError),
    /// A command-line value that is well-formed but unusable.
    #[error("{0}")]
    Usage(String),
    /// A snapshot file that cannot be read or resumed (`railslip run --resume`).
    #[error("{0}")]
    SnapshotFile(#[from] crate::io::snapshot_file::SnapshotFileError),
    /// A figure could not be drawn (its series do not fit together, or plotters failed).
    #[error("{0}")]
    Plot(#[from] crate::plots::PlotError),
    /// A simulation stopped with a fault (divergence) in the middle of a run.
    #[error("scenario {scenario}: the simulation stopped: {message}")]
    Simulation {
        /// The scenario.
        scenario: String,
        /// The fault, the step and the station.
        message: String,
    },
    /// The CAN plant, the rig peer or the log decoder failed (`railslip hil`, `rig`,
    /// `decode`).
    #[error("{0}")]
    Hil(#[from] crate::hil::HilError),
    /// A real-time setting (`--rt-priority`, `--cpu`, `--mlock`) out of range, not
    /// permitted, or naming no CPU.
    #[error("{0}")]
    Realtime(#[from] crate::realtime::RealtimeError),
    /// An output could not be written.
    #[error("cannot write {path}: {source}")]
    Write {
        /// The file or stream.
        path: String,
        /// The underlying I/O error.
        source: std::io::Error,
    },
}

impl HostError {
    /// [`HostError::Write`] for `path`.
    pub fn write(path: &std::path::Path, source: std::io::Error) -> Self {
        Self::Write {
            path: path.display().to_string(),
            source,
        }
    }

    /// The process exit code for this error: 2 for bad input, 1 for failures to write.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Param(_)
            | Self::Profile(_)
            | Self::Scenario(_)
            | Self::Usage(_)
            | Self::SnapshotFile(_)
            | Self::Realtime(_) => 2,
            Self::Write { .. } | Self::Plot(_) | Self::Simulation { .. } => 1,
            Self::Hil(e) => e.exit_code(),
        }
    }
}
