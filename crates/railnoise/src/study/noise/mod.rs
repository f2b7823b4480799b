//! The noise stage (section 6.2): each source of a scenario — its rolling roughness and its
//! defects — at each speed and load, through the noise model of [`crate::noise`] to sound
//! power per band and A-weighted levels.
//!
//! * A rolling roughness (`[roughness]`) is filtered by the contact (`[contact_filter]`) in
//!   its wavelength bands, mapped onto the frequency bands at the speed (energy-exact, see
//!   [`crate::roughness`]), and the wheel's and the rail's added as energy.
//! * A defect is run in the time domain (section 4) with the scenario's wheel, contact and
//!   track; its equivalent roughness (eq. 10) per band over one revolution excites the noise
//!   model without a contact filter, since eq. (10) already holds the contact. With
//!   [`DefectInput::X0`] the defect's own relative displacement x₀ does instead (Fig. 22).
//!
//! The band of a line spectrum is its mean square, spread over the band as the noise model
//! spreads every roughness (TWINS takes one-third-octave roughness spectra too).
//!
//! This file prepares the model ([`NoiseSetup`]); `sweep` runs the sources, `sensitivity`
//! varies the lateral parameters and fits slopes against speed, `rows` writes the tables.

mod rows;
mod sensitivity;
mod sweep;

pub use rows::{NoiseComponentRow, NoiseRow, NoiseSweepRow};
pub use sensitivity::{
    lwa_slope, sensitivity, slope_per_decade, speed_curve, SensitivityRow, SENSITIVITY_OFFSETS_MM,
    SENSITIVITY_PAD_FACTORS,
};
pub use sweep::{
    filter_name, noise_sources, noise_sweep, noise_sweep_steps, DefectRun, NoiseBand, NoiseOutcome,
    NoiseSource,
};

use crate::contact::{lateral_contact_stiffness, ContactGeometry, ContactPatch, HertzContact};
use crate::error::{Error, Result};
use crate::noise::{BandResponse, NoiseModel};
use crate::radiation::{Medium, RailRadiationRow, Section, SleeperRadiationRow};
use crate::scenario::{ContactFilterSpec, RollingRoughness, Scenario, DEFAULT_BAND_TOLERANCE};
use crate::spectrum::Band;
use crate::study::{rail_radiation, sleeper_radiation, RadiationSettings};
use crate::track::{ContactPoint, CoupledTrack};
use crate::vibration::{WheelRadiationTable, WheelRadiator};
use crate::wheel::ModalWheel;

/// The wheel, track, radiators and contact of a scenario's noise model, prepared once for
/// every source, speed and load.
#[derive(Debug, Clone)]
pub struct NoiseSetup {
    /// The finite-element wheel's modes.
    pub wheel: ModalWheel,
    /// Its modal radiation on [`NoiseSetup::bands`].
    pub radiator: WheelRadiator,
    /// The track in three directions.
    pub track: CoupledTrack,
    /// Where the contact sits on the head.
    pub contact_point: ContactPoint,
    /// σ of the rail per band.
    pub rail_radiation: Vec<RailRadiationRow>,
    /// The rail section's perimeter \[m\].
    pub rail_perimeter: f64,
    /// σ of the sleeper per band.
    pub sleeper_radiation: Vec<SleeperRadiationRow>,
    /// Sleeper area radiating per metre of one rail: half a sleeper per spacing [m²/m].
    pub sleeper_area_per_length: f64,
    /// The air.
    pub medium: Medium,
    /// The bands, those of the radiation tables.
    pub bands: Vec<Band>,
    /// The contact geometry: the patch of the contact filter and the lateral stiffness.
    pub geometry: ContactGeometry,
    /// The vertical contact law, linearised at each static load.
    pub hertz: HertzContact,
    /// The contact filter of rolling roughness.
    pub filter: ContactFilterSpec,
    /// Relative accuracy of each band mean.
    pub tolerance: f64,
}

impl NoiseSetup {
    /// The setup of `scenario` for the wheel `wheel` with its radiation `table` (computed
    /// for it on `bands`, checked here) and the rail section `rail_outline` \[m\].
    ///
    /// # Errors
    /// A table that does not belong to the wheel; invalid `[track]`, `[track.lateral]`,
    /// `[contact]` or `[radiation]` values named by their key; a rail outline that is not a
    /// simple polygon.
    pub fn new(
        scenario: &Scenario,
        wheel: ModalWheel,
        table: &WheelRadiationTable,
        rail_outline: &[[f64; 2]],
        bands: &[Band],
    ) -> Result<NoiseSetup> {
        let settings: RadiationSettings = scenario.radiation.settings()?;
        table.check_matches(&wheel, &settings, bands)?;
        let radiator = WheelRadiator::new(table)?;
        let track_spec = scenario
            .track
            .clone()
            .unwrap_or_else(crate::scenario::TrackSpec::table_1);
        let track = track_spec.coupled_track()?;
        let radius = scenario.wheel_radius_or_default();
        let hertz = scenario
            .contact
            .hertz_contact(radius)
            .map_err(|e| e.within("[contact]"))?;
        let [length, width] = settings.sleeper;
        Ok(NoiseSetup {
            rail_radiation: rail_radiation(rail_outline, &settings, bands)?,
            rail_perimeter: Section::new(rail_outline)?.perimeter(),
            sleeper_radiation: sleeper_radiation(&settings, bands),
            sleeper_area_per_length: 0.5 * length * width / track.vertical.sleeper_spacing,
            medium: settings.medium,
            bands: bands.to_vec(),
            geometry: scenario.contact.geometry(radius),
            hertz,
            filter: scenario.contact_filter.clone(),
            tolerance: scenario
                .noise
                .band_tolerance
                .unwrap_or(DEFAULT_BAND_TOLERANCE),
            contact_point: track_spec.contact_point(),
            track,
            radiator,
            wheel,
        })
    }

