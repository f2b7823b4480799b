//! Line charts as SVG and PNG: stacked panels of labelled series, drawn with plotters.
//!
//! Text is laid out with the DejaVu Sans font embedded in the binary, so no system font is
//! needed and the SVG and the PNG of a figure look the same. The legend sits in a column to
//! the right of the charts, never over the data.

use std::sync::Once;

use anyhow::{anyhow, Result};
use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;

mod figure;
mod legend;
mod style;
#[cfg(test)]
mod tests;
mod ticks;

use figure::svg_of;
pub use figure::{figure, Drawing, Figure};
use legend::*;
use style::*;
pub use ticks::{format_log_tick, format_tick, linear_ticks, log_key_points, TICKS};

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// A solid line.
    Solid,
    /// A dashed line.
    Dashed,
    /// Markers only, no line.
    Points,
    /// A solid line with the area down to the previous stacked series of the panel (or to
    /// the bottom of the axes, for the first) filled in its colour: for quantities that add
    /// up, drawn as running totals in the order they add.
    Stacked,
}

/// One curve.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend entry.
    pub label: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates.
    pub y: Vec<f64>,
    /// Line style.
    pub stroke: Stroke,
    /// The palette entry to draw it in, to pair it with another series (a quantity and its
    /// estimate); `None` for the series' own place in the panel.
    pub colour: Option<usize>,
}

impl Series {
    /// A solid series.
    pub fn solid(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
            stroke: Stroke::Solid,
            colour: None,
        }
    }

    /// A dashed series.
    pub fn dashed(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
            stroke: Stroke::Dashed,
            colour: None,
        }
    }

    /// The series drawn in palette entry `colour`, to pair it with another.
    pub fn coloured(mut self, colour: usize) -> Self {
        self.colour = Some(colour);
        self
    }

    /// A stacked series: `y` is the running total up to and including this one.
    pub fn stacked(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
            stroke: Stroke::Stacked,
            colour: None,
        }
    }

    /// A series of markers.
    pub fn points(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
            stroke: Stroke::Points,
            colour: None,
        }
    }
}

/// One chart: axes, labels and curves.
#[derive(Debug, Clone)]
pub struct Panel {
    /// Title above the chart.
    pub title: String,
    /// Label of the horizontal axis.
    pub x_label: String,
    /// Label of the vertical axis.
    pub y_label: String,
    /// Logarithmic horizontal axis.
    pub log_x: bool,
    /// The curves.
    pub series: Vec<Series>,
}

/// A complex receptance sampled at frequencies, for [`receptance_svg`].
pub struct ReceptanceCurve {
    /// Legend entry.
    pub label: String,
    /// Values [m/N] at the figure's frequencies.
    pub values: Vec<num_complex::Complex64>,
    /// Line style.
    pub stroke: Stroke,
}

/// Receptance magnitude [dB re 1 m/N] and, if asked, phase [°] against log frequency, as the
/// paper draws them (Figs. 6 and 8), as SVG.
pub fn receptance_svg(
    title: &str,
    frequencies: &[f64],
    curves: &[ReceptanceCurve],
    with_phase: bool,
) -> Result<String> {
    let (panels, height) = receptance_panels(title, frequencies, curves, with_phase);
    render_svg(&panels, 800, height)
}

/// [`receptance_svg`] as SVG and PNG.
pub fn receptance_figure(
    title: &str,
    frequencies: &[f64],
    curves: &[ReceptanceCurve],
    with_phase: bool,
) -> Result<Figure> {
    let (panels, height) = receptance_panels(title, frequencies, curves, with_phase);
    render(&panels, 800, height)
}

