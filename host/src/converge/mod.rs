//! The convergence study: one scenario run at several resolutions (modes per rail field ×
//! time step × track window), every per-wheel quantity `run` reports compared between each resolution and
//! its refinements, and each resolution marked converged or not against stated tolerances.
//!
//! Data flow: [`Scenario`] → one [`Scenario::with`] per [`Resolution`] → [`simulate`] (in
//! parallel) → [`Point`]s → [`Comparison`]s between neighbours → [`Study`].
//!
//! # Refinements and verdicts
//!
//! The refinements of (M, h, B) (B sleeper bays in the window) are (2M, h, B), more modes at
//! the same step — or (2M, h/2, B) where the stability check refuses 2M at h — (M, h/2, B),
//! the same modes at half the step, and (2M, h, 2B), twice the window with the same modes
//! per bay (at h/2 where 2M needs it), where the grid holds them. A resolution is **converged**
//! when it has a step refinement and a spatial one (modes or window), and every quantity of
//! every wheel agrees with each of its refinements within the tolerances (below). A resolution at
//! the top of the grid in modes or step is never converged: nothing checked it there. The
//! **recommended** resolution is the converged one of least cost, cost ∝ M/h (the step is
//! linear in the modes, and the steps per run are 1/h; the window adds sleepers, whose
//! cost is small next to the modes').
//!
//! # Tolerances (fixed here, before any study is read)
//!
//! Two values a and b agree when |a − b| ≤ rel·max(|a|, |b|) or |a − b| ≤ abs, with rel the
//! relative tolerance (frequency 0.5 %, everything else 2 %, the proposal) and abs
//! a floor per quantity, below which a difference is not meaningful against the quantity's
//! own resolution: 1 % of the wheel load in creep force factor units for the amplitudes and
//! margins is half the spectrum's dominance threshold (`analysis::DOMINANCE_THRESHOLD`);
//! 0.5 m of slip distance is 0.25 % of the 200 m curve; 0.005 onsets per metre is one
//! onset on it; 1 kN of flange force is 1 % of a typical flange load; 0.01 of arc slip fraction is under 1 m of the 90 m arc body, and
//! 0.005 cycles per sleeper bay is under one cycle in it. A dominant frequency present in
//! one and absent in the other never agrees, and neither does a wheel verdict
//! (`stick`, `stick_slip`, `sliding`) that differs.

pub mod figure;
pub mod track_measures;

use serde::Serialize;

use crate::HostError;
use crate::analysis::adhesion_count::Verdict;
use crate::parallel;
use crate::run::{RunOptions, Summary, simulate};
use crate::scenario::Scenario;

pub use self::track_measures::{TrackMeasures, track_measures};

/// One resolution of the study.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Resolution {
    /// Modes per rail field.
    pub modes: usize,
    /// Time step, s.
    pub step_s: f64,
    /// Sleeper bays in the track window.
    pub window_bays: usize,
}

impl Resolution {
    /// Relative cost of a run, modes/step (1/s).
    pub fn cost(&self) -> f64 {
        self.modes as f64 / self.step_s
    }

    /// `32@1e-4`, with `/60b` for a window other than the default.
    pub fn label(&self) -> String {
        if self.window_bays == crate::plant::WINDOW_BAYS {
            format!("{}@{:e}", self.modes, self.step_s)
        } else {
            format!("{}@{:e}/{}b", self.modes, self.step_s, self.window_bays)
        }
    }
}

/// Relative and absolute tolerances of one quantity (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Tolerance {
    /// Relative tolerance, dimensionless.
    pub rel: f64,
    /// Absolute floor, in the quantity's unit.
    pub abs: f64,
}

impl Tolerance {
    /// Whether `a` and `b` agree.
    pub fn agrees(&self, a: f64, b: f64) -> bool {
        let d = (a - b).abs();
        // NOTE: a difference of exactly the floor agrees, and "exactly" allows for rounding
        // in how the value was measured: one onset over a curve whose sampled length is
        // 200 m less 1e-9 m is 0.005 onsets per metre plus 2e-14.
        d <= self.rel * a.abs().max(b.abs()) || d <= self.abs * (1.0 + FLOOR_ROUNDING)
    }
}

