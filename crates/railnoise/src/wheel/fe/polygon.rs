//! A wheel cross-section as a polygon in the (r, z) half-plane.
//!
//! r is the radius from the axle centre line, z the axial position; both in metres. The solid
//! of revolution of the polygon about the axle is the wheel.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// A cross-section outline with the nominal contact point on it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionPolygon {
    /// Vertices (r, z) \[m\] in order around the outline, either sense, the first not repeated
    /// at the end. All at r > 0: a wheel has a bore.
    pub vertices: Vec<[f64; 2]>,
    /// Nominal wheel/rail contact point (r, z) \[m\]; must lie on the outline.
    pub contact_point: [f64; 2],
}

/// Signed area of a closed polygon (positive when anticlockwise in the (r, z) plane).
pub(crate) fn signed_area(vertices: &[[f64; 2]]) -> f64 {
    edges(vertices)
        .map(|(p, q)| p[0] * q[1] - q[0] * p[1])
        .sum::<f64>()
        / 2.0
}

/// Edges (vᵢ, vᵢ₊₁) of a closed polygon.
pub(crate) fn edges(vertices: &[[f64; 2]]) -> impl Iterator<Item = ([f64; 2], [f64; 2])> + '_ {
    let n = vertices.len();
    (0..n).map(move |i| (vertices[i], vertices[(i + 1) % n]))
}

/// Lower and upper corners (r, z) of the smallest box around the points.
pub(crate) fn bounding_box(points: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in points {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

/// Distance from `p` to the segment `a`–`b`, and the parameter of the closest point.
pub(crate) fn distance_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> (f64, f64) {
    let d = [b[0] - a[0], b[1] - a[1]];
    let length2 = d[0] * d[0] + d[1] * d[1];
    let t = (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / length2).clamp(0.0, 1.0);
    let closest = [a[0] + t * d[0], a[1] + t * d[1]];
    ((p[0] - closest[0]).hypot(p[1] - closest[1]), t)
}

/// Whether `p` is strictly inside the closed polygon (even-odd rule).
pub(crate) fn contains(vertices: &[[f64; 2]], p: [f64; 2]) -> bool {
    edges(vertices).fold(false, |inside, (a, b)| {
        let crosses = (a[1] > p[1]) != (b[1] > p[1]);
        if crosses && p[0] < a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]) {
            !inside
        } else {
            inside
        }
    })
}

fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// A point shared by the closed segments p–q and r–s, if any (within `tol` [m]).
fn segments_meet(p: [f64; 2], q: [f64; 2], r: [f64; 2], s: [f64; 2], tol: f64) -> Option<[f64; 2]> {
    let d1 = cross(r, s, p);
    let d2 = cross(r, s, q);
    let d3 = cross(p, q, r);
    let d4 = cross(p, q, s);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        let t = d1 / (d1 - d2);
        return Some([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
    }
    // Touching or overlapping: an end point of one segment lies on the other.
    [(p, r, s), (q, r, s), (r, p, q), (s, p, q)]
        .into_iter()
        .find(|&(x, a, b)| distance_to_segment(x, a, b).0 <= tol)
        .map(|(x, _, _)| x)
}

impl SectionPolygon {
    /// Checks that the outline is a simple polygon of positive area at r > 0 with the contact
    /// point on it.
    ///
    /// # Errors
    /// [`Error::DegenerateSection`] for fewer than three vertices, non-finite coordinates,
    /// r ≤ 0, a zero-length edge, zero area or a contact point off the outline;
    /// [`Error::SelfIntersectingSection`] when two edges cross or touch.
    pub fn validate(&self) -> Result<()> {
        let v = &self.vertices;
        let degenerate = |reason: String| Err(Error::DegenerateSection { reason });
        if v.len() < 3 {
            return degenerate(format!(
                "the outline has {} vertices; a polygon needs at least 3",
                v.len()
            ));
        }
        if let Some(i) = v
            .iter()
            .position(|p| !(p[0].is_finite() && p[1].is_finite()))
        {
            return degenerate(format!("vertex {i} is not finite: {:?} m", v[i]));
        }
        if let Some(i) = v.iter().position(|p| p[0] <= 0.0) {
            return degenerate(format!(
                "vertex {i} is at r = {} mm; the section must lie at r > 0 (the wheel has a bore)",
                v[i][0] * 1e3
            ));
        }
        let tol = 1e-9 * self.size();
        if let Some((i, _)) = edges(v)
            .enumerate()
            .find(|(_, (p, q))| (q[0] - p[0]).hypot(q[1] - p[1]) <= tol)
        {
            return degenerate(format!("edge {i} (vertex {i} to the next) has zero length"));
        }
        self.check_simple(tol)?;
        let area = signed_area(v).abs();
        if area <= tol * self.size() {
            return degenerate(format!("the outline encloses no area ({area:e} m²)"));
        }
        let (distance, _) = self.nearest_edge(self.contact_point);
        if distance > 1e-6 * self.size() {
            return degenerate(format!(
                "contact point (r, z) = ({:.3}, {:.3}) mm is {:.3} mm from the outline; it must \
                 lie on it",
                self.contact_point[0] * 1e3,
                self.contact_point[1] * 1e3,
                distance * 1e3
            ));
        }
        Ok(())
    }

    /// Rejects crossing or touching edges. Adjacent edges share a vertex; they may only meet
    /// there, so an adjacent edge folding back onto its neighbour is caught too.
    fn check_simple(&self, tol: f64) -> Result<()> {
        let v = &self.vertices;
        let n = v.len();
        for i in 0..n {
            for j in i + 1..n {
                let (p, q) = (v[i], v[(i + 1) % n]);
                let (r, s) = (v[j], v[(j + 1) % n]);
                let adjacent = j == i + 1 || (i == 0 && j == n - 1);
                let meet = if adjacent {
                    // Shared vertex excluded: test whether the far end of either edge lies on
                    // the other (a fold-back).
                    let (shared_far_a, shared_far_b, a0, a1, b0, b1) = if j == i + 1 {
                        (p, s, r, s, p, q)
                    } else {
                        (q, r, r, s, p, q)
                    };
                    [(shared_far_a, a0, a1), (shared_far_b, b0, b1)]
                        .into_iter()
                        .find(|&(x, a, b)| distance_to_segment(x, a, b).0 <= tol)
                        .map(|(x, _, _)| x)
                } else {
                    segments_meet(p, q, r, s, tol)
                };
                if let Some(point) = meet {
                    return Err(Error::SelfIntersectingSection {
                        first_edge: i,
                        second_edge: j,
                        r_mm: point[0] * 1e3,
                        z_mm: point[1] * 1e3,
                    });
                }
            }
        }
        Ok(())
    }

    /// Largest extent of the outline in r or z \[m\]; the length scale for tolerances.
    pub fn size(&self) -> f64 {
        let (lo, hi) = bounding_box(&self.vertices);
        (hi[0] - lo[0]).max(hi[1] - lo[1])
    }

    /// Distance from `p` to the outline and the index of the nearest edge.
    pub(crate) fn nearest_edge(&self, p: [f64; 2]) -> (f64, usize) {
        edges(&self.vertices)
            .enumerate()
            .map(|(i, (a, b))| (distance_to_segment(p, a, b).0, i))
            .fold(
                (f64::INFINITY, 0),
                |best, x| if x.0 < best.0 { x } else { best },
            )
    }

    /// Area of the cross-section \[m²\].
    pub fn area(&self) -> f64 {
        signed_area(&self.vertices).abs()
    }

    /// Volume of the solid of revolution, 2π ∫ r dA (Pappus) \[m³\].
    pub fn volume(&self) -> f64 {
        let first_moment: f64 = edges(&self.vertices)
            .map(|(p, q)| (p[0] + q[0]) * (p[0] * q[1] - q[0] * p[1]))
            .sum::<f64>()
            / 6.0;
        2.0 * PI * first_moment.abs()
    }

    /// The vertices in anticlockwise order with the contact point inserted as a vertex (unless
    /// it already is one), and the index of the contact vertex. Call after [`Self::validate`].
    pub(crate) fn anticlockwise_with_contact(&self) -> (Vec<[f64; 2]>, usize) {
        let mut v = self.vertices.clone();
        if signed_area(&v) < 0.0 {
            v.reverse();
        }
        let c = self.contact_point;
        let tol = 1e-6 * self.size();
        if let Some(i) = v
            .iter()
            .position(|p| (p[0] - c[0]).hypot(p[1] - c[1]) <= tol)
        {
            return (v, i);
        }
        let probe = SectionPolygon {
            vertices: v.clone(),
            contact_point: c,
        };
        let (_, edge) = probe.nearest_edge(c);
        v.insert(edge + 1, c);
        (v, edge + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> SectionPolygon {
        SectionPolygon {
            vertices: vec![[0.1, 0.0], [0.2, 0.0], [0.2, 0.1], [0.1, 0.1]],
            contact_point: [0.2, 0.05],
        }
    }

    #[test]
    fn square_is_valid_with_exact_area_and_volume() {
        let s = square();
        s.validate().unwrap();
        assert!((s.area() - 0.01).abs() < 1e-15);
        // Ring of mean radius 0.15 m: V = 2π · 0.15 · 0.01.
        assert!((s.volume() - 2.0 * PI * 0.15 * 0.01).abs() < 1e-15);
        let (v, c) = s.anticlockwise_with_contact();
        assert_eq!(v.len(), 5);
        assert_eq!(v[c], [0.2, 0.05]);
    }

    #[test]
    fn clockwise_input_is_reoriented() {
        let mut s = square();
        s.vertices.reverse();
        s.validate().unwrap();
        let (v, _) = s.anticlockwise_with_contact();
        assert!(signed_area(&v) > 0.0);
    }

    #[test]
    fn bow_tie_is_self_intersecting() {
        let s = SectionPolygon {
            vertices: vec![[0.1, 0.0], [0.2, 0.1], [0.2, 0.0], [0.1, 0.1]],
            contact_point: [0.2, 0.05],
        };
        match s.validate() {
            Err(Error::SelfIntersectingSection {
                first_edge,
                second_edge,
                r_mm,
                z_mm,
            }) => {
                assert_eq!((first_edge, second_edge), (0, 2));
                assert!((r_mm - 150.0).abs() < 1e-9 && (z_mm - 50.0).abs() < 1e-9);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn degenerate_outlines_are_rejected() {
        let mut s = square();
        s.vertices.truncate(2);
        assert!(matches!(s.validate(), Err(Error::DegenerateSection { .. })));
        let mut s = square();
        s.vertices.insert(1, [0.1, 0.0]);
        assert!(matches!(s.validate(), Err(Error::DegenerateSection { .. })));
        let mut s = square();
        s.vertices[0][0] = 0.0;
        assert!(matches!(s.validate(), Err(Error::DegenerateSection { .. })));
        let mut s = square();
        s.contact_point = [0.25, 0.05];
        let err = s.validate().unwrap_err().to_string();
        assert!(err.contains("50.000 mm from the outline"), "{err}");
        // A spike folding back along its own edge.
        let s = SectionPolygon {
            vertices: vec![[0.1, 0.0], [0.2, 0.0], [0.15, 0.0], [0.15, 0.1]],
            contact_point: [0.15, 0.1],
        };
        assert!(matches!(
            s.validate(),
            Err(Error::SelfIntersectingSection { .. })
        ));
        // All vertices on one line.
        let s = SectionPolygon {
            vertices: vec![[0.1, 0.0], [0.2, 0.0], [0.3, 0.0]],
            contact_point: [0.2, 0.0],
        };
        assert!(s.validate().is_err());
    }

    #[test]
    fn point_in_polygon() {
        let s = square();
        assert!(contains(&s.vertices, [0.15, 0.05]));
        assert!(!contains(&s.vertices, [0.25, 0.05]));
    }
}
