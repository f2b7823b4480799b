//! Lateral bending and torsion of the continuously supported rail, and the 2 × 2 receptance
//! of the rail at a wheel–rail contact point in (vertical, lateral) coordinates.
//!
//! The paper models only vertical dynamics and gives no lateral parameters. This is the usual
//! extension of a TWINS-like track model (Thompson, *Railway Noise and Vibration*, 2009,
//! ch. 3–5; Thompson, J. Sound Vib. 161, 1993): each direction of the rail is an infinite beam
//! on a continuous foundation, solved in closed form by waves as in [`TrackParameters`].
//!
//! # Conventions
//! Those of [`TrackParameters`] (e^{iωt}, hysteretic damping s(1 + iη), waves e^{−ik|x|} with
//! Im k < 0), and in the rail cross-section:
//! * vertical displacement w and force F_v positive **downwards** (as [`TrackParameters`]);
//! * lateral displacement v and force F_l positive **towards the field side** (away from the
//!   track centre), measured at the shear centre;
//! * rotation θ about the rail axis positive when the head moves towards the field side;
//! * the contact point lies a lateral distance e (positive towards the field side) from the
//!   rail's vertical plane of symmetry and a height h above the shear centre.
//!
//! A rotation θ then moves the contact point laterally by hθ and down by eθ; by virtual work
//! the contact forces load the rail's torsion with the moment M = e F_v + h F_l (a force along
//! the symmetry plane, or one through the shear centre, does not twist the rail). Hence, with
//! α_v, α_l and α_θ the vertical, lateral and torsional point receptances,
//!
//! A_vv = α_v + e² α_θ,  A_ll = α_l + h² α_θ,  A_vl = A_lv = e h α_θ.
//!
//! A vertical force on the field side of the centre line (e > 0) rolls the head outwards, so
//! the cross term has the sign of e h. The receptance matrix is symmetric (reciprocity), and,
//! as every α has Im α ≤ 0 with e^{iωt}, −Im A is positive semi-definite: the rail absorbs
//! power from any pair of contact forces.
//!
//! # Model
//! * **Lateral bending**: a Timoshenko beam (EI_z about the vertical axis, κ_l G A, ρA, ρI_z)
//!   with the same foundation structure as the vertical one: lateral pad stiffness in series
//!   with (lateral ballast stiffness − sleeper mass ω²), the sleeper moving laterally as a
//!   rigid body. It is [`TrackParameters`] with the lateral constants substituted
//!   ([`CoupledTrack::lateral_bending`]), so every result there (waves, decay rate,
//!   [`super::wave_sum_squared_integral`]) applies to it.
//! * **Torsion**: St Venant torsion (GJ), warping neglected, with rotary inertia ρI_p about the
//!   shear centre, on a rotational pad stiffness k_θ per unit length (the sleeper taken as
//!   rigid in roll): −GJ θ'' + (k_θ − ρI_p ω²) θ = M δ(x). Second order in x, it has one wave
//!   per side: θ(x) = −i M e^{−ik|x|} / (2 GJ k), k² = −(k_θ − ρI_p ω²)/GJ; statically
//!   θ(0)/M = 1/(2√(GJ k_θ)).
//! * Neglected: the inertial coupling of lateral bending and torsion through the offset d of
//!   the centroid from the shear centre (the term ρA d θ̈ in the lateral equation; its
//!   ρA d² θ̈ is kept in the rotary inertia about the shear centre), and the coupling through
//!   the pad's lateral force acting at the foot, below the shear centre. Both couple the two
//!   motions at high frequency in multiple-beam models; here lateral bending and torsion are
//!   independent and coupled only at the contact point.
//!
//! # Which lateral motion radiates
//! [`CoupledTrack::lateral_waves`] is the lateral translation of the shear centre, the
//! lateral rail velocity taken for radiation here; torsion rotates the section about it and
//! moves the head laterally by hθ ([`CoupledTrack::head_lateral_squared_integral`] includes it).

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use super::continuous::{complex_stiffness, decaying_root};
use super::{wave_sum_squared_integral, RailWaves, TrackParameters};
use crate::error::Result;

mod parameters;
#[cfg(test)]
mod tests;

