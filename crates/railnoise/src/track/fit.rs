//! Fitting the rational receptance of eq. (7) to a sampled (exact) receptance, section 3.2.
//!
//! The paper determines the eight coefficients of eq. (7) "by minimizing the differences
//! between H(iω) and the point receptance ... in the frequency region of interest" (50–5000 Hz)
//! without saying how. Here the fit of order N (numerator N − 1, monic denominator N, so the
//! state space has no direct term) is found in two stages, both in relative terms so that the
//! small high-frequency receptance counts as much as the large low-frequency one:
//!
//! 1. relaxed vector fitting with weights 1/|H| ([`crate::track::vector_fitting`]) locates
//!    stable poles (unstable ones are reflected);
//! 2. Levenberg–Marquardt minimises the log errors ln(H_fit/H) (log magnitude and phase)
//!    in the least-squares sense, or, with Lawson re-weighting, their maximum
//!    ([`FitCriterion`]), with a parameterisation in which every pole is stable by
//!    construction and no pole comes closer to 0 Hz than a tenth of the band's lowest
//!    frequency ([`crate::track::log_fit`]).
//!
//! A fit whose largest magnitude error exceeds the tolerance is an error, never a silent bad
//! model.

use std::f64::consts::PI;

use faer::Mat;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::track::log_fit::{self, Factored};
use crate::track::mismatch;
use crate::track::vector_fitting::{self, Normalisation, Pole, Samples};
use crate::track::RationalReceptance;
use crate::track::TrackParameters;
use crate::units::{require_positive, Unit};

/// Vector-fitting iterations to locate the poles; it converges in a handful on smooth data.
const RELOCATIONS: usize = 30;
/// Most Sanathanan–Koerner iterations; the fixed point is usually reached in ten to twenty.
const SK_ITERATIONS: usize = 200;
/// Lawson re-weighting rounds after the least-squares refinement.
const LAWSON_ROUNDS: usize = 30;
/// No pole below a tenth of the lowest fitted frequency: lower ones only shape the
/// approximation outside the band and, at the limit, make the static receptance infinite.
const POLE_FLOOR: f64 = 0.1;

/// What "best" means for a fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum FitCriterion {
    /// The fixed point of Sanathanan and Koerner's iteration (1963) with relative weights
    /// 1/|A_prev H|: the classic linearised fit. On the Table 1 track over 50–5000 Hz it
    /// reproduces every coefficient of Fig. 6 to 8 % and the paper's own errors (2.0 dB,
    /// 9°), which the least-squares optimum does not (a₁ +11 %): the paper's method.
    #[default]
    SanathananKoerner,
    /// Smallest sum of squares of ln(H_fit/H) (log magnitude \[Np\] and phase \[rad\] on one
    /// scale) over the samples, by Levenberg–Marquardt from the relaxed vector fit.
    LeastSquares,
    /// Smallest largest magnitude or phase error (Lawson's iteration from the least-squares
    /// fit): the most accuracy per order when a tolerance must be met everywhere.
    Minimax,
}

/// Order, criterion and acceptance of a rational fit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitOptions {
    /// Order N of eq. (7): denominator degree (numerator N − 1). The paper uses 4.
    pub order: usize,
    /// What the fit minimises.
    #[serde(default)]
    pub criterion: FitCriterion,
    /// Largest magnitude error allowed over the band \[dB\]; a worse fit is an error.
    pub tolerance_db: f64,
}

impl Default for FitOptions {
    /// Order 4 as in Fig. 6, Sanathanan–Koerner, 3 dB tolerance.
    fn default() -> Self {
        FitOptions {
            order: 4,
            criterion: FitCriterion::SanathananKoerner,
            tolerance_db: 3.0,
        }
    }
}

/// A band of frequencies sampled logarithmically for a fit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitBand {
    /// Lowest frequency \[Hz\].
    pub low_hz: f64,
    /// Highest frequency \[Hz\].
    pub high_hz: f64,
    /// Number of log-spaced samples, ends included.
    pub points: usize,
}

impl FitBand {
    /// The paper's band, 50–5000 Hz (section 3.2), 200 samples (100 per decade).
    pub fn paper() -> Self {
        FitBand {
            low_hz: 50.0,
            high_hz: 5000.0,
            points: 200,
        }
    }

    /// Checks that the band is non-empty, positive and has at least two samples.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming `low_hz`, `high_hz` or `points`.
    pub fn validate(&self) -> Result<()> {
        require_positive("low_hz", self.low_hz, Unit::HZ)?;
        if !(self.high_hz.is_finite() && self.high_hz > self.low_hz) {
            return Err(crate::units::limit_error(
                "high_hz",
                self.high_hz,
                Unit::HZ,
                ">",
                "low_hz",
                self.low_hz,
            ));
        }
        if self.points < 2 {
            return Err(crate::units::count_error("points", self.points, ">= 2"));
        }
        Ok(())
    }

