//! The hybrid method checked against direct integration (section 5.3, Figs. 14, 16 and 17).
//!
//! For a wheel of interest that the time-domain model can carry (the three-mass simplified
//! modal wheel of Fig. 15), the wheel velocity at the contact point is found twice:
//!
//! * **direct**: the time-domain model of eq. (8) with that wheel;
//! * **hybrid**: the time-domain model with the simple wheel of Fig. 7 gives a contact force;
//!   eq. (10) with the simple wheel's receptances turns it into an equivalent roughness; eq. (9)
//!   with the wheel of interest gives its response.
//!
//! The simple wheel's own velocity ("two-mass", before correction) shows how much the hybrid
//! route changes. Both routes use the same track state space and contact, so that they differ
//! only where the contact is not linear.
//!
//! **Settling.** A line spectrum assumes the response periodic over one revolution. Rolling on
//! the rail, the three-mass wheel's 1.7 kHz mode decays with a time constant of 11–23 ms
//! (25–100 kN; free of the rail it would ring for a second), not negligible against a
//! revolution of 65 ms at 160 km/h. So each run integrates revolutions until the state at the
//! end of one matches its start to [`PERIODIC_TOLERANCE`] of its range (at least two, the
//! first starting from rest), and the spectra are those of the last revolution.

use serde::{Deserialize, Serialize};

use crate::contact::HertzContact;
use crate::error::Result;
use crate::geometry::WheelTrajectory;
use crate::interaction::{
    simulate, CoupledSystem, ImpactResponse, LinearInteraction, Revolutions, SimulationOptions,
};
use crate::roughness::equivalent_roughness;
use crate::spectrum::{Band, BandLevel, LineSpectrum, Reference};
use crate::track::RationalReceptance;
use crate::wheel::LumpedWheel;

/// Largest relative change of the state over the last revolution that counts as periodic.
pub const PERIODIC_TOLERANCE: f64 = 1e-4;

/// Most revolutions integrated before a run counts as not periodic.
pub const MAX_REVOLUTIONS: usize = 8;

/// The models of the comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct HybridModels {
    /// The simple wheel of the hybrid route's time-domain run (Fig. 7).
    pub simple_wheel: LumpedWheel,
    /// The wheel of interest, integrated directly and reached by the hybrid route (Fig. 15).
    pub modal_wheel: LumpedWheel,
    /// The Hertz contact (eq. 8c), linearised at the static load for eqs. (9) and (10).
    pub contact: HertzContact,
    /// The track (eq. 7).
    pub track: RationalReceptance,
}

/// One case: defects on the wheel, a load and a speed.
#[derive(Debug, Clone, PartialEq)]
pub struct HybridCase {
    /// Label for tables, e.g. `new flat 2 mm, 50 kN, 80 km/h`.
    pub label: String,
    /// The defects around the wheel.
    pub trajectory: WheelTrajectory,
    /// Static wheel load W \[N\].
    pub static_load: f64,
    /// Train speed V [m/s].
    pub speed: f64,
    /// Revolutions of each run; [`HybridCase::PERIODIC`] unless a scenario says otherwise.
    pub revolutions: Revolutions,
    /// The RK4 step of both runs \[s\]; `None` for the automatic step.
    pub time_step: Option<f64>,
    /// Most RK4 steps of each run.
    pub max_steps: u64,
}

impl HybridCase {
    /// Until the state repeats to [`PERIODIC_TOLERANCE`], at most [`MAX_REVOLUTIONS`]: the
    /// settling the comparison needs (module documentation).
    pub const PERIODIC: Revolutions = Revolutions::UntilPeriodic {
        tolerance: PERIODIC_TOLERANCE,
        max: MAX_REVOLUTIONS,
    };
}

/// Wheel velocity at the contact in one band, by the three routes [(m/s)²].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HybridBand {
    /// The band.
    pub band: Band,
    /// Direct time-domain integration with the wheel of interest.
    pub direct: BandLevel,
    /// The hybrid route.
    pub hybrid: BandLevel,
    /// The simple wheel's own velocity, before the correction.
    pub two_mass: BandLevel,
}

impl HybridBand {
    /// Direct level [dB re 1e-9 m/s].
    pub fn direct_db(&self) -> f64 {
        self.direct.level_db(Reference::Velocity)
    }

    /// Hybrid level [dB re 1e-9 m/s].
    pub fn hybrid_db(&self) -> f64 {
        self.hybrid.level_db(Reference::Velocity)
    }

    /// Simple-wheel level [dB re 1e-9 m/s].
    pub fn two_mass_db(&self) -> f64 {
        self.two_mass.level_db(Reference::Velocity)
    }

    /// Error of the hybrid method, direct − hybrid \[dB\] (Fig. 17).
    pub fn error_db(&self) -> f64 {
        self.direct_db() - self.hybrid_db()
    }

