//! A linear single-input single-output state space of the track at the contact point.
//!
//! ẋ = A x + B f, rail displacement = C x, with f the contact force on the rail [N] and the
//! displacement positive downwards [m]. Eq. (8b) is the observer companion form of eq. (7);
//! other realisations (for example a real modal form for high-order fits) use the same type.

use faer::linalg::solvers::Solve;
use faer::Mat;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::track::RationalReceptance;

/// Track state space at the contact point (no direct term).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackStateSpace {
    order: usize,
    /// System matrix A, row-major, `order × order`.
    a: Vec<f64>,
    /// Input vector B (force → state rates).
    b: Vec<f64>,
    /// Output vector C (state → rail displacement).
    c: Vec<f64>,
}

impl TrackStateSpace {
    /// Builds a state space from its matrices (A row-major).
    ///
    /// # Panics
    /// If the lengths do not match `order` (a programming error, not an input error).
    pub fn new(order: usize, a: Vec<f64>, b: Vec<f64>, c: Vec<f64>) -> Self {
        assert_eq!(a.len(), order * order, "A must be order × order");
        assert_eq!(b.len(), order, "B must have `order` entries");
        assert_eq!(c.len(), order, "C must have `order` entries");
        TrackStateSpace { order, a, b, c }
    }

    /// Number of states.
    pub fn order(&self) -> usize {
        self.order
    }

    /// Entry (i, j) of A.
    pub fn a(&self, i: usize, j: usize) -> f64 {
        self.a[i * self.order + j]
    }

    /// The input vector B.
    pub fn b(&self) -> &[f64] {
        &self.b
    }

    /// The output vector C.
    pub fn c(&self) -> &[f64] {
        &self.c
    }

    /// Eigenvalues of A [rad/s].
    ///
    /// # Errors
    /// [`Error::Numerical`] if the eigenvalue solver fails.
    pub fn eigenvalues(&self) -> Result<Vec<Complex64>> {
        let n = self.order;
        let a = Mat::<f64>::from_fn(n, n, |i, j| self.a(i, j));
        a.eigenvalues()
            .map_err(|e| Error::Numerical(format!("track eigenvalues: {e:?}")))
    }

    /// The rational receptance of eq. (7) that this state space realises, if it is in the
    /// observer companion form of eq. (8b) (as [`RationalReceptance::state_space`] builds
    /// it): A zero but for its first column −a and a superdiagonal of ones, C = [1 0 … 0];
    /// then the numerator is B.
    pub fn as_rational(&self) -> Option<RationalReceptance> {
        let n = self.order;
        let c_is_first = (0..n).all(|j| self.c[j] == if j == 0 { 1.0 } else { 0.0 });
        let companion =
            (0..n).all(|i| (1..n).all(|j| self.a(i, j) == if j == i + 1 { 1.0 } else { 0.0 }));
        (c_is_first && companion).then(|| RationalReceptance {
            numerator: self.b.clone(),
            denominator: (0..n).map(|i| -self.a(i, 0)).collect(),
        })
    }

    /// Static state under a constant force f: x = −A⁻¹ B f (exact, by a direct solve).
    ///
    /// # Errors
    /// [`Error::Numerical`] if A is singular (a track with no static stiffness).
    pub fn static_state(&self, force: f64) -> Result<Vec<f64>> {
        let x = self.solve(Complex64::new(0.0, 0.0), force)?;
        Ok(x.into_iter().map(|v| v.re).collect())
    }

    /// C (iω I − A)⁻¹ B [m/N]: the receptance this realisation represents.
    ///
    /// # Errors
    /// [`Error::Numerical`] at a pole of the system.
    pub fn receptance(&self, omega: f64) -> Result<Complex64> {
        let x = self.solve(Complex64::new(0.0, omega), 1.0)?;
        Ok(x.iter().zip(&self.c).map(|(xi, ci)| xi * ci).sum())
    }

    /// Solves (s I − A) x = B f with faer's LU decomposition (partial pivoting).
    fn solve(&self, s: Complex64, force: f64) -> Result<Vec<Complex64>> {
        let n = self.order;
        let matrix = Mat::<Complex64>::from_fn(n, n, |i, j| {
            let diagonal = if i == j { s } else { Complex64::new(0.0, 0.0) };
            diagonal - self.a(i, j)
        });
        let rhs = Mat::<Complex64>::from_fn(n, 1, |i, _| Complex64::new(self.b[i] * force, 0.0));
        let x = matrix.partial_piv_lu().solve(&rhs);
        let x: Vec<Complex64> = (0..n).map(|i| x[(i, 0)]).collect();
        if x.iter().all(|v| v.re.is_finite() && v.im.is_finite()) {
            Ok(x)
        } else {
            Err(Error::Numerical(format!(
                "track state space is singular at s = {s} rad/s"
            )))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_companion_form_gives_its_rational_receptance_back() {
        let track = RationalReceptance::wu_thompson_2002();
        assert_eq!(track.state_space().as_rational(), Some(track));
        let diagonal = TrackStateSpace::new(
            2,
            vec![-1.0, 0.0, 0.0, -2.0],
            vec![1.0, 1.0],
            vec![1.0, 1.0],
        );
        assert_eq!(diagonal.as_rational(), None);
    }
}
