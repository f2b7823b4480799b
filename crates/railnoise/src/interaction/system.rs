//! The coupled wheel–contact–track system of eq. (8) and its exact static equilibrium.
//!
//! State vector y = [p₀ … p_{n−1}, v₀ … v_{n−1}, q₀ … q_{N−1}]: positions and velocities of the
//! wheel's masses, top to contact (eq. 8a generalised to a chain), then the track states of
//! eq. (8b). Displacements are positive downwards. The compression of the contact spring is
//! δ = p_{n−1} − C q − x₀ (eq. 8c), the contact mass's displacement minus the rail's minus the
//! defect input.

use faer::Mat;
use num_complex::Complex64;

use crate::contact::{ContactLaw, HertzContact};
use crate::error::{Error, Result};
use crate::interaction::balance::balance;
use crate::track::TrackStateSpace;
use crate::units::{require_positive, Unit};
use crate::wheel::LumpedWheel;

/// Highest track order the time integrator accepts.
pub const MAX_TRACK_ORDER: usize = 16;

/// Wheel, contact spring and track under a static wheel load.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledSystem {
    /// The wheel (Fig. 7, Fig. 15 or a user chain).
    pub wheel: LumpedWheel,
    /// The track at the contact point (eq. 8b).
    pub track: TrackStateSpace,
    /// The contact spring and its force law: Hertz (eq. 8c) unless a linear spring is chosen
    /// with [`CoupledSystem::with_contact_law`].
    pub contact: ContactLaw,
    /// Static wheel load W \[N\], applied to the top mass.
    pub static_load: f64,
}

impl CoupledSystem {
    /// Assembles and checks a system.
    ///
    /// # Errors
    /// An invalid wheel, a track of order above [`MAX_TRACK_ORDER`], a non-positive load or
    /// Hertz constant.
    pub fn new(
        wheel: LumpedWheel,
        track: TrackStateSpace,
        contact: HertzContact,
        static_load: f64,
    ) -> Result<Self> {
        wheel.validate()?;
        HertzContact::new(contact.constant)?;
        require_positive("static_load", static_load, Unit::N)?;
        if track.order() == 0 || track.order() > MAX_TRACK_ORDER {
            return Err(crate::units::count_error(
                "track_order",
                track.order(),
                format!("1 to {MAX_TRACK_ORDER} states"),
            ));
        }
        Ok(CoupledSystem {
            wheel,
            track,
            contact: ContactLaw::Hertz(contact),
            static_load,
        })
    }

    /// The same system with another contact force law.
    ///
    /// # Errors
    /// A linear law with a non-positive stiffness.
    pub fn with_contact_law(mut self, law: ContactLaw) -> Result<Self> {
        law.validate()?;
        self.contact = law;
        Ok(self)
    }

    /// Contact compression δ \[m\] under a contact force \[N\] (W/k for the linear law).
    pub fn contact_compression(&self, force: f64) -> f64 {
        match self.contact {
            ContactLaw::Hertz(hertz) => hertz.static_compression(force),
            ContactLaw::Linear { stiffness } => force / stiffness,
        }
    }

    /// Tangent stiffness df/dδ of the contact spring [N/m] at a contact force \[N\].
    pub fn contact_stiffness(&self, force: f64) -> f64 {
        match self.contact {
            ContactLaw::Hertz(hertz) => hertz.stiffness_at(force),
            ContactLaw::Linear { stiffness } => stiffness,
        }
    }

    /// Number of wheel masses n.
    pub fn mass_count(&self) -> usize {
        self.wheel.mass_count()
    }

    /// Length of the state vector, 2n + N.
    pub fn state_len(&self) -> usize {
        2 * self.mass_count() + self.track.order()
    }

    /// The exact static equilibrium with no defect (x₀ = 0), in closed form.
    ///
    /// Every spring of the chain and the contact carry W: the contact compression is
    /// (W/C_H)^{2/3} (W/k for a linear contact spring), the rail states are −A⁻¹B W (so the rail deflects by W·H(0)), each mass
    /// sits W/k_i above the one below it, and all velocities are zero.
    ///
    /// # Errors
    /// A track with a singular A (no static stiffness).
    pub fn static_state(&self) -> Result<Vec<f64>> {
        let n = self.mass_count();
        let load = self.static_load;
        let track_state = self.track.static_state(load)?;
        let rail: f64 = track_state
            .iter()
            .zip(self.track.c())
            .map(|(q, c)| q * c)
            .sum();
        let mut y = vec![0.0; self.state_len()];
        y[n - 1] = rail + self.contact_compression(load);
        for i in (0..n - 1).rev() {
            y[i] = y[i + 1] + load / self.wheel.stiffnesses[i];
        }
        y[2 * n..].copy_from_slice(&track_state);
        Ok(y)
    }

