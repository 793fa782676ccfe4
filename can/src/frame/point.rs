//! `POINT_W1_TREAD` … `POINT_W8_FLANGE`: one contact point of one wheel per frame, 8 bytes,
//! sent by the plant at the publish rate when per-point frames are on. Identifier
//! `0x190 + 2·(n − 1) + p` for wheel n (1–8) and point p (0 tread, 1 flange): bit 0 is the
//! point, bits 1–3 the wheel, so one acceptance filter (0x190, mask 0x7F0) takes all 16.
//!
//! | signal | bits | raw | factor | range | unit |
//! |---|---|---|---|---|---|
//! | `normal_force_n` | 0–11 | u12 | 100 | 0 … 409 500 | N |
//! | `fx_n` | 12–24 | i13 | 40 | −163 840 … 163 800 | N |
//! | `fy_n` | 25–37 | i13 | 40 | −163 840 … 163 800 | N |
//! | `slip_velocity_mps` | 38–47 | u10 | 0.005 | 0 … 5.115 | m/s |
//! | `frictional_power_w` | 48–57 | u10 | 100 | 0 … 102 300 | W |
//! | `slip` | 58 | u1 | 1 | 0/1 | – |
//! | `clipped` | 59 | u1 | 1 | 0/1 | – |
//! | `counter` | 60–63 | u4 | 1 | 0 … 15 | – |
//!
//! Every value is the point's own (`railslip_core::sim::PointOutput`,
//! `docs/contact-accounting.md`): forces on the wheel in the point's contact frame, x along
//! the rolling direction, y along the lateral tangent t = (0, cos γ, σ sin γ) of its
//! contact plane (σ = +1 left wheel, −1 right). A point not in contact sends zeros and
//! `slip` = 0, so a receiver reads "in contact" as `normal_force_n` > 0.
//!
//! Why these ranges:
//! - **Normal force**: the same signal as `CONTACT_Wn`. A flange in hard two-point contact
//!   on a tight curve carries a few times the 130 kN static wheel load at most; 409.5 kN
//!   covers about 3× it, at 100 N (0.08 % of the static load).
//! - **Tangential forces** are bounded by μ·N (Coulomb): μ = 0.4 (dry, clean rail; the
//!   highest value a rig sets in practice) on the 409.5 kN normal range is 164 kN, the
//!   signed 13-bit range at 40 N. 40 N is 0.06 % of a 64 kN tread load and 0.3 % of its
//!   μ·N at μ = 0.3. Beyond the range the value saturates and `clipped` is set.
//! - **Slip velocity** V·√(ξx² + ξy²): a sliding tread at 50 km/h and ξ ≈ 0.01 slips
//!   at 0.14 m/s, and creepages stay below ~0.05 short of a locked or spinning wheel, so
//!   0.05 · 100 km/h = 1.4 m/s; 5.1 m/s leaves room for wheel-slide events. 5 mm/s
//!   resolves a micro-slip of ξ = 4·10⁻⁴ at 50 km/h, below the creepages of curving.
//! - **Frictional power** (the Tγ wear number times V): a flange sliding under 400 kN at
//!   μ = 0.3 and 0.8 m/s dissipates ~100 kW; 102.3 kW at 100 W. 100 W at 50 km/h is
//!   Tγ = 7 N, a fraction of the ~100 N where rail wear turns from mild to severe.
//!
//! `slip`, `clipped` and `counter` sit in the same bits as in `CONTACT_Wn`; `counter` is
//! the tick's count shared with the eight contact frames.

use railslip_core::contact::stick_slip::Adhesion;
use railslip_core::sim::{FLANGE, PointOutput, TREAD};
use railslip_core::wagon::dof::WheelId;

use super::field::{Signal, write_status};
use super::ids::{Message, POINT_ID_BASE, Sender, sid};
use super::{Format, Frame, FrameId};

/// A wheel's contact point, as the per-point frames number them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Point {
    /// The tread point (`railslip_core::sim::TREAD`).
    Tread,
    /// The flange (second) point (`railslip_core::sim::FLANGE`).
    Flange,
}

impl Point {
    /// Both, in identifier order.
    pub const ALL: [Self; 2] = [Self::Tread, Self::Flange];

