//! `CONTACT_W1` … `CONTACT_W8`: one wheel's contact forces per frame, 8 bytes, sent by the
//! plant at the publish rate. Each point's own forces are in the `POINT_Wn_*` frames
//! ([`super::point`]); this frame is the wheel's, defined in `docs/contact-accounting.md`:
//! the tread and flange points' tangential forces are resolved into the track frame of the
//! wheelset (x forward, y left, z up) before they are summed.
//!
//! | signal | bits | raw | factor | range | unit |
//! |---|---|---|---|---|---|
//! | `normal_force_n` | 0–11 | u12 | 100 | 0 … 409 500 | N |
//! | `fx_n` | 12–24 | i13 | 20 | −81 920 … 81 900 | N |
//! | `fy_n` | 25–37 | i13 | 20 | −81 920 … 81 900 | N |
//! | `creep_force_factor` | 38–47 | u10 | 0.001 | 0 … 1.023 | – |
//! | `saturation_value` | 48–57 | u10 | 0.001 | 0 … 1.023 | – |
//! | `slip` | 58 | u1 | 1 | 0/1 | – |
//! | `clipped` | 59 | u1 | 1 | 0/1 | – |
//! | `counter` | 60–63 | u4 | 1 | 0 … 15 | – |
//!
//! Why these ranges: the loaded wagon's static wheel load is about 130 kN, and dynamic loads
//! stay well inside three times that, so 0.4 MN at 100 N resolution (0.08 % of the static
//! load) covers them. The creep forces are bounded by μ·N; μ = 0.3 on 270 kN is 81 kN, the
//! signed 13-bit range at 20 N. The creep force factor and saturation value are the paper's
//! dimensionless plots, which stay below 1 with a 0.001 grid. `counter` is a rolling count
//! of publish ticks (mod 16), the same in all eight frames of one tick, so a receiver sees a
//! lost frame; `clipped` says a value in this frame hit its range limit.
//!
//! Protocol 2 keeps protocol 1's layout bit for bit and adds the point frames. What changed
//! is the meaning on a two-point wheel: protocol 1 added the tread's and flange's lateral
//! forces as numbers across their contact planes and sent the tread's slip state; protocol
//! 2 sends the track-frame resultant and the wheel's state. On a one-point wheel the
//! values differ only by the tread's contact angle of a few mrad (cos γ > 0.9999).

use railslip_core::contact::stick_slip::Adhesion;
use railslip_core::sim::WheelOutput;
use railslip_core::wagon::dof::WheelId;

use super::field::{Signal, write_status};
use super::ids::{CONTACT_ID_BASE, Message, Sender, sid};
use super::{Format, Frame, FrameId};

/// The signals of every `CONTACT_Wn` message, by name.
#[derive(Debug, Clone, Copy)]
pub struct ContactSignals {
    /// N_tread + N_flange, N.
    pub normal_force_n: Signal,
    /// Longitudinal (x) component of the tangential resultant, track frame, N.
    pub fx_n: Signal,
    /// Lateral (y, +left) component of the tangential resultant, track frame, N.
    pub fy_n: Signal,
    /// |tangential resultant (3-D, track frame)| / static wheel load, dimensionless.
    pub creep_force_factor: Signal,
    /// μs·(N_tread + N_flange) / static wheel load, dimensionless.
    pub saturation_value: Signal,
    /// 1 while the wheel slips (see [`WheelOutput::adhesion`]).
    pub slip: Signal,
    /// 1 when a value of this frame saturated.
    pub clipped: Signal,
    /// Rolling publish counter.
    pub counter: Signal,
}

