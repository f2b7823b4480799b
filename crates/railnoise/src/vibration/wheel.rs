//! The finite-element wheel's response to the contact force and the sound power it radiates,
//! per one-third-octave band, from the modes and their radiation table.
//!
//! # From the contact force to modal velocities
//! The coupled interaction ([`crate::interaction::ContactReceptances`]) gives the force F =
//! (F_v, F_l) on the rail per unit roughness; the wheel carries −F. At the contact point the
//! wheel's radial direction is vertically downwards and its axial direction (flange to field
//! side) the rail's lateral axis, so the force on the wheel in its own directions is
//! (f_r, f_a) = (−F_v, −F_l) and the wheel's 2 × 2 receptance in the coupled solve is
//! [[α_rr, α_ra], [α_ar, α_aa]] unchanged ([`wheel_receptance`]). Mode m (one orientation, cos
//! nθ, the one radial and axial forces excite) responds with the modal coordinate
//! q_m = (U_m f_r + W_m f_a)/(ω_m²(1 + iη_m) − ω²) and the modal velocity q̇_m = iω q_m
//! ([`modal_velocities`]).
//!
//! # From modal velocities to sound power
//! The radiation table holds, per mode and band, the power P_m,b at unit modal velocity
//! ([`super::WheelRadiationRow`]): the power of mode m is |q̇_m|² P_m,b, at every
//! frequency of band b (the table's value at the band's centre). Modes radiate incoherently:
//! their interference, which matters only where two modes of one order respond alike in one
//! band, is left out. The axial and radial parts use the table's powers of the axial and of the
//! radial surface motion alone; they do not add up to the whole (they interfere).

use num_complex::Complex64;

use super::WheelRadiationTable;
use crate::error::{Error, Result};
use crate::interaction::Receptance2;
use crate::wheel::{ContactDirection, LumpedWheel, ModalWheel};

/// The wheel's receptance matrix at the contact in (vertical, lateral) order [m/N] at angular
/// frequency `omega` [rad/s]: radial and axial terms of the modes and the axle's rigid body.
pub fn wheel_receptance(wheel: &ModalWheel, omega: f64) -> Receptance2 {
    use ContactDirection::{Axial, Radial};
    [
        [
            wheel.receptance(omega, Radial, Radial),
            wheel.receptance(omega, Radial, Axial),
        ],
        [
            wheel.receptance(omega, Axial, Radial),
            wheel.receptance(omega, Axial, Axial),
        ],
    ]
}

/// A lumped wheel's receptance matrix at the contact in (vertical, lateral) order [m/N] at
/// `omega` [rad/s], for the coupled solve with the time-domain wheels (Figs. 7, 15): the
/// chain's vertical receptance, and laterally its masses moving as one rigid body,
/// −1/(ω² Σm) (a chain has no lateral flexibility); no cross terms. It has no modes, so
/// nothing of it radiates: with it the noise model gives the track's power only.
pub fn lumped_wheel_receptance(wheel: &LumpedWheel, omega: f64) -> Receptance2 {
    let zero = Complex64::new(0.0, 0.0);
    let lateral = Complex64::new(-1.0 / (omega * omega * wheel.total_mass()), 0.0);
    [[wheel.receptance(omega), zero], [zero, lateral]]
}

/// Modal velocities q̇_m [√kg·m/s] of every mode of `wheel` at `omega` [rad/s] for the force
/// `force_on_rail` (vertical, lateral) \[N\] (the wheel carries its opposite).
pub fn modal_velocities(
    wheel: &ModalWheel,
    omega: f64,
    force_on_rail: [Complex64; 2],
) -> Vec<Complex64> {
    let (radial, axial) = (-force_on_rail[0], -force_on_rail[1]);
    wheel
        .modes
        .iter()
        .map(|mode| {
            let omega_n = std::f64::consts::TAU * mode.natural_frequency;
            let stiffness = Complex64::new(
                omega_n * omega_n - omega * omega,
                omega_n * omega_n * mode.loss_factor,
            );
            let shape = mode.contact_shape;
            let coordinate = (radial * shape.radial + axial * shape.axial) / stiffness;
            Complex64::new(0.0, omega) * coordinate
        })
        .collect()
}

