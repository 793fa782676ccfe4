//! A fault-injecting wrapper, after smoltcp's `phy/fault_injector.rs`: every `period`-th
//! send finds the transmit queue full `burst` times in a row before it goes through, the
//! way a CAN controller answers `ENOBUFS` while its queue drains. Deterministic (no
//! randomness), so tests can count the retries exactly.

use super::{SendError, Transport};
use crate::frame::Frame;

/// Wraps `T`; see the module docs.
#[derive(Debug)]
pub struct FaultInjector<T> {
    inner: T,
    period: u32,
    burst: u32,
    frames: u32,
    // Whether a frame is being attempted that has not gone through yet: its retries are
    // not new frames.
    attempting: bool,
    refusals_left: u32,
    refused: u64,
}

impl<T> FaultInjector<T> {
    /// Every `period`-th frame (1 = every frame; 0 = never) is refused `burst` times first.
    pub const fn new(inner: T, period: u32, burst: u32) -> Self {
        Self {
            inner,
            period,
            burst,
            frames: 0,
            attempting: false,
            refusals_left: 0,
            refused: 0,
        }
    }

    /// Sends refused so far.
    pub const fn refused(&self) -> u64 {
        self.refused
    }

    /// The wrapped transport.
    pub fn inner_mut(&mut self) -> &mut T {
        &mut self.inner
    }

    /// Unwraps.
    pub fn into_inner(self) -> T {
        self.inner
    }
}

impl<T: Transport> Transport for FaultInjector<T> {
    type Error = T::Error;

    fn send(&mut self, frame: &Frame) -> Result<(), SendError<T::Error>> {
        if !self.attempting {
            self.attempting = true;
            self.frames = self.frames.wrapping_add(1);
            if self.period > 0 && self.frames.is_multiple_of(self.period) {
                self.refusals_left = self.burst;
            }
        }
        if self.refusals_left > 0 {
            self.refusals_left -= 1;
            self.refused += 1;
            return Err(SendError::QueueFull);
        }
        let result = self.inner.send(frame);
        if !matches!(result, Err(SendError::QueueFull)) {
            self.attempting = false;
        }
        result
    }

    fn receive(&mut self) -> Result<Option<Frame>, T::Error> {
        self.inner.receive()
    }

    fn receive_within(&mut self, timeout_us: u32) -> Result<Option<Frame>, T::Error> {
        self.inner.receive_within(timeout_us)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::{Format, encode_sync};
    use crate::transport::Loopback;

    #[test]
    fn every_third_frame_is_refused_twice_then_sent() {
        let mut bus = FaultInjector::new(Loopback::<16>::new(), 3, 2);
        let f = encode_sync(0, Format::Classic);
        let mut results = [true; 8];
        for r in &mut results {
            *r = bus.send(&f).is_ok();
        }
        // frames 1, 2 go through; frame 3 is refused twice, then goes; 4, 5 go; frame 6...
        assert_eq!(results, [true, true, false, false, true, true, true, false]);
        assert_eq!(bus.refused(), 3);
        assert_eq!(bus.inner_mut().sent_len(), 5);
    }
}
