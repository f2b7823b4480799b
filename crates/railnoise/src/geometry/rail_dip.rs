//! The railhead indentation of Newton and Clark, eq. (5), and its trajectory, eqs. (6).

use crate::error::Result;
use crate::geometry::TabulatedTrajectory;
use crate::units::{require_positive, Unit};

/// Grid points for tabulating the trajectory of eqs. (6); with cubic Hermite interpolation
/// the error is far below a nanometre for dips of centimetre length.
const TABLE_POINTS: usize = 2001;

/// A cosine dip in the railhead, x_p(z) = (d/2)(1 − cos 2πz/l), eq. (5).
#[derive(Debug, Clone, PartialEq)]
pub struct RailDip {
    /// Depth d \[m\].
    pub depth: f64,
    /// Length l \[m\].
    pub length: f64,
    /// Wheel radius r \[m\].
    pub radius: f64,
    table: TabulatedTrajectory,
}

impl RailDip {
    /// The dip of Fig. 4 and reference \[2\]: d = 2.15 mm, l = 150 mm.
    pub const NEWTON_CLARK: (f64, f64) = (2.15e-3, 0.150);

    /// A dip of depth d and length l under a wheel of radius r.
    ///
    /// The trajectory follows eqs. (6) when the wheel can roll over the whole dip, which needs
    /// the dip's curvature 2π²d/l² below the wheel's 1/r (true for the Newton–Clark dip, see
    /// section 2.3). A sharper dip would make the contact jump, as over a flat; eqs. (6) then do
    /// not apply and its trajectory is taken from the rolling-circle envelope instead.
    ///
    /// # Errors
    /// Non-positive depth, length or radius.
    pub fn new(depth: f64, length: f64, radius: f64) -> Result<Self> {
        require_positive("depth", depth, Unit::M)?;
        require_positive("length", length, Unit::M)?;
        require_positive("radius", radius, Unit::M)?;
        let shape = DipShape { depth, length };
        let table = if shape.max_curvature() < 1.0 / radius {
            TabulatedTrajectory::sample(0.0, length, TABLE_POINTS, |z0| {
                shape.trajectory_eq6(z0, radius)
            })
        } else {
            let profile = crate::geometry::SampledProfile::from_function(
                0.0,
                length,
                TABLE_POINTS * 4,
                |z| shape.profile(z),
            );
            crate::geometry::rolling_circle_table(&profile, radius, TABLE_POINTS)
        };
        Ok(RailDip {
            depth,
            length,
            radius,
            table,
        })
    }

    /// Profile depth x_p(z) \[m\], eq. (5); zero outside 0 ≤ z ≤ l.
    pub fn profile(&self, z: f64) -> f64 {
        DipShape {
            depth: self.depth,
            length: self.length,
        }
        .profile(z)
    }

    /// x₀ and dx₀/dz₀ at z₀ (eqs. 6, tabulated).
    pub fn trajectory_and_slope(&self, z0: f64) -> (f64, f64) {
        self.table.at(z0)
    }

    /// Extent of the trajectory \[m\]: first and last position where x₀ may be non-zero.
    pub fn extent(&self) -> (f64, f64) {
        (self.table.start(), self.table.end())
    }
}

/// The cosine shape of eq. (5).
#[derive(Debug, Clone, Copy)]
struct DipShape {
    depth: f64,
    length: f64,
}

impl DipShape {
    fn profile(&self, z: f64) -> f64 {
        if !(0.0..=self.length).contains(&z) {
            return 0.0;
        }
        0.5 * self.depth * (1.0 - (std::f64::consts::TAU * z / self.length).cos())
    }

    /// x_p'(z), eq. (6c).
    fn slope(&self, z: f64) -> f64 {
        let k = std::f64::consts::TAU / self.length;
        0.5 * self.depth * k * (k * z).sin()
    }

    /// x_p''(z).
    fn curvature(&self, z: f64) -> f64 {
        let k = std::f64::consts::TAU / self.length;
        0.5 * self.depth * k * k * (k * z).cos()
    }

    fn max_curvature(&self) -> f64 {
        let k = std::f64::consts::TAU / self.length;
        0.5 * self.depth * k * k
    }

    /// x₀ and dx₀/dz₀ at the wheel-centre position z₀ from eqs. (6a–c).
    ///
    /// Eq. (6b), z₀ = z + r sin θ with θ = x_p'(z), is inverted for the contact position z by
    /// Newton's method; it is monotonic because the dip is gentler than the wheel.
    fn trajectory_eq6(&self, z0: f64, radius: f64) -> (f64, f64) {
        let mut z = z0;
        for _ in 0..50 {
            let theta = self.slope(z);
            let residual = z + radius * theta.sin() - z0;
            let derivative = 1.0 + radius * theta.cos() * self.curvature(z);
            let step = residual / derivative;
            z -= step;
            if step.abs() < 1e-15 * self.length {
                break;
            }
        }
        let theta = self.slope(z);
        let value = self.profile(z) + radius * (1.0 - theta.cos());
        let dz0_dz = 1.0 + radius * theta.cos() * self.curvature(z);
        let dx0_dz = theta + radius * theta.sin() * self.curvature(z);
        (value, dx0_dz / dz0_dz)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fig4_trajectory_starts_and_ends_at_zero_and_stays_above_the_dip() {
        let (d, l) = RailDip::NEWTON_CLARK;
        let dip = RailDip::new(d, l, 0.46).unwrap();
        assert!(dip.trajectory_and_slope(0.0).0.abs() < 1e-15);
        assert!(dip.trajectory_and_slope(l).0.abs() < 1e-12);
        let (centre, slope) = dip.trajectory_and_slope(0.5 * l);
        // The dip is gentler than the wheel, so the wheel touches its bottom (section 2.3).
        assert!((centre - d).abs() < 1e-12, "{centre}");
        assert!(slope.abs() < 1e-9);
        for i in 1..100 {
            let z = l * i as f64 / 100.0;
            assert!(dip.trajectory_and_slope(z).0 <= dip.profile(z) + 1e-12);
        }
    }
}
