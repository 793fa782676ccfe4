//! The track sizes the host can analyse. Core sizes the track by const generics
//! (`ModalTrack<MODES, SUPPORTS>`), so the host instantiates a fixed list of
//! (modes, bays) pairs and dispatches to them at run time.

use railslip_core::track::{ModalTrack, TrackError, TrackParams};

use super::model::TrackModel;
use crate::HostError;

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
/// [`HostError::Usage`] for an unsupported size (the message lists the supported ones) or
/// a configuration core rejects; [`HostError::Param`] for a bad parameter.
pub fn build_model(
    modes: usize,
    bays: usize,
    params: TrackParams,
) -> Result<TrackModel, HostError> {
    if !SUPPORTED_MODES.contains(&modes) {
        return Err(HostError::Usage(format!(
            "--modes {modes} is not supported; use one of {SUPPORTED_MODES:?}"
        )));
    }
    if !SUPPORTED_BAYS.contains(&bays) || bays > modes {
        return Err(HostError::Usage(format!(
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
        .map_err(|e| HostError::Usage(format!("cannot start the track-model thread: {e}")))?
        .join()
        .map_err(|_| HostError::Usage("the track-model thread panicked".into()))?;
    match built {
        Some(Ok(model)) => Ok(model),
        Some(Err(e)) => Err(track_error(e)),
        None => Err(HostError::Usage(format!(
            "no track of {modes} modes over {bays} bays is built into this binary"
        ))),
    }
}

/// Maps a core track error to the host error (a parameter stays a parameter error).
pub fn track_error(e: TrackError) -> HostError {
    match e {
        TrackError::Param(p) => HostError::Param(p),
        other => HostError::Usage(other.to_string()),
    }
}