pub use parameters::{
    LateralParameters, UIC60_CENTROID_ABOVE_SHEAR_CENTRE, UIC60_FOOT_WIDTH,
    UIC60_HEAD_ABOVE_SHEAR_CENTRE, UIC60_LATERAL_SECOND_MOMENT, UIC60_LATERAL_SHEAR_COEFFICIENT,
    UIC60_POLAR_MOMENT, UIC60_TORSION_CONSTANT,
};

/// Where the wheel–rail force acts on the rail head (module conventions).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactPoint {
    /// Lateral offset e of the contact from the rail's plane of symmetry, positive towards the
    /// field side \[m\].
    pub lateral_offset: f64,
    /// Height h of the contact above the shear centre \[m\].
    pub height_above_shear_centre: f64,
}

impl ContactPoint {
    /// Contact on the crown of a UIC 60 head: e = 0, h = [`UIC60_HEAD_ABOVE_SHEAR_CENTRE`].
    pub fn uic60_crown() -> Self {
        ContactPoint {
            lateral_offset: 0.0,
            height_above_shear_centre: UIC60_HEAD_ABOVE_SHEAR_CENTRE,
        }
    }
}

/// The single torsional wave θ(x) = B e^{−ik|x|} radiated by a unit point moment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorsionWave {
    /// Wavenumber k [rad/m], Im k ≤ 0.
    pub wavenumber: Complex64,
    /// Amplitude B [rad/(N·m)] at the load.
    pub amplitude: Complex64,
}

impl TorsionWave {
    /// Torsional receptance θ/M [rad/(N·m)] at `distance_m` from the moment.
    pub fn receptance(&self, distance_m: f64) -> Complex64 {
        self.amplitude * (-Complex64::i() * self.wavenumber * distance_m.abs()).exp()
    }

    /// ∫_{−∞}^{∞} |θ(x)|² dx per unit moment² [rad² m/(N·m)²] = |B|²/|Im k|.
    pub fn squared_integral(&self) -> f64 {
        wave_sum_squared_integral(&[self.wavenumber], &[self.amplitude])
    }
}

/// The rail in three directions: the vertical track of the paper and its lateral and
/// torsional extension.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoupledTrack {
    /// Vertical track, and the rail material, area, sleeper mass, beam theory and foundation
    /// layers shared by the lateral model.
    pub vertical: TrackParameters,
    /// Lateral and torsional parameters.
    pub lateral: LateralParameters,
}

impl CoupledTrack {
    /// Table 1 with the UIC 60 lateral defaults of [`LateralParameters::uic60`].
    pub fn table_1() -> Self {
        let vertical = TrackParameters::table_1();
        let lateral = LateralParameters::uic60(&vertical);
        CoupledTrack { vertical, lateral }
    }

    /// Checks both parameter sets.
    ///
    /// # Errors
    /// [`crate::Error::OutOfRange`] naming the first offending field.
    pub fn validate(&self) -> Result<()> {
        self.vertical.validate()?;
        self.lateral.validate()
    }

    /// The lateral bending model as a [`TrackParameters`]: I_z, κ_l and the lateral pad and
    /// ballast in place of the vertical ones, everything else shared.
    pub fn lateral_bending(&self) -> TrackParameters {
        let lateral = &self.lateral;
        TrackParameters {
            rail_second_moment_of_area: lateral.rail_lateral_second_moment_of_area,
            rail_shear_coefficient: lateral.rail_lateral_shear_coefficient,
            pad_stiffness: lateral.lateral_pad_stiffness,
            pad_loss_factor: lateral.lateral_pad_loss_factor,
            ballast_stiffness: lateral.lateral_ballast_stiffness,
            ballast_loss_factor: lateral.lateral_ballast_loss_factor,
            ..self.vertical.clone()
        }
    }

    /// The two lateral bending waves of the shear centre for a unit lateral force through it
    /// at `frequency_hz`.
    pub fn lateral_waves(&self, frequency_hz: f64) -> RailWaves {
        self.lateral_bending().waves(frequency_hz)
    }

