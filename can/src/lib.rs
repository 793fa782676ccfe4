//! # railslip-can
//!
//! The CAN side of the railslip HIL plant. A test rig (a friction-management controller, a
//! wheel-slide-protection unit, a condition monitor) reads the plant's wheel–rail contact
//! forces off the bus and sends friction setpoints and control commands back.
//!
//! ## Layers, top down
//!
//! - [`codec`]: [`encode`] a step's output into the eight `CONTACT_Wn` frames (one per
//!   wheel), [`encode_points`] into the sixteen `POINT_Wn_TREAD`/`_FLANGE` frames (one per
//!   wheel and contact point), and [`decode`] the frames the plant takes (commands, control, sync); [`decode_signals`]
//!   reads any railslip frame as a DBC decoder does. `no_std`, no allocation.
//! - [`frame`]: [`Frame`], the message tables ([`frame::MESSAGES`]) and each message's
//!   layout: `CONTACT_W1`…`CONTACT_W8`, `POINT_W1_TREAD`…`POINT_W8_FLANGE`, `STATUS`, `CMD_FRICTION`, `CMD_SPEED`,
//!   `CMD_CONTROL`, `SYNC`. Fixed-point, little-endian, 11-bit identifiers, at most 8 bytes,
//!   sent as classic CAN or (optionally) CAN FD. Values outside a signal's range saturate
//!   and set a `clipped` flag; nothing wraps.
//! - [`transport`]: the [`Transport`] trait (non-blocking send and receive), an in-memory
//!   [`transport::Loopback`] and a [`transport::FaultInjector`] for tests, and with `std`
//!   the SocketCAN backend.
//! - `dbc` (`std`): the DBC text written from the message tables; committed as
//!   `can/railslip.dbc`.
//! - `busload` (`std`): the bus load of a configuration at worst-case bit stuffing.
//!
//! Everything is driven by the message tables, so the codec, the DBC and the bus-load
//! figures cannot disagree; the tests in `tests/` parse the DBC with an independent parser
//! (`can-dbc`) and check it against the codec bit for bit.
#![cfg_attr(not(any(test, feature = "std")), no_std)]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    deny(
        clippy::unwrap_used,
        clippy::expect_used,
        clippy::panic,
        clippy::todo,
        clippy::unimplemented
    )
)]

#[cfg(feature = "std")]
pub mod busload;
pub mod codec;
#[cfg(feature = "std")]
pub mod dbc;
pub mod error;
pub mod frame;
pub mod transport;

pub use codec::{
    CapacityError, Decoded, Encoded, FRAMES_PER_TICK, POINT_FRAMES_PER_TICK, decode,
    decode_signals, encode, encode_points,
};
pub use error::{DecodeError, FrameError};
pub use frame::{Format, Frame, FrameId, StandardId};
pub use transport::{SendError, Transport};

/// The `heapless` version of [`encode`]'s frame buffer.
pub use heapless;
pub use railslip_core as core_types;
