//! Measured profiles: sampled depths read from CSV text, on the wheel or on the rail.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::geometry::TabulatedTrajectory;
use crate::geometry::{rolling_circle_table, SampledProfile};
use crate::units::{Unit, MM};

/// Fewest samples a profile may have: with fewer there is no shape to speak of.
pub const MIN_PROFILE_POINTS: usize = 3;

/// Spacing of the tabulated envelope [m]. At 0.05 mm the cubic interpolation error is below
/// 1e-12 m for wheel-radius curvature, and the table of a 200 mm profile has 4000 points.
const ENVELOPE_SPACING: f64 = 0.05e-3;

/// Which surface the profile was measured on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Surface {
    /// A wheel tread; positions are arc lengths around the tread.
    #[default]
    Wheel,
    /// A railhead; positions are distances along the rail.
    Rail,
}

/// A measured profile and the trajectory of a round wheel over it.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredProfile {
    /// Where it came from (a file name), for messages and outputs.
    pub source_name: String,
    /// The surface it was measured on. The excitation is the same either way (Appendix A).
    pub surface: Surface,
    /// Largest |depth| over the samples [m]: a bump counts as much as a dent.
    largest_depth: f64,
    profile: SampledProfile,
    trajectory: TabulatedTrajectory,
}

impl MeasuredProfile {
    /// Reads a profile from CSV text with a header naming the columns and their units:
    /// `position_mm,depth_mm` or `position_m,depth_m`. Depth is positive into the surface.
    /// Lines starting with `#` are comments. The positions are shifted so that the first
    /// sample is at zero.
    ///
    /// # Errors
    /// [`Error::Profile`] naming the line: an unknown header, a field that is not a number or
    /// not finite, positions not strictly increasing, fewer than [`MIN_PROFILE_POINTS`]
    /// samples, a profile longer than the wheel circumference or non-positive radius.
    pub fn from_csv(text: &str, source_name: &str, surface: Surface, radius: f64) -> Result<Self> {
        let fail = |line: usize, message: String| Error::Profile {
            source_name: source_name.to_string(),
            line,
            message,
        };
        let mut reader = crate::spectrum::commented_csv(text);
        let headers = reader
            .headers()
            .map_err(|e| fail(1, e.to_string()))?
            .clone();
        let scale = header_scale(&headers).ok_or_else(|| {
            fail(
                1,
                format!(
                    "header {:?}: expected the columns position_mm,depth_mm or position_m,depth_m",
                    headers.iter().collect::<Vec<_>>()
                ),
            )
        })?;
        let mut positions = Vec::new();
        let mut depths = Vec::new();
        for record in reader.records() {
            let record = record
                .map_err(|e| fail(e.position().map_or(0, |p| p.line() as usize), e.to_string()))?;
            let line = record.position().map_or(0, |p| p.line() as usize);
            let number = |i: usize, name: &str| -> Result<f64> {
                let field = record.get(i).unwrap_or("");
                let value: f64 = field
                    .parse()
                    .map_err(|_| fail(line, format!("{name} {field:?} is not a number")))?;
                if value.is_finite() {
                    Ok(value * scale)
                } else {
                    Err(fail(
                        line,
                        format!("{name} is {field}; every value must be finite"),
                    ))
                }
            };
            let (z, depth) = (number(0, "position")?, number(1, "depth")?);
            if let Some(&previous) = positions.last() {
                if z <= previous {
                    return Err(fail(
                        line,
                        format!(
                            "position {} mm does not increase (previous {} mm); positions must be \
                             sorted and distinct",
                            z / MM,
                            previous / MM
                        ),
                    ));
                }
            }
            positions.push(z);
            depths.push(depth);
        }
        if positions.len() < MIN_PROFILE_POINTS {
            return Err(fail(
                0,
                format!(
                    "{} samples; a profile needs at least {MIN_PROFILE_POINTS}",
                    positions.len()
                ),
            ));
        }
        let origin = positions[0];
        positions.iter_mut().for_each(|z| *z -= origin);
        Self::from_samples(positions, depths, source_name, surface, radius)
    }

