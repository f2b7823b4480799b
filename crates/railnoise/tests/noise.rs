//! The sound power of one wheel and its track: invariants of the noise model on the preset
//! finite-element wheel (a few of its modes, three bands, to keep the radiation cheap), the
//! Table 1 track and the UIC 60.

mod common;

use common::preset_wheel;
use railnoise::contact::{lateral_contact_stiffness, ContactGeometry};
use railnoise::noise::{BandPower, NoiseModel};
use railnoise::radiation::{uic60_outline, Section};
use railnoise::scenario::RadiationSpec;
use railnoise::spectrum::{bands_between, Band};
use railnoise::study::{rail_radiation, sleeper_radiation, wheel_radiation, WheelRadiationTable};
use railnoise::track::{ContactPoint, CoupledTrack};
use railnoise::vibration::WheelRadiator;
use railnoise::wheel::{ModalWheel, ModeFamily};

struct Setup {
    wheel: ModalWheel,
    radiator: WheelRadiator,
    track: CoupledTrack,
    rail: Vec<railnoise::study::RailRadiationRow>,
    sleeper: Vec<railnoise::study::SleeperRadiationRow>,
    perimeter: f64,
    bands: Vec<Band>,
    stiffness: [f64; 2],
}

/// The preset wheel's n = 2, 3 axial and n = 0 radial modes at the 250 Hz, 1 kHz and 2 kHz
/// bands, under 100 kN.
fn setup(keep_axial_shapes: bool) -> Setup {
    let mut wheel = preset_wheel().clone();
    wheel.modes.retain(|m| {
        (m.family == ModeFamily::Axial && m.nodal_circles == 0 && [2, 3].contains(&m.order))
            || (m.family == ModeFamily::Radial && m.order == 0)
    });
    if !keep_axial_shapes {
        for m in &mut wheel.modes {
            m.contact_shape.axial = 0.0;
        }
    }
    let bands: Vec<Band> = bands_between(250.0, 2000.0)
        .into_iter()
        .filter(|b| [250.0, 1000.0, 2000.0].contains(&b.nominal))
        .collect();
    let settings = RadiationSpec::default().settings().unwrap();
    let rows = wheel_radiation(&wheel, &settings, &bands, &|| {}).unwrap();
    let radiator = WheelRadiator::new(&WheelRadiationTable::new(&wheel, &settings, rows)).unwrap();
    let geometry = ContactGeometry::wu_thompson_2002();
    let vertical = geometry
        .hertz_contact()
        .unwrap()
        .linearised_stiffness(100e3)
        .unwrap();
    Setup {
        radiator,
        track: CoupledTrack::table_1(),
        rail: rail_radiation(&uic60_outline(), &settings, &bands).unwrap(),
        sleeper: sleeper_radiation(&settings, &bands),
        perimeter: Section::new(&uic60_outline()).unwrap().perimeter(),
        stiffness: [
            vertical,
            lateral_contact_stiffness(&geometry, 100e3).unwrap(),
        ],
        wheel,
        bands,
    }
}

fn model<'a>(s: &'a Setup, contact_point: ContactPoint) -> NoiseModel<'a> {
    NoiseModel {
        wheel: &s.wheel,
        wheel_radiation: &s.radiator,
        track: &s.track,
        contact_point,
        contact_stiffness: s.stiffness,
        rail_radiation: &s.rail,
        rail_perimeter: s.perimeter,
        sleeper_radiation: &s.sleeper,
        // Half a 2.5 m × 0.25 m sleeper every 0.6 m.
        sleeper_area_per_length: 0.5 * 2.5 * 0.25 / 0.6,
        medium: RadiationSpec::default().settings().unwrap().medium,
    }
}

fn offset(lateral_offset: f64) -> ContactPoint {
    ContactPoint {
        lateral_offset,
        ..ContactPoint::uic60_crown()
    }
}

#[test]
fn six_decibels_more_roughness_is_six_decibels_more_power_in_every_band_and_component() {
    let s = setup(true);
    let m = model(&s, offset(0.01));
    let one = m.band_powers(&s.bands, &[1e-12; 3]).unwrap();
    let four = m.band_powers(&s.bands, &[4e-12; 3]).unwrap();
    for (a, b) in one.iter().zip(&four) {
        for (x, y) in a.components().iter().zip(b.components()) {
            assert!(*x > 0.0 && x.is_finite(), "{a:?}");
            // The quadrature is the same; only the scale differs: round-off.
            assert!((y / x - 4.0).abs() < 1e-12, "{a:?} / {b:?}");
        }
    }
}

#[test]
fn without_lateral_coupling_nothing_moves_laterally() {
    // No axial contact shape in any mode and the contact on the crown (e = 0): the 2 × 2
    // solve has no cross terms, so the lateral force, hence the rail's lateral power, is 0.
    let s = setup(false);
    let powers = model(&s, offset(0.0))
        .band_powers(&s.bands, &[1e-12; 3])
        .unwrap();
    for p in &powers {
        assert_eq!(p.rail_lateral, 0.0, "{p:?}");
        assert!(p.rail_vertical > 0.0 && p.wheel > 0.0);
    }
}

#[test]
fn doubling_the_accuracy_of_the_band_means_changes_no_band_by_0_1_db() {
    let s = setup(true);
    let m = model(&s, offset(0.01));
    let coarse = m.band_powers(&s.bands, &[1e-12; 3]).unwrap();
    let fine = m.band_powers_to(&s.bands, &[1e-12; 3], 1e-7).unwrap();
    for (a, b) in coarse.iter().zip(&fine) {
        for (x, y) in a.components().iter().zip(b.components()) {
            let change = 10.0 * (y / x).log10();
            println!("{} Hz: {change:+.5} dB", a.band_hz);
            assert!(change.abs() < 0.1, "{a:?} vs {b:?}");
        }
    }
    let total: Vec<f64> = coarse.iter().map(BandPower::total).collect();
    println!("total power at 1e-12 m² of roughness per band: {total:?} W");
}

