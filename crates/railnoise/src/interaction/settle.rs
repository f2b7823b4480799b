//! Knowing when the response has died away, so that a summary-only run can stop early.
//!
//! Near the static equilibrium the system is linear: a deviation e from it evolves as
//! e(t) = Σᵢ uᵢ ηᵢ e^{λᵢ t}, with modal amplitudes η = U⁻¹ e. The contact force then deviates
//! from W by k_H C_δ e(t), bounded for all later time by B = Σᵢ |k_H C_δ uᵢ| |ηᵢ| because every
//! Re λᵢ < 0. Once B is below half the distance from W to the peak and to the minimum force
//! found so far (and below 5 % of W, where the Hertz spring is linear to 1 % of the bound), the
//! rest of the revolution can change neither, and contact cannot be lost again: the summary
//! is that of the whole revolution. A response smaller than 2e-6 W is followed until
//! B < 1e-6 W, which then bounds the error of its summary.

use faer::linalg::solvers::Solve;
use faer::Mat;
use num_complex::Complex64;

use crate::interaction::kernel::MAX_STATES;
use crate::interaction::quadratic::QuadraticTail;
use crate::interaction::tail::{rk4_amplification, SettledTail};
use crate::interaction::CoupledSystem;

/// A run may always stop once the force can no longer stray from W by this fraction of W.
pub const SETTLED_FORCE_FRACTION: f64 = 1e-6;

/// Largest bound, as a fraction of W, at which the linearised tail is trusted.
pub const LINEAR_TAIL_FRACTION: f64 = 0.05;

/// Largest bound, as a fraction of W, at which a run's force is continued in closed form
/// ([`SettledTail`]) to first order. The Hertz spring's second-order term is ΔF/(6W) of a
/// deviation ΔF, so at 1e-3 W the tail's force is exact to 1.7e-4 of itself and its part of
/// any band's mean square to 3.3e-4: 0.0015 dB were the tail a band's whole content. The
/// tail to second order (`interaction::quadratic`) is held to the same error and starts
/// earlier, at 3–4.5 % of W for the paper's systems; this fraction is where a system whose
/// second order has no closed form stops.
pub const CLOSED_FORM_TAIL_FRACTION: f64 = 1e-3;

/// The modal bound on the future contact-force deviation.
#[derive(Debug, Clone)]
pub(crate) struct SettleBound {
    equilibrium: Vec<f64>,
    /// Rows of U⁻¹: modal amplitude i is `left[i] · e`.
    left: Vec<Vec<Complex64>>,
    /// k_H C_δ uᵢ for each mode: the force of a unit modal amplitude.
    force: Vec<Complex64>,
    /// |k_H C_δ uᵢ| for each mode.
    weight: Vec<f64>,
    /// The modes' rates λᵢ [1/s].
    rates: Vec<Complex64>,
    /// The static load W [N].
    load: f64,
    /// The tail's second-order part.
    quadratic: QuadraticTail,
}

impl SettleBound {
    /// Prepares the bound for a system; `None` if its eigenvectors are not usable (then the run
    /// simply goes on to the end of the revolution).
    pub(crate) fn new(system: &CoupledSystem, equilibrium: &[f64]) -> Option<Self> {
        // Eigenvectors of the balanced matrix B = D⁻¹ A D, mapped back: U = D V.
        let (matrix, scale) = system.balanced_matrix(system.static_load);
        let eigen = matrix.eigen().ok()?;
        let len = matrix.nrows();
        let u = Mat::<Complex64>::from_fn(len, len, |i, j| eigen.U()[(i, j)] * scale[i]);
        if eigen.S().column_vector().iter().any(|l| l.re >= 0.0) {
            return None;
        }
        let identity = Mat::<Complex64>::from_fn(len, len, |i, j| {
            Complex64::new(if i == j { 1.0 } else { 0.0 }, 0.0)
        });
        let inverse = u.partial_piv_lu().solve(&identity);
        let finite = (0..len).all(|i| (0..len).all(|j| inverse[(i, j)].norm().is_finite()));
        if !finite {
            return None;
        }
        let n = system.mass_count();
        let k_contact = system.contact_stiffness(system.static_load);
        let force: Vec<Complex64> = (0..len)
            .map(|i| {
                let rail: Complex64 = (0..system.track.order())
                    .map(|j| u[(2 * n + j, i)] * system.track.c()[j])
                    .sum();
                k_contact * (u[(n - 1, i)] - rail)
            })
            .collect();
        let weight = force.iter().map(|f| f.norm()).collect();
        let left: Vec<Vec<Complex64>> = (0..len)
            .map(|i| (0..len).map(|j| inverse[(i, j)]).collect())
            .collect();
        let rates: Vec<Complex64> = eigen.S().column_vector().iter().copied().collect();
        let quadratic = QuadraticTail::new(system, &rates, &force, &left);
        Some(SettleBound {
            equilibrium: equilibrium.to_vec(),
            left,
            force,
            weight,
            rates,
            load: system.static_load,
            quadratic,
        })
    }

