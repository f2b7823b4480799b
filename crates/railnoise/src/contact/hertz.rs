//! The Hertzian contact spring with loss of contact, eq. (8c).
//!
//! f = C_H δ^{3/2} for a compression δ > 0 and f = 0 otherwise. C_H is given, or computed from
//! the radii of the wheel and rail and the steel's elastic constants.

use serde::{Deserialize, Serialize};

use crate::contact::complete_integrals;
use crate::error::Result;
use crate::units::{require_between, require_positive, Unit};

/// The contact spring between wheel and rail.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HertzContact {
    /// Hertz constant C_H [N/m^1.5].
    pub constant: f64,
}

impl Default for HertzContact {
    /// C_H = 93.7 GN/m^1.5, section 4.3.
    fn default() -> Self {
        HertzContact {
            constant: crate::paper::HERTZ_CONSTANT,
        }
    }
}

impl HertzContact {
    /// A contact with a given constant.
    ///
    /// # Errors
    /// A non-positive or non-finite constant.
    pub fn new(constant: f64) -> Result<Self> {
        require_positive("hertz_constant", constant, Unit::new("N/m^1.5", 1.0))?;
        Ok(HertzContact { constant })
    }

    /// Contact force \[N\] at compression δ \[m\], eq. (8c).
    #[inline]
    pub fn force(&self, compression: f64) -> f64 {
        if compression > 0.0 {
            self.constant * compression * compression.sqrt()
        } else {
            0.0
        }
    }

    /// Static compression (W/C_H)^{2/3} \[m\] under a load W \[N\].
    pub fn static_compression(&self, load: f64) -> f64 {
        (load / self.constant).powf(2.0 / 3.0)
    }

    /// Length along the rail of the contact patch under a load W \[N\], 2a \[m\], for steel of
    /// Young's modulus E \[Pa\] and Poisson's ratio ν.
    ///
    /// Of the equivalent circular contact of C_H = (4/3) E* √R_e (Johnson, eq. 4.33) with
    /// E* = E / (2(1 − ν²)): R_e = (3 C_H / 4E*)², δ = (W/C_H)^{2/3} and a = √(R_e δ). The
    /// real patch is an ellipse somewhat longer along the rail (R′ > R″); the circle is the
    /// scale to compare a defect's length with. For the paper's case (93.7 GN/m^1.5, 100 kN)
    /// 2a = 12.5 mm.
    pub fn patch_length(&self, load: f64, youngs_modulus: f64, poisson_ratio: f64) -> f64 {
        let reduced = youngs_modulus / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
        let radius = (3.0 * self.constant / (4.0 * reduced)).powi(2);
        2.0 * (radius * self.static_compression(load.max(0.0))).sqrt()
    }

    /// Tangent stiffness df/dδ = (3/2) C_H^{2/3} f^{1/3} [N/m] at a contact force f \[N\].
    pub fn stiffness_at(&self, force: f64) -> f64 {
        1.5 * self.constant.powf(2.0 / 3.0) * force.max(0.0).cbrt()
    }

    /// The contact spring linearised at the static load W \[N\]: k_H = (3/2) C_H^{2/3} W^{1/3}
    /// [N/m], whose receptance α^C = 1/k_H enters eq. (9).
    ///
    /// # Errors
    /// A non-positive or non-finite load (a spring unloaded has no stiffness to linearise).
    pub fn linearised_stiffness(&self, static_load: f64) -> Result<f64> {
        require_positive("static_load", static_load, Unit::N)?;
        Ok(self.stiffness_at(static_load))
    }
}

/// How C_H follows from the contact geometry.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum HertzMethod {
    /// The circular contact of equal area: C_H = (4/3) E* √R_e with R_e = √(R′R″)
    /// (Johnson, Contact Mechanics, eq. 4.33, with the ellipticity corrections set to 1).
    /// Reproduces the paper's 93.7 GN/m^1.5.
    #[default]
    EquivalentSphere,
    /// Hertz's elliptical contact solved exactly with complete elliptic integrals.
    Elliptic,
}

/// Radii and elastic constants of wheel and rail at the contact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactGeometry {
    /// Wheel rolling radius \[m\].
    pub wheel_radius: f64,
    /// Transverse radius of the wheel tread \[m\]; infinite for a conical or cylindrical tread.
    pub wheel_transverse_radius: f64,
    /// Transverse radius of the railhead crown \[m\]. 0.3 m: the crown radius of UIC 60 rail.
    pub rail_head_transverse_radius: f64,
    /// Young's modulus of wheel and rail steel \[Pa\]. 210 GPa, as Table 1 for the rail.
    pub youngs_modulus: f64,
    /// Poisson's ratio of wheel and rail steel [-]. 0.3 for steel.
    pub poisson_ratio: f64,
    /// How C_H is computed from these.
    pub method: HertzMethod,
}