    /// The torsional wave for a unit moment about the shear centre at `frequency_hz`.
    pub fn torsion_wave(&self, frequency_hz: f64) -> TorsionWave {
        let omega = 2.0 * std::f64::consts::PI * frequency_hz.abs();
        let rail = &self.vertical;
        let lateral = &self.lateral;
        // GJ(1 + iη_r) torsional stiffness; k_θ(1 + iη) − ρ I_p ω² the foundation net of the
        // rotary inertia about the shear centre, I_p + A d².
        let torsion = complex_stiffness(
            rail.rail_shear_modulus * lateral.rail_torsion_constant,
            rail.rail_loss_factor,
        );
        let polar = lateral.rail_polar_moment_of_area
            + rail.rail_area * lateral.centroid_above_shear_centre.powi(2);
        let net = complex_stiffness(
            lateral.rotational_pad_stiffness,
            lateral.rotational_pad_loss_factor,
        ) - rail.rail_density * polar * omega * omega;
        let k = decaying_root(-net / torsion);
        // Residue of M/(GJ k² + net) at the pole in the lower half plane (as continuous.rs).
        let amplitude = -Complex64::i() / (2.0 * torsion * k);
        // θ(−f) = conj θ(f), as for the bending waves.
        if frequency_hz < 0.0 {
            TorsionWave {
                wavenumber: -k.conj(),
                amplitude: amplitude.conj(),
            }
        } else {
            TorsionWave {
                wavenumber: k,
                amplitude,
            }
        }
    }

    /// The rail receptance at `contact` [[A_vv, A_vl], [A_lv, A_ll]] [m/N] at `frequency_hz`,
    /// in (vertical down, lateral to the field side) coordinates (module conventions).
    pub fn contact_receptance(
        &self,
        frequency_hz: f64,
        contact: &ContactPoint,
    ) -> [[Complex64; 2]; 2] {
        self.waves(frequency_hz).contact_receptance(contact)
    }

    /// The vertical, lateral and torsional waves from a point load at `frequency_hz`: what
    /// both the contact receptance and the vibration integrals are made of.
    pub fn waves(&self, frequency_hz: f64) -> TrackWaves {
        TrackWaves {
            vertical: self.vertical.waves(frequency_hz),
            lateral: self.lateral_waves(frequency_hz),
            torsion: self.torsion_wave(frequency_hz),
        }
    }

    /// ∫|v_head(x)|² dx per unit lateral force² [m³/N²] at the contact height: the lateral
    /// motion of the head, v + hθ, for a unit lateral force at height h, which twists the rail
    /// by the moment h. Three waves (two bending, one torsional), cross terms included.
    pub fn head_lateral_squared_integral(&self, frequency_hz: f64, contact: &ContactPoint) -> f64 {
        let bending = self.lateral_waves(frequency_hz);
        let torsion = self.torsion_wave(frequency_hz);
        let h = contact.height_above_shear_centre;
        let wavenumbers = [
            bending.wavenumbers[0],
            bending.wavenumbers[1],
            torsion.wavenumber,
        ];
        let amplitudes = [
            bending.amplitudes[0],
            bending.amplitudes[1],
            h * h * torsion.amplitude,
        ];
        wave_sum_squared_integral(&wavenumbers, &amplitudes)
    }
}

/// The waves of the coupled track at one frequency ([`CoupledTrack::waves`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackWaves {
    /// Vertical bending, per unit vertical force.
    pub vertical: RailWaves,
    /// Lateral bending of the shear centre, per unit lateral force.
    pub lateral: RailWaves,
    /// Torsion, per unit moment.
    pub torsion: TorsionWave,
}

impl TrackWaves {
    /// The rail receptance at `contact` ([`CoupledTrack::contact_receptance`]).
    pub fn contact_receptance(&self, contact: &ContactPoint) -> [[Complex64; 2]; 2] {
        let vertical = self.vertical.receptance(0.0);
        let lateral = self.lateral.receptance(0.0);
        let torsion = self.torsion.receptance(0.0);
        let e = contact.lateral_offset;
        let h = contact.height_above_shear_centre;
        let cross = e * h * torsion;
        [
            [vertical + e * e * torsion, cross],
            [cross, lateral + h * h * torsion],
        ]
    }
}
