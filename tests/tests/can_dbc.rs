//! The committed DBC (`can/railslip.dbc`) against the codec, with an independent parser
//! (`can-dbc`) and an independent bit extractor (below): every message's id, length and
//! sender, every signal's start bit, size, byte order, sign, scale, offset, range and unit,
//! and the value tables. Then the codec's frames, decoded by the DBC's description alone,
//! give back the values that went in, a real step's point frames give back its
//! `PointOutput`, and cantools (a second DBC reader) agrees.

use can_dbc::{ByteOrder, Dbc, MessageId, NumericValue, ValueType};
use railslip_can::frame::{
    CONTACT, Control, LastError, MESSAGES, POINT, POINT_SIGNALS, SimState, Status, encode_control,
    encode_friction, encode_speed, encode_sync,
};
use railslip_can::{Format, Frame, POINT_FRAMES_PER_TICK, encode, encode_points};
use railslip_core::contact::stick_slip::Adhesion;
use railslip_core::sim::{FLANGE, StepOutput, TREAD};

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
        for p in ["TREAD", "FLANGE"] {
            assert!(
                names.contains(&format!("POINT_W{w}_{p}").as_str()),
                "{w} {p}"
            );
        }
    }
    assert!(
        d.version.0.contains("railslip protocol 2"),
        "{:?}",
        d.version
    );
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
        let line = railslip::io::frame_log::line(1.0, f).expect("line");
        let json: serde_json::Value = serde_json::from_str(&line).expect("json");
        for (name, value) in decode_by_dbc(&d, f) {
            let got = json["signals"][&name].as_f64().expect(&name);
            assert_eq!(got, value, "{name} in {line}");
        }
    }
}

/// Point frames read back through the DBC alone: both ends of every range and a value in
/// between, on every wheel and point, with the tick's counter.
#[test]
fn point_frames_read_back_through_the_dbc() {
    let d = dbc();
    let s = &POINT_SIGNALS;
    for (k, (lo, hi)) in [(1.0, 0.0), (0.0, 1.0), (0.25, 0.75)]
        .into_iter()
        .enumerate()
    {
        let pick = |sig: &railslip_can::frame::Signal| {
            let v = sig.min * lo + sig.max * hi;
            sig.physical(sig.to_raw(v).0)
        };
        let mut out = StepOutput::default();
        for w in &mut out.wheels {
            for p in &mut w.points {
                p.present = true;
                p.normal_n = pick(&s.normal_force_n);
                p.fx_n = pick(&s.fx_n);
                p.fy_n = pick(&s.fy_n);
                p.slip_velocity_mps = pick(&s.slip_velocity_mps);
                p.frictional_power_w = pick(&s.frictional_power_w);
                p.adhesion = if hi > 0.5 {
                    Adhesion::Slip
                } else {
                    Adhesion::Stick
                };
            }
        }
        let mut frames = railslip_can::heapless::Vec::<Frame, POINT_FRAMES_PER_TICK>::new();
        let done = encode_points(&out, k as u8 + 14, Format::Classic, &mut frames).expect("encode");
        assert_eq!(done.clipped, 0);
        for (i, f) in frames.iter().enumerate() {
            assert_eq!(f.id().raw(), u32::from(POINT[i].id.get()));
            let p = &out.wheels[i / 2].points[i % 2];
            let v = decode_by_dbc(&d, f);
            assert_eq!(get(&v, "normal_force_n"), p.normal_n);
            assert_eq!(get(&v, "fx_n"), p.fx_n);
            assert_eq!(get(&v, "fy_n"), p.fy_n);
            assert!((get(&v, "slip_velocity_mps") - p.slip_velocity_mps).abs() < 1e-12);
            assert_eq!(get(&v, "frictional_power_w"), p.frictional_power_w);
            assert_eq!(get(&v, "slip"), if hi > 0.5 { 1.0 } else { 0.0 });
            assert_eq!(get(&v, "clipped"), 0.0);
            assert_eq!(get(&v, "counter"), ((k + 14) % 16) as f64);
        }
    }
}