/// The `CONTACT_Wn` layout.
pub const CONTACT_SIGNALS: ContactSignals = ContactSignals {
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
        comment: "Sum of the tread and flange points' normal forces on the wheel (the paper's N_c).",
    },
    fx_n: Signal {
        name: "fx_n",
        start_bit: 12,
        size: 13,
        signed: true,
        factor: 20.0,
        offset: 0.0,
        min: -81_920.0,
        max: 81_900.0,
        unit: "N",
        values: &[],
        comment: "Longitudinal (x) component of the wheel's tangential (creep) resultant, track frame of the wheelset, +forward.",
    },
    fy_n: Signal {
        name: "fy_n",
        start_bit: 25,
        size: 13,
        signed: true,
        factor: 20.0,
        offset: 0.0,
        min: -81_920.0,
        max: 81_900.0,
        unit: "N",
        values: &[],
        comment: "Lateral (y) component of the wheel's tangential (creep) resultant, track frame of the wheelset, +left; each point's force is resolved into the track frame before the sum.",
    },
    creep_force_factor: Signal {
        name: "creep_force_factor",
        start_bit: 38,
        size: 10,
        signed: false,
        factor: 0.001,
        offset: 0.0,
        min: 0.0,
        max: 1.023,
        unit: "",
        values: &[],
        comment: "Creep force factor: magnitude of the wheel's tangential resultant (all three track-frame components) over the static wheel load (dimensionless).",
    },
    saturation_value: Signal {
        name: "saturation_value",
        start_bit: 48,
        size: 10,
        signed: false,
        factor: 0.001,
        offset: 0.0,
        min: 0.0,
        max: 1.023,
        unit: "",
        values: &[],
        comment: "Saturation value: mu_s times the sum of the points' normal forces over the static wheel load (dimensionless).",
    },
    slip: Signal {
        values: &[(0, "stick"), (1, "slip")],
        ..Signal::flag(
            "slip",
            58,
            "1 while the wheel slips: any loaded point slides (saturation rule point), or the equivalent single contact does (rule wheel).",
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
        "Rolling publish counter, mod 16, the same in the eight contact frames of a tick.",
    ),
};

static SIGNAL_TABLE: [Signal; 8] = [
    CONTACT_SIGNALS.normal_force_n,
    CONTACT_SIGNALS.fx_n,
    CONTACT_SIGNALS.fy_n,
    CONTACT_SIGNALS.creep_force_factor,
    CONTACT_SIGNALS.saturation_value,
    CONTACT_SIGNALS.slip,
    CONTACT_SIGNALS.clipped,
    CONTACT_SIGNALS.counter,
];

const fn contact(name: &'static str, wheel: u16) -> Message {
    Message {
        name,
        id: sid(CONTACT_ID_BASE + wheel),
        len: 8,
        sender: Sender::Plant,
        signals: &SIGNAL_TABLE,
        comment: "Contact forces of one wheel (1L, 1R, 2L, 2R, ... ; wheelset 1 leads).",
    }
}

/// The eight contact messages, wheel 1 (index 0) to wheel 8.
pub static CONTACT: [Message; 8] = [
    contact("CONTACT_W1", 1),
    contact("CONTACT_W2", 2),
    contact("CONTACT_W3", 3),
    contact("CONTACT_W4", 4),
    contact("CONTACT_W5", 5),
    contact("CONTACT_W6", 6),
    contact("CONTACT_W7", 7),
    contact("CONTACT_W8", 8),
];

