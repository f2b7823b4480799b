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

use crate::spectrum::lanes::{Lanes, ANCHOR_BLOCK, LANES};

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
        self.force_dft_from(m, 1, &self.grouped())[0]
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

    /// The modes as the lines sum them: conjugate pairs gone by the end of the revolution
    /// together ([`GonePair`]), every other mode alone with its amplification over the tail.
    fn grouped(&self) -> Grouped {
        let decays = self.decays();
        let gone = |i: usize| gone_by_the_end(decays[i]);
        let mut used = vec![false; self.modes.len()];
        let mut grouped = Grouped::default();
        for (i, &(a, z)) in self.modes.iter().enumerate() {
            if used[i] {
                continue;
            }
            used[i] = true;
            // The partner's ratio is the conjugate to the bit: RK4's amplification and the
            // pairs' products of conjugates are.
            let partner = (i + 1..self.modes.len()).find(|&j| {
                let w = self.modes[j].1;
                !used[j] && z.im != 0.0 && w.re == z.re && w.im == -z.im && gone(i) && gone(j)
            });
            match partner {
                Some(j) => {
                    used[j] = true;
                    grouped.pairs.push(GonePair::of(a, self.modes[j].0, z));
                }
                None => grouped.single.push((a, z, decays[i])),
            }
        }
        grouped
    }

    /// Lines first … first + count − 1 by recurrences on the unit phasors: no transcendental
    /// function per line. The phasors of the block are laid out first, [`LANES`] lines at a
    /// time (each chunk's its first line's times fixed powers, one product per chunk chained
    /// from line to line), so that the sum over the modes runs down plain arrays, lines side
    /// by side in the vector registers.
    #[inline(always)]
    fn force_dft_from(&self, first: usize, count: usize, modes: &Grouped) -> Vec<Complex64> {
        let n = self.samples;
        let len = n - self.start;
        let unit =
            |numerator: usize| Complex64::from_polar(1.0, -TAU * (numerator % n) as f64 / n as f64);
        // Line m needs w^m, w^{m·len} and w^{m·k_s}.
        let phasors_at = |m: usize| [unit(m), unit(m % n * len), unit(m % n * self.start)];
        let lanes: [[Complex64; 3]; LANES] = std::array::from_fn(phasors_at);
        let powers = [0, 1, 2].map(|i| Lanes::of(|j| lanes[j][i]));
        let stride = phasors_at(LANES);
        let mut base = phasors_at(first);
        let mut phasors = Phasors::with_capacity(count);
        let mut start_of = Vec::with_capacity(count);
        let mut lines = Vec::with_capacity(count);
        for chunk in (first..first + count).step_by(LANES) {
            let width = LANES.min(first + count - chunk);
            let [w, w_len, w_start] = [0, 1, 2].map(|i| powers[i].times(base[i]));
            // Σ_{j<len} w^{mj} of the load: (1 − w^{m·len})/(1 − w^m).
            let mean = w_len.subtracted_from_one().div(&w.subtracted_from_one());
            phasors.extend(&w, &w_len, width);
            for j in 0..width {
                lines.push(self.load * mean.get(j));
            }
            start_of.extend((0..width).map(|j| w_start.get(j)));
            for (phasor, step) in base.iter_mut().zip(&stride) {
                *phasor *= step;
            }
        }
        // Lines 0, N, 2N, …: w^m = 1, and the load's sum is len.
        for m in (first.next_multiple_of(n)..first + count).step_by(n) {
            lines[m - first] = self.load * Complex64::new(len as f64, 0.0);
        }
        let (mut sum_re, mut sum_im) = (vec![0.0; count], vec![0.0; count]);
        for (a, z, z_len) in &modes.single {
            // Σ_{j<len} (z w^m)^j, with (z w^m)^len = z^len w^{m·len}.
            phasors.add_geometric_sums(*a, *z, *z_len, (&mut sum_re, &mut sum_im));
        }
        for pair in &modes.pairs {
            phasors.add_pair_sums(pair, (&mut sum_re, &mut sum_im));
        }
        for (i, (line, start)) in lines.iter_mut().zip(start_of).enumerate() {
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
        let modes = tail.grouped();
        let mut lines = Vec::with_capacity(count);
        // Each block starts from exact unit phasors and steps through its lines by products.
        for first in (0..count).step_by(ANCHOR_BLOCK) {
            lines.extend(tail.force_dft_from(first, ANCHOR_BLOCK.min(count - first), &modes));
        }
        lines
    }
}

/// A mode's amplification over the whole tail, |zᵢ^{N − k_s}|, below which its geometric sums
/// leave out their last term: 2⁻⁶⁰, a hundredth of the rounding of the 1 it is taken from.
/// Every mode of a revolution at 10 km/h is below it (the slowest, 88 s⁻¹ over 1 s, at 10⁻³⁸).
const DIED_OUT: f64 = 8.673617379884035e-19;

