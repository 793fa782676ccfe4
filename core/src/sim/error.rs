//! Errors of building a [`Simulation`](super::Simulation) and of stepping it.
//!
//! `ConfigError` comes only from `Simulation::new` (and `restore`): everything is checked
//! there, once. `StepError` is divergence detected inside the step that caused it; the
//! simulation then stays faulted until it is reset.

use core::fmt;

use super::stability::ExplicitTerm;
use crate::contact::table::TableError;
use crate::track::TrackError;
use crate::wagon::dof::{DofIndex, WheelId};
use crate::wagon::statics::StaticsError;
use crate::{ParamError, Short};

/// Why a configuration was rejected by `Simulation::new`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum ConfigError {
    /// A parameter is out of range (wagon, curve, friction, step, speed, …).
    Param(ParamError),
    /// The track parameters do not fit the track sizes, or are out of range.
    Track(TrackError),
    /// The contact table is invalid.
    Table(TableError),
    /// The static equilibrium of wagon and track could not be found.
    Statics(StaticsError),
    /// The contact table does not cover the lateral range the wheels may reach.
    TableRange {
        /// The largest shift the table covers, m.
        covered_m: f64,
        /// The shift it must cover: flangeway clearance plus margin, m.
        required_m: f64,
    },
    /// The wagon's contacts do not fit inside the track window with the required margins.
    WindowTooShort {
        /// The window length, m.
        window_m: f64,
        /// The length the wagon's contacts and the margins need, m.
        required_m: f64,
    },
    /// The step is too large for an explicitly treated force (`stability` module): its
    /// stability ratio ρ reaches the term's limit.
    StepTooLarge {
        /// The step, s.
        step_s: f64,
        /// The term that fails.
        term: ExplicitTerm,
        /// The DOF it fails on, if a wagon DOF.
        dof: Option<DofIndex>,
        /// ρ found (dimensionless).
        ratio: f64,
        /// The term's limit on ρ (dimensionless).
        limit: f64,
        /// The largest step the term accepts, s.
        largest_step_s: f64,
    },
    /// The speed is too low for the step: the creep damping G·a·b·C/V of the wheel–rail
    /// contacts, explicit in the wagon's step, grows as 1/V.
    SpeedTooLow {
        /// The speed, m/s.
        speed_mps: f64,
        /// The step, s.
        step_s: f64,
        /// The lowest speed this step holds, m/s.
        lowest_mps: f64,
        /// The largest step this speed holds, s.
        largest_step_s: f64,
    },
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Param(e) => e.fmt(f),
            Self::Track(e) => write!(f, "track: {e}"),
            Self::Table(e) => write!(f, "contact table: {e}"),
            Self::Statics(e) => write!(f, "static equilibrium: {e}"),
            Self::TableRange {
                covered_m,
                required_m,
            } => write!(
                f,
                "contact table covers ±{} mm of lateral shift, the wheels need ±{} mm",
                Short(covered_m * 1e3),
                Short(required_m * 1e3)
            ),
            Self::WindowTooShort {
                window_m,
                required_m,
            } => write!(
                f,
                "track window of {} m is shorter than the {} m the wagon's contacts and margins need",
                Short(*window_m),
                Short(*required_m)
            ),
            Self::StepTooLarge {
                step_s,
                term,
                dof,
                ratio,
                limit,
                largest_step_s,
            } => {
                write!(
                    f,
                    "step_s = {} is above the stability limit of the {}",
                    Short(*step_s),
                    term.name()
                )?;
                if let Some(d) = dof {
                    write!(f, " (on {})", d.name())?;
                }
                write!(
                    f,
                    ": ratio {} ≥ {}; use step_s ≤ {}",
                    Short(*ratio),
                    Short(*limit),
                    Short(*largest_step_s)
                )
            }
            Self::SpeedTooLow {
                speed_mps,
                step_s,
                lowest_mps,
                largest_step_s,
            } => write!(
                f,
                "speed {} m/s is too low for step_s = {}: the explicit creep damping G·a·b·C/V \
                 needs a speed ≥ {} m/s ({} km/h) at this step, or step_s ≤ {} at this speed",
                Short(*speed_mps),
                Short(*step_s),
                Short(*lowest_mps),
                Short(lowest_mps * 3.6),
                Short(*largest_step_s)
            ),
        }
    }
}

impl core::error::Error for ConfigError {}

impl From<ParamError> for ConfigError {
    fn from(e: ParamError) -> Self {
        Self::Param(e)
    }
}

impl From<TrackError> for ConfigError {
    fn from(e: TrackError) -> Self {
        Self::Track(e)
    }
}

impl From<TableError> for ConfigError {
    fn from(e: TableError) -> Self {
        Self::Table(e)
    }
}

/// What diverged.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Divergence {
    /// A wagon state variable became NaN or infinite.
    WagonState {
        /// The DOF index (see [`crate::wagon::dof`]).
        dof: u8,
    },
    /// A wheel's normal force became NaN or infinite.
    NormalForce {
        /// The wheel.
        wheel: WheelId,
    },
    /// A wheel penetrated the rail past any physical bound.
    Penetration {
        /// The wheel.
        wheel: WheelId,
        /// The penetration, m.
        penetration_m: f64,
    },
    /// The track state became NaN or infinite.
    TrackState,
    /// A contact left the track window.
    OutsideWindow {
        /// The wheel.
        wheel: WheelId,
    },
}

/// Divergence detected in a step. The simulation is faulted until `reset`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct StepError {
    /// The step (counter value) in which it was detected.
    pub step: u64,
    /// What diverged.
    pub divergence: Divergence,
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "step {}: ", self.step)?;
        match self.divergence {
            Divergence::WagonState { dof } => {
                let name = crate::wagon::dof::DofIndex::new(dof as usize)
                    .map_or("?", crate::wagon::dof::DofIndex::name);
                write!(f, "wagon state {name} is not finite")
            }
            Divergence::NormalForce { wheel } => {
                write!(
                    f,
                    "normal force on wheel {} is NaN or infinite",
                    wheel_label(wheel)
                )
            }
            Divergence::Penetration {
                wheel,
                penetration_m,
            } => write!(
                f,
                "wheel {} penetrates the rail by {} mm, past the physical bound",
                wheel_label(wheel),
                Short(penetration_m * 1e3)
            ),
            Divergence::TrackState => f.write_str("track state is not finite"),
            Divergence::OutsideWindow { wheel } => {
                write!(f, "wheel {} left the track window", wheel_label(wheel))
            }
        }
    }
}

impl core::error::Error for StepError {}

/// `3 (wheelset 2, left)` style label: 1-based wheel number, wheelset and side.
fn wheel_label(wheel: WheelId) -> WheelLabel {
    WheelLabel(wheel)
}

struct WheelLabel(WheelId);

impl fmt::Display for WheelLabel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let i = self.0.index();
        let side = if i.is_multiple_of(2) { "left" } else { "right" };
        write!(f, "{} (wheelset {}, {side})", i + 1, i / 2 + 1)
    }
}
