//! `[radiation]`: the air and the radiators of the track, for `railnoise radiation` and the
//! noise stage.

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::radiation::Medium;
use crate::scenario::{keyed, Checker};
use crate::study::RadiationSettings;

const TABLE: &str = "[radiation]";

/// Default boundary elements per acoustic wavelength: the rule of thumb of collocation BEM
/// with constant elements; the UIC 60's σ changes by less than 0.8 % at 20 (docs/radiation.md).
pub const DEFAULT_ELEMENTS_PER_WAVELENGTH: f64 = 10.0;

/// Default gap from the rail foot to the rigid ground \[m\]. Assumed: a 10 mm rail pad, the
/// sleeper top below it being the nearest rigid surface.
pub const DEFAULT_GROUND_DISTANCE_M: f64 = 0.01;

/// Default sleeper length × width \[m\]. Assumed: a monobloc concrete sleeper (the paper's track,
/// section 3.2, gives only its mass), 2.5 m × 0.25 m; each rail is given half of it.
pub const DEFAULT_SLEEPER_M: [f64; 2] = [2.5, 0.25];

/// The `[radiation]` table; every key is optional.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RadiationSpec {
    /// Air density ρ₀ [kg/m³]; default 1.21 (air at 20 °C).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub air_density_kg_per_m3: Option<f64>,
    /// Speed of sound c₀ [m/s]; default 343.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sound_speed_m_per_s: Option<f64>,
    /// Boundary elements per acoustic wavelength; default 10.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub elements_per_wavelength: Option<f64>,
    /// Gap from the rail foot down to the rigid ground \[m\]; default 0.01 (assumed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ground_distance_m: Option<f64>,
    /// Sleeper length \[m\]; default 2.5 (assumed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sleeper_length_m: Option<f64>,
    /// Sleeper width \[m\]; default 0.25 (assumed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sleeper_width_m: Option<f64>,
    /// A rail outline CSV (`y_m,z_m` or `y_mm,z_mm`, z up), relative to the scenario file;
    /// default the UIC 60 section.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_outline_file: Option<String>,
    /// The wheel's modal radiation computed before (`radiation.json`, written by
    /// `railnoise radiation`), relative to the scenario file; default computed afresh.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radiation_file: Option<String>,
}

impl RadiationSpec {
    /// Checks every value against its range.
    ///
    /// # Errors
    /// A value outside its domain, or implausible unless allowed.
    pub fn check(&self, checker: &mut Checker) -> Result<()> {
        let keys = [
            ("air_density_kg_per_m3", self.air_density_kg_per_m3),
            ("sound_speed_m_per_s", self.sound_speed_m_per_s),
            ("elements_per_wavelength", self.elements_per_wavelength),
            ("ground_distance_m", self.ground_distance_m),
            ("sleeper_length_m", self.sleeper_length_m),
            ("sleeper_width_m", self.sleeper_width_m),
        ];
        keys.iter()
            .try_for_each(|(key, value)| checker.optional(TABLE, key, *value))
    }

    /// The settings in SI, with their defaults.
    ///
    /// # Errors
    /// An air with a non-positive property, named by its key.
    pub fn settings(&self) -> Result<RadiationSettings> {
        let air = Medium::air();
        let medium = Medium {
            density: self.air_density_kg_per_m3.unwrap_or(air.density),
            sound_speed: self.sound_speed_m_per_s.unwrap_or(air.sound_speed),
        };
        medium
            .validate()
            .map_err(|e| keyed(TABLE, e).within(TABLE))?;
        Ok(RadiationSettings {
            medium,
            elements_per_wavelength: self
                .elements_per_wavelength
                .unwrap_or(DEFAULT_ELEMENTS_PER_WAVELENGTH),
            ground_distance: self.ground_distance_m.unwrap_or(DEFAULT_GROUND_DISTANCE_M),
            sleeper: [
                self.sleeper_length_m.unwrap_or(DEFAULT_SLEEPER_M[0]),
                self.sleeper_width_m.unwrap_or(DEFAULT_SLEEPER_M[1]),
            ],
        })
    }
}
