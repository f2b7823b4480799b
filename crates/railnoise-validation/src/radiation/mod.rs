//! Section 4 of the report: sound radiation, the boundary elements and the pistons of
//! `railnoise::radiation` against closed forms (beyond the paper; `docs/radiation.md`).
//!
//! The computations are those of the library's tests (`crates/railnoise/tests/radiation.rs`):
//! the same geometries, the same meshes, the same velocity distributions.

use std::f64::consts::{PI, TAU};

use anyhow::Result;
use num_complex::Complex64;
use railnoise::radiation::{
    circular_piston_efficiency, cylinder_efficiency, sphere_efficiency, uic60_outline,
    AxisymmetricOptions, Medium, Meridian, PlaneOptions, PlaneRadiator, RingRadiator,
    Section as RailSection,
};
use railnoise::scenario::RadiationSpec;
use railnoise::spectrum::bands_between;
use railnoise::study::{radiation_bands, rail_radiation, sleeper_radiation, RailRadiationRow};

use crate::claim::{Claim, Criterion};
use crate::Section;
use railnoise_plot::chart::{render_svg, Panel, Series};

mod track_radiators;
use track_radiators::{pistons, uic60, uic60_panel};

/// Radius of the sphere [m] (as the library's tests).
const SPHERE_RADIUS: f64 = 0.5;
/// Points on the sphere's meridian (the mesh itself follows the options).
const SPHERE_POINTS: usize = 720;
/// Radius of the cylinder [m] and points on its outline.
const CYLINDER_RADIUS: f64 = 0.1;
const CYLINDER_POINTS: usize = 2000;

/// The ka of the sphere's BEM solutions: the claims' and a few more for the figure.
const SPHERE_KA: [f64; 7] = [0.25, 0.5, 1.0, 2.0, PI, 4.0, 5.0];

/// Why the BEM may differ from the closed form by 1 %.
const BEM_WHY: &str = "constant elements at ≥ 10 per wavelength (the defaults) carry a \
                       discretisation error of a few 0.1 %; 1 % is the accuracy asked of the \
                       radiation model, and the quoted four digits are the closed form rounded";

/// Why the power from the surface and from the far field may differ by 0.5 %.
const ENERGY_WHY: &str = "the surface integral ½ Re ∫ p v* dS and the far-field integral are \
                          independent quadratures of the same power: their difference is the \
                          discretisation error, held below 0.5 % on every geometry the library \
                          tests";

/// The frequency [Hz] at which a body of `radius` [m] has this ka in air.
fn frequency_of(ka: f64, radius: f64, medium: &Medium) -> f64 {
    ka * medium.sound_speed / (TAU * radius)
}

/// `count` points on the circle of `radius` about the origin, counter-clockwise.
fn circle(radius: f64, count: usize) -> Vec<[f64; 2]> {
    (0..count)
        .map(|i| {
            let a = TAU * i as f64 / count as f64;
            [radius * a.cos(), radius * a.sin()]
        })
        .collect()
}

/// The meridian of a sphere of `radius`, `[r, z]` from the south pole to the north pole.
fn sphere_meridian(radius: f64, count: usize) -> Vec<[f64; 2]> {
    (0..=count)
        .map(|i| {
            let polar = PI * (1.0 - i as f64 / count as f64);
            [(radius * polar.sin()).max(0.0), radius * polar.cos()]
        })
        .map(|p| if p[0] < 1e-15 { [0.0, p[1]] } else { p })
        .collect()
}

/// The zonal harmonic P_n(cos Θ) at the meridian point [r, z], n ≤ 2.
fn legendre(degree: usize, point: [f64; 2]) -> f64 {
    let c = point[0].atan2(point[1]).cos();
    match degree {
        0 => 1.0,
        1 => c,
        _ => 0.5 * (3.0 * c * c - 1.0),
    }
}

/// σ with the subscript `n` (n ≤ 2).
fn sigma_n(n: usize) -> &'static str {
    ["σ₀", "σ₁", "σ₂"][n]
}

/// `value` rounded to four significant digits, as the quoted values are.
fn four_digits(value: f64) -> f64 {
    let scale = 10f64.powi(3 - value.abs().log10().floor() as i32);
    (value * scale).round() / scale
}

/// a/b − 1.
fn relative(a: f64, b: f64) -> f64 {
    a / b - 1.0
}

/// The sphere's BEM at one ka: σ of degrees 0, 1, 2 and the far-field/surface power ratio − 1
/// of each, the number of elements.
struct SphereSolution {
    ka: f64,
    sigma: [f64; 3],
    energy: [f64; 3],
    elements: usize,
}

