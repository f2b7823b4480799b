//! The Fourier series of a signal periodic over one record: the one-sided rms line spectrum.
//!
//! Scaling and one-sidedness are those of the [module conventions](crate::spectrum).

use std::cell::RefCell;
use std::sync::Arc;

use num_complex::Complex64;
use realfft::{RealFftPlanner, RealToComplex};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::spectrum::chirp;
use crate::spectrum::kinks::{self, SlopeJump};
use crate::spectrum::{level_db, Reference};
use crate::spectrum::{Band, BandLevel};
use crate::units::{require_positive, Unit};

/// A period must hold a whole number of steps to this relative tolerance.
const WHOLE_STEPS_TOLERANCE: f64 = 1e-6;

/// Forward plans a thread keeps: the points of a sweep on one thread run at a few speeds in
/// turn, each with its own record length, and re-planning costs as much as a transform.
const KEPT_PLANS: usize = 32;

thread_local! {
    /// This thread's most recently used forward plans, the newest last.
    static PLANS: RefCell<Vec<Arc<dyn RealToComplex<f64>>>> = const { RefCell::new(Vec::new()) };
}

/// The buffers of a transform, kept per thread: a revolution's record is some 10⁵ samples, and
/// fresh buffers of that size come from the system as untouched pages, whose first writes
/// cost more than the transform.
#[derive(Default)]
struct Scratch {
    input: Vec<f64>,
    output: Vec<Complex64>,
    work: Vec<Complex64>,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::default());
}

/// A forward real transform of length n, from this thread's kept plans if one fits.
fn plan(n: usize) -> Arc<dyn RealToComplex<f64>> {
    PLANS.with(|plans| {
        let mut plans = plans.borrow_mut();
        let plan = match plans.iter().position(|plan| plan.len() == n) {
            Some(i) => plans.remove(i),
            None => RealFftPlanner::<f64>::new().plan_fft_forward(n),
        };
        if plans.len() == KEPT_PLANS {
            plans.remove(0);
        }
        plans.push(Arc::clone(&plan));
        plan
    })
}

/// Whether the chirp transform of L points costs less than the real transform of the whole
/// period of N: three complex transforms of L points against a real one of N (about a complex
/// one of N/2), which also needs a plan of its own for each N, some N sines and cosines and
/// 16N bytes of fresh pages, while the chirp's lengths share one plan each. Weighed 1 : 1 for
/// that: against 2 : 1, the 80-point Fig. 13 sweep takes 2.0 % fewer instructions and 19 %
/// fewer page faults, the 240-point one (whose three loads share each N's plan) 0.4 % more
/// instructions and 14 % fewer page faults (callgrind and `perf stat`, one thread).
fn prefers_chirp(length: usize, n: usize) -> bool {
    let half = 0.5 * n as f64;
    transform_cost(length) < half * half.log2()
}

/// The cost of a complex transform of L points, L log₂ L.
fn transform_cost(length: usize) -> f64 {
    let l = length as f64;
    l * l.log2()
}

/// How each of a group of records of one period of N (their lengths) goes to `lines` lines:
/// `Some(L)` by the chirp transform of L points, `None` by the real transform of the period.
/// Records that go by the chirp share one length, and so the transform of its filter, where
/// the 2 transforms each and the one shared cost less than their 3 each at their own lengths
/// (the force and x₀ of a revolution at low speed, whose records are alike in length).
fn transform_lengths(records: &[usize], lines: usize, n: usize) -> Vec<Option<usize>> {
    let own: Vec<Option<usize>> = records
        .iter()
        .map(|&m| Some(chirp::length(m, lines, n)).filter(|&l| prefers_chirp(l, n)))
        .collect();
    // An empty record costs nothing, whatever its length.
    let chirped = |i: &usize| records[*i] > 0 && own[*i].is_some();
    let sharing: Vec<usize> = (0..records.len()).filter(chirped).collect();
    let Some(longest) = sharing.iter().map(|&i| records[i]).max() else {
        return own;
    };
    let shared = chirp::length(longest, lines, n);
    let apart: f64 = (sharing.iter())
        .filter_map(|&i| own[i])
        .map(|l| 3.0 * transform_cost(l))
        .sum();
    let together = (2 * sharing.len() + 1) as f64 * transform_cost(shared);
    if together >= apart {
        return own;
    }
    (0..records.len())
        .map(|i| if chirped(&i) { Some(shared) } else { own[i] })
        .collect()
}

