//! The exterior Helmholtz problem of a body of revolution, one circumferential order at a time.
//!
//! A surface velocity v_n(s) cos nθ radiates p(s) cos nθ. Constant elements on the meridian
//! with collocation at their midpoints, the conventional integral equation
//! ½ p(x) = ∫ [p H_n − (∂p/∂n) G_n] r_y dl_y with the ring kernels of [`super::ring_kernel`],
//! CHIEF rows at interior points off the axis, least squares, ∂p/∂n = −iωρ₀ v_n.

use faer::Mat;
use num_complex::Complex64;

use super::boundary::{
    arc_lengths, check_edges, element_size, interior_points, interpolate, mesh, twice_signed_area,
    Element,
};
use super::collocation::{weighted_power, weighted_square, Collocation};
use super::quadrature::GaussRule;
use super::ring_kernel::RingKernel;
use super::special::bessel_j;
use super::Medium;
use crate::error::{Error, Result};
use crate::units::{require_positive, Unit};

/// The meridian of a body of revolution in the (r, z) plane \[m\]: either a polyline from the
/// axis to the axis (a solid body), or a closed loop off the axis (a ring, such as a wheel
/// with its bore).
#[derive(Debug, Clone, PartialEq)]
pub struct Meridian {
    /// Vertices in the counter-clockwise order of the (r, z) polygon the body's section makes.
    vertices: Vec<[f64; 2]>,
    /// Whether the vertices were reversed from the order given.
    reversed: bool,
    /// A closed loop (true) or a polyline between two points on the axis (false).
    closed: bool,
}

impl Meridian {
    /// The meridian through `points`, `[r, z]` with r ≥ 0, in either sense. It is a polyline
    /// from axis to axis when the first and last points have r = 0, and a closed loop (the
    /// first point not repeated) otherwise.
    ///
    /// # Errors
    /// [`Error::RadiatingBoundary`] for fewer than 2 points (3 for a loop), a negative or
    /// non-finite coordinate, a zero-length edge, a point on the axis other than the ends, or
    /// a zero area.
    pub fn new(points: &[[f64; 2]]) -> Result<Meridian> {
        let fail = |reason: String| Err(Error::RadiatingBoundary { reason });
        if points.len() < 2 {
            return fail(format!(
                "a meridian needs at least 2 points, got {}",
                points.len()
            ));
        }
        if let Some(i) = points
            .iter()
            .position(|p| p[0].is_nan() || p[0] < 0.0 || !p[0].is_finite() || !p[1].is_finite())
        {
            return fail(format!(
                "meridian point {i} = ({}, {}) m: r must be ≥ 0 and finite",
                points[i][0], points[i][1]
            ));
        }
        let n = points.len();
        let closed = !(points[0][0] == 0.0 && points[n - 1][0] == 0.0);
        let interior = if closed { 0..n } else { 1..n - 1 };
        if let Some(i) = interior.clone().find(|&i| points[i][0] == 0.0) {
            return fail(format!("meridian point {i} lies on the axis; only the two ends of an axis-to-axis meridian may"));
        }
        if closed && n < 3 {
            return fail(format!(
                "a closed meridian needs at least 3 points, got {n}"
            ));
        }
        check_edges(points, closed, "meridian")?;
        let twice_area = twice_signed_area(points);
        if twice_area == 0.0 {
            return fail("the meridian encloses no area".into());
        }
        let mut vertices = points.to_vec();
        let reversed = twice_area < 0.0;
        if reversed {
            vertices.reverse();
        }
        Ok(Meridian {
            vertices,
            reversed,
            closed,
        })
    }

    /// The vertices, in counter-clockwise order of the section \[m\].
    pub fn vertices(&self) -> &[[f64; 2]] {
        &self.vertices
    }

    /// The length of the meridian \[m\].
    pub fn length(&self) -> f64 {
        *arc_lengths(&self.vertices, self.closed)
            .last()
            .expect("edges")
    }

    /// The area of the surface of revolution \[m²\] (of the polygonal meridian).
    pub fn surface_area(&self) -> f64 {
        let n = self.vertices.len();
        let edges = if self.closed { n } else { n - 1 };
        (0..edges)
            .map(|i| {
                let (a, b) = (self.vertices[i], self.vertices[(i + 1) % n]);
                std::f64::consts::PI * (a[0] + b[0]) * (b[0] - a[0]).hypot(b[1] - a[1])
            })
            .sum()
    }
}

/// How a meridian is meshed and solved.
#[derive(Debug, Clone, PartialEq)]
pub struct AxisymmetricOptions {
    /// Elements per acoustic wavelength (at least).
    pub elements_per_wavelength: f64,
    /// Elements on the meridian at least, whatever the frequency.
    pub min_elements: usize,
    /// Interior (CHIEF) points added against the irregular frequencies.
    pub chief_points: usize,
}