/// The relative rounding allowed on an absolute floor (dimensionless).
const FLOOR_ROUNDING: f64 = 1e-9;

/// The quantities compared, per wheel, with their tolerances.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Dominant frequency of the creep force factor on the arc, Hz.
    DominantHz,
    /// Amplitude at the sleeper passing frequency (creep force factor units).
    Harmonic1,
    /// Amplitude at twice the sleeper passing frequency.
    Harmonic2,
    /// Amplitude at three times the sleeper passing frequency.
    Harmonic3,
    /// Slip distance on the curve, m.
    SlipDistanceM,
    /// Stick→slip onsets per metre on the curve, 1/m.
    OnsetsPerM,
    /// Minimum saturation margin (creep force factor units).
    MinSaturationMargin,
    /// Peak flange normal force, N.
    MaxFlangeNormalN,
    /// Creep force oscillation on the arc (RMS about the trend, creep force factor units).
    CreepForceOscillation,
    /// Peak creep force factor on the curve.
    MaxCreepForceFactor,
    /// Fraction of the arc body run slipping.
    ArcSlipFraction,
    /// Completed stick–slip cycles per sleeper bay in the arc body.
    CyclesPerBay,
    /// The wheel's verdict, as 0 stick, 1 stick–slip, 2 sliding (agrees only when equal).
    Verdict,
}

impl Quantity {
    /// Every quantity, in table order.
    pub const ALL: [Self; 13] = [
        Self::DominantHz,
        Self::Harmonic1,
        Self::Harmonic2,
        Self::Harmonic3,
        Self::SlipDistanceM,
        Self::OnsetsPerM,
        Self::MinSaturationMargin,
        Self::MaxFlangeNormalN,
        Self::CreepForceOscillation,
        Self::MaxCreepForceFactor,
        Self::ArcSlipFraction,
        Self::CyclesPerBay,
        Self::Verdict,
    ];

    /// The column name.
    pub fn name(self) -> &'static str {
        match self {
            Self::DominantHz => "dominant_hz",
            Self::Harmonic1 => "harmonic_1",
            Self::Harmonic2 => "harmonic_2",
            Self::Harmonic3 => "harmonic_3",
            Self::SlipDistanceM => "slip_distance_m",
            Self::OnsetsPerM => "onsets_per_m",
            Self::MinSaturationMargin => "min_saturation_margin",
            Self::MaxFlangeNormalN => "max_flange_normal_n",
            Self::CreepForceOscillation => "creep_force_oscillation",
            Self::MaxCreepForceFactor => "max_creep_force_factor",
            Self::ArcSlipFraction => "arc_slip_fraction",
            Self::CyclesPerBay => "cycles_per_bay",
            Self::Verdict => "verdict",
        }
    }

    /// The tolerance of the module doc.
    pub fn tolerance(self) -> Tolerance {
        let (rel, abs) = match self {
            Self::DominantHz => (0.005, 0.0),
            Self::Harmonic1 | Self::Harmonic2 | Self::Harmonic3 => (0.02, 0.0025),
            Self::SlipDistanceM => (0.02, 0.5),
            Self::OnsetsPerM => (0.02, 0.005),
            Self::MinSaturationMargin => (0.02, 0.0025),
            Self::MaxFlangeNormalN => (0.02, 1000.0),
            Self::CreepForceOscillation => (0.02, 0.0025),
            Self::MaxCreepForceFactor => (0.02, 0.0025),
            Self::ArcSlipFraction => (0.02, 0.01),
            Self::CyclesPerBay => (0.02, 0.005),
            Self::Verdict => (0.0, 0.0),
        };
        Tolerance { rel, abs }
    }

    /// The value in a wheel's summary row; `None` for an absent dominant frequency.
    pub fn of(self, w: &crate::analysis::wheel_stats::WheelSummary) -> Option<f64> {
        Some(match self {
            Self::DominantHz => return w.dominant_hz,
            Self::Harmonic1 => w.sleeper_harmonics[0],
            Self::Harmonic2 => w.sleeper_harmonics[1],
            Self::Harmonic3 => w.sleeper_harmonics[2],
            Self::SlipDistanceM => w.slip_distance_m,
            Self::OnsetsPerM => w.onsets_per_m,
            Self::MinSaturationMargin => w.min_saturation_margin,
            Self::MaxFlangeNormalN => w.max_flange_normal_n,
            Self::CreepForceOscillation => w.creep_force_oscillation,
            Self::MaxCreepForceFactor => w.max_creep_force_factor,
            Self::ArcSlipFraction => w.arc_slip_fraction,
            Self::CyclesPerBay => w.cycles_per_bay,
            Self::Verdict => match w.verdict {
                Verdict::Stick => 0.0,
                Verdict::StickSlip => 1.0,
                Verdict::Sliding => 2.0,
            },
        })
    }
}

