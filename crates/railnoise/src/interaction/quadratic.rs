//! The settled tail to second order in the Hertz spring's non-linearity.
//!
//! The first-order tail ([`crate::interaction::tail`]) follows the linearised system; its force
//! errs by the spring's quadratic term κd², κ = f''(δ_s)/2 = k_t/(4δ_s), a fraction ΔF/(6W) of
//! a deviation ΔF. Along the tail that term is known: with the linear compression deviation
//! d₁(τ) = Σᵢ cᵢ e^{λᵢτ} (cᵢ = aᵢ/k_t, aᵢ the modes' force amplitudes),
//! κd₁² = κ Σᵢⱼ cᵢcⱼ e^{(λᵢ+λⱼ)τ}. Added in the contact spring of the linearised system from
//! τ = 0 (the tail's start, where the state is exact), it drives each mode p by
//! ξ̇_p = λ_p ξ_p + γ_p κd₁² (γ = U⁻¹g, g the column by which the contact force enters ẏ), so
//! that the force's second-order part is again a sum of exponentials:
//!
//! ΔF₂(τ) = Σᵢⱼ κcᵢcⱼ G(μᵢⱼ) e^{μᵢⱼτ} − Σ_p r_p κ Σᵢⱼ cᵢcⱼ/(μᵢⱼ − λ_p) e^{λ_pτ},  μᵢⱼ = λᵢ + λⱼ,
//!
//! with r_p = w_p γ_p (w_p = k_t C_δ u_p, the force of mode p) and G(s) = 1 + Σ_p r_p/(s − λ_p)
//! the contact force per unit force added in the spring. G(0) = 0: statically the wheel
//! carries W whatever the spring adds.
//!
//! What is left is of third order. For a bound B = εW on the linear deviation
//! (|x| ≤ 2ε/3 of x = d/δ_s), the Hertz spring's cubic term is at most ε²/54 of the deviation
//! and the quadratic term's cross product with the second-order motion at most A′ε²/18,
//! A′ = sup_ω |G(iω) − 1| (both in the mean square over the tail). Both pass through the same
//! dynamics as the first-order tail's neglected κd₁², which is ε/6 of the deviation: so the
//! second-order tail may start at the ε₂ where ε₂²(1/54 + A′/18) equals the first-order tail's
//! ε₁/6 at ε₁ = [`CLOSED_FORM_TAIL_FRACTION`]. For the paper's systems that is 3–4 % of W
//! instead of 0.1 %: the run stops some 30 ms of the slowest mode's decay earlier.

use num_complex::Complex64;

use crate::interaction::settle::{CLOSED_FORM_TAIL_FRACTION, LINEAR_TAIL_FRACTION};
use crate::interaction::CoupledSystem;

/// A pair rate this close to a mode's rate (relative) would need a secular term τe^{λτ},
/// which a sum of geometric sequences cannot hold: such a system keeps the first-order tail.
const DEGENERATE_GAP: f64 = 1e-6;

/// Pair terms are left out, smallest first, while the sum of their root-mean-square sizes
/// over the tail stays below this fraction of the error the first-order tail accepts
/// (ε₁/6 of its deviation): a tenth of the tolerance the tail already spends.
const OMITTED_SHARE: f64 = 0.1;

/// The second-order part of a settled tail: what the linearised system needs to know of the
/// Hertz spring and of how a force added in it moves the modes.
#[derive(Debug, Clone)]
pub(crate) struct QuadraticTail {
    /// κ = f''(δ_s)/2 [N/m²]: the spring's force is W + k_t d + κd² + … at a compression
    /// deviation d.
    curvature: f64,
    /// k_t [N/m].
    stiffness: f64,
    /// r_p = w_p γ_p [1/s]: the residues of G(s) − 1.
    residues: Vec<Complex64>,
    /// The largest bound on the linear deviation, as a fraction of W, from which the
    /// second-order tail is as exact as the first-order one at [`CLOSED_FORM_TAIL_FRACTION`].
    trusted_fraction: f64,
}

