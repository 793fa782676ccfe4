//! Bad input refused as the README promises: exit code 2, exactly one short line on stderr
//! naming the key or flag (with file and line where there is one), nothing on stdout, and
//! nothing left on disk. One test per class of input; each case guards against a panic, an abort
//! on a huge allocation, or a late or misnamed refusal.

use std::path::{Path, PathBuf};

use railslip_tests::{railslip, railslip_rejects};

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("railslip-refusals-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The file names in `dir` (sorted).
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Runs `args`, requires exit 2 with one short line containing every needle, and that `dir`
/// holds only `keep` afterwards.
fn refused(dir: &Path, keep: &[&str], args: &[&str], needles: &[&str]) -> String {
    let err = railslip_rejects(args);
    let line = err.trim_end();
    assert_eq!(line.lines().count(), 1, "{args:?}: not one line: {err}");
    assert!(
        line.len() <= 300,
        "{args:?}: {} characters: {err}",
        line.len()
    );
    assert!(
        !line.contains("panicked") && !line.contains("internal error"),
        "{err}"
    );
    for n in needles {
        assert!(line.contains(n), "{args:?}: `{n}` not in: {err}");
    }
    let mut keep: Vec<String> = keep.iter().map(ToString::to_string).collect();
    keep.sort();
    assert_eq!(listing(dir), keep, "{args:?} left files behind");
    line.to_string()
}

#[test]
fn decode_refuses_unreadable_and_malformed_logs_with_exit_2() {
    let dir = scratch("decode");
    let d = dir.to_str().unwrap();
    std::fs::write(dir.join("euro.log"), "(1.000000) can0 181#1€\n").unwrap();
    std::fs::write(dir.join("bin.log"), [0xff_u8, 0xfe, 0x00, 0x81, 0x23]).unwrap();
    std::fs::write(
        dir.join("junk.log"),
        "(1.0) can0 181#00\nnot a frame at all\n",
    )
    .unwrap();
    let keep = ["bin.log", "euro.log", "junk.log"];
    let at = |f: &str| format!("{d}/{f}");
    refused(
        &dir,
        &keep,
        &["decode", &at("euro.log")],
        &["euro.log:1", "not hex"],
    );
    refused(
        &dir,
        &keep,
        &["decode", &at("bin.log")],
        &["bin.log:1", "UTF-8"],
    );
    refused(&dir, &keep, &["decode", &at("junk.log")], &["junk.log:2"]);
    refused(
        &dir,
        &keep,
        &["decode", &at("missing.log")],
        &["missing.log"],
    );
    refused(&dir, &keep, &["decode", d], &["cannot read candump log"]);
}

#[test]
fn step_counts_and_records_beyond_the_limits_are_refused_before_the_run() {
    let dir = scratch("steps");
    let out = dir.join("out");
    let o = out.to_str().unwrap();
    for (steps, needles) in [
        (
            "18446744073709551615",
            &["--steps 18446744073709551615", "RAILSLIP_MAX_STEPS"][..],
        ),
        ("10000000000", &["--steps 10000000000", "1e9 steps"][..]),
        (
            "500000000",
            &["--output-hz 2000", "MiB", "RAILSLIP_MAX_MEMORY_MIB"][..],
        ),
    ] {
        refused(
            &dir,
            &[],
            &["run", "paper-240m", "--steps", steps, "--out", o, "--quiet"],
            needles,
        );
    }
    // A limit can be raised, and a bad value of the variable is itself refused.
    let bad = railslip_cmd_env(
        &["run", "paper-240m", "--steps", "10", "--out", o],
        ("RAILSLIP_MAX_STEPS", "lots"),
    );
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("RAILSLIP_MAX_STEPS=lots"));
    assert!(listing(&dir).is_empty());
}

fn railslip_cmd_env(args: &[&str], env: (&str, &str)) -> std::process::Output {
    std::process::Command::new(railslip_tests::railslip_bin())
        .args(args)
        .env(env.0, env.1)
        .output()
        .unwrap()
}

