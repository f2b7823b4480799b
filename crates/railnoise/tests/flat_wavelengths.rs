//! A flat's equivalent roughness on the CNOSSOS-EU wavelength grid (1000 … 0.8 mm): the same
//! energy as its one-third-octave frequency bands.

use railnoise::roughness::RoughnessSpectrum;
use railnoise::scenario::Case;
use railnoise::spectrum::third_octave_bands;
use railnoise::study::run_case;

#[test]
fn the_wavelength_bands_hold_the_energy_of_the_frequency_bands() {
    // At V = 10^1.4 m/s (90.43 km/h) the frequency band of centre 10^{n/10} Hz is exactly the
    // wavelength band of centre 10^{(44−n)/10} mm: each pair holds the same harmonics of the
    // revolution, so their levels agree band by band (to the rounding of a line that falls
    // on a shared edge, the one way they could differ).
    let speed = 10f64.powf(1.4);
    let outcome = run_case(&Case::reference(), speed, &third_octave_bands()).unwrap();
    let lines = &outcome.spectra.spectra.equivalent_roughness;
    let grid = RoughnessSpectrum::of_lines(lines, speed, 30, -1).unwrap();
    assert_eq!(grid.levels_db().len(), 32);
    let mut compared = 0;
    let (mut grid_total, mut band_total) = (0.0, 0.0);
    for (wavelength, &level) in grid.wavelengths().iter().zip(grid.levels_db()) {
        let frequency = speed / wavelength;
        let Some(band) = outcome
            .spectra
            .bands
            .iter()
            .find(|b| (b.band.centre / frequency - 1.0).abs() < 1e-9)
        else {
            // Shorter than the 10 kHz band's wavelength: not resolved by the run's bands.
            assert_eq!(level, f64::NEG_INFINITY, "{wavelength} m");
            continue;
        };
        let from_bands = band.equivalent_roughness_db();
        if from_bands.is_finite() {
            assert!(
                (level - from_bands).abs() < 0.1,
                "{} mm: {level} dB against {from_bands} dB",
                wavelength * 1e3
            );
            grid_total += 10f64.powf(level / 10.0);
            band_total += 10f64.powf(from_bands / 10.0);
            compared += 1;
        }
    }
    // 1000 mm to 2 mm: the 50 Hz to 12.5 kHz bands at this speed, less the 12.5 kHz band.
    assert!(compared >= 25, "{compared}");
    let difference = 10.0 * (grid_total / band_total).log10();
    assert!(difference.abs() < 0.1, "{difference} dB");
}

#[test]
fn a_band_the_record_does_not_resolve_is_empty_and_the_order_is_checked() {
    let speed = 80.0 / 3.6;
    let outcome = run_case(&Case::reference(), speed, &third_octave_bands()).unwrap();
    let lines = &outcome.spectra.spectra.equivalent_roughness;
    let grid = RoughnessSpectrum::of_lines(lines, speed, 30, -1).unwrap();
    // The spectra stop at the 10 kHz band's upper edge, 11.2 kHz: 2 mm at 80 km/h.
    let shortest_resolved = speed / lines.upper_limit;
    for (wavelength, &level) in grid.wavelengths().iter().zip(grid.levels_db()) {
        if *wavelength * 10f64.powf(-0.05) < shortest_resolved {
            assert_eq!(level, f64::NEG_INFINITY, "{wavelength}");
        }
    }
    assert!(RoughnessSpectrum::of_lines(lines, speed, -1, 30).is_err());
    assert!(RoughnessSpectrum::of_lines(lines, 0.0, 30, -1).is_err());
}
