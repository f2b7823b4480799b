//! Vertical receptance of an infinite rail on a continuous pad–sleeper–ballast foundation, the
//! "continuously supported track model" of section 3.2 (Fig. 5, Table 1, solid line of Fig. 6).
//!
//! # Conventions
//! Time dependence e^{iωt}; displacement and force positive downwards; receptance =
//! displacement / force [m/N]. A wave e^{-ikx} travels and decays towards +x when Re k > 0 and
//! Im k < 0. Damping is hysteretic: every stiffness `s` with loss factor η enters as
//! s (1 + iη) at positive frequency; at negative frequency the conjugate is used, so that
//! α(−f) = conj α(f) as for any real system.
//!
//! # Model
//! The rail is a Timoshenko beam (bending stiffness EI, shear stiffness κGA, mass ρA, rotary
//! inertia ρI) or an Euler–Bernoulli beam (EI, ρA only). Under the rail, per unit length, the
//! pad k_p, the sleeper mass m_s and the ballast k_b act in series, giving the dynamic
//! foundation stiffness K(ω) = k_p (k_b − m_s ω²) / (k_p + k_b − m_s ω²); the single-layer
//! (Winkler) variant drops the sleeper mass, K = k_p k_b / (k_p + k_b).
//!
//! Fourier transforming the beam equations in x gives the displacement spectrum
//! W(k) = F D(k²) / P(k²), with P(k²) = c₄ k⁴ + c₂ k² + c₀ (the dispersion relation) and
//! D(k²) = d₁ k² + d₀. P is a quadratic in k², so its roots k₁², k₂² are found in closed form and
//! the inverse transform is a sum of two residues (the two waves that decay away from the
//! load): α(x) = −i Σⱼ D(kⱼ²) e^{−i kⱼ |x|} / (2 kⱼ c₄ (kⱼ² − k_other²)).

use std::f64::consts::PI;

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::Result;
use crate::units::{require_non_negative, require_positive, Unit};

/// Which beam theory describes the rail.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum BeamTheory {
    /// Bending, shear deformation and rotary inertia: the model of section 3.1 (Fig. 5).
    #[default]
    Timoshenko,
    /// Bending only: too stiff at high frequency (Table 1: 5 dB and 38° off Fig. 6 at 5 kHz).
    EulerBernoulli,
}

/// How the rail is supported.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Foundation {
    /// Pad, sleeper mass and ballast in series (the spring–mass–spring layers of Fig. 5).
    #[default]
    PadSleeperBallast,
    /// Single layer (Winkler): pad and ballast in series with the sleeper mass neglected, so
    /// that the static stiffness equals that of [`Foundation::PadSleeperBallast`].
    Winkler,
}

/// Vertical track parameters per unit length of one rail, SI units; defaults are Table 1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackParameters {
    /// Rail Young's modulus E \[Pa\]. Table 1.
    pub rail_youngs_modulus: f64,
    /// Rail shear modulus G \[Pa\]. Table 1.
    pub rail_shear_modulus: f64,
    /// Rail density ρ [kg/m³]. Table 1.
    pub rail_density: f64,
    /// Rail loss factor η_r, applied to E and G [-]. Table 1.
    pub rail_loss_factor: f64,
    /// Rail cross-section area A \[m²\]. Table 1.
    pub rail_area: f64,
    /// Rail second moment of area for vertical bending I \[m⁴\]. Table 1.
    pub rail_second_moment_of_area: f64,
    /// Timoshenko shear coefficient κ [-]. Table 1.
    pub rail_shear_coefficient: f64,
    /// Rail pad stiffness per unit length of rail k_p [N/m²]. Table 1.
    pub pad_stiffness: f64,
    /// Rail pad loss factor η_p [-]. Table 1.
    pub pad_loss_factor: f64,
    /// Sleeper mass per unit length of rail (half a sleeper per rail) m_s [kg/m]. Table 1.
    pub sleeper_mass: f64,
    /// Ballast stiffness per unit length of rail k_b [N/m²]. Table 1.
    pub ballast_stiffness: f64,
    /// Ballast loss factor η_b [-]. Table 1.
    pub ballast_loss_factor: f64,
    /// Sleeper spacing \[m\]; only sets the positions of the track decay rate. Section 3.2 text.
    pub sleeper_spacing: f64,
    /// Beam theory of the rail.
    #[serde(default)]
    pub beam_theory: BeamTheory,
    /// Foundation layers under the rail.
    #[serde(default)]
    pub foundation: Foundation,
}

impl TrackParameters {
    /// The track of Table 1 (UIC 60 rail on monobloc concrete sleepers, 350 MN/m pads at
    /// 0.6 m sleeper spacing), Timoshenko rail on pad–sleeper–ballast.
    pub fn table_1() -> Self {
        crate::paper::TABLE_1
    }