    /// Whether, from state y on, the contact force can no longer exceed `peak` [N] nor fall
    /// below `minimum` [N].
    pub(crate) fn settled(&self, y: &[f64], peak: f64, minimum: f64) -> bool {
        self.settled_within(y, peak, minimum, LINEAR_TAIL_FRACTION)
    }

    /// As [`SettleBound::settled`], with the bound also below `linear_fraction` of W.
    fn settled_within(&self, y: &[f64], peak: f64, minimum: f64, linear_fraction: f64) -> bool {
        self.within(&self.amplitudes(y), peak, minimum, linear_fraction)
    }

    /// [`SettleBound::settled_within`] of the modal amplitudes η of a state.
    fn within(&self, amplitudes: &[Complex64], peak: f64, minimum: f64, fraction: f64) -> bool {
        let load = self.load;
        let margin = (0.5 * (peak - load))
            .min(0.5 * (load - minimum))
            .min(fraction * load);
        let bound: f64 = (amplitudes.iter().zip(&self.weight))
            // |η| without hypot's care for overflow: η is a deviation of metres and m/s.
            .map(|(eta, w)| w * eta.norm_sqr().sqrt())
            .sum();
        bound < (SETTLED_FORCE_FRACTION * load).max(margin)
    }

    /// The closed-form rest of a revolution of `samples` steps of `step` [s] from sample
    /// `start` at state y, if from y on the force can change neither `peak` nor `minimum` [N]
    /// and the tail is exact to the error the first-order tail accepts at
    /// [`CLOSED_FORM_TAIL_FRACTION`]: to second order ([`QuadraticTail`]) from its trusted
    /// fraction of W, to first order from [`CLOSED_FORM_TAIL_FRACTION`] where the second order
    /// has no closed form.
    pub(crate) fn tail(
        &self,
        y: &[f64],
        peak: f64,
        minimum: f64,
        start: usize,
        samples: usize,
        step: f64,
    ) -> Option<SettledTail> {
        let amplitudes = self.amplitudes(y);
        if !self.within(
            &amplitudes,
            peak,
            minimum,
            self.quadratic.trusted_fraction(),
        ) {
            return None;
        }
        let first = self.modes_of(&amplitudes, step);
        let modes = match self.quadratic.modes(&first, &self.rates) {
            Some(modes) => modes,
            None if self.within(&amplitudes, peak, minimum, CLOSED_FORM_TAIL_FRACTION) => first,
            None => return None,
        };
        Some(SettledTail::new(start, samples, self.load, modes))
    }

    /// The first-order tail's modes from state y: each mode's force amplitude aᵢ and its RK4
    /// amplification zᵢ per step of `step` [s].
    #[cfg(test)]
    pub(crate) fn first_order_modes(&self, y: &[f64], step: f64) -> Vec<(Complex64, Complex64)> {
        self.modes_of(&self.amplitudes(y), step)
    }

    /// The first-order modes (aᵢ, zᵢ) of the modal amplitudes η of a state.
    fn modes_of(&self, amplitudes: &[Complex64], step: f64) -> Vec<(Complex64, Complex64)> {
        (amplitudes.iter().zip(&self.force).zip(&self.rates))
            .map(|((eta, force), rate)| (force * eta, rk4_amplification(*rate, step)))
            .collect()
    }

    /// The second-order part of the tail and the modes' rates λᵢ, for the tests.
    #[cfg(test)]
    pub(crate) fn quadratic(&self) -> (&QuadraticTail, &[Complex64]) {
        (&self.quadratic, &self.rates)
    }

    /// The modes' rates λᵢ [1/s] at the static load.
    pub(crate) fn rates(&self) -> &[Complex64] {
        &self.rates
    }

    /// The modal amplitudes η = U⁻¹ (y − y_static), on the stack: a run checks them every
    /// few dozen steps.
    fn amplitudes(&self, y: &[f64]) -> Modal {
        let mut deviation = [0.0; MAX_STATES];
        for (i, e) in self.equilibrium.iter().enumerate() {
            deviation[i] = y[i] - e;
        }
        let mut eta = [Complex64::new(0.0, 0.0); MAX_STATES];
        for (eta, row) in eta.iter_mut().zip(&self.left) {
            *eta = row.iter().zip(&deviation).map(|(l, d)| l * d).sum();
        }
        Modal {
            eta,
            len: self.left.len(),
        }
    }
}

/// Modal amplitudes of a state.
struct Modal {
    eta: [Complex64; MAX_STATES],
    len: usize,
}

impl std::ops::Deref for Modal {
    type Target = [Complex64];
    fn deref(&self) -> &[Complex64] {
        &self.eta[..self.len]
    }
}