    /// A profile from samples already in metres, positions strictly increasing from zero.
    ///
    /// # Errors
    /// As for [`MeasuredProfile::from_csv`] (line 0: the samples as a whole).
    pub fn from_samples(
        positions: Vec<f64>,
        depths: Vec<f64>,
        source_name: &str,
        surface: Surface,
        radius: f64,
    ) -> Result<Self> {
        crate::units::require_positive("radius", radius, Unit::M)?;
        let fail = |message: String| Error::Profile {
            source_name: source_name.to_string(),
            line: 0,
            message,
        };
        if positions.len() < MIN_PROFILE_POINTS || positions.len() != depths.len() {
            return Err(fail(format!(
                "{} positions and {} depths; a profile needs at least {MIN_PROFILE_POINTS} of each",
                positions.len(),
                depths.len()
            )));
        }
        if positions.iter().chain(&depths).any(|v| !v.is_finite())
            || positions.windows(2).any(|w| w[1] <= w[0])
        {
            return Err(fail(
                "positions must be finite and strictly increasing, depths finite".to_string(),
            ));
        }
        let largest_depth = depths.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        let profile = SampledProfile::new(positions, depths);
        let (first, last) = profile.span();
        let reach = profile.reach(radius);
        let extent = last - first + 2.0 * reach;
        let circumference = std::f64::consts::TAU * radius;
        if extent >= circumference {
            return Err(fail(format!(
                "the profile and the wheel's lift over it span {} mm, more than the wheel \
                 circumference {} mm",
                extent / MM,
                circumference / MM
            )));
        }
        let points = ((extent / ENVELOPE_SPACING).ceil() as usize + 1).max(MIN_PROFILE_POINTS);
        let trajectory = rolling_circle_table(&profile, radius, points);
        Ok(MeasuredProfile {
            source_name: source_name.to_string(),
            surface,
            largest_depth,
            profile,
            trajectory,
        })
    }

    /// The sampled profile depth.
    pub fn profile(&self) -> &SampledProfile {
        &self.profile
    }

    /// Largest |depth| over the samples \[m\], for the plausibility checks of a scenario.
    pub fn largest_depth(&self) -> f64 {
        self.largest_depth
    }

    /// Distance from the first sample to the last \[m\].
    pub fn length(&self) -> f64 {
        let (first, last) = self.profile.span();
        last - first
    }

    /// x₀ and dx₀/dz₀ at z₀ (the rolling-circle envelope, tabulated).
    pub fn trajectory_and_slope(&self, z0: f64) -> (f64, f64) {
        self.trajectory.at(z0)
    }

    /// First and last position where the trajectory may be non-zero \[m\].
    pub fn extent(&self) -> (f64, f64) {
        (self.trajectory.start(), self.trajectory.end())
    }
}

/// Metres per unit of the position and depth columns, from the header.
fn header_scale(headers: &csv::StringRecord) -> Option<f64> {
    let names: Vec<&str> = headers.iter().collect();
    match names.as_slice() {
        ["position_mm", "depth_mm", ..] => Some(MM),
        ["position_m", "depth_m", ..] => Some(1.0),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const R: f64 = 0.46;

    #[test]
    fn reads_a_profile_and_names_bad_lines() {
        let good = "# a comment\nposition_mm,depth_mm\n10,0\n20,0.5\n30,0\n";
        let profile = MeasuredProfile::from_csv(good, "p.csv", Surface::Wheel, R).unwrap();
        let (first, last) = profile.profile().span();
        assert!(first == 0.0 && (last - 0.02).abs() < 1e-15);
        let unsorted = "position_mm,depth_mm\n0,0\n2,0.1\n1,0\n";
        let err = MeasuredProfile::from_csv(unsorted, "p.csv", Surface::Rail, R).unwrap_err();
        assert!(err.to_string().starts_with("p.csv, line 4:"), "{err}");
        let nan = "position_mm,depth_mm\n0,0\n1,NaN\n2,0\n";
        let err = MeasuredProfile::from_csv(nan, "p.csv", Surface::Rail, R).unwrap_err();
        assert!(
            err.to_string().contains("line 3") && err.to_string().contains("finite"),
            "{err}"
        );
        let short = "position_mm,depth_mm\n0,0\n1,0\n";
        let err = MeasuredProfile::from_csv(short, "p.csv", Surface::Rail, R).unwrap_err();
        assert!(err.to_string().contains("at least 3"), "{err}");
        let header = "x,y\n0,0\n1,0\n2,0\n";
        assert!(MeasuredProfile::from_csv(header, "p.csv", Surface::Rail, R).is_err());
        let text = "position_mm,depth_mm\n0,0\n1,abc\n2,0\n";
        let err = MeasuredProfile::from_csv(text, "p.csv", Surface::Rail, R).unwrap_err();
        assert!(err.to_string().contains("not a number"), "{err}");
    }
}
