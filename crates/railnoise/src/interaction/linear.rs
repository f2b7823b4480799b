//! The linear wheel/rail interaction in the frequency domain, eq. (9).
//!
//! # Signs
//! As in the time domain: displacements positive downwards; the contact force F positive in
//! compression (it pushes the wheel up and the rail down); the roughness R positive for an
//! indentation, the same sign as the defect input x₀ (it opens the gap). Each receptance is
//! the point receptance of its body in the direction of the force on it ([`WheelModel`],
//! [`TrackReceptance`]; α^C = 1/k_H). For harmonic fluctuations about the static state the wheel
//! moves down by X_W = −α^W F, the rail by X_R = α^R F, and the spring compresses by
//! α^C F = X_W − X_R − R. Hence eq. (9), F = −R/(α^W + α^C + α^R), exactly as printed, and
//! eq. (10), R_eq = −F (α^W + α^C + α^R), its inverse line by line.
//!
//! Spectra are [`LineSpectrum`]s (the scaling of [`crate::spectrum`]); the mean line is dropped,
//! the static state being not part of the fluctuation.

use std::cell::RefCell;
use std::rc::Rc;

use num_complex::Complex64;

use crate::contact::{ContactLaw, HertzContact};
use crate::error::Result;
use crate::interaction::CoupledSystem;
use crate::spectrum::lanes::{Lanes, LANES};
use crate::spectrum::LineSpectrum;
use crate::track::{RationalReceptance, TrackReceptance};
use crate::units::{require_positive, Unit};
use crate::wheel::{LumpedWheel, WheelModel};

/// Receptance sums a thread keeps: the three loads of a sweep at one speed, and one more.
const KEPT_SUMS: usize = 4;

/// The receptance sums of an interaction at the lines of a fundamental.
struct KeptSums {
    interaction: LinearInteraction,
    fundamental: f64,
    sums: Rc<[Complex64]>,
}

thread_local! {
    /// This thread's most recently used receptance sums, the newest last.
    static KEPT: RefCell<Vec<KeptSums>> = const { RefCell::new(Vec::new()) };
}

/// Wheel, linearised contact spring and track of eq. (9).
#[derive(Debug, Clone, PartialEq)]
pub struct LinearInteraction {
    /// The wheel, α^W.
    pub wheel: WheelModel,
    /// Stiffness of the linear contact spring k_H [N/m]; α^C = 1/k_H.
    pub contact_stiffness: f64,
    /// The track, α^R.
    pub track: TrackReceptance,
}

/// The three receptances of eq. (9) at one frequency [m/N].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Receptances {
    /// Wheel, α^W.
    pub wheel: Complex64,
    /// Contact spring, α^C = 1/k_H.
    pub contact: Complex64,
    /// Rail, α^R.
    pub rail: Complex64,
}

impl Receptances {
    /// α^W + α^C + α^R [m/N].
    pub fn sum(&self) -> Complex64 {
        self.wheel + self.contact + self.rail
    }
}

/// The response of the linear interaction at the contact, spectra of fluctuations.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearResponse {
    /// Contact force F \[N\].
    pub force: LineSpectrum,
    /// Wheel displacement at the contact X_W = −α^W F \[m\], positive downwards.
    pub wheel_displacement: LineSpectrum,
    /// Wheel velocity at the contact iω X_W [m/s], positive downwards.
    pub wheel_velocity: LineSpectrum,
    /// Rail displacement at the contact X_R = α^R F \[m\], positive downwards.
    pub rail_displacement: LineSpectrum,
    /// Rail velocity at the contact iω X_R [m/s], positive downwards.
    pub rail_velocity: LineSpectrum,
}

impl LinearInteraction {
    /// Assembles an interaction with a given contact stiffness [N/m].
    ///
    /// # Errors
    /// A non-positive or non-finite contact stiffness.
    pub fn new(wheel: WheelModel, contact_stiffness: f64, track: TrackReceptance) -> Result<Self> {
        require_positive("linear contact stiffness", contact_stiffness, Unit::N_PER_M)?;
        Ok(LinearInteraction {
            wheel,
            contact_stiffness,
            track,
        })
    }

    /// The interaction with the Hertz spring linearised at the static load W \[N\],
    /// k_H = (3/2) C_H^{2/3} W^{1/3}.
    ///
    /// # Errors
    /// A non-positive static load.
    pub fn linearised(
        wheel: WheelModel,
        contact: &HertzContact,
        static_load: f64,
        track: TrackReceptance,
    ) -> Result<Self> {
        Self::new(wheel, contact.linearised_stiffness(static_load)?, track)
    }

    /// The linear counterpart of a time-domain system: its wheel, its track (the rational
    /// receptance its state space realises, or the state space itself if not in companion
    /// form) and its contact spring's tangent stiffness at the static load (the stiffness
    /// itself for a linear contact law).
    ///
    /// # Errors
    /// A non-positive static load.
    pub fn of_system(system: &CoupledSystem) -> Result<Self> {
        let stiffness = match system.contact {
            ContactLaw::Hertz(hertz) => hertz.linearised_stiffness(system.static_load)?,
            ContactLaw::Linear { stiffness } => stiffness,
        };
        Self::new(
            WheelModel::Lumped(system.wheel.clone()),
            stiffness,
            system.track.as_rational().map_or_else(
                || TrackReceptance::StateSpace(system.track.clone()),
                TrackReceptance::Rational,
            ),
        )
    }

