//! The settled tail of a revolution: once the response has died down to a linear free decay
//! after the last defect, the rest of the revolution follows in closed form.
//!
//! Near the static equilibrium the deviation of the state evolves as e = Σᵢ uᵢ ηᵢ e^{λᵢ t}
//! ([`crate::interaction::settle`]), and RK4 advances each mode by its amplification
//! R(λᵢh) = 1 + z + z²/2 + z³/6 + z⁴/24 (z = λᵢh) a step. From sample k_s on, the contact
//! force the run would have recorded is therefore
//!
//! f_k = W + Σᵢ aᵢ zᵢ^{k − k_s},  aᵢ = k_H C_δ uᵢ ηᵢ,  zᵢ = R(λᵢ h),
//!
//! to the linearisation of the Hertz spring (a relative error of ΔF/(6W) of the deviation ΔF).
//! The Hertz spring's quadratic term adds modes of the same form, one per pair of modes, of
//! ratio zᵢzⱼ ([`crate::interaction::quadratic`]): the tail to second order, which may start
//! at a few percent of W. Its part of each line of the revolution's discrete Fourier
//! transform is a geometric sum: Σ_{k=k_s}^{N−1} f_k w^{mk} with w = e^{−2πi/N}. A revolution
//! of 1 s at 10 km/h whose impact has died down after 0.05 s thus costs the 0.05 s of
//! integration and, per line, one geometric sum per mode.

use std::f64::consts::TAU;

use num_complex::Complex64;

use crate::spectrum::lanes::ANCHOR_BLOCK;

/// The closed-form rest of a revolution's contact force, from the sample the run stopped at.
#[derive(Debug, Clone, PartialEq)]
pub struct SettledTail {
    /// Index k_s of the first sample of the tail: the history holds the samples before it.
    pub start: usize,
    /// Samples N of the whole revolution.
    pub samples: usize,
    /// The static load W \[N\].
    pub load: f64,
    /// Each mode's force amplitude aᵢ at the first sample of the tail [N] and its ratio zᵢ per
    /// step (the RK4 amplification, or a product of two for the second order). Modes come in
    /// conjugate pairs, so their sum is real.
    modes: Vec<(Complex64, Complex64)>,
}

impl SettledTail {
    pub(crate) fn new(
        start: usize,
        samples: usize,
        load: f64,
        modes: Vec<(Complex64, Complex64)>,
    ) -> Self {
        SettledTail {
            start,
            samples,
            load,
            modes,
        }
    }

    /// The contact force f_k \[N\] at sample k ≥ [`SettledTail::start`].
    pub fn force(&self, k: usize) -> f64 {
        let steps = k.saturating_sub(self.start) as i32;
        let deviation: Complex64 = self.modes.iter().map(|(a, z)| a * z.powi(steps)).sum();
        self.load + deviation.re
    }

    /// The tail's part of line m of the revolution's discrete Fourier transform,
    /// Σ_{k=k_s}^{N−1} f_k e^{−2πimk/N} \[N\].
    pub fn force_dft(&self, m: usize) -> Complex64 {
        self.force_dft_from(m, 1, &self.decays())[0]
    }

    /// [`SettledTail::force_dft`] of the lines 0 … count − 1.
    pub fn force_dft_lines(&self, count: usize) -> Vec<Complex64> {
        pulp::Arch::new().dispatch(TailLines { tail: self, count })
    }

    /// Each mode's amplification over the whole tail, zᵢ^{N − k_s}.
    fn decays(&self) -> Vec<Complex64> {
        let len = (self.samples - self.start) as f64;
        self.modes.iter().map(|(_, z)| z.powf(len)).collect()
    }

