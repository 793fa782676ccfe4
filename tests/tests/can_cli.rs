//! `railslip dbc`, `busload`, `decode`, and the errors of `hil` and `rig` that need no bus,
//! end to end through the binary.

use railslip_can::frame::{LastError, SimState, Status, encode_friction};
use railslip_can::{Format, Frame, encode, encode_points};
use railslip_core::sim::StepOutput;
use railslip_tests::{
    last_online_cpu, railslip, railslip_json, railslip_rejects, realtime_permitted,
};

#[test]
fn dbc_prints_the_committed_file() {
    let out = railslip(&["dbc"]);
    assert!(out.status.success());
    let committed =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../can/railslip.dbc"))
            .expect("dbc file");
    assert_eq!(String::from_utf8(out.stdout).expect("utf8"), committed);
}

#[test]
fn busload_at_worst_case_stuffing() {
    let j = railslip_json(&["busload", "--bitrate", "500000", "--publish-hz", "100"]);
    // 800 contact + 10 STATUS frames per second of 135 bits.
    let expect = 810.0 * 135.0 / 500_000.0;
    assert!(
        (j["load_fraction"].as_f64().unwrap() - expect).abs() < 1e-12,
        "{j}"
    );
    assert_eq!(j["fits"], true);
    let over = railslip_json(&["busload", "--bitrate", "500000", "--publish-hz", "400"]);
    assert_eq!(over["fits"], false);
    let fd = railslip_json(&[
        "busload",
        "--bitrate",
        "500000",
        "--publish-hz",
        "400",
        "--fd",
    ]);
    assert!(fd["load_fraction"].as_f64().unwrap() < over["load_fraction"].as_f64().unwrap());
    let e = railslip_rejects(&["busload", "--publish-hz", "0"]);
    assert!(e.contains("--publish-hz"), "{e}");
}

#[test]
fn hil_refuses_too_much_bus_load_unless_forced() {
    let e = railslip_rejects(&[
        "hil",
        "--iface",
        "vcan0",
        "--publish-hz",
        "1000",
        "--bitrate",
        "500000",
        "--steps",
        "10",
    ]);
    assert!(
        e.contains("bus load") && e.contains("--force-bus-load"),
        "{e}"
    );
    // Forced, it gets as far as the interface.
    let e = railslip_rejects(&[
        "hil",
        "--iface",
        "railslip-none0",
        "--publish-hz",
        "1000",
        "--bitrate",
        "500000",
        "--force-bus-load",
        "--steps",
        "10",
    ]);
    assert!(e.contains("railslip-none0 does not exist"), "{e}");
}

#[test]
fn hil_and_rig_name_a_missing_or_wrong_interface() {
    let e = railslip_rejects(&[
        "hil",
        "--iface",
        "railslip-none0",
        "--lockstep",
        "--steps",
        "100",
    ]);
    assert!(
        e.contains("CAN interface railslip-none0 does not exist"),
        "{e}"
    );
    let e = railslip_rejects(&["hil", "--iface", "lo", "--steps", "100"]);
    assert!(e.contains("lo is not a CAN interface"), "{e}");
    let e = railslip_rejects(&["rig", "--iface", "railslip-none0", "--syncs", "3"]);
    assert!(e.contains("does not exist"), "{e}");
    let e = railslip_rejects(&[
        "hil",
        "--iface",
        "lo",
        "--step-hz",
        "10000",
        "--publish-hz",
        "300",
    ]);
    assert!(e.contains("multiple of --publish-hz"), "{e}");
    let e = railslip_rejects(&[
        "rig",
        "--iface",
        "lo",
        "--syncs",
        "3",
        "--set-friction",
        "0.2,0.3@1",
    ]);
    assert!(e.contains("--set-friction"), "{e}");
}