impl QuadraticTail {
    /// The second-order tail of a system whose modes have `rates` λ_p, force weights
    /// w_p = k_t C_δ u_p and left eigenvectors `left` (rows of U⁻¹).
    pub(crate) fn new(
        system: &CoupledSystem,
        rates: &[Complex64],
        force: &[Complex64],
        left: &[Vec<Complex64>],
    ) -> Self {
        let load = system.static_load;
        let stiffness = system.contact_stiffness(load);
        let input = contact_force_column(system);
        let residues: Vec<Complex64> = left
            .iter()
            .zip(force)
            .map(|(row, w)| {
                w * row
                    .iter()
                    .zip(&input)
                    .map(|(l, g)| l * g)
                    .sum::<Complex64>()
            })
            .collect();
        // f = C δ^{3/2}: f'' = k_t/(2δ_s). A linear spring has none, and no third order.
        let (curvature, trusted_fraction) = match system.contact.hertz() {
            Some(_) => {
                let cross = peak_added_response(&residues, rates);
                let first_order_error = CLOSED_FORM_TAIL_FRACTION / 6.0;
                let fraction = (first_order_error / (1.0 / 54.0 + cross / 18.0)).sqrt();
                (
                    stiffness / (4.0 * system.contact_compression(load)),
                    fraction.clamp(CLOSED_FORM_TAIL_FRACTION, LINEAR_TAIL_FRACTION),
                )
            }
            None => (0.0, LINEAR_TAIL_FRACTION),
        };
        QuadraticTail {
            curvature,
            stiffness,
            residues,
            trusted_fraction,
        }
    }

    /// The bound on the deviation, as a fraction of W, below which the tail may start.
    pub(crate) fn trusted_fraction(&self) -> f64 {
        self.trusted_fraction
    }

    /// G(s) = 1 + Σ_p r_p/(s − λ_p): the contact force per unit force added in the spring.
    #[cfg(test)]
    pub(crate) fn added_force_response(&self, s: Complex64, rates: &[Complex64]) -> Complex64 {
        1.0 + added_response(&self.residues, rates, s)
    }

    /// The tail's modes to second order: the first-order modes (aᵢ, zᵢ) with their amplitudes
    /// corrected, then one mode per pair of them, of amplitude κcᵢcⱼG(μᵢⱼ) and ratio zᵢzⱼ per
    /// step (the square of the sampled first-order tail). `None` if a pair rate meets a mode's
    /// rate ([`DEGENERATE_GAP`]).
    pub(crate) fn modes(
        &self,
        first: &[(Complex64, Complex64)],
        rates: &[Complex64],
    ) -> Option<Vec<(Complex64, Complex64)>> {
        let compression: Vec<Complex64> = first.iter().map(|(a, _)| a / self.stiffness).collect();
        let mut linear: Vec<(Complex64, Complex64)> = first.to_vec();
        let mut pairs = Vec::with_capacity(first.len() * (first.len() + 1) / 2);
        for i in 0..first.len() {
            for j in i..first.len() {
                let both = if i == j { 1.0 } else { 2.0 };
                let forcing = both * self.curvature * compression[i] * compression[j];
                let rate = rates[i] + rates[j];
                let mut response = Complex64::new(1.0, 0.0);
                for (p, (residue, mode_rate)) in self.residues.iter().zip(rates).enumerate() {
                    let gap = rate - mode_rate;
                    // Squared: no square root for each of the pairs' modes.
                    if gap.norm_sqr() <= DEGENERATE_GAP * DEGENERATE_GAP * mode_rate.norm_sqr() {
                        return None;
                    }
                    let share = residue / gap;
                    response += share;
                    linear[p].0 -= forcing * share;
                }
                pairs.push((forcing * response, first[i].1 * first[j].1));
            }
        }
        let budget = OMITTED_SHARE * CLOSED_FORM_TAIL_FRACTION / 6.0 * rms_size(first);
        linear.extend(without_the_smallest(pairs, budget));
        Some(linear)
    }
}

/// The column g of ∂ẏ/∂f: the contact force decelerates the contact mass and loads the
/// track through B (eq. 8).
fn contact_force_column(system: &CoupledSystem) -> Vec<Complex64> {
    let n = system.mass_count();
    let mut column = vec![Complex64::new(0.0, 0.0); system.state_len()];
    column[2 * n - 1] = Complex64::new(-1.0 / system.wheel.masses[n - 1], 0.0);
    for (j, b) in system.track.b().iter().enumerate() {
        column[2 * n + j] = Complex64::new(*b, 0.0);
    }
    column
}

