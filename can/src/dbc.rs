//! The DBC text of the railslip protocol (`std`), written from the same message tables the
//! codec uses. `railslip dbc` prints it; the file `can/railslip.dbc` is this text, committed,
//! and a test keeps the two identical. A second test (in `tests/`) parses it with the
//! `can-dbc` crate and checks every message and signal against the codec.
//!
//! Syntax as cantools and can-dbc read it: `SG_ name : start|size@1± (factor,offset)
//! [min|max] "unit" receiver`, `@1` little-endian (Intel), `+` unsigned, `-` signed.

use std::fmt::Write;

use crate::frame::{MESSAGES, Message, Sender, Signal};

/// The protocol version written into the DBC's `VERSION` line. Bump it with any change to
/// an identifier, a layout, a scaling or a signal's meaning. 2: the per-point frames
/// `POINT_Wn_TREAD`/`_FLANGE` (0x190–0x19F), and the `CONTACT_Wn` signals defined as the
/// wheel's track-frame resultant (same layout as 1).
pub const PROTOCOL_VERSION: u32 = 2;

/// The DBC file.
pub fn text() -> String {
    let mut s = String::new();
    header(&mut s);
    for m in MESSAGES {
        message(&mut s, m);
    }
    s.push('\n');
    comments(&mut s);
    value_tables(&mut s);
    s
}

fn header(s: &mut String) {
    let _ = writeln!(s, "VERSION \"railslip protocol {PROTOCOL_VERSION}\"");
    s.push_str("\nNS_ :\n\tNS_DESC_\n\tCM_\n\tBA_DEF_\n\tBA_\n\tVAL_\n\tBA_DEF_DEF_\n\n");
    s.push_str("BS_:\n\n");
    let _ = writeln!(s, "BU_: {} {}", Sender::Plant.node(), Sender::Rig.node());
}

fn receiver(m: &Message) -> &'static str {
    match m.sender {
        Sender::Plant => Sender::Rig.node(),
        Sender::Rig => Sender::Plant.node(),
    }
}

fn message(s: &mut String, m: &Message) {
    let _ = writeln!(
        s,
        "\nBO_ {} {}: {} {}",
        m.id.get(),
        m.name,
        m.len,
        m.sender.node()
    );
    for sig in m.signals {
        let _ = writeln!(
            s,
            " SG_ {} : {}|{}@1{} ({},{}) [{}|{}] \"{}\" {}",
            sig.name,
            sig.start_bit,
            sig.size,
            if sig.signed { '-' } else { '+' },
            sig.factor,
            sig.offset,
            sig.min,
            sig.max,
            sig.unit,
            receiver(m)
        );
    }
}

fn comments(s: &mut String) {
    let _ = writeln!(
        s,
        "CM_ \"railslip wagon-track plant: contact forces out (per wheel, and per contact point), friction, speed and control in. Classic CAN, 11-bit ids, little-endian fixed point; physical = raw * factor + offset; out-of-range values saturate and set clipped.\";"
    );
    let _ = writeln!(
        s,
        "CM_ BU_ {} \"The railslip HIL plant (railslip hil).\";",
        Sender::Plant.node()
    );
    let _ = writeln!(
        s,
        "CM_ BU_ {} \"The test rig, or its stand-in (railslip rig).\";",
        Sender::Rig.node()
    );
    for m in MESSAGES {
        let _ = writeln!(s, "CM_ BO_ {} \"{}\";", m.id.get(), m.comment);
        for sig in m.signals {
            let _ = writeln!(
                s,
                "CM_ SG_ {} {} \"{}\";",
                m.id.get(),
                sig.name,
                sig.comment
            );
        }
    }
}

fn value_tables(s: &mut String) {
    for m in MESSAGES {
        for sig in m.signals.iter().filter(|x| !x.values.is_empty()) {
            value_table(s, m, sig);
        }
    }
}

fn value_table(s: &mut String, m: &Message, sig: &Signal) {
    let _ = write!(s, "VAL_ {} {}", m.id.get(), sig.name);
    for (raw, name) in sig.values {
        let _ = write!(s, " {raw} \"{name}\"");
    }
    s.push_str(" ;\n");
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The committed file is what `railslip dbc` prints. If this fails after a deliberate
    /// protocol change: `cargo run -p railslip -- dbc > can/railslip.dbc`, and bump
    /// [`PROTOCOL_VERSION`].
    #[test]
    fn committed_dbc_is_current() {
        let committed = include_str!("../railslip.dbc");
        assert!(
            committed == text(),
            "can/railslip.dbc differs from the codec tables: regenerate it with `railslip dbc`"
        );
    }

    #[test]
    fn names_every_required_message() {
        let t = text();
        for name in [
            "CONTACT_W1",
            "CONTACT_W8",
            "POINT_W1_TREAD",
            "POINT_W8_FLANGE",
            "STATUS",
            "CMD_FRICTION",
            "CMD_CONTROL",
            "SYNC",
        ] {
            assert!(t.contains(&format!(" {name}: ")), "{name}");
        }
        assert!(t.contains(" SG_ normal_force_n : 0|12@1+ (100,0) [0|409500] \"N\" RIG"));
        assert!(t.contains(" SG_ fx_n : 12|13@1- (20,0) [-81920|81900] \"N\" RIG"));
        assert!(t.contains(" SG_ fx_n : 12|13@1- (40,0) [-163840|163800] \"N\" RIG"));
        assert!(t.contains(" SG_ slip_velocity_mps : 38|10@1+ (0.005,0) [0|5.115] \"m/s\" RIG"));
        assert!(t.starts_with("VERSION \"railslip protocol 2\""));
    }
}
