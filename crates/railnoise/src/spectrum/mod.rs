//! Signal processing that knows no physics: the Fourier series of a periodic record,
//! one-third-octave bands, levels in decibels, the A-weighting, log frequency axes, and band
//! means of sharply peaked functions ([`band_mean`]).
//!
//! # Conventions (stated once, for the whole crate)
//!
//! **Line spectrum.** A record x_k = x(k h), k = 0 … N − 1, that covers exactly one period
//! T = N h has the discrete Fourier transform X_m = Σ_k x_k e^{−2πi mk/N} (the unnormalised
//! forward transform of realfft). The Fourier series of the periodic signal has the
//! coefficients c_m = X_m / N at the harmonics f_m = m f₁, f₁ = 1/T. A [`LineSpectrum`] holds
//! the **one-sided rms spectrum**
//!
//! > a₀ = c₀ (the mean),  a_m = √2 c_m for 0 < m < N/2,  a_{N/2} = c_{N/2} (even N only),
//!
//! so that |a_m| is the rms value of the harmonic at f_m and arg a_m its phase against a
//! cosine: the record is x(t) = a₀ + Σ_{m ≥ 1} √2 |a_m| cos(2π f_m t + arg a_m) (the Nyquist
//! line without the √2). This is pyfar's "rms" normalisation. Parseval's theorem reads
//! (1/N) Σ_k x_k² = Σ_m |a_m|², and the mean square of the fluctuation x − x̄ is Σ_{m ≥ 1} |a_m|².
//! A linear relation between two signals (a receptance, eq. 9) acts on the a_m line by line,
//! as it does on the c_m.
//!
//! **Bands.** One-third octaves of IEC 61260-1:2014, base 10 ([`Band`]): exact mid-band
//! frequencies 1000 Hz · 10^{3x/30}, edges at 10^{±1/20} of them, nominal labels 10 Hz … 10 kHz
//! ([`third_octave_bands`]). The mean square in a band is the sum of |a_m|² over the lines in
//! it. A line exactly on an edge belongs to the band above the edge (lower edge included,
//! upper excluded), so that every line is counted once. A band that holds no line has a mean
//! square of zero and a level of −∞ dB. A band reaching above the frequency up to which the
//! spectrum is complete (the Nyquist frequency 1/(2h) of the record) is refused.
//!
//! **Levels.** L = 10 log₁₀(mean square / ref²) dB, computed in one place ([`level_db`]) with
//! the named references of [`Reference`]: force 1 N, displacement and roughness 1 µm,
//! velocity 10⁻⁹ m/s.
//!
//! **Kinks.** The line spectrum of a revolution takes out the slope jumps of its signal at
//! known times before the discrete transform and puts their lines back exactly ([`SlopeJump`]):
//! the lines then err by O((ωh)⁴) instead of O((ωh)²) of themselves.
//!
//! **A-weighting.** IEC 61672-1:2013 Annex E ([`a_weighting_db`]).

mod adaptive;
mod axis;
mod bands;
mod chirp;
mod fourier;
mod kinks;
pub(crate) mod lanes;
mod levels;
mod table;
mod transform;
mod weighting;

pub use adaptive::{band_mean, band_means, Peak};
pub use axis::log_spaced;
pub use bands::{bands_between, third_octave_bands, Band, BandLevel, OCTAVE_RATIO};
pub use fourier::{LineSpectrum, PeriodRecord};
pub use kinks::SlopeJump;
pub use levels::{level_db, Reference};
pub(crate) use table::{commented_csv, compiled_column};
pub use weighting::a_weighting_db;