/// One resolution's run.
#[derive(Debug, Clone, Serialize)]
pub struct Point {
    /// The resolution.
    pub resolution: Resolution,
    /// The run's summary, or why the resolution was refused or failed.
    pub outcome: Result<Summary, String>,
    /// The track's own measures at this mode count and window.
    pub track: Option<TrackMeasures>,
}

/// One value's comparison between a resolution and a refinement.
#[derive(Debug, Clone, Serialize)]
pub struct Difference {
    /// 1–4 from the front.
    pub wheelset: u8,
    /// `high` or `low`.
    pub side: String,
    /// The quantity.
    pub quantity: Quantity,
    /// At the coarser resolution.
    pub coarse: Option<f64>,
    /// At the refinement.
    pub fine: Option<f64>,
    /// Within the tolerance.
    pub agrees: bool,
}

/// A resolution against one of its refinements.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    /// The coarser resolution.
    pub coarse: Resolution,
    /// The refinement.
    pub fine: Resolution,
    /// `modes` (2M, h), `step` (M, h/2) or `window` (2M, h, 2B).
    pub refines: &'static str,
    /// Every value that does not agree.
    pub disagreements: Vec<Difference>,
    /// The largest relative difference of any value, dimensionless.
    pub max_relative: f64,
}

/// The study.
#[derive(Debug, Clone, Serialize)]
pub struct Study {
    /// The scenario.
    pub scenario: String,
    /// The tolerances, per quantity.
    pub tolerances: Vec<(Quantity, Tolerance)>,
    /// Every resolution's run.
    pub points: Vec<Point>,
    /// Every resolution against its refinements.
    pub comparisons: Vec<Comparison>,
    /// Per point (same order): converged by the module doc's rule.
    pub converged: Vec<bool>,
    /// The converged resolution of least cost, if any.
    pub recommended: Option<Resolution>,
}

/// Runs `scenario` at every resolution of `modes` × `steps_s` × `windows` (sleeper bays)
/// on `jobs` threads. A window needs at least as many modes as bays: combinations with
/// fewer are left out of the grid.
///
/// A resolution the scenario refuses (an unsupported mode count, a step above the
/// stability limit) is kept as a point with its reason, never an error of the study.
///
/// # Errors
///
/// Only [`HostError::Usage`] for an empty grid.
pub fn study(
    scenario: &Scenario,
    modes: &[usize],
    steps_s: &[f64],
    windows: &[usize],
    jobs: usize,
) -> Result<Study, HostError> {
    if modes.is_empty() || steps_s.is_empty() || windows.is_empty() {
        return Err(HostError::Usage(
            "converge: --modes, --step-s and --window-bays need at least one value each".into(),
        ));
    }
    let mut grid = Vec::new();
    for &b in windows {
        for &m in modes.iter().filter(|&&m| m >= b) {
            for &h in steps_s {
                grid.push(Resolution {
                    modes: m,
                    step_s: h,
                    window_bays: b,
                });
            }
        }
    }
    if grid.is_empty() {
        return Err(HostError::Usage(
            "converge: no mode count of --modes has as many modes as --window-bays has bays".into(),
        ));
    }
    let params = scenario.params.track;
    let mut track_by_size = Vec::new();
    for r in &grid {
        if !track_by_size
            .iter()
            .any(|(m, b, _)| (*m, *b) == (r.modes, r.window_bays))
        {
            let t = track_measures(r.modes, r.window_bays, params).ok();
            track_by_size.push((r.modes, r.window_bays, t));
        }
    }
    let runs = parallel::try_map(&grid, jobs, |r| Ok::<_, HostError>(run_at(scenario, *r)))?;
    let points: Vec<Point> = grid
        .iter()
        .zip(runs)
        .map(|(r, outcome)| Point {
            resolution: *r,
            outcome,
            track: track_by_size
                .iter()
                .find(|(m, b, _)| (*m, *b) == (r.modes, r.window_bays))
                .and_then(|(_, _, t)| *t),
        })
        .collect();
    Ok(assess(scenario.name.clone(), points))
}

