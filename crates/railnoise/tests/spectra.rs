//! Force spectra, bands, A-weighting and the equivalent roughness (sections 4.3, 5.2 and 6.1).

mod common;

use common::{paper_system, RADIUS};
use proptest::prelude::*;
use railnoise::contact::ContactLaw;
use railnoise::geometry::{Defect, ParabolicFlat, WheelTrajectory};
use railnoise::interaction::{
    simulate, CoupledSystem, LinearInteraction, Revolutions, SimulationOptions, TimeHistory,
};
use railnoise::roughness::{ImpactSpectra, RoughnessBand};
use railnoise::spectrum::{a_weighting_db, bands_between, Band, LineSpectrum, Reference};
use railnoise::Error;

const KMH: f64 = 1.0 / 3.6;

/// The paper's new 2 mm flat: eq. (4) with d = 2 mm, l = 86 mm (sections 4.3 and 6).
fn new_flat_2mm() -> WheelTrajectory {
    let flat = ParabolicFlat::new_flat(Some(2e-3), Some(0.086), RADIUS).unwrap();
    WheelTrajectory::single(Defect::NewFlat(flat), RADIUS).unwrap()
}

/// One revolution of a system over a trajectory, with its history.
fn history(system: &CoupledSystem, trajectory: &WheelTrajectory, speed: f64) -> TimeHistory {
    simulate(system, trajectory, speed, &SimulationOptions::default())
        .unwrap()
        .history
        .unwrap()
}

/// The spectra of the new 2 mm flat at 100 kN in some bands, R_eq through the time-domain
/// model's own receptances (two-mass wheel, k_H at 100 kN, Fig. 6 track).
fn paper_spectra(speed_kmh: f64, bands: &[Band]) -> ImpactSpectra {
    let system = paper_system(100e3);
    let speed = speed_kmh * KMH;
    let interaction = LinearInteraction::of_system(&system).unwrap();
    ImpactSpectra::new(
        &history(&system, &new_flat_2mm(), speed),
        speed,
        RADIUS,
        &interaction,
        bands,
    )
    .unwrap()
}

/// The band where `f` is largest in magnitude, with its value.
fn worst<T: Copy>(items: impl IntoIterator<Item = (f64, T)>) -> (f64, T) {
    items
        .into_iter()
        .reduce(|a, b| if b.0.abs() > a.0.abs() { b } else { a })
        .expect("at least one band")
}

fn iec_table() -> Vec<Vec<f64>> {
    include_str!("data/iec61260_third_octave_bands_and_iec61672_A_weighting.csv")
        .lines()
        .skip(2)
        .map(|line| line.split(',').map(|v| v.parse().unwrap()).collect())
        .collect()
}

#[test]
fn band_edges_follow_iec_61260_1() {
    // The table gives frequencies to 4 decimals: agreement to half the last digit.
    let table = iec_table();
    assert_eq!(table.len(), 34);
    for row in &table {
        let band = Band::from_index(row[0] as i32);
        assert_eq!(band.nominal, row[1], "label of band {}", row[0]);
        for (value, expected, what) in [
            (band.centre, row[2], "centre"),
            (band.lower, row[3], "lower edge"),
            (band.upper, row[4], "upper edge"),
        ] {
            assert!(
                (value - expected).abs() <= 5e-5 + 1e-12 * expected,
                "{} Hz band {what}: {value} vs {expected}",
                row[1]
            );
        }
    }
}

#[test]
fn a_weighting_follows_iec_61672_1() {
    // Table 3 is the formula at the exact frequencies rounded to 0.1 dB.
    let (error, band) = worst(
        iec_table()
            .iter()
            .map(|row| (a_weighting_db(row[2]) - row[5], row[1])),
    );
    assert!(error.abs() <= 0.1, "{error:.3} dB at {band} Hz");
}

