//! `railslip contact table` end to end: the JSON object, the CSV file, user profile files,
//! and every kind of bad input (exit code 2, one clear line naming the file and line or the
//! value). Needs the binary: `cargo build -p railslip`.

use std::path::PathBuf;

use railslip_tests::{railslip, railslip_json, railslip_rejects};
use serde_json::Value;

/// A scratch file path unique to this test process and `name`.
fn scratch(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!(
        "railslip-contact-table-{}-{name}",
        std::process::id()
    ))
}

/// Writes `text` to a scratch file and returns its path as a string.
fn write(name: &str, text: &str) -> String {
    let path = scratch(name);
    std::fs::write(&path, text).expect("write scratch file");
    path.display().to_string()
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

/// A valid wheel profile: the shipped new wheel's points.
fn new_wheel_text() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../host/profiles/wheel-new.txt"
    ))
    .expect("shipped profile")
}

#[test]
fn json_has_the_conicity_and_the_table_arrays() {
    let v = railslip_json(&["contact", "table", "--wheel", "cone", "--rail", "default"]);
    // The new 1:20 wheel on the 1:20-inclined R300 crown: 0.05·(1 + R·λ/b) = 0.0513, ±1 %.
    let lambda = v["equivalent_conicity"].as_f64().unwrap();
    assert!((lambda - 0.0513).abs() < 0.0005, "{lambda}");
    let shift = numbers(&v["shift_m"]);
    assert_eq!(shift.len(), 161);
    assert!((shift[0] + 0.020).abs() < 1e-12 && (shift[160] - 0.020).abs() < 1e-12);
    assert_eq!(shift[80], 0.0);
    for key in [
        "wheelset_roll_rad",
        "wheelset_rise_m",
        "rolling_radius_difference_m",
    ] {
        assert_eq!(v[key].as_array().unwrap().len(), 161, "{key}");
    }
    for side in ["left", "right"] {
        for key in [
            "rolling_radius_m",
            "contact_angle_rad",
            "wheel_contact_y_m",
            "rail_contact_y_m",
            "wheel_curvature_per_m",
            "rail_curvature_per_m",
            "tread_gap_m",
            "tread_contact",
            "flange_contact",
            "flange_rolling_radius_m",
            "flange_contact_angle_rad",
            "flange_gap_m",
        ] {
            assert_eq!(v[side][key].as_array().unwrap().len(), 161, "{side}.{key}");
        }
        assert!(v[side]["flange_contact"][80].is_boolean());
    }
    // Centred, the inclined rail's crown apex lies 0.8 mm field-side of the tape circle:
    // rolling radius 0.425 m − 0.8/20 mm, ±10 µm. Δr = 0 to 1e-12 m.
    let r = v["left"]["rolling_radius_m"][80].as_f64().unwrap();
    assert!((r - (0.425 - 0.04e-3)).abs() < 10e-6, "{r}");
    let y = v["left"]["wheel_contact_y_m"][80].as_f64().unwrap();
    assert!((y - 0.0708).abs() < 0.2e-3, "{y}");
    assert!(v["rolling_radius_difference_m"][80].as_f64().unwrap().abs() < 1e-12);
    // Flange contact on the side the wheelset moved to: left from +7.0 mm, ±0.25 mm.
    let onset = v["flange_contact_onset_m"]["left"].as_f64().unwrap();
    assert!((onset - 0.007).abs() <= 0.25e-3, "{onset}");
    assert_eq!(
        v["flange_contact_onset_m"]["right"].as_f64().unwrap(),
        -onset
    );
    assert_eq!(v["left"]["flange_contact"][80 + 40], Value::Bool(true));
    assert_eq!(v["right"]["flange_contact"][80 + 40], Value::Bool(false));
    assert_eq!(v["left"]["flange_contact"][80 - 40], Value::Bool(false));
    assert_eq!(v["right"]["flange_contact"][80 - 40], Value::Bool(true));
}

#[test]
fn tables_are_mirror_symmetric() {
    // left at +y equals right at −y, to 1e-9 relative (the computation is exact).
    let v = railslip_json(&["contact", "table", "--wheel", "worn"]);
    for key in ["flange_contact", "tread_contact"] {
        let (l, r) = (
            v["left"][key].as_array().unwrap(),
            v["right"][key].as_array().unwrap(),
        );
        for i in 0..161 {
            assert_eq!(l[i], r[160 - i], "{key}[{i}]");
        }
    }
    for key in [
        "rolling_radius_m",
        "contact_angle_rad",
        "wheel_contact_y_m",
        "rail_curvature_per_m",
        "flange_rolling_radius_m",
    ] {
        let (l, r) = (
            v["left"][key].as_array().unwrap(),
            v["right"][key].as_array().unwrap(),
        );
        for i in 0..161 {
            match (l[i].as_f64(), r[160 - i].as_f64()) {
                (Some(a), Some(b)) => {
                    assert!((a - b).abs() <= 1e-9 * a.abs().max(b.abs()), "{key}[{i}]")
                }
                (None, None) => {}
                _ => panic!("{key}[{i}]: one side null"),
            }
        }
    }
    let dr = numbers(&v["rolling_radius_difference_m"]);
    for i in 0..161 {
        assert!(
            (dr[i] + dr[160 - i]).abs() <= 1e-9 * dr[i].abs() + 1e-15,
            "Δr[{i}]"
        );
    }
}

