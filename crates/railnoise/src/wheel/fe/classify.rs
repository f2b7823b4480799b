//! Labels for computed modes: the dominant displacement component and the nodal circles.
//!
//! Labels only; nothing downstream depends on them. The nodal-circle count is the number of
//! sign changes of the dominant component along the radius, after averaging it (mass
//! weighted) over the cross-section at each radius and ignoring radii where it is below a
//! tenth of its peak (near the bore and on the nodal lines themselves).

use faer::sparse::SparseColMat;

use crate::wheel::fe::mesh::Mesh;
use crate::wheel::ModeFamily;

/// Radial bins for the nodal-circle count.
const BINS: usize = 48;
/// Bins whose mean displacement is below this fraction of the peak are not counted.
const SIGNIFICANT: f64 = 0.1;

/// Kinetic energy (up to ω²/2) of each component: xᵀ M x restricted to U, W and V.
pub(crate) fn component_energies(mass: &SparseColMat<usize, f64>, x: &[f64]) -> [f64; 3] {
    let s = mass.symbolic();
    let (col_ptr, row_idx, values) = (s.col_ptr(), s.row_idx(), mass.val());
    let mut energy = [0.0; 3];
    for col in 0..mass.ncols() {
        for p in col_ptr[col]..col_ptr[col + 1] {
            let row = row_idx[p];
            // M couples equal components only (the other entries of the pattern are zero).
            if row % 3 == col % 3 {
                energy[col % 3] += x[row] * values[p] * x[col];
            }
        }
    }
    energy
}

/// Mass of each node: row sums of the scalar consistent mass (all positive for the
/// nine-node element).
pub(crate) fn nodal_masses(mass: &SparseColMat<usize, f64>) -> Vec<f64> {
    let s = mass.symbolic();
    let (col_ptr, row_idx, values) = (s.col_ptr(), s.row_idx(), mass.val());
    let mut nodal = vec![0.0; mass.ncols() / 3];
    for col in (0..mass.ncols()).step_by(3) {
        for p in col_ptr[col]..col_ptr[col + 1] {
            if row_idx[p] % 3 == 0 {
                nodal[row_idx[p] / 3] += values[p];
            }
        }
    }
    nodal
}

/// Axial when the out-of-plane motion carries at least half the energy; otherwise radial or
/// circumferential by the larger in-plane part.
pub(crate) fn family(energy: [f64; 3]) -> ModeFamily {
    let [radial, axial, circumferential] = energy;
    if axial >= radial + circumferential {
        ModeFamily::Axial
    } else if radial >= circumferential {
        ModeFamily::Radial
    } else {
        ModeFamily::Circumferential
    }
}

/// The displacement component (0 U, 1 W, 2 V) a family is named after.
pub(crate) fn dominant_component(family: ModeFamily) -> usize {
    match family {
        ModeFamily::Radial => 0,
        ModeFamily::Axial => 1,
        ModeFamily::Circumferential => 2,
    }
}

/// Sign changes of component `component` of `x` along the radius.
pub(crate) fn nodal_circles(mesh: &Mesh, nodal_mass: &[f64], x: &[f64], component: usize) -> u32 {
    let (lo, hi) = mesh
        .nodes
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p[0]), hi.max(p[0]))
        });
    let mut sum = [0.0; BINS];
    let mut weight = [0.0; BINS];
    for (k, p) in mesh.nodes.iter().enumerate() {
        let bin = (((p[0] - lo) / (hi - lo) * BINS as f64) as usize).min(BINS - 1);
        sum[bin] += nodal_mass[k] * x[3 * k + component];
        weight[bin] += nodal_mass[k];
    }
    let profile: Vec<f64> = sum
        .iter()
        .zip(&weight)
        .filter(|(_, &w)| w > 0.0)
        .map(|(s, w)| s / w)
        .collect();
    let peak = profile.iter().fold(0.0f64, |m, p| m.max(p.abs()));
    let signs: Vec<bool> = profile
        .iter()
        .filter(|p| p.abs() > SIGNIFICANT * peak)
        .map(|&p| p > 0.0)
        .collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count() as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn family_by_energy() {
        assert_eq!(family([1.0, 3.0, 1.0]), ModeFamily::Axial);
        // The n = 1 rigid translation has equal U and V energy: radial.
        assert_eq!(family([1.0, 0.0, 1.0]), ModeFamily::Radial);
        assert_eq!(family([0.1, 0.0, 1.0]), ModeFamily::Circumferential);
    }
}
