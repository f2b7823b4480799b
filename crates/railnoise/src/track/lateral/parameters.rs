//! The lateral and torsional constants of the rail and its support: the UIC 60 section
//! constants and the foundation's lateral and rotational stiffnesses.

use serde::{Deserialize, Serialize};

use super::super::TrackParameters;
use crate::error::Result;
use crate::units::{require_finite, require_non_negative, require_positive, Unit};

/// UIC 60 second moment of area about the vertical axis (lateral bending) I_z \[m⁴\]:
/// `crates/railnoise/data/uic60_rail_section_properties.csv` (source: the rolland rail
/// database, `rolland/database/rail/db_rail.py`, instance UIC60); the shipped outline gives
/// 511.96e-8.
pub const UIC60_LATERAL_SECOND_MOMENT: f64 = 512.30e-8;

/// UIC 60 Timoshenko shear coefficient for lateral bending κ_l [-]: the same CSV (second of
/// its "vertical, lateral" pair 0.4; 0.54).
pub const UIC60_LATERAL_SHEAR_COEFFICIENT: f64 = 0.54;

/// UIC 60 St Venant torsion constant J (I_t) \[m⁴\]: the same CSV.
pub const UIC60_TORSION_CONSTANT: f64 = 209.20e-8;

/// UIC 60 polar moment of area about the centroid I_p = I_y + I_z \[m⁴\]: the same CSV.
pub const UIC60_POLAR_MOMENT: f64 = 3550.60e-8;

/// UIC 60 height of the centroid above the shear centre d \[m\]. Derived from the shipped outline
/// (`crates/railnoise/data/uic60_rail_outline.csv`): centroid 80.9 mm above the foot; shear
/// centre by the flange approximation for lateral shear (each horizontal strip carries shear in
/// proportion to its share of I_z, so z_sc = ∫ z dI_z / I_z), 40.9 mm above the foot.
pub const UIC60_CENTROID_ABOVE_SHEAR_CENTRE: f64 = 0.0400;

/// UIC 60 height of the top of the head above the shear centre \[m\]: head top 172 mm above the
/// foot in the shipped outline, less the shear centre height of
/// [`UIC60_CENTROID_ABOVE_SHEAR_CENTRE`]; the default contact height h.
pub const UIC60_HEAD_ABOVE_SHEAR_CENTRE: f64 = 0.1311;

/// UIC 60 foot width \[m\]: the shipped outline (0.150 m wide at 7 mm above the foot).
pub const UIC60_FOOT_WIDTH: f64 = 0.150;

/// Lateral and torsional parameters of one rail per unit length, SI units; the vertical ones
/// (material, area, sleeper mass, beam theory, foundation layers) are those of the
/// [`TrackParameters`] beside them in [`CoupledTrack`](crate::track::lateral::CoupledTrack).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LateralParameters {
    /// Second moment of area about the vertical axis I_z \[m⁴\]. [`UIC60_LATERAL_SECOND_MOMENT`].
    pub rail_lateral_second_moment_of_area: f64,
    /// Timoshenko shear coefficient for lateral bending κ_l [-].
    /// [`UIC60_LATERAL_SHEAR_COEFFICIENT`].
    pub rail_lateral_shear_coefficient: f64,
    /// St Venant torsion constant J \[m⁴\]. [`UIC60_TORSION_CONSTANT`].
    pub rail_torsion_constant: f64,
    /// Polar moment of area about the centroid I_p \[m⁴\]. [`UIC60_POLAR_MOMENT`].
    pub rail_polar_moment_of_area: f64,
    /// Height of the centroid above the shear centre d \[m\]; adds A d² to the polar moment
    /// about the shear centre. [`UIC60_CENTROID_ABOVE_SHEAR_CENTRE`].
    pub centroid_above_shear_centre: f64,
    /// Lateral pad stiffness per unit length of rail [N/m²]. Assumed: 100 MN/m² (60 MN/m a
    /// pad at 0.6 m), about 1/6 of the vertical pad of Table 1, within the 1/5–1/10 range
    /// usually quoted for lateral/vertical pad stiffness; no citable value was at hand.
    pub lateral_pad_stiffness: f64,
    /// Lateral pad loss factor [-]. Assumed equal to the vertical pad's (Table 1: 0.25).
    pub lateral_pad_loss_factor: f64,
    /// Lateral ballast stiffness per unit length of rail [N/m²]. Assumed: 40 MN/m², about half
    /// the vertical ballast stiffness of Table 1; no citable value was at hand.
    pub lateral_ballast_stiffness: f64,
    /// Lateral ballast loss factor [-]. Assumed equal to the vertical one (Table 1: 1.0).
    pub lateral_ballast_loss_factor: f64,
    /// Rotational pad stiffness per unit length k_θ [N·m/rad per m = N]. Derived: the vertical
    /// pad of Table 1 spread uniformly over the foot width b gives k_θ = k_p b²/12
    /// (583 MN/m² × 0.150² m²/12 = 1.09 MN).
    pub rotational_pad_stiffness: f64,
    /// Rotational pad loss factor [-]: that of the vertical pad, whose stiffness it is.
    pub rotational_pad_loss_factor: f64,
}