/// The wheel's sound power at one frequency in band `band` of the table \[W\]: whole, axial
/// part, radial part.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelPower {
    /// The whole surface motion.
    pub total: f64,
    /// The axial surface motion alone.
    pub axial: f64,
    /// The radial surface motion alone.
    pub radial: f64,
}

/// The radiation table read by band: the power per unit modal velocity of each mode.
#[derive(Debug, Clone)]
pub struct WheelRadiator {
    /// Per band (the table's bands in order), per mode: (whole, axial, radial) power [W].
    powers: Vec<Vec<[f64; 3]>>,
    /// The bands' nominal frequencies [Hz].
    bands_hz: Vec<f64>,
}

impl WheelRadiator {
    /// The table's powers arranged by band; the table must have been checked against the
    /// wheel ([`WheelRadiationTable::check_matches`]).
    ///
    /// # Errors
    /// [`Error::RadiationTable`] when the table has no rows or is not one row per mode and
    /// band.
    pub fn new(table: &WheelRadiationTable) -> Result<WheelRadiator> {
        let modes = table.modes.len();
        if modes == 0 || table.rows.is_empty() || !table.rows.len().is_multiple_of(modes) {
            return Err(Error::RadiationTable {
                message: format!(
                    "{} rows for {modes} modes: not one row per mode and band",
                    table.rows.len()
                ),
            });
        }
        let bands = table.rows.len() / modes;
        let bands_hz = table.rows[..bands].iter().map(|r| r.band_hz).collect();
        let powers = (0..bands)
            .map(|b| {
                (0..modes)
                    .map(|m| {
                        let r = &table.rows[m * bands + b];
                        [r.power_w, r.power_axial_w, r.power_radial_w]
                    })
                    .collect()
            })
            .collect();
        Ok(WheelRadiator { powers, bands_hz })
    }

    /// The nominal frequencies of the table's bands \[Hz\].
    pub fn bands_hz(&self) -> &[f64] {
        &self.bands_hz
    }

