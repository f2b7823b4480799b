//! `[cnossos]`: a CNOSSOS-EU vehicle and track beside the physical model (`railnoise noise`
//! writes its emission as `cnossos.csv`; `railnoise cnossos-flat` adds the scenario's flats to
//! it). The directive's tables in force; every key optional.

use serde::{Deserialize, Serialize};

use crate::cnossos::tables::{
    impact_roughness_single, rail_roughness_table, wheel_roughness_in_force, BridgeType,
    ContactFilterA3, TrackType, WheelType,
};
use crate::cnossos::{Bridge, Coefficients, Impact, Track, Vehicle};
use crate::error::{Error, Result};
use crate::roughness::{RailRoughness, WheelRoughness};
use crate::scenario::{Checker, RailRoughnessName, WheelRoughnessName};

const TABLE: &str = "[cnossos]";

/// The bridge of `[cnossos] bridge`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BridgeName {
    /// No bridge (the default).
    #[default]
    None,
    /// Table G-7's "+10 dB(A)" bridge (concrete or masonry).
    #[serde(rename = "plus-10-dba")]
    Plus10DbA,
    /// Table G-7's "+15 dB(A)" bridge (steel, ballasted).
    #[serde(rename = "plus-15-dba")]
    Plus15DbA,
}

/// The `[cnossos]` table.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CnossosSpec {
    /// Axles per vehicle N_a; default 4.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axles: Option<u32>,
    /// Wheel diameter of the vehicle transfer L_H,VEH \[mm\]: 920 (default), 840, 680 or 1200.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_diameter_mm: Option<f64>,
    /// Wheel roughness (Table G-1): `"cast-iron-tread"` (default), `"composite"`,
    /// `"disc-brake"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_roughness: Option<WheelRoughnessName>,
    /// Contact filter A3 column (Table G-2): `"25kN-920mm"`, `"50kN-920mm"` (default),
    /// `"100kN-920mm"`, `"50kN-680mm"`, `"50kN-360mm"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_filter: Option<String>,
    /// Track transfer L_H,TR (Table G-3): `"monoblock-medium-pad"` (default), `"monoblock-soft-pad"`,
    /// `"monoblock-stiff-pad"`, `"biblock-…-pad"`, `"wooden-sleepers"`, `"direct-fastening-bridge"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub track_transfer: Option<TrackType>,
    /// Rail roughness (Table G-1): `"en-iso-3095"` (default), `"average-network"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_roughness: Option<RailRoughnessName>,
    /// Joints, switches and crossings per metre n_l [1/m]; default 0 (welded rail).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint_density_per_m: Option<f64>,
    /// A bridge (Table G-7): `"none"` (default), `"plus-10-dba"`, `"plus-15-dba"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bridge: Option<BridgeName>,
    /// Flats per vehicle for `railnoise cnossos-flat` (each on its own wheel); default 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flats_per_vehicle: Option<f64>,
}

impl CnossosSpec {
    /// Checks every value against its range.
    ///
    /// # Errors
    /// A value outside its domain, or implausible unless allowed.
    pub fn check(&self, checker: &mut Checker) -> Result<()> {
        checker.optional(TABLE, "joint_density_per_m", self.joint_density_per_m)?;
        checker.optional(TABLE, "flats_per_vehicle", self.flats_per_vehicle)?;
        checker.optional(TABLE, "axles", self.axles.map(f64::from))
    }

