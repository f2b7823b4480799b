//! Lumped wheels: a chain of masses joined by springs and viscous dampers (Figs. 7 and 15).
//!
//! Masses are listed from the top (the unsprung mass that carries the static load W) to the
//! contact mass that touches the rail. Spring i and damper i join mass i and mass i + 1.
//! Displacements are positive downwards; the receptance is displacement / force [m/N] at the
//! contact mass, for a force pushing the wheel up, with time dependence e^{iωt}.

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::spectrum::lanes::{Lanes, LANES};
use crate::units::{require_non_negative, require_positive, Unit};

/// Most masses a chain may have; the time integrator keeps its state on the stack.
pub const MAX_MASSES: usize = 8;

/// A chain of masses, springs and dampers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LumpedWheel {
    /// Masses from the top (load) to the contact \[kg\].
    pub masses: Vec<f64>,
    /// Stiffness of the spring below each mass but the last [N/m].
    pub stiffnesses: Vec<f64>,
    /// Viscous damping rate of the damper below each mass but the last [N·s/m].
    pub dampings: Vec<f64>,
}

impl LumpedWheel {
    /// The two-mass wheel of Fig. 7: M_w = 600 kg, m_w = 3 kg, k_w = 5 GN/m and
    /// c_w = 2ζ√(k_w M_w) with ζ = 0.025.
    pub fn two_mass() -> Self {
        let w = crate::paper::FIG7_WHEEL;
        LumpedWheel {
            masses: vec![w.unsprung_mass, w.contact_mass],
            stiffnesses: vec![w.stiffness],
            dampings: vec![2.0 * w.damping_ratio * f64::sqrt(w.stiffness * w.unsprung_mass)],
        }
    }

    /// The simplified modal wheel of Fig. 15, as the chain M_w1 – k_w1 – M_w2 – k_w2 – m_w.
    ///
    /// The figure is not in the text; this topology is the one its numbers admit (see
    /// `docs/model.md`): with the contact mass held, M_w1 and M_w2 on k_w1 and k_w2 have their
    /// lower mode at 458.5 Hz, the two-mass wheel's trough; M_w1 and M_w2 beating against each
    /// other through k_w1, f = √(k_w1 (1/M_w1 + 1/M_w2))/2π = 1688 Hz, is the lightly damped
    /// resonance of section 5.3, damped only by c_w1 = 0.245 kN·s/m.
    pub fn three_mass() -> Self {
        let (masses, stiffnesses, dampings) = crate::paper::FIG15_WHEEL;
        LumpedWheel {
            masses: masses.to_vec(),
            stiffnesses: stiffnesses.to_vec(),
            dampings: dampings.to_vec(),
        }
    }

    /// A name for tables and legends: the paper's wheels by their figure, any other chain by
    /// its number of masses.
    pub fn name(&self) -> String {
        if *self == Self::two_mass() {
            "two-mass wheel (Fig. 7)".to_string()
        } else if *self == Self::three_mass() {
            "three-mass wheel (Fig. 15)".to_string()
        } else {
            match self.masses.len() {
                1 => "chain wheel of 1 mass".to_string(),
                n => format!("chain wheel of {n} masses"),
            }
        }
    }

    /// A user chain, checked.
    ///
    /// # Errors
    /// See [`LumpedWheel::validate`].
    pub fn new(masses: Vec<f64>, stiffnesses: Vec<f64>, dampings: Vec<f64>) -> Result<Self> {
        let wheel = LumpedWheel {
            masses,
            stiffnesses,
            dampings,
        };
        wheel.validate()?;
        Ok(wheel)
    }

    /// Checks the chain: 1 to [`MAX_MASSES`] positive masses, one positive stiffness and one
    /// non-negative damping per joint.
    ///
    /// # Errors
    /// [`Error::Inconsistent`] for mismatched list lengths; [`Error::OutOfRange`] naming the
    /// entry for a bad value.
    pub fn validate(&self) -> Result<()> {
        let n = self.masses.len();
        if n == 0
            || n > MAX_MASSES
            || self.stiffnesses.len() + 1 != n
            || self.dampings.len() + 1 != n
        {
            return Err(Error::Inconsistent {
                message: format!(
                    "a wheel chain needs 1 to {MAX_MASSES} masses and one stiffness and one \
                     damping fewer than masses; got {} masses, {} stiffnesses, {} dampings",
                    n,
                    self.stiffnesses.len(),
                    self.dampings.len()
                ),
            });
        }
        for (i, &m) in self.masses.iter().enumerate() {
            require_positive(&format!("masses[{i}]"), m, Unit::KG)?;
        }
        for (i, &k) in self.stiffnesses.iter().enumerate() {
            require_positive(&format!("stiffnesses[{i}]"), k, Unit::N_PER_M)?;
        }
        for (i, &c) in self.dampings.iter().enumerate() {
            require_non_negative(&format!("dampings[{i}]"), c, Unit::N_S_PER_M)?;
        }
        Ok(())
    }

    /// Number of masses.
    pub fn mass_count(&self) -> usize {
        self.masses.len()
    }

    /// Total mass \[kg\].
    pub fn total_mass(&self) -> f64 {
        self.masses.iter().sum()
    }

