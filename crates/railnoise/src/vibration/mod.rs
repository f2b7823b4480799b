//! Vibration of the radiating bodies under the contact force of the frequency-domain
//! interaction, and the sound power it radiates (section 6.2): so far the finite-element
//! wheel ([`wheel`]), its modes driven through their contact-point shapes and radiating by the
//! table ([`WheelRadiationTable`], computed by [`crate::study::wheel_radiation`]).

mod table;
pub mod wheel;

pub use table::{ModeKey, WheelRadiationRow, WheelRadiationTable, PRESET_RADIATION_JSON};
pub use wheel::{
    lumped_wheel_receptance, modal_velocities, wheel_receptance, WheelPower, WheelRadiator,
};