    /// Correction the hybrid method applies, hybrid − two-mass \[dB\] (Fig. 16).
    pub fn correction_db(&self) -> f64 {
        self.hybrid_db() - self.two_mass_db()
    }
}

/// The comparison for one case.
#[derive(Debug, Clone, PartialEq)]
pub struct HybridComparison {
    /// The case's label.
    pub label: String,
    /// The bands, lowest first.
    pub bands: Vec<HybridBand>,
    /// Revolutions integrated in the direct run and in the simple-wheel run.
    pub revolutions: [usize; 2],
    /// Relative change of the state over the last revolution, direct and simple-wheel run
    /// (None for a run of one revolution).
    pub periodic_change: [Option<f64>; 2],
}

/// The worst bands of a comparison over a frequency range (section 5.3 judges 25–5000 Hz).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HybridWorstBands {
    /// Largest |direct − hybrid| \[dB\].
    pub largest_error_db: f64,
    /// Nominal frequency of its band \[Hz\].
    pub largest_error_band_hz: f64,
    /// Largest correction hybrid − simple wheel \[dB\].
    pub largest_correction_db: f64,
    /// Nominal frequency of its band \[Hz\].
    pub largest_correction_band_hz: f64,
    /// Most revolutions either run integrated.
    pub revolutions: usize,
}

impl HybridComparison {
    /// The worst bands with nominal frequencies in `[low, high]` \[Hz\] that hold a harmonic;
    /// `None` when none does.
    pub fn worst_bands(&self, low_hz: f64, high_hz: f64) -> Option<HybridWorstBands> {
        let in_range = self.bands.iter().filter(|b| {
            b.band.nominal >= low_hz && b.band.nominal <= high_hz && b.error_db().is_finite()
        });
        let worst = in_range
            .clone()
            .max_by(|a, b| a.error_db().abs().total_cmp(&b.error_db().abs()))?;
        let correction = in_range.max_by(|a, b| a.correction_db().total_cmp(&b.correction_db()))?;
        Some(HybridWorstBands {
            largest_error_db: worst.error_db().abs(),
            largest_error_band_hz: worst.band.nominal,
            largest_correction_db: correction.correction_db(),
            largest_correction_band_hz: correction.band.nominal,
            revolutions: self.revolutions[0].max(self.revolutions[1]),
        })
    }
}

/// Runs one case and compares the routes in the given bands.
///
/// # Errors
/// A failing run (including no periodic state within [`MAX_REVOLUTIONS`]); a band above the
/// Nyquist frequency of a run's step.
pub fn hybrid_check(
    models: &HybridModels,
    case: &HybridCase,
    bands: &[Band],
) -> Result<HybridComparison> {
    let system = |wheel: &LumpedWheel| {
        CoupledSystem::new(
            wheel.clone(),
            models.track.state_space(),
            models.contact,
            case.static_load,
        )
    };
    let (direct_system, simple_system) =
        (system(&models.modal_wheel)?, system(&models.simple_wheel)?);
    let options = SimulationOptions {
        revolutions: case.revolutions,
        time_step: case.time_step,
        max_steps: case.max_steps,
        ..SimulationOptions::default()
    };
    let period = case.trajectory.circumference() / case.speed;
    let upper_limit = bands.iter().map(|b| b.upper).fold(0.0, f64::max);
    let run = |system: &CoupledSystem| -> Result<(ImpactResponse, LineSpectrum, LineSpectrum)> {
        let response = simulate(system, &case.trajectory, case.speed, &options)?;
        let history = response.history.as_ref().expect("the history is recorded");
        let spectrum = |samples: &[f64]| -> Result<LineSpectrum> {
            Ok(
                LineSpectrum::from_periodic_record(samples, history.time_step(), period)?
                    .truncated(upper_limit),
            )
        };
        let velocity = spectrum(&history.wheel_velocity)?;
        let force = spectrum(&history.contact_force)?;
        Ok((response, velocity, force))
    };
    let (direct, direct_velocity, _) = run(&direct_system)?;
    let (simple, simple_velocity, simple_force) = run(&simple_system)?;
    let roughness = equivalent_roughness(
        &simple_force,
        &LinearInteraction::of_system(&simple_system)?,
    );
    let hybrid_velocity = LinearInteraction::of_system(&direct_system)?
        .response(&roughness)
        .wheel_velocity;
    let direct_levels = direct_velocity.band_levels(bands)?;
    let hybrid_levels = hybrid_velocity.band_levels(bands)?;
    let simple_levels = simple_velocity.band_levels(bands)?;
    Ok(HybridComparison {
        label: case.label.clone(),
        bands: bands
            .iter()
            .enumerate()
            .map(|(i, &band)| HybridBand {
                band,
                direct: direct_levels[i],
                hybrid: hybrid_levels[i],
                two_mass: simple_levels[i],
            })
            .collect(),
        revolutions: [direct.revolutions, simple.revolutions],
        periodic_change: [direct.periodic_change, simple.periodic_change],
    })
}