    /// Receptance at the contact mass [m/N] at angular frequency `omega` [rad/s].
    ///
    /// The solution of (K + iωC − ω²M) x = e_contact with the top mass free, the load W being
    /// static (the suspension isolates the vehicle above it, section 3.1). The matrix is
    /// tridiagonal, so it is solved as a continued fraction from the top: the dynamic
    /// stiffness seen at mass i + 1 is −ω² m_{i+1} plus that seen at mass i in series with
    /// joint i, s_i = k_i + iωc_i, and α = 1/(dynamic stiffness at the contact mass).
    pub fn receptance(&self, omega: f64) -> Complex64 {
        let mass = |m: f64| Complex64::new(-omega * omega * m, 0.0);
        let mut stiffness = mass(self.masses[0]);
        for (i, (&k, &c)) in self.stiffnesses.iter().zip(&self.dampings).enumerate() {
            let joint = Complex64::new(k, omega * c);
            stiffness = mass(self.masses[i + 1]) + joint * stiffness / (joint + stiffness);
        }
        1.0 / stiffness
    }

    /// [`LumpedWheel::receptance`] at [`LANES`] angular frequencies at once, to the bit.
    #[inline(always)]
    pub(crate) fn receptance_lanes(&self, omega: &[f64; LANES]) -> Lanes {
        let mut stiffness = mass_lanes(omega, self.masses[0]);
        for (i, (&k, &c)) in self.stiffnesses.iter().zip(&self.dampings).enumerate() {
            let mut joint = Lanes::splat(Complex64::new(k, 0.0));
            for (im, w) in joint.im.iter_mut().zip(omega) {
                *im = w * c;
            }
            let coupled = joint.mul(&stiffness).div(&joint.add(&stiffness));
            stiffness = mass_lanes(omega, self.masses[i + 1]).add(&coupled);
        }
        stiffness.divide(1.0)
    }
}

/// −ω² m at each lane's ω.
#[inline(always)]
fn mass_lanes(omega: &[f64; LANES], mass: f64) -> Lanes {
    let mut lanes = Lanes::splat(Complex64::new(0.0, 0.0));
    for (re, w) in lanes.re.iter_mut().zip(omega) {
        *re = -w * w * mass;
    }
    lanes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fig7_damping_rate() {
        let wheel = LumpedWheel::two_mass();
        assert!((wheel.dampings[0] - 86.6025e3).abs() < 0.1);
        assert_eq!(wheel.total_mass(), 603.0);
    }

    #[test]
    fn a_single_mass_has_the_mass_receptance() {
        let wheel = LumpedWheel::new(vec![10.0], vec![], vec![]).unwrap();
        let omega = 100.0;
        let expected = -1.0 / (10.0 * omega * omega);
        assert!((wheel.receptance(omega).re - expected).abs() < 1e-15);
    }

    #[test]
    fn the_continued_fraction_solves_the_dense_system() {
        use faer::linalg::solvers::Solve;
        use faer::Mat;
        // (K + iωC − ω²M) x = e_contact solved densely with faer, the oracle.
        let dense = |wheel: &LumpedWheel, omega: f64| {
            let n = wheel.masses.len();
            let mut matrix = Mat::<Complex64>::zeros(n, n);
            for (i, &m) in wheel.masses.iter().enumerate() {
                matrix[(i, i)] -= Complex64::new(omega * omega * m, 0.0);
            }
            for (i, (&k, &c)) in wheel.stiffnesses.iter().zip(&wheel.dampings).enumerate() {
                let joint = Complex64::new(k, omega * c);
                matrix[(i, i)] += joint;
                matrix[(i + 1, i + 1)] += joint;
                matrix[(i, i + 1)] -= joint;
                matrix[(i + 1, i)] -= joint;
            }
            let mut force = Mat::<Complex64>::zeros(n, 1);
            force[(n - 1, 0)] = Complex64::new(1.0, 0.0);
            matrix.partial_piv_lu().solve(&force)[(n - 1, 0)]
        };
        let chain = LumpedWheel::new(
            vec![500.0, 80.0, 40.0, 3.0],
            vec![8e9, 3e9, 6e9],
            vec![1e3, 0.0, 20e3],
        )
        .unwrap();
        for wheel in [LumpedWheel::two_mass(), LumpedWheel::three_mass(), chain] {
            for f in [10.0, 459.0, 1679.0, 4000.0, 20e3] {
                let omega = std::f64::consts::TAU * f;
                let (fast, oracle) = (wheel.receptance(omega), dense(&wheel, omega));
                assert!(
                    (fast - oracle).norm() < 1e-10 * oracle.norm(),
                    "{f} Hz: {fast} vs {oracle}"
                );
            }
        }
    }

    #[test]
    fn bad_chains_name_the_entry() {
        let err = LumpedWheel::new(vec![600.0, -3.0], vec![5e9], vec![0.0]).unwrap_err();
        assert!(err.to_string().starts_with("masses[1] = -3 kg"), "{err}");
        let err = LumpedWheel::new(vec![600.0, 3.0], vec![0.0], vec![0.0]).unwrap_err();
        assert!(err.to_string().contains("stiffnesses[0]"), "{err}");
        assert!(LumpedWheel::new(vec![600.0, 3.0], vec![], vec![]).is_err());
    }
}
