//! Radiation efficiencies against closed forms (issue 10's acceptance tests).
//!
//! Each BEM result is also checked for energy: the power from the surface integral
//! ½ Re ∫ p v_n* dS and from the far field agree within 0.5 %.

mod common;

use common::radiation::{circle, relative, sphere_meridian};
use num_complex::Complex64;
use railnoise::radiation::uic60_outline;
use railnoise::radiation::{
    circular_piston_efficiency, cylinder_efficiency, rectangular_piston_efficiency,
    rigid_body_efficiencies, sphere_efficiency, AxisymmetricOptions, Medium, Meridian,
    PlaneOptions, PlaneRadiator, RingRadiator, Section,
};
use railnoise::spectrum::bands_between;

/// The energy check of every geometry: surface and far-field power within 0.5 %.
const ENERGY: f64 = 5e-3;

fn frequency_of(ka: f64, radius: f64, medium: &Medium) -> f64 {
    ka * medium.sound_speed / (std::f64::consts::TAU * radius)
}

/// σ of the cylinder mode cos nθ, and the power check, by the 2D BEM.
fn cylinder_bem(order: usize, ka: f64, options: &PlaneOptions) -> (f64, f64) {
    let (radius, medium) = (0.1, Medium::air());
    let section = Section::new(&circle(radius, 2000)).unwrap();
    let radiator = PlaneRadiator::new(
        &section,
        frequency_of(ka, radius, &medium),
        &medium,
        options,
    )
    .unwrap();
    let velocity: Vec<Complex64> = radiator
        .elements()
        .iter()
        .map(|e| {
            let m = e.midpoint();
            Complex64::new((order as f64 * m[1].atan2(m[0])).cos(), 0.0)
        })
        .collect();
    let field = radiator.solve(&velocity).unwrap();
    (
        field.efficiency(),
        relative(field.far_field_power(), field.power()),
    )
}

#[test]
fn cylinder_modes_match_the_closed_form_within_1_percent() {
    // Issue 10: σ₀ → 0.5725, 0.7919, 0.9251 and σ₁ → 0.1975, 0.7388, 0.9881 at ka = 0.5, 1, 2,
    // plus the first interior Dirichlet eigenvalues (J₀, J₁ zeros), irregular without CHIEF.
    let cases = [
        (0, 0.5, 0.5725),
        (0, 1.0, 0.7919),
        (0, 2.0, 0.9251),
        (0, 2.404_825_557_695_773, f64::NAN),
        (1, 0.5, 0.1975),
        (1, 1.0, 0.7388),
        (1, 2.0, 0.9881),
        (1, 3.831_705_970_207_512, f64::NAN),
    ];
    let options = PlaneOptions::default();
    for (order, ka, quoted) in cases {
        let exact = cylinder_efficiency(order, ka);
        if quoted.is_finite() {
            // The 4 digits are the formula rounded.
            assert!(
                (exact - quoted).abs() < 5e-5,
                "n = {order}, ka = {ka}: formula {exact} vs quoted {quoted}"
            );
        }
        let (sigma, energy) = cylinder_bem(order, ka, &options);
        eprintln!("cylinder n = {order} ka = {ka:.4}: BEM {sigma:.5} exact {exact:.5} ({:+.3} %), far field {:+.3} %", 100.0 * relative(sigma, exact), 100.0 * energy);
        assert!(
            relative(sigma, exact).abs() < 0.01,
            "n = {order}, ka = {ka}: {sigma} vs {exact}"
        );
        assert!(
            energy.abs() < ENERGY,
            "n = {order}, ka = {ka}: far field off by {energy}"
        );
    }
}