/// Encodes one wheel's output with publish counter `counter` (taken mod 16). Returns the
/// frame and whether a value saturated (then `clipped` is set in the frame).
pub fn encode_contact(
    wheel: WheelId,
    w: &WheelOutput,
    counter: u8,
    format: Format,
) -> (Frame, bool) {
    let s = &CONTACT_SIGNALS;
    let mut p = 0u64;
    let mut clipped = false;
    clipped |= s.normal_force_n.put(&mut p, w.normal_n);
    clipped |= s.fx_n.put(&mut p, w.fx_n);
    clipped |= s.fy_n.put(&mut p, w.fy_n);
    clipped |= s.creep_force_factor.put(&mut p, w.creep_force_factor);
    clipped |= s.saturation_value.put(&mut p, w.saturation_value);
    let slip = matches!(w.adhesion, Adhesion::Slip);
    write_status(
        &mut p,
        [&s.slip, &s.clipped, &s.counter],
        (slip, clipped, counter),
    );
    let id = FrameId::Standard(CONTACT[wheel.index()].id);
    (Frame::from_payload(id, format, p, 8), clipped)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wheel(normal_n: f64, fx_n: f64, fy_n: f64, cff: f64, sat: f64, slip: bool) -> WheelOutput {
        WheelOutput {
            normal_n,
            fx_n,
            fy_n,
            creep_force_factor: cff,
            saturation_value: sat,
            adhesion: if slip {
                Adhesion::Slip
            } else {
                Adhesion::Stick
            },
            ..WheelOutput::default()
        }
    }

    /// Golden bytes: the layout of the table above, worked by hand.
    /// normal 130 000 N → raw 1300 = 0x514; fx −2 000 N → raw −100 = 0x1F9C (13 bits);
    /// fy 1 000 N → raw 50; cff 0.25 → 250; sat 0.3 → 300; slip 1; counter 5.
    #[test]
    fn golden_bytes() {
        let w = wheel(130_000.0, -2_000.0, 1_000.0, 0.25, 0.3, true);
        let (f, clipped) = encode_contact(WheelId::ALL[2], &w, 5, Format::Classic);
        assert!(!clipped);
        let expect: u64 =
            0x514 | (0x1F9C << 12) | (50 << 25) | (250 << 38) | (300 << 48) | (1 << 58) | (5 << 60);
        assert_eq!(f.data(), &expect.to_le_bytes());
        assert_eq!(f.id(), FrameId::Standard(sid(0x183)));
    }

    #[test]
    fn every_signal_round_trips_at_its_limits() {
        let s = &CONTACT_SIGNALS;
        for (lo, hi) in [(0.0, 1.0), (1.0, 0.0)] {
            let pick = |sig: &Signal| sig.min * lo + sig.max * hi;
            let w = wheel(
                pick(&s.normal_force_n),
                pick(&s.fx_n),
                pick(&s.fy_n),
                pick(&s.creep_force_factor),
                pick(&s.saturation_value),
                hi == 1.0,
            );
            let (f, clipped) = encode_contact(WheelId::ALL[0], &w, 15, Format::Classic);
            assert!(!clipped);
            let p = super::super::field::payload_of(f.data());
            assert_eq!(s.normal_force_n.get(p), w.normal_n);
            assert_eq!(s.fx_n.get(p), w.fx_n);
            assert_eq!(s.fy_n.get(p), w.fy_n);
            assert!((s.creep_force_factor.get(p) - w.creep_force_factor).abs() < 1e-12);
            assert!((s.saturation_value.get(p) - w.saturation_value).abs() < 1e-12);
            assert_eq!(s.slip.get(p), hi);
            assert_eq!(s.counter.get(p), 15.0);
            assert_eq!(s.clipped.get(p), 0.0);
        }
    }

    #[test]
    fn out_of_range_values_saturate_and_flag() {
        let s = &CONTACT_SIGNALS;
        let w = wheel(1e6, -1e6, 1e6, 2.0, -0.1, false);
        let (f, clipped) = encode_contact(WheelId::ALL[7], &w, 16, Format::Classic);
        assert!(clipped);
        let p = super::super::field::payload_of(f.data());
        assert_eq!(s.normal_force_n.get(p), 409_500.0);
        assert_eq!(s.fx_n.get(p), -81_920.0);
        assert_eq!(s.fy_n.get(p), 81_900.0);
        assert!((s.creep_force_factor.get(p) - 1.023).abs() < 1e-12);
        assert_eq!(s.saturation_value.get(p), 0.0);
        assert_eq!(s.clipped.get(p), 1.0);
        assert_eq!(s.counter.get(p), 0.0, "the counter wraps mod 16 by design");
    }
}