    /// Lines first … first + count − 1 by recurrences on the unit phasors: no transcendental
    /// function per line. The phasors of the block are laid out first, so that the sum over
    /// the modes runs down plain arrays, lines side by side in the vector registers.
    #[inline(always)]
    fn force_dft_from(&self, first: usize, count: usize, decays: &[Complex64]) -> Vec<Complex64> {
        let n = self.samples;
        let len = n - self.start;
        let unit =
            |numerator: usize| Complex64::from_polar(1.0, -TAU * (numerator % n) as f64 / n as f64);
        // Line m needs w^m, w^{m·len} and w^{m·k_s}, each the previous line's times a step.
        let (mut w, mut w_len, mut w_start) = (
            unit(first),
            unit(first * len % n),
            unit(first * self.start % n),
        );
        let (step, step_len, step_start) = (unit(1), unit(len), unit(self.start));
        let mut phasors = Phasors::with_capacity(count);
        let mut starts = Vec::with_capacity(count);
        let mut lines = Vec::with_capacity(count);
        for m in first..first + count {
            let mean = if m.is_multiple_of(n) {
                Complex64::new(len as f64, 0.0)
            } else {
                (1.0 - w_len) / (1.0 - w)
            };
            lines.push(self.load * mean);
            phasors.push(w, w_len);
            starts.push(w_start);
            w *= step;
            w_len *= step_len;
            w_start *= step_start;
        }
        let (mut sum_re, mut sum_im) = (vec![0.0; count], vec![0.0; count]);
        for ((a, z), z_len) in self.modes.iter().zip(decays) {
            // Σ_{j<len} (z w^m)^j, with (z w^m)^len = z^len w^{m·len}.
            phasors.add_geometric_sums(*a, *z, *z_len, (&mut sum_re, &mut sum_im));
        }
        for (i, (line, start)) in lines.iter_mut().zip(starts).enumerate() {
            *line = start * (*line + Complex64::new(sum_re[i], sum_im[i]));
        }
        lines
    }
}

/// The tail's first lines, as an operation compiled for each instruction set (the sums over
/// the modes, lines side by side, take the widest registers the processor has).
struct TailLines<'a> {
    tail: &'a SettledTail,
    count: usize,
}

impl pulp::WithSimd for TailLines<'_> {
    type Output = Vec<Complex64>;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) -> Vec<Complex64> {
        let (tail, count) = (self.tail, self.count);
        let decays = tail.decays();
        let mut lines = Vec::with_capacity(count);
        // Each block starts from exact unit phasors and steps through its lines by products.
        for first in (0..count).step_by(ANCHOR_BLOCK) {
            lines.extend(tail.force_dft_from(first, ANCHOR_BLOCK.min(count - first), &decays));
        }
        lines
    }
}

/// A mode's amplification over the whole tail, |zᵢ^{N − k_s}|, below which its geometric sums
/// leave out their last term: 2⁻⁶⁰, a hundredth of the rounding of the 1 it is taken from.
/// Every mode of a revolution at 10 km/h is below it (the slowest, 88 s⁻¹ over 1 s, at 10⁻³⁸).
const DIED_OUT: f64 = 8.673617379884035e-19;

/// The phasors w^m and w^{m·len} of a block of lines, real and imaginary parts apart.
struct Phasors {
    re: Vec<f64>,
    im: Vec<f64>,
    len_re: Vec<f64>,
    len_im: Vec<f64>,
}

impl Phasors {
    fn with_capacity(count: usize) -> Self {
        Phasors {
            re: Vec::with_capacity(count),
            im: Vec::with_capacity(count),
            len_re: Vec::with_capacity(count),
            len_im: Vec::with_capacity(count),
        }
    }

    fn push(&mut self, w: Complex64, w_len: Complex64) {
        self.re.push(w.re);
        self.im.push(w.im);
        self.len_re.push(w_len.re);
        self.len_im.push(w_len.im);
    }

    /// Adds a (1 − z_len w^{m·len})/(1 − z w^m) to each line's sum (its real and imaginary
    /// parts): a/(1 − z w^m) where z_len has [`DIED_OUT`].
    #[inline(always)]
    fn add_geometric_sums(
        &self,
        a: Complex64,
        z: Complex64,
        z_len: Complex64,
        (sum_re, sum_im): (&mut [f64], &mut [f64]),
    ) {
        let lines = self.re.len();
        let (re, im) = (&self.re[..lines], &self.im[..lines]);
        let (len_re, len_im) = (&self.len_re[..lines], &self.len_im[..lines]);
        let (sum_re, sum_im) = (&mut sum_re[..lines], &mut sum_im[..lines]);
        if z_len.norm_sqr() < DIED_OUT * DIED_OUT {
            // a / (1 − z w^m): the mode is gone by the end of the revolution.
            for i in 0..lines {
                let (den_re, den_im) = one_minus_product(z, re[i], im[i]);
                let scale = 1.0 / (den_re * den_re + den_im * den_im);
                sum_re[i] += (a.re * den_re + a.im * den_im) * scale;
                sum_im[i] += (a.im * den_re - a.re * den_im) * scale;
            }
            return;
        }
        for i in 0..lines {
            let (num_re, num_im) = one_minus_product(z_len, len_re[i], len_im[i]);
            let (den_re, den_im) = one_minus_product(z, re[i], im[i]);
            let (top_re, top_im) = (a.re * num_re - a.im * num_im, a.re * num_im + a.im * num_re);
            let scale = 1.0 / (den_re * den_re + den_im * den_im);
            sum_re[i] += (top_re * den_re + top_im * den_im) * scale;
            sum_im[i] += (top_im * den_re - top_re * den_im) * scale;
        }
    }
}