#[test]
fn a_rigid_cylinder_is_referred_to_its_rigid_body_velocity() {
    // Translation V e_z has v_n = V cos θ, whose mean square is half the rigid body's: σ
    // referred to P and ½|V|² is σ₁/2, and tends to ∫(n·e)² ds/P = 1/2.
    let (radius, medium, ka) = (0.1, Medium::air(), 1.0);
    let section = Section::new(&circle(radius, 2000)).unwrap();
    let radiator = PlaneRadiator::new(
        &section,
        frequency_of(ka, radius, &medium),
        &medium,
        &PlaneOptions::default(),
    )
    .unwrap();
    let sigma = radiator.rigid_body_efficiency([0.0, 1.0]).unwrap();
    assert!(
        relative(sigma, 0.5 * cylinder_efficiency(1, ka)).abs() < 0.01,
        "{sigma}"
    );
    assert!((section.plane_wave_limit([0.0, 1.0]) - 0.5).abs() < 1e-5);
}

#[test]
fn a_supersonic_wave_along_a_cylinder_radiates_at_the_effective_wavenumber() {
    // With k_x, p solves the 2D problem at k_eff = √(k² − k_x²) driven by −iωρ₀v at the true
    // ω, so σ = (k/k_eff) σ_n(k_eff a) for the mode cos nθ.
    let (radius, medium) = (0.1, Medium::air());
    let frequency = frequency_of(2.0, radius, &medium);
    let k = medium.wavenumber(frequency);
    let options = PlaneOptions {
        axial_wavenumber: 0.6 * k,
        ..PlaneOptions::default()
    };
    let section = Section::new(&circle(radius, 2000)).unwrap();
    let radiator = PlaneRadiator::new(&section, frequency, &medium, &options).unwrap();
    let velocity: Vec<Complex64> = radiator
        .elements()
        .iter()
        .map(|_| Complex64::new(1.0, 0.0))
        .collect();
    let field = radiator.solve(&velocity).unwrap();
    let k_eff = 0.8 * k;
    let exact = k / k_eff * cylinder_efficiency(0, k_eff * radius);
    assert!(
        relative(field.efficiency(), exact).abs() < 0.01,
        "{} vs {exact}",
        field.efficiency()
    );
    assert!(relative(field.far_field_power(), field.power()).abs() < ENERGY);
    // A subsonic wave is refused: it radiates no power.
    let subsonic = PlaneOptions {
        axial_wavenumber: 1.1 * k,
        ..PlaneOptions::default()
    };
    assert!(PlaneRadiator::new(&section, frequency, &medium, &subsonic).is_err());
}

/// The spherical harmonic P_l^m(cos Θ) (unnormalised) for l ≤ 2 at the meridian point [r, z].
fn harmonic(degree: usize, order: usize, point: [f64; 2]) -> f64 {
    let polar = point[0].atan2(point[1]);
    let (s, c) = polar.sin_cos();
    match (degree, order) {
        (0, 0) => 1.0,
        (1, 0) => c,
        (1, 1) => s,
        (2, 0) => 0.5 * (3.0 * c * c - 1.0),
        (2, 1) => s * c,
        (2, 2) => s * s,
        _ => unreachable!("degrees up to 2"),
    }
}

