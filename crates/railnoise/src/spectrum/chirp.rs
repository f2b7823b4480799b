//! The first lines of a long period's discrete Fourier transform from a short record: the
//! chirp-z transform (Bluestein).
//!
//! A sweep's point records its force up to where the settled tail takes over and x₀ up to the
//! end of the defect: at 10 km/h some 10⁴ samples of a period of N = 2.35·10⁵, of whose lines
//! only the K ≈ 1.2·10⁴ below the highest band are wanted. With mk = (m² + k² − (m − k)²)/2,
//!
//! X_m = Σ_{k<M} x_k W^{mk} = W^{m²/2} Σ_k (x_k W^{k²/2}) W^{−(m−k)²/2},  W = e^{−2πi/N},
//!
//! a convolution of the record, times the chirp W^{k²/2}, with the conjugate chirp: three
//! complex transforms of a length L ≥ M + K − 1 instead of a real one of N. L is taken from a
//! short ladder (2^a times 1, 5/4, 3/2 or 7/4), so that the plans of one thread serve every
//! speed of a sweep, where each N would need its own.

use std::cell::RefCell;
use std::f64::consts::PI;

use num_complex::Complex64;
use rustfft::FftPlanner;

/// Chirp values between two exact ones: the products in between round by some 1e-16 each.
const ANCHOR_EVERY: usize = 64;

thread_local! {
    /// This thread's planner (it keeps every plan it made), its last chirp and filter, and the
    /// transform's buffers.
    static CHIRP: RefCell<(FftPlanner<f64>, Buffers)> = RefCell::new((FftPlanner::new(), Buffers::default()));
}

#[derive(Default)]
struct Buffers {
    signal: Vec<Complex64>,
    /// W^{j²/2} for the period of `chirp_samples` samples, j = 0 … len − 1.
    chirp: Vec<Complex64>,
    chirp_samples: usize,
    /// The transformed filter for (N, lines, L): the force and x₀ of one revolution share it.
    filter: Vec<Complex64>,
    filter_key: (usize, usize, usize),
    scratch: Vec<Complex64>,
}

/// The length L of the chirp transform of `recorded` samples to `lines` lines.
pub(crate) fn length(recorded: usize, lines: usize) -> usize {
    let least = (recorded + lines).saturating_sub(1).max(1);
    let power = least.next_power_of_two();
    [
        power / 2 + power / 8,
        power / 2 + power / 4,
        power / 2 + 3 * power / 8,
        power,
    ]
    .into_iter()
    .find(|&l| l >= least)
    .unwrap_or(power)
}

/// Lines 0 … `lines` − 1 of the N-point transform Σ_k x_k e^{−2πimk/N} of a period of
/// `samples` = N whose first samples are `recorded` and the rest zero, by transforms of
/// `length` points (at least [`length`] of the record and lines).
///
/// The filter's transform depends on N, the lines and L alone (it holds the conjugate chirp
/// for every record L can take), so that records transformed alike share it, and the result
/// is the same to the bit whether it was kept from the call before or not.
pub(crate) fn first_lines(
    recorded: &[f64],
    samples: usize,
    lines: usize,
    length: usize,
) -> Vec<Complex64> {
    let (m, k, l) = (recorded.len(), lines, length);
    if m == 0 || k == 0 {
        return vec![Complex64::new(0.0, 0.0); k];
    }
    debug_assert!(l >= m + k - 1, "{l} points for {m} samples and {k} lines");
    CHIRP.with(|cell| {
        let (planner, buffers) = &mut *cell.borrow_mut();
        let Buffers {
            signal,
            chirp,
            chirp_samples,
            filter,
            filter_key,
            scratch,
        } = buffers;
        // The inverse transform is the forward one of the conjugate, conjugated: one plan per
        // length, whose twiddles (16 bytes a point) are fresh pages the first time.
        let forward = planner.plan_fft_forward(l);
        scratch.resize(forward.get_inplace_scratch_len(), Complex64::new(0.0, 0.0));
        // Records of up to L − K + 1 samples fit; the filter covers them all.
        let longest = l + 1 - k;
        extend_chirp(chirp, chirp_samples, k.max(longest), samples);
        if *filter_key != (samples, k, l) {
            // W^{−j²/2} for j = −(L − K) … K − 1, placed circularly.
            filter.clear();
            filter.extend(chirp[..k].iter().map(|c| c.conj()));
            filter.resize(l, Complex64::new(0.0, 0.0));
            for j in 1..longest {
                filter[l - j] = chirp[j].conj();
            }
            forward.process_with_scratch(filter, scratch);
            *filter_key = (samples, k, l);
        }
        signal.clear();
        signal.extend(recorded.iter().zip(chirp.iter()).map(|(x, c)| x * c));
        signal.resize(l, Complex64::new(0.0, 0.0));
        forward.process_with_scratch(signal, scratch);
        for (s, f) in signal.iter_mut().zip(filter.iter()) {
            *s = (*s * f).conj();
        }
        forward.process_with_scratch(signal, scratch);
        let scale = 1.0 / l as f64;
        (0..k)
            .map(|j| chirp[j] * signal[j].conj() * scale)
            .collect()
    })
}

