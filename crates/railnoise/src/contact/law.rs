//! Which force law the contact spring follows in the time domain.

use serde::{Deserialize, Serialize};

use crate::contact::HertzContact;
use crate::error::Result;
use crate::units::{require_positive, Unit};

/// The force law of the contact spring, both with loss of contact (f = 0 for δ ≤ 0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
#[non_exhaustive]
pub enum ContactLaw {
    /// Eq. (8c): f = C_H δ^{3/2}.
    Hertz(HertzContact),
    /// A linear spring f = k δ: the contact of eq. (9) in the time domain. With an input small
    /// enough that contact is never lost, the time-domain model is then linear and must agree
    /// with the frequency-domain one.
    Linear {
        /// Stiffness k [N/m], typically k_H at the static load
        /// ([`HertzContact::linearised_stiffness`]).
        stiffness: f64,
    },
}

impl ContactLaw {
    /// The Hertz contact, for the Hertz law.
    pub fn hertz(&self) -> Option<&HertzContact> {
        match self {
            ContactLaw::Hertz(hertz) => Some(hertz),
            ContactLaw::Linear { .. } => None,
        }
    }

    /// Checks the law's parameters.
    ///
    /// # Errors
    /// A non-positive or non-finite linear stiffness.
    pub fn validate(&self) -> Result<()> {
        match *self {
            ContactLaw::Hertz(hertz) => HertzContact::new(hertz.constant).map(|_| ()),
            ContactLaw::Linear { stiffness } => {
                require_positive("linear_stiffness", stiffness, Unit::N_PER_M)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_linear_spring_needs_a_positive_stiffness() {
        assert!(ContactLaw::Hertz(HertzContact::default())
            .validate()
            .is_ok());
        assert!(ContactLaw::Linear { stiffness: 1e9 }.validate().is_ok());
        let err = ContactLaw::Linear { stiffness: 0.0 }
            .validate()
            .unwrap_err();
        assert!(err.to_string().contains("linear_stiffness"), "{err}");
    }
}