/// The first `lines` lines of the real transform of a period of N whose first samples are
/// `recorded` and the rest zero.
fn whole_period_lines(recorded: &[f64], n: usize, lines: usize) -> Vec<Complex64> {
    SCRATCH.with(|scratch| {
        let Scratch {
            input,
            output,
            work,
        } = &mut *scratch.borrow_mut();
        input.clear();
        input.extend_from_slice(recorded);
        input.resize(n, 0.0);
        let transform = plan(n);
        output.resize(n / 2 + 1, Complex64::new(0.0, 0.0));
        work.resize(transform.get_scratch_len(), Complex64::new(0.0, 0.0));
        transform
            .process_with_scratch(input, output, work)
            .expect("buffers sized for the plan");
        output[..lines].to_vec()
    })
}

/// The number N of steps of `time_step` [s] in a period [s].
///
/// # Errors
/// A non-positive step or period; a period that is not a whole number of steps.
fn whole_steps(time_step: f64, period: f64) -> Result<usize> {
    require_positive("time step", time_step, Unit::S)?;
    require_positive("period", period, Unit::S)?;
    let steps = period / time_step;
    let n = steps.round();
    if n < 1.0 || (steps - n).abs() > WHOLE_STEPS_TOLERANCE * n {
        return Err(Error::Inconsistent {
            message: format!(
                "a period of {period} s is {steps} steps of {time_step} s; a line spectrum \
                 needs a whole number of steps per period"
            ),
        });
    }
    Ok(n as usize)
}

/// The forward discrete Fourier transform X_m = Σ x_k e^{−2πimk/N}, m = 0 … N/2, of `input`
/// (used as scratch).
fn transform(input: &mut [f64]) -> Vec<Complex64> {
    let transform = plan(input.len());
    let mut output = transform.make_output_vec();
    transform
        .process(input, &mut output)
        .expect("buffers made by the plan have its lengths");
    output
}

/// The one-sided rms amplitude of line m of an N-point transform X_m: X₀/N for the mean and
/// the Nyquist line, √2 |X_m|/N otherwise.
fn rms_line(x: Complex64, m: usize, n: usize) -> Complex64 {
    let weight = if m == 0 || 2 * m == n {
        1.0
    } else {
        std::f64::consts::SQRT_2
    };
    x * (weight / n as f64)
}

/// One signal over a period of N samples, as [`LineSpectrum::from_record_and_tail`] takes it.
#[derive(Debug, Clone, Copy)]
pub struct PeriodRecord<'a> {
    /// The first samples, recorded.
    pub recorded: &'a [f64],
    /// The rest's part of the first lines of the discrete Fourier transform.
    pub tail: &'a [Complex64],
    /// The signal's slope jumps.
    pub kinks: &'a [SlopeJump],
}

/// The lines of a periodic signal: complex rms amplitudes at the harmonics of 1/T.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LineSpectrum {
    /// Fundamental frequency f₁ = 1/T \[Hz\]; line m lies at m f₁.
    pub fundamental: f64,
    /// Complex rms amplitudes a_m of the lines m = 0, 1, 2, … [unit of the signal]; a₀ is the
    /// mean.
    pub lines: Vec<Complex64>,
    /// Frequency up to which the spectrum is complete \[Hz\]: the Nyquist frequency 1/(2h) of
    /// the record it was computed from, or the limit a derived spectrum was computed to.
    pub upper_limit: f64,
}

