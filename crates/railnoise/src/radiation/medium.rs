//! The fluid the sound radiates into.

use crate::error::Result;
use crate::units::{require_positive, Unit};

/// A lossless fluid at rest.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Medium {
    /// Density ρ₀ [kg/m³].
    pub density: f64,
    /// Speed of sound c₀ [m/s].
    pub sound_speed: f64,
}

impl Medium {
    /// Air at 20 °C and 1 atm: ρ₀ = 1.21 kg/m³, c₀ = 343 m/s (Kinsler, Frey, Coppens and
    /// Sanders, *Fundamentals of Acoustics*, 4th ed., Appendix A10).
    pub fn air() -> Medium {
        Medium {
            density: 1.21,
            sound_speed: 343.0,
        }
    }

    /// Checks that both properties are finite and positive.
    ///
    /// # Errors
    /// [`crate::Error::OutOfRange`] for a property that is not.
    pub fn validate(&self) -> Result<()> {
        require_positive("density", self.density, Unit::KG_PER_M3)?;
        require_positive("sound_speed", self.sound_speed, Unit::M_PER_S)
    }

    /// The acoustic wavenumber k = 2πf/c₀ at `frequency` \[Hz\] [rad/m].
    pub fn wavenumber(&self, frequency: f64) -> f64 {
        std::f64::consts::TAU * frequency / self.sound_speed
    }

    /// The characteristic impedance ρ₀c₀ [Pa·s/m].
    pub fn impedance(&self) -> f64 {
        self.density * self.sound_speed
    }
}
