//! The paper's findings (§3, §4) as checks on railslip's summaries: each says what the
//! paper found, what railslip found, and whether that reproduces it.
//!
//! Conventions: wheelsets 1 and 3 lead their bogies, 2 and 4 trail (the paper's Figure 3
//! compares a bogie's leading and trailing wheelsets). A wheel "stick-slips" when its tread
//! point slips at least once on the curve (`WheelSummary::stick_slip`).

use crate::run::Summary;
use crate::run::wheel_stats::WheelSummary;

/// One finding of the paper against railslip.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Finding {
    /// Number in the list (1–10).
    pub id: u8,
    /// The scenarios it looks at.
    pub scenarios: String,
    /// What the paper reports.
    pub paper: String,
    /// What railslip finds.
    pub railslip: String,
    /// Whether railslip reproduces it.
    pub reproduced: bool,
}

/// Summaries by scenario name.
pub struct Results<'a>(pub &'a [Summary]);

impl Results<'_> {
    /// The summary of `name`.
    pub fn get(&self, name: &str) -> Option<&Summary> {
        self.0.iter().find(|s| s.scenario == name)
    }
}

fn wheel<'a>(s: &'a Summary, ws: u8, side: &str) -> Option<&'a WheelSummary> {
    s.wheels.iter().find(|w| w.wheelset == ws && w.side == side)
}

fn slipping(s: &Summary) -> Vec<String> {
    s.wheels
        .iter()
        .filter(|w| w.stick_slip)
        .map(|w| format!("{}{}", w.wheelset, &w.side[..1]))
        .collect()
}

fn list(v: &[String]) -> String {
    if v.is_empty() {
        "none".into()
    } else {
        v.join(" ")
    }
}

fn min_margin(s: &Summary) -> f64 {
    s.wheels
        .iter()
        .map(|w| w.min_saturation_margin)
        .fold(f64::INFINITY, f64::min)
}

/// Every finding that the summaries allow to check (a missing scenario skips its finding).
pub fn evaluate(r: &Results) -> Vec<Finding> {
    let mut out = Vec::new();
    let checks: [fn(&Results) -> Option<Finding>; 10] = [
        f1_leading_only,
        f2_420_no_slip,
        f3_high_friction_margin,
        f4_low_friction_slip,
        f5_cant75,
        f6_cant90_rear,
        f7_kinetic,
        f8_worn,
        f9_frequency,
        f10_speed,
    ];
    for c in checks {
        if let Some(f) = c(r) {
            out.push(f);
        }
    }
    out
}

/// Leading wheelset 1 both wheels slip; trailing 2 and 4 none, their creep force oscillating.
fn leading_pattern(s: &Summary) -> (bool, String) {
    let lead = ["high", "low"]
        .iter()
        .all(|side| wheel(s, 1, side).is_some_and(|w| w.stick_slip));
    let trailing: Vec<&WheelSummary> = s
        .wheels
        .iter()
        .filter(|w| w.wheelset == 2 || w.wheelset == 4)
        .collect();
    let trailing_stick = trailing.iter().all(|w| !w.stick_slip);
    let oscillates = trailing.iter().any(|w| w.dominant_hz.is_some());
    let text = format!(
        "slipping wheels: {}; trailing wheelsets' creep force oscillating: {}",
        list(&slipping(s)),
        if oscillates { "yes" } else { "no" }
    );
    (lead && trailing_stick && oscillates, text)
}

fn f1_leading_only(r: &Results) -> Option<Finding> {
    let s = r.get("paper-240m")?;
    let (ok, text) = leading_pattern(s);
    Some(Finding {
        id: 1,
        scenarios: "paper-240m".into(),
        paper: "both wheels of the leading wheelset stick-slip over the curve; the trailing \
                wheelset does not, though its creep force oscillates"
            .into(),
        railslip: text,
        reproduced: ok,
    })
}

fn f2_420_no_slip(r: &Results) -> Option<Finding> {
    let s = r.get("paper-420m")?;
    let slip = slipping(s);
    let m = min_margin(s);
    Some(Finding {
        id: 2,
        scenarios: "paper-420m".into(),
        paper: "no wheel stick-slips; the creep force stays below saturation".into(),
        railslip: format!(
            "slipping wheels: {} ({} slip events, {:.2} m); min margin to saturation {m:.3}",
            list(&slip),
            s.wheels.iter().map(|w| w.slip_events).sum::<u32>(),
            s.wheels.iter().map(|w| w.slip_distance_m).sum::<f64>()
        ),
        reproduced: slip.is_empty() && m > 0.0,
    })
}