/// `--no-bus`: the real-time loop on a bus of its own (no CAN interface needed), every
/// frame counted; the real-time settings are granted where the process may have them and
/// reported as in force, and a refused one (out of range, no such CPU, not permitted)
/// stops the run before anything is written: no record file, nothing on stdout.
#[test]
fn hil_without_a_bus_runs_the_real_time_loop_with_or_without_real_time_settings() {
    let v = railslip_json(&["hil", "--no-bus", "--steps", "2000"]);
    assert_eq!(v["iface"], "no-bus");
    assert_eq!(v["mode"], "real-time");
    assert_eq!(
        (v["steps"].as_u64(), v["publish_ticks"].as_u64()),
        (Some(2000), Some(20))
    );
    assert!(v["frames_sent"].as_u64().unwrap() >= 20 * 8 + 2, "{v}");
    assert!(v["jitter_p9999_ns"].as_u64().unwrap() <= v["jitter_max_ns"].as_u64().unwrap());
    assert_eq!(v["command_latency"]["commands"], 0);
    assert_eq!(v["command_latency"]["steps_max"], serde_json::Value::Null);
    assert_eq!(
        v["granted"],
        serde_json::json!({"rt_priority": null, "cpu": null, "mlock": null})
    );
    assert!(v["late_frames"].as_u64().is_some(), "{v}");
    let e = railslip_rejects(&["hil", "--no-bus", "--iface", "vcan0", "--steps", "10"]);
    assert!(e.contains("--iface") && e.contains("--no-bus"), "{e}");
    railslip_rejects(&["hil", "--steps", "10"]);

    let dir = std::env::temp_dir().join(format!("railslip-hil-rt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp dir");
    let record = dir.join("frames.jsonl");
    let record = record.to_str().unwrap();
    let cpu = last_online_cpu().to_string();
    let base = ["hil", "--no-bus", "--steps", "2000", "--record", record];
    for (flags, says) in [
        (
            vec!["--rt-priority", "0"],
            "--rt-priority 0 is outside SCHED_FIFO's range 1..=99",
        ),
        (vec!["--rt-priority", "100"], "--rt-priority 100 is outside"),
        (vec!["--cpu", "4096"], "--cpu 4096: no such CPU"),
    ] {
        let e = railslip_rejects(&[&base[..], &flags[..]].concat());
        assert!(e.contains(says), "{flags:?}: {e}");
        assert!(
            !std::path::Path::new(record).exists(),
            "{flags:?} wrote the record"
        );
    }
    let rt = ["--rt-priority", "80", "--cpu", cpu.as_str(), "--mlock"];
    let args = [&base[..], &rt[..]].concat();
    if !realtime_permitted() {
        let e = railslip_rejects(&args);
        assert!(
            e.contains("--rt-priority 80: SCHED_FIFO not permitted"),
            "{e}"
        );
        assert!(
            !std::path::Path::new(record).exists(),
            "a refused run wrote the record"
        );
        return;
    }
    let v = railslip_json(&args);
    assert_eq!(
        v["granted"],
        serde_json::json!({"rt_priority": 80, "cpu": last_online_cpu(), "mlock": true}),
        "{v}"
    );
    assert_eq!(v["steps"], 2000);
    assert_eq!(
        v["recorded_frames"], v["frames_sent"],
        "the recorder kept up, off the CPU"
    );
    let out = railslip(&args);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains(&format!("settings SCHED_FIFO 80, CPU {cpu}, memory locked")),
        "{text}"
    );
    for row in [
        "late frames",
        "p99.99",
        "command latency: no friction command",
    ] {
        assert!(text.contains(row), "no `{row}`:\n{text}");
    }
}

fn candump_line(t_us: u64, f: &Frame) -> String {
    let hex: String = f.data().iter().map(|b| format!("{b:02X}")).collect();
    format!(
        "({}.{:06}) vcan0 {:03X}#{hex}",
        t_us / 1_000_000,
        t_us % 1_000_000,
        f.id().raw()
    )
}

