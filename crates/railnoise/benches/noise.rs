//! Noise benchmarks: one sound-power spectrum of a wheel and its track, and Fig. 21.
//!
//! `cargo bench -p railnoise --bench noise`. Targets (issue 11): one spectrum, all components,
//! the finite-element wheel with its radiation table computed beforehand, ≤ 50 ms on one core;
//! Fig. 21 (the four flats of Fig. 13 and the tread-braked roughness × 10 speeds, with the
//! time-domain runs) ≤ 3 s on two cores.

use divan::Bencher;
use railnoise::scenario::{DefectInput, Scenario, NOISE_FIG21_SCENARIO};
use railnoise::study::{noise_sources, noise_sweep, NoiseSetup};

fn main() {
    divan::main();
}

/// The Fig. 21 scenario's noise model: the preset wheel (34 modes below 6 kHz, its shipped
/// radiation table) on the Table 1 track, contact 10 mm off the crown, 24 bands 50 Hz–10 kHz.
fn setup(scenario: &Scenario) -> NoiseSetup {
    NoiseSetup::of_scenario(scenario, &|_| Err("no files".into())).unwrap()
}

/// One spectrum at 100 kN and 0 dB of roughness in every band. Band means run one band after
/// another: one core.
#[divan::bench(sample_count = 10)]
fn one_spectrum_preset_wheel_24_bands(bencher: Bencher) {
    let scenario = Scenario::from_toml(NOISE_FIG21_SCENARIO).unwrap();
    let setup = setup(&scenario);
    let roughness = vec![1e-12; setup.bands.len()];
    bencher.bench(|| {
        divan::black_box(&setup)
            .responses(100e3, &roughness)
            .unwrap()
    });
}

/// Fig. 21 at 10 speeds, 30–120 km/h: the four flats' time-domain runs and the five sources'
/// spectra, on every core (two here); the wheel's modes and the setup are prepared once, as
/// the command prepares them (about 0.8 s and 0.2 s of it, not timed).
#[divan::bench(sample_count = 5)]
fn fig21_four_flats_and_roughness_10_speeds(bencher: Bencher) {
    let scenario = Scenario::from_toml(NOISE_FIG21_SCENARIO).unwrap();
    let setup = setup(&scenario);
    let sources = noise_sources(&scenario, &|_| Err("no files".into())).unwrap();
    let speeds: Vec<f64> = (3..=12).map(|i| 10.0 * f64::from(i)).collect();
    bencher.bench(|| {
        noise_sweep(
            divan::black_box(&setup),
            &sources,
            &speeds,
            &[100.0],
            DefectInput::EquivalentRoughness,
            &|| {},
        )
        .unwrap()
    });
}