impl ContactGeometry {
    /// The geometry behind the paper's constant: a 0.46 m wheel with a cylindrical tread on a
    /// UIC 60 railhead (crown radius 0.3 m), E = 210 GPa, ν = 0.3, equivalent sphere.
    ///
    /// C_H = (4/3) · 210e9/(2(1 − 0.3²)) · (0.46 · 0.3)^{1/4} = 93.77 GN/m^1.5, the paper's
    /// 93.7 GN/m^1.5 to 0.1 %. The exact elliptical solution of the same geometry gives
    /// 94.13 GN/m^1.5 (+0.45 %).
    pub fn wu_thompson_2002() -> Self {
        ContactGeometry {
            wheel_radius: crate::paper::WHEEL_RADIUS,
            wheel_transverse_radius: f64::INFINITY,
            rail_head_transverse_radius: 0.3,
            youngs_modulus: 210e9,
            poisson_ratio: 0.3,
            method: HertzMethod::EquivalentSphere,
        }
    }

    /// The Hertz constant of this geometry.
    ///
    /// The relative curvatures are A = 1/(2 R_wheel) along the rail and
    /// B = (1/R_tread + 1/R_rail)/2 across it; E* = E/(2(1 − ν²)) for two bodies of the same
    /// steel.
    ///
    /// # Errors
    /// Non-positive radii or modulus, a Poisson's ratio outside (0, 0.5).
    pub fn hertz_contact(&self) -> Result<HertzContact> {
        self.validate()?;
        let a = 0.5 / self.wheel_radius;
        let b = 0.5 * (1.0 / self.wheel_transverse_radius + 1.0 / self.rail_head_transverse_radius);
        let modulus = self.reduced_modulus();
        let constant = match self.method {
            HertzMethod::EquivalentSphere => {
                let equivalent_radius = 0.5 / (a * b).sqrt();
                4.0 / 3.0 * modulus * equivalent_radius.sqrt()
            }
            HertzMethod::Elliptic => elliptic_constant(a.min(b), a.max(b), modulus),
        };
        HertzContact::new(constant)
    }

    /// Semi-axes of Hertz's contact ellipse under a load W \[N\]: (along the rail, across it)
    /// \[m\], whatever [`ContactGeometry::method`] says about C_H.
    ///
    /// With relative curvatures A ≤ B (the smaller along the major axis) and the eccentricity e
    /// of [`ContactGeometry::hertz_contact`], Johnson's eqs. (3.64)–(3.66) give
    /// p₀ = A E* G a²/b and W = (2/3)π a b p₀, so the major semi-axis is
    /// a = [3W / (2π A E* G)]^{1/3} with G = e²/(K(e) − E(e)), and the minor b = a √(1 − e²).
    /// For equal curvatures (G → 4/π) this is the circle a = (3WR/4E*)^{1/3}, R = 1/(2A)
    /// (Johnson, eq. 4.22). For the paper's geometry (0.46 m wheel on a 0.3 m crown) at 100 kN,
    /// 7.16 mm along the rail and 5.39 mm across.
    ///
    /// # Errors
    /// As for [`ContactGeometry::hertz_contact`]; a non-positive load.
    pub fn semi_axes(&self, load: f64) -> Result<(f64, f64)> {
        self.validate()?;
        require_positive("load", load, Unit::N)?;
        let along = 0.5 / self.wheel_radius;
        let across =
            0.5 * (1.0 / self.wheel_transverse_radius + 1.0 / self.rail_head_transverse_radius);
        let (small, large) = (along.min(across), along.max(across));
        let e = eccentricity(large / small);
        let (k, big_e) = complete_integrals(e);
        // K − E ≈ (π/4) e² cancels as e → 0: there G = (4/π)/(1 + 3e²/8) + O(e⁴) instead.
        let g = if e < 1e-3 {
            4.0 / std::f64::consts::PI / (1.0 + 0.375 * e * e)
        } else {
            e * e / (k - big_e)
        };
        let major =
            (3.0 * load / (2.0 * std::f64::consts::PI * small * self.reduced_modulus() * g)).cbrt();
        let minor = major * (1.0 - e * e).sqrt();
        // The major axis lies along the direction of the smaller relative curvature.
        Ok(if along <= across {
            (major, minor)
        } else {
            (minor, major)
        })
    }