/// Σ_p r_p/(s − λ_p).
fn added_response(residues: &[Complex64], rates: &[Complex64], s: Complex64) -> Complex64 {
    residues.iter().zip(rates).map(|(r, l)| r / (s - l)).sum()
}

/// A′ = sup_ω |G(iω) − 1|, on a grid fine against the modes' half-power widths (a ratio of
/// 1.005 between frequencies, and each mode's own frequency).
fn peak_added_response(residues: &[Complex64], rates: &[Complex64]) -> f64 {
    let slowest = rates.iter().map(|l| l.norm()).fold(f64::INFINITY, f64::min);
    let fastest = rates.iter().map(|l| l.norm()).fold(0.0, f64::max);
    let (lowest, highest) = (1e-2 * slowest, 1e2 * fastest);
    let points = ((highest / lowest).ln() / 1.005f64.ln()).ceil() as usize;
    let grid = (0..=points).map(|k| lowest * 1.005f64.powi(k as i32));
    let own = rates.iter().map(|l| l.im.abs());
    std::iter::once(0.0)
        .chain(grid)
        .chain(own)
        .map(|omega| added_response(residues, rates, Complex64::new(0.0, omega)).norm())
        .fold(0.0, f64::max)
}

/// The root-mean-square size over the tail, (Σ_k f_k²)^{1/2}, of the first-order deviation
/// f_k = Σᵢ aᵢ zᵢ^k (real: its modes come in conjugate pairs), summed in closed form.
fn rms_size(modes: &[(Complex64, Complex64)]) -> f64 {
    let square: Complex64 = modes
        .iter()
        .flat_map(|(a, z)| modes.iter().map(move |(b, w)| a * b / (1.0 - z * w)))
        .sum();
    square.re.max(0.0).sqrt()
}

