//! Wheel models (sections 3.3, 5.3 and 6.2).
//!
//! [`LumpedWheel`] covers the two-mass wheel of Fig. 7, the three-mass simplified modal wheel
//! of Fig. 15 and any user chain. [`ModalWheel`] is a wheel described by its modes at the contact
//! point (eq. 9 needs only the wheel receptance α^W); [`fe`] computes such modes from an
//! axisymmetric finite-element model of the wheel cross-section, as TWINS does for the noise
//! calculation of section 6.2. [`WheelModel`] is any of them in the frequency domain.

pub mod fe;
mod lumped;
mod modal;
mod model;

pub use lumped::{LumpedWheel, MAX_MASSES};
pub use modal::{
    ContactDirection, ContactShape, DampingRule, ModalWheel, ModeFamily, WheelMode, MAX_MODE_SHAPE,
    MAX_NATURAL_FREQUENCY_HZ,
};
pub use model::WheelModel;
