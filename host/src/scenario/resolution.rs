//! What the convergence study found at the resolutions it was run at on the paper's two
//! cases (README, "Resolution and convergence"), so that a run at a cheaper resolution says
//! what it gives up. A record of `railslip converge` runs, not a computation: a resolution
//! not listed is reported as not studied. `tests/tests/convergence.rs` holds the default's
//! entry to the study itself.

use serde::{Deserialize, Serialize};

use crate::scenario::spec::{SCENARIO_MODES, SCENARIO_STEP_S};

/// A run's resolution and the study's verdict on it.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, Default)]
pub struct ResolutionSummary {
    /// Modes per rail field.
    pub modes: usize,
    /// Time step, s.
    pub step_s: f64,
    /// Sleeper bays in the track window.
    pub window_bays: usize,
    /// The convergence study's verdict at this resolution on paper-240m and paper-420m.
    pub study: String,
}

/// The study's verdicts: (modes, steps in s, window bays, verdict).
const RECORDED: [(usize, &[f64], usize, &str); 4] = [
    (
        SCENARIO_MODES,
        &[SCENARIO_STEP_S],
        crate::plant::WINDOW_BAYS,
        "converged on paper-240m and paper-420m (the default)",
    ),
    (
        128,
        &[5e-5, 2.5e-5],
        30,
        "converged on paper-420m; not on paper-240m (wheelset 2 high's peak creep force \
         factor 2.5 % below 256 modes)",
    ),
    (
        64,
        &[1e-4, 5e-5],
        30,
        "not converged: on paper-420m wheelset 3 high's harmonics and margin move with the \
         modes",
    ),
    (
        32,
        &[1e-4],
        30,
        "not converged: keeps 6 % of the sleeper support's stiffness variation; verdicts \
         only, not corrugation numbers",
    ),
];

impl ResolutionSummary {
    /// The resolution and the study's verdict on it.
    pub fn of(modes: usize, step_s: f64, window_bays: usize) -> Self {
        let study = RECORDED
            .iter()
            .find(|(m, steps, b, _)| {
                *m == modes
                    && *b == window_bays
                    && steps.iter().any(|h| (step_s / h - 1.0).abs() < 1e-9)
            })
            .map_or_else(
                || "not studied; `railslip converge` judges it".to_string(),
                |(_, _, _, v)| (*v).to_string(),
            );
        Self {
            modes,
            step_s,
            window_bays,
            study,
        }
    }

    /// One line for the human summary.
    pub fn line(&self) -> String {
        format!(
            "resolution: {} modes, h = {:e} s, {} bays: {}",
            self.modes, self.step_s, self.window_bays, self.study
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default is recorded as converged, and no resolution has two entries (a second
    /// would be shadowed).
    #[test]
    fn the_default_is_recorded_and_entries_are_distinct() {
        let d = ResolutionSummary::of(SCENARIO_MODES, SCENARIO_STEP_S, crate::plant::WINDOW_BAYS);
        assert!(
            d.study
                .starts_with("converged on paper-240m and paper-420m"),
            "{}",
            d.study
        );
        let all: Vec<(usize, u64, usize)> = RECORDED
            .iter()
            .flat_map(|(m, steps, b, _)| steps.iter().map(move |h| (*m, h.to_bits(), *b)))
            .collect();
        for (i, a) in all.iter().enumerate() {
            assert!(!all[i + 1..].contains(a), "duplicate entry {a:?}");
        }
        assert!(
            ResolutionSummary::of(512, 1.25e-5, 30)
                .study
                .starts_with("not studied")
        );
    }
}