/// The pairs but the smallest, left out while the sum of their sizes |b|/(1 − |z|²)^{1/2}
/// stays within `budget`. A pair and its conjugate have the same size to rounding, and are
/// kept or left out together, so that the tail stays real.
fn without_the_smallest(
    pairs: Vec<(Complex64, Complex64)>,
    budget: f64,
) -> impl Iterator<Item = (Complex64, Complex64)> {
    let size = |(b, z): &(Complex64, Complex64)| b.norm() / (1.0 - z.norm_sqr()).sqrt();
    // Each size once, not at every comparison of the sort.
    let mut sized: Vec<(f64, (Complex64, Complex64))> =
        pairs.into_iter().map(|pair| (size(&pair), pair)).collect();
    sized.sort_by(|p, q| p.0.total_cmp(&q.0));
    let mut omitted = 0.0;
    let mut kept = sized
        .iter()
        .position(|&(size, _)| {
            omitted += size;
            omitted > budget
        })
        .unwrap_or(sized.len());
    // Sizes equal to 1e-9 are one conjugate pair (their terms are summed in other orders).
    let same = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.max(b);
    while kept > 0 && kept < sized.len() && same(sized[kept - 1].0, sized[kept].0) {
        kept -= 1;
    }
    sized.into_iter().skip(kept).map(|(_, pair)| pair)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{ContactLaw, HertzContact};
    use crate::interaction::settle::SettleBound;
    use crate::track::RationalReceptance;
    use crate::wheel::LumpedWheel;

    fn system(wheel: LumpedWheel, load: f64) -> CoupledSystem {
        CoupledSystem::new(
            wheel,
            RationalReceptance::wu_thompson_2002().state_space(),
            HertzContact::default(),
            load,
        )
        .unwrap()
    }

    fn bound(system: &CoupledSystem) -> SettleBound {
        SettleBound::new(system, &system.static_state().unwrap()).unwrap()
    }

    /// A state near equilibrium: the contact mass pushed into the spring by `push` [m].
    fn pushed(system: &CoupledSystem, push: f64) -> Vec<f64> {
        let mut y = system.static_state().unwrap();
        y[system.mass_count() - 1] += push;
        y
    }

    #[test]
    fn a_force_added_in_the_spring_is_carried_statically_by_the_wheel() {
        for wheel in [LumpedWheel::two_mass(), LumpedWheel::three_mass()] {
            let system = system(wheel, 50e3);
            let bound = bound(&system);
            let (quadratic, rates) = bound.quadratic();
            // At ω = 0 the spring's extra force only moves the masses: the contact force stays W
            // (rounding of residues of size |λ| up to 1e5 summed to zero). At 10⁸ rad/s the masses
            // cannot follow and the spring's force is the contact force.
            let at = |omega: f64| quadratic.added_force_response(Complex64::new(0.0, omega), rates);
            assert!(at(0.0).norm() < 1e-9, "{}", at(0.0));
            assert!((at(1e8) - 1.0).norm() < 1e-3, "{}", at(1e8));
        }
    }

    #[test]
    fn the_paper_systems_start_their_tail_at_a_few_percent_of_the_load() {
        for wheel in [LumpedWheel::two_mass(), LumpedWheel::three_mass()] {
            for load in [25e3, 50e3, 100e3] {
                let system = system(wheel.clone(), load);
                let fraction = bound(&system).quadratic().0.trusted_fraction();
                // ε₂² (1/54 + A′/18) = 10⁻³/6 with A′ ≥ 1 (G − 1 = −1 at ω = 0) gives at
                // most 4.7 %; the first-order tail's 0.1 % is the floor.
                assert!(
                    (0.01..=0.047).contains(&fraction),
                    "{} masses, {load} N: {fraction}",
                    system.mass_count()
                );
            }
        }
    }

    #[test]
    fn the_second_order_tail_starts_at_the_spring_force_to_second_order() {
        let system = system(LumpedWheel::two_mass(), 100e3);
        let bound = bound(&system);
        let (quadratic, rates) = bound.quadratic();
        // 0.3 µm into a spring compressed 48 µm: ΔF ≈ 1 % of W.
        let first = bound.first_order_modes(&pushed(&system, 0.3e-6), 5e-6);
        let modes = quadratic.modes(&first, rates).unwrap();
        let linear: f64 = first.iter().map(|(a, _)| a.re).sum();
        let second: f64 = modes.iter().map(|(a, _)| a.re).sum();
        let d = linear / quadratic.stiffness;
        let expected = linear + quadratic.curvature * d * d;
        // At τ = 0 the second-order motion has not begun: only the spring's κd² is added. The
        // pairs left out are at most the budget in size; the rest is rounding of terms of 1e3 N.
        let budget = OMITTED_SHARE * CLOSED_FORM_TAIL_FRACTION / 6.0 * rms_size(&first);
        assert!(
            (second - expected).abs() <= budget + 1e-9,
            "{second} vs {expected} (first order {linear})"
        );
        assert!((second - linear).abs() > 1e-3 * linear.abs() / 6.0);
    }

    #[test]
    fn the_pairs_left_out_leave_the_tail_real() {
        let system = system(LumpedWheel::three_mass(), 25e3);
        let bound = bound(&system);
        let (quadratic, rates) = bound.quadratic();
        for push in (1..=200).map(|i| f64::from(i) * 0.01e-6) {
            let first = bound.first_order_modes(&pushed(&system, push), 5e-6);
            let modes = quadratic.modes(&first, rates).unwrap();
            // Every mode's conjugate is there: the sum is real at every step (to rounding of
            // terms up to some 1e3 N). Cut by size alone, the pairs of a 0.03 µm push were
            // split, and the force had 5e-5 N of imaginary part.
            for k in [0, 1, 7, 100] {
                let f: Complex64 = modes.iter().map(|(a, z)| a * z.powi(k)).sum();
                assert!(f.im.abs() < 1e-9, "{push} m, step {k}: {f}");
            }
            assert!(modes.len() > first.len(), "{push} m: no pairs kept");
        }
    }

    #[test]
    fn a_linear_spring_needs_no_second_order() {
        let system = system(LumpedWheel::two_mass(), 100e3)
            .with_contact_law(ContactLaw::Linear { stiffness: 1.5e9 })
            .unwrap();
        let bound = bound(&system);
        let (quadratic, rates) = bound.quadratic();
        assert_eq!(quadratic.trusted_fraction(), LINEAR_TAIL_FRACTION);
        let first = bound.first_order_modes(&pushed(&system, 0.3e-6), 5e-6);
        assert_eq!(quadratic.modes(&first, rates).unwrap(), first);
    }
}
