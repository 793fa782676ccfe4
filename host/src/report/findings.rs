//! The paper's findings (§3, §4) as checks on railslip's summaries: each says what the
//! paper found, what railslip found, how it arises, and whether that reproduces it, in part
//! or not.
//!
//! Conventions: wheelsets 1 and 3 lead their bogies, 2 and 4 trail (the paper's Figure 3
//! compares a bogie's leading and trailing wheelsets). A wheel *stick-slips* when its
//! verdict over the arc body is `stick_slip`: repeated stick → slip → stick cycles
//! (`analysis::adhesion_count`, criteria in `docs/contact-accounting.md`); a wheel slipping over
//! most of the arc *slides*, and a slip at a transition–arc junction is a transient. Each
//! finding's criterion is written in its function's doc and was fixed before the report
//! was run with it.

use serde::Serialize;

use crate::analysis::adhesion_count::Verdict;
use crate::analysis::wheel_stats::WheelSummary;
use crate::run::Summary;

/// How far railslip reproduces a finding.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// Every part of the finding's criterion holds.
    Reproduced,
    /// The finding's stated part holds, not all of it (each check says which).
    Partial,
    /// The criterion fails.
    Not,
}

impl Outcome {
    /// `Reproduced` when `all`, else `Partial` when `some`, else `Not`.
    fn of(all: bool, some: bool) -> Self {
        if all {
            Self::Reproduced
        } else if some {
            Self::Partial
        } else {
            Self::Not
        }
    }

    /// The report's word for it.
    pub fn name(self) -> &'static str {
        match self {
            Self::Reproduced => "reproduced",
            Self::Partial => "partial",
            Self::Not => "not reproduced",
        }
    }
}

