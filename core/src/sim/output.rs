//! What one step produces: the quantities the paper plots, per wheel, plus time and
//! distance. Fixed size, `Copy`, rewritten in place every step.

pub use crate::contact::output::{PointOutput, WheelOutput};
pub use crate::contact::table::{FLANGE, TREAD};
use crate::wagon::dof::WheelId;

/// Number of wheels: 4 wheelsets × 2.
pub const WHEELS: usize = 8;

/// The output of one step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct StepOutput {
    /// Steps taken since the start (or the last reset).
    pub step: u64,
    /// Simulated time, s (= step × h).
    pub time_s: f64,
    /// Distance of the car body's centre along the alignment, m.
    pub distance_m: f64,
    /// Running speed, m/s.
    pub speed_mps: f64,
    /// Wheels in the order 1L, 1R, 2L, 2R, … (wheelset 1 leads).
    pub wheels: [WheelOutput; WHEELS],
    /// Whether the track window jumped in this step.
    pub window_jumped: bool,
}

impl StepOutput {
    /// The output of `wheel`.
    pub fn wheel(&self, wheel: WheelId) -> &WheelOutput {
        &self.wheels[wheel.index()]
    }
}
