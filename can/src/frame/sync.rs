//! `SYNC` (0x080, 1 byte): in lockstep, each one advances the plant by one publish period
//! and the plant answers with that period's frames. `sequence` is the rig's rolling count
//! (mod 256); the plant does not interpret it.

use super::command::payload;
use super::field::Signal;
use super::ids::{Message, SYNC_ID, Sender, sid};
use super::{Format, Frame, FrameId};
use crate::error::DecodeError;

const SEQUENCE: Signal = Signal::count(
    "sequence",
    0,
    8,
    255.0,
    "Rig's rolling sync count (mod 256).",
);

static SIGNALS: [Signal; 1] = [SEQUENCE];

/// The `SYNC` message.
pub static SYNC: Message = Message {
    name: "SYNC",
    id: sid(SYNC_ID),
    len: 1,
    sender: Sender::Rig,
    signals: &SIGNALS,
    comment: "Lockstep: advance the plant one publish period; it answers with that period's frames and a STATUS.",
};

/// A `SYNC` frame with sequence number `sequence`.
pub fn encode_sync(sequence: u8, format: Format) -> Frame {
    let mut p = 0;
    SEQUENCE.write(&mut p, i64::from(sequence));
    Frame::from_payload(FrameId::Standard(SYNC.id), format, p, SYNC.len)
}

/// The sequence number of a `SYNC` frame.
///
/// # Errors
///
/// [`DecodeError`] for another identifier, a remote frame or a length other than 1.
pub fn decode_sync(frame: &Frame) -> Result<u8, DecodeError> {
    let p = payload(frame, &SYNC)?;
    Ok(SEQUENCE.read(p) as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip() {
        for s in [0, 1, 255] {
            let f = encode_sync(s, Format::Classic);
            assert_eq!(f.data(), &[s]);
            assert_eq!(decode_sync(&f), Ok(s));
        }
        let empty = Frame::new(FrameId::Standard(SYNC.id), Format::Classic, &[]).expect("frame");
        assert!(decode_sync(&empty).is_err());
    }
}
