//! `railslip rig`: the test-rig side of the bus, a minimal rig peer, so that
//! `hil --lockstep` can be rehearsed without hardware.
//!
//! 1. Wait (at most `wait_s`) for the plant's first `STATUS`, so rig and plant can be
//!    started in either order.
//! 2. For each of the `syncs` periods: send `SYNC`, then collect the answer: the eight
//!    `CONTACT_Wn` frames, the sixteen `POINT_Wn_*` frames if the plant sends them, and the
//!    `STATUS` with `heartbeat` = 0 that closes it. Check that every wheel's frame came
//!    exactly once (with `points`, every point's too) and that the rolling counter, the
//!    same in all of them, advanced by one.
//! 3. After the answer to `SYNC` k, send the `--set-friction` command if it is due, so it
//!    acts from period k + 1 on.
//!
//! Every answer frame is recorded (`--record`, the `--record` JSON-lines form, `t_s` from
//! the first frame received). Heartbeat `STATUS` frames depend on timing, not on the
//! simulation, so they are counted but not recorded; frames of other nodes are counted and
//! ignored.

mod error;

use std::sync::atomic::{AtomicBool, Ordering};

use railslip_can::frame::{CONTACT, POINT, Status, encode_friction, encode_sync, ids};
use railslip_can::{Format, Frame, FrameId, Transport, decode_signals};
use serde::Serialize;

pub use self::error::RigError;
use crate::hil::pacing::now_ns;
use crate::io::frame_log::Recorder;

/// A friction command to send after the answer to `SYNC` number `after_sync` (1-based).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrictionAt {
    /// μs, dimensionless.
    pub mu_s: f64,
    /// μk, dimensionless.
    pub mu_k: f64,
    /// After the answer to this `SYNC` (1-based).
    pub after_sync: u64,
}

/// What the rig does.
#[derive(Debug, Clone)]
pub struct RigConfig {
    /// Interface name, for messages.
    pub iface: String,
    /// `SYNC` frames to send.
    pub syncs: u64,
    /// An optional friction command.
    pub set_friction: Option<FrictionAt>,
    /// Longest wait for the plant's first `STATUS`, s.
    pub wait_s: f64,
    /// Longest wait for one period's answer, s.
    pub answer_timeout_s: f64,
    /// Frame format to send.
    pub format: Format,
    /// Expect the sixteen point frames in every answer (`railslip hil --points`).
    pub points: bool,
}

/// What `railslip rig` prints.
#[derive(Debug, Clone, Default, Serialize)]
pub struct RigReport {
    /// `SYNC` frames sent and answered.
    pub syncs: u64,
    /// Answer frames received and recorded (contact and closing `STATUS`).
    pub frames_received: u64,
    /// Contact frames received.
    pub contact_frames: u64,
    /// Point frames received.
    pub point_frames: u64,
    /// Contact frames missing from answers (expected 8 per period, and 16 point frames
    /// with `points`).
    pub missing_frames: u64,
    /// Contact and point frames that came twice in one answer.
    pub duplicate_frames: u64,
    /// Periods whose rolling counter was not the previous one plus 1 (mod 16), or whose
    /// contact and point frames disagreed on it.
    pub counter_errors: u64,
    /// Heartbeat `STATUS` frames (not recorded).
    pub heartbeats: u64,
    /// Frames of other nodes, ignored.
    pub foreign_frames: u64,
    /// Plant frames that did not decode (wrong length).
    pub decode_errors: u64,
    /// Friction commands sent.
    pub commands_sent: u64,
    /// The plant's `step` in the last answer.
    pub last_step: u64,
    /// The plant's `bad_frames` in the last answer.
    pub plant_bad_frames: u64,
    /// The plant's `overruns` in the last answer.
    pub plant_overruns: u64,
    /// Whether the plant reported a fault.
    pub plant_fault: bool,
    /// JSON lines written by `--record`.
    pub recorded_frames: Option<u64>,
}

impl RigReport {
    /// Whether every expected frame arrived, once, in order.
    pub fn complete(&self) -> bool {
        self.missing_frames == 0
            && self.duplicate_frames == 0
            && self.counter_errors == 0
            && !self.plant_fault
    }
}

/// Runs the rig on `bus`.
///
/// # Errors
///
/// [`RigError::Timeout`] when the plant does not answer, [`RigError::Bus`] for bus
/// failures, [`RigError::Fault`] when the plant reports one.
pub fn run<T: Transport>(
    config: &RigConfig,
    mut bus: T,
    recorder: Option<Recorder>,
    stop: &AtomicBool,
) -> Result<RigReport, RigError> {
    let mut rig = Rig {
        config,
        bus: &mut bus,
        recorder,
        report: RigReport::default(),
        last_counter: None,
    };
    let result = rig.run(stop);
    let mut report = rig.report;
    report.recorded_frames = rig.recorder.map(Recorder::finish).transpose()?;
    result.map(|()| report)
}

struct Rig<'a, T: Transport> {
    config: &'a RigConfig,
    bus: &'a mut T,
    recorder: Option<Recorder>,
    report: RigReport,
    last_counter: Option<u8>,
}

