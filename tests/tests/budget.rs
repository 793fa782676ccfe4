//! `railslip budget` end to end: the JSON keys hold together (quantiles ordered, the
//! budget exactly 1e9/H, the margins and the verdict consistent with them), the text table
//! shows the same, bad input is refused with exit code 2, the real-time settings are
//! granted where the process may have them and refused where not, and the machine's
//! wake-up latency agrees with cyclictest's (rt-tests) under the same settings.

use std::process::Command;

use railslip_tests::{
    last_online_cpu, railslip, railslip_json, railslip_rejects, realtime_permitted,
};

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
    // The machine's wake-up latency at the step period: as many wake-ups as steps (3 000
    // at 3 kHz is 1 s, under the 10 s cap), quantiles ordered, the second margin the
    // budget over both p99.99 together.
    assert_eq!(v["wakeups"], 3000);
    let (w50, w99, w9999, wmax) = (
        ns(&v, "wakeup_median_ns"),
        ns(&v, "wakeup_p99_ns"),
        ns(&v, "wakeup_p9999_ns"),
        ns(&v, "wakeup_max_ns"),
    );
    assert!(
        w50 > 0 && w50 <= w99 && w99 <= w9999 && w9999 <= wmax,
        "{v}"
    );
    assert_eq!(
        num(&v, "margin_with_wakeup"),
        budget_ns / (p9999 + w9999) as f64
    );
    assert!(num(&v, "margin_with_wakeup") < margin);
    assert_eq!(
        v["granted"],
        serde_json::json!({"rt_priority": null, "cpu": null, "mlock": null}),
        "nothing asked, nothing in force"
    );
}

/// `--wakeups` sets the count of wake-ups (its default, capped at 10 s of periods, is
/// checked in host/src/cli/budget.rs without waiting 10 s).
#[test]
fn the_wake_up_count_is_set_by_wakeups() {
    let v = railslip_json(&[
        "budget",
        "--step-hz",
        "20000",
        "--steps",
        "300",
        "--wakeups",
        "1234",
    ]);
    assert_eq!(v["wakeups"], 1234);
    assert!(v["wakeup_missed"].as_u64().is_some(), "{v}");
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
        "settings      none",
        "median",
        "p99 ",
        "p99.99",
        "max",
        "budget",
        "margin ",
        "margin+wake",
        "fits",
        "real time",
    ] {
        assert!(
            text.lines().any(|l| l.starts_with(row)),
            "no `{row}` row:\n{text}"
        );
    }
    assert!(text.contains("100.000 µs"), "the 100 µs budget:\n{text}");
    // Two columns: the step and the wake-up, each in µs.
    let median = text.lines().find(|l| l.starts_with("median")).unwrap();
    assert_eq!(median.matches(" µs").count(), 2, "{median}");
    assert!(
        text.lines()
            .any(|l| l.contains("step") && l.contains("wake-up"))
    );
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
    let e = railslip_rejects(&["budget", "--step-hz", "1000", "--wakeups", "0"]);
    assert!(e.contains("--wakeups 0"), "{e}");
}

/// Out of SCHED_FIFO's range and no such CPU are refused whoever runs it: one line, exit
/// code 2, nothing on stdout.
#[test]
fn real_time_settings_out_of_range_are_refused() {
    for p in ["0", "100"] {
        let e = railslip_rejects(&[
            "budget",
            "--step-hz",
            "1000",
            "--steps",
            "10",
            "--rt-priority",
            p,
        ]);
        assert!(
            e.contains(&format!(
                "--rt-priority {p} is outside SCHED_FIFO's range 1..=99"
            )),
            "{e}"
        );
        assert_eq!(e.trim_end().lines().count(), 1, "{e}");
    }
    let e = railslip_rejects(&[
        "budget",
        "--step-hz",
        "1000",
        "--steps",
        "10",
        "--cpu",
        "4096",
    ]);
    assert!(e.contains("--cpu 4096: no such CPU (online: "), "{e}");
    let e = railslip_rejects(&["budget", "--step-hz", "1000", "--rt-priority", "x"]);
    assert!(e.contains("--rt-priority"), "{e}");
}