    /// Its slot in `WheelOutput::points`, and bit 0 of its frames' identifiers.
    pub const fn index(self) -> usize {
        match self {
            Self::Tread => TREAD,
            Self::Flange => FLANGE,
        }
    }
}

/// The signals of every `POINT_Wn_*` message, by name.
#[derive(Debug, Clone, Copy)]
pub struct PointSignals {
    /// The point's normal force, N.
    pub normal_force_n: Signal,
    /// Longitudinal creep force of the point, N.
    pub fx_n: Signal,
    /// Lateral creep force along the point's contact plane, N.
    pub fy_n: Signal,
    /// Slip-velocity magnitude, m/s.
    pub slip_velocity_mps: Signal,
    /// Frictional power, W.
    pub frictional_power_w: Signal,
    /// 1 while the point slides.
    pub slip: Signal,
    /// 1 when a value of this frame saturated.
    pub clipped: Signal,
    /// Rolling publish counter.
    pub counter: Signal,
}

/// The `POINT_Wn_*` layout.
pub const POINT_SIGNALS: PointSignals = PointSignals {
    normal_force_n: Signal {
        name: "normal_force_n",
        start_bit: 0,
        size: 12,
        signed: false,
        factor: 100.0,
        offset: 0.0,
        min: 0.0,
        max: 409_500.0,
        unit: "N",
        values: &[],
        comment: "Normal force of this contact point along its own normal; 0 when the point is not in contact.",
    },
    fx_n: Signal {
        name: "fx_n",
        start_bit: 12,
        size: 13,
        signed: true,
        factor: 40.0,
        offset: 0.0,
        min: -163_840.0,
        max: 163_800.0,
        unit: "N",
        values: &[],
        comment: "Longitudinal creep force of this point on the wheel, +forward.",
    },
    fy_n: Signal {
        name: "fy_n",
        start_bit: 25,
        size: 13,
        signed: true,
        factor: 40.0,
        offset: 0.0,
        min: -163_840.0,
        max: 163_800.0,
        unit: "N",
        values: &[],
        comment: "Lateral creep force of this point on the wheel, along the lateral tangent of its own contact plane (tilted by its contact angle from the track's y axis), +left at a zero contact angle.",
    },
    slip_velocity_mps: Signal {
        name: "slip_velocity_mps",
        start_bit: 38,
        size: 10,
        signed: false,
        factor: 0.005,
        offset: 0.0,
        min: 0.0,
        max: 5.115,
        unit: "m/s",
        values: &[],
        comment: "Slip-velocity magnitude of this point, V times the norm of its longitudinal and lateral creepages.",
    },
    frictional_power_w: Signal {
        name: "frictional_power_w",
        start_bit: 48,
        size: 10,
        signed: false,
        factor: 100.0,
        offset: 0.0,
        min: 0.0,
        max: 102_300.0,
        unit: "W",
        values: &[],
        comment: "Frictional power of this point: the creep forces' and spin moment's work on the slip per second (T-gamma times V).",
    },
    slip: Signal {
        values: &[(0, "stick"), (1, "slip")],
        ..Signal::flag(
            "slip",
            58,
            "1 while this point slides (its friction state; under the wheel saturation rule, the wheel's).",
        )
    },
    clipped: Signal::flag(
        "clipped",
        59,
        "1 when a value of this frame was outside its signal's range and saturated.",
    ),
    counter: Signal::count(
        "counter",
        60,
        4,
        15.0,
        "Rolling publish counter, mod 16, the same as in the contact frames of the tick.",
    ),
};

static SIGNAL_TABLE: [Signal; 8] = [
    POINT_SIGNALS.normal_force_n,
    POINT_SIGNALS.fx_n,
    POINT_SIGNALS.fy_n,
    POINT_SIGNALS.slip_velocity_mps,
    POINT_SIGNALS.frictional_power_w,
    POINT_SIGNALS.slip,
    POINT_SIGNALS.clipped,
    POINT_SIGNALS.counter,
];

/// The identifier of wheel `wheel_index` (0–7), point `point` (0 tread, 1 flange).
pub const fn point_id(wheel_index: usize, point: usize) -> u16 {
    POINT_ID_BASE + 2 * wheel_index as u16 + point as u16
}