impl LateralParameters {
    /// UIC 60 section constants with the lateral foundation described on each field, for the
    /// pads of `vertical` (its pad stiffness sets the rotational one).
    pub fn uic60(vertical: &TrackParameters) -> Self {
        LateralParameters {
            rail_lateral_second_moment_of_area: UIC60_LATERAL_SECOND_MOMENT,
            rail_lateral_shear_coefficient: UIC60_LATERAL_SHEAR_COEFFICIENT,
            rail_torsion_constant: UIC60_TORSION_CONSTANT,
            rail_polar_moment_of_area: UIC60_POLAR_MOMENT,
            centroid_above_shear_centre: UIC60_CENTROID_ABOVE_SHEAR_CENTRE,
            lateral_pad_stiffness: 100e6,
            lateral_pad_loss_factor: vertical.pad_loss_factor,
            lateral_ballast_stiffness: 40e6,
            lateral_ballast_loss_factor: vertical.ballast_loss_factor,
            rotational_pad_stiffness: vertical.pad_stiffness * UIC60_FOOT_WIDTH.powi(2) / 12.0,
            rotational_pad_loss_factor: vertical.pad_loss_factor,
        }
    }

    /// Checks every parameter: section constants and stiffnesses finite and > 0, loss factors
    /// finite and >= 0, the centroid offset finite.
    ///
    /// # Errors
    /// [`crate::Error::OutOfRange`] naming the first offending field.
    pub fn validate(&self) -> Result<()> {
        let positive = [
            (
                "rail_lateral_second_moment_of_area",
                self.rail_lateral_second_moment_of_area,
                Unit::M4,
            ),
            (
                "rail_lateral_shear_coefficient",
                self.rail_lateral_shear_coefficient,
                Unit::NONE,
            ),
            (
                "rail_torsion_constant",
                self.rail_torsion_constant,
                Unit::M4,
            ),
            (
                "rail_polar_moment_of_area",
                self.rail_polar_moment_of_area,
                Unit::M4,
            ),
            (
                "lateral_pad_stiffness",
                self.lateral_pad_stiffness,
                Unit::N_PER_M2,
            ),
            (
                "lateral_ballast_stiffness",
                self.lateral_ballast_stiffness,
                Unit::N_PER_M2,
            ),
            (
                "rotational_pad_stiffness",
                self.rotational_pad_stiffness,
                Unit::N,
            ),
        ];
        for (field, value, unit) in positive {
            require_positive(field, value, unit)?;
        }
        let loss_factors = [
            ("lateral_pad_loss_factor", self.lateral_pad_loss_factor),
            (
                "lateral_ballast_loss_factor",
                self.lateral_ballast_loss_factor,
            ),
            (
                "rotational_pad_loss_factor",
                self.rotational_pad_loss_factor,
            ),
        ];
        for (field, value) in loss_factors {
            require_non_negative(field, value, Unit::NONE)?;
        }
        require_finite(
            "centroid_above_shear_centre",
            self.centroid_above_shear_centre,
            Unit::M,
        )
    }
}
