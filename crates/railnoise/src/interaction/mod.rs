//! The wheel/rail interaction: in the time domain (section 4, eq. 8) and, linearised, in the
//! frequency domain (eq. 9).
//!
//! [`CoupledSystem`] joins a wheel, the contact spring and the track; [`simulate`] runs it over
//! a [`WheelTrajectory`](crate::geometry::WheelTrajectory) at a speed and returns an
//! [`ImpactResponse`]: the [`ImpactSummary`] and, if asked, the [`TimeHistory`].
//! [`LinearInteraction`] is eq. (9): the contact force and the wheel and rail responses to a
//! roughness spectrum, for any wheel and track model.

mod balance;
mod coupled;
mod decay_step;
mod hermite;
mod kernel;
mod monitor;
mod quadratic;
mod revolution;

mod history;
mod linear;
mod settle;
mod simulate;
mod summary;
mod system;
mod tail;
mod time_step;
mod work;

pub use coupled::{ContactReceptances, CoupledResponse, Receptance2};
pub use decay_step::LONG_STEP_FORCE_FLOOR;
pub use history::{InputKink, TimeHistory};
pub use linear::{LinearInteraction, LinearResponse, Receptances};
pub use settle::{CLOSED_FORM_TAIL_FRACTION, LINEAR_TAIL_FRACTION, SETTLED_FORCE_FRACTION};
pub use simulate::{simulate, ImpactResponse, Revolutions, SimulationOptions, Simulator};
pub use summary::{ContactLoss, Impact, ImpactSummary};
pub use system::{CoupledSystem, MAX_TRACK_ORDER};
pub use tail::SettledTail;
pub use time_step::{
    automatic_time_step, stability_limit, StabilityLimit, PEAK_ERROR_CONSTANT,
    PEAK_FORCE_TOLERANCE, STEP_PER_INVERSE_OMEGA,
};
pub use work::{
    fft_friendly_count, WorkEstimate, DEFAULT_MAX_STEPS, MAX_STEPS_CEILING,
    MIN_STEPS_PER_REVOLUTION,
};