    /// The CNOSSOS-EU vehicle.
    ///
    /// # Errors
    /// [`Error::Inconsistent`] for a wheel diameter or contact filter the tables do not have, or
    /// a wheel roughness of `"none"`.
    pub fn vehicle(&self) -> Result<Vehicle> {
        let wheel = match self.wheel_roughness.unwrap_or_default() {
            WheelRoughnessName::CastIronTread => WheelRoughness::CastIronTread,
            WheelRoughnessName::Composite => WheelRoughness::Composite,
            WheelRoughnessName::DiscBrake => WheelRoughness::DiscBrake,
            WheelRoughnessName::None => {
                return Err(bad(
                    "wheel_roughness",
                    "\"none\"",
                    "a Table G-1 wheel: \"cast-iron-tread\", \"composite\" or \"disc-brake\"",
                ))
            }
        };
        let diameter = self.wheel_diameter_mm.unwrap_or(920.0);
        let columns = [
            (920.0, WheelType::Diameter920),
            (840.0, WheelType::Diameter840),
            (680.0, WheelType::Diameter680),
            (1200.0, WheelType::Diameter1200),
        ];
        let Some(&(_, transfer)) = columns.iter().find(|(d, _)| *d == diameter) else {
            return Err(bad(
                "wheel_diameter_mm",
                &diameter.to_string(),
                "920, 840, 680 or 1200 (the columns of Table G-3)",
            ));
        };
        let filter_name = self.contact_filter.as_deref().unwrap_or("50kN-920mm");
        let filter = match filter_name {
            "25kN-920mm" => ContactFilterA3::Load25kNWheel920mm,
            "50kN-920mm" => ContactFilterA3::Load50kNWheel920mm,
            "100kN-920mm" => ContactFilterA3::Load100kNWheel920mm,
            "50kN-680mm" => ContactFilterA3::Load50kNWheel680mm,
            "50kN-360mm" => ContactFilterA3::Load50kNWheel360mm,
            other => return Err(bad("contact_filter", &format!("\"{other}\""), "\"25kN-920mm\", \"50kN-920mm\", \"100kN-920mm\", \"50kN-680mm\" or \"50kN-360mm\" (the columns of Table G-2)")),
        };
        Ok(Vehicle {
            axles: self.axles.unwrap_or(4),
            wheel_roughness: wheel_roughness_in_force(wheel),
            contact_filter: filter.table(),
            wheel_transfer: transfer.transfer(),
            superstructure_transfer: None,
            traction: None,
            aerodynamic: None,
            tram: false,
        })
    }

    /// The CNOSSOS-EU track.
    ///
    /// # Errors
    /// [`Error::Inconsistent`] for a rail roughness of `"none"` or the 2015 average network
    /// (not in the text in force).
    pub fn track(&self) -> Result<Track> {
        let rail = match self.rail_roughness.unwrap_or_default() {
            RailRoughnessName::EnIso3095 => RailRoughness::EnIso3095,
            RailRoughnessName::AverageNetwork => RailRoughness::AverageNetwork,
            other => {
                return Err(bad(
                    "rail_roughness",
                    &format!("{other:?}"),
                    "a Table G-1 rail in force: \"en-iso-3095\" or \"average-network\"",
                ))
            }
        };
        let joints = self.joint_density_per_m.unwrap_or(0.0);
        Ok(Track {
            rail_roughness: rail_roughness_table(rail),
            track_transfer: self
                .track_transfer
                .unwrap_or(TrackType::MonoblockMediumPad)
                .transfer(),
            impact: (joints > 0.0).then(|| Impact {
                roughness: impact_roughness_single(),
                joint_density: joints,
            }),
            bridge: match self.bridge.unwrap_or_default() {
                BridgeName::None => Bridge::None,
                BridgeName::Plus10DbA => Bridge::Transfer(BridgeType::Plus10dBA.transfer()),
                BridgeName::Plus15DbA => Bridge::Transfer(BridgeType::Plus15dBA.transfer()),
            },
            squeal_db: 0.0,
        })
    }

    /// The text in force: the scenario's CNOSSOS is for noise maps made today.
    pub fn coefficients(&self) -> Coefficients {
        Coefficients::InForce
    }

    /// Flats per vehicle (default 1).
    pub fn flats(&self) -> f64 {
        self.flats_per_vehicle.unwrap_or(1.0)
    }
}

fn bad(key: &str, value: &str, allowed: &str) -> Error {
    Error::Inconsistent {
        message: format!("{TABLE} {key} = {value}: must be {allowed}"),
    }
}