/// 1 − z w for a unit phasor w = re + i im, as its real and imaginary parts.
#[inline(always)]
fn one_minus_product(z: Complex64, re: f64, im: f64) -> (f64, f64) {
    (1.0 - (z.re * re - z.im * im), -(z.re * im + z.im * re))
}

/// The amplification of a mode of rate λ over one RK4 step h: the Taylor polynomial of e^{λh}
/// to fourth order.
pub(crate) fn rk4_amplification(rate: Complex64, step: f64) -> Complex64 {
    let z = rate * step;
    1.0 + z * (1.0 + z / 2.0 * (1.0 + z / 3.0 * (1.0 + z / 4.0)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tail() -> SettledTail {
        let z = Complex64::from_polar(0.9995, 0.01);
        let a = Complex64::new(3.0, -2.0);
        SettledTail::new(
            700,
            2_000,
            100e3,
            vec![
                (a, z),
                (a.conj(), z.conj()),
                (Complex64::new(-1.5, 0.0), Complex64::new(0.99, 0.0)),
            ],
        )
    }

    #[test]
    fn the_closed_form_lines_are_the_sums_of_the_samples() {
        let tail = tail();
        let n = tail.samples;
        for m in [0, 1, 3, 17, 999, 1000] {
            let direct: Complex64 = (tail.start..n)
                .map(|k| {
                    tail.force(k) * Complex64::from_polar(1.0, -TAU * (m * k % n) as f64 / n as f64)
                })
                .sum();
            let closed = tail.force_dft(m);
            // 1300 terms of size 1e5 summed directly: rounding of about 1e-16 × 1e5 × 1300.
            assert!(
                (closed - direct).norm() < 1e-7 * 1e5,
                "line {m}: {closed} vs {direct}"
            );
        }
    }

    #[test]
    fn the_lines_by_recurrence_are_the_lines_one_by_one() {
        let tail = tail();
        let lines = tail.force_dft_lines(1_500);
        for m in [0, 1, 511, 512, 513, 1_499] {
            let exact = tail.force_dft(m);
            // Up to 511 products of unit phasors since the block's exact start.
            assert!(
                (lines[m] - exact).norm() <= 1e-10 * exact.norm().max(1.0),
                "line {m}"
            );
        }
    }

    #[test]
    fn a_mode_gone_by_the_end_leaves_out_its_last_term_to_rounding() {
        // 0.98^2200 = 5e-20 over the tail of 2 200 samples; no load, so that the lines are
        // the modes' alone.
        let z = Complex64::from_polar(0.98, 0.03);
        let a = Complex64::new(3.0, -2.0);
        let tail = SettledTail::new(800, 3_000, 0.0, vec![(a, z), (a.conj(), z.conj())]);
        assert!(tail.decays()[0].norm() < DIED_OUT);
        let lines = tail.force_dft_lines(1_200);
        let n = tail.samples;
        for m in [0, 1, 17, 511, 1_199] {
            let direct: Complex64 = (tail.start..n)
                .map(|k| {
                    tail.force(k) * Complex64::from_polar(1.0, -TAU * (m * k % n) as f64 / n as f64)
                })
                .sum();
            // Rounding: the phasors stepped by up to 511 products, 1e-13 of the sum of the
            // terms' sizes (some 200; 3e-14 of it is the largest error found).
            let sizes: f64 = (tail.start..n).map(|k| tail.force(k).abs()).sum();
            assert!(
                (lines[m] - direct).norm() < 1e-13 * sizes,
                "line {m}: {} vs {direct}",
                lines[m]
            );
        }
    }

    #[test]
    fn the_force_is_real_and_starts_at_the_deviation() {
        let tail = tail();
        assert_eq!(tail.force(tail.start), 100e3 + 2.0 * 3.0 - 1.5);
    }

    #[test]
    fn the_amplification_is_rk4_on_a_linear_mode() {
        // One RK4 step of y' = λy from y = 1, written out.
        let (rate, h) = (Complex64::new(-300.0, 4e4), 5e-6);
        let k1 = rate;
        let k2 = rate * (1.0 + 0.5 * h * k1);
        let k3 = rate * (1.0 + 0.5 * h * k2);
        let k4 = rate * (1.0 + h * k3);
        let step = 1.0 + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        assert!((rk4_amplification(rate, h) - step).norm() < 1e-15);
    }
}
