//! CNOSSOS-EU railway emission (Directive 2002/49/EC Annex II 2.3): the Commission's test
//! workbook reproduced case by case, the compiled tables of the text in force against their
//! files, the speed dependence of rolling noise, and the rules of the text in force.

// The checks compare several spectra band by band, written as the equations index them.
#![allow(clippy::needless_range_loop)]

use std::path::PathBuf;

use railnoise::cnossos::bands::{a_weighted_total, energy_sum};
use railnoise::cnossos::cases::{parse_cases, run_cases, RESULT_COLUMNS};
use railnoise::cnossos::tables::{
    impact_roughness_single, rail_roughness_table, wheel_roughness_in_force, BridgeType,
    ContactFilterA3, TrackType, WheelType,
};
use railnoise::cnossos::{
    directional_power, line_emission, vehicle_power, Angles, Bridge, Catalogue2015, Coefficients,
    Flow, Impact, Operation, SourceHeight, Track, Vehicle, FREQUENCIES_HZ,
};
use railnoise::roughness::{RailRoughness, WheelRoughness};
use railnoise::units::{KMH, MM};

/// The data folder of the library, where the copies of the shared tables live.
fn data(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Rows of a commented CSV file: the header and every data row, fields trimmed.
fn csv_rows(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty());
    let split = |l: &str| {
        l.split(',')
            .map(|f| f.trim().to_string())
            .collect::<Vec<_>>()
    };
    let header = split(lines.next().expect("a header"));
    (header, lines.map(split).collect())
}

/// A column of a copied table, as numbers.
fn column(text: &str, name: &str) -> Vec<f64> {
    let (header, rows) = csv_rows(text);
    let at = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no {name}"));
    rows.iter().map(|r| r[at].parse().unwrap()).collect()
}

#[test]
fn every_workbook_case_is_reproduced_to_its_printed_decimals() {
    let text = data("cnossos_rail_emission_cases_2015.csv");
    let (header, rows) = csv_rows(&text);
    let results = run_cases(&text, "cnossos_rail_emission_cases_2015.csv").unwrap();
    assert_eq!(results.len(), rows.len());
    let first = header.len() - RESULT_COLUMNS.len();
    let mut worst = (0.0f64, String::new());
    for (outcome, row) in results.iter().zip(&rows) {
        let levels = &outcome.levels;
        let expected: Vec<f64> = row[first..].iter().map(|f| f.parse().unwrap()).collect();
        let computed: Vec<f64> = levels
            .octaves
            .iter()
            .copied()
            .chain([levels.total])
            .collect();
        for ((e, c), name) in expected.iter().zip(&computed).zip(RESULT_COLUMNS) {
            let deviation = (c - e).abs();
            if deviation > worst.0 {
                worst = (deviation, format!("case {} {name}", outcome.inputs[0]));
            }
            // The workbook prints two decimals: its own rounding is ±0.005 dB, and 0.01 dB
            // leaves the same again for the rounding of the catalogue's two-decimal tables.
            assert!(
                deviation <= 0.01,
                "case {} ({:?}) {name}: {c:.4} vs the workbook's {e}",
                outcome.inputs[0],
                outcome.height
            );
        }
    }
    eprintln!("worst deviation {:.4} dB at {}", worst.0, worst.1);
}

#[test]
fn the_result_columns_may_be_absent() {
    let text = data("cnossos_rail_emission_cases_2015.csv");
    let trimmed: String = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.split(',').take(19).collect::<Vec<_>>().join(",") + "\n")
        .collect();
    let full = run_cases(&text, "full").unwrap();
    let inputs_only = run_cases(&trimmed, "inputs").unwrap();
    for (a, b) in full.iter().zip(&inputs_only) {
        assert_eq!(a.levels, b.levels);
    }
}