#[test]
fn output_rates_the_figures_cannot_use_are_refused_before_the_run() {
    let dir = scratch("rate");
    let o = dir.join("out");
    let o = o.to_str().unwrap();
    for (hz, needles) in [
        ("0.5", &["--output-hz 0.5", "at least"][..]),
        ("-inf", &["--output-hz -inf", "positive"][..]),
        ("0", &["--output-hz 0"][..]),
        ("NaN", &["--output-hz NaN"][..]),
    ] {
        refused(
            &dir,
            &[],
            &[
                "run",
                "paper-240m",
                "--output-hz",
                hz,
                "--out",
                o,
                "--quiet",
            ],
            needles,
        );
    }
}

/// Values clap itself refuses (not a number, an unknown flag, a missing argument): one
/// line naming the flag or value and exit 2, not clap's report with usage and tips.
#[test]
fn command_lines_clap_refuses_get_one_line_naming_the_flag() {
    let dir = scratch("clap");
    let o = dir.join("out");
    let o = o.to_str().unwrap();
    for (args, needles) in [
        (
            &["run", "paper-240m", "--steps", "abc", "--out", o][..],
            &["--steps", "abc"][..],
        ),
        (
            &["run", "paper-240m", "--steps", "-5", "--out", o][..],
            &["-5"][..],
        ),
        (
            &["run", "paper-240m", "--output-hz", "fast", "--out", o][..],
            &["--output-hz", "fast"][..],
        ),
        (
            &["run", "paper-240m", "--no-such-flag"][..],
            &["--no-such-flag"][..],
        ),
        (&["run", "paper-240m"][..], &["--out"][..]),
        (&["sweep", "--jobs", "x"][..], &["--jobs", "x"][..]),
        (&["no-such-command"][..], &["no-such-command"][..]),
    ] {
        refused(&dir, &[], args, needles);
    }
}

#[test]
fn a_snapshot_path_that_cannot_take_a_file_is_refused_before_the_run() {
    let dir = scratch("snapshot");
    std::fs::create_dir(dir.join("d")).unwrap();
    let d = dir.join("d");
    let o = dir.join("out");
    refused(
        &dir,
        &["d"],
        &[
            "run",
            "paper-240m",
            "--steps",
            "5",
            "--snapshot",
            d.to_str().unwrap(),
            "--out",
            o.to_str().unwrap(),
        ],
        &["--snapshot", "is a directory"],
    );
    assert!(listing(&d).is_empty());
    let nowhere = dir.join("no/such/dir/s.snap");
    refused(
        &dir,
        &["d"],
        &[
            "run",
            "paper-240m",
            "--steps",
            "5",
            "--snapshot",
            nowhere.to_str().unwrap(),
            "--out",
            o.to_str().unwrap(),
        ],
        &["--snapshot", "does not exist"],
    );
}

#[test]
fn scenario_values_are_refused_at_the_key_and_line_the_user_wrote() {
    let dir = scratch("keys");
    let cases: [(&str, &str, &[&str]); 9] = [
        (
            "radius",
            "name = \"r\"\nradius_m = 1\n",
            &[":2: key `radius_m`", "transition_m", "3.142"],
        ),
        (
            "spacing",
            "[model]\ntrack.sleeper_spacing_m = 0\n",
            &[":2: key `model.track.sleeper_spacing_m`"],
        ),
        (
            "jump",
            "[model]\ntrack.window.jump_bays = 9223372036854775807\n",
            &[":2: key `model.track.window.jump_bays`", "1..30"],
        ),
        (
            "start",
            "[model]\nstart_m = -1e300\n",
            &[":2: key `model.start_m`", "-1e300"],
        ),
        (
            "fast",
            "speed_kmh = 1e300\n",
            &[":1: key `speed_kmh`", "1e300 is out of range"],
        ),
        ("arc", "arc_m = 0\n", &[":1: key `arc_m`", "figures"]),
        ("mus", "mu_s = 0.1\n", &[":1: key `mu_s`", "mu_k"]),
        (
            "slow",
            "lead_in_m = 1e4\narc_m = 1e4\nspeed_kmh = 0.001\n",
            &["slow.toml", "RAILSLIP_MAX_STEPS"],
        ),
        (
            "crawl",
            "speed_kmh = 1e-300\n",
            &["crawl.toml", "speed_kmh", "out of range"],
        ),
    ];
    let mut keep: Vec<String> = Vec::new();
    for (name, text, needles) in cases {
        let file = dir.join(format!("{name}.toml"));
        std::fs::write(&file, text).unwrap();
        keep.push(format!("{name}.toml"));
        let keep: Vec<&str> = keep.iter().map(String::as_str).collect();
        let out = dir.join("out");
        let line = refused(
            &dir,
            &keep,
            &[
                "run",
                file.to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
                "--quiet",
            ],
            needles,
        );
        assert!(line.contains(&format!("{name}.toml")), "{line}");
    }
}

