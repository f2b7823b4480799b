//! Track dynamics at the contact point (section 3.2).
//!
//! The time-domain model needs the track only through its point receptance. It is computed
//! exactly for the continuously supported rail of Fig. 5 ([`TrackParameters`]), represented by
//! the rational function of eq. (7) ([`RationalReceptance`]), fitted to the exact receptance
//! ([`fit_track`], [`fit_receptance`]) and realised as the state space of eq. (8b) ([`TrackStateSpace`]).
//! [`decay`] gives the decay rates along the rail; [`TrackReceptance`] is any of these receptances in
//! the frequency domain.

pub mod accuracy;
pub mod continuous;
pub mod decay;
pub mod fit;
mod log_fit;
pub mod modal_form;
pub mod model;
pub mod rational;
pub mod state_space;
mod vector_fitting;

pub use accuracy::{mismatch, Mismatch};
pub use continuous::{BeamTheory, Foundation, TrackParameters};
pub use fit::{
    fit_receptance, fit_track, FitBand, FitCriterion, FitOptions, FitReport, RationalFit,
};
pub use model::TrackReceptance;
pub use rational::RationalReceptance;
pub use state_space::TrackStateSpace;
