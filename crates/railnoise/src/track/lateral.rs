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
use crate::units::{require_finite, require_non_negative, require_positive, Unit};

/// UIC 60 second moment of area about the vertical axis (lateral bending) I_z [m⁴]:
/// `crates/railnoise/data/uic60_rail_section_properties.csv` (source: the rolland rail
/// database, `rolland/database/rail/db_rail.py`, instance UIC60); the shipped outline gives
/// 511.96e-8.
pub const UIC60_LATERAL_SECOND_MOMENT: f64 = 512.30e-8;

/// UIC 60 Timoshenko shear coefficient for lateral bending κ_l [-]: the same CSV (second of
/// its "vertical, lateral" pair 0.4; 0.54).
pub const UIC60_LATERAL_SHEAR_COEFFICIENT: f64 = 0.54;

/// UIC 60 St Venant torsion constant J (I_t) [m⁴]: the same CSV.
pub const UIC60_TORSION_CONSTANT: f64 = 209.20e-8;

/// UIC 60 polar moment of area about the centroid I_p = I_y + I_z [m⁴]: the same CSV.
pub const UIC60_POLAR_MOMENT: f64 = 3550.60e-8;

/// UIC 60 height of the centroid above the shear centre d [m]. Derived from the shipped outline
/// (`crates/railnoise/data/uic60_rail_outline.csv`): centroid 80.9 mm above the foot; shear
/// centre by the flange approximation for lateral shear (each horizontal strip carries shear in
/// proportion to its share of I_z, so z_sc = ∫ z dI_z / I_z), 40.9 mm above the foot.
pub const UIC60_CENTROID_ABOVE_SHEAR_CENTRE: f64 = 0.0400;

/// UIC 60 height of the top of the head above the shear centre [m]: head top 172 mm above the
/// foot in the shipped outline, less the shear centre height of
/// [`UIC60_CENTROID_ABOVE_SHEAR_CENTRE`]; the default contact height h.
pub const UIC60_HEAD_ABOVE_SHEAR_CENTRE: f64 = 0.1311;

/// UIC 60 foot width [m]: the shipped outline (0.150 m wide at 7 mm above the foot).
pub const UIC60_FOOT_WIDTH: f64 = 0.150;

/// Lateral and torsional parameters of one rail per unit length, SI units; the vertical ones
/// (material, area, sleeper mass, beam theory, foundation layers) are those of the
/// [`TrackParameters`] beside them in [`CoupledTrack`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LateralParameters {
    /// Second moment of area about the vertical axis I_z [m⁴]. [`UIC60_LATERAL_SECOND_MOMENT`].
    pub rail_lateral_second_moment_of_area: f64,
    /// Timoshenko shear coefficient for lateral bending κ_l [-].
    /// [`UIC60_LATERAL_SHEAR_COEFFICIENT`].
    pub rail_lateral_shear_coefficient: f64,
    /// St Venant torsion constant J [m⁴]. [`UIC60_TORSION_CONSTANT`].
    pub rail_torsion_constant: f64,
    /// Polar moment of area about the centroid I_p [m⁴]. [`UIC60_POLAR_MOMENT`].
    pub rail_polar_moment_of_area: f64,
    /// Height of the centroid above the shear centre d [m]; adds A d² to the polar moment
    /// about the shear centre. [`UIC60_CENTROID_ABOVE_SHEAR_CENTRE`].
    pub centroid_above_shear_centre: f64,
    /// Lateral pad stiffness per unit length of rail [N/m²]. Assumed: 100 MN/m² (60 MN/m a
    /// pad at 0.6 m), about 1/6 of the vertical pad of Table 1, within the 1/5–1/10 range
    /// usually quoted for lateral/vertical pad stiffness; no citable value was at hand.
    pub lateral_pad_stiffness: f64,
    /// Lateral pad loss factor [-]. Assumed equal to the vertical pad's (Table 1: 0.25).
    pub lateral_pad_loss_factor: f64,
    /// Lateral ballast stiffness per unit length of rail [N/m²]. Assumed: 40 MN/m², about half
    /// the vertical ballast stiffness of Table 1; no citable value was at hand.
    pub lateral_ballast_stiffness: f64,
    /// Lateral ballast loss factor [-]. Assumed equal to the vertical one (Table 1: 1.0).
    pub lateral_ballast_loss_factor: f64,
    /// Rotational pad stiffness per unit length k_θ [N·m/rad per m = N]. Derived: the vertical
    /// pad of Table 1 spread uniformly over the foot width b gives k_θ = k_p b²/12
    /// (583 MN/m² × 0.150² m²/12 = 1.09 MN).
    pub rotational_pad_stiffness: f64,
    /// Rotational pad loss factor [-]: that of the vertical pad, whose stiffness it is.
    pub rotational_pad_loss_factor: f64,
}

