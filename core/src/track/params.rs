//! All inputs of the modal track, as one plain `Copy` struct with defaults.

use super::moving_window::WindowParams;
use super::rail::RailSection;
use super::support::SupportLayer;
use crate::{ParamError, ValidRange};

/// Sleeper spacings accepted, m: 0.3 … 1.0 (the default 0.685 m is docs/parameters.md §2).
pub const SLEEPER_SPACING_RANGE_M: ValidRange = ValidRange::closed(0.3, 1.0);

/// Time steps accepted by the track constructor, s: (0, 1e-2]. The explicit support terms
/// set a tighter, configuration-dependent limit, also checked there ([`super::newmark`]).
pub const TIME_STEP_RANGE_S: ValidRange = ValidRange {
    min: 0.0,
    max: 1e-2,
    min_inclusive: false,
    max_inclusive: true,
};

/// The modal track's parameters. The window length is not a parameter: it is
/// (`SUPPORTS` + 1)·`sleeper_spacing_m`, always a whole number of bays. Nor is the time
/// step: it is the simulation's, given to the constructor
/// ([`ModalTrack::new`](super::ModalTrack::new)).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct TrackParams {
    /// Rail section and material (both rails). Default AS 60.
    pub rail: RailSection,
    /// One support layer per rail seat. Default: module doc of [`super::support`].
    pub support: SupportLayer,
    /// Sleeper spacing s, m, in 0.3 … 1.0. Default 0.685 (docs/parameters.md §2).
    pub sleeper_spacing_m: f64,
    /// Window position and jump rule.
    pub window: WindowParams,
}

impl TrackParams {
    /// The defaults of the field docs.
    pub const DEFAULT: Self = Self {
        rail: RailSection::AS60,
        support: SupportLayer::DEFAULT,
        sleeper_spacing_m: 0.685,
        window: WindowParams::DEFAULT,
    };

    /// Checks every field that does not depend on the window size.
    ///
    /// # Errors
    ///
    /// The first [`ParamError`] found, named `track.<field>` or `track.<group>.<field>`.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.rail.validate()?;
        self.support.validate()?;
        ParamError::check(
            "track.sleeper_spacing_m",
            self.sleeper_spacing_m,
            SLEEPER_SPACING_RANGE_M,
        )?;
        self.window.validate()?;
        Ok(())
    }
}

impl Default for TrackParams {
    /// [`TrackParams::DEFAULT`].
    fn default() -> Self {
        Self::DEFAULT
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate_and_spacing_is_range_checked() {
        TrackParams::default().validate().unwrap();
        assert_eq!(TrackParams::default(), TrackParams::DEFAULT);
        let bad = TrackParams {
            sleeper_spacing_m: 0.0,
            ..TrackParams::DEFAULT
        };
        let e = bad.validate().unwrap_err();
        assert_eq!(
            e.to_string(),
            "track.sleeper_spacing_m = 0 is outside [0.3, 1]"
        );
    }
}
