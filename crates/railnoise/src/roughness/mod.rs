//! Roughness: the equivalent roughness of an impact (section 5.2, eq. 10; section 6.1), and
//! the roughness spectra of rolling noise.
//!
//! The force of a time-domain run over one wheel revolution is periodic; its line spectrum
//! turned back through eq. (9) is the roughness that a linear model would need to produce the
//! same force: the input a frequency-domain noise model takes. [`ImpactSpectra`] holds, for one
//! revolution, the force, the defect input x₀ and the equivalent roughness R_eq as line spectra
//! and gives their one-third-octave levels against frequency and wavelength λ = V/f.
//!
//! # Roughness spectra in wavelength bands
//!
//! A [`RoughnessSpectrum`] holds levels L_j [dB re 1 µm] of one-third-octave **wavelength**
//! bands: band j has the exact centre λ_j = 10^{j/10} mm (1000 mm is j = 30, 0.8 mm is
//! j = −1, 0.794 mm exactly) and edges λ_j G^{±1/6} with the base-10 octave ratio
//! G = 10^{3/10} of [`crate::spectrum`], so that at a speed V the wavelength bands map onto
//! the frequency bands f = V/λ of IEC 61260-1 with the same edges when V/f_m is a band centre.
//! Wavelengths read from a table or a file are snapped to the nearest exact centre (within a
//! quarter band), so that nominal labels (31.5 mm, or the directive's 120 mm and 12 mm) name
//! their band.
//!
//! * [`WheelRoughness`] and [`RailRoughness`]: the CNOSSOS-EU Table G-1 spectra (wheel: cast
//!   iron tread, composite, disc brake; rail: the EN ISO 3095:2013 limit and an average
//!   network, as in force since Delegated Directive (EU) 2021/1226 and as in the 2015 text),
//!   on the directive's 32 bands from 1000 mm to 0.8 mm, compiled in from `data/` with their
//!   sources.
//! * [`RoughnessSpectrum::from_csv`]: a user's spectrum, header `wavelength_m,level_db` or
//!   `wavelength_mm,level_db`.
//! * [`RoughnessSpectrum::incoherent_sum`]: wheel plus rail, energies added band by band.
//! * [`RoughnessSpectrum::filtered`]: a contact filter ([`crate::contact::ContactFilter`])
//!   added in each wavelength band.
//!
//! **Re-binning into frequency bands** ([`RoughnessSpectrum::frequency_mean_squares`]). The
//! spectral density of the roughness is taken constant in spatial frequency 1/λ (a linear
//! measure: constant in wavenumber 2π/λ, and at a speed in frequency f = V/λ) within each
//! wavelength band: band j carries its mean square r_j² = (1 µm)² 10^{L_j/10} spread evenly
//! over [1/(λ_j G^{1/6}), G^{1/6}/λ_j]. A frequency band [f_l, f_u] at speed V is the range
//! [f_l/V, f_u/V] of 1/λ, and receives from each wavelength band r_j² times the length of the
//! overlap over the length of the wavelength band. Energy is conserved exactly: frequency
//! bands that cover all the wavelength bands hold their total mean square.

mod equivalent;
mod spectrum;
mod tables;

pub use equivalent::{equivalent_roughness, ImpactSpectra, OverallLevels, RoughnessBand};
pub use spectrum::RoughnessSpectrum;
pub use tables::{
    RailRoughness, WheelRoughness, CNOSSOS_2015_WAVELENGTH_TABLES_CSV, RAIL_ROUGHNESS_CSV,
    WHEEL_ROUGHNESS_CSV,
};
