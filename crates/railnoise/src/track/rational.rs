//! The rational track receptance of eq. (7) and its state-space form, eq. (8b).
//!
//! H(s) = (b₁ sᴺ⁻¹ + … + b_N) / (sᴺ + a₁ sᴺ⁻¹ + … + a_N), strictly proper, so that the state
//! space has no direct term. The paper's fit (Fig. 6) is N = 4; higher orders are accepted.

use faer::Mat;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::spectrum::lanes::{Lanes, LANES};
use crate::track::TrackStateSpace;
use crate::units::Unit;

/// A strictly proper rational point receptance of the track, eq. (7).
///
/// Coefficients are in SI with s in rad/s and H in m/N. The denominator is monic: its leading
/// 1 is not stored.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RationalReceptance {
    /// Numerator coefficients b₁ … b_N, highest power of s first.
    pub numerator: Vec<f64>,
    /// Denominator coefficients a₁ … a_N (monic, leading 1 omitted), highest power first.
    pub denominator: Vec<f64>,
}

impl RationalReceptance {
    /// The paper's fit to the Table 1 track, Fig. 6 caption.
    pub fn wu_thompson_2002() -> Self {
        RationalReceptance {
            numerator: crate::paper::FIG6_NUMERATOR.to_vec(),
            denominator: crate::paper::FIG6_DENOMINATOR.to_vec(),
        }
    }

    /// Builds a receptance from user coefficients, checking them.
    ///
    /// # Errors
    /// [`Error::Inconsistent`] when the numerator and denominator orders differ or the order is
    /// zero; [`Error::OutOfRange`] for a non-finite coefficient, a zero static receptance or
    /// poles that are not all in the left half-plane (an unstable track).
    pub fn new(numerator: Vec<f64>, denominator: Vec<f64>) -> Result<Self> {
        let receptance = RationalReceptance {
            numerator,
            denominator,
        };
        receptance.validate()?;
        Ok(receptance)
    }

    /// Order N of the denominator.
    pub fn order(&self) -> usize {
        self.denominator.len()
    }

    /// Checks the coefficients; see [`RationalReceptance::new`].
    ///
    /// # Errors
    /// As for [`RationalReceptance::new`].
    pub fn validate(&self) -> Result<()> {
        let n = self.denominator.len();
        if n == 0 || self.numerator.len() != n {
            return Err(Error::Inconsistent {
                message: format!(
                    "track receptance: numerator has {} coefficients and denominator {}; eq. (7) \
                     needs N of each (N >= 1, denominator monic with its leading 1 omitted)",
                    self.numerator.len(),
                    n
                ),
            });
        }
        for (name, list) in [
            ("numerator", &self.numerator),
            ("denominator", &self.denominator),
        ] {
            if let Some(bad) = list.iter().find(|c| !c.is_finite()) {
                return Err(Error::OutOfRange {
                    parameter: format!("{name}_si"),
                    value: *bad,
                    unit: Unit::NONE,
                    allowed: crate::error::Allowed::Finite,
                });
            }
        }
        let static_receptance = self.static_receptance();
        if !(static_receptance.is_finite() && static_receptance > 0.0) {
            return Err(Error::Inconsistent {
                message: format!(
                    "track receptance H(0) = b_N / a_N = {static_receptance:e} m/N: must be \
                     finite and > 0 (the track must deflect under a static load)"
                ),
            });
        }
        if let Some(pole) = self.poles()?.into_iter().find(|p| p.re >= 0.0) {
            return Err(Error::Inconsistent {
                message: format!(
                    "track receptance pole {:.6e} {:+.6e}i rad/s: must be in the left \
                     half-plane (Re < 0) for a stable, passive track",
                    pole.re, pole.im
                ),
            });
        }
        Ok(())
    }

    /// H(iω) [m/N] at angular frequency `omega` [rad/s].
    pub fn receptance(&self, omega: f64) -> Complex64 {
        let s = Complex64::new(0.0, omega);
        let numerator = self
            .numerator
            .iter()
            .fold(Complex64::new(0.0, 0.0), |acc, &b| acc * s + b);
        let denominator = self
            .denominator
            .iter()
            .fold(Complex64::new(1.0, 0.0), |acc, &a| acc * s + a);
        numerator / denominator
    }

    /// [`RationalReceptance::receptance`] at [`LANES`] angular frequencies at once, to the
    /// bit.
    #[inline(always)]
    pub(crate) fn receptance_lanes(&self, omega: &[f64; LANES]) -> Lanes {
        horner_lanes(0.0, &self.numerator, omega).div(&horner_lanes(1.0, &self.denominator, omega))
    }

    /// The first frequency \[Hz\] at which the track would give energy to the wheel rather than
    /// take it, with Im H / |H| there; `None` for a passive track.
    ///
    /// With e^{iωt}, a passive receptance has Im H(iω) ≤ 0 at every ω (the power a harmonic
    /// force puts in, −½ω|F|² Im H, is never negative). A fit or a set of coefficients that
    /// breaks this makes the coupled wheel–rail system excite itself: the wheel bounces all
    /// the way round (81 losses of contact in one revolution) or the integration diverges.
    /// Checked on a log grid of 1001 frequencies from 0.1 Hz to 100 kHz, far beyond the bands,
    /// with a tolerance of 1e-6 |H| for round-off.
    pub fn active_frequency(&self) -> Option<(f64, f64)> {
        (0..=1000)
            .map(|i| 0.1 * 10f64.powf(i as f64 * 6.0 / 1000.0))
            .map(|f| {
                let h = self.receptance(2.0 * std::f64::consts::PI * f);
                (f, h.im / h.norm())
            })
            .find(|(_, ratio)| *ratio > 1e-6 || ratio.is_nan())
    }