    /// E* = E/(2(1 − ν²)) for two bodies of the same steel (Johnson, eq. 4.22) [Pa].
    fn reduced_modulus(&self) -> f64 {
        self.youngs_modulus / (2.0 * (1.0 - self.poisson_ratio * self.poisson_ratio))
    }

    fn validate(&self) -> Result<()> {
        require_positive("wheel_radius", self.wheel_radius, Unit::M)?;
        if self.wheel_transverse_radius.is_nan() || self.wheel_transverse_radius <= 0.0 {
            return Err(crate::units::limit_error(
                "wheel_transverse_radius",
                self.wheel_transverse_radius,
                Unit::M,
                ">",
                "zero (omit it for a conical tread)",
                0.0,
            ));
        }
        require_positive(
            "rail_head_transverse_radius",
            self.rail_head_transverse_radius,
            Unit::M,
        )?;
        require_positive("youngs_modulus", self.youngs_modulus, Unit::PA)?;
        require_between("poisson_ratio", self.poisson_ratio, 0.0, 0.5, Unit::NONE)
    }
}

/// C_H of an elliptical Hertz contact with relative curvatures A ≤ B [1/m].
///
/// With e the eccentricity of the contact ellipse (semi-axes a ≥ b, e² = 1 − b²/a²),
/// Johnson's eqs. (3.64)–(3.66) give B/A = [(a/b)² E(e) − K(e)] / [K(e) − E(e)],
/// δ = p₀ b K(e)/E* and P = (2/3)π a b p₀. Eliminating a, b and p₀:
/// C_H = P/δ^{3/2} = (2π/3) E* / (K^{3/2} √(A G)) with G = e²/(K − E).
fn elliptic_constant(a: f64, b: f64, modulus: f64) -> f64 {
    let ratio = b / a;
    if ratio < 1.0 + 1e-9 {
        return 4.0 / 3.0 * modulus * (0.5 / a).sqrt();
    }
    let e = eccentricity(ratio);
    let (k, big_e) = complete_integrals(e);
    let g = e * e / (k - big_e);
    2.0 * std::f64::consts::PI / 3.0 * modulus / (k.powf(1.5) * (a * g).sqrt())
}

/// The eccentricity e of the contact ellipse for a ratio B/A ≥ 1 of the relative curvatures:
/// the root of B/A = [(a/b)² E(e) − K(e)] / [K(e) − E(e)] (Johnson, eq. 3.64 over 3.65),
/// 0 for equal curvatures.
fn eccentricity(ratio: f64) -> f64 {
    if ratio < 1.0 + 1e-9 {
        return 0.0;
    }
    let curvature_ratio = |e: f64| {
        let (k, big_e) = complete_integrals(e);
        (big_e / (1.0 - e * e) - k) / (k - big_e)
    };
    // B/A grows monotonically with e: bisect.
    let (mut low, mut high) = (1e-6, 1.0 - 1e-15);
    for _ in 0..200 {
        let mid = 0.5 * (low + high);
        if curvature_ratio(mid) < ratio {
            low = mid;
        } else {
            high = mid;
        }
    }
    0.5 * (low + high)
}

