//! The rolling-circle envelope: the trajectory of a round wheel over any profile.
//!
//! x₀(z₀) = min over z of [ x_p(z) + r − √(r² − (z − z₀)²) ]
//!
//! is the lowest the wheel centre can go at z₀ without the wheel penetrating the profile
//! (indentation positive, as in eq. 3). It reproduces eqs. (1), (4) and (6) from their profiles
//! and handles profiles with no closed form. By the argument of Appendix A, a profile short
//! compared with the wheel radius excites the system in the same way whether it is on the
//! wheel or on the rail, so one envelope serves both.
//!
//! The profile is taken as piecewise linear between its samples and zero (the nominal surface)
//! outside them. On each linear piece the bracket is convex in z, so its minimum has a closed
//! form: the envelope is exact for the sampled profile, not a search on a grid.

use crate::geometry::TabulatedTrajectory;

/// A profile depth sampled at strictly increasing positions, zero outside the samples.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledProfile {
    positions: Vec<f64>,
    depths: Vec<f64>,
    deepest: f64,
    highest: f64,
}

impl SampledProfile {
    /// Builds a profile from validated samples.
    ///
    /// # Panics
    /// If fewer than two samples are given, the lengths differ, or the positions are not
    /// strictly increasing (validation belongs to the caller, see `MeasuredProfile`).
    pub fn new(positions: Vec<f64>, depths: Vec<f64>) -> Self {
        assert!(positions.len() >= 2 && positions.len() == depths.len());
        assert!(positions.windows(2).all(|w| w[1] > w[0]));
        let deepest = depths.iter().copied().fold(0.0, f64::max);
        let highest = depths.iter().copied().fold(0.0, f64::min);
        SampledProfile {
            positions,
            depths,
            deepest,
            highest,
        }
    }

    /// Samples `depth(z)` at `points` equally spaced positions from `start` to `end`.
    pub fn from_function(start: f64, end: f64, points: usize, depth: impl Fn(f64) -> f64) -> Self {
        let positions: Vec<f64> = (0..points)
            .map(|i| start + (end - start) * i as f64 / (points - 1) as f64)
            .collect();
        let depths = positions.iter().map(|&z| depth(z)).collect();
        SampledProfile::new(positions, depths)
    }

    /// First and last sample position \[m\].
    pub fn span(&self) -> (f64, f64) {
        (self.positions[0], self.positions[self.positions.len() - 1])
    }

    /// Largest indentation \[m\] (zero if the profile only rises above the surface).
    pub fn deepest(&self) -> f64 {
        self.deepest
    }

    /// Profile depth at z, linear between samples, zero outside \[m\].
    pub fn depth(&self, z: f64) -> f64 {
        let (first, last) = self.span();
        if z < first || z > last {
            return 0.0;
        }
        let j = self
            .positions
            .partition_point(|&p| p <= z)
            .clamp(1, self.positions.len() - 1);
        let (z_a, z_b) = (self.positions[j - 1], self.positions[j]);
        let w = (z - z_a) / (z_b - z_a);
        self.depths[j - 1] * (1.0 - w) + self.depths[j] * w
    }

    /// How far from the samples the envelope can be non-zero \[m\]: a wheel is lifted before it
    /// reaches a raised part of the profile (negative depth).
    pub fn reach(&self, radius: f64) -> f64 {
        let lift = -self.highest;
        if lift <= 0.0 {
            0.0
        } else {
            (2.0 * radius * lift - lift * lift).max(0.0).sqrt()
        }
    }
}

/// Height of the wheel's circle above its lowest point at horizontal offset u: r − √(r² − u²).
fn circle_rise(radius: f64, u: f64) -> f64 {
    let inner = radius * radius - u * u;
    if inner <= 0.0 {
        f64::INFINITY
    } else {
        // Written as u²/(r + √…) to keep full precision for u ≪ r.
        u * u / (radius + inner.sqrt())
    }
}

