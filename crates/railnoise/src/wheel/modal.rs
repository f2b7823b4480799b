//! A wheel described by its modes: the modal receptance at the contact point.
//!
//! Conventions, stated once for the wheel modules:
//! - Directions at the contact point: radial (outwards from the axle; at the bottom of the
//!   wheel this is vertically downwards, the paper's positive direction for the wheel),
//!   axial (along the axle, positive from the flange side of the rim to the field side) and
//!   circumferential (the rolling direction; positive θ).
//! - Modes of order n ≥ 1 come in pairs of equal frequency. A [`WheelMode`] stores the pair
//!   once: the orientation u_r = U cos nθ, u_z = W cos nθ, u_θ = V sin nθ with θ = 0 at the
//!   contact point, so its contact-point shape is (U, W, 0); the partner, rotated by π/2n,
//!   has (0, 0, −V) there. Radial and axial forces excite only the first, circumferential
//!   forces only the second. Order-0 modes are single and have (U, W, V).
//! - Shapes are mass-normalised (φᵀ M φ = 1 over the whole 3D wheel) [kg^-1/2].
//! - Receptance = displacement / force [m/N], time dependence e^{iωt}, hysteretic modal
//!   damping: α_jk(ω) = Σ φ_j φ_k / (ω_n² (1 + iη_n) − ω²), summed over every orientation.

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// A direction at the contact point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ContactDirection {
    /// Radial, outwards from the axle (vertically downwards at the contact point).
    Radial,
    /// Axial, from the flange side of the rim towards the field side (lateral).
    Axial,
    /// Circumferential, along the tread (longitudinal).
    Circumferential,
}

/// Which displacement component dominates a mode's kinetic energy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeFamily {
    /// Out of the wheel plane (axial, "out-of-plane" modes).
    Axial,
    /// In the wheel plane, mainly radial.
    Radial,
    /// In the wheel plane, mainly circumferential (including torsion about the axle).
    Circumferential,
}

/// Mass-normalised mode-shape amplitudes at the contact point [kg^-1/2].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactShape {
    /// Radial amplitude U.
    pub radial: f64,
    /// Axial amplitude W.
    pub axial: f64,
    /// Circumferential amplitude V.
    pub circumferential: f64,
}

/// One wheel mode (a pair of orientations for n ≥ 1; see the module documentation).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelMode {
    /// Circumferential order n: the number of nodal diameters.
    pub order: u32,
    /// Natural frequency \[Hz\].
    #[serde(rename = "natural_frequency_hz")]
    pub natural_frequency: f64,
    /// Modal loss factor η [-].
    pub loss_factor: f64,
    /// Dominant displacement component.
    pub family: ModeFamily,
    /// Number of nodal circles (sign changes of the dominant component along the radius).
    pub nodal_circles: u32,
    /// Shape at the contact point [kg^-1/2].
    pub contact_shape: ContactShape,
    /// Shape (U, W, V) at each of [`ModalWheel::surface_nodes`] [kg^-1/2]; may be empty for
    /// modes brought from elsewhere without it.
    #[serde(default)]
    pub surface_shape: Vec<[f64; 3]>,
}

/// Modal loss factors by circumferential order.
///
/// The lightly damped wheel modes have loss factors around 1e-4 (section 5.1). Modes with
/// n = 0 and n = 1 move the hub and couple to the axle, which damps them much more: the
/// defaults are the damping ratios commonly used for them with TWINS, ζ = 1e-3 (n = 0) and
/// ζ = 1e-2 (n = 1) (Thompson, *Railway Noise and Vibration*, 2009, ch. 5), as η = 2ζ.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DampingRule {
    /// Loss factor of n = 0 modes [-].
    pub order_0: f64,
    /// Loss factor of n = 1 modes [-].
    pub order_1: f64,
    /// Loss factor of modes with n ≥ 2 [-].
    pub higher_orders: f64,
}

