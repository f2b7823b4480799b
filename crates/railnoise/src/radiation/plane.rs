//! The 2D exterior Helmholtz problem of a long vibrating section, by boundary elements.
//!
//! Constant elements with collocation at their midpoints on the conventional boundary integral
//! equation ½ p(x) = ∫ [p ∂G/∂n_y − G ∂p/∂n_y] ds_y, with G = −(i/4) H₀⁽²⁾(kR) (and its image
//! in a rigid ground line when there is one), plus CHIEF rows at interior points,
//! 0 = ∫ [p ∂G/∂n_y − G ∂p/∂n_y] ds_y, solved together in the least-squares sense. The
//! boundary condition is ∂p/∂n = −iωρ₀ v_n.

use faer::Mat;
use num_complex::Complex64;

use super::boundary::{element_size, interior_points, mesh, Element};
use super::collocation::{weighted_power, weighted_square, Collocation};
use super::quadrature::{ElementRules, GaussRule};
use super::special::{hankel2_0, hankel2_1};
use super::{Medium, Section};
use crate::error::{Allowed, Error, Result};
use crate::units::{require_non_negative, require_positive, Unit};

/// How a section is meshed and solved.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneOptions {
    /// Elements per acoustic wavelength at the frequency solved (at least).
    pub elements_per_wavelength: f64,
    /// Elements on the perimeter at least, whatever the frequency: the geometry's own
    /// resolution at low frequencies.
    pub min_elements: usize,
    /// A rigid ground line z = `ground` \[m\] below the section (image Green's function); the
    /// fluid is then the half-plane above it.
    pub ground: Option<f64>,
    /// Wavenumber k_x of a wave along the body [rad/m]: the section is solved at
    /// k = √(k₀² − k_x²) and radiates per unit length of a wave e^{−ik_x x}. Zero for the plain
    /// 2D problem; it must stay below k₀ (a slower wave radiates no power).
    pub axial_wavenumber: f64,
    /// Interior (CHIEF) points added against the irregular frequencies.
    pub chief_points: usize,
}

impl Default for PlaneOptions {
    /// 10 elements per wavelength and 100 on the perimeter at least, free field, k_x = 0,
    /// 16 CHIEF points.
    fn default() -> Self {
        PlaneOptions {
            elements_per_wavelength: 10.0,
            min_elements: 100,
            ground: None,
            axial_wavenumber: 0.0,
            chief_points: 16,
        }
    }
}

/// A meshed section at one frequency, with its boundary-element system factored once for any
/// number of velocity distributions.
#[derive(Debug)]
pub struct PlaneRadiator {
    elements: Vec<Element>,
    perimeter: f64,
    ground: Option<f64>,
    frequency: f64,
    /// The 2D wavenumber k (k_eff when a wave travels along the body) [rad/m].
    k: f64,
    medium: Medium,
    /// The collocation and CHIEF rows, factored.
    system: Collocation,
}

/// A pressure and velocity distribution on a section's elements.
#[derive(Debug, Clone)]
pub struct PlaneField<'a> {
    radiator: &'a PlaneRadiator,
    /// Complex pressure amplitude at each element \[Pa\].
    pub pressure: Vec<Complex64>,
    /// Complex normal velocity amplitude of each element, outward [m/s].
    pub normal_velocity: Vec<Complex64>,
}

/// Radiation efficiencies of a section's rigid-body motions, referred to its perimeter P and
/// the rigid-body mean-square velocity: σ = W′ / (ρ₀c₀ P ½|V|²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBodyEfficiency {
    /// The frequency \[Hz\].
    pub frequency: f64,
    /// Vertical motion (along z).
    pub vertical: f64,
    /// Lateral motion (along y).
    pub lateral: f64,
}

