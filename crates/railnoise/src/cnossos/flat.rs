//! A wheel flat as a CNOSSOS-EU source: its equivalent roughness (eq. 10 of the paper) on the
//! directive's wavelength grid, in the form of Table G-4, added to a vehicle's rolling noise.
//!
//! # Assumptions (docs/cnossos.md, "A flat as a CNOSSOS source")
//! * **One hit per revolution.** R_eq is the line spectrum of one wheel revolution of the
//!   time-domain run: the roughness of the flat's wheel, repeated every circumference 2πr.
//!   To that wheel the flat is a "joint" every 2πr, a density 1/(2πr); Table G-4's form is
//!   the level at the reference density of one per 100 m (eq. 2.3.12):
//!   L_single = L_R,eq − 10 lg((1/2πr)/0.01 m⁻¹).
//! * **One wheel of a vehicle.** CNOSSOS's rolling noise is per axle, both wheels and both
//!   rails, times N_a (eqs. 2.3.8–2.3.9). A flat roughens one wheel of the 2 N_a, so per
//!   vehicle it adds 1/(2 N_a) of its energy to the mean roughness: the joint density
//!   n_flats/(2 N_a · 2πr) for `n_flats` flats on the vehicle's wheels (a train's flats share
//!   out the same way over its vehicles).
//! * **No contact filter.** R_eq already holds the contact (eq. 10 inverts the contact force
//!   through the contact spring), so it is added after A3, as the directive adds impact
//!   roughness (eq. 2.3.11).
//! * R_eq depends on speed and load (the loss of contact): each speed and load has its own
//!   spectrum, not one scaled table.

use serde::Serialize;

use crate::cnossos::bands::{energy, level, BandLevels, WavelengthTable};
use crate::cnossos::{rolling_emission, Coefficients, Impact, Track, Vehicle};
use crate::error::Result;
use crate::roughness::RoughnessSpectrum;
use crate::spectrum::LineSpectrum;
use crate::units::{require_positive, Unit};

/// Band number of the directive's longest wavelength band, 1000 mm.
pub const LONGEST_BAND: i32 = 30;
/// Band number of its shortest, 0.8 mm.
pub const SHORTEST_BAND: i32 = -1;

/// Level standing for "no roughness" in a table read at the bands [dB re 1 µm]: the tables are
/// interpolated in level, where −∞ would give NaN; 10⁻³⁰ of 1 µm² is no energy at all.
const NO_ROUGHNESS_DB: f64 = -300.0;

/// A flat's equivalent roughness on the CNOSSOS-EU grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlatImpact {
    /// Exact band-centre wavelengths, 1000 mm … 0.8 mm \[m\].
    pub wavelengths: Vec<f64>,
    /// R_eq per band [dB re 1 µm]; −∞ where no harmonic of the revolution falls, or where the
    /// run does not resolve the band.
    pub equivalent_roughness_db: Vec<f64>,
    /// The same as an impact roughness at one hit per 100 m, Table G-4's form [dB re 1 µm].
    pub single_db: Vec<f64>,
    /// Hits per metre of the flat's wheel: 1/(2πr) [1/m].
    pub hits_per_metre: f64,
}

impl FlatImpact {
    /// The flat of a run at speed V [m/s] on a wheel of radius r \[m\], from the line spectrum
    /// of its equivalent roughness over one revolution.
    ///
    /// # Errors
    /// A non-positive speed or radius.
    pub fn new(equivalent_roughness: &LineSpectrum, speed: f64, wheel_radius: f64) -> Result<Self> {
        require_positive("wheel radius", wheel_radius, Unit::M)?;
        let grid =
            RoughnessSpectrum::of_lines(equivalent_roughness, speed, LONGEST_BAND, SHORTEST_BAND)?;
        let hits_per_metre = 1.0 / (std::f64::consts::TAU * wheel_radius);
        let below = level(hits_per_metre / crate::cnossos::REFERENCE_JOINT_DENSITY);
        Ok(FlatImpact {
            wavelengths: grid.wavelengths(),
            single_db: grid.levels_db().iter().map(|l| l - below).collect(),
            equivalent_roughness_db: grid.levels_db().to_vec(),
            hits_per_metre,
        })
    }

    /// The impact of `flats` such flats on a vehicle of `axles` axles: Table G-4's form at the
    /// density flats/(2 N_a · 2πr).
    pub fn impact(&self, flats: f64, axles: u32) -> Impact {
        let floored: Vec<f64> = self
            .single_db
            .iter()
            .map(|l| l.max(NO_ROUGHNESS_DB))
            .collect();
        let spectrum =
            RoughnessSpectrum::new(&self.wavelengths, &floored).expect("the grid's own bands");
        Impact {
            roughness: WavelengthTable::from_spectrum(&spectrum),
            joint_density: flats * self.hits_per_metre / (2.0 * f64::from(axles)),
        }
    }
}

/// A wavelength table of no roughness on the directive's grid.
fn silent() -> WavelengthTable {
    let grid: Vec<f64> = (SHORTEST_BAND..=LONGEST_BAND)
        .rev()
        .map(|j| 1e-3 * 10f64.powf(f64::from(j) / 10.0))
        .collect();
    let spectrum = RoughnessSpectrum::new(&grid, &vec![NO_ROUGHNESS_DB; grid.len()])
        .expect("the directive's grid");
    WavelengthTable::from_spectrum(&spectrum)
}

/// Rolling noise per vehicle with and without flats [dB re 1 pW], source A.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlatVehicle {
    /// The vehicle as it is (its track's joints included).
    pub without: BandLevels,
    /// The flats' part alone: their impact roughness through the track and vehicle.
    pub flats: BandLevels,
    /// Both: the energy sum (eq. 2.3.11 adds roughness energies; the rest is linear in them).
    pub with: BandLevels,
}

/// The vehicle's rolling noise (and the track's bridge, if any) at speed V [m/s] without and
/// with `flats` flats of `impact` on its wheels.
///
/// # Errors
/// Those of [`vehicle_power`](crate::cnossos::vehicle_power).
pub fn vehicle_with_flats(
    vehicle: &Vehicle,
    track: &Track,
    impact: &FlatImpact,
    flats: f64,
    speed: f64,
    coefficients: Coefficients,
) -> Result<FlatVehicle> {
    let rolling = |v: &Vehicle, t: &Track| {
        Ok::<_, crate::Error>(rolling_emission(v, t, speed, coefficients)?.total)
    };
    let without = rolling(vehicle, track)?;
    // The flats alone: no rail or wheel roughness, no joints, the flats as the impact; the
    // contact filter acts on nothing, as it should not act on R_eq.
    let bare_vehicle = Vehicle {
        wheel_roughness: silent(),
        ..vehicle.clone()
    };
    let bare_track = Track {
        rail_roughness: silent(),
        impact: Some(impact.impact(flats, vehicle.axles)),
        ..track.clone()
    };
    let flats = rolling(&bare_vehicle, &bare_track)?;
    let with = std::array::from_fn(|i| level(energy(without[i]) + energy(flats[i])));
    Ok(FlatVehicle {
        without,
        flats,
        with,
    })
}
