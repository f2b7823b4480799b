//! The Fourier series of a signal periodic over one record: the one-sided rms line spectrum.
//!
//! Scaling and one-sidedness are those of the [module conventions](crate::spectrum).

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::spectrum::kinks::{self, SlopeJump};
use crate::spectrum::transform::{self, transform};
use crate::spectrum::{level_db, Reference};
use crate::spectrum::{Band, BandLevel};
use crate::units::{require_positive, Unit};

/// A period must hold a whole number of steps to this relative tolerance.
const WHOLE_STEPS_TOLERANCE: f64 = 1e-6;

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
        let mut transforms = transform::first_lines(records.map(|r| r.recorded), n, count);
        let mut lines: Vec<&mut [Complex64]> = transforms.iter_mut().map(|t| &mut t[..]).collect();
        kinks::correct_records(&mut lines, n, period, &records.map(|r| r.kinks));
        // In place: a point's lines are some 10⁴ a spectrum at low speed, and a fresh vector
        // of them is fresh pages.
        for (transform, record) in transforms.iter_mut().zip(&records) {
            let rest = |m: usize| {
                record
                    .tail
                    .get(m)
                    .copied()
                    .unwrap_or(Complex64::new(0.0, 0.0))
            };
            for (m, x) in transform.iter_mut().enumerate() {
                *x = rms_line(*x + rest(m), m, n);
            }
        }
        let spectra = transforms.map(|lines| LineSpectrum {
            fundamental: 1.0 / period,
            lines,
            upper_limit: limit,
        });
        Ok(spectra)
    }

    /// The line spectrum of a periodic signal from its complex Fourier coefficients c_m,
    /// m = 0, 1, …: a₀ = c₀, a_m = √2 c_m (the [module conventions](crate::spectrum) for a
    /// series without a Nyquist line), complete up to `upper_limit` \[Hz\].
    pub fn from_fourier_coefficients(
        coefficients: Vec<Complex64>,
        fundamental: f64,
        upper_limit: f64,
    ) -> Self {
        let mut lines = coefficients;
        for a in lines.iter_mut().skip(1) {
            *a *= std::f64::consts::SQRT_2;
        }
        LineSpectrum {
            fundamental,
            lines,
            upper_limit,
        }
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
                // Line 0 (the mean) is in no band. The lines in it are those from the first at
                // or above its lower edge to the first at or above its upper edge, summed in
                // turn.
                let first = self.first_line_at_or_above(band.lower, 1);
                let end = self.first_line_at_or_above(band.upper, first);
                let in_band = &self.lines[first..end];
                BandLevel {
                    band,
                    // From +0: an empty band's mean square is 0, as before (a float sum starts
                    // from −0).
                    mean_square: in_band.iter().fold(0.0, |sum, a| sum + a.norm_sqr()),
                    lines: in_band.len(),
                }
            })
            .collect())
    }

    /// The first line m ≥ `from` whose frequency m f₁ (as [`LineSpectrum::frequency`] computes
    /// it) is at or above `edge` \[Hz\], or the count of lines: from the quotient, corrected by
    /// the lines' own frequencies.
    fn first_line_at_or_above(&self, edge: f64, from: usize) -> usize {
        let len = self.lines.len();
        let from = from.min(len);
        let mut m = ((edge / self.fundamental).floor() as usize).clamp(from, len);
        while m > from && self.frequency(m - 1) >= edge {
            m -= 1;
        }
        while m < len && self.frequency(m) < edge {
            m += 1;
        }
        m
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

    proptest::proptest! {
        /// The lines in a band are those that pass the band's own test, one by one, summed in
        /// turn from zero: the same bits, for any fundamental (lines on edges among them).
        #[test]
        fn the_band_sums_are_those_of_the_lines_tested_one_by_one(
            fundamental in 0.05f64..300.0,
            count in 0usize..3000,
            on_edge in proptest::bool::ANY,
        ) {
            let fundamental = if on_edge { Band::from_index(-3).lower / 7.0 } else { fundamental };
            let spectrum = LineSpectrum {
                fundamental,
                lines: (0..count).map(|m| Complex64::new((m as f64).sin(), 0.3)).collect(),
                upper_limit: f64::INFINITY,
            };
            let bands = crate::spectrum::third_octave_bands();
            for (band, level) in bands.iter().zip(spectrum.band_levels(&bands).unwrap()) {
                let (mut mean_square, mut lines) = (0.0, 0);
                for m in 1..count {
                    if band.contains(spectrum.frequency(m)) {
                        mean_square += spectrum.lines[m].norm_sqr();
                        lines += 1;
                    }
                }
                proptest::prop_assert_eq!(level.lines, lines);
                proptest::prop_assert_eq!(level.mean_square.to_bits(), mean_square.to_bits());
            }
        }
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
}