/// A CNOSSOS-EU transfer-function column of `text` (a table shipped in `data/`), per nominal
/// band [dB].
fn cnossos_column(text: &str, column: &str) -> Vec<(f64, f64)> {
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at = header.iter().position(|h| *h == column).unwrap();
    lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            (cells[0].parse().unwrap(), cells[at].parse().unwrap())
        })
        .collect()
}

/// Plausibility against CNOSSOS-EU (an independent method, not an oracle): for 0 dB re 1 µm of
/// roughness in every band, one axle (two wheels, two rails: +3 dB on one wheel and its rail)
/// of the preset wheel on the Table 1 track against L_H,TR (monoblock sleepers, medium pad)
/// and L_H,VEH (920 mm wheel). What holds is asserted, within ±5 dB:
/// * the track from 630 Hz to 5 kHz (worst +4.7 dB at 2 kHz); from 315 to 500 Hz it is 4–8
///   dB below, the Table 1 track decaying at 11–19 dB/m there (a stiff, well-damped support:
///   the rail radiates over a shorter length than on a medium-pad track);
/// * the wheel from 1 to 5 kHz (worst −3.4 dB); below 1 kHz it is 6–17 dB below, not yet
///   explained (docs/noise.md: not the wheelset's rigid body; likely the low contact force
///   where the Table 1 track's receptance peaks);
/// * the rail dominates from 630 Hz to 2 kHz and the wheel from 2.5 kHz to 5 kHz.
#[test]
fn one_axle_is_within_5_db_of_cnossos_where_the_models_share_their_physics() {
    let wheel = preset_wheel().clone();
    let bands = railnoise::study::radiation_bands();
    let settings = RadiationSpec::default().settings().unwrap();
    // The shipped table of the preset wheel, which `wheel_radiation.rs` checks against the
    // boundary elements (12 s) to round-off.
    let table = WheelRadiationTable::preset_for(&wheel, &settings, &bands).unwrap();
    let radiator = WheelRadiator::new(&table).unwrap();
    let mut s = setup(true);
    s.rail = rail_radiation(&uic60_outline(), &settings, &bands).unwrap();
    s.sleeper = sleeper_radiation(&settings, &bands);
    s.wheel = wheel;
    s.radiator = radiator;
    s.bands = bands;
    let powers = model(&s, offset(0.01))
        .band_powers(&s.bands, &vec![1e-12; s.bands.len()])
        .unwrap();
    let axle_db = |w: f64| 10.0 * (2.0 * w / 1e-12).log10();
    let track = cnossos_column(
        include_str!("../data/cnossos_track_transfer_LH_TR.csv"),
        "LH_TR_monoblock_medium_pad_dB",
    );
    let vehicle = cnossos_column(
        include_str!("../data/cnossos_vehicle_transfer_LH_VEH.csv"),
        "LH_VEH_wheel_D920mm_dB",
    );
    for ((p, t), v) in powers.iter().zip(&track).zip(&vehicle) {
        assert_eq!(p.band_hz, t.0);
        let ours_track = axle_db(p.rail_vertical + p.rail_lateral + p.sleeper);
        let ours_wheel = axle_db(p.wheel);
        let (dt, dv) = (ours_track - t.1, ours_wheel - v.1);
        println!(
            "{:>6} Hz: track {ours_track:6.1} dB ({dt:+5.1}), wheel {ours_wheel:6.1} dB ({dv:+5.1})",
            p.band_hz
        );
        let f = p.band_hz;
        if (630.0..=5000.0).contains(&f) {
            assert!(dt.abs() <= 5.0, "track at {f} Hz: {dt:+.1} dB");
        }
        if (315.0..=500.0).contains(&f) {
            assert!((-9.0..-3.0).contains(&dt), "track at {f} Hz: {dt:+.1} dB");
        }
        if (1000.0..=5000.0).contains(&f) {
            assert!(dv.abs() <= 5.0, "wheel at {f} Hz: {dv:+.1} dB");
        }
        if (630.0..=2000.0).contains(&f) {
            assert!(ours_track > ours_wheel, "{f} Hz");
        }
        if (2500.0..=5000.0).contains(&f) {
            assert!(ours_wheel > ours_track, "{f} Hz");
        }
    }
}

#[test]
fn a_scenario_names_the_files_of_its_noise_setup() {
    use railnoise::scenario::{Scenario, NOISE_FIG20_SCENARIO};
    use railnoise::study::NoiseSetup;
    let text = format!("{NOISE_FIG20_SCENARIO}\n[radiation]\nrail_outline_file = \"rail.csv\"\n");
    let scenario = Scenario::from_toml(&text).unwrap();
    let error = NoiseSetup::of_scenario(&scenario, &|name| Err(format!("no {name} here")))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("[radiation] rail_outline_file = \"rail.csv\": no rail.csv here"),
        "{error}"
    );
    // Without files: the preset wheel's shipped table and the UIC 60.
    let setup =
        NoiseSetup::of_scenario(&Scenario::from_toml(NOISE_FIG20_SCENARIO).unwrap(), &|_| {
            Err("no files".into())
        })
        .unwrap();
    assert_eq!(setup.bands.len(), 24);
    assert_eq!(setup.wheel.modes.len(), 34);
}
