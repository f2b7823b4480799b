//! The wheel/rail contact (section 3.1, eq. 8c): the Hertz law, its constant and contact
//! ellipse from the contact geometry, its linearisation for eq. (9), the choice of force law in
//! the time domain, the contact filter of rolling noise ([`ContactFilter`]) and the lateral
//! contact stiffness ([`lateral_contact_stiffness`]).

mod elliptic;
mod filter;
mod hertz;
mod law;
mod tangential;

pub use elliptic::complete_integrals;
pub use filter::{
    analytic_filter, ContactFilter, ContactPatch, CNOSSOS_REFERENCE_LOAD,
    CNOSSOS_REFERENCE_WHEEL_RADIUS, CONTACT_FILTER_A3_CSV,
};
pub use hertz::{contact_half_length, ContactGeometry, HertzContact, HertzMethod};
pub use law::ContactLaw;
pub use tangential::lateral_contact_stiffness;
