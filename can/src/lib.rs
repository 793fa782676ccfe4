#![doc = include_str!("../README.md")]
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
