//! Choosing the RK4 time step: the stability limit and the automatic step.
//!
//! The explicit RK4 method is stable for a linear mode with eigenvalue λ while h λ lies in its
//! stability region |R(z)| ≤ 1, R(z) = 1 + z + z²/2 + z³/6 + z⁴/24 (2.83/|λ| on the imaginary
//! axis, 2.79/|λ| on the negative real axis). The coupled system is linearised with the
//! contact spring's tangent stiffness at a given contact force; the stiffest state of a run is
//! at its peak force, so a run is checked at the static load before and at its peak after.

use num_complex::Complex64;

use crate::error::{Error, Result};
use crate::interaction::CoupledSystem;

/// The relative error of the peak force that the automatic step keeps to.
pub const PEAK_FORCE_TOLERANCE: f64 = 1e-4;

/// RK4's error constant C of the peak force on the coupled system: its relative error is about
/// C (h ω_max)⁴, ω_max the largest |λ| of the system linearised at the static load.
///
/// The worst C over the paper's cases (the four flats of Fig. 13, 10–200 km/h, 25, 50 and
/// 100 kN, against a run at 1/64 of the step; `docs/validation.md` §1.6): 1.4e-3 at
/// h ω_max = 0.25, 7.4e-4 at 0.5, 6.5e-4 at 1. The largest is used, so that the step is
/// sized from the constant of the smallest steps, where loss of contact lowers the order.
pub const PEAK_ERROR_CONSTANT: f64 = 1.4e-3;

/// The automatic step is this fraction of 1/ω_max: (tolerance/C)^{1/4} =
/// ([`PEAK_FORCE_TOLERANCE`]/[`PEAK_ERROR_CONSTANT`])^{1/4} = 0.517, to one figure (tested).
/// Band levels ask for a finer step where they reach high frequencies
/// ([`crate::study::accurate_step_for`]).
pub const STEP_PER_INVERSE_OMEGA: f64 = 0.5;

/// The largest stable step and what sets it.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityLimit {
    /// Largest step \[s\] for which every mode is stable.
    pub limit: f64,
    /// The eigenvalue [rad/s] that sets it.
    pub eigenvalue: Complex64,
    /// The contact force \[N\] at which the system was linearised.
    pub force: f64,
}

impl StabilityLimit {
    /// A sentence naming the mode that sets the limit.
    pub fn reason(&self) -> String {
        let lambda = self.eigenvalue;
        format!(
            "mode at {:.0} Hz with damping ratio {:.3}, contact spring linearised at {:.1} kN",
            lambda.norm() / std::f64::consts::TAU,
            -lambda.re / lambda.norm(),
            self.force / 1e3
        )
    }

    /// Refuses a step beyond the limit.
    ///
    /// # Errors
    /// [`Error::TimeStepTooLarge`] with the limit.
    pub fn check(&self, step: f64) -> Result<()> {
        if step <= self.limit {
            Ok(())
        } else {
            Err(Error::TimeStepTooLarge {
                dt_us: step * 1e6,
                limit_us: self.limit * 1e6,
                reason: self.reason(),
            })
        }
    }
}

/// The RK4 stability limit of the system linearised at a contact force \[N\].
///
/// # Errors
/// [`Error::Numerical`] if the eigenvalues cannot be computed or a mode is unstable in itself.
pub fn stability_limit(system: &CoupledSystem, force: f64) -> Result<StabilityLimit> {
    let mut best: Option<StabilityLimit> = None;
    for lambda in system.eigenvalues(force)? {
        if lambda.norm() == 0.0 {
            continue;
        }
        let limit = ray_limit(lambda / lambda.norm()) / lambda.norm();
        if best.as_ref().is_none_or(|b| limit < b.limit) {
            best = Some(StabilityLimit {
                limit,
                eigenvalue: lambda,
                force,
            });
        }
    }
    best.filter(|b| b.limit > 0.0).ok_or_else(|| {
        Error::Numerical("the linearised wheel/track system has an unstable mode".to_string())
    })
}

/// The automatic step \[s\]: [`STEP_PER_INVERSE_OMEGA`] / ω_max at the static load, the step
/// for a peak force to [`PEAK_FORCE_TOLERANCE`].
///
/// # Errors
/// As for [`stability_limit`].
pub fn automatic_time_step(system: &CoupledSystem) -> Result<f64> {
    let omega_max = system
        .eigenvalues(system.static_load)?
        .iter()
        .map(|l| l.norm())
        .fold(0.0, f64::max);
    if omega_max > 0.0 {
        Ok(STEP_PER_INVERSE_OMEGA / omega_max)
    } else {
        Err(Error::Numerical(
            "the coupled system has no dynamics".to_string(),
        ))
    }
}

/// RK4 amplification factor R(z).
fn amplification(z: Complex64) -> f64 {
    (1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)))).norm()
}

/// The distance ρ along the unit direction d to the edge of RK4's stability region.
///
/// Scans outwards, then bisects the first crossing. A rounding margin of 1e-12 keeps a mode on
/// the imaginary axis (an undamped joint) stable up to its true limit 2√2.
fn ray_limit(direction: Complex64) -> f64 {
    let stable = |rho: f64| amplification(direction * rho) <= 1.0 + 1e-12;
    let mut low = 0.0;
    let mut high = 0.0;
    for i in 1..=400 {
        let rho = 0.01 * i as f64;
        if !stable(rho) {
            high = rho;
            break;
        }
        low = rho;
    }
    if high == 0.0 {
        return low;
    }
    for _ in 0..60 {
        let mid = 0.5 * (low + high);
        if stable(mid) {
            low = mid;
        } else {
            high = mid;
        }
    }
    low
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_automatic_step_is_sized_from_the_tolerance() {
        let sized = (PEAK_FORCE_TOLERANCE / PEAK_ERROR_CONSTANT).powf(0.25);
        // At most the sized fraction, and within 10 % of it (one figure).
        assert!(STEP_PER_INVERSE_OMEGA <= sized && STEP_PER_INVERSE_OMEGA > 0.9 * sized);
    }

    #[test]
    fn rk4_region_on_the_axes() {
        assert!((ray_limit(Complex64::new(0.0, 1.0)) - 8f64.sqrt()).abs() < 1e-6);
        assert!((ray_limit(Complex64::new(-1.0, 0.0)) - 2.785_293_563).abs() < 1e-6);
        // A growing mode has no stable step (to the rounding margin).
        assert!(ray_limit(Complex64::new(1.0, 0.0)) < 1e-9);
    }
}
