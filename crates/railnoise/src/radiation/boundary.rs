//! Straight boundary elements on a polyline, and the interior points of the CHIEF rows.
//!
//! Both boundary-element models (the 2D section and the meridian of a body of revolution) mesh
//! a polyline the same way: vertices where the outline turns sharply are kept, and between
//! them nodes are laid on the polyline at equal arc length, no further apart than the element
//! size asked for. Points are `[y, z]` for a section and `[r, z]` for a meridian; the polygon
//! (the meridian closed along the axis) is counter-clockwise, so the outward normal of an
//! element is its tangent turned clockwise.

use crate::error::{Allowed, Error, Result};
use crate::units::Unit;

/// A vertex is kept as an element end when the outline turns by more than this there [rad]:
/// a corner of the body, which equal-arc-length nodes would cut.
const CORNER_TURN: f64 = 0.35;

/// A straight element of a boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Element {
    /// First end, `[y, z]` or `[r, z]` \[m\].
    pub start: [f64; 2],
    /// Second end \[m\].
    pub end: [f64; 2],
    /// Arc length along the input outline, from its first vertex, of the element's midpoint
    /// \[m\]: where values given at the outline's vertices are interpolated.
    pub arc_length: f64,
}

impl Element {
    /// Length of the element \[m\].
    pub fn length(&self) -> f64 {
        (self.end[0] - self.start[0]).hypot(self.end[1] - self.start[1])
    }

    /// Midpoint, the collocation point \[m\].
    pub fn midpoint(&self) -> [f64; 2] {
        [
            0.5 * (self.start[0] + self.end[0]),
            0.5 * (self.start[1] + self.end[1]),
        ]
    }

    /// Unit outward normal (into the fluid).
    pub fn normal(&self) -> [f64; 2] {
        let l = self.length();
        [
            (self.end[1] - self.start[1]) / l,
            -(self.end[0] - self.start[0]) / l,
        ]
    }

    /// The point at `t` ∈ [0, 1] from `start` to `end` [m].
    pub(crate) fn at(&self, t: f64) -> [f64; 2] {
        [
            self.start[0] + t * (self.end[0] - self.start[0]),
            self.start[1] + t * (self.end[1] - self.start[1]),
        ]
    }

    /// Distance from `point` to the nearest point of the element [m].
    pub(crate) fn distance_to(&self, point: [f64; 2]) -> f64 {
        distance_to_segment(point, self.start, self.end)
    }
}

/// The element size [m] for `elements_per_wavelength` at wavenumber `k` [rad/m], and at
/// least `min_elements` on a boundary of `length` [m].
///
/// # Errors
/// [`Error::OutOfRange`] for fewer than 3 elements per wavelength (or NaN);
/// [`Error::RadiatingBoundary`] for more than [`MAX_ELEMENTS`] elements.
pub(crate) fn element_size(
    k: f64,
    elements_per_wavelength: f64,
    length: f64,
    min_elements: usize,
) -> Result<f64> {
    if elements_per_wavelength.is_nan() || elements_per_wavelength < 3.0 {
        return Err(Error::OutOfRange {
            parameter: "elements_per_wavelength".into(),
            value: elements_per_wavelength,
            unit: Unit::NONE,
            allowed: Allowed::Limit {
                relation: ">=",
                name: "3".into(),
                limit: 3.0,
            },
        });
    }
    let size = (std::f64::consts::TAU / k / elements_per_wavelength)
        .min(length / min_elements.max(3) as f64);
    let count = length / size;
    if count > MAX_ELEMENTS as f64 {
        return Err(Error::RadiatingBoundary {
            reason: format!(
                "{count:.0} elements of {:.3} mm on a boundary of {length:.3} m \
                 (elements_per_wavelength = {elements_per_wavelength} at a wavelength of \
                 {:.1} mm) are more than the {MAX_ELEMENTS} the dense solver takes; lower \
                 elements_per_wavelength",
                size * 1e3,
                std::f64::consts::TAU / k * 1e3,
            ),
        });
    }
    Ok(size)
}

/// Most boundary elements of one mesh: dense complex matrices of 2500² take 100 MB each (a
/// wheel factors two per circumferential order), and their factorisation about a minute. The
/// defaults use at most 530 (the wheel at 10 kHz).
pub const MAX_ELEMENTS: usize = 2500;