#[test]
fn sphere_harmonics_match_the_closed_form_within_1_percent() {
    // Issue 10: degree 0 → 0.2000, 0.5000, 0.8000 and degree 1 → 0.0154, 0.2000, 0.8000 at
    // ka = 0.5, 1, 2; degree 2 as the formula; all within 1 % also at ka = π, the first
    // irregular frequency (j₀(ka) = 0) of the plain equation for order 0. Each degree is
    // solved at every circumferential order m ≤ l: the ring kernels of orders 0, 1, 2,
    // computed together.
    let (radius, medium) = (0.5, Medium::air());
    let meridian = Meridian::new(&sphere_meridian(radius, 720)).unwrap();
    let options = AxisymmetricOptions::default();
    let quoted = [[0.2, 0.5, 0.8], [0.0154, 0.2, 0.8]];
    let mut worst: (f64, String) = (0.0, String::new());
    for (i, ka) in [0.5, 1.0, 2.0, std::f64::consts::PI]
        .into_iter()
        .enumerate()
    {
        let frequency = frequency_of(ka, radius, &medium);
        let radiators =
            RingRadiator::orders(&meridian, &[0, 1, 2], frequency, &medium, &options).unwrap();
        for (order, radiator) in radiators.iter().enumerate() {
            for degree in order..=2 {
                let exact = sphere_efficiency(degree, ka);
                // The 4 digits are the formula rounded (degrees 0 and 1, ka < π).
                if let Some(&value) = quoted.get(degree).and_then(|row| row.get(i)) {
                    assert!(
                        (exact - value).abs() < 5e-5,
                        "formula {exact} vs quoted {value}"
                    );
                }
                let velocity: Vec<Complex64> = radiator
                    .elements()
                    .iter()
                    .map(|e| Complex64::new(harmonic(degree, order, e.midpoint()), 0.0))
                    .collect();
                let field = radiator.solve(&velocity).unwrap();
                let (sigma, energy) = (
                    field.efficiency(),
                    relative(field.far_field_power(), field.power()),
                );
                let error = relative(sigma, exact);
                eprintln!(
                    "sphere l = {degree} m = {order} ka = {ka:.4} ({} elements): BEM {sigma:.5} exact {exact:.5} ({:+.3} %), far field {:+.3} %",
                    radiator.elements().len(),
                    100.0 * error,
                    100.0 * energy
                );
                if error.abs() > worst.0 {
                    worst = (error.abs(), format!("l = {degree}, m = {order}, ka = {ka}"));
                }
                assert!(
                    energy.abs() < ENERGY,
                    "l = {degree}, m = {order}, ka = {ka}: far field off by {energy}"
                );
            }
        }
    }
    assert!(
        worst.0 < 0.01,
        "worst {:.3} % at {}",
        100.0 * worst.0,
        worst.1
    );
}

#[test]
fn baffled_circular_piston_matches_the_quoted_values() {
    // Issue 10: 0.1199, 0.4233, 1.0330, 0.9913 at ka = 0.5, 1, 2, 5, within 0.5 %.
    for (ka, quoted) in [(0.5, 0.1199), (1.0, 0.4233), (2.0, 1.0330), (5.0, 0.9913)] {
        let sigma = circular_piston_efficiency(1.0, ka);
        assert!(
            relative(sigma, quoted).abs() < 5e-3,
            "ka = {ka}: {sigma} vs {quoted}"
        );
    }
}

#[test]
fn a_thin_rigid_disc_radiates_as_its_dipole() {
    // A disc of radius a moving along its axis is a dipole of moment (8/3)a³V (its added mass
    // over ρ₀, no displaced volume), radiating W = ρ₀c₀k⁴μ²/(12π)·½ (V² → ½|V|²); over both
    // faces, 2πa², σ = 64/(216π²) (ka)⁴ = 0.0300 (ka)⁴. A disc of thickness t adds its volume
    // πa²t to the moment and changes the added mass, both O(t/a) (+22 % in σ at t/a = 0.04):
    // the BEM discs of t/a = 0.04, 0.02 and 0.01 are extrapolated to t = 0 by the quadratic
    // through them, σ₀ = (8σ(0.01) − 6σ(0.02) + σ(0.04))/3.
    let (radius, medium, ka) = (0.1, Medium::air(), 0.1);
    let frequency = frequency_of(ka, radius, &medium);
    let disc = |thickness: f64| {
        let h = 0.5 * thickness;
        let meridian = Meridian::new(&[[0.0, -h], [radius, -h], [radius, h], [0.0, h]]).unwrap();
        // Elements no longer than half the thickness, so that the faces resolve each other.
        let options = AxisymmetricOptions {
            min_elements: (2.0 * (2.0 * radius + thickness) / thickness).ceil() as usize,
            ..AxisymmetricOptions::default()
        };
        let radiator = RingRadiator::new(&meridian, 0, frequency, &medium, &options).unwrap();
        let velocity: Vec<Complex64> = radiator
            .elements()
            .iter()
            .map(|e| Complex64::new(e.normal()[1], 0.0))
            .collect();
        let field = radiator.solve(&velocity).unwrap();
        assert!(
            relative(field.far_field_power(), field.power()).abs() < ENERGY,
            "t = {thickness}"
        );
        field.efficiency() / ka.powi(4)
    };
    let (thick, thin, thinnest) = (
        disc(0.04 * radius),
        disc(0.02 * radius),
        disc(0.01 * radius),
    );
    let limit = (8.0 * thinnest - 6.0 * thin + thick) / 3.0;
    let exact = 64.0 / (216.0 * std::f64::consts::PI.powi(2));
    eprintln!("disc σ/(ka)⁴: t/a = 0.04 {thick:.5}, 0.02 {thin:.5}, 0.01 {thinnest:.5}, extrapolated {limit:.5}, exact {exact:.5}");
    assert!((exact - 0.0300).abs() < 5e-5);
    assert!(relative(limit, exact).abs() < 0.03, "{limit} vs {exact}");
}