    /// H(0) = b_N / a_N [m/N], the static rail deflection per unit load.
    pub fn static_receptance(&self) -> f64 {
        self.numerator[self.order() - 1] / self.denominator[self.order() - 1]
    }

    /// Roots of the denominator [rad/s], from the eigenvalues of its companion matrix.
    ///
    /// The companion matrix is built in the scaled variable s/ω₀, ω₀ = a_N^{1/N} (the
    /// geometric mean of the pole moduli): in SI the coefficients of a high-order fit span
    /// tens of orders of magnitude and the eigenvalues of the unscaled matrix are unreliable.
    ///
    /// # Errors
    /// [`Error::Numerical`] if the eigenvalue solver fails.
    pub fn poles(&self) -> Result<Vec<Complex64>> {
        let n = self.order();
        let a_n = self.denominator[n - 1].abs();
        let scale = if a_n > 0.0 {
            a_n.powf(1.0 / n as f64)
        } else {
            1.0
        };
        let scaled: Vec<f64> = self
            .denominator
            .iter()
            .enumerate()
            .map(|(i, a)| a / scale.powi(i as i32 + 1))
            .collect();
        let companion = Mat::<f64>::from_fn(n, n, |i, j| {
            if j == 0 {
                -scaled[i]
            } else if j == i + 1 {
                1.0
            } else {
                0.0
            }
        });
        let roots = companion
            .eigenvalues()
            .map_err(|e| Error::Numerical(format!("track receptance poles: {e:?}")))?;
        Ok(roots.into_iter().map(|r| r * scale).collect())
    }

    /// The state-space form of eq. (8b): the observer companion form with the rail displacement
    /// as the first state.
    pub fn state_space(&self) -> TrackStateSpace {
        let n = self.order();
        let mut a = vec![0.0; n * n];
        for i in 0..n {
            a[i * n] = -self.denominator[i];
            if i + 1 < n {
                a[i * n + i + 1] = 1.0;
            }
        }
        let mut c = vec![0.0; n];
        c[0] = 1.0;
        TrackStateSpace::new(n, a, self.numerator.clone(), c)
    }
}

/// The polynomial of `coefficients` (highest power first, after a leading `start`) at s = iω
/// in each lane, by Horner's rule as Complex64 does it (s's real part 0 multiplies too).
#[inline(always)]
fn horner_lanes(start: f64, coefficients: &[f64], omega: &[f64; LANES]) -> Lanes {
    let mut acc = Lanes::splat(Complex64::new(start, 0.0));
    for &b in coefficients {
        for ((re, im), w) in acc.re.iter_mut().zip(&mut acc.im).zip(omega) {
            (*re, *im) = (*re * 0.0 - *im * w + b, *re * w + *im * 0.0);
        }
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fig6_static_receptance_and_stability() {
        let track = RationalReceptance::wu_thompson_2002();
        track.validate().unwrap();
        // b4/a4 = 3.97e4 / 3.93e12
        assert!((track.static_receptance() - 1.010178e-8).abs() < 1e-13);
        assert!((track.receptance(0.0).re - track.static_receptance()).abs() < 1e-20);
    }

    #[test]
    fn state_space_reproduces_the_transfer_function() {
        let track = RationalReceptance::wu_thompson_2002();
        let space = track.state_space();
        for f in [1.0, 50.0, 460.0, 2000.0, 9000.0] {
            let omega = 2.0 * std::f64::consts::PI * f;
            let direct = track.receptance(omega);
            let via_states = space.receptance(omega).unwrap();
            assert!(
                (direct - via_states).norm() <= 1e-12 * direct.norm(),
                "{f} Hz"
            );
        }
    }

    #[test]
    fn rejects_unstable_or_malformed_coefficients() {
        assert!(RationalReceptance::new(vec![1.0], vec![]).is_err());
        assert!(RationalReceptance::new(vec![1.0, 1.0], vec![1.0]).is_err());
        // s^2 - s + 1: poles in the right half-plane.
        assert!(RationalReceptance::new(vec![0.0, 1.0], vec![-1.0, 1.0]).is_err());
        assert!(RationalReceptance::new(vec![0.0, f64::NAN], vec![1.0, 1.0]).is_err());
    }

    #[test]
    fn a_track_that_would_feed_the_wheel_is_found() {
        assert_eq!(
            RationalReceptance::wu_thompson_2002().active_frequency(),
            None
        );
        // Fig. 6's third-order numerator with b₃ a hundredth of its value: Im H > 0 from
        // about 500 Hz, where the coupled system excites itself.
        let active =
            RationalReceptance::new(vec![3.28e-06, 0.0187, 236.0], vec![1770.0, 1.26e7, 7.87e9])
                .unwrap()
                .active_frequency()
                .expect("not passive");
        assert!(active.0 > 100.0 && active.0 < 1000.0, "{active:?}");
    }
}