impl LateralParameters {
    /// UIC 60 section constants with the lateral foundation described on each field, for the
    /// pads of `vertical` (its pad stiffness sets the rotational one).
    pub fn uic60(vertical: &TrackParameters) -> Self {
        LateralParameters {
            rail_lateral_second_moment_of_area: UIC60_LATERAL_SECOND_MOMENT,
            rail_lateral_shear_coefficient: UIC60_LATERAL_SHEAR_COEFFICIENT,
            rail_torsion_constant: UIC60_TORSION_CONSTANT,
            rail_polar_moment_of_area: UIC60_POLAR_MOMENT,
            centroid_above_shear_centre: UIC60_CENTROID_ABOVE_SHEAR_CENTRE,
            lateral_pad_stiffness: 100e6,
            lateral_pad_loss_factor: vertical.pad_loss_factor,
            lateral_ballast_stiffness: 40e6,
            lateral_ballast_loss_factor: vertical.ballast_loss_factor,
            rotational_pad_stiffness: vertical.pad_stiffness * UIC60_FOOT_WIDTH.powi(2) / 12.0,
            rotational_pad_loss_factor: vertical.pad_loss_factor,
        }
    }

    /// Checks every parameter: section constants and stiffnesses finite and > 0, loss factors
    /// finite and >= 0, the centroid offset finite.
    ///
    /// # Errors
    /// [`crate::Error::OutOfRange`] naming the first offending field.
    pub fn validate(&self) -> Result<()> {
        let positive = [
            (
                "rail_lateral_second_moment_of_area",
                self.rail_lateral_second_moment_of_area,
                Unit::M4,
            ),
            (
                "rail_lateral_shear_coefficient",
                self.rail_lateral_shear_coefficient,
                Unit::NONE,
            ),
            (
                "rail_torsion_constant",
                self.rail_torsion_constant,
                Unit::M4,
            ),
            (
                "rail_polar_moment_of_area",
                self.rail_polar_moment_of_area,
                Unit::M4,
            ),
            (
                "lateral_pad_stiffness",
                self.lateral_pad_stiffness,
                Unit::N_PER_M2,
            ),
            (
                "lateral_ballast_stiffness",
                self.lateral_ballast_stiffness,
                Unit::N_PER_M2,
            ),
            (
                "rotational_pad_stiffness",
                self.rotational_pad_stiffness,
                Unit::N,
            ),
        ];
        for (field, value, unit) in positive {
            require_positive(field, value, unit)?;
        }
        let loss_factors = [
            ("lateral_pad_loss_factor", self.lateral_pad_loss_factor),
            (
                "lateral_ballast_loss_factor",
                self.lateral_ballast_loss_factor,
            ),
            (
                "rotational_pad_loss_factor",
                self.rotational_pad_loss_factor,
            ),
        ];
        for (field, value) in loss_factors {
            require_non_negative(field, value, Unit::NONE)?;
        }
        require_finite(
            "centroid_above_shear_centre",
            self.centroid_above_shear_centre,
            Unit::M,
        )
    }
}

