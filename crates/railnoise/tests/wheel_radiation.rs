//! The wheel's modal radiation: axisymmetric boundary elements on the surface of the
//! finite-element wheel (the UIC 920 mm preset at its default mesh), and the table that
//! caches it.

mod common;

use common::preset_wheel;
use num_complex::Complex64;
use railnoise::radiation::RingRadiator;
use railnoise::scenario::RadiationSpec;
use railnoise::spectrum::Band;
use railnoise::study::{
    radiation_bands, wheel_meridian, wheel_radiation, RadiationSettings, WheelRadiationRow,
    WheelRadiationTable,
};
use railnoise::wheel::{ModalWheel, ModeFamily, WheelMode};
use railnoise::Error;

fn settings(elements_per_wavelength: f64) -> RadiationSettings {
    RadiationSettings {
        elements_per_wavelength,
        ..RadiationSpec::default().settings().unwrap()
    }
}

/// The wheel with only its axial modes of order `orders` without nodal circles.
fn axial_modes(wheel: &ModalWheel, orders: &[u32]) -> ModalWheel {
    let mut some = wheel.clone();
    some.modes.retain(|m| {
        m.family == ModeFamily::Axial && m.nodal_circles == 0 && orders.contains(&m.order)
    });
    assert_eq!(some.modes.len(), orders.len());
    some
}

fn surface_velocity(mode: &WheelMode) -> Vec<[Complex64; 2]> {
    mode.surface_shape
        .iter()
        .map(|s| [Complex64::new(s[1], 0.0), Complex64::new(s[0], 0.0)])
        .collect()
}

/// Issue 10's convergence check, on the n = 2 and n = 4 axial modes in every band up to
/// 5 kHz, from the default 10 elements per wavelength to 20 (the wheel's corners graded):
/// σ changes by less than 1 % wherever σ ≥ 1e-10. Below that (n = 4 at 50 and 63 Hz, σ 5e-14
/// and 7e-13) the radiated power is a residue 130 dB below that of the velocity at σ = 1,
/// and is held to 1 dB. (Halving again, to 40, changes σ by 0.55–0.6 times as much: the
/// order of convergence is about 1, set by the corners; docs/radiation.md.)
#[test]
fn halving_the_element_size_changes_the_n2_and_n4_axial_modes_by_under_1_percent() {
    let wheel = axial_modes(preset_wheel(), &[2, 4]);
    let bands: Vec<Band> = radiation_bands()
        .into_iter()
        .filter(|b| b.nominal <= 5000.0)
        .collect();
    let at = |epw: f64| wheel_radiation(&wheel, &settings(epw), &bands, &|| {}).unwrap();
    let (coarse, medium) = (at(10.0), at(20.0));
    let mut worst: f64 = 0.0;
    let change = |a: &WheelRadiationRow, b: &WheelRadiationRow| (b.sigma / a.sigma - 1.0).abs();
    for (c, m) in coarse.iter().zip(&medium) {
        let first = change(c, m);
        if c.sigma >= 1e-10 {
            assert!(first < 0.01, "n = {} at {} Hz: {first:e}", c.n, c.band_hz);
            worst = worst.max(first);
        } else {
            let decibels = 10.0 * (m.sigma / c.sigma).log10();
            assert!(decibels.abs() < 1.0, "n = {} at {} Hz", c.n, c.band_hz);
        }
    }
    println!(
        "largest change from the default mesh: {:.3} %",
        100.0 * worst
    );
}

/// The power through the surface, ½ Re ∫ p v_n* dS, equals the power through a far sphere
/// from the far-field pressure, for the wheel's own motion (n = 2 axial, n = 2 radial) at a
/// low, a middle and a high band: within 0.5 % (the issue), which is the quadrature of the
/// far field over the polar angle against the boundary's discretisation.
#[test]
fn the_wheel_conserves_energy_between_its_surface_and_the_far_field() {
    let wheel = preset_wheel();
    let meridian = wheel_meridian(wheel).unwrap();
    let settings = settings(10.0);
    let pick = |family| {
        wheel
            .modes
            .iter()
            .find(|m| m.order == 2 && m.family == family)
            .unwrap()
    };
    for mode in [pick(ModeFamily::Axial), pick(ModeFamily::Radial)] {
        for frequency in [250.0, 1000.0, 4000.0] {
            let radiator = RingRadiator::new(
                &meridian,
                2,
                frequency,
                &settings.medium,
                &settings.wheel_boundary_elements(),
            )
            .unwrap();
            let (axial, radial) = radiator.normal_velocity_parts(&surface_velocity(mode));
            let normal: Vec<Complex64> = axial.iter().zip(&radial).map(|(a, r)| a + r).collect();
            let field = radiator.solve(&normal).unwrap();
            let (surface, far) = (field.power(), field.far_field_power());
            println!(
                "{:?} n = 2, {frequency} Hz: far field {:+.3} % of the surface power",
                mode.family,
                100.0 * (far / surface - 1.0)
            );
            assert!(
                (surface / far - 1.0).abs() < 5e-3,
                "{:?} at {frequency} Hz: {surface:e} W vs {far:e} W",
                mode.family
            );
        }
    }
}

