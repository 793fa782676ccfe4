//! CAN frames and the railslip messages carried in them.
//!
//! A [`Frame`] is a plain value: an identifier, a format (classic, classic remote, or CAN FD)
//! and up to 64 data bytes. The railslip messages are described once, as tables of
//! [`Signal`]s in [`Message`]s ([`ids`]); the encoders, the decoders, the DBC text and the
//! bus-load figures all read those tables, so they cannot disagree.
//!
//! # Signal conventions (every message)
//!
//! - Classic CAN, 11-bit identifiers, at most 8 data bytes; the same payloads may go out as
//!   CAN FD frames (bit-rate switching on) where the bus runs FD.
//! - Little-endian (Intel, DBC `@1`) bit numbering: a signal's start bit is its least
//!   significant bit, counted from bit 0 of byte 0.
//! - physical = raw · factor + offset. Encoding rounds half away from zero.
//! - A value outside a signal's `[min, max]` is sent as the nearest limit and the message's
//!   `clipped` flag is set: values saturate, they never wrap.

mod command;
mod contact;
mod field;
pub mod ids;
mod point;
mod status;
mod sync;

pub(crate) use self::command::payload as command_payload;
pub use self::command::{
    CMD_CONTROL, CMD_FRICTION, CMD_SPEED, Control, Inbound, decode_inbound, encode_control,
    encode_friction, encode_speed,
};
pub use self::contact::{CONTACT, CONTACT_SIGNALS, ContactSignals, encode_contact};
pub use self::field::Signal;
pub use self::ids::{MESSAGES, Message, Sender, message_by_id};
pub use self::point::{POINT, POINT_SIGNALS, Point, PointSignals, encode_point, point_id};
pub use self::status::{LastError, STATUS, SimState, Status};
pub use self::sync::{SYNC, decode_sync, encode_sync};

use crate::error::FrameError;

/// Largest data field of any frame (CAN FD), bytes.
pub const MAX_DATA_LEN: usize = 64;

/// An 11-bit CAN identifier (0 ..= 0x7FF).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct StandardId(u16);

impl StandardId {
    /// The largest standard identifier.
    pub const MAX: u16 = 0x7FF;

    /// `id` as a standard identifier, if it fits in 11 bits.
    pub const fn new(id: u16) -> Option<Self> {
        if id <= Self::MAX {
            Some(Self(id))
        } else {
            None
        }
    }

    /// The identifier's value.
    pub const fn get(self) -> u16 {
        self.0
    }
}

/// A frame's identifier: standard (11-bit) or extended (29-bit). railslip sends only
/// standard ones; extended ones are kept so that they can be counted as unknown.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum FrameId {
    /// 11-bit identifier.
    Standard(StandardId),
    /// 29-bit identifier (0 ..= 0x1FFF_FFFF).
    Extended(u32),
}

impl FrameId {
    /// The raw identifier value.
    pub const fn raw(self) -> u32 {
        match self {
            Self::Standard(id) => id.0 as u32,
            Self::Extended(id) => id,
        }
    }
}

/// How a frame is carried on the bus.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Format {
    /// Classic CAN 2.0 data frame, 0–8 bytes.
    Classic,
    /// Classic remote frame (a request without data; `len` is the requested DLC).
    Remote,
    /// CAN FD data frame, 0–64 bytes, with or without bit-rate switching.
    Fd {
        /// Bit-rate switch: the data phase runs at the data bit rate.
        brs: bool,
    },
}

/// One CAN frame: identifier, format and data.
///
/// # Invariants
///
/// `len` is a valid length for `format` (≤ 8 classic, an FD length ≤ 64 otherwise) and the
/// bytes past `len` are zero, so two frames with the same content compare equal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Frame {
    id: FrameId,
    format: Format,
    len: u8,
    data: [u8; MAX_DATA_LEN],
}

