//! Section 5.3: the hybrid method against direct integration with the three-mass wheel of
//! Fig. 15 (Figs. 16 and 17).

use railnoise::hybrid::{hybrid_check, HybridBand, PERIODIC_TOLERANCE};
use railnoise::paper;
use railnoise::spectrum::{bands_between, Band};

/// The bands of Figs. 16 and 17: 25 Hz to 5 kHz.
fn bands() -> Vec<Band> {
    bands_between(25.0, 5000.0)
}

/// The band where `value` is largest in magnitude: (value, nominal frequency). Bands between
/// two harmonics (25 Hz at 160 km/h) hold no line and compare nothing.
fn worst(bands: &[HybridBand], value: impl Fn(&HybridBand) -> f64) -> (f64, f64) {
    bands
        .iter()
        .filter(|b| b.direct.lines > 0)
        .map(|b| (value(b), b.band.nominal))
        .reduce(|a, b| if b.0.abs() > a.0.abs() { b } else { a })
        .expect("at least one band")
}

#[test]
fn fig16_direct_and_hybrid_agree_and_the_correction_is_at_the_resonance() {
    let comparison = hybrid_check(&paper::hybrid_models(), &paper::fig16_case(), &bands()).unwrap();
    assert!(comparison
        .periodic_change
        .iter()
        .all(|c| c.is_some_and(|c| c <= PERIODIC_TOLERANCE)));
    // "The result from the two methods (direct and hybrid) agree closely": 1 dB per band.
    let (error, band) = worst(&comparison.bands, HybridBand::error_db);
    assert!(
        error.abs() < 1.0,
        "direct − hybrid = {error:.2} dB at {band} Hz"
    );
    // "This correction is small below 1 kHz, but up to 12 dB in the band containing the
    // resonance": ≥ 8 dB in the 1600 Hz band (1413–1778 Hz holds the 1679 Hz resonance),
    // < 1 dB in every band below 1 kHz.
    let resonance = comparison
        .bands
        .iter()
        .find(|b| b.band.contains(1679.0))
        .unwrap();
    assert_eq!(resonance.band.nominal, 1600.0);
    assert!(
        resonance.correction_db() >= 8.0,
        "correction {:.2} dB at the resonance",
        resonance.correction_db()
    );
    let below: Vec<HybridBand> = comparison
        .bands
        .iter()
        .copied()
        .filter(|b| b.band.upper <= 1000.0)
        .collect();
    let (correction, band) = worst(&below, HybridBand::correction_db);
    assert!(
        correction.abs() < 1.0,
        "correction {correction:.2} dB at {band} Hz"
    );
}

#[test]
fn fig17_the_hybrid_error_stays_below_2_db_over_the_grid() {
    // Loads of 25, 50 and 100 kN × 40, 80 and 160 km/h × new flats of 1 and 2 mm: "the error
    // in this band is found to be less than 2 dB in every case", and very small elsewhere.
    let models = paper::hybrid_models();
    let bands = bands();
    let mut worst_case = (0.0, 0.0, String::new());
    for case in paper::fig17_grid() {
        let comparison = hybrid_check(&models, &case, &bands).unwrap();
        let (error, band) = worst(&comparison.bands, HybridBand::error_db);
        if error.abs() > f64::abs(worst_case.0) {
            worst_case = (error, band, case.label.clone());
        }
    }
    let (error, band, label) = worst_case;
    assert!(
        error.abs() < 2.0,
        "direct − hybrid = {error:.2} dB at {band} Hz for {label}"
    );
}
