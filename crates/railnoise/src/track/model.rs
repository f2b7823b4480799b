//! Every track model as the frequency-domain interaction of eq. (9) sees it: its vertical point
//! receptance α^R at the contact.

use num_complex::Complex64;

use crate::track::RationalReceptance;
use crate::track::TrackParameters;
use crate::track::TrackStateSpace;

/// A track for the frequency domain.
///
/// α^R is rail displacement per unit force, both positive downwards [m/N], e^{iωt}: the
/// contact force f (positive in compression) moves the rail down by α^R f.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum TrackReceptance {
    /// The rational receptance of eq. (7): the Fig. 6 fit or any fit.
    Rational(RationalReceptance),
    /// A state-space realisation, as the time-domain model holds it (eq. 8b).
    StateSpace(TrackStateSpace),
    /// The exact receptance of the continuously supported rail (Fig. 5, Table 1).
    Continuous(TrackParameters),
}

impl TrackReceptance {
    /// α^R [m/N] at angular frequency `omega` [rad/s].
    ///
    /// A state space evaluated exactly on one of its poles (impossible for a stable track at
    /// real frequency) gives NaN.
    pub fn receptance(&self, omega: f64) -> Complex64 {
        match self {
            TrackReceptance::Rational(track) => track.receptance(omega),
            TrackReceptance::StateSpace(track) => track
                .receptance(omega)
                .unwrap_or(Complex64::new(f64::NAN, f64::NAN)),
            TrackReceptance::Continuous(track) => {
                track.point_receptance(omega / std::f64::consts::TAU)
            }
        }
    }
}

impl From<RationalReceptance> for TrackReceptance {
    fn from(track: RationalReceptance) -> Self {
        TrackReceptance::Rational(track)
    }
}

impl From<TrackParameters> for TrackReceptance {
    fn from(track: TrackParameters) -> Self {
        TrackReceptance::Continuous(track)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_forms_of_one_receptance_agree() {
        let rational = RationalReceptance::wu_thompson_2002();
        let space = TrackReceptance::StateSpace(rational.state_space());
        let exact = TrackReceptance::from(TrackParameters::table_1());
        let omega = std::f64::consts::TAU * 800.0;
        let direct = TrackReceptance::from(rational).receptance(omega);
        assert!((space.receptance(omega) - direct).norm() < 1e-12 * direct.norm());
        // Fig. 6: the fit follows the exact receptance to a fraction of a decibel at 800 Hz.
        let ratio = (exact.receptance(omega) / direct).norm();
        assert!((20.0 * ratio.log10()).abs() < 2.0, "{ratio}");
    }
}