impl Default for AxisymmetricOptions {
    /// 10 elements per wavelength, 40 on the meridian at least, 12 CHIEF points.
    fn default() -> Self {
        AxisymmetricOptions {
            elements_per_wavelength: 10.0,
            min_elements: 40,
            chief_points: 12,
        }
    }
}

/// A meshed meridian at one frequency and circumferential order, its system factored once.
#[derive(Debug)]
pub struct RingRadiator {
    meridian: Meridian,
    elements: Vec<Element>,
    order: usize,
    frequency: f64,
    k: f64,
    medium: Medium,
    /// The collocation and CHIEF rows, factored.
    system: Collocation,
}

/// Pressure and normal velocity on the elements of a body of revolution, both ∝ cos nθ.
#[derive(Debug, Clone)]
pub struct RingField<'a> {
    radiator: &'a RingRadiator,
    /// Complex pressure amplitude at each element (at θ = 0) \[Pa\].
    pub pressure: Vec<Complex64>,
    /// Complex outward normal velocity amplitude of each element (at θ = 0) [m/s].
    pub normal_velocity: Vec<Complex64>,
}

/// The radiation of a surface motion given by its axial and radial components, split by
/// component. Each σ is referred to the whole surface and the mean-square normal velocity of
/// the motion it belongs to (the axial part alone, the radial part alone, or both). Powers
/// below the round-off of the solve (σ below about 1e-15) may be 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalRadiation {
    /// Power of the whole motion \[W\].
    pub power: f64,
    /// Power of the axial component alone \[W\].
    pub power_axial: f64,
    /// Power of the radial component alone \[W\].
    pub power_radial: f64,
    /// σ of the whole motion.
    pub efficiency: f64,
    /// σ of the axial component.
    pub efficiency_axial: f64,
    /// σ of the radial component.
    pub efficiency_radial: f64,
}

impl RingRadiator {
    /// Meshes `meridian` for `frequency` \[Hz\] and factors the system of circumferential
    /// order `order`.
    ///
    /// # Errors
    /// [`Error::OutOfRange`] for a non-positive frequency or fewer than 3 elements per
    /// wavelength.
    pub fn new(
        meridian: &Meridian,
        order: usize,
        frequency: f64,
        medium: &Medium,
        options: &AxisymmetricOptions,
    ) -> Result<RingRadiator> {
        let mut one = RingRadiator::orders(meridian, &[order], frequency, medium, options)?;
        Ok(one.remove(0))
    }

    /// The systems of several circumferential orders on one mesh, their kernels from one set
    /// of φ samples (cheaper than each order alone by about the number of orders).
    ///
    /// # Errors
    /// As [`RingRadiator::new`].
    ///
    /// # Panics
    /// When `orders` is empty or not strictly ascending.
    pub fn orders(
        meridian: &Meridian,
        orders: &[usize],
        frequency: f64,
        medium: &Medium,
        options: &AxisymmetricOptions,
    ) -> Result<Vec<RingRadiator>> {
        medium.validate()?;
        require_positive("frequency", frequency, Unit::HZ)?;
        let k = medium.wavenumber(frequency);
        let size = element_size(
            k,
            options.elements_per_wavelength,
            meridian.length(),
            options.min_elements,
        )?;
        let elements = mesh(&meridian.vertices, meridian.closed, size, true);
        // Every order but 0 vanishes on the axis, where a CHIEF row would be empty.
        let r_max = meridian.vertices.iter().map(|p| p[0]).fold(0.0, f64::max);
        let min_r = if orders == [0] { 0.0 } else { 0.1 * r_max };
        let chief = interior_points(&meridian.vertices, &elements, options.chief_points, min_r);
        let kernel = RingKernel::new(k, orders);
        let rows: Vec<[f64; 2]> = elements
            .iter()
            .map(Element::midpoint)
            .chain(chief.iter().copied())
            .collect();
        let zeros = || Mat::<Complex64>::zeros(rows.len(), elements.len());
        let mut single: Vec<Mat<Complex64>> = orders.iter().map(|_| zeros()).collect();
        let mut double: Vec<Mat<Complex64>> = orders.iter().map(|_| zeros()).collect();
        let mut pairs = vec![[Complex64::new(0.0, 0.0); 2]; kernel.len()];
        for (i, &x) in rows.iter().enumerate() {
            for (j, e) in elements.iter().enumerate() {
                pairs.fill([Complex64::new(0.0, 0.0); 2]);
                if i == j {
                    kernel.self_element(&mut pairs, e);
                } else {
                    kernel.element(&mut pairs, x, e.start, e.end, 0);
                }
                for (o, pair) in pairs.iter().enumerate() {
                    single[o][(i, j)] = pair[0];
                    double[o][(i, j)] = pair[1];
                }
            }
        }
        Ok(orders
            .iter()
            .zip(single.into_iter().zip(&double))
            .map(|(&order, (single, double))| RingRadiator {
                meridian: meridian.clone(),
                elements: elements.clone(),
                order,
                frequency,
                k,
                medium: *medium,
                system: Collocation::new(single, double),
            })
            .collect())
    }

