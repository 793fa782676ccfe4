//! `summary.json`: one object per run.

use serde::{Deserialize, Serialize};

use crate::analysis::wheel_stats::WheelSummary;
pub use crate::scenario::resolution::ResolutionSummary;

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
    /// How the run started.
    #[serde(default)]
    pub start: StartSummary,
    /// The run's resolution and the convergence study's verdict on it.
    #[serde(default)]
    pub resolution: ResolutionSummary,
    /// Per wheel, wheelset 1 first, high rail before low.
    pub wheels: Vec<WheelSummary>,
}

/// How a run started ([`railslip_core::sim::StaticStart`]).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct StartSummary {
    /// `"equilibrium"`: every DOF in static equilibrium, no start transient. `"released"`:
    /// the full equilibrium was not found (a different profile on each rail), so the wagon
    /// started balanced with the wheelsets' longitudinal and lateral translations and the
    /// wheels' yaw held at the centred pose, released at the first step.
    pub kind: String,
    /// With `"released"`: the largest holding force (N) or moment (N m).
    pub held_force_n: Option<f64>,
    /// With `"released"`: the DOF it held.
    pub held_dof: Option<String>,
}

impl StartSummary {
    /// The summary of `start`.
    pub fn of(start: railslip_core::sim::StaticStart) -> Self {
        match start {
            railslip_core::sim::StaticStart::Free => Self {
                kind: "equilibrium".into(),
                held_force_n: None,
                held_dof: None,
            },
            railslip_core::sim::StaticStart::Released { held_force_n, at } => Self {
                kind: "released".into(),
                held_force_n: Some(held_force_n),
                held_dof: Some(at.name().into()),
            },
        }
    }

    /// One line for the human summary.
    pub fn line(&self) -> String {
        match (self.held_force_n, &self.held_dof) {
            (Some(f), Some(dof)) => format!(
                "start: wheelsets released from the centred pose (no full static equilibrium; \
                 largest holding force {:.1} kN at {dof})",
                f / 1e3
            ),
            _ => "start: static equilibrium".to_string(),
        }
    }
}