impl PlaneRadiator {
    /// Meshes `section` for `frequency` \[Hz\] and factors its boundary-element system.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a non-positive frequency, fewer than 3 elements per
    /// wavelength, a ground line that is not below the section, or k_x ≥ k₀.
    pub fn new(
        section: &Section,
        frequency: f64,
        medium: &Medium,
        options: &PlaneOptions,
    ) -> Result<PlaneRadiator> {
        medium.validate()?;
        require_positive("frequency", frequency, Unit::HZ)?;
        require_non_negative("axial_wavenumber", options.axial_wavenumber, Unit::NONE)?;
        let k0 = medium.wavenumber(frequency);
        if options.axial_wavenumber >= k0 {
            return Err(Error::OutOfRange {
                parameter: "axial_wavenumber".into(),
                value: options.axial_wavenumber,
                unit: Unit::NONE,
                allowed: Allowed::Limit {
                    relation: "<",
                    name: "the acoustic wavenumber ω/c₀ [rad/m]".into(),
                    limit: k0,
                },
            });
        }
        if let Some(ground) = options.ground {
            if ground.is_nan() || ground >= section.lowest() {
                return Err(Error::OutOfRange {
                    parameter: "ground".into(),
                    value: ground,
                    unit: Unit::M,
                    allowed: Allowed::Limit {
                        relation: "<",
                        name: "the lowest point of the section".into(),
                        limit: section.lowest(),
                    },
                });
            }
        }
        let k = (k0 * k0 - options.axial_wavenumber.powi(2)).sqrt();
        let size = element_size(
            k,
            options.elements_per_wavelength,
            section.perimeter(),
            options.min_elements,
        )?;
        let elements = mesh(section.vertices(), true, size, false);
        let chief = interior_points(
            section.vertices(),
            &elements,
            options.chief_points,
            f64::NEG_INFINITY,
        );
        let kernel = Kernel {
            k,
            ground: options.ground,
        };
        let rows: Vec<[f64; 2]> = elements
            .iter()
            .map(Element::midpoint)
            .chain(chief.iter().copied())
            .collect();
        let (single, double) = kernel.matrices(&rows, &elements);
        Ok(PlaneRadiator {
            elements,
            perimeter: section.perimeter(),
            ground: options.ground,
            frequency,
            k,
            medium: *medium,
            system: Collocation::new(single, &double),
        })
    }

    /// The elements of the mesh.
    pub fn elements(&self) -> &[Element] {
        &self.elements
    }

    /// The perimeter P of the section (not of its mesh) that σ is referred to \[m\].
    pub fn perimeter(&self) -> f64 {
        self.perimeter
    }

    /// The surface pressure for the outward normal velocity amplitude `normal_velocity` of
    /// each element [m/s].
    ///
    /// # Errors
    /// [`Error::BoundaryElementSolve`] when the solution is not finite.
    ///
    /// # Panics
    /// When `normal_velocity` does not have one value per element.
    pub fn solve(&self, normal_velocity: &[Complex64]) -> Result<PlaneField<'_>> {
        assert_eq!(
            normal_velocity.len(),
            self.elements.len(),
            "one velocity per element"
        );
        let omega = std::f64::consts::TAU * self.frequency;
        let pressure = self
            .system
            .solve(normal_velocity, omega, self.medium.density)?;
        Ok(PlaneField {
            radiator: self,
            pressure,
            normal_velocity: normal_velocity.to_vec(),
        })
    }

    /// The field of a rigid-body motion of unit velocity amplitude along the unit vector
    /// `direction` ([0, 1] vertical, [1, 0] lateral).
    ///
    /// # Errors
    /// As [`PlaneRadiator::solve`].
    pub fn rigid_body(&self, direction: [f64; 2]) -> Result<PlaneField<'_>> {
        let velocity: Vec<Complex64> = self
            .elements
            .iter()
            .map(|e| {
                let n = e.normal();
                Complex64::new(n[0] * direction[0] + n[1] * direction[1], 0.0)
            })
            .collect();
        self.solve(&velocity)
    }

    /// σ of the rigid-body motion along `direction`, referred to P and the rigid-body
    /// mean-square velocity: W′ / (ρ₀c₀ P ½|V|²) with |V| = 1.
    ///
    /// # Errors
    /// As [`PlaneRadiator::solve`].
    pub fn rigid_body_efficiency(&self, direction: [f64; 2]) -> Result<f64> {
        let power = self.rigid_body(direction)?.power();
        Ok(power / (self.medium.impedance() * self.perimeter * 0.5))
    }
}