impl LineSpectrum {
    /// The line spectrum of one period of a record sampled every `time_step` \[s\].
    ///
    /// The period T \[s\] must be a whole number N of steps; the last N samples are used, so a
    /// record of several periods gives the spectrum of its last (the most settled) period.
    ///
    /// # Errors
    /// A non-positive step or period; a period that is not a whole number of steps;
    /// [`Error::RecordTooShort`] for fewer than N samples.
    pub fn from_periodic_record(samples: &[f64], time_step: f64, period: f64) -> Result<Self> {
        let n = whole_steps(time_step, period)?;
        if samples.len() < n {
            return Err(Error::RecordTooShort {
                record_ms: samples.len() as f64 * time_step * 1e3,
                samples: samples.len(),
                period_ms: period * 1e3,
            });
        }
        let mut input = samples[samples.len() - n..].to_vec();
        let output = transform(&mut input);
        let lines = output.iter().enumerate().map(|(m, x)| rms_line(*x, m, n));
        Ok(LineSpectrum {
            fundamental: 1.0 / period,
            lines: lines.collect(),
            upper_limit: 0.5 / time_step,
        })
    }

    /// The line spectrum up to `limit` \[Hz\] of one period of N samples whose first ones are
    /// `recorded` and whose rest is known in closed form: `tail[m]` is the rest's part of line
    /// m of the discrete Fourier transform, Σ_{k ≥ recorded} x_k e^{−2πimk/N} (zero beyond
    /// the lines given). The signal's slope jumps `kinks` are corrected in the lines, exactly
    /// ([`crate::spectrum::SlopeJump`]).
    ///
    /// # Errors
    /// As for [`LineSpectrum::from_periodic_record`]; more samples recorded than a period.
    pub fn from_record_and_tail(
        recorded: &[f64],
        tail: &[Complex64],
        kinks: &[SlopeJump],
        time_step: f64,
        period: f64,
        limit: f64,
    ) -> Result<Self> {
        let record = PeriodRecord {
            recorded,
            tail,
            kinks,
        };
        let [spectrum] = Self::from_records_and_tails([record], time_step, period, limit)?;
        Ok(spectrum)
    }

    /// As [`LineSpectrum::from_record_and_tail`], for several signals sampled over the same
    /// period (the contact force and x₀ of a revolution), which share what their transforms
    /// have in common.
    ///
    /// # Errors
    /// As for [`LineSpectrum::from_record_and_tail`].
    pub fn from_records_and_tails<const S: usize>(
        records: [PeriodRecord; S],
        time_step: f64,
        period: f64,
        limit: f64,
    ) -> Result<[Self; S]> {
        let n = whole_steps(time_step, period)?;
        if let Some(long) = records.iter().find(|r| r.recorded.len() > n) {
            return Err(Error::Inconsistent {
                message: format!(
                    "{} samples recorded of a period of {n}: more than one period",
                    long.recorded.len()
                ),
            });
        }
        let limit = limit.min(0.5 / time_step);
        let count = ((limit * period).floor() as usize + 1).min(n / 2 + 1);
        // Trailing zeros (x₀ after the defect) need no transform.
        let trimmed = records.map(|r| {
            let end = r
                .recorded
                .iter()
                .rposition(|&x| x != 0.0)
                .map_or(0, |k| k + 1);
            &r.recorded[..end]
        });
        let lengths = transform_lengths(&trimmed.map(<[f64]>::len), count, n);
        let zero = Complex64::new(0.0, 0.0);
        let mut transforms: [Vec<Complex64>; S] = std::array::from_fn(|i| match lengths[i] {
            Some(l) => chirp::first_lines(trimmed[i], n, count, l),
            None => whole_period_lines(trimmed[i], n, count),
        });
        let mut lines: Vec<&mut [Complex64]> = transforms.iter_mut().map(|t| &mut t[..]).collect();
        kinks::correct_records(&mut lines, n, period, &records.map(|r| r.kinks));
        let spectra = std::array::from_fn(|i| {
            let mut transform = std::mem::take(&mut transforms[i]);
            let tail = records[i].tail;
            let rest = |m: usize| tail.get(m).copied().unwrap_or(zero);
            // In place: a point's lines are some 10⁴ a spectrum at low speed, and a fresh
            // vector of them is fresh pages.
            for (m, x) in transform.iter_mut().enumerate() {
                *x = rms_line(*x + rest(m), m, n);
            }
            LineSpectrum {
                fundamental: 1.0 / period,
                lines: transform,
                upper_limit: limit,
            }
        });
        Ok(spectra)
    }