/// The run of `scenario` at `r`, or the one-line reason it did not run.
fn run_at(scenario: &Scenario, r: Resolution) -> Result<Summary, String> {
    let s = scenario
        .with("modes", &r.modes.to_string())
        .and_then(|s| s.with("window_bays", &r.window_bays.to_string()))
        .and_then(|s| s.with("step_s", &format!("{:e}", r.step_s)))
        .map_err(|e| e.to_string())?;
    simulate(&s, RunOptions::default(), &mut |_| {})
        .map(|run| run.summary)
        .map_err(|e| e.to_string())
}

/// Comparisons, verdicts and the recommendation of a set of points (module doc).
pub fn assess(scenario: String, points: Vec<Point>) -> Study {
    let find = |m: usize, h: f64, b: usize| {
        points.iter().position(|p| {
            p.resolution.modes == m
                && p.resolution.window_bays == b
                && (p.resolution.step_s / h - 1.0).abs() < 1e-9
        })
    };
    let mut comparisons = Vec::new();
    let mut converged = vec![false; points.len()];
    for (i, p) in points.iter().enumerate() {
        let Ok(coarse) = &p.outcome else { continue };
        let r = p.resolution;
        let (mut in_step, mut in_space) = (false, false);
        let mut all_agree = true;
        let ran = |j: &usize| points[*j].outcome.is_ok();
        // NOTE: where twice the modes cannot run at this step (the Hertz contact's limit
        // falls as 1/√M), the modes refinement is taken at half the step.
        let b = r.window_bays;
        let more_modes = find(2 * r.modes, r.step_s, b)
            .filter(ran)
            .or_else(|| find(2 * r.modes, 0.5 * r.step_s, b).filter(ran));
        let longer = find(2 * r.modes, r.step_s, 2 * b)
            .filter(ran)
            .or_else(|| find(2 * r.modes, 0.5 * r.step_s, 2 * b).filter(ran));
        for (refines, fine_at) in [
            ("modes", more_modes),
            ("step", find(r.modes, 0.5 * r.step_s, b).filter(ran)),
            ("window", longer),
        ] {
            let Some(j) = fine_at else { continue };
            let Ok(fine) = &points[j].outcome else {
                continue;
            };
            let c = compare(r, points[j].resolution, refines, coarse, fine);
            if refines == "step" {
                in_step = true;
            } else {
                in_space = true;
            }
            all_agree &= c.disagreements.is_empty();
            comparisons.push(c);
        }
        converged[i] = in_step && in_space && all_agree;
    }
    let recommended = points
        .iter()
        .zip(converged.iter())
        .filter(|(_, c)| **c)
        .map(|(p, _)| p.resolution)
        .min_by(|a, b| a.cost().total_cmp(&b.cost()));
    Study {
        scenario,
        tolerances: Quantity::ALL.iter().map(|q| (*q, q.tolerance())).collect(),
        points,
        comparisons,
        converged,
        recommended,
    }
}

/// Every wheel's every quantity, `coarse` against `fine`.
fn compare(
    coarse_r: Resolution,
    fine_r: Resolution,
    refines: &'static str,
    coarse: &Summary,
    fine: &Summary,
) -> Comparison {
    let mut disagreements = Vec::new();
    let mut max_relative: f64 = 0.0;
    for (a, b) in coarse.wheels.iter().zip(fine.wheels.iter()) {
        for q in Quantity::ALL {
            let (x, y) = (q.of(a), q.of(b));
            let agrees = match (x, y) {
                (Some(x), Some(y)) => {
                    let scale = x.abs().max(y.abs());
                    if scale > 0.0 {
                        max_relative = max_relative.max((x - y).abs() / scale);
                    }
                    q.tolerance().agrees(x, y)
                }
                (None, None) => true,
                _ => false,
            };
            if !agrees {
                disagreements.push(Difference {
                    wheelset: a.wheelset,
                    side: a.side.clone(),
                    quantity: q,
                    coarse: x,
                    fine: y,
                    agrees,
                });
            }
        }
    }
    Comparison {
        coarse: coarse_r,
        fine: fine_r,
        refines,
        disagreements,
        max_relative,
    }
}

