//! How a series looks: colour, dash pattern and marker, cycled so that many series stay apart.

use anyhow::Result;
use plotters::coord::CoordTranslate;
use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters_backend::{BackendCoord, DrawingErrorKind};

use super::*;

/// Colours distinguishable in print and by most colour-blind readers (Okabe–Ito).
pub(super) const PALETTE: [RGBColor; 8] = [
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
pub(super) const SOLID_CYCLE: [&[u32]; 4] = [&[], &[10, 4, 2, 4], &[2, 3], &[16, 4, 2, 4, 2, 4]];
/// The same for dashed series: their own patterns, dashed from the first pass on.
pub(super) const DASHED_CYCLE: [&[u32]; 4] = [&[8, 5], &[16, 6], &[8, 3, 2, 3, 2, 3], &[4, 4]];

/// Series with at most this many points get markers as well as their line.
pub(super) const FEW_POINTS: usize = 3;

/// Marker shapes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Marker {
    Circle,
    Square,
    Triangle,
    Cross,
}

pub(super) const MARKERS: [Marker; 4] = [
    Marker::Circle,
    Marker::Square,
    Marker::Triangle,
    Marker::Cross,
];

/// How a series and its legend sample look.
#[derive(Debug, Clone, Copy)]
pub(super) struct Look {
    pub(super) color: RGBColor,
    /// `None` for markers alone.
    pub(super) dashes: Option<&'static [u32]>,
    pub(super) marker: Option<Marker>,
    /// Whether the series fills the area below it ([`Stroke::Stacked`]).
    pub(super) filled: bool,
}

impl Look {
    pub(super) fn of(index: usize, stroke: Stroke, points: usize) -> Look {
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
                filled: false,
            },
            Stroke::Dashed => Look {
                color,
                dashes: Some(DASHED_CYCLE[pass % DASHED_CYCLE.len()]),
                marker: few,
                filled: false,
            },
            Stroke::Points => Look {
                color,
                dashes: None,
                marker: Some(shape),
                filled: false,
            },
            Stroke::Stacked => Look {
                color,
                dashes: Some(&[]),
                marker: None,
                filled: true,
            },
        }
    }

    /// The fill of a stacked series' area: its colour, light enough for the lines to show.
    pub(super) fn fill(&self) -> ShapeStyle {
        ShapeStyle::from(&self.color.mix(0.35)).filled()
    }

    pub(super) fn style(&self) -> ShapeStyle {
        ShapeStyle::from(&self.color).stroke_width(2)
    }
}

/// A polyline drawn with a dash pattern measured in pixels along the line.
pub(super) struct PatternPath<C> {
    pub(super) points: Vec<C>,
    pub(super) dashes: &'static [u32],
    pub(super) style: ShapeStyle,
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
pub(super) fn dash_pieces(points: &[BackendCoord], dashes: &[u32]) -> Vec<Vec<BackendCoord>> {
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
pub(super) fn split_at_turns(points: &[BackendCoord]) -> Vec<&[BackendCoord]> {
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
pub(super) fn draw_marker<DB, CT>(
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
