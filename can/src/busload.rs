//! Bus load of the configured frames at worst-case bit stuffing (`std`).
//!
//! # Frame lengths
//!
//! **Classic CAN, 11-bit identifier, n data bytes** (Davis, Burns, Bril, Lukkien, "Controller
//! Area Network (CAN) schedulability analysis: refuted, revisited and revised", Real-Time
//! Systems 35, 2007, eq. 1): 47 + 8n bits of frame plus inter-frame space, of which the
//! 34 + 8n bits from start-of-frame to the end of the CRC are stuffed, at worst one stuff
//! bit per four bits after the first: ⌊(34 + 8n − 1) / 4⌋. An 8-byte frame is 135 bits.
//!
//! **CAN FD, 11-bit identifier, n data bytes, bit-rate switching** (ISO 11898-1:2015 frame
//! format; stuffing as in Bosch, "CAN with Flexible Data-Rate", v1.0, 2012):
//! - nominal rate: SOF, 11-bit id, RRS, IDE, FDF, res, BRS = 17 bits, with at worst
//!   ⌊(17 − 1) / 4⌋ = 4 dynamic stuff bits; and CRC delimiter, ACK, ACK delimiter, 7 EOF and
//!   3 IFS = 13 bits (counted at the nominal rate, the conservative choice for the CRC
//!   delimiter, where the rate switches back);
//! - data rate: ESI, 4-bit DLC and 8n data bits, with at worst ⌊(5 + 8n) / 4⌋ dynamic stuff
//!   bits (the stuffed run carries over from the arbitration field); the stuff count (4 bits)
//!   and CRC (17 bits for n ≤ 16, else 21), with a fixed stuff bit before the stuff count
//!   and after every 4 bits: 1 + ⌊(4 + CRC) / 4⌋.
//!
//! # What is counted
//!
//! Per publish period (1/P): the eight `CONTACT_Wn` frames, with per-point frames on also
//! the sixteen `POINT_Wn_*` frames, `STATUS` at its rate, and in lockstep also the rig's
//! `SYNC` and the `STATUS` that answers it. Commands are sporadic
//! and not counted; a rig that sends them often must leave room.

use crate::frame::{CONTACT, POINT, STATUS, SYNC};

/// The bus-load limit `railslip hil` enforces unless told otherwise.
pub const LOAD_LIMIT: f64 = 0.7;

/// Rate of the periodic `STATUS` heartbeat in real-time mode, Hz (at most the publish rate).
pub const STATUS_HZ: f64 = 10.0;

/// How the bus runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BusConfig {
    /// Nominal (arbitration) bit rate, bit/s.
    pub bitrate: f64,
    /// CAN FD data-phase bit rate, bit/s; `None` for classic CAN.
    pub fd_data_bitrate: Option<f64>,
    /// Contact frames published per second, Hz.
    pub publish_hz: f64,
    /// Lockstep: one `SYNC` in and one `STATUS` out per publish period.
    pub lockstep: bool,
    /// Per-point frames: the sixteen `POINT_Wn_*` frames every publish period as well.
    pub points: bool,
}

/// The load of a [`BusConfig`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BusLoad {
    /// Fraction of the bus's time the frames occupy (1.0 = saturated).
    pub load_fraction: f64,
    /// Frames per second.
    pub frames_per_s: f64,
    /// Worst-case time of one 8-byte contact frame, s (point frames are the same length).
    pub contact_frame_s: f64,
}

/// Worst-case length of a classic data frame with an 11-bit id and `n` bytes, bits.
pub fn classic_frame_bits(n: usize) -> u32 {
    let n = n as u32;
    47 + 8 * n + (34 + 8 * n - 1) / 4
}

/// Worst-case time of a CAN FD frame with an 11-bit id and `n` bytes, s, with the
/// arbitration phase at `nominal` and the data phase at `data` bit/s.
pub fn fd_frame_s(n: usize, nominal: f64, data: f64) -> f64 {
    let n = n as u32;
    let arbitration = 17 + (17 - 1) / 4 + 13;
    let crc: u32 = if n <= 16 { 17 } else { 21 };
    let data_bits = 5 + 8 * n + (5 + 8 * n) / 4 + 4 + crc + 1 + (4 + crc) / 4;
    f64::from(arbitration) / nominal + f64::from(data_bits) / data
}

fn frame_s(n: usize, cfg: &BusConfig) -> f64 {
    match cfg.fd_data_bitrate {
        None => f64::from(classic_frame_bits(n)) / cfg.bitrate,
        Some(data) => fd_frame_s(n, cfg.bitrate, data),
    }
}

/// Publish ticks between two real-time `STATUS` heartbeats: ~[`STATUS_HZ`], at most one
/// per tick.
pub fn status_every_ticks(publish_hz: f64) -> u64 {
    (publish_hz / STATUS_HZ).floor().max(1.0) as u64
}