#[test]
fn bad_fields_name_their_row_and_column() {
    let text = data("cnossos_rail_emission_cases_2015.csv");
    let (header, rows) = csv_rows(&text);
    let with = |row: usize, col: &str, value: &str| -> String {
        let at = header.iter().position(|h| h == col).unwrap();
        let mut out = header.join(",") + "\n";
        for (i, r) in rows.iter().enumerate() {
            let mut r = r.clone();
            if i + 1 == row {
                r[at] = value.to_string();
            }
            out += &(r.join(",") + "\n");
        }
        out
    };
    for (row, col, value, what) in [
        (3, "speed_kmh", "fast", "not a finite number"),
        (5, "vehicle", "99", "no vehicle 99"),
        (2, "condition", "accelerating", "constant or idling"),
        (7, "source_height", "C", "A or B"),
        (4, "flow_veh_per_h", "-1", ">= 0"),
        (3, "track_transfer", "12", "no track_transfer 12"),
        (1, "psi_deg", "120", "−90°"),
    ] {
        let err = parse_cases(&with(row, col, value), "bad.csv")
            .unwrap_err()
            .to_string();
        assert!(
            err.starts_with(&format!(
                "bad.csv, row {row} (line {}), column {col}:",
                row + 1
            )) && err.contains(what),
            "{err}"
        );
    }
    let err = parse_cases("case,vehicle\n1,2\n", "h.csv")
        .unwrap_err()
        .to_string();
    assert!(err.contains("header (line 1)"), "{err}");
}