impl Default for DampingRule {
    fn default() -> Self {
        DampingRule {
            order_0: 2e-3,
            order_1: 2e-2,
            higher_orders: 1e-4,
        }
    }
}

impl DampingRule {
    /// The loss factor for a mode of order `order`.
    pub fn loss_factor(&self, order: u32) -> f64 {
        match order {
            0 => self.order_0,
            1 => self.order_1,
            _ => self.higher_orders,
        }
    }

    /// Checks that every loss factor is finite and ≥ 0.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] naming the field.
    pub fn validate(&self) -> Result<()> {
        use crate::units::{require_non_negative, Unit};
        require_non_negative("loss_factor_n0", self.order_0, Unit::NONE)?;
        require_non_negative("loss_factor_n1", self.order_1, Unit::NONE)?;
        require_non_negative("loss_factor", self.higher_orders, Unit::NONE)
    }
}

/// Largest magnitude of a mass-normalised mode shape value [1/√kg] a modes file may hold:
/// φ = 1/√m for a modal mass m, so 1e3 is a mode of 1 mg. A wheel's modes have modal masses of
/// kilograms (|φ| below about 1); the bound lets any real part through and keeps φ² and the
/// receptances finite.
pub const MAX_MODE_SHAPE: f64 = 1e3;

/// Highest natural frequency a modes file may hold \[Hz\]: a hundred times the highest band.
pub const MAX_NATURAL_FREQUENCY_HZ: f64 = 1e6;

/// A wheel as a set of modes, from [`crate::wheel::fe::modal_analysis`] or from any FE
/// package through [`ModalWheel::from_json`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModalWheel {
    /// Contact point (r, z) \[m\].
    #[serde(rename = "contact_point_m")]
    pub contact_point: [f64; 2],
    /// Natural frequencies up to this limit were kept \[Hz\].
    #[serde(rename = "frequency_limit_hz")]
    pub frequency_limit: f64,
    /// Mass of the wheel itself \[kg\] (for information; the modes carry the dynamics).
    #[serde(rename = "wheel_mass_kg")]
    pub wheel_mass: f64,
    /// Points (r, z) \[m\] of the wheel surface at which the modes' `surface_shape` is given.
    #[serde(rename = "surface_nodes_m", default)]
    pub surface_nodes: Vec<[f64; 2]>,
    /// The modes, by order and then frequency.
    pub modes: Vec<WheelMode>,
    /// Unsprung mass moving rigidly with the bore \[kg\], for modes computed with the bore held
    /// (the default): the wheelset's rigid-body motion adds −1/(m ω²) to the radial and axial
    /// point receptances, the hub/axle contribution of a wheel on an unsprung axle. Zero for a
    /// free wheel or a hub mass already in the finite-element model.
    #[serde(rename = "axle_mass_kg", default)]
    pub axle_mass: f64,
}

impl WheelMode {
    /// Σ φ_j φ_k over the mode's orientations at the contact point, for components j, k
    /// (0 radial, 1 axial, 2 circumferential).
    fn participation(&self, j: usize, k: usize) -> f64 {
        let s = self.contact_shape;
        let shape = [s.radial, s.axial, s.circumferential];
        if self.order == 0 {
            return shape[j] * shape[k];
        }
        // Orientation cos nθ: (U, W, 0); orientation sin nθ: (0, 0, −V).
        let cos = [shape[0], shape[1], 0.0];
        let sin = [0.0, 0.0, -shape[2]];
        cos[j] * cos[k] + sin[j] * sin[k]
    }
}

fn component(direction: ContactDirection) -> usize {
    match direction {
        ContactDirection::Radial => 0,
        ContactDirection::Axial => 1,
        ContactDirection::Circumferential => 2,
    }
}

