//! The directional line source of a traffic flow (Annex II 2.3.1, eqs. 2.3.1–2.3.5).

use serde::Serialize;

use crate::cnossos::bands::{energy, level, octave_levels, BandLevels, BANDS, OCTAVES};
use crate::cnossos::directivity::{horizontal, vertical_aerodynamic_b, vertical_source_a, Angles};
use crate::cnossos::sources::{vehicle_power, Operation, Track, Vehicle, VehiclePower};
use crate::cnossos::tables::SourceHeight;
use crate::cnossos::Coefficients;
use crate::error::Result;

/// The directional sound power per metre of the source line at both heights,
/// L'_W,eq,line(ψ, φ) per one-third-octave band [dB re 1 pW/m]; −∞ where silent.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LineEmission {
    /// [source A, source B], 50 Hz … 10 kHz.
    pub third_octaves: [BandLevels; 2],
}

impl LineEmission {
    /// The one-third-octave levels at one height [dB re 1 pW/m].
    pub fn third_octaves(&self, height: SourceHeight) -> &BandLevels {
        &self.third_octaves[height.index()]
    }

    /// The octave levels 63 Hz … 8 kHz at one height (Annex II 2.3.1) [dB re 1 pW/m].
    pub fn octaves(&self, height: SourceHeight) -> [f64; OCTAVES] {
        octave_levels(self.third_octaves(height))
    }

    /// The total over the eight octaves 63 Hz … 8 kHz at one height, unweighted
    /// [dB re 1 pW/m]: the energy sum of [`LineEmission::octaves`], the workbook's
    /// `lw_total` (the 50 Hz and 10 kHz bands lie outside the octaves and are not in it).
    pub fn total(&self, height: SourceHeight) -> f64 {
        crate::cnossos::bands::energy_sum(&self.octaves(height))
    }
}

/// The directional sound power per vehicle L_W,0,dir(ψ, φ) at [A, B] (eq. 2.3.5)
/// [dB re 1 pW].
///
/// At A: rolling (with impact and squeal), traction and aerodynamic noise take the horizontal
/// dipole (eq. 2.3.15) and the vertical directivity of A (eq. 2.3.16, in the edition of the
/// coefficient set); the bridge noise of the text in force is added without directivity. At B:
/// traction noise takes the horizontal directivity only, aerodynamic noise also eq. 2.3.17.
pub fn directional_power(
    power: &VehiclePower,
    angles: Angles,
    coefficients: Coefficients,
) -> [BandLevels; 2] {
    let hor = horizontal(angles.horizontal);
    let ver_a = vertical_source_a(angles.vertical, coefficients.vertical_directivity());
    let ver_aero_b = vertical_aerodynamic_b(angles.vertical);
    let a = std::array::from_fn(|i| {
        let directed = energy(power.rolling[i])
            + energy(power.traction[0][i])
            + energy(power.aerodynamic[0][i]);
        level(energy(level(directed) + hor + ver_a[i]) + energy(power.bridge[i]))
    });
    let b = std::array::from_fn(|i| {
        level(
            energy(power.traction[1][i] + hor) + energy(power.aerodynamic[1][i] + hor + ver_aero_b),
        )
    });
    [a, b]
}

/// One vehicle type of a traffic flow and how it runs.
#[derive(Debug, Clone, Copy)]
pub struct Flow<'a> {
    /// The vehicle type.
    pub vehicle: &'a Vehicle,
    /// Its speed and flow, or its idling.
    pub operation: Operation,
}

/// The directional line source of a traffic on a track section (eqs. 2.3.1, 2.3.2, 2.3.4):
/// for each vehicle type, L_W,0,dir plus its line-density term, summed in energy over the
/// types, at both heights.
///
/// # Errors
/// As for [`vehicle_power`] and [`Operation::density_db`], for the first flow that fails.
pub fn line_emission(
    traffic: &[Flow<'_>],
    track: &Track,
    angles: Angles,
    coefficients: Coefficients,
) -> Result<LineEmission> {
    let mut sums = [[0.0; BANDS]; 2];
    for flow in traffic {
        let power = vehicle_power(flow.vehicle, track, &flow.operation, coefficients)?;
        let density = flow.operation.density_db()?;
        for (sum, directed) in sums
            .iter_mut()
            .zip(directional_power(&power, angles, coefficients))
        {
            for (s, d) in sum.iter_mut().zip(directed) {
                *s += energy(d + density);
            }
        }
    }
    Ok(LineEmission {
        third_octaves: sums.map(|sum| sum.map(level)),
    })
}
