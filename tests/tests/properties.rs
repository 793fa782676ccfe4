//! Property tests of every reader that faces outside input: the CAN frame decoders, the
//! candump log parser, scenario TOML through validation to `Simulation::new`, profile files,
//! snapshot files and restore, and the sweep parameter grammar. Each property is the same:
//! no input panics, and an input is either refused with an error or valid by the reader's
//! own invariants. Inputs are both arbitrary (bytes, text) and structured near the grammar,
//! so that the generators reach past the first check.

use std::sync::OnceLock;

use proptest::prelude::*;
use railslip::contact_table::Profile;
use railslip::io::candump;
use railslip::io::snapshot_file;
use railslip::plant::Plant;
use railslip::run::RunPlan;
use railslip::scenario::Scenario;
use railslip::sweep::plan::{Param, cases};
use railslip_can::{Format, Frame, FrameId, StandardId};

/// Numbers as a hostile user writes them: specials, extremes, near-bounds, ordinary.
fn any_number() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(-0.0),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(f64::NAN),
        Just(f64::MAX),
        Just(f64::MIN_POSITIVE),
        Just(1e300),
        Just(-1e300),
        Just(1e-300),
        -1e6..1e6_f64,
        0.0..2.0_f64,
        any::<f64>(),
    ]
}

/// `x` as TOML source (TOML has `inf`, `-inf`, `nan`).
fn toml_number(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf" } else { "-inf" }.into()
    } else {
        format!("{x:?}")
    }
}

fn frame_id() -> impl Strategy<Value = FrameId> {
    prop_oneof![
        (0_u16..0x800).prop_map(|r| FrameId::Standard(StandardId::new(r).unwrap())),
        prop_oneof![
            Just(0x080_u16),
            Just(0x100),
            Just(0x101),
            Just(0x102),
            0x181_u16..0x189,
            Just(0x700)
        ]
        .prop_map(|r| FrameId::Standard(StandardId::new(r).unwrap())),
        (0_u32..0x2000_0000).prop_map(FrameId::Extended),
    ]
}

