//! `[contact]`: the Hertz constant, given or from the contact geometry.

use serde::{Deserialize, Serialize};

use crate::contact::{ContactGeometry, HertzContact, HertzMethod};
use crate::error::{Error, Result};
use crate::scenario::{keyed, Checker};
use crate::units::{GN_PER_M1_5, GPA};

/// The table name in messages and in the range table.
const TABLE: &str = "[contact]";

/// The `[contact]` table. Either the constant or any of the geometry keys; with neither, the
/// constant follows from the wheel radius and the defaults of
/// [`ContactGeometry::wu_thompson_2002`].
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    /// Hertz constant C_H [GN/m^1.5]; the paper uses 93.7 (section 4.3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hertz_constant_gn_per_m1_5: Option<f64>,
    /// Railhead crown radius \[m\]; default 0.3 (UIC 60).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rail_head_transverse_radius_m: Option<f64>,
    /// Transverse radius of the wheel tread \[m\]; default: flat (conical tread).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wheel_transverse_radius_m: Option<f64>,
    /// Young's modulus of the steel \[GPa\]; default 210.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub youngs_modulus_gpa: Option<f64>,
    /// Poisson's ratio of the steel; default 0.3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub poisson_ratio: Option<f64>,
    /// How C_H follows from the geometry; default `"equivalent-sphere"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub method: Option<HertzMethod>,
}

impl ContactSpec {
    /// Checks every value against its range.
    ///
    /// # Errors
    /// The first value outside its domain or, unless allowed, its plausible range.
    pub fn check(&self, checker: &mut Checker) -> Result<()> {
        checker.optional(
            TABLE,
            "hertz_constant_gn_per_m1_5",
            self.hertz_constant_gn_per_m1_5,
        )?;
        checker.optional(
            TABLE,
            "rail_head_transverse_radius_m",
            self.rail_head_transverse_radius_m,
        )?;
        checker.optional(
            TABLE,
            "wheel_transverse_radius_m",
            self.wheel_transverse_radius_m,
        )?;
        checker.optional(TABLE, "youngs_modulus_gpa", self.youngs_modulus_gpa)?;
        checker.optional(TABLE, "poisson_ratio", self.poisson_ratio)
    }

    /// Young's modulus \[Pa\] and Poisson's ratio of the steel at the contact: as given, or the
    /// defaults behind the paper's constant.
    pub fn elastic_constants(&self) -> (f64, f64) {
        let defaults = ContactGeometry::wu_thompson_2002();
        (
            self.youngs_modulus_gpa
                .map_or(defaults.youngs_modulus, |e| e * GPA),
            self.poisson_ratio.unwrap_or(defaults.poisson_ratio),
        )
    }

    /// The contact geometry for a wheel of the given radius \[m\]: the keys given, the
    /// defaults of [`ContactGeometry::wu_thompson_2002`] for the rest (also when only the
    /// constant is given: the noise stage needs a patch and a lateral stiffness).
    pub fn geometry(&self, wheel_radius: f64) -> ContactGeometry {
        let defaults = ContactGeometry::wu_thompson_2002();
        ContactGeometry {
            wheel_radius,
            wheel_transverse_radius: self
                .wheel_transverse_radius_m
                .unwrap_or(defaults.wheel_transverse_radius),
            rail_head_transverse_radius: self
                .rail_head_transverse_radius_m
                .unwrap_or(defaults.rail_head_transverse_radius),
            youngs_modulus: self
                .youngs_modulus_gpa
                .map_or(defaults.youngs_modulus, |e| e * GPA),
            poisson_ratio: self.poisson_ratio.unwrap_or(defaults.poisson_ratio),
            method: self.method.unwrap_or_default(),
        }
    }

    /// The contact spring for a wheel of the given radius \[m\].
    ///
    /// # Errors
    /// The constant together with geometry keys; invalid values.
    pub fn hertz_contact(&self, wheel_radius: f64) -> Result<HertzContact> {
        self.unkeyed_contact(wheel_radius)
            .map_err(|e| keyed(TABLE, e))
    }

    fn unkeyed_contact(&self, wheel_radius: f64) -> Result<HertzContact> {
        let geometry_given = self.rail_head_transverse_radius_m.is_some()
            || self.wheel_transverse_radius_m.is_some()
            || self.youngs_modulus_gpa.is_some()
            || self.poisson_ratio.is_some()
            || self.method.is_some();
        match self.hertz_constant_gn_per_m1_5 {
            Some(_) if geometry_given => Err(Error::Inconsistent {
                message: "give either hertz_constant_gn_per_m1_5 or the contact geometry \
                          (rail_head_transverse_radius_m, youngs_modulus_gpa, …), not both"
                    .to_string(),
            }),
            Some(constant) => HertzContact::new(constant * GN_PER_M1_5),
            None => self.geometry(wheel_radius).hertz_contact(),
        }
    }
}
