//! The longer step of the free decay: after the last defect, a run whose history is only for
//! spectra steps through the ringing down of the impact at a multiple of its step.
//!
//! The band levels ask for a step of 0.05/f_u (4.46 µs up to the 10 kHz band) because of
//! where the force is not smooth: the kinks of x₀ and the moments contact is lost and
//! regained, where f ∝ δ^{3/2} (`docs/performance.md`). After the last defect x₀ is at rest,
//! and while the force stays clear of zero the response is a smooth sum of the system's
//! modes, which RK4 follows to the peak-force accuracy at a step H with |λ_max| H ≤
//! [`STEP_PER_INVERSE_OMEGA`], the automatic step's own rule (`interaction::time_step`). The
//! force at the steps a long step passes over is the cubic Hermite interpolant of its ends,
//! exact to order four in H as RK4 is. A long step is not taken from a force below
//! [`LONG_STEP_FORCE_FLOOR`] of W, nor kept if its end or its cubic comes below it, so contact
//! is never lost within one.

use num_complex::Complex64;

use crate::interaction::hermite::{Cubic, Knot};
use crate::interaction::STEP_PER_INVERSE_OMEGA;

/// Fraction of W below which the force is too near loss of contact for a long step.
pub const LONG_STEP_FORCE_FLOOR: f64 = 0.05;

/// How a run with a closed-form tail steps through the free decay.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct DecayStep {
    /// The long step H as a multiple m of the run's step h.
    pub multiple: usize,
}

impl DecayStep {
    /// The long step for a run at step h [s] of a system whose modes, at the static load,
    /// have the rates λᵢ; `None` where it would not be two steps or more.
    pub(crate) fn new(rates: &[Complex64], step: f64) -> Option<Self> {
        let fastest = rates.iter().map(|l| l.norm()).fold(0.0, f64::max);
        let multiple = (STEP_PER_INVERSE_OMEGA / (fastest * step)).floor();
        // Without modes (or with a step of zero) there is no rule to size a long step by.
        (multiple >= 2.0 && multiple.is_finite()).then_some(DecayStep {
            multiple: multiple as usize,
        })
    }

    /// The cubic of the force [N] between the ends of a long step, given at both ends with
    /// its rate, if it stays above the floor for a load W [N] throughout.
    #[inline(always)]
    pub(crate) fn cubic_above_floor(a: Knot, b: Knot, load: f64) -> Option<Cubic> {
        let floor = LONG_STEP_FORCE_FLOOR * load;
        let cubic = Cubic::new(a, b);
        // The cubic is the ends' values weighted by h₀₀, h₀₁ ∈ [0, 1] (summing to 1) plus
        // their rates times the span weighted by |h₁₀|, |h₁₁| ≤ 4/27: a bound that spares
        // locating the minimum on almost every long step.
        let span = b.time - a.time;
        let lowest = a.value.min(b.value) - 4.0 / 27.0 * span * (a.rate.abs() + b.rate.abs());
        let above = lowest >= floor || (b.value >= floor && cubic.minimum().1 >= floor);
        above.then_some(cubic)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_long_step_is_the_largest_multiple_within_the_rule() {
        // The paper's 100 kN system: modes of 54.5 Hz … 7.4 kHz, |λ| up to 46 700 s⁻¹.
        let rates = [
            Complex64::new(-88.2, 342.0),
            Complex64::new(-367.0, 1468.0),
            Complex64::new(-2264.0, 5330.0),
            Complex64::new(-15_027.0, 44_240.0),
        ];
        let fastest = rates[3].norm();
        let step = 4.46e-6;
        let long = DecayStep::new(&rates, step).unwrap().multiple as f64 * step;
        assert!(long * fastest <= STEP_PER_INVERSE_OMEGA);
        assert!((long + step) * fastest > STEP_PER_INVERSE_OMEGA);
        // A step already more than half the rule's leaves nothing to gain.
        assert_eq!(DecayStep::new(&rates, 0.3 / fastest), None);
        assert_eq!(DecayStep::new(&[], step), None);
    }

    #[test]
    fn a_cubic_that_dips_to_the_floor_is_refused() {
        let load = 100e3;
        let knot = |time, value, rate| Knot { time, value, rate };
        let high = knot(1e-5, 0.6 * load, 0.0);
        assert!(DecayStep::cubic_above_floor(knot(0.0, 0.5 * load, 0.0), high, load).is_some());
        // Both ends above the floor, falling fast at the first and rising at the second.
        let (falling, rising) = (-0.05 * load / 2e-6, 0.05 * load / 2e-6);
        let a = knot(0.0, 0.08 * load, falling);
        let b = knot(1e-5, 0.08 * load, rising);
        assert!(DecayStep::cubic_above_floor(a, b, load).is_none());
        // An end below the floor.
        let low = knot(1e-5, 0.04 * load, 0.0);
        assert!(DecayStep::cubic_above_floor(knot(0.0, 0.5 * load, 0.0), low, load).is_none());
    }
}