impl PlaneField<'_> {
    /// The radiated power per unit length from the surface, W′ = ½ Re ∫ p v_n* ds [W/m].
    pub fn power(&self) -> f64 {
        0.5 * weighted_power(&self.pressure, &self.normal_velocity, self.lengths())
    }

    /// The elements' lengths, their share of the perimeter [m].
    fn lengths(&self) -> impl Iterator<Item = f64> + '_ {
        self.radiator.elements.iter().map(Element::length)
    }

    /// σ referred to the mesh's perimeter and the mean-square normal velocity:
    /// W′ / (ρ₀c₀ ½ ∫|v_n|² ds).
    pub fn efficiency(&self) -> f64 {
        let mean_square = 0.5 * weighted_square(&self.normal_velocity, self.lengths());
        self.power() / (self.radiator.medium.impedance() * mean_square)
    }

    /// The far-field amplitude D(θ) in the direction (cos θ, sin θ) of the (y, z) plane, θ
    /// \[rad\] from the +y axis towards +z: p ≈ D(θ) e^{−ikr} / √r far from the section
    /// (origin at y = z = 0) [Pa·√m].
    pub fn far_field(&self, angle: f64) -> Complex64 {
        let k = self.radiator.k;
        let direction = [angle.cos(), angle.sin()];
        let rule = GaussRule::new(4);
        let omega = std::f64::consts::TAU * self.radiator.frequency;
        let mut sum = Complex64::new(0.0, 0.0);
        for (j, e) in self.radiator.elements.iter().enumerate() {
            let flux = Complex64::new(0.0, -omega * self.radiator.medium.density)
                * self.normal_velocity[j];
            for (a, b) in self.radiator.kernel().images(e) {
                let normal = normal_of(a, b);
                let length = (b[0] - a[0]).hypot(b[1] - a[1]);
                let slope = Complex64::new(
                    0.0,
                    k * (direction[0] * normal[0] + direction[1] * normal[1]),
                );
                for (t, w) in rule.nodes.iter().zip(&rule.weights) {
                    let y = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
                    let phase =
                        Complex64::from_polar(1.0, k * (direction[0] * y[0] + direction[1] * y[1]));
                    sum += (self.pressure[j] * slope - flux) * phase * (w * length);
                }
            }
        }
        // −(i/4) H₀⁽²⁾(kR) → −(i/4) √(2/(πkr)) e^{−i(kr − π/4)} e^{ik x̂·y}.
        Complex64::new(0.0, -0.25)
            * (2.0 / (std::f64::consts::PI * k)).sqrt()
            * Complex64::from_polar(1.0, std::f64::consts::FRAC_PI_4)
            * sum
    }

    /// The radiated power per unit length from the far field, W′ = ∫ k|D|²/(2ρ₀ω) dθ over the
    /// fluid's angles (the half-plane above a ground line) [W/m]; equal to [`Self::power`] for
    /// an exact solution, so their difference measures the error of the discretisation.
    pub fn far_field_power(&self) -> f64 {
        let radiator = self.radiator;
        let radius = radiator
            .elements
            .iter()
            .map(|e| e.midpoint()[0].hypot(e.midpoint()[1]))
            .fold(0.0, f64::max);
        let ground_depth = radiator.ground.map_or(0.0, f64::abs);
        // The trapezoidal rule is spectrally accurate for the periodic |D|²; its bandwidth is
        // about 2k times the radius of the sources (images included).
        let count = (8.0 * radiator.k * (radius + 2.0 * ground_depth)) as usize + 64;
        let step = std::f64::consts::TAU / count as f64;
        let total: f64 = (0..count)
            .map(|i| self.far_field(i as f64 * step).norm_sqr())
            .sum::<f64>()
            * step;
        // Over a ground line the field is symmetric about it: half of the full circle.
        let total = if radiator.ground.is_some() {
            0.5 * total
        } else {
            total
        };
        let omega = std::f64::consts::TAU * radiator.frequency;
        radiator.k * total / (2.0 * radiator.medium.density * omega)
    }
}

impl PlaneRadiator {
    fn kernel(&self) -> Kernel {
        Kernel {
            k: self.k,
            ground: self.ground,
        }
    }
}

/// σ of the vertical and lateral rigid-body motions of `section` at each frequency \[Hz\].
///
/// # Errors
/// As [`PlaneRadiator::new`] and [`PlaneRadiator::solve`].
pub fn rigid_body_efficiencies(
    section: &Section,
    frequencies: &[f64],
    medium: &Medium,
    options: &PlaneOptions,
) -> Result<Vec<RigidBodyEfficiency>> {
    frequencies
        .iter()
        .map(|&frequency| {
            let radiator = PlaneRadiator::new(section, frequency, medium, options)?;
            Ok(RigidBodyEfficiency {
                frequency,
                vertical: radiator.rigid_body_efficiency([0.0, 1.0])?,
                lateral: radiator.rigid_body_efficiency([1.0, 0.0])?,
            })
        })
        .collect()
}

/// The outward normal of the element from `a` to `b` (counter-clockwise boundary).
fn normal_of(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    Element {
        start: a,
        end: b,
        arc_length: 0.0,
    }
    .normal()
}