/// The semi-axis along the rail of the Hertz contact ellipse \[m\] of a wheel of rolling radius
/// R \[m\] with a cylindrical tread on a railhead of crown radius R_rail \[m\] under a load W \[N\],
/// both of steel (E \[Pa\], ν): [`ContactGeometry::semi_axes`]. For a fixed crown radius it
/// grows as W^{1/3} and, nearly, as R^{2/3}: the length that sets the contact filter (k a).
///
/// # Errors
/// Non-positive load, radii or modulus, a Poisson's ratio outside (0, 0.5).
pub fn contact_half_length(
    load: f64,
    wheel_radius: f64,
    rail_head_radius: f64,
    youngs_modulus: f64,
    poisson_ratio: f64,
) -> Result<f64> {
    let geometry = ContactGeometry {
        wheel_radius,
        wheel_transverse_radius: f64::INFINITY,
        rail_head_transverse_radius: rail_head_radius,
        youngs_modulus,
        poisson_ratio,
        method: HertzMethod::Elliptic,
    };
    Ok(geometry.semi_axes(load)?.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::Error;

    #[test]
    fn static_compression_inverts_the_force_law() {
        let contact = HertzContact::default();
        let delta = contact.static_compression(100e3);
        assert!((contact.force(delta) - 100e3).abs() < 1e-9);
        assert_eq!(contact.force(-1e-6), 0.0);
        // k_H = 1.5 C^(2/3) W^(1/3)
        let k = contact.stiffness_at(100e3);
        assert!((k - 1.5 * 93.7e9f64.powf(2.0 / 3.0) * 100e3f64.cbrt()).abs() < 1.0);
        assert_eq!(contact.linearised_stiffness(100e3).unwrap(), k);
    }

    #[test]
    fn an_unloaded_contact_cannot_be_linearised() {
        for load in [0.0, -50e3, f64::NAN] {
            let err = HertzContact::default()
                .linearised_stiffness(load)
                .unwrap_err();
            assert!(
                matches!(&err, Error::OutOfRange { parameter, .. } if parameter == "static_load"),
                "{err}"
            );
        }
    }

    #[test]
    fn equal_curvatures_give_the_sphere() {
        let mut geometry = ContactGeometry::wu_thompson_2002();
        geometry.rail_head_transverse_radius = geometry.wheel_radius;
        let sphere = geometry.hertz_contact().unwrap().constant;
        geometry.method = HertzMethod::Elliptic;
        let elliptic = geometry.hertz_contact().unwrap().constant;
        assert!((sphere - elliptic).abs() < 1e-6 * sphere);
    }

    #[test]
    fn the_elliptic_solution_approaches_the_sphere_as_curvatures_meet() {
        // Near B/A = 1 the elliptic path must join the circular limit smoothly.
        let modulus = 1.15e11;
        let circular = elliptic_constant(1.0, 1.0, modulus);
        let nearly = elliptic_constant(1.0, 1.001, modulus);
        assert!(
            (nearly / circular - 1.0).abs() < 1e-3,
            "{nearly} vs {circular}"
        );
    }

    #[test]
    fn the_ellipse_carries_the_load_its_constant_says() {
        // Two routes to the same compression: δ = (W/C_H)^{2/3} from the constant, and
        // δ = A G a² K(e) from the semi-axes (Johnson, eq. 3.66 with p₀ = A E* G a²/b).
        // They share only the eccentricity, so agreement to rounding checks a and b.
        let mut geometry = ContactGeometry::wu_thompson_2002();
        geometry.method = HertzMethod::Elliptic;
        let load = 100e3;
        let (along, across) = geometry.semi_axes(load).unwrap();
        let from_constant = geometry.hertz_contact().unwrap().static_compression(load);
        let e = (1.0 - (across / along).powi(2)).sqrt();
        let (k, big_e) = complete_integrals(e);
        let from_axes = 0.5 / geometry.wheel_radius * e * e / (k - big_e) * along * along * k;
        assert!(
            (from_axes / from_constant - 1.0).abs() < 1e-9,
            "{from_axes} vs {from_constant}"
        );
        // The numbers the doc comment quotes, to its 0.01 mm.
        assert!(
            (along - 7.16e-3).abs() < 5e-6 && (across - 5.39e-3).abs() < 5e-6,
            "{along} {across}"
        );
        // W^{1/3} exactly, at a fixed geometry.
        let double = geometry.semi_axes(2.0 * load).unwrap().0;
        assert!((double / along - 2f64.cbrt()).abs() < 1e-12);
        assert_eq!(
            contact_half_length(load, 0.46, 0.3, 210e9, 0.3).unwrap(),
            along
        );
    }

    #[test]
    fn equal_curvatures_give_the_circle_of_johnson_4_22() {
        let mut geometry = ContactGeometry::wu_thompson_2002();
        geometry.rail_head_transverse_radius = geometry.wheel_radius;
        let (along, across) = geometry.semi_axes(50e3).unwrap();
        let circle =
            (3.0 * 50e3 * geometry.wheel_radius / (4.0 * geometry.reduced_modulus())).cbrt();
        assert!(
            (along / circle - 1.0).abs() < 1e-12 && along == across,
            "{along} {circle}"
        );
    }

    #[test]
    fn bad_geometry_names_the_field() {
        let mut geometry = ContactGeometry::wu_thompson_2002();
        geometry.poisson_ratio = 0.7;
        let err = geometry.hertz_contact().unwrap_err();
        assert!(err.to_string().contains("poisson_ratio"), "{err}");
    }
}