/// The panels of a receptance figure and the height of each.
fn receptance_panels(
    title: &str,
    frequencies: &[f64],
    curves: &[ReceptanceCurve],
    with_phase: bool,
) -> (Vec<Panel>, u32) {
    let panel = |title: &str, y_label: &str, value: &dyn Fn(num_complex::Complex64) -> f64| Panel {
        title: title.into(),
        x_label: "frequency [Hz]".into(),
        y_label: y_label.into(),
        log_x: true,
        series: curves
            .iter()
            .map(|c| Series {
                label: c.label.clone(),
                x: frequencies.to_vec(),
                y: c.values.iter().map(|&h| value(h)).collect(),
                stroke: c.stroke,
                colour: None,
            })
            .collect(),
    };
    let mut panels = vec![panel(title, "receptance [dB re 1 m/N]", &|h| {
        20.0 * h.norm().log10()
    })];
    if with_phase {
        panels.push(panel("Phase", "phase [degrees]", &|h| h.arg().to_degrees()));
    }
    (panels, if with_phase { 340 } else { 460 })
}

/// Registers the embedded font once per process.
fn register_font() {
    static FONT: Once = Once::new();
    FONT.call_once(|| {
        let bytes: &'static [u8] = include_bytes!("../../assets/DejaVuSans.ttf");
        // The font is part of the binary: failing to parse it is a build defect.
        if plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_err() {
            panic!("the embedded DejaVu Sans font does not parse");
        }
    });
}

/// Renders panels stacked vertically into an SVG document, `panel_height` pixels each.
pub fn render_svg(panels: &[Panel], width: u32, panel_height: u32) -> Result<String> {
    svg_of(&Stacked::new(panels, width, panel_height))
}

/// Renders panels stacked vertically, `panel_height` pixels each, as SVG and PNG.
pub fn render(panels: &[Panel], width: u32, panel_height: u32) -> Result<Figure> {
    figure(&Stacked::new(panels, width, panel_height))
}

fn plot_error(e: impl std::fmt::Display) -> anyhow::Error {
    anyhow!("drawing a plot failed: {e}")
}

/// Panels one above the other, sharing one legend column width so that their axes line up.
struct Stacked<'a> {
    panels: &'a [Panel],
    width: u32,
    panel_height: u32,
}

impl<'a> Stacked<'a> {
    fn new(panels: &'a [Panel], width: u32, panel_height: u32) -> Self {
        Stacked {
            panels,
            width,
            panel_height,
        }
    }
}

impl Drawing for Stacked<'_> {
    fn size(&self) -> (u32, u32) {
        (
            self.width,
            self.panel_height * self.panels.len().max(1) as u32,
        )
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()> {
        register_font();
        root.fill(&WHITE).map_err(plot_error)?;
        let layout = legend_layout(self.panels, self.width, self.panel_height)?;
        let areas = root.split_evenly((self.panels.len().max(1), 1));
        for (i, (area, panel)) in areas.iter().zip(self.panels).enumerate() {
            let (chart_area, legend_area) = area.split_horizontally(layout.chart_width);
            draw_panel(&chart_area, panel)?;
            // A legend identical to the panel above's would only repeat it.
            let repeated = i > 0 && labels(&self.panels[i - 1]) == labels(panel);
            if !repeated {
                draw_legend(&legend_area, &layout.entries[i])?;
            }
        }
        Ok(())
    }
}

