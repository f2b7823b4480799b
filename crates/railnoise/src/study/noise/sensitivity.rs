//! What the noise depends on: the lateral parameters the paper does not give (the
//! sensitivity output), and speed (slopes of L_WA per decade).

use serde::Serialize;

use super::{NoiseOutcome, NoiseSetup};
use crate::error::Result;
use crate::noise::{BandPower, SoundPowerLevels};
use crate::units::KN;

/// One row of the sensitivity to the lateral parameters the paper does not give.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SensitivityRow {
    /// The source's label.
    pub source: String,
    /// Speed [km/h].
    pub speed_kmh: f64,
    /// Static wheel load \[kN\].
    pub load_kn: f64,
    /// `contact_offset_mm` or `lateral_pad_factor`.
    pub parameter: &'static str,
    /// Its value (mm, or the factor on the lateral pad stiffness).
    pub value: f64,
    /// A-weighted levels [dB(A) re 1 pW].
    pub levels: SoundPowerLevels,
}

/// Contact offsets of the sensitivity output \[mm\].
pub const SENSITIVITY_OFFSETS_MM: [f64; 5] = [0.0, 5.0, 10.0, 15.0, 20.0];

/// Factors on the lateral pad stiffness of the sensitivity output: ×0.5 … ×2, √2 apart.
pub const SENSITIVITY_PAD_FACTORS: [f64; 5] = [
    0.5,
    std::f64::consts::FRAC_1_SQRT_2,
    1.0,
    std::f64::consts::SQRT_2,
    2.0,
];

/// The outcome's levels with the contact offset over [`SENSITIVITY_OFFSETS_MM`] and the
/// lateral pad stiffness over [`SENSITIVITY_PAD_FACTORS`], the input held (a defect's
/// equivalent roughness does not depend on the lateral track: the time-domain model is
/// vertical).
///
/// # Errors
/// As [`NoiseSetup::responses`].
pub fn sensitivity(setup: &NoiseSetup, outcome: &NoiseOutcome) -> Result<Vec<SensitivityRow>> {
    let input = outcome.filtered_input();
    let load = outcome.load_kn * KN;
    let levels = |setup: &NoiseSetup| -> Result<SoundPowerLevels> {
        let powers: Vec<BandPower> = setup
            .responses(load, &input)?
            .iter()
            .map(|r| r.power)
            .collect();
        Ok(SoundPowerLevels::a_weighted(&setup.bands, &powers))
    };
    let row = |parameter, value, levels| SensitivityRow {
        source: outcome.source.clone(),
        speed_kmh: outcome.speed_kmh,
        load_kn: outcome.load_kn,
        parameter,
        value,
        levels,
    };
    let mut varied = setup.clone();
    let mut rows = Vec::new();
    for offset in SENSITIVITY_OFFSETS_MM {
        varied.contact_point.lateral_offset = offset * crate::units::MM;
        rows.push(row("contact_offset_mm", offset, levels(&varied)?));
    }
    varied.contact_point = setup.contact_point;
    for factor in SENSITIVITY_PAD_FACTORS {
        varied.track.lateral.lateral_pad_stiffness =
            factor * setup.track.lateral.lateral_pad_stiffness;
        rows.push(row("lateral_pad_factor", factor, levels(&varied)?));
    }
    Ok(rows)
}

/// The least-squares slope of levels \[dB\] against log₁₀ of speed [dB per decade of speed]:
/// 30 for a level rising as 30 lg V. `None` for fewer than two distinct speeds.
pub fn slope_per_decade(speeds_kmh: &[f64], levels_db: &[f64]) -> Option<f64> {
    let x: Vec<f64> = speeds_kmh.iter().map(|v| v.log10()).collect();
    let n = x.len().min(levels_db.len()) as f64;
    let mean_x = x.iter().sum::<f64>() / n;
    let mean_y = levels_db.iter().take(x.len()).sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (xi, yi) in x.iter().zip(levels_db) {
        sxy += (xi - mean_x) * (yi - mean_y);
        sxx += (xi - mean_x) * (xi - mean_x);
    }
    (sxx > 0.0).then(|| sxy / sxx)
}

/// The outcomes of one source at one load, in speed order: `source` by its label, or `None`
/// for the rolling roughness (the outcomes without a defect run).
pub fn speed_curve<'a>(
    outcomes: &'a [NoiseOutcome],
    source: Option<&str>,
    load_kn: f64,
) -> Vec<&'a NoiseOutcome> {
    outcomes
        .iter()
        .filter(|o| o.load_kn == load_kn)
        .filter(|o| match source {
            Some(label) => o.source == label,
            None => o.defect.is_none(),
        })
        .collect()
}

/// The slope of a curve's total L_WA over the speeds from `from_kmh` to `to_kmh` inclusive
/// [dB per decade] ([`slope_per_decade`]).
pub fn lwa_slope(curve: &[&NoiseOutcome], from_kmh: f64, to_kmh: f64) -> Option<f64> {
    let (speeds, levels): (Vec<f64>, Vec<f64>) = curve
        .iter()
        .filter(|o| (from_kmh..=to_kmh).contains(&o.speed_kmh))
        .map(|o| (o.speed_kmh, o.levels.total))
        .unzip();
    slope_per_decade(&speeds, &levels)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_level_rising_as_30_lg_v_has_a_slope_of_30() {
        let speeds = [30.0, 60.0, 120.0];
        let levels: Vec<f64> = speeds
            .iter()
            .map(|v: &f64| 90.0 + 30.0 * v.log10())
            .collect();
        let slope = slope_per_decade(&speeds, &levels).unwrap();
        assert!((slope - 30.0).abs() < 1e-12, "{slope}");
        assert_eq!(slope_per_decade(&[80.0, 80.0], &[1.0, 2.0]), None);
    }
}
