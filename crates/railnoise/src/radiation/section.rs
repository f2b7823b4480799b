//! The cross-section of a long body (a rail) as a closed polygon.

use super::boundary::{arc_lengths, check_edges, twice_signed_area, Element};
use crate::error::{Error, Result};

/// A closed polygonal cross-section in the (y, z) plane, y lateral and z vertical \[m\],
/// stored counter-clockwise (the first vertex is not repeated at the end).
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    vertices: Vec<[f64; 2]>,
    perimeter: f64,
    area: f64,
}

impl Section {
    /// The section bounded by `outline`, vertices in order (either sense; a repeated first
    /// vertex at the end is dropped).
    ///
    /// # Errors
    /// [`Error::RadiatingBoundary`] for fewer than three vertices, a non-finite vertex, a
    /// zero-length edge or a zero area.
    pub fn new(outline: &[[f64; 2]]) -> Result<Section> {
        let mut vertices = outline.to_vec();
        if vertices.len() > 1 && vertices.first() == vertices.last() {
            vertices.pop();
        }
        if vertices.len() < 3 {
            return Err(Error::RadiatingBoundary {
                reason: format!(
                    "a section needs at least 3 vertices, got {}",
                    vertices.len()
                ),
            });
        }
        check_edges(&vertices, true, "section")?;
        let twice_area = twice_signed_area(&vertices);
        if twice_area == 0.0 || !twice_area.is_finite() {
            return Err(Error::RadiatingBoundary {
                reason: "the section encloses no area".into(),
            });
        }
        if twice_area < 0.0 {
            vertices.reverse();
        }
        let perimeter = *arc_lengths(&vertices, true).last().expect("edges");
        Ok(Section {
            vertices,
            perimeter,
            area: 0.5 * twice_area.abs(),
        })
    }

    /// The vertices, counter-clockwise \[m\].
    pub fn vertices(&self) -> &[[f64; 2]] {
        &self.vertices
    }

    /// The perimeter P of the polygon \[m\].
    pub fn perimeter(&self) -> f64 {
        self.perimeter
    }

    /// The area enclosed \[m²\].
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The lowest z of the section \[m\].
    pub fn lowest(&self) -> f64 {
        self.vertices
            .iter()
            .map(|v| v[1])
            .fold(f64::INFINITY, f64::min)
    }

    /// The high-frequency limit of the rigid-body efficiency for motion along the unit vector
    /// `direction`: ∫(n·e)² ds / P, where every surface point radiates a plane wave of its own
    /// normal velocity (σ referred to P and the rigid-body velocity, as in [`super::PlaneField`]).
    pub fn plane_wave_limit(&self, direction: [f64; 2]) -> f64 {
        let n = self.vertices.len();
        let sum: f64 = (0..n)
            .map(|i| {
                let e = Element {
                    start: self.vertices[i],
                    end: self.vertices[(i + 1) % n],
                    arc_length: 0.0,
                };
                let normal = e.normal();
                (normal[0] * direction[0] + normal[1] * direction[1]).powi(2) * e.length()
            })
            .sum();
        sum / self.perimeter
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_clockwise_square_is_turned_round_and_measured() {
        let section =
            Section::new(&[[0.0, 0.0], [0.0, 2.0], [1.0, 2.0], [1.0, 0.0], [0.0, 0.0]]).unwrap();
        assert_eq!(section.vertices().len(), 4);
        assert_eq!(section.perimeter(), 6.0);
        assert_eq!(section.area(), 2.0);
        // Two of the six metres face up or down: (n·e_z)² integrates to 2.
        assert!((section.plane_wave_limit([0.0, 1.0]) - 2.0 / 6.0).abs() < 1e-15);
    }

    #[test]
    fn degenerate_outlines_are_refused() {
        assert!(Section::new(&[[0.0, 0.0], [1.0, 0.0]]).is_err());
        assert!(Section::new(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]).is_err());
        assert!(Section::new(&[[0.0, 0.0], [0.0, 0.0], [1.0, 1.0]]).is_err());
    }
}
