//! The command line's error type: the sum of the failures the modules own, each kept typed
//! (with its [`source`](std::error::Error::source)), and the one place that maps a failure
//! to an exit code. Each variant says what was wrong and where (file, line, key or value);
//! only `main.rs` turns it into an exit code.

use railslip_core::ParamError;
use railslip_core::sim::StepError;
use railslip_core::track::TrackError;
use railslip_core::wagon::statics::StaticsError;

use crate::analysis::track::TrackModelError;
use crate::contact_table::{ProfileError, TableBuildError};
use crate::hil::HilError;
use crate::io::WriteError;
use crate::io::candump::CanLogError;
use crate::io::snapshot_file::SnapshotFileError;
use crate::plots::PlotError;
use crate::realtime::RealtimeError;
use crate::rig::RigError;
use crate::scenario::ScenarioError;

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
    Scenario(#[from] ScenarioError),
    /// A command-line value that is well-formed but unusable.
    #[error("{0}")]
    Usage(String),
    /// A snapshot file that cannot be read or resumed (`railslip run --resume`).
    #[error("{0}")]
    SnapshotFile(SnapshotFileError),
    /// A figure could not be drawn (its series do not fit together, or plotters failed).
    #[error("{0}")]
    Plot(PlotError),
    /// A step of the simulation diverged in the middle of a run.
    #[error("scenario {scenario}: the simulation stopped: {source}{context}")]
    Simulation {
        /// The scenario.
        scenario: String,
        /// Where the driver was, ` (step k, car body at s m)`, or empty.
        context: String,
        /// The fault, the step and the station, as core reports it.
        #[source]
        source: StepError,
    },
    /// A simulation that ran, but gave no usable linearisation or modes (`railslip modes`).
    #[error("scenario {scenario}: the simulation stopped: {message}")]
    Modes {
        /// The scenario.
        scenario: String,
        /// What failed.
        message: String,
    },
    /// The CAN plant failed (`railslip hil`).
    #[error("{0}")]
    Hil(#[from] HilError),
    /// The rig peer failed (`railslip rig`).
    #[error("{0}")]
    Rig(#[from] RigError),
    /// A candump log that cannot be read or decoded (`railslip decode`).
    #[error("{0}")]
    CanLog(#[from] CanLogError),
    /// A real-time setting (`--rt-priority`, `--cpu`, `--mlock`) out of range, not
    /// permitted, or naming no CPU.
    #[error("{0}")]
    Realtime(#[from] RealtimeError),
    /// An output could not be written.
    #[error(transparent)]
    Write(#[from] WriteError),
}

impl From<StaticsError> for HostError {
    /// A failed static solve of the wagon: a bad parameter as [`HostError::Param`], anything
    /// else as a [`HostError::Usage`] naming what failed.
    fn from(e: StaticsError) -> Self {
        match e {
            StaticsError::Param(p) => Self::Param(p),
            other => Self::Usage(other.to_string()),
        }
    }
}

impl From<TrackModelError> for HostError {
    /// A track model that could not be built: a bad parameter as [`HostError::Param`],
    /// anything else as a [`HostError::Usage`] naming what failed.
    fn from(e: TrackModelError) -> Self {
        match e {
            TrackModelError::Track(TrackError::Param(p)) => Self::Param(p),
            other => Self::Usage(other.to_string()),
        }
    }
}

impl From<TableBuildError> for HostError {
    /// A contact table that could not be built: a bad option as [`HostError::Param`], a
    /// profile that does not give the table as [`HostError::Profile`], a wheelset that
    /// does not fit the gauge as [`HostError::Usage`].
    fn from(e: TableBuildError) -> Self {
        match e {
            TableBuildError::Param(p) => Self::Param(p),
            TableBuildError::Profile(p) => Self::Profile(p),
            TableBuildError::Fit(message) => Self::Usage(message),
        }
    }
}

impl From<SnapshotFileError> for HostError {
    /// A snapshot file that cannot be resumed: its embedded scenario's own error as
    /// [`HostError::Scenario`], the rest as [`HostError::SnapshotFile`].
    fn from(e: SnapshotFileError) -> Self {
        match e {
            SnapshotFileError::Scenario(s) => Self::Scenario(s),
            other => Self::SnapshotFile(other),
        }
    }
}

impl From<PlotError> for HostError {
    /// A figure that could not be written is a [`HostError::Write`], like any output; the
    /// rest is [`HostError::Plot`].
    fn from(e: PlotError) -> Self {
        match e {
            PlotError::Write(w) => Self::Write(w),
            other => Self::Plot(other),
        }
    }
}

impl HostError {
    /// [`HostError::Write`] for `path`.
    pub fn write(path: &std::path::Path, source: std::io::Error) -> Self {
        Self::Write(WriteError::new(path, source))
    }

    /// The process exit code for this error: 2 for bad input, 1 for failures while running
    /// or writing.
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Param(_)
            | Self::Profile(_)
            | Self::Scenario(_)
            | Self::Usage(_)
            | Self::SnapshotFile(_)
            | Self::Realtime(_) => 2,
            Self::Write(_) | Self::Plot(_) | Self::Simulation { .. } | Self::Modes { .. } => 1,
            Self::Hil(e) => e.exit_code(),
            Self::Rig(e) => e.exit_code(),
            Self::CanLog(e) => e.exit_code(),
        }
    }
}
