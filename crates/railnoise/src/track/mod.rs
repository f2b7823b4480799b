//! Track dynamics at the contact point (section 3.2).
//!
//! The time-domain model needs the track only through its point receptance. It is computed
//! exactly for the continuously supported rail of Fig. 5 ([`TrackParameters`]), represented by
//! the rational function of eq. (7) ([`RationalReceptance`]), fitted to the exact receptance
//! ([`fit_track`], [`fit_receptance`]) and realised as the state space of eq. (8b) ([`TrackStateSpace`]).
//! [`track_decay_rate`] and [`wave_decay_rate`] give the decay rates along the rail; [`TrackReceptance`] is any of these receptances in
//! the frequency domain. For the noise stage, [`track_vibration`] integrates the squared rail and
//! sleeper response along the track in closed form, and [`CoupledTrack`] adds lateral bending and
//! torsion of the rail, giving the 2 × 2 receptance at a contact point on the head
//! (`docs/track-vibration.md`).

mod accuracy;
mod continuous;
mod decay;
mod fit;
mod lateral;
mod log_fit;
mod modal_form;
mod model;
mod rational;
mod state_space;
mod vector_fitting;
mod vibration;

pub use accuracy::{mismatch, Mismatch};
pub use continuous::{BeamTheory, Foundation, RailWaves, TrackParameters};
pub use decay::{decay_rate_from_responses, track_decay_rate, wave_decay_rate, EN_15461_POSITIONS};
pub use fit::{
    fit_receptance, fit_track, FitBand, FitCriterion, FitOptions, FitReport, RationalFit,
};
pub use lateral::{
    ContactPoint, CoupledTrack, LateralParameters, TorsionWave, TrackWaves,
    UIC60_CENTROID_ABOVE_SHEAR_CENTRE, UIC60_FOOT_WIDTH, UIC60_HEAD_ABOVE_SHEAR_CENTRE,
    UIC60_LATERAL_SECOND_MOMENT, UIC60_LATERAL_SHEAR_COEFFICIENT, UIC60_POLAR_MOMENT,
    UIC60_TORSION_CONSTANT,
};
pub use modal_form::modal_state_space;
pub use model::TrackReceptance;
pub use rational::RationalReceptance;
pub use state_space::TrackStateSpace;
pub use vibration::{
    propagating_wave_estimate, single_wave_estimate, track_vibration, wave_sum_squared_integral,
    TrackVibration,
};