    /// The power of the modal velocities `velocities` in band number `band` of the table.
    ///
    /// # Panics
    /// When `band` is beyond the table or `velocities` has not one value per mode.
    pub fn power(&self, band: usize, velocities: &[Complex64]) -> WheelPower {
        let powers = &self.powers[band];
        assert_eq!(powers.len(), velocities.len(), "one velocity per mode");
        let mut sum = WheelPower::default();
        for (p, v) in powers.iter().zip(velocities) {
            let square = v.norm_sqr();
            sum.total += square * p[0];
            sum.axial += square * p[1];
            sum.radial += square * p[2];
        }
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vibration::WheelRadiationRow;
    use crate::wheel::{ContactShape, ModeFamily, WheelMode};

    fn wheel() -> ModalWheel {
        let mode = |order, frequency, radial, axial| WheelMode {
            order,
            natural_frequency: frequency,
            loss_factor: 1e-3,
            family: ModeFamily::Axial,
            nodal_circles: 0,
            contact_shape: ContactShape {
                radial,
                axial,
                circumferential: 0.0,
            },
            surface_shape: Vec::new(),
        };
        ModalWheel {
            contact_point: [0.46, 0.0],
            frequency_limit: 6000.0,
            wheel_mass: 300.0,
            surface_nodes: Vec::new(),
            modes: vec![mode(2, 365.0, 0.02, 0.11), mode(0, 3009.0, 0.09, -0.01)],
            axle_mass: 600.0,
        }
    }

    #[test]
    fn a_lumped_wheel_on_the_crown_gives_the_vertical_force_of_eq_9() {
        use crate::interaction::ContactReceptances;
        use crate::track::{ContactPoint, CoupledTrack};
        // On the crown (e = 0) the rail has no vertical/lateral cross terms and the lumped
        // wheel none either: the 2 × 2 solve is eq. (9) with the chain, to the last digit.
        let chain = LumpedWheel::two_mass();
        let track = CoupledTrack::table_1();
        let (k_v, k_l) = (1.4e9, 1.0e9);
        for frequency in [63.0, 500.0, 2500.0] {
            let omega = std::f64::consts::TAU * frequency;
            let rail = track
                .waves(frequency)
                .contact_receptance(&ContactPoint::uic60_crown());
            let r = ContactReceptances {
                wheel: lumped_wheel_receptance(&chain, omega),
                contact: [(1.0 / k_v).into(), (1.0 / k_l).into()],
                rail,
            };
            let force = r.response().unwrap().force;
            let eq9 = -1.0 / (chain.receptance(omega) + 1.0 / k_v + rail[0][0]);
            assert_eq!(force[0], eq9, "{frequency} Hz");
            assert_eq!(force[1], Complex64::new(0.0, 0.0));
        }
    }

    #[test]
    fn the_receptance_matrix_is_reciprocal() {
        let a = wheel_receptance(&wheel(), 2000.0);
        assert_eq!(a[0][1], a[1][0]);
        assert!(a[0][1].norm() > 0.0);
    }

    #[test]
    fn modal_velocities_give_back_the_receptance_without_the_axle() {
        // Σ_m φ_m q_m = −A F for a unit vertical force on the rail (−1 on the wheel), the modes'
        // part of the receptance: round-off of two terms.
        let mut w = wheel();
        w.axle_mass = 0.0;
        let omega = 2500.0;
        let v = modal_velocities(
            &w,
            omega,
            [Complex64::new(1.0, 0.0), Complex64::new(0.0, 0.0)],
        );
        let displacement: Complex64 = w
            .modes
            .iter()
            .zip(&v)
            .map(|(m, v)| m.contact_shape.radial * v / Complex64::new(0.0, omega))
            .sum();
        let expected = -wheel_receptance(&w, omega)[0][0];
        assert!((displacement - expected).norm() < 1e-12 * expected.norm());
    }

    #[test]
    fn power_is_quadratic_in_the_modal_velocity() {
        let w = wheel();
        let row = |mode: usize, band_hz: f64, power: f64| WheelRadiationRow {
            n: w.modes[mode].order,
            family: ModeFamily::Axial,
            nodal_circles: 0,
            frequency_hz: w.modes[mode].natural_frequency,
            band_hz,
            sigma: 1.0,
            sigma_axial: 1.0,
            sigma_radial: 1.0,
            mode,
            power_w: power,
            power_axial_w: 0.8 * power,
            power_radial_w: 0.3 * power,
        };
        let air = crate::radiation::RadiationSettings {
            medium: crate::radiation::Medium::air(),
            elements_per_wavelength: 10.0,
            ground_distance: 0.01,
            sleeper: [2.5, 0.25],
        };
        let table = WheelRadiationTable::new(
            &w,
            &air,
            vec![
                row(0, 100.0, 2.0),
                row(0, 125.0, 3.0),
                row(1, 100.0, 5.0),
                row(1, 125.0, 7.0),
            ],
        );
        let radiator = WheelRadiator::new(&table).unwrap();
        assert_eq!(radiator.bands_hz(), &[100.0, 125.0]);
        let v = [Complex64::new(0.0, 2.0), Complex64::new(1.0, 1.0)];
        let p = radiator.power(1, &v);
        assert_eq!(p.total, 4.0 * 3.0 + 2.0 * 7.0);
        let doubled = radiator.power(1, &v.map(|x| 2.0 * x));
        assert_eq!(
            doubled.total,
            4.0 * p.total,
            "+6 dB of velocity is +6 dB of power"
        );
        assert!(
            (p.axial - 0.8 * p.total).abs() < 1e-12 && (p.radial - 0.3 * p.total).abs() < 1e-12
        );
    }
}
