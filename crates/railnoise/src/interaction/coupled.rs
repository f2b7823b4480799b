//! The linear wheel/rail interaction in the vertical and lateral directions at one frequency:
//! the 2 × 2 form of eq. (9) that frequency-domain rolling-noise models solve.
//!
//! # Signs
//! Those of [`crate::interaction::linear`], extended to a vector: F = (F_v, F_l) is the contact
//! force on the rail (F_v positive in compression, F_l positive along the lateral axis of the
//! rail's receptance), −F acts on the wheel; the roughness R acts in the vertical direction
//! only. With A_W, A_C, A_R the 2 × 2 receptance matrices of the wheel, the contact spring and
//! the rail at the contact, in (vertical, lateral) order and in the direction of the force on
//! each body, the wheel moves by X_W = −A_W F, the rail by X_R = A_R F, and the spring deforms
//! by A_C F = X_W − X_R − (R, 0)ᵀ, hence
//!
//! > F = −(A_W + A_C + A_R)⁻¹ (R, 0)ᵀ.
//!
//! Without cross terms (A_vl = A_lv = 0 in every matrix) the lateral force vanishes and F_v is
//! eq. (9), F = −R/(α^W + α^C + α^R), to the last digit.

use num_complex::Complex64;

use crate::error::{Error, Result};

/// A 2 × 2 receptance matrix [m/N], rows the response and columns the force, (vertical,
/// lateral) order.
pub type Receptance2 = [[Complex64; 2]; 2];

/// The three receptance matrices at the contact at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactReceptances {
    /// Wheel, A_W (at the contact point, in the direction of the force on the wheel).
    pub wheel: Receptance2,
    /// Contact spring: the vertical Hertz and the lateral (tangential) compliance, 1/k each.
    pub contact: [Complex64; 2],
    /// Rail, A_R.
    pub rail: Receptance2,
}

/// The response of the coupled interaction to a unit vertical roughness at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoupledResponse {
    /// Contact force on the rail per unit roughness, (vertical, lateral) [N/m].
    pub force: [Complex64; 2],
    /// Wheel displacement at the contact per unit roughness, X_W = −A_W F [m/m].
    pub wheel: [Complex64; 2],
    /// Rail displacement at the contact per unit roughness, X_R = A_R F [m/m].
    pub rail: [Complex64; 2],
}

impl ContactReceptances {
    /// A_W + A_C + A_R.
    pub fn sum(&self) -> Receptance2 {
        let mut sum = [[Complex64::new(0.0, 0.0); 2]; 2];
        for (i, row) in sum.iter_mut().enumerate() {
            for (j, value) in row.iter_mut().enumerate() {
                let contact = if i == j {
                    self.contact[i]
                } else {
                    Complex64::new(0.0, 0.0)
                };
                *value = self.wheel[i][j] + contact + self.rail[i][j];
            }
        }
        sum
    }

    /// The forces and displacements per unit vertical roughness. Solved through the Schur
    /// complement of the lateral term, F_v = −1/(M_vv − M_vl M_lv / M_ll), F_l = −M_lv F_v / M_ll
    /// (M the sum), so that without cross terms F_v is eq. (9)'s −1/M_vv exactly.
    ///
    /// # Errors
    /// [`Error::Numerical`] when the lateral or the reduced vertical compliance is zero or not
    /// finite (a system with no lateral compliance at all, or a singular one).
    pub fn response(&self) -> Result<CoupledResponse> {
        let m = self.sum();
        let finite_nonzero = |z: Complex64| z.is_finite() && z.norm() > 0.0;
        if !finite_nonzero(m[1][1]) {
            return Err(singular("the lateral compliance", m[1][1]));
        }
        let reduced = m[0][0] - m[0][1] * m[1][0] / m[1][1];
        if !finite_nonzero(reduced) {
            return Err(singular("the reduced vertical compliance", reduced));
        }
        let vertical = -1.0 / reduced;
        let lateral = -m[1][0] * vertical / m[1][1];
        let force = [vertical, lateral];
        let apply = |a: &Receptance2| {
            [
                a[0][0] * force[0] + a[0][1] * force[1],
                a[1][0] * force[0] + a[1][1] * force[1],
            ]
        };
        let wheel = apply(&self.wheel).map(|x| -x);
        Ok(CoupledResponse {
            force,
            wheel,
            rail: apply(&self.rail),
        })
    }
}

fn singular(what: &str, value: Complex64) -> Error {
    Error::Numerical(format!(
        "the wheel/rail interaction is singular: {what} is {value} m/N (wheel + contact + rail)"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(re: f64, im: f64) -> Complex64 {
        Complex64::new(re, im)
    }

    /// Receptances of the size of a wheel and a track near 1 kHz, cross terms `cross`.
    fn receptances(cross: Complex64) -> ContactReceptances {
        ContactReceptances {
            wheel: [[c(-2.1e-10, -3e-12), cross], [cross, c(4.0e-9, -7e-11)]],
            contact: [c(1.0e-9, 0.0), c(2.5e-9, 0.0)],
            rail: [
                [c(3.3e-10, -4.4e-10), 0.3 * cross],
                [0.3 * cross, c(1.2e-9, -9e-10)],
            ],
        }
    }

    #[test]
    fn without_cross_terms_the_vertical_force_is_eq_9_to_the_last_digit() {
        let r = receptances(c(0.0, 0.0));
        let response = r.response().unwrap();
        let eq9 = -1.0 / (r.wheel[0][0] + r.contact[0] + r.rail[0][0]);
        assert_eq!(response.force[0], eq9);
        assert_eq!(response.force[1], c(0.0, 0.0));
    }

    #[test]
    fn the_force_solves_the_coupled_equations() {
        let r = receptances(c(5e-10, -2e-11));
        let response = r.response().unwrap();
        let m = r.sum();
        // M F = −(1, 0): residuals at the round-off of |M||F| ~ 1.
        let rows = [
            m[0][0] * response.force[0] + m[0][1] * response.force[1] + 1.0,
            m[1][0] * response.force[0] + m[1][1] * response.force[1],
        ];
        for residual in rows {
            assert!(residual.norm() < 1e-12, "{residual}");
        }
        // The contact's deformation closes the gap: X_W − X_R − (R, 0) = A_C F.
        for i in 0..2 {
            let roughness = if i == 0 { 1.0 } else { 0.0 };
            let gap = response.wheel[i] - response.rail[i] - roughness;
            let spring = r.contact[i] * response.force[i];
            assert!((gap - spring).norm() < 1e-12, "{i}: {gap} vs {spring}");
        }
    }

    #[test]
    fn a_system_without_lateral_compliance_is_refused() {
        let mut r = receptances(c(0.0, 0.0));
        r.wheel[1][1] = c(0.0, 0.0);
        r.contact[1] = c(0.0, 0.0);
        r.rail[1][1] = c(0.0, 0.0);
        let error = r.response().unwrap_err();
        assert!(
            error.to_string().contains("the lateral compliance"),
            "{error}"
        );
    }
}