fn f3_high_friction_margin(r: &Results) -> Option<Finding> {
    let names = [
        "paper-420m-mus0.5",
        "paper-420m-mus0.4",
        "paper-420m-mus0.3",
    ];
    let s: Vec<&Summary> = names.iter().map(|n| r.get(n)).collect::<Option<_>>()?;
    let margins: Vec<f64> = s.iter().map(|x| min_margin(x)).collect();
    let none = s.iter().all(|x| slipping(x).is_empty());
    let shrinking = margins.windows(2).all(|w| w[1] < w[0]);
    Some(Finding {
        id: 3,
        scenarios: names.join(", "),
        paper: "no stick-slip at μs 0.5, 0.4, 0.3; the margin to saturation shrinks as μs falls"
            .into(),
        railslip: format!(
            "slipping: {}; min margins {:.3} / {:.3} / {:.3}",
            s.iter()
                .map(|x| list(&slipping(x)))
                .collect::<Vec<_>>()
                .join(" | "),
            margins[0],
            margins[1],
            margins[2]
        ),
        reproduced: none && shrinking,
    })
}

fn f4_low_friction_slip(r: &Results) -> Option<Finding> {
    let names = ["paper-420m-mus0.2", "paper-420m-mus0.1"];
    let s: Vec<&Summary> = names.iter().map(|n| r.get(n)).collect::<Option<_>>()?;
    Some(Finding {
        id: 4,
        scenarios: names.join(", "),
        paper: "stick-slip occurs at μs 0.2 and 0.1".into(),
        railslip: format!(
            "slipping: {}",
            s.iter()
                .map(|x| list(&slipping(x)))
                .collect::<Vec<_>>()
                .join(" | ")
        ),
        reproduced: s.iter().all(|x| !slipping(x).is_empty()),
    })
}

fn f5_cant75(r: &Results) -> Option<Finding> {
    let s = r.get("paper-240m-cant75")?;
    let (ok, text) = leading_pattern(s);
    Some(Finding {
        id: 5,
        scenarios: "paper-240m-cant75".into(),
        paper: "stick-slip as on paper-240m".into(),
        railslip: text,
        reproduced: ok,
    })
}

fn f6_cant90_rear(r: &Results) -> Option<Finding> {
    let s = r.get("paper-240m-cant90")?;
    // The curve is 2 × 50 m of transition + 100 m of arc: its rear part starts at 100 m.
    let firsts: Vec<f64> = s.wheels.iter().filter_map(|w| w.first_slip_m).collect();
    let earliest = firsts.iter().copied().fold(f64::INFINITY, f64::min);
    Some(Finding {
        id: 6,
        scenarios: "paper-240m-cant90".into(),
        paper: "stick-slip confined to the rear part of the curve".into(),
        railslip: format!(
            "slipping: {}; earliest slip {} m into the 200 m curve",
            list(&slipping(s)),
            if earliest.is_finite() {
                format!("{earliest:.1}")
            } else {
                "-".into()
            }
        ),
        reproduced: !firsts.is_empty() && earliest >= 100.0,
    })
}

fn f7_kinetic(r: &Results) -> Option<Finding> {
    let names = [
        "paper-240m",
        "paper-240m-muk0.25",
        "paper-240m-muk0.28",
        "paper-240m-muk0.29",
    ];
    let s: Vec<&Summary> = names.iter().map(|n| r.get(n)).collect::<Option<_>>()?;
    let length: Vec<f64> = s
        .iter()
        .map(|x| {
            x.wheels
                .iter()
                .filter(|w| w.wheelset == 1)
                .map(|w| w.slip_distance_m)
                .sum()
        })
        .collect();
    let amplitude: Vec<f64> = s
        .iter()
        .map(|x| wheel(x, 1, "high").map_or(0.0, |w| w.creep_force_oscillation))
        .collect();
    let monotonic =
        |v: &[f64]| v.windows(2).all(|w| w[1] < w[0]) || v.windows(2).all(|w| w[1] > w[0]);
    Some(Finding {
        id: 7,
        scenarios: names.join(", "),
        paper: "μk 0.22 → 0.29 changes the length and magnitude of stick-slip markedly".into(),
        railslip: format!(
            "leading wheelset slip length {} m; high-rail creep force oscillation (RMS) {}",
            length
                .iter()
                .map(|x| format!("{x:.1}"))
                .collect::<Vec<_>>()
                .join(" / "),
            amplitude
                .iter()
                .map(|x| format!("{x:.4}"))
                .collect::<Vec<_>>()
                .join(" / ")
        ),
        reproduced: monotonic(&length) && monotonic(&amplitude),
    })
}

