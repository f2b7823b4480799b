//! Line charts as SVG and PNG: stacked panels of labelled series, drawn with plotters.
//!
//! Text is laid out with the DejaVu Sans font embedded in the binary, so no system font is
//! needed and the SVG and the PNG of a figure look the same. The legend sits in a column to
//! the right of the charts, never over the data.

use std::sync::Once;

use anyhow::{anyhow, Result};
use plotters::coord::ranged1d::{AsRangedCoord, Ranged, ValueFormatter};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::{CoordTranslate, Shift};
use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters_backend::{BackendCoord, DrawingErrorKind};

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// A solid line.
    Solid,
    /// A dashed line.
    Dashed,
    /// Markers only, no line.
    Points,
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
}

impl Series {
    /// A solid series.
    pub fn solid(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
            stroke: Stroke::Solid,
        }
    }

    /// A dashed series.
    pub fn dashed(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
            stroke: Stroke::Dashed,
        }
    }

    /// A series of markers.
    pub fn points(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
            stroke: Stroke::Points,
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
    /// Width and height [px].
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

fn svg_of(drawing: &impl Drawing) -> Result<String> {
    register_font();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, drawing.size()).into_drawing_area();
        drawing.draw(&root)?;
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

fn png_of(drawing: &impl Drawing) -> Result<Vec<u8>> {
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
fn encode_png(rgb: &[u8], width: u32, height: u32) -> Result<Vec<u8>> {
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(rgb)?;
    writer.finish()?;
    Ok(bytes)
}

/// Colours distinguishable in print and by most colour-blind readers (Okabe–Ito).
const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 0, 0),
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(120, 120, 120),
];

/// Dash patterns [px, alternately drawn and blank]; empty is a continuous line. Each pass
/// through the palette takes the next pattern, so that no two series of a panel look alike.
const SOLID_CYCLE: [&[u32]; 4] = [&[], &[10, 4, 2, 4], &[2, 3], &[16, 4, 2, 4, 2, 4]];
/// The same for dashed series: their own patterns, dashed from the first pass on.
const DASHED_CYCLE: [&[u32]; 4] = [&[8, 5], &[16, 6], &[8, 3, 2, 3, 2, 3], &[4, 4]];

/// Series with at most this many points get markers as well as their line.
const FEW_POINTS: usize = 3;

/// Marker shapes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Marker {
    Circle,
    Square,
    Triangle,
    Cross,
}

const MARKERS: [Marker; 4] = [
    Marker::Circle,
    Marker::Square,
    Marker::Triangle,
    Marker::Cross,
];

/// How a series and its legend sample look.
#[derive(Debug, Clone, Copy)]
struct Look {
    color: RGBColor,
    /// `None` for markers alone.
    dashes: Option<&'static [u32]>,
    marker: Option<Marker>,
}

impl Look {
    fn of(index: usize, stroke: Stroke, points: usize) -> Look {
        let color = PALETTE[index % PALETTE.len()];
        let pass = index / PALETTE.len();
        // Shapes change with every series, for readers without colour, and shift by one
        // each pass so that a colour never comes back with the same shape.
        let shape = MARKERS[(index + pass) % MARKERS.len()];
        let few = (points <= FEW_POINTS).then_some(shape);
        match stroke {
            Stroke::Solid => Look {
                color,
                dashes: Some(SOLID_CYCLE[pass % SOLID_CYCLE.len()]),
                marker: few,
            },
            Stroke::Dashed => Look {
                color,
                dashes: Some(DASHED_CYCLE[pass % DASHED_CYCLE.len()]),
                marker: few,
            },
            Stroke::Points => Look {
                color,
                dashes: None,
                marker: Some(shape),
            },
        }
    }

    fn style(&self) -> ShapeStyle {
        ShapeStyle::from(&self.color).stroke_width(2)
    }
}

