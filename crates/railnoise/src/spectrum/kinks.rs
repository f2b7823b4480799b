//! Slope jumps of a sampled periodic signal, corrected in the lines of its discrete Fourier
//! transform.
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
//! lines are known exactly, c_m = α e^{−iω_m t*}/(2π²m²) for m ≥ 1 and 0 for the mean. (B₂ is
//! the Bernoulli polynomial of degree 2, whose Fourier series is Σ_{m≠0} e^{2πimτ}/(2π²m²);
//! its slope 2τ − 1 steps by −2 at τ = 0.)
//!
//! The transform is linear, so the subtraction need not touch the samples: line m of the
//! corrected transform is X_m + α (N c_m/α − S_m), with S_m the transform of g's samples
//! b_k = B₂(frac(k/N − φ)), φ = t*/T, in closed form. With k₀ the first sample at or after the
//! kink and σ = k₀ − φN ∈ [0, 1), the samples over one period from k₀ are one quadratic, so
//! their second difference is 2/N² but at the two samples whose stencil straddles the kink,
//! where it is 2/N² + 2(σ − 1)/N at k₀ and 2/N² − 2σ/N at k₀ − 1. A second difference is a
//! factor −4 sin²(πm/N) on line m, and a constant has no line but the mean, so
//!
//! S_m = w^{m k₀} (2/N) [1 − σ (1 − w^{−m})] / (4 sin²(πm/N)),  w = e^{−2πi/N}, m ≠ 0,
//!
//! and S₀ = B₂(σ)/N (the multiplication theorem Σ_j B₂(x + j/N) = B₂(Nx)/N). The samples
//! themselves then go to the transform as they are, and a record that ends early stays zero to
//! the end of the period.

use std::f64::consts::{PI, TAU};

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::spectrum::lanes::{Lanes, ANCHOR_BLOCK as BLOCK, LANES};

/// A jump of a signal's rate of change at a time within its period.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SlopeJump {
    /// Time of the kink from the start of the record \[s\].
    pub time: f64,
    /// Rate just after the kink minus the rate just before [signal unit/s].
    pub jump: f64,
}

/// Corrects lines 0 … of an N-point discrete Fourier transform X_m = Σ x_k e^{−2πimk/N} of
/// the samples of one period T for the kinks: adds α (N c_m/α − S_m) of each (module docs),
/// which is the transform of the samples less each kink's α B₂ plus α B₂'s exact lines.
#[cfg(test)]
pub(crate) fn correct_lines(
    transform: &mut [Complex64],
    samples: usize,
    period: f64,
    kinks: &[SlopeJump],
) {
    correct_records(&mut [transform], samples, period, &[kinks]);
}

/// [`correct_lines`] of several transforms of one period, of as many lines each, each with its
/// kinks. A kink's correction is α times one of its time alone, so records with kinks at the
/// same times (the force and x₀ of a revolution, at x₀'s) share its evaluation.
pub(crate) fn correct_records(
    transforms: &mut [&mut [Complex64]],
    samples: usize,
    period: f64,
    kinks: &[&[SlopeJump]],
) {
    let mut times: Vec<f64> = kinks
        .iter()
        .flat_map(|k| k.iter().map(|j| j.time))
        .collect();
    times.sort_by(f64::total_cmp);
    times.dedup();
    for time in times {
        // Each record's α = −JT/2 of its jump at this time (zero without one).
        let alphas: Vec<f64> = (kinks.iter())
            .map(|list| {
                list.iter()
                    .filter(|j| j.time == time)
                    .map(|j| j.jump)
                    .sum::<f64>()
            })
            .map(|jump| -0.5 * jump * period)
            .collect();
        correct_at(transforms, samples, period, time, &alphas);
    }
}

