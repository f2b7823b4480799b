//! Directivity of the railway source (Annex II 2.3.2, eqs. 2.3.15–2.3.17).

use serde::{Deserialize, Serialize};

use crate::cnossos::bands::{BandLevels, FREQUENCIES_HZ};

/// Which text of the vertical directivity of source A (eq. 2.3.16) to evaluate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum VerticalDirectivity {
    /// Directive (EU) 2015/996 as published: the expression in absolute-value bars over the
    /// whole range −π/2 < ψ < π/2. The Commission's reference program and its workbook use it.
    Directive2015,
    /// As amended by (EU) 2021/1226: no absolute-value bars, and zero for ψ ≤ 0 (below the
    /// source height).
    InForce,
}

/// The angles from the source line to a receiver (Annex II Figure 2.3.b) \[rad\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Angles {
    /// Horizontal angle φ from the direction of travel: π/2 is broadside \[rad\].
    pub horizontal: f64,
    /// Vertical angle ψ above the horizontal plane through the source, negative below \[rad\].
    pub vertical: f64,
}

impl Angles {
    /// Broadside and level with the source (φ = 90°, ψ = 0): no directivity correction.
    pub const BROADSIDE: Angles = Angles {
        horizontal: std::f64::consts::FRAC_PI_2,
        vertical: 0.0,
    };
}

/// The horizontal directivity ΔL_W,dir,hor = 10 log₁₀(0.01 + 0.99 sin² φ) (eq. 2.3.15) \[dB\],
/// the same in every band: a dipole, 0 dB broadside and −20 dB along the track. The directive
/// gives it for rolling, impact, squeal, braking, fans and aerodynamic noise; it is applied
/// to every source, traction included, as the reference program does (its workbook is
/// reproduced only so).
pub fn horizontal(phi: f64) -> f64 {
    10.0 * (0.01 + 0.99 * phi.sin().powi(2)).log10()
}

/// The vertical directivity of source A (eq. 2.3.16) per band \[dB\]:
/// (40/3) [(2/3) sin 2ψ − sin ψ] log₁₀[(f + 600 Hz)/200 Hz], at the nominal band
/// frequencies, in the chosen edition.
pub fn vertical_source_a(psi: f64, edition: VerticalDirectivity) -> BandLevels {
    let shape = 40.0 / 3.0 * (2.0 / 3.0 * (2.0 * psi).sin() - psi.sin());
    std::array::from_fn(|i| {
        let value = shape * ((FREQUENCIES_HZ[i] + 600.0) / 200.0).log10();
        match edition {
            VerticalDirectivity::Directive2015 => value.abs(),
            VerticalDirectivity::InForce if psi > 0.0 => value,
            VerticalDirectivity::InForce => 0.0,
        }
    })
}

/// The vertical directivity of the aerodynamic noise at source B (eq. 2.3.17) \[dB\]:
/// 10 log₁₀(cos² ψ) below the source (ψ < 0), 0 above. Every other source at B is
/// omnidirectional in the vertical plane.
pub fn vertical_aerodynamic_b(psi: f64) -> f64 {
    if psi < 0.0 {
        10.0 * psi.cos().powi(2).log10()
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_4;

    #[test]
    fn cardinal_angles() {
        // Closed forms; 1e-12 is the rounding of sin and log10.
        assert!(horizontal(std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((horizontal(0.0) + 20.0).abs() < 1e-12);
        for edition in [
            VerticalDirectivity::Directive2015,
            VerticalDirectivity::InForce,
        ] {
            assert!(vertical_source_a(0.0, edition)
                .iter()
                .all(|v| v.abs() < 1e-12));
        }
        // Below the source the 2015 text is the magnitude, the text in force nothing.
        let below = vertical_source_a(-FRAC_PI_4, VerticalDirectivity::Directive2015);
        let above = vertical_source_a(FRAC_PI_4, VerticalDirectivity::InForce);
        assert!(below[0] > 0.0 && above[0] < 0.0);
        assert!((below[0] + above[0]).abs() < 1e-12);
        assert!(vertical_source_a(-FRAC_PI_4, VerticalDirectivity::InForce)
            .iter()
            .all(|&v| v == 0.0));
        // cos² 45° = 1/2: −3.0103 dB below, none above.
        assert!((vertical_aerodynamic_b(-FRAC_PI_4) + 3.010_299_956_6).abs() < 1e-9);
        assert_eq!(vertical_aerodynamic_b(FRAC_PI_4), 0.0);
    }
}
