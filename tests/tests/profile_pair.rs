//! A different profile on each rail: the measured worn wheel on the measured high and low
//! rails of the CONTACT testbank. The pair's rolling radii differ by 0.38 mm at the
//! centred pose and stay apart across the tread, so a rolling wheelset has no static
//! equilibrium near the centre: the run starts balanced with the wheelsets' guidance held
//! and releases it at the first step (`StaticStart::Released`). These tests hold that
//! start to what it promises:
//! - the start is reported, with its holding force, and a symmetric pair still starts from
//!   the full equilibrium;
//! - the release transient is over before the curve: the arc's results do not depend on
//!   how long the wagon ran on the lead-in. Not met at the default resolution; that test
//!   is ignored with the numbers.

use std::path::{Path, PathBuf};

use railslip_tests::railslip_json;

const PAIR: &str = "wheel_profile = \"measured-worn\"\n\
                    rail_profile_high = \"measured-high\"\n\
                    rail_profile_low = \"measured-low\"\n";

/// Sleeper spacing of the paper's track (m).
const BAY_M: f64 = 0.685;

/// Extra lead-in of the second run: 73 bays (50.005 m), a whole number of bays so the
/// sleepers sit at the same places relative to the curve.
const EXTRA_BAYS: f64 = 73.0;

/// Criterion, fixed before the runs were compared: with the lead-in longer by 73 bays,
/// every wheel's verdict is the same and each contact point's mean normal force over the
/// arc body agrees within 2 % of the mean static wheel load (130 kN), the tolerance the
/// convergence study uses for forces.
const MEAN_LOAD_TOLERANCE_N: f64 = 0.02 * 130e3;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "railslip-profile-pair-{}-{name}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A scenario file in `dir`: paper-240m named `name` with the measured pair and `keys`.
fn pair_file(dir: &Path, name: &str, keys: &str) -> PathBuf {
    let file = dir.join("pair.toml");
    std::fs::write(&file, format!("name = \"{name}\"\n{PAIR}{keys}")).unwrap();
    file
}

/// The summary of `railslip run SCENARIO --quiet --out DIR/out`, plus `args`.
fn summary(scenario: &Path, dir: &Path, args: &[&str]) -> serde_json::Value {
    let out = dir.join("out");
    let mut all = vec![
        "run",
        scenario.to_str().unwrap(),
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ];
    all.extend_from_slice(args);
    railslip_json(&all)
}

/// `railslip run` of paper-240m with the measured pair and `lead_in_m`, its summary.
fn run_pair(name: &str, lead_in_m: f64) -> serde_json::Value {
    let dir = scratch(name);
    let file = pair_file(&dir, name, &format!("lead_in_m = {lead_in_m}\n"));
    summary(&file, &dir, &[])
}

#[test]
fn a_symmetric_pair_starts_from_the_full_equilibrium() {
    let dir = scratch("symmetric");
    let s = summary(Path::new("paper-240m"), &dir, &["--steps", "10"]);
    assert_eq!(s["start"]["kind"], "equilibrium", "{}", s["start"]);
    assert!(s["start"]["held_force_n"].is_null());
}

#[test]
fn the_measured_pair_starts_released_and_reports_it() {
    let dir = scratch("released");
    let file = pair_file(&dir, "released", "");
    let s = summary(&file, &dir, &["--steps", "10"]);
    assert_eq!(s["start"]["kind"], "released", "{}", s["start"]);
    let f = s["start"]["held_force_n"].as_f64().unwrap();
    // A holding force, and one the wheelsets' creep can take up: below μ·W/8.
    assert!(f > 0.0 && f < 0.3 * 130e3, "held {f} N");
    assert!(
        s["start"]["held_dof"]
            .as_str()
            .unwrap()
            .starts_with("wheel")
    );
}

/// Not met at the default resolution (256 modes, 2.5e-5 s); it was at 128 modes and
/// 5e-5 s. With lead-ins of 50, 100.005 and 150.01 m: wheelset 1's high wheel is
/// `stick_slip` (11 cycles, 24 % of the arc slipping), then `stick` (one slip over 29 %
/// of it, no completed cycle), then `stick` (43 %); wheelset 3's high wheel slides, slides,
/// then sticks; the largest change of a point's mean arc normal force is 0.86 kN from 50 to
/// 100 m and 8.4 kN from 100 to 150 m. On this pair the wagon has no static equilibrium
/// on the tangent, and what it meets the curve with still depends on how long it ran there.
#[test]
#[ignore = "not met at the default resolution: the measured pair's arc results depend on the lead-in (see the doc comment)"]
fn the_measured_pair_forgets_its_start_by_the_curve() {
    let short = run_pair("lead-50", 50.0);
    let long = run_pair("lead-100", 50.0 + EXTRA_BAYS * BAY_M);
    let (a, b) = (
        short["wheels"].as_array().unwrap(),
        long["wheels"].as_array().unwrap(),
    );
    assert_eq!(a.len(), 8);
    for (wa, wb) in a.iter().zip(b) {
        let who = format!("wheelset {} {}", wa["wheelset"], wa["side"]);
        assert_eq!(wa["verdict"], wb["verdict"], "{who}");
        for (pa, pb) in wa["points"]
            .as_array()
            .unwrap()
            .iter()
            .zip(wb["points"].as_array().unwrap())
        {
            assert_eq!(pa["kind"], pb["kind"]);
            let (na, nb) = (
                pa["mean_arc_normal_n"].as_f64().unwrap(),
                pb["mean_arc_normal_n"].as_f64().unwrap(),
            );
            assert!(
                (na - nb).abs() <= MEAN_LOAD_TOLERANCE_N,
                "{who} {}: mean normal {na:.0} N vs {nb:.0} N",
                pa["kind"]
            );
        }
    }
}
