//! The machine's own wake-up latency (`railslip budget`): how late a thread that sleeps
//! to absolute deadlines at the step period wakes, on the CPU and under the settings the
//! plant would run with. The loop is cyclictest's (rt-tests) in its default form
//! (`clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME)`, one thread):
//!
//! 1. d₀ = now + period; for each k: sleep until d_k, read the clock, record
//!    latency = wake − d_k;
//! 2. d_{k+1} = d_k + period; a deadline already past on waking is skipped (counted in
//!    `missed`), so every sample is one wake-up from a real sleep.
//!
//! This is the floor under the plant's own wake-up jitter: whatever the step costs comes on
//! top of it. The histogram is allocated before the loop, so nothing allocates while
//! measuring.

use crate::hil::pacing::{Jitter, now_ns, sleep_until, tighten_timer_slack};

/// The distribution of wake-up latencies, ns.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WakeupLatency {
    /// Wake-ups measured.
    pub wakeups: u64,
    /// Deadlines skipped because the thread woke after them.
    pub missed: u64,
    /// Median latency, ns.
    pub median_ns: u64,
    /// 99th percentile, ns.
    pub p99_ns: u64,
    /// 99.99th percentile, ns.
    pub p9999_ns: u64,
    /// Largest latency, ns (to the histogram's 0.1 %).
    pub max_ns: u64,
}

/// Sleeps `wakeups` times to absolute deadlines `period_ns` apart (at least 1 ns) and
/// returns the latency distribution.
pub fn measure(period_ns: u64, wakeups: u64) -> WakeupLatency {
    let period = period_ns.max(1);
    let mut jitter = Jitter::new();
    tighten_timer_slack();
    let mut missed = 0;
    let mut deadline = now_ns() + period;
    for _ in 0..wakeups {
        sleep_until(deadline);
        let woke = now_ns();
        jitter.record(woke.saturating_sub(deadline).max(1));
        deadline += period;
        if deadline <= woke {
            let behind = (woke - deadline) / period + 1;
            missed += behind;
            deadline += behind * period;
        }
    }
    let q = |p: f64| jitter.quantile_ns(p).unwrap_or(0);
    WakeupLatency {
        wakeups,
        missed,
        median_ns: q(0.5),
        p99_ns: q(0.99),
        p9999_ns: q(0.9999),
        max_ns: jitter.max_ns().unwrap_or(0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn latencies_are_ordered_and_deadlines_are_kept() {
        let period = 1_000_000;
        let t0 = now_ns();
        let w = measure(period, 50);
        let elapsed = now_ns() - t0;
        assert_eq!(w.wakeups, 50);
        assert!(w.median_ns >= 1, "{w:?}");
        assert!(w.median_ns <= w.p99_ns && w.p99_ns <= w.p9999_ns && w.p9999_ns <= w.max_ns);
        // 50 absolute deadlines 1 ms apart: at least 50 ms, and only as much more as the
        // last wake-up was late and the deadlines skipped.
        assert!(elapsed >= 50 * period, "{elapsed} ns");
        assert!(
            elapsed <= (51 + w.missed) * period + w.max_ns,
            "{elapsed} ns, {w:?}"
        );
    }

    #[test]
    fn a_period_shorter_than_a_wake_up_skips_deadlines_instead_of_piling_up() {
        let w = measure(1, 200);
        assert_eq!(w.wakeups, 200);
        assert!(w.missed > 0, "{w:?}");
        // Each sample is one wake-up, not the growing lag of a loop that fell behind.
        assert!(w.median_ns < 10_000_000, "{w:?}");
    }
}
