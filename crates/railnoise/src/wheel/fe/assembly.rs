//! Global stiffness and mass matrices of a meshed section for one Fourier order.

use faer::sparse::{SparseColMat, Triplet};

use crate::error::{Error, Result};
use crate::wheel::fe::element::{self, DOFS, NODES};
use crate::wheel::fe::material::Material;
use crate::wheel::fe::mesh::Mesh;

/// Degree of freedom of component `component` (0 radial U, 1 axial W, 2 circumferential V)
/// at node `node` in the assembled matrices.
pub fn dof(node: usize, component: usize) -> usize {
    3 * node + component
}

/// Unconstrained stiffness and mass of a section for one circumferential order.
///
/// Degrees of freedom are numbered by [`dof`]. Both matrices hold both triangles and share
/// one sparsity pattern, so K − σM can be formed entry by entry.
#[derive(Debug, Clone)]
pub struct SectionMatrices {
    /// Circumferential order n.
    pub order: u32,
    /// Stiffness K [N/m].
    pub stiffness: SparseColMat<usize, f64>,
    /// Consistent mass M \[kg\].
    pub mass: SparseColMat<usize, f64>,
}

/// Assembles K and M of `mesh` for circumferential order `order`.
///
/// # Errors
/// Those of [`Mesh::validate`] and [`Material::validate`].
pub fn assemble(mesh: &Mesh, material: &Material, order: u32) -> Result<SectionMatrices> {
    mesh.validate()?;
    material.validate()?;
    assemble_validated(mesh, material, order)
}

/// [`assemble`] for a mesh and material already validated.
pub(crate) fn assemble_validated(
    mesh: &Mesh,
    material: &Material,
    order: u32,
) -> Result<SectionMatrices> {
    let n = 3 * mesh.nodes.len();
    let per_element = DOFS * DOFS;
    let mut k = Vec::with_capacity(per_element * mesh.elements.len());
    let mut m = Vec::with_capacity(per_element * mesh.elements.len());
    for (e, nodes) in mesh.elements.iter().enumerate() {
        let matrices = element::element_matrices(&mesh.element_coordinates(e), material, order);
        let global = |i: usize| dof(nodes[i / 3], i % 3);
        for i in 0..DOFS {
            for j in 0..DOFS {
                let (row, col) = (global(i), global(j));
                k.push(Triplet::new(row, col, matrices.stiffness[i][j]));
                // The mass couples equal components only; the zeros keep M's pattern K's.
                let mass = if i % 3 == j % 3 {
                    matrices.mass[i / 3][j / 3]
                } else {
                    0.0
                };
                m.push(Triplet::new(row, col, mass));
            }
        }
    }
    debug_assert_eq!(NODES * 3, DOFS);
    let build = |entries: &[Triplet<usize, usize, f64>]| {
        SparseColMat::try_new_from_triplets(n, n, entries)
            .map_err(|e| Error::Numerical(format!("assembling the order-{order} matrices: {e:?}")))
    };
    Ok(SectionMatrices {
        order,
        stiffness: build(&k)?,
        mass: build(&m)?,
    })
}
