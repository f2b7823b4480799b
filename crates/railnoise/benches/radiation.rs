//! Radiation benchmarks: the UIC 60 rail's rigid-body σ by 2D boundary elements.
//!
//! `cargo bench -p railnoise --bench radiation`. Target (issue 10): the 24 one-third-octave
//! bands 50 Hz–10 kHz, vertical and lateral, free field, ≤ 1 s on one core.

use divan::Bencher;
use railnoise::radiation::{rigid_body_efficiencies, uic60_outline, Medium, PlaneOptions, Section};
use railnoise::spectrum::bands_between;

fn main() {
    divan::main();
}

/// The UIC 60 outline the library ships.
fn uic60() -> Section {
    Section::new(&uic60_outline()).expect("UIC 60 outline")
}

/// All 24 bands, both directions, default options (10 elements per wavelength, 100 at least).
#[divan::bench(sample_count = 5)]
fn uic60_24_bands(bencher: Bencher) {
    let section = uic60();
    let bands: Vec<f64> = bands_between(50.0, 10_000.0)
        .iter()
        .map(|b| b.centre)
        .collect();
    assert_eq!(bands.len(), 24);
    let (medium, options) = (Medium::air(), PlaneOptions::default());
    bencher.bench(|| {
        rigid_body_efficiencies(divan::black_box(&section), &bands, &medium, &options).unwrap()
    });
}

/// The 10 kHz band alone, the largest mesh.
#[divan::bench(sample_count = 5)]
fn uic60_10_khz(bencher: Bencher) {
    let section = uic60();
    let (medium, options) = (Medium::air(), PlaneOptions::default());
    bencher.bench(|| {
        rigid_body_efficiencies(divan::black_box(&section), &[10_000.0], &medium, &options).unwrap()
    });
}

/// A body of revolution the size of a wheel: a sphere of radius 0.46 m (meridian 1.45 m).
fn wheel_sized_meridian() -> railnoise::radiation::Meridian {
    let radius = 0.46;
    let points: Vec<[f64; 2]> = (0..=360)
        .map(|i| {
            let polar = std::f64::consts::PI * (1.0 - f64::from(i) / 360.0);
            let r = radius * polar.sin();
            [if r < 1e-12 { 0.0 } else { r }, radius * polar.cos()]
        })
        .collect();
    railnoise::radiation::Meridian::new(&points).expect("sphere meridian")
}

/// The wheel-sized meridian at 2 kHz, order 2: the matrix of one order at one band (10
/// elements per wavelength, 85 elements).
#[divan::bench(sample_count = 3)]
fn wheel_sized_ring_2_khz(bencher: Bencher) {
    use railnoise::radiation::{AxisymmetricOptions, RingRadiator};
    let meridian = wheel_sized_meridian();
    let (medium, options) = (Medium::air(), AxisymmetricOptions::default());
    bencher.bench(|| {
        RingRadiator::new(divan::black_box(&meridian), 2, 2000.0, &medium, &options).unwrap()
    });
}

/// The same at orders 0 to 10 together (one set of φ samples for all eleven).
#[divan::bench(sample_count = 3)]
fn wheel_sized_orders_0_to_10_2_khz(bencher: Bencher) {
    use railnoise::radiation::{AxisymmetricOptions, RingRadiator};
    let meridian = wheel_sized_meridian();
    let (medium, options) = (Medium::air(), AxisymmetricOptions::default());
    let orders: Vec<usize> = (0..=10).collect();
    bencher.bench(|| {
        RingRadiator::orders(
            divan::black_box(&meridian),
            &orders,
            2000.0,
            &medium,
            &options,
        )
        .unwrap()
    });
}

/// The preset wheel's modes (10 mm elements, every mode below 6 kHz, orders 0–10).
fn preset_wheel() -> railnoise::wheel::ModalWheel {
    railnoise::scenario::ModalWheelSpec::default()
        .modal_wheel(0.46, &|_| Err("no files".into()), &mut |_| {})
        .expect("preset wheel")
}

/// Every mode of the preset wheel below 6 kHz at the 24 bands 50 Hz–10 kHz, all cores.
/// Target (issue 10): ≤ 20 s on two cores.
#[divan::bench(sample_count = 1)]
fn wheel_every_mode_24_bands(bencher: Bencher) {
    use railnoise::study::{radiation_bands, wheel_radiation};
    let wheel = preset_wheel();
    let settings = railnoise::scenario::RadiationSpec::default()
        .settings()
        .unwrap();
    let bands = radiation_bands();
    bencher.bench(|| wheel_radiation(divan::black_box(&wheel), &settings, &bands, &|| {}).unwrap());
}
