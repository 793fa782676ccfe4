//! `railslip budget` end to end: the JSON keys hold together (quantiles ordered, the
//! budget exactly 1e9/H, the margin and the verdict consistent with them), the text table
//! shows the same, and bad input is refused with exit code 2.

use railslip_tests::{railslip, railslip_json, railslip_rejects};

fn ns(v: &serde_json::Value, key: &str) -> u64 {
    v[key]
        .as_u64()
        .unwrap_or_else(|| panic!("{key} is not a count of ns: {v}"))
}

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number: {v}"))
}

#[test]
fn json_keys_are_consistent() {
    // 3 kHz: a budget of 333 333.33… ns, not a round number, so "exact" means something.
    let v = railslip_json(&[
        "budget",
        "paper-240m",
        "--step-hz",
        "3000",
        "--steps",
        "3000",
    ]);
    let (p50, p99, p9999, max) = (
        ns(&v, "median_ns"),
        ns(&v, "p99_ns"),
        ns(&v, "p9999_ns"),
        ns(&v, "max_ns"),
    );
    assert!(p50 > 0 && p50 <= p99 && p99 <= p9999 && p9999 <= max, "{v}");
    let budget_ns = num(&v, "budget_ns");
    assert_eq!(budget_ns, 1e9 / 3000.0);
    let margin = num(&v, "margin");
    assert_eq!(margin, budget_ns / p9999 as f64);
    assert_eq!(v["fits"].as_bool(), Some(margin >= 2.0), "{v}");
    assert_eq!(v["steps"], 3000);
    assert_eq!(v["scenario"], "paper-240m");
    assert_eq!(v["modes"], railslip::scenario::spec::SCENARIO_MODES);
    let mean = num(&v, "mean_ns");
    assert!(mean >= 1.0 && mean <= max as f64, "{v}");
}

/// A rate no machine meets (1 THz: a budget of 1 ps) does not fit; the verdict follows
/// the margin, not a default.
#[test]
fn an_impossible_rate_does_not_fit() {
    let v = railslip_json(&["budget", "--step-hz", "1e12", "--steps", "200"]);
    assert_eq!(num(&v, "budget_ns"), 1e-3);
    assert!(num(&v, "margin") < 1e-3, "{v}");
    assert_eq!(v["fits"], false);
}

#[test]
fn the_text_report_is_a_table_of_the_same() {
    let out = railslip(&["budget", "--step-hz", "10000", "--steps", "500"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    for row in [
        "median",
        "p99 ",
        "p99.99",
        "max",
        "budget",
        "margin",
        "fits",
        "real time",
    ] {
        assert!(
            text.lines().any(|l| l.starts_with(row)),
            "no `{row}` row:\n{text}"
        );
    }
    assert!(text.contains("100.000 µs"), "the 100 µs budget:\n{text}");
}

#[test]
fn bad_input_is_refused() {
    for rate in [
        "--step-hz=0",
        "--step-hz=-5",
        "--step-hz=NaN",
        "--step-hz=inf",
    ] {
        let e = railslip_rejects(&["budget", rate, "--steps", "10"]);
        assert!(e.contains("--step-hz"), "{rate}: {e}");
    }
    let e = railslip_rejects(&["budget", "paper-240", "--step-hz", "1000"]);
    assert!(e.contains("unknown scenario `paper-240`"), "{e}");
    let e = railslip_rejects(&["budget", "--step-hz", "1000", "--steps", "0"]);
    assert!(e.contains("--steps 0"), "{e}");
    railslip_rejects(&["budget", "--steps", "10"]);
}
