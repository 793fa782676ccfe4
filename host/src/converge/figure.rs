//! The study's figure: the leading wheelset's dominant frequency and slip onsets per metre,
//! high and low rail, against the mode count, one line per time step; and the track's
//! deflection difference against the mode count.

use plotters::style::RGBColor;

use super::Study;
use crate::plots::{Figure, LEGEND_HEADROOM, Line, Panel};

/// Line colours, one per time step of the grid (cycled).
const STEP_COLOURS: [RGBColor; 4] = [
    RGBColor(0x1f, 0x5f, 0xbf),
    RGBColor(0xd6, 0x27, 0x28),
    RGBColor(0x2c, 0xa0, 0x2c),
    RGBColor(0xff, 0x7f, 0x0e),
];

/// The figure `convergence.svg|png` of `study`.
pub fn convergence_figure(study: &Study) -> Figure {
    let mut steps: Vec<f64> = study.points.iter().map(|p| p.resolution.step_s).collect();
    steps.sort_by(|a, b| b.total_cmp(a));
    steps.dedup();
    let modes_range = {
        let m = study.points.iter().map(|p| p.resolution.modes as f64);
        let (lo, hi) = m.fold((f64::INFINITY, 0.0_f64), |(l, h), x| (l.min(x), h.max(x)));
        (lo.min(hi) * 0.9, hi * 1.1)
    };
    // (side, quantity) panels of the leading wheelset.
    let per_wheel =
        |side: &str, pick: fn(&crate::analysis::wheel_stats::WheelSummary) -> Option<f64>| {
            steps
                .iter()
                .enumerate()
                .map(|(k, &h)| Line {
                    label: format!("h = {h:e} s"),
                    colour: STEP_COLOURS[k % STEP_COLOURS.len()],
                    points: study
                        .points
                        .iter()
                        .filter(|p| p.resolution.step_s == h)
                        .filter_map(|p| {
                            let s = p.outcome.as_ref().ok()?;
                            let w = s
                                .wheels
                                .iter()
                                .find(|w| w.wheelset == 1 && w.side == side)?;
                            Some((p.resolution.modes as f64, pick(w)?))
                        })
                        .collect(),
                })
                .filter(|l| !l.points.is_empty())
                .collect::<Vec<_>>()
        };
    let panel = |caption: String, y_label: &str, lines: Vec<Line>| {
        let ys: Vec<f64> = lines
            .iter()
            .flat_map(|l| l.points.iter().map(|p| p.1))
            .collect();
        Panel {
            caption,
            x_label: "modes per rail field".into(),
            y_label: y_label.into(),
            x_range: modes_range,
            y_range: fitted(&ys),
            bands: Vec::new(),
            lines,
            markers: Vec::new(),
        }
    };
    let mut panels = Vec::new();
    for side in ["high", "low"] {
        panels.push(panel(
            format!("wheelset 1, {side} rail: dominant frequency"),
            "frequency (Hz)",
            per_wheel(side, |w| w.dominant_hz),
        ));
        panels.push(panel(
            format!("wheelset 1, {side} rail: slip onsets"),
            "onsets per metre (1/m)",
            per_wheel(side, |w| Some(w.onsets_per_m)),
        ));
    }
    let mut track: Vec<(f64, f64)> = study
        .points
        .iter()
        .filter_map(|p| {
            Some((
                p.resolution.modes as f64,
                p.track?.deflection_difference_m * 1e3,
            ))
        })
        .collect();
    track.sort_by(|a, b| a.0.total_cmp(&b.0));
    track.dedup();
    panels.push(panel(
        "track: mid-span minus sleeper deflection, 130 kN".into(),
        "deflection difference (mm)",
        vec![Line {
            label: "modal track".into(),
            colour: STEP_COLOURS[0],
            points: track,
        }],
    ));
    let mut blank = panel(String::new(), "", Vec::new());
    blank.caption = match study.recommended {
        Some(r) => format!("smallest converged: {}", r.label()),
        None => "no resolution converged".into(),
    };
    panels.push(blank);
    Figure {
        stem: "convergence",
        title: format!("convergence study: {}", study.scenario),
        size_px: (1200, 1200),
        grid: (3, 2),
        panels,
    }
}

/// A y range around `ys` with the legend's headroom (0–1 when empty or flat).
fn fitted(ys: &[f64]) -> (f64, f64) {
    let (lo, hi) = ys
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &y| {
            (l.min(y), h.max(y))
        });
    if lo > hi {
        return (0.0, 1.0);
    }
    let span = (hi - lo).max(1e-3 * hi.abs()).max(1e-9);
    (lo - 0.1 * span, hi + LEGEND_HEADROOM * span)
}