/// A polyline drawn with a dash pattern measured in pixels along the line.
struct PatternPath<C> {
    points: Vec<C>,
    dashes: &'static [u32],
    style: ShapeStyle,
}

impl<'a, C> PointCollection<'a, C> for &'a PatternPath<C> {
    type Point = &'a C;
    type IntoIter = &'a [C];
    fn point_iter(self) -> &'a [C] {
        &self.points
    }
}

impl<C, DB: DrawingBackend> Drawable<DB> for PatternPath<C> {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        points: I,
        backend: &mut DB,
        _: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        let mut points: Vec<BackendCoord> = points.collect();
        points.dedup();
        for piece in dash_pieces(&points, self.dashes) {
            for run in split_at_turns(&piece) {
                backend.draw_path(run.iter().copied(), &self.style)?;
            }
        }
        Ok(())
    }
}

/// The drawn pieces of a polyline under a dash pattern; the pattern runs on across vertices so
/// that densely sampled curves are dashed like straight ones.
fn dash_pieces(points: &[BackendCoord], dashes: &[u32]) -> Vec<Vec<BackendCoord>> {
    if dashes.is_empty() || points.len() < 2 {
        return vec![points.to_vec()];
    }
    let at = |(x0, y0): BackendCoord, (x1, y1): BackendCoord, t: f64| {
        let lerp = |a: i32, b: i32| (f64::from(a) + t * f64::from(b - a)).round() as i32;
        (lerp(x0, x1), lerp(y0, y1))
    };
    let (mut pieces, mut current) = (Vec::new(), vec![points[0]]);
    let (mut index, mut left, mut on) = (0, f64::from(dashes[0]), true);
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let length = f64::from(b.0 - a.0).hypot(f64::from(b.1 - a.1));
        let mut done = 0.0;
        while length - done > left {
            done += left;
            let p = at(a, b, done / length);
            if on {
                current.push(p);
                pieces.push(std::mem::take(&mut current));
            } else {
                current = vec![p];
            }
            on = !on;
            index = (index + 1) % dashes.len();
            left = f64::from(dashes[index]);
        }
        left -= length - done;
        if on {
            current.push(b);
        }
    }
    if on && current.len() > 1 {
        pieces.push(current);
    }
    pieces
}

/// Splits a polyline where it doubles back on itself. The bitmap backend joins wide line
/// segments with unlimited mitres, which turn the sharp peaks of a resonance into long spikes;
/// separate runs meet without a join.
fn split_at_turns(points: &[BackendCoord]) -> Vec<&[BackendCoord]> {
    let mut runs = Vec::new();
    let mut start = 0;
    for i in 1..points.len().saturating_sub(1) {
        let (a, b, c) = (points[i - 1], points[i], points[i + 1]);
        let (u, v) = ((b.0 - a.0, b.1 - a.1), (c.0 - b.0, c.1 - b.1));
        let dot = f64::from(u.0 * v.0 + u.1 * v.1);
        // Turning by more than 90°.
        if dot < 0.0 {
            runs.push(&points[start..=i]);
            start = i;
        }
    }
    runs.push(&points[start..]);
    runs
}

/// Draws a marker centred on `at`, in the area's own coordinates.
fn draw_marker<DB, CT>(
    area: &DrawingArea<DB, CT>,
    at: CT::From,
    marker: Marker,
    style: ShapeStyle,
) -> Result<()>
where
    DB: DrawingBackend,
    CT: CoordTranslate,
    CT::From: Clone + 'static,
{
    let r = 4;
    let origin = EmptyElement::at(at);
    match marker {
        Marker::Circle => area.draw(&(origin + Circle::new((0, 0), r, style))),
        Marker::Square => area.draw(&(origin + Rectangle::new([(-r, -r), (r, r)], style))),
        Marker::Triangle => area.draw(&(origin + TriangleMarker::new((0, 0), r + 1, style))),
        Marker::Cross => area.draw(&(origin + Cross::new((0, 0), r, style))),
    }
    .map_err(plot_error)
}