    /// The elements of the mesh (points `[r, z]`, normals `[n_r, n_z]`).
    pub fn elements(&self) -> &[Element] {
        &self.elements
    }

    /// The circumferential order n.
    pub fn order(&self) -> usize {
        self.order
    }

    /// ∫cos² nθ dθ: 2π for n = 0, π otherwise.
    fn circumference_factor(&self) -> f64 {
        if self.order == 0 {
            std::f64::consts::TAU
        } else {
            std::f64::consts::PI
        }
    }

    /// The surface pressure for the outward normal velocity amplitude of each element [m/s].
    ///
    /// # Errors
    /// [`Error::BoundaryElementSolve`] when the solution is not finite.
    ///
    /// # Panics
    /// When `normal_velocity` does not have one value per element.
    pub fn solve(&self, normal_velocity: &[Complex64]) -> Result<RingField<'_>> {
        assert_eq!(
            normal_velocity.len(),
            self.elements.len(),
            "one velocity per element"
        );
        let omega = std::f64::consts::TAU * self.frequency;
        let pressure = self
            .system
            .solve(normal_velocity, omega, self.medium.density)?;
        Ok(RingField {
            radiator: self,
            pressure,
            normal_velocity: normal_velocity.to_vec(),
        })
    }

    /// The outward normal velocity of each element [m/s] for a motion given at the meridian's
    /// vertices (in the order they were given to [`Meridian::new`]) as `[axial, radial]`
    /// velocity amplitudes [m/s], linearly interpolated along the meridian: per component,
    /// v_n = v_r n_r or v_z n_z with the motion averaged over the element.
    ///
    /// # Panics
    /// When `velocity` does not have one value per vertex.
    pub fn normal_velocity_parts(
        &self,
        velocity: &[[Complex64; 2]],
    ) -> (Vec<Complex64>, Vec<Complex64>) {
        assert_eq!(
            velocity.len(),
            self.meridian.vertices.len(),
            "one velocity per meridian vertex"
        );
        let mut velocity = velocity.to_vec();
        if self.meridian.reversed {
            velocity.reverse();
        }
        let arc = arc_lengths(&self.meridian.vertices, self.meridian.closed);
        let axial: Vec<Complex64> = velocity.iter().map(|v| v[0]).collect();
        let radial: Vec<Complex64> = velocity.iter().map(|v| v[1]).collect();
        let rule = GaussRule::new(4);
        let (total, closed) = (*arc.last().expect("edges"), self.meridian.closed);
        // The mean of the interpolated motion over the element's surface of revolution
        // (weighted by r) rather than its midpoint value: exact for a linear motion on a
        // straight element.
        let mean = |values: &[Complex64], e: &Element| -> Complex64 {
            let (mut sum, mut area) = (Complex64::new(0.0, 0.0), 0.0);
            for (t, w) in rule.nodes.iter().zip(&rule.weights) {
                let s = e.arc_length + (t - 0.5) * e.length();
                let s = if closed {
                    s.rem_euclid(total)
                } else {
                    s.clamp(0.0, total)
                };
                let r = e.start[0] + t * (e.end[0] - e.start[0]);
                sum += interpolate(values, &arc, s) * (w * r);
                area += w * r;
            }
            sum / area
        };
        let part = |values: &[Complex64], component: usize| -> Vec<Complex64> {
            self.elements
                .iter()
                .map(|e| mean(values, e) * e.normal()[component])
                .collect()
        };
        (part(&axial, 1), part(&radial, 0))
    }

    /// The radiation of a motion given at the meridian's vertices as `[axial, radial]`
    /// velocity amplitudes [m/s] ([`RingRadiator::normal_velocity_parts`]): total and per
    /// component.
    ///
    /// # Errors
    /// As [`RingRadiator::solve`].
    ///
    /// # Panics
    /// When `velocity` does not have one value per vertex.
    pub fn modal(&self, velocity: &[[Complex64; 2]]) -> Result<ModalRadiation> {
        let (v_axial, v_radial) = self.normal_velocity_parts(velocity);
        let total: Vec<Complex64> = v_axial.iter().zip(&v_radial).map(|(a, r)| a + r).collect();
        let (whole, a, r) = (
            self.solve(&total)?,
            self.solve(&v_axial)?,
            self.solve(&v_radial)?,
        );
        // A high order far below coincidence radiates a tiny residue of a mostly reactive
        // field, below the round-off of the solve: its active power can come out negative
        // (down to σ = −7e-16 on the preset wheel's n ≥ 5 modes at 50–100 Hz), and is then
        // none.
        let active = |x: f64| x.max(0.0);
        Ok(ModalRadiation {
            power: active(whole.power()),
            power_axial: active(a.power()),
            power_radial: active(r.power()),
            efficiency: active(whole.efficiency()),
            efficiency_axial: active(a.efficiency()),
            efficiency_radial: active(r.efficiency()),
        })
    }
}