/// The 2D Green's function at wavenumber k, with an image in the line z = ground.
#[derive(Debug, Clone, Copy)]
struct Kernel {
    k: f64,
    ground: Option<f64>,
}

impl Kernel {
    /// The element and, over a ground line, its mirror image, as (start, end) with the ends
    /// swapped so that the image's normal is the mirrored normal.
    fn images(&self, e: &Element) -> impl Iterator<Item = ([f64; 2], [f64; 2])> {
        let mirror = self.ground.map(|g| {
            (
                [e.end[0], 2.0 * g - e.end[1]],
                [e.start[0], 2.0 * g - e.start[1]],
            )
        });
        std::iter::once((e.start, e.end)).chain(mirror)
    }

    /// ∫ G and ∫ ∂G/∂n_y over each element (and its image) seen from each row point.
    fn matrices(
        &self,
        rows: &[[f64; 2]],
        elements: &[Element],
    ) -> (Mat<Complex64>, Mat<Complex64>) {
        let mut single = Mat::<Complex64>::zeros(rows.len(), elements.len());
        let mut double = Mat::<Complex64>::zeros(rows.len(), elements.len());
        let (rules, log) = (ElementRules::new(), GaussRule::new(16));
        for (i, &x) in rows.iter().enumerate() {
            for (j, e) in elements.iter().enumerate() {
                let (mut g, mut h) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
                for (image, (a, b)) in self.images(e).enumerate() {
                    let (gi, hi) = if i == j && image == 0 {
                        (self.self_single(e.length(), &log), Complex64::new(0.0, 0.0))
                    } else {
                        self.element(x, a, b, &rules, 0)
                    };
                    g += gi;
                    h += hi;
                }
                single[(i, j)] = g;
                double[(i, j)] = h;
            }
        }
        (single, double)
    }

    /// (∫ G ds, ∫ ∂G/∂n_y ds) over the segment a–b from x, bisected as [`ElementRules`] asks.
    fn element(
        &self,
        x: [f64; 2],
        a: [f64; 2],
        b: [f64; 2],
        rules: &ElementRules,
        depth: usize,
    ) -> (Complex64, Complex64) {
        let length = (b[0] - a[0]).hypot(b[1] - a[1]);
        let distance = super::boundary::distance_to_segment(x, a, b);
        let Some(rule) = rules.choose(distance, length, depth) else {
            let m = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
            let (g1, h1) = self.element(x, a, m, rules, depth + 1);
            let (g2, h2) = self.element(x, m, b, rules, depth + 1);
            return (g1 + g2, h1 + h2);
        };
        let normal = normal_of(a, b);
        let (mut g, mut h) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
        for (t, w) in rule.nodes.iter().zip(&rule.weights) {
            let d = [
                x[0] - (a[0] + t * (b[0] - a[0])),
                x[1] - (a[1] + t * (b[1] - a[1])),
            ];
            let r = d[0].hypot(d[1]);
            let kr = self.k * r;
            // G = −(i/4) H₀⁽²⁾(kR); ∂G/∂n_y = −(ik/4) H₁⁽²⁾(kR) (x − y)·n_y / R.
            g += Complex64::new(0.0, -0.25) * hankel2_0(kr) * (w * length);
            let projection = (d[0] * normal[0] + d[1] * normal[1]) / r;
            h += Complex64::new(0.0, -0.25 * self.k) * hankel2_1(kr) * (projection * w * length);
        }
        (g, h)
    }

    /// ∫ G ds over a straight element of `length` from its own midpoint: the logarithm
    /// −(1/2π) ln t of G is integrated exactly, 2∫₀^{L/2} −(1/2π) ln t dt = −(L/2π)(ln(L/2) − 1),
    /// and the bounded rest by Gauss. (∫ ∂G/∂n_y vanishes there: (x − y)·n_y = 0.)
    fn self_single(&self, length: f64, rule: &GaussRule) -> Complex64 {
        let half = 0.5 * length;
        let exact = -(length / std::f64::consts::TAU) * (half.ln() - 1.0);
        let rest: Complex64 = rule
            .nodes
            .iter()
            .zip(&rule.weights)
            .map(|(s, w)| {
                let t = s * half;
                (Complex64::new(0.0, -0.25) * hankel2_0(self.k * t)
                    + t.ln() / std::f64::consts::TAU)
                    * *w
            })
            .sum();
        exact + rest * length
    }
}