/// A log as candump writes it decodes to exactly the JSON lines `--record` writes for the
/// same frames, with t_s from the first railslip frame; other ids are skipped.
#[test]
fn decode_turns_a_candump_log_into_record_lines() {
    let mut out = StepOutput::default();
    for (i, w) in out.wheels.iter_mut().enumerate() {
        w.normal_n = 120_000.0 + 500.0 * i as f64;
        w.fy_n = -3_000.0;
        w.saturation_value = 0.3;
    }
    out.wheels[1].points[1].normal_n = 86_000.0;
    out.wheels[1].points[1].fy_n = 25_800.0;
    out.wheels[1].points[1].slip_velocity_mps = 0.3;
    out.wheels[1].points[1].frictional_power_w = 7_700.0;
    let mut frames = railslip_can::heapless::Vec::<Frame, 25>::new();
    encode(&out, 9, Format::Classic, &mut frames).unwrap();
    // Two point frames (1L tread, 1R flange) as a rig's capture filter might keep them.
    let mut points = railslip_can::heapless::Vec::<Frame, 16>::new();
    encode_points(&out, 9, Format::Classic, &mut points).unwrap();
    let _ = frames.push(points[0]);
    let _ = frames.push(points[3]);
    let status = Status {
        step: 100,
        overruns: 0,
        bad_frames: 0,
        last_error: LastError::None,
        fault: false,
        state: SimState::Running,
        heartbeat: true,
    };
    let _ = frames.push(status.encode(Format::Classic));
    let t0 = 1_765_000_000_000_000u64;
    let mut log = vec!["(1765000000.000000) vcan0 7FF#00".to_string()];
    let mut expect = Vec::new();
    for (k, f) in frames.iter().enumerate() {
        let t = t0 + 250 * k as u64 + 17;
        log.push(candump_line(t, f));
        expect.push(railslip::io::frame_log::line((t - (t0 + 17)) as f64 / 1e6, f).unwrap());
    }
    // A point frame cut short is not a railslip frame: skipped, like an unknown id.
    log.push("(1765000000.008000) vcan0 193#0011".to_string());
    assert!(
        expect
            .iter()
            .any(|l| l.contains(r#""name":"POINT_W2_FLANGE","signals":{"normal_force_n":86000.0"#))
    );
    log.push(candump_line(
        t0 + 9000,
        &encode_friction(0.2, 0.1, Format::Classic),
    ));
    expect.push(
        railslip::io::frame_log::line(
            (9000 - 17) as f64 / 1e6,
            &encode_friction(0.2, 0.1, Format::Classic),
        )
        .unwrap(),
    );
    let dir = std::env::temp_dir().join(format!("railslip-can-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("capture.log");
    std::fs::write(&path, log.join("\n") + "\n").unwrap();
    let stdout = railslip(&["decode", path.to_str().unwrap()]);
    assert!(stdout.status.success());
    let got: Vec<String> = String::from_utf8(stdout.stdout)
        .unwrap()
        .lines()
        .map(str::to_owned)
        .collect();
    assert_eq!(got, expect);
    let jsonl = dir.join("capture.jsonl");
    let report = railslip_json(&[
        "decode",
        path.to_str().unwrap(),
        "--jsonl",
        jsonl.to_str().unwrap(),
    ]);
    assert_eq!(
        (
            report["records"].as_u64(),
            report["decoded"].as_u64(),
            report["skipped"].as_u64()
        ),
        (Some(14), Some(12), Some(2))
    );
    let file: Vec<String> = std::fs::read_to_string(&jsonl)
        .unwrap()
        .lines()
        .map(str::to_owned)
        .collect();
    assert_eq!(file, expect);
    std::fs::write(&path, "(1.000000) vcan0 181#00\n(1.000001) vcan0 181#0\n").unwrap();
    let e = railslip_rejects(&["decode", path.to_str().unwrap()]);
    assert!(
        e.contains("capture.log:2:") && e.contains("odd number"),
        "{e}"
    );
}