#[test]
fn the_sleeper_matches_the_quoted_values() {
    // Issue 10: 2.5 × 0.25 m baffled, c₀ = 343 m/s: 0.0727, 0.2011, 0.5185, 0.9074, 1.0646 at
    // the 50, 100, 250, 500, 1000 Hz bands, within 1 %. The quoted values are those at the
    // bands' exact mid-band frequencies (50.12, 100, 251.2, 501.2, 1000 Hz), where they agree
    // to their four digits; at the nominal frequencies σ is up to 0.45 % lower (mpmath's
    // adaptive quadrature of the same double integral there: 0.07238, 0.20114, 0.51627,
    // 0.90602, 1.06458).
    let medium = Medium::air();
    for (nominal, quoted, at_nominal) in [
        (50.0, 0.0727, 0.072_375_1),
        (100.0, 0.2011, 0.201_140_4),
        (250.0, 0.5185, 0.516_274_8),
        (500.0, 0.9074, 0.906_018_4),
        (1000.0, 1.0646, 1.064_578_8),
    ] {
        let sigma = |f: f64| rectangular_piston_efficiency(2.5, 0.25, medium.wavenumber(f));
        let centre = railnoise::spectrum::bands_between(nominal, nominal)[0].centre;
        // Four digits quoted: half a unit of the last is the tolerance.
        assert!(
            (sigma(centre) - quoted).abs() <= 0.5e-4 * 1.0001,
            "{nominal} Hz band at {centre} Hz: {} vs {quoted}",
            sigma(centre)
        );
        // The quadrature itself: 8-point panels of a quarter wavelength, ~1e-7.
        assert!(
            relative(sigma(nominal), at_nominal).abs() < 1e-6,
            "{nominal} Hz: {} vs {at_nominal}",
            sigma(nominal)
        );
    }
}

#[test]
fn the_uic60_outline_has_the_quoted_perimeter_area_and_plane_wave_limits() {
    let section = Section::new(&uic60_outline()).unwrap();
    assert!(
        (section.perimeter() - 0.6765).abs() < 5e-5,
        "{}",
        section.perimeter()
    );
    assert!(
        (section.area() - 7.67e-3).abs() < 5e-6,
        "{}",
        section.area()
    );
    let (vertical, lateral) = (
        section.plane_wave_limit([0.0, 1.0]),
        section.plane_wave_limit([1.0, 0.0]),
    );
    eprintln!(
        "UIC 60: P = {:.5} m, A = {:.5e} m², limits vertical {vertical:.4} lateral {lateral:.4}",
        section.perimeter(),
        section.area()
    );
    assert!(
        (vertical - 0.5605).abs() < 5e-5 && (lateral - 0.4395).abs() < 5e-5,
        "{vertical} {lateral}"
    );
}

