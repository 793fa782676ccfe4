//! The commands a rig sends to the plant, and the decoder of everything the plant takes.
//!
//! | message | id | len | signal | bits | factor | range |
//! |---|---|---|---|---|---|---|
//! | `CMD_CONTROL` | 0x100 | 1 | `action` | 0–7 | 1 | 0 run, 1 pause, 2 reset, 3 snapshot, 4 restore |
//! | `CMD_FRICTION` | 0x101 | 4 | `mu_s` | 0–15 | 0.0001 | 0.01 … 1 |
//! | | | | `mu_k` | 16–31 | 0.0001 | 0.01 … 1 (and ≤ `mu_s`) |
//! | `CMD_SPEED` | 0x102 | 2 | `speed_kmh` | 0–15 | 0.01 | 0.01 … 180 km/h |
//!
//! A command decodes only if its identifier, length and values are valid, and the model
//! accepts it ([`Command::friction`], [`Command::speed`]): a value that decodes is one the
//! simulation can apply, so a bad frame can never change the plant's state.

use railslip_core::sim::Command;

use super::field::{Signal, payload_of};
use super::ids::{
    CMD_CONTROL_ID, CMD_FRICTION_ID, CMD_SPEED_ID, Message, Sender, message_by_id, sid,
};
use super::sync::decode_sync;
use super::{Format, Frame, FrameId};
use crate::error::DecodeError;

/// What `CMD_CONTROL` asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Control {
    /// Run (resume after a pause).
    Run,
    /// Pause: the plant keeps publishing, the simulation does not advance.
    Pause,
    /// Back to the start state (the static equilibrium); clears a fault.
    Reset,
    /// Keep a copy of the current state in the plant's memory.
    Snapshot,
    /// Return to the state kept by the last `Snapshot` (no effect without one).
    Restore,
}

impl Control {
    const ALL: [Self; 5] = [
        Self::Run,
        Self::Pause,
        Self::Reset,
        Self::Snapshot,
        Self::Restore,
    ];

    /// The raw `action` value.
    pub const fn raw(self) -> u8 {
        self as u8
    }
}

/// A frame the plant acts on.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Inbound {
    /// A simulation command (friction, speed, pause, resume), valid by construction.
    Command(Command),
    /// A control action the plant carries out itself (reset, snapshot, restore).
    Control(Control),
    /// A lockstep sync with the rig's sequence number.
    Sync {
        /// The rig's rolling sequence number.
        sequence: u8,
    },
}

const ACTION: Signal = Signal {
    values: &[
        (0, "run"),
        (1, "pause"),
        (2, "reset"),
        (3, "snapshot"),
        (4, "restore"),
    ],
    ..Signal::count(
        "action",
        0,
        8,
        4.0,
        "Run, pause, reset, snapshot or restore the plant.",
    )
};

const fn mu(name: &'static str, start_bit: u8, comment: &'static str) -> Signal {
    Signal {
        name,
        start_bit,
        size: 16,
        signed: false,
        factor: 0.0001,
        offset: 0.0,
        min: 0.01,
        max: 1.0,
        unit: "",
        values: &[],
        comment,
    }
}

const MU_S: Signal = mu(
    "mu_s",
    0,
    "Static friction coefficient from the next step on (dimensionless).",
);
const MU_K: Signal = mu(
    "mu_k",
    16,
    "Kinetic friction coefficient from the next step on, at most mu_s (dimensionless).",
);
const SPEED_KMH: Signal = Signal {
    name: "speed_kmh",
    start_bit: 0,
    size: 16,
    signed: false,
    factor: 0.01,
    offset: 0.0,
    min: 0.01,
    max: 180.0,
    unit: "km/h",
    values: &[],
    comment: "Running speed from the next step on.",
};

static CONTROL_SIGNALS: [Signal; 1] = [ACTION];
static FRICTION_SIGNALS: [Signal; 2] = [MU_S, MU_K];
static SPEED_SIGNALS: [Signal; 1] = [SPEED_KMH];

/// `CMD_CONTROL`.
pub static CMD_CONTROL: Message = Message {
    name: "CMD_CONTROL",
    id: sid(CMD_CONTROL_ID),
    len: 1,
    sender: Sender::Rig,
    signals: &CONTROL_SIGNALS,
    comment: "Run, pause, reset, snapshot or restore the plant; applied between steps.",
};

/// `CMD_FRICTION`.
pub static CMD_FRICTION: Message = Message {
    name: "CMD_FRICTION",
    id: sid(CMD_FRICTION_ID),
    len: 4,
    sender: Sender::Rig,
    signals: &FRICTION_SIGNALS,
    comment: "Wheel-rail friction setpoint (a friction-management controller's output); applied from the next step on.",
};

/// `CMD_SPEED`.
pub static CMD_SPEED: Message = Message {
    name: "CMD_SPEED",
    id: sid(CMD_SPEED_ID),
    len: 2,
    sender: Sender::Rig,
    signals: &SPEED_SIGNALS,
    comment: "Running speed setpoint; applied from the next step on.",
};

