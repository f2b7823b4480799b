//! Spectra benchmarks: the spectra, bands and equivalent roughness of one revolution, and the
//! hybrid check over the Fig. 17 grid.
//!
//! `cargo bench -p railnoise --bench spectra`.

use divan::Bencher;
use railnoise::geometry::{Defect, ParabolicFlat, WheelTrajectory};
use railnoise::hybrid::hybrid_check;
use railnoise::interaction::{simulate, LinearInteraction, SimulationOptions};
use railnoise::paper;
use railnoise::roughness::ImpactSpectra;
use railnoise::scenario::Scenario;
use railnoise::spectrum::{bands_between, third_octave_bands};

fn main() {
    divan::main();
}

const RADIUS: f64 = paper::WHEEL_RADIUS;

/// The new 2 mm flat at 100 kN and 80 km/h: force and x₀ spectra of one revolution (24 000
/// samples), R_eq through eq. (10) on the 1460 lines up to 11.2 kHz, then 31 bands.
#[divan::bench]
fn one_revolution(bencher: Bencher) {
    let read = |_: &str| Err("no files".to_string());
    let system = Scenario::reference().cases(&read).unwrap().remove(0).system;
    let flat = ParabolicFlat::new_flat(Some(2e-3), Some(0.086), RADIUS).unwrap();
    let trajectory = WheelTrajectory::single(Defect::NewFlat(flat), RADIUS).unwrap();
    let speed = 80.0 / 3.6;
    let history = simulate(&system, &trajectory, speed, &SimulationOptions::default())
        .unwrap()
        .history
        .unwrap();
    let interaction = LinearInteraction::of_system(&system).unwrap();
    let bands = third_octave_bands();
    bencher.bench(|| {
        let spectra = ImpactSpectra::new(
            divan::black_box(&history),
            speed,
            RADIUS,
            &interaction,
            &bands,
        )
        .unwrap();
        spectra.band_levels()
    });
}

/// The hybrid check over the Fig. 17 grid (18 cases, each two runs until periodic) on one core.
#[divan::bench(sample_count = 5)]
fn fig17_hybrid_grid(bencher: Bencher) {
    let models = paper::hybrid_models();
    let cases = paper::fig17_grid();
    let bands = bands_between(25.0, 5000.0);
    bencher.bench(|| {
        cases
            .iter()
            .map(|case| hybrid_check(&models, case, &bands).unwrap())
            .collect::<Vec<_>>()
    });
}
