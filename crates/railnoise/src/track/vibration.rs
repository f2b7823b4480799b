//! Vibration of the rail and sleepers along the track for the noise stage: the integrals over
//! the whole rail of the squared response to a unit point force, which set the sound power the
//! rail and sleepers radiate (Thompson, *Railway Noise and Vibration*, 2009, ch. 6: the power
//! of a radiating rail is ρ₀c₀ σ P ∫⟨v²⟩ dx).
//!
//! # Conventions
//! Those of [`TrackParameters`]: time dependence e^{iωt}, a unit harmonic force at x = 0,
//! responses as sums of waves Σⱼ Aⱼ e^{−ikⱼ|x|} with Im kⱼ < 0 when damped. Velocity is iω times
//! displacement. All integrals are per unit force amplitude squared, over both sides of the
//! load: for a force of complex amplitude F the time average of ∫ v² dx is ½ |F|² times the
//! value here (|F_rms|² times it for an rms force).

use std::f64::consts::PI;

use num_complex::Complex64;

use super::decay::{wave_decay_rate, DB_PER_NEPER};
use super::TrackParameters;

/// ∫_{−∞}^{∞} |Σⱼ Aⱼ e^{−ikⱼ|x|}|² dx in closed form [amplitude² · m].
///
/// Each side contributes Σⱼ Σₗ Aⱼ conj(Aₗ) ∫₀^∞ e^{−i(kⱼ − conj kₗ)x} dx, and
/// ∫₀^∞ e^{−i(kⱼ − conj kₗ)x} dx = 1/(i(kⱼ − conj kₗ)) because Im(kⱼ − conj kₗ) = Im kⱼ + Im kₗ
/// < 0. The double sum is real (its (j, l) and (l, j) terms are conjugate); the cross terms are
/// kept, so the result is exact for any number of waves, near field included.
///
/// Infinite when a wave with non-zero amplitude does not decay (Im k ≥ 0: an undamped
/// propagating wave carries its energy to infinity).
///
/// # Panics
/// If the slices differ in length (a programming error).
pub fn wave_sum_squared_integral(wavenumbers: &[Complex64], amplitudes: &[Complex64]) -> f64 {
    assert_eq!(
        wavenumbers.len(),
        amplitudes.len(),
        "one amplitude per wave"
    );
    let waves = || {
        wavenumbers
            .iter()
            .zip(amplitudes)
            .filter(|(_, a)| a.norm() > 0.0)
    };
    if waves().any(|(k, _)| k.im >= 0.0) {
        return f64::INFINITY;
    }
    let one_side: Complex64 = waves()
        .flat_map(|(kj, aj)| {
            waves().map(move |(kl, al)| aj * al.conj() / (Complex64::i() * (kj - kl.conj())))
        })
        .sum();
    2.0 * one_side.re
}

/// The rail and sleeper vibration integrals of a continuously supported track at one
/// frequency, per unit force amplitude squared (module conventions).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackVibration {
    /// Frequency \[Hz\].
    pub frequency_hz: f64,
    /// Rail: ∫|w(x)|² dx per |F|² [m³/N²].
    pub rail_displacement: f64,
    /// Rail: ∫|v(x)|² dx = ω² ∫|w|² dx per |F|² [m³/(N² s²)].
    pub rail_velocity: f64,
    /// Sleepers, smeared along the rail: ∫|w_s(x)|² dx per |F|² [m³/N²]. A sleeper at xₙ moves
    /// as w_s(xₙ), so Σₙ |w_s(xₙ)|² ≈ this integral over the sleeper spacing.
    pub sleeper_displacement: f64,
    /// Sleepers: ω² ∫|w_s|² dx per |F|² [m³/(N² s²)].
    pub sleeper_velocity: f64,
}

/// The vibration integrals of `track` at `frequency_hz` in closed form
/// ([`wave_sum_squared_integral`] over [`TrackParameters::waves`]); the sleeper follows the rail
/// through the pad, w_s = w · [`TrackParameters::sleeper_displacement_ratio`], a factor that
/// does not depend on x.
pub fn track_vibration(track: &TrackParameters, frequency_hz: f64) -> TrackVibration {
    let omega = 2.0 * PI * frequency_hz;
    let rail = track.waves(frequency_hz).squared_integral();
    let sleeper = track.sleeper_displacement_ratio(frequency_hz).norm_sqr() * rail;
    TrackVibration {
        frequency_hz,
        rail_displacement: rail,
        rail_velocity: omega * omega * rail,
        sleeper_displacement: sleeper,
        sleeper_velocity: omega * omega * sleeper,
    }
}

/// The single-wave estimate of ∫|w|² dx [m³/N²] from the point receptance and the decay rate:
/// 20 lg(e) |α(0)|² / Δ.
///
/// If one wave |w|² = |w₀|² e^{−2β|x|} carried all the response, each side would contribute
/// ∫₀^∞ |w₀|² e^{−2βx} dx = |w₀|²/(2β) and both sides |w₀|²/β; with the decay rate
/// Δ = 20 lg(e) β [dB/m] ([`wave_decay_rate`]) that is 20 lg(e) |w₀|²/Δ ≈ 8.686 |w₀|²/Δ. Here
/// w₀ = α(0) includes the near field at the load, as a measured point mobility would.
pub fn single_wave_estimate(track: &TrackParameters, frequency_hz: f64) -> f64 {
    DB_PER_NEPER * track.point_receptance(frequency_hz).norm_sqr()
        / wave_decay_rate(track, frequency_hz)
}

