//! The committed DBC (`can/railslip.dbc`) against the codec, with an independent parser
//! (`can-dbc`) and an independent bit extractor (below): every message's id, length and
//! sender, every signal's start bit, size, byte order, sign, scale, offset, range and unit,
//! and the value tables. Then the codec's frames, decoded by the DBC's description alone,
//! give back the values that went in.

use can_dbc::{ByteOrder, Dbc, MessageId, NumericValue, ValueType};
use railslip_can::frame::{
    CONTACT, Control, LastError, MESSAGES, SimState, Status, encode_control, encode_friction,
    encode_speed, encode_sync,
};
use railslip_can::{Format, Frame, encode};
use railslip_core::contact::stick_slip::Adhesion;
use railslip_core::sim::StepOutput;

fn dbc() -> Dbc {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../can/railslip.dbc");
    let text = std::fs::read_to_string(path).expect("can/railslip.dbc");
    Dbc::try_from(text.as_str()).expect("can-dbc parses the committed DBC")
}

fn number(v: NumericValue) -> f64 {
    match v {
        NumericValue::Uint(u) => u as f64,
        NumericValue::Int(i) => i as f64,
        NumericValue::Double(d) => d,
    }
}

#[test]
fn committed_dbc_equals_railslip_dbc_output() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../can/railslip.dbc");
    let committed = std::fs::read_to_string(path).expect("dbc");
    assert_eq!(committed, railslip_can::dbc::text());
}

#[test]
fn every_message_and_signal_agrees_with_the_codec() {
    let d = dbc();
    assert_eq!(d.messages.len(), MESSAGES.len());
    for m in MESSAGES {
        let dm = d
            .messages
            .iter()
            .find(|x| x.name == m.name)
            .unwrap_or_else(|| panic!("{} missing from the DBC", m.name));
        assert_eq!(dm.id, MessageId::Standard(m.id.get()), "{}", m.name);
        assert_eq!(dm.size, u64::from(m.len), "{}", m.name);
        assert_eq!(
            dm.transmitter.as_deref(),
            Some(m.sender.node()),
            "{}",
            m.name
        );
        assert_eq!(dm.signals.len(), m.signals.len(), "{}", m.name);
        for s in m.signals {
            let ds = dm
                .signals
                .iter()
                .find(|x| x.name == s.name)
                .unwrap_or_else(|| panic!("{}.{} missing", m.name, s.name));
            let what = format!("{}.{}", m.name, s.name);
            assert_eq!(ds.start_bit, u64::from(s.start_bit), "{what}");
            assert_eq!(ds.size, u64::from(s.size), "{what}");
            assert_eq!(ds.byte_order, ByteOrder::LittleEndian, "{what}");
            let vt = if s.signed {
                ValueType::Signed
            } else {
                ValueType::Unsigned
            };
            assert_eq!(ds.value_type, vt, "{what}");
            assert_eq!(ds.factor, s.factor, "{what}");
            assert_eq!(ds.offset, s.offset, "{what}");
            assert_eq!(number(ds.min), s.min, "{what}");
            assert_eq!(number(ds.max), s.max, "{what}");
            assert_eq!(ds.unit, s.unit, "{what}");
            let vals = d
                .value_descriptions_for_signal(dm.id, s.name)
                .map(<[_]>::to_vec)
                .unwrap_or_default();
            let expect: Vec<(i64, String)> = s
                .values
                .iter()
                .map(|(r, n)| (*r, (*n).to_string()))
                .collect();
            let got: Vec<(i64, String)> = vals.into_iter().map(|v| (v.id, v.description)).collect();
            assert_eq!(got, expect, "{what} value table");
        }
    }
}

#[test]
fn the_required_messages_are_named_in_upper_case() {
    let d = dbc();
    let names: Vec<&str> = d.messages.iter().map(|m| m.name.as_str()).collect();
    for n in ["STATUS", "CMD_FRICTION", "CMD_CONTROL", "SYNC"] {
        assert!(names.contains(&n), "{n}");
    }
    for w in 1..=8 {
        assert!(names.contains(&format!("CONTACT_W{w}").as_str()));
    }
    let contact = &d
        .messages
        .iter()
        .find(|m| m.name == "CONTACT_W1")
        .expect("W1")
        .signals;
    for s in [
        "normal_force_n",
        "fx_n",
        "fy_n",
        "creep_force_factor",
        "saturation_value",
        "slip",
        "counter",
    ] {
        assert!(contact.iter().any(|x| x.name == s), "{s}");
    }
    let status = &d
        .messages
        .iter()
        .find(|m| m.name == "STATUS")
        .expect("STATUS")
        .signals;
    for s in ["step", "overruns", "bad_frames", "fault", "sim_state"] {
        assert!(status.iter().any(|x| x.name == s), "{s}");
    }
    let fr = &d
        .messages
        .iter()
        .find(|m| m.name == "CMD_FRICTION")
        .expect("CMD")
        .signals;
    assert!(fr.iter().any(|x| x.name == "mu_s") && fr.iter().any(|x| x.name == "mu_k"));
}