impl Study {
    /// The study as a text table: one line per resolution with the leading wheelset's
    /// values and the verdict, then every disagreement.
    pub fn table(&self) -> String {
        use std::fmt::Write;
        let mut out = String::new();
        let _ = writeln!(out, "convergence study of {}", self.scenario);
        let _ = writeln!(
            out,
            "tolerances: frequency {} %, others {} % (each with an absolute floor, see --json)",
            100.0 * Quantity::DominantHz.tolerance().rel,
            100.0 * Quantity::SlipDistanceM.tolerance().rel
        );
        let _ = writeln!(
            out,
            "\n{:<12} {:>8} {:>9} {:>9} {:>9} {:>9} {:>8} {:>8} {:>10}  verdict",
            "resolution",
            "ws1 side",
            "dom_Hz",
            "harm_1",
            "slip_m",
            "onsets/m",
            "margin",
            "flg_kN",
            "defl_mm"
        );
        for (p, conv) in self.points.iter().zip(self.converged.iter()) {
            let label = p.resolution.label();
            let defl = p.track.map_or("-".to_string(), |t| {
                format!("{:.4}", t.deflection_difference_m * 1e3)
            });
            match &p.outcome {
                Err(why) => {
                    let _ = writeln!(out, "{label:<12} not run: {why}");
                }
                Ok(s) => {
                    for w in s.wheels.iter().filter(|w| w.wheelset == 1) {
                        let _ = writeln!(
                            out,
                            "{:<12} {:>8} {:>9} {:>9.4} {:>9.2} {:>9.4} {:>8.4} {:>8.1} {:>10}  {}",
                            label,
                            format!("1 {}", w.side),
                            w.dominant_hz.map_or("-".into(), |f| format!("{f:.3}")),
                            w.sleeper_harmonics[0],
                            w.slip_distance_m,
                            w.onsets_per_m,
                            w.min_saturation_margin,
                            w.max_flange_normal_n / 1e3,
                            defl,
                            if *conv { "converged" } else { "not converged" },
                        );
                    }
                }
            }
        }
        for c in &self.comparisons {
            let _ = writeln!(
                out,
                "\n{} -> {} ({}): {} of {} values disagree",
                c.coarse.label(),
                c.fine.label(),
                c.refines,
                c.disagreements.len(),
                8 * Quantity::ALL.len()
            );
            for d in &c.disagreements {
                let f = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.5}"));
                let _ = writeln!(
                    out,
                    "  wheelset {} {:<4} {:<24} {} -> {}",
                    d.wheelset,
                    d.side,
                    d.quantity.name(),
                    f(d.coarse),
                    f(d.fine)
                );
            }
        }
        let _ = match self.recommended {
            Some(r) => writeln!(out, "\nsmallest converged resolution: {}", r.label()),
            None => writeln!(out, "\nno resolution of this grid is converged"),
        };
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::wheel_stats::WheelSummary;

    fn wheel(ws: u8, f: Option<f64>, slip: f64) -> WheelSummary {
        WheelSummary {
            wheelset: ws,
            side: "high".into(),
            verdict: Verdict::Stick,
            stick_slip: false,
            slip_events: 1,
            slip_distance_m: slip,
            onsets_per_m: 0.1,
            arc_slip_fraction: 0.0,
            arc_cycles: 0,
            cycles_per_bay: 0.0,
            transient_onsets: 1,
            sleeper_harmonics: [0.05, 0.01, 0.0],
            harmonic_2_to_1: Some(0.2),
            dominant_hz: f,
            wavelength_m: None,
            max_creep_force_factor: 0.3,
            creep_force_oscillation: 0.02,
            min_saturation_margin: 0.05,
            max_flange_normal_n: 90e3,
            angle_of_attack_mrad: 0.0,
            first_slip_m: None,
            last_slip_m: None,
            points: Vec::new(),
        }
    }

