//! Wheel flats: new (eqs. 1–3) and rounded (eq. 4, Appendix A).
//!
//! Lengths and depths in metres. A flat's wheel-centre trajectory x₀(z₀) is the relative
//! displacement input between wheel and rail, positive for an indentation, with z₀ the
//! longitudinal position of the wheel centre measured from the start of the flat.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::units::{limit_error, require_positive, Unit};

/// How far a new flat's given length may stray from √(8 r d) \[relative\].
///
/// Flat lengths are measured to the nearest millimetre, and the paper quotes l = 86 mm for the
/// 2 mm new flat where √(8 r d) = 85.8 mm; 5 % admits that rounding yet rejects a rounded flat
/// entered as a new one.
pub const NEW_FLAT_LENGTH_TOLERANCE: f64 = 0.05;

/// Which expression gives the trajectory of a new flat.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum NewFlatForm {
    /// Eq. (2), the small-angle form x₀ = z₀²/2r; with a given length, eq. (4) as the paper
    /// uses for its 86 mm new flat (section 4.3).
    #[default]
    Approximate,
    /// Eq. (1), the rigid wheel pivoting about the corners of the flat, with z₀ = rθ.
    Exact,
}

/// A flat whose trajectory follows eq. (4): x₀ = 4d (z₀/l)² up to the middle, symmetric after.
///
/// With d = l²/8r it is the new flat of eq. (2); with l > √(8rd) it is the rounded flat of
/// Appendix A.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParabolicFlat {
    /// Depth d \[m\].
    pub depth: f64,
    /// Length l of the trajectory (and of the flat) \[m\].
    pub length: f64,
    /// Wheel radius r \[m\].
    pub radius: f64,
}

/// The newly formed flat of eq. (1): a chord cut into the wheel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChordFlat {
    /// Depth d \[m\].
    pub depth: f64,
    /// Wheel radius r \[m\].
    pub radius: f64,
}

/// The length of a new flat of depth d on a wheel of radius r, l = √(8 r d) (section 2.1).
pub fn new_flat_length(depth: f64, radius: f64) -> f64 {
    (8.0 * radius * depth).sqrt()
}

/// The depth of a new flat of length l on a wheel of radius r, d = l²/8r (section 2.1).
pub fn new_flat_depth(length: f64, radius: f64) -> f64 {
    length * length / (8.0 * radius)
}

impl ParabolicFlat {
    /// A new flat from its depth, length, or both (eqs. 2 and 4).
    ///
    /// # Errors
    /// Non-positive values; neither given; both given but disagreeing with l = √(8rd) by more
    /// than [`NEW_FLAT_LENGTH_TOLERANCE`]; a flat longer than the wheel circumference.
    pub fn new_flat(depth: Option<f64>, length: Option<f64>, radius: f64) -> Result<Self> {
        require_positive("radius", radius, Unit::M)?;
        let (depth, length) = match (depth, length) {
            (Some(d), None) => {
                require_positive("depth", d, Unit::M)?;
                (d, new_flat_length(d, radius))
            }
            (None, Some(l)) => {
                require_positive("length", l, Unit::M)?;
                (new_flat_depth(l, radius), l)
            }
            (Some(d), Some(l)) => {
                require_positive("depth", d, Unit::M)?;
                require_positive("length", l, Unit::M)?;
                let expected = new_flat_length(d, radius);
                if ((l - expected) / expected).abs() > NEW_FLAT_LENGTH_TOLERANCE {
                    return Err(Error::Inconsistent {
                        message: format!(
                            "a new flat {:.3} mm deep on a wheel of radius {radius} m is \
                             l = sqrt(8 r d) = {:.1} mm long, but length_mm = {:.1} (allowed \
                             within {:.0} %); give only one of depth_mm and length_mm, or use \
                             kind = \"rounded-flat\" for a longer flat",
                            d / 1e-3,
                            expected / 1e-3,
                            l / 1e-3,
                            NEW_FLAT_LENGTH_TOLERANCE * 100.0
                        ),
                    });
                }
                (d, l)
            }
            (None, None) => {
                return Err(Error::Inconsistent {
                    message: "a new flat needs depth_mm, length_mm or both".to_string(),
                })
            }
        };
        let flat = ParabolicFlat {
            depth,
            length,
            radius,
        };
        check_circumference(length, radius)?;
        Ok(flat)
    }

