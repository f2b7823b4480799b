//! Time-domain impact benchmarks: one revolution of the reference case, and the Fig. 13 sweep.
//!
//! `cargo bench -p railnoise --bench impact`. The per-step figure is the revolution time over
//! its RK4 steps (divan's items/s throughput is steps per second).

use divan::counter::ItemsCount;
use divan::Bencher;
use railnoise::geometry::{Defect, ParabolicFlat, WheelTrajectory};
use railnoise::interaction::{simulate, CoupledSystem, SimulationOptions, Simulator};
use railnoise::paper;
use railnoise::scenario::Scenario;

fn main() {
    divan::main();
}

const RADIUS: f64 = paper::WHEEL_RADIUS;

fn reference_system() -> CoupledSystem {
    let read = |_: &str| Err("no files".to_string());
    Scenario::reference().cases(&read).unwrap().remove(0).system
}

fn flat(depth: f64, length: f64) -> WheelTrajectory {
    WheelTrajectory::single(
        Defect::RoundedFlat(ParabolicFlat::rounded_flat(depth, length, RADIUS).unwrap()),
        RADIUS,
    )
    .unwrap()
}

/// Benchmarks one revolution of the reference case at 80 km/h, counting RK4 steps.
fn revolution(bencher: Bencher, options: SimulationOptions) {
    let system = reference_system();
    let trajectory = flat(2e-3, 0.121);
    let steps = simulate(&system, &trajectory, 80.0 / 3.6, &options)
        .unwrap()
        .steps;
    bencher
        .counter(ItemsCount::new(steps))
        .bench(|| simulate(&system, divan::black_box(&trajectory), 80.0 / 3.6, &options).unwrap());
}

/// One full revolution, summary only (no history, no early stop).
#[divan::bench]
fn reference_revolution(bencher: Bencher) {
    revolution(
        bencher,
        SimulationOptions {
            record_history: false,
            ..SimulationOptions::default()
        },
    );
}

/// One revolution with the time history recorded, as `railnoise run` does.
#[divan::bench]
fn reference_revolution_with_history(bencher: Bencher) {
    revolution(bencher, SimulationOptions::default());
}

/// The sweep of Fig. 13 on one core: new and rounded flats of 1 and 2 mm × 10…200 km/h at
/// 100 kN, summary only with the early stop, one prepared system as `railnoise sweep` uses.
#[divan::bench(sample_count = 20)]
fn fig13_sweep(bencher: Bencher) {
    let flats = [
        flat(2e-3, 0.121),
        flat(1e-3, 0.0858),
        flat(2e-3, 0.086),
        flat(1e-3, 0.0607),
    ];
    let sweep = || {
        let simulator =
            Simulator::new(reference_system(), SimulationOptions::summary_only()).unwrap();
        flats
            .iter()
            .flat_map(|f| (1..=20).map(move |k| (f, 10.0 * k as f64)))
            .map(|(f, v)| simulator.run(f, v / 3.6).unwrap().steps)
            .sum::<usize>()
    };
    let steps = sweep();
    bencher.counter(ItemsCount::new(steps)).bench(sweep);
}

/// The Fig. 13 sweep as `railnoise sweep` computes it (issue 13's starting point): the four
/// flats × 10…200 km/h at 100 kN, every revolution recorded for its spectra, band levels and
/// R_eq 10 Hz–10 kHz. Run with `RAYON_NUM_THREADS=1` for the one-core figure.
#[divan::bench(sample_count = 10)]
fn fig13_sweep_with_spectra(bencher: Bencher) {
    use railnoise::paper;
    use railnoise::scenario::Case;
    use railnoise::spectrum::third_octave_bands;
    let case = Case::reference();
    let flats: Vec<Case> = paper::fig13_flats()
        .into_iter()
        .map(|flat| case.with_defect(flat).unwrap())
        .collect();
    let speeds: Vec<f64> = (1..=20).map(|i| 10.0 * f64::from(i)).collect();
    let bands = third_octave_bands();
    bencher.bench(|| railnoise::study::sweep(&flats, &speeds, &[100.0], &bands, &|| {}).unwrap());
}
