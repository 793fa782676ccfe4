//! An in-memory bus end for tests, after smoltcp's `phy/loopback.rs`: what the node sends
//! collects in one queue, what the test injects is what it receives. Fixed capacity, no
//! allocation; a full send queue reports [`SendError::QueueFull`] like a real controller.

use core::convert::Infallible;

use heapless::Deque;

use super::{SendError, Transport};
use crate::frame::Frame;

/// An in-memory bus end with room for `N` frames each way.
#[derive(Debug, Default)]
pub struct Loopback<const N: usize> {
    sent: Deque<Frame, N>,
    inbox: Deque<Frame, N>,
}

impl<const N: usize> Loopback<N> {
    /// Empty queues.
    pub const fn new() -> Self {
        Self {
            sent: Deque::new(),
            inbox: Deque::new(),
        }
    }

    /// Queues `frame` to be received by the node.
    ///
    /// # Errors
    ///
    /// The frame back when the receive queue is full.
    pub fn inject(&mut self, frame: Frame) -> Result<(), Frame> {
        self.inbox.push_back(frame)
    }

    /// The oldest frame the node sent, removed from the queue.
    pub fn pop_sent(&mut self) -> Option<Frame> {
        self.sent.pop_front()
    }

    /// Frames sent and not yet popped.
    pub fn sent_len(&self) -> usize {
        self.sent.len()
    }
}

impl<const N: usize> Transport for Loopback<N> {
    type Error = Infallible;

    fn send(&mut self, frame: &Frame) -> Result<(), SendError<Infallible>> {
        self.sent
            .push_back(*frame)
            .map_err(|_| SendError::QueueFull)
    }

    fn receive(&mut self) -> Result<Option<Frame>, Infallible> {
        Ok(self.inbox.pop_front())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::{Format, encode_sync};

    #[test]
    fn frames_pass_in_order_and_a_full_queue_says_so() {
        let mut bus = Loopback::<2>::new();
        let a = encode_sync(1, Format::Classic);
        let b = encode_sync(2, Format::Classic);
        assert_eq!(bus.send(&a), Ok(()));
        assert_eq!(bus.send(&b), Ok(()));
        assert_eq!(bus.send(&a), Err(SendError::QueueFull));
        assert_eq!(bus.pop_sent(), Some(a));
        assert!(bus.inject(b).is_ok());
        assert_eq!(bus.receive(), Ok(Some(b)));
        assert_eq!(bus.receive(), Ok(None));
    }
}
