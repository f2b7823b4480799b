//! Noise benchmarks: one sound-power spectrum of a wheel and its track.
//!
//! `cargo bench -p railnoise --bench noise`. Target (issue 11): one spectrum, all components,
//! the finite-element wheel with its radiation table computed beforehand, ≤ 50 ms on one core.

use divan::Bencher;
use railnoise::contact::{lateral_contact_stiffness, ContactGeometry};
use railnoise::noise::NoiseModel;
use railnoise::radiation::{uic60_outline, Section};
use railnoise::scenario::{ModalWheelSpec, RadiationSpec};
use railnoise::study::{
    radiation_bands, rail_radiation, sleeper_radiation, wheel_radiation, WheelRadiationTable,
};
use railnoise::track::{ContactPoint, CoupledTrack};
use railnoise::vibration::WheelRadiator;

fn main() {
    divan::main();
}

/// The preset wheel (34 modes below 6 kHz) on the Table 1 track, 100 kN, contact 10 mm off the
/// crown, the 24 bands 50 Hz–10 kHz at 0 dB of roughness. Band powers run one band after
/// another: one core.
#[divan::bench(sample_count = 10)]
fn one_spectrum_preset_wheel_24_bands(bencher: Bencher) {
    let wheel = ModalWheelSpec::default()
        .modal_wheel(0.46, &|_| Err("no files".into()), &mut |_| {})
        .unwrap();
    let bands = radiation_bands();
    let settings = RadiationSpec::default().settings().unwrap();
    let rows = wheel_radiation(&wheel, &settings, &bands, &|| {}).unwrap();
    let radiator = WheelRadiator::new(&WheelRadiationTable::new(&wheel, &settings, rows)).unwrap();
    let geometry = ContactGeometry::wu_thompson_2002();
    let vertical = geometry
        .hertz_contact()
        .unwrap()
        .linearised_stiffness(100e3)
        .unwrap();
    let track = CoupledTrack::table_1();
    let rail = rail_radiation(&uic60_outline(), &settings, &bands).unwrap();
    let sleeper = sleeper_radiation(&settings, &bands);
    let model = NoiseModel {
        wheel: &wheel,
        wheel_radiation: &radiator,
        track: &track,
        contact_point: ContactPoint {
            lateral_offset: 0.01,
            ..ContactPoint::uic60_crown()
        },
        contact_stiffness: [
            vertical,
            lateral_contact_stiffness(&geometry, 100e3).unwrap(),
        ],
        rail_radiation: &rail,
        rail_perimeter: Section::new(&uic60_outline()).unwrap().perimeter(),
        sleeper_radiation: &sleeper,
        sleeper_area_per_length: 0.5 * 2.5 * 0.25 / 0.6,
        medium: settings.medium,
    };
    let roughness = vec![1e-12; bands.len()];
    bencher.bench(|| {
        divan::black_box(&model)
            .band_powers(&bands, &roughness)
            .unwrap()
    });
}
