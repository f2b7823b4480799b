//! Radiation efficiencies of the track's radiators per one-third-octave band: the rail's
//! rigid-body motions (free field and above the ground) and the sleeper (issue 10's tables).

use crate::error::Result;
use crate::radiation::{
    rectangular_piston_efficiency, PlaneOptions, PlaneRadiator, RadiationSettings,
    RailRadiationRow, Section, SleeperRadiationRow,
};
use crate::spectrum::{bands_between, Band};

/// The bands of the radiation tables: 50 Hz to 10 kHz, the range of section 6.
pub fn radiation_bands() -> Vec<Band> {
    bands_between(50.0, 10_000.0)
}

/// σ of the rail section `outline` \[m\] (y lateral, z up) in each band, free field and with a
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
