//! Radiation efficiencies of the track's radiators per one-third-octave band: the rail's
//! rigid-body motions (free field and above the ground) and the sleeper (issue 10's tables).

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::radiation::{
    rectangular_piston_efficiency, Medium, PlaneOptions, PlaneRadiator, Section,
};
use crate::spectrum::{bands_between, Band};

/// How the radiation of the track is computed: the scenario's `[radiation]` in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct RadiationSettings {
    /// The air.
    pub medium: Medium,
    /// Boundary elements per acoustic wavelength (at least).
    pub elements_per_wavelength: f64,
    /// Gap from the rail foot down to a rigid ground plane [m] (the `_ground` columns).
    pub ground_distance: f64,
    /// Sleeper length and width [m], radiating as one baffled rigid piston.
    pub sleeper: [f64; 2],
}

/// One band of `rail_radiation.csv`: σ of the rail's rigid-body motions, referred to the
/// perimeter and the rigid-body mean-square velocity (`docs/radiation.md`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RailRadiationRow {
    /// Nominal band frequency [Hz]; σ is computed at its exact centre.
    pub band_hz: f64,
    /// Vertical motion, free field.
    pub vertical_free_field: f64,
    /// Lateral motion, free field.
    pub lateral_free_field: f64,
    /// Vertical motion above the rigid ground.
    pub vertical_ground: f64,
    /// Lateral motion above the rigid ground.
    pub lateral_ground: f64,
}

/// One band of `sleeper_radiation.csv`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SleeperRadiationRow {
    /// Nominal band frequency [Hz].
    pub band_hz: f64,
    /// σ of the sleeper as a baffled rigid piston, referred to its area (one face).
    pub sigma: f64,
}

/// The bands of the radiation tables: 50 Hz to 10 kHz, the range of section 6.
pub fn radiation_bands() -> Vec<Band> {
    bands_between(50.0, 10_000.0)
}

/// σ of the rail section `outline` [m] (y lateral, z up) in each band, free field and with a
/// rigid ground `settings.ground_distance` below its lowest point; the bands in parallel.
///
/// # Errors
/// An outline that is not a simple polygon; invalid settings; a boundary-element solve that
/// fails.
pub fn rail_radiation(
    outline: &[[f64; 2]],
    settings: &RadiationSettings,
    bands: &[Band],
) -> Result<Vec<RailRadiationRow>> {
    settings.medium.validate()?;
    let section = Section::new(outline)?;
    let free = PlaneOptions {
        elements_per_wavelength: settings.elements_per_wavelength,
        ..PlaneOptions::default()
    };
    let ground = PlaneOptions {
        ground: Some(section.lowest() - settings.ground_distance),
        ..free.clone()
    };
    let sigmas = |frequency: f64, options: &PlaneOptions| -> Result<[f64; 2]> {
        let radiator = PlaneRadiator::new(&section, frequency, &settings.medium, options)?;
        Ok([
            radiator.rigid_body_efficiency([0.0, 1.0])?,
            radiator.rigid_body_efficiency([1.0, 0.0])?,
        ])
    };
    super::map_in_order(bands, |band| {
        let [vertical_free_field, lateral_free_field] = sigmas(band.centre, &free)?;
        let [vertical_ground, lateral_ground] = sigmas(band.centre, &ground)?;
        Ok(RailRadiationRow {
            band_hz: band.nominal,
            vertical_free_field,
            lateral_free_field,
            vertical_ground,
            lateral_ground,
        })
    })
}

/// σ of the sleeper in each band, at the band's exact centre.
pub fn sleeper_radiation(settings: &RadiationSettings, bands: &[Band]) -> Vec<SleeperRadiationRow> {
    let [length, width] = settings.sleeper;
    bands
        .iter()
        .map(|band| SleeperRadiationRow {
            band_hz: band.nominal,
            sigma: rectangular_piston_efficiency(
                length,
                width,
                settings.medium.wavenumber(band.centre),
            ),
        })
        .collect()
}