impl ModalWheel {
    /// Receptance at the contact point [m/N]: displacement in `response` per unit force in
    /// `force` at angular frequency `omega` [rad/s] (conventions in the module doc). It is
    /// symmetric in the two directions (reciprocity).
    pub fn receptance(
        &self,
        omega: f64,
        response: ContactDirection,
        force: ContactDirection,
    ) -> Complex64 {
        let (j, k) = (component(response), component(force));
        let rigid = if self.axle_mass > 0.0 && j == k && j < 2 && omega != 0.0 {
            Complex64::new(-1.0 / (self.axle_mass * omega * omega), 0.0)
        } else {
            Complex64::new(0.0, 0.0)
        };
        rigid
            + self
                .modes
                .iter()
                .map(|mode| {
                    let omega_n = 2.0 * std::f64::consts::PI * mode.natural_frequency;
                    let denominator = Complex64::new(
                        omega_n * omega_n - omega * omega,
                        omega_n * omega_n * mode.loss_factor,
                    );
                    mode.participation(j, k) / denominator
                })
                .sum::<Complex64>()
    }

    /// Sets every mode's loss factor from `rule`.
    pub fn apply_damping(&mut self, rule: &DampingRule) {
        for mode in &mut self.modes {
            mode.loss_factor = rule.loss_factor(mode.order);
        }
    }

    /// Checks the data: finite non-negative frequencies and loss factors, finite shapes, and
    /// surface shapes that match the surface nodes.
    ///
    /// # Errors
    /// [`Error::ModalData`] saying which mode and field is wrong.
    pub fn validate(&self) -> Result<()> {
        let bad = |message: String| Err(Error::ModalData { message });
        // A positive axle mass adds −1/(m ω²): below a gram it would swamp every mode.
        if !(self.axle_mass == 0.0 || (1e-3..=1e6).contains(&self.axle_mass)) {
            return bad(format!(
                "axle_mass_kg = {} must be 0 (no axle) or 0.001 to 1e6 kg",
                self.axle_mass
            ));
        }
        if !(self.frequency_limit.is_finite() && self.frequency_limit > 0.0) {
            return bad(format!(
                "frequency_limit_hz = {} must be finite and > 0",
                self.frequency_limit
            ));
        }
        for (i, mode) in self.modes.iter().enumerate() {
            let s = mode.contact_shape;
            if !(mode.natural_frequency.is_finite() && mode.natural_frequency >= 0.0) {
                return bad(format!(
                    "mode {i}: natural_frequency_hz = {} must be finite and >= 0",
                    mode.natural_frequency
                ));
            }
            if !(mode.loss_factor.is_finite() && mode.loss_factor >= 0.0) {
                return bad(format!(
                    "mode {i}: loss_factor = {} must be finite and >= 0",
                    mode.loss_factor
                ));
            }
            if mode.natural_frequency > MAX_NATURAL_FREQUENCY_HZ {
                return bad(format!(
                    "mode {i}: natural_frequency_hz = {} is above {MAX_NATURAL_FREQUENCY_HZ:e} \
                     Hz, far beyond any band the model uses",
                    crate::units::Unit::NONE.number(mode.natural_frequency)
                ));
            }
            if let Some(x) = [s.radial, s.axial, s.circumferential]
                .into_iter()
                .chain(mode.surface_shape.iter().flatten().copied())
                .find(|x| x.is_nan() || x.abs() > MAX_MODE_SHAPE)
            {
                return bad(format!(
                    "mode {i}: a shape value of {} 1/√kg is not a mass-normalised mode of a \
                     wheel (at most {MAX_MODE_SHAPE} in magnitude, a modal mass of 1 mg)",
                    crate::units::Unit::NONE.number(x)
                ));
            }
            if !mode.surface_shape.is_empty()
                && mode.surface_shape.len() != self.surface_nodes.len()
            {
                return bad(format!(
                    "mode {i}: surface_shape has {} points but surface_nodes_m has {}",
                    mode.surface_shape.len(),
                    self.surface_nodes.len()
                ));
            }
        }
        Ok(())
    }

    /// The modal data as JSON (floats written so that they read back exactly).
    ///
    /// # Errors
    /// [`Error::ModalData`] if serialisation fails (non-finite numbers).
    pub fn to_json(&self) -> Result<String> {
        serde_json::to_string_pretty(self).map_err(|e| Error::ModalData {
            message: e.to_string(),
        })
    }