#[test]
fn the_uic60_radiates_as_a_dipole_below_and_around_its_plane_wave_limit_above() {
    let medium = Medium::air();
    let section = Section::new(&uic60_outline()).unwrap();
    let bands: Vec<f64> = bands_between(50.0, 10_000.0)
        .iter()
        .map(|b| b.centre)
        .collect();
    let coarse =
        rigid_body_efficiencies(&section, &bands, &medium, &PlaneOptions::default()).unwrap();
    let fine_options = PlaneOptions {
        elements_per_wavelength: 20.0,
        min_elements: 200,
        ..PlaneOptions::default()
    };
    let finest_options = PlaneOptions {
        elements_per_wavelength: 40.0,
        min_elements: 400,
        ..PlaneOptions::default()
    };
    let mut worst_change = (0.0_f64, 0.0);
    for (band, c) in bands.iter().zip(&coarse) {
        let fine = rigid_body_efficiencies(&section, &[*band], &medium, &fine_options).unwrap()[0];
        let change = relative(c.vertical, fine.vertical)
            .abs()
            .max(relative(c.lateral, fine.lateral).abs());
        let rate = if *band <= 5000.0 {
            let finest =
                rigid_body_efficiencies(&section, &[*band], &medium, &finest_options).unwrap()[0];
            ((c.vertical - fine.vertical) / (fine.vertical - finest.vertical))
                .abs()
                .log2()
        } else {
            f64::NAN
        };
        eprintln!(
            "UIC 60 {band:7.1} Hz: vertical {:.4} lateral {:.4} | halved elements change {:.3} % (rate {rate:.2})",
            c.vertical,
            c.lateral,
            100.0 * change
        );
        if *band <= 5000.0 && change > worst_change.0 {
            worst_change = (change, *band);
        }
    }
    assert!(
        worst_change.0 < 0.01,
        "halving the elements changes σ by {:.3} % at {} Hz",
        100.0 * worst_change.0,
        worst_change.1
    );
    // Low frequencies: the 2D dipole's σ ∝ (ka)³, a slope of 3 on log axes between the two
    // lowest bands; the circular cylinder's own slope there (ka ≈ 0.1) is 3.03–3.05, from the
    // logarithmic terms of H₁, hence 0.1.
    let slope = |a: f64, b: f64, fa: f64, fb: f64| (b / a).ln() / (fb / fa).ln();
    let (s_v, s_l) = (
        slope(coarse[0].vertical, coarse[1].vertical, bands[0], bands[1]),
        slope(coarse[0].lateral, coarse[1].lateral, bands[0], bands[1]),
    );
    eprintln!("UIC 60 slope 50–63 Hz: vertical {s_v:.3}, lateral {s_l:.3}");
    assert!(
        (s_v - 3.0).abs() < 0.1 && (s_l - 3.0).abs() < 0.1,
        "{s_v} {s_l}"
    );
    // High frequencies: the mean over 3.15–10 kHz near the plane-wave limit.
    let high: Vec<_> = coarse.iter().filter(|c| c.frequency > 3000.0).collect();
    let mean = |f: &dyn Fn(&&railnoise::radiation::RigidBodyEfficiency) -> f64| {
        high.iter().map(f).sum::<f64>() / high.len() as f64
    };
    let (m_v, m_l) = (mean(&|c| c.vertical), mean(&|c| c.lateral));
    let (l_v, l_l) = (
        section.plane_wave_limit([0.0, 1.0]),
        section.plane_wave_limit([1.0, 0.0]),
    );
    eprintln!("UIC 60 mean 3.15–10 kHz: vertical {m_v:.4} (limit {l_v:.4}), lateral {m_l:.4} (limit {l_l:.4})");
    assert!(relative(m_v, l_v).abs() < 0.1 && relative(m_l, l_l).abs() < 0.1);
}