#[test]
fn the_in_force_tables_are_the_copied_files() {
    // The compiled-in tables are the files of data/, unchanged copies of the shared CNOSSOS-EU
    // tables: every value, exactly (the same decimal strings parse to the same f64).
    let track = data("cnossos_track_transfer_LH_TR.csv");
    for (kind, name) in [
        (TrackType::MonoblockSoftPad, "LH_TR_monoblock_soft_pad_dB"),
        (
            TrackType::MonoblockMediumPad,
            "LH_TR_monoblock_medium_pad_dB",
        ),
        (TrackType::MonoblockStiffPad, "LH_TR_monoblock_stiff_pad_dB"),
        (TrackType::BiblockSoftPad, "LH_TR_biblock_soft_pad_dB"),
        (TrackType::BiblockMediumPad, "LH_TR_biblock_medium_pad_dB"),
        (TrackType::BiblockStiffPad, "LH_TR_biblock_stiff_pad_dB"),
        (TrackType::WoodenSleepers, "LH_TR_wooden_sleepers_dB"),
        (
            TrackType::DirectFasteningBridge,
            "LH_TR_direct_fastening_bridge_dB",
        ),
    ] {
        assert_eq!(kind.transfer().to_vec(), column(&track, name), "{name}");
    }
    assert_eq!(column(&track, "f_nominal_Hz"), FREQUENCIES_HZ.to_vec());
    let vehicle = data("cnossos_vehicle_transfer_LH_VEH.csv");
    for (kind, name) in [
        (WheelType::Diameter920, "LH_VEH_wheel_D920mm_dB"),
        (WheelType::Diameter840, "LH_VEH_wheel_D840mm_dB"),
        (WheelType::Diameter680, "LH_VEH_wheel_D680mm_dB"),
        (WheelType::Diameter1200, "LH_VEH_wheel_D1200mm_dB"),
    ] {
        assert_eq!(kind.transfer().to_vec(), column(&vehicle, name), "{name}");
    }
    let bridge = data("cnossos_bridge_transfer_LH_BRIDGE.csv");
    assert_eq!(
        BridgeType::Plus10dBA.transfer().to_vec(),
        column(&bridge, "LH_BRIDGE_concrete_or_masonry_dB")
    );
    assert_eq!(
        BridgeType::Plus15dBA.transfer().to_vec(),
        column(&bridge, "LH_BRIDGE_steel_ballasted_dB")
    );
    // Wavelength tables: the levels, and the nominal wavelengths the interpolation uses.
    let filter = data("cnossos_contact_filter_A3.csv");
    let nominal = column(&filter, "wavelength_nominal_mm");
    for (kind, name) in [
        (ContactFilterA3::Load50kNWheel360mm, "A3_load50kN_D360mm_dB"),
        (ContactFilterA3::Load50kNWheel680mm, "A3_load50kN_D680mm_dB"),
        (ContactFilterA3::Load25kNWheel920mm, "A3_load25kN_D920mm_dB"),
        (ContactFilterA3::Load50kNWheel920mm, "A3_load50kN_D920mm_dB"),
        (
            ContactFilterA3::Load100kNWheel920mm,
            "A3_load100kN_D920mm_dB",
        ),
    ] {
        let table = kind.table();
        assert_eq!(table.levels_db().to_vec(), column(&filter, name), "{name}");
        for (ours, mm) in table.wavelengths().iter().zip(&nominal) {
            // Labels such as 31.5 mm are rebuilt from the band number: rounding only.
            assert!((ours / (mm * MM) - 1.0).abs() < 1e-12, "{ours} vs {mm} mm");
        }
    }
    let rail = data("cnossos_rail_roughness_Lr_TR.csv");
    assert_eq!(
        rail_roughness_table(RailRoughness::EnIso3095)
            .levels_db()
            .to_vec(),
        column(&rail, "Lr_TR_EN_ISO_3095_2013_dB_re_1um")
    );
    assert_eq!(
        rail_roughness_table(RailRoughness::AverageNetwork)
            .levels_db()
            .to_vec(),
        column(&rail, "Lr_TR_average_network_NoiseModelling_dB_re_1um")
    );
    let impact = data("cnossos_impact_roughness_Lr_IMPACT.csv");
    assert_eq!(
        impact_roughness_single().levels_db().to_vec(),
        column(
            &impact,
            "Lr_IMPACT_single_joint_switch_crossing_per_100m_dB_re_1um"
        )
    );
    // The wheel table's rows above 1000 mm are padding equal to the 1000 mm row, so holding
    // the end value reads the same; the compiled table is the 32 rows from 1000 mm.
    let wheel = data("cnossos_wheel_roughness_Lr_VEH_noisemodelling.csv");
    for (kind, name) in [
        (
            WheelRoughness::CastIronTread,
            "Lr_VEH_cast_iron_tread_dB_re_1um",
        ),
        (WheelRoughness::Composite, "Lr_VEH_composite_dB_re_1um"),
        (WheelRoughness::DiscBrake, "Lr_VEH_disc_brake_dB_re_1um"),
    ] {
        let file = column(&wheel, name);
        assert_eq!(
            wheel_roughness_in_force(kind).levels_db().to_vec(),
            file[3..].to_vec()
        );
        assert!(file[..3].iter().all(|&l| l == file[3]), "{name}");
    }
    // Every copied table names its source on its first line.
    for name in [
        "cnossos_track_transfer_LH_TR.csv",
        "cnossos_vehicle_transfer_LH_VEH.csv",
        "cnossos_bridge_transfer_LH_BRIDGE.csv",
        "cnossos_contact_filter_A3.csv",
        "cnossos_rail_roughness_Lr_TR.csv",
        "cnossos_impact_roughness_Lr_IMPACT.csv",
        "cnossos_wheel_roughness_Lr_VEH_noisemodelling.csv",
        "cnossos_rail_vehicles_2015.csv",
        "cnossos_rail_frequency_tables_2015.csv",
        "cnossos_rail_wavelength_tables_2015.csv",
        "cnossos_rail_emission_cases_2015.csv",
    ] {
        assert!(data(name).starts_with("# source:"), "{name}");
    }
}

/// The four-axle cast-iron tread-braked vehicle of the text in force on EN ISO 3095 rail,
/// monoblock sleepers on medium pads.
fn tread_braked_wagon() -> (Vehicle, Track) {
    let vehicle = Vehicle {
        axles: 4,
        wheel_roughness: wheel_roughness_in_force(WheelRoughness::CastIronTread),
        contact_filter: ContactFilterA3::Load50kNWheel920mm.table(),
        wheel_transfer: WheelType::Diameter920.transfer(),
        superstructure_transfer: None,
        traction: None,
        aerodynamic: None,
        tram: false,
    };
    let track = Track {
        rail_roughness: rail_roughness_table(RailRoughness::EnIso3095),
        track_transfer: TrackType::MonoblockMediumPad.transfer(),
        impact: None,
        bridge: Bridge::None,
        squeal_db: 0.0,
    };
    (vehicle, track)
}

