//! `[track.lateral]`: the rail's lateral bending and torsion on their foundation, and where the
//! contact sits on the head, for the noise stage's 2 × 2 interaction (section 6.2). The paper
//! gives none of these; every default is the UIC 60's or labelled assumed
//! ([`LateralParameters::uic60`]).

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::scenario::{keyed, Checker, TrackSpec};
use crate::track::{
    ContactPoint, CoupledTrack, LateralParameters, TrackParameters, UIC60_HEAD_ABOVE_SHEAR_CENTRE,
};
use crate::units::{CM4, MM};

/// The table name in messages and in the range table.
const TABLE: &str = "[track.lateral]";

/// Default lateral offset of the contact from the rail's centre line, towards the field side
/// \[mm\]. Assumed: 10 mm, the middle of the 0–20 mm that the `sensitivity` output spans (the
/// paper gives no contact position).
pub const DEFAULT_CONTACT_OFFSET_MM: f64 = 10.0;

/// The `[track.lateral]` table; every key is optional.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LateralTrackSpec {
    /// Lateral offset e of the contact from the rail's centre line, positive towards the field
    /// side \[mm\]; default 10 (assumed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_offset_mm: Option<f64>,
    /// Height h of the contact above the rail's shear centre \[mm\]; default 131.1 (UIC 60 head
    /// top).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_height_mm: Option<f64>,
    /// Lateral pad stiffness per unit length of rail [MN/m²]; default 100 (assumed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lateral_pad_stiffness_mn_per_m2: Option<f64>,
    /// Lateral pad loss factor; default the vertical pad's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lateral_pad_loss_factor: Option<f64>,
    /// Lateral ballast stiffness per unit length of rail [MN/m²]; default 40 (assumed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lateral_ballast_stiffness_mn_per_m2: Option<f64>,
    /// Lateral ballast loss factor; default the vertical ballast's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lateral_ballast_loss_factor: Option<f64>,
    /// Rotational pad stiffness per unit length of rail [kN·m/rad per m = kN]; default
    /// k_p b²/12 from the vertical pad over the 150 mm foot.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotational_pad_stiffness_kn: Option<f64>,
    /// Second moment of area for lateral bending I_z \[cm⁴\]; default 512.3 (UIC 60).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_lateral_second_moment_cm4: Option<f64>,
    /// Timoshenko shear coefficient for lateral bending; default 0.54 (UIC 60).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_lateral_shear_coefficient: Option<f64>,
    /// St Venant torsion constant J \[cm⁴\]; default 209.2 (UIC 60).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_torsion_constant_cm4: Option<f64>,
    /// Polar moment of area about the centroid \[cm⁴\]; default 3550.6 (UIC 60).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_polar_moment_cm4: Option<f64>,
    /// Height of the centroid above the shear centre \[mm\]; default 40 (UIC 60).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub centroid_above_shear_centre_mm: Option<f64>,
}

impl LateralTrackSpec {
    /// Checks every value against its range.
    ///
    /// # Errors
    /// A value outside its domain, or implausible unless allowed.
    pub fn check(&self, checker: &mut Checker) -> Result<()> {
        let keys = [
            ("contact_offset_mm", self.contact_offset_mm),
            ("contact_height_mm", self.contact_height_mm),
            (
                "lateral_pad_stiffness_mn_per_m2",
                self.lateral_pad_stiffness_mn_per_m2,
            ),
            ("lateral_pad_loss_factor", self.lateral_pad_loss_factor),
            (
                "lateral_ballast_stiffness_mn_per_m2",
                self.lateral_ballast_stiffness_mn_per_m2,
            ),
            (
                "lateral_ballast_loss_factor",
                self.lateral_ballast_loss_factor,
            ),
            (
                "rotational_pad_stiffness_kn",
                self.rotational_pad_stiffness_kn,
            ),
            (
                "rail_lateral_second_moment_cm4",
                self.rail_lateral_second_moment_cm4,
            ),
            (
                "rail_lateral_shear_coefficient",
                self.rail_lateral_shear_coefficient,
            ),
            ("rail_torsion_constant_cm4", self.rail_torsion_constant_cm4),
            ("rail_polar_moment_cm4", self.rail_polar_moment_cm4),
            (
                "centroid_above_shear_centre_mm",
                self.centroid_above_shear_centre_mm,
            ),
        ];
        keys.iter()
            .try_for_each(|(key, value)| checker.optional(TABLE, key, *value))
    }