/// Reads a signal from a frame using only the DBC's description (Intel byte order).
fn dbc_value(sig: &can_dbc::Signal, data: &[u8]) -> f64 {
    let mut bits: u64 = 0;
    for i in 0..sig.size {
        let pos = sig.start_bit + i;
        let bit = (data[(pos / 8) as usize] >> (pos % 8)) & 1;
        bits |= u64::from(bit) << i;
    }
    let raw = if sig.value_type == ValueType::Signed && bits >> (sig.size - 1) & 1 == 1 {
        bits as i64 - (1i64 << sig.size)
    } else {
        bits as i64
    };
    raw as f64 * sig.factor + sig.offset
}

fn decode_by_dbc(d: &Dbc, frame: &Frame) -> Vec<(String, f64)> {
    let m = d
        .messages
        .iter()
        .find(|m| m.id == MessageId::Standard(frame.id().raw() as u16))
        .expect("message in DBC");
    assert_eq!(m.size as usize, frame.len(), "{}", m.name);
    m.signals
        .iter()
        .map(|s| (s.name.clone(), dbc_value(s, frame.data())))
        .collect()
}

fn get(v: &[(String, f64)], name: &str) -> f64 {
    v.iter()
        .find(|(n, _)| n == name)
        .map(|(_, x)| *x)
        .expect(name)
}

/// Values on the signals' grids, at both ends of every range and in between, encoded by
/// the codec and read back through the DBC alone.
#[test]
fn codec_frames_read_back_through_the_dbc() {
    let d = dbc();
    let cases = [
        (0.0, -81_920.0, 81_900.0, 0.0, 1.023, true),
        (409_500.0, 81_900.0, -81_920.0, 1.023, 0.0, false),
        (131_300.0, -2_340.0, 15_020.0, 0.287, 0.301, true),
    ];
    for (k, (normal, fx, fy, cff, sat, slip)) in cases.into_iter().enumerate() {
        let mut out = StepOutput::default();
        for w in &mut out.wheels {
            w.normal_n = normal;
            w.fx_n = fx;
            w.fy_n = fy;
            w.creep_force_factor = cff;
            w.saturation_value = sat;
            w.adhesion = if slip {
                Adhesion::Slip
            } else {
                Adhesion::Stick
            };
        }
        let mut frames = railslip_can::heapless::Vec::<Frame, 9>::new();
        encode(&out, k as u8 + 13, Format::Classic, &mut frames).expect("encode");
        for (i, f) in frames.iter().enumerate() {
            assert_eq!(f.id().raw(), u32::from(CONTACT[i].id.get()));
            let v = decode_by_dbc(&d, f);
            assert_eq!(get(&v, "normal_force_n"), normal);
            assert_eq!(get(&v, "fx_n"), fx);
            assert_eq!(get(&v, "fy_n"), fy);
            assert!((get(&v, "creep_force_factor") - cff).abs() < 1e-12);
            assert!((get(&v, "saturation_value") - sat).abs() < 1e-12);
            assert_eq!(get(&v, "slip"), f64::from(u8::from(slip)));
            assert_eq!(get(&v, "clipped"), 0.0);
            assert_eq!(get(&v, "counter"), ((k + 13) % 16) as f64);
        }
    }
    let s = Status {
        step: 4_000_000_000,
        overruns: 12,
        bad_frames: 200,
        last_error: LastError::OutOfRange,
        fault: true,
        state: SimState::Faulted,
        heartbeat: false,
    };
    let v = decode_by_dbc(&d, &s.encode(Format::Classic));
    assert_eq!(get(&v, "step"), 4e9);
    assert_eq!(get(&v, "overruns"), 12.0);
    assert_eq!(get(&v, "bad_frames"), 200.0);
    assert_eq!(get(&v, "last_error"), 3.0);
    assert_eq!(get(&v, "fault"), 1.0);
    assert_eq!(get(&v, "sim_state"), 3.0);
    assert_eq!(get(&v, "heartbeat"), 0.0);
    let v = decode_by_dbc(&d, &encode_friction(0.25, 0.2, Format::Classic));
    assert!((get(&v, "mu_s") - 0.25).abs() < 1e-12 && (get(&v, "mu_k") - 0.2).abs() < 1e-12);
    let v = decode_by_dbc(&d, &encode_speed(72.5, Format::Classic));
    assert!((get(&v, "speed_kmh") - 72.5).abs() < 1e-9);
    assert_eq!(
        get(
            &decode_by_dbc(&d, &encode_control(Control::Restore, Format::Classic)),
            "action"
        ),
        4.0
    );
    assert_eq!(
        get(
            &decode_by_dbc(&d, &encode_sync(200, Format::Classic)),
            "sequence"
        ),
        200.0
    );
}

/// The JSON lines `--record` writes are exactly the DBC decoder's values.
#[test]
fn record_lines_are_what_a_dbc_decoder_reads() {
    let d = dbc();
    let mut out = StepOutput::default();
    out.wheels[2].normal_n = 98_765.0;
    out.wheels[2].fx_n = -1234.0;
    out.wheels[2].creep_force_factor = 0.1234;
    let mut frames = railslip_can::heapless::Vec::<Frame, 9>::new();
    encode(&out, 7, Format::Classic, &mut frames).expect("encode");
    for f in &frames {
        let line = railslip::hil::record::line(1.0, f).expect("line");
        let json: serde_json::Value = serde_json::from_str(&line).expect("json");
        for (name, value) in decode_by_dbc(&d, f) {
            let got = json["signals"][&name].as_f64().expect(&name);
            assert_eq!(got, value, "{name} in {line}");
        }
    }
}