/// Where the wheel–rail force acts on the rail head (module conventions).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactPoint {
    /// Lateral offset e of the contact from the rail's plane of symmetry, positive towards the
    /// field side [m].
    pub lateral_offset: f64,
    /// Height h of the contact above the shear centre [m].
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
        let vertical = self.vertical.point_receptance(frequency_hz);
        let lateral = self.lateral_waves(frequency_hz).receptance(0.0);
        let torsion = self.torsion_wave(frequency_hz).receptance(0.0);
        let e = contact.lateral_offset;
        let h = contact.height_above_shear_centre;
        let cross = e * h * torsion;
        [
            [vertical + e * e * torsion, cross],
            [cross, lateral + h * h * torsion],
        ]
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::vibration::trapezoidal_squared_integral as trapezoidal;
    use crate::track::BeamTheory;

    fn log_frequencies(low: f64, high: f64, count: usize) -> impl Iterator<Item = f64> {
        let ratio = (high / low).powf(1.0 / (count - 1) as f64);
        (0..count).map(move |n| low * ratio.powi(n as i32))
    }

    /// A contact off the crown, so that every coupling term is present.
    fn off_crown() -> ContactPoint {
        ContactPoint {
            lateral_offset: 0.02,
            ..ContactPoint::uic60_crown()
        }
    }

    #[test]
    fn defaults_are_valid_and_a_bad_field_is_named() {
        CoupledTrack::table_1().validate().unwrap();
        let mut track = CoupledTrack::table_1();
        track.lateral.rotational_pad_stiffness = -1.0;
        let message = track.validate().unwrap_err().to_string();
        assert!(message.contains("rotational_pad_stiffness"), "{message}");
    }

    #[test]
    fn receptance_matrix_is_reciprocal() {
        let track = CoupledTrack::table_1();
        for f in [30.0, 800.0, 4000.0] {
            let a = track.contact_receptance(f, &off_crown());
            assert_eq!(a[0][1], a[1][0], "{f} Hz");
            assert!(a[0][1].norm() > 0.0, "{f} Hz: the cross term is present");
        }
    }

    #[test]
    fn uncoupled_vertical_term_is_the_vertical_receptance() {
        // e = 0 and h = 0: the same expression as TrackParameters::point_receptance plus 0·α_θ.
        let track = CoupledTrack::table_1();
        let centre = ContactPoint {
            lateral_offset: 0.0,
            height_above_shear_centre: 0.0,
        };
        for f in [10.0, 250.0, 1000.0, 5000.0] {
            let a = track.contact_receptance(f, &centre);
            assert_eq!(a[0][0], track.vertical.point_receptance(f), "{f} Hz");
            assert_eq!(a[0][1], Complex64::new(0.0, 0.0));
        }
    }

    #[test]
    fn lateral_bending_tends_to_the_static_beam_on_elastic_foundation() {
        // Euler–Bernoulli rail, 1 mHz: β/(2k) = 1/(8 EI_z β³), β⁴ = k/(4 EI_z) (Hetényi), with
        // the complex static foundation k and EI_z. The dynamic correction is of order
        // m ω²/k ≈ 1e-10, so 1e-6 leaves room only for rounding.
        let mut track = CoupledTrack::table_1();
        track.vertical.beam_theory = BeamTheory::EulerBernoulli;
        let bending = track.lateral_bending();
        let k = bending.foundation_stiffness(0.0);
        let stiffness = complex_stiffness(
            bending.rail_youngs_modulus * bending.rail_second_moment_of_area,
            bending.rail_loss_factor,
        );
        let beta = (k / (4.0 * stiffness)).powf(0.25);
        let static_value = 1.0 / (8.0 * stiffness * beta.powi(3));
        let lateral = track.contact_receptance(1e-3, &ContactPoint::uic60_crown())[1][1]
            - UIC60_HEAD_ABOVE_SHEAR_CENTRE.powi(2) * track.torsion_wave(1e-3).receptance(0.0);
        let error = (lateral / static_value - 1.0).norm();
        assert!(error < 1e-6, "relative error {error:e}");
    }

    #[test]
    fn torsion_tends_to_the_static_value() {
        // 1/(2√(GJ k_θ)) with complex GJ and k_θ; the rotary inertia changes it by
        // ρ I_p ω²/k_θ ≈ 1e-14 at 1 mHz.
        let track = CoupledTrack::table_1();
        let torsion = complex_stiffness(
            track.vertical.rail_shear_modulus * track.lateral.rail_torsion_constant,
            track.vertical.rail_loss_factor,
        );
        let foundation = complex_stiffness(
            track.lateral.rotational_pad_stiffness,
            track.lateral.rotational_pad_loss_factor,
        );
        let static_value = 1.0 / (2.0 * (torsion * foundation).sqrt());
        let error = (track.torsion_wave(1e-3).receptance(0.0) / static_value - 1.0).norm();
        assert!(error < 1e-6, "relative error {error:e}");
    }

    #[test]
    fn the_rail_absorbs_power_at_the_contact() {
        // With e^{iωt} the power into the rail is −ω/2 Fᴴ Im(A) F: −Im A must be positive
        // semi-definite (diagonals ≤ 0 and determinant of −Im A ≥ 0) from 10 Hz to 10 kHz.
        let track = CoupledTrack::table_1();
        for f in log_frequencies(10.0, 10e3, 301) {
            let a = track.contact_receptance(f, &off_crown());
            let (vv, ll, vl) = (-a[0][0].im, -a[1][1].im, -a[0][1].im);
            assert!(
                vv > 0.0 && ll > 0.0,
                "{f} Hz: Im A_vv {}, Im A_ll {}",
                -vv,
                -ll
            );
            let determinant = vv * ll - vl * vl;
            assert!(
                determinant >= -1e-12 * vv * ll,
                "{f} Hz: det {determinant:e}"
            );
        }
    }

    #[test]
    fn lateral_integrals_equal_quadrature() {
        // As in track::vibration: L = 30 / min |Im k|, 2·10⁶ trapezoidal steps; rounding and
        // the O(h²) rule are below 1e-8 here, the 1e-6 is what the closed forms must meet.
        let track = CoupledTrack::table_1();
        let contact = ContactPoint::uic60_crown();
        let h = contact.height_above_shear_centre;
        for f in [100.0, 1000.0, 5000.0] {
            let bending = track.lateral_waves(f);
            let torsion = track.torsion_wave(f);
            let slowest = bending
                .wavenumbers
                .iter()
                .chain([&torsion.wavenumber])
                .map(|k| k.im.abs())
                .fold(f64::INFINITY, f64::min);
            let length = 30.0 / slowest;
            let shear_centre = trapezoidal(|x| bending.receptance(x), length, 2_000_000);
            let error = (bending.squared_integral() / shear_centre - 1.0).abs();
            assert!(
                error < 1e-6,
                "{f} Hz, shear centre: relative error {error:e}"
            );
            let head = trapezoidal(
                |x| bending.receptance(x) + h * h * torsion.receptance(x),
                length,
                2_000_000,
            );
            let error = (track.head_lateral_squared_integral(f, &contact) / head - 1.0).abs();
            assert!(error < 1e-6, "{f} Hz, head: relative error {error:e}");
        }
    }

    #[test]
    fn negative_frequency_gives_the_conjugate() {
        let track = CoupledTrack::table_1();
        let plus = track.torsion_wave(700.0).receptance(1.1);
        let minus = track.torsion_wave(-700.0).receptance(1.1);
        assert!((minus / plus.conj() - 1.0).norm() < 1e-14);
    }

    #[test]
    fn section_constants_are_those_of_the_shipped_table() {
        // The constants are copies of the shipped table; exact equality keeps them one fact.
        let table = include_str!("../../data/uic60_rail_section_properties.csv");
        // Rows are `quantity,symbol,value,unit`; the quantity may be quoted and hold commas.
        let value = |symbol: &str| -> String {
            let key = format!(",{symbol},");
            let line = table
                .lines()
                .find(|l| l.contains(&key))
                .unwrap_or_else(|| panic!("no {symbol} in the table"));
            let after = line.split(&key).nth(1).unwrap();
            after.split(',').next().unwrap().to_string()
        };
        let number = |symbol: &str| value(symbol).parse::<f64>().unwrap();
        assert_eq!(number("I_z"), UIC60_LATERAL_SECOND_MOMENT);
        assert_eq!(number("I_t"), UIC60_TORSION_CONSTANT);
        assert_eq!(number("I_p"), UIC60_POLAR_MOMENT);
        let lateral_kappa = value("kappa")
            .split(';')
            .nth(1)
            .unwrap()
            .trim()
            .parse::<f64>();
        assert_eq!(lateral_kappa.unwrap(), UIC60_LATERAL_SHEAR_COEFFICIENT);
    }

    #[test]
    fn shear_centre_and_centroid_follow_from_the_outline() {
        // Horizontal strips of the shipped outline: centroid ∫z dA / A and shear centre
        // ∫z dI_z / I_z (flange approximation). 20000 strips resolve the 172 mm height to
        // 9 µm; the constants are rounded to 0.1 mm, hence the 0.1 mm tolerance.
        let outline = crate::radiation::uic60_outline();
        let (bottom, top) = outline
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[1]), hi.max(p[1]))
            });
        let width = |z: f64| {
            let mut crossings: Vec<f64> = (0..outline.len())
                .filter_map(|i| {
                    let (a, b) = (outline[i], outline[(i + 1) % outline.len()]);
                    ((a[1] - z) * (b[1] - z) < 0.0)
                        .then(|| a[0] + (z - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
                })
                .collect();
            crossings.sort_by(f64::total_cmp);
            crossings.chunks(2).map(|c| c[1] - c[0]).sum::<f64>()
        };
        let strips = 20_000;
        let dz = (top - bottom) / strips as f64;
        let (mut area, mut first, mut lateral, mut lateral_first) = (0.0, 0.0, 0.0, 0.0);
        for n in 0..strips {
            let z = bottom + (n as f64 + 0.5) * dz;
            let b = width(z);
            area += b * dz;
            first += z * b * dz;
            lateral += b.powi(3) / 12.0 * dz;
            lateral_first += z * b.powi(3) / 12.0 * dz;
        }
        let centroid = first / area;
        let shear_centre = lateral_first / lateral;
        let tolerance = 1e-4;
        let offset = centroid - shear_centre;
        assert!(
            (offset - UIC60_CENTROID_ABOVE_SHEAR_CENTRE).abs() < tolerance,
            "d = {offset}"
        );
        let head = top - shear_centre;
        assert!(
            (head - UIC60_HEAD_ABOVE_SHEAR_CENTRE).abs() < tolerance,
            "h = {head}"
        );
        // And I_z of the outline is the CSV's within 0.1 % (511.96e-8 against 512.30e-8).
        assert!(
            (lateral / UIC60_LATERAL_SECOND_MOMENT - 1.0).abs() < 1e-3,
            "I_z = {lateral:e}"
        );
    }
}
