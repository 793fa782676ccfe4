//! Lockstep mode: each `SYNC` advances the plant by one publish period (H/P steps), and the
//! plant answers with that period's eight contact frames (and sixteen point frames, when
//! on) and a `STATUS` (`heartbeat` = 0)
//! that closes the answer. Commands received before a `SYNC` apply from the period it
//! starts. No clock enters the frames, so the stream is a pure function of the scenario
//! and the commands: bit-identical run after run.
//!
//! While it waits, the plant sends a `STATUS` heartbeat every [`HEARTBEAT_NS`], so a rig
//! started later finds it ready.

use std::sync::atomic::{AtomicBool, Ordering};

use railslip_can::Transport;

use super::pacing::now_ns;
use super::session::Session;
use super::{HilError, Limit};

/// Idle heartbeat period, ns (100 ms).
pub const HEARTBEAT_NS: u64 = 100_000_000;

/// Runs SYNC-driven periods until `limit` (in steps) or `stop`.
///
/// # Errors
///
/// A bus failure, or the simulation's fault (after `STATUS` with `fault` set).
pub fn run<T: Transport>(
    session: &mut Session<T>,
    decimation: u64,
    limit: Limit,
    stop: &AtomicBool,
) -> Result<(), HilError> {
    session.send_status(true)?;
    while !stop.load(Ordering::Relaxed) && !limit.reached(0, session.counters().steps) {
        let since = now_ns().saturating_sub(session.last_status_ns());
        let wait_us = (HEARTBEAT_NS.saturating_sub(since) / 1000).max(1) as u32;
        if let Some(f) = session.receive_within(wait_us)?
            && session.take(&f).is_some()
        {
            period(session, decimation)?;
        }
        if now_ns().saturating_sub(session.last_status_ns()) >= HEARTBEAT_NS {
            session.send_status(true)?;
        }
    }
    Ok(())
}

/// One publish period: H/P steps, then the answer.
fn period<T: Transport>(session: &mut Session<T>, decimation: u64) -> Result<(), HilError> {
    for _ in 0..decimation {
        session.step(true)?;
    }
    session.publish()?;
    session.send_status(false)
}
