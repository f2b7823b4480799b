//! railnoise: impact forces and noise from railway wheel flats.
//!
//! The model of Wu & Thompson, "A hybrid model for the noise generation due to railway wheel
//! flats" (J. Sound Vib. 251(1), 2002), as a chain:
//!
//! 1. [`geometry`]: defect geometry → wheel-centre trajectory x₀(z₀) (eqs. 1–6, Appendix A);
//! 2. [`track`]: track point receptance, rational fit (eq. 7) → state space (eq. 8b);
//! 3. [`wheel`]: lumped wheel models (Figs. 7 and 15) and the modal wheel of section 6.2
//!    from an axisymmetric finite-element model;
//! 4. [`contact`]: Hertzian contact with loss of contact (eq. 8c), linearised for eq. (9);
//! 5. [`interaction`]: the coupled system of eq. (8) integrated over a wheel revolution, and
//!    the linear frequency-domain interaction of eq. (9), vertical and in its 2 × 2
//!    vertical/lateral form;
//! 6. [`spectrum`]: the force of a revolution as a line spectrum, one-third octaves, dB;
//! 7. [`roughness`]: the equivalent roughness of eq. (10), the input of a noise model;
//! 8. [`hybrid`]: the hybrid method checked against direct integration (section 5.3);
//! 9. [`radiation`]: radiation efficiencies of the rail, sleeper and wheel by boundary elements;
//! 10. [`vibration`]: the bodies' responses to the contact force and their sound power (the
//!     finite-element wheel so far);
//! 11. [`cnossos`]: the railway emission of CNOSSOS-EU (Directive 2002/49/EC Annex II 2.3), the
//!     method of European noise maps, beside the physical model.
//!
//! [`study`] is the pipeline every front end calls (a case → response → spectra → levels, sweeps
//! over speeds and loads, the hybrid check); [`paper`] holds the paper's cases; [`scenario`]
//! reads scenario files.
//!
//! ```
//! use railnoise::contact::HertzContact;
//! use railnoise::geometry::{Defect, ParabolicFlat, WheelTrajectory};
//! use railnoise::interaction::{simulate, CoupledSystem, LinearInteraction, SimulationOptions};
//! use railnoise::roughness::ImpactSpectra;
//! use railnoise::spectrum::bands_between;
//! use railnoise::track::RationalReceptance;
//! use railnoise::wheel::LumpedWheel;
//!
//! // The paper's new 2 mm flat at 100 kN and 80 km/h (sections 4.3 and 6.1).
//! let radius = 0.46;
//! let flat = ParabolicFlat::new_flat(Some(2e-3), Some(0.086), radius)?;
//! let trajectory = WheelTrajectory::single(Defect::NewFlat(flat), radius)?;
//! let track = RationalReceptance::wu_thompson_2002().state_space();
//! let system = CoupledSystem::new(LumpedWheel::two_mass(), track, HertzContact::default(), 100e3)?;
//! let speed = 80.0 / 3.6;
//! let response = simulate(&system, &trajectory, speed, &SimulationOptions::default())?;
//! let history = response.history.expect("recorded by default");
//! let interaction = LinearInteraction::of_system(&system)?;
//! let spectra = ImpactSpectra::new(&history, speed, radius, &interaction, &bands_between(20.0, 5000.0))?;
//! let overall = spectra.overall();
//! // Contact is lost twice: the equivalent roughness lies below the input x₀.
//! assert!(overall.equivalent_roughness_db < overall.trajectory_db - 3.0);
//! # Ok::<(), railnoise::Error>(())
//! ```

pub mod cnossos;
pub mod contact;
mod error;
pub mod geometry;
pub mod hybrid;
pub mod interaction;
pub mod noise;
pub mod paper;
pub mod radiation;
pub mod roughness;
pub mod scenario;
pub mod spectrum;
pub mod study;
pub mod track;
pub mod units;
pub mod vibration;
pub mod wheel;

pub use error::{Error, Result};
