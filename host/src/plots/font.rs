//! The font of the PNG figures, compiled in and registered with plotters once.
//!
//! plotters' default text renderer asks the system for fonts (font-kit and fontconfig),
//! which a fresh CI machine or a test rig may not have; with the `ab_glyph` feature it
//! rasterises from fonts registered at run time instead. railslip ships a subset of
//! DejaVu Sans for that (`font/README.md` says how it was made, `font/LICENSE` its
//! licence). SVG figures only name the family; the viewer renders it.

use std::sync::OnceLock;

use plotters::style::{FontStyle, register_font};

use super::error::PlotError;

/// The family every figure's text uses.
pub const FAMILY: &str = "sans-serif";

/// DejaVu Sans 2.37, cut to the characters figures use.
static FONT_TTF: &[u8] = include_bytes!("font/DejaVuSans-subset.ttf");

/// Registers the shipped font as [`FAMILY`] (once per process; later calls only report
/// the first outcome). plotters falls back to this normal style for bold and italic.
///
/// # Errors
///
/// [`PlotError::Font`] if the font data does not parse (a corrupt build).
pub fn ensure_registered() -> Result<(), PlotError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| register_font(FAMILY, FontStyle::Normal, FONT_TTF).is_ok());
    if ok { Ok(()) } else { Err(PlotError::Font) }
}