#[test]
fn worn_conicity_is_clearly_above_new() {
    // docs/parameters.md §5: new 1:20 ≈ 0.05; worn hollow 0.3–0.6 [L]; the shipped worn wheel,
    // shaped to meet the rigid-bogie requirement, gives 0.266 (host/profiles/README.md).
    let new = railslip_json(&["contact", "table", "--wheel", "cone"])["equivalent_conicity"]
        .as_f64()
        .unwrap();
    let worn = railslip_json(&["contact", "table", "--wheel", "worn"])["equivalent_conicity"]
        .as_f64()
        .unwrap();
    assert!((0.045..=0.15).contains(&new), "{new}");
    assert!((0.25..=0.6).contains(&worn), "{worn}");
    assert!(worn > 4.0 * new, "new {new} worn {worn}");
}

#[test]
fn user_files_give_the_same_table_as_the_built_ins() {
    let wheel = write("user-new.txt", &new_wheel_text());
    let rail_text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../host/profiles/rail-as60-like.txt"
    ))
    .unwrap();
    let rail = write("user-rail.txt", &rail_text);
    let a = railslip_json(&["contact", "table", "--wheel", &wheel, "--rail", &rail]);
    let b = railslip_json(&["contact", "table", "--wheel", "new", "--rail", "default"]);
    assert_eq!(a["equivalent_conicity"], b["equivalent_conicity"]);
    assert_eq!(a["left"], b["left"]);
    assert_eq!(a["wheel"].as_str().unwrap(), wheel);
    let _ = std::fs::remove_file(&wheel);
    let _ = std::fs::remove_file(&rail);
}

#[test]
fn gauge_and_inclination_options_change_the_table() {
    // A wider gauge (1067 mm) with the same back-to-back (989 mm) opens the flangeway by
    // 1 mm per side: the rigid flange onset moves out by 1.0 ± 0.25 mm.
    let base = railslip_json(&["contact", "table", "--wheel", "cone"]);
    let wide = railslip_json(&[
        "contact",
        "table",
        "--wheel",
        "cone",
        "--gauge",
        "1.067",
        "--back-to-back",
        "0.989",
    ]);
    let onset = |v: &Value| v["flange_contact_onset_m"]["left"].as_f64().unwrap();
    assert!((onset(&wide) - onset(&base) - 0.001).abs() <= 0.25e-3);
    let clearance = |v: &Value| v["flangeway_clearance_m"].as_f64().unwrap();
    assert!((clearance(&wide) - clearance(&base) - 0.001).abs() <= 0.15e-3);
    let upright = railslip_json(&[
        "contact",
        "table",
        "--wheel",
        "cone",
        "--rail-inclination",
        "0",
    ]);
    assert_eq!(upright["rail_inclination"].as_f64().unwrap(), 0.0);
    let c = upright["left"]["rail_curvature_per_m"][80]
        .as_f64()
        .unwrap();
    assert!(
        (c - 12.5).abs() < 0.25,
        "upright: contact on the R80 shoulder, κ = {c}"
    );
}

#[test]
fn human_output_summarises() {
    let out = railslip(&["contact", "table", "--wheel", "cone"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("equivalent conicity      0.0513"), "{text}");
    assert!(
        text.contains("flange contact from      left wheel +7.00 mm, right wheel -7.00 mm"),
        "{text}"
    );
    assert!(text.lines().count() > 20);
}

#[test]
fn csv_has_one_row_per_shift() {
    let path = scratch("table.csv");
    let _ = std::fs::remove_file(&path);
    let p = path.display().to_string();
    let v = railslip_json(&["contact", "table", "--wheel", "worn", "--csv", &p]);
    let text = std::fs::read_to_string(&path).expect("csv written");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 162);
    let header: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(header[0], "shift_m");
    assert!(header.contains(&"left_rolling_radius_m"));
    assert!(header.contains(&"right_flange_contact"));
    for line in &lines[1..] {
        assert_eq!(line.split(',').count(), header.len());
    }
    let row: Vec<&str> = lines[81].split(',').collect();
    assert_eq!(row[0].parse::<f64>().unwrap(), 0.0);
    let col = header
        .iter()
        .position(|h| *h == "left_rolling_radius_m")
        .unwrap();
    assert_eq!(
        row[col].parse::<f64>().unwrap(),
        v["left"]["rolling_radius_m"][80].as_f64().unwrap()
    );
    let _ = std::fs::remove_file(&path);
}