    /// The receptances at angular frequency `omega` [rad/s].
    pub fn receptances(&self, omega: f64) -> Receptances {
        Receptances {
            wheel: self.wheel.receptance(omega),
            contact: Complex64::new(1.0 / self.contact_stiffness, 0.0),
            rail: self.track.receptance(omega),
        }
    }

    /// α^W + α^C + α^R at the lines m f₁ (m = 0 … count − 1) of a spectrum of fundamental
    /// f₁ [Hz], each [`Receptances::sum`] to the bit: [`LANES`] lines at a time, compiled for
    /// the widest registers the processor has, for a lumped wheel on a rational track (a
    /// sweep's), one at a time otherwise.
    ///
    /// A thread keeps the sums it made last ([`KEPT_SUMS`]): a sweep's cases at one speed and
    /// load differ in their defect alone, and so share them.
    pub(crate) fn receptance_sums(&self, fundamental: f64, count: usize) -> Rc<[Complex64]> {
        KEPT.with(|kept| {
            let mut kept = kept.borrow_mut();
            let same = |k: &KeptSums| {
                k.fundamental.to_bits() == fundamental.to_bits()
                    && k.sums.len() >= count
                    && k.interaction == *self
            };
            if let Some(at) = kept.iter().position(same) {
                let entry = kept.remove(at);
                let sums = Rc::clone(&entry.sums);
                kept.push(entry);
                return if sums.len() == count {
                    sums
                } else {
                    Rc::from(&sums[..count])
                };
            }
            let sums: Rc<[Complex64]> = self.sums_at_lines(fundamental, count).into();
            if kept.len() == KEPT_SUMS {
                kept.remove(0);
            }
            kept.push(KeptSums {
                interaction: self.clone(),
                fundamental,
                sums: Rc::clone(&sums),
            });
            sums
        })
    }

    /// [`LinearInteraction::receptance_sums`], made afresh.
    fn sums_at_lines(&self, fundamental: f64, count: usize) -> Vec<Complex64> {
        match (&self.wheel, &self.track) {
            (WheelModel::Lumped(wheel), TrackReceptance::Rational(track)) => pulp::Arch::new()
                .dispatch(LumpedOnRational {
                    wheel,
                    track,
                    contact: 1.0 / self.contact_stiffness,
                    fundamental,
                    count,
                }),
            _ => (0..count)
                .map(|m| self.receptances(line_omega(m, fundamental)).sum())
                .collect(),
        }
    }

    /// The contact force of a roughness spectrum [m → N], eq. (9): F = −R/(α^W + α^C + α^R).
    pub fn force(&self, roughness: &LineSpectrum) -> LineSpectrum {
        let sums = self.receptance_sums(roughness.fundamental, roughness.lines.len());
        roughness.map_lines(|m, r| -r / sums[m])
    }

    /// The response at the contact to a roughness spectrum \[m\], eq. (9).
    pub fn response(&self, roughness: &LineSpectrum) -> LinearResponse {
        self.response_to_force(&self.force(roughness))
    }

    /// The wheel and rail response at the contact to a contact-force spectrum \[N\].
    pub fn response_to_force(&self, force: &LineSpectrum) -> LinearResponse {
        let tau = std::f64::consts::TAU;
        let wheel_displacement =
            force.map_fluctuation(|f, force| -self.wheel.receptance(tau * f) * force);
        let rail_displacement =
            force.map_fluctuation(|f, force| self.track.receptance(tau * f) * force);
        let velocity =
            |x: &LineSpectrum| x.map_fluctuation(|f, x| Complex64::new(0.0, tau * f) * x);
        LinearResponse {
            force: force.map_fluctuation(|_, force| force),
            wheel_velocity: velocity(&wheel_displacement),
            rail_velocity: velocity(&rail_displacement),
            wheel_displacement,
            rail_displacement,
        }
    }
}

/// [`LinearInteraction::receptance_sums`] of a lumped wheel on a rational track, as an
/// operation compiled for each instruction set.
struct LumpedOnRational<'a> {
    wheel: &'a LumpedWheel,
    track: &'a RationalReceptance,
    contact: f64,
    fundamental: f64,
    count: usize,
}

impl pulp::WithSimd for LumpedOnRational<'_> {
    type Output = Vec<Complex64>;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _: S) -> Vec<Complex64> {
        let contact = Lanes::splat(Complex64::new(self.contact, 0.0));
        let mut sums = Vec::with_capacity(self.count);
        for first in (0..self.count).step_by(LANES) {
            let mut omega = [0.0; LANES];
            for (j, w) in omega.iter_mut().enumerate() {
                *w = line_omega(first + j, self.fundamental);
            }
            let wheel = self.wheel.receptance_lanes(&omega);
            let rail = self.track.receptance_lanes(&omega);
            let sum = wheel.add(&contact).add(&rail);
            for j in 0..LANES.min(self.count - first) {
                sums.push(sum.get(j));
            }
        }
        sums
    }
}

