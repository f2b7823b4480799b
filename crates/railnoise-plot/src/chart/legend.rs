//! The legend: a column right of the charts, sized from its labels, never over the data.

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::*;

/// Legend text size [px].
pub(super) const LEGEND_FONT: u32 = 13;
/// Height of one legend text line [px].
pub(super) const LEGEND_LINE: i32 = 17;
/// Length of a legend's line sample [px].
pub(super) const SAMPLE: i32 = 32;
/// Space between sample and text, and around the legend's contents [px].
pub(super) const GAP: i32 = 8;
/// Distance from the panel's top to the legend's, level with the plotting area [px].
pub(super) const LEGEND_TOP: i32 = 44;

/// One legend entry: its series' look, its label wrapped into lines, and where it goes.
#[derive(Debug, Clone)]
pub(super) struct Entry {
    pub(super) look: Look,
    pub(super) lines: Vec<String>,
    /// Offset of its top-left corner from the legend frame's [px].
    pub(super) at: (i32, i32),
}

/// Where the legend goes: charts take `chart_width` pixels on the left, legends the rest.
#[derive(Debug, Clone)]
pub(super) struct LegendLayout {
    pub(super) chart_width: u32,
    /// Per panel.
    pub(super) entries: Vec<Vec<Entry>>,
}

pub(super) fn labels(panel: &Panel) -> Vec<&str> {
    panel.series.iter().map(|s| s.label.as_str()).collect()
}

pub(super) fn text_width(text: &str) -> Result<u32> {
    register_font();
    let font = ("sans-serif", LEGEND_FONT).into_font();
    Ok(font.box_size(text).map_err(plot_error)?.0)
}

/// Splits a label at spaces into lines at most `limit` pixels wide; a word wider than the limit
/// keeps a line of its own, so no label is ever cut.
pub(super) fn wrap(label: &str, limit: u32) -> Result<Vec<String>> {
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
pub(super) fn legend_entries(panels: &[Panel], limit: u32) -> Result<(Vec<Vec<Entry>>, u32)> {
    let mut entries = Vec::new();
    let mut widest = 0;
    for panel in panels {
        let mut panel_entries = Vec::new();
        for (i, series) in panel.series.iter().enumerate() {
            let look = Look::of(
                series.colour.unwrap_or(i),
                series.stroke,
                finite_points(panel, series).len(),
            );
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
pub(super) fn place(entries: &mut [Entry], column_width: i32, height: i32) -> usize {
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
pub(super) fn legend_layout(
    panels: &[Panel],
    width: u32,
    panel_height: u32,
) -> Result<LegendLayout> {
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
pub(super) fn frame_right(entries: &[Entry]) -> Result<i32> {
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
pub(super) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
) -> Result<()> {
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
pub(super) fn draw_sample<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    look: Look,
    (x, y): (i32, i32),
) -> Result<()> {
    if look.filled {
        let half = LEGEND_LINE / 2 - 2;
        area.draw(&Rectangle::new(
            [(x, y - half), (x + SAMPLE, y + half)],
            look.fill(),
        ))
        .map_err(plot_error)?;
    }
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
