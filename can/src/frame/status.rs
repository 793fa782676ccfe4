//! `STATUS`: the plant's heartbeat and lockstep answer, 8 bytes.
//!
//! | signal | bits | raw | range | meaning |
//! |---|---|---|---|---|
//! | `step` | 0–31 | u32 | 0 … 2³²−1 | simulation steps since start or reset |
//! | `overruns` | 32–45 | u14 | 0 … 16 383 | real-time steps that missed their deadline |
//! | `bad_frames` | 46–53 | u8 | 0 … 255 | frames rejected (unknown id, length, range) |
//! | `last_error` | 54–56 | u3 | 0 … 4 | why the last bad frame was rejected |
//! | `fault` | 57 | u1 | 0/1 | the simulation diverged; the plant stops |
//! | `sim_state` | 58–60 | u3 | 0 … 4 | ready, running, paused, faulted, stopped |
//! | `heartbeat` | 61 | u1 | 0/1 | 1: sent on the plant's own timer; 0: a `SYNC` answer |
//! | `clipped` | 62 | u1 | 0/1 | a count above saturated at its limit |
//!
//! Counts saturate at their limits (and set `clipped`) instead of wrapping, so a receiver
//! never sees a count go backwards. `heartbeat` tells a lockstep rig which `STATUS` closes a
//! period's answer (0) and which it may ignore (1: the ready announcement, idle heartbeats,
//! the final one).

use super::field::Signal;
use super::ids::{Message, STATUS_ID, Sender, sid};
use super::{Format, Frame, FrameId};
use crate::error::DecodeError;

/// What the simulation is doing, as `STATUS.sim_state` reports it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum SimState {
    /// Built, waiting to start (lockstep: waiting for the first `SYNC`).
    Ready,
    /// Stepping.
    Running,
    /// Paused by `CMD_CONTROL`.
    Paused,
    /// Diverged; `fault` is set and the plant stops.
    Faulted,
    /// The run ended.
    Stopped,
}

impl SimState {
    const ALL: [Self; 5] = [
        Self::Ready,
        Self::Running,
        Self::Paused,
        Self::Faulted,
        Self::Stopped,
    ];

    /// The raw value on the bus.
    pub const fn raw(self) -> u8 {
        self as u8
    }

    /// The state with raw value `raw`.
    pub fn from_raw(raw: i64) -> Option<Self> {
        Self::ALL.into_iter().find(|s| i64::from(s.raw()) == raw)
    }
}

/// Why the last bad frame was rejected, as `STATUS.last_error` reports it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum LastError {
    /// No bad frame yet.
    #[default]
    None,
    /// An identifier the plant does not take (including the plant's own and extended ones).
    UnknownId,
    /// A known command with the wrong data length.
    WrongLength,
    /// A command whose value is outside its signal's range, or rejected by the model.
    OutOfRange,
    /// A remote frame.
    Remote,
}

impl LastError {
    /// The raw value on the bus.
    pub const fn raw(self) -> u8 {
        self as u8
    }

    /// The reason for a decode error.
    pub const fn of(error: &DecodeError) -> Self {
        match error {
            DecodeError::UnknownId { .. } | DecodeError::NotAnInput { .. } => Self::UnknownId,
            DecodeError::WrongLength { .. } => Self::WrongLength,
            DecodeError::OutOfRange { .. } => Self::OutOfRange,
            DecodeError::Remote { .. } => Self::Remote,
        }
    }
}

/// The `STATUS` content.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Status {
    /// Simulation steps since start or the last reset.
    pub step: u64,
    /// Real-time overruns.
    pub overruns: u64,
    /// Bad frames received.
    pub bad_frames: u64,
    /// Why the last bad frame was rejected.
    pub last_error: LastError,
    /// Whether the simulation diverged.
    pub fault: bool,
    /// What the simulation is doing.
    pub state: SimState,
    /// Sent on the plant's own timer (true) or as a `SYNC` answer (false).
    pub heartbeat: bool,
}

const STEP: Signal = Signal::count(
    "step",
    0,
    32,
    4_294_967_295.0,
    "Simulation steps since start or reset.",
);
const OVERRUNS: Signal = Signal::count(
    "overruns",
    32,
    14,
    16_383.0,
    "Real-time steps that finished after their next deadline (saturates).",
);
const BAD_FRAMES: Signal = Signal::count(
    "bad_frames",
    46,
    8,
    255.0,
    "Frames rejected: unknown id, wrong length, out-of-range value, remote (saturates).",
);
const LAST_ERROR: Signal = Signal {
    values: &[
        (0, "none"),
        (1, "unknown_id"),
        (2, "wrong_length"),
        (3, "out_of_range"),
        (4, "remote_frame"),
    ],
    ..Signal::count(
        "last_error",
        54,
        3,
        4.0,
        "Why the last bad frame was rejected.",
    )
};
const FAULT: Signal = Signal::flag(
    "fault",
    57,
    "1 when the simulation diverged; the plant then stops.",
);
const SIM_STATE: Signal = Signal {
    values: &[
        (0, "ready"),
        (1, "running"),
        (2, "paused"),
        (3, "faulted"),
        (4, "stopped"),
    ],
    ..Signal::count("sim_state", 58, 3, 4.0, "What the simulation is doing.")
};
const HEARTBEAT: Signal = Signal::flag(
    "heartbeat",
    61,
    "1: sent on the plant's own timer (ready, periodic, final); 0: the answer closing a SYNC period.",
);
const CLIPPED: Signal = Signal::flag("clipped", 62, "1 when a count of this frame saturated.");

