//! `[wheel]`: the wheel's radius and its dynamic model.

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::scenario::{keyed, Checker};
use crate::units::{GN_PER_M, KNS_PER_M};
use crate::wheel::LumpedWheel;

/// The table name in messages.
const TABLE: &str = "[wheel]";

/// The named wheel models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum WheelModelName {
    /// The two-mass wheel of Fig. 7.
    TwoMass,
    /// The three-mass simplified modal wheel of Fig. 15.
    ThreeMass,
    /// A user chain given by `masses_kg`, `stiffnesses_gn_per_m` and `dampings_kns_per_m`.
    Chain,
}

/// The `[wheel]` table, by `model`; each model takes exactly its own keys.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "kebab-case", deny_unknown_fields)]
pub enum WheelSpec {
    /// The two-mass wheel of Fig. 7.
    TwoMass {
        /// Wheel (rolling) radius \[m\]. The paper's UIC 920 mm wheel has 0.46 m.
        radius_m: f64,
    },
    /// The three-mass simplified modal wheel of Fig. 15.
    ThreeMass {
        /// Wheel (rolling) radius \[m\].
        radius_m: f64,
    },
    /// A user chain of masses, springs and dampers.
    Chain {
        /// Wheel (rolling) radius \[m\].
        radius_m: f64,
        /// Chain masses from the top to the contact \[kg\].
        masses_kg: Vec<f64>,
        /// Spring stiffness between consecutive masses [GN/m].
        stiffnesses_gn_per_m: Vec<f64>,
        /// Damper rate between consecutive masses [kN·s/m].
        dampings_kns_per_m: Vec<f64>,
    },
}

impl WheelSpec {
    /// Which model.
    pub fn model(&self) -> WheelModelName {
        match self {
            WheelSpec::TwoMass { .. } => WheelModelName::TwoMass,
            WheelSpec::ThreeMass { .. } => WheelModelName::ThreeMass,
            WheelSpec::Chain { .. } => WheelModelName::Chain,
        }
    }

    /// The wheel radius as written \[m\].
    pub fn radius_m(&self) -> f64 {
        match self {
            WheelSpec::TwoMass { radius_m }
            | WheelSpec::ThreeMass { radius_m }
            | WheelSpec::Chain { radius_m, .. } => *radius_m,
        }
    }

    /// Checks every key against its range.
    ///
    /// # Errors
    /// The first value outside its domain or, unless allowed, its plausible range.
    pub fn check(&self, checker: &mut Checker) -> Result<()> {
        checker.check(TABLE, "radius_m", None, self.radius_m())?;
        if let WheelSpec::Chain {
            masses_kg,
            stiffnesses_gn_per_m,
            dampings_kns_per_m,
            ..
        } = self
        {
            checker.list(TABLE, "masses_kg", masses_kg)?;
            checker.list(TABLE, "stiffnesses_gn_per_m", stiffnesses_gn_per_m)?;
            checker.list(TABLE, "dampings_kns_per_m", dampings_kns_per_m)?;
        }
        Ok(())
    }

    /// The lumped wheel this table describes.
    ///
    /// # Errors
    /// An invalid chain (lists of the wrong lengths, non-positive values), naming the table
    /// and the key.
    pub fn lumped_wheel(&self) -> Result<LumpedWheel> {
        match self {
            WheelSpec::TwoMass { .. } => Ok(LumpedWheel::two_mass()),
            WheelSpec::ThreeMass { .. } => Ok(LumpedWheel::three_mass()),
            WheelSpec::Chain {
                masses_kg,
                stiffnesses_gn_per_m,
                dampings_kns_per_m,
                ..
            } => {
                let scaled = |list: &[f64], unit: f64| list.iter().map(|v| v * unit).collect();
                LumpedWheel::new(
                    masses_kg.clone(),
                    scaled(stiffnesses_gn_per_m, GN_PER_M),
                    scaled(dampings_kns_per_m, KNS_PER_M),
                )
                .map_err(|e| keyed(TABLE, e).within(TABLE))
            }
        }
    }
}
