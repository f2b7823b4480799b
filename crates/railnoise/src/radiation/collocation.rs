//! The collocation system shared by both boundary-element models: the integral equation at
//! the element midpoints, then the CHIEF rows, solved by least squares.

use faer::linalg::solvers::{ColPivQr, SolveLstsq};
use faer::Mat;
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
        Collocation {
            single,
            system: system.col_piv_qr(),
        }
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