const fn message(name: &'static str, wheel_index: usize, point: usize) -> Message {
    Message {
        name,
        id: sid(point_id(wheel_index, point)),
        len: 8,
        sender: Sender::Plant,
        signals: &SIGNAL_TABLE,
        comment: if point == TREAD {
            "Tread contact point of one wheel, in its own contact plane (wheels 1L, 1R, 2L, 2R, ... ; wheelset 1 leads)."
        } else {
            "Flange (second) contact point of one wheel, in its own contact plane (wheels 1L, 1R, 2L, 2R, ... ; wheelset 1 leads)."
        },
    }
}

/// The sixteen point messages in identifier order: wheel 1 tread (index 0), wheel 1
/// flange, wheel 2 tread, …, wheel 8 flange. Index `2·wheel + point`.
pub static POINT: [Message; 16] = [
    message("POINT_W1_TREAD", 0, TREAD),
    message("POINT_W1_FLANGE", 0, FLANGE),
    message("POINT_W2_TREAD", 1, TREAD),
    message("POINT_W2_FLANGE", 1, FLANGE),
    message("POINT_W3_TREAD", 2, TREAD),
    message("POINT_W3_FLANGE", 2, FLANGE),
    message("POINT_W4_TREAD", 3, TREAD),
    message("POINT_W4_FLANGE", 3, FLANGE),
    message("POINT_W5_TREAD", 4, TREAD),
    message("POINT_W5_FLANGE", 4, FLANGE),
    message("POINT_W6_TREAD", 5, TREAD),
    message("POINT_W6_FLANGE", 5, FLANGE),
    message("POINT_W7_TREAD", 6, TREAD),
    message("POINT_W7_FLANGE", 6, FLANGE),
    message("POINT_W8_TREAD", 7, TREAD),
    message("POINT_W8_FLANGE", 7, FLANGE),
];

/// Encodes one point of one wheel with publish counter `counter` (taken mod 16). Returns
/// the frame and whether a value saturated (then `clipped` is set in the frame).
pub fn encode_point(
    wheel: WheelId,
    point: Point,
    p: &PointOutput,
    counter: u8,
    format: Format,
) -> (Frame, bool) {
    let s = &POINT_SIGNALS;
    let mut payload = 0u64;
    let mut clipped = false;
    clipped |= s.normal_force_n.put(&mut payload, p.normal_n);
    clipped |= s.fx_n.put(&mut payload, p.fx_n);
    clipped |= s.fy_n.put(&mut payload, p.fy_n);
    clipped |= s.slip_velocity_mps.put(&mut payload, p.slip_velocity_mps);
    clipped |= s.frictional_power_w.put(&mut payload, p.frictional_power_w);
    let slip = matches!(p.adhesion, Adhesion::Slip);
    write_status(
        &mut payload,
        [&s.slip, &s.clipped, &s.counter],
        (slip, clipped, counter),
    );
    let id = FrameId::Standard(POINT[2 * wheel.index() + point.index()].id);
    (Frame::from_payload(id, format, payload, 8), clipped)
}

#[cfg(test)]
mod tests {
    use super::super::field::payload_of;
    use super::*;

    fn point(n: f64, fx: f64, fy: f64, v: f64, pw: f64, slip: bool) -> PointOutput {
        PointOutput {
            present: true,
            normal_n: n,
            fx_n: fx,
            fy_n: fy,
            slip_velocity_mps: v,
            frictional_power_w: pw,
            adhesion: if slip {
                Adhesion::Slip
            } else {
                Adhesion::Stick
            },
            ..PointOutput::default()
        }
    }

    /// Golden bytes: the layout of the table above, worked by hand.
    /// normal 86 000 N → raw 860 = 0x35C; fx −1 200 N → raw −30 = 0x1FE2 (13 bits);
    /// fy 25 800 N → raw 645; v 0.14 m/s → raw 28; power 3 600 W → raw 36; slip 1; counter 9.
    #[test]
    fn golden_bytes() {
        let p = point(86_000.0, -1_200.0, 25_800.0, 0.14, 3_600.0, true);
        let (f, clipped) = encode_point(WheelId::ALL[1], Point::Flange, &p, 9, Format::Classic);
        assert!(!clipped);
        let expect: u64 =
            0x35C | (0x1FE2 << 12) | (645 << 25) | (28 << 38) | (36 << 48) | (1 << 58) | (9 << 60);
        assert_eq!(f.data(), &expect.to_le_bytes());
        assert_eq!(f.id(), FrameId::Standard(sid(0x193)));
    }