    /// The same track with all loss factors set to zero.
    pub fn undamped(&self) -> Self {
        TrackParameters {
            rail_loss_factor: 0.0,
            pad_loss_factor: 0.0,
            ballast_loss_factor: 0.0,
            ..self.clone()
        }
    }

    /// Checks every parameter: moduli, section constants, stiffnesses, mass and spacing finite
    /// and > 0; loss factors finite and >= 0.
    ///
    /// # Errors
    /// [`crate::Error::OutOfRange`] naming the first offending field.
    pub fn validate(&self) -> Result<()> {
        let positive = [
            ("rail_youngs_modulus", self.rail_youngs_modulus, Unit::PA),
            ("rail_shear_modulus", self.rail_shear_modulus, Unit::PA),
            ("rail_density", self.rail_density, Unit::KG_PER_M3),
            ("rail_area", self.rail_area, Unit::M2),
            (
                "rail_second_moment_of_area",
                self.rail_second_moment_of_area,
                Unit::M4,
            ),
            (
                "rail_shear_coefficient",
                self.rail_shear_coefficient,
                Unit::NONE,
            ),
            ("pad_stiffness", self.pad_stiffness, Unit::N_PER_M2),
            ("sleeper_mass", self.sleeper_mass, Unit::KG_PER_M),
            ("ballast_stiffness", self.ballast_stiffness, Unit::N_PER_M2),
            ("sleeper_spacing", self.sleeper_spacing, Unit::M),
        ];
        for (field, value, unit) in positive {
            require_positive(field, value, unit)?;
        }
        let loss_factors = [
            ("rail_loss_factor", self.rail_loss_factor),
            ("pad_loss_factor", self.pad_loss_factor),
            ("ballast_loss_factor", self.ballast_loss_factor),
        ];
        for (field, value) in loss_factors {
            require_non_negative(field, value, Unit::NONE)?;
        }
        Ok(())
    }

    /// Dynamic stiffness of the foundation per unit length K(ω) [N/m²] at `frequency_hz`.
    pub fn foundation_stiffness(&self, frequency_hz: f64) -> Complex64 {
        let (pad, below_pad) = self.foundation_layers(frequency_hz);
        // Pad in series with (ballast − sleeper inertia): the sleeper moves with the force
        // that passes through the pad.
        conjugate_if_negative(pad * below_pad / (pad + below_pad), frequency_hz)
    }

    /// Sleeper displacement per unit rail displacement above it, w_s / w [-], at
    /// `frequency_hz`: the force through the pad k_p (w − w_s) drives the ballast and sleeper
    /// mass, (k_b − m_s ω²) w_s, so w_s / w = k_p / (k_p + k_b − m_s ω²) (m_s = 0 for
    /// [`Foundation::Winkler`], whose massless sleeper still sits between pad and ballast).
    pub fn sleeper_displacement_ratio(&self, frequency_hz: f64) -> Complex64 {
        let (pad, below_pad) = self.foundation_layers(frequency_hz);
        conjugate_if_negative(pad / (pad + below_pad), frequency_hz)
    }

    /// The complex pad stiffness k_p(1 + iη_p) and the stiffness below it, k_b(1 + iη_b) −
    /// m_s ω², per unit length [N/m²], at |`frequency_hz`|.
    fn foundation_layers(&self, frequency_hz: f64) -> (Complex64, Complex64) {
        let omega = 2.0 * PI * frequency_hz.abs();
        let pad = complex_stiffness(self.pad_stiffness, self.pad_loss_factor);
        let ballast = complex_stiffness(self.ballast_stiffness, self.ballast_loss_factor);
        let sleeper = match self.foundation {
            Foundation::PadSleeperBallast => self.sleeper_mass * omega * omega,
            Foundation::Winkler => 0.0,
        };
        (pad, ballast - sleeper)
    }

    /// The two waves excited by a point force at `frequency_hz` (both decaying away from the
    /// load); the receptance at any distance is their sum.
    pub fn waves(&self, frequency_hz: f64) -> RailWaves {
        let relation = self.dispersion(2.0 * PI * frequency_hz.abs());
        let waves = relation.waves();
        if frequency_hz < 0.0 {
            waves.conjugate()
        } else {
            waves
        }
    }

    /// Point receptance α(0) [m/N] at `frequency_hz`: the solid line of Fig. 6.
    ///
    /// Exact (closed form) for validated parameters; infinite only at a resonance of an
    /// undamped track.
    pub fn point_receptance(&self, frequency_hz: f64) -> Complex64 {
        self.waves(frequency_hz).receptance(0.0)
    }

