//! The track sizes the host can analyse. Core sizes the track by const generics
//! (`ModalTrack<MODES, SUPPORTS>`), so the host instantiates a fixed list of
//! (modes, bays) pairs and dispatches to them at run time.

use railslip_core::track::{ModalTrack, TrackError, TrackParams};

use super::model::TrackModel;

/// Modes per field the host supports.
pub const SUPPORTED_MODES: [usize; 6] = [16, 32, 64, 128, 256, 512];

/// Window lengths in sleeper bays the host supports (each at most the mode count); 30 and
/// 60 are the simulation's windows.
pub const SUPPORTED_BAYS: [usize; 8] = [8, 16, 30, 32, 60, 64, 128, 256];

/// Default modes per field for the analysis commands.
pub const DEFAULT_MODES: usize = 128;

/// Default window in bays for the analysis commands (21.92 m at 0.685 m).
pub const DEFAULT_BAYS: usize = 32;

/// The analysis does not integrate in time, so it builds the track with a step small
/// enough that core's explicit-support stability check never rejects a size, s.
pub const ANALYSIS_TIME_STEP_S: f64 = 1e-7;

macro_rules! dispatch {
    ($modes:expr, $bays:expr, $params:expr; $( ($m:literal, $b:literal) ),* $(,)?) => {
        match ($modes, $bays) {
            $( ($m, $b) => Some(model_of::<$m, { $b - 1 }>($params)), )*
            _ => None,
        }
    };
}

fn model_of<const MODES: usize, const SUPPORTS: usize>(
    params: TrackParams,
) -> Result<TrackModel, TrackError> {
    let track = Box::new(ModalTrack::<MODES, SUPPORTS>::new(
        params,
        ANALYSIS_TIME_STEP_S,
    )?);
    Ok(TrackModel::from_track(&track))
}

/// Builds the analysis model for `modes` per field over `bays` sleeper bays.
///
/// The track is built with the step [`ANALYSIS_TIME_STEP_S`]. Runs on a thread with a
/// large stack, because the largest tracks (1.5 MiB inline) are built by value.
///
/// # Errors
///
/// [`TrackModelError::Size`] for an unsupported size (the message lists the supported
/// ones), [`TrackModelError::Track`] for a configuration or parameter core rejects.
pub fn build_model(
    modes: usize,
    bays: usize,
    params: TrackParams,
) -> Result<TrackModel, TrackModelError> {
    if !SUPPORTED_MODES.contains(&modes) {
        return Err(TrackModelError::Size(format!(
            "--modes {modes} is not supported; use one of {SUPPORTED_MODES:?}"
        )));
    }
    if !SUPPORTED_BAYS.contains(&bays) || bays > modes {
        return Err(TrackModelError::Size(format!(
            "--window-bays {bays} is not supported with --modes {modes}; use one of \
             {SUPPORTED_BAYS:?} not above the mode count"
        )));
    }
    let built = std::thread::Builder::new()
        .name("track-model".into())
        .stack_size(64 << 20)
        .spawn(move || {
            dispatch!(modes, bays, params;
                (16, 8), (16, 16),
                (32, 8), (32, 16), (32, 30), (32, 32),
                (64, 8), (64, 16), (64, 30), (64, 32), (64, 60), (64, 64),
                (128, 8), (128, 16), (128, 30), (128, 32), (128, 60), (128, 64), (128, 128),
                (256, 8), (256, 16), (256, 30), (256, 32), (256, 60), (256, 64), (256, 128),
                (256, 256),
                (512, 30), (512, 60),
            )
        })
        .map_err(|e| TrackModelError::Thread(format!("cannot start the track-model thread: {e}")))?
        .join()
        .map_err(|_| TrackModelError::Thread("the track-model thread panicked".into()))?;
    match built {
        Some(Ok(model)) => Ok(model),
        Some(Err(e)) => Err(e.into()),
        None => Err(TrackModelError::Size(format!(
            "no track of {modes} modes over {bays} bays is built into this binary"
        ))),
    }
}

/// Why an analysis model could not be built or solved.
#[derive(Debug, thiserror::Error)]
pub enum TrackModelError {
    /// A size the analysis does not build.
    #[error("{0}")]
    Size(String),
    /// The model's thread could not be started, or panicked.
    #[error("{0}")]
    Thread(String),
    /// A configuration or parameter core's track rejects.
    #[error("{0}")]
    Track(#[from] TrackError),
    /// The model's stiffness has no static solution.
    #[error("track stiffness is not positive definite")]
    NotPositiveDefinite,
}