#[test]
fn the_fundamental_is_v_over_2_pi_r() {
    // Section 4.3: 2.88 Hz at 30 km/h, 11.5 Hz at 120 km/h (quoted to three figures).
    for (speed_kmh, quoted, digit) in [(30.0, 2.88, 0.01), (120.0, 11.5, 0.1)] {
        let spectra = paper_spectra(speed_kmh, &bands_between(20.0, 5000.0));
        let f1 = spectra.force.fundamental;
        assert!(
            (f1 - speed_kmh * KMH / (std::f64::consts::TAU * RADIUS)).abs() < 1e-9 * f1,
            "{f1}"
        );
        assert!(
            (f1 - quoted).abs() <= digit / 2.0,
            "{speed_kmh} km/h: {f1:.4} Hz"
        );
    }
}

#[test]
fn parseval_over_bands_that_cover_the_whole_spectrum() {
    // A speed near 80 km/h at which a revolution is an odd number N of steps with the Nyquist
    // frequency exactly on the upper edge of the 100 kHz band: the bands from the one holding
    // f₁ to the 100 kHz band then hold every line 1 … (N − 1)/2 once.
    let edge = Band::from_index(20).upper;
    let circumference = std::f64::consts::TAU * RADIUS;
    let odd = |n: f64| {
        if (n as u64).is_multiple_of(2) {
            n + 1.0
        } else {
            n
        }
    };
    let steps = odd((2.0 * edge * circumference / (80.0 * KMH)).round());
    let period = steps / (2.0 * edge);
    let options = SimulationOptions {
        time_step: Some((1.0 + 1e-12) / (2.0 * edge)),
        ..SimulationOptions::default()
    };
    let response = simulate(
        &paper_system(100e3),
        &new_flat_2mm(),
        circumference / period,
        &options,
    )
    .unwrap();
    let history = response.history.unwrap();
    assert_eq!(history.len(), steps as usize);
    let force = &history.contact_force;
    let spectrum = LineSpectrum::from_periodic_record(force, history.time_step(), period).unwrap();
    let first = (-40..).find(|&x| Band::from_index(x).upper > spectrum.fundamental);
    let bands: Vec<Band> = (first.unwrap()..=20).map(Band::from_index).collect();
    let levels = spectrum.band_levels(&bands).unwrap();
    let in_bands: f64 = levels.iter().map(|l| l.mean_square).sum();
    let lines: usize = levels.iter().map(|l| l.lines).sum();
    assert_eq!(lines, (steps as usize - 1) / 2);
    let mean = force.iter().sum::<f64>() / force.len() as f64;
    let mean_square = force.iter().map(|f| (f - mean).powi(2)).sum::<f64>() / force.len() as f64;
    assert!(
        (in_bands - mean_square).abs() <= 1e-9 * mean_square,
        "bands {in_bands:.12e} vs record {mean_square:.12e}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn band_levels_do_not_depend_on_where_the_record_starts(shift in 0usize..997) {
        // A record of a periodic signal started elsewhere in its period: the phases change,
        // the band levels may not (rounding aside).
        let n = 997;
        let x: Vec<f64> = (0..n)
            .map(|k| {
                let t = k as f64 / n as f64;
                (-((t - 0.4) / 0.02).powi(2)).exp() + 0.1 * (t * 40.0).sin().powi(3)
            })
            .collect();
        let shifted: Vec<f64> = (0..n).map(|k| x[(k + shift) % n]).collect();
        let bands = bands_between(1.0, 400.0);
        let level = |r: &[f64]| {
            LineSpectrum::from_periodic_record(r, 1e-3, 0.997)
                .unwrap()
                .band_levels(&bands)
                .unwrap()
        };
        let (original, moved) = (level(&x), level(&shifted));
        let total: f64 = original.iter().map(|l| l.mean_square).sum();
        for (a, b) in original.iter().zip(&moved) {
            prop_assert!((a.mean_square - b.mean_square).abs() <= 1e-12 * total, "{} Hz", a.band.nominal);
        }
    }
}