impl Frame {
    /// A data frame (classic or FD) with `data` as its payload.
    ///
    /// # Errors
    ///
    /// [`FrameError`] when the identifier is out of range or the length is not valid for
    /// the format (classic ≤ 8; FD one of 0–8, 12, 16, 20, 24, 32, 48, 64).
    pub fn new(id: FrameId, format: Format, data: &[u8]) -> Result<Self, FrameError> {
        check_id(id)?;
        let len = data.len();
        let ok = match format {
            Format::Classic | Format::Remote => len <= 8,
            Format::Fd { .. } => is_fd_len(len),
        };
        if !ok {
            return Err(FrameError::Length {
                id: id.raw(),
                len,
                fd: matches!(format, Format::Fd { .. }),
            });
        }
        let mut bytes = [0u8; MAX_DATA_LEN];
        if format != Format::Remote {
            bytes[..len].copy_from_slice(data);
        }
        Ok(Self {
            id,
            format,
            len: len as u8,
            data: bytes,
        })
    }

    /// A remote frame requesting `dlc` bytes.
    ///
    /// # Errors
    ///
    /// [`FrameError`] for a bad identifier or `dlc > 8`.
    pub fn remote(id: FrameId, dlc: u8) -> Result<Self, FrameError> {
        check_id(id)?;
        if dlc > 8 {
            return Err(FrameError::Length {
                id: id.raw(),
                len: dlc as usize,
                fd: false,
            });
        }
        Ok(Self {
            id,
            format: Format::Remote,
            len: dlc,
            data: [0; MAX_DATA_LEN],
        })
    }

    /// A data frame of `len` ≤ 8 bytes from a little-endian payload: how the encoders
    /// build frames. Infallible, since every length up to 8 is valid in every data format.
    pub(crate) fn from_payload(id: FrameId, format: Format, payload: u64, len: u8) -> Self {
        debug_assert!(len <= 8 && format != Format::Remote);
        let mut data = [0u8; MAX_DATA_LEN];
        data[..len as usize].copy_from_slice(&payload.to_le_bytes()[..len as usize]);
        Self {
            id,
            format,
            len,
            data,
        }
    }

    /// The identifier.
    pub const fn id(&self) -> FrameId {
        self.id
    }

    /// The format.
    pub const fn format(&self) -> Format {
        self.format
    }

    /// The data length in bytes (the requested DLC for a remote frame).
    pub const fn len(&self) -> usize {
        self.len as usize
    }

    /// Whether the frame carries no data.
    pub const fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The data bytes (empty for a remote frame).
    pub fn data(&self) -> &[u8] {
        match self.format {
            Format::Remote => &[],
            _ => &self.data[..self.len as usize],
        }
    }
}

fn check_id(id: FrameId) -> Result<(), FrameError> {
    match id {
        FrameId::Extended(raw) if raw > 0x1FFF_FFFF => Err(FrameError::Id { id: raw }),
        _ => Ok(()),
    }
}

/// Whether `len` is one of the CAN FD data lengths (ISO 11898-1:2015, DLC 0–15).
pub const fn is_fd_len(len: usize) -> bool {
    matches!(len, 0..=8 | 12 | 16 | 20 | 24 | 32 | 48 | 64)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn std_id(id: u16) -> FrameId {
        FrameId::Standard(StandardId::new(id).expect("id"))
    }

    #[test]
    fn lengths_are_checked_per_format() {
        assert!(Frame::new(std_id(0x100), Format::Classic, &[0; 8]).is_ok());
        assert!(Frame::new(std_id(0x100), Format::Classic, &[0; 9]).is_err());
        assert!(Frame::new(std_id(0x100), Format::Fd { brs: true }, &[0; 12]).is_ok());
        assert!(Frame::new(std_id(0x100), Format::Fd { brs: true }, &[0; 9]).is_err());
        assert!(Frame::new(FrameId::Extended(0x2000_0000), Format::Classic, &[]).is_err());
        assert!(StandardId::new(0x800).is_none());
    }

    #[test]
    fn frames_with_the_same_content_are_equal() {
        let a = Frame::new(std_id(0x181), Format::Classic, &[1, 2, 3]).expect("frame");
        let b = Frame::new(std_id(0x181), Format::Classic, &[1, 2, 3]).expect("frame");
        assert_eq!(a, b);
        assert_eq!(a.data(), &[1, 2, 3]);
        let r = Frame::remote(std_id(0x181), 8).expect("remote");
        assert!(r.data().is_empty());
        assert_eq!(r.len(), 8);
    }
}
