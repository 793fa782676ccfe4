//! The per-step time budget (`railslip budget`): how long `step()` takes on this machine,
//! as a distribution, and whether a step rate fits with margin.
//!
//! The measurement: [`WARMUP_STEPS`] untimed steps (caches, branch predictors, the first
//! window jumps), then each step timed on its own with the monotonic clock and recorded in
//! an HDR histogram allocated beforehand (1 ns to 10 s at 3 significant digits: quantiles
//! within 0.1 %), so nothing allocates while timing. The maximum is kept exactly beside it.
//!
//! By default the thread runs under normal scheduling on any CPU, so the tail includes
//! whatever the machine's other load and the kernel add. `--rt-priority`, `--cpu` and
//! `--mlock` ([`crate::realtime`]) time it as a rig runs the plant: SCHED_FIFO, pinned to
//! one CPU, memory locked. The machine's own wake-up latency under the same settings
//! ([`crate::wakeup`]) is measured beside it, since a paced step starts only when the
//! thread wakes: the second margin is the budget over both tails together. On a virtual
//! machine the host's preemption shows in both; treat p99.99 and the maximum as upper
//! bounds.

use std::time::Instant;

use hdrhistogram::Histogram;
use railslip_core::sim::StepError;

use crate::plant::Plant;

/// Untimed steps before timing.
pub const WARMUP_STEPS: u64 = 2_000;

/// The margin a step rate needs to count as fitting: the budget at least twice p99.99.
pub const REQUIRED_MARGIN: f64 = 2.0;

/// Largest step time the histogram resolves, ns (10 s); longer steps count as 10 s.
const HISTOGRAM_MAX_NS: u64 = 10_000_000_000;

/// The distribution of step times, ns. Quantiles are the HDR histogram's, at most 0.1 %
/// above the exact value and never above `max_ns`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepTimes {
    /// Steps timed (after the warm-up).
    pub steps: u64,
    /// Median step time, ns.
    pub median_ns: u64,
    /// 99th percentile, ns.
    pub p99_ns: u64,
    /// 99.99th percentile, ns.
    pub p9999_ns: u64,
    /// Longest step, ns (exact).
    pub max_ns: u64,
    /// Mean step time, ns.
    pub mean_ns: f64,
}

/// Runs [`WARMUP_STEPS`] steps, then times `steps` steps one by one.
///
/// # Errors
///
/// The [`StepError`] of a step that diverged (warm-up included).
pub fn measure(plant: &mut dyn Plant, steps: u64) -> Result<StepTimes, StepError> {
    for _ in 0..WARMUP_STEPS {
        plant.step()?;
    }
    // NOTE: 3 significant digits over 1 ns … 10 s: about 200 KiB, allocated here, once.
    let mut h = Histogram::<u64>::new_with_bounds(1, HISTOGRAM_MAX_NS, 3)
        .expect("constant, valid histogram bounds");
    let mut max_ns = 0;
    for _ in 0..steps {
        let start = Instant::now();
        let done = plant.step().map(|_| ());
        let ns = u64::try_from(start.elapsed().as_nanos()).unwrap_or(u64::MAX);
        done?;
        h.saturating_record(ns.max(1));
        max_ns = max_ns.max(ns);
    }
    let q = |quantile: f64| h.value_at_quantile(quantile).min(max_ns);
    Ok(StepTimes {
        steps,
        median_ns: q(0.5),
        p99_ns: q(0.99),
        p9999_ns: q(0.9999),
        max_ns,
        mean_ns: h.mean(),
    })
}

/// Whether a step rate fits: its budget against the measured p99.99.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Verdict {
    /// Budget per step, ns: 1e9 / step rate.
    pub budget_ns: f64,
    /// Budget over p99.99 (dimensionless; p99.99 taken as at least 1 ns).
    pub margin: f64,
    /// `margin` ≥ [`REQUIRED_MARGIN`].
    pub fits: bool,
}

impl Verdict {
    /// The verdict for `step_hz` (Hz, positive and finite: the caller checks).
    pub fn new(times: &StepTimes, step_hz: f64) -> Self {
        let budget_ns = 1e9 / step_hz;
        let margin = budget_ns / times.p9999_ns.max(1) as f64;
        Self {
            budget_ns,
            margin,
            fits: margin >= REQUIRED_MARGIN,
        }
    }
}

/// The budget over the step's and the wake-up's p99.99 together: what is left of a period
/// when a late wake-up meets a long step (the sum of two p99.99 tails is pessimistic, as
/// both rarely coincide).
pub fn margin_with_wakeup(budget_ns: f64, step_p9999_ns: u64, wakeup_p9999_ns: u64) -> f64 {
    budget_ns / step_p9999_ns.saturating_add(wakeup_p9999_ns).max(1) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    fn times(p9999_ns: u64) -> StepTimes {
        StepTimes {
            steps: 1,
            median_ns: 1,
            p99_ns: 1,
            p9999_ns,
            max_ns: p9999_ns,
            mean_ns: 1.0,
        }
    }

    #[test]
    fn the_verdict_is_budget_over_p9999_against_two() {
        let v = Verdict::new(&times(25_000), 10_000.0);
        assert_eq!(v.budget_ns, 100_000.0);
        assert_eq!(v.margin, 4.0);
        assert!(v.fits);
        let tight = Verdict::new(&times(50_001), 10_000.0);
        assert!(tight.margin < 2.0 && !tight.fits);
        assert!(
            Verdict::new(&times(50_000), 10_000.0).fits,
            "exactly 2 fits"
        );
    }

    #[test]
    fn the_margin_with_wake_up_is_budget_over_both_tails() {
        assert_eq!(margin_with_wakeup(100_000.0, 20_000, 5_000), 4.0);
        assert_eq!(margin_with_wakeup(100_000.0, 25_000, 0), 4.0);
        assert_eq!(margin_with_wakeup(100.0, 0, 0), 100.0, "at least 1 ns");
    }
}