/// The envelope x₀ at z₀ and its slope dx₀/dz₀ [m, -].
///
/// The slope follows from the envelope theorem: at the minimising contact point z*,
/// dx₀/dz₀ = (z₀ − z*)/√(r² − (z* − z₀)²).
pub fn rolling_circle(profile: &SampledProfile, radius: f64, z0: f64) -> (f64, f64) {
    let (first, last) = profile.span();
    // The nominal surface beyond the samples.
    let mut best = if z0 < first || z0 > last {
        (0.0, z0)
    } else {
        let nearest_end = if z0 - first < last - z0 { first } else { last };
        let over_the_end = (circle_rise(radius, nearest_end - z0), nearest_end);
        let straight_down = (profile.depth(z0), z0);
        if straight_down.0 < over_the_end.0 {
            straight_down
        } else {
            over_the_end
        }
    };
    // Only contact points whose circle rise is below the best found so far, over the deepest
    // point of the profile, can improve on it.
    let reach_depth = best.0 - profile.highest.min(0.0) + 1e-15;
    let window = (2.0 * radius * reach_depth).sqrt().min(radius);
    let from = profile
        .positions
        .partition_point(|&p| p < z0 - window)
        .saturating_sub(1);
    let to = profile
        .positions
        .partition_point(|&p| p <= z0 + window)
        .min(profile.positions.len() - 1);
    for j in from..to {
        let candidate = segment_minimum(profile, j, radius, z0);
        if candidate.0 < best.0 {
            best = candidate;
        }
    }
    let (value, contact) = best;
    let u = contact - z0;
    let slope = -u / (radius * radius - u * u).sqrt();
    (value, slope)
}

/// Minimum of x_p(z) + r − √(r² − (z − z₀)²) over segment j (samples j, j + 1), and where.
fn segment_minimum(profile: &SampledProfile, j: usize, radius: f64, z0: f64) -> (f64, f64) {
    let (z_a, z_b) = (profile.positions[j], profile.positions[j + 1]);
    let (x_a, x_b) = (profile.depths[j], profile.depths[j + 1]);
    let gradient = (x_b - x_a) / (z_b - z_a);
    // Stationary point of the convex bracket: s + u/√(r² − u²) = 0.
    let u = -gradient * radius / (1.0 + gradient * gradient).sqrt();
    let z = (z0 + u).clamp(z_a, z_b);
    (x_a + gradient * (z - z_a) + circle_rise(radius, z - z0), z)
}

/// The envelope tabulated on `points` equally spaced wheel-centre positions covering every
/// position where it can differ from zero.
pub fn rolling_circle_table(
    profile: &SampledProfile,
    radius: f64,
    points: usize,
) -> TabulatedTrajectory {
    let (first, last) = profile.span();
    let reach = profile.reach(radius);
    TabulatedTrajectory::sample(first - reach, last + reach, points, |z0| {
        rolling_circle(profile, radius, z0)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flat_profile_gives_a_flat_trajectory() {
        let profile = SampledProfile::new(vec![0.0, 0.1], vec![0.0, 0.0]);
        assert_eq!(rolling_circle(&profile, 0.46, 0.05), (0.0, -0.0));
    }

    #[test]
    fn a_narrow_groove_is_bridged() {
        // A 1 mm wide, 1 mm deep groove: the wheel dips only by the circle's sag over 1 mm.
        let profile = SampledProfile::new(
            vec![0.0, 1e-6, 1e-3 - 1e-6, 1e-3],
            vec![0.0, 1e-3, 1e-3, 0.0],
        );
        let (centre, _) = rolling_circle(&profile, 0.46, 0.5e-3);
        let sag = 0.46 - (0.46f64.powi(2) - 0.5e-3f64.powi(2)).sqrt();
        assert!((centre - sag).abs() < 1e-12, "{centre} vs {sag}");
    }

    #[test]
    fn a_bump_lifts_the_wheel_before_it_arrives() {
        let profile = SampledProfile::new(vec![0.0, 0.01, 0.02], vec![0.0, -1e-4, 0.0]);
        assert!(profile.reach(0.46) > 0.009);
        let (ahead, _) = rolling_circle(&profile, 0.46, -0.001);
        assert!(ahead < 0.0);
    }
}
