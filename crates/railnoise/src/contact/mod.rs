//! The wheel/rail contact (section 3.1, eq. 8c): the Hertz law, its constant and contact
//! ellipse from the contact geometry, its linearisation for eq. (9), and the choice of force law
//! in the time domain.

mod elliptic;
mod hertz;
mod law;

pub use elliptic::complete_integrals;
pub use hertz::{contact_half_length, ContactGeometry, HertzContact, HertzMethod};
pub use law::ContactLaw;