    /// Transfer receptance α(x) [m/N]: displacement at `distance_m` along the rail from a unit
    /// force, at `frequency_hz`. Symmetric in the distance.
    pub fn transfer_receptance(&self, frequency_hz: f64, distance_m: f64) -> Complex64 {
        self.waves(frequency_hz).receptance(distance_m)
    }

    /// Coefficients of P(k²) and D(k²) at angular frequency `omega` ≥ 0 [rad/s].
    fn dispersion(&self, omega: f64) -> Dispersion {
        let omega2 = omega * omega;
        // Paper symbols: EI bending stiffness, κGA shear stiffness, ρA mass and ρI rotary
        // inertia per unit length; Z = K − ρAω² is the foundation net of rail inertia.
        let bending = complex_stiffness(
            self.rail_youngs_modulus * self.rail_second_moment_of_area,
            self.rail_loss_factor,
        );
        let net = self.foundation_stiffness(omega / (2.0 * PI))
            - self.rail_density * self.rail_area * omega2;
        match self.beam_theory {
            BeamTheory::EulerBernoulli => Dispersion {
                c4: bending,
                c2: Complex64::new(0.0, 0.0),
                c0: net,
                d1: Complex64::new(0.0, 0.0),
                d0: Complex64::new(1.0, 0.0),
            },
            BeamTheory::Timoshenko => {
                let shear = complex_stiffness(
                    self.rail_shear_coefficient * self.rail_shear_modulus * self.rail_area,
                    self.rail_loss_factor,
                );
                let rotary = self.rail_density * self.rail_second_moment_of_area * omega2;
                Dispersion {
                    c4: shear * bending,
                    c2: bending * net - shear * rotary,
                    c0: net * (shear - rotary),
                    d1: bending,
                    d0: shear - rotary,
                }
            }
        }
    }
}

/// s (1 + iη): a hysteretically damped stiffness at positive frequency.
pub(crate) fn complex_stiffness(stiffness: f64, loss_factor: f64) -> Complex64 {
    Complex64::new(stiffness, stiffness * loss_factor)
}

pub(crate) fn conjugate_if_negative(value: Complex64, frequency_hz: f64) -> Complex64 {
    if frequency_hz < 0.0 {
        value.conj()
    } else {
        value
    }
}

/// The dispersion relation P(k²) = c₄k⁴ + c₂k² + c₀ and the numerator D(k²) = d₁k² + d₀ of
/// the displacement spectrum W(k) = F D/P.
struct Dispersion {
    c4: Complex64,
    c2: Complex64,
    c0: Complex64,
    d1: Complex64,
    d0: Complex64,
}

impl Dispersion {
    /// Residues of D/P at the two roots that lie in the lower half of the k-plane.
    fn waves(&self) -> RailWaves {
        let b = self.c2 / self.c4;
        let c = self.c0 / self.c4;
        // Roots of s² + b s + c: take the sign of the square root that avoids cancellation in
        // −(b ± d)/2, get the other root from the product c, and their difference as −d
        // (exact) rather than by subtraction.
        let mut d = (b * b - 4.0 * c).sqrt();
        if (b + d).norm() < (b - d).norm() {
            d = -d;
        }
        let s1 = -(b + d) / 2.0;
        let s2 = c / s1;
        let mut wavenumbers = [Complex64::new(0.0, 0.0); 2];
        let mut amplitudes = [Complex64::new(0.0, 0.0); 2];
        for (j, (s, difference)) in [(s1, -d), (s2, d)].into_iter().enumerate() {
            let k = decaying_root(s);
            wavenumbers[j] = k;
            amplitudes[j] = Complex64::new(0.0, -1.0) * (self.d1 * s + self.d0)
                / (2.0 * k * self.c4 * difference);
        }
        RailWaves {
            wavenumbers,
            amplitudes,
        }
    }
}

/// The square root of k² that decays towards +x (Im k < 0), or, for an undamped propagating
/// wave (Im k = 0), the one travelling towards +x (Re k > 0): the radiation condition.
pub(crate) fn decaying_root(k_squared: Complex64) -> Complex64 {
    let k = k_squared.sqrt();
    if k.im > 0.0 {
        -k
    } else {
        k
    }
}

/// The two waves radiated along the rail by a unit point force at one frequency:
/// α(x) = Σⱼ Aⱼ e^{−i kⱼ |x|}.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailWaves {
    /// Wavenumbers kⱼ [rad/m], Im kⱼ ≤ 0.
    pub wavenumbers: [Complex64; 2],
    /// Amplitudes Aⱼ [m/N] at the load.
    pub amplitudes: [Complex64; 2],
}