    /// The sample frequencies \[Hz\], log-spaced from `low_hz` to `high_hz`.
    pub fn frequencies(&self) -> Vec<f64> {
        let ratio = self.high_hz / self.low_hz;
        (0..self.points)
            .map(|j| self.low_hz * ratio.powf(j as f64 / (self.points - 1) as f64))
            .collect()
    }
}

/// How well a rational fit matches the receptance it was fitted to, over the samples.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FitReport {
    /// Poles of eq. (7) [rad/s], conjugate pairs adjacent, all with Re < 0.
    pub poles: Vec<Complex64>,
    /// Residue of H at each pole [m/(N·s)]: H(s) = Σ rⱼ/(s − pⱼ).
    pub residues: Vec<Complex64>,
    /// Largest |20 lg|H_fit/H|| \[dB\].
    pub max_error_db: f64,
    /// Root mean square of 20 lg|H_fit/H| over the samples \[dB\].
    pub rms_error_db: f64,
    /// Largest |arg(H_fit/H)| \[degrees\].
    pub max_phase_error_deg: f64,
    /// Frequency of the largest magnitude error \[Hz\].
    pub worst_frequency_hz: f64,
}

/// A fitted eq. (7) with its accuracy.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RationalFit {
    /// The fitted transfer function.
    pub receptance: RationalReceptance,
    /// Poles, residues and errors.
    pub report: FitReport,
}

/// Fits eq. (7) of order `options.order` to the point receptance of `track` over `band`.
///
/// # Errors
/// As [`TrackParameters::validate`], [`FitBand::validate`] and [`fit_receptance`].
pub fn fit_track(
    track: &TrackParameters,
    band: &FitBand,
    options: &FitOptions,
) -> Result<RationalFit> {
    track.validate()?;
    band.validate()?;
    let frequencies = band.frequencies();
    let receptance: Vec<Complex64> = frequencies
        .iter()
        .map(|&f| track.point_receptance(f))
        .collect();
    fit_receptance(&frequencies, &receptance, options)
}

/// Fits eq. (7) to receptance samples `receptance` [m/N] at increasing `frequencies_hz`.
///
/// # Errors
/// [`Error::OutOfRange`] for an order below 2, a non-positive tolerance, frequencies that are
/// not positive and increasing, or non-finite or zero samples; [`Error::FitOrderUnsupported`]
/// with fewer than 2N + 1 samples (each sample gives two real equations; the pole search has
/// 2N + 1 unknowns); [`Error::FitInaccurate`] when the largest magnitude error exceeds
/// `options.tolerance_db`; [`Error::Numerical`] if a decomposition fails.
pub fn fit_receptance(
    frequencies_hz: &[f64],
    receptance: &[Complex64],
    options: &FitOptions,
) -> Result<RationalFit> {
    validate_inputs(frequencies_hz, receptance, options)?;
    let order = options.order;
    let low = frequencies_hz[0];
    let high = frequencies_hz[frequencies_hz.len() - 1];
    // Scale s by the band's geometric centre and H by its mean modulus: all numbers O(1).
    let f_ref = (low * high).sqrt();
    let omega_ref = 2.0 * PI * f_ref;
    let h_ref = receptance.iter().map(|h| h.norm()).sum::<f64>() / receptance.len() as f64;
    let s: Vec<Complex64> = frequencies_hz
        .iter()
        .map(|f| Complex64::new(0.0, f / f_ref))
        .collect();
    let h: Vec<Complex64> = receptance.iter().map(|r| r / h_ref).collect();
    let samples: Vec<(Complex64, Complex64)> = s.iter().copied().zip(h.iter().copied()).collect();

    let factored = best_fit(options, &s, &h, &samples, low / f_ref, high / f_ref)?;
    let receptance_fit = unscale(&factored, omega_ref, h_ref);
    let (poles, residues) = poles_and_residues(&factored, omega_ref, h_ref);
    let report = report(&receptance_fit, frequencies_hz, receptance, poles, residues);
    if report.max_error_db > options.tolerance_db {
        return Err(Error::FitInaccurate {
            order,
            max_error_db: report.max_error_db,
            frequency_hz: report.worst_frequency_hz,
            tolerance_db: options.tolerance_db,
        });
    }
    Ok(RationalFit {
        receptance: receptance_fit,
        report,
    })
}