/// The range of finite values, widened a little so that curves do not touch the frame.
fn padded_range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (low, high) = values
        .filter(|v| v.is_finite() && (!log || *v > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !low.is_finite() {
        return if log { (1.0, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        // A single abscissa still needs a decade around it to draw.
        return if high > low {
            (low, high)
        } else {
            (low / 10f64.sqrt(), low * 10f64.sqrt())
        };
    }
    let span = if high > low {
        high - low
    } else {
        low.abs().max(1.0)
    };
    (low - 0.05 * span, high + 0.05 * span)
}

/// The points of a series that can be drawn on the panel's axes.
fn finite_points(panel: &Panel, series: &Series) -> Vec<(f64, f64)> {
    series
        .x
        .iter()
        .zip(&series.y)
        .filter(|(x, y)| x.is_finite() && y.is_finite() && (!panel.log_x || **x > 0.0))
        .map(|(x, y)| (*x, *y))
        .collect()
}

fn draw_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, panel: &Panel) -> Result<()> {
    let (x_low, x_high) = padded_range(
        panel.series.iter().flat_map(|s| s.x.iter().copied()),
        panel.log_x,
    );
    let (y_low, y_high) =
        padded_range(panel.series.iter().flat_map(|s| s.y.iter().copied()), false);
    let y_format = linear_ticks(y_low, y_high);
    if panel.log_x {
        let x_format = |v: &f64| format_log_tick(*v);
        let axes = Axes {
            x: (x_low..x_high)
                .log_scale()
                .with_key_points(log_key_points(x_low, x_high)),
            y: y_low..y_high,
            x_format: &x_format,
            y_format: &y_format,
        };
        draw_with_axis(area, panel, axes)
    } else {
        let x_format = linear_ticks(x_low, x_high);
        let axes = Axes {
            x: x_low..x_high,
            y: y_low..y_high,
            x_format: &x_format,
            y_format: &y_format,
        };
        draw_with_axis(area, panel, axes)
    }
}

/// Largest title font, 18 px down to 11 px, whose text fits in a chart `width` pixels wide
/// (a title wider than its chart is centred past the figure's edge and cut).
fn caption_size(title: &str, width: u32) -> Result<u32> {
    register_font();
    for size in (11..=18).rev() {
        let text_width = ("sans-serif", size)
            .into_font()
            .box_size(title)
            .map_err(plot_error)?
            .0;
        if text_width + 24 <= width {
            return Ok(size);
        }
    }
    Ok(11)
}

/// The coordinates of a chart and how their ticks read.
struct Axes<'f, X> {
    x: X,
    y: std::ops::Range<f64>,
    x_format: &'f dyn Fn(&f64) -> String,
    y_format: &'f dyn Fn(&f64) -> String,
}

fn draw_with_axis<DB, X>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    axes: Axes<'_, X>,
) -> Result<()>
where
    DB: DrawingBackend,
    X: AsRangedCoord<Value = f64>,
    X::CoordDescType: ValueFormatter<f64>,
{
    let title_size = caption_size(&panel.title, area.dim_in_pixel().0)?;
    // Stacked areas start from zero (shares, powers), or from the bottom if it lies above.
    let axes_bottom = 0f64.clamp(axes.y.start, axes.y.end);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", title_size))
        .margin(12)
        // Room for half of the last tick label, which is centred on the frame's right edge.
        .margin_right(28)
        .x_label_area_size(44)
        .y_label_area_size(72)
        .build_cartesian_2d(axes.x, axes.y)
        .map_err(plot_error)?;
    chart
        .configure_mesh()
        .x_desc(&panel.x_label)
        .y_desc(&panel.y_label)
        .x_labels(TICKS)
        .y_labels(TICKS)
        .x_label_formatter(axes.x_format)
        .y_label_formatter(axes.y_format)
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 14))
        .light_line_style(TRANSPARENT)
        .bold_line_style(RGBColor(225, 225, 225))
        .draw()
        .map_err(plot_error)?;
    let plotting = chart.plotting_area();
    let mut below: Option<Vec<(f64, f64)>> = None;
    for (i, series) in panel.series.iter().enumerate() {
        let points = finite_points(panel, series);
        let look = Look::of(series.colour.unwrap_or(i), series.stroke, points.len());
        if series.stroke == Stroke::Stacked {
            let floor = below
                .take()
                .unwrap_or_else(|| points.iter().map(|&(x, _)| (x, axes_bottom)).collect());
            let mut outline = points.clone();
            outline.extend(floor.iter().rev());
            plotting
                .draw(&Polygon::new(outline, look.fill()))
                .map_err(plot_error)?;
            below = Some(points.clone());
        }
        if let Some(marker) = look.marker {
            for &p in &points {
                draw_marker(plotting, p, marker, look.style())?;
            }
        }
        if let Some(dashes) = look.dashes {
            plotting
                .draw(&PatternPath {
                    points,
                    dashes,
                    style: look.style(),
                })
                .map_err(plot_error)?;
        }
    }
    Ok(())
}
