//! The lateral (tangential) stiffness of the wheel/rail contact without slip, for the
//! frequency-domain interaction in the lateral direction.
//!
//! Mindlin's no-slip solution for a circular contact of radius a between two elastic bodies
//! (Mindlin 1949; Johnson, *Contact Mechanics*, 1985, §7.2): a tangential force Q displaces the
//! bodies' distant points relative to each other by δ = Q/(8a) [(2 − ν₁)/G₁ + (2 − ν₂)/G₂], so
//! for wheel and rail of one steel k = 4 G a/(2 − ν), G = E/(2(1 + ν)). The wheel/rail contact
//! is an ellipse; it is taken as the circle of the same area, a = √(a_x a_y), an approximation
//! for the moderate axis ratios of wheel/rail contacts (7.2 × 5.4 mm for the paper's at 100 kN).

use crate::contact::ContactGeometry;
use crate::error::Result;

/// Lateral contact stiffness [N/m] under the static `load` \[N\] for `geometry`'s ellipse and
/// steel: k = 4 G √(a_x a_y)/(2 − ν).
///
/// # Errors
/// Those of [`ContactGeometry::semi_axes`].
pub fn lateral_contact_stiffness(geometry: &ContactGeometry, load: f64) -> Result<f64> {
    let (along, across) = geometry.semi_axes(load)?;
    let nu = geometry.poisson_ratio;
    let shear_modulus = geometry.youngs_modulus / (2.0 * (1.0 + nu));
    Ok(4.0 * shear_modulus * (along * across).sqrt() / (2.0 - nu))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lateral_stiffness_is_of_the_order_of_the_vertical_and_grows_as_the_cube_root_of_the_load(
    ) {
        let geometry = ContactGeometry::wu_thompson_2002();
        let k = lateral_contact_stiffness(&geometry, 100e3).unwrap();
        // Vertical, 3/2 C_H^{2/3} W^{1/3}: the lateral is 4G a/(2 − ν) against the vertical's
        // 2 E* a-ish, E* = E/(2(1 − ν²)): a ratio of about 0.8 for steel.
        let vertical = geometry
            .hertz_contact()
            .unwrap()
            .linearised_stiffness(100e3)
            .unwrap();
        let ratio = k / vertical;
        assert!(
            (0.6..1.0).contains(&ratio),
            "{k:e} vs {vertical:e}: {ratio}"
        );
        let doubled = lateral_contact_stiffness(&geometry, 200e3).unwrap();
        // a ∝ W^{1/3} exactly for a Hertz ellipse: round-off.
        assert!((doubled / k - 2f64.cbrt()).abs() < 1e-9, "{}", doubled / k);
    }
}