    /// A rounded flat of depth d and length l (eq. 4, Appendix A).
    ///
    /// # Errors
    /// Non-positive values; a flat deeper than its length allows (d > l²/8r, which would need
    /// a flat steeper than a new one); a flat longer than the wheel circumference.
    pub fn rounded_flat(depth: f64, length: f64, radius: f64) -> Result<Self> {
        require_positive("radius", radius, Unit::M)?;
        require_positive("depth", depth, Unit::M)?;
        require_positive("length", length, Unit::M)?;
        check_circumference(length, radius)?;
        let deepest = new_flat_depth(length, radius);
        if depth > deepest * (1.0 + 1e-9) {
            return Err(limit_error("depth", depth, Unit::M, "<=", "l²/8r", deepest));
        }
        Ok(ParabolicFlat {
            depth,
            length,
            radius,
        })
    }

    /// x₀(z₀) \[m\], eq. (4); zero outside 0 ≤ z₀ ≤ l.
    pub fn trajectory(&self, z0: f64) -> f64 {
        let ParabolicFlat { depth, length, .. } = *self;
        if !(0.0..=length).contains(&z0) {
            return 0.0;
        }
        let from_nearest_end = z0.min(length - z0) / length;
        4.0 * depth * from_nearest_end * from_nearest_end
    }

    /// dx₀/dz₀ [-], the derivative of eq. (4).
    pub fn trajectory_slope(&self, z0: f64) -> f64 {
        let ParabolicFlat { depth, length, .. } = *self;
        if !(0.0..=length).contains(&z0) {
            return 0.0;
        }
        let scale = 8.0 * depth / (length * length);
        if z0 <= 0.5 * length {
            scale * z0
        } else {
            -scale * (length - z0)
        }
    }

    /// The profile depth x_p(z) \[m\] of Appendix A (eqs. A1–A5), zero outside 0 ≤ z ≤ l.
    ///
    /// Quadratic transitions a z² from each end meet the flat part d − (z − l/2)²/2r at z₁ with
    /// a continuous slope; for d = l²/8r the transitions vanish and this is eq. (3).
    pub fn profile(&self, z: f64) -> f64 {
        let ParabolicFlat {
            depth,
            length,
            radius,
        } = *self;
        if !(0.0..=length).contains(&z) {
            return 0.0;
        }
        let half = 0.5 * length;
        let z = if z > half { length - z } else { z };
        let (a, z1) = self.transition();
        if z < z1 {
            a * z * z
        } else {
            depth - (z - half) * (z - half) / (2.0 * radius)
        }
    }

    /// The transition coefficient a [1/m] and the junction z₁ \[m\], eqs. (A4) and (A5).
    ///
    /// From eq. (A5), d (2ar + 1) = a z₂², so a = d / (z₂² − 2rd); a new flat has z₁ = 0.
    pub fn transition(&self) -> (f64, f64) {
        let ParabolicFlat {
            depth,
            length,
            radius,
        } = *self;
        let z2 = 0.5 * length;
        let excess = z2 * z2 - 2.0 * radius * depth;
        if excess <= 1e-12 * z2 * z2 {
            return (f64::INFINITY, 0.0);
        }
        let a = depth / excess;
        (a, z2 / (2.0 * a * radius + 1.0))
    }

    /// Points where the trajectory is not smooth: its ends and its middle.
    pub fn breakpoints(&self) -> [f64; 3] {
        [0.0, 0.5 * self.length, self.length]
    }
}

impl ChordFlat {
    /// A new flat of depth d, eq. (1).
    ///
    /// # Errors
    /// Non-positive values; a depth of the wheel radius or more.
    pub fn new(depth: f64, radius: f64) -> Result<Self> {
        require_positive("radius", radius, Unit::M)?;
        require_positive("depth", depth, Unit::M)?;
        if depth >= radius {
            return Err(limit_error(
                "depth",
                depth,
                Unit::M,
                "<",
                "the wheel radius",
                radius,
            ));
        }
        let flat = ChordFlat { depth, radius };
        check_circumference(flat.length(), radius)?;
        Ok(flat)
    }

    /// The angle φ = 2 cos⁻¹[(r − d)/r] subtended by the flat (eq. 1).
    pub fn angle(&self) -> f64 {
        2.0 * ((self.radius - self.depth) / self.radius).acos()
    }

    /// Extent of the trajectory in z₀ = rθ \[m\]: r φ.
    pub fn length(&self) -> f64 {
        self.radius * self.angle()
    }

    /// x₀(z₀) \[m\], eq. (1) with θ = z₀/r; zero outside 0 ≤ θ ≤ φ.
    pub fn trajectory(&self, z0: f64) -> f64 {
        let phi = self.angle();
        let theta = z0 / self.radius;
        if !(0.0..=phi).contains(&theta) {
            return 0.0;
        }
        self.radius * (1.0 - theta.min(phi - theta).cos())
    }

