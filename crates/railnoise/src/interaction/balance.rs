//! Diagonal balancing of a real matrix before its eigenvalues are computed.
//!
//! The coupled system's matrix mixes entries of very different sizes: k/m ≈ 10⁹ s⁻² for the
//! wheel, a₄ ≈ 4·10¹² s⁻⁴ in the companion form of the track, ones elsewhere. An eigenvalue
//! solver working on it directly loses the small eigenvalues to rounding (for the three-mass
//! wheel of Fig. 15 it even returns a growing mode). Osborne's algorithm, as in LAPACK's
//! `gebal`, finds a diagonal D of powers of two such that B = D⁻¹ A D has rows and columns of
//! similar norms; B has the eigenvalues of A exactly (the scaling is exact in floating point),
//! and an eigenvector v of B gives the eigenvector D v of A.

use faer::Mat;

/// Radix of the scaling factors: powers of two scale without rounding.
const RADIX: f64 = 2.0;

/// Bounds of a scaling factor, as LAPACK's `sfmin`/`sfmax`: with entries near the ends of the
/// floating-point range, scaling would otherwise overflow an entry or never settle.
const LARGEST_SCALE: f64 = 1e100;

/// Most sweeps over the rows: a handful suffices for any matrix of the model; this bounds the
/// work for one that keeps trading scale between two rows.
const MAX_SWEEPS: usize = 100;

/// Balances a square matrix in place and returns the diagonal d of D, B = D⁻¹ A D.
pub(crate) fn balance(matrix: &mut Mat<f64>) -> Vec<f64> {
    let n = matrix.nrows();
    let mut scale = vec![1.0; n];
    let mut converged = false;
    let mut sweeps = 0;
    while !converged && sweeps < MAX_SWEEPS {
        converged = true;
        sweeps += 1;
        for i in 0..n {
            let (mut column, mut row) = (0.0, 0.0);
            for j in (0..n).filter(|&j| j != i) {
                column += matrix[(j, i)].abs();
                row += matrix[(i, j)].abs();
            }
            if column == 0.0 || row == 0.0 || !(column + row).is_finite() {
                continue;
            }
            let total = column + row;
            let mut factor = 1.0;
            while column < row / RADIX && scale[i] * factor < LARGEST_SCALE {
                column *= RADIX;
                row /= RADIX;
                factor *= RADIX;
            }
            while column >= row * RADIX && scale[i] * factor > 1.0 / LARGEST_SCALE {
                column /= RADIX;
                row *= RADIX;
                factor /= RADIX;
            }
            // LAPACK's criterion: rescale only when the norms improve by 5 %.
            if column + row < 0.95 * total {
                converged = false;
                scale[i] *= factor;
                for j in 0..n {
                    matrix[(i, j)] /= factor;
                    matrix[(j, i)] *= factor;
                }
            }
        }
    }
    scale
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn balancing_is_an_exact_similarity() {
        let a = Mat::<f64>::from_fn(3, 3, |i, j| {
            [[1.0, 1e8, 0.0], [1e-8, 2.0, 1e6], [0.0, 1e-6, 3.0]][i][j]
        });
        let mut b = a.clone();
        let d = balance(&mut b);
        for i in 0..3 {
            for j in 0..3 {
                assert_eq!(b[(i, j)], a[(i, j)] * d[j] / d[i], "({i}, {j})");
            }
            assert_eq!(b[(i, i)], a[(i, i)]);
        }
        // The off-diagonal pairs are now of similar size.
        assert!(b[(0, 1)].abs() < 4.0 && b[(1, 0)].abs() < 4.0, "{:?}", b);
    }
}