#[test]
fn with_a_linear_contact_the_time_domain_force_is_eq_9() {
    // A linear contact spring (k_H at 100 kN) and a flat 0.1 mm deep: contact is never lost,
    // the time-domain model is linear and its force must be eq. (9) of its input x₀. What
    // separates them is the RK4 error and the input being sampled for its spectrum (measured:
    // 1e-3 dB); 1 % per line (0.09 dB) is the tolerance, on the complex amplitude so that the
    // signs of eq. (9) are pinned too. Revolutions are repeated until periodic, so that no
    // start-up transient remains in the record.
    let load = 100e3;
    let system = paper_system(load);
    let stiffness = system
        .contact
        .hertz()
        .unwrap()
        .linearised_stiffness(load)
        .unwrap();
    let system = system
        .with_contact_law(ContactLaw::Linear { stiffness })
        .unwrap();
    let flat = ParabolicFlat::rounded_flat(1e-4, 0.086, RADIUS).unwrap();
    let trajectory = WheelTrajectory::single(Defect::RoundedFlat(flat), RADIUS).unwrap();
    let interaction = LinearInteraction::of_system(&system).unwrap();
    let bands = bands_between(20.0, 2000.0);
    for speed_kmh in [30.0, 80.0, 160.0] {
        let speed = speed_kmh * KMH;
        let options = SimulationOptions {
            revolutions: Revolutions::UntilPeriodic {
                tolerance: 1e-6,
                max: 6,
            },
            ..SimulationOptions::default()
        };
        let response = simulate(&system, &trajectory, speed, &options).unwrap();
        assert!(response.summary.losses_of_contact.is_empty());
        let history = response.history.unwrap();
        let spectra = ImpactSpectra::new(&history, speed, RADIUS, &interaction, &bands).unwrap();
        let eq9 = interaction.force(&spectra.trajectory);
        let (line_error, frequency) = worst((1..spectra.force.lines.len()).filter_map(|m| {
            let f = spectra.force.frequency(m);
            (f >= bands[0].lower && f < bands[bands.len() - 1].upper).then(|| {
                let expected = eq9.lines[m];
                (
                    (spectra.force.lines[m] - expected).norm() / expected.norm(),
                    f,
                )
            })
        }));
        assert!(
            line_error < 0.01,
            "{speed_kmh} km/h: {line_error:.2e} at {frequency:.1} Hz"
        );
        let time_domain = spectra.force.band_levels(&bands).unwrap();
        let frequency_domain = eq9.band_levels(&bands).unwrap();
        // Bands without a line (20 Hz at 80 km/h lies between two harmonics) compare nothing.
        let (error, band) = worst(
            time_domain
                .iter()
                .zip(&frequency_domain)
                .filter(|(a, _)| a.lines > 0)
                .map(|(a, b)| {
                    (
                        a.level_db(Reference::Force) - b.level_db(Reference::Force),
                        a.band.nominal,
                    )
                }),
        );
        assert!(
            error.abs() < 0.1,
            "{speed_kmh} km/h: {error:.4} dB in the {band} Hz band"
        );
        // And eq. (10) gives the input back: R_eq of a linear run is its x₀.
        let (error, band) = worst(roughness_below_input(&spectra.band_levels()));
        assert!(
            error.abs() < 0.1,
            "{speed_kmh} km/h: R_eq − x₀ = {error:.4} dB in the {band} Hz band"
        );
    }
}

/// R_eq − x₀ [dB] in each band that holds a line, with the band's nominal frequency.
fn roughness_below_input(rows: &[RoughnessBand]) -> Vec<(f64, f64)> {
    rows.iter()
        .filter(|r| r.trajectory.lines > 0)
        .map(|r| {
            (
                r.equivalent_roughness_db() - r.trajectory_db(),
                r.band.nominal,
            )
        })
        .collect()
}

