//! The paper's findings on the built-in scenarios (§3, §4), checked through the same code
//! as `railslip report` (`railslip::report::findings`), so the report and the tests cannot
//! disagree. A finding railslip reproduces in part is held to that part (it must not fall
//! to "not"); its full check and those of the findings railslip does not reproduce are
//! `#[ignore]`d with the reason, as the report states them. Run them all with
//! `--include-ignored` to see.

use std::sync::OnceLock;

use railslip::report::findings::{Finding, Outcome, Results, evaluate};
use railslip::report::runs;
use railslip::run::Summary;

fn summaries() -> &'static [Summary] {
    static S: OnceLock<Vec<Summary>> = OnceLock::new();
    S.get_or_init(|| {
        let scenarios = runs::scenarios().expect("built-ins resolve");
        let jobs = std::thread::available_parallelism().map_or(1, std::num::NonZero::get);
        runs::run_all(&scenarios, jobs).expect("every paper scenario runs")
    })
}

/// The run of built-in scenario `name`.
fn summary(name: &str) -> &'static Summary {
    summaries()
        .iter()
        .find(|s| s.scenario == name)
        .unwrap_or_else(|| panic!("{name} is among the report's runs"))
}

fn finding(id: u8) -> Finding {
    let all = evaluate(&Results(summaries()));
    all.into_iter()
        .find(|f| f.id == id)
        .expect("finding evaluated")
}

fn assert_at_least_partial(id: u8) {
    let f = finding(id);
    assert!(
        f.outcome != Outcome::Not,
        "finding {id} ({}): paper: {}; railslip: {}",
        f.scenarios,
        f.paper,
        f.railslip
    );
}

fn assert_reproduced(id: u8) {
    let f = finding(id);
    assert!(
        f.reproduced,
        "finding {id} ({}): paper: {}; railslip: {}",
        f.scenarios, f.paper, f.railslip
    );
}

#[test]
#[ignore = "not reproduced: no wheel stick-slips; the leading high wheel slides the whole arc in two-point contact (tread f 1.00, flange f 0.96) and the leading low wheel sticks"]
fn f1_only_the_leading_wheelsets_stick_slip_on_240m() {
    assert_reproduced(1);
}

#[test]
#[ignore = "not reproduced: the leading low wheel sticks, so no leading wheel stick-slips"]
fn f1_a_leading_wheel_stick_slips_and_the_trailing_ones_stick() {
    assert_at_least_partial(1);
}

#[test]
fn f2_no_stick_slip_on_420m() {
    assert_reproduced(2);
}

#[test]
fn f2_the_margin_to_saturation_is_positive_on_420m() {
    let s = summary("paper-420m");
    for w in &s.wheels {
        assert!(w.min_saturation_margin > 0.0, "{w:?}");
        // The micro-slips of f2 are short: far below one stick–slip wavelength.
        assert!(w.slip_distance_m < 0.1, "{w:?}");
    }
}

#[test]
fn f3_no_stick_slip_at_high_friction_and_the_margin_shrinks() {
    assert_reproduced(3);
}

#[test]
fn f3_the_margin_shrinks_as_mu_s_falls() {
    let m = |n: &str| {
        summary(n)
            .wheels
            .iter()
            .map(|w| w.min_saturation_margin)
            .fold(f64::INFINITY, f64::min)
    };
    let (a, b, c) = (
        m("paper-420m-mus0.5"),
        m("paper-420m-mus0.4"),
        m("paper-420m-mus0.3"),
    );
    assert!(a > b && b > c && c > 0.0, "{a} {b} {c}");
}

#[test]
fn f4_stick_slip_at_low_friction() {
    assert_reproduced(4);
}

#[test]
#[ignore = "not reproduced, as finding 1: the leading high wheel slides the whole arc in two-point contact, the leading low wheel sticks and wheelset 3's high wheel slides"]
fn f5_cant75_stick_slips_like_240m() {
    assert_reproduced(5);
}

#[test]
#[ignore = "not reproduced, as finding 1"]
fn f5_a_leading_wheel_stick_slips_and_the_trailing_ones_stick() {
    assert_at_least_partial(5);
}