/// The paper-240m plant (the HIL's 32-mode size) run into the arc until the leading
/// high-rail wheel (wheel 2, 1R) is in two-point contact: every point frame of that step,
/// read through the DBC, equals the step's `PointOutput` within half a resolution step,
/// and the slip flag is the point's adhesion state.
#[test]
fn point_frames_carry_a_real_step_within_resolution() {
    let d = dbc();
    let mut s = railslip::scenario::Scenario::resolve("paper-240m").expect("scenario");
    s.spec.modes = 32;
    s.params.step_s = 1e-4;
    let end_m = s.params.curve.total_length_m();
    let mut plant = s.build().expect("plant");
    let high_leading = 1; // wheel 1R: the curve turns left
    let out = loop {
        let o = *plant.step().expect("step");
        if o.wheels[high_leading].points[FLANGE].normal_n > 1_000.0 {
            break o;
        }
        assert!(o.distance_m < end_m, "no flange contact on wheel 1R");
    };
    let mut frames = railslip_can::heapless::Vec::<Frame, POINT_FRAMES_PER_TICK>::new();
    let done = encode_points(&out, 0, Format::Classic, &mut frames).expect("encode");
    assert_eq!(done.clipped, 0, "a real step stays inside the ranges");
    let sig = &POINT_SIGNALS;
    for (i, f) in frames.iter().enumerate() {
        let p = &out.wheels[i / 2].points[i % 2];
        let v = decode_by_dbc(&d, f);
        for (name, value, factor) in [
            ("normal_force_n", p.normal_n, sig.normal_force_n.factor),
            ("fx_n", p.fx_n, sig.fx_n.factor),
            ("fy_n", p.fy_n, sig.fy_n.factor),
            (
                "slip_velocity_mps",
                p.slip_velocity_mps,
                sig.slip_velocity_mps.factor,
            ),
            (
                "frictional_power_w",
                p.frictional_power_w,
                sig.frictional_power_w.factor,
            ),
        ] {
            let got = get(&v, name);
            assert!(
                (got - value).abs() <= 0.5 * factor * (1.0 + 1e-9),
                "{}: {name} = {got}, step {value}",
                POINT[i].name
            );
        }
        let slip = matches!(p.adhesion, Adhesion::Slip);
        assert_eq!(
            get(&v, "slip"),
            f64::from(u8::from(slip)),
            "{}",
            POINT[i].name
        );
    }
    let flange = decode_by_dbc(&d, &frames[2 * high_leading + FLANGE]);
    assert!(get(&flange, "normal_force_n") > 0.0);
}

/// cantools, a second DBC implementation, reads the committed DBC and decodes every kind
/// of frame to the values the `--record` lines hold (`scripts/cantools-check`). Skips with
/// a message where python3 has no cantools (`scripts/setup test` installs it).
#[test]
fn cantools_decodes_every_frame_as_the_codec_wrote_it() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let has_cantools = std::process::Command::new("python3")
        .args(["-c", "import cantools"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_cantools {
        eprintln!("SKIPPED: python3 with cantools is not installed (scripts/setup test)");
        return;
    }
    let mut out = StepOutput::default();
    for (i, w) in out.wheels.iter_mut().enumerate() {
        w.normal_n = 120_000.0 + 1_000.0 * i as f64;
        w.fx_n = -2_340.0;
        w.fy_n = 15_020.0 - 4_000.0 * i as f64;
        w.creep_force_factor = 0.287;
        w.saturation_value = 0.301;
        w.points[TREAD].normal_n = 64_000.0;
        w.points[TREAD].fy_n = -19_000.0;
        w.points[TREAD].slip_velocity_mps = 0.14;
        w.points[TREAD].frictional_power_w = 2_900.0;
        w.points[TREAD].adhesion = Adhesion::Slip;
        w.points[FLANGE].normal_n = 86_000.0 * (i % 2) as f64;
        w.points[FLANGE].fx_n = -163_840.0;
        w.points[FLANGE].frictional_power_w = 102_300.0;
    }
    let mut frames = railslip_can::heapless::Vec::<Frame, 32>::new();
    encode(&out, 5, Format::Classic, &mut frames).expect("encode");
    encode_points(&out, 5, Format::Classic, &mut frames).expect("encode");
    let status = Status {
        step: 123_456,
        overruns: 2,
        bad_frames: 1,
        last_error: LastError::WrongLength,
        fault: false,
        state: SimState::Running,
        heartbeat: false,
    };
    let extra = [
        status.encode(Format::Classic),
        encode_friction(0.3, 0.22, Format::Classic),
        encode_speed(50.0, Format::Classic),
        encode_control(Control::Snapshot, Format::Classic),
        encode_sync(7, Format::Classic),
    ];
    let lines: Vec<String> = frames
        .iter()
        .chain(extra.iter())
        .map(|f| railslip::io::frame_log::line(0.0, f).expect("line"))
        .collect();
    let dir = std::env::temp_dir().join(format!("railslip-cantools-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    let path = dir.join("frames.jsonl");
    std::fs::write(&path, lines.join("\n") + "\n").expect("write");
    let run = std::process::Command::new("python3")
        .arg(format!("{root}/scripts/cantools-check"))
        .arg(format!("{root}/can/railslip.dbc"))
        .arg(&path)
        .output()
        .expect("python3");
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(
        stdout.contains(&format!("{} passed, 0 failed", lines.len())),
        "{stdout}"
    );
}
