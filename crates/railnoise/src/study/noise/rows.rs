//! The rows of the noise stage's tables (`noise.csv`, `noise_components.csv`,
//! `noise_sweep.csv`, `noise_sensitivity.csv`): levels in dB with their references, each
//! cell the shortest round-trip form of its number, empty where the level is −∞ (no input in
//! the band).

use super::{NoiseBand, NoiseOutcome, SensitivityRow};
use crate::noise::SoundPowerLevels;
use crate::spectrum::{level_db, Reference};

/// A level as a cell: empty where it is not finite.
fn db(mean_square: f64, reference: Reference) -> String {
    let level = level_db(mean_square, reference);
    if level.is_finite() {
        level.to_string()
    } else {
        String::new()
    }
}

fn power(watts: f64) -> String {
    db(watts, Reference::Power)
}

/// A finite number as a cell, empty otherwise.
fn number(value: f64) -> String {
    if value.is_finite() {
        value.to_string()
    } else {
        String::new()
    }
}

/// The first three cells of every row: the source, its speed and load.
fn case_cells(outcome: &NoiseOutcome) -> Vec<String> {
    vec![
        outcome.source.clone(),
        outcome.speed_kmh.to_string(),
        outcome.load_kn.to_string(),
    ]
}

/// `noise.csv`: sound power per band and component [dB re 1 pW].
pub struct NoiseRow;

impl NoiseRow {
    /// The header. `wheel_db` is the wheel's whole surface motion, which is not the sum of its
    /// axial and radial parts (their cross term radiates too); `total_db` is wheel, rail and
    /// sleepers.
    pub const COLUMNS: [&'static str; 12] = [
        "source",
        "speed_kmh",
        "load_kn",
        "band_hz",
        "wheel_axial_db",
        "wheel_radial_db",
        "rail_vertical_db",
        "rail_lateral_db",
        "sleeper_db",
        "total_db",
        "wheel_db",
        "rail_db",
    ];

    /// The row of one band of an outcome.
    pub fn cells(outcome: &NoiseOutcome, band: &NoiseBand) -> Vec<String> {
        let p = band.response.power;
        let mut cells = case_cells(outcome);
        cells.extend([
            band.band.nominal.to_string(),
            power(p.wheel_axial),
            power(p.wheel_radial),
            power(p.rail_vertical),
            power(p.rail_lateral),
            power(p.sleeper),
            power(p.total()),
            power(p.wheel),
            power(p.rail_vertical + p.rail_lateral),
        ]);
        cells
    }
}

/// `noise_components.csv`: the chain per band, from the roughness to the velocities.
pub struct NoiseComponentRow;

impl NoiseComponentRow {
    /// The header: roughness before the filter and the filter [dB re 1 µm, dB], the input the
    /// model took, the contact force [dB re 1 N], the velocities at the contact (wheel, rail
    /// head) and of the sleeper under it [dB re 1e-9 m/s].
    pub const COLUMNS: [&'static str; 15] = [
        "source",
        "speed_kmh",
        "load_kn",
        "band_hz",
        "roughness_db",
        "contact_filter_db",
        "input_db",
        "force_vertical_db",
        "force_lateral_db",
        "wheel_velocity_vertical_db",
        "wheel_velocity_lateral_db",
        "rail_velocity_vertical_db",
        "rail_velocity_lateral_db",
        "sleeper_velocity_db",
        "input",
    ];

    /// The row of one band of an outcome.
    pub fn cells(outcome: &NoiseOutcome, band: &NoiseBand) -> Vec<String> {
        let r = &band.response;
        let velocity = |v: f64| db(v, Reference::Velocity);
        let mut cells = case_cells(outcome);
        cells.extend([
            band.band.nominal.to_string(),
            db(band.roughness, Reference::Displacement),
            number(band.contact_filter_db()),
            db(band.filtered, Reference::Displacement),
            db(r.force[0], Reference::Force),
            db(r.force[1], Reference::Force),
            velocity(r.wheel_velocity[0]),
            velocity(r.wheel_velocity[1]),
            velocity(r.rail_velocity[0]),
            velocity(r.rail_velocity[1]),
            velocity(r.sleeper_velocity),
            outcome.input.clone(),
        ]);
        cells
    }
}

/// The A-weighted levels as cells: total, wheel, rail, sleepers.
fn level_cells(levels: &SoundPowerLevels) -> [String; 4] {
    [
        number(levels.total),
        number(levels.wheel),
        number(levels.rail),
        number(levels.sleeper),
    ]
}

/// `noise_sweep.csv`: A-weighted levels per source, speed and load [dB(A) re 1 pW].
pub struct NoiseSweepRow;

impl NoiseSweepRow {
    /// The header; after the levels, a defect's losses of contact per revolution and peak
    /// force (empty for a roughness) and the input.
    pub const COLUMNS: [&'static str; 10] = [
        "source",
        "speed_kmh",
        "load_kn",
        "lwa_total_db",
        "lwa_wheel_db",
        "lwa_rail_db",
        "lwa_sleeper_db",
        "loss_of_contact_count",
        "peak_force_kn",
        "input",
    ];

    /// The row of an outcome.
    pub fn cells(outcome: &NoiseOutcome) -> Vec<String> {
        let mut cells = case_cells(outcome);
        cells.extend(level_cells(&outcome.levels));
        match outcome.defect {
            Some(run) => cells.extend([
                run.loss_of_contact_count.to_string(),
                run.peak_force_kn.to_string(),
            ]),
            None => cells.extend([String::new(), String::new()]),
        }
        cells.push(outcome.input.clone());
        cells
    }
}

impl SensitivityRow {
    /// The header of `noise_sensitivity.csv`.
    pub const COLUMNS: [&'static str; 9] = [
        "source",
        "speed_kmh",
        "load_kn",
        "parameter",
        "value",
        "lwa_total_db",
        "lwa_wheel_db",
        "lwa_rail_db",
        "lwa_sleeper_db",
    ];

    /// The row's cells.
    pub fn cells(&self) -> Vec<String> {
        let mut cells = vec![
            self.source.clone(),
            self.speed_kmh.to_string(),
            self.load_kn.to_string(),
            self.parameter.to_string(),
            self.value.to_string(),
        ];
        cells.extend(level_cells(&self.levels));
        cells
    }
}
