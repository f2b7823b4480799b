//! A vehicle's rolling noise per vehicle, as the physical model's outputs set it beside their
//! own: through the track and the vehicle, the joints' part, the total with any bridge, and
//! the share of one wheel and one rail.

use serde::Serialize;

use crate::cnossos::bands::{energy, level, BandLevels};
use crate::cnossos::{vehicle_power, Coefficients, Operation, Track, Vehicle};
use crate::error::Result;

/// Rolling noise per vehicle L_W,0 at one speed [dB re 1 pW], source A.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RollingEmission {
    /// Through the track (eq. 2.3.8).
    pub track: BandLevels,
    /// Through the vehicle (eq. 2.3.9).
    pub vehicle: BandLevels,
    /// The joints' part: the rolling noise less that of the same track welded (−∞ without
    /// joints).
    pub impact: BandLevels,
    /// Rolling noise and any bridge noise.
    pub total: BandLevels,
    /// The total's share of one wheel and one rail, L_W,0 − 10 lg 2N_a: beside the physical
    /// model's one wheel and its track.
    pub per_wheel_and_rail: BandLevels,
}

/// The rolling noise of `vehicle` on `track` at speed V [m/s].
///
/// # Errors
/// Those of [`vehicle_power`].
pub fn rolling_emission(
    vehicle: &Vehicle,
    track: &Track,
    speed: f64,
    coefficients: Coefficients,
) -> Result<RollingEmission> {
    let operation = Operation::Constant { speed, flow: 1.0 };
    let power = vehicle_power(vehicle, track, &operation, coefficients)?;
    let joints = match track.impact {
        Some(_) => {
            let welded = Track {
                impact: None,
                ..track.clone()
            };
            let smooth = vehicle_power(vehicle, &welded, &operation, coefficients)?;
            std::array::from_fn(|i| {
                level((energy(power.rolling[i]) - energy(smooth.rolling[i])).max(0.0))
            })
        }
        None => [f64::NEG_INFINITY; crate::cnossos::BANDS],
    };
    let total: BandLevels =
        std::array::from_fn(|i| level(energy(power.rolling[i]) + energy(power.bridge[i])));
    let share = level(2.0 * f64::from(vehicle.axles));
    Ok(RollingEmission {
        track: power.track,
        vehicle: power.vehicle,
        impact: joints,
        per_wheel_and_rail: total.map(|l| l - share),
        total,
    })
}