    /// dx₀/dz₀ [-] of eq. (1).
    pub fn trajectory_slope(&self, z0: f64) -> f64 {
        let phi = self.angle();
        let theta = z0 / self.radius;
        if !(0.0..=phi).contains(&theta) {
            return 0.0;
        }
        if theta <= 0.5 * phi {
            theta.sin()
        } else {
            -(phi - theta).sin()
        }
    }

    /// The exact profile depth of the chord below the round wheel at arc length z from the
    /// first corner \[m\]: r − (r − d)/cos α, α the angle from the flat's centre line.
    pub fn profile(&self, z: f64) -> f64 {
        let phi = self.angle();
        let alpha = z / self.radius - 0.5 * phi;
        if alpha.abs() > 0.5 * phi {
            return 0.0;
        }
        self.radius - (self.radius - self.depth) / alpha.cos()
    }

    /// Points where the trajectory is not smooth.
    pub fn breakpoints(&self) -> [f64; 3] {
        let l = self.length();
        [0.0, 0.5 * l, l]
    }
}

/// A flat cannot be longer than the tread it is cut into.
fn check_circumference(length: f64, radius: f64) -> Result<()> {
    let circumference = 2.0 * std::f64::consts::PI * radius;
    if length >= circumference {
        return Err(limit_error(
            "length",
            length,
            Unit::M,
            "<",
            "the wheel circumference 2πr",
            circumference,
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Allowed;

    const R: f64 = 0.46;

    #[test]
    fn eq2_is_eq4_with_the_new_flat_depth() {
        let new = ParabolicFlat::new_flat(Some(2e-3), None, R).unwrap();
        for i in 0..=100 {
            let z0 = new.length * i as f64 / 100.0;
            let eq2 = z0.min(new.length - z0).powi(2) / (2.0 * R);
            assert!((new.trajectory(z0) - eq2).abs() < 1e-15);
        }
    }

    #[test]
    fn rounded_flat_meets_its_specification() {
        let flat = ParabolicFlat::rounded_flat(2e-3, 0.121, R).unwrap();
        assert_eq!(flat.trajectory(0.0), 0.0);
        assert!((flat.trajectory(0.0605) - 2e-3).abs() < 1e-15);
        assert_eq!(flat.trajectory(0.121), 0.0);
        assert!((flat.profile(0.0605) - 2e-3).abs() < 1e-15);
        // Slope continuity of the profile at z1 (eq. A2).
        let (a, z1) = flat.transition();
        let flat_part_slope = (0.0605 - z1) / R;
        assert!((2.0 * a * z1 - flat_part_slope).abs() < 1e-12);
        // Value continuity at z1 (eq. A3).
        let flat_part = 2e-3 - (z1 - 0.0605).powi(2) / (2.0 * R);
        assert!((a * z1 * z1 - flat_part).abs() < 1e-15);
    }

    #[test]
    fn bad_flats_are_refused_with_the_limit() {
        let too_deep = ParabolicFlat::rounded_flat(5e-3, 0.121, R).unwrap_err();
        assert!(
            matches!(
                &too_deep,
                Error::OutOfRange {
                    parameter,
                    value,
                    allowed: Allowed::Limit { limit, .. },
                    ..
                } if parameter == "depth" && *value == 5e-3 && (limit - 3.9785e-3).abs() < 1e-7
            ),
            "{too_deep}"
        );
        let too_long = ParabolicFlat::rounded_flat(1e-3, 3.0, R).unwrap_err();
        assert!(
            too_long.to_string().contains("2πr = 2.8903 m"),
            "{too_long}"
        );
        assert!(ParabolicFlat::new_flat(Some(2e-3), Some(0.121), R).is_err());
        assert!(ParabolicFlat::new_flat(Some(2e-3), Some(0.086), R).is_ok());
        assert!(ParabolicFlat::new_flat(Some(-2e-3), None, R).is_err());
        assert!(ParabolicFlat::new_flat(None, None, R).is_err());
        assert!(ChordFlat::new(0.5, R).is_err());
    }

    #[test]
    fn chord_flat_reaches_its_depth_at_the_middle() {
        let flat = ChordFlat::new(2e-3, R).unwrap();
        assert!((flat.trajectory(0.5 * flat.length()) - 2e-3).abs() < 1e-15);
        assert!((flat.profile(0.5 * flat.length()) - 2e-3).abs() < 1e-15);
        assert!(flat.profile(0.0).abs() < 1e-15);
    }
}
