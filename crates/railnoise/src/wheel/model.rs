//! Every wheel model as the frequency-domain interaction of eq. (9) sees it: its point
//! receptance α^W at the contact, vertical.

use num_complex::Complex64;

use crate::wheel::LumpedWheel;
use crate::wheel::{ContactDirection, ModalWheel};

/// A wheel for the frequency domain.
///
/// α^W is displacement per unit force in the force's own direction [m/N], e^{iωt}: for a
/// lumped chain at its contact mass (the force pushing it up, the displacement up), for a
/// modal wheel radial–radial at the contact point (radial is vertical there). Either way the
/// contact force f on the wheel, positive in compression (upwards), moves the wheel's contact
/// point down by −α^W f.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum WheelModel {
    /// A chain of masses, springs and dampers (Figs. 7 and 15, user chains).
    Lumped(LumpedWheel),
    /// A wheel described by its modes (the FE model or imported modes).
    Modal(ModalWheel),
}

impl WheelModel {
    /// α^W [m/N] at angular frequency `omega` [rad/s].
    pub fn receptance(&self, omega: f64) -> Complex64 {
        match self {
            WheelModel::Lumped(wheel) => wheel.receptance(omega),
            WheelModel::Modal(wheel) => {
                wheel.receptance(omega, ContactDirection::Radial, ContactDirection::Radial)
            }
        }
    }
}

impl From<LumpedWheel> for WheelModel {
    fn from(wheel: LumpedWheel) -> Self {
        WheelModel::Lumped(wheel)
    }
}

impl From<ModalWheel> for WheelModel {
    fn from(wheel: ModalWheel) -> Self {
        WheelModel::Modal(wheel)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lumped_model_is_its_chain() {
        let wheel = LumpedWheel::two_mass();
        let model = WheelModel::from(wheel.clone());
        assert_eq!(model.receptance(3000.0), wheel.receptance(3000.0));
    }
}
