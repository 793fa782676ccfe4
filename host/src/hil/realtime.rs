//! Real-time mode: steps paced to absolute deadlines on the wall clock.
//!
//! Per step k (deadline d_k = t₀ + k/H):
//! 1. sleep until d_k (`clock_nanosleep`, absolute), record the wake-up lateness;
//! 2. take in every received frame (commands apply before this step);
//! 3. step the simulation;
//! 4. every H/P steps publish the contact frames, and every [`status_every_ticks`] ticks a
//!    `STATUS` heartbeat; contact frames that went out after d_{k+1} count as late;
//! 5. if the clock is already past d_{k+1}, count an overrun. The deadline is kept: the
//!    next step starts at once and the loop catches up, so simulated time never drifts
//!    from the wall clock.
//!
//! The thread's scheduling, CPU and memory locking are set before this runs
//! ([`crate::realtime`]); here only the timer slack is tightened.

use std::sync::atomic::{AtomicBool, Ordering};

use railslip_can::Transport;
use railslip_can::busload::status_every_ticks;

use super::pacing::{Jitter, now_ns, sleep_until, tighten_timer_slack};
use super::session::Session;
use super::{HilError, Limit};

/// The first deadline is this far after the start, ns: room for the ready `STATUS`.
const LEAD_NS: u64 = 1_000_000;

/// Runs the paced loop until `limit` or `stop`; returns the jitter of every step.
///
/// # Errors
///
/// A bus failure, or the simulation's fault (after `STATUS` with `fault` set).
pub fn run<T: Transport>(
    session: &mut Session<T>,
    step_hz: u64,
    decimation: u64,
    limit: Limit,
    stop: &AtomicBool,
) -> Result<Jitter, HilError> {
    let period_ns = 1_000_000_000 / step_hz;
    let status_every = status_every_ticks((step_hz / decimation) as f64);
    let mut jitter = Jitter::new();
    tighten_timer_slack();
    session.send_status(true)?;
    let start = now_ns() + LEAD_NS;
    for k in 0u64.. {
        if stop.load(Ordering::Relaxed) || limit.reached(k, session.counters().steps) {
            break;
        }
        let deadline = start + k * period_ns;
        sleep_until(deadline);
        jitter.record(now_ns().saturating_sub(deadline));
        session.drain()?;
        session.step(false)?;
        if (k + 1).is_multiple_of(decimation) {
            let sent = session.counters().frames_sent;
            session.publish()?;
            if now_ns() > deadline + period_ns {
                let n = session.counters().frames_sent - sent;
                session.count_late_frames(n);
            }
            if session
                .counters()
                .publish_ticks
                .is_multiple_of(status_every)
            {
                session.send_status(true)?;
            }
        }
        if now_ns() > deadline + period_ns {
            session.count_overrun();
        }
    }
    Ok(jitter)
}