fn format() -> impl Strategy<Value = Format> {
    prop_oneof![
        Just(Format::Classic),
        any::<bool>().prop_map(|brs| Format::Fd { brs }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Any frame a bus can carry decodes, or is refused with a `DecodeError`.
    #[test]
    fn can_frames_decode_or_are_refused(
        id in frame_id(),
        format in format(),
        data in proptest::collection::vec(any::<u8>(), 0..=64),
        dlc in 0_u8..=15,
    ) {
        if let Ok(f) = Frame::new(id, format, &data) {
            prop_assert_eq!(f.data(), &data[..]);
            let _ = railslip_can::decode(&f);
            if let Ok(d) = railslip_can::decode_signals(&f) {
                let _ = format!("{d:?}");
            }
        }
        if let Ok(r) = Frame::remote(id, dlc) {
            prop_assert!(railslip_can::decode(&r).is_err());
            prop_assert!(railslip_can::decode_signals(&r).is_err());
        }
    }

    /// Any text is a record, a skipped line, or an error naming what is wrong in one line.
    #[test]
    fn candump_lines_parse_or_are_refused(line in "\\PC{0,80}") {
        match candump::parse_line(&line) {
            Ok(_) => {}
            Err(e) => prop_assert!(!e.contains('\n') && e.chars().count() < 200, "{e}"),
        }
    }

    /// Lines close to the grammar: a valid record reads back to its own data.
    #[test]
    fn candump_records_near_the_grammar(
        sec in any::<u64>(),
        frac in "[0-9€]{0,10}",
        iface in "[a-z0-9€]{1,6}",
        id in "[0-9A-Fa-fxR€#.]{0,9}",
        sep in prop_oneof![Just("#"), Just("##"), Just("#R"), Just("")],
        data in proptest::collection::vec(any::<u8>(), 0..=64),
        noise in "[0-9A-Fa-f.€_]{0,4}",
    ) {
        let hex: String = data.iter().map(|b| format!("{b:02X}")).collect();
        let line = format!("({sec}.{frac}) {iface} {id}{sep}{hex}{noise}");
        if let Ok(Some(rec)) = candump::parse_line(&line) {
            prop_assert!(rec.frame.len() <= 64);
        }
        let valid = format!("(1.000000) can0 181#{}", &hex[..hex.len().min(16)]);
        let rec = candump::parse_line(&valid).unwrap().unwrap();
        prop_assert_eq!(rec.frame.data(), &data[..data.len().min(8)]);
    }

    /// Any profile text is refused, or a profile of at least 10 points, strictly increasing
    /// in y, within the extent limit.
    #[test]
    fn profiles_parse_or_are_refused(
        points in proptest::collection::vec((any_number(), any_number()), 0..40),
        junk in "\\PC{0,20}",
        sorted in any::<bool>(),
    ) {
        let mut pts = points;
        if sorted {
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        let mut text: String = pts.iter().map(|(y, z)| format!("{y} {z}\n")).collect();
        text.push_str(&junk);
        if let Ok(p) = Profile::parse(&text, "p.txt") {
            prop_assert!(p.y_m.len() >= 10);
            prop_assert!(p.y_m.windows(2).all(|w| w[0] < w[1]));
            let span = p.y_m[p.y_m.len() - 1] - p.y_m[0];
            prop_assert!(span <= railslip::contact_table::profile::MAX_EXTENT_M);
        }
    }

    /// The sweep grammar: `KEY=V1,V2,…` parses to a non-empty key and values, or is refused.
    #[test]
    fn sweep_params_parse_or_are_refused(arg in "\\PC{0,40}") {
        if let Ok(p) = Param::parse(&arg) {
            prop_assert!(!p.key.is_empty());
            prop_assert!(!p.values.is_empty() && p.values.iter().all(|v| !v.is_empty()));
        }
    }

    /// Snapshot files: any bytes are refused or split into text and a core snapshot.
    #[test]
    fn snapshot_file_bytes_decode_or_are_refused(
        bytes in proptest::collection::vec(any::<u8>(), 0..200),
        magic in any::<bool>(),
    ) {
        let mut b = bytes;
        if magic {
            let mut m = snapshot_file::FILE_MAGIC.to_vec();
            m.extend_from_slice(&snapshot_file::FILE_VERSION.to_le_bytes());
            m.append(&mut b);
            b = m;
        }
        let _ = snapshot_file::decode(&b, "s.snap");
    }
}

/// A scenario file from pieces: known keys, `[model]` paths and unknown ones, with any
/// value.
fn scenario_text() -> impl Strategy<Value = String> {
    let top = prop_oneof![
        Just("speed_kmh"),
        Just("radius_m"),
        Just("cant_mm"),
        Just("lead_in_m"),
        Just("transition_m"),
        Just("arc_m"),
        Just("lead_out_m"),
        Just("mu_s"),
        Just("mu_k"),
        Just("step_s"),
        Just("modes"),
        Just("direction"),
        Just("load"),
        Just("raduis_m"),
    ];
    let model = prop_oneof![
        Just("start_m"),
        Just("track.sleeper_spacing_m"),
        Just("track.window.jump_bays"),
        Just("track.window.lead_margin_m"),
        Just("wagon.wedge.mu"),
        Just("wagon.car_body.mass_kg"),
        Just("curve.cant_base_m"),
        Just("curve.radius_m"),
        Just("elastic.poisson"),
        Just("wagon.geometry.half_wheelbase_m"),
    ];
    let value = prop_oneof![
        any_number().prop_map(toml_number),
        any::<i64>().prop_map(|i| i.to_string()),
        Just("\"left\"".to_string()),
        Just("\"tare\"".to_string()),
        "\"\\PC{0,6}\"",
        Just("true".to_string()),
    ];
    (
        proptest::collection::vec((top, value.clone()), 0..4),
        proptest::collection::vec((model, value), 0..3),
    )
        .prop_map(|(t, m)| {
            let mut s = String::new();
            let mut seen = Vec::new();
            for (k, v) in t {
                if !seen.contains(&k) {
                    seen.push(k);
                    s.push_str(&format!("{k} = {v}\n"));
                }
            }
            s.push_str("[model]\n");
            let mut seen = Vec::new();
            for (k, v) in m {
                if !seen.contains(&k) {
                    seen.push(k);
                    s.push_str(&format!("{k} = {v}\n"));
                }
            }
            s
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    /// Any text as a scenario: refused with one line, or a scenario whose run plan is
    /// refused or within the limits.
    #[test]
    fn scenario_text_parses_or_is_refused(text in "\\PC{0,120}") {
        match Scenario::parse(&text, "s.toml") {
            Ok(s) => { let _ = plan(&s); }
            Err(e) => prop_assert!(!e.to_string().contains('\n'), "{e}"),
        }
    }

    /// Scenarios near the grammar: refused naming a line and key, or planned within limits.
    #[test]
    fn scenario_values_are_refused_or_planned(text in scenario_text()) {
        match Scenario::parse(&text, "s.toml") {
            Ok(s) => { let _ = plan(&s); }
            Err(e) => {
                let e = e.to_string();
                prop_assert!(!e.contains('\n') && e.len() < 400, "{e}");
            }
        }
    }
}

fn plan(s: &Scenario) -> Result<RunPlan, railslip::HostError> {
    let p = &s.params;
    let r = RunPlan::new(s, (p.start_m, p.speed_mps), None, Some(2000.0), true);
    if let Ok(plan) = &r {
        assert!(plan.total_steps <= railslip::limits::STEPS.default);
    }
    r
}

proptest! {
    // NOTE: each accepted case builds a plant (contact table and static equilibrium).
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Accepted scenarios go through to `Simulation::new`, which builds or refuses them.
    #[test]
    fn accepted_scenarios_build_or_are_refused(text in scenario_text()) {
        if let Ok(s) = Scenario::parse(&text, "s.toml")
            && plan(&s).is_ok()
        {
            let _ = s.build();
        }
    }

    /// A snapshot with any bytes changed, cut or appended is refused or restores; the
    /// plant steps on either way.
    #[test]
    fn corrupted_snapshots_are_refused_or_restore(
        flips in proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 0..4),
        cut in any::<prop::sample::Index>(),
        cut_it in any::<bool>(),
    ) {
        let (good, plant) = snapshot();
        let mut bytes = good.clone();
        for (at, x) in flips {
            let i = at.index(bytes.len());
            bytes[i] ^= x;
        }
        if cut_it {
            bytes.truncate(cut.index(bytes.len()));
        }
        let mut plant = plant.lock().unwrap();
        if plant.restore(&bytes).is_err() {
            prop_assert!(bytes != *good || cut_it);
        }
        plant.restore(good).unwrap();
        prop_assert!(plant.step().is_ok());
    }
}

type Shared = std::sync::Mutex<Box<dyn Plant>>;

/// A snapshot of paper-240m after 20 steps, and the plant (built once).
fn snapshot() -> (&'static Vec<u8>, &'static Shared) {
    static CELL: OnceLock<(Vec<u8>, Shared)> = OnceLock::new();
    let (bytes, plant) = CELL.get_or_init(|| {
        let mut plant = Scenario::resolve("paper-240m").unwrap().build().unwrap();
        for _ in 0..20 {
            plant.step().unwrap();
        }
        let mut buf = vec![0; plant.snapshot_len()];
        let n = plant.snapshot(&mut buf).unwrap();
        buf.truncate(n);
        (buf, std::sync::Mutex::new(plant))
    });
    (bytes, plant)
}

#[test]
fn small_sweeps_of_any_values_are_refused_or_planned() {
    let base = Scenario::resolve("paper-240m").unwrap();
    for arg in [
        "speed_kmh=1e-300,50",
        "radius_m=1e300",
        "model.track.window.jump_bays=9223372036854775807",
        "model.start_m=-1e300",
        "scenario=paper-240m,nope",
        "arc_m=0,inf,nan",
    ] {
        let p = Param::parse(arg).unwrap();
        assert!(cases(&base, &[p]).is_err(), "{arg}");
    }
}