#[test]
fn at_30_kmh_the_equivalent_roughness_is_the_input() {
    // Fig. 19(a): "very similar", though contact is lost momentarily and the peak is over 4 W.
    // Read as 1 dB in every band 50–2500 Hz.
    let spectra = paper_spectra(30.0, &bands_between(50.0, 2500.0));
    let (difference, band) = worst(roughness_below_input(&spectra.band_levels()));
    assert!(
        difference.abs() < 1.0,
        "R_eq − x₀ = {difference:.2} dB in the {band} Hz band"
    );
}

#[test]
fn at_80_kmh_the_equivalent_roughness_is_3_to_5_db_below_the_input() {
    // Fig. 19(b): "about 3–5 dB lower", read as 2–9 dB lower in every band 50–5000 Hz and
    // 3–6 dB lower overall (20–5000 Hz): contact is lost twice and that part of the input
    // excites nothing.
    let spectra = paper_spectra(80.0, &bands_between(20.0, 5000.0));
    let rows = spectra.band_levels();
    let below = roughness_below_input(&rows[4..]);
    assert_eq!(rows[4].band.nominal, 50.0);
    let outside = below
        .iter()
        .filter(|(d, _)| !(-9.0..=-2.0).contains(d))
        .collect::<Vec<_>>();
    assert!(
        outside.is_empty(),
        "R_eq − x₀ outside −9…−2 dB: {outside:?}"
    );
    let overall = spectra.overall();
    let difference = overall.equivalent_roughness_db - overall.trajectory_db;
    assert!(
        (-6.0..=-3.0).contains(&difference),
        "overall R_eq − x₀ = {difference:.2} dB"
    );
}

#[test]
fn bands_the_time_step_cannot_resolve_are_refused() {
    // A 50 µs step resolves up to 10 kHz: the 10 kHz band (upper edge 11.2 kHz) is refused.
    let system = paper_system(100e3);
    let options = SimulationOptions {
        time_step: Some(50e-6),
        ..SimulationOptions::default()
    };
    let speed = 80.0 * KMH;
    let history = simulate(&system, &new_flat_2mm(), speed, &options)
        .unwrap()
        .history
        .unwrap();
    let interaction = LinearInteraction::of_system(&system).unwrap();
    let spectra = |to| {
        ImpactSpectra::new(
            &history,
            speed,
            RADIUS,
            &interaction,
            &bands_between(20.0, to),
        )
    };
    assert!(spectra(8000.0).is_ok());
    let err = spectra(10_000.0).unwrap_err();
    assert!(matches!(err, Error::BandNotResolved { .. }), "{err}");
    assert!(err.to_string().contains("10000 Hz band"), "{err}");
}

#[test]
fn a_record_shorter_than_a_revolution_is_refused() {
    let system = paper_system(100e3);
    let speed = 80.0 * KMH;
    let mut history = history(&system, &new_flat_2mm(), speed);
    let keep = history.len() - 1;
    history.contact_force.truncate(keep);
    history.trajectory.truncate(keep);
    let interaction = LinearInteraction::of_system(&system).unwrap();
    let bands = bands_between(20.0, 5000.0);
    let err = ImpactSpectra::new(&history, speed, RADIUS, &interaction, &bands).unwrap_err();
    assert!(matches!(err, Error::RecordTooShort { .. }), "{err}");
}

#[test]
fn an_unloaded_contact_cannot_be_linearised() {
    let mut system = paper_system(100e3);
    system.static_load = 0.0;
    let err = LinearInteraction::of_system(&system).unwrap_err();
    assert!(err.to_string().contains("static_load = 0 N"), "{err}");
    let err = system
        .contact
        .hertz()
        .unwrap()
        .linearised_stiffness(-1.0)
        .unwrap_err();
    assert!(err.to_string().contains("must be finite and > 0"), "{err}");
}
