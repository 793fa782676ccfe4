//! The wall clock of the real-time loop: `CLOCK_MONOTONIC` in nanoseconds, sleeping to
//! absolute deadlines with `clock_nanosleep(TIMER_ABSTIME)`, and the jitter histogram.
//!
//! Deadlines are absolute, kᵗʰ = start + k·period, so a late step never moves the ones
//! after it: an overrun is counted and the next deadline stays where it was (the loop runs
//! the late step at once and catches up). A relative sleep (`sleep(period)`) would instead
//! add every step's lateness to all later ones.

use hdrhistogram::Histogram;
use nix::sys::time::TimeSpec;
use nix::time::{ClockId, ClockNanosleepFlags, clock_gettime, clock_nanosleep};

/// Now on `CLOCK_MONOTONIC`, ns.
pub fn now_ns() -> u64 {
    // NOTE: CLOCK_MONOTONIC cannot fail on Linux; 0 would only make the first step late.
    clock_gettime(ClockId::CLOCK_MONOTONIC).map_or(0, |t| {
        (t.tv_sec() as u64).saturating_mul(1_000_000_000) + t.tv_nsec() as u64
    })
}

/// Sleeps until `deadline_ns` on `CLOCK_MONOTONIC` (returns at once if it has passed).
/// A signal ends the sleep early; the caller checks its stop flag and the clock.
pub fn sleep_until(deadline_ns: u64) {
    let ts = TimeSpec::new(
        (deadline_ns / 1_000_000_000) as i64,
        (deadline_ns % 1_000_000_000) as i64,
    );
    let _ = clock_nanosleep(
        ClockId::CLOCK_MONOTONIC,
        ClockNanosleepFlags::TIMER_ABSTIME,
        &ts,
    );
}

/// Asks the kernel to wake this thread on time: Linux lets a normal thread's timed sleep
/// end up to 50 µs late by default (the timer slack, prctl(2), so that wake-ups can be
/// batched), half a 100 µs step period. 1 ns is the smallest slack it accepts. Failure
/// only leaves the default, so it is ignored.
pub fn tighten_timer_slack() {
    let _ = nix::sys::prctl::set_timerslack(1);
}

/// Wake-up lateness of every step, ns: how long after its deadline the step started.
/// Preallocated (1 ns … 10 s at 3 significant digits), so recording never allocates.
#[derive(Debug)]
pub struct Jitter {
    histogram: Histogram<u64>,
}

impl Default for Jitter {
    fn default() -> Self {
        Self::new()
    }
}

impl Jitter {
    /// An empty histogram.
    pub fn new() -> Self {
        // NOTE: constant bounds that hdrhistogram accepts (low ≥ 1, high ≥ 2·low, ≤ 5 digits).
        let histogram = Histogram::new_with_bounds(1, 10_000_000_000, 3)
            .expect("constant histogram bounds are valid");
        Self { histogram }
    }

    /// Records one step's lateness; values above 10 s are clamped.
    pub fn record(&mut self, late_ns: u64) {
        self.histogram.saturating_record(late_ns);
    }

    /// Steps recorded.
    pub fn len(&self) -> u64 {
        self.histogram.len()
    }

    /// Whether nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.histogram.is_empty()
    }

    /// The `q` quantile (0–1), ns; `None` when empty.
    pub fn quantile_ns(&self, q: f64) -> Option<u64> {
        (!self.is_empty()).then(|| self.histogram.value_at_quantile(q))
    }

    /// The largest lateness, ns; `None` when empty.
    pub fn max_ns(&self) -> Option<u64> {
        (!self.is_empty()).then(|| self.histogram.max())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sleeping_to_an_absolute_deadline_does_not_return_early() {
        let start = now_ns();
        let deadline = start + 2_000_000;
        sleep_until(deadline);
        assert!(now_ns() >= deadline);
        // A deadline in the past returns at once.
        let t = now_ns();
        sleep_until(start);
        assert!(now_ns() - t < 50_000_000);
    }

    #[test]
    fn percentiles_of_known_values() {
        let mut j = Jitter::new();
        assert_eq!(j.quantile_ns(0.5), None);
        for v in 1..=1000u64 {
            j.record(v * 1000);
        }
        let p50 = j.quantile_ns(0.5).expect("p50") as f64;
        assert!((p50 / 500_000.0 - 1.0).abs() < 2e-3, "{p50}");
        let p99 = j.quantile_ns(0.99).expect("p99") as f64;
        assert!((p99 / 990_000.0 - 1.0).abs() < 2e-3, "{p99}");
        let max = j.max_ns().expect("max") as f64;
        assert!((max / 1_000_000.0 - 1.0).abs() < 2e-3);
        j.record(u64::MAX);
        assert!(j.max_ns().expect("max") <= 10_010_000_000);
    }
}