fn validate_inputs(
    frequencies_hz: &[f64],
    receptance: &[Complex64],
    options: &FitOptions,
) -> Result<()> {
    if options.order < 2 {
        return Err(crate::units::count_error(
            "order",
            options.order,
            ">= 2 (eq. 7 needs at least one resonance)",
        ));
    }
    require_positive("tolerance_db", options.tolerance_db, Unit::DB)?;
    if frequencies_hz.len() != receptance.len() {
        return Err(Error::Inconsistent {
            message: format!(
                "{} frequencies but {} receptance samples",
                frequencies_hz.len(),
                receptance.len()
            ),
        });
    }
    let needed = 2 * options.order + 1;
    if frequencies_hz.len() < needed {
        return Err(Error::FitOrderUnsupported {
            order: options.order,
            samples: frequencies_hz.len(),
            needed,
        });
    }
    require_positive("frequencies_hz[0]", frequencies_hz[0], Unit::HZ)?;
    if let Some(j) = (1..frequencies_hz.len()).find(|&j| {
        frequencies_hz[j].partial_cmp(&frequencies_hz[j - 1]) != Some(std::cmp::Ordering::Greater)
    }) {
        return Err(crate::units::limit_error(
            &format!("frequencies_hz[{j}]"),
            frequencies_hz[j],
            Unit::HZ,
            ">",
            format!("frequencies_hz[{}]", j - 1),
            frequencies_hz[j - 1],
        ));
    }
    if let Some(j) = receptance
        .iter()
        .position(|r| !(r.re.is_finite() && r.im.is_finite() && r.norm() > 0.0))
    {
        return Err(Error::Inconsistent {
            message: format!(
                "receptance[{j}] = {} m/N: must be finite and non-zero",
                receptance[j]
            ),
        });
    }
    Ok(())
}

/// Vector fitting for the poles, then the log refinement; of the starting points tried
/// (vector fitting from lightly and from heavily damped starting poles) the best by the
/// criterion wins.
fn best_fit(
    options: &FitOptions,
    s: &[Complex64],
    h: &[Complex64],
    samples: &[(Complex64, Complex64)],
    low: f64,
    high: f64,
) -> Result<Factored> {
    let order = options.order;
    let floor = POLE_FLOOR * low;
    let weight: Vec<f64> = h.iter().map(|h| 1.0 / h.norm()).collect();
    let vf_samples = Samples {
        s,
        h,
        weight: &weight,
    };
    let mut best: Option<(f64, Factored)> = None;
    for damping in [0.01, 0.3] {
        let start: Vec<Pole> = vector_fitting::starting_poles(order, low, high)
            .into_iter()
            .map(|p| match p {
                Pole::Pair(p) => Pole::Pair(Complex64::new(-damping * p.im, p.im)),
                real => real,
            })
            .collect();
        let (normalisation, iterations) = match options.criterion {
            FitCriterion::SanathananKoerner => (Normalisation::Fixed, SK_ITERATIONS),
            _ => (Normalisation::Relaxed, RELOCATIONS),
        };
        let poles = vector_fitting::relocate(&vf_samples, start, iterations, normalisation)?;
        let coefficients = vector_fitting::residues(&vf_samples, &poles);
        let zeros = partial_fraction_zeros(&poles, &coefficients)?;
        let initial = Factored::from_roots(order, &zeros, &poles, samples);
        let (refined, score) = match options.criterion {
            FitCriterion::SanathananKoerner => {
                let mut fixed_point = initial;
                fixed_point.match_gain_relative(samples);
                let score = log_fit::sum_of_squares(&fixed_point, samples);
                (fixed_point, score)
            }
            FitCriterion::LeastSquares => {
                let refined = log_fit::least_squares(initial, samples, floor)?;
                let score = log_fit::sum_of_squares(&refined, samples);
                (refined, score)
            }
            FitCriterion::Minimax => {
                let refined = log_fit::minimax(initial, samples, floor, LAWSON_ROUNDS)?;
                let score = log_fit::max_log_error(&refined, samples);
                (refined, score)
            }
        };
        if best.as_ref().is_none_or(|(m, _)| score < *m) {
            best = Some((score, refined));
        }
    }
    Ok(best.expect("at least one starting point").1)
}

/// Zeros of Σ cₙφₙ(s): roots of its numerator polynomial, from the companion matrix.
fn partial_fraction_zeros(poles: &[Pole], coefficients: &[f64]) -> Result<Vec<Complex64>> {
    let (all_poles, residues) = expand(poles, coefficients);
    let n = all_poles.len();
    let mut numerator = vec![Complex64::new(0.0, 0.0); n];
    for (j, r) in residues.iter().enumerate() {
        let mut product = vec![Complex64::new(1.0, 0.0)];
        for (m, p) in all_poles.iter().enumerate() {
            if m != j {
                product = multiply_complex(&product, &[Complex64::new(1.0, 0.0), -p]);
            }
        }
        for (acc, c) in numerator.iter_mut().zip(&product) {
            *acc += r * c;
        }
    }
    let mut real: Vec<f64> = numerator.iter().map(|c| c.re).collect();
    // A negligible leading coefficient is a zero at infinity, not a huge finite zero.
    let largest = real.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    while real.len() > 1 && real[0].abs() <= 1e-10 * largest {
        real.remove(0);
    }
    polynomial_roots(&real)
}

