//! A mesh of nine-node quadrilaterals over a wheel cross-section.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::wheel::fe::element::{self, NODES};

/// Nine-node quadrilaterals in the (r, z) plane with the nodes the wheel model needs.
///
/// Element node order: corners anticlockwise, then the mid-side nodes (the first between
/// corners 0 and 1), then the centre.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mesh {
    /// Node coordinates (r, z) \[m\].
    pub nodes: Vec<[f64; 2]>,
    /// Node indices of each element.
    pub elements: Vec<[usize; NODES]>,
    /// The node at the nominal wheel/rail contact point.
    pub contact_node: usize,
    /// Nodes on the bore, where the wheel sits on the axle (the smallest radius).
    pub bore_nodes: Vec<usize>,
    /// Nodes on the outline of the section, in order around it starting at the contact node;
    /// the wheel surface for sound radiation.
    pub surface_nodes: Vec<usize>,
}

impl Mesh {
    /// Node coordinates of element `element`.
    ///
    /// # Panics
    /// If `element` or one of its node indices is out of range (validate first).
    pub fn element_coordinates(&self, element: usize) -> [[f64; 2]; NODES] {
        self.elements[element].map(|n| self.nodes[n])
    }

    /// Checks indices, coordinates and the Jacobian of every element.
    ///
    /// # Errors
    /// [`Error::Inconsistent`] for an index out of range or an empty mesh,
    /// [`Error::DegenerateSection`] for a node at r ≤ 0 or not finite,
    /// [`Error::NonPositiveJacobian`] for an inverted or degenerate element.
    pub fn validate(&self) -> Result<()> {
        let n = self.nodes.len();
        let bad_index = |what: &str, index: usize| Error::Inconsistent {
            message: format!("mesh: {what} refers to node {index}, but there are {n} nodes"),
        };
        if self.elements.is_empty() {
            return Err(Error::Inconsistent {
                message: "mesh: no elements".to_string(),
            });
        }
        if let Some(i) = self
            .nodes
            .iter()
            .position(|p| !(p[0] > 0.0 && p[0].is_finite() && p[1].is_finite()))
        {
            return Err(Error::DegenerateSection {
                reason: format!(
                    "mesh node {i} at (r, z) = {:?} m: nodes must be finite with r > 0",
                    self.nodes[i]
                ),
            });
        }
        for (e, nodes) in self.elements.iter().enumerate() {
            if let Some(&bad) = nodes.iter().find(|&&k| k >= n) {
                return Err(bad_index(&format!("element {e}"), bad));
            }
        }
        let lists = [
            ("contact_node", std::slice::from_ref(&self.contact_node)),
            ("bore_nodes", &self.bore_nodes[..]),
            ("surface_nodes", &self.surface_nodes[..]),
        ];
        for (what, list) in lists {
            if let Some(&bad) = list.iter().find(|&&k| k >= n) {
                return Err(bad_index(what, bad));
            }
        }
        for e in 0..self.elements.len() {
            if let Some((jacobian, r, z)) =
                element::first_non_positive_jacobian(&self.element_coordinates(e))
            {
                return Err(Error::NonPositiveJacobian {
                    element: e,
                    jacobian,
                    r_mm: r * 1e3,
                    z_mm: z * 1e3,
                });
            }
        }
        Ok(())
    }

    /// Volume of the solid of revolution of the meshed section, 2π ∫ r dr dz \[m³\].
    pub fn volume(&self) -> f64 {
        (0..self.elements.len())
            .map(|e| {
                let coords = self.element_coordinates(e);
                element::gauss_points()
                    .map(|(xi, eta, w)| {
                        let g = element::point_geometry(&coords, xi, eta);
                        w * g.det * g.r
                    })
                    .sum::<f64>()
            })
            .sum::<f64>()
            * 2.0
            * std::f64::consts::PI
    }
}
