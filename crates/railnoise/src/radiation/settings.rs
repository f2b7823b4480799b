//! The settings of the radiation of a track and its wheel, and the rows of the track's
//! radiation tables per band.

use serde::{Deserialize, Serialize};

use super::{AxisymmetricOptions, Medium};

/// How the radiation of the track is computed: the scenario's `[radiation]` in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct RadiationSettings {
    /// The air.
    pub medium: Medium,
    /// Boundary elements per acoustic wavelength (at least).
    pub elements_per_wavelength: f64,
    /// Gap from the rail foot down to a rigid ground plane \[m\] (the `_ground` columns).
    pub ground_distance: f64,
    /// Sleeper length and width \[m\], radiating as one baffled rigid piston.
    pub sleeper: [f64; 2],
}

/// One band of `rail_radiation.csv`: σ of the rail's rigid-body motions, referred to the
/// perimeter and the rigid-body mean-square velocity (`docs/radiation.md`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RailRadiationRow {
    /// Nominal band frequency \[Hz\]; σ is computed at its exact centre.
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
    /// Nominal band frequency \[Hz\].
    pub band_hz: f64,
    /// σ of the sleeper as a baffled rigid piston, referred to its area (one face).
    pub sigma: f64,
}

impl RadiationSettings {
    /// The boundary-element options of the wheel: its elements per wavelength, and at low
    /// frequency 16 per wavelength's worth on the meridian (160 at the default 10, elements of
    /// 8 mm on the preset's 1.28 m, up to its 4.3 kHz band). The low-frequency radiation of a
    /// high order is a small residue of its motion: with 80 elements the n = 4 axial mode's σ
    /// changed by 2–9 % from 100 to 630 Hz on halving the elements, with 160 by under 0.7 %
    /// (docs/radiation.md).
    pub fn wheel_boundary_elements(&self) -> AxisymmetricOptions {
        AxisymmetricOptions {
            elements_per_wavelength: self.elements_per_wavelength,
            min_elements: (16.0 * self.elements_per_wavelength).ceil() as usize,
            ..AxisymmetricOptions::default()
        }
    }
}