    /// The lateral parameters in SI beside the vertical track `vertical`, defaults from
    /// [`LateralParameters::uic60`].
    ///
    /// # Errors
    /// An invalid value, named by its key.
    pub fn parameters(&self, vertical: &TrackParameters) -> Result<LateralParameters> {
        let base = LateralParameters::uic60(vertical);
        let or =
            |value: Option<f64>, scale: f64, default: f64| value.map_or(default, |v| v * scale);
        let parameters = LateralParameters {
            rail_lateral_second_moment_of_area: or(
                self.rail_lateral_second_moment_cm4,
                CM4,
                base.rail_lateral_second_moment_of_area,
            ),
            rail_lateral_shear_coefficient: or(
                self.rail_lateral_shear_coefficient,
                1.0,
                base.rail_lateral_shear_coefficient,
            ),
            rail_torsion_constant: or(
                self.rail_torsion_constant_cm4,
                CM4,
                base.rail_torsion_constant,
            ),
            rail_polar_moment_of_area: or(
                self.rail_polar_moment_cm4,
                CM4,
                base.rail_polar_moment_of_area,
            ),
            centroid_above_shear_centre: or(
                self.centroid_above_shear_centre_mm,
                MM,
                base.centroid_above_shear_centre,
            ),
            lateral_pad_stiffness: or(
                self.lateral_pad_stiffness_mn_per_m2,
                1e6,
                base.lateral_pad_stiffness,
            ),
            lateral_pad_loss_factor: or(
                self.lateral_pad_loss_factor,
                1.0,
                base.lateral_pad_loss_factor,
            ),
            lateral_ballast_stiffness: or(
                self.lateral_ballast_stiffness_mn_per_m2,
                1e6,
                base.lateral_ballast_stiffness,
            ),
            lateral_ballast_loss_factor: or(
                self.lateral_ballast_loss_factor,
                1.0,
                base.lateral_ballast_loss_factor,
            ),
            rotational_pad_stiffness: or(
                self.rotational_pad_stiffness_kn,
                1e3,
                base.rotational_pad_stiffness,
            ),
            rotational_pad_loss_factor: base.rotational_pad_loss_factor,
        };
        parameters.validate().map_err(|e| keyed(TABLE, e))?;
        Ok(parameters)
    }

    /// Where the contact sits on the head.
    pub fn contact_point(&self) -> ContactPoint {
        ContactPoint {
            lateral_offset: self.contact_offset_mm.unwrap_or(DEFAULT_CONTACT_OFFSET_MM) * MM,
            height_above_shear_centre: self
                .contact_height_mm
                .map_or(UIC60_HEAD_ABOVE_SHEAR_CENTRE, |h| h * MM),
        }
    }
}

impl TrackSpec {
    /// The `[track.lateral]` table, if any.
    pub fn lateral(&self) -> Option<&LateralTrackSpec> {
        match self {
            TrackSpec::WuThompson2002 { lateral } | TrackSpec::Rational { lateral, .. } => {
                lateral.as_ref()
            }
            TrackSpec::Table1(t) => t.lateral.as_ref(),
            TrackSpec::Continuous(t) => t.lateral.as_ref(),
        }
    }

    /// The track in three directions for the noise stage: this table's physical track, or
    /// Table 1's for the rational models (a receptance alone has no waves to radiate), with
    /// `[track.lateral]` beside it.
    ///
    /// # Errors
    /// Invalid values, named by their key, with the table.
    pub fn coupled_track(&self) -> Result<CoupledTrack> {
        let vertical = match self {
            TrackSpec::WuThompson2002 { .. } | TrackSpec::Rational { .. } => {
                TrackParameters::table_1()
            }
            TrackSpec::Table1(t) => t.physical(),
            TrackSpec::Continuous(t) => t.physical(),
        };
        vertical
            .validate()
            .map_err(|e| keyed(TABLE, e).within(TABLE))?;
        let lateral = self
            .lateral()
            .cloned()
            .unwrap_or_default()
            .parameters(&vertical)
            .map_err(|e| e.within("[track.lateral]"))?;
        Ok(CoupledTrack { vertical, lateral })
    }

    /// Where the contact sits on the rail head (`[track.lateral]`).
    pub fn contact_point(&self) -> ContactPoint {
        self.lateral().cloned().unwrap_or_default().contact_point()
    }
}