/// Adds the correction of a kink at `time` of each record's α (module docs) to its lines.
fn correct_at(
    transforms: &mut [&mut [Complex64]],
    samples: usize,
    period: f64,
    time: f64,
    alphas: &[f64],
) {
    let n = samples as f64;
    let phase = (time / period).rem_euclid(1.0);
    let first = ((phase * n).ceil() as usize).min(samples);
    let sigma = first as f64 - phase * n;
    let first = first % samples;
    for (transform, alpha) in transforms.iter_mut().zip(alphas) {
        if let Some(mean) = transform.first_mut() {
            *mean -= alpha * bernoulli_2(sigma) / n;
        }
    }
    let kink = Kink {
        exact: n / (2.0 * PI * PI),
        sampled: 2.0 / n,
        sigma,
    };
    // e^{−2πimφ}, e^{−iπm/N} and w^{m k₀} at line m, exactly.
    let phasors = |m: usize| {
        [
            Complex64::from_polar(1.0, -TAU * (m as f64 * phase).fract()),
            Complex64::from_polar(1.0, -PI * (m % (2 * samples)) as f64 / n),
            Complex64::from_polar(1.0, -TAU * ((m * first) % samples) as f64 / n),
        ]
    };
    // Lines side by side: the phasors of a chunk are its first line's times fixed powers,
    // so that only one product per chunk and phasor is chained from line to line.
    let lanes: [[Complex64; 3]; LANES] = std::array::from_fn(phasors);
    let powers = [0, 1, 2].map(|i| Lanes::of(|j| lanes[j][i]));
    let stride = phasors(LANES);
    pulp::Arch::new().dispatch(Lines {
        transforms,
        alphas,
        kink: &kink,
        phasors: &phasors,
        powers: &powers,
        stride: &stride,
    });
}

/// The lines of one kink's correction, as an operation compiled for each instruction set.
struct Lines<'a, 'b, F> {
    transforms: &'a mut [&'b mut [Complex64]],
    alphas: &'a [f64],
    kink: &'a Kink,
    phasors: &'a F,
    powers: &'a [Lanes; 3],
    stride: &'a [Complex64; 3],
}

impl<F: Fn(usize) -> [Complex64; 3]> pulp::WithSimd for Lines<'_, '_, F> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) {
        let count = self.transforms.first().map_or(0, |t| t.len());
        for block in (0..count).step_by(BLOCK) {
            let mut base = (self.phasors)(block);
            for first in (block..count.min(block + BLOCK)).step_by(LANES) {
                let [line_phase, half, start] = &self.powers;
                let (line_phase, half, start) = (
                    line_phase.times(base[0]),
                    half.times(base[1]),
                    start.times(base[2]),
                );
                let correction = self.kink.correction(first, &line_phase, &half, &start);
                let (skip, width) = (usize::from(first == 0), LANES.min(count - first));
                for (transform, &alpha) in self.transforms.iter_mut().zip(self.alphas) {
                    let chunk = &mut transform[first..first + width];
                    for (j, line) in chunk.iter_mut().enumerate().skip(skip) {
                        *line += alpha * correction.get(j);
                    }
                }
                for (phasor, step) in base.iter_mut().zip(self.stride) {
                    *phasor *= step;
                }
            }
        }
    }
}

/// One kink's factors in the lines for α = 1: N/(2π²), 2/N and σ.
struct Kink {
    exact: f64,
    sampled: f64,
    sigma: f64,
}

impl Kink {
    /// The correction α (N c_m/α − S_m) of lines m₀ … m₀ + [`LANES`] − 1 from their phasors
    /// e^{−2πimφ}, e^{−iπm/N} and w^{m k₀} (not finite at m = 0, which is the mean's).
    #[inline(always)]
    fn correction(&self, first: usize, line_phase: &Lanes, half: &Lanes, start: &Lanes) -> Lanes {
        let mut correction = Lanes::splat(Complex64::new(0.0, 0.0));
        for j in 0..LANES {
            // sin(πm/N) = −Im e^{−iπm/N}, exact where 1 − cos(2πm/N) would cancel; w^{−m} is
            // the square of the half angle's conjugate, and 1 − σ(1 − w^{−m}) = u + iv.
            let (h_re, sine) = (half.re[j], half.im[j]);
            let u = 1.0 - self.sigma * (1.0 - (h_re * h_re - sine * sine));
            let v = self.sigma * (-2.0 * h_re * sine);
            let q = self.sampled / (4.0 * sine * sine);
            let m = (first + j) as f64;
            let e = self.exact / (m * m);
            correction.re[j] = line_phase.re[j] * e - (start.re[j] * u - start.im[j] * v) * q;
            correction.im[j] = line_phase.im[j] * e - (start.re[j] * v + start.im[j] * u) * q;
        }
        correction
    }
}

