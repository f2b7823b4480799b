//! A figure in both formats, SVG and PNG, from one drawing routine.

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::*;

/// A figure in both formats: SVG text and encoded PNG bytes of the same size.
#[derive(Debug, Clone)]
pub struct Figure {
    /// The SVG document.
    pub svg: String,
    /// The PNG file's bytes.
    pub png: Vec<u8>,
}

/// Something drawn the same way on any plotters backend, so that its SVG and PNG agree.
pub trait Drawing {
    /// Width and height \[px\].
    fn size(&self) -> (u32, u32);
    /// Draws onto the whole of `root`.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>;
}

/// Draws `drawing` as SVG and as PNG.
pub fn figure(drawing: &impl Drawing) -> Result<Figure> {
    Ok(Figure {
        svg: svg_of(drawing)?,
        png: png_of(drawing)?,
    })
}

pub(super) fn svg_of(drawing: &impl Drawing) -> Result<String> {
    register_font();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, drawing.size()).into_drawing_area();
        drawing.draw(&root)?;
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

pub(super) fn png_of(drawing: &impl Drawing) -> Result<Vec<u8>> {
    register_font();
    let (width, height) = drawing.size();
    let mut rgb = vec![255u8; width as usize * height as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (width, height)).into_drawing_area();
        drawing.draw(&root)?;
        root.present().map_err(plot_error)?;
    }
    encode_png(&rgb, width, height)
}

/// Encodes 8-bit RGB pixels, row by row, as a PNG file.
pub(super) fn encode_png(rgb: &[u8], width: u32, height: u32) -> Result<Vec<u8>> {
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(rgb)?;
    writer.finish()?;
    Ok(bytes)
}