impl RailWaves {
    /// Receptance [m/N] at `distance_m` from the load.
    pub fn receptance(&self, distance_m: f64) -> Complex64 {
        let x = distance_m.abs();
        self.wavenumbers
            .iter()
            .zip(&self.amplitudes)
            .map(|(k, a)| a * (Complex64::new(0.0, -1.0) * k * x).exp())
            .sum()
    }

    /// ∫_{−∞}^{∞} |α(x)|² dx [m³/N²] in closed form, see [`super::wave_sum_squared_integral`].
    pub fn squared_integral(&self) -> f64 {
        super::wave_sum_squared_integral(&self.wavenumbers, &self.amplitudes)
    }

    fn conjugate(self) -> RailWaves {
        RailWaves {
            // α(−f) = conj α(f): conj(A e^{−ikx}) = conj(A) e^{−i(−conj k)x}.
            wavenumbers: self.wavenumbers.map(|k| -k.conj()),
            amplitudes: self.amplitudes.map(|a| a.conj()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn relative_error(a: Complex64, b: Complex64) -> f64 {
        (a - b).norm() / b.norm()
    }

    #[test]
    fn table_1_is_valid_and_each_bad_field_is_named() {
        TrackParameters::table_1().validate().unwrap();
        let mut track = TrackParameters::table_1();
        track.rail_shear_coefficient = 0.0;
        let message = track.validate().unwrap_err().to_string();
        assert!(message.contains("rail_shear_coefficient"), "{message}");
        let mut track = TrackParameters::table_1();
        track.ballast_loss_factor = -0.1;
        let message = track.validate().unwrap_err().to_string();
        assert!(
            message.contains("ballast_loss_factor") && message.contains(">= 0"),
            "{message}"
        );
        let mut track = TrackParameters::table_1();
        track.sleeper_mass = f64::NAN;
        assert!(track.validate().is_err());
    }

    #[test]
    fn euler_bernoulli_static_receptance_is_the_winkler_closed_form() {
        // β/(2k) with β⁴ = k/(4EI): the infinite beam on an elastic foundation (Hetényi).
        for foundation in [Foundation::PadSleeperBallast, Foundation::Winkler] {
            let track = TrackParameters {
                beam_theory: BeamTheory::EulerBernoulli,
                foundation,
                ..TrackParameters::table_1()
            };
            let k = track.foundation_stiffness(0.0);
            let bending = complex_stiffness(
                track.rail_youngs_modulus * track.rail_second_moment_of_area,
                track.rail_loss_factor,
            );
            let beta = (k / (4.0 * bending)).powf(0.25);
            let closed_form = beta / (2.0 * k);
            let error = relative_error(track.point_receptance(0.0), closed_form);
            // Both sides are a handful of complex operations: rounding only.
            assert!(error < 1e-13, "{foundation:?}: relative error {error:e}");
        }
    }

    #[test]
    fn receptance_is_reciprocal_and_real_at_negative_frequency() {
        let track = TrackParameters::table_1();
        for f in [30.0, 480.0, 2500.0] {
            let plus = track.transfer_receptance(f, 1.3);
            assert_eq!(plus, track.transfer_receptance(f, -1.3));
            let minus = track.transfer_receptance(-f, 1.3);
            assert!(relative_error(minus, plus.conj()) < 1e-14, "{f} Hz");
        }
    }

    #[test]
    fn waves_decay_away_from_the_load_and_radiate_when_undamped() {
        let track = TrackParameters::table_1();
        for f in [10.0, 100.0, 1000.0, 5000.0] {
            for k in track.waves(f).wavenumbers {
                assert!(k.im < 0.0, "{f} Hz: k = {k}");
            }
        }
        // Undamped, well above the pad resonance: one real wavenumber, travelling to +x.
        let waves = track.undamped().waves(2000.0);
        let propagating = waves
            .wavenumbers
            .iter()
            .find(|k| k.im == 0.0)
            .expect("one propagating wave");
        assert!(propagating.re > 0.0);
    }

    #[test]
    fn winkler_foundation_has_no_sleeper_resonance() {
        let double = TrackParameters::table_1();
        let single = TrackParameters {
            foundation: Foundation::Winkler,
            ..TrackParameters::table_1()
        };
        assert_eq!(
            double.foundation_stiffness(0.0),
            single.foundation_stiffness(0.0)
        );
        // The sleeper resonates between pad and ballast at √((k_p + k_b)/m_s)/2π ≈ 250 Hz,
        // where the double-layer foundation is limited only by damping.
        let f_sleeper = ((double.pad_stiffness + double.ballast_stiffness) / double.sleeper_mass)
            .sqrt()
            / (2.0 * PI);
        let ratio = double.foundation_stiffness(f_sleeper).norm()
            / single.foundation_stiffness(f_sleeper).norm();
        assert!(ratio > 5.0, "ratio {ratio}");
    }
}