#[test]
fn unwritable_csv_is_a_clear_error() {
    let out = railslip(&[
        "contact",
        "table",
        "--wheel",
        "new",
        "--csv",
        "/nonexistent-railslip-dir/table.csv",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("cannot write /nonexistent-railslip-dir/table.csv"),
        "{err}"
    );
}

/// Runs the table on a wheel file with `text` and returns stderr (exit code 2 asserted).
fn rejects_wheel(name: &str, text: &str) -> (String, String) {
    let path = write(name, text);
    let err = railslip_rejects(&["contact", "table", "--wheel", &path]);
    let _ = std::fs::remove_file(&path);
    (path, err)
}

/// The shipped new wheel with line `n` (1-based, counting from the first data line)
/// replaced by `line`; returns the text and the 1-based file line it lands on.
fn corrupt(n: usize, line: &str) -> (String, usize) {
    let text = new_wheel_text();
    let mut out = Vec::new();
    let mut file_line = 0;
    let mut data = 0;
    for (i, l) in text.lines().enumerate() {
        if !l.starts_with('#') && !l.trim().is_empty() {
            data += 1;
            if data == n {
                out.push(line.to_owned());
                file_line = i + 1;
                continue;
            }
        }
        out.push(l.to_owned());
    }
    (out.join("\n") + "\n", file_line)
}

#[test]
fn unreadable_profile_is_rejected() {
    let err = railslip_rejects(&["contact", "table", "--wheel", "/nonexistent/wheel.txt"]);
    assert!(err.contains("/nonexistent/wheel.txt: cannot read"), "{err}");
    let err = railslip_rejects(&[
        "contact",
        "table",
        "--wheel",
        "new",
        "--rail",
        "/nonexistent/rail.txt",
    ]);
    assert!(err.contains("/nonexistent/rail.txt: cannot read"), "{err}");
}

#[test]
fn missing_column_is_rejected_with_file_and_line() {
    let (text, line) = corrupt(40, "12.5");
    let (path, err) = rejects_wheel("missing-column.txt", &text);
    assert!(err.contains(&format!("{path}:{line}: expected 2")), "{err}");
    assert!(err.contains("found 1"), "{err}");
    let (text, line) = corrupt(41, "12.5 3.0 1.0");
    let (path, err) = rejects_wheel("three-columns.txt", &text);
    assert!(
        err.contains(&format!("{path}:{line}:")) && err.contains("found 3"),
        "{err}"
    );
}

#[test]
fn non_number_is_rejected_with_file_and_line() {
    let (text, line) = corrupt(50, "12.5 abc");
    let (path, err) = rejects_wheel("non-number.txt", &text);
    assert!(
        err.contains(&format!("{path}:{line}: z = 'abc' is not a number")),
        "{err}"
    );
}

#[test]
fn nan_is_rejected_with_file_and_line() {
    let (text, line) = corrupt(60, "NaN 1.0");
    let (path, err) = rejects_wheel("nan.txt", &text);
    assert!(
        err.contains(&format!("{path}:{line}: y = NaN is not a finite number")),
        "{err}"
    );
}

#[test]
fn non_monotone_profile_is_rejected_with_file_and_line() {
    let (text, line) = corrupt(70, "1.0 1.0");
    let (path, err) = rejects_wheel("non-monotone.txt", &text);
    assert!(
        err.contains(&format!(
            "{path}:{line}: lateral coordinate y = 1 mm does not increase"
        )),
        "{err}"
    );
}

#[test]
fn too_few_points_are_rejected() {
    let (path, err) = rejects_wheel("few.txt", "# three points\n0 0\n1 0\n2 0\n");
    assert!(
        err.contains(&format!("{path}: 3 points, a profile needs at least 10")),
        "{err}"
    );
}

#[test]
fn unknown_option_is_rejected() {
    let err = railslip_rejects(&["contact", "table", "--wheel", "new", "--flange-angle", "70"]);
    assert!(err.contains("--flange-angle"), "{err}");
}

#[test]
fn bad_gauge_is_rejected_with_the_value() {
    let err = railslip_rejects(&["contact", "table", "--wheel", "new", "--gauge", "-1"]);
    assert!(
        err.contains("table.gauge_m = -1 is outside [0.5, 2]"),
        "{err}"
    );
    let err = railslip_rejects(&["contact", "table", "--wheel", "new", "--gauge", "NaN"]);
    assert!(err.contains("table.gauge_m is NaN"), "{err}");
    let err = railslip_rejects(&["contact", "table", "--wheel", "new", "--gauge", "abc"]);
    assert!(err.contains("--gauge"), "{err}");
    let err = railslip_rejects(&[
        "contact",
        "table",
        "--wheel",
        "new",
        "--rail-inclination",
        "1:0",
    ]);
    assert!(err.contains("--rail-inclination"), "{err}");
    let err = railslip_rejects(&[
        "contact",
        "table",
        "--wheel",
        "new",
        "--back-to-back",
        "1.060",
    ]);
    assert!(err.contains("does not fit the gauge"), "{err}");
}