/// Checks `frame` against `message` (identifier, data frame, length) and returns its
/// payload.
pub(crate) fn payload(frame: &Frame, message: &Message) -> Result<u64, DecodeError> {
    let id = message.id.get();
    if frame.id() != FrameId::Standard(message.id) {
        return Err(DecodeError::UnknownId {
            id: frame.id().raw(),
            extended: matches!(frame.id(), FrameId::Extended(_)),
        });
    }
    if frame.format() == Format::Remote {
        return Err(DecodeError::Remote { id });
    }
    if frame.len() != usize::from(message.len) {
        return Err(DecodeError::WrongLength {
            id,
            len: frame.len() as u8,
            expected: message.len,
        });
    }
    Ok(payload_of(frame.data()))
}

/// Reads `signal` from `payload` and checks it against its range.
fn ranged(message: &Message, signal: &'static Signal, payload: u64) -> Result<f64, DecodeError> {
    let v = signal.get(payload);
    if signal.in_range(v) {
        Ok(v)
    } else {
        Err(out_of_range(message, signal, v))
    }
}

fn out_of_range(message: &Message, signal: &'static Signal, value: f64) -> DecodeError {
    DecodeError::OutOfRange {
        id: message.id.get(),
        signal: signal.name,
        value,
    }
}

/// Decodes a frame sent to the plant: a command, a control action or a sync.
///
/// # Errors
///
/// [`DecodeError`]: an identifier the plant does not take (including extended ones and the
/// plant's own messages), a remote frame, a wrong length, or a value outside its range or
/// rejected by the model (`mu_k > mu_s`, say).
pub fn decode_inbound(frame: &Frame) -> Result<Inbound, DecodeError> {
    let FrameId::Standard(id) = frame.id() else {
        return Err(DecodeError::UnknownId {
            id: frame.id().raw(),
            extended: true,
        });
    };
    match id.get() {
        CMD_CONTROL_ID => decode_control(frame),
        CMD_FRICTION_ID => decode_friction(frame),
        CMD_SPEED_ID => decode_speed(frame),
        super::ids::SYNC_ID => Ok(Inbound::Sync {
            sequence: decode_sync(frame)?,
        }),
        other => Err(match message_by_id(other) {
            Some(m) => DecodeError::NotAnInput {
                id: other,
                name: m.name,
            },
            None => DecodeError::UnknownId {
                id: u32::from(other),
                extended: false,
            },
        }),
    }
}

fn decode_control(frame: &Frame) -> Result<Inbound, DecodeError> {
    let p = payload(frame, &CMD_CONTROL)?;
    let raw = ACTION.read(p);
    let action = Control::ALL
        .into_iter()
        .find(|c| i64::from(c.raw()) == raw)
        .ok_or(out_of_range(&CMD_CONTROL, &ACTION, raw as f64))?;
    Ok(match action {
        Control::Run => Inbound::Command(Command::resume()),
        Control::Pause => Inbound::Command(Command::pause()),
        other => Inbound::Control(other),
    })
}

fn decode_friction(frame: &Frame) -> Result<Inbound, DecodeError> {
    let p = payload(frame, &CMD_FRICTION)?;
    let mu_s = ranged(&CMD_FRICTION, &MU_S, p)?;
    let mu_k = ranged(&CMD_FRICTION, &MU_K, p)?;
    Command::friction(mu_s, mu_k)
        .map(Inbound::Command)
        .map_err(|_| out_of_range(&CMD_FRICTION, &MU_K, mu_k))
}

fn decode_speed(frame: &Frame) -> Result<Inbound, DecodeError> {
    let p = payload(frame, &CMD_SPEED)?;
    let kmh = ranged(&CMD_SPEED, &SPEED_KMH, p)?;
    // NOTE: 180 km/h / 3.6 must stay inside the model's (0, 50] m/s; it is exactly 50.0.
    Command::speed(kmh / 3.6)
        .map(Inbound::Command)
        .map_err(|_| out_of_range(&CMD_SPEED, &SPEED_KMH, kmh))
}

/// A `CMD_FRICTION` frame (what a rig sends). Values outside the signal ranges saturate.
pub fn encode_friction(mu_s: f64, mu_k: f64, format: Format) -> Frame {
    let mut p = 0;
    MU_S.put(&mut p, mu_s);
    MU_K.put(&mut p, mu_k);
    Frame::from_payload(
        FrameId::Standard(CMD_FRICTION.id),
        format,
        p,
        CMD_FRICTION.len,
    )
}

/// A `CMD_SPEED` frame. Values outside the signal range saturate.
pub fn encode_speed(speed_kmh: f64, format: Format) -> Frame {
    let mut p = 0;
    SPEED_KMH.put(&mut p, speed_kmh);
    Frame::from_payload(FrameId::Standard(CMD_SPEED.id), format, p, CMD_SPEED.len)
}