/// Registers the embedded font once per process.
fn register_font() {
    static FONT: Once = Once::new();
    FONT.call_once(|| {
        let bytes: &'static [u8] = include_bytes!("../assets/DejaVuSans.ttf");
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

/// Legend text size [px].
const LEGEND_FONT: u32 = 13;
/// Height of one legend text line [px].
const LEGEND_LINE: i32 = 17;
/// Length of a legend's line sample [px].
const SAMPLE: i32 = 32;
/// Space between sample and text, and around the legend's contents [px].
const GAP: i32 = 8;
/// Distance from the panel's top to the legend's, level with the plotting area [px].
const LEGEND_TOP: i32 = 44;

/// One legend entry: its series' look, its label wrapped into lines, and where it goes.
#[derive(Debug, Clone)]
struct Entry {
    look: Look,
    lines: Vec<String>,
    /// Offset of its top-left corner from the legend frame's [px].
    at: (i32, i32),
}

/// Where the legend goes: charts take `chart_width` pixels on the left, legends the rest.
#[derive(Debug, Clone)]
struct LegendLayout {
    chart_width: u32,
    /// Per panel.
    entries: Vec<Vec<Entry>>,
}

fn labels(panel: &Panel) -> Vec<&str> {
    panel.series.iter().map(|s| s.label.as_str()).collect()
}

fn text_width(text: &str) -> Result<u32> {
    register_font();
    let font = ("sans-serif", LEGEND_FONT).into_font();
    Ok(font.box_size(text).map_err(plot_error)?.0)
}

/// Splits a label at spaces into lines at most `limit` pixels wide; a word wider than the limit
/// keeps a line of its own, so no label is ever cut.
fn wrap(label: &str, limit: u32) -> Result<Vec<String>> {
    let mut lines: Vec<String> = Vec::new();
    for word in label.split_whitespace() {
        match lines.last_mut() {
            Some(line) if text_width(&format!("{line} {word}"))? <= limit => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    Ok(lines)
}

/// Legend entries of each panel (series with a label), wrapped at `limit` pixels, not yet
/// placed; and the widest line.
fn legend_entries(panels: &[Panel], limit: u32) -> Result<(Vec<Vec<Entry>>, u32)> {
    let mut entries = Vec::new();
    let mut widest = 0;
    for panel in panels {
        let mut panel_entries = Vec::new();
        for (i, series) in panel.series.iter().enumerate() {
            let look = Look::of(i, series.stroke, finite_points(panel, series).len());
            if series.label.trim().is_empty() {
                continue;
            }
            let lines = wrap(&series.label, limit)?;
            for line in &lines {
                widest = widest.max(text_width(line)?);
            }
            panel_entries.push(Entry {
                look,
                lines,
                at: (0, 0),
            });
        }
        entries.push(panel_entries);
    }
    Ok((entries, widest))
}

/// Places entries top to bottom, starting a new column where one would pass `height`; returns
/// the number of columns used.
fn place(entries: &mut [Entry], column_width: i32, height: i32) -> usize {
    let (mut column, mut y) = (0, GAP);
    for entry in entries.iter_mut() {
        let tall = entry.lines.len() as i32 * LEGEND_LINE + 4;
        if y > GAP && y + tall > height {
            (column, y) = (column + 1, GAP);
        }
        entry.at = (GAP + column * column_width, y);
        y += tall;
    }
    if entries.is_empty() {
        0
    } else {
        column as usize + 1
    }
}

/// The legend column, wide enough for the widest label line, labels wrapped at 30 % of the
/// figure's width so that the charts keep most of it. A legend taller than its panel is set
/// in more columns, with narrower wrapping.
fn legend_layout(panels: &[Panel], width: u32, panel_height: u32) -> Result<LegendLayout> {
    let height = panel_height as i32 - LEGEND_TOP - 2 * GAP;
    let mut best = None;
    for columns in 1..=3 {
        let (mut entries, widest) = legend_entries(panels, width * 3 / 10 / columns)?;
        // The text measure is of the outlines: leave a little for anti-aliasing and hinting.
        let column_width = (widest + widest / 20) as i32 + SAMPLE + 2 * GAP;
        let used = entries
            .iter_mut()
            .map(|e| place(e, column_width, height))
            .max()
            .unwrap_or(0);
        let legend = if widest == 0 {
            0
        } else {
            // Margin and frame padding on the left, columns, margin on the right.
            (3 * GAP + used as i32 * column_width) as u32
        };
        best = Some(LegendLayout {
            chart_width: width.saturating_sub(legend).max(width / 2),
            entries,
        });
        if used <= columns as usize {
            break;
        }
    }
    Ok(best.expect("at least one layout is tried"))
}

/// The right edge of a legend's frame: the column is as wide as the figure's widest legend,
/// the frame fits its own entries.
fn frame_right(entries: &[Entry]) -> Result<i32> {
    let mut right = 0;
    for entry in entries {
        for line in &entry.lines {
            let text = text_width(line)? as i32;
            right = right.max(entry.at.0 + SAMPLE + GAP + text + text / 20);
        }
    }
    Ok(2 * GAP + right)
}

/// Draws the entries from the top left of `area`, inside a thin frame.
fn draw_legend<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, entries: &[Entry]) -> Result<()> {
    if entries.is_empty() {
        return Ok(());
    }
    let font = ("sans-serif", LEGEND_FONT).into_font().color(&BLACK);
    let (width, _) = area.dim_in_pixel();
    let bottom = entries
        .iter()
        .map(|e| e.at.1 + e.lines.len() as i32 * LEGEND_LINE)
        .max()
        .unwrap_or(0);
    let right = frame_right(entries)?.min(width as i32 - GAP);
    area.draw(&Rectangle::new(
        [(GAP, LEGEND_TOP), (right, LEGEND_TOP + bottom + GAP)],
        ShapeStyle::from(&RGBColor(190, 190, 190)).stroke_width(1),
    ))
    .map_err(plot_error)?;
    for entry in entries {
        let (x, mut y) = (GAP + entry.at.0, LEGEND_TOP + entry.at.1);
        draw_sample(area, entry.look, (x, y + LEGEND_LINE / 2))?;
        for line in &entry.lines {
            let text = Text::new(line.clone(), (x + SAMPLE + GAP, y + 2), font.clone());
            area.draw(&text).map_err(plot_error)?;
            y += LEGEND_LINE;
        }
    }
    Ok(())
}

/// A short stretch of the series' line with its marker in the middle, starting at `left`.
fn draw_sample<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    look: Look,
    (x, y): (i32, i32),
) -> Result<()> {
    if let Some(dashes) = look.dashes {
        area.draw(&PatternPath {
            points: vec![(x, y), (x + SAMPLE, y)],
            dashes,
            style: look.style(),
        })
        .map_err(plot_error)?;
    }
    if let Some(marker) = look.marker {
        draw_marker(area, (x + SAMPLE / 2, y), marker, look.style())?;
    }
    Ok(())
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

/// Number of tick labels asked of plotters on each axis; [`linear_ticks`] reckons with it.
pub const TICKS: usize = 10;

/// The spacing plotters will choose between the ticks of a linear axis.
fn tick_step(low: f64, high: f64) -> f64 {
    let ticks = RangedCoordf64::from(low..high).key_points(TICKS);
    match ticks.as_slice() {
        [a, b, ..] => b - a,
        _ => (high - low).abs(),
    }
}

/// Decimals that show every multiple of `step` exactly: 0 for 1 or 20, 1 for 0.5 or 2.5, 2 for
/// 0.25.
fn decimals(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 0;
    }
    (0..9)
        .find(|&d| {
            let scaled = step * 10f64.powi(d as i32);
            (scaled - scaled.round()).abs() < 1e-6 * scaled.max(1.0)
        })
        .unwrap_or(9)
}

/// A linear axis's tick label: decimals from the tick spacing, never "-0".
pub fn format_tick(value: f64, step: f64) -> String {
    let text = format!("{value:.*}", decimals(step));
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}

/// Tick labels of a linear axis over `low..high`, with the decimals its tick spacing needs.
pub fn linear_ticks(low: f64, high: f64) -> impl Fn(&f64) -> String {
    let step = tick_step(low, high);
    move |v: &f64| format_tick(*v, step)
}

/// A log axis's tick label: "10", "100", "1000", "0.1"; from 100 000 up, "1e5".
pub fn format_log_tick(value: f64) -> String {
    if value >= 1e5 {
        let exponent = value.log10().floor();
        let mantissa = value / 10f64.powf(exponent);
        return format!(
            "{}e{exponent}",
            format_tick(mantissa, 0.1).trim_end_matches(".0")
        );
    }
    let magnitude = value.abs().log10().floor();
    // Enough decimals for two significant figures below 1, none from 1 up.
    let step = 10f64.powf(magnitude.min(0.0) - 1.0);
    let text = format_tick(value, step);
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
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
            x: (x_low..x_high).log_scale(),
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
    for (i, series) in panel.series.iter().enumerate() {
        let points = finite_points(panel, series);
        let look = Look::of(i, series.stroke, points.len());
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_titles_get_a_smaller_font_to_fit_their_chart() {
        let long = "Wheel velocity at the contact point, new flat 2 mm, 50 kN, 80 km/h (Fig. 16)";
        assert_eq!(caption_size("short", 500).unwrap(), 18);
        let size = caption_size(long, 520).unwrap();
        assert!(size < 18);
        let width = ("sans-serif", size).into_font().box_size(long).unwrap().0;
        assert!(width + 24 <= 520, "{width}");
    }

    fn panel(log_x: bool, series: Vec<Series>) -> Panel {
        Panel {
            title: "title".into(),
            x_label: "x [m]".into(),
            y_label: "y [N]".into(),
            log_x,
            series,
        }
    }

    fn ramp() -> (Vec<f64>, Vec<f64>) {
        let x: Vec<f64> = (1..=100).map(f64::from).collect();
        let y = x.iter().map(|v| v.ln()).collect();
        (x, y)
    }

    /// The value of attribute `name` in an SVG element's text.
    fn attribute(element: &str, name: &str) -> Option<f64> {
        let start = element.find(&format!(" {name}=\""))? + name.len() + 3;
        let rest = &element[start..];
        rest[..rest.find('"')?].parse().ok()
    }

    /// The opening tag of every `<text>` element followed by its content.
    fn texts(svg: &str) -> Vec<(String, String)> {
        svg.split("<text")
            .skip(1)
            .map(|t| {
                let (tag, rest) = t.split_once('>').unwrap();
                let content = rest.split('<').next().unwrap().trim().to_string();
                (tag.to_string(), content)
            })
            .collect()
    }

    /// The x coordinates of each polyline drawn in `color`.
    fn polylines(svg: &str, color: &str) -> Vec<Vec<i32>> {
        svg.split("<polyline")
            .skip(1)
            .filter(|p| p.contains(&format!("stroke=\"{color}\"")))
            .map(|p| {
                let points = p.split("points=\"").nth(1).unwrap();
                let points = &points[..points.find('"').unwrap()];
                points
                    .split_whitespace()
                    .map(|xy| xy.split(',').next().unwrap().parse().unwrap())
                    .collect()
            })
            .collect()
    }

    #[test]
    fn renders_linear_and_log_panels() {
        let (x, y) = ramp();
        let panels = [
            panel(false, vec![Series::solid("ln x", x.clone(), y.clone())]),
            panel(true, vec![Series::dashed("ln x", x, y)]),
        ];
        let svg = render_svg(&panels, 600, 300).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("ln x") && svg.trim_end().ends_with("</svg>")
        );
    }

    #[test]
    fn the_png_has_its_signature_and_the_requested_size() {
        let (x, y) = ramp();
        let figure = render(&[panel(true, vec![Series::solid("a", x, y)])], 640, 360).unwrap();
        let png = &figure.png;
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        assert_eq!(&png[12..16], b"IHDR");
        let word = |at: usize| u32::from_be_bytes(png[at..at + 4].try_into().unwrap());
        assert_eq!((word(16), word(20)), (640, 360));
        assert!(figure.svg.contains("width=\"640\"") && figure.svg.contains("height=\"360\""));
    }

    #[test]
    fn the_legend_lies_right_of_the_chart_and_keeps_long_labels_whole() {
        let (x, y) = ramp();
        let long = "a rather long legend label that has to be wrapped onto several lines";
        let panels = [panel(
            false,
            vec![
                Series::solid("short", x.clone(), y.clone()),
                Series::dashed(long, x, y),
            ],
        )];
        let width = 800;
        let layout = legend_layout(&panels, width, 400).unwrap();
        let chart_right = layout.chart_width as f64;
        assert!(chart_right < f64::from(width) && chart_right >= f64::from(width / 2));
        let svg = render_svg(&panels, width, 400).unwrap();
        let mut legend_words = Vec::new();
        for (tag, content) in texts(&svg) {
            if content == "short" || long.contains(content.as_str()) && !content.is_empty() {
                let left = attribute(&tag, "x").unwrap();
                let right = left + f64::from(text_width(&content).unwrap());
                assert!(left > chart_right, "{content:?} at {left} over the chart");
                assert!(right < f64::from(width), "{content:?} cut at {right}");
                legend_words.push(content);
            }
        }
        // Every word of the long label is drawn, over more than one line.
        assert_eq!(legend_words.join(" "), format!("short {long}"));
        assert!(legend_words.len() > 2);
        // No curve reaches into the legend column.
        for line in polylines(&svg, "#000000")
            .iter()
            .chain(&polylines(&svg, "#0072B2"))
        {
            let outside = line.iter().all(|&x| f64::from(x) > chart_right);
            let inside = line.iter().all(|&x| f64::from(x) < chart_right);
            assert!(outside || inside, "a line crosses the legend's edge");
        }
    }

    #[test]
    fn a_legend_taller_than_its_panel_takes_more_columns() {
        let (x, y) = ramp();
        let series: Vec<Series> = (0..14)
            .map(|k| Series::solid(format!("case {k}"), x.clone(), y.clone()))
            .collect();
        let panels = [panel(false, series)];
        let layout = legend_layout(&panels, 900, 200).unwrap();
        let columns: std::collections::BTreeSet<i32> =
            layout.entries[0].iter().map(|e| e.at.0).collect();
        assert!(columns.len() > 1, "{columns:?}");
        let svg = render_svg(&panels, 900, 200).unwrap();
        for (tag, content) in texts(&svg) {
            if content.starts_with("case ") {
                let left = attribute(&tag, "x").unwrap();
                let y = attribute(&tag, "y").unwrap();
                assert!(left > f64::from(layout.chart_width), "{content}");
                assert!(left + f64::from(text_width(&content).unwrap()) < 900.0);
                assert!(
                    y + f64::from(LEGEND_LINE) < 200.0,
                    "{content} below the panel"
                );
            }
        }
    }

    /// The pieces of the legend sample of the only series, in black.
    fn legend_sample(series: Series) -> Vec<Vec<i32>> {
        let panels = [panel(false, vec![series])];
        let chart_right = legend_layout(&panels, 600, 300).unwrap().chart_width as i32;
        let svg = render_svg(&panels, 600, 300).unwrap();
        polylines(&svg, "#000000")
            .into_iter()
            .filter(|line| line.iter().all(|&x| x > chart_right))
            .collect()
    }

    #[test]
    fn a_dashed_series_has_a_dashed_legend_sample() {
        let (x, y) = ramp();
        let dashed = legend_sample(Series::dashed("d", x.clone(), y.clone()));
        assert!(dashed.len() >= 3, "{dashed:?}");
        let solid = legend_sample(Series::solid("s", x, y));
        assert_eq!(solid.len(), 1, "{solid:?}");
    }

    #[test]
    fn twelve_series_all_look_different() {
        for stroke in [Stroke::Solid, Stroke::Dashed, Stroke::Points] {
            let looks: Vec<_> = (0..12)
                .map(|i| {
                    let l = Look::of(i, stroke, 100);
                    (l.color, l.dashes, l.marker)
                })
                .collect();
            for (i, a) in looks.iter().enumerate() {
                assert!(!looks[i + 1..].contains(a), "{stroke:?} {i}");
            }
        }
        assert_ne!(Look::of(8, Stroke::Solid, 100).dashes, Some(&[][..]));
    }

    #[test]
    fn short_series_get_markers() {
        assert_eq!(Look::of(0, Stroke::Solid, 1).marker, Some(Marker::Circle));
        assert_eq!(Look::of(0, Stroke::Solid, 3).marker, Some(Marker::Circle));
        assert_eq!(Look::of(0, Stroke::Solid, 4).marker, None);
        let one = [panel(
            false,
            vec![Series::solid("one speed", vec![80.0], vec![1.7])],
        )];
        let svg = render_svg(&one, 600, 300).unwrap();
        // One marker on the chart, one in the legend.
        assert_eq!(svg.matches("<circle").count(), 2, "{svg}");
    }

    #[test]
    fn log_ticks_read_as_plain_numbers() {
        assert_eq!(format_log_tick(10.0), "10");
        assert_eq!(format_log_tick(100.0), "100");
        assert_eq!(format_log_tick(1000.0), "1000");
        assert_eq!(format_log_tick(20_000.0), "20000");
        assert_eq!(format_log_tick(1e6), "1e6");
        assert_eq!(format_log_tick(0.1), "0.1");
        assert_eq!(format_log_tick(0.05), "0.05");
        assert_eq!(format_log_tick(1.0), "1");
    }

    #[test]
    fn linear_ticks_take_their_decimals_from_the_spacing() {
        assert_eq!(format_tick(0.0, 1.0), "0");
        assert_eq!(format_tick(8.0, 2.0), "8");
        assert_eq!(format_tick(-160.0, 20.0), "-160");
        assert_eq!(format_tick(0.5, 0.5), "0.5");
        assert_eq!(format_tick(1.0, 0.5), "1.0");
        assert_eq!(format_tick(0.75, 0.25), "0.75");
        assert_eq!(format_tick(0.002, 0.001), "0.002");
        assert_eq!(format_tick(-0.0, 0.1), "0.0");
        assert_eq!(format_tick(-1e-12, 0.1), "0.0");
        assert_eq!(format_tick(-1e-12, 1.0), "0");
    }

    #[test]
    fn an_integer_axis_has_integer_ticks() {
        let step = tick_step(-0.4, 8.4);
        assert_eq!(step, 1.0);
        let labels: Vec<String> = RangedCoordf64::from(-0.4..8.4)
            .key_points(TICKS)
            .into_iter()
            .map(|v| format_tick(v, step))
            .collect();
        assert_eq!(labels, ["0", "1", "2", "3", "4", "5", "6", "7", "8"]);
    }

    #[test]
    fn dashes_run_on_across_vertices() {
        let points: Vec<BackendCoord> = (0..=20).map(|i| (i, 0)).collect();
        let pieces = dash_pieces(&points, &[4, 2]);
        let starts: Vec<i32> = pieces.iter().map(|p| p[0].0).collect();
        assert_eq!(starts, [0, 6, 12, 18]);
        assert_eq!(pieces[0].last(), Some(&(4, 0)));
    }
}
