//! What the noise model gives per band: powers, forces and velocities, and their
//! A-weighted totals.

use serde::Serialize;

use crate::spectrum::{a_weighting_db, level_db, Band, Reference};

/// Sound power per component in one band \[W\].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct BandPower {
    /// Nominal band frequency \[Hz\].
    pub band_hz: f64,
    /// The wheel, whole surface motion.
    pub wheel: f64,
    /// The wheel's axial surface motion alone.
    pub wheel_axial: f64,
    /// The wheel's radial surface motion alone.
    pub wheel_radial: f64,
    /// The rail's vertical motion.
    pub rail_vertical: f64,
    /// The rail's lateral motion.
    pub rail_lateral: f64,
    /// The sleepers.
    pub sleeper: f64,
}

impl BandPower {
    /// Wheel, rail and sleepers together \[W\] (the wheel's whole motion; the rail's two
    /// directions radiate incoherently).
    pub fn total(&self) -> f64 {
        self.wheel + self.rail_vertical + self.rail_lateral + self.sleeper
    }

    /// The components in the order wheel, wheel axial, wheel radial, rail vertical, rail
    /// lateral, sleeper.
    pub fn components(&self) -> [f64; 6] {
        [
            self.wheel,
            self.wheel_axial,
            self.wheel_radial,
            self.rail_vertical,
            self.rail_lateral,
            self.sleeper,
        ]
    }

    pub(super) fn from_components(band_hz: f64, c: [f64; 6]) -> BandPower {
        BandPower {
            band_hz,
            wheel: c[0],
            wheel_axial: c[1],
            wheel_radial: c[2],
            rail_vertical: c[3],
            rail_lateral: c[4],
            sleeper: c[5],
        }
    }
}

/// Power, force and velocities in one band for a roughness of band mean square R_b².
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct BandResponse {
    /// Sound power per component \[W\].
    pub power: BandPower,
    /// Contact-force mean square, vertical and lateral \[N²\].
    pub force: [f64; 2],
    /// Wheel velocity mean square at the contact, vertical and lateral [m²/s²].
    pub wheel_velocity: [f64; 2],
    /// Rail-head velocity mean square at the contact, vertical and lateral [m²/s²].
    pub rail_velocity: [f64; 2],
    /// Sleeper velocity mean square under the contact [m²/s²].
    pub sleeper_velocity: f64,
}

impl BandResponse {
    /// From the band means per unit roughness amplitude (powers first, in
    /// [`BandPower::components`]' order) and the band's roughness mean square R_b² [m²]: a
    /// power takes 2 R_b² its mean (amplitude² = 2 × rms²), a mean square R_b² its mean.
    pub(super) fn from_means(band_hz: f64, roughness: f64, means: &[f64; 13]) -> BandResponse {
        let power: [f64; 6] = std::array::from_fn(|i| 2.0 * roughness * means[i]);
        let square = |i: usize| roughness * means[i];
        BandResponse {
            power: BandPower::from_components(band_hz, power),
            force: [square(6), square(7)],
            wheel_velocity: [square(8), square(9)],
            rail_velocity: [square(10), square(11)],
            sleeper_velocity: square(12),
        }
    }
}

/// A-weighted sound power levels of a spectrum [dB(A) re 1 pW]: each band weighted at its
/// exact centre ([`a_weighting_db`]), the bands summed as energy.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SoundPowerLevels {
    /// Wheel, rail and sleepers.
    pub total: f64,
    /// The wheel.
    pub wheel: f64,
    /// The wheel's axial motion alone.
    pub wheel_axial: f64,
    /// The wheel's radial motion alone.
    pub wheel_radial: f64,
    /// The rail, vertical and lateral.
    pub rail: f64,
    /// The rail's vertical motion.
    pub rail_vertical: f64,
    /// The rail's lateral motion.
    pub rail_lateral: f64,
    /// The sleepers.
    pub sleeper: f64,
}

impl SoundPowerLevels {
    /// The levels of `powers`, whose bands are `bands` (the same order).
    pub fn a_weighted(bands: &[Band], powers: &[BandPower]) -> SoundPowerLevels {
        let sum = |pick: &dyn Fn(&BandPower) -> f64| {
            let weighted: f64 = bands
                .iter()
                .zip(powers)
                .map(|(band, p)| pick(p) * 10f64.powf(a_weighting_db(band.centre) / 10.0))
                .sum();
            level_db(weighted, Reference::Power)
        };
        SoundPowerLevels {
            total: sum(&BandPower::total),
            wheel: sum(&|p| p.wheel),
            wheel_axial: sum(&|p| p.wheel_axial),
            wheel_radial: sum(&|p| p.wheel_radial),
            rail: sum(&|p| p.rail_vertical + p.rail_lateral),
            rail_vertical: sum(&|p| p.rail_vertical),
            rail_lateral: sum(&|p| p.rail_lateral),
            sleeper: sum(&|p| p.sleeper),
        }
    }
}