#[test]
fn the_uic60_conserves_energy_in_free_field_and_over_ground() {
    let medium = Medium::air();
    let section = Section::new(&uic60_outline()).unwrap();
    for ground in [None, Some(section.lowest() - 0.1)] {
        for frequency in [100.0, 1000.0, 5000.0] {
            let options = PlaneOptions {
                ground,
                ..PlaneOptions::default()
            };
            let radiator = PlaneRadiator::new(&section, frequency, &medium, &options).unwrap();
            for direction in [[0.0, 1.0], [1.0, 0.0]] {
                let field = radiator.rigid_body(direction).unwrap();
                let energy = relative(field.far_field_power(), field.power());
                eprintln!("UIC 60 ground {ground:?} {frequency} Hz {direction:?}: σ {:.4}, far field {:+.3} %", radiator.rigid_body_efficiency(direction).unwrap(), 100.0 * energy);
                assert!(energy.abs() < ENERGY, "{ground:?} {frequency} Hz: {energy}");
            }
        }
    }
}

#[test]
fn the_chief_rows_remove_the_irregular_frequencies() {
    // At an interior Dirichlet eigenvalue the plain equation is singular: without CHIEF points
    // its solution is off by far more than the discretisation error; with them it is not.
    let (radius, medium) = (0.5, Medium::air());
    let meridian = Meridian::new(&sphere_meridian(radius, 720)).unwrap();
    let frequency = frequency_of(std::f64::consts::PI, radius, &medium);
    let exact = sphere_efficiency(0, std::f64::consts::PI);
    let error = |chief_points: usize| {
        let options = AxisymmetricOptions {
            chief_points,
            ..AxisymmetricOptions::default()
        };
        let radiator = RingRadiator::new(&meridian, 0, frequency, &medium, &options).unwrap();
        let velocity = vec![Complex64::new(1.0, 0.0); radiator.elements().len()];
        relative(radiator.solve(&velocity).unwrap().efficiency(), exact)
    };
    let (plain, chief) = (error(0), error(12));
    eprintln!(
        "sphere l = 0 at ka = π: plain {:+.3} %, CHIEF {:+.3} %",
        100.0 * plain,
        100.0 * chief
    );
    assert!(
        plain.abs() > 5.0 * chief.abs() && chief.abs() < 0.01,
        "plain {plain}, CHIEF {chief}"
    );

    let section = Section::new(&circle(0.1, 2000)).unwrap();
    let ka = 2.404_825_557_695_773;
    let frequency = frequency_of(ka, 0.1, &medium);
    let error = |chief_points: usize| {
        let options = PlaneOptions {
            chief_points,
            ..PlaneOptions::default()
        };
        let radiator = PlaneRadiator::new(&section, frequency, &medium, &options).unwrap();
        let velocity = vec![Complex64::new(1.0, 0.0); radiator.elements().len()];
        relative(
            radiator.solve(&velocity).unwrap().efficiency(),
            cylinder_efficiency(0, ka),
        )
    };
    let (plain, chief) = (error(0), error(16));
    eprintln!(
        "cylinder n = 0 at ka = j₀,₁: plain {:+.3} %, CHIEF {:+.3} %",
        100.0 * plain,
        100.0 * chief
    );
    assert!(
        plain.abs() > 5.0 * chief.abs() && chief.abs() < 0.01,
        "plain {plain}, CHIEF {chief}"
    );
}