/// The single-wave estimate with the propagating wave's own amplitude at the load instead of
/// the point receptance: 20 lg(e) |A_p|²/Δ, A_p the amplitude of the less attenuated wave.
/// Where the near-field wave is still large at the load (Table 1: 1–3 kHz) this leaves it out
/// of |w₀|², as it is nearly out of the integral.
pub fn propagating_wave_estimate(track: &TrackParameters, frequency_hz: f64) -> f64 {
    let waves = track.waves(frequency_hz);
    let slowest = usize::from(waves.wavenumbers[1].im.abs() < waves.wavenumbers[0].im.abs());
    DB_PER_NEPER * waves.amplitudes[slowest].norm_sqr() / wave_decay_rate(track, frequency_hz)
}

/// 2 ∫₀^L |r(x)|² dx by the trapezoidal rule with `steps` intervals: the quadrature the closed
/// forms of this module and of `lateral` are tested against.
#[cfg(test)]
pub(crate) fn trapezoidal_squared_integral(
    response: impl Fn(f64) -> Complex64,
    length: f64,
    steps: usize,
) -> f64 {
    let h = length / steps as f64;
    let value = |n: usize| response(n as f64 * h).norm_sqr();
    let inner: f64 = (1..steps).map(value).sum();
    2.0 * h * (inner + (value(0) + value(steps)) / 2.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::continuous::complex_stiffness;

    #[test]
    fn closed_form_equals_quadrature() {
        // Trapezoidal rule over 0 ≤ x ≤ L, L = 30 / min |Im k| (the tail is below e^{−60}),
        // 2·10⁶ steps: the error is O(h² |Re k|²) ≈ 1e-9 relative at 5 kHz on this rail,
        // three orders below the 1e-6 asked of the closed form.
        let track = TrackParameters::table_1();
        for f in [100.0, 1000.0, 5000.0] {
            let waves = track.waves(f);
            let slowest = waves
                .wavenumbers
                .iter()
                .map(|k| k.im.abs())
                .fold(f64::INFINITY, f64::min);
            let quadrature =
                trapezoidal_squared_integral(|x| waves.receptance(x), 30.0 / slowest, 2_000_000);
            let exact = waves.squared_integral();
            let error = (exact / quadrature - 1.0).abs();
            assert!(error < 1e-6, "{f} Hz: relative error {error:e}");
        }
    }

    #[test]
    fn one_propagating_wave_gives_the_single_wave_estimate() {
        // 20 lg(e) |α(0)|²/Δ is within 0.1 dB of the exact integral from 3.15 to 5 kHz, where
        // the near-field wave at the load is small against the propagating one. Lower, the
        // near field adds to |α(0)|² but hardly to the integral (+0.12 dB at 2.5 kHz, +1.0 dB
        // at 1 kHz); above about 5 kHz the second Timoshenko wave propagates too and the
        // estimate, built on the less damped one, is 2.4 dB off at 6.3 kHz.
        let track = TrackParameters::table_1();
        let error_db = |f: f64| {
            10.0 * (single_wave_estimate(&track, f) / track.waves(f).squared_integral()).log10()
        };
        for f in [3150.0, 4000.0, 5000.0] {
            assert!(error_db(f).abs() < 0.1, "{f} Hz: {:.3} dB", error_db(f));
        }
        for (f, above_db) in [(1000.0, 0.5), (6300.0, 2.0)] {
            assert!(error_db(f) > above_db, "{f} Hz: {:.3} dB", error_db(f));
        }
    }

    #[test]
    fn the_propagating_wave_alone_gives_the_integral_from_1_6_to_5_khz() {
        // With the propagating wave's own amplitude the near field is out of the estimate as it
        // is out of the integral: within 0.1 dB over the bands 1.6–5 kHz of the Table 1 track,
        // where the point-receptance estimate is up to 1 dB high.
        let track = TrackParameters::table_1();
        for band in crate::spectrum::bands_between(1600.0, 5000.0) {
            let f = band.centre;
            let error_db = 10.0
                * (propagating_wave_estimate(&track, f) / track.waves(f).squared_integral())
                    .log10();
            assert!(
                error_db.abs() < 0.1,
                "{} Hz: {error_db:.3} dB",
                band.nominal
            );
        }
    }

    #[test]
    fn sleeper_carries_the_force_through_the_pad() {
        // The pad force per length k_p (w − w_s) equals K w, and also drives the ballast and
        // sleeper inertia, (k_b − m_s ω²) w_s: two closed forms, rounding only.
        let track = TrackParameters::table_1();
        for f in [50.0, 250.0, 2000.0] {
            let ratio = track.sleeper_displacement_ratio(f);
            let pad = complex_stiffness(track.pad_stiffness, track.pad_loss_factor);
            let through_pad = pad * (1.0 - ratio);
            let k = track.foundation_stiffness(f);
            assert!((through_pad / k - 1.0).norm() < 1e-12, "{f} Hz");
            let vibration = track_vibration(&track, f);
            let expected = ratio.norm_sqr() * vibration.rail_displacement;
            assert_eq!(vibration.sleeper_displacement, expected);
        }
    }

    #[test]
    fn an_undamped_propagating_wave_has_no_finite_integral() {
        let waves = TrackParameters::table_1().undamped().waves(2000.0);
        assert_eq!(waves.squared_integral(), f64::INFINITY);
    }
}
