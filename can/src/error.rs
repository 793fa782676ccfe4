//! Errors of the codec. `Copy`, no strings: each names the frame (identifier), what was
//! wrong and the numbers, so a line in a rig log is enough:
//! `frame 0x101: length 3, expected 4`.

use core::fmt;

/// A frame that cannot be built.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum FrameError {
    /// An extended identifier above 0x1FFF_FFFF.
    Id {
        /// The identifier.
        id: u32,
    },
    /// A data length the format does not allow.
    Length {
        /// The identifier.
        id: u32,
        /// The length asked for, bytes.
        len: usize,
        /// Whether the frame was CAN FD.
        fd: bool,
    },
}

impl fmt::Display for FrameError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::Id { id } => write!(f, "identifier 0x{id:X} is above 0x1FFFFFFF"),
            Self::Length { id, len, fd: false } => {
                write!(
                    f,
                    "frame 0x{id:03X}: {len} data bytes, a classic frame holds 0-8"
                )
            }
            Self::Length { id, len, fd: true } => write!(
                f,
                "frame 0x{id:03X}: {len} data bytes is not a CAN FD length (0-8, 12, 16, 20, 24, 32, 48, 64)"
            ),
        }
    }
}

impl core::error::Error for FrameError {}

/// A received frame that is not a valid railslip message. The plant counts these in
/// `bad_frames` and changes no state.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum DecodeError {
    /// An identifier that is not a railslip message (or an extended one).
    UnknownId {
        /// The identifier.
        id: u32,
        /// Whether it was a 29-bit identifier.
        extended: bool,
    },
    /// A railslip message that the receiver does not take (the plant's own frames
    /// arriving at the plant, say).
    NotAnInput {
        /// The identifier.
        id: u16,
        /// The message's name.
        name: &'static str,
    },
    /// A remote frame.
    Remote {
        /// The identifier.
        id: u16,
    },
    /// The wrong data length for the message.
    WrongLength {
        /// The identifier.
        id: u16,
        /// The length received, bytes.
        len: u8,
        /// The message's length, bytes.
        expected: u8,
    },
    /// A value outside its signal's range, or one the model rejects.
    OutOfRange {
        /// The identifier.
        id: u16,
        /// The signal.
        signal: &'static str,
        /// The decoded physical value.
        value: f64,
    },
}

impl fmt::Display for DecodeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::UnknownId {
                id,
                extended: false,
            } => {
                write!(f, "frame 0x{id:03X}: not a railslip message")
            }
            Self::UnknownId { id, extended: true } => {
                write!(
                    f,
                    "frame 0x{id:08X}: extended identifier, railslip uses 11-bit ones"
                )
            }
            Self::NotAnInput { id, name } => {
                write!(
                    f,
                    "frame 0x{id:03X}: {name} is not a message this node takes"
                )
            }
            Self::Remote { id } => write!(f, "frame 0x{id:03X}: remote frame"),
            Self::WrongLength { id, len, expected } => {
                write!(f, "frame 0x{id:03X}: length {len}, expected {expected}")
            }
            Self::OutOfRange { id, signal, value } => {
                write!(
                    f,
                    "frame 0x{id:03X}: {signal} = {value} is outside its range"
                )
            }
        }
    }
}

impl core::error::Error for DecodeError {}