fn f8_worn(r: &Results) -> Option<Finding> {
    let s = r.get("paper-240m-worn")?;
    let flange = s
        .wheels
        .iter()
        .map(|w| w.max_flange_normal_n)
        .fold(0.0, f64::max);
    let slip = slipping(s);
    Some(Finding {
        id: 8,
        scenarios: "paper-240m-worn".into(),
        paper: "no flange contact and no stick-slip with the worn profile".into(),
        railslip: format!(
            "peak flange normal force {:.1} kN; slipping: {}",
            flange * 1e-3,
            list(&slip)
        ),
        reproduced: flange == 0.0 && slip.is_empty(),
    })
}

fn f9_frequency(r: &Results) -> Option<Finding> {
    let s = r.get("paper-240m")?;
    let high = wheel(s, 1, "high")?.dominant_hz;
    let low = wheel(s, 1, "low")?.dominant_hz;
    let ratio = match (high, low) {
        (Some(h), Some(l)) => Some(l / h),
        _ => None,
    };
    let fmt = |x: Option<f64>| x.map_or_else(|| "none".to_string(), |v| format!("{v:.2} Hz"));
    Some(Finding {
        id: 9,
        scenarios: "paper-240m".into(),
        paper: format!(
            "high rail 23.5 Hz (sleeper passing {:.1} Hz); low rail double the basic frequency",
            s.sleeper_passing_hz
        ),
        railslip: format!(
            "leading wheelset: high rail {}, low rail {}; low/high {}",
            fmt(high),
            fmt(low),
            ratio.map_or_else(|| "-".into(), |x| format!("{x:.2}"))
        ),
        reproduced: high.is_some_and(|h| (h - 23.5).abs() / 23.5 < 0.15)
            && ratio.is_some_and(|x| (x - 2.0).abs() < 0.2),
    })
}

fn f10_speed(r: &Results) -> Option<Finding> {
    let names = ["paper-240m-45kmh", "paper-240m", "paper-240m-55kmh"];
    let s: Vec<&Summary> = names.iter().map(|n| r.get(n)).collect::<Option<_>>()?;
    let f: Vec<Option<f64>> = s
        .iter()
        .map(|x| wheel(x, 1, "high").and_then(|w| w.dominant_hz))
        .collect();
    let text: Vec<String> = s
        .iter()
        .zip(f.iter())
        .map(|(x, f)| match f {
            Some(f) => format!(
                "{:.0} km/h: {f:.2} Hz, λ {:.3} m",
                x.speed_m_s * 3.6,
                x.speed_m_s / f
            ),
            None => format!("{:.0} km/h: no oscillation", x.speed_m_s * 3.6),
        })
        .collect();
    let verdict = if f.iter().all(Option::is_some) {
        let fs: Vec<f64> = f.iter().flatten().copied().collect();
        let spread = |v: &[f64]| {
            let (lo, hi) = v
                .iter()
                .fold((f64::INFINITY, 0.0_f64), |(a, b), &x| (a.min(x), b.max(x)));
            (hi - lo) / hi
        };
        let lambdas: Vec<f64> = s.iter().zip(&fs).map(|(x, f)| x.speed_m_s / f).collect();
        if spread(&fs) < spread(&lambdas) {
            format!(
                "the frequency stays fixed (spread {:.1} % against {:.1} % in λ)",
                100.0 * spread(&fs),
                100.0 * spread(&lambdas)
            )
        } else {
            format!(
                "the wavelength stays fixed (spread {:.1} % against {:.1} % in f)",
                100.0 * spread(&lambdas),
                100.0 * spread(&fs)
            )
        }
    } else {
        "undetermined".into()
    };
    Some(Finding {
        id: 10,
        scenarios: names.join(", "),
        paper: "(not stated) whether the frequency or the wavelength stays fixed with speed".into(),
        railslip: format!("{}; {verdict}", text.join("; ")),
        reproduced: f.iter().all(Option::is_some),
    })
}