fn sphere_solutions(meridian: &Meridian, medium: &Medium) -> Result<Vec<SphereSolution>> {
    let options = AxisymmetricOptions::default();
    SPHERE_KA
        .iter()
        .map(|&ka| {
            let frequency = frequency_of(ka, SPHERE_RADIUS, medium);
            let radiator = RingRadiator::new(meridian, 0, frequency, medium, &options)?;
            let mut solution = SphereSolution {
                ka,
                sigma: [0.0; 3],
                energy: [0.0; 3],
                elements: radiator.elements().len(),
            };
            for degree in 0..3 {
                let velocity: Vec<Complex64> = radiator
                    .elements()
                    .iter()
                    .map(|e| Complex64::new(legendre(degree, e.midpoint()), 0.0))
                    .collect();
                let field = radiator.solve(&velocity)?;
                solution.sigma[degree] = field.efficiency();
                solution.energy[degree] = relative(field.far_field_power(), field.power());
            }
            Ok(solution)
        })
        .collect()
}

/// Section 4: radiation efficiencies against closed forms.
pub fn section() -> Result<Section> {
    let mut s = Section::new("## 4. Sound radiation: boundary elements against closed forms");
    s.push(
        "Beyond the paper: the radiation model of the noise stage (`railnoise::radiation`, \
         `docs/radiation.md`) against the closed forms it must reproduce and the values quoted \
         in its specification. σ = W/(ρ₀c₀S⟨v²⟩), each with the S⟨v²⟩ it names; air \
         ρ₀ = 1.21 kg/m³, c₀ = 343 m/s; default meshes (10 elements per wavelength at least) \
         and CHIEF points.\n\n",
    );
    let medium = Medium::air();
    let meridian = Meridian::new(&sphere_meridian(SPHERE_RADIUS, SPHERE_POINTS))?;
    let spheres = sphere_solutions(&meridian, &medium)?;
    sphere(&mut s, &spheres, &meridian, &medium)?;
    cylinder(&mut s, &medium)?;
    pistons(&mut s)?;
    let settings = RadiationSpec::default().settings()?;
    let rows = rail_radiation(&uic60_outline(), &settings, &radiation_bands())?;
    let rail = RailSection::new(&uic60_outline())?;
    uic60(&mut s, &rail, &rows);
    energy(&mut s, &spheres, &rail, &medium)?;
    s.figure(
        "radiation_sphere.svg",
        render_svg(&[sphere_panel(&spheres)], 800, 460)?,
    );
    s.figure(
        "radiation_uic60.svg",
        render_svg(&[uic60_panel(&rail, &rows)], 800, 460)?,
    );
    s.push(
        "![Sphere radiation efficiencies](validation/radiation_sphere.svg)\n\n\
         ![UIC 60 radiation efficiencies](validation/radiation_uic60.svg)\n\n",
    );
    Ok(s)
}

fn at(spheres: &[SphereSolution], ka: f64) -> &SphereSolution {
    spheres
        .iter()
        .find(|x| x.ka == ka)
        .expect("ka among SPHERE_KA")
}