/// L_W,0 per vehicle over the 24 bands, unweighted and A-weighted [dB re 1 pW].
fn total_power(vehicle: &Vehicle, track: &Track, speed_kmh: f64) -> (f64, f64) {
    let power = vehicle_power(
        vehicle,
        track,
        &Operation::Constant {
            speed: speed_kmh * KMH,
            flow: 1.0 / 3600.0,
        },
        Coefficients::InForce,
    )
    .unwrap();
    let levels = power.at(SourceHeight::A);
    (energy_sum(&levels), a_weighted_total(&levels))
}

#[test]
fn rolling_noise_rises_about_nine_db_per_doubling_of_speed() {
    let (vehicle, track) = tread_braked_wagon();
    let levels: Vec<(f64, f64)> = [50.0, 100.0, 200.0]
        .iter()
        .map(|&v| total_power(&vehicle, &track, v))
        .collect();
    for pair in levels.windows(2) {
        let (rise, rise_a) = (pair[1].0 - pair[0].0, pair[1].1 - pair[0].1);
        eprintln!(
            "L_W,0 {:.2} → {:.2} dB (+{rise:.2} dB), L_WA,0 {:.2} → {:.2} dB(A) (+{rise_a:.2} dB) \
             per doubling",
            pair[0].0, pair[1].0, pair[0].1, pair[1].1
        );
        // Rolling noise goes nearly as 30 log₁₀ V (9.0 dB a doubling) in the A-weighted level,
        // the measure the range 8–9.5 dB of the issue is stated for (docs/cnossos.md). The
        // unweighted sum rises less (5.9 and 7.3 dB): at 50 km/h it holds about as much
        // energy in the eleven bands 1–10 kHz, where the roughness with the contact filter
        // has levelled off near −23 dB and barely changes with speed, as in its 315 Hz peak.
        assert!((8.0..=9.5).contains(&rise_a), "{levels:?}");
        assert!(rise < rise_a, "{levels:?}");
    }
}

fn running(speed_kmh: f64, per_hour: f64) -> Operation {
    Operation::Constant {
        speed: speed_kmh * KMH,
        flow: per_hour / 3600.0,
    }
}

#[test]
fn the_text_in_force_reads_the_roughness_at_no_less_than_50_kmh() {
    let (vehicle, track) = tread_braked_wagon();
    let power = |v: f64, set| vehicle_power(&vehicle, &track, &running(v, 1.0), set).unwrap();
    // Exactly the same numbers: the floor replaces the speed before anything is computed.
    assert_eq!(
        power(30.0, Coefficients::InForce).roughness,
        power(50.0, Coefficients::InForce).roughness
    );
    assert_ne!(
        power(30.0, Coefficients::Directive2015).roughness,
        power(50.0, Coefficients::Directive2015).roughness
    );
    let tram = Vehicle {
        tram: true,
        ..vehicle.clone()
    };
    let tram_power = |v: f64| {
        vehicle_power(&tram, &track, &running(v, 1.0), Coefficients::InForce)
            .unwrap()
            .roughness
    };
    assert_eq!(tram_power(20.0), tram_power(30.0));
    assert_ne!(tram_power(30.0), tram_power(50.0));
}

#[test]
fn impact_is_added_after_the_contact_filter_and_scales_with_joint_density() {
    let (vehicle, track) = tread_braked_wagon();
    let plain =
        vehicle_power(&vehicle, &track, &running(80.0, 1.0), Coefficients::InForce).unwrap();
    let single = impact_roughness_single().at_speed(80.0 * KMH);
    for density in [0.01, 0.1] {
        let jointed = Track {
            impact: Some(Impact {
                roughness: impact_roughness_single(),
                joint_density: density,
            }),
            ..track.clone()
        };
        let power = vehicle_power(
            &vehicle,
            &jointed,
            &running(80.0, 1.0),
            Coefficients::InForce,
        )
        .unwrap();
        for i in 0..FREQUENCIES_HZ.len() {
            // L_R,TOT ⊕ (L_R,IMPACT-SINGLE + 10 log₁₀(n_l/0.01)), the impact without A3; 1e-9:
            // rounding of the energy sums.
            let raise = 10.0 * (density / 0.01f64).log10();
            let expected = energy_sum(&[plain.roughness[i], single[i] + raise]);
            assert!((power.roughness[i] - expected).abs() < 1e-9, "band {i}");
        }
    }
}