/// B₂(τ) = τ² − τ + 1/6.
fn bernoulli_2(tau: f64) -> f64 {
    tau * tau - tau + 1.0 / 6.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The triangle x(t) = 1 − |2t/T − 1| on one period: slope jumps of +4/T at t = 0 (from
    /// −2/T to +2/T) and −4/T at T/2; its mean is 1/2 and its lines are c_m = −2/(π² m²) for
    /// odd m, 0 for even.
    fn triangle_line(m: usize) -> Complex64 {
        if m == 0 {
            Complex64::new(0.5, 0.0)
        } else if m.is_multiple_of(2) {
            Complex64::new(0.0, 0.0)
        } else {
            Complex64::new(-2.0 / (PI * PI * (m * m) as f64), 0.0)
        }
    }

    #[test]
    fn a_piecewise_linear_signal_has_its_exact_lines() {
        let (period, n) = (1.0, 100);
        // Shifted by a third of a step, so that neither kink is on a sample.
        let shift = period / (3 * n) as f64;
        let samples: Vec<f64> = (0..n)
            .map(|k| {
                let x = (k as f64 * period / n as f64 - shift).rem_euclid(period) / period;
                1.0 - (2.0 * x - 1.0).abs()
            })
            .collect();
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
        let mut corrected = plain.clone();
        correct_lines(&mut corrected, n, period, &kinks);
        for m in [0, 1, 2, 3, 11, 31, 49, 50] {
            let exact =
                triangle_line(m) * Complex64::from_polar(1.0, -TAU * m as f64 * shift / period);
            let (p, c) = (plain[m] / n as f64, corrected[m] / n as f64);
            // The correction is exact for a piecewise-linear signal, to rounding; the plain
            // transform is off by O((m/N)²).
            assert!((c - exact).norm() < 1e-12, "line {m}: {c} vs {exact}");
            if m > 10 && m % 2 == 1 {
                assert!((p - exact).norm() > 1e-3 * exact.norm(), "line {m}");
            }
        }
    }

    #[test]
    fn the_closed_form_is_the_transform_of_the_sampled_bernoulli_function() {
        let (period, n) = (2.0, 1_000);
        // On a sample, between two, just before the period's end, and at its start.
        for time in [0.0, 1.23456, 0.5, 1.999_999, 2.0 - 1e-13] {
            let kink = SlopeJump { time, jump: 3.0 };
            let alpha = -0.5 * kink.jump * period;
            let samples: Vec<f64> = (0..n)
                .map(|k| {
                    let x = k as f64 / n as f64 - time / period;
                    alpha * bernoulli_2(x - x.floor())
                })
                .collect();
            let sampled = dft(&samples);
            let mut lines = vec![Complex64::new(0.0, 0.0); n / 2 + 1];
            correct_lines(&mut lines, n, period, &[kink]);
            for (m, (line, sample)) in lines.iter().zip(&sampled).enumerate() {
                let exact = if m == 0 {
                    Complex64::new(0.0, 0.0)
                } else {
                    let m = m as f64;
                    Complex64::from_polar(
                        alpha * n as f64 / (2.0 * PI * PI * m * m),
                        -TAU * m * time / period,
                    )
                };
                // Terms up to αN/(2π²) ≈ 150 and a direct sum of 1000 of them: rounding
                // of some 1e-16 × 150 × 1000.
                assert!(
                    (line - (exact - sample)).norm() < 1e-10,
                    "kink at {time}, line {m}: {line} vs {}",
                    exact - sample
                );
            }
        }
    }

    #[test]
    fn records_sharing_kink_times_are_corrected_as_each_alone() {
        let (period, n) = (0.8, 2_000);
        let at = |time: f64, jump: f64| SlopeJump { time, jump };
        let force = [at(0.1, 3.0), at(0.3, -6.0), at(0.55, 3.0)];
        let input = [at(0.1, -1e-3), at(0.3, 2e-3)];
        let start: Vec<Complex64> = (0..700).map(|m| Complex64::new(m as f64, 1.0)).collect();
        let (mut together_f, mut together_x) = (start.clone(), start.clone());
        correct_records(
            &mut [&mut together_f, &mut together_x],
            n,
            period,
            &[&force, &input],
        );
        let (mut alone_f, mut alone_x) = (start.clone(), start);
        correct_lines(&mut alone_f, n, period, &force);
        correct_lines(&mut alone_x, n, period, &input);
        for m in 0..700 {
            // Corrections up to 3 × 0.4 × 2000/(2π²) = 120, α times the unit one or not:
            // rounding of some 1e-16 × 120 × 3 kinks.
            assert!(
                (together_f[m] - alone_f[m]).norm() < 1e-12,
                "force line {m}"
            );
            assert!((together_x[m] - alone_x[m]).norm() < 1e-12, "x0 line {m}");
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
