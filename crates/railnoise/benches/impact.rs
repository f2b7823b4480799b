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

/// The Fig. 13 sweep as `railnoise sweep` computes it: the four flats × 10…200 km/h at
/// 100 kN, each revolution recorded until it has settled (the rest in closed form) for its
/// spectra, band levels and R_eq 10 Hz–10 kHz, keeping the levels
/// ([`railnoise::study::sweep_levels`]). Run with `RAYON_NUM_THREADS=1` for the one-core
/// figure.
#[divan::bench(sample_count = 10)]
fn fig13_sweep_with_spectra(bencher: Bencher) {
    let (flats, speeds, bands) = fig13_grid();
    bencher.bench(|| {
        railnoise::study::sweep_levels(&flats, &speeds, &[100.0], &bands, &|| {}).unwrap()
    });
}

/// The 240-case sweep of `railnoise sweep scenarios/flats-fig13.toml --speeds-kmh 10:200:10
/// --loads-kn 25,50,100`, with spectra, keeping the levels as the command does. Its time with
/// `RAYON_NUM_THREADS=1` and `=2` gives the parallel efficiency.
#[divan::bench(sample_count = 10)]
fn sweep_240_with_spectra(bencher: Bencher) {
    let (flats, speeds, bands) = fig13_grid();
    let loads = [25.0, 50.0, 100.0];
    bencher
        .bench(|| railnoise::study::sweep_levels(&flats, &speeds, &loads, &bands, &|| {}).unwrap());
}

/// One point of that sweep split in two, at 10 and 80 km/h: the integration of the reference
/// case up to its settled tail (counting RK4 steps) …
#[divan::bench(args = [10.0, 80.0])]
fn reference_point_integration(bencher: Bencher, speed_kmh: f64) {
    let (case, simulator, _) = reference_point();
    let steps = simulator
        .run(&case.trajectory, speed_kmh / 3.6)
        .unwrap()
        .steps;
    bencher.counter(ItemsCount::new(steps)).bench(|| {
        simulator
            .run(&case.trajectory, divan::black_box(speed_kmh / 3.6))
            .unwrap()
    });
}

/// … and the rest of the point's pipeline on its response: force and x₀ spectra with the
/// tail and the kinks, R_eq, band levels and overall levels (counting the samples of the
/// revolution, which the transforms take whatever part of it was integrated).
#[divan::bench(args = [10.0, 80.0])]
fn reference_point_spectra(bencher: Bencher, speed_kmh: f64) {
    let (case, simulator, bands) = reference_point();
    let speed = speed_kmh / 3.6;
    let response = simulator.run(&case.trajectory, speed).unwrap();
    let samples = (case.trajectory.circumference() / speed / response.time_step).round() as usize;
    bencher.counter(ItemsCount::new(samples)).bench(|| {
        railnoise::study::CaseSpectra::of(&case, speed, divan::black_box(&response), &bands)
            .unwrap()
    });
}

fn fig13_grid() -> (
    Vec<railnoise::scenario::Case>,
    Vec<f64>,
    Vec<railnoise::spectrum::Band>,
) {
    let case = railnoise::scenario::Case::reference();
    let flats = paper::fig13_flats()
        .into_iter()
        .map(|flat| case.with_defect(flat).unwrap())
        .collect();
    let speeds = (1..=20).map(|i| 10.0 * f64::from(i)).collect();
    (flats, speeds, railnoise::spectrum::third_octave_bands())
}

/// The reference case prepared as a sweep prepares a point: step capped for the bands, the
/// history recorded up to the settled tail, long steps through the decay.
fn reference_point() -> (
    railnoise::scenario::Case,
    Simulator,
    Vec<railnoise::spectrum::Band>,
) {
    let bands = railnoise::spectrum::third_octave_bands();
    let case =
        railnoise::study::resolving(&railnoise::scenario::Case::reference(), &bands).unwrap();
    let options = case.options.clone().for_spectra();
    let simulator = Simulator::new(case.system.clone(), options).unwrap();
    (case, simulator, bands)
}
