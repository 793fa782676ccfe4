//! Errors of the modal track: its configuration (from [`super::ModalTrack::new`]) and the
//! one thing that can go wrong on the step path, a contact outside the window.

use core::fmt;

use crate::{ParamError, Short};

/// Why a track configuration was rejected, or a contact could not be placed.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum TrackError {
    /// A parameter is not finite or outside its range (the name says which).
    Param(ParamError),
    /// The window has fewer than two sleeper bays (`SUPPORTS` = 0): there is no sleeper
    /// inside it.
    TooFewBays {
        /// Bays in the window, `SUPPORTS + 1`.
        bays: usize,
    },
    /// n_m < L_w / spacing: the shortest modal half-wavelength L_w/n_m is longer than one
    /// sleeper bay, so the window cannot resolve a bay nor the pinned-pinned mode
    /// (docs/models.md §4).
    TooFewModes {
        /// Modes per field, `MODES`.
        modes: usize,
        /// Bays in the window, `SUPPORTS + 1`.
        bays: usize,
    },
    /// The jump must be at least one bay and shorter than the window.
    JumpBays {
        /// The requested jump, bays.
        jump_bays: usize,
        /// Bays in the window.
        bays: usize,
    },
    /// After a jump the leading contact must still be inside the window:
    /// lead margin + jump length must be shorter than the window.
    LeadMargin {
        /// The requested margin, m.
        lead_margin_m: f64,
        /// The largest allowed margin, window length − jump length, m.
        max_m: f64,
    },
    /// The explicit support terms of the modified Newmark scheme are unstable at this time
    /// step: the ratio of `newmark` must be < 1.
    StepTooLarge {
        /// The time step, s.
        time_step_s: f64,
        /// The stability ratio ρ_e (must be < 1), dimensionless.
        ratio: f64,
    },
    /// A contact position outside the window [start, end] (ground coordinate, m).
    OutsideWindow {
        /// The position asked for, m.
        x_m: f64,
        /// The window's rear end, m.
        start_m: f64,
        /// The window's front end, m.
        end_m: f64,
    },
}

impl From<ParamError> for TrackError {
    fn from(e: ParamError) -> Self {
        Self::Param(e)
    }
}

impl fmt::Display for TrackError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::Param(e) => write!(f, "{e}"),
            Self::TooFewBays { bays } => write!(
                f,
                "track window has {bays} sleeper bay(s), at least 2 are needed (SUPPORTS >= 1)"
            ),
            Self::TooFewModes { modes, bays } => write!(
                f,
                "track modes = {modes} is too few for a window of {bays} sleeper bays: \
                 need modes >= bays to resolve one bay"
            ),
            Self::JumpBays { jump_bays, bays } => write!(
                f,
                "track.window.jump_bays = {jump_bays} is outside 1..{bays} (the window has {bays} bays)"
            ),
            Self::LeadMargin {
                lead_margin_m,
                max_m,
            } => write!(
                f,
                "track.window.lead_margin_m = {} is outside (0, {}): \
                 after a jump the leading contact would leave the window",
                Short(lead_margin_m),
                Short(max_m)
            ),
            Self::StepTooLarge { time_step_s, ratio } => write!(
                f,
                "track.time_step_s = {} makes the explicit support terms unstable \
                 (ratio {} >= 1): use a smaller step, fewer modes per bay or softer supports",
                Short(time_step_s),
                Short(ratio)
            ),
            Self::OutsideWindow {
                x_m,
                start_m,
                end_m,
            } => write!(
                f,
                "track position x = {} m is outside the window [{}, {}] m",
                Short(x_m),
                Short(start_m),
                Short(end_m)
            ),
        }
    }
}

impl core::error::Error for TrackError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_is_one_lowercase_line_with_the_numbers() {
        let e = TrackError::TooFewModes {
            modes: 16,
            bays: 32,
        };
        let s = e.to_string();
        assert!(s.starts_with("track modes = 16"), "{s}");
        assert!(s.contains("32"));
        let e = TrackError::from(ParamError::positive("track.sleeper_spacing_m", 0.0).unwrap_err());
        assert_eq!(
            e.to_string(),
            "track.sleeper_spacing_m = 0 is outside (0, inf)"
        );
        let e = TrackError::OutsideWindow {
            x_m: -1.0,
            start_m: 0.0,
            end_m: 10.0,
        };
        assert!(!e.to_string().ends_with('.'));
    }
}
