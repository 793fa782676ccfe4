//! `railslip scenarios` and `railslip run` end to end: the outputs' keys and consistency,
//! and bad input refused with file, line and key, leaving nothing behind.

use std::path::{Path, PathBuf};

use railslip_tests::{railslip, railslip_json, railslip_rejects};

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("railslip-run-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A short curve (20 m lead-in, 10 m transitions, 12 m arc) so a full run takes seconds.
const SHORT: &str = "name = \"short\"\nlead_in_m = 20.0\ntransition_m = 10.0\narc_m = 12.0\n\
                     lead_out_m = 20.0\n";

#[test]
fn the_builtins_are_listed_and_shown_as_toml_that_reads_back() {
    let list = railslip_json(&["scenarios"]);
    let names: Vec<&str> = list["scenarios"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert_eq!(names.len(), 13);
    assert!(names.contains(&"paper-240m-cant90"));
    assert!(names.contains(&"paper-420m-mus0.1"));
    let shown = railslip(&["scenarios", "--show", "paper-420m-mus0.2"]);
    assert!(shown.status.success());
    let text = String::from_utf8(shown.stdout).unwrap();
    assert!(text.contains("radius_m = 420.0"), "{text}");
    assert!(text.contains("mu_s = 0.2"), "{text}");
    let dir = scratch("show");
    let file = dir.join("copy.toml");
    std::fs::write(&file, &text).unwrap();
    let again = railslip(&["scenarios", "--show", file.to_str().unwrap()]);
    let again = String::from_utf8(again.stdout).unwrap();
    // Identical but for the origin comment on the first line.
    assert_eq!(
        text.lines().skip(1).collect::<Vec<_>>(),
        again.lines().skip(1).collect::<Vec<_>>()
    );
    let keys = railslip_json(&["scenarios", "--keys"]);
    let model = keys["model"].as_array().unwrap();
    assert!(model.iter().any(|e| e[0] == "wagon.wedge.mu"));
}

#[test]
fn a_fixed_step_run_writes_a_consistent_summary_and_time_series() {
    let dir = scratch("steps");
    let out = dir.join("out");
    let s = railslip_json(&[
        "run",
        "paper-240m",
        "--steps",
        "2000",
        "--out",
        out.to_str().unwrap(),
    ]);
    let file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s, file, "stdout and summary.json agree");
    assert_eq!(s["steps"], 2000);
    let h = railslip::scenario::spec::SCENARIO_STEP_S;
    assert!((s["sim_s"].as_f64().unwrap() - 2000.0 * h).abs() < 1e-12);
    let v = s["speed_m_s"].as_f64().unwrap();
    assert!((v - 50.0 / 3.6).abs() < 1e-12);
    assert!((s["sleeper_passing_hz"].as_f64().unwrap() - v / 0.685).abs() < 1e-9);
    assert_eq!(s["state_hash"].as_str().unwrap().len(), 16);
    let wheels = s["wheels"].as_array().unwrap();
    assert_eq!(wheels.len(), 8);
    for (k, w) in wheels.iter().enumerate() {
        assert_eq!(w["wheelset"], k / 2 + 1);
        assert_eq!(w["side"], if k % 2 == 0 { "high" } else { "low" });
        for key in [
            "verdict",
            "stick_slip",
            "arc_slip_fraction",
            "arc_cycles",
            "cycles_per_bay",
            "transient_onsets",
            "harmonic_2_to_1",
            "points",
            "slip_events",
            "slip_distance_m",
            "dominant_hz",
            "wavelength_m",
            "max_creep_force_factor",
            "min_saturation_margin",
        ] {
            assert!(w.get(key).is_some(), "{key}");
        }
    }
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[..2], ["distance_m", "time_s"]);
    let per_wheel = railslip::run::time_series::COLUMNS;
    assert_eq!(header.len(), 2 + 8 * per_wheel);
    assert!(header.contains(&"w1r_creep_force_factor"));
    assert!(header.contains(&"w1r_flange_normal_n"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    // 2000 steps at 2 kHz.
    assert_eq!(rows.len() as f64, (2000.0 * h * 2000.0).round());
    let dt = rows[1][1] - rows[0][1];
    assert!((dt - 5e-4).abs() < 1e-12, "{dt}");
    // Distance advances at the running speed.
    let last = rows.len() - 1;
    assert!(((rows[last][0] - rows[0][0]) / (rows[last][1] - rows[0][1]) - v).abs() < 1e-6);
    // Wagon weight is carried: the eight normal forces sum to about m g.
    let total: f64 = (0..8).map(|w| rows[last][2 + per_wheel * w]).sum();
    assert!((total / (105_900.0 * 9.81) - 1.0).abs() < 0.02, "{total}");
    // Each wheel's normal force is its points' sum.
    for w in 0..8 {
        let col = |name: &str| {
            let i = header
                .iter()
                .position(|h| *h == format!("w{}{}_{name}", w / 2 + 1, ['l', 'r'][w % 2]))
                .unwrap();
            rows[last][i]
        };
        let sum = col("tread_normal_n") + col("flange_normal_n");
        assert!((col("normal_n") - sum).abs() <= 1e-9 * sum, "wheel {w}");
    }
    // Two identical runs, identical hash.
    let out2 = dir.join("out2");
    let s2 = railslip_json(&[
        "run",
        "paper-240m",
        "--steps",
        "2000",
        "--out",
        out2.to_str().unwrap(),
    ]);
    assert_eq!(s["state_hash"], s2["state_hash"]);
}

#[test]
fn a_full_run_of_a_short_curve_writes_the_figures() {
    let dir = scratch("full");
    let file = dir.join("short.toml");
    std::fs::write(&file, SHORT).unwrap();
    let out = dir.join("out");
    let s = railslip_json(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(s["scenario"], "short");
    for f in ["creep-force", "creep-force-zoom", "spectrum"] {
        for ext in ["svg", "png"] {
            let p = out.join(format!("{f}.{ext}"));
            let len = std::fs::metadata(&p).map(|m| m.len()).unwrap_or(0);
            assert!(len > 1000, "{} missing or empty", p.display());
        }
    }
    // The run covered the whole curve: the trailing wheelset left it.
    let last = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let d: f64 = last
        .lines()
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(d - 5.838 > 20.0 + 10.0 + 12.0 + 10.0, "{d}");
}

fn assert_nothing_left(out: &Path) {
    assert!(!out.exists(), "{} was left behind", out.display());
    let parent = out.parent().unwrap();
    for e in std::fs::read_dir(parent).unwrap() {
        let n = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(!n.contains(".partial"), "staging {n} left behind");
    }
}

#[test]
fn bad_scenarios_name_file_line_and_key_and_leave_nothing() {
    let dir = scratch("bad");
    let cases: [(&str, &str, &[&str]); 8] = [
        (
            "malformed",
            "radius_m = 240\nspeed_kmh = = 5\n",
            &["malformed TOML", "line 2"],
        ),
        (
            "unknown",
            "speed_kmh = 50\nraduis_m = 240\n",
            &[":2", "raduis_m", "did you mean `radius_m`"],
        ),
        (
            "radius",
            "radius_m = 0\n",
            &[":1", "radius_m", "out of range"],
        ),
        ("speed", "\nspeed_kmh = -3\n", &[":2", "speed_kmh"]),
        (
            "muk",
            "mu_s = 0.2\nmu_k = 0.3\n",
            &[":2", "mu_k", "above mu_s"],
        ),
        // In the documented range, but above the explicit terms' stability limit.
        ("step", "step_s = 3e-4\n", &[":1", "step_s", "stab"]),
        (
            "model",
            "[model]\nwagon.wedge.muu = 0.4\n",
            &[":2", "model.wagon.wedge.muu", "`mu`"],
        ),
        (
            "leadin",
            "lead_in_m = 10.0\n",
            &[":1", "lead_in_m", "too short"],
        ),
    ];
    for (name, text, needles) in cases {
        let file = dir.join(format!("{name}.toml"));
        std::fs::write(&file, text).unwrap();
        let out = dir.join(format!("out-{name}"));
        let err = railslip_rejects(&[
            "run",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--quiet",
        ]);
        assert!(err.contains(&format!("{name}.toml")), "{name}: {err}");
        for n in needles {
            assert!(
                err.to_lowercase().contains(&n.to_lowercase()),
                "{name}: `{n}` not in: {err}"
            );
        }
        assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
        assert_nothing_left(&out);
    }
    let out = dir.join("out-name");
    let err = railslip_rejects(&["run", "paper-240", "--out", out.to_str().unwrap()]);
    assert!(
        err.contains("unknown scenario") && err.contains("paper-240m"),
        "{err}"
    );
    assert_nothing_left(&out);
}

#[test]
fn more_modes_run_at_a_smaller_step_and_are_refused_at_the_default() {
    let dir = scratch("modes");
    let file = dir.join("m128.toml");
    std::fs::write(&file, "modes = 128\nstep_s = 1e-4\n").unwrap();
    let out = dir.join("out");
    let err = railslip_rejects(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        err.contains("step_s") && err.contains("use step_s ≤"),
        "{err}"
    );
    std::fs::write(&file, "modes = 128\nstep_s = 5e-5\n").unwrap();
    let s = railslip_json(&[
        "run",
        file.to_str().unwrap(),
        "--steps",
        "400",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(s["steps"], 400);
    assert!((s["sim_s"].as_f64().unwrap() - 0.02).abs() < 1e-12);
}

/// The longer window runs, and a window the binary does not build, or one with fewer
/// modes than bays, is refused at `window_bays` with its line.
#[test]
fn the_track_window_is_a_scenario_key() {
    let dir = scratch("window");
    let file = dir.join("w.toml");
    let out = dir.join("out");
    for (text, says) in [
        ("window_bays = 45\n", "not a built window"),
        (
            "modes = 32\nstep_s = 1e-4\nwindow_bays = 60\n",
            "one mode per bay",
        ),
    ] {
        std::fs::write(&file, text).unwrap();
        let err = railslip_rejects(&[
            "run",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(err.contains("window_bays") && err.contains(says), "{err}");
        assert!(err.contains("w.toml:"), "names the file and line: {err}");
        assert!(!out.exists());
    }
    std::fs::write(&file, "window_bays = 60\n").unwrap();
    let s = railslip_json(&[
        "run",
        file.to_str().unwrap(),
        "--steps",
        "100",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(s["steps"], 100);
    assert_eq!(s["start"]["kind"], "equilibrium");
}

#[test]
fn an_unwritable_output_directory_is_a_clear_error() {
    let out = railslip(&[
        "run",
        "paper-240m",
        "--steps",
        "10",
        "--out",
        "/dev/null/out",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("/dev/null/out"), "{err}");
}
