//! A real block-diagonal (modal) state space of a fitted receptance: the well-conditioned
//! alternative to the companion form of eq. (8b) for high orders.
//!
//! H(s) = Σⱼ rⱼ/(s − pⱼ) is realised one pole at a time. A real pole p gives the state
//! equation ẋ = p x + f with output r x. A pair p = σ + iω, residue r = α + iβ gives
//! A = [[σ, ω], [−ω, σ]], B = [1, 0], C = [2α, 2β], whose transfer function
//! (2α(s − σ) − 2βω)/((s − σ)² + ω²) equals r/(s − p) + conj(r)/(s − conj p). The entries are
//! of the size of the poles and residues themselves, where the companion form holds products
//! of up to N poles.

use num_complex::Complex64;

use crate::track::RationalFit;
use crate::track::TrackStateSpace;

/// The modal realisation of poles and residues (pairs adjacent, as in
/// [`crate::track::FitReport`]).
///
/// # Panics
/// If the lengths differ, or a complex pole is not followed by its conjugate (a programming
/// error: reports from [`crate::track::fit_receptance`] are always ordered so).
pub fn modal_state_space(poles: &[Complex64], residues: &[Complex64]) -> TrackStateSpace {
    assert_eq!(poles.len(), residues.len(), "one residue per pole");
    let n = poles.len();
    let mut a = vec![0.0; n * n];
    let mut b = vec![0.0; n];
    let mut c = vec![0.0; n];
    let mut j = 0;
    while j < n {
        let (p, r) = (poles[j], residues[j]);
        if p.im == 0.0 {
            a[j * n + j] = p.re;
            b[j] = 1.0;
            c[j] = r.re;
            j += 1;
        } else {
            assert!(
                j + 1 < n && poles[j + 1] == p.conj(),
                "pole {p} is not followed by its conjugate"
            );
            let (sigma, omega) = (p.re, p.im);
            a[j * n + j] = sigma;
            a[j * n + j + 1] = omega;
            a[(j + 1) * n + j] = -omega;
            a[(j + 1) * n + j + 1] = sigma;
            b[j] = 1.0;
            c[j] = 2.0 * r.re;
            c[j + 1] = 2.0 * r.im;
            j += 2;
        }
    }
    TrackStateSpace::new(n, a, b, c)
}

impl RationalFit {
    /// The fit as a real modal state space ([`modal_state_space`]), for the time-domain model
    /// in place of eq. (8b).
    pub fn modal_state_space(&self) -> TrackStateSpace {
        modal_state_space(&self.report.poles, &self.report.residues)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn realises_the_partial_fractions() {
        let poles = [
            Complex64::new(-0.5, 0.0),
            Complex64::new(-0.1, 2.0),
            Complex64::new(-0.1, -2.0),
        ];
        let r = Complex64::new(1.0, 3.0);
        let residues = [Complex64::new(2.0, 0.0), r, r.conj()];
        let space = modal_state_space(&poles, &residues);
        for omega in [0.0, 0.7, 2.0, 9.0] {
            let s = Complex64::new(0.0, omega);
            let direct: Complex64 = poles.iter().zip(&residues).map(|(p, r)| r / (s - p)).sum();
            let realised = space.receptance(omega).unwrap();
            assert!(
                (direct - realised).norm() < 1e-14 * direct.norm(),
                "{omega} rad/s"
            );
        }
    }
}