/// The angular frequency of line m of a spectrum of fundamental f₁ [Hz]: 2π m f₁, as
/// [`LineSpectrum::frequency`] gives the frequency.
#[inline(always)]
fn line_omega(m: usize, fundamental: f64) -> f64 {
    m as f64 * fundamental * std::f64::consts::TAU
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper(load: f64) -> LinearInteraction {
        LinearInteraction::linearised(
            LumpedWheel::two_mass().into(),
            &HertzContact::default(),
            load,
            RationalReceptance::wu_thompson_2002().into(),
        )
        .unwrap()
    }

    #[test]
    fn kept_sums_are_those_made_afresh_for_their_interaction_alone() {
        let (light, heavy) = (paper(50e3), paper(100e3));
        // To the bit (line 0, at rest, is no number: the wheel's mass has no receptance there).
        let bits = |sums: &[Complex64]| -> Vec<(u64, u64)> {
            sums.iter()
                .map(|z| (z.re.to_bits(), z.im.to_bits()))
                .collect()
        };
        let fresh = |i: &LinearInteraction, f1, count| bits(&i.sums_at_lines(f1, count));
        // Made, then taken from what the thread keeps, with another interaction between.
        for _ in 0..2 {
            for interaction in [&light, &heavy] {
                let sums = interaction.receptance_sums(2.88, 40);
                assert_eq!(bits(&sums), fresh(interaction, 2.88, 40));
            }
        }
        // Fewer lines from kept ones; another fundamental is made afresh.
        assert_eq!(
            bits(&heavy.receptance_sums(2.88, 25)),
            fresh(&heavy, 2.88, 25)
        );
        assert_eq!(
            bits(&heavy.receptance_sums(3.0, 40)),
            fresh(&heavy, 3.0, 40)
        );
        assert_ne!(
            fresh(&light, 2.88, 40),
            fresh(&heavy, 2.88, 40),
            "the loads must differ"
        );
    }

    #[test]
    fn the_sums_in_lanes_are_the_sums_one_line_at_a_time() {
        // 37 lines: four chunks of eight and a part; the three-mass wheel for a longer chain.
        for wheel in [LumpedWheel::two_mass(), LumpedWheel::three_mass()] {
            let interaction = LinearInteraction::linearised(
                wheel.into(),
                &HertzContact::default(),
                60e3,
                RationalReceptance::wu_thompson_2002().into(),
            )
            .unwrap();
            let fundamental = 0.9618;
            let sums = interaction.receptance_sums(fundamental, 37);
            assert_eq!(sums.len(), 37);
            // Line 0 is the mean, where a free wheel's receptance is not finite.
            for (m, sum) in sums.iter().enumerate().skip(1) {
                let omega = m as f64 * fundamental * std::f64::consts::TAU;
                assert_eq!(*sum, interaction.receptances(omega).sum(), "line {m}");
            }
        }
    }

    fn roughness() -> LineSpectrum {
        LineSpectrum {
            fundamental: 6.4,
            lines: (0..500)
                .map(|m| Complex64::from_polar(1e-6 / (1.0 + m as f64), 0.1 * m as f64))
                .collect(),
            upper_limit: 3200.0,
        }
    }

    #[test]
    fn the_contact_compresses_by_the_relative_displacement_less_the_roughness() {
        // α^C F = X_W − X_R − R on every line: the sign convention of the module.
        let interaction = paper(100e3);
        let r = roughness();
        let response = interaction.response(&r);
        for m in 1..r.lines.len() {
            let compression = response.force.lines[m] / interaction.contact_stiffness;
            let kinematic = response.wheel_displacement.lines[m]
                - response.rail_displacement.lines[m]
                - r.lines[m];
            assert!(
                (compression - kinematic).norm() < 1e-12 * compression.norm(),
                "line {m}"
            );
        }
        assert_eq!(response.force.mean(), 0.0);
    }

    #[test]
    fn velocities_are_i_omega_displacements() {
        let response = paper(50e3).response(&roughness());
        let m = 77;
        let omega = std::f64::consts::TAU * response.force.frequency(m);
        let expected = Complex64::new(0.0, omega) * response.wheel_displacement.lines[m];
        assert!((response.wheel_velocity.lines[m] - expected).norm() < 1e-15 * expected.norm());
    }

    #[test]
    fn an_unloaded_contact_cannot_be_linearised() {
        let err = LinearInteraction::linearised(
            LumpedWheel::two_mass().into(),
            &HertzContact::default(),
            0.0,
            RationalReceptance::wu_thompson_2002().into(),
        )
        .unwrap_err();
        assert!(err.to_string().contains("static_load = 0 N"), "{err}");
    }
}
