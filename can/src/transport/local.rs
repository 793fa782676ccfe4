//! An in-process bus (`std`): any number of ends, each frame sent by one end is received
//! by every other end, in order, as on `vcan` (where a socket does not receive its own
//! frames). Lets a plant and a rig run in two threads of one test without a CAN kernel.

use std::collections::VecDeque;
use std::convert::Infallible;
use std::sync::{Arc, Condvar, Mutex, PoisonError};
use std::time::Duration;

use super::{SendError, Transport};
use crate::frame::Frame;

#[derive(Debug, Default)]
struct Shared {
    inboxes: Mutex<Vec<VecDeque<Frame>>>,
    arrived: Condvar,
}

/// The bus; [`LocalBus::end`] attaches a node.
#[derive(Debug, Clone, Default)]
pub struct LocalBus {
    shared: Arc<Shared>,
}

/// One node's end of a [`LocalBus`].
#[derive(Debug)]
pub struct LocalEnd {
    shared: Arc<Shared>,
    index: usize,
}

impl LocalBus {
    /// A bus with no ends yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Attaches a new end; it receives what the others send from now on.
    pub fn end(&self) -> LocalEnd {
        let mut inboxes = self
            .shared
            .inboxes
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        inboxes.push(VecDeque::new());
        LocalEnd {
            shared: Arc::clone(&self.shared),
            index: inboxes.len() - 1,
        }
    }
}

impl Transport for LocalEnd {
    type Error = Infallible;

    fn send(&mut self, frame: &Frame) -> Result<(), SendError<Infallible>> {
        let mut inboxes = self
            .shared
            .inboxes
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        for (i, inbox) in inboxes.iter_mut().enumerate() {
            if i != self.index {
                inbox.push_back(*frame);
            }
        }
        self.shared.arrived.notify_all();
        Ok(())
    }

    fn receive(&mut self) -> Result<Option<Frame>, Infallible> {
        let mut inboxes = self
            .shared
            .inboxes
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        Ok(inboxes[self.index].pop_front())
    }

    fn receive_within(&mut self, timeout_us: u32) -> Result<Option<Frame>, Infallible> {
        let inboxes = self
            .shared
            .inboxes
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        let (mut inboxes, _) = self
            .shared
            .arrived
            .wait_timeout_while(inboxes, Duration::from_micros(u64::from(timeout_us)), |b| {
                b[self.index].is_empty()
            })
            .unwrap_or_else(PoisonError::into_inner);
        Ok(inboxes[self.index].pop_front())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::{Format, encode_sync};

    #[test]
    fn every_other_end_receives_in_order() {
        let bus = LocalBus::new();
        let (mut a, mut b, mut c) = (bus.end(), bus.end(), bus.end());
        let f1 = encode_sync(1, Format::Classic);
        let f2 = encode_sync(2, Format::Classic);
        a.send(&f1).ok();
        a.send(&f2).ok();
        assert_eq!(a.receive(), Ok(None), "no echo of its own frames");
        for end in [&mut b, &mut c] {
            assert_eq!(end.receive_within(1000), Ok(Some(f1)));
            assert_eq!(end.receive(), Ok(Some(f2)));
            assert_eq!(end.receive_within(1000), Ok(None));
        }
        let t = std::thread::spawn(move || b.receive_within(5_000_000));
        std::thread::sleep(Duration::from_millis(20));
        c.send(&f1).ok();
        assert_eq!(t.join().ok(), Some(Ok(Some(f1))));
    }
}