/// Three modes at three bands: small enough to compute in a test, enough to have every
/// column differ.
fn small_table() -> (
    ModalWheel,
    RadiationSettings,
    Vec<Band>,
    WheelRadiationTable,
) {
    let wheel = axial_modes(preset_wheel(), &[0, 2, 3]);
    let bands: Vec<Band> = radiation_bands()
        .into_iter()
        .filter(|b| [250.0, 1000.0, 4000.0].contains(&b.nominal))
        .collect();
    let air = settings(10.0);
    let rows = wheel_radiation(&wheel, &air, &bands, &|| {}).unwrap();
    let table = WheelRadiationTable::new(&wheel, &air, rows);
    (wheel, air, bands, table)
}

#[test]
fn the_radiation_table_reads_back_and_knows_its_wheel() {
    let (wheel, air, bands, table) = small_table();
    assert_eq!(table.rows.len(), 9);
    assert_eq!(
        (table.rows[3].mode, table.rows[3].n, table.rows[3].band_hz),
        (1, 2, 250.0)
    );
    let back = WheelRadiationTable::from_json(&table.to_json().unwrap()).unwrap();
    assert_eq!(
        back, table,
        "JSON keeps every digit (shortest round-trip form)"
    );
    back.check_matches(&wheel, &air, &bands).unwrap();

    let refused = |error: Error, expected: &str| {
        let message = error.to_string();
        assert!(message.contains(expected), "{message}");
    };
    let mut warmer = air.clone();
    warmer.medium.sound_speed = 349.0;
    refused(
        back.check_matches(&wheel, &warmer, &bands).unwrap_err(),
        "sound_speed_m_per_s = 343, the scenario 349",
    );
    let mut other = wheel.clone();
    other.modes[1].natural_frequency *= 1.01;
    refused(
        back.check_matches(&other, &air, &bands).unwrap_err(),
        "its mode 1 is n = 2 at",
    );
    refused(
        back.check_matches(&wheel, &air, &bands[..2]).unwrap_err(),
        "it has 9 rows, not one per mode and band of 2 bands",
    );
    let text = table
        .to_json()
        .unwrap()
        .replacen("\"sigma\": ", "\"sigma\": -", 1);
    refused(
        WheelRadiationTable::from_json(&text).unwrap_err(),
        "σ and power must be finite and ≥ 0",
    );
}

#[test]
fn a_wheel_without_its_surface_shapes_cannot_radiate() {
    let mut wheel = axial_modes(preset_wheel(), &[2]);
    wheel.modes[0].surface_shape.clear();
    let error = wheel_radiation(&wheel, &settings(10.0), &radiation_bands(), &|| {}).unwrap_err();
    assert!(
        error
            .to_string()
            .contains("needs every mode's surface shape: mode 0 has 0 values"),
        "{error}"
    );
}

/// A mesh the dense solver cannot hold is refused before any matrix is made (here 1.6
/// million elements, 16 × 1e5 on the meridian at low frequency).
#[test]
fn a_mesh_beyond_the_solver_is_refused_before_it_is_built() {
    let wheel = axial_modes(preset_wheel(), &[2]);
    let error = wheel_radiation(&wheel, &settings(1e5), &radiation_bands(), &|| {}).unwrap_err();
    assert!(
        matches!(error, Error::RadiatingBoundary { .. })
            && error
                .to_string()
                .contains("more than the 2500 the dense solver takes"),
        "{error}"
    );
}

#[test]
fn the_shipped_preset_table_is_the_computed_one() {
    // The noise commands read the preset wheel's radiation from the shipped table instead of
    // 12 s of boundary elements: it must be what they would compute, to round-off. σ is a sum
    // of terms of order one (the surface integral for a unit velocity), so its round-off is
    // absolute: summing in another order moves every σ by about 1e-17 to 1e-16, which is 2 %
    // of the residues near 1e-16 (high orders in the lowest bands) and under 1e-13 of σ above
    // 1e-2. So each σ must be the computed one to 1e-9 of itself plus 1e-15 (ten rounding
    // units), and each power to the same fraction of its power at σ = 1.
    let wheel = preset_wheel();
    let settings = settings(10.0);
    let bands = radiation_bands();
    let shipped = WheelRadiationTable::preset_for(wheel, &settings, &bands)
        .expect("the shipped table belongs to the preset wheel, the default air and bands");
    let rows = wheel_radiation(wheel, &settings, &bands, &|| {}).unwrap();
    assert_eq!(shipped.rows.len(), rows.len());
    let worst = shipped
        .rows
        .iter()
        .zip(&rows)
        .map(|(a, b)| {
            assert_eq!((a.mode, a.band_hz), (b.mode, b.band_hz));
            if a.sigma == 0.0 {
                assert_eq!((b.sigma, b.power_w), (0.0, 0.0), "mode {}", a.mode);
                return 0.0;
            }
            let allowed = 1e-9 * a.sigma.max(b.sigma) + 1e-15;
            // The power at σ = 1: the mode's own surface velocity, the same in both.
            let power_at_unit_sigma = a.power_w / a.sigma;
            let sigma = (a.sigma - b.sigma).abs() / allowed;
            sigma.max((a.power_w - b.power_w).abs() / (allowed * power_at_unit_sigma))
        })
        .fold(0.0, f64::max);
    println!("largest difference: {worst:.3} times the allowed");
    assert!(
        worst <= 1.0,
        "largest difference {worst:.3} times the allowed"
    );
    // Another air is another table: the commands then compute it.
    let warm = RadiationSettings {
        medium: railnoise::radiation::Medium {
            sound_speed: 349.0,
            ..settings.medium
        },
        ..settings
    };
    assert!(WheelRadiationTable::preset_for(wheel, &warm, &bands).is_none());
}
