//! Slope jumps of a sampled periodic signal, taken out before its discrete Fourier transform
//! and put back exactly.
//!
//! A flat's input x₀ has kinks (its ends, the middle of a new flat), and so has the contact
//! force there. A kink at a time t* between two samples makes the lines of the signal fall as
//! 1/ω² and their images above the Nyquist frequency fold back onto every line: the discrete
//! transform of N samples then errs by O((ωh)²) of the line at ω, 0.07 dB in the 10 kHz band
//! at a 5 µs step. Subtracting a periodic function with the same slope jump J,
//!
//! g(t) = α B₂(τ),  τ = frac((t − t*)/T),  B₂(τ) = τ² − τ + 1/6,  α = −J T/2,
//!
//! leaves a signal with a continuous slope, whose transform errs by O((ωh)⁴) only; g's own
//! lines are known exactly, c_m = α e^{−iω_m t*}/(2π²m²) for m ≥ 1 and 0 for the mean, and are
//! added back. (B₂ is the Bernoulli polynomial of degree 2, whose Fourier series is
//! Σ_{m≠0} e^{2πimτ}/(2π²m²); its slope 2τ − 1 steps by −2 at τ = 0.)

use std::f64::consts::{PI, TAU};

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// A jump of a signal's rate of change at a time within its period.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SlopeJump {
    /// Time of the kink from the start of the record [s].
    pub time: f64,
    /// Rate just after the kink minus the rate just before [signal unit/s].
    pub jump: f64,
}

/// Subtracts each kink's α B₂ from the N samples of one period T at a step T/N.
///
/// Each α B₂(τ) is a quadratic in x = k/N on either side of the kink's phase φ = t*/T
/// (τ = x − φ + 1 before it, x − φ after; B₂ is continuous across the wrap), so their sum is
/// one quadratic between consecutive kinks: two multiply-adds a sample, however many kinks.
pub(crate) fn subtract(samples: &mut [f64], period: f64, kinks: &[SlopeJump]) {
    let n = samples.len();
    // (first sample at or after the kink, α, φ), in order of the samples.
    let mut switches: Vec<(usize, f64, f64)> = kinks
        .iter()
        .map(|kink| {
            let phase = (kink.time / period).rem_euclid(1.0);
            let first = ((phase * n as f64).ceil() as usize).min(n);
            (first, -0.5 * kink.jump * period, phase)
        })
        .collect();
    switches.sort_by_key(|switch| switch.0);
    // Coefficients of Σ α [(x + d)² − (x + d) + 1/6] with d = 1 − φ before a kink, −φ after.
    let quadratic = |alpha: f64, d: f64| {
        [
            alpha,
            alpha * (2.0 * d - 1.0),
            alpha * (d * d - d + 1.0 / 6.0),
        ]
    };
    let mut sum = [0.0; 3];
    for &(_, alpha, phase) in &switches {
        let q = quadratic(alpha, 1.0 - phase);
        (0..3).for_each(|i| sum[i] += q[i]);
    }
    let inverse_n = 1.0 / n as f64;
    let mut from = 0;
    for (index, &(first, alpha, phase)) in switches.iter().enumerate() {
        subtract_quadratic(&mut samples[from..first], from, inverse_n, sum);
        let (before, after) = (quadratic(alpha, 1.0 - phase), quadratic(alpha, -phase));
        (0..3).for_each(|i| sum[i] += after[i] - before[i]);
        from = first;
        if index + 1 == switches.len() {
            subtract_quadratic(&mut samples[from..], from, inverse_n, sum);
        }
    }
}

/// samples[j] −= a x² + b x + c at x = (offset + j)/N.
fn subtract_quadratic(samples: &mut [f64], offset: usize, inverse_n: f64, [a, b, c]: [f64; 3]) {
    for (j, sample) in samples.iter_mut().enumerate() {
        let x = (offset + j) as f64 * inverse_n;
        *sample -= (a * x + b) * x + c;
    }
}

