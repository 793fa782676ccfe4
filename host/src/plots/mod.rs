//! The figures of `railslip run`, in the spirit of the paper's Figure 3, as SVG and PNG:
//!
//! - `creep-force`: creep force factor and saturation value against distance on the high
//!   and low rails, for the leading and the trailing wheelset ([`distance_figure`]);
//! - `creep-force-zoom`: the leading wheelset over 4 m in the curve body
//!   ([`zoom_figure`]);
//! - `spectrum`: the spectrum of the leading wheelset's creep force factor on each rail,
//!   with the sleeper-passing frequency and the dominant peak marked
//!   ([`spectrum_figure`]).
//!
//! A run's columns go in as a [`RunSeries`]; [`build_figures`] turns them into plain
//! [`Figure`] descriptions (what each panel shows, testable without pixels), and
//! [`write_figures`] draws and writes them. Text in PNGs is rasterised from a font shipped
//! in the binary (`font.rs`), so no system fonts are needed.

mod creep;
mod envelope;
mod error;
mod figure;
mod files;
mod font;
mod render;
mod series;
mod spectra;

#[cfg(test)]
mod tests;

use std::path::{Path, PathBuf};

pub use self::creep::{ZOOM_LENGTH_M, distance_figure, zoom_figure, zoom_window_m};
pub use self::envelope::min_max_envelope;
pub use self::error::PlotError;
pub use self::figure::{Band, Figure, LEGEND_HEADROOM, Line, Marker, Panel};
pub use self::files::write_figure;
pub use self::series::{MIN_SAMPLES, Rail, RunSeries, WHEELSETS};
pub use self::spectra::{SPECTRUM_SPAN_SLEEPER_MULTIPLE, leading_dominant_hz, spectrum_figure};

use crate::io::WriteError;

/// The three figures of a run, checked: distance, zoom, spectrum.
///
/// # Errors
///
/// [`PlotError`] if the series do not fit together ([`RunSeries::validate`]) or the
/// shipped font does not load.
pub fn build_figures(series: &RunSeries) -> Result<Vec<Figure>, PlotError> {
    series.validate()?;
    // NOTE: the font must be registered before any drawing, SVG too: plotters lays text out
    // with it to place labels.
    font::ensure_registered()?;
    Ok(vec![
        distance_figure(series),
        zoom_figure(series),
        spectrum_figure(series),
    ])
}

/// Draws the run's figures and writes each as `dir/<stem>.svg` and `dir/<stem>.png`
/// (creating `dir` if needed); returns the six paths, in figure order, SVG before PNG.
///
/// # Errors
///
/// [`PlotError`] for series that do not fit together or a drawing failure,
/// [`PlotError::Write`] if `dir` or a file cannot be written.
pub fn write_figures(dir: &Path, series: &RunSeries) -> Result<Vec<PathBuf>, PlotError> {
    let figures = build_figures(series)?;
    std::fs::create_dir_all(dir).map_err(|source| WriteError::new(dir, source))?;
    let mut paths = Vec::with_capacity(2 * figures.len());
    for figure in &figures {
        paths.extend(write_figure(dir, figure)?);
    }
    Ok(paths)
}