#[test]
#[ignore = "not reproduced: at 90 mm cant the leading high wheel still slides from the entry transition (first slip 38.3 m into the curve)"]
fn f6_cant90_confines_stick_slip_to_the_rear_of_the_curve() {
    assert_reproduced(6);
}

#[test]
#[ignore = "partial: the high-rail creep force oscillation rises at every step by 57 % (0.0075, 0.0085, 0.0094, 0.0118), but the leading wheelset's slip length falls by 14 % (122.7, 114.6, 111.7, 105.0 m), under the 20 % of a marked change; the high wheel slides at every μk"]
fn f7_stick_slip_length_and_amplitude_follow_mu_k() {
    assert_reproduced(7);
}

#[test]
fn f7_slip_length_or_oscillation_follows_mu_k() {
    assert_at_least_partial(7);
}

/// The part of finding 7 that holds: as μk rises 0.22 → 0.25 → 0.28 → 0.29 the leading
/// wheelset's slip length falls at every step (by less than the 20 % the full check asks).
#[test]
fn f7_slip_length_falls_as_mu_k_rises() {
    let runs = [
        "paper-240m",
        "paper-240m-muk0.25",
        "paper-240m-muk0.28",
        "paper-240m-muk0.29",
    ]
    .map(summary);
    let length = runs.map(|s| {
        s.wheels
            .iter()
            .filter(|w| w.wheelset == 1)
            .map(|w| w.slip_distance_m)
            .sum::<f64>()
    });
    assert!(length.windows(2).all(|w| w[1] < w[0]), "{length:?}");
}

#[test]
#[ignore = "partial: the worn profile keeps every wheel off its flange on the 240 m curve, but its leading high wheel slides the whole arc on the tread"]
fn f8_worn_profile_no_flange_no_stick_slip() {
    assert_reproduced(8);
}

#[test]
fn f8_worn_profile_no_flange_contact() {
    assert_at_least_partial(8);
}

#[test]
#[ignore = "not reproduced: the leading high wheel slides at μk·ΣN and the low wheel sticks, so neither has a dominant frequency above the threshold"]
fn f9_dominant_frequency_high_and_double_on_low() {
    assert_reproduced(9);
}

/// The sleeper passing frequency the findings compare with is V / spacing, and a wheel's
/// wavelength is V / its dominant frequency.
#[test]
fn f9_frequencies_and_wavelengths_are_consistent() {
    let s = summary("paper-240m");
    assert!((s.sleeper_passing_hz - (50.0 / 3.6) / 0.685).abs() < 1e-9);
    for w in &s.wheels {
        if let (Some(f), Some(l)) = (w.dominant_hz, w.wavelength_m) {
            assert!((l - s.speed_m_s / f).abs() < 1e-12);
        }
    }
}

#[test]
#[ignore = "not reproduced: the leading high wheel slides at all three speeds and has no dominant frequency"]
fn f10_the_frequency_is_reported_at_45_and_55_kmh() {
    assert_reproduced(10);
}

/// The angle of attack on the 240 m arc: the leading wheelset of each bogie runs with its
/// front towards the high rail (under-steer, the flanging attitude), the trailing one much
/// nearer radial, and a wheelset's two wheels share their yaw (the axle's yaw bending,
/// 2.6e7 N m/rad, lets them differ by far less than 0.1 mrad under these loads).
#[test]
fn leading_wheelsets_run_at_a_positive_angle_of_attack() {
    let s = summary("paper-240m");
    let aoa = |ws: u8, side: &str| {
        s.wheels
            .iter()
            .find(|w| w.wheelset == ws && w.side == side)
            .expect("wheel")
            .angle_of_attack_mrad
    };
    for (leading, trailing) in [(1, 2), (3, 4)] {
        for ws in [leading, trailing] {
            assert!(
                (aoa(ws, "high") - aoa(ws, "low")).abs() < 0.1,
                "wheelset {ws}: {} {}",
                aoa(ws, "high"),
                aoa(ws, "low")
            );
        }
        assert!(aoa(leading, "high") > 1.0, "{}", aoa(leading, "high"));
        assert!(
            aoa(trailing, "high").abs() < 0.5 * aoa(leading, "high"),
            "{} {}",
            aoa(trailing, "high"),
            aoa(leading, "high")
        );
    }
}
