//! What a figure shows, as plain data: a title over a grid of panels, each with its axes,
//! lines, shaded distance bands and marked frequencies. [`super::creep`] and
//! [`super::spectra`] build these from a run; [`super::render`] draws them. Keeping the two
//! apart lets the tests check the numbers a figure shows without reading pixels.

use plotters::style::RGBColor;

/// Creep force factor lines.
pub const CREEP_COLOUR: RGBColor = RGBColor(0x1f, 0x5f, 0xbf);
/// A two-point wheel's tread point's own creep force factor.
pub const TREAD_COLOUR: RGBColor = RGBColor(0x17, 0xbe, 0xcf);
/// A two-point wheel's flange point's own creep force factor.
pub const FLANGE_COLOUR: RGBColor = RGBColor(0x94, 0x67, 0xbd);
/// Saturation value lines.
pub const SATURATION_COLOUR: RGBColor = RGBColor(0xd6, 0x27, 0x28);
/// Spectrum lines.
pub const SPECTRUM_COLOUR: RGBColor = RGBColor(0x1f, 0x5f, 0xbf);
/// The sleeper-passing frequency marker.
pub const SLEEPER_COLOUR: RGBColor = RGBColor(0x2c, 0xa0, 0x2c);
/// The dominant-peak marker.
pub const PEAK_COLOUR: RGBColor = RGBColor(0xff, 0x7f, 0x0e);
/// The curve-body band.
pub const CURVE_BODY_COLOUR: RGBColor = RGBColor(0xe4, 0xe4, 0xe4);
/// The band of the zoom figure, on the distance figure.
pub const ZOOM_COLOUR: RGBColor = RGBColor(0xff, 0xe0, 0xa0);

/// One figure, written as `<stem>.svg` and `<stem>.png`.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// File name without extension, e.g. `creep-force`.
    pub stem: &'static str,
    /// Title over all panels, naming the scenario.
    pub title: String,
    /// Size in pixels (SVG user units), width × height.
    pub size_px: (u32, u32),
    /// Panel grid, rows × columns; `panels` fills it row by row.
    pub grid: (usize, usize),
    /// The panels.
    pub panels: Vec<Panel>,
}

/// One set of axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Caption over the axes, e.g. `(a) leading wheelset, high rail`.
    pub caption: String,
    /// x-axis label with its unit.
    pub x_label: String,
    /// y-axis label with its unit.
    pub y_label: String,
    /// x-axis range (in the x label's unit).
    pub x_range: (f64, f64),
    /// y-axis range.
    pub y_range: (f64, f64),
    /// Shaded x intervals, drawn first (under the lines).
    pub bands: Vec<Band>,
    /// Data lines, in legend order.
    pub lines: Vec<Line>,
    /// Vertical markers at given x, drawn last.
    pub markers: Vec<Marker>,
}

/// A polyline with a legend entry.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// Legend text.
    pub label: String,
    /// Colour.
    pub colour: RGBColor,
    /// (x, y) points, x increasing.
    pub points: Vec<(f64, f64)>,
}

/// A shaded x interval over the panel's height, with a legend entry.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// Legend text.
    pub label: String,
    /// Fill colour.
    pub colour: RGBColor,
    /// Start, in x-axis units.
    pub from: f64,
    /// End, in x-axis units.
    pub to: f64,
}

/// A dashed vertical line at `x`, with a legend entry and a short tag at its top.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    /// Legend text, e.g. `sleeper passing 20.3 Hz`.
    pub label: String,
    /// Short text beside the line's top, e.g. `20.3 Hz`.
    pub tag: String,
    /// Colour.
    pub colour: RGBColor,
    /// Where, in x-axis units.
    pub x: f64,
}

/// Room above the data, as a fraction of its span: the legend sits there, in the upper
/// right corner, without hiding a line.
pub const LEGEND_HEADROOM: f64 = 0.4;

/// A y range holding `values`: from 0 (or below it, for negative data) to the maximum plus
/// [`LEGEND_HEADROOM`].
pub fn y_range_from_zero<'a>(values: impl IntoIterator<Item = &'a f64>) -> (f64, f64) {
    let (mut low, mut high) = (0.0_f64, 0.0_f64);
    for &v in values {
        low = low.min(v);
        high = high.max(v);
    }
    if high - low <= f64::EPSILON {
        // NOTE: an all-zero series would give an empty range, which plotters cannot map.
        high = low + 1.0;
    }
    (low, high + LEGEND_HEADROOM * (high - low))
}

/// A y range fitted to `values`, for a zoom: 10 % of their span below the minimum (but not
/// below 0 for data that are not negative, as force ratios are not) and
/// [`LEGEND_HEADROOM`] above the maximum; so a small oscillation on a large mean fills the
/// panel instead of a sliver of it.
pub fn y_range_fitted<'a>(values: impl IntoIterator<Item = &'a f64>) -> (f64, f64) {
    let (mut low, mut high) = (f64::INFINITY, f64::NEG_INFINITY);
    for &v in values {
        low = low.min(v);
        high = high.max(v);
    }
    if low > high {
        return (0.0, 1.0);
    }
    // NOTE: a flat line would give an empty range, which plotters cannot map.
    let span = (high - low).max(1e-3 * high.abs()).max(1e-9);
    let bottom = low - 0.1 * span;
    let bottom = if low >= 0.0 { bottom.max(0.0) } else { bottom };
    (bottom, high + LEGEND_HEADROOM * span)
}