    /// Reads modal data from JSON and validates it.
    ///
    /// # Errors
    /// [`Error::ModalData`] for malformed JSON, unknown keys or invalid values.
    pub fn from_json(text: &str) -> Result<Self> {
        let wheel: ModalWheel = serde_json::from_str(text).map_err(|e| Error::ModalData {
            message: e.to_string(),
        })?;
        wheel.validate()?;
        Ok(wheel)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mode(order: u32, frequency: f64, shape: [f64; 3]) -> WheelMode {
        WheelMode {
            order,
            natural_frequency: frequency,
            loss_factor: 1e-4,
            family: ModeFamily::Axial,
            nodal_circles: 0,
            contact_shape: ContactShape {
                radial: shape[0],
                axial: shape[1],
                circumferential: shape[2],
            },
            surface_shape: Vec::new(),
        }
    }

    fn wheel() -> ModalWheel {
        ModalWheel {
            axle_mass: 0.0,
            contact_point: [0.46, 0.0],
            frequency_limit: 6000.0,
            wheel_mass: 350.0,
            surface_nodes: Vec::new(),
            modes: vec![
                mode(0, 0.0, [0.0, 0.05, 0.0]),
                mode(2, 400.0, [0.01, 0.08, 0.03]),
            ],
        }
    }

    #[test]
    fn single_mode_receptance_is_the_oscillator() {
        let w = wheel();
        let omega = 2.0 * std::f64::consts::PI * 300.0;
        let omega_n = 2.0 * std::f64::consts::PI * 400.0;
        let h = w.receptance(omega, ContactDirection::Radial, ContactDirection::Radial);
        let expected = 0.01 * 0.01
            / Complex64::new(omega_n * omega_n - omega * omega, omega_n * omega_n * 1e-4);
        assert!((h - expected).norm() < 1e-15 * expected.norm());
        // The rigid axial mode (ω_n = 0) is the mass line −φ²/ω².
        let a = w.receptance(omega, ContactDirection::Axial, ContactDirection::Axial);
        let mass_line = -0.05 * 0.05 / (omega * omega);
        let flexible = 0.08 * 0.08
            / Complex64::new(omega_n * omega_n - omega * omega, omega_n * omega_n * 1e-4);
        assert!((a - mass_line - flexible).norm() < 1e-15 * a.norm());
    }

    #[test]
    fn orientations_split_in_plane_forces() {
        let w = wheel();
        let omega = 1000.0;
        use ContactDirection::*;
        // n = 2: radial and circumferential belong to different orientations.
        assert_eq!(
            w.receptance(omega, Radial, Circumferential),
            Complex64::new(0.0, 0.0)
        );
        assert!(w.receptance(omega, Circumferential, Circumferential).norm() > 0.0);
        for (a, b) in [(Radial, Axial), (Axial, Circumferential)] {
            assert_eq!(w.receptance(omega, a, b), w.receptance(omega, b, a));
        }
    }

    #[test]
    fn json_rejects_unknown_keys_and_bad_values() {
        let json = wheel().to_json().unwrap();
        assert!(ModalWheel::from_json(&json.replace("\"loss_factor\"", "\"loss\"")).is_err());
        let mut w = wheel();
        w.modes[1].loss_factor = -1.0;
        let err = ModalWheel::from_json(&w.to_json().unwrap())
            .unwrap_err()
            .to_string();
        assert!(err.contains("mode 1: loss_factor"), "{err}");
        let mut w = wheel();
        w.modes[0].surface_shape = vec![[0.0; 3]];
        assert!(w.validate().is_err());
    }

    #[test]
    fn damping_rule_by_order() {
        let mut w = wheel();
        w.apply_damping(&DampingRule::default());
        assert_eq!(w.modes[0].loss_factor, 2e-3);
        assert_eq!(w.modes[1].loss_factor, 1e-4);
    }
}
