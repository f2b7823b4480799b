//! Linear elastic isotropic material of the wheel.

use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::units::{require_between, require_positive, Unit};

/// Linear elastic isotropic material.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Young's modulus E \[Pa\].
    pub young_modulus: f64,
    /// Poisson's ratio ν [-].
    pub poisson_ratio: f64,
    /// Density ρ [kg/m³].
    pub density: f64,
}

impl Material {
    /// Wheel steel: E = 2.1e11 Pa and ρ = 7850 kg/m³ as for the rail steel of Table 1;
    /// ν = 0.3, the usual value for carbon steel (Table 1 implies ν = E/2G − 1 = 0.364, which
    /// reflects the rail's shear coefficient fit rather than the steel).
    pub fn steel() -> Self {
        Material {
            young_modulus: 2.1e11,
            poisson_ratio: 0.3,
            density: 7850.0,
        }
    }

    /// Checks that the material is physical: E > 0, ρ > 0 and −1 < ν < 0.5 (positive-definite
    /// strain energy; ν = 0.5 is incompressible, which displacement elements cannot represent).
    ///
    /// # Errors
    /// [`crate::Error::OutOfRange`] naming the offending field.
    pub fn validate(&self) -> Result<()> {
        require_positive("youngs_modulus", self.young_modulus, Unit::PA)?;
        require_between("poisson_ratio", self.poisson_ratio, -1.0, 0.5, Unit::NONE)?;
        require_positive("density", self.density, Unit::KG_PER_M3)
    }

    /// Lamé constants (λ, μ) [Pa].
    pub(crate) fn lame(&self) -> (f64, f64) {
        let (e, nu) = (self.young_modulus, self.poisson_ratio);
        let lambda = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
        let mu = e / (2.0 * (1.0 + nu));
        (lambda, mu)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steel_is_valid_and_non_physical_materials_are_not() {
        Material::steel().validate().unwrap();
        let mut m = Material::steel();
        m.poisson_ratio = 0.5;
        let err = m.validate().unwrap_err().to_string();
        assert!(err.contains("poisson_ratio"), "{err}");
        m = Material::steel();
        m.density = -1.0;
        assert!(m.validate().is_err());
        m = Material::steel();
        m.young_modulus = f64::NAN;
        assert!(m.validate().is_err());
    }

    #[test]
    fn lame_constants_of_steel() {
        let (lambda, mu) = Material::steel().lame();
        // μ = E / 2(1 + ν) = 2.1e11 / 2.6; λ = Eν / ((1 + ν)(1 − 2ν)) = 6.3e10 / 0.52.
        assert!((mu - 2.1e11 / 2.6).abs() < 1.0);
        assert!((lambda - 6.3e10 / 0.52).abs() < 1.0);
    }
}