/// All poles and complex residues of the real basis coefficients.
fn expand(poles: &[Pole], coefficients: &[f64]) -> (Vec<Complex64>, Vec<Complex64>) {
    let mut all_poles = Vec::new();
    let mut residues = Vec::new();
    let mut at = 0;
    for pole in poles {
        match *pole {
            Pole::Real(p) => {
                all_poles.push(Complex64::new(p, 0.0));
                residues.push(Complex64::new(coefficients[at], 0.0));
            }
            Pole::Pair(p) => {
                let r = Complex64::new(coefficients[at], coefficients[at + 1]);
                all_poles.extend([p, p.conj()]);
                residues.extend([r, r.conj()]);
            }
        }
        at += pole.size();
    }
    (all_poles, residues)
}

fn multiply_complex(a: &[Complex64], b: &[Complex64]) -> Vec<Complex64> {
    let mut out = vec![Complex64::new(0.0, 0.0); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

/// Roots of a real polynomial (highest power first) as eigenvalues of its companion matrix.
fn polynomial_roots(coefficients: &[f64]) -> Result<Vec<Complex64>> {
    let degree = coefficients.len() - 1;
    if degree == 0 {
        return Ok(Vec::new());
    }
    let lead = coefficients[0];
    let companion = Mat::<f64>::from_fn(degree, degree, |i, j| {
        if i == 0 {
            -coefficients[j + 1] / lead
        } else if i == j + 1 {
            1.0
        } else {
            0.0
        }
    });
    companion
        .eigenvalues()
        .map_err(|e| Error::Numerical(format!("zeros of the rational fit: {e:?}")))
}

/// Eq. (7) in SI from the scaled fit: s̃ = s/ω_ref, H = h_ref H̃, denominator made monic.
fn unscale(fit: &Factored, omega_ref: f64, h_ref: f64) -> RationalReceptance {
    let (numerator, denominator) = fit.polynomials();
    let n = denominator.len() - 1;
    // Numerator has n coefficients (degree n − 1); a shorter one has leading zeros.
    let padding = n - numerator.len();
    let numerator = (0..n)
        .map(|j| {
            let b = if j < padding {
                0.0
            } else {
                numerator[j - padding]
            };
            h_ref * b * omega_ref.powi(j as i32 + 1)
        })
        .collect();
    let denominator = (1..=n)
        .map(|j| denominator[j] * omega_ref.powi(j as i32))
        .collect();
    RationalReceptance {
        numerator,
        denominator,
    }
}

/// Poles [rad/s] and residues [m/(N·s)] of the fit, pairs adjacent.
fn poles_and_residues(
    fit: &Factored,
    omega_ref: f64,
    h_ref: f64,
) -> (Vec<Complex64>, Vec<Complex64>) {
    let mut scaled = Vec::new();
    for pole in fit.poles() {
        match pole {
            Pole::Real(p) => scaled.push(Complex64::new(p, 0.0)),
            Pole::Pair(p) => scaled.extend([p, p.conj()]),
        }
    }
    let (numerator, _) = fit.polynomials();
    let residues = scaled
        .iter()
        .enumerate()
        .map(|(j, &p)| {
            // r = N(p) / Π_{m≠j}(p − pₘ) for the monic denominator.
            let value = numerator
                .iter()
                .fold(Complex64::new(0.0, 0.0), |acc, &b| acc * p + b);
            let others: Complex64 = scaled
                .iter()
                .enumerate()
                .filter(|&(m, _)| m != j)
                .map(|(_, &q)| p - q)
                .product();
            h_ref * omega_ref * value / others
        })
        .collect();
    let poles = scaled.iter().map(|p| p * omega_ref).collect();
    (poles, residues)
}

fn report(
    fit: &RationalReceptance,
    frequencies_hz: &[f64],
    receptance: &[Complex64],
    poles: Vec<Complex64>,
    residues: Vec<Complex64>,
) -> FitReport {
    // The samples are given at the frequencies, in order: look each one up by its index.
    let index = |f: f64| frequencies_hz.partition_point(|&g| g < f);
    let m = mismatch(
        frequencies_hz,
        |f| fit.receptance(2.0 * PI * f),
        |f| receptance[index(f)],
    );
    FitReport {
        poles,
        residues,
        max_error_db: m.max_error_db,
        rms_error_db: m.rms_error_db,
        max_phase_error_deg: m.max_phase_error_deg,
        worst_frequency_hz: m.worst_frequency_hz,
    }
}