    /// Jacobian of eq. (8) with the contact spring linearised at a contact force \[N\].
    ///
    /// The tangent stiffness of the Hertz law is k_H = (3/2) C_H^{2/3} f^{1/3}; at the static
    /// load this is the linear contact spring of eq. (9).
    pub fn linearised_matrix(&self, force: f64) -> Mat<f64> {
        let n = self.mass_count();
        let order = self.track.order();
        let k_contact = self.contact_stiffness(force);
        let wheel = &self.wheel;
        let mut a = Mat::<f64>::zeros(self.state_len(), self.state_len());
        for i in 0..n {
            a[(i, n + i)] = 1.0;
        }
        for (j, (&k, &c)) in wheel.stiffnesses.iter().zip(&wheel.dampings).enumerate() {
            // Joint j pulls mass j down and mass j + 1 up by k (p_{j+1} − p_j) + c (…).
            for (row, sign) in [(j, 1.0), (j + 1, -1.0)] {
                let inv_m = sign / wheel.masses[row];
                a[(n + row, j)] -= k * inv_m;
                a[(n + row, j + 1)] += k * inv_m;
                a[(n + row, n + j)] -= c * inv_m;
                a[(n + row, n + j + 1)] += c * inv_m;
            }
        }
        // The contact force on the contact mass (upwards) and on the rail (downwards).
        let contact_row = n + n - 1;
        let inv_m = 1.0 / wheel.masses[n - 1];
        a[(contact_row, n - 1)] -= k_contact * inv_m;
        for j in 0..order {
            a[(contact_row, 2 * n + j)] += k_contact * inv_m * self.track.c()[j];
            a[(2 * n + j, n - 1)] += k_contact * self.track.b()[j];
            for l in 0..order {
                a[(2 * n + j, 2 * n + l)] =
                    self.track.a(j, l) - k_contact * self.track.b()[j] * self.track.c()[l];
            }
        }
        a
    }

    /// Eigenvalues of the linearised system [rad/s] at a contact force \[N\].
    ///
    /// The matrix is balanced first (Osborne's diagonal scaling, as LAPACK's `gebal`): its entries
    /// span twelve orders of magnitude, and unbalanced the solver misplaces the slower modes.
    ///
    /// # Errors
    /// [`Error::Numerical`] if the eigenvalue solver fails.
    pub fn eigenvalues(&self, force: f64) -> Result<Vec<Complex64>> {
        let (matrix, _) = self.balanced_matrix(force);
        matrix
            .eigenvalues()
            .map_err(|e| Error::Numerical(format!("eigenvalues of the coupled system: {e:?}")))
    }

    /// The linearised matrix balanced, B = D⁻¹ A D, and the diagonal of D.
    pub(crate) fn balanced_matrix(&self, force: f64) -> (Mat<f64>, Vec<f64>) {
        let mut matrix = self.linearised_matrix(force);
        let scale = balance(&mut matrix);
        (matrix, scale)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::RationalReceptance;

    pub(crate) fn paper_system() -> CoupledSystem {
        CoupledSystem::new(
            LumpedWheel::two_mass(),
            RationalReceptance::wu_thompson_2002().state_space(),
            HertzContact::default(),
            100e3,
        )
        .unwrap()
    }

    #[test]
    fn static_state_is_an_equilibrium_of_the_linearisation() {
        // At equilibrium the nonlinear derivative vanishes; check through A y + g = 0 with the
        // constant terms: here simply that the rail sits at W H(0) and the contact at (W/C)^(2/3).
        let system = paper_system();
        let y = system.static_state().unwrap();
        let rail = y[4];
        assert!((rail - 100e3 * 3.97e4 / 3.93e12).abs() < 1e-18);
        let compression = y[1] - rail;
        assert!((compression - (100e3f64 / 93.7e9).powf(2.0 / 3.0)).abs() < 1e-18);
        assert!((y[0] - y[1] - 100e3 / 5e9).abs() < 1e-18);
    }

    #[test]
    fn a_linear_contact_spring_carries_the_load_at_w_over_k() {
        let stiffness = 1.2e9;
        let system = paper_system()
            .with_contact_law(ContactLaw::Linear { stiffness })
            .unwrap();
        let y = system.static_state().unwrap();
        assert!((y[1] - y[4] - 100e3 / stiffness).abs() < 1e-18);
        assert_eq!(system.contact_stiffness(3e5), stiffness);
        assert!(paper_system()
            .with_contact_law(ContactLaw::Linear { stiffness: -1.0 })
            .is_err());
    }

    #[test]
    fn linearised_system_is_stable() {
        let system = paper_system();
        for lambda in system.eigenvalues(100e3).unwrap() {
            assert!(lambda.re < 0.0, "{lambda}");
        }
    }

    #[test]
    fn the_three_mass_wheel_keeps_a_lightly_damped_mode_in_contact() {
        // The Fig. 15 wheel on the Fig. 6 track: every mode decays, and the wheel's 1679 Hz
        // resonance survives in contact near 1.7 kHz with a damping ratio of a few 1e-3
        // (unbalanced, the solver returned a growing mode at 12.8 Hz and lost this one).
        for load in [25e3, 50e3, 100e3] {
            let mut system = paper_system();
            system.wheel = LumpedWheel::three_mass();
            system.static_load = load;
            let eigenvalues = system.eigenvalues(load).unwrap();
            assert!(eigenvalues.iter().all(|l| l.re < 0.0), "{eigenvalues:?}");
            let mode = eigenvalues
                .iter()
                .find(|l| (l.norm() / std::f64::consts::TAU - 1705.0).abs() < 20.0)
                .unwrap_or_else(|| panic!("no mode near 1.7 kHz: {eigenvalues:?}"));
            let ratio = -mode.re / mode.norm();
            assert!(
                ratio > 1e-3 && ratio < 2e-2,
                "{load} N: damping ratio {ratio}"
            );
        }
    }
}