    fn point(modes: usize, step_s: f64, f: Option<f64>, slip: f64) -> Point {
        Point {
            resolution: Resolution {
                modes,
                step_s,
                window_bays: crate::plant::WINDOW_BAYS,
            },
            outcome: Ok(Summary {
                scenario: "t".into(),
                speed_m_s: 13.9,
                sleeper_passing_hz: 20.28,
                sim_s: 1.0,
                wall_s: 1.0,
                realtime_factor: 1.0,
                steps: 1,
                state_hash: String::new(),
                analysis_hz: 2000.0,
                start: Default::default(),
                resolution: Default::default(),
                wheels: vec![wheel(1, f, slip)],
            }),
            track: None,
        }
    }

    /// The window refinement: twice the window at twice the modes (the same modes per
    /// bay) is a refinement like the others, and a disagreement there unconverges.
    #[test]
    fn a_longer_window_is_a_refinement() {
        let at = |modes, window_bays, slip| {
            let mut p = point(modes, 5e-5, Some(20.28), slip);
            p.resolution.window_bays = window_bays;
            p
        };
        let mut half_step = at(128, 30, 123.0);
        half_step.resolution.step_s = 2.5e-5;
        let agreeing = assess(
            "t".into(),
            vec![
                at(128, 30, 123.0),
                at(256, 30, 123.1),
                at(256, 60, 123.2),
                half_step.clone(),
            ],
        );
        assert!(agreeing.converged[0]);
        assert!(
            agreeing
                .comparisons
                .iter()
                .any(|c| c.refines == "window" && c.fine.window_bays == 60)
        );
        // 128 over 30 bays against 256 over 60: slip distance moves 4 %.
        let moved = assess(
            "t".into(),
            vec![
                at(128, 30, 123.0),
                at(256, 30, 123.1),
                at(256, 60, 128.0),
                half_step.clone(),
            ],
        );
        assert!(!moved.converged[0]);
        // Without a step refinement nothing is converged, however well the modes agree.
        let no_step = assess("t".into(), vec![at(128, 30, 123.0), at(256, 30, 123.0)]);
        assert!(!no_step.converged[0] && !no_step.converged[1]);
        assert_eq!(at(256, 60, 1.0).resolution.label(), "256@5e-5/60b");
    }

    /// The tolerance rule: relative or absolute, whichever is looser.
    #[test]
    fn tolerance_is_relative_or_absolute() {
        let t = Tolerance {
            rel: 0.02,
            abs: 0.5,
        };
        assert!(t.agrees(100.0, 101.9));
        assert!(!t.agrees(100.0, 102.1));
        assert!(t.agrees(0.0, 0.5));
        assert!(!t.agrees(0.0, 0.51));
    }

    /// One onset on a curve whose measured length falls short of 200 m by rounding is the
    /// floor of onsets per metre, and agrees with none; two do not.
    #[test]
    fn one_onset_on_the_curve_is_within_the_floor() {
        let t = Quantity::OnsetsPerM.tolerance();
        let length_m = 200.0 - 1e-9;
        assert!(t.agrees(0.0, 1.0 / length_m));
        assert!(!t.agrees(0.0, 2.0 / length_m));
    }

    /// A resolution is converged only when every refinement agrees; the cheapest
    /// converged one is recommended; a frequency that appears only at one resolution is a
    /// disagreement.
    #[test]
    fn verdicts_and_recommendation() {
        let points = vec![
            point(32, 1e-4, Some(21.0), 120.0),
            point(64, 1e-4, Some(20.28), 123.0),
            point(128, 1e-4, Some(20.29), 123.2),
            point(64, 5e-5, Some(20.30), 122.9),
            point(128, 5e-5, None, 123.0),
        ];
        let s = assess("t".into(), points);
        // 32 -> 64: frequency moves 3.6 %.
        assert!(!s.converged[0]);
        // 64@1e-4 -> 128@1e-4 and 64@5e-5 agree.
        assert!(s.converged[1]);
        // 128@1e-4 -> 128@5e-5 loses the dominant frequency.
        assert!(!s.converged[2]);
        // 64@5e-5 -> 128@5e-5 loses it too; 128@5e-5 has no refinement.
        assert!(!s.converged[3] && !s.converged[4]);
        assert_eq!(
            s.recommended,
            Some(Resolution {
                modes: 64,
                step_s: 1e-4,
                window_bays: crate::plant::WINDOW_BAYS,
            })
        );
    }
}
