//! Levels in decibels with named references.

use serde::{Deserialize, Serialize};

/// The reference of a level in decibels.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Reference {
    /// Force: 1 N.
    Force,
    /// Displacement and roughness: 1 µm (the roughness reference of EN 15610 and TWINS).
    Displacement,
    /// Velocity: 10⁻⁹ m/s (ISO 1683).
    Velocity,
    /// Sound power: 1 pW (ISO 1683); its "mean square" is the power itself \[W\].
    Power,
}

impl Reference {
    /// The reference value in SI (N, m or m/s); for power √(1 pW) = 1e-6 √W, since
    /// [`level_db`] squares it.
    pub fn value(self) -> f64 {
        match self {
            Reference::Force => 1.0,
            Reference::Displacement => 1e-6,
            Reference::Velocity => 1e-9,
            Reference::Power => 1e-6,
        }
    }

    /// How the reference is written after "dB re".
    pub fn label(self) -> &'static str {
        match self {
            Reference::Force => "1 N",
            Reference::Displacement => "1 µm",
            Reference::Velocity => "1e-9 m/s",
            Reference::Power => "1 pW",
        }
    }
}

/// The level 10 log₁₀(mean square / ref²) \[dB\] of a mean square in SI units squared.
///
/// Zero gives −∞ dB.
pub fn level_db(mean_square: f64, reference: Reference) -> f64 {
    let r = reference.value();
    10.0 * (mean_square / (r * r)).log10()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn references() {
        assert_eq!(level_db(1.0, Reference::Force), 0.0);
        assert!((level_db(1e-12, Reference::Displacement)).abs() < 1e-12);
        assert!((level_db(1e-16, Reference::Velocity) - 20.0).abs() < 1e-12);
        assert_eq!(level_db(0.0, Reference::Force), f64::NEG_INFINITY);
    }
}