/// Distance from `p` to the segment a–b [m].
pub(crate) fn distance_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let t = (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
    (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
}

/// Twice the signed area of the closed polygon (positive when counter-clockwise) [m²].
pub(crate) fn twice_signed_area(points: &[[f64; 2]]) -> f64 {
    let n = points.len();
    (0..n)
        .map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum()
}

/// Checks that consecutive vertices are distinct (the last and first too when `closed`).
pub(crate) fn check_edges(points: &[[f64; 2]], closed: bool, what: &str) -> Result<()> {
    let n = points.len();
    let edges = if closed { n } else { n - 1 };
    for i in 0..edges {
        let (a, b) = (points[i], points[(i + 1) % n]);
        if !(a[0].is_finite() && a[1].is_finite()) {
            return Err(Error::RadiatingBoundary {
                reason: format!("{what}: vertex {i} is not finite"),
            });
        }
        if (b[0] - a[0]).hypot(b[1] - a[1]) == 0.0 {
            return Err(Error::RadiatingBoundary {
                reason: format!(
                    "{what}: edge {i} from ({}, {}) m has zero length",
                    a[0], a[1]
                ),
            });
        }
    }
    Ok(())
}

/// Cumulative arc length at each vertex of the polyline (closed: one more entry, the
/// perimeter, for the return to the first vertex) [m].
pub(crate) fn arc_lengths(points: &[[f64; 2]], closed: bool) -> Vec<f64> {
    let n = points.len();
    let edges = if closed { n } else { n - 1 };
    let mut s = Vec::with_capacity(edges + 1);
    s.push(0.0);
    for i in 0..edges {
        let (a, b) = (points[i], points[(i + 1) % n]);
        s.push(s[i] + (b[0] - a[0]).hypot(b[1] - a[1]));
    }
    s
}

/// Linear interpolation of per-vertex `values` at arc length `s` along the polyline.
pub(crate) fn interpolate<T>(values: &[T], arc: &[f64], s: f64) -> T
where
    T: Copy + std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T>,
{
    let n = values.len();
    let i = arc.partition_point(|&a| a <= s).clamp(1, arc.len() - 1) - 1;
    let t = ((s - arc[i]) / (arc[i + 1] - arc[i])).clamp(0.0, 1.0);
    values[i] * (1.0 - t) + values[(i + 1) % n] * t
}

/// Elements no longer than `max_length` on the polyline `points` (closed: back to the first
/// vertex), keeping its corners (and both ends when open). `graded` halves the element at
/// each end of a span between corners twice (h/4, h/4, h/2): the pressure is singular at a
/// corner, and a uniform mesh converges only to first order there (docs/radiation.md, the
/// wheel).
pub(crate) fn mesh(
    points: &[[f64; 2]],
    closed: bool,
    max_length: f64,
    graded: bool,
) -> Vec<Element> {
    let arc = arc_lengths(points, closed);
    let n = points.len();
    let mut breaks: Vec<usize> = (0..n).filter(|&i| is_corner(points, closed, i)).collect();
    if !closed {
        breaks = std::iter::once(0)
            .chain(breaks)
            .chain(std::iter::once(n - 1))
            .collect();
        breaks.dedup();
    } else if breaks.is_empty() {
        breaks.push(0);
    }
    let total = *arc.last().expect("at least one edge");
    let spans = if closed {
        breaks.len()
    } else {
        breaks.len() - 1
    };
    let mut elements = Vec::new();
    for b in 0..spans {
        let s0 = arc[breaks[b]];
        let s1 = if b + 1 < breaks.len() {
            arc[breaks[b + 1]]
        } else {
            total + arc[breaks[0]]
        };
        let count = ((s1 - s0) / max_length).ceil().max(1.0) as usize;
        // Arc lengths past the end wrap round a closed outline (they never do on an open one).
        let point_at =
            |s: f64| point_on(points, &arc, closed, if s > total { s - total } else { s });
        let mut cuts: Vec<f64> = (0..=count)
            .map(|j| s0 + (s1 - s0) * j as f64 / count as f64)
            .collect();
        if graded && count >= 2 {
            let h = (s1 - s0) / count as f64;
            cuts.splice(0..1, [s0, s0 + 0.25 * h, s0 + 0.5 * h]);
            cuts.splice(cuts.len() - 1.., [s1 - 0.5 * h, s1 - 0.25 * h, s1]);
        }
        for w in cuts.windows(2) {
            let (a, b) = (w[0], w[1]);
            let mid = 0.5 * (a + b);
            elements.push(Element {
                start: point_at(a),
                end: point_at(b),
                arc_length: if mid > total { mid - total } else { mid },
            });
        }
    }
    elements
}

/// Whether the outline turns by more than [`CORNER_TURN`] at vertex `i`.
fn is_corner(points: &[[f64; 2]], closed: bool, i: usize) -> bool {
    let n = points.len();
    if !closed && (i == 0 || i == n - 1) {
        return false;
    }
    let (a, b, c) = (points[(i + n - 1) % n], points[i], points[(i + 1) % n]);
    let (u, v) = ([b[0] - a[0], b[1] - a[1]], [c[0] - b[0], c[1] - b[1]]);
    let turn = (u[0] * v[1] - u[1] * v[0]).atan2(u[0] * v[0] + u[1] * v[1]);
    turn.abs() > CORNER_TURN
}

/// The point at arc length `s` on the polyline.
fn point_on(points: &[[f64; 2]], arc: &[f64], closed: bool, s: f64) -> [f64; 2] {
    let n = points.len();
    let edges = if closed { n } else { n - 1 };
    let i = (arc.partition_point(|&a| a <= s).max(1) - 1).min(edges - 1);
    let t = ((s - arc[i]) / (arc[i + 1] - arc[i])).clamp(0.0, 1.0);
    let (a, b) = (points[i], points[(i + 1) % n]);
    [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
}

/// Whether `p` lies inside the closed polygon (even–odd rule).
pub(crate) fn inside(polygon: &[[f64; 2]], p: [f64; 2]) -> bool {
    let n = polygon.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (polygon[i], polygon[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if x > p[0] {
                inside = !inside;
            }
        }
    }
    inside
}

/// `count` points inside the closed `polygon`, well away from `boundary` and spread over the
/// interior, with a first coordinate of at least `min_first` (for a meridian: off the axis,
/// where every circumferential order but 0 vanishes). Chosen from a Halton sequence over the
/// bounding box: those at least 15 % of the deepest candidate's depth from the boundary, then
/// the farthest from those already taken, one at a time. Deterministic.
pub(crate) fn interior_points(
    polygon: &[[f64; 2]],
    boundary: &[Element],
    count: usize,
    min_first: f64,
) -> Vec<[f64; 2]> {
    let (mut low, mut high) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in polygon {
        for d in 0..2 {
            low[d] = low[d].min(p[d]);
            high[d] = high[d].max(p[d]);
        }
    }
    let candidates: Vec<([f64; 2], f64)> = (1..=4000)
        .map(|i| {
            [
                low[0] + halton(i, 2) * (high[0] - low[0]),
                low[1] + halton(i, 3) * (high[1] - low[1]),
            ]
        })
        .filter(|&p| p[0] >= min_first && inside(polygon, p))
        .map(|p| {
            (
                p,
                boundary
                    .iter()
                    .map(|e| e.distance_to(p))
                    .fold(f64::INFINITY, f64::min),
            )
        })
        .collect();
    let deepest = candidates.iter().map(|c| c.1).fold(0.0, f64::max);
    let deep: Vec<[f64; 2]> = candidates
        .iter()
        .filter(|c| c.1 >= 0.15 * deepest)
        .map(|c| c.0)
        .collect();
    let mut chosen: Vec<[f64; 2]> = Vec::with_capacity(count);
    let mut nearest = vec![f64::INFINITY; deep.len()];
    while chosen.len() < count.min(deep.len()) {
        let next = (0..deep.len())
            .max_by(|&a, &b| nearest[a].total_cmp(&nearest[b]))
            .expect("candidates");
        let p = deep[next];
        chosen.push(p);
        for (q, d) in deep.iter().zip(nearest.iter_mut()) {
            *d = d.min((q[0] - p[0]).hypot(q[1] - p[1]));
        }
    }
    chosen
}

/// The i-th element of the van der Corput sequence in `base`.
fn halton(mut i: usize, base: usize) -> f64 {
    let (mut value, mut scale) = (0.0, 1.0);
    while i > 0 {
        scale /= base as f64;
        value += scale * (i % base) as f64;
        i /= base;
    }
    value
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Vec<[f64; 2]> {
        vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
    }

    #[test]
    fn a_square_keeps_its_corners_and_normals_point_out() {
        let elements = mesh(&square(), true, 0.3, false);
        // Four sides of length 1 in ceil(1/0.3) = 4 elements each.
        assert_eq!(elements.len(), 16);
        let perimeter: f64 = elements.iter().map(Element::length).sum();
        assert!((perimeter - 4.0).abs() < 1e-12);
        for e in &elements {
            let (m, n) = (e.midpoint(), e.normal());
            // Outward: a step along the normal leaves the square.
            assert!(!inside(&square(), [m[0] + 1e-3 * n[0], m[1] + 1e-3 * n[1]]));
        }
    }

    #[test]
    fn values_at_vertices_are_interpolated_by_arc_length() {
        let arc = arc_lengths(&square(), true);
        let values = [0.0, 1.0, 2.0, 3.0];
        assert_eq!(interpolate(&values, &arc, 0.5), 0.5);
        // The closing edge runs from the last vertex back to the first.
        assert_eq!(interpolate(&values, &arc, 3.5), 1.5);
    }

    #[test]
    fn interior_points_are_inside_and_apart() {
        let elements = mesh(&square(), true, 0.1, false);
        let points = interior_points(&square(), &elements, 8, 0.0);
        assert_eq!(points.len(), 8);
        for p in &points {
            assert!(inside(&square(), *p));
            assert!(elements.iter().all(|e| e.distance_to(*p) > 0.05));
        }
    }
}