/// A `CMD_CONTROL` frame.
pub fn encode_control(action: Control, format: Format) -> Frame {
    let mut p = 0;
    ACTION.write(&mut p, i64::from(action.raw()));
    Frame::from_payload(
        FrameId::Standard(CMD_CONTROL.id),
        format,
        p,
        CMD_CONTROL.len,
    )
}

#[cfg(test)]
mod tests {
    use railslip_core::sim::CommandKind;

    use super::*;

    fn frame(id: u16, data: &[u8]) -> Frame {
        Frame::new(FrameId::Standard(sid(id)), Format::Classic, data).expect("frame")
    }

    #[test]
    fn friction_golden_bytes_and_round_trip() {
        let f = encode_friction(0.3, 0.22, Format::Classic);
        // 0.3 / 0.0001 = 3000 = 0x0BB8; 0.22 → 2200 = 0x0898.
        assert_eq!(f.data(), &[0xB8, 0x0B, 0x98, 0x08]);
        let Ok(Inbound::Command(c)) = decode_inbound(&f) else {
            panic!("{f:?}")
        };
        assert_eq!(
            c.kind(),
            CommandKind::Friction {
                mu_static: 3000.0 * 0.0001,
                mu_kinetic: 2200.0 * 0.0001
            }
        );
    }

    #[test]
    fn friction_limits_round_trip_and_outside_is_rejected() {
        for (s, k) in [(0.01, 0.01), (1.0, 1.0), (1.0, 0.01)] {
            assert!(
                decode_inbound(&encode_friction(s, k, Format::Classic)).is_ok(),
                "{s} {k}"
            );
        }
        // Raw values a DBC-driven sender could still put on the bus.
        for raw in [
            [0u8, 0, 0x98, 0x08],
            [0x11, 0x27, 0x98, 0x08],
            [0x63, 0, 0x98, 0x08],
        ] {
            assert!(
                matches!(
                    decode_inbound(&frame(0x101, &raw)),
                    Err(DecodeError::OutOfRange { .. })
                ),
                "{raw:?}"
            );
        }
        // μk > μs: both in range, rejected by the model.
        let f = encode_friction(0.2, 0.3, Format::Classic);
        assert!(matches!(
            decode_inbound(&f),
            Err(DecodeError::OutOfRange { signal: "mu_k", .. })
        ));
    }

    #[test]
    fn speed_limits() {
        for kmh in [0.01, 50.0, 180.0] {
            let Ok(Inbound::Command(c)) = decode_inbound(&encode_speed(kmh, Format::Classic))
            else {
                panic!("{kmh}")
            };
            let CommandKind::Speed { speed_mps } = c.kind() else {
                panic!()
            };
            assert!((speed_mps * 3.6 - kmh).abs() < 1e-9);
        }
        assert!(decode_inbound(&frame(0x102, &[0, 0])).is_err());
        assert!(
            decode_inbound(&frame(0x102, &[0x51, 0x46])).is_err(),
            "180.01 km/h"
        );
    }

    #[test]
    fn control_actions() {
        let kinds: [(Control, Option<CommandKind>); 5] = [
            (Control::Run, Some(CommandKind::Resume)),
            (Control::Pause, Some(CommandKind::Pause)),
            (Control::Reset, None),
            (Control::Snapshot, None),
            (Control::Restore, None),
        ];
        for (c, kind) in kinds {
            let got = decode_inbound(&encode_control(c, Format::Classic)).expect("decode");
            match (got, kind) {
                (Inbound::Command(cmd), Some(k)) => assert_eq!(cmd.kind(), k),
                (Inbound::Control(x), None) => assert_eq!(x, c),
                other => panic!("{other:?}"),
            }
        }
        assert!(matches!(
            decode_inbound(&frame(0x100, &[5])),
            Err(DecodeError::OutOfRange {
                signal: "action",
                ..
            })
        ));
    }

    #[test]
    fn bad_frames_are_typed() {
        assert_eq!(
            decode_inbound(&frame(0x101, &[0; 3])),
            Err(DecodeError::WrongLength {
                id: 0x101,
                len: 3,
                expected: 4
            })
        );
        assert_eq!(
            decode_inbound(&frame(0x123, &[])),
            Err(DecodeError::UnknownId {
                id: 0x123,
                extended: false
            })
        );
        assert_eq!(
            decode_inbound(&frame(0x181, &[0; 8])),
            Err(DecodeError::NotAnInput {
                id: 0x181,
                name: "CONTACT_W1"
            })
        );
        let ext = Frame::new(FrameId::Extended(0x100), Format::Classic, &[0]).expect("frame");
        assert!(matches!(
            decode_inbound(&ext),
            Err(DecodeError::UnknownId { extended: true, .. })
        ));
        let remote = Frame::remote(FrameId::Standard(sid(0x100)), 1).expect("frame");
        assert_eq!(
            decode_inbound(&remote),
            Err(DecodeError::Remote { id: 0x100 })
        );
    }
}
