//! The seam between the plant's logic and a bus: non-blocking send and receive of
//! [`Frame`]s. The HIL loop (`railslip::hil`) runs over any [`Transport`]:
//!
//! - [`Loopback`]: an in-memory bus end for tests (`no_std`);
//! - [`FaultInjector`]: wraps another transport and makes its transmit queue report full,
//!   as a busy CAN controller does with `ENOBUFS` (`no_std`);
//! - `LocalBus` (feature `std`): an in-process bus with any number of ends, for tests of
//!   plant and rig together without a CAN kernel;
//! - `SocketCan` (feature `std`): Linux SocketCAN, classic and FD frames.

mod fault;
#[cfg(feature = "std")]
mod local;
mod loopback;
#[cfg(feature = "std")]
mod socketcan;

pub use self::fault::FaultInjector;
#[cfg(feature = "std")]
pub use self::local::{LocalBus, LocalEnd};
pub use self::loopback::Loopback;
#[cfg(feature = "std")]
pub use self::socketcan::{OpenError, SocketCan};

use crate::frame::Frame;

/// Why a send did not happen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum SendError<E> {
    /// The transmit queue is full (SocketCAN: `ENOBUFS` or `EAGAIN`). Retry later; the
    /// frame was not sent.
    QueueFull,
    /// Any other failure of the transport.
    Other(E),
}

impl<E: core::fmt::Display> core::fmt::Display for SendError<E> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Self::QueueFull => f.write_str("transmit queue full"),
            Self::Other(e) => e.fmt(f),
        }
    }
}

/// A CAN bus end: non-blocking send and receive.
pub trait Transport {
    /// The transport's own failure (an I/O error for SocketCAN).
    type Error: core::fmt::Debug + core::fmt::Display;

    /// Queues `frame` for transmission without blocking.
    ///
    /// # Errors
    ///
    /// [`SendError::QueueFull`] when the queue is full (the caller may retry);
    /// [`SendError::Other`] for anything else.
    fn send(&mut self, frame: &Frame) -> Result<(), SendError<Self::Error>>;

    /// The next received frame, if one is waiting. Never blocks.
    ///
    /// # Errors
    ///
    /// The transport's failure.
    fn receive(&mut self) -> Result<Option<Frame>, Self::Error>;

    /// The next received frame, waiting at most `timeout_us` µs for one. Transports that
    /// cannot wait (the in-memory ones) just look once.
    ///
    /// # Errors
    ///
    /// The transport's failure.
    fn receive_within(&mut self, timeout_us: u32) -> Result<Option<Frame>, Self::Error> {
        let _ = timeout_us;
        self.receive()
    }
}

impl<T: Transport + ?Sized> Transport for &mut T {
    type Error = T::Error;
    fn send(&mut self, frame: &Frame) -> Result<(), SendError<Self::Error>> {
        (**self).send(frame)
    }
    fn receive(&mut self) -> Result<Option<Frame>, Self::Error> {
        (**self).receive()
    }
    fn receive_within(&mut self, timeout_us: u32) -> Result<Option<Frame>, Self::Error> {
        (**self).receive_within(timeout_us)
    }
}