#[test]
fn vertex_velocities_split_into_axial_and_radial_parts() {
    // A sphere translating along its axis: [axial, radial] = [1, 0] at every meridian vertex,
    // order 0, so v_n = n_z = cos Θ (degree 1); across the axis: [0, 1] at order 1 (the
    // radial amplitude of a lateral translation), v_n = n_r = sin Θ. Both radiate σ₁.
    let (radius, medium, ka) = (0.5, Medium::air(), 1.0);
    let points = sphere_meridian(radius, 720);
    let meridian = Meridian::new(&points).unwrap();
    let frequency = frequency_of(ka, radius, &medium);
    let exact = sphere_efficiency(1, ka);
    let options = AxisymmetricOptions::default();
    let one = Complex64::new(1.0, 0.0);
    let zero = Complex64::new(0.0, 0.0);

    let axial = RingRadiator::new(&meridian, 0, frequency, &medium, &options).unwrap();
    let along = axial.modal(&vec![[one, zero]; points.len()]).unwrap();
    assert!(relative(along.efficiency, exact).abs() < 0.01, "{along:?}");
    assert_eq!(
        (along.power_axial, along.efficiency_axial),
        (along.power, along.efficiency)
    );
    assert_eq!((along.power_radial, along.efficiency_radial), (0.0, 0.0));

    let lateral = RingRadiator::new(&meridian, 1, frequency, &medium, &options).unwrap();
    let across = lateral.modal(&vec![[zero, one]; points.len()]).unwrap();
    assert!(
        relative(across.efficiency, exact).abs() < 0.01,
        "{across:?}"
    );
    assert_eq!(across.power_radial, across.power);
    assert_eq!(across.power_axial, 0.0);
}

#[test]
fn a_ring_shaped_body_conserves_energy() {
    // A torus (a closed meridian loop off the axis, as a wheel with its bore): no closed form,
    // but the surface and far-field powers must agree, at every order, for a pulsation and
    // for an axial translation.
    let medium = Medium::air();
    let (centre, tube) = (0.3, 0.08);
    let loop_points: Vec<[f64; 2]> = circle(tube, 400)
        .iter()
        .map(|p| [centre + p[0], p[1]])
        .collect();
    let meridian = Meridian::new(&loop_points).unwrap();
    for order in [0, 2] {
        for frequency in [300.0, 1500.0] {
            let radiator = RingRadiator::new(
                &meridian,
                order,
                frequency,
                &medium,
                &AxisymmetricOptions::default(),
            )
            .unwrap();
            for axial in [false, true] {
                let velocity: Vec<Complex64> = radiator
                    .elements()
                    .iter()
                    .map(|e| Complex64::new(if axial { e.normal()[1] } else { 1.0 }, 0.0))
                    .collect();
                let field = radiator.solve(&velocity).unwrap();
                let energy = relative(field.far_field_power(), field.power());
                eprintln!(
                    "torus n = {order} {frequency} Hz axial {axial}: σ {:.4}, far field {:+.3} %",
                    field.efficiency(),
                    100.0 * energy
                );
                assert!(
                    energy.abs() < ENERGY,
                    "n = {order}, {frequency} Hz: {energy}"
                );
            }
        }
    }
}

#[test]
fn unusable_boundaries_are_refused_with_their_reason() {
    // A meridian that leaves the axis and does not come back is neither open nor a loop.
    assert!(Meridian::new(&[[0.0, 0.0], [1.0, 0.0]]).is_err());
    assert!(Meridian::new(&[[0.0, 0.0], [-1.0, 0.5], [0.0, 1.0]]).is_err());
    assert!(Meridian::new(&[[0.0, 0.0], [0.0, 0.5], [1.0, 0.5], [0.0, 1.0]]).is_err());
    let section = Section::new(&circle(0.1, 100)).unwrap();
    let above = PlaneOptions {
        ground: Some(0.0),
        ..PlaneOptions::default()
    };
    assert!(PlaneRadiator::new(&section, 100.0, &Medium::air(), &above).is_err());
    let coarse = PlaneOptions {
        elements_per_wavelength: 2.0,
        ..PlaneOptions::default()
    };
    assert!(PlaneRadiator::new(&section, 100.0, &Medium::air(), &coarse).is_err());
}