/// Makes `chirp` hold W^{j²/2} = e^{−iπ j²/N} for j = 0 … count − 1 at least, for a period of
/// `samples` = N: kept values are kept (they are the same whatever the count), new ones
/// follow from the last exact anchor ([`fill_chirp`]).
fn extend_chirp(chirp: &mut Vec<Complex64>, of: &mut usize, count: usize, samples: usize) {
    if *of != samples {
        chirp.clear();
        *of = samples;
    }
    if chirp.len() < count {
        let from = chirp.len() / ANCHOR_EVERY * ANCHOR_EVERY;
        chirp.truncate(from);
        fill_chirp(chirp, from, count, samples);
    }
}

/// Appends W^{j²/2} = e^{−iπ j²/N} for j = `from` … count − 1 (`from` a multiple of
/// [`ANCHOR_EVERY`]): the angle reduced exactly (j² mod 2N in integers) every
/// [`ANCHOR_EVERY`] values, products of the step e^{−iπ(2j+1)/N} in between.
fn fill_chirp(chirp: &mut Vec<Complex64>, from: usize, count: usize, samples: usize) {
    let n = samples as u64;
    // e^{−iπ q/N} for an integer q, reduced modulo 2N before it becomes an angle.
    let exact = |q: u64| Complex64::from_polar(1.0, -PI * (q % (2 * n)) as f64 / n as f64);
    let turn = exact(2);
    let (mut value, mut step) = (Complex64::new(1.0, 0.0), exact(1));
    for j in from as u64..count as u64 {
        if (j as usize).is_multiple_of(ANCHOR_EVERY) {
            value = exact(j * j);
            step = exact(2 * j + 1);
        }
        chirp.push(value);
        value *= step;
        step *= turn;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn the_lengths_are_on_the_ladder_and_long_enough() {
        for (m, k) in [(1, 1), (10_000, 11_700), (5_000, 585), (7, 3), (1 << 14, 1)] {
            let l = length(m, k);
            let odd = l >> l.trailing_zeros();
            assert!(
                l >= m + k - 1 && [1, 3, 5, 7].contains(&odd),
                "{m}, {k}: {l}"
            );
            assert!(l < 2 * (m + k), "{m}, {k}: {l}");
        }
    }

    #[test]
    fn a_shared_filter_gives_the_lines_of_a_fresh_one_to_the_bit() {
        let (n, k) = (23_520, 900);
        let record = |len: usize, f: f64| -> Vec<f64> {
            (0..len).map(|j| (f * j as f64).sin() + 0.1).collect()
        };
        let (long, short) = (record(1_300, 0.013), record(700, 0.021));
        let l = length(1_300, k);
        // The short record after the long one (the filter kept), and after a call with other
        // lines (the filter made anew), and the chirp values extended in between.
        first_lines(&long, n, k, l);
        let kept = first_lines(&short, n, k, l);
        first_lines(&short, n, 10, length(700, 10));
        let fresh = first_lines(&short, n, k, l);
        assert_eq!(kept, fresh);
        // At its own, shorter length the record has the same lines to rounding.
        let own = first_lines(&short, n, k, length(700, k));
        for (a, b) in own.iter().zip(&kept) {
            assert!((a - b).norm() < 1e-11, "{a} vs {b}");
        }
    }

    #[test]
    fn the_lines_are_those_of_the_zero_padded_period() {
        let n = 23_520;
        let recorded: Vec<f64> = (0..1_300)
            .map(|k| (0.013 * k as f64).sin() * (-1e-3 * k as f64).exp() + 0.3)
            .collect();
        let lines = first_lines(&recorded, n, 900, length(1_300, 900));
        for m in [0, 1, 17, 450, 899] {
            let direct: Complex64 = recorded
                .iter()
                .enumerate()
                .map(|(k, x)| {
                    x * Complex64::from_polar(1.0, -TAU * ((m * k) % n) as f64 / n as f64)
                })
                .sum();
            // 1300 terms of size 1 summed directly, against transforms of 2048 points.
            assert!(
                (lines[m] - direct).norm() < 1e-11,
                "line {m}: {} vs {direct}",
                lines[m]
            );
        }
    }
}
