//! A wheel flat as a CNOSSOS-EU source: its equivalent roughness as an impact roughness of
//! Table G-4's form, added to a vehicle's rolling noise.

use railnoise::cnossos::{
    vehicle_power, vehicle_with_flats, FlatImpact, Operation, Track, REFERENCE_JOINT_DENSITY,
};
use railnoise::scenario::{Case, CnossosSpec};
use railnoise::spectrum::{third_octave_bands, Band};
use railnoise::study::run_case;

/// The reference flat (2 mm rounded, 100 kN) at 80 km/h, its run resolving 0.8 mm.
fn flat() -> (FlatImpact, f64) {
    let speed = 80.0 / 3.6;
    let mut bands = third_octave_bands();
    bands.extend((11..=16).map(Band::from_index));
    let outcome = run_case(&Case::reference(), speed, &bands).unwrap();
    let impact = FlatImpact::new(
        &outcome.spectra.spectra.equivalent_roughness,
        speed,
        outcome.case.wheel_radius,
    )
    .unwrap();
    (impact, speed)
}

fn energy(level: f64) -> f64 {
    10f64.powf(level / 10.0)
}

#[test]
fn table_g4_form_is_the_flat_at_one_hit_per_100_m() {
    let (impact, _) = flat();
    assert_eq!(impact.wavelengths.len(), 32);
    // One hit per circumference 2π · 0.46 m = 2.890 m: 34.6 hits per 100 m, 15.39 dB.
    let below = 10.0 * (impact.hits_per_metre / REFERENCE_JOINT_DENSITY).log10();
    assert!((below - 15.39).abs() < 0.01, "{below}");
    for (req, single) in impact.equivalent_roughness_db.iter().zip(&impact.single_db) {
        assert!(
            req.is_finite(),
            "every band is resolved and holds a harmonic"
        );
        assert!((req - single - below).abs() < 1e-12);
    }
}

#[test]
fn a_flat_adds_its_energy_to_the_vehicle_band_by_band() {
    let (impact, speed) = flat();
    let spec = CnossosSpec::default();
    let (vehicle, track) = (spec.vehicle().unwrap(), spec.track().unwrap());
    let one =
        vehicle_with_flats(&vehicle, &track, &impact, 1.0, speed, spec.coefficients()).unwrap();
    // The directive's own chain with the flat as the track's impact (eq. 2.3.11 adds
    // roughness energies after A3): the same levels, to the rounding of the logarithms.
    let direct = vehicle_power(
        &vehicle,
        &Track {
            impact: Some(impact.impact(1.0, vehicle.axles)),
            ..track.clone()
        },
        &Operation::Constant { speed, flow: 1.0 },
        spec.coefficients(),
    )
    .unwrap();
    for i in 0..one.with.len() {
        assert!(
            (energy(one.with[i]) - energy(one.without[i]) - energy(one.flats[i])).abs()
                < 1e-9 * energy(one.with[i])
        );
        assert!((one.with[i] - direct.rolling[i]).abs() < 1e-9, "band {i}");
        assert!(one.with[i] > one.without[i]);
    }
    // Two flats on the vehicle: twice the energy of one.
    let two =
        vehicle_with_flats(&vehicle, &track, &impact, 2.0, speed, spec.coefficients()).unwrap();
    for (a, b) in one.flats.iter().zip(&two.flats) {
        assert!((b - a - 10.0 * 2f64.log10()).abs() < 1e-9);
    }
    // The flat's share of a 4-axle vehicle: 1/(2 · 4) of its wheel's hits.
    let density = impact.impact(1.0, 4).joint_density;
    assert!((density - impact.hits_per_metre / 8.0).abs() < 1e-15);
}