/// Whether a mode of amplification `z_len` over the tail is gone by its end ([`DIED_OUT`]).
#[inline(always)]
fn gone_by_the_end(z_len: Complex64) -> bool {
    z_len.norm_sqr() < DIED_OUT * DIED_OUT
}

/// The modes of a tail grouped for its lines ([`SettledTail::grouped`]).
#[derive(Default)]
struct Grouped {
    /// Conjugate pairs gone by the end of the revolution.
    pairs: Vec<GonePair>,
    /// Every other mode: its amplitude, ratio and amplification over the tail.
    single: Vec<(Complex64, Complex64, Complex64)>,
}

/// Two modes of conjugate ratios z and z̄ and amplitudes a and b, gone by the end of the
/// revolution, summed as one: a/(1 − zu) + b/(1 − z̄u) = (c₀ − c₁u)/(1 − pu + qu²), with
/// c₀ = a + b, c₁ = a z̄ + b z, p = 2 Re z, q = |z|². One quotient where there were two.
struct GonePair {
    c0: Complex64,
    c1: Complex64,
    p: f64,
    q: f64,
}

impl GonePair {
    fn of(a: Complex64, b: Complex64, z: Complex64) -> Self {
        GonePair {
            c0: a + b,
            c1: a * z.conj() + b * z,
            p: 2.0 * z.re,
            q: z.norm_sqr(),
        }
    }
}

/// The phasors w^m, w^{m·len} and w^{2m} of a block of lines, real and imaginary parts
/// apart, in whole chunks of [`LANES`] lines (the last one's lanes past the block unused).
struct Phasors {
    re: Vec<[f64; LANES]>,
    im: Vec<[f64; LANES]>,
    len_re: Vec<[f64; LANES]>,
    len_im: Vec<[f64; LANES]>,
    square_re: Vec<[f64; LANES]>,
    square_im: Vec<[f64; LANES]>,
    /// Lines of the block.
    lines: usize,
}

impl Phasors {
    fn with_capacity(count: usize) -> Self {
        let chunks = count.div_ceil(LANES);
        let room = || Vec::with_capacity(chunks);
        Phasors {
            re: room(),
            im: room(),
            len_re: room(),
            len_im: room(),
            square_re: room(),
            square_im: room(),
            lines: 0,
        }
    }

    /// A chunk of w^m and w^{m·len} of which `width` lines are the block's, with w^{2m}.
    #[inline(always)]
    fn extend(&mut self, w: &Lanes, w_len: &Lanes, width: usize) {
        let square = w.mul(w);
        self.re.push(w.re);
        self.im.push(w.im);
        self.len_re.push(w_len.re);
        self.len_im.push(w_len.im);
        self.square_re.push(square.re);
        self.square_im.push(square.im);
        self.lines += width;
    }

    /// The block's lines of a phasor's parts.
    #[inline(always)]
    fn of<'a>(&self, parts: &'a [[f64; LANES]]) -> &'a [f64] {
        &parts.as_flattened()[..self.lines]
    }

    /// Adds a gone pair's (c₀ − c₁u)/(1 − pu + qu²) at u = w^m to each line's sum.
    #[inline(always)]
    fn add_pair_sums(&self, pair: &GonePair, (sum_re, sum_im): (&mut [f64], &mut [f64])) {
        let lines = self.lines;
        let (re, im) = (self.of(&self.re), self.of(&self.im));
        let (square_re, square_im) = (self.of(&self.square_re), self.of(&self.square_im));
        let (sum_re, sum_im) = (&mut sum_re[..lines], &mut sum_im[..lines]);
        let GonePair { c0, c1, p, q } = *pair;
        for i in 0..lines {
            let num_re = c0.re - (c1.re * re[i] - c1.im * im[i]);
            let num_im = c0.im - (c1.re * im[i] + c1.im * re[i]);
            let den_re = 1.0 - p * re[i] + q * square_re[i];
            let den_im = q * square_im[i] - p * im[i];
            let scale = 1.0 / (den_re * den_re + den_im * den_im);
            sum_re[i] += (num_re * den_re + num_im * den_im) * scale;
            sum_im[i] += (num_im * den_re - num_re * den_im) * scale;
        }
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
        let lines = self.lines;
        let (re, im) = (self.of(&self.re), self.of(&self.im));
        let (len_re, len_im) = (self.of(&self.len_re), self.of(&self.len_im));
        let (sum_re, sum_im) = (&mut sum_re[..lines], &mut sum_im[..lines]);
        if gone_by_the_end(z_len) {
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
        // Past N = 2 000 too: line N is the mean's, w^N = 1.
        let lines = tail.force_dft_lines(2_100);
        for m in [0, 1, 511, 512, 513, 1_499, 2_000, 2_001] {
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
