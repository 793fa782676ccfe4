//! Writes a [`Figure`] as SVG and PNG.
//!
//! Both are drawn in memory first (SVG into a string, PNG into an RGB buffer encoded with
//! the `png` crate), then written in one call each: a drawing failure leaves no file, and
//! a write failure is reported as [`PlotError::Write`] with the path.

use std::path::{Path, PathBuf};

use plotters::prelude::{BitMapBackend, IntoDrawingArea, SVGBackend};

use super::error::PlotError;
use super::figure::Figure;
use super::font;
use super::render::draw;
use crate::io::WriteError;

/// Writes `dir/<stem>.svg` and `dir/<stem>.png` and returns their paths, SVG first.
///
/// # Errors
///
/// [`PlotError::Draw`] if plotters or the PNG encoder fail, [`PlotError::Font`] if the
/// shipped font does not load, [`PlotError::Write`] if a file cannot be written.
pub fn write_figure(dir: &Path, figure: &Figure) -> Result<[PathBuf; 2], PlotError> {
    font::ensure_registered()?;
    let svg_path = dir.join(format!("{}.svg", figure.stem));
    let svg = render_svg(figure).map_err(|message| draw_error(&svg_path, message))?;
    write(&svg_path, svg.as_bytes())?;
    let png_path = dir.join(format!("{}.png", figure.stem));
    let png = render_png(figure).map_err(|message| draw_error(&png_path, message))?;
    write(&png_path, &png)?;
    Ok([svg_path, png_path])
}

/// `figure` as an SVG document. The font must be registered ([`font::ensure_registered`]).
///
/// # Errors
///
/// plotters' message when it cannot draw.
pub fn render_svg(figure: &Figure) -> Result<String, String> {
    let mut svg = String::new();
    {
        // NOTE: the backend writes into `svg` when it is dropped, at the end of this block.
        let root = SVGBackend::with_string(&mut svg, figure.size_px).into_drawing_area();
        draw(&root, figure).map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

/// `figure` as a PNG file's bytes (8-bit RGB). The font must be registered.
///
/// # Errors
///
/// plotters' or the PNG encoder's message.
pub fn render_png(figure: &Figure) -> Result<Vec<u8>, String> {
    let (width, height) = figure.size_px;
    let mut rgb = vec![0_u8; 3 * width as usize * height as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, figure.size_px).into_drawing_area();
        draw(&root, figure).map_err(|e| e.to_string())?;
    }
    encode_png(&rgb, width, height).map_err(|e| e.to_string())
}

fn encode_png(rgb: &[u8], width: u32, height: u32) -> Result<Vec<u8>, png::EncodingError> {
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(rgb)?;
    writer.finish()?;
    Ok(out)
}

fn draw_error(path: &Path, message: String) -> PlotError {
    PlotError::Draw {
        path: path.display().to_string(),
        message,
    }
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), PlotError> {
    std::fs::write(path, bytes).map_err(|source| WriteError::new(path, source).into())
}
