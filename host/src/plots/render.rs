//! Draws a [`Figure`] on any plotters backend (SVG text or an RGB buffer): the title, then
//! each panel's axes, bands, lines, dashed markers with their tags, and its legend.

use std::iter::once;

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::element::{EmptyElement, PathElement, Rectangle, Text};
use plotters::prelude::{
    Cartesian2d, ChartBuilder, ChartContext, DrawingArea, DrawingAreaErrorKind, DrawingBackend,
    IntoFont, SeriesLabelPosition,
};
use plotters::series::{DashedLineSeries, LineSeries};
use plotters::style::{BLACK, Color, RGBColor, WHITE};

use super::figure::{Figure, Panel};
use super::font::FAMILY;

/// A drawing failure of backend `DB`.
pub type DrawError<DB> = DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>;

/// A panel's axes: distance or frequency against a dimensionless ratio, both `f64`.
type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

const TITLE_PX: u32 = 30;
const CAPTION_PX: u32 = 20;
const AXIS_DESC_PX: u32 = 17;
const TICK_PX: u32 = 14;
const LEGEND_PX: u32 = 15;
/// Data lines are one pixel wide. NOTE: plotters draws wider polylines as polygons whose
/// corner vertices are line intersections; at the near-reversals of a min–max envelope
/// (a stick–slip trace) those fly off far outside the panel as spikes. One-pixel lines are
/// drawn segment by segment and cannot.
const DATA_LINE_PX: u32 = 1;
/// Markers and legend swatches: two-point segments, which have no corners.
const MARK_LINE_PX: u32 = 2;
const TITLE_MARGIN_PX: u32 = 10;
/// Vertical step between the tags of successive markers, so that the tags of two close
/// frequencies (20.3 Hz sleeper passing, 23.5 Hz peak) do not overprint.
const TAG_STEP_PX: i32 = 20;
/// Grid lines: light enough not to compete with the data.
const GRID_COLOUR: RGBColor = RGBColor(0xdd, 0xdd, 0xdd);

/// Draws `figure` filling `root`, then presents it (flushes it to the backend).
///
/// # Errors
///
/// The backend's error, when plotters cannot draw or present.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: &Figure,
) -> Result<(), DrawError<DB>> {
    root.fill(&WHITE)?;
    // NOTE: ab_glyph places glyphs a little above plotters' layout box; the top margin
    // keeps the title's ascenders inside the image.
    let body = root
        .margin(TITLE_MARGIN_PX, 0, 0, 0)
        .titled(&figure.title, (FAMILY, TITLE_PX))?;
    for (area, panel) in body.split_evenly(figure.grid).iter().zip(&figure.panels) {
        draw_panel(area, panel)?;
    }
    root.present()
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
) -> Result<(), DrawError<DB>> {
    let (x0, x1) = panel.x_range;
    let (y0, y1) = panel.y_range;
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.caption, (FAMILY, CAPTION_PX))
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .axis_desc_style((FAMILY, AXIS_DESC_PX))
        .label_style((FAMILY, TICK_PX))
        .bold_line_style(GRID_COLOUR)
        .max_light_lines(0)
        .draw()?;
    // NOTE: order: bands under everything, markers under the data (a peak marker would
    // hide the very peak it marks), the data, then the legend, where the markers' entries
    // are added after the data's.
    draw_bands(&mut chart, panel)?;
    draw_markers(&mut chart, panel)?;
    draw_lines(&mut chart, panel)?;
    add_marker_legend(&mut chart, panel)?;
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font((FAMILY, LEGEND_PX))
        .draw()
}

fn draw_bands<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    panel: &Panel,
) -> Result<(), DrawError<DB>> {
    let (y0, y1) = panel.y_range;
    for band in &panel.bands {
        let fill = band.colour.filled();
        chart
            .draw_series(once(Rectangle::new([(band.from, y0), (band.to, y1)], fill)))?
            .label(&band.label)
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 24, y + 6)], fill));
    }
    Ok(())
}

/// Each marker's dashed line and, just right of its top, its tag: the value reads off the
/// figure without the legend.
fn draw_markers<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    panel: &Panel,
) -> Result<(), DrawError<DB>> {
    let (y0, y1) = panel.y_range;
    for (i, marker) in panel.markers.iter().enumerate() {
        let style = marker.colour.stroke_width(MARK_LINE_PX);
        let dashes = DashedLineSeries::new([(marker.x, y0), (marker.x, y1)], 8, 5, style);
        chart.draw_series(dashes)?;
        let tag_style = (FAMILY, TICK_PX).into_font().color(&marker.colour);
        let offset = (5, 4 + TAG_STEP_PX * i as i32);
        chart.draw_series(once(
            EmptyElement::at((marker.x, y1)) + Text::new(marker.tag.clone(), offset, tag_style),
        ))?;
    }
    Ok(())
}

fn draw_lines<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    panel: &Panel,
) -> Result<(), DrawError<DB>> {
    for line in &panel.lines {
        let style = line.colour.stroke_width(DATA_LINE_PX);
        let swatch = line.colour.stroke_width(MARK_LINE_PX);
        chart
            .draw_series(LineSeries::new(line.points.iter().copied(), style))?
            .label(&line.label)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], swatch));
    }
    Ok(())
}

/// Legend entries for the markers, as empty series (their lines are already drawn).
fn add_marker_legend<DB: DrawingBackend>(
    chart: &mut Chart<'_, DB>,
    panel: &Panel,
) -> Result<(), DrawError<DB>> {
    for marker in &panel.markers {
        let swatch = marker.colour.stroke_width(MARK_LINE_PX);
        chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
            .label(&marker.label)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], swatch));
    }
    Ok(())
}
