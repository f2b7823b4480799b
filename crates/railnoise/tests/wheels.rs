//! Section 3.3 and 5.3: the two-mass wheel of Fig. 7 and the three-mass wheel of Fig. 15.

use railnoise::spectrum::{bands_between, Band};
use railnoise::wheel::LumpedWheel;

const TAU: f64 = std::f64::consts::TAU;

/// Frequency [Hz] of the extreme of |α| on a 0.01 Hz grid over [from, to].
fn extreme_frequency(wheel: &LumpedWheel, from: f64, to: f64, largest: bool) -> f64 {
    let steps = ((to - from) / 0.01) as usize;
    (0..=steps)
        .map(|i| from + 0.01 * i as f64)
        .map(|f| (f, wheel.receptance(TAU * f).norm()))
        .fold(
            (from, if largest { 0.0 } else { f64::INFINITY }),
            |best, (f, a)| {
                if (largest && a > best.1) || (!largest && a < best.1) {
                    (f, a)
                } else {
                    best
                }
            },
        )
        .0
}

/// Band level of the receptance, 10 log₁₀ of the mean of |α|² over 200 log-spaced
/// frequencies in the band [dB re 1 m/N].
fn band_level(wheel: &LumpedWheel, band: &Band) -> f64 {
    10.0 * band
        .log_mean(200, |f| wheel.receptance(TAU * f).norm_sqr())
        .log10()
}

#[test]
fn two_mass_trough_at_459_hz() {
    // √(k_w/M_w)/2π = 459.4 Hz; the damping and the contact mass move it by a fraction of a Hz.
    let trough = extreme_frequency(&LumpedWheel::two_mass(), 300.0, 700.0, false);
    assert!((trough - 459.0).abs() <= 2.0, "trough at {trough:.2} Hz");
}

#[test]
fn three_mass_resonance_near_1688_hz() {
    let wheel = LumpedWheel::three_mass();
    let peak = extreme_frequency(&wheel, 1000.0, 3000.0, true);
    assert!(
        (1650.0..=1720.0).contains(&peak),
        "resonance at {peak:.2} Hz"
    );
    // Lightly damped: the half-power bandwidth is a few tenths of a hertz, a loss factor of
    // order 1e-4 (section 5.1).
    let peak_level = wheel.receptance(TAU * peak).norm();
    let above = (0..20000)
        .map(|i| peak + 0.001 * i as f64)
        .find(|f| wheel.receptance(TAU * f).norm() < peak_level / 2f64.sqrt())
        .unwrap();
    let loss_factor = 2.0 * (above - peak) / peak;
    assert!(loss_factor < 1e-3, "loss factor {loss_factor:.2e}");
}

#[test]
fn three_mass_wheel_matches_the_two_mass_wheel_below_1_khz() {
    let (two, three) = (LumpedWheel::two_mass(), LumpedWheel::three_mass());
    let worst = bands_between(20.0, 800.0)
        .into_iter()
        .map(|b| {
            (
                (band_level(&three, &b) - band_level(&two, &b)).abs(),
                b.nominal,
            )
        })
        .fold((0.0, 0.0), |w, d| if d.0 > w.0 { d } else { w });
    assert!(
        worst.0 < 1.0,
        "{:.2} dB in the {} Hz band",
        worst.0,
        worst.1
    );
}
