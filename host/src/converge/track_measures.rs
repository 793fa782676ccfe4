//! The track's own measures of a mode count: what the modal rail resolves of the sleeper
//! support, independent of the wagon.
//!
//! - The **deflection difference**: the static deflection under a 130 kN vertical point
//!   load mid-way between two sleepers minus that above a sleeper. It is the stiffness
//!   variation a rolling wheel feels once per bay, the excitation of the sleeper passing
//!   frequency; a truncated mode set smooths it away.
//! - The vertical **pinned-pinned frequency**: the rail's bending wave with nodes at the
//!   sleepers, which only a mode set of more than two modes per bay carries.
//!
//! Both on the simulation's window of the resolution's bays.

use railslip_core::track::TrackParams;
use serde::Serialize;

use crate::analysis::track::{self as ta, Direction, Position, TrackModelError};

/// The point load of the deflection difference, N: about the paper wagon's static wheel
/// load (26.5 t axle).
pub const DEFLECTION_LOAD_N: f64 = 130_000.0;

/// The measures of one mode count.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrackMeasures {
    /// Modes per field.
    pub modes: usize,
    /// Sleeper bays in the window.
    pub window_bays: usize,
    /// Mid-span minus sleeper static deflection under [`DEFLECTION_LOAD_N`], m.
    pub deflection_difference_m: f64,
    /// Vertical pinned-pinned frequency, Hz (`None`: the mode set has none).
    pub pinned_pinned_hz: Option<f64>,
}

/// The measures of `modes` modes per field over a window of `window_bays` bays with
/// `params`.
///
/// # Errors
///
/// [`TrackModelError::Size`] for a size the analysis does not build.
pub fn track_measures(
    modes: usize,
    window_bays: usize,
    params: TrackParams,
) -> Result<TrackMeasures, TrackModelError> {
    let model = ta::build_model(modes, window_bays, params)?;
    let at = |p: Position| {
        let xi = p.window_coordinate_m(&model);
        ta::static_deflection(&model, Direction::Vertical, xi, DEFLECTION_LOAD_N)
            .ok_or(TrackModelError::NotPositiveDefinite)
    };
    let difference = at(Position::Midspan)? - at(Position::Sleeper)?;
    let natural = ta::natural_modes(&model, Direction::Vertical);
    let pinned = ta::pinned_pinned(&model, Direction::Vertical, &natural).map(|p| p.frequency_hz);
    Ok(TrackMeasures {
        modes,
        window_bays,
        deflection_difference_m: difference,
        pinned_pinned_hz: pinned,
    })
}