/// The median of a cyclictest histogram (`-h`: lines `µs count`, then `#` lines), µs.
fn histogram_median_us(text: &str) -> f64 {
    let buckets: Vec<(u64, u64)> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .filter_map(|l| {
            let mut it = l.split_whitespace();
            Some((it.next()?.parse().ok()?, it.next()?.parse().ok()?))
        })
        .collect();
    let total: u64 = buckets.iter().map(|b| b.1).sum();
    assert!(total > 0, "no cyclictest histogram in:\n{text}");
    let mut seen = 0;
    for (us, n) in buckets {
        seen += n;
        if 2 * seen >= total {
            // Bucket k holds latencies in [k, k+1) µs: its middle.
            return us as f64 + 0.5;
        }
    }
    unreachable!("the cumulative count reaches the total")
}

/// Where the process may have them (CI runs as root), `--rt-priority 80 --cpu K --mlock`
/// are granted and reported as in force; the wake-up latency measured under them agrees
/// with cyclictest's under the same settings (SCHED_FIFO 80, CPU K, mlockall, 100 µs
/// absolute deadlines). Where it may not, they are refused as not permitted.
///
/// The check compares medians, within a factor of 3: both measure the same kernel path
/// (timer interrupt, wake-up, switch to the thread, clock read), so on a quiet machine they
/// differ by well under 1 µs; these virtual machines are preempted by their host and share
/// it with other jobs, which moves the median by tens of per cent between runs and the
/// maximum by orders of magnitude, so maxima are not compared. A factor of 3 still catches
/// a wrong unit (1000×), a loop that drifts instead of keeping absolute deadlines, or the
/// 50 µs default timer slack left in place.
#[test]
fn real_time_settings_are_granted_or_refused_and_the_wake_up_latency_agrees_with_cyclictest() {
    let cpu = last_online_cpu().to_string();
    let rt = ["--rt-priority", "80", "--cpu", cpu.as_str(), "--mlock"];
    let mut args = vec![
        "budget",
        "--step-hz",
        "10000",
        "--steps",
        "2000",
        "--wakeups",
        "20000",
    ];
    args.extend(rt);
    if !realtime_permitted() {
        let e = railslip_rejects(&args);
        assert!(
            e.contains("--rt-priority 80: SCHED_FIFO not permitted"),
            "{e}"
        );
        let e = railslip_rejects(&["budget", "--step-hz", "1000", "--steps", "10", "--mlock"]);
        assert!(e.contains("--mlock: mlockall"), "{e}");
        eprintln!("not permitted SCHED_FIFO and mlockall here: checked that both are refused");
        return;
    }
    let v = railslip_json(&args);
    assert_eq!(
        v["granted"],
        serde_json::json!({"rt_priority": 80, "cpu": last_online_cpu(), "mlock": true}),
        "{v}"
    );
    assert_eq!(v["wakeups"], 20000);
    let ours_us = ns(&v, "wakeup_median_ns") as f64 * 1e-3;
    let text = railslip(&args);
    let table = String::from_utf8_lossy(&text.stdout);
    assert!(
        table.contains(&format!(
            "settings      SCHED_FIFO 80, CPU {cpu}, memory locked"
        )),
        "{table}"
    );
    let Ok(out) = Command::new("cyclictest")
        .args([
            "-t1",
            "-p80",
            "-a",
            cpu.as_str(),
            "-m",
            "-i100",
            "-l20000",
            "-q",
            "-h",
            "10000",
            "--default-system",
        ])
        .output()
    else {
        eprintln!("SKIPPED: cyclictest is not installed (rt-tests; scripts/setup test)");
        return;
    };
    assert!(
        out.status.success(),
        "cyclictest: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let theirs_us = histogram_median_us(&String::from_utf8_lossy(&out.stdout));
    let ratio = ours_us / theirs_us;
    eprintln!("median wake-up latency: railslip {ours_us:.2} µs, cyclictest {theirs_us:.1} µs");
    assert!(
        (1.0 / 3.0..=3.0).contains(&ratio),
        "median wake-up latency: railslip {ours_us:.2} µs, cyclictest {theirs_us:.1} µs"
    );
}
