//! The collocation system shared by both boundary-element models: the integral equation at
//! the element midpoints, then the CHIEF rows, solved by least squares.

use faer::linalg::solvers::{ColPivQr, SolveLstsq};
use faer::{Col, Mat};
use num_complex::Complex64;

use crate::error::{Error, Result};

/// (½ I − H) p = −G ∂p/∂n on the first `elements` rows (the collocation points), and
/// −H p = −G ∂p/∂n on the rest (the CHIEF points, where the left side of the equation is 0).
#[derive(Debug)]
pub(crate) struct Collocation {
    /// ∫ G over element j seen from row point i.
    single: Mat<Complex64>,
    /// The left-hand side, factored once by column-pivoted QR.
    system: ColPivQr<Complex64>,
}

impl Collocation {
    /// The system from the element integrals ∫ G (`single`) and ∫ ∂G/∂n_y (`double`), with
    /// one column per element and the collocation rows first.
    pub(crate) fn new(single: Mat<Complex64>, double: &Mat<Complex64>) -> Collocation {
        let system = Mat::<Complex64>::from_fn(double.nrows(), double.ncols(), |i, j| {
            let free = if i == j { 0.5 } else { 0.0 };
            Complex64::new(free, 0.0) - double[(i, j)]
        });
        let system = system.col_piv_qr();
        clear_simd_upper_state();
        Collocation { single, system }
    }

    /// The surface pressure for the normal velocity of each element [m/s] at angular
    /// frequency `omega` [rad/s] in a fluid of `density` [kg/m³] (∂p/∂n = −iωρ₀ v_n).
    ///
    /// # Errors
    /// [`Error::BoundaryElementSolve`] when the solution is not finite.
    pub(crate) fn solve(
        &self,
        normal_velocity: &[Complex64],
        omega: f64,
        density: f64,
    ) -> Result<Vec<Complex64>> {
        let flux = Complex64::new(0.0, -omega * density);
        let rhs = Mat::<Complex64>::from_fn(self.single.nrows(), 1, |i, _| {
            -normal_velocity
                .iter()
                .enumerate()
                .map(|(j, v)| self.single[(i, j)] * v)
                .sum::<Complex64>()
                * flux
        });
        let solution = self.system.solve_lstsq(&rhs);
        clear_simd_upper_state();
        let pressure: Vec<Complex64> = (0..normal_velocity.len())
            .map(|j| solution[(j, 0)])
            .collect();
        if pressure
            .iter()
            .all(|p| p.re.is_finite() && p.im.is_finite())
        {
            Ok(pressure)
        } else {
            Err(Error::BoundaryElementSolve {
                frequency_hz: omega / std::f64::consts::TAU,
                elements: normal_velocity.len(),
            })
        }
    }
}

/// Leaves the upper halves of the vector registers clean after a faer factorisation or solve.
///
/// faer 0.24's x86 matrix-multiply kernels (`private-gemm-x86`, hand-written assembly on the
/// 512-bit registers) return without `vzeroupper`. Until the upper state is cleared, every
/// legacy-SSE instruction of the code that follows pays a transition penalty: the element
/// integrals after a factorisation ran 12 times slower (4 s instead of 0.33 s for an
/// 85-element meridian). A small reduction that faer dispatches to its AVX code path ends with
/// `vzeroupper`, which clears the state, without unsafe code of ours.
fn clear_simd_upper_state() {
    std::hint::black_box(Col::<f64>::from_fn(64, |i| i as f64).norm_l2());
}

/// Σ Re(p_j v_j*) w_j over the elements, w_j each element's share of the surface (its length,
/// or its area on a body of revolution): twice the radiated power.
pub(crate) fn weighted_power(
    pressure: &[Complex64],
    normal_velocity: &[Complex64],
    weights: impl Iterator<Item = f64>,
) -> f64 {
    pressure
        .iter()
        .zip(normal_velocity)
        .zip(weights)
        .map(|((p, v), w)| (p * v.conj()).re * w)
        .sum()
}

/// Σ |v_j|² w_j over the elements: twice the surface integral of the mean-square normal
/// velocity.
pub(crate) fn weighted_square(
    normal_velocity: &[Complex64],
    weights: impl Iterator<Item = f64>,
) -> f64 {
    normal_velocity
        .iter()
        .zip(weights)
        .map(|(v, w)| v.norm_sqr() * w)
        .sum()
}
