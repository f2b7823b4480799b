//! Decay of vibration along the rail: the decay rate of a free wave and the track decay rate
//! (TDR) of EN 15461 from the transfer receptances of [`TrackParameters`].
//!
//! Decay rates are in dB/m of vibration level (20 lg of amplitude). A wave e^{−ikx} loses
//! 20 lg(e) |Im k| ≈ 8.686 |Im k| dB per metre.

use std::f64::consts::E;

use num_complex::Complex64;

use crate::track::TrackParameters;

/// 20 lg(e): dB of amplitude per neper.
pub(crate) const DB_PER_NEPER: f64 = 8.685_889_638_065_037;

/// Measurement positions of EN 15461 (and EN ISO 3095) along the rail, in multiples of the
/// sleeper spacing from the excitation point: dense near the load, sparse far away, to 66 bays.
pub const EN_15461_POSITIONS: [f64; 29] = [
    0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0,
    10.0, 12.0, 16.0, 20.0, 24.0, 30.0, 36.0, 42.0, 48.0, 54.0, 66.0,
];

/// Decay rate [dB/m] of the least attenuated of the two free waves at `frequency_hz`:
/// 20 lg(e) · min |Im kⱼ|. Above the pad resonance this is the propagating bending wave; below
/// it both waves are near-evanescent and the value is that of the slower-decaying one.
pub fn wave_decay_rate(track: &TrackParameters, frequency_hz: f64) -> f64 {
    let slowest = track
        .waves(frequency_hz)
        .wavenumbers
        .iter()
        .map(|k| k.im.abs())
        .fold(f64::INFINITY, f64::min);
    DB_PER_NEPER * slowest
}

/// Track decay rate [dB/m] at `frequency_hz`, from the transfer receptances on the EN 15461
/// grid ([`EN_15461_POSITIONS`] × `sleeper_spacing`), see [`decay_rate_from_responses`].
///
/// For a continuously supported rail the position of the load within the bay is immaterial.
pub fn track_decay_rate(track: &TrackParameters, frequency_hz: f64) -> f64 {
    let waves = track.waves(frequency_hz);
    let positions: Vec<f64> = EN_15461_POSITIONS
        .iter()
        .map(|n| n * track.sleeper_spacing)
        .collect();
    let responses: Vec<Complex64> = positions.iter().map(|&x| waves.receptance(x)).collect();
    decay_rate_from_responses(&positions, &responses)
}

/// The EN 15461 estimator DR = 10 lg(e) / Σₙ |Y(xₙ)/Y(x₀)|² Δxₙ [dB/m].
///
/// `positions_m` start at the excitation point x₀ and increase; `responses` are any transfer
/// functions (receptance, mobility or accelerance: only ratios enter) at those positions.
/// Δxₙ is the length of rail each position stands for: half the distance to each neighbour,
/// one-sided at the ends. For an exponential decay e^{−βx} the sum approximates
/// ∫₀^∞ e^{−2βx} dx = 1/(2β), so DR → 20 lg(e) β. A decay too slow to be complete at the last
/// position is over-estimated (the standard's lower limit of validity).
///
/// # Panics
/// If the slices differ in length or hold fewer than two positions (a programming error).
pub fn decay_rate_from_responses(positions_m: &[f64], responses: &[Complex64]) -> f64 {
    assert_eq!(
        positions_m.len(),
        responses.len(),
        "one response per position"
    );
    assert!(positions_m.len() >= 2, "at least two positions");
    let reference = responses[0].norm_sqr();
    let last = positions_m.len() - 1;
    let sum: f64 = (0..=last)
        .map(|n| {
            let before = positions_m[n.saturating_sub(1)];
            let after = positions_m[(n + 1).min(last)];
            let interval = (after - before) / 2.0;
            responses[n].norm_sqr() / reference * interval
        })
        .sum();
    10.0 * E.log10() / sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponential_decay_is_recovered() {
        // |Y|² = e^{−2βx} on the standard grid: the estimator is a trapezoidal rule, so the
        // error is second order in β Δx. At 6 dB/m the decay is complete by 10 m and the rule
        // is within 2 % on this grid (spacing 0.15 m near the load, where most of the sum is).
        let positions: Vec<f64> = EN_15461_POSITIONS.iter().map(|n| n * 0.6).collect();
        let rate_db_per_m = 6.0;
        let beta = rate_db_per_m / DB_PER_NEPER;
        let responses: Vec<Complex64> = positions
            .iter()
            .map(|x| Complex64::from_polar((-beta * x).exp(), 3.0 * x))
            .collect();
        let estimate = decay_rate_from_responses(&positions, &responses);
        assert!(
            (estimate / rate_db_per_m - 1.0).abs() < 0.02,
            "estimate {estimate} dB/m"
        );
    }

    /// 10 lg(e) / ∫₀^∞ |α(x)/α(0)|² dx with the integral in closed form (half of
    /// [`crate::track::RailWaves::squared_integral`], which covers both sides).
    fn continuous_decay_rate(track: &TrackParameters, frequency_hz: f64) -> f64 {
        let waves = track.waves(frequency_hz);
        10.0 * E.log10() * waves.receptance(0.0).norm_sqr() / (waves.squared_integral() / 2.0)
    }

    #[test]
    fn grid_estimate_approximates_the_continuous_integral() {
        // The 29 positions sample |α(x)|² finely where it is large; on Table 1 the trapezoidal
        // estimate stays within 2 % of the exact integral from the sleeper resonance (16 dB/m)
        // to the slowest decay (about 1 dB/m near 2 kHz), which the grid still resolves.
        let track = TrackParameters::table_1();
        let mut worst = (0.0, 0.0);
        for f in [100.0, 250.0, 500.0, 1000.0, 2000.0, 5000.0] {
            let error =
                (track_decay_rate(&track, f) / continuous_decay_rate(&track, f) - 1.0).abs();
            if error > worst.1 {
                worst = (f, error);
            }
        }
        assert!(
            worst.1 < 0.02,
            "worst {:.2} % at {} Hz",
            100.0 * worst.1,
            worst.0
        );
    }

    #[test]
    fn far_field_decay_is_that_of_the_propagating_wave() {
        // Above the pad resonance (about 500 Hz) and far from the load only the propagating
        // wave is left (the evanescent one is down by e^{-100}): the level drops by
        // 20 lg(e) |Im k| per metre between 20 and 30 m.
        let track = TrackParameters::table_1();
        for f in [1000.0, 1500.0, 4000.0] {
            let wave = wave_decay_rate(&track, f);
            let near = track.transfer_receptance(f, 20.0).norm();
            let far = track.transfer_receptance(f, 30.0).norm();
            let slope = 20.0 * (near / far).log10() / 10.0;
            assert!(
                (slope / wave - 1.0).abs() < 1e-9,
                "{f} Hz: slope {slope}, wave {wave}"
            );
        }
    }
}