#[test]
fn in_force_bridges_are_a_source_of_their_own_without_directivity() {
    let (vehicle, track) = tread_braked_wagon();
    let bridge = Track {
        bridge: Bridge::Transfer(BridgeType::Plus10dBA.transfer()),
        ..track
    };
    let power = vehicle_power(
        &vehicle,
        &bridge,
        &running(100.0, 1.0),
        Coefficients::InForce,
    )
    .unwrap();
    let transfer = BridgeType::Plus10dBA.transfer();
    for i in 0..FREQUENCIES_HZ.len() {
        // L_R,TOT + L_H,BRIDGE + 10 log₁₀ 4 (eq. 2.3.18), to rounding.
        let expected = power.roughness[i] + transfer[i] + 10.0 * 4f64.log10();
        assert!((power.bridge[i] - expected).abs() < 1e-9);
    }
    // Along the track (φ = 0, ψ = 0) the dipole takes 20 dB off rolling noise (eq. 2.3.15,
    // 10 log₁₀ 0.01) and nothing off the bridge; the vehicle has no traction or aerodynamic
    // noise. To rounding.
    let along = Angles {
        horizontal: 0.0,
        vertical: 0.0,
    };
    let directed = directional_power(&power, along, Coefficients::InForce);
    for i in 0..FREQUENCIES_HZ.len() {
        let expected = energy_sum(&[power.rolling[i] - 20.0, power.bridge[i]]);
        assert!((directed[0][i] - expected).abs() < 1e-9, "band {i}");
    }
}

#[test]
fn aerodynamic_noise_counts_above_200_kmh_and_idling_is_traction_only() {
    let catalogue = Catalogue2015::get();
    let text = data("cnossos_rail_emission_cases_2015.csv");
    let case = parse_cases(&text, "cases.csv").unwrap().remove(0);
    let vehicle = &case.vehicle;
    let power = |op: Operation| {
        vehicle_power(vehicle, &case.track, &op, Coefficients::Directive2015).unwrap()
    };
    assert!(power(running(200.0, 1.0)).aerodynamic[1]
        .iter()
        .all(|l| *l == f64::NEG_INFINITY));
    let at_reference = power(running(300.0, 1.0));
    let table = catalogue
        .frequency_table("aerodynamic", 3, Some(SourceHeight::B))
        .unwrap();
    // At V₀ = 300 km/h the term α log₁₀(V/V₀) is zero: the table itself, to rounding.
    for (ours, tabled) in at_reference.aerodynamic[1].iter().zip(table) {
        assert!((ours - tabled).abs() < 1e-9);
    }
    let idling = power(Operation::Idling {
        idling_time: 3600.0,
        reference_time: 12.0 * 3600.0,
        section_length: 100.0,
    });
    assert!(idling.rolling.iter().all(|l| *l == f64::NEG_INFINITY));
    assert_eq!(idling.traction, vehicle.traction.as_ref().unwrap().idling);
}

#[test]
fn flows_add_in_energy() {
    let (vehicle, track) = tread_braked_wagon();
    let one = [Flow {
        vehicle: &vehicle,
        operation: running(100.0, 10.0),
    }];
    let two = [one[0], one[0]];
    let single = line_emission(&one, &track, Angles::BROADSIDE, Coefficients::InForce).unwrap();
    let double = line_emission(&two, &track, Angles::BROADSIDE, Coefficients::InForce).unwrap();
    // Two equal flows are one of twice the flow: +10 log₁₀ 2 = 3.0103 dB, to rounding.
    let rise = double.total(SourceHeight::A) - single.total(SourceHeight::A);
    assert!((rise - 10.0 * 2f64.log10()).abs() < 1e-9, "{rise}");
    let twice = [Flow {
        vehicle: &vehicle,
        operation: running(100.0, 20.0),
    }];
    let doubled = line_emission(&twice, &track, Angles::BROADSIDE, Coefficients::InForce).unwrap();
    assert!((doubled.total(SourceHeight::A) - double.total(SourceHeight::A)).abs() < 1e-9);
}
