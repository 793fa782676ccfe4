//! `summary.json`: one object per run.

use serde::{Deserialize, Serialize};

use crate::analysis::wheel_stats::WheelSummary;

/// The summary of one run.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// Running speed, m/s.
    pub speed_m_s: f64,
    /// Speed / sleeper spacing, Hz.
    pub sleeper_passing_hz: f64,
    /// Simulated time, s.
    pub sim_s: f64,
    /// Wall-clock time of the stepping, s.
    pub wall_s: f64,
    /// sim_s / wall_s.
    pub realtime_factor: f64,
    /// Steps taken.
    pub steps: u64,
    /// FNV-1a state hash after the last step, 16 hex digits.
    pub state_hash: String,
    /// Rate of the arc series the dominant frequencies come from, Hz.
    pub analysis_hz: f64,
    /// Per wheel, wheelset 1 first, high rail before low.
    pub wheels: Vec<WheelSummary>,
}