#[test]
fn a_sweep_beyond_the_case_limit_is_refused_before_anything_is_written() {
    let dir = scratch("sweep");
    let values: Vec<String> = (0..1000).map(|i| format!("{}", 40 + i % 50)).collect();
    let list = values.join(",");
    let out = dir.join("out");
    let (a, b, c) = (
        format!("speed_kmh={list}"),
        format!("cant_mm={list}"),
        format!("mu_s={list}"),
    );
    refused(
        &dir,
        &[],
        &[
            "sweep",
            "--base",
            "paper-240m",
            "--param",
            &a,
            "--param",
            &b,
            "--param",
            &c,
            "--out",
            out.to_str().unwrap(),
        ],
        &["1000 x 1000 x 1000", "RAILSLIP_MAX_CASES"],
    );
    refused(
        &dir,
        &[],
        &[
            "sweep",
            "--base",
            "paper-240m",
            "--param",
            "radius_m=240,1",
            "--out",
            out.to_str().unwrap(),
        ],
        &["--param radius_m=1", "transition_m"],
    );
}

#[test]
fn a_profile_scaled_beyond_any_wheel_is_refused_before_the_table_is_built() {
    let dir = scratch("profile");
    let shipped = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../host/profiles/wheel-new.txt"),
    )
    .unwrap();
    let scaled: String = shipped
        .lines()
        .filter(|l| !l.trim_start().starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            format!("{} {}\n", v[0] * 1e6, v[1] * 1e6)
        })
        .collect();
    let f = dir.join("big.txt");
    std::fs::write(&f, scaled).unwrap();
    refused(
        &dir,
        &["big.txt"],
        &[
            "contact",
            "table",
            "--wheel",
            f.to_str().unwrap(),
            "--rail",
            "default",
        ],
        &["big.txt", "at most 1000 mm"],
    );
}

#[test]
fn help_still_works_after_the_hyphen_values_change() {
    let out = railslip(&["run", "--help"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("--output-hz"));
}

/// An input that never ends (a device such as `/dev/zero`) is read up to the input-file
/// limit and refused there with one line naming the limit, whatever reads it: a scenario,
/// a profile, a snapshot, a candump log. Nothing is written.
#[test]
fn endless_input_files_are_refused_at_the_input_limit() {
    let dir = scratch("endless");
    let out = dir.join("out");
    let out = out.to_str().unwrap();
    for args in [
        vec!["run", "/dev/zero", "--out", out],
        vec!["run", "--resume", "/dev/zero", "--out", out],
        vec!["contact", "table", "--wheel", "/dev/zero"],
        vec!["decode", "/dev/zero"],
    ] {
        refused(&dir, &[], &args, &["256 MiB", "RAILSLIP_MAX_INPUT_MIB"]);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A scenario on which toml_edit's parser panics (found by fuzzing `scenario_toml`): a
/// refusal like any malformed TOML, exit 2 and one line, not an internal error.
#[test]
fn a_document_the_toml_parser_panics_on_is_refused() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let file = root.join("fuzz/corpus/scenario_toml/crash-toml-edit-suffix");
    let out = std::env::temp_dir().join(format!("railslip-toml-panic-{}", std::process::id()));
    let err = railslip_tests::railslip_rejects(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(err.contains("not TOML that the parser can read"), "{err}");
    assert!(!err.contains("internal error"), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(!out.exists());
}