    /// The setup of `scenario` with nothing but the scenario: its `[modal_wheel]` solved
    /// (the preset without one), the wheel's radiation from `[radiation] radiation_file`, else
    /// the shipped preset table when it belongs to the wheel, else computed (seconds of
    /// boundary elements); the rail outline of `rail_outline_file`, else the UIC 60's. Files
    /// are read through `read_file`. The command-line tool does the same with progress bars.
    ///
    /// # Errors
    /// Those of [`NoiseSetup::new`], of the wheel's modes and radiation, and of the files.
    pub fn of_scenario(
        scenario: &Scenario,
        read_file: crate::scenario::ReadFile,
    ) -> Result<NoiseSetup> {
        let wheel = scenario
            .modal_wheel
            .modal_wheel(scenario.wheel_radius_or_default(), read_file, &mut |_| {})
            .map_err(|e| e.within("[modal_wheel]"))?;
        let settings = scenario.radiation.settings()?;
        let bands = crate::study::radiation_bands();
        let unreadable = |key: &str, name: &str, message: String| Error::Inconsistent {
            message: format!("[radiation] {key} = \"{name}\": {message}"),
        };
        let table = match &scenario.radiation.radiation_file {
            Some(name) => {
                let text = read_file(name).map_err(|m| unreadable("radiation_file", name, m))?;
                WheelRadiationTable::from_json(&text)?
            }
            None => match WheelRadiationTable::preset_for(&wheel, &settings, &bands) {
                Some(table) => table,
                None => {
                    let rows = crate::study::wheel_radiation(&wheel, &settings, &bands, &|| {})?;
                    WheelRadiationTable::new(&wheel, &settings, rows)
                }
            },
        };
        let outline = match &scenario.radiation.rail_outline_file {
            Some(name) => {
                let text = read_file(name).map_err(|m| unreadable("rail_outline_file", name, m))?;
                crate::radiation::outline_from_csv(&text)?
            }
            None => crate::radiation::uic60_outline(),
        };
        NoiseSetup::new(scenario, wheel, &table, &outline, &bands)
    }

    /// Vertical (linearised Hertz) and lateral (Mindlin) contact stiffness at a static load
    /// W \[N\] [N/m].
    ///
    /// # Errors
    /// A non-positive load.
    pub fn contact_stiffness(&self, load: f64) -> Result<[f64; 2]> {
        Ok([
            self.hertz.linearised_stiffness(load)?,
            lateral_contact_stiffness(&self.geometry, load)?,
        ])
    }

    /// The noise model at a static load W \[N\].
    ///
    /// # Errors
    /// A non-positive load.
    pub fn model(&self, load: f64) -> Result<NoiseModel<'_>> {
        Ok(NoiseModel {
            wheel: &self.wheel,
            wheel_radiation: &self.radiator,
            track: &self.track,
            contact_point: self.contact_point,
            contact_stiffness: self.contact_stiffness(load)?,
            rail_radiation: &self.rail_radiation,
            rail_perimeter: self.rail_perimeter,
            sleeper_radiation: &self.sleeper_radiation,
            sleeper_area_per_length: self.sleeper_area_per_length,
            medium: self.medium,
        })
    }

    /// Power, force and velocities per band at load W \[N\] for the roughness band mean squares
    /// `roughness` \[m²\] on [`NoiseSetup::bands`].
    ///
    /// # Errors
    /// As [`NoiseModel::band_responses`].
    pub fn responses(&self, load: f64, roughness: &[f64]) -> Result<Vec<BandResponse>> {
        self.model(load)?
            .band_responses(&self.bands, roughness, self.tolerance)
    }

    /// The rolling roughness per frequency band at speed V [m/s] and load W \[N\]: band mean
    /// squares before and after the contact filter \[m²\].
    ///
    /// # Errors
    /// A non-positive speed or load.
    pub fn rolling_input(
        &self,
        roughness: &RollingRoughness,
        speed: f64,
        load: f64,
    ) -> Result<(Vec<f64>, Vec<f64>)> {
        let patch = ContactPatch::new(self.filter.load(load), &self.geometry)?;
        let filter = self.filter.filter();
        let mut raw = vec![0.0; self.bands.len()];
        let mut filtered = vec![0.0; self.bands.len()];
        for spectrum in &roughness.spectra {
            let add = |sum: &mut [f64], squares: Vec<f64>| {
                sum.iter_mut().zip(squares).for_each(|(s, x)| *s += x);
            };
            add(
                &mut raw,
                spectrum.frequency_mean_squares(speed, &self.bands)?,
            );
            add(
                &mut filtered,
                spectrum
                    .filtered(filter, &patch)
                    .frequency_mean_squares(speed, &self.bands)?,
            );
        }
        Ok((raw, filtered))
    }
}
