//! The UIC 920 mm preset, the modal-data round trip and bad input of the finite-element wheel.

mod common;

use std::f64::consts::PI;

use common::wheel_fe::{distorted_patch, frequencies, options, preset_mesh};
use railnoise::wheel::fe::{
    mesh, modal_analysis, HubBoundary, Material, ModalOptions, SectionPolygon, WheelSection,
};
use railnoise::wheel::{ContactDirection, ModalWheel, ModeFamily};
use railnoise::Error;

// ---------------------------------------------------------------------------------------
// The UIC 920 mm preset.

#[test]
fn uic_920_preset_has_the_mass_of_a_real_freight_wheel() {
    let section = WheelSection::uic_920_freight().outline().unwrap();
    let m = mesh(&section, 0.01).unwrap();
    let mass = m.volume() * Material::steel().density;
    // The mesh covers the outline exactly.
    assert!((m.volume() / section.volume() - 1.0).abs() < 1e-12);
    // Ø920 mm monobloc wheels weigh about 330–410 kg (a wheel off its axle 362–408 kg; coach
    // to wagon wheels 326–394 kg; sources in docs/wheel-modes.md), less than the paper's
    // 600 kg unsprung mass per wheel (Fig. 7).
    assert!((330.0..410.0).contains(&mass), "{mass} kg");
}

#[test]
fn uic_920_preset_modes_are_complete_to_6_khz() {
    let m = preset_mesh(0.02);
    let wheel = modal_analysis(&m, &Material::steel(), &ModalOptions::default()).unwrap();
    // Orders beyond those with a mode below 6 kHz would add nothing: the default N = 10 is
    // complete if its top orders are empty.
    let highest = wheel.modes.iter().map(|md| md.order).max().unwrap();
    assert!(highest < 10, "modes up to n = {highest}: raise max_order");
    // The lowest (n, 0) axial modes rise with n, as for every wheel.
    let firsts: Vec<f64> = (2..=highest)
        .map(|n| frequencies(&wheel, n, ModeFamily::Axial)[0])
        .collect();
    assert!(firsts.windows(2).all(|w| w[0] < w[1]), "{firsts:?}");
}

// ---------------------------------------------------------------------------------------
// JSON round trip.

#[test]
fn json_round_trip_gives_identical_receptances() {
    let wheel = modal_analysis(
        &preset_mesh(0.02),
        &Material::steel(),
        &options(4, 6000.0, HubBoundary::Mass { mass: 250.0 }),
    )
    .unwrap();
    let back = ModalWheel::from_json(&wheel.to_json().unwrap()).unwrap();
    // Compared field by field: a failing assert_eq! on the whole wheel would print megabytes.
    let first_difference = wheel
        .modes
        .iter()
        .zip(&back.modes)
        .position(|(a, b)| a != b);
    assert_eq!(first_difference, None, "mode differs after the round trip");
    assert!(back == wheel, "wheel data differs after the round trip");
    use ContactDirection::*;
    for f in [10.0, 315.0, 1688.0, 2500.0, 5999.0] {
        let omega = 2.0 * PI * f;
        for a in [Radial, Axial, Circumferential] {
            for b in [Radial, Axial, Circumferential] {
                assert_eq!(
                    back.receptance(omega, a, b),
                    wheel.receptance(omega, a, b),
                    "{f} Hz {a:?}/{b:?}"
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Bad input.

#[test]
fn bad_input_gives_clear_errors() {
    let steel = Material::steel();
    // Self-intersecting outline (a bow tie).
    let bow_tie = SectionPolygon {
        vertices: vec![[0.1, 0.0], [0.2, 0.1], [0.2, 0.0], [0.1, 0.1]],
        contact_point: [0.2, 0.05],
    };
    assert!(matches!(
        mesh(&bow_tie, 0.01),
        Err(Error::SelfIntersectingSection { .. })
    ));
    // Degenerate outline (collinear).
    let flat = SectionPolygon {
        vertices: vec![[0.1, 0.0], [0.2, 0.0], [0.3, 0.0]],
        contact_point: [0.2, 0.0],
    };
    assert!(mesh(&flat, 0.01).is_err());
    // A folded element.
    let mut folded = distorted_patch();
    folded.elements[0].swap(1, 3);
    folded.bore_nodes = vec![0];
    let err = modal_analysis(&folded, &steel, &ModalOptions::default()).unwrap_err();
    assert!(
        matches!(err, Error::NonPositiveJacobian { element: 0, .. }),
        "{err}"
    );
    // Non-physical material.
    let m = preset_mesh(0.04);
    let rubbery = Material {
        poisson_ratio: 0.55,
        ..steel.clone()
    };
    let err = modal_analysis(&m, &rubbery, &ModalOptions::default()).unwrap_err();
    assert!(err.to_string().contains("poisson_ratio"), "{err}");
    // A frequency limit below the first mode names the first mode.
    let wheel = modal_analysis(&m, &steel, &options(3, 1000.0, HubBoundary::Fixed)).unwrap();
    let first = wheel
        .modes
        .iter()
        .map(|md| md.natural_frequency)
        .fold(f64::INFINITY, f64::min);
    match modal_analysis(&m, &steel, &options(3, 0.5 * first, HubBoundary::Fixed)) {
        Err(Error::FrequencyLimitBelowFirstMode { first_mode_hz, .. }) => {
            assert!(
                (first_mode_hz / first - 1.0).abs() < 1e-8,
                "{first_mode_hz} vs {first}"
            );
        }
        other => panic!("{other:?}"),
    }
}