impl<T: Transport> Rig<'_, T> {
    fn run(&mut self, stop: &AtomicBool) -> Result<(), RigError> {
        self.wait_ready(stop)?;
        for k in 1..=self.config.syncs {
            if stop.load(Ordering::Relaxed) {
                break;
            }
            self.send(&encode_sync((k % 256) as u8, self.config.format))?;
            let status = self.answer(stop)?;
            self.report.syncs += 1;
            if status.fault {
                self.report.plant_fault = true;
                return Err(RigError::Fault(format!(
                    "the plant reported a fault at step {}",
                    status.step
                )));
            }
            if let Some(f) = self.config.set_friction
                && f.after_sync == k
            {
                self.send(&encode_friction(f.mu_s, f.mu_k, self.config.format))?;
                self.report.commands_sent += 1;
            }
        }
        Ok(())
    }

    fn deadline(seconds: f64) -> u64 {
        now_ns() + (seconds * 1e9) as u64
    }

    fn wait_ready(&mut self, stop: &AtomicBool) -> Result<(), RigError> {
        let until = Self::deadline(self.config.wait_s);
        while now_ns() < until && !stop.load(Ordering::Relaxed) {
            if let Some(f) = self.receive(50_000)?
                && is_status(&f)
            {
                self.report.heartbeats += 1;
                return Ok(());
            }
        }
        Err(RigError::Timeout {
            what: format!("the plant's first STATUS on {}", self.config.iface),
            seconds: self.config.wait_s,
        })
    }

    /// Collects one period's answer up to its closing `STATUS`.
    fn answer(&mut self, stop: &AtomicBool) -> Result<Status, RigError> {
        let until = Self::deadline(self.config.answer_timeout_s);
        let mut seen = [0u8; 8];
        let mut seen_points = [0u8; 16];
        let mut counters: Vec<u8> = Vec::with_capacity(8 + 16);
        while now_ns() < until && !stop.load(Ordering::Relaxed) {
            let Some(frame) = self.receive(50_000)? else {
                continue;
            };
            let at = now_ns();
            if is_status(&frame) {
                match Status::decode(&frame) {
                    Ok(s) if s.heartbeat => self.report.heartbeats += 1,
                    Ok(s) => {
                        self.record(at, frame);
                        self.close_period(&seen, &seen_points, &counters, &s);
                        return Ok(s);
                    }
                    Err(_) => self.report.decode_errors += 1,
                }
            } else if let Some(slot) = plant_slot(&frame) {
                let Ok(d) = decode_signals(&frame) else {
                    self.report.decode_errors += 1;
                    continue;
                };
                self.record(at, frame);
                match slot {
                    Slot::Wheel(w) => {
                        self.report.contact_frames += 1;
                        seen[w] += 1;
                    }
                    Slot::Point(k) => {
                        self.report.point_frames += 1;
                        seen_points[k] += 1;
                    }
                }
                let counter = d
                    .raw_values()
                    .find(|(s, _)| s.name == "counter")
                    .map_or(0, |(_, r)| r as u8);
                counters.push(counter);
            } else {
                self.report.foreign_frames += 1;
            }
        }
        Err(RigError::Timeout {
            what: format!("the answer to SYNC {}", self.report.syncs + 1),
            seconds: self.config.answer_timeout_s,
        })
    }

    fn close_period(
        &mut self,
        seen: &[u8; 8],
        seen_points: &[u8; 16],
        counters: &[u8],
        status: &Status,
    ) {
        for &n in seen {
            if n == 0 {
                self.report.missing_frames += 1;
            }
            self.report.duplicate_frames += u64::from(n.saturating_sub(1));
        }
        for &n in seen_points {
            if n == 0 && self.config.points {
                self.report.missing_frames += 1;
            }
            self.report.duplicate_frames += u64::from(n.saturating_sub(1));
        }
        let first = counters.first().copied();
        let agree = counters.iter().all(|&c| Some(c) == first);
        let follows = match (self.last_counter, first) {
            (Some(prev), Some(c)) => c == (prev + 1) % 16,
            _ => true,
        };
        if !agree || !follows {
            self.report.counter_errors += 1;
        }
        if first.is_some() {
            self.last_counter = first;
        }
        self.report.last_step = status.step;
        self.report.plant_bad_frames = status.bad_frames;
        self.report.plant_overruns = status.overruns;
    }

    fn record(&mut self, at: u64, frame: Frame) {
        self.report.frames_received += 1;
        if let Some(r) = &mut self.recorder {
            r.push(at, frame);
        }
    }

    fn receive(&mut self, timeout_us: u32) -> Result<Option<Frame>, RigError> {
        self.bus
            .receive_within(timeout_us)
            .map_err(|e| RigError::Bus {
                iface: self.config.iface.clone(),
                message: e.to_string(),
            })
    }

    fn send(&mut self, frame: &Frame) -> Result<(), RigError> {
        // A rig sends a frame per period: wait out a full queue rather than drop.
        for _ in 0..1000 {
            match self.bus.send(frame) {
                Ok(()) => return Ok(()),
                Err(railslip_can::SendError::QueueFull) => {
                    crate::hil::pacing::sleep_until(now_ns() + 100_000)
                }
                Err(railslip_can::SendError::Other(e)) => {
                    return Err(RigError::Bus {
                        iface: self.config.iface.clone(),
                        message: e.to_string(),
                    });
                }
            }
        }
        Err(RigError::Bus {
            iface: self.config.iface.clone(),
            message: "transmit queue stayed full for 0.1 s".into(),
        })
    }
}

fn is_status(frame: &Frame) -> bool {
    frame.id().raw() == u32::from(ids::STATUS_ID) && matches!(frame.id(), FrameId::Standard(_))
}

/// Where a plant frame of an answer goes: a wheel's contact frame, or a point frame
/// (index `2·wheel + point`).
enum Slot {
    Wheel(usize),
    Point(usize),
}

fn plant_slot(frame: &Frame) -> Option<Slot> {
    let FrameId::Standard(id) = frame.id() else {
        return None;
    };
    CONTACT
        .iter()
        .position(|m| m.id == id)
        .map(Slot::Wheel)
        .or_else(|| POINT.iter().position(|m| m.id == id).map(Slot::Point))
}