static SIGNALS: [Signal; 8] = [
    STEP, OVERRUNS, BAD_FRAMES, LAST_ERROR, FAULT, SIM_STATE, HEARTBEAT, CLIPPED,
];

/// The `STATUS` message.
pub static STATUS: Message = Message {
    name: "STATUS",
    id: sid(STATUS_ID),
    len: 8,
    sender: Sender::Plant,
    signals: &SIGNALS,
    comment: "Plant status: sent when ready, about every 100 ms, after each SYNC answer, on a fault and at the end.",
};

impl Status {
    /// The `STATUS` frame.
    pub fn encode(&self, format: Format) -> Frame {
        let mut p = 0u64;
        let mut clipped = false;
        clipped |= STEP.put(&mut p, self.step as f64);
        clipped |= OVERRUNS.put(&mut p, self.overruns as f64);
        clipped |= BAD_FRAMES.put(&mut p, self.bad_frames as f64);
        LAST_ERROR.write(&mut p, i64::from(self.last_error.raw()));
        FAULT.write(&mut p, i64::from(self.fault));
        SIM_STATE.write(&mut p, i64::from(self.state.raw()));
        HEARTBEAT.write(&mut p, i64::from(self.heartbeat));
        CLIPPED.write(&mut p, i64::from(clipped));
        Frame::from_payload(FrameId::Standard(STATUS.id), format, p, STATUS.len)
    }

    /// Reads a `STATUS` frame (what a rig does).
    ///
    /// # Errors
    ///
    /// [`DecodeError`] for another identifier, a wrong length, or an undefined state or
    /// error code.
    pub fn decode(frame: &Frame) -> Result<Self, DecodeError> {
        let p = super::command::payload(frame, &STATUS)?;
        let range = |s: &'static Signal, raw: i64| DecodeError::OutOfRange {
            id: STATUS_ID,
            signal: s.name,
            value: raw as f64,
        };
        let last_error = match LAST_ERROR.read(p) {
            0 => LastError::None,
            1 => LastError::UnknownId,
            2 => LastError::WrongLength,
            3 => LastError::OutOfRange,
            4 => LastError::Remote,
            r => return Err(range(&LAST_ERROR, r)),
        };
        let state =
            SimState::from_raw(SIM_STATE.read(p)).ok_or(range(&SIM_STATE, SIM_STATE.read(p)))?;
        Ok(Self {
            step: STEP.read(p) as u64,
            overruns: OVERRUNS.read(p) as u64,
            bad_frames: BAD_FRAMES.read(p) as u64,
            last_error,
            fault: FAULT.read(p) == 1,
            state,
            heartbeat: HEARTBEAT.read(p) == 1,
        })
    }
}

#[cfg(test)]
/// Whether `frame` is a `STATUS` whose `clipped` flag is set.
pub fn status_clipped(frame: &Frame) -> bool {
    CLIPPED.read(super::field::payload_of(frame.data())) == 1
}

#[cfg(test)]
mod tests {
    use super::*;

    fn status() -> Status {
        Status {
            step: 123_456,
            overruns: 7,
            bad_frames: 3,
            last_error: LastError::WrongLength,
            fault: false,
            state: SimState::Running,
            heartbeat: false,
        }
    }

    #[test]
    fn golden_bytes() {
        let f = status().encode(Format::Classic);
        let expect: u64 = 123_456 | (7 << 32) | (3 << 46) | (2 << 54) | (1 << 58);
        assert_eq!(f.data(), &expect.to_le_bytes());
        assert_eq!(f.id().raw(), 0x700);
    }

    #[test]
    fn round_trips_at_the_limits() {
        let max = Status {
            step: u64::from(u32::MAX),
            overruns: 16_383,
            bad_frames: 255,
            last_error: LastError::Remote,
            fault: true,
            state: SimState::Stopped,
            heartbeat: true,
        };
        for s in [status(), max] {
            let f = s.encode(Format::Fd { brs: true });
            assert!(!status_clipped(&f));
            assert_eq!(Status::decode(&f), Ok(s));
        }
    }

    #[test]
    fn counts_saturate_instead_of_wrapping() {
        let s = Status {
            step: u64::from(u32::MAX) + 10,
            overruns: 1 << 20,
            bad_frames: 256,
            ..status()
        };
        let f = s.encode(Format::Classic);
        assert!(status_clipped(&f));
        let back = Status::decode(&f).expect("decode");
        assert_eq!(back.step, u64::from(u32::MAX));
        assert_eq!(back.overruns, 16_383);
        assert_eq!(back.bad_frames, 255);
    }

    #[test]
    fn undefined_codes_are_rejected() {
        let mut p = super::super::field::payload_of(status().encode(Format::Classic).data());
        SIM_STATE.write(&mut p, 7);
        let f = Frame::from_payload(FrameId::Standard(STATUS.id), Format::Classic, p, 8);
        assert!(matches!(
            Status::decode(&f),
            Err(DecodeError::OutOfRange {
                signal: "sim_state",
                ..
            })
        ));
    }
}
