//! The spectrum figure: the amplitude spectrum of the leading wheelset's creep force
//! factor over its curve body, on the high and the low rail, with the sleeper-passing
//! frequency and the dominant peak marked.
//!
//! The spectrum and the peak are [`crate::analysis`]'s (detrended, Hann-windowed,
//! zero-padded FFT; peak refined by a log-parabola), over the band the run's summary uses,
//! so the figure marks the frequency the summary reports. The paper finds the high rail at
//! 23.5 Hz, near the 20.3 Hz sleeper passing, and the low rail at double that.

use crate::analysis::{DOMINANCE_THRESHOLD, dominant_frequency_hz, spectrum, wavelength_m};

use super::envelope::min_max_envelope;
use super::figure::{
    Figure, Line, Marker, PEAK_COLOUR, Panel, SLEEPER_COLOUR, SPECTRUM_COLOUR, y_range_from_zero,
};
use super::series::{Rail, RunSeries};

/// The frequency axis ends at this many times the sleeper-passing frequency (or at the
/// Nyquist frequency, if lower): it then holds the high rail's basic frequency, the low
/// rail's double and the wheelset torsion mode (75.6 Hz, 3.7× at 50 km/h).
pub const SPECTRUM_SPAN_SLEEPER_MULTIPLE: f64 = 5.0;

/// Points kept per spectrum line: two per pixel column of a 700 px panel (the max of each
/// column keeps every peak's height).
const SPECTRUM_BUCKETS: usize = 700;

/// The dominant frequency (Hz) of the leading wheelset's creep force factor on `rail`
/// over its curve body, as the figure marks it; `None` below
/// [`DOMINANCE_THRESHOLD`].
pub fn leading_dominant_hz(series: &RunSeries, rail: Rail) -> Option<f64> {
    let samples = leading_curve_body(series, rail);
    let (low_hz, high_hz) = series.dominant_band_hz;
    dominant_frequency_hz(
        samples,
        series.sample_hz,
        low_hz,
        high_hz,
        DOMINANCE_THRESHOLD,
    )
}

/// Figure `spectrum`: (a) high rail, (b) low rail.
pub fn spectrum_figure(series: &RunSeries) -> Figure {
    let x_max_hz =
        (SPECTRUM_SPAN_SLEEPER_MULTIPLE * series.sleeper_passing_hz).min(0.5 * series.sample_hz);
    let panels: Vec<Panel> = Rail::BOTH
        .iter()
        .zip(['a', 'b'])
        .map(|(rail, letter)| rail_panel(series, *rail, letter, x_max_hz))
        .collect();
    let (from_m, to_m) = leading_curve_body_m(series);
    Figure {
        stem: "spectrum",
        title: format!(
            "{}: spectrum of the leading wheelset's creep force factor, curve body {:.0}–{:.0} m",
            series.scenario, from_m, to_m
        ),
        size_px: (1600, 700),
        grid: (1, 2),
        panels,
    }
}

fn rail_panel(series: &RunSeries, rail: Rail, letter: char, x_max_hz: f64) -> Panel {
    let s = spectrum(leading_curve_body(series, rail), series.sample_hz);
    let shown = s.frequency_hz.partition_point(|&f| f <= x_max_hz);
    let points = min_max_envelope(
        &s.frequency_hz[..shown],
        &s.amplitude[..shown],
        SPECTRUM_BUCKETS,
    );
    let y_range = y_range_from_zero(points.iter().map(|(_, a)| a));
    let mut markers = vec![Marker {
        label: format!("sleeper passing {:.1} Hz", series.sleeper_passing_hz),
        tag: format!("{:.1} Hz", series.sleeper_passing_hz),
        colour: SLEEPER_COLOUR,
        x: series.sleeper_passing_hz,
    }];
    let dominant = leading_dominant_hz(series, rail);
    if let Some(f) = dominant {
        markers.push(Marker {
            label: format!(
                "dominant {f:.1} Hz, λ = {:.2} m",
                wavelength_m(series.speed_mps, f)
            ),
            tag: format!("{f:.1} Hz"),
            colour: PEAK_COLOUR,
            x: f,
        });
    }
    let verdict = match dominant {
        Some(f) => format!("dominant {f:.1} Hz"),
        None => format!("no peak above {DOMINANCE_THRESHOLD}"),
    };
    Panel {
        caption: format!("({letter}) leading wheelset 1, {}: {verdict}", rail.name()),
        x_label: "frequency (Hz)".into(),
        y_label: "amplitude of the creep force factor (–)".into(),
        x_range: (0.0, x_max_hz),
        y_range,
        bands: Vec::new(),
        lines: vec![Line {
            label: "creep force factor spectrum".into(),
            colour: SPECTRUM_COLOUR,
            points,
        }],
        markers,
    }
}

/// The leading wheelset's curve body, clipped to the samples.
fn leading_curve_body_m(series: &RunSeries) -> (f64, f64) {
    series
        .curve_body_clipped_m(0)
        .unwrap_or(series.curve_body_m[0])
}

/// The leading wheelset's creep force factor on `rail`, over its curve body.
fn leading_curve_body<'a>(series: &RunSeries<'a>, rail: Rail) -> &'a [f64] {
    let (from_m, to_m) = leading_curve_body_m(series);
    let wheel = series.wheel_index(0, rail);
    &series.creep_force_factor[wheel][series.index_range(from_m, to_m)]
}