fn sphere(
    s: &mut Section,
    spheres: &[SphereSolution],
    meridian: &Meridian,
    medium: &Medium,
) -> Result<()> {
    let counts = spheres.iter().map(|x| x.elements);
    let (fewest, most) = (counts.clone().min().unwrap_or(0), counts.max().unwrap_or(0));
    // Elements per wavelength on a meridian of length πa: N λ/(πa) = 2N/ka.
    let per_wavelength = spheres
        .iter()
        .map(|x| 2.0 * x.elements as f64 / x.ka)
        .fold(f64::INFINITY, f64::min);
    let elements = if fewest == most {
        format!("{fewest}")
    } else {
        format!("{fewest} to {most}")
    };
    // The plain equation (no CHIEF rows) at the irregular frequency ka = π, for the text.
    let plain = {
        let options = AxisymmetricOptions {
            chief_points: 0,
            ..AxisymmetricOptions::default()
        };
        let frequency = frequency_of(PI, SPHERE_RADIUS, medium);
        let radiator = RingRadiator::new(meridian, 0, frequency, medium, &options)?;
        let velocity = vec![Complex64::new(1.0, 0.0); radiator.elements().len()];
        relative(
            radiator.solve(&velocity)?.efficiency(),
            sphere_efficiency(0, PI),
        )
    };
    s.push(&format!(
        "### 4.1 Sphere, axisymmetric boundary elements\n\nA sphere of radius {SPHERE_RADIUS} m \
         with the normal velocity Pₙ(cos Θ) (order 0 of the ring kernels), against \
         σₙ = 1/((ka)²|hₙ′(ka)|²) (Junger and Feit §10.2), referred to the sphere's area and \
         the mean-square normal velocity. The default mesh puts {elements} elements on the \
         meridian at every ka solved (0.25 to 5), at least {per_wavelength:.0} per wavelength. \
         At ka = π, \
         an interior Dirichlet eigenvalue (j₀(ka) = 0), the plain equation misses σ₀ by \
         {:+.1} %; with the 12 CHIEF points the claims below hold there too.\n\n",
        100.0 * plain,
    ));
    let quoted = [[0.2, 0.5, 0.8], [0.0154, 0.2, 0.8]];
    let digits_hold = (0..2).all(|n| {
        [0.5, 1.0, 2.0]
            .iter()
            .zip(&quoted[n])
            .all(|(&ka, &q)| (sphere_efficiency(n, ka) - q).abs() < 5e-5)
    });
    // (id, degree, ka, quoted value or NaN for the closed form)
    let cases: [(&'static str, usize, f64, f64); 10] = [
        ("4.1-sphere-n0-ka0.5", 0, 0.5, 0.2),
        ("4.1-sphere-n0-ka1", 0, 1.0, 0.5),
        ("4.1-sphere-n0-ka2", 0, 2.0, 0.8),
        ("4.1-sphere-n1-ka0.5", 1, 0.5, 0.0154),
        ("4.1-sphere-n1-ka1", 1, 1.0, 0.2),
        ("4.1-sphere-n1-ka2", 1, 2.0, 0.8),
        ("4.1-sphere-n2-ka1", 2, 1.0, f64::NAN),
        ("4.1-sphere-n2-ka2", 2, 2.0, f64::NAN),
        ("4.1-sphere-n0-kapi", 0, PI, f64::NAN),
        ("4.1-sphere-n1-kapi", 1, PI, f64::NAN),
    ];
    let mut claims: Vec<Claim> = cases
        .iter()
        .map(|&(id, degree, ka, quoted)| {
            let exact = sphere_efficiency(degree, ka);
            let sigma = at(spheres, ka).sigma[degree];
            let ka_text = if ka == PI {
                "π".to_string()
            } else {
                ka.to_string()
            };
            let (target, statement) = if quoted.is_finite() {
                (
                    quoted,
                    format!(
                        "sphere, {} at ka = {ka_text} is {quoted:.4}",
                        sigma_n(degree)
                    ),
                )
            } else {
                (
                    four_digits(exact),
                    format!(
                        "sphere, {} at ka = {ka_text} is the closed form's {}{}",
                        sigma_n(degree),
                        four_digits(exact),
                        if ka == PI {
                            " (an irregular frequency of the plain equation)"
                        } else {
                            ""
                        }
                    ),
                )
            };
            Claim::new(id, "spec, Junger and Feit §10.2", statement).judged(
                sigma,
                format!(
                    "BEM {sigma:.5}; closed form {exact:.5} ({:+.3} %)",
                    100.0 * relative(sigma, exact)
                ),
                Criterion::Relative {
                    target,
                    tolerance: 0.01,
                },
                "",
                BEM_WHY,
            )
        })
        .collect();
    claims.push(digits_claim(
        "4.1-sphere-closed-form-digits",
        "spec, Junger and Feit §10.2",
        "the quoted σ₀ and σ₁ at ka = 0.5, 1, 2 are σₙ = 1/((ka)²|hₙ′(ka)|²) to four digits",
        digits_hold,
    ));
    s.claims(claims);
    s.push("\n");
    Ok(())
}

/// That the six quoted four-digit values are the closed form rounded.
fn digits_claim(id: &'static str, source: &'static str, statement: &str, holds: bool) -> Claim {
    Claim::new(id, source, statement).holds(
        holds,
        "all six within half a unit of the fourth digit",
        "four digits quoted: half a unit of the last",
    )
}

/// σ of the cylinder mode cos nθ by the 2D BEM.
fn cylinder_bem(order: usize, ka: f64, section: &RailSection, medium: &Medium) -> Result<f64> {
    let frequency = frequency_of(ka, CYLINDER_RADIUS, medium);
    let radiator = PlaneRadiator::new(section, frequency, medium, &PlaneOptions::default())?;
    let velocity: Vec<Complex64> = radiator
        .elements()
        .iter()
        .map(|e| {
            let m = e.midpoint();
            Complex64::new((order as f64 * m[1].atan2(m[0])).cos(), 0.0)
        })
        .collect();
    Ok(radiator.solve(&velocity)?.efficiency())
}

fn cylinder(s: &mut Section, medium: &Medium) -> Result<()> {
    s.push(&format!(
        "### 4.2 Infinite cylinder, 2D boundary elements\n\nA circular section of radius \
         {CYLINDER_RADIUS} m with the normal velocity cos nθ, against \
         σₙ = 2/(π ka |Hₙ′(ka)|²) (Junger and Feit §4.2), per unit length, referred to the \
         circumference and the mean-square normal velocity.\n\n"
    ));
    let section = RailSection::new(&circle(CYLINDER_RADIUS, CYLINDER_POINTS))?;
    let cases: [(&'static str, usize, f64, f64); 6] = [
        ("4.2-cylinder-n0-ka0.5", 0, 0.5, 0.5725),
        ("4.2-cylinder-n0-ka1", 0, 1.0, 0.7919),
        ("4.2-cylinder-n0-ka2", 0, 2.0, 0.9251),
        ("4.2-cylinder-n1-ka0.5", 1, 0.5, 0.1975),
        ("4.2-cylinder-n1-ka1", 1, 1.0, 0.7388),
        ("4.2-cylinder-n1-ka2", 1, 2.0, 0.9881),
    ];
    let mut claims = Vec::new();
    let mut digits_hold = true;
    for (id, order, ka, quoted) in cases {
        let exact = cylinder_efficiency(order, ka);
        digits_hold &= (exact - quoted).abs() < 5e-5;
        let sigma = cylinder_bem(order, ka, &section, medium)?;
        claims.push(
            Claim::new(
                id,
                "spec, Junger and Feit §4.2",
                format!(
                    "infinite cylinder, {} at ka = {ka} is {quoted:.4}",
                    sigma_n(order)
                ),
            )
            .judged(
                sigma,
                format!(
                    "BEM {sigma:.5}; closed form {exact:.5} ({:+.3} %)",
                    100.0 * relative(sigma, exact)
                ),
                Criterion::Relative {
                    target: quoted,
                    tolerance: 0.01,
                },
                "",
                BEM_WHY,
            ),
        );
    }
    claims.push(digits_claim(
        "4.2-cylinder-closed-form-digits",
        "spec, Junger and Feit §4.2",
        "the quoted σ₀ and σ₁ are σₙ = 2/(π ka |Hₙ′(ka)|²) to four digits",
        digits_hold,
    ));
    s.claims(claims);
    s.push("\n");
    Ok(())
}

fn energy(
    s: &mut Section,
    spheres: &[SphereSolution],
    rail: &RailSection,
    medium: &Medium,
) -> Result<()> {
    s.push(
        "### 4.5 Energy\n\nThe power from the surface, ½ Re ∫ p v_n* dS, against the power \
         carried through the far field, computed from the same solution.\n\n",
    );
    let sphere = 100.0 * at(spheres, 1.0).energy[1];
    let radiator = PlaneRadiator::new(rail, 1000.0, medium, &PlaneOptions::default())?;
    let field = radiator.rigid_body([0.0, 1.0])?;
    let rail_energy = 100.0 * relative(field.far_field_power(), field.power());
    let criterion = Criterion::Near {
        target: 0.0,
        tolerance: 0.5,
    };
    s.claims(vec![
        Claim::new(
            "4.5-energy-sphere-n1-ka1",
            "energy conservation",
            "sphere, σ₁ at ka = 1: the far-field power equals the surface power",
        )
        .judged(
            sphere,
            format!("far field {sphere:+.3} % from the surface power"),
            criterion,
            " %",
            ENERGY_WHY,
        ),
        Claim::new(
            "4.5-energy-uic60-vertical-1-khz",
            "energy conservation",
            "UIC 60 vertical, free field, 1 kHz: the far-field power equals the surface power",
        )
        .judged(
            rail_energy,
            format!("far field {rail_energy:+.3} % from the surface power"),
            criterion,
            " %",
            ENERGY_WHY,
        ),
    ]);
    s.push("\n");
    Ok(())
}

fn sphere_panel(spheres: &[SphereSolution]) -> Panel {
    let ka: Vec<f64> = (0..=200)
        .map(|i| 0.2 * 25f64.powf(i as f64 / 200.0))
        .collect();
    let mut series = Vec::new();
    for degree in 0..3 {
        series.push(Series::solid(
            format!("{}, closed form", sigma_n(degree)),
            ka.clone(),
            ka.iter().map(|&x| sphere_efficiency(degree, x)).collect(),
        ));
    }
    // Each degree's BEM markers in its closed form's colour.
    for degree in 0..3 {
        series.push(
            Series::points(
                format!("{}, BEM", sigma_n(degree)),
                spheres.iter().map(|x| x.ka).collect(),
                spheres.iter().map(|x| x.sigma[degree]).collect(),
            )
            .coloured(degree),
        );
    }
    Panel {
        title: "Sphere, normal velocity Pₙ(cos Θ): radiation efficiency (closed form and BEM)"
            .into(),
        x_label: "ka [-]".into(),
        y_label: "radiation efficiency σₙ [-]".into(),
        log_x: true,
        series,
    }
}