    /// Frequency of line m \[Hz\].
    pub fn frequency(&self, m: usize) -> f64 {
        m as f64 * self.fundamental
    }

    /// The mean of the signal, a₀.
    pub fn mean(&self) -> f64 {
        self.lines.first().map_or(0.0, |a| a.re)
    }

    /// Mean square of the fluctuation about the mean, Σ_{m ≥ 1} |a_m|² [signal unit²].
    pub fn fluctuation_mean_square(&self) -> f64 {
        self.lines.iter().skip(1).map(|a| a.norm_sqr()).sum()
    }

    /// A spectrum with every line m ≥ 1 mapped by `f(frequency [Hz], a_m)` and the mean set
    /// to zero: how a linear relation between fluctuations (a receptance) acts on a spectrum.
    pub fn map_fluctuation(&self, mut f: impl FnMut(f64, Complex64) -> Complex64) -> LineSpectrum {
        self.map_lines(|m, a| f(self.frequency(m), a))
    }

    /// As [`LineSpectrum::map_fluctuation`], with each line's index m in place of its
    /// frequency: for values known line by line (the receptances' sums).
    pub(crate) fn map_lines(
        &self,
        mut f: impl FnMut(usize, Complex64) -> Complex64,
    ) -> LineSpectrum {
        let lines = self
            .lines
            .iter()
            .enumerate()
            .map(|(m, &a)| {
                if m == 0 {
                    Complex64::new(0.0, 0.0)
                } else {
                    f(m, a)
                }
            })
            .collect();
        LineSpectrum {
            fundamental: self.fundamental,
            lines,
            upper_limit: self.upper_limit,
        }
    }

    /// The lines up to and including `limit` \[Hz\] (at most [`LineSpectrum::upper_limit`]),
    /// which becomes the new upper limit.
    pub fn truncated(&self, limit: f64) -> LineSpectrum {
        let (count, limit) = self.count_to(limit);
        LineSpectrum {
            fundamental: self.fundamental,
            lines: self.lines[..count].to_vec(),
            upper_limit: limit,
        }
    }

    /// [`LineSpectrum::truncated`] in place.
    pub fn into_truncated(mut self, limit: f64) -> LineSpectrum {
        let (count, limit) = self.count_to(limit);
        self.lines.truncate(count);
        self.upper_limit = limit;
        self
    }

    /// The number of lines up to `limit` [Hz], and the limit within the upper one.
    fn count_to(&self, limit: f64) -> (usize, f64) {
        let limit = limit.min(self.upper_limit);
        let count = (self.lines.iter().enumerate())
            .take_while(|(m, _)| self.frequency(*m) <= limit)
            .count();
        (count, limit)
    }

    /// The narrowband levels: (frequency \[Hz\], level [dB re `reference`]) of each line m ≥ 1.
    pub fn line_levels_db(&self, reference: Reference) -> Vec<(f64, f64)> {
        (1..self.lines.len())
            .map(|m| {
                (
                    self.frequency(m),
                    level_db(self.lines[m].norm_sqr(), reference),
                )
            })
            .collect()
    }

    /// Checks that every band lies below [`LineSpectrum::upper_limit`].
    ///
    /// # Errors
    /// [`Error::BandNotResolved`] for the first band reaching above it.
    pub fn check_bands(&self, bands: &[Band]) -> Result<()> {
        let tolerance = 1e-12 * self.upper_limit;
        match bands
            .iter()
            .find(|b| b.upper > self.upper_limit + tolerance)
        {
            Some(band) => Err(Error::BandNotResolved {
                band_hz: band.nominal,
                upper_edge_hz: band.upper,
                limit_hz: self.upper_limit,
            }),
            None => Ok(()),
        }
    }