impl RingField<'_> {
    /// The radiated power from the surface, W = ½ Re ∫ p v_n* dS, with ∫cos² nθ dθ over
    /// the circumference \[W\].
    pub fn power(&self) -> f64 {
        let sum = weighted_power(&self.pressure, &self.normal_velocity, self.meridian_areas());
        0.5 * self.radiator.circumference_factor() * sum
    }

    /// r × length of each element: its area per radian of circumference [m²].
    fn meridian_areas(&self) -> impl Iterator<Item = f64> + '_ {
        self.radiator
            .elements
            .iter()
            .map(|e| e.midpoint()[0] * e.length())
    }

    /// σ referred to the whole surface and the mean-square normal velocity:
    /// W / (ρ₀c₀ ½ ∫|v_n|² dS). Zero for a motion without normal velocity.
    pub fn efficiency(&self) -> f64 {
        let radiator = self.radiator;
        let sum = weighted_square(&self.normal_velocity, self.meridian_areas());
        let mean_square = 0.5 * radiator.circumference_factor() * sum;
        if mean_square == 0.0 {
            0.0
        } else {
            self.power() / (radiator.medium.impedance() * mean_square)
        }
    }

    /// The far-field amplitude at polar angle Θ \[rad\] from the +z axis, in the plane θ = 0:
    /// p ≈ D(Θ) e^{−ikr}/r (and ∝ cos nθ around the axis) [Pa·m]. From the Jacobi–Anger
    /// expansion, D = (2π iⁿ/4π) ∫ r_y e^{ikz_y cos Θ} {p [ik n_z cos Θ J_n(β) + k n_r sin Θ J_n′(β)]
    /// − ∂p/∂n J_n(β)} dl, β = k r_y sin Θ.
    pub fn far_field(&self, polar: f64) -> Complex64 {
        let radiator = self.radiator;
        let (k, n) = (radiator.k, radiator.order);
        let (sin, cos) = polar.sin_cos();
        let flux = Complex64::new(
            0.0,
            -std::f64::consts::TAU * radiator.frequency * radiator.medium.density,
        );
        let rule = GaussRule::new(4);
        let mut sum = Complex64::new(0.0, 0.0);
        for (j, e) in radiator.elements.iter().enumerate() {
            let normal = e.normal();
            let q = flux * self.normal_velocity[j];
            for (t, w) in rule.nodes.iter().zip(&rule.weights) {
                let y = e.at(*t);
                let beta = k * y[0] * sin;
                let jn = bessel_j(n, beta);
                let jn_prime = if n == 0 {
                    -bessel_j(1, beta)
                } else {
                    0.5 * (bessel_j(n - 1, beta) - bessel_j(n + 1, beta))
                };
                let bracket = self.pressure[j]
                    * Complex64::new(k * normal[0] * sin * jn_prime, k * normal[1] * cos * jn)
                    - q * jn;
                sum += bracket * Complex64::from_polar(y[0] * w * e.length(), k * y[1] * cos);
            }
        }
        Complex64::i().powu(n as u32) * sum * 0.5
    }

    /// The radiated power from the far field, W = ∫|D|²/(2ρ₀c₀) dΩ \[W\]: equal to
    /// [`Self::power`] for an exact solution.
    pub fn far_field_power(&self) -> f64 {
        let radiator = self.radiator;
        let size = radiator
            .elements
            .iter()
            .map(|e| e.midpoint()[0].hypot(e.midpoint()[1]))
            .fold(0.0, f64::max);
        let rule = GaussRule::new(((2.0 * radiator.k * size) as usize + 24).min(400));
        let integral: f64 = rule
            .nodes
            .iter()
            .zip(&rule.weights)
            .map(|(t, w)| {
                let polar = t * std::f64::consts::PI;
                self.far_field(polar).norm_sqr() * polar.sin() * w * std::f64::consts::PI
            })
            .sum();
        radiator.circumference_factor() * integral / (2.0 * radiator.medium.impedance())
    }
}
