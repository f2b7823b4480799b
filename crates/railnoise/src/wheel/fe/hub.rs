//! The boundary condition at the hub bore and the reduction of the matrices to free DOFs.

use faer::sparse::{SparseColMat, Triplet};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::units::{require_non_negative, Unit};
use crate::wheel::fe::assembly::dof;
use crate::wheel::fe::mesh::Mesh;

/// How the wheel is held at its bore.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
#[non_exhaustive]
pub enum HubBoundary {
    /// Bore fixed: the wheel sits on a rigid, immovable axle.
    Fixed,
    /// Bore free: a free wheel with six rigid-body modes (two at n = 0, two pairs at n = 1).
    Free,
    /// Bore on a rigid axle that moves as a lumped mass: the axle share of the wheelset
    /// translates with the bore along the axle (n = 0) and across it (n = 1); the axle does
    /// not rotate (its rotational inertia with the other wheel 1.5 m away is large), and it
    /// cannot deform with n ≥ 2, so the bore is fixed for those orders.
    Mass {
        /// Mass moving rigidly with the bore, not counting this wheel \[kg\]: typically half
        /// the wheelset less the wheel (the paper's M_w = 600 kg per wheel, Fig. 7, includes
        /// the wheel).
        mass: f64,
    },
}

impl HubBoundary {
    /// Checks the lumped mass.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a negative or non-finite mass.
    pub fn validate(&self) -> Result<()> {
        match self {
            HubBoundary::Mass { mass } => require_non_negative("hub_mass", *mass, Unit::KG),
            HubBoundary::Fixed | HubBoundary::Free => Ok(()),
        }
    }
}

/// Where each DOF of the assembled matrices goes in the reduced problem: `None` when held at
/// zero, otherwise (reduced index, factor). The bore DOFs that follow the axle all map to one
/// extra reduced DOF, the axle translation.
#[derive(Debug, Clone)]
pub(crate) struct DofMap {
    slots: Vec<Option<(usize, f64)>>,
    /// Number of reduced DOFs.
    size: usize,
    /// Reduced index of the axle translation, with its lumped mass [kg].
    axle: Option<(usize, f64)>,
}

impl DofMap {
    /// The map for `mesh` with `hub` at circumferential order `order`.
    pub fn new(mesh: &Mesh, hub: &HubBoundary, order: u32) -> Self {
        let mut on_bore = vec![false; mesh.nodes.len()];
        for &k in &mesh.bore_nodes {
            on_bore[k] = true;
        }
        let bore = Bore::of(hub, order);
        let mut slots = vec![None; 3 * mesh.nodes.len()];
        let mut size = 0;
        let mut axle_slots = Vec::new();
        for node in 0..mesh.nodes.len() {
            for c in 0..3 {
                match (&bore, on_bore[node]) {
                    (_, false) | (Bore::Free, true) => {
                        slots[dof(node, c)] = Some((size, 1.0));
                        size += 1;
                    }
                    (Bore::Axle { factors, .. }, true) => {
                        if let Some(factor) = factors[c] {
                            axle_slots.push((dof(node, c), factor));
                        }
                    }
                    (Bore::Held, true) => {}
                }
            }
        }
        let axle = match bore {
            Bore::Axle { mass, .. } => {
                for &(d, factor) in &axle_slots {
                    slots[d] = Some((size, factor));
                }
                size += 1;
                Some((size - 1, mass))
            }
            Bore::Free | Bore::Held => None,
        };
        DofMap { slots, size, axle }
    }

    /// Tᵀ A T for the map T, plus `axle_diagonal` on the axle DOF (if any). Every call gives
    /// the same pattern for matrices of the same pattern: the axle entry is written even when
    /// zero.
    pub fn reduce(
        &self,
        full: &SparseColMat<usize, f64>,
        axle_diagonal: f64,
    ) -> Result<SparseColMat<usize, f64>> {
        let symbolic = full.symbolic();
        let (col_ptr, row_idx, values) = (symbolic.col_ptr(), symbolic.row_idx(), full.val());
        let mut entries = Vec::with_capacity(values.len() + 1);
        for col in 0..full.ncols() {
            let Some((q, fq)) = self.slots[col] else {
                continue;
            };
            for p in col_ptr[col]..col_ptr[col + 1] {
                if let Some((r, fr)) = self.slots[row_idx[p]] {
                    entries.push(Triplet::new(r, q, fr * fq * values[p]));
                }
            }
        }
        if let Some((a, _)) = self.axle {
            entries.push(Triplet::new(a, a, axle_diagonal));
        }
        SparseColMat::try_new_from_triplets(self.size, self.size, &entries)
            .map_err(|e| Error::Numerical(format!("reducing to the free DOFs: {e:?}")))
    }

    /// The lumped mass on the axle DOF [kg] (0 without one).
    pub fn axle_mass(&self) -> f64 {
        self.axle.map_or(0.0, |(_, mass)| mass)
    }

    /// The full DOF vector of a reduced one.
    pub fn expand(&self, reduced: &[f64]) -> Vec<f64> {
        self.slots
            .iter()
            .map(|slot| slot.map_or(0.0, |(i, factor)| factor * reduced[i]))
            .collect()
    }
}

/// What the bore DOFs do at one order.
enum Bore {
    /// Unconstrained.
    Free,
    /// Held at zero.
    Held,
    /// Following the axle translation a: component c of every bore node is factors[c]·a, or
    /// held when `None`. For n = 0 the translation is along the axle (W = a); for n = 1 it is
    /// u_x = a across the axle, which is U = a, V = −a in the cos nθ / sin nθ convention.
    Axle {
        factors: [Option<f64>; 3],
        mass: f64,
    },
}

impl Bore {
    fn of(hub: &HubBoundary, order: u32) -> Bore {
        match (hub, order) {
            (HubBoundary::Free, _) => Bore::Free,
            (HubBoundary::Mass { mass }, 0) => Bore::Axle {
                factors: [None, Some(1.0), None],
                mass: *mass,
            },
            (HubBoundary::Mass { mass }, 1) => Bore::Axle {
                factors: [Some(1.0), None, Some(-1.0)],
                mass: *mass,
            },
            (HubBoundary::Fixed, _) | (HubBoundary::Mass { .. }, _) => Bore::Held,
        }
    }
}