    /// The mean square in each band: the sum of |a_m|² over the lines in it, a line on an
    /// edge counted in the band above.
    ///
    /// # Errors
    /// [`Error::BandNotResolved`] for a band reaching above [`LineSpectrum::upper_limit`].
    pub fn band_levels(&self, bands: &[Band]) -> Result<Vec<BandLevel>> {
        self.check_bands(bands)?;
        Ok(bands
            .iter()
            .map(|&band| {
                // The first line at or above the lower edge; line 0 (the mean) is in no band.
                let first = ((band.lower / self.fundamental).floor() as usize).max(1);
                let (mut mean_square, mut lines) = (0.0, 0);
                for m in first..self.lines.len() {
                    let frequency = self.frequency(m);
                    if frequency >= band.upper {
                        break;
                    }
                    if band.contains(frequency) {
                        mean_square += self.lines[m].norm_sqr();
                        lines += 1;
                    }
                }
                BandLevel {
                    band,
                    mean_square,
                    lines,
                }
            })
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, SQRT_2};

    /// The naive DFT, the oracle of the FFT path.
    fn naive(samples: &[f64]) -> Vec<Complex64> {
        let n = samples.len();
        (0..=n / 2)
            .map(|m| {
                samples
                    .iter()
                    .enumerate()
                    .map(|(k, &x)| {
                        let phase = -2.0 * PI * (m * k) as f64 / n as f64;
                        x * Complex64::new(phase.cos(), phase.sin())
                    })
                    .sum()
            })
            .collect()
    }

    fn record(n: usize) -> Vec<f64> {
        // A smooth pulse plus a mean: every line carries something.
        (0..n)
            .map(|k| {
                let t = k as f64 / n as f64;
                3.0 + (-((t - 0.3) / 0.05).powi(2)).exp() + 0.2 * (2.0 * PI * 5.0 * t).sin()
            })
            .collect()
    }

    #[test]
    fn the_fft_path_matches_the_naive_dft() {
        for n in [64, 97, 250] {
            let x = record(n);
            let spectrum = LineSpectrum::from_periodic_record(&x, 1e-3, n as f64 * 1e-3).unwrap();
            for (m, dft) in naive(&x).iter().enumerate() {
                let scale = if m == 0 || 2 * m == n { 1.0 } else { SQRT_2 };
                let expected = dft * scale / n as f64;
                assert!(
                    (spectrum.lines[m] - expected).norm() < 1e-12,
                    "n = {n}, line {m}"
                );
            }
            assert!((spectrum.fundamental - 1.0 / (n as f64 * 1e-3)).abs() < 1e-9);
            assert_eq!(spectrum.upper_limit, 500.0);
        }
    }

    #[test]
    fn a_cosine_has_its_rms_value_on_its_line() {
        let n = 128;
        let x: Vec<f64> = (0..n)
            .map(|k| 2.0 * (2.0 * PI * 7.0 * k as f64 / n as f64 + 0.4).cos())
            .collect();
        let spectrum = LineSpectrum::from_periodic_record(&x, 1.0 / n as f64, 1.0).unwrap();
        assert!((spectrum.lines[7].norm() - SQRT_2).abs() < 1e-12);
        assert!((spectrum.lines[7].arg() - 0.4).abs() < 1e-12);
        assert!((spectrum.fluctuation_mean_square() - 2.0).abs() < 1e-12);
    }

    #[test]
    fn parseval_with_even_and_odd_lengths() {
        for n in [200, 201] {
            let x = record(n);
            let spectrum = LineSpectrum::from_periodic_record(&x, 1.0, n as f64).unwrap();
            let mean_square = x.iter().map(|v| v * v).sum::<f64>() / n as f64;
            let total = spectrum.mean().powi(2) + spectrum.fluctuation_mean_square();
            assert!((total - mean_square).abs() < 1e-12 * mean_square, "{n}");
        }
    }

    #[test]
    fn a_longer_record_gives_its_last_period() {
        let x = record(100);
        let mut longer = vec![9.0; 37];
        longer.extend_from_slice(&x);
        let a = LineSpectrum::from_periodic_record(&x, 0.5, 50.0).unwrap();
        let b = LineSpectrum::from_periodic_record(&longer, 0.5, 50.0).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn bad_records_are_refused() {
        let x = record(100);
        let err = LineSpectrum::from_periodic_record(&x[..99], 1.0, 100.0).unwrap_err();
        assert!(
            matches!(err, Error::RecordTooShort { samples: 99, .. }),
            "{err}"
        );
        assert!(err.to_string().contains("shorter than the period"), "{err}");
        let err = LineSpectrum::from_periodic_record(&x, 1.0, 50.5).unwrap_err();
        assert!(err.to_string().contains("whole number of steps"), "{err}");
        assert!(LineSpectrum::from_periodic_record(&x, 0.0, 50.0).is_err());
    }

    #[test]
    fn lines_on_edges_go_to_the_band_above() {
        // f₁ is the lower edge of the 1 kHz band: line 1 lies exactly on it.
        let edge = Band::from_index(0).lower;
        let spectrum = LineSpectrum {
            fundamental: edge,
            lines: vec![Complex64::new(1.0, 0.0); 40],
            upper_limit: 40.0 * edge,
        };
        let levels = spectrum
            .band_levels(&[Band::from_index(-1), Band::from_index(0)])
            .unwrap();
        assert_eq!((levels[0].lines, levels[1].lines), (0, 1));
        assert_eq!(levels[0].level_db(Reference::Force), f64::NEG_INFINITY);
        let err = spectrum.band_levels(&[Band::from_index(20)]).unwrap_err();
        assert!(matches!(err, Error::BandNotResolved { .. }), "{err}");
        assert!(err.to_string().contains("100000 Hz band"), "{err}");
    }

    #[test]
    fn mapping_drops_the_mean_and_truncating_keeps_the_low_lines() {
        let x = record(64);
        let spectrum = LineSpectrum::from_periodic_record(&x, 1.0, 64.0).unwrap();
        let doubled = spectrum.map_fluctuation(|_, a| 2.0 * a);
        assert_eq!(doubled.mean(), 0.0);
        assert_eq!(doubled.lines[3], 2.0 * spectrum.lines[3]);
        let low = spectrum.truncated(10.0 / 64.0);
        assert_eq!(low.lines.len(), 11);
        assert_eq!(low.upper_limit, 10.0 / 64.0);
        assert_eq!(spectrum.clone().into_truncated(10.0 / 64.0), low);
        // A limit above the upper one keeps every line and the upper limit.
        let all = spectrum.clone().into_truncated(1e9);
        assert_eq!(all, spectrum.truncated(1e9));
        assert_eq!(all.lines.len(), spectrum.lines.len());
    }

    #[test]
    fn the_chirp_of_the_decimated_record_has_the_lines_of_the_whole_period() {
        // An impact-like record: 3 000 samples of a load with a decaying oscillation, in a
        // period of 23 520 (zero after them), to lines below 0.049 cycles a sample, which the
        // chirp takes decimated by 4.
        let (n, lines) = (23_520, 1_152);
        let record: Vec<f64> = (0..3_000)
            .map(|k| 1e5 + 3e4 * (-(k as f64) / 400.0).exp() * (0.11 * k as f64).sin())
            .collect();
        assert_eq!(chirp::decimation(n, lines), 4);
        let l = chirp::length(record.len(), lines, n);
        assert!(prefers_chirp(l, n));
        let chirped = chirp::first_lines(&record, n, lines, l);
        let whole = whole_period_lines(&record, n, lines);
        // The filter's passband (within 3e-10 of 1 at these lines); its stopband (2e-10) times
        // the record's content at the 3 aliases, at most its total variation (the jumps from
        // and to zero included) over |2 sin(θ/2)| ≥ 2 sin(π (1/4 − 0.049)) = 1.18; rounding,
        // 1e-13 of Σ|x|.
        let variation: f64 = (record.windows(2).map(|w| (w[1] - w[0]).abs()).sum::<f64>())
            + record[0].abs()
            + record[record.len() - 1].abs();
        let aliases = 3.0 * 2e-10 * variation / 1.18;
        let rounding = 1e-13 * record.iter().map(|x| x.abs()).sum::<f64>();
        for (m, (c, w)) in chirped.iter().zip(&whole).enumerate() {
            let bound = 3e-10 * w.norm() + aliases + rounding;
            assert!((c - w).norm() < bound, "line {m}: {c} vs {w}");
        }
    }
}
