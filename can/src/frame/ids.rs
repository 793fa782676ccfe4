//! The railslip messages: identifiers, lengths, senders and signal tables, in one list.
//!
//! | id | message | sender | length | rate |
//! |---|---|---|---|---|
//! | 0x080 | `SYNC` | rig | 1 | one per publish period (lockstep) |
//! | 0x100 | `CMD_CONTROL` | rig | 1 | on demand |
//! | 0x101 | `CMD_FRICTION` | rig | 4 | on demand |
//! | 0x102 | `CMD_SPEED` | rig | 2 | on demand |
//! | 0x181–0x188 | `CONTACT_W1` … `CONTACT_W8` | plant | 8 | the publish rate |
//! | 0x190–0x19F | `POINT_W1_TREAD` … `POINT_W8_FLANGE` | plant | 8 | the publish rate, when on |
//! | 0x700 | `STATUS` | plant | 8 | ~10 Hz, and one per `SYNC` answer |
//!
//! Lower identifiers win arbitration, so `SYNC` comes first (lockstep timing), then the
//! commands, then the contact data: the eight wheel frames before the sixteen point
//! frames, so a loaded bus delays the detail rather than the wheels' resultants. `STATUS`
//! sits at the bottom, in the place CANopen gives its heartbeat (0x700 + node). Wheels are
//! numbered 1–8 in the order 1L, 1R, 2L, 2R, … (wheelset 1 leads), as in
//! `railslip_core::sim::StepOutput::wheels`.

use super::{
    CMD_CONTROL, CMD_FRICTION, CMD_SPEED, CONTACT, POINT, STATUS, SYNC, Signal, StandardId,
};

/// Which node sends a message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Sender {
    /// The railslip plant (`railslip hil`).
    Plant,
    /// The test rig or its stand-in (`railslip rig`).
    Rig,
}

impl Sender {
    /// The DBC node name.
    pub const fn node(self) -> &'static str {
        match self {
            Self::Plant => "RAILSLIP",
            Self::Rig => "RIG",
        }
    }
}

/// One message: identifier, name, length and signals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Message {
    /// Name in the DBC (upper case).
    pub name: &'static str,
    /// 11-bit identifier.
    pub id: StandardId,
    /// Data length, bytes (the DLC a receiver insists on).
    pub len: u8,
    /// The sending node.
    pub sender: Sender,
    /// Its signals, in bit order.
    pub signals: &'static [Signal],
    /// What it is for, for the DBC `CM_` comment.
    pub comment: &'static str,
}

impl Message {
    /// The signal called `name`.
    pub fn signal(&self, name: &str) -> Option<&'static Signal> {
        self.signals.iter().find(|s| s.name == name)
    }
}

/// Makes a [`StandardId`] in a const context. Only used to build the `static` tables, so
/// a bad identifier stops the build rather than the program.
#[allow(
    clippy::panic,
    reason = "evaluated only in `static` initialisers, at compile time"
)]
pub(crate) const fn sid(id: u16) -> StandardId {
    match StandardId::new(id) {
        Some(s) => s,
        None => panic!("identifier above 0x7FF"),
    }
}

/// `SYNC` identifier.
pub const SYNC_ID: u16 = 0x080;
/// `CMD_CONTROL` identifier.
pub const CMD_CONTROL_ID: u16 = 0x100;
/// `CMD_FRICTION` identifier.
pub const CMD_FRICTION_ID: u16 = 0x101;
/// `CMD_SPEED` identifier.
pub const CMD_SPEED_ID: u16 = 0x102;
/// `CONTACT_W1` identifier; wheel n (1–8) uses `CONTACT_ID_BASE + n`.
pub const CONTACT_ID_BASE: u16 = 0x180;
/// `POINT_W1_TREAD` identifier; wheel n (1–8), point p (0 tread, 1 flange) uses
/// `POINT_ID_BASE + 2·(n − 1) + p`.
pub const POINT_ID_BASE: u16 = 0x190;
/// `STATUS` identifier.
pub const STATUS_ID: u16 = 0x700;

/// Every railslip message, in identifier order.
pub static MESSAGES: [&Message; 29] = [
    &SYNC,
    &CMD_CONTROL,
    &CMD_FRICTION,
    &CMD_SPEED,
    &CONTACT[0],
    &CONTACT[1],
    &CONTACT[2],
    &CONTACT[3],
    &CONTACT[4],
    &CONTACT[5],
    &CONTACT[6],
    &CONTACT[7],
    &POINT[0],
    &POINT[1],
    &POINT[2],
    &POINT[3],
    &POINT[4],
    &POINT[5],
    &POINT[6],
    &POINT[7],
    &POINT[8],
    &POINT[9],
    &POINT[10],
    &POINT[11],
    &POINT[12],
    &POINT[13],
    &POINT[14],
    &POINT[15],
    &STATUS,
];

/// The railslip message with standard identifier `id`, if there is one.
pub fn message_by_id(id: u16) -> Option<&'static Message> {
    MESSAGES.iter().copied().find(|m| m.id.get() == id)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every table obeys the signal invariants: limits on the factor grid, raw limits
    /// inside the bit width, no overlapping bits, everything inside the message length.
    #[test]
    fn message_tables_are_consistent() {
        let mut last = 0;
        for m in MESSAGES {
            assert!(m.id.get() > last || last == 0, "{} out of id order", m.name);
            last = m.id.get();
            let mut used = 0u64;
            for s in m.signals {
                assert!((1..=32).contains(&s.size), "{}.{}", m.name, s.name);
                assert!(
                    u32::from(s.start_bit) + u32::from(s.size) <= 8 * u32::from(m.len),
                    "{}.{} past the message length",
                    m.name,
                    s.name
                );
                let bits = ((1u64 << s.size) - 1) << s.start_bit;
                assert_eq!(used & bits, 0, "{}.{} overlaps", m.name, s.name);
                used |= bits;
                let (lo, hi) = s.bit_range();
                assert!(
                    s.raw_min() >= lo && s.raw_max() <= hi,
                    "{}.{}",
                    m.name,
                    s.name
                );
                for (limit, raw) in [(s.min, s.raw_min()), (s.max, s.raw_max())] {
                    let back = s.physical(raw);
                    assert!(
                        (back - limit).abs() <= 1e-9 * s.factor.max(limit.abs()),
                        "{}.{}: limit {limit} is not on the grid",
                        m.name,
                        s.name
                    );
                }
            }
        }
    }

    #[test]
    fn ids_are_unique_and_found() {
        for m in MESSAGES {
            assert_eq!(message_by_id(m.id.get()).map(|x| x.name), Some(m.name));
        }
        assert!(message_by_id(0x7FF).is_none());
        assert_eq!(CONTACT[7].id.get(), CONTACT_ID_BASE + 8);
        assert_eq!(POINT[0].id.get(), POINT_ID_BASE);
        assert_eq!(POINT[15].id.get(), POINT_ID_BASE + 15);
    }
}
