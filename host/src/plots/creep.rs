//! The distance figures, after the paper's Figure 3: creep force factor and saturation
//! value against distance on the high and low rails, for the leading and the trailing
//! wheelset (a–d), and a 4 m zoom of the leading wheelset in the curve body.
//!
//! A wheel stick-slips where its creep force factor reaches its saturation value; the
//! shared y axis lets the leading and trailing wheelsets be compared at a glance. The
//! trailing wheelset is wheelset 2, the rear one of the leading bogie, as in the paper
//! (whose finding is about the two wheelsets of one bogie).

use super::envelope::min_max_envelope;
use super::figure::{
    Band, CREEP_COLOUR, CURVE_BODY_COLOUR, FLANGE_COLOUR, Figure, Line, Panel, SATURATION_COLOUR,
    TREAD_COLOUR, ZOOM_COLOUR, y_range_fitted, y_range_from_zero,
};
use super::series::{Rail, RunSeries};

/// Length of the zoom window, m (the paper's Figure 3 c–d).
pub const ZOOM_LENGTH_M: f64 = 4.0;

/// Wheelsets shown, 0-based: the leading one and the trailing one of the leading bogie.
const SHOWN_WHEELSETS: [(usize, &str); 2] = [(0, "leading"), (1, "trailing")];

/// Points kept per line of a distance panel: about two per pixel column of a 700 px panel.
const DISTANCE_BUCKETS: usize = 700;

/// Points kept per line of a zoom panel (1400 px wide).
const ZOOM_BUCKETS: usize = 1400;

const X_LABEL: &str = "distance of the car body centre (m)";
const Y_LABEL: &str = "force / static wheel load (–)";

/// The zoom window, m: [`ZOOM_LENGTH_M`] centred in the leading wheelset's curve body
/// (clipped to the samples), or the whole curve body when it is shorter.
pub fn zoom_window_m(series: &RunSeries) -> (f64, f64) {
    let (from_m, to_m) = series
        .curve_body_clipped_m(0)
        .unwrap_or(series.curve_body_m[0]);
    let half = 0.5 * ZOOM_LENGTH_M.min(to_m - from_m);
    let middle = 0.5 * (from_m + to_m);
    (middle - half, middle + half)
}

/// Figure `creep-force`: panels (a) leading high, (b) leading low, (c) trailing high,
/// (d) trailing low, on one y scale.
pub fn distance_figure(series: &RunSeries) -> Figure {
    let zoom = zoom_window_m(series);
    let all = 0..series.distance_m.len();
    let mut panels = Vec::with_capacity(4);
    for (row, (wheelset, role)) in SHOWN_WHEELSETS.iter().enumerate() {
        for (column, rail) in Rail::BOTH.iter().enumerate() {
            let letter = char::from(b'a' + (2 * row + column) as u8);
            let mut bands: Vec<Band> = curve_body_band(series, *wheelset).into_iter().collect();
            if *wheelset == 0 {
                bands.push(Band {
                    label: "zoom window".into(),
                    colour: ZOOM_COLOUR,
                    from: zoom.0,
                    to: zoom.1,
                });
            }
            panels.push(Panel {
                caption: format!(
                    "({letter}) {role} wheelset {}, {}",
                    wheelset + 1,
                    rail.name()
                ),
                x_label: X_LABEL.into(),
                y_label: Y_LABEL.into(),
                x_range: (series.distance_m[0], series.distance_m[all.end - 1]),
                y_range: (0.0, 1.0),
                bands,
                lines: wheel_lines(series, *wheelset, *rail, all.clone(), DISTANCE_BUCKETS),
                markers: Vec::new(),
            });
        }
    }
    share_y_range(&mut panels, |ys| y_range_from_zero(ys));
    Figure {
        stem: "creep-force",
        title: format!(
            "{}: creep force factor and saturation value",
            series.scenario
        ),
        size_px: (1600, 1000),
        grid: (2, 2),
        panels,
    }
}

/// Figure `creep-force-zoom`: the leading wheelset on the high (a) and low (b) rail over
/// the zoom window.
pub fn zoom_figure(series: &RunSeries) -> Figure {
    let (from_m, to_m) = zoom_window_m(series);
    let range = series.index_range(from_m, to_m);
    let mut panels: Vec<Panel> = Rail::BOTH
        .iter()
        .zip(['a', 'b'])
        .map(|(rail, letter)| Panel {
            caption: format!("({letter}) leading wheelset 1, {}", rail.name()),
            x_label: X_LABEL.into(),
            y_label: Y_LABEL.into(),
            x_range: (from_m, to_m),
            y_range: (0.0, 1.0),
            bands: Vec::new(),
            lines: wheel_lines(series, 0, *rail, range.clone(), ZOOM_BUCKETS),
            markers: Vec::new(),
        })
        .collect();
    share_y_range(&mut panels, |ys| y_range_fitted(ys));
    Figure {
        stem: "creep-force-zoom",
        title: format!(
            "{}: {:.0} m in the curve body ({:.1}–{:.1} m), leading wheelset",
            series.scenario,
            to_m - from_m,
            from_m,
            to_m
        ),
        size_px: (1600, 900),
        grid: (2, 1),
        panels,
    }
}

/// The creep force factor and saturation value lines of one wheel over `range`.
fn wheel_lines(
    series: &RunSeries,
    wheelset: usize,
    rail: Rail,
    range: std::ops::Range<usize>,
    buckets: usize,
) -> Vec<Line> {
    let wheel = series.wheel_index(wheelset, rail);
    let x = &series.distance_m[range.clone()];
    let mut lines = vec![
        Line {
            label: "creep force factor".into(),
            colour: CREEP_COLOUR,
            points: min_max_envelope(x, &series.creep_force_factor[wheel][range.clone()], buckets),
        },
        Line {
            label: "saturation value μs·N / static load".into(),
            colour: SATURATION_COLOUR,
            points: min_max_envelope(x, &series.saturation_value[wheel][range.clone()], buckets),
        },
    ];
    // A wheel with a loaded flange point in view: each point's own force as well, so a
    // reader sees which plane carries the resultant.
    let [tread, flange] = series.point_creep_force_factor[wheel];
    let two_point = !flange.is_empty() && flange[range.clone()].iter().any(|&f| f > 0.0);
    if two_point {
        for (column, label, colour) in [
            (tread, "tread point |F| / static load", TREAD_COLOUR),
            (flange, "flange point |F| / static load", FLANGE_COLOUR),
        ] {
            lines.push(Line {
                label: label.into(),
                colour,
                points: min_max_envelope(x, &column[range.clone()], buckets),
            });
        }
    }
    lines
}

/// The wheelset's curve body as a band, clipped to the samples; none if it lies outside.
fn curve_body_band(series: &RunSeries, wheelset: usize) -> Option<Band> {
    let (from, to) = series.curve_body_clipped_m(wheelset)?;
    Some(Band {
        label: format!("curve body (wheelset {})", wheelset + 1),
        colour: CURVE_BODY_COLOUR,
        from,
        to,
    })
}

/// Gives every panel the y range that `fit` finds for all their lines together.
fn share_y_range(panels: &mut [Panel], fit: impl Fn(&[f64]) -> (f64, f64)) {
    let ys: Vec<f64> = panels
        .iter()
        .flat_map(|p| p.lines.iter())
        .flat_map(|l| l.points.iter().map(|&(_, y)| y))
        .collect();
    let y_range = fit(&ys);
    for panel in panels {
        panel.y_range = y_range;
    }
}