/// The load of the configured frames at worst-case stuffing.
pub fn load(cfg: &BusConfig) -> BusLoad {
    let p = cfg.publish_hz;
    let contact = frame_s(usize::from(CONTACT[0].len), cfg);
    let status = frame_s(usize::from(STATUS.len), cfg);
    let (status_hz, sync_hz) = if cfg.lockstep {
        (p, p)
    } else {
        (p / status_every_ticks(p) as f64, 0.0)
    };
    let sync = frame_s(usize::from(SYNC.len), cfg);
    let point = frame_s(usize::from(POINT[0].len), cfg);
    let points_per_tick = if cfg.points { POINT.len() as f64 } else { 0.0 };
    let contacts_per_tick = CONTACT.len() as f64;
    let busy = p * (contacts_per_tick * contact + points_per_tick * point)
        + status_hz * status
        + sync_hz * sync;
    BusLoad {
        load_fraction: busy,
        frames_per_s: p * (contacts_per_tick + points_per_tick) + status_hz + sync_hz,
        contact_frame_s: contact,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn classic_frame_lengths_match_the_literature() {
        // Davis et al. 2007, Table 1: 8 bytes → 135 bits, 0 bytes → 55 bits.
        assert_eq!(classic_frame_bits(8), 135);
        assert_eq!(classic_frame_bits(0), 55);
        assert_eq!(classic_frame_bits(1), 65);
    }

    #[test]
    fn real_time_load_at_500_kbit() {
        let cfg = BusConfig {
            bitrate: 500_000.0,
            fd_data_bitrate: None,
            publish_hz: 100.0,
            lockstep: false,
            points: false,
        };
        let l = load(&cfg);
        // 800 contact frames + 10 STATUS per second, 135 bits each.
        let expect = 810.0 * 135.0 / 500_000.0;
        assert!((l.load_fraction - expect).abs() < 1e-12, "{l:?}");
        assert_eq!(l.frames_per_s, 810.0);
    }

    #[test]
    fn lockstep_adds_sync_and_status_per_period() {
        let cfg = BusConfig {
            bitrate: 1_000_000.0,
            fd_data_bitrate: None,
            publish_hz: 400.0,
            lockstep: true,
            points: false,
        };
        let l = load(&cfg);
        let expect = 400.0 * (9.0 * 135.0 + 65.0) / 1e6;
        assert!((l.load_fraction - expect).abs() < 1e-12);
    }

    /// The figures the README quotes: 500 kbit/s at 100 Hz, and the lockstep rehearsal at
    /// 1 Mbit/s, 400 Hz, each without and with the point frames.
    #[test]
    fn point_frames_add_sixteen_contact_sized_frames_per_period() {
        let rt = BusConfig {
            bitrate: 500_000.0,
            fd_data_bitrate: None,
            publish_hz: 100.0,
            lockstep: false,
            points: true,
        };
        let l = load(&rt);
        assert!(
            (l.load_fraction - 2410.0 * 135.0 / 500_000.0).abs() < 1e-12,
            "{l:?}"
        );
        assert_eq!(l.frames_per_s, 2410.0);
        assert!(l.load_fraction <= LOAD_LIMIT);
        let ls = BusConfig {
            bitrate: 1_000_000.0,
            publish_hz: 400.0,
            lockstep: true,
            points: false,
            ..rt
        };
        assert!((load(&ls).load_fraction - 0.512).abs() < 1e-12);
        let with_points = load(&BusConfig { points: true, ..ls }).load_fraction;
        assert!((with_points - 400.0 * (25.0 * 135.0 + 65.0) / 1e6).abs() < 1e-12);
        assert!(with_points > LOAD_LIMIT, "needs a lower rate or CAN FD");
        let fd = load(&BusConfig {
            points: true,
            fd_data_bitrate: Some(2_000_000.0),
            publish_hz: 100.0,
            lockstep: false,
            bitrate: 500_000.0,
        });
        assert!(fd.load_fraction < 0.5 * l.load_fraction, "{fd:?}");
    }

    #[test]
    fn fd_with_bit_rate_switching_is_lighter() {
        let classic = BusConfig {
            bitrate: 500_000.0,
            fd_data_bitrate: None,
            publish_hz: 200.0,
            lockstep: false,
            points: false,
        };
        let fd = BusConfig {
            fd_data_bitrate: Some(2_000_000.0),
            ..classic
        };
        assert!(load(&fd).load_fraction < 0.6 * load(&classic).load_fraction);
        // Without switching, FD's longer CRC makes an 8-byte frame longer than classic.
        let same = fd_frame_s(8, 500_000.0, 500_000.0);
        assert!(same > 135.0 / 500_000.0);
    }
}