/// One finding of the paper against railslip.
#[derive(Debug, Clone, Serialize)]
pub struct Finding {
    /// Number in the report's list (1–10).
    pub id: u8,
    /// The scenarios it looks at.
    pub scenarios: String,
    /// What the paper reports (paraphrased, with its section).
    pub paper: String,
    /// The criterion, fixed before the run.
    pub criterion: String,
    /// What railslip finds.
    pub railslip: String,
    /// How railslip's result arises: the verdicts of the wheels concerned, per contact point.
    pub mechanism: String,
    /// Reproduced, partial or not.
    pub outcome: Outcome,
    /// Whether the outcome is `Reproduced`.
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

/// `1h`, `3l`: wheelset and rail of a wheel.
fn tag(w: &WheelSummary) -> String {
    format!("{}{}", w.wheelset, &w.side[..1])
}

/// The wheels with verdict `v`.
fn with_verdict(s: &Summary, v: Verdict) -> Vec<String> {
    s.wheels
        .iter()
        .filter(|w| w.verdict == v)
        .map(tag)
        .collect()
}

fn list(v: &[String]) -> String {
    if v.is_empty() {
        "none".into()
    } else {
        v.join(" ")
    }
}

/// Every wheel's verdict in one line: `stick-slip: 1l 3l; sliding: 1h 3h`.
fn verdicts(s: &Summary) -> String {
    format!(
        "stick-slip: {}; sliding: {}",
        list(&with_verdict(s, Verdict::StickSlip)),
        list(&with_verdict(s, Verdict::Sliding))
    )
}

fn all_stick(s: &Summary) -> bool {
    s.wheels.iter().all(|w| w.verdict == Verdict::Stick)
}

fn min_margin(s: &Summary) -> f64 {
    s.wheels
        .iter()
        .map(|w| w.min_saturation_margin)
        .fold(f64::INFINITY, f64::min)
}

/// How a wheel meets friction, per point: `1h sliding (tread sliding f 1.00, flange sliding
/// f 1.00)`.
fn describe(w: &WheelSummary) -> String {
    let points: Vec<String> = w
        .points
        .iter()
        .map(|p| {
            format!(
                "{} {} f {:.2}, {} cycles, mean N {:.0} kN",
                p.kind,
                p.verdict.name(),
                p.arc_slip_fraction,
                p.arc_cycles,
                p.mean_arc_normal_n * 1e-3
            )
        })
        .collect();
    format!(
        "{} {} ({}; {} transient onsets)",
        tag(w),
        w.verdict.name(),
        points.join("; "),
        w.transient_onsets
    )
}

/// The wheels of `wheelsets`, described.
fn mechanism(s: &Summary, wheelsets: &[u8]) -> String {
    s.wheels
        .iter()
        .filter(|w| wheelsets.contains(&w.wheelset))
        .map(describe)
        .collect::<Vec<_>>()
        .join(" · ")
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

/// The 240 m pattern. Criterion: reproduced when both wheels of wheelset 1 stick-slip,
/// wheelsets 2 and 4 stick, and a trailing wheel's creep force oscillates (has a dominant
/// frequency); partial when the trailing wheelsets stick and at least one leading wheel
/// stick-slips; not otherwise.
fn leading_pattern(s: &Summary) -> (Outcome, String) {
    let lead: Vec<bool> = ["high", "low"]
        .iter()
        .map(|side| wheel(s, 1, side).is_some_and(|w| w.verdict == Verdict::StickSlip))
        .collect();
    let trailing: Vec<&WheelSummary> = s
        .wheels
        .iter()
        .filter(|w| w.wheelset == 2 || w.wheelset == 4)
        .collect();
    let trailing_stick = trailing.iter().all(|w| w.verdict == Verdict::Stick);
    let oscillates = trailing.iter().any(|w| w.dominant_hz.is_some());
    let text = format!(
        "{}; trailing wheelsets' creep force oscillating: {}",
        verdicts(s),
        if oscillates { "yes" } else { "no" }
    );
    let all = lead.iter().all(|&x| x) && trailing_stick && oscillates;
    let some = lead.iter().any(|&x| x) && trailing_stick;
    (Outcome::of(all, some), text)
}

const PATTERN_CRITERION: &str = "reproduced: both wheels of wheelset 1 stick_slip, wheelsets 2 \
     and 4 stick, a trailing wheel oscillating; partial: wheelsets 2 and 4 stick and one \
     leading wheel stick_slips";

fn f1_leading_only(r: &Results) -> Option<Finding> {
    let s = r.get("paper-240m")?;
    let (outcome, text) = leading_pattern(s);
    Some(finding(
        1,
        "paper-240m",
        "§3: both wheels of the leading wheelset stick-slip along the whole curve; the \
         trailing wheelset stays below saturation, though its creep force oscillates",
        PATTERN_CRITERION,
        text,
        mechanism(s, &[1, 2]),
        outcome,
    ))
}

fn finding(
    id: u8,
    scenarios: &str,
    paper: &str,
    criterion: &str,
    railslip: String,
    mechanism: String,
    outcome: Outcome,
) -> Finding {
    Finding {
        id,
        scenarios: scenarios.into(),
        paper: paper.into(),
        criterion: criterion.into(),
        railslip,
        mechanism,
        outcome,
        reproduced: outcome == Outcome::Reproduced,
    }
}

/// Criterion: reproduced when every wheel sticks and the margin to saturation stays
/// positive; partial when no wheel stick-slips but one slides or touches saturation; not
/// when a wheel stick-slips.
fn f2_420_no_slip(r: &Results) -> Option<Finding> {
    let s = r.get("paper-420m")?;
    let m = min_margin(s);
    let none_cycles = with_verdict(s, Verdict::StickSlip).is_empty();
    Some(finding(
        2,
        "paper-420m",
        "§4.1: on the 420 m curve no wheel stick-slips; the creep forces stay below their \
         saturation values",
        "reproduced: every wheel stick and min margin > 0; partial: no wheel stick_slip",
        format!(
            "{}; {} onsets on the curve; min margin to saturation {m:.3}",
            verdicts(s),
            s.wheels.iter().map(|w| w.slip_events).sum::<u32>(),
        ),
        mechanism(s, &[1]),
        Outcome::of(all_stick(s) && m > 0.0, none_cycles),
    ))
}

/// Criterion: reproduced when every wheel sticks in all three and the minimum margin
/// shrinks as μs falls; partial when one of the two holds.
fn f3_high_friction_margin(r: &Results) -> Option<Finding> {
    let names = [
        "paper-420m-mus0.5",
        "paper-420m-mus0.4",
        "paper-420m-mus0.3",
    ];
    let s: Vec<&Summary> = names.iter().map(|n| r.get(n)).collect::<Option<_>>()?;
    let margins: Vec<f64> = s.iter().map(|x| min_margin(x)).collect();
    let stick = s.iter().all(|x| all_stick(x));
    let shrinking = margins.windows(2).all(|w| w[1] < w[0]);
    Some(finding(
        3,
        &names.join(", "),
        "§4.2: at μs 0.5, 0.4 and 0.3 no wheel stick-slips, and the creep force comes closer \
         to saturation as μs falls",
        "reproduced: every wheel stick in all three and the min margin shrinking with μs; \
         partial: one of the two",
        format!(
            "{}; min margins {:.3} / {:.3} / {:.3}",
            s.iter()
                .map(|x| verdicts(x))
                .collect::<Vec<_>>()
                .join(" | "),
            margins[0],
            margins[1],
            margins[2]
        ),
        mechanism(s[2], &[1]),
        Outcome::of(stick && shrinking, stick || shrinking),
    ))
}

/// Criterion: reproduced when at μs 0.2 and at 0.1 some wheel does not stick (it
/// stick-slips, slides, or has a transient onset: the paper's Figure 6 shows onsets near
/// the transition–arc junction and then a sliding high wheel); partial when one of the two
/// cases does.
fn f4_low_friction_slip(r: &Results) -> Option<Finding> {
    let names = ["paper-420m-mus0.2", "paper-420m-mus0.1"];
    let s: Vec<&Summary> = names.iter().map(|n| r.get(n)).collect::<Option<_>>()?;
    let slips = |x: &Summary| {
        x.wheels
            .iter()
            .any(|w| w.verdict != Verdict::Stick || w.transient_onsets > 0)
    };
    Some(finding(
        4,
        &names.join(", "),
        "§4.2: at μs 0.2 and 0.1 the wheels stick-slip; at 0.2, onsets near the transition \
         and curve junctions, after which the high wheel keeps sliding to the curve's end",
        "reproduced: in both cases a wheel stick_slips, slides or has a transient onset; \
         partial: in one",
        s.iter()
            .map(|x| verdicts(x))
            .collect::<Vec<_>>()
            .join(" | "),
        mechanism(s[0], &[1]),
        Outcome::of(s.iter().all(|x| slips(x)), s.iter().any(|x| slips(x))),
    ))
}

fn f5_cant75(r: &Results) -> Option<Finding> {
    let s = r.get("paper-240m-cant75")?;
    let (outcome, text) = leading_pattern(s);
    Some(finding(
        5,
        "paper-240m-cant75",
        "§4.5: at 75 mm cant the wheels stick-slip as at 65 mm",
        PATTERN_CRITERION,
        text,
        mechanism(s, &[1]),
        outcome,
    ))
}

/// Criterion: reproduced when some wheel slips on the curve and its every first slip is in
/// the rear half (≥ 100 m into the 200 m curve); not otherwise.
fn f6_cant90_rear(r: &Results) -> Option<Finding> {
    let s = r.get("paper-240m-cant90")?;
    // The curve is 2 × 50 m of transition + 100 m of arc: its rear part starts at 100 m.
    let firsts: Vec<f64> = s.wheels.iter().filter_map(|w| w.first_slip_m).collect();
    let earliest = firsts.iter().copied().fold(f64::INFINITY, f64::min);
    Some(finding(
        6,
        "paper-240m-cant90",
        "§4.5: at 90 mm cant the stick-slip is confined to the rear part of the curve",
        "reproduced: slips on the curve, all starting ≥ 100 m into it",
        format!(
            "{}; earliest slip {} m into the 200 m curve",
            verdicts(s),
            if earliest.is_finite() {
                format!("{earliest:.1}")
            } else {
                "-".into()
            }
        ),
        mechanism(s, &[1]),
        Outcome::of(!firsts.is_empty() && earliest >= 100.0, false),
    ))
}

/// Whether `v` changes monotonically and markedly: by at least 20 % of its largest value
/// from its first to its last element.
fn marked_monotonic(v: &[f64]) -> bool {
    let mono = v.windows(2).all(|w| w[1] < w[0]) || v.windows(2).all(|w| w[1] > w[0]);
    let largest = v.iter().copied().fold(0.0, f64::max);
    let change = (v[v.len() - 1] - v[0]).abs();
    mono && largest > 0.0 && change >= 0.2 * largest
}

/// Criterion: reproduced when, from μk 0.22 to 0.29, both the leading wheelset's slip
/// length and the high wheel's creep force oscillation change monotonically and by at
/// least 20 %; partial when one of them does.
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
    let join = |v: &[f64], p: usize| {
        v.iter()
            .map(|x| format!("{x:.p$}"))
            .collect::<Vec<_>>()
            .join(" / ")
    };
    let (a, b) = (marked_monotonic(&length), marked_monotonic(&amplitude));
    Some(finding(
        7,
        &names.join(", "),
        "§4.4: raising μk from 0.22 to 0.29 markedly changes how long and how strongly the \
         wheels stick-slip",
        "reproduced: leading wheelset slip length and high-wheel creep force oscillation \
         both monotonic in μk and changing by ≥ 20 %; partial: one of them",
        format!(
            "leading wheelset slip length {} m; high-rail creep force oscillation (RMS) {}",
            join(&length, 1),
            join(&amplitude, 4)
        ),
        s.iter()
            .zip(names)
            .map(|(x, n)| format!("{n}: {}", verdicts(x)))
            .collect::<Vec<_>>()
            .join(" | "),
        Outcome::of(a && b, a || b),
    ))
}

/// Criterion: reproduced when no wheel has flange contact and every wheel sticks; partial
/// when one of the two holds.
fn f8_worn(r: &Results) -> Option<Finding> {
    let s = r.get("paper-240m-worn")?;
    let flange = s
        .wheels
        .iter()
        .map(|w| w.max_flange_normal_n)
        .fold(0.0, f64::max);
    let stick = all_stick(s);
    Some(finding(
        8,
        "paper-240m-worn",
        "§4.6: with the worn profile no wheelset runs in flange contact and no wheel \
         stick-slips",
        "reproduced: zero flange force and every wheel stick; partial: one of the two",
        format!(
            "peak flange normal force {:.1} kN; {}",
            flange * 1e-3,
            verdicts(s)
        ),
        mechanism(s, &[1]),
        Outcome::of(flange == 0.0 && stick, flange == 0.0 || stick),
    ))
}

/// Criterion: reproduced when the leading high wheel's dominant frequency is within 15 %
/// of 23.5 Hz and the low/high ratio within 0.2 of 2; partial when one of the two holds.
fn f9_frequency(r: &Results) -> Option<Finding> {
    let s = r.get("paper-240m")?;
    let (hw, lw) = (wheel(s, 1, "high")?, wheel(s, 1, "low")?);
    let (high, low) = (hw.dominant_hz, lw.dominant_hz);
    let ratio = match (high, low) {
        (Some(h), Some(l)) => Some(l / h),
        _ => None,
    };
    let fmt = |x: Option<f64>| x.map_or_else(|| "none".to_string(), |v| format!("{v:.2} Hz"));
    let h_ok = high.is_some_and(|h| (h - 23.5).abs() / 23.5 < 0.15);
    let r_ok = ratio.is_some_and(|x| (x - 2.0).abs() < 0.2);
    let h21 = |w: &WheelSummary| {
        w.harmonic_2_to_1
            .map_or_else(|| "-".into(), |x| format!("{x:.2}"))
    };
    Some(finding(
        9,
        "paper-240m",
        &format!(
            "§3: the high-rail creep force oscillates at a basic 23.5 Hz, near sleeper passing \
             ({:.1} Hz); the low rail's at double that",
            s.sleeper_passing_hz
        ),
        "reproduced: leading high wheel within 15 % of 23.5 Hz and low/high within 0.2 of 2; \
         partial: one of the two",
        format!(
            "leading wheelset: high rail {}, low rail {}; low/high {}; amplitude at 2× over 1× \
             sleeper passing: high {}, low {}",
            fmt(high),
            fmt(low),
            ratio.map_or_else(|| "-".into(), |x| format!("{x:.2}")),
            h21(hw),
            h21(lw)
        ),
        mechanism(s, &[1]),
        Outcome::of(h_ok && r_ok, h_ok || r_ok),
    ))
}

/// Not a finding of the paper, which does not say whether the frequency or the wavelength
/// stays fixed with speed. Criterion: reproduced (determined) when the leading high wheel
/// has a dominant frequency at all three speeds.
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
    Some(finding(
        10,
        &names.join(", "),
        "(not stated) whether the frequency or the wavelength stays fixed with speed",
        "determined when the leading high wheel has a dominant frequency at all three speeds",
        format!("{}; {verdict}", text.join("; ")),
        s.iter()
            .zip(names)
            .map(|(x, n)| format!("{n}: {}", verdicts(x)))
            .collect::<Vec<_>>()
            .join(" | "),
        Outcome::of(f.iter().all(Option::is_some), false),
    ))
}