    #[test]
    fn identifiers_follow_wheel_and_point() {
        assert_eq!(point_id(0, TREAD), 0x190);
        assert_eq!(point_id(7, FLANGE), 0x19F);
        for w in WheelId::ALL {
            for pt in Point::ALL {
                let (f, _) = encode_point(w, pt, &PointOutput::default(), 0, Format::Classic);
                let raw = f.id().raw() as u16;
                assert_eq!(raw & 0x7F0, 0x190);
                assert_eq!(usize::from(raw & 1), pt.index());
                assert_eq!(usize::from((raw >> 1) & 7), w.index());
            }
        }
    }

    /// Every value on a signal's grid comes back exactly; any value within half a step.
    #[test]
    fn values_round_trip_within_half_a_step() {
        let s = &POINT_SIGNALS;
        for (lo, hi) in [(1.0, 0.0), (0.0, 1.0), (0.37, 0.63)] {
            let pick = |sig: &Signal| sig.min * lo + sig.max * hi;
            let p = point(
                pick(&s.normal_force_n),
                pick(&s.fx_n),
                pick(&s.fy_n),
                pick(&s.slip_velocity_mps),
                pick(&s.frictional_power_w),
                hi > 0.5,
            );
            let (f, clipped) = encode_point(WheelId::ALL[5], Point::Tread, &p, 15, Format::Classic);
            assert!(!clipped);
            let d = payload_of(f.data());
            for (sig, v) in [
                (&s.normal_force_n, p.normal_n),
                (&s.fx_n, p.fx_n),
                (&s.fy_n, p.fy_n),
                (&s.slip_velocity_mps, p.slip_velocity_mps),
                (&s.frictional_power_w, p.frictional_power_w),
            ] {
                assert!(
                    (sig.get(d) - v).abs() <= 0.5 * sig.factor + 1e-9,
                    "{}: {v} → {}",
                    sig.name,
                    sig.get(d)
                );
            }
            assert_eq!(s.slip.get(d), if hi > 0.5 { 1.0 } else { 0.0 });
            assert_eq!(s.counter.get(d), 15.0);
            assert_eq!(s.clipped.get(d), 0.0);
        }
    }

    #[test]
    fn out_of_range_values_saturate_and_flag() {
        let s = &POINT_SIGNALS;
        for bad in [
            point(5e5, 0.0, 0.0, 0.0, 0.0, false),
            point(0.0, -2e5, 0.0, 0.0, 0.0, false),
            point(0.0, 0.0, 2e5, 0.0, 0.0, false),
            point(0.0, 0.0, 0.0, 6.0, 0.0, false),
            point(0.0, 0.0, 0.0, 0.0, 2e5, false),
            point(0.0, 0.0, 0.0, f64::NAN, 0.0, false),
        ] {
            let (f, clipped) =
                encode_point(WheelId::ALL[0], Point::Flange, &bad, 3, Format::Classic);
            assert!(clipped, "{bad:?}");
            assert_eq!(s.clipped.get(payload_of(f.data())), 1.0);
        }
        let p = point(5e5, -2e5, 2e5, 6.0, 2e5, true);
        let (f, _) = encode_point(WheelId::ALL[0], Point::Flange, &p, 16, Format::Classic);
        let d = payload_of(f.data());
        assert_eq!(s.normal_force_n.get(d), 409_500.0);
        assert_eq!(s.fx_n.get(d), -163_840.0);
        assert_eq!(s.fy_n.get(d), 163_800.0);
        assert!((s.slip_velocity_mps.get(d) - 5.115).abs() < 1e-12);
        assert_eq!(s.frictional_power_w.get(d), 102_300.0);
        assert_eq!(s.counter.get(d), 0.0, "the counter wraps mod 16 by design");
    }

    #[test]
    fn a_point_out_of_contact_sends_zeros() {
        let (f, clipped) = encode_point(
            WheelId::ALL[3],
            Point::Flange,
            &PointOutput::default(),
            0,
            Format::Classic,
        );
        assert!(!clipped);
        assert_eq!(f.data(), &[0; 8]);
    }
}