/// Adds back the kinks' lines to lines 1 … of an N-point discrete Fourier transform
/// X_m = Σ x_k e^{−2πimk/N} of one period T (X_m = N c_m).
pub(crate) fn add_lines(
    transform: &mut [Complex64],
    samples: usize,
    period: f64,
    kinks: &[SlopeJump],
) {
    for kink in kinks {
        let alpha = -0.5 * kink.jump * period;
        let scale = samples as f64 * alpha / (2.0 * PI * PI);
        // e^{−iω_m t*} by products of its first power, re-anchored exactly every block.
        const BLOCK: usize = 512;
        let step = Complex64::from_polar(1.0, -TAU * kink.time / period);
        let mut phasor = step;
        for (m, line) in transform.iter_mut().enumerate().skip(1) {
            if m.is_multiple_of(BLOCK) {
                phasor = Complex64::from_polar(1.0, -TAU * (m as f64) * kink.time / period);
            }
            let m = m as f64;
            *line += phasor * (scale / (m * m));
            phasor *= step;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The triangle x(t) = 1 − |2t/T − 1| on one period: slope jumps of +4/T at t = 0 (from
    /// −2/T to +2/T) and −4/T at T/2; its lines are c_m = −2/(π² m²) for odd m, 0 for even.
    fn triangle_line(m: usize) -> Complex64 {
        if m.is_multiple_of(2) {
            Complex64::new(0.0, 0.0)
        } else {
            Complex64::new(-2.0 / (PI * PI * (m * m) as f64), 0.0)
        }
    }

    #[test]
    fn a_piecewise_linear_signal_has_its_exact_lines() {
        let (period, n) = (1.0, 100);
        let mut samples: Vec<f64> = (0..n)
            .map(|k| 1.0 - (2.0 * k as f64 / n as f64 - 1.0).abs())
            .collect();
        // Shifted by a third of a step, so that neither kink is on a sample.
        let shift = period / (3 * n) as f64;
        let at = |t: f64| {
            let x = (t - shift).rem_euclid(period) / period;
            1.0 - (2.0 * x - 1.0).abs()
        };
        for (k, s) in samples.iter_mut().enumerate() {
            *s = at(k as f64 * period / n as f64);
        }
        let kinks = [
            SlopeJump {
                time: shift,
                jump: 4.0 / period,
            },
            SlopeJump {
                time: shift + 0.5 * period,
                jump: -4.0 / period,
            },
        ];
        let plain = dft(&samples);
        subtract(&mut samples, period, &kinks);
        let mut corrected = dft(&samples);
        add_lines(&mut corrected, n, period, &kinks);
        for m in [1, 3, 11, 31, 49] {
            let exact =
                triangle_line(m) * Complex64::from_polar(1.0, -TAU * m as f64 * shift / period);
            let (p, c) = (plain[m] / n as f64, corrected[m] / n as f64);
            // The correction is exact for a piecewise-linear signal, to rounding; the plain
            // transform is off by O((m/N)²).
            assert!((c - exact).norm() < 1e-12, "line {m}: {c} vs {exact}");
            if m > 10 {
                assert!((p - exact).norm() > 1e-3 * exact.norm(), "line {m}");
            }
        }
    }

    #[test]
    fn the_quadratic_pieces_are_the_bernoulli_functions() {
        let (period, n) = (2.0, 1_000);
        let kinks = [
            SlopeJump {
                time: 0.0,
                jump: 3.0,
            },
            SlopeJump {
                time: 1.23456,
                jump: -1.0,
            },
            SlopeJump {
                time: 0.5,
                jump: 0.25,
            },
            SlopeJump {
                time: 1.999_999,
                jump: 2.0,
            },
        ];
        let mut samples = vec![0.0; n];
        subtract(&mut samples, period, &kinks);
        for (k, sample) in samples.iter().enumerate() {
            let direct: f64 = kinks
                .iter()
                .map(|kink| {
                    let x = k as f64 / n as f64 - kink.time / period;
                    let tau = x - x.floor();
                    -0.5 * kink.jump * period * (tau * tau - tau + 1.0 / 6.0)
                })
                .sum();
            // Terms of order 1 summed in a different order.
            assert!(
                (sample + direct).abs() < 1e-13,
                "sample {k}: {sample} vs {}",
                -direct
            );
        }
    }

    fn dft(x: &[f64]) -> Vec<Complex64> {
        let n = x.len();
        (0..=n / 2)
            .map(|m| {
                x.iter()
                    .enumerate()
                    .map(|(k, v)| {
                        v * Complex64::from_polar(1.0, -TAU * (m * k % n) as f64 / n as f64)
                    })
                    .sum()
            })
            .collect()
    }
}
